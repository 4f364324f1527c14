"""Declaring force-model parameters: every field is aircraft data read from the data file.

The parameter classes of the force models (:class:`mjroll.rotor.RotorParams`,
:class:`mjroll.aero.SurfaceParams`, :class:`mjroll.engine.EngineParams`, ...) hold aircraft
data and nothing else, so none of their fields has a default: a value the data file does not
give is an error (:func:`mjroll.aircraft_data.load_aircraft_data`), never a number from the code. Each
field is declared with :func:`parameter`, which records

- ``unit``: the SI unit suffix of its data-file key (``"_kg_m2"`` for ``flap_inertia``, so the
  key is ``flap_inertia_kg_m2``; ``""`` for a dimensionless value or a name that carries its
  own unit such as ``oei_30min_pct``). :data:`UNIT_SUFFIXES` lists the other suffixes the file
  may use for the same quantity (``area_ft2`` for ``area_m2``) and their factors into SI;
- ``doc``: what the value is, with its SI unit, for the error that names a missing key;
- ``kind``: ``"number"`` (a finite real), ``"integer"``, ``"bool"`` or ``"choice"`` (one of
  ``choices``).

The conversion factors come from the one unit-suffix table, :data:`mjroll.suffixes.SUFFIXES`.
:data:`SIGN` says, for every field name of the force-model parameter classes, whether the
physical value must be positive (a mass, a radius, an area, a rotor speed, a time constant)
or non-negative (an inertia that may be left out, a spring that may be absent), or may take
any sign (an angle, a slope, an offset); the loader refuses a value of the wrong sign with
the file, key, value and what is allowed, before a class's own cross-checks run. A test
checks every field of every parameter class is in the table, so a new parameter needs a
decision.

A second aircraft is then a new data file: the code supplies no number for it.
"""

from __future__ import annotations

from dataclasses import Field, field

from mjroll.suffixes import factor as _factor

__all__ = ["KINDS", "UNIT_SUFFIXES", "POSITIVE", "NON_NEGATIVE", "ANY_SIGN", "SIGN", "sign_ok",
           "parameter"]

KINDS = ("number", "integer", "bool", "choice")

# SI unit suffix of a key -> every suffix the data file may use for that quantity, with the
# factor that turns a value in that unit into SI. A suffix that is not listed for the field's
# quantity is an error (``radius_ft2`` is not a length).
_ACCEPTED = {
    "": ("",),
    "_m": ("_m",),
    "_m2": ("_m2", "_ft2"),
    "_m3": ("_m3",),
    "_rad": ("_rad", "_deg"),
    "_per_rad": ("_per_rad",),
    "_m2_per_rad": ("_m2_per_rad",),
    "_m3_per_rad": ("_m3_per_rad",),
    "_rad_per_s": ("_rad_per_s",),
    "_kg": ("_kg",),
    "_kg_m": ("_kg_m",),
    "_kg_m2": ("_kg_m2",),
    "_n_m_per_rad": ("_n_m_per_rad",),
    "_n_m_s_per_rad": ("_n_m_s_per_rad",),
    "_s": ("_s",),
    "_w": ("_w", "_shp"),
    "_m_per_s": ("_m_per_s", "_kt"),
}
UNIT_SUFFIXES = {si: {s: (_factor(s) if s else 1.0) for s in accepted}
                 for si, accepted in _ACCEPTED.items()}
"""SI suffix of a field -> every suffix the data file may use for it -> factor into SI."""

POSITIVE, NON_NEGATIVE, ANY_SIGN = "> 0", ">= 0", "any sign"
SIGN = {
    # rotors
    "radius": POSITIVE, "chord": POSITIVE, "n_blades": POSITIVE, "hinge_offset": NON_NEGATIVE,
    "twist": ANY_SIGN, "lift_slope": POSITIVE, "delta0": NON_NEGATIVE, "delta2": NON_NEGATIVE,
    "tip_loss": POSITIVE, "root_cutout": NON_NEGATIVE, "flap_inertia": POSITIVE,
    "flap_mass_moment": POSITIVE, "blade_mass": POSITIVE, "flap_spring": NON_NEGATIVE,
    "flap_damper": NON_NEGATIVE, "delta3": ANY_SIGN, "omega_nominal": POSITIVE,
    "ground_effect_min_z_over_r": POSITIVE, "induced_power_factor": POSITIVE,
    "induced_power_factor_mu": NON_NEGATIVE,
    # fuselage and download
    "flat_plate_area": POSITIVE, "side_drag_area": POSITIVE, "vertical_drag_area": POSITIVE,
    "lift_q0": ANY_SIGN, "lift_q_alpha": ANY_SIGN, "side_q_beta": ANY_SIGN,
    "roll_q_beta": ANY_SIGN, "pitch_q0": ANY_SIGN, "pitch_q_alpha": ANY_SIGN,
    "yaw_q_beta": ANY_SIGN, "area": POSITIVE, "drag_coefficient": NON_NEGATIVE,
    "depth": POSITIVE, "half_length": POSITIVE,
    # lifting surfaces and the stabilator schedule
    "span": POSITIVE, "section_lift_slope": POSITIVE, "span_efficiency": POSITIVE,
    "zero_lift_angle": ANY_SIGN, "stall_angle_positive": ANY_SIGN,
    "stall_angle_negative": ANY_SIGN, "stall_rounding": POSITIVE, "post_stall_blend": POSITIVE,
    "cd0": NON_NEGATIVE, "cd90": POSITIVE, "incidence": ANY_SIGN,
    "speed_1": POSITIVE, "speed_2": POSITIVE, "speed_3": POSITIVE,
    "incidence_1": ANY_SIGN, "incidence_2": ANY_SIGN, "incidence_3": ANY_SIGN,
    # wake and the tail-rotor / fin interaction
    "far_wake_ratio": POSITIVE, "growth_length_ratio": POSITIVE, "edge_width_ratio": POSITIVE,
    "max_skew_angle": POSITIVE, "fin_area_blocked": NON_NEGATIVE,
    "k_block_pusher": NON_NEGATIVE, "k_block_tractor": NON_NEGATIVE, "k_power": NON_NEGATIVE,
    "k_wake_pusher": NON_NEGATIVE, "k_wake_tractor": NON_NEGATIVE,
    # engine and drive
    "count": POSITIVE, "power_100pct": POSITIVE, "transmission_limit_pct": POSITIVE,
    "aeo_engine_limit_pct": POSITIVE, "oei_contingency_pct": POSITIVE,
    "oei_contingency_duration": POSITIVE, "oei_30min_pct": POSITIVE,
    "ground_roll_pct": POSITIVE, "failure_time_constant": POSITIVE,
    "oei_rise_time_constant": POSITIVE, "accessory_power": NON_NEGATIVE,
    "transmission_efficiency": POSITIVE, "lapse_temperature_exponent": ANY_SIGN,
    "over_torque_tolerance_pct": NON_NEGATIVE, "main_hub_inertia": NON_NEGATIVE,
    "drive_inertia": NON_NEGATIVE, "governor_time_constant": POSITIVE,
    "min_rotor_speed_pct": POSITIVE,
}
"""Field name -> the sign its physical value must have (:data:`POSITIVE`,
:data:`NON_NEGATIVE` or :data:`ANY_SIGN`); numbers and integers only."""


def sign_ok(name: str, value: float) -> bool:
    """Whether ``value`` (SI) has the sign :data:`SIGN` allows for the field ``name``
    (True for a name not in the table: the class's own checks decide)."""
    rule = SIGN.get(name, ANY_SIGN)
    return value > 0 if rule == POSITIVE else value >= 0 if rule == NON_NEGATIVE else True


def parameter(unit: str, doc: str, *, kind: str = "number", choices=()) -> Field:
    """A required dataclass field holding one aircraft-data value (no default).

    Parameters
    ----------
    unit : str
        SI unit suffix of the data-file key, a key of :data:`UNIT_SUFFIXES`.
    doc : str
        What the value is, with its SI unit in brackets.
    kind : {"number", "integer", "bool", "choice"}
        How the loader checks the value.
    choices : sequence of str
        The allowed values of a ``"choice"``.
    """
    if unit not in UNIT_SUFFIXES:
        raise ValueError(f"unit suffix {unit!r}; allowed: {', '.join(map(repr, UNIT_SUFFIXES))}")
    if kind not in KINDS:
        raise ValueError(f"kind {kind!r}; allowed: {', '.join(KINDS)}")
    if (kind == "choice") != bool(choices):
        raise ValueError("choices are given for, and only for, kind 'choice'")
    return field(metadata={"unit": unit, "doc": doc, "kind": kind,
                           "choices": tuple(choices)})
