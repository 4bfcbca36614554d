"""The adapters with frames and roles: a robot graph queried by frames refuses a frame that is
no link (the graph's message, as at run time); ROS writers refuse a relation between other
roles, naming the roles; readers given frames of roles return relations typed with them."""

from typing import Any, Final, Literal, NewType

import numpy as np
from typing_extensions import reveal_type

from geotypes import Frame, PoseCoord, TwistCoord
from geotypes.ros import from_odometry, message_classes, to_odometry
from geotypes.urdf import UrdfModel, load

Link = Literal["base", "tcp"]
TCP: Final[Frame[Literal["tcp"], Literal["tcp"]]] = Frame("tcp")
BASE: Final[Frame[Literal["base"], Literal["base"]]] = Frame("base")
OTHER: Final[Frame[Literal["bsae"], Literal["bsae"]]] = Frame("bsae")
URDF = '<robot name="r"><link name="base"/><link name="tcp"/><joint name="j" type="revolute"><parent link="base"/><child link="tcp"/></joint></robot>'
robot: UrdfModel[Link] = load(URDF)
Q = np.zeros(1)
BaseFrame = NewType("BaseFrame", str)
OdomFrame = NewType("OdomFrame", str)
Odometry: Any = message_classes()["nav_msgs/msg/Odometry"]


def correct_robot_graph_by_frames() -> None:
    graph = robot.graph(Q, Q)
    # N: Revealed type is "geotypes.PoseCoord[Literal['tcp'], Literal['tcp'], Literal['tcp'], Literal['base'], Literal['base'], Literal['base'], Literal['base']]"
    reveal_type(graph.pose(TCP, BASE))
    # N: Revealed type is "geotypes.TwistCoord[Literal['tcp'], Literal['tcp'], Literal['base'], Literal['base']]"
    reveal_type(graph.twist(TCP, BASE, coord=BASE))


def broken_robot_graph_frame_not_a_link() -> None:
    graph = robot.graph(Q)
    # E[geo-name]: RelationGraph.pose: the graph knows no point "bsae" (did you mean "base"?); known points: "base", "tcp"
    graph.pose(TCP, OTHER)


def broken_robot_graph_coord_frame_not_a_link() -> None:
    graph = robot.graph(Q, Q)
    # E[geo-name]: RelationGraph.twist: the graph knows no orientation frame "bsae" (did you mean "base"?); known orientation frames: "base", "tcp"
    graph.twist(TCP, BASE, coord=OTHER)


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
    # N: Revealed type is "geotypes.TwistCoord[tests.typecheck.cases.hand.adapters_frames.BaseFrame, tests.typecheck.cases.hand.adapters_frames.BaseFrame, tests.typecheck.cases.hand.adapters_frames.OdomFrame, tests.typecheck.cases.hand.adapters_frames.BaseFrame]"
    reveal_type(twist)
    # E[geo-body]: PoseCoord.integrate: the body of the argument must equal the body of the subject (expected BaseFrame, given OdomFrame)
    # E[geo-body]: PoseCoord.integrate: the reference body of the argument must equal the reference body of the subject (expected OdomFrame, given BaseFrame)
    # N: hint: these operands fit PoseCoord.integrate with the inverse of the argument
    # N: hint: these operands fit PoseCoord.integrate with the inverse of the subject
    pose.integrate(TwistCoord.of(odom, base, coord=odom, linear=[0.0] * 3, angular=[0.0] * 3), 0.1)
