"""ROS bags read into batches of relations with their stamps (needs ``rosbags``).

``read_tf(path)``: every transform of ``/tf`` and ``/tf_static`` as one batch per
(parent, child) pair, in stamp order, with the stamps; ``.graph()`` holds the
static ones and the latest dynamic ones. ``read_odometry`` and ``read_wrenches``
read a topic of ``nav_msgs/Odometry`` or ``geometry_msgs/WrenchStamped`` as batches.
Stamps are the messages' ``header.stamp`` in integer nanoseconds. Any bag
``rosbags.highlevel.AnyReader`` opens works: ROS 2 (sqlite3 or mcap) or ROS 1.
Install with ``pip install 'geotypes-rigid[ros]'``.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Generic, TypeVar

import numpy as np
from numpy.typing import NDArray

from geotypes import Frame, PoseCoord, TwistCoord, WrenchCoord

if TYPE_CHECKING:
    from geotypes import RelationGraph
from geotypes.ros import _checks
from geotypes.ros._messages import (
    RosError,
    from_odometry,
    from_transform_stamped,
    from_wrench_stamped,
    stamp_of,
)

__all__ = [
    "Stamped",
    "TfRecord",
    "message_classes",
    "read_odometry",
    "read_tf",
    "read_wrenches",
    "write_bag",
]

Stamps = NDArray[np.int64]
_Relation = TypeVar("_Relation")


@dataclass(frozen=True)
class Stamped(Generic[_Relation]):
    """A batch of relations (one set of names, N numbers) and its N stamps (ns)."""

    relation: Any
    stamps: Stamps

    def latest(self) -> Any:
        """The element with the largest stamp."""
        return self.relation[int(np.argmax(self.stamps))]

    def at(self, stamp: int) -> Any:
        """The latest element stamped at or before ``stamp`` (no interpolation)."""
        index = int(np.searchsorted(self.stamps, stamp, side="right")) - 1
        if index < 0:
            raise RosError(
                f"no {type(self.relation).__name__}{self.relation.names} stamped at or before "
                f"{stamp} (the first is at {int(self.stamps[0])})"
            )
        return self.relation[index]


@dataclass(frozen=True)
class TfRecord:
    """The transforms of a bag: static ones (latest each) and dynamic batches by (parent, child)."""

    static: dict[tuple[str, str], PoseCoord] = field(default_factory=dict)
    dynamic: dict[tuple[str, str], Stamped[PoseCoord]] = field(default_factory=dict)

    def graph(self, at: int | None = None) -> RelationGraph:
        """A ``RelationGraph`` of the static transforms and the latest dynamic ones.

        With ``at`` (a stamp in ns), the latest dynamic transform at or before it.
        """
        from geotypes import RelationGraph

        graph = RelationGraph()
        for (parent, child), pose in self.static.items():
            graph.add(pose, static=True, source=f"/tf_static {child} in {parent}")
        for (parent, child), stamped in self.dynamic.items():
            pose = stamped.latest() if at is None else stamped.at(at)
            graph.add(pose, source=f"/tf {child} in {parent}")
        return graph


_INSTALL = "pip install 'geotypes-rigid[ros]'"


def message_classes(store: str = "ros2_humble") -> Any:
    """rosbags' message classes by type name, e.g. ``["nav_msgs/msg/Odometry"]``.

    ``store`` names a rosbags type store (``rosbags.typesys.Stores``): the
    messages of that ROS distribution, without a ROS install.
    """
    try:
        from rosbags.typesys import Stores, get_typestore
    except ImportError:
        raise ImportError(f"ROS message classes need rosbags: {_INSTALL}") from None
    return get_typestore(Stores(store)).types


def _receive_time(message: Any) -> int:
    header = getattr(message, "header", None)
    if header is not None:
        return stamp_of(message)
    transforms = getattr(message, "transforms", None)
    if transforms:
        return stamp_of(transforms[0])
    raise RosError(f"{type(message).__name__} has no header stamp: give (time, message) pairs")


def write_bag(
    path: str | Path,
    topics: dict[str, list[Any]],
    *,
    storage: str = "mcap",
    store: str = "ros2_humble",
) -> None:
    """A ROS 2 bag (``storage`` "mcap" or "sqlite3") of rosbags messages by topic.

    Each topic's list holds messages (written at their header stamp, or the
    first transform's for a ``TFMessage``) or ``(time_ns, message)`` pairs.
    """
    try:
        from rosbags.rosbag2 import StoragePlugin, Writer
        from rosbags.typesys import Stores, get_typestore
    except ImportError:
        raise ImportError(f"writing bags needs rosbags: {_INSTALL}") from None
    typestore = get_typestore(Stores(store))
    plugin = {"mcap": StoragePlugin.MCAP, "sqlite3": StoragePlugin.SQLITE3}.get(storage)
    if plugin is None:
        raise RosError(f"storage must be 'mcap' or 'sqlite3', given {storage!r}")
    with (
        _checks.bag_error(path, "write the bag"),
        Writer(Path(path), version=9, storage_plugin=plugin) as writer,
    ):
        for topic, items in topics.items():
            if not items:
                continue
            pairs = [
                item if isinstance(item, tuple) else (_receive_time(item), item) for item in items
            ]
            msgtype = pairs[0][1].__msgtype__
            connection = writer.add_connection(topic, msgtype, typestore=typestore)
            for time, message in pairs:
                writer.write(connection, int(time), typestore.serialize_cdr(message, msgtype))


def _messages(
    path: str | Path, topics: tuple[str, ...], expected: str
) -> Iterator[tuple[str, int, Any]]:
    """(topic, number on the topic from 1, message) of each message of ``topics``."""
    try:
        from rosbags.highlevel import AnyReader
        from rosbags.typesys import Stores, get_typestore
    except ImportError:
        raise ImportError("reading bags needs rosbags: pip install 'geotypes-rigid[ros]'") from None
    counts = dict.fromkeys(topics, 0)
    with (
        _checks.bag_error(path, f"read {', '.join(topics)} from the bag"),
        AnyReader([Path(path)], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader,
    ):
        connections = [c for c in reader.connections if c.topic in topics]
        if not connections:  # an empty filter would read every topic
            return
        for connection in connections:
            if connection.msgtype != expected:
                raise RosError(
                    f"{connection.topic}: the bag's messages are {connection.msgtype}, "
                    f"not {expected}"
                )
        for connection, _, raw in reader.messages(connections=connections):
            counts[connection.topic] += 1
            message = reader.deserialize(raw, connection.msgtype)
            yield connection.topic, counts[connection.topic], message


def _read_transform(transform: Any) -> tuple[PoseCoord, int]:
    return from_transform_stamped(transform), stamp_of(transform)


def _batch(kind: type[Any], singles: list[Any], stamps: list[int]) -> Stamped[Any]:
    order = np.argsort(np.array(stamps, dtype=np.int64), kind="stable")
    numbers = np.stack([np.asarray(singles[i]) for i in order])
    first = singles[0]
    return Stamped(kind(*first.names, numbers), np.array(stamps, dtype=np.int64)[order])


def read_tf(path: str | Path, *, topics: tuple[str, str] = ("/tf", "/tf_static")) -> TfRecord:
    """Every ``tf2_msgs/TFMessage`` transform of the bag, grouped by (parent, child)."""
    dynamic_topic, static_topic = topics
    static: dict[tuple[str, str], tuple[int, PoseCoord]] = {}
    dynamic: dict[tuple[str, str], tuple[list[PoseCoord], list[int]]] = {}
    for topic, number, message in _messages(path, topics, "tf2_msgs/msg/TFMessage"):
        for transform in message.transforms:
            pose, stamp = _checks.in_bag(path, topic, number, transform, _read_transform)
            pair = (pose.names[5], pose.names[2])  # (ref_body, body) = (parent, child)
            if topic == static_topic:
                if pair not in static or static[pair][0] <= stamp:
                    static[pair] = (stamp, pose)
            else:
                poses, stamps = dynamic.setdefault(pair, ([], []))
                poses.append(pose)
                stamps.append(stamp)
    both = sorted(set(static) & set(dynamic))
    if both:
        parent, child = both[0]
        raise RosError(
            f"{child!r} w.r.t. {parent!r} is on both {static_topic} and {dynamic_topic}: "
            "a transform is static or dynamic, not both"
        )
    return TfRecord(
        {pair: pose for pair, (_, pose) in static.items()},
        {pair: _batch(PoseCoord, *values) for pair, values in dynamic.items()},
    )


def _one_frame_pair(topic: str, seen: set[tuple[str, ...]]) -> None:
    if len(seen) > 1:
        pairs = ", ".join(map(str, sorted(seen)))
        raise RosError(f"{topic}: the messages name different frames ({pairs}); read them apart")


def read_odometry(
    path: str | Path,
    topic: str,
    *,
    parent: str | Frame[Any, Any] | None = None,
    child: str | Frame[Any, Any] | None = None,
) -> tuple[Stamped[PoseCoord], Stamped[TwistCoord]]:
    """(poses, twists) of a ``nav_msgs/Odometry`` topic as batches (REP 105 semantics).

    ``parent`` / ``child``, when given (frames or names), are checked against every
    message, and type the batches.
    """
    poses: list[PoseCoord] = []
    twists: list[TwistCoord] = []
    stamps: list[int] = []
    frames: set[tuple[str, ...]] = set()
    for _, number, message in _messages(path, (topic,), "nav_msgs/msg/Odometry"):
        pose, twist = _checks.in_bag(
            path, topic, number, message, from_odometry, parent=parent, child=child
        )
        poses.append(pose)
        twists.append(twist)
        stamps.append(_checks.in_bag(path, topic, number, message, stamp_of))
        frames.add(pose.names)
    if not poses:
        raise RosError(f"{topic}: no messages in {str(path)!r}")
    _one_frame_pair(topic, frames)
    return _batch(PoseCoord, poses, stamps), _batch(TwistCoord, twists, stamps)


def read_wrenches(
    path: str | Path, topic: str, *, body: str, ref_body: str, point: str | None = None
) -> Stamped[WrenchCoord]:
    """A ``geometry_msgs/WrenchStamped`` topic: a batch of wrenches on ``body`` by ``ref_body``."""
    wrenches: list[WrenchCoord] = []
    stamps: list[int] = []
    frames: set[tuple[str, ...]] = set()
    for _, number, message in _messages(path, (topic,), "geometry_msgs/msg/WrenchStamped"):
        wrench = _checks.in_bag(
            path,
            topic,
            number,
            message,
            from_wrench_stamped,
            body=body,
            ref_body=ref_body,
            point=point,
        )
        wrenches.append(wrench)
        stamps.append(_checks.in_bag(path, topic, number, message, stamp_of))
        frames.add(wrench.names)
    if not wrenches:
        raise RosError(f"{topic}: no messages in {str(path)!r}")
    _one_frame_pair(topic, frames)
    return _batch(WrenchCoord, wrenches, stamps)
