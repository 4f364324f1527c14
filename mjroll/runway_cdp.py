"""The CDP and liftoff speed with the shortest required runway: the critical pair at a CDP
height, the search over heights (:func:`optimal_cdp_for_runway`) and over liftoff speeds
(:func:`optimize_runway`).

Part of :mod:`mjroll.runway` (its docstring has the method, "Optimisation for the runway").
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from mjroll import executor, forking, speeds as speeds_, units
from mjroll.runway_required import (
    FAILURE_POINT_CPU, _chunks, _load, _workers, category_a_scenario, decision_boundary, DENSE_SPACING, fly_failure,
    point_from_result, required_runway, RunwayError, SPACING, SUCCESS_OUTCOMES,
)

__all__ = ["MIN_CDP", "CDP_SCAN", "BALANCE_TOL", "critical_pair", "optimal_cdp_for_runway",
           "scenario_toss", "optimize_runway"]

FT, KT = units.FT, units.KT

MIN_CDP = 15.0 * FT
"""[m] lowest decision point searched for the runway objective (FAR 29.59: a continued
takeoff from a TDP above 15 ft may not descend below 15 ft)."""
CDP_SCAN = tuple(h * FT for h in (15, 25, 35, 50, 70, 95, 125, 160, 200, 250, 300))
"""[m] decision-point heights flown first; the optimum is then refined between neighbours."""
BALANCE_TOL = 2.0 * FT
"""[m] width of the final bracket on the CDP height of the optimum (balanced or CTO)."""



def critical_pair(scenario, t_reach=None, forks=None) -> dict:
    """The two critical failures of a decision point: the last rejected one (the highest,
    fastest reject: the longest RTO) and the first continued one (failed at the engine
    failure point, recognised at the CDP: the critical CTO of FAR 29.59-29.61). Flown as
    forks of the scenario's shared path (``forks``, built when not given; ``t_reach``, when
    it reaches the CDP, is read from it when not given).

    Returns
    -------
    dict
        ``rto`` and ``cto`` (point dicts of :func:`point_from_result`, None when there is no
        such failure), ``boundary`` (:func:`decision_boundary`), ``t_reach`` [s].
    """
    if forks is None:
        forks = forking.FailureForks(scenario)
    if t_reach is None:
        t_reach = forks.cdp_time()
    if t_reach is None:
        return {"rto": None, "cto": None, "boundary": None, "t_reach": None}
    b = decision_boundary(scenario, t_reach, forks=forks)
    pts = {}
    for key, role in (("reject_time", "last_reject"), ("continue_time", "first_continue")):
        t = b[key]
        if t is None:
            pts[role] = None
            continue
        result = forks.fly("time", t)
        pts[role] = (fly_failure((scenario, "time", t)) if result is None
                     else point_from_result(result, "time", t))
        pts[role]["critical"] = role
    return {"rto": pts["last_reject"], "cto": pts["first_continue"], "boundary": b,
            "t_reach": t_reach}


def _pair_at(cdp_forks, scenario, cdp):
    """The critical pair of CDP height ``cdp`` [m], its shared path forked from the ground
    roll of ``cdp_forks`` (:class:`mjroll.forking.CdpForks`)."""
    proc = dataclasses.replace(scenario.procedure, cdp_height=float(cdp))
    sc = dataclasses.replace(scenario, procedure=proc)
    forks = forking.FailureForks(sc, simulation=cdp_forks.start(float(cdp)))
    return dict(critical_pair(sc, forks=forks), cdp_height=float(cdp))


def _heights_job(args):
    """The critical pairs of several CDP heights (a picklable job): ``(scenario, heights)``
    -> a list of ``{"cdp_height", "t_reach", "rto", "cto", "boundary"}``. The gains are
    scheduled from liftoff to the CDP, so each height has its own all-engines path; they
    share the ground roll (:class:`mjroll.forking.CdpForks`)."""
    scenario, heights = args
    cf = forking.CdpForks(scenario)
    return [_pair_at(cf, scenario, h) for h in heights]


def _needed(point):
    """The distance a failure point needs [m], None when it is not a stop or a success."""
    return point["distance_needed"] if point and point["outcome"] in SUCCESS_OUTCOMES else None


def optimal_cdp_for_runway(base, liftoff_speed, *, toss=None, lo=MIN_CDP, hi=300.0 * FT,
                           scan=CDP_SCAN, tol=BALANCE_TOL, verify=True, spacing=SPACING,
                           dense_spacing=DENSE_SPACING, map_jobs=None, workers=None) -> dict:
    """The decision point (CDP height) that minimises the required runway at one liftoff speed.

    For a CDP height H the two critical failures are found by :func:`critical_pair`: the
    last rejected one gives ``RTO(H)``, which grows with H (a higher, faster reject), and
    the first continued one (failed a recognition time before the CDP) gives ``CTO(H)``,
    which falls with H while the path after the failure dips below 35 ft and grows once it
    no longer does. A height whose critical continue ends below 15 ft or in any other
    failure, or whose critical reject does not stop, is unsafe. The required runway of H is
    ``max(RTO(H), CTO(H))``. The search, the same at every liftoff speed:

    1. the heights of ``scan`` within ``[lo, hi]`` are flown (in parallel);
    2. the CTO-optimal height ``H_t`` (lowest safe CTO) is refined by a golden-section
       search between its scan neighbours to ``tol``;
    3. if ``RTO(H_t) <= CTO(H_t)`` the continued takeoff sets the runway and ``H_t`` is the
       optimum (``limited_by = "cto"``, not balanced);
    4. otherwise the balanced CDP, where ``RTO(H) = CTO(H)``, is bisected below ``H_t`` to
       ``tol`` (``"balanced"``); if the reject is longer even at the lowest safe height,
       that height is the optimum (``"rto"``: the lowest CDP from which the continued
       takeoff is safe, found by bisection).

    The optimum is then checked with the whole failure grid (:func:`required_runway`), whose
    required runway is the reported one.

    Parameters
    ----------
    base : str, os.PathLike or mjroll.config.Scenario
        A ``continued_takeoff`` or ``category_a_takeoff`` scenario.
    liftoff_speed : float
        [m/s] V_LO.
    lo, hi : float
        [m] the CDP heights searched; ``scan`` [m] the heights flown first (those in
        ``[lo, hi]``); ``tol`` [m] the final bracket of the refinements.
    verify : bool
        Fly the whole failure grid at the optimum; ``spacing`` and ``dense_spacing`` [s] are
        its spacings (:func:`failure_times`).
    map_jobs : callable, optional
        How the batches of heights and failure points run (default
        :func:`mjroll.executor.map_jobs` on all cores).

    Returns
    -------
    dict
        SI: ``liftoff_speed``, ``toss``, ``optimal_cdp_height``, ``rto_distance``,
        ``cto_distance`` (the critical pair at the optimum), ``required_runway`` (from the
        whole grid when ``verify``, else the larger critical case), ``balanced`` (bool),
        ``limited_by`` (``"rto"``/``"cto"``/``"balanced"``), ``status`` (``ok``; ``unsafe``
        when a failure point at the optimum ends in a failure; ``not_possible`` when no
        height flown has both a stopped reject and a successful continue; ``failed``), ``heights`` (every height flown: its critical pair), ``grid`` (the
        verification), ``notes``.
    """
    scenario = category_a_scenario(_load(base))
    v = float(liftoff_speed)
    proc = dataclasses.replace(scenario.procedure, liftoff_speed=v)
    scenario = dataclasses.replace(scenario, procedure=proc)
    if toss is None:
        toss = speeds_.scenario_toss(_as_continued(scenario))
    out = {"liftoff_speed": v, "toss": toss, "optimal_cdp_height": None, "rto_distance": None,
           "cto_distance": None, "required_runway": None, "balanced": False, "limited_by": None,
           "status": "failed", "heights": [], "grid": None, "notes": []}
    # a batch of heights is 2-6 of them, each a critical pair (~10 failure points flown)
    n_workers = _workers(workers, 4, 10 * FAILURE_POINT_CPU)
    cache = {}
    local = []   # the ground roll shared by the heights flown here (CdpForks), built once

    def at(heights):
        """The critical pair of each height, flown once: a batch of several heights as
        interleaved chunks on the workers, a single one here."""
        todo = []
        for hgt in heights:
            key = round(float(hgt), 4)
            if key not in cache and key not in [round(h, 4) for h in todo]:
                todo.append(float(hgt))
        if len(todo) > 1 and n_workers > 1:
            run = map_jobs or executor.map_jobs
            chunks = _chunks(todo, n_workers)
            for res in run(_heights_job, [(scenario, c) for c in chunks], workers=n_workers):
                for r in res:
                    cache[round(r["cdp_height"], 4)] = r
        else:
            if not local:
                local.append(forking.CdpForks(scenario))
            for hgt in todo:
                cache[round(hgt, 4)] = _pair_at(local[0], scenario, hgt)
        return [cache[round(float(h), 4)] for h in heights]

    def cto(hgt):
        c = _needed(at([hgt])[0]["cto"])
        return math.inf if c is None else c

    def rto(hgt):
        r = _needed(at([hgt])[0]["rto"])
        return math.inf if r is None else r

    grid = [h for h in scan if lo - 1e-9 <= h <= hi + 1e-9]
    at(grid)
    ctos = [cto(h) for h in grid]
    if not any(math.isfinite(c) for c in ctos):
        out["notes"].append("no decision point from "
                            f"{lo / FT:.0f} to {hi / FT:.0f} ft gives a safe continued takeoff")
        out["heights"] = _heights_list(cache)
        return out
    # 2. the CTO-optimal height: golden section between the best scan point's neighbours
    i = int(np.argmin(ctos))
    a = grid[max(i - 1, 0)]
    b = grid[min(i + 1, len(grid) - 1)]
    h_t = _golden_min(cto, a, b, tol, best=grid[i])
    r_t, c_t = rto(h_t), cto(h_t)
    if r_t <= c_t:
        h_opt, limited = h_t, "cto"
        out["notes"].append(f"the continued takeoff sets the runway at the CTO-optimal CDP "
                            f"({h_t / FT:.0f} ft): the longest reject there "
                            f"({r_t / FT:.0f} ft) is shorter, so there is no balanced point")
    else:
        # 4. below h_t the reject shortens and the continue lengthens (or becomes unsafe)
        below = [h for h in grid if h < h_t]
        a = None
        for h in reversed(below):          # highest scan height with RTO <= CTO
            if rto(h) <= cto(h):
                a = h
                break
        if a is not None:
            b = min([h for h in grid if h > a and h <= h_t] + [h_t])
            while b - a > tol:
                m = 0.5 * (a + b)
                if rto(m) <= cto(m):
                    a = m
                else:
                    b = m
            # the lower end has RTO <= CTO, the upper RTO > CTO. Either the two cross (both
            # finite on both ends: balanced, take the shorter runway), or one side stops
            # being safe across the bracket (an unsafe case counts as infinitely long),
            # which is a safety limit and not a balance.
            if not math.isfinite(cto(a)):
                h_opt, limited = b, "rto"
                if math.isfinite(rto(b)):      # else neither is safe: said below
                    out["notes"].append(
                        f"the rejected takeoff is longer than the continued one at every safe "
                        f"CDP down to {b / FT:.0f} ft, the lowest from which the continued "
                        f"takeoff is safe: no balanced point")
            elif not math.isfinite(rto(b)):
                h_opt, limited = a, "cto"
                out["notes"].append(
                    f"the continued takeoff is longer than the rejected one at every CDP up "
                    f"to {a / FT:.0f} ft, the highest from which the reject stops safely: no "
                    f"balanced point")
            else:
                h_opt = min((a, b), key=lambda h: max(rto(h), cto(h)))
                limited = "balanced"
                out["balanced"] = True
        else:
            # RTO > CTO wherever the continue is safe: the lowest safe CDP is the optimum
            safe = [h for h in grid if math.isfinite(cto(h)) and h <= h_t] or [h_t]
            b = min(safe)
            unsafe = [h for h in grid if h < b]
            a = max(unsafe) if unsafe else None
            if a is not None:
                while b - a > tol:
                    m = 0.5 * (a + b)
                    if math.isfinite(cto(m)):
                        b = m
                    else:
                        a = m
            h_opt, limited = b, "rto"
            # with no unsafe height below, b is the lowest height searched, not a safety limit
            where = ("the lowest from which the continued takeoff is safe" if a is not None
                     else "the lowest CDP searched")
            out["notes"].append(f"the rejected takeoff is longer than the continued one at "
                                f"every safe CDP down to {b / FT:.0f} ft, {where}: no "
                                f"balanced point")
    pair = at([h_opt])[0]
    out["optimal_cdp_height"] = h_opt
    out["limited_by"] = limited
    out["rto_distance"], out["cto_distance"] = _needed(pair["rto"]), _needed(pair["cto"])
    out["heights"] = _heights_list(cache)
    if out["rto_distance"] is None or out["cto_distance"] is None:
        safe = [h for h in cache.values()
                if _needed(h["rto"]) is not None and _needed(h["cto"]) is not None]
        if not safe:
            # no decision point works: the continued takeoff needs more height than the
            # rejected one can come down from (the height-velocity problem of one engine)
            c_ok = sorted(h["cdp_height"] for h in cache.values() if _needed(h["cto"]))
            r_bad = sorted(h["cdp_height"] for h in cache.values()
                           if h["rto"] is not None and _needed(h["rto"]) is None)
            out["status"] = "not_possible"
            out["limited_by"], out["balanced"] = None, False
            out["notes"].append(
                "no decision point from {lo:.0f} to {hi:.0f} ft is safe: the continued takeoff "
                "needs {c}, the rejected takeoff fails {r}".format(
                    lo=lo / FT, hi=hi / FT,
                    c=f"at least {c_ok[0] / FT:.0f} ft" if c_ok else "more than the highest",
                    r=f"from {r_bad[0] / FT:.0f} ft up" if r_bad else "nowhere flown"))
            return out
        out["status"] = "unsafe"
        bad = "reject" if out["rto_distance"] is None else "continue"
        point = pair["rto"] if bad == "reject" else pair["cto"]
        out["notes"].append(f"at the optimum CDP {h_opt / FT:.0f} ft the critical {bad} ends "
                            f"{point['outcome'] if point else 'without a failure point'}")
        return out
    out["required_runway"] = max(out["rto_distance"], out["cto_distance"])
    out["status"] = "ok"
    if verify:
        proc = dataclasses.replace(scenario.procedure, cdp_height=h_opt)
        g = required_runway(dataclasses.replace(scenario, procedure=proc), spacing=spacing,
                            dense_spacing=dense_spacing, map_jobs=map_jobs, workers=n_workers)
        out["grid"] = {k: g[k] for k in ("required_runway", "critical_case", "rto_distance",
                                         "cto_distance", "safe", "notes", "critical_failure")}
        out["grid"]["n_points"] = len(g["points"])
        if not g["safe"]:
            out["status"] = "unsafe"
            out["notes"] += g["notes"]
        elif g["required_runway"] > out["required_runway"] + 1.0 * FT:
            out["notes"].append(f"the whole failure grid needs {g['required_runway'] / FT:.0f}"
                                f" ft, more than the two critical cases "
                                f"({out['required_runway'] / FT:.0f} ft)")
        if g["required_runway"] is not None:
            out["required_runway"] = g["required_runway"]
    return out


def _golden_min(f, a, b, tol, best=None):
    """Golden-section minimum of ``f`` on ``[a, b]`` (``best``: a known interior point)."""
    r = (math.sqrt(5.0) - 1.0) / 2.0
    if b - a <= tol:
        return best if best is not None else 0.5 * (a + b)
    c, d = b - r * (b - a), a + r * (b - a)
    fc, fd = f(c), f(d)
    while b - a > tol:
        if fc <= fd:
            b, d, fd = d, c, fc
            c = b - r * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + r * (b - a)
            fd = f(d)
    cands = [x for x in (best, c, d) if x is not None]
    return min(cands, key=f)


def _heights_list(cache):
    return [cache[k] for k in sorted(cache)]


def _as_continued(scenario):
    """The scenario as a ``continued_takeoff`` (the failure at the CDP, continued)."""
    proc = dataclasses.replace(scenario.procedure, kind="continued_takeoff")
    failure = dataclasses.replace(scenario.engine_failure, at="cdp", time=None, distance=None,
                                  height=None, airspeed=None)
    return dataclasses.replace(scenario, procedure=proc, engine_failure=failure)


def _runway_speed_job(args):
    base, v, kwargs = args
    return optimal_cdp_for_runway(base, v, **kwargs)


def scenario_toss(base, liftoff_speed=45.0 * KT) -> float:
    """The TOSS [m/s] the continued takeoffs of a Category A scenario fly to.

    Parameters
    ----------
    base : str, os.PathLike or mjroll.config.Scenario
        A ``continued_takeoff`` or ``category_a_takeoff`` scenario (file or built-in name).
    liftoff_speed : float
        [m/s] unused (TOSS does not depend on it; kept for the callers).
    """
    return speeds_.scenario_toss(_as_continued(category_a_scenario(_load(base))))


SPEED_CPU = 15.0
"""[s] CPU of one liftoff speed's CDP search: an estimate (8-12 required runways, each about
1.5 s; ``runway`` at one CDP measured 5.3 s with its decision boundary, ``analysis_speed.py``)."""


def optimize_runway(base, speeds, *, workers=None, toss=None, include_toss=False,
                    progress=None, run_options=None, **kwargs) -> dict:
    """:func:`optimal_cdp_for_runway` for each liftoff speed and the liftoff speed with the
    shortest required runway.

    Parameters
    ----------
    base : str, os.PathLike or mjroll.config.Scenario
        A ``continued_takeoff`` or ``category_a_takeoff`` scenario.
    speeds : sequence of float
        Liftoff speeds [m/s].
    workers : int, optional
        Processes (default: all cores); 1 runs everything in this process. With at least
        as many speeds as workers each speed runs on one worker; with fewer (one speed on
        two cores) the speeds run one after the other and the CDP heights and failure
        points of each run on the pool. The results are the same either way.
    toss : float, optional
        [m/s] TOSS; default :func:`scenario_toss`.
    include_toss : bool
        Add TOSS to the speeds when they span it (lowest < TOSS < highest) but do not hold
        it (within :data:`mjroll.speeds.TOSS_MATCH`), as ``mjroll optimize`` does for the
        continued takeoff.
    progress : callable, optional
        ``progress(done, total)`` after each liftoff speed.
    run_options : dict, optional
        Passed to :func:`mjroll.executor.map_jobs` for the speeds (a resumable results
        file, ``scheduler``, the progress bar). The jobs are ``(scenario, liftoff_speed,
        kwargs)`` tuples.
    **kwargs
        Passed to :func:`optimal_cdp_for_runway` (``lo``, ``hi``, ``scan``, ``tol``,
        ``verify``, ``spacing``, ``dense_spacing``).

    Returns
    -------
    dict
        SI: ``points`` (the per-speed results of :func:`optimal_cdp_for_runway`,
        ascending), ``optimum`` (the ``ok`` point with the shortest required runway, or
        None), ``toss`` [m/s], ``toss_added`` (bool), ``wall_time`` [s].
    """
    import time

    t0 = time.perf_counter()
    scenario = category_a_scenario(_load(base))
    speeds = sorted(float(v) for v in speeds)
    if not speeds:
        raise RunwayError("no liftoff speeds given")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise RunwayError(f"--workers {workers!r}: must be a whole number of at least 1")
    if toss is None:
        toss = scenario_toss(scenario, speeds[0])
    toss = float(toss)
    toss_added = (include_toss and speeds[0] < toss < speeds[-1]
                  and all(abs(v - toss) > speeds_.TOSS_MATCH for v in speeds))
    if toss_added:
        speeds = sorted(speeds + [toss])
    options = dict(run_options or {})
    pool = workers if workers is not None else executor.pool_size(len(speeds), SPEED_CPU)
    if options.get("scheduler") is None and 1 < pool and len(speeds) < pool:
        # fewer speeds than workers: one speed at a time, its heights spread over the pool
        kwargs = dict(kwargs, toss=toss, map_jobs=None, workers=pool)
        outer = 1
    else:  # one process per speed, each flying its heights in-process
        kwargs = dict(kwargs, toss=toss, map_jobs=_serial_map, workers=1)
        outer = workers
    jobs = [(scenario, v, kwargs) for v in speeds]
    points = executor.map_jobs(_runway_speed_job, jobs, workers=outer, progress=progress,
                               **options)
    ok = [p for p in points if p["status"] == "ok"]
    best = min(ok, key=lambda p: p["required_runway"]) if ok else None
    return {"points": points, "optimum": best, "toss": toss, "toss_added": toss_added,
            "wall_time": time.perf_counter() - t0}


def _serial_map(func, jobs, workers=None, progress=None):
    """In-process map (the liftoff speeds already run in parallel)."""
    return [func(j) for j in jobs]
