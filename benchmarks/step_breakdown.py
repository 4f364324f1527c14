"""Per-step cost table of one ``paper_fig5`` run in the compiled loop (:func:`mjroll.loop.fly`).

The loop is one numba function that calls, every 4-ms physics step: the paper pilot (a numba
``cfunc``, every other step at 125 Hz), the rotor/fuselage/engine force kernel, the gear
pre-step, MuJoCo's ``mj_step`` (through its C entry point), the post-step checks, the
observation, the phase logic and the Category A checks, and the history row at 50 Hz. No
Python runs between steps, so the items cannot be timed from inside; instead:

1. ``--runs`` whole runs of :func:`mjroll.sim.run` (CPU time, ``time.process_time``): the
   total per step and the real-time factor, with the set-up (vehicle, trims, settling)
   measured separately as the time of :class:`mjroll.sim.Simulation` construction.
2. Each item is timed alone, ``--calls`` times in a compiled loop, on the run's own packed
   arguments at two states of the same run (the ground roll at 20 s and the climb after the
   engine failure at 50 s, paused with :meth:`Simulation.advance`): the median of the two
   states is reported. ``mj_step`` is timed the same way (it integrates from the paused
   state with the forces frozen, restored every second of simulated time).
3. The sum of the items is compared with the measured total: the difference is the loop
   glue (branching, the contact scan) and cache effects between the items.

Usage::

    python benchmarks/step_breakdown.py [--runs 3] [--calls 20000] [--set KEY=VALUE ...]

The machine is shared; the load average is printed before and after.
"""

from __future__ import annotations

import argparse
import statistics
import time

import mujoco
import numpy as np

from mjroll import loop, sim
from mjroll._jit import njit
from mjroll.config import builtin_scenario_path, load_scenario
from mjroll.engine import engine_step  # noqa: F401  (documented: inside flight_forces)
from mjroll.flight import flight_forces, flight_observe
from mjroll.phases import phases_update
from mjroll.history import record_row
from mjroll.gear_kernel import post_step, pre_step

from _benchutil import SMOKE_HELP, load_average, machine_line


@njit
def _t_forces(n, forces):
    for _ in range(n):
        flight_forces(*forces)


@njit
def _t_pre(n, pre):
    for _ in range(n):
        pre_step(*pre)


@njit
def _t_post(n, warning_number, total, post_rest):
    for _ in range(n):
        post_step(warning_number, total, *post_rest)


@njit
def _t_mj(n, fn, model, data):
    for _ in range(n):
        loop.mj_step_call(fn, model, data)


@njit
def _t_observe(n, obs, t, x0, y0, observe_rest):
    for _ in range(n):
        flight_observe(obs, t, x0, y0, *observe_rest)


@njit
def _t_phases_checks(n, plan, ps, obs, cmd, ck, cs, t, rec0, rec4, landing_peak):
    for _ in range(n):
        phases_update(plan, ps, obs, cmd)
        loop.checks(ck, cs, plan, ps, obs, cmd, t, True, False, rec0, rec4, landing_peak)


@njit
def _t_pilot(n, fn, gp, gs, obs, cmd, ctl):
    for _ in range(n):
        loop.pilot_call(fn, gp, gs, obs, cmd, ctl)


@njit
def _t_record(n, row, t, qpos, qvel, rec):
    for _ in range(n):
        record_row(row, t, qpos, qvel, 0.0, rec[0], rec[1])


@njit
def _t_contact(n, geom_xpos, geom_xmat, crash, crash_size):
    for _ in range(n):
        loop.airframe_contact(geom_xpos, geom_xmat, crash, crash_size)


def _cpu(f, *args):
    t = time.process_time()
    f(*args)
    return time.process_time() - t


def items_at(scenario, t_pause, calls):
    """us per call of each loop item at the state of ``scenario`` paused at ``t_pause`` s."""
    s = sim.Simulation(scenario)
    s.advance(until=t_pause)
    p = s.procedure
    rs = p.run_state
    li, lf, mj, pre, post_rest, forces, observe_rest = (rs.li, rs.lf, rs.mj, rs.pre,
                                                        rs.post_rest, rs.forces, rs.observe_rest)
    plan, ps, cmd, obs, ctl, ck, cs, gp, gs = (rs.plan, rs.ps, rs.cmd, rs.obs, rs.ctl, rs.ck,
                                               rs.cs, rs.gp, rs.gs)
    hist, crash, crash_size = rs.hist, rs.crash, rs.crash_size
    rec = (rs.rec_ground, rs.rec_flight)
    sensordata, touch = rs.sensordata, rs.touch_adr
    qpos, qvel, geom_xpos, geom_xmat, warning_number = mj
    m, d = s.vehicle.model, s.vehicle.data
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS | mujoco.mjtState.mjSTATE_XFRC_APPLIED
    state = np.empty(mujoco.mj_stateSize(m, spec))
    mujoco.mj_getState(m, d, state, spec)
    t = float(lf[loop.LF_TIME] - lf[loop.LF_T0])
    row = np.empty(hist.shape[1])
    n_total = calls
    out = {}
    # warm the compiled timing loops once (compilation is not timed)
    for f, a in ((_t_forces, (1, forces)), (_t_pre, (1, pre)),
                 (_t_post, (1, warning_number, li[loop.LI_WARN_TOTAL], post_rest)),
                 (_t_observe, (1, obs, t, lf[loop.LF_X0], lf[loop.LF_Y0], observe_rest)),
                 (_t_record, (1, row, t, qpos, qvel, rec)),
                 (_t_contact, (1, geom_xpos, geom_xmat, crash, crash_size))):
        f(*a)
    mujoco.mj_setState(m, d, state, spec)
    out["force kernel (rotors, fuselage, engine, rotor speed)"] = _cpu(_t_forces, n_total, forces)
    mujoco.mj_setState(m, d, state, spec)
    out["gear pre-step (struts, brakes)"] = _cpu(_t_pre, n_total, pre)
    # mj_step: from the paused state, forces frozen, restored every second (250 steps)
    _t_mj(1, li[loop.LI_MJ_STEP], li[loop.LI_MODEL], li[loop.LI_DATA])
    block, done, cost = 250, 0, 0.0
    while done < n_total:
        mujoco.mj_setState(m, d, state, spec)
        cost += _cpu(_t_mj, block, li[loop.LI_MJ_STEP], li[loop.LI_MODEL], li[loop.LI_DATA])
        done += block
    out["mj_step (MuJoCo, Euler)"] = cost * n_total / done
    mujoco.mj_setState(m, d, state, spec)
    mujoco.mj_forward(m, d)
    out["post-step checks"] = _cpu(_t_post, n_total, warning_number,
                                   li[loop.LI_WARN_TOTAL], post_rest)
    out["observation"] = _cpu(_t_observe, n_total, obs, t, lf[loop.LF_X0], lf[loop.LF_Y0],
                              observe_rest)
    if li[loop.LI_EXTERNAL] == 0:
        gs0 = gs.copy()
        _t_pilot(1, li[loop.LI_PILOT], gp, gs, obs, cmd, ctl)
        # at 125 Hz: half the steps
        out["paper pilot (cfunc, every other step)"] = 0.5 * _cpu(
            _t_pilot, n_total, li[loop.LI_PILOT], gp, gs, obs, cmd, ctl)
        gs[:] = gs0
    plan0, ps0, ck0, cs0 = plan.copy(), ps.copy(), ck.copy(), cs.copy()
    peak = rs.landing_peak.copy()
    _t_phases_checks(1, plan, ps, obs, cmd, ck, cs, t, sensordata, touch, peak)
    out["phase logic and Category A checks"] = _cpu(_t_phases_checks, n_total, plan, ps, obs,
                                                    cmd, ck, cs, t, sensordata, touch, peak)
    plan[:], ps[:], ck[:], cs[:] = plan0, ps0, ck0, cs0
    every = int(li[loop.LI_EVERY])
    out[f"history row (every {every} steps)"] = _cpu(
        _t_record, n_total, row, t, qpos, qvel, rec) / every
    out["airframe contact scan"] = _cpu(_t_contact, n_total, geom_xpos, geom_xmat, crash,
                                        crash_size)
    return {k: 1e6 * v / n_total for k, v in out.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--calls", type=int, default=20000)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--smoke", action="store_true", help=SMOKE_HELP)
    args = ap.parse_args()
    if args.smoke:
        args.runs, args.calls = 1, 200
    print(machine_line())
    print("load average before:", load_average())
    scenario = load_scenario(builtin_scenario_path("paper_fig5"), overrides=args.set)
    sim.run(scenario)      # warm: numba caches, trims
    totals, setups, steps, simulated = [], [], 0, 0.0
    for _ in range(args.runs):
        t = time.process_time()
        s = sim.Simulation(scenario)
        setups.append(time.process_time() - t)
        s.advance()
        totals.append(time.process_time() - t)
        res = s.result()
        steps = s.steps
        dt = s.vehicle.timestep
        # what was stepped, not the takeoff's own clock at its end point
        simulated = steps * dt
        takeoff_time = float(res.summary.get("time", s.time))
    per_step_total = 1e6 * statistics.median(totals) / steps
    setup = statistics.median(setups)
    per_step_loop = 1e6 * (statistics.median(totals) - setup) / steps
    states = [items_at(scenario, 20.0, args.calls), items_at(scenario, 50.0, args.calls)]
    items = {k: statistics.median([st[k] for st in states]) for k in states[0]}
    print(f"\npaper_fig5: {steps} steps of {dt * 1e3:g} ms ({simulated:.1f} s stepped; "
          f"the takeoff's end point is at {takeoff_time:.1f} s), {args.runs} runs, "
          f"CPU time")
    print(f"  whole run (Simulation + advance): {statistics.median(totals):.3f} s CPU, "
          f"{simulated / statistics.median(totals):.0f}x real time")
    print(f"  loop only: {simulated / (statistics.median(totals) - setup):.0f}x real time\n")
    print("| item | us/step | ground roll 20 s | climb 50 s |")
    print("|---|---|---|---|")
    for k, v in items.items():
        print(f"| {k} | {v:.2f} | {states[0][k]:.2f} | {states[1][k]:.2f} |")
    total_items = sum(items.values())
    print(f"| sum of the items | {total_items:.2f} | | |")
    print(f"| loop glue and cache effects (loop - sum) | {per_step_loop - total_items:.2f} | | |")
    print(f"| set-up (vehicle, trims, settle) spread over the steps | "
          f"{1e6 * setup / steps:.2f} | | |")
    print(f"| **total per step** | **{per_step_total:.2f}** | | |")
    print(f"\nset-up: {1e3 * setup:.0f} ms CPU per run")
    print("load average after:", load_average())


if __name__ == "__main__":
    main()
