"""Lifting surfaces are optional data: removing one removes exactly its force.

At the AH-64A's 61-kt level trim (out of ground effect), the force model without the stub wing
differs from the full one by the wing's lift and drag alone, written here in closed form from
the data file's wing entry: Helmbold's lift slope ``a = a_0 / (sqrt(1 + tau^2) + tau)``,
``tau = a_0 / (pi e AR)``, ``C_L = a (alpha - alpha_0)`` (attached flow, checked), ``C_D = C_D0
+ C_L^2 / (pi e AR)``, lift normal to the relative wind in the x-z plane and drag along it, at
the wing's site; the moment about the CG is ``r x F`` (no section moment while attached). The
rotors, fuselage, download and tail surfaces are the same arrays in both models, so nothing
else may change.
"""

import dataclasses
import math

import numpy as np
import pytest

from mjroll import forces
from mjroll.forces import ForceModel
from mjroll.aircraft_data import AircraftDataError, load_aircraft_data
from mjroll.trim import Trimmer
from mjroll.units import KT, LB
from mjroll.vehicle import Vehicle


@pytest.fixture(scope="module")
def vehicle():
    return Vehicle()


@pytest.fixture(scope="module")
def trimmed(vehicle):
    """The full model at the 61-kt level trim (21,000 lb, sea level, OGE)."""
    trimmer = Trimmer(21000 * LB, 0.0, vehicle=vehicle)
    res = trimmer.trim(61.0 * KT)
    assert res.trimmed
    return trimmer.model


def _wing_closed_form(data, r, v_rel, rates, rho):
    """Force and moment about the CG [N, N m] of the data's wing, attached flow, free air."""
    w = data.surfaces["wing"].params
    v_point = v_rel + np.cross(rates, r)
    wx, wz = -v_point[0], -v_point[2]            # relative wind in the section plane (x-z)
    speed = math.hypot(wx, wz)
    alpha = math.atan2(wz, -wx) + w.incidence
    aspect = w.span ** 2 / w.area
    tau = w.section_lift_slope / (math.pi * w.span_efficiency * aspect)
    slope = w.section_lift_slope / (math.sqrt(1.0 + tau * tau) + tau)
    # the linear part of the lift curve: below the stall angle less the round-off width
    assert (w.stall_angle_negative + w.stall_rounding < alpha
            < w.stall_angle_positive - w.stall_rounding)
    cl = slope * (alpha - w.zero_lift_angle)
    cd = w.cd0 + cl * cl / (math.pi * w.span_efficiency * aspect)
    qs = 0.5 * rho * speed * speed * w.area
    drag_dir = np.array([wx, 0.0, wz]) / speed
    lift_dir = np.array([wz, 0.0, -wx]) / speed   # normal to the wind, up at alpha = 0
    force = qs * (cl * lift_dir + cd * drag_dir)
    return force, np.cross(r, force), alpha, cl


def test_a_wingless_copy_differs_by_exactly_the_wing_lift_and_drag(vehicle, trimmed):
    data = trimmed.data
    wingless = dataclasses.replace(
        data, surfaces={k: s for k, s in data.surfaces.items() if k != "wing"})
    geometry = vehicle.force_geometry()
    other = ForceModel(wingless, geometry)
    assert other.surface_names == ("stabilator", "fin")
    other.state[:] = trimmed.state
    other.controls[:] = trimmed.controls
    trimmed.reset_inflow()
    other.reset_inflow()
    full = trimmed.evaluate().copy()
    less = other.evaluate().copy()
    st = trimmed.state
    v_rel = st[forces.ST_U:forces.ST_W + 1].copy()
    rates = st[forces.ST_P:forces.ST_R + 1].copy()
    r = geometry["sites"]["wing_ac"]
    force, moment, alpha, cl = _wing_closed_form(data, r, v_rel, rates, st[forces.ST_RHO])
    assert 0.05 < cl < 1.0 and abs(force[2]) > 1e3      # a wing that carries some load
    # OGE (wheels 10 km up): the ground factor is 1 to ~1e-8, so 1e-6 is the tolerance
    np.testing.assert_allclose(full[forces.OUT_FORCE:forces.OUT_FORCE + 3]
                               - less[forces.OUT_FORCE:forces.OUT_FORCE + 3], force,
                               rtol=1e-6, atol=1e-6 * np.linalg.norm(force))
    np.testing.assert_allclose(full[forces.OUT_MOMENT:forces.OUT_MOMENT + 3]
                               - less[forces.OUT_MOMENT:forces.OUT_MOMENT + 3], moment,
                               rtol=1e-6, atol=1e-6 * np.linalg.norm(moment))
    # everything that is not a surface is untouched, and the tail surfaces' rows agree
    for name in ("main_power", "tail_power", "main_thrust", "download", "fus_drag_x"):
        sl = forces.FORCE_OUT.slice(name)
        assert full[sl] == pytest.approx(less[sl], rel=0, abs=0), name
    np.testing.assert_array_equal(trimmed.surface_out[1:], other.surface_out)
    row = trimmed.surface_out[0]
    assert row[forces.SO_ALPHA] == pytest.approx(alpha, rel=1e-9)
    np.testing.assert_allclose(row[forces.SO_FORCE:forces.SO_FORCE + 3], force, rtol=1e-6)


def test_a_vehicle_may_have_no_lifting_surface_at_all(vehicle, trimmed):
    """No rows: the kernel loops zero times and the total is the rest of the aircraft."""
    data = dataclasses.replace(trimmed.data, surfaces={})
    m = ForceModel(data, vehicle.force_geometry())
    assert m.p_surf.shape == (0, forces.SF_SIZE)
    m.state[:] = trimmed.state
    m.controls[:] = trimmed.controls
    m.reset_inflow()
    out = m.evaluate()
    trimmed.reset_inflow()
    full = trimmed.evaluate()
    surface_sum = trimmed.surface_out[:, forces.SO_FORCE:forces.SO_FORCE + 3].sum(axis=0)
    np.testing.assert_allclose(full[0:3] - out[0:3], surface_sum, rtol=1e-9,
                               atol=1e-9 * np.linalg.norm(surface_sum))


def test_a_surface_naming_a_missing_site_is_one_line(vehicle):
    data = load_aircraft_data()
    wing = dataclasses.replace(data.surfaces["wing"], site="wing_centre")
    bad = dataclasses.replace(data, surfaces=dict(data.surfaces, wing=wing))
    with pytest.raises(AircraftDataError) as err:
        ForceModel(bad, vehicle.force_geometry())
    msg = str(err.value)
    assert "\n" not in msg and "forces.yaml: surfaces.wing.site = 'wing_centre'" in msg, msg
    assert "fin_ac" in msg and "did you mean 'wing_ac'" in msg, msg
