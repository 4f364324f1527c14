"""The figure toolkit of :mod:`mjroll.plots` (file formats, atomic saving, history channels,
the time axis and phase marks) and the figures of one run: the takeoff time histories
(:func:`plot_takeoff`, the paper's Fig. 5 layout) and the power curve
(:func:`plot_power_curve`).

matplotlib is imported inside the functions (see :mod:`mjroll.plots`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mjroll import outputs
from mjroll.units import DEG, FPM, FT, KT

FIGURE_FORMATS = {".png": "png", ".pdf": "pdf", ".svg": "svg"}
"""File extension -> matplotlib format of the figures mjroll writes."""

NOT_RECORDED = "not recorded"
HEIGHT_35FT = 35.0 * FT  # [m] the Category A screen height

# (history key(s), panel label, SI -> edge-unit divisor); column-major order, (a)-(g) on the
# left, (h)-(n) on the right, as in the paper's Fig. 5.
_TAKEOFF_PANELS = (
    (("collective",), "collective [deg]", DEG),
    (("torque",), "torque [%]", 0.01),
    (("longitudinal_cyclic",), "longitudinal cyclic [deg]", DEG),
    (("tas",), "true airspeed [kt]", KT),
    (("pitch",), "pitch [deg]", DEG),
    ("<main wheels>", "main-gear wheel height [ft]", FT),
    ("<other wheels>", "tail wheel height [ft]", FT),
    (("climb_rate",), "rate of climb [ft/min]", FPM),
    (("x",), "distance [ft]", FT),
    (("lateral_cyclic",), "lateral cyclic [deg]", DEG),
    (("pedal",), "pedal (tail-rotor collective) [deg]", DEG),
    (("roll",), "roll [deg]", DEG),
    (("yaw",), "yaw [deg]", DEG),
    (("y",), "lateral drift [ft]", FT),
)

__all__ = ["FIGURE_FORMATS", "NOT_RECORDED", "HEIGHT_35FT", "figure_format", "plot_takeoff",
           "plot_power_curve"]


def _lowest_wheel_height(history):
    """Return the lowest of the recorded wheel heights at each sample [m], or None.

    Parameters
    ----------
    history : mapping
        Time-history dict with the ``wheel_height_<w>`` of its vehicle's wheels [m].

    Returns
    -------
    numpy.ndarray or None
        Sample-wise minimum ignoring NaN (NaN only where every wheel is NaN), or None when
        no wheel height is recorded.
    """
    from mjroll.layout import history_wheels

    wheels = [_channel(history, f"wheel_height_{w}") for w in history_wheels(history)]
    wheels = [w for w in wheels if w is not None]
    if not wheels:
        return None
    n = min(len(w) for w in wheels)
    out = wheels[0][:n].copy()
    for w in wheels[1:]:
        out = np.fmin(out, w[:n])
    return out


def _lowest_wheel(history, n):
    """The lowest recorded wheel height at each sample [m] (NaN where none is), or None."""
    low = _lowest_wheel_height(history)
    return None if low is None or len(low) != n else low


def _wheel_panels(history, wheel_roles):
    """The keys and labels of panels (f) and (g): the main wheels' heights and the other
    wheels' (named by their role: tail or nose), from ``wheel_roles`` ({wheel: role}); without
    roles, every recorded wheel in (f) and their lowest in (g)."""
    from mjroll.layout import history_wheels

    if not wheel_roles:
        wheels = history_wheels(history)
        return ((tuple(f"wheel_height_{w}" for w in wheels), "wheel heights [ft]"),
                (("<lowest>",), "lowest wheel height [ft]"))
    main = tuple(f"wheel_height_{w}" for w, r in wheel_roles.items() if r == "main")
    others = {w: r for w, r in wheel_roles.items() if r != "main"}
    kinds = sorted(set(others.values()))
    name = kinds[0] if len(kinds) == 1 else "/".join(kinds)
    label = f"{name} wheel height [ft]" if len(others) == 1 else f"{name} wheel heights [ft]"
    return ((main, "main-gear wheel height [ft]"),
            (tuple(f"wheel_height_{w}" for w in others), label))

_ROWS, _COLS = 7, 2


# --------------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------------


def _new_figure(figsize):
    """Return a new matplotlib Figure, selecting the Agg backend on first use.

    Parameters
    ----------
    figsize : tuple of float
        Figure size (width, height) [in].

    Returns
    -------
    matplotlib.figure.Figure
        A figure not registered with pyplot.
    """
    import matplotlib

    # Only choose the backend when pyplot has not been imported yet: switching it later
    # would close the caller's open figures. Figure.savefig works under any backend.
    if not hasattr(matplotlib, "pyplot"):
        try:
            matplotlib.use("Agg", force=False)
        except Exception:  # noqa: BLE001 - a backend that is already set is fine
            pass
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained")


def figure_format(out_path) -> str:
    """The figure format named by a file's extension (``"png"``, ``"pdf"`` or ``"svg"``).

    Raises
    ------
    mjroll.outputs.OutputError
        ``PATH: unsupported file type '.EXT'; allowed: .png, .pdf, .svg``.
    """
    path = Path(out_path)
    fmt = FIGURE_FORMATS.get(path.suffix.lower())
    if fmt is None:
        what = f"'{path.suffix}'" if path.suffix else "no extension"
        raise outputs.OutputError(path, f"unsupported file type {what}; allowed: "
                                        f"{', '.join(FIGURE_FORMATS)}")
    return fmt


def _save(fig, out_path, dpi):
    """Write ``fig`` in the format its extension names, atomically, creating parent folders.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        Figure to write.
    out_path : str or os.PathLike
        Destination file (``.png``, ``.pdf`` or ``.svg``).
    dpi : float
        Resolution [dots per inch] (of the raster parts in PDF and SVG).

    Returns
    -------
    pathlib.Path
        The path written.

    Raises
    ------
    mjroll.outputs.OutputError
        An extension other than those of :data:`FIGURE_FORMATS`, or a folder that cannot
        take the file.
    """
    path = Path(out_path)
    fmt = figure_format(path)
    with outputs.atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format=fmt)
    return path


def _channel(history, key, n=None):
    """Return one history channel as a 1-D float array, or None when it is not usable.

    Parameters
    ----------
    history : mapping or None
        Time-history dict.
    key : str
        Channel name.
    n : int, optional
        Required length; a channel of another length counts as not recorded.

    Returns
    -------
    numpy.ndarray or None
        The channel, or None when missing, not numeric, not 1-D or of the wrong length.
    """
    if not history:
        return None
    value = history.get(key)
    if value is None:
        return None
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return None
    if arr.ndim != 1 or (n is not None and arr.shape[0] != n):
        return None
    return arr


def _time_axis(history):
    """Return the time vector [s] and its axis label.

    Falls back to the sample index when ``time`` is not recorded.

    Parameters
    ----------
    history : mapping or None
        Time-history dict.

    Returns
    -------
    tuple of (numpy.ndarray, str)
        Abscissa values and axis label.
    """
    t = _channel(history, "time")
    if t is not None:
        return t, "time [s]"
    n = 0
    for value in (history or {}).values():
        try:
            arr = np.asarray(value)
        except Exception:  # noqa: BLE001 - anything unreadable is just skipped
            continue
        if arr.ndim == 1:
            n = max(n, arr.shape[0])
    return np.arange(n, dtype=float), "sample [-]"


def _phase_changes(history, t):
    """Return the (time, name) pairs at which the phase starts, including the first phase.

    Parameters
    ----------
    history : mapping or None
        Time-history dict; ``phase`` is an array of str.
    t : numpy.ndarray
        Time vector [s].

    Returns
    -------
    list of tuple of (float, str, bool)
        Start time [s], phase name and whether it is a change (False for the first phase).
    """
    phase = (history or {}).get("phase")
    if phase is None:
        return []
    try:
        names = [str(p) for p in np.asarray(phase, dtype=object).ravel()]
    except Exception:  # noqa: BLE001
        return []
    if len(names) != len(t) or not names:
        return []
    out = []
    for i, name in enumerate(names):
        if (i == 0 or name != names[i - 1]) and np.isfinite(t[i]):
            out.append((float(t[i]), name, i > 0))
    return out


def _not_recorded(ax):
    """Write "not recorded" in the middle of an empty panel.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Panel to mark.
    """
    ax.text(0.5, 0.5, NOT_RECORDED, transform=ax.transAxes, ha="center", va="center",
            color="0.5", fontsize=9, style="italic")


def _finite(*arrays):
    """Return a mask of samples finite in every array.

    Parameters
    ----------
    *arrays : numpy.ndarray
        Equal-length arrays.

    Returns
    -------
    numpy.ndarray of bool
        True where all arrays are finite.
    """
    mask = np.ones(len(arrays[0]), dtype=bool)
    for a in arrays:
        mask &= np.isfinite(a)
    return mask


def _panel_letter(i):
    """Return the panel tag "(a)", "(b)", ... for index ``i``."""
    return f"({chr(ord('a') + i)})"


# --------------------------------------------------------------------------------------------
# takeoff time histories (Fig. 5)
# --------------------------------------------------------------------------------------------


def _takeoff_figure(history, *, title=None, toss=None, cdp_height=None, wheel_roles=None):
    """Build the 7 x 2 panel time-history figure of a continued roll-on takeoff.

    Parameters
    ----------
    history : mapping
        Equal-length numpy arrays in SI: ``time`` [s], ``collective``,
        ``longitudinal_cyclic``, ``lateral_cyclic``, ``pedal`` [rad], ``torque``
        [fraction, 1.0 = 100 %], ``tas`` [m/s], ``pitch``, ``roll``, ``yaw`` [rad],
        ``wheel_height_<w>`` of each wheel [m], ``climb_rate`` [m/s], ``x``, ``y`` [m] and ``phase`` (array of str). Missing
        channels give an empty panel reading "not recorded"; NaN samples are allowed.
    title : str, optional
        Figure title.
    toss : float, optional
        Takeoff safety speed V_TOSS [m/s], drawn dashed on the airspeed panel.
    cdp_height : float, optional
        Critical decision point height [m], drawn dashed on the tail-wheel panel.
    wheel_roles : mapping of str -> str, optional
        The vehicle's wheels, name -> role (``main``, ``tail``, ``nose``; a run's
        ``summary.json`` ``wheels``): panel (f) the main wheels, (g) the others. Without it,
        (f) shows every recorded wheel and (g) the lowest of them.

    Returns
    -------
    matplotlib.figure.Figure
        Figure with 14 axes in panel order (a)-(n): (a)-(g) in the left column, (h)-(n)
        in the right column; each panel's title is its label, e.g. "(a) collective [deg]".
    """
    t, t_label = _time_axis(history)
    n = len(t)
    fig = _new_figure((11.0, 15.0))
    spec = fig.add_gridspec(_ROWS, _COLS)
    # created column-major, so fig.axes[i] is panel i: (a)-(g) left, (h)-(n) right
    axes = []
    for c in range(_COLS):
        for r in range(_ROWS):
            ax = fig.add_subplot(spec[r, c], sharex=axes[0] if axes else None)
            if r < _ROWS - 1:
                ax.tick_params(labelbottom=False)
            axes.append(ax)
    grid = np.array(axes, dtype=object).reshape(_COLS, _ROWS).T
    changes = _phase_changes(history, t)

    wheel_panels = dict(zip(("<main wheels>", "<other wheels>"),
                            _wheel_panels(history, wheel_roles)))
    for i, (ax, (keys, label, unit)) in enumerate(zip(axes, _TAKEOFF_PANELS)):
        height_panel = keys == "<other wheels>"   # the one with the 35-ft and CDP lines
        if keys in wheel_panels:
            keys, label = wheel_panels[keys]
        ax.set_title(f"{_panel_letter(i)} {label}", loc="left", fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
        plotted = 0
        for key in keys:
            y = (_lowest_wheel(history, n) if key == "<lowest>" else _channel(history, key, n))
            if y is None:
                continue
            ax.plot(t, y / unit, lw=1.2, label=key.removeprefix("wheel_height_"))
            plotted += 1
        if plotted == 0:
            _not_recorded(ax)
        elif len(keys) > 1:
            ax.legend(fontsize=7, loc="best")
        if keys == ("tas",) and toss is not None and np.isfinite(toss):
            ax.axhline(toss / KT, color="k", ls="--", lw=0.9)
            ax.annotate("TOSS", xy=(0.99, toss / KT), xycoords=("axes fraction", "data"),
                        ha="right", va="bottom", fontsize=7)
        if height_panel:
            ax.axhline(HEIGHT_35FT / FT, color="k", ls="--", lw=0.9)
            ax.annotate("35 ft", xy=(0.99, HEIGHT_35FT / FT),
                        xycoords=("axes fraction", "data"), ha="right", va="bottom",
                        fontsize=7)
            if cdp_height is not None and np.isfinite(cdp_height):
                ax.axhline(cdp_height / FT, color="tab:red", ls="--", lw=0.9)
                ax.annotate("CDP", xy=(0.99, cdp_height / FT),
                            xycoords=("axes fraction", "data"), ha="right", va="bottom",
                            fontsize=7, color="tab:red")
        for tc, _name, is_change in changes:
            if is_change:
                ax.axvline(tc, color="0.35", ls=":", lw=0.9)

    for c in range(_COLS):
        top = grid[0, c]
        for tc, name, _is_change in changes:
            top.annotate(name, xy=(tc, 0.97), xycoords=("data", "axes fraction"),
                         xytext=(2, 0), textcoords="offset points", rotation=90,
                         ha="left", va="top", fontsize=7, color="0.25")
        grid[_ROWS - 1, c].set_xlabel(t_label, fontsize=9)
    if n and np.any(np.isfinite(t)):
        lo, hi = np.nanmin(t), np.nanmax(t)
        if hi > lo:
            axes[0].set_xlim(lo, hi)
    if title:
        fig.suptitle(title)
    return fig


def plot_takeoff(history, out_path, *, title=None, toss=None, cdp_height=None, dpi=110,
                 wheel_roles=None):
    """Write the continued roll-on takeoff time histories as one multi-panel figure.

    The layout follows the paper's Fig. 5: 7 rows x 2 columns against a shared time axis,
    (a) collective [deg], (b) torque [%], (c) longitudinal cyclic [deg], (d) true airspeed
    [kt], (e) pitch [deg], (f) main-gear wheel heights [ft], (g) tail wheel height [ft],
    (h) rate of climb [ft/min], (i) distance [ft], (j) lateral cyclic [deg], (k) pedal
    [deg], (l) roll [deg], (m) yaw [deg], (n) lateral drift [ft]. Phase changes are
    dotted vertical lines in every panel, named in the top panels.

    Parameters
    ----------
    history : mapping
        Equal-length numpy arrays in SI (see :func:`_takeoff_figure` for the keys).
        Missing channels give an empty "not recorded" panel; NaN samples are allowed.
    out_path : str or os.PathLike
        File to write (``.png``, ``.pdf`` or ``.svg``); parent directories are created.
    title : str, optional
        Figure title.
    toss : float, optional
        Takeoff safety speed V_TOSS [m/s], dashed on panel (d).
    cdp_height : float, optional
        Critical decision point height [m], dashed on panel (g) with the 35 ft line.
    dpi : float, optional
        Resolution [dots per inch].
    wheel_roles : mapping of str -> str, optional
        As for :func:`_takeoff_figure`.

    Returns
    -------
    pathlib.Path
        The path written.
    """
    fig = _takeoff_figure(history, title=title, toss=toss, cdp_height=cdp_height,
                          wheel_roles=wheel_roles)
    return _save(fig, out_path, dpi)


# --------------------------------------------------------------------------------------------
# power curve
# --------------------------------------------------------------------------------------------


def plot_power_curve(curves, out_path, *, title=None, ratings=None, dpi=110):
    """Write torque required [%] against true airspeed [kt] as a figure.

    Parameters
    ----------
    curves : list of dict
        Each ``{"label": str, "speed": ndarray [m/s], "torque": ndarray [fraction]}``,
        NaN where there is no trim. Curves with missing or mismatched arrays are skipped.
    out_path : str or os.PathLike
        File to write (``.png``, ``.pdf`` or ``.svg``); parent directories are created.
    title : str, optional
        Figure title.
    ratings : dict of str to float, optional
        Rating label -> torque [fraction], drawn as horizontal dashed lines, e.g.
        ``{"takeoff 100 %": 1.0, "OEI contingency 61 %": 0.61}``.
    dpi : float, optional
        Resolution [dots per inch].

    Returns
    -------
    pathlib.Path
        The path written.
    """
    fig = _new_figure((7.0, 4.8))
    ax = fig.subplots()
    plotted = 0
    for k, curve in enumerate(curves or []):
        v = _channel(curve, "speed")
        q = _channel(curve, "torque")
        if v is None or q is None or len(v) != len(q):
            continue
        label = str(curve.get("label", f"curve {k + 1}"))
        ax.plot(v / KT, q / 0.01, marker=".", ms=4, lw=1.4, label=label)
        plotted += 1
    for j, (label, value) in enumerate((ratings or {}).items()):
        if value is None or not np.isfinite(value):
            continue
        ax.axhline(value / 0.01, ls="--", lw=1.0, color=f"C{(plotted + j) % 10}",
                   label=str(label))
    if plotted == 0:
        _not_recorded(ax)
    ax.set_xlabel("true airspeed [kt]")
    ax.set_ylabel("torque required [%]")
    ax.grid(True, alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8, loc="best")
    if title:
        ax.set_title(title)
    return _save(fig, out_path, dpi)
