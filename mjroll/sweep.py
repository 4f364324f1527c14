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
     "summary": {"outcome": "success", "reason": "...", "distance_ft": ..., ...},
     "provenance": {"mjroll_version": "0.1.0", "scenario_file": "...", ...}}

``summary`` is :func:`mjroll.sim.summary_for_output` without the wall-clock figures
(:data:`WALL_CLOCK_KEYS`) and ``provenance`` is :func:`mjroll.outputs.provenance` of the
point's scenario, so a results file depends only on the spec and the code: a sweep run on
one core, on a process pool or on a cluster, interrupted and resumed or not, writes the same
lines (in completion order). A point whose run raised is recorded with
``"summary": {"outcome": "error", "reason": "TYPE: message"}``. An existing results file is
an error unless the sweep is resumed, which skips the points already in it.

Running
-------
The points run on :func:`mjroll.executor.run_jobs` (see there): in this process, on a local
process pool whose workers exit with the sweep even when it is killed, or on Dask. Ctrl-C
stops the workers at once. ``--resume`` locks the results file (a second resume of the
same sweep stops with an error) and checks every line is a record of a point of this spec
before it changes anything; only then is a last line cut short by a kill removed.
"""

from __future__ import annotations

import decimal
import difflib
import hashlib
import itertools
import json
import math
import os
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import yaml

from mjroll import config, executor, outputs, sim
from mjroll.errors import InputDataError

__all__ = [
    "MAX_POINTS",
    "SweepError",
    "SweepPoint",
    "SweepSpec",
    "WALL_CLOCK_KEYS",
    "expand_grid",
    "grid_values",
    "load_sweep",
    "point_id",
    "read_results",
    "run_point",
    "run_sweep",
]

SPEC_KEYS = ("description", "scenario", "grid", "fixed", "results")
RANGE_KEYS = ("start", "stop", "step")
MAX_POINTS = 100_000
"""Largest number of points a sweep may have (a guard against a mistyped step)."""

WALL_CLOCK_KEYS = ("wall_time_s", "real_time_factor")
"""Summary keys that measure the computer, not the flight; left out of sweep results."""

CLUSTER_HINT = executor.CLUSTER_HINT

_NO_VALUE = object()  # "no value given" in SweepError

_KEY_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)?$")


# --------------------------------------------------------------------------------------------
# Errors
# --------------------------------------------------------------------------------------------


class SweepError(InputDataError):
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


def run_point(scenario_path: str, overrides: Mapping[str, Any],
              base_dir: str | None = None) -> dict:
    """Run one sweep point and return its JSON-ready result record.

    This is the function the process pool and the Dask workers run, so every backend gives
    the same numbers. It never raises for a failing run: the failure is the record.

    Parameters
    ----------
    scenario_path : str
        The scenario file (must exist where the function runs).
    overrides : mapping of str -> scalar
        The point's overrides.
    base_dir : str, optional
        The provenance names the scenario file relative to this folder (the spec's), so a
        results file does not depend on where the sweep lives; default an absolute path.

    Returns
    -------
    dict
        ``{"id", "overrides", "summary", "provenance"}`` with ``summary`` from
        :func:`mjroll.sim.summary_for_output` minus :data:`WALL_CLOCK_KEYS`, or
        ``{"outcome": "error", "reason": "TYPE: message"}`` if the run raised, and
        ``provenance`` from :func:`mjroll.outputs.provenance` (its ``conditions`` are None
        when the scenario could not be built).
    """
    overrides = dict(overrides)
    scenario = None
    try:
        scenario = config.load_scenario(scenario_path, _override_strings(overrides))
        result = sim.run(scenario)
        summary = sim.summary_for_output(result.summary)
        for key in WALL_CLOCK_KEYS:
            summary.pop(key, None)
    except Exception as err:  # recorded, never raised: one bad point must not stop a sweep
        summary = {"outcome": "error",
                   "reason": config._one_line(f"{type(err).__name__}: {err}")}
    prov = outputs.provenance(scenario, overrides=_override_strings(overrides),
                              scenario_file=scenario_path, relative_to=base_dir)
    return {"id": point_id(overrides), "overrides": overrides, "summary": summary,
            "provenance": prov}


def _point_job(job) -> dict:
    """:func:`run_point` of one ``(scenario_path, overrides, base_dir)`` job (executor)."""
    return run_point(*job)


# --------------------------------------------------------------------------------------------
# Results file
# --------------------------------------------------------------------------------------------


def _record_check(spec: SweepSpec | None):
    """The executor's check that a record is a sweep record (of ``spec``, when given)."""
    by_id = {p.id: p for p in spec.points} if spec is not None else None

    def check(record: dict) -> str | None:
        if not isinstance(record.get("summary"), dict) or not isinstance(record.get("overrides"),
                                                                         dict):
            return 'not a sweep record {"id", "overrides", "summary"}'
        if by_id is not None:
            point = by_id.get(record["id"])
            if point is None or point.overrides != record["overrides"]:
                return (f"id {record['id']} is not a point of {spec.path}; the spec changed? "
                        "delete the results file or set another results: name")
        return None

    return check


def read_results(path, spec: SweepSpec | None = None) -> list[dict]:
    """Read a results file (one JSON record per line) without changing it.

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
    try:
        return executor.read_jsonl(path, check=_record_check(spec))
    except executor.ResultsFileError as err:
        raise SweepError(err.path, err.where, err.what) from None


# --------------------------------------------------------------------------------------------
# Running a sweep
# --------------------------------------------------------------------------------------------


def run_sweep(spec_path, *, workers: int | None = None, scheduler: str | None = None,
              resume: bool = False, progress: bool | None = None,
              on_result: Callable[[dict], None] | None = None) -> list[dict]:
    """Run every point of a sweep spec, writing each result as soon as it is done.

    The points run on :func:`mjroll.executor.run_jobs` (in process, on a local process
    pool or on Dask; orphan-free workers, Ctrl-C stops at once).

    Parameters
    ----------
    spec_path : str or os.PathLike
        The sweep spec (see the module docstring). It is validated completely first.
    workers : int, optional
        Processes of the local pool (default: the cores this process may use; never more
        than the points to run). ``1`` runs in this process. Not with ``scheduler``.
    scheduler : str, optional
        Address of a Dask scheduler (``tcp://host:8786``); the points run on its workers,
        which must be able to import mjroll and read the scenario file.
    resume : bool
        Keep the existing results file and run only the points not in it. The file is
        locked, and checked to be a results file of this spec, before anything in it is
        changed. Without ``resume`` an existing results file is an error.
    progress : bool or None
        A progress line on stderr (done/total, elapsed, ETA): True always, None (default)
        only when stderr is a terminal, False never.
    on_result : callable, optional
        Called with each new record after it is written (an exception from it stops the
        sweep; what was written stays).

    Returns
    -------
    list of dict
        One record ``{"id", "overrides", "summary", "provenance"}`` per point, in grid
        order.

    Raises
    ------
    SweepError
        Bad spec, bad options, an existing results file without ``resume``, a results file
        that is not one of this spec or is in use, or dask missing.
    RuntimeError
        A worker process or cluster worker failed (results so far are kept; resume).
    """
    spec = load_sweep(spec_path)
    scenario_path = str(spec.scenario_path)
    base_dir = str(spec.path.parent.resolve())
    jobs = [(scenario_path, p.overrides, base_dir) for p in spec.points]
    results = executor.ResultsFile(spec.results_path, key=lambda job: point_id(job[1]),
                                   resume=resume, check=_record_check(spec))
    callback = None if on_result is None else (lambda index, record: on_result(record))
    try:
        return executor.run_jobs(_point_job, jobs, workers=workers, scheduler=scheduler,
                                 on_result=callback, results=results, progress=progress,
                                 label="sweep", unit="points", job_cpu_s=executor.TAKEOFF_CPU)
    except executor.ResultsFileError as err:
        raise SweepError(err.path, err.where, err.what) from None
    except executor.ExecutorError as err:
        raise SweepError(err.option, None, err.what) from None
    except executor.WorkerError as err:
        raise RuntimeError(str(err)) from err
    except KeyboardInterrupt:
        if progress is not False:
            try:
                count = len(read_results(spec.results_path))
            except (SweepError, OSError):
                count = "?"
            print(f"sweep interrupted: {count} of {len(spec.points)} points are in "
                  f"{spec.results_path}; rerun with --resume to finish", file=sys.stderr)
        raise


# --------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------


