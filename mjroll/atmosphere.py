"""International Standard Atmosphere with a temperature offset; density altitude.

Pure functions of floats (``math`` only). Altitudes are *geopotential* pressure altitudes [m]
as in ICAO Doc 7488 and the U.S. Standard Atmosphere 1976 (USSA76) below 32 km: a pressure
altitude is, by definition, the ISA altitude at which the standard pressure equals the
ambient pressure. A non-standard day keeps that pressure and changes the temperature, so the
density follows from the ideal gas law at the actual temperature and the *unchanged* pressure.

Layers modelled (geopotential altitude, base temperature, lapse rate):

=============  ===============  =============  =================
layer          altitudes [m]    T at base [K]  lapse dT/dh [K/m]
=============  ===============  =============  =================
troposphere    -5000 to 11000   288.15 at 0 m  -0.0065
tropopause     11000 to 20000   216.65         0
stratosphere   20000 to 32000   216.65         +0.001
=============  ===============  =============  =================

The troposphere is extended below sea level to -5 km as in ICAO Doc 7488.

Symbols: ``p`` pressure [Pa], ``T`` temperature [K], ``rho`` density [kg/m^3],
``a`` speed of sound [m/s], ``h`` geopotential pressure altitude [m], ``L`` lapse rate [K/m],
``R`` specific gas constant of dry air [J/(kg K)], ``gamma`` ratio of specific heats [-].

Limitations: dry air; geopotential altitudes only (a geometric altitude ``z`` is
``h = r0 z / (r0 + z)`` with ``r0 = 6356766 m``, a 0.16 % correction at 10 km, left to the
caller); density altitude outside -5..32 km is extrapolated with the end layers' laws.

References: U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562), Table I and eqs. 33a/33b;
ICAO Doc 7488/3, Manual of the ICAO Standard Atmosphere.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from mjroll import units

__all__ = [
    "Atmosphere",
    "GAS_CONSTANT_AIR",
    "HEAT_CAPACITY_RATIO",
    "MAX_ALTITUDE",
    "MIN_ALTITUDE",
    "SEA_LEVEL_DENSITY",
    "SEA_LEVEL_PRESSURE",
    "SEA_LEVEL_SPEED_OF_SOUND",
    "SEA_LEVEL_TEMPERATURE",
    "air_density",
    "atmosphere",
    "density_altitude",
    "isa_density",
    "isa_pressure",
    "isa_temperature",
    "pressure_altitude_from_pressure",
    "speed_of_sound",
    "temperature_from_isa_deviation",
]

GAS_CONSTANT_AIR = 287.05287          # [J/(kg K)] R* / M0 of USSA76 (8314.32 / 28.9644)
HEAT_CAPACITY_RATIO = 1.4             # [-] gamma of dry air
SEA_LEVEL_TEMPERATURE = 288.15        # [K] (15 degC)
SEA_LEVEL_PRESSURE = 101325.0         # [Pa]
SEA_LEVEL_DENSITY = SEA_LEVEL_PRESSURE / (GAS_CONSTANT_AIR * SEA_LEVEL_TEMPERATURE)  # 1.2250
SEA_LEVEL_SPEED_OF_SOUND = math.sqrt(
    HEAT_CAPACITY_RATIO * GAS_CONSTANT_AIR * SEA_LEVEL_TEMPERATURE
)  # 340.294 m/s

MIN_ALTITUDE = -5000.0                # [m] lowest pressure altitude accepted
MAX_ALTITUDE = 32000.0                # [m] highest pressure altitude accepted
MIN_TEMPERATURE = 150.0               # [K] sanity bounds on an ambient temperature
MAX_TEMPERATURE = 400.0               # [K]

# (base geopotential altitude [m], lapse rate [K/m]) for each layer, lowest first; the
# troposphere's base is sea level (its law also holds down to MIN_ALTITUDE).
_LAYER_BASES = (0.0, 11000.0, 20000.0)
_LAYER_LAPSES = (-0.0065, 0.0, 0.001)


def _layer_table():
    """Base temperature [K] and pressure [Pa] of each layer, integrated from sea level."""
    temps, pressures = [SEA_LEVEL_TEMPERATURE], [SEA_LEVEL_PRESSURE]
    for i in range(1, len(_LAYER_BASES)):
        dh = _LAYER_BASES[i] - _LAYER_BASES[i - 1]
        t_b, p_b, lapse = temps[-1], pressures[-1], _LAYER_LAPSES[i - 1]
        t_top = t_b + lapse * dh
        temps.append(t_top)
        pressures.append(_pressure_in_layer(p_b, t_b, lapse, dh))
    return tuple(temps), tuple(pressures)


def _pressure_in_layer(p_base, t_base, lapse, dh):
    """Hydrostatic pressure [Pa] a height ``dh`` [m] above a layer base (USSA76 eqs. 33a/b)."""
    if lapse == 0.0:
        return p_base * math.exp(-units.G0 * dh / (GAS_CONSTANT_AIR * t_base))
    return p_base * ((t_base + lapse * dh) / t_base) ** (-units.G0 / (GAS_CONSTANT_AIR * lapse))


_LAYER_TEMPS, _LAYER_PRESSURES = _layer_table()
_LAYER_DENSITIES = tuple(
    p / (GAS_CONSTANT_AIR * t) for p, t in zip(_LAYER_PRESSURES, _LAYER_TEMPS)
)


@dataclass(frozen=True)
class Atmosphere:
    """Ambient air state at one point.

    Attributes
    ----------
    pressure : float
        Static pressure [Pa].
    temperature : float
        Outside air temperature [K].
    density : float
        Air density [kg/m^3].
    speed_of_sound : float
        [m/s].
    pressure_altitude : float
        Geopotential pressure altitude [m].
    density_altitude : float
        ISA altitude with the same density [m].
    """

    pressure: float
    temperature: float
    density: float
    speed_of_sound: float
    pressure_altitude: float
    density_altitude: float

    @property
    def isa_deviation(self) -> float:
        """Temperature minus the ISA temperature at the pressure altitude [K]."""
        return self.temperature - isa_temperature(self.pressure_altitude)

    @property
    def density_ratio(self) -> float:
        """sigma = rho / rho_0 [-]."""
        return self.density / SEA_LEVEL_DENSITY


def _finite(name, value, unit):
    if isinstance(value, bool):
        raise ValueError(f"{name} must be a number [{unit}], got {value!r}")
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"{name} must be a number [{unit}], got {value!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite [{unit}], got {value!r}")
    return x


def _check_altitude(pressure_altitude):
    h = _finite("pressure_altitude", pressure_altitude, "m")
    if not MIN_ALTITUDE <= h <= MAX_ALTITUDE:
        raise ValueError(
            f"pressure_altitude = {h:g} m is outside the modelled atmosphere "
            f"({MIN_ALTITUDE:g} to {MAX_ALTITUDE:g} m)"
        )
    return h


def _check_temperature(temperature, what="temperature"):
    t = _finite(what, temperature, "K")
    if not MIN_TEMPERATURE <= t <= MAX_TEMPERATURE:
        raise ValueError(
            f"{what} = {t:g} K is outside {MIN_TEMPERATURE:g} to {MAX_TEMPERATURE:g} K "
            "(temperatures are absolute, in kelvin)"
        )
    return t


def _layer_index(h):
    """Index of the layer holding geopotential altitude ``h`` [m] (end layers extend)."""
    i = 0
    while i + 1 < len(_LAYER_BASES) and h >= _LAYER_BASES[i + 1]:
        i += 1
    return i


def isa_temperature(pressure_altitude: float) -> float:
    """ISA temperature [K] at a geopotential pressure altitude [m] (-5000 to 32000 m)."""
    h = _check_altitude(pressure_altitude)
    i = _layer_index(h)
    return _LAYER_TEMPS[i] + _LAYER_LAPSES[i] * (h - _LAYER_BASES[i])


def isa_pressure(pressure_altitude: float) -> float:
    """Static pressure [Pa] at a geopotential pressure altitude [m] (-5000 to 32000 m).

    By the definition of pressure altitude this holds on any day, standard or not.
    """
    h = _check_altitude(pressure_altitude)
    i = _layer_index(h)
    return _pressure_in_layer(
        _LAYER_PRESSURES[i], _LAYER_TEMPS[i], _LAYER_LAPSES[i], h - _LAYER_BASES[i]
    )


def isa_density(altitude: float) -> float:
    """ISA-day density [kg/m^3] at a geopotential altitude [m] (-5000 to 32000 m)."""
    return air_density(isa_pressure(altitude), isa_temperature(altitude))


def pressure_altitude_from_pressure(pressure: float) -> float:
    """Geopotential pressure altitude [m] at which the ISA pressure equals ``pressure`` [Pa]."""
    p = _finite("pressure", pressure, "Pa")
    p_min, p_max = isa_pressure(MAX_ALTITUDE), isa_pressure(MIN_ALTITUDE)
    if not p_min <= p <= p_max:
        raise ValueError(
            f"pressure = {p:g} Pa is outside the modelled atmosphere ({p_min:.6g} to {p_max:.6g} Pa)"
        )
    i = 0
    while i + 1 < len(_LAYER_BASES) and p <= _LAYER_PRESSURES[i + 1]:
        i += 1
    t_b, p_b, lapse = _LAYER_TEMPS[i], _LAYER_PRESSURES[i], _LAYER_LAPSES[i]
    if lapse == 0.0:
        dh = -GAS_CONSTANT_AIR * t_b / units.G0 * math.log(p / p_b)
    else:
        dh = t_b / lapse * ((p / p_b) ** (-GAS_CONSTANT_AIR * lapse / units.G0) - 1.0)
    return _LAYER_BASES[i] + dh


def air_density(pressure: float, temperature: float) -> float:
    """Ideal-gas density [kg/m^3] of dry air at ``pressure`` [Pa] and ``temperature`` [K]."""
    p = _finite("pressure", pressure, "Pa")
    if p <= 0.0:
        raise ValueError(f"pressure must be positive [Pa], got {p:g}")
    t = _check_temperature(temperature)
    return p / (GAS_CONSTANT_AIR * t)


def speed_of_sound(temperature: float) -> float:
    """Speed of sound [m/s] in dry air at ``temperature`` [K]."""
    t = _check_temperature(temperature)
    return math.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT_AIR * t)


def density_altitude(density: float) -> float:
    """Geopotential ISA altitude [m] at which the standard density equals ``density`` [kg/m^3].

    Beyond -5 km and 32 km the troposphere and upper-stratosphere laws are extrapolated.
    """
    rho = _finite("density", density, "kg/m^3")
    if rho <= 0.0:
        raise ValueError(f"density must be positive [kg/m^3], got {rho:g}")
    i = 0
    while i + 1 < len(_LAYER_BASES) and rho <= _LAYER_DENSITIES[i + 1]:
        i += 1
    t_b, rho_b, lapse = _LAYER_TEMPS[i], _LAYER_DENSITIES[i], _LAYER_LAPSES[i]
    if lapse == 0.0:
        dh = -GAS_CONSTANT_AIR * t_b / units.G0 * math.log(rho / rho_b)
    else:
        # rho / rho_b = (T / T_b) ** (-(g0 / (R L) + 1))
        exponent = -(units.G0 / (GAS_CONSTANT_AIR * lapse) + 1.0)
        t = t_b * (rho / rho_b) ** (1.0 / exponent)
        dh = (t - t_b) / lapse
    return _LAYER_BASES[i] + dh


def temperature_from_isa_deviation(pressure_altitude: float, isa_deviation: float) -> float:
    """Outside air temperature [K] = ISA temperature at the pressure altitude [m] + deviation [K]."""
    dt = _finite("isa_deviation", isa_deviation, "K")
    return _check_temperature(isa_temperature(pressure_altitude) + dt, "temperature (ISA + deviation)")


def atmosphere(
    pressure_altitude: float,
    temperature: float | None = None,
    *,
    isa_deviation: float | None = None,
) -> Atmosphere:
    """Air state at a pressure altitude on a standard or non-standard day.

    Parameters
    ----------
    pressure_altitude : float
        Geopotential pressure altitude [m], -5000 to 32000.
    temperature : float, optional
        Outside air temperature [K] (absolute). Give this or ``isa_deviation``, not both.
    isa_deviation : float, optional
        Temperature difference from ISA at the pressure altitude [K], e.g. +20 for ISA+20.
        With neither given the day is standard.

    Returns
    -------
    Atmosphere
        Pressure from the standard atmosphere at the pressure altitude (unchanged by the
        temperature offset), density from the ideal gas law at the actual temperature.
    """
    if temperature is not None and isa_deviation is not None:
        raise ValueError("give either temperature [K] or isa_deviation [K], not both")
    h = _check_altitude(pressure_altitude)
    if temperature is None:
        t = temperature_from_isa_deviation(h, 0.0 if isa_deviation is None else isa_deviation)
    else:
        t = _check_temperature(temperature)
    p = isa_pressure(h)
    rho = air_density(p, t)
    return Atmosphere(
        pressure=p,
        temperature=t,
        density=rho,
        speed_of_sound=speed_of_sound(t),
        pressure_altitude=h,
        density_altitude=density_altitude(rho),
    )
