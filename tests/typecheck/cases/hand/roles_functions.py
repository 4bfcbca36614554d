"""Roles through user functions, helpers, containers and joins (third edition).

A user's function annotated with relation types whose slots are roles
(``def publish(pose: PoseCoord[ToolFrame, ..., BaseFrame])``) is an operation: a
pose with another role there is refused, naming both roles; one with a literal or
``str`` there is unknown statically (the runtime checks it). A helper generic over
names called with roles returns relations typed with those roles. Joins keep a role
that agrees (covariant names), and make different roles ``str``.

``@geotypes.checked`` checks a role like a name variable: every slot annotated with
one role carries one string in a call. It cannot know which role a string stands
for, so a pose in the odometry frame given where the base frame is annotated passes
at run time unless another slot of the call shows the base frame's string; the
``static_*`` functions are therefore type-checked only. The plugin also reads the slots
of one role as one name variable, so two different literals given there are refused
statically in the runtime's words (``broken_*``).

A ``NewType`` of a role (``MobileBase = NewType("MobileBase", BaseFrame)``) is a role
of its own: where its base role is annotated it is accepted (it is one, as mypy's
subtyping says); against its base role in an operation it is unknown (it may be the
same frame); against any other role it differs."""

from typing import NewType, TypeVar

from typing_extensions import reveal_type

import geotypes
from geotypes import PoseCoord, PositionCoord, TwistCoord

BaseFrame = NewType("BaseFrame", str)
OdomFrame = NewType("OdomFrame", str)
ToolFrame = NewType("ToolFrame", str)
MobileBase = NewType("MobileBase", BaseFrame)

CONFIG: dict[str, str] = {"base": "base_link", "odom": "odom", "tool": "tool0"}
BASE = BaseFrame(CONFIG["base"])
ODOM = OdomFrame(CONFIG["odom"])
TOOL = ToolFrame(CONFIG["tool"])
MOBILE = MobileBase(BASE)

C = TypeVar("C", bound=str)
R = TypeVar("R", bound=str)

T = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
P = [1.0, 2.0, 3.0]

ToolInBase = PoseCoord[ToolFrame, ToolFrame, str, BaseFrame, BaseFrame, str, BaseFrame]


@geotypes.checked
def publish(pose: ToolInBase) -> None:
    """Send the pose of the tool in the base frame."""


@geotypes.checked
def publish_both(pose: ToolInBase, twist: TwistCoord[ToolFrame, str, str, BaseFrame]) -> None:
    """Send a pose and a twist, both in the base frame."""


@geotypes.checked
def link(child: PoseCoord[C, C, str, R, R, str, R]) -> PositionCoord[C, str, R, str, R]:
    """A helper generic over names: its result has the names of its argument."""
    return child.position()


@geotypes.checked
def tool_in(frame: BaseFrame) -> ToolInBase:
    return PoseCoord(TOOL, TOOL, "Tool", frame, frame, "Base", frame, T)


@geotypes.checked
def average(poses: list[ToolInBase]) -> ToolInBase:
    return poses[0]


def correct_same_role_accepted() -> None:
    pose = PoseCoord(TOOL, TOOL, "Tool", BASE, BASE, "Base", BASE, T)
    publish(pose)
    publish(tool_in(BASE))
    publish_both(pose, TwistCoord(TOOL, "Tool", "Base", BASE, [0.0] * 6))


def correct_literal_or_str_where_a_role_is_annotated(name: str = "base_link") -> None:
    publish(PoseCoord("tool0", "tool0", "Tool", "base_link", "base_link", "Base", "base_link", T))
    publish(PoseCoord(TOOL, TOOL, "Tool", name, name, "Base", name, T))


def correct_helper_keeps_roles() -> None:
    pose = PoseCoord(TOOL, TOOL, "Tool", BASE, BASE, "Base", BASE, T)
    # N: Revealed type is "geotypes.PositionCoord[tests.typecheck.cases.hand.roles_functions.ToolFrame, Any, tests.typecheck.cases.hand.roles_functions.BaseFrame, Any, tests.typecheck.cases.hand.roles_functions.BaseFrame]"
    reveal_type(link(pose))
    position = link(pose)
    base_in_odom = PositionCoord(BASE, "Base", ODOM, "Odom", BASE, P)
    # N: Revealed type is "geotypes.PositionCoord[tests.typecheck.cases.hand.roles_functions.ToolFrame, Any, tests.typecheck.cases.hand.roles_functions.OdomFrame, Literal['Odom'], tests.typecheck.cases.hand.roles_functions.BaseFrame]"
    reveal_type(position.compose(base_in_odom).inverse().inverse())


def correct_containers_and_joins() -> None:
    a = PoseCoord(TOOL, TOOL, "Tool", BASE, BASE, "Base", BASE, T)
    b = PoseCoord(TOOL, TOOL, "Gripper", BASE, BASE, "Base", BASE, T)
    # N: Revealed type is "list[geotypes.PoseCoord[tests.typecheck.cases.hand.roles_functions.ToolFrame, tests.typecheck.cases.hand.roles_functions.ToolFrame, str, tests.typecheck.cases.hand.roles_functions.BaseFrame, tests.typecheck.cases.hand.roles_functions.BaseFrame, Literal['Base'], tests.typecheck.cases.hand.roles_functions.BaseFrame]]"
    reveal_type([a, b])
    average([a, b])
    by_name = {"a": a, "b": b}
    for pose in by_name.values():
        publish(pose)


def correct_join_of_different_roles_is_unknown() -> None:
    a = PositionCoord("e", "C", "f", "D", BASE, P)
    b = PositionCoord("e", "C", "f", "D", ODOM, P)
    # N: Revealed type is "list[geotypes.PositionCoord[Literal['e'], Literal['C'], Literal['f'], Literal['D'], str]]"
    reveal_type([a, b])


def correct_derived_role() -> None:
    publish(PoseCoord(TOOL, TOOL, "Tool", MOBILE, MOBILE, "Base", MOBILE, T))
    a = PositionCoord("e", "C", "f", "D", BASE, P)
    a.compose(PositionCoord("f", "D", "g", "E", MOBILE, P))


def broken_one_role_two_literals() -> None:
    # literals where roles are annotated: each unknown against the role, but the slots
    # of one role are one name, and these two literals differ (the runtime's words)
    pose = PoseCoord("tool0", "tool0", "Tool", "base_link", "base_link", "Base", "base_link", T)
    # E[geo-coord-frame]: publish_both: the coordinate frame of argument 'twist' must equal the coordinate frame of argument 'pose' (expected "base_link", given "odom")
    publish_both(pose, TwistCoord("tool0", "Tool", "Base", "odom", [0.0] * 6))


def runtime_one_role_two_strings(odom: str = "odom") -> None:
    # a str where a role is annotated: unknown statically, the strings differ at run time
    pose = PoseCoord("tool0", "tool0", "Tool", "base_link", "base_link", "Base", "base_link", T)
    publish_both(pose, TwistCoord("tool0", "Tool", "Base", odom, [0.0] * 6))


def static_different_role_refused() -> None:
    pose = PoseCoord(TOOL, TOOL, "Tool", ODOM, ODOM, "Odom", ODOM, T)
    # E[geo-point]: publish: the reference point of argument 'pose' must equal the reference point of parameter 'pose' (expected BaseFrame, given OdomFrame)
    # E[geo-orientation-frame]: publish: the reference orientation frame of argument 'pose' must equal the reference orientation frame of parameter 'pose' (expected BaseFrame, given OdomFrame)
    # E[geo-coord-frame]: publish: the coordinate frame of argument 'pose' must equal the coordinate frame of parameter 'pose' (expected BaseFrame, given OdomFrame)
    publish(pose)


def static_helper_result_checked_by_role() -> None:
    pose = PoseCoord(TOOL, TOOL, "Tool", BASE, BASE, "Base", BASE, T)
    # E[geo-coord-frame]: PositionCoord.compose: the coordinate frame of the argument must equal the coordinate frame of the subject (expected BaseFrame, given OdomFrame)
    link(pose).compose(PositionCoord(BASE, "Base", ODOM, "Odom", ODOM, P))


def static_element_with_another_role() -> None:
    a = PoseCoord(TOOL, TOOL, "Tool", BASE, BASE, "Base", BASE, T)
    b = PoseCoord(TOOL, TOOL, "Tool", ODOM, ODOM, "Base", ODOM, T)
    # E[geo-point]: average: the reference point of an element of argument 'poses' must equal the reference point of the elements of parameter 'poses' (expected BaseFrame, given OdomFrame)
    # E[geo-orientation-frame]: average: the reference orientation frame of an element of argument 'poses' must equal the reference orientation frame of the elements of parameter 'poses' (expected BaseFrame, given OdomFrame)
    # E[geo-coord-frame]: average: the coordinate frame of an element of argument 'poses' must equal the coordinate frame of the elements of parameter 'poses' (expected BaseFrame, given OdomFrame)
    average([a, b])


def static_derived_role_against_another() -> None:
    a = PositionCoord("e", "C", "f", "D", ODOM, P)
    # E[geo-coord-frame]: PositionCoord.compose: the coordinate frame of the argument must equal the coordinate frame of the subject (expected OdomFrame, given MobileBase)
    a.compose(PositionCoord("f", "D", "g", "E", MOBILE, P))
