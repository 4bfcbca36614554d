"""A RelationGraph query with role names returns a relation typed with those roles
(third edition), so what is done with it is checked by role."""

from typing import NewType

import numpy as np
from typing_extensions import reveal_type

from geotypes import PoseCoord, PositionCoord, RelationGraph

BaseFrame = NewType("BaseFrame", str)
OdomFrame = NewType("OdomFrame", str)
ToolFrame = NewType("ToolFrame", str)

CONFIG: dict[str, str] = {"base": "base_link", "odom": "odom", "tool": "tool0"}
BASE = BaseFrame(CONFIG["base"])
ODOM = OdomFrame(CONFIG["odom"])
TOOL = ToolFrame(CONFIG["tool"])


def _graph() -> RelationGraph:
    graph = RelationGraph()
    graph.add(PoseCoord(TOOL, TOOL, "Tool", BASE, BASE, "Base", BASE, np.eye(4)))
    graph.add(PoseCoord(BASE, BASE, "Base", ODOM, ODOM, "Odom", ODOM, np.eye(4)))
    return graph


def correct_queries_typed_by_role() -> None:
    graph = _graph()
    # N: Revealed type is "geotypes.PoseCoord[tests.typecheck.cases.hand.roles_graph.ToolFrame, tests.typecheck.cases.hand.roles_graph.ToolFrame, Literal['Tool'], tests.typecheck.cases.hand.roles_graph.OdomFrame, tests.typecheck.cases.hand.roles_graph.OdomFrame, Literal['Odom'], tests.typecheck.cases.hand.roles_graph.OdomFrame]"
    reveal_type(graph.pose(TOOL, TOOL, "Tool", ODOM, ODOM, "Odom"))
    # N: Revealed type is "geotypes.PositionCoord[tests.typecheck.cases.hand.roles_graph.ToolFrame, Literal['Tool'], tests.typecheck.cases.hand.roles_graph.BaseFrame, Literal['Base'], tests.typecheck.cases.hand.roles_graph.OdomFrame]"
    reveal_type(graph.position(TOOL, "Tool", BASE, "Base", ODOM))
    tool_in_base = graph.pose(TOOL, TOOL, "Tool", BASE, BASE, "Base")
    base_in_odom = graph.pose(BASE, BASE, "Base", ODOM, ODOM, "Odom")
    tool_in_base.compose(base_in_odom)


def static_query_result_checked_by_role() -> None:
    graph = _graph()
    tool_in_base = graph.pose(TOOL, TOOL, "Tool", BASE, BASE, "Base")
    p = PositionCoord("x", "X", BASE, "Tool", ODOM, [0.0, 0.0, 0.0])
    # E[geo-point]: PoseCoord.transform: the reference point of the argument must equal the point of the subject (expected ToolFrame, given BaseFrame)
    # E[geo-coord-frame]: PoseCoord.transform: the coordinate frame of the argument must equal the orientation frame of the subject (expected ToolFrame, given OdomFrame)
    tool_in_base.transform(p)
