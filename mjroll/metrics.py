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
``h_min(t) = min over the wheels w of wheel_height_<w>``: the lowest tyre above the runway
[m] (the wheels are the vehicle's: ``wheel_roles`` of :func:`takeoff_metrics`, the history's
``wheel_height_<w>`` channels for :func:`rejected_takeoff_metrics`). Times are elapsed from ``time[0]`` [s]; distances are along the runway
from ``x[0]`` [m].

- **liftoff**: the first instant with ``h_min >= liftoff_height`` (1 ft), i.e. all wheels up;
  ``liftoff_speed_reached`` is the true airspeed there.
- **engine failure**: an *event* recorded by the phase logic at the physics step where it
  happened (:class:`mjroll.phases.Event`, passed as ``failure``: time, distance, lowest-wheel
  height, forward airspeed). Metrics never infer it from a phase label. ``cdp``, if given, is
  the event of crossing the decision point on the climb (the same event when the engine fails
  at the CDP).
- **lowest point after the failure**: the minimum of ``h_min`` over the samples from the
  failure on (the minimum of a piecewise-linear signal lies on a sample); the role of the
  lowest other wheel (``"tail"`` or ``"nose"``) if a wheel that is not ``main`` is strictly the
  lowest there, else ``"main"``.
- **continued-takeoff (CTO) end point**: after the lowest point, the first instant with
  ``h_min >= end_height`` (35 ft by default), at TOSS (``tas >= toss - speed_tolerance``:
  one tolerance here, in ``toss_reached`` and in the hold) and ``climb_rate > 0``. If the
  path after the failure never goes below ``end_height``, it is instead the first instant from
  the failure on at TOSS with ``climb_rate > 0`` [PAPER sec. V, Fig. 6 discussion;
  FAR 29.61].
- **all-engines takeoff point** (``kind="all_engines_takeoff"``): the first instant with
  ``h_min >= end_height`` (50 ft by default) [PAPER sec. IV].
- **the hold after the end point** (FAR 29.61: the rotorcraft "attains and remains at least
  35 ft", "attains and maintains at least V_TOSS" and "establishes a positive rate of climb"):
  over ``[t_end, t_end + hold_time]`` every sample has ``h_min >= end_height`` and
  ``tas >= toss - speed_tolerance``, and both the mean climb rate over the hold and over its
  last 2 s are positive. The history must cover the whole hold (to within one sample
  interval), else the check fails ("not shown"). The hold is a Category A requirement: it is
  not checked for an all-engines takeoff (the paper's X_TO is the 50-ft crossing).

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
- ``floor_ok``: lowest point after the failure ``>= floor_height`` (15 ft); applies only when
  the failure happened above ``floor_height`` (FAR 29.59(c): no descent below 15 ft when the
  decision point is above 15 ft), else True.
- ``toss_reached``: ``tas >= toss - speed_tolerance`` on some sample from the failure on.
- ``cto_reached``: the end point of the procedure was reached (the CTO end point for a
  continued takeoff, the 50 ft takeoff point for an all-engines takeoff).
- ``end_held``: the hold after the end point (above).
- ``contingency_ok``: time from the failure to the CTO end point ``<= contingency_limit``
  (150 s, the 2.5-min OEI contingency rating); False when the end point is never reached.

For ``kind="all_engines_takeoff"`` the OEI checks (``floor_ok``, ``toss_reached``,
``contingency_ok``) do not apply and are True. A continued takeoff without a failure event
fails ``toss_reached`` and ``cto_reached``. ``outcome_hint`` is None when every check passes,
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

from mjroll.layout import history_wheels
from mjroll.units import FT, KT

REQUIRED_KEYS = ("time", "x", "y", "tas", "climb_rate", "phase")
"""The history keys every reduction needs, beside ``wheel_height_<w>`` of each wheel."""
KINDS = ("continued_takeoff", "all_engines_takeoff")
OUTCOME_HINTS = (
    "ground_contact_after_liftoff",
    "below_15ft",
    "toss_not_reached",
    "cto_not_reached",
    "end_not_held",
    "contingency_exceeded",
)
FINAL_CLIMB_WINDOW = 2.0         # [s] window for final_climb_rate (the end of the run)
SPEED_TOLERANCE = 0.5 * KT
"""[m/s] default of ``procedure.speed_tolerance_kt``: how far below TOSS the airspeed may be
and still be "at TOSS", at the end point and all through the hold after it (FAR 29.61:
"attains and maintains at least V_TOSS"). One tolerance for both: the pilot flies TOSS plus
``procedure.toss_margin_kt`` (0.5 kt), so the tolerance absorbs the last creep of the speed
toward its target from below, not a shortfall; well inside the airspeed-system error FAR
29.1323 allows (3 % or 5 kt). 1 kt was tried: a liftoff 2 kt below TOSS then "ended" at the
failure itself (the climb of the all-engines path still positive, the airspeed already within
1 kt of TOSS), and the hold failed while the pilot accelerated on. mjroll's choice, stated
before use."""
HOLD_TIME = 10.0
"""[s] default length of the hold after the end point (mjroll choice; FAR 29.61 gives none)."""



def required_keys(wheels) -> tuple:
    """The history keys a reduction needs for the wheels named ``wheels``."""
    return REQUIRED_KEYS[:-1] + tuple(f"wheel_height_{w}" for w in wheels) + REQUIRED_KEYS[-1:]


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


def _validated_arrays(history, wheels):
    """Check keys, shapes and lengths; return (numeric arrays dict, phase array of str)."""
    if not wheels:
        raise ValueError("takeoff_metrics: no wheels (history channels wheel_height_<w>)")
    keys = required_keys(wheels)
    for key in keys:
        if key not in history:
            raise ValueError(f"takeoff_metrics: history is missing the required key {key!r}")
    arrays = {}
    for key in keys:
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
    for key in keys:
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


def _event_value(event, name):
    """An attribute of an event (object or mapping) or None."""
    if event is None:
        return None
    if isinstance(event, dict):
        return event.get(name)
    return getattr(event, name, None)


def takeoff_metrics(
    history,
    *,
    toss,
    wheel_roles,
    kind="continued_takeoff",
    failure=None,
    cdp=None,
    end_height=None,
    hold_time=HOLD_TIME,
    contingency_limit,
    floor_height=15.0 * FT,
    liftoff_height=1.0 * FT,
    speed_tolerance=SPEED_TOLERANCE,
) -> dict:
    """Reduce a recorded roll-on takeoff to distances, heights, speeds and FAR 29 checks.

    Definitions, interpolation and checks are described in the module docstring
    ([PAPER] sections IV and V; FAR 29.59, 29.61).

    Parameters
    ----------
    history : mapping of str -> 1-D array
        Equal-length arrays, SI: ``time`` [s], ``x`` (along the runway) [m], ``y`` (lateral
        offset from the centreline) [m], ``tas`` [m/s], ``climb_rate`` [m/s],
        ``wheel_height_<w>`` of each wheel (lowest point of each tyre above the runway) [m],
        and ``phase`` (str). May be empty or truncated.
    toss : float
        Takeoff safety speed, true airspeed [m/s] (61 kt = 31.4 m/s in the paper).
    wheel_roles : mapping of str -> str
        The vehicle's wheels, name -> role (``main``, ``tail`` or ``nose``), in their order
        (:attr:`mjroll.vehicles.VehicleSpec.wheels`).
    kind : {"continued_takeoff", "all_engines_takeoff"}
        Procedure flown.
    failure : Event or mapping, optional
        The engine-failure event (``time`` [s] after ``time[0]``, ``distance`` [m] from
        ``x[0]``, ``height`` [m], ``airspeed`` [m/s]); None when no engine failed.
    cdp : Event or mapping, optional
        The decision-point crossing on the climb, if it happened.
    end_height : float, optional
        Wheel height that ends the takeoff [m]; default 35 ft (CTO) or 50 ft (AEO).
    hold_time : float
        Length of the FAR 29.61 hold after the end point [s].
    contingency_limit : float
        Longest allowed time from the failure to the CTO end point [s]: the vehicle's OEI
        contingency rating (150 s = 2.5 min for the AH-64A's T700s).
    floor_height : float
        FAR 29.59(c) minimum wheel height after the failure [m] (15 ft).
    liftoff_height : float
        Wheel height that defines liftoff [m] (1 ft).
    speed_tolerance : float
        [m/s] how far below TOSS is still at TOSS, at the end point and in the hold
        (:data:`SPEED_TOLERANCE`).

    Returns
    -------
    dict
        SI scalars, None where the history does not reach the quantity:

        - ``liftoff_distance`` [m], ``liftoff_time`` [s], ``liftoff_speed_reached`` [m/s]
        - ``cdp_distance`` [m], ``cdp_time`` [s], ``cdp_speed`` [m/s] (from ``cdp``)
        - ``engine_failure_time`` [s], ``engine_failure_distance`` [m],
          ``engine_failure_height`` [m], ``engine_failure_airspeed`` [m/s] (from ``failure``)
        - ``min_wheel_height`` [m], ``min_wheel_height_wheel`` (``"main"``, or the role of the
          lowest other wheel: ``"tail"``, ``"nose"``),
          ``min_wheel_height_distance`` [m], ``min_wheel_height_time`` [s] (after the failure)
        - ``cto_distance`` [m], ``cto_time`` [s], ``failure_to_end_time`` [s] (CTO)
        - ``takeoff_distance`` [m], ``takeoff_time`` [s] (all-engines takeoff)
        - ``max_climb_rate`` [m/s] (liftoff to the failure, or to the end without one),
          ``min_climb_rate`` [m/s] (after the failure), ``final_climb_rate`` [m/s] (time mean
          over the last 2 s of the run)
        - ``hold_min_height`` [m], ``hold_min_speed`` [m/s], ``hold_climb_rate`` [m/s] (mean
          over the hold), ``hold_end_reason`` (str: what failed in the hold, or "")
        - ``final_speed`` [m/s] (last sample)
        - ``max_lateral_drift`` [m] (max ``|y - y[0]|``)
        - ``checks``: dict of bool (``no_ground_contact``, ``floor_ok``, ``toss_reached``,
          ``cto_reached``, ``end_held``, ``contingency_ok``)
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
    wheels = tuple(wheel_roles)
    arrays, _phase = _validated_arrays(history, wheels)
    heights = [arrays[f"wheel_height_{w}"] for w in wheels]
    n = len(arrays["time"])
    continued = kind == "continued_takeoff"
    if end_height is None:
        end_height = 35.0 * FT if continued else 50.0 * FT

    out = {key: None for key in (
        "liftoff_distance", "liftoff_time", "liftoff_speed_reached",
        "cdp_distance", "cdp_time", "cdp_speed",
        "engine_failure_time", "engine_failure_distance", "engine_failure_height",
        "engine_failure_airspeed",
        "min_wheel_height", "min_wheel_height_wheel", "min_wheel_height_distance",
        "min_wheel_height_time",
        "cto_distance", "cto_time", "failure_to_end_time",
        "takeoff_distance", "takeoff_time",
        "max_climb_rate", "min_climb_rate", "final_climb_rate", "final_speed",
        "hold_min_height", "hold_min_speed", "hold_climb_rate",
        "max_lateral_drift",
    )}
    out["hold_end_reason"] = ""
    out["kind"] = kind

    if n:
        time = arrays["time"] - arrays["time"][0]
        x = arrays["x"] - arrays["x"][0]
    else:
        time = arrays["time"]
        x = arrays["x"]
    tas = arrays["tas"]
    climb = arrays["climb_rate"]
    main = [h for h, w in zip(heights, wheels) if wheel_roles[w] == "main"]
    others = [(h, wheel_roles[w]) for h, w in zip(heights, wheels) if wheel_roles[w] != "main"]
    h_min = np.minimum.reduce(heights)

    def all_wheels_at_least(height):
        return [(h, height, False) for h in heights]

    # Liftoff.
    liftoff = _first_crossing(time, x, all_wheels_at_least(liftoff_height), 0 if n else None)
    if liftoff is not None:
        out["liftoff_distance"], out["liftoff_time"] = liftoff.distance, liftoff.time
        i = liftoff.index
        a = 0.0 if i == 0 or time[i] == time[i - 1] else (
            (liftoff.time - time[i - 1]) / (time[i] - time[i - 1]))
        out["liftoff_speed_reached"] = float(tas[i - 1] + a * (tas[i] - tas[i - 1])) if i else float(tas[0])

    # Decision point and engine failure: events.
    if cdp is not None:
        out["cdp_time"] = _event_value(cdp, "time")
        out["cdp_distance"] = _event_value(cdp, "distance")
        out["cdp_speed"] = _event_value(cdp, "airspeed")
    fail_index = None
    if failure is not None:
        t_fail = float(_event_value(failure, "time"))
        out["engine_failure_time"] = t_fail
        out["engine_failure_distance"] = _event_value(failure, "distance")
        out["engine_failure_height"] = _event_value(failure, "height")
        out["engine_failure_airspeed"] = _event_value(failure, "airspeed")
        if n:
            k = int(np.searchsorted(time, t_fail - 1e-9))
            fail_index = k if k < n else None

    if fail_index is not None:
        low = fail_index + int(np.argmin(h_min[fail_index:]))
        out["min_wheel_height"] = float(h_min[low])
        lowest_main = min(h[low] for h in main)
        lowest_other = min(others, key=lambda o: o[0][low]) if others else None
        out["min_wheel_height_wheel"] = (lowest_other[1] if lowest_other is not None
                                         and lowest_other[0][low] < lowest_main else "main")
        out["min_wheel_height_distance"] = float(x[low])
        out["min_wheel_height_time"] = float(time[low])
        out["min_climb_rate"] = float(np.min(climb[fail_index:]))
        if continued:
            if h_min[low] < end_height:
                conds = all_wheels_at_least(end_height) + [(tas, toss - speed_tolerance, False),
                                                        (climb, 0.0, True)]
                cto = _first_crossing(time, x, conds, low)
            else:
                cto = _first_crossing(time, x, [(tas, toss - speed_tolerance, False),
                                                 (climb, 0.0, True)],
                                      fail_index)
            if cto is not None:
                out["cto_distance"], out["cto_time"] = cto.distance, cto.time
                out["failure_to_end_time"] = cto.time - out["engine_failure_time"]

    end = None
    if not continued:
        end = _first_crossing(time, x, all_wheels_at_least(end_height), 0 if n else None)
        if end is not None:
            out["takeoff_distance"], out["takeoff_time"] = end.distance, end.time
    elif out["cto_time"] is not None:
        end = cto

    if n:
        out["final_speed"] = float(tas[-1])
        t_start = max(time[-1] - FINAL_CLIMB_WINDOW, time[0])
        later = time > t_start
        window_t = np.concatenate(([t_start], time[later]))
        window_c = np.concatenate(([np.interp(t_start, time, climb)], climb[later]))
        out["final_climb_rate"] = _time_mean(window_t, window_c)

    # The hold after the end point (FAR 29.61), for a continued takeoff.
    end_held = not continued
    if end is not None and continued:
        t_end = end.time
        # the run stops on the physics step where the hold is over; the record may end up to
        # one sample interval before that
        spacing = float(np.max(np.diff(time))) if n > 1 else 0.0
        if time[-1] < t_end + hold_time - spacing - 1e-9:
            out["hold_end_reason"] = (f"the run ended {time[-1] - t_end:.1f} s after the end "
                                      f"point, before the {hold_time:g}-s hold was shown")
        else:
            inside = (time >= t_end) & (time <= t_end + hold_time + 1e-9)
            t_w = np.concatenate(([t_end], time[inside]))
            h_w = np.concatenate(([np.interp(t_end, time, h_min)], h_min[inside]))
            v_w = np.concatenate(([np.interp(t_end, time, tas)], tas[inside]))
            c_w = np.concatenate(([np.interp(t_end, time, climb)], climb[inside]))
            out["hold_min_height"] = float(np.min(h_w[1:])) if len(h_w) > 1 else float(h_w[0])
            out["hold_min_speed"] = float(np.min(v_w))
            out["hold_climb_rate"] = _time_mean(t_w, c_w)
            last = t_w >= t_w[-1] - FINAL_CLIMB_WINDOW
            late_climb = _time_mean(t_w[last], c_w[last])
            reasons = []
            if out["hold_min_height"] < end_height - 1e-9:
                reasons.append(f"the wheels went back down to {out['hold_min_height'] / FT:.1f} ft "
                               f"(below {end_height / FT:g} ft)")
            if out["hold_min_speed"] < toss - speed_tolerance:
                reasons.append(f"the airspeed fell to {out['hold_min_speed'] / KT:.1f} kt "
                               f"(below TOSS {toss / KT:.1f} kt less {speed_tolerance / KT:g} kt)")
            if not (out["hold_climb_rate"] > 0.0 and late_climb > 0.0):
                reasons.append(f"no positive rate of climb (mean {out['hold_climb_rate'] / FT * 60:.0f} "
                               f"ft/min, last 2 s {late_climb / FT * 60:.0f} ft/min)")
            out["hold_end_reason"] = "; ".join(reasons)
            end_held = not reasons

    # Maximum climb rate from the liftoff instant to the failure (or the end of the run).
    if liftoff is not None:
        last = fail_index if fail_index is not None else n - 1
        if time[last] >= liftoff.time:
            inside = (time > liftoff.time) & (np.arange(n) <= last)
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
        h_fail = out["engine_failure_height"]
        floor_applies = h_fail is not None and h_fail > floor_height
        floor_ok = not (floor_applies and min_h is not None and min_h < floor_height)
        toss_reached = fail_index is not None and bool(np.any(tas[fail_index:] >= toss - speed_tolerance))
        cto_reached = out["cto_distance"] is not None
        contingency_ok = cto_reached and out["failure_to_end_time"] <= contingency_limit
    else:
        floor_ok = toss_reached = contingency_ok = True
        cto_reached = out["takeoff_distance"] is not None
    checks = {
        "no_ground_contact": bool(no_ground_contact),
        "floor_ok": bool(floor_ok),
        "toss_reached": bool(toss_reached),
        "cto_reached": bool(cto_reached),
        "end_held": bool(end_held),
        "contingency_ok": bool(contingency_ok),
    }
    out["checks"] = checks
    order = ("no_ground_contact", "floor_ok", "toss_reached", "cto_reached", "end_held",
             "contingency_ok")
    out["outcome_hint"] = next(
        (hint for name, hint in zip(order, OUTCOME_HINTS) if not checks[name]), None
    )

    for key, value in out.items():
        if isinstance(value, float):
            out[key] = _none_if_nan(value)
    return out


def rejected_takeoff_metrics(history, *, stop=None, touchdown=None, recognition=None,
                             liftoff=None) -> dict:
    """Reduce a rejected takeoff (FAR 29.62) to its distance and loads.

    Parameters
    ----------
    history : mapping of str -> 1-D array
        As for :func:`takeoff_metrics`, plus ``ground_speed`` [m/s].
    stop, touchdown, recognition, liftoff : Event or mapping, optional
        The events of the phase logic (times [s] and distances [m] from the start).

    Returns
    -------
    dict
        SI: ``rto_distance`` [m] (from the start to the full stop, FAR 29.62) and
        ``stop_time`` [s], None if it did not stop; ``touchdown_distance`` [m] and
        ``touchdown_sink_rate`` [m/s] (> 0 down) of a reject after liftoff;
        ``recognition_to_stop_time`` [s]; ``peak_deceleration`` [m/s^2] (largest fall of the
        ground speed per second after the recognition, from the 50-Hz record averaged over
        0.2 s); ``max_height_after_recognition`` [m].
    """
    wheels = history_wheels(history)
    arrays, _ = _validated_arrays(history, wheels)
    time = arrays["time"] - arrays["time"][0] if len(arrays["time"]) else arrays["time"]
    out = {"rto_distance": None, "stop_time": None, "touchdown_distance": None,
           "touchdown_sink_rate": None, "recognition_to_stop_time": None,
           "peak_deceleration": None, "max_height_after_recognition": None}
    if stop is not None:
        out["rto_distance"] = _event_value(stop, "distance")
        out["stop_time"] = _event_value(stop, "time")
    if touchdown is not None:
        out["touchdown_distance"] = _event_value(touchdown, "distance")
        climb = _event_value(touchdown, "climb_rate")
        if climb is not None:
            out["touchdown_sink_rate"] = -float(climb)
    if recognition is not None:
        t_r = float(_event_value(recognition, "time"))
        if stop is not None:
            out["recognition_to_stop_time"] = out["stop_time"] - t_r
        gs = np.asarray(history.get("ground_speed", np.zeros_like(time)), dtype=float)
        after = time >= t_r
        if np.count_nonzero(after) > 11:
            t_a, v_a = time[after], gs[after]
            lag = 10  # samples: 0.2 s at 50 Hz
            decel = -(v_a[lag:] - v_a[:-lag]) / (t_a[lag:] - t_a[:-lag])
            out["peak_deceleration"] = float(np.max(decel))
        h_min = np.minimum.reduce([arrays[f"wheel_height_{w}"] for w in wheels])
        if np.any(after):
            out["max_height_after_recognition"] = float(np.max(h_min[after]))
    for key, value in out.items():
        if isinstance(value, float):
            out[key] = _none_if_nan(value)
    return out
