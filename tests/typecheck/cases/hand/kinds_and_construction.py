"""Arguments of the wrong kind, pinned coordinate frames, invalid names, arity."""

from typing_extensions import reveal_type

from geotypes import OrientationCoord, PoseCoord, PositionCoord

IDENTITY = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def broken_wrong_kind() -> None:
    subject = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
    orientation = OrientationCoord("a", "C", "b", "D", "b", IDENTITY)
    # E[geo-kind]: PositionCoord.change_point: the argument must be a PositionCoord, given OrientationCoord
    subject.change_point(orientation)


def broken_pinned_orientation() -> None:
    # E[geo-coord-frame]: OrientationCoord: the coordinate frame must equal the reference orientation frame (expected "b", given "c")
    OrientationCoord("a", "C", "b", "D", "c", IDENTITY)


def broken_pinned_pose() -> None:
    # E[geo-coord-frame]: PoseCoord: the coordinate frame must equal the reference orientation frame (expected "b", given "w")
    PoseCoord.from_rotation_translation("e", "a", "C", "f", "b", "D", "w", IDENTITY, [1.0, 2.0, 3.0])


def correct_from_rotation_translation() -> None:
    pose = PoseCoord.from_rotation_translation(
        "e", "a", "C", "f", "b", "D", "b", IDENTITY, [1.0, 2.0, 3.0]
    )
    # N: Revealed type is "geotypes.PoseCoord[Literal['e'], Literal['a'], Literal['C'], Literal['f'], Literal['b'], Literal['D'], Literal['b']]"
    reveal_type(pose)


def broken_empty_name() -> None:
    # E[geo-name]: PositionCoord: the point must be a non-empty name, given ""
    PositionCoord("", "C", "f", "D", "r", [1.0, 2.0, 3.0])


def static_arity() -> None:
    subject = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
    # E[call-arg]: Missing positional argument "position" in call to "change_point" of "PositionCoord"
    subject.change_point()
    # E[call-arg]: Too many arguments for "change_point" of "PositionCoord"
    subject.change_point(subject, subject)
