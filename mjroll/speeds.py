"""The speeds of a takeoff scenario: TOSS, V_MIN and V_Y, without building a takeoff.

A takeoff (:class:`mjroll.procedures.Takeoff`), the chart (:func:`mjroll.chart.condition_speeds`),
the optimisers (:func:`mjroll.optimize.scenario_toss`, :func:`mjroll.runway.scenario_toss`)
and the figures all need the same three speeds of one weight and atmosphere; this module is
the one place that says how they are found:

- the **derived speeds** come from the trim (:func:`mjroll.trim.cached_derived_speeds`:
  V_MIN, TOSS, V_Y, the minimum-power speed [m/s] and the one-engine contingency torque
  [%], cached per weight, atmosphere and force-model data);
- the **TOSS a takeoff flies** is ``procedure.toss`` when the scenario gives it, else the
  derived one; when there is none (no airspeed gives 100 ft/min on the one-engine torque,
  or a trim did not converge) a continued takeoff is not flown (``no_toss``, with the
  reason) and any takeoff uses ``inf`` (no one-engine phase).

An all-engines takeoff with a given TOSS needs no trim at all (its V_MIN and V_Y stay NaN).

Symbols: TOSS takeoff safety speed, V_MIN the lowest one-engine level-flight speed, V_Y the
best-rate-of-climb speed, all true airspeeds [m/s].
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

from mjroll import units
from mjroll.engine import Engine
from mjroll.trim import cached_derived_speeds
from mjroll.vehicle import Vehicle

__all__ = ["TOSS_MATCH", "TakeoffSpeeds", "derived_speeds", "takeoff_speeds",
           "scenario_speeds", "scenario_toss"]

TOSS_MATCH = 0.01 * units.KT
"""[m/s] two liftoff speeds closer than this are the same speed (TOSS already in a list)."""


@dataclass(frozen=True)
class TakeoffSpeeds:
    """The speeds a takeoff flies [m/s].

    ``toss`` is finite, or ``inf`` when there is none; ``v_min`` and ``v_y`` are NaN when
    they were not derived (or do not exist). ``derived`` holds every derived speed (the
    keys of :func:`derived_speeds`, NaN when not derived); ``no_toss`` is the reason a
    continued takeoff cannot be flown (None when it can, and for other procedures).
    """

    toss: float
    v_min: float
    v_y: float
    derived: dict = field(default_factory=dict)
    no_toss: str | None = None


def derived_speeds(vehicle, environment, data=None) -> dict:
    """V_MIN, TOSS, V_Y, the minimum-power speed [m/s] and the one-engine torque [%] of a
    vehicle (its gross mass) in an environment (pressure altitude, temperature), cached.

    Raises RuntimeError when a trim they need does not converge.
    """
    data = vehicle.aircraft_data if data is None else data
    return cached_derived_speeds(vehicle, data, vehicle.gross_mass,
                                 environment.pressure_altitude, environment.temperature)


def takeoff_speeds(procedure, environment, gross_mass: float, oei_torque_available: float,
                   derive: Callable[[], dict]) -> TakeoffSpeeds:
    """The speeds a takeoff with this procedure flies (the law :class:`mjroll.procedures.Takeoff`
    and :func:`scenario_speeds` share).

    Parameters
    ----------
    procedure : mjroll.config.ProcedureConfig
        ``kind`` and ``toss`` [m/s or None] are read.
    environment : mjroll.config.EnvironmentConfig
        For the no-TOSS reason (pressure altitude [m], temperature [K]).
    gross_mass : float
        [kg] for the no-TOSS reason.
    oei_torque_available : float
        [-] one-engine contingency torque available (fraction of 100 %), for the reason.
    derive : callable
        Returns :func:`derived_speeds` (called only when the speeds are needed).
    """
    speeds = {"toss": math.nan, "v_y": math.nan, "v_min": math.nan}
    toss = procedure.toss
    why = ""
    no_toss = None
    # the derived speeds (trims): TOSS when it is not given, V_MIN for the warnings and
    # V_Y for a liftoff above TOSS; an all-engines takeoff with a given TOSS needs none
    if toss is None or procedure.kind != "all_engines_takeoff":
        try:
            speeds = derive()
        except RuntimeError as exc:  # a trim the derived speeds need did not converge
            why = str(exc)
        else:
            why = ("no airspeed gives 100 ft/min on the one-engine contingency torque "
                   f"({100 * oei_torque_available:.1f} %)")
    if toss is None:
        toss = speeds.get("toss", math.nan)
        if not math.isfinite(toss):
            if procedure.kind in ("continued_takeoff", "category_a_takeoff"):
                no_toss = (f"no takeoff safety speed at "
                           f"{gross_mass / units.LB:.0f} lb, "
                           f"{environment.pressure_altitude / units.FT:.0f} ft, "
                           f"{environment.temperature - units.ZERO_CELSIUS:.0f} degC: {why}")
            toss = math.inf  # all engines: the gains rise from liftoff, no OEI phase
    return TakeoffSpeeds(toss=toss, v_min=speeds.get("v_min", math.nan),
                         v_y=speeds.get("v_y", math.nan), derived=speeds, no_toss=no_toss)


def scenario_speeds(scenario, vehicle=None) -> TakeoffSpeeds:
    """:func:`takeoff_speeds` of a takeoff scenario, from its vehicle alone (no flight, no
    pilot, no takeoff is built).

    Parameters
    ----------
    scenario : mjroll.config.Scenario
        A takeoff scenario (its procedure, environment and vehicle are read).
    vehicle : mjroll.vehicle.Vehicle, optional
        The scenario's vehicle when already built (default: built here, mass and model).
    """
    if vehicle is None:
        # the trim reads the mass, the geometry and the data only (not the timestep,
        # integrator, friction or runway slope the simulation sets)
        vehicle = Vehicle(gross_mass=scenario.vehicle.gross_weight, model=scenario.vehicle.model)
    env = scenario.environment
    air = env.atmosphere()
    data = vehicle.aircraft_data
    oei = Engine(data.engine, air.pressure, air.temperature).rating_torque_pct("oei_contingency")
    return takeoff_speeds(scenario.procedure, env, vehicle.gross_mass, oei * 0.01,
                          lambda: derived_speeds(vehicle, env, data))


def scenario_toss(scenario) -> float:
    """The TOSS [m/s] a takeoff of ``scenario`` flies: ``procedure.toss`` when given (no
    trim), else the derived one; ``inf`` when there is none."""
    if scenario.procedure.toss is not None:
        return float(scenario.procedure.toss)
    return float(scenario_speeds(scenario).toss)
