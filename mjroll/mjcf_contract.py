"""The vehicle contract with its MJCF: every MuJoCo name the code looks up, in one place.

:data:`REQUIRED_NAMES` lists, per MuJoCo element kind, the names :mod:`mjroll.vehicle`
resolves when it builds a vehicle (the fuselage body and its free joint, the force sites, the
gear's joints, sites, tendons, sensors and tyre geoms, the crash geoms, the runway, the tyre
constants as ``<numeric>`` and the ``parked`` keyframe). :func:`check_mjcf_names` checks a
vehicle's scene (with the MJCF it includes) against it by reading the XML with
:mod:`xml.etree.ElementTree`, without MuJoCo, so ``mjroll validate`` and the vehicle loader
refuse a renamed or missing element with one line naming the file, the kind and the name
before MuJoCo is asked to compile anything. A test (``tests/unit/test_input_layer.py``) reads
the source of :mod:`mjroll.vehicle` and checks every literal name it looks up is listed here.

Layer 3: imports only the standard library and :mod:`mjroll.errors`.
"""

from __future__ import annotations

import difflib
import xml.etree.ElementTree as ET
from pathlib import Path

from mjroll.errors import InputDataError

__all__ = ["MjcfNameError", "REQUIRED_NAMES", "check_mjcf_names", "mjcf_names"]

_WHEELS = ("left", "right", "tail")

REQUIRED_NAMES: dict[str, tuple[str, ...]] = {
    "body": ("fuselage", "main_wheel_left", "main_wheel_right", "tail_wheel"),
    "joint": ("root", "main_wheel_left", "main_wheel_right", "tail_wheel", "main_arm_left",
              "main_arm_right", "tail_arm"),
    # (a lifting surface's site is required by its force data: forces.yaml surfaces.<name>.site,
    # checked by mjroll.vehicle_check and mjroll.forces.ForceModel)
    "site": ("cg", "main_rotor_hub", "tail_rotor_hub", "fuselage_ref") + tuple(f"wheel_{w}" for w in _WHEELS)
            + tuple(f"strut_top_{w}" for w in _WHEELS)
            + tuple(f"strut_bottom_{w}" for w in _WHEELS),
    "geom": tuple(f"tire_{w}" for w in _WHEELS) + ("belly", "boom", "runway"),
    "tendon": tuple(f"strut_{w}" for w in _WHEELS),
    "sensor": tuple(f"tire_load_{w}" for w in _WHEELS),
    "numeric": ("tire_stiffness_main", "tire_stiffness_tail", "tire_damping_main",
                "tire_damping_tail", "unsprung_mass"),
    "key": ("parked",),
}
"""MuJoCo names a vehicle's scene must define, per element kind (``model.site(name)`` ...)."""

# MJCF tags of each kind; tendons and sensors are any child of <tendon> / <sensor>
_TAGS = {"body": {"body"}, "joint": {"joint", "freejoint"}, "site": {"site"},
         "geom": {"geom"}, "numeric": {"numeric"}, "key": {"key"}}
_PARENT_KINDS = {"tendon": "tendon", "sensor": "sensor"}


class MjcfNameError(InputDataError):
    """A vehicle's MJCF lacks a name the code needs, or cannot be read (one line)."""


def _parse(path: Path, seen: set, source) -> list:
    """The element trees of ``path`` and of every file it includes (relative to it)."""
    if path in seen:
        raise MjcfNameError(file=source, allowed=f"{path}: includes itself")
    seen.add(path)
    try:
        root = ET.parse(path).getroot()
    except FileNotFoundError:
        raise MjcfNameError(file=source, allowed=f"MJCF file {path} not found") from None
    except (OSError, ET.ParseError) as exc:
        raise MjcfNameError(file=path, allowed=f"cannot read the MJCF: {exc}") from None
    trees = [root]
    for inc in root.iter("include"):
        target = inc.get("file")
        if not target:
            raise MjcfNameError(file=path, key="include",
                                allowed="an <include> without a 'file' attribute")
        trees += _parse((path.parent / target).resolve(), seen, source)
    return trees


def mjcf_names(scene, files=None) -> dict[str, set[str]]:
    """Every named element of a scene (and the files it includes), per kind; the files read
    are appended to ``files`` when it is a list."""
    scene = Path(scene).resolve()
    names: dict[str, set[str]] = {kind: set() for kind in REQUIRED_NAMES}
    seen: set = set()
    trees = _parse(scene, seen, scene)
    if files is not None:
        files.extend(sorted(seen))
    for root in trees:
        for kind, tags in _TAGS.items():
            for tag in tags:
                names[kind].update(e.get("name") for e in root.iter(tag) if e.get("name"))
        for kind, parent in _PARENT_KINDS.items():
            for block in root.iter(parent):
                names[kind].update(e.get("name") for e in block if e.get("name"))
    return names


def check_mjcf_names(scene, source=None, required=None) -> None:
    """Refuse a scene that lacks a required name: :class:`MjcfNameError` naming the file, the
    element kind and the name, with the nearest name the file does define."""
    required = REQUIRED_NAMES if required is None else required
    read: list = []
    names = mjcf_names(scene, read)
    where = source if source is not None else scene
    read_text = ", ".join(Path(f).name for f in read)
    for kind, wanted in required.items():
        for name in wanted:
            if name not in names[kind]:
                close = difflib.get_close_matches(name, sorted(names[kind]), n=1)
                hint = f"; is '{close[0]}' it, renamed?" if close else ""
                raise MjcfNameError(
                    file=where, key=f"<{kind} name='{name}'>",
                    allowed=f"missing from the MJCF ({read_text}): the vehicle code looks up "
                            f"this {kind} by name{hint} (required names: "
                            "mjroll.mjcf_contract.REQUIRED_NAMES)")
