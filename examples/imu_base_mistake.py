"""An IMU on a mobile robot's base: gravity added in the wrong frame (robot_localization).

Same set-up as imu_base.py, but the script rotates gravity into the IMU frame (as
robot_localization once did) and adds it to a specific force already expressed in
the world frame. With this upside-down IMU the two frames differ by pi about x,
and the base would seem to fall at 2 g. ``from_specific_force`` needs the
specific force and gravity in one coordinate frame: mypy with the geotypes plugin
rejects the call; run anyway, it raises the same message. The fix: gravity in
[world] (see imu_base.py), or both in [imu].
"""

import numpy as np
from numpy.typing import NDArray

from geotypes import (
    AngularAccelerationCoord,
    AngularVelocityCoord,
    GravityCoord,
    LinearAccelerationCoord,
    OrientationCoord,
    PositionCoord,
    SpecificForceCoord,
)


def rot_x(angle: float) -> NDArray[np.float64]:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_z(angle: float) -> NDArray[np.float64]:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


# The mounting (from the robot's description) and the attitude (from the estimator).
mounting = rot_x(np.pi)  # [imu] w.r.t. [base]: upside down
attitude = rot_z(np.pi / 6)  # [base] w.r.t. [world]: a 30 degree yaw
imu_in_base = OrientationCoord("imu", "Base", "base", "Base", "base", mounting)
base_in_world = OrientationCoord("base", "Base", "world", "World", "world", attitude)
imu_in_world = imu_in_base.compose(base_in_world)
lever_in_base = np.array([0.2, 0.0, 0.1])  # imu w.r.t. base, in [base]

# The true motion (in [world]): turning at 0.5 rad/s, speeding up the turn, accelerating.
omega = np.array([0.0, 0.0, 0.5])
alpha = np.array([0.0, 0.0, 0.2])
a_base = np.array([1.0, 0.5, 0.0])
g = np.array([0.0, 0.0, -9.81])

# What the IMU reads (REP 145), in [imu].
r = attitude @ lever_in_base  # imu w.r.t. base, in [world]
a_imu = a_base + np.cross(alpha, r) + np.cross(omega, np.cross(omega, r))
to_imu = (attitude @ mounting).T
reading = SpecificForceCoord("imu", "Base", "World", "imu", to_imu @ (a_imu - g))
gyro = AngularVelocityCoord("Base", "World", "imu", to_imu @ omega)
gyro_rate = AngularAccelerationCoord("Base", "World", "imu", to_imu @ alpha)

# The lever arm: the base's origin w.r.t. the IMU, in [imu].
base_wrt_imu = PositionCoord("base", "Base", "imu", "Base", "imu", mounting.T @ -lever_in_base)

# 1. to the base's origin, 2. into the world frame, 3. plus gravity... rotated into [imu].
at_base = reading.change_point(base_wrt_imu, gyro, gyro_rate)
at_base_in_world = at_base.change_coordinate_frame(imu_in_world)
gravity_in_imu = GravityCoord("World", "imu", to_imu @ g)
base_acceleration = LinearAccelerationCoord.from_specific_force(
    at_base_in_world,
    gravity_in_imu,  # expect: geo-coord-frame
)

print("base acceleration in [world]:", np.asarray(base_acceleration))
