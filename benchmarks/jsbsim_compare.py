"""mjroll's paper_fig5 next to JSBSim's AH-1S helicopter, by CPU time, for the same
simulated time.

JSBSim (``pip install -e '.[bench]'``, the ``jsbsim`` package with its bundled ``aircraft/ah1s``
model: FGRotor main and tail rotors, an electric engine, the RPM governor and AFCS systems)
flies ~80 s, as long as mjroll's paper_fig5 continued takeoff: on the ground from its
``reset00`` initial condition, rotor run-up with the governor, lift-off at 15 s and a hover
at ~75 ft, following the package's own ``ah1s_flight_test.xml`` script (see
``_jsbsim_driver.py``). Not a roll-on takeoff, but a representative run: ground contact,
rotor, engine, governor, flight controls, for the same simulated duration.

1. In this process, alternating, ``--runs`` times each (after one warm-up of each):

   - JSBSim: create ``FGFDMExec``, load ``ah1s``, ``reset00``, ``run_ic``, then N steps of
     ``run()`` at JSBSim's default rate (1/120 s), the controls set from Python;
   - the same flight run by JSBSim's own script engine (the flight-test script, no Python
     between steps);
   - JSBSim at mjroll's 4-ms step (as many steps as mjroll takes);
   - mjroll: ``mjroll.sim.run(paper_fig5)`` (set-up, TOSS trims and settling included), and
     its loop alone (the steps after settling).

2. Whole processes, ``--runs`` each, interleaved: ``python -c`` running the JSBSim flight,
   and ``mjroll run --json``.

Real-time factor = simulated seconds / CPU seconds (and / wall seconds). The machine is
shared and noisy: medians, min-max spread, and the load average before and after.

Usage: ``python benchmarks/jsbsim_compare.py [--runs 5]``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from _benchutil import SMOKE_HELP  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    if args.smoke:
        args.runs = 1
    try:
        import jsbsim
    except ImportError:
        print("jsbsim_compare: the jsbsim package is not installed; it is a benchmark-only "
              "dependency: pip install -e '.[bench]' (or pip install 'jsbsim>=1.2')",
              file=sys.stderr)
        return 2

    import _jsbsim_driver as drv
    from _benchutil import load_average, machine_line, median_spread, run_child

    from mjroll import sim
    from mjroll.config import builtin_scenario_path, load_scenario

    print("jsbsim_compare: mjroll paper_fig5 next to JSBSim's AH-1S, same simulated time")
    print(f"  {machine_line()}, jsbsim {jsbsim.__version__}")
    print(f"  {load_average()} (before)")
    scenario = load_scenario(builtin_scenario_path("paper_fig5"))

    def mjroll_run():
        # the whole run as sim.run flies it (Simulation, advance, result); the loop alone is
        # advance(): the compiled loop from brake release to the end
        c0, w0 = time.process_time(), time.perf_counter()
        s = sim.Simulation(scenario)
        c1 = time.process_time()
        s.advance()
        loop_cpu = time.process_time() - c1
        result = s.result()
        cpu, wall = time.process_time() - c0, time.perf_counter() - w0
        return {"cpu": cpu, "wall": wall, "loop_cpu": loop_cpu, "result": result}

    warm = mjroll_run()
    seconds = warm["result"].summary["simulated_time"]
    mj_steps = int(round(seconds / warm["result"].summary["timestep"]))
    cases = {
        "JSBSim AH-1S, 1/120 s, controls from Python": lambda: drv.fly(seconds),
        "JSBSim AH-1S, 1/120 s, its flight-test script": lambda: drv.fly(seconds, mode="script"),
        "JSBSim AH-1S, 4 ms (mjroll's step)": lambda: drv.fly(seconds, dt=seconds / mj_steps),
    }
    for fn in cases.values():
        fn()  # warm-up
    res = {k: [] for k in cases}
    mj = []
    for _ in range(args.runs):
        for k, fn in cases.items():
            res[k].append(fn())
        mj.append(mjroll_run())

    print(f"\n1. In-process, {seconds:.2f} s simulated, {args.runs} runs each, median (min-max)")
    print("| simulator | steps | dt [ms] | CPU [s] | real-time factor by CPU | by wall | "
          "end state |")
    print("|---|---|---|---|---|---|---|")
    for k, runs in res.items():
        r0 = runs[0]
        tot_cpu = [r["setup_cpu"] + r["run_cpu"] for r in runs]
        tot_wall = [r["setup_wall"] + r["run_wall"] for r in runs]
        print(f"| {k} (set-up {median_spread([r['setup_cpu'] * 1e3 for r in runs])} ms CPU) "
              f"| {r0['steps']} | {r0['dt'] * 1e3:.3f} | {median_spread(tot_cpu, fmt='{:.3f}')} "
              f"| {median_spread([seconds / c for c in tot_cpu], fmt='{:.0f}')}x "
              f"| {median_spread([seconds / w for w in tot_wall], fmt='{:.0f}')}x "
              f"| {r0['h_agl_ft']:.1f} ft AGL, {r0['rotor_rpm']:.0f} rpm, "
              f"{r0['vc_kts']:.1f} kt |")
    s = mj[0]["result"].summary
    print(f"| mjroll paper_fig5, sim.run (set-up, TOSS trims, settling included) "
          f"| {s['steps']} | {s['timestep'] * 1e3:g} | "
          f"{median_spread([m['cpu'] for m in mj], fmt='{:.3f}')} "
          f"| {median_spread([seconds / m['cpu'] for m in mj], fmt='{:.0f}')}x "
          f"| {median_spread([seconds / m['wall'] for m in mj], fmt='{:.0f}')}x "
          f"| {s['outcome']}, CTO {s.get('cto_distance', float('nan')) / 0.3048:.0f} ft |")
    print(f"| mjroll paper_fig5, the loop alone (steps after settling) | {mj_steps} | "
          f"{s['timestep'] * 1e3:g} | {median_spread([m['loop_cpu'] for m in mj], fmt='{:.3f}')}"
          f" | {median_spread([seconds / m['loop_cpu'] for m in mj], fmt='{:.0f}')}x | | |")
    jsb = statistics.median(seconds / (r["setup_cpu"] + r["run_cpu"])
                            for r in res[next(iter(cases))])
    mjr = statistics.median(seconds / m["cpu"] for m in mj)
    print(f"  JSBSim (1/120 s, Python-driven) runs {jsb / mjr:.1f}x faster than mjroll's "
          f"sim.run by CPU time; per step: JSBSim "
          f"{statistics.median(r['run_cpu'] / r['steps'] for r in res[next(iter(cases))]) * 1e6:.1f}"
          f" us, mjroll loop {statistics.median(m['loop_cpu'] for m in mj) / mj_steps * 1e6:.1f} us")

    # ---- whole processes
    py = sys.executable
    console = Path(py).parent / "mjroll"
    mjroll_cmd = [str(console)] if console.is_file() else [py, "-m", "mjroll"]
    tmp = Path(tempfile.mkdtemp(prefix="mjroll_jsbsim_"))
    code = (f"import sys; sys.path.insert(0, {str(HERE)!r}); import _jsbsim_driver as d; "
            f"d.main()")
    kinds = {
        "python -c (JSBSim AH-1S flight)": [py, "-c", code, f"{seconds:.6f}"],
        "mjroll run --json (paper_fig5)": mjroll_cmd + ["run", "--json", "--out", str(tmp)],
    }
    for argv in kinds.values():
        run_child(argv)  # warm-up
    times = {k: ([], []) for k in kinds}
    for _ in range(args.runs):
        for k, argv in kinds.items():
            wall, cpu, done = run_child(argv, stdout=-1)
            times[k][0].append(wall)
            times[k][1].append(cpu)
            if k.startswith("mjroll"):
                json.loads(done.stdout)  # a complete run printed its summary
    print(f"\n2. Whole processes, {seconds:.2f} s simulated, {args.runs} each, median (min-max)")
    print("| process | CPU [s] | wall [s] | real-time factor by CPU | by wall |")
    print("|---|---|---|---|---|")
    for k, (walls, cpus) in times.items():
        print(f"| {k} | {median_spread(cpus, fmt='{:.3f}')} | {median_spread(walls, fmt='{:.3f}')}"
              f" | {median_spread([seconds / c for c in cpus], fmt='{:.0f}')}x "
              f"| {median_spread([seconds / w for w in walls], fmt='{:.0f}')}x |")
    print(f"\n  {load_average()} (after)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
