"""Off-screen video of a recorded run: ``mjroll render``.

The video is made *after* the simulation, from the logged ``history["qpos"]`` (and the
run's ``summary`` for the events): each frame sets the MuJoCo positions on a scratch
``MjData`` of the renderer's own model, runs the position stage of the forward dynamics
and renders off-screen. Frames are streamed into :class:`mediapy.VideoWriter` one at a
time (a whole 80-s video held in memory would take ~1.7 GB at 360p). Rendering never
touches the simulation: it costs nothing while the takeoff is flown.

The renderer's model
--------------------
The renderer loads the vehicle's *full* scene file (``vehicle.spec.scene``) itself instead of
copying ``vehicle.model``: the simulation may run on a model stripped of everything that is
drawn only (contype 0, conaffinity 0: the airframe shape, the gear as built, the runway
markings), which has the same joints, so the same ``qpos``.

Graphics backend
----------------
Rendering uses EGL (Mesa llvmpipe renders on the CPU; no display needed). This module sets
``MUJOCO_GL=egl`` with :func:`os.environ.setdefault` when it is imported; MuJoCo reads the
variable once, when ``mujoco`` is first imported in the process. **The caller must therefore
not have imported mujoco with another backend** (import this module, or set ``MUJOCO_GL``,
before anything that imports mujoco). ``mjroll.cli`` imports this module while building its
parser, which covers the command line.

Cameras
-------
Scripted cameras (:data:`SCRIPTED_CAMERAS`, free ``MjvCamera`` set every frame):

``side`` (the default)
    A camera on a dolly beside the runway, :data:`SIDE_CAMERA_OFFSET` to the right of the
    aircraft's track and :data:`SIDE_CAMERA_HEIGHT` up, moving along the runway with the
    aircraft. It turns and zooms so that the frame always holds the ground below the aircraft
    (:data:`FRAME_GROUND_BELOW` under the runway) and the rotor above it
    (:data:`FRAME_ABOVE_CG` over the CG), never narrower than :data:`SIDE_MIN_FOVY`: height
    is read against the runway, the boards and the height marks, not against the sky.
``chase``
    Behind and to the right of the aircraft, following it; it tilts down as the aircraft
    climbs (:data:`CHASE_TILT`) so that the runway and the shadow stay below it.
``runway_end``
    A fixed camera :data:`RUNWAY_END_BEYOND` past the furthest point of the run, beside the
    runway, following the aircraft with a zoom that keeps the ground under it in frame.

Any other name is a camera of the model (``cockpit``, ``tower``; the MJCF's own
``chase``/``side`` cameras are reachable as ``mjcf:chase``/``mjcf:side``). An unknown name
is a :class:`ValueError` listing the allowed ones (:func:`check_camera`). A second camera
(``second_camera``) stacks its view below the main one (each gets half the height).

What is drawn besides the aircraft
----------------------------------
* **Shadow**: MuJoCo's shadow map of the scene's directional ``sun``. A directional light's
  map covers only ``+/- stat.extent * vis.map.shadowclip`` (20 m) around the light's axis,
  so the light is moved every frame to :data:`SUN_DISTANCE` up its own rays from the CG
  (a ray through the aircraft also hits its shadow: both stay in the map). Only the
  aircraft casts a shadow: not the rotor disc (a translucent drawing of the blur; the
  blades do), not the ground nor the boards (see :data:`SHADOW_CLIP`). Map size
  :data:`SHADOW_SIZE`. It costs about as much as the rest of the frame together (MuJoCo
  draws the scene again for the shadowed light): ``benchmarks/render_cost.py``;
  ``shadows=False`` (``--no-shadows``) leaves it out.
* **Distance boards** every 500 ft (geometry of the scene, ``tools/make_runway_scene.py``)
  with their numbers as *text at the boards' projected positions*: legible at any
  resolution (a board's face is 10-30 pixels at 360p, too few for digits drawn in the
  scene) and free; the text is not hidden behind the aircraft.
* **Height marks**: lines at 15 ft (the FAR 29.59 floor) and 35 ft (the continued-takeoff
  end height) above the runway in a vertical plane :data:`HEIGHT_MARK_OFFSET` beyond the
  aircraft's track (in the side view they stand just behind the aircraft, so its wheels are
  read against them without parallax), :data:`HEIGHT_MARK_HALF_LENGTH` ahead of and behind
  the aircraft, labelled at an end of their visible part.
* **Trail**: the path of the main-gear tyres' lowest point (midway between the two main
  wheels), drawn up to the current time as line geoms added to the ``MjvScene`` (not MJCF
  geoms), coloured by phase: white with all engines, orange after an engine failure, red in
  a reject (:data:`TRAIL_COLOURS`).
* **Events** (:func:`run_events`, from the run's summary): liftoff, CDP, engine failure,
  lowest point, touchdown, end point and stop each get, once they have happened, a pole
  from the runway up to the lowest wheel's bottom at that moment, a ball there and a label,
  and a line in the event list at the top right (distance from the start [ft], and the
  lowest wheel's height [ft] for the airborne ones).
* **Overlay** (top left): time, phase, distance from the start [ft], lowest wheel height
  [ft], true airspeed [kt], engine torque [%] and rotor speed [%], interpolated to the frame
  time ("--" where the run has no such channel, e.g. no rotor model when parked). Drawn
  with Pillow (a mediapy dependency). The side and runway-end cameras keep the aircraft
  out of the top :data:`FRAME_TOP_RESERVE` of the view, where the text is.
* **Panels** (optional, ``panels=True``): a strip of four of the paper's Fig. 5 time
  histories (wheel heights, airspeed, torque, rotor speed) along the bottom, drawn up to the
  frame time over the whole run in grey. The axes are drawn once with matplotlib; each frame
  only draws the curves' pixels.

The gear is drawn as built (``assets/apache.xml``: trailing arms, strut cylinders and rods,
axles, wheels, the tail-wheel pylon); the strut tendons of the physics are not drawn.

Rotors
------
The jointless visual bodies ``main_rotor`` and ``tail_rotor`` are turned about their shaft
axes (their body z axes) by rewriting ``model.body_quat`` every frame. The real rates (289
rpm main, ~1400 rpm tail) would alias to nonsense at 30 fps, so a *stroboscopic visual rate*
is used, a fixed advance per video frame: :data:`MAIN_ROTOR_REV_PER_FRAME` = 0.35 rev
(126 deg; with 4 blades this is seen as the blades stepping 36 deg forward per frame) and
:data:`TAIL_ROTOR_REV_PER_FRAME` = 0.30 rev (108 deg, seen as 18 deg per frame). The visual
rate does not depend on ``speedup`` nor on the simulated rotor speed.

Speed
-----
Multi-sampling and reflections are off (``model.vis.quality.offsamples = 0``,
``mjRND_REFLECTION`` cleared). ``benchmarks/render_cost.py`` prints the cost per frame
of each part (shadows, marks, panels, encoding) on this machine; the figures are in its
docstring.

Output files
------------
``mjroll render`` checks ``--out`` (``.mp4``) and ``--still`` (``.png``) before the
simulation starts; the default video is ``videos/<slug of the scenario name>.mp4``
(:func:`mjroll.outputs.safe_name`). ffmpeg writes a temporary file in the destination folder,
which is renamed into place only when ffmpeg finished without error
(:func:`mjroll.outputs.atomic_path`). When ffmpeg fails the command prints one line
``mjroll: error: FILE: ffmpeg failed: <ffmpeg's last message>`` (status 2) and no file is
left; on Ctrl-C the partial video is removed and the status is 130. ``--hold S`` repeats the
last frame for S seconds of video (default 1 s), so that the end of a run (the stop of a
reject) is seen.

The example video and stills
----------------------------
``videos/paper_fig5_cto.mp4`` is the whole 45-kt continued takeoff (paper Fig. 5) as a 4x
time-lapse from the side camera with the panel strip (640x480: a 640x336 view over a
144-pixel strip); ``docs/figures/render_fig5_{liftoff,cdp_engine_failure,lowest}.png`` are
stills at its events and ``videos/paper_fig5_still.png`` the one at the engine failure. They
are remade by (``--event-stills`` also writes ``render_fig5_end.png``, not kept)::

    mjroll render paper_fig5 --out videos/paper_fig5_cto.mp4 --speedup 4 --panels \\
        --height 480 --still videos/paper_fig5_still.png --event-stills docs/figures/render_fig5
"""

from __future__ import annotations

import math
import os
import shutil
import sys
import time as _time
from dataclasses import dataclass
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")  # before mujoco is imported (see module docstring)

import numpy as np  # noqa: E402

MAIN_ROTOR_REV_PER_FRAME = 0.35
"""[rev/frame] stroboscopic visual advance of the main rotor (not the physical 289 rpm)."""

TAIL_ROTOR_REV_PER_FRAME = 0.30
"""[rev/frame] stroboscopic visual advance of the tail rotor (different from the main's)."""

SCRIPTED_CAMERAS = ("side", "chase", "runway_end")
"""Cameras scripted by the renderer (see the module docstring); ``side`` is the default."""
DEFAULT_CAMERA = "side"

SIDE_CAMERA_OFFSET = 50.0
"""[m] lateral distance of the side camera from the aircraft's mean track (on its right)."""
SIDE_CAMERA_HEIGHT = 12.0
"""[m] height of the side camera: its sight line to the wheels passes over the near boards."""
SIDE_MIN_FOVY = 30.0
"""[deg] narrowest vertical field of view of the side camera (on the ground roll) in a 16:9
view; a wider strip (a stacked view) narrows it to keep the same horizontal coverage."""
FRAME_GROUND_BELOW = 1.5
"""[m] how far below the runway surface, at the aircraft, the side and runway-end views
reach at least (the ground is always in frame)."""
FRAME_ABOVE_CG = 5.0
"""[m] how far above the CG the views reach at least (rotor hub 2.07 m up, blades, margin)."""
FRAME_MARGIN = 1.15
"""[-] zoom-out factor on the angle between those two limits."""
FRAME_TOP_RESERVE = 0.2
"""[-] share of the view's height, at the top, kept clear of the aircraft for the text."""

CHASE_DISTANCE = 24.0
"""[m] chase camera distance from its target (1 m above the CG)."""
CHASE_AZIMUTH = 25.0
"""[deg] chase camera azimuth (0 looks down the runway, 90 along +y: behind and right)."""
CHASE_ELEVATION = -10.0
"""[deg] chase camera elevation on the ground."""
CHASE_TILT = 0.7
"""[-] extra downward tilt of the chase camera, as a fraction of the angle under which it
sees the aircraft's height above its parked height (keeps the runway in frame in the climb)."""

RUNWAY_END_BEYOND = 120.0
"""[m] the runway-end camera stands this far past the furthest point of the run."""
RUNWAY_END_OFFSET = 60.0
"""[m] ... this far right of the track (outside the boards, so none stands close in front of
it; the offset shows the path's profile in three-quarter view) ..."""
RUNWAY_END_HEIGHT = 6.0
"""[m] ... and this high."""
RUNWAY_END_MIN_HALF_SPAN = 15.0
"""[m] smallest half-height of its view at the aircraft (the zoom's limit)."""
RUNWAY_END_MAX_FOVY = 45.0
"""[deg] widest vertical field of view of the runway-end camera."""

STACKED_DISTANCE_SCALE = 0.7
"""Distance factor of the chase camera when two views are stacked (half-height strips: the
vertical field of view is fixed, so a half-height view would halve the aircraft)."""
LOOKAT_OFFSET = np.array([0.0, 0.0, 1.0])
"""[m] world offset of the chase and runway-end cameras' target from the CG."""

SHADOW_SIZE = 1024
"""[pixels] side of the shadow map: 40 m / 1022 = 4 cm per texel, finer than a pixel of the
640x360 side view at the aircraft (~7 cm)."""
SHADOW_CLIP = 1.0
"""[-] ``vis.map.shadowclip``: the map covers +/- ``stat.extent`` (20 m) x this around the
light's axis, which goes through the CG: the whole aircraft, and so its whole shadow (a ray
through the aircraft hits its shadow). Only the aircraft casts shadows (the ground and the
boards do not: with the ground in the map, the runway came out speckled with false shadow
near the edge of the map, 20 m from the aircraft; with it out, the map is empty elsewhere)."""
SUN_DISTANCE = 150.0
"""[m] the moving sun is placed this far up its rays from the CG (any distance inside the
camera's clipping range works: the light is directional)."""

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
    (("wheel_height_left", "wheel_height_tail"), "wheel height [ft]", 0.3048),
    (("tas",), "airspeed [kt]", 1852.0 / 3600.0),
    (("torque",), "torque [%]", 0.01),
    (("rotor_speed",), "rotor speed [%]", 0.01),
)
"""The panel strip (``panels=True``): four of the paper's Fig. 5 histories against time."""
PANEL_FRACTION = 0.3
"""[-] share of the frame height the panel strip takes."""

DEFAULT_SCENARIO = "paper_fig5"
VIDEO_SUFFIXES = (".mp4",)
"""Extensions ``mjroll render --out`` accepts (an H.264 MP4)."""
STILL_SUFFIXES = (".png",)
"""Extensions ``mjroll render --still`` accepts."""
DEFAULT_HOLD = 1.0
"""[s] how long ``mjroll render`` holds the last frame."""
_FT = 0.3048
_KT = 1852.0 / 3600.0
_WHEELS = ("left", "right", "tail")


# --------------------------------------------------------------------------- helpers
def _ensure_ffmpeg() -> None:
    """Point mediapy at imageio-ffmpeg's static binary if there is no ffmpeg on PATH."""
    import mediapy

    if shutil.which("ffmpeg") is None:
        import imageio_ffmpeg

        mediapy.set_ffmpeg(imageio_ffmpeg.get_ffmpeg_exe())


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


def _quat_mul(a, b) -> np.ndarray:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ])


def camera_names(model) -> list[str]:
    """Every camera name :func:`check_camera` accepts for ``model``, scripted ones first."""
    names = [model.camera(i).name for i in range(model.ncam)]
    return (list(SCRIPTED_CAMERAS) + [n for n in names if n not in SCRIPTED_CAMERAS]
            + [f"mjcf:{n}" for n in names if n in SCRIPTED_CAMERAS])


def check_camera(model, name: str) -> str | None:
    """Validate a camera name for ``model``.

    Returns
    -------
    str or None
        None for a scripted camera (:data:`SCRIPTED_CAMERAS`), else the model camera's name.

    Raises
    ------
    ValueError
        Unknown name (the message lists the allowed ones).
    """
    if name in SCRIPTED_CAMERAS:
        return None
    model_name = name[5:] if name.startswith("mjcf:") else name
    names = [model.camera(i).name for i in range(model.ncam)]
    if model_name not in names or (model_name in SCRIPTED_CAMERAS and not name.startswith("mjcf:")):
        raise ValueError(f"camera {name!r}: unknown; one of {', '.join(camera_names(model))}")
    return model_name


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


def project(glcam, width: int, height: int, points) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pixel coordinates of world points in a rendered view.

    Parameters
    ----------
    glcam : mujoco.MjvGLCamera
        The view's camera after ``update_scene`` (``renderer.scene.camera[0]``).
    width, height : int
        The view's size [pixels].
    points : array_like
        (n, 3) world points [m].

    Returns
    -------
    px, py, depth : ndarray
        Column and row [pixels, from the top left corner, continuous: pixel k spans k to
        k + 1] and the distance in front of the camera along its axis [m] (<= 0: behind).
    """
    p = np.atleast_2d(np.asarray(points, dtype=float))
    pos = np.asarray(glcam.pos, dtype=float)
    fwd = np.asarray(glcam.forward, dtype=float)
    up = np.asarray(glcam.up, dtype=float)
    right = np.cross(fwd, up)
    d = p - pos
    depth = d @ fwd
    with np.errstate(divide="ignore", invalid="ignore"):
        u = (d @ right) / depth * glcam.frustum_near
        v = (d @ up) / depth * glcam.frustum_near
    top, bottom = float(glcam.frustum_top), float(glcam.frustum_bottom)
    # MuJoCo's renderer matches the frustum's width to the viewport's aspect ratio.
    half_w = (0.5 * float(glcam.frustum_width) if glcam.frustum_width > 0
              else 0.5 * (top - bottom) * width / height)
    left = float(glcam.frustum_center) - half_w
    px = (u - left) / (2.0 * half_w) * width
    py = (top - v) / (top - bottom) * height
    return px, py, depth


def _clip_segment(x0, y0, x1, y1, width, height):
    """Liang-Barsky clip of a 2-D segment to [0, width] x [0, height]; None if outside."""
    t0, t1 = 0.0, 1.0
    dx, dy = x1 - x0, y1 - y0
    for p, q in ((-dx, x0), (dx, width - x0), (-dy, y0), (dy, height - y0)):
        if p == 0:
            if q < 0:
                return None
            continue
        r = q / p
        if p < 0:
            t0 = max(t0, r)
        else:
            t1 = min(t1, r)
        if t0 > t1:
            return None
    return x0 + t0 * dx, y0 + t0 * dy, x0 + t1 * dx, y0 + t1 * dy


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
                 events: list[Event]):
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
                y = np.asarray(history.get(key, np.full(len(t), np.nan)), dtype=float) / unit
                if key == "wheel_height_left" and "wheel_height_right" in history:  # main gear
                    y = np.minimum(y, np.asarray(history["wheel_height_right"], float) / unit)
                values.append(y)
                ax.plot(t, y, color=(0.5, 0.5, 0.5), lw=0.6)
            if keys[0].startswith("wheel_height"):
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


# --------------------------------------------------------------------------- renderer
class HistoryRenderer:
    """Renders single frames of a recorded history (the engine behind :func:`render_history`).

    Parameters
    ----------
    history : dict
        A :class:`mjroll.sim.RunResult` history: ``time`` (n,) [s] and ``qpos`` (n, nq) are
        required; ``phase``, ``x`` [m], ``tas`` [m/s], ``wheel_height_left/right/tail`` [m],
        ``torque`` [fraction] and ``rotor_speed`` [fraction] feed the overlay when present.
    summary : dict, optional
        The run's summary (SI), for the event markers (:func:`run_events`); None: no events.
    width, height : int
        Frame size [pixels], both even (H.264 with 4:2:0 chroma).
    camera : str
        A scripted camera (:data:`SCRIPTED_CAMERAS`: ``side``, ``chase``, ``runway_end``) or
        the name of a model camera (``cockpit``, ``tower``, ``mjcf:chase``, ...).
    second_camera : str, optional
        Stack this camera's view below the main view (each view gets half the height).
    side_view : bool
        Shorthand for ``second_camera="side"`` (``"chase"`` when ``camera`` is ``side``).
    overlay : bool
        Burn the text (telemetry, event list, board and mark labels) into the frame.
    marks : bool
        Draw the trail, the height marks and the event markers.
    shadows : bool
        Draw the aircraft's shadow (the scene's sun, see the module docstring).
    panels : bool
        Add the strip of Fig. 5 panels at the bottom (:data:`PANEL_FRACTION` of the height).
    t_start, t_end : float, optional
        The time window the panels' axes span [s] (default the whole history).
    vehicle : mjroll.vehicle.Vehicle, optional
        The vehicle the history was recorded with: its scene file is loaded (the full model,
        every drawn geom); default the default vehicle's scene.
    scene : path, optional
        Scene file to draw instead of the vehicle's (same joints as the recording).
    rotor_spin : bool
        Turn the rotors at the stroboscopic visual rate.
    show_aircraft : bool
        Draw the aircraft (False: runway only; used by the tests as a reference image).
    """

    def __init__(self, history: dict, *, summary: dict | None = None, width: int = 640,
                 height: int = 360, camera: str = DEFAULT_CAMERA, second_camera: str | None = None,
                 side_view: bool = False, overlay: bool = True, marks: bool = True,
                 shadows: bool = True, panels: bool = False, t_start=None, t_end=None,
                 vehicle=None, scene=None, rotor_spin: bool = True, show_aircraft: bool = True):
        import mujoco

        self._mj = mujoco
        width, height = int(width), int(height)
        if width < 16 or height < 16 or width % 2 or height % 2:
            raise ValueError(f"frame size {width}x{height}: width and height must be even and >= 16")
        self.width, self.height = width, height
        self.time = np.asarray(history["time"], dtype=float)
        self.qpos = np.asarray(history["qpos"], dtype=float)
        n = len(self.time)
        if n == 0 or self.qpos.ndim != 2 or len(self.qpos) != n:
            raise ValueError("history needs equal-length 'time' (n,) and 'qpos' (n, nq), n >= 1")
        if n > 1 and np.any(np.diff(self.time) <= 0):
            raise ValueError("history 'time' must be strictly increasing")
        self.history = history
        self.overlay = overlay
        self.marks = marks
        self.shadows = shadows
        self.rotor_spin = rotor_spin
        self._channels = {}

        if scene is None:
            if vehicle is not None:
                scene = vehicle.spec.scene
            else:
                from mjroll.vehicles import DEFAULT_VEHICLE, vehicle_spec

                scene = vehicle_spec(DEFAULT_VEHICLE).scene
        self.model = mujoco.MjModel.from_xml_path(os.fspath(scene))
        m = self.model
        if self.qpos.shape[1] != m.nq:
            raise ValueError(f"history qpos has {self.qpos.shape[1]} columns, the model nq = {m.nq}")
        self.data = mujoco.MjData(m)
        self._fuselage = m.body("fuselage").id
        root = m.joint("root")
        if m.jnt_type[root.id] != mujoco.mjtJoint.mjJNT_FREE:
            raise ValueError("joint 'root' must be the fuselage free joint")
        self._pos_adr = int(m.jnt_qposadr[root.id])
        self._quat_adr = self._pos_adr + 3
        self._rotors = []
        for name, rate in (("main_rotor", MAIN_ROTOR_REV_PER_FRAME), ("tail_rotor", TAIL_ROTOR_REV_PER_FRAME)):
            bid = m.body(name).id
            self._rotors.append((bid, m.body_quat[bid].copy(), rate))
        # Geoms that cast no shadow: the rotor discs (a drawing of the blur, not a solid) and
        # the world's (runway, boards): the ground needs none, and leaving it out of the map
        # keeps the map empty but for the aircraft (no false self-shadow on the ground).
        self._no_shadow_geoms = frozenset(
            i for i in range(m.ngeom)
            if m.geom_bodyid[i] == 0 or m.geom(i).name.startswith(("vis_main_disc", "vis_tail_disc")))

        # Fast settings: no multi-sampling (before the GL context exists), buffer big enough.
        m.vis.quality.offsamples = 0
        m.vis.quality.shadowsize = SHADOW_SIZE if shadows else 0
        m.vis.map.shadowclip = SHADOW_CLIP
        m.vis.global_.offwidth = max(int(m.vis.global_.offwidth), width)
        m.vis.global_.offheight = max(int(m.vis.global_.offheight), height)
        self._fovy0 = float(m.vis.global_.fovy)
        self._znear0 = float(m.vis.map.znear)
        self._sun = [i for i in range(m.nlight) if m.light_castshadow[i]] if shadows else []
        if not shadows:
            m.light_castshadow[:] = 0

        self.option = mujoco.MjvOption()
        self.option.tendongroup[:] = 0  # the struts are drawn as built (visual geoms)
        if not show_aircraft:
            self.option.geomgroup[1] = 0   # the aircraft's visual geoms (class "visual")

        # Recorded path: CG and tyre bottoms at every sample (kinematics once, here).
        self._precompute_paths()
        self.events = run_events(history, summary)
        self._event_points = [self._event_point(e) for e in self.events]
        self._trail = self._build_trail() if marks else []
        self._boards = self._board_labels()
        x_all = self.qpos[:, self._pos_adr]
        self._track_y = float(np.mean(self.qpos[:, self._pos_adr + 1]))
        self._x_range = (float(np.min(x_all)), float(np.max(x_all)))

        if second_camera is None and side_view:
            second_camera = "chase" if camera == "side" else "side"
        self.views = [camera] + ([second_camera] if second_camera else [])
        for name in self.views:
            check_camera(m, name)
        strip_h = 0
        if panels:
            strip_h = max(16, int(round(PANEL_FRACTION * height / 2)) * 2)
        view_total = height - strip_h
        if len(self.views) == 1:
            heights = [view_total]
        else:
            heights = [view_total // 2 // 2 * 2, view_total - view_total // 2 // 2 * 2]
        self._cameras = [self._make_camera(name) for name in self.views]
        self._stacked = len(self.views) > 1
        self._renderers = {}
        try:
            for h in heights:
                if h not in self._renderers:
                    self._renderers[h] = mujoco.Renderer(m, h, width)
        except Exception as err:
            self.close()
            raise RuntimeError(
                f"cannot create an off-screen renderer ({type(err).__name__}: {err}); set "
                f"MUJOCO_GL=egl (current: {os.environ.get('MUJOCO_GL')!r}) before mujoco is "
                f"first imported, and make sure EGL (Mesa) is installed"
            ) from err
        for r in self._renderers.values():
            r.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = int(bool(shadows))
            r.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
        self._rows = []
        y = 0
        for h in heights:
            self._rows.append((y, h))
            y += h
        self._panels = None
        if panels:
            ts = self.time[0] if t_start is None else max(float(t_start), self.time[0])
            te = self.time[-1] if t_end is None else min(float(t_end), self.time[-1])
            self._panels = (y, strip_h, _PanelStrip(history, width, strip_h, ts, te, self.events))
        self._fonts = {}
        self._probe = None
        self._reserved_rows = 0  # rows under the telemetry box (set when it is drawn)
        self.last_labels: list[tuple[str, float, float]] = []
        """(text, x, y) of the scene labels drawn in the last frame (for tests)."""

    # ------------------------------------------------------------------ set-up helpers
    def _make_camera(self, name: str):
        mujoco = self._mj
        model_name = check_camera(self.model, name)
        if model_name is not None:
            return model_name
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        return cam

    def _precompute_paths(self) -> None:
        mujoco = self._mj
        m, d = self.model, self.data
        sites = [m.site(f"wheel_{w}").id for w in _WHEELS]
        radius = np.array([m.geom_size[m.geom(f"tire_{w}").id][0] for w in _WHEELS])
        n = len(self.time)
        bottoms = np.empty((n, 3, 3))
        for k in range(n):
            d.qpos[:] = self.qpos[k]
            mujoco.mj_kinematics(m, d)
            bottoms[k] = d.site_xpos[sites]
        bottoms[:, :, 2] -= radius
        self._bottoms = bottoms  # (n, wheel, xyz) [m]: lowest point of each undeformed tyre
        self._gear = 0.5 * (bottoms[:, 0] + bottoms[:, 1])  # main-gear point

    def _interp(self, values: np.ndarray, t: float) -> np.ndarray:
        i, w = self._index(t)
        if len(self.time) == 1 or w == 0.0:
            return values[i].copy()
        return (1.0 - w) * values[i] + w * values[i + 1]

    def _event_point(self, event: Event) -> tuple[np.ndarray, float, float]:
        """World point [m] of the event's marker (the lowest tyre's bottom), the lowest wheel
        height [m] and the distance from the start [m] at the event."""
        bottoms = self._interp(self._bottoms, event.time)
        heights = [self.channel_at(f"wheel_height_{w}", event.time) for w in _WHEELS]
        if all(math.isfinite(h) for h in heights):
            lowest = int(np.argmin(heights))
            h_min = float(heights[lowest])
        else:
            lowest = int(np.argmin(bottoms[:, 2]))
            h_min = float(bottoms[lowest, 2])
        x = self.channel_at("x", event.time)
        if not math.isfinite(x):
            x = float(self._interp(self.qpos[:, self._pos_adr], event.time))
        distance = x - float(np.asarray(self.history.get("x", [x]), dtype=float)[0])
        point = bottoms[lowest].copy()
        point[2] = max(point[2], TRAIL_LIFT)
        return point, h_min, distance

    def _build_trail(self) -> list[tuple[np.ndarray, np.ndarray, tuple]]:
        """Polylines (times, points, colour) of the main-gear path, split where the colour
        changes and simplified to :data:`TRAIL_TOLERANCE`."""
        pts = self._gear.copy()
        pts[:, 2] = np.maximum(pts[:, 2], TRAIL_LIFT)
        phase = self.history.get("phase")
        n = len(self.time)
        if phase is None or len(phase) != n:
            colours = [_WHITE] * n
        else:
            colours = [TRAIL_COLOURS.get(str(p), _WHITE) for p in phase]
        out = []
        start = 0
        for k in range(1, n + 1):
            if k == n or colours[k] != colours[start]:
                end = min(k, n - 1)  # include the first sample of the next run: no gaps
                seg = slice(start, end + 1)
                keep = _simplify(pts[seg], TRAIL_TOLERANCE) + start
                out.append((self.time[keep], pts[keep], colours[start]))
                start = k
        return out

    def _board_labels(self) -> list[tuple[str, np.ndarray]]:
        """(label, (2, 3) label points [m] on both runway sides) of the distance boards."""
        m = self.model
        out = []
        try:
            xs = m.numeric("distance_board_x").data
            fts = m.numeric("distance_board_ft").data
        except KeyError:
            return out
        for x, ft in zip(xs, fts):
            feet = int(round(ft))
            tops = []
            for side in ("l", "r"):
                try:
                    g = m.geom(f"dist_{side}_{feet}ft").id
                except KeyError:
                    continue
                top = m.geom_pos[g].copy()
                top[2] += m.geom_size[g][2] + 0.6
                tops.append(top)
            if tops:
                out.append((f"{feet} ft", np.array(tops)))
        return out

    # ------------------------------------------------------------------ state
    def _index(self, t: float) -> tuple[int, float]:
        """Sample i and weight w with t = (1 - w) time[i] + w time[i + 1]."""
        n = len(self.time)
        if n == 1:
            return 0, 0.0
        i = int(np.searchsorted(self.time, t, side="right")) - 1
        i = min(max(i, 0), n - 2)
        w = (t - self.time[i]) / (self.time[i + 1] - self.time[i])
        return i, min(max(w, 0.0), 1.0)

    def qpos_at(self, t: float) -> np.ndarray:
        """MuJoCo positions at time t [s]: linear between samples, free-joint quaternion
        renormalised (and kept in the hemisphere of the earlier sample)."""
        i, w = self._index(t)
        if len(self.time) == 1 or w == 0.0:
            q = self.qpos[i].copy()
        else:
            a, b = self.qpos[i], self.qpos[i + 1].copy()
            s = slice(self._quat_adr, self._quat_adr + 4)
            if np.dot(a[s], b[s]) < 0:
                b[s] = -b[s]
            q = (1.0 - w) * a + w * b
        s = slice(self._quat_adr, self._quat_adr + 4)
        norm = np.linalg.norm(q[s])
        q[s] = q[s] / norm if norm > 0 else (1.0, 0.0, 0.0, 0.0)
        return q

    def channel_at(self, name: str, t: float) -> float:
        """A scalar history channel at time t (linear between samples); NaN if absent."""
        values = self._channels.get(name)
        if values is None:
            raw = self.history.get(name)
            if raw is None or len(raw) != len(self.time):
                return float("nan")
            values = self._channels[name] = np.asarray(raw, dtype=float)
        i, w = self._index(t)
        if len(values) == 1 or w == 0.0:
            return float(values[i])
        return float((1.0 - w) * values[i] + w * values[i + 1])

    def phase_at(self, t: float) -> str:
        """The phase of the last sample at or before t ('' if the history has none)."""
        phase = self.history.get("phase")
        if phase is None or len(phase) == 0:
            return ""
        i, w = self._index(t)
        if w >= 1.0:
            i += 1
        return str(phase[i])

    def set_rotors(self, frame_index: int) -> None:
        """Turn the rotor bodies to their visual angle for video frame ``frame_index``."""
        for bid, base, rate in self._rotors:
            angle = 2.0 * math.pi * rate * frame_index if self.rotor_spin else 0.0
            turn = np.array([math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)])
            self.model.body_quat[bid] = _quat_mul(base, turn)  # about the body's own z (shaft)

    # ------------------------------------------------------------------ cameras
    def _aim(self, cam, pos, target, fovy: float, znear: float | None = None) -> None:
        """Point the free camera ``cam`` from ``pos`` at ``target`` [m] with vertical field
        of view ``fovy`` [deg] (the model's free-camera fovy is set for this view)."""
        d = np.asarray(target, float) - np.asarray(pos, float)
        dist = float(np.linalg.norm(d))
        cam.lookat[:] = target
        cam.distance = dist
        cam.azimuth = math.degrees(math.atan2(d[1], d[0]))
        cam.elevation = math.degrees(math.atan2(d[2], math.hypot(d[0], d[1])))
        self.model.vis.global_.fovy = fovy
        extent = float(self.model.stat.extent)
        self.model.vis.map.znear = (znear / extent) if znear else self._znear0

    @staticmethod
    def _frame_vertically(cam_pos, cg, horizontal: float, min_fovy: float,
                          max_fovy: float = 90.0) -> tuple[float, float]:
        """(elevation [rad], fovy [deg]) for a camera at ``cam_pos``, ``horizontal`` [m] from
        the aircraft, whose view holds the ground under the aircraft and the rotor over it
        below the top :data:`FRAME_TOP_RESERVE` of the view (where the text is), centred on
        the aircraft in that band when the field of view leaves room."""
        zc = cam_pos[2]
        a_lo = math.atan2(-FRAME_GROUND_BELOW - zc, horizontal)
        a_hi = math.atan2(cg[2] + FRAME_ABOVE_CG - zc, horizontal)
        a_cg = math.atan2(cg[2] + 0.5 - zc, horizontal)
        span = a_hi - a_lo
        keep = 1.0 - FRAME_TOP_RESERVE
        fov = min(max(math.radians(min_fovy), span * FRAME_MARGIN / keep), math.radians(max_fovy))
        # the band [el - fov/2, el + fov/2 - reserve] must hold [a_lo, a_hi]
        lowest = a_hi - 0.5 * fov + FRAME_TOP_RESERVE * fov
        highest = a_lo + 0.5 * fov
        if lowest <= highest:
            el = min(max(a_cg + 0.5 * FRAME_TOP_RESERVE * fov, lowest), highest)
        else:  # the widest view is too narrow for both: keep the ground
            el = highest
        return el, math.degrees(fov)

    def _min_fovy(self, fovy_16_9: float, view_height: int) -> float:
        """[deg] the vertical field of view that covers, in a view ``view_height`` pixels
        high, the width that ``fovy_16_9`` covers in a 16:9 view."""
        aspect = self.width / view_height
        half = math.tan(math.radians(0.5 * fovy_16_9)) * (16.0 / 9.0) / aspect
        return math.degrees(2.0 * math.atan(half))

    def _set_camera(self, cam, name: str, cg: np.ndarray, h: int) -> None:
        if name == "side":
            pos = np.array([cg[0], self._track_y - SIDE_CAMERA_OFFSET, SIDE_CAMERA_HEIGHT])
            horizontal = cg[1] - pos[1]
            el, fovy = self._frame_vertically(pos, cg, horizontal, self._min_fovy(SIDE_MIN_FOVY, h))
            target = pos + np.array([0.0, horizontal, horizontal * math.tan(el)])
            self._aim(cam, pos, target, fovy)
        elif name == "chase":
            target = cg + LOOKAT_OFFSET
            dist = CHASE_DISTANCE * (STACKED_DISTANCE_SCALE if self._stacked else 1.0)
            rise = max(0.0, cg[2] - self.qpos[0, self._pos_adr + 2])
            el = math.radians(CHASE_ELEVATION) - CHASE_TILT * math.atan2(rise, dist)
            az = math.radians(CHASE_AZIMUTH)
            fwd = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
            self._aim(cam, target - dist * fwd, target, self._fovy0)
        elif name == "runway_end":
            pos = np.array([self._x_range[1] + RUNWAY_END_BEYOND,
                            self._track_y - RUNWAY_END_OFFSET, RUNWAY_END_HEIGHT])
            horizontal = max(1.0, math.hypot(cg[0] - pos[0], cg[1] - pos[1]))
            min_fovy = math.degrees(2.0 * math.atan2(RUNWAY_END_MIN_HALF_SPAN, horizontal))
            el, fovy = self._frame_vertically(pos, cg, horizontal, min(min_fovy, RUNWAY_END_MAX_FOVY),
                                              RUNWAY_END_MAX_FOVY)
            flat = np.array([cg[0] - pos[0], cg[1] - pos[1], 0.0]) / horizontal
            target = pos + horizontal * flat + np.array([0.0, 0.0, horizontal * math.tan(el)])
            # nothing but runway between the camera and the aircraft: a far near plane keeps
            # the depth buffer fine enough for the asphalt's 30 mm over the grass at 1.5 km
            self._aim(cam, pos, target, fovy, znear=max(0.2, 0.1 * horizontal))
        else:  # pragma: no cover - guarded by check_camera
            raise ValueError(name)

    # ------------------------------------------------------------------ scene additions
    def _add_geom(self, scene, gtype, size, pos, rgba, mat=None) -> object | None:
        if scene.ngeom >= scene.maxgeom:
            return None
        mujoco = self._mj
        g = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(g, gtype, np.asarray(size, float), np.asarray(pos, float),
                            np.eye(3).ravel() if mat is None else mat,
                            np.asarray(rgba, np.float32))
        g.castshadow = 0
        scene.ngeom += 1
        return g

    def _add_line(self, scene, a, b, rgba, width) -> None:
        g = self._add_geom(scene, self._mj.mjtGeom.mjGEOM_LINE, (width, 0, 0), a, rgba)
        if g is not None:
            self._mj.mjv_connector(g, self._mj.mjtGeom.mjGEOM_LINE, width, np.asarray(a, float),
                                   np.asarray(b, float))

    def _height_marks(self, cg: np.ndarray, view: str) -> list[tuple[tuple, tuple, tuple]]:
        """(start, end, RGBA) of the height marks around the aircraft at ``cg`` for a view
        (behind the chase camera they would sweep across the frame: they start at the
        aircraft there)."""
        y = self._track_y + HEIGHT_MARK_OFFSET
        behind = 5.0 if view == "chase" else HEIGHT_MARK_HALF_LENGTH
        x0, x1 = cg[0] - behind, cg[0] + HEIGHT_MARK_HALF_LENGTH
        return [((x0, y, h_ft * _FT), (x1, y, h_ft * _FT), rgba)
                for h_ft, rgba in zip(HEIGHT_MARKS_FT, HEIGHT_MARK_COLOURS)]

    def _decorate(self, scene, t: float, cg: np.ndarray, view: str) -> None:
        """Move the sun over the aircraft and add the marks to the scene for time t."""
        mujoco = self._mj
        if self._sun:
            for j in range(scene.nlight):
                light = scene.lights[j]
                if not light.headlight and light.castshadow:
                    direction = np.asarray(light.dir, float)
                    light.pos[:] = cg - SUN_DISTANCE * direction / np.linalg.norm(direction)
            if self._no_shadow_geoms:
                geom_type = mujoco.mjtObj.mjOBJ_GEOM
                for j in range(scene.ngeom):
                    g = scene.geoms[j]
                    if g.objtype == geom_type and g.objid in self._no_shadow_geoms:
                        g.castshadow = 0
        if not self.marks:
            return
        for a, b, rgba in self._height_marks(cg, view):
            self._add_line(scene, a, b, rgba, HEIGHT_MARK_WIDTH)
        now = self._interp(self._gear, t)
        now[2] = max(now[2], TRAIL_LIFT)
        for times, pts, rgba in self._trail:
            if times[0] > t:
                break
            n = int(np.searchsorted(times, t, side="right"))
            for a, b in zip(pts[:n - 1], pts[1:n]):
                self._add_line(scene, a, b, rgba, TRAIL_WIDTH)
            if n < len(times):  # the last part, up to the aircraft
                self._add_line(scene, pts[n - 1], now, rgba, TRAIL_WIDTH)
        for e, (point, _, _) in zip(self.events, self._event_points):
            if e.time > t:
                break
            rgba = _event_colour(e)
            self._add_line(scene, (point[0], point[1], TRAIL_LIFT), point, rgba, 2.0)
            self._add_geom(scene, mujoco.mjtGeom.mjGEOM_SPHERE, (EVENT_BALL_RADIUS, 0, 0), point, rgba)

    # ------------------------------------------------------------------ drawing
    def overlay_lines(self, t: float) -> list[str]:
        """The telemetry text at time t (top left of the frame)."""
        def fmt(value, spec):  # "--" for a missing value, padded to the field width
            if math.isfinite(value):
                return format(value, spec)
            return "--".rjust(int(spec.split(".")[0]))

        heights = [self.channel_at(f"wheel_height_{w}", t) for w in _WHEELS]
        finite = [h for h in heights if math.isfinite(h)]
        lowest = min(finite) / _FT if finite else float("nan")
        x = self.channel_at("x", t)
        x0 = self.channel_at("x", float(self.time[0]))
        distance = (x - x0) / _FT
        tas = self.channel_at("tas", t) / _KT
        torque = self.channel_at("torque", t) * 100.0
        rotor = self.channel_at("rotor_speed", t) * 100.0
        phase = self.phase_at(t)
        return [
            f"t {t:6.2f} s   {PHASE_NAMES.get(phase, phase)}".rstrip(),
            f"distance {fmt(distance, '5.0f')} ft   wheels {fmt(lowest, '5.1f')} ft",
            f"TAS {fmt(tas, '5.1f')} kt   torque {fmt(torque, '3.0f')} %   rotor {fmt(rotor, '5.1f')} %",
        ]

    def event_lines(self, t: float) -> list[str]:
        """The event list at time t (top right): every event that has happened."""
        out = []
        for e, (_, h_min, distance) in zip(self.events, self._event_points):
            if e.time > t:
                break
            airborne = e.key.split("_")[0] not in ("liftoff", "touchdown", "stop")
            height = f", {h_min / _FT:.0f} ft up" if airborne and h_min > 0.5 * _FT else ""
            out.append(f"{e.label}: {distance / _FT:.0f} ft{height}")
        return out

    def _font(self, size: int):
        from PIL import ImageFont

        font = self._fonts.get(size)
        if font is None:
            try:
                font = ImageFont.load_default(size=size)
            except TypeError:  # Pillow < 10.1: fixed bitmap font
                font = ImageFont.load_default()
            self._fonts[size] = font
        return font

    def _box(self, frame, lines, font, pad, right: bool) -> list[tuple[float, float, str]]:
        """Darken a box for ``lines`` at the top left (or right) of ``frame``; returns the
        (x, y, line) text positions in it."""
        from PIL import Image, ImageDraw

        if self._probe is None:
            self._probe = ImageDraw.Draw(Image.new("RGB", (1, 1)))
        boxes = [self._probe.textbbox((0, 0), line, font=font) for line in lines]
        line_h = max(b[3] for b in boxes) + pad
        box_w = min(self.width, max(b[2] for b in boxes) + 2 * pad)
        box_h = min(self.height, line_h * len(lines) + pad)
        x0 = self.width - box_w if right else 0
        region = frame[:box_h, x0:x0 + box_w]
        region[:] = (region.astype(np.uint16) * 2 // 5).astype(np.uint8)  # darken to 40 %
        return [(x0 + pad, pad + k * line_h, line) for k, line in enumerate(lines)]

    def _scene_labels(self, glcam, y0: int, h: int, t: float, cg: np.ndarray,
                      view: str) -> list[tuple]:
        """(text, x, y, colour, anchor) of the labels tied to scene points, in frame pixels:
        events first, then the height marks, then the boards nearest first; a label that
        would overlap one already placed is left out."""
        w = self.width
        candidates = []  # (priority, depth, text, x, y, colour, anchor)
        if self.marks:
            for e, (point, _, _) in zip(self.events, self._event_points):
                if e.time > t:
                    break
                px, py, depth = project(glcam, w, h, [point + np.array([0.0, 0.0, 1.2])])
                if depth[0] > 1.0 and 0 <= px[0] < w and 0 <= py[0] < h:
                    candidates.append((0, depth[0], e.label, px[0], py[0],
                                       _label_colour(_event_colour(e)), "mb"))
            for a, b, rgba in self._height_marks(cg, view):
                seg = self._visible_segment(glcam, w, h, a, b)
                if seg is not None:
                    p, q = (seg[0], seg[1]), (seg[2], seg[3])
                    left, right = (p, q) if p[0] <= q[0] else (q, p)
                    x, y, anchor = left[0] + 4, left[1] - 2, "lb"
                    if y0 + y < self._reserved_rows:  # under the telemetry: the other end
                        x, y, anchor = right[0] - 4, right[1] - 2, "rb"
                    candidates.append((1, 0.0, f"{a[2] / _FT:.0f} ft", x, y,
                                       _label_colour(rgba), anchor))
        # distance boards: of the two boards of a station, the farther (seen past the aircraft)
        for text, tops in self._boards:
            px, py, depth = project(glcam, w, h, tops)
            ok = (depth > 1.0) & (px >= 0) & (px < w) & (py >= 0) & (py < h)
            if np.any(ok):
                k = int(np.argmax(np.where(ok, depth, -np.inf)))
                candidates.append((2, depth[k], text, px[k], py[k], (255, 255, 255), "mb"))
        candidates.sort(key=lambda c: (c[0], c[1]))
        font = self._font(self._label_size())
        placed, labels = [], []
        for _, _, text, x, y, colour, anchor in candidates:
            box = self._text_box((x, y), text, font, anchor)
            if any(box[0] < b[2] and b[0] < box[2] and box[1] < b[3] and b[1] < box[3]
                   for b in placed):
                continue
            placed.append(box)
            labels.append((text, x, y0 + y, colour, anchor))
        return labels

    def _text_box(self, xy, text, font, anchor):
        from PIL import Image, ImageDraw

        if self._probe is None:
            self._probe = ImageDraw.Draw(Image.new("RGB", (1, 1)))
        return self._probe.textbbox(xy, text, font=font, anchor=anchor)

    def _text_size(self) -> int:
        """[pixels] size of the overlay text: from the frame's 16:9 height, so that a taller
        frame (the panel strip) does not enlarge it."""
        return max(7, int(round(min(self.height, self.width * 9 / 16) / 27)))

    def _label_size(self) -> int:
        return max(7, int(round(min(self.height, self.width * 9 / 16) / 32)))

    def _visible_segment(self, glcam, w, h, a, b):
        """The part of the 3-D segment a-b inside the view, in pixels, or None."""
        a, b = np.asarray(a, float), np.asarray(b, float)
        fwd = np.asarray(glcam.forward, float)
        near = float(glcam.frustum_near) * 1.01
        da = (a - np.asarray(glcam.pos)) @ fwd
        db = (b - np.asarray(glcam.pos)) @ fwd
        if da < near and db < near:
            return None
        if da < near:
            a = a + (near - da) / (db - da) * (b - a)
        elif db < near:
            b = b + (near - db) / (da - db) * (a - b)
        px, py, _ = project(glcam, w, h, [a, b])
        return _clip_segment(px[0], py[0], px[1], py[1], w, h)

    def draw_overlay(self, frame: np.ndarray, t: float, cameras=(), cg=None) -> None:
        """Burn the overlay for time t into ``frame`` (in place): telemetry top left, event
        list top right, labels at their scene points (``cameras``: (glcam, row, height, view));
        ``cg``: the aircraft's position [m], where the height marks are)."""
        from PIL import Image, ImageDraw

        if cg is None:
            cg = self.data.xpos[self._fuselage].copy()
        size = self._text_size()
        font = self._font(size)
        small = self._font(self._label_size())
        pad = max(2, self.height // 90)
        telemetry = self.overlay_lines(t)
        self._reserved_rows = (max(self._text_box((0, 0), line, font, "la")[3] for line in telemetry)
                               + pad) * len(telemetry) + pad
        labels = []
        for glcam, y0, h, view in cameras:
            labels.extend(self._scene_labels(glcam, y0, h, t, cg, view))
        self.last_labels = [(text, x, y) for text, x, y, _, _ in labels]
        texts = [(x, y, line, font) for x, y, line in
                 self._box(frame, telemetry, font, pad, right=False)]
        events = self.event_lines(t)
        if events:
            texts += [(x, y, line, small) for x, y, line in
                      self._box(frame, events, small, pad, right=True)]
        img = Image.fromarray(frame)
        draw = ImageDraw.Draw(img)
        stroke = max(1, size // 8)
        for text, x, y, colour, anchor in labels:
            draw.text((x, y), text, fill=colour, font=small, anchor=anchor,
                      stroke_width=stroke, stroke_fill=(0, 0, 0))
        for x, y, line, f in texts:
            draw.text((x, y), line, fill=(255, 255, 255), font=f)
        frame[:] = np.asarray(img)

    def render(self, t: float, frame_index: int = 0, out: np.ndarray | None = None) -> np.ndarray:
        """The (height, width, 3) uint8 frame at simulated time t [s].

        ``frame_index`` sets the rotor angles (the stroboscopic advance is per frame).
        """
        mujoco = self._mj
        m, d = self.model, self.data
        d.qpos[:] = self.qpos_at(t)
        self.set_rotors(frame_index)
        mujoco.mj_fwdPosition(m, d)  # kinematics for drawing
        frame = out if out is not None else np.empty((self.height, self.width, 3), np.uint8)
        cg = d.xpos[self._fuselage].copy()
        cameras = []
        for cam, name, (y, h) in zip(self._cameras, self.views, self._rows):
            if not isinstance(cam, str):
                self._set_camera(cam, name, cg, h)
            else:
                m.vis.global_.fovy = self._fovy0
                m.vis.map.znear = self._znear0
            renderer = self._renderers[h]
            renderer.update_scene(d, camera=cam, scene_option=self.option)
            self._decorate(renderer.scene, t, cg, name)
            renderer.render(out=frame[y:y + h])
            cameras.append((_GLCamera(renderer.scene.camera[0]), y, h, name))
        if self._panels is not None:
            y, h, strip = self._panels
            strip.draw(frame[y:y + h], t)
        if self.overlay:
            self.draw_overlay(frame, t, cameras, cg)
        return frame

    def close(self) -> None:
        """Free the GL contexts."""
        for r in getattr(self, "_renderers", {}).values():
            r.close()
        self._renderers = {}

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class _GLCamera:
    """A copy of an ``MjvGLCamera`` (the scene's camera is overwritten by the next view)."""

    def __init__(self, c):
        self.pos = np.array(c.pos, dtype=float)
        self.forward = np.array(c.forward, dtype=float)
        self.up = np.array(c.up, dtype=float)
        self.frustum_near = float(c.frustum_near)
        self.frustum_top = float(c.frustum_top)
        self.frustum_bottom = float(c.frustum_bottom)
        self.frustum_center = float(c.frustum_center)
        self.frustum_width = float(c.frustum_width)


# --------------------------------------------------------------------------- public API
def _ffmpeg_message(err: BaseException, writer=None) -> str:
    """ffmpeg's own complaint, one line, after it failed to write a video."""
    proc = getattr(writer, "_proc", None)  # mediapy's ffmpeg process, when it is still there
    if proc is not None and proc.stderr is not None:
        try:
            if proc.stdin is not None and not proc.stdin.closed:
                try:
                    proc.stdin.close()
                except OSError:
                    pass
            proc.wait(timeout=10)
            text = proc.stderr.read().decode("utf-8", "replace")
        except Exception:  # noqa: BLE001 - best effort: fall back to the exception's text
            text = ""
        lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
        if lines:
            return lines[-1]
    text = str(err)
    if isinstance(err, RuntimeError) and text.startswith("Error writing") and "': " in text:
        lines = [ln.strip() for ln in text.split("': ", 1)[1].splitlines() if ln.strip()]
        return lines[-1] if lines else "ffmpeg exited with an error"
    if isinstance(err, BrokenPipeError):
        return "ffmpeg stopped reading the frames"
    return " ".join(f"{type(err).__name__}: {err}".split())


def _write_video(out_path: Path, frames, shape, fps, crf) -> None:
    """Stream ``frames`` (an iterable of frames) into ``out_path`` with ffmpeg, atomically.

    ffmpeg writes a temporary file in the same folder, which is renamed into place only
    when ffmpeg finished without error. When ffmpeg fails (one line,
    :class:`mjroll.outputs.OutputError`), a frame cannot be made, or on Ctrl-C (re-raised),
    the temporary file is removed and no video is left.
    """
    import contextlib

    import mediapy

    from mjroll import outputs

    with outputs.atomic_path(out_path) as tmp:
        writer = mediapy.VideoWriter(tmp, shape=shape, fps=fps, crf=crf)
        try:
            writer.__enter__()
        except (OSError, RuntimeError) as err:
            raise outputs.OutputError(out_path, f"cannot start ffmpeg: "
                                                f"{_ffmpeg_message(err)}") from None
        failure = None
        try:
            for frame in frames:  # an error making a frame propagates as it is
                try:
                    writer.add_image(frame)
                except (OSError, RuntimeError) as err:  # ffmpeg died: the pipe broke
                    failure = err
                    break
        except BaseException:  # Ctrl-C or a frame error: stop ffmpeg, keep the first error
            with contextlib.suppress(Exception):
                writer.close()
            raise
        if failure is None:
            try:
                writer.close()  # ffmpeg finishes the file; its exit status is checked
            except (OSError, RuntimeError) as err:
                failure = err
        if failure is not None:
            raise outputs.OutputError(out_path, "ffmpeg failed: "
                                                + _ffmpeg_message(failure, writer)) from None


_RENDERER_OPTIONS = ("summary", "camera", "second_camera", "side_view", "overlay", "marks",
                     "shadows", "panels", "vehicle", "scene", "rotor_spin")


def _render_history(history, out_path, *, width=640, height=360, fps=30, progress=True,
                    speedup=1.0, t_start=None, t_end=None, crf=23, hold=0.0, **options):
    """:func:`render_history` returning ``(path, stats)`` (frames, seconds, per-frame cost)."""
    unknown = set(options) - set(_RENDERER_OPTIONS)
    if unknown:
        raise TypeError(f"unknown option(s): {', '.join(sorted(unknown))}")
    if not hold >= 0:
        raise ValueError(f"hold ({hold}) must be >= 0 s")
    _ensure_ffmpeg()
    times = frame_times(history["time"], fps, speedup, t_start, t_end)
    n_hold = int(round(hold * fps))
    out_path = Path(out_path)
    total = len(times) + n_hold
    bar = _Progress(total, enabled=progress)
    wall0 = _time.perf_counter()
    render_s = 0.0
    with HistoryRenderer(history, width=width, height=height, t_start=t_start, t_end=t_end,
                         **options) as src:
        frame = np.empty((src.height, src.width, 3), np.uint8)

        def frames():
            nonlocal render_s
            for k in range(total):
                t = float(times[min(k, len(times) - 1)])
                r0 = _time.perf_counter()
                src.render(t, k, out=frame)
                render_s += _time.perf_counter() - r0
                yield frame
                bar.update(k + 1)

        try:
            _write_video(out_path, frames(), (src.height, src.width), fps, crf)
        finally:
            bar.close()
    wall = _time.perf_counter() - wall0
    stats = {
        "frames": total,
        "duration": total / fps,
        "wall_time": wall,
        "ms_per_frame": 1e3 * wall / total,
        "render_ms_per_frame": 1e3 * render_s / total,
        "bytes": out_path.stat().st_size,
    }
    return out_path, stats


def render_history(history: dict, out_path, *, summary: dict | None = None, width: int = 640,
                   height: int = 360, fps: float = 30, camera: str = DEFAULT_CAMERA,
                   second_camera: str | None = None, side_view: bool = False,
                   overlay: bool = True, marks: bool = True, shadows: bool = True,
                   panels: bool = False, progress: bool = True, vehicle=None, scene=None,
                   speedup: float = 1.0, t_start=None, t_end=None, crf: float = 23,
                   rotor_spin: bool = True, hold: float = 0.0) -> Path:
    """Replay a recorded history off-screen into an H.264 MP4.

    Frames are sampled from the history by time, one every ``speedup / fps`` s of simulated
    time from ``t_start`` to ``t_end`` (qpos linear between samples, free-joint quaternion
    renormalised), rendered with EGL on the CPU and streamed to :class:`mediapy.VideoWriter`
    (no frame is kept). ``MUJOCO_GL`` must not have been set to another backend before
    mujoco was first imported (see the module docstring).

    Parameters
    ----------
    history : dict
        ``RunResult.history`` (``time`` and ``qpos`` required; overlay channels optional).
    out_path : path
        Video file to write (``.mp4``); parent folders are created.
    summary : dict, optional
        ``RunResult.summary``: the events to mark (CDP, engine failure, lowest point, ...).
    width, height : int
        Frame size [pixels], even. With a second camera each view gets half the height.
    fps : float
        Video frame rate [1/s].
    camera : str
        ``"side"`` (default), ``"chase"``, ``"runway_end"`` or a model camera name
        (:class:`HistoryRenderer`).
    second_camera : str, optional
        A second view stacked below the main one.
    side_view : bool
        Shorthand for a second side view (a chase view when ``camera`` is ``side``).
    overlay : bool
        Burn the telemetry, the event list and the labels into the frame.
    marks : bool
        Draw the trail, the 15/35-ft height marks and the event markers.
    shadows : bool
        Draw the aircraft's shadow (costs render time: ``benchmarks/render_cost.py``).
    panels : bool
        Add the strip of Fig. 5 panels at the bottom.
    progress : bool
        Show a progress bar (frames done/total, ETA) on stderr.
    vehicle : mjroll.vehicle.Vehicle, optional
        The vehicle the history was recorded with (its full scene is drawn).
    scene : path, optional
        A scene file to draw instead of the vehicle's.
    speedup : float
        Time-lapse factor: simulated seconds per video second.
    t_start, t_end : float, optional
        Window of simulated time [s] (default: the whole history).
    crf : float
        x264 constant rate factor (quality; 23 is x264's default, larger is smaller).
    rotor_spin : bool
        Turn the rotors at the stroboscopic visual rate.
    hold : float
        Seconds of video [s] for which the last frame is repeated (the rotors keep turning).

    Returns
    -------
    Path
        ``out_path``.
    """
    path, _ = _render_history(history, out_path, summary=summary, width=width, height=height,
                              fps=fps, camera=camera, second_camera=second_camera,
                              side_view=side_view, overlay=overlay, marks=marks,
                              shadows=shadows, panels=panels, progress=progress,
                              vehicle=vehicle, scene=scene, speedup=speedup, t_start=t_start,
                              t_end=t_end, crf=crf, rotor_spin=rotor_spin, hold=hold)
    return path


def render_still(history: dict, out_path, t: float | None = None, *, summary: dict | None = None,
                 width: int = 640, height: int = 360, camera: str = DEFAULT_CAMERA,
                 second_camera: str | None = None, side_view: bool = False,
                 overlay: bool = True, marks: bool = True, shadows: bool = True,
                 panels: bool = False, vehicle=None, scene=None, frame_index: int = 1) -> Path:
    """Write one frame as an image (PNG) with :func:`mediapy.write_image`.

    Parameters
    ----------
    history : dict
        As for :func:`render_history`.
    out_path : path
        Image file (``.png``).
    t : float, optional
        Simulated time [s]; default the engine failure (the summary's, else the first
        ``oei`` sample) if the run has one, else the middle of the history.
    summary, width, height, camera, second_camera, side_view, overlay, marks, shadows, panels, vehicle, scene
        As for :func:`render_history`.
    frame_index : int
        Sets the rotor blade angles (stroboscopic advance per frame).

    Returns
    -------
    Path
        ``out_path``.
    """
    if t is None:
        failure = [e.time for e in run_events(history, summary) if "engine_failure" in e.key]
        t = failure[0] if failure else engine_failure_time(history)
        if t is None:
            t = 0.5 * (float(history["time"][0]) + float(history["time"][-1]))
    return render_stills(history, {out_path: t}, summary=summary, width=width, height=height,
                         camera=camera, second_camera=second_camera, side_view=side_view,
                         overlay=overlay, marks=marks, shadows=shadows, panels=panels,
                         vehicle=vehicle, scene=scene, frame_index=frame_index)[0]


def render_stills(history: dict, stills: dict, *, frame_index: int = 1, **options) -> list[Path]:
    """Write several frames of one run as PNG images (one renderer for all).

    Parameters
    ----------
    history : dict
        As for :func:`render_history`.
    stills : dict
        Image path -> simulated time [s].
    frame_index : int
        Sets the rotor blade angles.
    **options
        ``summary``, ``width``, ``height``, ``camera``, ... as for :func:`render_history`.

    Returns
    -------
    list of Path
        The paths written, in the order given.
    """
    import mediapy

    from mjroll import outputs

    written = []
    with HistoryRenderer(history, **options) as src:
        for path, t in stills.items():
            frame = src.render(float(t), frame_index)
            path = Path(path)
            with outputs.atomic_path(path) as tmp:  # the format follows the extension
                mediapy.write_image(tmp, frame)
            written.append(path)
    return written


def event_stills(history: dict, summary: dict | None, prefix) -> dict:
    """Still paths -> times for every event of a run: ``<prefix>_<event key>.png``."""
    prefix = str(prefix)
    return {Path(f"{prefix}_{e.key}.png"): e.time for e in run_events(history, summary)}


def render_scenario(scenario, out_path, **kw) -> Path:
    """Run ``scenario`` with :func:`mjroll.sim.run` and render its history.

    Parameters
    ----------
    scenario : Scenario
        A validated scenario (:func:`mjroll.config.load_scenario`).
    out_path : path
        Video file to write.
    **kw
        Passed to :func:`render_history` (``vehicle`` defaults to the scenario's vehicle,
        ``summary`` to the run's).

    Returns
    -------
    Path
        ``out_path``.
    """
    from mjroll import sim

    result = sim.run(scenario)
    kw.setdefault("vehicle", sim.build_vehicle(scenario))
    kw.setdefault("summary", result.summary)
    return render_history(result.history, out_path, **kw)


# --------------------------------------------------------------------------- CLI


