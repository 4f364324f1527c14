"""Phase logic: transitions come from the state and from events, never from the clock alone."""

import pytest

from mjroll import units
from mjroll.phases import AEO_CLIMB, GROUND_ROLL, OEI, TakeoffPhases, TakeoffPlan
from mjroll.types import Command, Observation

FT, KT = units.FT, units.KT


def _plan(**kw):
    base = dict(kind="continued_takeoff", ground_roll_torque=0.5, takeoff_torque=1.0,
                oei_torque=0.61, liftoff_speed=45 * KT, toss=61 * KT, v_y=80 * KT,
                cdp_height=74 * FT, end_height=35 * FT, failure_at="cdp")
    base.update(kw)
    return TakeoffPlan(**base)


def _obs(t, v, h, climb=0.0, x=None):
    return Observation(time=t, tas=v, airspeed=v, wheel_height_min=h, wheel_height_main=h,
                       wheel_height_tail=h, climb_rate=climb, x=10.0 * t if x is None else x,
                       ground_speed=v)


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
    assert ph.phase == OEI and cmd.oei and cmd.torque == 0.61
    assert cmd.speed == 61.5 * KT    # TOSS + the plan's toss_margin (0.5 kt by default)
    # the events hold the state where they happened
    ev = ph.events
    assert ev["rotation"].time == 10.0 and ev["liftoff"].time == 11.0
    assert ev["cdp"].height == pytest.approx(74 * FT) and ev["engine_failure"].time == 12.0
    assert ev["engine_failure"].distance == 120.0 and ev["engine_failure"].airspeed == 46 * KT


def test_recognition_time_holds_the_pilot_and_keeps_the_phase():
    """FAR 29.55(c): after the failure the pilot does nothing for the recognition time; then
    the one-engine procedure starts. The failure itself is an event, not a phase."""
    cmd = Command()
    ph = TakeoffPhases(_plan(recognition_time=1.0), cmd)
    ph.update(_obs(0.0, 45 * KT, 0.0))
    ph.update(_obs(5.0, 46 * KT, 10 * FT))
    assert ph.update(_obs(10.0, 46 * KT, 74 * FT))
    assert cmd.hold and ph.phase == AEO_CLIMB and cmd.torque == 1.0 and not cmd.oei
    ph.update(_obs(10.996, 46 * KT, 76 * FT))
    assert cmd.hold and ph.phase == AEO_CLIMB
    ph.update(_obs(11.0, 46 * KT, 76 * FT))
    assert not cmd.hold and ph.phase == OEI and cmd.oei
    assert ph.events["recognition"].time - ph.events["engine_failure"].time == pytest.approx(1.0)


@pytest.mark.parametrize("at, value, states, fails_at", [
    ("time", 20.0, [(19.9, 40, 0.0), (20.0, 41, 0.0)], 20.0),
    ("distance", 250.0, [(24.0, 40, 0.0), (25.0, 41, 0.0)], 25.0),
    ("airspeed", 30 * KT, [(5.0, 29.9, 0.0), (6.0, 30.0, 0.0)], 6.0),
    ("height", 20 * FT, [(5.0, 45, 0.0), (6.0, 45, 19.9 * FT), (7.0, 45, 20 * FT)], 7.0),
])
def test_failure_points_other_than_the_cdp(at, value, states, fails_at):
    cmd = Command()
    ph = TakeoffPhases(_plan(failure_at=at, failure_value=value), cmd)
    fired = []
    for t, v_kt, h in states:
        if ph.update(_obs(t, v_kt * KT, h)):
            fired.append(t)
    assert fired == [fails_at]
    assert ph.events["engine_failure"].time == fails_at


def test_a_height_failure_needs_the_aircraft_airborne():
    """A lowest-wheel height on the climb: a bump of the struts on the runway is not it."""
    ph = TakeoffPhases(_plan(failure_at="height", failure_value=0.1), Command())
    assert not ph.update(_obs(1.0, 20 * KT, 0.2))      # not lifted off: no failure
    assert ph.update(_obs(2.0, 46 * KT, 1.0 * FT))


def test_no_failure_when_the_plan_has_none():
    ph = TakeoffPhases(_plan(failure_at="none"), Command())
    ph.update(_obs(0.0, 45 * KT, 0.0))
    assert not ph.update(_obs(5.0, 45 * KT, 100 * FT))
    assert "cdp" in ph.events and "engine_failure" not in ph.events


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


def test_end_height_is_the_plans():
    """An end height of 200 ft ends at 200 ft, not at 35 ft."""
    ph = TakeoffPhases(_plan(end_height=200 * FT), Command())
    for obs in (_obs(0, 45 * KT, 0), _obs(1, 46 * KT, 80 * FT), _obs(2, 61 * KT, 60 * FT, 0.5),
                _obs(3, 61 * KT, 150 * FT, 0.5)):
        ph.update(obs)
    assert ph.end_time is None
    ph.update(_obs(4, 61 * KT, 200 * FT, 0.5))
    assert ph.end_time == 4


def test_schedule_follows_the_wheel_height_from_liftoff_to_the_cdp():
    for v_lo in (45 * KT, 65 * KT):
        cmd = Command()
        ph = TakeoffPhases(_plan(liftoff_speed=v_lo), cmd)
        ph.update(_obs(0, v_lo, 0.0))
        assert cmd.schedule == pytest.approx(0.0)
        ph.update(_obs(1, v_lo, 37 * FT))
        assert cmd.schedule == pytest.approx(0.5)
        ph.update(_obs(2, v_lo, 74 * FT))
        assert cmd.schedule == pytest.approx(1.0)
        assert cmd.speed == (61.5 * KT if v_lo < 61 * KT else 80 * KT)  # TOSS + margin


def test_schedule_is_continuous_through_an_early_failure():
    """A failure below the CDP keeps the schedule where it was (no step in the gains)."""
    cmd = Command()
    ph = TakeoffPhases(_plan(failure_at="height", failure_value=37 * FT), cmd)
    ph.update(_obs(0, 45 * KT, 0.0))
    ph.update(_obs(1, 45 * KT, 37 * FT))
    k = cmd.schedule
    assert k == pytest.approx(0.5)
    ph.update(_obs(2, 45 * KT, 30 * FT))
    assert ph.phase == OEI and cmd.schedule == k


def test_all_engines_takeoff_has_no_failure():
    cmd = Command()
    ph = TakeoffPhases(_plan(kind="all_engines_takeoff", cdp_height=None, end_height=50 * FT,
                             failure_at="none"), cmd)
    ph.update(_obs(0, 45 * KT, 0.0))
    assert not ph.update(_obs(1, 45 * KT, 200 * FT))
    assert ph.phase == AEO_CLIMB and not cmd.oei and ph.end_time == 1


@pytest.mark.parametrize("tolerance_kt, margin_kt", [(0.5, 0.5), (1.0, 2.0), (0.0, 0.0)])
def test_one_speed_tolerance_for_at_toss(tolerance_kt, margin_kt):
    """"At TOSS" at the end point is TAS >= TOSS - speed_tolerance: just below it the takeoff
    goes on, at it the takeoff ends; the pilot is sent to TOSS + toss_margin."""
    tol, plan = tolerance_kt * KT, _plan(speed_tolerance=tolerance_kt * KT,
                                         toss_margin=margin_kt * KT)
    cmd = Command()
    ph = TakeoffPhases(plan, cmd)
    for obs in (_obs(0, 45 * KT, 0), _obs(1, 46 * KT, 80 * FT), _obs(2, 55 * KT, 30 * FT, -5)):
        ph.update(obs)
    assert cmd.speed == pytest.approx((61 + margin_kt) * KT)
    ph.update(_obs(3, 61 * KT - tol - 0.01 * KT, 40 * FT, 1.0))
    assert ph.end_time is None
    ph.update(_obs(4, 61 * KT - tol, 41 * FT, 1.0))
    assert ph.end_time == 4
