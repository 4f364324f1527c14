"""One executor for everything that runs many simulations: sweeps, optimisation, charts.

API
---
::

    from mjroll import executor

    values = executor.run_jobs(func, jobs, workers=None, scheduler=None,
                               on_result=None, results=None, progress=None,
                               label="jobs", unit="jobs")

``func(job)`` is called once per job and its return value is put at the job's position in
the returned list. ``func`` must be a module-level function and the jobs and values
picklable (they travel to worker processes). ``on_result(index, value)`` is called in this
process as each job finishes, in completion order; an exception from it stops the run.

Where the jobs run
    ``workers=1`` (or a single job) runs them here, one after the other. Otherwise on a
    local process pool of ``workers`` processes (default :func:`pool_size`: the cores the
    machine's load leaves free, never more than the jobs, and only as many as pay for their
    start-up given the caller's ``job_cpu_s``), each a fresh interpreter
    (``forkserver``, or ``spawn`` where there is none: a process holding threads is never
    forked). ``scheduler="tcp://host:8786"`` runs them on a Dask cluster instead (needs
    ``pip install 'mjroll[cluster]'``; the workers must import mjroll and see the same
    files). The value of a job does not depend on where it ran.
Ctrl-C
    Pool workers ignore SIGINT; the main process gets ``KeyboardInterrupt``, terminates
    the workers at once (a running job is abandoned, not finished) and re-raises; what
    was written to the results file stays. On Dask the futures are cancelled.
No orphans
    A pool worker exits when the process that started the pool dies, even by SIGKILL: it
    holds the read end of a pipe whose only write end is in the main process and a thread
    waits on it; end of file means the main process is gone and the worker calls
    ``os._exit``. On Linux the worker also asks for SIGKILL when its parent dies
    (``prctl(PR_SET_PDEATHSIG)``). The forkserver and multiprocessing's resource tracker
    then see their last client go and exit by themselves.
Resumable results file
    With ``results=ResultsFile(path, key, resume=..., encode=..., decode=..., check=...)``
    each value is turned into a JSON record (``encode(job, value)``, a dict whose ``"id"``
    is ``key(job)``) and appended to ``path`` as one line, flushed and fsynced, as soon as
    it is done. Without ``resume`` the file must not exist (it is created with ``O_EXCL``);
    a symbolic link is refused, never appended through. With ``resume`` an existing
    file is first locked (``fcntl.flock``, exclusive: a second run on the same file stops
    with an error) and checked completely: every line must be a JSON object with a string
    ``"id"``, no id may repeat, and every record must belong to this run (``check(record)``
    returns None, or by default its id is one of the jobs'). Only then is the file
    changed: a last line cut short by a kill (no newline, and it starts as the records do,
    ``{"id": ``) is removed, and jobs whose id is in the file are not run again; their
    value is ``decode(job, record)``. A file that fails a check is reported
    (:class:`ResultsFileError`) and left exactly as it was.
Progress
    ``label [######------------------] 5/10 unit  elapsed 0:00:12  ETA 0:00:12`` on stderr,
    redrawn in place, when ``progress`` is True, or None and stderr is a terminal; with
    ``progress=True`` and stderr not a terminal, one line per tenth of the jobs.

Errors
    :class:`ExecutorError` (bad option, Dask missing or unreachable; nothing was run),
    :class:`ResultsFileError` (results file unusable; it is unchanged),
    :class:`WorkerError` (a worker process or cluster worker died; results so far are
    kept). An exception raised by ``func`` itself is re-raised unchanged.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Sequence

from mjroll.workers import (  # noqa: F401 - default_workers, pool_size ... are executor's names too
    TAKEOFF_CPU, WORKER_STARTUP_CPU, accounted, add_reported, default_workers, free_cores,
    pool_size, tree_cpu_time,
)

from mjroll.errors import InputDataError

__all__ = [
    "CLUSTER_HINT",
    "ExecutorError",
    "Progress",
    "ResultsFile",
    "ResultsFileError",
    "WorkerError",
    "map_jobs",
    "default_workers",
    "free_cores",
    "pool_size",
    "tree_cpu_time",
    "WORKER_STARTUP_CPU",
    "TAKEOFF_CPU",
    "read_jsonl",
    "run_jobs",
]

CLUSTER_HINT = "pip install 'mjroll[cluster]'"
RECORD_PREFIX = b'{"id": '
"""How every record line starts (``json.dumps`` of a dict whose first key is ``id``)."""

_MISSING = object()


# --------------------------------------------------------------------------------------------
# errors
# --------------------------------------------------------------------------------------------


def _one_line(text) -> str:
    return " ".join(str(text).split())


class ExecutorError(InputDataError):
    """A bad option or an unusable cluster; nothing was run.

    ``str(err)`` is ``OPTION: WHAT``.
    """

    def __init__(self, option: str, what: str):
        self.option, self.what = option, _one_line(what)
        super().__init__(f"{option}: {self.what}")


class ResultsFileError(InputDataError):
    """A results file that cannot be used; it was not changed.

    ``str(err)`` is ``PATH: [WHERE: ]WHAT``, e.g. ``runs/x.jsonl: line 3: not a JSON record``.
    """

    def __init__(self, path, where: str | None, what: str):
        self.path, self.where, self.what = str(path), where, _one_line(what)
        super().__init__(f"{self.path}: " + (f"{where}: " if where else "") + self.what)


class WorkerError(RuntimeError):
    """A worker process (or cluster worker) died while running a job."""


# --------------------------------------------------------------------------------------------
# results file
# --------------------------------------------------------------------------------------------


def _identity_encode(job, value):
    return value


def _identity_decode(job, record):
    return record


@dataclass(frozen=True)
class ResultsFile:
    """A resumable JSONL results file (see the module docstring).

    Attributes
    ----------
    path : Path
        The file.
    key : callable
        ``key(job) -> str``: the id of a job's record.
    resume : bool
        Keep an existing file and run only the jobs not in it.
    encode : callable
        ``encode(job, value) -> dict``: the JSON-ready record (``"id"`` first, equal to
        ``key(job)``); default: the value is the record.
    decode : callable
        ``decode(job, record) -> value`` for the jobs found in the file; default: the
        record.
    check : callable, optional
        ``check(record) -> str | None``: None when the record belongs to this run, else
        what is wrong (one line). Default: its id is one of the jobs'.
    """

    path: Path
    key: Callable[[Any], str]
    resume: bool = False
    encode: Callable[[Any, Any], dict] = _identity_encode
    decode: Callable[[Any, dict], Any] = _identity_decode
    check: Callable[[dict], str | None] | None = None


def _parse(data: bytes, path, check, strict_tail: bool):
    """Records of a results file's bytes, and how to repair its tail.

    Returns
    -------
    tuple
        ``(records, cut, add_newline)``: ``cut`` is the byte offset to truncate the file
        to (a last line cut short), or None.
    """
    try:
        data.decode("utf-8")
    except UnicodeDecodeError:
        raise ResultsFileError(path, None, "not a results file (not UTF-8 text)") from None
    records, first_line = [], {}
    lines = data.split(b"\n")
    offset, cut, add_newline = 0, None, False
    for number, raw in enumerate(lines, 1):
        start, offset = offset, offset + len(raw) + 1
        last = number == len(lines)  # no newline after it: possibly cut short
        if not raw.strip():
            continue
        try:
            record = json.loads(raw.decode("utf-8"))
        except ValueError:
            if last and (not strict_tail or raw.startswith(RECORD_PREFIX)):
                cut = start
                break
            raise ResultsFileError(path, f"line {number}", "not a JSON record") from None
        if not isinstance(record, dict) or not isinstance(record.get("id"), str):
            raise ResultsFileError(path, f"line {number}", 'not a results record (a JSON '
                                   'object with a string "id")')
        rid = record["id"]
        if rid in first_line:
            raise ResultsFileError(path, f"line {number}", f"id {rid} repeated (first on line "
                                   f"{first_line[rid]})")
        if check is not None:
            problem = check(record)
            if problem:
                raise ResultsFileError(path, f"line {number}", problem)
        first_line[rid] = number
        records.append(record)
        if last:
            add_newline = True
    return records, cut, add_newline


def read_jsonl(path, *, check: Callable[[dict], str | None] | None = None) -> list[dict]:
    """Read a results file without changing or locking it.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    check : callable, optional
        As :attr:`ResultsFile.check`.

    Returns
    -------
    list of dict
        The records in file order; a last line that is not valid JSON (cut short) is
        ignored.

    Raises
    ------
    ResultsFileError
        Unreadable file, a malformed line, a repeated id, or a record ``check`` refuses.
    """
    try:
        data = Path(path).read_bytes()
    except OSError as err:
        raise ResultsFileError(path, None, f"cannot read: {err.strerror}") from None
    return _parse(data, path, check, strict_tail=False)[0]


def _lock(fd: int, path) -> None:
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        return
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        raise ResultsFileError(path, None, "in use by another run (it is locked); wait for it "
                               "or stop it") from None


class _Results:
    """An open results file: validated, locked, appended to one fsynced line at a time."""

    def __init__(self, spec: ResultsFile, keys: Sequence[str]):
        self.path = Path(spec.path)
        self.fd = None
        self.repair = (None, False)
        self.done: dict[str, dict] = {}
        key_set = set(keys)
        check = spec.check
        if check is None:
            def check(record):
                if record["id"] not in key_set:
                    return f"id {record['id']} is not a job of this run"
                return None
        if not (self.path.exists() or self.path.is_symlink()):
            return
        if self.path.is_symlink():  # never append through a link to some other file
            raise ResultsFileError(self.path, None, "is a symbolic link; give the file itself")
        if not self.path.is_file():
            raise ResultsFileError(self.path, None, "exists and is not a regular file")
        if not spec.resume:
            raise ResultsFileError(self.path, None, "results file exists; use --resume to "
                                   "continue, or delete it to start again")
        try:
            fd = os.open(self.path, os.O_RDWR | os.O_APPEND | getattr(os, "O_NOFOLLOW", 0))
        except OSError as err:
            raise ResultsFileError(self.path, None, f"cannot open: {err.strerror}") from None
        try:
            _lock(fd, self.path)
            chunks = []
            while True:
                chunk = os.read(fd, 1 << 20)
                if not chunk:
                    break
                chunks.append(chunk)
            records, cut, add_newline = _parse(b"".join(chunks), self.path, check,
                                               strict_tail=True)
        except BaseException:
            os.close(fd)
            raise
        self.fd = fd
        self.repair = (cut, add_newline)
        self.done = {r["id"]: r for r in records}

    def start(self) -> None:
        """Make the file ready for appending (create it, or repair its tail)."""
        if self.fd is None:
            try:
                self.path.parent.mkdir(parents=True, exist_ok=True)
            except OSError as err:
                raise ResultsFileError(self.path, None, f"cannot create its folder: "
                                       f"{err.strerror}") from None
            try:
                self.fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_APPEND,
                                  0o666)
            except FileExistsError:
                raise ResultsFileError(self.path, None, "results file appeared while starting "
                                       "(another run?); use --resume") from None
            except OSError as err:
                raise ResultsFileError(self.path, None, f"cannot create: {err.strerror}") from None
            _lock(self.fd, self.path)
            return
        cut, add_newline = self.repair
        if cut is not None:
            os.ftruncate(self.fd, cut)
        elif add_newline:
            os.write(self.fd, b"\n")
        self.repair = (None, False)

    def append(self, record: dict) -> None:
        data = (json.dumps(record, allow_nan=False) + "\n").encode("utf-8")
        view = memoryview(data)
        while view:
            view = view[os.write(self.fd, view):]
        os.fsync(self.fd)

    def close(self) -> None:
        if self.fd is not None:
            os.close(self.fd)  # releases the lock
            self.fd = None


# --------------------------------------------------------------------------------------------
# progress
# --------------------------------------------------------------------------------------------


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    h, rem = divmod(seconds, 3600)
    m, s = divmod(rem, 60)
    return f"{h}:{m:02d}:{s:02d}"


class Progress:
    """``label [#####-----] 5/10 unit  elapsed 0:00:12  ETA 0:00:12`` on stderr.

    Parameters
    ----------
    total : int
        Jobs in all.
    done : int
        Jobs already done (resumed); the ETA uses only the ones done from now on.
    enabled : bool or None
        True: always; None: only when ``stream`` is a terminal; False: never.
    label, unit : str
        Words of the line.
    stream : file, optional
        Default ``sys.stderr``.
    """

    WIDTH = 24

    def __init__(self, total: int, done: int = 0, enabled: bool | None = None,
                 label: str = "jobs", unit: str = "jobs", stream=None):
        self.stream = stream if stream is not None else sys.stderr
        tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.enabled = (tty if enabled is None else bool(enabled)) and total > 0
        self.tty = self.enabled and tty
        self.total, self.done, self.start_done = total, done, done
        self.label, self.unit = label, unit
        self.t0 = time.monotonic()
        self.last_tenth = -1
        self.update(done)

    def update(self, done: int) -> None:
        self.done = done
        if not self.enabled:
            return
        tenth = done * 10 // self.total
        if not self.tty and tenth == self.last_tenth and done != self.total:
            return  # a log, not a terminal: one line per tenth
        self.last_tenth = tenth
        elapsed = time.monotonic() - self.t0
        new = done - self.start_done
        eta = _clock(elapsed / new * (self.total - done)) if new else "?"
        fill = done * self.WIDTH // self.total
        line = (f"{self.label} [{'#' * fill}{'-' * (self.WIDTH - fill)}] {done}/{self.total} "
                f"{self.unit}  elapsed {_clock(elapsed)}  ETA {eta}")
        try:
            if self.tty:
                print("\r" + line, end="", file=self.stream, flush=True)
            else:
                print(line, file=self.stream, flush=True)
        except (BrokenPipeError, ValueError):  # stderr gone: keep running, stop drawing
            self.enabled = False

    def close(self) -> None:
        if self.tty and self.enabled:
            try:
                print(file=self.stream, flush=True)
            except (BrokenPipeError, ValueError):
                pass


# --------------------------------------------------------------------------------------------
# workers
# --------------------------------------------------------------------------------------------


EXIT_ORPHANED = 70
"""Exit status of a pool worker whose main process died."""


def _set_parent_death_signal() -> None:
    """Linux: SIGKILL this process when its parent dies (prctl PR_SET_PDEATHSIG)."""
    if not sys.platform.startswith("linux"):
        return
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        PR_SET_PDEATHSIG = 1
        libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
    except (OSError, AttributeError):  # pragma: no cover - no usable libc
        pass


def _watch_lifeline(lifeline) -> None:
    try:
        lifeline.recv_bytes()  # nothing is ever sent: this returns only when the pipe breaks
    except (EOFError, OSError):
        pass
    os._exit(EXIT_ORPHANED)


def _worker_init(lifeline) -> None:
    """Pool worker initializer: ignore Ctrl-C (the main process stops the workers), and
    exit when the main process dies (also if it died before this ran: the pipe is at EOF)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _set_parent_death_signal()
    threading.Thread(target=_watch_lifeline, args=(lifeline,), daemon=True,
                     name="mjroll-lifeline").start()


def _stop_workers(pool) -> None:
    """Terminate a pool's worker processes at once."""
    terminate = getattr(pool, "terminate_workers", None)  # Python >= 3.14
    if terminate is not None:
        try:
            terminate()
        except Exception:  # pragma: no cover - already gone
            pass
        return
    for process in list((getattr(pool, "_processes", None) or {}).values()):
        try:
            process.terminate()
        except Exception:  # pragma: no cover - already gone
            pass


def _context():
    import multiprocessing

    methods = multiprocessing.get_all_start_methods()
    # A fresh interpreter per worker: never fork a process that may hold threads.
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")


def _job_name(index: int, keys) -> str:
    return f"job {index}" + (f" (id {keys[index]})" if keys is not None else "")


def _run_here(func, jobs, todo, emit):
    for i in todo:
        emit(i, func(jobs[i]))


def _run_pool(func, jobs, todo, emit, workers, keys):
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool

    from mjroll.kernel_warm import ensure_ready

    ensure_ready()  # compile here, once, announced: the workers then only load the kernels
    context = _context()
    lifeline_r, lifeline_w = context.Pipe(duplex=False)
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context,
                               initializer=_worker_init, initargs=(lifeline_r,))
    try:
        futures = {pool.submit(accounted, func, jobs[i]): i for i in todo}
        for future in as_completed(futures):
            i = futures[future]
            try:
                value, cpu = future.result()
            except BrokenProcessPool as err:
                raise WorkerError(f"{_job_name(i, keys)} could not be run: a worker process "
                                  f"died ({_one_line(err)})") from err
            add_reported(cpu)
            emit(i, value)
    except BaseException:
        _stop_workers(pool)
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
        lifeline_w.close()
        lifeline_r.close()


def _dask_client(address: str):
    try:
        import distributed
    except ImportError:
        raise ExecutorError("--scheduler", f"running on a Dask cluster needs dask.distributed, "
                            f"which is not installed: {CLUSTER_HINT}") from None
    try:
        return distributed, distributed.Client(address)
    except (OSError, TimeoutError, ValueError) as err:
        raise ExecutorError("--scheduler", f"cannot connect to the Dask scheduler at "
                            f"{address!r}: {_one_line(err)}") from None


def _run_dask(func, jobs, todo, emit, distributed, client, keys):
    infrastructure = tuple(t for t in (
        getattr(distributed, "KilledWorker", None),
        getattr(getattr(distributed, "scheduler", None), "KilledWorker", None),
        getattr(getattr(distributed, "client", None), "FutureCancelledError", None),
    ) if isinstance(t, type))
    from concurrent.futures import CancelledError

    infrastructure += (CancelledError, OSError)
    futures = []
    try:
        futures = [client.submit(accounted, func, jobs[i], pure=False) for i in todo]
        owner = {f.key: i for f, i in zip(futures, todo)}
        for future in distributed.as_completed(futures):
            i = owner[future.key]
            try:
                value, cpu = future.result()
            except infrastructure as err:
                raise WorkerError(f"{_job_name(i, keys)} could not be run on the cluster: "
                                  f"{type(err).__name__}: {_one_line(err)}") from err
            add_reported(cpu)
            emit(i, value)
    finally:
        if futures:
            try:
                client.cancel(futures)
            except Exception:  # pragma: no cover - best effort on the way out
                pass
        client.close()


def _check_options(workers, scheduler) -> None:
    if scheduler is not None and workers is not None:
        raise ExecutorError("--workers", "give --workers or --scheduler, not both")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise ExecutorError("--workers", f"must be a whole number of at least 1, not {workers!r}")
    if scheduler is not None and (not isinstance(scheduler, str) or not scheduler.strip()):
        raise ExecutorError("--scheduler", f"must be a scheduler address, not {scheduler!r}")


def run_jobs(func: Callable[[Any], Any], jobs: Sequence[Any], *, workers: int | None = None,
             scheduler: str | None = None,
             on_result: Callable[[int, Any], None] | None = None,
             results: ResultsFile | None = None, progress: bool | None = None,
             label: str = "jobs", unit: str = "jobs", job_cpu_s: float | None = None) -> list:
    """Run ``func(job)`` for every job (see the module docstring for the whole contract).

    Parameters
    ----------
    func : callable
        A module-level (picklable) function of one argument.
    jobs : sequence
        Its arguments (picklable).
    job_cpu_s : float, optional
        About how much CPU one job costs [s]: the default pool size weighs it against the
        workers' start-up (:func:`pool_size`).
    workers : int, optional
        Local processes (default :func:`pool_size`: the free cores, only as many as pay for
        their start-up; never more than the jobs to
        run); 1 runs in this process. Not with ``scheduler``.
    scheduler : str, optional
        Address of a Dask scheduler to run on instead.
    on_result : callable, optional
        ``on_result(index, value)`` in this process as each job finishes (not for jobs
        taken from the results file).
    results : ResultsFile, optional
        Append each finished job's record to this JSONL file; resume from it.
    progress : bool or None
        Progress line on stderr: True always, None only on a terminal, False never.
    label, unit : str
        Words of the progress line (``"sweep"``, ``"points"``).

    Returns
    -------
    list
        One value per job, in the order of ``jobs``.

    Raises
    ------
    ExecutorError
        Bad ``workers`` or ``scheduler``, Dask missing or unreachable (nothing was run).
    ResultsFileError
        The results file exists without ``resume``, is locked by another run, or is not a
        results file of this run (it is unchanged).
    WorkerError
        A worker died (results so far are kept).
    KeyboardInterrupt
        Ctrl-C: the workers were stopped; results so far are kept.
    """
    jobs = list(jobs)
    _check_options(workers, scheduler)
    values: list = [_MISSING] * len(jobs)
    keys = None
    store = None
    if results is not None:
        keys = [results.key(job) for job in jobs]
        if len(set(keys)) != len(keys):
            raise ValueError("run_jobs: two jobs have the same results key")
        store = _Results(results, keys)
    try:
        if store is not None:
            for i, key in enumerate(keys):
                if key in store.done:
                    values[i] = results.decode(jobs[i], store.done[key])
        todo = [i for i, v in enumerate(values) if v is _MISSING]
        if not todo:
            return values
        dask = _dask_client(scheduler) if scheduler is not None else None  # fail before writing
        try:
            if store is not None:
                store.start()
        except BaseException:
            if dask is not None:
                dask[1].close()
            raise
        bar = Progress(len(jobs), len(jobs) - len(todo), progress, label, unit)

        def emit(i: int, value) -> None:
            if store is not None:
                record = results.encode(jobs[i], value)
                if not isinstance(record, dict) or record.get("id") != keys[i]:
                    raise ValueError(f"run_jobs: the record of {_job_name(i, keys)} must be a "
                                     f"dict with that id")
                store.append(record)
            values[i] = value
            bar.update(bar.done + 1)
            if on_result is not None:
                on_result(i, value)

        try:
            if dask is not None:
                _run_dask(func, jobs, todo, emit, *dask, keys)
            else:
                n = min(workers or pool_size(len(todo), job_cpu_s), len(todo))
                if n == 1:
                    _run_here(func, jobs, todo, emit)
                else:
                    _run_pool(func, jobs, todo, emit, n, keys)
        finally:
            bar.close()
    finally:
        if store is not None:
            store.close()
    return values


def map_jobs(func, jobs, workers=None, progress=None, **options):
    """Run ``func(job)`` for every job on :func:`run_jobs`: the map the optimisers, the
    runway analysis, the chart and the figures share.

    In this process with one worker, else on a local process pool (orphan-free workers;
    Ctrl-C stops them at once).

    Parameters
    ----------
    func : callable
        A module-level (picklable) function.
    jobs : list
        Its arguments, one per call.
    workers : int, optional
        Processes (default: the cores this process may use, never more than the jobs);
        1 runs here.
    progress : callable, optional
        Called as ``progress(done, total)`` after each job run (not for jobs resumed from
        a results file).
    **options
        Passed to :func:`run_jobs`: ``results`` (a
        :class:`ResultsFile`), ``scheduler``, ``label``, ``unit``, and
        ``bar`` (its ``progress``: True, None = on a terminal, False; default False).

    Returns
    -------
    list
        The results, in the order of ``jobs``.
    """
    jobs = list(jobs)
    done = [0]

    def on_result(_index, _value):
        done[0] += 1
        if progress:
            progress(done[0], len(jobs))

    bar = options.pop("bar", False)
    return run_jobs(func, jobs, workers=workers, on_result=on_result, progress=bar,
                             **options)
