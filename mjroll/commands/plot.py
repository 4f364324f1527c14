"""``mjroll plot``: a run's time histories (the paper's Fig. 5 layout)."""

from __future__ import annotations

import json
from pathlib import Path

from mjroll.commands._help import command_help
from mjroll.commands._common import InputError

__all__ = ["register", "cmd_plot"]


def register(sub) -> None:
    """Add ``plot`` to ``parser.add_subparsers()``."""
    p = sub.add_parser("plot", help=command_help("plot"))
    p.add_argument("run_dir", metavar="RUN_DIR", help="folder written by mjroll run --out")
    p.add_argument("--out", metavar="FILE.png",
                   help="plot file: .png, .pdf or .svg (default: RUN_DIR/takeoff.png)")
    p.set_defaults(func=cmd_plot)


def _read_history(path):
    """history.csv (suffixed units) back into SI arrays."""
    import csv

    import numpy as np

    from mjroll.history import history_channels
    from mjroll.layout import history_wheels

    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    if not rows:
        raise InputError(f"{path}: no samples")
    hist = {}
    for name, column, factor, _ in history_channels(history_wheels(rows[0])):
        if column in rows[0]:
            hist[name] = np.array([float(r[column]) if r[column] != "" else np.nan for r in rows]) * factor
    hist["phase"] = np.array([r.get("phase", "") for r in rows])
    return hist


def cmd_plot(args) -> int:
    from mjroll import outputs, units
    from mjroll.plots import FIGURE_FORMATS, plot_takeoff

    run_dir = Path(args.run_dir)
    history_path = run_dir / "history.csv"
    if not history_path.is_file():
        raise InputError(f"{run_dir}: no history.csv (write one with mjroll run --out {run_dir})")
    out = outputs.prepare_file(args.out if args.out else run_dir / "takeoff.png", FIGURE_FORMATS)
    hist = _read_history(history_path)
    toss = cdp = roles = None
    summary_path = run_dir / "summary.json"
    title = run_dir.name
    if summary_path.is_file():
        s = json.loads(summary_path.read_text())
        toss = s.get("toss_kt") and s["toss_kt"] * units.KT
        cdp = s.get("cdp_height_ft") and s["cdp_height_ft"] * units.FT
        title = s.get("scenario", title)
        roles = s.get("wheels")   # {wheel: role}, written by mjroll run
    path = plot_takeoff(hist, out, title=title, toss=toss, cdp_height=cdp, wheel_roles=roles)
    print(f"wrote {path}")
    return 0
