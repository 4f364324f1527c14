"""The paper pilot: four cross-linked PID channels with a McRuer-Krendel biodynamic filter.

Structure after [PAPER] section III (shared/reference/roll_on_takeoff_paper.md):

- **Collective** (vertical channel): PID tracking the commanded torque (P_GR, P_TO, P_OEI)
  with a hand-rate limit, which keeps the overshoot small. On the runway before V_LO the pilot
  keeps the wheels on the ground: when the weight on the wheels falls to a minimum (a light
  aircraft at P_GR), that error takes over the collective, as a pilot lowers it when the
  aircraft gets light. A drooping rotor lowers it too, and below the rotor-speed warning
  (``collective.rotor_speed_warning``) the hand moves faster (rotor-speed management after a
  recognised failure: down to hold Nr, back up with the torque loop as it recovers).
- **Longitudinal**: on the runway the stick tilts the rotor disc forward, tracking V_LO
  (``ground_technique: track_v_lo``, the paper's: a PI on the speed error sets the tilt, the
  stick rising with the speed against the tip-back and easing as V_LO nears), or at a fixed
  tilt (``fixed_tilt``); the ground acceleration then comes from the aircraft's thrust, drag,
  friction, weight, wind and slope. Airborne: PI on the forward airspeed -> desired pitch
  attitude; inner loop on pitch attitude and pitch rate (against over-tipping) ->
  longitudinal cyclic. The speed reference moves toward the target (TOSS + the procedure's
  margin after a failure below TOSS) at a limited acceleration (brisk in the one-engine
  recovery); a disturbance-compensation term feeds back the error between the reference and
  the measured acceleration (head/tail wind, runway slope); after the failure a
  rate-of-descent feedback pulls the nose up when the sink rate exceeds a limit, which keeps
  the recovery dive moderate.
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
  from the phase logic ([PAPER] IV); the feedback gains outside the PIDs times
  ``gain_scale``.

The law is written once, as numba kernels on packed arrays (:mod:`controllers.paper_kernel`,
on the blocks of :mod:`controllers.blocks`): the compiled loop calls them compiled, and
:class:`PaperPilot`'s ``reset``/``step`` call their plain-Python bodies. The gains live in the
vehicle's folder (``assets/apache/paper_pilot.yaml``, commented). The pilot imports only
``mjroll.types``, ``mjroll.units`` and ``mjroll._jit`` (plus its own modules), as a plug-in
should.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from mjroll.types import (
    C_PHASE, CMD_FIELDS, N_CMD, N_CONTROLS, N_OBS, OBS_FIELDS, PHASE_CODES, Command, Controls,
    Observation, PilotKernel, controls_from_array, controls_to_array,
)

from .gains import load_gains

__all__ = ["PaperPilot"]


@functools.cache
def _law():
    """``(paper_kernel, reset, step)``: the law's module and the plain-Python bodies of its
    two kernels, imported when a pilot is first built (so that :meth:`PaperPilot.check`, and
    ``mjroll validate`` with it, need not import numba)."""
    from mjroll._jit import py_func

    from . import paper_kernel

    return paper_kernel, py_func(paper_kernel.paper_reset), py_func(paper_kernel.paper_step)


_OBS_SLOTS = tuple(enumerate(OBS_FIELDS))
_CMD_SLOTS = tuple((i, name) for i, name in enumerate(CMD_FIELDS) if i != C_PHASE)


class PaperPilot:
    """The paper pilot (see the module docstring).

    The law is :mod:`controllers.paper_kernel`'s, written once: :meth:`kernel` hands its
    compiled callbacks to the compiled loop, and :meth:`reset`/:meth:`step` (the Python
    pilot: the loop's generic path) run the plain-Python bodies of the same functions
    (numba's ``py_func``) on the same arrays.

    Parameters
    ----------
    dt : float
        Pilot time step [s].
    gain_scale : float
        Global multiplier on every PID gain (the paper's Table 1: 0.9, 1.0, 1.1).
    gains_file : path
        Gains YAML (every key of :data:`controllers.gains.GAIN_KEYS`): the vehicle's
        (``assets/<vehicle>/paper_pilot.yaml``) or the scenario's ``pilot.gains_file``.

    Attributes
    ----------
    gains : dict
        The gains read from ``gains_file`` (SI).
    params, state : numpy.ndarray
        The packed gains and the pilot's state (:mod:`controllers.paper_kernel`'s layouts).
    """

    def __init__(self, dt: float, gain_scale: float = 1.0, gains_file=None):
        self.gains = self.check(dt, gain_scale, gains_file)
        self.dt = float(dt)
        self.gain_scale = float(gain_scale)
        kernel, self._reset, self._step = _law()
        self.params, self.state = kernel.build(self.gains, self.dt, self.gain_scale)
        self._obs, self._cmd, self._ctl = np.zeros(N_OBS), np.zeros(N_CMD), np.zeros(N_CONTROLS)

    @classmethod
    def check(cls, dt: float, gain_scale: float = 1.0, gains_file=None) -> dict:
        """What building this pilot would refuse, without building it (no kernels, no numba:
        ``mjroll validate`` calls it through :func:`mjroll.runnable.check_runnable`): the
        gains file (:func:`controllers.gains.load_gains`, whose checks make every file it
        loads buildable), a time step and a gain scale that are finite and positive. Returns
        the gains (SI); raises ValueError or :class:`controllers.gains.PilotGainsError`."""
        for name, value in (("dt", dt), ("gain_scale", gain_scale)):
            if isinstance(value, bool) or not (math.isfinite(float(value)) and float(value) > 0):
                raise ValueError(f"{name} = {value!r}: allowed: a finite number > 0")
        return load_gains(gains_file)

    # ------------------------------------------------------------------ interface
    def kernel(self) -> PilotKernel:
        """This pilot compiled: the law's C callbacks on this pilot's arrays, for the
        compiled loop (:mod:`mjroll.loop`)."""
        kernel = _law()[0]
        return PilotKernel(reset=kernel.paper_reset, step=kernel.callbacks()[1],
                           params=self.params, state=self.state)

    def reset(self, obs: Observation, command: Command, controls: Controls) -> None:
        """Start from the current state and controls (bumpless)."""
        self._pack(obs, command, controls)
        self._reset(self.params, self.state, self._obs, self._cmd, self._ctl)
        controls_from_array(self._ctl, controls)

    def step(self, obs: Observation, command: Command, controls: Controls) -> None:
        """Update the four controls (and the brake) for the next step."""
        self._pack(obs, command, controls)
        self._step(self.params, self.state, self._obs, self._cmd, self._ctl)
        controls_from_array(self._ctl, controls)

    def _pack(self, obs: Observation, command: Command, controls: Controls) -> None:
        o, c = self._obs, self._cmd
        for i, name in _OBS_SLOTS:
            o[i] = getattr(obs, name)
        for i, name in _CMD_SLOTS:
            c[i] = getattr(command, name)
        c[C_PHASE] = PHASE_CODES.index(command.phase)
        controls_to_array(controls, self._ctl)
