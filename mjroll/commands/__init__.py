"""The command line's commands: argument parsing and printing, one module per command family.

Each module has ``register(subparsers)``, which adds its commands' parsers (their ``func``
default is the command), and the command functions, which take the parsed arguments, import
the library inside the function (so that ``mjroll --help``, ``mjroll CMD --help`` and the
cheap commands import neither numba nor MuJoCo), print, and return an exit status. The
library modules (:mod:`mjroll.sim`, :mod:`mjroll.chart`, ...) neither parse arguments nor
print. :func:`mjroll.cli.main` builds the parser with :func:`build_parser` and runs the
command (pip's and git's command modules are the model).

========================  ==============================================================
module                    commands
========================  ==============================================================
:mod:`.run`               ``run``, ``validate``, ``scenarios``
:mod:`.trim`              ``trim``, ``speeds``, ``power-curve``
:mod:`.plot`              ``plot``
:mod:`.sweep`             ``sweep``
:mod:`.render`            ``render``
:mod:`.optimize`          ``optimize``
:mod:`.figures`           ``figures``
:mod:`.runway`            ``runway``
:mod:`.chart`             ``chart``, ``max-weight``
========================  ==============================================================
"""

from __future__ import annotations

import argparse

from mjroll.commands._help import COMMANDS, module_of

__all__ = ["build_parser", "COMMAND_MODULES"]

COMMAND_MODULES = ("run", "trim", "plot", "sweep", "render", "optimize", "figures", "runway",
                   "chart")
"""The modules of :mod:`mjroll.commands`, in the order ``mjroll --help`` lists them."""


def _asked(argv) -> str | None:
    """The command ``argv`` names (its first word that is not an option), if it is one."""
    for word in argv:
        if not word.startswith("-"):
            return word if module_of(word) is not None else None
    return None


def build_parser(argv=None) -> argparse.ArgumentParser:
    """The ``mjroll`` parser: global options and every command's sub-parser.

    With ``argv`` (what :func:`mjroll.cli.main` parses), only the module of the command asked
    for is imported and registers its full parsers; every other command gets a stub with its
    one-line help (:data:`mjroll.commands._help.COMMANDS`), enough for ``mjroll --help`` and
    for argparse's "invalid choice". Without ``argv``, every command in full."""
    import importlib

    import mjroll

    parser = argparse.ArgumentParser(
        prog="mjroll",
        description="Helicopter roll-on takeoff simulation with one engine failing (MuJoCo).",
    )
    parser.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    parser.add_argument("--version", action="version", version=f"mjroll {mjroll.__version__}")
    parser.add_argument("--allow-pilot-code", action="store_true",
                        help="allow a scenario's pilot.controller to name a 'module:Class' "
                             "to import and run (code named in a data file; off by default)")
    sub = parser.add_subparsers(dest="command", required=True)
    wanted = None if argv is None else module_of(_asked(argv) or "")
    for name in COMMAND_MODULES:
        if argv is None or name == wanted:
            importlib.import_module(f"mjroll.commands.{name}").register(sub)
        else:
            for command, (module, help_line) in COMMANDS.items():
                if module == name:
                    sub.add_parser(command, help=help_line)
    return parser
