"""Frames: relations built with ``of`` and graph queries by frames (third edition).

``Frame("tcp", "Tool")`` names a point and an orientation frame fixed to a body; ``of``
gives exactly the long form's names, so every later operation is checked as for the
long form. The checker must keep the frames' literal names (``Frame[N, B]``).
"""

import numpy as np

from geotypes import Frame, PoseCoord, PositionCoord, RelationGraph, TwistCoord, WrenchCoord

T = np.eye(4)
TCP = Frame("tcp", "Tool")
FLANGE = Frame("fl", "Flange")
BASE = Frame("base")
WORLD = Frame("world")

tool = PoseCoord.of(TCP, FLANGE, T)
flange = PoseCoord.of(FLANGE, BASE, T)
tool_base = tool.compose(flange)
tool_base.compose(PoseCoord.of(BASE, WORLD, T))
flange.compose(tool)  # error: composed backwards
tool.compose(PoseCoord.of(BASE, WORLD, T))  # error: a link is missing

body = TwistCoord.of(TCP, BASE, np.zeros(6), coord=TCP)
tool_base.integrate(body, 0.1)
world_twist = TwistCoord.of(TCP, BASE, np.zeros(6), coord=WORLD)
tool_base.integrate(world_twist, 0.1)  # error: a twist in no form of integrate
body.power(WrenchCoord.of(TCP, BASE, np.zeros(6), coord=TCP))
body.power(WrenchCoord.of(TCP, BASE, np.zeros(6), coord=BASE))  # error: another frame
body + TwistCoord.of(TCP, BASE, np.zeros(6), coord=BASE)  # error: another coordinate frame

offset = PositionCoord.of(TCP, FLANGE, [0.0, 0.0, 0.1])
offset.compose(PositionCoord.of(FLANGE, BASE, [0.0, 0.0, 0.0], coord=FLANGE))
offset.compose(PositionCoord.of(FLANGE, BASE, [0.0, 0.0, 0.0]))  # error: coord base, not fl

TwistCoord.of(TCP, BASE, np.zeros(6))  # error: coord= is required for a twist
PoseCoord.of(TCP, "base", T)  # error: a name is not a Frame


def queries(graph: RelationGraph) -> None:
    pose = graph.pose(TCP, BASE)
    pose.compose(graph.pose(BASE, WORLD))
    pose.compose(graph.pose(FLANGE, WORLD))  # error: fl is not base
    twist = graph.twist(TCP, BASE, coord=TCP)
    twist.power(graph.wrench(TCP, BASE, coord=TCP))
    twist.power(graph.wrench(TCP, BASE, coord=BASE))  # error: another coordinate frame
    graph.twist(TCP, BASE)  # error: coord= is required
