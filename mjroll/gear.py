"""Landing-gear force laws: gas/oil shock struts, wheel brakes with an anti-skid limit.

Pure functions (no MuJoCo): :mod:`mjroll.gear_kernel` evaluates them each step in its compiled
pre-step kernel and hands the results to MuJoCo as joint stiffness, damping and friction (see
the gear kernel's docstring for that mapping). The parameters live in a data file,
a vehicle's ``gear.yaml`` (``assets/apache/gear.yaml``), read by :func:`mjroll.gear_data.load_gear_data` (apart from these kernels, so that
validate needs no numba).
Its strut types are its sections ``strut_<type>`` (each wheel of the vehicle manifest's
``wheels`` list names one with ``strut: <type>``), its tyre landing limits the keys
``limits.tire_load_<type>_lbf`` (a wheel's ``tire: <type>``); :func:`check_wheels` refuses a
wheel list and gear data that do not match.

Strut (one per gear leg, acting along the strut axis between the fuselage and the trailing
arm; stroke ``s`` [m] from full extension, ``s_dot`` [m/s] > 0 compressing):

* air spring, polytropic compression of the gas volume [DOSSIER s11 gap 8]::

      F_gas(s) = A_p (p0 (V0 / (V0 - A_p s))^n - p_amb)

  ``A_p`` piston area [m^2], ``V0`` gas volume at full extension [m^3], ``p0`` absolute gas
  pressure at full extension (the preload) [Pa], ``n`` polytropic exponent [-], ``p_amb``
  the ambient pressure on the outside of the piston [Pa]. The strut pushes with
  ``A_p (p0 - p_amb)`` already at full extension (preload), and the force rises without
  bound as the gas volume goes to zero, which keeps the strut off its bottom stop. (Past the
  bottom stop the vehicle holds the law at its full-stroke value: the stop carries the rest.)
* orifice (hydraulic) damping, quadratic in the stroke rate, with a different orifice
  coefficient in compression and in rebound, limited to a relief force ``F_relief`` (the
  AH-64 struts' high-impact mode: a burst disc lets the oil through a larger orifice
  [DOSSIER s6])::

      F_orifice(s_dot) = sign(s_dot) min(c s_dot^2, F_relief),
      c = c_compression if s_dot > 0 else c_rebound

* seal and bearing friction: a Coulomb force of magnitude ``F_seal`` opposing the stroke
  rate (MuJoCo's joint friction loss does it, with stiction).

Brakes (main wheels only [DOSSIER s6]): the pilot commands a fraction ``b`` in [0, 1] of the
maximum brake torque ``T_max``; the anti-skid limits the torque to what the tyre can react
without locking the wheel, an efficiency ``eta`` times the runway friction ``mu`` times the
tyre load ``N`` times the lever arm ``rho`` from the axle to the contact point::

      T_brake = min(b T_max, eta mu N rho),   F_cap = T_brake / rho

The tyre reacts the brake torque at its contact point as a fore-and-aft force of at most
``F_cap``. The force is elasto-plastic friction (a "bristle": the tyre's fore-and-aft
deflection ``z`` with stiffness ``k`` and damping ``c``)::

      z <- clip(z + v dt, -F_cap/k, F_cap/k),   F = clip(-(k z + c v), -F_cap, F_cap)

with ``v`` the contact point's speed along the wheel heading. Rolling, the deflection sits at
its limit and ``F = -F_cap sign(v)``; stopped, the deflected tyre holds the aircraft without
creeping (stiction) and a braked stop ends at rest, without chatter.

Frames and units: SI; strut forces along the strut axis, positive pushing the strut longer;
brake forces along the wheel heading, positive forward.

Limitations: one polytropic exponent for every compression rate (the dossier gives 1.1 for
slow to 1.3 for fast compression; the landing value is used); the orifice area does not
vary with the stroke (no metering pin); oil compressibility and the strut's internal
friction from bending loads are not modelled; the anti-skid is ideal (it holds the tyre at
``eta mu`` at every speed, with no cycling), so the wheels never lock; the braking force and
the tyre's side force are limited separately (no shared friction ellipse); the ambient
pressure on the struts is the sea-level standard at every altitude (a 1 % effect).

References: [DOSSIER] shared/reference/apache_data.md; 14 CFR 25.109(c)(2) (anti-skid
efficiency values), 29.493 (braked roll), 29.735 (brakes); the data file gives the source of
every number.
"""

from __future__ import annotations

from mjroll._jit import njit


@njit(cache=True)
def strut_gas_force(stroke, piston_area, gas_volume, preload_pressure, exponent, ambient_pressure):
    """Air-spring force [N] at ``stroke`` [m] from full extension (> 0 pushes the strut longer).

    Parameters
    ----------
    stroke : float
        Compression from full extension [m]; must stay below ``gas_volume / piston_area``.
    piston_area : float
        Piston (pneumatic) area [m^2].
    gas_volume : float
        Gas volume at full extension [m^3].
    preload_pressure : float
        Absolute gas pressure at full extension [Pa].
    exponent : float
        Polytropic exponent [-] (1 isothermal ... 1.4 adiabatic).
    ambient_pressure : float
        Pressure outside the piston [Pa].
    """
    ratio = gas_volume / (gas_volume - piston_area * stroke)
    return piston_area * (preload_pressure * ratio ** exponent - ambient_pressure)


@njit(cache=True)
def strut_gas_stiffness(stroke, piston_area, gas_volume, preload_pressure, exponent):
    """d F_gas / d stroke [N/m] at ``stroke`` [m] (arguments as :func:`strut_gas_force`)."""
    remaining = gas_volume - piston_area * stroke
    ratio = gas_volume / remaining
    return exponent * preload_pressure * ratio ** exponent * piston_area * piston_area / remaining


@njit(cache=True)
def orifice_coefficient(stroke_rate, compression, rebound):
    """Orifice coefficient [N s^2/m^2] that applies at ``stroke_rate`` [m/s] (> 0 compressing)."""
    return compression if stroke_rate > 0.0 else rebound


@njit(cache=True)
def strut_orifice_force(stroke_rate, compression, rebound, relief):
    """Orifice damping force [N] along the strut (> 0 pushes the strut longer, i.e. resists
    compression) at ``stroke_rate`` [m/s]: ``sign(s_dot) min(c s_dot^2, F_relief)``."""
    force = orifice_coefficient(stroke_rate, compression, rebound) * stroke_rate * stroke_rate
    if force > relief:
        force = relief
    return force if stroke_rate > 0.0 else -force


@njit(cache=True)
def brake_torque(command, max_torque, runway_friction, antiskid_efficiency, tire_load, lever_arm):
    """Brake torque capacity [N m] of one wheel: ``min(b T_max, eta mu N rho)``.

    Parameters
    ----------
    command : float
        Brake command [-], clipped to [0, 1] (fraction of the maximum torque).
    max_torque : float
        Maximum brake torque of the wheel [N m].
    runway_friction : float
        Tyre-runway friction coefficient mu [-].
    antiskid_efficiency : float
        Anti-skid efficiency eta [-] (the fraction of mu it holds the tyre at).
    tire_load : float
        Tyre normal load [N] (<= 0 in the air: no brake torque, the anti-skid's touchdown
        protection).
    lever_arm : float
        Axle to tyre contact point [m].
    """
    b = min(1.0, max(0.0, command))
    limit = antiskid_efficiency * runway_friction * max(0.0, tire_load) * lever_arm
    return min(b * max_torque, limit)


@njit(cache=True)
def brake_force(deflection, speed, dt, capacity, stiffness, damping):
    """Fore-and-aft brake force at one tyre contact [N] and the tyre's new deflection [m].

    Parameters
    ----------
    deflection : float
        Fore-and-aft tyre deflection at the start of the step [m].
    speed : float
        Speed of the contact point along the wheel heading [m/s].
    dt : float
        Time step [s].
    capacity : float
        Largest force the brake and anti-skid allow, ``T_brake / rho`` [N] (>= 0).
    stiffness : float
        Tyre fore-and-aft stiffness [N/m].
    damping : float
        Tyre fore-and-aft damping [N s/m].

    Returns
    -------
    (force, deflection) : the force along the heading [N] (< 0 retarding a forward-rolling
    wheel) and the deflection at the end of the step [m].
    """
    limit = capacity / stiffness
    z = deflection + speed * dt
    if z > limit:
        z = limit
    elif z < -limit:
        z = -limit
    force = -(stiffness * z + damping * speed)
    if force > capacity:
        force = capacity
    elif force < -capacity:
        force = -capacity
    return force, z
