"""The chart's spec: its axes (conditions), search settings and files, read and checked.

Part of :mod:`mjroll.chart` (its docstring has the method): :func:`load_spec` reads a
spec file, :func:`build_spec` merges it with the command line's axes and ``--set``
items into a :class:`ChartSpec` of :class:`Condition` s, one :class:`Search`. Bad input
raises :class:`ChartError` (one line naming the file, key, value and what is allowed).
Imports no simulation (the command line reads it for its help).
"""

from __future__ import annotations

import dataclasses
import difflib
import json
import math
from decimal import Decimal, InvalidOperation
from pathlib import Path

import yaml

from mjroll import atmosphere, config, units
from mjroll.errors import InputDataError

__all__ = ["JSONL_FILE", "CSV_FILE", "JSON_FILE", "HTML_FILE", "STATUSES", "ChartError", "Search",
           "DEFAULT_SEARCH", "Condition", "temperature_label", "ChartSpec", "SPEC_KEYS",
           "SEARCH_KEYS", "AXIS_OPTIONS", "MAX_CONDITIONS", "parse_search", "load_spec",
           "build_spec", "parse_list", "DEFAULT_STEP_LB", "FIGURES"]

FT, KT, LB = units.FT, units.KT, units.LB

JSONL_FILE = "chart.jsonl"
"""``--out DIR``: one JSON record per finished condition, appended as it finishes."""
CSV_FILE = "chart.csv"
"""``--out DIR``: the table (one row per condition, unit-suffixed columns), at the end."""
JSON_FILE = "chart.json"
"""``--out DIR``: what ``--json`` prints, at the end."""
HTML_FILE = "chart.html"
"""``--out DIR``: the self-contained summary page (figures embedded), at the end."""


STATUSES = ("ok", "inconclusive", "no_toss", "not_possible")


class ChartError(InputDataError):
    """Bad chart input: one line naming the option or spec key, the value and what is allowed."""


def _one_line(text) -> str:
    return " ".join(str(text).split())


# --------------------------------------------------------------------------------------------
# search settings, conditions, the chart spec
# --------------------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Search:
    """How each condition is searched (SI).

    Attributes
    ----------
    liftoff_speeds : tuple of float
        [m/s] the liftoff-speed grid (only speeds below TOSS are flown).
    include_toss : bool
        Fly V_LO = TOSS too.
    speed_tol : float
        [m/s] the optimum speed is bracketed to this.
    cdp_scan : tuple of float
        [m] CDP heights of a cold runway search (its ends bound the search).
    cdp_tol : float
        [m] final CDP bracket of the runway search.
    spacing, dense_spacing : float
        [s] failure-grid spacings of the check (:func:`mjroll.runway.failure_times`).
    warm_start : bool
        Start each search from the neighbouring speeds and conditions (off by default:
        on the must-show chart it flew 15,736 takeoffs in 456 s of CPU against 14,600 in
        439 s cold, and moved three required runways by 2 to 62 ft, both ways, by settling
        on other local minima; ``benchmarks/chart_cost.py --cold``).
    warm_window : float
        [m] half width of a warm-started CDP window.
    lowest_cto : bool
        Also search the lowest-CTO optimum.
    """

    liftoff_speeds: tuple = tuple(v * KT for v in range(20, 61, 5))
    include_toss: bool = True
    speed_tol: float = 2.5 * KT
    cdp_scan: tuple = tuple(h * FT for h in (15, 25, 35, 50, 70, 95, 125, 160, 200, 250, 300))
    cdp_tol: float = 2.0 * FT
    spacing: float = 1.0
    dense_spacing: float = 0.25
    warm_start: bool = False
    warm_window: float = 25.0 * FT
    lowest_cto: bool = True

    def for_output(self) -> dict:
        return {"liftoff_speeds_kt": [_r(v / KT) for v in self.liftoff_speeds],
                "include_toss": self.include_toss, "speed_tol_kt": _r(self.speed_tol / KT),
                "cdp_scan_ft": [_r(h / FT) for h in self.cdp_scan],
                "cdp_tol_ft": _r(self.cdp_tol / FT), "spacing_s": self.spacing,
                "dense_spacing_s": self.dense_spacing, "warm_start": self.warm_start,
                "warm_window_ft": _r(self.warm_window / FT), "lowest_cto": self.lowest_cto}


DEFAULT_SEARCH = Search()


def _r(x, nd=6):
    """A display number without float noise (1e-6 of its unit)."""
    return None if x is None else round(float(x), nd)


@dataclasses.dataclass(frozen=True)
class Condition:
    """One condition of a chart, in the units it was given.

    Attributes
    ----------
    gross_weight_lb, pressure_altitude_ft : float
    temperature : tuple
        ``("isa_deviation", degC)`` or ``("oat", degC)``.
    wind_kt : float
        Headwind component [kt] (negative: tailwind).
    """

    gross_weight_lb: float
    pressure_altitude_ft: float
    temperature: tuple
    wind_kt: float

    def overrides(self) -> list[str]:
        """The scenario overrides of this condition (``--set`` items)."""
        kind, value = self.temperature
        out = [f"vehicle.gross_weight_lb={_num(self.gross_weight_lb)}",
               f"environment.pressure_altitude_ft={_num(self.pressure_altitude_ft)}"]
        out.append(f"environment.{'isa_deviation_c' if kind == 'isa_deviation' else 'oat_c'}"
                   f"={_num(value)}")
        out.append(f"environment.wind_speed_kt={_num(abs(self.wind_kt))}")
        out.append(f"environment.wind_from_deg={0 if self.wind_kt >= 0 else 180}")
        return out

    def chain(self) -> tuple:
        """What the conditions of one warm-start chain share."""
        return (self.pressure_altitude_ft, self.temperature, self.wind_kt)

    def label(self) -> str:
        return (f"{_num(self.gross_weight_lb)} lb, {_num(self.pressure_altitude_ft)} ft, "
                f"{temperature_label(self.temperature)}, wind {_num(self.wind_kt)} kt")

    def key(self) -> list:
        return [float(self.gross_weight_lb), float(self.pressure_altitude_ft),
                self.temperature[0], float(self.temperature[1]), float(self.wind_kt)]


def temperature_label(temperature) -> str:
    """``ISA``, ``ISA+20``, ``ISA-10`` or ``OAT 30 degC``."""
    kind, value = temperature
    if kind == "oat":
        return f"OAT {_num(value)} degC"
    return "ISA" if value == 0 else f"ISA{'+' if value > 0 else ''}{_num(value)}"


def _num(x) -> str:
    """A number as a short exact text (``21000``, ``42.5``)."""
    x = float(x)
    return str(int(x)) if x.is_integer() else repr(x)


@dataclasses.dataclass(frozen=True)
class ChartSpec:
    """A validated chart (what :func:`build_spec` returns).

    Attributes
    ----------
    source : str
        The spec file, or ``command line``.
    description : str
    scenario_path : Path
        The Category A (or continued-takeoff) scenario file.
    fixed : tuple of str
        Scenario overrides applied to every condition (the spec's ``set`` and ``--set``).
    weights_lb, altitudes_ft, winds_kt : tuple of float
    temperatures : tuple of tuple
        ``("isa_deviation" | "oat", degC)``.
    runway_lengths_ft : tuple of float
        Runway lengths of the maximum-weight chart (empty: chosen from the results).
    search : Search
    conditions : tuple of Condition
        Weight fastest-varying within each chain (altitude, temperature, wind).
    """

    source: str
    description: str
    scenario_path: Path
    fixed: tuple
    weights_lb: tuple
    altitudes_ft: tuple
    temperatures: tuple
    winds_kt: tuple
    runway_lengths_ft: tuple
    search: Search
    conditions: tuple

    def inputs_for_output(self) -> dict:
        return {"spec": self.source, "description": self.description,
                "scenario_file": str(self.scenario_path), "set": list(self.fixed),
                "weights_lb": list(self.weights_lb), "altitudes_ft": list(self.altitudes_ft),
                "temperatures": [temperature_label(t) for t in self.temperatures],
                "wind_kt": list(self.winds_kt), "runway_lengths_ft": list(self.runway_lengths_ft),
                "search": self.search.for_output()}


# ---- the spec file ---------------------------------------------------------------------------

SPEC_KEYS = ("description", "scenario", "set", "weights_lb", "altitudes_ft", "oat_c",
             "isa_deviation_c", "wind_kt", "runway_lengths_ft", "search")
SEARCH_KEYS = ("liftoff_speeds_kt", "include_toss", "speed_tol_kt", "cdp_scan_ft",
               "cdp_tol_ft", "spacing_s", "dense_spacing_s", "warm_start", "warm_window_ft",
               "lowest_cto")
_SUFFIXES = ("_lb", "_ft", "_c", "_kt", "_s", "_kg", "_m", "_k", "_m_s")
AXIS_OPTIONS = {"weights_lb": "--weights-lb", "altitudes_ft": "--altitudes-ft",
                "oat_c": "--oat-c", "isa_deviation_c": "--isa-deviation-c",
                "wind_kt": "--wind-kt", "runway_lengths_ft": "--runway-lengths-ft"}
# the scenario keys a chart sets itself, and the option that gives them instead
_CHART_SETS = {"vehicle.gross_weight": "--weights-lb (weights_lb)",
               "environment.pressure_altitude": "--altitudes-ft (altitudes_ft)",
               "environment.oat": "--oat-c (oat_c)",
               "environment.isa_deviation": "--isa-deviation-c (isa_deviation_c)",
               "environment.wind_speed": "--wind-kt (wind_kt)",
               "environment.wind_from": "--wind-kt (wind_kt; negative for a tailwind)",
               "procedure.liftoff_speed": "search.liftoff_speeds_kt",
               "procedure.cdp_height": "the search (search.cdp_scan_ft)",
               "procedure.kind": "nothing: a chart flies category_a_takeoff"}
MAX_CONDITIONS = 2000
"""Largest number of conditions of a chart (a guard against a mistyped range)."""


def _unknown_key(where, key, allowed, section=""):
    """The one-line error for an unknown spec key: a missing or wrong unit suffix, or the
    nearest valid key."""
    key = str(key)
    name = f"{section}.{key}" if section else key
    bases = {}
    for k in allowed:
        for suffix in _SUFFIXES:
            if k.endswith(suffix):
                bases[k[: -len(suffix)]] = k
                break
    if key in bases:
        return ChartError(f"{where}: {name}: missing unit suffix; write {bases[key]}")
    for suffix in sorted(_SUFFIXES, key=len, reverse=True):
        if key.endswith(suffix) and key[: -len(suffix)] in bases:
            return ChartError(f"{where}: {name}: unit suffix '{suffix}' is not accepted for "
                              f"{key[: -len(suffix)]}; write {bases[key[: -len(suffix)]]}")
    close = difflib.get_close_matches(key, allowed, n=1)
    hint = f"did you mean '{close[0]}'?" if close else f"allowed: {', '.join(allowed)}"
    return ChartError(f"{where}: {name}: unknown key; {hint}")


def _show(value) -> str:
    return config._show(value)


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _values(where, name, value, low, high, unit, *, allow_isa=False) -> tuple:
    """A list of numbers, a range ``{start, stop, step}`` (stop included when on a step), or
    (``allow_isa``) the word ``isa``; each within ``[low, high]``."""
    if allow_isa and isinstance(value, str) and value.strip().lower() == "isa":
        return ("isa",)
    what = (f"a list of numbers or a range {{start: A, stop: B, step: C}} in {unit}"
            + (", or isa" if allow_isa else ""))
    if isinstance(value, dict):
        keys = set(value)
        if keys != {"start", "stop", "step"}:
            raise ChartError(f"{where}: {name} = {_show(value)}: a range is {{start: A, stop: B, "
                             f"step: C}}")
        if not all(_is_number(value[k]) for k in ("start", "stop", "step")):
            raise ChartError(f"{where}: {name} = {_show(value)}: start, stop and step must be "
                             f"finite numbers")
        start, stop, step = (Decimal(repr(value[k])) for k in ("start", "stop", "step"))
        if step <= 0 or stop < start:
            raise ChartError(f"{where}: {name} = {_show(value)}: need start <= stop and step > 0")
        n = int((stop - start) / step) + 1
        if n > MAX_CONDITIONS:
            raise ChartError(f"{where}: {name} = {_show(value)}: {n} values; at most "
                             f"{MAX_CONDITIONS}")
        out = [float(start + i * step) for i in range(n)]
    elif isinstance(value, (list, tuple)):
        if not value:
            raise ChartError(f"{where}: {name} = []: empty; give {what}")
        out = []
        for v in value:
            if not _is_number(v):
                raise ChartError(f"{where}: {name} = {_show(value)}: {_show(v)} is not a finite "
                                 f"number; give {what}")
            out.append(float(v))
    elif _is_number(value):
        out = [float(value)]
    else:
        raise ChartError(f"{where}: {name} = {_show(value)}: give {what}")
    for v in out:
        if not (low <= v <= high):
            raise ChartError(f"{where}: {name} = {_num(v)}: must be between {_num(low)} and "
                             f"{_num(high)} {unit}")
    if len(set(out)) != len(out):
        raise ChartError(f"{where}: {name} = {_show(value)}: a value is repeated")
    return tuple(out)


def _bool(where, name, value) -> bool:
    if not isinstance(value, bool):
        raise ChartError(f"{where}: {name} = {_show(value)}: must be true or false")
    return value


def _number(where, name, value, low, high, unit) -> float:
    if not _is_number(value) or not (low <= value <= high):
        raise ChartError(f"{where}: {name} = {_show(value)}: must be a number between "
                         f"{_num(low)} and {_num(high)} {unit}")
    return float(value)


def parse_search(where, raw: dict, base: Search = DEFAULT_SEARCH) -> Search:
    """The search settings of a spec's ``search:`` mapping (or ``--set search.KEY=VALUE``)
    over ``base``; keys in :data:`SEARCH_KEYS`, each with its unit suffix."""
    if not isinstance(raw, dict):
        raise ChartError(f"{where}: search = {_show(raw)}: must be a mapping of "
                         f"{', '.join(SEARCH_KEYS)}")
    s = {}
    for key, value in raw.items():
        name = f"search.{key}"
        if key not in SEARCH_KEYS:
            raise _unknown_key(where, key, SEARCH_KEYS, "search")
        if key == "liftoff_speeds_kt":
            s["liftoff_speeds"] = tuple(sorted(v * KT for v in _values(
                where, name, value, 10.0, 100.0, "kt")))
        elif key == "cdp_scan_ft":
            scan = _values(where, name, value, 1.0, 400.0, "ft")
            if len(scan) < 2:
                raise ChartError(f"{where}: {name} = {_show(value)}: give at least two heights")
            s["cdp_scan"] = tuple(sorted(h * FT for h in scan))
        elif key == "speed_tol_kt":
            s["speed_tol"] = _number(where, name, value, 0.1, 20.0, "kt") * KT
        elif key == "cdp_tol_ft":
            s["cdp_tol"] = _number(where, name, value, 0.1, 50.0, "ft") * FT
        elif key == "spacing_s":
            s["spacing"] = _number(where, name, value, 0.1, 10.0, "s")
        elif key == "dense_spacing_s":
            s["dense_spacing"] = _number(where, name, value, 0.05, 10.0, "s")
        elif key == "warm_window_ft":
            s["warm_window"] = _number(where, name, value, 5.0, 200.0, "ft") * FT
        else:
            s[key] = _bool(where, name, value)
    return dataclasses.replace(base, **s)


def _read_spec(path: Path) -> dict:
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        reason = getattr(exc, "strerror", None) or str(exc)
        raise ChartError(f"{path}: cannot read chart spec: {reason}") from None
    if not text.strip():
        raise ChartError(f"{path}: chart spec is empty; expected a mapping with the keys "
                         f"{', '.join(SPEC_KEYS)}")
    try:
        data = config._yaml_load(text)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        at = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        raise ChartError(f"{path}: not valid YAML: {at}{exc.problem or 'syntax error'}") from None
    except Exception as exc:  # deep nesting, huge literals: the loader's own guards
        raise ChartError(f"{path}: not valid YAML: {_one_line(exc)}") from None
    if not isinstance(data, dict):
        raise ChartError(f"{path}: the top level must be a mapping with the keys "
                         f"{', '.join(SPEC_KEYS)}")
    for key in data:
        if key not in SPEC_KEYS:
            raise _unknown_key(path, key, SPEC_KEYS)
    return data


def load_spec(path) -> dict:
    """Read a chart spec (YAML) into the raw mapping :func:`build_spec` takes.

    Format (every key optional; a list or a range ``{start, stop, step}`` where a list is
    taken)::

        description: flight-manual chart, sea level and 4000 ft
        scenario: category_a            # built-in name, or a path relative to this file
        set:                            # scenario overrides for every condition
          procedure.ground_roll_torque_pct: 50
        weights_lb: [17000, 19000, 21000]
        altitudes_ft: [0, 4000]         # pressure altitudes
        isa_deviation_c: [0, 20]        # or oat_c: [15, 35] (or oat_c: isa); not both
        wind_kt: [0]                    # headwind component; negative: tailwind
        runway_lengths_ft: [3000, 4000] # lines of the maximum-weight chart
        search:                         # Search, with unit suffixes
          liftoff_speeds_kt: {start: 20, stop: 60, step: 5}
          include_toss: true
          speed_tol_kt: 2.5
          cdp_scan_ft: [15, 25, 35, 50, 70, 95, 125, 160, 200, 250, 300]
          cdp_tol_ft: 2
          spacing_s: 1
          dense_spacing_s: 0.25
          warm_start: false
          warm_window_ft: 25
          lowest_cto: true

    Unknown keys (with the nearest valid one), missing or wrong unit suffixes, values out of
    range and conditions the scenario refuses are :class:`ChartError` naming the file, key
    and value. A weight, altitude or temperature the scenario loader refuses (outside the
    vehicle's weight limits, a density altitude above 20,000 ft) is reported with the
    spec key.
    """
    path = Path(path)
    data = _read_spec(path)
    data["_source"] = str(path)
    return data


def _resolve_scenario(where, entry, relative_to: Path | None) -> Path:
    if not isinstance(entry, str) or not entry.strip():
        raise ChartError(f"{where}: scenario = {_show(entry)}: must be a built-in scenario name "
                         f"or a scenario file")
    p = Path(entry)
    rel = p if (p.is_absolute() or relative_to is None) else relative_to / p
    if p.suffix in (".yaml", ".yml") or "/" in entry or rel.exists():
        if not rel.is_file():
            raise ChartError(f"{where}: scenario = {_show(entry)}: no such scenario file ({rel})")
        return rel.resolve()
    try:
        return config.builtin_scenario_path(entry).resolve()
    except config.ScenarioError as err:
        raise ChartError(f"{where}: scenario = {_show(entry)}: {err.allowed}") from None


def _yaml_scalar(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, (int, float)):
        return _num(value) if isinstance(value, float) else str(value)
    return json.dumps(str(value))


def _check_set_key(where, key):
    for prefix, instead in _CHART_SETS.items():
        if key == prefix or key.startswith(prefix + "_") or key.startswith(prefix + "."):
            raise ChartError(f"{where}: {key}: the chart sets this itself; give {instead}")
    if key.startswith("engine_failure.") and key != "engine_failure.recognition_time_s":
        raise ChartError(f"{where}: {key}: the runway analysis flies the engine failure at "
                         f"every point; of engine_failure only recognition_time_s may be set")


def build_spec(raw: dict | None = None, *, cli: dict | None = None,
               set_items=()) -> ChartSpec:
    """Validate a chart: the spec mapping (:func:`load_spec`, or None), the command-line
    axes ``cli`` (``{"weights_lb": [...], "oat_c": [...] | ("isa",), ...}``, each replacing
    the spec's) and the ``--set`` items (``search.KEY=VALUE`` changes the search, any other
    a scenario key). Every condition's scenario is built (and so validated) here.

    An axis neither the spec nor ``cli`` gives is the scenario's own (its weight, pressure
    altitude, temperature as an ISA deviation, headwind): without either the chart is the
    scenario's single condition.
    """
    raw = dict(raw or {})
    cli = {k: v for k, v in (cli or {}).items() if v is not None}
    source = raw.pop("_source", None)
    where_spec = source or "command line"
    relative_to = Path(source).resolve().parent if source else None
    description = raw.get("description") or ""
    if not isinstance(description, str):
        raise ChartError(f"{where_spec}: description = {_show(description)}: must be text")
    scenario_path = _resolve_scenario(where_spec, raw.get("scenario", "category_a"), relative_to)

    # scenario overrides and search settings
    fixed = []
    fixed_raw = raw.get("set") or {}
    if not isinstance(fixed_raw, dict):
        raise ChartError(f"{where_spec}: set = {_show(fixed_raw)}: must be a mapping of scenario "
                         f"keys (section.key_unit) to values")
    for key, value in fixed_raw.items():
        if not isinstance(key, str) or "." not in key:
            raise ChartError(f"{where_spec}: set.{key}: keys are scenario keys as for --set, "
                             f"e.g. procedure.ground_roll_torque_pct")
        if not (value is None or isinstance(value, (str, bool, int, float))):
            raise ChartError(f"{where_spec}: set.{key} = {_show(value)}: must be a single value")
        _check_set_key(f"{where_spec}: set", key)
        fixed.append(f"{key}={_yaml_scalar(value)}")
    search = parse_search(where_spec, raw.get("search") or {})
    search_set = {}
    for item in set_items or ():
        text = str(item)
        if "=" not in text:
            raise ChartError(f"--set {_show(text)}: expected KEY=VALUE, e.g. "
                             f"search.liftoff_speeds_kt=[40,45,50] or "
                             f"procedure.ground_roll_torque_pct=50")
        key, value = (p.strip() for p in text.split("=", 1))
        if key.startswith("search."):
            try:
                search_set[key.split(".", 1)[1]] = config._yaml_load(value)  # the strict reader
            except yaml.YAMLError:
                raise ChartError(f"--set {_show(text)}: the value is not YAML") from None
        else:
            _check_set_key("--set", key)
            fixed.append(f"{key}={value}")
    if search_set:
        search = parse_search("--set", search_set, search)
    if search.dense_spacing > search.spacing:
        raise ChartError(f"{where_spec}: search.dense_spacing_s = {search.dense_spacing:g}: must "
                         f"not exceed search.spacing_s ({search.spacing:g})")
    try:
        base = config.load_scenario(scenario_path, overrides=fixed)
    except config.ScenarioError as err:
        raise ChartError(str(err)) from None
    kind = base.procedure.kind
    if kind not in ("continued_takeoff", "category_a_takeoff"):
        raise ChartError(f"{scenario_path}: procedure.kind = {kind!r}: a chart needs a "
                         f"category_a_takeoff (or continued_takeoff) scenario")

    # the axes: command line over spec over the scenario's own
    def axis(key, low, high, unit, default, **kw):
        if key in cli:
            where, value = "command line", cli[key]
            name = AXIS_OPTIONS[key]
            if isinstance(value, tuple) and value == ("isa",):
                return ("isa",)
            return _values(where, name, list(value), low, high, unit, **kw)
        if key in raw:
            return _values(where_spec, key, raw[key], low, high, unit, **kw)
        return default

    env = base.environment
    own_weight = (round(base.vehicle.gross_weight / LB, 6),)
    own_alt = (round(env.pressure_altitude / FT, 6),)
    own_dev = round(env.temperature - atmosphere.isa_temperature(env.pressure_altitude), 6)
    own_wind = round((env.wind_speed or 0.0) * math.cos(env.wind_from or 0.0) / KT, 6)
    weights = axis("weights_lb", 1.0, 1e6, "lb", own_weight)
    altitudes = axis("altitudes_ft", -1000.0, 15000.0, "ft", own_alt)
    winds = axis("wind_kt", -17.0, 40.0, "kt", (own_wind,))
    lengths = axis("runway_lengths_ft", 100.0, 50000.0, "ft", ())
    has_oat = "oat_c" in cli or ("oat_c" in raw and "isa_deviation_c" not in cli)
    has_dev = "isa_deviation_c" in cli or ("isa_deviation_c" in raw and "oat_c" not in cli)
    if "oat_c" in cli and "isa_deviation_c" in cli:
        raise ChartError("command line: --oat-c and --isa-deviation-c: give one of them, not both")
    if has_oat and has_dev:
        raise ChartError(f"{where_spec}: oat_c and isa_deviation_c: give one of them, not both")
    if has_oat:
        oat = axis("oat_c", -50.0, 55.0, "degC", None, allow_isa=True)
        temps = (("isa_deviation", 0.0),) if oat == ("isa",) else tuple(("oat", t) for t in oat)
    elif has_dev:
        temps = tuple(("isa_deviation", d)
                      for d in axis("isa_deviation_c", -40.0, 40.0, "degC", None))
    else:
        temps = (("isa_deviation", own_dev),)
    n = len(weights) * len(altitudes) * len(temps) * len(winds)
    if n > MAX_CONDITIONS:
        raise ChartError(f"{where_spec}: {n} conditions; at most {MAX_CONDITIONS}: make the axes "
                         f"coarser")
    conditions = tuple(Condition(w, h, t, v) for h in altitudes for t in temps for v in winds
                       for w in weights)
    options = {"vehicle.gross_weight_lb": ("weights_lb", lambda c: c.gross_weight_lb),
               "environment.pressure_altitude_ft": ("altitudes_ft",
                                                    lambda c: c.pressure_altitude_ft),
               "environment.oat_c": ("oat_c", lambda c: c.temperature[1]),
               "environment.isa_deviation_c": ("isa_deviation_c", lambda c: c.temperature[1]),
               "environment.wind_speed_kt": ("wind_kt", lambda c: c.wind_kt),
               "environment.wind_from_deg": ("wind_kt", lambda c: c.wind_kt)}
    for c in conditions:
        try:
            config.load_scenario(scenario_path, overrides=fixed + c.overrides())
        except config.ScenarioError as err:
            key, value_of = options.get(err.key, (None, None))
            if key is None:
                raise ChartError(f"condition {c.label()}: {err}") from None
            name = AXIS_OPTIONS[key] if key in cli else (
                key if source else AXIS_OPTIONS[key])
            where = "command line" if key in cli or not source else where_spec
            raise ChartError(f"{where}: {name} = {_num(value_of(c))} (condition {c.label()}): "
                             f"{err.allowed}") from None
    return ChartSpec(source=where_spec, description=description, scenario_path=scenario_path,
                     fixed=tuple(fixed), weights_lb=weights, altitudes_ft=altitudes,
                     temperatures=temps, winds_kt=winds, runway_lengths_ft=lengths,
                     search=search, conditions=conditions)


def parse_list(option: str, text: str, *, allow_isa=False):
    """A command-line list: ``A,B,C`` or ``START:STOP:STEP`` (STOP included when on a step),
    or (``allow_isa``) ``isa``. Returns floats (or ``("isa",)``); the ranges of each axis are
    checked by :func:`build_spec`."""
    t = str(text).strip()
    if allow_isa and t.lower() == "isa":
        return ("isa",)
    what = f"{option} {text!r}: expected A,B,C or START:STOP:STEP" + (", or isa" if allow_isa
                                                                       else "")
    try:
        if ":" in t:
            parts = t.split(":")
            if len(parts) != 3:
                raise ChartError(what)
            start, stop, step = (Decimal(p) for p in parts)
            if not (start.is_finite() and stop.is_finite() and step.is_finite()) or step <= 0 \
                    or stop < start:
                raise ChartError(f"{what} with START <= STOP and STEP > 0")
            n = int((stop - start) / step) + 1
            if n > MAX_CONDITIONS:
                raise ChartError(f"{what}: {n} values, at most {MAX_CONDITIONS}")
            return [float(start + i * step) for i in range(n)]
        out = [float(Decimal(p)) for p in t.split(",") if p.strip()]
    except InvalidOperation:
        raise ChartError(what) from None
    if not out or not all(math.isfinite(v) for v in out):
        raise ChartError(what)
    return out


DEFAULT_STEP_LB = 250.0
"""[lb] the bracket step of :func:`max_weight`."""


FIGURES = {"runway": "chart_runway.png", "speeds": "chart_speeds.png",
           "max_weight": "chart_max_weight.png"}
"""``--out DIR``: the figures (:mod:`mjroll.chart_plots`)."""
