"""Main and tail rotor: closed-form blade-element model with uniform Glauert inflow.

One scalar kernel, :func:`rotor_kernel`, serves both rotors (each with its own parameter array).
It follows the rotor assumptions of the seed paper ([PAPER] section II): flap hinge at offset
``e`` with a linear flap spring and damper (both zero for the AH-64A, but supported), constant
chord, linear twist, constant lift-curve slope, uniform induced velocity (Glauert), rigid blades,
no lead-lag, identical blades, one average profile-drag coefficient (optionally the
JSBSim/Bramwell form ``delta = d0 + d2 (6 C_T/(a sigma))^2``), tip-loss factor ``B`` and root
cut-out. First-harmonic flapping is solved quasi-statically by harmonic balance, including the
hub angular rates (aerodynamic and gyroscopic terms), hinge offset, spring, damper and
pitch-flap coupling delta-3. Because, with uniform inflow, linear twist and constant chord, all
sectional integrands are polynomials in r and trigonometric polynomials in azimuth, the radial and
azimuthal integrals are exact; the expressions were generated with sympy by
``tools/derive_rotor.py`` (the paper used MAPLE for the same purpose) into
:mod:`mjroll.rotor_algebra`. ``tests/unit/rotor_reference.py`` integrates the same blade equations
by brute-force quadrature, and the tests compare the two.

Frame and point of application
------------------------------
Shaft frame of the rotor: origin at the hub centre, ``z_s`` along the shaft in the direction of
positive thrust, ``x_s`` in the hub plane toward the reference "forward" (main rotor: the nose),
``y_s = z_s x x_s``. The rotor always turns positively about ``+z_s`` (the vehicle layer builds
each rotor's shaft frame so that this holds; the AH-64A main rotor turns counter-clockwise seen
from above, so its ``z_s`` is up and ``y_s`` is to the left). All forces are on the hub, all
moments are about the hub centre, both in shaft axes.

Sign conventions (exact)
------------------------
* Azimuth ``psi = 0`` with the blade pointing aft (``-x_s``), increasing in the rotation sense:
  the blade spanwise unit vector is ``e_r = (-cos psi, -sin psi, 0)``, so at ``psi = 90 deg`` the
  blade points along ``-y_s`` and advances toward ``+x_s`` (the advancing side is ``-y_s``:
  starboard for the AH-64A main rotor).
* Blade pitch ``theta(psi, r) = theta0 + theta_tw r/R - A1 cos psi - B1 sin psi
  - tan(delta3) beta``. ``theta0`` is the pitch extrapolated to the shaft axis (r = 0); the pitch
  at 0.75 R is ``theta0 + 0.75 theta_tw``. Positive ``B1`` reduces the pitch on the advancing side
  and, through the ~90 deg flap lag, tilts the disc toward ``+x_s`` (forward). Positive ``A1``
  reduces the pitch over the tail and tilts the disc toward ``-y_s`` (the advancing side).
* Flapping ``beta(psi) = a0 - a1 cos psi - b1 sin psi`` (positive up, toward ``+z_s``).
  ``a1 > 0``: the blade is low over the tail, the disc is tilted back, toward ``-x_s``.
  ``b1 > 0``: the blade is low at ``psi = 90 deg`` (pointing along ``-y_s``), so the disc is
  tilted down toward ``-y_s`` (the advancing side; to starboard for the AH-64A main rotor).
  Note: this is toward ``-y_s``, not ``+y_s``; it follows from the binding azimuth and flapping
  definitions and is the classical meaning of ``b1`` (tilt toward the advancing side).
* Hub velocity relative to the air ``(u, v, w)`` in shaft axes; ``w > 0`` is a climb along
  ``+z_s``. Induced and total inflow ratios are positive *down* through the disc (toward
  ``-z_s``): ``lambda = (w + v_i)/(Omega R)``.
* Outputs: ``T = F_z``, ``H = -F_x`` (positive aft, toward ``-x_s``), ``Y = F_y`` (positive toward
  ``+y_s``). ``Q`` is the aerodynamic shaft torque, positive when power is absorbed;
  ``M_z ~ -Q`` (the reaction on the airframe opposes the rotation; ``M_z`` also holds the small
  inertial torque of the flapping blades on a rotating hub); ``power = Q * Omega``.

Symbol table (literature symbol -> code name)
---------------------------------------------
=============  ==========================  ======================================================
symbol         code                        meaning [unit]
=============  ==========================  ======================================================
R              ``radius``                  rotor radius [m]
c              ``chord``                   blade chord [m]
N_b            ``n_blades``                number of blades [-]
e              ``hinge_offset`` (``e_d``)  flap-hinge offset from the shaft [m]; ``e = e_d/R``
theta_tw       ``twist``                   linear twist, tip minus shaft-axis value [rad]
a              ``lift_slope``              2-D lift-curve slope [1/rad]
delta          ``delta0``, ``delta2``      profile drag ``d0 + d2 (6 C_T/(a sigma))^2`` [-]
B              ``tip_loss``                tip-loss factor: lift acts on r/R <= B [-]
x_c            ``root_cutout``             aerodynamic root cut-out [m]
I_b            ``flap_inertia``            blade flap inertia about the hinge [kg m^2]
S_beta         ``flap_mass_moment``        blade first mass moment about the hinge [kg m]
M_b            ``blade_mass``              blade mass outboard of the hinge [kg]
K_beta, C_beta ``flap_spring``, ``_damper`` flap spring [N m/rad], damper [N m s/rad]
delta3         ``delta3``                  pitch-flap coupling angle [rad]
Omega          ``omega`` (+ hub rate r)    rotor speed [rad/s]
sigma          ``solidity``                ``N_b c/(pi R)`` [-]
gamma          ``gam``                     Lock number ``rho a c R^4 / I_b`` [-]
mu_x, mu_y     ``mux``, ``muy``            advance ratios ``u/(Omega R)``, ``v/(Omega R)`` [-]
lambda_c       ``lamc``                    ``w/(Omega R)`` [-]
lambda_i       ``lambda_i``                induced inflow ratio ``v_i/(Omega R)`` [-]
lambda         ``lam``                     total inflow ratio ``lambda_c + lambda_i`` [-]
C_T            ``ct``                      ``T/(rho pi R^2 (Omega R)^2)`` [-]
chi            ``chi``                     wake skew angle ``atan2(mu, lambda)`` [rad]
K_G            ``k_g``                     ground-effect factor on v_i [-]
y              ``lam_ref``                 reference (OGE) momentum inflow [-]
a0, a1, b1     ``a0``, ``a1``, ``b1``      coning, longitudinal, lateral flapping [rad]
A1, B1         ``cyclic_a1``, ``cyclic_b1`` lateral / longitudinal cyclic pitch [rad]
=============  ==========================  ======================================================

Blade equations (the model that the closed form integrates exactly)
-------------------------------------------------------------------
In R units (``x = r/R``, velocities over ``Omega R``, ``pb = p/Omega``, ``qb = q/Omega``,
``' = d/dpsi``), a blade point is at ``P = x e_r + (x - e) beta e_z``, its velocity relative to
the air is ``V = mu + (pb, qb, 0) x P + dP/dpsi + lambda_i e_z``, and::

    U_T = x + mu_x sin psi - mu_y cos psi        (V . e_t without the beta*rate in-plane term)
    U_P = V . (e_z - beta e_r)
        = lambda + x (qb cos psi - pb sin psi) + (x - e) beta'
          + beta (mu_x cos psi + mu_y sin psi) + O(beta^2 rate)
    lift per span        l = 1/2 rho c a (Omega R)^2 (theta U_T^2 - U_P U_T)      x in [x_lo, B]
    in-plane drag (aft)  d = 1/2 rho c (Omega R)^2 delta U_T^2                      x in [x_lo, 1]
                           + 1/2 rho c a (Omega R)^2 (theta U_T U_P - U_P^2)         x in [x_lo, B]

with ``x_lo = max(root_cutout, hinge_offset)/R``; the section force is
``l (e_z - beta e_r) - d e_t``. Blade inertia enters through ``M_b``, ``S_beta``, ``I_b`` and the
acceleration ``a = P'' + 2 w x P' + w x (w x P)`` of the small-angle position. To first order in
``beta`` the flap equation about the hinge (per ``I_b Omega^2``) reads::

    beta'' + (1 + e S_beta/I_b + K_beta/(I_b Omega^2)) beta + C_beta/(I_b Omega) beta'
        = (gamma/2) int (x - e) (theta U_T^2 - U_P U_T) dx
          + 2 (1 + e S_beta/I_b) (pb cos psi + qb sin psi) + O(beta rate^2)

(the rate terms are the gyroscopic terms). Its mean, cos and sin projections (harmonic balance)
give a 3x3 linear system for ``(a0, a1, b1)``, solved exactly. Hub loads are ``N_b`` times the
azimuth means of the blade loads with every term of the polynomial integrands kept: force = mean
of the section forces plus the blade inertial (d'Alembert) force; moment = mean of the moment of
the blade loads (aerodynamic and inertial) about the hub centre, with the flap-axis component of
their moment about the hinge replaced by the spring/damper moment (the hinge passes nothing else
about that axis). This contains the hinge-offset moments (vertical hinge shear times ``e``), the
pitch-link moment of the in-plane loads at the flapped height, the gyroscopic/Coriolis moments
of the flapping blades on the moving hub, and ``M_z = -Q`` plus a small inertial torque
(``~ (I_b + e S_beta) Omega^2 (b1 pb - a1 qb)`` per blade pair). ``C_T`` (used in the inflow
solve) is the first-order-in-beta thrust consistent with the flap equation; ``T = F_z`` keeps
all terms (they differ by ~1e-5 relative).

Assumptions and limitations
---------------------------
* Small angles everywhere; no stall, compressibility, radial-flow drag or unsteady
  aerodynamics; reverse flow is not treated specially (the classical polynomial integrands are
  integrated over the whole disc, as the brute-force reference also does). This is adequate for
  ``mu <= ~0.4``; a takeoff stays below ``mu ~ 0.2``.
* The hub yaw rate ``r`` (about ``z_s``) is folded into the blade speed: all aerodynamic and
  inertial terms use ``Omega + r``; ``power = Q * Omega`` is what the drive delivers.
* Quasi-static flapping: hub angular accelerations, hub linear acceleration and blade weight do
  not enter the flap equation, which is first order in ``beta``; ``U_T`` omits the in-plane
  velocity ``(pb, qb, 0) x ((x - e) beta e_z)`` (a beta*rate product; keeping it would make the
  flap solution depend non-linearly on the inflow). The blade inertial loads transmitted
  through the hinges *are* included in the hub loads, so the vehicle layer must not add blade
  gyroscopic moments again (only hub/shaft inertia inboard of the hinges, if at all).
* Uniform inflow applied in the hub plane (momentum equation with ``mu`` and ``lambda`` in shaft
  axes, no tip-path-plane correction of the mass flow); no dynamic inflow lag: the inflow is the
  converged equilibrium every call, so the result does not depend on the time step.

Inflow solution
---------------
The unknown of the inflow solve is ``y``, the momentum (Glauert) induced inflow of the *reference
rotor out of ground effect* (defined under "Ground effect" below); the blades see
``x = lambda_i = kappa K_G y``. ``y`` solves::

    f(y) = y - K_G(y)^m C_T(x(y)) / (2 sqrt(mu^2 + (lambda_c + y)^2)) = 0

where ``C_T(x) = C_T0 + C_T1 x`` is exactly affine in ``x`` (the flap solution is linear in the
inflow), ``K_G(y) = 1 - d / (1 + mu^2/y^2)`` (``d`` the hover deficit of the chosen model at this
height, 0 out of ground effect) and ``m`` = 1 for Cheeseman-Bennett, 0 for Hayden (see below).
Out of ground effect this is Glauert's equation, ``x = kappa y``. The solver
(:func:`_solve_inflow`) is a safeguarded Newton iteration inside a bracket that is built
analytically, so it cannot fail: Newton steps that leave the bracket fall back to bisection, at
most ``INFLOW_MAX_ITER`` iterations, warm start from the caller's previous ``lambda_i``. On the
normal-working-state branch ``f`` is strictly increasing (``K_G`` falls and ``C_T`` falls as
``y`` grows, and ``d(K_G y)/dy >= 1 - 1.125 d > 0``), so the root there is unique.
Root selection (documented, continuous in the inputs): for ``C_T0 >= 0`` the root on the
normal-working-state branch (``lambda >= 0``) is taken when it exists, which is always the case
in hover, climb, forward flight and the vortex-ring state; otherwise (forward-flight descents
with upflow through the disc, ``lambda < 0``, where ``f(-lambda_c) > 0``) the root with
``0 <= y <= -lambda_c`` is taken. ``C_T0 < 0`` (negative thrust) is the mirror image. In the
vortex-ring state (axial descent, ``-2 v_h < w < 0``) momentum theory has no physical solution;
the value returned is the normal-working-state branch continued into descent,
``v_i/v_h = -w/(2 v_h) + sqrt((w/(2 v_h))^2 + 1)`` in pure axial flow (2.0 at ``w = -1.5 v_h``,
close to the measured peak of ~1.5-2): finite, smooth, but not physical. In fast axial descent
(``w < -2 v_h``, windmill brake state, outside a takeoff envelope) the same branch is kept, which
over-predicts ``v_i``.

Ground effect
-------------
The paper uses Cerbe, Reichert & Curtiss [11] (14th ERF, 1988), whose formula could not be found
in the public material available to us (a few searches, [DOSSIER] s9.2 says the same). Two
published models are offered (``RotorParams.ground_effect_model``, the data file's
``main_rotor.ground_effect_model``; the kernel reads it as the number ``P_GE_MODEL``). Each is
applied in the terms in which it was published; ``z`` is the hub height above the ground along
the shaft over R, clamped below at ``z/R >= ground_effect_min_z_over_r`` (a data-file value), ``V`` the
hub speed in the hub plane and ``v`` the induced velocity of the reference rotor out of ground
effect (``V/v = mu/y``; for ``lambda_c = 0``, ``1/(1 + (V/v)^2) = cos^2`` of its wake skew).

* ``cheeseman_bennett_1955`` ([CB55], image source with the wake skewed by the forward speed):
  ``K_G = 1 - (R/(4 z))^2 / (1 + (V/v)^2)``, ``v_IGE = K_G v``, where ``v`` is the induced
  velocity of the rotor clear of the ground *at the same induced power*. This is the paper's own
  statement, at constant power ``T_IGE/T_OGE = 1/K_G`` (their derivation: ``P = T v`` with the
  same ``v`` on both sides). The reference rotor therefore has thrust ``K_G T`` (``m = 1``): in
  hover ``v_IGE = K_G^(3/2) v_OGE(T)``, i.e. at constant thrust ``P_i,IGE/P_i,OGE = K_G^(3/2)``
  (0.65 at z/R = 0.5, 0.91 at 1). Reading ``v`` as the OGE velocity at the same thrust instead
  would give ``P_i,IGE/P_i,OGE = K_G`` at constant thrust but only ``K_G^(-2/3)`` (not
  ``1/K_G``) at constant power; that is not what [CB55] states.
* ``hayden_1976`` ([HAY76], fit to flight tests of several helicopters): at constant thrust
  ``P_i,IGE/P_i,OGE = k_H = 1/(0.9926 + 0.03794 (2R/z)^2)`` in hover, so here the reference
  rotor has the same thrust (``m = 0``) and ``v_IGE = K_G v_OGE(T)``. The fit exceeds 1 for
  ``z/R > 4.53``; the deficit ``d = 1 - k_H`` is floored at 0 there (continuous). [HAY76] is a
  hover fit: with forward speed its deficit is faded with [CB55]'s wake-skew factor,
  ``K_G = 1 - d/(1 + (V/v)^2)`` (mjroll's extension, an estimate).
* ``none``: no ground effect.

A clamp at ``z/R = 0.4`` (the AH-64A data file's) keeps both models away from [CB55]'s unphysical ``K_G -> 0`` at
``z/R = 0.25``; at the clamp ``K_G >= 0.61`` ([CB55]) or ``0.52`` ([HAY76]). The AH-64A's hub
is at z/R = 0.53 standing on its wheels and never lower in a takeoff, so for it the clamp only
guards bad inputs (the height range of the data behind either model was not seen). ``K_G`` acts inside the converged inflow solve, never on a lagged state;
``OUT_KG`` reports it and ``OUT_LAMBDA_REF`` the reference inflow ``y``.

References
----------
[PAPER] shared/reference/roll_on_takeoff_paper.md, section II.
[DOSSIER] shared/reference/apache_data.md, sections 2, 3, 9.1-9.4, 11.
Glauert, ARC R&M 1111 (1926); [CB55] Cheeseman & Bennett, "The effect of the ground on a
helicopter rotor in forward flight", ARC R&M 3021 (1955, publ. 1957); [HAY76] Hayden, "The
effect of the ground on helicopter hovering power required", AHS 32nd Annual National V/STOL
Forum (1976); Bramwell, *Helicopter Dynamics* (profile drag form); JSBSim ``FGRotor.cpp`` (delta form, hinge-offset moments);
Talbot et al. NASA TM-84281 (1982); Prouty, *Helicopter Performance, Stability and Control*
(tail-rotor / fin blockage).
"""

import math

import numpy as np

from mjroll._jit import njit
from mjroll.layout import ROTOR_OUT, ROTOR_PARAMS
from mjroll.rotor_params import (GE_CHEESEMAN_BENNETT, GE_HAYDEN, GE_NONE,  # noqa: F401
                                 GROUND_EFFECT_MODELS, RotorParams, RotorResult, TailFinParams,
                                 rotor_params_from_dict)
from mjroll.rotor_algebra import _flap_matrix, _flap_rhs, _load_integrals, _thrust_integral

__all__ = ["ALGEBRA_SHA256", "P_RADIUS", "P_CHORD", "P_N_BLADES", "P_HINGE_OFFSET", "P_TWIST",
    "P_LIFT_SLOPE", "P_DELTA0", "P_DELTA2", "P_TIP_LOSS", "P_ROOT_CUTOUT", "P_FLAP_INERTIA",
    "P_FLAP_MASS_MOMENT", "P_BLADE_MASS", "P_FLAP_SPRING", "P_FLAP_DAMPER", "P_DELTA3",
    "P_OMEGA_NOMINAL", "P_GE_MIN_Z_OVER_R", "P_INDUCED_FACTOR", "P_INDUCED_FACTOR_MU",
    "P_GE_MODEL", "P_SIZE", "OUT_FX", "OUT_FY", "OUT_FZ", "OUT_MX", "OUT_MY", "OUT_MZ", "OUT_Q",
    "OUT_POWER", "OUT_T", "OUT_H", "OUT_Y", "OUT_A0", "OUT_A1", "OUT_B1", "OUT_LAMBDA_I", "OUT_VI",
    "OUT_CT", "OUT_MU", "OUT_CHI", "OUT_KG", "OUT_N_ITER", "OUT_LAMBDA", "OUT_LAMBDA_REF",
    "OUT_SIZE", "INFLOW_MAX_ITER", "INFLOW_TOL", "GE_NONE", "GE_CHEESEMAN_BENNETT", "GE_HAYDEN",
    "GROUND_EFFECT_MODELS", "HAYDEN_A", "HAYDEN_B", "RotorParams", "RotorResult",
    "ground_effect_deficit", "ground_effect_factor", "rotor_kernel", "rotor_eval", "rotor_loads",
    "tail_rotor_fin_correction", "TailFinParams", "rotor_params_from_dict"]

ALGEBRA_SHA256 = "936236441f8f5e9c55388276853151eed3a25bdf11eb922cc1c971970a267687"
"""SHA-256 of the generated block of :mod:`mjroll.rotor_algebra` the kernels here call.
numba's on-disk cache (``cache=True``) is keyed on a kernel's own source file, not on the
functions it calls from another module: ``tools/derive_rotor.py --write`` rewrites this line
with the algebra, so that new algebra also changes this file and the kernels that call it
are compiled again (``tests/unit/test_rotor_algebra.py`` checks that the two agree)."""

# Packed rows, declared in mjroll.layout: the parameter row P_* (ROTOR_PARAMS, built by
# RotorParams.to_array) and the output row OUT_* (ROTOR_OUT, named by RotorResult).
globals().update(ROTOR_PARAMS.constants())
globals().update(ROTOR_OUT.constants())

INFLOW_MAX_ITER = 100
INFLOW_TOL = 1e-13  # on lambda_i [-]
HAYDEN_A = 0.9926  # [HAY76] P_i,IGE/P_i,OGE = 1/(A + B (2R/z)^2)
HAYDEN_B = 0.03794
_S_EPS2 = 1e-14  # regularises sqrt(mu^2 + lambda^2) at mu = lambda = 0 [-]
_OMEGA_MIN = 1e-3  # below this rotor speed the rotor produces no loads [rad/s]



# ---------------------------------------------------------------------------------------------
# Ground effect
# ---------------------------------------------------------------------------------------------
@njit
def ground_effect_deficit(z_over_r, z_over_r_min, model):
    """Hover deficit ``d`` of a ground-effect model, ``K_G = 1 - d`` in hover [-].

    Parameters
    ----------
    z_over_r : float
        Hub height above the ground (along the shaft) over the rotor radius [-]; values below
        ``z_over_r_min`` (and NaN) are clamped, above 1e6 it is out of ground effect.
    z_over_r_min : float
        Lower clamp on z/R [-] (>= 0.25).
    model : int
        ``GE_CHEESEMAN_BENNETT``: ``(R/(4 z))^2``; ``GE_HAYDEN``:
        ``max(0, 1 - 1/(0.9926 + 0.03794 (2R/z)^2))``; ``GE_NONE``: 0.
    """
    if model == GE_NONE or z_over_r > 1e6:
        return 0.0
    zr = z_over_r
    if not (zr >= z_over_r_min):  # also catches NaN
        zr = z_over_r_min
    if model == GE_HAYDEN:
        q = 2.0 / zr
        d = 1.0 - 1.0 / (HAYDEN_A + HAYDEN_B * q * q)
        return d if d > 0.0 else 0.0
    g = 1.0 / (4.0 * zr)
    return g * g


@njit
def ground_effect_factor(z_over_r, v_over_vi, z_over_r_min, model):
    """Ground-effect factor ``K_G = 1 - d / (1 + (V/v)^2)`` [-] (see the module docstring).

    Parameters
    ----------
    z_over_r, z_over_r_min, model
        As in :func:`ground_effect_deficit`.
    v_over_vi : float
        Hub-plane speed over the induced velocity of the reference rotor out of ground effect
        V/v [-] (0 in hover; sign ignored).

    Returns
    -------
    float
        ``K_G``: [CB55] ``v_IGE = K_G v`` with ``v`` the OGE induced velocity at the same
        induced power (at constant power ``T_IGE/T_OGE = 1/K_G``); [HAY76] the same with ``v``
        at the same thrust (at constant thrust ``P_i,IGE/P_i,OGE = K_G``).
    """
    d = ground_effect_deficit(z_over_r, z_over_r_min, model)
    return 1.0 - d / (1.0 + v_over_vi * v_over_vi)


@njit
def _ge_factor_of_y(y, mu2, d):
    """K_G(y) = 1 - d y^2 / (y^2 + mu^2) and its derivative in y (hover limit at y = mu = 0)."""
    den = y * y + mu2
    if den > 1e-150:  # (den * den must not underflow)
        return 1.0 - d * y * y / den, -d * 2.0 * (y / den) * (mu2 / den)
    return 1.0 - d, 0.0


@njit
def _reference_inflow(x, mu2, d, kappa, n_newton):
    """y with kappa K_G(y) y = x: the reference (OGE) inflow behind a blade inflow x.

    ``K_G(y) y`` is strictly increasing (derivative >= 1 - 1.125 d > 0), so a few Newton steps
    from ``x/kappa`` converge; ``n_newton`` = 2 is enough for a warm start.
    """
    target = x / kappa
    y = target
    for _ in range(n_newton):
        kg, dkg = _ge_factor_of_y(y, mu2, d)
        dh = kg + y * dkg
        step = (kg * y - target) / dh if dh > 1e-12 else 0.0
        y -= step
        if abs(step) < 1e-15:
            break
    return y


@njit
def _inflow_residual(y, ct0, ct1, lamc, mu2, d, m_cb, kappa):
    """f(y), f'(y) and K_G of the inflow equation for the mirrored problem (ct0 >= 0).

    ``y`` is the momentum inflow of the reference rotor out of ground effect; the blades see
    ``x = kappa K_G y``; ``m_cb`` is 1 (Cheeseman-Bennett: the reference rotor absorbs the same
    induced power, its thrust is K_G C_T) or 0 (Hayden: the same thrust).
    """
    kg, dkg = _ge_factor_of_y(y, mu2, d)
    x = kappa * kg * y
    dx = kappa * (kg + y * dkg)
    ct = ct0 + ct1 * x
    dct = ct1 * dx
    if m_cb > 0.5:
        num = kg * ct
        dnum = dkg * ct + kg * dct
    else:
        num = ct
        dnum = dct
    lam = lamc + y
    s2 = mu2 + lam * lam + _S_EPS2
    s = math.sqrt(s2)
    gval = num / (2.0 * s)
    dg = dnum / (2.0 * s) - num * lam / (2.0 * s * s2)
    return y - gval, 1.0 - dg, kg


@njit
def _solve_inflow(ct0, ct1, lamc, mu2, d, m_cb, guess, kappa=1.0):
    """Safeguarded Newton/bisection solve of the inflow equation for the reference inflow y.

    Parameters
    ----------
    ct0, ct1 : float
        C_T = ct0 + ct1 lambda_i [-] (lambda_i = x, the inflow the blades see).
    lamc : float
        Climb inflow ratio w/(Omega R) [-].
    mu2 : float
        mu^2 [-].
    d : float
        Hover deficit of the ground-effect model (:func:`ground_effect_deficit`), 0 out of
        ground effect [-].
    m_cb : float
        1 for Cheeseman-Bennett (constant-power reference), 0 otherwise.
    guess : float
        Warm start for y [-] (any value; used only if inside the bracket).
    kappa : float
        Induced-power factor (>= 1): the blades see kappa times the momentum-theory induced
        velocity (the mass flow keeps the momentum value), so the induced power is kappa
        times the ideal in hover and in forward flight.

    Returns
    -------
    (y, n_iter, k_g)
        The blades see ``lambda_i = kappa k_g y``.
    """
    sgn = 1.0
    if ct0 < 0.0:  # mirror: y -> -y, lamc -> -lamc, ct -> -ct (ct1 unchanged, K_G even in y)
        sgn = -1.0
        ct0 = -ct0
        lamc = -lamc
        guess = -guess
    y0 = -lamc if lamc < 0.0 else 0.0
    f0, d0, k0 = _inflow_residual(y0, ct0, ct1, lamc, mu2, d, m_cb, kappa)
    n_iter = 0
    if f0 == 0.0:
        return sgn * y0, n_iter, k0
    if f0 < 0.0:
        lo = y0
        hi = y0 + 1.01 * math.sqrt(0.5 * ct0) + 1e-9
        if ct1 > 0.0:
            # only then can f(hi) be <= 0 (thrust growing with the inflow, which should not
            # happen). With ct1 <= 0, K_G <= 1 (d >= 0) and x >= 0 the numerator is at most
            # ct0 and lamc + hi >= 1.01 sqrt(ct0/2), so g(hi) < sqrt(ct0/2) / 1.01 <= hi and
            # f(hi) > 0: the evaluation, one of about six per solve, changed nothing (the
            # same iterates bit for bit)
            fh, dh, kh = _inflow_residual(hi, ct0, ct1, lamc, mu2, d, m_cb, kappa)
            while fh <= 0.0 and n_iter < 60:
                lo = hi
                hi = 2.0 * hi + 1e-6
                fh, dh, kh = _inflow_residual(hi, ct0, ct1, lamc, mu2, d, m_cb, kappa)
                n_iter += 1
    else:
        lo = 0.0
        hi = y0
    if guess > lo and guess < hi:
        y = guess
    else:
        y = 0.5 * (lo + hi)
    kg = k0
    for _ in range(INFLOW_MAX_ITER):
        n_iter += 1
        f, df, kg = _inflow_residual(y, ct0, ct1, lamc, mu2, d, m_cb, kappa)
        if f == 0.0:
            break
        if f < 0.0:
            lo = y
        else:
            hi = y
        if df > 0.0:
            yn = y - f / df
        else:
            yn = lo - 1.0
        if not (yn > lo and yn < hi):
            yn = 0.5 * (lo + hi)
        step = yn - y
        y = yn
        if abs(step) < INFLOW_TOL or hi - lo < INFLOW_TOL:
            f, df, kg = _inflow_residual(y, ct0, ct1, lamc, mu2, d, m_cb, kappa)
            break
    return sgn * y, n_iter, kg


# ---------------------------------------------------------------------------------------------
# Kernel
# ---------------------------------------------------------------------------------------------
@njit
def rotor_kernel(prm, u, v, w, p, q, r, theta0, cyclic_a1, cyclic_b1, rho, omega, hub_height,
                 lambda_i_guess, out):
    """Rotor hub loads, flapping and converged inflow; writes ``out`` in place (see OUT_*).

    This is :func:`rotor_eval` with ``solve_inflow=True``; see there for the parameters.
    """
    rotor_eval(prm, u, v, w, p, q, r, theta0, cyclic_a1, cyclic_b1, rho, omega, hub_height,
               lambda_i_guess, True, out)


@njit
def rotor_eval(prm, u, v, w, p, q, r, theta0, cyclic_a1, cyclic_b1, rho, omega, hub_height,
               lambda_i, solve_inflow, out):
    """Rotor hub loads, flapping and inflow; writes ``out`` (length >= OUT_SIZE) in place.

    Parameters
    ----------
    prm : ndarray of float64
        Rotor parameters in the P_* layout (``RotorParams.to_array()``).
    u, v, w : float
        Hub velocity relative to the air in shaft axes [m/s] (w > 0 = climb along +z_s).
    p, q, r : float
        Hub angular velocity in shaft axes [rad/s] (|p|, |q| up to ~0.5 rad/s).
    theta0 : float
        Collective pitch at the shaft axis (r = 0) [rad]; 0.75 R pitch is theta0 + 0.75 twist.
    cyclic_a1, cyclic_b1 : float
        Cyclic pitch A1, B1 [rad] in theta = ... - A1 cos psi - B1 sin psi.
    rho : float
        Air density [kg/m^3].
    omega : float
        Rotor speed relative to the shaft [rad/s] (> 0).
    hub_height : float
        Hub height above the ground along the shaft [m]; pass 1e9 (or inf) for out of ground
        effect (e.g. the tail rotor).
    lambda_i : float
        With ``solve_inflow``: warm start for the induced inflow ratio [-] (the previous
        ``out[OUT_LAMBDA_I]``; 0 is fine). Without: the prescribed induced inflow ratio (used by
        the tests to compare with brute-force quadrature at a given inflow).
    solve_inflow : bool
        True to solve Glauert's equation (normal use), False to use ``lambda_i`` as given.
    out : ndarray of float64
        Output array, see the OUT_* constants.

    Notes
    -----
    If ``omega + r <= 1e-3 rad/s`` or ``rho <= 0`` all outputs are zero (a stopped rotor
    produces no loads in this model).
    """
    for i in range(OUT_SIZE):
        out[i] = 0.0
    om = omega + r
    if not (om > _OMEGA_MIN) or not (rho > 0.0):
        out[OUT_KG] = 1.0
        return
    radius = prm[P_RADIUS]
    chord = prm[P_CHORD]
    nb = prm[P_N_BLADES]
    e_d = prm[P_HINGE_OFFSET]
    thtw = prm[P_TWIST]
    a = prm[P_LIFT_SLOPE]
    tip = prm[P_TIP_LOSS]
    ib = prm[P_FLAP_INERTIA]
    sb = prm[P_FLAP_MASS_MOMENT]
    mb = prm[P_BLADE_MASS]
    k_beta = prm[P_FLAP_SPRING]
    c_beta = prm[P_FLAP_DAMPER]

    vt = om * radius
    mux = u / vt
    muy = v / vt
    lamc = w / vt
    pb = p / om
    qb = q / om
    e = e_d / radius
    xlo = prm[P_ROOT_CUTOUT] / radius
    if xlo < e:
        xlo = e
    # radial moments int x^k dx: lift on [xlo, B], drag on [xlo, 1]
    l0 = tip - xlo
    l1 = (tip**2 - xlo**2) / 2.0
    l2 = (tip**3 - xlo**3) / 3.0
    l3 = (tip**4 - xlo**4) / 4.0
    l4 = (tip**5 - xlo**5) / 5.0
    l5 = (tip**6 - xlo**6) / 6.0
    d0 = 1.0 - xlo
    d1 = (1.0 - xlo**2) / 2.0
    d2 = (1.0 - xlo**3) / 3.0
    d3 = (1.0 - xlo**4) / 4.0
    d4 = (1.0 - xlo**5) / 5.0

    gam = rho * a * chord * radius**4 / ib
    mu_s = sb * radius / ib  # S_beta R / I_b
    mu_m = mb * radius * radius / ib  # M_b R^2 / I_b
    kb = k_beta / (ib * om * om)
    cb = c_beta / (ib * om)
    t3 = math.tan(prm[P_DELTA3])

    m00, m01, m02, m10, m11, m12, m20, m21, m22 = _flap_matrix(
        mux, muy, pb, qb, e, t3, gam, mu_s, kb, cb, l0, l1, l2, l3, l4, l5)
    # inverse by cofactors (3x3)
    c00 = m11 * m22 - m12 * m21
    c01 = m12 * m20 - m10 * m22
    c02 = m10 * m21 - m11 * m20
    det = m00 * c00 + m01 * c01 + m02 * c02
    if det == 0.0:
        det = 1e-300
    i00 = c00 / det
    i01 = (m02 * m21 - m01 * m22) / det
    i02 = (m01 * m12 - m02 * m11) / det
    i10 = c01 / det
    i11 = (m00 * m22 - m02 * m20) / det
    i12 = (m02 * m10 - m00 * m12) / det
    i20 = c02 / det
    i21 = (m01 * m20 - m00 * m21) / det
    i22 = (m00 * m11 - m01 * m10) / det

    # flap solution at lambda = lamc (x = 0) and its derivative in lambda (exactly affine)
    r0, r1, r2 = _flap_rhs(mux, muy, lamc, pb, qb, theta0, thtw, cyclic_a1, cyclic_b1, e, t3,
                           gam, mu_m, mu_s, l0, l1, l2, l3, l4, l5)
    s0, s1, s2 = _flap_rhs(mux, muy, lamc + 1.0, pb, qb, theta0, thtw, cyclic_a1, cyclic_b1, e,
                           t3, gam, mu_m, mu_s, l0, l1, l2, l3, l4, l5)
    a0_0 = i00 * r0 + i01 * r1 + i02 * r2
    a1_0 = i10 * r0 + i11 * r1 + i12 * r2
    b1_0 = i20 * r0 + i21 * r1 + i22 * r2
    s0 -= r0
    s1 -= r1
    s2 -= r2
    a0_l = i00 * s0 + i01 * s1 + i02 * s2
    a1_l = i10 * s0 + i11 * s1 + i12 * s2
    b1_l = i20 * s0 + i21 * s1 + i22 * s2

    sigma = nb * chord / (math.pi * radius)
    ct_scale = 0.5 * sigma * a
    jt0 = _thrust_integral(mux, muy, lamc, pb, qb, theta0, thtw, cyclic_a1, cyclic_b1, t3,
                           a0_0, a1_0, b1_0, e, l0, l1, l2, l3, l4, l5)
    jt1 = _thrust_integral(mux, muy, lamc + 1.0, pb, qb, theta0, thtw, cyclic_a1, cyclic_b1, t3,
                           a0_0 + a0_l, a1_0 + a1_l, b1_0 + b1_l, e, l0, l1, l2, l3, l4, l5)
    ct0 = ct_scale * jt0
    ct1 = ct_scale * (jt1 - jt0)

    mu2 = mux * mux + muy * muy
    # induced-power factor, growing with the advance ratio (capped)
    kappa = prm[P_INDUCED_FACTOR] + prm[P_INDUCED_FACTOR_MU] * math.sqrt(mu2)
    if kappa > 2.0:
        kappa = 2.0
    ge_model = prm[P_GE_MODEL]
    d_ge = ground_effect_deficit(hub_height / radius, prm[P_GE_MIN_Z_OVER_R], ge_model)
    m_cb = 1.0 if ge_model == GE_CHEESEMAN_BENNETT else 0.0
    if solve_inflow:
        guess = lambda_i
        if not (abs(guess) < 10.0):  # NaN or absurd warm start
            guess = 0.0
        y_guess = _reference_inflow(guess, mu2, d_ge, kappa, 2)
        lam_ref, n_iter, k_g = _solve_inflow(ct0, ct1, lamc, mu2, d_ge, m_cb, y_guess, kappa)
        lam_i = kappa * k_g * lam_ref
    else:
        lam_i = lambda_i
        n_iter = 0
        lam_ref = _reference_inflow(lam_i, mu2, d_ge, kappa, 50)
        k_g = _ge_factor_of_y(lam_ref, mu2, d_ge)[0]

    lam = lamc + lam_i
    fa0 = a0_0 + a0_l * lam_i
    fa1 = a1_0 + a1_l * lam_i
    fb1 = b1_0 + b1_l * lam_i
    ct = ct0 + ct1 * lam_i
    cl_ratio = 6.0 * ct / (a * sigma)
    delta = prm[P_DELTA0] + prm[P_DELTA2] * cl_ratio * cl_ratio
    jfx, jfy, jfz, jmx, jmy, jmz, jq, ifx, imx, ify, imy, ifz, imz = _load_integrals(
        mux, muy, lam, pb, qb, theta0, thtw, cyclic_a1, cyclic_b1, t3, fa0, fa1, fb1, e,
        delta / a, mu_m, mu_s, l0, l1, l2, l3, l4, l5, d0, d1, d2, d3, d4)

    kl = 0.5 * rho * chord * a * vt * vt * radius  # per-blade aerodynamic force scale [N]
    ki = ib * om * om  # per-blade inertial moment scale [N m]
    fx = nb * (kl * jfx + ki / radius * ifx)
    fy = nb * (kl * jfy + ki / radius * ify)
    thrust = nb * (kl * jfz + ki / radius * ifz)
    torque = nb * kl * radius * jq
    # hub moments: blade loads about the hub centre as passed by the hinge (its flap-axis
    # component is the spring/damper moment), aerodynamic + inertial
    mx = nb * (kl * radius * jmx + ki * imx + 0.5 * k_beta * fb1 - 0.5 * c_beta * om * fa1)
    my = nb * (kl * radius * jmy + ki * imy - 0.5 * k_beta * fa1 - 0.5 * c_beta * om * fb1)
    mz = nb * (kl * radius * jmz + ki * imz)

    out[OUT_FX] = fx
    out[OUT_FY] = fy
    out[OUT_FZ] = thrust
    out[OUT_MX] = mx
    out[OUT_MY] = my
    out[OUT_MZ] = mz
    out[OUT_Q] = torque
    out[OUT_POWER] = torque * omega
    out[OUT_T] = thrust
    out[OUT_H] = -fx
    out[OUT_Y] = fy
    out[OUT_A0] = fa0
    out[OUT_A1] = fa1
    out[OUT_B1] = fb1
    out[OUT_LAMBDA_I] = lam_i
    out[OUT_VI] = lam_i * vt
    out[OUT_CT] = ct
    out[OUT_MU] = math.sqrt(mu2)
    out[OUT_CHI] = math.atan2(math.sqrt(mu2), lam)
    out[OUT_KG] = k_g
    out[OUT_N_ITER] = n_iter
    out[OUT_LAMBDA] = lam
    out[OUT_LAMBDA_REF] = lam_ref


def rotor_loads(params, u=0.0, v=0.0, w=0.0, p=0.0, q=0.0, r=0.0, theta0=0.0, cyclic_a1=0.0,
                cyclic_b1=0.0, rho=1.225, omega=None, hub_height=1e9, lambda_i_guess=0.0,
                fixed_lambda_i=None, kernel=None):
    """Convenience wrapper for tests and trim: returns a :class:`RotorResult` (allocates).

    Parameters are those of :func:`rotor_kernel`; ``params`` may be a :class:`RotorParams` or a
    P_* array; ``omega`` defaults to the nominal rotor speed [rad/s]; ``fixed_lambda_i`` [-]
    prescribes the induced inflow instead of solving for it; ``kernel`` may be
    ``rotor_eval.py_func`` to run the plain-Python version of a jitted kernel.
    """
    prm = params.to_array() if isinstance(params, RotorParams) else np.asarray(params, float)
    if omega is None:
        omega = prm[P_OMEGA_NOMINAL]
    out = np.zeros(OUT_SIZE)
    solve = fixed_lambda_i is None
    lam_in = float(lambda_i_guess) if solve else float(fixed_lambda_i)
    (kernel or rotor_eval)(prm, float(u), float(v), float(w), float(p), float(q), float(r),
                           float(theta0), float(cyclic_a1), float(cyclic_b1), float(rho),
                           float(omega), float(hub_height), lam_in, solve, out)
    vals = [float(x) for x in out]
    vals[OUT_N_ITER] = int(out[OUT_N_ITER])
    return RotorResult(*vals)


# ---------------------------------------------------------------------------------------------
# Tail rotor / vertical fin interaction
# ---------------------------------------------------------------------------------------------
@njit
def tail_rotor_fin_correction(thrust, power, v_i, v_inplane, fin_area, disc_area, pusher,
                              k_block_pusher, k_block_tractor, k_power, k_wake_pusher,
                              k_wake_tractor):
    """Fin blockage corrections to tail-rotor thrust and power, and the wake factor at the fin.

    A simple momentum-style estimate (grade E; Prouty-type blockage): the fin of area S_fin in
    the rotor flow of a disc of area A_tr sees a velocity ``k_wake v_i`` and a drag coefficient
    ~1, so the net thrust loss fraction is ``k_block S_fin/A_tr`` with ``k_block ~ C_D k_wake^2/4``:
    0.25 for a pusher (fin in the inflow, ``~v_i``) and 1.0 for a tractor (fin in the wake,
    ``~2 v_i``). The interaction fades with the wake skew as the fraction of the fin's dynamic
    pressure that the rotor flow supplies, ``v_i^2/(v_i^2 + V^2)``.

    Parameters
    ----------
    thrust : float
        Isolated tail-rotor thrust from :func:`rotor_kernel` [N].
    power : float
        Isolated tail-rotor power [W].
    v_i : float
        Tail-rotor induced velocity [m/s].
    v_inplane : float
        Tail-rotor hub speed in its hub plane [m/s].
    fin_area : float
        Vertical-fin area blocked by the tail rotor S_fin [m^2].
    disc_area : float
        Tail-rotor disc area A_tr [m^2].
    pusher : bool
        True when the fin is on the inflow side (wake blown away from the fin).
    k_block_pusher, k_block_tractor : float
        Blockage coefficients [-] (E).
    k_power : float
        Power increment coefficient, power factor ``1 + k_power S_fin/A_tr`` (scaled like the
        blockage) [-] (E; 0: the rotor absorbs the power of its gross thrust).
    k_wake_pusher, k_wake_tractor : float
        Flow velocity at the fin over v_i [-] (E).

    Returns
    -------
    (thrust_net, power_net, wake_factor_at_fin)
        Net thrust [N], power [W], and the fin-velocity factor (velocity at the fin over v_i,
        already faded with the wake skew) [-].
    """
    vi2 = v_i * v_i
    den = vi2 + v_inplane * v_inplane
    fade = vi2 / den if den > 0.0 else 1.0
    ratio = fin_area / disc_area
    if pusher:
        kb = k_block_pusher
        kw = k_wake_pusher
    else:
        kb = k_block_tractor
        kw = k_wake_tractor
    t_factor = 1.0 - kb * ratio * fade
    if t_factor < 0.0:
        t_factor = 0.0
    p_factor = 1.0 + k_power * ratio * fade
    return thrust * t_factor, power * p_factor, kw * fade
