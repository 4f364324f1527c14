"""What a whole ``mjroll run`` process costs, and where the time before the first step goes.

Measured, each as the median of ``--runs`` new processes (min-max spread), CPU time (the
child's user + system, ``RUSAGE_CHILDREN``) and wall time:

1. ``python -c pass`` (the interpreter alone), ``mjroll run --json`` (paper_fig5, the
   default) and ``mjroll run --json paper_aeo`` (an all-engines takeoff with a pinned TOSS: no
   trims).
2. A breakdown of the same runs from inside the process (a probe: this script re-run as
   ``--probe``, which times the stages of ``mjroll.cli.main`` with wrappers and then calls it
   as the console script does): imports (``mjroll.cli``, the parser with its subcommand
   modules, ``mjroll.sim`` with mujoco and numba, ``mjroll.trim`` with scipy), the numba
   kernels' cache loading or compiling (``Dispatcher.compile`` timed), the scenario load, the
   pilot checks, the MJCF compile, the force model and aircraft data, the TOSS trims
   (derived speeds), settling, the loop, the summary and the writing of the outputs. The
   interpreter's start (to the probe's first line) and exit (after ``main`` returned) are
   timed across the two processes (``perf_counter`` is the system's monotonic clock).
3. ``python -X importtime``: import time by top-level package (self times added up).
4. Cuts, measured where they are cheap to try here: one BLAS/OpenMP thread (what
   ``mjroll.cli.main`` sets unless the environment says otherwise; compared with the
   variables set to the core count, numpy's own default); the TOSS trims served from a per-condition
   cache (the probe replaces ``Takeoff._derived_speeds`` with the values an earlier probe
   computed: what a cache keyed by weight, altitude, temperature and aircraft data would
   give); the subcommand modules imported only when their subcommand runs (their marginal
   import cost once ``run``'s own imports are done); the YAML files parsed with LibYAML's C
   parser (``yaml.CSafeLoader``) instead of the pure-Python one; no interpreter finalisation
   (``os._exit`` once the outputs are written and stdout is flushed).

Usage: ``python benchmarks/whole_process.py [--runs 5] [--skip-importtime]``.
The machine is shared and noisy: the load average is printed before and after.
"""

from __future__ import annotations

import sys
import time

_T0_WALL = time.perf_counter()
_T0_CPU = time.process_time()


# --------------------------------------------------------------------------- the probe
def probe(out_json: str, run_argv: list, cached_trim: str | None, marginal: bool,
          os_exit: bool = False) -> None:
    """Run ``mjroll.cli.main(run_argv)`` with its stages timed; write the figures to
    ``out_json``. ``cached_trim``: a JSON file of derived speeds to serve instead of the
    trims. ``marginal``: import what ``run`` needs before the parser is built, so that the
    parser's time is the marginal cost of the other subcommands' modules. ``os_exit``: end
    with ``os._exit`` once the output is flushed (no interpreter finalisation)."""
    import json
    import resource

    ru0 = resource.getrusage(resource.RUSAGE_SELF)
    stages = []          # (label, depth, wall s, cpu s, numba wall s inside)
    depth = [0]          # how many timed stages are open
    numba_acc = {"wall": 0.0, "cpu": 0.0, "depth": 0, "hits": 0, "misses": 0, "kernels": []}

    def now():
        return time.perf_counter(), time.process_time(), numba_acc["wall"]

    def record(label, t, level=None):
        w, c, nb = now()
        stages.append((label, depth[0] if level is None else level, w - t[0], c - t[1],
                       nb - t[2]))

    def timed(label, fn):
        def wrapper(*args, **kwargs):
            level = depth[0]
            depth[0] += 1
            t = now()
            try:
                return fn(*args, **kwargs)
            finally:
                depth[0] -= 1
                record(label, t, level)
        return wrapper

    t = now()
    import mjroll.cli as cli
    record("import mjroll.cli (argparse, json, mjroll)", t)

    def import_run_modules():
        t = now()
        import mjroll.config  # noqa: F401
        import mjroll.outputs  # noqa: F401
        record("import mjroll.config, mjroll.outputs (yaml)", t)
        t = now()
        import mjroll.sim  # noqa: F401
        record("import mjroll.sim (mujoco, numba, numpy, the force model)", t)
        install_numba_timer()

    def install_numba_timer():
        from numba.core.dispatcher import Dispatcher

        orig = Dispatcher.compile

        def compile_(self, sig):
            numba_acc["depth"] += 1
            w0, c0 = time.perf_counter(), time.process_time()
            hits0 = sum(self._cache_hits.values())
            try:
                return orig(self, sig)
            finally:
                numba_acc["depth"] -= 1
                if numba_acc["depth"] == 0:  # outermost: callees load inside their callers
                    numba_acc["wall"] += time.perf_counter() - w0
                    numba_acc["cpu"] += time.process_time() - c0
                hit = sum(self._cache_hits.values()) > hits0
                numba_acc["hits" if hit else "misses"] += 1
                numba_acc["kernels"].append(self.py_func.__name__)

        Dispatcher.compile = compile_

    orig_build_parser = cli.build_parser

    def build_parser(argv=None):
        if marginal:
            import_run_modules()
        t = now()
        parser = orig_build_parser(argv)
        record("build the parser (argparse, the asked command's module; the others' one-line "
               "help)", t)
        if not marginal:
            import_run_modules()
        return parser

    cli.build_parser = build_parser
    import mjroll.config as config
    import mjroll.outputs as outputs
    import mjroll.scenario_load as scenario_load  # where mjroll.config's reading lives

    yaml_acc = {"n": 0, "wall": 0.0, "texts": []}
    orig_parse = scenario_load._parse_yaml

    def parse_yaml(text, source):
        w0 = time.perf_counter()
        try:
            return orig_parse(text, source)
        finally:
            yaml_acc["n"] += 1
            yaml_acc["wall"] += time.perf_counter() - w0
            yaml_acc["texts"].append(text)

    scenario_load._parse_yaml = parse_yaml
    import yaml

    orig_safe_load = yaml.safe_load

    def safe_load(stream):
        w0 = time.perf_counter()
        try:
            return orig_safe_load(stream)
        finally:
            yaml_acc["n"] += 1
            yaml_acc["wall"] += time.perf_counter() - w0
            yaml_acc["texts"].append(stream if isinstance(stream, str) else "")

    yaml.safe_load = safe_load
    config.load_scenario = timed("load and validate the scenario", config.load_scenario)
    outputs.prepare_dir = timed("check/prepare the output folder", outputs.prepare_dir)
    outputs.provenance = timed("provenance (version, file hash)", outputs.provenance)

    def late_patches():
        import mjroll.flight as flight
        import mjroll.sim as sim
        import mjroll.vehicle as vehicle

        sim.check_runnable = timed("check_runnable (pilot resolved and built)",
                                   sim.check_runnable)
        sim.build_vehicle = timed("build_vehicle (MJCF compile, ids, gear data)",
                                  sim.build_vehicle)
        flight.Flight.__init__ = timed("Flight() (aircraft data, force model, engines)",
                                       flight.Flight.__init__)
        sim.write_outputs = timed("write summary.json and history.csv", sim.write_outputs)
        if cached_trim:
            with open(cached_trim) as fh:
                speeds = json.load(fh)
            derived = lambda self: dict(speeds)  # noqa: E731
        else:
            orig_derived = sim.Takeoff._derived_speeds

            def derived(self):
                if "mjroll.trim" not in sys.modules:  # imported by the first trim
                    t = now()
                    import mjroll.trim  # noqa: F401
                    record("import mjroll.trim (scipy.optimize), at the first trim", t)
                return orig_derived(self)
        sim.Takeoff._derived_speeds = timed(
            "derived speeds (TOSS, V_MIN, V_Y trims)" + (" [from a cache]" if cached_trim else ""),
            derived)
        timed_takeoff_init = timed("Takeoff() (plan, pilot; the trims below included)",
                                   sim.Takeoff.__init__)
        marks = {}

        def takeoff_init(self, *args):
            timed_takeoff_init(self, *args)
            marks["procedure"] = self
            marks["settle"] = now()

        sim.Takeoff.__init__ = takeoff_init
        orig_start = sim.Takeoff.start

        def start(self):
            if "settle" in marks:
                record("settle on the gear (and set-up lines between)", marks.pop("settle"))
            return orig_start(self)

        sim.Takeoff.start = start
        orig_record = sim.Recorder.record

        def first_record(self, *args):
            result = orig_record(self, *args)
            sim.Recorder.record = orig_record
            marks["loop"] = now()
            return result

        sim.Recorder.record = first_record
        orig_check_full = vehicle.Vehicle.check_full

        def check_full(self):
            if "loop" in marks:
                record("the loop (all steps after settling)", marks.pop("loop"))
                marks["end"] = now()
            return orig_check_full(self)

        vehicle.Vehicle.check_full = check_full
        orig_run = sim.run

        def run(scenario, progress=None):
            result = orig_run(scenario, progress)
            if "end" in marks:
                record("end of run: history arrays, summaries, metrics", marks.pop("end"))
            if not cached_trim:
                p = marks.get("procedure")
                if p is not None:
                    marks["speeds"] = p.speeds
            return result

        sim.run = timed("sim.run (the simulation, set-up included)", run)
        return marks

    # the run modules are imported by build_parser (see above); patch them after that
    orig_cmd_run = cli.cmd_run
    marks_box = {}

    def cmd_run(args):
        marks_box["marks"] = late_patches()
        return orig_cmd_run(args)

    cli.cmd_run = cmd_run
    # main() binds args.func from the parser's set_defaults(func=cmd_run): rebind there
    orig_build2 = cli.build_parser

    def build_parser2(argv=None):
        parser = orig_build2(argv)
        for action in parser._subparsers._group_actions:
            for name, sub in action.choices.items():
                if name == "run":
                    sub.set_defaults(func=cmd_run)
        return parser

    cli.build_parser = build_parser2
    t_main = now()
    code = cli.main(run_argv)
    w_end, c_end, _ = now()
    ru1 = resource.getrusage(resource.RUSAGE_SELF)
    out = {
        "code": code,
        "stages": stages,
        "main_wall": w_end - t_main[0],
        "probe_wall": w_end - _T0_WALL,
        "probe_cpu": c_end - _T0_CPU,
        "cpu_before_probe": ru0.ru_utime + ru0.ru_stime,
        "cpu_at_end": ru1.ru_utime + ru1.ru_stime,
        "numba": {k: v for k, v in numba_acc.items() if k != "depth"},
        "yaml": {"n": yaml_acc["n"], "wall": yaml_acc["wall"]},
        "yaml_texts": yaml_acc["texts"],
        "t_start_abs": _T0_WALL,  # perf_counter is CLOCK_MONOTONIC: the parent's clock too
    }
    speeds = marks_box.get("marks", {}).get("speeds")
    if speeds:
        out["speeds"] = {k: v for k, v in speeds.items() if isinstance(v, float)}
    out["t_end_abs"] = time.perf_counter()
    out["cpu_at_exit_start"] = sum(resource.getrusage(resource.RUSAGE_SELF)[:2])
    with open(out_json, "w") as fh:
        json.dump(out, fh)
    if os_exit:
        import os

        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)


# --------------------------------------------------------------------------- the parent
def _inside(inner, outer, run) -> bool:
    """True if stage ``inner`` (label, depth) ran inside the top-level stage ``outer`` in
    ``run`` (its record comes before the outer one's and after the previous top-level one's)."""
    stages = run["stages"]
    idx_outer = next((i for i, st in enumerate(stages) if (st[0], st[1]) == outer), None)
    idx_inner = next((i for i, st in enumerate(stages) if (st[0], st[1]) == inner), None)
    if idx_outer is None or idx_inner is None or idx_inner > idx_outer:
        return False
    prev_top = max((i for i, st in enumerate(stages[:idx_outer]) if st[1] == 0), default=-1)
    return idx_inner > prev_top


def main() -> None:
    import argparse
    import json
    import os
    import re
    import statistics
    import subprocess
    import tempfile
    from collections import defaultdict
    from pathlib import Path

    from _benchutil import SMOKE_HELP, load_average, median_spread, run_child

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="processes of each kind (median)")
    ap.add_argument("--skip-importtime", action="store_true")
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    if args.smoke:
        args.runs, args.skip_importtime = 1, True
    py = sys.executable
    script = str(Path(__file__).resolve())
    console = Path(py).parent / "mjroll"
    mjroll_cmd = [str(console)] if console.is_file() else [py, "-m", "mjroll"]
    tmp = Path(tempfile.mkdtemp(prefix="mjroll_whole_"))
    base_env = dict(os.environ)
    blas_vars = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
    # the uncapped variant: a pool per core, as numpy and scipy do when nothing is set
    blas_uncapped = {k: str(os.cpu_count() or 1) for k in blas_vars}
    for k in blas_vars:
        base_env.pop(k, None)  # the baseline: what mjroll's command line does by itself
    print("whole_process: what a whole `mjroll run` process costs")
    print(f"  {py}; {load_average()} (before)")
    print(f"  mjroll command: {' '.join(mjroll_cmd)}; outputs in {tmp}")

    scen = {"paper_fig5": [], "paper_aeo": ["paper_aeo"]}

    def run_cmd(name, extra_env=None):
        env = dict(base_env, **(extra_env or {}))
        return run_child(mjroll_cmd + ["run", "--json", "--out", str(tmp / name)] + scen[name],
                         env=env, stdout=subprocess.PIPE)

    # warm-up: the numba cache and the OS file cache, so that the runs below are steady state
    for name in scen:
        run_cmd(name)

    # ---- 1. whole processes (interleaved, so that a change of load hits all kinds alike)
    kinds = {"python -c pass": lambda: run_child([py, "-c", "pass"], env=base_env)}
    for name in scen:
        kinds[f"mjroll run --json {scen[name][0] if scen[name] else ''}".rstrip()] = (
            lambda n=name: run_cmd(n))
        kinds[f"  same, OPENBLAS/OMP/MKL_NUM_THREADS={blas_uncapped[blas_vars[0]]} ({name})"] = (
            lambda n=name: run_cmd(n, blas_uncapped))
    times = defaultdict(lambda: ([], []))
    summaries = {}
    for _ in range(args.runs):
        for label, fn in kinds.items():
            wall, cpu, done = fn()
            times[label][0].append(wall)
            times[label][1].append(cpu)
            if done.stdout and done.stdout.strip().startswith("{"):
                summaries[label] = json.loads(done.stdout)
    print(f"\n1. Whole processes, {args.runs} each (median, min-max) [s]")
    print("| command | CPU [s] | wall [s] | simulated [s] | RTF by CPU | RTF by wall |")
    print("|---|---|---|---|---|---|")
    for label, (walls, cpus) in times.items():
        s = summaries.get(label)
        sim_t = s.get("simulated_time_s") if s else None
        rtf_c = median_spread([sim_t / c for c in cpus]) + "x" if sim_t else ""
        rtf_w = median_spread([sim_t / w for w in walls]) + "x" if sim_t else ""
        print(f"| {label} | {median_spread(cpus, fmt='{:.3f}')} | "
              f"{median_spread(walls, fmt='{:.3f}')} | {'' if sim_t is None else f'{sim_t:.2f}'}"
              f" | {rtf_c} | {rtf_w} |")

    # ---- 2. breakdown from inside
    def run_probe(name, cached=None, marginal=False, tag="probe", os_exit=False, env=None):
        out = tmp / f"{tag}_{name}.json"
        argv = [py, script, "--probe", str(out)]
        if cached:
            argv += ["--cached-trim", str(cached)]
        if marginal:
            argv += ["--marginal"]
        if os_exit:
            argv += ["--os-exit"]
        argv += ["--", "run", "--json", "--out", str(tmp / f"{tag}_{name}")] + scen[name]
        t_before = time.perf_counter()
        wall, cpu, _ = run_child(argv, env=dict(base_env, **(env or {})))
        t_after = time.perf_counter()
        data = json.loads(out.read_text())
        # start: fork, exec, interpreter start, site; exit: the interpreter's finalisation
        data["start_wall"] = data["t_start_abs"] - t_before
        data["exit_wall"] = t_after - data["t_end_abs"]
        data["exit_cpu"] = cpu - data["cpu_at_exit_start"]
        data["summary"] = json.loads((tmp / f"{tag}_{name}" / "summary.json").read_text())
        data["outer_wall"], data["outer_cpu"] = wall, cpu
        return data

    # a warm-up probe of each; the first also computes the derived speeds served by cut b
    first = run_probe("paper_fig5", tag="warm")
    trim_file = None
    if first.get("speeds"):
        trim_file = tmp / "speeds.json"
        trim_file.write_text(json.dumps(first["speeds"]))
    run_probe("paper_aeo", tag="warm")
    # the baseline probes and every cut's probes interleaved, so that a change of the
    # machine's load hits them alike
    variants = {"blas": {"env": blas_uncapped}, "marginal": {"marginal": True},
                "osexit": {"os_exit": True}}
    if trim_file is not None:
        variants["cached"] = {"cached": trim_file}
    probes = {name: [] for name in scen}
    cut = {k: [] for k in variants}
    aeo_blas = []
    for _ in range(args.runs):
        for name in scen:
            probes[name].append(run_probe(name))
        for k, kw in variants.items():
            cut[k].append(run_probe("paper_fig5", tag=k, **kw))
        aeo_blas.append(run_probe("paper_aeo", tag="blas", env=blas_uncapped))

    def breakdown(name, runs, title):
        labels = []  # (label, depth) in the order first seen
        for r in runs:
            for st in r["stages"]:
                if (st[0], st[1]) not in labels:
                    labels.append((st[0], st[1]))
        # a stage is recorded when it ends: show each under the stage that contains it
        ordered = []
        for key in labels:
            if key[1] == 0:
                ordered.extend(k for k in labels if k[1] > 0 and k not in ordered
                               and _inside(k, key, runs[0]))
                ordered.append(key)
        ordered.extend(k for k in labels if k not in ordered)
        print(f"\n{title}")
        print("| stage | wall [ms] | CPU [ms] | of which numba cache/compile, wall [ms] |")
        print("|---|---|---|---|")

        def col(key, k):
            return [sum(st[k] for st in r["stages"] if (st[0], st[1]) == key) * 1e3
                    for r in runs]

        for key in ordered:
            ind = "· " * key[1]
            print(f"| {ind}{key[0]} | {median_spread(col(key, 2))} | "
                  f"{median_spread(col(key, 3))} | {median_spread(col(key, 4))} |")
        print(f"| interpreter start (fork, exec, init, site; to the first line) | "
              f"{median_spread([r['start_wall'] * 1e3 for r in runs])} | "
              f"{median_spread([r['cpu_before_probe'] * 1e3 for r in runs])} | |")
        print(f"| interpreter exit (finalisation, after main returned) | "
              f"{median_spread([r['exit_wall'] * 1e3 for r in runs])} | "
              f"{median_spread([r['exit_cpu'] * 1e3 for r in runs])} | |")
        other = [(r["outer_wall"] - r["start_wall"] - r["exit_wall"]
                  - sum(st[2] for st in r["stages"] if st[1] == 0)) * 1e3
                 for r in runs]
        print(f"| not in a stage above (cmd_run's own lines, JSON print) | "
              f"{median_spread(other)} | | |")
        print(f"| whole process (outside) | {median_spread([r['outer_wall'] * 1e3 for r in runs])}"
              f" | {median_spread([r['outer_cpu'] * 1e3 for r in runs])} | |")
        nb = runs[0]["numba"]
        print(f"  numba: {nb['hits']} kernel loads from the cache, {nb['misses']} compiles; "
              f"outermost loads {median_spread([r['numba']['wall'] * 1e3 for r in runs])} ms "
              f"wall, {median_spread([r['numba']['cpu'] * 1e3 for r in runs])} ms CPU "
              f"({', '.join(sorted(set(nb['kernels'])))})")
        print(f"  YAML: {runs[0]['yaml']['n']} files parsed, "
              f"{median_spread([r['yaml']['wall'] * 1e3 for r in runs])} ms wall")
        print("  (a stage marked '·' is a part of the next stage with one '·' less below it)")

    print("\n2. Breakdown from inside the process (probe), median (min-max) of "
          f"{args.runs} processes each")
    for name, runs in probes.items():
        breakdown(name, runs, f"mjroll run --json {' '.join(scen[name]) or '(paper_fig5)'}")

    # ---- 4. cuts
    def med(runs, key):
        return statistics.median(r[key] for r in runs)

    def compare(label, base, var):
        bc, vc = med(base, "outer_cpu"), med(var, "outer_cpu")
        bw, vw = med(base, "outer_wall"), med(var, "outer_wall")
        print(f"  {label}: CPU {bc:.3f} -> {vc:.3f} s ({vc - bc:+.3f} s), wall {bw:.3f} -> "
              f"{vw:.3f} s ({vw - bw:+.3f} s)")

    def stage_cpu(runs, key):
        return statistics.median(sum(st[3] for st in r["stages"] if (st[0], st[1]) == key)
                                 for r in runs)

    def stage_deltas(base, var, min_ms=10.0):
        keys = []
        for r in base + var:
            for st in r["stages"]:
                if (st[0], st[1]) not in keys:
                    keys.append((st[0], st[1]))
        rows = [(k[0], stage_cpu(base, k), stage_cpu(var, k)) for k in keys]
        rows.append(("interpreter exit", med(base, "exit_cpu"), med(var, "exit_cpu")))
        for label, b, v in rows:
            if abs(v - b) * 1e3 >= min_ms:
                print(f"       {label}: {b * 1e3:.0f} -> {v * 1e3:.0f} ms CPU")

    print(f"\n4. Cuts (probes interleaved with the baseline probes above, {args.runs} each; "
          "medians)")
    for name in scen:
        base_label = f"mjroll run --json {scen[name][0] if scen[name] else ''}".rstrip()
        cap_label = (f"  same, OPENBLAS/OMP/MKL_NUM_THREADS={blas_uncapped[blas_vars[0]]} "
                     f"({name})")
        c, b = times[base_label], times[cap_label]  # from uncapped (b) to capped (c)
        print(f"  a. BLAS/OpenMP threads {blas_uncapped[blas_vars[0]]} -> 1 ({name}, plain "
              f"processes of table 1): CPU "
              f"{statistics.median(b[1]):.3f} -> {statistics.median(c[1]):.3f} s "
              f"({statistics.median(c[1]) - statistics.median(b[1]):+.3f} s), wall "
              f"{statistics.median(b[0]):.3f} -> {statistics.median(c[0]):.3f} s "
              f"({statistics.median(c[0]) - statistics.median(b[0]):+.3f} s)")
    compare("a. the same cut, paper_fig5 probes", cut["blas"], probes["paper_fig5"])
    print("     where (stages whose median CPU moved by 10 ms or more; the idle OpenBLAS "
          "workers' spinning counts in the process's CPU time):")
    stage_deltas(cut["blas"], probes["paper_fig5"])
    compare("a. the same cut, paper_aeo probes", aeo_blas, probes["paper_aeo"])
    stage_deltas(aeo_blas, probes["paper_aeo"])
    if "cached" in cut:
        keys = ("outcome", "toss_kt", "cto_distance_ft", "time_s")
        same = all(r["summary"].get(k) == probes["paper_fig5"][0]["summary"].get(k)
                   for r in cut["cached"] for k in keys)
        compare("b. TOSS trims served from a per-condition cache (paper_fig5)",
                probes["paper_fig5"], cut["cached"])
        print(f"     the same {', '.join(keys)} as with the trims: {same}; in a sweep the cut "
              "applies to every run at a condition already trimmed, in one process or "
              "(with a cache file) in all")
    label = ("build the parser (argparse, subcommand modules: sweep, render, figures, "
             "optimize, runway)")
    full = [sum(st[2] for st in r["stages"] if st[0] == label) * 1e3
            for r in probes["paper_fig5"]]
    marg = [sum(st[2] for st in r["stages"] if st[0] == label) * 1e3 for r in cut["marginal"]]
    marg_cpu = [sum(st[3] for st in r["stages"] if st[0] == label) * 1e3
                for r in cut["marginal"]]
    import argparse as _ap

    t0 = time.perf_counter()
    for _ in range(20):
        p = _ap.ArgumentParser(prog="mjroll")
        sub = p.add_subparsers(dest="command")
        for cmd in ("run", "validate", "scenarios", "trim", "speeds", "power-curve", "plot",
                    "sweep", "render", "optimize", "figures", "runway"):
            sp = sub.add_parser(cmd)
            for i in range(6):
                sp.add_argument(f"--opt{i}")
    bare_ms = (time.perf_counter() - t0) / 20 * 1e3
    print(f"  c. building the parser takes {median_spread(full)} ms wall in the real order "
          f"(numpy's import included); once run's own imports are done it takes "
          f"{median_spread(marg)} ms wall, {median_spread(marg_cpu)} ms CPU: the other "
          f"subcommands' modules plus argparse ({bare_ms:.1f} ms for a 12-subcommand tree "
          f"alone). Importing those modules only for their own subcommand would save about "
          f"{statistics.median(marg) - bare_ms:.0f} ms wall")
    import yaml

    texts = [t for t in probes["paper_fig5"][0]["yaml_texts"] if t]
    if texts and getattr(yaml, "__with_libyaml__", False):
        def parse_all(loader):
            t0 = time.process_time()
            for t in texts:
                yaml.load(t, Loader=loader)
            return time.process_time() - t0

        py_t = statistics.median(parse_all(yaml.SafeLoader) for _ in range(5))
        c_t = statistics.median(parse_all(yaml.CSafeLoader) for _ in range(5))
        print(f"  d. the {len(texts)} YAML texts a run parses ({sum(map(len, texts)) / 1e3:.0f} "
              f"kB; mjroll.config's loader is a yaml.SafeLoader subclass): "
              f"{py_t * 1e3:.1f} ms CPU with yaml.SafeLoader, {c_t * 1e3:.1f} ms with "
              f"yaml.CSafeLoader (LibYAML), in this process")
    elif texts:
        print("  d. PyYAML here has no LibYAML: the C parser cannot be tried")
    compare("e. no interpreter finalisation (os._exit once the outputs are written and "
            "stdout flushed; paper_fig5)", probes["paper_fig5"], cut["osexit"])
    print(f"     exit: {median_spread([r['exit_wall'] * 1e3 for r in probes['paper_fig5']])} -> "
          f"{median_spread([r['exit_wall'] * 1e3 for r in cut['osexit']])} ms wall, "
          f"{median_spread([r['exit_cpu'] * 1e3 for r in probes['paper_fig5']])} -> "
          f"{median_spread([r['exit_cpu'] * 1e3 for r in cut['osexit']])} ms CPU")

    # ---- 3. importtime
    if not args.skip_importtime:
        print("\n3. python -X importtime, mjroll run --json (paper_fig5): import time by "
              f"top-level package, self times added up, median of {min(args.runs, 3)} runs [ms]")
        groups_runs = []
        for _ in range(min(args.runs, 3)):
            target = [str(console)] if console.is_file() else ["-m", "mjroll"]
            done = subprocess.run([py, "-X", "importtime", *target, "run", "--json", "--out",
                                   str(tmp / "importtime")], capture_output=True, text=True,
                                  env=base_env)
            groups = defaultdict(float)
            for line in done.stderr.splitlines():
                m = re.match(r"import time:\s+(\d+)\s+\|\s+(\d+)\s+\|(\s*)(\S+)", line)
                if not m:
                    continue
                top = m.group(4).split(".")[0]
                if top in sys.stdlib_module_names or top.startswith("_"):
                    top = "(standard library)"
                groups[top] += int(m.group(1)) / 1e3
            groups_runs.append(groups)
        names = set().union(*groups_runs)
        med = {n: statistics.median(g.get(n, 0.0) for g in groups_runs) for n in names}
        total = sum(med.values())
        print("| package | import time [ms] |")
        print("|---|---|")
        for n, v in sorted(med.items(), key=lambda kv: -kv[1])[:14]:
            print(f"| {n} | {v:.1f} |")
        rest = sum(sorted(med.values(), reverse=True)[14:])
        print(f"| (others) | {rest:.1f} |")
        print(f"| all imports | {total:.1f} |")
    print(f"\n  {load_average()} (after)")


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--probe":
        argv = sys.argv[2:]
        out_json = argv.pop(0)
        cached = None
        marginal = os_exit = False
        while argv and argv[0] != "--":
            opt = argv.pop(0)
            if opt == "--cached-trim":
                cached = argv.pop(0)
            elif opt == "--marginal":
                marginal = True
            elif opt == "--os-exit":
                os_exit = True
        probe(out_json, argv[1:], cached, marginal, os_exit)
    else:
        main()
