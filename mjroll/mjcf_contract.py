"""The vehicle contract with its MJCF: every MuJoCo name the code looks up, in one place.

:func:`required_names` lists, per MuJoCo element kind, the names :mod:`mjroll.vehicle`
resolves when it builds a vehicle: the fixed ones (:data:`FIXED_NAMES`: the fuselage body and
its free joint, the force sites, the crash geoms, the runway, the unsprung mass and the
``parked`` keyframe), and for each wheel of the vehicle's ``wheels`` list the names derived
from the wheel's name by one rule (:data:`WHEEL_NAMES`: arm and wheel bodies and joints,
sites, tyre geom, strut tendon, touch sensor) and for each tyre type its ``<numeric>``
constants (:data:`TIRE_NAMES`). :func:`check_mjcf_names` checks a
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

__all__ = ["FIXED_NAMES", "MjcfNameError", "TIRE_NAMES", "WHEEL_NAMES", "check_mjcf_names",
           "mjcf_names", "required_names"]

FIXED_NAMES: dict[str, tuple[str, ...]] = {
    "body": ("fuselage",),
    "joint": ("root",),
    # (a lifting surface's site is required by its force data: forces.yaml surfaces.<name>.site,
    # checked by mjroll.vehicle_check and mjroll.forces.ForceModel)
    "site": ("cg", "main_rotor_hub", "tail_rotor_hub", "fuselage_ref"),
    "geom": ("belly", "boom", "runway"),
    "tendon": (),
    "sensor": (),
    "numeric": ("unsprung_mass",),
    "key": ("parked",),
}
"""MuJoCo names every vehicle's scene defines, whatever its wheels, per element kind."""

WHEEL_NAMES: dict[str, tuple[str, ...]] = {
    "body": ("arm_{w}", "wheel_{w}"),
    "joint": ("arm_{w}", "wheel_{w}"),
    "site": ("wheel_{w}", "strut_top_{w}", "strut_bottom_{w}"),
    "geom": ("tire_{w}",),
    "tendon": ("strut_{w}",),
    "sensor": ("tire_load_{w}",),
}
"""The MJCF names of one wheel ``w`` (its ``name`` in the manifest's ``wheels`` list), by one
rule: the trailing arm (body and hinge joint ``arm_<w>``), the wheel (body and spin joint
``wheel_<w>``), the wheel-centre and strut end sites, the tyre geom, the strut
tendon and the tyre-load touch sensor. One rule rather than a name table per wheel: a new
wheel is its name in the list plus MJCF elements named by the rule, nothing to keep in step."""

TIRE_NAMES: dict[str, tuple[str, ...]] = {
    "numeric": ("tire_stiffness_{t}", "tire_damping_{t}"),
}
"""The MJCF ``<numeric>`` constants of one tyre type ``t`` (a wheel's ``tire`` in the
manifest): vertical stiffness [N/m] and damping [N s/m] (tools/tire_solref.py turns them into
the tyre geoms' solref)."""


def required_names(wheels) -> dict[str, tuple[str, ...]]:
    """MuJoCo names a vehicle's scene must define, per element kind (``model.site(name)``
    ...): :data:`FIXED_NAMES`, then :data:`WHEEL_NAMES` for each wheel and
    :data:`TIRE_NAMES` for each tyre type. ``wheels``: the manifest's wheels (objects with
    ``name`` and ``tire``, :class:`mjroll.vehicles.WheelSpec`), in order."""
    out = {kind: list(names) for kind, names in FIXED_NAMES.items()}
    for kind, patterns in WHEEL_NAMES.items():
        out[kind] += [p.format(w=wheel.name) for wheel in wheels for p in patterns]
    tires = list(dict.fromkeys(wheel.tire for wheel in wheels))
    for kind, patterns in TIRE_NAMES.items():
        out[kind] += [p.format(t=tire) for tire in tires for p in patterns]
    return {kind: tuple(names) for kind, names in out.items()}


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
    names: dict[str, set[str]] = {kind: set() for kind in FIXED_NAMES}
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


def check_mjcf_names(scene, wheels, source=None) -> None:
    """Refuse a scene that lacks a name :func:`required_names` asks of it for ``wheels``:
    :class:`MjcfNameError` naming the file, the element kind and the name, with the nearest
    name the file does define."""
    required = required_names(wheels)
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
                            "mjroll.mjcf_contract.required_names)")
