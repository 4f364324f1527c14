"""Command line: ``mjroll run | validate | scenarios``.

Every command that prints a table also takes ``--json`` (one JSON object on stdout). Bad
input gives one line on stderr naming the file, key, value and what is allowed, and exit
status 2; a run whose simulation fails ends with a stated outcome (exit status 0 with
``outcome`` != ``success`` reported, or 3 with ``--strict``). Tracebacks are shown only
with ``--debug``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

DEFAULT_SCENARIO = "towed"
DEFAULT_NOTE = (
    "default scenario: 'towed' (ground only: the rotor, airframe and pilot models are not "
    "built yet; the paper's 45-kt continued takeoff, paper_fig5, becomes the default when "
    "they are)"
)

EXIT_BAD_INPUT = 2
EXIT_FAILED_OUTCOME = 3


def _resolve_scenario(arg: str | None):
    """A path if it exists or looks like one, else the name of a built-in scenario."""
    from mjroll import config

    if arg is None:
        return config.builtin_scenario_path(DEFAULT_SCENARIO), True
    p = Path(arg)
    if p.suffix in (".yaml", ".yml") or p.exists() or "/" in arg:
        return p, False
    return config.builtin_scenario_path(arg), False


def _format_value(value) -> str:
    if isinstance(value, float):
        if value != 0 and (abs(value) >= 1e5 or abs(value) < 1e-3):
            return f"{value:.4g}"
        return f"{value:.4f}".rstrip("0").rstrip(".") if abs(value) < 10 else f"{value:.2f}"
    return str(value)


def print_table(rows: dict, title: str | None = None, file=sys.stdout) -> None:
    """Print a two-column table of key/value pairs."""
    if title:
        print(title, file=file)
    width = max((len(k) for k in rows), default=0)
    for key, value in rows.items():
        print(f"  {key:<{width}}  {_format_value(value)}", file=file)


def cmd_run(args) -> int:
    from mjroll import config, sim

    path, is_default = _resolve_scenario(args.scenario)
    scenario = config.load_scenario(path, overrides=args.set or ())
    if is_default and not args.json:
        print(DEFAULT_NOTE, file=sys.stderr)
    progress = None
    if not args.json and not args.quiet and sys.stderr.isatty():
        def progress(t, t_max):
            print(f"\r  simulating: {t:6.1f} / {t_max:.0f} s", end="", file=sys.stderr, flush=True)
    result = sim.run(scenario, progress=progress)
    if progress is not None:
        print(file=sys.stderr)
    out_dir = Path(args.out) if args.out else Path("runs") / scenario.name
    summary_path, history_path = sim.write_outputs(result, out_dir)
    summary = sim.summary_for_output(result.summary)
    if args.json:
        json.dump(summary, sys.stdout)
        sys.stdout.write("\n")
    else:
        print_table(summary, title=f"mjroll run: {scenario.name} ({scenario.source})")
        print(f"  wrote {summary_path} and {history_path}")
    if args.strict and result.outcome != "success":
        return EXIT_FAILED_OUTCOME
    return 0


def cmd_validate(args) -> int:
    from mjroll import config

    path, _ = _resolve_scenario(args.scenario)
    scenario = config.load_scenario(path, overrides=args.set or ())
    if args.json:
        json.dump({"valid": True, "file": str(path), "name": scenario.name,
                   "procedure": scenario.procedure.kind}, sys.stdout)
        sys.stdout.write("\n")
    else:
        print(f"{path}: ok ({scenario.name}, procedure {scenario.procedure.kind})")
    return 0


def cmd_scenarios(args) -> int:
    from mjroll import config

    names = config.list_builtin_scenarios()
    if args.json:
        json.dump({"scenarios": list(names)}, sys.stdout)
        sys.stdout.write("\n")
    else:
        for name in names:
            print(name)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="mjroll",
        description="Helicopter roll-on takeoff simulation with one engine failing (MuJoCo).",
    )
    parser.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("run", help="run a scenario and write summary.json and history.csv")
    p.add_argument("scenario", nargs="?", help=f"scenario file or built-in name (default: {DEFAULT_SCENARIO})")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key, e.g. --set procedure.tow_speed_kt=5 (repeatable)")
    p.add_argument("--out", metavar="DIR", help="output folder (default: runs/<scenario name>)")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.add_argument("--strict", action="store_true", help=f"exit {EXIT_FAILED_OUTCOME} unless the outcome is success")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("validate", help="check a scenario file")
    p.add_argument("scenario")
    p.add_argument("--set", action="append", metavar="KEY=VALUE")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("scenarios", help="list the built-in scenarios")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_scenarios)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    from mjroll.config import ScenarioError
    from mjroll.sim import NotAvailableError

    try:
        return args.func(args)
    except (ScenarioError, NotAvailableError) as err:
        if args.debug:
            raise
        print(f"mjroll: error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("mjroll: interrupted", file=sys.stderr)
        return 130
    except Exception as err:  # last resort: a clear line, never a traceback
        if args.debug:
            raise
        print(f"mjroll: internal error: {type(err).__name__}: {err} (rerun with --debug for details)",
              file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
