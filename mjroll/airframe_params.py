"""The airframe's data: the parameter classes of the fuselage, download, lifting-surface and
wake models, and the indices of their packed arrays.

:class:`FuselageParams`, :class:`DownloadParams`, :class:`SurfaceParams`,
:class:`StabilatorScheduleParams`, :class:`WakeParams` and :class:`LiftingSurface` are read
from a vehicle's ``forces.yaml`` (:mod:`mjroll.aircraft_data`) and packed by their
``to_array``/``row`` for the kernels of :mod:`mjroll.aero` (fuselage, download) and
:mod:`mjroll.surfaces` (lifting surfaces, the wake at the tail), whose docstrings hold the
models and references. Apart from the kernels so that loading and checking a vehicle
(``mjroll validate``) needs no numba; the index constants are compiled into the kernels (this
file is one of :data:`mjroll._jit.KERNEL_FEEDS`).

Layer 4 (the force models; it imports the standard library, NumPy, :mod:`mjroll.layout`,
:mod:`mjroll.params` and :mod:`mjroll.units`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mjroll.params import parameter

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

# ---------------------------------------------------------------------------------------------
# Fuselage parameter array indices (see FuselageParams).
FUS_FE = 0            # forward drag area f_e [m^2]
FUS_F_SIDE = 1        # drag area side-on, beta = 90 deg [m^2]
FUS_F_VERT = 2        # drag area in vertical flow, alpha = +/-90 deg [m^2]
FUS_LQ0 = 3           # L/q at alpha = 0 [m^2]
FUS_LQ_ALPHA = 4      # dL/q / dalpha [m^2/rad]
FUS_YQ_BETA = 5       # dY/q / dbeta, Y positive to the right [m^2/rad]
FUS_RQ_BETA = 6       # dR/q / dbeta, rolling right wing down positive [m^3/rad]
FUS_MQ0 = 7           # M/q at alpha = 0, nose up positive [m^3]
FUS_MQ_ALPHA = 8      # dM/q / dalpha [m^3/rad]
FUS_NQ_BETA = 9       # dN/q / dbeta, nose right positive [m^3/rad]
FUS_NPARAM = 10

# Fuselage output array indices (after FX..MZ).
FUS_OUT_ALPHA = 6     # [rad]
FUS_OUT_BETA = 7      # [rad]
FUS_OUT_DQ = 8        # D/q [m^2]
FUS_OUT_LQ = 9        # L/q [m^2]
FUS_OUT_YQ = 10       # Y/q [m^2]
FUS_OUT_RQ = 11       # R/q [m^3]
FUS_OUT_MQ = 12       # M/q [m^3]
FUS_OUT_NQ = 13       # N/q [m^3]
FUS_OUT_QBAR = 14     # dynamic pressure [Pa]
FUS_OUT_SIZE = 15

# Download parameter indices (see DownloadParams).
DL_AREA = 0           # projected area under the wake (fuselage + stub wings + stores) [m^2]
DL_CD = 1             # vertical drag coefficient of that area [-]
DL_DEPTH = 2          # depth of the area centroid below the hub along the shaft [m]
DL_HALF_LENGTH = 3    # fore-aft half-length of the equivalent strip [m]
DL_NPARAM = 4

# Download output indices: force in shaft axes at the download centroid, then diagnostics.
DL_OUT_FX, DL_OUT_FY, DL_OUT_FZ = 0, 1, 2
DL_OUT_FORCE = 3      # download magnitude, positive down [N]
DL_OUT_K = 4          # k(chi) [-]
DL_OUT_ETA = 5        # impingement fraction [-]
DL_OUT_WAKE_SPEED = 6 # k v_i, wake speed at the fuselage before eta [m/s]
DL_OUT_SIZE = 7


# ---------------------------------------------------------------------------------------------
# Helmbold
def helmbold_lift_slope(section_slope, aspect_ratio, span_efficiency):
    """Finite-wing lift slope, Helmbold: a = a0 / (sqrt(1 + tau^2) + tau), tau = a0/(pi e AR) [1/rad]."""
    tau = section_slope / (math.pi * span_efficiency * aspect_ratio)
    return section_slope / (math.sqrt(1.0 + tau * tau) + tau)


# ---------------------------------------------------------------------------------------------
# Parameter dataclasses (SI; the data file holds suffixed units and the loader converts). Every
# field is aircraft data from the data file (assets/apache/forces.yaml): none has a default.
@dataclass(frozen=True)
class FuselageParams:
    """ADS-10 fuselage terms, conventional signs (Y right, R right wing down, M nose up, N nose
    right); the data file's ``fuselage``. ``K_alpha = vertical_drag_area - flat_plate_area``,
    ``K_beta = side_drag_area - flat_plate_area`` at small angles. Each field's meaning and unit
    is in its declaration."""

    flat_plate_area: float = parameter("_m2", "forward drag area f_e, D/q at zero incidence [m^2]")
    side_drag_area: float = parameter("_m2", "drag area side-on, beta = 90 deg [m^2]")
    vertical_drag_area: float = parameter(
        "_m2", "drag area in vertical free-stream flow, alpha = +/-90 deg [m^2]")
    lift_q0: float = parameter("_m2", "L/q at alpha = 0 [m^2]")
    lift_q_alpha: float = parameter("_m2_per_rad", "lift slope dL/q/dalpha [m^2/rad]")
    side_q_beta: float = parameter(
        "_m2_per_rad", "side-force slope dY/q/dbeta [m^2/rad], < 0 (opposes sideslip)")
    roll_q_beta: float = parameter("_m3_per_rad", "rolling-moment slope dR/q/dbeta [m^3/rad]")
    pitch_q0: float = parameter("_m3", "M/q at alpha = 0 [m^3]")
    pitch_q_alpha: float = parameter(
        "_m3_per_rad", "pitching-moment slope dM/q/dalpha [m^3/rad], > 0 (Munk, unstable)")
    yaw_q_beta: float = parameter(
        "_m3_per_rad", "yawing-moment slope dN/q/dbeta [m^3/rad], < 0 (Munk, unstable)")

    def to_array(self) -> np.ndarray:
        a = np.zeros(FUS_NPARAM)
        a[FUS_FE] = self.flat_plate_area
        a[FUS_F_SIDE] = self.side_drag_area
        a[FUS_F_VERT] = self.vertical_drag_area
        a[FUS_LQ0] = self.lift_q0
        a[FUS_LQ_ALPHA] = self.lift_q_alpha
        a[FUS_YQ_BETA] = self.side_q_beta
        a[FUS_RQ_BETA] = self.roll_q_beta
        a[FUS_MQ0] = self.pitch_q0
        a[FUS_MQ_ALPHA] = self.pitch_q_alpha
        a[FUS_NQ_BETA] = self.yaw_q_beta
        return a


@dataclass(frozen=True)
class DownloadParams:
    """Download (vertical drag in the main-rotor wake); the data file's ``download``.

    Hover OGE download / thrust = ``k(0)^2 area drag_coefficient / (4 pi R^2)``.
    """

    area: float = parameter(
        "_m2", "projected area of fuselage, stub wings and stores under the disc [m^2]")
    drag_coefficient: float = parameter("", "vertical drag coefficient of that area [-]")
    depth: float = parameter("_m", "depth of the area centroid below the hub along the shaft [m]")
    half_length: float = parameter(
        "_m", "fore-aft half-length of the equivalent strip under the disc [m]")

    def to_array(self) -> np.ndarray:
        a = np.zeros(DL_NPARAM)
        a[DL_AREA] = self.area
        a[DL_CD] = self.drag_coefficient
        a[DL_DEPTH] = self.depth
        a[DL_HALF_LENGTH] = self.half_length
        return a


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
        return helmbold_lift_slope(self.section_lift_slope, self.aspect_ratio,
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
