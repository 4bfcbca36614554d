"""Typed robots at run time: links by name or by frame give the same relations, the
names module's frames are the links' frames, and an unknown link raises the plugin's
text (a ``SemanticError`` with code geo-name, and a ``UrdfError``)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from geotypes import Frame, RelationGraph, SemanticError
from geotypes.urdf import RobotGraph, UrdfError, load, names_module

DATA = Path(__file__).resolve().parent / "data"
Q = [0.1, -0.7, 0.2, -2.3, 0.1, 1.5, 0.8, 0.02]
DQ = [0.2, -0.1, 0.3, 0.3, -0.2, -0.2, 0.5, 0.0]


def test_frames_and_names_give_the_same_relations() -> None:
    robot = load(DATA / "panda.urdf")
    by_name = robot.pose("panda_hand_tcp", "panda_link0", Q)
    for link, ref in [
        (Frame("panda_hand_tcp"), Frame("panda_link0")),
        ("panda_hand_tcp", Frame("panda_link0")),
        (Frame("panda_hand_tcp"), "panda_link0"),
    ]:
        pose = robot.pose(link, ref, Q)
        assert pose.names == by_name.names
        assert np.array_equal(np.asarray(pose), np.asarray(by_name))
    twist = robot.twist(Frame("panda_hand_tcp"), Frame("panda_link3"), Q, DQ)
    long = robot.twist("panda_hand_tcp", "panda_link3", Q, DQ)
    assert twist.names == long.names
    assert np.array_equal(np.asarray(twist), np.asarray(long))


def test_robot_graph_is_a_relation_graph_whose_queries_equal_forward_kinematics() -> None:
    robot = load(DATA / "panda.urdf")
    graph = robot.graph(Q, DQ)
    assert isinstance(graph, RobotGraph)
    assert isinstance(graph, RelationGraph)
    tcp, base = "panda_hand_tcp", "panda_link0"
    derived = graph.pose(tcp, tcp, tcp, base, base, base)
    assert np.allclose(np.asarray(derived), np.asarray(robot.pose(Frame(tcp), Frame(base), Q)))
    twist = graph.twist(tcp, tcp, base, tcp)
    assert np.allclose(np.asarray(twist), np.asarray(robot.twist(Frame(tcp), Frame(base), Q, DQ)))
    plain = RelationGraph()
    assert robot.graph(Q, into=plain) is plain


def test_unknown_link_raises_the_plugins_text() -> None:
    robot = load(DATA / "panda.urdf")
    with pytest.raises(SemanticError) as caught:
        robot.pose(Frame("panda_hand_tcp"), "panda_link_0", Q)
    error = caught.value
    assert isinstance(error, UrdfError)
    assert error.code == "geo-name"
    assert error.operation == "UrdfModel.pose"
    assert str(error).startswith(
        'UrdfModel.pose: "panda_link_0" is not a link of the robot (did you mean "panda_link0"'
    )
    with pytest.raises(UrdfError, match=r"a link's frame is fixed to the link's body"):
        robot.twist(Frame("panda_hand_tcp", "panda_hand"), "panda_link0", Q, DQ)


def test_names_module_has_one_frame_per_link(tmp_path: Path) -> None:
    robot = load(DATA / "panda.urdf", prefix="left_")
    path = tmp_path / "left_names.py"
    path.write_text(names_module(robot), encoding="utf-8")
    spec = importlib.util.spec_from_file_location("left_names", path)
    assert spec is not None
    assert spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    for link in robot.links:
        constant = getattr(module, f"LEFT_{link.upper()}_FRAME")
        # the frame of the link as the relations name it: point, axes and body prefix + link
        assert constant == Frame("left_" + link)
        assert robot.pose(constant, module.LEFT_PANDA_LINK0_FRAME, Q).names[0] == "left_" + link
