"""Checks of mjroll.metrics on synthetic trajectories built here.

The trajectories come from a tiny state machine stepped at a coarse sample interval, so that
crossings fall between samples: a ground roll accelerating to the liftoff speed, an AEO climb at
1200 ft/min up to the CDP, then (OEI) a descent at 900 ft/min while accelerating to the TOSS and
a climb at 100 ft/min [PAPER sec. V, Fig. 5h]. Expected crossing instants come either from hand
arithmetic or from an independent dense oracle (signals resampled by np.interp on a 1e-4 s grid,
first fine instant where the condition holds).
"""

import numpy as np
import pytest

from mjroll.metrics import OUTCOME_HINTS, required_keys, takeoff_metrics
from mjroll.units import FPM, FT, KT

TOSS = 61.0 * KT
WHEELS = ("wheel_height_left", "wheel_height_right", "wheel_height_tail")
ROLES = {"left": "main", "right": "main", "tail": "tail"}   # the test histories' wheels
ORACLE_STEP = 1e-4   # [s]


def build_run(
    *,
    dt=0.5,
    v_liftoff=45.0 * KT,
    ground_accel=1.3,
    aeo_climb=1200.0 * FPM,
    tail_climb_ratio=0.95,
    cdp_height=74.0 * FT,
    dip_rate=-900.0 * FPM,
    oei_accel=2.6,
    toss=TOSS,
    oei_climb=100.0 * FPM,
    climbout_time=20.0,
    tail_offset_oei=-0.15,
    lateral_rate=0.02,
    engine_failure=True,
    aeo_end_height=60.0 * FT,
    descent_after_toss=0.0,
):
    """Step a synthetic roll-on takeoff and return its history (SI arrays).

    Rates are constant over each interval and change only at samples, so heights and airspeed
    are exactly piecewise linear between samples. The tail wheel climbs at ``tail_climb_ratio``
    of the main-wheel rate during the AEO climb, and sits ``tail_offset_oei`` [m] relative to
    the main wheels from the sample after the CDP on (negative: tail lowest). The right wheel
    is 0.02 m above the left one once airborne. ``descent_after_toss`` [s] keeps descending
    that long at the TOSS before the 100 ft/min climbout.
    """
    t, x, y, v, h_main, h_tail = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    phase = "ground_roll"
    rows = []
    climbout_start = None
    toss_time = None
    while True:
        # Rates for the interval starting at this sample, keyed on the state (as phases.py would).
        if phase == "ground_roll" and v >= v_liftoff:
            phase = "aeo_climb"
        if phase == "aeo_climb" and engine_failure and min(h_main, h_tail) >= cdp_height:
            phase = "oei"
        if phase == "ground_roll":
            accel, vz_main, vz_tail = ground_accel, 0.0, 0.0
        elif phase == "aeo_climb":
            accel, vz_main, vz_tail = 0.0, aeo_climb, tail_climb_ratio * aeo_climb
        else:
            if v < toss:
                accel, vz_main = oei_accel, dip_rate
            else:
                toss_time = t if toss_time is None else toss_time
                if t - toss_time < descent_after_toss - 1e-9:
                    accel, vz_main = 0.0, dip_rate
                else:
                    accel, vz_main = 0.0, oei_climb
                    climbout_start = t if climbout_start is None else climbout_start
            # Bring the tail to its OEI offset from the main wheels over one interval.
            vz_tail = vz_main + (h_main + tail_offset_oei - h_tail) / dt
        done = (phase == "oei" and climbout_start is not None and t - climbout_start >= climbout_time) \
            or (phase == "aeo_climb" and not engine_failure and h_tail >= aeo_end_height)
        if done:
            phase = "end"
        rows.append((t, x, y, v, vz_main, h_main, h_main + (0.02 if h_main > 0 else 0.0),
                     h_tail, phase))
        if done:
            break
        # Keep the airspeed at the threshold exactly when an acceleration would overshoot it.
        target = v_liftoff if phase == "ground_roll" else toss
        v_next = min(v + accel * dt, target) if accel > 0 else v
        x += 0.5 * (v + v_next) * dt
        y += lateral_rate * dt
        v = v_next
        h_main += vz_main * dt
        h_tail += vz_tail * dt
        t += dt
        assert t < 500.0, "synthetic run did not terminate"
    cols = list(zip(*rows))
    history = {
        "time": np.array(cols[0]),
        "x": np.array(cols[1]),
        "y": np.array(cols[2]),
        "tas": np.array(cols[3]),
        "climb_rate": np.array(cols[4]),
        "wheel_height_left": np.array(cols[5]),
        "wheel_height_right": np.array(cols[6]),
        "wheel_height_tail": np.array(cols[7]),
        "phase": np.array(cols[8], dtype=str),
    }
    return history


def dense_first(history, condition, t_from=0.0):
    """Independent oracle: first instant >= t_from on a fine grid where ``condition`` holds.

    Returns (elapsed time [s], interpolated distance [m]).
    """
    time = history["time"]
    fine = np.arange(t_from, time[-1] + ORACLE_STEP / 2, ORACLE_STEP)
    sig = {k: np.interp(fine, time, history[k]) for k in history if k != "phase"}
    sig["h_min"] = np.minimum.reduce([sig[w] for w in WHEELS])
    mask = condition(sig)
    assert mask.any(), "oracle: condition never holds"
    j = int(np.argmax(mask))
    return fine[j] - time[0], float(np.interp(fine[j], time, history["x"]) - history["x"][0])


def failure_event(history, height=None):
    """The engine-failure event of a synthetic run: its state at the first 'oei' sample (where
    the builder, like mjroll.phases, fails the engine), times and distances from the start."""
    oei = np.flatnonzero(history["phase"] == "oei")
    if not oei.size:
        return None
    k = int(oei[0])
    h_min = min(history[w][k] for w in WHEELS)
    return {"time": float(history["time"][k] - history["time"][0]),
            "distance": float(history["x"][k] - history["x"][0]),
            "height": float(h_min if height is None else height),
            "airspeed": float(history["tas"][k])}


def metrics(history, failure_height=None, **kw):
    kw.setdefault("toss", TOSS)
    kw.setdefault("contingency_limit", 150.0)  # a 2.5-min rating (test input)
    kw.setdefault("wheel_roles", ROLES)
    if kw.get("kind", "continued_takeoff") == "continued_takeoff" and "failure" not in kw:
        kw["failure"] = failure_event(history, failure_height)
    return takeoff_metrics(history, **kw)


# ------------------------------------------------------------------ interpolation by hand
def test_liftoff_interpolated_by_hand():
    # Four samples, 1 s apart; the tail is the last wheel up. Left/right cross 1 ft = 0.3048 m
    # inside [1, 2] s at fractions 0.508 and 0.2; the tail (0.1 -> 0.5 m) at 0.512 -> all up.
    h = {
        "time": np.array([0.0, 1.0, 2.0, 3.0]),
        "x": np.array([0.0, 10.0, 30.0, 60.0]),
        "y": np.zeros(4),
        "tas": np.array([20.0, 21.0, 22.0, 23.0]),
        "climb_rate": np.array([0.0, 0.5, 0.5, 0.5]),
        "wheel_height_left": np.array([0.0, 0.0, 0.6, 1.2]),
        "wheel_height_right": np.array([0.0, 0.2, 0.72, 1.2]),
        "wheel_height_tail": np.array([0.0, 0.1, 0.5, 1.0]),
        "phase": np.array(["ground_roll", "ground_roll", "aeo_climb", "aeo_climb"]),
    }
    m = takeoff_metrics(h, toss=TOSS, kind="all_engines_takeoff", contingency_limit=150.0,
                        wheel_roles=ROLES)
    f = (0.3048 - 0.1) / 0.4    # the tail wheel, the largest fraction of the three
    assert m["liftoff_time"] == pytest.approx(1.0 + f, abs=1e-12)
    assert m["liftoff_distance"] == pytest.approx(10.0 + 20.0 * f, abs=1e-12)
    # Climb rate interpolated at the liftoff instant and the later samples.
    assert m["max_climb_rate"] == pytest.approx(0.5)
    assert m["takeoff_distance"] is None and m["outcome_hint"] == "cto_not_reached"


def test_offset_start_time_and_position_are_removed():
    h = build_run()
    base = metrics(h)
    shifted = dict(h, time=h["time"] + 100.0, x=h["x"] + 500.0, y=h["y"] - 3.0)
    m = metrics(shifted)
    fail = failure_event(h)
    m = metrics(shifted, failure=fail)     # events are relative to the start already
    for key in ("liftoff_distance", "liftoff_time", "engine_failure_distance",
                "engine_failure_time", "cto_distance", "cto_time", "min_wheel_height_distance",
                "max_lateral_drift"):
        assert m[key] == pytest.approx(base[key], abs=1e-9), key


# ------------------------------------------------------------------ continued takeoff with a dip
def test_continued_takeoff_with_dip_matches_dense_oracle():
    h = build_run()
    m = metrics(h)
    t_lo, x_lo = dense_first(h, lambda s: s["h_min"] >= 1.0 * FT)
    assert m["liftoff_time"] == pytest.approx(t_lo, abs=2 * ORACLE_STEP)
    assert m["liftoff_distance"] == pytest.approx(x_lo, abs=2 * ORACLE_STEP * 45 * KT)

    k = int(np.flatnonzero(h["phase"] == "oei")[0])
    assert m["engine_failure_time"] == h["time"][k] and m["engine_failure_distance"] == h["x"][k]
    assert m["engine_failure_airspeed"] == pytest.approx(45.0 * KT)
    assert min(h[w][k] for w in WHEELS) >= 74 * FT > min(h[w][k - 1] for w in WHEELS)

    h_min = np.minimum.reduce([h[w] for w in WHEELS])
    low = k + int(np.argmin(h_min[k:]))
    assert m["min_wheel_height"] == pytest.approx(h_min[low])
    assert 15 * FT < m["min_wheel_height"] < 35 * FT      # the path dips below the CTO height
    assert m["min_wheel_height_distance"] == pytest.approx(h["x"][low])

    t_cto, x_cto = dense_first(
        h, lambda s: (s["h_min"] >= 35 * FT) & (s["tas"] >= TOSS) & (s["climb_rate"] > 0),
        t_from=h["time"][low]
    )
    assert m["cto_time"] == pytest.approx(t_cto, abs=2 * ORACLE_STEP)
    assert m["cto_distance"] == pytest.approx(x_cto, abs=2 * ORACLE_STEP * TOSS)
    assert (m["cto_time"] > m["min_wheel_height_time"] > m["engine_failure_time"]
            > m["liftoff_time"])
    assert m["failure_to_end_time"] == pytest.approx(m["cto_time"] - m["engine_failure_time"])
    assert all(m["checks"].values()) and m["outcome_hint"] is None


def test_climb_rates_speed_and_drift():
    h = build_run(lateral_rate=0.02)
    m = metrics(h)
    assert m["max_climb_rate"] == pytest.approx(1200 * FPM)
    assert m["min_climb_rate"] == pytest.approx(-900 * FPM)
    assert m["final_climb_rate"] == pytest.approx(100 * FPM)
    assert m["final_speed"] == pytest.approx(TOSS)
    assert m["max_lateral_drift"] == pytest.approx(0.02 * (h["time"][-1] - h["time"][0]))
    # A burst after the CDP and one before liftoff are outside the max_climb_rate window.
    k = int(np.flatnonzero(h["phase"] == "oei")[0])
    rate = h["climb_rate"].copy()
    rate[k + 3] = rate[1] = 3000 * FPM
    assert metrics(dict(h, climb_rate=rate))["max_climb_rate"] == pytest.approx(1200 * FPM)


@pytest.mark.parametrize("tail_offset, wheel", [(-0.15, "tail"), (0.15, "main")])
def test_wheel_setting_the_minimum(tail_offset, wheel):
    m = metrics(build_run(tail_offset_oei=tail_offset))
    assert m["min_wheel_height_wheel"] == wheel


def test_final_climb_rate_is_a_time_mean_over_the_last_two_seconds():
    h = build_run(climbout_time=20.0)
    oei = (h["phase"] == "oei") | (h["phase"] == "end")
    t_last = h["time"][-1]
    window = oei & (h["time"] >= t_last - 2.0 - 1e-9)
    rate = h["climb_rate"].copy()
    rate[oei & ~window] = -500 * FPM            # outside the window: must not count
    rate[window] = 500 * FPM
    assert metrics(dict(h, climb_rate=rate))["final_climb_rate"] == pytest.approx(500 * FPM)
    # A ramp c = 2 (t - t_last) [m/s]: its time mean over [t_last - 2, t_last] is -2 m/s.
    rate[oei] = 2.0 * (h["time"][oei] - t_last)
    m = metrics(dict(h, climb_rate=rate))
    assert m["final_climb_rate"] == pytest.approx(-2.0)
    assert m["min_climb_rate"] == pytest.approx(rate[oei].min())


# ------------------------------------------------------------------ never below 35 ft
def test_path_never_below_35ft_uses_toss_and_positive_climb():
    # CDP at 120 ft: the dip ends well above 35 ft, 1 s after the TOSS is reached.
    h = build_run(cdp_height=120 * FT, descent_after_toss=1.0)
    m = metrics(h)
    assert m["min_wheel_height"] > 35 * FT
    t_cto, x_cto = dense_first(
        h, lambda s: (s["tas"] >= TOSS) & (s["climb_rate"] > 0.0), t_from=m["engine_failure_time"]
    )
    assert m["cto_time"] == pytest.approx(t_cto, abs=2 * ORACLE_STEP)
    assert m["cto_distance"] == pytest.approx(x_cto, abs=2 * ORACLE_STEP * TOSS)
    # Not the 35 ft rule (already met at the CDP), and inside the interval where the climb
    # rate goes from -900 to +100 ft/min: crossing at 0.9 of it.
    i = int(np.searchsorted(h["time"], m["cto_time"]))
    assert h["climb_rate"][i - 1] < 0 < h["climb_rate"][i]
    f = (0 - h["climb_rate"][i - 1]) / (h["climb_rate"][i] - h["climb_rate"][i - 1])
    assert f == pytest.approx(0.9)
    assert m["cto_distance"] == pytest.approx(h["x"][i - 1] + f * (h["x"][i] - h["x"][i - 1]))
    assert m["outcome_hint"] is None


def test_liftoff_above_toss_cto_at_the_cdp():
    # V_LO = 65 kt > TOSS, CDP at 35 ft: already climbing above the TOSS at the CDP [PAPER V].
    h = build_run(v_liftoff=65 * KT, cdp_height=35 * FT)
    m = metrics(h)
    assert m["cto_distance"] == pytest.approx(m["engine_failure_distance"])
    assert m["cto_time"] == pytest.approx(m["engine_failure_time"])
    assert m["outcome_hint"] is None


# ------------------------------------------------------------------ all engines
def test_all_engines_takeoff_to_50ft():
    h = build_run(engine_failure=False, aeo_end_height=60 * FT)
    assert "oei" not in set(h["phase"])
    m = metrics(h, kind="all_engines_takeoff")
    t_to, x_to = dense_first(h, lambda s: s["h_min"] >= 50 * FT)
    assert m["takeoff_time"] == pytest.approx(t_to, abs=2 * ORACLE_STEP)
    assert m["takeoff_distance"] == pytest.approx(x_to, abs=2 * ORACLE_STEP * 45 * KT)
    assert m["takeoff_distance"] > m["liftoff_distance"]
    assert m["engine_failure_distance"] is None and m["cto_distance"] is None
    assert m["min_wheel_height"] is None
    assert m["final_climb_rate"] == pytest.approx(1200 * FPM)   # the end of the record
    assert m["max_climb_rate"] == pytest.approx(1200 * FPM)
    assert all(m["checks"].values()) and m["outcome_hint"] is None


def test_all_engines_takeoff_not_reaching_50ft():
    h = build_run(engine_failure=False, aeo_end_height=40 * FT)
    m = metrics(h, kind="all_engines_takeoff")
    assert m["takeoff_distance"] is None
    assert m["checks"]["cto_reached"] is False and m["outcome_hint"] == "cto_not_reached"


# ------------------------------------------------------------------ failures
def test_dip_below_15ft_fails_the_floor():
    h = build_run(cdp_height=55 * FT, climbout_time=40.0)  # the dip loses ~48 ft: lowest ~7 ft
    m = metrics(h)
    assert 0.0 < m["min_wheel_height"] < 15 * FT
    assert m["checks"]["floor_ok"] is False
    assert m["outcome_hint"] == "below_15ft"
    # The rule applies only to failures (decision points) above 15 ft (FAR 29.59(c)).
    m_low_cdp = metrics(h, failure_height=15 * FT)
    assert m_low_cdp["checks"]["floor_ok"] is True
    assert m_low_cdp["outcome_hint"] is None


def test_ground_contact_after_liftoff():
    h = build_run(cdp_height=40 * FT, dip_rate=-1500 * FPM, oei_accel=1.0)
    for w in WHEELS:
        h[w] = np.maximum(h[w], 0.0)      # the tyres stop on the runway
    m = metrics(h)
    assert m["min_wheel_height"] == 0.0
    assert m["checks"]["no_ground_contact"] is False
    assert m["outcome_hint"] == "ground_contact_after_liftoff"
    # Zero heights during the ground roll alone are not a contact.
    assert metrics(build_run())["checks"]["no_ground_contact"] is True


def test_toss_not_reached():
    h = build_run()
    m = metrics(h, toss=TOSS + 1.0)
    assert m["checks"]["toss_reached"] is False
    assert m["cto_distance"] is None and m["checks"]["cto_reached"] is False
    assert m["outcome_hint"] == "toss_not_reached"


def test_cto_not_reached_when_run_ends_below_35ft():
    h = build_run(climbout_time=2.0)        # climbs only ~3 ft after the low point
    m = metrics(h)
    assert m["min_wheel_height"] < 35 * FT
    assert m["checks"]["toss_reached"] is True and m["checks"]["cto_reached"] is False
    assert m["cto_time"] is None
    assert m["outcome_hint"] == "cto_not_reached"


def test_contingency_exceeded():
    h = build_run()
    m = metrics(h, contingency_limit=1.0)
    assert m["failure_to_end_time"] > 1.0
    assert m["checks"]["contingency_ok"] is False
    assert m["outcome_hint"] == "contingency_exceeded"
    assert metrics(h, contingency_limit=m["failure_to_end_time"] + 1e-9)["outcome_hint"] is None


# ------------------------------------------------------------------ robustness and validation
def _prefix(h, n):
    return {k: v[:n] for k, v in h.items()}


def test_truncated_before_liftoff_returns_nones():
    h = build_run()
    ground = int(np.flatnonzero(h["phase"] == "aeo_climb")[0])
    m = metrics(_prefix(h, ground))
    for key in ("liftoff_distance", "liftoff_time", "engine_failure_distance",
                "engine_failure_time", "min_wheel_height", "min_wheel_height_wheel",
                "cto_distance", "cto_time", "max_climb_rate", "min_climb_rate"):
        assert m[key] is None, key
    assert m["checks"]["cto_reached"] is False and m["checks"]["toss_reached"] is False
    assert m["outcome_hint"] == "toss_not_reached"


@pytest.mark.parametrize("kind", ["continued_takeoff", "all_engines_takeoff"])
def test_every_prefix_is_handled(kind):
    h = build_run(dt=1.0)
    for n in range(len(h["time"]) + 1):
        m = metrics(_prefix(h, n), kind=kind)
        assert m["outcome_hint"] is None or m["outcome_hint"] in OUTCOME_HINTS
        assert set(m["checks"]) == {"no_ground_contact", "floor_ok", "toss_reached",
                                    "cto_reached", "end_held", "contingency_ok"}
        if n == 0:
            assert m["max_lateral_drift"] is None and m["liftoff_distance"] is None


def test_empty_history():
    m = metrics({k: np.array([]) for k in required_keys(ROLES)})
    assert m["liftoff_distance"] is None and m["cto_distance"] is None
    assert m["outcome_hint"] == "toss_not_reached"


@pytest.mark.parametrize("key", required_keys(ROLES))
def test_missing_key_is_named(key):
    h = build_run()
    fail = failure_event(h)
    del h[key]
    with pytest.raises(ValueError, match=f"'{key}'"):
        metrics(h, failure=fail)


def test_unequal_lengths_and_bad_kind_raise():
    h = build_run()
    h["tas"] = h["tas"][:-1]
    with pytest.raises(ValueError, match="tas"):
        metrics(h)
    with pytest.raises(ValueError, match="kind"):
        metrics(build_run(), kind="rejected_takeoff")
