"""Every script under benchmarks/ runs (a smoke test, no timing asserts).

Each is run as a user runs it, ``python benchmarks/NAME.py --smoke``: the same code paths
with the smallest sizes, so that a script broken by a change in the package (a kernel's new
argument, a renamed field) fails here instead of when someone next measures. The figures
they print in this mode mean nothing and are not checked; that they print some is.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCRIPTS = sorted(p for p in (REPO / "benchmarks").glob("*.py") if not p.name.startswith("_"))


def test_every_script_is_found():
    names = {p.stem for p in SCRIPTS}
    assert {"cto_speed", "whole_process", "jsbsim_compare", "step_breakdown",
            "rotor_cost"} <= names


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_the_benchmark_runs(script):
    if script.stem == "jsbsim_compare":
        pytest.importorskip("jsbsim")
    env = dict(os.environ, MUJOCO_GL="egl")
    proc = subprocess.run([sys.executable, str(script), "--smoke"], capture_output=True,
                          text=True, timeout=600, cwd=REPO, env=env)
    assert proc.returncode == 0, (proc.stdout[-2000:], proc.stderr[-3000:])
    assert len(proc.stdout.strip().splitlines()) >= 2, proc.stdout
    assert "Traceback" not in proc.stderr, proc.stderr[-3000:]
