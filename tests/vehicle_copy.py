"""Test helpers: a copy of the bundled Apache folder under another name, and a scenario that
flies it (the tests of vehicle folders of other shapes, broken ones and the four-wheel copy).

The Apache's manifest names its MJCF and scene as ``../apache.xml`` and
``../runway_scene.xml``, so the copy ``base/name`` gets them beside it in ``base``; point
``MJROLL_VEHICLES_DIR`` at ``base`` to fly it. A run's ``summary.json`` keeps some figures in
nested groups: :func:`flat_summary` reads it as one mapping.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ASSETS = ROOT / "assets"
SCENARIOS = ROOT / "scenarios"


def copy_apache(base: Path, name: str) -> Path:
    """``base/name``: a copy of ``assets/apache``, its MJCF and scene beside it in ``base``."""
    shutil.copytree(ASSETS / "apache", base / name)
    for xml in ("apache.xml", "runway_scene.xml"):
        shutil.copy(ASSETS / xml, base / xml)
    return base / name


def scenario_for(path: Path, scenario: str, name: str) -> Path:
    """Write ``path``: the bundled scenario file ``scenario`` flown by the vehicle ``name``."""
    text = (SCENARIOS / scenario).read_text(encoding="utf-8")
    assert "  model: apache\n" in text
    path.write_text(text.replace("  model: apache\n", f"  model: {name}\n"), encoding="utf-8")
    return path


def flat_summary(out_dir: Path) -> dict:
    """``out_dir/summary.json`` with its nested groups merged in (the top level wins)."""
    summary = json.loads((Path(out_dir) / "summary.json").read_text())
    flat = {}
    for value in summary.values():
        if isinstance(value, dict):
            flat.update(value)
    flat.update(summary)
    return flat
