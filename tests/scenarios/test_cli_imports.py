"""The command line is a skin: ``mjroll --help``, ``mjroll CMD --help`` and the cheap commands
import neither numba nor MuJoCo (the commands import the library inside the command function;
:mod:`mjroll.commands`).

Each case runs in a new interpreter (the test process has imported everything already) and
reads ``sys.modules`` after :func:`mjroll.cli.main` returns or exits.
"""

import json
import subprocess
import sys

import pytest

from mjroll.commands import COMMAND_MODULES

HEAVY = ("numba", "mujoco")

PROBE = """
import json, sys
from mjroll import cli
try:
    code = cli.main(sys.argv[1:])
except SystemExit as exc:
    code = exc.code
sys.stderr.write("MODULES " + json.dumps({"code": code, "heavy": sorted(
    m for m in sys.modules if m.split(".")[0] in %r)}) + "\\n")
""" % (HEAVY,)


def _commands() -> list[str]:
    """Every command ``mjroll --help`` lists (read from the parser, not typed here)."""
    from mjroll.commands import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    return sorted(sub.choices)


def _probe(argv):
    done = subprocess.run([sys.executable, "-c", PROBE, *argv], capture_output=True, text=True,
                          timeout=120)
    line = [ln for ln in done.stderr.splitlines() if ln.startswith("MODULES ")]
    assert line, done.stderr[-2000:]
    return json.loads(line[-1][len("MODULES "):]), done


def test_every_command_module_registers_commands():
    names = _commands()
    assert {"run", "validate", "trim", "chart", "max-weight", "optimize", "runway"} <= set(names)
    assert len(COMMAND_MODULES) >= 9


def test_the_probe_sees_a_heavy_import():
    """The check could fail: a process that imports the simulation is seen doing so."""
    done = subprocess.run([sys.executable, "-c", "import sys, mjroll.sim; print(sorted(m for m "
                           "in sys.modules if m.split('.')[0] in ('numba', 'mujoco')))"],
                          capture_output=True, text=True, timeout=120)
    assert "numba" in done.stdout and "mujoco" in done.stdout, done.stderr[-2000:]


@pytest.mark.parametrize("argv", [["--help"]] + [[c, "--help"] for c in (
    "run", "validate", "scenarios", "trim", "speeds", "power-curve", "plot", "sweep", "render",
    "optimize", "figures", "runway", "chart", "max-weight")])
def test_help_imports_neither_numba_nor_mujoco(argv):
    got, done = _probe(argv)
    assert got["code"] == 0, done.stderr[-2000:]
    assert got["heavy"] == [], f"mjroll {' '.join(argv)} imported {got['heavy']}"
    assert "usage: mjroll" in done.stdout


def test_the_help_cases_cover_every_command():
    covered = {"run", "validate", "scenarios", "trim", "speeds", "power-curve", "plot", "sweep",
               "render", "optimize", "figures", "runway", "chart", "max-weight"}
    assert set(_commands()) == covered


@pytest.mark.parametrize("argv", [["scenarios"], ["validate", "paper_fig5"]])
def test_cheap_commands_import_no_mujoco(argv):
    """validate's pilot check is :func:`mjroll.runnable.check_runnable`, not the simulation's."""
    got, done = _probe(argv)
    assert got["code"] == 0, done.stderr[-2000:]
    assert not [m for m in got["heavy"] if m.split(".")[0] == "mujoco"], got["heavy"]


@pytest.mark.parametrize("argv", [["scenarios"], ["validate", "paper_fig5"]])
def test_cheap_commands_import_neither_numba_nor_mujoco(argv):
    got, done = _probe(argv)
    assert got["code"] == 0, done.stderr[-2000:]
    assert got["heavy"] == [], f"mjroll {' '.join(argv)} imported {got['heavy']}"


def test_check_runnable_knows_the_simulations_procedures():
    """check_runnable reads the procedure kinds and which of them a pilot flies from the
    scenario schema; run dispatches on mjroll.sim.PROCEDURES: the two must agree."""
    from mjroll import sim
    from mjroll.scenario_schema import PROCEDURE_KINDS, TAKEOFF_KINDS

    assert set(sim.PROCEDURES) == set(PROCEDURE_KINDS)
    assert {k for k, cls in sim.PROCEDURES.items() if issubclass(cls, sim.Takeoff)} == \
        set(TAKEOFF_KINDS)


def test_validate_checks_the_pilot_without_its_kernels():
    """validate refuses what building the paper pilot would (its gains) but imports neither
    the law's kernels nor its blocks: PaperPilot.check, not the constructor."""
    code = ("import sys; from mjroll import cli; code = cli.main(['validate', 'paper_fig5']); "
            "print(code, sorted(m for m in sys.modules if m.endswith(('paper_kernel', "
            "'.blocks'))))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert done.stdout.strip().splitlines()[-1] == "0 []", done.stdout + done.stderr[-2000:]


def test_the_pilot_check_refuses_what_the_constructor_refuses(tmp_path):
    from mjroll.controllers.paper_pilot import PaperPilot
    from mjroll.vehicles import vehicle_spec

    gains = vehicle_spec("apache").pilot_gains["paper"]
    for dt, scale in ((0.0, 1.0), (float("nan"), 1.0), (0.008, -1.0), (0.008, float("inf"))):
        for make in (PaperPilot.check, PaperPilot):
            with pytest.raises(ValueError):
                make(dt=dt, gain_scale=scale, gains_file=gains)
    assert PaperPilot.check(dt=0.008, gain_scale=1.0, gains_file=gains) == \
        PaperPilot(dt=0.008, gain_scale=1.0, gains_file=gains).gains
