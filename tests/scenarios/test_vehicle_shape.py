"""A vehicle folder of another shape flies with no code edit: the Apache without its stub wing,
and the Apache with three engines.

The copy of ``assets/apache`` (with its MJCF and scene beside it, as the manifest names them
``../apache.xml``) loses the ``surfaces.wing`` entry of its force data and the ``wing_ac`` site
of its MJCF; ``MJROLL_VEHICLES_DIR`` points mjroll at it. It validates, and a short
all-engines takeoff (lift-off at 20 KTAS, end at a 10-ft wheel height, 30 s) ends with the
outcome ``success`` and a lift-off and takeoff distance. The full data file against the
wingless MJCF is refused in one line (the wing's site is required by the wing).

The three-engine copy has ``engine.count: 3`` and per-engine ratings lowered to 40 % (all
engines and 2.5-min contingency) and 35 % (30 min) so that N shows through the 100 %
transmission limit: all engines ``min(3 x 40, 100) = 100 %``, one inoperative ``2 x 40 = 80 %``
(a two-engine copy would have 40 %). An engine fails at a 5-ft wheel height after a 25-KTAS
lift-off; 3 s later (7 time constants of the survivors' 0.7-s rise, the failed engine's output
e^-6 of what it was) the torque available is 80 % to within 0.5 %.
"""

import csv
import re
from pathlib import Path

import pytest
from vehicle_copy import copy_apache, flat_summary, scenario_for

from mjroll import cli

NAME = "wingless"


def _drop_wing(text: str) -> str:
    start = text.index("\n  wing:\n")
    end = text.index("\n  stabilator:\n")
    return text[:start] + text[end:]


def _folder(base: Path, drop_data=True) -> Path:
    copy_apache(base, NAME)
    if drop_data:
        forces = base / NAME / "forces.yaml"
        forces.write_text(_drop_wing(forces.read_text(encoding="utf-8")), encoding="utf-8")
    mjcf = base / "apache.xml"
    text = mjcf.read_text(encoding="utf-8")
    changed = re.sub(r'\s*<site name="wing_ac"[^>]*/>', "", text)
    assert changed != text
    mjcf.write_text(changed, encoding="utf-8")
    return scenario_for(base / "scenario.yaml", "paper_aeo.yaml", NAME)


@pytest.fixture
def env(tmp_path, monkeypatch):
    monkeypatch.setenv("MJROLL_VEHICLES_DIR", str(tmp_path))
    monkeypatch.setenv("MJROLL_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path


def test_the_wingless_apache_validates_and_flies(env, capsys):
    scenario = _folder(env)
    assert cli.main(["validate", str(scenario)]) == 0, capsys.readouterr().err
    out = env / "out"
    code = cli.main(["run", str(scenario), "--quiet", "--out", str(out),
                     "--set", "stop.max_time_s=90", "--set", "procedure.liftoff_speed_kt=20",
                     "--set", "procedure.end_height_ft=10"])
    assert code == 0, capsys.readouterr().err
    flat = flat_summary(out)
    assert flat["outcome"] == "success", flat.get("reason")
    # it rolled, lifted off and climbed to 10 ft: 20 KTAS is reached on the runway
    assert 50.0 < flat["liftoff_distance_ft"] < flat["takeoff_distance_ft"] < 3000.0


def test_the_wing_data_with_a_wingless_mjcf_is_refused_in_one_line(env, capsys):
    scenario = _folder(env, drop_data=False)
    assert cli.main(["validate", str(scenario)]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "forces.yaml: surfaces.wing.site = 'wing_ac'" in err, err


def test_a_three_engine_apache_flies_an_engine_failure_on_its_two_survivors(env, capsys):
    name = "three"
    forces = copy_apache(env, name) / "forces.yaml"
    text = forces.read_text(encoding="utf-8")
    for key, old, new in (("count", 2, 3), ("aeo_engine_limit_pct", 57.0, 40.0),
                          ("oei_contingency_pct", 61.0, 40.0), ("oei_30min_pct", 57.0, 35.0)):
        old, new = f"  {key}: {{value: {old},", f"  {key}: {{value: {new},"
        assert old in text, old
        text = text.replace(old, new)
    forces.write_text(text, encoding="utf-8")
    scenario = scenario_for(env / "three.yaml", "paper_fig5.yaml", name)
    out = env / "out3"
    code = cli.main(["run", str(scenario), "--quiet", "--out", str(out),
                     "--set", "engine_failure.at=height", "--set", "engine_failure.height_ft=5",
                     "--set", "procedure.liftoff_speed_kt=25", "--set", "stop.max_time_s=100"])
    assert code == 0, capsys.readouterr().err
    flat = flat_summary(out)
    assert flat["outcome"] in ("success", "cto_not_reached"), flat.get("reason")
    assert flat["takeoff_torque_available_pct"] == pytest.approx(100.0, abs=1e-9)
    assert flat["oei_torque_available_pct"] == pytest.approx(80.0, abs=1e-9)
    t_fail = flat["engine_failure_time_s"]
    assert t_fail > 0 and flat["min_wheel_height_ft"] > 0.0     # it flew on after the failure
    with (out / "history.csv").open() as fh:
        rows = [r for r in csv.DictReader(fh) if float(r["time_s"]) > t_fail + 3.0]
    assert len(rows) > 100
    available = [float(r["torque_available_pct"]) for r in rows]
    assert min(available) == pytest.approx(80.0, abs=0.5)
    assert max(available) == pytest.approx(80.0, abs=0.5)
