"""Process-tree helpers for the tests that kill mjroll and those that count its CPU (Linux
/proc; psutil is not needed)."""

import os
import time


def _table():
    """pid -> (parent pid, state letter) of every process."""
    out = {}
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        try:
            with open(f"/proc/{name}/stat") as fh:
                text = fh.read()
        except OSError:
            continue
        fields = text[text.rindex(")") + 2:].split()
        out[int(name)] = (int(fields[1]), fields[0])
    return out


def descendants(pid):
    """Pids of every living descendant of ``pid`` (children, grandchildren, ...)."""
    table = _table()
    found, stack = [], [pid]
    while stack:
        parent = stack.pop()
        for child, (ppid, state) in table.items():
            if ppid == parent and state != "Z":
                found.append(child)
                stack.append(child)
    return found


def alive(pids):
    """The pids that still run (a zombie has exited: it only waits to be reaped)."""
    table = _table()
    return [p for p in pids if p in table and table[p][1] != "Z"]


def wait_for(predicate, timeout, step=0.05):
    """Poll ``predicate()`` until it is true or ``timeout`` [s] passed; its last value."""
    end = time.monotonic() + timeout
    while True:
        value = predicate()
        if value or time.monotonic() > end:
            return value
        time.sleep(step)


def session_cpu(proc, period=0.05):
    """Brute force: poll /proc for every process of ``proc``'s session (start it with
    ``start_new_session=True``: the command, its forkserver, pool or Dask workers and
    theirs) until ``proc`` ends; ``(cpu, n)``: the sum of each one's last utime + stime [s]
    (each may lose its last ``period``) and how many processes were seen."""
    tick = os.sysconf("SC_CLK_TCK")
    seen = {}
    while proc.poll() is None:
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            try:
                with open(f"/proc/{entry}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[3]) == proc.pid:        # the session id (field 6 of stat)
                seen[entry] = (int(fields[11]) + int(fields[12])) / tick
        time.sleep(period)
    return sum(seen.values()), len(seen)
