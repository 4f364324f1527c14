"""How many worker processes a job deserves, and what every worker's CPU came to.

Sizing
------
A fresh pool worker spends :data:`WORKER_STARTUP_CPU` before its first job, so the default
pool (:func:`pool_size`) takes no more workers than the cores the machine's load leaves free
(:func:`free_cores`) and the jobs, and only as many as keep that start-up within
:data:`POOL_OVERHEAD` of the work, from the caller's estimate of a job's CPU (written in
:data:`TAKEOFF_CPU`, one warm takeoff). Where more would not pay, one: the jobs run in the
calling process.

Accounting
----------
Pool workers are children of multiprocessing's forkserver, not of the command, so the
kernel's account of the command (``RUSAGE_CHILDREN``) never holds them; Dask workers are
other processes altogether. So each worker reports its own CPU with each job it ran
(:func:`accounted`: its start-up with the first, nested pools included) and
:func:`tree_cpu_time` adds what was reported to this process's own account.

Layer 8 (with :mod:`mjroll.executor`, which uses it).
"""

from __future__ import annotations

import os

__all__ = ["WORKER_STARTUP_CPU", "TAKEOFF_CPU", "POOL_OVERHEAD", "default_workers",
           "free_cores", "pool_size", "tree_cpu_time", "accounted", "add_reported"]


def default_workers() -> int:
    """The cores this process may run on (its CPU affinity), at least 1."""
    count = getattr(os, "process_cpu_count", None)
    if count is not None:
        return max(1, count() or 1)
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


WORKER_STARTUP_CPU = 2.0
"""[s] CPU a fresh pool worker spends before its first job: the interpreter, numpy, MuJoCo and
numba imported, the kernels loaded, the model compiled, the trims of its condition (about 2 s
measured by ``benchmarks/analysis_speed.py``: ``runway`` with 2 workers used 79 % more CPU
than with one, for no wall time)."""

TAKEOFF_CPU = 0.45
"""[s] CPU of one whole takeoff in a warm process (paper_fig5: 0.38-0.41 s, ``benchmarks/
cto_speed.py``), the unit the callers' job costs are written in."""

POOL_OVERHEAD = 0.15
"""The most the workers' start-up may add to the work, as a fraction of it, for the default
pool to take more than one worker."""


def free_cores() -> int:
    """The cores this process may use that the machine's load leaves free (at least 1): the
    affinity count less the 1-minute load average beyond this process's own runnable one."""
    cores = default_workers()
    try:
        load = os.getloadavg()[0]
    except (AttributeError, OSError):  # pragma: no cover - not on this platform
        return cores
    busy = max(0.0, load - 1.0)
    return max(1, min(cores, int(cores - busy + 0.5)))


def pool_size(n_jobs: int, job_cpu_s: float | None = None, cores: int | None = None) -> int:
    """The default number of worker processes for ``n_jobs`` jobs of about ``job_cpu_s`` CPU
    seconds each: no more than the free cores (:func:`free_cores`, or ``cores``) and the jobs,
    and only as many as pay: ``n`` workers cost ``n`` x :data:`WORKER_STARTUP_CPU` more than
    running here, allowed up to :data:`POOL_OVERHEAD` of the work. ``job_cpu_s`` None (the
    cost unknown): the free cores, at most one per job."""
    n = max(1, min(free_cores() if cores is None else cores, int(n_jobs)))
    if job_cpu_s is None:
        return n
    work = max(0.0, float(job_cpu_s)) * n_jobs
    while n > 1 and n * WORKER_STARTUP_CPU > POOL_OVERHEAD * work:
        n -= 1
    return n


_ACCOUNT = {"workers": 0.0}
"""CPU seconds the workers of this process's pools and Dask tasks reported (their start-up
and every job, nested pools included): :func:`tree_cpu_time`."""

_REPORTED = {"cpu": 0.0}
"""In a worker: how much of its own :func:`tree_cpu_time` it has reported so far."""


def tree_cpu_time() -> float:
    """CPU seconds (user + system) of this process, of its children that have ended and been
    waited for, and of every worker its pools and Dask tasks ran on (what they reported:
    pool workers are the forkserver's children, not this process's, so the kernel's account
    of this process never holds them)."""
    import resource

    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime + _ACCOUNT["workers"]


def accounted(func, job):
    """A job as a worker runs it: ``(value, cpu)``, ``cpu`` the worker's CPU since its last
    report (its start-up on its first job; nested pools included)."""
    value = func(job)
    now = tree_cpu_time()
    cpu, _REPORTED["cpu"] = now - _REPORTED["cpu"], now
    return value, cpu




def add_reported(cpu: float) -> None:
    """Add a worker's reported CPU [s] (from :func:`accounted`) to this process's account."""
    _ACCOUNT["workers"] += cpu
