"""Representation constructors infer literal names; a batch is the same class as a single one."""

import numpy as np
from typing_extensions import reveal_type

from geotypes import OrientationCoord, PoseCoord, PositionCoord


def correct_quaternion_constructor() -> None:
    orientation = OrientationCoord.from_quaternion_wxyz("a", "C", "b", "D", "b", [1.0, 0.0, 0.0, 0.0])
    # N: Revealed type is "geotypes.OrientationCoord[Literal['a'], Literal['C'], Literal['b'], Literal['D'], Literal['b']]"
    reveal_type(orientation)


def correct_euler_pose_constructor() -> None:
    pose = PoseCoord.from_euler_translation(
        "e", "a", "C", "f", "b", "D", "b", [0.1, 0.2, 0.3], [1.0, 2.0, 3.0], axes="zyx", kind="intrinsic"
    )
    # N: Revealed type is "geotypes.PoseCoord[Literal['e'], Literal['a'], Literal['C'], Literal['f'], Literal['b'], Literal['D'], Literal['b']]"
    reveal_type(pose)


def broken_pinned_quaternion_pose() -> None:
    # E[geo-coord-frame]: PoseCoord: the coordinate frame must equal the reference orientation frame (expected "b", given "w")
    PoseCoord.from_quaternion_xyzw_translation("e", "a", "C", "f", "b", "D", "w", [0.0, 0.0, 0.0, 1.0], [1.0, 2.0, 3.0])


def correct_batch_element() -> None:
    batch = PoseCoord.from_rotation_vector_translation(
        "e", "a", "C", "f", "b", "D", "b", np.zeros((5, 3)), np.ones((5, 3))
    )
    # N: Revealed type is "geotypes.PoseCoord[Literal['e'], Literal['a'], Literal['C'], Literal['f'], Literal['b'], Literal['D'], Literal['b']]"
    reveal_type(batch[0])


def broken_batch_change_point() -> None:
    subject = PositionCoord("e1", "C", "f", "D", "r", np.zeros((4, 3)))
    wrong = PositionCoord("e2", "C", "e3", "C", "r", np.zeros((4, 3)))
    # E[geo-point]: PositionCoord.change_point: the reference point of the argument must equal the point of the subject (expected "e1", given "e3")
    subject.change_point(wrong)
