"""``mjroll trim``, ``mjroll speeds`` and ``mjroll power-curve``: steady trims of one weight
and atmosphere."""

from __future__ import annotations

from mjroll.commands._help import command_help
from mjroll.commands._common import (
    EXIT_FAILED_OUTCOME, InputError, _add_condition_args, _check_range, _print_json,
    _trim_provenance, _trimmer, _conditions, _vehicle, print_table,
)

__all__ = ["register", "cmd_trim", "cmd_speeds", "cmd_power_curve"]


def register(sub) -> None:
    """Add ``trim``, ``speeds`` and ``power-curve`` to ``parser.add_subparsers()``."""
    p = sub.add_parser("trim", help=command_help("trim"))
    _add_condition_args(p)
    p.add_argument("--speed-kt", type=float, required=True,
                   help="true airspeed [kt], 0 to the vehicle's limits.speed_kt.max")
    p.add_argument("--climb-fpm", type=float, default=0.0, help="climb rate [ft/min] (default 0)")
    p.add_argument("--wheel-height-ft", type=float, default=None,
                   help="wheel height above the runway [ft] (default: out of ground effect)")
    p.set_defaults(func=cmd_trim)

    p = sub.add_parser("speeds", help=command_help("speeds"))
    _add_condition_args(p)
    p.set_defaults(func=cmd_speeds)

    p = sub.add_parser("power-curve", help=command_help("power-curve"))
    _add_condition_args(p)
    p.add_argument("--out", metavar="FILE.png",
                   help="plot file: .png, .pdf or .svg (needed unless --json)")
    p.add_argument("--wheel-heights-ft", type=lambda t: [float(v) for v in t.split(",") if v],
                   default=[5.0, 15.0, 30.0], help="comma-separated wheel heights [ft] (default 5,15,30)")
    p.set_defaults(func=cmd_power_curve)


def _trim_dict(res) -> dict:
    from mjroll import units

    return {
        "trimmed": bool(res.trimmed),
        "speed_kt": res.airspeed / units.KT,
        "climb_fpm": res.climb_rate / units.FPM,
        "wheel_height_ft": (res.wheel_height / units.FT) if res.wheel_height < 1e3 else None,
        "torque_pct": res.torque_pct,
        "power_shp": res.power_required / units.HP,
        "main_rotor_power_shp": res.main_rotor_power / units.HP,
        "tail_rotor_power_shp": res.tail_rotor_power / units.HP,
        "pitch_deg": res.pitch / units.DEG,
        "roll_deg": res.roll / units.DEG,
        "collective_deg": res.collective / units.DEG,
        "longitudinal_cyclic_deg": res.longitudinal_cyclic / units.DEG,
        "lateral_cyclic_deg": res.lateral_cyclic / units.DEG,
        "pedal_deg": res.pedal / units.DEG,
        "ground_effect_factor": res.diagnostics.get("main_kg"),
        "residual": res.residual,
    }


def cmd_trim(args) -> int:
    from mjroll import units
    from mjroll.trim import OGE_HEIGHT

    spec = _vehicle(args)  # its limits.speed_kt bounds the airspeed
    speed = _check_range("--speed-kt", args.speed_kt, 0, spec.max_speed / units.KT, "kt")
    climb = _check_range("--climb-fpm", args.climb_fpm, -3000, 3000, "ft/min")
    if speed > 0 and abs(climb * units.FPM) > speed * units.KT:
        raise InputError(f"--climb-fpm {climb:g}: faster than the airspeed {speed:g} kt")
    height = OGE_HEIGHT
    if args.wheel_height_ft is not None:
        height = _check_range("--wheel-height-ft", args.wheel_height_ft, 0.1, 1000, "ft") * units.FT
    res = _trimmer(args).trim(speed * units.KT, climb * units.FPM, height)
    out = _trim_dict(res)
    if args.json:
        from mjroll import outputs

        _print_json(outputs.json_safe({**out, "provenance": _trim_provenance(args)}))
    else:
        where = "out of ground effect" if out["wheel_height_ft"] is None else f"wheels {args.wheel_height_ft:g} ft up"
        print_table(out, title=f"mjroll trim: {args.weight_lb:g} lb, {args.altitude_ft:g} ft, "
                               f"{speed:g} KTAS, {climb:g} ft/min, {where}")
    return 0 if res.trimmed else EXIT_FAILED_OUTCOME


def cmd_speeds(args) -> int:
    import numpy as np

    from mjroll import units

    trimmer = _trimmer(args)
    d = trimmer.derived_speeds(power_curve_speeds=np.arange(0.0, 121.0, 5.0) * units.KT)
    def kt(value):  # None where the speed does not exist (e.g. no TOSS at this weight)
        import math

        return value / units.KT if math.isfinite(value) else None

    out = {
        "v_min_kt": kt(d["v_min"]),
        "toss_kt": kt(d["toss"]),
        "v_y_kt": kt(d["v_y"]),
        "minimum_power_speed_kt": kt(d["minimum_power_speed"]),
        "oei_torque_pct": d["oei_torque_pct"],
        "hover_oge_torque_pct": d["power_curve"][0].torque_pct,
        "power_curve": [{"speed_kt": r.airspeed / units.KT,
                         "torque_pct": r.torque_pct if r.trimmed else None}
                        for r in d["power_curve"]],
    }
    if args.json:
        from mjroll import outputs

        _print_json(outputs.json_safe({**out, "provenance": _trim_provenance(args)}))
    else:
        rows = {k: v for k, v in out.items() if k != "power_curve"}
        print_table(rows, title=f"mjroll speeds: {args.weight_lb:g} lb, {args.altitude_ft:g} ft "
                                f"(one-engine contingency torque {out['oei_torque_pct']:.1f} %)")
        print("  level flight out of ground effect:")
        for p in out["power_curve"]:
            tq = "no trim" if p["torque_pct"] is None else f"{p['torque_pct']:6.1f} %"
            print(f"    {p['speed_kt']:5.0f} kt  {tq}")
    return 0


def cmd_power_curve(args) -> int:
    import numpy as np

    from mjroll import outputs, units
    from mjroll.plots import FIGURE_FORMATS, plot_power_curve

    if args.out is None and not args.json:
        raise InputError("power-curve: give --out FILE.png (.pdf, .svg) for the plot, "
                         "or --json for the numbers, or both")
    _conditions(args)  # range checks before anything is computed
    for h in args.wheel_heights_ft:
        _check_range("--wheel-heights-ft", h, 0.1, 1000, "ft")
    out = outputs.prepare_file(args.out, FIGURE_FORMATS) if args.out else None
    trimmer = _trimmer(args)
    speeds = np.arange(0.0, 121.0, 5.0) * units.KT
    curves = [{"label": "out of ground effect", "wheel_height_ft": None, "speed": speeds,
               "torque": np.array([r.torque_pct / 100 if r.trimmed else np.nan
                                   for r in trimmer.power_curve(speeds)])}]
    for h in args.wheel_heights_ft:
        res = trimmer.power_curve(speeds, wheel_height=h * units.FT)
        curves.append({"label": f"wheels {h:g} ft up", "wheel_height_ft": h, "speed": speeds,
                       "torque": np.array([r.torque_pct / 100 if r.trimmed else np.nan
                                           for r in res])})
    oei = trimmer.oei_torque_pct()
    path = None
    if out is not None:
        path = plot_power_curve(curves, out, ratings={"takeoff 100 %": 1.0,
                                                      f"OEI contingency {oei:.0f} %": oei / 100},
                                title=f"{_vehicle(args).label} level flight, "
                                      f"{args.weight_lb:g} lb, "
                                      f"{args.altitude_ft:g} ft")
    if args.json:
        _print_json(outputs.json_safe({
            "oei_torque_pct": oei,
            "takeoff_torque_pct": 100.0,
            "curves": [{"label": c["label"], "wheel_height_ft": c["wheel_height_ft"],
                        "points": [{"speed_kt": v / units.KT,
                                    "torque_pct": None if not np.isfinite(q) else 100.0 * q}
                                   for v, q in zip(c["speed"], c["torque"])]}
                       for c in curves],
            "plot_file": None if path is None else str(path),
            "provenance": _trim_provenance(args),
        }))
    else:
        print(f"wrote {path}")
    return 0
