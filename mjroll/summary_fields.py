"""The summary's output fields: SI name, output key (unit suffix) and factor, and the writer
that turns an SI summary into the suffixed, JSON-ready dict of ``summary.json``.

:data:`SUMMARY_FIELDS` lists the fields every vehicle has, in output order; the per-wheel
fields (:data:`WHEEL_SUMMARY_FIELDS`) come at their marker, one per wheel of the summary
(``tire_load_<wheel>`` ...), so a vehicle with other wheels needs no edit here.

Layer 3: imports only :mod:`mjroll.units` and NumPy.
"""

from __future__ import annotations

import math

import numpy as np

from mjroll import units

__all__ = ["SUMMARY_FIELDS", "WHEEL_SUMMARY_FIELDS", "summary_for_output"]

# Summary fields: (SI name, output key, factor dividing the SI value). Fields absent from a
# run's summary are omitted; string/bool fields are written as they are.
SUMMARY_FIELDS = (
    ("outcome", "outcome", None),
    ("reason", "reason", None),
    ("scenario", "scenario", None),
    ("procedure", "procedure", None),
    ("gross_mass", "gross_weight_lb", units.LB),
    ("weight", "weight_lbf", units.LBF),
    ("distance", "distance_ft", units.FT),
    ("final_ground_speed", "final_ground_speed_kt", units.KT),
    ("tire_load_sum", "tire_load_sum_lbf", units.LBF),
    ("load_sum_error", "load_sum_error_pct", 0.01),
    ("tail_load_fraction", "tail_load_fraction_pct", 0.01),
    ("tail_load_fraction_lever", "tail_load_fraction_lever_arm_pct", 0.01),
    ("<per wheel>", None, None),   # here: WHEEL_SUMMARY_FIELDS for each wheel
    ("settle_time", "settle_time_s", 1.0),
    ("residual_speed", "residual_speed_ft_s", units.FT),
    ("mean_tow_force", "mean_tow_force_lbf", units.LBF),
    ("rolling_drag_predicted", "rolling_drag_predicted_lbf", units.LBF),
    ("tow_drag_error", "tow_drag_error_pct", 0.01),
    ("max_lateral_drift", "max_lateral_drift_ft", units.FT),
    ("max_heading_deviation", "max_heading_deviation_deg", units.DEG),
    # takeoffs: the procedure (what was asked, what was available)
    ("warnings", "warnings", None),
    ("liftoff_speed", "liftoff_speed_kt", units.KT),
    ("toss", "toss_kt", units.KT),
    ("v_min", "v_min_kt", units.KT),
    ("v_y", "v_y_kt", units.KT),
    ("cdp_height", "cdp_height_ft", units.FT),
    ("end_height", "end_height_ft", units.FT),
    ("ground_roll_torque", "ground_roll_torque_pct", 0.01),
    ("takeoff_torque_commanded", "takeoff_torque_pct", 0.01),
    ("oei_torque_commanded", "oei_torque_pct", 0.01),
    ("takeoff_torque_available", "takeoff_torque_available_pct", 0.01),
    ("oei_torque_available", "oei_torque_available_pct", 0.01),
    ("engine_failure_at", "engine_failure_at", None),
    ("decision", "decision", None),
    ("failure_limited_by", "failure_limited_by", None),
    ("recognition_time", "recognition_time_s", 1.0),
    # takeoffs: the distances (a success only; mjroll.metrics)
    ("liftoff_distance", "liftoff_distance_ft", units.FT),
    ("cdp_distance", "cdp_distance_ft", units.FT),
    ("cto_distance", "cto_distance_ft", units.FT),
    ("takeoff_distance", "takeoff_distance_ft", units.FT),
    ("rto_distance", "rto_distance_ft", units.FT),
    ("time", "time_s", 1.0),
    # a failed takeoff: how far it got
    ("partial_liftoff_distance", "partial_liftoff_distance_ft", units.FT),
    ("partial_cdp_distance", "partial_cdp_distance_ft", units.FT),
    ("partial_cto_distance", "partial_cto_distance_ft", units.FT),
    ("partial_takeoff_distance", "partial_takeoff_distance_ft", units.FT),
    ("partial_rto_distance", "partial_rto_distance_ft", units.FT),
    # a rejected takeoff
    ("stop_time", "stop_time_s", 1.0),
    ("recognition_to_stop_time", "recognition_to_stop_time_s", 1.0),
    ("touchdown_distance", "touchdown_distance_ft", units.FT),
    ("touchdown_sink_rate", "touchdown_sink_rate_ft_s", units.FT),
    ("peak_deceleration", "peak_deceleration_g", units.G0),
    ("max_height_after_recognition", "max_height_after_recognition_ft", units.FT),
    # takeoffs: events and path
    ("rotation_distance", "rotation_distance_ft", units.FT),
    ("liftoff_time", "liftoff_time_s", 1.0),
    ("liftoff_speed_reached", "liftoff_speed_reached_kt", units.KT),
    ("cdp_time", "cdp_time_s", 1.0),
    ("cdp_speed", "cdp_speed_kt", units.KT),
    ("engine_failure_time", "engine_failure_time_s", 1.0),
    ("engine_failure_distance", "engine_failure_distance_ft", units.FT),
    ("engine_failure_height", "engine_failure_height_ft", units.FT),
    ("engine_failure_airspeed", "engine_failure_airspeed_kt", units.KT),
    ("recognition_height", "recognition_height_ft", units.FT),
    ("recognition_airspeed", "recognition_airspeed_kt", units.KT),
    ("recognition_rotor_speed", "recognition_rotor_speed_pct", 0.01),
    ("failure_to_end_time", "failure_to_end_time_s", 1.0),
    ("min_wheel_height", "min_wheel_height_ft", units.FT),
    ("min_wheel_height_wheel", "min_wheel_height_wheel", None),
    ("min_wheel_height_distance", "min_wheel_height_distance_ft", units.FT),
    ("max_climb_rate", "max_climb_rate_fpm", units.FPM),
    ("min_climb_rate", "min_climb_rate_fpm", units.FPM),
    ("final_climb_rate", "final_climb_rate_fpm", units.FPM),
    ("final_speed", "final_speed_kt", units.KT),
    ("hold_min_height", "hold_min_height_ft", units.FT),
    ("hold_min_speed", "hold_min_speed_kt", units.KT),
    ("hold_climb_rate", "hold_climb_rate_fpm", units.FPM),
    ("check_no_ground_contact", "check_no_ground_contact", None),
    ("check_floor_ok", "check_floor_15ft", None),
    ("check_toss_reached", "check_toss_reached", None),
    ("check_cto_reached", "check_end_reached", None),
    ("check_end_held", "check_end_held", None),
    ("check_contingency_ok", "check_contingency_2p5min", None),
    ("contingency_time_used", "contingency_time_used_s", 1.0),
    ("over_torque_time", "over_torque_time_s", 1.0),
    ("max_torque_shortfall", "max_torque_shortfall_pct", 0.01),
    ("min_rotor_speed", "min_rotor_speed_pct", 0.01),
    ("trim_torque", "trim_torque_pct", 0.01),
    ("trim_pitch", "trim_pitch_deg", units.DEG),
    ("trim_roll", "trim_roll_deg", units.DEG),
    ("final_tas", "final_tas_kt", units.KT),
    ("final_torque", "final_torque_pct", 0.01),
    ("simulated_time", "simulated_time_s", 1.0),
    ("wall_time", "wall_time_s", 1.0),
    ("steps", "steps", None),
    ("timestep", "timestep_s", 1.0),
    ("early_stop", "early_stop", None),
    ("forked_at", "forked_at_s", 1.0),
    ("real_time_factor", "real_time_factor", None),
)

WHEEL_SUMMARY_FIELDS = (
    ("tire_load", "lbf", units.LBF),
    ("tire_deflection", "in", units.IN),
    ("strut_stroke", "in", units.IN),
    ("strut_stroke_fraction", "pct", 0.01),
    ("peak_tire_load", "lbf", units.LBF),
    ("landing_peak_tire_load", "lbf", units.LBF),
)
"""Per-wheel summary fields: (SI name, unit suffix, factor); the summary holds
``<name>_<wheel>`` for the vehicle's wheels, written as ``<name>_<wheel>_<suffix>``."""


def _wheel_summary_fields(summary: dict) -> list:
    """The (SI name, output key, factor) of the per-wheel fields in ``summary``, quantity by
    quantity, wheels in the summary's order."""
    fixed = {f[0] for f in SUMMARY_FIELDS}
    longest_first = sorted(WHEEL_SUMMARY_FIELDS, key=lambda f: -len(f[0]))
    out = []
    for name, suffix, factor in WHEEL_SUMMARY_FIELDS:
        for key in summary:
            if key in fixed:
                continue
            match = next((f[0] for f in longest_first if key.startswith(f[0] + "_")), None)
            if match == name:
                out.append((key, f"{key}_{suffix}", factor))
    return out


def summary_for_output(summary: dict) -> dict:
    """Convert an SI summary to the suffixed, JSON-ready dict written by the CLI."""
    out = {}
    fields = []
    for f in SUMMARY_FIELDS:
        fields += _wheel_summary_fields(summary) if f[0] == "<per wheel>" else [f]
    for si_name, key, factor in fields:
        if si_name not in summary:
            continue
        value = summary[si_name]
        if isinstance(value, (list, tuple)):
            out[key] = [_json_scalar(v) for v in value]
        elif value is None or isinstance(value, (str, bool)) or factor is None:
            out[key] = _json_scalar(value)
        else:
            out[key] = _json_scalar(float(value) / factor)
    return out


def _json_scalar(value):
    if isinstance(value, (np.floating, float)):
        value = float(value)
        return value if math.isfinite(value) else None
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value
