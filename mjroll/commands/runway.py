"""``mjroll runway``: the required runway of a Category A takeoff, an engine failure at
every point (:mod:`mjroll.runway`)."""

from __future__ import annotations

import math

from mjroll.commands._help import command_help

__all__ = ['register', 'command']


def register(subparsers):
    """Add ``mjroll runway`` to ``parser.add_subparsers()``; returns its sub-parser."""
    from mjroll.runway_required import FIGURE_FILE, RESULT_FILE, SPACING

    p = subparsers.add_parser(
        "runway", help=command_help("runway"),
        description="Fly the engine failure at a grid of points along the all-engines path "
                    "(every second from brake release to past the CDP, densely just before it): "
                    "recognised before the CDP the takeoff is rejected and the aircraft braked "
                    "to a stop, at or after it continued (FAR 29.53-29.62). The required "
                    "runway is the largest distance needed.")
    p.add_argument("scenario", nargs="?", metavar="SCENARIO",
                   help="continued_takeoff or category_a_takeoff scenario (default: category_a)")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key, as for 'mjroll run' (repeatable)")
    p.add_argument("--spacing-s", type=float, default=SPACING, metavar="S",
                   help=f"failure points every S seconds (default {SPACING:g})")
    p.add_argument("--out", metavar="DIR",
                   help=f"write DIR/{RESULT_FILE} and the exposure figure DIR/{FIGURE_FILE}")
    p.add_argument("--workers", type=int, metavar="N",
                   help="worker processes (default: as many as pay, up to the free cores; 1 runs in-process)")
    p.add_argument("--scheduler", metavar="ADDR", help="a Dask scheduler address instead (tcp://host:8786), or 'local' / "
                        "'local:N' for a LocalCluster here")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(func=command)
    return p


def command(args) -> int:
    """Run ``mjroll runway`` from parsed arguments (0 done, whatever the verdict; 2 bad input)."""
    import json
    import sys
    from functools import partial

    from mjroll import config, executor, outputs, sim
    from mjroll.runway import (
        _load, category_a_scenario, FIGURE_FILE, required_runway, RESULT_FILE, result_for_output,
        RunwayError
    )
    from mjroll.executor import map_jobs

    out_dir = None
    try:
        scenario = _load(args.scenario or "category_a", args.set or ())
        if not (math.isfinite(args.spacing_s) and 0.1 <= args.spacing_s <= 10.0):
            raise RunwayError(f"--spacing-s {args.spacing_s:g}: allowed 0.1 to 10 s")
        if args.workers is not None and args.scheduler is not None:
            raise RunwayError("give --workers or --scheduler, not both")
        if args.out:
            out_dir = outputs.prepare_dir(args.out)
        options = {"bar": False if (args.quiet or args.json) else None, "label": "runway",
                   "unit": "failure points"}
        if args.scheduler:
            options["scheduler"] = args.scheduler
        res = required_runway(scenario, workers=args.workers, spacing=args.spacing_s,
                              map_jobs=partial(map_jobs, **options))
    except (RunwayError, config.ScenarioError, outputs.OutputError,
            executor.ExecutorError) as err:
        if getattr(args, "debug", False):
            raise
        print(f"mjroll: error: {config._one_line(err)}", file=sys.stderr)
        return 2
    doc = result_for_output(res)
    doc["torques"] = sim.scenario_torques(category_a_scenario(scenario))
    doc["provenance"] = outputs.provenance(scenario, overrides=args.set or ())
    doc = outputs.json_safe(doc)
    if out_dir is not None:
        outputs.atomic_write_text(out_dir / RESULT_FILE, json.dumps(doc, indent=2) + "\n")
        from mjroll.plots import plot_exposure

        plot_exposure(res, out_dir / FIGURE_FILE)
    if args.json:
        sys.stdout.write(json.dumps(doc) + "\n")
        return 0
    print(f"mjroll runway: {res['name']} ({res['scenario']})")
    print(f"  V_LO {doc['liftoff_speed_kt']:.1f} kt, CDP {doc['cdp_height_ft']:.0f} ft, "
          f"recognition time {doc['recognition_time_s']:g} s, CDP reached at "
          f"{doc['cdp_time_s'] if doc['cdp_time_s'] is None else round(doc['cdp_time_s'], 2)} s")
    print(f"  {'t [s]':>7} {'x [ft]':>7} {'h [ft]':>7} {'V [kt]':>7}  {'decision':<9} "
          f"{'needed [ft]':>11}  outcome")
    for p in doc["failures"]:
        def f(v, spec):
            return "-" if v is None else format(v, spec)
        print(f"  {f(p['time_s'], '7.2f')} {f(p['distance_ft'], '7.0f')} "
              f"{f(p['height_ft'], '7.1f')} {f(p['airspeed_kt'], '7.1f')}  "
              f"{p['decision'] or '-':<9} {f(p['distance_needed_ft'], '11.0f')}  {p['outcome']}")
    verdict = (f"required runway {doc['required_runway_ft']:.0f} ft, set by the "
               f"{doc['critical_case'].upper()} of a failure at "
               f"{doc['critical_failure']['time_s']:.2f} s" if doc["required_runway_ft"]
               is not None else "no required runway: the procedure is not safe")
    print(f"  {verdict}")
    print(f"  longest rejected takeoff {doc['rto_distance_ft'] or float('nan'):.0f} ft, "
          f"longest continued takeoff {doc['cto_distance_ft'] or float('nan'):.0f} ft")
    for note in doc["notes"]:
        print(f"  note: {note}")
    if out_dir is not None:
        print(f"  wrote {out_dir / RESULT_FILE} and {out_dir / FIGURE_FILE}")
    return 0
