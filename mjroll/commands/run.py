"""``mjroll run``, ``mjroll validate`` and ``mjroll scenarios``."""

from __future__ import annotations

import sys
from pathlib import Path

from mjroll.commands._help import command_help
from mjroll.commands._common import (
    DEFAULT_NOTE, DEFAULT_SCENARIO, EXIT_FAILED_OUTCOME, _print_json, _resolve_scenario,
    print_table,
)

__all__ = ["register", "cmd_run", "cmd_validate", "cmd_scenarios", "TAKEOFF_KEYS"]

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


def register(sub) -> None:
    """Add ``run``, ``validate`` and ``scenarios`` to ``parser.add_subparsers()``."""
    p = sub.add_parser("run", help=command_help("run"))
    p.add_argument("scenario", nargs="?", help=f"scenario file or built-in name (default: {DEFAULT_SCENARIO})")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key, e.g. --set procedure.tow_speed_kt=5 (repeatable)")
    p.add_argument("--out", metavar="DIR", help="output folder (default: runs/<scenario name>)")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.add_argument("--strict", action="store_true", help=f"exit {EXIT_FAILED_OUTCOME} unless the outcome is success")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("validate", help=command_help("validate"))
    p.add_argument("scenario")
    p.add_argument("--set", action="append", metavar="KEY=VALUE")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("scenarios", help=command_help("scenarios"))
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_scenarios)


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
        if sim.procedure_class(scenario.procedure.kind).is_takeoff:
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
    from mjroll.runnable import check_runnable  # not mjroll.sim: no loop, no MuJoCo

    check_runnable(scenario)  # what run would refuse before simulating: pilot, gains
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
