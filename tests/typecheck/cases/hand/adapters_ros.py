"""Typed ROS adapters: the writers' conventions refuse relations with other names, in the
runtime's words (``RosError``); the readers return relations typed with the frames,
names or roles given.

REP 105's ``to_odometry`` takes the pose of child w.r.t. parent and the twist of child
w.r.t. parent at the child's origin in the child's frame: ``PoseCoord[C, C, C, P, P, P,
P]`` and ``TwistCoord[C, C, P, C]`` in its signature. Executed by the parity test:
the runtime raises the same text (a ``RosError``, a ``SemanticError``).
"""

from typing import Any, Final, Literal, NewType

import numpy as np
from typing_extensions import reveal_type

from geotypes import Frame, PoseCoord, TwistCoord, WrenchCoord
from geotypes.ros import (
    from_odometry,
    from_transform_stamped,
    from_wrench_stamped,
    message_classes,
    read_odometry,
    to_odometry,
    to_transform_stamped,
    to_twist_stamped,
    to_wrench_stamped,
)

ODOM: Final = "odom"
BASE: Final = "base_link"
ODOM_FRAME: Final[Frame[Literal["odom"], Literal["odom"]]] = Frame("odom")
BASE_FRAME: Final[Frame[Literal["base_link"], Literal["base_link"]]] = Frame("base_link")
BaseFrame = NewType("BaseFrame", str)
OdomFrame = NewType("OdomFrame", str)
CLASSES = message_classes()  # rosbags' ROS 2 classes
Odometry: Any = CLASSES["nav_msgs/msg/Odometry"]
TransformStamped: Any = CLASSES["geometry_msgs/msg/TransformStamped"]
pose = PoseCoord(BASE, BASE, BASE, ODOM, ODOM, ODOM, ODOM, np.eye(4))
msg: Any = to_odometry(pose, TwistCoord(BASE, BASE, ODOM, BASE, np.zeros(6)), Odometry)
tf: Any = to_transform_stamped(pose, TransformStamped)
ft: Any = to_wrench_stamped(
    WrenchCoord("ft", "Tool", "World", "ft", np.zeros(6)), CLASSES["geometry_msgs/msg/WrenchStamped"]
)


def correct_rep_105() -> None:
    body_twist = TwistCoord(BASE, BASE, ODOM, BASE, np.zeros(6))
    to_odometry(pose, body_twist, Odometry, stamp=5)
    to_transform_stamped(pose, TransformStamped)


def broken_twist_in_the_parent_frame() -> None:
    in_odom = TwistCoord(BASE, BASE, ODOM, ODOM, np.zeros(6))
    # E[geo-coord-frame]: to_odometry: the coordinate frame of argument 'twist' must equal the point of argument 'pose' (expected "base_link", given "odom")
    to_odometry(pose, in_odom, Odometry)


def broken_twist_at_another_point_wrt_another_body() -> None:
    twist = TwistCoord("laser", BASE, "map", BASE, np.zeros(6))
    # E[geo-point]: to_odometry: the point of argument 'twist' must equal the point of argument 'pose' (expected "base_link", given "laser")
    # E[geo-body]: to_odometry: the reference body of argument 'twist' must equal the reference body of argument 'pose' (expected "odom", given "map")
    to_odometry(pose, twist, Odometry)


def broken_not_a_tf_frame() -> None:
    camera = PoseCoord("cup", "c", "Cup", "cam", "cam", "Camera", "cam", np.eye(4))
    # E[geo-point]: to_transform_stamped: the orientation frame of argument 'pose' must equal the point of argument 'pose' (expected "cup", given "c")
    # E[geo-point]: to_transform_stamped: the body of argument 'pose' must equal the point of argument 'pose' (expected "cup", given "Cup")
    # E[geo-point]: to_transform_stamped: the reference body of argument 'pose' must equal the reference point of argument 'pose' (expected "cam", given "Camera")
    to_transform_stamped(camera, TransformStamped)


def broken_stamped_vectors_about_another_point() -> None:
    twist = TwistCoord("tip", "Tool", "World", "ft", np.zeros(6))
    # E[geo-coord-frame]: to_twist_stamped: the coordinate frame of argument 'twist' must equal the point of argument 'twist' (expected "tip", given "ft")
    to_twist_stamped(twist, CLASSES["geometry_msgs/msg/TwistStamped"])
    wrench = WrenchCoord("tip", "Tool", "World", "ft", np.zeros(6))
    # E[geo-coord-frame]: to_wrench_stamped: the coordinate frame of argument 'wrench' must equal the point of argument 'wrench' (expected "tip", given "ft")
    to_wrench_stamped(wrench, CLASSES["geometry_msgs/msg/WrenchStamped"])


def correct_readers_typed_with_names_and_frames() -> None:
    # N: Revealed type is "tuple[geotypes.PoseCoord[Literal['base_link'], Literal['base_link'], Literal['base_link'], Literal['odom'], Literal['odom'], Literal['odom'], Literal['odom']], geotypes.TwistCoord[Literal['base_link'], Literal['base_link'], Literal['odom'], Literal['base_link']]]"
    reveal_type(from_odometry(msg, parent=ODOM, child=BASE))
    # N: Revealed type is "geotypes.PoseCoord[Literal['base_link'], Literal['base_link'], Literal['base_link'], Literal['odom'], Literal['odom'], Literal['odom'], Literal['odom']]"
    reveal_type(from_transform_stamped(tf, parent=ODOM_FRAME, child=BASE_FRAME))
    # N: Revealed type is "geotypes.WrenchCoord[Literal['ft'], Literal['Tool'], Literal['World'], Literal['ft']]"
    reveal_type(from_wrench_stamped(ft, body="Tool", ref_body="World", frame="ft"))
    # N: Revealed type is "tuple[geotypes.PoseCoord[Any, Any, Any, Any, Any, Any, Any], geotypes.TwistCoord[Any, Any, Any, Any]]"
    reveal_type(from_odometry(msg))
    # a frame and a name mixed keep both literals
    # N: Revealed type is "geotypes.TwistCoord[Literal['base_link'], Literal['base_link'], Literal['odom'], Literal['base_link']]"
    reveal_type(from_odometry(msg, parent=ODOM_FRAME, child=BASE)[1])
    # N: Revealed type is "geotypes.PoseCoord[Literal['base_link'], Literal['base_link'], Literal['base_link'], Literal['odom'], Literal['odom'], Literal['odom'], Literal['odom']]"
    reveal_type(from_transform_stamped(tf, parent="odom", child=BASE_FRAME))


def static_readers_typed_with_roles(base: BaseFrame, odom: OdomFrame) -> None:
    pose, twist = from_odometry(msg, parent=odom, child=base)
    # N: Revealed type is "geotypes.PoseCoord[tests.typecheck.cases.hand.adapters_ros.BaseFrame, tests.typecheck.cases.hand.adapters_ros.BaseFrame, tests.typecheck.cases.hand.adapters_ros.BaseFrame, tests.typecheck.cases.hand.adapters_ros.OdomFrame, tests.typecheck.cases.hand.adapters_ros.OdomFrame, tests.typecheck.cases.hand.adapters_ros.OdomFrame, tests.typecheck.cases.hand.adapters_ros.OdomFrame]"
    reveal_type(pose)
    to_odometry(pose, twist, Odometry)
    _, twists = read_odometry("drive.bag", "/odom", parent=odom, child=base)
    # N: Revealed type is "geotypes.TwistCoord[tests.typecheck.cases.hand.adapters_ros.BaseFrame, tests.typecheck.cases.hand.adapters_ros.BaseFrame, tests.typecheck.cases.hand.adapters_ros.OdomFrame, tests.typecheck.cases.hand.adapters_ros.BaseFrame]"
    reveal_type(twists.relation)


def broken_read_names_then_compose_the_wrong_way() -> None:
    read, _ = from_odometry(msg, parent=ODOM, child=BASE)
    # E[geo-point]: PoseCoord.compose: the point of the argument must equal the reference point of the subject (expected "odom", given "base_link")
    # E[geo-orientation-frame]: PoseCoord.compose: the orientation frame of the argument must equal the reference orientation frame of the subject (expected "odom", given "base_link")
    # E[geo-body]: PoseCoord.compose: the body of the argument must equal the reference body of the subject (expected "odom", given "base_link")
    # N: hint: these operands fit PoseCoord.compose with the inverse of the argument
    # N: hint: these operands fit PoseCoord.compose with the inverse of the subject
    read.compose(read)
