"""The paper pilot: four cross-linked PID channels with a McRuer-Krendel biodynamic filter.

Structure after [PAPER] section III (shared/reference/roll_on_takeoff_paper.md):

- **Collective** (vertical channel): PID tracking the commanded torque (P_GR, P_TO, P_OEI)
  with a hand-rate limit, which keeps the overshoot small. On the runway before V_LO the pilot
  keeps the wheels on the ground: when the weight on the wheels falls to a minimum (a light
  aircraft at P_GR), that error takes over the collective, as a pilot lowers it when the
  aircraft gets light.
- **Longitudinal**: on the runway the stick holds the rotor disc at a forward tilt (the
  paper's technique: pushed forward, more as the speed grows, to cancel the tip-back), so the
  ground acceleration comes from the aircraft's thrust, drag, friction, weight, wind and slope.
  Airborne: PI on the forward airspeed -> desired pitch attitude; inner loop on pitch
  attitude and pitch rate (against over-tipping) -> longitudinal cyclic. The speed reference
  moves toward the target at a limited acceleration (brisk in the one-engine recovery); a
  disturbance-compensation term feeds back the error between the
  reference and the measured acceleration (head/tail wind, runway slope); after the failure
  a rate-of-descent feedback pulls the nose up when the sink rate exceeds a limit, which
  keeps the recovery dive moderate. On the runway the attitude is kept close to the attitude
  at brake release.
- **Lateral**: offset from the centreline and lateral speed -> desired roll; inner loop on
  roll attitude and rate -> lateral cyclic.
- **Directional**: zero-heading reference (outer-loop gain on the offset zero, as in the
  paper, configurable); heading and yaw rate -> pedal; collective-to-pedal anticipation.
- **Rejected takeoff** (``command.phase == "reject"``, [PAPER] IV "a roll-on landing"): on the
  runway the collective goes down to flat pitch, then the brakes go on, and the stick holds
  the attitude of brake release (tail wheel loaded, no pitch-over); in the air the collective
  flies a sink rate that falls with the wheel height (a flare) within the one engine's
  torque, and the speed comes off gently until the touchdown, then as on the runway.
- Each channel's output passes through the biodynamic filter
  ``H_P(s) = e^(-tau_P s) (T_L s + 1) / ((T_I s + 1)(T_N s + 1))``
  (:class:`controllers.blocks.BiodynamicFilter`) before reaching the controls.
- Gains: every PID gain times the global ``gain_scale`` (the paper's Table 1) times the
  wheel-height schedule: the factor goes linearly from 1 at liftoff to ``gain_rise`` (V_LO <
  TOSS) or ``gain_fall`` (V_LO >= TOSS) at the CDP, with the fraction ``command.schedule``
  from the phase logic ([PAPER] IV).

The gains live in the vehicle's folder (``assets/apache/paper_pilot.yaml``, commented). The
pilot imports only
``mjroll.types`` and ``mjroll.units`` (plus its own blocks), as a plug-in should.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

from mjroll.config import ScenarioError, read_yaml_file, show_value
from mjroll.types import Command, Controls, Observation, PilotKernel
from mjroll.units import DEG, FPM, FT, G0

from .blocks import PID, BiodynamicFilter, LowPass, clamp

from .gains import GAIN_KEYS, PilotGainsError, load_gains  # noqa: E402,F401 (moved here)


class PaperPilot:
    """The paper pilot (see the module docstring).

    Parameters
    ----------
    dt : float
        Simulation time step [s].
    gain_scale : float
        Global multiplier on every PID gain (the paper's Table 1: 0.9, 1.0, 1.1).
    gains_file : path
        Gains YAML (every key of :data:`GAIN_KEYS`): the vehicle's
        (``assets/<vehicle>/paper_pilot.yaml``) or the scenario's ``pilot.gains_file``.
    """

    def __init__(self, dt: float, gain_scale: float = 1.0, gains_file=None):
        self.dt = float(dt)
        self.gain_scale = float(gain_scale)
        g = self.gains = load_gains(gains_file)
        f = g["biodynamic_filter"]
        self.filters = [BiodynamicFilter(dt, f["tau_p"], f["t_lead"], f["t_lag_i"], f["t_lag_n"])
                        for _ in range(4)]
        c, lo, la, di = g["collective"], g["longitudinal"], g["lateral"], g["directional"]
        self.collective_pid = PID(dt, c["kp"], c["ki"], c["kd"], c["min"], c["max"],
                                  integrator_limit=c["max"])
        self.speed_pid = PID(dt, lo["speed_kp"], lo["speed_ki"], 0.0, -3.0, 3.0,
                             integrator_limit=1.0)
        self.ground_pid = PID(dt, lo["ground_kp"], lo["ground_ki"], 0.0, lo["min"], lo["max"])
        # inner loop: a pitch-rate command toward the attitude flown, PI on the rate error
        self.pitch_pid = PID(dt, lo["pitch_rate_kp"], lo["pitch_rate_ki"], 0.0, lo["min"], lo["max"])
        self.roll_pid = PID(dt, la["roll_kp"], la["roll_ki"], la["roll_kd"], la["min"], la["max"])
        self.offset_pid = PID(dt, la["offset_kp"], la["offset_ki"], 0.0, -la["roll_limit"],
                              la["roll_limit"])
        self.heading_pid = PID(dt, di["heading_kp"], di["heading_ki"], di["heading_kd"],
                               di["min"], di["max"])
        self._airborne = False
        self._landed = False   # a rejected takeoff is on the runway (and braking)
        self._k = None
        self.pitch_trim = 0.0  # [rad] estimate of the zero-acceleration attitude
        self.pitch_cmd = 0.0   # [rad] commanded attitude (rate-limited)
        self._trim_blend = min(1.0, dt / lo["trim_time_constant"])
        self._pids = (self.collective_pid, self.speed_pid, self.ground_pid, self.pitch_pid, self.roll_pid,
                      self.offset_pid, self.heading_pid)
        self.accel_filter = LowPass(dt, 0.5)
        self.speed_ref = 0.0
        self.accel_ref = 0.0
        self.pitch_ground = 0.0
        self.collective0 = 0.0
        self.pedal_bias = 0.0
        self.lateral_bias = 0.0

    # ------------------------------------------------------------------ interface
    def kernel(self) -> PilotKernel:
        """This pilot compiled (:mod:`controllers.paper_kernel`): the same law, gains and
        block coefficients on packed arrays, for the compiled loop (:mod:`mjroll.loop`)."""
        from . import paper_kernel

        params, state = paper_kernel.build(self)
        return PilotKernel(reset=paper_kernel.paper_reset, step=paper_kernel.callbacks()[1],
                           params=params, state=state)

    def reset(self, obs: Observation, command: Command, controls: Controls) -> None:
        """Start from the current state and controls (bumpless)."""
        self.speed_ref = obs.airspeed
        self.accel_ref = 0.0
        self._k = None
        self.pitch_ground = obs.pitch
        self.collective0 = controls.collective
        self._scale(command)
        self.collective_pid.reset(controls.collective, command.torque - obs.torque)
        self.speed_pid.reset(0.0, 0.0)
        self.pitch_pid.reset(controls.longitudinal, 0.0)
        self.ground_pid.reset(controls.longitudinal, 0.0)
        self._airborne = not obs.on_ground
        self._landed = False
        controls.brake = 0.0
        self.pitch_trim = obs.pitch
        self.pitch_cmd = obs.pitch
        self.roll_pid.reset(controls.lateral, 0.0)
        self.offset_pid.reset(obs.roll, 0.0)
        self.heading_pid.reset(controls.pedal, obs.yaw)
        self.pedal_bias = 0.0
        self.lateral_bias = 0.0
        self.accel_filter.reset(0.0)
        for flt, value in zip(self.filters, (controls.collective, controls.longitudinal,
                                             controls.lateral, controls.pedal)):
            flt.reset(value)

    def _scale(self, command: Command) -> None:
        sch = self.gains["schedule"]
        k_end = sch["gain_rise"] if command.liftoff_speed < command.toss else sch["gain_fall"]
        k = self.gain_scale * (1.0 + (k_end - 1.0) * command.schedule)
        if k != self._k:
            self._k = k
            for pid in self._pids:
                pid.gain_scale = k

    def step(self, obs: Observation, command: Command, controls: Controls) -> None:
        """Update the four controls for the next step."""
        g = self.gains
        lo, la, di, co = g["longitudinal"], g["lateral"], g["directional"], g["collective"]
        self._scale(command)
        dt = self.dt

        # ---- collective: torque tracking, hand-rate limited
        # the hand-rate limit is a moving output limit of the PID, so that its conditional
        # integration stops while the hand is rate-limited (no wind-up, small overshoot)
        pid = self.collective_pid
        prev = pid.output
        pid.out_min = max(co["min"], prev - co["rate_limit"] * dt)
        pid.out_max = min(co["max"], prev + co["rate_limit"] * dt)
        # Nr awareness: a drooping rotor (engines at their limit) lowers the collective too
        droop = obs.rotor_speed - co["rotor_speed_ref"]
        nr_term = co["rotor_speed_gain"] * droop if droop < 0.0 else 0.0
        error = command.torque - obs.torque + nr_term
        rejecting = command.phase == "reject"
        if rejecting and (obs.on_ground or self._landed):
            # rejected takeoff on the runway: the collective goes down to flat pitch at the
            # hand rate (and stays there), then the brakes go on
            self._landed = True
            rj = g["reject"]
            coll = max(rj["flat_collective"], prev - co["rate_limit"] * dt)
            pid.reset(coll, 0.0)
            if coll <= rj["flat_collective"] + rj["brake_after_collective"]:
                controls.brake = 1.0
        else:
            if command.phase == "ground_roll" and obs.on_ground:
                # keep the wheels on the runway until V_LO: where P_GR would lift a light
                # aircraft off, the weight on the wheels, not the torque, sets the collective
                # (the smaller of the two errors wins: an override on the same integrator)
                wow_error = co["weight_on_wheels_gain"] * (obs.weight_on_wheels
                                                           - co["weight_on_wheels_min"])
                if wow_error < error:
                    error = wow_error
            elif rejecting:
                # a roll-on landing on the one engine: the collective flies a sink rate that
                # falls with the wheel height (the flare); the torque of the one engine is the
                # limit (once it is exceeded, its error takes over)
                rj = g["reject"]
                sink = obs.wheel_height_min / rj["flare_time_constant"]
                sink = min(rj["max_sink_rate"], max(rj["touchdown_sink_rate"], sink))
                climb_error = rj["climb_gain"] * (-sink - obs.climb_rate) + nr_term
                if obs.wheel_height_min > rj["cushion_height"]:
                    error = error if (error < 0.0 and error < climb_error) else climb_error
                else:
                    # the cushion: close to the runway the pilot pulls against the sink
                    # whatever the torque, with the rotor's energy (Nr droops)
                    error = climb_error
            coll = pid.step(error)

        # ---- longitudinal
        # The speed reference: on the runway it follows the aircraft (the stick holds the disc
        # tilt there, the acceleration is what the physics gives); airborne it moves toward the
        # target at a limited acceleration (brisk in the one-engine recovery).
        if command.phase == "ground_roll" or (rejecting and self._landed):
            self.speed_ref = obs.airspeed
            self.accel_ref = 0.0
        else:
            if rejecting:
                a_lim = g["reject"]["decel"]
            elif command.oei:
                a_lim = lo["oei_accel"] if command.liftoff_speed < command.toss else lo["vy_accel"]
            else:
                a_lim = lo["climb_accel"]
            # the acceleration is taken off smoothly before the target (at most the jerk
            # limit): a_ref = min(a_lim, sqrt(2 j |V_target - V_ref|))
            dv = command.speed - self.speed_ref
            a_ref = min(a_lim, math.sqrt(2.0 * lo["speed_jerk"] * abs(dv)))
            step = a_ref * dt
            if step > abs(dv):
                step = abs(dv)
            step = step if dv > 0.0 else -step
            self.speed_ref += step
            self.accel_ref = step / dt
        e_v = self.speed_ref - obs.airspeed
        # desired acceleration: the reference's own plus a PI correction of the speed error
        a_des = self.accel_ref + self.speed_pid.step(e_v)
        accel = self.accel_filter.step(obs.longitudinal_accel)
        if rejecting and self._landed:
            # braking on the runway: the stick holds the attitude the aircraft had at brake
            # release, so the tail wheel stays loaded and the nose does not pitch over
            if not self._airborne:  # rejected in the ground roll: bumpless hand-over
                self._airborne = True
                self.pitch_pid.reset(self.ground_pid.output, 0.0)
            q_cmd = clamp((self.pitch_ground - obs.pitch) / lo["pitch_time_constant"],
                          -lo["pitch_rate_limit"], lo["pitch_rate_limit"])
            lon = self.pitch_pid.step(obs.pitch_rate - q_cmd)
        elif obs.on_ground and command.phase == "ground_roll":
            # on the runway the gear holds the attitude: the pilot pushes the stick forward to
            # hold the disc at a forward tilt, moving it further as the speed grows to cancel
            # the tip-back of the flapping ([PAPER] V, Fig. 5c); PI on the tilt error
            if self._airborne:  # touched down again: bumpless hand-back
                self._airborne = False
                self.ground_pid.reset(self.pitch_pid.output, 0.0)
            tilt = lo["ground_disc_tilt"]
            co = g["collective"]
            droop = obs.rotor_speed - co["rotor_speed_ref"]
            nr_term = co["rotor_speed_gain"] * droop if droop < 0.0 else 0.0
            wow_error = co["weight_on_wheels_gain"] * (obs.weight_on_wheels
                                                       - co["weight_on_wheels_min"])
            if wow_error < command.torque - obs.torque + nr_term and obs.torque > 0.0:
                # the weight on the wheels holds the collective back (light aircraft): the
                # thrust held back goes into a further forward tilt, up to the stick's limit
                tilt = min(lo["ground_disc_tilt_max"], tilt * (
                    1.0 + lo["ground_tilt_thrust_gain"] * (command.torque / obs.torque - 1.0)))
            lon = self.ground_pid.step(tilt - obs.disc_tilt)
        else:
            # The attitude that gives zero acceleration is estimated all the time from what the
            # aircraft does, theta + a/g low-passed (small angles: a = -g (theta - theta_0)):
            # the disturbance compensation of [PAPER] III (wind, slope, weight), and no
            # reference latched at a transient value.
            trim_seen = obs.pitch + accel / G0
            if not self._airborne:  # bumpless hand-over to the attitude loops
                self._airborne = True
                self.pitch_trim = trim_seen
                self.pitch_cmd = obs.pitch
                self.pitch_pid.reset(self.ground_pid.output, 0.0)
            self.pitch_trim += (trim_seen - self.pitch_trim) * self._trim_blend
            # the attitude that gives the desired acceleration
            target = self.pitch_trim - a_des / G0
            if command.oei:
                sink = -obs.climb_rate - lo["rod_limit"]
                if sink > 0.0:
                    target += lo["rod_gain"] * sink
            pitch_max = g["reject"]["max_pitch"] if rejecting else lo["pitch_max"]
            target = clamp(target, lo["pitch_min"], pitch_max)
            # the pilot moves the attitude toward it at a limited rate (technique): a pitch-rate
            # command that closes the attitude error with a time constant, never faster than
            # the rate limit; the cyclic works the rate error (PI: it finds the trim cyclic)
            self.pitch_cmd = target
            limit = lo["pitch_rate_limit"]
            q_cmd = clamp((target - obs.pitch) / lo["pitch_time_constant"], -limit, limit)
            lon = self.pitch_pid.step(obs.pitch_rate - q_cmd)

        # ---- lateral: centreline offset -> roll -> lateral cyclic
        if obs.on_ground and (command.phase == "ground_roll" or rejecting):
            # on the runway the tyres hold the aircraft: a firmer hand on the drift
            roll_des = (la["ground_offset_kp"] * obs.y - la["ground_drift_kd"] * obs.lateral_speed
                        + self.offset_pid.step(obs.y))
        else:
            roll_des = self.offset_pid.step(obs.y) - la["drift_kd"] * obs.lateral_speed
        roll_des = clamp(roll_des, -la["roll_limit"], la["roll_limit"])
        lat = self.roll_pid.step(roll_des - obs.roll, obs.roll_rate)
        lat += la["collective_coupling"] * (coll - self.collective0)

        # ---- directional: zero heading (+ optional offset outer loop) -> pedal
        heading_ref = -di["offset_kp"] * obs.y
        ped = self.heading_pid.step(obs.yaw - heading_ref, -obs.yaw_rate)
        ped += di["collective_coupling"] * (coll - self.collective0)

        # ---- biodynamic filter on every channel, then the control limits
        f0, f1, f2, f3 = self.filters
        controls.collective = clamp(f0.step(coll), co["min"], co["max"])
        controls.longitudinal = clamp(f1.step(lon), lo["min"], lo["max"])
        controls.lateral = clamp(f2.step(lat), la["min"], la["max"])
        controls.pedal = clamp(f3.step(ped), di["min"], di["max"])
