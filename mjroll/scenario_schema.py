"""The scenario schema: the error type, the unit suffixes, the key table and the SI objects.

Part of :mod:`mjroll.config` (which re-exports every name here): :data:`SCHEMA` holds one
:class:`KeySpec` per scenario key (base name, dimension, range and default in display units,
whether it is required, which procedure kinds use it); :class:`Scenario` and its section
classes are the frozen SI objects the loader (:mod:`mjroll.scenario_load`) returns.

Layer 3: imports the standard library, :mod:`mjroll.errors`, :mod:`mjroll.suffixes` and
:mod:`mjroll.units` only.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any, Mapping

from mjroll import atmosphere, suffixes, units
from mjroll.errors import NO_VALUE, InputDataError, one_line, show

_NO_VALUE = NO_VALUE
_one_line = one_line
_show = show


class ScenarioError(InputDataError):
    """A scenario file (or override) is invalid. ``str(err)`` is one line.

    Attributes
    ----------
    file : str
        The scenario file (or ``'<string>'``, or a built-in scenario name).
    key : str or None
        Dotted key (``'procedure.cdp_height_ft'``), ``'--set'`` for a malformed override,
        or None for file-level problems.
    value : Any
        The offending value as written (None when there is none; see ``has_value``).
    allowed : str
        What is wrong and what is allowed.
    origin : str or None
        ``'--set'`` when the offending key or value came from an override.
    """

    def __init__(self, file, key=None, allowed="", value=_NO_VALUE, origin=None):
        super().__init__(file=file, key=key, value=value, allowed=allowed, origin=origin)


# --------------------------------------------------------------------------------------------
# Units and the schema table
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Unit:
    """One accepted unit suffix: ``si = value * scale + offset``."""

    suffix: str     # written after the base name and an underscore: gross_weight_lb
    label: str      # printed after numbers: "lb", "degC", "%"
    scale: float
    offset: float = 0.0

    def to_si(self, value: float) -> float:
        return value * self.scale + self.offset

    def from_si(self, value: float) -> float:
        return (value - self.offset) / self.scale


# Per dimension the accepted units; the first is the one scenario_to_dict writes by default.
def _unit(suffix: str, label: str, difference: bool = False) -> Unit:
    """A unit of the suffix table :data:`mjroll.suffixes.SUFFIXES` (``difference``: a
    temperature difference, which has the scale but not the offset)."""
    scale, offset = suffixes.SUFFIXES["_" + suffix]
    return Unit(suffix, label, scale, 0.0 if difference else offset)


DIMENSIONS: dict[str, tuple[Unit, ...]] = {
    "length": (_unit("ft", "ft"), _unit("m", "m")),
    "speed": (_unit("kt", "kt"), _unit("m_s", "m/s")),
    "climb_rate": (_unit("fpm", "ft/min"), _unit("m_s", "m/s")),
    "mass": (_unit("lb", "lb"), _unit("kg", "kg")),
    "temperature": (_unit("c", "degC"), _unit("k", "K")),
    "temperature_difference": (_unit("c", "degC", difference=True), _unit("k", "K")),
    "angle": (_unit("deg", "deg"),),
    # torque setting: percent of the vehicle's 100 % torque at 100 % rotor speed; SI: fraction
    "torque": (_unit("pct", "%"),),
    "force": (_unit("lbf", "lbf"), _unit("n", "N")),
    "time": (_unit("s", "s"),),
    "frequency": (_unit("hz", "Hz"),),
    "slope": (_unit("pct", "%"),),  # rise over run
}

PROCEDURE_KINDS = ("parked", "tow", "fixed_controls", "continued_takeoff", "all_engines_takeoff",
                   "category_a_takeoff")
TAKEOFF_KINDS = ("continued_takeoff", "all_engines_takeoff", "category_a_takeoff")
FAILURE_KINDS = ("continued_takeoff", "category_a_takeoff")
CDP_KINDS = FAILURE_KINDS
"""Procedure kinds with a decision point (``procedure.cdp_height``)."""
"""Procedure kinds with an engine failure (the ``engine_failure`` section applies to them)."""
FAILURE_POINTS = ("cdp", "time", "distance", "height", "airspeed", "none")
"""Where the engine fails: at the decision point, or at a time, distance, wheel height or
airspeed on the all-engines path, or not at all."""
INTEGRATORS = ("RK4", "implicitfast", "Euler", "implicit")

REQUIRED = object()  # sentinel default: the key must be given

_CONTROLLER_RE = re.compile(r"^[A-Za-z_]\w*(\.[A-Za-z_]\w*)*:[A-Za-z_]\w*$", re.ASCII)
_PILOT_NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$", re.ASCII)
_MODEL_RE = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$", re.ASCII)


@dataclass(frozen=True)
class KeySpec:
    """One key of the scenario schema.

    ``low``, ``high`` and ``default`` are in the display unit ``unit`` (a suffix of the
    dimension); ``default`` may be a mapping ``{procedure kind: default}``. ``kinds`` lists the
    procedure kinds the key belongs to (None: all). ``group`` names a set of keys of which at
    most one (exactly one if the group is required) may be given.
    """

    section: str            # "" for top-level keys
    name: str               # base name == field name of the SI dataclass
    type: str               # number | text | model | controller | choice | path
    doc: str
    dimension: str | None = None
    unit: str | None = None
    low: float | None = None
    high: float | None = None
    default: Any = None
    nullable: bool = False
    null_meaning: str = ""
    kinds: tuple[str, ...] | None = None
    choices: tuple[str, ...] = ()
    group: str | None = None
    vehicle_range: bool = False  # low/high are those of the chosen vehicle (its manifest)

    @property
    def units(self) -> tuple[Unit, ...]:
        return DIMENSIONS[self.dimension] if self.dimension else ()

    @property
    def display_unit(self) -> Unit | None:
        if not self.dimension:
            return None
        return next(u for u in self.units if u.suffix == self.unit)

    @property
    def spellings(self) -> tuple[str, ...]:
        if not self.dimension:
            return (self.name,)
        return tuple(f"{self.name}_{u.suffix}" for u in self.units)

    @property
    def dotted(self) -> str:
        return f"{self.section}.{self.name}" if self.section else self.name

    def default_for(self, kind: str | None):
        if isinstance(self.default, Mapping):
            return self.default.get(kind)
        return self.default

    def applies_to(self, kind: str | None) -> bool:
        return self.kinds is None or kind in self.kinds


_K = KeySpec
SCHEMA: tuple[KeySpec, ...] = (
    _K("", "name", "text", "Short name of the scenario (one line); used in reports and file names.",
       default=REQUIRED),
    _K("", "description", "text", "Free text describing the scenario.", default=""),
    # vehicle
    _K("vehicle", "model", "model",
       "Name of a bundled vehicle: a folder of data (its MJCF, force and gear data, limits and "
       "pilot gains) under assets/; 'apache' is the AH-64A.", default="apache"),
    _K("vehicle", "gross_weight", "number",
       "Take-off gross weight (mass), within the vehicle's limits (its vehicle.yaml).",
       dimension="mass", unit="lb", low=1, high=1e6, default=REQUIRED, vehicle_range=True),
    # environment
    _K("environment", "pressure_altitude", "number", "Pressure altitude of the runway.",
       dimension="length", unit="ft", low=-1000, high=15000, default=0),
    _K("environment", "oat", "number",
       "Outside air temperature. Give oat or isa_deviation, not both.",
       dimension="temperature", unit="c", low=-50, high=55, default=None, group="temperature"),
    _K("environment", "isa_deviation", "number",
       "Temperature difference from ISA at the pressure altitude (ISA+20 -> 20). "
       "Used when oat is not given.",
       dimension="temperature_difference", unit="c", low=-40, high=40, default=0,
       group="temperature"),
    _K("environment", "wind_speed", "number",
       "Steady wind speed. Headwinds up to 40 kt; the crosswind and tailwind components may "
       "not exceed 17 kt, the wind envelope near the ground of [CFR29.143](c).",
       dimension="speed", unit="kt", low=0, high=40, default=0),
    _K("environment", "wind_from", "number",
       "Direction the wind blows from, relative to the runway heading: 0 headwind, "
       "90 from the left, 180 tailwind, -90 or 270 from the right.",
       dimension="angle", unit="deg", low=-180, high=360, default=0),
    _K("environment", "runway_slope", "number", "Runway slope, positive uphill (rise over run).",
       dimension="slope", unit="pct", low=-5, high=5, default=0),
    _K("environment", "runway_width", "number",
       "Runway width; a takeoff whose path leaves the runway sideways (|offset| > width/2) "
       "ends with the outcome left_runway. Default: the 75-ft helicopter runway of NAVFAC "
       "DM-21.1 Table 7 [DM21].",
       dimension="length", unit="ft", low=20, high=1000, default=75),
    _K("environment", "runway_length", "number",
       "Runway length available from the start point; a takeoff that needs more ends with "
       "the outcome runway_overrun.",
       dimension="length", unit="ft", low=100, high=50000, default=None, nullable=True,
       null_meaning="no limit"),
    _K("environment", "runway_friction", "number",
       "Tyre-runway friction coefficient: it caps the braking force (with the anti-skid) and "
       "the tyres' side force. About 0.8 dry, 0.05-0.8 wet by water depth [SAWYER59].",
       low=0.05, high=1.5, default=None, nullable=True,
       null_meaning="the vehicle's dry hard runway"),
    # initial
    _K("initial", "distance", "number", "Start position along the runway.",
       dimension="length", unit="ft", low=0, high=3000, default=0),
    _K("initial", "drop_height", "number", "Height of the wheels above the runway at release.",
       dimension="length", unit="m", low=0, high=2, default=0),
    _K("initial", "speed", "number", "Initial ground speed along the runway.",
       dimension="speed", unit="kt", low=0, high=30, default=0),
    _K("initial", "airspeed", "number",
       "Start airborne in the steady level trim at this true airspeed (wings level, heading "
       "down the runway, at initial.wheel_height) instead of at rest on the gear.",
       dimension="speed", unit="kt", low=0, high=120, default=None, nullable=True,
       null_meaning="start on the gear"),
    _K("initial", "wheel_height", "number",
       "Wheel height of an airborne start (used with initial.airspeed).",
       dimension="length", unit="ft", low=1, high=1000, default=100),
    # pilot
    _K("pilot", "controller", "controller",
       "Pilot: 'none' (controls held at their initial values), a registered pilot name "
       "('paper': the paper pilot; plug-ins register more through the 'mjroll.pilots' "
       "entry-point group), or 'module.path:ClassName', which runs code named in the file and "
       "so needs --allow-pilot-code or MJROLL_ALLOW_PILOT_CODE=1.", default="none"),
    _K("pilot", "gain_scale", "number", "Global scale on all pilot gains.",
       low=0.5, high=2.0, default=1.0),
    _K("pilot", "update_rate", "number",
       "Rate at which the pilot updates the controls (held between updates); the physics "
       "steps at simulation.timestep, the pilot every round(1/(rate*timestep)) steps.",
       dimension="frequency", unit="hz", low=10, high=1000, default=125),
    _K("pilot", "gains_file", "path",
       "Gains YAML for the pilot, relative to the scenario file; must exist.",
       default=None, nullable=True, null_meaning="the vehicle's gains for this pilot"),
    # procedure
    _K("procedure", "kind", "choice",
       "What is simulated: parked, tow, fixed_controls, continued_takeoff (an engine fails and "
       "the takeoff is continued), all_engines_takeoff, or category_a_takeoff (an engine fails; "
       "recognised before the CDP the takeoff is rejected and the aircraft braked to a stop, "
       "at or after it continued; FAR 29.55).", choices=PROCEDURE_KINDS,
       default=REQUIRED),
    _K("procedure", "tow_speed", "number",
       "A tow vehicle holds this ground speed; the tow-bar force is what is measured. "
       "Give tow_speed or tow_force.",
       dimension="speed", unit="kt", low=0.5, high=30, default=None, kinds=("tow",),
       group="tow"),
    _K("procedure", "tow_force", "number",
       "Prescribed horizontal force along the runway. Give tow_speed or tow_force.",
       dimension="force", unit="lbf", low=0, high=20000, default=None, kinds=("tow",),
       group="tow"),
    _K("procedure", "collective", "number", "Main rotor collective pitch at 0.75 R held fixed.",
       dimension="angle", unit="deg", low=0, high=25, default=None,
       nullable=True, null_meaning="the trim value at initial.airspeed (required without it)",
       kinds=("fixed_controls",)),
    _K("procedure", "longitudinal_cyclic", "number", "Longitudinal cyclic pitch (B1, > 0 disc forward) held fixed.",
       dimension="angle", unit="deg", low=-15, high=15, default=None,
       nullable=True, null_meaning="the trim value at initial.airspeed, else 0",
       kinds=("fixed_controls",)),
    _K("procedure", "lateral_cyclic", "number", "Lateral cyclic pitch (A1, > 0 disc to starboard) held fixed.",
       dimension="angle", unit="deg", low=-15, high=15, default=None,
       nullable=True, null_meaning="the trim value at initial.airspeed, else 0",
       kinds=("fixed_controls",)),
    _K("procedure", "pedal", "number", "Tail-rotor collective pitch at 0.75 R held fixed.",
       dimension="angle", unit="deg", low=-20, high=30, default=None,
       nullable=True, null_meaning="the trim value at initial.airspeed, else 0",
       kinds=("fixed_controls",)),
    _K("procedure", "ground_roll_torque", "number",
       "Torque command during the ground roll, P_GR (a technique choice; 100 % is the vehicle's "
       "torque scale, 2828 shp for the AH-64A, at 100 % rotor speed).",
       dimension="torque", unit="pct", low=10, high=130, default=50, kinds=TAKEOFF_KINDS),
    _K("procedure", "takeoff_torque", "number",
       "Torque command from liftoff to the CDP, P_TO; at least ground_roll_torque.",
       dimension="torque", unit="pct", low=10, high=130, default=None, nullable=True,
       null_meaning="the all-engines takeoff rating available at the scenario's atmosphere "
       "(engine deck and transmission limit)", kinds=TAKEOFF_KINDS),
    _K("procedure", "oei_torque", "number",
       "One-engine-inoperative torque after the engine failure, P_OEI; at most "
       "takeoff_torque.",
       dimension="torque", unit="pct", low=10, high=130, default=None, nullable=True,
       null_meaning="the one-engine contingency (2.5-min) rating available at the "
       "scenario's atmosphere", kinds=TAKEOFF_KINDS),
    _K("procedure", "liftoff_speed", "number",
       "Liftoff true airspeed V_LO (= V_CDP, the initial climb speed); below 100 kt.",
       dimension="speed", unit="kt", low=10, high=100, default=REQUIRED, kinds=TAKEOFF_KINDS),
    _K("procedure", "cdp_height", "number",
       "Critical decision point (CDP, FAR 29.55 takeoff decision point): lowest-wheel height "
       "on the all-engines climb; the engine fails there unless engine_failure.at says "
       "otherwise. Must be above the 1-ft liftoff height.",
       dimension="length", unit="ft", low=0, high=400, default=REQUIRED,
       kinds=CDP_KINDS),
    _K("procedure", "toss", "number", "Takeoff safety speed (true airspeed).",
       dimension="speed", unit="kt", low=30, high=120, default=None, nullable=True,
       null_meaning="computed from the trim", kinds=TAKEOFF_KINDS),
    _K("procedure", "end_height", "number",
       "Wheel height that ends the takeoff (35 ft CTO, 50 ft AEO per FAR 29).",
       dimension="length", unit="ft", low=1, high=400,
       default={"continued_takeoff": 35, "all_engines_takeoff": 50, "category_a_takeoff": 35},
       kinds=TAKEOFF_KINDS),
    _K("procedure", "toss_margin", "number",
       "After a failure with V_CDP below TOSS the pilot accelerates to TOSS plus this margin "
       "(a pilot aims a little above the speed he must reach, not at it).",
       dimension="speed", unit="kt", low=0, high=10, default=0.5, kinds=CDP_KINDS),
    _K("procedure", "speed_tolerance", "number",
       "One tolerance for 'at TOSS': the continued takeoff's end point (35 ft at TOSS, "
       "climbing) and the FAR 29.61 hold after it count TAS >= TOSS - this as at TOSS.",
       dimension="speed", unit="kt", low=0, high=2, default=0.5, kinds=CDP_KINDS),
    # engine failure
    _K("engine_failure", "at", "choice",
       "Where one engine fails: at the decision point (cdp), at a time after brake release, "
       "a distance from the start, a lowest-wheel height on the climb or an airspeed on the "
       "all-engines path, or not at all (none).", choices=FAILURE_POINTS,
       default={"continued_takeoff": "cdp", "all_engines_takeoff": "none",
                "category_a_takeoff": "cdp"}, kinds=TAKEOFF_KINDS),
    _K("engine_failure", "time", "number", "Time after brake release of a failure at 'time'.",
       dimension="time", unit="s", low=0, high=600, default=None, nullable=True,
       null_meaning="not used (required with at: time)", kinds=FAILURE_KINDS),
    _K("engine_failure", "distance", "number",
       "Distance from the start of a failure at 'distance'.",
       dimension="length", unit="ft", low=0, high=20000, default=None, nullable=True,
       null_meaning="not used (required with at: distance)", kinds=FAILURE_KINDS),
    _K("engine_failure", "height", "number",
       "Lowest-wheel height on the climb of a failure at 'height'.",
       dimension="length", unit="ft", low=1, high=1000, default=None, nullable=True,
       null_meaning="not used (required with at: height)", kinds=FAILURE_KINDS),
    _K("engine_failure", "airspeed", "number",
       "True airspeed (forward) of a failure at 'airspeed'.",
       dimension="speed", unit="kt", low=0, high=150, default=None, nullable=True,
       null_meaning="not used (required with at: airspeed)", kinds=FAILURE_KINDS),
    _K("engine_failure", "recognition_time", "number",
       "Pilot recognition time (FAR 29.55(c)): after the failure the controls stay where they "
       "were for this long before the pilot acts. Default 1 s, the usual Category A "
       "allowance (the 1-s corrective-action delay of [CFR29.143](e); docs/references.md).",
       dimension="time", unit="s", low=0, high=5, default=1.0, kinds=FAILURE_KINDS),
    # stop
    _K("stop", "max_time", "number", "Simulated time limit after the settle phase.",
       dimension="time", unit="s", low=0.1, high=900, default=120),
    _K("stop", "max_distance", "number", "Stop once this far down the runway.",
       dimension="length", unit="ft", low=0, high=20000, default=None, nullable=True,
       null_meaning="no distance limit"),
    # outputs
    _K("outputs", "history_rate", "number", "Rate at which the trajectory is recorded.",
       dimension="frequency", unit="hz", low=1, high=1000, default=50),
    # simulation
    _K("simulation", "timestep", "number", "Physics time step.",
       dimension="time", unit="s", low=0.0001, high=0.01, default=None, nullable=True,
       null_meaning="the model's own"),
    _K("simulation", "integrator", "choice", "MuJoCo integrator.", choices=INTEGRATORS,
       default=None, nullable=True, null_meaning="the model's own"),
    _K("simulation", "settle_time", "number",
       "The aircraft settles on its gear (no clock running) before the procedure starts.",
       dimension="time", unit="s", low=0, high=10, default=3),
)
del _K

SECTIONS = ("vehicle", "environment", "initial", "pilot", "procedure", "engine_failure",
            "stop", "outputs", "simulation")
TOP_LEVEL_KEYS = ("name", "description") + SECTIONS

GROUPS: dict[tuple[str, str], dict] = {
    ("environment", "temperature"): {"required": False},
    ("procedure", "tow"): {"required": True},
}

_SPECS: dict[str, tuple[KeySpec, ...]] = {
    s: tuple(k for k in SCHEMA if k.section == s) for s in ("",) + SECTIONS
}
_TOP = {k.name: k for k in _SPECS[""]}


def _spec(section: str, name: str) -> KeySpec:
    return next(k for k in _SPECS[section] if k.name == name)


def _group_members(spec: KeySpec) -> tuple[KeySpec, ...]:
    return tuple(k for k in _SPECS[spec.section] if k.group == spec.group)


def _alternatives(spec: KeySpec) -> str:
    """'gross_weight_lb or gross_weight_kg'."""
    names = spec.spellings
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " or " + names[-1]


# --------------------------------------------------------------------------------------------
# The SI objects
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class VehicleConfig:
    """Vehicle choice and loading."""

    model: str              # bundled vehicle name, e.g. "apache"
    gross_weight: float     # [kg] take-off mass


@dataclass(frozen=True)
class EnvironmentConfig:
    """Ambient conditions and runway."""

    pressure_altitude: float = 0.0   # [m] geopotential pressure altitude of the runway
    temperature: float = atmosphere.SEA_LEVEL_TEMPERATURE  # [K] outside air temperature
    wind_speed: float = 0.0          # [m/s]
    wind_from: float = 0.0           # [rad] from the runway heading: 0 headwind, +pi/2 left
    runway_slope: float = 0.0        # [-] rise over run, positive uphill
    runway_width: float = 75.0 * units.FT   # [m]
    runway_length: float | None = None      # [m] available from the start; None: no limit
    runway_friction: float | None = None    # [-]; None: the vehicle's dry value

    @property
    def headwind(self) -> float:
        """Wind component along the runway toward the aircraft (headwind > 0) [m/s]."""
        return self.wind_speed * math.cos(self.wind_from)

    @property
    def isa_deviation(self) -> float:
        """Outside air temperature minus ISA at the pressure altitude [K]."""
        return self.temperature - atmosphere.isa_temperature(self.pressure_altitude)

    def atmosphere(self) -> atmosphere.Atmosphere:
        """Air state at the runway."""
        return atmosphere.atmosphere(self.pressure_altitude, self.temperature)

    @property
    def density_altitude(self) -> float:
        """[m]"""
        return self.atmosphere().density_altitude


@dataclass(frozen=True)
class InitialConfig:
    """Initial state at release."""

    distance: float = 0.0      # [m] start position along the runway
    drop_height: float = 0.0   # [m] wheel height above the runway at release
    speed: float = 0.0         # [m/s] initial ground speed along the runway
    airspeed: float | None = None  # [m/s] airborne start in the level trim; None: on the gear
    wheel_height: float = 100 * units.FT  # [m] wheel height of an airborne start


@dataclass(frozen=True)
class PilotConfig:
    """Who flies."""

    controller: str = "none"          # "none" or "module.path:ClassName"
    gain_scale: float = 1.0           # [-] global scale on all pilot gains
    update_rate: float = 125.0        # [Hz] pilot update rate (controls held in between)
    gains_file: str | None = None     # absolute path of a gains YAML, or None


@dataclass(frozen=True)
class ProcedureConfig:
    """What is flown. Fields that do not belong to ``kind`` are None.

    kinds: ``parked`` (sit on the gear), ``tow`` (tow_speed xor tow_force),
    ``fixed_controls`` (collective, cyclics, pedal held), ``continued_takeoff`` (CTO: an
    engine fails, at the CDP by default, and the takeoff is continued whatever),
    ``all_engines_takeoff`` (AEO), ``category_a_takeoff`` (an engine fails where
    ``engine_failure`` says; recognised before the CDP the takeoff is rejected and the
    aircraft stopped on the runway, at or after it the takeoff is continued: FAR 29.55).
    """

    kind: str
    tow_speed: float | None = None            # [m/s]
    tow_force: float | None = None            # [N]
    collective: float | None = None           # [rad]
    longitudinal_cyclic: float | None = None  # [rad]
    lateral_cyclic: float | None = None       # [rad]
    pedal: float | None = None                # [rad] tail-rotor collective
    ground_roll_torque: float | None = None   # [-] fraction of the vehicle's 100 % torque
    takeoff_torque: float | None = None       # [-]; None: the rating available (engine deck)
    oei_torque: float | None = None           # [-]; None: the OEI contingency rating available
    liftoff_speed: float | None = None        # [m/s] true airspeed
    cdp_height: float | None = None           # [m] wheel height (continued_takeoff only)
    toss: float | None = None                 # [m/s] true airspeed; None: from the trim
    end_height: float | None = None           # [m] wheel height ending the takeoff
    toss_margin: float | None = None          # [m/s] flown above TOSS after the failure
    speed_tolerance: float | None = None      # [m/s] "at TOSS": TAS >= TOSS - this


@dataclass(frozen=True)
class EngineFailureConfig:
    """Where one engine fails, and how long the pilot takes to recognise it."""

    at: str = "none"                  # cdp | time | distance | height | airspeed | none
    time: float | None = None         # [s] after brake release
    distance: float | None = None     # [m] from the start
    height: float | None = None       # [m] lowest-wheel height on the climb
    airspeed: float | None = None     # [m/s] forward true airspeed
    recognition_time: float = 1.0     # [s] controls held after the failure

    @property
    def value(self) -> float | None:
        """The value that goes with ``at`` (SI), None for ``cdp`` and ``none``."""
        return getattr(self, self.at) if self.at in ("time", "distance", "height",
                                                      "airspeed") else None


@dataclass(frozen=True)
class StopConfig:
    """When the run ends."""

    max_time: float = 120.0             # [s]
    max_distance: float | None = None   # [m] along the runway; None: no limit


@dataclass(frozen=True)
class OutputsConfig:
    """What is recorded."""

    history_rate: float = 50.0   # [Hz]


@dataclass(frozen=True)
class SimulationConfig:
    """Numerics."""

    timestep: float | None = None     # [s]; None: the model's own
    integrator: str | None = None     # RK4 | implicitfast | Euler | implicit; None: the model's
    settle_time: float = 3.0          # [s] settling on the gear before the procedure starts


@dataclass(frozen=True)
class Scenario:
    """A validated scenario; every physical field is SI."""

    name: str
    description: str
    source: str                  # the file it came from, or '<string>'
    vehicle: VehicleConfig
    environment: EnvironmentConfig
    initial: InitialConfig
    pilot: PilotConfig
    procedure: ProcedureConfig
    engine_failure: EngineFailureConfig
    stop: StopConfig
    outputs: OutputsConfig
    simulation: SimulationConfig


_SECTION_CLASSES = {
    "vehicle": VehicleConfig,
    "environment": EnvironmentConfig,
    "initial": InitialConfig,
    "pilot": PilotConfig,
    "procedure": ProcedureConfig,
    "engine_failure": EngineFailureConfig,
    "stop": StopConfig,
    "outputs": OutputsConfig,
    "simulation": SimulationConfig,
}
