"""What a flight-manual chart costs: wall time, CPU time and takeoffs flown per condition.

Run: ``python benchmarks/chart_cost.py [SPEC.yaml] [--workers N] [--warm | --cold] [--set KEY=VALUE]``
(default spec: ``scenarios/charts/chart_must_show.yaml``, 2 workers). Flies the chart with
:func:`mjroll.chart.run_chart` (no output folder) and prints, per condition, its status,
required runway, takeoffs flown and the CPU and wall time of the process that flew it, then
the totals and the machine's load before and after. ``--warm`` turns the warm start along
the weight on (``search.warm_start=true``), ``--cold`` off (the default), to measure what
the warm start saves. Measured on the must-show chart, 2 workers (mjroll 0.1.0): warm
15,736 takeoffs, 456 s CPU; cold 14,600 takeoffs, 439 s CPU (30 ms CPU per takeoff).

The CPU time of a condition is that of the process that flew it (``time.process_time``):
all of it when each condition runs on one worker (a wave at least as large as the pool);
when a wave is smaller than the pool, its conditions spread their liftoff speeds over an
inner pool whose CPU is not counted (the table says ``inner``). The machine is shared:
read the wall time with the load average printed beside it.
"""

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _benchutil import SMOKE_HELP, load_average  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
SMOKE_SET = ["search.liftoff_speeds_kt=[20,25,30]", "search.cdp_scan_ft=[15,35,70]",
             "search.spacing_s=2", "search.lowest_cto=false", "search.include_toss=false"]


def main() -> int:
    from mjroll import chart

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("spec", nargs="?", default=str(REPO / "scenarios" / "charts" /
                                                    "chart_must_show.yaml"))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--cold", action="store_true", help="no warm start along the weight")
    ap.add_argument("--warm", action="store_true", help="warm start along the weight")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    cli = None
    if args.smoke:   # one light condition, a coarse search
        cli = {"weights_lb": [16500], "altitudes_ft": [0]}
        args.set = list(args.set) + SMOKE_SET
    items = list(args.set) + (["search.warm_start=false"] if args.cold else []) + (
        ["search.warm_start=true"] if args.warm else [])
    spec = chart.build_spec(chart.load_spec(args.spec), cli=cli, set_items=items)
    print(f"chart_cost: {args.spec}, {len(spec.conditions)} conditions, {args.workers} workers"
          f"{', warm start along weight' if spec.search.warm_start else ', cold (no warm start)'}")
    print(f"  before: {load_average()}")
    costs = []
    t0 = time.perf_counter()
    results = chart.run_chart(spec, workers=args.workers, progress=False, cost=costs)
    wall = time.perf_counter() - t0
    print(f"  after:  {load_average()}")
    print(f"  {'W [lb]':>7} {'Hp [ft]':>7} {'temp':>8} {'status':>13} {'runway [ft]':>11} "
          f"{'takeoffs':>8}")
    # run_chart returns the conditions in spec order; the costs come in completion order
    # of each wave, so they are matched through the takeoff counts only in total
    for r in results:
        c, res = r["condition"], r["result"]
        req = res["required_runway"]
        print(f"  {c.gross_weight_lb:7.0f} {c.pressure_altitude_ft:7.0f} "
              f"{chart.temperature_label(c.temperature):>8} {res['status']:>13} "
              f"{'-' if req is None else f'{req / 0.3048:.0f}':>11} "
              f"{res['takeoffs_flown']:8d}")
    cpu = sum(c["cpu_s"] for c in costs)
    inner = any(c["inner_workers"] > 1 for c in costs)
    takeoffs = sum(r["result"]["takeoffs_flown"] for r in results)
    print(f"  total: {wall:.0f} s wall, {cpu:.0f} s CPU of the condition processes"
          f"{' (inner pools not counted)' if inner else ''}, {takeoffs} takeoffs flown, "
          f"{cpu / max(takeoffs, 1) * 1000:.0f} ms CPU per takeoff")
    print("  CPU of each condition flown, in completion order [s]: " + ", ".join(f"{c['cpu_s']:.0f}" for c in costs))
    return 0


if __name__ == "__main__":
    sys.exit(main())
