"""Optimal critical decision point (CDP) and liftoff speed of a continued roll-on takeoff.

What is measured
----------------
[PAPER] = shared/reference/roll_on_takeoff_paper.md, section V, Figs. 6-9. A continued
takeoff (CTO) is flown by :func:`mjroll.sim.run` with the liftoff speed V_LO (= V_CDP) and
the CDP height H_CDP overridden; nothing else of the scenario, the physics or the pilot is
touched. The CTO distance is the one of :mod:`mjroll.metrics`.

Method
------
``V_LO < TOSS`` (the aircraft trades height for speed after the engine failure):
    The optimal CDP is the one whose lowest wheel height after the CDP is tangent to the
    35-ft line ([PAPER] Fig. 6). With ``g(H) = min_wheel_height(H) - 35 ft``, which grows
    with H, the root is bracketed in ``[lo, hi]`` and found by a safeguarded regula falsi
    (Illinois steps, a bisection whenever a step did not halve the bracket), stopped when
    the bracket is at most ``tol`` (1 ft) wide. A run that ends in a named failure
    (``ground_contact``, ``below_15ft``, ...) counts as "dips too low" (g < 0, value
    unknown, so that step is a bisection). The reported optimum is the *run* at the upper
    end of the final bracket: the lowest CDP whose path was seen to stay at or above
    35 ft; its CTO distance is that run's measured distance (no interpolated number is
    ever reported). Two neighbour runs at ``H_opt -/+ neighbour`` (10 ft) show whether a
    lower CDP needs more distance (it has to climb back to 35 ft) and a higher one
    lengthens the AEO climb. If even ``lo`` stays above 35 ft (the path does not descend
    below the CDP), the optimum is ``lo``.
``V_LO >= TOSS``:
    The paper's rule: the CDP is set at 35 ft and the spread of CTO distance over the CDP
    heights 20, 35 and 60 ft is reported ([PAPER] Fig. 7).

Status of a speed
-----------------
``ok``
    The optimum was found and its lowest point identified.
``inconclusive``
    The lowest point cannot be identified: after the CDP the lowest wheel height has two or
    more local minima (prominence >= :data:`MINIMA_PROMINENCE`) within
    :data:`MINIMA_NEAR` of the lowest one (the wheel heights oscillate near the minimum,
    [PAPER] Fig. 10), or the bracket is not monotone (a higher CDP gave a lower path by more
    than :data:`MONOTONE_NOISE`, or failed where a lower one succeeded). The measured
    numbers are still reported, flagged.
``failed``
    No CDP in ``[lo, hi]`` works (even ``hi`` dips below 35 ft or fails; or, at/above
    TOSS, the 35-ft CDP run fails): the optimum fields are None.

Liftoff speed
-------------
:func:`optimize_liftoff_speed` runs :func:`optimal_cdp` for each speed on a process pool
and picks the shortest ``ok`` CTO distance below TOSS and at/above TOSS ([PAPER] Fig. 9:
two minima of about 3500 ft, at 38 kt with the CDP at 130 ft, and at the TOSS with the
CDP at 35 ft). Above TOSS the distance grows with V_LO ([PAPER] Fig. 8), so the optimum of
that branch is at TOSS itself: when the speeds span TOSS but miss it, TOSS is added to
them (``include_toss``; ``toss_added`` in the result) rather than reporting the next grid
speed above it as the optimum.

Command line
------------
``mjroll optimize [SCENARIO] --liftoff-speeds-kt A:B:S [--objective cto|runway] [--set
KEY=VALUE] [--out DIR [--resume]] [--workers N | --scheduler ADDR] [--json]``. The speeds
run on :mod:`mjroll.executor` (as many workers as pay; Ctrl-C stops the workers at once). With ``--out
DIR`` each finished speed is appended to ``DIR/points.jsonl`` as it finishes
(:func:`points_file`) and the summary (the ``--json`` object, with ``provenance``) is
written to ``DIR/optimize.json``; ``--resume`` skips the speeds already in
``DIR/points.jsonl`` and gives the same summary as an uninterrupted run.

``--objective cto`` (the default, the paper's) is the method above. ``--objective runway``
minimises the required runway of a Category A takeoff instead
(:func:`mjroll.runway.optimize_runway`: per liftoff speed the CDP where the longest
rejected and the critical continued takeoff balance, or the one the longer of them sets,
checked with the whole failure grid; then the speed with the shortest runway). Its
default scenario is ``category_a`` (recognition time 1 s); a ``continued_takeoff``
scenario is flown as a ``category_a_takeoff``. Its JSON points carry
``required_runway_ft``, ``rto_distance_ft``, ``cto_distance_ft``,
``optimal_cdp_height_ft``, ``balanced`` and ``limited_by``
(:func:`runway_points_for_output`); ``--out DIR`` also draws ``DIR/runway_optimum.png``
(:func:`mjroll.plots.plot_runway_optimum`). ``--cdp-scan-ft``, ``--cdp-tol-ft``,
``--spacing-s`` and ``--dense-spacing-s`` make its search coarser (and faster).

Units: SI inside (m, m/s); the CLI prints and writes ft and kt (``*_ft``, ``*_kt``).
"""

from __future__ import annotations

import dataclasses
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

from mjroll import config, forking, sim, speeds, units
from mjroll.executor import TAKEOFF_CPU, map_jobs
from mjroll.layout import history_wheels
from mjroll.optimize_report import (  # noqa: F401 - the outputs, re-exported
    _summary_run, DEFAULT_SCENARIOS, OBJECTIVES, OptimizeError, parse_speed_range,
    POINTS_FILE, points_file, points_for_output, run_fingerprint, RUNWAY_FIGURE,
    runway_point_output, runway_points_for_output, SUMMARY_FILE,
)
from mjroll.speeds import TOSS_MATCH

__all__ = [
    "CTO_HEIGHT", "OptimizeError", "cto_run", "optimal_cdp", "optimize_liftoff_speed",
    "map_jobs", "cto_job", "scenario_toss", "parse_speed_range", "points_for_output",
    "points_file", "run_fingerprint", "POINTS_FILE", "SUMMARY_FILE",
    "OBJECTIVES", "runway_point_output", "runway_points_for_output", "RUNWAY_FIGURE",
]

FT, KT = units.FT, units.KT

CTO_HEIGHT = 35.0 * FT
"""[m] wheel height that ends the continued takeoff; the tangent height of the optimal path."""
DEFAULT_LO = 35.0 * FT
"""[m] lowest CDP searched (below 35 ft no path after the CDP can stay at 35 ft)."""
DEFAULT_HI = 300.0 * FT
"""[m] highest CDP searched."""
DEFAULT_TOL = 1.0 * FT
"""[m] width of the final bracket on the CDP height."""
NEIGHBOUR = 10.0 * FT
"""[m] offset of the neighbour CDPs run around the optimum."""
AT_TOSS_CDPS = (20.0 * FT, 35.0 * FT, 60.0 * FT)
"""[m] CDP heights flown at V_LO >= TOSS; the first 35-ft one is the paper's rule."""
MINIMA_PROMINENCE = 0.5 * FT
"""[m] a dip of the lowest wheel height counts as a local minimum when it is this deep."""
MINIMA_NEAR = 3.0 * FT
"""[m] local minima within this of the lowest make the lowest point unidentifiable."""
MONOTONE_NOISE = 1.0 * FT
"""[m] how much lower a higher CDP's path may go before the bracket counts as not monotone."""

STATUSES = ("ok", "inconclusive", "failed")
_HISTORY_KEYS = ("time", "x", "tas", "climb_rate", "phase")
"""The history channels a point keeps (with every ``wheel_height_<w>`` of the vehicle)."""


def _scenario_path(base):
    """Path of a scenario given as a path or a built-in name."""
    p = Path(base)
    if p.suffix in (".yaml", ".yml") or p.exists() or "/" in str(base):
        return p
    return config.builtin_scenario_path(str(base))


def _scenario(base, liftoff_speed, cdp_height):
    """The base scenario with V_LO and H_CDP set (SI in, validated Scenario out)."""
    if isinstance(base, config.Scenario):
        proc = dataclasses.replace(base.procedure, liftoff_speed=float(liftoff_speed),
                                   cdp_height=float(cdp_height))
        scenario = dataclasses.replace(base, procedure=proc)
    else:
        scenario = config.load_scenario(_scenario_path(base), overrides=[
            f"procedure.liftoff_speed_kt={float(liftoff_speed) / KT:.10g}",
            f"procedure.cdp_height_ft={float(cdp_height) / FT:.10g}",
        ])
    if not issubclass(sim.procedure_class(scenario.procedure.kind), sim.ContinuedTakeoff):
        raise OptimizeError(f"{scenario.source}: procedure.kind = {scenario.procedure.kind!r}: "
                            f"the optimisation needs a continued_takeoff scenario")
    return scenario


def scenario_toss(base, liftoff_speed=45.0 * KT) -> float:
    """The TOSS [m/s] a continued takeoff of ``base`` flies to.

    Parameters
    ----------
    base : str, os.PathLike or mjroll.config.Scenario
        Scenario file, built-in name or loaded scenario (``continued_takeoff``).
    liftoff_speed : float
        [m/s] any valid liftoff speed (only needed to build the procedure).

    Returns
    -------
    float
        ``procedure.toss`` when the scenario sets it, else the one the simulation derives
        from the trim (as :class:`mjroll.procedures.Takeoff` does).
    """
    return speeds.scenario_toss(_scenario(base, liftoff_speed, 100.0 * FT))


def _local_minima(h):
    """Heights [m] of the prominent local minima of a wheel-height record, ascending.

    Interior minima count when their prominence is at least :data:`MINIMA_PROMINENCE`; the
    lowest point is always included, also when it is an end of the record (e.g. the CDP
    itself when the path never descends).
    """
    from scipy.signal import find_peaks

    h = np.asarray(h, dtype=float)
    h = h[np.isfinite(h)]
    if h.size == 0:
        return []
    peaks, _ = find_peaks(-h, prominence=MINIMA_PROMINENCE)
    values = [float(h[i]) for i in peaks]
    lowest = int(np.argmin(h))
    if lowest not in set(int(i) for i in peaks):
        values.append(float(h[lowest]))
    return sorted(values)


def cto_run(base_scenario, liftoff_speed, cdp_height, *, keep_history=False, forks=None) -> dict:
    """Fly one continued takeoff with the given liftoff speed and CDP height.

    Parameters
    ----------
    base_scenario : str, os.PathLike or mjroll.config.Scenario
        A ``continued_takeoff`` scenario (file, built-in name such as ``"paper_fig5"``, or
        a loaded scenario); only ``procedure.liftoff_speed`` and ``procedure.cdp_height``
        are changed.
    liftoff_speed : float
        V_LO = V_CDP, true airspeed [m/s].
    cdp_height : float
        H_CDP, lowest-wheel height of the engine failure [m].
    keep_history : bool
        Also return the time histories needed for the trajectory plots.
    forks : mjroll.forking.CdpForks, optional
        The shared ground roll of this scenario and V_LO: the run is its fork.

    Returns
    -------
    dict
        SI: ``liftoff_speed``, ``cdp_height`` [m], ``outcome``, ``reason``, ``success``
        (bool), ``cto_distance`` [m] (None unless the outcome is ``success``),
        ``metric_cto_distance`` [m] (the metric whatever the outcome, may be None),
        ``min_wheel_height`` [m] (lowest wheel after the CDP, None without a CDP),
        ``min_wheel_height_wheel``, ``min_wheel_height_distance``, ``cdp_distance``,
        ``liftoff_distance`` [m], ``toss`` [m/s], ``time`` [s] (CTO time), ``local_minima``
        (list of heights [m] of the prominent local minima of the lowest wheel height from
        the CDP on, ascending), ``wall_time`` [s]; with ``keep_history`` also ``history``
        (``time``, ``x``, ``tas``, ``climb_rate``, wheel heights and ``phase`` arrays).
    """
    if forks is not None:   # a fork of the shared ground roll (same V_LO)
        result = forks.fly(float(cdp_height))
    else:
        result = sim.run(_scenario(base_scenario, liftoff_speed, cdp_height))
    s = result.summary
    h = result.history
    success = result.outcome == "success"
    oei = np.flatnonzero(h["phase"] == "oei")
    minima = []
    if oei.size:
        low = np.minimum.reduce([h[f"wheel_height_{w}"] for w in history_wheels(h)])[int(oei[0]):]
        minima = _local_minima(low)
    out = {
        "liftoff_speed": float(liftoff_speed),
        "cdp_height": float(cdp_height),
        "outcome": result.outcome,
        "reason": s.get("reason", ""),
        "success": success,
        "cto_distance": s.get("cto_distance") if success else None,
        "metric_cto_distance": s.get("cto_distance"),
        "min_wheel_height": s.get("min_wheel_height"),
        "min_wheel_height_wheel": s.get("min_wheel_height_wheel"),
        "min_wheel_height_distance": s.get("min_wheel_height_distance"),
        "cdp_distance": s.get("cdp_distance"),
        "liftoff_distance": s.get("liftoff_distance"),
        "toss": s.get("toss"),
        "time": s.get("time"),
        "local_minima": minima,
        "wall_time": s.get("wall_time"),
    }
    if keep_history:
        out["history"] = {k: h[k] for k in _HISTORY_KEYS
                          + tuple(f"wheel_height_{w}" for w in history_wheels(h))}
    return out


# --------------------------------------------------------------------------------------------
# optimal CDP for one liftoff speed
# --------------------------------------------------------------------------------------------


def _margin(run):
    """``min_wheel_height - 35 ft`` [m] of a successful run, or None for a named failure."""
    if not run["success"] or run["min_wheel_height"] is None:
        return None
    return run["min_wheel_height"] - CTO_HEIGHT


def _above(run):
    """True when the run's path stayed at or above 35 ft after the CDP (and succeeded)."""
    m = _margin(run)
    return m is not None and m >= 0.0


def _ambiguous_lowest_point(run):
    """True when two or more prominent local minima lie within MINIMA_NEAR of the lowest."""
    minima = run.get("local_minima") or []
    if len(minima) < 2:
        return False
    return minima[1] - minima[0] <= MINIMA_NEAR


def _monotone(runs):
    """Whether the evaluated (CDP, path) pairs are consistent with a path rising with the CDP.

    Returns
    -------
    tuple of (bool, str)
        Verdict and, when not monotone, the reason.
    """
    ordered = sorted(runs, key=lambda r: r["cdp_height"])
    lowest_success = None
    best = -math.inf
    for r in ordered:
        m = _margin(r)
        if m is None:
            if lowest_success is not None and _above(lowest_success):
                return False, (f"CDP {r['cdp_height'] / FT:.1f} ft failed ({r['outcome']}) "
                               f"above CDP {lowest_success['cdp_height'] / FT:.1f} ft, whose "
                               f"path stayed above 35 ft")
            continue
        if lowest_success is None:
            lowest_success = r
        if m < best - MONOTONE_NOISE:
            return False, (f"CDP {r['cdp_height'] / FT:.1f} ft gives a lowest wheel height "
                           f"{(m + CTO_HEIGHT) / FT:.1f} ft, more than "
                           f"{MONOTONE_NOISE / FT:g} ft below a lower CDP's")
        best = max(best, m)
    return True, ""


def _bracket_search(evaluate, lo, hi, tol):
    """Safeguarded regula falsi on g(H) = min_wheel_height(H) - 35 ft.

    Parameters
    ----------
    evaluate : callable
        ``evaluate(H) -> run dict`` (memoised by the caller).
    lo, hi : float
        [m] bracket; ``g(lo) < 0`` (or a failure) and ``g(hi) >= 0`` are required.
    tol : float
        [m] final bracket width.

    Returns
    -------
    tuple of (dict, dict)
        The runs at the final lower (below 35 ft / failed) and upper (at/above 35 ft) ends.
    """
    a, b = evaluate(lo), evaluate(hi)
    shrink_ok = True
    while b["cdp_height"] - a["cdp_height"] > tol:
        ha, hb = a["cdp_height"], b["cdp_height"]
        width = hb - ha
        ga, gb = _margin(a), _margin(b)
        if shrink_ok and ga is not None and gb is not None and gb > ga:
            c = ha - ga * (hb - ha) / (gb - ga)  # false position
        else:
            c = 0.5 * (ha + hb)
        # keep the step inside the bracket, at least tol/2 from either end
        c = min(max(c, ha + 0.5 * tol), hb - 0.5 * tol)
        r = evaluate(c)
        if _above(r):
            b = r
        else:
            a = r
        shrink_ok = (b["cdp_height"] - a["cdp_height"]) <= 0.5 * width
    return a, b


def _below_toss(lo, hi, tol, neighbour, evaluate):
    """Tangent search below TOSS (module docstring); returns the partial result dict."""
    out = {"regime": "below_toss", "bracket": None, "neighbours": [], "notes": []}
    r_lo = evaluate(lo)
    if _above(r_lo):
        # the path never goes below 35 ft even from the lowest CDP: the optimum is lo
        best = r_lo
        out["notes"].append(f"the path from the lowest CDP {lo / FT:.1f} ft stays at or above "
                            f"35 ft: the optimum is that CDP")
        out["bracket"] = (None, lo)
    else:
        r_hi = evaluate(hi)
        if not _above(r_hi):
            what = (f"fails ({r_hi['outcome']})" if not r_hi["success"] else
                    f"dips to {r_hi['min_wheel_height'] / FT:.1f} ft")
            out["notes"].append(f"no CDP in {lo / FT:.0f}-{hi / FT:.0f} ft keeps the path at "
                                f"35 ft: even CDP {hi / FT:.0f} ft {what}")
            out["status"] = "failed"
            return out
        a, best = _bracket_search(evaluate, lo, hi, tol)
        out["bracket"] = (a["cdp_height"], best["cdp_height"])
    h_opt = best["cdp_height"]
    for dh in (-neighbour, neighbour):
        if neighbour > 0 and h_opt + dh > 0:
            out["neighbours"].append(_summary_run(evaluate(h_opt + dh)))
    out["best"] = best
    return out


def _at_toss(evaluate, cdps):
    """The paper's rule at/above TOSS: CDP 35 ft, and the spread over ``cdps``."""
    out = {"regime": "at_or_above_toss", "neighbours": [], "notes": []}
    rule = evaluate(CTO_HEIGHT)
    spread_runs = [rule if abs(h - CTO_HEIGHT) < 1e-9 else evaluate(h) for h in cdps]
    out["spread_runs"] = [_summary_run(r) for r in spread_runs]
    d = [r["cto_distance"] for r in spread_runs]
    if all(x is not None for x in d):
        out["cto_spread"] = max(d) - min(d)
        out["cto_spread_fraction"] = (max(d) - min(d)) / min(d)
    else:
        out["cto_spread"] = out["cto_spread_fraction"] = None
        out["notes"].append("a CDP of the spread check failed: "
                            + ", ".join(f"{r['cdp_height'] / FT:.0f} ft {r['outcome']}"
                                        for r in spread_runs if r["cto_distance"] is None))
    if not rule["success"]:
        out["status"] = "failed"
        out["notes"].append(f"the 35-ft CDP run ends {rule['outcome']}: {rule['reason']}")
        return out
    out["best"] = rule
    return out


def optimal_cdp(base_scenario, liftoff_speed, *, lo=DEFAULT_LO, hi=DEFAULT_HI, tol=DEFAULT_TOL,
                neighbour=NEIGHBOUR, toss=None, at_toss_cdps=AT_TOSS_CDPS,
                keep_history=False) -> dict:
    """Optimal CDP height and its CTO distance for one liftoff speed (method in the module doc).

    Parameters
    ----------
    base_scenario : str, os.PathLike or mjroll.config.Scenario
        A ``continued_takeoff`` scenario; only V_LO and H_CDP are changed.
    liftoff_speed : float
        V_LO [m/s] true airspeed.
    lo, hi : float
        [m] CDP heights bracketing the tangent path (V_LO < TOSS).
    tol : float
        [m] width of the final bracket.
    neighbour : float
        [m] offset of the two neighbour runs around the optimum (0: none).
    toss : float, optional
        [m/s] TOSS; default: :func:`scenario_toss` of the scenario.
    at_toss_cdps : sequence of float
        [m] CDPs whose CTO distances give the spread at V_LO >= TOSS.
    keep_history : bool
        Keep the time histories of every run (in ``runs``).

    The runs share their ground roll (:class:`mjroll.forking.CdpForks`: up to V_LO the CDP
    changes nothing); each is the run from brake release, bit for bit.

    Returns
    -------
    dict
        SI: ``liftoff_speed``, ``toss``, ``regime`` (``"below_toss"`` /
        ``"at_or_above_toss"``), ``status`` (``ok`` / ``inconclusive`` / ``failed``),
        ``optimal_cdp_height`` [m], ``cto_distance`` [m], ``min_wheel_height`` [m] and
        ``min_wheel_height_wheel`` of the optimum run (None when failed), ``bracket``
        ([m] final (lower, upper) CDPs, below TOSS), ``neighbours`` (runs at the optimum
        -/+ ``neighbour``), ``neighbours_longer`` (both neighbours need more distance, or
        fail; None when not run), ``spread_runs``, ``cto_spread`` [m] and
        ``cto_spread_fraction`` (at/above TOSS), ``notes`` (list of str), ``runs`` (every run,
        in the order flown) and ``n_runs``.
    """
    v = float(liftoff_speed)
    if not (math.isfinite(v) and v > 0):
        raise OptimizeError(f"liftoff speed {v!r} m/s: must be a positive number")
    if not (0 < lo < hi) or not tol > 0:
        raise OptimizeError(f"CDP bracket {lo / FT:g}-{hi / FT:g} ft, tol {tol / FT:g} ft: need "
                            f"0 < lo < hi and tol > 0")
    toss = scenario_toss(base_scenario, v) if toss is None else float(toss)
    runs = []
    cache = {}

    forks = forking.CdpForks(_scenario(base_scenario, v, 0.5 * (lo + hi)))

    def evaluate(h):
        key = round(float(h), 9)
        if key not in cache:
            r = cto_run(base_scenario, v, float(h), keep_history=keep_history, forks=forks)
            cache[key] = r
            runs.append(r)
        return cache[key]

    if v < toss:
        res = _below_toss(lo, hi, tol, neighbour, evaluate)
    else:
        res = _at_toss(evaluate, at_toss_cdps)
    out = {
        "liftoff_speed": v, "toss": toss, "regime": res["regime"], "status": None,
        "optimal_cdp_height": None, "cto_distance": None, "min_wheel_height": None,
        "min_wheel_height_wheel": None, "bracket": res.get("bracket"),
        "neighbours": res.get("neighbours", []), "neighbours_longer": None,
        "spread_runs": res.get("spread_runs"), "cto_spread": res.get("cto_spread"),
        "cto_spread_fraction": res.get("cto_spread_fraction"), "notes": list(res["notes"]),
    }
    best = res.get("best")
    if res.get("status") == "failed" or best is None:
        out["status"] = "failed"
    else:
        out["optimal_cdp_height"] = best["cdp_height"]
        out["cto_distance"] = best["cto_distance"]
        out["min_wheel_height"] = best["min_wheel_height"]
        out["min_wheel_height_wheel"] = best["min_wheel_height_wheel"]
        status = "ok"
        if res["regime"] == "below_toss":
            if _ambiguous_lowest_point(best):
                status = "inconclusive"
                m = best["local_minima"]
                out["notes"].append("lowest point not identifiable: local minima of the wheel "
                                    "height at " + ", ".join(f"{x / FT:.1f}" for x in m[:4])
                                    + f" ft (within {MINIMA_NEAR / FT:g} ft)")
            ok, why = _monotone(runs)
            if not ok:
                status = "inconclusive"
                out["notes"].append(f"bracket not monotone: {why}")
            if out["neighbours"]:
                d0 = best["cto_distance"]
                out["neighbours_longer"] = all(
                    n["cto_distance"] is None or n["cto_distance"] > d0
                    for n in out["neighbours"])
        out["status"] = status
    out["runs"] = runs if keep_history else [_summary_run(r) for r in runs]
    out["n_runs"] = len(runs)
    return out


# --------------------------------------------------------------------------------------------
# optimal liftoff speed
# --------------------------------------------------------------------------------------------


def cto_job(args):
    """``cto_run(*args)``: a picklable job for :func:`map_jobs` (args: base, V_LO, H_CDP)."""
    return cto_run(*args)


def _optimal_cdp_job(args):
    base, v, kwargs = args
    return optimal_cdp(base, v, **kwargs)


def _pick_optimum(points, toss):
    """The best ok point below TOSS and at/above TOSS, the shorter flagged ``overall``."""
    best = []
    for below in (True, False):
        cands = [p for p in points if p["status"] == "ok" and p["cto_distance"] is not None
                 and (p["liftoff_speed"] < toss) == below]
        if cands:
            p = min(cands, key=lambda q: q["cto_distance"])
            best.append({"liftoff_speed": p["liftoff_speed"],
                         "optimal_cdp_height": p["optimal_cdp_height"],
                         "cto_distance": p["cto_distance"], "status": p["status"],
                         "regime": "below_toss" if below else "at_or_above_toss",
                         "overall": False})
    if best:
        min(best, key=lambda q: q["cto_distance"])["overall"] = True
    return best


def optimize_liftoff_speed(base_scenario, speeds, *, workers=None, progress=True,
                           include_toss=True, run_options=None, **cdp_kwargs) -> dict:
    """Optimal CDP and CTO distance for each liftoff speed, and the optimal liftoff speed(s).

    Parameters
    ----------
    base_scenario : str, os.PathLike or mjroll.config.Scenario
        A ``continued_takeoff`` scenario.
    speeds : sequence of float
        Liftoff speeds [m/s].
    workers : int, optional
        Processes of the pool (default: all cores); 1 runs in this process.
    progress : bool
        Print a progress line per finished speed on stderr.
    include_toss : bool
        Add TOSS to the speeds when they span it (lowest < TOSS < highest) but do not hold
        it (within 0.01 kt): the optimum at or above TOSS is at TOSS (module docstring).
    run_options : dict, optional
        Passed to :func:`map_jobs` (a resumable results file, the progress bar; see there).
        The jobs are ``(base, liftoff_speed, cdp_kwargs)`` tuples.
    **cdp_kwargs
        Passed to :func:`optimal_cdp` (``lo``, ``hi``, ``tol``, ``neighbour``, ...).

    Returns
    -------
    dict
        SI: ``points`` (per speed, ascending: ``liftoff_speed``, ``optimal_cdp_height``,
        ``cto_distance``, ``status``, plus ``regime``, ``min_wheel_height``, ``bracket``,
        ``neighbours_longer``, ``cto_spread_fraction``, ``notes``, ``n_runs``), ``optimum``
        (the best ``ok`` point below TOSS and the best at/above TOSS, each with ``overall``
        True for the shorter), ``details`` (the full :func:`optimal_cdp` results), ``toss``
        [m/s], ``toss_added`` (bool: TOSS was not among the speeds and was added) and
        ``wall_time`` [s].
    """
    speeds = sorted(float(v) for v in speeds)
    if not speeds:
        raise OptimizeError("no liftoff speeds given")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise OptimizeError(f"--workers {workers!r}: must be a whole number of at least 1")
    t0 = time.perf_counter()
    toss = cdp_kwargs.pop("toss", None)
    if toss is None:
        toss = scenario_toss(base_scenario, speeds[0])
    toss_added = (include_toss and speeds[0] < toss < speeds[-1]
                  and all(abs(v - toss) > TOSS_MATCH for v in speeds))
    if toss_added:
        speeds = sorted(speeds + [float(toss)])
    if not isinstance(base_scenario, (str, os.PathLike)):
        job_base = base_scenario
    else:
        job_base = str(_scenario_path(base_scenario))
    jobs = [(job_base, v, dict(cdp_kwargs, toss=toss)) for v in speeds]

    def show(done, total):
        if progress:
            print(f"mjroll optimize: {done}/{total} liftoff speeds done "
                  f"({time.perf_counter() - t0:.0f} s)", file=sys.stderr, flush=True)

    details = map_jobs(_optimal_cdp_job, jobs, workers=workers, progress=show,
                       job_cpu_s=8 * TAKEOFF_CPU, **(run_options or {}))
    keys = ("liftoff_speed", "optimal_cdp_height", "cto_distance", "status", "regime",
            "min_wheel_height", "min_wheel_height_wheel", "bracket", "neighbours_longer",
            "cto_spread_fraction", "notes", "n_runs")
    points = [{k: d.get(k) for k in keys} for d in details]
    return {"points": points, "optimum": _pick_optimum(points, toss), "details": details,
            "toss": toss, "toss_added": toss_added, "wall_time": time.perf_counter() - t0}
