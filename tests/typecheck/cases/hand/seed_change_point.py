"""The seed paper's worked example: change_point with a wrong reference point."""

from typing import Final

from typing_extensions import reveal_type

from geotypes import PositionCoord

E1: Final = "e1"


def correct_seed() -> None:
    subject = PositionCoord(E1, "C", "f", "D", "r", [1.0, 2.0, 3.0])
    # N: Revealed type is "geotypes.PositionCoord[Literal['e1'], Literal['C'], Literal['f'], Literal['D'], Literal['r']]"
    reveal_type(subject)
    argument = PositionCoord("e2", "C", "e1", "C", "r", [0.5, 0.0, 0.0])
    moved = subject.change_point(argument)
    # N: Revealed type is "geotypes.PositionCoord[Literal['e2'], Literal['C'], Literal['f'], Literal['D'], Literal['r']]"
    reveal_type(moved)


def broken_seed() -> None:
    subject = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
    argument = PositionCoord("e2", "C", "e3", "C", "r", [0.5, 0.0, 0.0])
    # E[geo-point]: PositionCoord.change_point: the reference point of the argument must equal the point of the subject (expected "e1", given "e3")
    subject.change_point(argument)


def broken_keyword() -> None:
    subject = PositionCoord(point="e1", body="C", ref_point="f", ref_body="D", coord_frame="r",
                            numbers=[1.0, 2.0, 3.0])
    # N: Revealed type is "geotypes.PositionCoord[Literal['e1'], Literal['C'], Literal['f'], Literal['D'], Literal['r']]"
    reveal_type(subject)
    argument = PositionCoord("e2", "C", "e1", "K", "r", [0.5, 0.0, 0.0])
    # E[geo-body]: PositionCoord.change_point: the reference body of the argument must equal the body of the subject (expected "C", given "K")
    subject.change_point(position=argument)


def broken_fits_change_reference_point() -> None:
    subject = PositionCoord("e", "C", "f", "D", "r", [1.0, 2.0, 3.0])
    argument = PositionCoord("f", "D", "f2", "D", "r", [0.5, 0.0, 0.0])
    # E[geo-point]: PositionCoord.change_point: the reference point of the argument must equal the point of the subject (expected "e", given "f2")
    # E[geo-body]: PositionCoord.change_point: the body of the argument must equal the body of the subject (expected "C", given "D")
    # E[geo-body]: PositionCoord.change_point: the reference body of the argument must equal the body of the subject (expected "C", given "D")
    # N: hint: these operands fit PositionCoord.compose
    # N: hint: these operands fit PositionCoord.change_reference_point
    subject.change_point(argument)


def broken_swapped_compose() -> None:
    first = PositionCoord("e", "C", "f", "D", "r", [1.0, 2.0, 3.0])
    second = PositionCoord("f", "D", "g", "E", "r", [0.5, 0.0, 0.0])
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['C'], Literal['g'], Literal['E'], Literal['r']]"
    reveal_type(first.compose(second))
    # E[geo-point]: PositionCoord.compose: the point of the argument must equal the reference point of the subject (expected "g", given "e")
    # E[geo-body]: PositionCoord.compose: the body of the argument must equal the reference body of the subject (expected "E", given "C")
    # N: hint: these operands fit PositionCoord.compose with the subject and the argument swapped
    second.compose(first)


def broken_unbound_through_class() -> None:
    subject = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
    good = PositionCoord("e2", "C", "e1", "C", "r", [0.5, 0.0, 0.0])
    # N: Revealed type is "geotypes.PositionCoord[Literal['e2'], Literal['C'], Literal['f'], Literal['D'], Literal['r']]"
    reveal_type(PositionCoord.change_point(subject, good))
    bad = PositionCoord("e2", "C", "e1", "C", "s", [0.5, 0.0, 0.0])
    # E[geo-coord-frame]: PositionCoord.change_point: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "r", given "s")
    PositionCoord.change_point(subject, bad)
