"""The whole external force model of one step: both rotors, airframe, in one fused kernel.

:func:`vehicle_wrench` is a numba kernel that takes the rigid-body state relative to the air and
the four controls and returns the total rotor and aerodynamic force and moment on the fuselage
(body axes, about the CG) plus diagnostics (rotor powers, thrust, inflow, flapping, download,
surface loads). It calls the kernels of :mod:`mjroll.rotor` and :mod:`mjroll.aero`; nothing here
allocates. Gravity, gear and tyre forces are MuJoCo's. The engines (:mod:`mjroll.engine`) take
the rotor powers from the diagnostics; rotor speed is constant (100 % Nr) in this version, so the
engine does not feed back into the forces.

:class:`ForceModel` holds the parameter arrays (built from a vehicle's ``forces.yaml`` by
:func:`load_aircraft_data`), the geometry (body-frame site positions and shaft orientations,
passed in by the caller: they come from the MJCF through :class:`mjroll.vehicle.Vehicle`), and
preallocated state, control, scratch and output arrays. ``ForceModel.evaluate()`` runs the kernel
on whatever the caller wrote into ``state`` and ``controls``.

Frames and conventions
----------------------
- Body axes x forward, y left, z up, origin at the CG (the fuselage body origin).
- ``state[ST_U:ST_W+1]`` is the CG velocity **relative to the air** in body axes
  (``v_cg - wind``); the relative wind at a point is ``-(v_rel + omega x r)`` plus any rotor wake.
- Each rotor's shaft frame comes from its MJCF site (``main_rotor_hub``: z up the shaft, tilted
  5 deg forward; ``tail_rotor_hub``: z to the right, so positive thrust points to starboard).
  ``geometry`` holds the body->shaft rotation ``S`` (rows = shaft axes in body coordinates).
- Controls (all blade pitch angles, [rad]):
  ``CT_COLLECTIVE`` main-rotor collective at 0.75 R; ``CT_LONGITUDINAL`` cyclic B1 (> 0 tilts
  the disc forward: stick forward); ``CT_LATERAL`` cyclic A1 (> 0 tilts the disc to starboard:
  stick right); ``CT_PEDAL`` tail-rotor collective at 0.75 R (> 0: more thrust to starboard,
  nose left). The kernel converts 0.75 R pitch to the shaft-axis value ``theta0`` of the rotor
  kernel with the twist.

What acts where
---------------
- Main rotor: hub force and moment (shaft axes) at ``main_rotor_hub``; ground effect from the
  hub height above the runway (``state[ST_Z]`` plus the rotated hub offset), with the model the
  data file names (``main_rotor.ground_effect_model``: ``cheeseman_bennett_1955``,
  ``hayden_1976`` or ``none``; the kernel reads it as a number in the rotor parameters).
- Tail rotor: hub loads at ``tail_rotor_hub``, no ground effect; its thrust and power are
  corrected for the fin blockage (:func:`mjroll.rotor.tail_rotor_fin_correction`). The fin then
  sees the free stream and the main-rotor wake only: the blockage factor already holds the load
  that the tail-rotor flow puts on the fin, so adding that flow to the fin would count it twice.
  The wake factor at the fin is reported (``OUT_TR_FIN_WAKE``) for information.
- Fuselage (ADS-10 form) at the CG, free stream only; download of the main-rotor wake on the
  fuselage and stub wings along ``-z_shaft`` at the download centroid below the hub.
- Lifting surfaces: the data file's ``surfaces`` mapping, any number of them (none included),
  each at the MJCF site it names (:class:`mjroll.surfaces.LiftingSurface`). A surface
  ``in_main_rotor_wake`` sees the free stream plus the main-rotor wake from the
  skewed-cylinder model (the AH-64A's stabilator and fin); one that is not sees the free
  stream only (its stub wing: its wake load is part of the download). The wake skews away from
  the hub-plane velocity (so sideslip turns the wake sideways); a surface with a ``schedule``
  adds the incidence scheduled on the calibrated airspeed ``TAS sqrt(rho/rho0)``; a surface
  with ``ground_effect`` feels the runway through its height above it.

Symbols: theta (blade pitch), A1/B1 (cyclic), v_i (induced velocity), chi (wake skew),
K_G (ground-effect factor), S (body->shaft rotation), r (site position from the CG).
"""

from __future__ import annotations

import math

import numpy as np

from mjroll._jit import njit
from mjroll.aircraft_data import AircraftData, check_surface_sites
from mjroll.frames import rotation_entries
from mjroll.aero import DL_DEPTH, DL_OUT_FORCE, DL_OUT_SIZE, FUS_OUT_SIZE, download_force, fuselage_force
from mjroll.surfaces import (
    SCH_NPARAM, SF_OUT_ALPHA, SF_OUT_SIZE, WK_OUT_SIZE, WK_OUT_VZ, stabilator_incidence,
    surface_force, wake_velocity,
)
from mjroll.rotor import (
    OUT_A0, OUT_A1, OUT_B1, OUT_CHI, OUT_CT, OUT_FX, OUT_FY, OUT_FZ, OUT_KG, OUT_LAMBDA_I,
    OUT_MU, OUT_MX, OUT_MY, OUT_MZ, OUT_POWER, OUT_SIZE, OUT_T, OUT_VI, P_RADIUS, P_TWIST,
    rotor_kernel, tail_rotor_fin_correction,
)

RHO0 = 1.225  # [kg/m^3] ISA sea-level density (calibrated airspeed)

# --------------------------------------------------------------------------- packed arrays
# Declared in mjroll.layout (each field's unit and meaning is there): the state ST_* (CG
# velocity relative to the air and body rates in body axes, CG height, world z of the body
# axes, density, rotor speeds, inflow warm starts), the controls CT_*, the geometry G_* (hub
# positions and body->shaft rotations), the tail-rotor/fin parameters TF_*, the outputs OUT_*
# (total force and moment, rotor powers, thrust, inflow, flapping, download), and one row per
# lifting surface in and out (SURFACE: SF_*, SURFACE_OUT: SO_*).
from mjroll.layout import (  # noqa: E402
    FORCE_CONTROLS, FORCE_GEOMETRY, FORCE_OUT, FORCE_STATE, SURFACE, SURFACE_OUT, TAIL_FIN,
)

globals().update(FORCE_STATE.constants())
globals().update(SURFACE.constants())
globals().update(SURFACE_OUT.constants())
globals().update(FORCE_CONTROLS.constants())
globals().update(FORCE_GEOMETRY.constants())
globals().update(TAIL_FIN.constants())
globals().update(FORCE_OUT.constants())

SCRATCH_SIZE = 2 * OUT_SIZE + FUS_OUT_SIZE + DL_OUT_SIZE + SF_OUT_SIZE + WK_OUT_SIZE


@njit
def _rot_to_body(s, o, x, y, z):
    """S^T (x, y, z): shaft -> body with the row-major S at offset o of array s."""
    bx = s[o + 0] * x + s[o + 3] * y + s[o + 6] * z
    by = s[o + 1] * x + s[o + 4] * y + s[o + 7] * z
    bz = s[o + 2] * x + s[o + 5] * y + s[o + 8] * z
    return bx, by, bz


@njit
def _rot_to_shaft(s, o, x, y, z):
    """S (x, y, z): body -> shaft."""
    sx = s[o + 0] * x + s[o + 1] * y + s[o + 2] * z
    sy = s[o + 3] * x + s[o + 4] * y + s[o + 5] * z
    sz = s[o + 6] * x + s[o + 7] * y + s[o + 8] * z
    return sx, sy, sz


@njit
def _point_air_velocity(st, rx, ry, rz):
    """Velocity of a body point relative to the air, body axes: v_rel + omega x r."""
    p, q, r = st[ST_P], st[ST_Q], st[ST_R]
    return (st[ST_U] + q * rz - r * ry,
            st[ST_V] + r * rx - p * rz,
            st[ST_W] + p * ry - q * rx)


@njit
def _height(st, rx, ry, rz):
    """Height of a body point above the runway [m]."""
    return st[ST_Z] + st[ST_R20] * rx + st[ST_R21] * ry + st[ST_R22] * rz


@njit
def _add(out, rx, ry, rz, fx, fy, fz, mx, my, mz):
    """Accumulate a force at body point r and a moment into the total about the CG."""
    out[OUT_FORCE] += fx
    out[OUT_FORCE + 1] += fy
    out[OUT_FORCE + 2] += fz
    out[OUT_MOMENT] += ry * fz - rz * fy + mx
    out[OUT_MOMENT + 1] += rz * fx - rx * fz + my
    out[OUT_MOMENT + 2] += rx * fy - ry * fx + mz


@njit(cache=True)
def vehicle_wrench(st, ctl, geo, p_main, p_tail, p_fus, p_dl, p_surf, p_wake, p_tf, scratch, out,
                   sout):
    """Total rotor + airframe wrench on the fuselage for one step; writes ``out`` in place.

    Parameters
    ----------
    st : float64[ST_SIZE]
        State (see ST_*). ``st[ST_LAMI_MAIN]``/``st[ST_LAMI_TAIL]`` are read as the inflow
        warm start and overwritten with the converged values.
    ctl : float64[CT_SIZE]
        Controls [rad] (see CT_*).
    geo : float64[G_SIZE]
        Geometry (see G_*).
    p_main, p_tail : float64[P_SIZE]
        Rotor parameters (``RotorParams.to_array()``).
    p_fus, p_dl, p_wake : float64 arrays
        Fuselage, download and wake parameter arrays (:mod:`mjroll.aero`,
        :mod:`mjroll.surfaces`).
    p_surf : float64[n_surfaces, SF_SIZE]
        One :data:`mjroll.layout.SURFACE` row per lifting surface (``LiftingSurface.row``);
        any number of rows, none included.
    p_tf : float64[TF_SIZE]
        Tail-rotor / fin interaction parameters.
    scratch : float64[SCRATCH_SIZE]
        Work space.
    out : float64[OUT_SIZE_TOTAL]
        Force and moment (body, about the CG) and diagnostics (see OUT_*).
    sout : float64[n_surfaces, SO_SIZE]
        Each surface's loads at its aerodynamic centre and its angles (see SO_*).
    """
    for i in range(OUT_SIZE_TOTAL):
        out[i] = 0.0
    rho = st[ST_RHO]
    o_m = 0
    o_t = o_m + OUT_SIZE
    o_f = o_t + OUT_SIZE
    o_d = o_f + FUS_OUT_SIZE
    o_s = o_d + DL_OUT_SIZE
    o_k = o_s + SF_OUT_SIZE
    rm = scratch[o_m:o_t]
    rt = scratch[o_t:o_f]
    fo = scratch[o_f:o_d]
    do = scratch[o_d:o_s]
    so = scratch[o_s:o_k]
    ko = scratch[o_k:o_k + WK_OUT_SIZE]

    # ---------------------------------------------------------------- main rotor
    hx, hy, hz = geo[G_HUB_MAIN], geo[G_HUB_MAIN + 1], geo[G_HUB_MAIN + 2]
    vx, vy, vz = _point_air_velocity(st, hx, hy, hz)
    us, vs, ws = _rot_to_shaft(geo, G_S_MAIN, vx, vy, vz)
    ps, qs, rs = _rot_to_shaft(geo, G_S_MAIN, st[ST_P], st[ST_Q], st[ST_R])
    hub_h = _height(st, hx, hy, hz)
    theta0 = ctl[CT_COLLECTIVE] - 0.75 * p_main[P_TWIST]
    rotor_kernel(p_main, us, vs, ws, ps, qs, rs, theta0, ctl[CT_LATERAL], ctl[CT_LONGITUDINAL],
                 rho, st[ST_OMEGA_MAIN], hub_h, st[ST_LAMI_MAIN], rm)
    st[ST_LAMI_MAIN] = rm[OUT_LAMBDA_I]
    fx, fy, fz = _rot_to_body(geo, G_S_MAIN, rm[OUT_FX], rm[OUT_FY], rm[OUT_FZ])
    mx, my, mz = _rot_to_body(geo, G_S_MAIN, rm[OUT_MX], rm[OUT_MY], rm[OUT_MZ])
    _add(out, hx, hy, hz, fx, fy, fz, mx, my, mz)
    out[OUT_MAIN_MOMENT] = mx
    out[OUT_MAIN_MOMENT + 1] = my
    out[OUT_MAIN_MOMENT + 2] = mz
    v_i = rm[OUT_VI]
    chi = rm[OUT_CHI]
    radius = p_main[P_RADIUS]

    # download: along -z_shaft at the centroid below the hub
    download_force(v_i, chi, rho, radius, p_dl, do)
    dfx, dfy, dfz = _rot_to_body(geo, G_S_MAIN, 0.0, 0.0, -do[DL_OUT_FORCE])
    depth = p_dl[DL_DEPTH]
    cx, cy, cz = _rot_to_body(geo, G_S_MAIN, 0.0, 0.0, -depth)
    _add(out, hx + cx, hy + cy, hz + cz, dfx, dfy, dfz, 0.0, 0.0, 0.0)

    # wake direction in the hub plane (the wake trails opposite to the hub motion)
    vin = math.sqrt(us * us + vs * vs)
    if vin > 1e-6:
        cw = us / vin
        sw = vs / vin
    else:
        cw = 1.0
        sw = 0.0

    # ---------------------------------------------------------------- tail rotor
    tx, ty, tz = geo[G_HUB_TAIL], geo[G_HUB_TAIL + 1], geo[G_HUB_TAIL + 2]
    vx, vy, vz = _point_air_velocity(st, tx, ty, tz)
    ut, vt, wt = _rot_to_shaft(geo, G_S_TAIL, vx, vy, vz)
    pt, qt, rt_ = _rot_to_shaft(geo, G_S_TAIL, st[ST_P], st[ST_Q], st[ST_R])
    theta0_t = ctl[CT_PEDAL] - 0.75 * p_tail[P_TWIST]
    rotor_kernel(p_tail, ut, vt, wt, pt, qt, rt_, theta0_t, 0.0, 0.0, rho, st[ST_OMEGA_TAIL],
                 1e9, st[ST_LAMI_TAIL], rt)
    st[ST_LAMI_TAIL] = rt[OUT_LAMBDA_I]
    t_gross = rt[OUT_T]
    t_net, p_net, fin_wake = tail_rotor_fin_correction(
        t_gross, rt[OUT_POWER], rt[OUT_VI], math.sqrt(ut * ut + vt * vt), p_tf[TF_FIN_AREA],
        p_tf[TF_DISC_AREA], p_tf[TF_PUSHER] > 0.5, p_tf[TF_K_BLOCK_PUSHER],
        p_tf[TF_K_BLOCK_TRACTOR], p_tf[TF_K_POWER], p_tf[TF_K_WAKE_PUSHER],
        p_tf[TF_K_WAKE_TRACTOR])
    # the blockage acts on the thrust only: scale the hub force along z_s by t_net / t_gross
    fz_t = rt[OUT_FZ]
    if t_gross != 0.0:
        fz_t = fz_t * (t_net / t_gross)
    fx, fy, fz = _rot_to_body(geo, G_S_TAIL, rt[OUT_FX], rt[OUT_FY], fz_t)
    mx, my, mz = _rot_to_body(geo, G_S_TAIL, rt[OUT_MX], rt[OUT_MY], rt[OUT_MZ])
    _add(out, tx, ty, tz, fx, fy, fz, mx, my, mz)

    # ---------------------------------------------------------------- fuselage (at the CG)
    ux, uy, uz = st[ST_U], st[ST_V], st[ST_W]
    fuselage_force(-ux, -uy, -uz, rho, p_fus, fo)
    _add(out, 0.0, 0.0, 0.0, fo[0], fo[1], fo[2], fo[3], fo[4], fo[5])
    airspeed = math.sqrt(ux * ux + uy * uy + uz * uz)

    # ---------------------------------------------------------------- lifting surfaces
    # each at its aerodynamic centre, in the data file's order; free stream, plus the
    # main-rotor wake for a surface in it, plus its scheduled incidence if it has one
    cas = airspeed * math.sqrt(rho / RHO0)
    for i in range(p_surf.shape[0]):
        row = p_surf[i]
        sx, sy, sz = row[SF_POSITION], row[SF_POSITION + 1], row[SF_POSITION + 2]
        vx, vy, vz = _point_air_velocity(st, sx, sy, sz)
        incidence = 0.0
        if row[SF_SCHEDULED] > 0.5:
            incidence = stabilator_incidence(cas, row[SF_SCHEDULE:SF_SCHEDULE + SCH_NPARAM])
        v_wake = 0.0
        if row[SF_IN_WAKE] > 0.5:
            px, py, pz = _rot_to_shaft(geo, G_S_MAIN, sx - hx, sy - hy, sz - hz)
            wake_velocity(cw * px + sw * py, -sw * px + cw * py, pz, chi, v_i, radius, p_wake,
                          ko)
            v_wake = ko[WK_OUT_VZ]
            ax, ay, az = _rot_to_body(geo, G_S_MAIN, 0.0, 0.0, v_wake)
            surface_force(ax - vx, ay - vy, az - vz, rho, _height(st, sx, sy, sz), incidence,
                          row, so)
        else:
            surface_force(-vx, -vy, -vz, rho, _height(st, sx, sy, sz), incidence, row, so)
        _add(out, sx, sy, sz, so[0], so[1], so[2], so[3], so[4], so[5])
        for k in range(6):
            sout[i, SO_FORCE + k] = so[k]
        sout[i, SO_ALPHA] = so[SF_OUT_ALPHA]
        sout[i, SO_INCIDENCE] = incidence
        sout[i, SO_WAKE] = v_wake

    # ---------------------------------------------------------------- diagnostics
    out[OUT_MAIN_POWER] = rm[OUT_POWER]
    out[OUT_TAIL_POWER] = p_net
    out[OUT_MAIN_THRUST] = rm[OUT_T]
    out[OUT_MAIN_VI] = v_i
    out[OUT_MAIN_CHI] = chi
    out[OUT_MAIN_KG] = rm[OUT_KG]
    out[OUT_MAIN_A0] = rm[OUT_A0]
    out[OUT_MAIN_A1] = rm[OUT_A1]
    out[OUT_MAIN_B1] = rm[OUT_B1]
    out[OUT_MAIN_MU] = rm[OUT_MU]
    out[OUT_MAIN_CT] = rm[OUT_CT]
    out[OUT_TAIL_THRUST] = t_net
    out[OUT_TAIL_VI] = rt[OUT_VI]
    out[OUT_DOWNLOAD] = do[DL_OUT_FORCE]
    out[OUT_FUS_DRAG_X] = fo[0]
    out[OUT_TR_FIN_WAKE] = fin_wake
    out[OUT_HUB_HEIGHT] = hub_h
    out[OUT_AIRSPEED] = airspeed


@njit(cache=True)
def flight_wrench(qpos, qvel, rq, rv, wind, st, ctl, geo, p_main, p_tail, p_fus, p_dl, p_surf,
                  p_wake, p_tf, scratch, out, sout, force_acc, moment_acc):
    """One step of the force model straight from MuJoCo's ``qpos``/``qvel``.

    Fills ``st`` (body-axis velocity relative to the air ``R^T (v - wind)``, body rates, CG
    height, third row of R) from the free joint at ``qpos[rq:rq+7]``, ``qvel[rv:rv+6]``
    (world-frame linear, body-frame angular velocity), runs :func:`vehicle_wrench`, and adds
    the force and moment (body axes, about the CG) to ``force_acc`` and ``moment_acc``.
    ``st[ST_RHO]`` and the rotor speeds are left as the caller set them.
    """
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_entries(qpos, rq + 3)
    vx = qvel[rv] - wind[0]
    vy = qvel[rv + 1] - wind[1]
    vz = qvel[rv + 2] - wind[2]
    st[ST_U] = r00 * vx + r10 * vy + r20 * vz
    st[ST_V] = r01 * vx + r11 * vy + r21 * vz
    st[ST_W] = r02 * vx + r12 * vy + r22 * vz
    st[ST_P] = qvel[rv + 3]
    st[ST_Q] = qvel[rv + 4]
    st[ST_R] = qvel[rv + 5]
    st[ST_Z] = qpos[rq + 2]
    st[ST_R20] = r20
    st[ST_R21] = r21
    st[ST_R22] = r22
    vehicle_wrench(st, ctl, geo, p_main, p_tail, p_fus, p_dl, p_surf, p_wake, p_tf, scratch, out,
                   sout)
    for i in range(3):
        force_acc[i] += out[OUT_FORCE + i]
        moment_acc[i] += out[OUT_MOMENT + i]


# The data file (loader, AircraftData and the parameter classes) is mjroll.aircraft_data.


class ForceModel:
    """Parameter arrays, geometry and preallocated buffers for :func:`vehicle_wrench`.

    Parameters
    ----------
    data : AircraftData
        Force-model parameters.
    geometry : dict
        Body-frame geometry from the MJCF: ``main_hub`` (3,), ``main_shaft`` (3, 3)
        body->shaft rotation, ``tail_hub``, ``tail_shaft``, and ``sites``, the body-frame
        position of every site of the fuselage body by name (each lifting surface of ``data``
        acts at the site it names; a missing one is an :class:`AircraftDataError`).

    Write ``state`` and ``controls`` (see ST_*, CT_*), call :meth:`evaluate`, read ``out``
    and, per lifting surface, ``surface_out`` (rows in the order of ``surface_names``).
    """

    def __init__(self, data: AircraftData, geometry: dict):
        self.data = data
        self.p_main = data.main_rotor.to_array()
        self.p_tail = data.tail_rotor.to_array()
        self.p_fus = data.fuselage.to_array()
        self.p_dl = data.download.to_array()
        sites = geometry["sites"]
        check_surface_sites(data, sites, source=geometry.get("mjcf"))
        self.surface_names = tuple(data.surfaces)
        self.p_surf = SURFACE.zeros(len(self.surface_names))
        for i, surface in enumerate(data.surfaces.values()):
            self.p_surf[i] = surface.row(sites[surface.site])
        self.surface_out = SURFACE_OUT.zeros(len(self.surface_names))
        self.p_wake = data.wake.to_array()
        tf = data.tail_fin
        self.p_tf = TAIL_FIN.zeros()
        self.p_tf[TF_FIN_AREA] = tf.fin_area_blocked
        self.p_tf[TF_DISC_AREA] = data.tail_rotor.disc_area
        self.p_tf[TF_PUSHER] = 1.0 if tf.pusher else 0.0
        self.p_tf[TF_K_BLOCK_PUSHER] = tf.k_block_pusher
        self.p_tf[TF_K_BLOCK_TRACTOR] = tf.k_block_tractor
        self.p_tf[TF_K_POWER] = tf.k_power
        self.p_tf[TF_K_WAKE_PUSHER] = tf.k_wake_pusher
        self.p_tf[TF_K_WAKE_TRACTOR] = tf.k_wake_tractor
        g = FORCE_GEOMETRY.zeros()
        g[G_HUB_MAIN:G_HUB_MAIN + 3] = geometry["main_hub"]
        g[G_S_MAIN:G_S_MAIN + 9] = np.asarray(geometry["main_shaft"], float).reshape(9)
        g[G_HUB_TAIL:G_HUB_TAIL + 3] = geometry["tail_hub"]
        g[G_S_TAIL:G_S_TAIL + 9] = np.asarray(geometry["tail_shaft"], float).reshape(9)
        self.geometry = g
        self.state = FORCE_STATE.zeros()
        self.state[ST_R22] = 1.0
        self.state[ST_RHO] = RHO0
        self.state[ST_OMEGA_MAIN] = data.main_rotor.omega_nominal
        self.state[ST_OMEGA_TAIL] = data.tail_rotor.omega_nominal
        self.controls = FORCE_CONTROLS.zeros()
        self.scratch = np.zeros(SCRATCH_SIZE)
        self.out = FORCE_OUT.zeros()
        self._args = (self.state, self.controls, self.geometry, self.p_main, self.p_tail,
                      self.p_fus, self.p_dl, self.p_surf, self.p_wake, self.p_tf, self.scratch,
                      self.out, self.surface_out)

    def evaluate(self) -> np.ndarray:
        """Run the kernel on the current ``state`` and ``controls``; returns ``out``."""
        vehicle_wrench(*self._args)
        return self.out

    def reset_inflow(self) -> None:
        """Forget the inflow warm start (a new run)."""
        self.state[ST_LAMI_MAIN] = 0.0
        self.state[ST_LAMI_TAIL] = 0.0
