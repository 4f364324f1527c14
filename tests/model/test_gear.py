"""Landing gear: gas/oil struts, tyres, brakes and runway friction; drop tests and braked stops.

Expected values and their sources (each reference is written out in the test, never taken
from mjroll's own helpers):
- statics: tyre loads sum to the weight within 0.5 %; main/tail split equals the lever-arm
  split from the CG and wheel positions within 2 %;
- static strut stroke about 40 % of the full stroke [DOSSIER s11 gap 8, E]: accepted 35-45 %;
  and equal (within 0.5 mm) to the inverse of the polytropic law at the strut load found from
  the trailing arm's moment balance;
- the strut law as MuJoCo applies it: the arm-hinge torque equals F_gas(s) L'(theta) plus the
  orifice term, with L' from finite differences of MuJoCo's own tendon length (1e-6 relative);
- tyre deflection = load / stated stiffness (the solref calibration) within 2 %, between 10 %
  and 35 % of the tyre radius at rest;
- drop tests in the level attitude with all tyres touching at once (14 CFR 29.479(a)(1)),
  rotor lift at the CG during the impact (29.473(a)): the limit drop (29.725) at 6 ft/s with
  lift 2/3 W keeps the tyres below 40 % of their radius (E, the usual limit for a loaded
  aircraft tyre; the brief's figure) and the struts below 90 % of their stroke; the reserve
  energy drop (29.727: 1.5 x the limit drop height, i.e. ~10 ft/s, rotor lift up to 1.5 x 2/3 W
  = W) and the harsher 10-ft/s drop at 2/3 W do not bottom the struts and keep each tyre
  short of its section height (where it bottoms), estimated from the dossier's ~32 % section
  deflection at the static load (s6): section height = static deflection / 0.32;
- after every drop the aircraft settles (vertical speed and rates below 1 mm/s) within 6 s;
- braked stops on the vehicle alone: distance within 10 % of v^2 / (2 a), with ``a`` solved in
  the test from the brake-torque limit, the anti-skid limit eta mu N, the rolling friction and
  the load transfer to the mains (statics), dry and wet; the braked aircraft comes to rest and
  stays; the brakes hold it on the 10-deg slope of 14 CFR 29.735;
- towed (brakes off): drag = rolling friction x normal load within 10 %; drift < 0.1 m over
  500 m; heading within 0.5 deg (locked tail wheel).
"""

import json
import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from mjroll import config, gear_data, sim, units
from mjroll.vehicle import Vehicle

WHEELS = ("left", "right", "tail")   # the AH-64A's wheels (assets/apache/vehicle.yaml)

FT = units.FT
G = units.G0
P_AMB = 101325.0  # [Pa] standard sea-level pressure (the gas spring's outside)


def _scenario(name, *overrides):
    return config.load_scenario(config.builtin_scenario_path(name), overrides=overrides)


def _gas_force(stroke, strut):
    """The polytropic law of [DOSSIER s11 gap 8], written again here."""
    area, volume = strut.piston_area, strut.gas_volume
    return area * (strut.preload_pressure * (volume / (volume - area * stroke)) ** strut.polytropic_exponent - P_AMB)


def _stroke_at(force, strut):
    """Inverse of the polytropic law: the stroke at which the gas spring pushes ``force``."""
    area, volume = strut.piston_area, strut.gas_volume
    pressure = force / area + P_AMB
    return volume / area * (1.0 - (strut.preload_pressure / pressure) ** (1.0 / strut.polytropic_exponent))


def _struts(v):
    return (v.gear_data.struts["main"], v.gear_data.struts["main"], v.gear_data.struts["tail"])


# --------------------------------------------------------------------------- parked
@pytest.fixture(scope="module")
def parked_result():
    # Released 1 cm above the static pose with the clock running from release; "settled"
    # means every speed below 1 mm/s (sim.SETTLED_SPEED).
    return sim.run(
        _scenario(
            "parked",
            "simulation.settle_time_s=0",
            "initial.drop_height_m=0.01",
            "stop.max_time_s=5",
        )
    )


def test_parked_settles_within_3_s_without_warnings(parked_result):
    s = parked_result.summary
    assert s["outcome"] == "success", s["reason"]
    assert s["settle_time"] is not None and s["settle_time"] <= 3.0


def test_parked_loads_sum_to_weight(parked_result):
    s = parked_result.summary
    assert abs(s["load_sum_error"]) < 0.005


def test_parked_main_tail_split_matches_lever_arms(parked_result):
    s = parked_result.summary
    assert s["tail_load_fraction"] == pytest.approx(s["tail_load_fraction_lever"], rel=0.02)
    # The dossier's estimate for a CG at FS 202: about 19 % on the tail wheel (s6).
    assert 0.15 < s["tail_load_fraction"] < 0.23


def test_parked_strut_strokes_and_tyre_deflections_are_plausible(parked_result):
    s = parked_result.summary
    v = Vehicle()
    for k, w in enumerate(WHEELS):
        assert 0.35 <= s[f"strut_stroke_fraction_{w}"] <= 0.45, w
        deflection = s[f"tire_deflection_{w}"]
        assert deflection == pytest.approx(s[f"tire_load_{w}"] / v.gear.tire_stiffness[k], rel=0.02), w
        assert 0.10 * v.gear.tire_radius[k] <= deflection <= 0.35 * v.gear.tire_radius[k], w


def test_static_stroke_is_the_gas_law_at_the_arm_statics():
    # Moment balance of each trailing arm (arm + wheel) about its pivot at rest: the tyre's
    # normal load at the contact point, the arm's and wheel's weights, and the strut force
    # along the strut axis; the gas law inverted for that force must give the stroke.
    v = Vehicle()
    for _ in range(int(2.0 / v.timestep)):
        v.step()
    m, d = v.model, v.data
    g = -m.opt.gravity
    loads = v.tire_loads()
    strokes = v.strut_strokes()
    for k, w in enumerate(WHEELS):
        arm, wheel = m.body(f"arm_{w}").id, m.body(f"wheel_{w}").id
        pivot = d.xpos[arm]
        centre = d.xpos[wheel]
        contact = centre - np.array([0.0, 0.0, 0.5 * (centre[2] + v.gear.tire_radius[k])])
        top = d.site_xpos[m.site(f"strut_top_{w}").id]
        bottom = d.site_xpos[m.site(f"strut_bottom_{w}").id]
        axis = (bottom - top) / np.linalg.norm(bottom - top)  # the strut pushes the arm this way
        moment = np.cross(contact - pivot, [0.0, 0.0, loads[k]])
        moment += np.cross(d.xipos[arm] - pivot, -m.body_mass[arm] * g)
        moment += np.cross(centre - pivot, -m.body_mass[wheel] * g)
        per_newton = np.cross(bottom - pivot, axis)
        strut_force = -moment[1] / per_newton[1]
        expected = _stroke_at(strut_force, _struts(v)[k])
        assert strokes[k] == pytest.approx(expected, abs=5e-4), w
        assert strokes[k] / v.gear.strut_full_stroke[k] == pytest.approx(0.40, abs=0.01), w


def test_hinge_torque_is_the_strut_law():
    # Airborne (no contacts), arms at some angle and rate: MuJoCo's passive hinge torque must
    # be F_gas(s) L' + orifice, with L(theta) MuJoCo's own tendon length; and a small angle
    # change without re-running the gear update must move it along the law's tangent.
    v = Vehicle()
    m, d = v.model, v.data
    # MuJoCo's addresses by name (the MJCF's arm joints and strut tendons)
    arms = ("arm_left", "arm_right", "arm_tail")
    arm_qpos = [int(m.joint(j).qposadr[0]) for j in arms]
    arm_dof = [int(m.joint(j).dofadr[0]) for j in arms]
    strut_id = [m.tendon(f"strut_{w}").id for w in ("left", "right", "tail")]
    scratch = mujoco.MjData(m)
    d.qpos[2] += 5.0
    angles = (-0.05, 0.04, -0.02)
    rates = (0.8, -0.6, 1.1)
    for k in range(3):
        d.qpos[arm_qpos[k]] = angles[k]
        d.qvel[arm_dof[k]] = rates[k]
    v.refresh()

    def length(k, theta):
        scratch.qpos[:] = d.qpos
        scratch.qpos[arm_qpos[k]] = theta
        mujoco.mj_fwdPosition(m, scratch)
        return float(scratch.ten_length[strut_id[k]])

    for k, strut in enumerate(_struts(v)):
        theta, rate = angles[k], rates[k]
        h = 1e-6
        lever = (length(k, theta + h) - length(k, theta - h)) / (2 * h)
        stroke = v.gear.strut_extended_length[k] - length(k, theta)
        stroke_rate = -lever * rate
        c = strut.orifice_compression if stroke_rate > 0 else strut.orifice_rebound
        bearing = m.dof_damping[arm_dof[k]]
        expected = (_gas_force(stroke, strut) * lever
                    - c * abs(lever) ** 3 * rate * abs(rate) - bearing * rate)
        assert d.qfrc_passive[arm_dof[k]] == pytest.approx(expected, rel=1e-6), k
    # Tangent: move each arm by 5 mrad and recompute only MuJoCo's passive forces.
    d.qvel[:] = 0.0
    for k in range(3):
        d.qpos[arm_qpos[k]] = angles[k] + 0.005
    mujoco.mj_forward(m, d)
    for k, strut in enumerate(_struts(v)):
        theta = angles[k] + 0.005
        lever = (length(k, theta + 1e-6) - length(k, theta - 1e-6)) / 2e-6
        exact = _gas_force(v.gear.strut_extended_length[k] - length(k, theta), strut) * lever
        assert d.qfrc_passive[arm_dof[k]] == pytest.approx(exact, rel=2e-3), k


def test_parked_keyframe_is_static():
    v = Vehicle()
    start = v.data.qpos.copy()
    for _ in range(int(2.0 / v.timestep)):
        v.step()
    moved = np.abs(v.data.qpos[:3] - start[:3]).max()
    assert moved < 1e-3
    assert np.abs(v.data.qvel[:6]).max() < 1e-3


def test_tyre_stiffness_is_independent_of_gross_weight():
    # The calibrated stiffness must hold at other weights (body_invweight0 is not recomputed).
    for weight_lb in (15000, 21000, 23000):
        v = Vehicle(gross_mass=weight_lb * units.LB)
        for _ in range(int(3.0 / v.timestep)):
            v.step()
        loads = v.tire_loads()
        deflections = -v.wheel_heights()
        np.testing.assert_allclose(loads / deflections, v.gear.tire_stiffness, rtol=0.02)
        assert loads.sum() == pytest.approx(v.weight, rel=0.005)


# --------------------------------------------------------------------------- drop tests
def drop_test(sink_rate, lift_fraction, duration=8.0, **vehicle_args):
    """Drop in the all-wheels-touching attitude at ``sink_rate`` [m/s] with rotor lift
    ``lift_fraction`` x W at the CG during the impact (14 CFR 29.473(a)). The peaks are those
    of the impact, up to the deepest point (the CG's sink speed back to zero). From there the
    lift is taken off over 1 s (collective down), so the aircraft settles on its gear at
    full weight. Returns the peaks and the settling time. RK4 unless told: the strut transient
    needs it at 4 ms (benchmarks/timestep_study.py: Euler is 4 % off on the tail stroke)."""
    vehicle_args.setdefault("integrator", "RK4")
    v = Vehicle(**vehicle_args)
    static = v.tire_loads()
    lift0 = lift_fraction * v.weight
    v.set_drop(sink_rate, lift=lift0)
    deepest = None
    settled_after = 0.0
    lowest = np.full(3, np.inf)
    peak_load = np.zeros(3)
    peak_stroke = np.zeros(3)
    peak_gear_load = 0.0
    peak_strut_force = np.zeros(3)
    for _ in range(int(duration / v.timestep)):
        lift = lift0 if deepest is None else lift0 * max(0.0, 1.0 - (v.time - deepest))
        v.apply_world_force_at_cg((0.0, 0.0, lift))
        v.step()
        q = v.data.qvel
        if deepest is None:
            loads = v.tire_loads()
            lowest = np.minimum(lowest, v.wheel_heights())
            peak_load = np.maximum(peak_load, loads)
            peak_stroke = np.maximum(peak_stroke, v.strut_strokes())
            peak_gear_load = max(peak_gear_load, loads.sum())
            peak_strut_force = np.maximum(peak_strut_force, v.strut_forces())
            if q[2] >= 0.0 and loads.sum() > 0.0:
                deepest = v.time
        if max(abs(q[2]), abs(q[3]), abs(q[4]), abs(q[5])) > 1e-3:
            settled_after = v.time
    return {
        "vehicle": v,
        "static_load": static,
        "peak_load": peak_load,
        "load_ratio": peak_load / static,
        "gear_load_factor": peak_gear_load / v.weight,
        "peak_strut_force": peak_strut_force,
        "stroke_fraction": peak_stroke / v.gear.strut_full_stroke,
        "deflection_fraction": -lowest / v.gear.tire_radius,
        "settled_after": settled_after,
        "final_loads": v.tire_loads(),
    }


DROPS = {
    "limit_6fps": (6 * FT, 2 / 3),        # 14 CFR 29.725 with the 29.473(a) rotor lift
    "reserve_10fps": (10 * FT, 1.0),      # 29.727: lift up to 1.5 x 2/3 W
    "10fps_lift_2_3": (10 * FT, 2 / 3),   # harsher than 29.727 asks
    "6fps_no_lift": (6 * FT, 0.0),        # full weight: reported, not a certification case
}


@pytest.fixture(scope="module")
def drops():
    results = {name: drop_test(*args) for name, args in DROPS.items()}
    for name, r in results.items():
        print(f"\n{name}: peak tyre load / static {np.round(r['load_ratio'], 2)}, "
              f"gear load factor {r['gear_load_factor']:.2f}, strut force "
              f"{np.round(r['peak_strut_force'] / 1e3, 1)} kN, stroke "
              f"{np.round(r['stroke_fraction'], 2)}, tyre deflection / radius "
              f"{np.round(r['deflection_fraction'], 2)}, settled after {r['settled_after']:.2f} s")
    return results


def _section_height_fraction(v):
    # [DOSSIER s6]: the main tyre deflects ~32 % of its section height at the static load;
    # taken for the tail tyre too. Section height = static deflection / 0.32, per radius.
    static_deflection = v.tire_loads() / v.gear.tire_stiffness
    return static_deflection / 0.32 / v.gear.tire_radius


def test_limit_drop_6fps_stays_within_the_normal_gear_limits(drops):
    r = drops["limit_6fps"]
    assert np.all(r["deflection_fraction"] < 0.40), r["deflection_fraction"]
    assert np.all(r["stroke_fraction"] < 0.90), r["stroke_fraction"]
    assert np.all(r["load_ratio"] > 1.1)  # an impact happened


@pytest.mark.parametrize("name", ["reserve_10fps", "10fps_lift_2_3"])
def test_10fps_drops_do_not_bottom_struts_or_tyres(drops, name):
    r = drops[name]
    assert np.all(r["stroke_fraction"] < 0.95), r["stroke_fraction"]
    parked = Vehicle()
    assert np.all(r["deflection_fraction"] < _section_height_fraction(parked)), r["deflection_fraction"]


@pytest.mark.parametrize("name", list(DROPS))
def test_aircraft_settles_after_the_drop(drops, name):
    r = drops[name]
    assert r["settled_after"] < 6.0
    np.testing.assert_allclose(r["final_loads"], r["static_load"], rtol=0.01)


def test_orifice_linearised_at_the_drop_speed_is_the_dossiers_damping():
    # [DOSSIER s11 gap 8]: orifice damping ~50 kN s/m linearised per main strut. The tangent
    # of c s|s| at the peak strut speed of the 10-ft/s reserve drop is 2 c s_max.
    v = Vehicle()
    lift = v.weight
    v.set_drop(10 * FT, lift=lift)
    fastest = 0.0
    for _ in range(int(0.5 / v.timestep)):
        v.apply_world_force_at_cg((0.0, 0.0, lift))
        v.step()
        fastest = max(fastest, v.strut_rates()[0])
    strut = v.gear_data.struts["main"]
    assert 2 * strut.orifice_compression * fastest == pytest.approx(50e3, rel=0.20)


@pytest.fixture(scope="module")
def drop_result():
    return sim.run(_scenario("drop", "stop.max_time_s=8"))


def test_drop_scenario_settles(drop_result):
    s = drop_result.summary
    h = drop_result.history
    assert s["outcome"] == "success", s["reason"]
    v = Vehicle()
    static = v.tire_loads()
    for k, w in enumerate(WHEELS):
        peak = s[f"peak_tire_load_{w}"]
        assert math.isfinite(peak) and peak > 1.2 * static[k], w  # an impact happened
    assert s["settle_time"] is not None and s["settle_time"] < 6.0
    late = h["time"] > 6.0
    assert np.abs(h["climb_rate"][late]).max() < 1e-3
    for k, w in enumerate(WHEELS):
        assert h[f"wheel_height_{w}"][-1] == pytest.approx(-static[k] / v.gear.tire_stiffness[k], abs=0.002)
        assert h[f"wheel_height_{w}"].min() > -_section_height_fraction(v)[k] * v.gear.tire_radius[k]


# --------------------------------------------------------------------------- brakes
def _closed_form_deceleration(v, command, mu):
    """Braked deceleration [m/s^2] of the aircraft alone, from statics (written here):
    main-wheel brake force per wheel min(b T_max / rho, eta mu N_i), rolling friction on every
    tyre, and the load transfer to the mains from the braking force at the runway and the CG
    height: N_mains = W f_main + m a h / l."""
    m = v.gross_mass
    w = v.weight
    cg = v.system_cg_world()
    wheels = v.wheel_centres_world()
    x_main = 0.5 * (wheels[0, 0] + wheels[1, 0])
    base = x_main - wheels[2, 0]
    f_main = (cg[0] - wheels[2, 0]) / base
    height = cg[2]
    b = v.gear_data.brakes
    mu_roll = v.gear_data.runway.rolling_friction
    a = 0.0
    for _ in range(50):
        n_main = 0.5 * (w * f_main + m * a * height / base)
        rho = v.gear.tire_radius[0] - 0.5 * n_main / v.gear.tire_stiffness[0]
        per_wheel = min(command * b.max_torque / rho, b.antiskid_efficiency * mu * n_main)
        a = (2 * per_wheel + mu_roll * w) / m
    return a


def braked_stop(speed, command=1.0, runway_friction=None, after=3.0, **vehicle_args):
    """Settle, roll at ``speed`` [m/s], brake with ``command`` until stopped and ``after`` [s]
    more. Returns the stopping time [s] and distance [m] (to the ground speed falling below
    1 mm/s), the positions after the stop, and the largest speed at the end."""
    v = Vehicle(runway_friction=runway_friction, **vehicle_args)
    for _ in range(int(1.0 / v.timestep)):
        v.step()
    v.set_ground_speed(speed)
    v.brake_command[:] = command
    x0, t0 = float(v.data.qpos[0]), v.time
    stopped = None
    track = []
    for _ in range(int((30.0 + after) / v.timestep)):
        v.step()
        if stopped is None and v.data.qvel[0] < 1e-3:
            stopped = (v.time - t0, float(v.data.qpos[0]) - x0)
        if stopped is not None:
            track.append((v.time - t0 - stopped[0], float(v.data.qpos[0]) - x0))
            if track[-1][0] > after:
                break
    track = np.array(track)
    return {
        "vehicle": v,
        "time": stopped[0],
        "distance": stopped[1],
        "track": track,
        "speed_after": float(np.abs(v.data.qvel[:6]).max()),
    }


@pytest.mark.parametrize("surface", ["dry", "wet"])
def test_braked_stop_matches_the_closed_form(surface):
    data = gear_data.load_gear_data()
    mu = data.runway.friction_dry if surface == "dry" else data.runway.friction_wet
    speed = 40 * units.KT
    r = braked_stop(speed, runway_friction=mu)
    a = _closed_form_deceleration(r["vehicle"], 1.0, mu)
    print(f"\n{surface} (mu {mu}): stop in {r['distance']:.1f} m / {r['time']:.2f} s; closed form "
          f"{speed ** 2 / (2 * a):.1f} m / {speed / a:.2f} s")
    assert r["distance"] == pytest.approx(speed ** 2 / (2 * a), rel=0.10)
    assert r["time"] == pytest.approx(speed / a, rel=0.10)
    # Anti-skid limited: the brakes could give more (T_max / rho > eta mu N).
    assert data.brakes.max_torque / 0.265 > data.brakes.antiskid_efficiency * mu * 38.1e3


def test_wet_stop_is_longer_than_dry():
    data = gear_data.load_gear_data()
    dry = braked_stop(40 * units.KT, runway_friction=data.runway.friction_dry)
    wet = braked_stop(40 * units.KT, runway_friction=data.runway.friction_wet)
    assert wet["distance"] > 1.3 * dry["distance"]


def test_partial_brakes_are_torque_limited_and_match_the_closed_form():
    command = 0.3
    speed = 30 * units.KT
    r = braked_stop(speed, command=command)
    v = r["vehicle"]
    a = _closed_form_deceleration(v, command, v.runway_friction)
    assert r["distance"] == pytest.approx(speed ** 2 / (2 * a), rel=0.10)
    # In this regime the torque, not the anti-skid, sets the force.
    b = v.gear_data.brakes
    assert command * b.max_torque / 0.265 < b.antiskid_efficiency * v.runway_friction * 38.1e3


def test_braked_aircraft_comes_to_rest_and_stays():
    # The stop releases the braking pitch-down and the tyres' fore-and-aft deflection: the
    # aircraft springs back a few centimetres and rocks on its gear, then rests: 5 s after the
    # stop every speed is below 1 mm/s, and it does not creep (< 1 mm over the last 2 s).
    r = braked_stop(40 * units.KT, after=5.0)
    t, x = r["track"][:, 0], r["track"][:, 1]
    assert r["speed_after"] < 1e-3
    assert np.abs(x - r["distance"]).max() < 0.15
    assert abs(x[-1] - np.interp(3.0, t, x)) < 1e-3


def test_brakes_hold_the_aircraft_on_a_10_deg_slope():
    # 14 CFR 29.735(c)(2): hold the rotorcraft parked on a 10-degree slope, dry pavement.
    slope = math.radians(10.0)
    held = Vehicle()
    held.brake_command[:] = 1.0
    free = Vehicle()
    for v in (held, free):
        v.model.opt.gravity[:] = (-G * math.sin(slope), 0.0, -G * math.cos(slope))
        x0 = float(v.data.qpos[0])
        for _ in range(int(10.0 / v.timestep)):
            v.step()
        v.moved = abs(float(v.data.qpos[0]) - x0)
    assert held.moved < 0.05
    assert np.abs(held.data.qvel[:6]).max() < 1e-3
    assert free.moved > 1.0


def test_brakes_do_nothing_in_the_air():
    v = Vehicle()
    v.set_drop(3.0, clearance=0.5)
    v.brake_command[:] = 1.0
    for _ in range(10):
        v.step()
    arms = [v.model.body(a).id for a in ("arm_left", "arm_right")]
    assert np.all(v.data.xfrc_applied[arms] == 0.0)


def test_runway_friction_sets_the_tyres_and_rejects_bad_values():
    wet = gear_data.load_gear_data().runway.friction_wet
    v = Vehicle(runway_friction=wet)
    for w in WHEELS:
        assert v.model.geom_friction[v.model.geom(f"tire_{w}").id, 0] == wet
    assert v.runway_friction == wet
    assert Vehicle().runway_friction == gear_data.load_gear_data().runway.friction_dry
    with pytest.raises(ValueError, match=r"runway_friction = 2\.5: allowed 0\.05 to 1\.5"):
        Vehicle(runway_friction=2.5)


# --------------------------------------------------------------------------- towed
@pytest.fixture(scope="module")
def tow_result():
    return sim.run(_scenario("towed"))


def test_tow_drag_equals_rolling_friction_times_load(tow_result):
    s = tow_result.summary
    assert s["outcome"] == "success", s["reason"]
    assert s["distance"] >= 500.0 - 1.0
    weight = Vehicle().weight
    mu = Vehicle().gear.rolling_friction
    assert s["mean_tow_force"] == pytest.approx(mu * weight, rel=0.10)
    assert s["mean_tow_force"] == pytest.approx(s["rolling_drag_predicted"], rel=0.10)


def test_tow_tracks_the_centreline(tow_result):
    s = tow_result.summary
    assert s["max_lateral_drift"] < 0.1
    assert s["max_heading_deviation"] < math.radians(0.5)
    assert s["final_ground_speed"] == pytest.approx(10 * units.KT, rel=0.02)


# --------------------------------------------------------------------------- data file
def _bad_file(tmp_path, edit):
    raw = yaml.safe_load(gear_data.default_gear_path().read_text())
    edit(raw)
    path = tmp_path / "gear.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


@pytest.mark.parametrize("edit, message", [
    (lambda r: r["strut_main"].pop("polytropic_exponent"),
     r"gear\.yaml: strut_main\.polytropic_exponent: missing"),
    (lambda r: r["strut_tail"].update(piston_area_mm2=dict(r["strut_tail"]["piston_area_m2"])),
     r"gear\.yaml: strut_tail\.piston_area_mm2: unknown key; did you mean 'piston_area_m2'\?"),
    (lambda r: r["brakes"]["max_torque_n_m"].update(value=-5),
     r"gear\.yaml: brakes\.max_torque_n_m = -5: allowed a number from 0 to"),
    (lambda r: r["runway"]["friction_dry"].update(value="high"),
     r"gear\.yaml: runway\.friction_dry = 'high': allowed a number"),
    (lambda r: r["strut_main"]["seal_friction_n"].pop("why"),
     r"gear\.yaml: strut_main\.seal_friction_n: an estimate \(grade E\) must say"),
    (lambda r: r.pop("brakes"), r"gear\.yaml: brakes: missing section"),
])
def test_bad_gear_file_names_file_key_and_value(tmp_path, edit, message):
    path = _bad_file(tmp_path, edit)
    with pytest.raises(gear_data.GearDataError, match=message):
        gear_data.load_gear_data(path)


def test_gas_volume_must_exceed_the_swept_volume(tmp_path):
    path = _bad_file(tmp_path, lambda r: r["strut_main"]["gas_volume_extended_m3"].update(value=1e-3))
    with pytest.raises(gear_data.GearDataError, match=r"strut_main\.gas_volume_extended_m3 = 0\.001: allowed above"):
        Vehicle(gear_file=path)


# --------------------------------------------------------------------------- compiled vs Python
def test_compiled_gear_kernel_matches_the_python_reference():
    # The numba kernels against their plain-Python twins (MJROLL_NO_JIT=1) on a 6-ft/s drop
    # with the brakes on after touchdown.
    script = textwrap.dedent("""
        import json
        import numpy as np
        from mjroll.vehicle import Vehicle
        v = Vehicle()
        v.set_drop(1.83, lift=2.0 / 3.0 * v.weight)
        for i in range(300):
            v.apply_world_force_at_cg((0.0, 0.0, 2.0 / 3.0 * v.weight))
            v.brake_command[:] = 1.0 if i > 100 else 0.0
            v.step()
        print(json.dumps({"qpos": v.data.qpos.tolist(), "peak": v.peak_tire_loads.tolist(),
                          "stroke": v.peak_strut_strokes.tolist()}))
    """)
    root = Path(__file__).resolve().parents[2]
    out = {}
    for flag in ("", "1"):
        env = dict(os.environ, MJROLL_NO_JIT=flag) if flag else {
            k: val for k, val in os.environ.items() if k != "MJROLL_NO_JIT"}
        run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                             env=env, cwd=root, check=True)
        out[flag] = json.loads(run.stdout.strip().splitlines()[-1])
    for key in ("qpos", "peak", "stroke"):
        np.testing.assert_allclose(out[""][key], out["1"][key], rtol=1e-9, atol=1e-12)
