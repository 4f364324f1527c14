"""Lifting surfaces (stub wing, stabilator, fin, ...) and the main-rotor wake at the tail.

A vehicle's lifting surfaces are data: the ``surfaces`` mapping of its ``forces.yaml``, one
entry per surface (any number, none included), each a :class:`LiftingSurface`: its
aerodynamics (:class:`SurfaceParams`), the MJCF site of its aerodynamic centre, whether the
main-rotor wake reaches it, and an optional airspeed schedule of its incidence
(:class:`StabilatorScheduleParams`). The force kernel (:func:`mjroll.forces.vehicle_wrench`)
loops over their packed rows (:data:`mjroll.layout.SURFACE`).

Split from :mod:`mjroll.aero` (which keeps the fuselage and the download and re-exports the
names defined here, so ``mjroll.aero.surface_force`` still works). The model descriptions,
assumptions and references of both modules are in :mod:`mjroll.aero`'s docstring (models 3-6:
lifting surfaces over +/-180 deg, their ground influence, the incidence schedule, the skewed
cylinder wake); each kernel documents its own inputs.

Frames: body axes (x forward, y left, z up) for the surface forces and moments, at the
surface's aerodynamic centre (an MJCF site the force data names); shaft axes (origin at the
main-rotor hub) for the wake velocity. Every kernel takes the relative wind at the point.
"""

from __future__ import annotations

import math

import numpy as np

from mjroll._jit import njit, py_func
from mjroll.units import DEG, KT

# The packed arrays' indices (the SURFACE row is declared in mjroll.layout) and the parameter
# classes are in mjroll.airframe_params (no numba: validate loads them); the kernels here read
# the indices as module globals.
from mjroll.layout import SURFACE  # noqa: E402

globals().update(SURFACE.constants())
from mjroll.airframe_params import (  # noqa: F401  (kernel constants and data classes)
    FX, FY, FZ, MX, MY, MZ, SF_NPARAM, SF_OUT_ALPHA, SF_OUT_CL, SF_OUT_CD, SF_OUT_CM,
    SF_OUT_QBAR, SF_OUT_KG, SF_OUT_SIZE, SCH_V1, SCH_I1, SCH_V2, SCH_I2, SCH_V3, SCH_I3,
    SCH_NPARAM, WK_FAR_RATIO, WK_GROWTH_RATIO, WK_EDGE_RATIO, WK_CHI_MAX, WK_NPARAM, WK_OUT_VX,
    WK_OUT_VY, WK_OUT_VZ, WK_OUT_S, WK_OUT_EDGE, WK_OUT_RADIAL, WK_OUT_SIZE, LiftingSurface,
    StabilatorScheduleParams, SurfaceParams, WakeParams, helmbold_lift_slope
)

_PI = math.pi
_TWO_PI = 2.0 * math.pi


# ---------------------------------------------------------------------------------------------
# Small scalar helpers
@njit
def smoothstep(t):
    """C1 step: 0 for t <= 0, 1 for t >= 1, 3t^2 - 2t^3 between [-]."""
    if t <= 0.0:
        return 0.0
    if t >= 1.0:
        return 1.0
    return t * t * (3.0 - 2.0 * t)


@njit
def wrap_angle(angle):
    """Wrap an angle to (-pi, pi] [rad]."""
    return math.atan2(math.sin(angle), math.cos(angle))


@njit
def ground_phi(height, span):
    """Wieselsberger/McCormick induced-angle factor phi = x^2/(1+x^2), x = 16 h/b [-].

    ``height`` [m] of the aerodynamic centre above the ground (clamped at 0; ``inf`` gives 1),
    ``span`` [m]. phi -> 1 far from the ground, -> 0 on it.
    """
    h = height if height > 0.0 else 0.0
    x = 16.0 * h / span
    return 1.0 - 1.0 / (1.0 + x * x)


@njit
def ground_lift_factor(phi, tau):
    """Lift-slope ratio in/out of ground effect K_G = (sqrt(1+tau^2)+tau)/(sqrt(1+(phi tau)^2)+phi tau) [-]."""
    pt = phi * tau
    return (math.sqrt(1.0 + tau * tau) + tau) / (math.sqrt(1.0 + pt * pt) + pt)


# ---------------------------------------------------------------------------------------------
# Lifting surfaces
@njit
def surface_coefficients(alpha, phi, p):
    """Section C_L, C_D, C_m (about the quarter chord) at any ``alpha`` [rad].

    ``phi`` is the ground induced-angle factor (1 in free air, see :func:`ground_phi`); it is
    used only when the surface has ground influence (``p[SF_GROUND] = 1``). Returns
    ``(C_L, C_D, C_m, K_G)``. C_m is positive for a moment that increases alpha.
    """
    al = wrap_angle(alpha)
    if p[SF_GROUND] > 0.5:
        kg = ground_lift_factor(phi, p[SF_TAU])
        ph = phi
    else:
        kg = 1.0
        ph = 1.0
    a = p[SF_LIFT_SLOPE] * kg
    a0 = p[SF_ALPHA0]
    asp = p[SF_STALL_POS]
    asn = p[SF_STALL_NEG]
    dr = p[SF_ROUND]
    db = p[SF_BLEND]
    clmax = a * (asp - a0) - 0.5 * a * dr
    clmin = a * (asn - a0) + 0.5 * a * dr
    # attached lift: linear, parabolic round-off ending with zero slope at the stall angle
    if al >= asp:
        cl_att = clmax
    elif al > asp - dr:
        e = al - asp
        cl_att = clmax - a * e * e / (2.0 * dr)
    elif al >= asn + dr:
        cl_att = a * (al - a0)
    elif al > asn:
        e = al - asn
        cl_att = clmin + a * e * e / (2.0 * dr)
    else:
        cl_att = clmin
    # blend weight to the flat plate
    if al > asp:
        w = smoothstep((al - asp) / db)
    elif al < asn:
        w = smoothstep((asn - al) / db)
    else:
        w = 0.0
    cd0 = p[SF_CD0]
    cd_att = cd0 + ph * p[SF_K_INDUCED] * cl_att * cl_att
    sa = math.sin(al)
    ca = math.cos(al)
    cn = p[SF_CD90] * sa
    cl_fp = cn * ca
    cd_fp = cd0 + cn * sa
    cm_fp = -cn * 0.25 * (1.0 - ca)
    cl = (1.0 - w) * cl_att + w * cl_fp
    cd = (1.0 - w) * cd_att + w * cd_fp
    cm = w * cm_fp
    return cl, cd, cm, kg


@njit
def surface_force(vx, vy, vz, rho, height_agl, delta_incidence, p, out):
    """Force and moment of a wing, stabilator or fin, body axes, at its aerodynamic centre.

    Parameters
    ----------
    vx, vy, vz : float
        Relative wind at the aerodynamic centre in body axes, including the rotor wake where the
        caller wants it (stabilator, fin) [m/s].
    rho : float
        Air density [kg/m^3].
    height_agl : float
        Height of the aerodynamic centre above the runway [m] (``inf`` far away; unused for
        the fin).
    delta_incidence : float
        Incidence added to the rigging incidence, e.g. the stabilator schedule [rad]
        (leading edge up for horizontal surfaces, leading edge left for the fin).
    p : float64 array, SF_NPARAM
        ``SurfaceParams.to_array()``.
    out : float64 array, >= SF_OUT_SIZE
        FX..MZ [N, N m], then SF_OUT_* diagnostics.
    """
    for i in range(SF_OUT_SIZE):
        out[i] = 0.0
    vertical = p[SF_VERTICAL] > 0.5
    # (rx, rn): in-plane components; rn is z for horizontal surfaces, y for the fin
    rx = vx
    rn = vy if vertical else vz
    v2 = rx * rx + rn * rn
    if v2 < 1e-12:
        out[SF_OUT_KG] = 1.0
        return
    v = math.sqrt(v2)
    alpha = wrap_angle(math.atan2(rn, -rx) + p[SF_INCIDENCE] + delta_incidence)
    if p[SF_GROUND] > 0.5:
        phi = ground_phi(height_agl, p[SF_SPAN])
    else:
        phi = 1.0
    cl, cd, cm, kg = surface_coefficients(alpha, phi, p)
    qbar = 0.5 * rho * v2
    qs = qbar * p[SF_AREA]
    # lift perpendicular to the in-plane wind: (rn, -rx)/v, drag along it: (rx, rn)/v
    fx = qs * (cl * rn + cd * rx) / v
    fn = qs * (-cl * rx + cd * rn) / v
    m = qs * p[SF_CHORD] * cm
    out[FX] = fx
    if vertical:
        out[FY] = fn
        out[MZ] = m          # increasing fin alpha = nose toward +y = about +z
    else:
        out[FZ] = fn
        out[MY] = -m         # nose up = about -y in body axes (y left)
    out[SF_OUT_ALPHA] = alpha
    out[SF_OUT_CL] = cl
    out[SF_OUT_CD] = cd
    out[SF_OUT_CM] = cm
    out[SF_OUT_QBAR] = qbar
    out[SF_OUT_KG] = kg


@njit
def stabilator_incidence(calibrated_airspeed, p):
    """Scheduled stabilator incidence, trailing edge down positive [rad].

    Piecewise linear in calibrated airspeed [m/s]: I1 below V1, linear to I2 at V2, linear
    to I3 at V3, I3 above (the data file's points; the AH-64A's are 35 deg below 30 KIAS, 0 at
    80, -2 deg at and above 120).
    Trailing edge down = leading edge up = positive incidence in :func:`surface_force`.
    """
    v = calibrated_airspeed
    if v <= p[SCH_V1]:
        return p[SCH_I1]
    if v <= p[SCH_V2]:
        return p[SCH_I1] + (p[SCH_I2] - p[SCH_I1]) * (v - p[SCH_V1]) / (p[SCH_V2] - p[SCH_V1])
    if v <= p[SCH_V3]:
        return p[SCH_I2] + (p[SCH_I3] - p[SCH_I2]) * (v - p[SCH_V2]) / (p[SCH_V3] - p[SCH_V2])
    return p[SCH_I3]


# ---------------------------------------------------------------------------------------------
# Main-rotor wake at the tail
@njit
def wake_velocity(x, y, z, chi, v_i, rotor_radius, p, out):
    """Main-rotor wake velocity at a point, shaft axes (x fwd, y left, z up, origin at hub).

    The wake is the disc translated along (-sin chi, 0, -cos chi). A point is traced back along
    that direction to the disc plane: ``s = -z / cos chi`` (distance along the wake) and the
    trace ``(x - z tan chi, y)``, radial distance ``r``. Velocity ``(0, 0, -v(s) E(r))`` with
    ``v(s) = v_i (1 + (kappa - 1) s / sqrt(s^2 + l^2))`` and the edge factor
    ``E = 1 - smoothstep((r - R + d_e/2) / d_e)``. Points above the disc (s < 0) get the
    upstream part of the same law (falls to 0 far above), so the field is continuous.

    Parameters
    ----------
    x, y, z : float
        Point relative to the hub in shaft axes [m].
    chi : float
        Wake skew angle from the shaft axis [rad], clamped to [0, chi_max].
    v_i : float
        Induced velocity at the disc, positive down [m/s].
    rotor_radius : float
        R [m].
    p : float64 array, WK_NPARAM
        ``WakeParams.to_array()``.
    out : float64 array, >= WK_OUT_SIZE
    """
    c = chi
    if c < 0.0:
        c = 0.0
    elif c > p[WK_CHI_MAX]:
        c = p[WK_CHI_MAX]
    cc = math.cos(c)
    sc = math.sin(c)
    s = -z / cc
    xt = x + s * sc           # trace in the disc plane (wake goes aft: x_point = x_trace - s sin chi)
    r = math.sqrt(xt * xt + y * y)
    rr = rotor_radius
    de = p[WK_EDGE_RATIO] * rr
    edge = 1.0 - smoothstep((r - rr + 0.5 * de) / de)
    ell = p[WK_GROWTH_RATIO] * rr
    growth = 1.0 + (p[WK_FAR_RATIO] - 1.0) * s / math.sqrt(s * s + ell * ell)
    vz = -v_i * growth * edge
    out[WK_OUT_VX] = 0.0
    out[WK_OUT_VY] = 0.0
    out[WK_OUT_VZ] = vz
    out[WK_OUT_S] = s
    out[WK_OUT_EDGE] = edge
    out[WK_OUT_RADIAL] = r


# ---------------------------------------------------------------------------------------------
# Python wrappers for tests and coefficient plots (these allocate; not for the step loop)
def surface_coefficient_table(alpha, params: SurfaceParams, height_agl: float = math.inf) -> dict:
    """Vectorised surface coefficients over ``alpha`` [rad] at ``height_agl`` [m].

    Returns a dict of arrays ``C_L``, ``C_D``, ``C_m`` and the scalar ``K_G``.
    """
    p = params.to_array()
    phi = ground_phi(height_agl, params.span) if params.ground_effect else 1.0
    al = np.asarray(alpha, float)
    res = np.empty((3,) + al.shape)
    kg = 1.0
    for idx in np.ndindex(al.shape):
        cl, cd, cm, kg = surface_coefficients(float(al[idx]), phi, p)
        res[(slice(None),) + idx] = (cl, cd, cm)
    return {"C_L": res[0], "C_D": res[1], "C_m": res[2], "K_G": kg}



def surface_wrench(v_air_body, rho: float, params: SurfaceParams, height_agl: float = math.inf,
                   delta_incidence: float = 0.0):
    """(force_body [N], moment_body [N m], out array) of a surface."""
    out = np.zeros(SF_OUT_SIZE)
    surface_force(float(v_air_body[0]), float(v_air_body[1]), float(v_air_body[2]), rho,
                  height_agl, delta_incidence, params.to_array(), out)
    return out[FX:FZ + 1].copy(), out[MX:MZ + 1].copy(), out




def wake_velocity_shaft(point_shaft, chi: float, v_i: float, rotor_radius: float,
                        params: WakeParams) -> np.ndarray:
    """Wake velocity 3-vector in shaft axes [m/s] at ``point_shaft`` (relative to the hub) [m]."""
    out = np.zeros(WK_OUT_SIZE)
    wake_velocity(float(point_shaft[0]), float(point_shaft[1]), float(point_shaft[2]), chi, v_i,
                  rotor_radius, params.to_array(), out)
    return out[:3].copy()


def stabilator_incidence_deg(airspeed_kt: float, params: StabilatorScheduleParams) -> float:
    """Schedule in edge units: KIAS in, degrees (TE down +) out."""
    return stabilator_incidence(airspeed_kt * KT, params.to_array()) / DEG
