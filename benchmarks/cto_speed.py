"""CPU and wall time of the paper's continued takeoff, next to the bare MuJoCo floor.

Runs ``paper_fig5`` several times in this process (after one warm-up run that pays for the
numba cache load and imports) and prints the median CPU time (``time.process_time``) and wall
time of ``mjroll.sim.run`` with their spread, and the real-time factor (simulated seconds per
CPU second, and per wall second). On a shared, busy machine the wall time counts the waits
for a core; the CPU time is the figure to compare. The floor is the CPU cost of the bare
``mj_step`` of the same model at the same time step for the same number of steps, measured on
the gear (parked) and airborne (gravity switched off so the aircraft stays in the air),
weighted by how many steps of the takeoff were on the ground and in the air.

Usage: ``python benchmarks/cto_speed.py [--runs 5] [--timestep-s 0.004]``.
See also ``step_breakdown.py`` (where the time of a step goes) and ``whole_process.py``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

import mujoco
import numpy as np

from mjroll.config import builtin_scenario_path, load_scenario
from mjroll.sim import build_vehicle, run


def _bare_step_cost(scenario, airborne: bool, n: int = 5000) -> float:
    """CPU seconds per bare ``mj_step`` (thread time: the waits for a core do not count)."""
    v = build_vehicle(scenario)
    m, d = v.model, v.data
    if airborne:
        m.opt.gravity[:] = 0.0
        v.reset(drop_height=50.0)
        d.qvel[0] = 25.0
    else:
        v.reset()
        for _ in range(500):
            mujoco.mj_step(m, d)
    t0 = time.thread_time()
    for _ in range(n):
        mujoco.mj_step(m, d)
    return (time.thread_time() - t0) / n


from _benchutil import SMOKE_HELP  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--timestep-s", type=float, default=None, help="default: the scenario's")
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    if args.smoke:
        args.runs = 1
    overrides = [f"simulation.timestep_s={args.timestep_s}"] if args.timestep_s else []
    scenario = load_scenario(builtin_scenario_path("paper_fig5"), overrides=overrides)
    load0 = os.getloadavg()
    run(scenario)  # warm-up
    walls, cpus, result = [], [], None
    for _ in range(args.runs):
        c0, t0 = time.process_time(), time.perf_counter()
        result = run(scenario)
        cpus.append(time.process_time() - c0)
        walls.append(time.perf_counter() - t0)
    s = result.summary
    sim_time = s["simulated_time"]
    dt = s["timestep"]
    steps = int(round(sim_time / dt))
    on_ground = float(np.mean(result.history["phase"] == "ground_roll"))
    t_ground = _bare_step_cost(scenario, airborne=False)
    t_air = _bare_step_cost(scenario, airborne=True)
    floor = steps * (on_ground * t_ground + (1.0 - on_ground) * t_air)
    wall = statistics.median(walls)
    cpu = statistics.median(cpus)
    integrator = scenario.simulation.integrator or "Euler, the scene's"
    print(f"paper_fig5: {sim_time:.1f} s simulated in {steps} steps of {dt * 1e3:g} ms "
          f"({integrator}), outcome {s['outcome']}")
    print(f"  {sys.version.split()[0]}, mujoco {mujoco.__version__}; load average "
          f"{load0[0]:.2f} before, {os.getloadavg()[0]:.2f} after (1 min, {os.cpu_count()} cores)")
    print(f"  median CPU time over {args.runs} runs: {cpu:.3f} s "
          f"(min {min(cpus):.3f}, max {max(cpus):.3f})")
    print(f"  median wall time over {args.runs} runs: {wall:.3f} s "
          f"(min {min(walls):.3f}, max {max(walls):.3f})")
    print(f"  real-time factor by CPU time: {sim_time / cpu:.1f}x "
          f"(min {sim_time / max(cpus):.1f}, max {sim_time / min(cpus):.1f}; one core)")
    print(f"  real-time factor by wall time: {sim_time / wall:.1f}x "
          f"(min {sim_time / max(walls):.1f}, max {sim_time / min(walls):.1f})")
    print(f"  per step: {cpu / steps * 1e6:.1f} us CPU, {wall / steps * 1e6:.1f} us wall "
          f"(set-up, trims and settling spread over the steps)")
    print(f"  floor, bare mj_step of the same model (CPU): {t_ground * 1e6:.1f} us on the gear, "
          f"{t_air * 1e6:.1f} us airborne; {floor:.3f} s for this run = "
          f"{sim_time / floor:.1f}x real time")
    print(f"  mjroll overhead above the floor: {(cpu - floor) / steps * 1e6:.1f} us CPU per step")


if __name__ == "__main__":
    main()
