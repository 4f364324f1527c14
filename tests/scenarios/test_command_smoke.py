"""A smoke test of every command, small enough for the fast tier (``pytest -m "not slow"``).

Each command is run once through :func:`mjroll.cli.main` on the smallest input that still
goes through its whole path (parse, load, fly or trim, write, print): a parked aircraft for
the commands that fly, one speed for the trims, a one-point sweep. The list of commands comes
from the parser itself, so a new command without a smoke test fails
:func:`test_every_command_has_a_smoke_test`. What the numbers must be is checked elsewhere
(``tests/unit``, ``tests/model``, ``tests/regression``); here a command must finish with exit
0 and write what it says it writes.
"""

import argparse
import json

import pytest

from mjroll import cli
from mjroll.commands import build_parser

pytestmark = pytest.mark.fast

SMOKED = {"run", "validate", "scenarios", "trim", "speeds", "power-curve", "plot", "render",
          "sweep", "optimize", "figures", "runway", "chart", "max-weight"}


def _commands() -> set[str]:
    parser = build_parser()
    for action in parser._actions:  # argparse keeps its subparsers here (no public accessor)
        if isinstance(action, argparse._SubParsersAction):
            return set(action.choices)
    raise AssertionError("the parser has no subcommands")


def test_every_command_has_a_smoke_test():
    assert _commands() == SMOKED


@pytest.mark.parametrize("command", sorted(SMOKED))
def test_every_command_has_help(command, capsys):
    with pytest.raises(SystemExit) as stop:
        cli.main([command, "--help"])
    assert stop.value.code == 0
    assert f"usage: mjroll {command}" in capsys.readouterr().out


def _json(capsys) -> dict:
    return json.loads(capsys.readouterr().out)


def test_validate_and_scenarios(capsys):
    assert cli.main(["validate", "paper_fig5", "--json"]) == 0
    assert _json(capsys)["valid"] is True
    assert cli.main(["scenarios", "--json"]) == 0
    assert "paper_fig5" in _json(capsys)["scenarios"]


def test_trim_speeds_and_power_curve(capsys, tmp_path):
    assert cli.main(["trim", "--weight-lb", "21000", "--speed-kt", "45", "--json"]) == 0
    assert _json(capsys)
    assert cli.main(["speeds", "--weight-lb", "21000", "--json"]) == 0
    assert _json(capsys)
    png = tmp_path / "power.png"
    assert cli.main(["power-curve", "--weight-lb", "21000", "--out", str(png)]) == 0
    assert png.stat().st_size > 0


def test_run_plot_and_render_a_parked_aircraft(capsys, tmp_path):
    out = tmp_path / "parked"
    assert cli.main(["run", "parked", "--out", str(out), "--quiet"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["outcome"] == "success"
    assert (out / "history.csv").stat().st_size > 0
    assert cli.main(["plot", str(out), "--out", str(tmp_path / "p.png")]) == 0
    assert (tmp_path / "p.png").stat().st_size > 0
    video = tmp_path / "v.mp4"
    assert cli.main(["render", "parked", "--out", str(video), "--width", "64", "--height", "48",
                     "--fps", "4", "--start", "0", "--end", "1", "--quiet", "--no-overlay",
                     "--no-shadows"]) == 0
    assert video.stat().st_size > 0


def test_sweep_of_one_point(tmp_path):
    spec = tmp_path / "one.yaml"
    spec.write_text("description: one parked point\nscenario: parked\n"
                    "grid:\n  vehicle.gross_weight_lb: [21000]\nresults: one.jsonl\n")
    assert cli.main(["sweep", str(spec), "--workers", "1", "--quiet"]) == 0
    lines = (tmp_path / "one.jsonl").read_text().splitlines()
    assert len(lines) == 1 and json.loads(lines[0])["summary"]["outcome"] == "success"


@pytest.mark.parametrize("argv", [
    ["optimize", "--liftoff-speeds-kt", "30:30:5", "--set", "vehicle.gross_weight_lb=0"],
    ["runway", "--set", "procedure.cdp_height_ft=-5"],
    ["chart", "--weights-lb", "-1"],
    ["max-weight", "--runway-ft", "-100"],
    ["figures", "--out", "figs", "--format", "gif"],
])
def test_the_analyses_refuse_bad_input_in_one_line(argv, capsys):
    """The four analyses fly hundreds of takeoffs for a real answer (tests/regression and
    tests/scenarios fly them); the fast tier checks that each command parses, loads and
    refuses bad input in one line, exit 2, before flying."""
    try:
        code = cli.main(argv)
    except SystemExit as stop:  # argparse's own refusal (a value outside its choices)
        code = stop.code
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "internal error" not in err[0]
