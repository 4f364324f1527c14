"""A vehicle's force data file (``forces.yaml``): its loader and the classes it fills.

:func:`load_aircraft_data` reads the file with the strict reader (:mod:`mjroll.yamlio`),
converts every suffixed key to SI (:data:`mjroll.params.UNIT_SUFFIXES`), checks each value's
sign and range and the sections and keys against the parameter classes, and returns an
:class:`AircraftData`: the rotors (:mod:`mjroll.rotor_params`), the fuselage, download,
lifting surfaces and wake (:mod:`mjroll.airframe_params`), the engines
(:class:`EngineParams`) and the drive (:class:`DriveParams`). Every entry is ``{value, grade,
source}`` (grade-E entries say ``why``; calibrated ones ``calibrated_to``); the provenance is
kept. A bad file raises :class:`AircraftDataError` (one line naming the file, key, value and
what is allowed).

Apart from the force kernels (:mod:`mjroll.forces`, :mod:`mjroll.rotor`,
:mod:`mjroll.aero`, :mod:`mjroll.surfaces`, :mod:`mjroll.engine`), so that ``mjroll validate``
loads and checks a vehicle without numba.

Layer 4 (the force models' data; it imports the input layer, :mod:`mjroll.params` and the
parameter modules, no kernels).
"""

from __future__ import annotations

import difflib
import functools
import math
from dataclasses import dataclass, field, fields
from pathlib import Path

from mjroll import yamlio
from mjroll.airframe_params import (DownloadParams, FuselageParams, LiftingSurface,
                                    StabilatorScheduleParams, SurfaceParams, WakeParams)
from mjroll.errors import InputDataError, show
from mjroll.params import SIGN, UNIT_SUFFIXES, parameter, sign_ok
from mjroll.rotor_params import RotorParams, TailFinParams


@dataclass(frozen=True)
class EngineParams:
    """Engine and drive-train parameters (SI; torque in % of the aircraft's torque scale, whose
    100 % is ``power_100pct``); the data file's ``engine``. Every field is aircraft data: there
    are no defaults. Each field's meaning and unit is in its declaration."""

    count: int = parameter(
        "", "number of engines N [-], a whole number >= 2 (each rating is per engine)",
        kind="integer")
    power_100pct: float = parameter("_w", "power at 100 % torque and 100 % Nr [W]")
    transmission_limit_pct: float = parameter(
        "", "all-engines total torque limit = takeoff rating [% torque]")
    aeo_engine_limit_pct: float = parameter(
        "", "per-engine all-engines limit at SL ISA [% torque]")
    oei_contingency_pct: float = parameter(
        "", "one-engine contingency (2.5-min) rating at SL ISA [% torque]")
    oei_contingency_duration: float = parameter("_s", "contingency time allowed [s]")
    oei_30min_pct: float = parameter("", "30-min one-engine rating at SL ISA [% torque]")
    ground_roll_pct: float = parameter("", "commanded ground-roll torque [% torque]")
    failure_time_constant: float = parameter("_s", "failed-engine torque decay tau_f [s]")
    oei_rise_time_constant: float = parameter("_s", "surviving-engine rise tau_s [s]")
    accessory_power: float = parameter("_w", "accessory power [W]")
    transmission_efficiency: float = parameter("", "transmission efficiency eta [-], in (0, 1]")
    lapse_temperature_exponent: float = parameter(
        "", "m in the power lapse delta theta**(-m) [-]")
    over_torque_tolerance_pct: float = parameter(
        "", "shortfall below which no over-torque is flagged [% torque]")

    def __post_init__(self):
        if self.count < 2:
            raise ValueError(
                f"count {self.count}: allowed: 2 or more engines (mjroll's takeoffs with a "
                "failure fly on the engines left; one engine failing is an autorotation, not "
                "modelled)")
        if not 0.0 < self.transmission_efficiency <= 1.0:
            raise ValueError("transmission_efficiency must be in (0, 1]")
        if self.failure_time_constant <= 0.0 or self.oei_rise_time_constant <= 0.0:
            raise ValueError("time constants must be > 0")
        if self.oei_30min_pct > self.oei_contingency_pct:
            raise ValueError("oei_30min_pct must not exceed oei_contingency_pct")


class AircraftDataError(InputDataError):
    """A bad aircraft data file: the message names the file, key, value and what is allowed."""


_SECTIONS = ("main_rotor", "tail_rotor", "tail_rotor_fin_interaction", "fuselage", "download",
             "surfaces", "wake", "ground_effect_surfaces", "engine", "drive")
"""The sections of a force data file (each required, no other allowed; ``surfaces`` may be an
empty mapping)."""


# Documentation-only keys: kept in the file for the reader; checked elsewhere (the shaft tilt
# against the MJCF by a test) or informative. Every other key is a parameter-class field.
_INFO_KEYS = {
    "main_rotor": {"rotation", "shaft_tilt_forward_rad", "hub_height_static_m",
                   "hub_above_cg_m"},
    "tail_rotor": {"cant_rad", "rotation"},
}
_GRADES = {"A", "B", "C", "E"}
# The surface ground-influence model of mjroll.surfaces (the only one there is), and the keys of
# a surface entry that are not aerodynamic parameters (SurfaceParams).
_SURFACE_GROUND_MODEL = "wieselsberger_helmbold"
_SURFACE_KEYS = {
    "site": "the MJCF site (on the fuselage body) at its aerodynamic centre",
    "in_main_rotor_wake": "true when the main-rotor wake adds to its relative wind, false when "
                          "its wake load is in the download",
    "schedule": "optional: an airspeed schedule of its incidence (speed_1_kt, incidence_1_deg, "
                "... speed_3_kt, incidence_3_deg)",
}


@dataclass(frozen=True)
class DriveParams:
    """Rotor speed dynamics: ``I_R Omega dOmega/dt = P_delivered_to_rotors - P_rotors``; the
    data file's ``drive``.

    The rotating inertia is built from the blade data (:func:`drive_inertias`): the blades of
    both rotors about their shafts, plus these hub and drive-train parts. Each field's meaning
    and unit is in its declaration.
    """

    main_hub_inertia: float = parameter(
        "_kg_m2", "polar inertia of the main-rotor hub inboard of the hinges [kg m^2]")
    drive_inertia: float = parameter(
        "_kg_m2", "polar inertia of the rest of the drive (shafts, gears, engine power "
        "turbines) referred to the main-rotor shaft [kg m^2]")
    governor_time_constant: float = parameter(
        "_s", "time constant of the Nr recovery when power is in hand [s]")
    min_rotor_speed_pct: float = parameter(
        "", "rotor speed below which a run ends with low_rotor_speed [% Nr]")

    def __post_init__(self):
        if not (self.main_hub_inertia >= 0 and self.drive_inertia >= 0
                and self.governor_time_constant > 0 and 50.0 <= self.min_rotor_speed_pct < 100.0):
            raise ValueError("need main_hub_inertia >= 0, drive_inertia >= 0, "
                             "governor_time_constant > 0 and 50 <= min_rotor_speed_pct < 100")


def blade_polar_inertia(rotor) -> float:
    """Polar inertia of one blade about the shaft [kg m^2] from its flap data: the parallel
    axis theorem from the hinge, ``I_b + 2 e S_beta + M_b e^2`` (``I_b`` and ``S_beta``
    about the hinge at offset ``e``)."""
    e = rotor.hinge_offset
    return rotor.flap_inertia + 2.0 * e * rotor.flap_mass_moment + rotor.blade_mass * e * e


def drive_inertias(main, tail, drive: DriveParams) -> tuple[float, float, float]:
    """``(I_main, I_tail, I_total)`` [kg m^2]: the main rotor (blades + hub) about its shaft,
    the tail rotor (blades) about its shaft, and the whole rotating system referred to the
    main-rotor shaft, ``I_main + I_tail (Omega_T/Omega_M)^2 + I_drive``."""
    i_main = main.n_blades * blade_polar_inertia(main) + drive.main_hub_inertia
    i_tail = tail.n_blades * blade_polar_inertia(tail)
    ratio = tail.omega_nominal / main.omega_nominal
    return i_main, i_tail, i_main + i_tail * ratio * ratio + drive.drive_inertia


@dataclass(frozen=True)
class AircraftData:
    """Every force-model parameter of one aircraft, SI, with where it came from.

    ``provenance`` maps ``section.key`` to the entry's dict (grade, source, why,
    calibrated_to) for reports and tests.
    """

    main_rotor: RotorParams
    tail_rotor: RotorParams
    fuselage: FuselageParams
    download: DownloadParams
    surfaces: dict          # name -> mjroll.surfaces.LiftingSurface, in the file's order
    wake: WakeParams
    tail_fin: TailFinParams
    engine: EngineParams
    drive: DriveParams
    source: str = ""
    provenance: dict = field(default_factory=dict, repr=False)


def default_aircraft_path() -> Path:
    """Path of the default vehicle's force data (``assets/apache/forces.yaml``; in the wheel
    ``mjroll/_assets/apache/forces.yaml``): :func:`mjroll.vehicles.vehicle_spec`."""
    from mjroll.vehicles import DEFAULT_VEHICLE, vehicle_spec

    return vehicle_spec(DEFAULT_VEHICLE).force_data


def _section(raw, name, path):
    sec = raw.get(name)
    if not isinstance(sec, dict):
        raise AircraftDataError(file=path, key=name, allowed="section missing or not a mapping")
    return sec


def _entry_value(path, section, key, entry, provenance):
    where = f"{path}: {section}.{key}"
    if not isinstance(entry, dict) or "value" not in entry:
        raise AircraftDataError(f"{where}: expected a mapping with 'value', 'grade' and "
                                f"'source', got {show(entry)}")
    grade = entry.get("grade")
    if grade not in _GRADES:
        raise AircraftDataError(f"{where}: grade {grade!r} is not one of A, B, C, E")
    if "source" not in entry:
        raise AircraftDataError(f"{where}: no 'source'")
    if grade == "E" and not ("why" in entry or "calibrated_to" in entry):
        raise AircraftDataError(f"{where}: an estimate (grade E) must say 'why' or 'calibrated_to'")
    provenance[f"{section}.{key}"] = entry
    return entry["value"]


def data_keys(cls) -> dict:
    """Every data-file key a parameter class accepts: ``{key: (field, factor into SI)}``.

    A field ``f`` declared with the SI unit suffix ``u`` (:func:`mjroll.params.parameter`)
    is read from ``f.name + s`` for each suffix ``s`` of the same quantity in
    :data:`mjroll.params.UNIT_SUFFIXES` (``area_m2`` or ``area_ft2``).
    """
    keys = {}
    for f in fields(cls):
        for suffix, factor in UNIT_SUFFIXES[f.metadata["unit"]].items():
            if f.name + suffix in keys:  # a class that could not be read unambiguously
                raise TypeError(f"{cls.__name__}: key {f.name + suffix} fits two fields")
            keys[f.name + suffix] = (f, factor)
    return keys


def data_key(f) -> str:
    """The SI data-file key of a parameter-class field (``flap_inertia_kg_m2``)."""
    return f.name + f.metadata["unit"]


def _missing_message(path, section, f):
    others = [f.name + s for s in UNIT_SUFFIXES[f.metadata["unit"]] if s != f.metadata["unit"]]
    also = f"; {' or '.join(others)} is accepted too" if others else ""
    choices = (f"; allowed: {', '.join(f.metadata['choices'])}"
               if f.metadata["kind"] == "choice" else "")
    return (f"{path}: {section}.{data_key(f)} is missing: {f.metadata['doc']}{choices}{also}; "
            "every parameter must be in the data file (the code supplies no default)")


def _convert(path, section, key, f, value, factor):
    """The SI value of one entry after checking it against the field's kind."""
    kind = f.metadata["kind"]
    where = f"{path}: {section}.{key}: value {value!r}; allowed:"
    if kind == "choice":
        if value not in f.metadata["choices"]:
            raise AircraftDataError(f"{where} {', '.join(f.metadata['choices'])}")
        return value
    if kind == "bool":
        if not isinstance(value, bool):
            raise AircraftDataError(f"{where} true or false")
        return value
    if kind == "integer":
        if isinstance(value, bool) or not isinstance(value, int):
            raise AircraftDataError(f"{where} a whole number")
        if not sign_ok(f.name, value):
            raise AircraftDataError(f"{where} a whole number {SIGN[f.name]}")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise AircraftDataError(f"{where} a finite number")
    si = value * factor
    if not sign_ok(f.name, si):
        raise AircraftDataError(f"{where} a number {SIGN[f.name]} ({f.metadata['doc']})")
    return si


def _fields_from(path, sec, section, cls, provenance, skip=()):
    """Build parameter class ``cls`` from the mapping ``sec`` of data-file section ``section``:
    every field must be there, once, and every key must be a field or a documentation key."""
    keys = data_keys(cls)
    info = _INFO_KEYS.get(section, set())
    kwargs = {}
    for key, entry in sec.items():
        if key in skip:
            continue
        value = _entry_value(path, section, key, entry, provenance)
        if key in info:
            continue
        if key not in keys:
            near = [f for f in fields(cls) if key.startswith(f.name + "_")]
            if near:  # a known parameter with a unit of another quantity (radius_ft2)
                f = max(near, key=lambda g: len(g.name))
                accepted = [f.name + s for s in UNIT_SUFFIXES[f.metadata["unit"]]]
                raise AircraftDataError(
                    f"{path}: {section}.{key} is not a known parameter: the unit suffix does "
                    f"not fit {f.name} ({f.metadata['doc']}); allowed: {', '.join(accepted)}")
            allowed = [data_key(f) for f in fields(cls)] + sorted(info) + list(skip)
            close = difflib.get_close_matches(str(key), list(keys) + sorted(info) + list(skip),
                                              n=1)
            hint = f"did you mean '{close[0]}'? " if close else ""
            raise AircraftDataError(
                f"{path}: {section}.{key} is not a known parameter; {hint}allowed: "
                f"{', '.join(allowed)} (or the same quantity in another unit listed in "
                "mjroll.params.UNIT_SUFFIXES)")
        f, factor = keys[key]
        if f.name in kwargs:
            raise AircraftDataError(f"{path}: {section}.{key}: {f.name} is given twice")
        kwargs[f.name] = _convert(path, section, key, f, value, factor)
    for f in fields(cls):
        if f.name not in kwargs:
            raise AircraftDataError(_missing_message(path, section, f))
    try:
        obj = cls(**kwargs)
        if hasattr(obj, "to_array"):
            obj.to_array()  # some checks (stall angles, schedule order) are made there
        return obj
    except (TypeError, ValueError) as exc:
        raise AircraftDataError(f"{path}: section '{section}': {exc}") from None


def _surfaces(path, raw, prov) -> dict:
    """The ``surfaces`` mapping: name -> :class:`mjroll.surfaces.LiftingSurface`, in order.

    Each entry holds the :class:`SurfaceParams` fields, ``site``, ``in_main_rotor_wake`` and
    optionally ``schedule``; any other key is refused (file, key, value, allowed)."""
    sec = _section(raw, "surfaces", path)
    out = {}
    for name, entry in sec.items():
        where = f"surfaces.{name}"
        if not isinstance(name, str) or not name.isidentifier():
            raise AircraftDataError(file=path, key=where, value=name,
                                    allowed="a surface name of letters, digits and _")
        if not isinstance(entry, dict):
            raise AircraftDataError(file=path, key=where, value=entry,
                                    allowed="a mapping of the surface's parameters")
        params = _fields_from(path, entry, where, SurfaceParams, prov, skip=tuple(_SURFACE_KEYS))
        for key in ("site", "in_main_rotor_wake"):
            if key not in entry:
                raise AircraftDataError(f"{path}: {where}.{key} is missing: "
                                        f"{_SURFACE_KEYS[key]}; every parameter must be in "
                                        "the data file (the code supplies no default)")
        site = _entry_value(path, where, "site", entry["site"], prov)
        if not isinstance(site, str) or not site:
            raise AircraftDataError(file=path, key=f"{where}.site", value=site,
                                    allowed="the name of an MJCF site")
        in_wake = _entry_value(path, where, "in_main_rotor_wake", entry["in_main_rotor_wake"],
                               prov)
        if not isinstance(in_wake, bool):
            raise AircraftDataError(file=path, key=f"{where}.in_main_rotor_wake",
                                    value=in_wake, allowed="true or false")
        schedule = None
        if "schedule" in entry:
            if not isinstance(entry["schedule"], dict):
                raise AircraftDataError(file=path, key=f"{where}.schedule",
                                        value=entry["schedule"], allowed=_SURFACE_KEYS["schedule"])
            schedule = _fields_from(path, entry["schedule"], f"{where}.schedule",
                                    StabilatorScheduleParams, prov)
        out[name] = LiftingSurface(name, site, params, in_wake, schedule)
    return out


def check_surface_sites(data, sites, source=None) -> None:
    """Refuse a surface whose ``site`` is not among ``sites`` (the site names of the vehicle's
    MJCF; of its fuselage body when the caller knows the bodies): one line naming the data
    file, ``surfaces.<name>.site``, the value and the sites there are."""
    for name, surface in data.surfaces.items():
        if surface.site not in sites:
            close = difflib.get_close_matches(surface.site, sorted(sites), n=1)
            hint = f"did you mean '{close[0]}'? " if close else ""
            raise AircraftDataError(
                file=data.source, key=f"surfaces.{name}.site", value=surface.site,
                allowed=f"{hint}a site of the fuselage body in "
                        f"{source or 'the MJCF'}: {', '.join(sorted(sites))}")


def _check_surface_ground_effect(path, raw, prov):
    """The section ``ground_effect_surfaces`` names the surface ground-influence model (each
    surface says whether it feels the ground: its ``ground_effect``)."""
    name = "ground_effect_surfaces"
    sec = _section(raw, name, path)
    what = {"model": f"the surface ground-influence model ({_SURFACE_GROUND_MODEL})"}
    for key, entry in sec.items():
        if key not in what:
            raise AircraftDataError(f"{path}: {name}.{key} is not a known key; allowed: "
                                    f"{', '.join(what)} (each surface's ground_effect says "
                                    "whether its lift feels the ground)")
        _entry_value(path, name, key, entry, prov)
    missing = [key for key in what if key not in sec]
    if missing:
        raise AircraftDataError(f"{path}: {name}.{missing[0]} is missing: {what[missing[0]]}")
    model = sec["model"]["value"]
    if model != _SURFACE_GROUND_MODEL:
        raise AircraftDataError(f"{path}: {name}.model: value {model!r}; allowed: "
                                f"{_SURFACE_GROUND_MODEL}")


def load_aircraft_data(path=None) -> AircraftData:
    """Read an aircraft data file (the default vehicle's ``forces.yaml`` by default) into
    :class:`AircraftData`.

    Every entry is ``{value, grade, source}``; grade-E entries also carry ``why`` or
    ``calibrated_to``. Keys carry their unit suffix and are converted to SI here. Every field
    of every parameter class must be in the file (the code supplies no default); a missing,
    unknown or repeated key, an unknown section, a bad value (not finite, or of the wrong
    sign for the quantity: :data:`mjroll.params.SIGN`) or a bad grade is an
    :class:`AircraftDataError` that names the file, the key, the value and what is allowed.
    The file is read with the strict reader (:mod:`mjroll.yamlio`: no duplicate keys, no
    aliases, ``1e6`` a number).
    """
    path = Path(path) if path is not None else default_aircraft_path()
    try:
        st = path.stat()
    except OSError as exc:
        raise AircraftDataError(f"{path}: cannot read ({exc.strerror})") from None
    # read once per process and file version: every run of a sweep builds a Flight from it
    return _load_aircraft_data(str(path), st.st_mtime_ns, st.st_size)


@functools.lru_cache(maxsize=16)
def _load_aircraft_data(name: str, mtime_ns: int, size: int) -> AircraftData:
    path = Path(name)
    raw = yamlio.read_yaml(path, str(path), AircraftDataError)
    if not isinstance(raw, dict):
        raise AircraftDataError(file=path, allowed="expected a mapping of the sections "
                                + ", ".join(_SECTIONS))
    for section in raw:
        if section not in _SECTIONS:
            close = difflib.get_close_matches(str(section), _SECTIONS, n=1)
            hint = f"did you mean '{close[0]}'? " if close else ""
            raise AircraftDataError(file=path, key=str(section),
                                    allowed=f"unknown section; {hint}allowed: "
                                            + ", ".join(_SECTIONS))
    prov: dict = {}

    def params(section, cls):
        return _fields_from(path, _section(raw, section, path), section, cls, prov)

    main = params("main_rotor", RotorParams)
    tail = params("tail_rotor", RotorParams)
    fus = params("fuselage", FuselageParams)
    dl = params("download", DownloadParams)
    surfaces = _surfaces(path, raw, prov)
    _check_surface_ground_effect(path, raw, prov)
    wake = params("wake", WakeParams)
    tail_fin = params("tail_rotor_fin_interaction", TailFinParams)
    engine = params("engine", EngineParams)
    drive = params("drive", DriveParams)
    return AircraftData(main, tail, fus, dl, surfaces, wake, tail_fin, engine,
                        drive=drive, source=str(path), provenance=prov)


# =========================================================================== model object
