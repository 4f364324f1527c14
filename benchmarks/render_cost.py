"""Cost of rendering a takeoff video frame by frame (``mjroll render``), part by part.

Run: ``MUJOCO_GL=egl python benchmarks/render_cost.py [--frames N] [--repeat R]
[--width W --height H] [--encode]``. Flies the paper's Fig. 5 takeoff once (``paper_fig5``),
then renders N frames spread over the run in each configuration below, R rounds in turn (the
configurations alternate, so a change of load from other processes hits all of them), and
prints the median milliseconds per frame and frames per second of each. ``--encode`` also
writes a 4x time-lapse of the whole run with H.264 (``render_history``) and prints its
wall-clock cost per frame, encoding included.

The configurations add one part at a time to a bare render (no shadow, no marks, no text):
the text overlay, the marks (trail, height marks, event markers, board labels), the shadow
at several map sizes, the panel strip, then the other cameras with everything on. Machines
here are noisy (+/- 10 %, and 2x when other jobs run: the load average is printed): compare
the rows of one run, not runs of different days; the CPU time per frame (all threads of
the process) is steadier than the wall-clock time under load.

Measured on the shared 2-core machine (Mesa llvmpipe), 640x360, 60 frames x 3 rounds, load
average 2-5 from other jobs (see the report of the run for the exact figures).
"""

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402

from mjroll import config, render, sim  # noqa: E402

CONFIGS = [
    # (label, HistoryRenderer options, module constants to set)
    ("bare: side camera, no shadow/marks/text", dict(shadows=False, marks=False, overlay=False), {}),
    ("+ text overlay", dict(shadows=False, marks=False, overlay=True), {}),
    ("+ marks (trail, heights, events, labels)", dict(shadows=False, marks=True, overlay=True), {}),
    ("+ shadow, map 512", dict(shadows=True, marks=True, overlay=True), {"SHADOW_SIZE": 512}),
    ("+ shadow, map 1024 (default)", dict(shadows=True, marks=True, overlay=True), {"SHADOW_SIZE": 1024}),
    ("+ shadow, map 2048", dict(shadows=True, marks=True, overlay=True), {"SHADOW_SIZE": 2048}),
    ("default + panel strip", dict(panels=True), {}),
    ("default, chase camera", dict(camera="chase"), {}),
    ("default, runway_end camera", dict(camera="runway_end"), {}),
    ("default, side + chase stacked", dict(second_camera="chase"), {}),
]


def measure(history, summary, vehicle, times, width, height, options, constants):
    """Mean wall-clock and CPU cost [ms] of one frame over ``times`` (after one warm-up
    frame). The CPU time counts every thread of the process (llvmpipe rasterises on several):
    it is the cost to compare when other jobs load the machine."""
    saved = {k: getattr(render, k) for k in constants}
    try:
        for k, v in constants.items():
            setattr(render, k, v)
        with render.HistoryRenderer(history, summary=summary, width=width, height=height,
                                    vehicle=vehicle, **options) as r:
            frame = np.empty((r.height, r.width, 3), np.uint8)
            r.render(float(times[0]), 0, out=frame)
            t0, c0 = time.perf_counter(), time.process_time()
            for k, t in enumerate(times):
                r.render(float(t), k, out=frame)
            n = len(times)
            return 1e3 * (time.perf_counter() - t0) / n, 1e3 * (time.process_time() - c0) / n
    finally:
        for k, v in saved.items():
            setattr(render, k, v)


from _benchutil import SMOKE_HELP  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--width", type=int, default=640)
    ap.add_argument("--height", type=int, default=360)
    ap.add_argument("--encode", action="store_true", help="also time a whole H.264 video")
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    if args.smoke:
        args.frames, args.repeat, args.width, args.height = 3, 1, 160, 90

    print(f"load average before: {os.getloadavg()[0]:.1f}", flush=True)
    scenario = config.load_scenario(config.builtin_scenario_path("paper_fig5"))
    t0 = time.perf_counter()
    result = sim.run(scenario)
    print(f"paper_fig5 flown in {time.perf_counter() - t0:.1f} s "
          f"({result.history['time'][-1]:.1f} s simulated)", flush=True)
    vehicle = sim.build_vehicle(scenario)
    history, summary = result.history, result.summary
    times = np.linspace(history["time"][0], history["time"][-1], args.frames)

    costs = {label: [] for label, _, _ in CONFIGS}
    for _ in range(args.repeat):
        for label, options, constants in CONFIGS:
            costs[label].append(measure(history, summary, vehicle, times, args.width,
                                        args.height, options, constants))
    print(f"\n{args.width}x{args.height}, {args.frames} frames x {args.repeat} rounds "
          f"(median of the rounds)")
    print(f"{'configuration':46s} {'wall ms':>8s} {'frames/s':>9s} {'CPU ms':>8s}")
    for label, _, _ in CONFIGS:
        wall = statistics.median(c[0] for c in costs[label])
        cpu = statistics.median(c[1] for c in costs[label])
        print(f"{label:46s} {wall:8.1f} {1e3 / wall:9.1f} {cpu:8.1f}")

    if args.encode:
        with tempfile.TemporaryDirectory() as tmp:
            path, stats = render._render_history(
                history, Path(tmp) / "v.mp4", summary=summary, width=args.width,
                height=args.height, vehicle=vehicle, speedup=4.0, progress=False)
            print(f"\nwhole run, 4x time-lapse, H.264: {stats['frames']} frames in "
                  f"{stats['wall_time']:.1f} s = {stats['ms_per_frame']:.1f} ms/frame "
                  f"({1e3 / stats['ms_per_frame']:.1f} frames/s; rendering alone "
                  f"{stats['render_ms_per_frame']:.1f} ms/frame), {stats['bytes'] / 1e6:.2f} MB")
    print(f"\nload average after: {os.getloadavg()[0]:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
