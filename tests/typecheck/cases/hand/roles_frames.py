"""Roles in frames (third edition): ``Frame(BaseFrame(config["base"]))`` is typed with
the role, and ``of`` and graph queries by frames keep it, so what is built from frames
whose ids come from configuration is checked by role."""

from typing import NewType

import numpy as np
from typing_extensions import reveal_type

from geotypes import Frame, PoseCoord, RelationGraph, TwistCoord

BaseFrame = NewType("BaseFrame", str)
OdomFrame = NewType("OdomFrame", str)
ToolFrame = NewType("ToolFrame", str)

CONFIG: dict[str, str] = {"base": "base_link", "odom": "odom", "tool": "tool0"}
BASE = Frame(BaseFrame(CONFIG["base"]))
ODOM = Frame(OdomFrame(CONFIG["odom"]), "Odom")
TOOL = Frame(ToolFrame(CONFIG["tool"]), "Tool")

T = np.eye(4)
XI = [0.5, 0.0, 0.0, 0.0, 0.0, 0.1]


def correct_frames_keep_roles() -> None:
    # N: Revealed type is "geotypes.Frame[tests.typecheck.cases.hand.roles_frames.BaseFrame, tests.typecheck.cases.hand.roles_frames.BaseFrame]"
    reveal_type(BASE)
    base_in_odom = PoseCoord.of(BASE, ODOM, T)
    # N: Revealed type is "geotypes.PoseCoord[tests.typecheck.cases.hand.roles_frames.BaseFrame, tests.typecheck.cases.hand.roles_frames.BaseFrame, tests.typecheck.cases.hand.roles_frames.BaseFrame, tests.typecheck.cases.hand.roles_frames.OdomFrame, tests.typecheck.cases.hand.roles_frames.OdomFrame, Literal['Odom'], tests.typecheck.cases.hand.roles_frames.OdomFrame]"
    reveal_type(base_in_odom)
    body_twist = TwistCoord.of(BASE, ODOM, XI, coord=BASE)
    base_in_odom.integrate(body_twist, 0.1)
    PoseCoord.of(TOOL, BASE, T).compose(base_in_odom)


def correct_graph_queries_by_frames_keep_roles() -> None:
    graph = RelationGraph()
    graph.add(PoseCoord.of(TOOL, BASE, T))
    graph.add(PoseCoord.of(BASE, ODOM, T))
    # N: Revealed type is "geotypes.PoseCoord[tests.typecheck.cases.hand.roles_frames.ToolFrame, tests.typecheck.cases.hand.roles_frames.ToolFrame, Literal['Tool'], tests.typecheck.cases.hand.roles_frames.OdomFrame, tests.typecheck.cases.hand.roles_frames.OdomFrame, Literal['Odom'], tests.typecheck.cases.hand.roles_frames.OdomFrame]"
    reveal_type(graph.pose(TOOL, ODOM))


def static_twist_in_another_role() -> None:
    base_in_odom = PoseCoord.of(BASE, ODOM, T)
    # E[geo-coord-frame]: PoseCoord.integrate: the argument must be a body twist (point BaseFrame, coordinate frame BaseFrame), a mixed twist (point BaseFrame, coordinate frame OdomFrame) or a spatial twist (point OdomFrame, coordinate frame OdomFrame); given point BaseFrame, coordinate frame ToolFrame
    base_in_odom.integrate(TwistCoord.of(BASE, ODOM, XI, coord=TOOL), 0.1)


def static_compose_in_the_wrong_order() -> None:
    # E[geo-point]: PoseCoord.compose: the point of the argument must equal the reference point of the subject (expected BaseFrame, given OdomFrame)
    # E[geo-orientation-frame]: PoseCoord.compose: the orientation frame of the argument must equal the reference orientation frame of the subject (expected BaseFrame, given OdomFrame)
    # N: hint: these operands fit PoseCoord.compose with the inverse of the argument
    PoseCoord.of(TOOL, BASE, T).compose(PoseCoord.of(ODOM, BASE, T))
