"""The typed ROS adapters at run time: ROS 1 and ROS 2 message classes both ways, readers
that take the frames (or names) expected and refuse others, writers whose conventions
raise the plugin's text (a ``RosError`` is a ``SemanticError`` with the plugin's code)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from rosbags.rosbag1 import Writer as Ros1Writer
from rosbags.typesys import Stores, get_typestore
from scipy.spatial.transform import Rotation

from geotypes import Frame, PoseCoord, SemanticError, TwistCoord, WrenchCoord
from geotypes.ros import (
    RosError,
    from_odometry,
    from_pose_stamped,
    from_transform_stamped,
    from_twist_stamped,
    from_wrench_stamped,
    read_odometry,
    stamp_of,
    to_odometry,
    to_pose_stamped,
    to_transform_stamped,
    to_twist_stamped,
    to_wrench_stamped,
)

STORES = [Stores.ROS1_NOETIC, Stores.ROS2_HUMBLE]
ODOM, BASE = Frame("odom"), Frame("base_link")
STAMP = 12 * 10**9 + 345


def _pose(child: str, parent: str) -> PoseCoord:
    q = Rotation.from_rotvec([0.1, -0.2, 0.7]).as_quat()
    return PoseCoord.from_quaternion_xyzw_translation(
        child, child, child, parent, parent, parent, parent, q, [1.0, -2.0, 0.5]
    )


@pytest.mark.parametrize("store", STORES, ids=lambda s: s.value)
def test_every_message_round_trips(store: Stores) -> None:
    types = get_typestore(store).types
    pose = _pose("base_link", "odom")
    twist = TwistCoord(
        "base_link", "base_link", "odom", "base_link", [1.0, 0.1, 0.0, 0.0, 0.0, 0.5]
    )
    msg = to_odometry(pose, twist, types["nav_msgs/msg/Odometry"], stamp=STAMP)
    assert stamp_of(msg) == STAMP
    if store is Stores.ROS1_NOETIC:
        assert msg.header.seq == 0  # a ROS 1 header
    pose_back, twist_back = from_odometry(msg, parent=ODOM, child=BASE)
    assert pose_back.names == pose.names
    assert twist_back.names == twist.names
    np.testing.assert_allclose(np.asarray(pose_back), np.asarray(pose), atol=1e-15)
    assert np.asarray(twist_back).tolist() == np.asarray(twist).tolist()

    tf = to_transform_stamped(pose, types["geometry_msgs/msg/TransformStamped"], stamp=STAMP)
    assert from_transform_stamped(tf, parent="odom", child=BASE).names == pose.names
    stamped = to_pose_stamped(pose, types["geometry_msgs/msg/PoseStamped"], stamp=STAMP)
    assert from_pose_stamped(stamped, child=BASE, parent=ODOM).names == pose.names

    at_sensor = TwistCoord("ft", "Tool", "World", "ft", np.arange(6.0))
    msg_twist = to_twist_stamped(at_sensor, types["geometry_msgs/msg/TwistStamped"], stamp=STAMP)
    back = from_twist_stamped(msg_twist, body="Tool", ref_body="World", frame=Frame("ft"))
    assert back.names == at_sensor.names
    wrench = WrenchCoord("ft", "Tool", "World", "ft", np.arange(6.0))
    msg_wrench = to_wrench_stamped(wrench, types["geometry_msgs/msg/WrenchStamped"])
    assert from_wrench_stamped(msg_wrench, body="Tool", ref_body="World", frame="ft") == wrench


def test_readers_refuse_unexpected_ids() -> None:
    types = get_typestore(Stores.ROS2_HUMBLE).types
    pose = _pose("base_link", "odom")
    twist = TwistCoord("base_link", "base_link", "odom", "base_link", np.zeros(6))
    msg = to_odometry(pose, twist, types["nav_msgs/msg/Odometry"])
    with pytest.raises(RosError, match=r"Odometry: header.frame_id is 'odom', expected 'map'"):
        from_odometry(msg, parent=Frame("map"), child=BASE)
    with pytest.raises(RosError, match=r"child_frame_id is 'base_link', expected 'base_footprint'"):
        from_odometry(msg, parent=ODOM, child="base_footprint")
    with pytest.raises(
        RosError, match=r"parent must be a tf frame .* given Frame\('odom', 'Cart'\)"
    ):
        from_odometry(msg, parent=Frame("odom", "Cart"), child=BASE)
    with pytest.raises(RosError, match=r"child must be a Frame or a name, given int"):
        from_odometry(msg, parent=ODOM, child=3)


def test_writer_conventions_raise_the_plugins_text() -> None:
    types = get_typestore(Stores.ROS1_NOETIC).types
    pose = _pose("base_link", "odom")
    in_odom = TwistCoord("base_link", "base_link", "odom", "odom", np.zeros(6))
    with pytest.raises(SemanticError) as caught:
        to_odometry(pose, in_odom, types["nav_msgs/msg/Odometry"])
    error = caught.value
    assert isinstance(error, RosError)
    assert isinstance(error, ValueError)
    assert (error.code, error.operation) == ("geo-coord-frame", "to_odometry")
    assert str(error) == (
        "to_odometry: the coordinate frame of argument 'twist' must equal the point of "
        'argument \'pose\' (expected "base_link", given "odom")'
    )
    other_parent = TwistCoord("base_link", "base_link", "map", "base_link", np.zeros(6))
    with pytest.raises(RosError, match=r"the reference body of argument 'twist' must equal"):
        to_odometry(pose, other_parent, types["nav_msgs/msg/Odometry"])


def test_ros1_bag_reads_typed_odometry(tmp_path: Path) -> None:
    store = get_typestore(Stores.ROS1_NOETIC)
    odometry = store.types["nav_msgs/msg/Odometry"]
    path = tmp_path / "drive.bag"
    poses = [_pose("base_link", "odom") for _ in range(3)]
    twist = TwistCoord("base_link", "base_link", "odom", "base_link", [1.0, 0, 0, 0, 0, 0.5])
    with Ros1Writer(path) as writer:
        connection = writer.add_connection("/odom", odometry.__msgtype__, typestore=store)
        for k, pose in enumerate(poses):
            message: Any = to_odometry(pose, twist, odometry, stamp=10**8 * k)
            writer.write(connection, 10**8 * k, store.serialize_ros1(message, odometry.__msgtype__))
    batch_poses, batch_twists = read_odometry(path, "/odom", parent=ODOM, child=BASE)
    assert batch_poses.relation.names == poses[0].names
    assert batch_twists.relation.names == twist.names
    assert batch_poses.stamps.tolist() == [0, 10**8, 2 * 10**8]
    with pytest.raises(RosError, match=r"header.frame_id is 'odom', expected 'map'"):
        read_odometry(path, "/odom", parent="map", child=BASE)
