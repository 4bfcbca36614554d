"""Gravity and specific force (dynamics.md): the IMU bugs estimators keep shipping.

robot_localization's: gravity rotated into the IMU frame and subtracted from an
acceleration already in the base frame; CARLA's: gravity on the sensor's axes;
the lever arm forgotten when an IMU reading is moved to the base.
"""

from typing_extensions import reveal_type

from geotypes import (
    AngularAccelerationCoord,
    AngularVelocityCoord,
    Gravity,
    GravityCoord,
    LinearAcceleration,
    LinearAccelerationCoord,
    OrientationCoord,
    PositionCoord,
    SpecificForce,
    SpecificForceCoord,
)

IDENTITY = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def correct_imu_to_base_in_the_world() -> None:
    f = SpecificForceCoord("imu", "Base", "World", "imu", [0.1, 0.2, 9.8])
    w = AngularVelocityCoord("Base", "World", "imu", [0.0, 0.0, 0.3])
    alpha = AngularAccelerationCoord("Base", "World", "imu", [0.0, 0.0, 0.1])
    lever = PositionCoord("base", "Base", "imu", "Base", "imu", [-0.2, 0.0, -0.1])
    imu_in_world = OrientationCoord("imu", "Base", "world", "World", "world", IDENTITY)
    g = GravityCoord("World", "world", [0.0, 0.0, -9.81])
    at_base = f.change_point(lever, w, alpha).change_coordinate_frame(imu_in_world)
    a = LinearAccelerationCoord.from_specific_force(at_base, g)
    # N: Revealed type is "geotypes.LinearAccelerationCoord[Literal['base'], Literal['Base'], Literal['World'], Literal['world']]"
    reveal_type(a)
    # N: Revealed type is "geotypes.SpecificForceCoord[Literal['base'], Literal['Base'], Literal['World'], Literal['world']]"
    reveal_type(a.specific_force(g))


def broken_gravity_in_the_imu_frame() -> None:
    f = SpecificForceCoord("base", "Base", "World", "base", [0.1, 0.2, 9.8])
    g_in_imu = GravityCoord("World", "imu", [0.0, 0.0, -9.81])
    # E[geo-coord-frame]: LinearAccelerationCoord.from_specific_force: the coordinate frame of the argument 'gravity' must equal the coordinate frame of the argument 'specific_force' (expected "base", given "imu")
    LinearAccelerationCoord.from_specific_force(f, g_in_imu)


def broken_gravity_subtracted_in_the_imu_frame() -> None:
    g_in_imu = GravityCoord("World", "imu", [0.0, 0.0, -9.81])
    a = LinearAccelerationCoord("base", "Base", "World", "base", [0.0, 0.0, 0.0])
    # E[geo-coord-frame]: LinearAccelerationCoord.specific_force: the coordinate frame of the subject must equal the coordinate frame of the argument (expected "imu", given "base")
    a.specific_force(g_in_imu)


def broken_gravity_of_another_body() -> None:
    f = SpecificForceCoord("imu", "Base", "World", "imu", [0.1, 0.2, 9.8])
    # E[geo-body]: LinearAccelerationCoord.from_specific_force: the reference body of the argument 'gravity' must equal the reference body of the argument 'specific_force' (expected "World", given "Moon")
    LinearAccelerationCoord.from_specific_force(f, GravityCoord("Moon", "imu", [0.0, 0.0, -1.6]))


def broken_lever_arm_of_another_body() -> None:
    f = SpecificForceCoord("imu", "Base", "World", "imu", [0.1, 0.2, 9.8])
    w = AngularVelocityCoord("Base", "World", "imu", [0.0, 0.0, 0.3])
    alpha = AngularAccelerationCoord("Arm", "World", "imu", [0.0, 0.0, 0.1])
    lever = PositionCoord("base", "Base", "imu", "Base", "imu", [-0.2, 0.0, -0.1])
    # E[geo-body]: SpecificForceCoord.change_point: the body of the argument 'angular_acceleration' must equal the body of the subject (expected "Base", given "Arm")
    f.change_point(lever, w, alpha)


def correct_semantic_level() -> None:
    f = SpecificForce("imu", "Base", "World")
    # N: Revealed type is "geotypes.LinearAcceleration[Literal['imu'], Literal['Base'], Literal['World']]"
    reveal_type(LinearAcceleration.from_specific_force(f, Gravity("World")))


def broken_semantic_level() -> None:
    f = SpecificForce("imu", "Base", "World")
    # E[geo-body]: LinearAcceleration.from_specific_force: the reference body of the argument 'gravity' must equal the reference body of the argument 'specific_force' (expected "World", given "Moon")
    LinearAcceleration.from_specific_force(f, Gravity("Moon"))
