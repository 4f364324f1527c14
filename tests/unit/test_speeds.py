"""The speeds a takeoff flies (mjroll.speeds.takeoff_speeds): the procedure's TOSS when given,
else the derived one; no TOSS stops a continued takeoff with the reason; an all-engines
takeoff with a given TOSS needs no trim. Checked on hand-made inputs (the rule as the module
docstring states it), with a stand-in for the trims that counts its calls."""

import math
from types import SimpleNamespace

import pytest

from mjroll.speeds import TOSS_MATCH, takeoff_speeds

KT = 1852.0 / 3600.0  # [m/s], written again here
LB = 0.45359237       # [kg]
FT = 0.3048           # [m]

ENV = SimpleNamespace(pressure_altitude=2000 * FT, temperature=273.15 + 20.0)  # 20 degC


class Trims:
    """The derived speeds as a trim would give them, counting the calls."""

    def __init__(self, toss=61 * KT, v_min=30 * KT, v_y=70 * KT, fail=None):
        self.calls = 0
        self.values = {"toss": toss, "v_min": v_min, "v_y": v_y,
                       "minimum_power_speed": 65 * KT, "oei_torque_pct": 120.0}
        self.fail = fail

    def __call__(self):
        self.calls += 1
        if self.fail:
            raise RuntimeError(self.fail)
        return dict(self.values)


def _speeds(kind, toss=None, trims=None, mass=21000 * LB, oei=1.2):
    trims = trims or Trims()
    return takeoff_speeds(SimpleNamespace(kind=kind, toss=toss), ENV, mass, oei, trims), trims


def test_the_derived_toss_is_flown_when_none_is_given():
    sp, trims = _speeds("continued_takeoff")
    assert sp.toss == pytest.approx(61 * KT)
    assert (sp.v_min, sp.v_y) == (pytest.approx(30 * KT), pytest.approx(70 * KT))
    assert sp.no_toss is None and trims.calls == 1


def test_a_given_toss_wins_and_the_trims_still_give_v_min_and_v_y():
    sp, trims = _speeds("category_a_takeoff", toss=50 * KT)
    assert sp.toss == pytest.approx(50 * KT)
    assert sp.v_min == pytest.approx(30 * KT) and trims.calls == 1


def test_an_all_engines_takeoff_with_a_given_toss_needs_no_trim():
    sp, trims = _speeds("all_engines_takeoff", toss=55 * KT)
    assert trims.calls == 0
    assert sp.toss == pytest.approx(55 * KT)
    assert math.isnan(sp.v_min) and math.isnan(sp.v_y)


def test_no_toss_stops_a_continued_takeoff_with_the_weight_and_atmosphere():
    sp, _ = _speeds("continued_takeoff", trims=Trims(toss=math.nan), mass=23000 * LB, oei=1.25)
    assert sp.toss == math.inf
    assert sp.no_toss == ("no takeoff safety speed at 23000 lb, 2000 ft, 20 degC: no airspeed "
                          "gives 100 ft/min on the one-engine contingency torque (125.0 %)")


def test_a_trim_that_fails_is_the_reason_and_other_kinds_fly_on_without_toss():
    sp, _ = _speeds("continued_takeoff", trims=Trims(fail="trim at 40 kt did not converge"))
    assert sp.no_toss.endswith(": trim at 40 kt did not converge")
    sp, _ = _speeds("all_engines_takeoff", trims=Trims(toss=math.nan))
    assert sp.toss == math.inf and sp.no_toss is None
    # a Category A takeoff flies (a reject needs no TOSS) and keeps the reason for a failure
    # it must continue (mjroll.procedures.CategoryATakeoff: outcome no_toss)
    sp, _ = _speeds("category_a_takeoff", trims=Trims(toss=math.nan))
    assert sp.toss == math.inf and sp.no_toss.startswith("no takeoff safety speed")


def test_toss_match_is_a_hundredth_of_a_knot():
    assert TOSS_MATCH == pytest.approx(0.01 * KT)
