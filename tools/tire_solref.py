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
With a small impedance (d = 0.05 in assets/apache.xml) R is large against the true inverse
inertia, and the contact force is K r + C v in a fast impact as well (a penalty tyre); with
d near 1 the penetration instead follows the reference dynamics, whatever the wheel's mass.
(Measured: the exact J M^-1 J^T in place of A_approx gives a tyre 2.3x too stiff, and
omitting the 1/d factor 5 % too stiff.)

Run from the project root: ``python tools/tire_solref.py``. It rewrites the three tyre
``solref`` attributes in assets/apache.xml (``--print`` only prints them).
tests/model/test_gear.py checks the settled stiffness against the stated value, which is the
real acceptance criterion.
"""

import argparse
import re
from pathlib import Path

import mujoco

ROOT = Path(__file__).resolve().parents[1]
VEHICLE = ROOT / "assets" / "apache.xml"


def solrefs() -> dict:
    """Tyre geom name -> (k_ref, b_ref) from the stated stiffness and damping."""
    model = mujoco.MjModel.from_xml_path(str(ROOT / "assets" / "runway_scene.xml"))
    data = mujoco.MjData(model)
    if model.nkey and "parked" in [model.key(i).name for i in range(model.nkey)]:
        mujoco.mj_resetDataKeyframe(model, data, model.key("parked").id)
    else:
        data.qpos[2] = 1.58
    mujoco.mj_forward(model, data)
    from mjroll.vehicles import DEFAULT_VEHICLE, vehicle_spec

    # each wheel's tyre type names its stated constants (mjroll.mjcf_contract.TIRE_NAMES)
    stated = {f"tire_{w.name}": (f"tire_stiffness_{w.tire}", f"tire_damping_{w.tire}")
              for w in vehicle_spec(DEFAULT_VEHICLE).wheels}
    out = {}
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
        out[name] = (k * a_inv * (1 - d), cdamp * a_inv * (1 - d))
        print(f"{name}: A = {a_inv:.5f} 1/kg, d = {d}: solref=\"-{out[name][0]:.6g} -{out[name][1]:.6g}\"")
    missing = set(stated) - set(out)
    if missing:
        raise SystemExit(f"no contact for {sorted(missing)} at the parked pose")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--print", action="store_true", help="print only, do not rewrite the MJCF")
    args = ap.parse_args()
    values = solrefs()
    if args.print:
        return
    text = VEHICLE.read_text()
    for name, (k_ref, b_ref) in values.items():
        pattern = rf'(<geom name="{name}" class="wheel" size="[^"]*" solref=")[^"]*(")'
        text, n = re.subn(pattern, rf"\g<1>-{k_ref:.6g} -{b_ref:.6g}\g<2>", text)
        if n != 1:
            raise SystemExit(f"{VEHICLE}: could not find the solref of {name}")
    VEHICLE.write_text(text)
    print(f"rewrote the tyre solref in {VEHICLE}")


if __name__ == "__main__":
    main()
