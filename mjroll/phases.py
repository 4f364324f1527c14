"""The takeoff procedure as a state machine driven by the aircraft state and by events.

Phases ([PAPER] section IV, Fig. 4) say what the pilot is flying; events say what happened.

``ground_roll``
    All engines, torque reference P_GR, on the runway. Ends when the forward airspeed reaches
    V_LO (event ``rotation``).
``aeo_climb``
    All engines: torque reference P_TO, speed reference V_CDP = V_LO held; the aircraft lifts
    off (event ``liftoff``, all wheels 1 ft up) and climbs. The lowest wheel crossing H_CDP on
    this path is the event ``cdp`` (the critical decision point). An all-engines takeoff ends
    when all wheels clear ``end_height`` (50 ft).
``reject`` (``category_a_takeoff`` only)
    The failure was recognised before the CDP: the takeoff is rejected (FAR 29.55, 29.62).
    On the runway the pilot lowers the collective and brakes; in the air he lowers the
    collective to descend on the one engine, flares, touches down (event ``touchdown``) and
    brakes. The rejected takeoff ends at the full stop (event ``stop``, ground speed below
    :data:`STOPPED_SPEED` on the runway); the run goes on for :data:`STOP_HOLD` seconds.
``oei``
    One engine inoperative, after the pilot has recognised the failure: torque reference
    P_OEI; the speed reference is TOSS + ``toss_margin`` if V_CDP < TOSS, otherwise a
    moderate acceleration to V_Y. The continued takeoff ends at the end point (event ``end``):
    after the lowest point of the path, all wheels at or above ``end_height`` (35 ft) at TOSS
    and climbing; if the path never went below ``end_height`` after the failure, the first
    instant at TOSS with a positive climb rate. "At TOSS" is TAS >= TOSS - ``speed_tolerance``
    here, in the metrics' end point and in the hold after it: one tolerance. The run goes on for ``hold_after_end`` seconds, over
    which FAR 29.61's "attains and remains ... attains and maintains ... positive rate of
    climb" is checked (:mod:`mjroll.metrics`), and then stops.

Engine failure
--------------
The failure is an event (``engine_failure``), not a phase: it happens where the plan says
(``failure_at``: at the CDP, or at a time, distance, lowest-wheel height or forward airspeed on
the all-engines path, or never). :meth:`TakeoffPhases.update` returns True on the step it
happens, and the caller fails the engine. For ``recognition_time`` after it the pilot has not
noticed: ``command.hold`` is True, the caller does not let the pilot move the controls, and
the phase stays what it was. Then the event ``recognition`` happens, the phase becomes ``oei``
and the pilot flies the continued takeoff (FAR 29.55(c): the decision point includes the
recognition time).

Each event records the time, distance, lowest-wheel height, forward airspeed and ground speed
at the physics step where it happened (:class:`Event`); metrics read events, never phase labels.

The state machine updates a :class:`mjroll.types.Command` in place; ``finished`` says when the
run is over. It also says how far the aircraft is from liftoff to the CDP in wheel height,
``command.schedule`` (0 on the runway, 1 at and after the CDP, linear between; frozen once the
engine has failed), which the paper pilot uses for its gain schedule ([PAPER] IV: the gains
vary linearly with wheel height from liftoff to the CDP; the pilot's data file holds how much).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from mjroll import units
from mjroll.types import Command, Observation

__all__ = ["GROUND_ROLL", "AEO_CLIMB", "OEI", "REJECT", "PHASES", "EVENTS", "STOPPED_SPEED",
           "STOP_HOLD", "Event", "TakeoffPlan", "KIND_CODES", "KIND_CONTINUED",
           "KIND_ALL_ENGINES", "KIND_CATEGORY_A", "FAILURE_CODES", "DECISIONS", "has_event",
           "event_value", "record_event", "set_phase", "phases_start", "phases_update",
           "phases_finished", "plan_array", "events_from_state", "TakeoffPhases"]

GROUND_ROLL = "ground_roll"
AEO_CLIMB = "aeo_climb"
OEI = "oei"
REJECT = "reject"
PHASES = (GROUND_ROLL, AEO_CLIMB, OEI, REJECT)

EVENTS = ("rotation", "liftoff", "cdp", "engine_failure", "recognition", "touchdown", "stop",
          "end")  # = mjroll.layout.EVENT_NAMES (the event records of the packed state)
"""Event names, in the order they normally happen."""

STOPPED_SPEED = 0.1 * units.KT
"""[m/s] ground speed below which a rejected takeoff has come to a full stop (FAR 29.62)."""
STOP_HOLD = 1.0
"""[s] a rejected takeoff runs on this long after the stop (the aircraft stays stopped)."""


@dataclass(frozen=True)
class Event:
    """Where and when something happened (SI): time after brake release [s], distance from the
    start [m], lowest-wheel height [m], forward true airspeed [m/s], ground speed [m/s], climb
    rate [m/s], rotor speed [-]."""

    time: float
    distance: float
    height: float
    airspeed: float
    ground_speed: float
    climb_rate: float = 0.0
    rotor_speed: float = 1.0   # [-] fraction of 100 % Nr

    @classmethod
    def from_observation(cls, obs: Observation) -> "Event":
        return cls(obs.time, obs.x, obs.wheel_height_min, obs.airspeed, obs.ground_speed,
                   obs.climb_rate, obs.rotor_speed)


@dataclass(frozen=True)
class TakeoffPlan:
    """The procedure parameters, SI (torques as fractions of 100 %)."""

    kind: str                  # continued_takeoff | all_engines_takeoff
    ground_roll_torque: float
    takeoff_torque: float
    oei_torque: float
    liftoff_speed: float       # [m/s] V_LO = V_CDP
    toss: float                # [m/s]
    v_y: float                 # [m/s] best-rate-of-climb speed (V_CDP >= TOSS case)
    cdp_height: float | None   # [m] wheel height of the decision point (CTO only)
    end_height: float          # [m] 35 ft (CTO) or 50 ft (AEO)
    failure_at: str = "none"   # cdp | time | distance | height | airspeed | none
    failure_value: float | None = None  # [s], [m], [m] or [m/s] with failure_at
    recognition_time: float = 0.0       # [s] controls held after the failure
    hold_after_end: float = 10.0  # [s] run on after the end point: the FAR 29.61 hold checked
    #                               by mjroll.metrics (mjroll choice, long enough for the
    #                               climb to settle)
    liftoff_height: float = 1.0 * units.FT  # [PAPER] nomenclature: X_LO at a 1-ft wheel height
    toss_margin: float = 0.5 * units.KT     # [m/s] V_CDP < TOSS: the pilot flies TOSS + this
    speed_tolerance: float = 0.5 * units.KT  # [m/s] "at TOSS" at the end point and in the hold
    #                                          means TAS >= TOSS - this

    @property
    def has_failure(self) -> bool:
        return self.failure_at != "none"

    @property
    def may_reject(self) -> bool:
        """True for a Category A takeoff: a failure recognised before the CDP is rejected."""
        return self.kind == "category_a_takeoff"


# ------------------------------------------------------------------ packed arrays
# The phase logic runs as a kernel on packed arrays (the compiled loop, mjroll.loop, calls it
# every step); TakeoffPhases wraps the same arrays for Python callers and tests.
KIND_CODES = ("continued_takeoff", "all_engines_takeoff", "category_a_takeoff")
KIND_CONTINUED, KIND_ALL_ENGINES, KIND_CATEGORY_A = (KIND_CODES.index(k) for k in KIND_CODES)
FAILURE_CODES = ("none", "cdp", "time", "distance", "height", "airspeed")
globals().update({f"FAIL_{name.upper()}": k for k, name in enumerate(FAILURE_CODES)})
# plan[PL_*] (SI): the TakeoffPlan; state[PS_*]: phase code, decision (0 none, 1 continue,
# 2 reject), lowest wheel height since the failure, then from EV_BASE one event record of
# EV_SIZE per event (flag, time, distance, height, airspeed, ground speed, climb rate; the
# EVF_* offsets within it). Declared in mjroll.layout (PLAN, PHASE_STATE, EVENT_RECORD).
from mjroll.layout import EVENT_NAMES, EVENT_RECORD, PHASE_STATE, PLAN  # noqa: E402

globals().update(PLAN.constants())
globals().update(PHASE_STATE.constants())
globals().update(EVENT_RECORD.constants())
globals().update({f"E_{name.upper()}": k for k, name in enumerate(EVENT_NAMES)})
assert EVENTS == EVENT_NAMES
DECISIONS = (None, "continue", "reject")

from mjroll._jit import njit, py_func  # noqa: E402
from mjroll.types import (  # noqa: E402
    C_HOLD, C_LIFTOFF_SPEED, C_OEI, C_PHASE, C_SCHEDULE, C_SPEED, C_TORQUE, C_TOSS, O_AIRSPEED,
    O_CLIMB_RATE, O_GROUND_SPEED, O_ON_GROUND, O_ROTOR_SPEED, O_TAS, O_TIME, O_WHEEL_MIN, O_X, PH_AEO_CLIMB,
    PH_GROUND_ROLL, PH_OEI, PH_REJECT, PHASE_CODES, command_to_dataclass,
)


@njit
def has_event(ps, k):
    return ps[EV_BASE + EV_SIZE * k + EVF_FLAG] != 0.0


@njit
def event_value(ps, k, field):
    """``field`` an ``EVF_*`` offset of the event record: EVF_TIME, EVF_DISTANCE, EVF_HEIGHT,
    EVF_AIRSPEED, EVF_GROUND_SPEED, EVF_CLIMB_RATE."""
    return ps[EV_BASE + EV_SIZE * k + field]


@njit
def record_event(ps, k, obs):
    b = EV_BASE + EV_SIZE * k
    ps[b + EVF_FLAG] = 1.0
    ps[b + EVF_TIME] = obs[O_TIME]
    ps[b + EVF_DISTANCE] = obs[O_X]
    ps[b + EVF_HEIGHT] = obs[O_WHEEL_MIN]
    ps[b + EVF_AIRSPEED] = obs[O_AIRSPEED]
    ps[b + EVF_GROUND_SPEED] = obs[O_GROUND_SPEED]
    ps[b + EVF_CLIMB_RATE] = obs[O_CLIMB_RATE]
    ps[b + EVF_ROTOR_SPEED] = obs[O_ROTOR_SPEED]


@njit
def set_phase(plan, ps, cmd, phase):
    """Enter ``phase`` and set the command it flies."""
    ps[PS_PHASE] = phase
    cmd[C_PHASE] = phase
    v_lo, toss = plan[PL_LIFTOFF_SPEED], plan[PL_TOSS]
    cmd[C_LIFTOFF_SPEED] = v_lo
    cmd[C_TOSS] = toss
    if phase == PH_GROUND_ROLL:
        cmd[C_TORQUE], cmd[C_SPEED], cmd[C_OEI] = plan[PL_GROUND_ROLL_TORQUE], v_lo, 0.0
    elif phase == PH_AEO_CLIMB:
        cmd[C_TORQUE], cmd[C_SPEED], cmd[C_OEI] = plan[PL_TAKEOFF_TORQUE], v_lo, 0.0
    elif phase == PH_REJECT:
        cmd[C_OEI] = 1.0
        cmd[C_TORQUE] = plan[PL_OEI_TORQUE]  # the most the pilot asks of the remaining engine
        cmd[C_SPEED] = 0.0
    else:
        cmd[C_OEI] = 1.0
        cmd[C_TORQUE] = plan[PL_OEI_TORQUE]
        if v_lo < toss:
            cmd[C_SPEED] = toss + plan[PL_TOSS_MARGIN]
        else:
            v_y = plan[PL_V_Y]
            cmd[C_SPEED] = v_y if v_y > v_lo else v_lo


@njit
def phases_start(plan, ps, cmd):
    """The state at brake release: ground roll, no events."""
    for i in range(ps.shape[0]):
        ps[i] = 0.0
    ps[PS_MIN_HEIGHT] = math.inf
    set_phase(plan, ps, cmd, PH_GROUND_ROLL)
    cmd[C_HOLD] = 0.0


@njit
def _failure_due(plan, ps, obs):
    at, v = plan[PL_FAILURE_AT], plan[PL_FAILURE_VALUE]
    if at == FAIL_CDP:
        return has_event(ps, E_CDP)
    if at == FAIL_TIME:
        return obs[O_TIME] >= v
    if at == FAIL_DISTANCE:
        return obs[O_X] >= v
    if at == FAIL_HEIGHT:
        return has_event(ps, E_LIFTOFF) and obs[O_WHEEL_MIN] >= v
    if at == FAIL_AIRSPEED:
        return obs[O_AIRSPEED] >= v
    return False


@njit
def phases_update(plan, ps, obs, cmd):
    """Advance the phase logic (the :class:`TakeoffPhases` docstring); returns True on the
    step the engine fails."""
    failed_now = False
    failed_before = has_event(ps, E_ENGINE_FAILURE)
    h = obs[O_WHEEL_MIN]
    cdp = plan[PL_CDP]
    has_cdp = not math.isnan(cdp)
    if not has_event(ps, E_LIFTOFF) and h >= plan[PL_LIFTOFF_HEIGHT]:
        record_event(ps, E_LIFTOFF, obs)
    if ps[PS_PHASE] == PH_GROUND_ROLL and obs[O_AIRSPEED] >= plan[PL_LIFTOFF_SPEED]:
        record_event(ps, E_ROTATION, obs)
        if cmd[C_HOLD] == 0.0:
            set_phase(plan, ps, cmd, PH_AEO_CLIMB)
    if has_cdp and not has_event(ps, E_CDP) and has_event(ps, E_LIFTOFF) and h >= cdp:
        record_event(ps, E_CDP, obs)
    if (plan[PL_FAILURE_AT] != FAIL_NONE and not has_event(ps, E_ENGINE_FAILURE)
            and _failure_due(plan, ps, obs)):
        record_event(ps, E_ENGINE_FAILURE, obs)
        failed_now = True
        cmd[C_HOLD] = 1.0 if plan[PL_RECOGNITION] > 0.0 else 0.0
    if (has_event(ps, E_ENGINE_FAILURE) and not has_event(ps, E_RECOGNITION)
            and obs[O_TIME] >= event_value(ps, E_ENGINE_FAILURE, 1) + plan[PL_RECOGNITION]
            - 1e-9):
        record_event(ps, E_RECOGNITION, obs)
        cmd[C_HOLD] = 0.0
        # FAR 29.55: recognised before the decision point, reject; at or after it, go on
        if plan[PL_KIND] == KIND_CATEGORY_A and not has_event(ps, E_CDP):
            ps[PS_DECISION] = 2.0
            set_phase(plan, ps, cmd, PH_REJECT)
        else:
            ps[PS_DECISION] = 1.0
            set_phase(plan, ps, cmd, PH_OEI)
    phase = ps[PS_PHASE]
    on_ground = obs[O_ON_GROUND] > 0.5
    if phase == PH_REJECT:
        if not has_event(ps, E_TOUCHDOWN) and has_event(ps, E_LIFTOFF) and on_ground:
            record_event(ps, E_TOUCHDOWN, obs)
        if (not has_event(ps, E_STOP) and on_ground and abs(obs[O_GROUND_SPEED]) < STOPPED_SPEED
                and (not has_event(ps, E_LIFTOFF) or has_event(ps, E_TOUCHDOWN))):
            record_event(ps, E_STOP, obs)
    # how far from liftoff to the CDP (or the AEO end height), in wheel height; continuous:
    # after the step of the engine failure it stays where it was
    if not failed_before:
        top = cdp if has_cdp else plan[PL_END_HEIGHT]
        if phase == PH_GROUND_ROLL:
            cmd[C_SCHEDULE] = 0.0
        elif has_event(ps, E_CDP):
            cmd[C_SCHEDULE] = 1.0
        else:
            f = h / top
            cmd[C_SCHEDULE] = 1.0 if f > 1.0 else (0.0 if f < 0.0 else f)
    # end of the takeoff
    if not has_event(ps, E_END):
        end = plan[PL_END_HEIGHT]
        lifted = has_event(ps, E_LIFTOFF)
        aeo = plan[PL_KIND] == KIND_ALL_ENGINES
        if aeo:
            if lifted and h >= end:
                record_event(ps, E_END, obs)
        elif has_event(ps, E_ENGINE_FAILURE):
            if h < ps[PS_MIN_HEIGHT]:
                ps[PS_MIN_HEIGHT] = h
        if phase == PH_OEI and not aeo:
            fast = obs[O_TAS] >= plan[PL_TOSS] - plan[PL_SPEED_TOLERANCE]
            climbing = obs[O_CLIMB_RATE] > 0.0
            if ps[PS_MIN_HEIGHT] < end:
                if fast and climbing and h >= end and lifted:
                    record_event(ps, E_END, obs)
            elif fast and climbing and lifted:
                record_event(ps, E_END, obs)
    return failed_now


@njit
def phases_finished(plan, ps, t):
    """True once the takeoff is complete (or stopped) and its hold time has passed."""
    if has_event(ps, E_END):
        return t >= event_value(ps, E_END, 1) + plan[PL_HOLD_AFTER_END]
    if has_event(ps, E_STOP):
        return t >= event_value(ps, E_STOP, 1) + STOP_HOLD
    return False


def plan_array(plan: TakeoffPlan):
    """The packed plan of a :class:`TakeoffPlan` (its fields by name: :data:`PLAN`; the kind
    and the failure point as their codes, None as NaN)."""
    a = PLAN.zeros()
    for name in PLAN.names:
        value = getattr(plan, name)
        if name == "kind":
            value = KIND_CODES.index(value)
        elif name == "failure_at":
            value = FAILURE_CODES.index(value)
        a[PLAN.offset(name)] = math.nan if value is None else value
    return a


assert tuple(f.name for f in fields(TakeoffPlan)) == PLAN.names
assert tuple(f.name for f in fields(Event)) == EVENT_RECORD.names[EVF_TIME:]


def events_from_state(ps) -> dict:
    """The events recorded in a packed phase state, as ``{name: Event}``."""
    out = {}
    for k, name in enumerate(EVENTS):
        b = EV_BASE + EV_SIZE * k
        if ps[b + EVF_FLAG] != 0.0:
            out[name] = Event(*(float(ps[b + j]) for j in range(EVF_TIME, EV_SIZE)))
    return out


class TakeoffPhases:
    """Phase logic of one takeoff; call :meth:`update` once per step after the physics.

    The state is the packed array ``state`` (kernels :func:`phases_update`,
    :func:`phases_finished`, shared with the compiled loop); ``command`` (a
    :class:`~mjroll.types.Command`) is kept up to date from the packed command ``cmd``.
    """

    def __init__(self, plan: TakeoffPlan, command: Command):
        from mjroll.layout import COMMAND, OBSERVATION

        self.plan = plan
        self.command = command
        self.plan_array = plan_array(plan)
        self.state = PHASE_STATE.zeros()
        self.cmd = COMMAND.zeros()
        self._obs = OBSERVATION.zeros()
        py_func(phases_start)(self.plan_array, self.state, self.cmd)
        command_to_dataclass(self.cmd, command)

    # ------------------------------------------------------------------ readouts
    @property
    def events(self) -> dict:
        """``{name: Event}`` of what has happened (a new dict per call)."""
        return events_from_state(self.state)

    @property
    def phase(self) -> str:
        return PHASE_CODES[int(self.state[PS_PHASE])]

    @property
    def decision(self):
        """``"continue"`` or ``"reject"`` once the failure is recognised, else None."""
        return DECISIONS[int(self.state[PS_DECISION])]

    @property
    def min_height_after_failure(self) -> float:
        return float(self.state[PS_MIN_HEIGHT])

    @property
    def lifted_off(self) -> bool:
        return bool(py_func(has_event)(self.state, E_LIFTOFF))

    @property
    def engine_failed(self) -> bool:
        return bool(py_func(has_event)(self.state, E_ENGINE_FAILURE))

    @property
    def end_time(self) -> float | None:
        e = self.events.get("end")
        return None if e is None else e.time

    # ------------------------------------------------------------------ the step
    def update(self, obs: Observation) -> bool:
        """Advance the phase logic from an :class:`~mjroll.types.Observation`; returns True
        on the step the engine fails."""
        from mjroll.types import OBS_FIELDS

        a = self._obs
        for i, name in enumerate(OBS_FIELDS):
            a[i] = float(getattr(obs, name))
        failed = bool(phases_update(self.plan_array, self.state, a, self.cmd))
        command_to_dataclass(self.cmd, self.command)
        return failed

    def finished(self, t: float) -> bool:
        """True once the takeoff is complete (or stopped) and its hold time has passed."""
        return bool(phases_finished(self.plan_array, self.state, float(t)))
