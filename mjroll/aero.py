"""Fuselage, download, lifting surfaces (wing, stabilator, fin) and main-rotor wake at the tail.

This module holds the fuselage and the download kernels; the lifting surfaces, their
incidence schedule and the wake at the tail are in :mod:`mjroll.surfaces` (re-exported here).
The description below covers both.

Frames and points of application
--------------------------------
- Body axes (``_body``): x forward, y left, z up (``shared/conventions.md``). All surface and
  fuselage forces and moments are returned in body axes.
- Shaft axes (``_shaft``): x forward, y left, z up along the main-rotor shaft, origin at the hub.
  The download and the wake velocity are given in shaft axes (the caller rotates them with the
  shaft tilt, which belongs to the rotor model).
- Input velocity convention: every kernel takes the **local air velocity relative to the point**
  (the relative wind: the velocity of the air as seen from the moving aircraft, i.e.
  ``wind - v_point + v_wake``) in body axes. In forward flight at speed V it is ``(-V, 0, 0)``.
  The caller adds the rotor-wake velocity (from :func:`wake_velocity`) for the stabilator and the
  fin. The fuselage and the stub wing take the free-stream relative wind *without* the main-rotor
  wake: the wake's vertical load on the fuselage and on the stub wings is the download
  (:func:`download_force`); adding the wake to them as well would count it twice.
- Fuselage: force and moment at the fuselage reference point (site chosen by the lead, normally
  the CG). Surfaces: force at the surface's aerodynamic centre (the MJCF site each entry of
  the force data's ``surfaces`` names; the AH-64A's ``wing_ac``, ``stabilator_ac``,
  ``fin_ac``), moment about that point (section pitching moment about the
  quarter chord, i.e. about the site). Download: force at the download centroid below the hub.

Models (each documented in its kernel)
--------------------------------------
1. Fuselage, ADS-10 form [ADS10] (D/q, L/q, Y/q in m^2; R/q, M/q, N/q in m^3), made valid over
   the whole sphere of wind directions by writing each term with direction cosines of the
   velocity: ``D/q = f_e cx^2 + f_side cy^2 + f_vert cz^2``, which is ``f_e + K_alpha alpha^2 +
   K_beta beta^2`` at small angles with ``K_alpha = f_vert - f_e``, ``K_beta = f_side - f_e``.
   Lift, pitching moment (with cos^2 beta) and side force, rolling and yawing moments (with
   sin beta cos beta) keep the ADS-10 slopes at small angles; pitch and yaw moments reverse in
   reverse flow (Munk moments, cos alpha factor). Coefficients are continuous on the sphere.
2. Download [TM84281 p.33, via mscsim Fuselage.cpp; DOSSIER s9.4]: vertical drag of the area
   under the wake, ``D_v = 1/2 rho (k v_i)|k v_i| (C_D A)_v eta(chi)``, with
   ``k(chi) = 1.299 + 0.671 chi - 1.172 chi^2 + 0.351 chi^3`` and a geometric impingement
   fraction ``eta`` (smoothstep of the overlap between the skewed wake and a strip of half-length
   ``a`` at depth ``h`` below the hub: the wake is displaced aft by ``h tan chi``). ``k`` alone
   only falls from 1.30 (hover) to 0.82 (chi = 90 deg), so the fade with speed comes from
   ``eta`` (zero once ``h tan chi > R + a``, about chi = 80 deg with the AH-64A data) and from
   ``v_i`` itself falling with speed. Hover OGE download / thrust = ``k^2 (C_D A)_v / (4 A_disc)``,
   independent of v_i.
3. Lifting surfaces over +/-180 deg [PROUTY] (equivalent form, [DOSSIER] s9.6): linear lift
   ``C_L = a (alpha - alpha_0)`` with ``a`` from Helmbold's finite-wing formula, a parabolic
   round-off of width ``d_r`` whose maximum is exactly at the stated stall angle, then a smoothstep
   blend (width ``d_b``) to the flat plate ``C_N = C_D90 sin(alpha)``, ``C_L = C_N cos(alpha)``,
   ``C_D = C_D0 + C_N sin(alpha)``. Attached drag ``C_D0 + phi k_i C_L^2``. Section moment about
   the quarter chord is zero attached and ``-C_N (x_cp - 1/4)`` in the flat-plate part, with
   ``x_cp = 1/2 - 1/4 cos(alpha)`` (1/4 chord at 0, 1/2 at 90 deg, 3/4 in reverse flow).
4. Ground influence on wing and stabilator lift [WIESELSBERGER, McCORMICK; DATCOM s4.9 treats
   the same effect with charts]: the image vortex system reduces the induced angle by
   ``phi(h/b) = (16 h/b)^2 / (1 + (16 h/b)^2)``; the lift slope is Helmbold's with the effective
   aspect ratio ``AR/phi``, so the lift factor is
   ``K_G = (sqrt(1 + tau^2) + tau) / (sqrt(1 + (phi tau)^2) + phi tau)``, ``tau = a_0/(pi e AR)``:
   ``K_G -> 1`` far from the ground (phi -> 1), ``K_G -> a_0/a`` on it. The induced drag is
   multiplied by ``phi``; a wing-downwash term at the tail would be multiplied by ``phi`` too
   (downwash decrease) but none is modelled (the rotor wake dominates there).
5. Stabilator schedule: piecewise linear in calibrated airspeed through three (speed,
   incidence) points of the data file, constant outside them (AH-64A [DOSSIER s11 gap 6, E]:
   ``i_s = +35 deg`` trailing edge down below 30 KIAS, 0 at 80 KIAS, -2 deg at and above 120).
6. Main-rotor wake at the tail [PAPER s II, after MENAKER-ROSEN, equivalent form]: a skewed
   cylinder of radius R (the disc translated along the wake direction, aft and down at the skew
   angle chi from the shaft), no swirl and no contraction, uniform across the section, velocity
   along -z_shaft (normal to the disc, as for a uniformly loaded actuator disc) with magnitude
   growing along the wake as on the axis of a semi-infinite vortex cylinder,
   ``v(s) = v_i (1 + (kappa - 1) s / sqrt(s^2 + l^2))`` (kappa and l/R from the data file;
   kappa = 2, l = R, from momentum theory, give v_i at the disc and 2 v_i far downstream).
   The edge is a smoothstep of width ``d_e`` across r = R.

Assumptions and limitations
---------------------------
- Quasi-steady coefficients; no unsteady stall, no hysteresis, no compressibility.
- Surfaces are 2-D strips: only the velocity in the section plane (x-z for wing and stabilator,
  x-y for the fin) is used; spanwise flow makes no force. No reverse-flow linear lift region
  (near +/-180 deg the flat-plate slope -C_D90 replaces -a).
- Ground effect scales the attached lift slope and C_Lmax; stall angles are unchanged.
- Fuselage coefficients (other than f_e) are engineering estimates (grade E), not AH-64 data.
- Download ignores the cross terms between the wake and the free stream and acts along -z_shaft.
- Wake: no swirl, no contraction, top-hat profile, chi clamped at ``chi_max`` (< 90 deg) to keep
  the skewed-cylinder mapping finite; the tail-rotor wake on the fin is not here.

Symbol table
------------
========  =============================================  ==========
symbol    name in code                                   unit
========  =============================================  ==========
alpha     angle of attack (from atan2, +/-pi)            [rad]
beta      sideslip (asin, +/-pi/2, + wind from right)    [rad]
q         dynamic pressure 1/2 rho V^2                   [Pa]
f_e       equivalent flat-plate area                     [m^2]
a_0, a    section / finite lift-curve slope              [1/rad]
AR, e     aspect ratio b^2/S, span efficiency            [-]
tau       a_0 / (pi e AR)                                [-]
phi       ground induced-angle factor                    [-]
K_G       ground lift factor                             [-]
chi       wake skew angle from the shaft                 [rad]
v_i       induced velocity at the disc (+ down)          [m/s]
k         fuselage wake-velocity ratio (TM-84281)        [-]
eta       download impingement fraction                  [-]
s         distance along the wake axis from the disc     [m]
========  =============================================  ==========

References
----------
[ADS10] US Army ADS-10C-SP, Air Vehicle Technical Description (2000), fuselage D/q, L/q, M/q format.
[TM84281] Talbot, Tinling, Decker, Chen, NASA TM-84281 (1982), p.33; as in marek-cel/mscsim Fuselage.cpp.
[PROUTY] Prouty, Helicopter Performance, Stability and Control (1986): surfaces at all angles.
[VITERNA] Viterna & Corrigan (1982): C_D,max = 1.11 + 0.018 AR.
[HELMBOLD] Helmbold (1942) low-aspect-ratio lift slope.
[WIESELSBERGER] Wieselsberger (1922), NACA TM-77; [McCORMICK] McCormick, Aerodynamics,
Aeronautics and Flight Mechanics (1979), phi = (16h/b)^2/(1+(16h/b)^2).
[DATCOM] USAF Stability and Control DATCOM, s4.9 (ground effect).
[MENAKER-ROSEN] as cited by the seed paper, ref [16]; [PAPER] s II; [DOSSIER] apache_data.md.
"""

from __future__ import annotations

import math

import numpy as np

from mjroll._jit import njit

# The lifting surfaces and the wake at the tail live in mjroll.surfaces (split for size); their
# names are re-exported here so that ``mjroll.aero.surface_force`` and friends still resolve.
from mjroll.surfaces import (  # noqa: F401  (re-exports)
    FX, FY, FZ, MX, MY, MZ, SCH_I1, SCH_I2, SCH_I3, SCH_NPARAM, SCH_V1, SCH_V2, SCH_V3,
    SF_ALPHA0, SF_AREA, SF_BLEND, SF_CD0, SF_CD90, SF_CHORD, SF_GROUND, SF_INCIDENCE,
    SF_K_INDUCED, SF_LIFT_SLOPE, SF_NPARAM, SF_OUT_ALPHA, SF_OUT_CD, SF_OUT_CL, SF_OUT_CM,
    SF_OUT_KG, SF_OUT_QBAR, SF_OUT_SIZE, SF_ROUND, SF_SPAN, SF_STALL_NEG, SF_STALL_POS,
    SF_TAU, SF_VERTICAL, WK_CHI_MAX, WK_EDGE_RATIO, WK_FAR_RATIO, WK_GROWTH_RATIO,
    WK_NPARAM, WK_OUT_EDGE, WK_OUT_RADIAL, WK_OUT_S, WK_OUT_SIZE, WK_OUT_VX, WK_OUT_VY,
    WK_OUT_VZ, StabilatorScheduleParams, SurfaceParams, WakeParams, ground_lift_factor,
    ground_phi, helmbold_lift_slope, smoothstep, stabilator_incidence, stabilator_incidence_deg,
    surface_coefficient_table, surface_coefficients, surface_force, surface_wrench,
    wake_velocity, wake_velocity_shaft, wrap_angle,
)

# The packed arrays' indices and the parameter classes are in mjroll.airframe_params (no numba:
# validate loads them); the kernels here read the indices as module globals.
from mjroll.airframe_params import (  # noqa: F401  (kernel constants and data classes)
    FUS_FE, FUS_F_SIDE, FUS_F_VERT, FUS_LQ0, FUS_LQ_ALPHA, FUS_YQ_BETA, FUS_RQ_BETA, FUS_MQ0,
    FUS_MQ_ALPHA, FUS_NQ_BETA, FUS_NPARAM, FUS_OUT_ALPHA, FUS_OUT_BETA, FUS_OUT_DQ, FUS_OUT_LQ,
    FUS_OUT_YQ, FUS_OUT_RQ, FUS_OUT_MQ, FUS_OUT_NQ, FUS_OUT_QBAR, FUS_OUT_SIZE, DL_AREA, DL_CD,
    DL_DEPTH, DL_HALF_LENGTH, DL_NPARAM, DL_OUT_FX, DL_OUT_FY, DL_OUT_FZ, DL_OUT_FORCE,
    DL_OUT_K, DL_OUT_ETA, DL_OUT_WAKE_SPEED, DL_OUT_SIZE, DownloadParams, FuselageParams
)

_PI = math.pi


# ---------------------------------------------------------------------------------------------
# Small scalar helpers (the rest are in mjroll.surfaces)
@njit
def wake_velocity_ratio_k(chi):
    """TM-84281 ratio of the wake velocity at the fuselage to v_i, chi clamped to [0, pi/2] [-]."""
    c = chi
    if c < 0.0:
        c = 0.0
    elif c > 0.5 * _PI:
        c = 0.5 * _PI
    return 1.299 + c * (0.671 + c * (-1.172 + c * 0.351))


# ---------------------------------------------------------------------------------------------
# Fuselage
@njit
def _fuselage_core(cx, cy, cz, p):
    """ADS-10 terms from the direction cosines (cx, cy, cz) of the velocity relative to air
    in body axes (x fwd, y left, z up). Returns D/q, L/q, Y/q [m^2], R/q, M/q, N/q [m^3]."""
    cbeta = math.sqrt(cx * cx + cz * cz)
    sbeta = -cy
    dq = p[FUS_FE] * cx * cx + p[FUS_F_SIDE] * cy * cy + p[FUS_F_VERT] * cz * cz
    # cos^2(beta) cos(alpha) = cbeta cx ; cos^2(beta) sin(alpha) cos(alpha) = -cx cz
    lq = p[FUS_LQ0] * cbeta * cx - p[FUS_LQ_ALPHA] * cx * cz
    yq = p[FUS_YQ_BETA] * sbeta * cbeta
    # sin(beta) cos(beta) cos(alpha) = sbeta cx
    rq = p[FUS_RQ_BETA] * sbeta * cx
    mq = p[FUS_MQ0] * cbeta * cx - p[FUS_MQ_ALPHA] * cx * cz
    nq = p[FUS_NQ_BETA] * sbeta * cx
    return dq, lq, yq, rq, mq, nq


@njit
def fuselage_coefficients(alpha, beta, p):
    """Fuselage D/q, L/q, Y/q [m^2] and R/q, M/q, N/q [m^3] at ``alpha``, ``beta`` [rad].

    Any real angles are accepted (the terms are periodic and continuous on the sphere of wind
    directions); alpha = atan2 convention, beta positive with the wind from the right.
    Signs: D along the wind, L up at alpha = 0, Y positive to the right, R right wing down,
    M nose up, N nose right (conventional aircraft signs).
    """
    ca = math.cos(alpha)
    sa = math.sin(alpha)
    cb = math.cos(beta)
    sb = math.sin(beta)
    return _fuselage_core(ca * cb, -sb, -sa * cb, p)


@njit
def fuselage_force(vx, vy, vz, rho, p, out):
    """Fuselage force and moment in body axes at the fuselage reference point.

    Parameters
    ----------
    vx, vy, vz : float
        Relative wind at the reference point in body axes (air velocity seen from the
        aircraft, free stream without the main-rotor wake) [m/s].
    rho : float
        Air density [kg/m^3].
    p : float64 array, FUS_NPARAM
        ``FuselageParams.to_array()``.
    out : float64 array, >= FUS_OUT_SIZE
        FX..MZ [N, N m] in body axes, then FUS_OUT_* diagnostics.
    """
    v2 = vx * vx + vy * vy + vz * vz
    for i in range(FUS_OUT_SIZE):
        out[i] = 0.0
    if v2 < 1e-12:
        return
    v = math.sqrt(v2)
    # direction cosines of the aircraft velocity relative to the air (= -relative wind)
    cx = -vx / v
    cy = -vy / v
    cz = -vz / v
    dq, lq, yq, rq, mq, nq = _fuselage_core(cx, cy, cz, p)
    qbar = 0.5 * rho * v2
    cbeta = math.sqrt(cx * cx + cz * cz)
    if cbeta > 1e-12:
        ca = cx / cbeta
        sa = -cz / cbeta
    else:
        ca = 1.0
        sa = 0.0
    sbeta = -cy
    # unit vectors (body axes): drag along the relative wind, lift (sin a, 0, cos a),
    # wind-axis y pointing left at beta = 0: (cos a sin b, cos b, -sin a sin b)
    eyx = ca * sbeta
    eyy = cbeta
    eyz = -sa * sbeta
    out[FX] = qbar * (-dq * cx - yq * eyx + lq * sa)
    out[FY] = qbar * (-dq * cy - yq * eyy)
    out[FZ] = qbar * (-dq * cz - yq * eyz + lq * ca)
    out[MX] = qbar * rq
    out[MY] = -qbar * mq
    out[MZ] = -qbar * nq
    out[FUS_OUT_ALPHA] = math.atan2(sa, ca)
    out[FUS_OUT_BETA] = math.asin(max(-1.0, min(1.0, sbeta)))
    out[FUS_OUT_DQ] = dq
    out[FUS_OUT_LQ] = lq
    out[FUS_OUT_YQ] = yq
    out[FUS_OUT_RQ] = rq
    out[FUS_OUT_MQ] = mq
    out[FUS_OUT_NQ] = nq
    out[FUS_OUT_QBAR] = qbar


# ---------------------------------------------------------------------------------------------
# Download
@njit
def download_force(v_i, chi, rho, rotor_radius, p, out):
    """Vertical drag of the fuselage and stub wings in the main-rotor wake, shaft axes.

    ``D_v = 1/2 rho (k v_i)|k v_i| (C_D A)_v eta``, acting along -z_shaft at the download
    centroid (positive ``out[DL_OUT_FORCE]`` = downward).

    Parameters
    ----------
    v_i : float
        Rotor induced velocity at the disc, positive down the shaft [m/s].
    chi : float
        Wake skew angle from the shaft axis, 0 in hover [rad] (0..pi/2 used).
    rho : float
        Air density [kg/m^3].
    rotor_radius : float
        Main-rotor radius R [m].
    p : float64 array, DL_NPARAM
        ``DownloadParams.to_array()``.
    out : float64 array, >= DL_OUT_SIZE
    """
    k = wake_velocity_ratio_k(chi)
    c = chi
    if c < 0.0:
        c = 0.0
    elif c > 0.5 * _PI:
        c = 0.5 * _PI
    a = p[DL_HALF_LENGTH]
    # aft displacement of the wake at the centroid depth; cos/sin form avoids tan(pi/2)
    cc = math.cos(c)
    shift_num = p[DL_DEPTH] * math.sin(c)
    # overlap fraction of the strip [-a, a] with the displaced wake [d - R, d + R]
    if cc * (rotor_radius + a) <= shift_num:
        frac = 0.0
    else:
        d = shift_num / cc
        frac = (rotor_radius + a - d) / (2.0 * a)
    eta = smoothstep(frac)
    w = k * v_i
    force = 0.5 * rho * w * abs(w) * p[DL_AREA] * p[DL_CD] * eta
    out[DL_OUT_FX] = 0.0
    out[DL_OUT_FY] = 0.0
    out[DL_OUT_FZ] = -force
    out[DL_OUT_FORCE] = force
    out[DL_OUT_K] = k
    out[DL_OUT_ETA] = eta
    out[DL_OUT_WAKE_SPEED] = w


# ---------------------------------------------------------------------------------------------
# Python wrappers for tests and coefficient plots (these allocate; not for the step loop)
def fuselage_coefficient_table(alpha, beta, params: FuselageParams) -> dict:
    """Vectorised fuselage coefficients over broadcast arrays ``alpha``, ``beta`` [rad].

    Returns a dict of arrays: ``D_q``, ``L_q``, ``Y_q`` [m^2], ``R_q``, ``M_q``, ``N_q`` [m^3].
    """
    p = params.to_array()
    al, be = np.broadcast_arrays(np.asarray(alpha, float), np.asarray(beta, float))
    res = np.empty((6,) + al.shape)
    for idx in np.ndindex(al.shape):
        res[(slice(None),) + idx] = fuselage_coefficients(float(al[idx]), float(be[idx]), p)
    return dict(zip(("D_q", "L_q", "Y_q", "R_q", "M_q", "N_q"), res))


def fuselage_wrench(v_air_body, rho: float, params: FuselageParams):
    """(force_body [N], moment_body [N m], out array) for a relative wind 3-vector [m/s]."""
    out = np.zeros(FUS_OUT_SIZE)
    fuselage_force(float(v_air_body[0]), float(v_air_body[1]), float(v_air_body[2]), rho,
                   params.to_array(), out)
    return out[FX:FZ + 1].copy(), out[MX:MZ + 1].copy(), out


def download(v_i: float, chi: float, rho: float, rotor_radius: float, params: DownloadParams) -> float:
    """Download magnitude [N], positive down along the shaft."""
    out = np.zeros(DL_OUT_SIZE)
    download_force(v_i, chi, rho, rotor_radius, params.to_array(), out)
    return float(out[DL_OUT_FORCE])
