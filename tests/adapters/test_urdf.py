"""URDF: forward kinematics against pytransform3d, twists against finite differences,
the URDF conventions (rpy about fixed axes, axes normalised, mimic joints), bad input.

pytransform3d's ``UrdfTransformManager`` is an independent reading of the same
files; it clips joint values to their limits and ignores mimic joints, so the
configurations are drawn within the limits and mimic joints are set by hand.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import pytransform3d.urdf as urdf_module  # the test extra has pytransform3d
from scipy.spatial.transform import Rotation

from geotypes import PoseCoord, SemanticError, TwistCoord
from geotypes.urdf import UrdfError, UrdfModel, load

DATA = Path(__file__).resolve().parent / "data"
ROBOTS = ["panda", "quadruped", "small_arm"]


def within_limits(model: UrdfModel, rng: np.random.Generator, n: int | None = None) -> np.ndarray:
    """Random joint values inside each joint's limits (continuous joints: +-2 pi)."""
    columns = []
    for name in model.joint_names:
        limit = model.joints[name].limit
        lower, upper = -2 * math.pi, 2 * math.pi
        if model.joints[name].type != "continuous" and limit is not None:
            lower = limit.lower if limit.lower is not None else lower
            upper = limit.upper if limit.upper is not None else upper
        columns.append(rng.uniform(lower, upper, size=n))
    return np.stack(columns, axis=-1)


def reference(model: UrdfModel, path: Path, q: np.ndarray) -> dict[str, np.ndarray]:
    """Every link w.r.t. the root, by pytransform3d (mimic joints set by hand)."""
    tm = urdf_module.UrdfTransformManager()
    tm.load_urdf(path.read_text())
    values = dict(zip(model.joint_names, q.tolist(), strict=True))
    for name, value in values.items():
        tm.set_joint(name, value)
    for joint in model.joints.values():
        if joint.mimic is not None:
            master = values[joint.mimic.joint]
            tm.set_joint(joint.name, joint.mimic.multiplier * master + joint.mimic.offset)
    return {link: tm.get_transform(link, model.root) for link in model.links}


@pytest.mark.parametrize("robot", ROBOTS)
def test_forward_kinematics_equals_pytransform3d(robot: str) -> None:
    path = DATA / f"{robot}.urdf"
    model = load(path)
    rng = np.random.default_rng(len(robot))
    worst = 0.0
    for _ in range(20):
        q = within_limits(model, rng)
        expected = reference(model, path, q)
        for link in model.links:
            pose = model.pose(link, model.root, q)
            assert pose.names == (link, link, link, model.root, model.root, model.root, model.root)
            worst = max(worst, float(np.abs(np.asarray(pose) - expected[link]).max()))
        # between two links that are not the root either
        a, b = list(model.links)[-1], list(model.links)[len(model.links) // 2]
        relative = np.linalg.inv(expected[b]) @ expected[a]
        assert np.allclose(np.asarray(model.pose(a, b, q)), relative, atol=1e-12)
    assert worst < 1e-12


@pytest.mark.parametrize("robot", ROBOTS)
def test_forward_kinematics_batched_equals_each(robot: str) -> None:
    path = DATA / f"{robot}.urdf"
    model = load(path)
    q = within_limits(model, np.random.default_rng(7), n=16)
    leaf = list(model.links)[-1]
    batch = model.pose(leaf, model.root, q)
    assert batch.batch_shape == (16,)
    for i in range(16):
        expected = reference(model, path, q[i])[leaf]
        assert np.allclose(np.asarray(batch[i]), expected, atol=1e-12)


@pytest.mark.parametrize("robot", ROBOTS)
def test_joint_poses_are_one_per_joint_child_wrt_parent(robot: str) -> None:
    path = DATA / f"{robot}.urdf"
    model = load(path)
    q = within_limits(model, np.random.default_rng(3))
    expected = reference(model, path, q)
    poses = model.joint_poses(q)
    assert list(poses) == list(model.joints)
    for name, pose in poses.items():
        joint = model.joints[name]
        c, p = joint.child, joint.parent
        assert pose.names == (c, c, c, p, p, p, p)
        assert np.allclose(np.asarray(pose), np.linalg.inv(expected[p]) @ expected[c], atol=1e-12)


def body_twist_by_finite_differences(
    model: UrdfModel, link: str, ref: str, q: np.ndarray, dq: np.ndarray, h: float = 1e-6
) -> np.ndarray:
    """[v; w] of ``link`` w.r.t. ``ref`` at link's origin in link's frame, from FK alone."""
    t_plus = np.asarray(model.pose(link, ref, q + h * dq))
    t_minus = np.asarray(model.pose(link, ref, q - h * dq))
    t = np.asarray(model.pose(link, ref, q))
    derivative = (t_plus - t_minus) / (2 * h)
    r = t[:3, :3]
    omega = r.T @ derivative[:3, :3]  # [w]x in the link's frame
    w = np.array([omega[2, 1], omega[0, 2], omega[1, 0]])
    v = r.T @ derivative[:3, 3]
    return np.concatenate((v, w))


@pytest.mark.parametrize("robot", ROBOTS)
def test_twist_from_joint_velocities_equals_finite_differences(robot: str) -> None:
    model = load(DATA / f"{robot}.urdf")
    rng = np.random.default_rng(11)
    links = list(model.links)
    worst = 0.0
    for _ in range(10):
        q = within_limits(model, rng)
        dq = rng.normal(size=len(model.joint_names))
        link, ref = links[rng.integers(len(links))], links[rng.integers(len(links))]
        twist = model.twist(link, ref, q, dq)
        assert twist.names == (link, link, ref, link)
        expected = body_twist_by_finite_differences(model, link, ref, q, dq)
        worst = max(worst, float(np.abs(np.asarray(twist) - expected).max()))
    assert worst < 1e-7


def test_twist_batched_equals_each() -> None:
    model = load(DATA / "panda.urdf")
    rng = np.random.default_rng(5)
    q = within_limits(model, rng, n=8)
    dq = rng.normal(size=q.shape)
    batch = model.twist("panda_hand_tcp", "panda_link0", q, dq)
    assert batch.batch_shape == (8,)
    for i in range(8):
        single = model.twist("panda_hand_tcp", "panda_link0", q[i], dq[i])
        assert np.allclose(np.asarray(batch[i]), np.asarray(single), atol=1e-14)


def test_joint_twists_child_wrt_parent_at_child_in_child() -> None:
    model = load(DATA / "small_arm.urdf")
    q = within_limits(model, np.random.default_rng(2))
    dq = np.arange(1.0, 6.0)
    twists = model.joint_twists(q, dq)
    assert set(twists) == set(model.joint_names)  # fixed joints have none
    for name, twist in twists.items():
        joint = model.joints[name]
        assert twist.names == (joint.child, joint.child, joint.parent, joint.child)
        assert np.allclose(
            np.asarray(twist),
            body_twist_by_finite_differences(model, joint.child, joint.parent, q, dq),
            atol=1e-7,
        )


# ------------------------------------------------------------ conventions


def robot_xml(joints: str, links: tuple[str, ...] = ("a", "b", "c")) -> str:
    body = "".join(f'<link name="{link}"/>' for link in links)
    return f'<robot name="test">{body}{joints}</robot>'


def test_rpy_is_fixed_axis_roll_pitch_yaw() -> None:
    rpy = (0.3, -0.7, 1.1)
    xml = robot_xml(
        '<joint name="j" type="fixed"><parent link="a"/><child link="b"/>'
        f'<origin xyz="1 2 3" rpy="{rpy[0]} {rpy[1]} {rpy[2]}"/></joint>',
        ("a", "b"),
    )
    pose = np.asarray(load(xml).pose("b", "a", []))
    fixed_axes = Rotation.from_euler("xyz", rpy).as_matrix()  # scipy lower case: extrinsic
    assert np.allclose(pose[:3, :3], fixed_axes, atol=1e-15)
    assert not np.allclose(pose[:3, :3], Rotation.from_euler("XYZ", rpy).as_matrix())
    assert np.allclose(pose[:3, 3], [1, 2, 3])


def test_axis_is_normalised_and_zero_axis_refused() -> None:
    xml = robot_xml(
        '<joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
        '<axis xyz="0 0 5"/></joint>',
        ("a", "b"),
    )
    model = load(xml)
    assert model.joints["j"].axis == (0.0, 0.0, 1.0)
    pose = np.asarray(model.pose("b", "a", [0.5]))
    assert np.allclose(pose[:3, :3], Rotation.from_rotvec([0, 0, 0.5]).as_matrix())
    with pytest.raises(UrdfError, match=r"joint 'j': the axis \(0.0, 0.0, 0.0\) is zero"):
        load(xml.replace("0 0 5", "0 0 0"))


def test_mimic_multiplier_and_offset() -> None:
    xml = robot_xml(
        '<joint name="m" type="prismatic"><parent link="a"/><child link="b"/>'
        '<axis xyz="1 0 0"/></joint>'
        '<joint name="s" type="revolute"><parent link="b"/><child link="c"/>'
        '<axis xyz="0 0 1"/><mimic joint="m" multiplier="-0.5" offset="0.25"/></joint>'
    )
    model = load(xml)
    assert model.joint_names == ("m",)
    values = model.joint_values([0.8])
    assert values["s"] == pytest.approx(-0.5 * 0.8 + 0.25)
    pose = np.asarray(model.pose("c", "a", [0.8]))
    assert np.allclose(pose[:3, 3], [0.8, 0, 0])
    assert np.allclose(pose[:3, :3], Rotation.from_rotvec([0, 0, -0.15]).as_matrix())
    twist = np.asarray(model.twist("c", "b", [0.8], [2.0]))
    assert np.allclose(twist, [0, 0, 0, 0, 0, -1.0])


def test_panda_mimic_finger_moves_with_the_first() -> None:
    model = load(DATA / "panda.urdf")
    q = np.zeros(8)
    q[3] = -1.0
    q[7] = 0.03
    left = np.asarray(model.pose("panda_leftfinger", "panda_hand", q))
    right = np.asarray(model.pose("panda_rightfinger", "panda_hand", q))
    assert np.allclose(left[:3, 3], [0, 0.03, 0.0584])
    assert np.allclose(right[:3, 3], [0, -0.03, 0.0584])


def test_values_are_never_clipped_and_limits_refused_on_request() -> None:
    model = load(DATA / "panda.urdf")
    q = np.zeros(8)
    q[0] = 3.5  # beyond panda_joint1's 2.8973
    q[3] = -1.0
    pose = np.asarray(model.pose("panda_link1", "panda_link0", q))
    assert np.allclose(pose[:3, :3], Rotation.from_rotvec([0, 0, 3.5]).as_matrix())
    with pytest.raises(
        UrdfError, match=r"joint 'panda_joint1': q = 3.5 is outside its limits \[-2.8973, 2.8973\]"
    ):
        model.pose("panda_link1", "panda_link0", q, within_limits=True)
    batch = np.zeros((4, 8))
    batch[:, 3] = -1.0
    batch[2, 7] = 0.05
    with pytest.raises(
        UrdfError,
        match=r"'panda_finger_joint1': q = 0.05 at batch index 2 is outside .*\[0, 0.04\]",
    ):
        model.joint_poses(batch, within_limits=True)
    xml = robot_xml(
        '<joint name="m" type="prismatic"><parent link="a"/><child link="b"/>'
        '<limit lower="0" upper="1"/></joint>'
        '<joint name="s" type="prismatic"><parent link="b"/><child link="c"/>'
        '<limit lower="0" upper="1"/><mimic joint="m" multiplier="2"/></joint>'
    )
    load(xml).joint_poses([0.5], within_limits=True)
    with pytest.raises(UrdfError, match=r"joint 's' \(it mimics 'm'\): q = 1.2 is outside"):
        load(xml).joint_poses([0.6], within_limits=True)


def test_q_by_name_equals_q_in_order() -> None:
    model = load(DATA / "small_arm.urdf")
    q = within_limits(model, np.random.default_rng(1))
    by_name = dict(zip(model.joint_names, q.tolist(), strict=True))
    assert np.array_equal(
        np.asarray(model.pose("tool", "base_link", by_name)),
        np.asarray(model.pose("tool", "base_link", q)),
    )


def test_free_joints_take_their_motion_as_a_pose() -> None:
    model = load(DATA / "mobile.urdf")
    assert model.joint_names == ("mast_lift",)
    drive = PoseCoord.from_rpy_translation(
        "f", "f", "F", "o", "o", "O", "o", [0, 0, 0.4], [1.0, -2.0, 0.0]
    )
    grasp = np.eye(4)
    grasp[:3, :3] = Rotation.from_rotvec([0.2, -0.1, 0.3]).as_matrix()
    grasp[:3, 3] = [0.01, 0.02, 0.03]
    free = {"drive": drive, "grasp": grasp}
    got = np.asarray(model.pose("payload", "odom", [0.2], free=free))
    lift = np.eye(4)
    lift[:3, :3] = Rotation.from_rotvec([0, 0, 0.2]).as_matrix()
    lift[:3, 3] = [0.1, 0, 0.3 + 0.2]
    up = np.eye(4)
    up[2, 3] = 0.12
    mast_origin = np.eye(4)
    mast_origin[2, 3] = 0.8
    expected = np.asarray(drive) @ up @ lift @ mast_origin @ grasp
    assert np.allclose(got, expected, atol=1e-14)
    with pytest.raises(UrdfError, match=r"joint 'drive' is planar: give its motion"):
        model.pose("payload", "odom", [0.2], free={"grasp": grasp})
    tilted = np.eye(4)
    tilted[:3, :3] = Rotation.from_rotvec([0.1, 0, 0]).as_matrix()
    with pytest.raises(UrdfError, match=r"free\['drive'\]: a planar joint moves in the plane"):
        model.pose("payload", "odom", [0.2], free={"drive": tilted, "grasp": grasp})
    with pytest.raises(UrdfError, match=r"twist: joint 'drive' is planar"):
        model.twist("payload", "odom", [0.2], [1.0], free=free)


# -------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    ("joints", "message"),
    [
        (
            '<joint name="j" type="revolute"><parent link="x"/><child link="b"/></joint>',
            r"joint 'j': parent link 'x' is not a link of the robot",
        ),
        (
            '<joint name="j" type="fixed"><child link="b"/></joint>',
            r"joint 'j': <parent link=...> is missing",
        ),
        (
            '<joint name="j" type="hinge"><parent link="a"/><child link="b"/></joint>',
            r"joint 'j': unknown joint type 'hinge'; URDF joint types are revolute, continuous",
        ),
        (
            '<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>'
            '<joint name="k" type="fixed"><parent link="b"/><child link="c"/></joint>'
            '<joint name="l" type="fixed"><parent link="c"/><child link="b"/></joint>',
            r"joint 'l': link 'b' already has a parent, through joint 'j'",
        ),
        (
            '<joint name="k" type="fixed"><parent link="b"/><child link="c"/></joint>'
            '<joint name="l" type="fixed"><parent link="c"/><child link="b"/></joint>',
            r"the joints form a cycle: b -> c -> b|the joints form a cycle: c -> b -> c",
        ),
        (
            '<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>',
            r"the robot has 2 root links \('a', 'c'\)",
        ),
        (
            '<joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
            '<mimic joint="jj"/></joint>'
            '<joint name="k" type="fixed"><parent link="b"/><child link="c"/></joint>',
            r"joint 'j': it mimics 'jj', which is not a joint of the robot \(did you mean 'j'\?\)",
        ),
        (
            '<joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
            '<origin xyz="1 2"/></joint>'
            '<joint name="k" type="fixed"><parent link="b"/><child link="c"/></joint>',
            r"joint 'j': origin xyz='1 2' must be 3 finite numbers",
        ),
    ],
)
def test_bad_urdf_is_a_clear_error(joints: str, message: str) -> None:
    with pytest.raises(UrdfError, match=message):
        load(robot_xml(joints))


def test_bad_joint_values_are_clear_errors() -> None:
    model = load(DATA / "panda.urdf")
    with pytest.raises(UrdfError, match=r"q has shape \(7,\); the robot has 8 movable joints"):
        model.pose("panda_hand", "panda_link0", np.zeros(7))
    by_name = dict.fromkeys(model.joint_names, 0.0)
    by_name["panda_joint9"] = 0.0
    with pytest.raises(UrdfError, match=r"'panda_joint9' is not a joint of robot 'panda'"):
        model.pose("panda_hand", "panda_link0", by_name)
    del by_name["panda_joint9"]
    by_name["panda_finger_joint2"] = 0.0
    with pytest.raises(
        UrdfError, match=r"joint 'panda_finger_joint2' mimics 'panda_finger_joint1'"
    ):
        model.pose("panda_hand", "panda_link0", by_name)
    del by_name["panda_finger_joint2"]
    del by_name["panda_joint3"]
    with pytest.raises(UrdfError, match=r"q has no value for joint 'panda_joint3'"):
        model.pose("panda_hand", "panda_link0", by_name)
    with pytest.raises(
        UrdfError,
        match=r'UrdfModel.pose: "panda_han" is not a link of the robot \(did you mean "panda_hand"',
    ):
        model.pose("panda_han", "panda_link0", np.zeros(8))
    with pytest.raises(UrdfError, match=r"q: joint 'panda_joint2' is not finite"):
        model.pose("panda_hand", "panda_link0", [0, math.nan, 0, 0, 0, 0, 0, 0])


def test_prefix_names_every_link() -> None:
    model = load(DATA / "small_arm.urdf", prefix="left_")
    q = np.zeros(5)
    pose = model.pose("left_tool", "left_base_link", q)
    assert pose.names[0] == "left_tool"
    assert all(p.names[0].startswith("left_") for p in model.joint_poses(q).values())
    # the links carry the prefix: the one meant is suggested
    meant = r'"tool" is not a link of the robot \(did you mean "left_tool"'
    with pytest.raises(UrdfError, match=meant):
        model.pose("tool", "left_base_link", q)


def test_relations_from_urdf_combine_with_checked_operations() -> None:
    model = load(DATA / "panda.urdf")
    q = within_limits(model, np.random.default_rng(4))
    poses = model.joint_poses(q)
    chained = poses["panda_joint2"].compose(poses["panda_joint1"])
    assert np.allclose(
        np.asarray(chained), np.asarray(model.pose("panda_link2", "panda_link0", q)), atol=1e-14
    )
    with pytest.raises(SemanticError) as caught:
        poses["panda_joint1"].compose(poses["panda_joint2"])
    assert caught.value.code.startswith("geo-")
    tcp = model.twist("panda_hand_tcp", "panda_link0", q, np.ones(8))
    assert isinstance(tcp, TwistCoord)
