"""ROS messages and bags: round trips, REP 105 on a robot driving a circle, bags by rosbags.

The message classes are rosbags' (``Stores.ROS2_HUMBLE``): the same fields as
rclpy's, so the duck-typed adapter reads both. Bags are written by rosbags'
own writer (ROS 2, mcap and sqlite3 storage) into a temporary directory.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from rosbags.rosbag2 import StoragePlugin, Writer  # the test extra has rosbags
from rosbags.typesys import Stores, get_typestore
from scipy.spatial.transform import Rotation

from geotypes import PoseCoord, TwistCoord, WrenchCoord
from geotypes.ros import (
    RosError,
    from_odometry,
    from_pose_stamped,
    from_transform_stamped,
    from_twist_stamped,
    from_wrench_stamped,
    read_odometry,
    read_tf,
    read_wrenches,
    stamp_of,
    to_odometry,
    to_pose_stamped,
    to_transform_stamped,
    to_twist_stamped,
    to_wrench_stamped,
)

STORE = get_typestore(Stores.ROS2_HUMBLE)
T = STORE.types
TransformStamped = T["geometry_msgs/msg/TransformStamped"]
PoseStamped = T["geometry_msgs/msg/PoseStamped"]
Odometry = T["nav_msgs/msg/Odometry"]
TwistStamped = T["geometry_msgs/msg/TwistStamped"]
WrenchStamped = T["geometry_msgs/msg/WrenchStamped"]
TFMessage = T["tf2_msgs/msg/TFMessage"]
Header = T["std_msgs/msg/Header"]
Time = T["builtin_interfaces/msg/Time"]
Vector3 = T["geometry_msgs/msg/Vector3"]
Quaternion = T["geometry_msgs/msg/Quaternion"]


def header(frame: str, stamp: int) -> Any:
    return Header(stamp=Time(sec=stamp // 10**9, nanosec=stamp % 10**9), frame_id=frame)


def quaternion(rng: np.random.Generator) -> np.ndarray:
    return Rotation.random(rng=rng).as_quat(canonical=True)  # xyzw, w >= 0


def transform_message(parent: str, child: str, stamp: int, q: np.ndarray, p: np.ndarray) -> Any:
    return TransformStamped(
        header=header(parent, stamp),
        child_frame_id=child,
        transform=T["geometry_msgs/msg/Transform"](
            translation=Vector3(x=p[0], y=p[1], z=p[2]),
            rotation=Quaternion(x=q[0], y=q[1], z=q[2], w=q[3]),
        ),
    )


def xyz(v: Any) -> list[float]:
    return [v.x, v.y, v.z]


def xyzw(q: Any) -> list[float]:
    return [q.x, q.y, q.z, q.w]


# ------------------------------------------------------------- round trips


def test_transform_stamped_round_trip() -> None:
    rng = np.random.default_rng(0)
    for _ in range(50):
        q, p = quaternion(rng), rng.normal(size=3)
        stamp = int(rng.integers(0, 2**62))
        msg = transform_message("map", "base_link", stamp, q, p)
        pose = from_transform_stamped(msg)
        assert pose.names == ("base_link",) * 3 + ("map",) * 4
        back = to_transform_stamped(pose, TransformStamped, stamp=stamp_of(msg))
        assert back.header.frame_id == "map"
        assert back.child_frame_id == "base_link"
        assert stamp_of(back) == stamp
        assert xyz(back.transform.translation) == p.tolist()  # exact
        np.testing.assert_allclose(xyzw(back.transform.rotation), q, rtol=0, atol=1e-15)
        again = from_transform_stamped(back)
        assert again.names == pose.names
        np.testing.assert_allclose(np.asarray(again), np.asarray(pose), rtol=0, atol=1e-15)
        # the quaternion is read scalar last (x, y, z, w), as scipy's as_quat
        np.testing.assert_allclose(
            np.asarray(pose)[:3, :3], Rotation.from_quat(q).as_matrix(), atol=1e-15
        )


def test_pose_stamped_round_trip_names_the_child() -> None:
    rng = np.random.default_rng(1)
    q, p = quaternion(rng), rng.normal(size=3)
    msg = PoseStamped(
        header=header("camera", 5),
        pose=T["geometry_msgs/msg/Pose"](
            position=T["geometry_msgs/msg/Point"](x=p[0], y=p[1], z=p[2]),
            orientation=Quaternion(x=q[0], y=q[1], z=q[2], w=q[3]),
        ),
    )
    pose = from_pose_stamped(msg, child="cup")
    assert pose.names == ("cup",) * 3 + ("camera",) * 4
    back = to_pose_stamped(pose, PoseStamped, stamp=5)
    assert (back.header.frame_id, stamp_of(back)) == ("camera", 5)
    assert xyz(back.pose.position) == p.tolist()
    np.testing.assert_allclose(xyzw(back.pose.orientation), q, rtol=0, atol=1e-15)


def test_twist_and_wrench_stamped_round_trips() -> None:
    twist_msg = TwistStamped(
        header=header("tool", 7),
        twist=T["geometry_msgs/msg/Twist"](
            linear=Vector3(x=0.1, y=-0.2, z=0.3), angular=Vector3(x=1.0, y=2.0, z=-3.0)
        ),
    )
    twist = from_twist_stamped(twist_msg, body="Tool", ref_body="World")
    assert twist.names == ("tool", "Tool", "World", "tool")
    assert np.asarray(twist).tolist() == [0.1, -0.2, 0.3, 1.0, 2.0, -3.0]
    back = to_twist_stamped(twist, TwistStamped, stamp=7)
    assert back == twist_msg  # rosbags messages are dataclasses: field by field, exact
    wrench_msg = WrenchStamped(
        header=header("ft_sensor", 9),
        wrench=T["geometry_msgs/msg/Wrench"](
            force=Vector3(x=-2.0, y=0.0, z=-10.0), torque=Vector3(x=0.0, y=-0.3, z=0.05)
        ),
    )
    wrench = from_wrench_stamped(wrench_msg, body="Tool", ref_body="Workpiece")
    assert wrench.names == ("ft_sensor", "Tool", "Workpiece", "ft_sensor")
    assert to_wrench_stamped(wrench, WrenchStamped, stamp=9) == wrench_msg
    moved = WrenchCoord("tip", "Tool", "Workpiece", "ft_sensor", np.zeros(6))
    # the message's torque is about the origin of header.frame_id: the convention, as mypy says
    about = r"to_wrench_stamped: the coordinate frame of argument 'wrench' must equal the point"
    with pytest.raises(RosError, match=about):
        to_wrench_stamped(moved, WrenchStamped)


def test_relation_to_message_round_trip() -> None:
    rng = np.random.default_rng(2)
    pose = PoseCoord.from_rotation_vector_translation(
        "base_link", "base_link", "base_link", "odom", "odom", "odom", "odom",
        rng.normal(size=3), rng.normal(size=3),
    )  # fmt: skip
    twist = TwistCoord("base_link", "base_link", "odom", "base_link", rng.normal(size=6))
    covariance = rng.normal(size=(6, 6))
    msg = to_odometry(pose, twist, Odometry, stamp=123, pose_covariance=covariance)
    pose_back, twist_back = from_odometry(msg)
    assert (pose_back.names, twist_back.names) == (pose.names, twist.names)
    np.testing.assert_allclose(np.asarray(pose_back), np.asarray(pose), rtol=0, atol=1e-15)
    assert np.asarray(twist_back).tolist() == np.asarray(twist).tolist()
    assert msg.pose.covariance.tolist() == covariance.reshape(36).tolist()
    assert msg.twist.covariance.tolist() == [0.0] * 36


def test_relations_with_other_semantics_are_refused() -> None:
    pose = PoseCoord(
        "base_link", "base_link", "base_link", "odom", "odom", "odom", "odom", np.eye(4)
    )
    in_odom = TwistCoord("base_link", "base_link", "odom", "odom", np.zeros(6))
    # REP 105: the twist in the child's frame; the runtime says what mypy says
    with pytest.raises(
        RosError,
        match=r"^to_odometry: the coordinate frame of argument 'twist' must equal the point of "
        r"argument 'pose' \(expected \"base_link\", given \"odom\"\)$",
    ) as caught:
        to_odometry(pose, in_odom, Odometry)
    assert caught.value.code == "geo-coord-frame"
    camera = PoseCoord("cup", "c", "Cup", "cam", "cam", "Camera", "cam", np.eye(4))
    tf_frame = r"to_transform_stamped: the orientation frame of argument 'pose' must equal"
    with pytest.raises(RosError, match=tf_frame):
        to_transform_stamped(camera, TransformStamped)
    batch = PoseCoord("a", "a", "a", "b", "b", "b", "b", np.tile(np.eye(4), (3, 1, 1)))
    with pytest.raises(RosError, match=r"one message holds one relation, given a batch"):
        to_transform_stamped(batch, TransformStamped)
    with pytest.raises(RosError, match=r"child_frame_id is empty"):
        from_transform_stamped(
            transform_message("map", "", 0, np.array([0, 0, 0, 1.0]), np.zeros(3))
        )


# ------------------------------------------------------- REP 105: a circle

RADIUS, OMEGA = 2.0, 0.5  # m, rad/s: the robot drives a circle counter-clockwise
SPEED = RADIUS * OMEGA


def circle_odometry(t: float) -> Any:
    """What a differential-drive controller publishes at time t (nav_msgs/Odometry)."""
    heading = OMEGA * t
    q = Rotation.from_rotvec([0, 0, heading]).as_quat()
    return Odometry(
        header=header("odom", round(t * 1e9)),
        child_frame_id="base_link",
        pose=T["geometry_msgs/msg/PoseWithCovariance"](
            pose=T["geometry_msgs/msg/Pose"](
                position=T["geometry_msgs/msg/Point"](
                    x=RADIUS * np.sin(heading), y=RADIUS * (1 - np.cos(heading)), z=0.0
                ),
                orientation=Quaternion(x=q[0], y=q[1], z=q[2], w=q[3]),
            ),
            covariance=np.zeros(36),
        ),
        twist=T["geometry_msgs/msg/TwistWithCovariance"](
            # REP 105: in child_frame_id, the robot moves straight ahead and turns
            twist=T["geometry_msgs/msg/Twist"](
                linear=Vector3(x=SPEED, y=0.0, z=0.0), angular=Vector3(x=0.0, y=0.0, z=OMEGA)
            ),
            covariance=np.zeros(36),
        ),
    )


def test_odometry_follows_rep_105_on_a_circle() -> None:
    dt = 1e-4
    for t in np.linspace(0.0, 4 * np.pi / OMEGA, 17):
        pose, twist = from_odometry(circle_odometry(t))
        assert pose.names == ("base_link",) * 3 + ("odom",) * 4
        # the twist of base_link w.r.t. odom, at base_link's origin, in base_link's frame
        assert twist.names == ("base_link", "base_link", "odom", "base_link")
        in_odom = twist.change_coordinate_frame(pose.orientation())
        heading = OMEGA * t
        velocity = SPEED * np.array([np.cos(heading), np.sin(heading), 0.0])
        np.testing.assert_allclose(np.asarray(in_odom.linear()), velocity, atol=1e-12)
        # and it is the derivative of the published positions
        ahead, behind = (from_odometry(circle_odometry(t + s))[0] for s in (dt, -dt))
        derivative = (np.asarray(ahead)[:3, 3] - np.asarray(behind)[:3, 3]) / (2 * dt)
        np.testing.assert_allclose(derivative, np.asarray(in_odom.linear()), atol=1e-6)
        # reading the twist in the parent's frame instead would be wrong off the x axis
        if np.abs(np.sin(heading)) > 0.1:
            assert not np.allclose(derivative, np.asarray(twist.linear()), atol=1e-3)
        # the published twist is a body twist, constant on a circle: integrated exactly
        # (T exp([xi] dt)) it lands on the pose published 1.3 s later
        later = from_odometry(circle_odometry(t + 1.3))[0]
        np.testing.assert_allclose(
            np.asarray(pose.integrate(twist, 1.3)), np.asarray(later), atol=1e-12
        )
        # the same twist in odom is a mixed twist, not constant on a circle: close over dt only
        step = pose.integrate(in_odom, dt)
        np.testing.assert_allclose(np.asarray(step), np.asarray(ahead), atol=SPEED * OMEGA * dt**2)


# ------------------------------------------------------------------- bags


def write_bag(path: Path, storage: StoragePlugin, topics: dict[str, list[tuple[int, Any]]]) -> None:
    """A ROS 2 bag by rosbags: each topic's (receive time, message) pairs."""
    types = {
        "/tf": "tf2_msgs/msg/TFMessage",
        "/tf_static": "tf2_msgs/msg/TFMessage",
        "/odom": "nav_msgs/msg/Odometry",
        "/ft": "geometry_msgs/msg/WrenchStamped",
    }
    with Writer(path, version=9, storage_plugin=storage) as writer:
        for topic, messages in topics.items():
            connection = writer.add_connection(topic, types[topic], typestore=STORE)
            for time, message in messages:
                writer.write(connection, time, STORE.serialize_cdr(message, types[topic]))


@pytest.mark.parametrize("storage", [StoragePlugin.MCAP, StoragePlugin.SQLITE3])
def test_bag_round_trip(tmp_path: Path, storage: StoragePlugin) -> None:
    rng = np.random.default_rng(3)
    written: dict[tuple[str, str], list[tuple[int, np.ndarray, np.ndarray]]] = {}
    tf: list[tuple[int, Any]] = []
    for index, stamp in enumerate([30, 10, 20, 40]):  # not in stamp order
        transforms = []
        for parent, child in (("odom", "base_link"), ("base_link", "arm")):
            q, p = quaternion(rng), rng.normal(size=3)
            written.setdefault((parent, child), []).append((stamp, q, p))
            transforms.append(transform_message(parent, child, stamp, q, p))
        tf.append((index, TFMessage(transforms=transforms)))
    q_static, p_static = quaternion(rng), rng.normal(size=3)
    static = [
        (0, TFMessage(transforms=[transform_message("base_link", "laser", 0, q_static, p_static)]))
    ]
    odom = [(i, circle_odometry(0.1 * i)) for i in range(6)]
    wrenches = [
        (
            i,
            WrenchStamped(
                header=header("ft_sensor", 1000 + i),
                wrench=T["geometry_msgs/msg/Wrench"](
                    force=Vector3(x=float(i), y=0.0, z=-9.81),
                    torque=Vector3(x=0.0, y=0.1 * i, z=0.0),
                ),
            ),
        )
        for i in range(4)
    ]
    bag = tmp_path / "run"
    write_bag(bag, storage, {"/tf": tf, "/tf_static": static, "/odom": odom, "/ft": wrenches})

    record = read_tf(bag)
    assert set(record.dynamic) == {("odom", "base_link"), ("base_link", "arm")}
    for pair, items in written.items():
        stamped = record.dynamic[pair]
        items.sort(key=lambda item: item[0])
        assert stamped.stamps.tolist() == [stamp for stamp, _, _ in items]
        assert stamped.relation.names == (pair[1],) * 3 + (pair[0],) * 4
        assert stamped.relation.batch_shape == (4,)
        for k, (_, q, p) in enumerate(items):
            expected = from_transform_stamped(transform_message(*pair, 0, q, p))
            assert np.asarray(stamped.relation[k]).tolist() == np.asarray(expected).tolist()
        assert stamped.latest().names == stamped.relation.names
        np.testing.assert_array_equal(np.asarray(stamped.at(25)), np.asarray(stamped.relation[1]))
        with pytest.raises(RosError, match=r"stamped at or before 5 \(the first is at 10\)"):
            stamped.at(5)
    (laser,) = record.static.values()
    assert laser.names == ("laser",) * 3 + ("base_link",) * 4
    assert np.asarray(laser)[:3, 3].tolist() == p_static.tolist()

    poses, twists = read_odometry(bag, "/odom")
    assert poses.relation.batch_shape == (6,)
    assert twists.relation.names == ("base_link", "base_link", "odom", "base_link")
    assert poses.stamps.tolist() == [stamp_of(message) for _, message in odom]
    for k, (_, message) in enumerate(odom):
        pose, twist = from_odometry(message)
        assert np.asarray(poses.relation[k]).tolist() == np.asarray(pose).tolist()
        assert np.asarray(twists.relation[k]).tolist() == np.asarray(twist).tolist()

    ft = read_wrenches(bag, "/ft", body="Tool", ref_body="Workpiece")
    assert ft.relation.names == ("ft_sensor", "Tool", "Workpiece", "ft_sensor")
    assert ft.stamps.tolist() == [1000, 1001, 1002, 1003]
    assert np.asarray(ft.relation)[:, 0].tolist() == [0.0, 1.0, 2.0, 3.0]
    with pytest.raises(RosError, match=r"/nothing: no messages"):
        read_odometry(bag, "/nothing")


def test_expected_frames_are_checked() -> None:
    msg = circle_odometry(0.0)
    _, twist = from_odometry(msg, parent="odom", child="base_link")
    assert twist.names == ("base_link", "base_link", "odom", "base_link")
    with pytest.raises(RosError, match=r"Odometry: header.frame_id is 'odom', expected 'map'"):
        from_odometry(msg, parent="map")
    tf = transform_message("map", "odom", 0, np.array([0, 0, 0, 1.0]), np.zeros(3))
    with pytest.raises(RosError, match=r"child_frame_id is 'odom', expected 'base_link'"):
        from_transform_stamped(tf, child="base_link")


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_write_bag_reads_back(tmp_path: Path, storage: str) -> None:
    from geotypes.ros import message_classes, write_bag

    classes = message_classes()
    assert classes["nav_msgs/msg/Odometry"] is Odometry
    pose = PoseCoord.from_rpy_translation(
        "base_link", "base_link", "base_link", "odom", "odom", "odom", "odom",
        [0.0, 0.0, 0.3], [1.0, 2.0, 0.0],
    )  # fmt: skip
    tf = [
        TFMessage(transforms=[to_transform_stamped(pose, TransformStamped, stamp=s)])
        for s in (1, 2)
    ]
    odom = [circle_odometry(0.5 * i) for i in range(3)]
    write_bag(tmp_path / "bag", {"/tf": tf, "/odom": odom}, storage=storage)
    record = read_tf(tmp_path / "bag")
    stamped = record.dynamic[("odom", "base_link")]
    assert stamped.stamps.tolist() == [1, 2]
    np.testing.assert_allclose(np.asarray(stamped.latest()), np.asarray(pose), atol=1e-15)
    poses, _ = read_odometry(tmp_path / "bag", "/odom")
    assert poses.stamps.tolist() == [0, 500_000_000, 1_000_000_000]
    with pytest.raises(RosError, match=r"/tf: the bag's messages are tf2_msgs/msg/TFMessage"):
        read_odometry(tmp_path / "bag", "/tf")
    with pytest.raises(RosError, match=r"storage must be 'mcap' or 'sqlite3'"):
        write_bag(tmp_path / "other", {"/tf": tf}, storage="db3")
