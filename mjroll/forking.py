"""Takeoffs that differ only after some point, flown from a shared path instead of from brake
release.

An engine failure at time ``t`` changes nothing before ``t``: the path of the takeoff up to it
is the all-engines path. :class:`FailureForks` flies that path once (a Category A or continued
takeoff whose engine never fails), takes a snapshot every :data:`SNAPSHOT_SPACING` seconds
(:meth:`mjroll.sim.Simulation.snapshot`), and flies each failure as a fork from the last
snapshot before it (:meth:`fly`): the result is the run from brake release with that failure,
bit for bit (``tests/scenarios/test_compiled_loop.py``), at the cost of the time after the
snapshot only. :meth:`decision` flies a failure only to its recognition, for the decision
boundary of :mod:`mjroll.runway`.

The shared path must be the failures' own: same scenario (weight, atmosphere, CDP, pilot,
recognition time), only the failure point differs.

Layer 7 (above the simulation, below the analyses).
"""

from __future__ import annotations

import bisect
import dataclasses
import math

NEVER = 1.0e9
"""[s] failure time of the shared path: the engine never fails on it."""
SNAPSHOT_SPACING = 1.0
"""[s] the shared path is snapshotted this often (a fork flies at most this much extra)."""


def never_failing(scenario):
    """The scenario with its engine failing at ``NEVER`` (recognition time kept)."""
    failure = dataclasses.replace(scenario.engine_failure, at="time", time=NEVER,
                                  distance=None, height=None, airspeed=None)
    return dataclasses.replace(scenario, engine_failure=failure)


class FailureForks:
    """The shared all-engines path of a takeoff scenario and its forks.

    Parameters
    ----------
    scenario : mjroll.config.Scenario
        A ``continued_takeoff`` or ``category_a_takeoff`` (its own failure point is ignored).
    spacing : float
        [s] snapshot spacing along the shared path.
    simulation : mjroll.sim.Simulation, optional
        Start from this simulation, already on the scenario's path (failures before its
        time are then flown from brake release); default a new one at brake release.
    early_stop : bool
        Stop continued takeoffs below the 15-ft floor (:class:`mjroll.sim.Simulation`): the
        analyses need only their outcome there.
    """

    def __init__(self, scenario, spacing: float = SNAPSHOT_SPACING, simulation=None,
                 early_stop: bool = True):
        from mjroll import sim

        self.scenario = scenario
        self.spacing = float(spacing)
        if simulation is None:
            simulation = sim.Simulation(never_failing(scenario), early_stop=early_stop)
        else:   # a simulation already on this scenario's path (e.g. a CdpForks fork)
            simulation.set_failure("time", NEVER)
        self.sim = simulation
        self.times: list[float] = []
        self.snaps: list = []
        self.ended = self.sim.done
        self.runs = 0             # forks flown
        self.forked_time = 0.0    # [s] simulated time flown by the forks
        self._forked = False      # the simulation is on a fork, not on the shared path
        if not self.ended:
            self._take()

    # ------------------------------------------------------------------ the shared path
    def _take(self):
        self.times.append(self.sim.time)
        self.snaps.append(self.sim.snapshot())

    def extend_to(self, t: float) -> bool:
        """Fly the shared path to ``t`` [s] (snapshots on the way); False if it ends before."""
        if self.times and self.times[-1] >= t:
            return True
        if self.ended:
            return False
        s = self.sim
        if self._forked:        # back on the shared path, never failing
            s.restore(self.snaps[-1])
            s.set_failure("time", NEVER)
            self._forked = False
        while self.times[-1] < t:
            if s.advance(until=self.times[-1] + self.spacing):
                self.ended = True
                return False
            self._take()
        return True

    def path_events(self) -> dict:
        """The events of the shared path up to its last snapshot (``{name: Event}``)."""
        from mjroll.phases import events_from_state

        return events_from_state(self.snaps[-1].arrays["ps"]) if self.snaps else {}

    def event_time(self, name: str, limit: float = math.inf):
        """[s] when the shared path has the event ``name`` (``liftoff``, ``cdp``, ...),
        flying it on as needed (up to ``limit``); None if it never happens."""
        while True:
            ev = self.path_events()
            if name in ev:
                return ev[name].time
            if not self.times or self.times[-1] >= limit:
                return None
            if not self.extend_to(self.times[-1] + self.spacing):
                return None

    def _snap_before(self, t):
        """The last snapshot taken strictly before ``t`` (so the failing step is flown), or
        None when the shared path ends before ``t``."""
        if not self.extend_to(t):
            return None
        i = bisect.bisect_left(self.times, t) - 1
        if i < 0:   # before the first snapshot (a path that starts later than brake release)
            return None
        return self.snaps[i]

    # ------------------------------------------------------------------ forks
    def start(self, at: str, value=None):
        """The simulation restored to just before the failure and set to fail there; None
        when the shared path ends before it. ``at`` ``time`` (``value`` [s]) or ``cdp``."""
        if at == "cdp":
            cdp = self.event_time("cdp", limit=self.sim.t_max)
            if cdp is None:
                return None
            snap = self._snap_before(cdp)
        elif at == "time":
            snap = self._snap_before(float(value))
        else:
            raise ValueError(f"failure at {at!r}: forks fail the engine at a time or the cdp")
        if snap is None:
            return None
        s = self.sim
        s.restore(snap)
        s.set_failure(at, value)
        self._forked = True
        return s

    def fly(self, at: str, value=None):
        """The :class:`~mjroll.sim.RunResult` of the takeoff with the engine failing at
        ``at`` (``time`` with ``value`` [s], or ``cdp``), flown from the shared path; None
        when the shared path ends before the failure."""
        s = self.start(at, value)
        if s is None:
            return None
        t0 = s.time
        s.advance()
        self.runs += 1
        self.forked_time += s.time - t0
        return s.result()

    def decision(self, t_fail: float):
        """Fly a failure at ``t_fail`` [s] only to its recognition: ``(decision, lowest-wheel
        height at the recognition [m])``, or ``(None, None)`` when it is never recognised."""
        s = self.start("time", t_fail)
        if s is None:
            return None, None
        t0 = s.time
        rec = self.scenario.engine_failure.recognition_time
        s.advance(until=t_fail + rec + 2.0 * s.vehicle.timestep)
        self.runs += 1
        self.forked_time += s.time - t0
        ev = s.procedure.events.get("recognition")
        decision = s.procedure.phases.decision
        return decision, (None if ev is None else ev.height)

    def cdp_time(self):
        """[s] when the shared path reaches the CDP, None if it never does."""
        return self.event_time("cdp", limit=self.sim.t_max)


class CdpForks:
    """Continued takeoffs of one scenario at several CDP heights, flown from one shared
    ground roll: up to the rotation (V_LO reached) the CDP changes nothing, so the ground
    roll is flown once and each CDP is a fork from the last snapshot before it.

    Parameters
    ----------
    scenario : mjroll.config.Scenario
        A ``continued_takeoff`` or ``category_a_takeoff`` (its CDP is replaced by each fork's).
    """

    def __init__(self, scenario, spacing: float = SNAPSHOT_SPACING, early_stop: bool = True):
        from mjroll import sim

        self.scenario = scenario
        self.sim = sim.Simulation(scenario, early_stop=early_stop)
        self.snap = None
        self.runs = 0
        self.forked_time = 0.0
        s = self.sim
        if s.done:
            return
        last = s.snapshot()
        while True:
            if s.advance(until=s.time + spacing):
                break
            if "rotation" in s.procedure.events:
                break
            last = s.snapshot()
        self.snap = last           # before the rotation (or the end of a run that has none)

    def start(self, cdp_height: float):
        """The simulation restored to the ground roll and set to the CDP ``cdp_height`` [m]."""
        s = self.sim
        s.restore(self.snap)
        s.set_cdp(cdp_height)
        return s

    def fly(self, cdp_height: float):
        """The :class:`~mjroll.sim.RunResult` of the takeoff with CDP ``cdp_height`` [m]."""
        s = self.start(cdp_height)
        t0 = s.time
        s.advance()
        self.runs += 1
        self.forked_time += s.time - t0
        return s.result()


__all__ = ["FailureForks", "CdpForks", "never_failing", "NEVER", "SNAPSHOT_SPACING", "math"]
