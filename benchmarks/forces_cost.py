"""Cost of the force computation of one step, per model and in total.

Prints microseconds per evaluation of each force model (the jitted kernels called in a jitted
loop, i.e. the cost inside the fused kernel), then the whole step as the simulation runs it:
``forces.flight_wrench`` called from Python (MuJoCo state in, wrench out: both rotors,
fuselage, download, wing, stabilator, fin, wake at the tail) plus ``Engine.step``, and the
whole of ``Flight.apply_forces`` (the rotor-speed update included). Budget: 30 us.

Usage: ``python benchmarks/forces_cost.py [--repeat N]``. Figures vary by ~5-10 % run to run.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from mjroll import aero, forces, rotor
from mjroll._jit import JIT_ENABLED, njit
from mjroll.config import builtin_scenario_path, load_scenario
from mjroll.flight import Flight
from mjroll.sim import build_vehicle


@njit(cache=False)
def _loop_rotor(n, prm, out):
    for i in range(n):
        rotor.rotor_kernel(prm, -30.0 + 1e-6 * i, 0.5, -1.0, 0.01, 0.02, 0.0, 0.2, 0.0, 0.02,
                           1.225, prm[rotor.P_OMEGA_NOMINAL], 6.0, out[rotor.OUT_LAMBDA_I], out)


@njit(cache=False)
def _loop_fuselage(n, p, out):
    acc = 0.0
    for i in range(n):
        aero.fuselage_force(-30.0 + 1e-6 * i, 0.5, -1.0, 1.225, p, out)
        acc += out[0]
    return acc


@njit(cache=False)
def _loop_download(n, p, out):
    acc = 0.0  # accumulate, so that the compiler cannot drop the calls
    for i in range(n):
        aero.download_force(8.0 + 1e-6 * i, 0.2 + 1e-5 * i, 1.225, 7.315, p, out)
        acc += out[aero.DL_OUT_FORCE]
    return acc


@njit(cache=False)
def _loop_surface(n, p, sched, out):
    for i in range(n):
        inc = aero.stabilator_incidence(30.0, sched)
        aero.surface_force(-30.0 + 1e-6 * i, 0.5, -5.0, 1.225, 4.0, inc, p, out)


@njit(cache=False)
def _loop_wake(n, p, out):
    acc = 0.0
    for i in range(n):
        aero.wake_velocity(-8.4 + 1e-6 * i, 0.0, -2.0, 1.2, 8.0, 7.315, p, out)
        acc += out[aero.WK_OUT_VZ]
    return acc


@njit(cache=False)
def _loop_total(n, st, ctl, geo, a, b, c, d, surf, wake, tf, scratch, out, sout):
    for i in range(n):
        st[forces.ST_U] = -30.0 + 1e-6 * i
        forces.vehicle_wrench(st, ctl, geo, a, b, c, d, surf, wake, tf, scratch, out, sout)


def _time(fn, n, repeat):
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn(n)
        best = min(best, time.perf_counter() - t0)
    return best / n * 1e6


from _benchutil import SMOKE_HELP  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("-n", type=int, default=20000)
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    if args.smoke:
        args.repeat, args.n = 1, 200
    n, rep = args.n, args.repeat

    scenario = load_scenario(builtin_scenario_path("paper_fig5"))
    vehicle = build_vehicle(scenario)
    flight = Flight(vehicle, scenario.environment)
    m = flight.model
    m.state[forces.ST_U] = -30.0
    m.state[forces.ST_Z] = 5.0
    m.controls[:] = (0.2, 0.02, -0.01, 0.12)
    ro = np.zeros(rotor.OUT_SIZE)
    fo = np.zeros(aero.FUS_OUT_SIZE)
    do = np.zeros(aero.DL_OUT_SIZE)
    so = np.zeros(aero.SF_OUT_SIZE)
    wo = np.zeros(aero.WK_OUT_SIZE)

    stab = m.p_surf[m.surface_names.index("stabilator")]
    rows = []
    rows.append(("main rotor (blade element, inflow, flapping)",
                 _time(lambda k: _loop_rotor(k, m.p_main, ro), n, rep)))
    rows.append(("tail rotor (same model, own parameters)",
                 _time(lambda k: _loop_rotor(k, m.p_tail, ro), n, rep)))
    rows.append(("fuselage (ADS-10, full sphere)", _time(lambda k: _loop_fuselage(k, m.p_fus, fo), n, rep)))
    rows.append(("download", _time(lambda k: _loop_download(k, m.p_dl, do), n, rep)))
    rows.append(("one lifting surface (+ stabilator schedule)",
                 _time(lambda k: _loop_surface(k, stab, stab[forces.SF_SCHEDULE:], so), n, rep)))
    rows.append(("main-rotor wake at one point", _time(lambda k: _loop_wake(k, m.p_wake, wo), n, rep)))
    rows.append(("fused kernel vehicle_wrench (all of the above, in numba)",
                 _time(lambda k: _loop_total(k, *m._args), n, rep)))

    args_fw = flight.wrench_args

    def from_python(k):
        fw = forces.flight_wrench
        for _ in range(k):
            fw(*args_fw)

    rows.append(("flight_wrench called from Python (qpos/qvel in, wrench out)",
                 _time(from_python, n, rep)))
    eng = flight.engine

    def engine(k):
        for _ in range(k):
            eng.step(0.004, 1.2e6, 5e4)

    rows.append(("engine step (Python)", _time(engine, n, rep)))

    vk = vehicle.kernels()

    def apply(k):
        for _ in range(k):
            flight.apply_forces()
            vk.force_body[:] = 0.0
            vk.moment_body[:] = 0.0

    rows.append(("whole step: Flight.apply_forces (forces + engines + rotor speed)",
                 _time(apply, n, rep)))

    print(f"force computation per step (numba {'on' if JIT_ENABLED else 'OFF: plain Python'}), "
          f"best of {rep} x {n} evaluations")
    width = max(len(r[0]) for r in rows)
    for name, us in rows:
        print(f"  {name:<{width}}  {us:8.2f} us")
    print("  budget for the whole step: 30 us")


if __name__ == "__main__":
    main()
