"""IMU and acceleration messages as relations (REP 145, dynamics.md), duck-typed.

``sensor_msgs/Imu`` (REP 145): every vector is expressed in the sensor's frame
``header.frame_id``; the accelerometer reads the specific force f = a - g (at
rest, z up: +9.81 along z), not the acceleration; the gyroscope the angular
velocity of the body carrying the IMU w.r.t. the inertial body; the orientation,
when present, is the sensor's frame w.r.t. a world frame the message does not
name (the caller's ``ref_frame``, by default the inertial body's name, as a tf
frame). An element whose covariance starts with -1 is absent (sensor_msgs/Imu).

``geometry_msgs/Accel(Stamped)`` says neither which acceleration its linear part
is (the classical acceleration of a point, or the linear part of a spatial one)
nor of which point: reading one needs ``kind="classical"`` or ``kind="spatial"``
and a ``point``.
"""

from __future__ import annotations

from typing import Any, Literal, NamedTuple, overload

import numpy as np

from geotypes import (
    AngularAccelerationCoord,
    AngularVelocityCoord,
    LinearAccelerationCoord,
    OrientationCoord,
    SpatialAccelerationCoord,
    SpecificForceCoord,
)
from geotypes.ros._messages import (
    RosError,
    _frame,
    _header,
    _make,
    _quaternion_xyzw,
    _single,
    _twist_message,
    _vector,
    _xyz,
    _xyzw,
    field_class,
)

__all__ = ["ImuReading", "from_accel_stamped", "from_imu", "to_accel_stamped", "to_imu"]

# Generated constructors: called through untyped aliases, as in _messages.
_Orientation: Any = OrientationCoord
_AngularVelocity: Any = AngularVelocityCoord
_SpecificForce: Any = SpecificForceCoord
_Linear: Any = LinearAccelerationCoord
_Angular: Any = AngularAccelerationCoord
_Spatial: Any = SpatialAccelerationCoord

#: The kinds of acceleration an Accel message's linear part may be.
KINDS = ("classical", "spatial")


class ImuReading(NamedTuple):
    """What one ``sensor_msgs/Imu`` says, as relations (None: the message has no estimate)."""

    orientation: OrientationCoord | None
    angular_velocity: AngularVelocityCoord | None
    specific_force: SpecificForceCoord | None


def _present(msg: Any, field: str) -> bool:
    covariance = getattr(msg, field, None)
    return covariance is None or len(covariance) == 0 or float(covariance[0]) != -1.0


def from_imu(
    msg: Any, *, body: str, ref_body: str, ref_frame: str | None = None, frame: str | None = None
) -> ImuReading:
    """REP 145: the IMU at point ``header.frame_id`` of ``body`` w.r.t. the inertial ``ref_body``.

    ``OrientationCoord([imu]|body w.r.t. [ref_frame]|ref_body)``,
    ``AngularVelocityCoord(body, ref_body, [imu])`` and
    ``SpecificForceCoord(imu|body, ref_body, [imu])``; ``frame``, when given, is
    checked against ``header.frame_id``.
    """
    imu = _frame("Imu", msg.header.frame_id, "header.frame_id", frame)
    world = _frame("Imu", ref_body if ref_frame is None else ref_frame, "ref_frame")
    orientation = None
    quaternion = _quaternion_xyzw(msg.orientation)
    if _present(msg, "orientation_covariance") and any(quaternion):
        orientation = _Orientation.from_quaternion_xyzw(
            imu, body, world, ref_body, world, quaternion
        )
    angular = None
    if _present(msg, "angular_velocity_covariance"):
        angular = _AngularVelocity(body, ref_body, imu, _vector(msg.angular_velocity))
    force = None
    if _present(msg, "linear_acceleration_covariance"):
        force = _SpecificForce(imu, body, ref_body, imu, _vector(msg.linear_acceleration))
    return ImuReading(orientation, angular, force)


def to_imu(
    cls: type[Any],
    *,
    angular_velocity: AngularVelocityCoord,
    specific_force: SpecificForceCoord,
    orientation: OrientationCoord | None = None,
    stamp: int = 0,
) -> Any:
    """A ``sensor_msgs/Imu`` of class ``cls`` (REP 145): frame_id = the IMU's point, in
    whose frame every vector is expressed; no orientation: covariance[0] = -1."""
    imu, body, ref_body, coord = specific_force.names
    if coord != imu:
        raise RosError(
            f"Imu: the specific force must be at the origin of the frame it is expressed in "
            f"(REP 145); its point is {imu!r}, its coordinate frame {coord!r}"
        )
    if angular_velocity.names != (body, ref_body, imu):
        raise RosError(
            f"Imu: the angular velocity must be of {body!r} w.r.t. {ref_body!r} in [{imu!r}], "
            f"as the specific force; given {angular_velocity.names!r}"
        )
    if orientation is not None:
        frame, o_body, _, o_ref_body, _ = orientation.names
        if (frame, o_body, o_ref_body) != (imu, body, ref_body):
            raise RosError(
                f"Imu: the orientation must be of [{imu!r}]|{body!r} w.r.t. a frame of "
                f"{ref_body!r}; given {orientation.names!r}"
            )
    force = _single("Imu", specific_force)  # type: ignore[arg-type]
    omega = _single("Imu", angular_velocity)  # type: ignore[arg-type]
    if orientation is None:
        quaternion = np.array([0.0, 0.0, 0.0, 1.0])
        orientation_covariance = np.zeros(9)
        orientation_covariance[0] = -1.0
    else:
        _single("Imu", orientation)  # type: ignore[arg-type]
        quaternion = np.asarray(orientation.as_quaternion_xyzw())  # type: ignore[attr-defined]
        orientation_covariance = np.zeros(9)
    return _make(
        cls,
        header=_header(cls, imu, stamp),
        orientation=_xyzw(field_class(cls, "orientation"), quaternion),
        orientation_covariance=orientation_covariance,
        angular_velocity=_xyz(field_class(cls, "angular_velocity"), omega),
        angular_velocity_covariance=np.zeros(9),
        linear_acceleration=_xyz(field_class(cls, "linear_acceleration"), force),
        linear_acceleration_covariance=np.zeros(9),
    )


@overload
def from_accel_stamped(
    msg: Any, *, kind: Literal["classical"], point: str, body: str, ref_body: str
) -> tuple[LinearAccelerationCoord, AngularAccelerationCoord]: ...
@overload
def from_accel_stamped(
    msg: Any, *, kind: Literal["spatial"], point: str, body: str, ref_body: str
) -> SpatialAccelerationCoord: ...
def from_accel_stamped(
    msg: Any, *, kind: str | None = None, point: str | None = None, body: str, ref_body: str
) -> Any:
    """An ``AccelStamped`` (in ``header.frame_id``) as the acceleration ``kind`` says.

    ``kind="classical"``: (``LinearAccelerationCoord`` of ``point``|body,
    ``AngularAccelerationCoord``); ``kind="spatial"``: a ``SpatialAccelerationCoord``
    at ``point`` ([linear; angular]). The message defines neither: both are required.
    """
    frame = _frame("AccelStamped", msg.header.frame_id, "header.frame_id")
    if kind not in KINDS or not isinstance(point, str) or not point:
        raise RosError(
            "AccelStamped: the message says neither whether its linear part is the classical "
            "acceleration of a point or the linear part of a spatial acceleration, nor of "
            f"which point: give kind='classical' or kind='spatial' and point=...; given "
            f"kind={kind!r}, point={point!r}"
        )
    linear, angular = _vector(msg.accel.linear), _vector(msg.accel.angular)
    if kind == "spatial":
        return _Spatial(point, body, ref_body, frame, [*linear, *angular])
    return (
        _Linear(point, body, ref_body, frame, linear),
        _Angular(body, ref_body, frame, angular),
    )


def to_accel_stamped(
    acceleration: SpatialAccelerationCoord
    | tuple[LinearAccelerationCoord, AngularAccelerationCoord],
    cls: type[Any],
    *,
    stamp: int = 0,
) -> Any:
    """An ``AccelStamped`` of class ``cls`` in the relation's coordinate frame. The message
    keeps neither the kind nor the point: the reader gives them again."""
    if isinstance(acceleration, tuple):
        linear, angular = acceleration
        frame = linear.names[-1]
        if angular.names != (*linear.names[1:3], frame):
            raise RosError(
                "AccelStamped: the angular acceleration must be of the same bodies in the "
                f"same frame as the linear one; given {linear.names!r} and {angular.names!r}"
            )
        numbers = np.concatenate(
            (_single("AccelStamped", linear), _single("AccelStamped", angular))  # type: ignore[arg-type]
        )
    else:
        frame = acceleration.names[-1]
        numbers = _single("AccelStamped", acceleration)  # type: ignore[arg-type]
    return _make(
        cls,
        header=_header(cls, frame, stamp),
        accel=_twist_message(field_class(cls, "accel"), numbers),
    )
