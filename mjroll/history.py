"""The history row's one writer: the channels of :func:`mjroll.layout.history_layout`.

:func:`record_ground` writes the channels every procedure has (position, speeds, attitude,
rates, wheels, tyres, struts, tow force), :func:`record_flight` those of a flying aircraft
(airspeed, controls, torque gauge, rotor outputs, rotor speed; NaN otherwise), and
:func:`record_row` both. They are numba kernels: the compiled takeoff loop
(:func:`mjroll.loop.fly`) calls them inside, and :class:`mjroll.sim.Recorder` calls the same
functions' plain-Python bodies (the first row of every run, the rows of the procedures that
the compiled loop does not fly), so a history never mixes two writers.

Every formula is the one the rest of mjroll uses: the attitude
(:func:`mjroll.frames.euler_angles`), the wheel height (:func:`mjroll.gear_kernel.wheel_height`),
the strut stroke (:func:`mjroll.gear_kernel.strut_stroke`), the torque gauge
(:func:`mjroll.engine.torque_gauge`).
"""

from __future__ import annotations

import math

from mjroll._jit import njit
from mjroll.engine import torque_gauge
from mjroll.flight import FS_NR
from mjroll.forces import (
    OUT_DOWNLOAD, OUT_MAIN_A1, OUT_MAIN_B1, OUT_MAIN_KG, OUT_MAIN_POWER, OUT_MAIN_THRUST,
    OUT_MAIN_VI, OUT_TAIL_POWER,
)
from mjroll.frames import euler_angles
from mjroll.layout import HISTORY, WHEEL_CHANNELS, history_layout
from mjroll.types import K_COLLECTIVE, K_LATERAL, K_LONGITUDINAL, K_PEDAL
from mjroll.gear_kernel import strut_stroke, wheel_height

globals().update(HISTORY.constants())
# record_ground writes the per-wheel block in this order (mjroll.layout.WHEEL_CHANNELS)
assert tuple(c[0] for c in WHEEL_CHANNELS) == ("wheel_height", "tire_load", "strut_stroke")


def history_channels(wheels) -> tuple:
    """History channels of a vehicle with the wheels named ``wheels``: (SI name, output
    column, factor that divides the SI value, format). Columns carry the unit suffix of the
    value written (derived from :func:`mjroll.layout.history_layout`)."""
    return tuple((f.name, f.meta["column"], f.meta["factor"], f.meta["format"])
                 for f in history_layout(wheels).fields)


def history_names(wheels) -> tuple:
    """The channel names of the history row of a vehicle with the wheels ``wheels``."""
    return history_layout(wheels).names


@njit
def record_ground(row, t, qpos, qvel, tow_force, rq, rv, sensordata, site_xpos, wheel_site,
                  radii, touch, arm_qpos, strut_top, strut_bottom, strut_extended):
    """The channels every procedure has, from MuJoCo's state: the fuselage's free joint
    (position and quaternion at ``qpos[rq:rq + 7]``, world velocity and body rates at
    ``qvel[rv:rv + 6]``), the wheel sites, the touch sensors and the trailing arms."""
    row[H_TIME] = t
    row[H_X] = qpos[rq]
    row[H_Y] = qpos[rq + 1]
    row[H_CG_HEIGHT] = qpos[rq + 2]
    row[H_GROUND_SPEED] = math.hypot(qvel[rv], qvel[rv + 1])
    row[H_CLIMB_RATE] = qvel[rv + 2]
    roll, pitch, yaw = euler_angles(qpos, rq + 3)
    row[H_ROLL] = roll
    row[H_PITCH] = pitch
    row[H_YAW] = yaw
    # aerospace rates: the y-left, z-up body rates have the opposite sign of q and r
    row[H_ROLL_RATE] = qvel[rv + 3]
    row[H_PITCH_RATE] = -qvel[rv + 4]
    row[H_YAW_RATE] = -qvel[rv + 5]
    n = wheel_site.shape[0]
    for k in range(n):   # the per-wheel block (mjroll.layout.WHEEL_CHANNELS, in its order)
        row[H_WHEELS + k] = wheel_height(site_xpos, wheel_site[k], radii[k])
        row[H_WHEELS + n + k] = sensordata[touch[k]]
        row[H_WHEELS + 2 * n + k] = strut_stroke(qpos[arm_qpos[k]], strut_top[k],
                                                 strut_bottom[k], strut_extended[k])
    row[H_TOW_FORCE] = tow_force


@njit
def record_flight(row, qvel, rv, ctl, out, ep, es, fs, wind):
    """The channels of a flying aircraft: true airspeed (the free joint's world velocity at
    ``qvel[rv:rv + 3]`` less the wind), controls, the torque gauge, the force model's rotor
    outputs and the rotor speed."""
    nr = fs[FS_NR]
    ax, ay, az = qvel[rv] - wind[0], qvel[rv + 1] - wind[1], qvel[rv + 2] - wind[2]
    row[H_TAS] = math.sqrt(ax ** 2 + ay ** 2 + az ** 2)
    row[H_COLLECTIVE] = ctl[K_COLLECTIVE]
    row[H_LONGITUDINAL_CYCLIC] = ctl[K_LONGITUDINAL]
    row[H_LATERAL_CYCLIC] = ctl[K_LATERAL]
    row[H_PEDAL] = ctl[K_PEDAL]
    torque, available = torque_gauge(ep, es, nr)
    row[H_TORQUE] = torque
    row[H_TORQUE_AVAILABLE] = available
    row[H_MAIN_ROTOR_THRUST] = out[OUT_MAIN_THRUST]
    row[H_MAIN_ROTOR_POWER] = out[OUT_MAIN_POWER]
    row[H_TAIL_ROTOR_POWER] = out[OUT_TAIL_POWER]
    row[H_GROUND_EFFECT_FACTOR] = out[OUT_MAIN_KG]
    row[H_INDUCED_VELOCITY] = out[OUT_MAIN_VI]
    row[H_DOWNLOAD] = out[OUT_DOWNLOAD]
    row[H_FLAPPING_A1] = out[OUT_MAIN_A1]
    row[H_FLAPPING_B1] = out[OUT_MAIN_B1]
    row[H_ROTOR_SPEED] = nr


@njit
def record_row(row, t, qpos, qvel, tow_force, ground, flight):
    """One history row of a flying run: :func:`record_ground` with the arguments ``ground``
    after ``tow_force``, then :func:`record_flight` with ``flight`` after ``qvel``."""
    record_ground(row, t, qpos, qvel, tow_force, *ground)
    record_flight(row, qvel, *flight)


__all__ = ["history_channels", "history_names", "record_ground", "record_flight", "record_row"]
