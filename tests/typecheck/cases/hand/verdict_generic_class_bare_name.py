"""A user generic class built from a bare name (issue 20): ``Arm("world")`` was
``Arm[str]``, so its methods' checks against the instance's name were off. A class
type variable used as a name (in a relation slot of a method or an attribute) is
bound to the literal name at construction, as a helper's type variable is."""

from typing import Generic, Literal, TypeVar

from typing_extensions import reveal_type

from geotypes import PositionCoord

P = [1.0, 2.0, 3.0]
B = TypeVar("B", bound=str)
C = TypeVar("C", bound=str)


class Arm(Generic[B]):
    """An arm on a base given by its name."""

    def __init__(self, base: B) -> None:
        self.base = base

    def pose_of(self, target: PositionCoord[C, C, B, B, B]) -> C:
        return target.point


class Plain(Generic[B]):
    """A class whose type variable is no name of a relation: left to mypy."""

    def __init__(self, item: B) -> None:
        self.item = item


def built_from_a_bare_name(name: str) -> None:
    arm = Arm("world")
    # N: Revealed type is "tests.typecheck.cases.hand.verdict_generic_class_bare_name.Arm[Literal['world']]"
    reveal_type(arm)
    arm.pose_of(PositionCoord("cup", "cup", "world", "world", "world", P))  # correct
    # E[geo-point]: Arm.pose_of: the reference point of argument 'target' must equal the reference point of parameter 'target' (expected "world", given "table")
    # E[geo-body]: Arm.pose_of: the reference body of argument 'target' must equal the reference body of parameter 'target' (expected "world", given "table")
    # E[geo-coord-frame]: Arm.pose_of: the coordinate frame of argument 'target' must equal the coordinate frame of parameter 'target' (expected "world", given "table")
    Arm("world").pose_of(PositionCoord("cup", "cup", "table", "table", "table", P))
    # N: Revealed type is "tests.typecheck.cases.hand.verdict_generic_class_bare_name.Arm[Any]"
    reveal_type(Arm(name))  # an unknown name: accepted everywhere
    Arm(name).pose_of(PositionCoord("cup", "cup", "table", "table", "table", P))
    # N: Revealed type is "tests.typecheck.cases.hand.verdict_generic_class_bare_name.Plain[str]"
    reveal_type(Plain("world"))
    typed: Arm[Literal["world"]] = Arm("world")
    typed.pose_of(PositionCoord("cup", "cup", "world", "world", "world", P))
