"""``mjroll chart`` and ``mjroll max-weight``: the flight-manual chart of a Category A
scenario and the heaviest weight that fits a runway (:mod:`mjroll.chart`)."""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

from mjroll.chart_spec import CSV_FILE, DEFAULT_STEP_LB, HTML_FILE, JSON_FILE, JSONL_FILE
from mjroll.commands._help import command_help
from mjroll.commands._common import command_error

__all__ = ["register", "register_chart", "register_max_weight", "command", "max_weight_command", "max_weight_spec"]


def _table(rows: list[dict], file=None) -> None:
    file = file or sys.stdout

    def f(v, spec):
        width = int(spec.split(".")[0]) if spec[0].isdigit() else 0
        return "-".rjust(width) if v is None else format(v, spec)

    print(f"  {'W [lb]':>7} {'Hp [ft]':>7} {'OAT [C]':>7} {'TOSS':>5} {'V_LO':>5} "
          f"{'CDP [ft]':>8} {'RTO [ft]':>8} {'CTO [ft]':>8} {'runway [ft]':>11} {'crit':>4}  "
          f"status", file=file)
    for c in rows:
        print(f"  {f(c['gross_weight_lb'], '7.0f')} {f(c['pressure_altitude_ft'], '7.0f')} "
              f"{f(c['oat_c'], '7.1f')} {f(c['toss_kt'], '5.1f')} "
              f"{f(c['optimal_liftoff_speed_kt'], '5.1f')} {f(c['optimal_cdp_height_ft'], '8.0f')} "
              f"{f(c['rto_distance_ft'], '8.0f')} {f(c['cto_distance_ft'], '8.0f')} "
              f"{f(c['required_runway_ft'], '11.0f')} {c['critical_case'] or '-':>4}  "
              f"{c['status']}", file=file)


def _add_run_options(p):
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key for every condition (repeatable), or a search "
                        "setting: search.liftoff_speeds_kt=[40,45,50], search.lowest_cto=false, ...")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--workers", type=int, metavar="N",
                   help="worker processes (default: as many as pay, up to the free cores; 1 runs in-process)")
    p.add_argument("--scheduler", metavar="ADDR",
                   help="a Dask scheduler address instead of --workers (tcp://host:8786), or "
                        "'local' / 'local:N' for a LocalCluster here (pip install "
                        "'mjroll[cluster]')")
    p.add_argument("--progress", action="store_true",
                   help="show the progress line on stderr even when it is not a terminal")
    p.add_argument("--quiet", action="store_true", help="no progress line")


def register(subparsers) -> None:
    """Add ``mjroll chart`` and ``mjroll max-weight`` to ``parser.add_subparsers()``."""
    register_chart(subparsers)
    register_max_weight(subparsers)


def register_chart(subparsers) -> argparse.ArgumentParser:
    """Add ``mjroll chart`` to ``parser.add_subparsers()``; returns its sub-parser."""
    p = subparsers.add_parser(
        "chart", help=command_help("chart"),
        description="For every condition (gross weight x pressure altitude x temperature x "
                    "wind) of a Category A scenario: TOSS, V_MIN, V_Y, the ratings, the liftoff "
                    "speed and CDP with the shortest required runway (engine failure at every "
                    "point), the RTO, CTO and required runway there, the lowest-CTO optimum and "
                    "a status. Lists are A,B,C or START:STOP:STEP.")
    p.add_argument("spec", nargs="?", metavar="SPEC.yaml",
                   help="chart spec (see mjroll.chart.load_spec); without it the axes come "
                        "from the options and the category_a scenario")
    p.add_argument("--weights-lb", metavar="LIST", help="gross weights [lb]")
    p.add_argument("--altitudes-ft", metavar="LIST", help="pressure altitudes [ft]")
    p.add_argument("--oat-c", metavar="LIST|isa", help="outside air temperatures [degC], or isa")
    p.add_argument("--isa-deviation-c", metavar="LIST", help="ISA deviations [degC]")
    p.add_argument("--wind-kt", metavar="LIST", help="headwind components [kt] (negative: tail)")
    p.add_argument("--runway-lengths-ft", metavar="LIST",
                   help="runway lengths [ft] of the maximum-weight chart")
    p.add_argument("--out", metavar="DIR",
                   help=f"write DIR/{JSONL_FILE} (each condition as it finishes), "
                        f"DIR/{CSV_FILE}, DIR/{JSON_FILE}, the figures and DIR/{HTML_FILE}")
    p.add_argument("--resume", action="store_true",
                   help=f"continue an interrupted chart: skip the conditions in DIR/{JSONL_FILE}")
    _add_run_options(p)
    p.set_defaults(func=command)
    return p


def _cli_axes(args) -> dict:
    from mjroll.chart import parse_list

    cli = {}
    for key, option, allow_isa in (("weights_lb", "--weights-lb", False),
                                   ("altitudes_ft", "--altitudes-ft", False),
                                   ("oat_c", "--oat-c", True),
                                   ("isa_deviation_c", "--isa-deviation-c", False),
                                   ("wind_kt", "--wind-kt", False),
                                   ("runway_lengths_ft", "--runway-lengths-ft", False)):
        text = getattr(args, key, None)
        if text is not None:
            cli[key] = parse_list(option, text, allow_isa=allow_isa)
    return cli


def _progress_flag(args):
    if args.quiet or (args.json and not args.progress):
        return False
    return True if args.progress else None


def _errors():
    from mjroll import config, executor, outputs
    from mjroll.chart import ChartError

    return (ChartError, config.ScenarioError, outputs.OutputError, executor.ResultsFileError,
            executor.ExecutorError)


def command(args) -> int:
    """Run ``mjroll chart`` (0 done, whatever the statuses; 2 bad input or output; 1 a worker
    died). Ctrl-C keeps the finished conditions in the JSONL file (status 130)."""
    from mjroll import executor, outputs
    from mjroll.chart import (
        build_spec, chart_document, ChartError, JSONL_FILE, load_spec, run_chart, write_outputs
    )

    debug = getattr(args, "debug", False)
    out_dir = None
    try:
        raw = load_spec(args.spec) if args.spec else None
        spec = build_spec(raw, cli=_cli_axes(args), set_items=args.set or ())
        if args.resume and not args.out:
            raise ChartError("--resume needs --out DIR (the folder of the chart to resume)")
        if args.workers is not None and args.scheduler is not None:
            raise ChartError("--workers and --scheduler: give one of them, not both")
        if args.out:
            out_dir = outputs.prepare_dir(args.out)
            if (out_dir / JSONL_FILE).exists() and not args.resume:
                raise ChartError(f"{out_dir / JSONL_FILE}: exists; use --resume to continue "
                                 f"that chart, or another --out")
        prov = outputs.provenance(None, overrides=spec.fixed, scenario_file=spec.scenario_path)
        t0, costs, c0 = time.perf_counter(), [], executor.tree_cpu_time()
        try:
            results = run_chart(spec, workers=args.workers, scheduler=args.scheduler,
                                out_dir=out_dir, resume=args.resume,
                                progress=_progress_flag(args), provenance=prov, cost=costs)
        except KeyboardInterrupt:
            if out_dir is not None:
                print(f"mjroll chart: interrupted; the finished conditions are in "
                      f"{out_dir / JSONL_FILE}: rerun with --resume", file=sys.stderr)
            raise
        # every process of this command: this one and the workers of its pools or of the
        # Dask cluster (what each reported: mjroll.executor.tree_cpu_time)
        cpu = executor.tree_cpu_time() - c0
        doc = chart_document(spec, results, prov, wall_time=time.perf_counter() - t0,
                             cpu_time=cpu if costs else None, flown=len(costs))
        paths = write_outputs(out_dir, doc) if out_dir is not None else None
    except (*_errors(), executor.WorkerError) as err:
        hint = "; the finished conditions are kept: rerun with --resume" if out_dir else ""
        return command_error(err, debug=debug, hint=hint)
    if args.json:
        sys.stdout.write(json.dumps(doc, allow_nan=False) + "\n")
        return 0
    print(f"mjroll chart: {spec.source} ({spec.scenario_path.name}, "
          f"{len(doc['conditions'])} conditions, {doc['takeoffs_flown']} takeoffs flown, "
          f"{doc['wall_time_s']:.0f} s wall)")
    _table(doc["conditions"])
    for m in doc["max_weight"]:
        w = "-" if m["max_gross_weight_lb"] is None else f"{m['max_gross_weight_lb']:.0f} lb"
        print(f"  max weight for {m['runway_length_ft']:.0f} ft at "
              f"{m['pressure_altitude_ft']:.0f} ft, OAT {m['oat_c']:.1f} C: {w} ({m['basis']})")
    if paths:
        print(f"  wrote {', '.join(str(p) for p in paths.values())}")
    return 0


def register_max_weight(subparsers) -> argparse.ArgumentParser:
    """Add ``mjroll max-weight`` to ``parser.add_subparsers()``; returns its sub-parser."""
    p = subparsers.add_parser(
        "max-weight", help=command_help("max-weight"),
        description="Bisection on the gross weight between the vehicle's limits (or "
                    "--min-weight-lb/--max-weight-lb) to --step-lb: the heaviest weight whose "
                    "required runway (status ok, engine failure at every point) fits the "
                    "runway, with its liftoff speed, CDP, RTO and CTO.")
    p.add_argument("scenario", nargs="?", metavar="SCENARIO",
                   help="category_a_takeoff scenario file or built-in name (default: category_a)")
    p.add_argument("--runway-ft", type=float, required=True, metavar="L", help="runway length [ft]")
    p.add_argument("--altitude-ft", type=float, default=None, metavar="H",
                   help="pressure altitude [ft] (default: the scenario's)")
    p.add_argument("--oat-c", default=None, metavar="T|isa",
                   help="outside air temperature [degC], or isa (default: the scenario's)")
    p.add_argument("--isa-deviation-c", type=float, default=None, metavar="D",
                   help="ISA deviation [degC] instead of --oat-c")
    p.add_argument("--wind-kt", type=float, default=None, metavar="W",
                   help="headwind component [kt] (negative: tailwind; default: the scenario's)")
    p.add_argument("--step-lb", type=float, default=DEFAULT_STEP_LB, metavar="S",
                   help=f"bracket step [lb] (default {DEFAULT_STEP_LB:g})")
    p.add_argument("--min-weight-lb", type=float, default=None, metavar="W",
                   help="lightest weight searched [lb] (default: the vehicle's limit)")
    p.add_argument("--max-weight-lb", type=float, default=None, metavar="W",
                   help="heaviest weight searched [lb] (default: the vehicle's limit)")
    _add_run_options(p)
    p.set_defaults(func=max_weight_command)
    return p


def max_weight_spec(args):
    """The one-chain chart spec of ``mjroll max-weight`` (weights: the two ends searched)."""
    from mjroll.chart import build_spec, ChartError, parse_list, weight_limits_lb
    from mjroll.chart_spec import _num

    raw = {"scenario": args.scenario or "category_a"}
    cli = {}
    if args.altitude_ft is not None:
        cli["altitudes_ft"] = [args.altitude_ft]
    if args.oat_c is not None and args.isa_deviation_c is not None:
        raise ChartError("--oat-c and --isa-deviation-c: give one of them, not both")
    if args.oat_c is not None:
        t = parse_list("--oat-c", args.oat_c, allow_isa=True)
        if t != ("isa",) and len(t) != 1:
            raise ChartError(f"--oat-c {args.oat_c!r}: give one temperature (or isa)")
        cli["oat_c"] = t
    if args.isa_deviation_c is not None:
        cli["isa_deviation_c"] = [args.isa_deviation_c]
    if args.wind_kt is not None:
        cli["wind_kt"] = [args.wind_kt]
    # the scenario and --set first (they name the vehicle, hence its weight limits)
    base = build_spec(raw, cli=cli, set_items=args.set or ())
    lo, hi = weight_limits_lb(base.scenario_path, base.fixed)
    if args.min_weight_lb is not None:
        lo = args.min_weight_lb
    if args.max_weight_lb is not None:
        hi = args.max_weight_lb
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise ChartError(f"--min-weight-lb {_num(lo)}, --max-weight-lb {_num(hi)}: need "
                         f"min < max")
    cli["weights_lb"] = [lo, hi]
    return build_spec(raw, cli=cli, set_items=args.set or ())


def max_weight_command(args) -> int:
    """Run ``mjroll max-weight`` (0 done, whatever the status; 2 bad input; 1 a worker died)."""
    import mjroll
    from mjroll import executor, outputs
    from mjroll.chart import max_weight
    from mjroll.chart_spec import _r

    debug = getattr(args, "debug", False)
    try:
        spec = max_weight_spec(args)
        prov = outputs.provenance(None, overrides=spec.fixed, scenario_file=spec.scenario_path)
        res = max_weight(spec, args.runway_ft, step_lb=args.step_lb, workers=args.workers,
                         scheduler=args.scheduler, progress=_progress_flag(args))
    except (*_errors(), executor.WorkerError) as err:
        return command_error(err, debug=debug)
    c = res["condition"] or res["next_condition"]
    top = {k: (res["condition"] or {}).get(k) for k in (
        "optimal_liftoff_speed_kt", "optimal_cdp_height_ft", "rto_distance_ft",
        "cto_distance_ft", "required_runway_ft", "critical_case")}
    doc = {"status": res["status"], "max_gross_weight_lb": res["max_gross_weight_lb"], **top,
           "runway_length_ft": res["runway_length_ft"], "bracket_lb": res["bracket_lb"],
           "step_lb": res["step_lb"], "weight_range_lb": res["weight_range_lb"],
           "pressure_altitude_ft": c["pressure_altitude_ft"], "oat_c": c["oat_c"],
           "isa_deviation_c": c["isa_deviation_c"],
           "density_altitude_ft": c["density_altitude_ft"], "wind_kt": c["wind_kt"],
           "condition": res["condition"], "next_condition": res["next_condition"],
           "flown": res["flown"], "takeoffs_flown": res["takeoffs_flown"],
           "wall_time_s": _r(res["wall_time_s"], 1),
           "cpu_time_s": _r(res["condition_cpu_time_s"], 1),
           "notes": res["notes"], "search": spec.search.for_output(),
           "mjroll_version": mjroll.__version__, "provenance": prov}
    doc = outputs.json_safe(doc)
    if args.json:
        sys.stdout.write(json.dumps(doc, allow_nan=False) + "\n")
        return 0

    def f(v, spec_):
        return "-" if v is None else format(v, spec_)

    print(f"mjroll max-weight: runway {res['runway_length_ft']:.0f} ft, "
          f"{c['pressure_altitude_ft']:.0f} ft, OAT {c['oat_c']:.1f} C "
          f"(density altitude {c['density_altitude_ft']:.0f} ft), wind {c['wind_kt']:g} kt")
    print(f"  status {res['status']}: max gross weight {f(res['max_gross_weight_lb'], '.0f')} lb"
          f" (bracket {f(res['bracket_lb'][0], '.0f')} - {f(res['bracket_lb'][1], '.0f')} lb, "
          f"step {res['step_lb']:g} lb)")
    if res["condition"]:
        r = res["condition"]
        print(f"  V_LO {f(r['optimal_liftoff_speed_kt'], '.1f')} kt, CDP "
              f"{f(r['optimal_cdp_height_ft'], '.0f')} ft, RTO {f(r['rto_distance_ft'], '.0f')} "
              f"ft, CTO {f(r['cto_distance_ft'], '.0f')} ft, required runway "
              f"{f(r['required_runway_ft'], '.0f')} ft ({r['critical_case']}-critical)")
    for w in res["flown"]:
        print(f"    {w['gross_weight_lb']:8.0f} lb  {w['status']:<13} "
              f"{f(w['required_runway_ft'], '6.0f')} ft  {'fits' if w['fits'] else 'does not fit'}")
    for n in res["notes"]:
        print(f"  note: {n}")
    print(f"  ({res['takeoffs_flown']} takeoffs flown, {res['wall_time_s']:.0f} s wall)")
    return 0
