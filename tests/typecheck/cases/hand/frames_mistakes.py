"""Every mistake the long form catches is caught in the short form (frames), same message and code.

Each mistake is written twice, long form first; the expected diagnostics are identical.
Mistakes only frames can make (an argument that is not a Frame, coord= missing or given
where pinned) are at the end, each in the runtime's words.
"""

from typing import Literal as L

import numpy as np

import geotypes
from geotypes import Frame, PoseCoord, PositionCoord, RelationGraph, TwistCoord, WrenchCoord

T = np.eye(4)
TCP = Frame("tcp", "Tool")
BASE = Frame("b", "Base")
WORLD = Frame("w", "World")


def broken_compose_in_the_wrong_order() -> None:
    tool = PoseCoord("tcp", "tcp", "Tool", "b", "b", "Base", "b", T)
    base = PoseCoord("b", "b", "Base", "w", "w", "World", "w", T)
    # E[geo-point]: PoseCoord.compose: the point of the argument must equal the reference point of the subject (expected "w", given "tcp")
    # E[geo-orientation-frame]: PoseCoord.compose: the orientation frame of the argument must equal the reference orientation frame of the subject (expected "w", given "tcp")
    # E[geo-body]: PoseCoord.compose: the body of the argument must equal the reference body of the subject (expected "World", given "Tool")
    # N: hint: these operands fit PoseCoord.compose with the subject and the argument swapped
    base.compose(tool)


def broken_compose_in_the_wrong_order_by_frames() -> None:
    tool_f = PoseCoord.of(TCP, BASE, T)
    base_f = PoseCoord.of(BASE, WORLD, T)
    # E[geo-point]: PoseCoord.compose: the point of the argument must equal the reference point of the subject (expected "w", given "tcp")
    # E[geo-orientation-frame]: PoseCoord.compose: the orientation frame of the argument must equal the reference orientation frame of the subject (expected "w", given "tcp")
    # E[geo-body]: PoseCoord.compose: the body of the argument must equal the reference body of the subject (expected "World", given "Tool")
    # N: hint: these operands fit PoseCoord.compose with the subject and the argument swapped
    base_f.compose(tool_f)


def broken_power_in_two_coordinate_frames() -> None:
    twist = TwistCoord("tcp", "Tool", "Base", "tcp", np.zeros(6))
    wrench = WrenchCoord("tcp", "Tool", "Base", "b", np.zeros(6))
    # E[geo-coord-frame]: TwistCoord.power: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "tcp", given "b")
    twist.power(wrench)


def broken_power_in_two_coordinate_frames_by_frames() -> None:
    twist_f = TwistCoord.of(TCP, BASE, np.zeros(6), coord=TCP)
    wrench_f = WrenchCoord.of(TCP, BASE, np.zeros(6), coord=BASE)
    # E[geo-coord-frame]: TwistCoord.power: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "tcp", given "b")
    twist_f.power(wrench_f)


def broken_sum_of_two_twists_in_two_frames() -> None:
    a = TwistCoord("tcp", "Tool", "Base", "tcp", np.zeros(6))
    b = TwistCoord("tcp", "Tool", "Base", "w", np.zeros(6))
    # E[geo-coord-frame]: TwistCoord.__add__: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "tcp", given "w")
    a + b


def broken_sum_of_two_twists_in_two_frames_by_frames() -> None:
    a_f = TwistCoord.of(TCP, BASE, np.zeros(6), coord=TCP)
    b_f = TwistCoord.of(TCP, BASE, np.zeros(6), coord=WORLD)
    # E[geo-coord-frame]: TwistCoord.__add__: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "tcp", given "w")
    a_f + b_f


def broken_integrate_a_twist_in_no_form() -> None:
    pose = PoseCoord("tcp", "tcp", "Tool", "b", "b", "Base", "b", T)
    twist = TwistCoord("tcp", "Tool", "Base", "w", np.zeros(6))
    # E[geo-coord-frame]: PoseCoord.integrate: the argument must be a body twist (point "tcp", coordinate frame "tcp"), a mixed twist (point "tcp", coordinate frame "b") or a spatial twist (point "b", coordinate frame "b"); given point "tcp", coordinate frame "w"
    pose.integrate(twist, 0.1)


def broken_integrate_a_twist_in_no_form_by_frames() -> None:
    pose_f = PoseCoord.of(TCP, BASE, T)
    twist_f = TwistCoord.of(TCP, BASE, np.zeros(6), coord=WORLD)
    # E[geo-coord-frame]: PoseCoord.integrate: the argument must be a body twist (point "tcp", coordinate frame "tcp"), a mixed twist (point "tcp", coordinate frame "b") or a spatial twist (point "b", coordinate frame "b"); given point "tcp", coordinate frame "w"
    pose_f.integrate(twist_f, 0.1)


def broken_change_point_of_another_body() -> None:
    twist = TwistCoord("tcp", "Tool", "Base", "b", np.zeros(6))
    lever = PositionCoord("w", "World", "tcp", "Tool", "b", np.zeros(3))
    # E[geo-body]: TwistCoord.change_point: the body of the argument must equal the body of the subject (expected "Tool", given "World")
    twist.change_point(lever)


def broken_change_point_of_another_body_by_frames() -> None:
    twist_f = TwistCoord.of(TCP, BASE, np.zeros(6), coord=BASE)
    lever_f = PositionCoord.of(WORLD, TCP, np.zeros(3), coord=BASE)
    # E[geo-body]: TwistCoord.change_point: the body of the argument must equal the body of the subject (expected "Tool", given "World")
    twist_f.change_point(lever_f)


def publish(
    pose: PoseCoord[L["tcp"], L["tcp"], L["Tool"], L["b"], L["b"], L["Base"], L["b"]],
) -> None:
    print(pose)


def static_user_function_with_other_names() -> None:
    # E[geo-body]: publish: the body of argument 'pose' must equal the body of parameter 'pose' (expected "Tool", given "World")
    publish(PoseCoord("tcp", "tcp", "World", "b", "b", "Base", "b", T))
    # E[geo-body]: publish: the body of argument 'pose' must equal the body of parameter 'pose' (expected "Tool", given "World")
    publish(PoseCoord.of(Frame("tcp", "World"), BASE, T))


def static_graph_results(graph: RelationGraph) -> None:
    tool = graph.pose("tcp", "tcp", "Tool", "b", "b", "Base")
    # E[geo-point]: PoseCoord.compose: the point of the argument must equal the reference point of the subject (expected "b", given "tcp")
    # E[geo-orientation-frame]: PoseCoord.compose: the orientation frame of the argument must equal the reference orientation frame of the subject (expected "b", given "tcp")
    # E[geo-body]: PoseCoord.compose: the body of the argument must equal the reference body of the subject (expected "Base", given "Tool")
    # N: hint: these operands fit PoseCoord.compose with the inverse of the argument
    # N: hint: these operands fit PoseCoord.compose with the inverse of the subject
    tool.compose(tool)
    tool_f = graph.pose(TCP, BASE)
    # E[geo-point]: PoseCoord.compose: the point of the argument must equal the reference point of the subject (expected "b", given "tcp")
    # E[geo-orientation-frame]: PoseCoord.compose: the orientation frame of the argument must equal the reference orientation frame of the subject (expected "b", given "tcp")
    # E[geo-body]: PoseCoord.compose: the body of the argument must equal the reference body of the subject (expected "Base", given "Tool")
    # N: hint: these operands fit PoseCoord.compose with the inverse of the argument
    # N: hint: these operands fit PoseCoord.compose with the inverse of the subject
    tool_f.compose(tool_f)
    twist = graph.twist("tcp", "Tool", "Base", "tcp")
    wrench = graph.wrench("tcp", "Tool", "Base", "b")
    # E[geo-coord-frame]: TwistCoord.power: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "tcp", given "b")
    twist.power(wrench)
    # E[geo-coord-frame]: TwistCoord.power: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "tcp", given "b")
    graph.twist(TCP, BASE, coord=TCP).power(graph.wrench(TCP, BASE, coord=BASE))


def static_names_that_are_not_names(number: int) -> None:
    # E[geo-name]: PoseCoord: the point must be a non-empty name, given ""
    # E[geo-name]: PoseCoord: the orientation frame must be a non-empty name, given ""
    PoseCoord("", "", "Tool", "b", "b", "Base", "b", T)
    # E[geo-name]: Frame: the name must be a non-empty name, given ""
    Frame("", "Tool")
    # E[geo-name]: Frame: the body must be a non-empty name, given ""
    Frame("tcp", "")
    # E[geo-name]: Frame: the name must be a non-empty name, given int
    Frame(number)


def broken_ref_not_a_frame() -> None:
    # E[geo-kind]: PoseCoord.of: the argument 'ref' must be a Frame, given str
    PoseCoord.of(TCP, "b", T)


def broken_frame_not_a_frame() -> None:
    # E[geo-kind]: TwistCoord.of: the argument 'frame' must be a Frame, given str
    TwistCoord.of("tcp", BASE, np.zeros(6), coord=TCP)


def broken_coord_not_a_frame() -> None:
    # E[geo-kind]: TwistCoord.of: the argument 'coord' must be a Frame, given str
    TwistCoord.of(TCP, BASE, np.zeros(6), coord="tcp")


def broken_twist_without_coord() -> None:
    # E[geo-coord-frame]: TwistCoord.of: coord= is required: the coordinate frame of a TwistCoord is not implied by its frames (give coord=, the Frame whose orientation frame expresses the numbers)
    TwistCoord.of(TCP, BASE, np.zeros(6))


def broken_wrench_without_coord() -> None:
    # E[geo-coord-frame]: WrenchCoord.of: coord= is required: the coordinate frame of a WrenchCoord is not implied by its frames (give coord=, the Frame whose orientation frame expresses the numbers)
    WrenchCoord.of(TCP, BASE, force=[0, 0, 1], torque=[0, 0, 0])


def broken_pose_with_coord() -> None:
    # E[geo-coord-frame]: PoseCoord.of: no coord=: the coordinate frame of a PoseCoord is pinned to its reference orientation frame, the frame 'ref'
    PoseCoord.of(TCP, BASE, T, coord=TCP)


def broken_orientation_with_coord() -> None:
    # E[geo-coord-frame]: OrientationCoord.of: no coord=: the coordinate frame of an OrientationCoord is pinned to its reference orientation frame, the frame 'ref'
    geotypes.OrientationCoord.of(TCP, BASE, np.eye(3), coord=TCP)


def broken_semantic_with_coord() -> None:
    # E[geo-coord-frame]: Pose.of: no coord=: a Pose has no coordinate frame
    geotypes.Pose.of(TCP, BASE, coord=TCP)


def broken_graph_twist_without_coord() -> None:
    # E[geo-coord-frame]: RelationGraph.twist: coord= is required: the coordinate frame of a TwistCoord is not implied by its frames (give coord=, the Frame whose orientation frame expresses the numbers)
    RelationGraph().twist(TCP, BASE)


def broken_graph_pose_with_coord() -> None:
    # E[geo-coord-frame]: RelationGraph.pose: no coord=: the coordinate frame of a PoseCoord is pinned to its reference orientation frame, the frame 'ref'
    RelationGraph().pose(TCP, BASE, coord=BASE)


def broken_graph_ref_not_a_frame() -> None:
    # E[geo-kind]: RelationGraph.wrench: the argument 'ref' must be a Frame, given str
    RelationGraph().wrench(TCP, "env", coord=TCP)


def static_graph_names_too_few(graph: RelationGraph) -> None:  # a TypeError at run time
    # E[call-arg]: RelationGraph.pose: 6 names expected (point, orientation_frame, body, ref_point, ref_orientation_frame, ref_body), given 2
    graph.pose("tcp", "b")
