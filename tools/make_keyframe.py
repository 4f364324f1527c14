"""Settle a vehicle on its gear at the model's own mass and write its `parked` keyframe.

Run from the project root after changing the gear, tyres, gear data or mass:
``python tools/make_keyframe.py [--vehicle NAME]`` (default ``apache``). It releases the
aircraft level just above its static height (``--release-height-m``; default the height of the
present ``parked`` keyframe rounded up to the next centimetre: 1.58 m for the Apache) with the
gear laws of mjroll.vehicle.Vehicle (gas struts, seal friction; brakes off), lets it settle for
8 s with the scene's integrator, zeroes the wheel spin angles and the along-runway drift, and
replaces the <keyframe> block at the end of the vehicle's MJCF (the manifest's ``mjcf``).
tests/model/test_gear.py checks that the keyframe is static (nothing moves from it).

The ``parked`` keyframe is in the MJCF name contract (:mod:`mjroll.mjcf_contract`), so a new
vehicle starts with a rough one (any ``qpos`` with the aircraft a little above its gear) that
this tool then replaces.

Run for the Apache, this tool writes a keyframe that differs from the committed one in the
seventh digit (z 1.57951099 against 1.57951026 m, strut arms 5.424e-4 against 5.454e-4 rad):
the committed keyframe was written when the gas struts came in (commit d6679e6) and the gear
laws changed later; the settle ends where the seal friction holds it, which depends on the gear
law. Rewriting it would move the results, so it is left as it is.
"""

import argparse
import math
import re
import sys

import numpy as np
from vehicle_arg import add_vehicle_argument, run

from mjroll import units
from mjroll.vehicle import Vehicle

SETTLE_TIME = 8.0  # [s]


def settle(v: Vehicle, release_height: float) -> np.ndarray:
    d, m = v.data, v.model
    d.qpos[:] = m.qpos0
    d.qpos[2] = release_height
    d.qvel[:] = 0.0
    v.refresh()
    for _ in range(int(SETTLE_TIME / v.timestep)):
        v.step()
    qpos = d.qpos.copy()
    qpos[0] = 0.0
    qpos[1] = 0.0
    for dof in v.wheel_dofs:
        qpos[m.jnt_qposadr[m.dof_jntid[dof]]] = 0.0
    qpos[3:7] /= np.linalg.norm(qpos[3:7])
    print("static strut strokes / full stroke:", np.round(v.strut_strokes() / v.gear.strut_full_stroke, 4),
          "tyre loads [N]:", np.round(v.tire_loads(), 1))
    return qpos


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_vehicle_argument(ap)
    ap.add_argument("--release-height-m", type=float, default=None,
                    help="fuselage height at release [m] (default: the present parked "
                         "keyframe's, rounded up to the next cm)")
    args = ap.parse_args(argv)
    v = Vehicle(model=args.vehicle)
    release = args.release_height_m
    if release is None:
        key = v.model.key("parked").id
        release = math.ceil(float(v.model.key_qpos[key][2]) * 100.0) / 100.0
    qpos = settle(v, release)
    path = v.spec.mjcf
    text = path.read_text()
    values = " ".join(f"{x:.9g}" for x in qpos)
    block = (
        "  <keyframe>\n"
        f"    <!-- Parked at {v.gross_mass / units.LB:,.0f} lb, static deflection; written by "
        "tools/make_keyframe.py. -->\n"
        f'    <key name="parked" qpos="{values}"/>\n'
        "  </keyframe>\n"
    )
    text = re.sub(r"  <keyframe>.*?</keyframe>\n", "", text, flags=re.S)
    text = text.replace("</mujoco>", block + "</mujoco>")
    path.write_text(text)
    print("parked qpos:", values)
    return 0


if __name__ == "__main__":
    sys.exit(run(main))
