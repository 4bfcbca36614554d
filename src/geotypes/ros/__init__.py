"""ROS messages and bags as geotypes relations (duck-typed: no ROS install needed).

Messages (``geometry_msgs``, ``nav_msgs``) become relations with the messages'
documented semantics, and relations become messages of a class you give:

- ``TransformStamped`` <-> ``PoseCoord``: ``child_frame_id`` w.r.t. ``header.frame_id``;
- ``PoseStamped`` <-> ``PoseCoord`` (the caller names the frame the pose is of);
- ``Odometry`` <-> (``PoseCoord``, ``TwistCoord``), REP 105: the pose in
  ``header.frame_id``, the twist (of the child w.r.t. the parent, at the child's
  origin) in ``child_frame_id``;
- ``TwistStamped`` / ``WrenchStamped`` <-> ``TwistCoord`` / ``WrenchCoord`` in
  ``header.frame_id``, about its origin; the caller names the bodies;
- ``Imu`` <-> (``OrientationCoord``, ``AngularVelocityCoord``, ``SpecificForceCoord``),
  REP 145, in the sensor's frame; ``AccelStamped`` only with ``kind="classical"`` or
  ``kind="spatial"`` and a point (``_imu``).

Typed (``stubs/geotypes-stubs/ros``): the writers state their convention with type
variables, so mypy refuses a relation with other names in the words of the runtime's
``RosError``; the readers take the frames or names (literals, roles) expected
(``from_odometry(msg, parent=ODOM, child=BASE)``) and return relations typed with
them. ROS 1 message classes work both ways.

A tf frame ``F`` is body ``F`` with point ``F`` and orientation frame ``F``;
quaternions are the messages' ``x, y, z, w`` fields (scalar last); stamps are
integer nanoseconds. Bags (``read_tf``, ``read_odometry``, ``read_wrenches``,
``write_bag``, and ``read_temporal``: a whole bag as a ``TemporalRelationGraph``) and
``message_classes`` (rosbags' classes, no ROS install) need
``rosbags``: ``pip install 'geotypes-rigid[ros]'``.
"""

from __future__ import annotations

from geotypes.ros._bag import (
    Stamped,
    TfRecord,
    message_classes,
    read_odometry,
    read_tf,
    read_wrenches,
    write_bag,
)
from geotypes.ros._imu import (
    ImuReading,
    from_accel_stamped,
    from_imu,
    to_accel_stamped,
    to_imu,
)
from geotypes.ros._messages import (
    RosError,
    field_class,
    from_odometry,
    from_pose_stamped,
    from_transform_stamped,
    from_twist_stamped,
    from_wrench_stamped,
    stamp_of,
    to_odometry,
    to_pose_stamped,
    to_transform_stamped,
    to_twist_stamped,
    to_wrench_stamped,
)
from geotypes.ros._temporal import read_temporal

__all__ = [
    "ImuReading",
    "RosError",
    "Stamped",
    "TfRecord",
    "field_class",
    "from_accel_stamped",
    "from_imu",
    "from_odometry",
    "from_pose_stamped",
    "from_transform_stamped",
    "from_twist_stamped",
    "from_wrench_stamped",
    "message_classes",
    "read_odometry",
    "read_temporal",
    "read_tf",
    "read_wrenches",
    "stamp_of",
    "to_accel_stamped",
    "to_imu",
    "to_odometry",
    "to_pose_stamped",
    "to_transform_stamped",
    "to_twist_stamped",
    "to_wrench_stamped",
    "write_bag",
]
