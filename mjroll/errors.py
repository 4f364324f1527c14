"""The one error base of every input problem: :class:`InputDataError`.

Every loader of mjroll (scenarios, vehicle manifests, force, gear and gains data, sweep and
chart specs, command-line values) raises a subclass of :class:`InputDataError`, whose
``str()`` is one line naming the file, the key, the value and what is allowed::

    FILE: KEY = VALUE: WHAT IS ALLOWED
    FILE: KEY: WHAT IS WRONG / ALLOWED
    FILE: WHAT IS WRONG

The command line catches this base once and prints ``mjroll: error: MESSAGE`` on stderr with
exit status 2. A subclass may be raised with one ready-made message (``AircraftDataError(
"forces.yaml: wing.area_m2 = 0: ...")``) or with the parts as keywords
(``file=, key=, value=, allowed=``), which are then also kept as attributes for callers.

Layer 1: imports only the standard library.
"""

from __future__ import annotations

import math
import reprlib
from typing import Any

__all__ = ["InputDataError", "NO_VALUE", "one_line", "show"]

NO_VALUE = object()
"""Sentinel: the error has no offending value (``value=None`` is the YAML value null)."""

_SHORT = reprlib.Repr()
_SHORT.maxstring = 60
_SHORT.maxother = 60
_SHORT.maxlist = _SHORT.maxdict = _SHORT.maxtuple = _SHORT.maxset = 6
_SHORT.maxlevel = 3


def one_line(text: Any) -> str:
    """Escape anything that would break a one-line message (newlines, control characters)."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in str(text))


def show(value: Any) -> str:
    """A short, YAML-flavoured, bounded rendering of a user value for an error message."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        if abs(value) < 10**30:
            return str(value)
        return f"<integer of {value.bit_length()} bits>"
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    try:
        return _SHORT.repr(value)
    except Exception:  # pragma: no cover - defensive: reprlib on exotic objects
        return f"<{type(value).__name__}>"


def format_message(file=None, key=None, value=NO_VALUE, allowed="", origin=None) -> str:
    """``FILE: KEY = VALUE (from ORIGIN): ALLOWED`` with the missing parts left out."""
    parts = [one_line(file)] if file is not None else []
    if key is not None:
        text = one_line(key)
        if value is not NO_VALUE:
            text += " = " + one_line(show(value))
        if origin:
            text += f" (from {origin})"
        parts.append(text)
    elif value is not NO_VALUE:
        parts.append(one_line(show(value)))
    if allowed:
        parts.append(one_line(allowed))
    return ": ".join(parts)


class InputDataError(ValueError):
    """Bad input (a file, a key, a value): the base of every loader's error. One-line ``str``.

    Parameters
    ----------
    message : str, optional
        A ready-made one-line message; when left out it is built from the parts.
    file, key, value, allowed, origin
        Where (the file, a dotted key), what (the value as written) and what is allowed;
        ``origin`` is ``'--set'`` when an override caused it.

    Attributes
    ----------
    file, key, value, allowed, origin, has_value
        The parts (None when not given; ``has_value`` says whether ``value`` was given).
    """

    def __init__(self, message: str | None = None, *, file=None, key=None, value=NO_VALUE,
                 allowed: str = "", origin=None):
        # a subclass may have set some parts itself before calling this: keep those
        given = {"file": None if file is None else str(file), "key": key,
                 "allowed": allowed or None, "origin": origin}
        for name, part in given.items():
            if part is not None or not hasattr(self, name):
                setattr(self, name, part)
        if self.allowed is None:
            self.allowed = ""
        if value is not NO_VALUE or not hasattr(self, "value"):
            self.has_value = value is not NO_VALUE
            self.value = value if self.has_value else None
        elif not hasattr(self, "has_value"):
            self.has_value = True
        if message is None:
            message = format_message(self.file, key, value, allowed, origin)
        self.message = one_line(message)
        super().__init__(self.message)

    def __str__(self) -> str:
        return self.message

    def __reduce__(self):  # picklable across process pools, whatever a subclass's __init__
        return (_rebuild, (type(self), self.__dict__.copy()))


def _rebuild(cls, state):
    err = cls.__new__(cls)
    ValueError.__init__(err, state.get("message", ""))
    err.__dict__.update(state)
    return err
