"""Data flows one way: a module imports only from its own layer or lower ones.

Layers as in shared/conventions.md ("The shape of the house"); mujoco may be imported only by
the vehicle layer and above (force models never import it).
"""

import ast
from pathlib import Path

import mjroll

LAYERS = {
    "units": 1, "frames": 1, "_jit": 1, "params": 1, "layout": 1,
    "errors": 1, "yamlio": 1, "suffixes": 1,  # the input layer: error base, reader, suffixes
    "atmosphere": 2,
    "config": 3, "types": 3, "pilots": 3, "vehicles": 3,
    "scenario_schema": 3, "scenario_load": 3, "scenario_export": 3, "mjcf_contract": 3,
    "controllers": 3,  # the pilots package (mjroll.controllers): config, types, input layer
    "rotor": 4, "aero": 4, "gear": 4, "engine": 4, "forces": 4, "vehicle_check": 4,
    "vehicle": 5, "mjstep": 5,
    "sim": 6, "flight": 6, "trim": 6, "phases": 6, "metrics": 6, "loop": 6, "history": 6,

    "outputs": 3,  # output files and provenance: beside the configuration (sim.py writes)
    "forking": 7,
    "executor": 8, "runway": 8,
    "optimize": 8, "sweep": 8, "render": 8, "plots": 8, "figures": 8, "cli": 8, "__main__": 8,
    "chart": 8, "chart_plots": 8,
}
MUJOCO_FROM_LAYER = 5


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
            if node.module == "mjroll":
                names.update(f"mjroll.{alias.name}" for alias in node.names)
    return names


def test_every_module_has_a_layer():
    package = Path(mjroll.__file__).parent
    for path in package.glob("*.py"):
        if path.stem != "__init__":
            assert path.stem in LAYERS, f"mjroll/{path.name} has no layer in this test"


def test_imports_go_down_the_layers():
    package = Path(mjroll.__file__).parent
    for path in package.glob("*.py"):
        if path.stem == "__init__":
            continue
        layer = LAYERS[path.stem]
        for name in _imports(path):
            if name.startswith("mjroll."):
                target = name.split(".")[1]
                assert LAYERS[target] <= layer, f"{path.stem} (layer {layer}) imports {target} ({LAYERS[target]})"
            if name.split(".")[0] == "mujoco":
                assert layer >= MUJOCO_FROM_LAYER, f"{path.stem} imports mujoco below the vehicle layer"


def test_controllers_import_only_config_and_types():
    """The pilots (shipped as mjroll.controllers) import only config, types and units of
    mjroll, as a plug-in should, plus their own package (and the JIT helpers, _jit, for a
    compiled kernel, and the input layer, errors/yamlio/suffixes, for their gains files)."""
    package = Path(mjroll.__file__).parent / "controllers"
    assert package.is_dir(), "mjroll.controllers is missing"
    for path in package.glob("*.py"):
        for name in _imports(path):
            if name.startswith("mjroll"):
                assert name in ("mjroll", "mjroll.config", "mjroll.types", "mjroll.units",
                                "mjroll._jit", "mjroll.errors", "mjroll.yamlio",
                                "mjroll.suffixes"), (path.name, name)


def test_the_wheel_has_no_generic_top_level_controllers_package():
    """The pilots ship inside the mjroll namespace, not as a top-level 'controllers' that
    could clash with another distribution's."""
    import tomllib

    pyproject = Path(__file__).resolve().parents[2] / "pyproject.toml"
    if not pyproject.is_file():  # pragma: no cover - tests run from an unpacked sdist only
        return
    wheel = tomllib.loads(pyproject.read_text())["tool"]["hatch"]["build"]["targets"]["wheel"]
    assert wheel["packages"] == ["mjroll"]
