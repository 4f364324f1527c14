"""The one unit-suffix table: a key's suffix names its unit, and this says how to get SI.

Every loader that converts a suffixed key (scenarios: ``gross_weight_lb``; force data:
``area_ft2``; gear data: ``tire_load_main_lbf``; pilot gains: ``rate_limit_deg_s``) takes the
factor from :data:`SUFFIXES`: ``si = value * factor + offset`` (the offset is non-zero only
for a temperature in degrees Celsius). A suffix is written after the base name and an
underscore and is matched longest first (``_deg_s`` before ``_s``).

Layer 1: imports only :mod:`mjroll.units`.
"""

from __future__ import annotations

from mjroll import units

__all__ = ["SUFFIXES", "factor", "split_suffix", "to_si"]

SUFFIXES: dict[str, tuple[float, float]] = {
    # length, area, volume
    "_m": (1.0, 0.0), "_ft": (units.FT, 0.0), "_in": (units.IN, 0.0),
    "_m2": (1.0, 0.0), "_ft2": (units.FT * units.FT, 0.0), "_m3": (1.0, 0.0),
    # speed, climb rate
    "_m_s": (1.0, 0.0), "_m_per_s": (1.0, 0.0), "_kt": (units.KT, 0.0),
    "_fpm": (units.FPM, 0.0), "_ft_s": (units.FT, 0.0),
    # mass, force, pressure, power
    "_kg": (1.0, 0.0), "_lb": (units.LB, 0.0),
    "_n": (1.0, 0.0), "_lbf": (units.LBF, 0.0), "_pa": (1.0, 0.0),
    "_w": (1.0, 0.0), "_shp": (units.HP, 0.0),
    # angle, angular rate, time, frequency
    "_rad": (1.0, 0.0), "_deg": (units.DEG, 0.0),
    "_rad_per_s": (1.0, 0.0), "_deg_s": (units.DEG, 0.0), "_rpm": (units.RPM, 0.0),
    "_s": (1.0, 0.0), "_hz": (1.0, 0.0),
    # temperature (absolute), fractions
    "_k": (1.0, 0.0), "_c": (1.0, units.ZERO_CELSIUS),
    "_pct": (0.01, 0.0),
    # compound SI units of the force data (factor 1)
    "_per_rad": (1.0, 0.0), "_m2_per_rad": (1.0, 0.0), "_m3_per_rad": (1.0, 0.0),
    "_kg_m": (1.0, 0.0), "_kg_m2": (1.0, 0.0),
    "_n_m": (1.0, 0.0), "_n_m_per_rad": (1.0, 0.0), "_n_m_s_per_rad": (1.0, 0.0),
    "_n_per_m": (1.0, 0.0), "_n_s_per_m": (1.0, 0.0), "_n_s2_per_m2": (1.0, 0.0),
}
"""Suffix (with its leading underscore) -> ``(factor, offset)`` into SI."""

_LONGEST_FIRST = sorted(SUFFIXES, key=len, reverse=True)


def factor(suffix: str) -> float:
    """The factor of ``suffix`` into SI (``factor("_ft") == 0.3048``); KeyError if unknown
    or if it has an offset (a Celsius temperature is not a factor)."""
    scale, offset = SUFFIXES[suffix]
    if offset:
        raise KeyError(f"{suffix} has an offset; use to_si")
    return scale


def to_si(value: float, suffix: str) -> float:
    """``value`` in the unit of ``suffix`` converted to SI."""
    scale, offset = SUFFIXES[suffix]
    return value * scale + offset


def split_suffix(key: str, accepted=None) -> tuple[str, str]:
    """``(base, suffix)`` of a key (``"rate_limit_deg_s"`` -> ``("rate_limit", "_deg_s")``),
    the longest suffix of ``accepted`` (default: all of :data:`SUFFIXES`) that the key ends
    with; ``(key, "")`` when none fits."""
    for suffix in (_LONGEST_FIRST if accepted is None
                   else sorted(accepted, key=len, reverse=True)):
        if suffix and key.endswith(suffix) and len(key) > len(suffix):
            return key[:-len(suffix)], suffix
    return key, ""
