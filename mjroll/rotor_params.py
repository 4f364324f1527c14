"""Rotor data: the parameter classes of the rotor model and the names of its arrays.

:class:`RotorParams` (one rotor's blade, hub and inflow data) and :class:`TailFinParams` (the
tail-rotor/fin interaction) are read from a vehicle's ``forces.yaml`` (``main_rotor``,
``tail_rotor``, ``tail_rotor_fin_interaction``; :mod:`mjroll.forces` loads them);
:class:`RotorResult` names the kernel's output row. The model itself (the closed-form blade
element rotor, inflow, ground effect, fin correction) and its references are in
:mod:`mjroll.rotor`; the packed rows are declared once in :mod:`mjroll.layout`
(:data:`~mjroll.layout.ROTOR_PARAMS`, :data:`~mjroll.layout.ROTOR_OUT`).

Apart from :mod:`mjroll.rotor`'s kernels so that loading and checking data (``mjroll
validate``) needs neither numba nor the kernels. The ground-effect model numbers ``GE_*`` are
compiled into the kernels (so this file is one of :data:`mjroll._jit.KERNEL_FEEDS`).

Layer 4 (the force models; it imports only the standard library, :mod:`mjroll.layout` and
:mod:`mjroll.params`).
"""

import math
from collections import namedtuple
from dataclasses import asdict, dataclass, fields

from mjroll.layout import ROTOR_OUT, ROTOR_PARAMS
from mjroll.params import parameter

__all__ = ["GE_NONE", "GE_CHEESEMAN_BENNETT", "GE_HAYDEN", "GROUND_EFFECT_MODELS",
           "RotorParams", "RotorResult", "TailFinParams", "rotor_params_from_dict"]

# ground-effect models: the data-file name -> the number the kernel reads (P_GE_MODEL)
GE_NONE = 0
GE_CHEESEMAN_BENNETT = 1
GE_HAYDEN = 2
GROUND_EFFECT_MODELS = {"cheeseman_bennett_1955": GE_CHEESEMAN_BENNETT,
                        "hayden_1976": GE_HAYDEN, "none": GE_NONE}


@dataclass(frozen=True)
class RotorParams:
    """Rotor data for :func:`rotor_kernel`; build the flat array with :meth:`to_array`.

    Every field is aircraft data from the data file (``main_rotor`` / ``tail_rotor`` of
    ``assets/apache/forces.yaml``; key = field name + unit suffix): there are no defaults. Each field's
    meaning and unit is in its declaration below. Notes on some of them:

    - ``n_blades`` >= 3 for the in-plane inertial cancellation of the closed form to hold.
    - ``twist``: linear, tip minus the shaft-axis extrapolated value (negative = washout).
    - ``delta0``, ``delta2``: profile drag ``delta = delta0 + delta2 (6 C_T/(a sigma))^2``;
      ``delta2 = 0`` is a constant profile drag.
    - ``tip_loss`` B: lift is integrated to r = B R, drag to R.
    - ``root_cutout``: loads start at max(root_cutout, hinge_offset).
    - ``omega_nominal`` is informative (the drive and the trim start from it); the kernel takes
      the rotor speed as an input.
    - ``induced_power_factor`` kappa_0: in hover the blades see kappa times the momentum-theory
      induced velocity (an empirical correction for the non-uniform inflow and tip losses of a
      real rotor; Johnson, *Helicopter Theory*, gives ~1.15; 1 is ideal Glauert inflow).
    - ``induced_power_factor_mu`` kappa_mu: ``kappa = kappa_0 + kappa_mu mu`` (hub-plane mu),
      capped at 2 (the first-order term of the polynomial in mu of Johnson's NDARC energy
      method; the non-uniform inflow of an edgewise rotor costs more than in hover).
    - ``ground_effect_model``: one of :data:`GROUND_EFFECT_MODELS` (see the module docstring).
    """

    radius: float = parameter("_m", "rotor radius R [m]")
    chord: float = parameter("_m", "constant blade chord c [m]")
    n_blades: int = parameter("", "number of blades N_b [-]", kind="integer")
    hinge_offset: float = parameter(
        "_m", "flap-hinge offset from the shaft axis e [m] (0 for a teetering rotor)")
    twist: float = parameter("_rad", "linear blade twist theta_tw, tip minus the shaft-axis value [rad]")
    lift_slope: float = parameter("_per_rad", "2-D lift-curve slope a of the blade sections [1/rad]")
    delta0: float = parameter("", "profile drag coefficient at zero lift delta_0 [-]")
    delta2: float = parameter("", "profile drag growth with the blade loading delta_2 [-]")
    tip_loss: float = parameter("", "tip-loss factor B [-], in (0.5, 1]")
    root_cutout: float = parameter("_m", "aerodynamic root cut-out radius [m]")
    flap_inertia: float = parameter("_kg_m2", "blade flap inertia about the hinge I_b [kg m^2]")
    flap_mass_moment: float = parameter(
        "_kg_m", "blade first mass moment about the hinge S_beta [kg m]")
    blade_mass: float = parameter("_kg", "blade mass outboard of the hinge M_b [kg]")
    flap_spring: float = parameter("_n_m_per_rad", "linear flap spring K_beta [N m/rad]")
    flap_damper: float = parameter("_n_m_s_per_rad", "linear flap damper C_beta [N m s/rad]")
    delta3: float = parameter(
        "_rad", "pitch-flap coupling angle delta_3, theta_eff = theta - tan(delta3) beta [rad]")
    omega_nominal: float = parameter("_rad_per_s", "nominal (100 %) rotor speed [rad/s]")
    ground_effect_min_z_over_r: float = parameter(
        "", "lower clamp on the hub height over R in the ground-effect factor [-], >= 0.25")
    induced_power_factor: float = parameter(
        "", "induced-power factor kappa_0 in hover [-], 1 to 1.5")
    induced_power_factor_mu: float = parameter(
        "", "growth of the induced-power factor with the advance ratio kappa_mu [-], 0 to 2")
    ground_effect_model: str = parameter(
        "", "ground-effect model", kind="choice", choices=tuple(GROUND_EFFECT_MODELS))

    def __post_init__(self):
        if not (self.radius > 0 and self.chord > 0 and self.n_blades >= 1):
            raise ValueError("radius, chord must be > 0 and n_blades >= 1")
        if not (0.0 <= self.hinge_offset < 0.5 * self.radius):
            raise ValueError("hinge_offset must be in [0, R/2)")
        if not (0.5 < self.tip_loss <= 1.0):
            raise ValueError("tip_loss must be in (0.5, 1]")
        if not (0.0 <= self.root_cutout < self.tip_loss * self.radius):
            raise ValueError("root_cutout must be in [0, B R)")
        if not (self.flap_inertia > 0):
            raise ValueError("flap_inertia must be > 0")
        if not (abs(self.delta3) < 1.4):
            raise ValueError("|delta3| must be < 1.4 rad")
        if not (1.0 <= self.induced_power_factor <= 1.5):
            raise ValueError("induced_power_factor must be in [1, 1.5]")
        if not (self.ground_effect_min_z_over_r >= 0.25):
            raise ValueError("ground_effect_min_z_over_r must be >= 0.25")
        if not (0.0 <= self.induced_power_factor_mu <= 2.0):
            raise ValueError("induced_power_factor_mu must be in [0, 2]")
        if self.ground_effect_model not in GROUND_EFFECT_MODELS:
            raise ValueError(f"ground_effect_model {self.ground_effect_model!r}; allowed: "
                             f"{', '.join(GROUND_EFFECT_MODELS)}")

    @property
    def solidity(self):
        """sigma = N_b c / (pi R) [-]."""
        return self.n_blades * self.chord / (math.pi * self.radius)

    @property
    def disc_area(self):
        """pi R^2 [m^2]."""
        return math.pi * self.radius**2

    def lock_number(self, rho):
        """gamma = rho a c R^4 / I_b [-] at density rho [kg/m^3]."""
        return rho * self.lift_slope * self.chord * self.radius**4 / self.flap_inertia

    def to_array(self):
        """Flat float64 array in the :data:`mjroll.layout.ROTOR_PARAMS` layout (the kernel's
        ``P_*``; the ground-effect model as its number, :data:`GROUND_EFFECT_MODELS`)."""
        arr = ROTOR_PARAMS.zeros()
        for name in ROTOR_PARAMS.names:
            value = getattr(self, name)
            arr[ROTOR_PARAMS.offset(name)] = (GROUND_EFFECT_MODELS[value]
                                             if name == "ground_effect_model" else value)
        return arr

    def replace(self, **changes):
        """A copy with some fields changed."""
        d = asdict(self)
        d.update(changes)
        return RotorParams(**d)


RotorResult = namedtuple("RotorResult", ROTOR_OUT.names)
RotorResult.__doc__ = """Named view of the rotor kernel's output row (SI; field names and order
are :data:`mjroll.layout.ROTOR_OUT`'s, the kernel's ``OUT_*`` constants)."""


@dataclass(frozen=True)
class TailFinParams:
    """Tail-rotor / fin interaction data for :func:`tail_rotor_fin_correction` (the data
    file's ``tail_rotor_fin_interaction``; no defaults, as for :class:`RotorParams`)."""

    configuration: str = parameter(
        "", "which side of the fin the tail rotor is on: pusher (the fin on the inflow side) or "
        "tractor (the fin in the wake)", kind="choice", choices=("pusher", "tractor"))
    fin_area_blocked: float = parameter(
        "_m2", "vertical-fin area behind the tail-rotor disc S_fin [m^2]")
    k_block_pusher: float = parameter("", "thrust blockage coefficient, pusher [-]")
    k_block_tractor: float = parameter("", "thrust blockage coefficient, tractor [-]")
    k_power: float = parameter("", "power increment coefficient of the blockage [-]")
    k_wake_pusher: float = parameter("", "flow velocity at the fin over v_i, pusher [-]")
    k_wake_tractor: float = parameter("", "flow velocity at the fin over v_i, tractor [-]")

    def __post_init__(self):
        if not self.fin_area_blocked >= 0.0:
            raise ValueError("fin_area_blocked must be >= 0")

    @property
    def pusher(self) -> bool:
        """True when the fin is on the inflow side of the tail rotor."""
        return self.configuration == "pusher"


def rotor_params_from_dict(d):
    """Build :class:`RotorParams` from a mapping with the dataclass field names (SI)."""
    names = {f.name for f in fields(RotorParams)}
    unknown = set(d) - names
    if unknown:
        raise ValueError(f"unknown rotor parameter(s): {sorted(unknown)}")
    return RotorParams(**d)
