"""Derive the tyre contact solref (direct form) from a stated tyre stiffness and damping.

MuJoCo's soft contact with impedance d (solimp, constant here) and direct solref
(-k_ref, -b_ref) has the regulariser R = (1 - d)/d * A_approx, where A_approx
(``efc_diagA``) is MuJoCo's approximation of the contact-space inverse inertia built
from ``body_invweight0`` (computed once at qpos0, so it does not change with the pose). The
solver gives (A + R) f = a_ref - a0; for the direct form MuJoCo uses
a_ref = -(k_ref / d^2) d r - (b_ref / d) v = -(k_ref r + b_ref v) / d. At rest A f = -a0, so
R f = a_ref and the force/penetration ratio is
    K = k_ref / (d R) = k_ref / ((1 - d) A_approx),   likewise C = b_ref / ((1 - d) A_approx).
Hence
    k_ref = K (1 - d) A_approx,   b_ref = C (1 - d) A_approx.
(Measured: the exact J M^-1 J^T in place of A_approx gives a tyre 2.3x too stiff, and
omitting the 1/d factor 5 % too stiff.) Run from the project root: ``python tools/tire_solref.py``;
paste the printed solref into assets/apache.xml. tests/model/test_gear.py checks the
settled stiffness against the stated value, which is the real acceptance criterion.
"""

from pathlib import Path

import mujoco

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    model = mujoco.MjModel.from_xml_path(str(ROOT / "assets" / "runway_scene.xml"))
    data = mujoco.MjData(model)
    if model.nkey and "parked" in [model.key(i).name for i in range(model.nkey)]:
        mujoco.mj_resetDataKeyframe(model, data, model.key("parked").id)
    else:
        data.qpos[2] = 1.58
    mujoco.mj_forward(model, data)
    stated = {
        "tire_left": ("tire_stiffness_main", "tire_damping_main"),
        "tire_right": ("tire_stiffness_main", "tire_damping_main"),
        "tire_tail": ("tire_stiffness_tail", "tire_damping_tail"),
    }
    for i in range(data.ncon):
        c = data.contact[i]
        gid = c.geom2 if model.geom(c.geom2).name.startswith("tire") else c.geom1
        name = model.geom(gid).name
        if name not in stated:
            continue
        k = float(model.numeric(stated[name][0]).data[0])
        cdamp = float(model.numeric(stated[name][1]).data[0])
        a_inv = float(data.efc_diagA[c.efc_address])
        d = float(model.geom_solimp[gid][0])
        k_ref = k * a_inv * (1 - d)
        b_ref = cdamp * a_inv * (1 - d)
        print(f"{name}: A = {a_inv:.5f} 1/kg, d = {d}: solref=\"-{k_ref:.4g} -{b_ref:.4g}\"")


if __name__ == "__main__":
    main()
