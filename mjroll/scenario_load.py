"""Loading scenarios: validation of a raw mapping, reading files, ``--set`` overrides.

Part of :mod:`mjroll.config` (which re-exports every name here). Files are read with the one
strict YAML reader, :mod:`mjroll.yamlio` (no duplicate keys, no aliases, YAML 1.1 number
traps refused, size-capped); every problem is one :class:`ScenarioError`.

Layer 3: imports the standard library, :mod:`mjroll.yamlio`, :mod:`mjroll.atmosphere`,
:mod:`mjroll.units` and the schema; :mod:`mjroll.vehicles` lazily (the vehicle's limits).
"""

from __future__ import annotations

import difflib
import math
import os
import re
from pathlib import Path
from typing import Any, Iterable

import mjroll
from mjroll import atmosphere, units, yamlio
from mjroll.scenario_schema import (
    _CONTROLLER_RE, _MODEL_RE, _NO_VALUE, _PILOT_NAME_RE, _SECTION_CLASSES, _SPECS, _TOP,
    CDP_KINDS, DIMENSIONS, GROUPS, REQUIRED, SECTIONS, TAKEOFF_KINDS,
    TOP_LEVEL_KEYS, KeySpec, Scenario, ScenarioError, Unit, _alternatives, _group_members,
    _one_line, _show, _spec,
)

__all__ = ["scenario_from_dict", "LIFTOFF_HEIGHT", "MIN_LIFTOFF_GROUND_SPEED_KT",
           "MAX_CROSS_OR_TAILWIND_KT", "MAX_FILE_BYTES", "YamlTooLargeError", "read_text_file",
           "read_yaml_file", "show_value", "load_scenario", "load_scenario_text",
           "apply_overrides", "list_builtin_scenarios", "builtin_scenario_path"]

# --------------------------------------------------------------------------------------------
# Validation
# --------------------------------------------------------------------------------------------


def _num(x: float) -> str:
    """Compact number for messages: 12000, 0.0001, 5443.11."""
    if float(x).is_integer() and abs(x) < 1e15:
        return str(int(x))
    return f"{x:.6g}"


def _key_text(key: Any) -> str:
    if isinstance(key, str) and key and key.isprintable() and key == key.strip():
        return key
    return _show(key) if not isinstance(key, str) else repr(key)


def _type_name(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, int):
        return "an integer"
    if isinstance(value, float):
        return "a number"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return f"a {type(value).__name__} value"


class _Checker:
    """Walks one raw mapping; raises the first problem as a ScenarioError."""

    def __init__(self, source: str):
        self.source = str(source)
        self.vehicle = None  # the chosen vehicle's spec, set when vehicle.model is read

    def vehicle_limits(self):
        """The chosen vehicle's spec (the default vehicle when vehicle.model is not given)."""
        if self.vehicle is None:
            from mjroll import vehicles

            self.vehicle = vehicles.vehicle_spec(vehicles.DEFAULT_VEHICLE)
        return self.vehicle

    def fail(self, key, allowed, value=_NO_VALUE):
        raise ScenarioError(self.source, key, allowed, value)

    # ---- keys ------------------------------------------------------------------------------

    def sort_keys(self, section: str, mapping: dict):
        """Map each written key to its spec and unit. Returns {base: (key, unit, value)}."""
        specs = _SPECS[section]
        spelled = {}
        for spec in specs:
            for unit, key in zip(spec.units or (None,), spec.spellings):
                spelled[key] = (spec, unit)
        dimensional = {s.name: s for s in specs if s.dimension}
        prefix = f"{section}." if section else ""
        found: dict[str, tuple[str, Unit | None, Any]] = {}
        for key, value in mapping.items():
            dotted = prefix + _key_text(key)
            if isinstance(key, str) and key in spelled:
                spec, unit = spelled[key]
                if spec.name in found:
                    other = found[spec.name][0]
                    self.fail(dotted, f"{spec.name} is given twice ({other} and {key}); "
                                      "give only one spelling")
                found[spec.name] = (key, unit, value)
                continue
            if isinstance(key, str) and key in dimensional:
                spec = dimensional[key]
                self.fail(dotted, f"missing unit suffix; write {_alternatives(spec)}")
            if isinstance(key, str):
                bases = [b for b in dimensional if key.startswith(b + "_")]
                if bases:
                    spec = dimensional[max(bases, key=len)]
                    suffix = key[len(spec.name):]
                    self.fail(dotted, f"unit suffix '{suffix}' is not accepted for "
                                      f"{spec.name} (a {spec.dimension.replace('_', ' ')}); "
                                      f"write {_alternatives(spec)}")
            self.fail(dotted, self.unknown_key_text(section, key, list(spelled)))
        return found

    @staticmethod
    def unknown_key_text(section: str, key: Any, candidates: list[str]) -> str:
        where = f"in {section}" if section else "at the top level"
        text = key if isinstance(key, str) else str(key)
        close = difflib.get_close_matches(text, candidates, n=1)
        if close:
            return f"unknown key; did you mean '{close[0]}'?"
        for other in ("",) + SECTIONS:
            if other == section:
                continue
            for spec in _SPECS[other]:
                if text in spec.spellings:
                    return (f"unknown key {where}; it belongs in "
                            + (f"section '{other}'" if other else "the top level"))
        return f"unknown key {where}; valid keys: " + ", ".join(candidates)

    # ---- values ----------------------------------------------------------------------------

    def range_text(self, spec: KeySpec, unit: Unit | None) -> str:
        disp = spec.display_unit
        if unit is None or unit is disp:
            label = f" {disp.label}" if disp else ""
            return f"between {_num(spec.low)} and {_num(spec.high)}{label}"
        lo = unit.from_si(disp.to_si(spec.low))
        hi = unit.from_si(disp.to_si(spec.high))
        return (f"between {_num(lo)} and {_num(hi)} {unit.label} "
                f"({_num(spec.low)} to {_num(spec.high)} {disp.label})")

    def number(self, dotted: str, spec: KeySpec, unit: Unit | None, value: Any):
        """Validate and convert a number in ``unit`` to SI (None if null is allowed)."""
        if spec.vehicle_range:
            import dataclasses

            lb, veh = units.LB, self.vehicle_limits()
            spec = dataclasses.replace(spec, low=round(veh.min_gross_mass / lb, 6),
                                       high=round(veh.max_gross_mass / lb, 6))
        rng = self.range_text(spec, unit)
        if value is None:
            if spec.nullable:
                return None
            self.fail(dotted, f"must be a number {rng}", value)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            null = f", or null for {spec.null_meaning}" if spec.nullable else ""
            self.fail(dotted, f"must be a number {rng}{null}, not {_type_name(value)}", value)
        try:
            x = float(value)
        except OverflowError:
            x = math.inf
        if not math.isfinite(x):
            self.fail(dotted, f"must be a finite number {rng}", value)
        disp = spec.display_unit
        if unit is None or unit is disp:
            ok = spec.low <= x <= spec.high
        else:
            lo, hi = disp.to_si(spec.low), disp.to_si(spec.high)
            tol = 1e-12 * (abs(lo) + abs(hi))
            ok = lo - tol <= unit.to_si(x) <= hi + tol
        if not ok:
            self.fail(dotted, f"must be {rng}", value)
        return unit.to_si(x) if unit else x

    def text(self, dotted: str, spec: KeySpec, value: Any):
        t = spec.type
        if value is None and spec.nullable:
            return None
        if not isinstance(value, str):
            want = {
                "text": "a string",
                "model": "a vehicle name",
                "controller": "'none', a registered pilot name or 'module.path:ClassName'",
                "choice": "one of " + ", ".join(spec.choices),
                "path": "a file path (string) or null",
            }[t]
            if t == "choice" and spec.nullable:
                want += f", or null for {spec.null_meaning}"
            self.fail(dotted, f"must be {want}, not {_type_name(value)}", value)
        if t == "text":
            if spec.name == "name":
                if not value.strip():
                    self.fail(dotted, "must be a non-empty string", value)
                if "\n" in value or "\r" in value or len(value) > 200:
                    self.fail(dotted, "must be one line of at most 200 characters", value)
            return value
        if t == "model":
            if not _MODEL_RE.match(value) or len(value) > 64:
                self.fail(dotted, "must be a vehicle name (letters, digits, '_', '-', '.'), "
                                  "e.g. 'apache'", value)
            from mjroll import vehicles

            try:
                self.vehicle = vehicles.vehicle_spec(value)
            except vehicles.VehicleError as exc:
                self.fail(dotted, str(exc).replace(f"no bundled vehicle {value!r}; ",
                                                   "no such bundled vehicle; "), value)
            return value
        if t == "controller":
            if value != "none" and not (_CONTROLLER_RE.match(value) or _PILOT_NAME_RE.match(value)):
                self.fail(dotted, "must be 'none', a registered pilot name such as 'paper', or "
                                  "'module.path:ClassName' (with --allow-pilot-code)", value)
            return value
        if t == "choice":
            if value in spec.choices:
                return value
            folded = {c.lower(): c for c in spec.choices}
            if value.lower() in folded:
                return folded[value.lower()]
            close = difflib.get_close_matches(value, spec.choices, n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            self.fail(dotted, "must be one of " + ", ".join(spec.choices) + hint, value)
        if t == "path":
            if not value.strip() or "\x00" in value:
                self.fail(dotted, "must be a file path or null", value)
            base = Path(self.source).parent if not self.source.startswith("<") else Path(".")
            try:
                path = (base / os.path.expanduser(value)).resolve()
                exists = os.path.isfile(path)
            except (OSError, ValueError, RuntimeError):
                exists = False
            if not exists:
                self.fail(dotted, f"file not found (looked for {_one_line(str(base / value))}; "
                                  "relative paths start at the scenario file)", value)
            return str(path)
        raise AssertionError(t)  # pragma: no cover

    def convert(self, dotted: str, spec: KeySpec, unit: Unit | None, value: Any):
        if spec.type == "number":
            return self.number(dotted, spec, unit, value)
        return self.text(dotted, spec, value)

    # ---- sections --------------------------------------------------------------------------

    def section(self, section: str, raw: Any, kind: str | None = None):
        """Validate one section: returns ({base: SI value}, {base: key as written})."""
        if raw is None:
            raw = {}
        if not isinstance(raw, dict):
            keys = ", ".join(k.spellings[0] for k in _SPECS[section])
            self.fail(section, f"must be a mapping of keys ({keys}), not {_type_name(raw)}", raw)
        found = self.sort_keys(section, raw)
        if section == "procedure":
            kind = self.procedure_kind(found)
        values, written, self.raw = {}, {}, {}
        for spec in _SPECS[section]:
            if spec.name in found:
                key, unit, value = found[spec.name]
                self.raw[spec.name] = value
                dotted = f"{section}.{_key_text(key)}"
                if not spec.applies_to(kind):
                    self.fail(dotted, f"not used by procedure kind '{kind}' (it belongs to "
                                      f"kind {' or '.join(spec.kinds)})")
                values[spec.name] = self.convert(dotted, spec, unit, value)
                written[spec.name] = key
        self.groups(section, found, kind)
        for spec in _SPECS[section]:
            if spec.name in values or not spec.applies_to(kind):
                continue
            default = spec.default_for(kind)
            if default is REQUIRED:
                for_kind = f" for procedure kind '{kind}'" if spec.kinds else ""
                self.fail(f"{section}.{spec.name}",
                          f"required key missing{for_kind}; write {_alternatives(spec)}")
            if spec.group and any(m.name in found for m in _group_members(spec)):
                continue
            if default is None:
                values[spec.name] = None
            elif spec.type == "number":
                disp = spec.display_unit
                values[spec.name] = disp.to_si(float(default)) if disp else float(default)
            else:
                values[spec.name] = default
            written[spec.name] = spec.spellings[0]
        return values, written, kind

    def procedure_kind(self, found):
        spec = _spec("procedure", "kind")
        if "kind" not in found:
            self.fail("procedure.kind", "required key missing; one of " + ", ".join(spec.choices))
        kind = self.text("procedure.kind", spec, found["kind"][2])
        return kind

    def groups(self, section, found, kind):
        for (sec, group), info in GROUPS.items():
            if sec != section:
                continue
            members = [k for k in _SPECS[section] if k.group == group]
            if not all(m.applies_to(kind) for m in members):
                continue
            given = [found[m.name][0] for m in members if m.name in found]
            names = " or ".join(f"{m.name} ({', '.join('_' + u.suffix for u in m.units)})"
                                for m in members)
            if len(given) > 1:
                self.fail(f"{section}.{_key_text(given[1])}",
                          f"give only one of {names}; {given[0]} is also given")
            if info["required"] and not given:
                for_kind = f"procedure kind '{kind}'" if kind else section
                self.fail(f"{section}", f"{for_kind} needs exactly one of {names}")


def scenario_from_dict(data: Any, source: str = "<string>") -> Scenario:
    """Validate a raw mapping (as read from YAML) into a :class:`Scenario`.

    Raises
    ------
    ScenarioError
        For any problem whatsoever.
    """
    check = _Checker(source)
    if not isinstance(data, dict):
        if data is None:
            check.fail(None, "file is empty; expected a mapping with the keys "
                             + ", ".join(TOP_LEVEL_KEYS))
        check.fail(None, "the top level must be a mapping with the keys "
                         f"{', '.join(TOP_LEVEL_KEYS)}, not {_type_name(data)}")
    for key in data:
        if key not in TOP_LEVEL_KEYS:
            check.fail(_key_text(key),
                       check.unknown_key_text("", key, list(TOP_LEVEL_KEYS)))
    top = {}
    for name, spec in _TOP.items():
        if name in data:
            top[name] = check.text(name, spec, data[name])
        elif spec.default is REQUIRED:
            check.fail(name, "required key missing; a one-line name for the scenario")
        else:
            top[name] = spec.default
    sections, written = {}, {}
    kind = None
    raws = {}
    for section in SECTIONS:
        values, keys, k = check.section(section, data.get(section), kind)
        raws[section] = check.raw
        if section == "procedure":
            kind, raw_procedure = k, check.raw
        sections[section], written[section] = values, keys

    env = sections["environment"]
    oat, deviation = env.pop("oat", None), env.pop("isa_deviation", None)
    try:
        if oat is not None:
            env["temperature"] = oat
        else:
            env["temperature"] = atmosphere.temperature_from_isa_deviation(
                env["pressure_altitude"], deviation)
        air = atmosphere.atmosphere(env["pressure_altitude"], env["temperature"])
    except ValueError as exc:  # pragma: no cover - the ranges above keep this unreachable
        check.fail("environment", f"atmosphere out of range: {exc}")
    del air  # every documented altitude/temperature pair is accepted (atmosphere is valid)

    _cross_check_procedure(check, sections["procedure"], written["procedure"], raw_procedure)
    _cross_check_engine_failure(check, sections["procedure"], sections["engine_failure"],
                                written["engine_failure"], raws["engine_failure"])
    _cross_check_wind(check, sections["procedure"], env, written["procedure"], raw_procedure,
                      written["environment"], raws["environment"])
    proc = sections["procedure"]
    if proc["kind"] != "fixed_controls" and sections["initial"].get("airspeed") is not None:
        check.fail("initial.airspeed_kt", f"an airborne start is only for procedure.kind "
                                          f"'fixed_controls', not {proc['kind']!r}")
    if proc["kind"] == "fixed_controls" and sections["initial"].get("airspeed") is None:
        if proc.get("collective") is None:
            check.fail("procedure.collective_deg",
                       "must be given unless initial.airspeed_kt starts the run in a trim "
                       "(then the trim value is used)")

    objects = {s: _SECTION_CLASSES[s](**sections[s]) for s in SECTIONS}
    return Scenario(name=top["name"], description=top["description"], source=str(source),
                    **objects)


def _cross_check_procedure(check: _Checker, proc: dict, written: dict, raw: dict):
    """Checks between keys; the message names the key as written and its written value."""
    if proc["kind"] not in TAKEOFF_KINDS:
        return
    pct = DIMENSIONS["torque"][0]

    def shown(name):
        return f"{_num(round(pct.from_si(proc[name]), 9))} %"

    def value(name):
        return raw.get(name, _spec("procedure", name).default_for(proc["kind"]))

    def key(name):
        return f"procedure.{_key_text(written[name])}"

    if proc["takeoff_torque"] is not None and proc["takeoff_torque"] < proc["ground_roll_torque"]:
        check.fail(key("takeoff_torque"),
                   f"must be at least ground_roll_torque ({shown('ground_roll_torque')})",
                   value("takeoff_torque"))
    if (proc["oei_torque"] is not None and proc["takeoff_torque"] is not None
            and proc["oei_torque"] > proc["takeoff_torque"]):
        check.fail(key("oei_torque"), f"must not exceed takeoff_torque ({shown('takeoff_torque')})",
                   value("oei_torque"))
    if not proc["liftoff_speed"] < DIMENSIONS["speed"][0].to_si(100.0):
        check.fail(key("liftoff_speed"), "must be below 100 kt", value("liftoff_speed"))
    if proc["kind"] in CDP_KINDS and not proc["cdp_height"] > LIFTOFF_HEIGHT:
        check.fail(key("cdp_height"),
                   f"must be above the liftoff height ({_num(LIFTOFF_HEIGHT / units.FT)} ft): a "
                   "decision point on the runway would fail the engine during the ground roll, "
                   "which is a rejected takeoff, not a continued one", value("cdp_height"))


LIFTOFF_HEIGHT = 1.0 * units.FT
"""[m] lowest-wheel height that defines liftoff ([PAPER] nomenclature: X_LO at 1 ft)."""

MIN_LIFTOFF_GROUND_SPEED_KT = 5.0
"""[kt] a roll-on takeoff rolls: V_LO must exceed the headwind component by at least this
(mjroll's choice; with V_LO at or below the headwind the aircraft would lift off standing
still, or fly backwards to hold V_LO)."""


def _cross_check_engine_failure(check: _Checker, proc: dict, failure: dict, written: dict,
                                raw: dict):
    """``engine_failure``: the value that goes with ``at`` is given, no other value is."""
    kind = proc["kind"]
    if kind not in TAKEOFF_KINDS:
        return
    at = failure.get("at", "none")
    if kind == "all_engines_takeoff" and at != "none":
        check.fail(f"engine_failure.{_key_text(written.get('at', 'at'))}",
                   "an all_engines_takeoff has no engine failure; allowed: none (use "
                   "procedure.kind continued_takeoff to fail an engine)", at)
    values = ("time", "distance", "height", "airspeed")
    for name in values:
        given = failure.get(name) is not None
        if name == at and not given:
            spec = _spec("engine_failure", name)
            check.fail(f"engine_failure.{name}",
                       f"required with at: {at}; write {_alternatives(spec)}")
        if name != at and given:
            check.fail(f"engine_failure.{_key_text(written[name])}",
                       f"not used with at: {at} (it goes with at: {name})", raw.get(name))


MAX_CROSS_OR_TAILWIND_KT = 17.0
"""[kt] largest crosswind or tailwind component accepted: the wind envelope near the ground that
a transport rotorcraft must be controllable in, 17 kt from all azimuths [CFR29.143](c)."""


def _cross_check_wind(check: _Checker, proc: dict, env: dict, written: dict, raw: dict,
                      env_written: dict, env_raw: dict):
    """Winds inside the demonstrated envelope; a ground roll: V_LO above the headwind."""
    kt = units.KT
    headwind = env["wind_speed"] * math.cos(env["wind_from"])
    crosswind = abs(env["wind_speed"] * math.sin(env["wind_from"]))
    limit = MAX_CROSS_OR_TAILWIND_KT * kt
    if crosswind > limit + 1e-9 or -headwind > limit + 1e-9:
        what = "crosswind" if crosswind > limit + 1e-9 else "tailwind"
        value = crosswind if what == "crosswind" else -headwind
        check.fail(f"environment.{_key_text(env_written['wind_speed'])}",
                   f"gives a {what} component of {value / kt:.1f} kt; at most "
                   f"{MAX_CROSS_OR_TAILWIND_KT:g} kt (the wind envelope near the ground of "
                   f"14 CFR 29.143(c)); headwinds up to 40 kt", env_raw.get("wind_speed"))
    if proc["kind"] not in TAKEOFF_KINDS:
        return
    margin = MIN_LIFTOFF_GROUND_SPEED_KT * units.KT
    if proc["liftoff_speed"] < headwind + margin:
        check.fail(f"procedure.{_key_text(written['liftoff_speed'])}",
                   f"must exceed the headwind component ({headwind / kt:.1f} kt) by at least "
                   f"{MIN_LIFTOFF_GROUND_SPEED_KT:g} kt: a roll-on takeoff needs a ground roll",
                   raw.get("liftoff_speed"))



# --------------------------------------------------------------------------------------------
# Reading files and text (the one strict reader, mjroll.yamlio)
# --------------------------------------------------------------------------------------------


MAX_FILE_BYTES = yamlio.MAX_FILE_BYTES
"""Largest scenario, gains or spec file read [bytes]; real ones are a few kB."""


class YamlTooLargeError(yamlio.YamlInputError):
    """Kept for callers that caught it: the strict reader refuses aliases (the cause of a
    YAML document too large once expanded) and files over :data:`MAX_FILE_BYTES`."""


def _yaml_load(text: str) -> Any:
    """:func:`mjroll.yamlio.load`: one document under the strict rules (duplicate keys,
    aliases and the YAML 1.1 number traps refused, ``1e-3`` a number); raises
    ``yaml.YAMLError`` subclasses."""
    return yamlio.load(text)


def _parse_yaml(text: str, source: str) -> Any:
    if isinstance(text, str) and not text.strip():
        raise ScenarioError(source, None, "file is empty; expected a mapping with the keys "
                            + ", ".join(TOP_LEVEL_KEYS))
    data = yamlio.parse_yaml(text, source, ScenarioError)
    if data is None:
        raise ScenarioError(source, None, "file is empty (only comments); expected a mapping "
                            "with the keys " + ", ".join(TOP_LEVEL_KEYS))
    return data


def read_text_file(path, source: str | None = None) -> str:
    """Read a small UTF-8 data file; :class:`ScenarioError` (one line) if it cannot be read or
    is larger than :data:`MAX_FILE_BYTES`."""
    return yamlio.read_text(path, source, ScenarioError)


def read_yaml_file(path, source: str | None = None) -> Any:
    """Read and parse a small YAML data file with the strict reader (:mod:`mjroll.yamlio`);
    raises :class:`ScenarioError` with a one-line message (an empty file is an error)."""
    source = str(path) if source is None else source
    return _parse_yaml(read_text_file(path, source), source)


def show_value(value: Any) -> str:
    """A short, bounded rendering of a user value for a one-line error message."""
    return _one_line(_show(value))


def _read_raw(path) -> tuple[Any, str]:
    source = str(path)
    return _parse_yaml(read_text_file(path, source), source), source


def _mark_origin(exc: ScenarioError, keys: set[str]) -> ScenarioError:
    if exc.key is not None and (exc.key in keys or exc.key.split(".")[0] in keys):
        return ScenarioError(exc.file, exc.key, exc.allowed,
                             exc.value if exc.has_value else _NO_VALUE, "--set")
    return exc


def _load(raw: Any, source: str, overrides: Iterable[str]) -> Scenario:
    if isinstance(overrides, str):
        overrides = [overrides]
    overrides = list(overrides or ())
    if not overrides:
        return scenario_from_dict(raw, source)
    raw = apply_overrides(raw, overrides, source)
    keys = {o.split("=", 1)[0].strip() for o in overrides if isinstance(o, str)}
    try:
        return scenario_from_dict(raw, source)
    except ScenarioError as exc:
        raise _mark_origin(exc, keys) from None


def load_scenario(path, overrides: Iterable[str] = ()) -> Scenario:
    """Read, override, validate and convert a scenario file.

    Parameters
    ----------
    path : str or os.PathLike
        The YAML file.
    overrides : iterable of str
        ``"section.key=VALUE"`` items as given to ``--set`` (see :func:`apply_overrides`).
    """
    raw, source = _read_raw(path)
    return _load(raw, source, overrides)


def load_scenario_text(text: str, source: str = "<string>",
                       overrides: Iterable[str] = ()) -> Scenario:
    """Like :func:`load_scenario` for YAML text; ``source`` names it in errors."""
    return _load(_parse_yaml(text, str(source)), str(source), overrides)


# --------------------------------------------------------------------------------------------
# Overrides
# --------------------------------------------------------------------------------------------


def _same_quantity_keys(section: str, leaf: str) -> set[str]:
    """Every spelling of the quantity ``leaf`` names (and of its exclusive-group partners)."""
    specs = _SPECS.get(section, ())
    for spec in specs:
        if leaf in spec.spellings or (spec.dimension and leaf == spec.name):
            related = _group_members(spec) if spec.group else (spec,)
            out = set()
            for r in related:
                out.update(r.spellings)
                out.add(r.name)
            return out
    return set()


def apply_overrides(raw_mapping: Any, overrides: Iterable[str],
                    source: str = "<string>") -> dict:
    """Apply ``--set`` style overrides to a raw scenario mapping; returns a new mapping.

    Each item is ``dotted.key=VALUE`` with VALUE parsed as YAML by the loader's safe loader
    (:func:`mjroll.yamlio.load`), so ``80``, ``null``, ``RK4`` work. Setting one spelling of a quantity removes the
    others (``procedure.cdp_height_m=20`` replaces ``cdp_height_ft``), and setting one member
    of an either/or pair removes the other (``environment.oat_c=30`` replaces
    ``isa_deviation_c``). The result is not validated here: pass it to
    :func:`scenario_from_dict`, which reports unknown keys and bad values as usual.
    """
    source = str(source)
    if raw_mapping is None:
        raw_mapping = {}
    if not isinstance(raw_mapping, dict):
        raise ScenarioError(source, None, "the top level must be a mapping with the keys "
                            f"{', '.join(TOP_LEVEL_KEYS)}, not {_type_name(raw_mapping)}")
    if isinstance(overrides, str):
        overrides = [overrides]
    out = dict(raw_mapping)
    copied: set[str] = set()
    example = "expected section.key=VALUE, e.g. procedure.cdp_height_ft=80"
    for item in overrides or ():
        if not isinstance(item, str) or "=" not in item:
            raise ScenarioError(source, "--set", example, item)
        dotted, value_text = item.split("=", 1)
        dotted = dotted.strip()
        parts = dotted.split(".")
        if not dotted or any(not p for p in parts) or len(parts) > 2:
            raise ScenarioError(source, "--set", f"{example} (a key has one or two parts)", item)
        try:
            value = yamlio.load(value_text) if value_text.strip() else None
        except Exception as exc:
            problem = getattr(exc, "problem", None) or type(exc).__name__
            raise ScenarioError(source, dotted, f"not a valid YAML value: {problem}",
                                value_text, "--set") from None
        if len(parts) == 1:
            out[parts[0]] = value
            copied.discard(parts[0])
            continue
        section, leaf = parts
        current = out.get(section)
        if current is None:
            current = {}
        elif not isinstance(current, dict):
            raise ScenarioError(source, section, f"must be a mapping to set {dotted}, "
                                                 f"not {_type_name(current)}", current)
        if section not in copied:
            current = dict(current)
            copied.add(section)
        for other in _same_quantity_keys(section, leaf) - {leaf}:
            current.pop(other, None)
        current[leaf] = value
        out[section] = current
    return out


# --------------------------------------------------------------------------------------------
# Built-in scenarios
# --------------------------------------------------------------------------------------------


def _scenario_dirs() -> list[Path]:
    package = Path(mjroll.__file__).parent
    return [package / "_scenarios", package.parent / "scenarios"]


def list_builtin_scenarios() -> list[str]:
    """Names of the bundled scenarios (``scenarios/NAME.yaml``), sorted."""
    names = set()
    for folder in _scenario_dirs():
        if folder.is_dir():
            names.update(p.stem for p in folder.glob("*.yaml") if p.is_file())
    return sorted(names)


def builtin_scenario_path(name: str) -> Path:
    """Path of the bundled scenario ``name`` (``'paper_fig5'`` or ``'paper_fig5.yaml'``)."""
    text = str(name)
    stem = text[:-5] if text.endswith(".yaml") else text
    if re.fullmatch(r"[A-Za-z0-9_][A-Za-z0-9_.-]*", stem):
        for folder in _scenario_dirs():
            candidate = folder / f"{stem}.yaml"
            if candidate.is_file():
                return candidate
    available = list_builtin_scenarios()
    close = difflib.get_close_matches(stem, available, n=1)
    hint = f"did you mean '{close[0]}'? " if close else ""
    raise ScenarioError(text, None, f"no built-in scenario of that name; {hint}available: "
                        + (", ".join(available) or "none"))
