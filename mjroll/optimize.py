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
run on :mod:`mjroll.executor` (all cores; Ctrl-C stops the workers at once). With ``--out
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

import argparse
import dataclasses
import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

from mjroll import units

__all__ = [
    "CTO_HEIGHT", "OptimizeError", "cto_run", "optimal_cdp", "optimize_liftoff_speed",
    "map_jobs", "cto_job", "scenario_toss", "parse_speed_range", "points_for_output",
    "points_file", "run_fingerprint", "POINTS_FILE", "SUMMARY_FILE", "register", "command",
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
TOSS_MATCH = 0.01 * KT
"""[m/s] a liftoff speed this close to TOSS counts as TOSS (no TOSS is added then)."""

STATUSES = ("ok", "inconclusive", "failed")
_HISTORY_KEYS = ("time", "x", "tas", "climb_rate", "wheel_height_left", "wheel_height_right",
                 "wheel_height_tail", "phase")


from mjroll.errors import InputDataError  # noqa: E402 (the one input-error base)


class OptimizeError(InputDataError):
    """Bad input to the optimisation (one line naming the argument, value and what is allowed)."""


# --------------------------------------------------------------------------------------------
# one continued takeoff
# --------------------------------------------------------------------------------------------


def _scenario_path(base):
    """Path of a scenario given as a path or a built-in name."""
    from mjroll import config

    p = Path(base)
    if p.suffix in (".yaml", ".yml") or p.exists() or "/" in str(base):
        return p
    return config.builtin_scenario_path(str(base))


def _scenario(base, liftoff_speed, cdp_height):
    """The base scenario with V_LO and H_CDP set (SI in, validated Scenario out)."""
    from mjroll import config

    if isinstance(base, config.Scenario):
        proc = dataclasses.replace(base.procedure, liftoff_speed=float(liftoff_speed),
                                   cdp_height=float(cdp_height))
        scenario = dataclasses.replace(base, procedure=proc)
    else:
        scenario = config.load_scenario(_scenario_path(base), overrides=[
            f"procedure.liftoff_speed_kt={float(liftoff_speed) / KT:.10g}",
            f"procedure.cdp_height_ft={float(cdp_height) / FT:.10g}",
        ])
    if scenario.procedure.kind != "continued_takeoff":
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
        from the trim (as :class:`mjroll.sim.Takeoff` does).
    """
    scenario = _scenario(base, liftoff_speed, 100.0 * FT)
    if scenario.procedure.toss is not None:
        return float(scenario.procedure.toss)
    from mjroll import sim
    from mjroll.flight import Flight

    vehicle = sim.build_vehicle(scenario)
    flight = Flight(vehicle, scenario.environment)
    return float(sim.Takeoff(scenario, vehicle, flight).plan.toss)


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
    from mjroll import sim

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
        low = np.fmin(np.fmin(h["wheel_height_left"], h["wheel_height_right"]),
                      h["wheel_height_tail"])[int(oei[0]):]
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
        out["history"] = {k: h[k] for k in _HISTORY_KEYS}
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


def _summary_run(run):
    """The fields of a run kept in an optimal_cdp result (no history)."""
    return {k: v for k, v in run.items() if k != "history"}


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
    from mjroll.forking import CdpForks

    forks = CdpForks(_scenario(base_scenario, v, 0.5 * (lo + hi)))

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


def map_jobs(func, jobs, workers=None, progress=None, **options):
    """Run ``func(job)`` for every job on :func:`mjroll.executor.run_jobs`.

    In this process with one worker, else on a local process pool (orphan-free workers;
    Ctrl-C stops them at once).

    Parameters
    ----------
    func : callable
        A module-level (picklable) function.
    jobs : list
        Its arguments, one per call.
    workers : int, optional
        Processes (default: the cores this process may use, never more than the jobs);
        1 runs here.
    progress : callable, optional
        Called as ``progress(done, total)`` after each job run (not for jobs resumed from
        a results file).
    **options
        Passed to :func:`mjroll.executor.run_jobs`: ``results`` (a
        :class:`mjroll.executor.ResultsFile`), ``scheduler``, ``label``, ``unit``, and
        ``bar`` (its ``progress``: True, None = on a terminal, False; default False).

    Returns
    -------
    list
        The results, in the order of ``jobs``.
    """
    from mjroll import executor

    jobs = list(jobs)
    done = [0]

    def on_result(_index, _value):
        done[0] += 1
        if progress:
            progress(done[0], len(jobs))

    bar = options.pop("bar", False)
    return executor.run_jobs(func, jobs, workers=workers, on_result=on_result, progress=bar,
                             **options)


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
                       **(run_options or {}))
    keys = ("liftoff_speed", "optimal_cdp_height", "cto_distance", "status", "regime",
            "min_wheel_height", "min_wheel_height_wheel", "bracket", "neighbours_longer",
            "cto_spread_fraction", "notes", "n_runs")
    points = [{k: d.get(k) for k in keys} for d in details]
    return {"points": points, "optimum": _pick_optimum(points, toss), "details": details,
            "toss": toss, "toss_added": toss_added, "wall_time": time.perf_counter() - t0}


# --------------------------------------------------------------------------------------------
# edge units and CLI
# --------------------------------------------------------------------------------------------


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
    from mjroll.outputs import json_safe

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
    from mjroll.outputs import json_safe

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

    from mjroll import executor, outputs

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


def register(subparsers) -> argparse.ArgumentParser:
    """Add ``mjroll optimize`` to ``parser.add_subparsers()``; returns its sub-parser."""
    p = subparsers.add_parser(
        "optimize", help="optimal CDP height per liftoff speed and the optimal liftoff speed",
        description="For each liftoff speed the optimal CDP height, then the best liftoff "
                    "speed. --objective cto (the paper's, default): below TOSS the CDP whose "
                    "path is tangent to 35 ft, at/above TOSS the CDP at 35 ft, and the "
                    "shortest continued-takeoff distance (Fig. 9). --objective runway: the "
                    "CDP with the shortest required runway of a Category A takeoff (the "
                    "longer of the rejected and the continued takeoff over every failure "
                    "point, FAR 29.53-29.62), balanced where the two cross.")
    p.add_argument("scenario", nargs="?", metavar="SCENARIO",
                   help="scenario file or built-in name (default: paper_fig5 for cto, "
                        "category_a for runway; runway takes a continued_takeoff too)")
    p.add_argument("--objective", default="cto", metavar="{cto,runway}",
                   help="cto: shortest continued-takeoff distance (default); runway: "
                        "shortest required runway (rejected or continued)")
    p.add_argument("--liftoff-speeds-kt", required=True, metavar="START:STOP:STEP",
                   help="liftoff speeds [kt], STOP included, e.g. 30:75:5")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key, as for 'mjroll run' (repeatable; not the "
                        "liftoff speed or CDP height, which the optimisation sets)")
    p.add_argument("--out", metavar="DIR",
                   help=f"write each finished speed to DIR/{POINTS_FILE} at once and the "
                        f"summary to DIR/{SUMMARY_FILE} (runway: also the figure "
                        f"DIR/{RUNWAY_FIGURE})")
    p.add_argument("--resume", action="store_true",
                   help=f"continue an interrupted run: skip the speeds already in "
                        f"DIR/{POINTS_FILE} (needs --out)")
    p.add_argument("--workers", type=int, metavar="N",
                   help="worker processes (default: all cores; 1 runs in-process)")
    p.add_argument("--scheduler", metavar="ADDR",
                   help="a Dask scheduler address to run the speeds on instead of --workers")
    p.add_argument("--grid-only", action="store_true",
                   help="fly only the speeds given: do not add TOSS when they span it")
    g = p.add_argument_group("runway objective search (coarser is faster)")
    g.add_argument("--cdp-scan-ft", metavar="H1,H2,...",
                   help="CDP heights [ft] flown first, 15 to 300, the searched range is "
                        "theirs (default: 15,25,35,50,70,95,125,160,200,250,300)")
    g.add_argument("--cdp-tol-ft", type=float, metavar="FT",
                   help="final bracket on the optimal CDP height [ft] (default 2)")
    g.add_argument("--spacing-s", type=float, metavar="S",
                   help="failure points of the check at the optimum every S seconds "
                        "(default 1)")
    g.add_argument("--dense-spacing-s", type=float, metavar="S",
                   help="... and every S seconds near the CDP (default 0.25)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(func=command)
    return p


_SET_BY_OPTIMISATION = ("procedure.liftoff_speed", "procedure.cdp_height")


def _check_set(items) -> list[str]:
    out = []
    for item in items or ():
        key = str(item).split("=", 1)[0].strip()
        if key.startswith(_SET_BY_OPTIMISATION):
            raise OptimizeError(f"--set {item}: the optimisation sets the liftoff speed and the "
                                f"CDP height itself; give the speeds with --liftoff-speeds-kt")
        out.append(str(item))
    return out


_RUNWAY_OPTIONS = ("cdp_scan_ft", "cdp_tol_ft", "spacing_s", "dense_spacing_s")


def _check_objective(args) -> str:
    objective = args.objective
    if objective not in OBJECTIVES:
        raise OptimizeError(f"--objective {objective!r}: allowed: {', '.join(OBJECTIVES)}")
    if objective != "runway":
        for name in _RUNWAY_OPTIONS:
            if getattr(args, name, None) is not None:
                raise OptimizeError(f"--{name.replace('_', '-')}: a setting of the runway "
                                    f"search; it needs --objective runway")
    if args.workers is not None and args.scheduler is not None:
        raise OptimizeError("give --workers or --scheduler, not both")
    return objective


def _in_range(option, value, lo, hi, unit):
    if not (math.isfinite(value) and lo <= value <= hi):
        raise OptimizeError(f"{option} {value:g}: allowed {lo:g} to {hi:g} {unit}")
    return value


def _runway_search(args) -> dict:
    """The keyword arguments of :func:`mjroll.runway.optimal_cdp_for_runway` the command
    line sets (SI); the defaults are the module's."""
    from mjroll import runway

    search = {}
    if args.cdp_scan_ft is not None:
        bad = OptimizeError(f"--cdp-scan-ft {args.cdp_scan_ft!r}: expected at least two "
                            f"comma-separated heights from {runway.MIN_CDP / FT:g} to 300 ft, "
                            f"e.g. 35,70,125")
        try:
            heights = sorted({float(h) for h in args.cdp_scan_ft.split(",") if h.strip()})
        except ValueError:
            raise bad from None
        if len(heights) < 2 or not all(math.isfinite(h) and runway.MIN_CDP / FT - 1e-9 <= h
                                       <= 300.0 for h in heights):
            raise bad
        search["scan"] = tuple(h * FT for h in heights)
        search["lo"], search["hi"] = heights[0] * FT, heights[-1] * FT
    if args.cdp_tol_ft is not None:
        search["tol"] = _in_range("--cdp-tol-ft", args.cdp_tol_ft, 0.1, 100.0, "ft") * FT
    if args.spacing_s is not None:
        search["spacing"] = _in_range("--spacing-s", args.spacing_s, 0.1, 10.0, "s")
    if args.dense_spacing_s is not None:
        search["dense_spacing"] = _in_range("--dense-spacing-s", args.dense_spacing_s, 0.05,
                                            10.0, "s")
    return search


def command(args) -> int:
    """Run ``mjroll optimize`` from parsed arguments.

    With ``--out DIR`` each finished liftoff speed is appended to ``DIR/points.jsonl`` at
    once (:func:`points_file`) and the summary is written to ``DIR/optimize.json`` at the
    end (atomically), with ``--objective runway`` also the figure
    ``DIR/runway_optimum.png``; ``--resume`` skips the speeds already in
    ``DIR/points.jsonl``. Ctrl-C stops the workers at once and keeps the finished speeds.
    The input and the output folder are checked before anything is flown.

    Returns
    -------
    int
        0 when every speed has a result (whatever its status); 2 for bad input or an
        unusable output (one line ``mjroll: error: ...`` on stderr); 1 when a worker died.
        Ctrl-C raises ``KeyboardInterrupt`` for ``mjroll.cli.main`` (status 130).
    """
    from mjroll import config, executor, outputs, runway

    debug = getattr(args, "debug", False)
    out_dir = None
    try:
        objective = _check_objective(args)
        speeds = parse_speed_range(args.liftoff_speeds_kt)
        overrides = _check_set(args.set)
        path = _scenario_path(args.scenario or DEFAULT_SCENARIOS[objective])
        scenario = config.load_scenario(path, overrides=overrides)
        search = _runway_search(args) if objective == "runway" else {}
        if args.resume and not args.out:
            raise OptimizeError("--resume needs --out DIR (the folder of the run to resume)")
        if args.out:
            out_dir = outputs.prepare_dir(args.out)
            if (out_dir / POINTS_FILE).exists() and not args.resume:
                raise OptimizeError(f"{out_dir / POINTS_FILE}: exists; use --resume to continue "
                                    f"that run, or another --out")
        prov = outputs.provenance(scenario, overrides=overrides)
        if objective == "runway":
            scenario = runway.category_a_scenario(scenario)
            toss = runway.scenario_toss(scenario, speeds[0])
            fingerprint_search = dict(search, objective="runway", toss=toss)
        else:
            # Without --set the scenario file is flown as before; with it the loaded scenario.
            base = scenario if overrides else path
            toss = scenario_toss(base, speeds[0])
            fingerprint_search = {"toss": toss}
        run_options = {"bar": False if (args.quiet or args.json) else None,
                       "label": "optimize", "unit": "liftoff speeds"}
        if args.scheduler:
            run_options["scheduler"] = args.scheduler
        if out_dir is not None:
            run_options["results"] = points_file(out_dir, run_fingerprint(prov, fingerprint_search),
                                                 prov, resume=args.resume, objective=objective)
        try:
            if objective == "runway":
                result = runway.optimize_runway(scenario, speeds, workers=args.workers,
                                                toss=toss, include_toss=not args.grid_only,
                                                run_options=run_options, **search)
            else:
                result = optimize_liftoff_speed(base, speeds, workers=args.workers,
                                                progress=False, include_toss=not args.grid_only,
                                                run_options=run_options, toss=toss)
        except KeyboardInterrupt:
            if out_dir is not None:
                try:
                    done = len(executor.read_jsonl(out_dir / POINTS_FILE))
                except (executor.ResultsFileError, OSError):
                    done = "?"
                print(f"mjroll optimize: interrupted; {done} finished speeds are in "
                      f"{out_dir / POINTS_FILE}: rerun with --resume", file=sys.stderr)
            raise
    except (OptimizeError, runway.RunwayError, config.ScenarioError, outputs.OutputError,
            executor.ResultsFileError, executor.ExecutorError, executor.WorkerError) as err:
        hint = "; the finished speeds are kept: rerun with --resume" if out_dir else ""
        return executor.command_error(err, debug=debug, hint=hint)
    if objective == "runway":
        out = runway_points_for_output(result)
        out["recognition_time_s"] = scenario.engine_failure.recognition_time
    else:
        out = points_for_output(result)
    out["provenance"] = prov
    if out_dir is not None:
        try:
            outputs.atomic_write_text(out_dir / SUMMARY_FILE,
                                      json.dumps(out, indent=2, allow_nan=False) + "\n")
            if objective == "runway":
                from mjroll.plots import plot_runway_optimum

                plot_runway_optimum(result, out_dir / RUNWAY_FIGURE)
        except outputs.OutputError as err:
            print(f"mjroll: error: {err}", file=sys.stderr)
            return 2
    if args.json:
        json.dump(out, sys.stdout, allow_nan=False)
        sys.stdout.write("\n")
        return 0
    if objective == "runway":
        _print_runway(out, path, out_dir)
        return 0
    added = ("; added to the speeds: the optimum at or above TOSS is at TOSS"
             if out["toss_added"] else "")
    print(f"mjroll optimize: {path} (TOSS {out['toss_kt']:.1f} kt{added})")
    print(f"  {'V_LO [kt]':>9}  {'CDP [ft]':>8}  {'CTO [ft]':>8}  status")
    for p in out["points"]:
        cdp = "-" if p["optimal_cdp_height_ft"] is None else f"{p['optimal_cdp_height_ft']:.1f}"
        cto = "-" if p["cto_distance_ft"] is None else f"{p['cto_distance_ft']:.0f}"
        print(f"  {p['liftoff_speed_kt']:9.1f}  {cdp:>8}  {cto:>8}  {p['status']}")
    for o in out["optimum"]:
        tag = " (shortest)" if o["overall"] else ""
        print(f"  optimum {o['regime']}: {o['liftoff_speed_kt']:.1f} kt, CDP "
              f"{o['optimal_cdp_height_ft']:.1f} ft, CTO {o['cto_distance_ft']:.0f} ft{tag}")
    if out_dir is not None:
        print(f"  wrote {out_dir / SUMMARY_FILE} and {out_dir / POINTS_FILE}")
    print(f"  ({out['wall_time_s']:.0f} s wall)")
    return 0


def _print_runway(out, path, out_dir) -> None:
    """The table of ``mjroll optimize --objective runway`` (from its JSON form)."""
    def f(value, spec):
        return "-" if value is None else format(value, spec)

    added = "; added to the speeds" if out["toss_added"] else ""
    print(f"mjroll optimize --objective runway: {path} (TOSS {f(out['toss_kt'], '.1f')} kt"
          f"{added}; recognition time {out['recognition_time_s']:g} s)")
    print(f"  {'V_LO [kt]':>9}  {'CDP [ft]':>8}  {'RTO [ft]':>8}  {'CTO [ft]':>8}  "
          f"{'runway [ft]':>11}  {'limited by':<10}  status")
    for p in out["points"]:
        print(f"  {p['liftoff_speed_kt']:9.1f}  {f(p['optimal_cdp_height_ft'], '8.1f')}  "
              f"{f(p['rto_distance_ft'], '8.0f')}  {f(p['cto_distance_ft'], '8.0f')}  "
              f"{f(p['required_runway_ft'], '11.0f')}  {p['limited_by'] or '-':<10}  "
              f"{p['status']}")
    for p in out["points"]:
        for note in p["notes"]:
            print(f"  note {p['liftoff_speed_kt']:.1f} kt: {note}")
    o = out["optimum"]
    if o is None:
        print("  no optimum: no liftoff speed has a safe procedure")
    else:
        how = ("balanced: the rejected and the continued takeoff need the same distance"
               if o["balanced"] else
               f"not balanced: the {'continued' if o['limited_by'] == 'cto' else 'rejected'}"
               f" takeoff sets it")
        print(f"  optimum: {o['liftoff_speed_kt']:.1f} kt, CDP {o['optimal_cdp_height_ft']:.1f} "
              f"ft, required runway {o['required_runway_ft']:.0f} ft (RTO "
              f"{o['rto_distance_ft']:.0f} ft, CTO {o['cto_distance_ft']:.0f} ft; {how})")
    if out_dir is not None:
        print(f"  wrote {out_dir / SUMMARY_FILE}, {out_dir / POINTS_FILE} and "
              f"{out_dir / RUNWAY_FIGURE}")
    print(f"  ({out['wall_time_s']:.0f} s wall)")
