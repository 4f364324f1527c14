"""The command line imports only the module of the command asked for (mjroll.commands).

The parser built for one command line (``build_parser(argv)``) must read exactly as the full
one: the same ``mjroll --help``, the same ``mjroll CMD --help`` for the command asked, and a
stub with the same one-line help for every other command."""

import os
import subprocess
import sys

import pytest

from mjroll.commands import build_parser
from mjroll.commands._help import COMMANDS


def _choices(parser):
    action = next(a for a in parser._actions if getattr(a, "choices", None)
                  and isinstance(a.choices, dict))
    return action.choices


FULL = build_parser()


def test_the_table_names_every_command_of_the_full_parser():
    assert list(_choices(FULL)) == list(COMMANDS)


@pytest.mark.parametrize("argv", [["--help"], [], ["no-such-command"], ["--debug"]])
def test_the_top_level_help_is_the_full_one(argv):
    assert build_parser(argv).format_help() == FULL.format_help()


@pytest.mark.parametrize("name", list(COMMANDS))
def test_a_command_parser_built_alone_is_the_full_one(name):
    lazy = build_parser(["--debug", name, "x"])
    assert lazy.format_help() == FULL.format_help()
    assert _choices(lazy)[name].format_help() == _choices(FULL)[name].format_help()


@pytest.mark.parametrize("argv, absent", [
    (["scenarios"], ("numpy", "numba", "mujoco", "mjroll.render", "mjroll.sweep")),
    (["--help"], ("numpy", "numba", "mujoco", "yaml")),
    (["validate", "paper_fig5"], ("numba", "mujoco", "mjroll.render", "mjroll.optimize_report")),
])
def test_only_the_asked_commands_module_is_imported(argv, absent):
    code = ("import sys; from mjroll.commands import build_parser; "
            f"build_parser({argv!r}); print(' '.join(sorted(sys.modules)))")
    env = {k: v for k, v in os.environ.items()}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env=env).stdout.split()
    for name in absent:
        assert name not in out, name
