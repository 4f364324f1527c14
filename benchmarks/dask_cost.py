"""A chart on a Dask LocalCluster next to the local process pool: CPU, wall and results.

Runs ``mjroll chart SPEC --out DIR --quiet`` twice as a user would, each a new process in its
own session: with ``--workers N`` (the local pool) and with ``--scheduler local:N`` (a Dask
LocalCluster of N single-threaded worker processes, profiler off: mjroll.executor). CPU time
is counted by brute force: /proc polled every 50 ms for every process of the session (the
command, the forkserver and pool workers, or the nannies, Dask workers and the scheduler's
threads in the command), the sum of each one's last utime + stime; ``chart.json``'s own
``cpu_time_s`` (what the workers reported) is printed beside it. The two ``chart.jsonl``
record sets must be identical.

Usage: ``python benchmarks/dask_cost.py [SPEC] [--workers 2] [--smoke]`` (default spec: the
must-show chart, ``scenarios/charts/chart_must_show.yaml``, about 6 min wall per run on 2
cores). The machine is shared: the load average is printed before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(REPO / "tests" / "scenarios"))
from _benchutil import SMOKE_HELP, load_average, machine_line  # noqa: E402
from proc_tree import session_cpu  # noqa: E402

SMOKE = ["--weights-lb", "16500", "--altitudes-ft", "0", "--set",
         "search.liftoff_speeds_kt=[20,25,30]", "--set", "search.lowest_cto=false",
         "--set", "search.include_toss=false", "--set", "search.spacing_s=2"]


def run(spec, way, out, extra):
    cmd = [sys.executable, "-m", "mjroll", "chart", str(spec), "--out", str(out), "--quiet",
           *way, *extra]
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True, start_new_session=True,
                            env=dict(os.environ, MUJOCO_GL="egl"))
    cpu, n = session_cpu(proc)
    wall = time.perf_counter() - t0
    err = proc.stderr.read()
    if proc.returncode != 0:
        raise SystemExit(f"dask_cost: {' '.join(cmd)} failed ({proc.returncode}):\n{err}")
    doc = json.loads((out / "chart.json").read_text())
    records = {}
    for line in (out / "chart.jsonl").read_text().splitlines():
        if line.strip():
            rec = json.loads(line)
            if "id" in rec:
                records[rec["id"]] = rec
    return {"cpu": cpu, "processes": n, "wall": wall, "reported": doc.get("cpu_time_s"),
            "records": records, "takeoffs": doc.get("takeoffs_flown")}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("spec", nargs="?", default=str(REPO / "scenarios" / "charts" /
                                                    "chart_must_show.yaml"))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    try:
        import distributed  # noqa: F401
    except ImportError:
        print("dask_cost: dask.distributed is not installed (pip install 'mjroll[cluster]')",
              file=sys.stderr)
        return 2
    extra = SMOKE if args.smoke else []
    print("dask_cost: a chart on the local pool and on a Dask LocalCluster")
    print(" ", machine_line())
    print(f"  spec {args.spec}{' (smoke: one light condition)' if args.smoke else ''}, "
          f"{args.workers} workers")
    print(f"  before: {load_average()}")
    with tempfile.TemporaryDirectory(prefix="mjroll_dask_cost_") as tmp:
        pool = run(args.spec, ["--workers", str(args.workers)], Path(tmp) / "pool", extra)
        dask = run(args.spec, ["--scheduler", f"local:{args.workers}"], Path(tmp) / "dask",
                   extra)
    print(f"  after:  {load_average()}")
    print("| way | CPU, all processes [s] | chart.json cpu_time_s | wall [s] | processes "
          "| takeoffs |")
    print("|---|---|---|---|---|---|")
    for name, r in (("local pool", pool), ("Dask LocalCluster", dask)):
        print(f"| {name} | {r['cpu']:.1f} | {r['reported']} | {r['wall']:.1f} | "
              f"{r['processes']} | {r['takeoffs']} |")
    same = pool["records"] == dask["records"]
    print(f"  Dask / pool: CPU {dask['cpu'] / pool['cpu']:.3f}x, wall "
          f"{dask['wall'] / pool['wall']:.3f}x; the {len(pool['records'])} condition records "
          f"{'are identical' if same else 'DIFFER'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
