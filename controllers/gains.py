"""The paper pilot's gains file: what it holds (:data:`GAIN_KEYS`) and its loader.

A vehicle's folder holds the gains of the paper pilot for that aircraft
(``assets/<vehicle>/paper_pilot.yaml``); a scenario's ``pilot.gains_file`` replaces it.
:func:`load_gains` reads it with the strict reader (:mod:`mjroll.yamlio`: no duplicate keys,
no aliases, size-capped, ``1e-3`` a number), converts the suffixed keys with the one suffix
table (:data:`mjroll.suffixes.SUFFIXES`: ``_deg``, ``_deg_s``, ``_fpm``, ``_ft``, ``_s``) and
raises :class:`PilotGainsError` (an :class:`mjroll.errors.InputDataError`, one line naming
the file, the key, the value and what is allowed) on any problem: an unknown section or key
(with the nearest valid one), a value that is not a finite number, a time or rate limit that
is not positive, a lower control or attitude limit not below its upper one, a roll limit that
is not positive, a missing gain. A file it loads builds the pilot (the blocks' own checks
cannot fail on it with a valid time step).

Imports only the input layer of mjroll (no numba, no MuJoCo), so ``mjroll validate`` can load
a vehicle's gains cheaply.
"""

from __future__ import annotations

import copy
import difflib
import functools
import math
from pathlib import Path

from mjroll import yamlio
from mjroll.errors import InputDataError, one_line, show
from mjroll.suffixes import factor, split_suffix

__all__ = ["GAIN_KEYS", "GROUND_TECHNIQUES", "PilotGainsError", "load_gains"]

_CONVERTED = ("_deg_s", "_deg", "_fpm", "_ft", "_s")
"""Suffixes of gains converted to SI (the key loses its suffix in the loaded dict)."""
_NON_NEGATIVE = {("biodynamic_filter", "tau_p_s")}
"""Times that may be zero (a pure delay of zero is no delay); every other ``_s`` or
``_deg_s`` gain must be positive."""


def show_value(value) -> str:
    return one_line(show(value))


GAIN_KEYS = {
    "schedule": ("gain_rise", "gain_fall"),
    "biodynamic_filter": ("tau_p_s", "t_lead_s", "t_lag_i_s", "t_lag_n_s"),
    "collective": ("kp", "ki", "kd", "min_deg", "max_deg", "rate_limit_deg_s", "rotor_speed_ref",
                   "rotor_speed_gain", "rotor_speed_warning", "droop_rate_limit_deg_s", "weight_on_wheels_min", "weight_on_wheels_gain"),
    "longitudinal": ("speed_kp", "speed_ki", "climb_accel", "speed_jerk", "oei_accel",
                     "vy_accel", "ground_technique", "ground_speed_kp", "ground_speed_ki",
                     "ground_speed_tilt_max_deg",
                     "ground_disc_tilt_deg", "ground_tilt_thrust_gain",
                     "ground_disc_tilt_max_deg", "ground_kp", "ground_ki",
                     "trim_time_constant_s", "pitch_rate_limit_deg_s", "pitch_min_deg",
                     "pitch_max_deg", "rod_limit_fpm", "rod_gain", "pitch_time_constant_s",
                     "pitch_rate_kp", "pitch_rate_ki", "min_deg", "max_deg"),
    "lateral": ("offset_kp", "offset_ki", "drift_kd", "roll_limit_deg", "ground_offset_kp",
                "ground_drift_kd", "roll_kp", "roll_ki", "roll_kd", "min_deg", "max_deg",
                "collective_coupling"),
    "directional": ("offset_kp", "heading_kp", "heading_ki", "heading_kd", "min_deg", "max_deg",
                    "collective_coupling"),
    "reject": ("flat_collective_deg", "brake_after_collective_deg", "decel", "max_pitch_deg",
               "max_sink_rate_fpm", "touchdown_sink_rate_fpm", "flare_time_constant_s",
               "climb_gain", "cushion_height_ft"),
}
"""Every gain the paper pilot reads, by section (the unit suffix as written in a gains file).
The values are the vehicle's: each bundled vehicle has a gains file for this pilot
(``assets/<vehicle>/paper_pilot.yaml``); a scenario's ``pilot.gains_file`` replaces it. Every
key must be given: there are no defaults in code."""


GROUND_TECHNIQUES = ("track_v_lo", "fixed_tilt")
"""``longitudinal.ground_technique``, the one gain that is a name: how the stick flies the
ground roll. ``track_v_lo``: the paper's, the disc tilt from a PI on the speed error to V_LO
(``ground_speed_kp``, ``ground_speed_ki``, at most ``ground_speed_tilt_max_deg``);
``fixed_tilt``: the disc held at ``ground_disc_tilt_deg``. Loaded as its index here."""
_CHOICES = {("longitudinal", "ground_technique"): GROUND_TECHNIQUES}


class PilotGainsError(InputDataError):
    """A bad gains file: the message names the file, key and value."""


def load_gains(path) -> dict:
    """Read a gains file into nested dicts of floats (SI; ``*_deg`` keys converted to rad).

    The file is read with the strict reader (:func:`mjroll.yamlio.read_yaml`: no duplicate
    keys, no aliases, size-capped), and every message shows values bounded, so a
    malicious or broken file gives one short line, never a huge repr. Every key of
    :data:`GAIN_KEYS` is required.
    """
    if path is None:
        raise PilotGainsError("the paper pilot needs a gains file: the vehicle has none for "
                              "it, and pilot.gains_file is not given")
    path = Path(path)
    try:
        st = path.stat()
    except OSError:
        st = None
    if st is not None:   # read once per file version (a sweep builds many pilots)
        return copy.deepcopy(_load_gains(str(path), st.st_mtime_ns, st.st_size))
    return _load_gains(str(path), 0, 0)


@functools.lru_cache(maxsize=16)
def _load_gains(name, mtime_ns, size) -> dict:
    path = Path(name)
    raw = yamlio.read_yaml(path, str(path), PilotGainsError)
    if raw is None:
        raise PilotGainsError(file=path, allowed="file is empty; expected a mapping of channels "
                              f"({', '.join(GAIN_KEYS)})")
    if not isinstance(raw, dict):
        raise PilotGainsError(f"{path}: expected a mapping of channels "
                              f"({', '.join(GAIN_KEYS)}), got {show_value(raw)}")
    unknown = [k for k in raw if k not in GAIN_KEYS]
    if unknown:
        raise PilotGainsError(f"{path}: section {show_value(unknown[0])} is not known; "
                              f"{_nearest(unknown[0], GAIN_KEYS)}allowed: {', '.join(GAIN_KEYS)}")
    # what is given is checked first (a wrong value says more than a missing key), then
    # that nothing is missing
    for section, given in raw.items():
        keys = GAIN_KEYS[section]
        if not isinstance(given, dict):
            raise PilotGainsError(f"{path}: {section}: expected a mapping, got "
                                  f"{show_value(given)}; it holds {', '.join(keys)}")
        for key, value in given.items():
            if key not in keys:
                raise PilotGainsError(f"{path}: {section}.{show_value(key)} is not a known "
                                      f"gain; {_nearest(key, keys)}allowed: "
                                      f"{', '.join(sorted(keys))}")
            choices = _CHOICES.get((section, key))
            if choices is not None:
                if not isinstance(value, str) or value not in choices:
                    raise PilotGainsError(f"{path}: {section}.{key} = {show_value(value)}: "
                                          f"{_nearest(value, choices)}allowed: "
                                          f"{', '.join(choices)}")
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise PilotGainsError(f"{path}: {section}.{key} = {show_value(value)}: allowed: "
                                      "a finite number")
            if key.endswith("_s") and not (value >= 0 if (section, key) in _NON_NEGATIVE
                                           else value > 0):
                sign = ">= 0" if (section, key) in _NON_NEGATIVE else "> 0"
                raise PilotGainsError(f"{path}: {section}.{key} = {show_value(value)}: allowed: "
                                      f"a time or rate limit {sign}")
    out = {}
    for section, keys in GAIN_KEYS.items():
        given = raw.get(section)
        if given is None:
            raise PilotGainsError(f"{path}: {section}: missing section; it holds "
                                  f"{', '.join(keys)} (every gain must be given)")
        sec = {}
        for key in keys:
            if key not in given:
                raise PilotGainsError(f"{path}: {section}.{key}: missing (every gain must be "
                                      "given)")
            value = given[key]
            if (section, key) in _CHOICES:
                sec[key] = float(_CHOICES[section, key].index(value))
                continue
            base, suffix = split_suffix(key, _CONVERTED)
            scale = factor(suffix) if suffix else 1.0
            sec[base] = value * scale if scale != 1.0 else value
        out[section] = sec
    for section, low, high in _ORDERED:
        a, b = out[section][low], out[section][high]
        if not a < b:
            raise PilotGainsError(f"{path}: {section}.{low}_deg = {show_value(raw[section][low + '_deg'])} "
                                  f"and {section}.{high}_deg = {show_value(raw[section][high + '_deg'])}: "
                                  f"allowed: {low} below {high}")
    if not out["lateral"]["roll_limit"] > 0:
        raise PilotGainsError(f"{path}: lateral.roll_limit_deg = "
                              f"{show_value(raw['lateral']['roll_limit_deg'])}: allowed: > 0")
    return out


_ORDERED = (("collective", "min", "max"), ("longitudinal", "min", "max"),
            ("longitudinal", "pitch_min", "pitch_max"), ("lateral", "min", "max"),
            ("directional", "min", "max"))
"""Pairs of limits that must be ordered (the pilot's PIDs and attitude limits are built from
them: a loaded gains file always builds)."""




def _nearest(key, allowed) -> str:
    close = difflib.get_close_matches(str(key), list(allowed), n=1)
    return f"did you mean '{close[0]}'? " if close else ""
