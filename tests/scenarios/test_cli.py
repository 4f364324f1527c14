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


def test_default_run_is_the_paper_continued_takeoff(tmp_path):
    # The README's main job: `mjroll run` with no scenario, then `mjroll plot` of its output.
    proc = _run_cli("run", "--out", str(tmp_path / "d"))
    assert proc.returncode == 0, proc.stderr
    assert "paper_fig5" in proc.stderr
    for key in ("cto_distance_ft", "min_wheel_height_ft", "outcome"):
        assert key in proc.stdout
    summary = json.loads((tmp_path / "d" / "summary.json").read_text())
    required = ("outcome", "reason", "liftoff_distance_ft", "cdp_distance_ft", "cto_distance_ft",
                "takeoff_distance_ft", "time_s", "min_wheel_height_ft", "min_wheel_height_wheel",
                "max_climb_rate_fpm", "min_climb_rate_fpm", "final_climb_rate_fpm",
                "max_lateral_drift_ft", "simulated_time_s", "wall_time_s")
    assert set(required) <= set(summary), set(required) - set(summary)
    assert summary["outcome"] == "success" and summary["takeoff_distance_ft"] is None
    header = (tmp_path / "d" / "history.csv").read_text().splitlines()[0].split(",")
    fig5 = ("collective_deg", "torque_pct", "longitudinal_cyclic_deg", "tas_kt", "pitch_deg",
            "wheel_height_left_ft", "wheel_height_tail_ft", "climb_rate_fpm", "distance_ft",
            "lateral_cyclic_deg", "pedal_deg", "roll_deg", "yaw_deg", "lateral_offset_ft", "phase")
    assert set(fig5) <= set(header)
    plot = _run_cli("plot", str(tmp_path / "d"))
    assert plot.returncode == 0, plot.stderr
    png = (tmp_path / "d" / "takeoff.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 50_000


def test_trim_and_speeds_commands_give_the_documented_json():
    trim = _run_cli("trim", "--weight-lb", "21000", "--altitude-ft", "0", "--oat-c", "15",
                    "--speed-kt", "61", "--climb-fpm", "100", "--json")
    assert trim.returncode == 0, trim.stderr
    t = json.loads(trim.stdout)
    assert t["trimmed"] is True
    for key in ("torque_pct", "power_shp", "pitch_deg", "roll_deg", "collective_deg"):
        assert isinstance(t[key], float), key
    assert t["power_shp"] == pytest.approx(28.28 * t["torque_pct"], rel=1e-6)
    speeds = _run_cli("speeds", "--weight-lb", "21000", "--altitude-ft", "0", "--oat-c", "15", "--json")
    assert speeds.returncode == 0, speeds.stderr
    s = json.loads(speeds.stdout)
    assert s["v_min_kt"] < s["toss_kt"] < s["v_y_kt"]
    curve = s["power_curve"]
    assert curve[0]["speed_kt"] == 0 and curve[-1]["speed_kt"] == 120
    assert all(set(p) == {"speed_kt", "torque_pct"} for p in curve)


@pytest.mark.parametrize("args, needle", [
    (["trim", "--weight-lb", "90000", "--speed-kt", "60"], "--weight-lb 90000: allowed"),
    (["trim", "--weight-lb", "21000", "--speed-kt", "-5"], "--speed-kt -5: allowed"),
    (["trim", "--weight-lb", "21000", "--speed-kt", "10", "--climb-fpm", "2500"], "faster than the airspeed"),
    (["speeds", "--weight-lb", "21000", "--oat-c", "80"], "--oat-c 80: allowed"),
    (["plot", "/nonexistent/run"], "no history.csv"),
])
def test_bad_command_line_values_give_one_line(args, needle):
    proc = _run_cli(*args)
    assert proc.returncode == 2, proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and needle in lines[0], proc.stderr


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


def test_bad_gains_file_is_one_line(tmp_path):
    gains = tmp_path / "gains.yaml"
    gains.write_text("collective: {kp: fast}\n")
    path = tmp_path / "to.yaml"
    path.write_text(VALID.replace("{kind: parked}", "{kind: all_engines_takeoff, liftoff_speed_kt: 45, toss_kt: 61}")
                    + "pilot: {controller: 'controllers.paper_pilot:PaperPilot', gains_file: gains.yaml}\n")
    proc = _run_cli("run", str(path), "--out", str(tmp_path / "o"))
    assert proc.returncode == 2, proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "collective.kp" in lines[0] and "fast" in lines[0], proc.stderr


def test_airborne_start_only_for_fixed_controls():
    text = VALID.replace("{kind: parked}", "{kind: all_engines_takeoff, liftoff_speed_kt: 45}")
    with pytest.raises(config.ScenarioError, match="initial.airspeed_kt"):
        config.load_scenario_text(text + "initial: {airspeed_kt: 60}\n")
