"""Scenario files: YAML in, typed frozen SI objects out, one error type for every mistake.

A scenario file is data with the top-level keys ``name``, ``description`` and the sections
``vehicle``, ``environment``, ``initial``, ``pilot``, ``procedure``, ``stop``, ``outputs`` and
``simulation``. Every dimensional key carries a unit suffix in the file
(``gross_weight_lb``, ``liftoff_speed_kt``, ``cdp_height_ft``) and is converted to SI exactly
once, here; the objects returned hold bare SI names (``gross_weight`` [kg]).

The schema lives in one table, :data:`SCHEMA` (one :class:`KeySpec` per key: base name,
dimension, range and default in display units, whether it is required, which procedure kinds
use it). The loader, the range checks, :func:`scenario_to_dict` and the reference page
``docs/scenario_reference.md`` (``python -m mjroll.config > docs/scenario_reference.md``) are
all driven by it.

Errors
------
Every problem, whatever the input, raises :class:`ScenarioError`, whose ``str()`` is one line::

    FILE: KEY = VALUE: WHAT IS ALLOWED
    FILE: KEY: WHAT IS WRONG / ALLOWED
    FILE: WHAT IS WRONG

for example::

    scenarios/x.yaml: vehicle.gross_weight_lb = -5: must be between 12000 and 23000 lb
    scenarios/x.yaml: procedure.cdp_hieght_ft: unknown key; did you mean 'cdp_height_ft'?
    scenarios/x.yaml: vehicle.gross_weight: missing unit suffix; write gross_weight_lb or gross_weight_kg
    scenarios/x.yaml: cannot read file: No such file or directory

Values coming from ``--set`` overrides are marked ``(from --set)`` after the key.
:class:`ScenarioError` derives from :class:`mjroll.errors.InputDataError`, the base of every
input error, and files are read with the one strict YAML reader :mod:`mjroll.yamlio`.

This module is the public face of three parts, and re-exports their names:
:mod:`mjroll.scenario_schema` (the error, units, :data:`SCHEMA`, the SI objects),
:mod:`mjroll.scenario_load` (validation, reading, overrides, built-in scenarios) and
:mod:`mjroll.scenario_export` (:func:`scenario_to_dict`, the reference page).
"""

from __future__ import annotations


from mjroll import scenario_export as _export
from mjroll import scenario_load as _load_module
from mjroll import scenario_schema as _schema
from mjroll.scenario_export import reference_markdown, scenario_to_dict
from mjroll.scenario_load import (
    apply_overrides, builtin_scenario_path, list_builtin_scenarios, load_scenario,
    load_scenario_text, scenario_from_dict,
)
from mjroll.scenario_schema import (
    DIMENSIONS, INTEGRATORS, PROCEDURE_KINDS, SCHEMA, EnvironmentConfig, InitialConfig, KeySpec,
    OutputsConfig, PilotConfig, ProcedureConfig, Scenario, ScenarioError, SimulationConfig,
    StopConfig, Unit, VehicleConfig,
)

__all__ = [
    "DIMENSIONS",
    "EnvironmentConfig",
    "INTEGRATORS",
    "InitialConfig",
    "KeySpec",
    "OutputsConfig",
    "PROCEDURE_KINDS",
    "PilotConfig",
    "ProcedureConfig",
    "SCHEMA",
    "Scenario",
    "ScenarioError",
    "SimulationConfig",
    "StopConfig",
    "Unit",
    "VehicleConfig",
    "apply_overrides",
    "builtin_scenario_path",
    "list_builtin_scenarios",
    "load_scenario",
    "load_scenario_text",
    "reference_markdown",
    "scenario_from_dict",
    "scenario_to_dict",
]

# Every name of the three parts, private helpers included (chart, sweep and the executor use
# a few of them: _show, _one_line, _type_name, _key_text, _same_quantity_keys, _yaml_load).
for _part in (_schema, _load_module, _export):
    globals().update({k: v for k, v in vars(_part).items()
                      if not (k.startswith("__") and k.endswith("__")) and k != "annotations"})
del _part


if __name__ == "__main__":  # pragma: no cover
    print(reference_markdown(), end="")
