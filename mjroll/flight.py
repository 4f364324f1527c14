"""The flying aircraft: MuJoCo vehicle + force model + engines + wind, stepped together.

Rotor speed: the rotors turn at ``rotor_speed`` (fraction of 100 % Nr) with
``I_R Omega dOmega/dt = P_delivered - P_rotors`` (``I_R`` from the blade data,
:func:`mjroll.aircraft_data.drive_inertias`); the airframe feels the mast torques, aerodynamic torque
plus ``I dOmega/dt`` of each rotor, not the aerodynamic torque alone; the governor asks the engines for the rotors'
power plus ``I_R Omega0^2 nr (1 - nr) / tau_gov`` (restoring 100 % Nr), and the engines deliver
what they can (:mod:`mjroll.engine`). When the power needed exceeds what is available (after an
engine failure, before the pilot has lowered the collective) the rotor droops and its thrust
falls with Omega^2: the transient energy comes from the rotor's kinetic energy.

:class:`Flight` is what the simulation loop drives once the rotors turn. Each step,
:meth:`Flight.apply_forces` reads the free joint straight from ``qpos``/``qvel`` (never the
stale ``xmat``), evaluates the fused force kernel (:func:`mjroll.forces.flight_wrench`) for the
current :class:`~mjroll.types.Controls`, adds the wrench to the vehicle's accumulator and steps
the engines with the rotor shaft powers; then the caller runs ``vehicle.step()``. The forces
are held over the RK4 stages of the step (zero-order hold).

Wind: a steady wind over the runway (``environment.wind_speed``, ``wind_from``); the force
model sees the velocity relative to the air. Runway slope: the world frame is the runway's,
so a slope tilts gravity in it (``build_vehicle`` sets ``model.opt.gravity``); heights and
climb rates are then relative to the runway surface.

:meth:`Flight.observe` fills an :class:`~mjroll.types.Observation` for the pilot, and
:meth:`Flight.start_in_trim` places the aircraft airborne in a steady trim (gear extended).

Layer 6 (with :mod:`mjroll.sim`): imports the force models, the vehicle and the trim.
"""

from __future__ import annotations

import math

import numpy as np

from mjroll._jit import njit, py_func
from mjroll.engine import ES_ROTOR_POWER_DELIVERED, Engine, engine_step, torque_gauge
from mjroll.forces import CT_COLLECTIVE, CT_LATERAL, CT_LONGITUDINAL, CT_PEDAL, G_S_MAIN, G_S_TAIL, OUT_MAIN_A1, OUT_MAIN_B1, OUT_MAIN_POWER, OUT_TAIL_POWER, ST_OMEGA_MAIN, ST_OMEGA_TAIL, ST_RHO, ST_Z, ForceModel, flight_wrench
from mjroll.aircraft_data import AircraftData, drive_inertias
from mjroll.frames import euler_from_rotation, quat_from_euler, rotation_entries
from mjroll.layout import CONTROLS, FLIGHT_INDEX, FLIGHT_PARAMS, FLIGHT_STATE, OBSERVATION
from mjroll.types import (
    K_BRAKE, K_COLLECTIVE, K_LATERAL, K_LONGITUDINAL, K_PEDAL, O_ACCEL,
    O_AIRSPEED, O_CLIMB_RATE, O_DISC_TILT, O_DT, O_GROUND_SPEED, O_LATERAL_SPEED, O_ON_GROUND,
    O_PITCH, O_PITCH_RATE, O_ROLL, O_ROLL_RATE, O_ROTOR_SPEED, O_TAS, O_TIME, O_TORQUE,
    O_TORQUE_AVAILABLE, O_WEIGHT_ON_WHEELS, O_WHEEL_MAIN, O_WHEEL_MIN, O_WHEEL_TAIL, O_X, O_Y,
    O_YAW, O_YAW_RATE, Controls, Observation, controls_to_array, obs_to_dataclass,
)
from mjroll.gear_kernel import wheel_height
from mjroll.vehicle import Vehicle

__all__ = ["flight_forces", "flight_observe", "wind_vector", "Flight"]

# Packed arrays of the flight kernels (shared with the compiled loop, mjroll.loop), declared in
# mjroll.layout: fp[FP_*] the constants of the drive, the pilot's view and the wind
# (FLIGHT_PARAMS); fs[FS_*] the rotor speed [-], its lowest value [-], the last ground speed
# [m/s] and the filtered acceleration [m/s^2] of the pilot's view (1.0 in FS_HAS_PREV once it
# has one) (FLIGHT_STATE); fi[FI_*] (int) wheel sites, touch-sensor addresses, free-joint
# qpos and dof addresses (FLIGHT_INDEX).
globals().update(FLIGHT_PARAMS.constants())
globals().update(FLIGHT_STATE.constants())
globals().update(FLIGHT_INDEX.constants())


@njit
def flight_forces(ctl, brakes, fm_state, fm_controls, fp, fs, ep, es, moment_acc, out, fw):
    """One step of :meth:`Flight.apply_forces` on packed arrays: the controls to the force
    model, the fused force kernel (``fw``: the arguments of
    :func:`mjroll.forces.flight_wrench`), the engines and the rotor speed."""
    for j in range(brakes.shape[0]):   # every braked wheel gets the pilot's one command
        brakes[j] = ctl[K_BRAKE]
    fm_controls[CT_COLLECTIVE] = ctl[K_COLLECTIVE]
    fm_controls[CT_LONGITUDINAL] = ctl[K_LONGITUDINAL]
    fm_controls[CT_LATERAL] = ctl[K_LATERAL]
    fm_controls[CT_PEDAL] = ctl[K_PEDAL]
    nr = fs[FS_NR]
    fm_state[ST_OMEGA_MAIN] = fp[FP_OMEGA_MAIN] * nr
    fm_state[ST_OMEGA_TAIL] = fp[FP_OMEGA_TAIL] * nr
    flight_wrench(*fw)
    p_rotors = out[OUT_MAIN_POWER] + out[OUT_TAIL_POWER]
    # governor: ask for the rotors' power plus what restores 100 % Nr within its time
    # constant; the engines deliver what they can (mjroll.engine)
    kinetic = fp[FP_KINETIC]
    demand = p_rotors + kinetic * nr * (1.0 - nr) * fp[FP_GOVERNOR_RATE]
    dt = fp[FP_DT]
    engine_step(ep, es, dt, demand if demand > 0.0 else 0.0, 0.0, nr)
    # I Omega dOmega/dt = delivered - absorbed  (in Nr fractions: I Omega0^2 nr dnr/dt)
    nr_dot = (es[ES_ROTOR_POWER_DELIVERED] - p_rotors) / (kinetic * nr)
    moment_acc[0] += fp[FP_MAST] * nr_dot
    moment_acc[1] += fp[FP_MAST + 1] * nr_dot
    moment_acc[2] += fp[FP_MAST + 2] * nr_dot
    nr += nr_dot * dt
    if nr < 0.05:
        nr = 0.05
    fs[FS_NR] = nr
    if nr < fs[FS_MIN_NR] or fs[FS_MIN_NR] == 0.0:
        fs[FS_MIN_NR] = nr


@njit
def flight_observe(obs, t, x0, y0, qpos, qvel, out, fp, fs, fi, site_xpos, sensordata, ep, es,
                   wheel_site, touch, radii, wheel_main):
    """Fill the packed observation from the state after a physics step (see
    :meth:`Flight.observe`). The wheels (any number): their MuJoCo site ids ``wheel_site``,
    touch-sensor addresses ``touch``, tyre radii ``radii`` [m] and ``wheel_main`` (1 for a
    wheel of role ``main``, else 0); ``wheel_height_main`` is the lowest main wheel's height,
    ``wheel_height_tail`` the lowest of the others'."""
    rq, rv = fi[FI_RQ], fi[FI_RV]
    x, y = qpos[rq], qpos[rq + 1]
    vx, vy, vz = qvel[rv], qvel[rv + 1], qvel[rv + 2]
    p, qq, r = qvel[rv + 3], qvel[rv + 4], qvel[rv + 5]
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_entries(qpos, rq + 3)
    roll, pitch, yaw = euler_from_rotation(r00, r10, r20, r21, r22)
    obs[O_PITCH] = pitch
    # the main rotor's tip-path plane: its normal (-a1, -b1, 1) in shaft axes (a1 > 0 tilts
    # the disc back, b1 > 0 toward -y_s; mjroll.rotor), to body, then to the runway frame
    a1, b1 = out[OUT_MAIN_A1], out[OUT_MAIN_B1]
    s = FP_SHAFT
    nbx = -a1 * fp[s] - b1 * fp[s + 3] + fp[s + 6]
    nby = -a1 * fp[s + 1] - b1 * fp[s + 4] + fp[s + 7]
    nbz = -a1 * fp[s + 2] - b1 * fp[s + 5] + fp[s + 8]
    obs[O_DISC_TILT] = math.atan2(r00 * nbx + r01 * nby + r02 * nbz,
                                  r20 * nbx + r21 * nby + r22 * nbz)
    obs[O_ROLL] = roll
    obs[O_YAW] = yaw
    obs[O_ROLL_RATE] = p
    obs[O_PITCH_RATE] = -qq
    obs[O_YAW_RATE] = -r
    ax, ay, az = vx - fp[FP_WIND], vy - fp[FP_WIND + 1], vz - fp[FP_WIND + 2]
    obs[O_TAS] = math.sqrt(ax * ax + ay * ay + az * az)
    obs[O_AIRSPEED] = r00 * ax + r10 * ay + r20 * az
    obs[O_GROUND_SPEED] = vx
    obs[O_CLIMB_RATE] = vz
    obs[O_LATERAL_SPEED] = -vy
    dt = fp[FP_DT]
    obs[O_TIME] = t
    obs[O_DT] = dt
    obs[O_X] = x - x0
    obs[O_Y] = y - y0
    if fs[FS_HAS_PREV] != 0.0:
        raw = (vx - fs[FS_PREV_VX]) / dt
        fs[FS_ACCEL] += (raw - fs[FS_ACCEL]) * (dt / 0.2)
    fs[FS_PREV_VX] = vx
    fs[FS_HAS_PREV] = 1.0
    obs[O_ACCEL] = fs[FS_ACCEL]
    hm = math.inf
    ht = math.inf
    load = 0.0
    for k in range(wheel_site.shape[0]):
        h = wheel_height(site_xpos, wheel_site[k], radii[k])
        if wheel_main[k] != 0:
            if h < hm:
                hm = h
        elif h < ht:
            ht = h
        load += sensordata[touch[k]]
    obs[O_WHEEL_MAIN] = hm
    obs[O_WHEEL_TAIL] = ht
    obs[O_WHEEL_MIN] = hm if hm < ht else ht
    obs[O_ON_GROUND] = 1.0 if load > 0.0 else 0.0
    obs[O_WEIGHT_ON_WHEELS] = load * fp[FP_INV_WEIGHT]
    nr = fs[FS_NR]
    obs[O_TORQUE], obs[O_TORQUE_AVAILABLE] = torque_gauge(ep, es, nr)
    obs[O_ROTOR_SPEED] = nr


def wind_vector(wind_speed: float, wind_from: float) -> np.ndarray:
    """World-frame wind velocity [m/s]: ``wind_from`` 0 = headwind (air moving toward -x),
    +pi/2 = from the left (air moving toward -y)."""
    return np.array([-wind_speed * math.cos(wind_from), -wind_speed * math.sin(wind_from), 0.0])


class Flight:
    """Vehicle, force model, engines and wind of one run.

    Parameters
    ----------
    vehicle : Vehicle
    environment : EnvironmentConfig
        Ambient conditions (density, pressure, temperature for the engines) and wind.
    data : AircraftData, optional
        Force-model data; default the vehicle's.
    """

    def __init__(self, vehicle: Vehicle, environment, data: AircraftData | None = None):
        self.vehicle = vehicle
        self.data = data if data is not None else vehicle.aircraft_data
        self.model = ForceModel(self.data, vehicle.force_geometry())
        self.environment = environment
        self.atmosphere = environment.atmosphere()
        self.engine = Engine(self.data.engine, self.atmosphere.pressure,
                             self.atmosphere.temperature)
        self.wind = wind_vector(environment.wind_speed, environment.wind_from)
        st = self.model.state
        st[ST_RHO] = self.atmosphere.density
        st[ST_OMEGA_MAIN] = self.data.main_rotor.omega_nominal
        st[ST_OMEGA_TAIL] = self.data.tail_rotor.omega_nominal
        self.controls = Controls()
        self.dt = vehicle.timestep
        # rotor speed (fraction of 100 % Nr) and the drive
        drive = self.data.drive
        self.omega_main = self.data.main_rotor.omega_nominal
        self.omega_tail = self.data.tail_rotor.omega_nominal
        i_main, i_tail, i_total = drive_inertias(self.data.main_rotor, self.data.tail_rotor, drive)
        self.rotor_inertia = i_total
        # shaft (mast) torque = aerodynamic torque + I dOmega/dt: during an Nr transient the
        # airframe feels the mast torque, not the rotor's aerodynamic torque; the kernel applies
        # the aerodynamic one (M_z ~ -Q along each shaft), so the difference -I dOmega/dt is
        # added along the shafts, per unit dnr/dt [N m s]
        g = self.model.geometry
        zm = g[G_S_MAIN + 6:G_S_MAIN + 9]
        zt = g[G_S_TAIL + 6:G_S_TAIL + 9]
        km = -i_main * self.omega_main
        kt = -i_tail * self.omega_tail
        fp = self.fp = FLIGHT_PARAMS.zeros()
        fp[FP_OMEGA_MAIN], fp[FP_OMEGA_TAIL] = self.omega_main, self.omega_tail
        fp[FP_KINETIC] = i_total * self.omega_main ** 2  # I Omega0^2 [J]
        fp[FP_GOVERNOR_RATE] = 1.0 / drive.governor_time_constant
        fp[FP_MAST:FP_MAST + 3] = [km * zm[i] + kt * zt[i] for i in range(3)]
        fp[FP_DT] = self.dt
        fp[FP_SHAFT:FP_SHAFT + 9] = g[G_S_MAIN:G_S_MAIN + 9]  # body->shaft rows
        fp[FP_WIND:FP_WIND + 3] = self.wind
        fp[FP_INV_WEIGHT] = 1.0 / vehicle.weight
        self.fs = FLIGHT_STATE.zeros()
        self.fs[FS_NR] = 1.0
        self.fi = FLIGHT_INDEX.zeros()
        vk = vehicle.kernels()
        self.fi[FI_RQ], self.fi[FI_RV] = vk.root_qpos, vk.root_dof
        d = vehicle.data
        m = self.model
        self.wrench_args = (d.qpos, d.qvel, vk.root_qpos, vk.root_dof, self.wind,
                            m.state, m.controls, m.geometry, m.p_main, m.p_tail, m.p_fus,
                            m.p_dl, m.p_surf, m.p_wake, m.p_tf, m.scratch, m.out,
                            m.surface_out, vk.force_body, vk.moment_body)
        self.ctl = CONTROLS.zeros()
        self.obs = OBSERVATION.zeros()
        self.out = m.out
        # one tuple for the force kernel: the same arrays the compiled loop steps
        self.forces_args = (self.ctl, vehicle.brake_command, m.state, m.controls, self.fp,
                            self.fs, self.engine.p, self.engine.s, vk.moment_body, m.out,
                            self.wrench_args)
        self.observe_args = (d.qpos, d.qvel, m.out, self.fp, self.fs, self.fi, d.site_xpos,
                             d.sensordata, self.engine.p, self.engine.s, vk.wheel_sites,
                             vk.touch_adr, vk.wheel_radii, vk.wheel_main)

    @property
    def rotor_speed(self) -> float:
        """[-] rotor speed, fraction of 100 % Nr."""
        return float(self.fs[FS_NR])

    @rotor_speed.setter
    def rotor_speed(self, value: float) -> None:
        self.fs[FS_NR] = value

    @property
    def min_rotor_speed(self) -> float:
        """[-] lowest rotor speed so far (0 before the first step)."""
        return float(self.fs[FS_MIN_NR])

    @min_rotor_speed.setter
    def min_rotor_speed(self, value: float) -> None:
        self.fs[FS_MIN_NR] = value

    @property
    def _kinetic_scale(self) -> float:
        return float(self.fp[FP_KINETIC])

    # ------------------------------------------------------------------ stepping
    def apply_forces(self) -> None:
        """Evaluate the force model for the current controls and queue the wrench; step the
        engines with this step's rotor powers. Call before ``vehicle.step()``
        (:func:`flight_forces`)."""
        controls_to_array(self.controls, self.ctl)
        flight_forces(*self.forces_args)

    def prime(self) -> None:
        """Evaluate the forces once without applying them or advancing the engines' clocks,
        so that the first history sample shows the initial rotor state and torque."""
        args = list(self.wrench_args)
        args[-2] = np.zeros(3)
        args[-1] = np.zeros(3)
        ctl, c = self.model.controls, self.controls
        ctl[CT_COLLECTIVE], ctl[CT_LONGITUDINAL] = c.collective, c.longitudinal
        ctl[CT_LATERAL], ctl[CT_PEDAL] = c.lateral, c.pedal
        st = self.model.state
        st[ST_OMEGA_MAIN] = self.omega_main * self.rotor_speed
        st[ST_OMEGA_TAIL] = self.omega_tail * self.rotor_speed
        flight_wrench(*args)
        self.engine.step(0.0, self.out[OUT_MAIN_POWER] + self.out[OUT_TAIL_POWER], 0.0,
                         self.rotor_speed)

    # ------------------------------------------------------------------ pilot's view
    def observe(self, obs: Observation, t: float, x0: float, y0: float) -> None:
        """Update ``obs`` in place from the current state (after ``vehicle.step()``;
        :func:`flight_observe` into the packed observation ``self.obs``, then copied)."""
        py_func(flight_observe)(self.obs, float(t), float(x0), float(y0), *self.observe_args)
        obs_to_dataclass(self.obs, obs)

    # ------------------------------------------------------------------ airborne start
    def start_in_trim(self, airspeed: float, wheel_height: float, x: float = 0.0):
        """Place the aircraft airborne in the level trim at true airspeed [m/s] and wheel
        height [m], heading down the runway, gear extended; set the controls to the trim.
        Returns the :class:`~mjroll.trim.TrimResult` (raises ``TrimFailure`` if none)."""
        from mjroll.trim import Trimmer, TrimFailure

        veh = self.vehicle
        trimmer = Trimmer(veh.gross_mass, self.environment.pressure_altitude,
                          self.environment.temperature, data=self.data, vehicle=veh)
        res = trimmer.trim(airspeed, 0.0, wheel_height)
        if not res.trimmed:
            raise TrimFailure(f"no level trim at {airspeed:.2f} m/s (residual {res.residual:.1e})")
        gear = veh.extended_gear()
        rot_quat = quat_from_euler(res.roll, res.pitch, 0.0)
        d = veh.data
        vk = veh.kernels()
        rq, rv = vk.root_qpos, vk.root_dof
        trimmer.set_state(res.unknowns, airspeed, 0.0, wheel_height)
        z_cg = float(trimmer.model.state[ST_Z])
        veh.reset(x=x)
        veh.set_arm_angles(gear["arm_angles"])
        d.qpos[rq:rq + 3] = (x, 0.0, z_cg)
        d.qpos[rq + 3:rq + 7] = rot_quat
        d.qvel[:] = 0.0
        d.qvel[rv:rv + 3] = np.array([airspeed, 0.0, 0.0]) + self.wind
        import mujoco

        mujoco.mj_forward(veh.model, d)
        c = self.controls
        c.collective, c.longitudinal = res.collective, res.longitudinal_cyclic
        c.lateral, c.pedal = res.lateral_cyclic, res.pedal
        self.model.reset_inflow()
        return res
