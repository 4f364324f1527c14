"""The continued takeoff after a recognised failure: where it ends, and what the recognition
time does to it (issue 19).

- **The end point.** The continued takeoff ends where the wheels pass 35 ft at TOSS and
  climbing, "at TOSS" with one tolerance (``procedure.speed_tolerance_kt``, 0.5 kt) for the end
  point and the hold, the pilot flying TOSS + 0.5 kt. Checked against a brute-force reading of
  the recorded path written here, with the issue's 0.5 kt: after the lowest point,
  the first sample with every wheel at or above 35 ft and the airspeed within 0.5 kt of TOSS
  (or above). Before the pilot flew TOSS + a margin, the speed crept up
  to TOSS from below and the end slid 620 ft (4178 -> 4799 ft) over 0.04 kt.
- **The recognition time** from 0 to 2 s in 0.1-s steps (paper_fig5, failure at the CDP, a
  continued takeoff): the CTO and the lowest rotor speed change smoothly with it while the
  takeoff succeeds; where it stops succeeding the run says whether the aircraft (the rotor
  below the floor with the controls still held) or the technique limits it, and the
  history agrees.
"""

import numpy as np
import pytest

from mjroll import units
from mjroll.config import builtin_scenario_path, load_scenario
from mjroll.sim import run

FT, KT = units.FT, units.KT
RECOGNITION_S = [round(0.1 * i, 1) for i in range(21)]


def _run(*overrides):
    return run(load_scenario(builtin_scenario_path("paper_fig5"), overrides=list(overrides)))


def _end_by_brute_force(result, tolerance=0.5 * KT):
    """[m] brute force over the recorded samples: from the lowest point after the failure on,
    the first sample with every wheel at or above 35 ft and TAS >= TOSS - tolerance (and
    climbing); if the path never went below 35 ft, the first sample from the failure on at
    TOSS - tolerance or above and climbing (FAR 29.61 / [PAPER] V, the Fig. 6 discussion)."""
    h, s = result.history, result.summary
    t = h["time"] - h["time"][0]
    x = h["x"] - h["x"][0]
    wheels = [k for k in h if k.startswith("wheel_height_")]
    low = np.minimum.reduce([h[k] for k in wheels])
    k0 = int(np.searchsorted(t, s["engine_failure_time"]))
    lowest = k0 + int(np.argmin(low[k0:]))
    ok = (h["tas"] >= s["toss"] - tolerance) & (h["climb_rate"] > 0.0)
    if low[lowest] < 35 * FT:
        ok &= low >= 35 * FT
        ok[:lowest] = False
    else:
        ok[:k0] = False
    i = int(np.argmax(ok))
    assert ok[i], "no end point in the record"
    return float(x[i]), bool(low[lowest] < 35 * FT)


@pytest.mark.parametrize("recognition_s, cdp_ft", [
    (0.0, 70), (0.5, 74), (0.5, 80), (1.0, 74), (1.0, 85), (1.0, 95), (1.2, 90)])
def test_the_end_is_the_first_35ft_pass_at_toss(recognition_s, cdp_ft):
    """Within 2 % (issue 19) of the brute-force end point; the sample interval (0.02 s, about
    2 ft) is far inside it."""
    r = _run(f"engine_failure.recognition_time_s={recognition_s}",
             f"procedure.cdp_height_ft={cdp_ft}")
    assert r.outcome == "success", r.summary["reason"]
    ref, dipped = _end_by_brute_force(r)
    cto = r.summary["cto_distance"]
    print(f"\nrecognition {recognition_s} s, CDP {cdp_ft} ft: CTO {cto / FT:.0f} ft, brute "
          f"force {ref / FT:.0f} ft ({'35-ft pass' if dipped else 'above 35 ft throughout'})")
    assert cto == pytest.approx(ref, rel=0.02)


@pytest.fixture(scope="module")
def sweep():
    runs = {t: _run(f"engine_failure.recognition_time_s={t}") for t in RECOGNITION_S}
    print("\nrecognition time sweep (paper_fig5, failure at the CDP):")
    for t, r in runs.items():
        s = r.summary
        cto = s.get("cto_distance")
        print(f"  {t:.1f} s  {r.outcome:16s} CTO {'-' if cto is None else round(cto / FT)} "
              f"lowest Nr {100 * s['min_rotor_speed']:.1f} %")
    return runs


def test_recognition_time_changes_the_takeoff_smoothly(sweep):
    """While it succeeds, each 0.1 s of recognition adds less than 200 ft of CTO (the old
    end-point artefact was a 620-ft jump) and costs less than 1 % of rotor speed; the CTO only
    grows and the lowest rotor speed only falls. Success runs from 0 s up to at least 1 s
    (the usual Category A allowance)."""
    ok = [t for t in RECOGNITION_S if sweep[t].outcome == "success"]
    assert ok == RECOGNITION_S[:len(ok)], "success is not a prefix of the sweep"
    assert ok[-1] >= 1.0
    cto = np.array([sweep[t].summary["cto_distance"] for t in ok])
    nr = np.array([sweep[t].summary["min_rotor_speed"] for t in ok])
    assert np.all(np.diff(cto) > -1 * FT)
    assert np.all(np.diff(cto) < 200 * FT), np.diff(cto) / FT
    assert np.all(np.diff(nr) < 1e-4)
    assert np.all(np.diff(nr) > -0.01), np.diff(nr)


def test_past_the_last_success_the_run_says_who_limits(sweep):
    """Every failed run ends low_rotor_speed and says whether the aircraft or the technique
    limits; the history agrees: "the aircraft" exactly when the rotor speed recorded at the
    recognition instant is already below the floor (90 %)."""
    failed = [t for t in RECOGNITION_S if sweep[t].outcome != "success"]
    assert failed, "the sweep to 2 s no longer finds the rotor-speed limit"
    for t in failed:
        r = sweep[t]
        s = r.summary
        assert r.outcome == "low_rotor_speed", (t, r.outcome, s["reason"])
        h = r.history
        time = h["time"] - h["time"][0]
        t_rec = s["engine_failure_time"] + t
        nr_at_rec = float(np.interp(t_rec, time, h["rotor_speed"])) if time[-1] >= t_rec \
            else float(h["rotor_speed"][-1])
        aircraft = time[-1] < t_rec - 0.01 or nr_at_rec < 0.90 - 1e-3
        want = "the aircraft limits" if aircraft else "the technique limits"
        assert want in s["reason"], (t, nr_at_rec, s["reason"])
        assert s["failure_limited_by"] == ("aircraft" if aircraft else "technique")
    # the longest recognition times run out of rotor energy before the pilot acts
    assert "the aircraft limits" in sweep[2.0].summary["reason"]
