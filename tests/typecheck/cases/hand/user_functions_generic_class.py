"""Methods of a user's generic class: the instance binds the class's type variables.

``class Arm(Generic[Base])`` whose ``__init__`` takes ``PoseCoord[..., Base, ...]``
is typed ``Arm[Literal["world"]]`` by the call that builds it; its methods then
hold ``Base`` as that literal, statically (mypy's own binding, checked slot by
slot by the plugin) and at run time: ``@geotypes.checked`` remembers on the
instance the names its first checked call bound, and a base such as
``Arm[Literal["table"]]`` fixes them for a subclass.
"""

from typing import Generic, Literal, TypeVar

from typing_extensions import reveal_type

import geotypes
from geotypes import PoseCoord, PositionCoord

Base = TypeVar("Base", bound=str)
C = TypeVar("C", bound=str)
IDENTITY = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
Shoulder = Literal["shoulder"]


class Arm(Generic[Base]):
    """An arm mounted on a base: its poses are w.r.t. that base."""

    @geotypes.checked
    def __init__(
        self, base_pose: PoseCoord[Shoulder, Shoulder, Shoulder, Base, Base, Base, Base]
    ) -> None:
        self.base_pose = base_pose

    @geotypes.checked
    def reach(self, target: PositionCoord[C, C, Base, Base, Base]) -> C:
        return target.point


class TableArm(Arm[Literal["table"]]):
    """An arm whose base is fixed by its class."""


def _shoulder(base: str) -> PoseCoord[str, str, str, str, str, str, str]:
    return PoseCoord("shoulder", "shoulder", "shoulder", base, base, base, base, IDENTITY)


def correct_methods_hold_the_instance_names() -> None:
    arm = Arm(
        PoseCoord("shoulder", "shoulder", "shoulder", "world", "world", "world", "world", IDENTITY)
    )
    # N: Revealed type is "tests.typecheck.cases.hand.user_functions_generic_class.Arm[Literal['world']]"
    reveal_type(arm)
    # N: Revealed type is "Literal['cup']"
    reveal_type(arm.reach(PositionCoord("cup", "cup", "world", "world", "world", [1.0, 0.0, 0.0])))
    table = TableArm(
        PoseCoord("shoulder", "shoulder", "shoulder", "table", "table", "table", "table", IDENTITY)
    )
    table.reach(PositionCoord("cup", "cup", "table", "table", "table", [1.0, 0.0, 0.0]))


def correct_two_instances_keep_their_own_names() -> None:
    world = Arm(
        PoseCoord("shoulder", "shoulder", "shoulder", "world", "world", "world", "world", IDENTITY)
    )
    cart = Arm(
        PoseCoord("shoulder", "shoulder", "shoulder", "cart", "cart", "cart", "cart", IDENTITY)
    )
    world.reach(PositionCoord("cup", "cup", "world", "world", "world", [1.0, 0.0, 0.0]))
    cart.reach(PositionCoord("cup", "cup", "cart", "cart", "cart", [1.0, 0.0, 0.0]))


def broken_method_against_the_instance() -> None:
    arm = Arm(
        PoseCoord("shoulder", "shoulder", "shoulder", "world", "world", "world", "world", IDENTITY)
    )
    # E[geo-point]: Arm.reach: the reference point of argument 'target' must equal the reference point of parameter 'target' (expected "world", given "cart")
    # E[geo-body]: Arm.reach: the reference body of argument 'target' must equal the reference body of parameter 'target' (expected "world", given "cart")
    # E[geo-coord-frame]: Arm.reach: the coordinate frame of argument 'target' must equal the coordinate frame of parameter 'target' (expected "world", given "cart")
    arm.reach(PositionCoord("cup", "cup", "cart", "cart", "cart", [1.0, 0.0, 0.0]))


def broken_subclass_fixes_the_base() -> None:
    table = TableArm(
        PoseCoord("shoulder", "shoulder", "shoulder", "table", "table", "table", "table", IDENTITY)
    )
    # E[geo-point]: Arm.reach: the reference point of argument 'target' must equal the reference point of parameter 'target' (expected "table", given "world")
    # E[geo-body]: Arm.reach: the reference body of argument 'target' must equal the reference body of parameter 'target' (expected "table", given "world")
    # E[geo-coord-frame]: Arm.reach: the coordinate frame of argument 'target' must equal the coordinate frame of parameter 'target' (expected "table", given "world")
    table.reach(PositionCoord("cup", "cup", "world", "world", "world", [1.0, 0.0, 0.0]))


def broken_subclass_constructor() -> None:
    on_world = PoseCoord(
        "shoulder", "shoulder", "shoulder", "world", "world", "world", "world", IDENTITY
    )
    # E[geo-point]: Arm.__init__: the reference point of argument 'base_pose' must equal the reference point of parameter 'base_pose' (expected "table", given "world")
    # E[geo-orientation-frame]: Arm.__init__: the reference orientation frame of argument 'base_pose' must equal the reference orientation frame of parameter 'base_pose' (expected "table", given "world")
    # E[geo-body]: Arm.__init__: the reference body of argument 'base_pose' must equal the reference body of parameter 'base_pose' (expected "table", given "world")
    # E[geo-coord-frame]: Arm.__init__: the coordinate frame of argument 'base_pose' must equal the coordinate frame of parameter 'base_pose' (expected "table", given "world")
    TableArm(on_world)


def static_unknown_base(name: str) -> None:
    arm = Arm(_shoulder(name))
    # N: Revealed type is "tests.typecheck.cases.hand.user_functions_generic_class.Arm[Any]"
    reveal_type(arm)
    arm.reach(PositionCoord("cup", "cup", "cart", "cart", "cart", [1.0, 0.0, 0.0]))


def runtime_unknown_base() -> None:
    arm = Arm(_shoulder("world"))
    arm.reach(PositionCoord("cup", "cup", "cart", "cart", "cart", [1.0, 0.0, 0.0]))
