"""Parameter sweeps: run one scenario over a grid of overrides, on all cores or a Dask cluster.

Spec format
-----------
A sweep spec is a YAML mapping::

    description: CTO over liftoff speed and CDP height      # optional free text
    scenario: paper_fig5             # built-in name, or a path relative to this file
    grid:                            # required: key -> values (Cartesian product)
      procedure.liftoff_speed_kt: [40, 45, 50]              # a list of values
      procedure.cdp_height_ft: {start: 40, stop: 140, step: 20}   # an inclusive range
    fixed:                           # optional: overrides applied to every point
      stop.max_time_s: 150
    results: fig5_grid.jsonl         # optional; default <spec stem>_results.jsonl,
                                     # relative to this file

Keys are scenario keys exactly as ``mjroll run --set`` takes them (``section.key`` with the
unit suffix, e.g. ``vehicle.gross_weight_lb``, ``environment.oat_c``, ``pilot.gain_scale``);
values are YAML scalars. A range ``{start, stop, step}`` counts from ``start`` in steps of
``step`` (non-zero, pointing from ``start`` to ``stop``) and includes ``stop`` when it falls on
a step; it is computed in decimal, so ``{start: 0.1, stop: 0.3, step: 0.1}`` gives exactly
``0.1, 0.2, 0.3``. A key may appear in ``grid`` or ``fixed``, not both.

Points and ids
--------------
The grid is the Cartesian product of the grid values in the order the keys are written, the
last key varying fastest. Each point's overrides are the ``fixed`` items followed by its grid
values; its id is :func:`point_id` of them, the first 12 hex digits of a SHA-256 of the
overrides sorted by key, so ids do not depend on the order of keys, on the grid's other
values or on where the files are.

The whole spec, and every point's scenario (built with :func:`mjroll.config.load_scenario`),
is validated before anything runs; every problem is a :class:`SweepError` whose message is
one line naming the spec file, the key and the value.

Results
-------
Each finished point is appended at once, as one JSON line, to the results file and flushed::

    {"id": "3f1c0a9b2d4e", "overrides": {"procedure.liftoff_speed_kt": 40, ...},
     "summary": {"outcome": "success", "reason": "...", "distance_ft": ..., ...}}

``summary`` is :func:`mjroll.sim.summary_for_output` without the wall-clock figures
(:data:`WALL_CLOCK_KEYS`), so a results file depends only on the spec and the code: a sweep
run on one core, on a process pool or on a cluster, interrupted and resumed or not, writes
the same lines (in completion order). A point whose run raised is recorded with
``"summary": {"outcome": "error", "reason": "TYPE: message"}``. An existing results file is
an error unless the sweep is resumed, which skips the points already in it.
"""

from __future__ import annotations

import argparse
import decimal
import difflib
import hashlib
import itertools
import json
import math
import os
import re
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import yaml

from mjroll import config

__all__ = [
    "MAX_POINTS",
    "SweepError",
    "SweepPoint",
    "SweepSpec",
    "WALL_CLOCK_KEYS",
    "command",
    "expand_grid",
    "grid_values",
    "load_sweep",
    "point_id",
    "read_results",
    "register",
    "run_point",
    "run_sweep",
]

SPEC_KEYS = ("description", "scenario", "grid", "fixed", "results")
RANGE_KEYS = ("start", "stop", "step")
MAX_POINTS = 100_000
"""Largest number of points a sweep may have (a guard against a mistyped step)."""

WALL_CLOCK_KEYS = ("wall_time_s", "real_time_factor")
"""Summary keys that measure the computer, not the flight; left out of sweep results."""

CLUSTER_HINT = "pip install 'mjroll[cluster]'"

_NO_VALUE = object()  # "no value given" in SweepError

_KEY_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)?$")


# --------------------------------------------------------------------------------------------
# Errors
# --------------------------------------------------------------------------------------------


class SweepError(ValueError):
    """A sweep spec, one of its points, or its results file is unusable.

    ``str(err)`` is one line, ``FILE: [SECTION: ]KEY = VALUE: WHAT IS ALLOWED`` (or a shorter
    form without key or value when there is none).

    Attributes
    ----------
    file : str
        The sweep spec (or results file) the problem is in.
    key : str or None
        The offending key, e.g. ``'grid: procedure.liftoff_speed_kt'``.
    value : Any
        The offending value (None when there is none).
    """

    def __init__(self, file, key=None, allowed="", value=_NO_VALUE):
        self.file = str(file)
        self.key = key
        self.value = None if value is _NO_VALUE else value
        text = config._one_line(self.file)
        if key is not None:
            text += ": " + config._one_line(key)
            if value is not _NO_VALUE:
                text += " = " + config._one_line(config._show(value))
        text += ": " + config._one_line(allowed)
        super().__init__(text)


# --------------------------------------------------------------------------------------------
# The spec
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SweepPoint:
    """One point of a sweep.

    Attributes
    ----------
    index : int
        Position in grid order (0-based).
    id : str
        :func:`point_id` of ``overrides``.
    overrides : dict
        Key -> value: the spec's ``fixed`` items, then this point's grid values.
    """

    index: int
    id: str
    overrides: dict

    def override_strings(self) -> list[str]:
        """The overrides as ``--set`` items (``"section.key=VALUE"``)."""
        return _override_strings(self.overrides)


@dataclass(frozen=True)
class SweepSpec:
    """A validated sweep spec.

    Attributes
    ----------
    path : Path
        The spec file.
    description : str
        Its free-text description.
    scenario : str
        The ``scenario`` entry as written.
    scenario_path : Path
        The scenario file it names (absolute).
    grid : dict of str -> tuple
        Key -> the expanded values, in spec order.
    fixed : dict
        Overrides applied to every point.
    results_path : Path
        Where the results are written.
    points : tuple of SweepPoint
        Every point, in grid order.
    """

    path: Path
    description: str
    scenario: str
    scenario_path: Path
    grid: dict
    fixed: dict
    results_path: Path
    points: tuple


def point_id(overrides: Mapping[str, Any]) -> str:
    """The stable id of a point: 12 hex digits of SHA-256 of its overrides sorted by key.

    Parameters
    ----------
    overrides : mapping of str -> scalar
        The point's overrides (JSON-ready values).

    Returns
    -------
    str
        The same for the same key/value pairs in any order; ``40`` and ``40.0`` differ.
    """
    canonical = json.dumps(sorted(overrides.items()), separators=(",", ":"), allow_nan=True)
    return hashlib.sha256(canonical.encode("utf-8")).hexdigest()[:12]


def expand_grid(grid: Mapping[str, Sequence[Any]]) -> list[dict]:
    """The Cartesian product of a grid, in order: keys as given, the last varying fastest.

    Parameters
    ----------
    grid : mapping of str -> sequence
        Key -> its values (already expanded, see :func:`grid_values`).

    Returns
    -------
    list of dict
        One ``{key: value}`` mapping per point.
    """
    keys = list(grid)
    return [dict(zip(keys, combo)) for combo in itertools.product(*(grid[k] for k in keys))]


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _is_scalar(value) -> bool:
    return value is None or isinstance(value, (str, bool, int, float))


def grid_values(value: Any, *, file="<spec>", key: str = "grid") -> tuple:
    """Expand one grid entry: a list of scalars, or a range ``{start, stop, step}``.

    Parameters
    ----------
    value : list or mapping
        The entry as written in the spec.
    file, key : str
        Used in error messages.

    Returns
    -------
    tuple
        The values. A range gives ints when ``start`` and ``step`` are ints, else floats
        computed in decimal (``start + i * step``); ``stop`` is included when it falls on a
        step.

    Raises
    ------
    SweepError
        For anything else, an empty list, a repeated value, a zero or backward step, or more
        than :data:`MAX_POINTS` values.
    """
    if isinstance(value, Mapping):
        keys = list(value)
        unknown = [k for k in keys if k not in RANGE_KEYS]
        if unknown:
            raise SweepError(file, key, f"unknown range key {config._show(unknown[0])}; a range is "
                             "{start: A, stop: B, step: C}", value)
        missing = [k for k in RANGE_KEYS if k not in value]
        if missing:
            raise SweepError(file, key, f"range misses {', '.join(missing)}; a range is "
                             "{start: A, stop: B, step: C}", value)
        for k in RANGE_KEYS:
            v = value[k]
            if not _is_number(v) or not math.isfinite(v):
                raise SweepError(file, f"{key}.{k}", "must be a finite number", v)
        start, stop, step = (decimal.Decimal(repr(value[k])) for k in RANGE_KEYS)
        if step == 0:
            raise SweepError(file, f"{key}.step", "must not be 0", value["step"])
        span = (stop - start) / step
        if span < 0:
            raise SweepError(file, f"{key}.step", f"must point from start ({value['start']}) to "
                             f"stop ({value['stop']})", value["step"])
        count = int(span.to_integral_value(rounding=decimal.ROUND_FLOOR)) + 1
        if count > MAX_POINTS:
            raise SweepError(file, key, f"range has {count} values; at most {MAX_POINTS}", value)
        as_int = all(isinstance(value[k], int) for k in ("start", "step"))
        values = [start + i * step for i in range(count)]
        return tuple(int(v) if as_int else float(v) for v in values)
    if isinstance(value, (list, tuple)):
        if not value:
            raise SweepError(file, key, "empty list; give at least one value", value)
        seen = []
        for v in value:
            if not _is_scalar(v):
                raise SweepError(file, key, "values must be scalars (numbers, text, true/false, "
                                 f"null), not {type(v).__name__}", v)
            if any(_same_value(v, s) for s in seen):
                raise SweepError(file, key, "value repeated", v)
            seen.append(v)
        return tuple(value)
    hint = "; put a single value under fixed:" if _is_scalar(value) else ""
    raise SweepError(file, key, "must be a list of values or a range {start: A, stop: B, step: C}"
                     + hint, value)


def _same_value(a: Any, b: Any) -> bool:
    """Equal as scenario values: 40 and 40.0 are the same, true and 1 are not."""
    if _is_number(a) and _is_number(b):
        return a == b
    return type(a) is type(b) and a == b


def _yaml_scalar(value: Any) -> str:
    """A scalar written so that the scenario loader reads back the same value."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    return json.dumps(str(value))  # a double-quoted YAML string


def _override_strings(overrides: Mapping[str, Any]) -> list[str]:
    return [f"{k}={_yaml_scalar(v)}" for k, v in overrides.items()]


def _resolve_scenario(entry: Any, spec_path: Path) -> Path:
    if not isinstance(entry, str) or not entry.strip():
        raise SweepError(spec_path, "scenario", "must be a built-in scenario name or a path to a "
                         "scenario file (relative to the spec)",
                         entry if entry is not None else _NO_VALUE)
    p = Path(entry)
    relative = p if p.is_absolute() else spec_path.parent / p
    if p.suffix in (".yaml", ".yml") or "/" in entry or os.sep in entry or relative.exists():
        if not relative.is_file():
            raise SweepError(spec_path, "scenario", f"no such scenario file ({relative})", entry)
        return relative.resolve()
    try:
        return config.builtin_scenario_path(entry).resolve()
    except config.ScenarioError as err:
        raise SweepError(spec_path, "scenario", err.allowed, entry) from None


def _read_spec(path: Path) -> dict:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SweepError(path, None, "cannot read sweep spec: No such file or directory") from None
    except (OSError, UnicodeDecodeError) as exc:
        reason = getattr(exc, "strerror", None) or str(exc)
        raise SweepError(path, None, f"cannot read sweep spec: {reason}") from None
    if not text.strip():
        raise SweepError(path, None, "sweep spec is empty; expected a mapping with the keys "
                         + ", ".join(SPEC_KEYS))
    try:
        data = config._yaml_load(text)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        problem = exc.problem or exc.context or "syntax error"
        raise SweepError(path, None, f"not valid YAML: {where}{problem}") from None
    except Exception as exc:  # other YAML errors, deep nesting, huge literals
        first = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
        raise SweepError(path, None, f"not valid YAML: {first}") from None
    if not isinstance(data, dict):
        raise SweepError(path, None, f"the top level must be a mapping with the keys "
                         f"{', '.join(SPEC_KEYS)}, not {config._type_name(data)}")
    for key in data:
        if key not in SPEC_KEYS:
            close = difflib.get_close_matches(str(key), SPEC_KEYS, n=1)
            hint = f"did you mean '{close[0]}'?" if close else f"allowed: {', '.join(SPEC_KEYS)}"
            raise SweepError(path, config._key_text(key), f"unknown key; {hint}")
    return data


def _check_overrides_mapping(path: Path, section: str, raw: Any, required: bool) -> dict:
    if raw is None and not required:
        return {}
    if not isinstance(raw, dict) or (required and not raw):
        what = "a non-empty mapping" if required else "a mapping"
        raise SweepError(path, section, f"must be {what} of scenario keys (section.key_unit) to "
                         f"values, e.g. procedure.liftoff_speed_kt: [40, 45]",
                         raw if raw is not None else _NO_VALUE)
    for key in raw:
        if not isinstance(key, str) or not _KEY_RE.match(key):
            raise SweepError(path, f"{section}: {config._key_text(key)}", "keys are scenario "
                             "keys as for --set: section.key with its unit suffix, e.g. "
                             "vehicle.gross_weight_lb")
    return raw


def _point_error(path: Path, point: SweepPoint, fixed: Mapping, err: config.ScenarioError,
                 scenario_entry: str) -> SweepError:
    """Turn a scenario error for one point into a sweep error naming the key and value."""
    key = err.key
    if key is not None and err.origin == "--set":
        match = key if key in point.overrides else key.split(".")[0]
        if match in point.overrides:
            section = "fixed" if match in fixed else "grid"
            return SweepError(path, f"{section}: {match}", f"{err.allowed} (scenario "
                              f"{scenario_entry})", point.overrides[match])
    shown = ", ".join(f"{k}={_yaml_scalar(v)}" for k, v in point.overrides.items())
    return SweepError(path, None, f"grid point {point.id} ({shown}): {err}")


def load_sweep(spec_path, *, validate: bool = True) -> SweepSpec:
    """Read a sweep spec and check it, and every point's scenario, completely.

    Parameters
    ----------
    spec_path : str or os.PathLike
        The YAML spec (see the module docstring).
    validate : bool
        Build every point's scenario with :func:`mjroll.config.load_scenario` (default). With
        False only the spec itself is checked.

    Returns
    -------
    SweepSpec

    Raises
    ------
    SweepError
        One line naming the spec file, the key and the value.
    """
    path = Path(spec_path)
    data = _read_spec(path)
    description = data.get("description", "")
    if description is None:
        description = ""
    if not isinstance(description, str):
        raise SweepError(path, "description", "must be text", description)
    if "scenario" not in data:
        raise SweepError(path, "scenario", "required key missing; write e.g. scenario: paper_fig5")
    scenario_entry = data["scenario"]
    scenario_path = _resolve_scenario(scenario_entry, path)
    if "grid" not in data:
        raise SweepError(path, "grid", "required key missing; write e.g. grid: "
                         "{procedure.liftoff_speed_kt: [40, 45, 50]}")
    raw_grid = _check_overrides_mapping(path, "grid", data["grid"], required=True)
    fixed = dict(_check_overrides_mapping(path, "fixed", data.get("fixed"), required=False))
    for key, value in fixed.items():
        if not _is_scalar(value):
            raise SweepError(path, f"fixed: {key}", "must be a single value (numbers, text, "
                             "true/false, null); put lists under grid:", value)
    given = [("fixed", k) for k in fixed] + [("grid", k) for k in raw_grid]
    for i, (where, key) in enumerate(given):
        if "." not in key:
            continue
        section, leaf = key.split(".")
        same = config._same_quantity_keys(section, leaf) - {leaf}
        for other_where, other in given[:i]:
            if other != key and other.startswith(section + ".") and other.split(".")[1] in same:
                raise SweepError(path, f"{where}: {key}", f"sets the same quantity as {other} "
                                 f"(under {other_where}); give only one of them")
    grid = {}
    count = 1
    for key, value in raw_grid.items():
        if key in fixed:
            raise SweepError(path, f"grid: {key}", "also given under fixed; give it in one place")
        grid[key] = grid_values(value, file=path, key=f"grid: {key}")
        count *= len(grid[key])
        if count > MAX_POINTS:
            raise SweepError(path, "grid", f"more than {MAX_POINTS} points; make it coarser")
    results = data.get("results")
    if results is None:
        results_path = path.parent / f"{path.stem}_results.jsonl"
    elif isinstance(results, str) and results.strip():
        results_path = Path(results) if Path(results).is_absolute() else path.parent / results
    else:
        raise SweepError(path, "results", "must be a file name (relative to the spec)", results)
    if results_path.resolve() == path.resolve():
        raise SweepError(path, "results", "must not be the spec file itself", results)

    points = []
    for index, values in enumerate(expand_grid(grid)):
        overrides = {**fixed, **values}
        points.append(SweepPoint(index=index, id=point_id(overrides), overrides=overrides))
    if validate:
        seen: dict = {}
        for point in points:
            try:
                scenario = config.load_scenario(scenario_path, point.override_strings())
            except config.ScenarioError as err:
                raise _point_error(path, point, fixed, err, scenario_entry) from None
            other = seen.setdefault(scenario, point)
            if other is not point:
                diff = next(k for k in grid
                            if _yaml_scalar(point.overrides[k]) != _yaml_scalar(other.overrides[k]))
                raise SweepError(path, f"grid: {diff}", "gives the same scenario as "
                                 f"{_yaml_scalar(other.overrides[diff])} (another spelling of "
                                 "one value or quantity?)", point.overrides[diff])
    return SweepSpec(path=path, description=description, scenario=scenario_entry,
                     scenario_path=scenario_path, grid=grid, fixed=fixed,
                     results_path=results_path, points=tuple(points))


# --------------------------------------------------------------------------------------------
# Running one point (the worker function: top level and picklable)
# --------------------------------------------------------------------------------------------


def run_point(scenario_path: str, overrides: Mapping[str, Any]) -> dict:
    """Run one sweep point and return its JSON-ready result record.

    This is the function the process pool and the Dask workers run, so every backend gives
    the same numbers. It never raises for a failing run: the failure is the record.

    Parameters
    ----------
    scenario_path : str
        The scenario file (must exist where the function runs).
    overrides : mapping of str -> scalar
        The point's overrides.

    Returns
    -------
    dict
        ``{"id", "overrides", "summary"}`` with ``summary`` from
        :func:`mjroll.sim.summary_for_output` minus :data:`WALL_CLOCK_KEYS`, or
        ``{"outcome": "error", "reason": "TYPE: message"}`` if the run raised.
    """
    overrides = dict(overrides)
    try:
        from mjroll import sim

        scenario = config.load_scenario(scenario_path, _override_strings(overrides))
        result = sim.run(scenario)
        summary = sim.summary_for_output(result.summary)
        for key in WALL_CLOCK_KEYS:
            summary.pop(key, None)
    except Exception as err:  # recorded, never raised: one bad point must not stop a sweep
        summary = {"outcome": "error",
                   "reason": config._one_line(f"{type(err).__name__}: {err}")}
    return {"id": point_id(overrides), "overrides": overrides, "summary": summary}


# --------------------------------------------------------------------------------------------
# Results file
# --------------------------------------------------------------------------------------------


def read_results(path, spec: SweepSpec | None = None) -> list[dict]:
    """Read a results file (one JSON record per line).

    Parameters
    ----------
    path : str or os.PathLike
        The results file.
    spec : SweepSpec, optional
        When given, every record must belong to one of its points (same id and overrides).

    Returns
    -------
    list of dict
        The records in file order. A last line cut short by an interruption is ignored.

    Raises
    ------
    SweepError
        A malformed line, a repeated id, or a record that is not a point of ``spec``.
    """
    path = Path(path)
    text = path.read_text(encoding="utf-8")
    lines = text.split("\n")
    by_id = {p.id: p for p in spec.points} if spec is not None else None
    records, first_line = [], {}
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        last = number == len(lines)  # no newline after it: possibly cut short
        try:
            record = json.loads(line)
        except ValueError:
            if last:
                break
            raise SweepError(path, f"line {number}", "not a JSON record") from None
        if (not isinstance(record, dict) or not isinstance(record.get("id"), str)
                or not isinstance(record.get("summary"), dict)
                or not isinstance(record.get("overrides"), dict)):
            raise SweepError(path, f"line {number}", 'not a sweep record {"id", "overrides", '
                             '"summary"}')
        rid = record["id"]
        if rid in first_line:
            raise SweepError(path, f"line {number}", f"id {rid} repeated (first on line "
                             f"{first_line[rid]})")
        first_line[rid] = number
        if by_id is not None:
            point = by_id.get(rid)
            if point is None or point.overrides != record["overrides"]:
                raise SweepError(path, f"line {number}", f"id {rid} is not a point of "
                                 f"{spec.path}; the spec changed? delete the results file or "
                                 "set another results: name")
        records.append(record)
    return records


def _repair_tail(path: Path) -> None:
    """Drop a last line cut short by an interruption; end a complete last line with \\n."""
    with path.open("rb+") as fh:
        data = fh.read()
        if not data or data.endswith(b"\n"):
            return
        cut = data.rfind(b"\n") + 1
        try:
            json.loads(data[cut:].decode("utf-8"))
        except ValueError:
            fh.truncate(cut)
        else:
            fh.write(b"\n")


class _ResultsWriter:
    """Appends records, one flushed (and fsynced) line each, holding an exclusive lock."""

    def __init__(self, path: Path, resume: bool):
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        self.fh = path.open("a" if resume else "x", encoding="utf-8")
        try:
            import fcntl

            fcntl.flock(self.fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except ImportError:  # pragma: no cover - not POSIX
            pass
        except OSError:
            self.fh.close()
            raise SweepError(path, None, "results file is in use by another sweep") from None

    def write(self, record: dict) -> None:
        self.fh.write(json.dumps(record, allow_nan=False) + "\n")
        self.fh.flush()
        os.fsync(self.fh.fileno())

    def close(self) -> None:
        self.fh.close()


# --------------------------------------------------------------------------------------------
# Progress
# --------------------------------------------------------------------------------------------


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    h, rem = divmod(seconds, 3600)
    m, s = divmod(rem, 60)
    return f"{h}:{m:02d}:{s:02d}"


class _Progress:
    """``sweep [#####-----] 5/10 points  elapsed 0:00:12  ETA 0:00:12`` on stderr."""

    WIDTH = 24

    def __init__(self, total: int, done: int, enabled: bool, stream=None):
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = enabled and total > 0
        self.total, self.done, self.start_done = total, done, done
        self.t0 = time.monotonic()
        self.tty = self.enabled and getattr(self.stream, "isatty", lambda: False)()
        self.last_tenth = -1
        self.update(done)

    def update(self, done: int) -> None:
        self.done = done
        if not self.enabled:
            return
        tenth = done * 10 // self.total
        if not self.tty and tenth == self.last_tenth and done != self.total:
            return  # a log, not a terminal: one line per tenth
        self.last_tenth = tenth
        elapsed = time.monotonic() - self.t0
        new = done - self.start_done
        eta = _clock(elapsed / new * (self.total - done)) if new else "?"
        fill = done * self.WIDTH // self.total
        line = (f"sweep [{'#' * fill}{'-' * (self.WIDTH - fill)}] {done}/{self.total} points  "
                f"elapsed {_clock(elapsed)}  ETA {eta}")
        if self.tty:
            print("\r" + line, end="", file=self.stream, flush=True)
        else:
            print(line, file=self.stream, flush=True)

    def close(self) -> None:
        if self.tty:
            print(file=self.stream, flush=True)


# --------------------------------------------------------------------------------------------
# Running a sweep
# --------------------------------------------------------------------------------------------


def _dask_client(address: str):
    try:
        import distributed
    except ImportError:
        raise SweepError("--scheduler", None, f"running on a Dask cluster needs dask.distributed, "
                         f"which is not installed: {CLUSTER_HINT}") from None
    try:
        return distributed, distributed.Client(address)
    except (OSError, TimeoutError, ValueError) as err:
        raise SweepError("--scheduler", None, f"cannot connect to the Dask scheduler at "
                         f"{address!r}: {config._one_line(err)}") from None


def _run_in_process(todo, scenario_path, emit):
    for point in todo:
        emit(run_point(scenario_path, point.overrides))


def _ignore_sigint() -> None:
    """Pool worker initializer: Ctrl-C is handled by the main process, which stops them."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _stop_workers(pool) -> None:
    """Terminate a pool's worker processes at once (a stopped sweep keeps what was written)."""
    terminate = getattr(pool, "terminate_workers", None)  # Python >= 3.14
    if terminate is not None:
        terminate()
        return
    for process in list((getattr(pool, "_processes", None) or {}).values()):
        try:
            process.terminate()
        except Exception:  # pragma: no cover - already gone
            pass


def _run_pool(todo, scenario_path, emit, workers):
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    methods = multiprocessing.get_all_start_methods()
    # A fresh interpreter per worker: never fork a process that may hold threads.
    context = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context,
                               initializer=_ignore_sigint)
    try:
        futures = {pool.submit(run_point, scenario_path, p.overrides): p for p in todo}
        for future in as_completed(futures):
            try:
                record = future.result()
            except Exception as err:  # the pool broke (a worker died), not the run
                raise RuntimeError(f"point {futures[future].id} could not be run: "
                                   f"{type(err).__name__}: {err}") from err
            emit(record)
    except BaseException:
        _stop_workers(pool)
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _run_dask(todo, scenario_path, emit, distributed, client):
    futures = []
    try:
        futures = [client.submit(run_point, scenario_path, p.overrides, pure=False) for p in todo]
        owner = {f.key: p for f, p in zip(futures, todo)}
        for future in distributed.as_completed(futures):
            try:
                record = future.result()
            except Exception as err:  # a lost worker, or mjroll missing on a worker
                raise RuntimeError(f"point {owner[future.key].id} could not be run on the "
                                   f"cluster: {type(err).__name__}: {err}") from err
            emit(record)
    finally:
        if futures:
            try:
                client.cancel(futures)
            except Exception:  # pragma: no cover - best effort on the way out
                pass
        client.close()


def run_sweep(spec_path, *, workers: int | None = None, scheduler: str | None = None,
              resume: bool = False, progress: bool = True,
              on_result: Callable[[dict], None] | None = None) -> list[dict]:
    """Run every point of a sweep spec, writing each result as soon as it is done.

    Parameters
    ----------
    spec_path : str or os.PathLike
        The sweep spec (see the module docstring). It is validated completely first.
    workers : int, optional
        Processes of the local pool (default ``os.cpu_count()``; never more than the points
        to run). ``1`` runs in this process. Not with ``scheduler``.
    scheduler : str, optional
        Address of a Dask scheduler (``tcp://host:8786``); the points run on its workers,
        which must be able to import mjroll and read the scenario file.
    resume : bool
        Keep the existing results file and run only the points not in it. Without it an
        existing results file is an error.
    progress : bool
        Show a progress line on stderr (done/total, elapsed, ETA).
    on_result : callable, optional
        Called with each new record after it is written (an exception from it stops the
        sweep; what was written stays).

    Returns
    -------
    list of dict
        One record ``{"id", "overrides", "summary"}`` per point, in grid order.

    Raises
    ------
    SweepError
        Bad spec, bad options, existing results file without ``resume``, or dask missing.
    RuntimeError
        A worker process or cluster worker failed (results so far are kept; resume).
    """
    spec = load_sweep(spec_path)
    if scheduler is not None and workers is not None:
        raise SweepError("--workers", None, "give --workers or --scheduler, not both")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise SweepError("--workers", None, f"must be a whole number of at least 1, not {workers!r}")
    if scheduler is not None and (not isinstance(scheduler, str) or not scheduler.strip()):
        raise SweepError("--scheduler", None, f"must be a scheduler address, not {scheduler!r}")
    results_path = spec.results_path
    done: dict[str, dict] = {}
    if results_path.exists():
        if not resume:
            raise SweepError(results_path, None, "results file exists; use --resume to continue "
                             "the sweep, or delete it to start again")
        _repair_tail(results_path)
        done = {r["id"]: r for r in read_results(results_path, spec)}
    todo = [p for p in spec.points if p.id not in done]
    records = dict(done)
    if todo:
        dask = _dask_client(scheduler) if scheduler is not None else None  # fail before running
        try:
            writer = _ResultsWriter(results_path, resume=results_path.exists())
        except BaseException:
            if dask is not None:
                dask[1].close()
            raise
        bar = _Progress(len(spec.points), len(done), progress)

        def emit(record: dict) -> None:
            writer.write(record)
            records[record["id"]] = record
            bar.update(len(records))
            if on_result is not None:
                on_result(record)

        scenario_path = str(spec.scenario_path)
        try:
            if dask is not None:
                _run_dask(todo, scenario_path, emit, *dask)
            else:
                n = min(workers or os.cpu_count() or 1, len(todo))
                if n == 1:
                    _run_in_process(todo, scenario_path, emit)
                else:
                    _run_pool(todo, scenario_path, emit, n)
        except KeyboardInterrupt:
            bar.close()
            if progress:
                print(f"sweep interrupted: {len(records)} of {len(spec.points)} points are in "
                      f"{results_path}; rerun with --resume to finish", file=sys.stderr)
            raise
        finally:
            writer.close()
        bar.close()
    return [records[p.id] for p in spec.points]


# --------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------


def register(subparsers) -> argparse.ArgumentParser:
    """Add ``mjroll sweep`` to ``parser.add_subparsers()``; returns its sub-parser."""
    p = subparsers.add_parser(
        "sweep", help="run a scenario over a grid of overrides (results as JSON lines)",
        description="Run a sweep spec (scenario + grid of overrides) on all cores or a Dask "
                    "cluster; each finished point is appended to the results file at once.")
    p.add_argument("spec", metavar="SPEC.yaml", help="sweep spec file")
    p.add_argument("--workers", type=int, metavar="N",
                   help="local worker processes (default: all cores; 1 runs in-process)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help=f"run on a Dask cluster, e.g. tcp://host:8786 ({CLUSTER_HINT})")
    p.add_argument("--resume", action="store_true",
                   help="continue an interrupted sweep: skip the points already in the results")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(func=command)
    return p


def command(args) -> int:
    """Run ``mjroll sweep`` from parsed arguments.

    Returns
    -------
    int
        0 when every point has a result (whatever its outcome); 2 for a bad spec or option
        (one line ``mjroll: error: ...`` on stderr); 1 when a worker failed.
    """
    debug = getattr(args, "debug", False)
    try:
        records = run_sweep(args.spec, workers=args.workers, scheduler=args.scheduler,
                            resume=args.resume, progress=not args.quiet)
    except SweepError as err:
        if debug:
            raise
        print(f"mjroll: error: {err}", file=sys.stderr)
        return 2
    except RuntimeError as err:
        if debug:
            raise
        print(f"mjroll: error: {config._one_line(err)}; the results so far are kept: rerun "
              "with --resume", file=sys.stderr)
        return 1
    outcomes: dict[str, int] = {}
    for r in records:
        name = str(r["summary"].get("outcome"))
        outcomes[name] = outcomes.get(name, 0) + 1
    counts = ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items()))
    spec = load_sweep(args.spec, validate=False)
    print(f"mjroll sweep: {len(records)} points in {spec.results_path} ({counts})")
    return 0
