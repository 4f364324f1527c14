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

Gear: each step, before ``mj_step``, the compiled kernel :func:`mjroll.gear_kernel.pre_step`
applies the struts, brakes and rolling resistance (the laws and why they are applied this
way: :mod:`mjroll.gear_kernel`); :func:`mjroll.gear_kernel.post_step` checks the step. The
physics model (the scene without visual geoms, cached) is :mod:`mjroll.physics_model`'s.

Wheels: the vehicle's ``wheels`` list (its manifest, :class:`mjroll.vehicles.WheelSpec`) sets
the gear: every per-wheel array (tyre loads, wheel heights, strut strokes, the kernels'
index and geometry rows) has one entry per wheel in list order (:attr:`Vehicle.wheel_names`),
each wheel's MuJoCo names come from its name (:data:`mjroll.mjcf_contract.WHEEL_NAMES`), its
strut parameters from the gear data's ``strut_<type>`` section, its tyre constants from the
MJCF's ``tire_stiffness_<type>``/``tire_damping_<type>``, and :attr:`Vehicle.brake_command`
has one entry per braked wheel.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import mujoco
import numpy as np

from mjroll import gear as gear_laws
from mjroll import gear_data as gear_files
from mjroll.gear import strut_gas_force
from mjroll._jit import py_func
from mjroll.frames import euler_from_quat, quat_to_matrix
from mjroll.gear_kernel import (GearGeometry, VehicleKernels, _gear_update, post_step,
                                pre_step, strut_kinematics, strut_stroke, wheel_height)
from mjroll.layout import GEAR_GEOMETRY, GEAR_INDEX, GEAR_PARAMS, STRUT_PARAMS
from mjroll.physics_model import model_key, physics_model


FUSELAGE_SITES = (
    "cg",
    "main_rotor_hub",
    "tail_rotor_hub",
    "fuselage_ref",
)
# (each lifting surface's site is named by the force data, forces.yaml surfaces.<name>.site:
# force_geometry() gives every fuselage site, mjroll.forces.ForceModel picks its surfaces')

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


# The packed gear arrays' offsets (mjroll.layout), for building them.
globals().update(STRUT_PARAMS.constants())
globals().update(GEAR_INDEX.constants())
globals().update(GEAR_GEOMETRY.constants())
globals().update(GEAR_PARAMS.constants())


class Vehicle:
    """A vehicle on the runway (the AH-64A by default): MuJoCo model and data with named
    access, the gear over the N wheels of the vehicle's ``wheels`` list.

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
        MJCF scene file; default the vehicle's (its manifest's ``scene``).
    runway_friction : float, optional
        Tyre-runway friction coefficient [-] (0.05 to 1.5): the tyres' sliding friction and
        the anti-skid's brake limit. Default the dry value of the gear data file (0.75);
        ``vehicle.gear_data.runway.friction_wet`` is a wet runway's.
    gear_file : path, optional
        Gear data file (struts, brakes, runway friction, limits); default the vehicle's.
    model : str, optional
        The bundled vehicle (``vehicle.model``: a folder of data, :mod:`mjroll.vehicles`);
        default ``apache``.
    visual : bool, optional
        Keep the visual-only geoms (for rendering). Default False: the physics model
        (:func:`physics_model`), whose state (qpos, qvel, sensors) is the same.

    Attributes
    ----------
    brake_command : numpy.ndarray
        Brake commands of the braked wheels (those the ``wheels`` list marks ``braked``, in
        list order; the AH-64A's two main wheels) [-], 0 (off) to 1 (full torque); the
        caller writes it, every step reads it (values outside [0, 1] are clipped).
    wheels : tuple of mjroll.vehicles.WheelSpec
        The vehicle's wheels (its manifest's list): every per-wheel array is in this order
        (:attr:`wheel_names`).
    gear_data : mjroll.gear_data.GearData
        The gear parameters in use, with their provenance.
    spec : mjroll.vehicles.VehicleSpec
        The vehicle's manifest: its files, weight and attitude limits, initial controls.
    aircraft_data : mjroll.aircraft_data.AircraftData
        Its force-model data (read on first use).
    """

    def __init__(self, gross_mass=None, timestep=None, integrator=None, scene=None,
                 runway_friction=None, gear_file=None, model=None, visual=False):
        from mjroll.vehicles import DEFAULT_VEHICLE, vehicle_spec

        self.spec = vehicle_spec(model or DEFAULT_VEHICLE)
        self._aircraft_data = None
        path = Path(scene) if scene is not None else self.spec.scene
        self.visual = bool(visual)
        self.model = (mujoco.MjModel.from_xml_path(os.fspath(path)) if visual
                      else physics_model(path))
        self.model_key = model_key(path)
        self.data = mujoco.MjData(self.model)
        m = self.model
        if timestep is not None:
            m.opt.timestep = float(timestep)
        if integrator is not None:
            m.opt.integrator = INTEGRATORS[integrator]
        self.gear_data = gear_files.load_gear_data(gear_file if gear_file is not None
                                                  else self.spec.gear_data)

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

        # The wheels of the vehicle's list, each one's MuJoCo names from its name by the rule
        # of mjroll.mjcf_contract.WHEEL_NAMES; every per-wheel array is in this order.
        self.wheels = self.spec.wheels
        gear_files.check_wheels(self.gear_data, self.spec)
        names = self.wheel_names
        n = len(names)
        self._wheel_site = np.array([m.site(f"wheel_{w}").id for w in names])
        self._tire_geom = np.array([m.geom(f"tire_{w}").id for w in names])
        self._wheel_dof = np.array([m.jnt_dofadr[m.joint(f"wheel_{w}").id] for w in names])
        self._arm_jnt = np.array([m.joint(f"arm_{w}").id for w in names])
        self._arm_qpos = np.array([m.jnt_qposadr[j] for j in self._arm_jnt])
        self._arm_dof = np.array([m.jnt_dofadr[j] for j in self._arm_jnt])
        self._strut = np.array([m.tendon(f"strut_{w}").id for w in names])
        self._touch_adr = np.array(
            [m.sensor_adr[m.sensor(f"tire_load_{w}").id] for w in names]
        )
        self._crash_geoms = frozenset(m.geom(g).id for g in ("belly", "boom"))
        self._boom_geom = m.geom("boom").id
        self._runway_geom = m.geom("runway").id

        def numeric(name):
            return float(m.numeric(name).data[0])

        strut_range = np.array([m.tendon_range[t] for t in self._strut])
        self.gear = GearGeometry(
            tire_radius=np.array([m.geom_size[g][0] for g in self._tire_geom]),
            tire_stiffness=np.array([numeric(f"tire_stiffness_{t}") for t in self._tire_types]),
            tire_damping=np.array([numeric(f"tire_damping_{t}") for t in self._tire_types]),
            strut_extended_length=strut_range[:, 1].copy(),
            strut_full_stroke=strut_range[:, 1] - strut_range[:, 0],
            rolling_friction=self.gear_data.runway.rolling_friction,
            unsprung_mass=numeric("unsprung_mass"),
        )
        self._wheel_radius = self.gear.tire_radius.copy()
        arm_body = np.array([m.jnt_bodyid[j] for j in self._arm_jnt])
        wheel_body = np.array([m.body(f"wheel_{w}").id for w in names])
        self._index = np.zeros((_IX_SIZE, n), dtype=np.int64)
        self._index[_IX_ARM_QPOS] = self._arm_qpos
        self._index[_IX_ARM_DOF] = self._arm_dof
        self._index[_IX_ARM_JNT] = self._arm_jnt
        self._index[_IX_ARM_BODY] = arm_body
        self._index[_IX_WHEEL_DOF] = self._wheel_dof
        self._index[_IX_TOUCH] = self._touch_adr
        self._index[_IX_WHEEL_SITE] = self._wheel_site
        braked = [k for k, w in enumerate(self.wheels) if w.braked]
        self._index[_IX_BRAKE] = -1
        self._index[_IX_BRAKE, braked] = np.arange(len(braked))
        self._geometry = np.zeros((_GE_SIZE, n, 3))
        self._geometry[_GE_TOP], self._geometry[_GE_BOTTOM] = self._strut_geometry()
        self._geometry[_GE_PIVOT] = m.body_pos[arm_body]
        self._geometry[_GE_ARM_COM] = m.body_ipos[arm_body]
        self._geometry[_GE_WHEEL] = m.body_pos[wheel_body]
        struts = [self.gear_data.struts[w.strut] for w in self.wheels]
        # The hinge's own damping (bearing) from the MJCF; the kernel adds the strut to it.
        bearing = m.dof_damping[self._arm_dof].copy()
        self._strut_params = np.zeros((n, _SP_SIZE))
        for k, s in enumerate(struts):
            row = self._strut_params[k]
            row[_SP_AREA], row[_SP_VOLUME], row[_SP_PRELOAD] = s.piston_area, s.gas_volume, s.preload_pressure
            row[_SP_EXPONENT], row[_SP_SEAL] = s.polytropic_exponent, s.seal_friction
            row[_SP_COMPRESSION], row[_SP_REBOUND] = s.orifice_compression, s.orifice_rebound
            row[_SP_RELIEF], row[_SP_BEARING] = s.orifice_relief_force, bearing[k]
            row[_SP_STROKE] = self.gear.strut_full_stroke[k]
            row[_SP_EXTENDED] = self.gear.strut_extended_length[k]
        for k, s in enumerate(struts):
            if not s.max_stroke > 1.05 * self.gear.strut_full_stroke[k]:
                section = f"{gear_files.STRUT_PREFIX}{self.wheels[k].strut}"
                raise gear_files.GearDataError(
                    f"{self.gear_data.source}: {section}.gas_volume_extended_m3 = "
                    f"{s.gas_volume:g}: allowed above 1.05 x piston area x full stroke "
                    f"({1.05 * s.piston_area * self.gear.strut_full_stroke[k]:.4g} m^3 for the "
                    f"{self.gear.strut_full_stroke[k]:.3f}-m stroke of {path.name})")

        self.design_gross_mass = float(m.body_subtreemass[self.fuselage_id])
        self._design_fuselage_mass = float(m.body_mass[self.fuselage_id])
        self._design_inertia = m.body_inertia[self.fuselage_id].copy()
        if gross_mass is not None:
            self.set_gross_mass(gross_mass)

        brakes = self.gear_data.brakes
        self._params = np.zeros(_PA_SIZE)
        self._params[_PA_AMBIENT] = self.gear_data.ambient_pressure
        self._params[_PA_ROLLING] = self.gear.rolling_friction
        self._params[_PA_EPS] = ROLLING_SPEED_EPS
        self._params[_PA_DT] = m.opt.timestep
        self._params[_PA_BRAKE_TORQUE] = brakes.max_torque
        self._params[_PA_ANTISKID] = brakes.antiskid_efficiency
        self._params[_PA_FORE_AFT_K] = brakes.tire_fore_aft_stiffness
        self._params[_PA_FORE_AFT_C] = brakes.tire_fore_aft_damping
        self.brake_command = np.zeros(len(braked))
        self._brake_deflection = np.zeros(len(braked))
        self.set_runway_friction(self.gear_data.runway.friction_dry if runway_friction is None
                                 else runway_friction)

        self._force_body = np.zeros(3)
        self._moment_body = np.zeros(3)
        # Live view of MuJoCo's warning counters: checking it costs < 1 us per step, where
        # iterating over data.warning costs ~70 us.
        self._warning_view = self.data.warning.number
        self._warning_total = 0
        self._key_parked = m.key("parked").id
        self._extended = None
        self._kernels = None
        d = self.data
        self._gear_args = (
            d.qpos, d.qvel, self._root_qpos, self._root_dof, d.sensordata, d.site_xpos,
            d.qfrc_applied, d.xfrc_applied, m.jnt_stiffness, m.qpos_spring, m.dof_damping,
            m.dof_dampingpoly, m.dof_frictionloss, self._index, self._geometry,
            self._strut_params, self._wheel_radius, self._params, self.brake_command,
            self._brake_deflection,
        )
        self._pre_args = (d.qpos, self._root_qpos, self._force_body, self._moment_body,
                          d.xfrc_applied[self.fuselage_id], d.qvel, self._root_dof,
                          d.sensordata, d.site_xpos) + self._gear_args[6:]
        self.peak_tire_loads = np.zeros(n)
        self.peak_strut_strokes = np.zeros(n)
        self._post_args = (d.qpos, self._root_qpos, d.qvel, self._root_dof, d.sensordata,
                           self._index, self._geometry, self._strut_params,
                           self.peak_tire_loads, self.peak_strut_strokes)
        self.reset()

    def kernels(self) -> VehicleKernels:
        """The named arrays and addresses of :class:`VehicleKernels` (views, not copies;
        built once)."""
        if self._kernels is None:
            self._kernels = self._make_kernels()
        return self._kernels

    def _make_kernels(self) -> VehicleKernels:
        return VehicleKernels(
            pre_args=self._pre_args, post_args=self._post_args,
            warning_view=self._warning_view, root_qpos=self._root_qpos,
            root_dof=self._root_dof, wheel_sites=self._wheel_site,
            wheel_radii=self._wheel_radius,
            wheel_main=self.main_wheels.astype(np.int64), touch_adr=self._touch_adr, arm_qpos=self._arm_qpos,
            strut_top=self._geometry[_GE_TOP], strut_bottom=self._geometry[_GE_BOTTOM],
            strut_extended=self.gear.strut_extended_length,
            crash_geoms=np.array(sorted(self._crash_geoms), dtype=np.int64),
            boom_geom=self._boom_geom, brake_command=self.brake_command,
            brake_deflection=self._brake_deflection, peak_tire_loads=self.peak_tire_loads,
            peak_strut_strokes=self.peak_strut_strokes, force_body=self._force_body,
            moment_body=self._moment_body)

    @property
    def warning_total(self) -> int:
        """MuJoCo warnings counted so far (a new one is a :class:`SimulationError`)."""
        return self._warning_total

    @warning_total.setter
    def warning_total(self, value: int) -> None:
        self._warning_total = int(value)

    @property
    def wheel_dofs(self) -> np.ndarray:
        """MuJoCo dof addresses of the wheel spin joints, :attr:`wheel_names` order."""
        return self._wheel_dof.copy()

    @staticmethod
    def last_warning() -> str:
        """The text of MuJoCo's last warning ("" before any)."""
        return _LAST_WARNING[0]

    @property
    def wheel_names(self) -> tuple:
        """The wheels' names (the vehicle's ``wheels`` list), in the order of every per-wheel
        array a :class:`Vehicle` returns."""
        return tuple(w.name for w in self.wheels)

    @property
    def main_wheels(self) -> np.ndarray:
        """(n,) True for the wheels of role ``main`` (:attr:`wheel_names` order)."""
        return np.array([w.is_main for w in self.wheels])

    @property
    def _tire_types(self) -> list:
        return [w.tire for w in self.wheels]

    def _strut_geometry(self):
        """Per strut: the top site relative to the arm hinge (hinge parent frame) and the
        bottom site in the arm frame, for :func:`strut_kinematics`; checks that the MJCF
        matches the kernel's assumptions (hinge about y at the arm body origin, arm body not
        rotated, top site on the parent, bottom site on the arm)."""
        m = self.model
        n = len(self.wheels)
        top = np.zeros((n, 3))
        bottom = np.zeros((n, 3))
        for k, w in enumerate(self.wheel_names):
            jnt = self._arm_jnt[k]
            arm = int(m.jnt_bodyid[jnt])
            top_site = m.site(f"strut_top_{w}").id
            bottom_site = m.site(f"strut_bottom_{w}").id
            ok = (m.jnt_type[jnt] == mujoco.mjtJoint.mjJNT_HINGE
                  and np.allclose(m.jnt_axis[jnt], (0, 1, 0)) and np.allclose(m.jnt_pos[jnt], 0)
                  and np.allclose(m.body_quat[arm], (1, 0, 0, 0))
                  and m.site_bodyid[top_site] == m.body_parentid[arm]
                  and m.site_bodyid[bottom_site] == arm and m.qpos0[m.jnt_qposadr[jnt]] == 0)
            if not ok:
                raise ValueError(f"strut_{w}: the gear kernel needs a y-axis hinge at the origin of "
                                 "an unrotated arm body, the strut top site on its parent and the "
                                 "bottom site on the arm")
            top[k] = m.site_pos[top_site] - m.body_pos[arm]
            bottom[k] = m.site_pos[bottom_site]
        return top, bottom

    # ------------------------------------------------------------------ set-up
    @property
    def aircraft_data(self):
        """The vehicle's force-model data (:func:`mjroll.aircraft_data.load_aircraft_data`)."""
        if self._aircraft_data is None:
            from mjroll.aircraft_data import load_aircraft_data

            self._aircraft_data = load_aircraft_data(self.spec.force_data)
        return self._aircraft_data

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

    def set_runway_friction(self, friction: float) -> None:
        """Set the tyre-runway friction coefficient [-]: the tyres' sliding friction in the
        contact and the anti-skid brake limit (0.05 to 1.5)."""
        value = float(friction)
        if not (math.isfinite(value) and 0.05 <= value <= 1.5):
            raise ValueError(f"runway_friction = {friction!r}: allowed 0.05 to 1.5 "
                             f"(dry {self.gear_data.runway.friction_dry}, wet "
                             f"{self.gear_data.runway.friction_wet})")
        for g in self._tire_geom:
            self.model.geom_friction[g, 0] = value
        self._params[_PA_RUNWAY_MU] = value

    @property
    def runway_friction(self) -> float:
        """Tyre-runway friction coefficient in use [-]."""
        return float(self._params[_PA_RUNWAY_MU])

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
        ``drop_height`` [m], with heading ``yaw`` [rad] (aerospace sense: > 0 nose right).
        Brakes off."""
        mujoco.mj_resetDataKeyframe(self.model, self.data, self._key_parked)
        q = self._root_qpos
        self.data.qpos[q] = x
        self.data.qpos[q + 1] = y
        self.data.qpos[q + 2] += drop_height
        if yaw:
            c, s = math.cos(-yaw / 2), math.sin(-yaw / 2)
            self.data.qpos[q + 3 : q + 7] = (c, 0.0, 0.0, s)
        self._clear_loads()
        self.refresh()
        self._warning_total = int(self._warning_view.sum())

    def refresh(self) -> None:
        """Recompute the gear parameters and MuJoCo's derived quantities (``mj_forward``) after
        the state was written directly (e.g. a new pose or velocity)."""
        mujoco.mj_kinematics(self.model, self.data)
        _gear_update(*self._gear_args)
        mujoco.mj_forward(self.model, self.data)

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
        """(n, 3) world positions of the wheel centres [m], rows in :attr:`wheel_names` order."""
        return self.data.site_xpos[self._wheel_site].copy()

    def wheel_heights(self) -> np.ndarray:
        """Height of each undeformed tyre's lowest point above the runway [m] (< 0: the tyre
        is deflected by that much)."""
        f = py_func(wheel_height)
        sx = self.data.site_xpos
        return np.array([f(sx, self._wheel_site[k], self._wheel_radius[k])
                         for k in range(len(self.wheels))])

    def tire_loads(self) -> np.ndarray:
        """Tyre normal loads [N], from the touch sensors."""
        return self.data.sensordata[self._touch_adr].copy()

    def strut_lengths(self) -> np.ndarray:
        """Strut (tendon) lengths [m]."""
        return self.data.ten_length[self._strut].copy()

    def strut_strokes(self) -> np.ndarray:
        """Strut compression from full extension [m] (0 = topped out), from qpos."""
        out = np.zeros(len(self.wheels))
        for k in range(len(self.wheels)):
            out[k] = strut_stroke(self.data.qpos[self._arm_qpos[k]], self._geometry[_GE_TOP, k],
                                  self._geometry[_GE_BOTTOM, k],
                                  self.gear.strut_extended_length[k])
        return out

    def strut_rates(self) -> np.ndarray:
        """Strut compression rates [m/s] (> 0 compressing), from qpos and qvel."""
        out = np.zeros(len(self.wheels))
        for k in range(len(self.wheels)):
            d1 = strut_kinematics(self.data.qpos[self._arm_qpos[k]],
                                  self._geometry[_GE_TOP, k], self._geometry[_GE_BOTTOM, k])[1]
            out[k] = -d1 * self.data.qvel[self._arm_dof[k]]
        return out

    def strut_forces(self) -> np.ndarray:
        """Gas-spring plus orifice force along each strut [N] (> 0 pushing it longer), at the
        current state; the seal friction (a constraint force) is not included."""
        strokes, rates = self.strut_strokes(), self.strut_rates()
        out = np.zeros(len(self.wheels))
        for k in range(len(self.wheels)):
            p = self._strut_params[k]
            out[k] = (strut_gas_force(min(strokes[k], p[_SP_STROKE]), p[_SP_AREA], p[_SP_VOLUME], p[_SP_PRELOAD],
                                      p[_SP_EXPONENT], self.gear_data.ambient_pressure)
                      + gear_laws.strut_orifice_force(rates[k], p[_SP_COMPRESSION],
                                                      p[_SP_REBOUND], p[_SP_RELIEF]))
        return out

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

        ``main_hub``/``tail_hub`` positions [m], the body->shaft rotations
        ``main_shaft``/``tail_shaft`` (the shaft frame is the hub site's frame), and ``sites``:
        the body-frame position [m] of every named site of the fuselage body (the lifting
        surfaces act at the sites their force data names), and ``mjcf``, the MJCF's file name.
        """
        def shaft(name):
            return quat_to_matrix(self.site_quat_body[name]).T.copy()

        m = self.model

        return {
            "main_hub": self.site_pos_body["main_rotor_hub"].copy(),
            "main_shaft": shaft("main_rotor_hub"),
            "tail_hub": self.site_pos_body["tail_rotor_hub"].copy(),
            "tail_shaft": shaft("tail_rotor_hub"),
            "sites": {m.site(i).name: m.site_pos[i].copy() for i in range(m.nsite)
                      if m.site_bodyid[i] == self.fuselage_id and m.site(i).name},
            "mjcf": self.spec.mjcf.name,   # for the message naming a missing site
        }

    def extended_gear(self) -> dict:
        """The airborne gear pose (struts fully extended), in body axes.

        Found once by bisection on each trailing-arm angle until the strut tendon reaches its
        full-extension length (its upper range limit), on a scratch copy of the data. Returns
        ``wheels`` (n, 3) wheel-centre positions [m], ``arm_angles`` (n,) [rad] and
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
        angles = np.zeros(len(self.wheels))
        for k in range(len(self.wheels)):
            adr = int(self._arm_qpos[k])
            target = float(self.gear.strut_extended_length[k])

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

    def set_ground_speed(self, speed: float) -> None:
        """Give the aircraft a ground speed [m/s] along its heading on the runway, wheels
        rolling (the state is written directly; call before stepping)."""
        r = self.rotation()
        heading = np.array([r[0, 0], r[1, 0], 0.0])
        heading /= np.linalg.norm(heading)
        v = self._root_dof
        self.data.qvel[v:v + 3] = speed * heading
        for k in range(len(self.wheels)):
            self.data.qvel[self._wheel_dof[k]] = -speed / self.gear.tire_radius[k]
        self.refresh()

    def _clear_loads(self) -> None:
        """Zero the accumulated wrench, the brakes, the peak loads and strokes, and MuJoCo's
        applied forces (a new start: reset or a drop test)."""
        self._force_body[:] = 0.0
        self._moment_body[:] = 0.0
        self.brake_command[:] = 0.0
        self._brake_deflection[:] = 0.0
        self.peak_tire_loads[:] = 0.0
        self.peak_strut_strokes[:] = 0.0
        self.data.xfrc_applied[:] = 0.0
        self.data.qfrc_applied[:] = 0.0

    def set_drop(self, sink_rate: float, clearance: float = 0.001, lift: float = 0.0) -> None:
        """Start a drop test: gear fully extended, level in the attitude in which all the
        tyres touch at once (14 CFR 29.479(a)(1)), the lowest tyre ``clearance`` [m] above the
        runway, falling so that the tyres meet the runway at ``sink_rate`` [m/s] under
        gravity less a constant ``lift`` [N] (the caller applies that lift each step, e.g.
        the rotor lift of 14 CFR 29.473(a) at the CG)."""
        m, d = self.model, self.data
        mujoco.mj_resetDataKeyframe(m, d, self._key_parked)
        self._clear_loads()
        gear = self.extended_gear()
        self.set_arm_angles(gear["arm_angles"])
        wheels = gear["wheels"]
        # Pitch (nose up > 0) that puts the main and tail tyre bottoms level.
        # (the mean of the main wheels' and of the others')
        bottoms = wheels[:, 2] - self._wheel_radius
        main = self.main_wheels
        x_main, z_main = np.mean(wheels[main, 0]), np.mean(bottoms[main])
        x_tail, z_tail = np.mean(wheels[~main, 0]), np.mean(bottoms[~main])
        # (the other wheels may be behind the mains, a tail wheel, or ahead, a nose wheel)
        if x_main > x_tail:
            pitch = math.atan2(z_tail - z_main, x_main - x_tail)
        else:
            pitch = math.atan2(z_main - z_tail, x_tail - x_main)
        q = self._root_qpos
        d.qpos[q + 3:q + 7] = (math.cos(pitch / 2), 0.0, -math.sin(pitch / 2), 0.0)
        rot = self.rotation()
        lowest = min(float(rot[2] @ wheels[k]) - self._wheel_radius[k]
                     for k in range(len(self.wheels)))
        d.qpos[q + 2] = clearance - lowest
        g = -float(m.opt.gravity[2])
        accel = g - lift / self.gross_mass
        d.qvel[:] = 0.0
        d.qvel[self._root_dof + 2] = -math.sqrt(sink_rate ** 2 + 2.0 * accel * clearance)
        self.refresh()
        self._warning_total = int(self._warning_view.sum())

    def set_arm_angles(self, angles) -> None:
        """Set the trailing-arm angles [rad], :attr:`wheel_names` order (e.g. :meth:`extended_gear` for a flight start)."""
        for k in range(len(self.wheels)):
            self.data.qpos[self._arm_qpos[k]] = angles[k]

    @property
    def tire_radii(self) -> np.ndarray:
        """Undeformed tyre radii [m], :attr:`wheel_names` order."""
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
        """Apply the accumulated wrench and the gear (struts, brakes, rolling resistance),
        advance one time step, and raise :class:`SimulationError` on a MuJoCo warning or a
        non-finite state.

        The wrench flush (body -> world with R(q) from qpos) and the gear update are one
        compiled kernel, :func:`pre_step`; the check after the step is another."""
        pre_step(*self._pre_args)
        mujoco.mj_step(self.model, self.data)
        code, total = post_step(self._warning_view, self._warning_total, *self._post_args)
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
