"""Flight-manual charts: the required runway, the liftoff speed and the decision point for
every weight, pressure altitude, temperature and wind, and the heaviest weight a runway takes.

A performance engineer's deliverable is a chart, not one takeoff ([PAPER] I cites the
trade-off between the maximum takeoff weight and the runway length). For each *condition*
(gross weight x pressure altitude x temperature x wind) of a Category A scenario
(``category_a`` by default) this module finds:

- TOSS, V_MIN and V_Y (:func:`mjroll.trim.cached_derived_speeds`, through the takeoff that
  flies them) and the ratings available (takeoff and one-engine contingency torque,
  :meth:`mjroll.engine.Engine.rating_torque_pct`);
- the liftoff speed V_LO and the decision point (CDP height) that minimise the required
  runway, with the longest rejected takeoff (RTO), the longest continued takeoff (CTO) and the
  required runway there (:mod:`mjroll.runway`);
- the liftoff speed and CDP of the lowest continued-takeoff distance ([PAPER] Fig. 9,
  :func:`mjroll.optimize.optimal_cdp`);
- a status (below).

Method
------
Liftoff speeds
    The chart's liftoff-speed grid (``search.liftoff_speeds_kt``, default 20 to 60 kt every
    5 kt) is flown below the condition's TOSS, and TOSS itself is added (``include_toss``).
    The grid starts at 20 kt because light weights need it: at 17,000 lb, sea level ISA,
    the shortest runway is at 25 kt (1160 ft; 1542 ft at TOSS 32.5 kt, 2892 ft at 30 kt),
    and with a grid from 30 kt that condition needed more runway than the same weight at
    ISA+20 (1482 ft at 30 kt); 15 kt has no safe CDP there.
    Speeds at or above TOSS are left out: above TOSS the reject starts faster and the
    all-engines climb to a given CDP is longer, and in every condition explored the runway
    grew with V_LO above TOSS (17,000 lb, sea level ISA: 1542 ft at TOSS 32.5 kt, 1848 ft
    at 35 kt, 2404 ft at 40 kt, 3738 ft at 50 kt). The required runway against V_LO is not
    smooth: below some speed the procedure becomes unsafe (at 21,000 lb, sea level ISA, no
    CDP gives a safe reject *and* continue at 35 or 40 kt; 45 kt needs 4050 ft, 50 kt
    4735 ft), so the search is a bracketing on the grid, not a gradient search:

    1. the first round flies every grid speed below TOSS and TOSS, and with a warm start
       also the previous condition's optimum speed (when it is off the grid). The runway
       against V_LO has several minima, so the whole grid is the cover: at 17,000 lb, sea
       level ISA, 2593 ft at 20 kt, 1160 ft at 25 kt, 2892 ft at 30 kt, 1542 ft at TOSS
       32.5 kt (every other grid speed missed 25 kt); at 19,000 lb, ISA+20, 4955 ft at 50 kt
       and 3926 ft at TOSS 51.1 kt, but 2606 ft at 37.5 kt;
    2. while the best speed so far (shortest required runway of its two critical failures,
       :func:`mjroll.runway.optimal_cdp_for_runway` without the grid check) has a grid
       neighbour not flown yet, that neighbour is flown; when no speed is safe, every grid
       speed is flown before the condition is called ``not_possible``;
    2b. where two neighbouring flown speeds are one usable and one not (the edge of the
       usable speeds, where the optimum often lies: 21,000 lb, sea level ISA, 40 kt has no
       safe CDP, 42.5 kt is the optimum) and grid speeds between them are not flown yet, the
       middle one is flown, until each such edge lies between neighbouring grid speeds
       (without this, at 19,000 lb, sea level ISA+20, a warm start flew 30, 35, 50 kt and
       TOSS and never the 40 and 45 kt between the unusable 35 kt and the usable 50 kt);
    3. the interval between the best speed and each flown neighbour is halved until it is at
       most ``speed_tol_kt`` (2.5 kt) wide.

    The lowest-CTO optimum runs the same search with the CTO distance of
    :func:`mjroll.optimize.optimal_cdp` as the objective (its statuses: only ``ok`` counts).
Decision point at each speed
    :func:`mjroll.runway.optimal_cdp_for_runway` (the CDP scan with the critical failures at
    each height, golden section on the CTO, bisection for the balanced point). Cold, it scans
    ``search.cdp_scan_ft`` (the runway module's 15 to 300 ft). Warm, it scans
    :data:`WARM_POINTS` heights over ``+/- warm_window_ft`` around a guess: the optimum CDP
    interpolated in V_LO between the speeds of this condition flown so far, else those of the
    previous condition of the chain, plus one guard height on each side (the nearest heights
    of the cold scan outside the window). A warm search whose optimum lies within the CDP
    tolerance of an end of its window (an end that is not an end of the full scan: also
    when a guard height does better), or that is not ``ok``, is flown again with the full
    scan (``fallback``). The warm start is a heuristic: it can still settle on another local
    minimum than the cold scan would (the runway against the CDP has several), which
    ``benchmarks/chart_cost.py --cold`` measures. The lowest-CTO search warm-starts the
    bracket of :func:`mjroll.optimize.optimal_cdp` the same way (and falls back when the
    lower end already stays above 35 ft or the upper end does not).
Check with the whole failure grid
    The best speed's optimum is flown with the engine failing at every point of the
    :func:`mjroll.runway.required_runway` grid; that grid's required runway, RTO, CTO and
    critical case are the reported ones. If the grid finds an unsafe failure point the next
    best speed is checked (at most :data:`VERIFY_TRIES` speeds).
Warm start along weight (``search.warm_start``, off by default)
    The conditions of one pressure altitude, temperature and wind form a *chain*, flown in
    the order of the weights given; each condition starts from the one before it. Measured
    on the must-show chart it does not pay: with the whole speed grid as the cover and the
    guard heights, warm flew 15,736 takeoffs (456 s CPU) and cold 14,600 (439 s), and the
    answers differed by 2 to 62 ft at three conditions (other local minima, both ways).
    Cold, every condition depends on itself alone, all run in one batch (better load
    balance), and ``max-weight`` flies exactly the chart's numbers.

Status of a condition
    ``ok`` (the optimum was found and the whole failure grid is safe there), ``no_toss`` (no
    airspeed gives a 100 ft/min one-engine climb: nothing is flown), ``not_possible`` (no
    liftoff speed of the grid has a CDP whose critical reject stops and whose critical
    continue succeeds), ``inconclusive`` (the critical failures are safe at some speed but
    the whole failure grid is not, at each speed checked). The lowest-CTO optimum has its
    own status (``ok``, ``not_possible``, ``no_toss`` or ``off``).

Running and resuming
    With the warm start the chains are flown in waves (wave k holds the k-th condition of
    every chain); without it all conditions are one wave. A wave
    with at least as many conditions as workers runs one condition per worker
    (:func:`mjroll.executor.run_jobs`: process pool or a Dask scheduler); a smaller one runs
    its conditions one after the other here and spreads each condition's liftoff speeds and
    failure points over the workers. With ``--out DIR`` each finished condition is appended
    to ``DIR/chart.jsonl`` at once (one JSON line, fsynced); ``--resume`` skips the
    conditions already there. A condition's record depends only on the scenario file, the
    overrides, the search settings, the condition and the weight it was warm-started from,
    so a process-pool, an in-process, a Dask or a resumed run write the same numbers.

Maximum weight
    :func:`max_weight` (``mjroll max-weight``): the heaviest gross weight within the
    vehicle's limits whose required runway (status ``ok``) fits a runway length, by
    bisection on the weight to a bracket step (250 lb); a weight that is not ``ok`` counts
    as not fitting; ``heaviest_fits`` and ``lightest_does_not_fit`` name the two ends.
    :func:`max_weight_table` reads the same from a chart's flown weights, interpolating
    linearly between two neighbouring ``ok`` weights (the maximum-weight figure).

Outputs
    ``--json``: :func:`chart_document` (``conditions``, ``max_weight``, ``mjroll_version``,
    ``scenario_sha256``, ``inputs``, ``provenance``, cost). ``--out DIR``: ``chart.jsonl``
    (as the conditions finish), then ``chart.csv`` (unit-suffixed columns), ``chart.json``,
    the figures of :mod:`mjroll.chart_plots` (``chart_runway.png``, ``chart_speeds.png``,
    ``chart_max_weight.png``) and ``chart.html`` (one self-contained page: the figures
    embedded, the table, the inputs, the mjroll version and the scenario hash). The
    progress line (conditions done, takeoffs flown, elapsed, ETA) goes to stderr on a
    terminal, or with ``--progress``.

Command line
    ``mjroll chart [SPEC.yaml] [--weights-lb LIST] [--altitudes-ft LIST] [--oat-c LIST|isa]
    [--isa-deviation-c LIST] [--wind-kt LIST] [--runway-lengths-ft LIST] [--set KEY=VALUE]
    [--out DIR] [--json] [--workers N | --scheduler ADDR] [--resume] [--progress|--quiet]``
    and ``mjroll max-weight [SCENARIO] --runway-ft L [--altitude-ft H] [--oat-c T|isa |
    --isa-deviation-c D] [--wind-kt W] [--step-lb S] [--min-weight-lb W] [--max-weight-lb
    W] [--set ...] [--json] [--workers N | --scheduler ADDR]``. Lists are ``A,B,C`` or
    ``START:STOP:STEP``. The spec format is in :func:`load_spec`. Bad input is one line
    ``mjroll: error: ...`` (exit status 2) before anything is flown.

Units: SI inside; the JSON, CSV, tables and figures are in lb, ft, kt, degC and % torque.
"""

from __future__ import annotations

import argparse
import dataclasses
import difflib
import hashlib
import json
import math
import sys
import time
from decimal import Decimal, InvalidOperation
from pathlib import Path

import yaml

from mjroll import units

FT, KT, LB = units.FT, units.KT, units.LB

__all__ = [
    "ChartError", "Search", "Condition", "ChartSpec", "DEFAULT_SEARCH", "load_spec",
    "build_spec", "condition_speeds", "evaluate_condition", "run_chart", "condition_for_output",
    "max_weight", "max_weight_table", "chart_document", "write_outputs", "csv_text",
    "register", "register_max_weight", "command", "max_weight_command",
    "JSONL_FILE", "CSV_FILE", "JSON_FILE", "HTML_FILE", "FIGURES",
]

JSONL_FILE = "chart.jsonl"
"""``--out DIR``: one JSON record per finished condition, appended as it finishes."""
CSV_FILE = "chart.csv"
"""``--out DIR``: the table (one row per condition, unit-suffixed columns), at the end."""
JSON_FILE = "chart.json"
"""``--out DIR``: what ``--json`` prints, at the end."""
HTML_FILE = "chart.html"
"""``--out DIR``: the self-contained summary page (figures embedded), at the end."""

WARM_POINTS = 5
"""CDP heights of a warm-started scan (evenly over the window, ends included)."""
COST_KEY = "_cost"
"""Key of what a condition cost (CPU and wall time) in a freshly flown result; never written
to the JSONL record (:func:`run_chart` takes it out)."""
VERIFY_TRIES = 2
"""Liftoff speeds whose optimum is checked with the whole failure grid, best first."""
TOSS_MATCH = 0.01 * KT
"""[m/s] a grid speed this close to TOSS is TOSS."""
STATUSES = ("ok", "inconclusive", "no_toss", "not_possible")
CTO_LO = 35.0 * FT
"""[m] lowest CDP of the lowest-CTO search (:data:`mjroll.optimize.DEFAULT_LO`)."""
CTO_HI = 300.0 * FT
"""[m] highest CDP of the lowest-CTO search (:data:`mjroll.optimize.DEFAULT_HI`)."""


from mjroll.errors import InputDataError  # noqa: E402 (the one input-error base)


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
    from mjroll import config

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
    from mjroll import config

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
    from mjroll import config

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
    from mjroll import atmosphere, config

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
                search_set[key.split(".", 1)[1]] = yaml.safe_load(value)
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


# --------------------------------------------------------------------------------------------
# one condition
# --------------------------------------------------------------------------------------------


def _as_category_a(scenario):
    from mjroll import runway

    return runway.category_a_scenario(scenario)


def _as_continued(scenario):
    """The scenario as a continued takeoff with the failure at the CDP (what the lowest-CTO
    optimum and the no-TOSS verdict of :class:`mjroll.sim.Takeoff` fly)."""
    proc = dataclasses.replace(scenario.procedure, kind="continued_takeoff")
    failure = dataclasses.replace(scenario.engine_failure, at="cdp", time=None, distance=None,
                                  height=None, airspeed=None)
    return dataclasses.replace(scenario, procedure=proc, engine_failure=failure)


def _with(scenario, liftoff_speed=None, cdp_height=None):
    proc = scenario.procedure
    if liftoff_speed is not None:
        proc = dataclasses.replace(proc, liftoff_speed=float(liftoff_speed))
    if cdp_height is not None:
        proc = dataclasses.replace(proc, cdp_height=float(cdp_height))
    return dataclasses.replace(scenario, procedure=proc)


def _finite(x):
    return None if x is None or not math.isfinite(float(x)) else float(x)


def condition_speeds(scenario) -> dict:
    """TOSS, V_MIN, V_Y [m/s] (None when there is none) and the ratings available [% torque]
    of a scenario's weight and atmosphere, as its takeoffs fly them (the cached derived
    speeds), and ``no_toss`` (the reason, or None)."""
    from mjroll import sim
    from mjroll.flight import Flight

    cont = _as_continued(scenario)
    vehicle = sim.build_vehicle(cont)
    takeoff = sim.Takeoff(cont, vehicle, Flight(vehicle, cont.environment))
    torques = sim.scenario_torques(cont)
    toss = _finite(takeoff.plan.toss)
    abort = takeoff.abort
    return {"toss": toss, "v_min": _finite(takeoff.speeds.get("v_min")),
            "v_y": _finite(takeoff.speeds.get("v_y")),
            "takeoff_torque_available_pct": torques["takeoff_torque_available_pct"],
            "oei_torque_available_pct": torques["oei_torque_available_pct"],
            "no_toss": abort[1] if abort is not None and abort[0] == "no_toss" else None}


def _serial_map(func, jobs, workers=None, progress=None):
    return [func(j) for j in jobs]


def _height_runs(h) -> int:
    """Takeoffs flown for one CDP height of the runway search: its all-engines path, the
    decision runs of its boundary and its two critical failures."""
    b = h.get("boundary")
    return 1 + (b["runs"] if b else 0) + (h.get("rto") is not None) + (h.get("cto") is not None)


def _runway_search(scenario, v, toss, window, search):
    from mjroll import runway

    kw = dict(toss=toss, tol=search.cdp_tol, verify=False, map_jobs=_serial_map, workers=1)
    full_lo, full_hi = min(search.cdp_scan), max(search.cdp_scan)
    runs = 0
    fallback = False
    r = None
    if window is not None:
        lo, hi = window
        scan = [lo + (hi - lo) * k / (WARM_POINTS - 1) for k in range(WARM_POINTS)]
        # a guard height on each side: the nearest heights of the cold scan outside the
        # window. The runway against the CDP can have more than one minimum (19,000 lb, sea
        # level ISA, 35 kt: 3564 ft at 23 ft, CTO-limited, inside a warm window of 15-40
        # ft; 2136 ft at the balanced 53 ft outside it); a guard that does better pulls the
        # optimum to the window's edge, and that sends the search back to the cold scan.
        below = [x for x in search.cdp_scan if x < lo - 1e-9]
        above = [x for x in search.cdp_scan if x > hi + 1e-9]
        ext_lo, ext_hi = (below[-1] if below else lo), (above[0] if above else hi)
        scan = tuple(sorted(set(scan) | {ext_lo, ext_hi}))
        r = runway.optimal_cdp_for_runway(scenario, v, scan=scan, lo=ext_lo, hi=ext_hi, **kw)
        runs += sum(_height_runs(h) for h in r["heights"])
        h = r["optimal_cdp_height"]
        edge = h is not None and ((lo > full_lo + 1e-9 and h <= lo + search.cdp_tol)
                                  or (hi < full_hi - 1e-9 and h >= hi - search.cdp_tol))
        if r["status"] != "ok" or edge:
            fallback, r = True, None
    if r is None:
        r = runway.optimal_cdp_for_runway(scenario, v, scan=search.cdp_scan, lo=full_lo,
                                          hi=full_hi, **kw)
        runs += sum(_height_runs(h) for h in r["heights"])
    return {"liftoff_speed": float(v), "status": r["status"],
            "optimal_cdp_height": r["optimal_cdp_height"],
            "required_runway": r["required_runway"], "rto_distance": r["rto_distance"],
            "cto_distance": r["cto_distance"], "limited_by": r["limited_by"],
            "balanced": bool(r["balanced"]), "notes": list(r["notes"]),
            "heights_flown": len(r["heights"]), "takeoffs": runs,
            "window": None if window is None else [float(window[0]), float(window[1])],
            "fallback": fallback}


def _cto_search(scenario, v, toss, window, search):
    from mjroll import optimize

    cont = _as_continued(scenario)
    runs = 0
    fallback = False
    r = None
    if window is not None and v < toss:
        lo, hi = window
        r = optimize.optimal_cdp(cont, v, lo=lo, hi=hi, neighbour=0.0, toss=toss)
        runs += r["n_runs"]
        lower_above = r["bracket"] is not None and r["bracket"][0] is None
        if ((lower_above and lo > CTO_LO + 1e-9) or (r["status"] == "failed" and hi < CTO_HI
                                                      - 1e-9)):
            fallback, r = True, None
    if r is None:
        r = optimize.optimal_cdp(cont, v, lo=CTO_LO, hi=CTO_HI, neighbour=0.0, toss=toss)
        runs += r["n_runs"]
    return {"liftoff_speed": float(v), "status": r["status"], "regime": r["regime"],
            "optimal_cdp_height": r["optimal_cdp_height"], "cto_distance": r["cto_distance"],
            "min_wheel_height": r["min_wheel_height"], "notes": list(r["notes"]),
            "takeoffs": runs, "fallback": fallback,
            "window": None if window is None or v >= toss else [float(window[0]),
                                                                 float(window[1])]}


def _speed_job(args):
    """One liftoff speed of one condition (a picklable job): ``(scenario, kind, v, toss,
    window, search)`` with ``kind`` ``"runway"`` or ``"cto"``."""
    scenario, kind, v, toss, window, search = args
    if kind == "runway":
        return _runway_search(scenario, v, toss, window, search)
    return _cto_search(scenario, v, toss, window, search)


class _SpeedSearch:
    """The bracketing search over the liftoff-speed grid (module docstring, "Liftoff
    speeds"). ``value(result)`` is the objective [m], None when the speed is not usable."""

    def __init__(self, grid, toss, include_toss, tol, value, start=None):
        self.grid = sorted(float(v) for v in grid if v < toss - TOSS_MATCH)
        self.cands = self.grid + ([float(toss)] if include_toss else [])
        self.tol, self.value = tol, value
        self.results: dict = {}
        self.start = start

    def _key(self, v):
        return round(float(v), 6)

    def flown(self, v) -> bool:
        return self._key(v) in self.results

    def add(self, result):
        self.results[self._key(result["liftoff_speed"])] = result

    def first(self) -> list:
        c = self.cands
        if not c:
            return []
        # every grid speed and TOSS always (the runway against V_LO has several minima: a
        # cover of every other speed missed the best one), and the warm start's speed with
        # its two grid neighbours
        cold = list(c)
        if self.start is None or not math.isfinite(self.start):
            return self._new(cold)
        below = [v for v in c if v < self.start - TOSS_MATCH]
        above = [v for v in c if v > self.start + TOSS_MATCH]
        picks = below[-1:] + above[:1]
        if c[0] - TOSS_MATCH <= self.start <= c[-1] + TOSS_MATCH:
            picks.append(float(self.start))
        return self._new(cold + picks)

    def _new(self, speeds) -> list:
        out = []
        for v in speeds:
            if not self.flown(v) and all(abs(v - o) > 1e-6 for o in out):
                out.append(float(v))
        return sorted(out)

    def best(self):
        ok = [(self.value(r), k) for k, r in self.results.items() if self.value(r) is not None]
        if not ok:
            return None
        return self.results[min(ok)[1]]

    def next(self) -> list:
        best = self.best()
        if best is None:
            return self._new(self.cands)      # nothing usable yet: fly the whole grid
        vb = best["liftoff_speed"]
        below = [v for v in self.cands if v < vb - 1e-6]
        above = [v for v in self.cands if v > vb + 1e-6]
        need = self._new(below[-1:] + above[:1])
        if need:
            return need
        need = self._boundary_gaps()
        if need:
            return need
        flown = sorted(r["liftoff_speed"] for r in self.results.values())
        lo = [v for v in flown if v < vb - 1e-6]
        hi = [v for v in flown if v > vb + 1e-6]
        mids = []
        for n in (lo[-1:] + hi[:1]):
            if abs(vb - n) > self.tol + 1e-9:
                mids.append(0.5 * (vb + n))
        return self._new(mids)


    def _boundary_gaps(self) -> list:
        """Where two neighbouring flown speeds are one usable and one not, with grid
        speeds between them not flown: the middle one of those, for every such gap (the
        search then walks the edge of the usable speeds to the grid's resolution)."""
        flown = sorted(self.results.values(), key=lambda r: r["liftoff_speed"])
        out = []
        for a, b in zip(flown, flown[1:]):
            if (self.value(a) is None) == (self.value(b) is None):
                continue
            va, vb = a["liftoff_speed"], b["liftoff_speed"]
            between = [v for v in self.cands if va + 1e-6 < v < vb - 1e-6 and not self.flown(v)]
            if between:
                out.append(between[(len(between) - 1) // 2])
        return self._new(out)


def _runway_value(r):
    return r["required_runway"] if r["status"] == "ok" else None


def _cto_value(r):
    return r["cto_distance"] if r["status"] == "ok" and r["cto_distance"] is not None else None


def _guess(v, own: dict, previous: list):
    """The optimum CDP [m] expected at liftoff speed ``v``: interpolated in V_LO between this
    condition's usable speeds around it, else between the previous condition's; None when
    neither has one."""
    for table in (sorted((r["liftoff_speed"], r["optimal_cdp_height"]) for r in own.values()),
                  sorted(previous)):
        pts = [(s, h) for s, h in table if h is not None]
        if not pts:
            continue
        lo = [p for p in pts if p[0] <= v + 1e-9]
        hi = [p for p in pts if p[0] >= v - 1e-9]
        if lo and hi:
            (s0, h0), (s1, h1) = lo[-1], hi[0]
            return h0 if s1 - s0 < 1e-9 else h0 + (h1 - h0) * (v - s0) / (s1 - s0)
        return (lo[-1] if lo else hi[0])[1]
    return None


def _window(guess, lo, hi, half):
    if guess is None:
        return None
    a, b = max(lo, guess - half), min(hi, guess + half)
    if b - a < 0.5 * half:      # pinned to an end of the range: widen inwards
        a, b = (lo, min(hi, lo + 2 * half)) if a <= lo + 1e-9 else (max(lo, hi - 2 * half), hi)
    return (a, b)


def _start(warm, key, toss):
    """The speed a warm search starts from: the previous condition's optimum, or this
    condition's TOSS when that optimum was the previous TOSS (TOSS moves with the weight)."""
    if not warm:
        return None
    v = warm.get(key)
    if isinstance(v, dict):
        v = v.get("liftoff_speed")
    if v is None:
        return None
    prev_toss = warm.get("toss")
    if prev_toss is not None and abs(v - prev_toss) <= TOSS_MATCH:
        return toss
    return v


def evaluate_condition(scenario, search: Search = DEFAULT_SEARCH, warm: dict | None = None, *,
                       map_jobs=None, workers: int = 1, speeds: dict | None = None) -> dict:
    """Search one condition (method in the module docstring).

    Parameters
    ----------
    scenario : mjroll.config.Scenario
        The condition's scenario (``category_a_takeoff`` or ``continued_takeoff``).
    search : Search
    warm : dict, optional
        The previous condition's result (SI, as returned here): its optimum speeds and the
        CDPs at its speeds start this search.
    map_jobs : callable, optional
        ``map_jobs(func, jobs, workers=...)`` for the batches of liftoff speeds and the
        failure grid (default: in this process).
    workers : int
        Processes ``map_jobs`` may use (1: in this process).
    speeds : dict, optional
        :func:`condition_speeds` of the scenario, when known.

    Returns
    -------
    dict
        SI: ``status`` (:data:`STATUSES`), ``notes``, the speeds and ratings of
        :func:`condition_speeds`, ``optimal_liftoff_speed``, ``optimal_cdp_height``,
        ``required_runway``, ``rto_distance``, ``cto_distance`` [m], ``critical_case``,
        ``limited_by``, ``balanced``, ``critical_pair_runway`` [m] (the two critical
        failures' figure the speeds were compared by), ``grid_points``, ``lowest_cto``
        (``liftoff_speed``, ``cdp_height``, ``cto_distance``, ``status``, ``regime``),
        ``runway_speeds`` and ``cto_speeds`` (every speed flown, ascending),
        ``takeoffs_flown``, ``fallbacks`` (warm searches flown again cold).
    """
    from mjroll import runway

    scenario = _as_category_a(scenario)
    map_jobs = map_jobs or _serial_map
    sp = speeds if speeds is not None else condition_speeds(scenario)
    out = {"status": None, "notes": [], **{k: sp[k] for k in (
               "toss", "v_min", "v_y", "takeoff_torque_available_pct",
               "oei_torque_available_pct")},
           "optimal_liftoff_speed": None, "optimal_cdp_height": None, "required_runway": None,
           "rto_distance": None, "cto_distance": None, "critical_case": None,
           "limited_by": None, "balanced": None, "critical_pair_runway": None,
           "grid_points": None,
           "lowest_cto": {"liftoff_speed": None, "cdp_height": None, "cto_distance": None,
                          "status": "off" if not search.lowest_cto else None, "regime": None},
           "runway_speeds": [], "cto_speeds": [], "takeoffs_flown": 0, "fallbacks": 0}
    if sp["toss"] is None:
        out["status"] = "no_toss"
        out["notes"].append(sp["no_toss"] or "no takeoff safety speed")
        if search.lowest_cto:
            out["lowest_cto"]["status"] = "no_toss"
        return out
    toss = sp["toss"]
    warm = warm if search.warm_start else None
    prev_rw = [(r["liftoff_speed"], r["optimal_cdp_height"]) for r in
               (warm or {}).get("runway_speeds", []) if r["status"] == "ok"]
    prev_ct = [(r["liftoff_speed"], r["optimal_cdp_height"]) for r in
               (warm or {}).get("cto_speeds", []) if r["status"] == "ok"]
    rw = _SpeedSearch(search.liftoff_speeds, toss, search.include_toss, search.speed_tol,
                      _runway_value, start=_start(warm, "optimal_liftoff_speed", toss))
    ct = (_SpeedSearch(search.liftoff_speeds, toss, search.include_toss, search.speed_tol,
                       _cto_value, start=_start(warm, "lowest_cto", toss))
          if search.lowest_cto else None)
    lo_rw, hi_rw = min(search.cdp_scan), max(search.cdp_scan)

    def window(kind, v):
        if not search.warm_start:
            return None
        if kind == "runway":
            return _window(_guess(v, {k: r for k, r in rw.results.items()
                                      if r["status"] == "ok"}, prev_rw),
                           lo_rw, hi_rw, search.warm_window)
        if v >= toss - TOSS_MATCH:
            return None
        own = {k: r for k, r in ct.results.items()
               if r["status"] == "ok" and r["liftoff_speed"] < toss - TOSS_MATCH}
        prev = [(s, h) for s, h in prev_ct if s < toss - TOSS_MATCH]
        return _window(_guess(v, own, prev), CTO_LO, CTO_HI, search.warm_window)

    todo = [("runway", v) for v in rw.first()] + ([("cto", v) for v in ct.first()] if ct else [])
    while todo:
        jobs = [(scenario, kind, v, toss, window(kind, v), search) for kind, v in todo]
        for (kind, _v), res in zip(todo, map_jobs(_speed_job, jobs, workers=workers)):
            (rw if kind == "runway" else ct).add(res)
            out["takeoffs_flown"] += res["takeoffs"]
            out["fallbacks"] += bool(res["fallback"])
        todo = [("runway", v) for v in rw.next()] + ([("cto", v) for v in ct.next()]
                                                      if ct else [])
    out["runway_speeds"] = sorted(rw.results.values(), key=lambda r: r["liftoff_speed"])
    if ct is not None:
        out["cto_speeds"] = sorted(ct.results.values(), key=lambda r: r["liftoff_speed"])
        best = ct.best()
        if best is None:
            out["lowest_cto"]["status"] = "not_possible"
        else:
            out["lowest_cto"] = {"liftoff_speed": best["liftoff_speed"],
                                 "cdp_height": best["optimal_cdp_height"],
                                 "cto_distance": best["cto_distance"], "status": "ok",
                                 "regime": best["regime"]}
            if best["liftoff_speed"] <= ct.cands[0] + 1e-6 and len(ct.cands) > 1:
                out["notes"].append(f"the lowest-CTO optimum is at the lowest liftoff speed "
                                    f"searched ({best['liftoff_speed'] / KT:.1f} kt): a lower "
                                    f"one may need less distance")
    ranked = sorted((r for r in out["runway_speeds"] if r["status"] == "ok"),
                    key=lambda r: (r["required_runway"], r["liftoff_speed"]))
    if not ranked:
        out["status"] = "not_possible"
        why = "; ".join(f"{r['liftoff_speed'] / KT:.1f} kt: "
                        + (r["notes"][-1] if r["notes"] else r["status"])
                        for r in out["runway_speeds"])
        out["notes"].append(f"no liftoff speed from {rw.cands[0] / KT:.1f} to "
                            f"{rw.cands[-1] / KT:.1f} kt has a safe decision point ({why})"
                            if rw.cands else "no liftoff speed of the grid is below TOSS")
        return out
    for tries, r in enumerate(ranked[:VERIFY_TRIES]):
        sc = _with(scenario, r["liftoff_speed"], r["optimal_cdp_height"])
        g = runway.required_runway(sc, workers=workers, spacing=search.spacing,
                                   dense_spacing=search.dense_spacing,
                                   map_jobs=map_jobs if workers > 1 else None)
        out["takeoffs_flown"] += 1 + len(g["points"]) + ((g["boundary"] or {}).get("runs") or 0)
        if g["safe"] and g["required_runway"] is not None:
            out.update(status="ok", optimal_liftoff_speed=r["liftoff_speed"],
                       optimal_cdp_height=r["optimal_cdp_height"],
                       required_runway=g["required_runway"], rto_distance=g["rto_distance"],
                       cto_distance=g["cto_distance"], critical_case=g["critical_case"],
                       limited_by=r["limited_by"], balanced=r["balanced"],
                       critical_pair_runway=r["required_runway"], grid_points=len(g["points"]))
            if tries:
                out["notes"].append(f"the whole failure grid was not safe at the "
                                    f"{ranked[0]['liftoff_speed'] / KT:.1f}-kt optimum; the "
                                    f"next best speed is reported")
            if g["required_runway"] > r["required_runway"] + 1.0 * FT:
                out["notes"].append(f"the whole failure grid needs "
                                    f"{g['required_runway'] / FT:.0f} ft, more than the two "
                                    f"critical failures ({r['required_runway'] / FT:.0f} ft)")
            if r["liftoff_speed"] <= rw.cands[0] + 1e-6 and len(rw.cands) > 1:
                out["notes"].append(f"the optimum is at the lowest liftoff speed searched "
                                    f"({r['liftoff_speed'] / KT:.1f} kt): a lower one may "
                                    f"need less runway")
            return out
        out["notes"] += [f"{r['liftoff_speed'] / KT:.1f} kt, CDP "
                         f"{r['optimal_cdp_height'] / FT:.0f} ft: {n}" for n in g["notes"]]
    out["status"] = "inconclusive"
    best = ranked[0]
    out.update(optimal_liftoff_speed=best["liftoff_speed"],
               optimal_cdp_height=best["optimal_cdp_height"],
               critical_pair_runway=best["required_runway"], limited_by=best["limited_by"])
    out["notes"].append("the two critical failures are safe but the whole failure grid is not "
                        f"at the {min(len(ranked), VERIFY_TRIES)} best speed(s): no required "
                        "runway is given")
    return out


# --------------------------------------------------------------------------------------------
# output form of a condition
# --------------------------------------------------------------------------------------------


def _ft(x):
    return None if x is None else float(x) / FT


def _kt(x):
    return None if x is None else float(x) / KT


def condition_for_output(condition: Condition, res: dict, scenario=None) -> dict:
    """One condition of the ``--json`` output (lb, ft, kt, degC, % torque)."""
    from mjroll import atmosphere

    alt = condition.pressure_altitude_ft * FT
    kind, value = condition.temperature
    isa = atmosphere.isa_temperature(alt)
    temp = isa + value if kind == "isa_deviation" else value + units.ZERO_CELSIUS
    air = atmosphere.atmosphere(alt, temp)
    low = res["lowest_cto"]
    out = {
        "gross_weight_lb": condition.gross_weight_lb,
        "pressure_altitude_ft": condition.pressure_altitude_ft,
        "oat_c": _r(temp - units.ZERO_CELSIUS), "isa_deviation_c": _r(temp - isa),
        "density_altitude_ft": _r(air.density_altitude / FT, 1),
        "wind_kt": condition.wind_kt,
        "toss_kt": _kt(res["toss"]), "v_min_kt": _kt(res["v_min"]), "v_y_kt": _kt(res["v_y"]),
        "takeoff_torque_available_pct": res["takeoff_torque_available_pct"],
        "oei_torque_available_pct": res["oei_torque_available_pct"],
        "optimal_liftoff_speed_kt": _kt(res["optimal_liftoff_speed"]),
        "optimal_cdp_height_ft": _ft(res["optimal_cdp_height"]),
        "required_runway_ft": _ft(res["required_runway"]),
        "rto_distance_ft": _ft(res["rto_distance"]),
        "cto_distance_ft": _ft(res["cto_distance"]),
        "critical_case": res["critical_case"], "limited_by": res["limited_by"],
        "status": res["status"],
        "lowest_cto_liftoff_speed_kt": _kt(low["liftoff_speed"]),
        "lowest_cto_cdp_height_ft": _ft(low["cdp_height"]),
        "lowest_cto_distance_ft": _ft(low["cto_distance"]),
        "lowest_cto_status": low["status"], "lowest_cto_regime": low["regime"],
        "takeoffs_flown": res["takeoffs_flown"], "notes": list(res["notes"]),
        "speeds": [{"liftoff_speed_kt": _kt(r["liftoff_speed"]),
                    "optimal_cdp_height_ft": _ft(r["optimal_cdp_height"]),
                    "required_runway_ft": _ft(r["required_runway"]),
                    "rto_distance_ft": _ft(r["rto_distance"]),
                    "cto_distance_ft": _ft(r["cto_distance"]), "limited_by": r["limited_by"],
                    "status": r["status"]} for r in res["runway_speeds"]],
        "cto_speeds": [{"liftoff_speed_kt": _kt(r["liftoff_speed"]),
                        "optimal_cdp_height_ft": _ft(r["optimal_cdp_height"]),
                        "cto_distance_ft": _ft(r["cto_distance"]), "status": r["status"],
                        "regime": r["regime"]} for r in res["cto_speeds"]],
    }
    from mjroll.outputs import json_safe

    return json_safe(out)


CSV_COLUMNS = (
    "gross_weight_lb", "pressure_altitude_ft", "oat_c", "isa_deviation_c", "density_altitude_ft",
    "wind_kt", "status", "toss_kt", "v_min_kt", "v_y_kt", "takeoff_torque_available_pct",
    "oei_torque_available_pct", "optimal_liftoff_speed_kt", "optimal_cdp_height_ft",
    "required_runway_ft", "rto_distance_ft", "cto_distance_ft", "critical_case", "limited_by",
    "lowest_cto_liftoff_speed_kt", "lowest_cto_cdp_height_ft", "lowest_cto_distance_ft",
    "lowest_cto_status", "takeoffs_flown", "notes")


def csv_text(conditions: list[dict]) -> str:
    """The chart table as CSV (:data:`CSV_COLUMNS`, unit-suffixed; empty cell: none)."""
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CSV_COLUMNS)
    for c in conditions:
        row = []
        for k in CSV_COLUMNS:
            v = c.get(k)
            if k == "notes":
                v = " | ".join(v or [])
            elif isinstance(v, float):
                v = f"{v:.6g}" if not k.endswith("_pct") else f"{v:.3f}"
            row.append("" if v is None else v)
        w.writerow(row)
    return buf.getvalue()


# --------------------------------------------------------------------------------------------
# running a chart
# --------------------------------------------------------------------------------------------


def fingerprint(provenance: dict, search: Search) -> str:
    """What makes two charts' records interchangeable: mjroll version, scenario bytes,
    overrides and search settings (16 hex digits)."""
    canonical = json.dumps({"version": provenance.get("mjroll_version"),
                            "scenario_sha256": provenance.get("scenario_sha256"),
                            "overrides": list(provenance.get("overrides") or ()),
                            "search": repr(search)}, sort_keys=True)
    return hashlib.sha256(canonical.encode("utf-8")).hexdigest()[:16]


def _condition_job(args):
    """One condition (a picklable job): ``(scenario_path, fixed, condition, search, warm,
    inner_workers, scheduler)`` -> the SI result of :func:`evaluate_condition`."""
    from functools import partial

    from mjroll import config, optimize

    path, fixed, condition, search, warm, inner, scheduler = args
    scenario = config.load_scenario(path, overrides=list(fixed) + condition.overrides())
    if scheduler is not None:
        mj = partial(optimize.map_jobs, scheduler=scheduler)
        inner = max(inner, 2)
    elif inner > 1:
        mj = optimize.map_jobs
    else:
        mj = None
    t0, c0 = time.perf_counter(), time.process_time()
    res = _json_si(evaluate_condition(scenario, search, warm, map_jobs=mj, workers=inner))
    # what it cost, outside the record (records are the same on every run): CPU time of
    # this process (the flying, unless the speeds ran on an inner pool) and wall time
    res[COST_KEY] = {"cpu_s": time.process_time() - c0, "wall_s": time.perf_counter() - t0,
                     "inner_workers": inner}
    return res


def _json_si(res):
    """The SI result as JSON would give it back (tuples as lists, no inf): what a resumed
    run decodes is then exactly what a fresh one holds."""
    from mjroll.outputs import json_safe

    return json.loads(json.dumps(json_safe(res), allow_nan=False))


def _results_file(out_dir, fp, provenance, resume, conditions_by_id):
    from mjroll import executor, outputs

    path = Path(out_dir) / JSONL_FILE

    def key(job):
        cond, warm_weight = job[2], job[4] and job[4].get("_weight_lb")
        text = json.dumps([fp, cond.key(), warm_weight])
        return hashlib.sha256(text.encode("utf-8")).hexdigest()[:12]

    def encode(job, res):
        cond = job[2]
        res = {k: v for k, v in res.items() if k != COST_KEY}
        return {"id": key(job), "fingerprint": fp, "condition": cond.key(),
                "warm_start_weight_lb": job[4] and job[4].get("_weight_lb"),
                "result": condition_for_output(cond, res), "detail_si": outputs.json_safe(res),
                "provenance": provenance}

    def decode(job, record):
        return record["detail_si"]

    def check(record):
        if not (isinstance(record.get("detail_si"), dict)
                and isinstance(record.get("fingerprint"), str)):
            return 'not a chart record {"id", "fingerprint", "condition", "result", "detail_si"}'
        if record["fingerprint"] != fp:
            return (f"id {record['id']} is a condition of another chart (another scenario "
                    f"file, --set, search settings or mjroll version); delete {path} or use "
                    f"another --out")
        return None

    return executor.ResultsFile(path, key=key, resume=resume, encode=encode, decode=decode,
                                check=check)


class _Progress:
    """``chart [####------] 5/12 conditions  1234 takeoffs  elapsed 0:03:10  ETA 0:04:26``."""

    WIDTH = 20

    def __init__(self, total, enabled, label="chart", stream=None):
        self.stream = stream or sys.stderr
        tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.enabled = (tty if enabled is None else bool(enabled)) and total > 0
        self.tty = tty and self.enabled
        self.total, self.done, self.new, self.takeoffs = total, 0, 0, 0
        self.t0 = time.monotonic()
        self.label = label

    def update(self, done=0, new=0, takeoffs=0):
        self.done += done
        self.new += new
        self.takeoffs += takeoffs
        if not self.enabled or not done:
            return
        from mjroll.executor import _clock

        el = time.monotonic() - self.t0
        left = self.total - self.done
        eta = _clock(el / self.new * left) if self.new else "?"
        fill = self.done * self.WIDTH // self.total
        line = (f"{self.label} [{'#' * fill}{'-' * (self.WIDTH - fill)}] {self.done}/{self.total}"
                f" conditions  {self.takeoffs} takeoffs flown  elapsed {_clock(el)}  ETA {eta}")
        try:
            print(("\r" + line) if self.tty else line, end="" if self.tty else "\n",
                  file=self.stream, flush=True)
        except (BrokenPipeError, ValueError):
            self.enabled = False

    def close(self):
        if self.tty:
            try:
                print(file=self.stream, flush=True)
            except (BrokenPipeError, ValueError):
                pass


def run_chart(spec: ChartSpec, *, workers: int | None = None, scheduler: str | None = None,
              out_dir=None, resume: bool = False, progress: bool | None = None,
              provenance: dict | None = None, cost: list | None = None) -> list[dict]:
    """Fly every condition of a chart (waves of the chains, module docstring).

    Parameters
    ----------
    spec : ChartSpec
    workers : int, optional
        Local processes (default all cores; 1 in this process). Not with ``scheduler``.
    scheduler : str, optional
        A Dask scheduler address: the conditions run on its workers.
    out_dir : path, optional
        Append each finished condition to ``out_dir/chart.jsonl``.
    resume : bool
        Skip the conditions already in ``out_dir/chart.jsonl``.
    progress : bool or None
        The progress line (conditions, takeoffs flown, ETA) on stderr: True, None (on a
        terminal) or False.
    cost : list, optional
        Gets one ``{"cpu_s", "wall_s", "inner_workers"}`` per condition flown (not those
        taken from the results file): the CPU time of the process that flew it (all of it
        when ``inner_workers`` is 1; without its inner pool's workers otherwise).

    Returns
    -------
    list of dict
        ``{"condition": Condition, "result": SI dict}`` in the order of
        ``spec.conditions``.
    """
    from mjroll import executor, outputs

    if workers is not None and scheduler is not None:
        raise ChartError("--workers and --scheduler: give one of them, not both")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise ChartError(f"--workers {workers!r}: must be a whole number of at least 1")
    n_workers = workers or executor.default_workers()
    chains: dict = {}
    for c in spec.conditions:
        chains.setdefault(c.chain(), []).append(c)
    waves = []
    if spec.search.warm_start:
        for k in range(max(len(v) for v in chains.values())):
            waves.append([v[k] for v in chains.values() if k < len(v)])
    else:   # no condition waits for another: one batch, the pool balances it
        waves.append(list(spec.conditions))
    prov = provenance or outputs.provenance(None, overrides=spec.fixed,
                                            scenario_file=spec.scenario_path)
    fp = fingerprint(prov, spec.search)
    results: dict = {}
    costs = [] if cost is None else cost
    bar = _Progress(len(spec.conditions), progress)
    path = str(spec.scenario_path)
    try:
        for k, wave in enumerate(waves):
            # a wave as large as the pool runs a condition per worker; a smaller one runs its
            # conditions here, each spreading its speeds and failure points over the workers
            outer = scheduler is not None or len(wave) >= n_workers or n_workers == 1
            jobs = []
            for c in wave:
                chain = chains[c.chain()]
                i = chain.index(c)
                warm = None
                if i and spec.search.warm_start:
                    warm = dict(results[chain[i - 1]], _weight_lb=chain[i - 1].gross_weight_lb)
                jobs.append((path, spec.fixed, c, spec.search, warm,
                             1 if outer else n_workers, None))
            store = (None if out_dir is None else
                     _results_file(out_dir, fp, prov, resume or k > 0, None))
            new = [0]

            def done(_i, res):
                new[0] += 1
                bar.update(done=1, new=1, takeoffs=res.get("takeoffs_flown", 0))

            values = executor.run_jobs(
                _condition_job, jobs, workers=None if scheduler else
                (min(n_workers, len(jobs)) if outer else 1), scheduler=scheduler,
                on_result=done, results=store, progress=False, label="chart",
                unit="conditions")
            for c, v in zip(wave, values):
                cost = v.pop(COST_KEY, None) if isinstance(v, dict) else None
                if cost is not None:
                    costs.append(cost)
                results[c] = v
            bar.update(done=len(wave) - new[0])     # the conditions taken from the file
    finally:
        bar.close()
    return [{"condition": c, "result": results[c]} for c in spec.conditions]


# --------------------------------------------------------------------------------------------
# the maximum-weight table of a chart (interpolated between flown weights)
# --------------------------------------------------------------------------------------------


def _fits_ft(c: dict, length_ft: float) -> bool:
    return c["status"] == "ok" and c["required_runway_ft"] is not None \
        and c["required_runway_ft"] <= length_ft


def default_runway_lengths(conditions: list[dict]) -> list[float]:
    """Runway lengths [ft] for the maximum-weight chart when the spec gives none: three
    multiples of 500 ft inside the range of the ``ok`` required runways (fewer when the
    range is narrow; none when nothing is ``ok``)."""
    req = [c["required_runway_ft"] for c in conditions
           if c["status"] == "ok" and c["required_runway_ft"] is not None]
    if not req:
        return []
    lo, hi = min(req), max(req)
    out = []
    for f in (0.25, 0.5, 0.75):
        v = 500.0 * round((lo + (hi - lo) * f) / 500.0)
        if v > 0 and v not in out:
            out.append(v)
    return out


def max_weight_table(conditions: list[dict], runway_lengths_ft) -> list[dict]:
    """The heaviest weight whose required runway fits each runway length, for each chain
    (pressure altitude, temperature, wind) of a chart, from its flown weights (ft, lb).

    Between two neighbouring flown weights that are both ``ok``, one fitting and the next
    not, the weight is interpolated linearly in the required runway (``basis:
    interpolated``). When the heaviest ``ok`` weight fits and no heavier one was flown, or
    the next heavier one is not ``ok``, that flown weight is given as a lower bound
    (``basis: at_least``). When even the lightest flown weight does not fit (or is not
    ``ok``), there is no weight (``basis: below_lightest``).

    Returns
    -------
    list of dict
        ``runway_length_ft``, ``pressure_altitude_ft``, ``oat_c``, ``isa_deviation_c``,
        ``density_altitude_ft``, ``wind_kt``, ``max_gross_weight_lb`` (None: none),
        ``basis``, ``bracket_lb`` (the flown weights around it), ``note``.
    """
    chains: dict = {}
    for c in conditions:
        key = (c["pressure_altitude_ft"], c["oat_c"], c["wind_kt"])
        chains.setdefault(key, []).append(c)
    out = []
    for length in runway_lengths_ft:
        for (_alt, _oat, _wind), cs in chains.items():
            cs = sorted(cs, key=lambda c: c["gross_weight_lb"])
            row = {"runway_length_ft": float(length),
                   "pressure_altitude_ft": cs[0]["pressure_altitude_ft"],
                   "oat_c": cs[0]["oat_c"], "isa_deviation_c": cs[0]["isa_deviation_c"],
                   "density_altitude_ft": cs[0]["density_altitude_ft"],
                   "wind_kt": cs[0]["wind_kt"], "max_gross_weight_lb": None,
                   "basis": "below_lightest", "bracket_lb": None, "note": None}
            fitting = [i for i, c in enumerate(cs) if _fits_ft(c, length)]
            if not fitting or not _fits_ft(cs[0], length):
                first = cs[0]
                row["note"] = (f"the lightest weight flown ({_num(first['gross_weight_lb'])} "
                               f"lb) " + ("does not fit" if first["status"] == "ok" else
                                          f"is {first['status']}"))
                out.append(row)
                continue
            # the first weight that does not fit, walking up from the lightest
            i = 0
            while i + 1 < len(cs) and _fits_ft(cs[i + 1], length):
                i += 1
            a = cs[i]
            if i + 1 == len(cs):
                row.update(max_gross_weight_lb=a["gross_weight_lb"], basis="at_least",
                           bracket_lb=[a["gross_weight_lb"], None],
                           note="the heaviest weight flown fits")
            elif cs[i + 1]["status"] != "ok":
                b = cs[i + 1]
                row.update(max_gross_weight_lb=a["gross_weight_lb"], basis="at_least",
                           bracket_lb=[a["gross_weight_lb"], b["gross_weight_lb"]],
                           note=f"the next weight flown ({_num(b['gross_weight_lb'])} lb) is "
                                f"{b['status']}: not interpolated")
            else:
                b = cs[i + 1]
                ra, rb = a["required_runway_ft"], b["required_runway_ft"]
                w = a["gross_weight_lb"] + (length - ra) / (rb - ra) * (
                    b["gross_weight_lb"] - a["gross_weight_lb"]) if rb > ra else \
                    a["gross_weight_lb"]
                row.update(max_gross_weight_lb=_r(w, 1), basis="interpolated",
                           bracket_lb=[a["gross_weight_lb"], b["gross_weight_lb"]],
                           note=f"interpolated between {_num(a['gross_weight_lb'])} lb "
                                f"({ra:.0f} ft) and {_num(b['gross_weight_lb'])} lb ({rb:.0f} ft)")
            out.append(row)
    return out


# --------------------------------------------------------------------------------------------
# the heaviest weight a runway takes (bracketed search)
# --------------------------------------------------------------------------------------------

MAX_WEIGHT_STATUSES = ("ok", "heaviest_fits", "lightest_does_not_fit")
"""``ok``: bracketed to the step; ``heaviest_fits``: the heaviest weight searched fits (the
answer is that limit, a heavier aircraft may fit too); ``lightest_does_not_fit``: even the
lightest weight searched needs more runway, or is not ``ok`` (no answer)."""
DEFAULT_STEP_LB = 250.0
"""[lb] the bracket step of :func:`max_weight`."""


def weight_limits_lb(scenario_path, fixed=()) -> tuple:
    """The vehicle's gross-weight limits [lb] (its ``limits.gross_weight_lb``)."""
    from mjroll import config, vehicles

    try:
        sc = config.load_scenario(scenario_path, overrides=list(fixed))
    except config.ScenarioError as err:
        raise ChartError(str(err)) from None
    vs = vehicles.vehicle_spec(sc.vehicle.model)
    return (round(vs.min_gross_mass / LB, 6), round(vs.max_gross_mass / LB, 6))


def max_weight(spec: ChartSpec, runway_length_ft: float, *, step_lb: float = DEFAULT_STEP_LB,
               workers: int | None = None, scheduler: str | None = None,
               progress: bool | None = None) -> dict:
    """The heaviest gross weight whose required runway (status ``ok``) fits a runway.

    Bisection on the weight between the two weights of ``spec`` (the lightest and the
    heaviest searched, normally the vehicle's limits; one pressure altitude, temperature
    and wind): the heaviest is flown first (it fits: ``heaviest_fits``), then the lightest
    (it does not: ``lightest_does_not_fit``); then while the bracket ``[fits, does not
    fit]`` is wider than ``step_lb`` the weight ``step_lb * floor(n / 2)`` above its lower
    end (``n`` the steps across it) is flown. A weight whose status is not ``ok`` counts
    as not fitting, so the answer is the heaviest weight found whose required runway fits,
    with the next heavier weight flown at most ``step_lb`` above it. Each weight is
    :func:`evaluate_condition`, warm-started from the nearest ``ok`` weight flown before it
    (``search.warm_start``), its liftoff speeds and failure points spread over the workers.

    The required runway is assumed to grow with the weight inside the bracket (it does
    wherever the chart shows ``ok``: ``tests/scenarios/test_chart.py``); where it does not,
    the answer is still a weight that fits with a heavier one ``step_lb`` above that does
    not, but not necessarily the heaviest such weight.

    Returns
    -------
    dict
        ``status`` (:data:`MAX_WEIGHT_STATUSES`), ``max_gross_weight_lb`` (None when the
        lightest does not fit), ``bracket_lb`` (``[fits, does not fit]``; None for a side
        that was not found), ``condition`` (the chart row of the weight returned),
        ``next_condition`` (the chart row of the upper bracket), ``flown`` (every weight
        flown, in order: weight, status, required runway, fits), ``takeoffs_flown``.
    """
    from mjroll import executor

    length = float(runway_length_ft)
    if not (math.isfinite(length) and 100.0 <= length <= 50000.0):
        raise ChartError(f"--runway-ft {_num(length)}: allowed 100 to 50000 ft")
    if not (math.isfinite(step_lb) and 1.0 <= step_lb <= 10000.0):
        raise ChartError(f"--step-lb {_num(step_lb)}: allowed 1 to 10000 lb")
    if len({c.chain() for c in spec.conditions}) != 1:
        raise ChartError("max-weight: give one pressure altitude, one temperature and one wind")
    if workers is not None and scheduler is not None:
        raise ChartError("--workers and --scheduler: give one of them, not both")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise ChartError(f"--workers {workers!r}: must be a whole number of at least 1")
    lo_w, hi_w = min(spec.weights_lb), max(spec.weights_lb)
    if hi_w - lo_w < step_lb:
        raise ChartError(f"max-weight: the weights searched ({_num(lo_w)} to {_num(hi_w)} lb) "
                         f"are closer than the step ({_num(step_lb)} lb)")
    base = spec.conditions[0]
    n_workers = workers or executor.default_workers()
    path = str(spec.scenario_path)
    flown: dict = {}      # weight -> SI result
    order: list = []
    costs: list = []
    bar = _Progress(0, progress, label="max-weight")
    bar.enabled = bool(progress) or (progress is None and bar.tty)   # one line per weight
    bar.tty = False
    t0 = time.monotonic()

    def cond(w):
        return dataclasses.replace(base, gross_weight_lb=float(w))

    def warm_for(w):
        if not spec.search.warm_start:
            return None
        ok = [v for v in order if flown[v]["status"] == "ok"]
        if not ok:
            return None
        near = min(ok, key=lambda v: (abs(v - w), v))
        return dict(flown[near], _weight_lb=near)

    def report(w):
        if not bar.enabled:
            return
        r = flown[w]
        rw = "-" if r["required_runway"] is None else f"{r['required_runway'] / FT:.0f} ft"
        line = (f"max-weight: {len(order)} weights flown, {_num(w)} lb: {r['status']} {rw}; "
                f"{sum(flown[v]['takeoffs_flown'] for v in order)} takeoffs flown, elapsed "
                f"{executor._clock(time.monotonic() - t0)}")
        try:
            print(line, file=bar.stream, flush=True)
        except (BrokenPipeError, ValueError):
            bar.enabled = False

    def fly(weights):
        """Fly these weights: several at once, one per worker; one alone spreads its
        speeds over the workers."""
        weights = [w for w in weights if w not in flown]
        if not weights:
            return
        outer = scheduler is not None or (len(weights) > 1 and n_workers > 1)
        jobs = [(path, spec.fixed, cond(w), spec.search, warm_for(w),
                 1 if outer else n_workers, None) for w in weights]
        if outer:
            values = executor.run_jobs(_condition_job, jobs, scheduler=scheduler,
                                       workers=None if scheduler else min(n_workers, len(jobs)),
                                       progress=False)
        else:
            values = [_condition_job(j) for j in jobs]
        for w, v in zip(weights, values):
            cost = v.pop(COST_KEY, None)
            if cost is not None:
                costs.append(cost)
            flown[w] = v
            order.append(w)
            report(w)

    def fits(w):
        r = flown[w]
        return r["status"] == "ok" and r["required_runway"] is not None \
            and r["required_runway"] <= length * FT + 1e-9

    if scheduler is not None:
        fly([hi_w, lo_w])       # the two ends at once, whether or not the first decides
    else:
        fly([hi_w] + ([lo_w] if n_workers > 1 else []))
    notes = []
    if fits(hi_w):
        status, good, bad = "heaviest_fits", hi_w, None
        notes.append(f"the heaviest weight searched ({_num(hi_w)} lb) fits: a heavier "
                     f"aircraft may fit too")
    else:
        fly([lo_w])
        if not fits(lo_w):
            status, good, bad = "lightest_does_not_fit", None, lo_w
            r = flown[lo_w]
            why = (f"needs {r['required_runway'] / FT:.0f} ft" if r["status"] == "ok" else
                   f"is {r['status']}")
            notes.append(f"the lightest weight searched ({_num(lo_w)} lb) {why}")
        else:
            status, good, bad = "ok", lo_w, hi_w
            while bad - good > step_lb + 1e-9:
                n = math.ceil((bad - good) / step_lb - 1e-9)
                mid = round(good + step_lb * (n // 2), 6)
                fly([mid])
                if fits(mid):
                    good = mid
                else:
                    bad = mid
            nb = flown[bad]
            if nb["status"] != "ok":
                notes.append(f"{_num(bad)} lb is {nb['status']}: counted as not fitting")
            weights = sorted(order)
            req = [(w, flown[w]["required_runway"]) for w in weights
                   if flown[w]["status"] == "ok"]
            if any(b[1] < a[1] for a, b in zip(req, req[1:])):
                notes.append("the required runway does not grow with the weight at every weight "
                             "flown: the answer is a weight that fits with a heavier one a step "
                             "above that does not, not necessarily the heaviest")
    bar.close()

    def row(w):
        return None if w is None else condition_for_output(cond(w), flown[w])

    return {"status": status, "max_gross_weight_lb": good,
            "bracket_lb": [good, bad], "step_lb": float(step_lb), "runway_length_ft": length,
            "weight_range_lb": [lo_w, hi_w], "condition": row(good), "next_condition": row(bad),
            "flown": [{"gross_weight_lb": w, "status": flown[w]["status"],
                       "required_runway_ft": _ft(flown[w]["required_runway"]),
                       "fits": fits(w)} for w in order],
            "takeoffs_flown": sum(flown[w]["takeoffs_flown"] for w in order),
            "wall_time_s": time.monotonic() - t0,
            "condition_cpu_time_s": sum(c["cpu_s"] for c in costs), "notes": notes}


# --------------------------------------------------------------------------------------------
# the chart document and its files
# --------------------------------------------------------------------------------------------

FIGURES = {"runway": "chart_runway.png", "speeds": "chart_speeds.png",
           "max_weight": "chart_max_weight.png"}
"""``--out DIR``: the figures (:mod:`mjroll.chart_plots`)."""


def chart_document(spec: ChartSpec, results: list[dict], provenance: dict, *,
                   wall_time: float | None = None, cpu_time: float | None = None,
                   flown: int | None = None) -> dict:
    """What ``mjroll chart --json`` prints (and ``--out DIR`` writes as ``chart.json``).

    ``wall_time`` [s] is this run's; ``cpu_time`` [s] the CPU time of the processes that
    flew its ``flown`` conditions (those not taken from the results file)."""
    import mjroll

    rows = [condition_for_output(r["condition"], r["result"]) for r in results]
    lengths = list(spec.runway_lengths_ft) or default_runway_lengths(rows)
    counts = {s: sum(r["status"] == s for r in rows) for s in STATUSES}
    return {"conditions": rows,
            "max_weight": max_weight_table(rows, lengths),
            "runway_lengths_ft": lengths,
            "status_counts": counts,
            "takeoffs_flown": sum(r["takeoffs_flown"] for r in rows),
            "wall_time_s": None if wall_time is None else _r(wall_time, 1),
            "cpu_time_s": None if cpu_time is None else _r(cpu_time, 1),
            "conditions_flown": flown,
            "mjroll_version": mjroll.__version__,
            "scenario_sha256": provenance.get("scenario_sha256"),
            "chart_fingerprint": fingerprint(provenance, spec.search),
            "inputs": spec.inputs_for_output(),
            "provenance": provenance}


STATUS_TEXT = {
    "ok": "the optimum was found and an engine failure at every point of the takeoff is safe",
    "inconclusive": "the two critical failures are safe at some liftoff speed, but not every "
                    "failure point of the whole grid is: no required runway is given",
    "not_possible": "no liftoff speed searched has a decision point whose critical reject "
                    "stops and whose critical continue climbs out",
    "no_toss": "no airspeed gives a 100 ft/min one-engine climb: no Category A takeoff",
}


def _html(doc: dict, figures: dict) -> str:
    """The self-contained summary page: figures embedded (base64), table, inputs."""
    import base64
    import html

    def esc(x):
        return html.escape("" if x is None else str(x))

    def num(v, nd=0):
        if v is None:
            return "&ndash;"
        return f"{v:,.{nd}f}" if isinstance(v, (int, float)) else esc(v)

    cols = [("gross_weight_lb", "Gross weight [lb]", 0),
            ("pressure_altitude_ft", "Pressure altitude [ft]", 0), ("oat_c", "OAT [&deg;C]", 1),
            ("density_altitude_ft", "Density altitude [ft]", 0), ("wind_kt", "Headwind [kt]", 0),
            ("toss_kt", "TOSS [kt]", 1), ("v_min_kt", "V<sub>MIN</sub> [kt]", 1),
            ("v_y_kt", "V<sub>Y</sub> [kt]", 1),
            ("oei_torque_available_pct", "OEI torque avail. [%]", 1),
            ("optimal_liftoff_speed_kt", "V<sub>LO</sub> [kt]", 1),
            ("optimal_cdp_height_ft", "CDP [ft]", 0), ("rto_distance_ft", "RTO [ft]", 0),
            ("cto_distance_ft", "CTO [ft]", 0), ("required_runway_ft", "Required runway [ft]", 0),
            ("critical_case", "Critical", None), ("status", "Status", None),
            ("lowest_cto_liftoff_speed_kt", "Lowest-CTO V<sub>LO</sub> [kt]", 1),
            ("lowest_cto_cdp_height_ft", "Lowest-CTO CDP [ft]", 0),
            ("lowest_cto_distance_ft", "Lowest CTO [ft]", 0)]
    head = "".join(f"<th>{t}</th>" for _, t, _ in cols)
    body = []
    for c in doc["conditions"]:
        cells = "".join(f"<td>{num(c.get(k), nd) if nd is not None else esc(c.get(k))}</td>"
                        for k, _, nd in cols)
        body.append(f'<tr class="{esc(c["status"])}">{cells}</tr>')
    mw = []
    for m in doc["max_weight"]:
        mw.append(f"<tr><td>{num(m['runway_length_ft'])}</td>"
                  f"<td>{num(m['pressure_altitude_ft'])}</td><td>{num(m['oat_c'], 1)}</td>"
                  f"<td>{num(m['density_altitude_ft'])}</td>"
                  f"<td>{num(m['max_gross_weight_lb'])}</td><td>{esc(m['basis'])}</td>"
                  f"<td>{esc(m['note'])}</td></tr>")
    notes = []
    for c in doc["conditions"]:
        for n in c.get("notes") or ():
            notes.append(f"<li>{num(c['gross_weight_lb'])} lb, {num(c['pressure_altitude_ft'])} "
                         f"ft, OAT {num(c['oat_c'], 1)} &deg;C: {esc(n)}</li>")
    imgs = []
    for key, title in (("runway", "Required runway"), ("speeds", "Liftoff speed and CDP"),
                       ("max_weight", "Maximum takeoff weight")):
        p = figures.get(key)
        if p is not None and Path(p).is_file():
            data = base64.b64encode(Path(p).read_bytes()).decode("ascii")
            imgs.append(f'<figure><img alt="{esc(title)}" src="data:image/png;base64,{data}">'
                        f"<figcaption>{esc(title)}</figcaption></figure>")
    statuses = "".join(f"<li><b>{esc(k)}</b> ({doc['status_counts'].get(k, 0)}): "
                       f"{esc(v)}</li>" for k, v in STATUS_TEXT.items())
    inputs = esc(json.dumps(doc["inputs"], indent=2))
    prov = doc["provenance"]
    timing = ""
    if doc.get("wall_time_s") is not None:
        timing = (f", {num(doc['wall_time_s'])} s wall"
                  + (f", {num(doc['cpu_time_s'])} s CPU" if doc.get("cpu_time_s") else ""))
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>mjroll chart: {esc(doc['inputs']['description'] or doc['inputs']['spec'])}</title>
<style>
body {{ font-family: sans-serif; margin: 1.5em; color: #222; }}
table {{ border-collapse: collapse; font-size: 0.85em; margin: 0.5em 0 1.5em; }}
th, td {{ border: 1px solid #bbb; padding: 0.2em 0.45em; text-align: right; }}
th {{ background: #eee; }}
tr.inconclusive td {{ background: #fff3cd; }} tr.not_possible td, tr.no_toss td {{ background: #f8d7da; }}
figure {{ display: inline-block; margin: 0.5em; }} img {{ max-width: 100%; width: 640px; }}
pre {{ background: #f6f6f6; padding: 0.6em; font-size: 0.85em; }}
</style></head><body>
<h1>mjroll chart</h1>
<p>{esc(doc['inputs']['description'])}</p>
<p>mjroll {esc(doc['mjroll_version'])}; scenario <code>{esc(prov.get('scenario_file'))}</code>
(SHA-256 <code>{esc(doc['scenario_sha256'])}</code>); chart fingerprint
<code>{esc(doc['chart_fingerprint'])}</code>; {len(doc['conditions'])} conditions,
{num(doc['takeoffs_flown'])} takeoffs flown{timing}.</p>
{''.join(imgs)}
<h2>Conditions</h2>
<p>Each row: the liftoff speed V<sub>LO</sub> and decision point (CDP) with the shortest
required runway (the longer of the longest rejected and the longest continued takeoff over an
engine failure at every point, FAR 29.53-29.62), and the lowest continued-takeoff distance.</p>
<table><tr>{head}</tr>
{chr(10).join(body)}
</table>
<h3>Status</h3><ul>{statuses}</ul>
<h2>Maximum takeoff weight</h2>
<p>The heaviest weight whose required runway fits each runway length, interpolated linearly
between neighbouring flown weights that are both <b>ok</b>; a weight marked
<i>at_least</i> is a flown weight that fits, with no ok heavier weight to interpolate to.</p>
<table><tr><th>Runway [ft]</th><th>Pressure altitude [ft]</th><th>OAT [&deg;C]</th>
<th>Density altitude [ft]</th><th>Max weight [lb]</th><th>Basis</th><th>Note</th></tr>
{chr(10).join(mw)}
</table>
<h2>Notes</h2><ul>{''.join(notes) or '<li>none</li>'}</ul>
<h2>Inputs</h2><pre>{inputs}</pre>
</body></html>
"""


def write_outputs(out_dir, doc: dict) -> dict:
    """Write ``chart.json``, ``chart.csv``, the figures and ``chart.html`` into ``out_dir``
    (atomically, each); returns the paths by name."""
    from mjroll import chart_plots, outputs

    out_dir = Path(out_dir)
    paths = {"json": out_dir / JSON_FILE, "csv": out_dir / CSV_FILE,
             "jsonl": out_dir / JSONL_FILE, "html": out_dir / HTML_FILE}
    outputs.atomic_write_text(paths["json"], json.dumps(doc, indent=2, allow_nan=False) + "\n")
    outputs.atomic_write_text(paths["csv"], csv_text(doc["conditions"]))
    figures = {k: out_dir / name for k, name in FIGURES.items()}
    chart_plots.plot_required_runway(doc, figures["runway"])
    chart_plots.plot_speeds(doc, figures["speeds"])
    chart_plots.plot_max_weight(doc, figures["max_weight"])
    paths.update(figures)
    outputs.atomic_write_text(paths["html"], _html(doc, figures))
    return paths


def _table(rows: list[dict], file=None) -> None:
    file = file or sys.stdout

    def f(v, spec):
        width = int(spec.split(".")[0]) if spec[0].isdigit() else 0
        return "-".rjust(width) if v is None else format(v, spec)

    print(f"  {'W [lb]':>7} {'Hp [ft]':>7} {'OAT [C]':>7} {'TOSS':>5} {'V_LO':>5} "
          f"{'CDP [ft]':>8} {'RTO [ft]':>8} {'CTO [ft]':>8} {'runway [ft]':>11} {'crit':>4}  "
          f"status", file=file)
    for c in rows:
        print(f"  {f(c['gross_weight_lb'], '7.0f')} {f(c['pressure_altitude_ft'], '7.0f')} "
              f"{f(c['oat_c'], '7.1f')} {f(c['toss_kt'], '5.1f')} "
              f"{f(c['optimal_liftoff_speed_kt'], '5.1f')} {f(c['optimal_cdp_height_ft'], '8.0f')} "
              f"{f(c['rto_distance_ft'], '8.0f')} {f(c['cto_distance_ft'], '8.0f')} "
              f"{f(c['required_runway_ft'], '11.0f')} {c['critical_case'] or '-':>4}  "
              f"{c['status']}", file=file)


# --------------------------------------------------------------------------------------------
# command line
# --------------------------------------------------------------------------------------------


def _add_run_options(p):
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key for every condition (repeatable), or a search "
                        "setting: search.liftoff_speeds_kt=[40,45,50], search.lowest_cto=false, ...")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--workers", type=int, metavar="N",
                   help="worker processes (default: all cores; 1 runs in-process)")
    p.add_argument("--scheduler", metavar="ADDR",
                   help="a Dask scheduler address instead of --workers "
                        "(pip install 'mjroll[cluster]')")
    p.add_argument("--progress", action="store_true",
                   help="show the progress line on stderr even when it is not a terminal")
    p.add_argument("--quiet", action="store_true", help="no progress line")


def register(subparsers) -> argparse.ArgumentParser:
    """Add ``mjroll chart`` to ``parser.add_subparsers()``; returns its sub-parser."""
    p = subparsers.add_parser(
        "chart", help="flight-manual chart: required runway, V_LO and CDP over weight, "
                      "altitude, temperature and wind",
        description="For every condition (gross weight x pressure altitude x temperature x "
                    "wind) of a Category A scenario: TOSS, V_MIN, V_Y, the ratings, the liftoff "
                    "speed and CDP with the shortest required runway (engine failure at every "
                    "point), the RTO, CTO and required runway there, the lowest-CTO optimum and "
                    "a status. Lists are A,B,C or START:STOP:STEP.")
    p.add_argument("spec", nargs="?", metavar="SPEC.yaml",
                   help="chart spec (see mjroll.chart.load_spec); without it the axes come "
                        "from the options and the category_a scenario")
    p.add_argument("--weights-lb", metavar="LIST", help="gross weights [lb]")
    p.add_argument("--altitudes-ft", metavar="LIST", help="pressure altitudes [ft]")
    p.add_argument("--oat-c", metavar="LIST|isa", help="outside air temperatures [degC], or isa")
    p.add_argument("--isa-deviation-c", metavar="LIST", help="ISA deviations [degC]")
    p.add_argument("--wind-kt", metavar="LIST", help="headwind components [kt] (negative: tail)")
    p.add_argument("--runway-lengths-ft", metavar="LIST",
                   help="runway lengths [ft] of the maximum-weight chart")
    p.add_argument("--out", metavar="DIR",
                   help=f"write DIR/{JSONL_FILE} (each condition as it finishes), "
                        f"DIR/{CSV_FILE}, DIR/{JSON_FILE}, the figures and DIR/{HTML_FILE}")
    p.add_argument("--resume", action="store_true",
                   help=f"continue an interrupted chart: skip the conditions in DIR/{JSONL_FILE}")
    _add_run_options(p)
    p.set_defaults(func=command)
    return p


def _cli_axes(args) -> dict:
    cli = {}
    for key, option, allow_isa in (("weights_lb", "--weights-lb", False),
                                   ("altitudes_ft", "--altitudes-ft", False),
                                   ("oat_c", "--oat-c", True),
                                   ("isa_deviation_c", "--isa-deviation-c", False),
                                   ("wind_kt", "--wind-kt", False),
                                   ("runway_lengths_ft", "--runway-lengths-ft", False)):
        text = getattr(args, key, None)
        if text is not None:
            cli[key] = parse_list(option, text, allow_isa=allow_isa)
    return cli


def _progress_flag(args):
    if args.quiet or (args.json and not args.progress):
        return False
    return True if args.progress else None


def _errors():
    from mjroll import config, executor, outputs

    return (ChartError, config.ScenarioError, outputs.OutputError, executor.ResultsFileError,
            executor.ExecutorError)


def command(args) -> int:
    """Run ``mjroll chart`` (0 done, whatever the statuses; 2 bad input or output; 1 a worker
    died). Ctrl-C keeps the finished conditions in the JSONL file (status 130)."""
    from mjroll import config, executor, outputs

    debug = getattr(args, "debug", False)
    out_dir = None
    try:
        raw = load_spec(args.spec) if args.spec else None
        spec = build_spec(raw, cli=_cli_axes(args), set_items=args.set or ())
        if args.resume and not args.out:
            raise ChartError("--resume needs --out DIR (the folder of the chart to resume)")
        if args.workers is not None and args.scheduler is not None:
            raise ChartError("--workers and --scheduler: give one of them, not both")
        if args.out:
            out_dir = outputs.prepare_dir(args.out)
            if (out_dir / JSONL_FILE).exists() and not args.resume:
                raise ChartError(f"{out_dir / JSONL_FILE}: exists; use --resume to continue "
                                 f"that chart, or another --out")
        prov = outputs.provenance(None, overrides=spec.fixed, scenario_file=spec.scenario_path)
        t0, costs = time.perf_counter(), []
        try:
            results = run_chart(spec, workers=args.workers, scheduler=args.scheduler,
                                out_dir=out_dir, resume=args.resume,
                                progress=_progress_flag(args), provenance=prov, cost=costs)
        except KeyboardInterrupt:
            if out_dir is not None:
                print(f"mjroll chart: interrupted; the finished conditions are in "
                      f"{out_dir / JSONL_FILE}: rerun with --resume", file=sys.stderr)
            raise
        doc = chart_document(spec, results, prov, wall_time=time.perf_counter() - t0,
                             cpu_time=sum(c["cpu_s"] for c in costs) if costs else None,
                             flown=len(costs))
        paths = write_outputs(out_dir, doc) if out_dir is not None else None
    except (*_errors(), executor.WorkerError) as err:
        hint = "; the finished conditions are kept: rerun with --resume" if out_dir else ""
        return executor.command_error(err, debug=debug, hint=hint)
    if args.json:
        sys.stdout.write(json.dumps(doc, allow_nan=False) + "\n")
        return 0
    print(f"mjroll chart: {spec.source} ({spec.scenario_path.name}, "
          f"{len(doc['conditions'])} conditions, {doc['takeoffs_flown']} takeoffs flown, "
          f"{doc['wall_time_s']:.0f} s wall)")
    _table(doc["conditions"])
    for m in doc["max_weight"]:
        w = "-" if m["max_gross_weight_lb"] is None else f"{m['max_gross_weight_lb']:.0f} lb"
        print(f"  max weight for {m['runway_length_ft']:.0f} ft at "
              f"{m['pressure_altitude_ft']:.0f} ft, OAT {m['oat_c']:.1f} C: {w} ({m['basis']})")
    if paths:
        print(f"  wrote {', '.join(str(p) for p in paths.values())}")
    return 0


def register_max_weight(subparsers) -> argparse.ArgumentParser:
    """Add ``mjroll max-weight`` to ``parser.add_subparsers()``; returns its sub-parser."""
    p = subparsers.add_parser(
        "max-weight", help="the heaviest gross weight whose required runway fits a runway",
        description="Bisection on the gross weight between the vehicle's limits (or "
                    "--min-weight-lb/--max-weight-lb) to --step-lb: the heaviest weight whose "
                    "required runway (status ok, engine failure at every point) fits the "
                    "runway, with its liftoff speed, CDP, RTO and CTO.")
    p.add_argument("scenario", nargs="?", metavar="SCENARIO",
                   help="category_a_takeoff scenario file or built-in name (default: category_a)")
    p.add_argument("--runway-ft", type=float, required=True, metavar="L", help="runway length [ft]")
    p.add_argument("--altitude-ft", type=float, default=None, metavar="H",
                   help="pressure altitude [ft] (default: the scenario's)")
    p.add_argument("--oat-c", default=None, metavar="T|isa",
                   help="outside air temperature [degC], or isa (default: the scenario's)")
    p.add_argument("--isa-deviation-c", type=float, default=None, metavar="D",
                   help="ISA deviation [degC] instead of --oat-c")
    p.add_argument("--wind-kt", type=float, default=None, metavar="W",
                   help="headwind component [kt] (negative: tailwind; default: the scenario's)")
    p.add_argument("--step-lb", type=float, default=DEFAULT_STEP_LB, metavar="S",
                   help=f"bracket step [lb] (default {DEFAULT_STEP_LB:g})")
    p.add_argument("--min-weight-lb", type=float, default=None, metavar="W",
                   help="lightest weight searched [lb] (default: the vehicle's limit)")
    p.add_argument("--max-weight-lb", type=float, default=None, metavar="W",
                   help="heaviest weight searched [lb] (default: the vehicle's limit)")
    _add_run_options(p)
    p.set_defaults(func=max_weight_command)
    return p


def max_weight_spec(args) -> ChartSpec:
    """The one-chain chart spec of ``mjroll max-weight`` (weights: the two ends searched)."""
    raw = {"scenario": args.scenario or "category_a"}
    cli = {}
    if args.altitude_ft is not None:
        cli["altitudes_ft"] = [args.altitude_ft]
    if args.oat_c is not None and args.isa_deviation_c is not None:
        raise ChartError("--oat-c and --isa-deviation-c: give one of them, not both")
    if args.oat_c is not None:
        t = parse_list("--oat-c", args.oat_c, allow_isa=True)
        if t != ("isa",) and len(t) != 1:
            raise ChartError(f"--oat-c {args.oat_c!r}: give one temperature (or isa)")
        cli["oat_c"] = t
    if args.isa_deviation_c is not None:
        cli["isa_deviation_c"] = [args.isa_deviation_c]
    if args.wind_kt is not None:
        cli["wind_kt"] = [args.wind_kt]
    # the scenario and --set first (they name the vehicle, hence its weight limits)
    base = build_spec(raw, cli=cli, set_items=args.set or ())
    lo, hi = weight_limits_lb(base.scenario_path, base.fixed)
    if args.min_weight_lb is not None:
        lo = args.min_weight_lb
    if args.max_weight_lb is not None:
        hi = args.max_weight_lb
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise ChartError(f"--min-weight-lb {_num(lo)}, --max-weight-lb {_num(hi)}: need "
                         f"min < max")
    cli["weights_lb"] = [lo, hi]
    return build_spec(raw, cli=cli, set_items=args.set or ())


def max_weight_command(args) -> int:
    """Run ``mjroll max-weight`` (0 done, whatever the status; 2 bad input; 1 a worker died)."""
    import mjroll
    from mjroll import config, executor, outputs

    debug = getattr(args, "debug", False)
    try:
        spec = max_weight_spec(args)
        prov = outputs.provenance(None, overrides=spec.fixed, scenario_file=spec.scenario_path)
        res = max_weight(spec, args.runway_ft, step_lb=args.step_lb, workers=args.workers,
                         scheduler=args.scheduler, progress=_progress_flag(args))
    except (*_errors(), executor.WorkerError) as err:
        return executor.command_error(err, debug=debug)
    c = res["condition"] or res["next_condition"]
    top = {k: (res["condition"] or {}).get(k) for k in (
        "optimal_liftoff_speed_kt", "optimal_cdp_height_ft", "rto_distance_ft",
        "cto_distance_ft", "required_runway_ft", "critical_case")}
    doc = {"status": res["status"], "max_gross_weight_lb": res["max_gross_weight_lb"], **top,
           "runway_length_ft": res["runway_length_ft"], "bracket_lb": res["bracket_lb"],
           "step_lb": res["step_lb"], "weight_range_lb": res["weight_range_lb"],
           "pressure_altitude_ft": c["pressure_altitude_ft"], "oat_c": c["oat_c"],
           "isa_deviation_c": c["isa_deviation_c"],
           "density_altitude_ft": c["density_altitude_ft"], "wind_kt": c["wind_kt"],
           "condition": res["condition"], "next_condition": res["next_condition"],
           "flown": res["flown"], "takeoffs_flown": res["takeoffs_flown"],
           "wall_time_s": _r(res["wall_time_s"], 1),
           "cpu_time_s": _r(res["condition_cpu_time_s"], 1),
           "notes": res["notes"], "search": spec.search.for_output(),
           "mjroll_version": mjroll.__version__, "provenance": prov}
    doc = outputs.json_safe(doc)
    if args.json:
        sys.stdout.write(json.dumps(doc, allow_nan=False) + "\n")
        return 0

    def f(v, spec_):
        return "-" if v is None else format(v, spec_)

    print(f"mjroll max-weight: runway {res['runway_length_ft']:.0f} ft, "
          f"{c['pressure_altitude_ft']:.0f} ft, OAT {c['oat_c']:.1f} C "
          f"(density altitude {c['density_altitude_ft']:.0f} ft), wind {c['wind_kt']:g} kt")
    print(f"  status {res['status']}: max gross weight {f(res['max_gross_weight_lb'], '.0f')} lb"
          f" (bracket {f(res['bracket_lb'][0], '.0f')} - {f(res['bracket_lb'][1], '.0f')} lb, "
          f"step {res['step_lb']:g} lb)")
    if res["condition"]:
        r = res["condition"]
        print(f"  V_LO {f(r['optimal_liftoff_speed_kt'], '.1f')} kt, CDP "
              f"{f(r['optimal_cdp_height_ft'], '.0f')} ft, RTO {f(r['rto_distance_ft'], '.0f')} "
              f"ft, CTO {f(r['cto_distance_ft'], '.0f')} ft, required runway "
              f"{f(r['required_runway_ft'], '.0f')} ft ({r['critical_case']}-critical)")
    for w in res["flown"]:
        print(f"    {w['gross_weight_lb']:8.0f} lb  {w['status']:<13} "
              f"{f(w['required_runway_ft'], '6.0f')} ft  {'fits' if w['fits'] else 'does not fit'}")
    for n in res["notes"]:
        print(f"  note: {n}")
    print(f"  ({res['takeoffs_flown']} takeoffs flown, {res['wall_time_s']:.0f} s wall)")
    return 0
