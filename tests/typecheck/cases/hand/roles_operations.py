"""Roles (third edition): a name typed by a ``typing.NewType`` over ``str``.

Frame ids read from configuration have no literal, but they have a role:
``BaseFrame = NewType("BaseFrame", str)``, ``BASE = BaseFrame(config["base"])``.
Statically, two names are equal when they are the same literal or the same role,
and different when they are different literals or different roles; a role against
a literal, ``str`` or ``Any`` is unknown, never an error (the runtime compares the
strings). Messages name the roles. The ``static_*`` functions are type-checked
only: at run time the strings are compared, and the runtime's message for the same
mistake shows the two strings (it cannot know the roles)."""

from typing import NewType

from typing_extensions import reveal_type

from geotypes import OrientationCoord, PoseCoord, PositionCoord, TwistCoord

BaseFrame = NewType("BaseFrame", str)
OdomFrame = NewType("OdomFrame", str)
ToolFrame = NewType("ToolFrame", str)

#: As a ROS node reads them from its parameters: distinct strings per role.
CONFIG: dict[str, str] = {"base": "base_link", "odom": "odom", "tool": "tool0"}
BASE = BaseFrame(CONFIG["base"])
ODOM = OdomFrame(CONFIG["odom"])
TOOL = ToolFrame(CONFIG["tool"])

P = [1.0, 2.0, 3.0]
IDENTITY = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
T = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]


def correct_construction_keeps_roles() -> None:
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['C'], Literal['f'], Literal['D'], tests.typecheck.cases.hand.roles_operations.BaseFrame]"
    reveal_type(PositionCoord("e", "C", "f", "D", BASE, P))
    # N: Revealed type is "geotypes.PoseCoord[tests.typecheck.cases.hand.roles_operations.ToolFrame, tests.typecheck.cases.hand.roles_operations.ToolFrame, Literal['Tool'], tests.typecheck.cases.hand.roles_operations.BaseFrame, tests.typecheck.cases.hand.roles_operations.BaseFrame, Literal['Base'], tests.typecheck.cases.hand.roles_operations.BaseFrame]"
    reveal_type(PoseCoord(TOOL, TOOL, "Tool", BASE, BASE, "Base", BASE, T))


def correct_same_role_accepted() -> None:
    a = PositionCoord("e", "C", "f", "D", BASE, P)
    b = PositionCoord("f", "D", "g", "E", BASE, P)
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['C'], Literal['g'], Literal['E'], tests.typecheck.cases.hand.roles_operations.BaseFrame]"
    reveal_type(a.compose(b))
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['C'], Literal['f'], Literal['D'], tests.typecheck.cases.hand.roles_operations.BaseFrame]"
    reveal_type(a + a)


def correct_roles_in_every_slot() -> None:
    tool_in_base = PoseCoord(TOOL, TOOL, "Tool", BASE, BASE, "Base", BASE, T)
    base_in_odom = PoseCoord(BASE, BASE, "Base", ODOM, ODOM, "Odom", ODOM, T)
    # N: Revealed type is "geotypes.PoseCoord[tests.typecheck.cases.hand.roles_operations.ToolFrame, tests.typecheck.cases.hand.roles_operations.ToolFrame, Literal['Tool'], tests.typecheck.cases.hand.roles_operations.OdomFrame, tests.typecheck.cases.hand.roles_operations.OdomFrame, Literal['Odom'], tests.typecheck.cases.hand.roles_operations.OdomFrame]"
    reveal_type(tool_in_base.compose(base_in_odom))
    # N: Revealed type is "geotypes.PoseCoord[tests.typecheck.cases.hand.roles_operations.BaseFrame, tests.typecheck.cases.hand.roles_operations.BaseFrame, Literal['Base'], tests.typecheck.cases.hand.roles_operations.ToolFrame, tests.typecheck.cases.hand.roles_operations.ToolFrame, Literal['Tool'], tests.typecheck.cases.hand.roles_operations.ToolFrame]"
    reveal_type(tool_in_base.inverse())


def correct_role_against_literal_or_str_accepted(name: str = "base_link") -> None:
    a = PositionCoord("e", "C", "f", "D", BASE, P)
    # a role against a literal: unknown statically, the runtime compares the strings
    b = PositionCoord("f", "D", "g", "E", "base_link", P)
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['C'], Literal['g'], Literal['E'], tests.typecheck.cases.hand.roles_operations.BaseFrame]"
    reveal_type(a.compose(b))
    c = PositionCoord("f", "D", "g", "E", name, P)
    a.compose(c)
    OrientationCoord("a", "C", BASE, "D", "base_link", IDENTITY)


def correct_name_parameter_takes_a_role() -> None:
    p = PositionCoord("e", "C", "f", "D", BASE, P)
    body = BaseFrame(CONFIG["base"])
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], tests.typecheck.cases.hand.roles_operations.BaseFrame, Literal['f'], Literal['D'], tests.typecheck.cases.hand.roles_operations.BaseFrame]"
    reveal_type(p.as_point_of(body))


ToolInBase = PoseCoord[ToolFrame, ToolFrame, str, BaseFrame, BaseFrame, str, BaseFrame]


def correct_optional_keeps_roles(pose: ToolInBase | None = None) -> None:
    base_in_odom = PoseCoord(BASE, BASE, "Base", ODOM, ODOM, "Odom", ODOM, T)
    if pose is not None:
        # N: Revealed type is "geotypes.PoseCoord[tests.typecheck.cases.hand.roles_operations.ToolFrame, tests.typecheck.cases.hand.roles_operations.ToolFrame, Any, tests.typecheck.cases.hand.roles_operations.OdomFrame, tests.typecheck.cases.hand.roles_operations.OdomFrame, Literal['Odom'], tests.typecheck.cases.hand.roles_operations.OdomFrame]"
        reveal_type(pose.compose(base_in_odom))


def static_union_of_roles(frame: BaseFrame | OdomFrame) -> None:
    a = PositionCoord("e", "C", "f", "D", BASE, P)
    b = PositionCoord("f", "D", "g", "E", frame, P)
    # a union of roles must hold one name, as a union of literals must
    # E[geo-coord-frame]: PositionCoord.compose: the coordinate frame of the argument must equal the coordinate frame of the subject (expected BaseFrame, given BaseFrame | OdomFrame)
    a.compose(b)


def static_different_roles_refused() -> None:
    a = PositionCoord("e", "C", "f", "D", BASE, P)
    b = PositionCoord("f", "D", "g", "E", ODOM, P)
    # E[geo-coord-frame]: PositionCoord.compose: the coordinate frame of the argument must equal the coordinate frame of the subject (expected BaseFrame, given OdomFrame)
    a.compose(b)
    c = PositionCoord("e", "C", "f", "D", ODOM, P)
    # E[geo-coord-frame]: PositionCoord.__add__: the coordinate frame of the argument must equal the coordinate frame of the subject (expected BaseFrame, given OdomFrame)
    a + c


def static_pinned_frame_by_role() -> None:
    # E[geo-coord-frame]: OrientationCoord: the coordinate frame must equal the reference orientation frame (expected BaseFrame, given OdomFrame)
    OrientationCoord("a", "C", BASE, "D", ODOM, IDENTITY)


def static_wrong_frame_twist() -> None:
    tool_in_base = PoseCoord(TOOL, TOOL, "Tool", BASE, BASE, "Base", BASE, T)
    body_twist = TwistCoord(TOOL, "Tool", "Base", ODOM, [0.0] * 6)
    # E[geo-coord-frame]: PoseCoord.integrate: the argument must be a body twist (point ToolFrame, coordinate frame ToolFrame), a mixed twist (point ToolFrame, coordinate frame BaseFrame) or a spatial twist (point BaseFrame, coordinate frame BaseFrame); given point ToolFrame, coordinate frame OdomFrame
    tool_in_base.integrate(body_twist, 0.1)
