"""Command line: ``mjroll run | validate | scenarios | trim | speeds | power-curve | plot``
(and ``sweep``, ``render``, ``optimize``, ``figures``, ``runway``, ``chart``, ``max-weight``).

Every command that prints a table also takes ``--json`` (one JSON object on stdout); every
JSON result carries ``"provenance"`` (:func:`mjroll.outputs.provenance`: mjroll version,
scenario file and SHA-256, overrides, resolved conditions). Bad input gives one line on
stderr naming the file, key, value and what is allowed, and exit status 2; so does an
output path that cannot be used (``mjroll: error: PATH: CAUSE``), which is checked before
the simulation starts. A run whose simulation fails ends with a stated outcome (exit
status 0 with ``outcome`` != ``success`` reported, or 3 with ``--strict``). Tracebacks are
shown only with ``--debug``.

Exit status: 0 done; 1 internal error; 2 bad input or unusable output; 3 failed outcome
with ``--strict``; 130 interrupted (Ctrl-C; partial files are removed, finished sweep and
optimisation points are kept); 141 stdout closed early (``mjroll run --json | head``):
the output files are complete, nothing more is printed and there is no traceback (141 =
128 + SIGPIPE, what a shell reports for a program killed by a broken pipe).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

DEFAULT_SCENARIO = "paper_fig5"
DEFAULT_NOTE = (
    "default scenario: 'paper_fig5' (the paper's continued takeoff: 21,000 lb, sea level ISA, "
    "liftoff at 45 KTAS, engine failure at the 74-ft decision point)"
)

# The figures printed first for a takeoff (the rest is in summary.json).
TAKEOFF_KEYS = (
    "outcome", "reason", "warnings", "decision", "liftoff_distance_ft", "cdp_distance_ft",
    "cto_distance_ft", "takeoff_distance_ft", "rto_distance_ft", "time_s",
    "partial_liftoff_distance_ft", "partial_cto_distance_ft", "partial_takeoff_distance_ft",
    "engine_failure_distance_ft", "engine_failure_height_ft", "engine_failure_airspeed_kt",
    "engine_failure_time_s", "recognition_time_s", "touchdown_sink_rate_ft_s",
    "min_wheel_height_ft", "min_wheel_height_wheel",
    "max_climb_rate_fpm", "min_climb_rate_fpm", "final_climb_rate_fpm", "max_lateral_drift_ft",
    "toss_kt", "v_min_kt", "v_y_kt", "liftoff_speed_kt", "cdp_height_ft",
    "ground_roll_torque_pct", "takeoff_torque_pct", "takeoff_torque_available_pct",
    "oei_torque_pct", "oei_torque_available_pct", "min_rotor_speed_pct",
    "check_floor_15ft", "check_toss_reached", "check_end_reached", "check_end_held",
    "check_contingency_2p5min", "simulated_time_s", "wall_time_s", "real_time_factor",
)


from mjroll.errors import InputDataError  # noqa: E402 (the one input-error base)


class InputError(InputDataError):
    """A bad command-line value: the message names the option, the value and what is allowed."""


def _check_range(option: str, value: float, low: float, high: float, unit: str) -> float:
    import math

    if not (math.isfinite(value) and low <= value <= high):
        raise InputError(f"{option} {value:g}: allowed {low:g} to {high:g} {unit}")
    return value

EXIT_BAD_INPUT = 2
EXIT_FAILED_OUTCOME = 3
EXIT_INTERRUPTED = 130
EXIT_BROKEN_PIPE = 141


def _resolve_scenario(arg: str | None):
    """A path if it exists or looks like one, else the name of a built-in scenario."""
    from mjroll import config

    if arg is None:
        return config.builtin_scenario_path(DEFAULT_SCENARIO), True
    p = Path(arg)
    if p.suffix in (".yaml", ".yml") or p.exists() or "/" in arg:
        return p, False
    return config.builtin_scenario_path(arg), False


def _format_value(value) -> str:
    if isinstance(value, float):
        if value != 0 and (abs(value) >= 1e5 or abs(value) < 1e-3):
            return f"{value:.4g}"
        return f"{value:.4f}".rstrip("0").rstrip(".") if abs(value) < 10 else f"{value:.2f}"
    return str(value)


def print_table(rows: dict, title: str | None = None, file=None) -> None:
    """Print a two-column table of key/value pairs (nested mappings are left out)."""
    file = sys.stdout if file is None else file
    if title:
        print(title, file=file)
    rows = {k: v for k, v in rows.items() if not isinstance(v, dict)}
    width = max((len(k) for k in rows), default=0)
    for key, value in rows.items():
        print(f"  {key:<{width}}  {_format_value(value)}", file=file)


def _print_json(obj) -> None:
    json.dump(obj, sys.stdout, allow_nan=False)
    sys.stdout.write("\n")


def cmd_run(args) -> int:
    from mjroll import config, outputs, sim

    path, is_default = _resolve_scenario(args.scenario)
    scenario = config.load_scenario(path, overrides=args.set or ())
    sim.check_runnable(scenario)  # the pilot and its gains, before any folder is made
    # Check the output folder before the (possibly long) simulation; the default folder
    # name is a slug of the scenario name, so no name can write outside runs/.
    out_dir = outputs.prepare_dir(args.out if args.out
                                  else Path("runs") / outputs.safe_name(scenario.name))
    if is_default and not args.json:
        print(DEFAULT_NOTE, file=sys.stderr)
    progress = None
    if not args.json and not args.quiet and sys.stderr.isatty():
        def progress(t, t_max):
            print(f"\r  simulating: {t:6.1f} / {t_max:.0f} s", end="", file=sys.stderr, flush=True)
    result = sim.run(scenario, progress=progress)
    if progress is not None:
        print(file=sys.stderr)
    prov = outputs.provenance(scenario, overrides=args.set or ())
    summary_path, history_path = sim.write_outputs(result, out_dir, provenance=prov)
    summary = sim.summary_for_output(result.summary)
    summary["provenance"] = prov
    if args.json:
        _print_json(outputs.json_safe(summary))
    else:
        title = f"mjroll run: {scenario.name} ({scenario.source})"
        if scenario.procedure.kind in ("continued_takeoff", "all_engines_takeoff",
                                       "category_a_takeoff"):
            rows = {k: summary[k] for k in TAKEOFF_KEYS if k in summary}
            print_table(rows, title=title)
            print(f"  (all {len(summary) - 1} figures in {summary_path})")
        else:
            print_table(summary, title=title)
        print(f"  wrote {summary_path} and {history_path}")
    if args.strict and result.outcome not in ("success", "stopped"):
        return EXIT_FAILED_OUTCOME
    return 0


def cmd_validate(args) -> int:
    from mjroll import config, vehicle_check

    path, _ = _resolve_scenario(args.scenario)
    scenario = config.load_scenario(path, overrides=args.set or ())
    # the whole vehicle: manifest, MJCF names, force, gear and gains data
    vehicle_check.check_scenario(scenario)
    from mjroll import sim

    sim.check_runnable(scenario)  # what run would refuse before simulating: pilot, gains
    if args.json:
        _print_json({"valid": True, "file": str(path), "name": scenario.name,
                     "procedure": scenario.procedure.kind})
    else:
        print(f"{path}: ok ({scenario.name}, procedure {scenario.procedure.kind})")
    return 0


def cmd_scenarios(args) -> int:
    from mjroll import config

    names = config.list_builtin_scenarios()
    if args.json:
        _print_json({"scenarios": list(names)})
    else:
        for name in names:
            print(name)
    return 0


def _conditions(args):
    """SI (gross mass, pressure altitude, temperature or None) of --weight-lb ... --oat-c."""
    from mjroll import units, vehicles

    try:
        spec = vehicles.vehicle_spec(getattr(args, "vehicle", None) or vehicles.DEFAULT_VEHICLE)
    except vehicles.VehicleError as exc:
        raise InputError(f"--vehicle {args.vehicle}: {exc}") from None
    weight = _check_range("--weight-lb", args.weight_lb, spec.min_gross_mass / units.LB,
                          spec.max_gross_mass / units.LB, "lb")
    altitude = _check_range("--altitude-ft", args.altitude_ft, -1000, 15000, "ft")
    temperature = None
    if args.oat_c is not None:
        temperature = _check_range("--oat-c", args.oat_c, -50, 55, "degC") + units.ZERO_CELSIUS
    return weight * units.LB, altitude * units.FT, temperature


def _trim_provenance(args) -> dict:
    """Provenance of a trim result: no scenario; wind and runway slope do not apply."""
    from mjroll import outputs

    return outputs.provenance(conditions=outputs.conditions(*_conditions(args)))


def _trimmer(args):
    from mjroll.trim import Trimmer

    return Trimmer(*_conditions(args), model=getattr(args, "vehicle", None))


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

    speed = _check_range("--speed-kt", args.speed_kt, 0, 150, "kt")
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
                                title=f"AH-64A level flight, {args.weight_lb:g} lb, "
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


def _read_history(path):
    """history.csv (suffixed units) back into SI arrays."""
    import csv

    import numpy as np

    from mjroll.sim import HISTORY_CHANNELS

    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    if not rows:
        raise InputError(f"{path}: no samples")
    hist = {}
    for name, column, factor, _ in HISTORY_CHANNELS:
        if column in rows[0]:
            hist[name] = np.array([float(r[column]) if r[column] != "" else np.nan for r in rows]) * factor
    hist["phase"] = np.array([r.get("phase", "") for r in rows])
    return hist


def cmd_plot(args) -> int:
    from mjroll import outputs, units
    from mjroll.plots import FIGURE_FORMATS, plot_takeoff

    run_dir = Path(args.run_dir)
    history_path = run_dir / "history.csv"
    if not history_path.is_file():
        raise InputError(f"{run_dir}: no history.csv (write one with mjroll run --out {run_dir})")
    out = outputs.prepare_file(args.out if args.out else run_dir / "takeoff.png", FIGURE_FORMATS)
    hist = _read_history(history_path)
    toss = cdp = None
    summary_path = run_dir / "summary.json"
    title = run_dir.name
    if summary_path.is_file():
        s = json.loads(summary_path.read_text())
        toss = s.get("toss_kt") and s["toss_kt"] * units.KT
        cdp = s.get("cdp_height_ft") and s["cdp_height_ft"] * units.FT
        title = s.get("scenario", title)
    path = plot_takeoff(hist, out, title=title, toss=toss, cdp_height=cdp)
    print(f"wrote {path}")
    return 0


def _add_condition_args(p):
    p.add_argument("--vehicle", default=None, metavar="NAME",
                   help="bundled vehicle (default: apache)")
    p.add_argument("--weight-lb", type=float, required=True, help="gross weight [lb]")
    p.add_argument("--altitude-ft", type=float, default=0.0, help="pressure altitude [ft] (default 0)")
    p.add_argument("--oat-c", type=float, default=None, help="outside air temperature [degC] (default ISA)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="mjroll",
        description="Helicopter roll-on takeoff simulation with one engine failing (MuJoCo).",
    )
    parser.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    import mjroll

    parser.add_argument("--version", action="version", version=f"mjroll {mjroll.__version__}")
    parser.add_argument("--allow-pilot-code", action="store_true",
                        help="allow a scenario's pilot.controller to name a 'module:Class' "
                             "to import and run (code named in a data file; off by default)")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("run", help="run a scenario and write summary.json and history.csv")
    p.add_argument("scenario", nargs="?", help=f"scenario file or built-in name (default: {DEFAULT_SCENARIO})")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key, e.g. --set procedure.tow_speed_kt=5 (repeatable)")
    p.add_argument("--out", metavar="DIR", help="output folder (default: runs/<scenario name>)")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.add_argument("--strict", action="store_true", help=f"exit {EXIT_FAILED_OUTCOME} unless the outcome is success")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("validate", help="check a scenario file")
    p.add_argument("scenario")
    p.add_argument("--set", action="append", metavar="KEY=VALUE")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("scenarios", help="list the built-in scenarios")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_scenarios)

    p = sub.add_parser("trim", help="steady trim: controls, attitude and torque")
    _add_condition_args(p)
    p.add_argument("--speed-kt", type=float, required=True, help="true airspeed [kt]")
    p.add_argument("--climb-fpm", type=float, default=0.0, help="climb rate [ft/min] (default 0)")
    p.add_argument("--wheel-height-ft", type=float, default=None,
                   help="wheel height above the runway [ft] (default: out of ground effect)")
    p.set_defaults(func=cmd_trim)

    p = sub.add_parser("speeds", help="V_MIN, TOSS, V_Y and the level-flight power curve")
    _add_condition_args(p)
    p.set_defaults(func=cmd_speeds)

    p = sub.add_parser("power-curve", help="torque required against airspeed (plot and/or JSON)")
    _add_condition_args(p)
    p.add_argument("--out", metavar="FILE.png",
                   help="plot file: .png, .pdf or .svg (needed unless --json)")
    p.add_argument("--wheel-heights-ft", type=lambda t: [float(v) for v in t.split(",") if v],
                   default=[5.0, 15.0, 30.0], help="comma-separated wheel heights [ft] (default 5,15,30)")
    p.set_defaults(func=cmd_power_curve)

    p = sub.add_parser("plot", help="draw a run's time histories (the paper's Fig. 5 layout)")
    p.add_argument("run_dir", metavar="RUN_DIR", help="folder written by mjroll run --out")
    p.add_argument("--out", metavar="FILE.png",
                   help="plot file: .png, .pdf or .svg (default: RUN_DIR/takeoff.png)")
    p.set_defaults(func=cmd_plot)

    from mjroll import sweep
    sweep.register(sub)  # mjroll sweep SPEC.yaml -> sweep.command
    from mjroll import render  # sets MUJOCO_GL=egl before mujoco loads
    render.register(sub)  # mjroll render [SCENARIO] --out FILE.mp4 -> render.command
    from mjroll import figures, optimize
    optimize.register(sub)  # mjroll optimize [SCENARIO] --liftoff-speeds-kt A:B:S -> optimize.command
    figures.register(sub)  # mjroll figures --out DIR -> figures.command
    from mjroll import runway
    runway.register(sub)  # mjroll runway [SCENARIO] -> runway.command
    from mjroll import chart
    chart.register(sub)  # mjroll chart [SPEC.yaml] --weights-lb LIST ... -> chart.command
    chart.register_max_weight(sub)  # mjroll max-weight --runway-ft L ... -> chart.max_weight_command
    return parser


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that the interpreter's last flush cannot fail again."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
"""Thread-pool sizes the command line sets to 1 unless the user set them (see
:func:`_cap_blas_threads`)."""


def _cap_blas_threads() -> None:
    """One BLAS/OpenMP thread unless the environment says otherwise.

    mjroll's linear algebra works on 3- to 6-element arrays, which never profit from BLAS
    threads; but numpy's and scipy's OpenBLAS each start a pool at import whose idle workers
    spin, which cost a whole ``mjroll run`` 0.35-0.45 s of CPU time (10-11 %) on the 2-core
    machines, with the same outputs (measured: ``benchmarks/whole_process.py``, cut a) and
    take a core from the other processes of a sweep. It has to happen before numpy is first
    imported; worker processes inherit it. A value the user set is kept.
    """
    import os

    for name in BLAS_THREAD_VARIABLES:
        os.environ.setdefault(name, "1")


def main(argv=None) -> int:
    _cap_blas_threads()  # before build_parser: the subcommand modules import numpy
    parser = build_parser()
    args = parser.parse_args(argv)
    from mjroll.outputs import OutputError
    from mjroll.sim import NotAvailableError

    if getattr(args, "allow_pilot_code", False):
        from mjroll import pilots

        pilots.allow_code()  # also for the worker processes this run starts
    try:
        code = args.func(args)
        sys.stdout.flush()  # a closed pipe shows here, not in the interpreter's exit
        return code
    except BrokenPipeError:  # stdout closed early (| head): the files are complete
        _silence_stdout()
        return EXIT_BROKEN_PIPE
    except (InputDataError, NotAvailableError, OutputError) as err:  # every input error: one line
        if args.debug:
            raise
        print(f"mjroll: error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("mjroll: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as err:  # last resort: a clear line, never a traceback
        if args.debug:
            raise
        print(f"mjroll: internal error: {type(err).__name__}: {err} (rerun with --debug for details)",
              file=sys.stderr)
        return 1


def console_main() -> None:
    """The ``mjroll`` command: :func:`main`, then an immediate exit.

    Everything a command writes is complete and closed when :func:`main` returns (outputs
    are written atomically, worker pools are shut down), so the interpreter's finalisation,
    which tears down numba's and MuJoCo's modules one by one and costs about 0.35 s of CPU
    (``benchmarks/whole_process.py``), is skipped: the streams are flushed and the process
    exits with the command's status. ``main()`` itself (tests, the Python API) returns
    normally.
    """
    import os

    code = main()
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (BrokenPipeError, ValueError, OSError):
        pass
    os._exit(int(code or 0))


if __name__ == "__main__":
    console_main()
