"""The typed interface of geotypes.urdf (hand-written; tests/adapters/test_stubs.py keeps it
in step with the runtime). Link names given as literals come back as the relation's names:
the mypy plugin binds each call's type variables to its literal names, and pyright keeps
literals for ``LiteralString``-bound ones (one signature, no overloads, so that the plugin
can follow it; pyright asks for literal names here)."""

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Generic, TypeVar, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray
from typing_extensions import LiteralString, TypeAlias

from geotypes import (
    Frame,
    PoseCoord,
    RelationGraph,
    SpatialAccelerationCoord,
    TwistCoord,
    WrenchCoord,
)

__all__ = [
    "Joint",
    "JointValues",
    "Limit",
    "Link",
    "Mimic",
    "RobotGraph",
    "UrdfError",
    "UrdfModel",
    "load",
    "names_module",
]

_Link = TypeVar("_Link", bound=LiteralString)
_RefLink = TypeVar("_RefLink", bound=LiteralString)
_Links = TypeVar("_Links", bound=str)
_Graph = TypeVar("_Graph", bound=RelationGraph)
_Array: TypeAlias = NDArray[np.float64]

JointValues: TypeAlias = Mapping[str, float | ArrayLike] | ArrayLike

class UrdfError(ValueError): ...

@dataclass(frozen=True)
class Limit:
    lower: float | None = None
    upper: float | None = None
    effort: float | None = None
    velocity: float | None = None

@dataclass(frozen=True)
class Mimic:
    joint: str
    multiplier: float = 1.0
    offset: float = 0.0

@dataclass(frozen=True)
class Link:
    name: str

@dataclass(frozen=True)
class Joint:
    name: str
    type: str
    parent: str
    child: str
    xyz: tuple[float, float, float] = ...
    rpy: tuple[float, float, float] = ...
    axis: tuple[float, float, float] = ...
    limit: Limit | None = None
    mimic: Mimic | None = None
    @property
    def movable(self) -> bool: ...

def load(source: str | Path, *, prefix: str = "") -> UrdfModel[Any]:
    """The robot of a URDF file (a path) or of its XML text."""

def names_module(model: UrdfModel[Any], *, command: str = "") -> str:
    """The source of the names module of ``model``."""

class RobotGraph(RelationGraph, Generic[_Links]):
    """The RelationGraph of a robot: typed RobotGraph[Link], its queries refuse other links."""

class UrdfModel(Generic[_Links]):
    """A robot read from URDF: its links, joints and forward kinematics as relations.

    Typed ``UrdfModel[Link]``, ``pose``, ``twist`` and ``graph``'s queries refuse
    (plugin, geo-name) a link name the robot does not have."""

    name: str
    prefix: str
    links: Mapping[str, Link]
    joints: Mapping[str, Joint]
    root: str
    joint_names: tuple[str, ...]
    def __init__(self: UrdfModel[Any], source: str | Path, *, prefix: str = "") -> None: ...
    def body(self, link: str) -> str: ...
    def joint_vector(self, q: JointValues, *, label: str = "q") -> _Array: ...
    def joint_values(self, q: JointValues, *, within_limits: bool = False) -> dict[str, _Array]: ...
    def joint_transforms(
        self, q: JointValues, *, free: Mapping[str, object] | None = None, within_limits: bool = False
    ) -> dict[str, _Array]: ...
    def link_transforms(
        self, q: JointValues, *, free: Mapping[str, object] | None = None, within_limits: bool = False
    ) -> dict[str, _Array]: ...
    def joint_poses(
        self, q: JointValues, *, free: Mapping[str, object] | None = None, within_limits: bool = False
    ) -> dict[str, PoseCoord[Any, Any, Any, Any, Any, Any, Any]]: ...
    def joint_twists(
        self, q: JointValues, dq: JointValues
    ) -> dict[str, TwistCoord[Any, Any, Any, Any]]: ...
    @overload
    def pose(
        self,
        link: Frame[_Link, _Link],
        ref_link: Frame[_RefLink, _RefLink],
        q: JointValues,
        *,
        free: Mapping[str, object] | None = None,
        within_limits: bool = False,
    ) -> PoseCoord[_Link, _Link, _Link, _RefLink, _RefLink, _RefLink, _RefLink]:
        """The pose of link ``link``'s frame w.r.t. ``ref_link``'s, in ``ref_link``'s."""
    @overload
    def pose(
        self,
        link: Frame[_Link, _Link],
        ref_link: _RefLink,
        q: JointValues,
        *,
        free: Mapping[str, object] | None = None,
        within_limits: bool = False,
    ) -> PoseCoord[_Link, _Link, _Link, _RefLink, _RefLink, _RefLink, _RefLink]:
        """The pose of link ``link``'s frame w.r.t. ``ref_link``'s, in ``ref_link``'s."""
    @overload
    def pose(
        self,
        link: _Link,
        ref_link: Frame[_RefLink, _RefLink],
        q: JointValues,
        *,
        free: Mapping[str, object] | None = None,
        within_limits: bool = False,
    ) -> PoseCoord[_Link, _Link, _Link, _RefLink, _RefLink, _RefLink, _RefLink]:
        """The pose of link ``link``'s frame w.r.t. ``ref_link``'s, in ``ref_link``'s."""
    @overload
    def pose(
        self,
        link: _Link,
        ref_link: _RefLink,
        q: JointValues,
        *,
        free: Mapping[str, object] | None = None,
        within_limits: bool = False,
    ) -> PoseCoord[_Link, _Link, _Link, _RefLink, _RefLink, _RefLink, _RefLink]:
        """The pose of link ``link``'s frame w.r.t. ``ref_link``'s, in ``ref_link``'s."""
    @overload
    def twist(
        self,
        link: Frame[_Link, _Link],
        ref_link: Frame[_RefLink, _RefLink],
        q: JointValues,
        dq: JointValues,
        *,
        free: Mapping[str, object] | None = None,
    ) -> TwistCoord[_Link, _Link, _RefLink, _Link]:
        """The twist of ``link`` w.r.t. ``ref_link``, at ``link``'s origin, in its frame."""
    @overload
    def twist(
        self,
        link: Frame[_Link, _Link],
        ref_link: _RefLink,
        q: JointValues,
        dq: JointValues,
        *,
        free: Mapping[str, object] | None = None,
    ) -> TwistCoord[_Link, _Link, _RefLink, _Link]:
        """The twist of ``link`` w.r.t. ``ref_link``, at ``link``'s origin, in its frame."""
    @overload
    def twist(
        self,
        link: _Link,
        ref_link: Frame[_RefLink, _RefLink],
        q: JointValues,
        dq: JointValues,
        *,
        free: Mapping[str, object] | None = None,
    ) -> TwistCoord[_Link, _Link, _RefLink, _Link]:
        """The twist of ``link`` w.r.t. ``ref_link``, at ``link``'s origin, in its frame."""
    @overload
    def twist(
        self,
        link: _Link,
        ref_link: _RefLink,
        q: JointValues,
        dq: JointValues,
        *,
        free: Mapping[str, object] | None = None,
    ) -> TwistCoord[_Link, _Link, _RefLink, _Link]:
        """The twist of ``link`` w.r.t. ``ref_link``, at ``link``'s origin, in its frame."""
    def joint_accelerations(
        self, q: JointValues, dq: JointValues, ddq: JointValues
    ) -> dict[str, SpatialAccelerationCoord[Any, Any, Any, Any]]: ...
    def accelerations(
        self, q: JointValues, dq: JointValues, ddq: JointValues
    ) -> dict[str, SpatialAccelerationCoord[Any, Any, Any, Any]]:
        """Each link's spatial acceleration w.r.t. the root link, at its origin, in its frame."""
    @overload
    def graph(
        self,
        q: JointValues,
        dq: JointValues | None = None,
        *,
        free: Mapping[str, object] | None = None,
        within_limits: bool = False,
        into: None = None,
    ) -> RobotGraph[_Links]:
        """A RelationGraph of the robot at q: one pose per joint, twists with dq."""
    @overload
    def graph(
        self,
        q: JointValues,
        dq: JointValues | None = None,
        *,
        free: Mapping[str, object] | None = None,
        within_limits: bool = False,
        into: _Graph,
    ) -> _Graph: ...
    def plot(
        self,
        q: JointValues,
        ax: Any = None,
        *,
        relations: Iterable[TwistCoord[Any, Any, Any, Any] | WrenchCoord[Any, Any, Any, Any]] = (),
        scale: float | None = None,
    ) -> Any:
        """Draw every link's frame at q w.r.t. the root link, and twists and wrenches as arrows."""
