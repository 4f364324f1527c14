"""The chart's runs: every condition of a spec (:func:`run_chart`, one JSONL record per
condition, resumable, on the shared executor) and the heaviest weight whose required runway
fits a runway (:func:`max_weight`, a bisection on the weight).

Part of :mod:`mjroll.chart`.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import sys
import time
from pathlib import Path

from mjroll import config, executor, outputs, units, vehicles
from mjroll.chart_report import _ft, condition_for_output, fingerprint
from mjroll.chart_search import COST_KEY, evaluate_condition
from mjroll.chart_spec import _num, ChartError, ChartSpec, DEFAULT_STEP_LB, JSONL_FILE
from mjroll.executor import _clock
from mjroll.outputs import json_safe

__all__ = ["run_chart", "weight_limits_lb", "max_weight"]

FT, LB = units.FT, units.LB

CONDITION_CPU = 47.0
"""[s] CPU of one chart condition with the default search: the must-show chart, 564.6 s for
its 12 conditions on a 2-worker pool (``benchmarks/dask_cost.py``)."""


def _condition_job(args):
    """One condition (a picklable job): ``(scenario_path, fixed, condition, search, warm,
    inner_workers, scheduler)`` -> the SI result of :func:`evaluate_condition`."""
    from functools import partial

    path, fixed, condition, search, warm, inner, scheduler = args
    scenario = config.load_scenario(path, overrides=list(fixed) + condition.overrides())
    if scheduler is not None:
        mj = partial(executor.map_jobs, scheduler=scheduler)
        inner = max(inner, 2)
    elif inner > 1:
        mj = executor.map_jobs
    else:
        mj = None
    t0, c0 = time.perf_counter(), executor.tree_cpu_time()
    res = _json_si(evaluate_condition(scenario, search, warm, map_jobs=mj, workers=inner))
    # what it cost, outside the record (records are the same on every run): CPU time of
    # this process and of the inner pool's workers (ended by now), and wall time
    res[COST_KEY] = {"cpu_s": executor.tree_cpu_time() - c0,
                     "wall_s": time.perf_counter() - t0, "inner_workers": inner}
    return res


def _json_si(res):
    """The SI result as JSON would give it back (tuples as lists, no inf): what a resumed
    run decodes is then exactly what a fresh one holds."""
    return json.loads(json.dumps(json_safe(res), allow_nan=False))


def _results_file(out_dir, fp, provenance, resume, conditions_by_id):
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
        taken from the results file): the CPU time of the process that flew it and of its
        inner pool's workers (:func:`mjroll.executor.tree_cpu_time`).

    Returns
    -------
    list of dict
        ``{"condition": Condition, "result": SI dict}`` in the order of
        ``spec.conditions``.
    """
    if workers is not None and scheduler is not None:
        raise ChartError("--workers and --scheduler: give one of them, not both")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise ChartError(f"--workers {workers!r}: must be a whole number of at least 1")
    n_workers = workers or executor.pool_size(len(spec.conditions), CONDITION_CPU)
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


def weight_limits_lb(scenario_path, fixed=()) -> tuple:
    """The vehicle's gross-weight limits [lb] (its ``limits.gross_weight_lb``)."""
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
    n_workers = workers or executor.free_cores()   # a condition's work always pays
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
