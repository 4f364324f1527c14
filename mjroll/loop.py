"""The compiled takeoff loop: pilot, forces, gear, ``mj_step``, observation, phases, checks and
history in one compiled call.

Why
---
A takeoff is ~20,000 steps of 4 ms. In the Python loop each step paid for the pilot, the
observation, the phase logic, the checks and the recorder in Python (about 25 us) plus the
dispatch of several compiled kernels, on top of ``mj_step`` itself. :func:`fly` runs all of it
in one numba function that calls MuJoCo's C ``mj_step`` directly
(:func:`mjroll.mjstep.mj_step_call`: the function's address and the ``mjModel``/``mjData``
pointers are passed as integers, so the compiled code stays cacheable across processes; where
MuJoCo's private addresses cannot be had, the address is that of a callback into
``mujoco.mj_step``, see :mod:`mjroll.mjstep`).

What runs inside
----------------
Every kernel is the one the Python objects use (single source):
:func:`mjroll.flight.flight_forces` (force model, engines, rotor speed),
:func:`mjroll.gear_kernel.pre_step`/:func:`~mjroll.gear_kernel.post_step` (wrench flush, gas
struts, brakes; MuJoCo warnings and non-finite states), :func:`mjroll.flight.flight_observe`,
:func:`mjroll.phases.phases_update`, :func:`checks` (the takeoff's own outcomes),
:func:`mjroll.history.record_row` (the history's one writer) and the pilot. Their arguments
come from one named :class:`RunState`, built once per run.

The pilot
---------
A pilot that provides a compiled kernel (``pilot.kernel()``, e.g. the paper pilot:
:mod:`controllers.paper_kernel`) is called through its C callback (the address of a numba
``cfunc``; :data:`mjroll._jit.PILOT_SIGNATURE`). Any other pilot is a Python object: then
:func:`fly` returns :data:`STATUS_PILOT` whenever the pilot is due, the caller runs it on the
:class:`~mjroll.types.Observation` / :class:`~mjroll.types.Command` / :class:`Controls`
copies, and calls :func:`fly` again (the *generic path*, :meth:`Run.advance`).

Snapshots
---------
Everything a run carries from one step to the next is in the arrays of its :class:`RunState`
named in :data:`CARRIED`, plus MuJoCo's state, so :meth:`mjroll.sim.Simulation.snapshot` /
``restore`` fork a takeoff at any step (copying those fields by name):
the rest of it is flown exactly as from the start (``tests/scenarios/test_compiled_loop.py``).

Status codes (:func:`fly` returns one)
--------------------------------------
``STATUS_STEPS`` the step budget of the call was used; ``STATUS_FINISHED`` the phase logic
ended the takeoff; ``STATUS_ABORT`` a check ended it (``cs[CS_ABORT]`` says which);
``STATUS_CONTACT`` the belly or the tail boom reached the runway; ``STATUS_DISTANCE`` the stop
distance was reached; ``STATUS_WARNING``/``STATUS_NONFINITE`` MuJoCo warned / the state is
not finite; ``STATUS_PILOT`` a Python pilot is due.

Layer 6 (with :mod:`mjroll.sim`).
"""

from __future__ import annotations

import math

import numpy as np

from typing import NamedTuple

from mjroll import mjstep, units
from mjroll._jit import JIT_ENABLED, njit
from mjroll.engine import engine_fail
from mjroll.flight import flight_forces, flight_observe
from mjroll.history import record_row
from mjroll.mjstep import mj_step_call
from mjroll.layout import CHECK_LIMITS, CHECK_STATE, LOOP_FLOATS, LOOP_INTS
from mjroll.phases import (
    E_END, E_ENGINE_FAILURE, E_LIFTOFF, E_ROTATION, E_TOUCHDOWN, EVF_AIRSPEED, EVF_HEIGHT,
    EVF_TIME, KIND_CONTINUED, PL_LIFTOFF_SPEED, PS_DECISION, PS_PHASE, event_value, has_event,
    phases_finished, phases_update,
)
from mjroll.types import (
    C_HOLD, C_TORQUE, O_AIRSPEED, O_DT, O_PITCH, O_ROLL, O_ROTOR_SPEED, O_TORQUE_AVAILABLE,
    O_WHEEL_MIN, O_X, O_Y,
)
from mjroll.gear_kernel import post_step, pre_step

# ------------------------------------------------------------------ MuJoCo's mj_step and the pilot
# How MuJoCo is reached (the C mj_step at its address, or mujoco.mj_step from Python) is
# mjroll.mjstep's: the loop calls mj_step_call(li[LI_MJ_STEP], li[LI_MODEL], li[LI_DATA]) with
# the three integers of mjstep.handles(model, data).


def __getattr__(name):
    if name == "MJ_STEP_ADDRESS":   # the address the loop calls to step (mjroll.mjstep)
        return mjstep.stepper().address
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


if JIT_ENABLED:  # pragma: no cover - depends on the environment
    from llvmlite import ir
    from numba import types as _types
    from numba.extending import intrinsic

    @intrinsic
    def _call_pilot(typingctx, fn, gp, n_gp, gs, n_gs, obs, cmd, ctl):
        """Call a pilot callback ``void fn(double*, int64, double*, int64, double*, double*,
        double*)`` at an address, with the arrays' data pointers."""
        sig = _types.void(fn, gp, n_gp, gs, n_gs, obs, cmd, ctl)

        def codegen(context, builder, signature, args):
            dptr = ir.DoubleType().as_pointer()
            i64 = ir.IntType(64)
            fnty = ir.FunctionType(ir.VoidType(), [dptr, i64, dptr, i64, dptr, dptr, dptr])
            f = builder.inttoptr(args[0], fnty.as_pointer())
            # positions 1, 3, 5, 6, 7 are data addresses, 2 and 4 the lengths
            cargs = [builder.inttoptr(value, dptr) if k in (1, 3, 5, 6, 7) else value
                     for k, value in enumerate(args) if k > 0]
            builder.call(f, cargs)
            return context.get_dummy_value()

        return sig, codegen

    @njit
    def pilot_call(fn, gp, gs, obs, cmd, ctl):
        _call_pilot(fn, gp.ctypes.data, gp.shape[0], gs.ctypes.data, gs.shape[0],
                    obs.ctypes.data, cmd.ctypes.data, ctl.ctypes.data)

else:
    _PY_PILOTS: dict = {}

    def pilot_call(fn, gp, gs, obs, cmd, ctl):
        """Without numba the "address" of a pilot kernel is the id of its Python function."""
        _PY_PILOTS[int(fn)](gp, gs, obs, cmd, ctl)


def pilot_address(step):
    """The address :func:`fly` calls for a pilot's step: a ``cfunc`` address (int) when
    compiling, else the Python function itself, registered under its id."""
    if JIT_ENABLED:
        return int(step)
    _PY_PILOTS[id(step)] = step
    return id(step)


# ------------------------------------------------------------------ packed arrays
# li[LI_*] (int64): loop counters and addresses; lf[LF_*]: the clock and the start; ck[CK_*]:
# the takeoff's check limits; cs[CS_*]: the checks' state (abort code, when, three values for
# its message; the time the command exceeded the available torque; the largest centreline
# offset; the peak tyre loads of a rejected takeoff's landing impact). Declared in
# mjroll.layout (LOOP_INTS, LOOP_FLOATS, CHECK_LIMITS, CHECK_STATE).
globals().update(LOOP_INTS.constants())
globals().update(LOOP_FLOATS.constants())
globals().update(CHECK_LIMITS.constants())
globals().update(CHECK_STATE.constants())
LANDING_WINDOW = 1.0
"""[s] after the touchdown of a rejected takeoff, the tyre loads count as the landing's (the
impact and the struts' first stroke; the braking that follows is not a landing load)."""
ABORTS = (None, "failure_on_runway", "early_liftoff", "late_liftoff", "no_liftoff",
          "low_rotor_speed", "attitude_limit", "left_runway", "runway_overrun", "below_15ft")
"""Outcomes of the takeoff's own checks, by their code in ``cs[CS_ABORT]``."""
_ABORT_CONSTS = ("A_NONE", "A_FAILURE_ON_RUNWAY", "A_EARLY", "A_LATE", "A_NO_LIFTOFF",
                 "A_LOW_NR", "A_ATTITUDE", "A_LEFT_RUNWAY", "A_OVERRUN", "A_BELOW_FLOOR")
globals().update({c: k for k, c in enumerate(_ABORT_CONSTS)})

STATUSES = ("steps", "finished", "abort", "contact", "distance", "warning", "nonfinite",
            "pilot")
"""What :func:`fly` returns, by code (``STATUS_STEPS`` ...; the module docstring)."""
globals().update({f"STATUS_{name.upper()}": k for k, name in enumerate(STATUSES)})


class RunState(NamedTuple):
    """Everything :func:`fly` reads and writes, by name: built once per run
    (:meth:`mjroll.procedures.Takeoff.fly_setup`) and passed to every call. numba takes it as one
    argument; a snapshot copies the fields named in :data:`CARRIED`.

    The tuple fields are argument packs of the kernels the loop calls: ``mj`` is ``(qpos,
    qvel, geom_xpos, geom_xmat, warning_number)``; ``pre`` the arguments of
    :func:`mjroll.gear_kernel.pre_step`; ``post_rest`` those of :func:`mjroll.gear_kernel.post_step`
    after the warning counters; ``forces`` those of :func:`mjroll.flight.flight_forces`;
    ``observe_rest`` those of :func:`mjroll.flight.flight_observe` after ``(obs, t, x0, y0)``;
    ``rec_ground`` and ``rec_flight`` those of :func:`mjroll.history.record_ground` after
    ``tow_force`` and of :func:`mjroll.history.record_flight` after ``qvel``. The array fields
    after them are the same arrays by name (the ones a step carries to the next)."""

    li: object              # LOOP_INTS
    lf: object              # LOOP_FLOATS
    mj: tuple
    pre: tuple
    post_rest: tuple
    forces: tuple
    observe_rest: tuple
    rec_ground: tuple
    rec_flight: tuple
    plan: object            # mjroll.layout.PLAN
    ps: object              # mjroll.layout.PHASE_STATE
    cmd: object             # mjroll.layout.COMMAND
    obs: object             # mjroll.layout.OBSERVATION
    ctl: object             # mjroll.layout.CONTROLS
    ck: object              # CHECK_LIMITS
    cs: object              # CHECK_STATE
    gp: object              # the compiled pilot's parameters (zeros(1): a Python pilot)
    gs: object              # its state
    hist: object            # (rows, row width) history buffer (mjroll.layout.history_layout)
    hist_phase: object      # (rows,) phase codes
    hist_qpos: object       # (rows, nq) MuJoCo qpos
    crash: object           # geom ids of the airframe's crash capsules
    crash_size: object      # their geom_size rows
    sensordata: object      # MuJoCo's sensordata (the touch sensors' tyre loads)
    touch_adr: object       # sensordata addresses of the touch sensors
    landing_peak: object    # (n,) peak tyre loads of a rejected takeoff's landing impact [N]
    # carried in the argument packs above, named here for the snapshots
    fs: object              # mjroll.layout.FLIGHT_STATE
    es: object              # mjroll.layout.ENGINE_STATE
    fm_state: object        # mjroll.layout.FORCE_STATE
    fm_controls: object     # mjroll.layout.FORCE_CONTROLS
    fm_scratch: object
    fm_out: object          # mjroll.layout.FORCE_OUT
    brake_command: object
    brake_deflection: object
    peak_tire_loads: object
    peak_strut_strokes: object
    force_body: object
    moment_body: object


CARRIED = ("ps", "cmd", "obs", "ctl", "fs", "es", "fm_state", "fm_controls", "fm_scratch",
           "fm_out", "brake_command", "brake_deflection", "peak_tire_loads",
           "peak_strut_strokes", "force_body", "moment_body", "cs", "landing_peak", "li", "lf",
           "gs")
"""The fields of a :class:`RunState` that a step carries to the next (with MuJoCo's
``mjData``): what :meth:`mjroll.sim.Simulation.snapshot` copies and ``restore`` writes back."""


@njit
def _abort(cs, code, t, v1, v2, v3):
    cs[CS_ABORT] = code
    cs[CS_ABORT_TIME] = t
    cs[CS_V1] = v1
    cs[CS_V2] = v2
    cs[CS_V3] = v3


@njit
def checks(ck, cs, plan, ps, obs, cmd, t, lifted_before, failed_now, sensordata, touch,
           landing_peak):
    """The takeoff's own outcomes after a step (as ``Takeoff`` had them): a later check on the
    same step replaces an earlier one."""
    lifted = has_event(ps, E_LIFTOFF)
    if failed_now and ck[CK_KIND] == KIND_CONTINUED and not lifted:
        _abort(cs, A_FAILURE_ON_RUNWAY, t, obs[O_X], obs[O_AIRSPEED], t)
    if not lifted_before and lifted:
        v = event_value(ps, E_LIFTOFF, EVF_AIRSPEED)
        v_lo = plan[PL_LIFTOFF_SPEED]
        if v < v_lo - ck[CK_LIFTOFF_TOL]:
            _abort(cs, A_EARLY, t, v, obs[O_X], 0.0)
        elif v > v_lo + ck[CK_LIFTOFF_TOL]:
            _abort(cs, A_LATE, t, v, 0.0, 0.0)
    if (has_event(ps, E_ROTATION) and not lifted_before and not lifted
            and ps[PS_DECISION] != 2.0
            and t > event_value(ps, E_ROTATION, EVF_TIME) + ck[CK_NO_LIFTOFF_TIME]):
        _abort(cs, A_NO_LIFTOFF, t, 0.0, 0.0, 0.0)
    if cmd[C_TORQUE] > obs[O_TORQUE_AVAILABLE] + ck[CK_OVER_TORQUE_TOL]:
        cs[CS_OVER_COMMAND_TIME] += obs[O_DT]
    if obs[O_ROTOR_SPEED] < ck[CK_MIN_NR]:
        _abort(cs, A_LOW_NR, t, obs[O_ROTOR_SPEED], t, 0.0)
    if abs(obs[O_PITCH]) > ck[CK_MAX_PITCH] or abs(obs[O_ROLL]) > ck[CK_MAX_ROLL]:
        _abort(cs, A_ATTITUDE, t, t, obs[O_PITCH], obs[O_ROLL])
    offset = abs(obs[O_Y])
    if offset > cs[CS_MAX_OFFSET]:
        cs[CS_MAX_OFFSET] = offset
    if (ck[CK_EARLY_STOP] != 0.0 and ps[PS_DECISION] == 1.0
            and event_value(ps, E_ENGINE_FAILURE, EVF_HEIGHT) > ck[CK_FLOOR]
            and obs[O_WHEEL_MIN] < ck[CK_FLOOR]):
        # a continued takeoff below the FAR 29.59 floor cannot succeed any more: an analysis
        # that only needs to know that stops it here (marked as such)
        _abort(cs, A_BELOW_FLOOR, t, obs[O_WHEEL_MIN], obs[O_X], 0.0)
    if has_event(ps, E_TOUCHDOWN) and t <= event_value(ps, E_TOUCHDOWN, EVF_TIME) + LANDING_WINDOW:
        for k in range(touch.shape[0]):
            load = sensordata[touch[k]]
            if load > landing_peak[k]:
                landing_peak[k] = load
    ended = has_event(ps, E_END)
    if offset > ck[CK_HALF_WIDTH] and not ended:
        _abort(cs, A_LEFT_RUNWAY, t, obs[O_X], offset, 0.0)
    if obs[O_X] > ck[CK_RUNWAY_LENGTH] and not ended:
        _abort(cs, A_OVERRUN, t, 0.0, 0.0, 0.0)


@njit
def airframe_contact(geom_xpos, geom_xmat, crash, crash_size):
    """Index in ``crash`` of the first airframe capsule (belly, tail boom) whose lowest point
    is below the runway plane (z = 0, the runway frame), else -1."""
    for j in range(crash.shape[0]):
        g = crash[j]
        half = crash_size[j, 1] * abs(geom_xmat[g, 8])
        if geom_xpos[g, 2] - half - crash_size[j, 0] < 0.0:
            return j
    return -1


@njit
def fly(n_max, rs):
    """Fly up to ``n_max`` physics steps of the run state ``rs`` (a :class:`RunState`);
    returns a ``STATUS_*`` code (module docstring)."""
    li, lf, plan, ps, cmd, obs, ctl = rs.li, rs.lf, rs.plan, rs.ps, rs.cmd, rs.obs, rs.ctl
    ck, cs, gp, gs = rs.ck, rs.cs, rs.gp, rs.gs
    hist, hist_phase, hist_qpos = rs.hist, rs.hist_phase, rs.hist_qpos
    qpos, qvel, geom_xpos, geom_xmat, warning_number = rs.mj
    es = rs.es
    every = li[LI_EVERY]
    pilot_every = li[LI_PILOT_EVERY]
    dt = lf[LF_DT]
    x0, y0, t0 = lf[LF_X0], lf[LF_Y0], lf[LF_T0]
    rq = li[LI_RQ]
    sensordata, touch = rs.sensordata, rs.touch_adr
    for _ in range(n_max):
        if li[LI_PILOT_COUNT] % pilot_every == 0 and cmd[C_HOLD] == 0.0:
            if li[LI_EXTERNAL] != 0:
                if li[LI_PILOT_PENDING] == 0:
                    li[LI_PILOT_PENDING] = 1
                    return STATUS_PILOT
                li[LI_PILOT_PENDING] = 0      # the Python pilot has acted
            else:
                pilot_call(li[LI_PILOT], gp, gs, obs, cmd, ctl)
        li[LI_PILOT_COUNT] += 1
        flight_forces(*rs.forces)
        pre_step(*rs.pre)
        mj_step_call(li[LI_MJ_STEP], li[LI_MODEL], li[LI_DATA])
        lf[LF_TIME] += dt
        code, total = post_step(warning_number, li[LI_WARN_TOTAL], *rs.post_rest)
        if code != 0:
            li[LI_WARN_TOTAL] = total
            return STATUS_WARNING if code == 1 else STATUS_NONFINITE
        li[LI_STEP] += 1
        t = lf[LF_TIME] - t0
        flight_observe(obs, t, x0, y0, *rs.observe_rest)
        lifted = has_event(ps, E_LIFTOFF)
        failed_now = phases_update(plan, ps, obs, cmd)
        if failed_now:
            engine_fail(es, 0)
        checks(ck, cs, plan, ps, obs, cmd, t, lifted, failed_now, sensordata, touch,
               rs.landing_peak)
        if li[LI_STEP] % every == 0:
            n = li[LI_REC_N]
            if n < hist.shape[0]:
                record_row(hist[n], t, qpos, qvel, 0.0, rs.rec_ground, rs.rec_flight)
                hist_phase[n] = ps[PS_PHASE]
                for j in range(qpos.shape[0]):
                    hist_qpos[n, j] = qpos[j]
                li[LI_REC_N] = n + 1
        j = airframe_contact(geom_xpos, geom_xmat, rs.crash, rs.crash_size)
        if j >= 0:
            li[LI_CONTACT_GEOM] = j
            return STATUS_CONTACT
        if qpos[rq] - x0 >= lf[LF_MAX_DISTANCE]:
            return STATUS_DISTANCE
        if cs[CS_ABORT] != 0.0:
            return STATUS_ABORT
        if phases_finished(plan, ps, t):
            return STATUS_FINISHED
    return STATUS_STEPS


def abort_message(cs, plan, ck) -> tuple[str, str]:
    """``(outcome, reason)`` of an abort recorded in the checks' state."""
    code = int(cs[CS_ABORT])
    name = ABORTS[code]
    t, v1, v2, v3 = (float(cs[i]) for i in (CS_ABORT_TIME, CS_V1, CS_V2, CS_V3))
    FT, KT, DEG = units.FT, units.KT, units.DEG
    if code == A_FAILURE_ON_RUNWAY:
        text = (f"the engine failed on the runway at {v1 / FT:.0f} ft, {v2 / KT:.1f} kt "
                f"(t = {v3:.2f} s), before liftoff: a continued takeoff cannot be flown from "
                f"there (a rejected takeoff is the procedure)")
    elif code == A_EARLY:
        text = (f"the aircraft lifted off at {v1 / KT:.1f} kt, {v2 / FT:.0f} ft, before V_LO "
                f"{plan.liftoff_speed / KT:.1f} kt (more than {ck[CK_LIFTOFF_TOL] / KT:g} kt "
                f"early)")
    elif code == A_LATE:
        text = (f"the aircraft lifted off only at {v1 / KT:.1f} kt, more than "
                f"{ck[CK_LIFTOFF_TOL] / KT:g} kt above V_LO {plan.liftoff_speed / KT:.1f} kt")
    elif code == A_NO_LIFTOFF:
        text = (f"the aircraft did not lift off within {ck[CK_NO_LIFTOFF_TIME]:g} s of "
                f"reaching V_LO {plan.liftoff_speed / KT:.1f} kt with "
                f"{100 * plan.takeoff_torque:.1f} % torque")
    elif code == A_LOW_NR:
        text = (f"rotor speed {100 * v1:.1f} % at t = {v2:.2f} s, below "
                f"{100 * ck[CK_MIN_NR]:.0f} %")
    elif code == A_ATTITUDE:
        text = (f"attitude limit at t = {v1:.2f} s (pitch {v2 / DEG:.1f} deg, roll "
                f"{v3 / DEG:.1f} deg)")
    elif code == A_LEFT_RUNWAY:
        text = (f"the aircraft left the runway sideways at {v1 / FT:.0f} ft (offset "
                f"{v2 / FT:.0f} ft, the runway is {2 * ck[CK_HALF_WIDTH] / FT:.0f} ft wide)")
    elif code == A_BELOW_FLOOR:
        text = (f"the path went below the FAR 29.59 15-ft floor after the engine failure "
                f"({v1 / FT:.1f} ft at {v2 / FT:.0f} ft, t = {t:.2f} s); the run was stopped "
                f"there: it cannot succeed")
    else:
        text = (f"the takeoff needs more than the {ck[CK_RUNWAY_LENGTH] / FT:.0f} ft of runway "
                f"available")
    return name, text


__all__ = ["fly", "checks", "airframe_contact", "abort_message", "ABORTS", "RunState",
           "CARRIED", "MJ_STEP_ADDRESS", "pilot_address", "np"]
