"""Wall and CPU time of the analyses that fly many takeoffs: ``mjroll optimize`` (the paper's
CTO objective over 30-75 kt), ``mjroll runway`` for one liftoff speed, and ``mjroll optimize
--objective runway`` for one speed, each as the whole command a user runs.

1. Timed: each command as a new process in its own session, ``--runs`` times each way,
   interleaved: with the default workers (no ``--workers``: as many as pay,
   :func:`mjroll.workers.pool_size`), with ``--workers 1`` (all in the one process) and with
   ``--workers 2``. CPU time is that of every process of the session, polled from /proc
   (``tests/scenarios/proc_tree.session_cpu``: the pool's workers are children of
   multiprocessing's fork server, which nobody waits for, so ``RUSAGE_CHILDREN`` never holds
   them), wall time by ``time.perf_counter``; then the default's CPU and wall against
   ``--workers 1``'s.
2. Counted (once, in this process with one worker, the same search): how many takeoff
   results the analysis produced, and how much it really flew: every
   :meth:`mjroll.sim.Simulation.advance` call is wrapped to add up the steps it takes, so a
   fork counts only its own steps after the saved state. Flown seconds / 80.3 s (one
   ``paper_fig5`` takeoff) = takeoff-equivalents.

Usage: ``python benchmarks/analysis_speed.py [--runs 3] [--only optimize,runway,runway_opt]
[--smoke]``. The machine is shared: the load average is printed before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

from _benchutil import SMOKE_HELP, load_average, machine_line

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "tests",
                                "scenarios"))
from proc_tree import session_cpu  # noqa: E402

COMMANDS = {
    "optimize": ["optimize", "--liftoff-speeds-kt", "30:75:5", "--json", "--quiet"],
    "runway": ["runway", "category_a", "--json"],
    "runway_opt": ["optimize", "--objective", "runway", "--liftoff-speeds-kt", "45:45:5",
                   "--json", "--quiet"],
}
PAPER_FIG5_SECONDS = 80.31


def timed(argv, workers):
    """(wall s, CPU s of every process of the command, its JSON) for ``--workers workers``
    (None: the default)."""
    cmd = [sys.executable, "-m", "mjroll", *argv]
    if workers is not None:
        cmd += ["--workers", str(workers)]
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    cpu, _n = session_cpu(proc)
    wall = time.perf_counter() - t0
    out, err = proc.communicate()
    if proc.returncode != 0:
        raise SystemExit(f"analysis_speed: {' '.join(cmd)} failed:\n{err[-3000:]}")
    return wall, cpu, json.loads(out)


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
    ap.add_argument("--only", default=",".join(COMMANDS))
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    if args.smoke:
        args.runs, args.only = 1, "runway"
    names = [n for n in args.only.split(",") if n]
    print("analysis_speed:", machine_line())
    print(f"  {load_average()} (before)")
    os.chdir(tempfile.mkdtemp(prefix="mjroll_analysis_"))
    print("\n| command | workers | wall [s] (median, min-max) | CPU [s] (median, min-max) |")
    print("|---|---|---|---|")
    counts = {}
    for name in names:
        ways = {"default": None, "1": 1, "2": 2}
        got = {k: [] for k in ways}
        for _ in range(args.runs):      # interleaved: the machine's load falls on all alike
            for k, w in ways.items():
                got[k].append(timed(COMMANDS[name], w))
        for k in ways:
            walls = [r[0] for r in got[k]]
            cpus = [r[1] for r in got[k]]
            print(f"| mjroll {' '.join(COMMANDS[name])} | {k} | {statistics.median(walls):.1f} "
                  f"({min(walls):.1f}-{max(walls):.1f}) | {statistics.median(cpus):.1f} "
                  f"({min(cpus):.1f}-{max(cpus):.1f}) |", flush=True)
        d = [statistics.median([r[i] for r in got["default"]]) for i in (0, 1)]
        one = [statistics.median([r[i] for r in got["1"]]) for i in (0, 1)]
        print(f"|  default against --workers 1 | | {d[0] / one[0]:.2f}x | {d[1] / one[1]:.2f}x |")
        counts[name] = counted(name)
    print("\n| command | takeoff results | flown [s simulated] | takeoff-equivalents |")
    print("|---|---|---|---|")
    for name, (n, seconds) in counts.items():
        print(f"| mjroll {' '.join(COMMANDS[name])} | {n} | {seconds:.0f} | "
              f"{seconds / PAPER_FIG5_SECONDS:.1f} |")
    print(f"\n  {load_average()} (after)")


if __name__ == "__main__":
    main()
