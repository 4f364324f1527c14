"""What the cheap commands cost as whole processes: ``mjroll validate paper_fig5`` and
``mjroll --help``.

Each command is run ``--runs`` times as a new process (``python -m mjroll ...`` with this
interpreter, so it measures the checkout this interpreter imports mjroll from); printed are
the median and the min-max spread of the CPU time (the child's user + system,
``RUSAGE_CHILDREN``) and of the wall time, and whether the process imported numba or MuJoCo
(a second run with ``-X importtime``, read from its stderr). ``python -c pass`` is the floor
(the interpreter alone).

Runnable on any checkout (it needs nothing this version added)::

    python benchmarks/validate_cost.py [--runs 5] [--scenario paper_fig5]

The machine is shared and noisy: the load average is printed before and after.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _benchutil import SMOKE_HELP, load_average, median_spread, run_child  # noqa: E402

HEAVY = ("numba", "mujoco")


def _imports_heavy(argv) -> list[str]:
    """Which of :data:`HEAVY` the process ``argv`` imports (from ``-X importtime``)."""
    done = subprocess.run([argv[0], "-X", "importtime", *argv[1:]], stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE, text=True)
    seen = set()
    for line in done.stderr.splitlines():
        if line.startswith("import time:") and "|" in line:
            name = line.rsplit("|", 1)[1].strip()
            if name.split(".")[0] in HEAVY:
                seen.add(name.split(".")[0])
    return sorted(seen)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5, help="processes per command (default 5)")
    ap.add_argument("--scenario", default="paper_fig5", help="scenario for validate")
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    if args.smoke:
        args.runs = 1
    env = dict(os.environ)
    env.setdefault("MUJOCO_GL", "egl")
    py = sys.executable
    cases = [
        ("python -c pass", [py, "-c", "pass"], False),
        ("mjroll --help", [py, "-m", "mjroll", "--help"], True),
        (f"mjroll validate {args.scenario}", [py, "-m", "mjroll", "validate", args.scenario], True),
    ]
    print(f"validate_cost: {args.runs} processes each; {load_average()}")
    where = subprocess.run([py, "-c", "import mjroll, sys; sys.stdout.write(mjroll.__file__)"],
                           capture_output=True, text=True, env=env).stdout
    print(f"  mjroll from {where}")
    print(f"  {'command':<32} {'CPU [s]':>22} {'wall [s]':>22}  imports")
    for label, argv, check_imports in cases:
        cpus, walls = [], []
        for _ in range(args.runs):
            wall, cpu, _done = run_child(argv, env=env)
            cpus.append(cpu)
            walls.append(wall)
        heavy = ", ".join(_imports_heavy(argv)) or "neither numba nor mujoco" if check_imports \
            else ""
        print(f"  {label:<32} {median_spread(cpus, fmt='{:.3f}'):>22} "
              f"{median_spread(walls, fmt='{:.3f}'):>22}  {heavy}")
    print(f"  {load_average()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
