"""``mjroll render``: a video or stills of a run (:mod:`mjroll.render`)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from mjroll.commands._help import command_help

__all__ = ['register', 'command']


def register(subparsers) -> argparse.ArgumentParser:
    """Add the ``render`` command to the ``mjroll`` sub-command parsers.

    Parameters
    ----------
    subparsers
        The object returned by ``ArgumentParser.add_subparsers``.

    Returns
    -------
    argparse.ArgumentParser
        The ``render`` parser (its ``func`` default is :func:`command`).
    """
    from mjroll.render import DEFAULT_CAMERA, DEFAULT_HOLD, DEFAULT_SCENARIO

    p = subparsers.add_parser("render", help=command_help("render"))
    p.add_argument("scenario", nargs="?",
                   help=f"scenario file or built-in name (default: {DEFAULT_SCENARIO})")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key, as for 'mjroll run' (repeatable)")
    p.add_argument("--out", metavar="FILE.mp4",
                   help="video file (default: videos/<scenario name>.mp4)")
    p.add_argument("--width", type=int, default=640, help="frame width [px], even (default 640)")
    p.add_argument("--height", type=int, default=360, help="frame height [px], even (default 360)")
    p.add_argument("--fps", type=float, default=30.0, help="video frame rate (default 30)")
    p.add_argument("--speedup", type=float, default=1.0,
                   help="time-lapse factor: simulated seconds per video second (default 1)")
    p.add_argument("--start", type=float, metavar="S", help="first simulated second to show")
    p.add_argument("--end", type=float, metavar="S", help="last simulated second to show")
    p.add_argument("--hold", type=float, default=DEFAULT_HOLD, metavar="S",
                   help=f"hold the last frame for S seconds of video (default {DEFAULT_HOLD:g})")
    p.add_argument("--camera", default=DEFAULT_CAMERA, metavar="NAME",
                   help="side (default: beside the runway, ground in frame), chase, runway_end, "
                        "or a model camera: cockpit, tower, mjcf:chase, mjcf:side")
    p.add_argument("--second-camera", metavar="NAME",
                   help="stack a second view below the main one (same names as --camera)")
    p.add_argument("--side-view", action="store_true",
                   help="same as --second-camera side (chase when --camera is side)")
    p.add_argument("--panels", action="store_true",
                   help="add a strip of Fig. 5 panels (wheel height, airspeed, torque, rotor speed)")
    p.add_argument("--no-shadows", action="store_true", help="no aircraft shadow (faster)")
    p.add_argument("--no-marks", action="store_true",
                   help="no trail, height marks or event markers")
    p.add_argument("--no-overlay", action="store_true", help="no text overlay")
    p.add_argument("--still", metavar="PNG",
                   help="also write one frame as a PNG (at --still-time, default the engine failure)")
    p.add_argument("--still-time", type=float, metavar="S", help="simulated time of the still")
    p.add_argument("--event-stills", metavar="PREFIX",
                   help="also write a PNG at each event: PREFIX_<event>.png (liftoff, cdp, ...)")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(func=command)
    return p


def _fail(message: str) -> int:
    print(f"mjroll: error: {message}", file=sys.stderr)
    return 2


def command(args) -> int:
    """Run ``mjroll render``: simulate the scenario, write the video (and the stills).

    The camera names and the output paths (``--out``, ``--still``, ``--event-stills``) are
    checked before the simulation starts. The files are written atomically: an ffmpeg
    failure or Ctrl-C leaves no partial video.

    Returns
    -------
    int
        Exit status: 0, or 2 for bad arguments (one line on stderr). Scenario errors and
        unusable outputs (:class:`mjroll.outputs.OutputError`, e.g. ffmpeg failing) are
        raised for ``mjroll.cli.main`` to report as one line with status 2; Ctrl-C raises
        ``KeyboardInterrupt`` (status 130) after removing the partial video.
    """
    from mjroll import config, outputs, sim
    from mjroll.render import (
        _render_history, check_camera, DEFAULT_SCENARIO, engine_failure_time, event_stills,
        render_stills, run_events, STILL_SUFFIXES, VIDEO_SUFFIXES
    )

    for name in ("width", "height"):
        value = getattr(args, name)
        if value < 16 or value % 2:
            return _fail(f"--{name} {value}: must be an even number >= 16")
    if not args.fps > 0:
        return _fail(f"--fps {args.fps:g}: must be > 0")
    if not args.speedup > 0:
        return _fail(f"--speedup {args.speedup:g}: must be > 0")
    if not args.hold >= 0:
        return _fail(f"--hold {args.hold:g}: must be >= 0")
    arg = args.scenario or DEFAULT_SCENARIO
    p = Path(arg)
    if p.suffix in (".yaml", ".yml") or p.exists() or "/" in arg:
        path = p
    else:
        path = config.builtin_scenario_path(arg)
    scenario = config.load_scenario(path, overrides=args.set or ())
    vehicle = sim.build_vehicle(scenario)
    second = args.second_camera
    if second is None and args.side_view:
        second = "chase" if args.camera == "side" else "side"
    # check the cameras before the (possibly long) simulation
    for flag, name in (("--camera", args.camera), ("--second-camera", second)):
        if name is None:
            continue
        try:
            check_camera(vehicle.model, name)
        except ValueError as err:
            return _fail(f"{flag}: {err}")
    # ... and the output files (the default name is a safe slug of the scenario name)
    default = Path("videos") / f"{outputs.safe_name(scenario.name)}.mp4"
    out = outputs.prepare_file(args.out or default, VIDEO_SUFFIXES)
    if args.still:
        outputs.prepare_file(args.still, STILL_SUFFIXES)
    if args.event_stills:
        outputs.prepare_file(f"{args.event_stills}_liftoff.png", STILL_SUFFIXES)
    quiet = args.quiet
    if not quiet:
        print(f"mjroll render: simulating {scenario.name} ...", file=sys.stderr, flush=True)
    result = sim.run(scenario)
    options = dict(summary=result.summary, width=args.width, height=args.height,
                   camera=args.camera, second_camera=second, overlay=not args.no_overlay,
                   marks=not args.no_marks, shadows=not args.no_shadows, panels=args.panels,
                   vehicle=vehicle)
    try:
        path, stats = _render_history(
            result.history, out, fps=args.fps, progress=not quiet, speedup=args.speedup,
            t_start=args.start, t_end=args.end, hold=args.hold, **options,
        )
    except ValueError as err:  # e.g. an empty --start/--end window
        return _fail(str(err))
    print(f"wrote {path}: {stats['frames']} frames, {stats['duration']:.2f} s at {args.fps:g} fps, "
          f"{stats['bytes'] / 1e6:.2f} MB ({stats['ms_per_frame']:.1f} ms/frame; outcome "
          f"{result.outcome})")
    stills = {}
    if args.still:
        t = args.still_time
        if t is None:
            failure = [e.time for e in run_events(result.history, result.summary)
                       if "engine_failure" in e.key]
            t = failure[0] if failure else engine_failure_time(result.history)
            if t is None:
                t = 0.5 * (float(result.history["time"][0]) + float(result.history["time"][-1]))
        stills[Path(args.still)] = t
    if args.event_stills:
        stills.update(event_stills(result.history, result.summary, args.event_stills))
    if stills:
        for written in render_stills(result.history, stills, **options):
            print(f"wrote {written}")
    return 0
