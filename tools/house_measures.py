"""Structure measures of the package, counted the same way before and after a refactor.

Usage: ``python tools/house_measures.py [ROOT]`` (ROOT defaults to the repository). Prints:

- hand-written modules over 600 and over 800 lines (a module whose docstring says it is
  generated is left out);
- import cycles among ``mjroll``/``controllers`` modules (module-level and function-level
  imports alike, from ``import`` statements parsed with :mod:`ast`);
- imports that run back up a floor (a module importing one of a higher layer, by the layer
  table of ``tests/unit/test_layers.py``, the project's own statement of its floors), counted
  once per pair of modules;
- function-level import statements of ``mjroll``;
- hand-numbered indices: names bound by unpacking ``range(n)`` and ``N_* = <int>`` width
  constants, plus subscripts by an integer literal (``a[7]``);
- public modules without ``__all__``.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

def layers(root: Path) -> dict:
    """The ``LAYERS`` table of tests/unit/test_layers.py (module stem -> floor)."""
    tree = ast.parse((root / "tests" / "unit" / "test_layers.py").read_text())
    for node in tree.body:
        if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") == "LAYERS":
            return ast.literal_eval(node.value)
    return {}


def modules(root: Path):
    for base in ("mjroll", "controllers"):
        for path in sorted((root / base).rglob("*.py")):
            if "controllers" in path.parts and base == "mjroll":
                continue  # mjroll/controllers is a link to controllers/
            rel = path.relative_to(root).with_suffix("")
            name = ".".join(rel.parts)
            if name.endswith(".__init__"):
                name = name[: -len(".__init__")]
            yield name, path


def imported(tree: ast.Module, name: str, is_pkg: bool):
    """(target module, at function level) for every import of mjroll/controllers."""
    out = []

    def visit(node, depth):
        for child in ast.iter_child_nodes(node):
            d = depth + isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef))
            if isinstance(child, ast.Import):
                for a in child.names:
                    out.append((a.name, d > 0, a is child.names[0]))
            elif isinstance(child, ast.ImportFrom):
                mod = child.module or ""
                if child.level:
                    pkg = name.split(".") if is_pkg else name.split(".")[:-1]
                    pkg = pkg[: len(pkg) - (child.level - 1)]
                    mod = ".".join(pkg + ([mod] if mod else []))
                out.append((mod, d > 0, True))
                for a in child.names:
                    out.append((f"{mod}.{a.name}", d > 0, False))
            visit(child, d)

    visit(tree, 0)
    return out


def main(root: Path) -> None:
    mods = dict(modules(root))
    trees = {n: ast.parse(p.read_text(), str(p)) for n, p in mods.items()}
    lines = {n: len(p.read_text().splitlines()) for n, p in mods.items()}
    generated = {n for n, t in trees.items()
                 if "generated" in (ast.get_docstring(t) or "").lower().split("\n")[0]}

    LAYERS = layers(root)
    edges: dict[str, set] = {n: set() for n in mods}
    fn_level = 0
    upward = set()
    for n, t in trees.items():
        for target, at_fn, first in imported(t, n, mods[n].name == "__init__.py"):
            if at_fn and first and target.split(".")[0] == "mjroll":
                fn_level += 1
            target = target.replace("mjroll.controllers", "controllers")
            while target and target not in mods:
                target = target.rpartition(".")[0]
            if not target or target == n or target in ("mjroll", "controllers"):
                continue
            edges[n].add(target)
            a, b = LAYERS.get(n.split(".")[1] if "." in n else n), LAYERS.get(
                target.split(".")[1] if "." in target else target)
            if n.startswith("mjroll.") and a is not None and b is not None and b > a:
                upward.add(f"{n} -> {target}")

    # cycles: strongly connected components of size > 1 (Tarjan)
    index, low, stack, on, sccs, counter = {}, {}, [], set(), [], [0]
    sys.setrecursionlimit(10000)

    def strong(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges[v]:
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                sccs.append(sorted(comp))

    for v in mods:
        if v not in index:
            strong(v)

    ranged, widths, literal_subscripts = 0, 0, 0
    for n, t in trees.items():
        if n in generated:
            continue
        for node in ast.walk(t):
            if isinstance(node, ast.Assign) and isinstance(node.value, ast.Call) and \
                    getattr(node.value.func, "id", "") == "range":
                for tgt in node.targets:
                    if isinstance(tgt, ast.Tuple):
                        ranged += len(tgt.elts)
            elif isinstance(node, ast.Assign) and len(node.targets) == 1 and \
                    isinstance(node.targets[0], ast.Name) and node.targets[0].id.startswith("N_") \
                    and isinstance(node.value, ast.Constant) and isinstance(node.value.value, int):
                widths += 1
            elif isinstance(node, ast.Subscript) and isinstance(node.slice, ast.Constant) and \
                    isinstance(node.slice.value, int) and not isinstance(node.slice.value, bool):
                literal_subscripts += 1

    no_all = sorted(n for n, t in trees.items()
                    if not n.rsplit(".", 1)[-1].startswith("_")
                    and not any(isinstance(s, ast.Assign) and any(
                        getattr(x, "id", "") == "__all__" for x in s.targets) for s in t.body))
    hand = {n: k for n, k in lines.items() if n not in generated}
    print(f"modules: {len(mods)}, lines: {sum(lines.values())}")
    print(f"hand-written modules over 600 lines: {sum(k > 600 for k in hand.values())}; "
          f"over 800: {sum(k > 800 for k in hand.values())}")
    for n, k in sorted(hand.items(), key=lambda kv: -kv[1]):
        if k > 600:
            print(f"  {k:5d} {n}")
    print(f"import cycles (strongly connected groups): {len(sccs)}")
    for c in sccs:
        print("  " + " <-> ".join(c))
    print(f"imports that run back up a floor: {len(upward)}")
    for u in sorted(upward):
        print("  " + u)
    print(f"function-level imports of mjroll: {fn_level}")
    print(f"hand-numbered indices: {ranged} names from range(), {widths} N_* widths, "
          f"{literal_subscripts} integer-literal subscripts; total {ranged + widths + literal_subscripts}")
    print(f"public modules without __all__: {len(no_all)}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[1])
