"""Regression against the paper ([PAPER] = shared/reference/roll_on_takeoff_paper.md).

Expected values and where they are in the paper:
- Fig. 5i text: liftoff distance 2100 ft (all wheels 1 ft up), CDP crossed at 2450 ft.
- Table 1 "Nominal": continued-takeoff distance 3614 ft, time 80.9 s, min wheel height 34.4 ft.
- Fig. 5g text: the minimum wheel height is set by the tail wheel.
- Fig. 5h text: +1200 ft/min peak AEO climb, -900 ft/min in the dive, 100 ft/min OEI climb.
- Figs. 5j-5n text: the aircraft stays well aligned with the centreline (mjroll: < 5 ft).
- Table 1: gains x0.9 -> distance +1.85 %, x1.1 -> -4.12 %; min wheel height +0.4 / +0.2 ft.
The tolerances are those of the project's acceptance list (issue 4).
"""

import math

import numpy as np
import pytest

from mjroll import units
from mjroll.config import builtin_scenario_path, load_scenario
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


@pytest.mark.parametrize("key, paper, rel", [
    ("liftoff_distance", 2100 * FT, 0.10),
    ("cdp_distance", 2450 * FT, 0.10),
    ("cto_distance", 3614 * FT, 0.08),
    ("time", 80.9, 0.10),
])
def test_distances_and_time(nominal, key, paper, rel):
    assert nominal.summary[key] == pytest.approx(paper, rel=rel)


def test_lowest_point_after_the_decision_point(nominal):
    s = nominal.summary
    assert s["min_wheel_height"] == pytest.approx(34.4 * FT, abs=4 * FT)
    assert s["min_wheel_height_wheel"] == "tail"


def test_climb_rates(nominal):
    s = nominal.summary
    assert s["max_climb_rate"] == pytest.approx(1200 * FPM, abs=250 * FPM)
    assert s["min_climb_rate"] == pytest.approx(-900 * FPM, abs=300 * FPM)
    assert s["final_climb_rate"] >= 100 * FPM
    assert s["final_speed"] >= s["toss"] - 1.0 * units.KT


def test_lateral_drift_and_checks(nominal):
    s = nominal.summary
    assert s["max_lateral_drift"] < 5 * FT
    assert s["check_floor_ok"] and s["check_toss_reached"] and s["check_contingency_ok"]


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
    base = nominal.summary
    low, high = table1[0.9].summary, table1[1.1].summary
    assert low["cto_distance"] > base["cto_distance"] > high["cto_distance"]
    for s in (low, high):
        assert abs(s["cto_distance"] / base["cto_distance"] - 1.0) < 0.06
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
