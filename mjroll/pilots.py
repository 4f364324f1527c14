"""Pilot plug-ins: found by registered name, or (with an explicit opt-in) by a code path.

A scenario names its pilot in ``pilot.controller``:

``none``
    No pilot (controls held at their initial values; ``parked``, ``tow``, ``fixed_controls``).
A registered name, e.g. ``paper``
    A class registered in the entry-point group :data:`ENTRY_POINT_GROUP` (``mjroll.pilots``),
    the Python plug-in convention: a package that provides a pilot declares, in its
    ``pyproject.toml``::

        [project.entry-points."mjroll.pilots"]
        my_pilot = "my_package.my_module:MyPilot"

    mjroll registers its own paper pilot as ``paper``
    (``mjroll.controllers.paper_pilot:PaperPilot``). The built-in names also work from a
    source checkout that was never installed (no package metadata).
``module.path:ClassName``
    Imports and runs code named in the scenario file. Because a scenario file is data that
    may come from someone else, this needs an explicit opt-in: the CLI flag
    ``--allow-pilot-code`` or the environment variable ``MJROLL_ALLOW_PILOT_CODE=1``
    (:data:`ALLOW_CODE_ENV`). Without it the scenario is refused before anything is imported.

A pilot class must have ``reset(observation, command, controls)`` and
``step(observation, command, controls)`` methods (:class:`mjroll.types.Pilot`) and a
constructor that accepts the keyword arguments ``dt`` [s], ``gain_scale`` [-] and
``gains_file`` (a path or None). :func:`resolve_pilot` checks all of this and raises
:class:`PilotError` (a ``ValueError``) with a one-line message naming the scenario file, the
key, the value and what is allowed, so ``mjroll validate`` refuses what ``mjroll run`` would.
A pilot may also offer a class method ``check(dt, gain_scale, gains_file)`` that refuses what
its constructor would without building it (the paper pilot's loads and checks its gains but
imports no kernels): :func:`mjroll.runnable.check_runnable` calls it when present, and
otherwise builds the pilot once.

Layer 3 (with config and types): no mujoco, no simulation imports.
"""

from __future__ import annotations

import importlib
import inspect
import functools
import os
import re

from mjroll.errors import InputDataError

__all__ = ["ENTRY_POINT_GROUP", "ALLOW_CODE_ENV", "BUILTIN_PILOTS", "NAME_RE", "CODE_PATH_RE",
           "REQUIRED_METHODS", "REQUIRED_KWARGS", "PilotError", "code_allowed", "allow_code",
           "registered_pilots", "check_pilot_class", "resolve_pilot"]

ENTRY_POINT_GROUP = "mjroll.pilots"
ALLOW_CODE_ENV = "MJROLL_ALLOW_PILOT_CODE"

BUILTIN_PILOTS = {"paper": "mjroll.controllers.paper_pilot:PaperPilot"}
"""mjroll's own pilots: the same as its entry points, for an uninstalled source checkout."""

NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")
CODE_PATH_RE = re.compile(r"^[A-Za-z_]\w*(\.[A-Za-z_]\w*)*:[A-Za-z_]\w*$", re.ASCII)
REQUIRED_METHODS = ("reset", "step")
REQUIRED_KWARGS = ("dt", "gain_scale", "gains_file")


class PilotError(InputDataError):
    """A pilot that cannot be used; ``str()`` is one line naming the file, key and value."""


def code_allowed() -> bool:
    """True when running pilot code named by a ``module:Class`` path is allowed."""
    return os.environ.get(ALLOW_CODE_ENV, "").strip().lower() in ("1", "true", "yes", "on")


def allow_code(allowed: bool = True) -> None:
    """Set the opt-in for this process and the processes it starts (the CLI flag does this)."""
    if allowed:
        os.environ[ALLOW_CODE_ENV] = "1"
    else:
        os.environ.pop(ALLOW_CODE_ENV, None)


def registered_pilots() -> dict[str, str]:
    """Registered pilot names -> ``module:Class`` targets (entry points plus the built-ins)."""
    return dict(_registered_pilots())


@functools.lru_cache(maxsize=1)
def _registered_pilots() -> dict[str, str]:
    # the installed packages do not change while this process runs; entry_points() costs
    # ~10 ms, and every run asks twice
    names = dict(BUILTIN_PILOTS)
    try:
        from importlib.metadata import entry_points

        for ep in entry_points(group=ENTRY_POINT_GROUP):
            names.setdefault(ep.name, ep.value)
    except Exception:  # pragma: no cover - broken metadata of some other package
        pass
    return names


def _where(source: str) -> str:
    return f"{source}: pilot.controller"


def _import_class(target: str, source: str, shown: str):
    module_name, _, class_name = target.partition(":")
    try:
        module = importlib.import_module(module_name)
    except Exception as exc:  # ImportError, or an error raised while importing it
        raise PilotError(f"{_where(source)} = {shown!r}: cannot import {module_name!r} "
                         f"({type(exc).__name__}: {exc})") from None
    cls = getattr(module, class_name, None)
    if cls is None:
        raise PilotError(f"{_where(source)} = {shown!r}: {module_name!r} has no {class_name!r}")
    return cls


def check_pilot_class(cls, source: str = "scenario", shown: str = "") -> None:
    """Raise :class:`PilotError` unless ``cls`` looks like a pilot class (see module doc)."""
    label = f"{_where(source)} = {shown!r}"
    if not inspect.isclass(cls):
        raise PilotError(f"{label}: is not a class (a pilot is a class with reset() and step())")
    missing = [m for m in REQUIRED_METHODS if not callable(getattr(cls, m, None))]
    if missing:
        raise PilotError(f"{label}: {cls.__module__}.{cls.__qualname__} is not a pilot: it has "
                         f"no {' or '.join(m + '()' for m in missing)} method")
    try:
        sig = inspect.signature(cls)
    except (TypeError, ValueError):
        raise PilotError(f"{label}: the constructor's signature cannot be read; a pilot takes "
                         f"the keyword arguments {', '.join(REQUIRED_KWARGS)}") from None
    params = sig.parameters.values()
    if not any(p.kind is p.VAR_KEYWORD for p in params):
        names = {p.name for p in params if p.kind in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD)}
        lacking = [k for k in REQUIRED_KWARGS if k not in names]
        if lacking:
            raise PilotError(f"{label}: the constructor does not take the keyword argument(s) "
                             f"{', '.join(lacking)} (a pilot takes {', '.join(REQUIRED_KWARGS)})")


def resolve_pilot(spec: str, source: str = "scenario"):
    """The pilot class for ``pilot.controller = spec``; :class:`PilotError` if it cannot be used.

    ``spec`` is a registered name or, with the opt-in, a ``module.path:ClassName``. ``none``
    is not a pilot (the caller handles it).
    """
    registry = registered_pilots()
    if spec in registry:
        cls = _import_class(registry[spec], source, spec)
    elif CODE_PATH_RE.match(spec or ""):
        if not code_allowed():
            raise PilotError(
                f"{_where(source)} = {spec!r}: a 'module:Class' pilot runs code named in the "
                f"scenario file, which needs an explicit opt-in (mjroll --allow-pilot-code, or "
                f"{ALLOW_CODE_ENV}=1); registered pilots: {', '.join(sorted(registry))}")
        cls = _import_class(spec, source, spec)
    else:
        raise PilotError(f"{_where(source)} = {spec!r}: not a registered pilot; registered: "
                         f"{', '.join(sorted(registry))} (or 'none', or 'module.path:ClassName' "
                         f"with --allow-pilot-code)")
    check_pilot_class(cls, source, spec)
    return cls
