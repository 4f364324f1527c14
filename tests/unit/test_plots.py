"""Report figures: each writes a PNG, converts SI to edge units, and tolerates gaps and NaNs."""

import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from mjroll import plots  # noqa: E402
from mjroll.units import DEG, FPM, FT, KT  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

ROLES = {"left": "main", "right": "main", "tail": "tail"}   # the test history's wheels

PANEL_LABELS = [
    "(a) collective [deg]",
    "(b) torque [%]",
    "(c) longitudinal cyclic [deg]",
    "(d) true airspeed [kt]",
    "(e) pitch [deg]",
    "(f) main-gear wheel height [ft]",
    "(g) tail wheel height [ft]",
    "(h) rate of climb [ft/min]",
    "(i) distance [ft]",
    "(j) lateral cyclic [deg]",
    "(k) pedal (tail-rotor collective) [deg]",
    "(l) roll [deg]",
    "(m) yaw [deg]",
    "(n) lateral drift [ft]",
]


def assert_png(path, min_bytes=5_000):
    assert path.is_file()
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE
    assert len(data) > min_bytes


def make_history(n=200):
    t = np.linspace(0.0, 10.0, n)
    phase = np.array(["roll"] * (n // 4) + ["rotate"] * (n // 4) + ["climb"] * (n - n // 2))
    h_main = np.clip(2.0 * (t - 4.0), 0.0, None)
    return {
        "time": t,
        "collective": np.full(n, 12.0 * DEG),
        "longitudinal_cyclic": -2.0 * DEG * np.sin(t),
        "lateral_cyclic": 0.5 * DEG * np.cos(t),
        "pedal": np.full(n, 8.0 * DEG),
        "torque": np.full(n, 0.61),
        "tas": 3.0 * t,
        "pitch": -5.0 * DEG * np.ones(n),
        "roll": 1.0 * DEG * np.sin(t),
        "yaw": 0.2 * DEG * t,
        "wheel_height_left": h_main,
        "wheel_height_right": h_main + 0.01,
        "wheel_height_tail": h_main + 0.5,
        "climb_rate": np.gradient(h_main, t),
        "x": 0.5 * 3.0 * t**2,
        "y": 0.01 * t,
        "phase": phase,
    }


def panel_lines(ax):
    """Lines of a panel that carry data (not the reference axhline/axvline)."""
    return [ln for ln in ax.get_lines() if len(np.atleast_1d(ln.get_xdata())) > 2]


def test_import_is_cheap():
    # mjroll.plots itself must not pull matplotlib in at import time
    source = Path(plots.__file__).read_text().split('"""', 2)[2]
    top_level = [ln for ln in source.splitlines() if ln.startswith(("import ", "from "))]
    assert not any("matplotlib" in ln for ln in top_level)


def test_takeoff_figure_has_14_labelled_axes():
    fig = plots._takeoff_figure(make_history(), wheel_roles=ROLES, title="t", toss=30 * KT, cdp_height=15 * FT)
    assert len(fig.axes) == 14
    assert [ax.get_title(loc="left") for ax in fig.axes] == PANEL_LABELS


def test_takeoff_figure_converts_to_edge_units():
    hist = make_history()
    fig = plots._takeoff_figure(hist, wheel_roles=ROLES)
    by_label = {ax.get_title(loc="left"): ax for ax in fig.axes}
    expected = {
        "(a) collective [deg]": hist["collective"] / DEG,
        "(b) torque [%]": np.full(len(hist["time"]), 61.0),
        "(d) true airspeed [kt]": hist["tas"] / KT,
        "(h) rate of climb [ft/min]": hist["climb_rate"] / FPM,
        "(i) distance [ft]": hist["x"] / FT,
        "(m) yaw [deg]": hist["yaw"] / DEG,
        "(n) lateral drift [ft]": hist["y"] / FT,
    }
    for label, want in expected.items():
        (line,) = panel_lines(by_label[label])
        np.testing.assert_allclose(line.get_xdata(), hist["time"])
        np.testing.assert_allclose(line.get_ydata(), want, rtol=1e-12)
    assert len(panel_lines(by_label["(f) main-gear wheel height [ft]"])) == 2


def test_takeoff_reference_lines():
    fig = plots._takeoff_figure(make_history(), wheel_roles=ROLES, toss=30 * KT, cdp_height=15 * FT)
    tail = fig.axes[6]
    levels = {round(float(np.atleast_1d(ln.get_ydata())[0]), 9) for ln in tail.get_lines()
              if ln.get_linestyle() == "--"}
    assert levels == {35.0, 15.0}
    tas = fig.axes[3]
    assert any(ln.get_linestyle() == "--" and np.allclose(ln.get_ydata(), 30.0)
               for ln in tas.get_lines())


def test_takeoff_phase_changes_marked():
    hist = make_history()
    fig = plots._takeoff_figure(hist, wheel_roles=ROLES)
    t = hist["time"]
    change_times = {t[50], t[100]}
    for ax in fig.axes:
        dotted = {float(np.atleast_1d(ln.get_xdata())[0]) for ln in ax.get_lines()
                  if ln.get_linestyle() == ":"}
        assert dotted == change_times
    top_texts = {txt.get_text() for ax in (fig.axes[0], fig.axes[7]) for txt in ax.texts}
    assert {"roll", "rotate", "climb"} <= top_texts


def test_plot_takeoff_writes_png(tmp_path):
    out = plots.plot_takeoff(make_history(), tmp_path / "a" / "b" / "takeoff.png",
                             title="continued takeoff", toss=30 * KT, cdp_height=15 * FT)
    assert out == tmp_path / "a" / "b" / "takeoff.png"
    assert_png(out, min_bytes=50_000)


def test_takeoff_missing_channels(tmp_path):
    hist = make_history()
    for key in ("torque", "pedal", "wheel_height_left", "wheel_height_right", "phase", "y"):
        del hist[key]
    fig = plots._takeoff_figure(hist, wheel_roles=ROLES)
    assert len(fig.axes) == 14
    by_label = {ax.get_title(loc="left"): ax for ax in fig.axes}
    for label in ("(b) torque [%]", "(k) pedal (tail-rotor collective) [deg]",
                  "(f) main-gear wheel height [ft]", "(n) lateral drift [ft]"):
        assert "not recorded" in [txt.get_text() for txt in by_label[label].texts]
    assert "not recorded" not in [txt.get_text() for txt in by_label["(a) collective [deg]"].texts]
    assert_png(plots.plot_takeoff(hist, tmp_path / "missing.png"))


def test_takeoff_empty_and_no_time(tmp_path):
    assert_png(plots.plot_takeoff({}, tmp_path / "empty.png"))
    hist = make_history()
    del hist["time"]
    fig = plots._takeoff_figure(hist, wheel_roles=ROLES)
    assert len(fig.axes) == 14
    assert_png(plots.plot_takeoff(hist, tmp_path / "notime.png"))


def test_takeoff_nans(tmp_path):
    hist = make_history()
    for key in ("torque", "tas", "wheel_height_tail", "time"):
        hist[key] = hist[key].copy()
        hist[key][::7] = np.nan
    hist["roll"] = np.full(len(hist["x"]), np.nan)
    assert_png(plots.plot_takeoff(hist, tmp_path / "nan.png", toss=float("nan"),
                                  cdp_height=float("nan")))


def test_takeoff_wrong_length_channel_is_not_recorded():
    hist = make_history()
    hist["pitch"] = hist["pitch"][:10]
    fig = plots._takeoff_figure(hist, wheel_roles=ROLES)
    assert "not recorded" in [txt.get_text() for txt in fig.axes[4].texts]


def test_plot_power_curve(tmp_path):
    v = np.linspace(0.0, 80.0, 30) * KT
    q = 0.5 + 0.4 * ((v / KT - 40.0) / 40.0) ** 2
    q[-3:] = np.nan
    curves = [{"label": "AEO", "speed": v, "torque": q},
              {"label": "OEI", "speed": v, "torque": 2 * q}]
    out = plots.plot_power_curve(curves, tmp_path / "pc" / "power.png", title="power",
                                 ratings={"takeoff 100 %": 1.0, "OEI contingency 61 %": 0.61})
    assert out.name == "power.png"
    assert_png(out, min_bytes=15_000)


def test_plot_power_curve_degenerate(tmp_path):
    assert_png(plots.plot_power_curve([], tmp_path / "none.png"))
    curves = [{"label": "nan", "speed": np.full(5, np.nan), "torque": np.full(5, np.nan)},
              {"label": "no torque", "speed": np.ones(5)}]
    assert_png(plots.plot_power_curve(curves, tmp_path / "nan.png", ratings={"x": np.nan}))


def test_plot_trajectories(tmp_path):
    h1, h2 = make_history(), make_history(150)
    h2["tas"] = h2["tas"] * 0.9
    h2["wheel_height_left"] = h2["wheel_height_left"].copy()
    h2["wheel_height_left"][::5] = np.nan
    runs = [{"label": "CDP 10 ft", "history": h1, "cto_distance": 120.0},
            {"label": "CDP 20 ft", "history": h2, "cto_distance": None},
            {"label": "empty", "history": {}, "cto_distance": 50.0}]
    out = plots.plot_trajectories(runs, tmp_path / "traj.png", title="traj", toss=30 * KT)
    assert_png(out, min_bytes=15_000)
    assert_png(plots.plot_trajectories([], tmp_path / "none.png"))


def test_min_wheel_height_and_interpolation():
    h = {"wheel_height_left": np.array([1.0, np.nan, 3.0]),
         "wheel_height_right": np.array([2.0, 0.5, np.nan]),
         "wheel_height_tail": np.array([0.5, 4.0, 5.0])}
    np.testing.assert_allclose(plots._min_wheel_height(h), [0.5, 0.5, 3.0])
    assert plots._min_wheel_height({}) is None
    x = np.array([0.0, 10.0, np.nan, 20.0])
    y = np.array([0.0, 1.0, 5.0, 3.0])
    assert plots._value_at(x, y, 15.0) == pytest.approx(2.0)
    assert np.isnan(plots._value_at(x, y, 30.0))


def test_split_at_toss():
    v = np.array([10.0, 20.0, 30.0, 40.0])
    y = np.array([1.0, 2.0, 3.0, 4.0])
    vb, yb, va, ya = plots._split_at(v, y, 25.0)
    np.testing.assert_allclose(vb, [10.0, 20.0, 25.0])
    np.testing.assert_allclose(ya, [2.5, 3.0, 4.0])
    vb, yb, va, ya = plots._split_at(v, y, 30.0)
    np.testing.assert_allclose(vb, [10.0, 20.0, 30.0])
    np.testing.assert_allclose(va, [30.0, 40.0])
    vb, _, va, _ = plots._split_at(v, y, None)
    assert vb.size == 4 and va.size == 0


def test_plot_optimum(tmp_path):
    toss = 40 * KT
    points = [
        {"liftoff_speed": s * KT, "optimal_cdp_height": (10 + s / 5) * FT,
         "cto_distance": (600 + 5 * s) * FT, "status": "ok"} for s in (20, 30, 40, 50, 60)
    ]
    points += [
        {"liftoff_speed": 10 * KT, "optimal_cdp_height": 8 * FT, "cto_distance": 900 * FT,
         "status": "inconclusive"},
        {"liftoff_speed": 5 * KT, "optimal_cdp_height": np.nan, "cto_distance": None,
         "status": "failed"},
        {"liftoff_speed": 70 * KT, "status": "failed"},
    ]
    out = plots.plot_optimum(points, tmp_path / "opt" / "fig9.png", toss=toss)
    assert_png(out, min_bytes=15_000)
    assert_png(plots.plot_optimum([], tmp_path / "none.png"))
    assert_png(plots.plot_optimum(points[:3], tmp_path / "notoss.png"))


def test_accepts_str_path(tmp_path):
    out = plots.plot_power_curve([], str(tmp_path / "s.png"))
    assert out == tmp_path / "s.png"
    assert_png(out)


def test_does_not_touch_pyplot_state():
    # figures are built without pyplot, so nothing is registered with it
    plots._takeoff_figure(make_history(), wheel_roles=ROLES)
    if "matplotlib.pyplot" in sys.modules:
        import matplotlib.pyplot as plt
        assert plt.get_fignums() == []


def test_wheel_panels_follow_the_roles_and_fall_back_to_all_wheels():
    hist = make_history()
    hist["wheel_height_nose"] = hist["wheel_height_tail"] + 0.1
    roles = {"left": "main", "right": "main", "nose": "nose"}
    titles = [ax.get_title(loc="left") for ax in plots._takeoff_figure(hist, wheel_roles=roles).axes]
    assert titles[5:7] == ["(f) main-gear wheel height [ft]", "(g) nose wheel height [ft]"]
    fig = plots._takeoff_figure(hist)   # no roles: every wheel, then the lowest
    assert [ax.get_title(loc="left") for ax in fig.axes][5:7] == [
        "(f) wheel heights [ft]", "(g) lowest wheel height [ft]"]
    assert [ln.get_label() for ln in fig.axes[5].lines][:4] == ["left", "right", "tail", "nose"]
    lowest = np.minimum.reduce([hist[f"wheel_height_{w}"] for w in ("left", "right", "tail", "nose")])
    np.testing.assert_allclose(fig.axes[6].lines[0].get_ydata(), lowest / FT)


def test_plot_recognition_sweep(tmp_path):
    """The sweep figure takes successes and both kinds of failure, missing values included."""
    points = [{"recognition_time": 0.1 * i, "outcome": "success",
               "cto_distance": (3700 + 90 * i) * FT, "min_wheel_height": (34 - 1.4 * i) * FT,
               "min_rotor_speed": 0.976 - 0.006 * i,
               "rotor_speed_at_recognition": 0.997 - 0.007 * i, "limited_by": None}
              for i in range(13)]
    points += [{"recognition_time": 1.3, "outcome": "low_rotor_speed", "cto_distance": None,
                "min_wheel_height": None, "min_rotor_speed": 0.9,
                "rotor_speed_at_recognition": 0.91, "limited_by": "technique"},
               {"recognition_time": 1.5, "outcome": "low_rotor_speed", "cto_distance": None,
                "min_wheel_height": None, "min_rotor_speed": 0.9,
                "rotor_speed_at_recognition": None, "limited_by": "aircraft"}]
    out = plots.plot_recognition_sweep(points, tmp_path / "rec.png", floor=0.9, title="t")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
