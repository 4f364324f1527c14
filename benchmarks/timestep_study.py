"""Time-step study: which step gives results within 0.5 % of a step four times smaller?

Two parts:

* takeoff: the paper's continued takeoff (paper_fig5: ground roll, liftoff, climb, engine
  failure, recovery) at several time steps, key results and their differences from the run
  at dt/4 (RK4 unless ``--takeoff-integrators`` says otherwise);
* gear: the gas-strut drop tests (6 and 10 ft/s at contact, rotor lift 2/3 W at the CG, the
  level all-wheels-touching attitude of 14 CFR 29.479(a)(1)) and a full-brake stop from 40 kt
  on the dry runway, with the Euler and RK4 integrators at 1, 2, 4 and 8 ms, against RK4 at
  0.25 ms: peak tyre loads, peak strut strokes and the stopping distance.

The criterion (project acceptance list): the simulation step is the largest one whose results
agree with dt/4 within 0.5 %.

* category_a: the continued takeoff, a braked reject on the runway and a roll-on landing
  (reject from the air) with each integrator and step, against RK4 at 1 ms: the distances,
  the lowest point, the touchdown sink rate and the peak tyre loads.

Usage: ``python benchmarks/timestep_study.py [--part takeoff|gear|category_a|all] [--steps-ms 8,4,2,1]
[--takeoff-integrators RK4] [--gear-integrators Euler,RK4]``. The takeoff part takes about a
minute per integrator, the gear part about half a minute.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from mjroll import units
from mjroll.config import builtin_scenario_path, load_scenario
from mjroll.sim import run
from mjroll.vehicle import SimulationError, Vehicle

KEYS = (
    ("liftoff_distance", units.FT, "ft"),
    ("cdp_distance", units.FT, "ft"),
    ("cto_distance", units.FT, "ft"),
    ("time", 1.0, "s"),
    ("min_wheel_height", units.FT, "ft"),
    ("max_climb_rate", units.FPM, "ft/min"),
    ("min_climb_rate", units.FPM, "ft/min"),
)

GEAR_KEYS = (
    "6 ft/s: main tyre load", "6 ft/s: tail tyre load", "6 ft/s: main stroke", "6 ft/s: tail stroke",
    "10 ft/s: main tyre load", "10 ft/s: tail tyre load", "10 ft/s: main stroke",
    "10 ft/s: tail stroke", "stop from 40 kt",
)
GEAR_UNITS = ("kN", "kN", "mm", "mm", "kN", "kN", "mm", "mm", "m")


def takeoff_study(steps, integrator):
    results = {}
    for dt in steps:
        t0 = time.perf_counter()
        sc = load_scenario(builtin_scenario_path("paper_fig5"),
                           overrides=[f"simulation.timestep_s={dt}",
                                      f"simulation.integrator={integrator}"])
        r = run(sc)
        results[dt] = r
        print(f"{integrator} dt = {dt * 1e3:g} ms: {r.outcome}, {time.perf_counter() - t0:.1f} s wall",
              flush=True)
    print()
    header = f"{'quantity':<18}" + "".join(f"{f'{dt * 1e3:g} ms':>12}" for dt in steps)
    print(f"paper_fig5 at each time step ({integrator}):")
    print("  " + header)
    for key, factor, unit in KEYS:
        row = f"{key + ' [' + unit + ']':<18}"
        for dt in steps:
            v = results[dt].summary.get(key)
            row += f"{(v / factor) if v is not None else float('nan'):12.2f}"
        print("  " + row)
    print()
    print("difference from the run at dt/4 [%]:")
    for dt in steps:
        ref = next((d for d in steps if abs(d - dt / 4) < 1e-12), None)
        if ref is None:
            continue
        diffs = []
        for key, _, _ in KEYS:
            a, b = results[dt].summary.get(key), results[ref].summary.get(key)
            diffs.append(100.0 * (a / b - 1.0) if a is not None and b else float("nan"))
        worst = max(abs(d) for d in diffs)
        cells = ", ".join(f"{k}: {d:+.2f}" for (k, _, _), d in zip(KEYS, diffs))
        verdict = "within 0.5 %" if worst <= 0.5 else "NOT within 0.5 %"
        print(f"  {dt * 1e3:g} ms vs {ref * 1e3:g} ms: worst {worst:.2f} % ({verdict}); {cells}")
    print()


def drop_peaks(sink_rate, lift_fraction, timestep, integrator, duration=1.5):
    """Peak tyre loads [N] and strut strokes [m] of a drop (as tests/model/test_gear.py)."""
    v = Vehicle(timestep=timestep, integrator=integrator)
    lift = lift_fraction * v.weight
    v.set_drop(sink_rate, lift=lift)
    for _ in range(int(round(duration / v.timestep))):
        v.apply_world_force_at_cg((0.0, 0.0, lift))
        v.step()
    return v.peak_tire_loads.copy(), v.peak_strut_strokes.copy()


def stop_distance(speed, timestep, integrator):
    """Full-brake stopping distance [m] from ``speed`` [m/s] on the dry runway."""
    v = Vehicle(timestep=timestep, integrator=integrator)
    for _ in range(int(round(1.0 / v.timestep))):
        v.step()
    v.set_ground_speed(speed)
    v.brake_command[:] = 1.0
    x0 = float(v.data.qpos[0])
    for _ in range(int(round(20.0 / v.timestep))):
        v.step()
        if v.data.qvel[0] < 1e-3:
            break
    return float(v.data.qpos[0]) - x0


def gear_case(timestep, integrator):
    try:
        n6, s6 = drop_peaks(6 * units.FT, 2 / 3, timestep, integrator)
        n10, s10 = drop_peaks(10 * units.FT, 2 / 3, timestep, integrator)
        stop = stop_distance(40 * units.KT, timestep, integrator)
    except SimulationError as err:
        return None, str(err)
    return np.array([n6[0] / 1e3, n6[2] / 1e3, s6[0] * 1e3, s6[2] * 1e3,
                     n10[0] / 1e3, n10[2] / 1e3, s10[0] * 1e3, s10[2] * 1e3, stop]), ""


def gear_study(steps, integrators):
    t0 = time.perf_counter()
    reference, _ = gear_case(0.00025, "RK4")
    print(f"gear reference (RK4, 0.25 ms) in {time.perf_counter() - t0:.1f} s")
    table = {}
    for integrator in integrators:
        for dt in steps:
            table[(integrator, dt)] = gear_case(dt, integrator)
    cols = [("RK4 0.25 ms ref", reference, "")] + [
        (f"{i} {dt * 1e3:g} ms", *table[(i, dt)]) for i in integrators for dt in steps]
    print("\ngas-strut drops (lift 2/3 W) and braked stop: values, then difference from the reference [%]")
    print("  " + f"{'quantity':<26}" + "".join(f"{c[0]:>16}" for c in cols))
    for j, (key, unit) in enumerate(zip(GEAR_KEYS, GEAR_UNITS)):
        row = f"{key + ' [' + unit + ']':<26}"
        for _, values, _ in cols:
            row += f"{values[j]:16.2f}" if values is not None else f"{'diverged':>16}"
        print("  " + row)
    print()
    for name, values, err in cols[1:]:
        if values is None:
            print(f"  {name}: diverged ({err})")
            continue
        diff = 100.0 * (values / reference - 1.0)
        worst = np.abs(diff).max()
        verdict = "within 0.5 %" if worst <= 0.5 else "NOT within 0.5 %"
        cells = ", ".join(f"{k}: {d:+.2f}" for k, d in zip(GEAR_KEYS, diff))
        print(f"  {name}: worst {worst:.2f} % ({verdict}); {cells}")


CATEGORY_A_CASES = (
    # (label, scenario, overrides, summary keys with their factor and unit)
    ("continued (paper_fig5)", "paper_fig5", [],
     (("cto_distance", units.FT, "ft"), ("min_wheel_height", units.FT, "ft"),
      ("min_climb_rate", units.FPM, "ft/min"))),
    ("reject on the runway (40 s)", "category_a",
     ["engine_failure.at=time", "engine_failure.time_s=40"],
     (("rto_distance", units.FT, "ft"), ("peak_deceleration", 1.0, "m/s^2"))),
    ("reject from the air (56 s)", "category_a",
     ["engine_failure.at=time", "engine_failure.time_s=56"],
     (("rto_distance", units.FT, "ft"), ("touchdown_sink_rate", units.FT, "ft/s"),
      ("peak_tire_load_left", units.LBF, "lbf"), ("peak_tire_load_tail", units.LBF, "lbf"))),
)


def category_a_study(steps, integrators):
    """The Category A cases (continued takeoff, braked reject, roll-on landing) with each
    integrator and step, against RK4 at 1 ms."""
    def fly(name, overrides, dt, integrator):
        sc = load_scenario(builtin_scenario_path(name),
                           overrides=overrides + [f"simulation.timestep_s={dt}",
                                                  f"simulation.integrator={integrator}"])
        return run(sc)

    for label, name, overrides, keys in CATEGORY_A_CASES:
        t0 = time.perf_counter()
        ref = fly(name, overrides, 0.001, "RK4")
        runs = {(i, dt): fly(name, overrides, dt, i) for i in integrators for dt in steps}
        print(f"{label}: reference RK4 1 ms ({ref.outcome}); {time.perf_counter() - t0:.0f} s")
        cols = [(f"{i} {dt * 1e3:g} ms", runs[(i, dt)]) for i in integrators for dt in steps]
        print("  " + f"{'quantity':<28}{'RK4 1 ms':>12}" + "".join(f"{c:>14}" for c, _ in cols))
        for key, factor, unit in keys:
            v0 = ref.summary.get(key)
            row = f"{key + ' [' + unit + ']':<28}{(v0 or float('nan')) / factor:12.2f}"
            for _, r in cols:
                v = r.summary.get(key)
                if v is None or r.outcome != ref.outcome:
                    row += f"{r.outcome[:13]:>14}"
                else:
                    row += f"{v / factor:9.2f}({100 * (v / v0 - 1):+.1f}%)" if v0 else f"{v / factor:14.2f}"
            print("  " + row)
        print()


from _benchutil import SMOKE_HELP  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--part", choices=("takeoff", "gear", "category_a", "all"), default="all")
    ap.add_argument("--steps-ms", default="8,4,2,1")
    ap.add_argument("--takeoff-integrators", default="RK4")
    ap.add_argument("--gear-integrators", default="Euler,RK4")
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    if args.smoke:
        args.part, args.steps_ms, args.gear_integrators = "gear", "4", "Euler"
    steps = [float(s) * 1e-3 for s in args.steps_ms.split(",")]
    if args.part in ("takeoff", "all"):
        for integrator in args.takeoff_integrators.split(","):
            takeoff_study(steps, integrator)
    if args.part in ("gear", "all"):
        gear_study(steps, args.gear_integrators.split(","))
    if args.part in ("category_a", "all"):
        category_a_study(steps, args.gear_integrators.split(","))


if __name__ == "__main__":
    main()
