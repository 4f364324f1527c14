"""The commands' one-line help, by name, and the module that registers each: read without
importing the command modules, so that ``mjroll --help`` and a command's parser need only the
module of the command asked for (:func:`mjroll.commands.build_parser`)."""

from __future__ import annotations

__all__ = ["COMMANDS", "command_help", "module_of"]

COMMANDS = {   # name: (module of mjroll.commands, one-line help), in the order --help lists them
    "run": ("run", "run a scenario and write summary.json and history.csv"),
    "validate": ("run", "check a scenario file"),
    "scenarios": ("run", "list the built-in scenarios"),
    "trim": ("trim", "steady trim: controls, attitude and torque"),
    "speeds": ("trim", "V_MIN, TOSS, V_Y and the level-flight power curve"),
    "power-curve": ("trim", "torque required against airspeed (plot and/or JSON)"),
    "plot": ("plot", "draw a run's time histories (the paper's Fig. 5 layout)"),
    "sweep": ("sweep", "run a scenario over a grid of overrides (results as JSON lines)"),
    "render": ("render", "run a scenario and render it to an MP4 video"),
    "optimize": ("optimize", "optimal CDP height per liftoff speed and the optimal liftoff speed"),
    "figures": ("figures", "write the paper's Figs. 6-9 (PNG, PDF or SVG)"),
    "runway": ("runway", "required runway: an engine failure at every point of the takeoff"),
    "chart": ("chart", "flight-manual chart: required runway, V_LO and CDP over weight, "
                       "altitude, temperature and wind"),
    "max-weight": ("chart", "the heaviest gross weight whose required runway fits a runway"),
}


def command_help(name: str) -> str:
    """The one-line help of command ``name``."""
    return COMMANDS[name][1]


def module_of(name: str) -> str | None:
    """The module (of :mod:`mjroll.commands`) that registers command ``name``, or None."""
    entry = COMMANDS.get(name)
    return None if entry is None else entry[0]
