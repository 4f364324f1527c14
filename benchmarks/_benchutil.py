"""Helpers shared by the benchmark scripts (not a benchmark itself).

Medians with their spread, the machine's load, the CPU and wall time of a child process, and
a line saying how the figures were taken. The machines here are shared and noisy (2 cores,
other jobs running): every script prints medians with their min-max spread and the load
average before and after, so that a reader can judge a figure.
"""

from __future__ import annotations

import os
import platform
import resource
import statistics
import subprocess
import sys
import time


SMOKE_HELP = ("a run of a few seconds with the smallest sizes, the same code paths (the CI "
              "smoke test, tests/scenarios/test_benchmarks.py); its figures mean nothing")


def load_average() -> str:
    """The 1-, 5- and 15-minute load averages, and the core count, as one short string."""
    try:
        one, five, fifteen = os.getloadavg()
    except OSError:
        return "load average: n/a"
    return f"load average {one:.2f} / {five:.2f} / {fifteen:.2f} (1/5/15 min) on {os.cpu_count()} cores"


def median_spread(values, scale: float = 1.0, fmt: str = "{:.1f}") -> str:
    """``median (min-max)`` of ``values`` times ``scale``, formatted with ``fmt``."""
    vals = [v * scale for v in values]
    if not vals:
        return "n/a"
    med = statistics.median(vals)
    if len(vals) == 1:
        return fmt.format(med)
    return f"{fmt.format(med)} ({fmt.format(min(vals))}-{fmt.format(max(vals))})"


def median(values) -> float:
    return statistics.median(values) if values else float("nan")


def run_child(argv, env=None, cwd=None, stdout=subprocess.DEVNULL, check=True):
    """Run ``argv`` as a child process; return (wall [s], CPU user+system [s], completed).

    The CPU time is the child's own (``RUSAGE_CHILDREN`` before and after; the children of
    the child, if any and waited for, are included), so the benchmark's own work does not
    count. The wall time is ``perf_counter`` around ``subprocess.run``.
    """
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    done = subprocess.run(argv, env=env, cwd=cwd, stdout=stdout, stderr=subprocess.PIPE,
                          text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if check and done.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, argv))} exited {done.returncode}: "
                           f"{(done.stderr or '').strip()[-500:]}")
    return wall, cpu, done


def machine_line() -> str:
    """Python, platform and the versions of the packages the figures depend on."""
    parts = [f"Python {platform.python_version()}", platform.machine()]
    for name in ("mujoco", "numpy", "numba", "scipy"):
        mod = sys.modules.get(name)
        if mod is not None:
            parts.append(f"{name} {getattr(mod, '__version__', '?')}")
    blas = os.environ.get("OPENBLAS_NUM_THREADS")
    if blas:
        parts.append(f"OPENBLAS_NUM_THREADS={blas}")
    return ", ".join(parts)
