"""A ROS bag into a ``TemporalRelationGraph`` in one call (needs ``rosbags``).

``/tf`` becomes one series per (parent, child), ``/tf_static`` static relations,
odometry topics a pose series (unless ``/tf`` already carries that transform) and a
twist series (REP 105: the child w.r.t. the parent, at the child's origin, in the
child's frame), twist topics twist series of the bodies the caller names. Names enter
once, at their source: with ``frames=``, a frame of the bag the caller did not name is
an error, so every later query is on names the program knows. Stamps are the messages'
``header.stamp`` in integer nanoseconds; a repeated stamp keeps its last message.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from geotypes import TemporalRelationGraph, TwistCoord
from geotypes.ros import _checks
from geotypes.ros._bag import _batch, _messages, read_odometry, read_tf
from geotypes.ros._messages import RosError, from_twist_stamped, stamp_of

__all__ = ["read_temporal"]


def _unique(relation: Any, stamps: Any) -> tuple[Any, Any]:
    """Strictly increasing stamps: of samples sharing a stamp, the last one is kept."""
    stamps = np.asarray(stamps, dtype=np.int64)
    if len(stamps) < 2 or bool(np.all(np.diff(stamps) > 0)):
        return relation, stamps
    keep = np.append(np.diff(stamps) > 0, True)
    return relation[np.flatnonzero(keep)], stamps[keep]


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


def read_temporal(
    path: str | Path,
    *,
    frames: Iterable[str] | None = None,
    odometry: Iterable[str] = (),
    twists: Mapping[str, tuple[str, str]] | None = None,
    tf_topics: tuple[str, str] = ("/tf", "/tf_static"),
    window_ns: int | None = None,
    interpolation: str | None = None,
) -> TemporalRelationGraph:
    """Every transform and velocity of a bag, as a temporal graph.

    ``frames``: the tf frames (or roles) the caller expects, each ``F`` being body
    ``F`` with point and orientation frame ``F``; any other is refused (``RosError``).
    ``odometry``: ``nav_msgs/Odometry`` topics. ``twists``: ``geometry_msgs/TwistStamped``
    topics, each with the (body, ref_body) it is the twist of (at the origin of, and in,
    ``header.frame_id``). ``interpolation`` is the law of the pose series (default
    ``"mixed"``, tf2's).
    """
    expected = None if frames is None else set(frames)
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
        singles: list[TwistCoord] = []
        times: list[int] = []
        for _, number, message in _messages(path, (topic,), "geometry_msgs/msg/TwistStamped"):
            twist = _checks.in_bag(
                path, topic, number, message, from_twist_stamped, body=body, ref_body=ref_body
            )
            _check_frames(path, expected, (twist.names[3],))
            if singles and singles[0].names != twist.names:
                raise RosError(f"{topic}: the messages name different frames; read them apart")
            singles.append(twist)
            times.append(_checks.in_bag(path, topic, number, message, stamp_of))
        if not singles:
            raise RosError(f"{topic}: no messages in {str(path)!r}")
        batch = _batch(TwistCoord, singles, times)
        relation, stamps = _unique(batch.relation, batch.stamps)
        graph.add_series(relation, stamps, source=f"{topic} twist")
    return graph
