"""Checks of mjroll.engine: torque scale, ratings, lapse, limits, failure dynamics, contingency timer."""

import math

import numpy as np
import pytest

from mjroll import engine as E
from mjroll.units import HP

SHP100 = 2828.0 * HP
# Test inputs: the AH-64A engine data ([PAPER] l.163, l.197; [DOSSIER] s7, s8, s11 gap 9), stated
# here so that the checks of the engine logic do not move with the data file
# (test_bundled_engine_data_is_the_papers checks the file against the paper).
PARAMS = E.EngineParams(
    count=2, power_100pct=SHP100, transmission_limit_pct=100.0, aeo_engine_limit_pct=57.0,
    oei_contingency_pct=61.0, oei_contingency_duration=150.0, oei_30min_pct=57.0,
    ground_roll_pct=50.0, failure_time_constant=0.5, oei_rise_time_constant=0.7,
    accessory_power=35.0 * HP, transmission_efficiency=0.97, lapse_temperature_exponent=0.5,
    over_torque_tolerance_pct=0.1)
M = 0.5   # lapse temperature exponent of the test inputs [-]


def isa(h):
    """ISA troposphere (pressure [Pa], temperature [K]) at geopotential height h [m]."""
    t = 288.15 - 0.0065 * h
    return 101325.0 * (t / 288.15) ** 5.25588, t


def mr_power_for_total(eng, total_pct, tail_fraction=0.0):
    """Main-rotor shaft power [W] that makes the required total torque equal total_pct."""
    p = eng.params
    return (total_pct * 0.01 * p.power_100pct - p.accessory_power) * p.transmission_efficiency


def test_torque_scale():
    kw = dict(power_100pct=SHP100)
    assert E.torque_pct_to_power(100.0, **kw) == pytest.approx(SHP100)
    assert E.torque_pct_to_power(61.0, **kw) / HP == pytest.approx(1725.0, abs=0.5)    # paper: 61 % = 1725 shp
    assert E.power_to_torque_pct(SHP100, **kw) == pytest.approx(100.0)
    assert E.torque_pct_to_power(100.0, rotor_speed_pct=95.0, **kw) == pytest.approx(0.95 * SHP100)
    for pct in (0.0, 12.5, 50.0, 61.0, 100.0, 113.0):
        for nr in (92.0, 100.0, 104.0):
            assert E.power_to_torque_pct(E.torque_pct_to_power(pct, nr, **kw), nr,
                                         **kw) == pytest.approx(pct)
    with pytest.raises(TypeError):
        E.torque_pct_to_power(100.0)          # the torque scale is aircraft data: no default


def test_bundled_engine_data_is_the_papers():
    """assets/apache/forces.yaml against the paper: 100 % torque = 2828 shp, P_TO = 100 %, P_OEI =
    61 % = 1725 shp at SL ISA for 2.5 min, P_GR = 50 % ([PAPER] l.163, l.197)."""
    from mjroll.aircraft_data import load_aircraft_data

    eng = E.Engine(load_aircraft_data().engine)
    assert eng.params.power_100pct / HP == pytest.approx(2828.0, rel=1e-12)
    assert eng.rating_torque_pct("takeoff") == pytest.approx(100.0)
    oei = eng.rating_torque_pct("oei_contingency")
    assert oei == pytest.approx(61.0)
    assert E.torque_pct_to_power(oei, power_100pct=eng.params.power_100pct) / HP == \
        pytest.approx(1725.0, abs=0.5)
    assert eng.params.oei_contingency_duration == pytest.approx(2.5 * 60.0)
    assert eng.rating_torque_pct("ground_roll") == pytest.approx(50.0)


def test_ratings_at_sl_isa():
    eng = E.Engine(PARAMS)
    assert eng.lapse == 1.0
    assert eng.rating_torque_pct("takeoff") == pytest.approx(100.0)       # transmission-limited
    assert eng.rating_torque_pct("oei_contingency") == pytest.approx(61.0)
    assert eng.rating_torque_pct("oei_30min") == pytest.approx(57.0)
    assert eng.rating_torque_pct("ground_roll") == pytest.approx(50.0)
    with pytest.raises(ValueError):
        eng.rating_torque_pct("max_continuous")


def test_lapse_monotone_and_unity_at_sl_isa():
    assert E.lapse_factor(101325.0, 288.15, M) == 1.0
    alt = np.arange(0.0, 6001.0, 250.0)
    lap = np.array([E.lapse_factor(*isa(h), M) for h in alt])
    assert np.all(np.diff(lap) < 0)
    temps = np.arange(-30.0, 51.0, 5.0) + 273.15
    lap_t = np.array([E.lapse_factor(101325.0, t, M) for t in temps])
    assert np.all(np.diff(lap_t) < 0)
    assert E.lapse_factor(101325.0, 303.15, M) == pytest.approx(math.sqrt(288.15 / 303.15))
    # OEI rating falls with altitude; AEO takeoff stays at the transmission limit until the
    # two engines (2 x 57 %) can no longer reach it, then falls
    oei, to = [], []
    for h in alt:
        eng = E.Engine(PARAMS, *isa(h))
        oei.append(eng.rating_torque_pct("oei_contingency"))
        to.append(eng.rating_torque_pct("takeoff"))
    assert np.all(np.diff(oei) < 0)
    assert np.all(np.diff(to) <= 1e-12) and to[0] == pytest.approx(100.0) and to[-1] < 100.0
    assert oei[0] == pytest.approx(61.0)


def test_required_power_and_aeo_limits():
    eng = E.Engine(PARAMS)
    p = eng.params
    eng.step(0.01, 1.0e6, 0.1e6)
    assert eng.power_required == pytest.approx(1.1e6 / 0.97 + 35.0 * HP)
    assert eng.power_delivered == pytest.approx(eng.power_required)
    assert not eng.over_torque
    assert eng.rotor_power_delivered == pytest.approx(1.1e6)
    eng.step(0.01, mr_power_for_total(eng, 50.0), 0.0)
    assert eng.torque_pct == pytest.approx(50.0) and eng.torque_available_pct == pytest.approx(100.0)
    for _ in range(10):
        eng.step(0.01, mr_power_for_total(eng, 110.0), 0.0)
    assert eng.torque_pct == pytest.approx(100.0)
    assert eng.torque_required_pct == pytest.approx(110.0)
    assert eng.over_torque and eng.over_torque_time == pytest.approx(0.1)
    assert eng.max_shortfall_pct == pytest.approx(10.0)
    eng.step(0.01, mr_power_for_total(eng, 100.0 + 0.5 * p.over_torque_tolerance_pct), 0.0)
    assert not eng.over_torque                                           # within tolerance
    eng.step(0.01, -2.0e5, 0.0)                                          # autorotating rotor
    assert eng.power_required == 0.0 and eng.power_delivered == 0.0


def test_engine_failure_decay_and_survivor_rise():
    eng = E.Engine(PARAMS)
    dt = 0.001
    req = mr_power_for_total(eng, 100.0)
    for _ in range(100):
        eng.step(dt, req, 0.0)
    assert eng.torque_pct == pytest.approx(100.0)
    eng.fail_engine(0)
    share = 50.0
    n = 500                                                              # 0.5 s = tau_f
    for _ in range(n):
        eng.step(dt, req, 0.0)
    failed_pct = 100.0 * eng.failed_output / SHP100
    assert failed_pct == pytest.approx(share * math.exp(-1.0), rel=1e-6)
    surv_pct = 100.0 * eng.survivor_available / SHP100
    assert surv_pct == pytest.approx(61.0 - 11.0 * math.exp(-0.5 / 0.7), rel=1e-6)
    assert eng.torque_pct == pytest.approx(failed_pct + surv_pct)
    assert eng.over_torque                                              # pilot still demands 100 %
    for _ in range(5000):
        eng.step(dt, req, 0.0)
    assert eng.torque_pct == pytest.approx(61.0, abs=0.01)
    assert eng.failed_engine == 0 and eng.time_since_failure == pytest.approx(5.5)
    eng.fail_engine(1)                                                   # no second failure
    assert eng.failed_engine == 0


def test_failure_decay_independent_of_step_size():
    res = []
    for dt in (0.001, 0.02, 0.1):
        eng = E.Engine(PARAMS)
        req = mr_power_for_total(eng, 90.0)
        eng.step(dt, req, 0.0)
        eng.fail_engine(1)
        for _ in range(int(round(1.0 / dt))):
            eng.step(dt, req, 0.0)
        res.append(eng.torque_available_pct)
    assert np.allclose(res, res[0], rtol=1e-9)


def test_contingency_timing_then_30min_rating():
    eng = E.Engine(PARAMS)
    dt = 0.01
    eng.step(dt, mr_power_for_total(eng, 100.0), 0.0)
    eng.fail_engine(0)
    req = mr_power_for_total(eng, 61.0)                                   # pilot lowers collective to P_OEI
    t = 0.0
    t_switch = None
    hist = []
    while t < 200.0:
        eng.step(dt, req, 0.0)
        t += dt
        hist.append((t, eng.torque_pct, eng.contingency_time_used))
        if t_switch is None and eng.contingency_expired:
            t_switch = t
    hist = np.array(hist)
    # the contingency clock runs only while the survivor is above the 30-min rating; it starts
    # once the spool-up passes 57 % (~0.7 s after the failure) and stops at exactly 150 s
    assert 150.0 < t_switch < 152.0
    assert eng.contingency_time_used == pytest.approx(150.0)
    assert not eng.contingency_time_exceeded
    before = hist[(hist[:, 0] > 10.0) & (hist[:, 0] < t_switch - 0.1)]
    assert np.allclose(before[:, 1], 61.0, atol=1e-3)
    after = hist[hist[:, 0] > t_switch + 0.1]
    assert np.allclose(after[:, 1], 57.0, atol=1e-9)
    assert eng.over_torque                                               # 61 % asked, 57 % available
    # holding 57 % or less never uses contingency time
    eng2 = E.Engine(PARAMS)
    eng2.step(dt, mr_power_for_total(eng2, 80.0), 0.0)
    eng2.fail_engine(1)
    for _ in range(3000):
        eng2.step(dt, mr_power_for_total(eng2, 55.0), 0.0)
    assert eng2.contingency_time_used == 0.0 and not eng2.over_torque


def test_hot_high_oei_limit():
    p, t = isa(1219.2)                                                   # 4000 ft ISA
    eng = E.Engine(PARAMS, p, t + 20.0)
    lap = E.lapse_factor(p, t + 20.0, M)
    assert eng.rating_torque_pct("oei_contingency") == pytest.approx(61.0 * lap)
    eng.step(0.01, mr_power_for_total(eng, 60.0), 0.0)
    eng.fail_engine(0)
    for _ in range(1000):
        eng.step(0.01, mr_power_for_total(eng, 60.0), 0.0)
    assert eng.torque_pct == pytest.approx(61.0 * lap, rel=1e-6)
    assert eng.over_torque
