"""A bag as a TemporalRelationGraph in one call (geotypes.ros.read_temporal): /tf series
interpolated like tf2, /tf_static statics (stamp None), odometry and twist topics as
series, IMU topics as orientation, angular velocity and specific force series, and only
the frames the caller names. Bags are written by rosbags' writer."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from geotypes import (
    AngularVelocityCoord,
    Frame,
    OrientationCoord,
    PoseCoord,
    SemanticError,
    SpecificForceCoord,
    TwistCoord,
)
from geotypes.ros import (
    RosError,
    message_classes,
    read_temporal,
    to_imu,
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


def test_frames_may_be_the_callers_frame_objects(tmp_path: Path) -> None:
    bag, _ = write(tmp_path)
    odom, base, laser = Frame("odom"), Frame("base_link"), Frame("laser")
    tg = read_temporal(bag, frames=[odom, base, laser])
    assert tg.pose(laser, odom, at=10**8).stamp == 10**8
    with pytest.raises(RosError, match="'laser'"):
        read_temporal(bag, frames=[odom, base])
    with pytest.raises(RosError, match=r"must be a tf frame .* given Frame"):
        read_temporal(bag, frames=[odom, Frame("base_link", "Base"), laser])


Imu = MSGS["sensor_msgs/msg/Imu"]
ROTATIONS = Rotation.from_rotvec([[0.0, 0.0, 0.2 * k] for k in range(4)]) * Rotation.from_rotvec(
    [0.1, -0.2, 0.3]
)


def imu_message(k: int, orientation: bool = True) -> object:
    """Reading k of an IMU turning about z: at 10^8 k ns, its own frame imu_link."""
    world = OrientationCoord(
        "imu_link", "imu_link", "map", "map", "map", ROTATIONS[k].as_matrix()
    ) if orientation else None  # fmt: skip
    return to_imu(
        Imu,
        angular_velocity=AngularVelocityCoord("imu_link", "map", "imu_link", [0.1 * k, 0, 2.0]),
        specific_force=SpecificForceCoord("imu_link", "imu_link", "map", "imu_link", [0, k, 9.8]),
        orientation=world,
        stamp=10**8 * k,
    )


def write_imu(tmp_path: Path, topics: dict[str, list[object]]) -> Path:
    bag = tmp_path / "imu_bag"
    mount = frame("imu_link", "base_link", [np.pi, 0.0, 0.0], [0.1, 0.0, 0.2])
    write_bag(bag, {"/tf_static": [tf(mount, 0)], **topics})
    return bag


def test_imu_topics_become_orientation_velocity_and_specific_force_series(tmp_path: Path) -> None:
    bag = write_imu(
        tmp_path,
        {
            "/imu/data": [imu_message(k) for k in range(4)],
            "/imu/raw": [(10**8 * k + 1, imu_message(k, orientation=False)) for k in range(4)],
        },
    )
    tg = read_temporal(
        bag,
        frames=["map", "base_link", "imu_link"],
        imus={"/imu/data": ("imu_link", "map")},
    )
    t = np.array([0, 5 * 10**7, 10**8, 25 * 10**7, 3 * 10**8])
    got = tg.orientation("imu_link", "imu_link", "map", "map", at=t)  # tf2's slerp
    expected = Slerp(10**8 * np.arange(4), ROTATIONS)(t).as_matrix()
    np.testing.assert_allclose(np.asarray(got.relation), expected, atol=1e-12)
    assert np.array_equal(got.stamp, t)
    # through the static mount: the base's orientation in the map
    base = tg.orientation("base_link", "base_link", "map", "map", at=25 * 10**7)
    mount = Rotation.from_euler("xyz", [np.pi, 0.0, 0.0]).as_matrix()
    np.testing.assert_allclose(np.asarray(base.relation), expected[3] @ mount.T, atol=1e-12)
    omega = tg.angular_velocity("imu_link", "map", "imu_link", at=25 * 10**7)  # linear
    np.testing.assert_allclose(np.asarray(omega.relation), [0.25, 0.0, 2.0], atol=1e-12)
    force = ("imu_link", "imu_link", "map", "imu_link")
    assert tg.window(force) == (0, 3 * 10**8)
    at_sample = tg.snapshot(at=2 * 10**8).to_dict()  # read at its own stamps (time.md)
    [stored] = [i for i in at_sample["items"] if i["kind"] == "SpecificForceCoord"]
    assert tuple(stored["names"]) == force
    np.testing.assert_allclose(stored["numbers"], [0.0, 2.0, 9.8], atol=1e-12)
    assert "/imu/data orientation (REP 145)" in tg.explain(
        "orientation", "base_link", "base_link", "map", "map", at=10**8
    )


def test_an_imu_orientation_in_a_world_frame_the_caller_names(tmp_path: Path) -> None:
    """REP 145's world frame is not in tf: (body, ref_body, ref_frame) names it; a body
    other than the one tf fixes the IMU's frame to is refused, naming both relations."""
    bag = write_imu(tmp_path, {"/imu/data": [imu_message(k) for k in range(4)]})
    tg = read_temporal(bag, imus={"/imu/data": ("imu_link", "Earth", "enu")})
    got = tg.orientation("imu_link", "imu_link", "enu", "Earth", at=15 * 10**7)
    expected = Slerp(10**8 * np.arange(4), ROTATIONS)(15 * 10**7).as_matrix()
    np.testing.assert_allclose(np.asarray(got.relation), expected, atol=1e-12)
    omega = tg.angular_velocity("imu_link", "Earth", "imu_link", at=10**8)
    np.testing.assert_allclose(np.asarray(omega.relation), [0.1, 0.0, 2.0], atol=1e-12)
    with pytest.raises(SemanticError, match='fixed to body "imu_link" by PoseCoord') as error:
        read_temporal(bag, imus={"/imu/data": ("Sensor", "Earth", "enu")})
    assert error.value.code == "geo-graph-attachment"


def test_an_imu_without_orientation_gives_no_orientation_series(tmp_path: Path) -> None:
    bag = write_imu(tmp_path, {"/imu/raw": [imu_message(k, orientation=False) for k in range(4)]})
    tg = read_temporal(bag, imus={"/imu/raw": ("imu_link", "map")})
    assert tg.window(("imu_link", "map", "imu_link")) == (0, 3 * 10**8)
    assert tg.window(("imu_link", "imu_link", "map", "imu_link")) == (0, 3 * 10**8)
    with pytest.raises(SemanticError):
        tg.orientation("imu_link", "imu_link", "map", "map", at=10**8)


def test_imu_topics_refuse_unnamed_frames_and_bad_messages(tmp_path: Path) -> None:
    bag = write_imu(tmp_path, {"/imu/data": [imu_message(k) for k in range(4)]})
    with pytest.raises(RosError, match="'map'"):
        read_temporal(
            bag, frames=["base_link", "imu_link"], imus={"/imu/data": ("imu_link", "map")}
        )
    with pytest.raises(RosError, match="sensor_msgs/msg/Imu"):
        read_temporal(bag, imus={"/tf_static": ("imu_link", "map")})
    with pytest.raises(RosError, match="/imu/none: no messages"):
        read_temporal(bag, imus={"/imu/none": ("imu_link", "map")})
    broken = imu_message(2)
    broken.angular_velocity.x = float("nan")  # type: ignore[attr-defined]
    other = tmp_path / "other"
    other.mkdir()
    bag = write_imu(other, {"/imu/data": [imu_message(0), imu_message(1), broken]})
    finite = (
        r"/imu/data message 3 \(stamp 200000000.*AngularVelocityCoord: the numbers must be finite"
    )
    with pytest.raises(RosError, match=finite):
        read_temporal(bag, imus={"/imu/data": ("imu_link", "map")})
