"""Report figures for roll-on takeoff runs (PNG, PDF or SVG; edge units ft / kt / deg / %).

Every input is in SI, as everywhere inside mjroll; the conversion to report units happens
here, next to the axis label that names the unit. matplotlib is imported lazily inside the
functions (with the non-interactive Agg backend), so ``import mjroll.plots`` is cheap and
never needs a display. Figures are built on :class:`matplotlib.figure.Figure` directly,
not through pyplot, so no global figure state is created or leaked.

Functions
---------
plot_takeoff
    Continued roll-on takeoff time histories, 7 x 2 panels (the paper's Fig. 5 layout).
plot_power_curve
    Torque required against true airspeed, with optional rating lines.
plot_trajectories
    Minimum wheel height and airspeed against distance for several runs.
plot_optimum
    Continued-takeoff distance and optimal CDP height against liftoff speed (Fig. 9).
plot_exposure
    Category A exposure: the distance needed against the engine-failure point.
plot_runway_optimum
    RTO, CTO and required runway, and the optimal CDP, against liftoff speed (Fig. 9 for
    the runway objective).
plot_recognition_sweep
    CTO distance, lowest wheel height and rotor speed against the recognition time, the
    failures marked by who limits them (the aircraft or the technique).

Modules: :mod:`mjroll.plots_takeoff` (the figure toolkit, the takeoff and the power curve) and
:mod:`mjroll.plots_runs` (the figures that compare runs); this module re-exports them.

Files
-----
The format is the one the file's extension names (:data:`FIGURE_FORMATS`: ``.png``,
``.pdf``, ``.svg``, any case); any other extension is an :class:`mjroll.outputs.OutputError`
listing the allowed ones (:func:`figure_format`), raised before anything is drawn when the
caller checks with it first. Files are written atomically (:func:`mjroll.outputs.atomic_path`):
a temporary file in the same folder, renamed into place.
"""

from __future__ import annotations

from mjroll.plots_takeoff import (  # noqa: F401 - the public names of mjroll.plots
    _takeoff_figure, figure_format, FIGURE_FORMATS, HEIGHT_35FT, NOT_RECORDED,
    plot_power_curve, plot_takeoff,
)
from mjroll.plots_runs import (  # noqa: F401 - the public names of mjroll.plots
    _min_wheel_height, _split_at, _value_at, plot_exposure, plot_optimum,
    plot_recognition_sweep, plot_runway_optimum, plot_trajectories, RUNWAY_NOT_POSSIBLE_LABEL,
    RUNWAY_STATUS_LEGEND,
)

__all__ = [
    "FIGURE_FORMATS", "figure_format", "plot_takeoff", "plot_power_curve", "plot_trajectories",
    "plot_optimum", "plot_exposure", "plot_runway_optimum", "plot_recognition_sweep",
]
