"""The gear kernels: struts, brakes, rolling resistance and the step checks, compiled.

Scalar numba kernels over the packed gear arrays that :class:`mjroll.vehicle.Vehicle` builds
from its MJCF and gear data (declared in :mod:`mjroll.layout`: ``STRUT_PARAMS``,
``GEAR_INDEX``, ``GEAR_GEOMETRY``, ``GEAR_PARAMS``), plus the one wheel-height and
strut-stroke formulas of mjroll and :class:`VehicleKernels`, what the compiled loop
(:mod:`mjroll.loop`) needs of a vehicle by name. Every kernel loops over the wheels it is
given (``k in range(n)``).

Gear: each step, before ``mj_step``, one compiled kernel (:func:`pre_step`) turns the gear
laws of :mod:`mjroll.gear` into MuJoCo parameters, from ``qpos``/``qvel`` directly:

* Shock struts act on the trailing-arm hinges. From the arm angle theta the kernel computes
  the strut length L(theta) between its two sites and its derivatives (exact, closed form),
  the stroke ``s = L_extended - L`` and rate ``s_dot = -L' theta_dot``. The polytropic gas
  spring enters as the hinge's tangent stiffness at the current angle (``jnt_stiffness =
  K L'^2 - F L''`` with ``qpos_spring`` such that the torque is ``F L'`` here), so MuJoCo
  evaluates it at every RK4 stage to first order in the step; the quadratic orifice as the
  hinge's ``dof_dampingpoly[0] = c |L'|^3`` (compression or rebound coefficient by the sign
  of ``s_dot``), which MuJoCo's Euler and implicitfast integrators treat implicitly; the seal
  friction as the hinge's friction loss ``F_seal |L'|``; past the orifice's relief force the
  orifice becomes the linear damper through that force (its secant). The strut tendons only
  carry the stroke limits (their length range). Why this and not an actuator force held
  over the step (benchmarks/strut_mechanism.py, 10-ft/s drop against a 0.125-ms run): at
  4 ms the hinge law is within 0.5 % (RK4) and 3.3 % (Euler) of the peak loads and strokes,
  the held force 2 % and 3 %; at 8 ms Euler with the hinge law stays within 3 %, the held
  force is 60-150 % off.
* Brakes: the braking force at each braked tyre's contact point (the wheels the vehicle's
  ``wheels`` list marks ``braked``; ``brake_command[j]`` is the j-th braked wheel's), along
  the wheel heading, applied to the trailing arm (which carries the brake), is the elasto-plastic law of
  :func:`mjroll.gear.brake_force` capped at ``min(b T_max, eta mu N rho) / rho``, with the
  pilot's command ``b`` from :attr:`Vehicle.brake_command`, the tyre load ``N`` of the
  previous step (touch sensors) and the anti-skid efficiency ``eta``. It holds a stopped
  aircraft without creep and ends a stop at rest. It is not a torque on the wheel through
  MuJoCo's tyre friction, because that friction (soft below the cone: a damper of the tyre
  damping, 1800 N s/m) cannot carry a brake torque (measured with the brakes as axle
  friction loss: with the wheels locked the aircraft crept at 0.8 m/s under a 5-kN push,
  and a stop from 20 m/s had not ended after 15 s). Making that friction hard (the scene's
  impratio 1000) made the brakes work but also the tyres' side grip rigid, which moved the
  paper's takeoff outside its tolerances (lateral drift 7.4 ft, continued-takeoff distance
  +11 %). The wheels keep rolling; the braking and side forces are limited separately.
* Rolling resistance is a torque on each wheel axle opposing its spin,
  ``mu_roll * N * rho * tanh(omega rho / v_eps)``. rho is the lever arm from the axle to
  MuJoCo's contact point (the middle of the penetration: rho = (h + r)/2 with h the axle
  height), so the retarding force at the ground is exactly mu_roll * N. (Using the unloaded
  radius r instead made the drag 14 % too large: measured.)
* Tyre sliding friction (and the anti-skid limit) use the runway friction coefficient
  (``Vehicle(runway_friction=...)``, default the dry value of the gear data file).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from mjroll._jit import njit
from mjroll.frames import rotation_entries
from mjroll.gear import (brake_force, brake_torque, orifice_coefficient, strut_gas_force,
                         strut_gas_stiffness)
from mjroll.layout import GEAR_GEOMETRY, GEAR_INDEX, GEAR_PARAMS, STRUT_PARAMS

__all__ = ["GearGeometry", "VehicleKernels", "post_step", "pre_step", "strut_kinematics",
           "strut_stroke", "wheel_height"]


@dataclass(frozen=True)
class GearGeometry:
    """Stated gear data (SI): tyres from the MJCF ``<custom>`` block, strut lengths from the
    strut tendons' range, friction from the gear data file."""

    tire_radius: np.ndarray  # [m] per wheel
    tire_stiffness: np.ndarray  # [N/m] per wheel
    tire_damping: np.ndarray  # [N s/m] per wheel
    strut_extended_length: np.ndarray  # [m] per strut (tendon range upper limit)
    strut_full_stroke: np.ndarray  # [m] per strut (tendon range)
    rolling_friction: float  # [-]
    unsprung_mass: float  # [kg]


# Packed buffers of the gear kernel (one array each, so a step passes few arguments), declared
# in mjroll.layout: per-strut parameter rows (strut_params[k, _SP_*], STRUT_PARAMS); index rows
# (index[_IX_*, k], k over the vehicle's wheels: MuJoCo addresses of the gear, GEAR_INDEX); geometry rows
# (geometry[_GE_*, k, xyz] [m]: strut top relative to the arm hinge (hinge parent frame),
# strut bottom (arm frame), arm hinge in the fuselage frame, arm centre of mass (arm frame),
# wheel centre (arm frame), GEAR_GEOMETRY); scalar parameters (params[_PA_*], GEAR_PARAMS;
# the runway friction is written by set_runway_friction).
globals().update(STRUT_PARAMS.constants())
globals().update(GEAR_INDEX.constants())
globals().update(GEAR_GEOMETRY.constants())
globals().update(GEAR_PARAMS.constants())


@njit(cache=True)
def strut_kinematics(theta, top, bottom):
    """Strut length L [m] between a fixed point ``top`` and a point ``bottom`` on an arm
    hinged about y at the origin, and dL/dtheta [m/rad], d2L/dtheta2 [m/rad^2], at the arm
    angle ``theta`` [rad]. ``top`` is in the hinge's parent frame relative to the hinge,
    ``bottom`` in the arm's frame (MuJoCo hinge: R_y(theta))."""
    c = math.cos(theta)
    s = math.sin(theta)
    bx, by, bz = bottom[0], bottom[1], bottom[2]
    rbx = c * bx + s * bz
    rbz = -s * bx + c * bz
    dx = top[0] - rbx
    dy = top[1] - by
    dz = top[2] - rbz
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    drx = -s * bx + c * bz
    drz = -c * bx - s * bz
    d1 = -(dx * drx + dz * drz) / length
    d2 = (drx * drx + drz * drz + dx * rbx + dz * rbz - d1 * d1) / length
    return length, d1, d2


@njit(cache=True)
def strut_stroke(theta, top, bottom, extended):
    """Strut compression from full extension [m] (0 = topped out) at the arm angle ``theta``
    [rad]: the extended length ``extended`` [m] less :func:`strut_kinematics`' length."""
    return extended - strut_kinematics(theta, top, bottom)[0]


@njit(cache=True)
def wheel_height(site_xpos, site, radius):
    """Height above the runway (z = 0) of the lowest point of an undeformed tyre [m] (< 0:
    the tyre is deflected by that much): the wheel centre's height (MuJoCo site ``site`` in
    ``site_xpos``) less the tyre radius ``radius`` [m]. The one wheel-height formula of mjroll
    (the pilot's view, the history, the summaries)."""
    return site_xpos[site, 2] - radius


@njit(cache=True)
def _gear_update(qpos, qvel, rq, rv, sensordata, site_xpos, qfrc, xfrc, jnt_stiffness,
                 qpos_spring, dof_damping, dof_dampingpoly, dof_frictionloss, index, geometry,
                 strut_params, wheel_radius, params, brake_command, brake_deflection):
    """Struts, brakes and rolling resistance for the next step (see the module docstring);
    scalar code, no allocation. Writes MuJoCo model parameters of the arm hinges, the
    wheels' ``qfrc_applied`` and the main arms' ``xfrc_applied``."""
    for k in range(strut_params.shape[0]):
        qa = index[_IX_ARM_QPOS, k]
        da = index[_IX_ARM_DOF, k]
        theta = qpos[qa]
        length, d1, d2 = strut_kinematics(theta, geometry[_GE_TOP, k], geometry[_GE_BOTTOM, k])
        stroke_rate = -d1 * qvel[da]
        p = strut_params[k]
        # Past the bottom stop (the tendon's range limit carries the load there) the gas
        # cannot compress further: the law stays at its full-stroke value, away from its
        # singularity at zero gas volume.
        stroke = min(p[_SP_EXTENDED] - length, p[_SP_STROKE])
        force = strut_gas_force(stroke, p[_SP_AREA], p[_SP_VOLUME], p[_SP_PRELOAD],
                                p[_SP_EXPONENT], params[_PA_AMBIENT])
        stiffness = strut_gas_stiffness(stroke, p[_SP_AREA], p[_SP_VOLUME], p[_SP_PRELOAD],
                                        p[_SP_EXPONENT])
        # Hinge torque F L' and its tangent: tau(theta') ~ tau0 - k (theta' - theta).
        k_theta = stiffness * d1 * d1 - force * d2
        jnt_stiffness[index[_IX_ARM_JNT, k]] = k_theta
        qpos_spring[qa] = theta + force * d1 / k_theta
        c = orifice_coefficient(stroke_rate, p[_SP_COMPRESSION], p[_SP_REBOUND])
        lever = abs(d1)
        if c * stroke_rate * stroke_rate > p[_SP_RELIEF]:
            # Relief open: the orifice force is F_relief; as a linear damper through the
            # current rate (its secant), so it stays implicit and bounded.
            dof_dampingpoly[da, 0] = 0.0
            dof_damping[da] = p[_SP_BEARING] + p[_SP_RELIEF] / abs(stroke_rate) * d1 * d1
        else:
            dof_dampingpoly[da, 0] = c * lever * lever * lever
            dof_damping[da] = p[_SP_BEARING]
        dof_frictionloss[da] = p[_SP_SEAL] * lever
    for k in range(wheel_radius.shape[0]):
        dof = index[_IX_WHEEL_DOF, k]
        load = sensordata[index[_IX_TOUCH, k]]
        radius = wheel_radius[k]
        rho = 0.5 * (site_xpos[index[_IX_WHEEL_SITE, k], 2] + radius)
        if rho > radius:
            rho = radius
        if load <= 0.0:
            qfrc[dof] = 0.0
        else:
            qfrc[dof] = -params[_PA_ROLLING] * load * rho * math.tanh(qvel[dof] * rho / params[_PA_EPS])
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_entries(qpos, rq + 3)
    norm = math.sqrt(r00 * r00 + r10 * r10)
    hx = r00 / norm
    hy = r10 / norm
    wx, wy, wz = qvel[rv + 3], qvel[rv + 4], qvel[rv + 5]
    for k in range(wheel_radius.shape[0]):
        j = index[_IX_BRAKE, k]
        if j < 0:
            continue
        # Wheel centre, and wheel centre relative to the arm's centre of mass, in the
        # fuselage frame, from the arm angle.
        theta = qpos[index[_IX_ARM_QPOS, k]]
        ct = math.cos(theta)
        st = math.sin(theta)
        w = geometry[_GE_WHEEL, k]
        a = geometry[_GE_ARM_COM, k]
        pivot = geometry[_GE_PIVOT, k]
        px = pivot[0] + ct * w[0] + st * w[2]
        py = pivot[1] + w[1]
        pz = pivot[2] - st * w[0] + ct * w[2]
        ex = ct * (w[0] - a[0]) + st * (w[2] - a[2])
        ey = w[1] - a[1]
        ez = -st * (w[0] - a[0]) + ct * (w[2] - a[2])
        # Contact point speed along the heading: v_cg + R (omega_body x r).
        ox = wy * pz - wz * py
        oy = wz * px - wx * pz
        oz = wx * py - wy * px
        vx = qvel[rv] + r00 * ox + r01 * oy + r02 * oz
        vy = qvel[rv + 1] + r10 * ox + r11 * oy + r12 * oz
        speed = vx * hx + vy * hy
        radius = wheel_radius[k]
        height = qpos[rq + 2] + r20 * px + r21 * py + r22 * pz
        rho = 0.5 * (height + radius)
        if rho > radius:
            rho = radius
        if rho < 0.1 * radius:
            rho = 0.1 * radius
        capacity = brake_torque(brake_command[j], params[_PA_BRAKE_TORQUE],
                                params[_PA_RUNWAY_MU], params[_PA_ANTISKID],
                                sensordata[index[_IX_TOUCH, k]], rho) / rho
        force, brake_deflection[j] = brake_force(brake_deflection[j], speed, params[_PA_DT],
                                                 capacity, params[_PA_FORE_AFT_K],
                                                 params[_PA_FORE_AFT_C])
        fx = force * hx
        fy = force * hy
        # Lever from the arm's centre of mass to the contact point (world frame).
        dx = r00 * ex + r01 * ey + r02 * ez
        dy = r10 * ex + r11 * ey + r12 * ez
        dz = r20 * ex + r21 * ey + r22 * ez - rho
        row = xfrc[index[_IX_ARM_BODY, k]]
        row[0] = fx
        row[1] = fy
        row[2] = 0.0
        row[3] = -dz * fy
        row[4] = dz * fx
        row[5] = dx * fy - dy * fx


@njit(cache=True)
def pre_step(qpos, rq, force_acc, moment_acc, xfrc_fuselage, qvel, rv, sensordata, site_xpos,
              qfrc, xfrc, jnt_stiffness, qpos_spring, dof_damping, dof_dampingpoly,
              dof_frictionloss, index, geometry, strut_params, wheel_radius, params,
              brake_command, brake_deflection):
    """Flush the body-frame wrench to ``xfrc_fuselage`` (world, R(q) from qpos) and set the
    gear (:func:`_gear_update`) for the next step; scalar code, no allocation."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_entries(qpos, rq + 3)
    fx, fy, fz = force_acc[0], force_acc[1], force_acc[2]
    mx, my, mz = moment_acc[0], moment_acc[1], moment_acc[2]
    xfrc_fuselage[0] = r00 * fx + r01 * fy + r02 * fz
    xfrc_fuselage[1] = r10 * fx + r11 * fy + r12 * fz
    xfrc_fuselage[2] = r20 * fx + r21 * fy + r22 * fz
    xfrc_fuselage[3] = r00 * mx + r01 * my + r02 * mz
    xfrc_fuselage[4] = r10 * mx + r11 * my + r12 * mz
    xfrc_fuselage[5] = r20 * mx + r21 * my + r22 * mz
    for i in range(3):
        force_acc[i] = 0.0
        moment_acc[i] = 0.0
    _gear_update(qpos, qvel, rq, rv, sensordata, site_xpos, qfrc, xfrc, jnt_stiffness,
                 qpos_spring, dof_damping, dof_dampingpoly, dof_frictionloss, index, geometry,
                 strut_params, wheel_radius, params, brake_command, brake_deflection)


@njit(cache=True)
def post_step(warning_number, total, qpos, rq, qvel, rv, sensordata, index, geometry,
               strut_params, peak, peak_stroke):
    """(code, new warning total): code 0 fine, 1 a new MuJoCo warning, 2 non-finite state.
    Also raises ``peak`` to the tyre loads and ``peak_stroke`` to the strut strokes of this
    step."""
    for k in range(peak.shape[0]):
        load = sensordata[index[_IX_TOUCH, k]]
        if load > peak[k]:
            peak[k] = load
    for k in range(strut_params.shape[0]):
        stroke = strut_stroke(qpos[index[_IX_ARM_QPOS, k]], geometry[_GE_TOP, k],
                              geometry[_GE_BOTTOM, k], strut_params[k, _SP_EXTENDED])
        if stroke > peak_stroke[k]:
            peak_stroke[k] = stroke
    t = 0
    for i in range(warning_number.shape[0]):
        t += warning_number[i]
    if t != total:
        return 1, t
    z = qpos[rq + 2]
    vx = qvel[rv]
    if not (math.isfinite(z) and math.isfinite(vx) and abs(z) < 1e5 and abs(vx) < 1e4):
        return 2, t
    return 0, t


class VehicleKernels(NamedTuple):
    """What the compiled loop (:mod:`mjroll.loop`) needs of a :class:`Vehicle`, by name:
    the argument tuples of :func:`pre_step` and :func:`post_step` (after the warning counters),
    MuJoCo's warning counters, the addresses and geometry of the wheels, tyres and struts, the
    airframe's crash capsules, and the arrays a step carries to the next (brakes, peaks,
    accumulated wrench)."""

    pre_args: tuple
    post_args: tuple
    warning_view: np.ndarray
    root_qpos: int
    root_dof: int
    wheel_sites: np.ndarray
    wheel_radii: np.ndarray
    wheel_main: np.ndarray      # (n,) int64: 1 for a wheel of role main, else 0
    touch_adr: np.ndarray
    arm_qpos: np.ndarray
    strut_top: np.ndarray
    strut_bottom: np.ndarray
    strut_extended: np.ndarray
    crash_geoms: np.ndarray     # sorted geom ids of the belly and tail boom capsules
    boom_geom: int
    brake_command: np.ndarray
    brake_deflection: np.ndarray
    peak_tire_loads: np.ndarray
    peak_strut_strokes: np.ndarray
    force_body: np.ndarray
    moment_body: np.ndarray
