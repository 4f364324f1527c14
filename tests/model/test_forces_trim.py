"""The whole force model (forces.py), its data file, the trim and the derived speeds.

The performance targets are the paper's ([PAPER] = shared/reference/roll_on_takeoff_paper.md,
section V, 21,000 lb, sea level ISA): TOSS 61 KTAS at P_OEI = 61 %; hover OGE is not possible
on 100 % (the reason for a roll-on takeoff, section I); the all-engines climb at 45 KTAS on
100 % is 1200 ft/min (Fig. 5h); V_MIN is about 56 KTAS (section V: 'a liftoff airspeed higher
than 53 kt ... would mean that the helicopter's airspeed will be higher than V_MIN' after the
2-3 kt overshoot).
"""

import math
import textwrap

import numpy as np
import pytest

from mjroll import aero, aircraft_data, forces, rotor, units
from mjroll.config import load_scenario_text
from mjroll.forces import ForceModel
from mjroll.aircraft_data import AircraftDataError, load_aircraft_data
from mjroll.sim import run
from mjroll.trim import Trimmer
from mjroll.vehicle import Vehicle

KT, FPM, FT, DEG, LB = units.KT, units.FPM, units.FT, units.DEG, units.LB


@pytest.fixture(scope="module")
def vehicle():
    return Vehicle()


@pytest.fixture(scope="module")
def trimmer(vehicle):
    return Trimmer(21000 * LB, 0.0, vehicle=vehicle)


@pytest.fixture(scope="module")
def speeds(trimmer):
    return trimmer.derived_speeds()


# ------------------------------------------------------------------------ the data file
def test_every_parameter_has_a_source_and_grade():
    data = load_aircraft_data()
    assert len(data.provenance) > 80
    for key, entry in data.provenance.items():
        assert entry["grade"] in "ABCE" and entry["source"], key
        if entry["grade"] == "E":
            assert entry.get("why") or entry.get("calibrated_to"), key
    # the power-curve calibration (tools/calibrate_power.py) says what it fitted and from what
    for key in ("main_rotor.induced_power_factor", "main_rotor.induced_power_factor_mu",
                "main_rotor.delta0", "fuselage.flat_plate_area_ft2", "download.drag_coefficient"):
        cal = data.provenance[key]["calibrated_to"]
        assert "calibrate_power.py" in cal and "TOSS" in cal and "before calibration" in cal, key
    assert data.main_rotor.ground_effect_model == "cheeseman_bennett_1955"


def test_shaft_tilt_in_the_data_file_matches_the_mjcf(vehicle):
    data = load_aircraft_data()
    tilt = data.provenance["main_rotor.shaft_tilt_forward_rad"]["value"]
    shaft = vehicle.force_geometry()["main_shaft"]
    # z_shaft in body axes is the third row of body->shaft; forward tilt = atan(x / z)
    assert math.atan2(shaft[2, 0], shaft[2, 2]) == pytest.approx(tilt, abs=1e-4)


@pytest.mark.parametrize("edit, needle", [
    (("radius_m: {value: 7.315", "radius_mm: {value: 7.315"), "main_rotor.radius_mm is not a known parameter"),
    (("radius_m: {value: 7.315, grade: C", "radius_m: {value: 7.315, grade: Q"), "grade 'Q'"),
    (("chord_m: {value: 0.533", "chord_m: {value: fat"), "value 'fat'"),
    (("configuration: {value: \"pusher\"", "configuration: {value: \"sideways\""), "allowed: pusher, tractor"),
    (("ground_effect_model: {value: \"cheeseman_bennett_1955\"", "ground_effect_model: {value: \"cerbe_1988\""),
     "main_rotor.ground_effect_model: value 'cerbe_1988'; allowed: cheeseman_bennett_1955, hayden_1976, none"),
])
def test_bad_data_file_names_file_key_and_value(tmp_path, edit, needle):
    src = aircraft_data.default_aircraft_path().read_text()
    assert edit[0] in src
    path = tmp_path / "bad.yaml"
    path.write_text(src.replace(edit[0], edit[1], 1))
    with pytest.raises(AircraftDataError) as err:
        load_aircraft_data(path)
    msg = str(err.value)
    assert str(path) in msg and needle in msg, msg
    assert "\n" not in msg


def test_ground_effect_model_in_the_data_file_reaches_the_kernel(tmp_path):
    src = aircraft_data.default_aircraft_path().read_text()
    path = tmp_path / "hayden.yaml"
    path.write_text(src.replace('ground_effect_model: {value: "cheeseman_bennett_1955"',
                                'ground_effect_model: {value: "hayden_1976"', 1))
    for data, number in ((load_aircraft_data(), rotor.GE_CHEESEMAN_BENNETT),
                         (load_aircraft_data(path), rotor.GE_HAYDEN)):
        assert data.main_rotor.to_array()[rotor.P_GE_MODEL] == number


# ------------------------------------------------------------------------ the kernel
def _model(vehicle, **changes):
    data = load_aircraft_data()
    if changes:
        import dataclasses
        data = dataclasses.replace(data, **changes)
    return ForceModel(data, vehicle.force_geometry())


def test_kernel_assembles_main_rotor_and_fuselage_like_an_independent_sum(vehicle):
    """Switch off everything but the main rotor and the fuselage, then rebuild their wrench
    about the CG with numpy from the separate models: frames and lever arms must agree."""
    import dataclasses

    data = load_aircraft_data()
    # no lifting surfaces at all (a vehicle may have none)
    m = _model(vehicle, download=dataclasses.replace(data.download, area=0.0), surfaces={})
    st = m.state
    st[forces.ST_OMEGA_TAIL] = 0.0
    rng = np.random.default_rng(3)
    geo = vehicle.force_geometry()
    for _ in range(5):
        v_rel = rng.normal([-30.0, 0.0, 0.0], [10.0, 3.0, 3.0])
        # no pitch rate: the stopped tail rotor's shaft is the body y axis, and the rotor
        # kernel folds the hub rate about its shaft into the rotor speed
        rates = rng.normal(0.0, 0.2, 3) * np.array([1.0, 0.0, 1.0])
        st[forces.ST_U:forces.ST_W + 1] = v_rel
        st[forces.ST_P:forces.ST_R + 1] = rates
        st[forces.ST_Z] = 5.0
        st[forces.ST_R20:forces.ST_R22 + 1] = (0.0, 0.0, 1.0)
        ctl = rng.normal([0.2, 0.03, 0.0, 0.1], 0.03)
        m.controls[:] = ctl
        m.reset_inflow()
        out = m.evaluate().copy()
        S = geo["main_shaft"]
        hub = geo["main_hub"]
        v_hub = v_rel + np.cross(rates, hub)
        u, v, w = S @ v_hub
        p, q, r = S @ rates
        res = rotor.rotor_loads(data.main_rotor, u, v, w, p, q, r,
                                theta0=ctl[0] - 0.75 * data.main_rotor.twist,
                                cyclic_a1=ctl[2], cyclic_b1=ctl[1], rho=forces.RHO0,
                                hub_height=5.0 + hub[2])
        f_rot = S.T @ np.array([res.fx, res.fy, res.fz])
        m_rot = S.T @ np.array([res.mx, res.my, res.mz])
        f_fus, m_fus, _ = aero.fuselage_wrench(-v_rel, forces.RHO0, data.fuselage)
        force = f_rot + f_fus
        moment = np.cross(hub, f_rot) + m_rot + m_fus
        np.testing.assert_allclose(out[0:3], force, rtol=1e-9, atol=1e-6)
        np.testing.assert_allclose(out[3:6], moment, rtol=1e-9, atol=1e-5)
        assert out[forces.OUT_MAIN_POWER] == pytest.approx(res.power, rel=1e-12)


def test_jitted_kernel_matches_plain_python(vehicle):
    if not hasattr(forces.vehicle_wrench, "py_func"):
        pytest.skip("numba not active")
    m = _model(vehicle)
    m.state[forces.ST_U:forces.ST_W + 1] = (-25.0, 1.0, -2.0)
    m.state[forces.ST_Z] = 3.0
    m.controls[:] = (0.2, 0.02, -0.01, 0.15)
    jit_out = m.evaluate().copy()
    m.reset_inflow()
    forces.vehicle_wrench.py_func(*m._args)
    np.testing.assert_allclose(m.out, jit_out, rtol=1e-10, atol=1e-8)


def test_stopped_rotors_in_still_air_give_no_force(vehicle):
    m = _model(vehicle)
    m.state[forces.ST_OMEGA_MAIN] = 0.0
    m.state[forces.ST_OMEGA_TAIL] = 0.0
    m.state[forces.ST_Z] = 2.0
    m.controls[:] = (0.2, 0.0, 0.0, 0.1)
    assert np.all(m.evaluate()[:6] == 0.0)


# ------------------------------------------------------------------------ trim
def test_trims_converge_with_plausible_attitudes(trimmer):
    for v_kt in (0, 20, 45, 61, 100):
        res = trimmer.trim(v_kt * KT)
        assert res.trimmed, (v_kt, res.residual)
        # dossier gap 4: hover and low-speed attitude near level (-3 ... +5 deg)
        assert -3.0 < res.pitch / DEG < 5.0, (v_kt, res.pitch / DEG)
        assert abs(res.roll / DEG) < 4.0
        assert 0.0 < res.collective / DEG < 20.0


def test_ground_effect_lowers_the_hover_torque(trimmer):
    torques = [trimmer.trim(0.0, 0.0, h * FT).torque_pct for h in (1, 5, 20, 60)]
    oge = trimmer.trim(0.0).torque_pct
    assert all(a < b for a, b in zip(torques, torques[1:] + [oge + 1e-9])), torques
    assert oge - torques[0] > 5.0


def test_paper_performance_targets(trimmer, speeds):
    """[PAPER] V at 21,000 lb SL ISA (see the module docstring for each figure's place)."""
    assert speeds["oei_torque_pct"] == pytest.approx(61.0)
    assert speeds["toss"] / KT == pytest.approx(61.0, abs=2.0)
    assert speeds["v_min"] / KT == pytest.approx(56.0, abs=3.0)
    assert trimmer.trim(0.0).torque_pct > 100.0
    climb = trimmer.climb_rate_at_torque(45.0 * KT, 100.0)
    assert climb / FPM == pytest.approx(1200.0, abs=200.0)
    assert speeds["v_min"] < speeds["toss"] < speeds["v_y"]


# Tolerances fixed before the calibration was run (tools/calibrate_power.py): the dossier's
# figures are estimates (grade E), so each band is wider than the dossier's own range.
HOVER_OGE_SHP = {21000: (3000.0, 150.0), 19000: (2650.0, 150.0)}  # [DOSSIER] s11 check 1
V_Y_KT = (70.0, 7.0)  # [DOSSIER] s8 "65-75 KTAS", s11 gap 10 "~70 KTAS"


@pytest.mark.parametrize("weight_lb", sorted(HOVER_OGE_SHP))
def test_hover_oge_power_matches_the_dossier_estimate(vehicle, weight_lb):
    """[DOSSIER] s11 check 1: hover OGE at SL ISA needs ~2950-3050 shp at 21,000 lb and
    ~2600-2700 shp at 19,000 lb (total, with tail rotor, losses and accessories)."""
    target, tol = HOVER_OGE_SHP[weight_lb]
    res = Trimmer(weight_lb * LB, 0.0, vehicle=vehicle).trim(0.0)
    assert res.trimmed
    assert res.power_required / units.HP == pytest.approx(target, abs=tol)


@pytest.mark.xfail(strict=True, reason=(
    "not reached: V_Y 80.8 KTAS (minimum-power speed 77.8) after the joint calibration, with "
    "f_e 39.5 ft^2 near its 40 ft^2 bound; the dossier's own momentum formula (s9.1: kappa "
    "1.15, Cd0 0.009, f_e 35 ft^2) gives a minimum-power speed of 83 KTAS, and 70 KTAS would "
    "need f_e ~70 ft^2"))
def test_best_climb_speed_matches_the_dossier_estimate(speeds):
    """[DOSSIER] s8 / s11 gap 10: V_Y (minimum-power speed) ~70 KTAS at 21,000 lb."""
    assert speeds["v_y"] / KT == pytest.approx(V_Y_KT[0], abs=V_Y_KT[1])


def test_power_curve_has_the_bucket_shape(speeds):
    curve = speeds["power_curve"]
    assert all(r.trimmed for r in curve)
    torque = np.array([r.torque_pct for r in curve])
    i_min = int(np.argmin(torque))
    assert 0 < i_min < len(torque) - 1
    # from 10 kt on: between hover and 10 kt the TM-84281 wake factor k(chi) rises with the
    # skew (dk/dchi = 0.671 at chi = 0), so the download and the torque grow by ~0.1 %
    assert abs(torque[1] - torque[0]) < 0.5
    assert np.all(np.diff(torque[2: i_min + 1]) < 0) and np.all(np.diff(torque[i_min:]) > 0)


# ------------------------------------------------------------------------ trim vs simulation
TRIM_RUN = textwrap.dedent("""\
    name: trim_hold
    vehicle: {gross_weight_lb: 21000}
    initial: {airspeed_kt: 61, wheel_height_ft: HEIGHT}
    procedure: {kind: fixed_controls}
    stop: {max_time_s: 5}
    outputs: {history_rate_hz: 50}
    simulation: {timestep_s: DT}
""")


def _trim_run(height_ft=500, dt=0.004, airspeed_kt=61):
    text = (TRIM_RUN.replace("HEIGHT", str(height_ft)).replace("DT", str(dt))
            .replace("airspeed_kt: 61", f"airspeed_kt: {airspeed_kt}"))
    return run(load_scenario_text(text))


def test_simulation_holds_the_61_kt_trim_for_5_s():
    result = _trim_run()
    h = result.history
    assert result.outcome == "success"
    assert np.max(np.abs(h["tas"] - 61 * KT)) < 1.0 * KT
    for name in ("pitch", "roll", "yaw"):
        assert np.max(np.abs(h[name] - h[name][0])) < 0.5 * DEG, name
    assert abs(result.summary["trim_pitch"] - h["pitch"][0]) < 1e-9


def test_ground_effect_thrust_does_not_depend_on_the_time_step():
    """In ground effect (hover trim with the wheels 5 ft up, K_G < 1) at fixed controls the
    thrust history at dt and dt/4 agrees within 0.5 %: K_G acts on the converged inflow, not
    on a lagged state."""
    coarse = _trim_run(5, 0.004, airspeed_kt=0).history
    fine = _trim_run(5, 0.001, airspeed_kt=0).history
    assert np.nanmax(coarse["ground_effect_factor"]) < 0.97
    t = coarse["time"][1:]
    thrust_fine = np.interp(t, fine["time"], fine["main_rotor_thrust"])
    rel = np.abs(coarse["main_rotor_thrust"][1:] / thrust_fine - 1.0)
    assert np.max(rel) < 0.005


def test_trim_diagnostics_are_the_force_models_outputs_by_name(trimmer):
    """``TrimResult.diagnostics`` (issue 18: ``power`` 45 kW beside ``main_power`` 1.1 MW,
    ``size`` -358: the rotor kernel's own OUT_* indices leaked into the names) against
    independent quantities of the 61-kt level trim: the powers the result reports, the
    vertical balance of thrust, download and weight in level flight, and the airspeed."""
    res = trimmer.trim(61.0 * KT)
    assert res.trimmed
    d = res.diagnostics
    # names are the declared outputs only: nothing from the rotor kernel's layout
    for leaked in ("power", "size", "t", "fx", "lambda_i", "vi", "kg", "a1"):
        assert leaked not in d, leaked
    assert d["main_power"] == res.main_rotor_power
    assert d["tail_power"] == res.tail_rotor_power
    # total power: the rotors' shaft powers through the transmission, plus the accessories
    eng = trimmer.data.engine
    assert res.power_required == pytest.approx(
        (d["main_power"] + d["tail_power"]) / eng.transmission_efficiency
        + eng.accessory_power, rel=1e-12)
    assert d["airspeed"] == pytest.approx(61.0 * KT, rel=1e-9)
    # level trim: the total force balances the weight, so it is the weight, upward in the
    # world, and the thrust is close to the weight plus the download (within the drag and the
    # shaft and flapping tilts, a few per cent)
    assert np.linalg.norm(d["force"]) == pytest.approx(trimmer.weight, rel=1e-6)
    assert d["main_thrust"] == pytest.approx(trimmer.weight + d["download"], rel=0.05)
    assert 0.0 < d["main_kg"] <= 1.0 and 0.0 < d["main_vi"] < 20.0
    assert abs(d["main_a1"]) < np.radians(10.0) and abs(d["main_b1"]) < np.radians(10.0)
    assert d["hub_height"] > 1e3      # out of ground effect (OGE_HEIGHT)
