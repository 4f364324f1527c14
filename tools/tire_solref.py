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

Run from the project root: ``python tools/tire_solref.py [--vehicle NAME]`` (default
``apache``). It builds the vehicle (:class:`mjroll.vehicle.Vehicle`, its scene with the
``parked`` keyframe), takes each tyre's stated stiffness and damping as the vehicle reads them
from its MJCF (``Vehicle.gear``), and rewrites the tyres' ``solref`` attributes in the
vehicle's MJCF (the manifest's ``mjcf``; ``--print`` only prints them).
tests/model/test_gear.py checks the settled stiffness against the stated value, which is the
real acceptance criterion.
"""

import argparse
import re
import sys

import mujoco
from vehicle_arg import add_vehicle_argument, run

from mjroll.vehicle import Vehicle


def solrefs(vehicle: Vehicle) -> dict:
    """Tyre geom name -> (k_ref, b_ref) from the stated stiffness and damping."""
    model = vehicle.model
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("parked").id)
    mujoco.mj_forward(model, data)
    # the tyre geoms, in the order of the vehicle's gear arrays (its wheels list)
    stated = {f"tire_{w}": (float(vehicle.gear.tire_stiffness[i]),
                            float(vehicle.gear.tire_damping[i]))
              for i, w in enumerate(vehicle.wheel_names)}
    out = {}
    for i in range(data.ncon):
        c = data.contact[i]
        gid = c.geom2 if model.geom(c.geom2).name.startswith("tire") else c.geom1
        name = model.geom(gid).name
        if name not in stated:
            continue
        k, cdamp = stated[name]
        a_inv = float(data.efc_diagA[c.efc_address])
        d = float(model.geom_solimp[gid][0])
        out[name] = (k * a_inv * (1 - d), cdamp * a_inv * (1 - d))
        print(f"{name}: A = {a_inv:.5f} 1/kg, d = {d}: solref=\"-{out[name][0]:.6g} -{out[name][1]:.6g}\"")
    missing = set(stated) - set(out)
    if missing:
        raise SystemExit(f"no contact for {sorted(missing)} at the parked pose")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_vehicle_argument(ap)
    ap.add_argument("--print", action="store_true", help="print only, do not rewrite the MJCF")
    args = ap.parse_args(argv)
    vehicle = Vehicle(model=args.vehicle)
    values = solrefs(vehicle)
    if args.print:
        return 0
    path = vehicle.spec.mjcf
    text = path.read_text()
    for name, (k_ref, b_ref) in values.items():
        pattern = rf'(<geom\b[^>]*\bname="{name}"[^>]*\bsolref=")[^"]*(")'
        text, n = re.subn(pattern, rf"\g<1>-{k_ref:.6g} -{b_ref:.6g}\g<2>", text)
        if n != 1:
            raise SystemExit(f"{path}: could not find the solref of {name}")
    path.write_text(text)
    print(f"rewrote the tyre solref in {path}")
    return 0


if __name__ == "__main__":
    sys.exit(run(main))
