"""A vehicle's gear data file (``gear.yaml``): its loader and the classes it fills.

:func:`load_gear_data` reads the struts (one section ``strut_<type>`` per strut type the
vehicle's wheels name), the brakes, the runway friction and the landing limits with the strict
reader (:mod:`mjroll.yamlio`), converts the suffixed keys to SI and checks every value's range;
:func:`check_wheels` checks the file against the vehicle's wheel list (every strut and tyre type
a wheel names is there, nothing unused). A bad file raises :class:`GearDataError` (one line
naming the file, key, value and what is allowed). The laws that use these numbers (gas spring,
orifice, brakes) are :mod:`mjroll.gear`'s; this module is apart from them so that ``mjroll
validate`` loads a vehicle without numba.

Layer 4 (with the force data; it imports the input layer and :mod:`mjroll.atmosphere`).
"""

from __future__ import annotations

import difflib
import functools
import math
from dataclasses import dataclass, field
from pathlib import Path

from mjroll import yamlio
from mjroll.atmosphere import SEA_LEVEL_PRESSURE
from mjroll.errors import InputDataError, show
from mjroll.suffixes import factor as _si

GRADES = ("A", "B", "C", "E")


class GearDataError(InputDataError):
    """A bad gear data file: the message names the file, the key, the value and what is allowed."""


# --------------------------------------------------------------------------- force laws


@dataclass(frozen=True)
class StrutParams:
    """One shock strut (see the module docstring for the law). SI units."""

    piston_area: float  # [m^2]
    gas_volume: float  # [m^3] at full extension
    preload_pressure: float  # [Pa] absolute, at full extension
    polytropic_exponent: float  # [-]
    orifice_compression: float  # [N s^2/m^2]
    orifice_rebound: float  # [N s^2/m^2]
    orifice_relief_force: float  # [N]
    seal_friction: float  # [N]

    def gas_force(self, stroke: float, ambient_pressure: float = SEA_LEVEL_PRESSURE) -> float:
        """Air-spring force [N] at ``stroke`` [m]."""
        from mjroll.gear import strut_gas_force   # the law, with its kernels (numba)

        return float(strut_gas_force(stroke, self.piston_area, self.gas_volume,
                                     self.preload_pressure, self.polytropic_exponent,
                                     ambient_pressure))

    @property
    def max_stroke(self) -> float:
        """Stroke at which the gas volume would reach zero [m] (the law's singularity)."""
        return self.gas_volume / self.piston_area


@dataclass(frozen=True)
class BrakeParams:
    """Main-wheel brakes and anti-skid."""

    max_torque: float  # [N m] per wheel
    antiskid_efficiency: float  # [-]
    tire_fore_aft_stiffness: float  # [N/m]
    tire_fore_aft_damping: float  # [N s/m]


@dataclass(frozen=True)
class RunwayParams:
    """Tyre-runway friction."""

    friction_dry: float  # [-] default tyre sliding friction (MuJoCo contact friction)
    friction_wet: float  # [-]
    rolling_friction: float  # [-] rolling resistance coefficient


@dataclass(frozen=True)
class GearLimits:
    """What the gear takes in a landing: above either, a touchdown is a hard landing."""

    touchdown_sink_rate: float  # [m/s]
    tire_load: dict  # [N] peak load on one tyre, per tyre type (limits.tire_load_<type>_lbf)


@dataclass(frozen=True)
class GearData:
    """Every gear parameter with where it came from (``provenance``: ``section.key`` -> entry)."""

    struts: dict  # strut type -> StrutParams (the file's sections strut_<type>)
    brakes: BrakeParams
    runway: RunwayParams
    limits: GearLimits
    ambient_pressure: float = SEA_LEVEL_PRESSURE
    source: str = ""
    provenance: dict = field(default_factory=dict, repr=False)


# key -> (field name, factor into SI, lowest allowed, highest allowed), per section
_STRUT_KEYS = {
    "piston_area_m2": ("piston_area", 1.0, 1e-5, 0.1),
    "gas_volume_extended_m3": ("gas_volume", 1.0, 1e-6, 0.1),
    "preload_pressure_pa": ("preload_pressure", 1.0, 1.1e5, 1e8),
    "polytropic_exponent": ("polytropic_exponent", 1.0, 1.0, 1.4),
    "orifice_compression_n_s2_per_m2": ("orifice_compression", 1.0, 0.0, 1e7),
    "orifice_rebound_n_s2_per_m2": ("orifice_rebound", 1.0, 0.0, 1e7),
    "orifice_relief_force_n": ("orifice_relief_force", 1.0, 1.0, 1e7),
    "seal_friction_n": ("seal_friction", 1.0, 0.0, 1e5),
}
STRUT_PREFIX = "strut_"
"""A section ``strut_<type>`` declares the strut type ``<type>`` a wheel names (``strut:``)."""
TIRE_LOAD_KEY = "tire_load_{}_lbf"
"""``limits.tire_load_<type>_lbf``: the landing limit of the tyre type ``<type>``."""
_SECTIONS = {
    "brakes": ({
        "max_torque_n_m": ("max_torque", 1.0, 0.0, 1e6),
        "antiskid_efficiency": ("antiskid_efficiency", 1.0, 0.05, 1.0),
        "tire_fore_aft_stiffness_n_per_m": ("tire_fore_aft_stiffness", 1.0, 1e3, 1e8),
        "tire_fore_aft_damping_n_s_per_m": ("tire_fore_aft_damping", 1.0, 0.0, 1e7),
    }, BrakeParams),
    "runway": ({
        "friction_dry": ("friction_dry", 1.0, 0.05, 1.5),
        "friction_wet": ("friction_wet", 1.0, 0.05, 1.5),
        "rolling_friction": ("rolling_friction", 1.0, 0.0, 0.2),
    }, RunwayParams),
    "limits": ({
        "touchdown_sink_rate_ft_s": ("touchdown_sink_rate", _si("_ft_s"), 1.0, 50.0),
    }, GearLimits),
}
_TIRE_LOAD = (_si("_lbf"), 1e2, 1e6)   # factor into SI, lowest and highest allowed


def default_gear_path() -> Path:
    """Path of the default vehicle's gear data (``assets/apache/gear.yaml``)."""
    from mjroll.vehicles import DEFAULT_VEHICLE, vehicle_spec

    return vehicle_spec(DEFAULT_VEHICLE).gear_data


def _nearest(key, allowed):
    match = difflib.get_close_matches(key, allowed, n=1)
    return f"; did you mean {match[0]!r}?" if match else f"; allowed: {', '.join(sorted(allowed))}"


def _entry(path, where, entry, provenance):
    if not isinstance(entry, dict) or "value" not in entry:
        raise GearDataError(f"{path}: {where} = {show(entry)}: expected a mapping with 'value', "
                            "'grade' and 'source'")
    grade = entry.get("grade")
    if grade not in GRADES:
        raise GearDataError(f"{path}: {where}.grade = {grade!r}: allowed: A, B, C, E")
    if not entry.get("source"):
        raise GearDataError(f"{path}: {where}: no 'source'")
    if grade == "E" and not (entry.get("why") or entry.get("calibrated_to")):
        raise GearDataError(f"{path}: {where}: an estimate (grade E) must say 'why' or "
                            "'calibrated_to'")
    provenance[where] = entry
    return entry["value"]


def load_gear_data(path=None) -> GearData:
    """Read a gear data file (the default vehicle's ``gear.yaml`` by default) into
    :class:`GearData`.

    Every entry is ``{value, grade, source}`` (grade E also ``why`` or ``calibrated_to``);
    keys carry their unit suffix. A missing, unknown or out-of-range key raises
    :class:`GearDataError` naming the file, the key, the value and what is allowed; there
    are no defaults in code. Parsed files are cached by path and modification time (every
    Vehicle reads it; parsing costs ~7 ms).
    """
    path = Path(path) if path is not None else default_gear_path()
    try:
        stamp = path.stat().st_mtime_ns
    except OSError as exc:
        raise GearDataError(f"{path}: cannot read ({exc.strerror})") from None
    return _load_gear_data(str(path), stamp)


def _number(path, where, entry, provenance, factor, lo, hi):
    value = _entry(path, where, entry, provenance)
    if (isinstance(value, bool) or not isinstance(value, (int, float))
            or not math.isfinite(value) or not lo <= value <= hi):
        raise GearDataError(f"{path}: {where} = {value!r}: allowed a number from "
                            f"{lo:g} to {hi:g}")
    return float(value) * factor


def _section(path, section, sec, keys, provenance, extra=()):
    """The SI values of one section's declared keys (``extra``: more keys it may hold)."""
    for key in sec:
        if key not in keys and key not in extra:
            raise GearDataError(f"{path}: {section}.{key}: unknown key{_nearest(key, keys)}")
    kwargs = {}
    for key, (name, factor, lo, hi) in keys.items():
        where = f"{section}.{key}"
        if key not in sec:
            raise GearDataError(f"{path}: {where}: missing")
        kwargs[name] = _number(path, where, sec[key], provenance, factor, lo, hi)
    return kwargs


@functools.lru_cache(maxsize=16)
def _load_gear_data(name: str, stamp: int) -> GearData:
    path = Path(name)
    raw = yamlio.read_yaml(path, str(path), GearDataError)
    allowed = ", ".join(list(_SECTIONS) + [f"{STRUT_PREFIX}<type>"])
    if not isinstance(raw, dict):
        raise GearDataError(f"{path}: expected a mapping of sections {allowed}")
    for section in raw:
        if section not in _SECTIONS and not str(section).startswith(STRUT_PREFIX):
            raise GearDataError(f"{path}: {section}: unknown section"
                                f"{_nearest(str(section), list(_SECTIONS))} (allowed: {allowed})")
    provenance: dict = {}
    built = {}
    for section, (keys, cls) in _SECTIONS.items():
        sec = raw.get(section)
        if not isinstance(sec, dict):
            raise GearDataError(f"{path}: {section}: missing section (or not a mapping)")
        extra = [k for k in sec if section == "limits" and _tire_type(k) is not None]
        kwargs = _section(path, section, sec, keys, provenance, extra)
        if section == "limits":
            kwargs["tire_load"] = {_tire_type(k): _number(path, f"limits.{k}", sec[k],
                                                          provenance, *_TIRE_LOAD)
                                   for k in extra}
        built[section] = cls(**kwargs)
    struts = {}
    for section in raw:
        if not section.startswith(STRUT_PREFIX):
            continue
        sec = raw[section]
        if not isinstance(sec, dict):
            raise GearDataError(f"{path}: {section}: not a mapping of strut data")
        s = StrutParams(**_section(path, section, sec, _STRUT_KEYS, provenance))
        if not s.preload_pressure > SEA_LEVEL_PRESSURE:
            raise GearDataError(f"{path}: {section}.preload_pressure_pa = {s.preload_pressure:g}: "
                                f"allowed above the ambient {SEA_LEVEL_PRESSURE:g} Pa")
        struts[section[len(STRUT_PREFIX):]] = s
    if not struts:
        raise GearDataError(f"{path}: no strut section: allowed one {STRUT_PREFIX}<type> section "
                            "per strut type the vehicle's wheels name")
    return GearData(struts, built["brakes"], built["runway"], built["limits"],
                    source=str(path), provenance=provenance)


def _tire_type(key):
    """The tyre type of a ``limits`` key ``tire_load_<type>_lbf`` (None if it is not one)."""
    head, tail = TIRE_LOAD_KEY.split("{}")
    key = str(key)
    if key.startswith(head) and key.endswith(tail) and len(key) > len(head) + len(tail):
        return key[len(head):-len(tail)]
    return None


def check_wheels(gear_data: GearData, spec) -> None:
    """Refuse a vehicle whose wheels (``spec.wheels``, its manifest's list) and gear data do
    not match: a wheel naming a strut type the gear data lacks, a tyre type without a landing
    limit, or a strut section no wheel uses (a typo). One line naming the file, the key, the
    value and what is allowed."""
    for i, w in enumerate(spec.wheels):
        if w.strut not in gear_data.struts:
            raise GearDataError(
                f"{spec.manifest}: wheels[{i}].strut = {w.strut!r}: allowed a strut type of "
                f"{gear_data.source} ({', '.join(sorted(gear_data.struts))}: its sections "
                f"{STRUT_PREFIX}<type>)")
        if w.tire not in gear_data.limits.tire_load:
            raise GearDataError(
                f"{spec.manifest}: wheels[{i}].tire = {w.tire!r}: {gear_data.source} has no "
                f"limits.{TIRE_LOAD_KEY.format(w.tire)} (allowed: "
                f"{', '.join(sorted(gear_data.limits.tire_load)) or 'none'})")
    used = {w.strut for w in spec.wheels}
    for name in gear_data.struts:
        if name not in used:
            raise GearDataError(
                f"{gear_data.source}: {STRUT_PREFIX}{name}: no wheel of {spec.manifest} uses "
                f"this strut type (allowed: {', '.join(sorted(used))})")
    tires = {w.tire for w in spec.wheels}
    for name in gear_data.limits.tire_load:
        if name not in tires:
            raise GearDataError(
                f"{gear_data.source}: limits.{TIRE_LOAD_KEY.format(name)}: no wheel of "
                f"{spec.manifest} has this tyre type (allowed: {', '.join(sorted(tires))})")
