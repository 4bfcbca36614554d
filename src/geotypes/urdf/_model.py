"""A URDF robot description, parsed with the standard library's XML parser.

The URDF convention, as the ROS wiki's XML specification defines it:

- a joint's ``<origin xyz rpy>`` is the pose of the *joint frame* w.r.t. the
  parent link's frame, in the parent's frame; the child link's frame is the
  joint frame moved by the joint's value;
- ``rpy`` is roll, pitch, yaw about the *fixed* axes x, y, z:
  R = Rz(yaw) Ry(pitch) Rx(roll) (REP 103, ``OrientationCoord.from_rpy``);
- ``<axis xyz>`` is in the joint frame (default [1, 0, 0]); it is normalised
  here, and a zero axis is an error;
- revolute and continuous joints turn the child about the axis by q radians
  (right-hand rule), prismatic joints move it along the axis by q metres;
  fixed joints do not move; floating (6 DOF) and planar (motion in the plane
  normal to the axis) joints take their motion as a pose;
- ``<mimic joint multiplier offset>``: q = multiplier * q_joint + offset
  (defaults 1 and 0); a mimic joint is not one of ``joint_names``.

Bad input raises ``UrdfError`` (a ``ValueError``) naming the element or joint.
"""

from __future__ import annotations

import difflib
import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

__all__ = [
    "FREE_TYPES",
    "JOINT_TYPES",
    "MOVABLE_TYPES",
    "Joint",
    "Limit",
    "Link",
    "Mimic",
    "UrdfError",
    "parse",
]

#: Joints of one value: q radians (revolute, continuous) or metres (prismatic).
MOVABLE_TYPES = ("revolute", "continuous", "prismatic")
#: Joints whose motion is a pose (not one number).
FREE_TYPES = ("floating", "planar")
JOINT_TYPES = (*MOVABLE_TYPES, "fixed", *FREE_TYPES)


class UrdfError(ValueError):
    """A URDF file that cannot describe a robot, or a call that does not fit the model."""


@dataclass(frozen=True)
class Limit:
    """``<limit>``: lower and upper bounds (radians or metres), effort, velocity."""

    lower: float | None = None
    upper: float | None = None
    effort: float | None = None
    velocity: float | None = None


@dataclass(frozen=True)
class Mimic:
    """``<mimic>``: this joint's value is ``multiplier * q[joint] + offset``."""

    joint: str
    multiplier: float = 1.0
    offset: float = 0.0


@dataclass(frozen=True)
class Link:
    """``<link name>``: a rigid body (its inertia, visuals and collisions are not read)."""

    name: str


@dataclass(frozen=True)
class Joint:
    """``<joint>``: the child link's motion w.r.t. the parent link.

    ``xyz`` and ``rpy`` are the origin (joint frame w.r.t. the parent link's
    frame); ``axis`` is unit, in the joint frame.
    """

    name: str
    type: str
    parent: str
    child: str
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)
    axis: tuple[float, float, float] = (1.0, 0.0, 0.0)
    limit: Limit | None = None
    mimic: Mimic | None = None
    _order: int = field(default=0, repr=False, compare=False)

    @property
    def movable(self) -> bool:
        """Revolute, continuous or prismatic: one value q."""
        return self.type in MOVABLE_TYPES


@dataclass(frozen=True)
class Parsed:
    """What ``parse`` reads: the robot's name, links, joints (file order), root link."""

    name: str
    links: Mapping[str, Link]
    joints: Mapping[str, Joint]
    root: str


def did_you_mean(name: str, known: object) -> str:
    """' (did you mean 'x'?)' when a known name is close, else ''."""
    close = difflib.get_close_matches(name, list(known), n=1)  # type: ignore[call-overload]
    return f" (did you mean {close[0]!r}?)" if close else ""


#: The characters of URDF numbers (XML Schema decimals and doubles, ASCII digits) and
#: XML's whitespace. Python's float() also reads "1_0" (as 10), other scripts' digits,
#: "infinity", and str.split() splits at U+00A0: none of those is in a URDF number.
_NUMERALS = re.compile(r"[0-9eE+\-. \t\r\n]*")


def _floats(where: str, attribute: str, text: str | None, count: int) -> tuple[float, ...]:
    if text is None:
        return (0.0,) * count
    try:
        if _NUMERALS.fullmatch(text) is None:
            raise ValueError(text)
        values = tuple(map(float, text.split()))  # ASCII whitespace only, checked above
    except ValueError:
        raise UrdfError(f"{where}: {attribute}={text!r} is not {count} numbers") from None
    if len(values) != count or not all(map(math.isfinite, values)):
        raise UrdfError(f"{where}: {attribute}={text!r} must be {count} finite numbers")
    return values


def _optional_float(where: str, element: ET.Element, attribute: str) -> float | None:
    text = element.get(attribute)
    if text is None:
        return None
    return _floats(where, attribute, text, 1)[0]


def _child_attribute(where: str, element: ET.Element, tag: str, attribute: str) -> str:
    child = element.find(tag)
    value = None if child is None else child.get(attribute)
    if not value:
        raise UrdfError(f"{where}: <{tag} {attribute}=...> is missing")
    return value


def _joint(element: ET.Element, order: int, links: Mapping[str, Link]) -> Joint:
    name = element.get("name")
    if not name:
        raise UrdfError(f"joint number {order + 1}: the name attribute is missing")
    where = f"joint {name!r}"
    kind = element.get("type")
    if kind not in JOINT_TYPES:
        raise UrdfError(
            f"{where}: unknown joint type {kind!r}; URDF joint types are {', '.join(JOINT_TYPES)}"
        )
    parent = _child_attribute(where, element, "parent", "link")
    child = _child_attribute(where, element, "child", "link")
    for role, link in (("parent", parent), ("child", child)):
        if link not in links:
            hint = did_you_mean(link, links)
            raise UrdfError(f"{where}: {role} link {link!r} is not a link of the robot{hint}")
    if parent == child:
        raise UrdfError(f"{where}: the parent and child link are the same, {parent!r}")
    origin = element.find("origin")
    xyz = _floats(where, "origin xyz", None if origin is None else origin.get("xyz"), 3)
    rpy = _floats(where, "origin rpy", None if origin is None else origin.get("rpy"), 3)
    axis_element = element.find("axis")
    axis: tuple[float, ...] = (1.0, 0.0, 0.0)
    if axis_element is not None:
        axis = _floats(where, "axis xyz", axis_element.get("xyz", "1 0 0"), 3)
    norm = math.hypot(*axis)  # no overflow to inf (1e200) nor underflow of the squares
    if kind in (*MOVABLE_TYPES, "planar") and norm < 1e-12:
        raise UrdfError(f"{where}: the axis {axis} is zero; a {kind} joint needs a direction")
    if norm >= 1e-12:
        axis = tuple(a / norm for a in axis)
    limit = None
    limit_element = element.find("limit")
    if limit_element is not None:
        limit = Limit(
            *(
                _optional_float(f"{where} <limit>", limit_element, attribute)
                for attribute in ("lower", "upper", "effort", "velocity")
            )
        )
    mimic = None
    mimic_element = element.find("mimic")
    if mimic_element is not None:
        master = mimic_element.get("joint")
        if not master:
            raise UrdfError(f"{where}: <mimic joint=...> is missing")
        multiplier = _optional_float(f"{where} <mimic>", mimic_element, "multiplier")
        offset = _optional_float(f"{where} <mimic>", mimic_element, "offset")
        mimic = Mimic(
            master, 1.0 if multiplier is None else multiplier, 0.0 if offset is None else offset
        )
        if kind not in MOVABLE_TYPES:
            raise UrdfError(f"{where}: a {kind} joint cannot mimic another joint")
    return Joint(
        name,
        kind,
        parent,
        child,
        (xyz[0], xyz[1], xyz[2]),
        (rpy[0], rpy[1], rpy[2]),
        (axis[0], axis[1], axis[2]),
        limit,
        mimic,
        order,
    )


def _root_element(source: str | Path) -> ET.Element:
    if isinstance(source, (bytes, bytearray, memoryview)):
        raise UrdfError(
            f"load: given {type(source).__name__}; give a path (str or Path) or the XML "
            "text as str (decode the bytes first)"
        )
    if not isinstance(source, (str, Path)):
        raise UrdfError(
            f"load: give a path or the XML text (str or Path), given {type(source).__name__}"
        )
    # A byte order mark before the XML text is allowed (XML 1.0, section 4.3.3).
    text = source.lstrip("\ufeff") if isinstance(source, str) else ""
    if isinstance(source, str) and not text.strip():
        raise UrdfError("load: given an empty text; give a path or the XML text")
    try:
        if isinstance(source, str) and text.lstrip(" \t\r\n").startswith("<"):
            return ET.fromstring(text)
        path = Path(source)
        try:
            is_file = path.is_file()
            is_directory = not is_file and path.is_dir()
        except (OSError, ValueError) as error:  # a NUL, a name too long
            raise UrdfError(f"no URDF file at {str(source)!r}: {error}") from None
        if is_directory:
            raise UrdfError(f"{str(path)!r} is a directory; give a URDF file or its XML text")
        if not is_file:
            raise UrdfError(f"no URDF file at {str(source)!r} (give a path or the XML text)")
        try:
            return ET.parse(path).getroot()
        except OSError as error:
            raise UrdfError(f"cannot read the URDF file {str(path)!r}: {error}") from None
    except (ET.ParseError, UnicodeError) as error:
        raise UrdfError(f"the URDF is not well-formed XML: {error}") from None


def parse(source: str | Path) -> Parsed:
    """Read a URDF file (a path) or its XML text; check the tree it describes."""
    robot = _root_element(source)
    if robot.tag != "robot":
        raise UrdfError(f"the root element is <{robot.tag}>, a URDF's is <robot>")
    links: dict[str, Link] = {}
    for number, element in enumerate(robot.findall("link"), start=1):
        name = element.get("name")
        if not name:
            raise UrdfError(f"link number {number}: the name attribute is missing")
        if name in links:
            raise UrdfError(f"link {name!r} is defined twice")
        links[name] = Link(name)
    if not links:
        raise UrdfError("the robot has no <link>")
    joints: dict[str, Joint] = {}
    parent_joint: dict[str, str] = {}
    for order, element in enumerate(robot.findall("joint")):
        joint = _joint(element, order, links)
        if joint.name in joints:
            raise UrdfError(f"joint {joint.name!r} is defined twice")
        if joint.child in parent_joint:
            raise UrdfError(
                f"joint {joint.name!r}: link {joint.child!r} already has a parent, through "
                f"joint {parent_joint[joint.child]!r} (a link has at most one parent joint)"
            )
        joints[joint.name] = joint
        parent_joint[joint.child] = joint.name
    roots = [name for name in links if name not in parent_joint]
    if not roots:
        cycle = _first_cycle(links, joints, parent_joint)
        raise UrdfError(f"the joints form a cycle with no root link: {' -> '.join(cycle)}")
    # Two trees, or a cycle hanging off nothing: name the cycle if there is one.
    cycle = _first_cycle(links, joints, parent_joint)
    if cycle:
        raise UrdfError(f"the joints form a cycle: {' -> '.join(cycle)}")
    if len(roots) > 1:
        raise UrdfError(
            f"the robot has {len(roots)} root links ({', '.join(map(repr, roots))}); "
            "a URDF is one tree: connect them with a joint"
        )
    checked: set[str] = set()
    for joint in joints.values():
        _check_mimic(joint, joints, checked)
    return Parsed(robot.get("name", ""), links, joints, roots[0])


def _first_cycle(
    links: Mapping[str, Link], joints: Mapping[str, Joint], parent_joint: Mapping[str, str]
) -> list[str]:
    """The links of the first cycle met walking up from each link in file order, or [].

    Linear: a walk stops at a link an earlier walk found to lead to the root.
    """
    done: set[str] = set()
    for start in links:
        seen: dict[str, int] = {}  # link -> its position on this walk
        link = start
        while link in parent_joint and link not in done:
            if link in seen:
                return [*list(seen)[seen[link] :], link]
            seen[link] = len(seen)
            link = joints[parent_joint[link]].parent
        done.update(seen)
    return []


def _check_mimic(joint: Joint, joints: Mapping[str, Joint], checked: set[str]) -> None:
    """The mimic chain from ``joint`` is sound; ``checked`` joints' chains already are."""
    seen = {joint.name: None}
    current = joint
    while current.mimic is not None and current.name not in checked:
        master = current.mimic.joint
        if master not in joints:
            raise UrdfError(
                f"joint {current.name!r}: it mimics {master!r}, which is not a joint of the "
                f"robot{did_you_mean(master, joints)}"
            )
        target = joints[master]
        if not target.movable:
            raise UrdfError(
                f"joint {current.name!r}: it mimics {master!r}, a {target.type} joint "
                "(only revolute, continuous and prismatic joints have a value to mimic)"
            )
        if master in seen:
            raise UrdfError(f"the mimic joints form a cycle: {' -> '.join([*seen, master])}")
        seen[master] = None
        current = target
    checked.update(seen)
