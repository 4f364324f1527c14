"""The renderer of :mod:`mjroll.render`: :class:`HistoryRenderer` replays a run's history on
the runway scene (the aircraft's pose, the rotors turning, the cameras, the marks, trail,
events and text overlay) and renders frames.
"""

from __future__ import annotations

import math
import os

import numpy as np

from mjroll.render_camera import (
    _clip_segment, _GLCamera, _quat_mul, CHASE_AZIMUTH, CHASE_DISTANCE, CHASE_ELEVATION,
    CHASE_TILT, check_camera, DEFAULT_CAMERA, FRAME_ABOVE_CG, FRAME_GROUND_BELOW, FRAME_MARGIN,
    FRAME_TOP_RESERVE, LOOKAT_OFFSET, MAIN_ROTOR_REV_PER_FRAME, project, RUNWAY_END_BEYOND,
    RUNWAY_END_HEIGHT, RUNWAY_END_MAX_FOVY, RUNWAY_END_MIN_HALF_SPAN, RUNWAY_END_OFFSET,
    SHADOW_CLIP, SHADOW_SIZE, SIDE_CAMERA_HEIGHT, SIDE_CAMERA_OFFSET, SIDE_MIN_FOVY,
    STACKED_DISTANCE_SCALE, SUN_DISTANCE, TAIL_ROTOR_REV_PER_FRAME,
)
from mjroll.render_overlay import (
    _event_colour, _FT, _KT, _label_colour, _PanelStrip, _simplify, _WHITE, Event,
    EVENT_BALL_RADIUS, HEIGHT_MARK_COLOURS, HEIGHT_MARK_HALF_LENGTH, HEIGHT_MARK_OFFSET,
    HEIGHT_MARK_WIDTH, HEIGHT_MARKS_FT, PANEL_FRACTION, PHASE_NAMES, run_events, TRAIL_COLOURS,
    TRAIL_LIFT, TRAIL_TOLERANCE, TRAIL_WIDTH,
)

__all__ = ["HistoryRenderer"]

os.environ.setdefault("MUJOCO_GL", "egl")  # before mujoco is imported (see mjroll.render)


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

        if vehicle is not None:
            spec = vehicle.spec
        else:
            from mjroll.vehicles import DEFAULT_VEHICLE, vehicle_spec

            spec = vehicle_spec(DEFAULT_VEHICLE)
        self._wheels = spec.wheel_names     # the drawn wheels, the vehicle's list order
        self._main = np.array([w.is_main for w in spec.wheels])
        if scene is None:
            scene = spec.scene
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
            self._panels = (y, strip_h, _PanelStrip(
                history, width, strip_h, ts, te, self.events,
                wheel_groups=(tuple(w for w, m in zip(self._wheels, self._main) if m),
                              tuple(w for w, m in zip(self._wheels, self._main) if not m))))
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
        sites = [m.site(f"wheel_{w}").id for w in self._wheels]
        radius = np.array([m.geom_size[m.geom(f"tire_{w}").id][0] for w in self._wheels])
        n = len(self.time)
        bottoms = np.empty((n, len(sites), 3))
        for k in range(n):
            d.qpos[:] = self.qpos[k]
            mujoco.mj_kinematics(m, d)
            bottoms[k] = d.site_xpos[sites]
        bottoms[:, :, 2] -= radius
        self._bottoms = bottoms  # (n, wheel, xyz) [m]: lowest point of each undeformed tyre
        self._gear = bottoms[:, self._main].mean(axis=1)  # main-gear point (their mean)

    def _interp(self, values: np.ndarray, t: float) -> np.ndarray:
        i, w = self._index(t)
        if len(self.time) == 1 or w == 0.0:
            return values[i].copy()
        return (1.0 - w) * values[i] + w * values[i + 1]

    def _event_point(self, event: Event) -> tuple[np.ndarray, float, float]:
        """World point [m] of the event's marker (the lowest tyre's bottom), the lowest wheel
        height [m] and the distance from the start [m] at the event."""
        bottoms = self._interp(self._bottoms, event.time)
        heights = [self.channel_at(f"wheel_height_{w}", event.time) for w in self._wheels]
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

        heights = [self.channel_at(f"wheel_height_{w}", t) for w in self._wheels]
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
