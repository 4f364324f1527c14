"""Cost of one simulation step on the gear, parked, towed and braking, and the real-time factor.

Run: ``python benchmarks/step_cost.py [--seconds S] [--repeat N]``. Prints, for each case,
the median microseconds per step of the whole mjroll step (procedure + vehicle.step: wrench
flush, gear update (struts, brakes, rolling resistance), mj_step, checks) next to the bare
``mujoco.mj_step`` of the same model and time step (the floor), and the end-to-end real-time
factor of ``sim.run`` (simulated seconds per wall-clock second, history recording and summary
included). The braking case is the vehicle alone, full brakes from 40 kt to a stop (no
``sim.run`` real-time factor). Machines here are noisy (+/- 5-10 %): compare medians of
several repeats.
"""

import argparse
import statistics
import time

import mujoco

from mjroll import config, sim, units
from mjroll.vehicle import Vehicle


def per_step_cost(scenario, seconds: float) -> tuple[float, float]:
    vehicle = sim.build_vehicle(scenario)
    vehicle.reset()
    procedure = sim.PROCEDURES[scenario.procedure.kind](scenario, vehicle)
    n = int(seconds / vehicle.timestep)
    t0 = time.perf_counter()
    for _ in range(n):
        procedure.before_step(vehicle.time)
        vehicle.step()
    full = (time.perf_counter() - t0) / n * 1e6
    vehicle.reset()
    m, d = vehicle.model, vehicle.data
    t0 = time.perf_counter()
    for _ in range(n):
        mujoco.mj_step(m, d)
    bare = (time.perf_counter() - t0) / n * 1e6
    return full, bare


def braked_step_cost(stop_time: float = 3.5) -> tuple[float, float, float]:
    """(mjroll step [us], bare mj_step [us], dt [s]) over a full-brake stop from 40 kt."""
    vehicle = Vehicle()
    vehicle.set_ground_speed(40 * units.KT)
    vehicle.brake_command[:] = 1.0
    n = int(stop_time / vehicle.timestep)
    t0 = time.perf_counter()
    for _ in range(n):
        vehicle.step()
    full = (time.perf_counter() - t0) / n * 1e6
    vehicle.reset()
    vehicle.set_ground_speed(40 * units.KT)
    m, d = vehicle.model, vehicle.data
    t0 = time.perf_counter()
    for _ in range(n):
        mujoco.mj_step(m, d)
    bare = (time.perf_counter() - t0) / n * 1e6
    return full, bare, vehicle.timestep


from _benchutil import SMOKE_HELP  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=20.0, help="simulated seconds per measurement")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = parser.parse_args()
    if args.smoke:
        args.seconds, args.repeat = 1.0, 1
    cases = {
        "parked": config.load_scenario(
            config.builtin_scenario_path("parked"), overrides=[f"stop.max_time_s={args.seconds}"]
        ),
        "towed": config.load_scenario(
            config.builtin_scenario_path("towed"),
            overrides=[f"stop.max_time_s={args.seconds}", "stop.max_distance_m=null"],
        ),
    }
    print(f"{'case':8s} {'dt [ms]':>8s} {'mjroll step [us]':>17s} {'bare mj_step [us]':>18s} "
          f"{'overhead [us]':>14s} {'run RTF [x]':>12s} {'floor RTF [x]':>14s}")
    for name, scenario in cases.items():
        costs, bares, rtfs = [], [], []
        for _ in range(args.repeat):
            full, bare = per_step_cost(scenario, args.seconds)
            costs.append(full)
            bares.append(bare)
            result = sim.run(scenario)
            rtfs.append(result.summary["simulated_time"] / result.summary["wall_time"])
        dt = result.summary["timestep"]
        c, b = statistics.median(costs), statistics.median(bares)
        print(f"{name:8s} {dt * 1e3:8.2f} {c:17.1f} {b:18.1f} {c - b:14.1f} "
              f"{statistics.median(rtfs):12.1f} {dt / (b * 1e-6):14.1f}")
    runs = [braked_step_cost() for _ in range(args.repeat)]
    c = statistics.median(r[0] for r in runs)
    b = statistics.median(r[1] for r in runs)
    dt = runs[0][2]
    print(f"{'braking':8s} {dt * 1e3:8.2f} {c:17.1f} {b:18.1f} {c - b:14.1f} {'-':>12} "
          f"{dt / (b * 1e-6):14.1f}")


if __name__ == "__main__":
    main()
