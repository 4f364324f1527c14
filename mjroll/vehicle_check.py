"""Checking a whole vehicle without MuJoCo: what ``mjroll validate`` loads.

:func:`check_vehicle` loads every file of a vehicle's folder with its own loader, each with
the strict reader and the range checks of the input layer: the manifest and the MJCF names
(:func:`mjroll.vehicles.vehicle_spec`, :mod:`mjroll.mjcf_contract`), the force data
(:func:`mjroll.aircraft_data.load_aircraft_data`), the gear data (:func:`mjroll.gear_data.load_gear_data`)
and the paper pilot's gains (:func:`mjroll.controllers.gains.load_gains`). The first problem is
raised as the loader's :class:`mjroll.errors.InputDataError` subclass (one line). The same
loaders run when a vehicle is built for a flight, so what validate accepts, run accepts.

Layer 4 (beside the force models whose data it loads); never imports mujoco.
"""

from __future__ import annotations

from mjroll.controllers.gains import load_gains
from mjroll.aircraft_data import check_surface_sites, load_aircraft_data
from mjroll.gear_data import check_wheels, load_gear_data
from mjroll.mjcf_contract import mjcf_names
from mjroll.vehicles import VehicleSpec, vehicle_spec

__all__ = ["check_scenario", "check_vehicle"]


def check_vehicle(name: str) -> VehicleSpec:
    """Load and check the whole vehicle ``name``: its manifest and MJCF names
    (:func:`vehicle_spec`), its force data (:func:`mjroll.aircraft_data.load_aircraft_data`) and the
    MJCF sites its lifting surfaces name (:func:`mjroll.aircraft_data.check_surface_sites`), its gear
    data (:func:`mjroll.gear_data.load_gear_data`) and the gains file of every pilot it lists
    (the paper pilot's with :func:`mjroll.controllers.gains.load_gains`). Raises the loader's
    :class:`mjroll.errors.InputDataError` subclass (one line) on the first problem; MuJoCo is
    not imported."""
    spec = vehicle_spec(name)
    data = load_aircraft_data(spec.force_data)
    check_surface_sites(data, mjcf_names(spec.scene)["site"],
                        source=f"{spec.mjcf.name} (scene {spec.scene.name})")
    check_wheels(load_gear_data(spec.gear_data), spec)
    for pilot, path in spec.pilot_gains.items():
        if pilot == "paper":
            load_gains(path)
    return spec


def check_scenario(scenario) -> VehicleSpec:
    """:func:`check_vehicle` for a loaded scenario's vehicle, plus the scenario's own
    ``pilot.gains_file`` when it flies the paper pilot (what ``mjroll validate`` checks
    beyond the scenario file itself)."""
    spec = check_vehicle(scenario.vehicle.model)
    pilot = scenario.pilot
    if pilot.gains_file is not None and pilot.controller in (
            "paper", "mjroll.controllers.paper_pilot:PaperPilot",
            "controllers.paper_pilot:PaperPilot"):
        load_gains(pilot.gains_file)
    return spec
