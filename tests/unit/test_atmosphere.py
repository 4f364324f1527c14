"""ISA checks against the published standard tables and the ideal gas law.

Table values: U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562), Table I. The geopotential
rows (pressure altitude H) are the ICAO Doc 7488 values; the geometric rows (Z) are converted
with H = r0 Z / (r0 + Z), r0 = 6356766 m, to show which altitude mjroll takes.
"""

import math

import pytest

from mjroll import atmosphere as atm
from mjroll import units


def agrees(x, ref, n=4):
    """True when x matches the table value ref to n significant figures (half a unit in the
    n-th digit of ref), without the double-rounding trap of comparing rounded strings."""
    unit_in_last_place = 10.0 ** (math.floor(math.log10(abs(ref))) - n + 1)
    return abs(x - ref) <= 0.5 * unit_in_last_place


# geopotential H [m]: T [K], p [Pa], rho [kg/m^3]   (USSA76 / ICAO Doc 7488)
GEOPOTENTIAL_TABLE = {
    0: (288.15, 101325.0, 1.2250),
    1000: (281.65, 89874.6, 1.11164),
    2000: (275.15, 79495.2, 1.00649),
    5000: (255.65, 54019.9, 0.736116),
    11000: (216.65, 22632.1, 0.363918),
    15000: (216.65, 12044.6, 0.193674),
    20000: (216.65, 5474.89, 0.0880349),
}

# geometric Z [m]: T [K], p [Pa], rho [kg/m^3]   (USSA76 Table I, geometric-altitude rows)
GEOMETRIC_TABLE = {
    1000: (281.651, 8.9876e4, 1.1117),
    2000: (275.154, 7.9501e4, 1.0066),
    5000: (255.676, 5.4048e4, 7.3643e-1),
    11000: (216.774, 2.2700e4, 3.6480e-1),
    15000: (216.650, 1.2111e4, 1.9476e-1),
}

EARTH_RADIUS_USSA76 = 6356766.0  # [m]


@pytest.mark.parametrize("h", sorted(GEOPOTENTIAL_TABLE))
def test_standard_table_geopotential(h):
    t, p, rho = GEOPOTENTIAL_TABLE[h]
    a = atm.atmosphere(float(h))
    assert agrees(a.temperature, t)
    assert agrees(a.pressure, p)
    assert agrees(a.density, rho)
    assert agrees(atm.isa_temperature(h), t)
    assert agrees(atm.isa_pressure(h), p)
    assert agrees(atm.isa_density(h), rho)


@pytest.mark.parametrize("z", sorted(GEOMETRIC_TABLE))
def test_standard_table_geometric_rows(z):
    t, p, rho = GEOMETRIC_TABLE[z]
    h = EARTH_RADIUS_USSA76 * z / (EARTH_RADIUS_USSA76 + z)
    a = atm.atmosphere(h)
    assert agrees(a.temperature, t)
    assert agrees(a.pressure, p)
    assert agrees(a.density, rho)


def test_sea_level_values():
    a = atm.atmosphere(0.0)
    assert a.density == pytest.approx(1.225, abs=5e-5)
    assert a.pressure == 101325.0
    assert a.temperature == 288.15
    assert a.speed_of_sound == pytest.approx(340.29, abs=5e-3)
    assert atm.SEA_LEVEL_DENSITY == pytest.approx(1.225, abs=5e-5)
    assert a.density_altitude == pytest.approx(0.0, abs=1e-6)
    assert a.isa_deviation == 0.0
    assert a.density_ratio == pytest.approx(1.0)


def test_speed_of_sound_tropopause():
    # USSA76: 295.07 m/s at 216.65 K
    assert atm.speed_of_sound(216.65) == pytest.approx(295.07, abs=5e-3)


def test_lapse_rate_and_isothermal_layer():
    assert atm.isa_temperature(1000.0) - atm.isa_temperature(0.0) == pytest.approx(-6.5)
    assert atm.isa_temperature(12000.0) == pytest.approx(216.65)
    assert atm.isa_temperature(19999.0) == pytest.approx(216.65)
    assert atm.isa_temperature(25000.0) == pytest.approx(221.65)
    # continuity of pressure across the layer boundaries
    for hb in (11000.0, 20000.0):
        assert atm.isa_pressure(hb - 1e-6) == pytest.approx(atm.isa_pressure(hb + 1e-6), rel=1e-9)


@pytest.mark.parametrize("h", [-1000.0, 0.0, 1234.5, 4572.0, 11000.0, 15000.0, 20000.0, 26000.0])
def test_density_altitude_equals_pressure_altitude_on_isa_day(h):
    a = atm.atmosphere(h)
    assert a.density_altitude == pytest.approx(h, abs=1e-6)
    assert atm.pressure_altitude_from_pressure(a.pressure) == pytest.approx(h, abs=1e-6)


@pytest.mark.parametrize("h,dt", [(0.0, 20.0), (0.0, -15.0), (1219.2, 35.0), (3048.0, 10.0), (12000.0, 5.0)])
def test_hot_day_density_from_ideal_gas_at_unchanged_pressure(h, dt):
    a = atm.atmosphere(h, isa_deviation=dt)
    t = atm.isa_temperature(h) + dt
    p = atm.isa_pressure(h)
    assert a.pressure == pytest.approx(p, rel=1e-12)           # pressure unchanged
    assert a.temperature == pytest.approx(t, rel=1e-12)
    assert a.density == pytest.approx(p / (287.05287 * t), rel=1e-12)
    assert a.speed_of_sound == pytest.approx(math.sqrt(1.4 * 287.05287 * t), rel=1e-12)
    assert a.isa_deviation == pytest.approx(dt, abs=1e-9)
    # the ISA density at the density altitude is the actual density
    assert atm.isa_density(a.density_altitude) == pytest.approx(a.density, rel=1e-10)
    if dt > 0:
        assert a.density_altitude > h
    else:
        assert a.density_altitude < h


def test_hot_day_density_altitude_rule_of_thumb():
    # ISA+20 at sea level: density altitude about 2,300 ft (the ~120 ft per degC rule)
    a = atm.atmosphere(0.0, isa_deviation=20.0)
    assert 2200.0 < a.density_altitude / units.FT < 2400.0


def test_oat_and_deviation_agree():
    h = 1500.0
    t = atm.isa_temperature(h) + 12.0
    assert atm.atmosphere(h, t) == atm.atmosphere(h, isa_deviation=12.0)
    assert atm.temperature_from_isa_deviation(h, 12.0) == pytest.approx(t)


def test_atmosphere_is_frozen():
    a = atm.atmosphere(0.0)
    with pytest.raises(AttributeError):
        a.density = 1.0


@pytest.mark.parametrize(
    "call",
    [
        lambda: atm.atmosphere(-6000.0),
        lambda: atm.atmosphere(40000.0),
        lambda: atm.atmosphere(float("nan")),
        lambda: atm.atmosphere(float("inf")),
        lambda: atm.atmosphere("high"),
        lambda: atm.atmosphere(True),
        lambda: atm.atmosphere(0.0, 15.0),            # a Celsius value where kelvin is wanted
        lambda: atm.atmosphere(0.0, 288.15, isa_deviation=0.0),
        lambda: atm.atmosphere(0.0, isa_deviation=float("nan")),
        lambda: atm.atmosphere(0.0, isa_deviation=-200.0),
        lambda: atm.air_density(-1.0, 288.15),
        lambda: atm.speed_of_sound(0.0),
        lambda: atm.density_altitude(0.0),
        lambda: atm.pressure_altitude_from_pressure(200000.0),
        lambda: atm.isa_temperature(None),
    ],
)
def test_out_of_range_input_raises_value_error(call):
    with pytest.raises(ValueError) as info:
        call()
    assert str(info.value)


def test_atmosphere_imports_only_units():
    """Layer 2: atmosphere.py may import nothing from mjroll but units."""
    import ast
    import inspect

    tree = ast.parse(inspect.getsource(atm))
    imported = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            imported.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            imported.update(f"{node.module}.{a.name}" for a in node.names)
    ours = {name for name in imported if name.startswith("mjroll")}
    assert ours == {"mjroll.units"}
