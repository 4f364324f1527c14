"""The vehicle: the only simulation module that talks to MuJoCo.

It loads the runway scene (which includes ``assets/apache.xml``), resolves every id once,
offers named accessors over the raw MuJoCo arrays (dm_control's ``Physics`` wrapper is the
model), applies force/moment pairs at named sites, and turns a MuJoCo warning or a
non-finite state into a :class:`SimulationError`.

Frames: world x down the runway, y left, z up (runway surface z = 0); body x forward, y left,
z up, origin at the aircraft CG (the fuselage body origin). See :mod:`mjroll.frames`.

State consistency: the scene uses MuJoCo's RK4 integrator. After :meth:`Vehicle.step` the
positions derived by MuJoCo (site positions, tendon lengths, sensor values) agree with the new
``qpos`` to O(dt^2) (the last RK4 stage is evaluated there; checked: 1e-6 m). Quantities
needed for force computation are nevertheless computed from ``qpos``/``qvel`` directly, which
avoids the classic stale-``xmat`` trap ([NOTES] mujoco_notes.md).

Wrenches: :meth:`apply_at_site` accumulates body-frame force and moment at a fuselage site;
:meth:`step` turns the sum into ``xfrc_applied`` of the fuselage (world frame, at the
fuselage body origin, i.e. the CG), then clears the accumulator. The forces are held over the
four RK4 stages (zero-order hold at the simulation step).

Rolling resistance is applied here, each step, as a torque on each wheel axle opposing its
spin, ``mu_roll * N * rho * tanh(omega rho / v_eps)``, from the tyre normal load N of the
previous step (the touch sensors). rho is the lever arm from the axle to MuJoCo's contact
point (the middle of the penetration: rho = (h + r)/2 with h the axle height), so the
retarding force at the ground is exactly mu_roll * N. (Using the unloaded radius r instead
made the drag 14 % too large: measured.) Tyre sliding friction is MuJoCo's contact friction.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from mjroll._jit import njit
from mjroll.frames import euler_from_quat, quat_to_matrix, rotation_entries

WHEELS = ("left", "right", "tail")
"""Wheel names, in the order of every per-wheel array returned by :class:`Vehicle`."""

FUSELAGE_SITES = (
    "cg",
    "main_rotor_hub",
    "tail_rotor_hub",
    "wing_ac",
    "stabilator_ac",
    "fin_ac",
    "fuselage_ref",
)

ROLLING_SPEED_EPS = 0.05
"""[m/s] contact speed over which the rolling-resistance torque builds up (tanh width)."""

INTEGRATORS = {
    "Euler": mujoco.mjtIntegrator.mjINT_EULER,
    "RK4": mujoco.mjtIntegrator.mjINT_RK4,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
}


_LAST_WARNING = [""]


def _record_warning(message: str) -> None:
    # MuJoCo's default handler prints to stderr; keep the text for SimulationError instead.
    _LAST_WARNING[0] = str(message).strip()


mujoco.set_mju_user_warning(_record_warning)


class SimulationError(RuntimeError):
    """The simulation left the space where its numbers mean anything.

    Attributes
    ----------
    kind : str
        ``"mujoco_warning"`` or ``"non_finite"``.
    time : float
        Simulated time [s] at which it was detected.
    """

    def __init__(self, kind: str, message: str, time: float):
        super().__init__(f"{kind} at t = {time:.3f} s: {message}")
        self.kind = kind
        self.time = time


def assets_dir() -> Path:
    """Folder holding the MJCF and vehicle data: bundled in the wheel, or the source tree."""
    here = Path(__file__).resolve().parent
    for candidate in (here / "_assets", here.parent / "assets"):
        if (candidate / "runway_scene.xml").is_file():
            return candidate
    raise FileNotFoundError(
        f"mjroll assets not found: looked in {here / '_assets'} and {here.parent / 'assets'}"
    )


@dataclass(frozen=True)
class GearGeometry:
    """Stated gear data read from the MJCF ``<custom>`` block (SI)."""

    tire_radius: np.ndarray  # [m] per wheel
    tire_stiffness: np.ndarray  # [N/m] per wheel
    tire_damping: np.ndarray  # [N s/m] per wheel
    strut_free_length: np.ndarray  # [m] per strut (fully extended length = spring length)
    strut_full_stroke: np.ndarray  # [m] per strut
    strut_stiffness: np.ndarray  # [N/m] per strut
    rolling_friction: float  # [-]
    unsprung_mass: float  # [kg]


@njit(cache=True)
def _pre_step(qpos, rq, force_acc, moment_acc, xfrc, sensordata, qvel, qfrc, site_xpos,
              wheel_dof, touch_adr, wheel_radius, wheel_site, mu, eps):
    """Flush the body-frame wrench to ``xfrc`` (world, R(q) from qpos) and set the rolling
    resistance axle torques (see :meth:`Vehicle.step`); scalar code, no allocation."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_entries(qpos, rq + 3)
    fx, fy, fz = force_acc[0], force_acc[1], force_acc[2]
    mx, my, mz = moment_acc[0], moment_acc[1], moment_acc[2]
    xfrc[0] = r00 * fx + r01 * fy + r02 * fz
    xfrc[1] = r10 * fx + r11 * fy + r12 * fz
    xfrc[2] = r20 * fx + r21 * fy + r22 * fz
    xfrc[3] = r00 * mx + r01 * my + r02 * mz
    xfrc[4] = r10 * mx + r11 * my + r12 * mz
    xfrc[5] = r20 * mx + r21 * my + r22 * mz
    for i in range(3):
        force_acc[i] = 0.0
        moment_acc[i] = 0.0
    for k in range(wheel_dof.shape[0]):
        dof = wheel_dof[k]
        load = sensordata[touch_adr[k]]
        if load <= 0.0:
            qfrc[dof] = 0.0
            continue
        radius = wheel_radius[k]
        rho = 0.5 * (site_xpos[wheel_site[k], 2] + radius)
        if rho > radius:
            rho = radius
        qfrc[dof] = -mu * load * rho * math.tanh(qvel[dof] * rho / eps)


@njit(cache=True)
def _post_step(warning_number, total, qpos, rq, qvel, rv, sensordata, touch_adr, peak):
    """(code, new warning total): code 0 fine, 1 a new MuJoCo warning, 2 non-finite state.
    Also raises ``peak`` to the tyre loads of this step."""
    for k in range(touch_adr.shape[0]):
        load = sensordata[touch_adr[k]]
        if load > peak[k]:
            peak[k] = load
    t = 0
    for i in range(warning_number.shape[0]):
        t += warning_number[i]
    if t != total:
        return 1, t
    z = qpos[rq + 2]
    vx = qvel[rv]
    if not (math.isfinite(z) and math.isfinite(vx) and abs(z) < 1e5 and abs(vx) < 1e4):
        return 2, t
    return 0, t


class Vehicle:
    """AH-64A on the runway: MuJoCo model and data with named access.

    Parameters
    ----------
    gross_mass : float, optional
        Whole-aircraft mass [kg]. The fuselage mass is set to ``gross_mass`` minus the
        unsprung gear mass, and the fuselage inertia is scaled in proportion (estimate: fuel
        and stores sit near the CG, so this overstates the inertia change a little). Default:
        the MJCF value, 21,000 lb.
    timestep : float, optional
        Simulation time step [s]; default the scene's.
    integrator : str, optional
        One of ``Euler``, ``RK4``, ``implicit``, ``implicitfast``; default the scene's (RK4).
    scene : path, optional
        MJCF scene file; default the bundled ``runway_scene.xml``.
    """

    def __init__(self, gross_mass=None, timestep=None, integrator=None, scene=None):
        path = Path(scene) if scene is not None else assets_dir() / "runway_scene.xml"
        self.model = mujoco.MjModel.from_xml_path(os.fspath(path))
        self.data = mujoco.MjData(self.model)
        m = self.model
        if timestep is not None:
            m.opt.timestep = float(timestep)
        if integrator is not None:
            m.opt.integrator = INTEGRATORS[integrator]

        self.fuselage_id = m.body("fuselage").id
        root = m.joint("root")
        self._root_qpos = int(m.jnt_qposadr[root.id])
        self._root_dof = int(m.jnt_dofadr[root.id])
        self.site_id = {name: m.site(name).id for name in FUSELAGE_SITES}
        for name in FUSELAGE_SITES:
            if m.site_bodyid[self.site_id[name]] != self.fuselage_id:
                raise ValueError(f"site {name!r} must belong to the fuselage body")
        # Body-frame positions of the fuselage sites (constant: the fuselage is rigid).
        self.site_pos_body = {name: m.site_pos[i].copy() for name, i in self.site_id.items()}
        self.site_quat_body = {name: m.site_quat[i].copy() for name, i in self.site_id.items()}

        self._wheel_site = np.array([m.site(f"wheel_{w}").id for w in WHEELS])
        self._tire_geom = np.array([m.geom(f"tire_{w}").id for w in WHEELS])
        wheel_joints = ("main_wheel_left", "main_wheel_right", "tail_wheel")
        arm_joints = ("main_arm_left", "main_arm_right", "tail_arm")
        self._wheel_dof = np.array([m.jnt_dofadr[m.joint(j).id] for j in wheel_joints])
        self._arm_qpos = np.array([m.jnt_qposadr[m.joint(j).id] for j in arm_joints])
        self._strut = np.array([m.tendon(f"strut_{w}").id for w in WHEELS])
        self._touch_adr = np.array(
            [m.sensor_adr[m.sensor(f"tire_load_{w}").id] for w in WHEELS]
        )
        self._crash_geoms = frozenset(m.geom(g).id for g in ("belly", "boom"))
        self._runway_geom = m.geom("runway").id

        def numeric(name):
            return float(m.numeric(name).data[0])

        self.gear = GearGeometry(
            tire_radius=np.array([m.geom_size[g][0] for g in self._tire_geom]),
            tire_stiffness=np.array(
                [numeric("tire_stiffness_main")] * 2 + [numeric("tire_stiffness_tail")]
            ),
            tire_damping=np.array(
                [numeric("tire_damping_main")] * 2 + [numeric("tire_damping_tail")]
            ),
            strut_free_length=np.array([m.tendon_lengthspring[t][1] for t in self._strut]),
            strut_full_stroke=np.array(
                [numeric("strut_full_stroke_main")] * 2 + [numeric("strut_full_stroke_tail")]
            ),
            strut_stiffness=np.array([m.tendon_stiffness[t] for t in self._strut]),
            rolling_friction=numeric("rolling_friction"),
            unsprung_mass=numeric("unsprung_mass"),
        )
        self._wheel_radius = self.gear.tire_radius.copy()

        self.design_gross_mass = float(m.body_subtreemass[self.fuselage_id])
        self._design_fuselage_mass = float(m.body_mass[self.fuselage_id])
        self._design_inertia = m.body_inertia[self.fuselage_id].copy()
        if gross_mass is not None:
            self.set_gross_mass(gross_mass)

        self._force_body = np.zeros(3)
        self._moment_body = np.zeros(3)
        # Live view of MuJoCo's warning counters: checking it costs < 1 us per step, where
        # iterating over data.warning costs ~70 us.
        self._warning_view = self.data.warning.number
        self._warning_total = 0
        self._key_parked = m.key("parked").id
        self._extended = None
        d = self.data
        self._pre_args = (
            d.qpos, self._root_qpos, self._force_body, self._moment_body,
            d.xfrc_applied[self.fuselage_id], d.sensordata, d.qvel, d.qfrc_applied, d.site_xpos,
            self._wheel_dof.astype(np.int64), self._touch_adr.astype(np.int64),
            self._wheel_radius.astype(np.float64), self._wheel_site.astype(np.int64),
            float(self.gear.rolling_friction), float(ROLLING_SPEED_EPS),
        )
        self.peak_tire_loads = np.zeros(3)
        self._post_args = (d.qpos, self._root_qpos, d.qvel, self._root_dof, d.sensordata,
                           self._touch_adr.astype(np.int64), self.peak_tire_loads)
        self.reset()

    # ------------------------------------------------------------------ set-up
    def set_gross_mass(self, gross_mass: float) -> None:
        """Set the whole-aircraft mass [kg] (fuselage mass and proportional inertia)."""
        unsprung = self.design_gross_mass - self._design_fuselage_mass
        fuselage_mass = float(gross_mass) - unsprung
        if not fuselage_mass > 0:
            raise ValueError(f"gross mass {gross_mass} kg is below the unsprung mass")
        ratio = fuselage_mass / self._design_fuselage_mass
        self.model.body_mass[self.fuselage_id] = fuselage_mass
        self.model.body_inertia[self.fuselage_id] = self._design_inertia * ratio
        # body_subtreemass is a derived constant: refresh it (mj_setConst would also
        # recompute body_invweight0, which would change the calibrated tyre stiffness, so it
        # is deliberately not called: see tools/tire_solref.py).
        self.model.body_subtreemass[self.fuselage_id] = float(gross_mass)

    @property
    def gross_mass(self) -> float:
        """Whole-aircraft mass [kg]."""
        return float(self.model.body_subtreemass[self.fuselage_id])

    @property
    def weight(self) -> float:
        """Whole-aircraft weight [N]."""
        return self.gross_mass * -float(self.model.opt.gravity[2])

    @property
    def timestep(self) -> float:
        """Simulation time step [s]."""
        return float(self.model.opt.timestep)

    def reset(self, x: float = 0.0, y: float = 0.0, drop_height: float = 0.0, yaw: float = 0.0) -> None:
        """Put the aircraft in the ``parked`` keyframe, moved to (x, y) [m] and raised by
        ``drop_height`` [m], with heading ``yaw`` [rad] (aerospace sense: > 0 nose right)."""
        mujoco.mj_resetDataKeyframe(self.model, self.data, self._key_parked)
        q = self._root_qpos
        self.data.qpos[q] = x
        self.data.qpos[q + 1] = y
        self.data.qpos[q + 2] += drop_height
        if yaw:
            c, s = math.cos(-yaw / 2), math.sin(-yaw / 2)
            self.data.qpos[q + 3 : q + 7] = (c, 0.0, 0.0, s)
        self._force_body[:] = 0.0
        self._moment_body[:] = 0.0
        if hasattr(self, "peak_tire_loads"):
            self.peak_tire_loads[:] = 0.0
        self.data.xfrc_applied[:] = 0.0
        self.data.qfrc_applied[:] = 0.0
        mujoco.mj_forward(self.model, self.data)
        self._warning_total = int(self._warning_view.sum())

    # ------------------------------------------------------------------ state
    @property
    def time(self) -> float:
        """Simulated time [s]."""
        return float(self.data.time)

    def quaternion(self) -> np.ndarray:
        """Body->world unit quaternion (w, x, y, z) of the fuselage (a copy)."""
        q = self._root_qpos
        return self.data.qpos[q + 3 : q + 7].copy()

    def rotation(self) -> np.ndarray:
        """Body->world rotation matrix, computed from qpos (never stale)."""
        return quat_to_matrix(self.quaternion())

    def cg_position_world(self) -> np.ndarray:
        """CG (fuselage body origin) position in the world frame [m]."""
        q = self._root_qpos
        return self.data.qpos[q : q + 3].copy()

    def cg_velocity_world(self) -> np.ndarray:
        """CG velocity in the world frame [m/s] (free-joint qvel[0:3] is world-frame)."""
        v = self._root_dof
        return self.data.qvel[v : v + 3].copy()

    def cg_velocity_body(self) -> np.ndarray:
        """CG velocity in the body frame [m/s]."""
        return self.rotation().T @ self.cg_velocity_world()

    def body_rates(self) -> np.ndarray:
        """Angular velocity in the body frame [rad/s] (about body x fwd, y left, z up)."""
        v = self._root_dof
        return self.data.qvel[v + 3 : v + 6].copy()

    def attitude(self) -> tuple[float, float, float]:
        """Aerospace (roll, pitch, yaw) [rad]: right wing down, nose up, nose right > 0."""
        return euler_from_quat(self.quaternion())

    def system_cg_world(self) -> np.ndarray:
        """Centre of mass of the whole aircraft incl. gear parts [m] (from the last step)."""
        return self.data.subtree_com[self.fuselage_id].copy()

    def site_position_world(self, name: str) -> np.ndarray:
        """World position of a fuselage site [m], from qpos."""
        return self.cg_position_world() + self.rotation() @ self.site_pos_body[name]

    def site_velocity_world(self, name: str) -> np.ndarray:
        """World velocity of a fuselage site [m/s]: v_cg + R (omega x r)."""
        r = self.site_pos_body[name]
        return self.cg_velocity_world() + self.rotation() @ np.cross(self.body_rates(), r)

    def hub_position_world(self, rotor: str = "main") -> np.ndarray:
        """World position of the ``main`` or ``tail`` rotor hub [m]."""
        return self.site_position_world(f"{rotor}_rotor_hub")

    def hub_velocity_world(self, rotor: str = "main") -> np.ndarray:
        """World velocity of the ``main`` or ``tail`` rotor hub [m/s]."""
        return self.site_velocity_world(f"{rotor}_rotor_hub")

    def wheel_centres_world(self) -> np.ndarray:
        """(3, 3) world positions of the wheel centres [m], rows in :data:`WHEELS` order."""
        return self.data.site_xpos[self._wheel_site].copy()

    def wheel_heights(self) -> np.ndarray:
        """Height of each undeformed tyre's lowest point above the runway [m] (< 0: the tyre
        is deflected by that much)."""
        return self.data.site_xpos[self._wheel_site, 2] - self._wheel_radius

    def tire_loads(self) -> np.ndarray:
        """Tyre normal loads [N], from the touch sensors."""
        return self.data.sensordata[self._touch_adr].copy()

    def strut_lengths(self) -> np.ndarray:
        """Strut (tendon) lengths [m]."""
        return self.data.ten_length[self._strut].copy()

    def strut_strokes(self) -> np.ndarray:
        """Strut compression from full extension [m] (0 = topped out)."""
        return self.gear.strut_free_length - self.data.ten_length[self._strut]

    def arm_angles(self) -> np.ndarray:
        """Trailing-arm rotation from the static pose [rad] (> 0 wheel up)."""
        return self.data.qpos[self._arm_qpos].copy()

    def airframe_ground_contact(self) -> bool:
        """True if the belly or tail boom touches the runway."""
        d = self.data
        for i in range(d.ncon):
            c = d.contact[i]
            if c.geom1 in self._crash_geoms or c.geom2 in self._crash_geoms:
                return True
        return False

    # ------------------------------------------------------------------ geometry
    def force_geometry(self) -> dict:
        """Body-frame geometry for :class:`mjroll.forces.ForceModel`, read from the MJCF sites.

        ``main_hub``/``tail_hub``/``wing``/``stabilator``/``fin`` positions [m] and the
        body->shaft rotations ``main_shaft``/``tail_shaft`` (the shaft frame is the hub
        site's frame).
        """
        def shaft(name):
            return quat_to_matrix(self.site_quat_body[name]).T.copy()

        return {
            "main_hub": self.site_pos_body["main_rotor_hub"].copy(),
            "main_shaft": shaft("main_rotor_hub"),
            "tail_hub": self.site_pos_body["tail_rotor_hub"].copy(),
            "tail_shaft": shaft("tail_rotor_hub"),
            "wing": self.site_pos_body["wing_ac"].copy(),
            "stabilator": self.site_pos_body["stabilator_ac"].copy(),
            "fin": self.site_pos_body["fin_ac"].copy(),
        }

    def extended_gear(self) -> dict:
        """The airborne gear pose (struts fully extended), in body axes.

        Found once by bisection on each trailing-arm angle until the strut tendon reaches its
        free length (its upper range limit), on a scratch copy of the data. Returns
        ``wheels`` (3, 3) wheel-centre positions [m], ``arm_angles`` (3,) [rad] and
        ``cg_offset`` (3,) [m], the whole-aircraft centre of mass (gear included) relative to
        the fuselage origin.
        """
        if self._extended is not None:
            return {k: v.copy() for k, v in self._extended.items()}
        m = self.model
        d = mujoco.MjData(m)
        mujoco.mj_resetDataKeyframe(m, d, self._key_parked)
        q = self._root_qpos
        d.qpos[q:q + 7] = (0.0, 0.0, 10.0, 1.0, 0.0, 0.0, 0.0)
        angles = np.zeros(3)
        for k in range(3):
            adr = int(self._arm_qpos[k])
            target = float(self.gear.strut_free_length[k])

            def length(angle):
                d.qpos[adr] = angle
                mujoco.mj_fwdPosition(m, d)
                return float(d.ten_length[self._strut[k]])

            lo, hi = -1.0, 1.0
            f_lo = length(lo) - target
            f_hi = length(hi) - target
            if f_lo * f_hi > 0:
                raise RuntimeError("strut free length not bracketed by the arm range")
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                f_mid = length(mid) - target
                if f_mid * f_lo > 0:
                    lo, f_lo = mid, f_mid
                else:
                    hi = mid
            angles[k] = 0.5 * (lo + hi)
            d.qpos[adr] = angles[k]
        mujoco.mj_fwdPosition(m, d)
        centre = d.qpos[q:q + 3].copy()
        self._extended = {
            "wheels": np.array([d.site_xpos[s] - centre for s in self._wheel_site]),
            "arm_angles": angles,
            "cg_offset": d.subtree_com[self.fuselage_id] - centre,
        }
        return self.extended_gear()

    def set_arm_angles(self, angles) -> None:
        """Set the three trailing-arm angles [rad] (e.g. :meth:`extended_gear` for a flight start)."""
        for k in range(3):
            self.data.qpos[self._arm_qpos[k]] = angles[k]

    @property
    def tire_radii(self) -> np.ndarray:
        """Undeformed tyre radii [m], :data:`WHEELS` order."""
        return self._wheel_radius.copy()

    # ------------------------------------------------------------------ forces
    def apply_at_site(self, name: str, force_body, moment_body=None) -> None:
        """Add a force [N] (and moment [N m]) in body axes acting at fuselage site ``name``.

        The sum over all calls since the last step is applied at the next :meth:`step`.
        """
        r = self.site_pos_body[name]
        f = np.asarray(force_body, dtype=float)
        self._force_body += f
        self._moment_body += np.cross(r, f)
        if moment_body is not None:
            self._moment_body += moment_body

    def apply_world_force_at_cg(self, force_world) -> None:
        """Add a world-frame force [N] at the CG (e.g. a tow-bar pull along the runway)."""
        self._force_body += self.rotation().T @ np.asarray(force_world, dtype=float)

    # ------------------------------------------------------------------ stepping
    def step(self) -> None:
        """Apply the accumulated wrench and rolling resistance, advance one time step, and
        raise :class:`SimulationError` on a MuJoCo warning or a non-finite state.

        The wrench flush (body -> world with R(q) from qpos) and the rolling resistance are
        one compiled kernel, :func:`_pre_step`; the check after the step is another."""
        _pre_step(*self._pre_args)
        mujoco.mj_step(self.model, self.data)
        code, total = _post_step(self._warning_view, self._warning_total, *self._post_args)
        if code:
            d = self.data
            self._warning_total = int(total)
            if code == 1:
                raise SimulationError("mujoco_warning", _LAST_WARNING[0] or "MuJoCo warning", d.time)
            raise SimulationError("non_finite", "non-finite or runaway fuselage state", d.time)

    def check(self) -> None:
        """Raise :class:`SimulationError` if MuJoCo warned or the state is not finite."""
        d = self.data
        total = int(self._warning_view.sum())
        if total != self._warning_total:
            self._warning_total = total
            text = _LAST_WARNING[0] or "MuJoCo warning"
            raise SimulationError("mujoco_warning", text, d.time)
        q = self._root_qpos
        z = d.qpos[q + 2]
        vx = d.qvel[self._root_dof]
        if not (math.isfinite(z) and math.isfinite(vx) and abs(z) < 1e5 and abs(vx) < 1e4):
            raise SimulationError("non_finite", "non-finite or runaway fuselage state", d.time)

    def check_full(self) -> None:
        """Like :meth:`check` but tests every entry of qpos and qvel (slower; used at ends)."""
        self.check()
        if not (np.all(np.isfinite(self.data.qpos)) and np.all(np.isfinite(self.data.qvel))):
            raise SimulationError("non_finite", "non-finite entries in qpos/qvel", self.data.time)
