"""The optimisers' outputs: a point's and a whole optimisation's JSON form (ft, kt, s), the
resumable points file (one JSON line per liftoff speed), its fingerprint, and the liftoff
speed range of the command line (``A:B:S`` in kt).

Part of :mod:`mjroll.optimize` (lowest CTO) and :mod:`mjroll.runway` (shortest required
runway); imports no simulation.
"""

from __future__ import annotations

import json
from pathlib import Path

from mjroll import executor, outputs, units
from mjroll.errors import InputDataError
from mjroll.outputs import json_safe

__all__ = ["OptimizeError", "points_for_output", "OBJECTIVES", "DEFAULT_SCENARIOS",
           "runway_point_output", "runway_points_for_output", "POINTS_FILE", "SUMMARY_FILE",
           "run_fingerprint", "points_file", "parse_speed_range", "RUNWAY_FIGURE"]

FT, KT = units.FT, units.KT


class OptimizeError(InputDataError):
    """Bad input to the optimisation (one line naming the argument, value and what is allowed)."""


# --------------------------------------------------------------------------------------------
# one continued takeoff
# --------------------------------------------------------------------------------------------


def _summary_run(run):
    """The fields of a run kept in an optimal_cdp result (no history)."""
    return {k: v for k, v in run.items() if k != "history"}


def _ft(x):
    return None if x is None else float(x) / FT


def _kt(x):
    return None if x is None else float(x) / KT


def _point_output(p: dict) -> dict:
    """One point of :func:`optimize_liftoff_speed` (SI) in its JSON form (ft, kt)."""
    frac = p.get("cto_spread_fraction")
    return {
        "liftoff_speed_kt": _kt(p["liftoff_speed"]),
        "optimal_cdp_height_ft": _ft(p["optimal_cdp_height"]),
        "cto_distance_ft": _ft(p["cto_distance"]),
        "status": p["status"],
        "regime": p.get("regime"),
        "min_wheel_height_ft": _ft(p.get("min_wheel_height")),
        "neighbours_longer": p.get("neighbours_longer"),
        "cto_spread_pct": None if frac is None else 100.0 * frac,
        "notes": list(p.get("notes") or []),
    }


def points_for_output(result: dict) -> dict:
    """The JSON form of an :func:`optimize_liftoff_speed` result (ft and kt).

    Returns
    -------
    dict
        ``objective``: ``"cto"``;
        ``points``: ``[{liftoff_speed_kt, optimal_cdp_height_ft, cto_distance_ft, status,
        regime, min_wheel_height_ft, neighbours_longer, cto_spread_pct, notes}]``;
        ``optimum``: ``[{liftoff_speed_kt, optimal_cdp_height_ft, cto_distance_ft, status,
        regime, overall}]``; ``toss_kt``; ``toss_added`` (TOSS was added to the speeds
        asked for); ``wall_time_s``. Non-finite numbers are null.
    """
    points = [_point_output(p) for p in result["points"]]
    optimum = [{"liftoff_speed_kt": _kt(o["liftoff_speed"]),
                "optimal_cdp_height_ft": _ft(o["optimal_cdp_height"]),
                "cto_distance_ft": _ft(o["cto_distance"]), "status": o["status"],
                "regime": o["regime"], "overall": o["overall"]} for o in result["optimum"]]
    return json_safe({"objective": "cto", "points": points, "optimum": optimum,
                      "toss_kt": _kt(result.get("toss")),
                      "toss_added": bool(result.get("toss_added")),
                      "wall_time_s": result.get("wall_time")})


OBJECTIVES = ("cto", "runway")
"""``mjroll optimize --objective``: the continued-takeoff distance (the paper's) or the
required runway of a Category A takeoff (:mod:`mjroll.runway`)."""
DEFAULT_SCENARIOS = {"cto": "paper_fig5", "runway": "category_a"}
"""The scenario of each objective when none is given."""


def runway_point_output(p: dict) -> dict:
    """One point of :func:`mjroll.runway.optimize_runway` (SI) in its JSON form (ft, kt).

    Returns
    -------
    dict
        ``liftoff_speed_kt``, ``optimal_cdp_height_ft``, ``required_runway_ft`` (the whole
        failure grid's at the optimum), ``rto_distance_ft`` and ``cto_distance_ft`` (the two
        critical failures at the optimum), ``balanced``, ``limited_by``, ``status``,
        ``critical_case`` (which case sets the grid's required runway), ``failure_points``
        (points of that grid), ``cdp_heights`` (every CDP height the search flew, by
        height: ``{cdp_height_ft, rto_distance_ft, cto_distance_ft, rto_outcome,
        cto_outcome}``, a distance null when its case is not a stop or a success),
        ``notes``.
    """
    grid = p.get("grid") or {}
    return {
        "liftoff_speed_kt": _kt(p["liftoff_speed"]),
        "optimal_cdp_height_ft": _ft(p["optimal_cdp_height"]),
        "required_runway_ft": _ft(p["required_runway"]),
        "rto_distance_ft": _ft(p["rto_distance"]),
        "cto_distance_ft": _ft(p["cto_distance"]),
        "balanced": bool(p["balanced"]),
        "limited_by": p["limited_by"],
        "status": p["status"],
        "critical_case": grid.get("critical_case"),
        "failure_points": grid.get("n_points"),
        "cdp_heights": [_height_output(h) for h in p.get("heights") or ()],
        "notes": list(p.get("notes") or []),
    }


def _height_output(h: dict) -> dict:
    """One CDP height the runway search flew: its critical reject and continue (ft)."""
    def needed(point):
        ok = point is not None and point["outcome"] in ("stopped", "success")
        return _ft(point["distance_needed"]) if ok else None

    rto, cto = h.get("rto"), h.get("cto")
    return {"cdp_height_ft": _ft(h["cdp_height"]), "rto_distance_ft": needed(rto),
            "cto_distance_ft": needed(cto), "rto_outcome": rto["outcome"] if rto else None,
            "cto_outcome": cto["outcome"] if cto else None}


def runway_points_for_output(result: dict) -> dict:
    """The JSON form of a :func:`mjroll.runway.optimize_runway` result (ft and kt).

    Returns
    -------
    dict
        ``objective`` (``"runway"``), ``points`` (:func:`runway_point_output`, by speed),
        ``optimum`` (the ``ok`` speed with the shortest required runway:
        ``{liftoff_speed_kt, optimal_cdp_height_ft, required_runway_ft, rto_distance_ft,
        cto_distance_ft, balanced, limited_by}``, or None when no speed is ``ok``),
        ``toss_kt``, ``toss_added``, ``wall_time_s``. Non-finite numbers are null.
    """
    points = [runway_point_output(p) for p in result["points"]]
    best = result.get("optimum")
    optimum = None
    if best is not None:
        full = runway_point_output(best)
        optimum = {k: full[k] for k in ("liftoff_speed_kt", "optimal_cdp_height_ft",
                                        "required_runway_ft", "rto_distance_ft",
                                        "cto_distance_ft", "balanced", "limited_by")}
    return json_safe({"objective": "runway", "points": points, "optimum": optimum,
                      "toss_kt": _kt(result.get("toss")),
                      "toss_added": bool(result.get("toss_added")),
                      "wall_time_s": result.get("wall_time")})


POINTS_FILE = "points.jsonl"
"""``--out DIR``: the finished liftoff speeds, one JSON record per line, as they finish."""
SUMMARY_FILE = "optimize.json"
"""``--out DIR``: the final JSON summary (what ``--json`` prints), written at the end."""


def run_fingerprint(provenance: dict, search: dict) -> str:
    """What makes two optimisation runs the same: scenario bytes, ``--set``, search settings.

    Parameters
    ----------
    provenance : dict
        :func:`mjroll.outputs.provenance` of the base scenario (its ``scenario_sha256`` and
        ``overrides`` are used).
    search : dict
        The keyword arguments every :func:`optimal_cdp` gets (``toss`` [m/s] at least).

    Returns
    -------
    str
        16 hex digits of a SHA-256.
    """
    import hashlib

    canonical = json.dumps({"scenario_sha256": provenance.get("scenario_sha256"),
                            "overrides": list(provenance.get("overrides") or ()),
                            "search": {k: repr(search[k]) for k in sorted(search)}},
                           sort_keys=True)
    return hashlib.sha256(canonical.encode("utf-8")).hexdigest()[:16]


def points_file(out_dir, fingerprint: str, provenance: dict, *, resume: bool = False,
                objective: str = "cto"):
    """The resumable results file of ``mjroll optimize --out DIR`` (:data:`POINTS_FILE`).

    Each record is ``{"id", "liftoff_speed_kt", "fingerprint", "point", "detail_si",
    "provenance"}``: ``point`` is the speed's entry of the final summary (ft, kt),
    ``detail_si`` the whole :func:`optimal_cdp` (``objective="runway"``:
    :func:`mjroll.runway.optimal_cdp_for_runway`) result in SI (m, m/s, s; no histories), from
    which a resumed run rebuilds the summary exactly, and ``fingerprint`` is
    :func:`run_fingerprint`: a resume accepts only records of the same scenario file,
    ``--set`` overrides and search settings (records of speeds not asked for this time are
    kept in the file and left out of the summary).

    Parameters
    ----------
    out_dir : path
        The ``--out`` folder.
    fingerprint : str
        :func:`run_fingerprint` of this run.
    provenance : dict
        Stored in each record.
    resume : bool
        Skip the speeds already in the file.
    objective : str
        ``"cto"`` (:func:`optimize_liftoff_speed`) or ``"runway"``
        (:func:`mjroll.runway.optimize_runway`): what the records hold.

    Returns
    -------
    mjroll.executor.ResultsFile
        For jobs ``(base, liftoff_speed, search)`` as :func:`optimize_liftoff_speed` (or
        :func:`mjroll.runway.optimize_runway`) makes.
    """
    import hashlib

    path = Path(out_dir) / POINTS_FILE

    def key(job):
        text = f"{fingerprint}|{float(job[1])!r}"
        return hashlib.sha256(text.encode("utf-8")).hexdigest()[:12]

    point_output = runway_point_output if objective == "runway" else _point_output

    def encode(job, detail):
        return {"id": key(job), "liftoff_speed_kt": float(job[1]) / KT,
                "fingerprint": fingerprint, "point": outputs.json_safe(point_output(detail)),
                "detail_si": outputs.json_safe(_summary_run(detail)), "provenance": provenance}

    def decode(job, record):
        return record["detail_si"]

    def check(record):
        if not (isinstance(record.get("detail_si"), dict) and isinstance(record.get("point"), dict)
                and isinstance(record.get("fingerprint"), str)):
            return 'not an optimisation record {"id", "fingerprint", "point", "detail_si"}'
        if record["fingerprint"] != fingerprint:
            return (f"id {record['id']} is a point of another optimisation (another scenario "
                    f"file, --set or TOSS); delete {path} or use another --out")
        return None

    return executor.ResultsFile(path, key=key, resume=resume, encode=encode, decode=decode,
                                check=check)


def parse_speed_range(text: str) -> list[float]:
    """``"START:STOP:STEP"`` in kt (STOP included when on a step) -> speeds [m/s].

    Raises
    ------
    OptimizeError
        One line naming the option and the value when it is not such a range.
    """
    from decimal import Decimal, InvalidOperation

    parts = str(text).split(":")
    bad = OptimizeError(f"--liftoff-speeds-kt {text!r}: expected START:STOP:STEP in kt with "
                        f"0 < START <= STOP < 100 and STEP > 0, e.g. 30:75:5")
    if len(parts) not in (1, 3):
        raise bad
    try:
        start, stop, step = (Decimal(p) for p in (parts if len(parts) == 3
                                                  else (parts[0], parts[0], "1")))
    except InvalidOperation:
        raise bad from None
    if not (start.is_finite() and stop.is_finite() and step.is_finite()
            and 0 < start <= stop < 100 and step > 0):
        raise bad
    n = int((stop - start) / step)
    if n > 1000:
        raise bad
    return [float(start + i * step) * KT for i in range(n + 1)]


RUNWAY_FIGURE = "runway_optimum.png"
"""``--objective runway --out DIR``: the Fig. 9-style figure
(:func:`mjroll.plots.plot_runway_optimum`)."""
