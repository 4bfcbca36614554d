"""A union of literals in one slot is an error unless every member satisfies the rule."""

from typing import Literal

from typing_extensions import reveal_type

from geotypes import PositionCoord


def static_union(point: Literal["e1", "e3"], coord: Literal["r", "s"]) -> None:
    subject = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
    argument = PositionCoord("e2", "C", point, "C", "r", [0.5, 0.0, 0.0])
    # N: Revealed type is "geotypes.PositionCoord[Literal['e2'], Literal['C'], Literal['e1'] | Literal['e3'], Literal['C'], Literal['r']]"
    reveal_type(argument)
    # E[geo-point]: PositionCoord.change_point: the reference point of the argument must equal the point of the subject (expected "e1", given "e1" | "e3")
    subject.change_point(argument)
    free = PositionCoord("e1", "C", "f", "D", coord, [1.0, 2.0, 3.0])
    good = PositionCoord("e2", "C", "e1", "C", "r", [0.5, 0.0, 0.0])
    # E[geo-coord-frame]: PositionCoord.change_point: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "r" | "s", given "r")
    free.change_point(good)


def static_union_in_free_slot(new_point: Literal["e2", "e4"]) -> None:
    subject = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
    argument = PositionCoord(new_point, "C", "e1", "C", "r", [0.5, 0.0, 0.0])
    # N: Revealed type is "geotypes.PositionCoord[Literal['e2'] | Literal['e4'], Literal['C'], Literal['f'], Literal['D'], Literal['r']]"
    reveal_type(subject.change_point(argument))


def static_union_of_relations(flag: bool) -> None:
    subject = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
    good = PositionCoord("e2", "C", "e1", "C", "r", [0.5, 0.0, 0.0])
    bad = PositionCoord("e2", "C", "e9", "C", "r", [0.5, 0.0, 0.0])
    either = good if flag else bad
    # E[geo-point]: PositionCoord.change_point: the reference point of the argument must equal the point of the subject (expected "e1", given "e9")
    subject.change_point(either)
