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

Its packed arrays are declared once, here, with :class:`mjroll.layout.Layout` (:data:`GAINS`,
:data:`STATE`; the blocks' own rows in :mod:`controllers.blocks`): the ``G_*``/``S_*``/``B_*``
constants the kernels index with are derived from the declarations.

Layer: a pilot plug-in; it imports :mod:`mjroll.types`, :mod:`mjroll.units`,
:mod:`mjroll.layout` and :mod:`mjroll._jit` only (and its own blocks).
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

from mjroll.layout import Field, Layout

from .blocks import (
    F_N, FILTER_HEAD, LOWPASS_SIZE, P_GS, P_OMAX, P_OMIN, P_OUT, PID, PID_SIZE, BiodynamicFilter,
    LowPass, clamp, filter_reset, filter_step, lowpass_reset, lowpass_step, pid_reset,
    pid_step,
)

# ------------------------------------------------------------------ parameters (gains)
def _gain(name, section, key):
    """A gain read from the gains file's ``section.key``."""
    return Field(name, meta={"key": (section, key)})


GAINS = Layout("paper-pilot gains", (
    _gain("gain_rise", "schedule", "gain_rise"),
    _gain("gain_fall", "schedule", "gain_fall"),
    _gain("co_min", "collective", "min"),
    _gain("co_max", "collective", "max"),
    _gain("co_rate", "collective", "rate_limit"),
    _gain("co_nr_ref", "collective", "rotor_speed_ref"),
    _gain("co_nr_gain", "collective", "rotor_speed_gain"),
    _gain("co_wow_min", "collective", "weight_on_wheels_min"),
    _gain("co_wow_gain", "collective", "weight_on_wheels_gain"),
    _gain("lo_climb_accel", "longitudinal", "climb_accel"),
    _gain("lo_speed_jerk", "longitudinal", "speed_jerk"),
    _gain("lo_oei_accel", "longitudinal", "oei_accel"),
    _gain("lo_vy_accel", "longitudinal", "vy_accel"),
    _gain("lo_ground_tilt", "longitudinal", "ground_disc_tilt"),
    _gain("lo_pitch_rate_limit", "longitudinal", "pitch_rate_limit"),
    _gain("lo_pitch_min", "longitudinal", "pitch_min"),
    _gain("lo_pitch_max", "longitudinal", "pitch_max"),
    _gain("lo_rod_limit", "longitudinal", "rod_limit"),
    _gain("lo_rod_gain", "longitudinal", "rod_gain"),
    _gain("lo_pitch_tc", "longitudinal", "pitch_time_constant"),
    _gain("lo_min", "longitudinal", "min"),
    _gain("lo_max", "longitudinal", "max"),
    _gain("la_drift_kd", "lateral", "drift_kd"),
    _gain("la_roll_limit", "lateral", "roll_limit"),
    _gain("la_ground_offset_kp", "lateral", "ground_offset_kp"),
    _gain("la_ground_drift_kd", "lateral", "ground_drift_kd"),
    _gain("la_min", "lateral", "min"),
    _gain("la_max", "lateral", "max"),
    _gain("la_coupling", "lateral", "collective_coupling"),
    _gain("di_offset_kp", "directional", "offset_kp"),
    _gain("di_min", "directional", "min"),
    _gain("di_max", "directional", "max"),
    _gain("di_coupling", "directional", "collective_coupling"),
    _gain("rj_flat", "reject", "flat_collective"),
    _gain("rj_brake_after", "reject", "brake_after_collective"),
    _gain("rj_decel", "reject", "decel"),
    _gain("rj_max_pitch", "reject", "max_pitch"),
    _gain("rj_max_sink", "reject", "max_sink_rate"),
    _gain("rj_td_sink", "reject", "touchdown_sink_rate"),
    _gain("rj_flare_tc", "reject", "flare_time_constant"),
    _gain("rj_climb_gain", "reject", "climb_gain"),
    _gain("rj_cushion", "reject", "cushion_height"),
    Field("dt"),  # the pilot's time step [s] (the simulation's)
    Field("gain_scale"),  # the global multiplier on every PID gain (the paper's Table 1)
    Field("trim_blend"),  # min(1, dt / longitudinal.trim_time_constant)
    _gain("lo_ground_tilt_gain", "longitudinal", "ground_tilt_thrust_gain"),
    _gain("lo_ground_tilt_max", "longitudinal", "ground_disc_tilt_max"),
    _gain("lo_ground_technique", "longitudinal", "ground_technique"),
    _gain("co_droop_rate", "collective", "droop_rate_limit"),
    _gain("co_nr_warning", "collective", "rotor_speed_warning"),
), prefix="G_", size_const="N_PARAMS")
"""The pilot's parameter array ``params``: the gains file's values (each field's ``meta["key"]``
is its ``(section, key)`` there) and three derived from the run (no key)."""
globals().update(GAINS.constants())

_FEEDBACK_GAINS = tuple(GAINS.offset(name) for name in (
    "co_nr_gain", "co_wow_gain", "lo_rod_gain", "la_drift_kd", "la_ground_offset_kp",
    "la_ground_drift_kd", "rj_climb_gain"))
"""The gains that multiply a feedback error outside the PIDs: ``pilot.gain_scale`` (the
paper's Table 1: "all the gains were decreased/increased simultaneously") scales them with the
PIDs' (:func:`build`); the wheel-height schedule acts on the PIDs only. Limits, targets,
time constants and the feed-forward couplings are not gains and are not scaled."""

TECHNIQUE_TRACK_V_LO, TECHNIQUE_FIXED_TILT = 0.0, 1.0
"""``longitudinal.ground_technique``: the gains file's choice by its index in
:data:`controllers.gains.GROUND_TECHNIQUES` (``track_v_lo``, ``fixed_tilt``)."""

_PARAM_KEYS = tuple((GAINS.offset(f.name), *f.meta["key"]) for f in GAINS.fields
                    if "key" in f.meta)

# ------------------------------------------------------------------ state
PID_NAMES = ("collective", "speed", "ground", "pitch", "roll", "offset", "heading",
             "ground_speed")
N_PIDS = len(PID_NAMES)
STATE = Layout("paper-pilot state", (
    "airborne", "landed",     # flags (0/1)
    "k",                      # the gain scale in force (NaN before the first step)
    "pitch_trim", "pitch_cmd", "speed_ref", "accel_ref", "pitch_ground", "collective0",
    "pedal_bias", "lateral_bias",
    Field("accel", LOWPASS_SIZE),   # the acceleration low-pass (controllers.blocks.LowPass)
    # the PIDs (controllers.blocks.PID), in the order of PID_NAMES
    *(Field(f"pid_{n}", PID_SIZE, const=f"B_{n.upper()}") for n in PID_NAMES),
), prefix="S_", size_const="FILTER0")
"""The pilot's state array up to its four biodynamic filters
(:class:`controllers.blocks.BiodynamicFilter`, ``FILTER_HEAD + n`` entries each), which follow
from ``FILTER0``."""
globals().update(STATE.constants())
_PID0 = STATE.offset("pid_collective")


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
        for j in range(N_PIDS):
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
    pid_reset(s, B_GROUND_SPEED, 0.0, 0.0, 0.0)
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
    # Nr awareness: a drooping rotor (engines at their limit) lowers the collective too, and
    # below the warning the pilot lowers it briskly (rotor-speed management: down to hold Nr,
    # then back up with the torque loop once it recovers)
    droop = obs[O_ROTOR_SPEED] - g[G_CO_NR_REF]
    nr_term = g[G_CO_NR_GAIN] * droop if droop < 0.0 else 0.0
    # (not in a rejected takeoff: there the pilot spends the rotor's energy on purpose, in the
    # cushion before the touchdown)
    rejecting = phase == PH_REJECT
    down_rate = (g[G_CO_DROOP_RATE] if obs[O_ROTOR_SPEED] < g[G_CO_NR_WARNING]
                 and not rejecting else g[G_CO_RATE])
    s[b + P_OMIN] = _max(g[G_CO_MIN], prev - down_rate * dt)
    s[b + P_OMAX] = _min(g[G_CO_MAX], prev + g[G_CO_RATE] * dt)
    error = cmd[C_TORQUE] - obs[O_TORQUE] + nr_term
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
        # tilt the disc forward, moving it further as the speed grows to cancel the tip-back
        # of the flapping ([PAPER] V, Fig. 5c); PI on the tilt error. The tilt flown: tracking
        # V_LO ([PAPER] IV: the longitudinal reference is V_LO in the ground roll), a PI on
        # the speed error whose integral pushes the disc further as the roll goes on and whose
        # proportional part eases it as V_LO nears; or a fixed tilt (the other technique).
        if s[S_AIRBORNE] != 0.0:  # touched down again: bumpless hand-back
            s[S_AIRBORNE] = 0.0
            pid_reset(s, B_GROUND, s[B_PITCH + P_OUT], 0.0, 0.0)
        if g[G_LO_GROUND_TECHNIQUE] == TECHNIQUE_TRACK_V_LO:
            tilt = pid_step(s, B_GROUND_SPEED, cmd[C_LIFTOFF_SPEED] - obs[O_AIRSPEED], False,
                            0.0)
        else:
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
    """The paper pilot's blocks from its gains (:func:`controllers.gains.load_gains`):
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
        # the ground roll tracking V_LO: speed error -> disc tilt, never aft of the vertical
        PID(dt, lo["ground_speed_kp"], lo["ground_speed_ki"], 0.0, 0.0,
            lo["ground_speed_tilt_max"]),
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
    for index in _FEEDBACK_GAINS:   # the feedback gains outside the PIDs scale with them
        gp[index] *= gain_scale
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
