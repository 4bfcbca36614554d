"""The rules table: every relation, slot, operation, constraint and message.

This module is the single source of truth of geotypes. The numpy runtime, the
mypy plugin, the generated typed signatures (``stubs/``) and the README's tables
all read it. It imports nothing beyond the standard library so that the mypy
plugin can load it on every run at no cost.

The rows follow ``shared/design/semantics.md`` (De Laet et al., "Geometric
Relations between Rigid Bodies: Semantics for Standardization", IEEE RAM 2013).
Rows are written in the contract's own notation, e.g.
``"position.ref_point = self.point"`` reads "the reference point of the
argument must equal the point of the subject"; the left side is the *given*
name, the right side the *expected* one.
"""

from __future__ import annotations

import difflib
import hashlib
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Final, NamedTuple

__all__ = [
    "CODES",
    "FRAME_COORD_POLICIES",
    "FRAME_FIELDS",
    "FRAME_MAPPINGS",
    "FRAME_SOURCES",
    "NAME",
    "OPERATIONS",
    "RELATIONS",
    "SLOT_LABELS",
    "TABLE_HASH",
    "Code",
    "Constraint",
    "Form",
    "FrameMapping",
    "Operation",
    "Param",
    "Relation",
    "Result",
    "Slot",
    "call_family",
    "call_phrase",
    "form_code",
    "format_call_unchecked",
    "format_call_violation",
    "format_elements_unchecked",
    "format_form_error",
    "format_frame_coord_error",
    "format_frame_count_error",
    "format_frame_kind_error",
    "format_frame_name_error",
    "format_graph_count_error",
    "format_kind_error",
    "format_missing_arguments",
    "format_name_error",
    "format_unchecked",
    "format_unchecked_again",
    "format_violation",
    "one_of",
    "operations_of",
    "quote",
]

# --------------------------------------------------------------------------
# Slots: the named primitives a relation is made of.
# --------------------------------------------------------------------------

#: The paper's words for each slot, used in every message.
SLOT_LABELS: Final[dict[str, str]] = {
    "point": "point",
    "orientation_frame": "orientation frame",
    "body": "body",
    "ref_point": "reference point",
    "ref_orientation_frame": "reference orientation frame",
    "ref_body": "reference body",
    "coord_frame": "coordinate frame",
}

#: Which family (error code) a mismatch of a slot belongs to.
_SLOT_FAMILY: Final[dict[str, str]] = {
    "point": "geo-point",
    "ref_point": "geo-point",
    "orientation_frame": "geo-orientation-frame",
    "ref_orientation_frame": "geo-orientation-frame",
    "body": "geo-body",
    "ref_body": "geo-body",
    "coord_frame": "geo-coord-frame",
}

Slot = str


@dataclass(frozen=True)
class Code:
    """An error code of the plugin: its name, what it reports, and its default."""

    name: str
    description: str
    default_enabled: bool = True


#: Every error code, one per family; `# type: ignore[geo-...]` silences one.
CODES: Final[tuple[Code, ...]] = (
    Code("geo-point", "a point or reference point does not match the one the operation requires"),
    Code(
        "geo-orientation-frame",
        "an orientation frame or reference orientation frame does not match",
    ),
    Code("geo-body", "a body or reference body does not match"),
    Code(
        "geo-coord-frame",
        "a relation is expressed in the wrong coordinate frame, or a pinned coordinate "
        "frame differs from the reference orientation frame",
    ),
    Code("geo-kind", "an argument is a relation of the wrong kind (or not a relation)"),
    Code(
        "geo-name",
        "a name is not a valid name (an empty string, or a bare name no constraint of "
        "its constrained type variable allows)",
    ),
    Code(
        "geo-unchecked",
        "a name is not a literal (plain str, Any, a type variable): the constraint is "
        "left to the runtime. Off by default",
        default_enabled=False,
    ),
    Code("geo-plugin", "the plugin met something it could not analyse and skipped it"),
)


# --------------------------------------------------------------------------
# Relations.
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Relation:
    """A relation class: its slots in the paper's order and what its numbers are.

    ``pinned`` names a slot pair that must be equal for every instance: the
    coordinate frame of an orientation or pose is its reference orientation
    frame (decision of the contract).
    """

    name: str
    slots: tuple[Slot, ...]
    coordinate: bool
    summary: str
    shape: tuple[int, ...] | None = None
    numbers: str = ""
    pinned: tuple[Slot, Slot] | None = None
    coordinate_of: str | None = None  # the semantic relation of a Coord class
    components: tuple[str, ...] = ()  # named 3-vector parts, for 6-vectors

    @property
    def pinned_constraint(self) -> Constraint | None:
        """The construction-time constraint ``given = expected`` of ``pinned``."""
        if self.pinned is None:
            return None
        given, expected = self.pinned
        return Constraint(("self", given), ("self", expected))


def _coord(
    name: str,
    slots: str,
    summary: str,
    shape: tuple[int, ...],
    numbers: str,
    pinned: tuple[Slot, Slot] | None = None,
    components: tuple[str, ...] = (),
) -> tuple[Relation, Relation]:
    """A coordinate relation and its semantic relation (the same minus coord_frame)."""
    slot_names = tuple(slots.split())
    semantic = Relation(name, slot_names, coordinate=False, summary=summary)
    coordinate = Relation(
        name + "Coord",
        (*slot_names, "coord_frame"),
        coordinate=True,
        summary=summary + ", in coordinate frame [coord_frame]",
        shape=shape,
        numbers=numbers,
        pinned=pinned,
        coordinate_of=name,
        components=components,
    )
    return semantic, coordinate


_RELATION_ROWS: Final = (
    _coord(
        "Position",
        "point body ref_point ref_body",
        "position of point|body w.r.t. ref_point|ref_body",
        (3,),
        "p = x_point - x_ref_point",
    ),
    _coord(
        "Orientation",
        "orientation_frame body ref_orientation_frame ref_body",
        "orientation of [orientation_frame]|body w.r.t. [ref_orientation_frame]|ref_body",
        (3, 3),
        "rotation matrix R (columns: the axes of the orientation frame in the reference one)",
        pinned=("coord_frame", "ref_orientation_frame"),
    ),
    _coord(
        "Pose",
        "point orientation_frame body ref_point ref_orientation_frame ref_body",
        "pose of (point,[orientation_frame])|body w.r.t. "
        "(ref_point,[ref_orientation_frame])|ref_body",
        (4, 4),
        "homogeneous transform T = [R p; 0 1]",
        pinned=("coord_frame", "ref_orientation_frame"),
    ),
    _coord(
        "LinearVelocity",
        "point body ref_body",
        "linear velocity of point|body w.r.t. ref_body",
        (3,),
        "v",
    ),
    _coord(
        "AngularVelocity",
        "body ref_body",
        "angular velocity of body w.r.t. ref_body",
        (3,),
        "w",
    ),
    _coord(
        "Twist",
        "point body ref_body",
        "twist of body w.r.t. ref_body, velocity reference point point|body",
        (6,),
        "[v; w]",
        components=("linear", "angular"),
    ),
    _coord("Force", "body ref_body", "force on body applied by ref_body", (3,), "f"),
    _coord(
        "Torque",
        "point body ref_body",
        "torque about point|body on body applied by ref_body",
        (3,),
        "t",
    ),
    _coord(
        "Wrench",
        "point body ref_body",
        "wrench on body applied by ref_body, reference point point|body",
        (6,),
        "[f; t]",
        components=("force", "torque"),
    ),
    # Accelerations, gravity and specific force (shared/design/dynamics.md).
    _coord(
        "AngularAcceleration",
        "body ref_body",
        "angular acceleration of body w.r.t. ref_body",
        (3,),
        "alpha = d/dt w",
    ),
    _coord(
        "LinearAcceleration",
        "point body ref_body",
        "linear (classical) acceleration of point|body w.r.t. ref_body",
        (3,),
        "a: the second derivative, in ref_body, of the position of the material point",
    ),
    _coord(
        "SpatialAcceleration",
        "point body ref_body",
        "spatial acceleration of body w.r.t. ref_body, reference point point|body",
        (6,),
        "[a'; alpha] with a' = a - w x v (Featherstone; the order of a twist)",
    ),
    _coord(
        "SpecificForce",
        "point body ref_body",
        "specific force at point|body w.r.t. the inertial body ref_body",
        (3,),
        "f = a - g: what an accelerometer reads",
    ),
    _coord("Gravity", "ref_body", "gravity of ref_body", (3,), "g"),
)

#: Every relation class by name, semantic and coordinate.
RELATIONS: Final[dict[str, Relation]] = {
    relation.name: relation for pair in _RELATION_ROWS for relation in pair
}


# --------------------------------------------------------------------------
# Operations.
# --------------------------------------------------------------------------

Ref = tuple[str, Slot]  # (operand, slot); the operand "self" is the subject

#: The "slot" of a name parameter: the name itself (``Ref`` ``("body", NAME)``).
NAME: Final = "name"

#: Parameter kinds that are not relations: a real number (``dt``), a real number or an
#: array of them broadcasting over the batch (a factor), a name (a literal string).
VALUE_KINDS: Final = ("float", "scalar", "name")


@dataclass(frozen=True)
class Constraint:
    """An equality of two names: ``given`` must equal ``expected``."""

    given: Ref
    expected: Ref

    @property
    def family(self) -> str:
        """The error code: coordinate frame if either side is one, else the slot's."""
        slots = (self.given[1], self.expected[1])
        if "coord_frame" in slots:
            return "geo-coord-frame"
        return _SLOT_FAMILY[self.expected[1]]


@dataclass(frozen=True)
class Param:
    """A parameter of an operation: a relation class name, or one of ``VALUE_KINDS``.

    A ``"name"`` parameter is a name (a non-empty string) that fills a result slot:
    the result refers to it as ``(param, NAME)``; it is named after the slot it
    names (``body``), so that messages use the slot's words.
    """

    name: str
    kind: str

    @property
    def is_relation(self) -> bool:
        return self.kind in RELATIONS

    @property
    def is_name(self) -> bool:
        return self.kind == "name"


@dataclass(frozen=True)
class Result:
    """The result: a relation whose slots are taken from the operands, or a float."""

    kind: str
    slots: tuple[Ref, ...] = ()


@dataclass(frozen=True)
class Form:
    """One alternative form of an operation's arguments: its constraints choose its kernel.

    An operation with forms holds its common constraints in ``constraints``; a call
    must also satisfy every constraint of at least one form, the first that fits
    in table order gives the kernel, and a call that fits none is refused with
    ``form_error``.
    """

    name: str
    constraints: tuple[Constraint, ...]
    kernel: str | None


@dataclass(frozen=True)
class Operation:
    """A method (or class method) of a relation, with its constraints and result.

    A dunder ``name`` (``__add__``) is an operator: ``a + b`` calls it.
    """

    owner: str
    name: str
    params: tuple[Param, ...]
    constraints: tuple[Constraint, ...]
    result: Result
    kernel: str | None
    doc: str
    classmethod: bool = False
    forms: tuple[Form, ...] = ()

    @property
    def label(self) -> str:
        """The name used in messages, e.g. ``PositionCoord.change_point``."""
        return f"{self.owner}.{self.name}"

    @property
    def relation_params(self) -> tuple[Param, ...]:
        return tuple(p for p in self.params if p.is_relation)

    @property
    def name_params(self) -> tuple[Param, ...]:
        return tuple(p for p in self.params if p.is_name)

    @property
    def number_params(self) -> tuple[Param, ...]:
        """The parameters the kernel takes after the operands' numbers (``dt``, a factor)."""
        return tuple(p for p in self.params if not (p.is_relation or p.is_name))

    @property
    def is_operator(self) -> bool:
        return self.name.startswith("__")

    @property
    def operands(self) -> tuple[str, ...]:
        """The operands that carry names: the subject (unless a class method), then params."""
        own = () if self.classmethod else ("self",)
        return own + tuple(p.name for p in self.relation_params)

    def operand_kind(self, operand: str) -> str:
        if operand == "self":
            return self.owner
        for param in self.params:
            if param.name == operand:
                return param.kind
        raise KeyError(operand)


def _ref(text: str) -> Ref:
    """``"self.point"``, or a bare parameter name (a name parameter) as ``(param, NAME)``."""
    operand, dot, slot = text.strip().partition(".")
    if not dot:
        return operand, NAME
    if slot not in SLOT_LABELS:
        raise ValueError(f"rules table: unknown slot in {text!r}")
    return operand, slot


def _parse_constraints(text: str) -> tuple[Constraint, ...]:
    constraints = []
    for clause in filter(None, (c.strip() for c in text.split(";"))):
        given, _, expected = clause.partition("=")
        constraints.append(Constraint(_ref(given), _ref(expected)))
    return tuple(constraints)


def _parse_result(kind: str, slots: str) -> Result:
    if kind == "float":
        return Result("float")
    refs = tuple(_ref(s) for s in slots.split(","))
    if len(refs) != len(RELATIONS[kind].slots):
        raise ValueError(f"rules table: {kind} result needs {len(RELATIONS[kind].slots)} slots")
    return Result(kind, refs)


def _op(
    owner: str,
    name: str,
    params: str,
    constraints: str,
    result: tuple[str, str],
    kernel: str | None,
    doc: str,
    *,
    classmethod: bool = False,
    semantic: bool = True,
    forms: tuple[tuple[str, str, str], ...] = (),
) -> list[Operation]:
    """One row: the coordinate operation and, unless ``semantic=False``, its semantic twin.

    ``params`` is ``"name: Kind, ..."``. The semantic twin drops every constraint
    on a coordinate frame and the result's coordinate frame, and has no kernel.
    ``forms`` are ``(name, constraints, kernel)`` alternatives (see ``Form``).
    """
    parsed = tuple(
        Param(n.strip(), k.strip())
        for n, _, k in (p.partition(":") for p in params.split(","))
        if n.strip()
    )
    coordinate = Operation(
        owner,
        name,
        parsed,
        _parse_constraints(constraints),
        _parse_result(*result),
        kernel,
        doc,
        classmethod=classmethod,
        forms=tuple(Form(n, _parse_constraints(c), k) for n, c, k in forms),
    )
    rows = [coordinate]
    if semantic:
        semantic_of = {r.name: r.coordinate_of for r in RELATIONS.values() if r.coordinate_of}
        rows.append(
            Operation(
                semantic_of[owner],
                name,
                tuple(Param(p.name, semantic_of.get(p.kind, p.kind)) for p in parsed),
                tuple(
                    c
                    for c in coordinate.constraints
                    if "coord_frame" not in (c.given[1], c.expected[1])
                ),
                Result(
                    semantic_of.get(coordinate.result.kind, coordinate.result.kind),
                    _without_coordinate_frame(coordinate.result),
                ),
                None,
                doc,
                classmethod=classmethod,
            )
        )
    return rows


def _without_coordinate_frame(result: Result) -> tuple[Ref, ...]:
    """A result's slots minus the one that fills its coordinate frame."""
    if result.kind not in RELATIONS or not RELATIONS[result.kind].coordinate:
        return result.slots
    position = RELATIONS[result.kind].slots.index("coord_frame")
    return result.slots[:position] + result.slots[position + 1 :]


def _self_slots(relation: str, **overrides: str) -> str:
    """The subject's slots of ``relation`` in order, some replaced."""
    return ", ".join(overrides.get(s, f"self.{s}") for s in RELATIONS[relation].slots)


# The rotation change of coordinate frame, shared by every vector relation.
_CCF_PARAMS = "orientation: OrientationCoord"
_CCF_CONSTRAINTS = "orientation.orientation_frame = self.coord_frame"
_CCF_DOC = (
    "Express the same relation in another coordinate frame [s], given the orientation "
    "of the current coordinate frame w.r.t. [s]. Instantaneous: no body constraint."
)


def _change_coordinate_frame(owner: str, kernel: str) -> list[Operation]:
    return _op(
        owner,
        "change_coordinate_frame",
        _CCF_PARAMS,
        _CCF_CONSTRAINTS,
        (owner, _self_slots(owner, coord_frame="orientation.ref_orientation_frame")),
        kernel,
        _CCF_DOC,
        semantic=False,
    )


#: The vector relations with arithmetic of like relations (second edition).
ARITHMETIC: Final = (
    "PositionCoord",
    "LinearVelocityCoord",
    "AngularVelocityCoord",
    "TwistCoord",
    "ForceCoord",
    "TorqueCoord",
    "WrenchCoord",
    # and the accelerations (dynamics.md)
    "AngularAccelerationCoord",
    "LinearAccelerationCoord",
    "SpatialAccelerationCoord",
    "SpecificForceCoord",
    "GravityCoord",
)


def _arithmetic(owner: str) -> list[Operation]:
    """``a + b``, ``a - b`` (every slot of b equal to a's), ``k * a``, ``a * k``, ``a / k``.

    The arithmetic of estimates of one and the same relation (an error, an average,
    a filter): the names are kept. ``k`` is a real number or an array of them
    broadcasting over the batch. No unary minus (it would read as an inverse).
    """
    like = "; ".join(f"other.{slot} = self.{slot}" for slot in RELATIONS[owner].slots)
    same = (owner, _self_slots(owner))
    rows = []
    for name, kernel, what in (
        ("__add__", "add", "The sum of two estimates of the same relation: x + x_other."),
        ("__sub__", "subtract", "The difference of two estimates of the same relation."),
    ):
        rows += _op(owner, name, f"other: {owner}", like, same, kernel, what, semantic=False)
    for name, kernel, what in (
        ("__mul__", "scale", "The relation scaled by a real factor k (or a batch of them)."),
        ("__rmul__", "scale", "k * x: the relation scaled by a real factor k (or a batch)."),
        ("__truediv__", "divide", "The relation divided by a non-zero real factor k."),
    ):
        rows += _op(owner, name, "factor: scalar", "", same, kernel, what, semantic=False)
    return rows


_ROWS: list[Operation] = [
    # ---------------------------------------------------------------- Position
    *_op(
        "PositionCoord",
        "inverse",
        "",
        "",
        ("PositionCoord", "self.ref_point, self.ref_body, self.point, self.body, self.coord_frame"),
        "negate",
        "The position of the reference point w.r.t. the point: -p.",
    ),
    *_op(
        "PositionCoord",
        "compose",
        "other: PositionCoord",
        "other.point = self.ref_point; other.body = self.ref_body; "
        "other.coord_frame = self.coord_frame",
        (
            "PositionCoord",
            "self.point, self.body, other.ref_point, other.ref_body, self.coord_frame",
        ),
        "add",
        "Chain e|C w.r.t. f|D with f|D w.r.t. g|E into e|C w.r.t. g|E: p + p_other.",
    ),
    *_op(
        "PositionCoord",
        "change_point",
        "position: PositionCoord",
        "position.ref_point = self.point; position.body = self.body; "
        "position.ref_body = self.body; position.coord_frame = self.coord_frame",
        (
            "PositionCoord",
            "position.point, self.body, self.ref_point, self.ref_body, self.coord_frame",
        ),
        "add",
        "Move the point from e|C to e2|C, given the position of e2|C w.r.t. e|C: p_arg + p.",
    ),
    *_op(
        "PositionCoord",
        "change_reference_point",
        "position: PositionCoord",
        "position.point = self.ref_point; position.body = self.ref_body; "
        "position.ref_body = self.ref_body; position.coord_frame = self.coord_frame",
        (
            "PositionCoord",
            "self.point, self.body, position.ref_point, self.ref_body, self.coord_frame",
        ),
        "add",
        "Move the reference point from f|D to f2|D, given the position of f|D w.r.t. "
        "f2|D: p + p_arg.",
    ),
    *_change_coordinate_frame("PositionCoord", "rotate_vector"),
    *_op(
        "PositionCoord",
        "as_point_of",
        "body: name",
        "",
        ("PositionCoord", _self_slots("PositionCoord", body="body")),
        "same",
        "The same position, of the point of another body coinciding with e at this "
        "instant: e|body w.r.t. f|D, p unchanged. For positions only: coinciding points "
        "of different bodies have different velocities.",
    ),
    *_op(
        "PositionCoord",
        "as_reference_point_of",
        "ref_body: name",
        "",
        ("PositionCoord", _self_slots("PositionCoord", ref_body="ref_body")),
        "same",
        "The same position, w.r.t. the point of another body coinciding with f at this "
        "instant: e|C w.r.t. f|ref_body, p unchanged.",
    ),
    # ------------------------------------------------------------- Orientation
    *_op(
        "OrientationCoord",
        "inverse",
        "",
        "",
        (
            "OrientationCoord",
            "self.ref_orientation_frame, self.ref_body, self.orientation_frame, self.body, "
            "self.orientation_frame",
        ),
        "transpose",
        "The orientation of the reference frame w.r.t. the frame: R^T.",
    ),
    *_op(
        "OrientationCoord",
        "compose",
        "other: OrientationCoord",
        "other.orientation_frame = self.ref_orientation_frame; other.body = self.ref_body",
        (
            "OrientationCoord",
            "self.orientation_frame, self.body, other.ref_orientation_frame, other.ref_body, "
            "other.coord_frame",
        ),
        "matmul_other_self",
        "Chain [a]|C w.r.t. [b]|D with [b]|D w.r.t. [c]|E into [a]|C w.r.t. [c]|E: R_other R.",
    ),
    *_op(
        "OrientationCoord",
        "change_orientation_frame",
        "orientation: OrientationCoord",
        "orientation.ref_orientation_frame = self.orientation_frame; "
        "orientation.body = self.body; orientation.ref_body = self.body",
        (
            "OrientationCoord",
            "orientation.orientation_frame, self.body, self.ref_orientation_frame, "
            "self.ref_body, self.coord_frame",
        ),
        "matmul_self_other",
        "Move the orientation frame from [a]|C to [a2]|C, given the orientation of [a2]|C "
        "w.r.t. [a]|C: R R_arg.",
    ),
    *_op(
        "OrientationCoord",
        "change_reference_orientation_frame",
        "orientation: OrientationCoord",
        "orientation.orientation_frame = self.ref_orientation_frame; "
        "orientation.body = self.ref_body; orientation.ref_body = self.ref_body",
        (
            "OrientationCoord",
            "self.orientation_frame, self.body, orientation.ref_orientation_frame, "
            "self.ref_body, orientation.coord_frame",
        ),
        "matmul_other_self",
        "Move the reference orientation frame from [b]|D to [b2]|D, given the orientation "
        "of [b]|D w.r.t. [b2]|D: R_arg R.",
    ),
    # -------------------------------------------------------------------- Pose
    *_op(
        "PoseCoord",
        "inverse",
        "",
        "",
        (
            "PoseCoord",
            "self.ref_point, self.ref_orientation_frame, self.ref_body, self.point, "
            "self.orientation_frame, self.body, self.orientation_frame",
        ),
        "pose_inverse",
        "The pose of the reference frame w.r.t. the frame: [R^T, -R^T p].",
    ),
    *_op(
        "PoseCoord",
        "compose",
        "other: PoseCoord",
        "other.point = self.ref_point; other.orientation_frame = self.ref_orientation_frame; "
        "other.body = self.ref_body",
        (
            "PoseCoord",
            "self.point, self.orientation_frame, self.body, other.ref_point, "
            "other.ref_orientation_frame, other.ref_body, other.coord_frame",
        ),
        "matmul_other_self",
        "Chain (e,[a])|C w.r.t. (f,[b])|D with (f,[b])|D w.r.t. (g,[c])|E: T_other T.",
    ),
    *_op(
        "PoseCoord",
        "change_point",
        "position: PositionCoord",
        "position.ref_point = self.point; position.body = self.body; "
        "position.ref_body = self.body; position.coord_frame = self.coord_frame",
        ("PoseCoord", _self_slots("PoseCoord", point="position.point")),
        "pose_translate",
        "Move the point from e|C to e2|C, given the position of e2|C w.r.t. e|C in [b]: "
        "p + p_arg, R unchanged.",
    ),
    *_op(
        "PoseCoord",
        "change_reference_point",
        "position: PositionCoord",
        "position.point = self.ref_point; position.body = self.ref_body; "
        "position.ref_body = self.ref_body; position.coord_frame = self.coord_frame",
        ("PoseCoord", _self_slots("PoseCoord", ref_point="position.ref_point")),
        "pose_translate",
        "Move the reference point from f|D to f2|D, given the position of f|D w.r.t. f2|D "
        "in [b]: p + p_arg, R unchanged.",
    ),
    *_op(
        "PoseCoord",
        "change_orientation_frame",
        "orientation: OrientationCoord",
        "orientation.ref_orientation_frame = self.orientation_frame; "
        "orientation.body = self.body; orientation.ref_body = self.body",
        ("PoseCoord", _self_slots("PoseCoord", orientation_frame="orientation.orientation_frame")),
        "pose_rotate_frame",
        "Move the orientation frame from [a]|C to [a2]|C, given the orientation of [a2]|C "
        "w.r.t. [a]|C: R R_arg, p unchanged.",
    ),
    *_op(
        "PoseCoord",
        "change_reference_orientation_frame",
        "orientation: OrientationCoord",
        "orientation.orientation_frame = self.ref_orientation_frame; "
        "orientation.body = self.ref_body; orientation.ref_body = self.ref_body",
        (
            "PoseCoord",
            _self_slots(
                "PoseCoord",
                ref_orientation_frame="orientation.ref_orientation_frame",
                coord_frame="orientation.coord_frame",
            ),
        ),
        "pose_rotate_reference",
        "Move the reference orientation frame from [b]|D to [b2]|D, given the orientation "
        "of [b]|D w.r.t. [b2]|D: R_arg R and R_arg p (the pinned coordinate frame follows).",
    ),
    *_op(
        "PoseCoord",
        "position",
        "",
        "",
        ("PositionCoord", "self.point, self.body, self.ref_point, self.ref_body, self.coord_frame"),
        "pose_position",
        "The position part: e|C w.r.t. f|D in [b].",
    ),
    *_op(
        "PoseCoord",
        "orientation",
        "",
        "",
        (
            "OrientationCoord",
            "self.orientation_frame, self.body, self.ref_orientation_frame, self.ref_body, "
            "self.coord_frame",
        ),
        "pose_orientation",
        "The orientation part: [a]|C w.r.t. [b]|D.",
    ),
    *_op(
        "PoseCoord",
        "from_position_orientation",
        "position: PositionCoord, orientation: OrientationCoord",
        "position.body = orientation.body; position.ref_body = orientation.ref_body; "
        "position.coord_frame = orientation.coord_frame",
        (
            "PoseCoord",
            "position.point, orientation.orientation_frame, position.body, position.ref_point, "
            "orientation.ref_orientation_frame, position.ref_body, orientation.coord_frame",
        ),
        "pose_from_parts",
        "Assemble a pose from its position and orientation parts: [R p; 0 1].",
        classmethod=True,
    ),
    *_op(
        "PoseCoord",
        "transform",
        "position: PositionCoord",
        "position.ref_point = self.point; position.ref_body = self.body; "
        "position.coord_frame = self.orientation_frame",
        (
            "PositionCoord",
            "position.point, position.body, self.ref_point, self.ref_body, self.coord_frame",
        ),
        "pose_transform",
        "Map the position of x|X w.r.t. e|C in [a] to x|X w.r.t. f|D in [b]: R p_arg + p.",
    ),
    # ----------------------------------------------- Linear and angular velocity
    *_op(
        "LinearVelocityCoord",
        "inverse",
        "",
        "",
        ("LinearVelocityCoord", "self.point, self.ref_body, self.body, self.coord_frame"),
        "negate",
        "The velocity of D w.r.t. C at the point of D coinciding with e: -v.",
    ),
    *_op(
        "LinearVelocityCoord",
        "compose",
        "other: LinearVelocityCoord",
        "other.point = self.point; other.body = self.ref_body; "
        "other.coord_frame = self.coord_frame",
        ("LinearVelocityCoord", "self.point, self.body, other.ref_body, self.coord_frame"),
        "add",
        "Chain e|C w.r.t. D with e|D w.r.t. E into e|C w.r.t. E: v + v_other.",
    ),
    *_change_coordinate_frame("LinearVelocityCoord", "rotate_vector"),
    *_op(
        "LinearVelocityCoord",
        "change_point",
        "position: PositionCoord, angular_velocity: AngularVelocityCoord",
        "position.ref_point = self.point; position.body = self.body; "
        "position.ref_body = self.body; position.coord_frame = self.coord_frame; "
        "angular_velocity.body = self.body; angular_velocity.ref_body = self.ref_body; "
        "angular_velocity.coord_frame = self.coord_frame",
        ("LinearVelocityCoord", _self_slots("LinearVelocityCoord", point="position.point")),
        "velocity_change_point",
        "Move the point from e|C to e2|C, given the position of e2|C w.r.t. e|C and the "
        "angular velocity of C w.r.t. D: v + w x p_arg.",
    ),
    *_op(
        "AngularVelocityCoord",
        "inverse",
        "",
        "",
        ("AngularVelocityCoord", "self.ref_body, self.body, self.coord_frame"),
        "negate",
        "The angular velocity of D w.r.t. C: -w.",
    ),
    *_op(
        "AngularVelocityCoord",
        "compose",
        "other: AngularVelocityCoord",
        "other.body = self.ref_body; other.coord_frame = self.coord_frame",
        ("AngularVelocityCoord", "self.body, other.ref_body, self.coord_frame"),
        "add",
        "Chain C w.r.t. D with D w.r.t. E into C w.r.t. E: w + w_other.",
    ),
    *_change_coordinate_frame("AngularVelocityCoord", "rotate_vector"),
    # ------------------------------------------------------------------- Twist
    *_op(
        "TwistCoord",
        "inverse",
        "",
        "",
        ("TwistCoord", "self.point, self.ref_body, self.body, self.coord_frame"),
        "negate",
        "The twist of D w.r.t. C at the point of D coinciding with e: -[v; w].",
    ),
    *_op(
        "TwistCoord",
        "compose",
        "other: TwistCoord",
        "other.point = self.point; other.body = self.ref_body; "
        "other.coord_frame = self.coord_frame",
        ("TwistCoord", "self.point, self.body, other.ref_body, self.coord_frame"),
        "add",
        "Chain C w.r.t. D with D w.r.t. E, both at point e: [v; w] + [v; w]_other.",
    ),
    *_change_coordinate_frame("TwistCoord", "rotate_pair"),
    *_op(
        "TwistCoord",
        "change_point",
        "position: PositionCoord",
        "position.ref_point = self.point; position.body = self.body; "
        "position.ref_body = self.body; position.coord_frame = self.coord_frame",
        ("TwistCoord", _self_slots("TwistCoord", point="position.point")),
        "twist_change_point",
        "Move the velocity reference point from e|C to e2|C, given the position of e2|C "
        "w.r.t. e|C: v' = v + w x p_arg, w' = w.",
    ),
    *_op(
        "TwistCoord",
        "from_velocities",
        "linear: LinearVelocityCoord, angular: AngularVelocityCoord",
        "linear.body = angular.body; linear.ref_body = angular.ref_body; "
        "linear.coord_frame = angular.coord_frame",
        (
            "TwistCoord",
            "linear.point, linear.body, linear.ref_body, linear.coord_frame",
        ),
        "stack_pair",
        "Assemble a twist from the linear velocity of its point and the angular velocity.",
        classmethod=True,
    ),
    *_op(
        "TwistCoord",
        "linear",
        "",
        "",
        ("LinearVelocityCoord", _self_slots("TwistCoord")),
        "first_half",
        "The linear velocity part: of the twist's point.",
    ),
    *_op(
        "TwistCoord",
        "angular",
        "",
        "",
        ("AngularVelocityCoord", "self.body, self.ref_body, self.coord_frame"),
        "second_half",
        "The angular velocity part.",
    ),
    *_op(
        "TwistCoord",
        "power",
        "wrench: WrenchCoord",
        "wrench.point = self.point; wrench.body = self.body; wrench.ref_body = self.ref_body; "
        "wrench.coord_frame = self.coord_frame",
        ("float", ""),
        "power",
        "The power of the wrench on the twist: v.f + w.t.",
        semantic=False,
    ),
    *_op(
        "PoseCoord",
        "integrate",
        "twist: TwistCoord, dt: float",
        "twist.body = self.body; twist.ref_body = self.ref_body",
        ("PoseCoord", _self_slots("PoseCoord")),
        None,
        "Move the pose along the twist of C w.r.t. D for dt seconds, exactly: the twist is "
        "held constant in the form it is given, and its names choose the formula. Body "
        "twist (point e, in [a]): T exp([xi] dt), a screw motion (wheel odometry). Mixed "
        "twist (point e, in [b]): p + v dt, exp([w]x dt) R. Spatial twist (point f, the "
        "point of C coinciding with the reference point, in [b]): exp([xi] dt) T.",
        semantic=False,
        forms=(
            (
                "body twist",
                "twist.point = self.point; twist.coord_frame = self.orientation_frame",
                "pose_integrate_body",
            ),
            (
                "mixed twist",
                "twist.point = self.point; twist.coord_frame = self.ref_orientation_frame",
                "pose_integrate_mixed",
            ),
            (
                "spatial twist",
                "twist.point = self.ref_point; twist.coord_frame = self.ref_orientation_frame",
                "pose_integrate_spatial",
            ),
        ),
    ),
    # ------------------------------------------------- Force, torque and wrench
    *_op(
        "ForceCoord",
        "inverse",
        "",
        "",
        ("ForceCoord", "self.ref_body, self.body, self.coord_frame"),
        "negate",
        "Action-reaction: the force on D applied by C, -f.",
    ),
    *_change_coordinate_frame("ForceCoord", "rotate_vector"),
    *_op(
        "TorqueCoord",
        "inverse",
        "",
        "",
        ("TorqueCoord", "self.point, self.ref_body, self.body, self.coord_frame"),
        "negate",
        "Action-reaction: the torque on D applied by C about the same point, -t.",
    ),
    *_change_coordinate_frame("TorqueCoord", "rotate_vector"),
    *_op(
        "TorqueCoord",
        "change_point",
        "position: PositionCoord, force: ForceCoord",
        "position.ref_point = self.point; position.body = self.body; "
        "position.ref_body = self.body; position.coord_frame = self.coord_frame; "
        "force.body = self.body; force.ref_body = self.ref_body; "
        "force.coord_frame = self.coord_frame",
        ("TorqueCoord", _self_slots("TorqueCoord", point="position.point")),
        "torque_change_point",
        "Move the point from e|C to e2|C, given the position of e2|C w.r.t. e|C and the "
        "force: t - p_arg x f.",
    ),
    *_op(
        "WrenchCoord",
        "inverse",
        "",
        "",
        ("WrenchCoord", "self.point, self.ref_body, self.body, self.coord_frame"),
        "negate",
        "Action-reaction: the wrench on D applied by C, -[f; t].",
    ),
    *_change_coordinate_frame("WrenchCoord", "rotate_pair"),
    *_op(
        "WrenchCoord",
        "change_point",
        "position: PositionCoord",
        "position.ref_point = self.point; position.body = self.body; "
        "position.ref_body = self.body; position.coord_frame = self.coord_frame",
        ("WrenchCoord", _self_slots("WrenchCoord", point="position.point")),
        "wrench_change_point",
        "Move the reference point from e|C to e2|C, given the position of e2|C w.r.t. "
        "e|C: f' = f, t' = t - p_arg x f.",
    ),
    *_op(
        "WrenchCoord",
        "from_force_torque",
        "force: ForceCoord, torque: TorqueCoord",
        "force.body = torque.body; force.ref_body = torque.ref_body; "
        "force.coord_frame = torque.coord_frame",
        ("WrenchCoord", "torque.point, force.body, force.ref_body, force.coord_frame"),
        "stack_pair",
        "Assemble a wrench from a force and the torque about the wrench's point.",
        classmethod=True,
    ),
    *_op(
        "WrenchCoord",
        "force",
        "",
        "",
        ("ForceCoord", "self.body, self.ref_body, self.coord_frame"),
        "first_half",
        "The force part.",
    ),
    *_op(
        "WrenchCoord",
        "torque",
        "",
        "",
        ("TorqueCoord", _self_slots("WrenchCoord")),
        "second_half",
        "The torque part: about the wrench's point.",
    ),
]


# -------------------------------------------------- Accelerations (dynamics.md)
#: The acceleration relations (the classical and spatial families, specific force and
#: gravity), semantic and coordinate: their kind errors hint at the conversions between
#: them (``_hints``).
ACCELERATIONS: Final = tuple(
    name
    for base in (
        "AngularAcceleration",
        "LinearAcceleration",
        "SpatialAcceleration",
        "SpecificForce",
        "Gravity",
    )
    for name in (base, base + "Coord")
)

#: A point's acceleration moved to another point of the same body: the constraints of
#: ``LinearAccelerationCoord.change_point`` and ``SpecificForceCoord.change_point``.
_ACCELERATION_CHANGE_POINT: Final = (
    "position: PositionCoord, angular_velocity: AngularVelocityCoord, "
    "angular_acceleration: AngularAccelerationCoord",
    "position.ref_point = self.point; position.body = self.body; "
    "position.ref_body = self.body; position.coord_frame = self.coord_frame; "
    "angular_velocity.body = self.body; angular_velocity.ref_body = self.ref_body; "
    "angular_acceleration.body = self.body; angular_acceleration.ref_body = self.ref_body; "
    "angular_velocity.coord_frame = self.coord_frame; "
    "angular_acceleration.coord_frame = self.coord_frame",
)

#: Why an operation takes arguments a reader may expect it not to need, by label: the
#: message of a call that leaves them out, at run time (``SemanticError``, ``geo-kind``)
#: and in mypy (a note beside its missing-argument error).
MISSING_ARGUMENTS: Final = {
    f"{owner}.inverse": (
        "{operation}: the inverse of a classical acceleration is not its negation: it "
        "needs the angular velocity of the body w.r.t. the reference body and the "
        "velocity of the point (the Coriolis term 2 w x v): "
        "inverse(angular_velocity, velocity)"
    )
    for owner in ("LinearAccelerationCoord", "LinearAcceleration")
}


def format_missing_arguments(operation: Operation) -> str | None:
    """The message of a call of ``operation`` without its arguments, if the table has one."""
    template = MISSING_ARGUMENTS.get(operation.label)
    return None if template is None else template.format(operation=operation.label)


def _acceleration_rows() -> list[Operation]:
    """The operations of ``dynamics.md``: angular, classical and spatial accelerations,
    specific force and gravity."""
    return [
        # ------------------------------------------------ Angular acceleration
        *_op(
            "AngularAccelerationCoord",
            "inverse",
            "",
            "",
            ("AngularAccelerationCoord", "self.ref_body, self.body, self.coord_frame"),
            "negate",
            "The angular acceleration of D w.r.t. C: -alpha.",
        ),
        *_op(
            "AngularAccelerationCoord",
            "compose",
            "other: AngularAccelerationCoord, other_angular_velocity: AngularVelocityCoord, "
            "angular_velocity: AngularVelocityCoord",
            "other.body = self.ref_body; "
            "other_angular_velocity.body = other.body; "
            "other_angular_velocity.ref_body = other.ref_body; "
            "angular_velocity.body = self.body; angular_velocity.ref_body = self.ref_body; "
            "other.coord_frame = self.coord_frame; "
            "other_angular_velocity.coord_frame = self.coord_frame; "
            "angular_velocity.coord_frame = self.coord_frame",
            ("AngularAccelerationCoord", "self.body, other.ref_body, self.coord_frame"),
            "angular_acceleration_compose",
            "Chain C w.r.t. D with D w.r.t. E into C w.r.t. E, given the angular velocities "
            "of D w.r.t. E and of C w.r.t. D: alpha + alpha_other + w_other x w.",
        ),
        *_change_coordinate_frame("AngularAccelerationCoord", "rotate_vector"),
        # ------------------------------------------ Linear (classical) acceleration
        *_op(
            "LinearAccelerationCoord",
            "change_point",
            _ACCELERATION_CHANGE_POINT[0],
            _ACCELERATION_CHANGE_POINT[1],
            (
                "LinearAccelerationCoord",
                _self_slots("LinearAccelerationCoord", point="position.point"),
            ),
            "acceleration_change_point",
            "Move the point from e|C to e2|C, given the position of e2|C w.r.t. e|C and the "
            "angular velocity and acceleration of C w.r.t. D: a + alpha x p + w x (w x p).",
        ),
        *_op(
            "LinearAccelerationCoord",
            "compose",
            "other: LinearAccelerationCoord, other_angular_velocity: AngularVelocityCoord, "
            "velocity: LinearVelocityCoord",
            "other.point = self.point; other.body = self.ref_body; "
            "other_angular_velocity.body = self.ref_body; "
            "other_angular_velocity.ref_body = other.ref_body; "
            "velocity.point = self.point; velocity.body = self.body; "
            "velocity.ref_body = self.ref_body; "
            "other.coord_frame = self.coord_frame; "
            "other_angular_velocity.coord_frame = self.coord_frame; "
            "velocity.coord_frame = self.coord_frame",
            ("LinearAccelerationCoord", "self.point, self.body, other.ref_body, self.coord_frame"),
            "acceleration_compose",
            "Chain e|C w.r.t. D with e|D (the point of D coinciding with e) w.r.t. E into "
            "e|C w.r.t. E, given the angular velocity of D w.r.t. E and the velocity of e|C "
            "w.r.t. D: a + a_other + 2 w_other x v (Coriolis).",
        ),
        *_op(
            "LinearAccelerationCoord",
            "inverse",
            "angular_velocity: AngularVelocityCoord, velocity: LinearVelocityCoord",
            "angular_velocity.body = self.body; angular_velocity.ref_body = self.ref_body; "
            "velocity.point = self.point; velocity.body = self.body; "
            "velocity.ref_body = self.ref_body; "
            "angular_velocity.coord_frame = self.coord_frame; "
            "velocity.coord_frame = self.coord_frame",
            ("LinearAccelerationCoord", "self.point, self.ref_body, self.body, self.coord_frame"),
            "acceleration_inverse",
            "The acceleration of e|D (the point of D coinciding with e) w.r.t. C, given the "
            "angular velocity of C w.r.t. D and the velocity of e|C w.r.t. D: -a + 2 w x v. "
            "Not the negation: the Coriolis term.",
        ),
        *_change_coordinate_frame("LinearAccelerationCoord", "rotate_vector"),
        *_op(
            "LinearAccelerationCoord",
            "from_specific_force",
            "specific_force: SpecificForceCoord, gravity: GravityCoord",
            "gravity.ref_body = specific_force.ref_body; "
            "gravity.coord_frame = specific_force.coord_frame",
            (
                "LinearAccelerationCoord",
                "specific_force.point, specific_force.body, specific_force.ref_body, "
                "specific_force.coord_frame",
            ),
            "add",
            "The acceleration of e|C w.r.t. the inertial body W from the specific force at "
            "e|C and the gravity of W, in one coordinate frame: f + g.",
            classmethod=True,
        ),
        *_op(
            "LinearAccelerationCoord",
            "specific_force",
            "gravity: GravityCoord",
            "self.ref_body = gravity.ref_body; self.coord_frame = gravity.coord_frame",
            ("SpecificForceCoord", _self_slots("LinearAccelerationCoord")),
            "subtract",
            "What an accelerometer at e|C reads, given the gravity of the inertial body W "
            "in the same coordinate frame: a - g.",
        ),
        # --------------------------------------------------- Spatial acceleration
        *_op(
            "SpatialAccelerationCoord",
            "inverse",
            "",
            "",
            ("SpatialAccelerationCoord", "self.point, self.ref_body, self.body, self.coord_frame"),
            "negate",
            "The spatial acceleration of D w.r.t. C at the point of D coinciding with e: "
            "-[a'; alpha].",
        ),
        *_op(
            "SpatialAccelerationCoord",
            "compose",
            "other: SpatialAccelerationCoord, other_twist: TwistCoord, twist: TwistCoord",
            "other.point = self.point; other.body = self.ref_body; "
            "other_twist.point = other.point; other_twist.body = other.body; "
            "other_twist.ref_body = other.ref_body; "
            "twist.point = self.point; twist.body = self.body; twist.ref_body = self.ref_body; "
            "other.coord_frame = self.coord_frame; other_twist.coord_frame = self.coord_frame; "
            "twist.coord_frame = self.coord_frame",
            ("SpatialAccelerationCoord", "self.point, self.body, other.ref_body, self.coord_frame"),
            "spatial_acceleration_compose",
            "Chain C w.r.t. D with D w.r.t. E, both at point e, given the twists of D w.r.t. "
            "E and of C w.r.t. D: A + A_other + V_other x V, with [v1; w1] x [v2; w2] = "
            "[w1 x v2 + v1 x w2; w1 x w2].",
        ),
        *_op(
            "SpatialAccelerationCoord",
            "change_point",
            "position: PositionCoord",
            "position.ref_point = self.point; position.body = self.body; "
            "position.ref_body = self.body; position.coord_frame = self.coord_frame",
            (
                "SpatialAccelerationCoord",
                _self_slots("SpatialAccelerationCoord", point="position.point"),
            ),
            "twist_change_point",
            "Move the reference point from e|C to e2|C, given the position of e2|C w.r.t. "
            "e|C: a' + alpha x p, alpha unchanged (as a twist's).",
        ),
        *_change_coordinate_frame("SpatialAccelerationCoord", "rotate_pair"),
        *_op(
            "SpatialAccelerationCoord",
            "from_classical",
            "linear: LinearAccelerationCoord, angular: AngularAccelerationCoord, twist: TwistCoord",
            "linear.point = twist.point; linear.body = twist.body; "
            "linear.ref_body = twist.ref_body; angular.body = twist.body; "
            "angular.ref_body = twist.ref_body; linear.coord_frame = twist.coord_frame; "
            "angular.coord_frame = twist.coord_frame",
            (
                "SpatialAccelerationCoord",
                "linear.point, linear.body, linear.ref_body, linear.coord_frame",
            ),
            "spatial_from_classical",
            "The spatial acceleration from the classical acceleration of e|C, the angular "
            "acceleration and the twist at e: [a - w x v; alpha].",
            classmethod=True,
        ),
        *_op(
            "SpatialAccelerationCoord",
            "classical",
            "twist: TwistCoord",
            "twist.point = self.point; twist.body = self.body; twist.ref_body = self.ref_body; "
            "twist.coord_frame = self.coord_frame",
            ("LinearAccelerationCoord", _self_slots("SpatialAccelerationCoord")),
            "spatial_classical",
            "The classical acceleration of the material point e|C, given the twist at e: "
            "a' + w x v. (There is no linear(): a' is not the acceleration of a point.)",
        ),
        *_op(
            "SpatialAccelerationCoord",
            "angular",
            "",
            "",
            ("AngularAccelerationCoord", "self.body, self.ref_body, self.coord_frame"),
            "second_half",
            "The angular acceleration part.",
        ),
        # ------------------------------------------------ Specific force, gravity
        *_op(
            "SpecificForceCoord",
            "change_point",
            _ACCELERATION_CHANGE_POINT[0],
            _ACCELERATION_CHANGE_POINT[1],
            ("SpecificForceCoord", _self_slots("SpecificForceCoord", point="position.point")),
            "acceleration_change_point",
            "Move the point from e|C to e2|C (an IMU's lever arm), given the position of "
            "e2|C w.r.t. e|C and the angular velocity and acceleration of C w.r.t. W: "
            "f + alpha x p + w x (w x p) (gravity is uniform).",
        ),
        *_change_coordinate_frame("SpecificForceCoord", "rotate_vector"),
        *_change_coordinate_frame("GravityCoord", "rotate_vector"),
    ]


_ROWS += _acceleration_rows()

_ROWS += [op for owner in ARITHMETIC for op in _arithmetic(owner)]

#: Every operation, keyed by ``(owner, name)``.
OPERATIONS: Final[dict[tuple[str, str], Operation]] = {(op.owner, op.name): op for op in _ROWS}


def operations_of(relation: str) -> tuple[Operation, ...]:
    """The operations of one relation class, in table order."""
    return tuple(op for op in _ROWS if op.owner == relation)


# --------------------------------------------------------------------------
# Messages: the same text at run time and in mypy.
# --------------------------------------------------------------------------

VIOLATION: Final = (
    "{operation}: the {given} must equal the {expected} (expected {want}, given {got})"
)
KIND_ERROR: Final = "{operation}: {operand} must be {article} {kind}, given {got}"
NAME_ERROR: Final = "{operation}: the {slot} must be a non-empty name, given {got}"
FORM_ERROR: Final = "{operation}: {operand} must be {alternatives}; given {given}"
UNCHECKED: Final = (
    "{operation}: cannot check statically that the {given} equals the {expected}: "
    "{got} is not a literal name (the runtime checks it)"
)
UNCHECKED_ELEMENTS: Final = "{operation}: cannot check the names in argument {name!r}: {why}"
#: A geo-unchecked report of a second or later call on one line (mypy drops a message
#: repeated on a line): the report, and which call it is.
UNCHECKED_AGAIN: Final = "{message} (the {nth} such call on this line)"
UNREAD_ELEMENTS: Final = (
    "{got} is not a list, tuple, set or mapping (neither mypy nor the runtime reads its elements)"
)
SPLAT_ELEMENTS: Final = "mypy does not know the elements of a splat (the runtime checks them)"


def _role(operation: Operation | None, operand: str) -> str:
    if operand == "self":
        return "subject" if operation is not None else ""
    assert operation is not None
    if len(operation.relation_params) == 1 and not operation.classmethod:
        return "argument"
    return f"argument {operand!r}"


def _phrase(operation: Operation | None, ref: Ref) -> str:
    role = _role(operation, ref[0])
    label = SLOT_LABELS[ref[1]]
    return f"{label} of the {role}" if role else label


def format_violation(
    operation: Operation | None, relation: str, constraint: Constraint, want: str, got: str
) -> str:
    """The message for a broken constraint; ``want``/``got`` are already quoted names.

    ``operation`` is None for a construction-time (pinned) constraint.
    """
    return VIOLATION.format(
        operation=operation.label if operation is not None else relation,
        given=_phrase(operation, constraint.given),
        expected=_phrase(operation, constraint.expected),
        want=want,
        got=got,
    )


def _given_refs(operation: Operation) -> list[Ref]:
    """The argument slots the forms of ``operation`` constrain, in table order."""
    refs: list[Ref] = []
    for form in operation.forms:
        refs += [c.given for c in form.constraints if c.given not in refs]
    return refs


def format_form_error(
    operation: Operation, want: Callable[[Ref], str], got: Callable[[Ref], str]
) -> str:
    """The message for arguments that fit none of ``operation.forms``.

    ``want(ref)`` / ``got(ref)`` give the quoted name in a slot of an operand.
    """
    alternatives = [
        f"a {form.name} ("
        + ", ".join(f"{SLOT_LABELS[c.given[1]]} {want(c.expected)}" for c in form.constraints)
        + ")"
        for form in operation.forms
    ]
    refs = _given_refs(operation)
    return FORM_ERROR.format(
        operation=operation.label,
        operand=f"the {_role(operation, refs[0][0])}",
        alternatives=", ".join(alternatives[:-1]) + " or " + alternatives[-1],
        given=", ".join(f"{SLOT_LABELS[ref[1]]} {got(ref)}" for ref in refs),
    )


def form_code(operation: Operation, broken: Callable[[Constraint], bool]) -> str:
    """The error code of arguments that fit no form: that of the first broken constraint
    of the nearest form (the fewest broken constraints; the first such form)."""
    nearest = min(operation.forms, key=lambda form: sum(1 for c in form.constraints if broken(c)))
    return next(c for c in nearest.constraints if broken(c)).family


def format_kind_error(operation: Operation, operand: str, got: str) -> str:
    """The message for an argument of the wrong relation (or not a relation)."""
    role = _role(operation, operand)
    return KIND_ERROR.format(
        operation=operation.label,
        operand=f"the {role}",
        article=_article(operation.operand_kind(operand)),
        kind=operation.operand_kind(operand),
        got=got,
    )


def _article(word: str) -> str:
    """The indefinite article of a relation's name: an OrientationCoord, a PoseCoord."""
    return "an" if word[:1] in "AEIOU" else "a"


def format_name_error(relation: str, slot: Slot, got: str) -> str:
    """The message for a name that is not a non-empty string."""
    return NAME_ERROR.format(operation=relation, slot=SLOT_LABELS[slot], got=got)


#: The fields of a ``Frame`` (third edition): its name (a point and an orientation frame)
#: and its body, in messages.
FRAME_FIELDS: Final[dict[str, str]] = {"name": "name", "body": "body"}


def format_frame_name_error(field: str, got: str) -> str:
    """The message for a ``Frame`` whose name or body is not a non-empty string."""
    return NAME_ERROR.format(operation="Frame", slot=FRAME_FIELDS[field], got=got)


# Relations built from frames (third edition): ``PoseCoord.of(tcp, base, T)``.
# Every slot takes the name or the body of one Frame argument: ``frame`` (the
# relation's own frame), ``ref`` (the reference frame) or ``coord`` (the frame whose
# orientation frame expresses the numbers). Derived from the slots, so a new row
# gets ``of`` (and graph queries by frames) without a line here.

#: Slot -> (the Frame argument, its field) that gives it.
FRAME_SOURCES: Final[dict[Slot, tuple[str, str]]] = {
    "point": ("frame", "name"),
    "orientation_frame": ("frame", "name"),
    "body": ("frame", "body"),
    "ref_point": ("ref", "name"),
    "ref_orientation_frame": ("ref", "name"),
    "ref_body": ("ref", "body"),
    "coord_frame": ("coord", "name"),
}

#: How ``of`` takes the coordinate frame: ``none`` (a semantic relation), ``pinned``
#: (orientations, poses: the reference frame, no parameter), ``default`` (positions:
#: ``coord=`` defaults to the reference frame), ``required`` (every other coordinate
#: relation: velocities, twists, forces, torques, wrenches, ...).
FRAME_COORD_POLICIES: Final = ("none", "pinned", "default", "required")

FRAME_KIND: Final = "Frame"
FRAME_COORD_REQUIRED: Final = (
    "{operation}: coord= is required: the coordinate frame of a {relation} is not implied "
    "by its frames (give coord=, the Frame whose orientation frame expresses the numbers)"
)
FRAME_COORD_PINNED: Final = (
    "{operation}: no coord=: the coordinate frame of {article} {relation} is pinned to its "
    "reference orientation frame, the frame 'ref'"
)
FRAME_COORD_NONE: Final = "{operation}: no coord=: {article} {relation} has no coordinate frame"
FRAME_COUNT: Final = "{operation}: {count} Frame arguments expected ({params}), given {given}"


@dataclass(frozen=True)
class FrameMapping:
    """How ``<relation>.of`` (and a graph query by frames) names a relation's slots.

    ``frames`` are the positional Frame parameters in order (``frame``, ``ref``; a
    relation with no slot of its own frame takes ``ref`` alone); ``sources`` give,
    per slot in order, the Frame argument and its field (``name`` or ``body``);
    ``coord`` is one of ``FRAME_COORD_POLICIES``.
    """

    relation: str
    frames: tuple[str, ...]
    sources: tuple[tuple[str, str], ...]
    coord: str

    @property
    def params(self) -> tuple[str, ...]:
        """The Frame parameters: the positional ones, then ``coord`` if it is one."""
        return self.frames + (("coord",) if self.coord in ("default", "required") else ())


def _frame_mapping(row: Relation) -> FrameMapping:
    sources = {slot: FRAME_SOURCES[slot] for slot in row.slots}
    if not row.coordinate:
        coord = "none"
    elif row.pinned is not None:
        coord = "pinned"
        sources[row.pinned[0]] = FRAME_SOURCES[row.pinned[1]]
    elif "ref_point" in row.slots:
        coord = "default"
    else:
        coord = "required"
    used = {operand for operand, _ in sources.values()}
    frames = tuple(operand for operand in ("frame", "ref") if operand in used)
    return FrameMapping(row.name, frames, tuple(sources[slot] for slot in row.slots), coord)


#: Every relation's mapping from frames, by relation name.
FRAME_MAPPINGS: Final[dict[str, FrameMapping]] = {
    name: _frame_mapping(row) for name, row in RELATIONS.items()
}


GRAPH_COUNT: Final = "{operation}: {count} names expected ({slots}), given {given}"


def format_graph_count_error(operation: str, slots: Sequence[str], given: int) -> str:
    """The message for a graph query given too few or too many names (long form)."""
    return GRAPH_COUNT.format(
        operation=operation, count=len(slots), slots=", ".join(slots), given=given
    )


def format_frame_kind_error(operation: str, param: str, got: str) -> str:
    """The message for an argument of ``of`` (or a query by frames) that is not a Frame."""
    return KIND_ERROR.format(
        operation=operation,
        operand=f"the argument {param!r}",
        article=_article(FRAME_KIND),
        kind=FRAME_KIND,
        got=got,
    )


def format_frame_coord_error(operation: str, mapping: FrameMapping) -> str:
    """The message for ``coord=`` missing where required, or given where there is none."""
    template = {
        "required": FRAME_COORD_REQUIRED,
        "pinned": FRAME_COORD_PINNED,
        "none": FRAME_COORD_NONE,
    }[mapping.coord]
    relation = mapping.relation
    return template.format(operation=operation, relation=relation, article=_article(relation))


def format_frame_count_error(operation: str, mapping: FrameMapping, given: int) -> str:
    """The message for a call by frames with too few or too many Frame arguments."""
    return FRAME_COUNT.format(
        operation=operation,
        count=len(mapping.frames),
        params=", ".join(mapping.frames),
        given=given,
    )


def format_unchecked(
    operation: Operation | None, relation: str, constraint: Constraint, got: str
) -> str:
    """The opt-in note that a constraint holds a non-literal name and is left to run time."""
    return UNCHECKED.format(
        operation=operation.label if operation is not None else relation,
        given=_phrase(operation, constraint.given),
        expected=_phrase(operation, constraint.expected),
        got=got,
    )


# A user's function annotated with relation types is an operation too: its
# constraints are the equalities its annotations state, between an argument's
# slot and a literal of its parameter, or a type variable's first name.
class CallRef(NamedTuple):
    """Where a name of a call comes from.

    ``role`` is ``argument`` (as given), ``parameter`` (as declared), ``result`` (as
    returned) or ``return`` (the declared return type); ``slot`` is None for a bare
    name. A relation held in a parameter (``xs: list[PoseCoord[C, ...]]``) has an
    ``element``: ``"element"`` for a collection's, ``"value"`` for a mapping's, the
    position for a fixed tuple's; ``nth`` tells two elements apart (never shown:
    a variable of type ``list[...]`` has no positions the checker knows).
    """

    role: str
    name: str | None
    slot: Slot | None
    element: str | int | None = None
    nth: int | None = None


_CALL_ROLES: Final[dict[str, str]] = {
    "argument": "argument {name!r}",
    "parameter": "parameter {name!r}",
    "result": "the result",
    "return": "the return type",
}
#: An element of an argument (``an element of argument 'xs'``), of a parameter
#: (``the elements of parameter 'xs'``), and of the same argument as another one.
_ELEMENT_ROLES: Final[dict[str, tuple[str, str, str, str]]] = {
    "element": ("an element", "the elements", "another element", "the same element"),
    "value": ("a value", "the values", "another value", "the same value"),
}


def call_phrase(ref: CallRef, other: CallRef | None = None) -> str:
    """``body of argument 'pose'``, ``argument 'child'``, ``body of the result``,
    ``body of an element of argument 'xs'`` (``other``: the phrase it is compared
    with, when both are elements of one argument)."""
    role, name, slot, element, nth = CallRef(*ref)
    where = _CALL_ROLES[role].format(name=name)
    if isinstance(element, int):
        where = f"element {element} of {where}"
    elif element is not None:
        one, every, another, same = _ELEMENT_ROLES[element]
        twin = CallRef(*other) if other is not None else None
        if twin is not None and (twin.role, twin.name, twin.element) == (role, name, element):
            one = same if twin.nth == nth else another
        elif role != "argument":
            one = every
        where = f"{one} of {where}"
    if slot is None:
        return where.removeprefix("the ")
    return f"{SLOT_LABELS[slot]} of {where}"


def call_family(given: CallRef, expected: CallRef) -> str:
    """The error code of a broken equality in a call, as ``Constraint.family``."""
    slots = (given[2], expected[2])
    if "coord_frame" in slots:
        return "geo-coord-frame"
    slot = expected[2] if expected[2] is not None else given[2]
    if slot is None:  # a bare name no constraint of its type variable allows
        return "geo-name"
    return _SLOT_FAMILY[slot]


def format_call_violation(
    function: str, given: CallRef, expected: CallRef, want: str, got: str
) -> str:
    """The message for a broken equality in a call of a user's function."""
    return VIOLATION.format(
        operation=function,
        given=call_phrase(given),
        expected=call_phrase(expected, given),
        want=want,
        got=got,
    )


def format_call_unchecked(function: str, given: CallRef, expected: CallRef, got: str) -> str:
    """The opt-in note that an equality in a call holds a non-literal name."""
    return UNCHECKED.format(
        operation=function,
        given=call_phrase(given),
        expected=call_phrase(expected, given),
        got=got,
    )


def format_unchecked_again(message: str, nth: int) -> str:
    """The report ``message`` of the ``nth`` call (2 and more) on a line that reports it."""
    suffix = "th" if 10 <= nth % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(nth % 10, "th")
    return UNCHECKED_AGAIN.format(message=message, nth=f"{nth}{suffix}")


def format_elements_unchecked(function: str, name: str | None, got: str | None) -> str:
    """The opt-in note that the relations in an argument cannot be read: ``got`` names
    what it is (a generator); None for a display with a splat (``[a, *rest]``)."""
    why = SPLAT_ELEMENTS if got is None else UNREAD_ELEMENTS.format(got=got)
    return UNCHECKED_ELEMENTS.format(operation=function, name=name, why=why)


def quote(name: str) -> str:
    """How a name appears in messages."""
    return f'"{name}"'


def show_role(role: str) -> str:
    """How a role appears in messages (third edition: a name typed by a ``NewType`` over
    ``str``, known statically only by what it stands for): by its name, unquoted, as the
    annotation spells it (``expected BaseFrame, given OdomFrame``). The runtime never
    sees a role (its value is a ``str``), so it shows the strings, by :func:`quote`."""
    return role


def one_of(names: frozenset[str]) -> str:
    """The names a constrained type variable allows, as messages show them."""
    return "one of " + ", ".join(quote(name) for name in sorted(names))


def _table_hash() -> str:
    digest = hashlib.sha256()
    for relation in RELATIONS.values():
        digest.update(repr(relation).encode())
    for op in _ROWS:
        digest.update(repr(op).encode())
    for template in (
        VIOLATION,
        KIND_ERROR,
        NAME_ERROR,
        FORM_ERROR,
        UNCHECKED,
        UNCHECKED_ELEMENTS,
        UNCHECKED_AGAIN,
        UNREAD_ELEMENTS,
        SPLAT_ELEMENTS,
        *MISSING_ARGUMENTS.values(),
        FRAME_COORD_REQUIRED,
        FRAME_COORD_PINNED,
        FRAME_COORD_NONE,
        FRAME_COUNT,
    ):
        digest.update(template.encode())
    for mapping in FRAME_MAPPINGS.values():
        digest.update(repr(mapping).encode())
    return digest.hexdigest()[:16]


#: A fingerprint of the whole table; the plugin reports it so caches refresh.
TABLE_HASH: Final[str] = _table_hash()


# --------------------------------------------------------------------------
# The relation graph (geotypes.RelationGraph): its refusals, as data.
# --------------------------------------------------------------------------

#: The codes of RelationGraph's refusals (run time only: a graph's contents are dynamic).
GRAPH_CODES: Final[tuple[Code, ...]] = (
    Code("geo-graph-unknown", "a query names a primitive the graph does not know"),
    Code("geo-graph-disconnected", "no derivation of the query exists in the graph"),
    Code("geo-graph-missing", "a step of a derivation needs a relation that is absent"),
    Code("geo-graph-duplicate", "the relation, or its inverse, is already stored"),
    Code("geo-graph-attachment", "a point or orientation frame would be fixed to two bodies"),
    Code("geo-graph-self", "a relation of a primitive w.r.t. itself"),
    Code("geo-graph-cycle", "a relation closes a cycle (a warning, an error when strict)"),
    Code("geo-graph-static", "an update of a static relation, or with other semantics"),
    Code(
        "geo-graph-kind", "a query that cannot be derived that way, or a relation of the wrong kind"
    ),
    Code("geo-graph-shape", "the batch shapes of one derivation do not broadcast"),
)

#: The message of each graph refusal; fields are already quoted where they are names.
GRAPH_MESSAGES: Final[dict[str, str]] = {
    "geo-graph-unknown": (
        "{operation}: the graph knows no {what} {name}{suggestion}; known {plural}: {known}"
    ),
    "geo-graph-disconnected": (
        "{operation}: no derivation of the {query}: {source} reaches {source_reach}, "
        "{target} reaches {target_reach}; missing link: a relation between one of "
        "{source_reach} and one of {target_reach}"
    ),
    "geo-graph-missing": ("{operation}: {step} needs the {needed}, which the graph cannot derive"),
    "geo-graph-duplicate": ("{operation}: the {semantics} is already stored{how} (as {stored})"),
    "geo-graph-attachment": (
        "{operation}: the {what} {name} is fixed to body {body} by {first}, and to body "
        "{other} by {second}{hint}"
    ),
    "geo-graph-self": "{operation}: the {semantics} relates a primitive to itself",
    "geo-graph-cycle": (
        "{operation}: the {semantics} closes a cycle: it is also derived as {derivation}; "
        "residual {residual}"
    ),
    "geo-graph-static": "{operation}: {why}",
    "geo-graph-kind": "{operation}: {why}",
    "geo-graph-shape": (
        "{operation}: the batch shapes of the derivation of the {query} do not broadcast ({shapes})"
    ),
}

#: The hint of a coincident point given to add (semantics.md, second edition).
GRAPH_COINCIDENT_HINT: Final = (
    ": if it is a coincident point (as_point_of, valid at one instant), add the original "
    "position instead"
)


def format_graph(code: str, **fields: str) -> str:
    """The message of a RelationGraph refusal ``code`` from its template."""
    return GRAPH_MESSAGES[code].format(**fields)


#: The refusal of a graph record that is not ``to_dict``'s data (``RelationGraph.from_dict``,
#: before the graph is built: not a refusal of the graph itself).
GRAPH_RECORD_CODE: Final = Code(
    "geo-graph-record", "a record given to from_dict is not what to_dict writes"
)
GRAPH_RECORD_MESSAGE: Final = "{operation}: {where}: {field} must be {expected}, given {given}{why}"


def format_graph_record(**fields: str) -> str:
    """The message of a refused graph record: the item, the field, expected and given."""
    return GRAPH_RECORD_MESSAGE.format(**fields)


# --------------------------------------------------------------------------
# Robots (geotypes.urdf): a link the robot does not have.
# --------------------------------------------------------------------------

#: A name given as a link of a robot that has no such link: the runtime's UrdfError
#: and the plugin's geo-name for a typed robot (``UrdfModel[Link]``) say the same.
LINK_ERROR: Final = "{operation}: {name} is not a link of the robot{suggestion}; its links: {known}"


def did_you_mean(name: str, known: Iterable[str]) -> str:
    """`` (did you mean "a" or "b"?)`` when known names are close to ``name``, else ''."""
    close = difflib.get_close_matches(name, sorted(known), n=3)
    return f" (did you mean {' or '.join(quote(c) for c in close)}?)" if close else ""


def format_link_error(operation: str, name: str, links: Iterable[str]) -> str:
    """The message for ``name`` given to ``operation`` as a link of a robot with ``links``."""
    known = sorted(links)
    return LINK_ERROR.format(
        operation=operation,
        name=quote(name),
        suggestion=did_you_mean(name, known),
        known=", ".join(quote(link) for link in known) or "none",
    )


# --------------------------------------------------------------------------
# The temporal graph (geotypes.TemporalRelationGraph): laws and refusals, as data.
# --------------------------------------------------------------------------

#: The codes of TemporalRelationGraph's refusals (run time only: a graph's contents are
#: dynamic). Contract: shared/design/time.md.
TIME_CODES: Final[tuple[Code, ...]] = (
    Code("geo-time-extrapolation", "a query time outside the window of a needed series"),
    Code("geo-time-empty", "a needed series has no sample yet"),
    Code("geo-time-gap", "the neighbouring samples are further apart than the series allows"),
    Code("geo-time-order", "stamps not strictly increasing, or not as many as the batch"),
    Code("geo-time-window", "an append older than the graph's window keeps"),
    Code("geo-time-duplicate", "an append at an existing stamp with other numbers"),
    Code("geo-time-static", "a stamp for a static relation, or a series for static semantics"),
    Code("geo-time-fixed-body", "time travel whose derivation does not pass the fixed body"),
    Code(
        "geo-time-estimate",
        "a velocity or acceleration that needs an estimate, or an estimate off the data",
    ),
    Code("geo-time-moving-frame", "differentiating a vector in a frame that moves with it"),
    Code("geo-time-stamp", "a float or non-integer stamp"),
    Code("geo-time-interpolation", "an interpolation law that does not fit the series' kind"),
)

#: The structured fields each temporal refusal carries (beside .code and .operation).
TIME_FIELDS: Final[dict[str, tuple[str, ...]]] = {
    "geo-time-extrapolation": ("relation", "requested", "oldest", "newest", "direction"),
    "geo-time-empty": ("relation",),
    "geo-time-gap": ("relation", "before", "after"),
    "geo-time-order": ("relation", "index"),
    "geo-time-window": ("relation", "stamp", "oldest_kept"),
    "geo-time-duplicate": ("relation", "stamp"),
    "geo-time-static": ("relation",),
    "geo-time-fixed-body": ("fixed_body", "path"),
    "geo-time-estimate": ("needed", "window"),
    "geo-time-moving-frame": ("relation", "coord_frame"),
    "geo-time-stamp": ("value",),
    "geo-time-interpolation": ("relation", "law", "allowed"),
}

#: The message of each temporal refusal; fields are already quoted where they are names.
TIME_MESSAGES: Final[dict[str, str]] = {
    "geo-time-extrapolation": (
        "{operation}: {requested} is in the {direction} of the series {relation}, whose "
        "samples span [{oldest}, {newest}] ns: nothing is extrapolated{hint}"
    ),
    "geo-time-empty": "{operation}: the series {relation} has no sample yet",
    "geo-time-gap": (
        "{operation}: the samples of the series {relation} around {requested} ns, at "
        "{before} and {after} ns, are further apart than it allows ({allowed})"
    ),
    "geo-time-order": "{operation}: the stamps of the series {relation} {why} (at index {index})",
    "geo-time-window": (
        "{operation}: the sample at {stamp} ns of the series {relation} is older than the "
        "window keeps (oldest kept: {oldest_kept} ns, window_ns={window_ns})"
    ),
    "geo-time-duplicate": (
        "{operation}: the series {relation} already has a sample at {stamp} ns with other "
        "numbers (replace=True overwrites it)"
    ),
    "geo-time-static": "{operation}: {why}",
    "geo-time-fixed-body": (
        "{operation}: time travel through the fixed body {fixed_body}, but the derivation "
        "{path} does not pass through it"
    ),
    "geo-time-estimate": "{operation}: {why}",
    "geo-time-moving-frame": (
        "{operation}: differentiating the {relation} in the coordinate frame {coord_frame}, "
        "which is fixed to {frame_body}, not to {fixed_to}: the derivative of a vector in a "
        "moving frame is not its {derivative} (ask it in a frame of {fixed_to} and change the "
        "coordinate frame afterwards)"
    ),
    "geo-time-stamp": "{operation}: {what} must be integer nanoseconds, given {value}",
    "geo-time-interpolation": (
        "{operation}: the interpolation {law} does not fit the series {relation}; "
        "a {family} series allows {allowed}"
    ),
}

#: The reasons (``why``) of a geo-time-estimate refusal, and the bodies a moving frame
#: should be fixed to (``fixed_to`` of geo-time-moving-frame), by case: velocities are
#: differences of poses, accelerations differences of velocities (dynamics.md: a body or
#: spatial twist differentiates to a spatial acceleration, a mixed twist to the
#: classical pair, an angular velocity in a frame of either body to its angular
#: acceleration).
TIME_ESTIMATE_WHY: Final[dict[str, str]] = {
    "velocity-needed": (
        "the {needed} is not derivable from stored velocities ({error}); declare an "
        "estimate from the stored poses: estimate=Difference(interval_ns=...)"
    ),
    "acceleration-needed": (
        "the {needed} is not derivable from stored accelerations ({error}); declare an "
        "estimate from the stored velocities: estimate=Difference(interval_ns=...)"
    ),
    "frame-unknown": (
        "the {needed}: the coordinate frame {coord_frame} is fixed to no body the graph "
        "knows (attach it: tg.attach(body, orientation_frames=[...]))"
    ),
    "classical-point": (
        "the {needed}: the point {point} must be fixed to {body} (a classical acceleration "
        "is the second derivative of the position of a material point of {body})"
    ),
    "spatial-mixed": (
        "the {needed}: a mixed twist (point fixed to {body}, coordinate frame to "
        "{ref_body}) differentiates to the classical pair, not to a spatial acceleration: "
        "ask linear_acceleration and angular_acceleration with estimate=, then "
        "SpatialAccelerationCoord.from_classical"
    ),
    "spatial-form": (
        "the {needed} is the derivative of no twist form: a body twist (point and "
        "coordinate frame fixed to {body}) or a spatial twist (point and coordinate frame "
        "fixed to {ref_body}) differentiates to a spatial acceleration"
    ),
}

#: ``fixed_to`` of geo-time-moving-frame, by what is differentiated.
TIME_FIXED_TO: Final[dict[str, str]] = {
    "position": "the reference body {ref_body}",
    "linear velocity": "the reference body {ref_body}",
    "angular velocity": "{body} or {ref_body}",
    "twist": "{body} (a body twist) or {ref_body} (a spatial twist)",
}


#: The interpolation laws of each family of series (the first is the default), each the
#: inverse of one ``integrate`` form: "mixed" (lerp + slerp, a constant mixed twist),
#: "screw" (ScLERP, a constant body twist), "linear" (component-wise in the relation's
#: coordinate frame), "hold" (the latest sample, up to max_gap_ns past the newest),
#: "none" (only at the series' own stamps).
TIME_LAWS: Final[dict[str, tuple[str, ...]]] = {
    "Pose": ("mixed", "screw", "hold", "none"),
    "Orientation": ("mixed", "screw", "hold", "none"),
    "Position": ("linear", "hold", "none"),
    "LinearVelocity": ("linear", "hold", "none"),
    "AngularVelocity": ("linear", "hold", "none"),
    "Twist": ("linear", "hold", "none"),
    "Force": ("none", "linear", "hold"),
    "Torque": ("none", "linear", "hold"),
    "Wrench": ("none", "linear", "hold"),
}

#: Laws of a family the table above does not list (accelerations: dynamics.md).
TIME_OTHER_LAWS: Final[tuple[str, ...]] = ("linear", "hold", "none")


def time_laws(family: str) -> tuple[str, ...]:
    """The laws a series of ``family`` ("Pose", "SpecificForce", ...) allows; first: default."""
    laws = TIME_LAWS.get(family)
    if laws is not None:
        return laws
    if "Force" in family:  # specific forces: read at their own stamps (dynamics.md)
        return ("none", "linear", "hold")
    return TIME_OTHER_LAWS


def format_estimate_why(case: str, **fields: str) -> str:
    """The ``why`` of a geo-time-estimate refusal (``TIME_ESTIMATE_WHY``)."""
    return TIME_ESTIMATE_WHY[case].format(**fields)


def format_time(code: str, **fields: str) -> str:
    """The message of a TemporalRelationGraph refusal ``code`` from its template."""
    return TIME_MESSAGES[code].format(**fields)
