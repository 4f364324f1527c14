"""The takeoff procedure as a state machine driven by the aircraft state, never by the clock.

Phases ([PAPER] section IV, Fig. 4):

``ground_roll``
    Torque reference P_GR, speed reference V_LO (reached with the pilot's gentle ground
    acceleration). Ends when the true airspeed reaches V_LO.
``aeo_climb``
    All engines: torque reference P_TO, speed reference V_CDP = V_LO held. A continued takeoff
    leaves it when the lowest wheel crosses H_CDP (the critical decision point): one engine
    fails there. An all-engines takeoff ends when all wheels clear ``end_height`` (50 ft).
``oei``
    One engine inoperative: torque reference P_OEI; the speed reference is TOSS, reached at
    the pilot's recovery acceleration, if V_CDP < TOSS; otherwise a moderate acceleration to
    V_Y. The continued takeoff is complete at the CTO point: after the lowest point of the
    path, all wheels at or above ``end_height`` (35 ft) with TAS >= TOSS; if the path never
    went below ``end_height`` after the CDP, the first instant TAS >= TOSS with a positive
    climb rate. The run goes on for ``hold_after_end`` seconds (to measure the final one-engine
    climb) and then stops.

The state machine updates a :class:`mjroll.types.Command` in place; ``finished`` says when the
run is over. It also holds the wheel-height gain schedule of the paper pilot (section IV: the
gains vary linearly with wheel height from liftoff to the CDP, rising when V_LO < TOSS and
falling when V_LO >= TOSS), exposed as ``command.gain_factor``.
"""

from __future__ import annotations

from dataclasses import dataclass

from mjroll import units
from mjroll.types import Command, Observation

GROUND_ROLL = "ground_roll"
AEO_CLIMB = "aeo_climb"
OEI = "oei"
PHASES = (GROUND_ROLL, AEO_CLIMB, OEI)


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
    # Gain factors at the CDP (1 at liftoff, linear in wheel height between): [PAPER] IV gives
    # the directions (rising below TOSS, falling at or above) but no values; these are mjroll
    # estimates, chosen with the rest of the pilot's gains on paper_fig5 and the envelope runs.
    gain_rise: float = 1.5     # V_LO < TOSS
    gain_fall: float = 0.6     # V_LO >= TOSS
    hold_after_end: float = 10.0  # [s] run on after the end point (mjroll choice: long enough to
    #                               average the final climb over 2 s once the pilot has settled)
    liftoff_height: float = 1.0 * units.FT  # [PAPER] nomenclature: X_LO at a 1-ft wheel height


class TakeoffPhases:
    """Phase logic of one takeoff; call :meth:`update` once per step after the physics."""

    def __init__(self, plan: TakeoffPlan, command: Command):
        self.plan = plan
        self.command = command
        self.phase = GROUND_ROLL
        self.lifted_off = False
        self.cdp_reached = False
        self.min_height_after_cdp = float("inf")
        self.end_time = None
        self.engine_failed = False
        self._set(GROUND_ROLL)

    def _set(self, phase):
        p, c = self.plan, self.command
        self.phase = phase
        c.phase = phase
        c.liftoff_speed = p.liftoff_speed
        c.toss = p.toss
        if phase == GROUND_ROLL:
            c.torque, c.speed, c.oei = p.ground_roll_torque, p.liftoff_speed, False
        elif phase == AEO_CLIMB:
            c.torque, c.speed, c.oei = p.takeoff_torque, p.liftoff_speed, False
        else:
            c.oei = True
            c.torque = p.oei_torque
            c.speed = p.toss if p.liftoff_speed < p.toss else max(p.v_y, p.liftoff_speed)

    def update(self, obs: Observation) -> bool:
        """Advance the phase logic; returns True on the step the engine fails."""
        p, c = self.plan, self.command
        failed_now = False
        if not self.lifted_off and obs.wheel_height_min >= p.liftoff_height:
            self.lifted_off = True
        if self.phase == GROUND_ROLL and obs.tas >= p.liftoff_speed:
            self._set(AEO_CLIMB)
        if (self.phase == AEO_CLIMB and p.kind == "continued_takeoff"
                and obs.wheel_height_min >= p.cdp_height):
            self._set(OEI)
            self.cdp_reached = True
            self.engine_failed = True
            failed_now = True
        # height-scheduled gain factor between liftoff and the CDP
        top = p.cdp_height if p.kind == "continued_takeoff" else p.end_height
        k_end = p.gain_rise if p.liftoff_speed < p.toss else p.gain_fall
        if self.phase == GROUND_ROLL or top <= 0.0:
            c.gain_factor = 1.0 if self.phase == GROUND_ROLL else k_end
        elif self.cdp_reached:
            c.gain_factor = k_end
        else:
            frac = min(1.0, max(0.0, obs.wheel_height_min / top))
            c.gain_factor = 1.0 + (k_end - 1.0) * frac
        # end of the takeoff
        if self.end_time is None:
            if p.kind == "all_engines_takeoff":
                if self.lifted_off and obs.wheel_height_min >= p.end_height:
                    self.end_time = obs.time
            elif self.cdp_reached:
                h = obs.wheel_height_min
                if h < self.min_height_after_cdp:
                    self.min_height_after_cdp = h
                fast = obs.tas >= p.toss
                if self.min_height_after_cdp < p.end_height:
                    if fast and h >= p.end_height and obs.climb_rate > 0.0:
                        self.end_time = obs.time
                elif fast and obs.climb_rate > 0.0:
                    self.end_time = obs.time
        return failed_now

    def finished(self, t: float) -> bool:
        """True once the takeoff is complete and the hold time has passed."""
        return self.end_time is not None and t >= self.end_time + self.plan.hold_after_end
