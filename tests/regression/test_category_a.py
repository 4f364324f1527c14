"""Category A: braking physics of a rejected takeoff, and ``mjroll optimize --objective runway``.

- Braking check (issue 12, "Must show"): an engine failure on the runway at 30 kt, rejected
  with the brakes. The distance from the failure to the full stop is compared, within 10 %,
  with a closed form written here from the physics and the data files (never the code's
  functions): the distance over the recognition time, the distance while the collective
  goes down to flat pitch at the pilot's hand rate (the brakes go on near flat pitch), and
  ``V^2 / (2 a_b)`` with the braking deceleration ``a_b`` of the anti-skid-limited main
  wheels from a pitch moment balance of the rigid aircraft (load transfer onto the main
  wheels). The terms are printed (``pytest -s``). The mean deceleration of the braking
  phase alone is checked against ``a_b`` within 10 % too (the braking is only 40 % of the
  distance, so the first check alone would not see a 20 % error in the braking force).
- The runway objective's JSON at 45 kt (one speed) and its figure. The search is made
  coarse to keep the run cheap (``--cdp-scan-ft 95,100 --cdp-tol-ft 6 --spacing-s 10
  --dense-spacing-s 1``: the scan brackets the balanced CDP the full search finds, 99.6 ft);
  the checks hold whatever the search returns. The full-settings numbers are in the report,
  not asserted here. Its wall time is printed, not asserted.
"""

import json
import math
import os
import subprocess
import sys
import time

import mujoco
import numpy as np
import pytest
import yaml

from mjroll import config, sim, units
from mjroll.config import builtin_scenario_path
from mjroll.vehicles import vehicle_spec

FT, KT, DEG, G0 = units.FT, units.KT, units.DEG, units.G0
WORKERS = min(2, os.cpu_count() or 1)
RUNWAY_SEARCH = ["--cdp-scan-ft", "95,100", "--cdp-tol-ft", "6", "--spacing-s", "10",
                 "--dense-spacing-s", "1"]
POINT_KEYS = {"liftoff_speed_kt", "optimal_cdp_height_ft", "required_runway_ft",
              "rto_distance_ft", "cto_distance_ft", "balanced", "limited_by", "status", "notes"}


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "mjroll", *args], capture_output=True,
                          text=True, timeout=900)


# ------------------------------------------------------------------------ braking physics


def _value(entry):
    return float(entry["value"])


def _geometry(mjcf):
    """CG and wheel contact stations of the parked aircraft [m] (MJCF, keyframe ``parked``,
    runway at z = 0): (x_cg, h_cg, x_main, x_tail, main axle height)."""
    model = mujoco.MjModel.from_xml_path(str(mjcf))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("parked").id)
    mujoco.mj_forward(model, data)
    com = data.subtree_com[model.body("fuselage").id]
    main = 0.5 * (data.xpos[model.body("wheel_left").id]
                  + data.xpos[model.body("wheel_right").id])
    tail = data.xpos[model.body("wheel_tail").id]
    return float(com[0]), float(com[2]), float(main[0]), float(tail[0]), float(main[2])


def test_braked_stop_from_a_30kt_engine_failure_matches_the_closed_form():
    scenario = config.load_scenario(builtin_scenario_path("category_a"), overrides=[
        "engine_failure.at=airspeed", "engine_failure.airspeed_kt=30"])
    result = sim.run(scenario)
    m, h = result.summary, result.history
    assert result.outcome == "stopped" and m["decision"] == "reject", m["reason"]
    simulated = m["rto_distance"] - m["engine_failure_distance"]

    spec = vehicle_spec(scenario.vehicle.model)
    gear = yaml.safe_load(spec.gear_data.read_text())
    gains = yaml.safe_load(spec.gains_file("paper").read_text())
    eta = _value(gear["brakes"]["antiskid_efficiency"])
    mu = (scenario.environment.runway_friction if scenario.environment.runway_friction
          is not None else _value(gear["runway"]["friction_dry"]))
    mu_roll = _value(gear["runway"]["rolling_friction"])
    t_max = _value(gear["brakes"]["max_torque_n_m"])
    rate = gains["collective"]["rate_limit_deg_s"]
    c_brake = gains["reject"]["flat_collective_deg"] + gains["reject"]["brake_after_collective_deg"]
    x_cg, h_cg, x_main, x_tail, axle = _geometry(spec.mjcf)
    mass = scenario.vehicle.gross_weight
    weight = mass * G0

    # the state at the failure (initial conditions of the closed form)
    t = h["time"]
    t_f = m["engine_failure_time"]
    t_r = scenario.engine_failure.recognition_time
    v_f = m["engine_failure_airspeed"]          # no wind: the ground speed
    before = (t >= t_f - 2.0) & (t <= t_f)
    a0 = float(np.polyfit(t[before], h["ground_speed"][before], 1)[0])
    c_rec = float(np.interp(t_f + t_r, t, h["collective"])) / DEG

    # 1. recognition: the remaining engine holds the ground-roll torque (P_GR 50 % is within
    #    its one-engine rating), so the aircraft keeps its acceleration
    d1 = v_f * t_r + 0.5 * a0 * t_r ** 2
    v_r = v_f + a0 * t_r
    # 2. collective to flat pitch at the hand rate; the brakes go on near flat pitch. The
    #    disc's forward force falls with the thrust: the acceleration falls to zero linearly
    t_c = max(0.0, c_rec - c_brake) / rate
    d2 = v_r * t_c + a0 * t_c ** 2 / 3.0
    v_b = v_r + 0.5 * a0 * t_c
    # 3. braking: per main wheel F = min(eta mu N_wheel, T_max / r_axle) (anti-skid or brake
    #    torque), rolling resistance mu_roll on every wheel; the braking force at the ground,
    #    h_cg below the CG, moves load onto the main wheels (ahead of the CG):
    #    N_main L = W l_tail + F h_cg, N_main + N_tail = W
    wheelbase, l_tail = x_main - x_tail, x_cg - x_tail
    n_main = weight * (l_tail + h_cg * mu_roll) / (wheelbase - h_cg * eta * mu)
    limit = "anti-skid"
    if eta * mu * n_main / 2.0 > t_max / axle:
        limit = "brake torque"
        force = 2.0 * t_max / axle + mu_roll * weight
        n_main = (weight * l_tail + force * h_cg) / wheelbase
    else:
        force = eta * mu * n_main + mu_roll * weight
    a_b = force / mass
    d3 = v_b ** 2 / (2.0 * a_b)
    closed = d1 + d2 + d3
    simple = v_f * t_r + v_f * t_c + v_f ** 2 / (2.0 * a_b)
    print(f"\nbraked stop after an engine failure at {v_f / KT:.1f} kt (t = {t_f:.2f} s):"
          f"\n  recognition {t_r:g} s at {v_f:.2f} m/s + {a0:.3f} m/s^2: {d1:.1f} m"
          f"\n  collective {c_rec:.2f} -> {c_brake:.2f} deg at {rate:g} deg/s ({t_c:.2f} s): "
          f"{d2:.1f} m"
          f"\n  braking from {v_b:.2f} m/s at {a_b:.3f} m/s^2 = {a_b / G0:.3f} g ({limit} limit; "
          f"eta mu = {eta * mu:.3f}, main wheels {n_main / weight:.3f} W, static "
          f"{l_tail / wheelbase:.3f} W): {d3:.1f} m"
          f"\n  closed form {closed:.1f} m ({closed / FT:.0f} ft); at the failure speed "
          f"throughout {simple:.1f} m; simulated {simulated:.1f} m ({simulated / FT:.0f} ft), "
          f"{100 * (simulated / closed - 1):+.1f} %")
    assert simulated == pytest.approx(closed, rel=0.10)
    # the braking phase alone (40 % of the distance; the check above would not see a wrong
    # braking coefficient of 20 %): the mean deceleration from 80 % to 20 % of V_b
    gs = h["ground_speed"]
    after = np.flatnonzero(t >= t_f + t_r + t_c)
    i80 = after[np.argmax(gs[after] <= 0.8 * v_b)]
    i20 = after[np.argmax(gs[after] <= 0.2 * v_b)]
    a_sim = (gs[i80] - gs[i20]) / (t[i20] - t[i80])
    mains = (h["tire_load_left"] + h["tire_load_right"])[i80:i20].mean()
    share = mains / (mains + h["tire_load_tail"][i80:i20].mean())
    print(f"  mean braking deceleration simulated {a_sim:.3f} m/s^2, closed form {a_b:.3f} "
          f"m/s^2 ({100 * (a_sim / a_b - 1):+.1f} %); simulated main-wheel share of the tyre "
          f"loads {share:.3f} (diagnostic)")
    assert a_sim == pytest.approx(a_b, rel=0.10)


# ---------------------------------------------------------------- runway objective (45 kt)


@pytest.fixture(scope="module")
def runway45(tmp_path_factory):
    out = tmp_path_factory.mktemp("runway45") / "run"
    t0 = time.perf_counter()
    proc = _cli("optimize", "--objective", "runway", "--liftoff-speeds-kt", "45:45:5",
                *RUNWAY_SEARCH, "--workers", str(WORKERS), "--out", str(out), "--json",
                "--quiet")
    wall = time.perf_counter() - t0
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(proc.stdout)
    p = doc["points"][0]
    print(f"\nmjroll optimize --objective runway, 45 kt (coarse search) on {WORKERS} workers: "
          f"{wall:.0f} s wall; CDP {p['optimal_cdp_height_ft']} ft, RTO {p['rto_distance_ft']}"
          f" ft, CTO {p['cto_distance_ft']} ft, runway {p['required_runway_ft']} ft, "
          f"{p['limited_by']}, {p['status']}")
    return {"doc": doc, "out": out}


def _side(height):
    """Sign of RTO - CTO at a flown CDP height (an unsafe case is infinitely long)."""
    r, c = height["rto_distance_ft"], height["cto_distance_ft"]
    if r is None and c is None:
        return 0.0
    if r is None:
        return 1.0
    if c is None:
        return -1.0
    return math.copysign(1.0, r - c)


def test_runway_json_has_the_keys_and_is_self_consistent(runway45):
    doc = runway45["doc"]
    assert doc["objective"] == "runway"
    assert doc["toss_kt"] > 45.0 and doc["recognition_time_s"] == 1.0
    assert doc["toss_added"] is False       # one speed: nothing to span
    assert doc == json.loads((runway45["out"] / "optimize.json").read_text())
    [p] = doc["points"]
    assert POINT_KEYS <= set(p)
    assert p["liftoff_speed_kt"] == pytest.approx(45.0)
    assert p["status"] in ("ok", "unsafe", "failed")
    assert p["status"] != "failed", p["notes"]
    assert p["limited_by"] in ("rto", "cto", "balanced")
    assert isinstance(p["balanced"], bool) and p["balanced"] == (p["limited_by"] == "balanced")
    rto, cto, req = p["rto_distance_ft"], p["cto_distance_ft"], p["required_runway_ft"]
    # the required runway is the whole failure grid's, which holds both critical failures
    # (found again to 0.02 s on the grid's own all-engines path: hence the 1-ft slack)
    assert req >= max(rto, cto) - 1.0
    # the reported pair is the one flown at the optimum
    at_opt = [h for h in p["cdp_heights"]
              if h["cdp_height_ft"] == pytest.approx(p["optimal_cdp_height_ft"])]
    assert len(at_opt) == 1
    assert (at_opt[0]["rto_distance_ft"], at_opt[0]["cto_distance_ft"]) == (rto, cto)
    gap = rto - cto
    if p["balanced"]:
        # balanced: small, and the crossing of RTO - CTO is bracketed by a height flown
        # within the search tolerance (6 ft) on its other side (an unsafe continue counts as
        # an infinitely long one)
        assert abs(gap) <= 0.05 * req, (rto, cto)
        other = [h for h in p["cdp_heights"]
                 if 0 < abs(h["cdp_height_ft"] - p["optimal_cdp_height_ft"]) <= 6.0 + 1e-6
                 and _side(h) == -math.copysign(1.0, gap)]
        assert other, p["cdp_heights"]
    else:
        # not balanced: the case that sets the runway is the longer one, and a note says so
        assert (gap <= 0) if p["limited_by"] == "cto" else (gap >= 0)
        assert any("no balanced point" in n for n in p["notes"]), p["notes"]
    o = doc["optimum"]
    if p["status"] == "ok":
        assert o["liftoff_speed_kt"] == 45.0 and o["required_runway_ft"] == req
        assert o["limited_by"] == p["limited_by"]
    else:
        assert o is None


def test_runway_figure_is_a_png(runway45):
    data = (runway45["out"] / "runway_optimum.png").read_bytes()
    assert data.startswith(b"\x89PNG\r\n\x1a\n") and len(data) > 10_000


def test_runway_points_file_holds_the_speed_for_resume(runway45):
    lines = (runway45["out"] / "points.jsonl").read_text().splitlines()
    [record] = [json.loads(line) for line in lines]
    assert record["liftoff_speed_kt"] == 45.0
    assert record["point"] == runway45["doc"]["points"][0]


def test_bad_objective_is_one_line_exit_2():
    proc = _cli("optimize", "--objective", "runwya", "--liftoff-speeds-kt", "45")
    assert proc.returncode == 2 and proc.stdout == ""
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert lines == ["mjroll: error: --objective 'runwya': allowed: cto, runway"], proc.stderr


# ------------------------------------------------------------ cheap: no takeoff is flown


def _fake_point(v, status="ok", limited_by="balanced"):
    return {"liftoff_speed": v, "toss": 61 * KT, "optimal_cdp_height": 90 * FT,
            "rto_distance": 1200.0 - v, "cto_distance": 1190.0 - v,
            "required_runway": 1200.0 - v, "balanced": limited_by == "balanced",
            "limited_by": limited_by, "status": status, "heights": [], "grid": None,
            "notes": []}


def test_runway_optimisation_adds_toss_when_the_speeds_span_it(monkeypatch):
    from mjroll import executor, runway

    flown = []

    def fake_map(func, jobs, workers=None, progress=None, **options):
        flown.append([job[1] for job in jobs])
        return [_fake_point(job[1]) for job in jobs]

    monkeypatch.setattr(executor, "map_jobs", fake_map)  # the runway search's map
    spanned = runway.optimize_runway("category_a", [70 * KT, 40 * KT], workers=1,
                                     toss=61 * KT, include_toss=True)
    grid = runway.optimize_runway("category_a", [40 * KT, 70 * KT], workers=1, toss=61 * KT)
    assert flown == [[40 * KT, 61 * KT, 70 * KT], [40 * KT, 70 * KT]]
    assert spanned["toss_added"] is True and grid["toss_added"] is False
    # the shortest required runway of the ok speeds (the fake one falls with the speed)
    assert spanned["optimum"]["liftoff_speed"] == 70 * KT


def test_runway_figure_explains_unsafe_and_failed_speeds(monkeypatch, tmp_path):
    from mjroll import plots, plots_runs

    figures = []
    monkeypatch.setattr(plots_runs, "_save", lambda fig, path, dpi: figures.append(fig) or path)
    points = [_fake_point(40 * KT, "failed", None), _fake_point(45 * KT),
              _fake_point(50 * KT, limited_by="cto"), _fake_point(55 * KT, "unsafe", "rto"),
              _fake_point(61 * KT, limited_by="rto"), _fake_point(35 * KT, "not_possible", None)]
    for p in (points[0], points[-1]):
        p.update(optimal_cdp_height=None, rto_distance=None, cto_distance=None,
                 required_runway=None)
    plots.plot_runway_optimum({"points": points, "optimum": points[1], "toss": 61 * KT},
                              tmp_path / "f.png")
    [fig] = figures
    ax_d, ax_h = fig.axes
    labels = set(ax_d.get_legend_handles_labels()[1]) | set(ax_h.get_legend_handles_labels()[1])
    assert set(plots.RUNWAY_STATUS_LEGEND.values()) <= labels
    assert plots.RUNWAY_NOT_POSSIBLE_LABEL in labels
    assert {"rejected takeoff (RTO)", "continued takeoff (CTO)",
            "required runway (whole failure grid)"} <= labels
    assert any(lab.startswith("optimum 45.0 kt") for lab in labels)
    assert {"RTO of an unsafe speed", "CTO of an unsafe speed"} <= labels
    assert ax_d.get_ylabel() == "distance [ft]" and ax_h.get_xlabel() == "liftoff speed [kt]"
    assert ax_h.get_ylabel() == "optimal CDP height [ft]"
    assert any(t.get_text().startswith("TOSS 61.0") for t in ax_d.texts)


def _synthetic_pairs(monkeypatch, rto_ft, cto_ft):
    """Replace the flown critical pair of each CDP height by closed forms of the height [ft]
    (None: that case is unsafe), so the CDP search can be checked against a brute force."""
    from mjroll import forking, runway_cdp

    monkeypatch.setattr(forking, "CdpForks", lambda scenario: None)

    def point(d, ok):
        if d is None:
            return {"outcome": "below_15ft" if ok == "success" else "hard_landing",
                    "distance_needed": None}
        return {"outcome": ok, "distance_needed": d * FT}

    def pair(_forks, _scenario, cdp):
        h = cdp / FT
        return {"cdp_height": float(cdp), "t_reach": 0.0, "boundary": None,
                "rto": point(rto_ft(h), "stopped"), "cto": point(cto_ft(h), "success")}

    monkeypatch.setattr(runway_cdp, "_pair_at", pair)


def _brute_force(rto_ft, cto_ft, lo=15.0, hi=300.0, step=0.01):
    """The CDP [ft] with the shortest safe required runway, on a fine grid."""
    best = None
    for h in np.arange(lo, hi + step / 2, step):
        r, c = rto_ft(h), cto_ft(h)
        if r is None or c is None:
            continue
        if best is None or max(r, c) < best[1]:
            best = (h, max(r, c))
    return best


def test_runway_cdp_search_finds_a_true_balance(monkeypatch):
    from mjroll import runway

    def rto(h):
        return 1000.0 + 3.0 * h

    def cto(h):
        return 1600.0 - 4.0 * h + 0.01 * h * h     # crosses the RTO at 100 ft
    _synthetic_pairs(monkeypatch, rto, cto)
    res = runway.optimal_cdp_for_runway("category_a", 45 * KT, toss=61 * KT, verify=False,
                                        workers=1)
    h_bf, need_bf = _brute_force(rto, cto)
    assert res["status"] == "ok" and res["limited_by"] == "balanced" and res["balanced"]
    assert res["optimal_cdp_height"] / FT == pytest.approx(h_bf, abs=2.0)
    assert res["required_runway"] / FT == pytest.approx(need_bf, rel=0.01)


def test_runway_cdp_search_does_not_call_a_safety_limit_balanced(monkeypatch):
    """At and above TOSS the reject can be longer than the continue at every CDP from which
    the continue is safe: the continue's switch from unsafe (infinitely long) to safe is a
    sign change of RTO - CTO but not a balance (found at 61 kt: RTO 6085 ft, CTO 4390 ft
    were reported 'balanced')."""
    from mjroll import runway

    def rto(h):
        return 1900.0 + 2.0 * h

    def cto(h):
        return None if h < 22.0 else 1300.0 + 1.5 * h
    _synthetic_pairs(monkeypatch, rto, cto)
    res = runway.optimal_cdp_for_runway("category_a", 61 * KT, toss=61 * KT, verify=False,
                                        workers=1)
    h_bf, need_bf = _brute_force(rto, cto)
    assert res["status"] == "ok"
    assert res["limited_by"] == "rto" and not res["balanced"], res["notes"]
    assert any("no balanced point" in n for n in res["notes"])
    assert res["optimal_cdp_height"] / FT == pytest.approx(h_bf, abs=2.0)
    assert res["required_runway"] / FT == pytest.approx(need_bf, rel=0.01)


def test_runway_cdp_search_stops_below_where_the_reject_fails(monkeypatch):
    from mjroll import runway

    def rto(h):
        return None if h > 80.0 else 1000.0 + 2.0 * h

    def cto(h):
        return 2500.0 - 5.0 * h                      # CTO > RTO wherever the reject stops
    _synthetic_pairs(monkeypatch, rto, cto)
    res = runway.optimal_cdp_for_runway("category_a", 45 * KT, toss=61 * KT, verify=False,
                                        workers=1)
    h_bf, need_bf = _brute_force(rto, cto)
    assert res["status"] == "ok"
    assert res["limited_by"] == "cto" and not res["balanced"], res["notes"]
    assert res["optimal_cdp_height"] / FT == pytest.approx(h_bf, abs=2.0)
    assert res["required_runway"] / FT == pytest.approx(need_bf, rel=0.01)


def test_a_failure_continued_without_a_toss_is_no_toss():
    """At 23,000 lb no speed gives 100 ft/min on one engine: a Category A takeoff still flies
    (a failure before the CDP is rejected, and a reject needs no TOSS), but a failure at the
    CDP must be continued and there is nothing to continue to: ``no_toss``, saying where the
    engine failed, never a success (it flew to the time limit and said success, seen in the
    random envelope once the dive was limited)."""
    from mjroll.config import builtin_scenario_path, load_scenario
    from mjroll.sim import run

    r = run(load_scenario(builtin_scenario_path("category_a"),
                          overrides=["vehicle.gross_weight_lb=23000", "stop.max_time_s=100"]))
    assert r.outcome == "no_toss", r.summary["reason"]
    assert "no takeoff safety speed" in r.summary["reason"]
    assert "the engine failed at" in r.summary["reason"]
    assert r.summary.get("cto_distance") is None
