"""The chart's report: a condition's row in ft, kt, lb and degC, the CSV, the
maximum-weight table, the JSON document, the HTML page and the files of ``--out DIR``.

Part of :mod:`mjroll.chart`.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import mjroll
from mjroll import atmosphere, chart_plots, outputs, units
from mjroll.chart_spec import (
    _num, _r, ChartSpec, Condition, CSV_FILE, FIGURES, HTML_FILE, JSON_FILE, JSONL_FILE, Search,
    STATUSES,
)
from mjroll.outputs import json_safe

__all__ = ["condition_for_output", "CSV_COLUMNS", "csv_text", "fingerprint",
           "default_runway_lengths", "max_weight_table", "MAX_WEIGHT_STATUSES", "chart_document",
           "STATUS_TEXT", "write_outputs"]

FT, KT = units.FT, units.KT


def _ft(x):
    return None if x is None else float(x) / FT


def _kt(x):
    return None if x is None else float(x) / KT


def condition_for_output(condition: Condition, res: dict, scenario=None) -> dict:
    """One condition of the ``--json`` output (lb, ft, kt, degC, % torque)."""
    alt = condition.pressure_altitude_ft * FT
    kind, value = condition.temperature
    isa = atmosphere.isa_temperature(alt)
    temp = isa + value if kind == "isa_deviation" else value + units.ZERO_CELSIUS
    air = atmosphere.atmosphere(alt, temp)
    low = res["lowest_cto"]
    out = {
        "gross_weight_lb": condition.gross_weight_lb,
        "pressure_altitude_ft": condition.pressure_altitude_ft,
        "oat_c": _r(temp - units.ZERO_CELSIUS), "isa_deviation_c": _r(temp - isa),
        "density_altitude_ft": _r(air.density_altitude / FT, 1),
        "wind_kt": condition.wind_kt,
        "toss_kt": _kt(res["toss"]), "v_min_kt": _kt(res["v_min"]), "v_y_kt": _kt(res["v_y"]),
        "takeoff_torque_available_pct": res["takeoff_torque_available_pct"],
        "oei_torque_available_pct": res["oei_torque_available_pct"],
        "optimal_liftoff_speed_kt": _kt(res["optimal_liftoff_speed"]),
        "optimal_cdp_height_ft": _ft(res["optimal_cdp_height"]),
        "required_runway_ft": _ft(res["required_runway"]),
        "rto_distance_ft": _ft(res["rto_distance"]),
        "cto_distance_ft": _ft(res["cto_distance"]),
        "critical_case": res["critical_case"], "limited_by": res["limited_by"],
        "status": res["status"],
        "lowest_cto_liftoff_speed_kt": _kt(low["liftoff_speed"]),
        "lowest_cto_cdp_height_ft": _ft(low["cdp_height"]),
        "lowest_cto_distance_ft": _ft(low["cto_distance"]),
        "lowest_cto_status": low["status"], "lowest_cto_regime": low["regime"],
        "takeoffs_flown": res["takeoffs_flown"], "notes": list(res["notes"]),
        "speeds": [{"liftoff_speed_kt": _kt(r["liftoff_speed"]),
                    "optimal_cdp_height_ft": _ft(r["optimal_cdp_height"]),
                    "required_runway_ft": _ft(r["required_runway"]),
                    "rto_distance_ft": _ft(r["rto_distance"]),
                    "cto_distance_ft": _ft(r["cto_distance"]), "limited_by": r["limited_by"],
                    "status": r["status"]} for r in res["runway_speeds"]],
        "cto_speeds": [{"liftoff_speed_kt": _kt(r["liftoff_speed"]),
                        "optimal_cdp_height_ft": _ft(r["optimal_cdp_height"]),
                        "cto_distance_ft": _ft(r["cto_distance"]), "status": r["status"],
                        "regime": r["regime"]} for r in res["cto_speeds"]],
    }

    return json_safe(out)


CSV_COLUMNS = (
    "gross_weight_lb", "pressure_altitude_ft", "oat_c", "isa_deviation_c", "density_altitude_ft",
    "wind_kt", "status", "toss_kt", "v_min_kt", "v_y_kt", "takeoff_torque_available_pct",
    "oei_torque_available_pct", "optimal_liftoff_speed_kt", "optimal_cdp_height_ft",
    "required_runway_ft", "rto_distance_ft", "cto_distance_ft", "critical_case", "limited_by",
    "lowest_cto_liftoff_speed_kt", "lowest_cto_cdp_height_ft", "lowest_cto_distance_ft",
    "lowest_cto_status", "takeoffs_flown", "notes")


def csv_text(conditions: list[dict]) -> str:
    """The chart table as CSV (:data:`CSV_COLUMNS`, unit-suffixed; empty cell: none)."""
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CSV_COLUMNS)
    for c in conditions:
        row = []
        for k in CSV_COLUMNS:
            v = c.get(k)
            if k == "notes":
                v = " | ".join(v or [])
            elif isinstance(v, float):
                v = f"{v:.6g}" if not k.endswith("_pct") else f"{v:.3f}"
            row.append("" if v is None else v)
        w.writerow(row)
    return buf.getvalue()


# --------------------------------------------------------------------------------------------
# running a chart
# --------------------------------------------------------------------------------------------


def fingerprint(provenance: dict, search: Search) -> str:
    """What makes two charts' records interchangeable: mjroll version, scenario bytes,
    overrides and search settings (16 hex digits)."""
    canonical = json.dumps({"version": provenance.get("mjroll_version"),
                            "scenario_sha256": provenance.get("scenario_sha256"),
                            "overrides": list(provenance.get("overrides") or ()),
                            "search": repr(search)}, sort_keys=True)
    return hashlib.sha256(canonical.encode("utf-8")).hexdigest()[:16]


def _fits_ft(c: dict, length_ft: float) -> bool:
    return c["status"] == "ok" and c["required_runway_ft"] is not None \
        and c["required_runway_ft"] <= length_ft


def default_runway_lengths(conditions: list[dict]) -> list[float]:
    """Runway lengths [ft] for the maximum-weight chart when the spec gives none: three
    multiples of 500 ft inside the range of the ``ok`` required runways (fewer when the
    range is narrow; none when nothing is ``ok``)."""
    req = [c["required_runway_ft"] for c in conditions
           if c["status"] == "ok" and c["required_runway_ft"] is not None]
    if not req:
        return []
    lo, hi = min(req), max(req)
    out = []
    for f in (0.25, 0.5, 0.75):
        v = 500.0 * round((lo + (hi - lo) * f) / 500.0)
        if v > 0 and v not in out:
            out.append(v)
    return out


def max_weight_table(conditions: list[dict], runway_lengths_ft) -> list[dict]:
    """The heaviest weight whose required runway fits each runway length, for each chain
    (pressure altitude, temperature, wind) of a chart, from its flown weights (ft, lb).

    Between two neighbouring flown weights that are both ``ok``, one fitting and the next
    not, the weight is interpolated linearly in the required runway (``basis:
    interpolated``). When the heaviest ``ok`` weight fits and no heavier one was flown, or
    the next heavier one is not ``ok``, that flown weight is given as a lower bound
    (``basis: at_least``). When even the lightest flown weight does not fit (or is not
    ``ok``), there is no weight (``basis: below_lightest``).

    Returns
    -------
    list of dict
        ``runway_length_ft``, ``pressure_altitude_ft``, ``oat_c``, ``isa_deviation_c``,
        ``density_altitude_ft``, ``wind_kt``, ``max_gross_weight_lb`` (None: none),
        ``basis``, ``bracket_lb`` (the flown weights around it), ``note``.
    """
    chains: dict = {}
    for c in conditions:
        key = (c["pressure_altitude_ft"], c["oat_c"], c["wind_kt"])
        chains.setdefault(key, []).append(c)
    out = []
    for length in runway_lengths_ft:
        for (_alt, _oat, _wind), cs in chains.items():
            cs = sorted(cs, key=lambda c: c["gross_weight_lb"])
            row = {"runway_length_ft": float(length),
                   "pressure_altitude_ft": cs[0]["pressure_altitude_ft"],
                   "oat_c": cs[0]["oat_c"], "isa_deviation_c": cs[0]["isa_deviation_c"],
                   "density_altitude_ft": cs[0]["density_altitude_ft"],
                   "wind_kt": cs[0]["wind_kt"], "max_gross_weight_lb": None,
                   "basis": "below_lightest", "bracket_lb": None, "note": None}
            fitting = [i for i, c in enumerate(cs) if _fits_ft(c, length)]
            if not fitting or not _fits_ft(cs[0], length):
                first = cs[0]
                row["note"] = (f"the lightest weight flown ({_num(first['gross_weight_lb'])} "
                               f"lb) " + ("does not fit" if first["status"] == "ok" else
                                          f"is {first['status']}"))
                out.append(row)
                continue
            # the first weight that does not fit, walking up from the lightest
            i = 0
            while i + 1 < len(cs) and _fits_ft(cs[i + 1], length):
                i += 1
            a = cs[i]
            if i + 1 == len(cs):
                row.update(max_gross_weight_lb=a["gross_weight_lb"], basis="at_least",
                           bracket_lb=[a["gross_weight_lb"], None],
                           note="the heaviest weight flown fits")
            elif cs[i + 1]["status"] != "ok":
                b = cs[i + 1]
                row.update(max_gross_weight_lb=a["gross_weight_lb"], basis="at_least",
                           bracket_lb=[a["gross_weight_lb"], b["gross_weight_lb"]],
                           note=f"the next weight flown ({_num(b['gross_weight_lb'])} lb) is "
                                f"{b['status']}: not interpolated")
            else:
                b = cs[i + 1]
                ra, rb = a["required_runway_ft"], b["required_runway_ft"]
                w = a["gross_weight_lb"] + (length - ra) / (rb - ra) * (
                    b["gross_weight_lb"] - a["gross_weight_lb"]) if rb > ra else \
                    a["gross_weight_lb"]
                row.update(max_gross_weight_lb=_r(w, 1), basis="interpolated",
                           bracket_lb=[a["gross_weight_lb"], b["gross_weight_lb"]],
                           note=f"interpolated between {_num(a['gross_weight_lb'])} lb "
                                f"({ra:.0f} ft) and {_num(b['gross_weight_lb'])} lb ({rb:.0f} ft)")
            out.append(row)
    return out


# --------------------------------------------------------------------------------------------
# the heaviest weight a runway takes (bracketed search)
# --------------------------------------------------------------------------------------------

MAX_WEIGHT_STATUSES = ("ok", "heaviest_fits", "lightest_does_not_fit")
"""``ok``: bracketed to the step; ``heaviest_fits``: the heaviest weight searched fits (the
answer is that limit, a heavier aircraft may fit too); ``lightest_does_not_fit``: even the
lightest weight searched needs more runway, or is not ``ok`` (no answer)."""


def chart_document(spec: ChartSpec, results: list[dict], provenance: dict, *,
                   wall_time: float | None = None, cpu_time: float | None = None,
                   flown: int | None = None) -> dict:
    """What ``mjroll chart --json`` prints (and ``--out DIR`` writes as ``chart.json``).

    ``wall_time`` [s] is this run's; ``cpu_time`` [s] the CPU time of every process of the
    run (this one and its workers, pool start-up included) that flew its ``flown``
    conditions (those not taken from the results file)."""
    rows = [condition_for_output(r["condition"], r["result"]) for r in results]
    lengths = list(spec.runway_lengths_ft) or default_runway_lengths(rows)
    counts = {s: sum(r["status"] == s for r in rows) for s in STATUSES}
    return {"conditions": rows,
            "max_weight": max_weight_table(rows, lengths),
            "runway_lengths_ft": lengths,
            "status_counts": counts,
            "takeoffs_flown": sum(r["takeoffs_flown"] for r in rows),
            "wall_time_s": None if wall_time is None else _r(wall_time, 1),
            "cpu_time_s": None if cpu_time is None else _r(cpu_time, 1),
            "conditions_flown": flown,
            "mjroll_version": mjroll.__version__,
            "scenario_sha256": provenance.get("scenario_sha256"),
            "chart_fingerprint": fingerprint(provenance, spec.search),
            "inputs": spec.inputs_for_output(),
            "provenance": provenance}


STATUS_TEXT = {
    "ok": "the optimum was found and an engine failure at every point of the takeoff is safe",
    "inconclusive": "the two critical failures are safe at some liftoff speed, but not every "
                    "failure point of the whole grid is: no required runway is given",
    "not_possible": "no liftoff speed searched has a decision point whose critical reject "
                    "stops and whose critical continue climbs out",
    "no_toss": "no airspeed gives a 100 ft/min one-engine climb: no Category A takeoff",
}


def _html(doc: dict, figures: dict) -> str:
    """The self-contained summary page: figures embedded (base64), table, inputs."""
    import base64
    import html

    def esc(x):
        return html.escape("" if x is None else str(x))

    def num(v, nd=0):
        if v is None:
            return "&ndash;"
        return f"{v:,.{nd}f}" if isinstance(v, (int, float)) else esc(v)

    cols = [("gross_weight_lb", "Gross weight [lb]", 0),
            ("pressure_altitude_ft", "Pressure altitude [ft]", 0), ("oat_c", "OAT [&deg;C]", 1),
            ("density_altitude_ft", "Density altitude [ft]", 0), ("wind_kt", "Headwind [kt]", 0),
            ("toss_kt", "TOSS [kt]", 1), ("v_min_kt", "V<sub>MIN</sub> [kt]", 1),
            ("v_y_kt", "V<sub>Y</sub> [kt]", 1),
            ("oei_torque_available_pct", "OEI torque avail. [%]", 1),
            ("optimal_liftoff_speed_kt", "V<sub>LO</sub> [kt]", 1),
            ("optimal_cdp_height_ft", "CDP [ft]", 0), ("rto_distance_ft", "RTO [ft]", 0),
            ("cto_distance_ft", "CTO [ft]", 0), ("required_runway_ft", "Required runway [ft]", 0),
            ("critical_case", "Critical", None), ("status", "Status", None),
            ("lowest_cto_liftoff_speed_kt", "Lowest-CTO V<sub>LO</sub> [kt]", 1),
            ("lowest_cto_cdp_height_ft", "Lowest-CTO CDP [ft]", 0),
            ("lowest_cto_distance_ft", "Lowest CTO [ft]", 0)]
    head = "".join(f"<th>{t}</th>" for _, t, _ in cols)
    body = []
    for c in doc["conditions"]:
        cells = "".join(f"<td>{num(c.get(k), nd) if nd is not None else esc(c.get(k))}</td>"
                        for k, _, nd in cols)
        body.append(f'<tr class="{esc(c["status"])}">{cells}</tr>')
    mw = []
    for m in doc["max_weight"]:
        mw.append(f"<tr><td>{num(m['runway_length_ft'])}</td>"
                  f"<td>{num(m['pressure_altitude_ft'])}</td><td>{num(m['oat_c'], 1)}</td>"
                  f"<td>{num(m['density_altitude_ft'])}</td>"
                  f"<td>{num(m['max_gross_weight_lb'])}</td><td>{esc(m['basis'])}</td>"
                  f"<td>{esc(m['note'])}</td></tr>")
    notes = []
    for c in doc["conditions"]:
        for n in c.get("notes") or ():
            notes.append(f"<li>{num(c['gross_weight_lb'])} lb, {num(c['pressure_altitude_ft'])} "
                         f"ft, OAT {num(c['oat_c'], 1)} &deg;C: {esc(n)}</li>")
    imgs = []
    for key, title in (("runway", "Required runway"), ("speeds", "Liftoff speed and CDP"),
                       ("max_weight", "Maximum takeoff weight")):
        p = figures.get(key)
        if p is not None and Path(p).is_file():
            data = base64.b64encode(Path(p).read_bytes()).decode("ascii")
            imgs.append(f'<figure><img alt="{esc(title)}" src="data:image/png;base64,{data}">'
                        f"<figcaption>{esc(title)}</figcaption></figure>")
    statuses = "".join(f"<li><b>{esc(k)}</b> ({doc['status_counts'].get(k, 0)}): "
                       f"{esc(v)}</li>" for k, v in STATUS_TEXT.items())
    inputs = esc(json.dumps(doc["inputs"], indent=2))
    prov = doc["provenance"]
    timing = ""
    if doc.get("wall_time_s") is not None:
        timing = (f", {num(doc['wall_time_s'])} s wall"
                  + (f", {num(doc['cpu_time_s'])} s CPU" if doc.get("cpu_time_s") else ""))
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>mjroll chart: {esc(doc['inputs']['description'] or doc['inputs']['spec'])}</title>
<style>
body {{ font-family: sans-serif; margin: 1.5em; color: #222; }}
table {{ border-collapse: collapse; font-size: 0.85em; margin: 0.5em 0 1.5em; }}
th, td {{ border: 1px solid #bbb; padding: 0.2em 0.45em; text-align: right; }}
th {{ background: #eee; }}
tr.inconclusive td {{ background: #fff3cd; }} tr.not_possible td, tr.no_toss td {{ background: #f8d7da; }}
figure {{ display: inline-block; margin: 0.5em; }} img {{ max-width: 100%; width: 640px; }}
pre {{ background: #f6f6f6; padding: 0.6em; font-size: 0.85em; }}
</style></head><body>
<h1>mjroll chart</h1>
<p>{esc(doc['inputs']['description'])}</p>
<p>mjroll {esc(doc['mjroll_version'])}; scenario <code>{esc(prov.get('scenario_file'))}</code>
(SHA-256 <code>{esc(doc['scenario_sha256'])}</code>); chart fingerprint
<code>{esc(doc['chart_fingerprint'])}</code>; {len(doc['conditions'])} conditions,
{num(doc['takeoffs_flown'])} takeoffs flown{timing}.</p>
{''.join(imgs)}
<h2>Conditions</h2>
<p>Each row: the liftoff speed V<sub>LO</sub> and decision point (CDP) with the shortest
required runway (the longer of the longest rejected and the longest continued takeoff over an
engine failure at every point, FAR 29.53-29.62), and the lowest continued-takeoff distance.</p>
<table><tr>{head}</tr>
{chr(10).join(body)}
</table>
<h3>Status</h3><ul>{statuses}</ul>
<h2>Maximum takeoff weight</h2>
<p>The heaviest weight whose required runway fits each runway length, interpolated linearly
between neighbouring flown weights that are both <b>ok</b>; a weight marked
<i>at_least</i> is a flown weight that fits, with no ok heavier weight to interpolate to.</p>
<table><tr><th>Runway [ft]</th><th>Pressure altitude [ft]</th><th>OAT [&deg;C]</th>
<th>Density altitude [ft]</th><th>Max weight [lb]</th><th>Basis</th><th>Note</th></tr>
{chr(10).join(mw)}
</table>
<h2>Notes</h2><ul>{''.join(notes) or '<li>none</li>'}</ul>
<h2>Inputs</h2><pre>{inputs}</pre>
</body></html>
"""


def write_outputs(out_dir, doc: dict) -> dict:
    """Write ``chart.json``, ``chart.csv``, the figures and ``chart.html`` into ``out_dir``
    (atomically, each); returns the paths by name."""
    out_dir = Path(out_dir)
    paths = {"json": out_dir / JSON_FILE, "csv": out_dir / CSV_FILE,
             "jsonl": out_dir / JSONL_FILE, "html": out_dir / HTML_FILE}
    outputs.atomic_write_text(paths["json"], json.dumps(doc, indent=2, allow_nan=False) + "\n")
    outputs.atomic_write_text(paths["csv"], csv_text(doc["conditions"]))
    figures = {k: out_dir / name for k, name in FIGURES.items()}
    chart_plots.plot_required_runway(doc, figures["runway"])
    chart_plots.plot_speeds(doc, figures["speeds"])
    chart_plots.plot_max_weight(doc, figures["max_weight"])
    paths.update(figures)
    outputs.atomic_write_text(paths["html"], _html(doc, figures))
    return paths
