"""The typed interface of geotypes.ros (hand-written; tests/adapters/test_stubs.py keeps it in
step with the runtime). Names enter once, at their source, typed (semantics.md, third edition):
the writers state their convention with type variables, so that the mypy plugin refuses a
relation with other names (the runtime's RosError says the same); the readers take the frames
or names (literals, roles) the caller expects and return relations typed with them."""

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Generic, Literal, NamedTuple, TypeVar, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from geotypes import (
    AngularAccelerationCoord,
    AngularVelocityCoord,
    LinearAccelerationCoord,
    OrientationCoord,
    SpatialAccelerationCoord,
    SpecificForceCoord,
    Frame,
    PoseCoord,
    RelationGraph,
    SemanticError,
    TemporalRelationGraph,
    TwistCoord,
    WrenchCoord,
)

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

_Child = TypeVar("_Child", bound=str)
_Parent = TypeVar("_Parent", bound=str)
_FrameId = TypeVar("_FrameId", bound=str)
_Body = TypeVar("_Body", bound=str)
_RefBody = TypeVar("_RefBody", bound=str)
_Relation = TypeVar("_Relation")

class RosError(SemanticError):
    def __init__(
        self,
        message: str,
        *,
        code: str = "geo-name",
        operation: str = "geotypes.ros",
        expected: str | None = None,
        given: str | None = None,
    ) -> None: ...

def stamp_of(msg: Any) -> int:
    """The message's header.stamp in integer nanoseconds."""

def field_class(cls: type[Any], name: str) -> type[Any]:
    """The message class of field ``name`` of message class ``cls``."""

# ------------------------------------------------------------------ readers

@overload
def from_transform_stamped(
    msg: Any, *, parent: Frame[_Parent, _Parent], child: Frame[_Child, _Child]
) -> PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]: ...
@overload
def from_transform_stamped(
    msg: Any, *, parent: Frame[_Parent, _Parent], child: _Child
) -> PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]: ...
@overload
def from_transform_stamped(
    msg: Any, *, parent: _Parent, child: Frame[_Child, _Child]
) -> PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]: ...
@overload
def from_transform_stamped(
    msg: Any, *, parent: _Parent, child: _Child
) -> PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]: ...
@overload
def from_transform_stamped(
    msg: Any,
    *,
    parent: str | Frame[Any, Any] | None = None,
    child: str | Frame[Any, Any] | None = None,
) -> PoseCoord[Any, Any, Any, Any, Any, Any, Any]:
    """The pose of child_frame_id w.r.t. header.frame_id, typed with the frames or names expected."""

@overload
def from_pose_stamped(
    msg: Any, *, child: Frame[_Child, _Child], parent: Frame[_Parent, _Parent]
) -> PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]: ...
@overload
def from_pose_stamped(
    msg: Any, *, child: _Child, parent: Frame[_Parent, _Parent]
) -> PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]: ...
@overload
def from_pose_stamped(
    msg: Any, *, child: Frame[_Child, _Child], parent: _Parent
) -> PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]: ...
@overload
def from_pose_stamped(
    msg: Any, *, child: _Child, parent: _Parent
) -> PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]: ...
@overload
def from_pose_stamped(
    msg: Any, *, child: Frame[_Child, _Child], parent: None = None
) -> PoseCoord[_Child, _Child, _Child, Any, Any, Any, Any]: ...
@overload
def from_pose_stamped(
    msg: Any, *, child: _Child, parent: None = None
) -> PoseCoord[_Child, _Child, _Child, Any, Any, Any, Any]: ...
@overload
def from_pose_stamped(
    msg: Any, *, child: str | Frame[Any, Any], parent: str | Frame[Any, Any] | None = None
) -> PoseCoord[Any, Any, Any, Any, Any, Any, Any]:
    """The pose of frame ``child`` (the caller's) w.r.t. header.frame_id, in it."""

@overload
def from_odometry(
    msg: Any, *, parent: Frame[_Parent, _Parent], child: Frame[_Child, _Child]
) -> tuple[
    PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent],
    TwistCoord[_Child, _Child, _Parent, _Child],
]: ...
@overload
def from_odometry(
    msg: Any, *, parent: Frame[_Parent, _Parent], child: _Child
) -> tuple[
    PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent],
    TwistCoord[_Child, _Child, _Parent, _Child],
]: ...
@overload
def from_odometry(
    msg: Any, *, parent: _Parent, child: Frame[_Child, _Child]
) -> tuple[
    PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent],
    TwistCoord[_Child, _Child, _Parent, _Child],
]: ...
@overload
def from_odometry(
    msg: Any, *, parent: _Parent, child: _Child
) -> tuple[
    PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent],
    TwistCoord[_Child, _Child, _Parent, _Child],
]: ...
@overload
def from_odometry(
    msg: Any,
    *,
    parent: str | Frame[Any, Any] | None = None,
    child: str | Frame[Any, Any] | None = None,
) -> tuple[PoseCoord[Any, Any, Any, Any, Any, Any, Any], TwistCoord[Any, Any, Any, Any]]:
    """REP 105: (pose of child w.r.t. parent in parent, twist of child w.r.t. parent at the child's
    origin in the child's frame), typed with the frames or names expected (checked at run time)."""

@overload
def from_twist_stamped(
    msg: Any,
    *,
    body: _Body,
    ref_body: _RefBody,
    point: None = None,
    frame: Frame[_FrameId, _FrameId],
) -> TwistCoord[_FrameId, _Body, _RefBody, _FrameId]: ...
@overload
def from_twist_stamped(
    msg: Any, *, body: _Body, ref_body: _RefBody, point: None = None, frame: _FrameId
) -> TwistCoord[_FrameId, _Body, _RefBody, _FrameId]: ...
@overload
def from_twist_stamped(
    msg: Any,
    *,
    body: str,
    ref_body: str,
    point: str | None = None,
    frame: str | Frame[Any, Any] | None = None,
) -> TwistCoord[Any, Any, Any, Any]:
    """The twist of ``body`` w.r.t. ``ref_body`` in header.frame_id (typed with ``frame`` when given), about its origin."""

@overload
def from_wrench_stamped(
    msg: Any,
    *,
    body: _Body,
    ref_body: _RefBody,
    point: None = None,
    frame: Frame[_FrameId, _FrameId],
) -> WrenchCoord[_FrameId, _Body, _RefBody, _FrameId]: ...
@overload
def from_wrench_stamped(
    msg: Any, *, body: _Body, ref_body: _RefBody, point: None = None, frame: _FrameId
) -> WrenchCoord[_FrameId, _Body, _RefBody, _FrameId]: ...
@overload
def from_wrench_stamped(
    msg: Any,
    *,
    body: str,
    ref_body: str,
    point: str | None = None,
    frame: str | Frame[Any, Any] | None = None,
) -> WrenchCoord[Any, Any, Any, Any]:
    """The wrench on ``body`` applied by ``ref_body`` in header.frame_id (typed with ``frame`` when given), about its origin."""

# ------------------------------------------------------------------ writers (conventions)

def to_transform_stamped(
    pose: PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent],
    cls: type[Any],
    *,
    stamp: int = 0,
) -> Any:
    """A TransformStamped: the pose of child w.r.t. parent, in parent (tf frames)."""

def to_pose_stamped(
    pose: PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent],
    cls: type[Any],
    *,
    stamp: int = 0,
) -> Any:
    """A PoseStamped: the pose of a tf frame w.r.t. parent, in parent."""

def to_odometry(
    pose: PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent],
    twist: TwistCoord[_Child, _Child, _Parent, _Child],
    cls: type[Any],
    *,
    stamp: int = 0,
    pose_covariance: ArrayLike | None = None,
    twist_covariance: ArrayLike | None = None,
) -> Any:
    """An Odometry (REP 105): the pose of child w.r.t. parent, and the twist of child
    w.r.t. parent at the child's origin, in the child's frame."""

def to_twist_stamped(
    twist: TwistCoord[_FrameId, Any, Any, _FrameId], cls: type[Any], *, stamp: int = 0
) -> Any:
    """A TwistStamped: at the origin of its coordinate frame (header.frame_id)."""

def to_wrench_stamped(
    wrench: WrenchCoord[_FrameId, Any, Any, _FrameId], cls: type[Any], *, stamp: int = 0
) -> Any:
    """A WrenchStamped: about the origin of its coordinate frame (header.frame_id)."""

# ------------------------------------------------------------------ bags

@dataclass(frozen=True)
class Stamped(Generic[_Relation]):
    """A batch of relations (one set of names, N numbers) and its N stamps (ns)."""

    relation: _Relation
    stamps: NDArray[np.int64]
    def latest(self) -> _Relation: ...
    def at(self, stamp: int) -> _Relation: ...

@dataclass(frozen=True)
class TfRecord:
    static: dict[tuple[str, str], PoseCoord[Any, Any, Any, Any, Any, Any, Any]] = ...
    dynamic: dict[tuple[str, str], Stamped[PoseCoord[Any, Any, Any, Any, Any, Any, Any]]] = ...
    def graph(self, at: int | None = None) -> RelationGraph: ...

def message_classes(store: str = "ros2_humble") -> Any:
    """rosbags' message classes by type name (a rosbags type store, no ROS install)."""

def write_bag(
    path: str | Path,
    topics: dict[str, list[Any]],
    *,
    storage: str = "mcap",
    store: str = "ros2_humble",
) -> None: ...
def read_tf(path: str | Path, *, topics: tuple[str, str] = ("/tf", "/tf_static")) -> TfRecord: ...
@overload
def read_odometry(
    path: str | Path, topic: str, *, parent: Frame[_Parent, _Parent], child: Frame[_Child, _Child]
) -> tuple[
    Stamped[PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]],
    Stamped[TwistCoord[_Child, _Child, _Parent, _Child]],
]: ...
@overload
def read_odometry(
    path: str | Path, topic: str, *, parent: Frame[_Parent, _Parent], child: _Child
) -> tuple[
    Stamped[PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]],
    Stamped[TwistCoord[_Child, _Child, _Parent, _Child]],
]: ...
@overload
def read_odometry(
    path: str | Path, topic: str, *, parent: _Parent, child: Frame[_Child, _Child]
) -> tuple[
    Stamped[PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]],
    Stamped[TwistCoord[_Child, _Child, _Parent, _Child]],
]: ...
@overload
def read_odometry(
    path: str | Path, topic: str, *, parent: _Parent, child: _Child
) -> tuple[
    Stamped[PoseCoord[_Child, _Child, _Child, _Parent, _Parent, _Parent, _Parent]],
    Stamped[TwistCoord[_Child, _Child, _Parent, _Child]],
]: ...
@overload
def read_odometry(
    path: str | Path,
    topic: str,
    *,
    parent: str | Frame[Any, Any] | None = None,
    child: str | Frame[Any, Any] | None = None,
) -> tuple[
    Stamped[PoseCoord[Any, Any, Any, Any, Any, Any, Any]], Stamped[TwistCoord[Any, Any, Any, Any]]
]:
    """(poses, twists) of a nav_msgs/Odometry topic as batches (REP 105), typed with the frames given."""

def read_wrenches(
    path: str | Path,
    topic: str,
    *,
    body: str,
    ref_body: str,
    point: str | None = None,
) -> Stamped[WrenchCoord[Any, Any, Any, Any]]: ...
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
    """Every transform, velocity and IMU reading of a bag, as a temporal graph."""


# sensor_msgs/Imu (REP 145) and geometry_msgs/AccelStamped (dynamics.md): ros/_imu.py
class ImuReading(NamedTuple):
    """What one sensor_msgs/Imu says, as relations (None: the message has no estimate)."""

    orientation: OrientationCoord[Any, Any, Any, Any, Any] | None
    angular_velocity: AngularVelocityCoord[Any, Any, Any] | None
    specific_force: SpecificForceCoord[Any, Any, Any, Any] | None

def from_imu(
    msg: Any, *, body: str, ref_body: str, ref_frame: str | None = None, frame: str | None = None
) -> ImuReading: ...
def to_imu(
    cls: type[Any],
    *,
    angular_velocity: AngularVelocityCoord[Any, Any, Any],
    specific_force: SpecificForceCoord[Any, Any, Any, Any],
    orientation: OrientationCoord[Any, Any, Any, Any, Any] | None = None,
    stamp: int = 0,
) -> Any: ...
@overload
def from_accel_stamped(
    msg: Any, *, kind: Literal["classical"], point: str, body: str, ref_body: str
) -> tuple[
    LinearAccelerationCoord[Any, Any, Any, Any], AngularAccelerationCoord[Any, Any, Any]
]: ...
@overload
def from_accel_stamped(
    msg: Any, *, kind: Literal["spatial"], point: str, body: str, ref_body: str
) -> SpatialAccelerationCoord[Any, Any, Any, Any]: ...
def to_accel_stamped(
    acceleration: SpatialAccelerationCoord[Any, Any, Any, Any]
    | tuple[LinearAccelerationCoord[Any, Any, Any, Any], AngularAccelerationCoord[Any, Any, Any]],
    cls: type[Any],
    *,
    stamp: int = 0,
) -> Any: ...
