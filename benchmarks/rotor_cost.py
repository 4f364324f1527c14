"""Per-call cost of the rotor kernel, jitted and plain Python (prints microseconds per call).

The main rotor is in ground effect (hub 4 m up); the pair is timed with each ground-effect
model. Run: python benchmarks/rotor_cost.py   (the plain figure comes from
``rotor_kernel.py_func``).
"""

import time

import numpy as np

from mjroll import rotor
from mjroll._jit import JIT_ENABLED
from mjroll.aircraft_data import load_aircraft_data

_DATA = load_aircraft_data()   # the bundled AH-64A rotors (assets/apache/forces.yaml)
MAIN_PARAMS = _DATA.main_rotor
MAIN = MAIN_PARAMS.to_array()
TAIL = _DATA.tail_rotor.to_array()


def per_call(fn, n, main=MAIN):
    out = np.zeros(rotor.OUT_SIZE)
    lam = 0.05
    t0 = time.perf_counter()
    for i in range(n):
        fn(main, 10.0, 0.5, 0.2, 0.05, -0.03, 0.01, 0.30, 0.01, 0.02, 1.225, 30.26, 4.0, lam, out)
        lam = out[rotor.OUT_LAMBDA_I]
        fn(TAIL, 10.0, -3.0, 0.5, 0.01, 0.02, 0.05, 0.15, 0.0, 0.0, 1.225, 146.9, 1e9, 0.0, out)
    return (time.perf_counter() - t0) / n * 1e6


def main():
    k = rotor.rotor_kernel
    if JIT_ENABLED:
        per_call(k, 10)  # compile / load cache
        for name in rotor.GROUND_EFFECT_MODELS:
            main = MAIN_PARAMS.replace(ground_effect_model=name).to_array()
            per_call(k, 10, main)
            print(f"jitted: {per_call(k, 20000, main):.2f} us per (main + tail) pair, "
                  f"ground effect {name}")
        plain = k.py_func
    else:
        plain = k
        print("numba disabled (MJROLL_NO_JIT set or numba missing)")
    print(f"plain:  {per_call(plain, 300):.1f} us per (main + tail) pair")


if __name__ == "__main__":
    main()
