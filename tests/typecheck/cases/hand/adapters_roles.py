"""The ROS adapters with roles: writers refuse a relation between other roles, naming the
roles (statically only: at run time the strings are compared); readers given frames of
roles return relations typed with them."""

from typing import Any, NewType

import numpy as np
from typing_extensions import reveal_type

from geotypes import Frame, PoseCoord, TwistCoord
from geotypes.ros import from_odometry, message_classes, to_odometry

BaseFrame = NewType("BaseFrame", str)
OdomFrame = NewType("OdomFrame", str)
Odometry: Any = message_classes()["nav_msgs/msg/Odometry"]


def static_role_twist_in_the_parent_frame(
    base: Frame[BaseFrame, BaseFrame], odom: Frame[OdomFrame, OdomFrame]
) -> None:
    pose = PoseCoord.of(base, odom, np.eye(4))
    in_odom = TwistCoord.of(base, odom, coord=odom, linear=[1.0, 0.0, 0.0], angular=[0.0] * 3)
    # E[geo-coord-frame]: to_odometry: the coordinate frame of argument 'twist' must equal the point of argument 'pose' (expected BaseFrame, given OdomFrame)
    to_odometry(pose, in_odom, Odometry)
    body = TwistCoord.of(base, odom, coord=base, linear=[1.0, 0.0, 0.0], angular=[0.0] * 3)
    to_odometry(pose, body, Odometry)


def static_role_readers(base: Frame[BaseFrame, BaseFrame], odom: Frame[OdomFrame, OdomFrame]) -> None:
    msg: Any = None
    pose, twist = from_odometry(msg, parent=odom, child=base)
    # N: Revealed type is "geotypes.TwistCoord[tests.typecheck.cases.hand.adapters_roles.BaseFrame, tests.typecheck.cases.hand.adapters_roles.BaseFrame, tests.typecheck.cases.hand.adapters_roles.OdomFrame, tests.typecheck.cases.hand.adapters_roles.BaseFrame]"
    reveal_type(twist)
    # E[geo-body]: PoseCoord.integrate: the body of the argument must equal the body of the subject (expected BaseFrame, given OdomFrame)
    # E[geo-body]: PoseCoord.integrate: the reference body of the argument must equal the reference body of the subject (expected OdomFrame, given BaseFrame)
    # N: hint: these operands fit PoseCoord.integrate with the inverse of the argument
    # N: hint: these operands fit PoseCoord.integrate with the inverse of the subject
    pose.integrate(TwistCoord.of(odom, base, coord=odom, linear=[0.0] * 3, angular=[0.0] * 3), 0.1)
