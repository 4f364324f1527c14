"""The chart's search at one condition: TOSS, V_MIN and V_Y, the liftoff speed and CDP with
the shortest required runway, the lowest-CTO optimum and a status (:func:`evaluate_condition`).

Part of :mod:`mjroll.chart` (its docstring has the method).
"""

from __future__ import annotations

import dataclasses
import math

from mjroll import optimize, runway, sim, units
from mjroll.chart_spec import DEFAULT_SEARCH, Search
from mjroll.speeds import scenario_speeds, TOSS_MATCH

__all__ = ["WARM_POINTS", "COST_KEY", "VERIFY_TRIES", "CTO_LO", "CTO_HI", "condition_speeds",
           "evaluate_condition"]

FT, KT = units.FT, units.KT

WARM_POINTS = 5
"""CDP heights of a warm-started scan (evenly over the window, ends included)."""
COST_KEY = "_cost"
"""Key of what a condition cost (CPU and wall time) in a freshly flown result; never written
to the JSONL record (:func:`run_chart` takes it out)."""
VERIFY_TRIES = 2
"""Liftoff speeds whose optimum is checked with the whole failure grid, best first."""


CTO_LO = 35.0 * FT
"""[m] lowest CDP of the lowest-CTO search (:data:`mjroll.optimize.DEFAULT_LO`)."""
CTO_HI = 300.0 * FT
"""[m] highest CDP of the lowest-CTO search (:data:`mjroll.optimize.DEFAULT_HI`)."""


def _as_category_a(scenario):
    return runway.category_a_scenario(scenario)


def _as_continued(scenario):
    """The scenario as a continued takeoff with the failure at the CDP (what the lowest-CTO
    optimum and the no-TOSS verdict of :class:`mjroll.procedures.Takeoff` fly)."""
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
    cont = _as_continued(scenario)
    sp = scenario_speeds(cont)
    torques = sim.scenario_torques(cont)
    return {"toss": _finite(sp.toss), "v_min": _finite(sp.derived.get("v_min")),
            "v_y": _finite(sp.derived.get("v_y")),
            "takeoff_torque_available_pct": torques["takeoff_torque_available_pct"],
            "oei_torque_available_pct": torques["oei_torque_available_pct"],
            "no_toss": sp.no_toss}


def _serial_map(func, jobs, workers=None, progress=None):
    return [func(j) for j in jobs]


def _height_runs(h) -> int:
    """Takeoffs flown for one CDP height of the runway search: its all-engines path, the
    decision runs of its boundary and its two critical failures."""
    b = h.get("boundary")
    return 1 + (b["runs"] if b else 0) + (h.get("rto") is not None) + (h.get("cto") is not None)


def _runway_search(scenario, v, toss, window, search):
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
