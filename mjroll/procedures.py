"""The procedures a run flies, one class per ``procedure.kind``, in a registry.

A procedure is what is done to the aircraft each step (:class:`Procedure`'s hooks), and what
its run reports: its checks, the reasons it ends unreached, its summary. The classes register
themselves by kind with :func:`register` (like dm_control's ``suite``); :data:`PROCEDURES`
maps ``procedure.kind`` to the class, :func:`procedure_class` looks one up, and
:func:`available_procedures` lists them. Nothing outside a class tests a kind string: ask the
class (``procedure_class(kind).is_takeoff``, ``.has_engine_failure``, ...).

=====================  ==========================  ======================================
kind                   class                       what it does
=====================  ==========================  ======================================
``parked``             :class:`Parked`             nothing applied: stands or drops
``tow``                :class:`Tow`                a tow force or a tow vehicle's speed
``fixed_controls``     :class:`FixedControls`      rotors turning, controls held
``continued_takeoff``  :class:`ContinuedTakeoff`   an engine fails, the takeoff goes on
``all_engines_takeoff`` :class:`AllEnginesTakeoff` no failure (FAR 29 AEO)
``category_a_takeoff`` :class:`CategoryATakeoff`   a failure before the CDP rejects
=====================  ==========================  ======================================

The takeoffs (:class:`Takeoff` and its three subclasses) are flown by a pilot plug-in
through the phase logic of :mod:`mjroll.phases` in the compiled loop (:mod:`mjroll.loop`).
Units: SI throughout.
"""

from __future__ import annotations

import math

import numpy as np

from mjroll import units
from mjroll.flight import Flight
from mjroll.metrics import SPEED_TOLERANCE, rejected_takeoff_metrics, takeoff_metrics
from mjroll.phases import (
    KIND_ALL_ENGINES, KIND_CATEGORY_A, KIND_CONTINUED, TakeoffPhases, TakeoffPlan,
)
from mjroll.runnable import NotAvailableError, pilot_class, pilot_gains_file
from mjroll.speeds import derived_speeds, takeoff_speeds
from mjroll.types import Command, Observation
from mjroll.vehicle import SimulationError, Vehicle


# --------------------------------------------------------------------------- registry
PROCEDURES: dict[str, type] = {}
"""``procedure.kind`` -> the procedure class (filled by :func:`register`, in the order the
classes are defined)."""


def register(cls):
    """Class decorator: enter a procedure class in :data:`PROCEDURES` under its ``kind``."""
    if not isinstance(cls.kind, str) or cls.kind in PROCEDURES:
        raise ValueError(f"procedure kind {cls.kind!r} of {cls.__name__}: missing or taken")
    PROCEDURES[cls.kind] = cls
    return cls


def procedure_class(kind: str) -> type:
    """The procedure class of a ``procedure.kind``; :class:`NotAvailableError` (one line)
    for a kind this version cannot run."""
    try:
        return PROCEDURES[kind]
    except (KeyError, TypeError):
        raise NotAvailableError(f"procedure.kind = {kind!r}: not available; available: "
                                f"{', '.join(PROCEDURES)}") from None


def available_procedures() -> tuple[str, ...]:
    """Procedure kinds this version can run (the registry's, in definition order)."""
    return tuple(PROCEDURES)


# --------------------------------------------------------------------------- procedures
class Procedure:
    """What is done to the aircraft each step. Subclasses override the hooks.

    Class attributes describe the kind, for callers that must know it without building one:
    ``kind`` (the scenario's ``procedure.kind``; None for an abstract base, which is not
    registered), ``is_takeoff`` (flown by a pilot through the phase logic, compiled loop),
    ``has_engine_failure`` (the scenario's ``engine_failure`` applies)."""

    kind: str | None = None
    is_takeoff = False
    has_engine_failure = False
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


@register
class Parked(Procedure):
    """Nothing applied: the aircraft stands (or, with a drop height, falls) on its gear."""

    kind = "parked"
    phase = "parked"


@register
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
        loads = sum(history[f"tire_load_{w}"][steady] for w in self.vehicle.wheel_names)
        mu = self.vehicle.gear.rolling_friction
        out["mean_tow_force"] = float(np.mean(history["tow_force"][steady]))
        out["rolling_drag_predicted"] = float(mu * np.mean(loads))
        if out["rolling_drag_predicted"] > 0:
            out["tow_drag_error"] = out["mean_tow_force"] / out["rolling_drag_predicted"] - 1.0
        return out


@register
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
    :mod:`mjroll.phases` (the base of :class:`ContinuedTakeoff`, :class:`AllEnginesTakeoff`
    and :class:`CategoryATakeoff`; not registered itself). The outcome comes from the
    procedure's own checks (runway, attitude, rotor speed, liftoff) and from
    :func:`mjroll.metrics.takeoff_metrics` (FAR 29 checks).

    What differs by kind is a class attribute or a method a subclass overrides:
    ``kind_code`` (the phase logic's integer code, :data:`mjroll.phases.KIND_CODES`),
    ``metrics_kind`` (which takeoff point :func:`~mjroll.metrics.takeoff_metrics` measures),
    ``needs_toss`` (without a finite TOSS the FAR 29 checks are not measured), ``time_key``
    (the metric that is the summary's ``time``), ``complete_outcomes`` (the outcomes besides
    ``success`` that keep the takeoff distances), :meth:`cdp_warnings`, :meth:`no_toss_abort`, :attr:`rejected`, :meth:`unreached_reason`,
    :meth:`flown_metrics`, :meth:`end_time` and :meth:`end_verdict`."""

    is_takeoff = True
    limited_by: str | None = None   # "aircraft" | "technique": who limits a failed run, if said
    needs_flight = True
    kind_code: int = -1
    metrics_kind = "continued_takeoff"
    needs_toss = True
    time_key = "cto_time"
    complete_outcomes: tuple[str, ...] = ()  # outcomes besides success that keep the distances

    def __init__(self, scenario, vehicle, flight=None):
        super().__init__(scenario, vehicle, flight)
        proc = scenario.procedure
        failure = scenario.engine_failure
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
        self.abort = self.no_toss_abort(sp)
        if math.isfinite(toss) and math.isfinite(v_min) and toss < v_min:
            self.warnings.append(f"TOSS {toss / units.KT:.1f} kt is below V_MIN "
                                 f"{v_min / units.KT:.1f} kt (one-engine level flight)")
        self.warnings.extend(self.cdp_warnings(proc))
        self.plan = TakeoffPlan(
            kind=self.kind, ground_roll_torque=proc.ground_roll_torque,
            takeoff_torque=takeoff_torque, oei_torque=oei_torque,
            liftoff_speed=proc.liftoff_speed, toss=toss,
            v_y=v_y if math.isfinite(v_y) else max(toss, proc.liftoff_speed),
            cdp_height=proc.cdp_height, end_height=proc.end_height,
            failure_at=failure.at, failure_value=failure.value,
            recognition_time=failure.recognition_time if failure.at != "none" else 0.0,
            toss_margin=proc.toss_margin or 0.0,
            speed_tolerance=(proc.speed_tolerance if proc.speed_tolerance is not None
                             else SPEED_TOLERANCE))
        self.observation = Observation()
        self.command = Command()
        self.phases = TakeoffPhases(self.plan, self.command)
        pilot_cfg = scenario.pilot
        cls = pilot_class(scenario)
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
                            "tire_load": tuple(lim.tire_load[w.tire] for w in vehicle.wheels)}
        self.half_width = 0.5 * env.runway_width
        self.runway_length = env.runway_length
        from mjroll import loop

        spec = vehicle.spec
        self.ck = np.zeros(loop.N_CK)
        self.ck[loop.CK_KIND] = self.kind_code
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
        self.landing_peak = np.zeros(len(vehicle.wheels))   # per wheel [N] (RunState)

    # ------------------------------------------------------------ what differs by kind
    def cdp_warnings(self, proc) -> list[str]:
        """Warnings about the procedure's CDP (``proc``: its ProcedureConfig); none here."""
        return []

    def no_toss_abort(self, speeds) -> tuple[str, str] | None:
        """``("no_toss", reason)`` when the takeoff is not flown for want of a TOSS
        (``speeds``: :class:`mjroll.speeds.TakeoffSpeeds`, whose ``no_toss`` says so)."""
        return None if speeds.no_toss is None else ("no_toss", speeds.no_toss)

    @property
    def rejected(self) -> bool:
        """True when the takeoff was rejected (a Category A decision); never here."""
        return False

    def rotor_speed_limit(self, ev: dict) -> tuple[str | None, str]:
        """``(limited_by, text)``: what limits a ``low_rotor_speed`` run after an engine
        failure, ``"aircraft"`` or ``"technique"``, from the rotor speed when the pilot
        recognised the failure: below the floor already, no technique could have saved it (the
        rotor's energy ran out with the controls held for the recognition time); above it, the
        pilot's rotor-speed management after recognition did not hold it. ``(None, "")``
        without a failure."""
        fail, rec = ev.get("engine_failure"), ev.get("recognition")
        if fail is None:
            return None, ""
        floor = self.min_rotor_speed
        if rec is None or rec.rotor_speed < floor:
            at = "" if rec is None else f" ({100 * rec.rotor_speed:.1f} % at recognition)"
            return "aircraft", (f"; the rotor speed ran out with the controls held for the "
                                f"{self.plan.recognition_time:g}-s recognition time{at}: the "
                                f"aircraft limits, not the technique")
        return "technique", (
            f"; the rotor speed was {100 * rec.rotor_speed:.1f} % when the pilot recognised the "
            f"failure {self.plan.recognition_time:g} s after it, above the {100 * floor:.0f} % "
            f"floor: the pilot's response after recognition (his reaction delay, the "
            f"collective's hand rate) did not stop the droop: the technique limits")

    def unreached_reason(self) -> tuple[str, str] | None:
        """``(outcome, reason)`` when the run ended before an event the takeoff needs."""
        ev, p = self.phases.events, self.plan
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

    def flown_metrics(self, history: dict, ev: dict) -> dict:
        """The metrics of the flown path (:func:`mjroll.metrics.takeoff_metrics`; with
        ``checks`` and ``outcome_hint``), empty without a TOSS when ``needs_toss``."""
        p = self.plan
        if self.needs_toss and not math.isfinite(p.toss):
            return {"checks": {}, "outcome_hint": None}
        return takeoff_metrics(history, toss=p.toss, kind=self.metrics_kind,
                               wheel_roles={w.name: w.role for w in self.vehicle.wheels},
                               failure=ev.get("engine_failure"), cdp=ev.get("cdp"),
                               end_height=p.end_height, hold_time=p.hold_after_end,
                               speed_tolerance=p.speed_tolerance,
                               contingency_limit=self.flight.data.engine.oei_contingency_duration)

    def end_time(self, m: dict):
        """[s] the summary's ``time``: the metric ``time_key`` names."""
        return m.get(self.time_key)

    def end_verdict(self, m: dict) -> tuple[str, str] | None:
        """``(outcome, reason)`` of a takeoff that reached its end point and passed the FAR 29
        checks (``m``: :meth:`flown_metrics`), or None for a success."""
        if self.over_command_time > OVER_TORQUE_TIME:
            return ("over_torque", f"the commanded torque exceeded the "
                    f"available torque for {self.over_command_time:.1f} s "
                    f"(more than {OVER_TORQUE_TIME:g} s)")
        return None

    # ------------------------------------------------------------ flying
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
            observe_rest=fl.observe_args, rec_ground=recorder.ground_args(veh),
            rec_flight=recorder.flight_args(fl), plan=self.phases.plan_array,
            ps=self.phases.state, cmd=self.phases.cmd, obs=fl.obs, ctl=fl.ctl, ck=self.ck,
            cs=self.cs, gp=gp, gs=gs, hist=recorder.buffer, hist_phase=recorder.phase_code,
            hist_qpos=recorder.qpos, crash=crash, crash_size=m.geom_size[crash].copy(),
            sensordata=d.sensordata, touch_adr=vk.touch_adr, landing_peak=self.landing_peak,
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
                if self.abort[0] == "low_rotor_speed":
                    self.limited_by, text = self.rotor_speed_limit(self.phases.events)
                    self.abort = (self.abort[0], self.abort[1] + text)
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
        if self.limited_by is not None:
            out["failure_limited_by"] = self.limited_by
        m = self.flown_metrics(history, ev)
        rec = ev.get("recognition")
        if rec is not None:
            out["recognition_height"] = rec.height
            out["recognition_airspeed"] = rec.airspeed
            out["recognition_rotor_speed"] = rec.rotor_speed
        rot = ev.get("rotation")
        if rot is not None:
            out["rotation_distance"] = rot.distance
        for key, value in m.items():
            if key not in ("checks", "kind", "outcome_hint"):
                out[key] = value
        for key, value in m.get("checks", {}).items():
            out[f"check_{key}"] = value
        out["time"] = self.end_time(m)
        engine = self.flight.engine
        out["contingency_time_used"] = engine.contingency_time_used
        out["over_torque_time"] = self.over_command_time
        out["max_torque_shortfall"] = engine.max_shortfall_pct * 0.01
        out["min_rotor_speed"] = self.flight.min_rotor_speed
        out["max_lateral_drift"] = self.max_offset
        unreached = self.unreached_reason()
        if self.abort is not None:
            out["outcome_override"] = self.abort
        elif unreached is not None:
            out["outcome_override"] = unreached
        elif m["outcome_hint"] is not None:
            hint = m["outcome_hint"]
            text = _HINT_TEXT.get(hint, "")
            if hint == "end_not_held":
                text = f"{text}: {m.get('hold_end_reason', '')}"
            out["outcome_override"] = (hint, text)
        else:
            verdict = self.end_verdict(m)
            if verdict is not None:
                out["outcome_override"] = verdict
        if "outcome_override" in out and out["outcome_override"][0] not in self.complete_outcomes:
            # only a success carries the takeoff distances; a failure says how far it got
            for key in DISTANCE_KEYS:
                value = out.pop(key, None)
                if value is not None:
                    out[f"partial_{key}"] = value
            out["time"] = None
        return out


@register
class ContinuedTakeoff(Takeoff):
    """``continued_takeoff``: an engine fails where ``engine_failure`` says (the CDP by
    default) and the takeoff goes on to the FAR 29.59 end point; without a TOSS it is not
    flown (``no_toss``)."""

    kind = "continued_takeoff"
    kind_code = KIND_CONTINUED
    has_engine_failure = True

    def cdp_warnings(self, proc):
        if proc.cdp_height is not None and proc.end_height > proc.cdp_height:
            return [f"the end height {proc.end_height / units.FT:.0f} ft is above "
                    f"the CDP {proc.cdp_height / units.FT:.0f} ft"]
        return []


@register
class AllEnginesTakeoff(Takeoff):
    """``all_engines_takeoff``: no engine fails; the takeoff ends at the all-engines takeoff
    point (``takeoff_time``), and it is measured without a TOSS too (the gains rise from
    liftoff)."""

    kind = "all_engines_takeoff"
    kind_code = KIND_ALL_ENGINES
    metrics_kind = "all_engines_takeoff"
    needs_toss = False
    time_key = "takeoff_time"


@register
class CategoryATakeoff(Takeoff):
    """``category_a_takeoff``: an engine fails; recognised before the CDP the takeoff is
    rejected (FAR 29.55, 29.62: braked to a stop, outcome ``stopped`` or ``hard_landing``),
    at or after it continued as :class:`ContinuedTakeoff`."""

    kind = "category_a_takeoff"
    kind_code = KIND_CATEGORY_A
    has_engine_failure = True
    complete_outcomes = ("stopped",)
    no_toss_reason = None

    @property
    def rejected(self) -> bool:
        return self.phases.decision == "reject"

    def no_toss_abort(self, speeds):
        """Flown without a TOSS (a failure recognised before the CDP is rejected, and a reject
        needs none); a failure continued without one ends ``no_toss``
        (:meth:`unreached_reason`)."""
        self.no_toss_reason = speeds.no_toss
        return None

    def unreached_reason(self):
        if self.rejected:
            if "stop" not in self.phases.events:
                return ("not_stopped", "the rejected takeoff did not come to a stop before "
                        "the run's time limit")
            return None
        fail = self.phases.events.get("engine_failure")
        if self.no_toss_reason is not None and fail is not None:
            return ("no_toss", f"{self.no_toss_reason}; the engine failed at "
                    f"{fail.height / units.FT:.0f} ft, {fail.airspeed / units.KT:.1f} kt "
                    f"(t = {fail.time:.2f} s), too late to reject, and a continued takeoff "
                    f"has no TOSS to reach")
        return super().unreached_reason()

    def flown_metrics(self, history, ev):
        if not self.rejected:
            return super().flown_metrics(history, ev)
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
            for k, w in enumerate(self.vehicle.wheel_names):
                m[f"landing_peak_tire_load_{w}"] = float(self.landing_peak[k])
        return m

    def end_time(self, m):
        return m.get("stop_time") if self.rejected else super().end_time(m)

    def end_verdict(self, m):
        if not self.rejected:
            return super().end_verdict(m)
        hard = self.hard_landing(m)
        if hard is not None:
            return ("hard_landing", hard)
        return ("stopped", f"rejected takeoff: stopped "
                f"{m['rto_distance'] / units.FT:.0f} ft from the start")

    def hard_landing(self, m):
        """Why the touchdown of a rejected takeoff was a hard landing, or None."""
        limits = self.gear_limits
        sink = m.get("touchdown_sink_rate")
        if limits is None:
            return None
        if sink is not None and sink > limits["sink_rate"]:
            return (f"touchdown at {sink / units.FT:.1f} ft/s sink rate, above the gear's "
                    f"{limits['sink_rate'] / units.FT:.1f} ft/s")
        peak = self.landing_peak   # the touchdown's, not the braking's
        for k, name in enumerate(self.vehicle.wheel_names):
            if peak[k] > limits["tire_load"][k]:
                return (f"peak {name} tyre load {peak[k] / units.LBF:.0f} lbf, above the gear's "
                        f"{limits['tire_load'][k] / units.LBF:.0f} lbf")
        return None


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


