"""A bag as a TemporalRelationGraph in one call (geotypes.ros.read_temporal): /tf series
interpolated like tf2, /tf_static statics (stamp None), odometry and twist topics as
series, and only the frames the caller names. Bags are written by rosbags' writer."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from geotypes import PoseCoord, TwistCoord
from geotypes.ros import (
    RosError,
    message_classes,
    read_temporal,
    to_odometry,
    to_transform_stamped,
    to_twist_stamped,
    write_bag,
)

MSGS = message_classes()
TFMessage = MSGS["tf2_msgs/msg/TFMessage"]
TransformStamped = MSGS["geometry_msgs/msg/TransformStamped"]
Odometry = MSGS["nav_msgs/msg/Odometry"]
TwistStamped = MSGS["geometry_msgs/msg/TwistStamped"]


def frame(child: str, parent: str, rpy: list[float], p: list[float]) -> PoseCoord:
    return PoseCoord.from_rpy_translation(
        child, child, child, parent, parent, parent, parent, rpy, p
    )


def tf(pose: PoseCoord, stamp: int) -> object:
    return TFMessage(transforms=[to_transform_stamped(pose, TransformStamped, stamp=stamp)])


def write(tmp_path: Path) -> tuple[Path, list[PoseCoord]]:
    moves = [frame("base_link", "odom", [0.0, 0.0, 0.3 * k], [k * 1.0, 0.0, 0.0]) for k in range(5)]
    laser = frame("laser", "base_link", [0.0, 0.0, np.pi], [0.2, 0.0, 0.3])
    twist = TwistCoord("base_link", "base_link", "odom", "base_link", [1.0, 0, 0, 0, 0, 0.3])
    odometry = [
        to_odometry(
            frame("wheels", "odom2", [0, 0, 0.1 * k], [k, 0, 0]),
            twist_w(k),
            Odometry,
            stamp=10**8 * k,
        )
        for k in range(4)
    ]
    bag = tmp_path / "bag"
    write_bag(
        bag,
        {
            "/tf": [tf(pose, 10**8 * k) for k, pose in enumerate(moves)],
            "/tf_static": [tf(laser, 0)],
            "/odom": odometry,
            "/cmd": [
                (10**8 * k, to_twist_stamped(twist, TwistStamped, stamp=10**8 * k))
                for k in range(3)
            ],
        },
    )
    return bag, moves


def twist_w(k: int) -> TwistCoord:
    return TwistCoord("wheels", "wheels", "odom2", "wheels", [1.0 + k, 0, 0, 0, 0, 0.1])


def test_a_bag_in_one_call(tmp_path: Path) -> None:
    bag, moves = write(tmp_path)
    tg = read_temporal(bag, odometry=["/odom"], twists={"/cmd": ("base_link", "odom")})
    t = np.array([0, 5 * 10**7, 2 * 10**8, 35 * 10**7])
    got = tg.pose("laser", "laser", "laser", "odom", "odom", "odom", at=t)
    stamps = 10**8 * np.arange(5)
    slerp = Slerp(stamps, Rotation.from_matrix(np.stack([np.asarray(m)[:3, :3] for m in moves])))
    base = np.tile(np.eye(4), (len(t), 1, 1))
    base[:, :3, :3] = slerp(t).as_matrix()
    base[:, 0, 3] = t / 10**8
    laser = np.asarray(frame("laser", "base_link", [0.0, 0.0, np.pi], [0.2, 0.0, 0.3]))
    np.testing.assert_allclose(np.asarray(got.relation), base @ laser, atol=1e-12)
    assert np.array_equal(got.stamp, t)
    mount = tg.pose("laser", "laser", "laser", "base_link", "base_link", "base_link", at=123)
    assert mount.stamp is None
    wheel = tg.twist("wheels", "wheels", "odom2", "wheels", at=5 * 10**7)
    np.testing.assert_allclose(np.asarray(wheel.relation), [1.5, 0, 0, 0, 0, 0.1])
    assert tg.window(("wheels", "wheels", "wheels", "odom2", "odom2", "odom2", "odom2")) == (
        0,
        3 * 10**8,
    )
    cmd = tg.twist("base_link", "base_link", "odom", "base_link", at=10**8)
    np.testing.assert_allclose(np.asarray(cmd.relation), [1.0, 0, 0, 0, 0, 0.3])


def test_frames_the_caller_did_not_name_are_refused(tmp_path: Path) -> None:
    bag, _ = write(tmp_path)
    with pytest.raises(RosError, match="'laser'"):
        read_temporal(bag, frames=["odom", "base_link"])
    tg = read_temporal(bag, frames=["odom", "base_link", "laser"])
    assert len(tg) == 2
