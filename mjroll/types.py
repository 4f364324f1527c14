"""Types shared by the simulation and the pilots: what a pilot sees and what it sets.

A pilot (``controllers.paper_pilot:PaperPilot`` or a user's own) is any object with the
:class:`Pilot` methods. The simulation owns one :class:`Observation`, one :class:`Command` and
one :class:`Controls` and updates them in place every step (no per-step allocation); the pilot
reads the first two and writes the third.

All fields are SI (m, m/s, rad, rad/s, s) and fractions (torque: 1.0 = 100 % of the
aircraft's torque scale, 2828 shp for the AH-64A). Angles are aerospace Euler angles (roll
right wing down, pitch nose up, yaw nose right > 0); rates are the Euler-sense body rates
(roll, pitch, yaw rate with the same signs).
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Protocol

__all__ = ["Observation", "Command", "Controls", "PilotKernel", "Pilot", "OBS_FIELDS",
           "CMD_FIELDS", "CONTROL_FIELDS", "PHASE_CODES", "PH_GROUND_ROLL", "PH_AEO_CLIMB",
           "PH_OEI", "PH_REJECT", "obs_to_dataclass", "command_to_dataclass",
           "controls_to_array", "controls_from_array"]


@dataclass(slots=True)
class Observation:
    """Aircraft state as the pilot perceives it (updated in place each step)."""

    time: float = 0.0               # [s] since the start of the procedure
    dt: float = 0.0                 # [s] simulation time step
    x: float = 0.0                  # [m] distance along the runway from the start
    y: float = 0.0                  # [m] offset from the centreline, + left
    tas: float = 0.0                # [m/s] true airspeed (magnitude of the air-relative velocity)
    airspeed: float = 0.0           # [m/s] forward true airspeed: the air-relative velocity along
    #                                 the body x axis (what an airspeed indicator reads; < 0 in a
    #                                 tailwind at rest)
    ground_speed: float = 0.0       # [m/s] along the runway
    climb_rate: float = 0.0         # [m/s]
    longitudinal_accel: float = 0.0  # [m/s^2] along the runway (filtered finite difference)
    roll: float = 0.0               # [rad]
    pitch: float = 0.0              # [rad]
    yaw: float = 0.0                # [rad] heading from the runway axis, + nose right
    roll_rate: float = 0.0          # [rad/s]
    pitch_rate: float = 0.0         # [rad/s]
    yaw_rate: float = 0.0           # [rad/s]
    lateral_speed: float = 0.0      # [m/s] + to the right (toward -y)
    wheel_height_main: float = 0.0  # [m] lowest wheel of role main (the vehicle's wheels list)
    wheel_height_tail: float = 0.0  # [m] lowest of the other wheels (tail or nose)
    wheel_height_min: float = 0.0   # [m] lowest of all wheels
    on_ground: bool = True          # some tyre carries load
    disc_tilt: float = 0.0          # [rad] forward tilt of the main rotor's tip-path plane from
    #                                 the runway's vertical (the thrust line; the pilot sees the
    #                                 disc against the horizon)
    weight_on_wheels: float = 1.0   # [-] sum of the tyre loads over the weight (the pilot feels it
    #                                 through the seat and sees the struts extend)
    torque: float = 0.0             # [-] delivered torque, fraction of 100 %
    torque_available: float = 0.0   # [-]
    rotor_speed: float = 1.0        # [-] fraction of 100 % Nr


@dataclass(slots=True)
class Command:
    """What the procedure asks of the pilot now (set by the phase logic)."""

    phase: str = "ground_roll"
    torque: float = 0.5             # [-] torque reference
    speed: float = 0.0              # [m/s] true-airspeed reference
    speed_rate: float = 0.0         # [m/s^2] largest acceleration toward the speed reference (0: none)
    schedule: float = 0.0           # [-] wheel-height fraction from liftoff (0) to the CDP (1)
    oei: bool = False               # the pilot flies the one-engine procedure
    hold: bool = False              # the pilot has not yet recognised an engine failure: the
    #                                 controls stay where they are (the procedure does not call
    #                                 the pilot while this is True)
    liftoff_speed: float = 0.0      # [m/s]
    toss: float = 0.0               # [m/s]


@dataclass(slots=True)
class Controls:
    """Blade-pitch controls [rad] (see mjroll.forces for the signs) and the wheel brakes."""

    collective: float = 0.0         # main rotor, 0.75 R
    longitudinal: float = 0.0       # B1, > 0 disc forward (stick forward)
    lateral: float = 0.0            # A1, > 0 disc to starboard (stick right)
    pedal: float = 0.0              # tail rotor, 0.75 R, > 0 nose left
    brake: float = 0.0              # [-] main-wheel brakes, 0 off to 1 full (anti-skid limited)


@dataclass
class PilotKernel:
    """The compiled form of a pilot, for the compiled loop (:mod:`mjroll.loop`).

    ``reset`` and ``step`` take ``(params, state, obs, cmd, ctl)`` (float arrays; the packed
    layouts below). ``step`` is the address of a C callback with the signature
    :data:`mjroll._jit.PILOT_SIGNATURE` when numba compiles, else a Python function;
    ``reset`` is called from Python once, before the first step.
    """

    reset: object
    step: object
    params: object
    state: object


class Pilot(Protocol):
    """The interface a pilot plug-in implements."""

    def reset(self, observation: Observation, command: Command, controls: Controls) -> None:
        """Start from the current state; ``controls`` holds the initial (trim) controls."""

    def step(self, observation: Observation, command: Command, controls: Controls) -> None:
        """Update ``controls`` in place for the next step."""

    # Optional: ``kernel() -> PilotKernel``, the same law compiled; without it the compiled
    # loop calls ``step`` from Python whenever the pilot is due (the generic path).


# ------------------------------------------------------------------ array layouts
# The compiled simulation loop (mjroll.loop) keeps the observation, the command and the
# controls in float arrays declared in mjroll.layout (OBSERVATION, COMMAND, CONTROLS); a
# compiled pilot (a kernel, e.g. controllers.paper_kernel) reads and writes them by the
# constants below (O_*, C_*, K_*, N_*), which are derived from those declarations. The
# dataclasses above are what a Python pilot sees: the loop copies between the two
# (obs_to_dataclass, ...).
from mjroll.layout import COMMAND, CONTROLS, OBSERVATION  # noqa: E402

globals().update(OBSERVATION.constants())
globals().update(COMMAND.constants())
globals().update(CONTROLS.constants())

OBS_FIELDS = OBSERVATION.names
"""Observation fields, in the order of the observation array (``on_ground`` as 0.0/1.0)."""
CMD_FIELDS = COMMAND.names
CONTROL_FIELDS = CONTROLS.names

PHASE_CODES = ("ground_roll", "aeo_climb", "oei", "reject")
"""Command phases by code (``cmd[C_PHASE]``)."""
PH_GROUND_ROLL, PH_AEO_CLIMB, PH_OEI, PH_REJECT = (PHASE_CODES.index(p) for p in PHASE_CODES)


# the dataclasses and the arrays have the same fields in the same order (one declaration)
assert tuple(f.name for f in fields(Observation)) == OBS_FIELDS
assert tuple(f.name for f in fields(Command)) == CMD_FIELDS
assert tuple(f.name for f in fields(Controls)) == CONTROL_FIELDS
_OBS_ITEMS = tuple(enumerate(OBS_FIELDS))
_CMD_FLOATS = tuple((COMMAND.offset(n), n) for n in CMD_FIELDS
                    if n not in ("phase", "oei", "hold"))
_CONTROL_ITEMS = tuple((CONTROLS.offset(n), n) for n in CONTROL_FIELDS)


def obs_to_dataclass(arr, obs: Observation) -> None:
    """Copy an observation array into an :class:`Observation` (for a Python pilot)."""
    for i, name in _OBS_ITEMS:
        setattr(obs, name, float(arr[i]))
    obs.on_ground = bool(arr[O_ON_GROUND] > 0.5)


def command_to_dataclass(arr, cmd: Command) -> None:
    """Copy a command array into a :class:`Command`."""
    cmd.phase = PHASE_CODES[int(arr[C_PHASE])]
    for i, name in _CMD_FLOATS:
        setattr(cmd, name, float(arr[i]))
    cmd.oei, cmd.hold = bool(arr[C_OEI] > 0.5), bool(arr[C_HOLD] > 0.5)


def controls_to_array(controls: Controls, arr) -> None:
    """Copy :class:`Controls` into a controls array."""
    for i, name in _CONTROL_ITEMS:
        arr[i] = getattr(controls, name)


def controls_from_array(arr, controls: Controls) -> None:
    """Copy a controls array into :class:`Controls`."""
    for i, name in _CONTROL_ITEMS:
        setattr(controls, name, float(arr[i]))
