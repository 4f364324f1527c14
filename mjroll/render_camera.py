"""The cameras of :mod:`mjroll.render`: the scripted views (side, chase, runway end) and their
placement settings, the MJCF cameras a model names, the projection of world points into a
view, and a fixed OpenGL camera.
"""

from __future__ import annotations

import numpy as np

__all__ = ["MAIN_ROTOR_REV_PER_FRAME", "TAIL_ROTOR_REV_PER_FRAME", "SCRIPTED_CAMERAS",
           "DEFAULT_CAMERA", "SIDE_CAMERA_OFFSET", "SIDE_CAMERA_HEIGHT", "SIDE_MIN_FOVY",
           "FRAME_GROUND_BELOW", "FRAME_ABOVE_CG", "FRAME_MARGIN", "FRAME_TOP_RESERVE",
           "CHASE_DISTANCE", "CHASE_AZIMUTH", "CHASE_ELEVATION", "CHASE_TILT", "RUNWAY_END_BEYOND",
           "RUNWAY_END_OFFSET", "RUNWAY_END_HEIGHT", "RUNWAY_END_MIN_HALF_SPAN",
           "RUNWAY_END_MAX_FOVY", "STACKED_DISTANCE_SCALE", "LOOKAT_OFFSET", "SHADOW_SIZE",
           "SHADOW_CLIP", "SUN_DISTANCE", "camera_names", "check_camera", "project"]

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
