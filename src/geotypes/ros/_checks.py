"""What a ROS message must hold before it becomes a relation: tf2's rules, and sound fields.

tf2's ``BufferCore::setTransform`` ignores (with an error) a transform whose
``header.frame_id`` and ``child_frame_id`` are the same frame once a leading ``/``
is stripped, one with an empty frame, one with a NaN, and one whose quaternion's
squared norm differs from 1 by 0.01 or more (``QUATERNION_NORMALIZATION_TOLERANCE``).
The readers refuse the same, and more that would be read as something else: a
field that is not a finite number, and a stamp that is not a
``builtin_interfaces/Time`` (``sec`` an integer, ``nanosec`` an integer in [0, 10^9);
a float ``sec`` would be truncated). Each refusal is a ``RosError`` naming the
message and the field. ``in_bag`` names, in addition, the bag, topic, message
number, stamp and frames of a refused message read from a bag.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from numbers import Integral, Real
from pathlib import Path
from typing import Any, NoReturn, TypeVar

__all__ = [
    "bag_error",
    "in_bag",
    "odometry",
    "pose_stamped",
    "stamp",
    "transform_stamped",
    "twist_stamped",
    "wrench_stamped",
]

#: tf2's bound on |x² + y² + z² + w² - 1| (buffer_core.cpp).
QUATERNION_TOLERANCE = 10e-3
_NS = 1_000_000_000
_MISSING = object()
_Result = TypeVar("_Result")


def _fail(message: str) -> NoReturn:
    from geotypes.ros._messages import RosError

    raise RosError(message)


def _field(kind: str, message: Any, path: str) -> Any:
    """The field at dotted ``path`` of ``message``; a RosError if the message has none."""
    value = message
    for part in path.split("."):
        value = getattr(value, part, _MISSING)
        if value is _MISSING:
            _fail(f"{kind}: the message has no field {path} (not a {kind} message)")
    return value


def _number(kind: str, message: Any, path: str) -> float:
    value = _field(kind, message, path)
    if isinstance(value, bool) or not isinstance(value, Real) or not math.isfinite(value):
        _fail(f"{kind}: {path} must be a finite number, given {value!r}")
    return float(value)


def _vector(kind: str, message: Any, path: str) -> None:
    for axis in "xyz":
        _number(kind, message, f"{path}.{axis}")


def _unit_quaternion(kind: str, message: Any, path: str) -> None:
    x, y, z, w = (_number(kind, message, f"{path}.{part}") for part in "xyzw")
    squared = w * w + x * x + y * y + z * z
    if not abs(squared - 1.0) < QUATERNION_TOLERANCE:
        _fail(
            f"{kind}: {path} must be a unit quaternion (tf2 refuses |q|^2 off 1 by "
            f"{QUATERNION_TOLERANCE:g} or more), given (x, y, z, w) = ({x!r}, {y!r}, {z!r}, "
            f"{w!r}) of norm {math.sqrt(squared):.6g}"
        )


def _distinct_frames(kind: str, message: Any) -> None:
    """tf2's TF_SELF_TRANSFORM and TF_NO_FRAME_ID, with its leading-slash stripping."""
    frames = []
    for path in ("header.frame_id", "child_frame_id"):
        name = _field(kind, message, path)
        if not isinstance(name, str):
            _fail(f"{kind}: {path} must be a frame name (a string), given {name!r}")
        stripped = name[1:] if name.startswith("/") else name
        if not stripped:
            slash = " but for a leading /, which tf2 strips" if name else ""
            _fail(f"{kind}: {path} is empty{slash}; a relation needs the frame's name")
        frames.append(stripped)
    if frames[0] == frames[1]:
        parent, child = (_field(kind, message, p) for p in ("header.frame_id", "child_frame_id"))
        _fail(
            f"{kind}: header.frame_id {parent!r} and child_frame_id {child!r} are the same "
            "frame; a transform of a frame w.r.t. itself is refused (tf2: TF_SELF_TRANSFORM)"
        )


def stamp(kind: str, message: Any) -> int:
    """``header.stamp`` in integer nanoseconds: whole seconds, nanoseconds in [0, 10^9).

    ROS 2's ``builtin_interfaces/Time`` (``sec``, ``nanosec``) or ROS 1's (``secs``,
    ``nsecs``). ``sec`` is an int32 in the message, but any integer is exact here.
    """
    raw = _field(kind, message, "header.stamp")
    names = ("secs", "nsecs") if hasattr(raw, "secs") else ("sec", "nanosec")
    sec, nanosec = (_field(kind, message, f"header.stamp.{name}") for name in names)
    for name, value, bounded in ((names[0], sec, False), (names[1], nanosec, True)):
        if isinstance(value, bool) or not isinstance(value, Integral):
            _fail(f"{kind}: header.stamp.{name} must be an integer (a Time), given {value!r}")
        if bounded and not 0 <= int(value) < _NS:
            _fail(f"{kind}: header.stamp.{name} must be in [0, {_NS - 1}], given {int(value)}")
    return int(sec) * _NS + int(nanosec)


def transform_stamped(message: Any) -> None:
    """A ``geometry_msgs/TransformStamped`` tf2 would store."""
    kind = "TransformStamped"
    _distinct_frames(kind, message)
    _vector(kind, message, "transform.translation")
    _unit_quaternion(kind, message, "transform.rotation")


def pose_stamped(message: Any) -> None:
    """A ``geometry_msgs/PoseStamped``: a finite position, a unit orientation."""
    kind = "PoseStamped"
    _vector(kind, message, "pose.position")
    _unit_quaternion(kind, message, "pose.orientation")


def odometry(message: Any) -> None:
    """A ``nav_msgs/Odometry`` (REP 105): two distinct frames, sound pose and twist."""
    kind = "Odometry"
    _distinct_frames(kind, message)
    _vector(kind, message, "pose.pose.position")
    _unit_quaternion(kind, message, "pose.pose.orientation")
    _vector(kind, message, "twist.twist.linear")
    _vector(kind, message, "twist.twist.angular")


def twist_stamped(message: Any) -> None:
    """A ``geometry_msgs/TwistStamped`` of finite numbers."""
    _vector("TwistStamped", message, "twist.linear")
    _vector("TwistStamped", message, "twist.angular")


def wrench_stamped(message: Any) -> None:
    """A ``geometry_msgs/WrenchStamped`` of finite numbers."""
    _vector("WrenchStamped", message, "wrench.force")
    _vector("WrenchStamped", message, "wrench.torque")


def _where(message: Any) -> str:
    """The stamp and frames of a message, as far as it has them, for an error."""
    header = getattr(message, "header", None)
    raw = getattr(header, "stamp", None)
    sec, nanosec = getattr(raw, "sec", None), getattr(raw, "nanosec", None)
    try:
        shown = f"stamp {stamp('', message)}"
    except ValueError:
        shown = f"stamp sec={sec!r}, nanosec={nanosec!r}"
    parent, child = getattr(header, "frame_id", None), getattr(message, "child_frame_id", None)
    if child is not None:
        shown += f", {child!r} w.r.t. {parent!r}"
    elif parent is not None:
        shown += f", frame_id {parent!r}"
    return shown


def in_bag(
    path: str | Path,
    topic: str,
    number: int,
    message: Any,
    read: Callable[..., _Result],
    **options: Any,
) -> _Result:
    """``read(message, **options)`` of message ``number`` (from 1) of ``topic``.

    A refusal names the bag, the topic, the message's number, stamp and frames.
    """
    try:
        return read(message, **options)
    except ValueError as error:  # a RosError, or a relation's own refusal
        _fail(f"{str(path)!r}: {topic} message {number} ({_where(message)}): {error}")


@contextmanager
def bag_error(path: str | Path, what: str) -> Iterator[None]:
    """rosbags' and Python's own exceptions of a bag that cannot be read, as a RosError."""
    from geotypes.ros._messages import RosError

    try:
        yield
    except (RosError, ImportError):
        raise
    except Exception as error:  # any failure of rosbags on a corrupt or missing bag
        raise RosError(f"{str(path)!r}: cannot {what}: {type(error).__name__}: {error}") from error
