"""Command line: ``mjroll run | validate | scenarios | trim | speeds | power-curve | plot``
(and ``sweep``, ``render``, ``optimize``, ``figures``, ``runway``, ``chart``, ``max-weight``).

This module is the entry point (:func:`main`, :func:`console_main`): it builds the parser
(:func:`mjroll.commands.build_parser`), runs the command and turns errors into exit
statuses. The commands themselves (their arguments and what they print) are in
:mod:`mjroll.commands`, one module per command family.

Every command that prints a table also takes ``--json`` (one JSON object on stdout); every
JSON result carries ``"provenance"`` (:func:`mjroll.outputs.provenance`: mjroll version,
scenario file and SHA-256, overrides, resolved conditions). Bad input gives one line on
stderr naming the file, key, value and what is allowed, and exit status 2; so does an
output path that cannot be used (``mjroll: error: PATH: CAUSE``), which is checked before
the simulation starts. A run whose simulation fails ends with a stated outcome (exit
status 0 with ``outcome`` != ``success`` reported, or 3 with ``--strict``). Tracebacks are
shown only with ``--debug``.

Exit status: 0 done; 1 internal error; 2 bad input or unusable output; 3 failed outcome
with ``--strict``; 130 interrupted (Ctrl-C; partial files are removed, finished sweep and
optimisation points are kept); 141 stdout closed early (``mjroll run --json | head``):
the output files are complete, nothing more is printed and there is no traceback (141 =
128 + SIGPIPE, what a shell reports for a program killed by a broken pipe).
"""

from __future__ import annotations

import sys

from mjroll.commands import build_parser
from mjroll.commands._common import (  # noqa: F401 - the command line's names, as before
    DEFAULT_NOTE, DEFAULT_SCENARIO, EXIT_BAD_INPUT, EXIT_BROKEN_PIPE, EXIT_FAILED_OUTCOME,
    EXIT_INTERRUPTED, InputError, print_table,
)
from mjroll.commands.run import TAKEOFF_KEYS, cmd_run, cmd_scenarios, cmd_validate  # noqa: F401

__all__ = ["main", "console_main", "build_parser", "InputError", "EXIT_BAD_INPUT",
           "EXIT_FAILED_OUTCOME", "EXIT_INTERRUPTED", "EXIT_BROKEN_PIPE"]


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that the interpreter's last flush cannot fail again."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
"""Thread-pool sizes the command line sets to 1 unless the user set them (see
:func:`_cap_blas_threads`)."""


def _cap_blas_threads() -> None:
    """One BLAS/OpenMP thread unless the environment says otherwise.

    mjroll's linear algebra works on 3- to 6-element arrays, which never profit from BLAS
    threads; but numpy's and scipy's OpenBLAS each start a pool at import whose idle workers
    spin, which cost a whole ``mjroll run`` 0.35-0.45 s of CPU time (10-11 %) on the 2-core
    machines, with the same outputs (measured: ``benchmarks/whole_process.py``, cut a) and
    take a core from the other processes of a sweep. It has to happen before numpy is first
    imported; worker processes inherit it. A value the user set is kept.
    """
    import os

    for name in BLAS_THREAD_VARIABLES:
        os.environ.setdefault(name, "1")


NO_KERNEL_COMMANDS = frozenset({"validate", "scenarios", "plot"})
"""Commands that fly nothing: they never wait for the kernels (:mod:`mjroll.kernel_cache`)."""


def main(argv=None) -> int:
    _cap_blas_threads()  # before build_parser: the subcommand modules import numpy
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(argv)   # only the asked command's module is imported
    args = parser.parse_args(argv)
    from mjroll.errors import InputDataError
    from mjroll.outputs import OutputError
    from mjroll.runnable import NotAvailableError

    if getattr(args, "allow_pilot_code", False):
        from mjroll import pilots

        pilots.allow_code()  # also for the worker processes this run starts
    try:
        if args.command not in NO_KERNEL_COMMANDS:
            from mjroll.kernel_warm import ensure_ready

            ensure_ready()  # a compile, if one is due, announced here and done once
        if getattr(args, "scheduler", None):   # --scheduler local[:N]: a LocalCluster here
            from mjroll.dask_local import dask_cluster

            with dask_cluster(args.scheduler) as address:
                args.scheduler = address
                code = args.func(args)
        else:
            code = args.func(args)
        sys.stdout.flush()  # a closed pipe shows here, not in the interpreter's exit
        return code
    except BrokenPipeError:  # stdout closed early (| head): the files are complete
        _silence_stdout()
        return EXIT_BROKEN_PIPE
    except (InputDataError, NotAvailableError, OutputError) as err:  # every input error: one line
        if args.debug:
            raise
        print(f"mjroll: error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("mjroll: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as err:  # last resort: a clear line, never a traceback
        if args.debug:
            raise
        print(f"mjroll: internal error: {type(err).__name__}: {err} (rerun with --debug for details)",
              file=sys.stderr)
        return 1


def console_main() -> None:
    """The ``mjroll`` command: :func:`main`, then an immediate exit.

    Everything a command writes is complete and closed when :func:`main` returns (outputs
    are written atomically, worker pools are shut down), so the interpreter's finalisation,
    which tears down numba's and MuJoCo's modules one by one and costs about 0.35 s of CPU
    (``benchmarks/whole_process.py``), is skipped: the streams are flushed and the process
    exits with the command's status. ``main()`` itself (tests, the Python API) returns
    normally.
    """
    import os

    code = main()
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (BrokenPipeError, ValueError, OSError):
        pass
    os._exit(int(code or 0))


if __name__ == "__main__":
    console_main()
