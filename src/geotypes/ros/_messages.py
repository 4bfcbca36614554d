"""ROS messages to and from relations, duck-typed: rclpy messages and rosbags' classes alike.

The conventions are the messages' own (geometry_msgs, nav_msgs, REP 103 and 105):

- a tf frame ``F`` is body ``F`` with point ``F`` (its origin) and orientation
  frame ``F`` (its axes), as in ``geotypes.urdf``;
- ``TransformStamped``: the pose of ``child_frame_id`` w.r.t. ``header.frame_id``,
  expressed in ``header.frame_id``; the rotation is a quaternion with fields
  ``x, y, z, w`` (scalar last), read as Hamilton and active;
- ``PoseStamped``: the pose of a frame the message does not name (the caller's
  ``child``) w.r.t. ``header.frame_id``, in ``header.frame_id``;
- ``Odometry`` (REP 105, nav_msgs/Odometry): the pose of ``child_frame_id``
  w.r.t. ``header.frame_id`` in ``header.frame_id``, and the twist of
  ``child_frame_id`` w.r.t. ``header.frame_id``, at the origin of
  ``child_frame_id``, *expressed in* ``child_frame_id``;
- ``TwistStamped`` and ``WrenchStamped``: vectors expressed in
  ``header.frame_id``, about its origin (a wrench's torque, a twist's linear
  velocity); the bodies are the caller's to name (``body``, ``ref_body``).

Stamps are integer nanoseconds (``sec * 10**9 + nanosec``), exact.
The reverse functions build messages of a given class: ``cls`` is the message
class (e.g. ``typestore.types["geometry_msgs/msg/TransformStamped"]`` of rosbags,
or ``geometry_msgs.msg.TransformStamped`` of rclpy); the classes of its fields
are found from it. ROS 1 classes work both ways (rosbags' ROS 1 type store, whose
``Header`` has a ``seq``, written 0); rospy's stamps (``secs``/``nsecs``) are read.

Names enter once, at their source, typed (semantics.md, third edition): the
writers state their convention in their signatures with type variables (the
typed interface, ``stubs/geotypes-stubs/ros``), so mypy refuses a relation with
other names; run, the same equalities are checked by ``geotypes.checked`` on the
same signatures (``_CONVENTIONS``), raising ``RosError`` with the plugin's text
and code. The readers take the frames (``Frame``) or names (literals or roles)
the caller expects, refuse a message naming others, and return relations typed
with them.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable
from dataclasses import fields, is_dataclass
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from geotypes import Frame, PoseCoord, SemanticError, TwistCoord, WrenchCoord, checked
from geotypes.ros import _checks

# The classes' constructors and representation methods are generated from the rules
# table at import time; their typed interface is the stub package, which this module's
# own type check does not read. Calls go through these untyped aliases.
_Pose: Any = PoseCoord
_Twist: Any = TwistCoord
_Wrench: Any = WrenchCoord

__all__ = [
    "RosError",
    "from_odometry",
    "from_pose_stamped",
    "from_transform_stamped",
    "from_twist_stamped",
    "from_wrench_stamped",
    "stamp_of",
    "to_odometry",
    "to_pose_stamped",
    "to_transform_stamped",
    "to_twist_stamped",
    "to_wrench_stamped",
]

Array = NDArray[np.float64]
_NS = 1_000_000_000


class RosError(SemanticError):
    """A message that does not fit a relation, or a relation that does not fit a message.

    A ``ValueError`` and a ``SemanticError``: a relation whose names break a writer's
    convention carries the plugin's code (``geo-point``, ...) and text; any other
    misfit the code ``geo-name``.
    """

    def __init__(
        self,
        message: str,
        *,
        code: str = "geo-name",
        operation: str = "geotypes.ros",
        expected: str | None = None,
        given: str | None = None,
    ) -> None:
        super().__init__(message, code=code, operation=operation, expected=expected, given=given)


# ------------------------------------------------------------------ conventions

_Child = TypeVar("_Child", bound=str)
_Parent = TypeVar("_Parent", bound=str)
_FrameId = TypeVar("_FrameId", bound=str)


class _Conventions:
    """The writers' conventions as signatures, checked by ``geotypes.checked`` exactly
    as the plugin checks the typed interface's (the same labels, text and codes)."""

    def __init__(self) -> None:
        self.checks: dict[str, Callable[..., None]] = {}

    def add(self, check: Callable[..., None]) -> None:
        label = check.__name__.removeprefix("_")
        check.__qualname__ = label  # messages name the writer, as mypy does
        self.checks[label] = checked(check)

    def check(self, label: str, *relations: object) -> None:
        try:
            self.checks[label](*relations)
        except SemanticError as error:
            raise RosError(
                str(error),
                code=error.code,
                operation=error.operation,
                expected=error.expected,
                given=error.given,
            ) from None


_CONVENTIONS = _Conventions()

if not TYPE_CHECKING:  # annotations over the runtime classes (their typed twins: the stubs)

    @_CONVENTIONS.add
    def _to_transform_stamped(
        pose: PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent],
    ) -> None: ...

    @_CONVENTIONS.add
    def _to_pose_stamped(
        pose: PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent],
    ) -> None: ...

    @_CONVENTIONS.add
    def _to_odometry(
        pose: PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent],
        twist: TwistCoord[_Child, _Child, _Parent, _Child],
    ) -> None: ...

    @_CONVENTIONS.add
    def _to_twist_stamped(twist: TwistCoord[_FrameId, Any, Any, _FrameId]) -> None: ...

    @_CONVENTIONS.add
    def _to_wrench_stamped(wrench: WrenchCoord[_FrameId, Any, Any, _FrameId]) -> None: ...


def _name_of(kind: str, what: str, value: object) -> str | None:
    """The name the caller expects: a frame's (its body must be the same name: a tf
    frame is one name for its origin, axes and body), a name, or None."""
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, Frame):
        if value.body != value.name:
            raise RosError(
                f"{kind}: {what} must be a tf frame (one name for its origin, axes and body), "
                f"given {value!r}"
            )
        name: str = value.name
        return name
    raise RosError(f"{kind}: {what} must be a Frame or a name, given {type(value).__name__}")


# ------------------------------------------------------------------ reading


def stamp_of(msg: Any) -> int:
    """The message's ``header.stamp`` in integer nanoseconds."""
    return _checks.stamp(_kind(msg), msg)


def _kind(msg: Any) -> str:
    """The message's type name for errors: ``TransformStamped`` (rosbags' or rclpy's)."""
    return str(getattr(type(msg), "__msgtype__", type(msg).__name__)).rsplit("/", 1)[-1]


def _vector(v: Any) -> list[float]:
    return [float(v.x), float(v.y), float(v.z)]


def _quaternion_xyzw(q: Any) -> list[float]:
    return [float(q.x), float(q.y), float(q.z), float(q.w)]


def _frame(kind: str, name: object, what: str, expected: str | None = None) -> str:
    """The frame name of a message field, checked against the name the caller expects."""
    if not isinstance(name, str) or not name:
        raise RosError(f"{kind}: {what} is empty; a relation needs the frame's name")
    if expected is not None and name != expected:
        raise RosError(f"{kind}: {what} is {name!r}, expected {expected!r}")
    return name


def _pose(child: str, parent: str, quaternion: list[float], translation: list[float]) -> PoseCoord:
    pose: PoseCoord = _Pose.from_quaternion_xyzw_translation(
        child, child, child, parent, parent, parent, parent, quaternion, translation
    )
    return pose


def from_transform_stamped(
    msg: Any,
    *,
    parent: str | Frame[Any, Any] | None = None,
    child: str | Frame[Any, Any] | None = None,
) -> PoseCoord:
    """The pose of ``child_frame_id`` w.r.t. ``header.frame_id``, in ``header.frame_id``.

    ``parent`` / ``child``, when given, are the frames (or names) the caller expects:
    a message naming others is an error, and the names are typed as given.
    """
    _checks.transform_stamped(msg)
    kind = "TransformStamped"
    parent = _frame(kind, msg.header.frame_id, "header.frame_id", _name_of(kind, "parent", parent))
    child = _frame(kind, msg.child_frame_id, "child_frame_id", _name_of(kind, "child", child))
    transform = msg.transform
    return _pose(
        child, parent, _quaternion_xyzw(transform.rotation), _vector(transform.translation)
    )


def from_pose_stamped(
    msg: Any, *, child: str | Frame[Any, Any], parent: str | Frame[Any, Any] | None = None
) -> PoseCoord:
    """The pose of frame ``child`` (the caller's) w.r.t. ``header.frame_id``, in it."""
    _checks.pose_stamped(msg)
    kind = "PoseStamped"
    parent = _frame(kind, msg.header.frame_id, "header.frame_id", _name_of(kind, "parent", parent))
    child = _frame(kind, _name_of(kind, "child", child), "child")
    pose = msg.pose
    return _pose(child, parent, _quaternion_xyzw(pose.orientation), _vector(pose.position))


def from_odometry(
    msg: Any,
    *,
    parent: str | Frame[Any, Any] | None = None,
    child: str | Frame[Any, Any] | None = None,
) -> tuple[PoseCoord, TwistCoord]:
    """REP 105: (pose of child w.r.t. parent in parent, twist of child w.r.t. parent in child).

    parent = ``header.frame_id`` (e.g. odom), child = ``child_frame_id`` (e.g.
    base_link); the twist is at the child's origin. ``parent`` / ``child``, when
    given (frames or names), are checked against the message.
    """
    _checks.odometry(msg)
    kind = "Odometry"
    parent = _frame(kind, msg.header.frame_id, "header.frame_id", _name_of(kind, "parent", parent))
    child = _frame(kind, msg.child_frame_id, "child_frame_id", _name_of(kind, "child", child))
    pose = msg.pose.pose
    twist = msg.twist.twist
    return (
        _pose(child, parent, _quaternion_xyzw(pose.orientation), _vector(pose.position)),
        _Twist(
            child,
            child,
            parent,
            child,
            linear=_vector(twist.linear),
            angular=_vector(twist.angular),
        ),
    )


def from_twist_stamped(
    msg: Any,
    *,
    body: str,
    ref_body: str,
    point: str | None = None,
    frame: str | Frame[Any, Any] | None = None,
) -> TwistCoord:
    """The twist of ``body`` w.r.t. ``ref_body`` in ``header.frame_id``.

    At the origin of ``header.frame_id`` unless ``point`` names another point;
    ``frame``, when given, is checked against ``header.frame_id``.
    """
    _checks.twist_stamped(msg)
    expected = _name_of("TwistStamped", "frame", frame)
    frame = _frame("TwistStamped", msg.header.frame_id, "header.frame_id", expected)
    twist = msg.twist
    result: TwistCoord = _Twist(
        frame if point is None else point,
        body,
        ref_body,
        frame,
        linear=_vector(twist.linear),
        angular=_vector(twist.angular),
    )
    return result


def from_wrench_stamped(
    msg: Any,
    *,
    body: str,
    ref_body: str,
    point: str | None = None,
    frame: str | Frame[Any, Any] | None = None,
) -> WrenchCoord:
    """The wrench on ``body`` applied by ``ref_body``, in ``header.frame_id``.

    The torque is about the origin of ``header.frame_id`` (a force-torque
    sensor's measuring frame) unless ``point`` names another point; ``frame``,
    when given, is checked against ``header.frame_id``.
    """
    _checks.wrench_stamped(msg)
    expected = _name_of("WrenchStamped", "frame", frame)
    frame = _frame("WrenchStamped", msg.header.frame_id, "header.frame_id", expected)
    wrench = msg.wrench
    wrenched: WrenchCoord = _Wrench(
        frame if point is None else point,
        body,
        ref_body,
        frame,
        force=_vector(wrench.force),
        torque=_vector(wrench.torque),
    )
    return wrenched


# ------------------------------------------------------------------ building


def field_class(cls: type[Any], name: str) -> type[Any]:
    """The message class of field ``name`` of message class ``cls`` (rosbags or rclpy)."""
    if is_dataclass(cls):  # rosbags: the field's type is a class name in the same module
        for item in fields(cls):
            if item.name == name:
                found = getattr(sys.modules[cls.__module__], str(item.type), None)
                if isinstance(found, type):
                    return found
        raise RosError(f"{cls.__name__} has no message field {name!r}")
    types = getattr(cls, "get_fields_and_field_types", None)
    if types is None:
        raise RosError(f"{cls.__name__} is not a ROS message class (neither rosbags' nor rclpy's)")
    spelled: str = types()[name]  # e.g. "std_msgs/Header"
    package, _, type_name = spelled.rpartition("/")
    package = package.split("/")[0]
    module = importlib.import_module(f"{package}.msg")
    found_class: type[Any] = getattr(module, type_name)
    return found_class


def _make(cls: type[Any], **values: Any) -> Any:
    return cls(**values)


def _nested(cls: type[Any], name: str, build: Callable[[type[Any]], Any]) -> Any:
    return build(field_class(cls, name))


def _field_names(cls: type[Any]) -> tuple[str, ...]:
    """The message fields of a class: rosbags' dataclasses or rclpy's classes."""
    if is_dataclass(cls):
        return tuple(item.name for item in fields(cls) if not item.name.startswith("__"))
    types = getattr(cls, "get_fields_and_field_types", None)
    if types is not None:
        return tuple(types())
    return tuple(getattr(cls, "__slots__", ()))


def _header(cls: type[Any], frame_id: str, stamp: int) -> Any:
    header_cls = field_class(cls, "header")
    time_cls = field_class(header_cls, "stamp")
    sec, nanosec = divmod(int(stamp), _NS)
    time = _make(time_cls, sec=sec, nanosec=nanosec)
    extra = {"seq": 0} if "seq" in _field_names(header_cls) else {}  # a ROS 1 header
    return _make(header_cls, **extra, stamp=time, frame_id=frame_id)


def _xyz(cls: type[Any], v: Array) -> Any:
    return _make(cls, x=float(v[0]), y=float(v[1]), z=float(v[2]))


def _xyzw(cls: type[Any], q: Array) -> Any:
    return _make(cls, x=float(q[0]), y=float(q[1]), z=float(q[2]), w=float(q[3]))


def _tf_frames(kind: str, pose: PoseCoord) -> tuple[str, str]:
    """(child, parent) of a pose between two tf frames, each one name for point, frame, body."""
    point, frame, body, ref_point, ref_frame, ref_body, _ = pose.names
    if not point == frame == body or not ref_point == ref_frame == ref_body:
        raise RosError(
            f"{kind}: a tf frame is one name for its origin, axes and body; the pose's are "
            f"({point!r}, [{frame!r}]) | {body!r} w.r.t. ({ref_point!r}, [{ref_frame!r}]) | "
            f"{ref_body!r}"
        )
    return body, ref_body


def _single(kind: str, relation: PoseCoord | TwistCoord | WrenchCoord) -> Array:
    numbers: Array = np.asarray(relation)
    if relation.batch_shape:
        raise RosError(
            f"{kind}: one message holds one relation, given a batch of shape "
            f"{relation.batch_shape} (build one message per element)"
        )
    return numbers


def _pose_parts(kind: str, pose: PoseCoord) -> tuple[Array, Array]:
    _single(kind, pose)
    generated: Any = pose
    q, p = generated.as_quaternion_xyzw_translation()
    return q, p


def to_transform_stamped(pose: PoseCoord, cls: type[Any], *, stamp: int = 0) -> Any:
    """A ``TransformStamped`` of class ``cls``: child w.r.t. parent, stamp in nanoseconds."""
    _CONVENTIONS.check("to_transform_stamped", pose)
    child, parent = _tf_frames("TransformStamped", pose)
    q, p = _pose_parts("TransformStamped", pose)
    transform_cls = field_class(cls, "transform")
    transform = _make(
        transform_cls,
        translation=_xyz(field_class(transform_cls, "translation"), p),
        rotation=_xyzw(field_class(transform_cls, "rotation"), q),
    )
    return _make(cls, header=_header(cls, parent, stamp), child_frame_id=child, transform=transform)


def _pose_message(cls: type[Any], q: Array, p: Array) -> Any:
    return _make(
        cls,
        position=_nested(cls, "position", lambda c: _xyz(c, p)),
        orientation=_nested(cls, "orientation", lambda c: _xyzw(c, q)),
    )


def to_pose_stamped(pose: PoseCoord, cls: type[Any], *, stamp: int = 0) -> Any:
    """A ``PoseStamped`` of class ``cls`` (the child's name is not in the message)."""
    _CONVENTIONS.check("to_pose_stamped", pose)
    _, parent = _tf_frames("PoseStamped", pose)
    q, p = _pose_parts("PoseStamped", pose)
    return _make(
        cls,
        header=_header(cls, parent, stamp),
        pose=_pose_message(field_class(cls, "pose"), q, p),
    )


def _twist_message(cls: type[Any], numbers: Array) -> Any:
    """A message of a linear and an angular 3-vector (``Twist``, ``Accel``) from [l; a]."""
    return _make(
        cls,
        linear=_xyz(field_class(cls, "linear"), numbers[:3]),
        angular=_xyz(field_class(cls, "angular"), numbers[3:]),
    )


def _covariance(kind: str, value: ArrayLike | None) -> Array:
    if value is None:
        return np.zeros(36)
    covariance = np.array(value, dtype=np.float64)
    if covariance.shape not in ((36,), (6, 6)):
        raise RosError(
            f"{kind}: a covariance is 36 numbers (row-major 6x6), given {covariance.shape}"
        )
    return covariance.reshape(36)


def to_odometry(
    pose: PoseCoord,
    twist: TwistCoord,
    cls: type[Any],
    *,
    stamp: int = 0,
    pose_covariance: ArrayLike | None = None,
    twist_covariance: ArrayLike | None = None,
) -> Any:
    """An ``Odometry`` of class ``cls`` from REP 105's pose and twist.

    The twist must be of the pose's child w.r.t. its parent, at the child's
    origin, in the child's frame: anything else is an error, never a message
    with other semantics (the plugin refuses it statically with the same text).
    """
    _CONVENTIONS.check("to_odometry", pose, twist)
    child, parent = _tf_frames("Odometry", pose)
    expected = (child, child, parent, child)
    if twist.names != expected:
        raise RosError(
            "Odometry (REP 105): the twist must be of child_frame_id w.r.t. header.frame_id, at "
            f"the child's origin, in the child's frame: TwistCoord{expected}, given "
            f"TwistCoord{twist.names}"
        )
    q, p = _pose_parts("Odometry", pose)
    numbers = _single("Odometry", twist)
    pose_cls = field_class(cls, "pose")
    twist_cls = field_class(cls, "twist")
    return _make(
        cls,
        header=_header(cls, parent, stamp),
        child_frame_id=child,
        pose=_make(
            pose_cls,
            pose=_pose_message(field_class(pose_cls, "pose"), q, p),
            covariance=_covariance("Odometry pose", pose_covariance),
        ),
        twist=_make(
            twist_cls,
            twist=_twist_message(field_class(twist_cls, "twist"), numbers),
            covariance=_covariance("Odometry twist", twist_covariance),
        ),
    )


def _at_frame_origin(kind: str, relation: TwistCoord | WrenchCoord, what: str) -> str:
    point, frame = relation.names[0], relation.names[-1]
    if point != frame:
        raise RosError(
            f"{kind}: the message's {what} is about the origin of header.frame_id; the "
            f"relation's point is {point!r}, its coordinate frame {frame!r}: change_point to "
            f"{frame!r} first"
        )
    return frame


def to_twist_stamped(twist: TwistCoord, cls: type[Any], *, stamp: int = 0) -> Any:
    """A ``TwistStamped`` of class ``cls``: frame_id = the coordinate frame (= the point)."""
    _CONVENTIONS.check("to_twist_stamped", twist)
    frame = _at_frame_origin("TwistStamped", twist, "linear velocity")
    numbers = _single("TwistStamped", twist)
    return _make(
        cls,
        header=_header(cls, frame, stamp),
        twist=_twist_message(field_class(cls, "twist"), numbers),
    )


def to_wrench_stamped(wrench: WrenchCoord, cls: type[Any], *, stamp: int = 0) -> Any:
    """A ``WrenchStamped`` of class ``cls``: frame_id = the coordinate frame (= the point)."""
    _CONVENTIONS.check("to_wrench_stamped", wrench)
    frame = _at_frame_origin("WrenchStamped", wrench, "torque")
    numbers = _single("WrenchStamped", wrench)
    wrench_cls = field_class(cls, "wrench")
    return _make(
        cls,
        header=_header(cls, frame, stamp),
        wrench=_make(
            wrench_cls,
            force=_xyz(field_class(wrench_cls, "force"), numbers[:3]),
            torque=_xyz(field_class(wrench_cls, "torque"), numbers[3:]),
        ),
    )
