"""The figures that compare runs (:mod:`mjroll.plots`): wheel height and airspeed against
distance (:func:`plot_trajectories`), the lowest-CTO optimum against liftoff speed
(:func:`plot_optimum`, Fig. 9), the Category A exposure (:func:`plot_exposure`) and the
runway optimum (:func:`plot_runway_optimum`).

matplotlib is imported inside the functions (see :mod:`mjroll.plots`).
"""

from __future__ import annotations

import numpy as np

from mjroll.plots_takeoff import (_channel, _finite, _lowest_wheel_height, _new_figure,
                                  _not_recorded, _save, HEIGHT_35FT)
from mjroll.units import FT, KT

__all__ = ["plot_trajectories", "plot_optimum", "plot_exposure", "RUNWAY_STATUS_LEGEND",
           "RUNWAY_NOT_POSSIBLE_LABEL", "plot_runway_optimum", "plot_recognition_sweep"]


_min_wheel_height = _lowest_wheel_height   # the one lowest-wheel-height reduction


def _value_at(x, y, x0):
    """Return y at abscissa x0, interpolated along the first crossing of x0.

    Parameters
    ----------
    x, y : numpy.ndarray
        Equal-length samples (NaN allowed, x need not be monotonic).
    x0 : float
        Abscissa.

    Returns
    -------
    float
        Interpolated ordinate, or NaN when x0 is outside the finite samples.
    """
    ok = _finite(x, y)
    xs, ys = x[ok], y[ok]
    if xs.size == 0:
        return float("nan")
    if xs.size == 1:
        return float(ys[0]) if xs[0] == x0 else float("nan")
    above = xs >= x0
    if not above.any() or (xs < x0).all():
        return float("nan")
    i = int(np.argmax(above))
    if i == 0:
        return float(ys[0]) if xs[0] == x0 else float("nan")
    x1, x2, y1, y2 = xs[i - 1], xs[i], ys[i - 1], ys[i]
    if x2 == x1:
        return float(y2)
    return float(y1 + (y2 - y1) * (x0 - x1) / (x2 - x1))


def plot_trajectories(runs, out_path, *, title=None, toss=None, dpi=110):
    """Write minimum wheel height and airspeed against distance for several runs (a figure).

    Parameters
    ----------
    runs : list of dict
        Each ``{"label": str, "history": mapping, "cto_distance": float [m] or None}``;
        the history holds ``x`` [m], ``tas`` [m/s] and the wheel heights [m] (see
        :func:`plot_takeoff`). Panel (a) is the minimum wheel height [ft] against distance
        [ft] with the continued-takeoff point marked by a triangle; panel (b) the true
        airspeed [kt] against distance [ft].
    out_path : str or os.PathLike
        File to write (``.png``, ``.pdf`` or ``.svg``); parent directories are created.
    title : str, optional
        Figure title.
    toss : float, optional
        Takeoff safety speed V_TOSS [m/s], dashed on panel (b).
    dpi : float, optional
        Resolution [dots per inch].

    Returns
    -------
    pathlib.Path
        The path written.
    """
    fig = _new_figure((8.0, 7.0))
    ax_h, ax_v = fig.subplots(2, 1, sharex=True)
    plotted_h = plotted_v = 0
    for k, run in enumerate(runs or []):
        history = run.get("history") or {}
        label = str(run.get("label", f"run {k + 1}"))
        color = f"C{k % 10}"
        x = _channel(history, "x")
        if x is None:
            continue
        h = _min_wheel_height(history)
        if h is not None:
            m = min(len(x), len(h))
            ax_h.plot(x[:m] / FT, h[:m] / FT, color=color, lw=1.3, label=label)
            plotted_h += 1
            cto = run.get("cto_distance")
            if cto is not None and np.isfinite(cto):
                h_cto = _value_at(x[:m], h[:m], float(cto))
                if not np.isfinite(h_cto):
                    h_cto = HEIGHT_35FT
                ax_h.plot([cto / FT], [h_cto / FT], marker="^", ms=9, color=color,
                          mec="k", ls="none")
        v = _channel(history, "tas", len(x))
        if v is not None:
            ax_v.plot(x / FT, v / KT, color=color, lw=1.3, label=label)
            plotted_v += 1
    ax_h.axhline(HEIGHT_35FT / FT, color="k", ls="--", lw=0.9)
    ax_h.annotate("35 ft", xy=(0.99, HEIGHT_35FT / FT), xycoords=("axes fraction", "data"),
                  ha="right", va="bottom", fontsize=8)
    if toss is not None and np.isfinite(toss):
        ax_v.axhline(toss / KT, color="k", ls="--", lw=0.9)
        ax_v.annotate("TOSS", xy=(0.99, toss / KT), xycoords=("axes fraction", "data"),
                      ha="right", va="bottom", fontsize=8)
    for ax, plotted in ((ax_h, plotted_h), (ax_v, plotted_v)):
        ax.grid(True, alpha=0.3)
        if plotted == 0:
            _not_recorded(ax)
    ax_h.set_title("(a) minimum wheel height [ft]", loc="left", fontsize=10)
    ax_h.set_ylabel("minimum wheel height [ft]")
    ax_v.set_title("(b) true airspeed [kt]", loc="left", fontsize=10)
    ax_v.set_ylabel("true airspeed [kt]")
    ax_v.set_xlabel("distance [ft]")
    if plotted_h:
        ax_h.legend(fontsize=8, loc="best")
    if title:
        fig.suptitle(title)
    return _save(fig, out_path, dpi)


# --------------------------------------------------------------------------------------------
# optimum CDP (Fig. 9)
# --------------------------------------------------------------------------------------------


def _point_value(point, key):
    """Return ``point[key]`` as float, NaN when missing or not numeric."""
    value = point.get(key)
    try:
        return float(value)
    except (TypeError, ValueError):
        return float("nan")


def _split_at(v, y, v0):
    """Split a polyline into the parts below v0 and at or above v0.

    The segment that crosses v0 is cut at v0 (linear interpolation) so the two parts
    meet.

    Parameters
    ----------
    v, y : numpy.ndarray
        Abscissa sorted ascending, and ordinate (both finite).
    v0 : float or None
        Split abscissa; None puts everything below.

    Returns
    -------
    tuple of (numpy.ndarray, numpy.ndarray, numpy.ndarray, numpy.ndarray)
        (v_below, y_below, v_above, y_above).
    """
    if v0 is None or not np.isfinite(v0):
        return v, y, v[:0], y[:0]
    below = v < v0
    vb, yb, va, ya = v[below], y[below], v[~below], y[~below]
    if vb.size and va.size and va[0] > v0:
        y0 = yb[-1] + (ya[0] - yb[-1]) * (v0 - vb[-1]) / (va[0] - vb[-1])
        vb, yb = np.append(vb, v0), np.append(yb, y0)
        va, ya = np.insert(va, 0, v0), np.insert(ya, 0, y0)
    elif vb.size and va.size:  # first point sits exactly on v0
        vb, yb = np.append(vb, va[0]), np.append(yb, ya[0])
    return vb, yb, va, ya


def _finish_panel(ax, title, ylabel):
    """Grid, a left-aligned panel title, the y label and a legend if anything is labelled."""
    ax.grid(True, alpha=0.3)
    ax.set_title(title, loc="left", fontsize=10)
    ax.set_ylabel(ylabel)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8, loc="best")


def plot_optimum(points, out_path, *, toss=None, dpi=110):
    """Write continued-takeoff distance and optimal CDP height against liftoff speed (Fig. 9).

    Parameters
    ----------
    points : list of dict
        Each ``{"liftoff_speed": m/s, "optimal_cdp_height": m, "cto_distance": m,
        "status": "ok" | "inconclusive" | "failed"}``. ``ok`` points are joined by a solid
        line below TOSS and a dashed line at or above TOSS; ``inconclusive`` points are
        hollow markers and ``failed`` points crosses (at the bottom of the panel when their
        value is NaN or missing).
    out_path : str or os.PathLike
        File to write (``.png``, ``.pdf`` or ``.svg``); parent directories are created.
    toss : float, optional
        Takeoff safety speed V_TOSS [m/s], drawn as a dotted vertical line.
    dpi : float, optional
        Resolution [dots per inch].

    Returns
    -------
    pathlib.Path
        The path written.
    """
    fig = _new_figure((7.0, 7.0))
    ax_d, ax_h = fig.subplots(2, 1, sharex=True)
    pts = [p for p in (points or []) if p is not None]
    speed = np.array([_point_value(p, "liftoff_speed") for p in pts], dtype=float)
    status = np.array([str(p.get("status", "ok")) for p in pts], dtype=object)
    panels = (
        (ax_d, "cto_distance", FT, "(a) continued-takeoff distance [ft]",
         "continued-takeoff distance [ft]"),
        (ax_h, "optimal_cdp_height", FT, "(b) optimal CDP height [ft]",
         "optimal CDP height [ft]"),
    )
    for ax, key, unit, panel_title, ylabel in panels:
        y = np.array([_point_value(p, key) for p in pts], dtype=float)
        drawn = 0
        ok = (status == "ok") & _finite(speed, y) if len(pts) else np.zeros(0, dtype=bool)
        if ok.any():
            order = np.argsort(speed[ok])
            v_ok, y_ok = speed[ok][order] / KT, y[ok][order] / unit
            toss_kt = toss / KT if toss is not None and np.isfinite(toss) else None
            vb, yb, va, ya = _split_at(v_ok, y_ok, toss_kt)
            if vb.size:
                ax.plot(vb, yb, color="C0", ls="-", lw=1.5)
            if va.size:
                ax.plot(va, ya, color="C0", ls="--", lw=1.5)
            ax.plot(v_ok, y_ok, color="C0", marker="o", ls="none", label="ok")
            drawn += int(ok.sum())
        for state, style in (
            ("inconclusive", dict(marker="o", mfc="none", mec="C1", ls="none")),
            ("failed", dict(marker="x", color="C3", ls="none")),
        ):
            sel = (status == state) & np.isfinite(speed) if len(pts) else np.zeros(0, bool)
            if not sel.any():
                continue
            known = sel & np.isfinite(y)
            unknown = sel & ~np.isfinite(y)
            if known.any():
                ax.plot(speed[known] / KT, y[known] / unit, label=state, **style)
            if unknown.any():
                ax.plot(speed[unknown] / KT, np.full(int(unknown.sum()), 0.03),
                        transform=ax.get_xaxis_transform(),
                        label=None if known.any() else state, **style)
            drawn += int(sel.sum())
        if toss is not None and np.isfinite(toss):
            ax.axvline(toss / KT, color="k", ls=":", lw=0.9)
            ax.annotate("TOSS", xy=(toss / KT, 0.97), xycoords=("data", "axes fraction"),
                        xytext=(2, 0), textcoords="offset points", ha="left", va="top",
                        fontsize=8)
        if drawn == 0:
            _not_recorded(ax)
        _finish_panel(ax, panel_title, ylabel)
    ax_h.set_xlabel("liftoff speed [kt]")
    return _save(fig, out_path, dpi)


def plot_exposure(result, out_path, *, dpi=110):
    """Write the Category A "exposure" figure of ``mjroll runway``: the distance needed against
    the point of the engine failure, rejected takeoffs and continued ones, with the CDP.

    Parameters
    ----------
    result : dict
        :func:`mjroll.runway.required_runway`'s result (SI): ``points`` (``time`` [s],
        ``distance`` [m] of the failure, ``decision``, ``outcome``, ``distance_needed`` [m]),
        ``t_cdp`` [s], ``required_runway`` [m] or None.
    out_path : str or os.PathLike
        File to write (``.png``, ``.pdf`` or ``.svg``).

    Returns
    -------
    pathlib.Path
        The path written.
    """
    fig = _new_figure((7.5, 4.5))
    ax = fig.subplots()
    pts = [p for p in result.get("points", []) if p.get("distance") is not None]
    for decision, style, label in (("reject", dict(color="C0", marker="o"), "rejected (RTO)"),
                                   ("continue", dict(color="C1", marker="s"), "continued (CTO)")):
        sel = [p for p in pts if p["decision"] == decision and p["distance_needed"] is not None]
        if sel:
            x = np.array([p["distance"] for p in sel]) / FT
            y = np.array([p["distance_needed"] for p in sel]) / FT
            order = np.argsort(x)
            ax.plot(x[order], y[order], ls="-", lw=1.2, ms=4, label=label, **style)
    bad = [p for p in pts if p["outcome"] not in ("stopped", "success")]
    if bad:
        ax.plot([p["distance"] / FT for p in bad], np.full(len(bad), 0.03), "x", color="C3",
                transform=ax.get_xaxis_transform(), label="failure (unsafe)")
    cdp = [p for p in result.get("points", []) if p.get("at") == "cdp"]
    if cdp and cdp[0].get("distance") is not None:
        ax.axvline(cdp[0]["distance"] / FT, color="k", ls=":", lw=0.9)
        ax.annotate("CDP", xy=(cdp[0]["distance"] / FT, 0.97), xycoords=("data", "axes fraction"),
                    xytext=(2, 0), textcoords="offset points", ha="left", va="top", fontsize=8)
    req = result.get("required_runway")
    if req is not None:
        ax.axhline(req / FT, color="k", ls="--", lw=0.9)
        ax.annotate(f"required runway {req / FT:.0f} ft", xy=(0.01, req / FT),
                    xycoords=("axes fraction", "data"), xytext=(0, 3),
                    textcoords="offset points", fontsize=8)
    if not pts:
        _not_recorded(ax)
    ax.grid(True, alpha=0.3)
    ax.set_xlabel("distance from the start at the engine failure [ft]")
    ax.set_ylabel("distance needed [ft]")
    ax.set_title(f"Category A exposure: {result.get('name', '')}", loc="left", fontsize=10)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8, loc="best")
    return _save(fig, out_path, dpi)


RUNWAY_STATUS_LEGEND = {
    "unsafe": "unsafe: a failure point neither stops nor climbs out",
    "failed": "failed: no CDP gives a safe continued takeoff",
}
"""Legend text of the speeds without a usable optimum in :func:`plot_runway_optimum`."""
RUNWAY_NOT_POSSIBLE_LABEL = ("not possible: no CDP gives both a stopped reject and a "
                             "safe continue")
"""Legend text of the shaded band over the ``not_possible`` speeds."""


def plot_runway_optimum(result, out_path, *, dpi=110):
    """Write the runway objective's Fig. 9: the rejected-takeoff (RTO), continued-takeoff
    (CTO) and required-runway distances at the optimal CDP, and that CDP, against the
    liftoff speed.

    Parameters
    ----------
    result : dict
        :func:`mjroll.runway.optimize_runway`'s result (SI): ``points`` (each
        ``liftoff_speed`` [m/s], ``optimal_cdp_height``, ``rto_distance``,
        ``cto_distance``, ``required_runway`` [m], ``limited_by``, ``status``), ``optimum``
        (one of the points or None) and ``toss`` [m/s]. ``ok`` speeds are joined by lines;
        an ``unsafe`` speed's RTO and CTO are hollow markers with a cross at the longer
        (never joined to the curves: it is not a runway anyone may use), a ``failed``
        speed a cross at the bottom of the distance panel; both are crosses at their CDP,
        if any, in the CDP panel and are explained in the legend
        (:data:`RUNWAY_STATUS_LEGEND`); a ``not_possible`` speed is a shaded band
        (:data:`RUNWAY_NOT_POSSIBLE_LABEL`).
    out_path : str or os.PathLike
        File to write (``.png``, ``.pdf`` or ``.svg``).
    dpi : float, optional
        Resolution [dots per inch].

    Returns
    -------
    pathlib.Path
        The path written.
    """
    fig = _new_figure((7.5, 7.5))
    ax_d, ax_h = fig.subplots(2, 1, sharex=True)
    pts = sorted([p for p in (result.get("points") or []) if p is not None],
                 key=lambda p: _point_value(p, "liftoff_speed"))
    speed = np.array([_point_value(p, "liftoff_speed") for p in pts], dtype=float) / KT
    status = [str(p.get("status")) for p in pts]
    ok = np.array([st == "ok" for st in status], dtype=bool)
    drawn = False
    for key, style, label in (
            ("rto_distance", dict(color="C0", marker="v", ls="-"), "rejected takeoff (RTO)"),
            ("cto_distance", dict(color="C1", marker="^", ls="-"), "continued takeoff (CTO)"),
            ("required_runway", dict(color="k", marker="o", ls="-", lw=2.0),
             "required runway (whole failure grid)")):
        y = np.array([_point_value(p, key) for p in pts], dtype=float) / FT
        sel = ok & np.isfinite(y) & np.isfinite(speed) if pts else ok
        if sel.any():
            ax_d.plot(speed[sel], y[sel], ms=5, label=label, **style)
            drawn = True
    best = result.get("optimum")
    if best is not None and best.get("required_runway") is not None:
        how = "balanced" if best.get("balanced") else f"set by the {best.get('limited_by')}"
        ax_d.plot([best["liftoff_speed"] / KT], [best["required_runway"] / FT], marker="o",
                  ms=13, mfc="none", mec="C2", mew=2.0, ls="none",
                  label=f"optimum {best['liftoff_speed'] / KT:.1f} kt, "
                        f"{best['required_runway'] / FT:.0f} ft ({how})")
    h = np.array([_point_value(p, "optimal_cdp_height") for p in pts], dtype=float) / FT
    limited = [p.get("limited_by") for p in pts]
    for kind, marker, label in (("balanced", "o", "balanced (RTO = CTO)"),
                                ("cto", "^", "set by the CTO"),
                                ("rto", "v", "set by the RTO (the lowest CDP with a safe continue)")):
        sel = np.array([lim == kind for lim in limited], dtype=bool) & ok & np.isfinite(h)
        if sel.any():
            ax_h.plot(speed[sel], h[sel], marker=marker, color="C0", ls="none", ms=6,
                      label=label)
            drawn = True
    sel_ok = ok & np.isfinite(h) if pts else ok
    if sel_ok.sum() > 1:
        ax_h.plot(speed[sel_ok], h[sel_ok], color="C0", lw=1.0, ls="-")
    rto = np.array([_point_value(p, "rto_distance") for p in pts], dtype=float) / FT
    cto = np.array([_point_value(p, "cto_distance") for p in pts], dtype=float) / FT
    for state, style in (("unsafe", dict(marker="x", color="C3", ls="none", ms=8)),
                         ("failed", dict(marker="X", color="C4", ls="none", ms=8))):
        sel = np.array([st == state for st in status], dtype=bool) & np.isfinite(speed)
        if not sel.any():
            continue
        drawn = True
        label = RUNWAY_STATUS_LEGEND[state]
        # an unsafe speed's critical pair was flown: shown hollow, never joined to the
        # curves (the longer of the two is not a runway anyone may use)
        worst = np.fmax(rto, cto)
        known = sel & np.isfinite(worst)
        for y, marker, color, what in ((rto, "v", "C0", "RTO"), (cto, "^", "C1", "CTO")):
            pick = known & np.isfinite(y)
            if pick.any():
                ax_d.plot(speed[pick], y[pick], marker=marker, mfc="none", mec=color, ls="none",
                          ms=6, label=f"{what} of an {state} speed")
        if known.any():
            ax_d.plot(speed[known], worst[known], label=label, **style)
            label_bottom = None
        else:
            label_bottom = label
        unknown = sel & ~np.isfinite(worst)
        if unknown.any():
            ax_d.plot(speed[unknown], np.full(int(unknown.sum()), 0.04),
                      transform=ax_d.get_xaxis_transform(), label=label_bottom, **style)
        known_h = sel & np.isfinite(h)
        if known_h.any():
            ax_h.plot(speed[known_h], h[known_h], label=label, **style)
    # not_possible speeds: a shaded band half-way to their neighbours (nothing to plot)
    impossible = [v for v, st in zip(speed, status) if st == "not_possible" and np.isfinite(v)]
    if impossible:
        grid = np.unique(speed[np.isfinite(speed)])

        def band(v):
            i = int(np.searchsorted(grid, v))
            left = v - grid[i - 1] if i > 0 else None
            right = grid[i + 1] - v if i + 1 < len(grid) else None
            lo, hi = left or right or 5.0, right or left or 5.0
            return v - 0.5 * lo, v + 0.5 * hi

        for ax in (ax_d, ax_h):
            for j, v in enumerate(impossible):
                ax.axvspan(*band(v), color="0.88", zorder=0, lw=0,
                           label=RUNWAY_NOT_POSSIBLE_LABEL if j == 0 and ax is ax_d else None)
        drawn = True
    toss = result.get("toss")
    for ax in (ax_d, ax_h):
        if toss is not None and np.isfinite(toss):
            ax.axvline(toss / KT, color="k", ls=":", lw=0.9)
            ax.annotate(f"TOSS {toss / KT:.1f} kt", xy=(toss / KT, 0.97),
                        xycoords=("data", "axes fraction"), xytext=(2, 0),
                        textcoords="offset points", ha="left", va="top", fontsize=8)
        if not drawn:
            _not_recorded(ax)
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="best")
    ax_d.set_title("(a) distance at the optimal CDP", loc="left", fontsize=10)
    ax_d.set_ylabel("distance [ft]")
    ax_h.set_title("(b) CDP height of the shortest required runway", loc="left", fontsize=10)
    ax_h.set_ylabel("optimal CDP height [ft]")
    ax_h.set_xlabel("liftoff speed [kt]")
    return _save(fig, out_path, dpi)


def plot_recognition_sweep(points, out_path, *, floor=None, title=None, dpi=110):
    """Write the recognition-time sweep (:func:`mjroll.recognition.recognition_sweep`): the CTO
    distance, the lowest wheel height and the lowest rotor speed against the recognition time,
    the failed runs marked by who limits them (the aircraft or the technique).

    Parameters
    ----------
    points : list of dict
        The sweep's points (SI): ``recognition_time`` [s], ``outcome``, ``cto_distance`` [m],
        ``min_wheel_height`` [m], ``min_rotor_speed`` [-], ``rotor_speed_at_recognition``
        [-], ``limited_by``.
    out_path : str or os.PathLike
        File to write (``.png``, ``.pdf`` or ``.svg``).
    floor : float, optional
        [-] the rotor-speed floor of the vehicle, drawn as a line.
    title : str, optional
        The figure's title (the conditions).

    Returns
    -------
    pathlib.Path
        The path written.
    """
    fig = _new_figure((7.0, 8.0))
    ax_d, ax_h, ax_n = fig.subplots(3, 1, sharex=True)
    t = np.array([p["recognition_time"] for p in points], dtype=float)
    ok = np.array([p["outcome"] == "success" for p in points], dtype=bool)

    def values(key, unit):
        return np.array([np.nan if p.get(key) is None else p[key] / unit for p in points],
                        dtype=float)

    cto = values("cto_distance", FT)
    h = values("min_wheel_height", FT)
    nr = values("min_rotor_speed", 0.01)
    nr_rec = values("rotor_speed_at_recognition", 0.01)
    ax_d.plot(t[ok], cto[ok], "o-", color="C0", ms=4, label="success")
    ax_h.plot(t[ok], h[ok], "o-", color="C0", ms=4)
    ax_h.axhline(15.0, color="C3", ls=":", lw=0.9)
    ax_h.annotate("15-ft floor", xy=(0.01, 15.0), xycoords=("axes fraction", "data"),
                  xytext=(0, 2), textcoords="offset points", fontsize=8, color="C3")
    ax_n.plot(t, nr, "o-", color="C0", ms=4, label="lowest rotor speed")
    ax_n.plot(t, nr_rec, "s", mfc="none", color="C2", ms=4, label="at recognition")
    if floor is not None:
        ax_n.axhline(100 * floor, color="C3", ls=":", lw=0.9)
        ax_n.annotate(f"floor {100 * floor:.0f} %", xy=(0.01, 100 * floor),
                      xycoords=("axes fraction", "data"), xytext=(0, 2),
                      textcoords="offset points", fontsize=8, color="C3")
    for who, marker, color in (("aircraft", "x", "C3"), ("technique", "^", "C1")):
        sel = np.array([p.get("limited_by") == who for p in points], dtype=bool)
        if sel.any():
            ax_d.plot(t[sel], np.full(int(sel.sum()), 0.05), marker, color=color, ls="none",
                      transform=ax_d.get_xaxis_transform(),
                      label=f"failed: the {who} limits")
    other = ~ok & np.array([p.get("limited_by") is None for p in points], dtype=bool)
    if other.any():
        ax_d.plot(t[other], np.full(int(other.sum()), 0.05), "s", color="0.4", ls="none",
                  transform=ax_d.get_xaxis_transform(), label="failed: other")
    for ax, text, label in ((ax_d, "(a) continued-takeoff distance", "CTO [ft]"),
                            (ax_h, "(b) lowest wheel height after the failure", "height [ft]"),
                            (ax_n, "(c) rotor speed", "Nr [%]")):
        _finish_panel(ax, text, label)
    ax_n.set_xlabel("recognition time [s]")
    if title:
        fig.suptitle(title, fontsize=10)
    return _save(fig, out_path, dpi)
