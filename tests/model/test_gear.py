"""Landing gear and tyre contact: static loads, calibration, drop, tow (issue 2 'Must show').

Expected values and their sources:
- tyre normal loads sum to the weight within 0.5 %; main/tail split equals the lever-arm
  split from the CG and wheel positions within 2 % (statics);
- static strut stroke about 40 % of the full stroke [DOSSIER s11 gap 8, E]: accepted 30-50 %;
- tyre deflection = load / stated stiffness (the solref calibration, tools/tire_solref.py)
  within 2 %, and between 10 % and 35 % of the tyre radius (a loaded aircraft tyre; the
  dossier's main-tyre estimate is ~32 % section deflection at rated load, s6);
- towed: drag = rolling friction x normal load within 10 %; drift < 0.1 m over 500 m;
  heading within 0.5 deg (locked tail wheel).
"""

import math

import numpy as np
import pytest

from mjroll import config, sim, units
from mjroll.vehicle import WHEELS, Vehicle


def _scenario(name, *overrides):
    return config.load_scenario(config.builtin_scenario_path(name), overrides=overrides)


@pytest.fixture(scope="module")
def parked_result():
    # Released 1 cm above the static pose with the clock running from release; "settled"
    # means every speed below 1 mm/s (sim.SETTLED_SPEED). (From 2 cm it takes 3.2 s: the
    # heave mode on tyre + strut in series has a damping ratio of only ~0.15.)
    return sim.run(
        _scenario(
            "parked",
            "simulation.settle_time_s=0",
            "initial.drop_height_m=0.01",
            "stop.max_time_s=5",
        )
    )


def test_parked_settles_within_3_s_without_warnings(parked_result):
    s = parked_result.summary
    assert s["outcome"] == "success", s["reason"]
    assert s["settle_time"] is not None and s["settle_time"] <= 3.0


def test_parked_loads_sum_to_weight(parked_result):
    s = parked_result.summary
    assert abs(s["load_sum_error"]) < 0.005


def test_parked_main_tail_split_matches_lever_arms(parked_result):
    s = parked_result.summary
    assert s["tail_load_fraction"] == pytest.approx(s["tail_load_fraction_lever"], rel=0.02)
    # The dossier's estimate for a CG at FS 202: about 19 % on the tail wheel (s6).
    assert 0.15 < s["tail_load_fraction"] < 0.23


def test_parked_strut_strokes_and_tyre_deflections_are_plausible(parked_result):
    s = parked_result.summary
    v = Vehicle()
    for k, w in enumerate(WHEELS):
        assert 0.30 <= s[f"strut_stroke_fraction_{w}"] <= 0.50, w
        deflection = s[f"tire_deflection_{w}"]
        assert deflection == pytest.approx(s[f"tire_load_{w}"] / v.gear.tire_stiffness[k], rel=0.02), w
        assert 0.10 * v.gear.tire_radius[k] <= deflection <= 0.35 * v.gear.tire_radius[k], w


def test_parked_keyframe_is_static():
    v = Vehicle()
    start = v.data.qpos.copy()
    for _ in range(int(2.0 / v.timestep)):
        v.step()
    moved = np.abs(v.data.qpos[:3] - start[:3]).max()
    assert moved < 1e-3
    assert np.abs(v.data.qvel[:6]).max() < 1e-3


def test_tyre_stiffness_is_independent_of_gross_weight():
    # The calibrated stiffness must hold at other weights (body_invweight0 is not recomputed).
    for weight_lb in (15000, 21000, 23000):
        v = Vehicle(gross_mass=weight_lb * units.LB)
        for _ in range(int(3.0 / v.timestep)):
            v.step()
        loads = v.tire_loads()
        deflections = -v.wheel_heights()
        np.testing.assert_allclose(loads / deflections, v.gear.tire_stiffness, rtol=0.02)
        assert loads.sum() == pytest.approx(v.weight, rel=0.005)


@pytest.fixture(scope="module")
def drop_result():
    return sim.run(_scenario("drop", "stop.max_time_s=8"))


def test_drop_from_0_3_m_settles(drop_result):
    s = drop_result.summary
    h = drop_result.history
    assert s["outcome"] == "success", s["reason"]
    v = Vehicle()
    static = v.tire_loads()
    for k, w in enumerate(WHEELS):
        peak = s[f"peak_tire_load_{w}"]
        assert math.isfinite(peak) and peak > 1.2 * static[k], w  # an impact happened
    # The rebound dies out: settled before the end, and no bounce late in the run.
    assert s["settle_time"] is not None and s["settle_time"] < 6.0
    late = h["time"] > 6.0
    assert np.abs(h["climb_rate"][late]).max() < 1e-3
    # No sinking through the runway: ends at the static deflection, and the hub never
    # reaches the runway. (The peak tyre deflections, 54 % of the radius on the mains and 86 %
    # on the tail, are large for a 2.4 m/s touchdown: the linear struts of this model have no
    # gas-spring preload; see the README's known limitations.)
    for k, w in enumerate(WHEELS):
        assert h[f"wheel_height_{w}"][-1] == pytest.approx(-static[k] / v.gear.tire_stiffness[k], abs=0.002)
        assert h[f"wheel_height_{w}"].min() > -v.gear.tire_radius[k]


@pytest.fixture(scope="module")
def tow_result():
    return sim.run(_scenario("towed"))


def test_tow_drag_equals_rolling_friction_times_load(tow_result):
    s = tow_result.summary
    assert s["outcome"] == "success", s["reason"]
    assert s["distance"] >= 500.0 - 1.0
    weight = Vehicle().weight
    mu = Vehicle().gear.rolling_friction
    assert s["mean_tow_force"] == pytest.approx(mu * weight, rel=0.10)
    assert s["mean_tow_force"] == pytest.approx(s["rolling_drag_predicted"], rel=0.10)


def test_tow_tracks_the_centreline(tow_result):
    s = tow_result.summary
    assert s["max_lateral_drift"] < 0.1
    assert s["max_heading_deviation"] < math.radians(0.5)
    assert s["final_ground_speed"] == pytest.approx(10 * units.KT, rel=0.02)
