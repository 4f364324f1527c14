"""Flight-manual chart figures of ``mjroll chart`` (PNG, PDF or SVG).

The input is the chart document of :func:`mjroll.chart.chart_document`, whose rows are
already in the report units (lb, ft, kt, degC): these figures are the edge, so no unit is
converted here and every axis label names its unit. matplotlib is imported lazily with the
non-interactive Agg backend, and figures are built on :class:`matplotlib.figure.Figure`
(no pyplot state).

Functions
---------
plot_required_runway
    Required runway against gross weight, one line per pressure altitude and temperature
    (and wind), as a flight manual's takeoff-distance chart draws it.
plot_speeds
    The recommended liftoff speed (with TOSS) and decision point (CDP) against weight.
plot_max_weight
    The heaviest weight whose required runway fits each runway length, against density
    altitude; interpolated between flown weights whose status is ``ok`` (the figure says
    so).

Conditions that are not ``ok`` are not joined to the lines: each is a mark near the bottom
edge of the axes in its line's colour (one row and one mark shape per line, in the legend), over a band shaded by its status that runs half-way
to the neighbouring weights; a legend entry says what the status means.
"""

from __future__ import annotations

from pathlib import Path

from mjroll import outputs
from mjroll.plots import figure_format, FIGURE_FORMATS

__all__ = ["plot_required_runway", "plot_speeds", "plot_max_weight", "STATUS_STYLE"]

STATUS_STYLE = {
    "inconclusive": ("#f0a030", "inconclusive: the critical failures are safe, not every "
                                "failure point"),
    "not_possible": ("#d04040", "not possible: no liftoff speed has a safe decision point"),
    "no_toss": ("#808080", "no TOSS: no 100 ft/min one-engine climb"),
}
"""Shading colour and legend text of each status that is not ``ok``."""
_LINESTYLES = ("-", "--", "-.", ":")
_MARKERS = ("o", "s", "D", "^", "v", "P")


def _figure(figsize):
    import matplotlib

    if matplotlib.get_backend().lower() not in ("agg", "pdf", "svg"):
        try:
            matplotlib.use("Agg", force=False)
        except Exception:  # pragma: no cover - a backend already in use elsewhere
            pass
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained")


def _save(fig, out_path, dpi):
    path = Path(out_path)
    fmt = figure_format(path)
    assert fmt in FIGURE_FORMATS.values()
    path.parent.mkdir(parents=True, exist_ok=True)
    with outputs.atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format=fmt)
    return path


def _num(x) -> str:
    x = float(x)
    return f"{x:,.0f}" if abs(x - round(x)) < 1e-9 else f"{x:,.1f}"


def _temperature(c) -> str:
    dev = c.get("isa_deviation_c")
    if dev is not None and abs(dev) < 0.05:
        return "ISA"
    if dev is not None:
        return f"ISA{dev:+.0f} ({c['oat_c']:.0f} \N{DEGREE SIGN}C)"
    return f"{c['oat_c']:.0f} \N{DEGREE SIGN}C"


def _chains(doc):
    """The conditions by chain (pressure altitude, OAT, wind), each sorted by weight, and a
    style (colour by altitude, line style by temperature, marker by wind) for each."""
    chains: dict = {}
    for c in doc["conditions"]:
        chains.setdefault((c["pressure_altitude_ft"], c["oat_c"], c["wind_kt"]), []).append(c)
    alts = sorted({k[0] for k in chains})
    winds = sorted({k[2] for k in chains})
    out = []
    colours = ("#1f5fa8", "#c0392b", "#27864a", "#8e44ad", "#d35400", "#2c3e50", "#7f8c00")
    for key in sorted(chains):
        cs = sorted(chains[key], key=lambda c: c["gross_weight_lb"])
        temps = sorted({k[1] for k in chains if k[0] == key[0]})
        c0 = cs[0]
        label = f"{_num(key[0])} ft, {_temperature(c0)}"
        if len(winds) > 1:
            label += f", wind {key[2]:g} kt"
        label += f" (DA {_num(c0['density_altitude_ft'])} ft)"
        out.append({"conditions": cs, "label": label,
                    "colour": colours[alts.index(key[0]) % len(colours)],
                    "linestyle": _LINESTYLES[temps.index(key[1]) % len(_LINESTYLES)],
                    "marker": _MARKERS[winds.index(key[2]) % len(_MARKERS)]})
    return out


def _segments(cs, key):
    """Runs of consecutive weights that are ``ok`` and have ``key``: the lines to draw."""
    segs, cur = [], []
    for c in cs:
        if c["status"] == "ok" and c.get(key) is not None:
            cur.append(c)
        else:
            if cur:
                segs.append(cur)
            cur = []
    if cur:
        segs.append(cur)
    return segs


_CROSSES = ("x", "+", "1", "*", "X", "P", "2", "3")


def _shade(ax, doc, chains):
    """Bands and bottom-edge marks for the conditions that are not ``ok``; returns the
    legend handles (one mark per line that has such conditions, one band per status)."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    weights = sorted({c["gross_weight_lb"] for c in doc["conditions"]})
    half = {}
    for i, w in enumerate(weights):
        left = 0.5 * (w - weights[i - 1]) if i else (
            0.5 * (weights[1] - w) if len(weights) > 1 else 250.0)
        right = 0.5 * (weights[i + 1] - w) if i + 1 < len(weights) else left
        half[w] = (w - left, w + right)
    shown, marks, banded = [], [], set()
    trans = ax.get_xaxis_transform()
    row = 0
    for ch in chains:
        bad = [c for c in ch["conditions"] if c["status"] != "ok"]
        if not bad:
            continue
        mark = _CROSSES[row % len(_CROSSES)]
        for c in bad:
            st = c["status"]
            colour = STATUS_STYLE.get(st, ("#808080", st))[0]
            w = c["gross_weight_lb"]
            if (w, st) not in banded:      # one band per weight and status
                a, b = half[w]
                ax.axvspan(a, b, color=colour, alpha=0.13, lw=0)
                banded.add((w, st))
            # one row of marks per line, so that lines not ok at one weight all show
            ax.plot([w], [0.03 + 0.045 * row], transform=trans, marker=mark, ms=8, mew=2,
                    color=ch["colour"], clip_on=False, ls="none")
            if st not in shown:
                shown.append(st)
        marks.append(Line2D([], [], marker=mark, ms=7, mew=2, color=ch["colour"], ls="none",
                            label=f"{ch['label'].split(' (DA')[0]}: not ok at the weights "
                                  f"marked"))
        row += 1
    if row:     # room below the lines for the rows of marks
        lo, hi = ax.get_ylim()
        ax.set_ylim(lo - (0.05 * row + 0.03) * (hi - lo) / (1 - 0.05 * row - 0.03), hi)
    return marks + [Patch(color=STATUS_STYLE.get(s, ("#808080", s))[0], alpha=0.3,
                          label=STATUS_STYLE.get(s, (None, s))[1]) for s in shown]


def _footer(fig, doc):
    prov = doc.get("provenance") or {}
    sha = (doc.get("scenario_sha256") or "")[:12]
    fig.suptitle(f"mjroll {doc.get('mjroll_version')}  scenario "
                 f"{Path(prov.get('scenario_file') or '?').name} (sha256 {sha})  chart "
                 f"{doc.get('chart_fingerprint')}", fontsize=6.5, color="#666", x=0.99,
                 ha="right")


def _weight_ticks(ax, doc):
    weights = sorted({c["gross_weight_lb"] for c in doc["conditions"]})
    ax.set_xticks(weights)
    ax.set_xticklabels([_num(w) for w in weights])
    if len(weights) > 1:
        pad = 0.5 * min(b - a for a, b in zip(weights, weights[1:]))
        ax.set_xlim(weights[0] - pad, weights[-1] + pad)
    ax.grid(True, alpha=0.3)


def plot_required_runway(doc: dict, out_path, *, dpi=110):
    """Required runway [ft] against gross weight [lb], one line per pressure altitude and
    temperature (labelled with its density altitude); statuses that are not ``ok`` shaded.

    Returns the path written."""
    fig = _figure((8.0, 5.4))
    ax = fig.add_subplot(1, 1, 1)
    chains = _chains(doc)
    for ch in chains:
        first = True
        for seg in _segments(ch["conditions"], "required_runway_ft"):
            ax.plot([c["gross_weight_lb"] for c in seg], [c["required_runway_ft"] for c in seg],
                    color=ch["colour"], ls=ch["linestyle"], marker=ch["marker"],
                    label=ch["label"] if first else None)
            first = False
        if first:   # no ok weight: still in the legend
            ax.plot([], [], color=ch["colour"], ls=ch["linestyle"], marker=ch["marker"],
                    label=ch["label"] + ": none ok")
    handles = _shade(ax, doc, chains)
    _weight_ticks(ax, doc)
    ax.set_xlabel("gross weight [lb]")
    ax.set_ylabel("required runway [ft]")
    ax.set_title("Category A required runway (engine failure at any point; "
                 "optimal V$_{LO}$ and CDP at each weight)", fontsize=10)
    h, labels = ax.get_legend_handles_labels()
    ax.legend(h + handles, labels + [p.get_label() for p in handles], fontsize=7.5,
              title="pressure altitude, temperature", title_fontsize=8, loc="upper left")
    _footer(fig, doc)
    return _save(fig, out_path, dpi)


def plot_speeds(doc: dict, out_path, *, dpi=110):
    """The recommended liftoff speed V_LO [kt] (with TOSS dotted) and decision point CDP [ft]
    against gross weight [lb], one line per pressure altitude and temperature.

    Returns the path written."""
    fig = _figure((11.0, 7.0))
    ax1 = fig.add_subplot(2, 1, 1)
    ax2 = fig.add_subplot(2, 1, 2, sharex=ax1)
    chains = _chains(doc)
    for ch in chains:
        style = dict(color=ch["colour"], ls=ch["linestyle"], marker=ch["marker"])
        first = True
        for seg in _segments(ch["conditions"], "optimal_liftoff_speed_kt"):
            w = [c["gross_weight_lb"] for c in seg]
            ax1.plot(w, [c["optimal_liftoff_speed_kt"] for c in seg],
                     label=ch["label"] if first else None, **style)
            ax2.plot(w, [c["optimal_cdp_height_ft"] for c in seg], **style)
            first = False
        if first:
            ax1.plot([], [], label=ch["label"] + ": none ok", **style)
        toss = [c for c in ch["conditions"] if c.get("toss_kt") is not None]
        ax1.plot([c["gross_weight_lb"] for c in toss], [c["toss_kt"] for c in toss],
                 color=ch["colour"], ls=":", lw=1.0, marker="|", ms=6)
    ax1.plot([], [], color="k", ls=":", lw=1.0, marker="|", label="TOSS (dotted, same colour)")
    handles = _shade(ax1, doc, chains)
    _shade(ax2, doc, chains)
    _weight_ticks(ax2, doc)
    ax1.grid(True, alpha=0.3)
    ax1.set_ylabel("liftoff speed V$_{LO}$ [kt]")
    ax2.set_ylabel("decision point CDP height [ft]")
    ax2.set_xlabel("gross weight [lb]")
    ax1.set_title("Recommended liftoff speed and decision point (shortest required runway)",
                  fontsize=10)
    h, labels = ax1.get_legend_handles_labels()
    ax1.legend(h + handles, labels + [p.get_label() for p in handles], fontsize=7.5,
               loc="upper left", bbox_to_anchor=(1.01, 1.0))
    _footer(fig, doc)
    return _save(fig, out_path, dpi)


def plot_max_weight(doc: dict, out_path, *, dpi=110):
    """The heaviest gross weight [lb] whose required runway fits each runway length [ft],
    against density altitude [ft] (:func:`mjroll.chart.max_weight_table`).

    A filled marker is interpolated between two flown weights that are both ``ok``; an
    open triangle up is a flown weight that fits with nothing ``ok`` heavier to interpolate
    to (at least this); a triangle down on the lightest flown weight means even that one
    does not fit. Returns the path written."""
    fig = _figure((8.0, 5.4))
    ax = fig.add_subplot(1, 1, 1)
    rows = doc["max_weight"]
    weights = sorted({c["gross_weight_lb"] for c in doc["conditions"]})
    colours = ("#1f5fa8", "#c0392b", "#27864a", "#8e44ad", "#d35400", "#2c3e50")
    lines: dict = {}
    for r in rows:
        lines.setdefault((r["runway_length_ft"], r["wind_kt"]), []).append(r)
    winds = sorted({k[1] for k in lines})
    below: dict = {}
    for i, ((length, wind), rs) in enumerate(sorted(lines.items())):
        rs = sorted(rs, key=lambda r: r["density_altitude_ft"])
        colour = colours[i % len(colours)]
        label = f"runway {_num(length)} ft" + (f", wind {wind:g} kt" if len(winds) > 1 else "")
        xs = [r["density_altitude_ft"] for r in rs if r["max_gross_weight_lb"] is not None]
        ys = [r["max_gross_weight_lb"] for r in rs if r["max_gross_weight_lb"] is not None]
        ax.plot(xs, ys, color=colour, lw=1.5, label=label)
        for r in rs:
            da = r["density_altitude_ft"]
            if r["basis"] == "interpolated":
                ax.plot([da], [r["max_gross_weight_lb"]], "o", color=colour)
            elif r["basis"] == "at_least":
                ax.plot([da], [r["max_gross_weight_lb"]], "^", color=colour, mfc="white",
                        ms=9, mew=1.5)
            else:
                # the lines' marks side by side; the reason once per density altitude
                span = max(r2["density_altitude_ft"] for r2 in rows) - min(
                    r2["density_altitude_ft"] for r2 in rows)
                ax.plot([da + (i - 0.5 * (len(lines) - 1)) * 0.012 * max(span, 1000.0)],
                        [weights[0]], "v", color=colour, mfc="white", ms=8, mew=1.5)
                below.setdefault(da, r["note"])
    for da, note in below.items():
        ax.annotate(note or "", (da, weights[0]), xytext=(0, 10), textcoords="offset points",
                    rotation=90, fontsize=6.5, ha="center", va="bottom", color="#444")
    ax.plot([], [], "o", color="k", label="interpolated between ok flown weights")
    ax.plot([], [], "^", color="k", mfc="white", label="at least (heaviest ok weight that fits)")
    ax.plot([], [], "v", color="k", mfc="white", label="below the lightest flown weight")
    for w in weights:
        ax.axhline(w, color="#999", lw=0.6, ls=":")
    if weights:
        pad = 0.15 * max(weights[-1] - weights[0], 1000.0)
        ax.set_ylim(weights[0] - pad, weights[-1] + pad)
    ax.set_xlabel("density altitude [ft]")
    ax.set_ylabel("maximum gross weight [lb]")
    ax.set_title("Maximum takeoff weight for the runway available (Category A)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7.5, loc="best")
    ax.text(0.99, 0.01, "weights flown: " + ", ".join(_num(w) for w in weights) + " lb "
            "(dotted);\nbetween them linear in the required runway, only where both are ok",
            transform=ax.transAxes, ha="right", va="bottom", fontsize=7, color="#444")
    _footer(fig, doc)
    return _save(fig, out_path, dpi)
