"""Phase logic: transitions come from the state, never from the clock."""

import pytest

from mjroll import units
from mjroll.phases import AEO_CLIMB, GROUND_ROLL, OEI, TakeoffPhases, TakeoffPlan
from mjroll.types import Command, Observation

FT, KT = units.FT, units.KT


def _plan(**kw):
    base = dict(kind="continued_takeoff", ground_roll_torque=0.5, takeoff_torque=1.0,
                oei_torque=0.61, liftoff_speed=45 * KT, toss=61 * KT, v_y=80 * KT,
                cdp_height=74 * FT, end_height=35 * FT)
    base.update(kw)
    return TakeoffPlan(**base)


def _obs(t, tas, h, climb=0.0):
    return Observation(time=t, tas=tas, wheel_height_min=h, wheel_height_main=h,
                       wheel_height_tail=h, climb_rate=climb)


def test_transitions_follow_speed_and_height_not_time():
    cmd = Command()
    ph = TakeoffPhases(_plan(), cmd)
    assert ph.phase == GROUND_ROLL and cmd.torque == 0.5 and cmd.speed == 45 * KT
    assert not ph.update(_obs(500.0, 44 * KT, 0.0))      # late, but still slow: ground roll
    assert ph.phase == GROUND_ROLL
    ph.update(_obs(10.0, 45 * KT, 0.0))
    assert ph.phase == AEO_CLIMB and cmd.torque == 1.0
    assert not ph.update(_obs(11.0, 46 * KT, 73.9 * FT))
    assert ph.update(_obs(12.0, 46 * KT, 74.0 * FT))     # the engine fails on this step
    assert ph.phase == OEI and cmd.oei and cmd.torque == 0.61 and cmd.speed == 61 * KT


def test_end_after_the_lowest_point_or_at_toss_with_climb():
    cmd = Command()
    ph = TakeoffPhases(_plan(), cmd)
    for obs in (_obs(0, 45 * KT, 0), _obs(1, 46 * KT, 80 * FT), _obs(2, 55 * KT, 40 * FT, -5),
                _obs(3, 60 * KT, 30 * FT, -1)):
        ph.update(obs)
    assert ph.end_time is None
    ph.update(_obs(4, 61 * KT, 34 * FT, 0.5))           # fast, climbing, still below 35 ft
    assert ph.end_time is None
    ph.update(_obs(5, 61 * KT, 35.1 * FT, 0.5))
    assert ph.end_time == 5
    assert not ph.finished(5 + ph.plan.hold_after_end - 0.1) and ph.finished(5 + ph.plan.hold_after_end)
    # never below 35 ft: TOSS with a positive climb ends it
    ph2 = TakeoffPhases(_plan(), Command())
    for obs in (_obs(0, 45 * KT, 0), _obs(1, 46 * KT, 80 * FT), _obs(2, 61 * KT, 50 * FT, -1)):
        ph2.update(obs)
    assert ph2.end_time is None
    ph2.update(_obs(3, 61 * KT, 49 * FT, 0.2))
    assert ph2.end_time == 3


def test_gain_schedule_rises_below_toss_and_falls_above():
    for v_lo, k_end in ((45 * KT, 1.5), (65 * KT, 0.6)):
        cmd = Command()
        ph = TakeoffPhases(_plan(liftoff_speed=v_lo), cmd)
        ph.update(_obs(0, v_lo, 0.0))
        assert cmd.gain_factor == pytest.approx(1.0)
        ph.update(_obs(1, v_lo, 37 * FT))
        assert cmd.gain_factor == pytest.approx(1.0 + 0.5 * (k_end - 1.0))
        ph.update(_obs(2, v_lo, 74 * FT))
        assert cmd.gain_factor == pytest.approx(k_end)
        assert cmd.speed == (61 * KT if v_lo < 61 * KT else 80 * KT)


def test_all_engines_takeoff_has_no_failure():
    cmd = Command()
    ph = TakeoffPhases(_plan(kind="all_engines_takeoff", cdp_height=None, end_height=50 * FT), cmd)
    ph.update(_obs(0, 45 * KT, 0.0))
    assert not ph.update(_obs(1, 45 * KT, 200 * FT))
    assert ph.phase == AEO_CLIMB and not cmd.oei and ph.end_time == 1
