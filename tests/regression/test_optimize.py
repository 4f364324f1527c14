"""The paper's optimal-CDP and optimal-liftoff-speed claims (Figs. 6, 7 and 9) against mjroll.

[PAPER] = shared/reference/roll_on_takeoff_paper.md, section V. Tolerances are the
project's acceptance ones and are never loosened: a claim the model does not reproduce is
marked ``xfail(strict=True)`` with the number mjroll gives in the reason, so the suite
states what the model does and turns red if that changes.

- Fig. 6: at 45 kt the optimal (tangent-to-35-ft) CDP is 74 +/- 15 ft; CDPs 20 ft lower
  and higher need more distance.
- Fig. 7: at 65 kt the CTO distances for CDP 20, 40 and 60 ft agree within 3 %.
- Fig. 9: over 30-75 kt the shortest CTO distance is 3500 ft +/- 10 %; there is a minimum
  below TOSS at 38 +/- 5 kt with the CDP at 130 +/- 30 ft, an interior one (33-43 kt, CDP
  100-160 ft, 30 kt at least 2 % longer: issue 19), and one at TOSS (CDP 35 ft) within 5 % of
  it; from 38 to 45 kt the optimal CDP falls and the distance grows by less than 6 %.

One optimisation (30-75 kt in 5-kt steps, plus 38 kt and the TOSS of 61 kt, which the
claims name) is shared by the tests; its wall time is printed (``pytest -s``), not asserted.
"""

import json
import os
import subprocess
import sys
import time

import pytest

from mjroll import config, optimize, units
from mjroll.config import builtin_scenario_path

FT, KT = units.FT, units.KT
BASE = str(builtin_scenario_path("paper_fig5"))
WORKERS = min(2, os.cpu_count() or 1)
FIG9_SPEEDS_KT = [float(v) for v in range(30, 76, 5)] + [38.0, 61.0]


@pytest.fixture(scope="module")
def fig9():
    t0 = time.perf_counter()
    result = optimize.optimize_liftoff_speed(BASE, [v * KT for v in FIG9_SPEEDS_KT],
                                             workers=WORKERS, progress=False)
    wall = time.perf_counter() - t0
    print(f"\nFig. 9 optimisation, {len(FIG9_SPEEDS_KT)} liftoff speeds "
          f"({min(FIG9_SPEEDS_KT):g}-{max(FIG9_SPEEDS_KT):g} kt) on {WORKERS} workers: "
          f"{wall:.1f} s wall")
    for p in optimize.points_for_output(result)["points"]:
        cdp, cto = p["optimal_cdp_height_ft"], p["cto_distance_ft"]
        print(f"  {p['liftoff_speed_kt']:5.1f} kt  CDP {cdp if cdp is None else round(cdp, 1)} "
              f"ft  CTO {cto if cto is None else round(cto)} ft  {p['status']}  "
              f"{'; '.join(p['notes'])}")
    return result


@pytest.fixture(scope="module")
def extra_runs(fig9):
    """45 kt at the optimum -/+ 20 ft and 65 kt at 40 ft (flown together on the pool)."""
    p45 = _point(fig9, 45.0)
    h = p45["optimal_cdp_height"]
    jobs = [(BASE, 45.0 * KT, h - 20 * FT), (BASE, 45.0 * KT, h + 20 * FT),
            (BASE, 65.0 * KT, 40.0 * FT)]
    lower, upper, cdp40 = optimize.map_jobs(optimize.cto_job, jobs, workers=WORKERS)
    return {"45_lower": lower, "45_upper": upper, "65_cdp40": cdp40}


def _point(result, v_kt):
    return next(p for p in result["details"] if abs(p["liftoff_speed"] - v_kt * KT) < 1e-6)


def _distance(run):
    """The CTO distance reached by a run whatever its outcome; inf if never reached."""
    d = run["metric_cto_distance"]
    return float("inf") if d is None else d


# ------------------------------------------------------------------------------- Fig. 6


def test_fig6_optimal_cdp_at_45kt(fig9):
    p = _point(fig9, 45.0)
    assert p["status"] == "ok", p["notes"]
    assert p["optimal_cdp_height"] == pytest.approx(74 * FT, abs=15 * FT)
    assert p["min_wheel_height"] == pytest.approx(35 * FT, abs=1.5 * FT)   # tangent path


def test_fig6_cdp_20ft_lower_or_higher_needs_more_distance(fig9, extra_runs):
    d0 = _point(fig9, 45.0)["cto_distance"]
    lower, upper = extra_runs["45_lower"], extra_runs["45_upper"]
    print(f"\n45 kt: CTO {d0 / FT:.0f} ft at the optimum; CDP -20 ft: "
          f"{_distance(lower) / FT:.0f} ft ({lower['outcome']}), CDP +20 ft: "
          f"{_distance(upper) / FT:.0f} ft ({upper['outcome']})")
    assert _distance(lower) > d0
    assert _distance(upper) > d0


# ------------------------------------------------------------------------------- Fig. 7


def test_fig7_cdp_has_little_effect_at_65kt(fig9, extra_runs):
    spread = {r["cdp_height"]: r for r in _point(fig9, 65.0)["spread_runs"]}
    runs = [spread[20 * FT], extra_runs["65_cdp40"], spread[60 * FT]]
    assert all(r["success"] for r in runs), [r["outcome"] for r in runs]
    d = [r["cto_distance"] for r in runs]
    print(f"\n65 kt CTO distances for CDP 20/40/60 ft: {[round(x / FT) for x in d]} ft, "
          f"spread {100 * (max(d) / min(d) - 1):.2f} %")
    assert max(d) / min(d) - 1 <= 0.03


# ------------------------------------------------------------------------------- Fig. 9


@pytest.fixture(scope="module")
def v_min():
    """[m/s] V_MIN of the paper case (the trim's, as the run reports it)."""
    from mjroll.sim import run

    return run(config.load_scenario(BASE)).summary["v_min"]


def _conclusive_below_toss(fig9, v_min):
    """The ok points of the paper's solid line in Fig. 9: below V_MIN - 3 kt. Between V_MIN -
    3 kt and TOSS the paper finds the CTO "inconclusive" (the lowest point is hard to
    identify, and a failure just after liftoff already finds the aircraft near TOSS) and
    holds it constant; mjroll's CTO there is irregular (README)."""
    return [p for p in fig9["details"] if p["liftoff_speed"] < v_min - 3 * KT
            and p["status"] == "ok"]


def test_fig9_shortest_cto_distance(fig9):
    best = next(o for o in fig9["optimum"] if o["overall"])
    assert best["cto_distance"] == pytest.approx(3500 * FT, rel=0.10)


def test_fig9_minimum_below_toss_near_38kt(fig9, v_min):
    low = min(_conclusive_below_toss(fig9, v_min), key=lambda p: p["cto_distance"])
    assert low["liftoff_speed"] == pytest.approx(38 * KT, abs=5 * KT)
    assert low["optimal_cdp_height"] == pytest.approx(130 * FT, abs=30 * FT)


def test_fig9_below_toss_has_an_interior_minimum(fig9, v_min):
    """Issue 19: below TOSS the CTO has a minimum between 33 and 43 kt with the CDP there
    between 100 and 160 ft, and the CTO at 30 kt is at least 2 % longer (the paper's Fig. 9a
    rises again below 38 kt: the one-engine dive, limited in its rate of descent, no longer
    pays for the height an early liftoff must trade). Over the paper's solid line, below
    V_MIN - 3 kt."""
    best = min(_conclusive_below_toss(fig9, v_min), key=lambda p: p["cto_distance"])
    p30 = _point(fig9, 30.0)
    assert 33 * KT <= best["liftoff_speed"] <= 43 * KT, best["liftoff_speed"] / KT
    assert 100 * FT <= best["optimal_cdp_height"] <= 160 * FT
    assert p30["status"] == "ok", p30["notes"]
    assert p30["cto_distance"] >= 1.02 * best["cto_distance"]


def test_fig9_minimum_at_toss_close_to_the_one_below(fig9, v_min):
    """The paper's second minimum: at TOSS, CDP 35 ft, within 5 % of the one below TOSS. With
    the paper pilot's technique (its furthest forward disc tilt on the runway calibrated to
    this point); the shortest the aircraft allows is far shorter (mjroll.ground_roll_bound,
    tests/regression/test_ground_roll_bound.py)."""
    toss = fig9["toss"]
    at = next(p for p in fig9["details"] if abs(p["liftoff_speed"] - toss) < 1e-6)
    assert at["regime"] == "at_or_above_toss"
    assert at["status"] == "ok" and at["optimal_cdp_height"] == pytest.approx(35 * FT)
    high = next(o for o in fig9["optimum"] if o["regime"] == "at_or_above_toss")
    assert high["liftoff_speed"] == pytest.approx(toss)
    low = min(_conclusive_below_toss(fig9, v_min), key=lambda p: p["cto_distance"])
    assert high["cto_distance"] == pytest.approx(low["cto_distance"], rel=0.05)


def test_fig9_from_38_to_45kt_cdp_falls_distance_grows_little(fig9):
    p38, p45 = _point(fig9, 38.0), _point(fig9, 45.0)
    assert p38["status"] == "ok", p38["notes"]
    assert p45["status"] == "ok", p45["notes"]
    assert p45["optimal_cdp_height"] < p38["optimal_cdp_height"]
    assert p45["cto_distance"] / p38["cto_distance"] - 1 < 0.06


def test_fig9_structure(fig9):
    """Every speed has a status; below TOSS a bracket of at most 1 ft or the lowest CDP;
    at/above TOSS the CDP is 35 ft; inconclusive/failed points say why."""
    toss = fig9["toss"]
    for p in fig9["details"]:
        assert p["status"] in optimize.STATUSES
        if p["status"] != "ok":
            assert p["notes"]
        if p["status"] == "failed":
            assert p["optimal_cdp_height"] is None and p["cto_distance"] is None
            continue
        if p["liftoff_speed"] < toss:
            lower, upper = p["bracket"]
            assert upper == p["optimal_cdp_height"]
            assert lower is None or upper - lower <= 1 * FT + 1e-9
        else:
            assert p["optimal_cdp_height"] == pytest.approx(35 * FT)
    flags = [o["overall"] for o in fig9["optimum"]]
    assert flags.count(True) == 1


def test_figures_from_the_optimisation(fig9, tmp_path):
    from mjroll.figures import make_figures

    paths = make_figures(tmp_path, workers=WORKERS, optimum=fig9)
    assert [p.name for p in paths] == ["fig6_cdp_45kt.png", "fig7_cdp_65kt.png",
                                       "fig8_liftoff_speed.png", "fig9_optimum.png",
                                       "recognition_sweep.png"]
    for p in paths:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# ------------------------------------------------------------------------------- CLI


def _mjroll(*args):
    return subprocess.run([sys.executable, "-m", "mjroll", *args], capture_output=True,
                          text=True, timeout=600)


def test_cli_optimize_json_two_speeds_and_the_toss_between():
    proc = _mjroll("optimize", "--liftoff-speeds-kt", "60:65:5", "--workers", str(WORKERS),
                   "--json")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert set(out) >= {"points", "optimum", "toss_added"}
    speeds = [p["liftoff_speed_kt"] for p in out["points"]]
    # 60:65:5 spans the TOSS of 61 kt without holding it: TOSS is flown too
    assert out["toss_added"] is True
    assert speeds == pytest.approx([60.0, out["toss_kt"], 65.0])
    for p in out["points"]:
        assert {"liftoff_speed_kt", "optimal_cdp_height_ft", "cto_distance_ft",
                "status"} <= set(p)
        assert p["status"] in optimize.STATUSES
    p_toss, p65 = out["points"][1], out["points"][2]
    for p in (p_toss, p65):
        assert p["regime"] == "at_or_above_toss"
        assert p["optimal_cdp_height_ft"] == pytest.approx(35.0)
    assert p65["cto_distance_ft"] > p_toss["cto_distance_ft"] > 1000   # [PAPER] Fig. 8
    high = next(o for o in out["optimum"] if o["regime"] == "at_or_above_toss")
    assert high["liftoff_speed_kt"] == pytest.approx(out["toss_kt"])
    assert sum(o["overall"] for o in out["optimum"]) == 1


@pytest.mark.parametrize("speeds_kt, include, flown_kt", [
    ([50.0, 60.0, 70.0], True, [50.0, 60.0, 61.0, 70.0]),   # spans TOSS: added
    ([50.0, 60.0, 70.0], False, [50.0, 60.0, 70.0]),        # --grid-only
    ([55.0, 61.0, 65.0], True, [55.0, 61.0, 65.0]),         # already there
    ([61.0, 65.0], True, [61.0, 65.0]),                     # TOSS is an end
    ([40.0, 50.0], True, [40.0, 50.0]),                     # all below TOSS
])
def test_toss_added_only_when_the_speeds_span_it(monkeypatch, speeds_kt, include, flown_kt):
    flown = []

    def fake_map_jobs(func, jobs, workers=None, progress=None, **options):
        flown.extend(v / KT for _base, v, _kw in jobs)
        return [{"liftoff_speed": v, "optimal_cdp_height": 35 * FT, "cto_distance": 1000.0,
                 "status": "ok", "regime": "below_toss" if v < 61 * KT else "at_or_above_toss"}
                for _base, v, _kw in jobs]

    monkeypatch.setattr(optimize, "map_jobs", fake_map_jobs)
    result = optimize.optimize_liftoff_speed(BASE, [v * KT for v in speeds_kt], workers=1,
                                             progress=False, include_toss=include,
                                             toss=61.0 * KT)
    assert flown == pytest.approx(sorted(flown_kt))
    assert result["toss_added"] is (sorted(flown_kt) != sorted(speeds_kt))


@pytest.mark.parametrize("value", ["40:30:5", "a:b:c", "30:75", "30:75:0"])
def test_cli_optimize_bad_speeds_one_line_exit_2(value):
    proc = _mjroll("optimize", "--liftoff-speeds-kt", value)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("mjroll: error: --liftoff-speeds-kt")
