"""Roles: frame ids from configuration, typed by a ``NewType`` over ``str``.

``BaseFrame = NewType("BaseFrame", str)``: a name known only at run time, checked
statically by its role. Two different roles are different names; a role against
a literal is unknown (accepted: the runtime compares the strings).
"""

from typing import NewType, TypeVar

from geotypes import PoseCoord, PositionCoord

BaseFrame = NewType("BaseFrame", str)
OdomFrame = NewType("OdomFrame", str)

C = TypeVar("C", bound=str)
R = TypeVar("R", bound=str)

ZERO = [0.0, 0.0, 0.0]
EYE = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]


def publish(pose: PoseCoord[str, str, str, BaseFrame, BaseFrame, str, BaseFrame]) -> None:
    """A user function with roles in its annotation."""


def link(child: PoseCoord[C, C, str, R, R, str, R]) -> PositionCoord[C, str, R, str, R]:
    return child.position()


def node(parameters: dict[str, str]) -> None:
    base = BaseFrame(parameters.get("base_frame", "base_link"))
    odom = OdomFrame(parameters.get("odom_frame", "odom"))
    a = PositionCoord("e", "C", "f", "D", base, ZERO)
    a.compose(PositionCoord("f", "D", "g", "E", base, ZERO))
    a.compose(PositionCoord("f", "D", "g", "E", odom, ZERO))  # error: OdomFrame is not BaseFrame
    a.compose(PositionCoord("f", "D", "g", "E", "base_link", ZERO))  # a literal: unknown
    tool_in_base = PoseCoord("t", "t", "Tool", base, base, "Base", base, EYE)
    tool_in_odom = PoseCoord("t", "t", "Tool", odom, odom, "Odom", odom, EYE)
    publish(tool_in_base)
    publish(tool_in_odom)  # error: OdomFrame is not BaseFrame
    link(tool_in_base).compose(PositionCoord(base, "Base", "g", "G", base, ZERO))
    link(tool_in_base).compose(PositionCoord(odom, "Odom", "g", "G", odom, ZERO))  # error
    poses = [tool_in_base, PoseCoord("u", "u", "Tool", base, base, "Base", base, EYE)]
    poses[0].compose(PoseCoord(base, base, "Base", odom, odom, "Odom", odom, EYE))
    poses[0].compose(PoseCoord(odom, odom, "Odom", base, base, "Base", base, EYE))  # error
