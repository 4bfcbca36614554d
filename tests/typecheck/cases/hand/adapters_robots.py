"""Typed robots: ``UrdfModel[Link]`` refuses a link it does not have, as the runtime does.

``Link`` is the robot's names module's literal type; its ``..._FRAME`` constants
are ``Frame[N, N]``. ``pose`` and ``twist`` take names or frames (mixed too) and
keep their literal names; the queries of ``robot.graph(q)`` (a ``RobotGraph[Link]``)
refuse other names with the graph's own message. An untyped robot
(``load(...)`` alone) leaves link names to the runtime. Executed by the parity test:
the runtime raises the same text.
"""

from typing import Final, Literal

import numpy as np
from typing_extensions import reveal_type

from geotypes import Frame
from geotypes.urdf import UrdfModel, load

Link = Literal["base", "tcp"]
TCP: Final = "tcp"
BASE: Final = "base"
TCP_FRAME: Final[Frame[Literal["tcp"], Literal["tcp"]]] = Frame("tcp")
BASE_FRAME: Final[Frame[Literal["base"], Literal["base"]]] = Frame("base")
OTHER_FRAME: Final[Frame[Literal["bsae"], Literal["bsae"]]] = Frame("bsae")
URDF = '<robot name="r"><link name="base"/><link name="tcp"/><joint name="j" type="revolute"><parent link="base"/><child link="tcp"/></joint></robot>'
robot: UrdfModel[Link] = load(URDF)
Q = np.zeros(1)


def correct_names_and_frames() -> None:
    # N: Revealed type is "geotypes.PoseCoord[Literal['tcp'], Literal['tcp'], Literal['tcp'], Literal['base'], Literal['base'], Literal['base'], Literal['base']]"
    reveal_type(robot.pose(TCP_FRAME, BASE_FRAME, Q))
    # N: Revealed type is "geotypes.PoseCoord[Literal['tcp'], Literal['tcp'], Literal['tcp'], Literal['base'], Literal['base'], Literal['base'], Literal['base']]"
    reveal_type(robot.pose(TCP_FRAME, BASE, Q))
    # N: Revealed type is "geotypes.TwistCoord[Literal['tcp'], Literal['tcp'], Literal['base'], Literal['tcp']]"
    reveal_type(robot.twist(TCP, BASE_FRAME, Q, Q))
    # N: Revealed type is "geotypes.urdf.RobotGraph[Literal['base'] | Literal['tcp']]"
    reveal_type(robot.graph(Q))


def broken_unknown_link_name() -> None:
    # E[geo-name]: UrdfModel.pose: "bsae" is not a link of the robot (did you mean "base"?); its links: "base", "tcp"
    robot.pose(TCP, "bsae", Q)


def broken_unknown_link_frame() -> None:
    # E[geo-name]: UrdfModel.twist: "bsae" is not a link of the robot (did you mean "base"?); its links: "base", "tcp"
    robot.twist(OTHER_FRAME, TCP_FRAME, Q, Q)


def broken_unknown_name_in_a_graph_query() -> None:
    graph = robot.graph(Q, Q)
    # E[geo-name]: RelationGraph.pose: the graph knows no point "bsae" (did you mean "base"?); known points: "base", "tcp"
    graph.pose(TCP, TCP, TCP, "bsae", BASE, BASE)
    # E[geo-name]: RelationGraph.twist: the graph knows no orientation frame "world"; known orientation frames: "base", "tcp"
    graph.twist(TCP, TCP, BASE, "world")


def broken_compose_keeps_checking() -> None:
    tool = robot.pose(TCP_FRAME, BASE_FRAME, Q)
    # E[geo-point]: PoseCoord.compose: the point of the argument must equal the reference point of the subject (expected "base", given "tcp")
    # E[geo-orientation-frame]: PoseCoord.compose: the orientation frame of the argument must equal the reference orientation frame of the subject (expected "base", given "tcp")
    # E[geo-body]: PoseCoord.compose: the body of the argument must equal the reference body of the subject (expected "base", given "tcp")
    # N: hint: these operands fit PoseCoord.compose with the inverse of the argument
    # N: hint: these operands fit PoseCoord.compose with the inverse of the subject
    tool.compose(tool)


def static_untyped_robot_leaves_names_to_the_runtime() -> None:
    loose = load(URDF)
    loose.pose(TCP, "bsae", Q)
    loose.graph(Q).pose(TCP, TCP, TCP, "bsae", BASE, BASE)


def static_names_not_literal_are_left_to_the_runtime(name: str) -> None:
    robot.pose(TCP, name, Q)
