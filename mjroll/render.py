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

import os

os.environ.setdefault("MUJOCO_GL", "egl")  # before mujoco is imported (see above)

from mjroll.render_camera import (  # noqa: F401, E402 - the public names of mjroll.render
    camera_names, CHASE_AZIMUTH, CHASE_DISTANCE, CHASE_ELEVATION, CHASE_TILT, check_camera,
    DEFAULT_CAMERA, FRAME_ABOVE_CG, FRAME_GROUND_BELOW, FRAME_MARGIN, FRAME_TOP_RESERVE,
    LOOKAT_OFFSET, MAIN_ROTOR_REV_PER_FRAME, project, RUNWAY_END_BEYOND, RUNWAY_END_HEIGHT,
    RUNWAY_END_MAX_FOVY, RUNWAY_END_MIN_HALF_SPAN, RUNWAY_END_OFFSET, SCRIPTED_CAMERAS,
    SHADOW_CLIP, SHADOW_SIZE, SIDE_CAMERA_HEIGHT, SIDE_CAMERA_OFFSET, SIDE_MIN_FOVY,
    STACKED_DISTANCE_SCALE, SUN_DISTANCE, TAIL_ROTOR_REV_PER_FRAME,
)
from mjroll.render_overlay import (  # noqa: F401, E402 - the public names of mjroll.render
    _Progress, _simplify, engine_failure_time, Event, EVENT_BALL_RADIUS, EVENT_COLOURS,
    EVENT_MERGE_TIME, EVENT_SPECS, frame_times, HEIGHT_MARK_COLOURS, HEIGHT_MARK_HALF_LENGTH,
    HEIGHT_MARK_OFFSET, HEIGHT_MARK_WIDTH, HEIGHT_MARKS_FT, PANEL_FRACTION, PANELS,
    PHASE_NAMES, run_events, TRAIL_COLOURS, TRAIL_LIFT, TRAIL_TOLERANCE, TRAIL_WIDTH,
)
from mjroll.render_scene import (  # noqa: F401, E402 - the public names of mjroll.render
    HistoryRenderer,
)
from mjroll.render_writer import (  # noqa: F401, E402 - the public names of mjroll.render
    _render_history, DEFAULT_HOLD, DEFAULT_SCENARIO, event_stills, render_history,
    render_scenario, render_still, render_stills, STILL_SUFFIXES, VIDEO_SUFFIXES,
)

__all__ = [
    "MAIN_ROTOR_REV_PER_FRAME", "TAIL_ROTOR_REV_PER_FRAME", "SCRIPTED_CAMERAS",
    "DEFAULT_CAMERA", "SIDE_CAMERA_OFFSET", "SIDE_CAMERA_HEIGHT", "SIDE_MIN_FOVY",
    "FRAME_GROUND_BELOW", "FRAME_ABOVE_CG", "FRAME_MARGIN", "FRAME_TOP_RESERVE",
    "CHASE_DISTANCE", "CHASE_AZIMUTH", "CHASE_ELEVATION", "CHASE_TILT", "RUNWAY_END_BEYOND",
    "RUNWAY_END_OFFSET", "RUNWAY_END_HEIGHT", "RUNWAY_END_MIN_HALF_SPAN",
    "RUNWAY_END_MAX_FOVY", "STACKED_DISTANCE_SCALE", "LOOKAT_OFFSET", "SHADOW_SIZE",
    "SHADOW_CLIP", "SUN_DISTANCE", "camera_names", "check_camera", "project",
    "HEIGHT_MARKS_FT", "HEIGHT_MARK_COLOURS", "HEIGHT_MARK_OFFSET", "HEIGHT_MARK_WIDTH",
    "HEIGHT_MARK_HALF_LENGTH", "TRAIL_TOLERANCE", "TRAIL_WIDTH", "TRAIL_LIFT", "TRAIL_COLOURS",
    "EVENT_SPECS", "EVENT_COLOURS", "EVENT_MERGE_TIME", "EVENT_BALL_RADIUS", "PHASE_NAMES",
    "PANELS", "PANEL_FRACTION", "frame_times", "engine_failure_time", "Event", "run_events",
    "HistoryRenderer", "DEFAULT_SCENARIO", "VIDEO_SUFFIXES", "STILL_SUFFIXES", "DEFAULT_HOLD",
    "render_history", "render_still", "render_stills", "event_stills", "render_scenario",
]
