"""Writing scenarios back: :func:`scenario_to_dict` and the reference page.

Part of :mod:`mjroll.config` (which re-exports every name here). ``docs/scenario_reference.md``
is generated from :data:`mjroll.config.SCHEMA` by ``python -m mjroll.config``.

Layer 3: imports the standard library, :mod:`mjroll.atmosphere`, :mod:`mjroll.units` and the
schema; :mod:`mjroll.vehicles` lazily.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

from mjroll import atmosphere, units
from mjroll.scenario_load import _num
from mjroll.scenario_schema import (
    _SPECS, DIMENSIONS, REQUIRED, SECTIONS, TOP_LEVEL_KEYS, EnvironmentConfig, KeySpec,
    Scenario, _spec,
)

__all__ = ["scenario_to_dict", "reference_markdown"]

# --------------------------------------------------------------------------------------------
# Back to a (suffixed) mapping
# --------------------------------------------------------------------------------------------


def _exact_display(forward, target: float, guess: float) -> float | None:
    """The shortest float ``v`` near ``guess`` with ``forward(v) == target`` exactly."""
    if not math.isfinite(guess):
        return None
    for digits in range(1, 18):
        v = float(f"{guess:.{digits}g}")
        if forward(v) == target:
            return v
    lo = hi = guess
    for _ in range(16):
        lo, hi = math.nextafter(lo, -math.inf), math.nextafter(hi, math.inf)
        for v in (lo, hi):
            if forward(v) == target:
                return v
    return None


def _write_number(spec: KeySpec, si: float, forward=None):
    """(key, value) writing ``si`` in the display unit, falling back to an exact SI spelling."""
    if not spec.dimension:
        return spec.name, si
    candidates = [spec.display_unit] + [u for u in spec.units if u is not spec.display_unit]
    for unit in candidates:
        fwd = forward(unit) if forward else unit.to_si
        v = _exact_display(fwd, si, unit.from_si(si))
        if v is not None:
            return f"{spec.name}_{unit.suffix}", v
    unit = spec.display_unit
    return f"{spec.name}_{unit.suffix}", unit.from_si(si)


def scenario_to_dict(scenario: Scenario) -> dict:
    """A JSON-serialisable mapping with suffixed display-unit values; loads back equal.

    Values are written in the display unit (lb, ft, kt, %, degC ...) with the shortest decimal
    that converts back to exactly the same SI float, so
    ``scenario_from_dict(scenario_to_dict(s), s.source) == s``.
    """
    out: dict[str, Any] = {"name": scenario.name, "description": scenario.description}
    kind = scenario.procedure.kind
    for section in SECTIONS:
        obj = getattr(scenario, section)
        sec: dict[str, Any] = {}
        for spec in _SPECS[section]:
            if not spec.applies_to(kind):
                continue
            if section == "environment" and spec.group == "temperature":
                continue
            value = getattr(obj, spec.name)
            if value is None:
                if spec.nullable:
                    sec[spec.spellings[0]] = None
                continue
            if spec.type == "number":
                key, v = _write_number(spec, float(value))
                sec[key] = v
            else:
                sec[spec.name] = value
        if section == "environment":
            sec.update(_write_temperature(obj))
        out[section] = sec
    return out


def _write_temperature(env: EnvironmentConfig) -> dict:
    """isa_deviation when it is in range (the usual way to write it), else oat."""
    h, t = env.pressure_altitude, env.temperature
    dev_spec, oat_spec = _spec("environment", "isa_deviation"), _spec("environment", "oat")
    try:
        isa_t = atmosphere.isa_temperature(h)
    except ValueError:
        isa_t = None
    if isa_t is not None:
        key, dev = _write_number(dev_spec, t - isa_t,
                                 forward=lambda unit: (lambda v: isa_t + unit.to_si(v)))
        if dev_spec.low <= dev <= dev_spec.high and isa_t + dev == t:
            return {key: dev}
    key, oat = _write_number(oat_spec, t)
    return {key: oat}


# --------------------------------------------------------------------------------------------
# Reference documentation, generated from SCHEMA
# --------------------------------------------------------------------------------------------


def _doc_range(spec: KeySpec) -> str:
    if spec.vehicle_range:
        from mjroll import vehicles

        names = vehicles.available_vehicles()
        known = "; ".join(
            f"{n}: {vehicles.vehicle_spec(n).min_gross_mass / units.LB:.0f} to "
            f"{vehicles.vehicle_spec(n).max_gross_mass / units.LB:.0f} lb" for n in names)
        return f"the vehicle's limits ({known})"
    if spec.type == "number":
        label = f" {spec.display_unit.label}" if spec.dimension else ""
        return f"{_num(spec.low)} to {_num(spec.high)}{label}"
    if spec.type == "choice":
        return " / ".join(f"`{c}`" for c in spec.choices)
    return {"text": "string", "model": "vehicle name", "path": "file path",
            "controller": "`none`, a registered pilot (`paper`) or `module.path:ClassName`"}[spec.type]


def _doc_default(spec: KeySpec) -> str:
    d = spec.default
    if d is REQUIRED:
        return "**required**"
    label = f" {spec.display_unit.label}" if spec.dimension else ""
    if isinstance(d, Mapping):
        return "; ".join((f"`{v}`" if isinstance(v, str) else f"{_num(v)}{label}") + f" ({k})"
                         for k, v in d.items())
    if d is None:
        if spec.nullable:
            return f"null ({spec.null_meaning})"
        if spec.group:
            return "not given"
        return "-"
    if isinstance(d, str):
        return f"`{d}`" if d else '`""`'
    return f"{_num(d)}{label}"


_SI_UNIT_NAMES = {
    "length": "m", "speed": "m/s", "climb_rate": "m/s", "mass": "kg", "temperature": "K",
    "temperature_difference": "K", "angle": "rad", "torque": "-", "force": "N", "time": "s",
    "frequency": "Hz", "slope": "-",
}


def _doc_si_field(spec: KeySpec) -> str:
    if spec.section == "environment" and spec.group == "temperature":
        return "`temperature` [K]"
    if spec.section == "":
        return f"`{spec.name}`"
    unit = f" [{_SI_UNIT_NAMES[spec.dimension]}]" if spec.dimension else ""
    return f"`{spec.name}`{unit}"


def reference_markdown() -> str:
    """The scenario reference page (docs/scenario_reference.md), generated from SCHEMA."""
    lines = [
        "# Scenario file reference",
        "",
        "<!-- Generated from mjroll/config.py SCHEMA by "
        "`python -m mjroll.config > docs/scenario_reference.md`; do not edit by hand. -->",
        "",
        "A scenario is a YAML mapping with the top-level keys "
        + ", ".join(f"`{k}`" for k in TOP_LEVEL_KEYS)
        + ". Sections other than `vehicle` and `procedure` may be left out (all defaults).",
        "Every dimensional key must carry one of the unit suffixes listed for it (write "
        "`gross_weight_lb: 21000` or `gross_weight_kg: 9525`, never `gross_weight`); "
        "giving two spellings of one quantity is an error. Values are converted to SI once, "
        "on load. Ranges are inclusive and stated in the first unit listed; any other "
        "accepted unit is converted before the check.",
        "",
        "Unknown keys, wrong types (strings or booleans where a number is needed, NaN, "
        "infinity), out-of-range values and keys that do not belong to the chosen "
        "`procedure.kind` are errors. Every error is one `ScenarioError` with a one-line "
        "message `FILE: KEY = VALUE: WHAT IS ALLOWED`, e.g.",
        "",
        "```",
        "scenarios/x.yaml: vehicle.gross_weight_lb = -5: must be between 12000 and 23000 lb",
        "scenarios/x.yaml: procedure.cdp_hieght_ft: unknown key; did you mean 'cdp_height_ft'?",
        "scenarios/x.yaml: vehicle.gross_weight: missing unit suffix; write gross_weight_lb "
        "or gross_weight_kg",
        "```",
        "",
        "Error forms (one line each; `(from --set)` follows the key when an override "
        "caused it):",
        "",
        "| problem | message |",
        "|---|---|",
        "| file missing / unreadable | `FILE: cannot read file: No such file or directory` |",
        "| empty file | `FILE: file is empty; expected a mapping with the keys ...` |",
        "| not YAML, duplicate key, alias, YAML 1.1 trap | `FILE: not valid YAML: line L, "
        "column C: PROBLEM` |",
        "| top level not a mapping | `FILE: the top level must be a mapping with the keys "
        "..., not a list` |",
        "| section not a mapping | `FILE: SECTION = VALUE: must be a mapping of keys (...), "
        "not ...` |",
        "| unknown key | `FILE: SECTION.KEY: unknown key; did you mean 'NEAREST'?` |",
        "| missing suffix | `FILE: SECTION.BASE: missing unit suffix; write BASE_a or BASE_b` |",
        "| wrong suffix | `FILE: SECTION.KEY: unit suffix '_x' is not accepted for BASE (a "
        "DIMENSION); write ...` |",
        "| two spellings | `FILE: SECTION.KEY: BASE is given twice (KEY1 and KEY2); give only "
        "one spelling` |",
        "| either/or both given | `FILE: SECTION.KEY: give only one of A (...) or B (...); "
        "KEY1 is also given` |",
        "| wrong type, NaN, inf | `FILE: SECTION.KEY = VALUE: must be a (finite) number "
        "between LO and HI UNIT[, not TYPE]` |",
        "| out of range | `FILE: SECTION.KEY = VALUE: must be between LO and HI UNIT` |",
        "| not for this kind | `FILE: procedure.KEY: not used by procedure kind 'K' (it "
        "belongs to kind ...)` |",
        "| required missing | `FILE: SECTION.BASE: required key missing[ for procedure kind "
        "'K']; write ...` |",
        "| cross-check | `FILE: procedure.KEY = VALUE: must be at least ground_roll_torque "
        "(50 %)` |",
        "| malformed `--set` | `FILE: --set = 'TEXT': expected section.key=VALUE, e.g. "
        "procedure.cdp_height_ft=80` |",
        "",
        "The file is read with mjroll's one strict YAML reader (`mjroll/yamlio.py`, the same "
        "for vehicle data, gains and specs): duplicate keys at any depth and aliases "
        "(`*name`, hence `<<` merges) are refused; scalars follow YAML 1.2, so `1e-3` is a "
        "number and unquoted `yes`, `no`, `on`, `off` are text (a number key refuses them "
        "as a string); the YAML 1.1 traps `010` (octal?), `0x1F`, `1:30` (base 60) and "
        "`1_000` are refused with a hint; files over 1 MB are refused. `ScenarioError` "
        "derives from `mjroll.errors.InputDataError`, the base of every input error.",
        "",
        "`null` is accepted only where a row says what null means. Choice values "
        "(`kind`, `integrator`) are matched case-insensitively and stored in the spelling shown.",
        "",
        "## Unit suffixes",
        "",
        "| dimension | suffixes | SI value |",
        "|---|---|---|",
    ]
    si_names = {
        "length": "m", "speed": "m/s", "climb_rate": "m/s", "mass": "kg",
        "temperature": "K", "temperature_difference": "K (difference)", "angle": "rad",
        "torque": "fraction of the vehicle's 100 % torque (2828 shp for the AH-64A) at 100 % "
                  "rotor speed (100 % -> 1.0)",
        "force": "N", "time": "s", "frequency": "Hz", "slope": "rise/run (2 % -> 0.02)",
    }
    for dim, us in DIMENSIONS.items():
        suffixes = ", ".join(f"`_{u.suffix}` ({u.label})" for u in us)
        lines.append(f"| {dim.replace('_', ' ')} | {suffixes} | {si_names[dim]} |")
    for section in ("",) + SECTIONS:
        title = "Top level" if not section else f"`{section}`"
        lines += ["", f"## {title}", ""]
        if section == "procedure":
            lines += [
                "`kind` chooses what is flown; each other key belongs to the kinds listed in "
                "its row, and giving it with another kind is an error. Cross-checks: "
                "`takeoff_torque >= ground_roll_torque`, `oei_torque <= takeoff_torque`, "
                "`liftoff_speed` below 100 kt. `tow` needs exactly one of `tow_speed` and "
                "`tow_force`.",
                "",
            ]
        if section == "environment":
            lines += [
                "Give at most one of `oat` and `isa_deviation` (default: ISA day). The "
                "temperature is resolved with the ISA of `mjroll.atmosphere`; the resulting "
                "density altitude must lie between -2000 and 20000 ft. The SI object holds "
                "`temperature` [K].",
                "",
            ]
        if section == "procedure":
            lines += ["| key | meaning | range | default | SI field | kinds |",
                      "|---|---|---|---|---|---|"]
        else:
            lines += ["| key | meaning | range | default | SI field |", "|---|---|---|---|---|"]
        for spec in _SPECS[section]:
            keys = " / ".join(f"`{k}`" for k in spec.spellings)
            row = (f"| {keys} | {spec.doc} | {_doc_range(spec)} | {_doc_default(spec)} "
                   f"| {_doc_si_field(spec)} |")
            if section == "procedure":
                row += f" {', '.join(spec.kinds) if spec.kinds else 'all'} |"
            lines.append(row)
    lines += [
        "",
        "## Overrides",
        "",
        "`mjroll ... --set section.key=VALUE` (and sweeps) change a key before validation; "
        "VALUE is read as YAML (`80`, `null`, `RK4`). Setting one spelling removes the "
        "others (`--set procedure.cdp_height_m=20` replaces `cdp_height_ft`), and setting "
        "`oat` removes `isa_deviation` (likewise `tow_speed` / `tow_force`). The result goes "
        "through the same checks; errors are marked `(from --set)`.",
        "",
        "## Built-in scenarios",
        "",
        "`builtin_scenario_path(NAME)` finds `NAME.yaml` in the installed package's "
        "`_scenarios` folder, then in the checkout's `scenarios/` folder.",
        "",
    ]
    return "\n".join(lines)
