"""The one strict YAML reader of mjroll: every YAML input goes through :func:`read_yaml`.

Scenarios, vehicle manifests (``vehicle.yaml``), force and gear data (``forces.yaml``,
``gear.yaml``), pilot gains, sweep and chart specs and ``--set`` values are all read here, with
one set of rules:

- **Safe**: PyYAML's safe constructors only (no Python objects).
- **No duplicate keys**, at any depth (PyYAML keeps the last one silently, so a second
  ``radius_m:`` line would change the answer unseen).
- **No aliases** (``*name``, and so no ``<<`` merge keys): a data file of mjroll has no need
  for them, and aliases make a "billion laughs" bomb of a few hundred bytes. The value an
  alias points to is refused when it is met the second time, before anything is expanded
  (an anchor ``&name`` that no alias uses changes nothing and is let through).
- **Bounded**: at most :data:`MAX_FILE_BYTES` bytes, UTF-8, nesting limited by the recursion
  limit (refused, not a crash).
- **YAML 1.2 core scalars, with the YAML 1.1 traps refused**:

  ========================  =================================  =======================
  written                   plain PyYAML (YAML 1.1)            here
  ========================  =================================  =======================
  ``1e6``, ``-2.5E-3``      the text '1e6'                     the float 1000000.0
  ``yes no on off y n``     booleans                           text (so a number or a
                                                               true/false key refuses
                                                               it by name)
  ``true false`` (any case  booleans                           booleans
  of True/TRUE)
  ``010``, ``-07``          octal 8, -7                        refused (write 10, or
                                                               quote it for text)
  ``0x1F``, ``0o17``        hex / octal integers               refused (write decimal)
  ``1:30``                  sexagesimal 90                     refused (write 90, or
                                                               quote it)
  ``1_000``                 1000                               refused (write 1000)
  ``2024-05-01``            a date                             text
  ``~``, ``null``, empty    null                               null
  ``.inf``, ``.nan``        float inf / nan                    float (loaders refuse
                                                               non-finite values)
  ========================  =================================  =======================

Every problem raises the caller's error class (a subclass of
:class:`mjroll.errors.InputDataError`; :class:`YamlInputError` by default) with one line::

    FILE: not valid YAML: line L, column C: PROBLEM

:func:`load` is the same parser on text, raising ``yaml.YAMLError`` subclasses (the
refusals are ``yaml.MarkedYAMLError`` with the line and column), for callers that word
their own message.

Layer 1: imports only the standard library, PyYAML and :mod:`mjroll.errors`.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml
from yaml.composer import Composer
from yaml.constructor import ConstructorError, SafeConstructor
from yaml.nodes import MappingNode
from yaml.parser import Parser
from yaml.reader import Reader
from yaml.resolver import Resolver
from yaml.scanner import Scanner

from mjroll.errors import InputDataError, show

__all__ = ["MAX_FILE_BYTES", "YamlInputError", "load", "parse_yaml", "read_text", "read_yaml"]

MAX_FILE_BYTES = 1_000_000
"""Largest YAML file read [bytes]; mjroll's data files are a few kB (forces.yaml ~30 kB)."""


class YamlInputError(InputDataError):
    """A YAML file that cannot be read or parsed under the strict rules (one line)."""


_TRAP_TAG = "tag:mjroll,2026:yaml11-trap"
_TRAPS = (
    ("a leading zero", re.compile(r"^[-+]?0[0-9]+$"),
     "YAML 1.1 reads it as octal, YAML 1.2 as decimal; write the number without the leading "
     "zero, or quote it for text"),
    ("a hexadecimal, octal or binary prefix", re.compile(r"^[-+]?0[xXoObB][0-9a-fA-F_]+$"),
     "write the number in decimal"),
    ("a sexagesimal (base 60) number", re.compile(r"^[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?$"),
     "YAML 1.1 reads 1:30 as 90; write the number itself, or quote it for text"),
    ("digit separators", re.compile(r"^[-+]?(?:[0-9]+_[0-9_]*|[0-9_]*_[0-9]+)(?:\.[0-9_]*)?(?:[eE][-+]?[0-9]+)?$"),
     "write the number without underscores (1000, not 1_000)"),
)


class _StrictResolver(Resolver):
    """YAML 1.2 core-schema scalars (null, bool, int, float) plus the YAML 1.1 trap forms."""


_StrictResolver.yaml_implicit_resolvers = {}
for _tag, _regexp, _first in (
        (_TRAP_TAG, "|".join(f"(?:{t[1].pattern})" for t in _TRAPS), "-+0123456789"),
        ("tag:yaml.org,2002:bool", r"^(?:true|True|TRUE|false|False|FALSE)$", "tTfF"),
        ("tag:yaml.org,2002:null", r"^(?:~|null|Null|NULL|)$", ["~", "n", "N", ""]),
        ("tag:yaml.org,2002:int", r"^[-+]?(?:0|[1-9][0-9]*)$", "-+0123456789"),
        ("tag:yaml.org,2002:float",
         r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
         r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$", "-+.0123456789")):
    _StrictResolver.add_implicit_resolver(_tag, re.compile(_regexp), list(_first))


class _StrictConstructor(SafeConstructor):
    """Safe constructors; duplicate keys and the YAML 1.1 trap forms refused."""

    def construct_object(self, node, deep=False):
        # an alias (*name) is the anchored node itself, met a second time: refused before
        # anything is expanded, so an alias bomb costs nothing
        if node in self.constructed_objects or node in self.recursive_objects:
            raise ConstructorError(
                None, None, f"a value written at line {node.start_mark.line + 1} is used again "
                "through an alias (*name); mjroll data files do not use anchors and aliases "
                "(write the value again)", node.start_mark)
        return super().construct_object(node, deep=deep)

    def construct_mapping(self, node, deep=False):
        if not isinstance(node, MappingNode):
            raise ConstructorError(None, None, f"expected a mapping, found {node.id}",
                                   node.start_mark)
        mapping: dict = {}
        first_line: dict = {}
        for key_node, value_node in node.value:
            key = self.construct_object(key_node, deep=deep)
            try:
                hash(key)
            except TypeError:
                raise ConstructorError("while constructing a mapping", node.start_mark,
                                       "found an unhashable key (a list or mapping used as a "
                                       "key)", key_node.start_mark) from None
            if key in mapping:
                raise ConstructorError(
                    "while constructing a mapping", node.start_mark,
                    f"duplicate key {show(key)} (first given on line {first_line[key] + 1}); "
                    "give each key once", key_node.start_mark)
            first_line[key] = key_node.start_mark.line
            mapping[key] = self.construct_object(value_node, deep=deep)
        return mapping

    def construct_trap(self, node):
        text = self.construct_scalar(node)
        for what, regexp, hint in _TRAPS:
            if regexp.match(text):
                raise ConstructorError(None, None, f"{show(text)} is written with {what}; {hint}",
                                       node.start_mark)
        raise ConstructorError(None, None, f"{show(text)}: ambiguous number", node.start_mark)

    def construct_yaml_int(self, node):
        try:
            return super().construct_yaml_int(node)
        except ValueError as exc:  # int() refusing a 5000-digit literal
            raise ConstructorError(None, None, f"integer not accepted: {exc}",
                                   node.start_mark) from None


_StrictConstructor.add_constructor(_TRAP_TAG, _StrictConstructor.construct_trap)
_StrictConstructor.add_constructor("tag:yaml.org,2002:int", _StrictConstructor.construct_yaml_int)
# no merge keys, no "=" value key (nothing resolves to those tags any more)


try:
    from yaml.cyaml import CParser as _CParser
except ImportError:  # pragma: no cover - PyYAML built without libyaml
    _CParser = None

if _CParser is not None:  # libyaml's parser: 10x faster than the Python one, same nodes
    class StrictLoader(_CParser, _StrictConstructor, _StrictResolver):
        """The strict loader (see the module docstring); use :func:`load` or :func:`read_yaml`."""

        def __init__(self, stream):
            _CParser.__init__(self, stream)
            _StrictConstructor.__init__(self)
            _StrictResolver.__init__(self)
else:  # pragma: no cover - PyYAML built without libyaml
    class StrictLoader(Reader, Scanner, Parser, Composer, _StrictConstructor, _StrictResolver):
        """The strict loader (see the module docstring); use :func:`load` or :func:`read_yaml`."""

        def __init__(self, stream):
            Reader.__init__(self, stream)
            Scanner.__init__(self)
            Parser.__init__(self)
            Composer.__init__(self)
            _StrictConstructor.__init__(self)
            _StrictResolver.__init__(self)


def load(text: str) -> Any:
    """Parse one YAML document under the strict rules; raises ``yaml.YAMLError`` subclasses
    (``RecursionError`` is turned into one too)."""
    loader = StrictLoader(text)
    try:
        return loader.get_single_data()
    except RecursionError:
        raise yaml.YAMLError("nested too deeply") from None
    finally:
        loader.dispose()


def _yaml_problem(exc: BaseException) -> str:
    if isinstance(exc, yaml.MarkedYAMLError):
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        return where + (exc.problem or exc.context or "syntax error")
    first = str(exc).strip().splitlines()[:1] or ["syntax error"]
    return first[0]


def parse_yaml(text: str, source: str, error: type = YamlInputError) -> Any:
    """:func:`load` with every problem raised as ``error(file=source, allowed=...)``.

    An empty document gives None (the caller says what it expected)."""
    if not isinstance(text, str):
        raise error(file=source, allowed=f"expected YAML text, got {type(text).__name__}")
    try:
        return load(text)
    except yaml.YAMLError as exc:
        raise error(file=source, allowed=f"not valid YAML: {_yaml_problem(exc)}") from None
    except Exception as exc:  # defensive: a constructor refusing an exotic scalar
        first = str(exc).strip().splitlines()[:1] or [""]
        raise error(file=source,
                    allowed=f"not valid YAML: {type(exc).__name__}: {first[0]}") from None


def read_text(path, source: str | None = None, error: type = YamlInputError,
              max_bytes: int = MAX_FILE_BYTES) -> str:
    """A small UTF-8 file's text; ``error`` (one line) if it cannot be read, is larger than
    ``max_bytes`` or is not UTF-8."""
    source = str(path) if source is None else source
    try:
        with open(path, "rb") as fh:
            data = fh.read(max_bytes + 1)
    except FileNotFoundError:
        raise error(file=source, allowed="cannot read file: No such file or directory") from None
    except (OSError, ValueError) as exc:
        reason = getattr(exc, "strerror", None) or str(exc)
        raise error(file=source, allowed=f"cannot read file: {reason}") from None
    if len(data) > max_bytes:
        raise error(file=source, allowed=f"file is larger than {max_bytes} bytes; a data file "
                                         "of mjroll is a few kB")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise error(file=source,
                    allowed=f"cannot read file: not UTF-8 text (byte {exc.start})") from None


def read_yaml(path, source: str | None = None, error: type = YamlInputError) -> Any:
    """Read and parse a YAML data file under the strict rules (None for an empty file)."""
    source = str(path) if source is None else source
    return parse_yaml(read_text(Path(path), source, error), source, error)
