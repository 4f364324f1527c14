"""``mjroll figures``: the paper's Figs. 6-9 (:mod:`mjroll.figures`)."""

from __future__ import annotations

import argparse
import sys

from mjroll.commands._help import command_help

__all__ = ['register', 'command']


def register(subparsers) -> argparse.ArgumentParser:
    """Add ``mjroll figures`` to ``parser.add_subparsers()``; returns its sub-parser."""
    p = subparsers.add_parser("figures", help=command_help("figures"),
                              description="Fly the runs of the paper's Figs. 6-8 and the "
                                          "Fig. 9 optimisation (30-75 kt) and plot them.")
    p.add_argument("scenario", nargs="?", metavar="SCENARIO",
                   help="continued-takeoff scenario file or built-in name (default: paper_fig5)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument("--workers", type=int, metavar="N",
                   help="worker processes (default: as many as pay, up to the free cores; 1 runs in-process)")
    p.add_argument("--format", default="png", metavar="png|pdf|svg",
                   help="file format of the figures (default png)")
    p.add_argument("--optimize-json", metavar="FILE",
                   help="draw Fig. 9 from a saved 'mjroll optimize --json' output")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(func=command)
    return p


def command(args) -> int:
    """Run ``mjroll figures`` from parsed arguments.

    Returns
    -------
    int
        0 on success; 2 for bad input (one line ``mjroll: error: ...`` on stderr).
    """
    from mjroll import config, outputs
    from mjroll.figures import make_figures, optimum_from_json
    from mjroll.optimize import OptimizeError

    try:
        if args.workers is not None and args.workers < 1:
            raise OptimizeError(f"--workers {args.workers}: must be at least 1")
        optimum = optimum_from_json(args.optimize_json) if args.optimize_json else None
        paths = make_figures(args.out, workers=args.workers,
                             base_scenario=args.scenario or "paper_fig5", optimum=optimum,
                             progress=not args.quiet, fmt=str(args.format).lower())
    except (OptimizeError, config.ScenarioError, outputs.OutputError) as err:
        if getattr(args, "debug", False):
            raise
        print(f"mjroll: error: {config._one_line(err)}", file=sys.stderr)
        return 2
    for path in paths:
        print(f"wrote {path}")
    return 0
