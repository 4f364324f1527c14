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
from dataclasses import dataclass

import numpy as np

from mjroll._jit import njit, py_func
from mjroll.params import parameter
from mjroll.units import DEG, KT

# ---------------------------------------------------------------------------------------------
# Output layout shared by every force kernel: force then moment, body axes (download: shaft).
FX, FY, FZ, MX, MY, MZ = 0, 1, 2, 3, 4, 5

# Lifting-surface row (declared in mjroll.layout.SURFACE): the aerodynamic parameters SF_AREA
# .. SF_GROUND (SurfaceParams.to_array, the first SF_NPARAM entries, which surface_force reads),
# then how the force model assembles the surface (SF_IN_WAKE, SF_SCHEDULED, SF_SCHEDULE,
# SF_POSITION: LiftingSurface.row).
from mjroll.layout import SURFACE  # noqa: E402

globals().update(SURFACE.constants())
SF_NPARAM = SURFACE.offset("in_wake")

# Surface output indices (after FX..MZ).
SF_OUT_ALPHA = 6      # section angle of attack incl. incidence [rad]
SF_OUT_CL = 7
SF_OUT_CD = 8
SF_OUT_CM = 9         # about the quarter chord, "nose up" = increasing alpha
SF_OUT_QBAR = 10      # section-plane dynamic pressure [Pa]
SF_OUT_KG = 11        # ground lift factor K_G [-]
SF_OUT_SIZE = 12

# Stabilator schedule parameter indices.
SCH_V1, SCH_I1, SCH_V2, SCH_I2, SCH_V3, SCH_I3 = 0, 1, 2, 3, 4, 5
SCH_NPARAM = 6

# Wake parameter indices.
WK_FAR_RATIO = 0      # kappa: far-wake velocity / v_i (2 from momentum theory) [-]
WK_GROWTH_RATIO = 1   # l / R in v(s) [-]
WK_EDGE_RATIO = 2     # smooth edge width d_e / R [-]
WK_CHI_MAX = 3        # clamp on chi [rad]
WK_NPARAM = 4

# Wake output indices (shaft axes).
WK_OUT_VX, WK_OUT_VY, WK_OUT_VZ = 0, 1, 2
WK_OUT_S = 3          # distance along the wake axis from the disc plane [m]
WK_OUT_EDGE = 4       # edge factor 0..1 [-]
WK_OUT_RADIAL = 5     # radial distance of the point's trace in the disc plane [m]
WK_OUT_SIZE = 6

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
def helmbold_lift_slope(section_slope, aspect_ratio, span_efficiency):
    """Finite-wing lift slope, Helmbold: a = a0 / (sqrt(1 + tau^2) + tau), tau = a0/(pi e AR) [1/rad]."""
    tau = section_slope / (_PI * span_efficiency * aspect_ratio)
    return section_slope / (math.sqrt(1.0 + tau * tau) + tau)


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
# Parameter dataclasses (SI; the data file holds suffixed units and the loader converts). Every
# field is aircraft data from the data file (assets/apache/forces.yaml): none has a default.
@dataclass(frozen=True)
class SurfaceParams:
    """A lifting surface's aerodynamics (stub wing, stabilator, fin ...), all angles [rad]; the
    parameters of an entry of the data file's ``surfaces`` (:class:`LiftingSurface`). ``cd90``
    is ~1.2 for flat plates (Viterna 1.11 + 0.018 AR). Each field's meaning and unit is in its
    declaration."""

    area: float = parameter("_m2", "planform area S [m^2]")
    span: float = parameter("_m", "span b (fin: height) [m]")
    section_lift_slope: float = parameter("_per_rad", "section lift-curve slope a_0 [1/rad]")
    span_efficiency: float = parameter("", "span efficiency e in tau = a_0/(pi e AR) [-]")
    zero_lift_angle: float = parameter("_rad", "zero-lift angle alpha_0 [rad]")
    stall_angle_positive: float = parameter("_rad", "C_L peak, chord axis [rad]")
    stall_angle_negative: float = parameter("_rad", "C_L trough, chord axis [rad], < 0")
    stall_rounding: float = parameter("_rad", "parabolic round-off width below stall [rad]")
    post_stall_blend: float = parameter("_rad", "blend width to the flat plate [rad]")
    cd0: float = parameter("", "zero-lift drag coefficient C_D0 [-]")
    cd90: float = parameter("", "flat-plate normal-force coefficient C_D90 [-]")
    incidence: float = parameter(
        "_rad", "rigging incidence, leading edge up (horizontal) or left (fin) [rad]")
    vertical: bool = parameter(
        "", "true for a vertical surface (section plane x-y, lift along y), false for a "
        "horizontal one (section plane x-z)", kind="bool")
    ground_effect: bool = parameter(
        "", "apply the ground influence to the lift (true, false)", kind="bool")

    @property
    def aspect_ratio(self) -> float:
        """b^2 / S [-]."""
        return self.span * self.span / self.area

    @property
    def lift_slope(self) -> float:
        """Helmbold finite-surface lift slope in free air [1/rad]."""
        return py_func(helmbold_lift_slope)(self.section_lift_slope, self.aspect_ratio,
                                            self.span_efficiency)

    def to_array(self) -> np.ndarray:
        ar = self.aspect_ratio
        a = np.zeros(SF_NPARAM)
        a[SF_AREA] = self.area
        a[SF_SPAN] = self.span
        a[SF_CHORD] = self.area / self.span
        a[SF_LIFT_SLOPE] = self.lift_slope
        a[SF_TAU] = self.section_lift_slope / (math.pi * self.span_efficiency * ar)
        a[SF_K_INDUCED] = 1.0 / (math.pi * self.span_efficiency * ar)
        a[SF_ALPHA0] = self.zero_lift_angle
        a[SF_STALL_POS] = self.stall_angle_positive
        a[SF_STALL_NEG] = self.stall_angle_negative
        a[SF_ROUND] = self.stall_rounding
        a[SF_BLEND] = self.post_stall_blend
        a[SF_CD0] = self.cd0
        a[SF_CD90] = self.cd90
        a[SF_INCIDENCE] = self.incidence
        a[SF_VERTICAL] = 1.0 if self.vertical else 0.0
        a[SF_GROUND] = 1.0 if self.ground_effect else 0.0
        if not (self.stall_angle_negative + self.stall_rounding < self.zero_lift_angle
                < self.stall_angle_positive - self.stall_rounding):
            raise ValueError("need stall_negative + rounding < zero_lift_angle < stall_positive - rounding")
        if self.post_stall_blend <= 0.0 or self.stall_rounding <= 0.0:
            raise ValueError("stall_rounding and post_stall_blend must be > 0")
        return a


@dataclass(frozen=True)
class StabilatorScheduleParams:
    """Incidence schedule of a surface (its ``schedule`` in the data file's ``surfaces``; the
    AH-64A's stabilator): calibrated airspeeds [m/s], incidences [rad] (trailing edge down
    positive)."""

    speed_1: float = parameter("_m_per_s", "calibrated airspeed V1, incidence I1 below [m/s]")
    incidence_1: float = parameter("_rad", "incidence I1 at and below V1 [rad]")
    speed_2: float = parameter("_m_per_s", "calibrated airspeed V2 > V1 [m/s]")
    incidence_2: float = parameter("_rad", "incidence I2 at V2 (linear from V1) [rad]")
    speed_3: float = parameter("_m_per_s", "calibrated airspeed V3 > V2 [m/s]")
    incidence_3: float = parameter("_rad", "incidence I3 at and above V3 (linear from V2) [rad]")

    def to_array(self) -> np.ndarray:
        if not self.speed_1 < self.speed_2 < self.speed_3:
            raise ValueError("schedule speeds must increase")
        return np.array([self.speed_1, self.incidence_1, self.speed_2, self.incidence_2,
                         self.speed_3, self.incidence_3], dtype=np.float64)


@dataclass(frozen=True)
class WakeParams:
    """Skewed-cylinder wake at the tail (the data file's ``wake``)."""

    far_wake_ratio: float = parameter(
        "", "kappa, far-wake velocity over v_i [-] (2 from momentum theory)")
    growth_length_ratio: float = parameter(
        "", "l / R in v(s) [-] (1: axis of a semi-infinite vortex cylinder)")
    edge_width_ratio: float = parameter("", "smooth wake-edge width over R [-]")
    max_skew_angle: float = parameter(
        "_rad", "clamp on the wake skew angle chi [rad] (keeps s = -z/cos chi finite)")

    def to_array(self) -> np.ndarray:
        return np.array([self.far_wake_ratio, self.growth_length_ratio, self.edge_width_ratio,
                         self.max_skew_angle], dtype=np.float64)


@dataclass(frozen=True)
class LiftingSurface:
    """One lifting surface of a vehicle: an entry of ``forces.yaml`` ``surfaces``.

    Attributes
    ----------
    name : str
        The entry's key (``wing``, ``stabilator``, ``fin``); only for messages and outputs.
    site : str
        MJCF site (on the fuselage body) at its aerodynamic centre: the force acts there.
    params : SurfaceParams
        Its aerodynamics (horizontal or vertical, ground influence or not).
    in_main_rotor_wake : bool
        True when the main-rotor wake (skewed cylinder, :func:`wake_velocity`) adds to its
        relative wind (a tail surface); False for a surface whose wake load is already in the
        download (the AH-64A's stub wing: ``download.area_m2`` includes it).
    schedule : StabilatorScheduleParams or None
        Airspeed schedule of an incidence added to the rigging incidence (an all-moving
        stabilator), or None for a fixed surface.
    """

    name: str
    site: str
    params: SurfaceParams
    in_main_rotor_wake: bool
    schedule: StabilatorScheduleParams | None = None

    def row(self, position) -> np.ndarray:
        """The packed :data:`mjroll.layout.SURFACE` row, the aerodynamic centre at
        ``position`` (body axes, [m])."""
        r = SURFACE.zeros()
        r[:SF_NPARAM] = self.params.to_array()
        r[SF_IN_WAKE] = 1.0 if self.in_main_rotor_wake else 0.0
        if self.schedule is not None:
            r[SF_SCHEDULED] = 1.0
            r[SF_SCHEDULE:SF_SCHEDULE + SCH_NPARAM] = self.schedule.to_array()
        r[SF_POSITION:SF_POSITION + 3] = position
        return r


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
