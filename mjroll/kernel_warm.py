"""The kernels' warm-up: fly what every command flies, so that numba compiles (or loads) each
compiled kernel with the argument types the commands use.

Run by the wheel build (``hatch_build.py``, into the shipped cache) and by
:func:`ensure_ready` (before a command flies, and before a pool starts its workers) when
the cache lacks them. The paper's continued
takeoff (``paper_fig5``, cut at 30 s of simulated time: the loop, the pilot, the gear, the
force model and the phase logic are all compiled by its first steps) and the TOSS trims,
computed rather than read from the trim cache, which the Python side calls with its own
argument types.

``python -m mjroll.kernel_warm`` runs it and prints the CPU it took.
"""

from __future__ import annotations

import os
import sys
import time

from mjroll import kernel_cache
from mjroll.errors import InputDataError

__all__ = ["warm", "ensure_ready"]


def warm() -> None:
    """Compile (or load) every kernel a command uses."""
    from mjroll import config, sim

    before = os.environ.get("MJROLL_NO_CACHE")
    os.environ["MJROLL_NO_CACHE"] = "1"  # the trims run instead of being read
    try:
        scenario = config.load_scenario(config.builtin_scenario_path("paper_fig5"),
                                        overrides=["stop.max_time_s=30"])
        sim.run(scenario)
    finally:
        if before is None:
            os.environ.pop("MJROLL_NO_CACHE", None)
        else:
            os.environ["MJROLL_NO_CACHE"] = before


def ensure_ready(stream=None) -> float:
    """Compile the kernels here, with a notice, unless the cache already holds them; returns
    the CPU seconds spent (0 when ready)."""
    import mjroll._jit  # noqa: F401 - imports numba and installs the cache's locator

    if kernel_cache.ready():
        return 0.0
    stream = sys.stderr if stream is None else stream
    print("mjroll: compiling the flight kernels, once for this installation and machine "
          "(about a minute of CPU; later runs load them in a fraction of a second) ...",
          file=stream, flush=True)
    t_cpu, t_wall = time.process_time(), time.perf_counter()
    try:
        warm()
    except InputDataError:  # the environment is wrong (e.g. MJROLL_MJSTEP): the command says so
        return time.process_time() - t_cpu
    except Exception as err:  # the command itself will say what is wrong, if anything
        print(f"mjroll: the kernels' warm-up failed ({type(err).__name__}: {err}); they "
              f"compile as they are used", file=stream, flush=True)
        return time.process_time() - t_cpu
    cpu = time.process_time() - t_cpu
    kernel_cache.mark_ready()
    print(f"mjroll: flight kernels ready in {cpu:.0f} s CPU "
          f"({time.perf_counter() - t_wall:.0f} s wall), cached in {kernel_cache.folder()}",
          file=stream, flush=True)
    return cpu


def main() -> int:
    t = time.process_time()
    warm()
    kernel_cache.mark_ready()
    print(f"kernels warm in {time.process_time() - t:.1f} s CPU ({kernel_cache.folder()})",
          file=sys.stderr)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
