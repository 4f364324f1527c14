"""Output files: safe default names, checks before a run, atomic writes, provenance.

Every file mjroll writes (``summary.json``, ``history.csv``, plots, figures, videos and
stills, optimisation summaries) goes through this module, so that the same rules hold
everywhere:

Checks first
    :func:`prepare_dir` and :func:`prepare_file` are called *before* a simulation starts.
    They create the folder (or the file's parent folders) and prove it is writable by
    creating and removing a probe file, refuse a folder that is an existing file, a file
    that is an existing folder or a non-regular file (``/dev/null``), an empty name, a name
    with a NUL character and, for files, an extension that is not allowed. A problem is an
    :class:`OutputError` whose text is one line ``PATH: CAUSE``; the command line prints
    ``mjroll: error: PATH: CAUSE`` and exits with status 2.
Atomic writes
    :func:`atomic_write_text`, :func:`atomic_write_bytes` and :func:`atomic_open` write a
    temporary file in the destination folder and rename it into place with
    :func:`os.replace`; :func:`atomic_path` does the same for writers that need a file name
    (matplotlib, ffmpeg). The temporary name is ``.NAME.<random>.tmp.EXT``, created with
    ``O_EXCL`` (so no existing file or symbolic link is ever opened), and it keeps the
    destination's extension (ffmpeg and Pillow choose the format by it). A reader
    therefore sees the old file or the complete new one, never a half-written one; a
    symbolic link at the destination is replaced, its target is not touched; on any
    error, Ctrl-C included, the temporary file is removed. The new file gets the usual
    mode (``0o666`` less the umask), like a file opened with ``open(path, "w")``.
Safe default names
    :func:`safe_name` turns a scenario name into one path component (``runs/<slug>``):
    letters, digits, ``.``, ``_`` and ``-`` only, never empty, never ``..``, never a path
    separator, a leading dot or dash, or a control character.
Provenance
    :func:`provenance` is the one place that says where a JSON result came from: the mjroll
    version, the scenario file and its SHA-256, the ``--set`` overrides and the resolved
    conditions (:func:`conditions`). Every JSON output embeds it under ``"provenance"``.
    To add a field (e.g. the commanded and available torques), add it to
    :func:`scenario_conditions` (scenario-based outputs) and, where it applies, to
    :func:`conditions`.

This module never imports mujoco, numba or matplotlib (it sits with the configuration, in
layer 3 of ``shared/conventions.md``).
"""

from __future__ import annotations

import contextlib
import hashlib
import math
import os
import re
import tempfile
import unicodedata
from pathlib import Path
from typing import Iterable, Iterator

import mjroll
from mjroll import atmosphere, units

__all__ = [
    "OutputError",
    "atomic_open",
    "atomic_path",
    "atomic_write_bytes",
    "atomic_write_text",
    "conditions",
    "file_sha256",
    "json_safe",
    "prepare_dir",
    "prepare_file",
    "provenance",
    "safe_name",
    "scenario_conditions",
    "show_path",
]


class OutputError(Exception):
    """An output path that cannot be used, or an output that could not be written.

    ``str(err)`` is one line, ``PATH: CAUSE``.

    Attributes
    ----------
    path : str
        The path as given (control characters escaped).
    cause : str
        What is wrong, in words, e.g. ``exists and is not a folder``.
    """

    def __init__(self, path, cause: str):
        self.path = show_path(path)
        self.cause = " ".join(str(cause).split())
        super().__init__(f"{self.path}: {self.cause}")


def show_path(path) -> str:
    """A path as text with control characters escaped, so an error stays one line."""
    text = os.fsdecode(path) if isinstance(path, (bytes, os.PathLike)) else str(path)
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


# --------------------------------------------------------------------------------------------
# safe names
# --------------------------------------------------------------------------------------------

_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")
_DOTS = re.compile(r"\.{2,}")
SAFE_NAME_LENGTH = 64
"""Longest name :func:`safe_name` returns [characters]."""


def safe_name(name, fallback: str = "run") -> str:
    """One safe path component made from ``name`` (a scenario name, say).

    Parameters
    ----------
    name : str
        Any text.
    fallback : str
        Returned when nothing usable is left (must itself be safe).

    Returns
    -------
    str
        ``name`` with accents removed (NFKD, ASCII), every run of characters other than
        letters, digits, ``.``, ``_`` and ``-`` replaced by ``_``, runs of dots shortened to
        one, leading and trailing ``.``, ``_`` and ``-`` removed and at most
        :data:`SAFE_NAME_LENGTH` characters: ``"paper_fig5"`` stays, ``"../../x"`` gives
        ``"x"``, ``"/etc/passwd"`` gives ``"etc_passwd"``, ``".."`` gives ``fallback``.
    """
    text = unicodedata.normalize("NFKD", str(name)).encode("ascii", "ignore").decode("ascii")
    text = _DOTS.sub(".", _UNSAFE.sub("_", text)).strip("._-")
    text = text[:SAFE_NAME_LENGTH].rstrip("._-")
    return text or fallback


# --------------------------------------------------------------------------------------------
# checks before a run
# --------------------------------------------------------------------------------------------


def _as_path(path) -> Path:
    text = os.fsdecode(path) if isinstance(path, (bytes, os.PathLike)) else path
    if not isinstance(text, str) or not text.strip():
        raise OutputError(path if isinstance(text, str) else repr(path), "empty name")
    if "\0" in text:
        raise OutputError(path, "invalid name: contains a NUL character")
    return Path(text)


def _cause(err: OSError) -> str:
    return err.strerror or type(err).__name__


def _probe(folder: Path, shown) -> None:
    """Prove ``folder`` takes new files by creating and removing one."""
    try:
        fd, name = tempfile.mkstemp(dir=folder, prefix=".mjroll-probe-")
    except OSError as err:
        raise OutputError(shown, f"folder is not writable: {_cause(err)}") from None
    os.close(fd)
    with contextlib.suppress(OSError):
        os.unlink(name)


def _make_dir(folder: Path, shown) -> None:
    try:
        _make_dir_checked(folder, shown)
    except OSError as err:  # e.g. a name too long to even look up
        raise OutputError(shown, f"cannot use the folder: {_cause(err)}") from None


def _make_dir_checked(folder: Path, shown) -> None:
    if folder.is_dir():
        return
    if folder.exists() or folder.is_symlink():
        raise OutputError(shown, "exists and is not a folder" if folder == Path(shown)
                          else f"{show_path(folder)} exists and is not a folder")
    ancestor = folder.parent
    while not (ancestor.exists() or ancestor.is_symlink()) and ancestor != ancestor.parent:
        ancestor = ancestor.parent
    if ancestor.exists() and not ancestor.is_dir():
        raise OutputError(shown, f"cannot create the folder: {show_path(ancestor)} is not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise OutputError(shown, f"cannot create the folder: {_cause(err)}") from None


def prepare_dir(path) -> Path:
    """Check an output folder before a run: create it (and its parents), prove it writable.

    Parameters
    ----------
    path : str or os.PathLike
        The folder.

    Returns
    -------
    pathlib.Path
        The folder, which now exists.

    Raises
    ------
    OutputError
        The path is an existing file, a parent is a file, the name is empty or invalid
        (NUL, too long), or the folder cannot be created or written.
    """
    folder = _as_path(path)
    _make_dir(folder, path)
    _probe(folder, path)
    return folder


def prepare_file(path, suffixes: Iterable[str] | None = None) -> Path:
    """Check an output file before a run: its parent is created and writable.

    An existing regular file (or a symbolic link) at ``path`` is fine: it will be replaced
    by :func:`atomic_path` and friends, never written through.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    suffixes : iterable of str, optional
        Allowed extensions, lower case with the dot (``(".png", ".pdf", ".svg")``); the
        check ignores case.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    OutputError
        A folder or a non-regular file (device, pipe) at ``path``, an extension not in
        ``suffixes``, an empty or invalid name, or a parent that cannot be created or
        written.
    """
    target = _as_path(path)
    if target.name in ("", ".", ".."):
        raise OutputError(path, "not a file name")
    if suffixes is not None:
        allowed = tuple(suffixes)
        if target.suffix.lower() not in allowed:
            what = f"'{target.suffix}'" if target.suffix else "no extension"
            raise OutputError(path, f"unsupported file type {what}; allowed: "
                                    f"{', '.join(allowed)}")
    try:
        if not target.is_symlink() and target.exists():
            if target.is_dir():
                raise OutputError(path, "is a folder; give a file name")
            if not target.is_file():
                raise OutputError(path, "exists and is not a regular file")
    except OSError as err:  # e.g. a name too long to even look up
        raise OutputError(path, f"cannot use the file name: {_cause(err)}") from None
    parent = target.parent
    _make_dir(parent, path)
    _probe(parent, path)
    return target


# --------------------------------------------------------------------------------------------
# atomic writes
# --------------------------------------------------------------------------------------------

_MODE = None


def _new_file_mode() -> int:
    """``0o666`` less the umask (the mode ``open(path, "w")`` would give)."""
    global _MODE
    if _MODE is None:
        mask = None
        try:  # Linux >= 4.7: read it without changing it
            with open("/proc/self/status", encoding="ascii") as fh:
                for line in fh:
                    if line.startswith("Umask:"):
                        mask = int(line.split()[1], 8)
        except (OSError, ValueError):
            pass
        if mask is None:
            mask = os.umask(0o022)
            os.umask(mask)
        _MODE = 0o666 & ~mask
    return _MODE


def _temp_file(target: Path) -> tuple[int, str]:
    folder = target.parent
    if not folder.is_dir():
        _make_dir(folder, target)
    try:
        return tempfile.mkstemp(dir=folder, prefix=f".{target.name[:80]}.",
                                suffix=".tmp" + target.suffix)
    except OSError as err:
        raise OutputError(target, f"cannot write: {_cause(err)}") from None


def _fsync_dir(folder: Path) -> None:
    with contextlib.suppress(OSError):
        fd = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def _commit(tmp: str, target: Path) -> None:
    os.chmod(tmp, _new_file_mode())
    try:
        os.replace(tmp, target)
    except OSError as err:
        raise OutputError(target, f"cannot write: {_cause(err)}") from None
    _fsync_dir(target.parent)


@contextlib.contextmanager
def atomic_path(path) -> Iterator[Path]:
    """A temporary file name in ``path``'s folder, renamed to ``path`` on success.

    For writers that take a file name (``Figure.savefig``, ffmpeg). The temporary file
    exists (empty) when the block starts and keeps ``path``'s extension. When the block
    ends normally the file is flushed to disk and renamed over ``path``; when it raises
    (Ctrl-C included) the temporary file is removed and ``path`` is untouched.

    Parameters
    ----------
    path : str or os.PathLike
        Destination; its parent folders are created.

    Yields
    ------
    pathlib.Path
        The temporary file to write.

    Raises
    ------
    OutputError
        The folder cannot take the file, or the rename failed.
    """
    target = _as_path(path)
    fd, tmp = _temp_file(target)
    os.close(fd)
    try:
        yield Path(tmp)
        with contextlib.suppress(OSError):
            fd = os.open(tmp, os.O_RDONLY)
            try:
                os.fsync(fd)
            finally:
                os.close(fd)
        _commit(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def atomic_open(path, mode: str = "w", *, encoding: str | None = "utf-8",
                newline: str | None = None):
    """Like ``open(path, mode)`` for writing, but atomic (see the module docstring).

    Parameters
    ----------
    path : str or os.PathLike
        Destination; parent folders are created.
    mode : str
        ``"w"`` (text) or ``"wb"`` (bytes).
    encoding, newline
        As for :func:`open` (text mode only).

    Yields
    ------
    file object

    Raises
    ------
    OutputError
        Anything the operating system refused while writing (full disk, ...), with the
        destination path.
    """
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_open mode {mode!r}: 'w' or 'wb'")
    target = _as_path(path)
    fd, tmp = _temp_file(target)
    try:
        kwargs = {} if mode == "wb" else {"encoding": encoding, "newline": newline}
        with os.fdopen(fd, mode, **kwargs) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        _commit(tmp, target)
    except OSError as err:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise OutputError(target, f"cannot write: {_cause(err)}") from None
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def atomic_write_text(path, text: str, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` atomically; returns the path."""
    with atomic_open(path, "w", encoding=encoding) as fh:
        fh.write(text)
    return Path(path)


def atomic_write_bytes(path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically; returns the path."""
    with atomic_open(path, "wb") as fh:
        fh.write(data)
    return Path(path)


# --------------------------------------------------------------------------------------------
# provenance
# --------------------------------------------------------------------------------------------


def json_safe(value):
    """``value`` with every non-finite float replaced by None (JSON has no NaN or inf).

    Tuples become lists; numpy scalars become Python numbers.
    """
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, (str, int)):
        return value
    if hasattr(value, "item") and callable(value.item):  # numpy scalar
        return json_safe(value.item())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    return value


def file_sha256(path) -> str | None:
    """Hex SHA-256 of a file's bytes, or None when it cannot be read."""
    digest = hashlib.sha256()
    try:
        with open(path, "rb") as fh:
            for block in iter(lambda: fh.read(1 << 16), b""):
                digest.update(block)
    except (OSError, TypeError, ValueError):
        return None
    return digest.hexdigest()


def _version() -> str:
    return mjroll.__version__


def conditions(gross_mass: float | None, pressure_altitude: float, temperature: float | None = None,
               *, wind_speed: float | None = None, wind_from: float | None = None,
               runway_slope: float | None = None) -> dict:
    """The resolved conditions of a result, in edge units.

    Parameters
    ----------
    gross_mass : float or None
        [kg].
    pressure_altitude : float
        [m].
    temperature : float, optional
        Outside air temperature [K]; default ISA at the pressure altitude.
    wind_speed : float, optional
        [m/s]; None where wind does not apply (a trim is flown in the air mass).
    wind_from : float, optional
        [rad] from the runway heading (0 headwind, +pi/2 from the left).
    runway_slope : float, optional
        [-] rise over run, positive uphill; None where there is no runway.

    Returns
    -------
    dict
        ``gross_weight_lb``, ``pressure_altitude_ft``, ``oat_c``, ``isa_deviation_c``,
        ``density_altitude_ft``, ``wind_speed_kt``, ``wind_from_deg``, ``runway_slope_pct``
        (None where a value does not apply).
    """
    air = atmosphere.atmosphere(pressure_altitude, temperature)
    isa = atmosphere.isa_temperature(air.pressure_altitude)

    def scaled(value, unit):
        return None if value is None else float(value) / unit

    return json_safe({
        "gross_weight_lb": scaled(gross_mass, units.LB),
        "pressure_altitude_ft": air.pressure_altitude / units.FT,
        "oat_c": air.temperature - units.ZERO_CELSIUS,
        "isa_deviation_c": air.temperature - isa,
        "density_altitude_ft": air.density_altitude / units.FT,
        "wind_speed_kt": scaled(wind_speed, units.KT),
        "wind_from_deg": scaled(wind_from, units.DEG),
        "runway_slope_pct": scaled(runway_slope, 0.01),
    })


def scenario_conditions(scenario) -> dict:
    """:func:`conditions` of a validated scenario (:class:`mjroll.config.Scenario`).

    The place to add scenario-derived provenance fields (e.g. commanded torques).
    """
    env = scenario.environment
    return conditions(scenario.vehicle.gross_weight, env.pressure_altitude, env.temperature,
                      wind_speed=env.wind_speed, wind_from=env.wind_from,
                      runway_slope=env.runway_slope)


def provenance(scenario=None, *, overrides: Iterable[str] = (), conditions: dict | None = None,
               scenario_file=None, relative_to=None) -> dict:
    """Where a JSON result came from; every JSON output embeds this under ``"provenance"``.

    Parameters
    ----------
    scenario : mjroll.config.Scenario, optional
        The validated scenario the result was computed from (after overrides).
    overrides : iterable of str
        The ``--set KEY=VALUE`` items applied to the scenario file.
    conditions : dict, optional
        For results without a scenario (``trim``, ``speeds``, ``power-curve``): the
        :func:`conditions` they were computed at. Ignored when ``scenario`` is given.
    scenario_file : str or os.PathLike, optional
        The scenario file when no scenario could be built (a failed sweep point).
    relative_to : str or os.PathLike, optional
        Give ``scenario_file`` relative to this folder (a sweep spec's), so that results
        do not depend on where the files are; default an absolute path.

    Returns
    -------
    dict
        ``mjroll_version``, ``scenario_file`` (path, or None), ``scenario_sha256`` (of the
        file's bytes, or None), ``overrides`` (list of str) and ``conditions``
        (:func:`scenario_conditions` or the ``conditions`` given; None when unknown).
    """
    source = scenario_file
    if scenario is not None:
        source = getattr(scenario, "source", None)
        conditions = scenario_conditions(scenario)
    path = shown = None
    if source is not None and os.path.isfile(source):
        path = Path(source).resolve()
        shown = str(path)
        if relative_to is not None:
            shown = os.path.relpath(path, Path(relative_to).resolve())
    return {
        "mjroll_version": _version(),
        "scenario_file": shown,
        "scenario_sha256": file_sha256(path) if path else None,
        "overrides": [str(o) for o in overrides],
        "conditions": conditions,
    }
