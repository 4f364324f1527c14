"""Regression against the paper ([PAPER] = shared/reference/roll_on_takeoff_paper.md).

Expected values and where they are in the paper:
- Fig. 5i text: liftoff distance 2100 ft (all wheels 1 ft up), CDP crossed at 2450 ft.
- Table 1 "Nominal": continued-takeoff distance 3614 ft, time 80.9 s, min wheel height 34.4 ft.
- Fig. 5g text: the minimum wheel height is set by the tail wheel.
- Fig. 5h text: +1200 ft/min peak AEO climb, -900 ft/min in the dive, 100 ft/min OEI climb.
- Figs. 5j-5n text: the aircraft stays well aligned with the centreline (mjroll: < 5 ft).
- Table 1: gains x0.9 -> distance +1.85 %, x1.1 -> -4.12 %; min wheel height +0.4 / +0.2 ft.
The tolerances are those of the project's acceptance lists (issues 4 and 19: distances within
5 %, time within 8 %, lowest point within 4 ft, Table 1's directions by half its magnitudes).
"""

import math

import numpy as np
import pytest

from mjroll import units
from mjroll.config import builtin_scenario_path, load_scenario
from mjroll import sim
from mjroll.sim import run

FT, FPM = units.FT, units.FPM


def _run(*overrides):
    return run(load_scenario(builtin_scenario_path("paper_fig5"), overrides=list(overrides)))


@pytest.fixture(scope="module")
def nominal():
    return _run()


@pytest.fixture(scope="module")
def table1():
    return {g: _run(f"pilot.gain_scale={g}") for g in (0.9, 1.1)}


def test_outcome(nominal):
    assert nominal.outcome == "success", nominal.summary["reason"]


@pytest.mark.parametrize("key, paper", [
    ("liftoff_distance", 2100 * FT),
    ("cdp_distance", 2450 * FT),
    ("cto_distance", 3614 * FT),
])
def test_distances(nominal, key, paper):
    """Issue 19's acceptance: within 5 % of the paper (it was 10 / 10 / 8 % before the ground
    roll tracked V_LO)."""
    assert nominal.summary[key] == pytest.approx(paper, rel=0.05)


def test_time(nominal):
    """Table 1: 80.9 s from brake release to the end point, within 8 % (issue 19). The
    ground roll tracking V_LO builds its acceleration up as the roll goes on, as the paper's
    mean roll speed of about 0.43 V_LO implies."""
    assert nominal.summary["time"] == pytest.approx(80.9, rel=0.08)


def test_lowest_point_after_the_decision_point(nominal):
    s = nominal.summary
    assert s["min_wheel_height"] == pytest.approx(34.4 * FT, abs=4 * FT)
    assert s["min_wheel_height_wheel"] == "tail"


def test_climb_rates(nominal):
    s = nominal.summary
    assert s["max_climb_rate"] == pytest.approx(1200 * FPM, abs=250 * FPM)
    assert s["min_climb_rate"] == pytest.approx(-900 * FPM, abs=300 * FPM)
    assert s["final_speed"] >= s["toss"] - 1.0 * units.KT


def test_final_climb_is_the_trims_at_toss(nominal):
    """At the end the aircraft climbs on one engine just above TOSS (the pilot's margin): the
    trim's climb at that speed (100 ft/min at TOSS defines it, [PAPER] V) within 10 ft/min."""
    from mjroll.trim import Trimmer

    s = nominal.summary
    trimmer = Trimmer(s["gross_mass"], 0.0, 288.15)
    oei = trimmer.oei_torque_pct()
    assert trimmer.climb_rate_at_torque(s["toss"], oei) == pytest.approx(100 * FPM, abs=2 * FPM)
    # the pilot flies TOSS + 0.5 kt (procedure.toss_margin_kt): the trim's climb there
    assert s["final_speed"] == pytest.approx(s["toss"] + 0.5 * units.KT, abs=0.5 * units.KT)
    climb = trimmer.climb_rate_at_torque(s["final_speed"], oei)
    assert s["final_climb_rate"] == pytest.approx(climb, abs=10 * FPM)


def test_lateral_drift_and_checks(nominal):
    s = nominal.summary
    assert s["max_lateral_drift"] < 5 * FT
    assert s["check_floor_ok"] and s["check_toss_reached"] and s["check_contingency_ok"]


def test_recovery_is_smooth(nominal):
    """After the failure: a peak pitch rate a pilot would use and no sustained oscillation
    (pitch and roll rates within +/- 3 deg/s from 6 s after the failure). The pilot commands
    at most 8 deg/s (its data file); 12 deg/s allows for the rate loop's overshoot. No
    published Category A pitch-rate figure was found (docs/references.md), so 12 deg/s is
    mjroll's criterion: about half the 22 deg/s of the pilot it replaced."""
    h, s = nominal.history, nominal.summary
    t = h["time"] - h["time"][0]
    after = t >= s["engine_failure_time"]
    late = t >= s["engine_failure_time"] + 6.0
    assert np.max(np.abs(h["pitch_rate"][after])) < 12.0 * units.DEG
    assert np.max(np.abs(h["pitch_rate"][late])) < 3.0 * units.DEG
    assert np.max(np.abs(h["roll_rate"][late])) < 3.0 * units.DEG


def _kicked_at_liftoff(nominal, kick):
    """The paper case with the attitude kicked by ``kick`` [rad] at the instant of liftoff (a
    gust): flown to the step of the nominal liftoff (the two are the same path up to it),
    kicked, flown on. The distance must not depend on a transient attitude at the hand-over."""
    import mujoco

    s = sim.Simulation(load_scenario(builtin_scenario_path("paper_fig5")))
    assert not s.advance(until=nominal.summary["liftoff_time"] + 1e-9)
    q = s.vehicle.data.qpos
    rq = int(s.vehicle.model.joint("root").qposadr[0])
    half = -0.5 * kick  # body y points left: nose up is a negative rotation
    dq = np.array([math.cos(half), 0.0, math.sin(half), 0.0])
    out = np.empty(4)
    mujoco.mju_mulQuat(out, q[rq + 3:rq + 7].copy(), dq)
    q[rq + 3:rq + 7] = out
    mujoco.mj_forward(s.vehicle.model, s.vehicle.data)
    return s.run()


@pytest.mark.parametrize("kick_deg", [-2.0, 2.0])
def test_distance_barely_moves_with_the_liftoff_attitude(nominal, kick_deg):
    r = _kicked_at_liftoff(nominal, kick_deg * units.DEG)
    t = r.history["time"] - r.history["time"][0]
    i = int(np.searchsorted(t, r.summary["liftoff_time"] + 0.05))
    assert r.history["pitch"][i] - nominal.history["pitch"][i] == pytest.approx(
        kick_deg * units.DEG, abs=0.5 * units.DEG)          # the kick is there
    assert r.outcome == "success", r.summary["reason"]
    assert abs(r.summary["cto_distance"] / nominal.summary["cto_distance"] - 1.0) < 0.03


def test_phase_sequence_is_driven_by_the_state(nominal):
    h = nominal.history
    phases = [p for i, p in enumerate(h["phase"]) if i == 0 or p != h["phase"][i - 1]]
    assert phases == ["ground_roll", "aeo_climb", "oei"]
    first_oei = int(np.argmax(h["phase"] == "oei"))
    low = min(h["wheel_height_left"][first_oei], h["wheel_height_right"][first_oei],
              h["wheel_height_tail"][first_oei])
    assert low == pytest.approx(74 * FT, abs=0.5 * FT)      # the failure is at the CDP height
    first_climb = int(np.argmax(h["phase"] == "aeo_climb"))
    assert h["tas"][first_climb] >= 45 * units.KT - 0.01   # collective raised at V_LO


def test_table1_gain_sensitivity(nominal, table1):
    """Table 1: gains x0.9 lengthen the CTO by 1.85 %, x1.1 shorten it by 4.12 %; mjroll's
    must move the same ways by at least half as much (issue 19), and not by more than 6 %
    (the paper: "very little sensitivity"); the lowest point barely moves (paper: 0.4 and
    0.2 ft)."""
    base = nominal.summary
    low, high = table1[0.9].summary, table1[1.1].summary
    up = low["cto_distance"] / base["cto_distance"] - 1.0
    down = high["cto_distance"] / base["cto_distance"] - 1.0
    print(f"\nTable 1: x0.9 {100 * up:+.2f} % (paper +1.85 %), x1.1 {100 * down:+.2f} % "
          f"(paper -4.12 %)")
    assert 0.5 * 0.0185 <= up < 0.06
    assert -0.06 < down <= -0.5 * 0.0412
    for s in (low, high):
        assert abs(s["min_wheel_height"] - base["min_wheel_height"]) < 2 * FT


def test_all_engines_takeoff_ends_at_50_ft():
    r = run(load_scenario(builtin_scenario_path("paper_aeo")))
    s = r.summary
    assert r.outcome == "success", s["reason"]
    assert s["takeoff_distance"] > s["liftoff_distance"]
    assert "oei" not in set(r.history["phase"])
    i = np.searchsorted(r.history["x"] - r.history["x"][0], s["takeoff_distance"])
    h = min(r.history[f"wheel_height_{w}"][i] for w in ("left", "right", "tail"))
    assert h == pytest.approx(50 * FT, abs=1 * FT)


@pytest.mark.parametrize("liftoff_kt", [35, 45, 55, 61, 70])
@pytest.mark.parametrize("cdp_ft", [35, 140])
def test_envelope_never_diverges(liftoff_kt, cdp_ft):
    r = _run(f"procedure.liftoff_speed_kt={liftoff_kt}", f"procedure.cdp_height_ft={cdp_ft}")
    assert r.outcome != "diverged", r.summary["reason"]
    assert all(math.isfinite(v) for v in r.history["x"])


def test_no_takeoff_safety_speed_is_a_stated_outcome():
    """At 23,000 lb no airspeed gives 100 ft/min on one engine (61 %): the continued takeoff
    cannot be flown, and the run says so instead of flying with an undefined TOSS."""
    r = _run("vehicle.gross_weight_lb=23000", "procedure.toss_kt=null")
    assert r.outcome == "no_toss", r.summary["reason"]
    assert "100 ft/min" in r.summary["reason"] and "23000 lb" in r.summary["reason"]
