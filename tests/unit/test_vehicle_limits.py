"""The vehicle manifest's display label and limits, and the CLI reading them from it.

A copy of the bundled AH-64A folder (``assets/apache`` with the MJCF and scene it names) in a
temporary ``MJROLL_VEHICLES_DIR`` is edited one key at a time; :func:`mjroll.vehicles.vehicle_spec`
must refuse each bad value in one line naming the manifest and the key, and the commands must
take their limits and titles from the copy (the values written in the test, not the Apache's).
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from mjroll import cli, units, vehicles
from mjroll.errors import InputDataError

ROOT = Path(__file__).resolve().parents[2]
ASSETS = ROOT / "assets"
SPEED = "  speed_kt:\n    max: 150\n"


def _copy(base: Path, name: str, edit=None) -> Path:
    shutil.copytree(ASSETS / "apache", base / name)
    for f in ("apache.xml", "runway_scene.xml"):
        if not (base / f).exists():
            shutil.copy(ASSETS / f, base / f)
    manifest = base / name / "vehicle.yaml"
    text = manifest.read_text()
    if callable(edit):
        text = edit(text)
    elif edit is not None:
        old, new = edit
        assert old in text, old
        text = text.replace(old, new, 1)
    manifest.write_text(text)
    return manifest


@pytest.fixture
def vdir(tmp_path, monkeypatch):
    monkeypatch.setenv("MJROLL_VEHICLES_DIR", str(tmp_path))
    return tmp_path


def test_bundled_apache_label_and_speed_limit():
    spec = vehicles.vehicle_spec("apache")
    assert spec.label == "AH-64A"
    assert spec.max_speed == pytest.approx(150 * 1852.0 / 3600.0, rel=1e-12)
    assert "advance ratio" in spec.sources["limits.speed_kt"]


@pytest.mark.parametrize("edit, key, what", [
    ((SPEED, "  speed_kt:\n    max: .nan\n"), "limits.speed_kt.max", "finite"),
    ((SPEED, "  speed_kt:\n    max: .inf\n"), "limits.speed_kt.max", "finite"),
    ((SPEED, "  speed_kt:\n    max: 0\n"), "limits.speed_kt.max", "1 to 300"),
    ((SPEED, "  speed_kt:\n    max: 150\n    min: 0\n"), "limits.speed_kt.min", "unknown key"),
    ((SPEED, "  speed_kts:\n    max: 150\n"), "limits.speed_kts", "did you mean 'speed_kt'"),
    (lambda t: re.sub(r"  speed_kt:\n(    .*\n)+", "", t), "limits.speed_kt", "missing"),
    (("    min: 12000\n    max: 23000\n", "    min: 23000\n    max: 12000\n"),
     "limits.gross_weight_lb.max", "23000 to"),
    (("label: AH-64A ", "label: '' "), "label", "non-empty"),
    (("label: AH-64A ", "labl: AH-64A "), "labl", "unknown key"),
    (("label: AH-64A ", "label: [AH-64A] "), "label", "non-empty string"),
])
def test_bad_label_or_limit_is_one_line(vdir, edit, key, what):
    manifest = _copy(vdir, "copy", edit)
    with pytest.raises(InputDataError) as info:
        vehicles.vehicle_spec("copy")
    message = str(info.value)
    assert "\n" not in message
    assert str(manifest) in message and key in message and what in message, message


def test_trim_speed_range_comes_from_the_vehicle(vdir, capsys):
    _copy(vdir, "slow", (SPEED, "  speed_kt:\n    max: 90\n"))
    code = cli.main(["trim", "--vehicle", "slow", "--weight-lb", "21000", "--speed-kt", "95"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "allowed 0 to 90 kt" in err, err
    # the Apache's own limit is 150 kt
    code = cli.main(["trim", "--weight-lb", "21000", "--speed-kt", "151"])
    err = capsys.readouterr().err
    assert code == 2 and "allowed 0 to 150 kt" in err, err


def test_power_curve_title_names_the_vehicle_label(vdir, tmp_path, monkeypatch):
    _copy(vdir, "other", ("label: AH-64A ", "label: Test Copter 7 "))
    import mjroll.commands.trim as trim_cmd
    import mjroll.plots as plots

    class FakeTrim:  # the title is what is tested, not the trims
        trimmed, torque_pct = True, 50.0

    class FakeTrimmer:
        def power_curve(self, speeds, wheel_height=None):
            return [FakeTrim() for _ in speeds]

        def oei_torque_pct(self):
            return 61.0

    titles = []

    def fake_plot(curves, out, *, title=None, ratings=None, dpi=110):
        titles.append(title)
        return out

    monkeypatch.setattr(trim_cmd, "_trimmer", lambda args: FakeTrimmer())
    monkeypatch.setattr(plots, "plot_power_curve", fake_plot)
    code = cli.main(["power-curve", "--vehicle", "other", "--weight-lb", "20000",
                     "--out", str(tmp_path / "pc.png")])
    assert code == 0
    assert titles == ["Test Copter 7 level flight, 20000 lb, 0 ft"]


def test_weight_range_comes_from_the_vehicle(vdir, capsys):
    _copy(vdir, "light", ("    min: 12000\n", "    min: 14000\n"))
    code = cli.main(["trim", "--vehicle", "light", "--weight-lb", "13000", "--speed-kt", "60"])
    err = capsys.readouterr().err
    assert code == 2 and "allowed 14000 to 23000 lb" in err, err
    assert vehicles.vehicle_spec("light").min_gross_mass == pytest.approx(14000 * units.LB)


def test_one_default_vehicle():
    """The scenario schema's ``vehicle.model`` default is the name the code falls back to
    (:data:`mjroll.vehicles.DEFAULT_VEHICLE`: the tools', the commands' ``--vehicle``), so
    there is one default vehicle, the scenario default; and it is a bundled folder."""
    from mjroll.scenario_schema import SCHEMA

    (model,) = [k for k in SCHEMA if (k.section, k.name) == ("vehicle", "model")]
    assert model.default == vehicles.DEFAULT_VEHICLE
    assert vehicles.DEFAULT_VEHICLE in vehicles.bundled_vehicles()
