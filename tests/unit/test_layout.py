"""The declared packed arrays (mjroll.layout) and the one implementation of each formula the
kernels share (Euler angles, wheel height, torque gauge), against independent references:
offsets counted again in the test, scipy's rotations, a hand-built rotation matrix, a wheel
geometry written here, and the torque-gauge definition of mjroll.engine's docstring."""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from mjroll import (engine, flight, forces, frames, gear_kernel, layout, loop, phases, surfaces,
                    types, vehicle)
from mjroll._jit import py_func


def test_offsets_sizes_and_constants_follow_the_declaration():
    lay = layout.Layout("demo", ("a", ("b", 3), layout.Field("c", const="X_SEE")), prefix="X_",
                        size_const="N_X")
    assert lay.size == 5 and len(lay) == 5
    assert lay.constants() == {"X_A": 0, "X_B": 1, "X_SEE": 4, "N_X": 5}
    assert lay.slice("b") == slice(1, 4)
    arr = lay.zeros()
    arr[:] = [1.0, 2.0, 3.0, 4.0, 5.0]
    view = lay.view(arr)
    assert view["a"] == 1.0 and list(view["b"]) == [2.0, 3.0, 4.0] and view["c"] == 5.0
    view["c"] = 9.0                      # a view: writes go to the array
    assert arr[4] == 9.0
    d = lay.as_dict(arr)
    assert d["a"] == 1.0 and list(d["b"]) == [2.0, 3.0, 4.0]
    rows = lay.full(np.nan, 4)
    rows[:, 0] = np.arange(4)
    assert list(lay.view(rows)["a"]) == [0.0, 1.0, 2.0, 3.0]
    with pytest.raises(ValueError):
        layout.Layout("bad", ("a", "a"))


@pytest.mark.parametrize("lay", [v for v in vars(layout).values()
                                 if isinstance(v, layout.Layout)], ids=lambda v: v.name)
def test_every_declared_layout_is_contiguous(lay):
    """Each field starts where the one before ends (counted here from the widths)."""
    at = 0
    for f in lay.fields:
        assert lay.offset(f.name) == at
        at += f.width
    assert lay.size == at
    assert sorted(lay.constants().values())[: len(lay.fields)] == sorted(
        lay.offset(f.name) for f in lay.fields)


def test_modules_bind_the_declared_constants():
    """The constants the kernels (and controllers/) index with are the declarations'."""
    for module, lay in ((types, layout.OBSERVATION), (types, layout.COMMAND),
                        (types, layout.CONTROLS), (forces, layout.FORCE_OUT),
                        (forces, layout.FORCE_STATE), (engine, layout.ENGINE_STATE),
                        (engine, layout.ENGINE_PARAMS), (flight, layout.FLIGHT_PARAMS),
                        (phases, layout.PHASE_STATE), (phases, layout.PLAN),
                        (loop, layout.LOOP_INTS), (loop, layout.CHECK_STATE),
                        (vehicle, layout.STRUT_PARAMS), (surfaces, layout.SURFACE),
                        (forces, layout.SURFACE), (forces, layout.SURFACE_OUT)):
        for name, value in lay.constants().items():
            assert getattr(module, name) == value, (module.__name__, name)
    # a few by hand: the names other code relies on
    assert (types.O_AIRSPEED, types.N_OBS, types.K_BRAKE, types.C_TOSS) == (5, 25, 4, 8)
    # 27 outputs: 6 wrench, 2 powers, 9 main rotor, 2 tail rotor, download, fuselage drag,
    # tail-rotor fin factor, hub height, 3 hub moment, airspeed (each surface's loads are its
    # SURFACE_OUT row)
    assert (forces.OUT_MAIN_THRUST, forces.OUT_SIZE_TOTAL, engine.ES_POWER_DELIVERED) == (8, 27, 10)
    # a surface row: its 16 aerodynamic parameters (area .. ground, what surface_force reads),
    # 2 flags, the 6 schedule values and the 3 coordinates of its point
    assert (surfaces.SF_NPARAM, surfaces.SF_GROUND, forces.SF_SIZE) == (16, 15, 27)
    assert phases.EV_BASE + phases.EV_SIZE * len(phases.EVENTS) == phases.N_PHASE_STATE


def test_the_history_row_declares_its_columns():
    from mjroll import history

    wheels = ("left", "right", "tail", "nose")   # any wheel list: 29 channels + 3 per wheel
    row = layout.history_layout(wheels)
    assert history.history_names(wheels) == row.names
    assert len(history.history_channels(wheels)) == row.size == 29 + 3 * 4
    assert layout.HISTORY.size == layout.H_WHEELS == 29
    # the per-wheel block: quantity q of wheel k of n at H_WHEELS + q n + k
    assert row.offset("wheel_height_nose") == 29 + 3
    assert row.offset("tire_load_left") == 29 + 4
    assert row.offset("strut_stroke_right") == 29 + 2 * 4 + 1
    assert layout.history_wheels(row.names) == wheels
    assert layout.history_wheels([c[1] for c in history.history_channels(wheels)]) == wheels
    suffix_factor = {"_s": 1.0, "_ft": 0.3048, "_kt": 1852.0 / 3600.0, "_fpm": 0.3048 / 60,
                     "_deg": math.pi / 180, "_deg_s": math.pi / 180, "_lbf": 4.4482216152605,
                     "_in": 0.0254, "_pct": 0.01, "_shp": 745.69987158227022,
                     "_ft_s": 0.3048, "factor": 1.0}
    for name, column, factor, fmt in history.history_channels(wheels):
        suffix = max((s for s in suffix_factor if column.endswith(s)), key=len)
        assert factor == pytest.approx(suffix_factor[suffix], rel=1e-12), column
        assert fmt.format(1.0)
    assert layout.HISTORY.offset("tas") == layout.H_FLIGHT


# ------------------------------------------------------------------ one formula each
def _quaternions(n=200, seed=3):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    return q


def test_euler_angles_against_scipy():
    """mjroll's aerospace angles of the z-up frames: R = Rz(-yaw) Ry(-pitch) Rx(roll)."""
    for w, x, y, z in _quaternions():
        zyx = Rotation.from_quat([x, y, z, w]).as_euler("ZYX")
        expected = (zyx[2], -zyx[1], -zyx[0])
        q = np.array([0.0, w, x, y, z])          # at an offset, as in qpos
        got = frames.euler_angles(q, 1)
        assert got == pytest.approx(expected, abs=1e-12)
        assert py_func(frames.euler_angles)(q, 1) == pytest.approx(expected, abs=1e-12)
        assert frames.euler_from_quat((w, x, y, z)) == pytest.approx(expected, abs=1e-12)


def test_euler_angles_of_a_hand_built_rotation():
    """10 deg right wing down, 5 deg nose up, 20 deg nose right, composed by hand."""
    roll, pitch, yaw = np.radians([10.0, 5.0, 20.0])

    def rx(a):
        return np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])

    def ry(a):
        return np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])

    def rz(a):
        return np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])

    r = rz(-yaw) @ ry(-pitch) @ rx(roll)
    # the nose (body x) points down the runway turned to the right (-y) and up
    assert r[1, 0] < 0 and r[2, 0] > 0
    got = frames.euler_from_rotation(r[0, 0], r[1, 0], r[2, 0], r[2, 1], r[2, 2])
    assert got == pytest.approx((roll, pitch, yaw), abs=1e-12)


def test_wheel_height_of_a_written_geometry():
    """A wheel centre 0.30 m above the runway with a 0.32-m tyre is deflected by 2 cm."""
    site_xpos = np.array([[0.0, 0.0, 5.0], [1.0, 2.0, 0.30], [4.0, 0.0, 1.25]])
    assert gear_kernel.wheel_height(site_xpos, 1, 0.32) == pytest.approx(-0.02, abs=1e-15)
    assert py_func(gear_kernel.wheel_height)(site_xpos, 2, 0.25) == pytest.approx(1.0, abs=1e-15)


def test_torque_gauge_is_power_over_the_100_percent_power_at_this_rotor_speed():
    """torque = P / (P_100 * Nr): at 95 % Nr, 1 MW of a 2-MW scale reads 52.6 %."""
    ep, es = layout.ENGINE_PARAMS.zeros(), layout.ENGINE_STATE.zeros()
    ep[engine.EP_P100] = 2.0e6
    es[engine.ES_POWER_DELIVERED], es[engine.ES_POWER_AVAILABLE] = 1.0e6, 1.5e6
    for f in (engine.torque_gauge, py_func(engine.torque_gauge)):
        torque, available = f(ep, es, 0.95)
        assert torque == pytest.approx(1.0 / (2.0 * 0.95), rel=1e-15)
        assert available == pytest.approx(1.5 / (2.0 * 0.95), rel=1e-15)
