"""A vehicle with a fourth wheel flies with no code edit: the wheels are a list in its data.

The test copies the bundled AH-64A folder (``assets/apache`` with the MJCF and scene it names)
into a temporary folder of vehicles (``MJROLL_VEHICLES_DIR``, :mod:`mjroll.vehicles`) as
``apache4`` and splits its tail wheel into a left/right pair, as data only:

* the MJCF (ElementTree): the tail gear (arm body ``arm_tail`` with its wheel, the strut top
  site, the strut tendon, the touch sensor) is copied as ``*_tail2``, the two legs moved
  0.2 m to either side of the centreline; the parked keyframe gets the copy's two joints (arm
  hinge and wheel spin, appended last in the body tree, so last in qpos);
* the manifest: the ``tail`` wheel and a fourth wheel ``tail2``, both of a new strut type
  ``tail_pair``;
* the gear data: ``strut_tail_pair``, the tail strut at half the piston area, gas volume,
  orifice and friction (the same pressures, so half the force: each leg of the pair carries
  half the tail load at the same 40 % stroke).

Checks, against references that are not the code's: at rest the four tyre loads sum to the
weight (vertical equilibrium, sum N = m g, with m the scenario's 21,000 lb and g the scene's
9.80665 m/s^2); the pair shares the tail load equally (mirror symmetry); ``mjroll validate`` and
``mjroll run`` of the parked scenario and of a short continued takeoff with ``vehicle.model:
apache4`` end with a named outcome, and the history and summary carry the fourth wheel's
columns.
"""

from __future__ import annotations

import copy
import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from vehicle_copy import copy_apache
import yaml

from mjroll import cli

ROOT = Path(__file__).resolve().parents[2]
NAME = "apache4"
LB, G = 0.45359237, 9.80665        # [kg], [m/s^2] (the scene's gravity)
SHIFT = 0.2                        # [m] each tail leg off the centreline


def _rename(element, old, new):
    for e in element.iter():
        for attr in ("name", "site"):
            value = e.get(attr)
            if value is not None and value.endswith(old):
                e.set(attr, value[: -len(old)] + new)
            elif value is not None and attr == "name":
                e.set(attr, value + "_2")   # visual geoms: any unique name


def _shift_y(element, dy):
    pos = [float(v) for v in element.get("pos").split()]
    pos[1] += dy
    element.set("pos", " ".join(f"{v:.6g}" for v in pos))


def _split_tail_wheel(xml_path: Path) -> None:
    tree = ET.parse(xml_path)
    root = tree.getroot()
    fuselage = root.find(".//body[@name='fuselage']")
    arm = fuselage.find("body[@name='arm_tail']")
    top = fuselage.find("site[@name='strut_top_tail']")
    arm2, top2 = copy.deepcopy(arm), copy.deepcopy(top)
    for e in (arm2, top2):
        _rename(e, "_tail", "_tail2")
    _shift_y(arm, SHIFT)
    _shift_y(top, SHIFT)
    _shift_y(arm2, -SHIFT)
    _shift_y(top2, -SHIFT)
    fuselage.append(top2)
    fuselage.append(arm2)   # last in the body tree: its two joints are the last in qpos
    tendon = root.find("tendon/spatial[@name='strut_tail']")
    tendon2 = copy.deepcopy(tendon)
    _rename(tendon2, "_tail", "_tail2")
    root.find("tendon").append(tendon2)
    sensor = copy.deepcopy(root.find("sensor/touch[@name='tire_load_tail']"))
    _rename(sensor, "_tail", "_tail2")
    root.find("sensor").append(sensor)
    key = root.find("keyframe/key[@name='parked']")
    qpos = key.get("qpos").split()
    key.set("qpos", " ".join(qpos + qpos[-2:]))   # the copy's arm and wheel as the tail's
    unsprung = root.find("custom/numeric[@name='unsprung_mass']")
    unsprung.set("data", "200")   # + the copy's 20-kg arm and 10-kg wheel
    tree.write(xml_path)


def _halve_strut(section: dict) -> dict:
    out = copy.deepcopy(section)
    for key in ("piston_area_m2", "gas_volume_extended_m3", "orifice_compression_n_s2_per_m2",
                "orifice_rebound_n_s2_per_m2", "orifice_relief_force_n", "seal_friction_n"):
        out[key]["value"] = 0.5 * out[key]["value"]
        out[key]["source"] = "half the AH-64A tail strut's (tests/model/test_fourth_wheel.py)"
    return out


def _four_wheel_copy(base: Path, name: str, *, wingless: bool = False) -> Path:
    """``base/name``: the Apache folder with its tail wheel split into a pair (and, if
    ``wingless``, without its stub wing), its MJCF and scene beside it; returns ``base``."""
    copy_apache(base, name)
    _split_tail_wheel(base / "apache.xml")
    if wingless:
        _drop_wing(base / name / "forces.yaml", base / "apache.xml")
    manifest = base / name / "vehicle.yaml"
    raw = yaml.safe_load(manifest.read_text())
    raw["name"] = name
    raw["wheels"] = [w for w in raw["wheels"] if w["role"] == "main"] + [
        {"name": n, "role": "tail", "strut": "tail_pair", "tire": "tail", "braked": False}
        for n in ("tail", "tail2")]
    manifest.write_text(yaml.safe_dump(raw, sort_keys=False))
    gear = base / name / "gear.yaml"
    raw = yaml.safe_load(gear.read_text())
    raw["strut_tail_pair"] = _halve_strut(raw.pop("strut_tail"))
    gear.write_text(yaml.safe_dump(raw, sort_keys=False))
    return base


def _drop_wing(forces_path: Path, mjcf_path: Path) -> None:
    """The stub wing out of the copy: its force-data entry and its MJCF site (the wing's site is
    required only by the wing)."""
    raw = yaml.safe_load(forces_path.read_text())
    del raw["surfaces"]["wing"]
    forces_path.write_text(yaml.safe_dump(raw, sort_keys=False))
    tree = ET.parse(mjcf_path)
    fuselage = tree.getroot().find(".//body[@name='fuselage']")
    fuselage.remove(fuselage.find("site[@name='wing_ac']"))
    tree.write(mjcf_path)


@pytest.fixture(scope="module")
def vehicles_dir(tmp_path_factory):
    return _four_wheel_copy(tmp_path_factory.mktemp("vehicles"), NAME)


@pytest.fixture
def env(vehicles_dir, monkeypatch):
    monkeypatch.setenv("MJROLL_VEHICLES_DIR", str(vehicles_dir))
    return vehicles_dir


def _run(tmp_path, scenario, *sets):
    out = tmp_path / "out"
    args = ["run", str(ROOT / "scenarios" / scenario), "--out", str(out),
            "--set", f"vehicle.model={NAME}"]
    for s in sets:
        args += ["--set", s]
    assert cli.main(args) == 0
    summary = json.loads((out / "summary.json").read_text())
    header = (out / "history.csv").read_text().split("\n", 1)[0].split(",")
    return summary, header


def test_the_copy_validates_with_four_wheels(env):
    from mjroll.vehicle_check import check_vehicle

    spec = check_vehicle(NAME)
    assert spec.wheel_names == ("left", "right", "tail", "tail2")
    assert cli.main(["validate", str(ROOT / "scenarios" / "parked.yaml"),
                     "--set", f"vehicle.model={NAME}"]) == 0


def test_four_wheels_settle_with_the_loads_summing_to_the_weight(env, tmp_path):
    summary, header = _run(tmp_path, "parked.yaml")
    assert summary["outcome"] == "success"
    loads = [summary[f"tire_load_{w}_lbf"] for w in ("left", "right", "tail", "tail2")]
    # Vertical equilibrium at rest: sum N = m g = 21,000 lbf (m = 21,000 lb, g standard).
    # The residual is the aircraft's vertical acceleration after 3 s of settling and 5 s at
    # rest; a settled gear has it well under 0.1 % of g (the AH-64A's parked run: 0.001 %).
    weight_lbf = 21000.0 * LB * G / 4.4482216152605
    assert sum(loads) == pytest.approx(weight_lbf, rel=1e-3)
    # every tyre carries load; the pair shares the tail's equally (mirror symmetry about the
    # centreline), the mains likewise
    assert min(loads) > 0.05 * weight_lbf
    assert loads[2] == pytest.approx(loads[3], rel=0.02)
    assert loads[0] == pytest.approx(loads[1], rel=0.02)
    # the share on the tail pair is the lever-arm split of the CG between the gears
    assert summary["tail_load_fraction_pct"] == pytest.approx(
        summary["tail_load_fraction_lever_arm_pct"], abs=2.0)
    for column in ("wheel_height_tail2_ft", "tire_load_tail2_lbf", "strut_stroke_tail2_in"):
        assert column in header


def test_a_takeoff_with_four_wheels_runs_to_a_named_outcome(env, tmp_path):
    # 12 s of the paper's takeoff: the ground roll at 50 % torque has not reached the 45-kt
    # liftoff speed yet (about 90 ft rolled), which the procedure names no_liftoff
    summary, header = _run(tmp_path, "paper_fig5.yaml", "stop.max_time_s=12")
    assert summary["outcome"] == "no_liftoff"
    assert "not reached on the runway" in summary["reason"]
    assert summary["distance_ft"] > 30.0
    assert "tire_load_tail2_lbf" in header and "wheel_height_tail2_ft" in header
    # the braked wheels are the mains of the list: brakes off on the roll, all four rolling
    assert all(summary[f"peak_tire_load_{w}_lbf"] > 0 for w in ("left", "right", "tail", "tail2"))


@pytest.mark.slow
def test_the_paper_takeoff_with_four_wheels_succeeds_near_the_three_wheel_distance(env, tmp_path):
    # The split tail gear carries the same load at the same stroke as the single one, so the
    # takeoff should be the AH-64A's of paper Fig. 5 (CTO distance 3632 ft, mjroll's
    # regression value) to within the gear's share of the ground roll: 3 %.
    summary, _ = _run(tmp_path, "paper_fig5.yaml")
    assert summary["outcome"] == "success"
    assert summary["cto_distance_ft"] == pytest.approx(3632.3, rel=0.03)


# --------------------------------------------------------------------------- another shape
SHAPED = "apache4w"


@pytest.fixture(scope="module")
def shaped_dir(tmp_path_factory):
    """A copy of the Apache folder without its stub wing and with a fourth wheel: data only."""
    return _four_wheel_copy(tmp_path_factory.mktemp("shaped"), SHAPED, wingless=True)


@pytest.mark.slow
def test_a_wingless_four_wheel_copy_flies_run_and_runway(shaped_dir, tmp_path, monkeypatch,
                                                          capsys):
    """The issue's must-show: no wing, a fourth wheel, ``run`` and ``runway`` with no code
    edit, each ending in a stated answer.

    Without its stub wing the aircraft needs more power in forward flight (the wing carries
    part of the weight there: q S C_L ~ 500 Pa x 6 m^2 x 0.3 ~ 1 kN at 55 kt, and its lift costs
    less power than the rotor's), so its minimum-power speed and its TOSS rise above the
    AH-64A's (mjroll: V_MIN 55.4, TOSS 61.1 KTAS); measured 57.9 and 64.7 KTAS. At the paper's
    74-ft CDP its one-engine dive then ends below the 15-ft floor (a named outcome, measured
    12.7 ft); with the CDP at 100 ft the continued takeoff succeeds, and the required runway
    of the Category A takeoff there is, by its definition (FAR 29.53-29.62), the largest
    distance any failure point needed, and at least the distance to the CDP."""
    monkeypatch.setenv("MJROLL_VEHICLES_DIR", str(shaped_dir))
    from mjroll.vehicle_check import check_vehicle

    spec = check_vehicle(SHAPED)
    assert spec.wheel_names == ("left", "right", "tail", "tail2")

    def run(*sets):
        out = tmp_path / f"run{len(list(tmp_path.iterdir()))}"
        args = ["run", str(ROOT / "scenarios" / "paper_fig5.yaml"), "--quiet", "--out", str(out),
                "--set", f"vehicle.model={SHAPED}"]
        for item in sets:
            args += ["--set", item]
        assert cli.main(args) == 0, capsys.readouterr().err
        return json.loads((out / "summary.json").read_text())

    paper = run()
    assert paper["toss_kt"] > 61.13 + 1.0 and paper["v_min_kt"] > 55.41 + 1.0
    assert paper["outcome"] in ("success", "below_15ft"), paper["reason"]
    higher = run("procedure.cdp_height_ft=100")
    assert higher["outcome"] == "success", higher.get("reason")
    assert higher["min_wheel_height_ft"] >= 15.0
    capsys.readouterr()
    assert cli.main(["runway", str(ROOT / "scenarios" / "category_a.yaml"), "--quiet", "--json",
                     "--workers", "1", "--spacing-s", "5", "--out", str(tmp_path / "runway"),
                     "--set", f"vehicle.model={SHAPED}",
                     "--set", "procedure.cdp_height_ft=100"]) == 0
    doc = json.loads(capsys.readouterr().out)
    # every failure point ends in a stated outcome; the verdict is recounted from them here
    points = doc["failures"]
    assert len(points) >= 10
    assert all(p["decision"] in ("reject", "continue") and p["outcome"] for p in points)
    unsafe = [p for p in points if p["outcome"] not in ("stopped", "success")]
    assert doc["unsafe_points"] == len(unsafe)
    stops = [p["distance_needed_ft"] for p in points if p["outcome"] == "stopped"]
    goes = [p["distance_needed_ft"] for p in points if p["outcome"] == "success"]
    assert doc["rto_distance_ft"] == pytest.approx(max(stops), rel=1e-12)
    assert doc["cto_distance_ft"] == pytest.approx(max(goes), rel=1e-12)
    if unsafe:   # measured: with 1 s of recognition the failures at the CDP dive below 15 ft
        assert doc["safe"] is False and doc["required_runway_ft"] is None
    else:
        assert doc["required_runway_ft"] == pytest.approx(max(stops + goes), rel=1e-12)
