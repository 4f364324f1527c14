"""The ``--vehicle NAME`` argument every vehicle tool under ``tools/`` shares.

A tool takes the name of a vehicle folder (default the scenario default,
:data:`mjroll.vehicles.DEFAULT_VEHICLE`), resolves it through :mod:`mjroll.vehicles` (so the
folders of ``MJROLL_VEHICLES_DIR`` work as the bundled ones do), reads that vehicle's files
and writes into the files its manifest names. A name that is no vehicle, or a vehicle whose
data are bad, ends the tool with one line on stderr naming what is wrong (for an unknown name:
the vehicles available) and exit status 2, as the ``mjroll`` commands do.

Importing this module puts the project root on ``sys.path`` (the tools run from a source
checkout: ``python tools/<tool>.py``).
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from mjroll import vehicles  # noqa: E402
from mjroll.errors import InputDataError  # noqa: E402

__all__ = ["EXIT_BAD_INPUT", "ROOT", "add_vehicle_argument", "run", "shown"]

EXIT_BAD_INPUT = 2


def add_vehicle_argument(parser) -> None:
    """Add ``--vehicle NAME`` to an :class:`argparse.ArgumentParser`."""
    parser.add_argument("--vehicle", default=vehicles.DEFAULT_VEHICLE, metavar="NAME",
                        help="vehicle folder to work on (default: %(default)s; one of "
                             + ", ".join(vehicles.available_vehicles()) + ", or a folder of "
                             + vehicles.VEHICLES_DIR_ENV + ")")


def shown(path: Path) -> str:
    """``path`` relative to the project root when it lies inside it (as committed files name
    each other), else absolute."""
    path = Path(path).resolve()
    try:
        return path.relative_to(ROOT).as_posix()
    except ValueError:
        return str(path)


def run(main, argv=None) -> int:
    """``main(argv)``, with an :class:`mjroll.errors.InputDataError` (an unknown vehicle, bad
    vehicle data) turned into one line on stderr and exit status 2."""
    try:
        return main(argv) or 0
    except InputDataError as exc:
        name = Path(sys.argv[0]).name
        print(f"{name}: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return EXIT_BAD_INPUT
