"""What :mod:`mjroll.render` draws over the scene: the height marks, the trail of the
flight path, the events (liftoff, engine failure, decision point, touchdown ...), the frame
times of a video, the strip of time-history panels and the progress line.
"""

from __future__ import annotations

import math
import sys
import time as _time
from dataclasses import dataclass

import numpy as np

HEIGHT_MARKS_FT = (15.0, 35.0)
"""[ft] heights of the height marks: the FAR 29.59 floor and the continued-takeoff end."""
HEIGHT_MARK_COLOURS = ((1.0, 0.2, 0.0, 1.0), (0.0, 0.75, 1.0, 1.0))
"""RGBA of the 15-ft and 35-ft marks: saturated hues, because the lights of the scene
brighten a line by up to ~1.6x (an orange turned yellow)."""
HEIGHT_MARK_OFFSET = 3.0
"""[m] the height marks stand in the vertical plane this far left of (beyond, from the side
camera) the aircraft's mean track."""
HEIGHT_MARK_WIDTH = 2.5
"""[pixels] line width of the height marks."""
HEIGHT_MARK_HALF_LENGTH = 60.0
"""[m] the height marks reach this far ahead of and behind the aircraft (past the side
view's edges; shorter than the run, so they do not run off to the horizon in the other
views)."""

TRAIL_TOLERANCE = 0.03
"""[m] the trail polyline is simplified to this deviation from the recorded path."""
TRAIL_WIDTH = 3.0
"""[pixels] line width of the trail."""
TRAIL_LIFT = 0.05
"""[m] lowest trail height: just over the drawn asphalt (30 mm), where the tyres roll."""
TRAIL_COLOURS = {"oei": (1.0, 0.4, 0.0, 1.0), "reject": (1.0, 0.0, 0.05, 1.0)}
"""Trail colour per phase (RGBA); other phases are white."""
_WHITE = (1.0, 1.0, 1.0, 1.0)

EVENT_SPECS = (
    # (summary key of the time [s], summary key of the distance [m], event key, label)
    ("liftoff_time", "liftoff_distance", "liftoff", "liftoff"),
    ("cdp_time", "cdp_distance", "cdp", "CDP"),
    ("engine_failure_time", "engine_failure_distance", "engine_failure", "engine failure"),
    ("min_wheel_height_time", "min_wheel_height_distance", "lowest", "lowest point"),
    (None, "touchdown_distance", "touchdown", "touchdown"),
    ("cto_time", "cto_distance", "end", "end point"),
    ("takeoff_time", "takeoff_distance", "end", "end point"),
    ("stop_time", "rto_distance", "stop", "stop"),
)
"""Events marked in the video and where the summary keeps them (SI, times and distances
from the start of the history). An event with a distance but no time (a reject's touchdown)
is placed at the first sample that reaches that distance after the engine failure."""
EVENT_COLOURS = {
    "liftoff": (0.1, 0.8, 0.1, 1.0), "cdp": (1.0, 0.8, 0.0, 1.0),
    "engine_failure": (1.0, 0.3, 0.0, 1.0), "lowest": (0.8, 0.1, 1.0, 1.0),
    "touchdown": (0.9, 0.9, 0.9, 1.0), "end": (0.0, 0.5, 1.0, 1.0),
    "stop": (1.0, 0.0, 0.05, 1.0), "end_of_run": (0.7, 0.7, 0.7, 1.0),
}
EVENT_MERGE_TIME = 0.05
"""[s] events closer than this in time are one marker ("CDP + engine failure")."""
EVENT_BALL_RADIUS = 0.35
"""[m] radius of the ball at an event's point."""

PHASE_NAMES = {"ground_roll": "ground roll", "aeo_climb": "climb, all engines",
               "oei": "one engine inoperative", "reject": "rejected takeoff"}
"""How the overlay names the phases of :mod:`mjroll.phases` (others are shown as they are)."""

PANELS = (
    # (history keys, label, SI -> panel unit divisor)
    (("<main>", "<other>"), "wheel height [ft]", 0.3048),   # lowest main / lowest other wheel
    (("tas",), "airspeed [kt]", 1852.0 / 3600.0),
    (("torque",), "torque [%]", 0.01),
    (("rotor_speed",), "rotor speed [%]", 0.01),
)

__all__ = ["HEIGHT_MARKS_FT", "HEIGHT_MARK_COLOURS", "HEIGHT_MARK_OFFSET", "HEIGHT_MARK_WIDTH",
           "HEIGHT_MARK_HALF_LENGTH", "TRAIL_TOLERANCE", "TRAIL_WIDTH", "TRAIL_LIFT",
           "TRAIL_COLOURS", "EVENT_SPECS", "EVENT_COLOURS", "EVENT_MERGE_TIME",
           "EVENT_BALL_RADIUS", "PHASE_NAMES", "PANELS", "PANEL_FRACTION", "frame_times",
           "engine_failure_time", "Event", "run_events"]
"""The panel strip (``panels=True``): four of the paper's Fig. 5 histories against time."""
PANEL_FRACTION = 0.3


_FT = 0.3048
_KT = 1852.0 / 3600.0


def frame_times(time, fps: float = 30.0, speedup: float = 1.0, t_start=None, t_end=None) -> np.ndarray:
    """Simulated times [s] of the video frames.

    Parameters
    ----------
    time : array_like
        History sample times [s], increasing.
    fps : float
        Video frame rate [1/s].
    speedup : float
        Simulated seconds per video second (1 = real time, 4 = 4x time-lapse): one frame
        every ``speedup / fps`` s of simulated time.
    t_start, t_end : float, optional
        Window of simulated time [s]; default the whole history.

    Returns
    -------
    ndarray
        ``t_start + k * speedup / fps`` for every k that stays within ``t_end``.
    """
    time = np.asarray(time, dtype=float)
    if not (fps > 0 and speedup > 0):
        raise ValueError(f"fps ({fps}) and speedup ({speedup}) must be > 0")
    t0 = float(time[0]) if t_start is None else max(float(t_start), float(time[0]))
    t1 = float(time[-1]) if t_end is None else min(float(t_end), float(time[-1]))
    if t1 < t0:
        raise ValueError(f"empty time window: {t0:g} to {t1:g} s")
    step = speedup / fps
    n = int(math.floor((t1 - t0) / step + 1e-9)) + 1
    return t0 + step * np.arange(n)


def engine_failure_time(history: dict) -> float | None:
    """Time [s] of the first history sample in the ``oei`` phase, or None."""
    phase = np.asarray(history.get("phase", ()), dtype=str)
    hits = np.flatnonzero(phase == "oei")
    return float(history["time"][hits[0]]) if len(hits) else None


@dataclass(frozen=True)
class Event:
    """One event of a run, as :func:`run_events` finds it.

    Attributes
    ----------
    key : str
        ``liftoff``, ``cdp``, ``engine_failure``, ``lowest``, ``touchdown``, ``end``,
        ``stop`` or ``end_of_run``; events at the same time are joined with ``_``
        (``cdp_engine_failure``).
    label : str
        Text shown in the video (``"CDP + engine failure"``).
    time : float
        History time [s] of the event.
    """

    key: str
    label: str
    time: float


def _time_at_distance(history: dict, distance: float, after: float) -> float | None:
    """First history time [s] >= ``after`` at which ``x - x[0]`` reaches ``distance`` [m]."""
    t = np.asarray(history["time"], dtype=float)
    x = np.asarray(history.get("x", ()), dtype=float)
    if len(x) != len(t) or not len(t):
        return None
    s = x - x[0]
    hits = np.flatnonzero((t >= after) & (s >= distance))
    if not len(hits):
        return None
    k = int(hits[0])
    if k == 0 or s[k] == s[k - 1] or t[k - 1] < after:
        return float(t[k])
    w = (distance - s[k - 1]) / (s[k] - s[k - 1])
    return float(t[k - 1] + w * (t[k] - t[k - 1]))


def run_events(history: dict, summary: dict | None) -> list[Event]:
    """The events of a run to mark in its video, in time order.

    Read from the run's summary (:data:`EVENT_SPECS`; times there count from the first
    history sample). Events within :data:`EVENT_MERGE_TIME` of each other are one event. A
    takeoff that reached neither an end point nor a stop gets an ``end_of_run`` event at its
    last sample, labelled with its outcome.

    Parameters
    ----------
    history : dict
        ``RunResult.history`` (``time`` [s]; ``x`` [m] to place distance-only events).
    summary : dict or None
        ``RunResult.summary`` (SI); None gives no events.

    Returns
    -------
    list of Event
    """
    if not summary:
        return []
    t = np.asarray(history["time"], dtype=float)
    if not len(t):
        return []
    t0, t1 = float(t[0]), float(t[-1])
    found = []
    seen = set()
    failure = summary.get("engine_failure_time")
    after = t0 + (float(failure) if failure is not None else 0.0)
    for time_key, distance_key, key, label in EVENT_SPECS:
        if key in seen:
            continue
        value = summary.get(time_key) if time_key else None
        when = None
        if value is not None and math.isfinite(float(value)):
            when = t0 + float(value)
        elif summary.get(distance_key) is not None:
            start = after if key == "touchdown" else t0
            when = _time_at_distance(history, float(summary[distance_key]), start)
        if when is None or not (t0 - 1e-9 <= when <= t1 + 1e-9):
            continue
        seen.add(key)
        found.append(Event(key, label, min(max(when, t0), t1)))
    if found and not seen & {"end", "stop"}:
        outcome = summary.get("outcome", "")
        found.append(Event("end_of_run", f"end of run ({outcome})" if outcome else "end of run", t1))
    found.sort(key=lambda e: e.time)
    merged: list[Event] = []
    for e in found:
        if merged and e.time - merged[-1].time <= EVENT_MERGE_TIME:
            last = merged[-1]
            merged[-1] = Event(f"{last.key}_{e.key}", f"{last.label} + {e.label}", last.time)
        else:
            merged.append(e)
    return merged


def _event_colour(e: Event) -> tuple:
    """RGBA of an event's marker; a merged event takes its first event's colour."""
    if e.key in EVENT_COLOURS:
        return EVENT_COLOURS[e.key]
    for key in EVENT_COLOURS:
        if e.key.startswith(key):
            return EVENT_COLOURS[key]
    return _WHITE


def _label_colour(rgba) -> tuple[int, int, int]:
    """8-bit text colour of a scene mark: its RGBA brightened as the lights of the scene do."""
    return tuple(int(min(255, 255 * 1.4 * c + 40)) for c in rgba[:3])


def _simplify(points: np.ndarray, tolerance: float) -> np.ndarray:
    """Indices of a polyline's vertices to keep so that no point is farther than
    ``tolerance`` [m] from the simplified line (greedy: extend each chord while it fits)."""
    n = len(points)
    if n <= 2:
        return np.arange(n)
    keep = [0]
    i = 0
    while i < n - 1:
        j = i + 1
        step = 1
        # grow the chord by doubling, then back off: O(n log n) on long straight rolls
        best = j
        while True:
            k = min(i + step, n - 1)
            if _chord_fits(points, i, k, tolerance):
                best = k
                if k == n - 1:
                    break
                step *= 2
            else:
                break
        lo, hi = best, min(i + step, n - 1)
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if _chord_fits(points, i, mid, tolerance):
                lo = mid
            else:
                hi = mid
        i = max(lo, j)
        keep.append(i)
    return np.asarray(keep)


def _chord_fits(points, i, k, tolerance) -> bool:
    if k - i < 2:
        return True
    a, b = points[i], points[k]
    ab = b - a
    inner = points[i + 1:k] - a
    length2 = float(ab @ ab)
    if length2 == 0.0:
        dist2 = np.einsum("ij,ij->i", inner, inner)
    else:
        s = np.clip(inner @ ab / length2, 0.0, 1.0)
        off = inner - s[:, None] * ab
        dist2 = np.einsum("ij,ij->i", off, off)
    return bool(np.max(dist2) <= tolerance * tolerance)


class _Progress:
    """A one-line progress bar on stderr (frames done/total, rate, ETA); no dependency."""

    def __init__(self, total: int, enabled: bool = True, label: str = "rendering", file=None):
        self.total = max(1, int(total))
        self.enabled = enabled
        self.label = label
        self.file = file if file is not None else sys.stderr
        self.t0 = _time.perf_counter()
        self._last = -1.0

    def update(self, done: int) -> None:
        if not self.enabled:
            return
        now = _time.perf_counter()
        if done < self.total and now - self._last < 0.25:
            return
        self._last = now
        elapsed = now - self.t0
        rate = done / elapsed if elapsed > 0 else 0.0
        eta = (self.total - done) / rate if rate > 0 else float("nan")
        filled = int(24 * done / self.total)
        bar = "#" * filled + "-" * (24 - filled)
        eta_text = f"{eta:5.0f} s" if math.isfinite(eta) else "    ? s"
        print(f"\r  {self.label}: [{bar}] {done:>5}/{self.total} frames  {rate:5.1f} fps  "
              f"ETA {eta_text}", end="", file=self.file, flush=True)

    def close(self) -> None:
        if self.enabled:
            print(file=self.file, flush=True)


# --------------------------------------------------------------------------- panel strip
class _PanelStrip:
    """The strip of Fig. 5 panels: axes drawn once (matplotlib Agg), curves per frame (PIL)."""

    def __init__(self, history: dict, width: int, height: int, t_start: float, t_end: float,
                 events: list[Event], wheel_groups=((), ())):
        """``wheel_groups``: (names of the main wheels, names of the others), whose lowest
        heights the wheel-height panel draws."""
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.width, self.height = width, height
        t = np.asarray(history["time"], dtype=float)
        dpi = 100.0
        fig = Figure(figsize=(width / dpi, height / dpi), dpi=dpi, facecolor=(0.12, 0.12, 0.13))
        FigureCanvasAgg(fig)
        font = max(5.0, height / 16.0)
        fig.subplots_adjust(left=0.045, right=0.99, bottom=0.27, top=0.84, wspace=0.32)
        window = (t >= t_start) & (t <= t_end)
        curves = []
        for k, (keys, label, unit) in enumerate(PANELS):
            ax = fig.add_subplot(1, len(PANELS), k + 1)
            ax.set_facecolor((0.18, 0.18, 0.19))
            for spine in ax.spines.values():
                spine.set_color((0.6, 0.6, 0.6))
            ax.tick_params(colors=(0.85, 0.85, 0.85), labelsize=font * 0.8, length=2, pad=1)
            ax.set_title(label, color=(0.95, 0.95, 0.95), fontsize=font, pad=2)
            ax.set_xlim(t_start, t_end if t_end > t_start else t_start + 1.0)
            values = []
            for key in keys:
                group = dict(zip(("<main>", "<other>"), wheel_groups)).get(key)
                if group is not None:   # the group's lowest wheel
                    ys = [np.asarray(history[f"wheel_height_{w}"], dtype=float) for w in group
                          if f"wheel_height_{w}" in history]
                    y = (np.minimum.reduce(ys) if ys else np.full(len(t), np.nan)) / unit
                else:
                    y = np.asarray(history.get(key, np.full(len(t), np.nan)), dtype=float) / unit
                values.append(y)
                ax.plot(t, y, color=(0.5, 0.5, 0.5), lw=0.6)
            if keys[0] == "<main>":
                for h, colour in zip(HEIGHT_MARKS_FT, HEIGHT_MARK_COLOURS):
                    ax.axhline(h, color=colour[:3], lw=0.6, ls="--")
                for k_, (name, colour) in enumerate((("main", "white"), ("tail", (0.47, 0.78, 1.0)))):
                    ax.text(0.03 + 0.22 * k_, 0.9, name, color=colour, fontsize=font * 0.8,
                            transform=ax.transAxes, va="top")
            ax.set_xlabel("time [s]", color=(0.85, 0.85, 0.85), fontsize=font * 0.75, labelpad=0)
            shown = np.concatenate([v[window] for v in values])
            shown = shown[np.isfinite(shown)]
            if len(shown):
                lo, hi = float(np.min(shown)), float(np.max(shown))
                pad = 0.08 * (hi - lo) if hi > lo else 1.0
                ax.set_ylim(lo - pad, hi + pad)
            else:
                ax.text(0.5, 0.5, "not recorded", color="w", ha="center", va="center",
                        transform=ax.transAxes, fontsize=font)
            for e in events:
                ax.axvline(e.time, color=_event_colour(e)[:3], lw=0.6, alpha=0.7)
            curves.append((ax, values))
        fig.canvas.draw()
        self.background = np.asarray(fig.canvas.buffer_rgba())[:height, :width, :3].copy()
        # the data -> pixel transforms are final after the draw
        self.series = []  # (pixel x, pixel y, time, colour) of each curve
        for ax, values in curves:
            for j, y in enumerate(values):
                ok = np.isfinite(y)
                xy = ax.transData.transform(np.column_stack([t[ok], y[ok]]))
                colour = (255, 255, 255) if j == 0 else (120, 200, 255)
                self.series.append((xy[:, 0], height - xy[:, 1], t[ok], colour))

    def draw(self, out: np.ndarray, t: float) -> None:
        """Draw the strip for time t [s] into ``out`` ((height, width, 3) uint8)."""
        from PIL import Image, ImageDraw

        out[:] = self.background
        img = Image.fromarray(out)
        draw = ImageDraw.Draw(img)
        for px, py, ts, colour in self.series:
            n = int(np.searchsorted(ts, t, side="right"))
            if n == 0:
                continue
            # at most ~2 vertices per pixel column: the curves stay cheap for long runs
            step = max(1, n // (2 * max(1, self.width // len(PANELS))))
            idx = np.arange(0, n, step)
            if idx[-1] != n - 1:
                idx = np.append(idx, n - 1)
            pts = list(zip(px[idx].tolist(), py[idx].tolist()))
            if len(pts) > 1:
                draw.line(pts, fill=colour, width=1)
            x, y = pts[-1]
            draw.ellipse((x - 2, y - 2, x + 2, y + 2), fill=colour)
        out[:] = np.asarray(img)
