"""A user's function annotated with relation types is an operation: checked slot by slot.

A call names the function, the parameter and the slot, under the family's code,
and mypy's own "Cannot infer value of type parameter" or ``[arg-type]`` for the
same mistake does not appear. ``@geotypes.checked`` raises the same message at
run time. Names typed ``str`` or ``Any`` are never an error.
"""

from typing import Any, Generic, TypeVar
from typing import Literal as Lit

from typing_extensions import reveal_type

import geotypes
from geotypes import PoseCoord, PositionCoord, WrenchCoord

C = TypeVar("C", bound=str)
P = TypeVar("P", bound=str)
F = TypeVar("F", bound=str)

IDENTITY = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
World = Lit["world"]
ToolWrench = WrenchCoord[Lit["tcp"], Lit["tool"], Lit["world"], Lit["base"]]


@geotypes.checked
def publish(wrench: ToolWrench) -> None:
    """Send the wrench on the tool at its centre point, in the base frame."""


@geotypes.checked
def attach(pose: PoseCoord[C, C, C, P, P, P, P], child: C) -> PositionCoord[C, C, P, P, P]:
    return pose.position()


@geotypes.checked
def relative(
    a: PositionCoord[C, C, P, P, F], b: PositionCoord[C, C, P, P, F]
) -> PositionCoord[C, C, P, P, F]:
    return a


class Arm:
    @geotypes.checked
    def mount(self, base: PoseCoord[C, C, C, World, World, World, World]) -> C:
        return base.point

    @staticmethod
    @geotypes.checked
    def sense(wrench: ToolWrench | None = None) -> None:
        pass


def correct_literal_parameter() -> None:
    publish(WrenchCoord("tcp", "tool", "world", "base", [0.0] * 6))
    Arm.sense(WrenchCoord("tcp", "tool", "world", "base", [0.0] * 6))
    Arm.sense()


def correct_type_variables_bind() -> None:
    pose = PoseCoord("a", "a", "a", "b", "b", "b", "b", IDENTITY)
    # N: Revealed type is "geotypes.PositionCoord[Literal['a'], Literal['a'], Literal['b'], Literal['b'], Literal['b']]"
    reveal_type(attach(pose, "a"))
    e_f = PositionCoord("e", "e", "f", "f", "r", [1.0, 0.0, 0.0])
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['e'], Literal['f'], Literal['f'], Literal['r']]"
    reveal_type(relative(e_f, e_f))
    world = PoseCoord("t", "t", "t", "world", "world", "world", "world", IDENTITY)
    # N: Revealed type is "Literal['t']"
    reveal_type(Arm().mount(world))


def broken_literal_parameter() -> None:
    wrench = WrenchCoord("tcp", "tool", "world", "flange", [0.0] * 6)
    # E[geo-coord-frame]: publish: the coordinate frame of argument 'wrench' must equal the coordinate frame of parameter 'wrench' (expected "base", given "flange")
    publish(wrench)


def broken_keyword_argument() -> None:
    wrench = WrenchCoord("tcp", "gripper", "world", "base", [0.0] * 6)
    # E[geo-body]: publish: the body of argument 'wrench' must equal the body of parameter 'wrench' (expected "tool", given "gripper")
    publish(wrench=wrench)


def broken_optional_parameter() -> None:
    # E[geo-point]: Arm.sense: the point of argument 'wrench' must equal the point of parameter 'wrench' (expected "tcp", given "tip")
    Arm.sense(WrenchCoord("tip", "tool", "world", "base", [0.0] * 6))


def broken_bare_name() -> None:
    pose = PoseCoord("a", "a", "a", "b", "b", "b", "b", IDENTITY)
    # E[geo-point]: attach: the argument 'child' must equal the point of argument 'pose' (expected "a", given "x")
    attach(pose, "x")


def broken_second_argument() -> None:
    e_f = PositionCoord("e", "e", "f", "f", "r", [1.0, 0.0, 0.0])
    g_f = PositionCoord("g", "g", "f", "f", "s", [1.0, 0.0, 0.0])
    # E[geo-point]: relative: the point of argument 'b' must equal the point of argument 'a' (expected "e", given "g")
    # E[geo-body]: relative: the body of argument 'b' must equal the body of argument 'a' (expected "e", given "g")
    # E[geo-coord-frame]: relative: the coordinate frame of argument 'b' must equal the coordinate frame of argument 'a' (expected "r", given "s")
    relative(e_f, g_f)


def broken_method() -> None:
    pose = PoseCoord("t", "t", "t", "base", "base", "base", "base", IDENTITY)
    # E[geo-point]: Arm.mount: the reference point of argument 'base' must equal the reference point of parameter 'base' (expected "world", given "base")
    # E[geo-orientation-frame]: Arm.mount: the reference orientation frame of argument 'base' must equal the reference orientation frame of parameter 'base' (expected "world", given "base")
    # E[geo-body]: Arm.mount: the reference body of argument 'base' must equal the reference body of parameter 'base' (expected "world", given "base")
    # E[geo-coord-frame]: Arm.mount: the coordinate frame of argument 'base' must equal the coordinate frame of parameter 'base' (expected "world", given "base")
    Arm().mount(pose)


def static_unknown_names(name: str, anything: Any) -> None:
    publish(WrenchCoord(name, "tool", "world", "base", [0.0] * 6))
    publish(anything)
    e_f = PositionCoord("e", "e", "f", "f", "r", [1.0, 0.0, 0.0])
    relative(e_f, PositionCoord(name, "e", "f", "f", "r", [1.0, 0.0, 0.0]))
    relative(anything, e_f)


def static_wrong_kind() -> None:
    publish(PositionCoord("e", "e", "f", "f", "r", [1.0, 0.0, 0.0]))  # type: ignore[arg-type]


def runtime_unknown_name() -> None:
    name: str = "gripper"
    publish(WrenchCoord("tcp", name, "world", "base", [0.0] * 6))


B = TypeVar("B", bound=str)


class Mounted(Generic[B]):
    """A generic class: its constructor binds B, its methods then hold it."""

    @geotypes.checked
    def __init__(self, base: PoseCoord[B, B, B, World, World, World, World]) -> None:
        self.base = base

    @geotypes.checked
    def tool(
        self, flange: PoseCoord[Lit["flange"], Lit["flange"], Lit["flange"], B, B, B, B]
    ) -> None:
        pass


def correct_generic_class() -> None:
    mounted = Mounted(PoseCoord("b", "b", "b", "world", "world", "world", "world", IDENTITY))
    # N: Revealed type is "tests.typecheck.cases.hand.user_functions.Mounted[Literal['b']]"
    reveal_type(mounted)
    mounted.tool(PoseCoord("flange", "flange", "flange", "b", "b", "b", "b", IDENTITY))


def broken_constructor() -> None:
    # E[geo-point]: Mounted.__init__: the reference point of argument 'base' must equal the reference point of parameter 'base' (expected "world", given "w")
    # E[geo-orientation-frame]: Mounted.__init__: the reference orientation frame of argument 'base' must equal the reference orientation frame of parameter 'base' (expected "world", given "w")
    # E[geo-body]: Mounted.__init__: the reference body of argument 'base' must equal the reference body of parameter 'base' (expected "world", given "w")
    # E[geo-coord-frame]: Mounted.__init__: the coordinate frame of argument 'base' must equal the coordinate frame of parameter 'base' (expected "world", given "w")
    Mounted(PoseCoord("b", "b", "b", "w", "w", "w", "w", IDENTITY))


def broken_method_of_generic_class() -> None:
    mounted = Mounted(PoseCoord("b", "b", "b", "world", "world", "world", "world", IDENTITY))
    # E[geo-point]: Mounted.tool: the reference point of argument 'flange' must equal the reference point of parameter 'flange' (expected "b", given "x")
    # E[geo-orientation-frame]: Mounted.tool: the reference orientation frame of argument 'flange' must equal the reference orientation frame of parameter 'flange' (expected "b", given "x")
    # E[geo-body]: Mounted.tool: the reference body of argument 'flange' must equal the reference body of parameter 'flange' (expected "b", given "x")
    # E[geo-coord-frame]: Mounted.tool: the coordinate frame of argument 'flange' must equal the coordinate frame of parameter 'flange' (expected "b", given "x")
    mounted.tool(PoseCoord("flange", "flange", "flange", "x", "x", "x", "x", IDENTITY))


def broken_inverse_argument() -> None:
    reaction = WrenchCoord("tcp", "world", "tool", "base", [0.0] * 6)
    # E[geo-body]: publish: the body of argument 'wrench' must equal the body of parameter 'wrench' (expected "tool", given "world")
    # E[geo-body]: publish: the reference body of argument 'wrench' must equal the reference body of parameter 'wrench' (expected "world", given "tool")
    # N: hint: these operands fit publish with the inverse of the argument 'wrench'
    publish(reaction)
