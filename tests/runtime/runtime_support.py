"""Shared helpers of the runtime tests: a simulated world and table-driven calls.

``World`` is an independent model of the physics: every point name has a
location, every orientation frame name a rotation w.r.t. the world, every body
a rigid motion (linear and angular velocity), and every pair of bodies a wrench
(a force along a line of action plus a couple, with action = -reaction). The
numbers of any coordinate relation are computed from it straight from the
definitions (never through the kernels), so an operation's result can be
compared with the world's own answer.

``valid_names`` / ``broken_names`` give operand names that satisfy every
constraint of an operation, or break exactly one, by solving the table's
equalities with a union-find.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

import geotypes
from geotypes import rules

Ref = tuple[str, str]

CATEGORY = {
    "point": "point",
    "ref_point": "point",
    "orientation_frame": "frame",
    "ref_orientation_frame": "frame",
    "coord_frame": "frame",
    "body": "body",
    "ref_body": "body",
}
PREFIX = {"point": "p", "frame": "f", "body": "B"}
#: The relations of dynamics.md, whose numbers the world's accelerations give.
ACCELERATION_KINDS = (
    "AngularAccelerationCoord",
    "LinearAccelerationCoord",
    "SpatialAccelerationCoord",
    "SpecificForceCoord",
    "GravityCoord",
)


def cls(name: str) -> type[Any]:
    """The runtime class of a relation."""
    result: type[Any] = getattr(geotypes, name)
    return result


def skew(w: np.ndarray) -> np.ndarray:
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


class World:
    """Random but fixed geometry, motion and loads, keyed by name."""

    def __init__(self, seed: int = 0) -> None:
        self.rng = np.random.default_rng(seed)
        self._points: dict[str, np.ndarray] = {}
        self._frames: dict[str, np.ndarray] = {}
        self._bodies: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        self._loads: dict[tuple[str, str], tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        self._accelerations: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        self._gravity: dict[str, np.ndarray] = {}

    def x(self, point: str) -> np.ndarray:
        """World location of a point."""
        if point not in self._points:
            self._points[point] = self.rng.normal(size=3)
        return self._points[point]

    def rot(self, frame: str) -> np.ndarray:
        """World rotation of an orientation frame: columns are its axes in the world."""
        if frame not in self._frames:
            self._frames[frame] = Rotation.random(random_state=self.rng).as_matrix()
        return self._frames[frame]

    def motion(self, body: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(origin, velocity of the origin, angular velocity), all in the world."""
        if body not in self._bodies:
            self._bodies[body] = tuple(self.rng.normal(size=(3, 3)))  # type: ignore[assignment]
        return self._bodies[body]

    def point_velocity(self, body: str, x: np.ndarray) -> np.ndarray:
        """World velocity of the point of ``body`` at world location ``x``."""
        origin, velocity, omega = self.motion(body)
        return velocity + np.cross(omega, x - origin)

    def load(self, body: str, ref_body: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(force, a point on its line of action, couple) on ``body`` by ``ref_body``."""
        key = tuple(sorted((body, ref_body)))
        if key not in self._loads:
            self._loads[key] = tuple(self.rng.normal(size=(3, 3)))  # type: ignore[assignment,index]
        force, anchor, couple = self._loads[key]  # type: ignore[index]
        sign = 1.0 if (body, ref_body) == key else -1.0  # action = -reaction
        return sign * force, anchor, sign * couple

    # ------------------------------------------------------------------ numbers

    def numbers(self, kind: str, names: tuple[str, ...]) -> np.ndarray:
        """The numbers of the coordinate relation ``kind`` with ``names``, from the definitions."""
        n = dict(zip(rules.RELATIONS[kind].slots, names, strict=True))
        to_coord = self.rot(n["coord_frame"]).T
        if kind == "PositionCoord":
            return to_coord @ (self.x(n["point"]) - self.x(n["ref_point"]))
        if kind == "OrientationCoord":
            return self.rot(n["ref_orientation_frame"]).T @ self.rot(n["orientation_frame"])
        if kind == "PoseCoord":
            out = np.eye(4)
            out[:3, :3] = self.rot(n["ref_orientation_frame"]).T @ self.rot(n["orientation_frame"])
            out[:3, 3] = to_coord @ (self.x(n["point"]) - self.x(n["ref_point"]))
            return out
        if kind == "LinearVelocityCoord":
            x = self.x(n["point"])
            v = self.point_velocity(n["body"], x) - self.point_velocity(n["ref_body"], x)
            return to_coord @ v
        if kind == "AngularVelocityCoord":
            return to_coord @ (self.motion(n["body"])[2] - self.motion(n["ref_body"])[2])
        if kind == "ForceCoord":
            return to_coord @ self.load(n["body"], n["ref_body"])[0]
        if kind == "TorqueCoord":
            force, anchor, couple = self.load(n["body"], n["ref_body"])
            return to_coord @ (np.cross(anchor - self.x(n["point"]), force) + couple)
        if kind == "TwistCoord":
            linear = self.numbers("LinearVelocityCoord", names)
            angular = self.numbers("AngularVelocityCoord", names[1:])
            return np.concatenate((linear, angular))
        if kind == "WrenchCoord":
            force = self.numbers("ForceCoord", names[1:])
            torque = self.numbers("TorqueCoord", names)
            return np.concatenate((force, torque))
        if kind in ACCELERATION_KINDS:
            vector = self.acceleration_numbers(kind, n)
            return (to_coord @ vector.reshape(-1, 3).T).T.reshape(-1)
        raise KeyError(kind)

    # ---------------------------------------------------------- accelerations

    def acceleration(self, body: str) -> tuple[np.ndarray, np.ndarray]:
        """(acceleration of the origin, angular acceleration), w.r.t. the world, in it."""
        if body not in self._accelerations:
            self._accelerations[body] = tuple(self.rng.normal(size=(2, 3)))  # type: ignore[assignment]
        return self._accelerations[body]

    def gravity(self, body: str) -> np.ndarray:
        """The gravity of ``body`` (a uniform field), in the world."""
        if body not in self._gravity:
            self._gravity[body] = self.rng.normal(size=3) * 9.81
        return self._gravity[body]

    def point_acceleration(self, body: str, x: np.ndarray) -> np.ndarray:
        """World acceleration of the point of ``body`` at world location ``x``."""
        origin, _, omega = self.motion(body)
        a, alpha = self.acceleration(body)
        r = x - origin
        return a + np.cross(alpha, r) + np.cross(omega, np.cross(omega, r))

    def acceleration_numbers(self, kind: str, n: dict[str, str]) -> np.ndarray:
        """An acceleration relation in the world's axes, from the definitions: derivatives
        taken in the reference body D (a_rel = a_C - a_D - 2 w_D x v_rel)."""
        if kind == "GravityCoord":
            return self.gravity(n["ref_body"])
        body, ref = n["body"], n["ref_body"]
        w_d = self.motion(ref)[2]
        w_rel = self.motion(body)[2] - w_d
        alpha_rel = self.acceleration(body)[1] - self.acceleration(ref)[1] - np.cross(w_d, w_rel)
        if kind == "AngularAccelerationCoord":
            return alpha_rel
        x = self.x(n["point"])
        v_rel = self.point_velocity(body, x) - self.point_velocity(ref, x)
        a_rel = (
            self.point_acceleration(body, x)
            - self.point_acceleration(ref, x)
            - 2.0 * np.cross(w_d, v_rel)
        )
        if kind == "LinearAccelerationCoord":
            return a_rel
        if kind == "SpecificForceCoord":
            return a_rel - self.gravity(ref)
        return np.concatenate((a_rel - np.cross(w_rel, v_rel), alpha_rel))  # spatial

    def power(self, body: str, ref_body: str) -> float:
        """Power of the load of ref_body on body, for the motion of body w.r.t. ref_body."""
        force, anchor, couple = self.load(body, ref_body)
        v = self.point_velocity(body, anchor) - self.point_velocity(ref_body, anchor)
        omega = self.motion(body)[2] - self.motion(ref_body)[2]
        return float(force @ v + couple @ omega)

    def make(self, kind: str, names: tuple[str, ...]) -> Any:
        """A relation built through its public constructor."""
        if rules.RELATIONS[kind].coordinate:
            return cls(kind)(*names, self.numbers(kind, names))
        return cls(kind)(*names)


# --------------------------------------------------------------------------
# Names that satisfy (or break) an operation's constraints.
# --------------------------------------------------------------------------


def operand_refs(op: rules.Operation) -> list[Ref]:
    return [(o, s) for o in op.operands for s in rules.RELATIONS[op.operand_kind(o)].slots]


def _classes(op: rules.Operation, skip: int | None) -> dict[Ref, Ref]:
    """Union-find of the refs under the constraints (except ``skip``) and pinned slots."""
    parent = {ref: ref for ref in operand_refs(op)}

    def find(ref: Ref) -> Ref:
        while parent[ref] != ref:
            ref = parent[ref]
        return ref

    equalities = [(c.given, c.expected) for i, c in enumerate(op.constraints) if i != skip]
    if op.forms:  # alternative forms (integrate): the first one
        equalities += [(c.given, c.expected) for c in op.forms[0].constraints]
    for operand in op.operands:
        pinned = rules.RELATIONS[op.operand_kind(operand)].pinned
        if pinned is not None:
            equalities.append(((operand, pinned[0]), (operand, pinned[1])))
    for a, b in equalities:
        parent[find(a)] = find(b)
    return {ref: find(ref) for ref in parent}


def _name_classes(classes: dict[Ref, Ref], tag: str = "") -> dict[Ref, str]:
    roots = sorted(set(classes.values()))
    counters: dict[str, int] = {}
    names: dict[Ref, str] = {}
    for root in roots:
        category = CATEGORY[root[1]]
        counters[category] = counters.get(category, 0) + 1
        names[root] = f"{PREFIX[category]}{counters[category]}{tag}"
    return {ref: names[root] for ref, root in classes.items()}


def valid_names(op: rules.Operation) -> dict[str, tuple[str, ...]]:
    """Names of every operand such that every constraint holds (and no other equality)."""
    named = _name_classes(_classes(op, None))
    return _by_operand(op, named)


def broken_names(op: rules.Operation, index: int) -> dict[str, tuple[str, ...]] | None:
    """Names breaking exactly constraint ``index``, or None if the others imply it."""
    classes = _classes(op, index)
    constraint = op.constraints[index]
    if classes[constraint.given] == classes[constraint.expected]:
        return None
    return _by_operand(op, _name_classes(classes))


def _by_operand(op: rules.Operation, named: dict[Ref, str]) -> dict[str, tuple[str, ...]]:
    return {
        o: tuple(named[(o, s)] for s in rules.RELATIONS[op.operand_kind(o)].slots)
        for o in op.operands
    }


def call(
    op: rules.Operation, operands: dict[str, Any], floats: dict[str, float] | None = None
) -> Any:
    """Call ``op`` on built operands (keyword arguments, by the table's param names)."""
    kwargs = {p.name: operands[p.name] for p in op.params if p.is_relation}
    kwargs.update(floats or {})
    if op.classmethod:
        return getattr(cls(op.owner), op.name)(**kwargs)
    return getattr(operands["self"], op.name)(**kwargs)


def build(op: rules.Operation, world: World, names: dict[str, tuple[str, ...]]) -> dict[str, Any]:
    return {o: world.make(op.operand_kind(o), names[o]) for o in op.operands}


def float_args(op: rules.Operation) -> dict[str, Any]:
    """The non-relation arguments: 0.1 for a number, a fresh body name for a name."""
    return {p.name: "B9" if p.is_name else 0.1 for p in op.params if not p.is_relation}


ALL_OPERATIONS = list(rules.OPERATIONS.values())
CONSTRAINT_CASES = [(op, i) for op in ALL_OPERATIONS for i in range(len(op.constraints))]


def op_id(value: object) -> str:
    if isinstance(value, rules.Operation):
        return value.label
    return str(value)


Check = Callable[[Any], None]
