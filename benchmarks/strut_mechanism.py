"""Why the struts are arm-hinge parameters and not a held actuator force: the measurement.

Two ways to put the gas/oil strut law of mjroll.gear into MuJoCo, on the same model:

* ``hinge`` (what mjroll.vehicle does): each step the arm hinge gets the gas spring's tangent
  stiffness and spring reference, the orifice as ``dof_dampingpoly`` (MuJoCo integrates it at
  every RK4 stage, and implicitly with Euler and implicitfast) and the seal friction as
  friction loss;
* ``held``: the strut force (gas + orifice, from the state at the start of the step) as a
  generalised force on the hinge, held over the step (over the four RK4 stages), with the same
  seal friction loss. This is what a ``<general>`` actuator whose control is set each step
  does.

Drop test: 10 ft/s at contact, rotor lift 2/3 W at the CG, level attitude with all tyres
touching at once. Prints the peak tyre loads and strut strokes against a 0.125-ms RK4 run of
``hinge`` for Euler and RK4 at 1, 2, 4, 8 ms, then which sink rates (6-22 ft/s) each
mechanism survives (no MuJoCo instability warning or non-finite state) at 4, 6 and 8 ms.

Usage: ``python benchmarks/strut_mechanism.py``; about a minute.
"""

from __future__ import annotations

import mujoco
import numpy as np

from mjroll import gear, gear_data, units
from mjroll.gear_kernel import strut_kinematics
from mjroll.physics_model import assets_dir
from mjroll.vehicle import SimulationError, Vehicle
from mjroll.vehicles import DEFAULT_VEHICLE, vehicle_spec

ARMS = ("arm_left", "arm_right", "arm_tail")


def hinge_drop(sink_rate, dt, integrator, duration=1.5):
    """Peak tyre loads [N] and strokes [m] with mjroll's own gear (None if unstable)."""
    v = Vehicle(timestep=dt, integrator=integrator)
    lift = 2.0 / 3.0 * v.weight
    v.set_drop(sink_rate, lift=lift)
    try:
        for _ in range(int(round(duration / dt))):
            v.apply_world_force_at_cg((0.0, 0.0, lift))
            v.step()
    except SimulationError:
        return None
    return v.peak_tire_loads.copy(), v.peak_strut_strokes.copy()


def held_drop(sink_rate, dt, integrator, duration=1.5):
    """The same drop with the strut force held over each step as a hinge force."""
    v = Vehicle(timestep=dt, integrator=integrator)
    lift = 2.0 / 3.0 * v.weight
    v.set_drop(sink_rate, lift=lift)
    m = mujoco.MjModel.from_xml_path(str(assets_dir() / "runway_scene.xml"))
    m.opt.timestep = dt
    m.opt.integrator = v.model.opt.integrator
    d = mujoco.MjData(m)
    d.qpos[:] = v.data.qpos
    d.qvel[:] = v.data.qvel
    data = gear_data.load_gear_data()
    struts = [data.struts[w.strut] for w in vehicle_spec(DEFAULT_VEHICLE).wheels]
    geometry = []
    for k, w in enumerate(("left", "right", "tail")):
        jnt = m.joint(ARMS[k]).id
        arm = m.jnt_bodyid[jnt]
        top = m.site_pos[m.site(f"strut_top_{w}").id] - m.body_pos[arm]
        bottom = m.site_pos[m.site(f"strut_bottom_{w}").id].copy()
        extended = m.tendon_range[m.tendon(f"strut_{w}").id, 1]
        full = extended - m.tendon_range[m.tendon(f"strut_{w}").id, 0]
        geometry.append((m.jnt_qposadr[jnt], m.jnt_dofadr[jnt], top, bottom, extended, full))
    fuselage = m.body("fuselage").id
    touch = [m.sensor_adr[m.sensor(f"tire_load_{w}").id] for w in ("left", "right", "tail")]
    peak_load = np.zeros(3)
    peak_stroke = np.zeros(3)
    warnings = int(d.warning.number.sum())
    mujoco.mj_forward(m, d)
    for _ in range(int(round(duration / dt))):
        for k, (qa, da, top, bottom, extended, full) in enumerate(geometry):
            length, d1, _ = strut_kinematics(d.qpos[qa], top, bottom)
            stroke = min(extended - length, full)
            rate = -d1 * d.qvel[da]
            s = struts[k]
            force = (s.gas_force(stroke)
                     + gear.strut_orifice_force(rate, s.orifice_compression, s.orifice_rebound,
                                                s.orifice_relief_force))
            d.qfrc_applied[da] = force * d1
            m.dof_frictionloss[da] = s.seal_friction * abs(d1)
            peak_stroke[k] = max(peak_stroke[k], extended - length)
        d.xfrc_applied[fuselage, 2] = lift
        mujoco.mj_step(m, d)
        if int(d.warning.number.sum()) != warnings or not np.all(np.isfinite(d.qpos)):
            return None
        peak_load = np.maximum(peak_load, [d.sensordata[a] for a in touch])
    return peak_load, peak_stroke


def main() -> None:
    import argparse

    from _benchutil import SMOKE_HELP

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    smoke = ap.parse_args().smoke
    steps = (0.004,) if smoke else (0.001, 0.002, 0.004, 0.008)
    integrators = ("Euler",) if smoke else ("Euler", "RK4")
    sink = 10 * units.FT
    ref = hinge_drop(sink, 0.001 if smoke else 0.000125, "RK4")
    print(f"reference (hinge, RK4 0.125 ms), 10-ft/s drop, lift 2/3 W: peak tyre loads "
          f"{ref[0][0] / 1e3:.2f} / {ref[0][2] / 1e3:.2f} kN (main/tail), strokes "
          f"{ref[1][0] * 1e3:.1f} / {ref[1][2] * 1e3:.1f} mm\n")
    print("difference from the reference [%]: tyre load main/tail, stroke main/tail")
    print(f"  {'integrator':<10} {'mechanism':<9}" + "".join(f"{f'{dt * 1e3:g} ms':>28}" for dt in steps))
    for integrator in integrators:
        for name, fn in (("held", held_drop), ("hinge", hinge_drop)):
            cells = []
            for dt in steps:
                r = fn(sink, dt, integrator)
                if r is None:
                    cells.append(f"{'unstable':>28}")
                    continue
                e_load = 100 * (r[0][[0, 2]] / ref[0][[0, 2]] - 1)
                e_stroke = 100 * (r[1][[0, 2]] / ref[1][[0, 2]] - 1)
                cells.append(f"{e_load[0]:+6.1f}/{e_load[1]:+6.1f} {e_stroke[0]:+6.1f}/{e_stroke[1]:+6.1f}")
            print(f"  {integrator:<10} {name:<9}" + "".join(f"{c:>28}" for c in cells))
    print("\nstable drops (sink rate at contact, ft/s; lift 2/3 W):")
    rates = (10,) if smoke else (6, 10, 14, 18, 22)
    print(f"  {'integrator':<10} {'mechanism':<9} {'dt':>6}  " + " ".join(f"{r:>4}" for r in rates))
    for integrator in integrators:
        for name, fn in (("held", held_drop), ("hinge", hinge_drop)):
            for dt in (0.004,) if smoke else (0.004, 0.006, 0.008):
                ok = ["  ok" if fn(r * units.FT, dt, integrator) is not None else " DIV" for r in rates]
                print(f"  {integrator:<10} {name:<9} {dt * 1e3:4g}ms  " + " ".join(ok))


if __name__ == "__main__":
    main()
