"""The vehicle tools take ``--vehicle NAME`` (``tools/vehicle_arg.py``).

Each runs as a user runs it (``python tools/<tool>.py``, a subprocess). An unknown name is one
line on stderr listing the vehicles, exit 2. On a copy of the Apache folder in a temporary
``MJROLL_VEHICLES_DIR`` whose manifest names its own MJCF and scene, ``make_runway_scene``
writes the scene the manifest names, equal to the committed ``assets/runway_scene.xml`` but
for the model name, the MJCF it includes and the comment naming it, and MuJoCo compiles it;
``tire_solref --print`` gives the solref values committed in ``assets/apache.xml``.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
ASSETS = ROOT / "assets"


def _tool(name, *args, env=None):
    environ = dict(os.environ, **(env or {}))
    return subprocess.run([sys.executable, str(ROOT / "tools" / name), *args],
                          capture_output=True, text=True, env=environ, timeout=300)


@pytest.fixture
def copy(tmp_path):
    folder = tmp_path / "copter"
    shutil.copytree(ASSETS / "apache", folder)
    shutil.copy(ASSETS / "apache.xml", folder / "copter.xml")
    manifest = folder / "vehicle.yaml"
    text = manifest.read_text()
    for old, new in (("mjcf: ../apache.xml", "mjcf: copter.xml"),
                     ("scene: ../runway_scene.xml", "scene: scene.xml")):
        assert old in text
        text = text.replace(old, new)
    manifest.write_text(text)
    shutil.copy(ASSETS / "runway_scene.xml", folder / "scene.xml")  # a placeholder
    return folder


@pytest.mark.parametrize("tool", ["make_runway_scene.py", "tire_solref.py", "make_keyframe.py",
                                  "calibrate_power.py"])
def test_unknown_vehicle_is_one_line_and_exit_2(tool):
    proc = _tool(tool, "--vehicle", "no_such_copter")
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().split("\n")
    assert len(lines) == 1 and "no_such_copter" in lines[0] and "apache" in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr


def test_make_runway_scene_writes_the_scene_the_manifest_names(copy):
    (copy / "scene.xml").unlink()  # the tool makes it; it need not exist
    proc = _tool("make_runway_scene.py", "--vehicle", "copter",
                 env={"MJROLL_VEHICLES_DIR": str(copy.parent)})
    assert proc.returncode == 0, proc.stderr
    made = (copy / "scene.xml").read_text()
    committed = (ASSETS / "runway_scene.xml").read_text()
    expected = (committed.replace('<mujoco model="apache_runway">', '<mujoco model="copter_runway">')
                .replace("(assets/apache.xml)", f"({copy / 'copter.xml'})")
                .replace('<include file="apache.xml"/>', '<include file="copter.xml"/>'))
    assert expected != committed
    assert made == expected
    import mujoco

    model = mujoco.MjModel.from_xml_path(str(copy / "scene.xml"))
    assert model.body("fuselage").id > 0


def test_tire_solref_reproduces_the_committed_solref(copy):
    env = {"MJROLL_VEHICLES_DIR": str(copy.parent)}
    assert _tool("make_runway_scene.py", "--vehicle", "copter", env=env).returncode == 0
    proc = _tool("tire_solref.py", "--vehicle", "copter", "--print",
                 env={"MJROLL_VEHICLES_DIR": str(copy.parent)})
    assert proc.returncode == 0, proc.stderr
    printed = dict(re.findall(r'^(tire_\w+): .*solref="([^"]*)"', proc.stdout, flags=re.M))
    committed = dict(re.findall(r'<geom name="(tire_\w+)"[^>]*\bsolref="([^"]*)"',
                                (ASSETS / "apache.xml").read_text()))
    assert printed and printed == committed
