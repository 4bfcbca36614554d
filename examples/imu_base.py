"""An IMU on a mobile robot's base: the base's acceleration in the world, from the IMU.

The IMU is mounted upside down (its frame [imu] turned by pi about the base's x
axis) at point imu|Base, 20 cm ahead of and 10 cm above the base's origin.
Per REP 145 its accelerometer reads the *specific force* f = a - g at imu|Base
w.r.t. the inertial World, in [imu]; its gyroscope the angular velocity of Base
w.r.t. World, in [imu]. To get the acceleration of the base's origin in the world:

1. ``change_point`` moves the specific force from imu|Base to base|Base (the lever
   arm: f + alpha x p + w x (w x p); gravity is uniform, so it moves like an
   acceleration), given the position of base w.r.t. imu and the angular velocity
   and acceleration of Base w.r.t. World;
2. ``change_coordinate_frame`` expresses it in [world], given the orientation of
   [imu] w.r.t. [world] (the mounting, then the estimator's attitude);
3. ``LinearAccelerationCoord.from_specific_force`` adds the gravity of World,
   which is expressed in [world]: a = f + g, both in the same frame.

The script computes the IMU's reading from a known motion, recovers the base's
acceleration from it, and checks that they agree.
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

# 1. to the base's origin, 2. into the world frame, 3. plus gravity, in the world frame.
at_base = reading.change_point(base_wrt_imu, gyro, gyro_rate)
at_base_in_world = at_base.change_coordinate_frame(imu_in_world)
gravity = GravityCoord("World", "world", g)
base_acceleration = LinearAccelerationCoord.from_specific_force(at_base_in_world, gravity)

np.set_printoptions(precision=3, suppress=True)
print("IMU reading (specific force) in [imu]:", np.asarray(reading))
print("base acceleration in [world]:          ", np.asarray(base_acceleration))
print("names:", base_acceleration.names)
assert np.allclose(np.asarray(base_acceleration), a_base)
