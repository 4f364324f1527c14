"""``mjroll sweep``: a scenario over a grid of overrides (:mod:`mjroll.sweep`)."""

from __future__ import annotations

import argparse
import sys

from mjroll.commands._help import command_help

__all__ = ['register', 'command']


def register(subparsers) -> argparse.ArgumentParser:
    """Add ``mjroll sweep`` to ``parser.add_subparsers()``; returns its sub-parser."""
    from mjroll.executor import CLUSTER_HINT

    p = subparsers.add_parser(
        "sweep", help=command_help("sweep"),
        description="Run a sweep spec (scenario + grid of overrides) on all cores or a Dask "
                    "cluster; each finished point is appended to the results file at once.")
    p.add_argument("spec", metavar="SPEC.yaml", help="sweep spec file")
    p.add_argument("--workers", type=int, metavar="N",
                   help="local worker processes (default: as many as pay, up to the free cores; 1 runs in-process)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help=f"run on a Dask cluster, e.g. tcp://host:8786, or 'local' / 'local:N' "
                        f"for a LocalCluster here ({CLUSTER_HINT})")
    p.add_argument("--resume", action="store_true",
                   help="continue an interrupted sweep: skip the points already in the results")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(func=command)
    return p


def command(args) -> int:
    """Run ``mjroll sweep`` from parsed arguments.

    Returns
    -------
    int
        0 when every point has a result (whatever its outcome); 2 for a bad spec or option
        (one line ``mjroll: error: ...`` on stderr); 1 when a worker failed.
    """
    from mjroll import config
    from mjroll.sweep import load_sweep, run_sweep, SweepError

    debug = getattr(args, "debug", False)
    try:
        records = run_sweep(args.spec, workers=args.workers, scheduler=args.scheduler,
                            resume=args.resume, progress=False if args.quiet else None)
    except SweepError as err:
        if debug:
            raise
        print(f"mjroll: error: {err}", file=sys.stderr)
        return 2
    except RuntimeError as err:
        if debug:
            raise
        print(f"mjroll: error: {config._one_line(err)}; the results so far are kept: rerun "
              "with --resume", file=sys.stderr)
        return 1
    outcomes: dict[str, int] = {}
    for r in records:
        name = str(r["summary"].get("outcome"))
        outcomes[name] = outcomes.get(name, 0) + 1
    counts = ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items()))
    spec = load_sweep(args.spec, validate=False)
    print(f"mjroll sweep: {len(records)} points in {spec.results_path} ({counts})")
    return 0
