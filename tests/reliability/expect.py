"""What the contract says about one generated call: an oracle straight from semantics.md.

Everything here derives from ``tests/oracle.py`` (the contract in the paper's
notation: the same letter is the same name) and the message wording of
semantics.md; nothing reads ``geotypes.rules``. The generator asks it, for
concrete operand names, which constraints are broken (with their messages and
error codes), which hints accompany them, and the names of the result.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from tests import oracle
from tests.typecheck import make_cases

Names = tuple[str, ...]

#: Slot -> the category of name it holds (the pools the generator draws from).
CATEGORY = {
    "point": "point",
    "ref_point": "point",
    "orientation_frame": "frame",
    "ref_orientation_frame": "frame",
    "coord_frame": "frame",
    "body": "body",
    "ref_body": "body",
}


@dataclass(frozen=True)
class Message:
    """A diagnostic the contract requires: its code and text."""

    code: str
    text: str


def label(row: oracle.Row) -> str:
    return f"{row.owner}.{row.name}"


def kinds(row: oracle.Row) -> dict[str, str]:
    """The kind of every operand of the row (``self`` for the subject)."""
    found = {name: pattern.kind for name, pattern in row.args}
    if row.subject is not None:
        found["self"] = row.subject.kind
    return found


def violations(row: oracle.Row, names: dict[str, Names]) -> list[Message]:
    """Every broken constraint of the call, worded as semantics.md words it."""
    return [
        Message(expected.code, expected.message(label(row)))
        for expected in make_cases._violations(row, names)
    ]


def hints(row: oracle.Row, names: dict[str, Names]) -> list[str]:
    """The notes that accompany a broken call (other operation, swapped, inverse): for
    a broken constraint every form shares, not for a form error alone (no form fits:
    the message lists the forms)."""
    broken = make_cases._violations(row, names)
    if not any(isinstance(v, make_cases.oracle.Expected) for v in broken):
        return []
    return make_cases._suggestions(row, names)


def kind_error(row: oracle.Row, operand: str, given: str) -> Message:
    """An argument that is not a relation of the kind the operation needs."""
    role = oracle._roles(row)[operand]
    want = kinds(row)[operand]
    article = "an" if want[0] in "AEIOU" else "a"
    return Message("geo-kind", f"{label(row)}: the {role} must be {article} {want}, given {given}")


#: The acceleration families (dynamics.md): a wrong kind between two of them is hinted at.
_ACCELERATIONS = {
    "AngularAcceleration",
    "LinearAcceleration",
    "SpatialAcceleration",
    "SpecificForce",
    "Gravity",
}


def kind_hints(row: oracle.Row, operand: str, given: str) -> list[str]:
    """The notes of a wrong kind between two acceleration kinds: the contract's
    conversions of one into the other (a method of the given kind, or a class method of
    the wanted one whose first argument is of the given kind), then the other way."""
    want = kinds(row)[operand]
    if given == want or not {given.removesuffix("Coord"), want.removesuffix("Coord")} <= (
        _ACCELERATIONS
    ):
        return []

    def conversions(source: str, target: str) -> list[oracle.Row]:
        return [
            r
            for r in oracle.ROWS
            if r.result is not None
            and r.result.kind == target
            and r.name not in oracle.OPERATORS
            and (
                (r.owner == source and r.subject is not None)
                or (r.owner == target and r.subject is None and r.args[0][1].kind == source)
            )
        ]

    def call(r: oracle.Row) -> str:
        return f"{r.owner}.{r.name}({', '.join(name for name, _ in r.args)})"

    def article(word: str) -> str:
        return "an" if word[0] in "AEIOU" else "a"

    notes = [
        f"hint: {article(given)} {given} is not {article(want)} {want}: {call(r)} "
        + ("gives one" if r.owner == given else "builds one from it")
        for r in conversions(given, want)
    ]
    return notes + [
        f"hint: {call(r)} converts the other way round" for r in conversions(want, given)
    ]


def union_form_error(row: oracle.Row, names: dict[str, tuple[tuple[str, ...], ...]]) -> Message:
    """The error of a call of an operation with forms whose operands' slots hold unions
    of literals (``names``: the members of each slot) and some member combination fits
    no form: the forms, the given unions, and the code of the first constraint of the
    nearest form that some pair of members breaks (as ``oracle.form_error`` words it for
    single names, semantics.md's union rule: a union must hold one of its members)."""
    kinds_of = kinds(row)

    def members(ref: tuple[str, str]) -> tuple[str, ...]:
        return names[ref[0]][oracle.SLOTS[kinds_of[ref[0]]].index(ref[1])]

    def shown(ref: tuple[str, str]) -> str:
        return " | ".join(f'"{member}"' for member in sorted(members(ref)))

    def broken(constraint: tuple[tuple[str, str], tuple[str, str]]) -> bool:
        return any(a != b for a in members(constraint[0]) for b in members(constraint[1]))

    _, own = oracle.form_constraints(row)
    described = [
        f"a {form} ({', '.join(f'{oracle.WORDS[g[1]]} {shown(e)}' for g, e in form_own)})"
        for (form, _), form_own in zip(row.forms, own, strict=True)
    ]
    given_refs: list[tuple[str, str]] = []
    for form_own in own:
        given_refs += [g for g, _ in form_own if g not in given_refs]
    operand = given_refs[0][0]
    given = ", ".join(f"{oracle.WORDS[g[1]]} {shown(g)}" for g in given_refs)
    failing = [[c for c in form if broken(c)] for form in own]
    nearest = min(range(len(own)), key=lambda i: len(failing[i]))
    (_, g_slot), (_, e_slot) = failing[nearest][0]
    text = (
        f"{label(row)}: the {oracle._roles(row)[operand]} must be "
        f"{', '.join(described[:-1])} or {described[-1]}; given {given}"
    )
    return Message(oracle.code_of(g_slot, e_slot), text)


def pinned_error(kind: str, ref_frame: str, coord_frame: str) -> Message:
    """An orientation or pose not expressed in its reference orientation frame."""
    return Message(
        "geo-coord-frame",
        f"{kind}: the coordinate frame must equal the reference orientation frame "
        f'(expected "{ref_frame}", given "{coord_frame}")',
    )


def empty_name_error(kind: str, slot: str) -> Message:
    return Message(
        "geo-name", f'{kind}: the {oracle.WORDS[slot]} must be a non-empty name, given ""'
    )


def binding(row: oracle.Row, names: dict[str, Names]) -> dict[str, str]:
    """Letter -> name, from every operand (for a correct call the letters agree)."""
    bound: dict[str, str] = {}
    patterns = dict(row.args)
    if row.subject is not None:  # the subject first: an argument may fit another form
        patterns = {"self": row.subject, **patterns}
    for operand, pattern in patterns.items():
        for letter, name in zip(pattern.letters, names[operand], strict=True):
            bound.setdefault(letter, name)
    for param, letter in row.names:  # a name argument: its literal fills a result slot
        bound.setdefault(letter, names[param][0])
    return bound


def result_names(row: oracle.Row, names: dict[str, Names]) -> Names | None:
    """The names of the result of a correct call (None for a float)."""
    if row.result is None:
        return None
    bound = binding(row, names)
    return tuple(bound[letter] for letter in row.result.letters)


def revealed(kind: str, names: Names) -> str:
    return make_cases.literal_type(kind, names)


def slot_category(kind: str, slot_index: int) -> str:
    return CATEGORY[oracle.SLOTS[kind][slot_index]]


def helper_violations(
    row: oracle.Row, names: dict[str, Names], function: str, nested: bool = False
) -> list[Message]:
    """A call of a user's helper generic over names, one type variable per letter of the
    row (``def helper(subject: PositionCoord[E, C, F, D, R], other: ...)``).

    semantics.md: a user's function is an operation, and a type variable keeps the
    names of each call. The first name a letter meets binds it; every later slot
    holding the letter must hold that name: the first one met in the same slot, if
    any, else the first one. Parameters in order (``subject`` first), slots in order.
    ``nested``: each relation parameter is a list holding the operand, which messages
    name "an element of argument 'p'" ("the same element" of the one compared with).
    """

    def where(param: str, other: str | None = None) -> str:
        if not nested:
            return f"argument {param!r}"
        return f"{'the same' if other == param else 'an'} element of argument {param!r}"

    operands = (["self"] if row.subject is not None else []) + [n for n, _ in row.args]
    patterns = dict(row.args)
    if row.subject is not None:
        patterns["self"] = row.subject
    first: dict[str, tuple[str, str, str]] = {}
    same: dict[tuple[str, str], tuple[str, str, str]] = {}
    found: list[Message] = []
    for operand in operands:
        param = "subject" if operand == "self" else operand
        pattern = patterns[operand]
        slots = oracle.SLOTS[pattern.kind]
        for slot, letter, name in zip(slots, pattern.letters, names[operand], strict=True):
            here = (name, param, slot)
            earlier_in_slot = same.setdefault((letter, slot), here)
            if letter not in first:
                first[letter] = here
                continue
            reference = earlier_in_slot if earlier_in_slot != here else first[letter]
            want, ref_param, ref_slot = reference
            if name == want:
                continue
            text = (
                f"{function}: the {oracle.WORDS[slot]} of {where(param)} must equal the "
                f"{oracle.WORDS[ref_slot]} of {where(ref_param, param)} "
                f'(expected "{want}", given "{name}")'
            )
            message = Message(oracle.code_of(slot, ref_slot), text)
            if message not in found:
                found.append(message)
    for param, letter in row.names:  # a bare name: a letter of its own in every row
        assert letter not in first, f"{label(row)}: {param} shares a letter"
    return found


def _inverse(kind: str, names: Names) -> Names | None:
    """The names of the inverse of a relation, from the oracle's ``inverse`` row."""
    try:
        row = oracle.row(kind, "inverse")
    except KeyError:
        return None
    assert row.subject is not None
    assert row.result is not None
    bound = dict(zip(row.subject.letters, names, strict=True))
    return tuple(bound[letter] for letter in row.result.letters)


def helper_hints(row: oracle.Row, names: dict[str, Names], function: str) -> list[str]:
    """The hints of a broken helper call: each relation argument whose inverse fits."""
    if not helper_violations(row, names, function):
        return []
    found = []
    operands = (["self"] if row.subject is not None else []) + [n for n, _ in row.args]
    kinds_of = kinds(row)
    for operand in operands:
        inverted = _inverse(kinds_of[operand], names[operand])
        if inverted is None:
            continue
        if not helper_violations(row, {**names, operand: inverted}, function):
            param = "subject" if operand == "self" else operand
            found.append(
                f"hint: these operands fit {function} with the inverse of the argument {param!r}"
            )
    return found


# --------------------------------------------------------------------------
# Roles (third edition): names typed by a NewType over str, values from a config.
# --------------------------------------------------------------------------
# A role program writes some names as roles (``Role_e = NewType("Role_e", str)``,
# ``R_e = Role_e(CONFIG["e"])`` with ``CONFIG["e"] == "e"``), always the same name as
# the same role, distinct strings per role. At run time the strings are compared: the
# literal verdicts stand. Statically (semantics.md, "Roles"): two roles are compared
# by role, two literals by name, a role against a literal is unknown (never an error).

#: The tail of a violation: the two names, as the literal oracle quotes them.
_NAMES_TAIL = re.compile(r'\(expected "(?P<want>[^"]*)", given "(?P<got>[^"]*)"\)$')


def role_of(name: str) -> str:
    """The role a roled name is written with (its NewType)."""
    return f"Role_{name}"


def shown(name: str, roled: frozenset[str]) -> str:
    """A name as static messages show it: a role by its name, a literal quoted."""
    return role_of(name) if name in roled else f'"{name}"'


def definite(want: str, got: str, roled: frozenset[str]) -> bool:
    """Statically known to differ: both roles or both literals (a role against a literal
    is unknown)."""
    return (want in roled) == (got in roled)


def static_message(message: Message, roled: frozenset[str]) -> Message | None:
    """A literal violation as mypy words it in a role program, None if unknown there."""
    match = _NAMES_TAIL.search(message.text)
    if match is None:
        return message  # no names in it (a kind error, an empty name)
    want, got = match["want"], match["got"]
    if not definite(want, got, roled):
        return None
    tail = f"(expected {shown(want, roled)}, given {shown(got, roled)})"
    return Message(message.code, message.text[: match.start()] + tail)


def static_messages(messages: list[Message], roled: frozenset[str]) -> list[Message]:
    found = [static_message(m, roled) for m in messages]
    return [m for m in found if m is not None]


def role_violations(
    row: oracle.Row, names: dict[str, Names], roled: frozenset[str]
) -> list[Message]:
    """The diagnostics mypy prints for an operation in a role program: the broken shared
    constraints known statically, then the form error if no form can fit statically."""
    shared = [
        Message(v.code, v.message(label(row)))
        for v in make_cases._violations(row, names)
        if isinstance(v, make_cases.oracle.Expected)
    ]
    found = static_messages(shared, roled)
    form = role_form_error(row, names, roled)
    if form is not None:
        found.append(form)
    return found


def role_hints(row: oracle.Row, names: dict[str, Names], roled: frozenset[str]) -> list[str]:
    """mypy's notes in a role program: the literal suggestions, given when a shared
    constraint is statically broken (the fits it suggests compare names alike)."""
    shared = [
        v for v in make_cases._violations(row, names) if isinstance(v, make_cases.oracle.Expected)
    ]
    if not any(definite(v.expected_name, v.given_name, roled) for v in shared):
        return []
    return make_cases._suggestions(row, names)


def role_form_error(
    row: oracle.Row, names: dict[str, Names], roled: frozenset[str]
) -> Message | None:
    """``integrate`` in a role program: no form fits statically only if every form has a
    constraint known to be broken; the message shows roles by name."""
    if not row.forms:
        return None
    kinds_of = kinds(row)

    def name(ref: tuple[str, str]) -> str:
        return names[ref[0]][oracle.SLOTS[kinds_of[ref[0]]].index(ref[1])]

    _, own = oracle.form_constraints(row)
    broken = [[c for c in form if name(c[0]) != name(c[1])] for form in own]
    known = [[c for c in form if definite(name(c[1]), name(c[0]), roled)] for form in broken]
    if any(not k for k in known):
        return None  # a form fits, or only unknown names keep it possible
    described = []
    for (form, _), form_own in zip(row.forms, own, strict=True):
        wanted = ", ".join(f"{oracle.WORDS[g[1]]} {shown(name(e), roled)}" for g, e in form_own)
        described.append(f"a {form} ({wanted})")
    given_refs: list[tuple[str, str]] = []
    for form_own in own:
        given_refs += [g for g, _ in form_own if g not in given_refs]
    operand = given_refs[0][0]
    given = ", ".join(f"{oracle.WORDS[g[1]]} {shown(name(g), roled)}" for g in given_refs)
    nearest = min(range(len(own)), key=lambda i: len(known[i]))
    (_, g_slot), (_, e_slot) = known[nearest][0]
    text = (
        f"{label(row)}: the {oracle._roles(row)[operand]} must be "
        f"{', '.join(described[:-1])} or {described[-1]}; given {given}"
    )
    return Message(oracle.code_of(g_slot, e_slot), text)


def role_helper_hints(
    row: oracle.Row, names: dict[str, Names], function: str, roled: frozenset[str]
) -> list[str]:
    """A helper's hints in a role program: an inverse fits when nothing statically
    broken remains and it adds no unknown equality (a role against a literal), as the
    plugin counts them."""

    def verdicts(trial: dict[str, Names]) -> tuple[int, int]:
        """(statically broken, unknown) equalities of the call."""
        found = helper_violations(row, trial, function)
        known = static_messages(found, roled)
        return len(known), len(found) - len(known)

    broken, unknown = verdicts(names)
    if not broken:
        return []
    found = []
    operands = (["self"] if row.subject is not None else []) + [n for n, _ in row.args]
    kinds_of = kinds(row)
    for operand in operands:
        inverted = _inverse(kinds_of[operand], names[operand])
        if inverted is None:
            continue
        trial_broken, trial_unknown = verdicts({**names, operand: inverted})
        if not trial_broken and trial_unknown <= unknown:
            param = "subject" if operand == "self" else operand
            found.append(
                f"hint: these operands fit {function} with the inverse of the argument {param!r}"
            )
    return found


def role_type(text: str, roled: frozenset[str], module: str | None) -> str:
    """A literal type's text (``Literal['e']``) with each roled name as its role (the
    module's ``Role_e``; unqualified in an annotation)."""
    prefix = f"{module}." if module else ""
    return re.sub(
        r"Literal\['([^']*)'\]",
        lambda m: f"{prefix}{role_of(m[1])}" if m[1] in roled else m[0],
        text,
    )
