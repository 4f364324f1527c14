"""Wall and CPU time of the analyses that fly many takeoffs: ``mjroll optimize`` (the paper's
CTO objective over 30-75 kt), ``mjroll runway`` for one liftoff speed, and ``mjroll optimize
--objective runway`` for one speed, each as the whole command a user runs.

1. Timed: each command as a new process, ``--runs`` times with ``--workers`` processes
   (default 2): wall time (``time.perf_counter``). Then once with ``--workers 1`` (all in the
   one process): its CPU time (``resource.getrusage(RUSAGE_CHILDREN)``; the pool's workers
   are children of multiprocessing's fork server, which nobody waits for, so their CPU time
   cannot be read that way).
2. Counted (once, in this process with one worker, the same search): how many takeoff
   results the analysis produced, and how much it really flew: every
   :meth:`mjroll.sim.Simulation.advance` call is wrapped to add up the steps it takes, so a
   fork counts only its own steps after the saved state. Flown seconds / 80.3 s (one
   ``paper_fig5`` takeoff) = takeoff-equivalents.

Usage: ``python benchmarks/analysis_speed.py [--runs 3] [--workers 2] [--only optimize,runway,runway_opt]``.
The machine is shared: the load average is printed before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

from _benchutil import SMOKE_HELP, load_average, machine_line

COMMANDS = {
    "optimize": ["optimize", "--liftoff-speeds-kt", "30:75:5", "--json", "--quiet"],
    "runway": ["runway", "category_a", "--json"],
    "runway_opt": ["optimize", "--objective", "runway", "--liftoff-speeds-kt", "45:45:5",
                   "--json", "--quiet"],
}
PAPER_FIG5_SECONDS = 80.31


def timed(argv, workers):
    cmd = [sys.executable, "-m", "mjroll", *argv, "--workers", str(workers)]
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    out = subprocess.run(cmd, capture_output=True, text=True, check=True)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return wall, cpu, json.loads(out.stdout)


def counted(name):
    """(takeoff results, simulated seconds flown) of one analysis, in this process."""
    from mjroll import optimize, runway, sim
    from mjroll.config import builtin_scenario_path
    from mjroll.units import KT

    flown = {"steps": 0, "dt": None, "results": 0}
    advance, result = sim.Simulation.advance, sim.Simulation.result

    def counting_advance(self, until=None):
        before = self.steps
        try:
            return advance(self, until)
        finally:
            flown["steps"] += max(0, self.steps - before)
            flown["dt"] = self.vehicle.timestep

    def counting_result(self):
        flown["results"] += 1
        return result(self)

    sim.Simulation.advance, sim.Simulation.result = counting_advance, counting_result
    try:
        if name == "optimize":
            speeds = [v * KT for v in range(30, 76, 5)]
            optimize.optimize_liftoff_speed(builtin_scenario_path("paper_fig5"), speeds,
                                            workers=1, progress=False)
        elif name == "runway":
            runway.required_runway("category_a", workers=1, map_jobs=runway._serial_map)
        else:
            runway.optimize_runway("category_a", [45 * KT], workers=1)
    finally:
        sim.Simulation.advance, sim.Simulation.result = advance, result
    return flown["results"], flown["steps"] * (flown["dt"] or 0.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", default=",".join(COMMANDS))
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    if args.smoke:
        args.runs, args.only = 1, "runway"
    names = [n for n in args.only.split(",") if n]
    print("analysis_speed:", machine_line())
    print(f"  {load_average()} (before)")
    os.chdir(tempfile.mkdtemp(prefix="mjroll_analysis_"))
    print("\n| command | wall [s] (median, min-max) | CPU [s], --workers 1 | takeoff "
          "results | flown [s simulated] | takeoff-equivalents | equivalents per wall s |")
    print("|---|---|---|---|---|---|---|")
    for name in names:
        runs = [timed(COMMANDS[name], args.workers) for _ in range(args.runs)]
        walls = [r[0] for r in runs]
        cpu = timed(COMMANDS[name], 1)[1]
        n, seconds = counted(name)
        eq = seconds / PAPER_FIG5_SECONDS
        w = statistics.median(walls)
        print(f"| mjroll {' '.join(COMMANDS[name])} --workers {args.workers} | {w:.1f} "
              f"({min(walls):.1f}-{max(walls):.1f}) | {cpu:.1f} | {n} | "
              f"{seconds:.0f} | {eq:.1f} | {eq / w:.2f} |", flush=True)
    print(f"\n  {load_average()} (after)")


if __name__ == "__main__":
    main()
