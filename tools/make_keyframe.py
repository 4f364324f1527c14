"""Settle the aircraft on its gear at the model's own mass and write the `parked` keyframe.

Run from the project root after changing the gear, tyres, gear data or mass:
``python tools/make_keyframe.py``. It releases the aircraft level just above its static
height with the gear laws of mjroll.vehicle.Vehicle (gas struts, seal friction; brakes off),
lets it settle for 8 s with the scene's integrator, zeroes the wheel spin angles and the
along-runway drift, and replaces the <keyframe> block at the end of assets/apache.xml.
tests/model/test_gear.py checks that the keyframe is static (nothing moves from it).
"""

import re
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
VEHICLE = ROOT / "assets" / "apache.xml"

from mjroll.vehicle import Vehicle  # noqa: E402


def settle() -> np.ndarray:
    v = Vehicle()
    d, m = v.data, v.model
    d.qpos[:] = m.qpos0
    d.qpos[2] = 1.58
    d.qvel[:] = 0.0
    v.refresh()
    for _ in range(int(8.0 / v.timestep)):
        v.step()
    qpos = d.qpos.copy()
    qpos[0] = 0.0
    qpos[1] = 0.0
    for name in v.wheel_names:   # the wheels' spin joints (mjroll.mjcf_contract.WHEEL_NAMES)
        qpos[m.jnt_qposadr[m.joint(f"wheel_{name}").id]] = 0.0
    qpos[3:7] /= np.linalg.norm(qpos[3:7])
    print("static strut strokes / full stroke:", np.round(v.strut_strokes() / v.gear.strut_full_stroke, 4),
          "tyre loads [N]:", np.round(v.tire_loads(), 1))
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
