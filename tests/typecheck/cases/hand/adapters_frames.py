"""The adapters with frames: a robot graph queried by frames refuses a frame that is no link
(the graph's message, as at run time)."""

from typing import Final, Literal

import numpy as np
from typing_extensions import reveal_type

from geotypes import Frame
from geotypes.urdf import UrdfModel, load

Link = Literal["base", "tcp"]
TCP: Final[Frame[Literal["tcp"], Literal["tcp"]]] = Frame("tcp")
BASE: Final[Frame[Literal["base"], Literal["base"]]] = Frame("base")
OTHER: Final[Frame[Literal["bsae"], Literal["bsae"]]] = Frame("bsae")
URDF = '<robot name="r"><link name="base"/><link name="tcp"/><joint name="j" type="revolute"><parent link="base"/><child link="tcp"/></joint></robot>'
robot: UrdfModel[Link] = load(URDF)
Q = np.zeros(1)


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
