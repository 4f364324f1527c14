"""Flight-manual charts (``mjroll chart``) and the heaviest weight a runway takes
(``mjroll max-weight``).

What is checked, and against what:

- bad spec and command-line input gives one line naming the file or option, the key and
  value and what is allowed (exit status 2), before anything is flown;
- the bisection of :func:`mjroll.chart.max_weight` against a closed-form stand-in for the
  required runway (a straight line in the weight, whose root is known exactly), including
  a weight band that is not ``ok``;
- the maximum-weight table's interpolation against the hand-computed line through two
  flown weights;
- with real takeoffs (a small chart at light weights, coarse search settings, flown once
  per module): the required runway grows with the weight and with the density altitude
  wherever the status is ``ok`` (the physics: more weight needs a longer reject and a
  longer climb-out, thinner air less thrust); ``max-weight`` inverts the chart (at the
  weight it returns the chart's required runway fits and one step heavier it does not);
  a Dask LocalCluster run and a process-pool run give identical numbers; a chart killed
  after its first condition and resumed with ``--resume`` gives the same records as an
  uninterrupted run; ``--out`` writes CSV, JSONL, JSON, the figures and a self-contained
  HTML page.

Cost: the flown part is about 13 light-weight conditions with the coarse search below
(each a few seconds of CPU), about two minutes on 2 cores; the must-show chart with the
default search (about 5 minutes) is marked slow.
"""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from mjroll import chart, chart_run, cli

sys.path.insert(0, str(Path(__file__).resolve().parent))
from proc_tree import session_cpu  # noqa: E402
from mjroll.units import FT, KT

REPO = Path(__file__).resolve().parents[2]

# The coarse search of the flown tests: one liftoff speed below TOSS and TOSS itself, three
# CDP heights, a failure grid every 2 s (0.5 s near the CDP), no lowest-CTO search. The
# warm start is off so that every condition's numbers depend on the condition alone (the
# max-weight search then flies exactly the chart's conditions).
SEARCH = """\
search:
  liftoff_speeds_kt: [20, 25, 30]
  speed_tol_kt: 5
  cdp_scan_ft: [15, 25, 35, 50, 70]
  cdp_tol_ft: 5
  spacing_s: 2
  dense_spacing_s: 0.5
  lowest_cto: false
  warm_start: false
"""
# Light weights, where a condition costs a few seconds. With this coarse search the chart
# is (ft, sea level / 1000 ft): 16,500 lb 1007 / 1101, 17,000 lb 1160 / 1448, 17,500 lb
# 1425 / 1513, all ok. Not every light chart is monotone with it: 16,000 lb at 1000 ft
# needs 1296 ft (at TOSS 29.7 kt: its 25-kt optimum, 988 ft, has a failure point that ends
# end_not_held on the 2-s failure grid), more than 16,500 lb there; the slow test below
# checks the property on the must-show chart with the default search.
WEIGHTS = [16500, 17000, 17500]
ALTITUDES = [0, 1000]


def _spec_text(weights=WEIGHTS, altitudes=ALTITUDES):
    return (f"description: test chart\nscenario: {REPO / 'scenarios' / 'category_a.yaml'}\n"
            f"weights_lb: {list(weights)}\naltitudes_ft: {list(altitudes)}\n"
            f"isa_deviation_c: [0]\nrunway_lengths_ft: [1300]\n" + SEARCH)


def _write_spec(folder, **kw):
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "spec.yaml"
    path.write_text(_spec_text(**kw))
    return path


def _cli(*args, timeout=600):
    env = dict(os.environ, MUJOCO_GL="egl")
    return subprocess.run([sys.executable, "-m", "mjroll", *args], capture_output=True,
                          text=True, timeout=timeout, env=env)


def _records(path):
    """The JSONL records by id, without what differs between runs by design (none)."""
    return {r["id"]: r for r in (json.loads(line) for line in
                                 Path(path).read_text().splitlines() if line.strip())}


# ------------------------------------------------------------------------------- bad input


def _error(capsys, *argv):
    code = cli.main(list(argv))
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 2, err
    assert len(lines) == 1, err
    assert lines[0].startswith("mjroll: error: "), err
    return lines[0]


def test_spec_key_without_unit_suffix(tmp_path, capsys):
    spec = tmp_path / "bad.yaml"
    spec.write_text("weights: [17000]\n")
    line = _error(capsys, "chart", str(spec))
    assert str(spec) in line and "weights" in line and "weights_lb" in line


def test_spec_key_with_wrong_unit(tmp_path, capsys):
    spec = tmp_path / "bad.yaml"
    spec.write_text("search: {cdp_scan_m: [10, 20]}\n")
    line = _error(capsys, "chart", str(spec))
    assert "search.cdp_scan_m" in line and "cdp_scan_ft" in line


def test_spec_unknown_key_suggests_the_nearest(tmp_path, capsys):
    spec = tmp_path / "bad.yaml"
    spec.write_text("altitude_ft: [0]\n")
    line = _error(capsys, "chart", str(spec))
    assert "altitude_ft" in line and "altitudes_ft" in line


def test_weight_outside_the_vehicle_limits(capsys):
    line = _error(capsys, "chart", "--weights-lb", "17000,30000")
    assert "--weights-lb" in line and "30000" in line and "23000" in line


def test_bad_list(capsys):
    line = _error(capsys, "chart", "--oat-c", "hot")
    assert "--oat-c" in line and "'hot'" in line and "isa" in line


def test_oat_and_isa_deviation_together(tmp_path, capsys):
    spec = tmp_path / "bad.yaml"
    spec.write_text("oat_c: [15]\nisa_deviation_c: [0]\n")
    line = _error(capsys, "chart", str(spec))
    assert "oat_c" in line and "isa_deviation_c" in line and "not both" in line


def test_a_key_the_chart_sets_itself(capsys):
    line = _error(capsys, "chart", "--set", "vehicle.gross_weight_lb=20000")
    assert "vehicle.gross_weight_lb" in line and "--weights-lb" in line


def test_search_value_out_of_range(capsys):
    line = _error(capsys, "chart", "--set", "search.cdp_tol_ft=0")
    assert "search.cdp_tol_ft" in line and "between 0.1 and 50" in line


def test_resume_needs_out(capsys):
    line = _error(capsys, "chart", "--resume")
    assert "--resume" in line and "--out" in line


def test_spec_not_yaml(tmp_path, capsys):
    spec = tmp_path / "bad.yaml"
    spec.write_text("weights_lb: [17000\n")
    line = _error(capsys, "chart", str(spec))
    assert str(spec) in line and "not valid YAML" in line


def test_max_weight_bad_runway(capsys):
    line = _error(capsys, "max-weight", "--runway-ft", "-5", "--altitude-ft", "0",
                  "--oat-c", "15")
    assert "--runway-ft" in line and "100 to 50000" in line


def test_max_weight_bad_temperature(capsys):
    line = _error(capsys, "max-weight", "--runway-ft", "3000", "--oat-c", "80")
    assert "--oat-c" in line and "80" in line and "-50 and 55" in line


def test_must_show_spec_is_valid():
    spec = chart.build_spec(chart.load_spec(REPO / "scenarios" / "charts" /
                                            "chart_must_show.yaml"))
    assert len(spec.conditions) == 12
    assert spec.weights_lb == (17000.0, 19000.0, 21000.0)
    assert spec.altitudes_ft == (0.0, 4000.0)
    assert spec.temperatures == (("isa_deviation", 0.0), ("isa_deviation", 20.0))


# ------------------------------------------------- the bisection, on a closed-form stand-in


def _linear_runway(monkeypatch, *, feet_at_12000, feet_per_lb, bad_above=None):
    """Replace the flown condition by a straight line in the weight (not ok above
    ``bad_above``); returns the weights asked for."""
    asked = []

    def job(args):
        condition = args[2]
        w = condition.gross_weight_lb
        asked.append(w)
        req = (feet_at_12000 + feet_per_lb * (w - 12000.0)) * FT
        ok = bad_above is None or w <= bad_above
        return {"status": "ok" if ok else "inconclusive", "notes": [], "toss": 40 * KT,
                "v_min": 35 * KT, "v_y": 70 * KT, "takeoff_torque_available_pct": 100.0,
                "oei_torque_available_pct": 61.0, "optimal_liftoff_speed": 40 * KT,
                "optimal_cdp_height": 50 * FT, "required_runway": req if ok else None,
                "rto_distance": req if ok else None, "cto_distance": 0.9 * req if ok else None,
                "critical_case": "rto" if ok else None, "limited_by": "rto",
                "balanced": False, "critical_pair_runway": req, "grid_points": 10,
                "lowest_cto": {"liftoff_speed": None, "cdp_height": None,
                               "cto_distance": None, "status": "off", "regime": None},
                "runway_speeds": [], "cto_speeds": [], "takeoffs_flown": 7, "fallbacks": 0}

    monkeypatch.setattr(chart_run, "_condition_job", job)
    return asked


def _mw_spec():
    return chart.build_spec(cli={"weights_lb": [12000, 23000], "altitudes_ft": [0],
                                 "isa_deviation_c": [0]})


@pytest.mark.parametrize("length_ft", [1500.0, 2000.0, 2345.6, 3500.0])
def test_max_weight_bisection_finds_the_root_of_a_line(monkeypatch, length_ft):
    asked = _linear_runway(monkeypatch, feet_at_12000=800.0, feet_per_lb=0.25)
    res = chart.max_weight(_mw_spec(), length_ft, step_lb=250.0, workers=1, progress=False)
    root = 12000.0 + (length_ft - 800.0) / 0.25        # the exact heaviest weight that fits
    w = res["max_gross_weight_lb"]
    assert res["status"] == "ok"
    assert w <= root < w + 250.0
    assert res["bracket_lb"] == [w, w + 250.0]
    assert (w - 12000.0) % 250.0 == 0.0
    assert res["condition"]["required_runway_ft"] <= length_ft
    assert res["next_condition"]["required_runway_ft"] > length_ft
    # bisection: about log2(11000 / 250) = 5.5 halvings after the two ends
    assert len(asked) <= 2 + 6 and len(set(asked)) == len(asked)


def test_max_weight_not_ok_counts_as_not_fitting(monkeypatch):
    _linear_runway(monkeypatch, feet_at_12000=800.0, feet_per_lb=0.25, bad_above=18100.0)
    res = chart.max_weight(_mw_spec(), 5000.0, step_lb=250.0, workers=1, progress=False)
    # the line fits up to 28,800 lb, but nothing above 18,100 lb is ok
    w = res["max_gross_weight_lb"]
    assert res["status"] == "ok" and w <= 18100.0 < w + 250.0
    assert res["next_condition"]["status"] == "inconclusive"
    assert any("counted as not fitting" in n for n in res["notes"])


def test_max_weight_named_ends(monkeypatch):
    _linear_runway(monkeypatch, feet_at_12000=800.0, feet_per_lb=0.25)
    heavy = chart.max_weight(_mw_spec(), 4000.0, workers=1, progress=False)
    assert heavy["status"] == "heaviest_fits" and heavy["max_gross_weight_lb"] == 23000.0
    light = chart.max_weight(_mw_spec(), 700.0, workers=1, progress=False)
    assert light["status"] == "lightest_does_not_fit" and light["max_gross_weight_lb"] is None
    assert light["bracket_lb"] == [None, 12000.0]


def test_max_weight_command_json(monkeypatch, capsys):
    _linear_runway(monkeypatch, feet_at_12000=800.0, feet_per_lb=0.25)
    code = cli.main(["max-weight", "--runway-ft", "2000", "--altitude-ft", "0", "--oat-c",
                     "isa", "--workers", "1", "--json", "--quiet"])
    out = capsys.readouterr()
    assert code == 0, out.err
    doc = json.loads(out.out)
    assert doc["status"] == "ok" and doc["max_gross_weight_lb"] == 16750.0
    assert doc["bracket_lb"] == [16750.0, 17000.0] and doc["step_lb"] == 250.0
    assert doc["weight_range_lb"] == [12000.0, 23000.0]      # the vehicle's limits
    for key in ("optimal_liftoff_speed_kt", "optimal_cdp_height_ft", "rto_distance_ft",
                "cto_distance_ft", "required_runway_ft"):
        assert doc[key] is not None, key
    assert doc["required_runway_ft"] == pytest.approx(800.0 + 0.25 * 4750.0)
    assert doc["mjroll_version"] and doc["provenance"]["scenario_sha256"]


def test_max_weight_table_interpolates_between_ok_weights():
    def row(w, req, status="ok", alt=0.0):
        return {"gross_weight_lb": w, "pressure_altitude_ft": alt, "oat_c": 15.0,
                "isa_deviation_c": 0.0, "density_altitude_ft": alt, "wind_kt": 0.0,
                "status": status, "required_runway_ft": req}

    rows = [row(17000, 1500.0), row(19000, 2500.0), row(21000, None, "not_possible"),
            row(17000, 1900.0, alt=4000.0), row(19000, 3100.0, alt=4000.0)]
    table = chart.max_weight_table(rows, [2000.0, 2800.0, 1000.0])
    by = {(t["runway_length_ft"], t["pressure_altitude_ft"]): t for t in table}
    # 2000 ft at sea level: on the line through (17000, 1500) and (19000, 2500)
    t = by[(2000.0, 0.0)]
    assert t["basis"] == "interpolated"
    assert t["max_gross_weight_lb"] == pytest.approx(17000 + 500 / 1000 * 2000)
    # 2800 ft at sea level: 19000 fits, 21000 is not ok: no interpolation
    t = by[(2800.0, 0.0)]
    assert t["basis"] == "at_least" and t["max_gross_weight_lb"] == 19000
    # 2800 ft at 4000 ft: the heaviest flown weight fits
    assert by[(2800.0, 4000.0)]["max_gross_weight_lb"] == pytest.approx(
        17000 + 900 / 1200 * 2000)
    # 1000 ft: nothing fits
    assert by[(1000.0, 0.0)]["basis"] == "below_lightest"
    assert by[(1000.0, 0.0)]["max_gross_weight_lb"] is None


# ------------------------------------------------------- the liftoff-speed search, brute force


def _drive(search, value):
    """Run a liftoff-speed search to its end on a stand-in objective; returns the speeds
    flown."""
    flown = []
    todo = search.first()
    while todo:
        for v in todo:
            flown.append(v)
            search.add({"liftoff_speed": v, "value": value(v)})
        todo = search.next()
    return flown


@pytest.mark.parametrize("start_kt", [None, 30.0, 60.0])
def test_speed_search_finds_the_grid_optimum_past_an_unusable_edge(start_kt):
    """No safe CDP below 42 kt, a minimum at 44 kt, a long runway just below TOSS (50 kt)
    and a fair one at TOSS: wherever it starts, the search must do at least as well as
    flying every grid speed (brute force)."""
    toss = 51.09 * KT

    def value(v):
        kt = v / KT
        if kt < 42.0:
            return None
        if abs(kt - 50.0) < 1e-6:
            return 1000.0
        if abs(v - toss) < 1e-6:
            return 300.0
        return (kt - 44.0) ** 2 + 100.0

    grid = tuple(v * KT for v in range(30, 61, 5))
    search = chart._SpeedSearch(grid, toss, True, 2.5 * KT, lambda r: r["value"],
                                start=None if start_kt is None else start_kt * KT)
    flown = _drive(search, value)
    brute = min(x for x in (value(v) for v in list(grid) + [toss]) if x is not None)
    best = search.best()
    assert best["value"] <= brute
    assert abs(best["liftoff_speed"] / KT - 44.0) <= 2.5
    assert len(flown) <= len(grid) + 4


# ------------------------------------------------------------------- flown: the small chart


@pytest.fixture(scope="module")
def flown(tmp_path_factory):
    """The small chart, flown once on a 2-process pool with --out."""
    folder = tmp_path_factory.mktemp("chart")
    spec_path = _write_spec(folder)
    spec = chart.build_spec(chart.load_spec(spec_path))
    from mjroll import outputs

    prov = outputs.provenance(None, overrides=spec.fixed, scenario_file=spec.scenario_path)
    out = folder / "out"
    results = chart.run_chart(spec, workers=2, out_dir=out, progress=False, provenance=prov)
    doc = chart.chart_document(spec, results, prov)
    paths = chart.write_outputs(out, doc)
    return {"spec": spec, "results": results, "doc": doc, "paths": paths, "out": out,
            "folder": folder}


def _check_grows(rows):
    """The required runway grows with the weight (same altitude and temperature) and with
    the density altitude (same weight) wherever both conditions are ok; returns the number
    of pairs compared."""
    ok = [c for c in rows if c["status"] == "ok"]
    pairs = 0
    for c in ok:
        for c2 in ok:
            same_air = (c2["pressure_altitude_ft"], c2["oat_c"], c2["wind_kt"]) == (
                c["pressure_altitude_ft"], c["oat_c"], c["wind_kt"])
            if same_air and c2["gross_weight_lb"] > c["gross_weight_lb"]:
                assert c2["required_runway_ft"] > c["required_runway_ft"], (c, c2)
                pairs += 1
            if (c2["gross_weight_lb"] == c["gross_weight_lb"] and c2["wind_kt"] == c["wind_kt"]
                    and c2["density_altitude_ft"] > c["density_altitude_ft"]):
                assert c2["required_runway_ft"] > c["required_runway_ft"], (c, c2)
                pairs += 1
    return pairs


@pytest.mark.slow
@pytest.mark.skipif(not os.environ.get("MJROLL_SLOW_TESTS"),
                    reason="about 5 min on 2 cores: set MJROLL_SLOW_TESTS=1 to run it")
def test_must_show_chart_grows_with_weight_and_density_altitude():
    """The must-show chart (12 conditions, default search: about 5 min on 2 cores). Run
    with ``MJROLL_SLOW_TESTS=1`` (nothing in the suite deselects ``slow`` by default)."""
    spec = chart.build_spec(chart.load_spec(REPO / "scenarios" / "charts" /
                                            "chart_must_show.yaml"))
    results = chart.run_chart(spec, workers=2, progress=False)
    from mjroll import outputs

    doc = chart.chart_document(spec, results, outputs.provenance(
        None, scenario_file=spec.scenario_path))
    assert _check_grows(doc["conditions"]) >= 9


def test_required_runway_grows_with_weight_and_density_altitude(flown):
    rows = flown["doc"]["conditions"]
    ok = {(c["gross_weight_lb"], c["pressure_altitude_ft"]): c for c in rows
          if c["status"] == "ok"}
    # the test is only worth something if most of the small chart is ok
    assert len(ok) >= 4, [(c["gross_weight_lb"], c["pressure_altitude_ft"], c["status"],
                           c["notes"]) for c in rows]
    assert _check_grows(rows) >= 6
    # and every ok row is a consistent Category A answer
    for c in ok.values():
        assert c["required_runway_ft"] == pytest.approx(max(c["rto_distance_ft"],
                                                            c["cto_distance_ft"]))
        assert c["optimal_liftoff_speed_kt"] <= c["toss_kt"] + 1e-6
        assert c["critical_case"] in ("rto", "cto")


def test_json_keys_of_the_issue(flown):
    doc = flown["doc"]
    keys = ("gross_weight_lb", "pressure_altitude_ft", "oat_c", "wind_kt", "toss_kt",
            "v_min_kt", "v_y_kt", "takeoff_torque_available_pct", "oei_torque_available_pct",
            "optimal_liftoff_speed_kt", "optimal_cdp_height_ft", "required_runway_ft",
            "rto_distance_ft", "cto_distance_ft", "critical_case", "status")
    for c in doc["conditions"]:
        assert set(keys) <= set(c)
        assert c["status"] in chart.STATUSES
    assert doc["mjroll_version"] and doc["provenance"]["scenario_sha256"]
    assert len(doc["conditions"]) == len(WEIGHTS) * len(ALTITUDES)
    json.dumps(doc, allow_nan=False)


def test_out_writes_csv_jsonl_figures_and_a_self_contained_page(flown):
    paths = flown["paths"]
    for p in paths.values():
        assert Path(p).is_file() and Path(p).stat().st_size > 0, p
    csv_lines = Path(paths["csv"]).read_text().splitlines()
    assert csv_lines[0].split(",")[:3] == ["gross_weight_lb", "pressure_altitude_ft", "oat_c"]
    assert len(csv_lines) == 1 + len(WEIGHTS) * len(ALTITUDES)
    assert len(_records(paths["jsonl"])) == len(WEIGHTS) * len(ALTITUDES)
    page = Path(paths["html"]).read_text()
    assert page.count("data:image/png;base64,") == 3
    assert "src=\"http" not in page and "href=\"http" not in page
    assert flown["doc"]["scenario_sha256"] in page and flown["doc"]["mjroll_version"] in page
    for png in ("runway", "speeds", "max_weight"):
        assert Path(paths[png]).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_max_weight_inverts_the_chart(flown):
    """The heaviest weight for a runway between two flown weights' required runways is the
    lighter one, one step below the heavier (the chart's own numbers decide)."""
    rows = [c for c in flown["doc"]["conditions"] if c["pressure_altitude_ft"] == ALTITUDES[0]]
    rows.sort(key=lambda c: c["gross_weight_lb"])
    assert all(c["status"] == "ok" for c in rows), [(c["gross_weight_lb"], c["status"])
                                                     for c in rows]
    a, b = rows[1], rows[2]
    length = 0.5 * (a["required_runway_ft"] + b["required_runway_ft"])
    step = b["gross_weight_lb"] - a["gross_weight_lb"]
    spec = chart.build_spec(chart.load_spec(flown["folder"] / "spec.yaml"),
                            cli={"weights_lb": [rows[0]["gross_weight_lb"],
                                                b["gross_weight_lb"]],
                                 "altitudes_ft": [ALTITUDES[0]]})
    res = chart.max_weight(spec, length, step_lb=step, workers=2, progress=False)
    w = res["max_gross_weight_lb"]
    assert res["status"] == "ok" and res["bracket_lb"] == [w, w + step]
    by_weight = {c["gross_weight_lb"]: c for c in rows}
    # the chart says: the required runway at w fits, one step heavier it does not
    assert by_weight[w]["required_runway_ft"] <= length < by_weight[w + step]["required_runway_ft"]
    assert w == a["gross_weight_lb"]
    # and max-weight's own figures at w are the chart's (same condition, same search)
    assert res["condition"]["required_runway_ft"] == by_weight[w]["required_runway_ft"]


def test_dask_local_cluster_and_process_pool_give_identical_numbers(flown, tmp_path):
    distributed = pytest.importorskip("distributed")
    spec = chart.build_spec(chart.load_spec(flown["folder"] / "spec.yaml"),
                            cli={"weights_lb": WEIGHTS[:2], "altitudes_ft": ALTITUDES[:1]})
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        dask = chart.run_chart(spec, scheduler=cluster.scheduler_address, progress=False,
                               out_dir=tmp_path / "dask")
    pool = {r["condition"]: r["result"] for r in flown["results"]}
    for r in dask:
        assert r["result"] == pool[r["condition"]]
    pool_records = _records(flown["paths"]["jsonl"])
    for rid, rec in _records(tmp_path / "dask" / chart.JSONL_FILE).items():
        assert rec == pool_records[rid]


def test_killed_chart_resumed_loses_nothing(flown, tmp_path):
    """Kill ``mjroll chart`` (SIGKILL) once its first condition is in the JSONL file, resume
    it, and compare with the uninterrupted run (the fixture's, same conditions)."""
    spec_path = _write_spec(tmp_path, weights=WEIGHTS[:2], altitudes=ALTITUDES[:1])
    out = tmp_path / "out"
    jsonl = out / chart.JSONL_FILE
    env = dict(os.environ, MUJOCO_GL="egl")
    proc = subprocess.Popen([sys.executable, "-m", "mjroll", "chart", str(spec_path), "--out",
                             str(out), "--workers", "1", "--quiet"], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and proc.poll() is None:
            if jsonl.is_file() and jsonl.read_text().count("\n") >= 1:
                break
            time.sleep(0.1)
        assert proc.poll() is None, "the chart finished before it could be killed"
        os.killpg(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(timeout=60)
    cut = _records(jsonl)
    assert len(cut) == 1
    done = _cli("chart", str(spec_path), "--out", str(out), "--workers", "1", "--quiet",
                "--resume", "--json")
    assert done.returncode == 0, done.stderr
    resumed = _records(jsonl)
    assert len(resumed) == 2 and set(cut) <= set(resumed)
    full = _records(flown["paths"]["jsonl"])
    for rid, rec in resumed.items():
        assert rec == full[rid]
    doc = json.loads(done.stdout)
    assert doc["conditions_flown"] == 1
    fixture_rows = {(c["gross_weight_lb"], c["pressure_altitude_ft"]): c
                    for c in flown["doc"]["conditions"]}
    for c in doc["conditions"]:
        assert c == fixture_rows[(c["gross_weight_lb"], c["pressure_altitude_ft"])]


def test_cpu_time_counts_every_process(tmp_path):
    """chart.json's cpu_time_s is the CPU of the command's every process: one condition on 2
    workers flies its liftoff speeds on a pool whose workers do most of the flying (the
    figure used to count only the main process: 2.6 s where 23.1 s was used). The reference
    is brute force: /proc polled for every process of the command's session (proc_tree); what it adds to
    cpu_time_s is the command's own start-up and the writing of the figures and the page."""
    spec_path = _write_spec(tmp_path, weights=WEIGHTS[:1], altitudes=ALTITUDES[:1])
    out = tmp_path / "out"
    env = dict(os.environ, MUJOCO_GL="egl")
    proc = subprocess.Popen([sys.executable, "-m", "mjroll", "chart", str(spec_path), "--out",
                             str(out), "--workers", "2", "--quiet"], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)
    total, n_proc = session_cpu(proc)
    assert proc.returncode == 0, proc.stderr.read()
    doc = json.loads((out / "chart.json").read_text())
    assert doc["conditions_flown"] == 1 and n_proc >= 3   # the command, a forkserver, workers
    assert doc["cpu_time_s"] <= total + 0.5, (doc["cpu_time_s"], total)
    assert doc["cpu_time_s"] >= 0.6 * total, (doc["cpu_time_s"], total)
