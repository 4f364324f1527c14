"""Settle the aircraft on its gear at the model's own mass and write the `parked` keyframe.

Run from the project root after changing the gear, tyres or mass in assets/apache.xml:
``python tools/make_keyframe.py``. It releases the aircraft level just above its static
height, lets it settle for 6 s with the model's integrator, zeroes the wheel spin angles and
the along-runway drift, and replaces the <keyframe> block at the end of assets/apache.xml.
tests/model/test_gear.py checks that the keyframe is static (nothing moves from it).
"""

import re
from pathlib import Path

import mujoco
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
VEHICLE = ROOT / "assets" / "apache.xml"


def settle() -> np.ndarray:
    model = mujoco.MjModel.from_xml_path(str(ROOT / "assets" / "runway_scene.xml"))
    data = mujoco.MjData(model)
    data.qpos[2] = 1.58
    for _ in range(int(6.0 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    qpos = data.qpos.copy()
    qpos[0] = 0.0
    qpos[1] = 0.0
    for name in ("main_wheel_left", "main_wheel_right", "tail_wheel"):
        qpos[model.jnt_qposadr[model.joint(name).id]] = 0.0
    qpos[3:7] /= np.linalg.norm(qpos[3:7])
    return qpos


def main() -> None:
    qpos = settle()
    text = VEHICLE.read_text()
    values = " ".join(f"{v:.9g}" for v in qpos)
    block = (
        "  <keyframe>\n"
        "    <!-- Parked at 21,000 lb, static deflection; written by tools/make_keyframe.py. -->\n"
        f'    <key name="parked" qpos="{values}"/>\n'
        "  </keyframe>\n"
    )
    text = re.sub(r"  <keyframe>.*?</keyframe>\n", "", text, flags=re.S)
    text = text.replace("</mujoco>", block + "</mujoco>")
    VEHICLE.write_text(text)
    print("parked qpos:", values)


if __name__ == "__main__":
    main()
