"""Iterating a names module's ``LINKS`` (issue 20): the loop variable is a union of
the links' literals, which ``robot.pose`` checked inline but which became ``str``
once its result was stored in a variable (mypy widens ``Literal['tcp']?`` on
assignment). The stored result keeps the union, as a constructor's does."""

from typing import Final, Literal, TypeVar

import numpy as np
from typing_extensions import reveal_type

from geotypes import PositionCoord
from geotypes.urdf import UrdfModel, load

# as ``python -m geotypes.urdf names`` writes them
BASE: Final = "base"
TCP: Final = "tcp"
LINKS: Final = (
    BASE,
    TCP,
)
Link = Literal["base", "tcp"]
URDF = '<robot name="r"><link name="base"/><link name="tcp"/><joint name="j" type="revolute"><parent link="base"/><child link="tcp"/></joint></robot>'
robot: UrdfModel[Link] = load(URDF)
Q = np.zeros(1)
C = TypeVar("C", bound=str)
P = [1.0, 2.0, 3.0]


def at(child: C) -> PositionCoord[C, C, Literal["base"], Literal["base"], Literal["base"]]:
    return PositionCoord(child, child, "base", "base", "base", P)


def broken_stored_results_keep_the_union() -> None:
    for link in LINKS:
        pose = robot.pose(link, BASE, Q)
        # N: Revealed type is "geotypes.PoseCoord[Literal['base'] | Literal['tcp'], Literal['base'] | Literal['tcp'], Literal['base'] | Literal['tcp'], Literal['base'], Literal['base'], Literal['base'], Literal['base']]"
        reveal_type(pose)
        # E[geo-point]: PoseCoord.compose: the point of the argument must equal the reference point of the subject (expected "base", given "tcp")
        # E[geo-orientation-frame]: PoseCoord.compose: the orientation frame of the argument must equal the reference orientation frame of the subject (expected "base", given "tcp")
        # E[geo-body]: PoseCoord.compose: the body of the argument must equal the reference body of the subject (expected "base", given "tcp")
        pose.compose(robot.pose(TCP, TCP, Q))
        twist = robot.twist(link, BASE, Q, Q)
        # N: Revealed type is "geotypes.TwistCoord[Literal['base'] | Literal['tcp'], Literal['base'] | Literal['tcp'], Literal['base'], Literal['base'] | Literal['tcp']]"
        reveal_type(twist)
        position = at(link)
        # N: Revealed type is "geotypes.PositionCoord[Literal['base'] | Literal['tcp'], Literal['base'] | Literal['tcp'], Literal['base'], Literal['base'], Literal['base']]"
        reveal_type(position)
