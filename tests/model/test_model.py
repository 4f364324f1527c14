"""The MJCF compiles, everything is named, the named sites exist, and the mass matches."""

import mujoco
import numpy as np
import pytest

from mjroll import units
from mjroll.physics_model import assets_dir
from mjroll.vehicle import FUSELAGE_SITES, Vehicle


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
    for name in FUSELAGE_SITES + tuple(f"wheel_{w}" for w in vehicle.wheel_names):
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


def test_visual_geoms_do_not_touch_the_physics():
    m = Vehicle(visual=True).model
    names = [m.geom(i).name for i in range(m.ngeom)]
    assert sum(n.startswith("vis_") for n in names) > 20
    for i, name in enumerate(names):
        if name.startswith("vis_"):
            assert m.geom_contype[i] == 0 and m.geom_conaffinity[i] == 0, name
            assert m.geom_group[i] == 1, name


def test_the_physics_model_drops_only_visual_geoms_and_moves_the_same():
    """The physics model (visual geoms stripped, cached) keeps bodies, joints, masses,
    inertias, sites and sensors, and a dropped aircraft moves bit for bit as in the full
    model (the visual geoms have no mass and collide with nothing)."""
    full, phys = Vehicle(visual=True), Vehicle()
    a, b = full.model, phys.model
    assert b.ngeom < a.ngeom and b.ngeom == sum(
        1 for i in range(a.ngeom) if a.geom_contype[i] or a.geom_conaffinity[i])
    assert (a.nq, a.nv, a.nbody, a.nsite, a.nsensordata) == (b.nq, b.nv, b.nbody, b.nsite,
                                                             b.nsensordata)
    np.testing.assert_array_equal(a.body_mass, b.body_mass)
    np.testing.assert_array_equal(a.body_inertia, b.body_inertia)
    for v in (full, phys):
        v.reset(drop_height=0.3)
        for _ in range(300):
            v.step()
    np.testing.assert_array_equal(full.data.qpos, phys.data.qpos)
    np.testing.assert_array_equal(full.data.sensordata, phys.data.sensordata)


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


def _segment(m, d, name):
    """Axis end points [m] and radius [m] of a capsule or cylinder geom (world frame)."""
    g = m.geom(name).id
    assert int(m.geom_type[g]) in (int(mujoco.mjtGeom.mjGEOM_CAPSULE), int(mujoco.mjtGeom.mjGEOM_CYLINDER)), name
    axis = d.geom_xmat[g].reshape(3, 3)[:, 2]
    half = m.geom_size[g][1]
    return d.geom_xpos[g] - half * axis, d.geom_xpos[g] + half * axis, m.geom_size[g][0]


def _segment_distance(p0, p1, q0, q1, samples=201):
    # Brute force over both segments: no closed-form helper to get wrong.
    s = np.linspace(0.0, 1.0, samples)[:, None]
    a = p0 + s * (p1 - p0)
    b = q0 + s * (q1 - q0)
    return float(np.min(np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)))


# Visual gear parts that must touch (as built): the chain from the airframe to each wheel.
GEAR_JOINS = [
    ("vis_gear_cross_tube", "vis_arm_left"), ("vis_gear_cross_tube", "vis_arm_right"),
    ("vis_arm_left", "vis_axle_left"), ("vis_axle_left", "vis_wheel_left"),
    ("vis_arm_right", "vis_axle_right"), ("vis_axle_right", "vis_wheel_right"),
    ("vis_strut_bracket_left", "vis_strut_cylinder_left"),
    ("vis_strut_cylinder_left", "vis_strut_rod_left"), ("vis_strut_rod_left", "vis_arm_left"),
    ("vis_strut_bracket_right", "vis_strut_cylinder_right"),
    ("vis_strut_cylinder_right", "vis_strut_rod_right"), ("vis_strut_rod_right", "vis_arm_right"),
    ("vis_tail_boom", "vis_tail_gear_leg"), ("vis_tail_gear_leg", "vis_tail_pivot_pin"),
    ("vis_tail_pivot_pin", "vis_tail_arm_left"), ("vis_tail_pivot_pin", "vis_tail_arm_right"),
    ("vis_tail_arm_left", "vis_tail_axle"), ("vis_tail_arm_right", "vis_tail_axle"),
    ("vis_tail_axle", "vis_wheel_tail"),
    ("vis_tail_boom", "vis_tail_strut_mount"), ("vis_tail_strut_mount", "vis_tail_strut_cylinder"),
    ("vis_tail_strut_cylinder", "vis_tail_strut_rod"), ("vis_tail_strut_rod", "vis_tail_arm_bridge"),
]


@pytest.mark.parametrize("pose", ["parked", "extended", "compressed"])
def test_visual_gear_is_attached(pose):
    # Parked, fully extended (airborne) and near full compression: every joint of the drawn
    # gear touches (the axis segments closer than the sum of the radii), and the main strut
    # brackets start inside the fuselage shell.
    v = Vehicle(visual=True)
    m, d = v.model, v.data
    if pose == "extended":
        v.set_arm_angles(v.extended_gear()["arm_angles"])
    elif pose == "compressed":
        # 90 % of the stroke: about 0.9 x stroke / 0.8 m/rad of arm rotation from full extension.
        ext = v.extended_gear()["arm_angles"]
        v.set_arm_angles(ext + 0.9 * v.gear.strut_full_stroke / np.array([0.8, 0.8, 0.48]))
    d.qpos[2] += 2.0
    mujoco.mj_forward(m, d)
    for a, b in GEAR_JOINS:
        p0, p1, ra = _segment(m, d, a)
        q0, q1, rb = _segment(m, d, b)
        assert _segment_distance(p0, p1, q0, q1) <= ra + rb + 1e-3, (a, b, pose)
    shell = m.geom("vis_fuselage").id
    centre, size = d.geom_xpos[shell], m.geom_size[shell]
    rot = d.geom_xmat[shell].reshape(3, 3)
    for side in ("left", "right"):
        p0, p1, _ = _segment(m, d, f"vis_strut_bracket_{side}")
        inner = p0 if abs(p0[1] - centre[1]) < abs(p1[1] - centre[1]) else p1
        local = rot.T @ (inner - centre)
        assert np.sum((local / size) ** 2) < 1.0, side


def test_visual_geoms_do_not_change_the_dynamics(tmp_path):
    # The same drop (brakes on after touchdown) with and without every vis_ geom: identical
    # trajectories. Both models go through the same XML round trip (MjSpec.to_xml), whose
    # number formatting alone moves the result by ~1e-8 m.
    scenes = []
    for strip in (False, True):
        spec = mujoco.MjSpec.from_file(str(assets_dir() / "runway_scene.xml"))
        removed = 0
        for g in list(spec.geoms):
            if strip and g.name.startswith("vis_"):
                spec.delete(g)
                removed += 1
        assert removed > 40 or not strip
        spec.compile()
        path = tmp_path / f"scene_{int(strip)}.xml"
        path.write_text(spec.to_xml())
        scenes.append(path)
    runs = []
    for scene in scenes:
        v = Vehicle(scene=scene)
        v.set_drop(2.0, lift=0.5 * v.weight)
        for i in range(400):
            v.apply_world_force_at_cg((0.0, 0.0, 0.5 * v.weight))
            v.brake_command[:] = 1.0 if i > 200 else 0.0
            v.step()
        runs.append(v.data.qpos.copy())
    np.testing.assert_array_equal(runs[0], runs[1])
