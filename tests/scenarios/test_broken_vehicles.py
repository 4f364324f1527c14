"""Forty-one broken vehicle folders, each refused by ``mjroll validate`` and ``mjroll run``.

Each case copies the bundled AH-64A folder (``assets/apache`` and the MJCF and scene it
names) into a temporary folder, breaks one thing (a typo in a key, a duplicate key, a zero, a
negative, NaN, a YAML 1.1 number trap, an alias, an unknown section, a missing MJCF name, a
missing file) and points a scenario at it the supported way: ``vehicle.model`` names the
folder and ``MJROLL_VEHICLES_DIR`` adds its parent to the vehicle search path
(:mod:`mjroll.vehicles`). Both commands must exit 2 with exactly one line on stderr that
names the broken file and is not an "internal error"; ``run`` must refuse before it flies
(it never writes a summary). The commands run in-process through :func:`mjroll.cli.main`;
a few also run as a subprocess, the way a user meets them.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from vehicle_copy import copy_apache, scenario_for

from mjroll import cli

ROOT = Path(__file__).resolve().parents[2]
NAME = "broken"


def _sub(old, new, count=1):
    """An edit replacing the first ``count`` occurrences of ``old`` (which must be there)."""
    def edit(text):
        assert old in text, old
        return text.replace(old, new, count)
    return edit


def _after(anchor, line):
    """An edit inserting ``line`` after the line holding ``anchor``."""
    def edit(text):
        lines = text.split("\n")
        i = next(k for k, l in enumerate(lines) if anchor in l)
        return "\n".join(lines[:i + 1] + [line] + lines[i + 1:])
    return edit


RADIUS = '  radius_m: {value: 7.315, grade: C, source: "[DOSSIER] s2 (R = 24.0 ft; several data files agree)"}'
BLADE = '  blade_mass_kg: {value: 72.1,'
OMEGA = '  omega_nominal_rad_per_s: {value: 30.26,'
WING_AREA = '  area_m2: {value: 6.0,'
PISTON = '  piston_area_m2: {value: 4.583e-3,'

# (case id, file in the vehicle folder (or a top-level MJCF), edit or None to delete, what
# the one line must contain)
CASES = [
    # the manifest
    ("manifest key typo", "broken/vehicle.yaml", _sub("force_data:", "forces_data:"),
     "did you mean 'force_data'"),
    ("manifest duplicate key", "broken/vehicle.yaml", _after("gear_data:", "gear_data: gear.yaml"),
     "duplicate key 'gear_data'"),
    ("manifest missing file", "broken/vehicle.yaml", _sub("gear_data: gear.yaml", "gear_data: gears.yaml"),
     "no such file"),
    ("manifest negative weight", "broken/vehicle.yaml", _sub("min: 12000", "min: -12000"),
     "limits.gross_weight_lb.min = -12000"),
    ("manifest unknown section", "broken/vehicle.yaml", lambda t: t + "\nextras: {a: 1}\n",
     "extras: unknown key"),
    ("manifest alias", "broken/vehicle.yaml",
     _sub("  pedal_deg:\n    value: 4.0", "  pedal_deg:\n    value: &v 4.0\n    other: *v"),
     "alias"),
    # the manifest's wheel list
    ("wheel duplicate name", "broken/vehicle.yaml",
     _sub("{name: right, role: main", "{name: left, role: main"),
     "wheels[1].name = 'left': duplicate wheel name"),
    ("wheel unknown key", "broken/vehicle.yaml", _sub("braked: false}", "braked: false, steer: true}"),
     "wheels[2].steer: unknown key"),
    ("wheel bad role", "broken/vehicle.yaml", _sub("role: tail,", "role: tial,"),
     "wheels[2].role = 'tial': allowed: main, tail, nose"),
    ("wheel missing strut type", "broken/vehicle.yaml", _sub("strut: tail,", "strut: tial,"),
     "wheels[2].strut = 'tial': allowed a strut type"),
    ("wheel without MJCF elements", "broken/vehicle.yaml",
     _after("{name: tail, role: tail", "  - {name: nose, role: nose, strut: tail, tire: tail, braked: false}"),
     "<body name='arm_nose'>"),
    # the force data
    ("forces duplicate radius", "broken/forces.yaml", _after("radius_m: {value: 7.315", RADIUS),
     "duplicate key 'radius_m'"),
    ("forces key typo", "broken/forces.yaml", _sub("  radius_m: {value: 7.315", "  radus_m: {value: 7.315"),
     "did you mean 'radius_m'"),
    ("forces wing area zero", "broken/forces.yaml", _sub(WING_AREA, "  area_m2: {value: 0,"),
     "wing.area_m2: value 0"),
    ("forces negative blade mass", "broken/forces.yaml", _sub(BLADE, "  blade_mass_kg: {value: -72.1,"),
     "main_rotor.blade_mass_kg: value -72.1"),
    ("forces rotor speed zero", "broken/forces.yaml", _sub(OMEGA, "  omega_nominal_rad_per_s: {value: 0,"),
     "omega_nominal_rad_per_s: value 0"),
    ("forces nan", "broken/forces.yaml", _sub(BLADE, "  blade_mass_kg: {value: .nan,"),
     "a finite number"),
    ("forces text value", "broken/forces.yaml", _sub(BLADE, "  blade_mass_kg: {value: heavy,"),
     "'heavy'"),
    ("forces octal-looking", "broken/forces.yaml", _sub(BLADE, "  blade_mass_kg: {value: 072,"),
     "leading zero"),
    ("forces sexagesimal", "broken/forces.yaml", _sub(BLADE, "  blade_mass_kg: {value: 1:12,"),
     "sexagesimal"),
    ("forces digit separators", "broken/forces.yaml", _sub(BLADE, "  blade_mass_kg: {value: 7_2,"),
     "underscores"),
    ("forces unknown section", "broken/forces.yaml", _sub("\ndrive:", "\ndrives:"),
     "did you mean 'drive'"),
    ("forces bad grade", "broken/forces.yaml", _sub("{value: 72.1, grade: C", "{value: 72.1, grade: Z"),
     "grade 'Z'"),
    ("forces yes for a boolean", "broken/forces.yaml", _sub("vertical: {value: false", "vertical: {value: no", 1),
     "true or false"),
    ("forces alias bomb", "broken/forces.yaml",
     lambda t: t + '\nlol: &a ["lol", "lol"]\nlol2: &b [*a, *a, *a]\nlol3: [*b, *b, *b]\n',
     "alias"),
    # the gear data
    ("gear key typo", "broken/gear.yaml", _sub(PISTON, "  piston_aera_m2: {value: 4.583e-3,"),
     "did you mean 'piston_area_m2'"),
    ("gear duplicate key", "broken/gear.yaml", _sub("\nrunway:\n", "\nrunway:\n  rolling_friction: {value: 0.1, grade: C, source: x}\n"),
     "duplicate key 'rolling_friction'"),
    ("gear negative piston area", "broken/gear.yaml", _sub(PISTON, "  piston_area_m2: {value: -4.583e-3,"),
     "strut_main.piston_area_m2 = -0.004583"),
    ("gear infinite", "broken/gear.yaml", _sub(PISTON, "  piston_area_m2: {value: .inf,"),
     "piston_area_m2 = inf"),
    ("gear unknown section", "broken/gear.yaml", lambda t: t + "\nwheels: {}\n", "wheels: unknown section"),
    # the paper pilot's gains
    ("gains key typo", "broken/paper_pilot.yaml", _sub("  t_lead_s: 0.5", "  t_led_s: 0.5"),
     "did you mean 't_lead_s'"),
    ("gains nan", "broken/paper_pilot.yaml", _sub("  kp: 0.1 ", "  kp: .nan "), "a finite number"),
    ("gains negative time", "broken/paper_pilot.yaml", _sub("  t_lead_s: 0.5", "  t_lead_s: -0.5"),
     "t_lead_s = -0.5"),
    ("gains collective limits crossed", "broken/paper_pilot.yaml",
     _sub("  min_deg: 0.0\n  max_deg: 22.0", "  min_deg: 22.0\n  max_deg: 0.0"),
     "collective.min_deg = 22.0 and collective.max_deg = 0.0: allowed: min below max"),
    # the MJCF contract
    ("mjcf renamed tyre geom", "apache.xml", _sub('<geom name="tire_left"', '<geom name="tyre_left"'),
     "<geom name='tire_left'>"),
    ("mjcf renamed site", "apache.xml", _sub('<site name="main_rotor_hub"', '<site name="rotor_hub"'),
     "<site name='main_rotor_hub'>"),
    # a lifting surface's site is required by the surface that names it (forces.yaml)
    ("mjcf renamed surface site", "apache.xml", _sub('<site name="wing_ac"', '<site name="wing_ref"'),
     "surfaces.wing.site = 'wing_ac': "),
    ("forces one engine", "broken/forces.yaml", _sub("  count: {value: 2,", "  count: {value: 1,"),
     "count 1: allowed: 2 or more engines"),
    ("forces surface key typo", "broken/forces.yaml",
     _sub("    site: {value: wing_ac", "    sight: {value: wing_ac"), "did you mean 'site'"),
    ("mjcf renamed runway", "runway_scene.xml", _sub('<geom name="runway"', '<geom name="strip"'),
     "<geom name='runway'>"),
    ("missing force data file", "broken/forces.yaml", None, "no such file"),
]
assert len(CASES) >= 30


def _make_case(base: Path, path: str, edit) -> Path:
    """The vehicle folder ``base/broken`` (a copy of assets/apache with its MJCF and scene
    beside it, as the manifest names them ``../apache.xml``) with one file broken, and a
    scenario flying it; returns the scenario path."""
    copy_apache(base, NAME)
    target = base / path
    if edit is None:
        target.unlink()
    else:
        text = target.read_text(encoding="utf-8")
        changed = edit(text)
        assert changed != text
        target.write_text(changed, encoding="utf-8")
    return scenario_for(base / "scenario.yaml", "paper_fig5.yaml", NAME)


@pytest.fixture
def env(tmp_path, monkeypatch):
    monkeypatch.setenv("MJROLL_VEHICLES_DIR", str(tmp_path))
    monkeypatch.setenv("MJROLL_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path


def _check_one_line(err: str, path: str, want: str):
    lines = err.strip("\n").split("\n")
    assert len(lines) == 1, err
    line = lines[0]
    assert line.startswith("mjroll: error: "), line
    assert "internal error" not in line, line
    assert Path(path).name in line, line  # the broken file is named
    assert want in line, line


@pytest.mark.parametrize("case_id, path, edit, want", CASES, ids=[c[0] for c in CASES])
def test_broken_vehicle_refused_by_validate_and_run(case_id, path, edit, want, env, capsys):
    scenario = _make_case(env, path, edit)
    for argv in (["validate", str(scenario)],
                 ["run", str(scenario), "--quiet", "--out", str(env / "out")]):
        code = cli.main(argv)
        captured = capsys.readouterr()
        assert code == 2, (argv[0], captured.err)
        _check_one_line(captured.err, path, want)
        assert not (env / "out" / "summary.json").exists()  # refused before flying


def test_unbroken_copy_validates(env, capsys):
    """The copy itself is a good vehicle: what breaks a case is its one edit."""
    scenario = _make_case(env, "broken/vehicle.yaml", lambda t: t + "\n# unchanged\n")
    assert cli.main(["validate", str(scenario)]) == 0, capsys.readouterr().err


@pytest.mark.parametrize("case_id", ["forces duplicate radius", "mjcf renamed tyre geom",
                                     "gear key typo"])
def test_broken_vehicle_refused_in_a_subprocess(case_id, tmp_path):
    _, path, edit, want = next(c for c in CASES if c[0] == case_id)
    scenario = _make_case(tmp_path, path, edit)
    environ = dict(os.environ, MJROLL_VEHICLES_DIR=str(tmp_path),
                   MJROLL_CACHE_DIR=str(tmp_path / "cache"))
    for argv in (["validate", str(scenario)], ["run", str(scenario), "--quiet", "--out",
                                                str(tmp_path / "out")]):
        proc = subprocess.run([sys.executable, "-m", "mjroll", *argv], capture_output=True,
                              text=True, env=environ, timeout=600)
        assert proc.returncode == 2, proc.stderr
        _check_one_line(proc.stderr, path, want)
        assert not re.search(r"Traceback", proc.stderr)
