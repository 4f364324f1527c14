"""The command line: outputs, one-line errors with exit status 2, determinism."""

import csv
import json
import os
import signal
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


@pytest.mark.parametrize("controller, needle, allow", [
    ("none", "needs a pilot", False),
    ("no_such_pilot", "not a registered pilot; registered: paper", False),
    ("mjroll.controllers.paper_pilot:PaperPilot", "needs an explicit opt-in", False),
    ("mjroll.controllers.no_such_pilot:Pilot", "cannot import", True),
    ("mjroll.controllers.paper_pilot:NoSuchClass", "has no 'NoSuchClass'", True),
    ("builtins:dict", "is not a pilot: it has no reset() or step() method", True),
    ("math:pi", "is not a class", True),
])
def test_takeoff_without_a_usable_pilot_is_a_clear_error(tmp_path, capsys, monkeypatch,
                                                         controller, needle, allow):
    """A pilot that cannot be used is one line, from validate as from run, before anything
    is simulated; a module:Class pilot needs the opt-in (it runs code named in a file)."""
    monkeypatch.delenv("MJROLL_ALLOW_PILOT_CODE", raising=False)
    path = tmp_path / "to.yaml"
    text = VALID.replace("{kind: parked}", "{kind: all_engines_takeoff, liftoff_speed_kt: 45, toss_kt: 61}")
    path.write_text(text + f"pilot: {{controller: '{controller}'}}\n")
    flag = ["--allow-pilot-code"] if allow else []
    monkeypatch.setattr(sim, "run", lambda *a, **k: pytest.fail("simulated before refusing"))
    for command in (["validate", str(path)], ["run", str(path), "--out", str(tmp_path / "o")]):
        assert cli.main(flag + command) == 2
        err = capsys.readouterr().err
        lines = [ln for ln in err.splitlines() if ln.strip()]
        assert len(lines) == 1 and "pilot.controller" in err and needle in err, err
    monkeypatch.delenv("MJROLL_ALLOW_PILOT_CODE", raising=False)


def test_registered_pilot_and_opted_in_code_path_both_fly(tmp_path, monkeypatch):
    """The registered name and, with --allow-pilot-code, the class's code path give the
    same pilot and the same numbers."""
    monkeypatch.delenv("MJROLL_ALLOW_PILOT_CODE", raising=False)
    base = VALID.replace("{kind: parked}", "{kind: all_engines_takeoff, liftoff_speed_kt: 45, "
                                           "toss_kt: 61}").replace("0.2", "3")
    out = {}
    for name, pilot, flag in (("by_name", "paper", []),
                              ("by_path", "mjroll.controllers.paper_pilot:PaperPilot",
                               ["--allow-pilot-code"])):
        path = tmp_path / f"{name}.yaml"
        path.write_text(base + f"pilot: {{controller: '{pilot}'}}\n")
        assert cli.main(flag + ["run", str(path), "--json", "--out", str(tmp_path / name)]) == 0
        out[name] = json.loads((tmp_path / name / "summary.json").read_text())
    monkeypatch.delenv("MJROLL_ALLOW_PILOT_CODE", raising=False)
    assert out["by_name"]["distance_ft"] == out["by_path"]["distance_ft"]


def test_same_scenario_twice_gives_identical_numbers():
    scenario = config.load_scenario(
        config.builtin_scenario_path("towed"), overrides=["stop.max_distance_m=30"]
    )
    a = sim.run(scenario)
    b = sim.run(scenario)
    from mjroll.history import history_names
    from mjroll.vehicles import vehicle_spec

    for name in history_names(vehicle_spec(scenario.vehicle.model).wheel_names):
        np.testing.assert_array_equal(a.history[name], b.history[name], err_msg=name)
    for key, value in a.summary.items():
        if key not in ("wall_time", "real_time_factor"):
            assert b.summary[key] == value, key


@pytest.mark.parametrize("command", ["run", "validate"])
def test_bad_gains_file_is_one_line(tmp_path, command):
    gains = tmp_path / "gains.yaml"
    gains.write_text("collective: {kp: fast}\n")
    path = tmp_path / "to.yaml"
    path.write_text(VALID.replace("{kind: parked}", "{kind: all_engines_takeoff, liftoff_speed_kt: 45, toss_kt: 61}")
                    + "pilot: {controller: paper, gains_file: gains.yaml}\n")
    args = (command, str(path)) + (("--out", str(tmp_path / "o")) if command == "run" else ())
    proc = _run_cli(*args)
    assert proc.returncode == 2, proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "collective.kp" in lines[0] and "fast" in lines[0], proc.stderr


def test_alias_bomb_gains_file_is_refused_quickly(tmp_path):
    """A gains file that is a YAML alias bomb passed validate, and run grew to gigabytes
    (an unbounded repr); both now refuse it in one short line."""
    lines = ['a: &a ["x","x","x","x","x","x","x","x","x"]']
    for prev, name in zip("abcdefgh", "bcdefghi"):
        lines.append(f"{name}: &{name} [" + ",".join([f"*{prev}"] * 9) + "]")
    gains = tmp_path / "bomb.yaml"
    gains.write_text("\n".join(lines) + "\n")
    path = tmp_path / "to.yaml"
    path.write_text(VALID.replace("{kind: parked}", "{kind: all_engines_takeoff, liftoff_speed_kt: 45, toss_kt: 61}")
                    + "pilot: {controller: paper, gains_file: bomb.yaml}\n")
    for command in ("validate", "run"):
        proc = _run_cli(command, str(path), *(["--out", str(tmp_path / "o")] if command == "run" else []))
        assert proc.returncode == 2, proc.stderr
        err = [ln for ln in proc.stderr.splitlines() if ln.strip()]
        assert len(err) == 1 and "alias" in err[0] and len(err[0]) < 400, proc.stderr


def test_airborne_start_only_for_fixed_controls():
    text = VALID.replace("{kind: parked}", "{kind: all_engines_takeoff, liftoff_speed_kt: 45}")
    with pytest.raises(config.ScenarioError, match="initial.airspeed_kt"):
        config.load_scenario_text(text + "initial: {airspeed_kt: 60}\n")


# ------------------------------------------------------------------------------- outputs

sys.path.insert(0, str(Path(__file__).parent))
from proc_tree import alive, descendants, wait_for  # noqa: E402


def _one_error_line(stderr):
    lines = [ln for ln in stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, stderr
    assert lines[0].startswith("mjroll: error: ") and "Traceback" not in stderr
    return lines[0]


@pytest.mark.parametrize("name, folder", [
    ("../../escaped", "escaped"),
    ("/tmp/absolute/name", "tmp_absolute_name"),
    ("..", "run"),
])
def test_default_output_folder_is_a_slug_under_runs(tmp_path, name, folder):
    work = tmp_path / "a" / "b"
    work.mkdir(parents=True)
    path = tmp_path / "s.yaml"
    path.write_text(VALID.replace("name: t", f"name: {json.dumps(name)}"))
    proc = _run_cli("run", str(path), cwd=work)
    assert proc.returncode == 0, proc.stderr
    written = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*") if p.is_file())
    assert written == [Path("a/b/runs") / folder / "history.csv",
                       Path("a/b/runs") / folder / "summary.json", Path("s.yaml")]


def _no_simulation(monkeypatch):
    def boom(*args, **kwargs):
        raise AssertionError("the simulation ran before the output was checked")

    monkeypatch.setattr(sim, "run", boom)


@pytest.mark.parametrize("make, cause", [
    (lambda t: (t / "file").write_text("x") and t / "file", "exists and is not a folder"),
    (lambda t: (t / "file").write_text("x") and t / "file" / "sub", "is not a folder"),
    (lambda t: t / ("n" * 300), "File name too long"),
])
def test_unusable_out_is_one_line_exit_2_before_the_run(tmp_path, capsys, monkeypatch, make, cause):
    _no_simulation(monkeypatch)
    out = make(tmp_path)
    path = tmp_path / "ok.yaml"
    path.write_text(VALID)
    assert cli.main(["run", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    line = _one_error_line(err)
    assert line.startswith(f"mjroll: error: {out}: ") and cause in line, line


@pytest.mark.skipif(not Path("/sys").is_dir(), reason="needs /sys")
def test_unwritable_out_is_one_line_exit_2_before_the_run(tmp_path, capsys, monkeypatch):
    _no_simulation(monkeypatch)
    path = tmp_path / "ok.yaml"
    path.write_text(VALID)
    assert cli.main(["run", str(path), "--out", "/sys/mjroll-run"]) == 2
    line = _one_error_line(capsys.readouterr().err)
    assert line == ("mjroll: error: /sys/mjroll-run: cannot create the folder: "
                    "Operation not permitted")


def test_symlinked_summary_is_replaced_not_followed(tmp_path):
    target = tmp_path / "precious.txt"
    target.write_text("keep me\n")
    out = tmp_path / "out"
    out.mkdir()
    (out / "summary.json").symlink_to(target)
    path = tmp_path / "ok.yaml"
    path.write_text(VALID)
    proc = _run_cli("run", str(path), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert target.read_text() == "keep me\n"
    assert not (out / "summary.json").is_symlink()
    assert json.loads((out / "summary.json").read_text())["outcome"] == "success"
    assert sorted(p.name for p in out.iterdir()) == ["history.csv", "summary.json"]


@pytest.mark.parametrize("extra", [["--json"], []])
def test_closed_stdout_exits_quietly_with_complete_files(tmp_path, extra):
    path = tmp_path / "ok.yaml"
    path.write_text(VALID)
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "mjroll", "run", str(path), "--out", str(out),
                             *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()  # like `| head -c 0`: the reader is gone before anything is printed
    err = proc.stderr.read().decode()
    proc.wait(timeout=300)
    assert proc.returncode == cli.EXIT_BROKEN_PIPE == 141
    assert err == ""
    summary = json.loads((out / "summary.json").read_text())
    assert summary["outcome"] == "success" and "provenance" in summary
    assert (out / "history.csv").read_text().count("\n") > 2


def test_run_json_carries_provenance(tmp_path):
    import hashlib

    import mjroll

    path = tmp_path / "ok.yaml"
    path.write_text(VALID)
    proc = _run_cli("run", str(path), "--out", str(tmp_path / "o"), "--json",
                    "--set", "environment.oat_c=35")
    assert proc.returncode == 0, proc.stderr
    prov = json.loads(proc.stdout)["provenance"]
    assert prov == json.loads((tmp_path / "o" / "summary.json").read_text())["provenance"]
    assert prov["mjroll_version"] == mjroll.__version__
    assert prov["scenario_sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
    assert prov["overrides"] == ["environment.oat_c=35"]
    assert prov["conditions"]["isa_deviation_c"] == pytest.approx(35.0 - 15.0)
    assert prov["conditions"]["gross_weight_lb"] == pytest.approx(21000)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("plotrun")
    proc = _run_cli("run", "parked", "--out", str(out), "--set", "stop.max_time_s=0.5",
                    "--set", "simulation.settle_time_s=0.2")
    assert proc.returncode == 0, proc.stderr
    return out


@pytest.mark.parametrize("name, magic", [
    ("t.png", b"\x89PNG\r\n\x1a\n"), ("t.PDF", b"%PDF-"), ("t.svg", b"<?xml"),
])
def test_plot_writes_the_format_of_the_extension(run_dir, tmp_path, name, magic):
    out = tmp_path / name
    proc = _run_cli("plot", str(run_dir), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    data = out.read_bytes()
    assert data.startswith(magic)
    if name.endswith(".svg"):
        assert b"<svg" in data[:2000]


@pytest.mark.parametrize("command", ["plot", "power-curve"])
def test_unknown_figure_extension_is_one_line(run_dir, tmp_path, command):
    out = tmp_path / "t.jpg"
    args = ([str(run_dir)] if command == "plot" else ["--weight-lb", "21000"])
    proc = _run_cli(command, *args, "--out", str(out))
    assert proc.returncode == 2
    line = _one_error_line(proc.stderr)
    assert line == f"mjroll: error: {out}: unsupported file type '.jpg'; allowed: .png, .pdf, .svg"
    assert not out.exists()


def test_power_curve_json_gives_the_curves(tmp_path):
    out = tmp_path / "pc.svg"
    proc = _run_cli("power-curve", "--weight-lb", "21000", "--wheel-heights-ft", "5",
                    "--json", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)  # one JSON object and nothing else on stdout
    assert data["plot_file"] == str(out) and out.read_bytes().startswith(b"<?xml")
    oge, ige = data["curves"]
    assert oge["wheel_height_ft"] is None and ige["wheel_height_ft"] == 5
    speeds = [p["speed_kt"] for p in oge["points"]]
    assert speeds == [5.0 * i for i in range(25)]
    # ground effect: 5 ft up in the hover needs less torque than out of ground effect
    assert ige["points"][0]["torque_pct"] < oge["points"][0]["torque_pct"]
    assert data["provenance"]["conditions"]["gross_weight_lb"] == pytest.approx(21000)
    none = _run_cli("power-curve", "--weight-lb", "21000")
    assert none.returncode == 2 and "--out" in _one_error_line(none.stderr)


def test_trim_and_speeds_json_carry_provenance():
    trim = _run_cli("trim", "--weight-lb", "20000", "--altitude-ft", "2000", "--oat-c", "30",
                    "--speed-kt", "40", "--json")
    assert trim.returncode == 0, trim.stderr
    c = json.loads(trim.stdout)["provenance"]["conditions"]
    isa_2000ft_c = 15.0 - 0.0065 * 2000 * 0.3048  # closed-form ISA lapse
    assert c["oat_c"] == pytest.approx(30.0)
    assert c["isa_deviation_c"] == pytest.approx(30.0 - isa_2000ft_c)
    assert c["pressure_altitude_ft"] == pytest.approx(2000)
    assert c["density_altitude_ft"] > 2000 + 100 * (30.0 - isa_2000ft_c)  # hot: well above
    assert c["wind_speed_kt"] is None and c["runway_slope_pct"] is None


# ------------------------------------------------------------------------------- optimize

SHORT_CTO = ["--set", "stop.max_time_s=2"]  # every run stops early: a point is two runs


def _optimize(out, speeds, *extra):
    return _run_cli("optimize", "paper_fig5", *SHORT_CTO, "--liftoff-speeds-kt", speeds,
                    "--workers", "1", "--out", str(out), "--json", "--quiet", *extra)


def test_optimize_set_out_json_and_resume(tmp_path):
    part = _optimize(tmp_path / "run", "40")
    assert part.returncode == 0, part.stderr
    summary = json.loads(part.stdout)
    assert summary == json.loads((tmp_path / "run" / "optimize.json").read_text())
    assert summary["provenance"]["overrides"] == ["stop.max_time_s=2"]
    assert [p["liftoff_speed_kt"] for p in summary["points"]] == [40.0]
    points = tmp_path / "run" / "points.jsonl"
    before = points.read_bytes()
    assert [json.loads(line)["liftoff_speed_kt"] for line in before.splitlines()] == [40.0]

    again = _optimize(tmp_path / "run", "40:45:5")
    assert again.returncode == 2 and "--resume" in _one_error_line(again.stderr)
    resumed = _optimize(tmp_path / "run", "40:45:5", "--resume")
    assert resumed.returncode == 0, resumed.stderr
    after = points.read_bytes()
    assert after.startswith(before) and len(after.splitlines()) == 2  # only 45 kt was flown

    whole = _optimize(tmp_path / "whole", "40:45:5")
    assert whole.returncode == 0, whole.stderr
    a, b = json.loads(resumed.stdout), json.loads(whole.stdout)
    a.pop("wall_time_s"), b.pop("wall_time_s")
    assert a == b and len(a["points"]) == 2

    other = _run_cli("optimize", "paper_fig5", "--set", "stop.max_time_s=3",
                     "--liftoff-speeds-kt", "40:45:5", "--out", str(tmp_path / "run"),
                     "--resume", "--quiet")
    assert other.returncode == 2
    assert "another optimisation" in _one_error_line(other.stderr)
    assert points.read_bytes() == after


def test_optimize_refuses_to_set_what_it_optimises(tmp_path):
    proc = _run_cli("optimize", "--liftoff-speeds-kt", "40", "--set",
                    "procedure.cdp_height_ft=80")
    assert proc.returncode == 2
    assert "--set procedure.cdp_height_ft=80" in _one_error_line(proc.stderr)


def test_optimize_ctrl_c_stops_at_once_and_abandons_running_speeds(tmp_path):
    # Each speed is a bracketing search of about ten takeoffs forked from a shared ground
    # roll; at a 0.5-ms step (8x the default steps) that is ~10 s of work per speed, so both are
    # still running 2 s after the workers start. Ctrl-C while both run must stop the
    # workers, not let them finish. That
    # finished speeds are kept is tested by test_optimize_set_out_json_and_resume (written
    # as they finish) and, for Ctrl-C, in test_executor.py.
    import time

    out = tmp_path / "run"
    proc = subprocess.Popen([sys.executable, "-m", "mjroll", "optimize", "paper_fig5",
                             "--liftoff-speeds-kt", "40:45:5", "--workers", "2",
                             "--set", "simulation.timestep_s=0.0005",
                             "--out", str(out), "--quiet"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        family = wait_for(lambda: (lambda d: d if len(d) >= 4 else None)(descendants(proc.pid)),
                          120)
        assert family and (out / "points.jsonl").is_file(), descendants(proc.pid)
        time.sleep(2.0)  # let the workers get into their first takeoffs
        os.killpg(proc.pid, signal.SIGINT)
        proc.wait(timeout=60)  # hang guard
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    err = proc.stderr.read()
    assert proc.returncode == 130, err
    assert "0 finished speeds" in err and "rerun with --resume" in err and "Traceback" not in err
    assert (out / "points.jsonl").read_text() == ""  # the running speeds were abandoned
    assert not (out / "optimize.json").exists()
    assert wait_for(lambda: not alive(family), 10), alive(family)


def test_optimize_resumed_record_rebuilds_the_same_summary(tmp_path, monkeypatch):
    # A successful speed with what real results hold: numpy floats, a tuple, NaN, nested runs.
    import numpy as np

    from mjroll import optimize, units

    ft, kt = units.FT, units.KT
    run = {"liftoff_speed": 45 * kt, "cdp_height": np.float64(74.3 * ft), "success": True,
           "outcome": "success", "cto_distance": np.float64(3512.25 * ft),
           "metric_cto_distance": float("nan"), "min_wheel_height": 35.2 * ft,
           "local_minima": [35.2 * ft, 41.0 * ft], "wall_time": 2.0}
    detail = {"liftoff_speed": 45 * kt, "toss": 61 * kt, "regime": "below_toss", "status": "ok",
              "optimal_cdp_height": np.float64(74.3 * ft), "cto_distance": 3512.25 * ft,
              "min_wheel_height": 35.2 * ft, "min_wheel_height_wheel": "tail",
              "bracket": (73.1 * ft, 74.3 * ft), "neighbours": [run], "neighbours_longer": np.True_,
              "spread_runs": None, "cto_spread": None, "cto_spread_fraction": float("nan"),
              "notes": ["a note"], "runs": [run, run], "n_runs": 2}
    results = optimize.points_file(tmp_path, "f" * 16, {"mjroll_version": "x"})
    job = ("base", 45 * kt, {"toss": 61 * kt})
    line = json.dumps(results.encode(job, detail), allow_nan=False)
    assert line.startswith('{"id": ')
    back = results.decode(job, json.loads(line))
    assert results.check(json.loads(line)) is None

    def summary(value):
        monkeypatch.setattr(optimize, "map_jobs", lambda func, jobs, workers=None, progress=None,
                            **kw: [value])
        result = optimize.optimize_liftoff_speed("paper_fig5", [45 * kt], workers=1, progress=False,
                                                 toss=61 * kt)
        out = optimize.points_for_output(result)
        out.pop("wall_time_s")
        return json.dumps(out, allow_nan=False, sort_keys=True)

    assert summary(back) == summary(detail)
    assert json.loads(summary(back))["optimum"][0]["cto_distance_ft"] == pytest.approx(3512.25)


@pytest.mark.parametrize("kwargs, needle", [
    ({"fmt": "jpg"}, "--format jpg: unsupported format; allowed: png, pdf, svg"),
    ({"out": "file"}, "file: exists and is not a folder"),
])
def test_figures_checks_format_and_folder_before_any_run(tmp_path, monkeypatch, kwargs, needle):
    from mjroll import figures, outputs

    def boom(*args, **kw):
        raise AssertionError("flew before the outputs were checked")

    monkeypatch.setattr(figures, "map_jobs", boom)
    monkeypatch.setattr(figures, "scenario_toss", boom)
    (tmp_path / "file").write_text("x")
    out = tmp_path / kwargs.pop("out", "figs")
    with pytest.raises(outputs.OutputError) as info:
        figures.make_figures(out, **kwargs)
    assert str(info.value).endswith(needle)


# ------------------------------------------------------------------ optimize --objective runway


@pytest.mark.parametrize("args, needle", [
    (["--cdp-tol-ft", "3"], "--cdp-tol-ft: a setting of the runway search; it needs "
                            "--objective runway"),
    (["--objective", "runway", "--cdp-scan-ft", "10,50"], "--cdp-scan-ft '10,50': expected"),
    (["--objective", "runway", "--cdp-scan-ft", "50"], "at least two"),
    (["--objective", "runway", "--spacing-s", "0"], "--spacing-s 0: allowed 0.1 to 10 s"),
    (["--objective", "runway", "--workers", "1", "--scheduler", "tcp://x:1"],
     "give --workers or --scheduler, not both"),
    (["parked", "--objective", "runway"], "needs a continued_takeoff or category_a_takeoff"),
])
def test_optimize_runway_bad_input_is_one_line(args, needle):
    proc = _run_cli("optimize", *args, "--liftoff-speeds-kt", "45")
    assert proc.returncode == 2 and proc.stdout == ""
    assert needle in _one_error_line(proc.stderr)


def test_optimize_runway_refuses_to_resume_a_cto_run(tmp_path):
    from mjroll import optimize, units

    run = tmp_path / "run"
    run.mkdir()
    cto = optimize.points_file(run, "c" * 16, {"mjroll_version": "x"})
    record = cto.encode(("base", 45 * units.KT, {}), {
        "liftoff_speed": 45 * units.KT, "optimal_cdp_height": 22.0, "cto_distance": 1000.0,
        "status": "ok", "notes": []})
    (run / "points.jsonl").write_text(json.dumps(record) + "\n")
    before = (run / "points.jsonl").read_bytes()
    proc = _run_cli("optimize", "--objective", "runway", "--liftoff-speeds-kt", "45",
                    "--out", str(run), "--resume", "--quiet")
    assert proc.returncode == 2
    assert "another optimisation" in _one_error_line(proc.stderr)
    assert (run / "points.jsonl").read_bytes() == before


def test_optimize_runway_resumed_record_rebuilds_the_same_summary(tmp_path, monkeypatch):
    # One speed's result as optimal_cdp_for_runway returns it: numpy floats, a tuple, an
    # infinite number, nested failure points.
    from mjroll import executor, optimize, runway, units

    ft, kt = units.FT, units.KT
    point = {"at": "time", "time": np.float64(58.81), "distance": 700.0, "height": 30.0,
             "airspeed": 23.0, "decision": "reject", "distance_needed": np.float64(1216.5),
             "outcome": "stopped", "reason": "r", "touchdown_sink_rate": 0.5,
             "min_wheel_height": None, "simulated_time": 80.0, "critical": "last_reject"}
    cont = dict(point, decision="continue", distance_needed=1198.25, outcome="success",
                critical="first_continue")
    height = {"cdp_height": 30.48, "t_reach": 59.8, "rto": point, "cto": cont,
              "boundary": {"reject_time": 58.81, "continue_time": 58.83, "runs": 5}}
    detail = {"liftoff_speed": 45 * kt, "toss": 61 * kt, "optimal_cdp_height": np.float64(30.48),
              "rto_distance": 1216.5, "cto_distance": 1198.25, "required_runway": 1216.5,
              "balanced": np.True_, "limited_by": "balanced", "status": "ok",
              "heights": [height, dict(height, cdp_height=28.0, cto=None)],
              "grid": {"required_runway": 1216.5, "critical_case": "rto", "safe": True,
                       "rto_distance": 1216.5, "cto_distance": 1198.25, "notes": [],
                       "critical_failure": point, "n_points": 15, "span": (0.0, float("inf"))},
              "notes": ["a note"]}
    results = optimize.points_file(tmp_path, "f" * 16, {"mjroll_version": "x"},
                                   objective="runway")
    job = ("scenario", 45 * kt, {"toss": 61 * kt})
    line = json.dumps(results.encode(job, detail), allow_nan=False)
    back = results.decode(job, json.loads(line))
    assert results.check(json.loads(line)) is None

    def summary(value):
        monkeypatch.setattr(executor, "map_jobs", lambda func, jobs, workers=None, progress=None,
                            **kw: [value])
        result = runway.optimize_runway("category_a", [45 * kt], workers=1, toss=61 * kt)
        out = optimize.runway_points_for_output(result)
        out.pop("wall_time_s")
        return json.dumps(out, allow_nan=False, sort_keys=True)

    assert summary(back) == summary(detail)
    doc = json.loads(summary(back))
    assert doc["optimum"]["required_runway_ft"] == pytest.approx(1216.5 / ft)
    assert doc["points"][0]["cdp_heights"][1]["cto_distance_ft"] is None
