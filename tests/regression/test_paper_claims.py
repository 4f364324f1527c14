"""The paper's claims about the rejected takeoff ([PAPER] VI), checked with its own points.

The paper flies no rejected takeoff; it expects that "the lower liftoff airspeed would
result in a much lower RTO distance", and that "for the liftoff speeds below the TOSS, the
CTO distance is much longer than the RTO distance". Both are checked here at the paper's
points (21,000 lb, sea level ISA): its two optimal liftoff speeds, 38 kt with the CDP at
130 ft and TOSS with the CDP at 35 ft ([PAPER] VI), and the 45-kt case of Fig. 5 with the CDP
at 74 ft. At each point the two critical failures of FAR 29.55 are flown
(:func:`mjroll.runway.critical_pair`): the last failure that is rejected (recognised just
before the CDP: the longest RTO) and the first that is continued. The references are the
paper's published points and its words, not mjroll numbers; where mjroll does not reach the
claim, the test is a strict xfail that says by how much.
"""

import pytest

from mjroll import runway, units
from mjroll.config import builtin_scenario_path, load_scenario

FT, KT = units.FT, units.KT

# [PAPER] VI (38 kt / 130 ft, TOSS / 35 ft) and V, Fig. 5 (45 kt / 74 ft)
POINTS = {"38 kt": (38.0, 130.0), "45 kt": (45.0, 74.0), "TOSS": (None, 35.0)}


def _scenario(v_kt, cdp_ft, recognition_s):
    sets = [f"engine_failure.recognition_time_s={recognition_s}",
            f"procedure.cdp_height_ft={cdp_ft}"]
    path = builtin_scenario_path("category_a")
    if v_kt is None:
        v_kt = runway.scenario_toss(load_scenario(path, overrides=sets)) / KT
    return load_scenario(path, overrides=sets + [f"procedure.liftoff_speed_kt={v_kt}"])


@pytest.fixture(scope="module")
def pairs():
    out = {}
    for rec in (0.0, 1.0):
        for name, (v, h) in POINTS.items():
            out[name, rec] = runway.critical_pair(_scenario(v, h, rec))
    print("\ncritical failures at the paper's points (21,000 lb, SL ISA):")
    for (name, rec), p in out.items():
        r, c = p["rto"], p["cto"]
        print(f"  {name:6s} rec {rec:.0f} s: RTO {_text(r)}; CTO {_text(c)}")
    return out


def _text(point):
    d = point["distance_needed"]
    return f"{point['outcome']}" + ("" if d is None else f" {d / FT:.0f} ft")


def _ft(point):
    d = runway._needed(point)
    return None if d is None else d / FT


def test_every_critical_failure_ends_with_a_named_outcome(pairs):
    for key, p in pairs.items():
        for side, want in (("rto", "reject"), ("cto", "continue")):
            point = p[side]
            assert point is not None, (key, side)
            assert point["decision"] == want, (key, side, point)
            assert point["outcome"] and point["outcome"] != "diverged", (key, side, point)
            assert point["reason"], (key, side, point)
            # a distance only where the case succeeded
            assert (point["distance_needed"] is not None) == (
                point["outcome"] in runway.SUCCESS_OUTCOMES), (key, side, point)


@pytest.mark.parametrize("rec", [0.0, 1.0])
def test_a_lower_liftoff_speed_gives_a_much_lower_rto_45kt_against_toss(pairs, rec):
    """[PAPER] VI: "the lower liftoff airspeed would result in a much lower RTO distance".
    Measured: 45 kt 3847 / 3766 ft against TOSS 5611 / 5627 ft (recognition 0 / 1 s)."""
    low, toss = _ft(pairs["45 kt", rec]["rto"]), _ft(pairs["TOSS", rec]["rto"])
    assert low is not None and toss is not None
    assert low < 0.8 * toss, (low, toss)


@pytest.mark.xfail(strict=True, reason=(
    "not reached: at the paper's 38-kt optimum the CDP is 130 ft, and the reject from just "
    "below it (one engine, 21,000 lb) ends hard_landing in mjroll, with or without the 1-s "
    "recognition time: there is no RTO distance to compare. mjroll's rejects fail from 70 ft "
    "up at 40 kt and from 15 ft up at 30-35 kt (the runway optimum reports 30-40 kt "
    "not_possible); whether that is the height-velocity limit of the aircraft or of the "
    "paper pilot's reject technique is open"))
@pytest.mark.parametrize("rec", [0.0, 1.0])
def test_a_lower_liftoff_speed_gives_a_much_lower_rto_38kt(pairs, rec):
    low, mid = _ft(pairs["38 kt", rec]["rto"]), _ft(pairs["45 kt", rec]["rto"])
    assert low is not None and low < mid


@pytest.mark.xfail(strict=True, reason=(
    "not reached: at 45 kt, CDP 74 ft and no recognition time (the paper's terms) mjroll's "
    "longest RTO (3847 ft) is 4 % longer than the critical CTO (3690 ft, paper 3614 ft); "
    "with the 1-s recognition time the critical continue goes below 15 ft, so the CDP must "
    "rise to 104 ft, where the two balance (RTO 4098 ft, CTO 4083 ft: mjroll optimize "
    "--objective runway)"))
def test_below_toss_the_cto_is_much_longer_than_the_rto(pairs):
    """[PAPER] VI: "for the liftoff speeds below the TOSS, the CTO distance is much longer
    than the RTO distance" (a 'simplified calculation'): taken as at least 10 % longer."""
    rto, cto = _ft(pairs["45 kt", 0.0]["rto"]), _ft(pairs["45 kt", 0.0]["cto"])
    assert rto is not None and cto is not None
    assert cto > 1.1 * rto, (cto, rto)


def test_the_paper_continued_takeoff_is_the_critical_continue_at_45kt(pairs):
    """Without recognition time the first continued failure at the 45-kt CDP is the
    paper's Fig. 5 case: its distance is the paper's 3614 ft (within the 4 % the README
    quotes for the paper case)."""
    assert _ft(pairs["45 kt", 0.0]["cto"]) == pytest.approx(3614.0, rel=0.04)
