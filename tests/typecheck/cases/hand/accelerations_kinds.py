"""Accelerations (dynamics.md): the kind errors teach the conversions, and the inverse of
a classical acceleration says why it needs the velocities (the Coriolis term)."""

from typing_extensions import reveal_type

from geotypes import (
    AngularAccelerationCoord,
    AngularVelocityCoord,
    LinearAcceleration,
    LinearAccelerationCoord,
    LinearVelocityCoord,
    SpatialAccelerationCoord,
    SpecificForceCoord,
    TwistCoord,
)


def correct_spatial_to_classical_and_back() -> None:
    spatial = SpatialAccelerationCoord("e", "C", "D", "r", [0.5, 0.4, 0.6, 0.2, 0.1, 0.3])
    twist = TwistCoord("e", "C", "D", "r", [0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    classical = spatial.classical(twist)
    # N: Revealed type is "geotypes.LinearAccelerationCoord[Literal['e'], Literal['C'], Literal['D'], Literal['r']]"
    reveal_type(classical)
    # N: Revealed type is "geotypes.SpatialAccelerationCoord[Literal['e'], Literal['C'], Literal['D'], Literal['r']]"
    reveal_type(SpatialAccelerationCoord.from_classical(classical, spatial.angular(), twist))


def broken_spatial_where_classical_is_expected() -> None:
    spatial = SpatialAccelerationCoord("e", "D", "E", "r", [0.5, 0.4, 0.6, 0.2, 0.1, 0.3])
    a = LinearAccelerationCoord("e", "C", "D", "r", [0.5, 0.4, 0.6])
    w = AngularVelocityCoord("D", "E", "r", [0.7, 0.8, 0.9])
    v = LinearVelocityCoord("e", "C", "D", "r", [0.4, 0.5, 0.6])
    # E[geo-kind]: LinearAccelerationCoord.compose: the argument 'other' must be a LinearAccelerationCoord, given SpatialAccelerationCoord
    # N: hint: a SpatialAccelerationCoord is not a LinearAccelerationCoord: SpatialAccelerationCoord.classical(twist) gives one
    # N: hint: SpatialAccelerationCoord.from_classical(linear, angular, twist) converts the other way round
    a.compose(spatial, w, v)


def broken_classical_where_spatial_is_expected() -> None:
    spatial = SpatialAccelerationCoord("e", "C", "D", "r", [0.5, 0.4, 0.6, 0.2, 0.1, 0.3])
    a = LinearAccelerationCoord("e", "D", "E", "r", [0.5, 0.4, 0.6])
    other = TwistCoord("e", "D", "E", "r", [0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    twist = TwistCoord("e", "C", "D", "r", [0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    # E[geo-kind]: SpatialAccelerationCoord.compose: the argument 'other' must be a SpatialAccelerationCoord, given LinearAccelerationCoord
    # N: hint: a LinearAccelerationCoord is not a SpatialAccelerationCoord: SpatialAccelerationCoord.from_classical(linear, angular, twist) builds one from it
    # N: hint: SpatialAccelerationCoord.classical(twist) converts the other way round
    spatial.compose(a, other, twist)


def broken_acceleration_where_specific_force_is_expected() -> None:
    a = LinearAccelerationCoord("imu", "Base", "World", "imu", [0.5, 0.4, 0.6])
    w = AngularVelocityCoord("Base", "World", "imu", [0.7, 0.8, 0.9])
    alpha = AngularAccelerationCoord("Base", "World", "imu", [0.2, 0.1, 0.3])
    f = SpecificForceCoord("imu", "Base", "World", "imu", [0.1, 0.2, 9.8])
    # E[geo-kind]: SpecificForceCoord.change_point: the argument 'position' must be a PositionCoord, given LinearAccelerationCoord
    f.change_point(a, w, alpha)
    # E[geo-kind]: LinearAccelerationCoord.from_specific_force: the argument 'specific_force' must be a SpecificForceCoord, given LinearAccelerationCoord
    # N: hint: a LinearAccelerationCoord is not a SpecificForceCoord: LinearAccelerationCoord.specific_force(gravity) gives one
    # N: hint: LinearAccelerationCoord.from_specific_force(specific_force, gravity) converts the other way round
    # E[geo-kind]: LinearAccelerationCoord.from_specific_force: the argument 'gravity' must be a GravityCoord, given LinearAccelerationCoord
    LinearAccelerationCoord.from_specific_force(a, a)


def static_no_linear_part() -> None:
    spatial = SpatialAccelerationCoord("e", "C", "D", "r", [0.5, 0.4, 0.6, 0.2, 0.1, 0.3])
    # E[attr-defined]: "SpatialAccelerationCoord[Literal['e'], Literal['C'], Literal['D'], Literal['r']]" has no attribute "linear"
    spatial.linear()


def broken_inverse_without_velocities() -> None:
    a = LinearAccelerationCoord("e", "C", "D", "r", [0.5, 0.4, 0.6])
    # E[geo-kind]: LinearAccelerationCoord.inverse: the inverse of a classical acceleration is not its negation: it needs the angular velocity of the body w.r.t. the reference body and the velocity of the point (the Coriolis term 2 w x v): inverse(angular_velocity, velocity)
    a.inverse()


def broken_inverse_with_one_velocity() -> None:
    a = LinearAccelerationCoord("e", "C", "D", "r", [0.5, 0.4, 0.6])
    w = AngularVelocityCoord("C", "D", "r", [0.7, 0.8, 0.9])
    # E[geo-kind]: LinearAccelerationCoord.inverse: the inverse of a classical acceleration is not its negation: it needs the angular velocity of the body w.r.t. the reference body and the velocity of the point (the Coriolis term 2 w x v): inverse(angular_velocity, velocity)
    a.inverse(w)


def broken_semantic_inverse_without_velocities() -> None:
    # E[geo-kind]: LinearAcceleration.inverse: the inverse of a classical acceleration is not its negation: it needs the angular velocity of the body w.r.t. the reference body and the velocity of the point (the Coriolis term 2 w x v): inverse(angular_velocity, velocity)
    LinearAcceleration("e", "C", "D").inverse()


def correct_inverse_with_velocities() -> None:
    a = LinearAccelerationCoord("e", "C", "D", "r", [0.5, 0.4, 0.6])
    w = AngularVelocityCoord("C", "D", "r", [0.7, 0.8, 0.9])
    v = LinearVelocityCoord("e", "C", "D", "r", [0.4, 0.5, 0.6])
    # N: Revealed type is "geotypes.LinearAccelerationCoord[Literal['e'], Literal['D'], Literal['C'], Literal['r']]"
    reveal_type(a.inverse(w, v))
