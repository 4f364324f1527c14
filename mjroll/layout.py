"""Packed arrays declared once: names and widths; offsets, sizes, copies and named views derived.

Why
---
The compiled kernels (numba) pass state as flat float (or int) arrays and read them by index.
Each such array is declared here exactly once, as an ordered list of named fields with a
width (dm_control's ``struct_indexer`` builds its named views over MuJoCo's flat arrays the
same way). Everything else is derived from that declaration:

* the offset and width of every field (:meth:`Layout.offset`, :meth:`Layout.slice`) and the
  array's size (:attr:`Layout.size`);
* the module-level integer constants the kernels index with (``O_AIRSPEED``, ``LI_STEP``,
  ``OUT_MAIN_THRUST`` ...): :meth:`Layout.constants` returns them and each owning module
  binds them as plain module globals, so numba still sees compile-time constants;
* a zeroed array (:meth:`Layout.zeros`), a dict of its values by name (:meth:`Layout.as_dict`),
  a NumPy structured (named) view of an array (:meth:`Layout.view`) and a copy by name
  (:meth:`Layout.copy`).

Nobody types an index by hand: adding a channel to the history row, say, is one line in
:data:`HISTORY` or :data:`WHEEL_CHANNELS` (plus the line that computes its value in the writer,
:func:`mjroll.loop.record_row`).

A field's constant name is the layout's prefix plus the field name in upper case, unless the
declaration gives another one (``Field("longitudinal_accel", const="O_ACCEL")``); a layout's
size constant is named by ``size_const`` (``N_OBS``).

This module imports the standard library and :mod:`mjroll.units` (constants only, for the
history's output units), and NumPy when an array is made or viewed; nothing that imports numba
or MuJoCo.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from mjroll import units

# NumPy is imported on first use (the arrays), not with the declarations: modules that only
# need the constants (mjroll.types, for a cheap ``validate``) do not pay for it.


@dataclass(frozen=True)
class Field:
    """One named field of a packed array.

    Attributes
    ----------
    name : str
        Field name (lower case; the key of :meth:`Layout.as_dict` and of the structured view).
    width : int
        Number of entries (1: a scalar).
    const : str or None
        Name of the module constant holding its offset; default ``prefix + NAME``.
    meta : dict
        Anything the owner attaches (e.g. the history's output column, unit and format).
    """

    name: str
    width: int = 1
    const: str | None = None
    meta: dict = field(default_factory=dict, compare=False)


def _field(spec) -> Field:
    if isinstance(spec, Field):
        return spec
    if isinstance(spec, str):
        return Field(spec)
    return Field(*spec)


class Layout:
    """An ordered declaration of named fields of a flat array.

    Parameters
    ----------
    name : str
        What the array is (for messages).
    fields : sequence of Field, str or tuple
        The fields in array order; a str is a scalar field, a tuple ``(name, width[, const])``.
    prefix : str
        Prefix of the constants (``"O_"``).
    size_const : str, optional
        Name of the size constant (``"N_OBS"``).
    dtype : str, optional
        NumPy element type (``"float64"``; ``"int64"`` for index arrays).
    """

    def __init__(self, name, fields, prefix="", size_const=None, dtype="float64"):
        self.name = name
        self.prefix = prefix
        self.size_const = size_const
        self._dtype = str(dtype)
        self.fields = tuple(_field(f) for f in fields)
        names = [f.name for f in self.fields]
        if len(set(names)) != len(names):
            raise ValueError(f"layout {name}: duplicate field names")
        self._offset = {}
        self._width = {}
        at = 0
        for f in self.fields:
            if f.width < 1:
                raise ValueError(f"layout {name}: field {f.name} has width {f.width}")
            self._offset[f.name] = at
            self._width[f.name] = f.width
            at += f.width
        self.size = at
        self.names = tuple(names)

    @property
    def dtype(self):
        """The NumPy element type."""
        import numpy as np

        return np.dtype(self._dtype)

    @property
    def structured(self):
        """The NumPy structured dtype with one named field per declared field."""
        import numpy as np

        return np.dtype([(f.name, self._dtype) if f.width == 1
                         else (f.name, self._dtype, (f.width,)) for f in self.fields])

    # ------------------------------------------------------------------ declaration
    def __len__(self) -> int:
        return self.size

    def __contains__(self, name) -> bool:
        return name in self._offset

    def __repr__(self) -> str:
        return f"Layout({self.name!r}, {len(self.fields)} fields, size {self.size})"

    def offset(self, name: str) -> int:
        """Index of the first entry of field ``name``."""
        return self._offset[name]

    def width(self, name: str) -> int:
        return self._width[name]

    def slice(self, name: str) -> slice:
        """The entries of field ``name``."""
        a = self._offset[name]
        return slice(a, a + self._width[name])

    def const_name(self, f: Field) -> str:
        return f.const if f.const is not None else self.prefix + f.name.upper()

    def constants(self) -> dict:
        """``{constant name: offset}`` for every field, plus the size constant."""
        out = {self.const_name(f): self._offset[f.name] for f in self.fields}
        if self.size_const:
            out[self.size_const] = self.size
        if len(set(out)) != len(out):  # pragma: no cover - a declaration error
            raise ValueError(f"layout {self.name}: duplicate constant names")
        return out

    def meta(self, key: str) -> tuple:
        """The ``meta[key]`` of every field, in order."""
        return tuple(f.meta[key] for f in self.fields)

    # ------------------------------------------------------------------ arrays
    def zeros(self, rows=None):
        """A zeroed array of this layout (``rows`` of them when given)."""
        import numpy as np

        return np.zeros(self.size if rows is None else (rows, self.size), dtype=self._dtype)

    def full(self, value, rows=None):
        """An array of this layout filled with ``value`` (``rows`` of them when given)."""
        import numpy as np

        shape = self.size if rows is None else (rows, self.size)
        return np.full(shape, value, dtype=self._dtype)

    def check(self, arr) -> None:
        if arr.shape[-1] != self.size or arr.dtype != self.dtype:
            raise ValueError(f"{self.name}: expected {self.dtype} arrays of {self.size}, got "
                             f"{arr.dtype} of shape {arr.shape}")

    def view(self, arr):
        """A structured (named) view of ``arr`` (shares memory): ``view["airspeed"]``; for a
        2-D array of rows (C-contiguous), ``view["time"]`` is the column."""
        self.check(arr)
        return arr.view(self.structured)[..., 0] if arr.ndim > 1 else arr.view(self.structured)[0]

    def get(self, arr, name: str):
        """Field ``name`` of ``arr``: a float for a scalar field, else a view."""
        a, w = self._offset[name], self._width[name]
        return float(arr[a]) if w == 1 else arr[a:a + w]

    def set(self, arr, name: str, value) -> None:
        a, w = self._offset[name], self._width[name]
        if w == 1:
            arr[a] = value
        else:
            arr[a:a + w] = value

    def as_dict(self, arr) -> dict:
        """``{name: value}`` (floats, or array copies for wider fields)."""
        out = {}
        for f in self.fields:
            a = self._offset[f.name]
            out[f.name] = float(arr[a]) if f.width == 1 else arr[a:a + f.width].copy()
        return out

    def copy(self, src, dst=None):
        """Copy ``src`` into ``dst`` (a new array when None) and return ``dst``."""
        self.check(src)
        if dst is None:
            return src.copy()
        self.check(dst)
        dst[...] = src
        return dst


# ====================================================================== the declarations
# The pilot's interface (mjroll.types): what a pilot sees, what it is asked, what it sets.
OBSERVATION = Layout("observation", (
    "time", "dt", "x", "y", "tas", "airspeed", "ground_speed", "climb_rate",
    Field("longitudinal_accel", const="O_ACCEL"), "roll", "pitch", "yaw", "roll_rate",
    "pitch_rate", "yaw_rate", "lateral_speed", Field("wheel_height_main", const="O_WHEEL_MAIN"),
    Field("wheel_height_tail", const="O_WHEEL_TAIL"),
    Field("wheel_height_min", const="O_WHEEL_MIN"), "on_ground", "disc_tilt",
    "weight_on_wheels", "torque", "torque_available", "rotor_speed",
), prefix="O_", size_const="N_OBS")
"""Observation array (``on_ground`` as 0.0/1.0): the fields of :class:`mjroll.types.Observation`."""

COMMAND = Layout("command", (
    "phase", "torque", "speed", "speed_rate", "schedule", "oei", "hold", "liftoff_speed", "toss",
), prefix="C_", size_const="N_CMD")
"""Command array (``phase`` as its code in :data:`mjroll.types.PHASE_CODES`)."""

CONTROLS = Layout("controls", ("collective", "longitudinal", "lateral", "pedal", "brake"),
                  prefix="K_", size_const="N_CONTROLS")
"""Controls array: blade pitch [rad] and the brake command [-]."""

# The rotor kernel (mjroll.rotor): its parameter row (one per rotor; field names are those of
# mjroll.rotor_params.RotorParams, the constants P_* the kernel indexes with) and its output
# row (field names are those of mjroll.rotor_params.RotorResult, the constants OUT_*).
ROTOR_PARAMS = Layout("rotor parameters", (
    "radius",                 # R [m]
    "chord",                  # c [m]
    "n_blades",               # N_b [-]
    "hinge_offset",           # e [m]
    "twist",                  # linear twist, tip minus shaft-axis value [rad]
    "lift_slope",             # a [1/rad]
    "delta0", "delta2",       # profile drag delta0 + delta2 (6 C_T/(a sigma))^2 [-]
    "tip_loss",               # B [-]
    "root_cutout",            # [m]
    "flap_inertia",           # I_b [kg m^2]
    "flap_mass_moment",       # S_beta [kg m]
    "blade_mass",             # M_b [kg]
    "flap_spring",            # K_beta [N m/rad]
    "flap_damper",            # C_beta [N m s/rad]
    "delta3",                 # pitch-flap coupling angle [rad]
    "omega_nominal",          # [rad/s]
    Field("ground_effect_min_z_over_r", const="P_GE_MIN_Z_OVER_R"),  # [-]
    Field("induced_power_factor", const="P_INDUCED_FACTOR"),         # kappa_0 [-]
    Field("induced_power_factor_mu", const="P_INDUCED_FACTOR_MU"),   # kappa_mu [-]
    Field("ground_effect_model", const="P_GE_MODEL"),  # the model's number (rotor_params.GE_*)
), prefix="P_", size_const="P_SIZE")
"""One rotor's parameters for the rotor kernel (:meth:`mjroll.rotor_params.RotorParams.to_array`)."""

ROTOR_OUT = Layout("rotor outputs", (
    "fx", "fy", "fz",         # force on the hub, shaft axes [N]
    "mx", "my", "mz",         # moment about the hub centre, shaft axes [N m] (mz ~ -Q)
    Field("torque", const="OUT_Q"),          # shaft torque, > 0 = power absorbed [N m]
    "power",                  # Q Omega [W]
    Field("thrust", const="OUT_T"),          # [N]
    Field("h_force", const="OUT_H"),         # H-force, > 0 toward -x_s [N]
    Field("y_force", const="OUT_Y"),         # Y-force, > 0 toward +y_s [N]
    "a0",                     # coning [rad]
    "a1",                     # longitudinal flapping, > 0 disc tilted toward -x_s [rad]
    "b1",                     # lateral flapping, > 0 disc tilted toward -y_s [rad]
    "lambda_i",               # induced inflow ratio, > 0 down through the disc [-]
    Field("v_i", const="OUT_VI"),            # induced velocity [m/s]
    "ct",                     # thrust coefficient [-]
    "mu",                     # advance ratio in the hub plane [-]
    "chi",                    # wake skew angle from the shaft axis [rad]
    Field("k_g", const="OUT_KG"),            # ground-effect factor on v_i [-]
    "n_iter",                 # inflow iterations used [-]
    Field("lambda_total", const="OUT_LAMBDA"),  # lambda_c + lambda_i [-]
    "lambda_ref",             # inflow y of the reference rotor out of ground effect [-]
), prefix="OUT_", size_const="OUT_SIZE")
"""The rotor kernel's output row (:class:`mjroll.rotor_params.RotorResult` names it)."""

# The force model (mjroll.forces): state, controls, geometry, tail/fin parameters, outputs.
FORCE_STATE = Layout("force-model state", (
    "u", "v", "w",            # CG velocity relative to the air, body axes [m/s]
    "p", "q", "r",            # body rates [rad/s]
    "z",                      # CG height above the runway [m]
    "r20", "r21", "r22",      # third row of body->world rotation (world z of body axes)
    "rho",                    # air density [kg/m^3]
    "omega_main",             # main-rotor speed [rad/s]
    "omega_tail",             # tail-rotor speed [rad/s]
    "lami_main",              # warm start / last induced inflow ratio, main [-]
    "lami_tail",              # same, tail [-]
), prefix="ST_", size_const="ST_SIZE")

FORCE_CONTROLS = Layout("force-model controls", (
    "collective",             # main-rotor blade pitch at 0.75 R [rad]
    "longitudinal",           # B1 [rad], > 0 disc forward
    "lateral",                # A1 [rad], > 0 disc to starboard
    "pedal",                  # tail-rotor blade pitch at 0.75 R [rad]
), prefix="CT_", size_const="CT_SIZE")

FORCE_GEOMETRY = Layout("force-model geometry", (
    ("hub_main", 3), ("s_main", 9),   # main hub position, body [m]; body->shaft rows
    ("hub_tail", 3), ("s_tail", 9),
), prefix="G_", size_const="G_SIZE")
"""The rotors' geometry; each lifting surface carries its own point in its :data:`SURFACE` row."""

SURFACE = Layout("lifting-surface row", (
    # the aerodynamic parameters (mjroll.surfaces.SurfaceParams.to_array, read by
    # surface_force): the first SF_NPARAM entries
    "area",                   # [m^2]
    "span",                   # [m]
    "chord",                  # mean chord S/b [m]
    "lift_slope",             # finite-surface lift slope a (Helmbold), free air [1/rad]
    "tau",                    # a_0 / (pi e AR) [-]
    "k_induced",              # 1 / (pi e AR) [-]
    "alpha0",                 # zero-lift angle [rad]
    "stall_pos",              # positive stall angle (C_L peak), chord axis [rad]
    "stall_neg",              # negative stall angle (C_L trough), chord axis, < 0 [rad]
    "round",                  # width of the parabolic round-off below stall [rad]
    "blend",                  # width of the post-stall blend to the flat plate [rad]
    "cd0",                    # [-]
    "cd90",                   # flat-plate normal-force coefficient [-]
    "incidence",              # rigging incidence, leading edge up (horiz.) / left (vert.) [rad]
    "vertical",               # 0: horizontal surface (section x-z), 1: vertical (section x-y)
    "ground",                 # 1: apply the ground influence to the lift, 0: not
    # how the force model assembles it (mjroll.forces.vehicle_wrench)
    "in_wake",                # 1: the main-rotor wake adds to its relative wind
    "scheduled",              # 1: its incidence follows the airspeed schedule below
    ("schedule", 6),          # (V1, I1, V2, I2, V3, I3) [m/s, rad] (mjroll.surfaces SCH_*)
    ("position", 3),          # its aerodynamic centre (an MJCF site), body [m]
), prefix="SF_", size_const="SF_SIZE")
"""One row per lifting surface of the vehicle data (``forces.yaml`` ``surfaces``), in the
file's order: the force kernel loops over the rows present (none, for a vehicle without any)."""

SURFACE_OUT = Layout("lifting-surface outputs", (
    ("force", 3),             # force at the aerodynamic centre, body [N]
    ("moment", 3),            # moment about the aerodynamic centre, body [N m]
    "alpha",                  # section angle of attack incl. incidence [rad]
    "incidence",              # scheduled incidence added to the rigging incidence [rad]
    "wake",                   # main-rotor wake velocity at the surface, shaft z [m/s]
), prefix="SO_", size_const="SO_SIZE")
"""One row per lifting surface: what :func:`mjroll.forces.vehicle_wrench` computed for it."""

TAIL_FIN = Layout("tail-rotor/fin parameters", (
    "fin_area",               # fin area blocked by the tail rotor [m^2]
    "disc_area",              # tail-rotor disc area [m^2]
    "pusher",                 # 1: pusher (fin on the inflow side)
    "k_block_pusher", "k_block_tractor", "k_power", "k_wake_pusher", "k_wake_tractor",
), prefix="TF_", size_const="TF_SIZE")

FORCE_OUT = Layout("force-model outputs", (
    ("force", 3),             # total force, body [N]
    ("moment", 3),            # total moment about the CG, body [N m]
    "main_power",             # main-rotor shaft power [W]
    "tail_power",             # tail-rotor shaft power after the fin correction [W]
    "main_thrust",            # [N]
    "main_vi",                # [m/s]
    "main_chi",               # [rad]
    "main_kg",                # ground-effect factor [-]
    "main_a0",                # coning [rad]
    "main_a1",                # longitudinal flapping [rad]
    "main_b1",                # lateral flapping [rad]
    "main_mu",                # [-]
    "main_ct",                # [-]
    "tail_thrust",            # net, after the fin correction [N]
    "tail_vi",                # [m/s]
    "download",               # [N], positive down the shaft
    "fus_drag_x",             # fuselage force x, body [N]
    # (each lifting surface's loads: its SURFACE_OUT row)
    "tr_fin_wake",            # tail-rotor flow factor at the fin (information) [-]
    "hub_height",             # main hub height above the runway [m]
    ("main_moment", 3),       # main-rotor hub moment, body [N m] (hinge offset etc.)
    "airspeed",               # true airspeed at the CG [m/s]
), prefix="OUT_", size_const="OUT_SIZE_TOTAL")

# The engines (mjroll.engine): parameters (W, s, [-]; count: the number of engines N; each
# limit is per engine; the lapsed limits set by
# Engine.set_ambient) and state (what Engine exposes as attributes).
ENGINE_PARAMS = Layout("engine parameters", (
    "p100", "count", "trans_limit", "tol", "aeo_engine_limit", "cont_limit", "oei30_limit",
    "efficiency", "accessory", "failure_tc", "rise_tc", "cont_duration",
), prefix="EP_", size_const="N_EP")

ENGINE_STATE = Layout("engine state", (
    "time", "failed_engine", "time_since_failure", "failed_output", "survivor_available",
    "engine_share", Field("contingency_time_used", const="ES_CONTINGENCY_USED"),
    "contingency_expired", "power_required", "power_available", "power_delivered",
    "rotor_power_delivered", "over_torque", "over_torque_time", "max_shortfall_pct",
), prefix="ES_", size_const="N_ES")

# The flight (mjroll.flight): constants of the drive, the pilot's view and the wind; the
# rotor speed and the pilot's filtered acceleration; MuJoCo addresses.
FLIGHT_PARAMS = Layout("flight parameters", (
    "omega_main", "omega_tail",
    "kinetic",                # I Omega0^2 [J]
    "governor_rate",          # 1 / governor time constant [1/s]
    ("mast", 3),              # mast-torque direction per unit dnr/dt [N m s]
    "dt",                     # [s]
    ("shaft", 9),             # main body->shaft rows
    ("wind", 3),              # world wind [m/s]
    "inv_weight",             # 1 / weight [1/N]
), prefix="FP_", size_const="N_FP")

FLIGHT_STATE = Layout("flight state", (
    Field("nr", const="FS_NR"),   # rotor speed [-]
    "min_nr",                     # its lowest value [-]
    "prev_vx",                    # the last ground speed [m/s]
    "accel",                      # filtered acceleration of the pilot's view [m/s^2]
    "has_prev",                   # 1.0 once prev_vx holds a value
), prefix="FS_", size_const="N_FS")

FLIGHT_INDEX = Layout("flight indices", (
    "rq", "rv",               # the fuselage free joint's qpos and dof addresses
), prefix="FI_", size_const="N_FI", dtype="int64")

# The phase logic (mjroll.phases): the plan, and its state with one event record per event.
PLAN = Layout("takeoff plan", (
    "kind", "ground_roll_torque", "takeoff_torque", "oei_torque", "liftoff_speed", "toss",
    "v_y", Field("cdp_height", const="PL_CDP"), "end_height", "failure_at", "failure_value",
    Field("recognition_time", const="PL_RECOGNITION"), "hold_after_end", "liftoff_height",
    "toss_margin", "speed_tolerance",
), prefix="PL_", size_const="N_PLAN")
"""The :class:`mjroll.phases.TakeoffPlan` (SI); ``cdp_height`` NaN when there is none."""

EVENT_RECORD = Layout("event record", (
    "flag", "time", "distance", "height", "airspeed", "ground_speed", "climb_rate",
    "rotor_speed",
), prefix="EVF_", size_const="EV_SIZE")
"""One event in the phase state: flag (1.0 once it happened) and where it happened."""

EVENT_NAMES = ("rotation", "liftoff", "cdp", "engine_failure", "recognition", "touchdown",
               "stop", "end")
"""Event names, in the order they normally happen (their codes ``E_*``)."""

PHASE_STATE = Layout("phase state", (
    "phase", "decision",      # phase code; 0 none, 1 continue, 2 reject
    "min_height",             # lowest wheel height since the failure [m]
    Field("events", EVENT_RECORD.size * len(EVENT_NAMES), const="EV_BASE"),
), prefix="PS_", size_const="N_PHASE_STATE")

# The compiled loop (mjroll.loop).
LOOP_INTS = Layout("loop counters", (
    "step", "pilot_count", "pilot_every", "every", "rec_n", "warn_total", "external",
    "pilot_pending", "mj_step", "model", "data", "pilot", "contact_geom", "rq",
), prefix="LI_", size_const="N_LI", dtype="int64")
"""Loop counters and addresses (int64)."""

LOOP_FLOATS = Layout("loop clock", (
    "time",                   # MuJoCo's clock [s]
    "t0",                     # the clock at the start [s]
    "x0", "y0",               # start position [m]
    "dt",                     # the physics step [s]
    "max_distance",           # the stop distance [m] (inf: none)
), prefix="LF_", size_const="N_LF")

CHECK_LIMITS = Layout("check limits", (
    "kind", "liftoff_tol", "no_liftoff_time", "over_torque_tol", "min_nr", "max_pitch",
    "max_roll", "half_width", "runway_length", "early_stop", "floor",
), prefix="CK_", size_const="N_CK")
"""The takeoff's check limits (SI)."""

CHECK_STATE = Layout("check state", (
    "abort",                  # abort code (mjroll.loop.ABORTS)
    "abort_time",             # when [s]
    "v1", "v2", "v3",         # three values for its message
    "over_command_time",      # time the command exceeded the available torque [s]
    "max_offset",             # largest centreline offset [m]
), prefix="CS_", size_const="N_CS")
"""The takeoff's check state; the peak tyre loads of a rejected takeoff's landing impact (one
per wheel) are the run state's ``landing_peak`` (:class:`mjroll.loop.RunState`)."""

# The gear kernel (mjroll.gear_kernel): per-strut parameter rows, MuJoCo address rows, geometry
# rows (strut top relative to the arm hinge, strut bottom in the arm frame, arm hinge in the
# fuselage frame, arm centre of mass and wheel centre in the arm frame) and scalars.
STRUT_PARAMS = Layout("strut parameters", (
    "area", "volume", "preload", "exponent", "compression", "rebound", "seal", "stroke",
    "relief", "bearing", "extended",
), prefix="_SP_", size_const="_SP_SIZE")
GEAR_INDEX = Layout("gear index rows", (
    "arm_qpos", "arm_dof", "arm_jnt", "arm_body", "wheel_dof", "touch", "wheel_site",
    "brake",                  # the wheel's slot in brake_command, -1 if it has no brake
), prefix="_IX_", size_const="_IX_SIZE", dtype="int64")
GEAR_GEOMETRY = Layout("gear geometry rows", ("top", "bottom", "pivot", "arm_com", "wheel"),
                       prefix="_GE_", size_const="_GE_SIZE")
GEAR_PARAMS = Layout("gear parameters", (
    "ambient", "rolling", "eps", "dt", "brake_torque", "antiskid", "fore_aft_k", "fore_aft_c",
    "runway_mu",
), prefix="_PA_", size_const="_PA_SIZE")

# The trim (mjroll.trim): the unknowns and the scaled residual of scipy's least squares.
TRIM_UNKNOWNS = Layout("trim unknowns", (
    "collective", "longitudinal_cyclic", "lateral_cyclic", "pedal",   # controls [rad]
    "pitch", "roll",                                                  # attitude [rad]
), prefix="X_", size_const="N_X")
TRIM_RESIDUAL = Layout("trim residual", (
    ("force", 3),             # force / weight, body axes [-]
    ("moment", 3),            # moment about the CG / (weight x 1 m) [-]
), prefix="R_", size_const="N_R")

# ---------------------------------------------------------------------- the history row


def _ch(name, column, factor, fmt, unit):
    return Field(name, 1, None, {"column": column, "factor": factor, "format": fmt,
                                 "unit": unit})


HISTORY = Layout("history row", (
    _ch("time", "time_s", 1.0, "{:.4f}", "s"),
    _ch("x", "distance_ft", units.FT, "{:.3f}", "m"),
    _ch("y", "lateral_offset_ft", units.FT, "{:.4f}", "m"),
    _ch("cg_height", "cg_height_ft", units.FT, "{:.4f}", "m"),
    _ch("ground_speed", "ground_speed_kt", units.KT, "{:.4f}", "m/s"),
    _ch("climb_rate", "climb_rate_fpm", units.FPM, "{:.2f}", "m/s"),
    _ch("roll", "roll_deg", units.DEG, "{:.4f}", "rad"),
    _ch("pitch", "pitch_deg", units.DEG, "{:.4f}", "rad"),
    _ch("yaw", "yaw_deg", units.DEG, "{:.4f}", "rad"),
    _ch("roll_rate", "roll_rate_deg_s", units.DEG, "{:.4f}", "rad/s"),
    _ch("pitch_rate", "pitch_rate_deg_s", units.DEG, "{:.4f}", "rad/s"),
    _ch("yaw_rate", "yaw_rate_deg_s", units.DEG, "{:.4f}", "rad/s"),
    _ch("tow_force", "tow_force_lbf", units.LBF, "{:.2f}", "N"),
    # flight channels (NaN when the rotors are not modelled: parked, tow); the first of them
    # is H_FLIGHT (mjroll.loop.record_flight writes from there on)
    _ch("tas", "tas_kt", units.KT, "{:.4f}", "m/s"),
    _ch("collective", "collective_deg", units.DEG, "{:.4f}", "rad"),
    _ch("longitudinal_cyclic", "longitudinal_cyclic_deg", units.DEG, "{:.4f}", "rad"),
    _ch("lateral_cyclic", "lateral_cyclic_deg", units.DEG, "{:.4f}", "rad"),
    _ch("pedal", "pedal_deg", units.DEG, "{:.4f}", "rad"),
    _ch("torque", "torque_pct", 0.01, "{:.3f}", "1"),
    _ch("torque_available", "torque_available_pct", 0.01, "{:.3f}", "1"),
    _ch("main_rotor_thrust", "main_rotor_thrust_lbf", units.LBF, "{:.1f}", "N"),
    _ch("main_rotor_power", "main_rotor_power_shp", units.HP, "{:.1f}", "W"),
    _ch("tail_rotor_power", "tail_rotor_power_shp", units.HP, "{:.1f}", "W"),
    _ch("ground_effect_factor", "ground_effect_factor", 1.0, "{:.5f}", "1"),
    _ch("induced_velocity", "induced_velocity_ft_s", units.FT, "{:.4f}", "m/s"),
    _ch("download", "download_lbf", units.LBF, "{:.1f}", "N"),
    _ch("flapping_a1", "flapping_a1_deg", units.DEG, "{:.4f}", "rad"),
    _ch("flapping_b1", "flapping_b1_deg", units.DEG, "{:.4f}", "rad"),
    _ch("rotor_speed", "rotor_speed_pct", 0.01, "{:.3f}", "1"),
), prefix="H_", size_const="H_WHEELS")
"""The history row's channels every vehicle has: one channel per field (SI), with its output
column (unit suffix), the factor that divides the SI value for that column, its format, and
its SI unit (``unit``: ``"1"`` for a fraction, e.g. torque and rotor speed as fractions of
100 %). The row continues with :data:`WHEEL_CHANNELS` for each wheel, from ``H_WHEELS`` on
(:func:`history_layout`)."""

WHEEL_CHANNELS = (
    ("wheel_height", "ft", units.FT, "{:.4f}", "m"),
    ("tire_load", "lbf", units.LBF, "{:.2f}", "N"),
    ("strut_stroke", "in", units.IN, "{:.4f}", "m"),
)
"""The per-wheel channels of the history row: (name, column unit suffix, factor, format, SI
unit). The row holds each one for every wheel of the vehicle, quantity by quantity
(``wheel_height_<w>`` for all wheels, then ``tire_load_<w>``, then ``strut_stroke_<w>``): the
channel ``q`` of wheel ``k`` of ``n`` is at ``H_WHEELS + q n + k``."""

H_FLIGHT = HISTORY.offset("tas")
"""First flight channel of the history row."""
H_WHEELS = HISTORY.size
"""First per-wheel channel of the history row (:data:`WHEEL_CHANNELS`)."""

_HISTORY_LAYOUTS: dict = {}


def history_layout(wheels) -> Layout:
    """The whole history row of a vehicle with the wheels named ``wheels`` (in their order):
    :data:`HISTORY`'s channels, then :data:`WHEEL_CHANNELS` per wheel. Its size is the row
    width (``H_WHEELS + len(WHEEL_CHANNELS) * len(wheels)``)."""
    key = tuple(wheels)
    out = _HISTORY_LAYOUTS.get(key)
    if out is None:
        per_wheel = [_ch(f"{name}_{w}", f"{name}_{w}_{suffix}", factor, fmt, unit)
                     for name, suffix, factor, fmt, unit in WHEEL_CHANNELS for w in key]
        out = _HISTORY_LAYOUTS[key] = Layout(f"history row ({', '.join(key)})",
                                             HISTORY.fields + tuple(per_wheel), prefix="H_")
    return out


def history_wheels(names) -> tuple:
    """The wheel names of a history (its channel names, or ``<channel>_<unit>`` columns), in
    their order: those of the ``wheel_height_<w>`` channels."""
    head, suffix = f"{WHEEL_CHANNELS[0][0]}_", f"_{WHEEL_CHANNELS[0][1]}"
    out = []
    for name in names:
        if name.startswith(head):
            w = name[len(head):]
            out.append(w[:-len(suffix)] if w.endswith(suffix) else w)
    return tuple(out)

__all__ = ["Field", "Layout", "OBSERVATION", "COMMAND", "CONTROLS", "FORCE_STATE",
           "FORCE_CONTROLS", "FORCE_GEOMETRY", "SURFACE", "SURFACE_OUT", "TAIL_FIN", "FORCE_OUT",
           "ROTOR_PARAMS", "ROTOR_OUT", "ENGINE_PARAMS",
           "ENGINE_STATE", "FLIGHT_PARAMS", "FLIGHT_STATE", "FLIGHT_INDEX", "PLAN",
           "EVENT_RECORD", "EVENT_NAMES", "PHASE_STATE", "LOOP_INTS", "LOOP_FLOATS",
           "CHECK_LIMITS", "CHECK_STATE", "STRUT_PARAMS", "GEAR_INDEX", "GEAR_GEOMETRY",
           "GEAR_PARAMS", "TRIM_UNKNOWNS", "TRIM_RESIDUAL", "HISTORY", "H_FLIGHT",
           "H_WHEELS", "WHEEL_CHANNELS", "history_layout", "history_wheels"]
