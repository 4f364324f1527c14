"""Per-call cost of the rotor kernel: compiled, inside a compiled loop (what the takeoff loop
pays), called from Python (numba's dispatch included), and as plain Python.

The main rotor is in ground effect (hub 4 m up) and the tail rotor out of it; a pair (main +
tail) is timed with each ground-effect model, the main rotor's inflow warm-started from the
previous call as in a takeoff. The compiled-loop figure is the kernel's own cost: the loop
(``_pairs``) is a numba function that calls :func:`mjroll.rotor.rotor_kernel` ``n`` times,
so no Python runs between calls; the from-Python figure adds numba's dispatch of each call
(argument unboxing, about 0.2-0.3 us), which the takeoff loop never pays.

Run: ``python benchmarks/rotor_cost.py [--calls 20000] [--smoke]``; with ``MJROLL_NO_JIT=1``
it times the plain-Python kernel instead.
"""

import argparse
import time

import numpy as np

from _benchutil import SMOKE_HELP, load_average, machine_line
from mjroll import rotor
from mjroll._jit import JIT_ENABLED, njit
from mjroll.aircraft_data import load_aircraft_data

_DATA = load_aircraft_data()   # the bundled AH-64A rotors (assets/apache/forces.yaml)
MAIN_PARAMS = _DATA.main_rotor
TAIL = _DATA.tail_rotor.to_array()
OUT_LAMBDA_I = rotor.OUT_LAMBDA_I


def per_call(fn, n, main):
    """Microseconds per pair, called from Python."""
    out = np.zeros(rotor.OUT_SIZE)
    lam = 0.05
    t0 = time.process_time()
    for _ in range(n):
        fn(main, 10.0, 0.5, 0.2, 0.05, -0.03, 0.01, 0.30, 0.01, 0.02, 1.225, 30.26, 4.0, lam, out)
        lam = out[OUT_LAMBDA_I]
        fn(TAIL, 10.0, -3.0, 0.5, 0.01, 0.02, 0.05, 0.15, 0.0, 0.0, 1.225, 146.9, 1e9, 0.0, out)
    return (time.process_time() - t0) / n * 1e6


@njit
def _pairs(main, tail, n, out):
    lam = 0.05
    acc = 0.0
    for _ in range(n):
        rotor.rotor_kernel(main, 10.0, 0.5, 0.2, 0.05, -0.03, 0.01, 0.30, 0.01, 0.02, 1.225,
                           30.26, 4.0, lam, out)
        lam = out[OUT_LAMBDA_I]
        acc += out[0]
        rotor.rotor_kernel(tail, 10.0, -3.0, 0.5, 0.01, 0.02, 0.05, 0.15, 0.0, 0.0, 1.225,
                           146.9, 1e9, 0.0, out)
        acc += out[0]
    return acc


def in_loop(n, main):
    """Microseconds per pair inside a compiled loop (the kernel alone)."""
    out = np.zeros(rotor.OUT_SIZE)
    _pairs(main, TAIL, 2, out)   # compile or load
    t0 = time.process_time()
    _pairs(main, TAIL, n, out)
    return (time.process_time() - t0) / n * 1e6


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=20000)
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    n, n_plain = (200, 5) if args.smoke else (args.calls, 300)
    print(machine_line())
    print("load average before:", load_average())
    k = rotor.rotor_kernel
    for name in rotor.GROUND_EFFECT_MODELS:
        main_prm = MAIN_PARAMS.replace(ground_effect_model=name).to_array()
        if JIT_ENABLED:
            per_call(k, 10, main_prm)   # load the kernel
            print(f"ground effect {name}: in a compiled loop {in_loop(n, main_prm):.2f} us per "
                  f"(main + tail) pair; called from Python {per_call(k, n, main_prm):.2f} us")
        else:   # the kernel and everything it calls as plain Python
            print(f"ground effect {name}: plain Python {per_call(k, n_plain, main_prm):.1f} us "
                  f"per pair")
    if JIT_ENABLED:
        print("(plain Python: run with MJROLL_NO_JIT=1; rotor_kernel.py_func alone would still "
              "call the compiled rotor_eval)")
    print("load average after:", load_average())


if __name__ == "__main__":
    main()
