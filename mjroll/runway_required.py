"""The required runway of one Category A procedure: an engine failure at every point of the
all-engines path, each rejected or continued (:func:`required_runway`), the decision
boundary between them (:func:`decision_boundary`), and the JSON form of the result.

Part of :mod:`mjroll.runway` (its docstring has the method, steps 1-5). The simulation is
imported inside the functions that fly: ``mjroll runway --help`` reads this module's
defaults (:data:`SPACING`, the file names) without importing numba or MuJoCo.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from mjroll import config, executor, units
from mjroll.errors import InputDataError

__all__ = ["SPACING", "DENSE_SPACING", "DENSE_WINDOW", "AFTER_CDP", "SUCCESS_OUTCOMES",
           "RunwayError", "category_a_scenario", "all_engines_path", "failure_times",
           "point_from_result", "fly_failure", "fly_failures", "fly_failures_with",
           "required_runway", "result_for_output", "RESULT_FILE", "FIGURE_FILE", "BOUNDARY_TOL",
           "decision_boundary"]

FT, KT = units.FT, units.KT

SPACING = 1.0
"""[s] failure points every this along the all-engines path."""
DENSE_SPACING = 0.25
"""[s] ... and every this just before and after the CDP."""
DENSE_WINDOW = 3.0
"""[s] the dense points cover this long before the CDP (and a third of it after)."""
AFTER_CDP = 3.0
"""[s] failure points go on this long past the CDP (continued takeoffs)."""
SUCCESS_OUTCOMES = ("stopped", "success")


class RunwayError(InputDataError):
    """Bad input to the runway analysis (one line naming the argument and what is allowed)."""


def _load(base, overrides=()):
    if isinstance(base, config.Scenario):
        if overrides:
            raise RunwayError("overrides apply to a scenario file, not a loaded scenario")
        return base
    p = Path(str(base))
    if not (p.suffix in (".yaml", ".yml") or p.exists() or "/" in str(base)):
        p = config.builtin_scenario_path(str(base))
    return config.load_scenario(p, overrides=list(overrides))


def category_a_scenario(scenario):
    """The scenario as a ``category_a_takeoff`` (a continued or Category A takeoff with its
    V_LO, CDP, torques and recognition time kept)."""
    kind = scenario.procedure.kind
    if kind not in ("continued_takeoff", "category_a_takeoff"):
        raise RunwayError(f"{scenario.source}: procedure.kind = {kind!r}: the runway analysis "
                          "needs a continued_takeoff or category_a_takeoff scenario")
    proc = dataclasses.replace(scenario.procedure, kind="category_a_takeoff")
    return dataclasses.replace(scenario, procedure=proc)


def _with_failure(scenario, at, value=None):
    failure = dataclasses.replace(scenario.engine_failure, at=at, time=None, distance=None,
                                  height=None, airspeed=None)
    if at == "time":
        failure = dataclasses.replace(failure, time=float(value))
    return dataclasses.replace(scenario, engine_failure=failure)


def all_engines_path(scenario, forks=None):
    """The all-engines path of the scenario (its engine never failing, the CDP and gains as
    its failures see them): ``(t_cdp, t_liftoff, forks)``, times after brake release [s]
    (``t_cdp`` None if the path never reaches the CDP) and the :class:`FailureForks` of
    that path (flown to the CDP)."""
    from mjroll.forking import FailureForks

    if forks is None:
        forks = FailureForks(scenario)
    t_max = scenario.stop.max_time
    return forks.cdp_time(), forks.event_time("liftoff", limit=t_max), forks


def failure_times(t_cdp, *, spacing=SPACING, dense_spacing=DENSE_SPACING,
                  dense_window=DENSE_WINDOW, after_cdp=AFTER_CDP) -> list[float]:
    """The failure times [s] after brake release: every ``spacing`` from 0 to
    ``t_cdp + after_cdp``, plus every ``dense_spacing`` over ``[t_cdp - dense_window,
    t_cdp + dense_window / 3]`` (sorted, without duplicates)."""
    if not (spacing > 0 and dense_spacing > 0 and t_cdp > 0):
        raise RunwayError("failure spacing and the CDP time must be positive")
    times = set(np.round(np.arange(0.0, t_cdp + after_cdp + 1e-9, spacing), 6))
    lo = max(0.0, t_cdp - dense_window)
    times.update(np.round(np.arange(lo, t_cdp + dense_window / 3 + 1e-9, dense_spacing), 6))
    return sorted(float(x) for x in times)


def point_from_result(result, at, value) -> dict:
    """The failure point (SI dict) of a run with the engine failing at ``at``/``value``."""
    m = result.summary
    decision = m.get("decision")
    outcome = result.outcome
    needed = None
    if outcome == "stopped":
        needed = m.get("rto_distance")
    elif outcome == "success":
        needed = m.get("cto_distance")
    return {
        "at": at, "time": m.get("engine_failure_time") if value is None else float(value),
        "distance": m.get("engine_failure_distance"), "height": m.get("engine_failure_height"),
        "airspeed": m.get("engine_failure_airspeed"), "decision": decision,
        "distance_needed": needed, "outcome": outcome, "reason": m.get("reason", ""),
        "touchdown_sink_rate": m.get("touchdown_sink_rate"),
        "min_wheel_height": m.get("min_wheel_height") if decision == "continue" else None,
        "simulated_time": m.get("simulated_time"),
    }


def fly_failure(args) -> dict:
    """One failure point flown from brake release (a picklable job): ``(scenario, at,
    value)`` -> a point dict (SI). The analyses fly forks instead (:func:`fly_failures`);
    this is the reference they equal."""
    from mjroll import sim

    scenario, at, value = args
    return point_from_result(sim.run(_with_failure(scenario, at, value)), at, value)


def fly_failures(args) -> list:
    """Failure points flown as forks of one shared all-engines path (a picklable job):
    ``(scenario, [(at, value), ...])`` -> point dicts, in the order given. A failure the
    shared path never reaches is flown from brake release (it then fails as it would)."""
    from mjroll.forking import FailureForks

    scenario, failures = args
    forks = FailureForks(scenario)
    out = [None] * len(failures)
    order = sorted(range(len(failures)), key=lambda k: (failures[k][1] is None,
                                                        failures[k][1] or 0.0))
    for k in order:
        at, value = failures[k]
        result = forks.fly(at, value)
        out[k] = (fly_failure((scenario, at, value)) if result is None
                  else point_from_result(result, at, value))
    return out


def fly_failures_with(forks, scenario, failures) -> list:
    """:func:`fly_failures` on an existing shared path (in this process)."""
    out = []
    for at, value in failures:
        result = forks.fly(at, value)
        out.append(fly_failure((scenario, at, value)) if result is None
                   else point_from_result(result, at, value))
    return out


FAILURE_POINT_CPU = 0.06
"""[s] CPU of one failure point flown here from the shared all-engines forks (``runway``:
4.4 s for 82 points, README "Speed")."""


def _workers(workers, n_jobs=1, job_cpu_s=None):
    """How many processes ``n_jobs`` jobs of about ``job_cpu_s`` CPU seconds are spread over:
    ``workers`` if given, else :func:`mjroll.executor.pool_size` (only as many as pay)."""
    if workers is not None:
        return max(1, int(workers))
    return executor.pool_size(n_jobs, job_cpu_s)


def _chunks(items, n):
    """``n`` interleaved chunks of ``items`` (each spans the whole range: similar cost)."""
    n = max(1, min(n, len(items)))
    return [items[j::n] for j in range(n)]


def required_runway(base, overrides=(), *, workers=None, spacing=SPACING,
                    dense_spacing=DENSE_SPACING, map_jobs=None, progress=None) -> dict:
    """The required runway of a Category A roll-on takeoff (method in the module docstring).

    Parameters
    ----------
    base : str, os.PathLike or mjroll.config.Scenario
        A ``continued_takeoff`` or ``category_a_takeoff`` scenario (file or built-in name).
    overrides : sequence of str
        ``--set`` style overrides applied to a scenario file.
    workers : int, optional
        Processes for the failure points (default :func:`mjroll.executor.pool_size`: one
        unless the points' work pays for the workers' start-up).
    map_jobs : callable, optional
        ``map_jobs(func, jobs, workers=..., progress=...)`` returning the results in job
        order (default :func:`mjroll.executor.map_jobs`).

    Returns
    -------
    dict
        SI: ``required_runway`` [m] (None when unsafe or nothing stopped/continued),
        ``critical_case`` (``"rto"``/``"cto"``), ``critical_failure`` (the point),
        ``rto_distance`` [m] (the longest stopped reject), ``cto_distance`` [m] (the longest
        successful continue), ``safe`` (bool), ``unsafe_points``, ``points`` (every failure
        point, by time), ``t_cdp`` [s], ``liftoff_time`` [s], ``cdp_height`` [m],
        ``liftoff_speed`` [m/s], ``recognition_time`` [s], ``scenario`` (its source).
    """
    scenario = category_a_scenario(_load(base, overrides))
    t_cdp, t_lo, forks = all_engines_path(scenario)
    out = {"scenario": scenario.source, "name": scenario.name,
           "liftoff_speed": scenario.procedure.liftoff_speed,
           "cdp_height": scenario.procedure.cdp_height,
           "recognition_time": scenario.engine_failure.recognition_time,
           "t_cdp": t_cdp, "liftoff_time": t_lo, "points": [], "safe": False,
           "unsafe_points": [], "required_runway": None, "critical_case": None,
           "critical_failure": None, "rto_distance": None, "cto_distance": None,
           "boundary": None, "notes": []}
    if t_cdp is None:
        ev = forks.path_events()
        why = ("it does not lift off" if "liftoff" not in ev else
               f"it stays below the CDP until {forks.times[-1]:.0f} s")
        out["notes"].append(f"the all-engines climb does not reach the CDP "
                            f"({scenario.procedure.cdp_height / FT:.0f} ft): {why}")
        return out
    boundary = decision_boundary(scenario, t_cdp, forks=forks)
    out["boundary"] = boundary
    times = failure_times(t_cdp, spacing=spacing, dense_spacing=dense_spacing)
    roles = {}
    for key, role in (("reject_time", "last_reject"), ("continue_time", "first_continue")):
        t = boundary[key]
        if t is not None:
            roles[round(t, 6)] = role
            times = sorted({round(x, 6) for x in times} | {round(t, 6)})
    failures = [("time", t) for t in times] + [("cdp", None)]
    n_workers = _workers(workers, len(failures), FAILURE_POINT_CPU)
    if n_workers <= 1:
        points = fly_failures_with(forks, scenario, failures)
    else:
        if map_jobs is None:
            map_jobs = executor.map_jobs
        chunks = _chunks(failures, 2 * n_workers)
        flown = map_jobs(fly_failures, [(scenario, c) for c in chunks], workers=n_workers,
                         progress=progress)
        by_key = {}
        for chunk, pts in zip(chunks, flown):
            for f, p in zip(chunk, pts):
                by_key[f] = p
        points = [by_key[f] for f in failures]
    for (at, t), point in zip(failures, points):
        point["critical"] = roles.get(round(t, 6)) if t is not None else None
    points = sorted(points, key=lambda p: (p["time"] if p["time"] is not None else math.inf))
    out["points"] = points
    out["unsafe_points"] = [p for p in points if p["outcome"] not in SUCCESS_OUTCOMES]
    out["safe"] = not out["unsafe_points"]
    rto = [p for p in points if p["outcome"] == "stopped"]
    cto = [p for p in points if p["outcome"] == "success"]
    if rto:
        out["rto_distance"] = max(p["distance_needed"] for p in rto)
    if cto:
        out["cto_distance"] = max(p["distance_needed"] for p in cto)
    done = rto + cto
    if done:
        critical = max(done, key=lambda p: p["distance_needed"])
        out["critical_failure"] = critical
        out["critical_case"] = "rto" if critical["outcome"] == "stopped" else "cto"
        if out["safe"]:
            out["required_runway"] = critical["distance_needed"]
    if not out["safe"]:
        worst = out["unsafe_points"][0]
        out["notes"].append(f"{len(out['unsafe_points'])} failure point(s) end in a failure "
                            f"(first at t = {worst['time']:.2f} s: {worst['outcome']}, "
                            f"{worst['reason']}): the procedure is not safe")
    return out


def _ft(x):
    return None if x is None else float(x) / FT


def _kt(x):
    return None if x is None else float(x) / KT


def _point_for_output(p):
    return {"time_s": p["time"], "distance_ft": _ft(p["distance"]), "height_ft": _ft(p["height"]),
            "airspeed_kt": _kt(p["airspeed"]), "decision": p["decision"],
            "distance_needed_ft": _ft(p["distance_needed"]), "outcome": p["outcome"],
            "reason": p["reason"], "at": p["at"], "critical": p.get("critical"),
            "touchdown_sink_rate_ft_s": _ft(p["touchdown_sink_rate"]),
            "min_wheel_height_ft": _ft(p["min_wheel_height"])}


def result_for_output(res: dict) -> dict:
    """The JSON of ``mjroll runway`` (ft, kt, s)."""
    crit = res["critical_failure"]
    return {
        "scenario": res["scenario"], "name": res["name"],
        "required_runway_ft": _ft(res["required_runway"]), "critical_case": res["critical_case"],
        "critical_failure": None if crit is None else _point_for_output(crit),
        "rto_distance_ft": _ft(res["rto_distance"]), "cto_distance_ft": _ft(res["cto_distance"]),
        "safe": res["safe"], "unsafe_points": len(res["unsafe_points"]),
        "liftoff_speed_kt": _kt(res["liftoff_speed"]), "cdp_height_ft": _ft(res["cdp_height"]),
        "recognition_time_s": res["recognition_time"], "cdp_time_s": res["t_cdp"],
        "liftoff_time_s": res["liftoff_time"], "notes": res["notes"],
        "failures": [_point_for_output(p) for p in res["points"]],
    }


# --------------------------------------------------------------------------------------------
# command line
# --------------------------------------------------------------------------------------------

RESULT_FILE = "runway.json"
FIGURE_FILE = "exposure.png"


BOUNDARY_TOL = 0.02
"""[s] width of the final bracket on the failure time that separates rejects from continues."""


def _decision_job(args):
    """Fly a failure at ``t_fail`` only until it is recognised: ``(scenario, t_fail)`` ->
    ``(decision, lowest-wheel height at the recognition [m])``."""
    from mjroll import sim

    scenario, t_fail = args
    s = _with_failure(scenario, "time", t_fail)
    rec = s.engine_failure.recognition_time
    s = dataclasses.replace(s, stop=dataclasses.replace(
        s.stop, max_time=float(t_fail) + rec + 0.01))
    m = sim.run(s).summary
    return m.get("decision"), m.get("recognition_height")


def decision_boundary(scenario, t_reach, *, tol=BOUNDARY_TOL, forks=None) -> dict:
    """The engine-failure times on either side of the decision (FAR 29.55).

    A failure is rejected when it is recognised before the aircraft reaches the CDP, so
    with a recognition time ``t_r`` the boundary lies between ``t_reach - t_r`` (the engine
    failure point of the all-engines path) and ``t_reach`` (the CDP itself), later than the
    first because the aircraft climbs more slowly once the engine has failed. It is found
    by flying failures only to their recognition: a safeguarded regula falsi on the
    height at the recognition minus the CDP height, the decision flown being the truth.

    Parameters
    ----------
    scenario : mjroll.config.Scenario
        A ``category_a_takeoff`` with its CDP.
    t_reach : float
        [s] when the all-engines path reaches the CDP.
    forks : mjroll.forking.FailureForks, optional
        The scenario's shared path: the decision runs fork from it (else each is flown from
        brake release).

    Returns
    -------
    dict
        ``reject_time`` (the last failure time seen to be rejected, None if every failure
        from brake release on continues), ``continue_time`` (the first seen to continue)
        [s], ``runs`` (decision runs flown).
    """
    rec = scenario.engine_failure.recognition_time
    cdp = scenario.procedure.cdp_height
    runs = 0
    cache = {}

    def g(t):
        nonlocal runs
        t = round(float(t), 6)
        if t not in cache:
            decision, h = (forks.decision(t) if forks is not None
                           else _decision_job((scenario, t)))
            runs += 1
            h = -math.inf if h is None else h - cdp
            # the decision flown is the truth; the height only guides the next step
            cache[t] = max(h, 1e-6) if decision == "continue" else min(h, -1e-6)
        return cache[t]

    lo = max(0.0, t_reach - rec - 0.05)
    hi = t_reach + 0.05
    g_hi = g(hi)
    for _ in range(4):              # the later end must continue
        if g_hi > 0:
            break
        hi += max(rec, 0.5)
        g_hi = g(hi)
    else:
        return {"reject_time": hi, "continue_time": None, "runs": runs}
    g_lo = g(lo)
    while g_lo > 0:                 # the earlier end must be rejected
        if lo <= 0.0:
            return {"reject_time": None, "continue_time": 0.0, "runs": runs}
        hi, g_hi = lo, g_lo
        lo = max(0.0, lo - max(rec, 0.5))
        g_lo = g(lo)
    side = 0
    while hi - lo > tol:
        width = hi - lo
        if math.isfinite(g_lo) and math.isfinite(g_hi):
            f_lo, f_hi = (g_lo / 2 if side == 1 else g_lo), (g_hi / 2 if side == -1 else g_hi)
            t = hi - f_hi * (hi - lo) / (f_hi - f_lo)
            t = min(max(t, lo + 0.1 * tol), hi - 0.1 * tol)
        else:
            t = 0.5 * (lo + hi)
        v = g(t)
        if v > 0:
            hi, g_hi = t, v
            side = 1
        else:
            lo, g_lo = t, v
            side = -1
        if hi - lo > 0.5 * width:   # a step that did not halve the bracket: bisect once
            t = 0.5 * (lo + hi)
            v = g(t)
            if v > 0:
                hi, g_hi = t, v
            else:
                lo, g_lo = t, v
            side = 0
    return {"reject_time": lo, "continue_time": hi, "runs": runs}
