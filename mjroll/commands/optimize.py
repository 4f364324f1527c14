"""``mjroll optimize``: the liftoff speed and CDP with the shortest continued takeoff
(``--objective cto``, :mod:`mjroll.optimize`) or required runway (``--objective runway``,
:mod:`mjroll.runway`)."""

from __future__ import annotations

import argparse
import json
import math
import sys

from mjroll.commands._help import command_help
from mjroll.commands._common import command_error
from mjroll.units import FT

__all__ = ['register', 'command']


def register(subparsers) -> argparse.ArgumentParser:
    """Add ``mjroll optimize`` to ``parser.add_subparsers()``; returns its sub-parser."""
    from mjroll.optimize_report import POINTS_FILE, RUNWAY_FIGURE, SUMMARY_FILE

    p = subparsers.add_parser(
        "optimize", help=command_help("optimize"),
        description="For each liftoff speed the optimal CDP height, then the best liftoff "
                    "speed. --objective cto (the paper's, default): below TOSS the CDP whose "
                    "path is tangent to 35 ft, at/above TOSS the CDP at 35 ft, and the "
                    "shortest continued-takeoff distance (Fig. 9). --objective runway: the "
                    "CDP with the shortest required runway of a Category A takeoff (the "
                    "longer of the rejected and the continued takeoff over every failure "
                    "point, FAR 29.53-29.62), balanced where the two cross.")
    p.add_argument("scenario", nargs="?", metavar="SCENARIO",
                   help="scenario file or built-in name (default: paper_fig5 for cto, "
                        "category_a for runway; runway takes a continued_takeoff too)")
    p.add_argument("--objective", default="cto", metavar="{cto,runway}",
                   help="cto: shortest continued-takeoff distance (default); runway: "
                        "shortest required runway (rejected or continued)")
    p.add_argument("--liftoff-speeds-kt", required=True, metavar="START:STOP:STEP",
                   help="liftoff speeds [kt], STOP included, e.g. 30:75:5")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key, as for 'mjroll run' (repeatable; not the "
                        "liftoff speed or CDP height, which the optimisation sets)")
    p.add_argument("--out", metavar="DIR",
                   help=f"write each finished speed to DIR/{POINTS_FILE} at once and the "
                        f"summary to DIR/{SUMMARY_FILE} (runway: also the figure "
                        f"DIR/{RUNWAY_FIGURE})")
    p.add_argument("--resume", action="store_true",
                   help=f"continue an interrupted run: skip the speeds already in "
                        f"DIR/{POINTS_FILE} (needs --out)")
    p.add_argument("--workers", type=int, metavar="N",
                   help="worker processes (default: as many as pay, up to the free cores; 1 runs in-process)")
    p.add_argument("--scheduler", metavar="ADDR",
                   help="a Dask scheduler address to run the speeds on instead of --workers "
                        "(tcp://host:8786), or 'local' / 'local:N' for a LocalCluster here")
    p.add_argument("--grid-only", action="store_true",
                   help="fly only the speeds given: do not add TOSS when they span it")
    g = p.add_argument_group("runway objective search (coarser is faster)")
    g.add_argument("--cdp-scan-ft", metavar="H1,H2,...",
                   help="CDP heights [ft] flown first, 15 to 300, the searched range is "
                        "theirs (default: 15,25,35,50,70,95,125,160,200,250,300)")
    g.add_argument("--cdp-tol-ft", type=float, metavar="FT",
                   help="final bracket on the optimal CDP height [ft] (default 2)")
    g.add_argument("--spacing-s", type=float, metavar="S",
                   help="failure points of the check at the optimum every S seconds "
                        "(default 1)")
    g.add_argument("--dense-spacing-s", type=float, metavar="S",
                   help="... and every S seconds near the CDP (default 0.25)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(func=command)
    return p


_SET_BY_OPTIMISATION = ("procedure.liftoff_speed", "procedure.cdp_height")


def _check_set(items) -> list[str]:
    from mjroll.optimize_report import OptimizeError

    out = []
    for item in items or ():
        key = str(item).split("=", 1)[0].strip()
        if key.startswith(_SET_BY_OPTIMISATION):
            raise OptimizeError(f"--set {item}: the optimisation sets the liftoff speed and the "
                                f"CDP height itself; give the speeds with --liftoff-speeds-kt")
        out.append(str(item))
    return out


_RUNWAY_OPTIONS = ("cdp_scan_ft", "cdp_tol_ft", "spacing_s", "dense_spacing_s")


def _check_objective(args) -> str:
    from mjroll.optimize_report import OBJECTIVES, OptimizeError

    objective = args.objective
    if objective not in OBJECTIVES:
        raise OptimizeError(f"--objective {objective!r}: allowed: {', '.join(OBJECTIVES)}")
    if objective != "runway":
        for name in _RUNWAY_OPTIONS:
            if getattr(args, name, None) is not None:
                raise OptimizeError(f"--{name.replace('_', '-')}: a setting of the runway "
                                    f"search; it needs --objective runway")
    if args.workers is not None and args.scheduler is not None:
        raise OptimizeError("give --workers or --scheduler, not both")
    return objective


def _in_range(option, value, lo, hi, unit):
    from mjroll.optimize_report import OptimizeError

    if not (math.isfinite(value) and lo <= value <= hi):
        raise OptimizeError(f"{option} {value:g}: allowed {lo:g} to {hi:g} {unit}")
    return value


def _runway_search(args) -> dict:
    """The keyword arguments of :func:`mjroll.runway.optimal_cdp_for_runway` the command
    line sets (SI); the defaults are the module's."""
    from mjroll import runway
    from mjroll.optimize_report import OptimizeError

    search = {}
    if args.cdp_scan_ft is not None:
        bad = OptimizeError(f"--cdp-scan-ft {args.cdp_scan_ft!r}: expected at least two "
                            f"comma-separated heights from {runway.MIN_CDP / FT:g} to 300 ft, "
                            f"e.g. 35,70,125")
        try:
            heights = sorted({float(h) for h in args.cdp_scan_ft.split(",") if h.strip()})
        except ValueError:
            raise bad from None
        if len(heights) < 2 or not all(math.isfinite(h) and runway.MIN_CDP / FT - 1e-9 <= h
                                       <= 300.0 for h in heights):
            raise bad
        search["scan"] = tuple(h * FT for h in heights)
        search["lo"], search["hi"] = heights[0] * FT, heights[-1] * FT
    if args.cdp_tol_ft is not None:
        search["tol"] = _in_range("--cdp-tol-ft", args.cdp_tol_ft, 0.1, 100.0, "ft") * FT
    if args.spacing_s is not None:
        search["spacing"] = _in_range("--spacing-s", args.spacing_s, 0.1, 10.0, "s")
    if args.dense_spacing_s is not None:
        search["dense_spacing"] = _in_range("--dense-spacing-s", args.dense_spacing_s, 0.05,
                                            10.0, "s")
    return search


def command(args) -> int:
    """Run ``mjroll optimize`` from parsed arguments.

    With ``--out DIR`` each finished liftoff speed is appended to ``DIR/points.jsonl`` at
    once (:func:`points_file`) and the summary is written to ``DIR/optimize.json`` at the
    end (atomically), with ``--objective runway`` also the figure
    ``DIR/runway_optimum.png``; ``--resume`` skips the speeds already in
    ``DIR/points.jsonl``. Ctrl-C stops the workers at once and keeps the finished speeds.
    The input and the output folder are checked before anything is flown.

    Returns
    -------
    int
        0 when every speed has a result (whatever its status); 2 for bad input or an
        unusable output (one line ``mjroll: error: ...`` on stderr); 1 when a worker died.
        Ctrl-C raises ``KeyboardInterrupt`` for ``mjroll.cli.main`` (status 130).
    """
    from mjroll import config, executor, outputs, runway
    from mjroll.optimize import (
        _scenario_path, DEFAULT_SCENARIOS, optimize_liftoff_speed, OptimizeError,
        parse_speed_range, POINTS_FILE, points_file, points_for_output, run_fingerprint,
        RUNWAY_FIGURE, runway_points_for_output, scenario_toss, SUMMARY_FILE
    )

    debug = getattr(args, "debug", False)
    out_dir = None
    try:
        objective = _check_objective(args)
        speeds = parse_speed_range(args.liftoff_speeds_kt)
        overrides = _check_set(args.set)
        path = _scenario_path(args.scenario or DEFAULT_SCENARIOS[objective])
        scenario = config.load_scenario(path, overrides=overrides)
        search = _runway_search(args) if objective == "runway" else {}
        if args.resume and not args.out:
            raise OptimizeError("--resume needs --out DIR (the folder of the run to resume)")
        if args.out:
            out_dir = outputs.prepare_dir(args.out)
            if (out_dir / POINTS_FILE).exists() and not args.resume:
                raise OptimizeError(f"{out_dir / POINTS_FILE}: exists; use --resume to continue "
                                    f"that run, or another --out")
        prov = outputs.provenance(scenario, overrides=overrides)
        if objective == "runway":
            scenario = runway.category_a_scenario(scenario)
            toss = runway.scenario_toss(scenario, speeds[0])
            fingerprint_search = dict(search, objective="runway", toss=toss)
        else:
            # Without --set the scenario file is flown as before; with it the loaded scenario.
            base = scenario if overrides else path
            toss = scenario_toss(base, speeds[0])
            fingerprint_search = {"toss": toss}
        run_options = {"bar": False if (args.quiet or args.json) else None,
                       "label": "optimize", "unit": "liftoff speeds"}
        if args.scheduler:
            run_options["scheduler"] = args.scheduler
        if out_dir is not None:
            run_options["results"] = points_file(out_dir, run_fingerprint(prov, fingerprint_search),
                                                 prov, resume=args.resume, objective=objective)
        try:
            if objective == "runway":
                result = runway.optimize_runway(scenario, speeds, workers=args.workers,
                                                toss=toss, include_toss=not args.grid_only,
                                                run_options=run_options, **search)
            else:
                result = optimize_liftoff_speed(base, speeds, workers=args.workers,
                                                progress=False, include_toss=not args.grid_only,
                                                run_options=run_options, toss=toss)
        except KeyboardInterrupt:
            if out_dir is not None:
                try:
                    done = len(executor.read_jsonl(out_dir / POINTS_FILE))
                except (executor.ResultsFileError, OSError):
                    done = "?"
                print(f"mjroll optimize: interrupted; {done} finished speeds are in "
                      f"{out_dir / POINTS_FILE}: rerun with --resume", file=sys.stderr)
            raise
    except (OptimizeError, runway.RunwayError, config.ScenarioError, outputs.OutputError,
            executor.ResultsFileError, executor.ExecutorError, executor.WorkerError) as err:
        hint = "; the finished speeds are kept: rerun with --resume" if out_dir else ""
        return command_error(err, debug=debug, hint=hint)
    if objective == "runway":
        out = runway_points_for_output(result)
        out["recognition_time_s"] = scenario.engine_failure.recognition_time
    else:
        out = points_for_output(result)
    out["provenance"] = prov
    if out_dir is not None:
        try:
            outputs.atomic_write_text(out_dir / SUMMARY_FILE,
                                      json.dumps(out, indent=2, allow_nan=False) + "\n")
            if objective == "runway":
                from mjroll.plots import plot_runway_optimum

                plot_runway_optimum(result, out_dir / RUNWAY_FIGURE)
        except outputs.OutputError as err:
            print(f"mjroll: error: {err}", file=sys.stderr)
            return 2
    if args.json:
        json.dump(out, sys.stdout, allow_nan=False)
        sys.stdout.write("\n")
        return 0
    if objective == "runway":
        _print_runway(out, path, out_dir)
        return 0
    added = ("; added to the speeds: the optimum at or above TOSS is at TOSS"
             if out["toss_added"] else "")
    print(f"mjroll optimize: {path} (TOSS {out['toss_kt']:.1f} kt{added})")
    print(f"  {'V_LO [kt]':>9}  {'CDP [ft]':>8}  {'CTO [ft]':>8}  status")
    for p in out["points"]:
        cdp = "-" if p["optimal_cdp_height_ft"] is None else f"{p['optimal_cdp_height_ft']:.1f}"
        cto = "-" if p["cto_distance_ft"] is None else f"{p['cto_distance_ft']:.0f}"
        print(f"  {p['liftoff_speed_kt']:9.1f}  {cdp:>8}  {cto:>8}  {p['status']}")
    for o in out["optimum"]:
        tag = " (shortest)" if o["overall"] else ""
        print(f"  optimum {o['regime']}: {o['liftoff_speed_kt']:.1f} kt, CDP "
              f"{o['optimal_cdp_height_ft']:.1f} ft, CTO {o['cto_distance_ft']:.0f} ft{tag}")
    if out_dir is not None:
        print(f"  wrote {out_dir / SUMMARY_FILE} and {out_dir / POINTS_FILE}")
    print(f"  ({out['wall_time_s']:.0f} s wall)")
    return 0


def _print_runway(out, path, out_dir) -> None:
    """The table of ``mjroll optimize --objective runway`` (from its JSON form)."""
    from mjroll.optimize_report import POINTS_FILE, RUNWAY_FIGURE, SUMMARY_FILE

    def f(value, spec):
        return "-" if value is None else format(value, spec)

    added = "; added to the speeds" if out["toss_added"] else ""
    print(f"mjroll optimize --objective runway: {path} (TOSS {f(out['toss_kt'], '.1f')} kt"
          f"{added}; recognition time {out['recognition_time_s']:g} s)")
    print(f"  {'V_LO [kt]':>9}  {'CDP [ft]':>8}  {'RTO [ft]':>8}  {'CTO [ft]':>8}  "
          f"{'runway [ft]':>11}  {'limited by':<10}  status")
    for p in out["points"]:
        print(f"  {p['liftoff_speed_kt']:9.1f}  {f(p['optimal_cdp_height_ft'], '8.1f')}  "
              f"{f(p['rto_distance_ft'], '8.0f')}  {f(p['cto_distance_ft'], '8.0f')}  "
              f"{f(p['required_runway_ft'], '11.0f')}  {p['limited_by'] or '-':<10}  "
              f"{p['status']}")
    for p in out["points"]:
        for note in p["notes"]:
            print(f"  note {p['liftoff_speed_kt']:.1f} kt: {note}")
    o = out["optimum"]
    if o is None:
        print("  no optimum: no liftoff speed has a safe procedure")
    else:
        how = ("balanced: the rejected and the continued takeoff need the same distance"
               if o["balanced"] else
               f"not balanced: the {'continued' if o['limited_by'] == 'cto' else 'rejected'}"
               f" takeoff sets it")
        print(f"  optimum: {o['liftoff_speed_kt']:.1f} kt, CDP {o['optimal_cdp_height_ft']:.1f} "
              f"ft, required runway {o['required_runway_ft']:.0f} ft (RTO "
              f"{o['rto_distance_ft']:.0f} ft, CTO {o['cto_distance_ft']:.0f} ft; {how})")
    if out_dir is not None:
        print(f"  wrote {out_dir / SUMMARY_FILE}, {out_dir / POINTS_FILE} and "
              f"{out_dir / RUNWAY_FIGURE}")
    print(f"  ({out['wall_time_s']:.0f} s wall)")
