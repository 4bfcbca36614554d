"""A URDF robot as geotypes relations: one pose per joint, one twist per movable joint.

Naming (the ROS convention): link ``L`` is body ``L``, with point ``L`` (its
frame's origin) and orientation frame ``L``; ``prefix`` is put before every
link name, so that several robots share one graph. Joint ``j`` gives

- ``PoseCoord(c, c, c, p, p, p, p, T)``: the child link's frame w.r.t. the
  parent link's frame, in the parent's (T = origin · motion(q));
- with joint velocities, ``TwistCoord(c, c, p, c, [v; w])``: the child w.r.t.
  the parent, at the child's origin, in the child's frame (revolute:
  w = axis · dq, v = 0; prismatic: v = axis · dq, w = 0); a fixed joint makes
  the two bodies ``rigid``.

Joint values are used as given, never clipped to the URDF's limits;
``within_limits=True`` refuses values outside them, naming the joint.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any, Generic, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from geotypes import (
    Frame,
    PoseCoord,
    RelationGraph,
    SemanticError,
    SpatialAccelerationCoord,
    TwistCoord,
    WrenchCoord,
    _relation,
    _validate,
    rules,
)
from geotypes.urdf._kinematics import Kinematics, adjoint, check_shape, inverse
from geotypes.urdf._model import (
    FREE_TYPES,
    Joint,
    Link,
    UrdfError,
    did_you_mean,
    parse,
)

__all__ = ["JointValues", "RobotGraph", "UrdfModel", "load"]

Array = NDArray[np.float64]

#: Joint values: a mapping by joint name, or a sequence / (n,) / (N, n) array in
#: ``joint_names`` order.
JointValues = Mapping[str, "float | ArrayLike"] | ArrayLike

# The typed interface (literal names in, literal names out) is the stub
# stubs/geotypes-stubs/urdf/__init__.pyi; here the relation classes are the runtime's.
_Link = TypeVar("_Link", bound=str)
_RefLink = TypeVar("_RefLink", bound=str)
#: The robot's link names (``UrdfModel[Link]`` with the names module's ``Link``).
_Links = TypeVar("_Links", bound=str)

#: Planar joints must move in the plane normal to their axis (checked to this).
_PLANAR_TOLERANCE = 1e-9


def load(source: str | Path, *, prefix: str = "") -> UrdfModel[Any]:
    """The robot of a URDF file (a path) or of its XML text.

    ``prefix`` goes before every link name in the relations (e.g. ``"left_"``).
    """
    return UrdfModel(source, prefix=prefix)


def _build(cls: type[Any], names: tuple[str, ...], numbers: Array) -> Any:
    """A relation from numbers that are right by construction (no second validation)."""
    result = _relation._new(cls)
    _relation._init(result, names)
    _relation._set_numbers(result, numbers)
    return result


class UrdfLinkError(SemanticError, UrdfError):
    """A name given as a link the robot does not have: a ``UrdfError`` and, with the
    plugin's code (``geo-name``) and text for a typed robot, a ``SemanticError``."""


class RobotGraph(RelationGraph, Generic[_Links]):
    """The ``RelationGraph`` of a robot (``UrdfModel.graph``): typed by its link names.

    A graph like any other at run time (its queries refuse an unknown name with a
    "did you mean"); typed ``RobotGraph[Link]``, the plugin refuses statically a
    query that names a link the robot does not have.
    """


class UrdfModel(Generic[_Links]):
    """A robot read from URDF: its links, joints and forward kinematics as relations.

    Typed ``UrdfModel[Link]`` (``Link`` from the robot's names module), ``pose``,
    ``twist`` and the queries of ``graph`` refuse in mypy a link it does not have.
    """

    def __init__(self, source: str | Path, *, prefix: str = "") -> None:
        parsed = parse(source)
        self.name: str = parsed.name
        self.prefix: str = prefix
        self.links: Mapping[str, Link] = parsed.links
        self.joints: Mapping[str, Joint] = parsed.joints
        self.root: str = parsed.root
        self._kinematics = Kinematics(parsed)
        #: The joints q is given for, in file order: revolute, continuous and prismatic
        #: joints that mimic no other joint.
        self.joint_names: tuple[str, ...] = self._kinematics.joint_names

    def __repr__(self) -> str:
        return (
            f"UrdfModel({self.name!r}: {len(self.links)} links, {len(self.joints)} joints, "
            f"{len(self.joint_names)} movable)"
        )

    # ------------------------------------------------------------------ names

    def body(self, link: str) -> str:
        """The body (and point, and orientation frame) name of a link: prefix + link."""
        if link not in self.links:
            raise UrdfError(
                f"{link!r} is not a link of robot {self.name!r}{did_you_mean(link, self.links)}"
            )
        return self.prefix + link

    def _link_of(self, operation: str, given: str | Frame[Any, Any]) -> str:
        """The link of a body name (prefix + link) or of a link's frame, checked.

        The message is the plugin's for a typed robot (``rules.format_link_error``).
        """
        body = given.name if isinstance(given, Frame) else given
        if isinstance(given, Frame) and given.body != given.name:
            raise UrdfError(
                f"{operation}: a link's frame is fixed to the link's body, given "
                f"{given!r} (its body is not {rules.quote(given.name)})"
            )
        if not isinstance(body, str):
            raise UrdfError(
                f"{operation}: a link is a name or a Frame, given {type(body).__name__}"
            )
        link = body[len(self.prefix) :] if body.startswith(self.prefix) else None
        if link is None or link not in self.links:
            known = [self.prefix + name for name in self.links]
            raise UrdfLinkError(
                rules.format_link_error(operation, body, known),
                code="geo-name",
                operation=operation,
                given=body,
            )
        return link

    # ------------------------------------------------------------ joint values

    def joint_vector(self, q: JointValues, *, label: str = "q") -> Array:
        """q as an (n,) or (N, n) array in ``joint_names`` order, checked."""
        names = self.joint_names
        if isinstance(q, Mapping):
            for name in q:
                if name not in names:
                    raise UrdfError(self._not_a_joint(label, str(name)))
            missing = [name for name in names if name not in q]
            if missing:
                raise UrdfError(
                    f"{label} has no value for joint{'s' if len(missing) > 1 else ''} "
                    f"{', '.join(map(repr, missing))}"
                )
            columns = [
                _validate.check_array("UrdfModel", f"{label}[{name!r}]", (), q[name], batch=True)
                for name in names
            ]
            try:
                shape = np.broadcast_shapes(*(c.shape for c in columns))
            except ValueError:
                shapes = ", ".join(f"{n}: {c.shape}" for n, c in zip(names, columns, strict=True))
                raise UrdfError(
                    f"{label}: the joint values' batch shapes differ ({shapes})"
                ) from None
            if len(shape) > 1:
                raise UrdfError(f"{label}: each joint value must be a number or an (N,) batch")
            array = np.stack([np.broadcast_to(c, shape) for c in columns], axis=-1)
            return array if names else np.zeros((*shape, 0))
        try:
            array = np.array(q, dtype=np.float64)
        except (TypeError, ValueError):
            raise UrdfError(
                f"{label} must be numbers in joint_names order or a mapping by joint name"
            ) from None
        check_shape(label, names, array)
        if not np.isfinite(array).all():
            index = tuple(int(i) for i in np.argwhere(~np.isfinite(array))[0])
            raise UrdfError(
                f"{label}: joint {names[index[-1]]!r} is not finite, given {array[index]}"
            )
        return array

    def _not_a_joint(self, label: str, name: str) -> str:
        joint = self.joints.get(name)
        if joint is None:
            return (
                f"{label}: {name!r} is not a joint of robot {self.name!r}"
                f"{did_you_mean(name, self.joint_names)}; its movable joints are "
                f"{', '.join(self.joint_names)}"
            )
        if joint.mimic is not None:
            return (
                f"{label}: joint {name!r} mimics {joint.mimic.joint!r}; give {joint.mimic.joint!r} "
                f"(its value is {joint.mimic.multiplier:g} * q[{joint.mimic.joint!r}] + "
                f"{joint.mimic.offset:g})"
            )
        return f"{label}: joint {name!r} is {joint.type}: it has no value in q" + (
            " (give its motion in free=)" if joint.type in FREE_TYPES else ""
        )

    def joint_values(self, q: JointValues, *, within_limits: bool = False) -> dict[str, Array]:
        """The value of every revolute, continuous and prismatic joint, mimic ones included."""
        values = self._kinematics.values(self.joint_vector(q))
        if within_limits:
            self._check_limits(values)
        return values

    def _check_limits(self, values: Mapping[str, Array]) -> None:
        for name, value in values.items():
            joint = self.joints[name]
            limit = joint.limit
            if joint.type == "continuous" or limit is None:
                continue
            lower = -np.inf if limit.lower is None else limit.lower
            upper = np.inf if limit.upper is None else limit.upper
            outside = (value < lower) | (value > upper)
            if np.any(outside):
                index = tuple(int(i) for i in np.argwhere(outside)[0]) if value.ndim else ()
                where = f" at batch index {index[0]}" if index else ""
                mimic = f" (it mimics {joint.mimic.joint!r})" if joint.mimic is not None else ""
                raise UrdfError(
                    f"joint {name!r}{mimic}: q = {float(value[index]):.6g}{where} is outside its "
                    f"limits [{lower:g}, {upper:g}]"
                )

    def _free(self, free: Mapping[str, object] | None) -> dict[str, Array]:
        given = dict(free or {})
        out: dict[str, Array] = {}
        for name in given:
            joint = self.joints.get(name)
            if joint is None or joint.type not in FREE_TYPES:
                kind = "not a joint" if joint is None else f"a {joint.type} joint"
                raise UrdfError(
                    f"free: {name!r} is {kind}; free= gives the motion of floating and planar "
                    "joints only"
                )
        for joint in self.joints.values():
            if joint.type not in FREE_TYPES:
                continue
            if joint.name not in given:
                raise UrdfError(
                    f"joint {joint.name!r} is {joint.type}: give its motion (the child's pose "
                    "w.r.t. the joint frame, a 4x4 transform or a PoseCoord) in "
                    f"free={{{joint.name!r}: ...}}"
                )
            value = given[joint.name]
            numbers = value._numbers if isinstance(value, PoseCoord) else value
            motion = _validate.check_array(
                "UrdfModel", f"free[{joint.name!r}]", (4, 4), numbers, batch=True
            )
            _validate.check_numbers(PoseCoord._row, motion)  # a proper rigid transform
            if joint.type == "planar":
                axis = np.array(joint.axis)
                turned = np.einsum("...ij,j->...i", motion[..., :3, :3], axis)
                off_plane = np.abs(motion[..., :3, 3] @ axis)
                if (np.abs(turned - axis) > _PLANAR_TOLERANCE).any() or (
                    off_plane > _PLANAR_TOLERANCE
                ).any():
                    raise UrdfError(
                        f"free[{joint.name!r}]: a planar joint moves in the plane normal to its "
                        f"axis {joint.axis} and turns about that axis only"
                    )
            out[joint.name] = motion
        return out

    # ------------------------------------------------------------------ numbers

    def joint_transforms(
        self,
        q: JointValues,
        *,
        free: Mapping[str, object] | None = None,
        within_limits: bool = False,
    ) -> dict[str, Array]:
        """Each joint's child w.r.t. parent as a 4x4 transform (..., 4, 4), by joint name."""
        values = self.joint_values(q, within_limits=within_limits)
        return self._kinematics.local(values, self._free(free))

    def link_transforms(
        self,
        q: JointValues,
        *,
        free: Mapping[str, object] | None = None,
        within_limits: bool = False,
    ) -> dict[str, Array]:
        """Each link w.r.t. the root link as a 4x4 transform, by link name."""
        local = self.joint_transforms(q, free=free, within_limits=within_limits)
        return self._kinematics.link_transforms(local)

    # ---------------------------------------------------------------- relations

    def joint_poses(
        self,
        q: JointValues,
        *,
        free: Mapping[str, object] | None = None,
        within_limits: bool = False,
    ) -> dict[str, PoseCoord]:
        """One ``PoseCoord`` per joint: the child's frame w.r.t. the parent's, in the parent's."""
        local = self.joint_transforms(q, free=free, within_limits=within_limits)
        poses: dict[str, PoseCoord] = {}
        for joint in self._kinematics.order:
            c, p = self.prefix + joint.child, self.prefix + joint.parent
            poses[joint.name] = _build(PoseCoord, (c, c, c, p, p, p, p), local[joint.name])
        return {name: poses[name] for name in self.joints}  # file order

    def joint_twists(self, q: JointValues, dq: JointValues) -> dict[str, TwistCoord]:
        """One ``TwistCoord`` per movable joint (mimic ones included): child w.r.t. parent.

        At the child's origin, in the child's frame. ``q`` is only checked (a twist of
        a one-value joint does not depend on it) so that q and dq must agree in shape.
        """
        dq_array = self.joint_vector(dq, label="dq")
        _same_batch(self.joint_vector(q), dq_array)
        rates = self._kinematics.rates(dq_array)
        twists: dict[str, TwistCoord] = {}
        for name in self.joints:
            joint = self.joints[name]
            if name not in rates:
                continue
            c, p = self.prefix + joint.child, self.prefix + joint.parent
            numbers = self._kinematics.joint_twist(joint, rates[name])
            twists[name] = _build(TwistCoord, (c, c, p, c), numbers)
        return twists

    def pose(
        self,
        link: _Link | Frame[_Link, _Link],
        ref_link: _RefLink | Frame[_RefLink, _RefLink],
        q: JointValues,
        *,
        free: Mapping[str, object] | None = None,
        within_limits: bool = False,
    ) -> PoseCoord:
        """The pose of link ``link``'s frame w.r.t. link ``ref_link``'s, in ``ref_link``'s.

        Link names as in the relations (with the prefix), or the links' frames
        (``Frame(link)``). Forward kinematics by products of the joint transforms,
        without a graph; batches for (N, n) q.
        """
        a, b = self._link_of("UrdfModel.pose", link), self._link_of("UrdfModel.pose", ref_link)
        kin = self._kinematics
        down_a, down_b = kin.path(a), kin.path(b)
        shared = 0  # the joints from the root to the common ancestor cancel out
        while shared < min(len(down_a), len(down_b)) and down_a[shared] is down_b[shared]:
            shared += 1
        down_a, down_b = down_a[shared:], down_b[shared:]
        values = self.joint_values(q, within_limits=within_limits)
        local = kin.local(values, self._free(free), [*down_a, *down_b])
        numbers = inverse(kin.chain(local, down_b)) @ kin.chain(local, down_a)
        c, p = self.prefix + a, self.prefix + b
        names = (c, c, c, p, p, p, p)
        result: PoseCoord = _build(PoseCoord, names, numbers)
        return result

    def twist(
        self,
        link: _Link | Frame[_Link, _Link],
        ref_link: _RefLink | Frame[_RefLink, _RefLink],
        q: JointValues,
        dq: JointValues,
        *,
        free: Mapping[str, object] | None = None,
    ) -> TwistCoord:
        """The twist of link ``link`` w.r.t. ``ref_link``, at ``link``'s origin, in its frame.

        From joint velocities ``dq`` (same order and shape as q), by the recursion
        V_child = Ad(child <- parent) V_parent + V_joint, without a graph.
        A path through a floating or planar joint has no twist: an error.
        """
        a, b = self._link_of("UrdfModel.twist", link), self._link_of("UrdfModel.twist", ref_link)
        q_array = self.joint_vector(q)
        dq_array = self.joint_vector(dq, label="dq")
        _same_batch(q_array, dq_array)
        kin = self._kinematics
        local = kin.local(kin.values(q_array), self._free(free))
        rates = kin.rates(dq_array)
        batch = np.broadcast_shapes(q_array.shape[:-1], dq_array.shape[:-1])
        velocity: dict[str, Array] = {kin.root: np.zeros((*batch, 6))}
        for target in (a, b):
            for joint in kin.path(target):
                if joint.child in velocity:
                    continue
                if joint.type in FREE_TYPES:
                    raise UrdfError(
                        f"twist: joint {joint.name!r} is {joint.type}; its velocity is not "
                        "given by dq (use graph() with the joint's twist added)"
                    )
                moved = adjoint(inverse(local[joint.name]), velocity[joint.parent])
                if joint.name in rates:
                    moved = moved + kin.joint_twist(joint, rates[joint.name])
                velocity[joint.child] = moved
        world = kin.link_transforms(local)
        ref_in_link = inverse(world[a]) @ world[b]
        numbers = velocity[a] - adjoint(ref_in_link, velocity[b])
        c, p = self.prefix + a, self.prefix + b
        result: TwistCoord = _build(
            TwistCoord, (c, c, p, c), np.broadcast_to(numbers, (*batch, 6)).copy()
        )
        return result

    # ------------------------------------------------------------ accelerations

    def joint_accelerations(
        self, q: JointValues, dq: JointValues, ddq: JointValues
    ) -> dict[str, SpatialAccelerationCoord]:
        """One spatial acceleration per joint, child w.r.t. parent (``_accelerations``)."""
        from geotypes.urdf import _accelerations

        return _accelerations.joint_accelerations(self, q, dq, ddq)

    def accelerations(
        self, q: JointValues, dq: JointValues, ddq: JointValues
    ) -> dict[str, SpatialAccelerationCoord]:
        """Each link's spatial acceleration w.r.t. the root link, at its origin, in its
        frame, derived by the graph (``_accelerations``); by link name."""
        from geotypes.urdf import _accelerations

        return _accelerations.accelerations(self, q, dq, ddq)

    # -------------------------------------------------------------------- graph

    def graph(
        self,
        q: JointValues,
        dq: JointValues | None = None,
        *,
        free: Mapping[str, object] | None = None,
        within_limits: bool = False,
        into: RelationGraph | None = None,
    ) -> RelationGraph:
        """A ``RelationGraph`` of the robot at q: one pose per joint, twists with dq.

        Fixed joints' poses are static, the others dynamic; with ``dq`` every
        movable joint adds its twist and every fixed joint declares its two links
        ``rigid``, so the graph derives any link's twist w.r.t. any other.
        ``into`` adds to an existing graph (e.g. with another robot's prefix).
        """
        graph: RelationGraph = RobotGraph() if into is None else into
        poses = self.joint_poses(q, free=free, within_limits=within_limits)
        for link in self.links:
            body = self.prefix + link
            graph.attach(body, points=[body], orientation_frames=[body])
        for name, pose in poses.items():
            joint = self.joints[name]
            graph.add(
                pose,
                static=joint.type == "fixed",
                source=f"URDF {self.name!r} joint {name!r} ({joint.type})",
            )
        if dq is not None:
            for name, twist in self.joint_twists(q, dq).items():
                joint = self.joints[name]
                graph.add(twist, source=f"URDF {self.name!r} joint {name!r} ({joint.type}) rate")
            for joint in self.joints.values():
                if joint.type == "fixed":
                    graph.rigid(self.prefix + joint.child, self.prefix + joint.parent)
        return graph

    def plot(
        self,
        q: JointValues,
        ax: Any = None,
        *,
        relations: Iterable[TwistCoord | WrenchCoord] = (),
        scale: float | None = None,
    ) -> Any:
        """Draw every link's frame at q w.r.t. the root link, and ``relations`` (twists,
        wrenches) as arrows: ``self.graph(q)`` drawn by ``RelationGraph.plot``."""
        graph = self.graph(q)
        for relation in relations:
            graph.add(relation)
        return graph.plot(self.prefix + self.root, ax, scale=scale)


def _same_batch(q: Array, dq: Array) -> None:
    if q.shape != dq.shape and q.ndim == dq.ndim == 2:
        raise UrdfError(f"q and dq must have the same batch shape, given {q.shape} and {dq.shape}")
