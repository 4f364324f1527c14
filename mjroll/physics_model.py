"""The physics model of a vehicle's MJCF scene: found, stripped of visual geoms, cached.

:func:`physics_model` compiles a scene without its visual-only geoms and keeps the compiled
model as a MuJoCo binary keyed by :func:`model_key` (the content hash of the scene and every
file it includes, and the MuJoCo version) in :func:`_cache_dir`. :func:`assets_dir` is the
folder of the bundled MJCF and vehicle data. Used by :class:`mjroll.vehicle.Vehicle`.

Layer 5 (with :mod:`mjroll.vehicle`): imports mujoco.
"""

from __future__ import annotations

import os
from pathlib import Path

import mujoco

__all__ = ["assets_dir", "model_key", "physics_model"]


def assets_dir() -> Path:
    """Folder holding the MJCF and vehicle data: bundled in the wheel, or the source tree."""
    here = Path(__file__).resolve().parent
    for candidate in (here / "_assets", here.parent / "assets"):
        if (candidate / "runway_scene.xml").is_file():
            return candidate
    raise FileNotFoundError(
        f"mjroll assets not found: looked in {here / '_assets'} and {here.parent / 'assets'}"
    )


def _included_files(path: Path, seen=None) -> list[Path]:
    """The MJCF file and every file it includes (recursively), for the model cache key."""
    import re

    seen = [] if seen is None else seen
    path = path.resolve()
    if path in seen:
        return seen
    seen.append(path)
    text = path.read_text(encoding="utf-8")
    for inc in re.findall(r"<include\s+file=\"([^\"]+)\"", text):
        _included_files(path.parent / inc, seen)
    return seen


def _cache_dir() -> Path | None:
    """Where compiled physics models are kept: ``$MJROLL_CACHE_DIR``, else
    ``~/.cache/mjroll`` (None if neither can be created)."""
    base = os.environ.get("MJROLL_CACHE_DIR")
    root = Path(base) if base else Path.home() / ".cache" / "mjroll"
    try:
        root.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    return root


_MODEL_KEYS: dict = {}


def model_key(path) -> str:
    """The content hash of an MJCF scene and its includes (what :func:`physics_model` caches
    it under)."""
    import hashlib

    path = Path(path)
    k = _MODEL_KEYS.get(str(path.resolve()))
    if k is None:
        h = hashlib.sha256(mujoco.__version__.encode())
        for f in _included_files(path):
            h.update(str(f.name).encode())
            h.update(f.read_bytes())
        k = _MODEL_KEYS[str(path.resolve())] = h.hexdigest()[:24]
    return k


def physics_model(path) -> mujoco.MjModel:
    """The MJCF scene without its visual-only geoms (``contype = conaffinity = 0``).

    Visual geoms carry no mass (``density = 0``) and collide with nothing, but MuJoCo still
    places them every step: 232 of the scene's 238 geoms are visual (runway markings, the
    aircraft's shape), and dropping them makes ``mj_step`` about 1.2x faster with identical
    results (bodies, joints, sites, sensors and inertias are unchanged). Rendering uses the
    full scene (:class:`Vehicle` with ``visual=True``).

    Deleting geoms through ``MjSpec`` costs ~0.2 s, so the compiled model is cached as a
    MuJoCo binary (``.mjb``) keyed by the content of the scene and its includes and by the
    MuJoCo version (:func:`_cache_dir`); a cache that cannot be written is skipped.
    """
    import hashlib

    path = Path(path)
    h = hashlib.sha256(mujoco.__version__.encode())
    for f in _included_files(path):
        h.update(str(f.name).encode())
        h.update(f.read_bytes())
    key = h.hexdigest()[:24]
    _MODEL_KEYS[str(path.resolve())] = key
    cache = None if os.environ.get("MJROLL_NO_CACHE") else _cache_dir()
    target = cache / f"physics-{path.stem}-{key}.mjb" if cache is not None else None
    if target is not None and target.is_file():
        try:
            return mujoco.MjModel.from_binary_path(os.fspath(target))
        except Exception:  # a damaged cache file: rebuild it below
            pass
    spec = mujoco.MjSpec.from_file(os.fspath(path))
    for g in [g for g in spec.geoms if g.contype == 0 and g.conaffinity == 0]:
        spec.delete(g)
    model = spec.compile()
    if target is not None:
        tmp = target.with_suffix(f".{os.getpid()}.tmp")
        try:
            mujoco.mj_saveModel(model, os.fspath(tmp), None)
            os.replace(tmp, target)
        except OSError:
            try:
                tmp.unlink()
            except OSError:
                pass
    return model
