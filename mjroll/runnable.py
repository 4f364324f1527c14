"""What :func:`mjroll.sim.run` refuses before it simulates, checked without the simulation.

:func:`check_runnable` is the check ``mjroll run`` makes before it creates an output folder
and ``mjroll validate`` makes after the vehicle check: a procedure this version cannot fly,
a takeoff without a pilot, a pilot that does not resolve or cannot be built (its gains file
included). It lives apart from :mod:`mjroll.sim` so that a cheap command does not import the
loop, MuJoCo or the compiled kernels for it (issue 18, item 4); :mod:`mjroll.sim` re-exports
all three names.

The procedure kinds and which of them are takeoffs (flown by a pilot) are the scenario
schema's (:data:`mjroll.scenario_schema.PROCEDURE_KINDS`, ``TAKEOFF_KINDS``); a test checks
that the simulation's procedure registry agrees with them.
"""

from __future__ import annotations

from mjroll.pilots import PilotError, resolve_pilot
from mjroll.scenario_schema import PROCEDURE_KINDS, TAKEOFF_KINDS

__all__ = ["NotAvailableError", "check_runnable", "pilot_class", "pilot_gains_file"]


class NotAvailableError(RuntimeError):
    """The scenario asks for something this version of mjroll cannot run yet."""


def pilot_gains_file(scenario, spec):
    """The gains file a scenario's pilot flies with: ``pilot.gains_file`` if given, else the
    vehicle's gains for that (registered) pilot, else None."""
    if scenario.pilot.gains_file is not None:
        return scenario.pilot.gains_file
    from mjroll.pilots import registered_pilots

    name = scenario.pilot.controller
    for registered, target in registered_pilots().items():
        if name == target:  # the code path of a registered pilot: its gains too
            name = registered
    return spec.gains_file(name)


def pilot_class(scenario):
    """The pilot class a takeoff scenario names (``pilot.controller``), resolved; raises
    :class:`NotAvailableError` (one line) for ``none`` or a pilot that does not resolve."""
    pilot = scenario.pilot
    if pilot.controller == "none":
        raise NotAvailableError(
            f"{scenario.source}: pilot.controller = 'none': procedure.kind = "
            f"{scenario.procedure.kind!r} needs a pilot; allowed: a registered pilot such as "
            "'paper'")
    try:
        return resolve_pilot(pilot.controller, scenario.source)
    except PilotError as exc:
        raise NotAvailableError(str(exc)) from None


def check_runnable(scenario) -> None:
    """Refuse, before anything is simulated, what :func:`mjroll.sim.run` would refuse: a
    procedure this version cannot fly, a takeoff without a pilot, a pilot that does not
    resolve or cannot be built (its gains file included). Raises :class:`NotAvailableError`
    (one line)."""
    kind = scenario.procedure.kind
    if kind not in PROCEDURE_KINDS:
        raise NotAvailableError(
            f"{scenario.source}: procedure.kind = {kind!r}: not available; available: "
            f"{', '.join(PROCEDURE_KINDS)}")
    if kind not in TAKEOFF_KINDS:
        return
    pilot = scenario.pilot
    cls = pilot_class(scenario)
    from mjroll.vehicles import vehicle_spec

    try:
        # a pilot's optional check() refuses what building it would, without building it
        # (the paper pilot's needs no numba); else it is built
        check = getattr(cls, "check", None)
        (check if callable(check) else cls)(
            dt=1.0 / pilot.update_rate, gain_scale=pilot.gain_scale,
            gains_file=pilot_gains_file(scenario, vehicle_spec(scenario.vehicle.model)))
    except PilotError as exc:
        raise NotAvailableError(str(exc)) from None
    except (ValueError, TypeError, OSError) as exc:
        raise NotAvailableError(f"{scenario.source}: pilot.controller = "
                                f"{pilot.controller!r}: {exc}") from None
