"""Every constraint broken one at a time, kind errors, the pinned frame, and hints."""

from __future__ import annotations

import sys

import numpy as np
import pytest
from runtime_support import (
    ALL_OPERATIONS,
    CONSTRAINT_CASES,
    World,
    broken_names,
    build,
    call,
    cls,
    float_args,
    op_id,
    valid_names,
)

from geotypes import (
    LinearVelocityCoord,
    OrientationCoord,
    Pose,
    PoseCoord,
    Position,
    PositionCoord,
    SemanticError,
    TwistCoord,
    WrenchCoord,
    rules,
)

E, I3 = np.eye(4), np.eye(3)


def test_every_constraint_can_be_broken_alone() -> None:
    unreachable = [(op.label, i) for op, i in CONSTRAINT_CASES if broken_names(op, i) is None]
    assert unreachable == []
    assert len(CONSTRAINT_CASES) > 150


@pytest.mark.parametrize(("op", "index"), CONSTRAINT_CASES, ids=op_id)
def test_each_broken_constraint_raises_its_table_message(op: rules.Operation, index: int) -> None:
    names = broken_names(op, index)
    assert names is not None
    constraint = op.constraints[index]

    def name(ref: tuple[str, str]) -> str:
        return names[ref[0]][rules.RELATIONS[op.operand_kind(ref[0])].slots.index(ref[1])]

    want, got = name(constraint.expected), name(constraint.given)
    message = rules.format_violation(op, op.owner, constraint, rules.quote(want), rules.quote(got))
    with pytest.raises(SemanticError) as info:
        call(op, build(op, World(), names), float_args(op))
    assert str(info.value) == message
    assert info.value.code == constraint.family
    assert info.value.operation == op.label
    assert (info.value.expected, info.value.given) == (want, got)


@pytest.mark.parametrize("op", ALL_OPERATIONS, ids=op_id)
def test_valid_names_pass(op: rules.Operation) -> None:
    call(op, build(op, World(), valid_names(op)), float_args(op))


# ------------------------------------------------------- messages written by hand


def test_the_seed_papers_change_point_example() -> None:
    p = PositionCoord("e1", "C", "f", "D", "r", [1, 2, 3])
    wrong = PositionCoord("e2", "C", "e3", "C", "r", [0, 0, 1])
    with pytest.raises(SemanticError) as info:
        p.change_point(wrong)
    assert str(info.value) == (
        "PositionCoord.change_point: the reference point of the argument must equal the "
        'point of the subject (expected "e1", given "e3")'
    )
    assert info.value.code == "geo-point"


@pytest.mark.parametrize(
    ("call_it", "message", "code"),
    [
        (
            lambda: PositionCoord("e", "C", "f", "D", "r", [1, 2, 3]).change_point(
                PositionCoord("e2", "X", "e", "C", "r", [0, 0, 1])
            ),
            "PositionCoord.change_point: the body of the argument must equal the body of the "
            'subject (expected "C", given "X")',
            "geo-body",
        ),
        (
            lambda: PositionCoord("e", "C", "f", "D", "r", [1, 2, 3]).compose(
                PositionCoord("f", "D", "g", "E", "s", [0, 0, 1])
            ),
            "PositionCoord.compose: the coordinate frame of the argument must equal the "
            'coordinate frame of the subject (expected "r", given "s")',
            "geo-coord-frame",
        ),
        (
            lambda: PoseCoord("e", "a", "C", "f", "b", "D", "b", E).compose(
                PoseCoord("f", "x", "D", "g", "c", "E", "c", E)
            ),
            "PoseCoord.compose: the orientation frame of the argument must equal the reference "
            'orientation frame of the subject (expected "b", given "x")',
            "geo-orientation-frame",
        ),
        (
            lambda: PoseCoord.from_position_orientation(
                PositionCoord("e", "C", "f", "D", "b", [1, 2, 3]),
                OrientationCoord("a", "C", "b", "X", "b", I3),
            ),
            "PoseCoord.from_position_orientation: the reference body of the argument 'position' "
            "must equal the reference body of the argument 'orientation' "
            '(expected "X", given "D")',
            "geo-body",
        ),
        (
            lambda: Position("e", "C", "f", "D").compose(Position("g", "D", "h", "E")),
            "Position.compose: the point of the argument must equal the reference point of the "
            'subject (expected "f", given "g")',
            "geo-point",
        ),
    ],
)
def test_messages_in_the_contracts_words(call_it, message: str, code: str) -> None:
    with pytest.raises(SemanticError) as info:
        call_it()
    assert str(info.value) == message
    assert info.value.code == code


def test_first_broken_constraint_in_table_order_is_reported() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", [1, 2, 3])
    everything_wrong = PositionCoord("x", "X", "y", "Y", "s", [0, 0, 1])
    with pytest.raises(SemanticError, match="reference point of the argument"):
        p.change_point(everything_wrong)


# ----------------------------------------------------------------- kind errors


@pytest.mark.parametrize(
    ("op", "operand"),
    [(op, p.name) for op in ALL_OPERATIONS for p in op.relation_params],
    ids=op_id,
)
def test_wrong_kind_of_argument(op: rules.Operation, operand: str) -> None:
    operands = build(op, World(), valid_names(op))
    kind = op.operand_kind(operand)
    twin = rules.RELATIONS[kind].coordinate_of or kind + "Coord"
    wrong = World().make(twin, ("x",) * len(rules.RELATIONS[twin].slots))
    for bad in (wrong, 3.0, np.zeros(3)):
        operands[operand] = bad
        with pytest.raises(SemanticError) as info:
            call(op, operands, float_args(op))
        assert str(info.value) == rules.format_kind_error(op, operand, type(bad).__name__)
        assert info.value.code == "geo-kind"


def test_kind_error_in_words() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", [1, 2, 3])
    with pytest.raises(SemanticError) as info:
        p.compose(Position("f", "D", "g", "E"))
    assert (
        str(info.value)
        == "PositionCoord.compose: the argument must be a PositionCoord, given Position"
    )


# --------------------------------------------------------------- pinned frames


def test_pinned_coordinate_frame_of_an_orientation() -> None:
    with pytest.raises(SemanticError) as info:
        OrientationCoord("a", "C", "b", "D", "r", I3)
    assert str(info.value) == (
        "OrientationCoord: the coordinate frame must equal the reference orientation frame "
        '(expected "b", given "r")'
    )
    assert info.value.code == "geo-coord-frame"


def test_pinned_coordinate_frame_of_a_pose() -> None:
    row = rules.RELATIONS["PoseCoord"]
    constraint = row.pinned_constraint
    assert constraint is not None
    with pytest.raises(SemanticError) as info:
        PoseCoord("e", "a", "C", "f", "b", "D", "a", E)
    assert str(info.value) == rules.format_violation(
        None, "PoseCoord", constraint, rules.quote("b"), rules.quote("a")
    )


# ----------------------------------------------------------------------- hints

needs_notes = pytest.mark.skipif(sys.version_info < (3, 11), reason="add_note is 3.11+")


def notes(error: BaseException) -> list[str]:
    return list(getattr(error, "__notes__", []))


@needs_notes
def test_hint_other_operation() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", [1, 2, 3])
    to_f2 = PositionCoord("f", "D", "f2", "D", "r", [0, 0, 1])  # fits change_reference_point
    with pytest.raises(SemanticError) as info:
        p.change_point(to_f2)
    assert "hint: these operands fit PositionCoord.change_reference_point" in notes(info.value)
    assert "hint: these operands fit PositionCoord.compose" in notes(info.value)


@needs_notes
def test_hint_swapped() -> None:
    ab = PoseCoord("e", "a", "C", "f", "b", "D", "b", E)
    bc = PoseCoord("f", "b", "D", "g", "c", "E", "c", E)
    with pytest.raises(SemanticError) as info:
        bc.compose(ab)
    assert notes(info.value) == [
        "hint: these operands fit PoseCoord.compose with the subject and the argument swapped"
    ]


@needs_notes
def test_hint_inverse_argument() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", [1, 2, 3])
    backwards = PositionCoord("e", "C", "e2", "C", "r", [0, 0, 1])  # e w.r.t. e2, not e2 w.r.t. e
    with pytest.raises(SemanticError) as info:
        p.change_point(backwards)
    assert (
        "hint: these operands fit PositionCoord.change_point with the inverse of the argument"
        in (notes(info.value))
    )


@needs_notes
def test_no_hint_when_nothing_fits() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", [1, 2, 3])
    with pytest.raises(SemanticError) as info:
        p.change_point(PositionCoord("x", "X", "y", "Y", "s", [0, 0, 1]))
    assert notes(info.value) == []


def test_hints_are_stdlib_only_and_unknown_names_give_no_hint() -> None:
    from geotypes import _hints

    op = rules.OPERATIONS[("Pose", "compose")]
    known = {"self": ("f", "b", "D", "g", "c", "E"), "other": ("e", "a", "C", "f", "b", "D")}

    def slot_of(operand: str, slot: str) -> str | None:
        return known[operand][rules.RELATIONS["Pose"].slots.index(slot)]

    assert _hints.hints(op, slot_of) == [
        "hint: these operands fit Pose.compose with the subject and the argument swapped"
    ]
    assert _hints.hints(op, lambda operand, slot: None) == []
    assert Pose("e", "a", "C", "f", "b", "D").compose(Pose("f", "b", "D", "g", "c", "E")).names


def test_linear_velocity_change_point_second_argument() -> None:
    v = LinearVelocityCoord("e", "C", "D", "r", [1, 0, 0])
    p = PositionCoord("e2", "C", "e", "C", "r", [0, 1, 0])
    w = cls("AngularVelocityCoord")("C", "X", "r", [0, 0, 1])
    with pytest.raises(SemanticError) as info:
        v.change_point(p, angular_velocity=w)
    assert str(info.value) == (
        "LinearVelocityCoord.change_point: the reference body of the argument 'angular_velocity' "
        'must equal the reference body of the subject (expected "D", given "X")'
    )


def test_power_needs_the_same_point() -> None:
    twist = TwistCoord("e", "C", "D", "r", np.ones(6))
    wrench = WrenchCoord("e2", "C", "D", "r", np.ones(6))
    with pytest.raises(SemanticError, match='expected "e", given "e2"'):
        twist.power(wrench)
