"""The command line: outputs, one-line errors with exit status 2, determinism."""

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from mjroll import cli, config, sim

VALID = """\
name: t
vehicle: {gross_weight_lb: 21000}
procedure: {kind: parked}
stop: {max_time_s: 0.2}
simulation: {settle_time_s: 0}
"""

BAD_FILES = {
    # case: (file text or None for a missing file, text that must appear in the message)
    "unknown_key": (VALID.replace("max_time_s", "max_tme_s"), "did you mean"),
    "missing_suffix": (VALID.replace("gross_weight_lb", "gross_weight"), "gross_weight_lb"),
    "negative_weight": (VALID.replace("21000", "-21000"), "vehicle.gross_weight_lb"),
    "wrong_type": (VALID.replace("21000", "heavy"), "vehicle.gross_weight_lb"),
    "empty": ("", "empty"),
    "not_yaml": ("name: [unclosed\n  - x: {", "YAML"),
    "missing": (None, "cannot read"),
}


def _run_cli(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "mjroll", *args], capture_output=True, text=True, cwd=cwd, timeout=300
    )


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_scenario_gives_one_line_error_and_exit_2(case, tmp_path):
    text, needle = BAD_FILES[case]
    path = tmp_path / f"{case}.yaml"
    if text is not None:
        path.write_text(text)
    for command in (["validate"], ["run", "--out", str(tmp_path / "out")]):
        proc = _run_cli(*command, str(path))
        assert proc.returncode == 2, (case, command, proc.stderr)
        assert "Traceback" not in proc.stderr
        lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
        assert len(lines) == 1, proc.stderr
        assert str(path) in lines[0]
        assert needle.lower() in lines[0].lower(), lines[0]
        assert proc.stdout == ""


def test_bad_override_gives_one_line_error(tmp_path):
    path = tmp_path / "ok.yaml"
    path.write_text(VALID)
    proc = _run_cli("run", str(path), "--set", "stop.max_time_s=-4", "--out", str(tmp_path / "o"))
    assert proc.returncode == 2
    assert "stop.max_time_s" in proc.stderr and "Traceback" not in proc.stderr


def test_run_writes_summary_and_history_with_suffixed_columns(tmp_path):
    path = tmp_path / "ok.yaml"
    path.write_text(VALID)
    out = tmp_path / "out"
    proc = _run_cli("run", str(path), "--out", str(out), "--json")
    assert proc.returncode == 0, proc.stderr
    printed = json.loads(proc.stdout)
    written = json.loads((out / "summary.json").read_text())
    assert printed["outcome"] == written["outcome"] == "success"
    assert written["gross_weight_lb"] == pytest.approx(21000)
    with (out / "history.csv").open() as fh:
        header = next(csv.reader(fh))
    assert header[0] == "time_s" and "distance_ft" in header and "tire_load_tail_lbf" in header
    assert all(col == "phase" or "_" in col for col in header)


def test_default_run_says_it_is_the_ground_scenario(tmp_path):
    # The README's main job: `mjroll run` with no scenario. Shortened here with --set.
    proc = _run_cli("run", "--set", "stop.max_distance_m=20", "--out", str(tmp_path / "d"))
    assert proc.returncode == 0, proc.stderr
    assert "towed" in proc.stderr and "not built yet" in proc.stderr
    assert "outcome" in proc.stdout and "success" in proc.stdout


def test_validate_every_shipped_scenario():
    for name in config.list_builtin_scenarios():
        assert cli.main(["validate", name]) == 0


@pytest.mark.parametrize("controller, needle", [
    ("none", "needs a pilot"),
    ("controllers.no_such_pilot:Pilot", "cannot import"),
    ("controllers.paper_pilot:NoSuchClass", "has no 'NoSuchClass'"),
])
def test_takeoff_without_a_usable_pilot_is_a_clear_error(tmp_path, capsys, controller, needle):
    path = tmp_path / "to.yaml"
    text = VALID.replace("{kind: parked}", "{kind: all_engines_takeoff, liftoff_speed_kt: 45, toss_kt: 61}")
    path.write_text(text + f"pilot: {{controller: '{controller}'}}\n")
    assert cli.main(["run", str(path), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and "pilot.controller" in err and needle in err, err


def test_same_scenario_twice_gives_identical_numbers():
    scenario = config.load_scenario(
        config.builtin_scenario_path("towed"), overrides=["stop.max_distance_m=30"]
    )
    a = sim.run(scenario)
    b = sim.run(scenario)
    for name in sim.HISTORY_NAMES:
        np.testing.assert_array_equal(a.history[name], b.history[name], err_msg=name)
    for key, value in a.summary.items():
        if key not in ("wall_time", "real_time_factor"):
            assert b.summary[key] == value, key
