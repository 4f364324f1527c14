"""How fast the shared executor stops: Ctrl-C latency and worker clean-up after a SIGKILL.

Run: ``python benchmarks/executor_stop.py [--repeat N] [--workers W]``. Each repeat starts a
small script that runs :func:`mjroll.executor.run_jobs` on a local process pool with two
jobs that finish at once and ``W`` jobs that sleep 600 s, waits until those are running,
then either sends SIGINT to its process group (what Ctrl-C in a terminal does) and
measures the time until the script has exited, or SIGKILLs it and measures the time until
no process of its tree (workers, forkserver, resource tracker) is left. Prints the median
and the worst of each [s]. Linux only (reads /proc).
"""

import argparse
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "scenarios"))
from proc_tree import alive, descendants, wait_for  # noqa: E402

SCRIPT = """\
import sys, time
from mjroll import executor

if __name__ == "__main__":
    n = int(sys.argv[1])
    try:
        executor.run_jobs(time.sleep, [0.0, 0.001] + [600.0 + k for k in range(n)], workers=n,
                          on_result=lambda i, v: print("done", flush=True), progress=False)
    except KeyboardInterrupt:
        sys.exit(130)
"""


def one(script: Path, workers: int, how: str) -> float:
    proc = subprocess.Popen([sys.executable, str(script), str(workers)], stdout=subprocess.PIPE,
                            text=True, start_new_session=True)
    for _ in range(2):
        proc.stdout.readline()
    family = wait_for(lambda: (lambda d: d if len(d) >= workers + 2 else None)(
        descendants(proc.pid)), 60)
    time.sleep(0.5)
    t0 = time.perf_counter()
    if how == "ctrl-c":
        os.killpg(proc.pid, signal.SIGINT)
        proc.wait(timeout=120)
        elapsed = time.perf_counter() - t0
        wait_for(lambda: not alive(family), 30)
    else:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=120)
        wait_for(lambda: not alive(family), 30, step=0.01)
        elapsed = time.perf_counter() - t0
    for pid in alive(family):
        os.kill(pid, signal.SIGKILL)
    return elapsed


from _benchutil import SMOKE_HELP  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = parser.parse_args()
    if args.smoke:
        args.repeat = 1
    with tempfile.TemporaryDirectory() as folder:
        script = Path(folder) / "sleepers.py"
        script.write_text(SCRIPT)
        for how, what in (("ctrl-c", "Ctrl-C until the run has exited"),
                          ("sigkill", "SIGKILL until no worker/helper is left")):
            times = [one(script, args.workers, how) for _ in range(args.repeat)]
            print(f"{what:42s} median {statistics.median(times):.3f} s, worst {max(times):.3f} s "
                  f"({args.repeat} repeats, {args.workers} workers)")


if __name__ == "__main__":
    main()
