"""sensor_msgs/Imu (REP 145) and geometry_msgs/AccelStamped with rosbags' message classes.

Round trips through real message classes (``Stores.ROS2_HUMBLE``), an IMU at rest
reading +g up, the base acceleration recovered from a specific force and gravity
in the world, and the refusal of an AccelStamped read without its kind and point.
"""

from __future__ import annotations

import numpy as np
import pytest
from rosbags.typesys import Stores, get_typestore
from scipy.spatial.transform import Rotation

from geotypes import (
    AngularAccelerationCoord,
    AngularVelocityCoord,
    GravityCoord,
    LinearAccelerationCoord,
    OrientationCoord,
    SpatialAccelerationCoord,
    SpecificForceCoord,
)
from geotypes.ros import RosError, from_accel_stamped, from_imu, to_accel_stamped, to_imu

T = get_typestore(Stores.ROS2_HUMBLE).types
Imu = T["sensor_msgs/msg/Imu"]
AccelStamped = T["geometry_msgs/msg/AccelStamped"]


def test_imu_round_trip_with_orientation() -> None:
    rotation = Rotation.from_rotvec([0.3, -0.2, 1.1]).as_matrix()
    orientation = OrientationCoord("imu", "Base", "map", "World", "map", rotation)
    omega = AngularVelocityCoord("Base", "World", "imu", [0.1, -0.2, 0.3])
    force = SpecificForceCoord("imu", "Base", "World", "imu", [0.4, 0.5, 9.7])
    msg = to_imu(
        Imu, angular_velocity=omega, specific_force=force, orientation=orientation, stamp=5
    )
    assert msg.header.frame_id == "imu"
    assert msg.header.stamp.nanosec == 5
    reading = from_imu(msg, body="Base", ref_body="World", ref_frame="map")
    assert reading.orientation is not None
    assert reading.orientation.names == orientation.names
    assert reading.orientation.allclose(orientation)
    assert reading.angular_velocity is not None
    assert reading.angular_velocity.names == ("Base", "World", "imu")
    assert reading.angular_velocity.allclose(omega)
    assert reading.specific_force is not None
    assert reading.specific_force.names == ("imu", "Base", "World", "imu")
    assert reading.specific_force.allclose(force)


def test_imu_without_orientation_says_so_with_minus_one() -> None:
    omega = AngularVelocityCoord("Base", "World", "imu", [0.0, 0.0, 0.0])
    force = SpecificForceCoord("imu", "Base", "World", "imu", [0.0, 0.0, 9.81])
    msg = to_imu(Imu, angular_velocity=omega, specific_force=force)
    assert msg.orientation_covariance[0] == -1.0
    reading = from_imu(msg, body="Base", ref_body="World")
    assert reading.orientation is None
    assert reading.specific_force is not None


def test_an_imu_at_rest_reads_plus_g_and_gives_zero_acceleration() -> None:
    # REP 145: at rest, z up, the accelerometer reads +9.81 along z; tilted, in its axes
    tilt = Rotation.from_euler("x", 30, degrees=True)
    msg = Imu(
        header=T["std_msgs/msg/Header"](
            stamp=T["builtin_interfaces/msg/Time"](sec=1, nanosec=0), frame_id="imu"
        ),
        orientation=T["geometry_msgs/msg/Quaternion"](*tilt.as_quat()),
        orientation_covariance=np.zeros(9),
        angular_velocity=T["geometry_msgs/msg/Vector3"](0.0, 0.0, 0.0),
        angular_velocity_covariance=np.zeros(9),
        linear_acceleration=T["geometry_msgs/msg/Vector3"](*tilt.inv().apply([0, 0, 9.81])),
        linear_acceleration_covariance=np.zeros(9),
    )
    reading = from_imu(msg, body="Base", ref_body="World")
    assert reading.orientation is not None
    assert reading.specific_force is not None
    gravity = GravityCoord("World", "World", [0.0, 0.0, -9.81])
    in_world = reading.specific_force.change_coordinate_frame(reading.orientation)
    at_rest = LinearAccelerationCoord.from_specific_force(in_world, gravity)
    assert at_rest.names == ("imu", "Base", "World", "World")
    np.testing.assert_allclose(np.asarray(at_rest), 0.0, atol=1e-12)


def test_to_imu_refuses_vectors_in_other_frames() -> None:
    omega = AngularVelocityCoord("Base", "World", "base", [0.0, 0.0, 0.0])
    force = SpecificForceCoord("imu", "Base", "World", "imu", [0.0, 0.0, 9.81])
    with pytest.raises(RosError, match=r"angular velocity must be of 'Base' w\.r\.t\. 'World'"):
        to_imu(Imu, angular_velocity=omega, specific_force=force)
    moved = SpecificForceCoord("imu", "Base", "World", "base", [0.0, 0.0, 9.81])
    with pytest.raises(RosError, match="REP 145"):
        to_imu(Imu, angular_velocity=omega, specific_force=moved)


def test_accel_stamped_needs_a_kind_and_a_point() -> None:
    linear = LinearAccelerationCoord("tcp", "Tool", "World", "tool", [1.0, 2.0, 3.0])
    angular = AngularAccelerationCoord("Tool", "World", "tool", [0.1, 0.2, 0.3])
    msg = to_accel_stamped((linear, angular), AccelStamped, stamp=7)
    assert msg.header.frame_id == "tool"
    with pytest.raises(RosError, match="kind='classical' or kind='spatial' and point"):
        from_accel_stamped(msg, body="Tool", ref_body="World")
    with pytest.raises(RosError, match="kind='classical'"):
        from_accel_stamped(msg, kind="classical", body="Tool", ref_body="World")
    back_linear, back_angular = from_accel_stamped(
        msg, kind="classical", point="tcp", body="Tool", ref_body="World"
    )
    assert back_linear.names == linear.names
    assert back_linear.allclose(linear)
    assert back_angular.allclose(angular)
    spatial = from_accel_stamped(msg, kind="spatial", point="tcp", body="Tool", ref_body="World")
    assert isinstance(spatial, SpatialAccelerationCoord)
    np.testing.assert_allclose(np.asarray(spatial), [1.0, 2.0, 3.0, 0.1, 0.2, 0.3])
    again = to_accel_stamped(spatial, AccelStamped)
    assert again.accel.linear.x == 1.0
