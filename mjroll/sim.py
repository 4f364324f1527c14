"""The fixed-step simulation loop, its result object and the result writers.

``run(scenario)`` builds the :class:`~mjroll.vehicle.Vehicle` (and, for the procedures that
fly, the :class:`~mjroll.flight.Flight`: rotors, airframe, engines, rotor speed), lets it
settle on its gear (``simulation.settle_time``, clock not running) or starts it airborne in a
trim, then steps a *procedure* (``parked``, ``tow``, ``fixed_controls``, or a takeoff flown by
a pilot plug-in through the phase logic of :mod:`mjroll.phases`; one class per kind in the
registry of :mod:`mjroll.procedures`, which also holds their checks and summaries) until a
stop condition,
recording a history at ``outputs.history_rate``. Each step: the procedure (pilot) sets the
controls, the flight model queues its wrench and steps the engines, MuJoCo steps, the
procedure reads the new state. Every run ends with an
``outcome`` (``success`` or a named failure) and a ``reason``; a diverging simulation is an
outcome, never an exception.

Units: everything in :class:`RunResult` is SI; :func:`write_outputs` converts at the edge to
suffixed names (``summary.json``: ``*_ft``, ``*_kt``, ``*_lbf`` ...; ``history.csv``
columns likewise).
"""

from __future__ import annotations

import csv
import json
import math
import time as _time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from mjroll import units
from mjroll.flight import Flight
# what run refuses before simulating, checked without this module (mjroll validate); re-exported
from mjroll.runnable import NotAvailableError, check_runnable, pilot_gains_file  # noqa: F401
# the procedures (one class per kind, in a registry): mjroll.procedures; their names are
# also reached through this module, where callers found them before it existed
from mjroll.procedures import (  # noqa: F401
    DISTANCE_KEYS, LIFTOFF_SPEED_TOLERANCE, NO_LIFTOFF_TIME, OVER_TORQUE_TIME, PROCEDURES,
    AllEnginesTakeoff, CategoryATakeoff, ContinuedTakeoff, FixedControls,
    Parked, Procedure, Takeoff, Tow, available_procedures, procedure_class,
)
from mjroll.vehicle import SimulationError, Vehicle

# --------------------------------------------------------------------------- channels
# History channels (SI name, output column, factor that divides the SI value, format): the
# fields of the declared history row of the vehicle's wheels (mjroll.layout.history_layout),
# written by mjroll.history.
from mjroll.history import history_channels  # noqa: E402
from mjroll.layout import HISTORY, WHEEL_CHANNELS, history_layout, history_wheels  # noqa: E402

from mjroll.summary_fields import SUMMARY_FIELDS, summary_for_output  # noqa: E402,F401


SETTLED_SPEED = 1e-3
"""[m/s] largest velocity of any degree of freedom for the aircraft to count as settled."""


TRAJECTORY_UNITS = {**{f.name: f.meta["unit"] for f in HISTORY.fields},
                    "phase": None, "qpos": "MuJoCo qpos (m, unit quaternion, rad)"}
"""The SI unit of each column of :attr:`RunResult.trajectory` every vehicle has (from the
declared history row, :data:`mjroll.layout.HISTORY`; ``"1"`` a fraction, None a label);
:func:`trajectory_units` adds the per-wheel ones."""


def trajectory_units(wheels) -> dict:
    """:data:`TRAJECTORY_UNITS` with the per-wheel channels of the wheels named ``wheels``."""
    return {**TRAJECTORY_UNITS, **{f"{name}_{w}": unit for name, _, _, _, unit in WHEEL_CHANNELS
                                   for w in wheels}}


@dataclass(frozen=True)
class RunResult:
    """What a run produced, in SI units.

    Attributes
    ----------
    scenario : Scenario
        The validated scenario that was run.
    outcome : str
        ``success`` (``stopped`` for a rejected takeoff that stopped) or a named failure.
    reason : str
        Why the run ended, one line.
    summary : dict
        SI scalars, with the strings ``outcome`` and ``reason`` too.
    trajectory : dict of str -> ndarray
        Equal-length arrays, one per channel of the vehicle's history row
        (:func:`mjroll.layout.history_layout`; NaN where a channel does not apply), plus
        ``phase`` (array of str) and ``qpos`` ((n, nq) MuJoCo positions).
        Also reached as ``history``.
    units : dict of str -> str
        The SI unit of each trajectory column (:func:`trajectory_units`).
    """

    scenario: object
    outcome: str
    reason: str
    summary: dict
    trajectory: dict
    units: dict = field(default_factory=lambda: dict(TRAJECTORY_UNITS))

    @property
    def history(self) -> dict:
        """The trajectory (its name before :class:`RunResult` was typed)."""
        return self.trajectory


# --------------------------------------------------------------------------- recorder
class Recorder:
    """Preallocated history buffer, filled every ``every`` steps (no per-step allocation).

    Its rows are written by the one writer of the history row (:mod:`mjroll.history`): the
    compiled loop calls it inside; :meth:`record` calls the same functions' Python bodies."""

    def __init__(self, capacity: int, nq: int, wheels):
        from mjroll.types import PHASE_CODES

        self.layout = history_layout(wheels)   # the row of these wheels
        self.buffer = self.layout.full(np.nan, capacity)
        # phases by code (the compiled loop writes the takeoff phases' codes, PHASE_CODES)
        self.phase_code = np.zeros(capacity)
        self.phase_names = list(PHASE_CODES)
        self.qpos = np.zeros((capacity, nq))
        self.n = 0
        self._args = None   # (vehicle, flight, ground args, flight args) of the last record

    @staticmethod
    def ground_args(vehicle: Vehicle) -> tuple:
        """The arguments of :func:`mjroll.history.record_ground` after ``tow_force``."""
        vk, d = vehicle.kernels(), vehicle.data
        return (vk.root_qpos, vk.root_dof, d.sensordata, d.site_xpos, vk.wheel_sites,
                vk.wheel_radii, vk.touch_adr, vk.arm_qpos, vk.strut_top, vk.strut_bottom,
                vk.strut_extended)

    @staticmethod
    def flight_args(flight: Flight) -> tuple:
        """The arguments of :func:`mjroll.history.record_flight` after ``qvel``."""
        return (flight.vehicle.kernels().root_dof, flight.ctl, flight.out, flight.engine.p,
                flight.engine.s, flight.fs, flight.wind)

    def record(self, vehicle: Vehicle, t: float, phase: str, tow_force: float,
               flight: Flight | None = None) -> None:
        from mjroll._jit import py_func
        from mjroll.history import record_flight, record_ground
        from mjroll.types import controls_to_array

        if self.n >= len(self.buffer):
            return
        if self._args is None or self._args[0] is not vehicle or self._args[1] is not flight:
            self._args = (vehicle, flight, self.ground_args(vehicle),
                          None if flight is None else self.flight_args(flight))
        row = self.buffer[self.n]
        d = vehicle.data
        py_func(record_ground)(row, float(t), d.qpos, d.qvel, float(tow_force), *self._args[2])
        self.qpos[self.n] = d.qpos
        if flight is not None:
            controls_to_array(flight.controls, flight.ctl)
            py_func(record_flight)(row, d.qvel, *self._args[3])
        if phase not in self.phase_names:
            self.phase_names.append(phase)
        self.phase_code[self.n] = self.phase_names.index(phase)
        self.n += 1

    def arrays(self) -> dict:
        out = {name: self.buffer[: self.n, i].copy() for i, name in enumerate(self.layout.names)}
        names = np.array(self.phase_names, dtype=str)
        out["phase"] = names[self.phase_code[: self.n].astype(np.int64)]
        out["qpos"] = self.qpos[: self.n].copy()  # (n, nq): MuJoCo qpos, for rendering
        return out


# --------------------------------------------------------------------------- run
def scenario_torques(scenario) -> dict:
    """The torques a takeoff scenario flies [%]: commanded (the scenario's, or the engine
    deck's rating at its atmosphere when it gives none) and available (the deck's ratings),
    for JSON outputs; empty for other procedures."""
    proc = scenario.procedure
    cls = PROCEDURES.get(proc.kind)
    if cls is None or not cls.is_takeoff:
        return {}
    from mjroll.engine import Engine
    from mjroll.aircraft_data import load_aircraft_data
    from mjroll.vehicles import vehicle_spec

    air = scenario.environment.atmosphere()
    data = load_aircraft_data(vehicle_spec(scenario.vehicle.model).force_data)
    engine = Engine(data.engine, air.pressure, air.temperature)
    takeoff = engine.rating_torque_pct("takeoff")
    oei = engine.rating_torque_pct("oei_contingency")
    return {
        "ground_roll_torque_pct": 100.0 * proc.ground_roll_torque,
        "takeoff_torque_pct": takeoff if proc.takeoff_torque is None else 100.0 * proc.takeoff_torque,
        "oei_torque_pct": oei if proc.oei_torque is None else 100.0 * proc.oei_torque,
        "takeoff_torque_available_pct": takeoff,
        "oei_torque_available_pct": oei,
    }


def build_vehicle(scenario) -> Vehicle:
    """The vehicle of a scenario: weight, numerics, and gravity tilted by the runway slope
    (the world frame is the runway's)."""
    sim = scenario.simulation
    vehicle = Vehicle(
        gross_mass=scenario.vehicle.gross_weight,
        timestep=sim.timestep,
        integrator=sim.integrator,
        runway_friction=scenario.environment.runway_friction,
        model=scenario.vehicle.model,
    )
    slope = scenario.environment.runway_slope
    if slope:
        angle = math.atan(slope)
        g = units.G0
        vehicle.model.opt.gravity[:] = (-g * math.sin(angle), 0.0, -g * math.cos(angle))
    return vehicle


def run(scenario, progress=None) -> RunResult:
    """Run a validated scenario and return its :class:`RunResult` (never raises for a
    diverging simulation: that is an outcome). ``progress``, if given, is called as
    ``progress(t, t_max)`` about once per simulated second."""
    return Simulation(scenario, progress=progress).run()


@dataclass
class Snapshot:
    """Everything a takeoff carries from one step to the next (:meth:`Simulation.snapshot`):
    MuJoCo's whole ``mjData``, the packed arrays of the loop (pilot, engines, rotor speed,
    phases, checks, force model, gear), and the history written so far, as blocks of rows
    shared with the earlier snapshots of the same path (each snapshot copies only the rows
    since the one before it)."""

    time: float                 # [s] since brake release
    data: object                # mujoco.MjData copy
    arrays: dict                # copies of the run state's carried fields by name
    #                             (mjroll.loop.CARRIED)
    pilot: object               # a deep copy of a Python pilot (generic path), else None
    steps: int
    rows: list                  # history blocks (start, buffer, phase codes, qpos) to here


class Simulation:
    """One run, flown in stages: :meth:`advance` to a time, :meth:`snapshot` /
    :meth:`restore` to fork it, :meth:`set_failure` to change the engine-failure point of a
    fork, :meth:`result` for its :class:`RunResult`. ``run()`` is all of it at once.

    ``early_stop``: an analysis that only needs to know whether a takeoff succeeds may stop
    a continued takeoff once it is below the FAR 29.59 15-ft floor (outcome ``below_15ft``,
    its reason saying the run was stopped there; the summary's ``early_stop`` is True).

    A fork restored from a snapshot flies exactly as the takeoff flown from brake release
    with the same failure (bit for bit: ``tests/scenarios/test_compiled_loop.py``), provided
    the snapshot was taken before the failure. Snapshots are for takeoffs (the compiled loop).
    """

    def __init__(self, scenario, progress=None, early_stop=False):
        kind = scenario.procedure.kind
        check_runnable(scenario)
        self.wall0 = _time.perf_counter()
        self.scenario = scenario
        self.progress = progress
        self.vehicle = vehicle = build_vehicle(scenario)
        init = scenario.initial
        vehicle.reset(x=init.distance, drop_height=init.drop_height)
        dt = vehicle.timestep
        self.summary: dict = {
            "scenario": scenario.name,
            "procedure": kind,
            "gross_mass": vehicle.gross_mass,
            "weight": vehicle.weight,
            "timestep": dt,
        }
        outcome, reason = "success", ""
        self.settle_steps = 0
        cls = procedure_class(kind)
        flight = Flight(vehicle, scenario.environment) if cls.needs_flight else None
        self.flight = flight
        self.procedure = procedure = cls(scenario, vehicle, flight)
        try:
            # Settle on the gear with the clock stopped.
            if procedure.settles:
                n_settle = int(round(scenario.simulation.settle_time / dt))
                for _ in range(n_settle):
                    vehicle.step()
                self.settle_steps += n_settle
                if init.speed:
                    _set_ground_speed(vehicle, init.speed)
            procedure.start()
            if flight is not None:
                flight.prime()
        except SimulationError as err:
            outcome, reason = "diverged", f"while settling: {err}"
        except RuntimeError as err:  # no trim for an airborne start
            outcome, reason = "no_trim", str(err)
        self.t_max = scenario.stop.max_time
        self.max_distance = scenario.stop.max_distance
        self.every = max(1, int(round(1.0 / (scenario.outputs.history_rate * dt))))
        self.n_steps = int(math.ceil(self.t_max / dt - 1e-9))
        self.recorder = Recorder(self.n_steps // self.every + 2, vehicle.model.nq,
                                 vehicle.wheel_names)
        self.t0 = vehicle.time
        self.x0 = float(vehicle.data.qpos[0])
        self.recorder.record(vehicle, 0.0, procedure.phase, 0.0, flight)
        vehicle.peak_tire_loads[:] = 0.0  # the settling phase does not count
        self.outcome, self.reason = outcome, reason
        self.done = outcome != "success"
        self.steps = 0
        self.forked_at = None
        self._rows, self._rows_to = [], 0   # history blocks saved by snapshots of this path
        if procedure.is_takeoff:
            from mjroll.loop import CK_EARLY_STOP

            procedure.ck[CK_EARLY_STOP] = 1.0 if early_stop else 0.0
            self.summary["early_stop"] = bool(early_stop)
        if not self.done and procedure.is_takeoff and procedure.abort is None:
            procedure.fly_setup(self.recorder, self.every, self.t0, self.x0, self.max_distance)

    @property
    def time(self) -> float:
        """[s] simulated time since the start of the procedure."""
        return self.vehicle.time - self.t0

    @property
    def is_takeoff(self) -> bool:
        return self.procedure.is_takeoff

    # ------------------------------------------------------------------ flying
    def advance(self, until=None) -> bool:
        """Fly until the run ends, or until the clock would pass ``until`` [s] (the last step
        taken ends at or before it). Returns True when the run has ended."""
        if self.done:
            return True
        vehicle, procedure, flight, recorder = (self.vehicle, self.procedure, self.flight,
                                                self.recorder)
        dt = vehicle.timestep
        limit = self.n_steps
        if until is not None:
            limit = min(limit, int(math.floor((until + 1e-9) / dt)))
        if procedure.is_takeoff:
            outcome, reason, i = procedure.fly(recorder, limit, self.every, self.t0, self.x0,
                                               self.max_distance, self.progress, self.t_max)
            self.steps = i
            if reason is None and i < self.n_steps:
                return False      # paused at ``until``
            self._end(outcome, reason if reason is not None
                      else f"reached the stop time {self.t_max:g} s")
            return True
        outcome, reason = "success", None
        next_progress = math.floor(self.time) + 1.0
        i = self.steps
        while i < limit:
            i += 1
            procedure.before_step(vehicle.time - self.t0)
            if flight is not None:
                flight.apply_forces()
            try:
                vehicle.step()
            except SimulationError as err:
                outcome, reason = "diverged", str(err)
                break
            t = vehicle.time - self.t0
            procedure.after_step(t)
            if i % self.every == 0:
                recorder.record(vehicle, t, procedure.phase, procedure.tow_force, flight)
            if vehicle.data.ncon > 3 and vehicle.airframe_ground_contact():
                outcome, reason = "ground_contact", f"airframe touched the runway at t = {t:.2f} s"
                break
            if (self.max_distance is not None
                    and vehicle.data.qpos[0] - self.x0 >= self.max_distance):
                reason = f"reached the stop distance {self.max_distance / units.FT:.0f} ft"
                break
            done = procedure.finished(t)
            if done:
                reason = done
                break
            if self.progress is not None and t >= next_progress:
                self.progress(t, self.t_max)
                next_progress += 1.0
        self.steps = i
        if reason is None and i < self.n_steps:
            return False
        self._end(outcome, reason if reason is not None
                  else f"reached the stop time {self.t_max:g} s")
        return True

    def _end(self, outcome, reason):
        vehicle, recorder = self.vehicle, self.recorder
        t = vehicle.time - self.t0
        if recorder.n and recorder.buffer[recorder.n - 1, 0] < t - 1e-9:
            recorder.record(vehicle, t, self.procedure.phase, self.procedure.tow_force,
                            self.flight)
        self.outcome, self.reason = outcome, reason
        self.done = True

    def run(self) -> RunResult:
        """Fly to the end and return the result."""
        self.advance()
        return self.result()

    def result(self) -> RunResult:
        """The :class:`RunResult` of the run (flown to its end)."""
        if not self.done:
            raise RuntimeError("the run has not ended: advance() it first")
        vehicle, procedure = self.vehicle, self.procedure
        outcome, reason = self.outcome, self.reason
        try:
            vehicle.check_full()
        except SimulationError as err:
            if outcome == "success":
                outcome, reason = "diverged", str(err)
        history = self.recorder.arrays()
        summary = dict(self.summary)
        summary.update(_ground_summary(vehicle, history, vehicle.peak_tire_loads))
        summary.update(procedure.summary(history))
        override = summary.pop("outcome_override", None)
        if override is not None and outcome == "success":
            outcome, reason = override
        wall = _time.perf_counter() - self.wall0
        sim_time = vehicle.time - self.t0
        summary.update(
            outcome=outcome,
            reason=reason,
            simulated_time=sim_time,
            wall_time=wall,
            steps=self.settle_steps + self.steps,
            real_time_factor=(sim_time / wall) if wall > 0 and self.forked_at is None else None,
        )
        if self.forked_at is not None:
            summary["forked_at"] = self.forked_at
        return RunResult(scenario=self.scenario, outcome=outcome, reason=reason,
                         summary=summary, trajectory=history,
                         units=trajectory_units(self.vehicle.wheel_names))

    # ------------------------------------------------------------------ forks
    def snapshot(self) -> Snapshot:
        """The state now, to :meth:`restore` later (takeoffs only, while running)."""
        import copy

        if not self.is_takeoff or self.done:
            raise RuntimeError("snapshots are taken of a takeoff that is still running")
        p, rec = self.procedure, self.recorder
        n = rec.n
        if n > self._rows_to:
            a = self._rows_to
            self._rows.append((a, rec.buffer[a:n].copy(), rec.phase_code[a:n].copy(),
                               rec.qpos[a:n].copy()))
            self._rows_to = n
        from mjroll.loop import CARRIED

        rs = p.run_state
        return Snapshot(time=self.time, data=copy.copy(self.vehicle.data),
                        arrays={name: getattr(rs, name).copy() for name in CARRIED},
                        pilot=None if p.kernel is not None else copy.deepcopy(p.pilot),
                        steps=self.steps, rows=list(self._rows))

    def restore(self, snap: Snapshot) -> None:
        """Go back to a snapshot of this simulation: the run goes on from there."""
        import copy

        import mujoco

        veh, p = self.vehicle, self.procedure
        mujoco.mj_copyData(veh.data, veh.model, snap.data)
        for name, saved in snap.arrays.items():
            np.copyto(getattr(p.run_state, name), saved)
        if snap.pilot is not None:
            p.pilot = copy.deepcopy(snap.pilot)
        self.steps = snap.steps
        from mjroll.loop import LI_REC_N

        rec = self.recorder
        for a, buf, phase, qpos in snap.rows:
            rec.buffer[a:a + len(buf)] = buf
            rec.phase_code[a:a + len(buf)] = phase
            rec.qpos[a:a + len(buf)] = qpos
        rec.n = int(p.li[LI_REC_N])
        self._rows = list(snap.rows)
        self._rows_to = rec.n if not snap.rows else snap.rows[-1][0] + len(snap.rows[-1][1])
        p.abort = None
        self.done = False
        self.outcome, self.reason = "success", ""
        self.forked_at = snap.time
        self.wall0 = _time.perf_counter()

    def set_cdp(self, height: float) -> None:
        """Change the CDP height [m] of a fork taken on the runway, before the rotation (the
        CDP shapes the gain schedule from liftoff on, nothing before)."""
        import dataclasses

        from mjroll.phases import PL_CDP

        p = self.procedure
        if "rotation" in p.phases.events:
            raise RuntimeError("the CDP can only be changed before the rotation")
        p.plan = dataclasses.replace(p.plan, cdp_height=float(height))
        p.phases.plan = p.plan
        p.phases.plan_array[PL_CDP] = float(height)
        proc = dataclasses.replace(self.scenario.procedure, cdp_height=float(height))
        self.scenario = dataclasses.replace(self.scenario, procedure=proc)
        p.scenario = self.scenario
        p.warnings = [w for w in p.warnings if "is above the CDP" not in w]
        p.warnings.extend(p.cdp_warnings(proc))

    def set_failure(self, at: str, value=None) -> None:
        """Change where the engine fails (a fork, before the failure): ``at`` as in the
        scenario's ``engine_failure.at``, ``value`` SI."""
        import dataclasses

        from mjroll.phases import FAILURE_CODES, PL_FAILURE_AT, PL_FAILURE_VALUE

        p = self.procedure
        if p.phases.engine_failed:
            raise RuntimeError("the engine has already failed in this run")
        p.plan = dataclasses.replace(p.plan, failure_at=at, failure_value=value)
        p.phases.plan = p.plan
        pa = p.phases.plan_array
        pa[PL_FAILURE_AT] = FAILURE_CODES.index(at)
        pa[PL_FAILURE_VALUE] = math.nan if value is None else value
        f = self.scenario.engine_failure
        names = {"time": "time", "distance": "distance", "height": "height",
                 "airspeed": "airspeed"}
        failure = dataclasses.replace(f, at=at, time=None, distance=None, height=None,
                                      airspeed=None)
        if at in names:
            failure = dataclasses.replace(failure, **{names[at]: value})
        self.scenario = dataclasses.replace(self.scenario, engine_failure=failure)


def _set_ground_speed(vehicle: Vehicle, speed: float) -> None:
    """Give the aircraft a ground speed [m/s] along the runway with its wheels rolling."""
    d = vehicle.data
    d.qvel[0] = speed
    for k, dof in enumerate(vehicle.wheel_dofs):
        d.qvel[dof] = -speed / vehicle.gear.tire_radius[k]


def _ground_summary(vehicle: Vehicle, history: dict, peak: np.ndarray) -> dict:
    """Gear and contact figures at the end of the run (SI)."""
    out: dict = {}
    d = vehicle.data
    loads = vehicle.tire_loads()
    strokes = vehicle.strut_strokes()
    heights = vehicle.wheel_heights()
    weight = vehicle.weight
    out["distance"] = float(history["x"][-1] - history["x"][0]) if len(history["x"]) else 0.0
    out["final_ground_speed"] = float(math.hypot(d.qvel[0], d.qvel[1]))
    out["tire_load_sum"] = float(loads.sum())
    out["load_sum_error"] = float(loads.sum() / weight - 1.0)
    main = vehicle.main_wheels
    if loads.sum() > 0:   # the share of the wheels that are not main (tail or nose)
        out["tail_load_fraction"] = float(loads[~main].sum() / loads.sum())
    # Lever-arm split from the whole-aircraft CG and the wheel contact points (x only; the
    # mean x of the main wheels and of the others).
    cg = vehicle.system_cg_world()
    wheels = vehicle.wheel_centres_world()
    x_main = np.mean(wheels[main, 0])
    x_tail = np.mean(wheels[~main, 0])
    out["tail_load_fraction_lever"] = float((x_main - cg[0]) / (x_main - x_tail))
    for k, w in enumerate(vehicle.wheel_names):
        out[f"tire_load_{w}"] = float(loads[k])
        out[f"tire_deflection_{w}"] = float(max(0.0, -heights[k]))
        out[f"strut_stroke_{w}"] = float(strokes[k])
        out[f"strut_stroke_fraction_{w}"] = float(strokes[k] / vehicle.gear.strut_full_stroke[k])
        out[f"peak_tire_load_{w}"] = float(peak[k])
    out["residual_speed"] = float(np.abs(d.qvel[:6]).max()) if out["final_ground_speed"] < 0.05 else None
    # Time after which every gear and fuselage speed stays below SETTLED_SPEED [m/s]: from
    # the recorded vertical speed and rates (the aircraft is settled when it has stopped).
    t = history["time"]
    if len(t):
        moving = (
            (np.abs(history["climb_rate"]) > SETTLED_SPEED)
            | (np.abs(history["pitch_rate"]) > SETTLED_SPEED)
            | (np.abs(history["roll_rate"]) > SETTLED_SPEED)
        )
        idx = np.nonzero(moving)[0]
        out["settle_time"] = float(t[idx[-1] + 1]) if len(idx) and idx[-1] + 1 < len(t) else (
            float(t[0]) if not len(idx) else None
        )
        y = history["y"]
        out["max_lateral_drift"] = float(np.max(np.abs(y - y[0])))
        yaw = history["yaw"]
        out["max_heading_deviation"] = float(np.max(np.abs(yaw - yaw[0])))
    return out


# --------------------------------------------------------------------------- writers
def write_outputs(result: RunResult, out_dir, *,
                  provenance: dict | None = None) -> tuple[Path, Path]:
    """Write ``summary.json`` and ``history.csv`` (suffixed units) into ``out_dir``.

    Each file is written to a temporary name in ``out_dir`` and renamed into place
    (:mod:`mjroll.outputs`): a reader never sees a partial file, and a symbolic link at
    either name is replaced, not followed.

    Parameters
    ----------
    result : RunResult
        The run.
    out_dir : str or os.PathLike
        Output folder (created; check it before the run with
        :func:`mjroll.outputs.prepare_dir`).
    provenance : dict, optional
        Written as the summary's ``"provenance"``; default
        :func:`mjroll.outputs.provenance` of ``result.scenario``.

    Returns
    -------
    tuple of Path
        ``summary.json`` and ``history.csv``.
    """
    from mjroll import outputs

    out = outputs.prepare_dir(out_dir)
    summary = summary_for_output(result.summary)
    if result.scenario is not None:   # the vehicle's wheels and roles, for readers of the files
        from mjroll.vehicles import vehicle_spec

        summary["wheels"] = {w.name: w.role
                             for w in vehicle_spec(result.scenario.vehicle.model).wheels}
    summary["provenance"] = (provenance if provenance is not None
                             else outputs.provenance(result.scenario))
    summary_path = outputs.atomic_write_text(
        out / "summary.json", json.dumps(summary, indent=2, allow_nan=False) + "\n")
    history_path = out / "history.csv"
    h = result.history
    n = len(h["time"])
    with outputs.atomic_open(history_path, "w", newline="") as fh:
        writer = csv.writer(fh)
        channels = history_channels(history_wheels(h))
        writer.writerow([c[1] for c in channels] + ["phase"])
        # column by column on Python floats (indexing numpy arrays element by element cost
        # ~0.3 s for a 4000-row history)
        cols = []
        for name, _, factor, fmt in channels:
            f = fmt.format
            cols.append(["" if not math.isfinite(v) else f(v)
                         for v in (np.asarray(h[name][:n]) / factor).tolist()])
        cols.append(list(h["phase"][:n]))
        writer.writerows(zip(*cols))
    return summary_path, history_path
