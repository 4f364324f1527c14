"""The shortest ground roll to TOSS the aircraft allows within P_GR: the bound of Fig. 9's
TOSS branch.

The paper's Fig. 9 has a second minimum at TOSS (liftoff at TOSS, the CDP at 35 ft) of about
3500 ft, as long as its minimum below TOSS. With a liftoff at TOSS almost all of that distance
is the ground roll, and the ground roll is technique: how far forward the pilot tilts the
disc at the ground-roll torque P_GR. The paper pilot's technique (its gains file,
``longitudinal.ground_*``) is one answer; this module finds the shortest the aircraft allows,
so that the output can say whether the aircraft or the technique sets the TOSS branch.

The search flies the TOSS-branch continued takeoff (``V_LO = TOSS``, ``H_CDP = 35 ft``) with
the paper pilot's ``track_v_lo`` ground roll, varying the two things a pilot chooses there:

- ``ground_speed_tilt_max``: the furthest forward the disc goes (the forward force at P_GR is
  the thrust times the sine of the tilt, so it is what shortens the roll), on a grid up to the
  stick's forward stop;
- how briskly the stick goes forward and eases as V_LO nears: the speed-error gains
  ``ground_speed_kp``, ``ground_speed_ki`` scaled together by the factors of ``gain_factors``.

A candidate counts only if the roll stays within the physical bound the issue names: every
tyre loaded on every ground-roll sample (the weight still on the wheels, the tail wheel down),
the torque within P_GR (plus :data:`TORQUE_TOLERANCE`) on every ground-roll sample, and the
takeoff a success by every FAR 29 check of the run (a liftoff within the procedure's 3 kt of
V_LO, TOSS held after the end). The answer is the shortest CTO of the feasible candidates,
with the tilt where the next one up fails and why (:func:`toss_branch_bound`).

Technique values only are varied: the aircraft (rotor, gear, engines, P_GR, the weight) is the
scenario's.
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

import numpy as np
import yaml

from mjroll import config, units, yamlio
from mjroll.executor import map_jobs
from mjroll.layout import history_wheels
from mjroll.runnable import pilot_gains_file
from mjroll.vehicles import vehicle_spec

__all__ = ["TORQUE_TOLERANCE", "DEFAULT_TILTS", "DEFAULT_GAIN_FACTORS", "candidate_run",
           "toss_branch_bound", "roll_checks"]

FT, KT, DEG = units.FT, units.KT, units.DEG

TORQUE_TOLERANCE = 0.005
"""[-] torque fraction above P_GR a ground-roll sample may show and still be "within P_GR"
(the collective loop's overshoot of half a percent; the paper's Fig. 5b holds 50 %)."""
DEFAULT_TILTS = tuple(float(t) for t in range(6, 19, 2))
"""[deg] the furthest forward disc tilts tried (6 deg is the paper pilot's)."""
DEFAULT_GAIN_FACTORS = (1.0, 3.0, 6.0)
"""Factors on the paper pilot's ground-roll speed gains tried with each tilt."""


def roll_checks(history, ground_roll_torque) -> dict:
    """The ground roll's physical bound on a run's history: ``min_tire_load`` [N] (the least
    load on any tyre over the ground-roll samples), ``max_torque`` [-] (the most torque
    there), ``on_wheels`` and ``within_torque`` (bool)."""
    roll = np.asarray(history["phase"]) == "ground_roll"
    if not np.any(roll):
        return {"min_tire_load": math.nan, "max_torque": math.nan, "on_wheels": False,
                "within_torque": False}
    loads = [np.asarray(history[f"tire_load_{w}"])[roll] for w in history_wheels(history)]
    min_load = float(min(np.min(x) for x in loads))
    max_torque = float(np.max(np.asarray(history["torque"])[roll]))
    return {"min_tire_load": min_load, "max_torque": max_torque, "on_wheels": min_load > 0.0,
            "within_torque": max_torque <= ground_roll_torque + TORQUE_TOLERANCE}


def _gains_variant(gains_path, tilt, factor, folder) -> str:
    """A copy of the gains file with the ground-roll technique set: ``track_v_lo``, the disc
    at most ``tilt`` [deg] forward, the speed-error gains times ``factor``."""
    raw = yamlio.read_yaml(Path(gains_path), str(gains_path), ValueError)
    lo = raw["longitudinal"]
    lo["ground_technique"] = "track_v_lo"
    lo["ground_speed_tilt_max_deg"] = float(tilt)
    lo["ground_disc_tilt_max_deg"] = max(float(tilt), float(lo["ground_disc_tilt_max_deg"]))
    lo["ground_speed_kp"] = float(lo["ground_speed_kp"]) * factor
    lo["ground_speed_ki"] = float(lo["ground_speed_ki"]) * factor
    path = Path(folder) / f"gains_tilt{tilt:g}_x{factor:g}.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return str(path)


def candidate_run(args) -> dict:
    """Fly one candidate (a picklable job): ``(scenario_path, overrides, gains_path, tilt_deg,
    factor)``. Returns the run's figures and its :func:`roll_checks`."""
    from mjroll import sim

    path, overrides, gains, tilt, factor = args
    scenario = config.load_scenario(path, overrides=[*overrides, f"pilot.gains_file={gains}"])
    result = sim.run(scenario)
    s = result.summary
    p = scenario.procedure
    checks = roll_checks(result.history, p.ground_roll_torque)
    return {"tilt_deg": tilt, "gain_factor": factor, "outcome": result.outcome,
            "reason": s.get("reason", ""), "cto_distance": s.get("cto_distance"),
            "liftoff_distance": s.get("liftoff_distance"),
            "liftoff_speed_reached": s.get("liftoff_speed_reached"), **checks,
            "feasible": result.outcome == "success" and checks["on_wheels"]
            and checks["within_torque"]}


def toss_branch_bound(base_scenario, *, tilts_deg=DEFAULT_TILTS,
                      gain_factors=DEFAULT_GAIN_FACTORS, workers=None) -> dict:
    """The shortest TOSS-branch CTO the aircraft allows within P_GR (module docstring).

    Parameters
    ----------
    base_scenario : str or os.PathLike
        A ``continued_takeoff`` scenario flown by the paper pilot (file or built-in name); its
        liftoff speed becomes its TOSS and its CDP 35 ft.
    tilts_deg, gain_factors : sequences of float
        The candidates (:data:`DEFAULT_TILTS`, :data:`DEFAULT_GAIN_FACTORS`).
    workers : int, optional
        Processes (:func:`mjroll.executor.map_jobs`).

    Returns
    -------
    dict
        SI: ``toss`` [m/s]; ``paper`` (the paper pilot's own technique at TOSS: a candidate
        dict of :func:`candidate_run`); ``best`` (the feasible candidate with the shortest
        CTO, or None); ``candidates`` (all, in grid order); ``limit`` (str: why pushing
        further fails: the first infeasible candidate beyond the best, by tilt and then gains,
        and its reason; or that the grid ends).
    """
    from mjroll import optimize

    path = str(optimize._scenario_path(base_scenario))
    toss = optimize.scenario_toss(path)
    if not math.isfinite(toss):
        raise ValueError(f"{path}: the aircraft has no TOSS at this condition: there is no "
                         f"TOSS branch")
    scenario = config.load_scenario(path)
    gains = pilot_gains_file(scenario, vehicle_spec(scenario.vehicle.model))
    overrides = [f"procedure.liftoff_speed_kt={toss / KT:.10g}", "procedure.cdp_height_ft=35"]
    with tempfile.TemporaryDirectory(prefix="mjroll_bound_") as folder:
        jobs = [(path, overrides, str(gains), None, None)]
        for tilt in tilts_deg:
            for factor in gain_factors:
                jobs.append((path, overrides, _gains_variant(gains, tilt, factor, folder),
                             float(tilt), float(factor)))
        runs = map_jobs(candidate_run, jobs, workers=workers)
    paper, candidates = runs[0], runs[1:]
    feasible = [c for c in candidates if c["feasible"]]
    best = min(feasible, key=lambda c: c["cto_distance"]) if feasible else None
    limit = "the grid of tilts and gains ends there: the bound may be shorter still"
    if best is not None:
        failing = [c for c in candidates if not c["feasible"]
                   and (c["tilt_deg"], c["gain_factor"]) > (best["tilt_deg"], best["gain_factor"])]
        if failing:
            first = min(failing, key=lambda c: (c["tilt_deg"], c["gain_factor"]))
            limit = (f"pushing further fails: tilt {first['tilt_deg']:g} deg, gains "
                     f"x{first['gain_factor']:g}: {_why(first)}")
    return {"toss": toss, "paper": paper, "best": best, "candidates": candidates,
            "limit": limit}


def _why(c) -> str:
    if c["outcome"] != "success":
        return f"{c['outcome']} ({c['reason']})"
    if not c["on_wheels"]:
        return f"a tyre left the runway in the roll (least load {c['min_tire_load']:.0f} N)"
    return (f"the torque reached {100 * c['max_torque']:.1f} %, above P_GR")


def report(result) -> str:
    """The bound as text lines (ft, kt, deg at the edge)."""
    paper, best = result["paper"], result["best"]
    lines = [f"TOSS branch: liftoff at TOSS {result['toss'] / KT:.1f} kt, CDP 35 ft"]

    def row(label, c):
        def ft(v):
            return "-" if v is None else f"{v / FT:.0f} ft"

        return (f"  {label:34s} {c['outcome']:14s} CTO {ft(c['cto_distance'])}, liftoff "
                f"{ft(c['liftoff_distance'])}, least tyre load {c['min_tire_load']:.0f} N, "
                f"most torque {100 * c['max_torque']:.1f} %")

    lines.append(row("the paper pilot's technique", paper))
    if best is None:
        lines.append("  no candidate kept the wheels on the runway within P_GR and succeeded")
    else:
        lines.append(row(f"shortest: tilt {best['tilt_deg']:g} deg, gains x{best['gain_factor']:g}",
                         best))
    lines.append(f"  limit above it: {result['limit']}")
    return "\n".join(lines)


if __name__ == "__main__":  # python -m mjroll.ground_roll_bound [SCENARIO]
    import sys

    print(report(toss_branch_bound(sys.argv[1] if len(sys.argv) > 1 else "paper_fig5")))
