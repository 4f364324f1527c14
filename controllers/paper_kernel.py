"""The paper pilot's control law, written once: numba kernels on packed arrays.

This is the law of :class:`~controllers.paper_pilot.PaperPilot` (its module docstring
describes it). The compiled simulation loop (:mod:`mjroll.loop`) calls it through two C
callbacks with the signature of :data:`mjroll._jit.PILOT_SIGNATURE`::

    void reset(double *params, int64 n_params, double *state, int64 n_state,
               double *obs, double *cmd, double *ctl)
    void step(...same...)

and the Python pilot (:class:`PaperPilot`'s ``reset``/``step``: the generic path of the loop,
a plug-in's reference) calls the plain-Python bodies of the same functions,
:func:`paper_reset` and :func:`paper_step` (numba's ``py_func``; the functions themselves with
``MJROLL_NO_JIT=1``). ``tests/scenarios/test_compiled_loop.py`` flies the same takeoffs both
ways and compares them.

``obs``, ``cmd`` and ``ctl`` are the packed observation, command and controls
(:mod:`mjroll.types`: ``O_*``, ``C_*``, ``K_*``). ``params`` hold the gains (:data:`N_PARAMS`
entries, ``G_*``), ``state`` the pilot's own variables (``S_*``) and its blocks, packed one
after another in the layouts of :mod:`controllers.blocks` (the acceleration low-pass, the seven
PIDs, the four biodynamic filters), whose kernels (``pid_step``, ``filter_step``, ...) are the
blocks' laws. :func:`build` designs the blocks from the gains (:mod:`controllers.blocks`, once)
and packs both arrays.

Layer: a pilot plug-in; it imports :mod:`mjroll.types`, :mod:`mjroll.units` and
:mod:`mjroll._jit` only (and its own blocks).
"""

from __future__ import annotations

import math

import numpy as np

from mjroll._jit import JIT_ENABLED, PILOT_SIGNATURE, carray, cfunc, njit
from mjroll.types import (
    C_LIFTOFF_SPEED, C_OEI, C_PHASE, C_SCHEDULE, C_SPEED, C_TORQUE, C_TOSS, K_BRAKE,
    K_COLLECTIVE, K_LATERAL, K_LONGITUDINAL, K_PEDAL, N_CMD, N_CONTROLS, N_OBS, O_ACCEL,
    O_AIRSPEED, O_CLIMB_RATE, O_DISC_TILT, O_LATERAL_SPEED, O_ON_GROUND, O_PITCH, O_PITCH_RATE,
    O_ROLL, O_ROLL_RATE, O_ROTOR_SPEED, O_TORQUE, O_WEIGHT_ON_WHEELS, O_WHEEL_MIN, O_Y, O_YAW,
    O_YAW_RATE, PH_GROUND_ROLL, PH_REJECT,
)
from mjroll.units import G0

from .blocks import (
    F_N, FILTER_HEAD, LOWPASS_SIZE, P_GS, P_OMAX, P_OMIN, P_OUT, PID, PID_SIZE, BiodynamicFilter,
    LowPass, clamp, filter_reset, filter_step, lowpass_reset, lowpass_step, pid_reset,
    pid_step,
)

# ------------------------------------------------------------------ parameters (gains)
(G_GAIN_RISE, G_GAIN_FALL,
 G_CO_MIN, G_CO_MAX, G_CO_RATE, G_CO_NR_REF, G_CO_NR_GAIN, G_CO_WOW_MIN, G_CO_WOW_GAIN,
 G_LO_CLIMB_ACCEL, G_LO_SPEED_JERK, G_LO_OEI_ACCEL, G_LO_VY_ACCEL, G_LO_GROUND_TILT,
 G_LO_PITCH_RATE_LIMIT, G_LO_PITCH_MIN, G_LO_PITCH_MAX, G_LO_ROD_LIMIT, G_LO_ROD_GAIN,
 G_LO_PITCH_TC, G_LO_MIN, G_LO_MAX,
 G_LA_DRIFT_KD, G_LA_ROLL_LIMIT, G_LA_GROUND_OFFSET_KP, G_LA_GROUND_DRIFT_KD, G_LA_MIN,
 G_LA_MAX, G_LA_COUPLING,
 G_DI_OFFSET_KP, G_DI_MIN, G_DI_MAX, G_DI_COUPLING,
 G_RJ_FLAT, G_RJ_BRAKE_AFTER, G_RJ_DECEL, G_RJ_MAX_PITCH, G_RJ_MAX_SINK, G_RJ_TD_SINK,
 G_RJ_FLARE_TC, G_RJ_CLIMB_GAIN, G_RJ_CUSHION,
 G_DT, G_GAIN_SCALE, G_TRIM_BLEND, G_LO_GROUND_TILT_GAIN, G_LO_GROUND_TILT_MAX) = range(47)
N_PARAMS = 47

_PARAM_KEYS = (
    (G_GAIN_RISE, "schedule", "gain_rise"), (G_GAIN_FALL, "schedule", "gain_fall"),
    (G_CO_MIN, "collective", "min"), (G_CO_MAX, "collective", "max"),
    (G_CO_RATE, "collective", "rate_limit"), (G_CO_NR_REF, "collective", "rotor_speed_ref"),
    (G_CO_NR_GAIN, "collective", "rotor_speed_gain"),
    (G_CO_WOW_MIN, "collective", "weight_on_wheels_min"),
    (G_CO_WOW_GAIN, "collective", "weight_on_wheels_gain"),
    (G_LO_CLIMB_ACCEL, "longitudinal", "climb_accel"),
    (G_LO_SPEED_JERK, "longitudinal", "speed_jerk"),
    (G_LO_OEI_ACCEL, "longitudinal", "oei_accel"), (G_LO_VY_ACCEL, "longitudinal", "vy_accel"),
    (G_LO_GROUND_TILT, "longitudinal", "ground_disc_tilt"),
    (G_LO_PITCH_RATE_LIMIT, "longitudinal", "pitch_rate_limit"),
    (G_LO_PITCH_MIN, "longitudinal", "pitch_min"), (G_LO_PITCH_MAX, "longitudinal", "pitch_max"),
    (G_LO_ROD_LIMIT, "longitudinal", "rod_limit"), (G_LO_ROD_GAIN, "longitudinal", "rod_gain"),
    (G_LO_PITCH_TC, "longitudinal", "pitch_time_constant"),
    (G_LO_MIN, "longitudinal", "min"), (G_LO_MAX, "longitudinal", "max"),
    (G_LA_DRIFT_KD, "lateral", "drift_kd"), (G_LA_ROLL_LIMIT, "lateral", "roll_limit"),
    (G_LA_GROUND_OFFSET_KP, "lateral", "ground_offset_kp"),
    (G_LA_GROUND_DRIFT_KD, "lateral", "ground_drift_kd"),
    (G_LA_MIN, "lateral", "min"), (G_LA_MAX, "lateral", "max"),
    (G_LA_COUPLING, "lateral", "collective_coupling"),
    (G_DI_OFFSET_KP, "directional", "offset_kp"), (G_DI_MIN, "directional", "min"),
    (G_DI_MAX, "directional", "max"), (G_DI_COUPLING, "directional", "collective_coupling"),
    (G_RJ_FLAT, "reject", "flat_collective"),
    (G_RJ_BRAKE_AFTER, "reject", "brake_after_collective"), (G_RJ_DECEL, "reject", "decel"),
    (G_RJ_MAX_PITCH, "reject", "max_pitch"), (G_RJ_MAX_SINK, "reject", "max_sink_rate"),
    (G_RJ_TD_SINK, "reject", "touchdown_sink_rate"),
    (G_RJ_FLARE_TC, "reject", "flare_time_constant"), (G_RJ_CLIMB_GAIN, "reject", "climb_gain"),
    (G_RJ_CUSHION, "reject", "cushion_height"),
    (G_LO_GROUND_TILT_GAIN, "longitudinal", "ground_tilt_thrust_gain"),
    (G_LO_GROUND_TILT_MAX, "longitudinal", "ground_disc_tilt_max"),
)

# ------------------------------------------------------------------ state
(S_AIRBORNE, S_LANDED, S_K, S_PITCH_TRIM, S_PITCH_CMD, S_SPEED_REF, S_ACCEL_REF,
 S_PITCH_GROUND, S_COLLECTIVE0, S_PEDAL_BIAS, S_LATERAL_BIAS) = range(11)
S_ACCEL = 11
"""The acceleration low-pass (:class:`controllers.blocks.LowPass`, LOWPASS_SIZE entries)."""
# the PIDs (controllers.blocks.PID), PID_SIZE entries each from these bases
PID_NAMES = ("collective", "speed", "ground", "pitch", "roll", "offset", "heading")
_PID0 = S_ACCEL + LOWPASS_SIZE
B_COLLECTIVE, B_SPEED, B_GROUND, B_PITCH, B_ROLL, B_OFFSET, B_HEADING = (
    _PID0 + PID_SIZE * k for k in range(7))
# the four biodynamic filters (controllers.blocks.BiodynamicFilter), FILTER_HEAD + n entries
FILTER0 = _PID0 + PID_SIZE * 7


@njit
def _max(a, b):
    return b if b > a else a


@njit
def _min(a, b):
    return b if b < a else a


@njit
def filter_base(s, k):
    """Where the ``k``-th biodynamic filter starts in the state."""
    n = int(s[FILTER0 + F_N])   # the four filters are built alike: the same delay
    return FILTER0 + k * (FILTER_HEAD + n)


# ------------------------------------------------------------------ the pilot
@njit
def _scale(g, s, cmd):
    k_end = g[G_GAIN_RISE] if cmd[C_LIFTOFF_SPEED] < cmd[C_TOSS] else g[G_GAIN_FALL]
    k = g[G_GAIN_SCALE] * (1.0 + (k_end - 1.0) * cmd[C_SCHEDULE])
    if k != s[S_K]:   # NaN (no scale yet) is never equal
        s[S_K] = k
        for j in range(7):
            s[_PID0 + PID_SIZE * j + P_GS] = k


@njit
def paper_reset(g, s, obs, cmd, ctl):
    """Start the paper pilot from the current state and controls (bumpless)."""
    s[S_SPEED_REF] = obs[O_AIRSPEED]
    s[S_ACCEL_REF] = 0.0
    s[S_K] = math.nan
    s[S_PITCH_GROUND] = obs[O_PITCH]
    s[S_COLLECTIVE0] = ctl[K_COLLECTIVE]
    _scale(g, s, cmd)
    pid_reset(s, B_COLLECTIVE, ctl[K_COLLECTIVE], cmd[C_TORQUE] - obs[O_TORQUE], 0.0)
    pid_reset(s, B_SPEED, 0.0, 0.0, 0.0)
    pid_reset(s, B_PITCH, ctl[K_LONGITUDINAL], 0.0, 0.0)
    pid_reset(s, B_GROUND, ctl[K_LONGITUDINAL], 0.0, 0.0)
    s[S_AIRBORNE] = 0.0 if obs[O_ON_GROUND] > 0.5 else 1.0
    s[S_LANDED] = 0.0
    ctl[K_BRAKE] = 0.0
    s[S_PITCH_TRIM] = obs[O_PITCH]
    s[S_PITCH_CMD] = obs[O_PITCH]
    pid_reset(s, B_ROLL, ctl[K_LATERAL], 0.0, 0.0)
    pid_reset(s, B_OFFSET, obs[O_ROLL], 0.0, 0.0)
    pid_reset(s, B_HEADING, ctl[K_PEDAL], obs[O_YAW], 0.0)
    s[S_PEDAL_BIAS] = 0.0
    s[S_LATERAL_BIAS] = 0.0
    lowpass_reset(s, S_ACCEL, 0.0)
    filter_reset(s, filter_base(s, 0), ctl[K_COLLECTIVE])
    filter_reset(s, filter_base(s, 1), ctl[K_LONGITUDINAL])
    filter_reset(s, filter_base(s, 2), ctl[K_LATERAL])
    filter_reset(s, filter_base(s, 3), ctl[K_PEDAL])


@njit
def paper_step(g, s, obs, cmd, ctl):
    """One step of the paper pilot: update ``ctl`` (the four controls and the brake) for the
    next step from ``obs`` and ``cmd``."""
    _scale(g, s, cmd)
    dt = g[G_DT]
    phase = cmd[C_PHASE]
    on_ground = obs[O_ON_GROUND] > 0.5

    # ---- collective: torque tracking, hand-rate limited
    # the hand-rate limit is a moving output limit of the PID, so that its conditional
    # integration stops while the hand is rate-limited (no wind-up, small overshoot)
    b = B_COLLECTIVE
    prev = s[b + P_OUT]
    s[b + P_OMIN] = _max(g[G_CO_MIN], prev - g[G_CO_RATE] * dt)
    s[b + P_OMAX] = _min(g[G_CO_MAX], prev + g[G_CO_RATE] * dt)
    # Nr awareness: a drooping rotor (engines at their limit) lowers the collective too
    droop = obs[O_ROTOR_SPEED] - g[G_CO_NR_REF]
    nr_term = g[G_CO_NR_GAIN] * droop if droop < 0.0 else 0.0
    error = cmd[C_TORQUE] - obs[O_TORQUE] + nr_term
    rejecting = phase == PH_REJECT
    if rejecting and (on_ground or s[S_LANDED] != 0.0):
        # rejected takeoff on the runway: the collective goes down to flat pitch at the hand
        # rate (and stays there), then the brakes go on
        s[S_LANDED] = 1.0
        coll = _max(g[G_RJ_FLAT], prev - g[G_CO_RATE] * dt)
        pid_reset(s, b, coll, 0.0, 0.0)
        if coll <= g[G_RJ_FLAT] + g[G_RJ_BRAKE_AFTER]:
            ctl[K_BRAKE] = 1.0
    else:
        if phase == PH_GROUND_ROLL and on_ground:
            # keep the wheels on the runway until V_LO: where P_GR would lift a light
            # aircraft off, the weight on the wheels, not the torque, sets the collective (the
            # smaller of the two errors wins: an override on the same integrator)
            wow_error = g[G_CO_WOW_GAIN] * (obs[O_WEIGHT_ON_WHEELS] - g[G_CO_WOW_MIN])
            if wow_error < error:
                error = wow_error
        elif rejecting:
            # a roll-on landing on the one engine: the collective flies a sink rate that falls
            # with the wheel height (the flare); the torque of the one engine is the limit
            # (once it is exceeded, its error takes over)
            sink = obs[O_WHEEL_MIN] / g[G_RJ_FLARE_TC]
            sink = _min(g[G_RJ_MAX_SINK], _max(g[G_RJ_TD_SINK], sink))
            climb_error = g[G_RJ_CLIMB_GAIN] * (-sink - obs[O_CLIMB_RATE]) + nr_term
            if obs[O_WHEEL_MIN] > g[G_RJ_CUSHION]:
                error = error if (error < 0.0 and error < climb_error) else climb_error
            else:
                # the cushion: close to the runway the pilot pulls against the sink whatever
                # the torque, with the rotor's energy (Nr droops)
                error = climb_error
        coll = pid_step(s, b, error, False, 0.0)

    # ---- longitudinal
    # The speed reference: on the runway it follows the aircraft (the stick holds the disc
    # tilt there, the acceleration is what the physics gives); airborne it moves toward the
    # target at a limited acceleration (brisk in the one-engine recovery).
    landed = s[S_LANDED] != 0.0
    if phase == PH_GROUND_ROLL or (rejecting and landed):
        s[S_SPEED_REF] = obs[O_AIRSPEED]
        s[S_ACCEL_REF] = 0.0
    else:
        if rejecting:
            a_lim = g[G_RJ_DECEL]
        elif cmd[C_OEI] > 0.5:
            a_lim = (g[G_LO_OEI_ACCEL] if cmd[C_LIFTOFF_SPEED] < cmd[C_TOSS]
                     else g[G_LO_VY_ACCEL])
        else:
            a_lim = g[G_LO_CLIMB_ACCEL]
        # the acceleration is taken off smoothly before the target (at most the jerk limit):
        # a_ref = min(a_lim, sqrt(2 j |V_target - V_ref|))
        dv = cmd[C_SPEED] - s[S_SPEED_REF]
        a_ref = _min(a_lim, math.sqrt(2.0 * g[G_LO_SPEED_JERK] * abs(dv)))
        step = a_ref * dt
        if step > abs(dv):
            step = abs(dv)
        step = step if dv > 0.0 else -step
        s[S_SPEED_REF] += step
        s[S_ACCEL_REF] = step / dt
    e_v = s[S_SPEED_REF] - obs[O_AIRSPEED]
    # desired acceleration: the reference's own plus a PI correction of the speed error
    a_des = s[S_ACCEL_REF] + pid_step(s, B_SPEED, e_v, False, 0.0)
    accel = lowpass_step(s, S_ACCEL, obs[O_ACCEL])
    tc, limit = g[G_LO_PITCH_TC], g[G_LO_PITCH_RATE_LIMIT]
    if rejecting and landed:
        # braking on the runway: the stick holds the attitude the aircraft had at brake
        # release, so the tail wheel stays loaded and the nose does not pitch over
        if s[S_AIRBORNE] == 0.0:  # rejected in the ground roll: bumpless hand-over
            s[S_AIRBORNE] = 1.0
            pid_reset(s, B_PITCH, s[B_GROUND + P_OUT], 0.0, 0.0)
        q_cmd = clamp((s[S_PITCH_GROUND] - obs[O_PITCH]) / tc, -limit, limit)
        lon = pid_step(s, B_PITCH, obs[O_PITCH_RATE] - q_cmd, False, 0.0)
    elif on_ground and phase == PH_GROUND_ROLL:
        # on the runway the gear holds the attitude: the pilot pushes the stick forward to
        # hold the disc at a forward tilt, moving it further as the speed grows to cancel the
        # tip-back of the flapping ([PAPER] V, Fig. 5c); PI on the tilt error
        if s[S_AIRBORNE] != 0.0:  # touched down again: bumpless hand-back
            s[S_AIRBORNE] = 0.0
            pid_reset(s, B_GROUND, s[B_PITCH + P_OUT], 0.0, 0.0)
        tilt = g[G_LO_GROUND_TILT]
        wow_error = g[G_CO_WOW_GAIN] * (obs[O_WEIGHT_ON_WHEELS] - g[G_CO_WOW_MIN])
        if wow_error < cmd[C_TORQUE] - obs[O_TORQUE] + nr_term and obs[O_TORQUE] > 0.0:
            # light aircraft: the thrust held back goes into a further forward tilt
            tilt = _min(g[G_LO_GROUND_TILT_MAX], tilt * (
                1.0 + g[G_LO_GROUND_TILT_GAIN] * (cmd[C_TORQUE] / obs[O_TORQUE] - 1.0)))
        lon = pid_step(s, B_GROUND, tilt - obs[O_DISC_TILT], False, 0.0)
    else:
        # The attitude that gives zero acceleration is estimated all the time from what the
        # aircraft does, theta + a/g low-passed (small angles: a = -g (theta - theta_0)): the
        # disturbance compensation of [PAPER] III (wind, slope, weight), and no reference
        # latched at a transient value.
        trim_seen = obs[O_PITCH] + accel / G0
        if s[S_AIRBORNE] == 0.0:  # bumpless hand-over to the attitude loops
            s[S_AIRBORNE] = 1.0
            s[S_PITCH_TRIM] = trim_seen
            s[S_PITCH_CMD] = obs[O_PITCH]
            pid_reset(s, B_PITCH, s[B_GROUND + P_OUT], 0.0, 0.0)
        s[S_PITCH_TRIM] += (trim_seen - s[S_PITCH_TRIM]) * g[G_TRIM_BLEND]
        target = s[S_PITCH_TRIM] - a_des / G0   # the attitude that gives a_des
        if cmd[C_OEI] > 0.5:
            sink = -obs[O_CLIMB_RATE] - g[G_LO_ROD_LIMIT]
            if sink > 0.0:
                target += g[G_LO_ROD_GAIN] * sink
        pitch_max = g[G_RJ_MAX_PITCH] if rejecting else g[G_LO_PITCH_MAX]
        target = clamp(target, g[G_LO_PITCH_MIN], pitch_max)
        # the pilot moves the attitude toward it at a limited rate (technique): a pitch-rate
        # command that closes the attitude error with a time constant, never faster than the
        # rate limit; the cyclic works the rate error (PI: it finds the trim cyclic)
        s[S_PITCH_CMD] = target
        q_cmd = clamp((target - obs[O_PITCH]) / tc, -limit, limit)
        lon = pid_step(s, B_PITCH, obs[O_PITCH_RATE] - q_cmd, False, 0.0)

    # ---- lateral: centreline offset -> roll -> lateral cyclic
    if on_ground and (phase == PH_GROUND_ROLL or rejecting):
        # on the runway the tyres hold the aircraft: a firmer hand on the drift
        roll_des = (g[G_LA_GROUND_OFFSET_KP] * obs[O_Y]
                    - g[G_LA_GROUND_DRIFT_KD] * obs[O_LATERAL_SPEED]
                    + pid_step(s, B_OFFSET, obs[O_Y], False, 0.0))
    else:
        roll_des = (pid_step(s, B_OFFSET, obs[O_Y], False, 0.0)
                    - g[G_LA_DRIFT_KD] * obs[O_LATERAL_SPEED])
    roll_des = clamp(roll_des, -g[G_LA_ROLL_LIMIT], g[G_LA_ROLL_LIMIT])
    lat = pid_step(s, B_ROLL, roll_des - obs[O_ROLL], True, obs[O_ROLL_RATE])
    lat += g[G_LA_COUPLING] * (coll - s[S_COLLECTIVE0])

    # ---- directional: zero heading (+ optional offset outer loop) -> pedal
    heading_ref = -g[G_DI_OFFSET_KP] * obs[O_Y]
    ped = pid_step(s, B_HEADING, obs[O_YAW] - heading_ref, True, -obs[O_YAW_RATE])
    ped += g[G_DI_COUPLING] * (coll - s[S_COLLECTIVE0])

    # ---- biodynamic filter on every channel, then the control limits
    ctl[K_COLLECTIVE] = clamp(filter_step(s, filter_base(s, 0), coll), g[G_CO_MIN], g[G_CO_MAX])
    ctl[K_LONGITUDINAL] = clamp(filter_step(s, filter_base(s, 1), lon), g[G_LO_MIN],
                                 g[G_LO_MAX])
    ctl[K_LATERAL] = clamp(filter_step(s, filter_base(s, 2), lat), g[G_LA_MIN], g[G_LA_MAX])
    ctl[K_PEDAL] = clamp(filter_step(s, filter_base(s, 3), ped), g[G_DI_MIN], g[G_DI_MAX])


# ------------------------------------------------------------------ C callbacks
@cfunc(PILOT_SIGNATURE)
def _reset_c(gp, n_gp, gs, n_gs, obs, cmd, ctl):
    paper_reset(carray(gp, n_gp), carray(gs, n_gs), carray(obs, N_OBS), carray(cmd, N_CMD),
                carray(ctl, N_CONTROLS))


@cfunc(PILOT_SIGNATURE)
def _step_c(gp, n_gp, gs, n_gs, obs, cmd, ctl):
    paper_step(carray(gp, n_gp), carray(gs, n_gs), carray(obs, N_OBS), carray(cmd, N_CMD),
               carray(ctl, N_CONTROLS))


def callbacks():
    """``(reset, step)``: C callback addresses when compiled, else the Python functions."""
    if JIT_ENABLED:
        return _reset_c.address, _step_c.address
    return paper_reset, paper_step


# ------------------------------------------------------------------ packing
def design(gains, dt):
    """The paper pilot's blocks from its gains (:func:`controllers.paper_pilot.load_gains`):
    ``(pids, filters, accel)``: the seven PIDs in the order of :data:`PID_NAMES`, the four
    biodynamic filters (collective, longitudinal, lateral, pedal) and the acceleration
    low-pass."""
    f = gains["biodynamic_filter"]
    filters = [BiodynamicFilter(dt, f["tau_p"], f["t_lead"], f["t_lag_i"], f["t_lag_n"])
               for _ in range(4)]
    c, lo, la, di = gains["collective"], gains["longitudinal"], gains["lateral"], gains["directional"]
    pids = (
        PID(dt, c["kp"], c["ki"], c["kd"], c["min"], c["max"], integrator_limit=c["max"]),
        PID(dt, lo["speed_kp"], lo["speed_ki"], 0.0, -3.0, 3.0, integrator_limit=1.0),
        PID(dt, lo["ground_kp"], lo["ground_ki"], 0.0, lo["min"], lo["max"]),
        # inner loop: a pitch-rate command toward the attitude flown, PI on the rate error
        PID(dt, lo["pitch_rate_kp"], lo["pitch_rate_ki"], 0.0, lo["min"], lo["max"]),
        PID(dt, la["roll_kp"], la["roll_ki"], la["roll_kd"], la["min"], la["max"]),
        PID(dt, la["offset_kp"], la["offset_ki"], 0.0, -la["roll_limit"], la["roll_limit"]),
        PID(dt, di["heading_kp"], di["heading_ki"], di["heading_kd"], di["min"], di["max"]),
    )
    return pids, filters, LowPass(dt, 0.5)


def build(gains, dt: float, gain_scale: float) -> tuple[np.ndarray, np.ndarray]:
    """``(params, state)`` of the paper pilot: its gains [SI], the time step ``dt`` [s] and
    the global ``gain_scale`` [-], and its blocks designed by :func:`design`, packed (the
    state is reset by :func:`paper_reset` at the start)."""
    dt, gain_scale = float(dt), float(gain_scale)
    pids, filters, accel = design(gains, dt)
    gp = np.zeros(N_PARAMS)
    for index, section, key in _PARAM_KEYS:
        gp[index] = gains[section][key]
    gp[G_DT] = dt
    gp[G_GAIN_SCALE] = gain_scale
    gp[G_TRIM_BLEND] = min(1.0, dt / gains["longitudinal"]["trim_time_constant"])
    size = filters[0].state.shape[0]       # the four are built alike: the same delay
    gs = np.zeros(FILTER0 + 4 * size)
    gs[S_K] = math.nan
    gs[S_ACCEL:S_ACCEL + LOWPASS_SIZE] = accel.state
    for j, pid in enumerate(pids):
        gs[_PID0 + PID_SIZE * j:_PID0 + PID_SIZE * (j + 1)] = pid.state
    for k, flt in enumerate(filters):
        gs[FILTER0 + k * size:FILTER0 + (k + 1) * size] = flt.state
    return gp, gs
