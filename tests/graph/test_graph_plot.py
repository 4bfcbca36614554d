"""RelationGraph.plot and UrdfModel.plot draw what the graph derives (Agg backend)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from geotypes import Frame, PoseCoord, RelationGraph, TwistCoord, WrenchCoord  # noqa: E402
from geotypes.urdf import load  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SCALE = 0.1


def rot_z(angle: float) -> np.ndarray[Any, Any]:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_x(angle: float) -> np.ndarray[Any, Any]:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def transform(rotation: np.ndarray[Any, Any], translation: list[float]) -> np.ndarray[Any, Any]:
    t = np.eye(4)
    t[:3, :3], t[:3, 3] = rotation, translation
    return t


def cell() -> RelationGraph:
    g = RelationGraph()
    g.add(
        PoseCoord(
            "fl", "fl", "Flange", "b", "b", "Base", "b", transform(rot_z(0.7), [0.3, 0.1, 0.5])
        )
    )
    g.add(
        PoseCoord(
            "tcp", "tcp", "Tool", "fl", "fl", "Flange", "fl", transform(rot_x(2.0), [0.0, 0.0, 0.2])
        )
    )
    g.add(WrenchCoord("tcp", "Tool", "Env", "tcp", force=[1.0, -2.0, 3.0], torque=[0.0, 0.5, 0.0]))
    g.add(TwistCoord("fl", "Flange", "Base", "fl", linear=[0.2, 0.0, 0.0], angular=[0.0, 0.0, 1.0]))
    return g


def lines(ax: Any) -> dict[str, np.ndarray[Any, Any]]:
    """Each drawn line by its gid: its points (n, 3)."""
    return {line.get_gid(): np.array(line.get_data_3d()).T for line in ax.get_lines()}


def test_frames_are_drawn_at_their_poses_wrt_the_root() -> None:
    g = cell()
    ax = g.plot(Frame("b", "Base"), scale=SCALE)
    drawn = lines(ax)
    for name, body in (("b", "Base"), ("fl", "Flange"), ("tcp", "Tool")):
        t = np.eye(4) if name == "b" else np.asarray(g.pose(name, name, body, "b", "b", "Base"))
        assert np.allclose(drawn[f"origin {name}"][0], t[:3, 3])
        for axis, letter in enumerate("xyz"):
            start, end = drawn[f"frame {name} {letter}"]
            assert np.allclose(start, t[:3, 3])
            assert np.allclose(end, t[:3, 3] + SCALE * t[:3, axis])
    labels = {text.get_gid(): text.get_text().strip() for text in ax.texts}
    assert labels["label tcp"] == "tcp"
    plt.close("all")


def test_wrenches_and_twists_are_arrows_at_their_points_in_the_roots_axes() -> None:
    g = cell()
    ax = g.plot(Frame("b", "Base"), scale=SCALE)
    drawn = lines(ax)
    base_tcp = np.asarray(g.pose("tcp", "tcp", "Tool", "b", "b", "Base"))
    base_fl = np.asarray(g.pose("fl", "fl", "Flange", "b", "b", "Base"))
    expected = {  # independent: the stored vectors turned by the stored rotations
        "wrench tcp force": (base_tcp[:3, 3], base_tcp[:3, :3] @ [1.0, -2.0, 3.0]),
        "wrench tcp torque": (base_tcp[:3, 3], base_tcp[:3, :3] @ [0.0, 0.5, 0.0]),
        "twist fl linear": (base_fl[:3, 3], base_fl[:3, :3] @ [0.2, 0.0, 0.0]),
        "twist fl angular": (base_fl[:3, 3], base_fl[:3, :3] @ [0.0, 0.0, 1.0]),
    }
    for gid, (origin, vector) in expected.items():
        start, end = drawn[gid]
        assert np.allclose(start, origin), gid
        shown = end - start
        assert np.allclose(np.cross(shown, vector), 0.0, atol=1e-12), gid
        assert float(np.dot(shown, vector)) > 0.0, gid
    plt.close("all")


def test_a_frame_as_root_or_its_name_draw_the_same() -> None:
    g = RelationGraph()
    g.add(PoseCoord("a", "a", "a", "w", "w", "w", "w", transform(rot_z(0.3), [1.0, 2.0, 0.0])))
    by_name, by_frame = lines(g.plot("w", scale=SCALE)), lines(g.plot(Frame("w"), scale=SCALE))
    assert by_name.keys() == by_frame.keys()
    assert all(np.array_equal(by_name[k], by_frame[k]) for k in by_name)
    plt.close("all")


def test_it_draws_into_a_given_axes_and_refuses_a_2d_one() -> None:
    g = cell()
    figure = plt.figure()
    ax = figure.add_subplot(projection="3d")
    assert g.plot(Frame("b", "Base"), ax) is ax
    with pytest.raises(TypeError, match=r"ax must be a 3D Axes"):
        g.plot(Frame("b", "Base"), plt.figure().add_subplot())
    plt.close("all")


def test_urdf_model_plot_draws_every_link_at_its_forward_kinematics() -> None:
    robot = load(ROOT / "examples" / "panda.urdf")
    q = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]
    contact = WrenchCoord(
        "panda_hand_tcp",
        "panda_hand_tcp",
        "workpiece",
        "panda_hand_tcp",
        force=[0.0, 0.0, -5.0],
        torque=[0.0] * 3,
    )
    drawn = lines(robot.plot(q, relations=[contact], scale=SCALE))
    for link in robot.links:
        t = np.asarray(robot.pose(link, robot.root, q))
        assert np.allclose(drawn[f"origin {link}"][0], t[:3, 3]), link
        assert np.allclose(drawn[f"frame {link} z"][1], t[:3, 3] + SCALE * t[:3, 2]), link
    tcp = np.asarray(robot.pose("panda_hand_tcp", robot.root, q))
    start, end = drawn["wrench panda_hand_tcp force"]
    assert np.allclose(start, tcp[:3, 3])
    assert np.allclose(np.cross(end - start, tcp[:3, 2]), 0.0, atol=1e-12)
    assert float(np.dot(end - start, tcp[:3, 2])) < 0.0  # pushing back, against the tool's z
    plt.close("all")


def test_without_matplotlib_the_message_says_what_to_install() -> None:
    code = (
        "import sys; sys.modules['matplotlib'] = None\n"
        "from geotypes import PoseCoord, RelationGraph\n"
        "import numpy as np\n"
        "g = RelationGraph(); g.add(PoseCoord('a', 'a', 'A', 'b', 'b', 'B', 'b', np.eye(4)))\n"
        "try:\n    g.plot('b')\nexcept ImportError as error:\n    print(error)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120
    )
    assert done.stdout.strip() == (
        "RelationGraph.plot needs matplotlib: pip install 'geotypes-rigid[plot]'"
    )
