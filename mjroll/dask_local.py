"""``--scheduler local`` / ``local:N``: a Dask LocalCluster on this machine for one command.

The commands take a Dask scheduler address; :func:`mjroll.cli.main` turns ``local`` (as many
workers as :func:`mjroll.workers.free_cores`) or ``local:N`` into the address of a
LocalCluster it starts for the command and closes after it (:class:`dask_cluster`): worker
processes with one thread each, Dask's statistical profiler off (:data:`DASK_WORKER_CONFIG`),
no dashboard, quiet logs. A cluster started elsewhere gets the same settings from its
environment (README, "Many cores and Dask").

Layer 8 (beside :mod:`mjroll.executor`, whose errors it raises).
"""

from __future__ import annotations

from mjroll.executor import CLUSTER_HINT, ExecutorError
from mjroll.workers import free_cores

__all__ = ["LOCAL_SCHEDULER", "DASK_WORKER_CONFIG", "local_workers", "dask_cluster"]

LOCAL_SCHEDULER = "local"
"""``--scheduler local`` (or ``local:N``): a Dask LocalCluster on this machine (:func:`dask_cluster`)."""

DASK_WORKER_CONFIG = {
    "distributed.worker.profile.enabled": False,    # the statistical profiler samples every
    "distributed.worker.profile.interval": "1h",    # thread's stack every 10 ms by default
}
"""Dask settings mjroll's LocalCluster workers get (the nannies pass them on); for workers of
a cluster started elsewhere, the same as environment variables
(``DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False``): README, "Dask"."""


def local_workers(scheduler) -> int | None:
    """The worker count of a ``local`` / ``local:N`` scheduler (``local``: the free cores),
    None for an address."""
    if not isinstance(scheduler, str):
        return None
    text = scheduler.strip().lower()
    if text == LOCAL_SCHEDULER:
        return free_cores()
    if text.startswith(LOCAL_SCHEDULER + ":"):
        count = text.split(":", 1)[1]
        if not count.isdigit() or int(count) < 1:
            raise ExecutorError("--scheduler", f"{scheduler!r}: 'local:N' needs a whole number "
                                f"of workers of at least 1 (or 'local', or a scheduler "
                                f"address such as tcp://host:8786)")
        return int(count)
    return None


class dask_cluster:
    """``with dask_cluster(scheduler) as address``: for ``local``/``local:N`` a Dask
    LocalCluster of that many single-threaded worker processes (profiler off, no dashboard,
    quiet logs) for the duration, and its address; any other value is passed through."""

    def __init__(self, scheduler):
        self.scheduler = scheduler
        self.cluster = None

    def __enter__(self):
        n = local_workers(self.scheduler)
        if n is None:
            return self.scheduler
        try:
            import dask
            import distributed
        except ImportError:
            raise ExecutorError("--scheduler", f"a local Dask cluster needs dask.distributed, "
                                f"which is not installed: {CLUSTER_HINT}") from None
        import logging

        with dask.config.set(DASK_WORKER_CONFIG):
            self.cluster = distributed.LocalCluster(
                n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                silence_logs=logging.ERROR)
        return self.cluster.scheduler_address

    def __exit__(self, *exc):
        if self.cluster is not None:
            try:
                self.cluster.close()
            except Exception:  # pragma: no cover - best effort on the way out
                pass
        return False
