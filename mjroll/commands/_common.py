"""What the command modules share: the scenario argument, the conditions of a trim, range
checks, exit statuses and the table and JSON printers (no library import at module level).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from mjroll.errors import InputDataError

__all__ = ["DEFAULT_SCENARIO", "DEFAULT_NOTE", "InputError", "command_error", "EXIT_BAD_INPUT",
           "EXIT_FAILED_OUTCOME", "EXIT_INTERRUPTED", "EXIT_BROKEN_PIPE", "print_table"]

DEFAULT_SCENARIO = "paper_fig5"
DEFAULT_NOTE = (
    "default scenario: 'paper_fig5' (the paper's continued takeoff: 21,000 lb, sea level ISA, "
    "liftoff at 45 KTAS, engine failure at the 74-ft decision point)"
)


class InputError(InputDataError):
    """A bad command-line value: the message names the option, the value and what is allowed."""


def _check_range(option: str, value: float, low: float, high: float, unit: str) -> float:
    import math

    if not (math.isfinite(value) and low <= value <= high):
        raise InputError(f"{option} {value:g}: allowed {low:g} to {high:g} {unit}")
    return value

EXIT_BAD_INPUT = 2
EXIT_FAILED_OUTCOME = 3
EXIT_INTERRUPTED = 130
EXIT_BROKEN_PIPE = 141


def _resolve_scenario(arg: str | None):
    """A path if it exists or looks like one, else the name of a built-in scenario."""
    from mjroll import config

    if arg is None:
        return config.builtin_scenario_path(DEFAULT_SCENARIO), True
    p = Path(arg)
    if p.suffix in (".yaml", ".yml") or p.exists() or "/" in arg:
        return p, False
    return config.builtin_scenario_path(arg), False


def _format_value(value) -> str:
    if isinstance(value, float):
        if value != 0 and (abs(value) >= 1e5 or abs(value) < 1e-3):
            return f"{value:.4g}"
        return f"{value:.4f}".rstrip("0").rstrip(".") if abs(value) < 10 else f"{value:.2f}"
    return str(value)


def print_table(rows: dict, title: str | None = None, file=None) -> None:
    """Print a two-column table of key/value pairs (nested mappings are left out)."""
    file = sys.stdout if file is None else file
    if title:
        print(title, file=file)
    rows = {k: v for k, v in rows.items() if not isinstance(v, dict)}
    width = max((len(k) for k in rows), default=0)
    for key, value in rows.items():
        print(f"  {key:<{width}}  {_format_value(value)}", file=file)


def _print_json(obj) -> None:
    json.dump(obj, sys.stdout, allow_nan=False)
    sys.stdout.write("\n")


def _vehicle(args):
    """The :class:`mjroll.vehicles.VehicleSpec` of ``--vehicle`` (the scenario default when
    not given): its limits and label are the command's."""
    from mjroll import vehicles

    try:
        return vehicles.vehicle_spec(getattr(args, "vehicle", None) or vehicles.DEFAULT_VEHICLE)
    except vehicles.VehicleError as exc:
        raise InputError(f"--vehicle {args.vehicle}: {exc}") from None


def _conditions(args):
    """SI (gross mass, pressure altitude, temperature or None) of --weight-lb ... --oat-c;
    the weight range is the vehicle's (its manifest's ``limits.gross_weight_lb``)."""
    from mjroll import units

    spec = _vehicle(args)
    weight = _check_range("--weight-lb", args.weight_lb, spec.min_gross_mass / units.LB,
                          spec.max_gross_mass / units.LB, "lb")
    altitude = _check_range("--altitude-ft", args.altitude_ft, -1000, 15000, "ft")
    temperature = None
    if args.oat_c is not None:
        temperature = _check_range("--oat-c", args.oat_c, -50, 55, "degC") + units.ZERO_CELSIUS
    return weight * units.LB, altitude * units.FT, temperature


def _trim_provenance(args) -> dict:
    """Provenance of a trim result: no scenario; wind and runway slope do not apply."""
    from mjroll import outputs

    return outputs.provenance(conditions=outputs.conditions(*_conditions(args)))


def _trimmer(args):
    from mjroll.trim import Trimmer

    return Trimmer(*_conditions(args), model=getattr(args, "vehicle", None))


def _add_condition_args(p):
    from mjroll.vehicles import DEFAULT_VEHICLE

    p.add_argument("--vehicle", default=None, metavar="NAME",
                   help=f"bundled vehicle (default: {DEFAULT_VEHICLE}, the scenario default)")
    p.add_argument("--weight-lb", type=float, required=True, help="gross weight [lb]")
    p.add_argument("--altitude-ft", type=float, default=0.0, help="pressure altitude [ft] (default 0)")
    p.add_argument("--oat-c", type=float, default=None, help="outside air temperature [degC] (default ISA)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def command_error(err, *, debug=False, hint="") -> int:
    """The end of a command that failed with ``err``: re-raised with ``--debug``; else one
    line on stderr (``mjroll: error: ...``) and the exit status, 1 for a worker's failure
    (a computation that broke: ``hint`` says what was kept) and 2 for anything else (bad
    input, an output path, a results file)."""
    if debug:
        raise err
    from mjroll.config import _one_line
    from mjroll.executor import WorkerError

    if isinstance(err, WorkerError):
        print(f"mjroll: error: {_one_line(err)}{hint}", file=sys.stderr)
        return 1
    print(f"mjroll: error: {_one_line(err)}", file=sys.stderr)
    return 2
