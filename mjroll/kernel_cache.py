"""Where numba keeps the compiled flight kernels: built at install and shipped in the wheel,
else compiled once per user, announced, in the main process before any worker starts.

Why
---
Compiling the kernels (the force model, the gear, the pilot and the takeoff loop) costs about
a minute of CPU. numba's own cache keys each kernel on its source file's path and
modification time, so a cache compiled while the wheel is built (in a temporary folder) is
never found once the files sit in ``site-packages``. :class:`PackageLocator` keys them on
what they are instead: the SHA-256 of every kernel source (:func:`kernel_source_hash`)
and each kernel's place in the package (module and line), so the same machine code is found
wherever the package lies. numba's index still checks its own version, the Python version,
the CPU (name and features) and each kernel's bytecode; a mismatch recompiles, never reuses.

Folders
-------
``mjroll/_kernel_cache/`` (shipped)
    Written by the wheel build (``hatch_build.py`` runs :func:`mjroll.kernel_warm.warm` with
    :data:`BUILD_ENV` set to the folder); :data:`MARKER` records the source hash, numba,
    Python and CPU it was built for. Used when all four match this process, else ignored.
``~/.cache/mjroll/numba/<source hash>/`` (per user)
    When there is no usable shipped cache (an editable install, an edit, another CPU, another
    numba). If the shipped folder matches but cannot be written, its files are copied here
    first. Older source-hash folders than the newest :data:`KEEP_USER_FOLDERS` are removed.

``NUMBA_CACHE_DIR``, when set, wins: numba's own locators are used as they are.

Complete or not
---------------
:func:`ready` says whether the selected folder holds a whole warm-up's kernels (:data:`MARKER`
written after one). Commands that fly call :func:`mjroll.kernel_warm.ensure_ready` first: if not, one line on
stderr ("compiling the flight kernels, once: about a minute of CPU"), the warm-up, a line with
the time it took; pool workers then only load.

Layer 1 (below :mod:`mjroll._jit`, which calls :func:`install` once numba is imported):
imports numba only inside its functions.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import sys
from pathlib import Path

__all__ = ["KERNEL_FEEDS", "kernel_sources", "kernel_source_hash", "BUILD_ENV", "MARKER", "KEEP_USER_FOLDERS", "build_facts", "shipped_dir",
           "user_root", "folder", "install", "ready", "mark_ready"]

BUILD_ENV = "MJROLL_KERNEL_CACHE_BUILD"
"""Set by the wheel build to the folder the warm-up writes its cache into."""

MARKER = "mjroll_kernels.json"
KEEP_USER_FOLDERS = 3
SHIPPED_NAME = "_kernel_cache"

_HERE = Path(__file__).resolve().parent
_state: dict = {"folder": None, "installed": False, "facts": None}

KERNEL_FEEDS = ("layout.py", "units.py", "rotor_algebra.py", "rotor_params.py",
                "airframe_params.py")
"""Files without kernels of their own whose constants the kernels compile in."""


def kernel_sources() -> list[Path]:
    """The source files whose edits must not reuse cached machine code: every module of the
    package and of its pilots that uses :mod:`mjroll._jit`, and :data:`KERNEL_FEEDS`."""
    here = _HERE
    out = []
    for folder in (here, here / "controllers"):
        for path in sorted(folder.glob("*.py")):
            if path.name in KERNEL_FEEDS or b"_jit" in path.read_bytes():
                out.append(path)
    return out


def kernel_source_hash() -> str:
    """SHA-256 (16 hex digits) over the names and contents of :func:`kernel_sources`."""
    h = hashlib.sha256()
    for path in kernel_sources():
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


def _roots() -> list[tuple[Path, str]]:
    """Folders whose kernels the locator serves, each with the tag its cache files carry."""
    return [((_HERE / "controllers").resolve(), "controllers"), (_HERE, "mjroll")]


def _tag(py_file: str) -> str | None:
    """``mjroll.forces`` / ``controllers.paper_kernel`` for a file of the package, else None."""
    try:
        path = Path(py_file).resolve()
    except (OSError, ValueError):
        return None
    for root, name in _roots():
        if path.parent == root:
            return f"{name}.{path.stem}"
    return None


def build_facts() -> dict:
    """What a compiled cache is valid for: the kernel sources, numba, Python and the CPU."""
    if _state["facts"] is None:
        import numba
        from llvmlite import binding

        try:
            features = binding.get_host_cpu_features().flatten()
        except RuntimeError:  # pragma: no cover - llvmlite cannot read the features
            features = ""
        _state["facts"] = {
            "source_hash": kernel_source_hash(),
            "numba": numba.__version__,
            "python": "%d.%d%s" % (sys.version_info[0], sys.version_info[1],
                                   getattr(sys, "abiflags", "")),
            "cpu": binding.get_host_cpu_name(),
            "cpu_features": features,
        }
    return _state["facts"]


def shipped_dir() -> Path:
    return _HERE / SHIPPED_NAME


def user_root() -> Path:
    return Path.home() / ".cache" / "mjroll" / "numba"


def _marker_facts(path: Path) -> dict | None:
    try:
        return json.loads((path / MARKER).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def _matches(path: Path) -> bool:
    facts = _marker_facts(path)
    if not isinstance(facts, dict):
        return False
    return {k: facts.get(k) for k in build_facts()} == build_facts()


def _writable(path: Path) -> bool:
    return os.access(path, os.W_OK | os.X_OK)


def _prune(root: Path, keep: str) -> None:
    """Remove source-hash folders older than the newest KEEP_USER_FOLDERS (never ``keep``)."""
    try:
        folders = sorted((p for p in root.iterdir() if p.is_dir() and p.name != keep),
                         key=lambda p: p.stat().st_mtime, reverse=True)
    except OSError:
        return
    for old in folders[KEEP_USER_FOLDERS - 1:]:
        shutil.rmtree(old, ignore_errors=True)


def _select() -> Path | None:
    build = os.environ.get(BUILD_ENV)
    if build:
        path = Path(build)
        path.mkdir(parents=True, exist_ok=True)
        return path
    shipped = shipped_dir()
    usable = shipped.is_dir() and _matches(shipped)
    if usable and _writable(shipped):
        return shipped
    root = user_root()
    path = root / build_facts()["source_hash"]
    try:
        fresh = not path.exists()
        path.mkdir(parents=True, exist_ok=True)
        if usable and fresh:  # a read-only shipped cache: start from its files
            for item in shipped.iterdir():
                if item.is_file():
                    shutil.copy2(item, path / item.name)
        if fresh:
            _prune(root, path.name)
    except OSError:
        return None  # no writable home: numba's own locators decide
    return path


def folder() -> Path | None:
    """The folder this process's kernels are cached in (None: numba's own choice)."""
    return _state["folder"]


def install() -> None:
    """Put :class:`PackageLocator` first in numba's list (once; a no-op under
    ``NUMBA_CACHE_DIR``, which numba's own locators honour)."""
    if _state["installed"] or os.environ.get("NUMBA_CACHE_DIR"):
        return
    _state["installed"] = True
    _state["folder"] = _select()
    if _state["folder"] is None:
        return
    from numba.core import caching

    class PackageLocator(caching._CacheLocator):
        """A kernel of this package, cached by content and place, not by path and time."""

        def __init__(self, py_func, tag):
            self._where = f"{tag}-{py_func.__code__.co_firstlineno}"

        def ensure_cache_path(self):
            os.makedirs(_state["folder"], exist_ok=True)

        def get_cache_path(self):
            return str(_state["folder"])

        def get_source_stamp(self):
            return build_facts()["source_hash"]

        def get_disambiguator(self):
            return self._where

        @classmethod
        def from_function(cls, py_func, py_file):
            tag = _tag(py_file)
            if tag is None or _state["folder"] is None:
                return None
            return cls(py_func, tag)

    caching.CacheImpl._locator_classes.insert(0, PackageLocator)


def ready() -> bool:
    """Whether the cache folder holds a completed warm-up for this source state and machine
    (always True without numba or under ``NUMBA_CACHE_DIR``: nothing to announce)."""
    path = folder()
    if not _state["installed"] or path is None:
        return True
    return _matches(path)


def mark_ready() -> None:
    path = folder()
    if path is None:
        return
    tmp = path / (MARKER + ".tmp")
    tmp.write_text(json.dumps(build_facts(), indent=1) + "\n", encoding="utf-8")
    os.replace(tmp, path / MARKER)
