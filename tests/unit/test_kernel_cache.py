"""The kernels' cache is found wherever the package lies (mjroll.kernel_cache).

numba keys its own cache on the source file's path and modification time, so a cache built
while the wheel is built (in a temporary folder) would never be found in site-packages. These
tests copy the package to two places: kernels compiled by the first copy into a folder are
loaded, not compiled, by the second (numba's own hit and miss counters say so), and an edit
to a kernel source makes the second copy compile instead of reusing stale machine code.
"""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import mjroll
from mjroll import _jit, kernel_cache

PACKAGE = Path(mjroll.__file__).resolve().parent

pytestmark = pytest.mark.skipif(not _jit.JIT_ENABLED, reason="needs numba")

PROBE = """
import json
from mjroll.controllers.blocks import clamp
from mjroll import kernel_cache
clamp(2.0, 0.0, 1.0)
s = clamp.stats
print(json.dumps({"hits": sum(s.cache_hits.values()), "misses": sum(s.cache_misses.values()),
                  "folder": str(kernel_cache.folder())}))
"""


def _copy_package(dest: Path) -> Path:
    shutil.copytree(PACKAGE, dest / "mjroll", symlinks=False,
                    ignore=shutil.ignore_patterns("__pycache__", "_kernel_cache", "_assets",
                                                  "_scenarios"))
    return dest


def _probe(root: Path, cache: Path, home: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "MJROLL_NO_JIT")}
    env.update(PYTHONPATH=str(root), MJROLL_KERNEL_CACHE_BUILD=str(cache), HOME=str(home))
    out = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True,
                         text=True, cwd=root, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def test_a_cache_built_in_one_place_is_loaded_in_another(tmp_path):
    a = _copy_package(tmp_path / "a")
    b = _copy_package(tmp_path / "b")
    cache = tmp_path / "cache"
    first = _probe(a, cache, tmp_path)
    assert first["misses"] == 1 and first["hits"] == 0   # compiled, into the folder
    assert Path(first["folder"]) == cache
    second = _probe(b, cache, tmp_path)
    assert second["hits"] == 1 and second["misses"] == 0  # the other copy loads it

    # an edit to any kernel source (here a constant in layout.py) is a new source state
    layout = b / "mjroll" / "layout.py"
    layout.write_text(layout.read_text() + "\n_EDITED = 1\n")
    third = _probe(b, cache, tmp_path)
    assert third["misses"] == 1 and third["hits"] == 0


def test_the_shipped_folder_is_used_only_when_it_matches(tmp_path, monkeypatch):
    shipped = tmp_path / "shipped"
    shipped.mkdir()
    monkeypatch.setattr(kernel_cache, "shipped_dir", lambda: shipped)
    monkeypatch.setattr(kernel_cache, "user_root", lambda: tmp_path / "user")
    monkeypatch.delenv(kernel_cache.BUILD_ENV, raising=False)
    user = tmp_path / "user" / kernel_cache.build_facts()["source_hash"]
    assert kernel_cache._select() == user                 # no marker: per user
    facts = dict(kernel_cache.build_facts())
    (shipped / kernel_cache.MARKER).write_text(json.dumps(facts))
    assert kernel_cache._select() == shipped              # built here, for this state
    for key, other in (("numba", "0.0.1"), ("cpu", "another-cpu"), ("source_hash", "0" * 16)):
        (shipped / kernel_cache.MARKER).write_text(json.dumps({**facts, key: other}))
        assert kernel_cache._select() == user, key


def test_a_read_only_shipped_cache_is_copied_to_the_user_folder(tmp_path, monkeypatch):
    if os.geteuid() == 0:
        monkeypatch.setattr(kernel_cache, "_writable", lambda path: False)
    shipped = tmp_path / "shipped"
    shipped.mkdir()
    (shipped / kernel_cache.MARKER).write_text(json.dumps(kernel_cache.build_facts()))
    (shipped / "forces.flight_wrench-mjroll.forces-309.py311.nbi").write_bytes(b"x")
    monkeypatch.setattr(kernel_cache, "shipped_dir", lambda: shipped)
    monkeypatch.setattr(kernel_cache, "user_root", lambda: tmp_path / "user")
    monkeypatch.delenv(kernel_cache.BUILD_ENV, raising=False)
    shipped.chmod(0o555)
    try:
        got = kernel_cache._select()
    finally:
        shipped.chmod(0o755)
    assert got.parent == tmp_path / "user"
    assert (got / "forces.flight_wrench-mjroll.forces-309.py311.nbi").read_bytes() == b"x"
    assert kernel_cache._matches(got)


def test_old_source_states_are_pruned(tmp_path):
    root = tmp_path / "user"
    for i in range(6):
        (root / f"old{i}").mkdir(parents=True)
        os.utime(root / f"old{i}", (1000 + i, 1000 + i))
    (root / "now").mkdir()
    kernel_cache._prune(root, "now")
    left = sorted(p.name for p in root.iterdir())
    assert left == ["now", "old4", "old5"]   # KEEP_USER_FOLDERS = 3, the current one included


def test_the_compile_is_announced_once(tmp_path, monkeypatch, capsys):
    import io

    import mjroll.kernel_warm

    calls = []
    monkeypatch.setattr(kernel_cache, "_state", {**kernel_cache._state, "folder": tmp_path})
    monkeypatch.setattr(mjroll.kernel_warm, "warm", lambda: calls.append(1))
    stream = io.StringIO()
    mjroll.kernel_warm.ensure_ready(stream)
    assert calls == [1] and "compiling the flight kernels" in stream.getvalue()
    assert kernel_cache.ready()
    stream = io.StringIO()
    assert mjroll.kernel_warm.ensure_ready(stream) == 0.0
    assert calls == [1] and stream.getvalue() == ""


def test_a_fresh_process_announces_the_compile(tmp_path):
    """ensure_ready in a new process, before anything imported numba, sees an empty cache
    (it once took "numba not loaded yet" for "nothing to announce" and compiled silently)."""
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "MJROLL_NO_JIT")}
    env.update(HOME=str(tmp_path), **{kernel_cache.BUILD_ENV: str(tmp_path / "empty")})
    code = ("import sys, mjroll.kernel_warm as kw; kw.warm = lambda: None; "
            "kw.ensure_ready(sys.stdout); kw.ensure_ready(sys.stdout)")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                         text=True, check=True).stdout
    assert out.count("compiling the flight kernels") == 1, out
