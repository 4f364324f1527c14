"""The required runway of a Category A roll-on takeoff: an engine failure at every point.

FAR 29.53: if one engine fails at any time after the start of the takeoff, the rotorcraft must
either stop on the takeoff area (rejected takeoff, FAR 29.62) or continue the takeoff and
climb out (FAR 29.59, 29.61). The decision is taken when the pilot recognises the failure:
before the decision point (CDP) the takeoff is rejected, at or after it continued (FAR 29.55;
:mod:`mjroll.phases`). The runway a procedure needs is the largest distance over every
failure point.

Method
------
1. The all-engines path of the scenario is flown once (``all_engines_takeoff`` to above the
   CDP) to find when the aircraft reaches the CDP (``t_cdp``).
2. The decision boundary (:func:`decision_boundary`): with a recognition time the last
   rejected failure and the first continued one lie between the engine failure point (the
   CDP less the recognition time, on the all-engines path) and the CDP; they are found to
   0.02 s by flying failures only to their recognition. These two are the critical cases:
   the highest, fastest reject (the longest RTO) and the continue whose failure was
   recognised at the CDP (the critical CTO, FAR 29.55, 29.59-29.61).
3. A ``category_a_takeoff`` is flown with the engine failing at each of a grid of times after
   brake release: every ``spacing`` seconds (1 s) from 0 to ``t_cdp + after_cdp``, plus a
   dense set just before and at the CDP (every ``dense_spacing``, 0.25 s, over the last
   ``dense_window`` seconds before ``t_cdp`` and the first after it), plus the two
   critical failures and the failure at the CDP itself (``engine_failure.at: cdp``).
4. Each failure point gives its decision (``reject`` or ``continue``), its outcome and the
   distance it needs: the rejected-takeoff distance (start to full stop, FAR 29.62) of a
   ``stopped`` reject, the continued-takeoff distance (FAR 29.61) of a successful continue.
5. ``required_runway`` is the largest distance needed; ``critical_case`` says whether a
   reject (``rto``) or a continue (``cto``) sets it, and ``critical_failure`` which point.
   A failure point whose outcome is neither ``stopped`` nor ``success`` makes the procedure
   unsafe: ``safe`` is False and ``unsafe_points`` lists them; the required runway is then
   not a number anyone should use, and is reported as None (the distances flown stay in the
   points).

Optimisation for the runway
---------------------------
:func:`optimal_cdp_for_runway` finds, at one liftoff speed, the CDP height with the shortest
required runway (the balanced CDP where the longest reject and the critical continue need
the same distance, or the one the longer of them sets; its docstring has the search), and
checks it with the whole failure grid above. :func:`optimize_runway` does it for several
liftoff speeds and picks the speed with the shortest runway; ``mjroll optimize --objective
runway`` (:mod:`mjroll.optimize`) is its command line.

Units: SI inside; :func:`result_for_output` writes ft, kt and s.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from mjroll import units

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

__all__ = ["RunwayError", "category_a_scenario", "failure_times", "fly_failure",
           "required_runway", "result_for_output", "optimal_cdp_for_runway", "optimize_runway",
           "scenario_toss"]


from mjroll.errors import InputDataError  # noqa: E402 (the one input-error base)


class RunwayError(InputDataError):
    """Bad input to the runway analysis (one line naming the argument and what is allowed)."""


def _load(base, overrides=()):
    from mjroll import config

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


def _workers(workers, map_jobs):
    """How many processes the failure points are spread over."""
    import os

    if workers is not None:
        return max(1, int(workers))
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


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
        Processes for the failure points (default all cores).
    map_jobs : callable, optional
        ``map_jobs(func, jobs, workers=..., progress=...)`` returning the results in job
        order (default :func:`mjroll.optimize.map_jobs`).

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
    n_workers = _workers(workers, map_jobs)
    if n_workers <= 1:
        points = fly_failures_with(forks, scenario, failures)
    else:
        if map_jobs is None:
            from mjroll.optimize import map_jobs as _map

            map_jobs = _map
        chunks = _chunks(failures, 2 * n_workers)
        flown = map_jobs(fly_failures, [(scenario, c) for c in chunks], workers=workers,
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


def register(subparsers):
    """Add ``mjroll runway`` to ``parser.add_subparsers()``; returns its sub-parser."""
    p = subparsers.add_parser(
        "runway", help="required runway: an engine failure at every point of the takeoff",
        description="Fly the engine failure at a grid of points along the all-engines path "
                    "(every second from brake release to past the CDP, densely just before it): "
                    "recognised before the CDP the takeoff is rejected and the aircraft braked "
                    "to a stop, at or after it continued (FAR 29.53-29.62). The required "
                    "runway is the largest distance needed.")
    p.add_argument("scenario", nargs="?", metavar="SCENARIO",
                   help="continued_takeoff or category_a_takeoff scenario (default: category_a)")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key, as for 'mjroll run' (repeatable)")
    p.add_argument("--spacing-s", type=float, default=SPACING, metavar="S",
                   help=f"failure points every S seconds (default {SPACING:g})")
    p.add_argument("--out", metavar="DIR",
                   help=f"write DIR/{RESULT_FILE} and the exposure figure DIR/{FIGURE_FILE}")
    p.add_argument("--workers", type=int, metavar="N",
                   help="worker processes (default: all cores; 1 runs in-process)")
    p.add_argument("--scheduler", metavar="ADDR", help="a Dask scheduler address instead")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(func=command)
    return p


def command(args) -> int:
    """Run ``mjroll runway`` from parsed arguments (0 done, whatever the verdict; 2 bad input)."""
    import json
    import sys
    from functools import partial

    from mjroll import config, executor, outputs
    from mjroll.optimize import map_jobs

    out_dir = None
    try:
        scenario = _load(args.scenario or "category_a", args.set or ())
        if not (math.isfinite(args.spacing_s) and 0.1 <= args.spacing_s <= 10.0):
            raise RunwayError(f"--spacing-s {args.spacing_s:g}: allowed 0.1 to 10 s")
        if args.workers is not None and args.scheduler is not None:
            raise RunwayError("give --workers or --scheduler, not both")
        if args.out:
            out_dir = outputs.prepare_dir(args.out)
        options = {"bar": False if (args.quiet or args.json) else None, "label": "runway",
                   "unit": "failure points"}
        if args.scheduler:
            options["scheduler"] = args.scheduler
        res = required_runway(scenario, workers=args.workers, spacing=args.spacing_s,
                              map_jobs=partial(map_jobs, **options))
    except (RunwayError, config.ScenarioError, outputs.OutputError,
            executor.ExecutorError) as err:
        if getattr(args, "debug", False):
            raise
        print(f"mjroll: error: {config._one_line(err)}", file=sys.stderr)
        return 2
    from mjroll import sim

    doc = result_for_output(res)
    doc["torques"] = sim.scenario_torques(category_a_scenario(scenario))
    doc["provenance"] = outputs.provenance(scenario, overrides=args.set or ())
    doc = outputs.json_safe(doc)
    if out_dir is not None:
        outputs.atomic_write_text(out_dir / RESULT_FILE, json.dumps(doc, indent=2) + "\n")
        from mjroll.plots import plot_exposure

        plot_exposure(res, out_dir / FIGURE_FILE)
    if args.json:
        sys.stdout.write(json.dumps(doc) + "\n")
        return 0
    print(f"mjroll runway: {res['name']} ({res['scenario']})")
    print(f"  V_LO {doc['liftoff_speed_kt']:.1f} kt, CDP {doc['cdp_height_ft']:.0f} ft, "
          f"recognition time {doc['recognition_time_s']:g} s, CDP reached at "
          f"{doc['cdp_time_s'] if doc['cdp_time_s'] is None else round(doc['cdp_time_s'], 2)} s")
    print(f"  {'t [s]':>7} {'x [ft]':>7} {'h [ft]':>7} {'V [kt]':>7}  {'decision':<9} "
          f"{'needed [ft]':>11}  outcome")
    for p in doc["failures"]:
        def f(v, spec):
            return "-" if v is None else format(v, spec)
        print(f"  {f(p['time_s'], '7.2f')} {f(p['distance_ft'], '7.0f')} "
              f"{f(p['height_ft'], '7.1f')} {f(p['airspeed_kt'], '7.1f')}  "
              f"{p['decision'] or '-':<9} {f(p['distance_needed_ft'], '11.0f')}  {p['outcome']}")
    verdict = (f"required runway {doc['required_runway_ft']:.0f} ft, set by the "
               f"{doc['critical_case'].upper()} of a failure at "
               f"{doc['critical_failure']['time_s']:.2f} s" if doc["required_runway_ft"]
               is not None else "no required runway: the procedure is not safe")
    print(f"  {verdict}")
    print(f"  longest rejected takeoff {doc['rto_distance_ft'] or float('nan'):.0f} ft, "
          f"longest continued takeoff {doc['cto_distance_ft'] or float('nan'):.0f} ft")
    for note in doc["notes"]:
        print(f"  note: {note}")
    if out_dir is not None:
        print(f"  wrote {out_dir / RESULT_FILE} and {out_dir / FIGURE_FILE}")
    return 0


# --------------------------------------------------------------------------------------------
# optimisation for the runway
# --------------------------------------------------------------------------------------------

BOUNDARY_TOL = 0.02
"""[s] width of the final bracket on the failure time that separates rejects from continues."""
MIN_CDP = 15.0 * FT
"""[m] lowest decision point searched for the runway objective (FAR 29.59: a continued
takeoff from a TDP above 15 ft may not descend below 15 ft)."""
CDP_SCAN = tuple(h * FT for h in (15, 25, 35, 50, 70, 95, 125, 160, 200, 250, 300))
"""[m] decision-point heights flown first; the optimum is then refined between neighbours."""
BALANCE_TOL = 2.0 * FT
"""[m] width of the final bracket on the CDP height of the optimum (balanced or CTO)."""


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
    from mjroll.forking import FailureForks

    if forks is None:
        forks = FailureForks(scenario)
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
    from mjroll.forking import FailureForks

    proc = dataclasses.replace(scenario.procedure, cdp_height=float(cdp))
    sc = dataclasses.replace(scenario, procedure=proc)
    forks = FailureForks(sc, simulation=cdp_forks.start(float(cdp)))
    return dict(critical_pair(sc, forks=forks), cdp_height=float(cdp))


def _heights_job(args):
    """The critical pairs of several CDP heights (a picklable job): ``(scenario, heights)``
    -> a list of ``{"cdp_height", "t_reach", "rto", "cto", "boundary"}``. The gains are
    scheduled from liftoff to the CDP, so each height has its own all-engines path; they
    share the ground roll (:class:`mjroll.forking.CdpForks`)."""
    from mjroll.forking import CdpForks

    scenario, heights = args
    cf = CdpForks(scenario)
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
        :func:`mjroll.optimize.map_jobs` on all cores).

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
    from mjroll import optimize

    scenario = category_a_scenario(_load(base))
    v = float(liftoff_speed)
    proc = dataclasses.replace(scenario.procedure, liftoff_speed=v)
    scenario = dataclasses.replace(scenario, procedure=proc)
    if toss is None:
        toss = optimize.scenario_toss(_as_continued(scenario), v)
    out = {"liftoff_speed": v, "toss": toss, "optimal_cdp_height": None, "rto_distance": None,
           "cto_distance": None, "required_runway": None, "balanced": False, "limited_by": None,
           "status": "failed", "heights": [], "grid": None, "notes": []}
    n_workers = _workers(workers, map_jobs)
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
            run = map_jobs or optimize.map_jobs
            chunks = _chunks(todo, n_workers)
            for res in run(_heights_job, [(scenario, c) for c in chunks], workers=n_workers):
                for r in res:
                    cache[round(r["cdp_height"], 4)] = r
        else:
            if not local:
                from mjroll.forking import CdpForks

                local.append(CdpForks(scenario))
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
        [m/s] any valid liftoff speed (only needed to build the procedure).
    """
    from mjroll import optimize

    return optimize.scenario_toss(_as_continued(category_a_scenario(_load(base))),
                                  float(liftoff_speed))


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
        it (within :data:`mjroll.optimize.TOSS_MATCH`), as ``mjroll optimize`` does for the
        continued takeoff.
    progress : callable, optional
        ``progress(done, total)`` after each liftoff speed.
    run_options : dict, optional
        Passed to :func:`mjroll.optimize.map_jobs` for the speeds (a resumable results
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

    from mjroll import executor, optimize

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
                  and all(abs(v - toss) > optimize.TOSS_MATCH for v in speeds))
    if toss_added:
        speeds = sorted(speeds + [toss])
    options = dict(run_options or {})
    pool = workers if workers is not None else executor.default_workers()
    if options.get("scheduler") is None and 1 < pool and len(speeds) < pool:
        # fewer speeds than workers: one speed at a time, its heights spread over the pool
        kwargs = dict(kwargs, toss=toss, map_jobs=None, workers=pool)
        outer = 1
    else:  # one process per speed, each flying its heights in-process
        kwargs = dict(kwargs, toss=toss, map_jobs=_serial_map, workers=1)
        outer = workers
    jobs = [(scenario, v, kwargs) for v in speeds]
    points = optimize.map_jobs(_runway_speed_job, jobs, workers=outer, progress=progress,
                               **options)
    ok = [p for p in points if p["status"] == "ok"]
    best = min(ok, key=lambda p: p["required_runway"]) if ok else None
    return {"points": points, "optimum": best, "toss": toss, "toss_added": toss_added,
            "wall_time": time.perf_counter() - t0}


def _serial_map(func, jobs, workers=None, progress=None):
    """In-process map (the liftoff speeds already run in parallel)."""
    return [func(j) for j in jobs]
