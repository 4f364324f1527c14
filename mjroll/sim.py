"""The fixed-step simulation loop, its result object and the result writers.

``run(scenario)`` builds the :class:`~mjroll.vehicle.Vehicle` (and, for the procedures that
fly, the :class:`~mjroll.flight.Flight`: rotors, airframe, engines, rotor speed), lets it
settle on its gear (``simulation.settle_time``, clock not running) or starts it airborne in a
trim, then steps a *procedure* (``parked``, ``tow``, ``fixed_controls``, or a takeoff flown by
a pilot plug-in through the phase logic of :mod:`mjroll.phases`) until a stop condition,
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
import importlib
import json
import math
import time as _time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from mjroll import units
from mjroll.flight import Flight
from mjroll.metrics import rejected_takeoff_metrics, takeoff_metrics
from mjroll.phases import TakeoffPhases, TakeoffPlan
from mjroll.pilots import PilotError, resolve_pilot
# what run refuses before simulating, checked without this module (mjroll validate); re-exported
from mjroll.runnable import NotAvailableError, check_runnable, pilot_gains_file  # noqa: F401
from mjroll.speeds import derived_speeds, takeoff_speeds
from mjroll.types import Command, Observation
from mjroll.vehicle import WHEELS, SimulationError, Vehicle

# --------------------------------------------------------------------------- channels
# History channels (SI name, output column, factor that divides the SI value, format): the
# fields of the declared history row (mjroll.layout.HISTORY), written by mjroll.history.
from mjroll.history import HISTORY_CHANNELS, HISTORY_NAMES  # noqa: E402

# Summary fields: (SI name, output key, factor dividing the SI value). Fields absent from a
# run's summary are omitted; string/bool fields are written as they are.
SUMMARY_FIELDS = (
    ("outcome", "outcome", None),
    ("reason", "reason", None),
    ("scenario", "scenario", None),
    ("procedure", "procedure", None),
    ("gross_mass", "gross_weight_lb", units.LB),
    ("weight", "weight_lbf", units.LBF),
    ("distance", "distance_ft", units.FT),
    ("final_ground_speed", "final_ground_speed_kt", units.KT),
    ("tire_load_sum", "tire_load_sum_lbf", units.LBF),
    ("load_sum_error", "load_sum_error_pct", 0.01),
    ("tail_load_fraction", "tail_load_fraction_pct", 0.01),
    ("tail_load_fraction_lever", "tail_load_fraction_lever_arm_pct", 0.01),
    *((f"tire_load_{w}", f"tire_load_{w}_lbf", units.LBF) for w in WHEELS),
    *((f"tire_deflection_{w}", f"tire_deflection_{w}_in", units.IN) for w in WHEELS),
    *((f"strut_stroke_{w}", f"strut_stroke_{w}_in", units.IN) for w in WHEELS),
    *((f"strut_stroke_fraction_{w}", f"strut_stroke_fraction_{w}_pct", 0.01) for w in WHEELS),
    *((f"peak_tire_load_{w}", f"peak_tire_load_{w}_lbf", units.LBF) for w in WHEELS),
    *((f"landing_peak_tire_load_{w}", f"landing_peak_tire_load_{w}_lbf", units.LBF)
      for w in WHEELS),
    ("settle_time", "settle_time_s", 1.0),
    ("residual_speed", "residual_speed_ft_s", units.FT),
    ("mean_tow_force", "mean_tow_force_lbf", units.LBF),
    ("rolling_drag_predicted", "rolling_drag_predicted_lbf", units.LBF),
    ("tow_drag_error", "tow_drag_error_pct", 0.01),
    ("max_lateral_drift", "max_lateral_drift_ft", units.FT),
    ("max_heading_deviation", "max_heading_deviation_deg", units.DEG),
    # takeoffs: the procedure (what was asked, what was available)
    ("warnings", "warnings", None),
    ("liftoff_speed", "liftoff_speed_kt", units.KT),
    ("toss", "toss_kt", units.KT),
    ("v_min", "v_min_kt", units.KT),
    ("v_y", "v_y_kt", units.KT),
    ("cdp_height", "cdp_height_ft", units.FT),
    ("end_height", "end_height_ft", units.FT),
    ("ground_roll_torque", "ground_roll_torque_pct", 0.01),
    ("takeoff_torque_commanded", "takeoff_torque_pct", 0.01),
    ("oei_torque_commanded", "oei_torque_pct", 0.01),
    ("takeoff_torque_available", "takeoff_torque_available_pct", 0.01),
    ("oei_torque_available", "oei_torque_available_pct", 0.01),
    ("engine_failure_at", "engine_failure_at", None),
    ("decision", "decision", None),
    ("recognition_time", "recognition_time_s", 1.0),
    # takeoffs: the distances (a success only; mjroll.metrics)
    ("liftoff_distance", "liftoff_distance_ft", units.FT),
    ("cdp_distance", "cdp_distance_ft", units.FT),
    ("cto_distance", "cto_distance_ft", units.FT),
    ("takeoff_distance", "takeoff_distance_ft", units.FT),
    ("rto_distance", "rto_distance_ft", units.FT),
    ("time", "time_s", 1.0),
    # a failed takeoff: how far it got
    ("partial_liftoff_distance", "partial_liftoff_distance_ft", units.FT),
    ("partial_cdp_distance", "partial_cdp_distance_ft", units.FT),
    ("partial_cto_distance", "partial_cto_distance_ft", units.FT),
    ("partial_takeoff_distance", "partial_takeoff_distance_ft", units.FT),
    ("partial_rto_distance", "partial_rto_distance_ft", units.FT),
    # a rejected takeoff
    ("stop_time", "stop_time_s", 1.0),
    ("recognition_to_stop_time", "recognition_to_stop_time_s", 1.0),
    ("touchdown_distance", "touchdown_distance_ft", units.FT),
    ("touchdown_sink_rate", "touchdown_sink_rate_ft_s", units.FT),
    ("peak_deceleration", "peak_deceleration_g", units.G0),
    ("max_height_after_recognition", "max_height_after_recognition_ft", units.FT),
    # takeoffs: events and path
    ("rotation_distance", "rotation_distance_ft", units.FT),
    ("liftoff_time", "liftoff_time_s", 1.0),
    ("liftoff_speed_reached", "liftoff_speed_reached_kt", units.KT),
    ("cdp_time", "cdp_time_s", 1.0),
    ("cdp_speed", "cdp_speed_kt", units.KT),
    ("engine_failure_time", "engine_failure_time_s", 1.0),
    ("engine_failure_distance", "engine_failure_distance_ft", units.FT),
    ("engine_failure_height", "engine_failure_height_ft", units.FT),
    ("engine_failure_airspeed", "engine_failure_airspeed_kt", units.KT),
    ("recognition_height", "recognition_height_ft", units.FT),
    ("recognition_airspeed", "recognition_airspeed_kt", units.KT),
    ("failure_to_end_time", "failure_to_end_time_s", 1.0),
    ("min_wheel_height", "min_wheel_height_ft", units.FT),
    ("min_wheel_height_wheel", "min_wheel_height_wheel", None),
    ("min_wheel_height_distance", "min_wheel_height_distance_ft", units.FT),
    ("max_climb_rate", "max_climb_rate_fpm", units.FPM),
    ("min_climb_rate", "min_climb_rate_fpm", units.FPM),
    ("final_climb_rate", "final_climb_rate_fpm", units.FPM),
    ("final_speed", "final_speed_kt", units.KT),
    ("hold_min_height", "hold_min_height_ft", units.FT),
    ("hold_min_speed", "hold_min_speed_kt", units.KT),
    ("hold_climb_rate", "hold_climb_rate_fpm", units.FPM),
    ("check_no_ground_contact", "check_no_ground_contact", None),
    ("check_floor_ok", "check_floor_15ft", None),
    ("check_toss_reached", "check_toss_reached", None),
    ("check_cto_reached", "check_end_reached", None),
    ("check_end_held", "check_end_held", None),
    ("check_contingency_ok", "check_contingency_2p5min", None),
    ("contingency_time_used", "contingency_time_used_s", 1.0),
    ("over_torque_time", "over_torque_time_s", 1.0),
    ("max_torque_shortfall", "max_torque_shortfall_pct", 0.01),
    ("min_rotor_speed", "min_rotor_speed_pct", 0.01),
    ("trim_torque", "trim_torque_pct", 0.01),
    ("trim_pitch", "trim_pitch_deg", units.DEG),
    ("trim_roll", "trim_roll_deg", units.DEG),
    ("final_tas", "final_tas_kt", units.KT),
    ("final_torque", "final_torque_pct", 0.01),
    ("simulated_time", "simulated_time_s", 1.0),
    ("wall_time", "wall_time_s", 1.0),
    ("steps", "steps", None),
    ("timestep", "timestep_s", 1.0),
    ("early_stop", "early_stop", None),
    ("forked_at", "forked_at_s", 1.0),
    ("real_time_factor", "real_time_factor", None),
)

SETTLED_SPEED = 1e-3
"""[m/s] largest velocity of any degree of freedom for the aircraft to count as settled."""


@dataclass
class RunResult:
    """What a run produced, in SI units.

    Attributes
    ----------
    scenario : Scenario
        The validated scenario that was run.
    history : dict of str -> ndarray
        Equal-length arrays, one per entry of :data:`HISTORY_NAMES` (NaN where a channel
        does not apply), plus ``phase`` (array of str) and ``qpos`` ((n, nq) MuJoCo positions).
    summary : dict
        SI scalars and the strings ``outcome`` and ``reason``.
    """

    scenario: object
    history: dict
    summary: dict
    phases: list = field(default_factory=list)

    @property
    def outcome(self) -> str:
        return self.summary["outcome"]


# --------------------------------------------------------------------------- recorder
class Recorder:
    """Preallocated history buffer, filled every ``every`` steps (no per-step allocation).

    Its rows are written by the one writer of the history row (:mod:`mjroll.history`): the
    compiled loop calls it inside; :meth:`record` calls the same functions' Python bodies."""

    def __init__(self, capacity: int, nq: int = 0):
        from mjroll.layout import HISTORY
        from mjroll.types import PHASE_CODES

        self.buffer = HISTORY.full(np.nan, capacity)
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
        out = {name: self.buffer[: self.n, i].copy() for i, name in enumerate(HISTORY_NAMES)}
        names = np.array(self.phase_names, dtype=str)
        out["phase"] = names[self.phase_code[: self.n].astype(np.int64)]
        out["qpos"] = self.qpos[: self.n].copy()  # (n, nq): MuJoCo qpos, for rendering
        return out


# --------------------------------------------------------------------------- procedures
class Procedure:
    """What is done to the aircraft each step. Subclasses override the hooks."""

    kind = "base"
    phase = "ground"
    needs_flight = False  # True: rotor, airframe and engine forces act (a Flight is built)
    settles = True        # the aircraft settles on its gear before the procedure starts

    def __init__(self, scenario, vehicle: Vehicle, flight: Flight | None = None):
        self.scenario = scenario
        self.vehicle = vehicle
        self.flight = flight
        self.tow_force = 0.0

    def start(self) -> None:
        """Called once after settling, before the first step (airborne starts go here)."""

    def before_step(self, t: float) -> None:
        """Apply this step's forces (accumulate them on the vehicle)."""

    def after_step(self, t: float) -> None:
        """Read the new state (after the physics step)."""

    def finished(self, t: float) -> str | None:
        """Return a reason string to stop with success, or None to go on."""
        return None

    def summary(self, history: dict) -> dict:
        return {}


class Parked(Procedure):
    """Nothing applied: the aircraft stands (or, with a drop height, falls) on its gear."""

    kind = "parked"
    phase = "parked"


class Tow(Procedure):
    """A horizontal force along the runway at the CG: prescribed, or a tow vehicle holding a
    ground speed with a PI law (the tow-bar force is then the measured rolling drag)."""

    kind = "tow"
    phase = "tow"
    # PI gains of the tow vehicle, per kg of aircraft: time constant ~0.5 s, integral
    # that trims out the drag in a few seconds; force capped at +/- 0.3 g.
    KP_PER_KG = 2.0  # [N/(m/s)/kg]
    KI_PER_KG = 0.8  # [N/m/kg]
    MAX_ACCEL = 0.3 * units.G0

    def __init__(self, scenario, vehicle, flight=None):
        super().__init__(scenario, vehicle, flight)
        proc = scenario.procedure
        self.target_speed = getattr(proc, "tow_speed", None)
        self.fixed_force = getattr(proc, "tow_force", None)
        m = vehicle.gross_mass
        self.kp = self.KP_PER_KG * m
        self.ki = self.KI_PER_KG * m
        self.limit = self.MAX_ACCEL * m
        self.integral = 0.0
        self.dt = vehicle.timestep

    def before_step(self, t):
        if self.target_speed is None:
            force = float(self.fixed_force or 0.0)
        else:
            error = self.target_speed - self.vehicle.data.qvel[0]
            force = self.kp * error + self.ki * self.integral
            if -self.limit < force < self.limit:
                self.integral += error * self.dt  # anti-windup: integrate only unsaturated
            force = max(-self.limit, min(self.limit, force))
        self.tow_force = force
        self.vehicle.apply_world_force_at_cg((force, 0.0, 0.0))

    def summary(self, history):
        out = {}
        t = history["time"]
        if len(t) < 4:
            return out
        # Steady part: the last 40 % of the run (the tow vehicle has reached its speed).
        steady = t >= t[0] + 0.6 * (t[-1] - t[0])
        loads = sum(history[f"tire_load_{w}"][steady] for w in WHEELS)
        mu = self.vehicle.gear.rolling_friction
        out["mean_tow_force"] = float(np.mean(history["tow_force"][steady]))
        out["rolling_drag_predicted"] = float(mu * np.mean(loads))
        if out["rolling_drag_predicted"] > 0:
            out["tow_drag_error"] = out["mean_tow_force"] / out["rolling_drag_predicted"] - 1.0
        return out


class FixedControls(Procedure):
    """Rotors turning, controls held: the given values, or the trim of an airborne start
    (``initial.airspeed``) with any given control replacing its trim value."""

    kind = "fixed_controls"
    phase = "fixed_controls"
    needs_flight = True

    def __init__(self, scenario, vehicle, flight=None):
        super().__init__(scenario, vehicle, flight)
        self.settles = scenario.initial.airspeed is None
        self.trim = None

    def start(self):
        init, proc = self.scenario.initial, self.scenario.procedure
        c = self.flight.controls
        if init.airspeed is not None:
            self.trim = self.flight.start_in_trim(init.airspeed, init.wheel_height, x=init.distance)
        for attr, name in (("collective", "collective"), ("longitudinal", "longitudinal_cyclic"),
                           ("lateral", "lateral_cyclic"), ("pedal", "pedal")):
            value = getattr(proc, name)
            if value is not None:
                setattr(c, attr, value)

    def summary(self, history):
        out = {}
        if self.trim is not None:
            out["trim_torque"] = self.trim.torque_pct * 0.01
            out["trim_pitch"] = self.trim.pitch
            out["trim_roll"] = self.trim.roll
        if len(history["time"]):
            out["final_tas"] = float(history["tas"][-1])
            out["final_torque"] = float(history["torque"][-1])
        return out


OVER_TORQUE_TIME = 5.0
"""[s] total time the procedure may command a torque above the available torque (by more than
the data file's tolerance) before a takeoff ends with the outcome ``over_torque``; the physical
consequence, rotor droop, ends a run as ``low_rotor_speed``."""

LIFTOFF_SPEED_TOLERANCE = 3.0 * units.KT
"""[m/s] a liftoff more than this below V_LO is ``early_liftoff``, more than this above it
``late_liftoff``: [PAPER] V, the airspeed overshoots V_LO by "2-3 kt" when the collective is
raised to the takeoff power."""

NO_LIFTOFF_TIME = 20.0
"""[s] after reaching V_LO with the takeoff torque the aircraft must lift off within this, else
the run ends ``no_liftoff`` (mjroll choice; a normal liftoff takes 1-3 s)."""


class Takeoff(Procedure):
    """A roll-on takeoff flown by a pilot plug-in through the phase logic of
    :mod:`mjroll.phases`: ``continued_takeoff`` (an engine fails where ``engine_failure``
    says, the CDP by default) or ``all_engines_takeoff``. The outcome comes from the
    procedure's own checks (runway, attitude, rotor speed, liftoff) and from
    :func:`mjroll.metrics.takeoff_metrics` (FAR 29 checks)."""

    kind = "takeoff"
    needs_flight = True

    def __init__(self, scenario, vehicle, flight=None):
        super().__init__(scenario, vehicle, flight)
        proc = scenario.procedure
        failure = scenario.engine_failure
        self.kind = proc.kind
        self.abort = None
        self.warnings: list[str] = []
        engine = flight.engine
        self.takeoff_torque_available = engine.rating_torque_pct("takeoff") * 0.01
        self.oei_torque_available = engine.rating_torque_pct("oei_contingency") * 0.01
        takeoff_torque = (proc.takeoff_torque if proc.takeoff_torque is not None
                          else self.takeoff_torque_available)
        oei_torque = proc.oei_torque if proc.oei_torque is not None else self.oei_torque_available
        if oei_torque > takeoff_torque:  # a lapsed AEO rating below the OEI one: cannot happen
            oei_torque = takeoff_torque  # with these ratings, but never ask for more than P_TO
        env = scenario.environment
        sp = takeoff_speeds(proc, env, vehicle.gross_mass, self.oei_torque_available,
                            self._derived_speeds)
        self.speeds, toss, v_y, v_min = sp.derived, sp.toss, sp.v_y, sp.v_min
        if sp.no_toss is not None:
            self.abort = ("no_toss", sp.no_toss)
        if math.isfinite(toss) and math.isfinite(v_min) and toss < v_min:
            self.warnings.append(f"TOSS {toss / units.KT:.1f} kt is below V_MIN "
                                 f"{v_min / units.KT:.1f} kt (one-engine level flight)")
        if (proc.kind == "continued_takeoff" and proc.cdp_height is not None
                and proc.end_height > proc.cdp_height):
            self.warnings.append(f"the end height {proc.end_height / units.FT:.0f} ft is above "
                                 f"the CDP {proc.cdp_height / units.FT:.0f} ft")
        self.plan = TakeoffPlan(
            kind=proc.kind, ground_roll_torque=proc.ground_roll_torque,
            takeoff_torque=takeoff_torque, oei_torque=oei_torque,
            liftoff_speed=proc.liftoff_speed, toss=toss,
            v_y=v_y if math.isfinite(v_y) else max(toss, proc.liftoff_speed),
            cdp_height=proc.cdp_height, end_height=proc.end_height,
            failure_at=failure.at, failure_value=failure.value,
            recognition_time=failure.recognition_time if failure.at != "none" else 0.0)
        self.observation = Observation()
        self.command = Command()
        self.phases = TakeoffPhases(self.plan, self.command)
        pilot_cfg = scenario.pilot
        if pilot_cfg.controller == "none":
            raise NotAvailableError(
                f"{scenario.source}: pilot.controller = 'none': procedure.kind = "
                f"{proc.kind!r} needs a pilot; allowed: a registered pilot such as 'paper'")
        try:
            cls = resolve_pilot(pilot_cfg.controller, scenario.source)
        except PilotError as exc:
            raise NotAvailableError(str(exc)) from None
        self.pilot_every = max(1, int(round(1.0 / (pilot_cfg.update_rate * vehicle.timestep))))
        self._step_count = 0
        gains = pilot_gains_file(scenario, vehicle.spec)
        try:
            self.pilot = cls(dt=self.pilot_every * vehicle.timestep, gain_scale=pilot_cfg.gain_scale,
                             gains_file=gains)
        except (ValueError, TypeError, OSError) as exc:
            raise NotAvailableError(f"{scenario.source}: pilot.controller = "
                                    f"{pilot_cfg.controller!r}: {exc}") from None
        self.x0 = self.y0 = 0.0
        self.min_rotor_speed = flight.data.drive.min_rotor_speed_pct * 0.01
        self.over_torque_tolerance = flight.data.engine.over_torque_tolerance_pct * 0.01
        kernel = getattr(self.pilot, "kernel", None)
        self.kernel = kernel() if callable(kernel) else None
        lim = vehicle.gear_data.limits  # what the gear takes in a landing (hard_landing)
        self.gear_limits = {"sink_rate": lim.touchdown_sink_rate,
                            "tire_load": (lim.tire_load_main, lim.tire_load_main,
                                          lim.tire_load_tail)}
        self.half_width = 0.5 * env.runway_width
        self.runway_length = env.runway_length
        from mjroll import loop
        from mjroll.phases import KIND_CODES

        spec = vehicle.spec
        self.ck = np.zeros(loop.N_CK)
        self.ck[loop.CK_KIND] = KIND_CODES.index(proc.kind)
        self.ck[loop.CK_LIFTOFF_TOL] = LIFTOFF_SPEED_TOLERANCE
        self.ck[loop.CK_NO_LIFTOFF_TIME] = NO_LIFTOFF_TIME
        self.ck[loop.CK_OVER_TORQUE_TOL] = self.over_torque_tolerance
        self.ck[loop.CK_MIN_NR] = self.min_rotor_speed
        self.ck[loop.CK_MAX_PITCH], self.ck[loop.CK_MAX_ROLL] = spec.max_pitch, spec.max_roll
        self.ck[loop.CK_HALF_WIDTH] = self.half_width
        self.ck[loop.CK_RUNWAY_LENGTH] = (math.inf if self.runway_length is None
                                         else self.runway_length)
        self.ck[loop.CK_FLOOR] = 15.0 * units.FT   # FAR 29.59 (mjroll.metrics' floor_height)
        self.cs = np.zeros(loop.N_CS)

    def _derived_speeds(self):
        return derived_speeds(self.vehicle, self.scenario.environment, self.flight.data)

    @property
    def phase(self):
        return self.phases.phase

    @property
    def events(self):
        return self.phases.events

    def start(self):
        c = self.flight.controls
        spec = self.vehicle.spec  # where the controls are at brake release (the vehicle's)
        c.collective, c.longitudinal, c.lateral, c.pedal = (
            spec.initial_collective, 0.0, 0.0, spec.initial_pedal)
        d = self.vehicle.data
        self.x0, self.y0 = float(d.qpos[0]), float(d.qpos[1])
        self.flight.prime()
        self.flight.observe(self.observation, 0.0, self.x0, self.y0)
        if self.kernel is not None:
            from mjroll.types import controls_from_array, controls_to_array

            fl = self.flight
            controls_to_array(c, fl.ctl)
            self.kernel.reset(self.kernel.params, self.kernel.state, fl.obs, self.phases.cmd,
                              fl.ctl)
            controls_from_array(fl.ctl, c)
        else:
            self.pilot.reset(self.observation, self.command, c)

    def fly_setup(self, recorder, every, t0, x0, max_distance) -> None:
        """Build the run state of the compiled loop (:class:`mjroll.loop.RunState`, once)."""
        from mjroll import loop, mjstep
        from mjroll.layout import LOOP_FLOATS, LOOP_INTS

        veh, fl = self.vehicle, self.flight
        d, m = veh.data, veh.model
        vk = veh.kernels()
        li, lf = LOOP_INTS.zeros(), LOOP_FLOATS.zeros()
        li[loop.LI_PILOT_EVERY], li[loop.LI_EVERY] = self.pilot_every, every
        li[loop.LI_REC_N], li[loop.LI_WARN_TOTAL] = recorder.n, veh.warning_total
        li[loop.LI_EXTERNAL] = 0 if self.kernel is not None else 1
        li[loop.LI_MJ_STEP], li[loop.LI_MODEL], li[loop.LI_DATA] = mjstep.handles(m, d)
        li[loop.LI_RQ] = vk.root_qpos
        if self.kernel is not None:
            li[loop.LI_PILOT] = loop.pilot_address(self.kernel.step)
            gp, gs = self.kernel.params, self.kernel.state
        else:
            gp = gs = np.zeros(1)
        lf[loop.LF_TIME], lf[loop.LF_T0], lf[loop.LF_DT] = d.time, t0, veh.timestep
        lf[loop.LF_X0], lf[loop.LF_Y0] = self.x0, self.y0
        lf[loop.LF_MAX_DISTANCE] = math.inf if max_distance is None else max_distance
        crash = vk.crash_geoms
        self._crash = crash
        fm = fl.model
        self.li, self.lf = li, lf
        self.run_state = loop.RunState(
            li=li, lf=lf, mj=(d.qpos, d.qvel, d.geom_xpos, d.geom_xmat, vk.warning_view),
            pre=vk.pre_args, post_rest=vk.post_args, forces=fl.forces_args,
            observe_rest=fl.observe_args, rec_ground=Recorder.ground_args(veh),
            rec_flight=Recorder.flight_args(fl), plan=self.phases.plan_array,
            ps=self.phases.state, cmd=self.phases.cmd, obs=fl.obs, ctl=fl.ctl, ck=self.ck,
            cs=self.cs, gp=gp, gs=gs, hist=recorder.buffer, hist_phase=recorder.phase_code,
            hist_qpos=recorder.qpos, crash=crash, crash_size=m.geom_size[crash].copy(),
            sensordata=d.sensordata, touch_adr=vk.touch_adr,
            fs=fl.fs, es=fl.engine.s, fm_state=fm.state, fm_controls=fm.controls,
            fm_scratch=fm.scratch, fm_out=fm.out, brake_command=vk.brake_command,
            brake_deflection=vk.brake_deflection, peak_tire_loads=vk.peak_tire_loads,
            peak_strut_strokes=vk.peak_strut_strokes, force_body=vk.force_body,
            moment_body=vk.moment_body)

    def fly(self, recorder, n_steps, every, t0, x0, max_distance, progress, t_max):
        """Fly the takeoff in the compiled loop (:func:`mjroll.loop.fly`) until it ends or
        ``n_steps`` steps (from the start) are done; returns ``(outcome, reason, steps)``
        with ``reason`` None when the step budget ran out. A Python pilot (one without
        ``kernel()``) is called back whenever it is due (the generic path)."""
        from mjroll import loop
        from mjroll.types import (
            command_to_dataclass, controls_from_array, controls_to_array, obs_to_dataclass,
        )

        if self.abort is not None:      # e.g. no TOSS: nothing to fly
            return "success", self.abort[1], 0
        if getattr(self, "run_state", None) is None:
            self.fly_setup(recorder, every, t0, x0, max_distance)
        veh, fl = self.vehicle, self.flight
        d = veh.data
        li, lf, rs = self.li, self.lf, self.run_state
        crash = self._crash
        chunk = n_steps if progress is None else max(1, int(round(1.0 / veh.timestep)))
        outcome, reason = "success", None
        while li[loop.LI_STEP] < n_steps:
            status = loop.fly(min(chunk, n_steps - int(li[loop.LI_STEP])), rs)
            if status == loop.STATUS_PILOT:
                obs_to_dataclass(fl.obs, self.observation)
                command_to_dataclass(self.phases.cmd, self.command)
                controls_from_array(fl.ctl, fl.controls)
                self.pilot.step(self.observation, self.command, fl.controls)
                controls_to_array(fl.controls, fl.ctl)
                continue
            if status == loop.STATUS_STEPS:
                if progress is not None:
                    progress(lf[loop.LF_TIME] - t0, t_max)
                continue
            t = float(lf[loop.LF_TIME] - t0)
            if status == loop.STATUS_FINISHED:
                reason = "takeoff complete"
            elif status == loop.STATUS_ABORT:
                self.abort = loop.abort_message(self.cs, self.plan, self.ck)
                reason = self.abort[1]
            elif status == loop.STATUS_CONTACT:
                if int(li[loop.LI_CONTACT_GEOM]) == crash.tolist().index(veh.kernels().boom_geom):
                    outcome, reason = "tail_strike", f"the tail boom struck the runway at t = {t:.2f} s"
                else:
                    outcome, reason = "ground_contact", f"airframe touched the runway at t = {t:.2f} s"
            elif status == loop.STATUS_DISTANCE:
                reason = f"reached the stop distance {max_distance / units.FT:.0f} ft"
            else:
                veh.warning_total = int(li[loop.LI_WARN_TOTAL])
                if status == loop.STATUS_WARNING:
                    err = SimulationError("mujoco_warning", veh.last_warning() or "MuJoCo warning",
                                          d.time)
                else:
                    err = SimulationError("non_finite", "non-finite or runaway fuselage state",
                                          d.time)
                outcome, reason = "diverged", str(err)
            break
        recorder.n = int(li[loop.LI_REC_N])
        veh.warning_total = int(li[loop.LI_WARN_TOTAL])
        controls_from_array(fl.ctl, fl.controls)
        obs_to_dataclass(fl.obs, self.observation)
        command_to_dataclass(self.phases.cmd, self.command)
        self._step_count = int(li[loop.LI_PILOT_COUNT])
        return outcome, reason, int(li[loop.LI_STEP])

    @property
    def over_command_time(self) -> float:
        """[s] time the command exceeded the torque available (by more than the tolerance)."""
        from mjroll.loop import CS_OVER_COMMAND_TIME

        return float(self.cs[CS_OVER_COMMAND_TIME])

    @property
    def max_offset(self) -> float:
        """[m] largest offset from the centreline."""
        from mjroll.loop import CS_MAX_OFFSET

        return float(self.cs[CS_MAX_OFFSET])

    def finished(self, t):
        if self.abort is not None:
            return self.abort[1]
        if self.phases.finished(t):
            return "takeoff complete"
        return None

    def _unreached_reason(self):
        ev, p = self.phases.events, self.plan
        if self.phases.decision == "reject":
            if "stop" not in ev:
                return ("not_stopped", "the rejected takeoff did not come to a stop before "
                        "the run's time limit")
            return None
        if "rotation" not in ev:
            return ("no_liftoff", f"V_LO {p.liftoff_speed / units.KT:.1f} kt was not reached "
                    f"on the runway")
        if "liftoff" not in ev:
            return ("no_liftoff", "the aircraft did not lift off")
        if p.failure_at == "cdp" and "cdp" not in ev:
            return ("cdp_not_reached", f"the climb did not reach the CDP "
                    f"({p.cdp_height / units.FT:.0f} ft) before the run's time limit")
        if p.has_failure and "engine_failure" not in ev:
            return ("failure_not_reached", f"the engine-failure point ({p.failure_at}) was not "
                    f"reached before the run's time limit")
        return None

    def _hard_landing(self, m):
        """Why the touchdown of a rejected takeoff was a hard landing, or None."""
        limits = self.gear_limits
        sink = m.get("touchdown_sink_rate")
        if limits is None:
            return None
        if sink is not None and sink > limits["sink_rate"]:
            return (f"touchdown at {sink / units.FT:.1f} ft/s sink rate, above the gear's "
                    f"{limits['sink_rate'] / units.FT:.1f} ft/s")
        from mjroll.loop import CS_LANDING_PEAK

        peak = self.cs[CS_LANDING_PEAK:CS_LANDING_PEAK + 3]   # the touchdown's, not the braking's
        for k, name in enumerate(("left", "right", "tail")):
            if peak[k] > limits["tire_load"][k]:
                return (f"peak {name} tyre load {peak[k] / units.LBF:.0f} lbf, above the gear's "
                        f"{limits['tire_load'][k] / units.LBF:.0f} lbf")
        return None

    def summary(self, history):
        p = self.plan
        ev = self.phases.events
        out = {"toss": p.toss if math.isfinite(p.toss) else None,
               "liftoff_speed": p.liftoff_speed, "cdp_height": p.cdp_height,
               "end_height": p.end_height,
               "v_min": self.speeds.get("v_min"), "v_y": self.speeds.get("v_y"),
               "ground_roll_torque": p.ground_roll_torque,
               "takeoff_torque_commanded": p.takeoff_torque, "oei_torque_commanded": p.oei_torque,
               "takeoff_torque_available": self.takeoff_torque_available,
               "oei_torque_available": self.oei_torque_available,
               "engine_failure_at": p.failure_at,
               "recognition_time": p.recognition_time if p.has_failure else None,
               "warnings": list(self.warnings)}
        for key in ("v_min", "v_y"):
            if out[key] is not None and not math.isfinite(out[key]):
                out[key] = None
        out["decision"] = self.phases.decision
        rejected = self.phases.decision == "reject"
        metrics_kind = "all_engines_takeoff" if self.kind == "all_engines_takeoff" else (
            "continued_takeoff")
        if rejected:
            m = {"checks": {}, "outcome_hint": None}
            m.update(rejected_takeoff_metrics(history, stop=ev.get("stop"),
                                              touchdown=ev.get("touchdown"),
                                              recognition=ev.get("recognition"),
                                              liftoff=ev.get("liftoff")))
            for key in ("engine_failure", "cdp"):
                e = ev.get(key)
                if e is not None:
                    m[f"{key}_time"], m[f"{key}_distance"] = e.time, e.distance
                    m[f"{key}_height" if key == "engine_failure" else "cdp_speed"] = (
                        e.height if key == "engine_failure" else e.airspeed)
            if "engine_failure" in ev:
                m["engine_failure_airspeed"] = ev["engine_failure"].airspeed
            if "liftoff" in ev:
                m["liftoff_distance"] = ev["liftoff"].distance
            if "touchdown" in ev:
                from mjroll.loop import CS_LANDING_PEAK

                for k, w in enumerate(WHEELS):
                    m[f"landing_peak_tire_load_{w}"] = float(self.cs[CS_LANDING_PEAK + k])
        elif p.kind != "all_engines_takeoff" and not math.isfinite(p.toss):
            m = {"checks": {}, "outcome_hint": None}
        else:
            m = takeoff_metrics(history, toss=p.toss, kind=metrics_kind,
                                failure=ev.get("engine_failure"), cdp=ev.get("cdp"),
                                end_height=p.end_height, hold_time=p.hold_after_end,
                                contingency_limit=self.flight.data.engine.oei_contingency_duration)
        rec = ev.get("recognition")
        if rec is not None:
            out["recognition_height"] = rec.height
            out["recognition_airspeed"] = rec.airspeed
        rot = ev.get("rotation")
        if rot is not None:
            out["rotation_distance"] = rot.distance
        for key, value in m.items():
            if key not in ("checks", "kind", "outcome_hint"):
                out[key] = value
        for key, value in m.get("checks", {}).items():
            out[f"check_{key}"] = value
        if rejected:
            out["time"] = m.get("stop_time")
        elif self.kind == "all_engines_takeoff":
            out["time"] = m.get("takeoff_time")
        else:
            out["time"] = m.get("cto_time")
        engine = self.flight.engine
        out["contingency_time_used"] = engine.contingency_time_used
        out["over_torque_time"] = self.over_command_time
        out["max_torque_shortfall"] = engine.max_shortfall_pct * 0.01
        out["min_rotor_speed"] = self.flight.min_rotor_speed
        out["max_lateral_drift"] = self.max_offset
        if self.abort is not None:
            out["outcome_override"] = self.abort
        elif self._unreached_reason() is not None:
            out["outcome_override"] = self._unreached_reason()
        elif m["outcome_hint"] is not None:
            hint = m["outcome_hint"]
            text = _HINT_TEXT.get(hint, "")
            if hint == "end_not_held":
                text = f"{text}: {m.get('hold_end_reason', '')}"
            out["outcome_override"] = (hint, text)
        elif rejected and self._hard_landing(m) is not None:
            out["outcome_override"] = ("hard_landing", self._hard_landing(m))
        elif self.over_command_time > OVER_TORQUE_TIME and not rejected:
            out["outcome_override"] = ("over_torque", f"the commanded torque exceeded the "
                                       f"available torque for {self.over_command_time:.1f} s "
                                       f"(more than {OVER_TORQUE_TIME:g} s)")
        elif rejected:
            out["outcome_override"] = ("stopped", f"rejected takeoff: stopped "
                                       f"{m['rto_distance'] / units.FT:.0f} ft from the start")
        if "outcome_override" in out and out["outcome_override"][0] != "stopped":
            # only a success carries the takeoff distances; a failure says how far it got
            for key in DISTANCE_KEYS:
                value = out.pop(key, None)
                if value is not None:
                    out[f"partial_{key}"] = value
            out["time"] = None
        return out


_HINT_TEXT = {
    "ground_contact_after_liftoff": "a wheel touched the runway again after liftoff",
    "below_15ft": "the path went below the FAR 29.59 15-ft floor after the engine failure",
    "toss_not_reached": "TOSS was not reached after the engine failure",
    "cto_not_reached": "the takeoff end point was not reached within the time limit",
    "end_not_held": "the FAR 29.61 end conditions did not hold after the end point",
    "contingency_exceeded": "the continued takeoff took longer than the 2.5-min contingency rating",
}

DISTANCE_KEYS = ("liftoff_distance", "cdp_distance", "cto_distance", "takeoff_distance",
                 "rto_distance")
"""Summary keys that only a successful takeoff carries; a failed one has ``partial_*``."""


PROCEDURES = {"parked": Parked, "tow": Tow, "fixed_controls": FixedControls,
              "continued_takeoff": Takeoff, "all_engines_takeoff": Takeoff,
              "category_a_takeoff": Takeoff}


def available_procedures() -> tuple[str, ...]:
    """Procedure kinds this version can run."""
    return tuple(PROCEDURES)


# --------------------------------------------------------------------------- run
def scenario_torques(scenario) -> dict:
    """The torques a takeoff scenario flies [%]: commanded (the scenario's, or the engine
    deck's rating at its atmosphere when it gives none) and available (the deck's ratings),
    for JSON outputs; empty for other procedures."""
    proc = scenario.procedure
    if proc.kind not in ("continued_takeoff", "all_engines_takeoff", "category_a_takeoff"):
        return {}
    from mjroll.engine import Engine
    from mjroll.forces import load_aircraft_data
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
        procedure_class = PROCEDURES[kind]
        flight = Flight(vehicle, scenario.environment) if procedure_class.needs_flight else None
        self.flight = flight
        self.procedure = procedure = procedure_class(scenario, vehicle, flight)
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
        self.recorder = Recorder(self.n_steps // self.every + 2, vehicle.model.nq)
        self.t0 = vehicle.time
        self.x0 = float(vehicle.data.qpos[0])
        self.recorder.record(vehicle, 0.0, procedure.phase, 0.0, flight)
        vehicle.peak_tire_loads[:] = 0.0  # the settling phase does not count
        self.outcome, self.reason = outcome, reason
        self.done = outcome != "success"
        self.steps = 0
        self.forked_at = None
        self._rows, self._rows_to = [], 0   # history blocks saved by snapshots of this path
        if isinstance(procedure, Takeoff):
            from mjroll.loop import CK_EARLY_STOP

            procedure.ck[CK_EARLY_STOP] = 1.0 if early_stop else 0.0
            self.summary["early_stop"] = bool(early_stop)
        if not self.done and isinstance(procedure, Takeoff) and procedure.abort is None:
            procedure.fly_setup(self.recorder, self.every, self.t0, self.x0, self.max_distance)

    @property
    def time(self) -> float:
        """[s] simulated time since the start of the procedure."""
        return self.vehicle.time - self.t0

    @property
    def is_takeoff(self) -> bool:
        return isinstance(self.procedure, Takeoff)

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
        if isinstance(procedure, Takeoff):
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
        return RunResult(scenario=self.scenario, history=history, summary=summary)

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
        if (proc.kind == "continued_takeoff" and proc.end_height > proc.cdp_height):
            p.warnings.append(f"the end height {proc.end_height / units.FT:.0f} ft is above "
                              f"the CDP {proc.cdp_height / units.FT:.0f} ft")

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
    if loads.sum() > 0:
        out["tail_load_fraction"] = float(loads[2] / loads.sum())
    # Lever-arm split from the whole-aircraft CG and the wheel contact points (x only).
    cg = vehicle.system_cg_world()
    wheels = vehicle.wheel_centres_world()
    x_main = 0.5 * (wheels[0, 0] + wheels[1, 0])
    x_tail = wheels[2, 0]
    out["tail_load_fraction_lever"] = float((x_main - cg[0]) / (x_main - x_tail))
    for k, w in enumerate(WHEELS):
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
def summary_for_output(summary: dict) -> dict:
    """Convert an SI summary to the suffixed, JSON-ready dict written by the CLI."""
    out = {}
    for si_name, key, factor in SUMMARY_FIELDS:
        if si_name not in summary:
            continue
        value = summary[si_name]
        if isinstance(value, (list, tuple)):
            out[key] = [_json_scalar(v) for v in value]
        elif value is None or isinstance(value, (str, bool)) or factor is None:
            out[key] = _json_scalar(value)
        else:
            out[key] = _json_scalar(float(value) / factor)
    return out


def _json_scalar(value):
    if isinstance(value, (np.floating, float)):
        value = float(value)
        return value if math.isfinite(value) else None
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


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
    summary["provenance"] = (provenance if provenance is not None
                             else outputs.provenance(result.scenario))
    summary_path = outputs.atomic_write_text(
        out / "summary.json", json.dumps(summary, indent=2, allow_nan=False) + "\n")
    history_path = out / "history.csv"
    h = result.history
    n = len(h["time"])
    with outputs.atomic_open(history_path, "w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow([c[1] for c in HISTORY_CHANNELS] + ["phase"])
        # column by column on Python floats (indexing numpy arrays element by element cost
        # ~0.3 s for a 4000-row history)
        cols = []
        for name, _, factor, fmt in HISTORY_CHANNELS:
            f = fmt.format
            cols.append(["" if not math.isfinite(v) else f(v)
                         for v in (np.asarray(h[name][:n]) / factor).tolist()])
        cols.append(list(h["phase"][:n]))
        writer.writerows(zip(*cols))
    return summary_path, history_path
