"""The first ``mjroll run`` after a fresh install: what a new user waits for.

1. Builds the wheel once (``pip wheel``: the kernels are compiled into it by
   ``hatch_build.py``), timing the build's CPU (the compile moves here) and wall time.
2. Installs it into a new virtual environment and runs ``mjroll run`` there with an empty
   ``HOME`` (no per-user caches of any kind: kernels, MuJoCo models, trims), twice: the first
   run (the cold one) and the second; CPU time of the process and its children
   (``RUSAGE_CHILDREN``), wall time, and whether it printed the compile notice.
3. The same with a wheel built with ``MJROLL_SKIP_KERNEL_BUILD=1`` (no shipped kernels, what an
   editable install or a wheel from another machine gives): the first run announces the
   compile and pays it.

Usage: ``python benchmarks/first_run.py [--smoke]``. Takes about 5 minutes (two wheel builds,
two environments); ``--smoke`` skips the builds and installs and times ``mjroll run`` in
this environment with the caches it has. The machine is shared: the load average is printed.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))
from _benchutil import SMOKE_HELP, load_average, machine_line, run_child  # noqa: E402

NOTICE = "compiling the flight kernels"


def timed(cmd, env=None, cwd=None):
    """(CPU s of the child and its descendants that ended, wall s, stdout + stderr)."""
    try:
        wall, cpu, done = run_child([str(c) for c in cmd], env=env, cwd=cwd,
                                    stdout=subprocess.PIPE)
    except RuntimeError as err:
        raise SystemExit(f"first_run: {err}") from None
    return cpu, wall, done.stdout + done.stderr


def runs(mjroll, home, out):
    env = dict(os.environ, HOME=str(home), MUJOCO_GL="egl")
    for name in ("NUMBA_CACHE_DIR", "PYTHONPATH", "MJROLL_CACHE_DIR"):   # the installed package,
        env.pop(name, None)                                               # nothing of ours
    rows = []
    for k in (1, 2):
        cpu, wall, text = timed([str(mjroll), "run", "--quiet", "--out", str(out / f"r{k}")],
                                env=env)
        rows.append((cpu, wall, NOTICE in text))
    return rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    print("first_run: the first mjroll run after a fresh install")
    print(" ", machine_line())
    print(f"  before: {load_average()}")
    with tempfile.TemporaryDirectory(prefix="mjroll_first_run_") as tmp:
        tmp = Path(tmp)
        if args.smoke:
            mjroll = Path(sys.executable).parent / "mjroll"
            cpu, wall, text = timed([str(mjroll), "run", "--quiet", "--out", str(tmp / "o")])
            print(f"  smoke: mjroll run here {cpu:.2f} s CPU, {wall:.2f} s wall, notice "
                  f"{NOTICE in text}")
            print(f"  after:  {load_average()}")
            return 0
        print("| wheel | build CPU [s] | build wall [s] | first run CPU [s] | wall [s] | notice "
              "| second run CPU [s] |")
        print("|---|---|---|---|---|---|---|")
        for label, skip in (("kernels compiled at build (pip install .)", False),
                            ("no shipped kernels (MJROLL_SKIP_KERNEL_BUILD=1)", True)):
            env = dict(os.environ)
            env.pop("MJROLL_SKIP_KERNEL_BUILD", None)
            if skip:
                env["MJROLL_SKIP_KERNEL_BUILD"] = "1"
            wheels = tmp / ("wheels_skip" if skip else "wheels")
            b_cpu, b_wall, _ = timed([sys.executable, "-m", "pip", "wheel", str(REPO),
                                      "--no-deps", "-q", "-w", str(wheels)], env=env)
            venv = tmp / ("venv_skip" if skip else "venv")
            timed([sys.executable, "-m", "venv", str(venv)])
            wheel = next(wheels.glob("mjroll-*.whl"))
            timed([str(venv / "bin" / "pip"), "install", "-q", str(wheel)])
            home = tmp / ("home_skip" if skip else "home")
            home.mkdir()
            (first, second) = runs(venv / "bin" / "mjroll", home, tmp / ("o_skip" if skip else "o"))
            print(f"| {label} | {b_cpu:.1f} | {b_wall:.1f} | {first[0]:.2f} | {first[1]:.2f} | "
                  f"{'yes' if first[2] else 'no'} | {second[0]:.2f} |")
    print(f"  after:  {load_average()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
