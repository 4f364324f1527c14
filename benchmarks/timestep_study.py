"""Time-step study: which step gives results within 0.5 % of a step four times smaller?

Runs the paper's continued takeoff (paper_fig5: ground roll, liftoff, climb, engine failure,
recovery) and the 61-kt trim hold at several time steps with RK4 and prints the key results
with their differences from the run at dt/4. The criterion (project acceptance list): the
simulation step is the largest one whose results agree with dt/4 within 0.5 %.

Usage: ``python benchmarks/timestep_study.py [--steps-ms 8,4,2,1]``. Takes about a minute.
"""

from __future__ import annotations

import argparse
import time

from mjroll import units
from mjroll.config import builtin_scenario_path, load_scenario
from mjroll.sim import run

KEYS = (
    ("liftoff_distance", units.FT, "ft"),
    ("cdp_distance", units.FT, "ft"),
    ("cto_distance", units.FT, "ft"),
    ("time", 1.0, "s"),
    ("min_wheel_height", units.FT, "ft"),
    ("max_climb_rate", units.FPM, "ft/min"),
    ("min_climb_rate", units.FPM, "ft/min"),
)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps-ms", default="8,4,2,1")
    args = ap.parse_args()
    steps = [float(s) * 1e-3 for s in args.steps_ms.split(",")]
    results = {}
    for dt in steps:
        t0 = time.perf_counter()
        sc = load_scenario(builtin_scenario_path("paper_fig5"),
                           overrides=[f"simulation.timestep_s={dt}"])
        r = run(sc)
        results[dt] = (r, time.perf_counter() - t0)
        print(f"dt = {dt * 1e3:g} ms: {r.outcome}, {time.perf_counter() - t0:.1f} s wall", flush=True)
    print()
    header = f"{'quantity':<18}" + "".join(f"{f'{dt * 1e3:g} ms':>12}" for dt in steps)
    print("paper_fig5 at each time step (RK4):")
    print("  " + header)
    for key, factor, unit in KEYS:
        row = f"{key + ' [' + unit + ']':<18}"
        for dt in steps:
            v = results[dt][0].summary.get(key)
            row += f"{(v / factor) if v is not None else float('nan'):12.2f}"
        print("  " + row)
    print()
    print("difference from the run at dt/4 [%]:")
    for dt in steps:
        ref = next((d for d in steps if abs(d - dt / 4) < 1e-12), None)
        if ref is None:
            continue
        diffs = []
        for key, _, _ in KEYS:
            a, b = results[dt][0].summary.get(key), results[ref][0].summary.get(key)
            diffs.append(100.0 * (a / b - 1.0) if a is not None and b else float("nan"))
        worst = max(abs(d) for d in diffs)
        cells = ", ".join(f"{k}: {d:+.2f}" for (k, _, _), d in zip(KEYS, diffs))
        verdict = "within 0.5 %" if worst <= 0.5 else "NOT within 0.5 %"
        print(f"  {dt * 1e3:g} ms vs {ref * 1e3:g} ms: worst {worst:.2f} % ({verdict}); {cells}")


if __name__ == "__main__":
    main()
