"""The number of engines is data (``engine.count``): the ratings follow N.

Closed forms written here (per-engine ratings r in % of the 100 % torque power P100, the
transmission limit T, sea level ISA so no lapse, 100 % Nr):

- all engines: ``min(N r_AEO, T)``;
- one engine inoperative, long after the failure (the failed engine's output has decayed,
  exp(-t/0.5 s) ~ 0, and the survivors have risen to their rating): ``min((N - 1) r_OEI, T)``
  with r_OEI the 2.5-min contingency rating, then the 30-min rating once the 150 s of
  contingency are used up;
- the torque gauge reads the total: delivered / P100.

The AH-64A's ratings are lowered here (30 % AEO, 40 % contingency, 35 % 30-min per engine) so
that N times them stays under the 100 % transmission limit and N shows in the answer.
"""

import dataclasses

import pytest
import yaml

from mjroll import aircraft_data
from mjroll._jit import py_func
from mjroll.engine import ES_POWER_AVAILABLE, Engine, torque_gauge
from mjroll.aircraft_data import AircraftDataError, load_aircraft_data


def _engine(count):
    params = dataclasses.replace(load_aircraft_data().engine, count=count,
                                 aeo_engine_limit_pct=30.0, oei_contingency_pct=40.0,
                                 oei_30min_pct=35.0)
    return Engine(params), params.power_100pct


@pytest.mark.parametrize("count, aeo_pct, oei_pct, oei30_pct", [
    (2, 60.0, 40.0, 35.0),       # 2 x 30, 1 x 40, 1 x 35
    (3, 90.0, 80.0, 70.0),       # 3 x 30, 2 x 40, 2 x 35
    (4, 100.0, 100.0, 100.0),    # 120, 120, 105: the 100 % transmission limit
])
def test_ratings_and_the_gauge_follow_the_number_of_engines(count, aeo_pct, oei_pct, oei30_pct):
    eng, p100 = _engine(count)
    assert eng.rating_torque_pct("takeoff") == pytest.approx(aeo_pct, rel=1e-12)
    assert eng.rating_torque_pct("oei_contingency") == pytest.approx(oei_pct, rel=1e-12)
    assert eng.rating_torque_pct("oei_30min") == pytest.approx(oei30_pct, rel=1e-12)
    # asking for more than there is: all engines deliver their total, shared N ways
    demand = 2.0 * p100
    eng.step(0.01, demand, 0.0)
    assert eng.power_available == pytest.approx(aeo_pct / 100.0 * p100, rel=1e-12)
    assert eng.power_delivered == pytest.approx(aeo_pct / 100.0 * p100, rel=1e-12)
    assert eng.engine_share == pytest.approx(aeo_pct / 100.0 * p100 / count, rel=1e-12)
    delivered, available = py_func(torque_gauge)(eng.p, eng.s, 1.0)
    assert (delivered, available) == pytest.approx((aeo_pct / 100.0, aeo_pct / 100.0), rel=1e-12)
    # one engine fails: 20 s later the N - 1 others give their contingency rating
    eng.fail_engine(0)
    for _ in range(2000):
        eng.step(0.01, demand, 0.0)
    assert eng.power_available == pytest.approx(oei_pct / 100.0 * p100, rel=1e-9)
    assert eng.torque_pct == pytest.approx(oei_pct, rel=1e-9)
    # ... until the 150 s of contingency are used up, then their 30-min rating
    for _ in range(14000):
        eng.step(0.01, demand, 0.0)
    assert eng.contingency_time_used == pytest.approx(150.0, abs=0.011) or oei_pct == 100.0
    assert float(eng.s[ES_POWER_AVAILABLE]) == pytest.approx(oei30_pct / 100.0 * p100, rel=1e-9)


def test_any_engine_of_n_may_fail_and_no_other():
    eng, _ = _engine(3)
    eng.fail_engine(2)
    assert eng.failed_engine == 2
    with pytest.raises(ValueError, match="allowed 0 to 2"):
        _engine(3)[0].fail_engine(3)


@pytest.mark.parametrize("value, needle", [
    (1, "engine': count 1: allowed: 2 or more engines"),
    (2.5, "engine.count: value 2.5; allowed: a whole number"),
    (0, "engine.count: value 0; allowed: a whole number > 0"),
])
def test_a_vehicle_with_fewer_than_two_engines_is_refused_in_one_line(tmp_path, value, needle):
    raw = yaml.safe_load(aircraft_data.default_aircraft_path().read_text())
    raw["engine"]["count"] = dict(raw["engine"]["count"], value=value)
    path = tmp_path / "forces.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    with pytest.raises(AircraftDataError) as err:
        load_aircraft_data(path)
    msg = str(err.value)
    assert "\n" not in msg and str(path) in msg and needle in msg, msg
