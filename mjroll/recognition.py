"""The recognition-time sweep: what the pilot's recognition time does to a continued takeoff.

FAR 29.55(c) puts the recognition time inside the decision point; a Category A answer is
given for one value (1 s by default). :func:`recognition_sweep` flies one scenario's
continued takeoff (its failure point and CDP as they are) for each recognition time and
reports, per time, the outcome, the CTO distance, the lowest wheel height, the lowest rotor
speed, the rotor speed at the recognition instant, and for a failed run who limits it: the
aircraft (the rotor below the floor with the controls still held, so no technique could have
saved it) or the technique (the run's own ``failure_limited_by``,
``mjroll.procedures.Takeoff.rotor_speed_limit``). :func:`mjroll.plots.plot_recognition_sweep` draws it; ``mjroll figures`` writes it
for the paper case (``recognition_sweep``).
"""

from __future__ import annotations

from mjroll import config
from mjroll.executor import map_jobs

__all__ = ["RECOGNITION_TIMES_S", "recognition_run", "recognition_sweep"]

RECOGNITION_TIMES_S = tuple(round(0.1 * i, 1) for i in range(21))
"""[s] the sweep's recognition times: 0 to 2 s in 0.1-s steps."""


def recognition_run(args) -> dict:
    """One point of the sweep (a picklable job): ``(scenario_path, overrides, time_s)``."""
    from mjroll import sim

    path, overrides, t = args
    scenario = config.load_scenario(path, overrides=[
        *overrides, f"engine_failure.recognition_time_s={t:.10g}"])
    result = sim.run(scenario)
    s = result.summary
    reason = s.get("reason") or ""
    return {"recognition_time": float(t), "outcome": result.outcome, "reason": reason,
            "cto_distance": s.get("cto_distance"), "min_wheel_height": s.get("min_wheel_height"),
            "min_rotor_speed": s.get("min_rotor_speed"),
            "rotor_speed_at_recognition": s.get("recognition_rotor_speed"),
            "limited_by": s.get("failure_limited_by")}


def recognition_sweep(base_scenario="paper_fig5", times_s=RECOGNITION_TIMES_S, *,
                      overrides=(), workers=None) -> list[dict]:
    """The scenario flown at each recognition time ``times_s`` [s] (module docstring).

    Parameters
    ----------
    base_scenario : str or os.PathLike
        A continued or Category A takeoff scenario (file or built-in name).
    times_s : sequence of float
        [s] recognition times (:data:`RECOGNITION_TIMES_S`).
    overrides : sequence of str
        ``--set`` overrides applied to every run.
    workers : int, optional
        Processes (:func:`mjroll.executor.map_jobs`).

    Returns
    -------
    list of dict
        One per time, SI: ``recognition_time`` [s], ``outcome``, ``reason``, ``cto_distance``
        [m] (None unless a success), ``min_wheel_height`` [m], ``min_rotor_speed`` [-],
        ``rotor_speed_at_recognition`` [-] (None if the run ended before it),
        ``limited_by`` (the run's ``failure_limited_by``: ``"aircraft"`` or ``"technique"``,
        None when it does not say: :meth:`mjroll.procedures.Takeoff.rotor_speed_limit`).
    """
    from mjroll.optimize import _scenario_path

    path = str(_scenario_path(base_scenario))
    jobs = [(path, list(overrides), float(t)) for t in times_s]
    return map_jobs(recognition_run, jobs, workers=workers)

