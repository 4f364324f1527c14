"""``MJROLL_NO_JIT=1``: the whole paper case flown as plain Python agrees with the compiled path.

Without numba every kernel runs as its plain-Python body (the tests' reference), the pilot is
the paper kernel's Python body, and MuJoCo is stepped with ``mujoco.mj_step`` from Python
(:mod:`mjroll.mjstep`). The flag is read at import, so the Python run is a child process. The
acceptance (issue 18): liftoff, CDP and CTO distances and the minimum wheel height within
0.5 % of the compiled run's; the same outcome and decision.
"""

import json
import os
import subprocess
import sys

import pytest

from mjroll import config, sim
from mjroll._jit import JIT_ENABLED

CHILD = """
import json
from mjroll import config, mjstep, sim
from mjroll._jit import JIT_ENABLED
assert not JIT_ENABLED
r = sim.run(config.load_scenario(config.builtin_scenario_path("paper_fig5")))
print(json.dumps({"outcome": r.outcome, "way": mjstep.stepper().mode,
                  **{k: r.summary.get(k) for k in KEYS}}))
"""
KEYS = ("liftoff_distance", "cdp_distance", "cto_distance", "min_wheel_height", "decision")


@pytest.mark.slow
@pytest.mark.skipif(not JIT_ENABLED, reason="numba not active: nothing to compare with")
def test_the_paper_case_without_numba_agrees_with_the_compiled_path():
    env = dict(os.environ, MJROLL_NO_JIT="1")
    out = subprocess.run([sys.executable, "-c", f"KEYS = {KEYS!r}\n{CHILD}"], env=env,
                         capture_output=True, text=True, timeout=1800)
    assert out.returncode == 0, out.stderr[-2000:]
    python = json.loads(out.stdout.strip().splitlines()[-1])
    compiled = sim.run(config.load_scenario(config.builtin_scenario_path("paper_fig5")))
    assert python["way"] == "python"
    assert python["outcome"] == compiled.outcome == "success"
    assert python["decision"] == compiled.summary["decision"]
    for key in ("liftoff_distance", "cdp_distance", "cto_distance", "min_wheel_height"):
        assert python[key] == pytest.approx(compiled.summary[key], rel=0.005), key
