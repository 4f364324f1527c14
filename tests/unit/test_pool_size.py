"""The default pool size (mjroll.workers.pool_size): the free cores, never more than the
jobs, and only as many workers as pay for their start-up (at most 15 % of the work).

Each case is worked by hand from the rule: ``n`` workers cost ``n x 2 s`` of start-up, which
must not exceed 15 % of ``jobs x job_cpu_s``."""

import pytest

from mjroll import dask_local, executor, workers


@pytest.mark.parametrize("jobs, cpu, cores, want", [
    (82, 0.06, 2, 1),     # runway at one speed: 4.9 s of work, 2 workers would add 4 s
    (12, 20.0, 2, 2),     # a chart of 12 conditions: 240 s, 4 s of start-up is 1.7 %
    (1, 100.0, 2, 1),     # one job: one worker, however long
    (11, 15.0, 2, 2),     # runway over 11 speeds: 165 s
    (4, 0.6, 2, 1),       # four CDP heights: 2.4 s
    (64, 0.45, 2, 2),     # 64 takeoffs: 28.8 s, 2 x 2 s = 4 s <= 4.32 s
    (55, 0.45, 2, 1),     # 24.75 s: 4 s > 3.71 s
    (100, 1.0, 8, 7),     # 100 s: 7 x 2 = 14 <= 15, 8 x 2 = 16 > 15
    (5, None, 4, 4),      # cost unknown: the free cores, at most one per job
    (2, None, 4, 2),
])
def test_pool_size(jobs, cpu, cores, want):
    assert workers.pool_size(jobs, cpu, cores=cores) == want


@pytest.mark.parametrize("load, cores, want", [(0.3, 2, 2), (1.0, 2, 2), (1.4, 2, 2), (1.6, 2, 1),
                                               (2.0, 2, 1), (3.5, 2, 1), (2.2, 4, 3)])
def test_free_cores_leave_the_machine_load(monkeypatch, load, cores, want):
    """This process counts as one runnable task of the load: 2 cores at load 2.0 have one
    core free beside it."""
    monkeypatch.setattr(workers.os, "getloadavg", lambda: (load, load, load))
    monkeypatch.setattr(workers, "default_workers", lambda: cores)
    assert workers.free_cores() == want


def test_the_default_uses_the_free_cores(monkeypatch):
    monkeypatch.setattr(workers.os, "getloadavg", lambda: (3.0, 3.0, 3.0))
    monkeypatch.setattr(workers, "default_workers", lambda: 2)
    assert workers.pool_size(12, 20.0) == 1   # the other core is busy: no pool


@pytest.mark.parametrize("text, want", [("local:3", 3), ("LOCAL:1", 1), ("tcp://h:8786", None),
                                        (None, None)])
def test_a_local_scheduler_names_its_workers(text, want):
    assert dask_local.local_workers(text) == want


def test_local_alone_takes_the_free_cores(monkeypatch):
    monkeypatch.setattr(dask_local, "free_cores", lambda: 5)
    assert dask_local.local_workers("local") == 5


@pytest.mark.parametrize("text", ["local:0", "local:x", "local:", "local:-2"])
def test_a_bad_local_scheduler_is_one_error(text):
    with pytest.raises(executor.ExecutorError) as err:
        dask_local.local_workers(text)
    assert str(err.value).startswith("--scheduler: ") and "local:N" in str(err.value)
