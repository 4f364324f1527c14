"""The compiled takeoff loop against the Python pilot (the generic path), and its snapshots.

The paper pilot's law is written once (controllers/paper_kernel.py on controllers/blocks.py).
Flown compiled, the loop calls its C callback between steps; flown as the Python pilot
(PaperPilot without ``kernel()``), the loop stops whenever the pilot is due, the observation
and command go out as dataclasses, PaperPilot runs the plain-Python body of the same functions
on them and the controls come back. The two must fly the same takeoff to floating-point
reordering: the same events and distances within a millimetre-scale tolerance. That checks
the generic path (the copies both ways, the re-entry, the rate) and the compiled code against
Python's semantics of the same source. A plug-in pilot written here flies the generic path too.
"""

import numpy as np
import pytest

from mjroll import config, sim, units
from mjroll.controllers.paper_pilot import PaperPilot

FT = units.FT


def _run(name, overrides=(), python_pilot=False, monkeypatch=None):
    sc = config.load_scenario(config.builtin_scenario_path(name), overrides=list(overrides))
    if python_pilot:
        monkeypatch.setattr(PaperPilot, "kernel", None)
    try:
        return sim.run(sc)
    finally:
        if python_pilot:
            monkeypatch.undo()


@pytest.mark.parametrize("name, overrides", [
    ("paper_fig5", ["stop.max_time_s=60"]),
    ("category_a", ["engine_failure.at=time", "engine_failure.time_s=40", "stop.max_time_s=70"]),
    ("category_a", ["engine_failure.at=time", "engine_failure.time_s=56", "stop.max_time_s=90"]),
    # a light aircraft: the weight-on-wheels rule holds the collective and tilts the disc
    ("paper_fig5", ["vehicle.gross_weight_lb=14000", "stop.max_time_s=45"]),
])
def test_compiled_pilot_flies_as_the_python_pilot(name, overrides, monkeypatch):
    fast = _run(name, overrides)
    slow = _run(name, overrides, python_pilot=True, monkeypatch=monkeypatch)
    assert fast.outcome == slow.outcome
    a, b = fast.history, slow.history
    assert len(a["time"]) == len(b["time"])
    np.testing.assert_array_equal(a["phase"], b["phase"])
    for key in ("x", "cg_height", "pitch", "collective", "longitudinal_cyclic", "torque",
                "rotor_speed"):
        np.testing.assert_allclose(a[key], b[key], rtol=0, atol=1e-6, err_msg=key)
    for key in ("liftoff_distance", "rto_distance", "partial_cdp_distance", "cdp_distance"):
        if fast.summary.get(key) is not None or slow.summary.get(key) is not None:
            assert fast.summary[key] == pytest.approx(slow.summary[key], abs=1e-3), key


def test_a_fork_from_a_snapshot_flies_as_the_run_from_brake_release():
    """Snapshots along one all-engines path, forks with the engine failing at each point,
    taken out of order: each fork equals the takeoff flown from brake release with that
    failure, bit for bit (history, outcome, distances)."""
    import dataclasses

    sc = config.load_scenario(config.builtin_scenario_path("category_a"),
                              overrides=["engine_failure.at=time", "engine_failure.time_s=40",
                                         "stop.max_time_s=90"])
    never = dataclasses.replace(sc, engine_failure=dataclasses.replace(sc.engine_failure,
                                                                       time=1e9))
    base = sim.Simulation(never)
    snaps = {}
    for tf in (30.0, 50.0, 57.5):
        assert not base.advance(until=tf - 0.002)
        snaps[tf] = base.snapshot()
    for tf in (50.0, 30.0, 57.5):          # out of order: a fork must not spoil the others
        base.restore(snaps[tf])
        base.set_failure("time", tf)
        fork = base.run()
        direct = sim.run(dataclasses.replace(sc, engine_failure=dataclasses.replace(
            sc.engine_failure, time=tf)))
        assert fork.outcome == direct.outcome
        assert fork.summary["forked_at"] < tf
        for key in ("time", "x", "cg_height", "pitch", "collective", "torque", "rotor_speed"):
            np.testing.assert_array_equal(fork.history[key], direct.history[key], err_msg=key)
        np.testing.assert_array_equal(fork.history["qpos"], direct.history["qpos"])
        np.testing.assert_array_equal(fork.history["phase"], direct.history["phase"])
        for key in ("rto_distance", "cto_distance", "touchdown_sink_rate", "decision"):
            assert fork.summary.get(key) == direct.summary.get(key), key


def test_a_python_pilot_forks_too(monkeypatch):
    """The generic path (a Python pilot) snapshots its pilot object with the rest."""
    import dataclasses

    monkeypatch.setattr(PaperPilot, "kernel", None)
    sc = config.load_scenario(config.builtin_scenario_path("category_a"),
                              overrides=["engine_failure.at=time", "engine_failure.time_s=30",
                                         "stop.max_time_s=60"])
    never = dataclasses.replace(sc, engine_failure=dataclasses.replace(sc.engine_failure,
                                                                       time=1e9))
    base = sim.Simulation(never)
    base.advance(until=29.0)
    snap = base.snapshot()
    base.advance(until=35.0)            # the base path goes on; the pilot's state changes
    base.restore(snap)
    base.set_failure("time", 30.0)
    fork = base.run()
    direct = sim.run(sc)
    np.testing.assert_array_equal(fork.history["x"], direct.history["x"])
    assert fork.summary["rto_distance"] == direct.summary["rto_distance"]


@pytest.mark.parametrize("until", [20.0, 50.0, 62.0])
def test_the_history_row_against_mujocos_own_state(until):
    """The history has one writer (mjroll.history, compiled in the loop, its Python body in
    Recorder.record). Its row must match quantities taken independently from MuJoCo's own
    arrays by name (ground roll, climb, after the failure): the attitude from the free joint's
    quaternion (scipy's Euler decomposition), the wheel heights from the tyre geoms, the strut
    strokes from the strut tendons' lengths, the tyre loads from the named touch sensors, and
    the torque gauge from the engine's powers; the compiled and Python bodies agree."""
    from scipy.spatial.transform import Rotation

    from mjroll import history
    from mjroll._jit import py_func

    s = sim.Simulation(config.load_scenario(config.builtin_scenario_path("paper_fig5")))
    assert not s.advance(until=until)
    veh, fl = s.vehicle, s.flight
    m, d = veh.model, veh.data
    recorder = sim.Recorder(2, m.nq, veh.wheel_names)
    recorder.record(veh, s.time, s.procedure.phase, 0.0, fl)
    row = dict(zip(history.history_names(veh.wheel_names), recorder.buffer[0]))
    compiled = np.full_like(recorder.buffer[0], np.nan)
    history.record_row(compiled, s.time, d.qpos, d.qvel, 0.0, sim.Recorder.ground_args(veh),
                       sim.Recorder.flight_args(fl))
    python = np.full_like(compiled, np.nan)
    py_func(history.record_row)(python, s.time, d.qpos, d.qvel, 0.0,
                                sim.Recorder.ground_args(veh), sim.Recorder.flight_args(fl))
    np.testing.assert_allclose(compiled, recorder.buffer[0], rtol=1e-13, atol=1e-13)
    np.testing.assert_array_equal(python, recorder.buffer[0])
    # attitude: R = Rz(-yaw) Ry(-pitch) Rx(roll) of the z-up frames (mjroll.frames), from
    # the free joint's quaternion (xmat is MuJoCo's last RK4 stage, O(dt^2) from qpos)
    w, x, y, z = d.joint("root").qpos[3:7]
    zyx = Rotation.from_quat([x, y, z, w]).as_euler("ZYX")      # (-yaw, -pitch, roll)
    assert row["roll"] == pytest.approx(zyx[2], abs=1e-9)
    assert row["pitch"] == pytest.approx(-zyx[1], abs=1e-9)
    assert row["yaw"] == pytest.approx(-zyx[0], abs=1e-9)
    for k, w in enumerate(("left", "right", "tail")):
        tyre = d.geom(f"tire_{w}")
        radius = m.geom(f"tire_{w}").size[0]
        assert row[f"wheel_height_{w}"] == pytest.approx(tyre.xpos[2] - radius, abs=1e-9)
        assert row[f"tire_load_{w}"] == pytest.approx(d.sensor(f"tire_load_{w}").data[0],
                                                      rel=1e-12)
        tendon = m.tendon(f"strut_{w}")
        stroke = m.tendon_range[tendon.id, 1] - d.ten_length[tendon.id]
        assert row[f"strut_stroke_{w}"] == pytest.approx(stroke, abs=1e-5)
    p100 = fl.data.engine.power_100pct
    assert row["torque"] == pytest.approx(
        fl.engine.power_delivered / (p100 * fl.rotor_speed), rel=1e-12)
    assert row["rotor_speed"] == fl.rotor_speed
    v = d.qvel[:3] - fl.wind
    assert row["tas"] == pytest.approx(float(np.linalg.norm(v)), rel=1e-12)


class TinyPilot:
    """A plug-in pilot written here (no ``kernel()``: the loop's generic path calls it from
    Python): the collective rises at a fixed rate from where it starts, the rest is centred."""

    RATE = 0.02   # [rad/s]

    def __init__(self, dt, gain_scale, gains_file):
        self.dt, self.seen = dt, []

    def reset(self, obs, command, controls):
        self.t0, self.c0 = obs.time, controls.collective

    def step(self, obs, command, controls):
        self.seen.append(obs.time)
        controls.collective = self.c0 + self.RATE * (obs.time - self.t0)
        controls.longitudinal = controls.lateral = controls.pedal = 0.0


def test_a_plug_in_pilot_flies_through_the_generic_path(monkeypatch):
    """``module:Class`` with the opt-in: the loop calls the pilot at its rate, and the controls
    it sets are the ones flown."""
    from mjroll import pilots

    monkeypatch.setenv(pilots.ALLOW_CODE_ENV, "1")
    sc = config.load_scenario(config.builtin_scenario_path("paper_fig5"),
                              overrides=[f"pilot.controller={__name__}:TinyPilot"])
    s = sim.Simulation(sc)
    assert not s.advance(until=3.0)
    pilot, proc = s.procedure.pilot, s.procedure
    assert type(pilot).__name__ == "TinyPilot" and proc.kernel is None
    seen = np.array(pilot.seen)
    assert len(seen) >= 2.9 / pilot.dt
    np.testing.assert_allclose(np.diff(seen), pilot.dt, rtol=0, atol=1e-9)
    assert s.flight.controls.collective == pytest.approx(
        pilot.c0 + TinyPilot.RATE * (seen[-1] - pilot.t0), rel=0, abs=1e-12)
    flown = s.recorder.arrays()["collective"]     # the history: what the aircraft flew
    assert flown[-1] > flown[0] and np.all(np.diff(flown) >= 0.0)
