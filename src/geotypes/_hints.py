"""Hints for a broken operation: which nearby call would fit the same operands.

Stdlib only, so that the mypy plugin can reuse it: both callers describe the
failing call by a function ``slot_of(operand, slot)`` giving the name in one
slot of one operand (``"self"`` is the subject), or None when it is unknown
(e.g. a plain ``str`` in mypy). A hint is given only when every constraint of
the alternative is known to hold. Alternatives, all derived from the table:

- another operation of the same class taking the same kinds of operands
  (``change_reference_point`` for ``change_point``, ``compose`` for both);
- the same operation with the subject and the argument swapped, when both are
  of the same kind (``b.compose(a)`` for ``a.compose(b)``);
- the same operation with the inverse of one argument (the argument of a change
  is *new w.r.t. old* for a point, *old w.r.t. new* for a reference point), or
  of the subject (a calibration read the other way round).

A relation of the wrong kind gets a hint too when both kinds are accelerations
(``rules.ACCELERATIONS``): the operations that convert one into the other
(``classical(twist)`` of a spatial acceleration, ``from_classical``, ...).
"""

from __future__ import annotations

from collections.abc import Callable

from geotypes import rules

__all__ = ["SlotOf", "fits", "hints", "inverse_hint", "inverse_names", "kind_hints"]

#: ``slot_of(operand, slot)``: the name in ``slot`` of ``operand``, None if unknown.
SlotOf = Callable[[str, str], "str | None"]


def _hold(constraints: tuple[rules.Constraint, ...], slot_of: SlotOf) -> bool:
    for constraint in constraints:
        given = slot_of(*constraint.given)
        if given is None or given != slot_of(*constraint.expected):
            return False
    return True


def fits(operation: rules.Operation, slot_of: SlotOf) -> bool:
    """Whether every constraint of ``operation`` (and of one of its forms) is known to hold."""
    if not _hold(operation.constraints, slot_of):
        return False
    return not operation.forms or any(_hold(f.constraints, slot_of) for f in operation.forms)


def _role(operation: rules.Operation, operand: str) -> str:
    if len(operation.relation_params) == 1 and not operation.classmethod:
        return "the argument"
    return f"the argument {operand!r}"


def _same_signature(a: rules.Operation, b: rules.Operation) -> bool:
    return a.classmethod == b.classmethod and [p.kind for p in a.params] == [
        p.kind for p in b.params
    ]


def _renamed(slot_of: SlotOf, mapping: dict[str, str]) -> SlotOf:
    """``slot_of`` seen through a renaming of operands (operand of the alternative -> ours)."""
    return lambda operand, slot: slot_of(mapping.get(operand, operand), slot)


def _inverted(slot_of: SlotOf, operand: str, kind: str) -> SlotOf | None:
    """``slot_of`` with ``operand`` replaced by its inverse, if its kind has one."""
    inverse = rules.OPERATIONS.get((kind, "inverse"))
    if inverse is None:
        return None
    source = dict(
        zip(rules.RELATIONS[kind].slots, (s for _, s in inverse.result.slots), strict=True)
    )

    def inverted(op: str, slot: str) -> str | None:
        return slot_of(op, source[slot]) if op == operand else slot_of(op, slot)

    return inverted


def inverse_hint(label: str, role: str) -> str:
    """The hint that the call fits with the inverse of one operand (``the argument 'x'``)."""
    return f"hint: these operands fit {label} with the inverse of {role}"


def inverse_names(kind: str, names: tuple[str, ...]) -> tuple[str, ...] | None:
    """The names of the inverse of a relation of ``kind`` named ``names``, if it has one."""
    inverse = rules.OPERATIONS.get((kind, "inverse"))
    if inverse is None:
        return None
    slots = rules.RELATIONS[kind].slots
    return tuple(names[slots.index(slot)] for _, slot in inverse.result.slots)


def hints(operation: rules.Operation, slot_of: SlotOf) -> list[str]:
    """Alternatives to a call of ``operation`` that fit its operands, as short sentences."""
    if fits(operation, slot_of):
        return []
    found: list[str] = []
    alternatives = [
        other
        for other in rules.operations_of(operation.owner)
        if other is not operation
        and _same_signature(operation, other)
        and other.is_operator == operation.is_operator  # no a + b offered for a.compose(b)
    ]
    for other in alternatives:
        mapping = dict(zip(other.operands, operation.operands, strict=True))
        if fits(other, _renamed(slot_of, mapping)):
            found.append(f"hint: these operands fit {other.label}")
    params = operation.relation_params
    if not operation.classmethod and len(params) == 1 and params[0].kind == operation.owner:
        name = params[0].name
        if fits(operation, _renamed(slot_of, {"self": name, name: "self"})):
            found.append(
                f"hint: these operands fit {operation.label} with the subject and the "
                "argument swapped"
            )
    for param in params:
        inverted = _inverted(slot_of, param.name, param.kind)
        if inverted is not None and fits(operation, inverted):
            found.append(inverse_hint(operation.label, _role(operation, param.name)))
    if not operation.classmethod:
        inverted = _inverted(slot_of, "self", operation.owner)
        if inverted is not None and fits(operation, inverted):
            found.append(inverse_hint(operation.label, "the subject"))
    return found


def _call(op: rules.Operation) -> str:
    """``SpatialAccelerationCoord.classical(twist)``: an operation as a call."""
    return f"{op.label}({', '.join(p.name for p in op.params)})"


def kind_hints(operation: rules.Operation, operand: str, got: str) -> list[str]:
    """A relation of kind ``got`` where ``operation`` expects another acceleration kind:
    the table's conversions between the two, as short sentences."""
    expected = operation.operand_kind(operand)
    if got == expected or not {got, expected} <= set(rules.ACCELERATIONS):
        return []

    def converts(source: str, target: str) -> list[rules.Operation]:
        """A method of ``source`` giving a ``target``, or a class method of ``target``
        building one from a ``source`` (its first argument)."""
        return [
            op
            for op in rules.OPERATIONS.values()
            if op.result.kind == target
            and not op.is_operator
            and (
                (op.owner == source and not op.classmethod)
                or (op.owner == target and op.classmethod and op.relation_params[0].kind == source)
            )
        ]

    found = [
        f"hint: {_article(got)} {got} is not {_article(expected)} {expected}: "
        f"{_call(op)} {'gives one' if op.owner == got else 'builds one from it'}"
        for op in converts(got, expected)
    ]
    found += [f"hint: {_call(op)} converts the other way round" for op in converts(expected, got)]
    return found


def _article(word: str) -> str:
    return "an" if word[:1] in "AEIOU" else "a"
