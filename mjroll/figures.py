"""The paper's Figs. 6-9, and the recognition-time sweep, from mjroll runs (PNG, PDF or SVG, labelled in ft and kt).

[PAPER] = shared/reference/roll_on_takeoff_paper.md, section V.

Fig. 6
    V_LO = 45 kt (< TOSS), CDP 40-140 ft in 20-ft steps: minimum wheel height and true
    airspeed against distance, the CTO points marked (:func:`mjroll.plots.plot_trajectories`).
Fig. 7
    V_LO = 65 kt (>= TOSS), CDP 20, 40 and 60 ft.
Fig. 8
    V_LO = 65 and 70 kt, CDP 20 ft.
Fig. 9
    Optimal CTO distance and CDP height against liftoff speed, 30-75 kt in 5-kt steps
    (:func:`mjroll.optimize.optimize_liftoff_speed`, drawn with
    :func:`mjroll.plots.plot_optimum`), or a given optimisation result.

Method: every trajectory is one :func:`mjroll.optimize.cto_run` of the base scenario with
V_LO and H_CDP overridden; the runs of Figs. 6-8 are distinct (the 65-kt, 20-ft run is
shared by Figs. 7 and 8) and flown on one process pool. A run that ends in a named failure
is drawn with its outcome in the legend and no CTO mark. Nothing is tuned or smoothed.

Recognition sweep
    The base scenario's continued takeoff with the recognition time 0-2 s in 0.1-s steps
    (:func:`recognition_figure`): CTO, lowest height and rotor speed, who limits a failure.

Files: ``fig6_cdp_45kt``, ``fig7_cdp_65kt``, ``fig8_liftoff_speed``, ``fig9_optimum`` and
``recognition_sweep`` with
the extension of the format asked for (``--format png|pdf|svg``, default png), each written
atomically (:mod:`mjroll.outputs`); the output folder is checked before any run starts.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from mjroll import outputs, units
from mjroll.optimize import (
    _scenario_path, cto_run, map_jobs, optimize_liftoff_speed, OptimizeError, scenario_toss,
)
from mjroll.plots import FIGURE_FORMATS, plot_optimum, plot_trajectories

__all__ = ["FIGURE_RUNS", "FIG9_SPEEDS_KT", "make_figures", "optimum_from_json",
           "recognition_figure"]

FT, KT = units.FT, units.KT

FIGURE_RUNS = {
    "fig6": ("Fig. 6: liftoff speed 45 kt, CDP 40-140 ft",
             [(45.0, h) for h in (40.0, 60.0, 80.0, 100.0, 120.0, 140.0)]),
    "fig7": ("Fig. 7: liftoff speed 65 kt, CDP 20, 40, 60 ft",
             [(65.0, 20.0), (65.0, 40.0), (65.0, 60.0)]),
    "fig8": ("Fig. 8: liftoff speeds 65 and 70 kt, CDP 20 ft",
             [(65.0, 20.0), (70.0, 20.0)]),
}
"""Figure -> (title, [(liftoff speed [kt], CDP height [ft]), ...]) for Figs. 6-8."""

FIG9_SPEEDS_KT = tuple(float(v) for v in range(30, 76, 5))
"""[kt] liftoff speeds of Fig. 9."""


def _history_job(args):
    base, v, h = args
    return cto_run(base, v, h, keep_history=True)


def _label(v_kt, h_ft, run, by):
    text = f"CDP {h_ft:g} ft" if by == "cdp" else f"V_LO {v_kt:g} kt"
    if not run["success"]:
        text += f" ({run['outcome']})"
    return text


def optimum_from_json(path) -> dict:
    """Read ``mjroll optimize --json`` output (ft, kt) back into SI points for Fig. 9.

    Parameters
    ----------
    path : str or os.PathLike
        The JSON file.

    Returns
    -------
    dict
        ``{"points": [{liftoff_speed, optimal_cdp_height, cto_distance, status}], "toss"}``
        in SI (None where the file has null).

    Raises
    ------
    OptimizeError
        When the file is missing or is not such an output.
    """
    p = Path(path)
    try:
        data = json.loads(p.read_text())
        points = []
        for q in data["points"]:
            def si(key, unit):
                value = q.get(key)
                return None if value is None else float(value) * unit
            points.append({"liftoff_speed": si("liftoff_speed_kt", KT),
                           "optimal_cdp_height": si("optimal_cdp_height_ft", FT),
                           "cto_distance": si("cto_distance_ft", FT),
                           "status": str(q.get("status", "ok"))})
        toss = data.get("toss_kt")
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise OptimizeError(f"{p}: not a 'mjroll optimize --json' output "
                            f"({type(err).__name__}: {err})") from None
    return {"points": points, "toss": None if toss is None else float(toss) * KT}


FIGURE_NAMES = {"fig6": "fig6_cdp_45kt", "fig7": "fig7_cdp_65kt",
                "fig8": "fig8_liftoff_speed", "fig9": "fig9_optimum",
                "recognition": "recognition_sweep"}
"""Figure -> file name without its extension."""


def _figure_path(out: Path, key: str, fmt: str) -> Path:
    return out / f"{FIGURE_NAMES[key]}.{fmt}"


def make_figures(out_dir, *, workers=None, base_scenario="paper_fig5", optimum=None,
                 fig9_speeds_kt=FIG9_SPEEDS_KT, progress=False, fmt="png") -> list[Path]:
    """Write the paper's Figs. 6, 7, 8 and 9 and the recognition sweep into ``out_dir``.

    Parameters
    ----------
    out_dir : str or os.PathLike
        Output folder (created).
    workers : int, optional
        Processes of the pool (default: all cores); 1 runs in this process.
    base_scenario : str, os.PathLike or mjroll.config.Scenario
        The continued-takeoff scenario (default: the built-in ``paper_fig5``).
    optimum : dict, optional
        An :func:`mjroll.optimize.optimize_liftoff_speed` result (or
        :func:`optimum_from_json` of its JSON) to draw as Fig. 9 instead of running the
        optimisation.
    fig9_speeds_kt : sequence of float
        [kt] liftoff speeds of Fig. 9 when it is computed.
    progress : bool
        Progress lines on stderr.
    fmt : str
        ``"png"``, ``"pdf"`` or ``"svg"``.

    Returns
    -------
    list of pathlib.Path
        ``fig6_cdp_45kt.FMT``, ``fig7_cdp_65kt.FMT``, ``fig8_liftoff_speed.FMT``,
        ``fig9_optimum.FMT``, ``recognition_sweep.FMT``.

    Raises
    ------
    mjroll.outputs.OutputError
        Unknown ``fmt``, or an output folder that cannot be used (before any run).
    """
    if f".{fmt}" not in FIGURE_FORMATS:
        raise outputs.OutputError(f"--format {fmt}", "unsupported format; allowed: "
                                  + ", ".join(f[1:] for f in FIGURE_FORMATS))
    out = outputs.prepare_dir(out_dir)
    base = base_scenario if not isinstance(base_scenario, (str, os.PathLike)) else str(
        _scenario_path(base_scenario))
    toss = scenario_toss(base)
    pairs = []
    for _title, runs in FIGURE_RUNS.values():
        for pair in runs:
            if pair not in pairs:
                pairs.append(pair)
    results = map_jobs(_history_job, [(base, v * KT, h * FT) for v, h in pairs],
                       workers=workers)
    by_pair = dict(zip(pairs, results))
    paths = []
    for key, (title, runs) in FIGURE_RUNS.items():
        by = "speed" if key == "fig8" else "cdp"
        plot_runs = [{"label": _label(v, h, by_pair[(v, h)], by),
                      "history": by_pair[(v, h)]["history"],
                      "cto_distance": by_pair[(v, h)]["cto_distance"]} for v, h in runs]
        paths.append(plot_trajectories(plot_runs, _figure_path(out, key, fmt), title=title,
                                       toss=toss))
    if optimum is None:
        optimum = optimize_liftoff_speed(base, [v * KT for v in fig9_speeds_kt],
                                         workers=workers, progress=progress)
    paths.append(plot_optimum(optimum["points"], _figure_path(out, "fig9", fmt),
                              toss=optimum.get("toss") or toss))
    paths.append(recognition_figure(base, _figure_path(out, "recognition", fmt),
                                    workers=workers))
    return paths


def recognition_figure(base, path, *, workers=None):
    """The recognition-time sweep of the base scenario's continued takeoff, 0-2 s in 0.1-s
    steps (:func:`mjroll.recognition.recognition_sweep`), drawn at ``path``."""
    from mjroll import config
    from mjroll.aircraft_data import load_aircraft_data
    from mjroll.plots import plot_recognition_sweep
    from mjroll.recognition import recognition_sweep
    from mjroll.vehicles import vehicle_spec

    if isinstance(base, (str, os.PathLike)):
        scenario = config.load_scenario(base)
    else:
        scenario, base = base, base.source
    points = recognition_sweep(base, workers=workers)
    p, v = scenario.procedure, scenario.vehicle
    floor = load_aircraft_data(vehicle_spec(v.model).force_data).drive.min_rotor_speed_pct * 0.01
    title = (f"Recognition time: {v.model}, {v.gross_weight / units.LB:,.0f} lb, "
             f"V_LO {p.liftoff_speed / KT:g} kt, CDP {p.cdp_height / FT:g} ft, failure at the "
             f"CDP")
    return plot_recognition_sweep(points, path, floor=floor, title=title)


