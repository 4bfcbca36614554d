"""A ROS bag into a ``TemporalRelationGraph`` in one call (needs ``rosbags``).

``/tf`` becomes one series per (parent, child), ``/tf_static`` static relations,
odometry topics a pose series (unless ``/tf`` already carries that transform) and a
twist series (REP 105: the child w.r.t. the parent, at the child's origin, in the
child's frame), twist topics twist series of the bodies the caller names, IMU topics
(REP 145) an orientation series (when the messages carry one), an angular velocity
series and a specific force series, all in the IMU's frame. Names enter
once, at their source: with ``frames=``, a frame of the bag the caller did not name is
an error, so every later query is on names the program knows. Stamps are the messages'
``header.stamp`` in integer nanoseconds; a repeated stamp keeps its last message.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from geotypes import (
    AngularVelocityCoord,
    Frame,
    OrientationCoord,
    SpecificForceCoord,
    TemporalRelationGraph,
    TwistCoord,
)
from geotypes.ros import _checks
from geotypes.ros._bag import _batch, _messages, read_odometry, read_tf
from geotypes.ros._imu import from_imu
from geotypes.ros._messages import RosError, _name_of, from_twist_stamped, stamp_of

__all__ = ["read_temporal"]


def _unique(relation: Any, stamps: Any) -> tuple[Any, Any]:
    """Strictly increasing stamps: of samples sharing a stamp, the last one is kept."""
    stamps = np.asarray(stamps, dtype=np.int64)
    if len(stamps) < 2 or bool(np.all(np.diff(stamps) > 0)):
        return relation, stamps
    keep = np.append(np.diff(stamps) > 0, True)
    return relation[np.flatnonzero(keep)], stamps[keep]


def _frame_name(frame: object) -> str:
    name = _name_of("read_temporal", "each of frames", frame)
    if name is None:
        raise RosError("read_temporal: each of frames must be a Frame or a name, given None")
    return name


def _check_frames(path: str | Path, frames: set[str] | None, names: Iterable[str]) -> None:
    if frames is None:
        return
    unknown = sorted(set(names) - frames)
    if unknown:
        known = ", ".join(map(repr, sorted(frames)))
        raise RosError(
            f"{str(path)!r}: the bag names frames the caller did not expect: "
            f"{', '.join(map(repr, unknown))} (expected only {known})"
        )


def _read_topic(
    path: str | Path, topic: str, msgtype: str, read: Callable[..., Any], **options: Any
) -> list[tuple[int, Any]]:
    """(stamp, ``read(message, **options)``) of every message of ``topic``; a refused
    message is a RosError naming the bag, the topic and the message's number."""
    read_messages: list[tuple[int, Any]] = []
    for _, number, message in _messages(path, (topic,), msgtype):
        value = _checks.in_bag(path, topic, number, message, read, **options)
        read_messages.append((_checks.in_bag(path, topic, number, message, stamp_of), value))
    if not read_messages:
        raise RosError(f"{topic}: no messages in {str(path)!r}")
    return read_messages


def _series(topic: str, kind: type[Any], samples: list[tuple[int, Any]]) -> tuple[Any, Any]:
    """One relation's batch and strictly increasing stamps, from a topic's samples."""
    first = samples[0][1].names
    for _, relation in samples:
        if relation.names != first:
            raise RosError(
                f"{topic}: the messages name different frames ({first!r}, then "
                f"{relation.names!r}); read them apart"
            )
    batch = _batch(kind, [r for _, r in samples], [t for t, _ in samples])
    return _unique(batch.relation, batch.stamps)


#: The parts of an ImuReading, each a series of its own: (field, class, what it is, the
#: slots naming tf frames: the IMU's frame, and the orientation's reference frame).
_IMU_PARTS: tuple[tuple[str, type[Any], str, tuple[int, ...]], ...] = (
    ("orientation", OrientationCoord, "orientation", (0, 2)),
    ("angular_velocity", AngularVelocityCoord, "angular velocity", (2,)),
    ("specific_force", SpecificForceCoord, "specific force", (0, 3)),
)


def read_temporal(
    path: str | Path,
    *,
    frames: Iterable[str | Frame[Any, Any]] | None = None,
    odometry: Iterable[str] = (),
    twists: Mapping[str, tuple[str, str]] | None = None,
    imus: Mapping[str, tuple[str, str] | tuple[str, str, str]] | None = None,
    tf_topics: tuple[str, str] = ("/tf", "/tf_static"),
    window_ns: int | None = None,
    interpolation: str | None = None,
) -> TemporalRelationGraph:
    """Every transform, velocity and IMU reading of a bag, as a temporal graph.

    ``frames``: the tf frames (``Frame``, or names: literals or roles) the caller
    expects, each ``F`` being body ``F`` with point and orientation frame ``F``; any
    other is refused (``RosError``), and so is a ``Frame`` on a body of another name.
    ``odometry``: ``nav_msgs/Odometry`` topics. ``twists``: ``geometry_msgs/TwistStamped``
    topics, each with the (body, ref_body) it is the twist of (at the origin of, and in,
    ``header.frame_id``). ``imus``: ``sensor_msgs/Imu`` topics, each with the (body,
    ref_body) or (body, ref_body, ref_frame) of ``from_imu`` (REP 145: the IMU at the
    origin of ``header.frame_id`` on ``body``, w.r.t. the inertial ``ref_body``; the
    orientation w.r.t. the frame ``ref_frame``, by default the one named ``ref_body``):
    orientation, angular velocity and specific force series, each only from the messages
    that carry it (covariance[0] = -1 says one does not). ``interpolation`` is the law
    of the pose and orientation series (default ``"mixed"``, tf2's); velocities are
    linear, specific forces read at their own stamps (time.md).
    """
    expected = None if frames is None else {_frame_name(f) for f in frames}
    graph = TemporalRelationGraph(window_ns=window_ns)
    record = read_tf(path, topics=tf_topics)
    dynamic_topic, static_topic = tf_topics
    for (parent, child), pose in record.static.items():
        _check_frames(path, expected, (parent, child))
        graph.add(pose, static=True, source=f"{static_topic} {child} in {parent}")
    for (parent, child), stamped in record.dynamic.items():
        _check_frames(path, expected, (parent, child))
        relation, stamps = _unique(stamped.relation, stamped.stamps)
        graph.add_series(
            relation, stamps, interpolation, source=f"{dynamic_topic} {child} in {parent}"
        )
    for topic in odometry:
        poses, velocities = read_odometry(path, topic)
        names = poses.relation.names
        _check_frames(path, expected, (names[2], names[5]))
        if (names[5], names[2]) not in record.dynamic:  # /tf already carries the pose
            relation, stamps = _unique(poses.relation, poses.stamps)
            graph.add_series(relation, stamps, interpolation, source=f"{topic} pose")
        relation, stamps = _unique(velocities.relation, velocities.stamps)
        graph.add_series(relation, stamps, source=f"{topic} twist (REP 105)")
    for topic, (body, ref_body) in (twists or {}).items():
        samples = _read_topic(
            path, topic, "geometry_msgs/msg/TwistStamped", from_twist_stamped,
            body=body, ref_body=ref_body,
        )  # fmt: skip
        relation, stamps = _series(topic, TwistCoord, samples)
        _check_frames(path, expected, (relation.names[3],))
        graph.add_series(relation, stamps, source=f"{topic} twist")
    for topic, (body, ref_body, *ref_frame) in (imus or {}).items():
        readings = _read_topic(
            path, topic, "sensor_msgs/msg/Imu", from_imu,
            body=body, ref_body=ref_body, ref_frame=ref_frame[0] if ref_frame else None,
        )  # fmt: skip
        for field, kind, what, frames_at in _IMU_PARTS:
            present = [(t, getattr(r, field)) for t, r in readings if getattr(r, field) is not None]
            if not present:
                continue
            relation, stamps = _series(topic, kind, present)
            _check_frames(path, expected, (relation.names[i] for i in frames_at))
            law = interpolation if kind is OrientationCoord else None
            graph.add_series(relation, stamps, law, source=f"{topic} {what} (REP 145)")
    return graph
