"""The files of :mod:`mjroll.render`: videos (ffmpeg through imageio-ffmpeg), stills, the
stills at the run's events, and a scenario run then rendered (:func:`render_scenario`).
"""

from __future__ import annotations

import shutil
import time as _time
from pathlib import Path

import numpy as np

from mjroll.render_camera import DEFAULT_CAMERA
from mjroll.render_overlay import _Progress, engine_failure_time, frame_times, run_events
from mjroll.render_scene import HistoryRenderer

__all__ = ["DEFAULT_SCENARIO", "VIDEO_SUFFIXES", "STILL_SUFFIXES", "DEFAULT_HOLD",
           "render_history", "render_still", "render_stills", "event_stills", "render_scenario"]

DEFAULT_SCENARIO = "paper_fig5"
VIDEO_SUFFIXES = (".mp4",)
"""Extensions ``mjroll render --out`` accepts (an H.264 MP4)."""
STILL_SUFFIXES = (".png",)
"""Extensions ``mjroll render --still`` accepts."""
DEFAULT_HOLD = 1.0
"""[s] how long ``mjroll render`` holds the last frame."""


def _ensure_ffmpeg() -> None:
    """Point mediapy at imageio-ffmpeg's static binary if there is no ffmpeg on PATH."""
    import mediapy

    if shutil.which("ffmpeg") is None:
        import imageio_ffmpeg

        mediapy.set_ffmpeg(imageio_ffmpeg.get_ffmpeg_exe())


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
