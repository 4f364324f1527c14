"""Fig. 9 at TOSS: the paper pilot's technique against the shortest roll the aircraft allows
(issue 19, :mod:`mjroll.ground_roll_bound`).

The paper's second minimum, liftoff at TOSS with the CDP at 35 ft, is about 3500 ft. Nearly
all of it is the ground roll, and the roll is technique. The bound search flies the TOSS
branch with the disc pushed further forward and the stick moved more briskly, keeping only
candidates with every tyre loaded and the torque within P_GR all through the roll. Checked
here, independently of the search's own bookkeeping: the best candidate is re-flown and its
history read directly (every tyre's load above zero on every ground-roll sample, the torque
at most P_GR + 0.5 %), it succeeds, and it is shorter than the paper pilot's technique, which
itself is within 5 % of the paper's 3500 ft.
"""

import numpy as np
import pytest

from mjroll import units
from mjroll.config import builtin_scenario_path, load_scenario
from mjroll.ground_roll_bound import report, toss_branch_bound
from mjroll.sim import run

FT = units.FT


@pytest.fixture(scope="module")
def bound():
    result = toss_branch_bound("paper_fig5", tilts_deg=(6.0, 10.0, 14.0, 18.0),
                               gain_factors=(1.0, 6.0), workers=2)
    print("\n" + report(result))
    return result


def test_the_paper_technique_gives_the_papers_toss_branch(bound):
    paper = bound["paper"]
    assert paper["outcome"] == "success", paper["reason"]
    assert paper["cto_distance"] == pytest.approx(3500 * FT, rel=0.05)


def test_the_bound_is_feasible_by_its_own_history_and_shorter(bound, tmp_path):
    best = bound["best"]
    assert best is not None
    assert best["cto_distance"] < 0.8 * bound["paper"]["cto_distance"]
    # re-fly the best candidate and read its roll directly
    from mjroll.ground_roll_bound import _gains_variant
    from mjroll.runnable import pilot_gains_file
    from mjroll.vehicles import vehicle_spec

    path = builtin_scenario_path("paper_fig5")
    base = load_scenario(path)
    gains = _gains_variant(pilot_gains_file(base, vehicle_spec("apache")), best["tilt_deg"],
                           best["gain_factor"], tmp_path)
    r = run(load_scenario(path, overrides=[
        f"procedure.liftoff_speed_kt={bound['toss'] / units.KT:.10g}",
        "procedure.cdp_height_ft=35", f"pilot.gains_file={gains}"]))
    assert r.outcome == "success", r.summary["reason"]
    h = r.history
    roll = h["phase"] == "ground_roll"
    for wheel in ("left", "right", "tail"):
        assert np.all(h[f"tire_load_{wheel}"][roll] > 0.0), wheel
    assert np.max(h["torque"][roll]) <= base.procedure.ground_roll_torque + 0.005
    assert r.summary["cto_distance"] == pytest.approx(best["cto_distance"], rel=1e-9)


def test_the_limit_says_what_stops_a_shorter_roll(bound):
    assert bound["limit"]
    assert "pushing further fails" in bound["limit"] or "grid" in bound["limit"]
