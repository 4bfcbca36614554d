"""Forward kinematics of a URDF tree in numpy: each joint's transform and twist, batched.

Everything here is names-free numbers: ``(..., 4, 4)`` transforms of each child
link w.r.t. its parent, and 6-vector twists [v; w] of each child w.r.t. its
parent at the child's origin in the child's frame. ``_robot`` puts the names on.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
from numpy.typing import NDArray

from geotypes import _conventions
from geotypes.urdf._model import FREE_TYPES, MOVABLE_TYPES, Joint, Parsed, UrdfError

Array = NDArray[np.float64]
_EYE3: Array = np.eye(3)
_EYE4: Array = np.eye(4)
_EYE3.flags.writeable = _EYE4.flags.writeable = False


def _fold(
    joint: Joint,
    parsed: Parsed,
    index: Mapping[str, int],
    source: dict[str, tuple[int, float, float]],
) -> None:
    """``source`` of ``joint`` and of the mimic joints between it and its source."""
    pending: list[Joint] = []
    current = joint
    while current.mimic is not None and current.name not in source:
        pending.append(current)
        current = parsed.joints[current.mimic.joint]
    if current.name not in source:
        source[current.name] = (index[current.name], 1.0, 0.0)
    column, multiplier, offset = source[current.name]
    for mimic_joint in reversed(pending):
        assert mimic_joint.mimic is not None
        m, o = mimic_joint.mimic.multiplier, mimic_joint.mimic.offset
        multiplier, offset = m * multiplier, m * offset + o
        if not (math.isfinite(multiplier) and math.isfinite(offset)):
            raise UrdfError(
                f"joint {mimic_joint.name!r}: its mimic chain's multiplier {multiplier:g} and "
                f"offset {offset:g} overflow (the products of the chain's <mimic> values)"
            )
        source[mimic_joint.name] = (column, multiplier, offset)


class Kinematics:
    """The tree's joints in topological order, with what their numbers need."""

    def __init__(self, parsed: Parsed) -> None:
        children: dict[str, list[Joint]] = {}
        for joint in parsed.joints.values():
            children.setdefault(joint.parent, []).append(joint)
        order: list[Joint] = []
        depth: dict[str, int] = {parsed.root: 0}  # of each link
        stack = [parsed.root]
        while stack:  # depth first, children in file order
            link = stack.pop()
            kids = children.get(link, [])
            order.extend(kids)
            for joint in kids:
                depth[joint.child] = depth[link] + 1
            stack.extend(joint.child for joint in reversed(kids))
        order.sort(key=lambda j: depth[j.parent])  # parents before children, stable
        self.order: tuple[Joint, ...] = tuple(order)
        self.parent_joint = {joint.child: joint for joint in order}
        self.root = parsed.root
        self.joint_names: tuple[str, ...] = tuple(
            j.name for j in parsed.joints.values() if j.movable and j.mimic is None
        )
        index = {name: i for i, name in enumerate(self.joint_names)}
        # Every one-value joint's value: multiplier * q[source] + offset (mimic chains
        # folded, each joint once: a mimic's source is its master's, composed).
        folded: dict[str, tuple[int, float, float]] = {}
        for joint in order:
            if joint.movable:
                _fold(joint, parsed, index, folded)
        self.source = {joint.name: folded[joint.name] for joint in order if joint.movable}
        # Every joint's numbers at once (one numpy call each, not one per joint).
        count = len(order)
        rpy = np.array([joint.rpy for joint in order], dtype=np.float64).reshape(count, 3)
        origins = np.zeros((count, 4, 4))
        origins[:, :3, :3] = _conventions.matrix_from_rpy(rpy)
        origins[:, :3, 3] = np.array([joint.xyz for joint in order]).reshape(count, 3)
        origins[:, 3, 3] = 1.0
        axes = np.array([joint.axis for joint in order], dtype=np.float64).reshape(count, 3)
        hats = np.zeros((count, 3, 3))
        hats[:, 0, 1], hats[:, 0, 2], hats[:, 1, 2] = -axes[:, 2], axes[:, 1], -axes[:, 0]
        hats[:, 1, 0], hats[:, 2, 0], hats[:, 2, 1] = axes[:, 2], -axes[:, 1], axes[:, 0]
        hats2 = hats @ hats
        for array in (origins, axes, hats, hats2):
            array.flags.writeable = False  # shared by every call: never written
        names = [joint.name for joint in order]
        self.origins = dict(zip(names, origins, strict=True))
        self.axes = dict(zip(names, axes, strict=True))
        self.hats = dict(zip(names, hats, strict=True))
        self.hats2 = dict(zip(names, hats2, strict=True))

    def values(self, q: Array) -> dict[str, Array]:
        """Each one-value joint's value (..., ) from q (..., n), mimic joints included."""
        return {
            name: multiplier * q[..., i] + offset
            for name, (i, multiplier, offset) in self.source.items()
        }

    def rates(self, dq: Array) -> dict[str, Array]:
        """Each one-value joint's rate from dq (..., n): a mimic moves at multiplier * dq."""
        return {name: multiplier * dq[..., i] for name, (i, multiplier, _) in self.source.items()}

    def local(
        self,
        values: Mapping[str, Array],
        free: Mapping[str, Array],
        joints: Sequence[Joint] | None = None,
    ) -> dict[str, Array]:
        """Each joint's child w.r.t. parent: origin @ motion, (..., 4, 4) (fixed: (4, 4)).

        Every joint, or only ``joints`` (e.g. the ones on a path).
        """
        out: dict[str, Array] = {}
        for joint in self.order if joints is None else joints:
            origin = self.origins[joint.name]
            if joint.type in MOVABLE_TYPES:
                value = values[joint.name]
                motion = np.zeros((*value.shape, 4, 4))
                motion[..., 3, 3] = 1.0
                if joint.type == "prismatic":
                    motion[..., 0, 0] = motion[..., 1, 1] = motion[..., 2, 2] = 1.0
                    motion[..., :3, 3] = value[..., None] * self.axes[joint.name]
                else:  # Rodrigues: I + sin(q) K + (1 - cos(q)) K^2
                    s, c = np.sin(value)[..., None, None], np.cos(value)[..., None, None]
                    motion[..., :3, :3] = (
                        _EYE3 + s * self.hats[joint.name] + (1.0 - c) * self.hats2[joint.name]
                    )
                out[joint.name] = origin @ motion
            elif joint.type in FREE_TYPES:
                out[joint.name] = origin @ free[joint.name]
            else:
                out[joint.name] = origin
        return out

    def link_transforms(self, local: Mapping[str, Array]) -> dict[str, Array]:
        """Each link w.r.t. the root link, (..., 4, 4)."""
        world: dict[str, Array] = {self.root: np.eye(4)}
        with np.errstate(over="ignore", invalid="ignore"):  # refused below, by name
            for joint in self.order:
                world[joint.child] = world[joint.parent] @ local[joint.name]
        for joint in self.order:
            _finite(f"link {joint.child!r} w.r.t. the root link {self.root!r}", world[joint.child])
        return world

    def joint_twist(self, joint: Joint, rate: Array) -> Array:
        """The child's twist w.r.t. the parent at the child's origin, in the child's frame."""
        axis = self.axes[joint.name]
        twist = np.zeros((*rate.shape, 6))
        part = slice(0, 3) if joint.type == "prismatic" else slice(3, 6)
        twist[..., part] = rate[..., None] * axis
        return twist

    def chain(self, local: Mapping[str, Array], joints: Sequence[Joint]) -> Array:
        """The product of the joints' transforms: the last child w.r.t. the first parent."""
        if not joints:
            return _EYE4
        result: Array = local[joints[0].name]
        with np.errstate(over="ignore", invalid="ignore"):  # refused below, by name
            for joint in joints[1:]:
                result = result @ local[joint.name]
        where = f"link {joints[-1].child!r} w.r.t. link {joints[0].parent!r}"
        return _finite(where, result)

    def path(self, link: str) -> list[Joint]:
        """The joints from the root down to ``link``."""
        joints: list[Joint] = []
        while link in self.parent_joint:
            joint = self.parent_joint[link]
            joints.append(joint)
            link = joint.parent
        joints.reverse()
        return joints


def _finite(where: str, transform: Array) -> Array:
    """``transform``, unless float64 overflowed computing it: a UrdfError, never inf."""
    if not np.isfinite(transform).all():
        raise UrdfError(
            f"the transform of {where} overflows float64 (the joints' translations add up "
            "beyond 1.8e308)"
        )
    return transform


def inverse(t: Array) -> Array:
    """The inverse of homogeneous transforms (..., 4, 4)."""
    r = np.swapaxes(t[..., :3, :3], -1, -2)
    out = np.zeros(np.broadcast_shapes(t.shape))
    out[..., :3, :3] = r
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", r, t[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def adjoint(t: Array, twist: Array) -> Array:
    """A twist [v; w] at frame a's origin in a, moved to frame b and expressed there.

    ``t`` is the pose of a w.r.t. b (R, p): w_b = R w, v_b = R v + p x (R w).
    """
    r, p = t[..., :3, :3], t[..., :3, 3]
    w = np.einsum("...ij,...j->...i", r, twist[..., 3:])
    v = np.einsum("...ij,...j->...i", r, twist[..., :3]) + np.cross(p, w)
    return np.concatenate((v, w), axis=-1)


def check_shape(label: str, names: Sequence[str], q: Array) -> None:
    """q must be (n,) or (N, n) for the n movable joints."""
    n = len(names)
    if q.ndim not in (1, 2) or q.shape[-1] != n:
        raise UrdfError(
            f"{label} has shape {q.shape}; the robot has {n} movable joints "
            f"({', '.join(names)}): give (n,) = ({n},) values, (N, n) for a batch, "
            "or a mapping by joint name"
        )
