"""The ground roll follows the aircraft: its distance responds to weight, density altitude,
slope and wind in the direction physics says.

The paper pilot tracks V_LO on the runway ([PAPER] IV: a PI on the speed error sets the disc's
forward tilt; two technique gains, calibrated to the paper's 2100-ft liftoff after a roll of
about 62 s at 21,000 lb, sea level ISA); the acceleration then comes from the rotor thrust at
P_GR, drag, rolling friction, weight, wind and slope. The reference here is the direction of
each effect (a heavier aircraft, thinner air, an upslope or a tailwind need more runway), not
mjroll's own numbers. The closed form of the slope (a component of gravity) holds for a fixed
technique, so it is checked with the pilot's other ground-roll technique, the disc held at a
fixed tilt (``ground_technique: fixed_tilt``): a speed-tracking pilot partly flies a slope
out. The all-engines takeoff of the paper's case (``paper_aeo``) is flown; liftoff is all
wheels 1 ft up ([PAPER] nomenclature).

At P_GR = 50 % a light aircraft (below about 18,000 lb) would lift off before V_LO; the pilot
then keeps the wheels down with the collective, which caps its thrust at ~80 % of the weight,
and tilts the disc further forward with the power held back (up to 8 deg): the lighter
weights are checked by their own test below.
"""

from concurrent.futures import ProcessPoolExecutor

import pytest
import yaml

from mjroll import units
from mjroll.config import builtin_scenario_path, load_scenario
from mjroll.sim import run
from mjroll.vehicles import vehicle_spec

FT = units.FT

CASES = {
    "paper": [],
    "19000 lb": ["vehicle.gross_weight_lb=19000"],
    "23000 lb": ["vehicle.gross_weight_lb=23000"],
    "4000 ft": ["environment.pressure_altitude_ft=4000"],
    "ISA+20": ["environment.isa_deviation_c=20"],
    "2 % up": ["environment.runway_slope_pct=2"],
    "2 % down": ["environment.runway_slope_pct=-2"],
    "10 kt headwind": ["environment.wind_speed_kt=10"],
    "10 kt tailwind": ["environment.wind_speed_kt=10", "environment.wind_from_deg=180"],
}
FIXED_TILT = ("paper", "2 % up", "2 % down")


def _liftoff(overrides):
    scenario = load_scenario(builtin_scenario_path("paper_aeo"),
                             overrides=list(overrides) + ["stop.max_time_s=200"])
    r = run(scenario)
    assert r.outcome == "success", (overrides, r.summary["reason"])
    return r.summary["liftoff_distance"], r.summary["liftoff_time"]


@pytest.fixture(scope="module")
def fixed_tilt_gains(tmp_path_factory):
    """The Apache's gains file with the ground roll flown at the fixed disc tilt."""
    gains = yaml.safe_load(vehicle_spec("apache").gains_file("paper").read_text())
    gains["longitudinal"]["ground_technique"] = "fixed_tilt"
    path = tmp_path_factory.mktemp("gains") / "fixed_tilt.yaml"
    path.write_text(yaml.safe_dump(gains))
    return path


@pytest.fixture(scope="module")
def liftoff(fixed_tilt_gains):
    jobs = list(CASES.values()) + [CASES[k] + [f"pilot.gains_file={fixed_tilt_gains}"]
                                   for k in FIXED_TILT]
    with ProcessPoolExecutor(max_workers=2) as pool:
        values = list(pool.map(_liftoff, jobs))
    out = dict(zip(list(CASES) + [f"{k}, fixed tilt" for k in FIXED_TILT], values))
    print("\nliftoff distance [ft] / time [s]: "
          + ", ".join(f"{k} {d / FT:.0f} / {t:.1f}" for k, (d, t) in out.items()))
    return out


def test_paper_case_is_the_calibrated_2100_ft(liftoff):
    """The ground-roll gains were calibrated to this number ([PAPER] V: liftoff at 2100 ft),
    and the fixed tilt of the other technique to it too."""
    assert liftoff["paper"][0] == pytest.approx(2100 * FT, rel=0.02)
    assert liftoff["paper, fixed tilt"][0] == pytest.approx(2100 * FT, rel=0.02)


def test_heavier_needs_more_runway(liftoff):
    assert liftoff["19000 lb"][0] < liftoff["paper"][0] < liftoff["23000 lb"][0]


def test_thinner_air_needs_more_runway(liftoff):
    assert liftoff["4000 ft"][0] > liftoff["paper"][0]
    assert liftoff["ISA+20"][0] > liftoff["paper"][0]


def test_upslope_needs_more_runway_and_downslope_less(liftoff):
    assert liftoff["2 % down"][0] < liftoff["paper"][0] < liftoff["2 % up"][0]


def test_headwind_shortens_and_tailwind_lengthens(liftoff):
    assert liftoff["10 kt headwind"][0] < liftoff["paper"][0] < liftoff["10 kt tailwind"][0]


def test_slope_acts_as_a_component_of_gravity(liftoff):
    """A slope s subtracts about g s from the acceleration: at the liftoff speed V, the
    distance V^2 / (2 a) changes as a / (a -/+ g s). With the disc at a fixed tilt, the mean
    acceleration of the level roll (V^2 / 2x) predicts the up- and downslope distances within
    15 % (the thrust and drag parts change little with the slope)."""
    v = 45 * units.KT
    a = v * v / (2 * liftoff["paper, fixed tilt"][0])
    gs = units.G0 * 0.02
    assert liftoff["2 % up, fixed tilt"][0] == pytest.approx(v * v / (2 * (a - gs)), rel=0.15)
    assert liftoff["2 % down, fixed tilt"][0] == pytest.approx(v * v / (2 * (a + gs)), rel=0.15)


def test_the_v_lo_tracking_pilot_flies_part_of_a_slope_out(liftoff):
    """Tracking V_LO, the pilot tilts the disc further on an upslope (the speed lags) and
    less on a downslope: the slope still moves the distance the way physics says, but less
    than at the fixed tilt."""
    for side in ("2 % up", "2 % down"):
        tracked = abs(liftoff[side][0] / liftoff["paper"][0] - 1.0)
        fixed = abs(liftoff[f"{side}, fixed tilt"][0] / liftoff["paper, fixed tilt"][0] - 1.0)
        assert 0.0 < tracked < fixed, (side, tracked, fixed)


def test_a_lighter_aircraft_does_not_need_more_runway_to_lift_off():
    """Below ~18,000 lb the pilot holds the collective back to keep 20 % of the weight on the
    wheels, and puts the power held back into a further forward disc tilt. Without that
    (the same tilt at every weight) 14,000 lb lifted off at 1888 ft against 1668 ft at
    17,000 lb. The reference is the direction: less weight, no more runway."""
    runs = [_liftoff([f"vehicle.gross_weight_lb={w}", "procedure.toss_kt=null"])[0]
            for w in (12000, 14000, 17000, 19000)]
    print("\nliftoff distance [ft] at 12,000 / 14,000 / 17,000 / 19,000 lb: "
          + " / ".join(f"{d / FT:.0f}" for d in runs))
    assert runs == sorted(runs), [round(d / FT) for d in runs]
