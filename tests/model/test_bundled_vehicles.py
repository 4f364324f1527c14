"""Every bundled vehicle, the same checks (MuJoCo Menagerie's per-model test).

The vehicles are the folders :func:`mjroll.vehicles.bundled_vehicles` lists (not a list written
here), so a second helicopter is tested by adding its folder. For each one, at the middle of
its manifest's ``limits.gross_weight_lb`` range:

- it loads and compiles: ``mjroll validate``'s whole-vehicle check passes, its scene compiles
  in MuJoCo with the visual geoms (what ``render`` builds) and without (what ``run`` builds);
- it settles on its gear, parked with the brakes on: after 4 s the fuselage is still (CG
  speed below 1 mm/s), only wheel bodies touch the runway, and the normal contact forces
  (MuJoCo's own, ``mj_contactForce``) and the tyre-load sensors each sum to m g, m the sum
  of the model's body masses, which is the mass asked for. Tolerance 0.2 %: at rest on a
  level plane the normal forces carry the whole weight exactly; what is left is the residual
  vertical acceleration of a settling, damped suspension (measured 1e-5 of g for the Apache);
- it trims in level flight out of ground effect at 40 % of its ``limits.speed_kt.max`` (a
  speed near the bucket of any helicopter's power curve): the total non-gravity force the trim
  reports, turned to the world frame by a rotation written here from the trim's pitch and
  roll, cancels the weight within 0.1 % of it in every axis (the rotor's thrust vector
  balances weight and drag), the main-rotor thrust carries the weight within the share the
  other surfaces could take (0.8 to 1.25 W), and the power is positive, at least the main
  rotor's ideal induced power T v_i (momentum theory, Glauert's edgewise inflow solved here:
  a lower bound, as profile and parasite power and kappa > 1 only add), at least the two rotor
  shaft powers (the losses are not negative), and below the all-engines takeoff rating;
- it rolls 5 s on the runway behind a tow vehicle (``procedure.kind: tow`` at 10 kt) without
  a named failure: outcome ``success``, it moved forward less than the tow speed allows
  (5 s x 10 kt, +10 % for the tow law's overshoot), stayed on the centreline and level, and
  in the last 2 s the tow force is the rolling drag mu m g of the gear data's rolling friction
  on a level runway within 10 % (the tow law still trimming out its start).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from mjroll import units, vehicles
from mjroll.config import load_scenario_text
from mjroll.sim import run
from mjroll.trim import Trimmer
from mjroll.vehicle import Vehicle
from mjroll.vehicle_check import check_vehicle

BUNDLED = vehicles.bundled_vehicles()
TOW_SPEED_KT = 10.0
ROLL_TIME = 5.0  # [s]


def test_there_is_a_bundled_vehicle():
    assert vehicles.DEFAULT_VEHICLE in BUNDLED


def _mid_mass(spec) -> float:
    return 0.5 * (spec.min_gross_mass + spec.max_gross_mass)


def _rotation(roll: float, pitch: float) -> np.ndarray:
    """Body -> world for the frame of mjroll's bodies (x forward, y left, z up), zero
    heading: nose-up pitch turns about -y, right-wing-down roll about +x."""
    cp, sp = math.cos(pitch), math.sin(pitch)
    cr, sr = math.cos(roll), math.sin(roll)
    r_pitch = np.array([[cp, 0.0, -sp], [0.0, 1.0, 0.0], [sp, 0.0, cp]])
    r_roll = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    return r_pitch @ r_roll


@pytest.mark.parametrize("name", BUNDLED)
def test_loads_and_compiles(name):
    spec = vehicles.vehicle_spec(name)
    check_vehicle(name)
    visual = mujoco.MjModel.from_xml_path(str(spec.scene))
    v = Vehicle(model=name)
    assert v.model.nq == visual.nq and v.model.nv == visual.nv
    assert v.model.nbody == visual.nbody
    assert v.model.key("parked").id >= 0


@pytest.mark.parametrize("name", BUNDLED)
def test_settles_on_its_gear_parked_with_brakes_on(name):
    spec = vehicles.vehicle_spec(name)
    v = Vehicle(gross_mass=_mid_mass(spec), model=name)
    m, d = v.model, v.data
    v.reset()
    v.brake_command[:] = 1.0
    for _ in range(int(4.0 / v.timestep)):
        v.step()
    mass = float(np.sum(m.body_mass))
    assert mass == pytest.approx(_mid_mass(spec), rel=1e-9)
    weight = mass * float(np.linalg.norm(m.opt.gravity))
    fuselage = m.body("fuselage").id
    root = m.jnt_dofadr[m.joint("root").id]
    assert np.linalg.norm(d.qvel[root:root + 3]) < 1e-3  # the free joint's linear velocity
    force = np.zeros(6)
    normal = 0.0
    for i in range(d.ncon):
        c = d.contact[i]
        for g in (c.geom1, c.geom2):
            assert m.geom_bodyid[g] != fuselage, m.geom(g).name  # only the gear touches
        mujoco.mj_contactForce(m, d, i, force)
        normal += force[0] * abs(c.frame[2])  # frame[0:3] is the normal; the plane is level
    assert d.ncon > 0
    assert normal == pytest.approx(weight, rel=2e-3)
    assert float(np.sum(v.tire_loads())) == pytest.approx(weight, rel=2e-3)


@pytest.mark.parametrize("name", BUNDLED)
def test_trims_in_level_flight_at_mid_weight(name):
    spec = vehicles.vehicle_spec(name)
    trimmer = Trimmer(_mid_mass(spec), 0.0, model=name)
    speed = 0.4 * spec.max_speed
    res = trimmer.trim(speed)
    assert res.trimmed, res.residual
    weight = _mid_mass(spec) * units.G0
    # the force balance, in the world frame
    total = _rotation(res.roll, res.pitch) @ np.asarray(res.diagnostics["force"])
    total += np.array([0.0, 0.0, -weight])
    assert np.max(np.abs(total)) < 1e-3 * weight, total / weight
    thrust = res.diagnostics["main_thrust"]
    assert 0.8 * weight < thrust < 1.25 * weight
    # the power: above the ideal induced power, at least the shaft powers, below the rating
    rho = trimmer.atmosphere.density
    area = math.pi * trimmer.data.main_rotor.radius ** 2
    v_i = math.sqrt(thrust / (2 * rho * area))  # hover value, then Glauert by fixed point
    for _ in range(200):
        v_i = thrust / (2 * rho * area * math.hypot(speed, v_i))
    assert res.main_rotor_power > thrust * v_i > 0
    assert res.power_required >= res.main_rotor_power + res.tail_rotor_power
    assert 0 < res.torque_pct < trimmer.engine.rating_torque_pct("takeoff")


@pytest.mark.parametrize("name", BUNDLED)
def test_rolls_5_s_behind_a_tow_vehicle(name):
    spec = vehicles.vehicle_spec(name)
    mass = _mid_mass(spec)
    scenario = load_scenario_text(f"""
name: roll_{name}
vehicle: {{model: {name}, gross_weight_lb: {mass / units.LB:.6f}}}
initial: {{speed_kt: 0}}
procedure: {{kind: tow, tow_speed_kt: {TOW_SPEED_KT:g}}}
stop: {{max_time_s: {ROLL_TIME:g}}}
""")
    result = run(scenario)
    assert result.outcome == "success", result.reason
    h = result.history
    t = h["time"]
    assert t[-1] - t[0] == pytest.approx(ROLL_TIME, abs=0.05)
    moved = h["x"][-1] - h["x"][0]
    assert 0.0 < moved < 1.1 * TOW_SPEED_KT * units.KT * ROLL_TIME
    assert np.max(np.abs(h["y"])) < 0.1
    for angle in ("pitch", "roll"):
        assert np.max(np.abs(h[angle])) < 2.0 * units.DEG, angle
    late = t >= t[-1] - 2.0
    mu = Vehicle(model=name).gear_data.runway.rolling_friction
    assert np.mean(h["tow_force"][late]) == pytest.approx(mu * mass * units.G0, rel=0.10)
