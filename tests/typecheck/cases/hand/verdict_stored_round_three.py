"""Names lost through storage, fixed (issue 20): a constructor class method stored in
a variable (``from_rpy = PoseCoord.from_rpy_translation``) built relations with ``str``
names, and an operation stored as a class attribute (``class Ops: compose =
PositionCoord.compose``) was not checked. Both are now checked as the originals."""

from typing_extensions import reveal_type

from geotypes import PoseCoord, PositionCoord

P = [1.0, 2.0, 3.0]


def stored_constructor() -> None:
    from_rpy = PoseCoord.from_rpy_translation
    pose = from_rpy("e", "a", "C", "f", "b", "D", "b", [0.0, 0.0, 0.0], P)
    # N: Revealed type is "geotypes.PoseCoord[Literal['e'], Literal['a'], Literal['C'], Literal['f'], Literal['b'], Literal['D'], Literal['b']]"
    reveal_type(pose)
    # E[geo-coord-frame]: PoseCoord: the coordinate frame must equal the reference orientation frame (expected "b", given "x")
    from_rpy("e", "a", "C", "f", "b", "D", "x", [0.0, 0.0, 0.0], P)


class Ops:
    compose = PositionCoord.compose
    make = PoseCoord.from_rpy_translation


def class_attribute_operations() -> None:
    a = PositionCoord("e", "C", "f", "D", "r", P)
    b = PositionCoord("x", "D", "g", "E", "r", P)
    # E[geo-point]: PositionCoord.compose: the point of the argument must equal the reference point of the subject (expected "f", given "x")
    Ops.compose(a, b)
    good = PositionCoord("f", "D", "g", "E", "r", P)
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['C'], Literal['g'], Literal['E'], Literal['r']]"
    reveal_type(Ops.compose(a, good))
