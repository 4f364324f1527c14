"""Takeoff metrics read from a recorded trajectory: distances, heights, FAR 29 checks.

Role
----
Layer 7 (see ``shared/conventions.md``): this module reads a trajectory that the simulation has
already recorded and reduces it to SI scalars. It never runs the simulation and imports only
numpy, math, dataclasses and :mod:`mjroll.units`.

References
----------
[PAPER] "Safety Considerations for Helicopter Roll on Takeoffs" (shared/reference/
roll_on_takeoff_paper.md): section IV (definition of the continued takeoff procedure: ground
roll, AEO climb to the critical decision point, CTO with one engine inoperative, TOSS, the FAR 29
15 ft floor, the 35 ft CTO end point and the 50 ft AEO takeoff point, the 2.5 min contingency
rating) and section V (liftoff distance = all wheels 1 ft above the runway; CTO distance = the
point where a 35 ft wheel height has been attained at an airspeed >= TOSS, or, for paths that
never descend below 35 ft, the point where the TOSS has been attained with a positive rate of
climb; the lowest point may be set by the tail wheel, Fig. 5g).

Definitions
-----------
``h_min(t) = min(wheel_height_left, wheel_height_right, wheel_height_tail)``: the lowest tyre
above the runway [m]. Times are elapsed from ``time[0]`` [s]; distances are along the runway
from ``x[0]`` [m].

- **liftoff**: the first instant with ``h_min >= liftoff_height`` (1 ft), i.e. all wheels up.
- **critical decision point (CDP)**: the first *sample* whose phase is ``"oei"``. The phase is a
  discrete label set by the simulation at the sample where it failed the engine, so the CDP is
  that sample (it is not interpolated); ``cdp_speed`` is the true airspeed there.
- **lowest point after the CDP**: the minimum of ``h_min`` over the samples from the CDP on
  (the minimum of a piecewise-linear signal lies on a sample, so no interpolation is needed);
  ``"tail"`` if the tail wheel is strictly the lowest there, else ``"main"``.
- **continued-takeoff (CTO) point**: after the lowest point, the first instant with
  ``h_min >= cto_height`` (35 ft) *and* ``tas >= toss``. If the path after the CDP never goes
  below ``cto_height``, it is instead the first instant from the CDP on with ``tas >= toss``
  *and* ``climb_rate > 0`` [PAPER sec. V, Fig. 6 discussion].
- **all-engines takeoff point** (``kind="all_engines_takeoff"``): the first instant with
  ``h_min >= takeoff_height`` (50 ft) [PAPER sec. IV].

Interpolation
-------------
Every signal is taken as linear between samples. A crossing instant is found at the first
sample where the whole condition holds; inside the preceding interval each sub-condition
that did not yet hold (each wheel separately, airspeed, climb rate) crosses its threshold at
its own fraction of the interval, and the condition as a whole holds from the largest of
those fractions on. Time and distance are interpolated linearly at that fraction. This is exact
for the piecewise-linear interpolant, except that a condition that holds only strictly inside
one interval (false at both of its samples) is not seen.

FAR 29 checks (``checks``)
--------------------------
- ``no_ground_contact``: no wheel at or below the runway (``h_min <= 0``) after the liftoff.
- ``floor_ok``: lowest point after the CDP ``>= floor_height`` (15 ft); applies only when
  ``cdp_height > floor_height``, else True (also True when there is no path after a CDP).
- ``toss_reached``: ``tas >= toss`` on some sample from the CDP on.
- ``cto_reached``: the end point of the procedure was reached (the CTO point for a continued
  takeoff, the 50 ft takeoff point for an all-engines takeoff).
- ``contingency_ok``: time from the CDP to the CTO point ``<= contingency_limit`` (150 s, the
  2.5 min OEI contingency rating); False when the CTO point is never reached.

For ``kind="all_engines_takeoff"`` the OEI checks (``floor_ok``, ``toss_reached``,
``contingency_ok``) do not apply and are True. ``outcome_hint`` is None when every check passes,
else the name of the first failure, in the order of :data:`OUTCOME_HINTS`.

Limitations
-----------
The function never raises on a short, empty or truncated history: quantities that the history
does not reach are None. Malformed input (a missing key, arrays of unequal length or not 1-D,
an unknown ``kind``) raises ``ValueError``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mjroll.units import FT

REQUIRED_KEYS = (
    "time", "x", "y", "tas", "climb_rate",
    "wheel_height_left", "wheel_height_right", "wheel_height_tail", "phase",
)
KINDS = ("continued_takeoff", "all_engines_takeoff")
OUTCOME_HINTS = (
    "ground_contact_after_liftoff",
    "below_15ft",
    "toss_not_reached",
    "cto_not_reached",
    "contingency_exceeded",
)
FINAL_CLIMB_WINDOW = 2.0         # [s] window at the end of the oei phase for final_climb_rate

_WHEELS = ("wheel_height_left", "wheel_height_right", "wheel_height_tail")


@dataclass(frozen=True)
class _Crossing:
    """A crossing instant: elapsed time [s], distance from x[0] [m], first sample index holding."""

    time: float
    distance: float
    index: int


def _first_crossing(time, x, conditions, start):
    """First instant, from sample ``start`` on, at which every condition holds.

    Parameters
    ----------
    time, x : ndarray
        Sample times [s] and runway distances [m] (already relative to the first sample).
    conditions : list of (ndarray, float, bool)
        ``(signal, threshold, strict)``: the condition is ``signal > threshold`` if ``strict``
        else ``signal >= threshold``.
    start : int or None
        First sample index to search from; None means "nothing to search".

    Returns
    -------
    _Crossing or None
        Interpolated crossing (see the module docstring), or None if never reached.
    """
    n = len(time)
    if start is None or start < 0 or start >= n:
        return None
    ok = np.ones(n - start, dtype=bool)
    for signal, threshold, strict in conditions:
        seg = signal[start:]
        ok &= (seg > threshold) if strict else (seg >= threshold)
    hits = np.flatnonzero(ok)
    if hits.size == 0:
        return None
    i = start + int(hits[0])
    if i == start:
        return _Crossing(float(time[i]), float(x[i]), i)
    fraction = 0.0
    for signal, threshold, strict in conditions:
        a, b = float(signal[i - 1]), float(signal[i])
        held = (a > threshold) if strict else (a >= threshold)
        if not held and b != a:
            # b satisfies the condition and a does not, so b > a and the fraction is in (0, 1].
            fraction = max(fraction, (threshold - a) / (b - a))
    fraction = min(max(fraction, 0.0), 1.0)
    t = time[i - 1] + fraction * (time[i] - time[i - 1])
    d = x[i - 1] + fraction * (x[i] - x[i - 1])
    return _Crossing(float(t), float(d), i)


def _validated_arrays(history):
    """Check keys, shapes and lengths; return (numeric arrays dict, phase array of str)."""
    for key in REQUIRED_KEYS:
        if key not in history:
            raise ValueError(f"takeoff_metrics: history is missing the required key {key!r}")
    arrays = {}
    for key in REQUIRED_KEYS:
        if key == "phase":
            continue
        a = np.asarray(history[key], dtype=float)
        if a.ndim != 1:
            raise ValueError(f"takeoff_metrics: history[{key!r}] must be 1-D, got shape {a.shape}")
        arrays[key] = a
    phase = np.asarray(history["phase"])
    if phase.ndim != 1:
        raise ValueError(f"takeoff_metrics: history['phase'] must be 1-D, got shape {phase.shape}")
    phase = phase.astype(str)
    n = len(arrays["time"])
    for key in REQUIRED_KEYS:
        length = len(phase) if key == "phase" else len(arrays[key])
        if length != n:
            raise ValueError(
                f"takeoff_metrics: history[{key!r}] has {length} samples, 'time' has {n}"
            )
    return arrays, phase


def _time_mean(time, values):
    """Time-weighted (trapezoidal) mean of a piecewise-linear signal [same unit as values]."""
    span = time[-1] - time[0]
    if len(time) < 2 or not span > 0.0:
        return float(values[-1])
    area = float(np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(time)))
    return area / float(span)


def _none_if_nan(value):
    return None if value is None or not math.isfinite(value) else float(value)


def takeoff_metrics(
    history,
    *,
    toss,
    cdp_height,
    kind="continued_takeoff",
    contingency_limit=150.0,
    floor_height=15.0 * FT,
    liftoff_height=1.0 * FT,
    cto_height=35.0 * FT,
    takeoff_height=50.0 * FT,
) -> dict:
    """Reduce a recorded roll-on takeoff to distances, heights, speeds and FAR 29 checks.

    Definitions, interpolation and checks are described in the module docstring
    ([PAPER] sections IV and V).

    Parameters
    ----------
    history : mapping of str -> 1-D array
        Equal-length arrays, SI: ``time`` [s], ``x`` (along the runway) [m], ``y`` (lateral
        offset from the centreline) [m], ``tas`` [m/s], ``climb_rate`` [m/s],
        ``wheel_height_left``, ``wheel_height_right``, ``wheel_height_tail`` (lowest point of
        each tyre above the runway) [m], and ``phase`` (str: ``"ground_roll"``,
        ``"aeo_climb"``, ``"oei"``, ``"end"``). May be empty or truncated.
    toss : float
        Takeoff safety speed, true airspeed [m/s] (61 kt = 31.4 m/s in the paper).
    cdp_height : float
        Critical decision point height [m]; decides whether the 15 ft floor applies.
    kind : {"continued_takeoff", "all_engines_takeoff"}
        Procedure flown: CTO with an engine failure at the CDP, or a normal AEO takeoff to
        ``takeoff_height``.
    contingency_limit : float
        Longest allowed time from the CDP to the CTO point [s] (150 s = 2.5 min OEI rating).
    floor_height : float
        FAR 29 minimum wheel height after the CDP [m] (15 ft).
    liftoff_height : float
        Wheel height that defines liftoff [m] (1 ft).
    cto_height : float
        Wheel height that ends the continued takeoff [m] (35 ft).
    takeoff_height : float
        Wheel height that ends the all-engines takeoff [m] (50 ft).

    Returns
    -------
    dict
        SI scalars, None where the history does not reach the quantity:

        - ``liftoff_distance`` [m], ``liftoff_time`` [s]
        - ``cdp_distance`` [m], ``cdp_time`` [s], ``cdp_speed`` [m/s]
        - ``min_wheel_height`` [m], ``min_wheel_height_wheel`` (``"main"`` or ``"tail"``),
          ``min_wheel_height_distance`` [m], ``min_wheel_height_time`` [s]
        - ``cto_distance`` [m], ``cto_time`` [s], ``cdp_to_cto_time`` [s]
        - ``takeoff_distance`` [m], ``takeoff_time`` [s] (all-engines takeoff only)
        - ``max_climb_rate`` [m/s] (liftoff to CDP, or to the end without a CDP),
          ``min_climb_rate`` [m/s] (oei phase), ``final_climb_rate`` [m/s] (time mean over
          the last 2 s of the oei phase, or the whole phase if shorter)
        - ``final_speed`` [m/s] (last oei sample for a CTO, last sample for an AEO takeoff)
        - ``max_lateral_drift`` [m] (max ``|y - y[0]|``)
        - ``checks``: dict of bool (``no_ground_contact``, ``floor_ok``, ``toss_reached``,
          ``cto_reached``, ``contingency_ok``)
        - ``outcome_hint``: None or one of :data:`OUTCOME_HINTS`
        - ``kind``: the ``kind`` argument

    Raises
    ------
    ValueError
        If a required key is missing (the message names it), arrays are not 1-D or have
        unequal lengths, or ``kind`` is unknown.
    """
    if kind not in KINDS:
        raise ValueError(f"takeoff_metrics: kind must be one of {KINDS}, got {kind!r}")
    arrays, phase = _validated_arrays(history)
    n = len(arrays["time"])
    continued = kind == "continued_takeoff"

    out = {key: None for key in (
        "liftoff_distance", "liftoff_time",
        "cdp_distance", "cdp_time", "cdp_speed",
        "min_wheel_height", "min_wheel_height_wheel", "min_wheel_height_distance",
        "min_wheel_height_time",
        "cto_distance", "cto_time", "cdp_to_cto_time",
        "takeoff_distance", "takeoff_time",
        "max_climb_rate", "min_climb_rate", "final_climb_rate", "final_speed",
        "max_lateral_drift",
    )}
    out["kind"] = kind

    if n:
        time = arrays["time"] - arrays["time"][0]
        x = arrays["x"] - arrays["x"][0]
    else:
        time = arrays["time"]
        x = arrays["x"]
    tas = arrays["tas"]
    climb = arrays["climb_rate"]
    left, right, tail = (arrays[w] for w in _WHEELS)
    h_min = np.minimum(np.minimum(left, right), tail)

    def all_wheels_at_least(height):
        return [(arrays[w], height, False) for w in _WHEELS]

    # Liftoff.
    liftoff = _first_crossing(time, x, all_wheels_at_least(liftoff_height), 0 if n else None)
    if liftoff is not None:
        out["liftoff_distance"], out["liftoff_time"] = liftoff.distance, liftoff.time

    # Critical decision point: the first sample flown with one engine inoperative.
    oei_indices = np.flatnonzero(phase == "oei")
    cdp_index = int(oei_indices[0]) if oei_indices.size else None
    if cdp_index is not None:
        out["cdp_distance"] = float(x[cdp_index])
        out["cdp_time"] = float(time[cdp_index])
        out["cdp_speed"] = float(tas[cdp_index])

        # Lowest point from the CDP on.
        low = cdp_index + int(np.argmin(h_min[cdp_index:]))
        out["min_wheel_height"] = float(h_min[low])
        out["min_wheel_height_wheel"] = "tail" if tail[low] < min(left[low], right[low]) else "main"
        out["min_wheel_height_distance"] = float(x[low])
        out["min_wheel_height_time"] = float(time[low])

        # Climb rates during the oei phase.
        last_oei = int(oei_indices[-1])
        out["min_climb_rate"] = float(np.min(climb[oei_indices]))
        t_seg, c_seg = time[cdp_index:last_oei + 1], climb[cdp_index:last_oei + 1]
        t_start = max(t_seg[-1] - FINAL_CLIMB_WINDOW, t_seg[0])
        later = t_seg > t_start
        window_t = np.concatenate(([t_start], t_seg[later]))
        window_c = np.concatenate(([np.interp(t_start, t_seg, c_seg)], c_seg[later]))
        out["final_climb_rate"] = _time_mean(window_t, window_c)

        # Continued-takeoff point.
        if continued:
            if h_min[low] < cto_height:
                cto = _first_crossing(
                    time, x, all_wheels_at_least(cto_height) + [(tas, toss, False)], low
                )
            else:
                cto = _first_crossing(
                    time, x, [(tas, toss, False), (climb, 0.0, True)], cdp_index
                )
            if cto is not None:
                out["cto_distance"], out["cto_time"] = cto.distance, cto.time
                out["cdp_to_cto_time"] = cto.time - out["cdp_time"]
            out["final_speed"] = float(tas[last_oei])

    # All-engines takeoff point.
    if not continued:
        takeoff = _first_crossing(time, x, all_wheels_at_least(takeoff_height), 0 if n else None)
        if takeoff is not None:
            out["takeoff_distance"], out["takeoff_time"] = takeoff.distance, takeoff.time
        if n:
            out["final_speed"] = float(tas[-1])

    # Maximum climb rate from the liftoff instant to the CDP (or the end of the run).
    if liftoff is not None:
        end = cdp_index if cdp_index is not None else n - 1
        if time[end] >= liftoff.time:
            inside = (time > liftoff.time) & (np.arange(n) <= end)
            values = np.concatenate(([np.interp(liftoff.time, time, climb)], climb[inside]))
            out["max_climb_rate"] = float(np.max(values))

    if n:
        out["max_lateral_drift"] = float(np.max(np.abs(arrays["y"] - arrays["y"][0])))

    # FAR 29 checks.
    if liftoff is not None:
        after = time > liftoff.time
        no_ground_contact = not bool(np.any(h_min[after] <= 0.0))
    else:
        no_ground_contact = True
    if continued:
        min_h = out["min_wheel_height"]
        floor_ok = not (cdp_height > floor_height and min_h is not None and min_h < floor_height)
        toss_reached = cdp_index is not None and bool(np.any(tas[cdp_index:] >= toss))
        cto_reached = out["cto_distance"] is not None
        contingency_ok = cto_reached and out["cdp_to_cto_time"] <= contingency_limit
    else:
        floor_ok = toss_reached = contingency_ok = True
        cto_reached = out["takeoff_distance"] is not None
    checks = {
        "no_ground_contact": bool(no_ground_contact),
        "floor_ok": bool(floor_ok),
        "toss_reached": bool(toss_reached),
        "cto_reached": bool(cto_reached),
        "contingency_ok": bool(contingency_ok),
    }
    out["checks"] = checks
    order = ("no_ground_contact", "floor_ok", "toss_reached", "cto_reached", "contingency_ok")
    out["outcome_hint"] = next(
        (hint for name, hint in zip(order, OUTCOME_HINTS) if not checks[name]), None
    )

    for key, value in out.items():
        if isinstance(value, float):
            out[key] = _none_if_nan(value)
    return out
