"""Data flows one way: a module imports only from its own layer or lower ones, and no
modules import each other in a cycle.

Layers as in shared/conventions.md ("The shape of the house"), with the floors the imports
actually need: the trim, the speeds, the phase logic and the metrics use only the vehicle
and the force models (layers 1-5) and are used by the simulation loop, so they sit below it
(floor 6), and the loop and the simulation above them (floor 7). mujoco may be imported
only by the vehicle layer and above (force models never import it). Imports are read from
the source, function-level ones included (a function-level import is still a dependency).
"""

import ast
from pathlib import Path

import mjroll

LAYERS = {
    "units": 1, "frames": 1, "_jit": 1, "kernel_cache": 1, "params": 1, "layout": 1,
    "errors": 1, "yamlio": 1, "suffixes": 1,  # the input layer: error base, reader, suffixes
    "atmosphere": 2,
    "config": 3, "types": 3, "pilots": 3, "vehicles": 3, "summary_fields": 3,
    "scenario_schema": 3, "scenario_load": 3, "scenario_export": 3, "mjcf_contract": 3,
    "controllers": 3,  # the pilots package (mjroll.controllers): config, types, input layer
    "outputs": 3,  # output files and provenance: beside the configuration (sim.py writes)
    "rotor": 4, "rotor_params": 4, "rotor_algebra": 4, "aero": 4, "surfaces": 4, "gear": 4,
    "airframe_params": 4, "aircraft_data": 4, "gear_data": 4,
    "engine": 4, "forces": 4,
    "vehicle_check": 4, "runnable": 4,  # what validate and run refuse before simulating
    "gear_kernel": 4,  # the compiled gear laws over packed arrays (no MuJoCo)
    "vehicle": 5, "mjstep": 5, "physics_model": 5,
    # the aircraft in one state (trim, its speeds) and the logic read each step
    "flight": 6, "trim": 6, "speeds": 6, "phases": 6, "metrics": 6, "history": 6,
    # the takeoff: the loop and the simulation (and the forks of a simulation)
    "loop": 7, "procedures": 7, "sim": 7, "forking": 7,
    # the analyses and reports: they only call the simulation
    "executor": 8, "workers": 8, "dask_local": 8, "sweep": 8, "figures": 8,
    "runway": 8, "runway_required": 8, "runway_cdp": 8, "optimize": 8, "optimize_report": 8,
    "ground_roll_bound": 8, "recognition": 8,
    "kernel_warm": 8,  # flies a takeoff to compile the kernels (install, first use)
    "render": 8, "render_camera": 8, "render_overlay": 8, "render_scene": 8, "render_writer": 8,
    "plots": 8, "plots_takeoff": 8, "plots_runs": 8,
    "chart": 8, "chart_spec": 8, "chart_search": 8, "chart_run": 8, "chart_report": 8,
    "chart_plots": 8,
    # the command line on top
    "commands": 9, "cli": 9, "__main__": 9,
}
MUJOCO_FROM_LAYER = 5
PACKAGE = Path(mjroll.__file__).parent


def _modules() -> dict[str, Path]:
    """Every module of the package by dotted name (``mjroll.chart``, ``mjroll.commands.run``),
    the pilots (``mjroll.controllers``, a symlink) included."""
    out = {}
    paths = list(PACKAGE.rglob("*.py")) + list((PACKAGE / "controllers").glob("*.py"))
    for path in paths:
        rel = path.relative_to(PACKAGE).with_suffix("")
        parts = ["mjroll", *rel.parts]
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _imports(path: Path, package: str = "mjroll") -> set[str]:
    """Dotted names a module imports, at any depth (function-level ones too); relative
    imports resolved against ``package`` (the module's package)."""
    tree = ast.parse(path.read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            module = node.module or ""
            if node.level:
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                module = ".".join(base + ([module] if module else []))
            names.add(module)
            names.update(f"{module}.{alias.name}" for alias in node.names)
    return names


def _package_of(name: str, path: Path) -> str:
    return name if path.name == "__init__.py" else name.rpartition(".")[0]


def _layer(name: str) -> int | None:
    parts = name.split(".")
    return LAYERS.get(parts[1]) if len(parts) > 1 and parts[0] == "mjroll" else None


def test_every_module_has_a_layer():
    for path in PACKAGE.glob("*.py"):
        if path.stem != "__init__":
            assert path.stem in LAYERS, f"mjroll/{path.name} has no layer in this test"
    for path in PACKAGE.iterdir():
        if path.is_dir() and (path / "__init__.py").is_file() and path.name != "controllers":
            assert path.name in LAYERS, f"mjroll/{path.name}/ has no layer in this test"


def test_imports_go_down_the_layers():
    modules = _modules()
    for name, path in modules.items():
        layer = _layer(name)
        if layer is None:  # the package itself and the pilots (checked below)
            continue
        for target in _imports(path, _package_of(name, path)):
            if target.startswith("mjroll.") and target not in ("mjroll.controllers",):
                to = _layer(target)
                if target.split(".")[1] == "controllers" or to is None:
                    continue
                assert to <= layer, f"{name} (layer {layer}) imports {target} (layer {to})"
            if target.split(".")[0] == "mujoco":
                assert layer >= MUJOCO_FROM_LAYER, f"{name} imports mujoco below the vehicle layer"


def _graph() -> dict[str, set[str]]:
    """Module -> the package's modules it imports (a name ``mjroll.x.y`` imported as
    ``from mjroll.x import y`` counts as ``mjroll.x.y`` when that is a module, else as
    ``mjroll.x``); the package's ``__init__`` (re-exports for the Python API) is left out."""
    modules = _modules()
    graph = {}
    for name, path in modules.items():
        if name == "mjroll":
            continue
        targets = set()
        for target in _imports(path, _package_of(name, path)):
            while target and target not in modules:
                target = target.rpartition(".")[0]
            if target and target not in ("mjroll", name):
                targets.add(target)
        graph[name] = targets
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan, iterative)."""
    index, low, on_stack, stack, out = {}, {}, set(), [], []
    counter = 0
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            for child in children:
                if child not in graph:
                    continue
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph[child]))))
                    break
                if child in on_stack:
                    low[node] = min(low[node], index[child])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.append(member)
                        if member == node:
                            break
                    if len(component) > 1:
                        out.append(sorted(component))
    return out


def test_the_cycle_finder_finds_a_cycle():
    """The check below could fail: a three-module ring and a pair are found, a chain is not."""
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"e"}, "e": {"d"}, "f": {"a"}, "g": set()}
    assert sorted(_cycles(graph)) == [["a", "b", "c"], ["d", "e"]]
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": set()}) == []


def test_no_import_cycles():
    """No two modules import each other, directly or through others, at module level or
    inside a function."""
    assert _cycles(_graph()) == []


def test_the_graph_sees_function_level_and_relative_imports(tmp_path):
    """The import reader counts an import inside a function and a relative one."""
    (tmp_path / "m.py").write_text("def f():\n    from mjroll import sim\n"
                                   "    from .x import y\n")
    names = _imports(tmp_path / "m.py", "mjroll.commands")
    assert "mjroll.sim" in names and "mjroll.commands.x.y" in names


def test_controllers_import_only_config_and_types():
    """The pilots (shipped as mjroll.controllers) import only config, types and units of
    mjroll, as a plug-in should, plus their own package (and the JIT helpers, _jit, for a
    compiled kernel, the layout declarations, layout, for its packed arrays, and the input
    layer, errors/yamlio/suffixes, for their gains files)."""
    package = PACKAGE / "controllers"
    assert package.is_dir(), "mjroll.controllers is missing"
    for path in package.glob("*.py"):
        for name in _imports(path, "mjroll.controllers"):
            if name.startswith("mjroll") and not name.startswith("mjroll.controllers"):
                module = ".".join(name.split(".")[:2])  # mjroll.types.Command: mjroll.types
                assert module in ("mjroll", "mjroll.config", "mjroll.types", "mjroll.units",
                                "mjroll._jit", "mjroll.layout", "mjroll.errors", "mjroll.yamlio",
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
