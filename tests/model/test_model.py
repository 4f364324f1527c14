"""The MJCF compiles, everything is named, the named sites exist, and the mass matches."""

import mujoco
import numpy as np
import pytest

from mjroll import units
from mjroll.vehicle import FUSELAGE_SITES, WHEELS, Vehicle, assets_dir


@pytest.fixture(scope="module")
def vehicle():
    return Vehicle()


def test_scene_and_vehicle_compile():
    for name in ("runway_scene.xml", "apache.xml"):
        mujoco.MjModel.from_xml_path(str(assets_dir() / name))


def test_every_element_is_named(vehicle):
    m = vehicle.model
    for kind, count, getter in (
        ("body", m.nbody, m.body),
        ("joint", m.njnt, m.joint),
        ("geom", m.ngeom, m.geom),
        ("site", m.nsite, m.site),
        ("tendon", m.ntendon, m.tendon),
        ("sensor", m.nsensor, m.sensor),
        ("camera", m.ncam, m.camera),
    ):
        for i in range(count):
            if kind == "body" and i == 0:
                continue  # the world body
            assert getter(i).name, f"unnamed {kind} #{i}"


def test_named_sites_and_cameras_exist(vehicle):
    m = vehicle.model
    for name in FUSELAGE_SITES + tuple(f"wheel_{w}" for w in WHEELS):
        assert m.site(name).id >= 0
    for cam in ("chase", "side", "cockpit", "tower"):
        assert m.camera(cam).id >= 0


def test_gross_mass_is_21000_lb(vehicle):
    # [PAPER] s V: gross weight 21,000 lb.
    assert vehicle.gross_mass == pytest.approx(21000 * units.LB, rel=1e-6)


def test_gear_geometry_matches_the_dossier(vehicle):
    # [DOSSIER] s6: wheel track 2.03 m, wheelbase 10.59 m (C).
    w = vehicle.wheel_centres_world()
    assert w[0, 1] - w[1, 1] == pytest.approx(2.03, abs=0.005)
    assert 0.5 * (w[0, 0] + w[1, 0]) - w[2, 0] == pytest.approx(10.59, abs=0.01)


def test_visual_geoms_do_not_touch_the_physics(vehicle):
    m = vehicle.model
    for i in range(m.ngeom):
        name = m.geom(i).name
        if name.startswith("vis_"):
            assert m.geom_contype[i] == 0 and m.geom_conaffinity[i] == 0, name


def test_set_gross_mass_changes_weight_only_through_the_fuselage():
    v = Vehicle(gross_mass=18000 * units.LB)
    assert v.gross_mass == pytest.approx(18000 * units.LB)
    ratio = (18000 * units.LB - 170.0) / (21000 * units.LB - 170.0)
    base = Vehicle()
    np.testing.assert_allclose(
        v.model.body_inertia[v.fuselage_id], base.model.body_inertia[base.fuselage_id] * ratio
    )


def test_rotation_helpers_agree_with_mujoco(vehicle):
    from mjroll.frames import euler_from_quat, quat_from_euler, quat_to_matrix

    rng = np.random.default_rng(1)
    for _ in range(20):
        roll, pitch, yaw = rng.uniform(-1.2, 1.2, 3)
        q = quat_from_euler(roll, pitch, yaw)
        mat = np.zeros(9)
        mujoco.mju_quat2Mat(mat, q)
        np.testing.assert_allclose(quat_to_matrix(q), mat.reshape(3, 3), atol=1e-12)
        np.testing.assert_allclose(euler_from_quat(q), (roll, pitch, yaw), atol=1e-12)
    # Nose up pitch raises the body x axis; right-wing-down roll lowers the body -y axis.
    assert quat_to_matrix(quat_from_euler(0, 0.1, 0))[2, 0] > 0
    assert quat_to_matrix(quat_from_euler(0.1, 0, 0))[2, 1] > 0
    # Nose right yaw turns the body x axis toward -y (right) in the world.
    assert quat_to_matrix(quat_from_euler(0, 0, 0.1))[1, 0] < 0
