"""Bundled vehicles: a vehicle is a folder of data, chosen by ``vehicle.model``.

Each vehicle is a folder ``assets/<name>/`` (``mjroll/_assets/<name>/`` in the installed
wheel) with a manifest ``vehicle.yaml``::

    name: apache
    label: AH-64A                    # short display name: plot titles, report headings
    description: AH-64A Apache ...
    mjcf: ../apache.xml              # the aircraft's MJCF (paths relative to the folder)
    scene: ../runway_scene.xml       # the world it is placed in (includes the MJCF)
    force_data: forces.yaml          # rotors, airframe, engines, drive (mjroll.forces)
    gear_data: gear.yaml             # struts, brakes, runway friction (mjroll.gear)
    pilot_gains:                     # gains of each registered pilot for this vehicle
      paper: paper_pilot.yaml
    wheels:                          # the gear, in the order of every per-wheel array
      - {name: left, role: main, strut: main, tire: main, braked: true}
      - ...
    limits:
      gross_weight_lb: {min: ..., max: ..., source: ...}
      pitch_deg: {max: ..., source: ...}   # |pitch| beyond which a run ends attitude_limit
      roll_deg: {max: ..., source: ...}
      speed_kt: {max: ..., source: ...}    # fastest true airspeed a trim accepts (mjroll trim)
    initial_controls:                # at brake release, before the pilot acts
      collective_deg: {value: ..., source: ...}
      pedal_deg: {value: ..., source: ...}

Every ``limits`` and ``initial_controls`` entry carries its ``source``; the limits are what
the code enforces for this aircraft (the scenario's and the CLI's ``gross_weight_lb`` range,
the attitude that ends a run, the CLI's ``trim --speed-kt`` range), the label what the CLI's
titles call it. A number that is not finite or outside its plausible range (weights from 1 lb,
``max`` not below ``min``; attitudes 1-90 deg; speeds 1-300 kt) is refused in one line.

The ``wheels`` list is the landing gear (JSBSim's ``<contact>`` list): each wheel's ``name``
(its MJCF elements are named from it by one rule, :data:`mjroll.mjcf_contract.WHEEL_NAMES`:
``arm_<name>``, ``wheel_<name>``, ``tire_<name>``, ``strut_<name>`` ...), its ``role``
(``main``, ``tail`` or ``nose``: the pilot's ``wheel_height_main`` is the lowest ``main``
wheel, ``wheel_height_tail`` the lowest of the others), its ``strut`` type (the gear data's
section ``strut_<type>``), its ``tire`` type (the MJCF's ``tire_stiffness_<type>`` and
``tire_damping_<type>``, the gear data's ``limits.tire_load_<type>_lbf``) and whether it is
``braked`` (the brake command acts on the braked wheels, in list order). At least one wheel
is ``main`` and one is not; names are unique. A vehicle with another number of wheels is a
longer list and its MJCF, no code edit.

Nothing about an aircraft lives in code: a second helicopter is a new folder (and tests). An
unknown ``vehicle.model`` is an error that lists the ones available; a manifest that lacks a
key, has an unknown one, names a file that does not exist or a scene without the MJCF names
the code needs (:func:`mjroll.mjcf_contract.required_names`) is an error naming the
manifest, the key, the value and what is allowed (:class:`VehicleError`, an
:class:`mjroll.errors.InputDataError`). The manifest is read with the strict reader
(:mod:`mjroll.yamlio`).

Vehicles are looked up first in the folders of the environment variable
``MJROLL_VEHICLES_DIR`` (``os.pathsep``-separated; each holds ``<name>/vehicle.yaml``
folders, like JSBSim's aircraft path), then in the bundled ones. :func:`available_vehicles`
lists them all, :func:`bundled_vehicles` only the shipped ones (what the per-vehicle test runs
over), :func:`manifest_path` resolves a name, and :func:`declared_path` reads one path of a
manifest without loading the rest (for the tools under ``tools/`` that write a vehicle's
scene, solref and keyframe: they take ``--vehicle NAME``, ``tools/vehicle_arg.py``).

:func:`mjroll.vehicle_check.check_vehicle` loads and checks the *whole* vehicle (manifest,
MJCF names, force data, gear data, pilot gains) without MuJoCo, for ``mjroll validate``.

Layer 3 (beside config): reads YAML and XML, never imports mujoco.
"""

from __future__ import annotations

import difflib
import math
import os
import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from mjroll import units, yamlio
from mjroll.errors import NO_VALUE, InputDataError
from mjroll.mjcf_contract import MjcfNameError, check_mjcf_names

MANIFEST = "vehicle.yaml"
DEFAULT_VEHICLE = "apache"
"""The vehicle a scenario flies when it names none (``vehicle.model``'s default)."""
NAME_RE = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$")
VEHICLES_DIR_ENV = "MJROLL_VEHICLES_DIR"
"""Environment variable: extra folders of vehicles, searched before the bundled ones."""


class VehicleError(InputDataError):
    """A vehicle that cannot be used; the message is one line (file, key, value, allowed)."""


WHEEL_ROLES = ("main", "tail", "nose")
"""A wheel's ``role``: what the pilot's wheel-height channels and the summaries group by."""
WHEEL_KEYS = ("name", "role", "strut", "tire", "braked")
_WHEEL_NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")


@dataclass(frozen=True)
class WheelSpec:
    """One wheel of the manifest's ``wheels`` list (see the module docstring)."""

    name: str        # MJCF names derive from it (mjroll.mjcf_contract.WHEEL_NAMES)
    role: str        # one of WHEEL_ROLES
    strut: str       # strut type: the gear data's section strut_<strut>
    tire: str        # tyre type: MJCF tire_stiffness_<tire>, tire_damping_<tire>
    braked: bool     # the brake command acts on it

    @property
    def is_main(self) -> bool:
        return self.role == "main"


@dataclass(frozen=True)
class VehicleSpec:
    """One bundled vehicle (SI; paths absolute)."""

    name: str
    label: str
    description: str
    folder: Path
    manifest: Path
    mjcf: Path
    scene: Path
    force_data: Path
    gear_data: Path
    pilot_gains: dict
    min_gross_mass: float     # [kg]
    max_gross_mass: float     # [kg]
    max_pitch: float          # [rad]
    max_roll: float           # [rad]
    max_speed: float          # [m/s] true airspeed
    initial_collective: float  # [rad]
    initial_pedal: float      # [rad]
    wheels: tuple = ()        # WheelSpec, in the order of every per-wheel array
    sources: dict = field(default_factory=dict, repr=False)

    @property
    def wheel_names(self) -> tuple:
        """The wheels' names, in list order."""
        return tuple(w.name for w in self.wheels)

    def gains_file(self, pilot: str) -> Path | None:
        """This vehicle's gains file for the registered pilot ``pilot`` (None if it has none)."""
        return self.pilot_gains.get(pilot)


def _bundled_dirs() -> list[Path]:
    """The installed wheel's vehicle folder, then the source tree's."""
    here = Path(__file__).resolve().parent
    return [here / "_assets", here.parent / "assets"]


def assets_dirs() -> list[Path]:
    """Folders that hold vehicles: those of ``MJROLL_VEHICLES_DIR``, then the installed
    wheel's, then the source tree's."""
    extra = [Path(p) for p in os.environ.get(VEHICLES_DIR_ENV, "").split(os.pathsep) if p]
    return [d for d in extra + _bundled_dirs() if d.is_dir()]


def _names(bases) -> list[str]:
    return sorted({m.parent.name for base in bases for m in Path(base).glob(f"*/{MANIFEST}")})


def bundled_vehicles() -> list[str]:
    """Names of the vehicles shipped with mjroll (the package's own folders, not those of
    ``MJROLL_VEHICLES_DIR``), sorted: what ``tests/model/test_bundled_vehicles.py`` runs
    over."""
    return _names(d for d in _bundled_dirs() if d.is_dir())


def available_vehicles() -> list[str]:
    """Names of the vehicles (folders with a ``vehicle.yaml``), sorted."""
    return _names(assets_dirs())


def _fail(where, key, what, value=NO_VALUE):
    raise VehicleError(file=where, key=key, value=value, allowed=what)


def _mapping(where, raw, key):
    value = raw.get(key)
    if not isinstance(value, dict):
        _fail(where, key, "must be a mapping", value)
    return value


def _number(where, key, value, low=-math.inf, high=math.inf):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        _fail(where, key, "allowed: a finite number", value)
    if not low <= value <= high:
        _fail(where, key, f"allowed: {low:g} to {high:g}", value)
    return float(value)


def _file(where, folder, key, value):
    if not isinstance(value, str) or not value.strip():
        _fail(where, key, f"allowed: a file name relative to {folder}", value)
    path = (folder / value).resolve()
    if not path.is_file():
        _fail(where, key, f"no such file (looked for {path})", value)
    return path


def _known(where, prefix, mapping, allowed):
    for key in mapping:
        if key not in allowed:
            close = difflib.get_close_matches(str(key), sorted(allowed), n=1)
            hint = f"did you mean '{close[0]}'? " if close else ""
            _fail(where, f"{prefix}{key}", f"unknown key; {hint}allowed: "
                  + ", ".join(sorted(allowed)))


_TOP_KEYS = ("name", "label", "description", "mjcf", "scene", "force_data", "gear_data", "pilot_gains",
             "wheels", "limits", "initial_controls")


def _wheels(where, raw) -> tuple:
    """The manifest's ``wheels`` list, checked (module docstring)."""
    value = raw.get("wheels")
    if not isinstance(value, list) or not value:
        _fail(where, "wheels", "allowed: a list of wheels, each a mapping with the keys "
              + ", ".join(WHEEL_KEYS), value)
    out = []
    for i, entry in enumerate(value):
        key = f"wheels[{i}]"
        if not isinstance(entry, dict):
            _fail(where, key, "allowed: a mapping with the keys " + ", ".join(WHEEL_KEYS), entry)
        _known(where, f"{key}.", entry, WHEEL_KEYS)
        for k in WHEEL_KEYS:
            if k not in entry:
                _fail(where, f"{key}.{k}", "required key missing")
        for k in ("name", "strut", "tire"):
            if not isinstance(entry[k], str) or not _WHEEL_NAME_RE.match(entry[k]):
                _fail(where, f"{key}.{k}", "allowed: a lower-case name of letters, digits "
                      "and '_' (it names MJCF elements)", entry[k])
        if entry["role"] not in WHEEL_ROLES:
            _fail(where, f"{key}.role", "allowed: " + ", ".join(WHEEL_ROLES), entry["role"])
        if not isinstance(entry["braked"], bool):
            _fail(where, f"{key}.braked", "allowed: true or false", entry["braked"])
        if entry["name"] in [w.name for w in out]:
            _fail(where, f"{key}.name", "duplicate wheel name; allowed: a name not used by "
                  "another wheel", entry["name"])
        out.append(WheelSpec(entry["name"], entry["role"], entry["strut"], entry["tire"],
                             entry["braked"]))
    if not any(w.is_main for w in out) or all(w.is_main for w in out):
        _fail(where, "wheels", "allowed: at least one wheel of role main and one of another "
              "role (tail or nose)", [f"{w.name}: {w.role}" for w in out])
    return tuple(out)
_ENTRIES = {"limits": {"gross_weight_lb": ("min", "max"), "pitch_deg": ("max",),
                       "roll_deg": ("max",), "speed_kt": ("max",)},
            "initial_controls": {"collective_deg": ("value",), "pedal_deg": ("value",)}}


@lru_cache(maxsize=16)
def _load(manifest: Path, mtime: float) -> VehicleSpec:
    where = str(manifest)
    raw = yamlio.read_yaml(manifest, where, VehicleError)
    if not isinstance(raw, dict):
        _fail(where, None, "expected a mapping with the keys " + ", ".join(_TOP_KEYS))
    _known(where, "", raw, _TOP_KEYS)
    folder = manifest.parent
    for key in _TOP_KEYS:
        if key not in raw:
            _fail(where, key, "required key missing")
    for key in ("name", "label", "description"):
        if not isinstance(raw[key], str) or not raw[key].strip():
            _fail(where, key, "allowed: a non-empty string", raw[key])
    if "\n" in raw["label"].strip():
        _fail(where, "label", "allowed: one line", raw["label"])
    gains = _mapping(where, raw, "pilot_gains")
    sections = {name: _mapping(where, raw, name) for name in _ENTRIES}
    sources = {}

    def entry(section, key, fields_):
        sec = sections[section]
        value = sec.get(key)
        if not isinstance(value, dict) or "source" not in value:
            _fail(where, f"{section}.{key}", "missing, or without a 'source'")
        _known(where, f"{section}.{key}.", value, fields_ + ("source",))
        sources[f"{section}.{key}"] = value["source"]
        return [value.get(f) for f in fields_]

    for section, entries in _ENTRIES.items():
        _known(where, f"{section}.", sections[section], entries)
    w_min, w_max = entry("limits", "gross_weight_lb", ("min", "max"))
    w_min = _number(where, "limits.gross_weight_lb.min", w_min, 1.0)
    w_max = _number(where, "limits.gross_weight_lb.max", w_max, w_min)
    (pitch,) = entry("limits", "pitch_deg", ("max",))
    (roll,) = entry("limits", "roll_deg", ("max",))
    (speed,) = entry("limits", "speed_kt", ("max",))
    (coll,) = entry("initial_controls", "collective_deg", ("value",))
    (pedal,) = entry("initial_controls", "pedal_deg", ("value",))
    wheels = _wheels(where, raw)
    scene = _file(where, folder, "scene", raw["scene"])
    try:
        check_mjcf_names(scene, wheels, source=f"{where}: scene {scene.name}")
    except MjcfNameError as exc:
        raise VehicleError(str(exc)) from None
    return VehicleSpec(
        name=str(raw["name"]), label=raw["label"].strip(), description=str(raw["description"]), folder=folder,
        manifest=manifest,
        mjcf=_file(where, folder, "mjcf", raw["mjcf"]),
        scene=scene,
        force_data=_file(where, folder, "force_data", raw["force_data"]),
        gear_data=_file(where, folder, "gear_data", raw["gear_data"]),
        pilot_gains={str(k): _file(where, folder, f"pilot_gains.{k}", v) for k, v in gains.items()},
        min_gross_mass=w_min * units.LB, max_gross_mass=w_max * units.LB,
        max_pitch=_number(where, "limits.pitch_deg.max", pitch, 1.0, 90.0) * units.DEG,
        max_roll=_number(where, "limits.roll_deg.max", roll, 1.0, 90.0) * units.DEG,
        max_speed=_number(where, "limits.speed_kt.max", speed, 1.0, 300.0) * units.KT,
        initial_collective=_number(where, "initial_controls.collective_deg.value", coll, -20, 30)
        * units.DEG,
        initial_pedal=_number(where, "initial_controls.pedal_deg.value", pedal, -40, 40) * units.DEG,
        wheels=wheels, sources=sources,
    )


def manifest_path(name: str) -> Path:
    """The manifest of the vehicle ``name`` (the first of :func:`assets_dirs` that has it);
    :class:`VehicleError` listing the available ones if none."""
    text = str(name)
    if NAME_RE.match(text):
        for base in assets_dirs():
            manifest = base / text / MANIFEST
            if manifest.is_file():
                return manifest.resolve()
    available = available_vehicles()
    close = difflib.get_close_matches(text, available, n=1)
    hint = f"did you mean '{close[0]}'? " if close else ""
    raise VehicleError(f"no bundled vehicle {text!r}; {hint}available: "
                       + (", ".join(available) or "none"))


def vehicle_spec(name: str) -> VehicleSpec:
    """The bundled vehicle ``name``; :class:`VehicleError` listing the available ones if none."""
    manifest = manifest_path(name)
    return _load(manifest, manifest.stat().st_mtime)


def declared_path(name: str, key: str) -> Path:
    """The file that the manifest of vehicle ``name`` names under ``key`` (``mjcf``,
    ``scene``, ...), resolved against the vehicle's folder, whether or not it exists yet.

    For the tools that *write* a vehicle's files (``tools/make_runway_scene.py`` writes the
    scene, which :func:`vehicle_spec` needs to exist and to hold the MJCF names): the manifest
    is read with the strict reader, nothing else of it is checked.
    """
    manifest = manifest_path(name)
    where = str(manifest)
    raw = yamlio.read_yaml(manifest, where, VehicleError)
    if not isinstance(raw, dict):
        _fail(where, None, "expected a mapping with the keys " + ", ".join(_TOP_KEYS))
    if key not in raw:
        _fail(where, key, "required key missing")
    value = raw[key]
    if not isinstance(value, str) or not value.strip():
        _fail(where, key, f"allowed: a file name relative to {manifest.parent}", value)
    return (manifest.parent / value).resolve()
