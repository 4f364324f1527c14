"""mjroll.mjstep: both ways of stepping MuJoCo give mujoco.mj_step's state, and a failed private
lookup gives the Python fallback with one warning line (or, when the fast path is demanded, one
error line), naming the MuJoCo version and the variable to set.

The reference is MuJoCo's public ``mujoco.mj_step(model, data)`` called here directly, on a
model written in this test (a box tumbling onto a plane: contacts, a free joint, gravity).
"""

import logging
import os
import subprocess
import sys

import mujoco
import numpy as np
import pytest

from mjroll import mjstep
from mjroll._jit import JIT_ENABLED

XML = """<mujoco><option timestep="0.004"/><worldbody><geom type="plane" size="2 2 .1"/>
<body pos="0 0 .3" euler="15 -25 40"><freejoint/><geom type="box" size=".1 .05 .02" mass="2"/>
<geom type="sphere" pos=".1 0 0" size=".03" mass=".5"/></body></worldbody></mujoco>"""
N = 300   # 1.2 s: the box falls, hits the plane and tumbles


@pytest.fixture
def fresh(monkeypatch):
    """The way of stepping decided anew in the test, and again after it (for the others)."""
    monkeypatch.delenv(mjstep.MODE_ENV, raising=False)
    mjstep.stepper.cache_clear()
    yield monkeypatch
    monkeypatch.undo()
    mjstep.stepper.cache_clear()


def _reference():
    model = mujoco.MjModel.from_xml_string(XML)
    data = mujoco.MjData(model)
    for _ in range(N):
        mujoco.mj_step(model, data)
    return data


def _through_the_loops_call():
    model = mujoco.MjModel.from_xml_string(XML)
    data = mujoco.MjData(model)
    fn, m, d = mjstep.handles(model, data)
    for _ in range(N):
        mjstep.mj_step_call(fn, m, d)
    return data


def _same(a, b):
    assert a.time == pytest.approx(N * 0.004)
    assert a.time == b.time
    assert a.ncon > 0 or b.qpos[2] < 0.3          # it did reach the plane
    np.testing.assert_array_equal(a.qpos, b.qpos)
    np.testing.assert_array_equal(a.qvel, b.qvel)


@pytest.mark.skipif(not JIT_ENABLED, reason="numba not active")
def test_the_fast_path_is_taken_and_steps_as_mujoco(fresh):
    """On a MuJoCo of the tested range the compiled call reaches the C mj_step directly."""
    way = mjstep.stepper()
    assert way.mode == "c", way.reason
    assert way.address != mjstep._CALLBACK_ADDRESS
    _same(_through_the_loops_call(), _reference())


@pytest.mark.skipif(not JIT_ENABLED, reason="numba not active")
def test_the_fallback_steps_as_mujoco(fresh, caplog):
    """MJROLL_MJSTEP=python: the compiled call goes through the callback to mujoco.mj_step,
    with no warning (it was asked for)."""
    fresh.setenv(mjstep.MODE_ENV, "python")
    with caplog.at_level(logging.WARNING, logger="mjroll.mjstep"):
        way = mjstep.stepper()
    assert way.mode == "python" and way.address == mjstep._CALLBACK_ADDRESS
    assert not caplog.records
    _same(_through_the_loops_call(), _reference())


def test_the_python_step_alone_steps_as_mujoco():
    model = mujoco.MjModel.from_xml_string(XML)
    data = mujoco.MjData(model)
    mjstep._OBJECTS[id(model)], mjstep._OBJECTS[id(data)] = model, data
    for _ in range(N):
        mjstep.python_step(np.int64(id(model)), np.int64(id(data)))   # as the loop passes them
    _same(data, _reference())


def _no_address(monkeypatch, cls):
    monkeypatch.setattr(cls, "_address", property(lambda self: None))


@pytest.mark.parametrize("breaks, says", [
    (lambda mp: _no_address(mp, mujoco.MjData), "MjData._address is None"),
    (lambda mp: _no_address(mp, mujoco.MjModel), "MjModel._address is None"),
    (lambda mp: mp.setattr(mjstep.glob, "glob", lambda pattern: []), "no libmujoco in"),
    (lambda mp: mp.setattr(mujoco, "mj_versionString", lambda: "9.9.9"),
     "the bindings are 9.9.9"),
])
@pytest.mark.skipif(not JIT_ENABLED, reason="numba not active")
def test_a_failed_lookup_falls_back_with_one_warning_line(fresh, caplog, breaks, says):
    breaks(fresh)
    with caplog.at_level(logging.WARNING, logger="mjroll.mjstep"):
        way = mjstep.stepper()
    assert way.mode == "python" and way.address == mjstep._CALLBACK_ADDRESS
    (record,) = caplog.records
    text = record.getMessage()
    assert "\n" not in text
    assert f"MuJoCo {mujoco.__version__}" in text and says in text
    assert f"{mjstep.MODE_ENV}=python" in text and mjstep.TESTED in text
    # and it still steps as mujoco.mj_step
    fresh.undo()
    _same(_through_the_loops_call(), _reference())


@pytest.mark.skipif(not JIT_ENABLED, reason="numba not active")
def test_the_fast_path_demanded_but_missing_is_one_error_line(fresh):
    _no_address(fresh, mujoco.MjData)
    fresh.setenv(mjstep.MODE_ENV, "c")
    with pytest.raises(mjstep.MjStepError) as err:
        mjstep.stepper()
    text = str(err.value)
    assert "\n" not in text
    assert f"MuJoCo {mujoco.__version__}" in text and "MjData._address" in text
    assert f"{mjstep.MODE_ENV}=python" in text


@pytest.mark.skipif(not JIT_ENABLED, reason="numba not active")
def test_an_unknown_mode_is_refused(fresh):
    fresh.setenv(mjstep.MODE_ENV, "fast")
    with pytest.raises(mjstep.MjStepError, match="MJROLL_MJSTEP='fast': allowed: auto, c, python"):
        mjstep.stepper()


@pytest.mark.skipif(not JIT_ENABLED, reason="numba not active")
def test_a_failing_step_in_the_callback_ends_in_a_non_finite_state(fresh, caplog):
    """An exception cannot go up through compiled code: the state becomes NaN (the loop then
    ends the run as diverged) and the error is logged."""
    fresh.setenv(mjstep.MODE_ENV, "python")
    model = mujoco.MjModel.from_xml_string(XML)
    data = mujoco.MjData(model)
    fn, m, d = mjstep.handles(model, data)

    def fails(model, data):
        raise mujoco.FatalError("boom")

    fresh.setattr(mujoco, "mj_step", fails)
    with caplog.at_level(logging.WARNING, logger="mjroll.mjstep"):
        mjstep.mj_step_call(fn, m, d)
    assert np.isnan(data.qpos).all()
    assert "FatalError: boom" in caplog.records[0].getMessage()


@pytest.mark.skipif(not JIT_ENABLED, reason="numba not active")
def test_a_takeoff_flown_through_the_fallback_is_the_fast_paths(fresh):
    """The first seconds of the paper case, both ways: the same C mj_step on the same structs,
    so the same state bit for bit."""
    from mjroll import config, sim

    def fly():
        s = sim.Simulation(config.load_scenario(config.builtin_scenario_path("paper_fig5")))
        assert not s.advance(until=3.0)
        return s.vehicle.data.qpos.copy(), s.procedure.li[1]

    fast, fast_way = fly(), mjstep.stepper().mode
    mjstep.stepper.cache_clear()
    fresh.setenv(mjstep.MODE_ENV, "python")
    slow, slow_way = fly(), mjstep.stepper().mode
    assert (fast_way, slow_way) == ("c", "python")
    np.testing.assert_array_equal(fast[0], slow[0])
    assert fast[1] == slow[1] > 0


def test_without_numba_the_loop_steps_with_mujoco_from_python():
    """MJROLL_NO_JIT=1 (read at import, so in a child process): the python way, no address."""
    code = ("import mujoco, numpy as np\n"
            "from mjroll import mjstep\n"
            "import test_mjstep as t\n"
            "way = mjstep.stepper()\n"
            "assert way.mode == 'python' and way.address == 0, way\n"
            "t._same(t._through_the_loops_call(), t._reference())\n"
            "print('ok')\n")
    env = dict(os.environ, MJROLL_NO_JIT="1")
    env.pop(mjstep.MODE_ENV, None)
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         cwd=os.path.dirname(__file__), timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


def test_the_tested_range_is_the_one_required():
    """pyproject.toml requires the MuJoCo versions mjstep names as tested, and this one is
    among them."""
    import tomllib
    from pathlib import Path

    from packaging.specifiers import SpecifierSet

    pyproject = Path(__file__).resolve().parents[2] / "pyproject.toml"
    if not pyproject.is_file():  # pragma: no cover - tests run from an unpacked sdist only
        return
    deps = tomllib.loads(pyproject.read_text())["project"]["dependencies"]
    assert f"mujoco{mjstep.TESTED}" in deps
    assert mujoco.__version__ in SpecifierSet(mjstep.TESTED)


@pytest.mark.skipif(not JIT_ENABLED, reason="numba not active")
def test_the_cli_reports_a_bad_mode_in_one_line_exit_2(fresh, tmp_path, capsys):
    """An environment the user set wrongly is bad input, not an internal error."""
    from mjroll import cli

    fresh.setenv(mjstep.MODE_ENV, "fast")
    code = cli.main(["run", "paper_fig5", "--quiet", "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1, err
    assert err[0].startswith("mjroll: error: MJROLL_MJSTEP='fast': allowed:"), err
    assert not (tmp_path / "o" / "summary.json").exists()


@pytest.mark.skipif(not JIT_ENABLED, reason="the zero clock is a compiled C function")
def test_quieted_timers_step_bit_identically(monkeypatch):
    """MuJoCo's clock feeds only mjData.timer: the Apache model stepped 2,000 times with
    the zero clock (mjstep.quiet_timers) and with MuJoCo's own is the same bit for bit, and
    the timers then read 0."""
    from mjroll.physics_model import assets_dir

    model = mujoco.MjModel.from_xml_path(str(assets_dir() / "runway_scene.xml"))
    saved = mujoco.get_mjcb_time()

    def fly(quiet):
        mujoco.set_mjcb_time(None)
        mjstep.quiet_timers.cache_clear()
        monkeypatch.setattr(mjstep, "_TIME_CALLBACK", [])
        if quiet:
            assert mjstep.quiet_timers()
        data = mujoco.MjData(model)
        data.qvel[0] = 10.0
        for _ in range(2000):
            mujoco.mj_step(model, data)
        return data.qpos.copy(), data.qvel.copy(), data.timer[mujoco.mjtTimer.mjTIMER_STEP]

    try:
        own = fly(False)
        quiet = fly(True)
        monkeypatch.setenv(mjstep.TIMERS_ENV, "1")
        mujoco.set_mjcb_time(None)
        mjstep.quiet_timers.cache_clear()
        assert not mjstep.quiet_timers()          # asked to keep MuJoCo's timers
    finally:
        mujoco.set_mjcb_time(saved)
        mjstep.quiet_timers.cache_clear()
    assert np.array_equal(own[0], quiet[0]) and np.array_equal(own[1], quiet[1])
    assert own[2].duration > 0.0 and quiet[2].duration == 0.0
    assert own[2].number == quiet[2].number == 2000
