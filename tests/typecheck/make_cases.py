"""Write the generated type-check cases: one file per operation, from tests/oracle.py.

Each file holds a ``correct`` function whose call is revealed with its exact
type, and one ``broken_*`` function per constraint, each breaking that
constraint alone, with the expected diagnostic on the comment line above the
offending call. The oracle is the contract transcribed in the paper's notation;
it does not read ``geotypes.rules``.

Run ``python tests/typecheck/make_cases.py`` to rewrite, ``--check`` to verify.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

import oracle  # noqa: E402

CASES = HERE / "cases" / "generated"

NUMBERS = {
    "PositionCoord": "[0.1, 0.2, 0.3]",
    "OrientationCoord": "[[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]",
    "PoseCoord": (
        "[[0.0, -1.0, 0.0, 0.1], [1.0, 0.0, 0.0, 0.2], [0.0, 0.0, 1.0, 0.3], [0.0, 0.0, 0.0, 1.0]]"
    ),
    "LinearVelocityCoord": "[0.4, 0.5, 0.6]",
    "AngularVelocityCoord": "[0.7, 0.8, 0.9]",
    "TwistCoord": "[0.1, 0.2, 0.3, 0.4, 0.5, 0.6]",
    "ForceCoord": "[1.0, 2.0, 3.0]",
    "TorqueCoord": "[0.3, 0.2, 0.1]",
    "WrenchCoord": "[1.0, 2.0, 3.0, 0.3, 0.2, 0.1]",
    "AngularAccelerationCoord": "[0.2, 0.1, 0.3]",
    "LinearAccelerationCoord": "[0.5, 0.4, 0.6]",
    "SpatialAccelerationCoord": "[0.5, 0.4, 0.6, 0.2, 0.1, 0.3]",
    "SpecificForceCoord": "[0.1, 0.2, 9.8]",
    "GravityCoord": "[0.0, 0.0, -9.81]",
}

FRESH = {"point": "q", "body": "Q", "orientation_frame": "w", "coord": "w"}


def snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


def literal_type(kind: str, names: tuple[str, ...]) -> str:
    args = ", ".join(f"Literal['{n}']" for n in names)
    return f"geotypes.{kind}[{args}]"


def construct(kind: str, names: tuple[str, ...]) -> str:
    args = ", ".join(f'"{n}"' for n in names)
    if kind.endswith("Coord"):
        args += ", " + NUMBERS[kind]
    return f"{kind}({args})"


def _fresh(row: oracle.Row, slot: str) -> str:
    used = {lt for _, p in row.args for lt in p.letters}
    if row.subject is not None:
        used |= set(row.subject.letters)
    kind = "coord" if slot == "coord_frame" else slot.removeprefix("ref_")
    base = FRESH[kind]
    while base in used:
        base += base[0]
    return base


def _names(row: oracle.Row) -> dict[str, tuple[str, ...]]:
    names = {name: pattern.letters for name, pattern in row.args}
    if row.subject is not None:
        names["self"] = row.subject.letters
    return names


def _violations(
    row: oracle.Row, names: dict[str, tuple[str, ...]]
) -> list[oracle.Expected | oracle.FormError]:
    """The broken constraints (those every form shares), then the form error if any."""
    roles = oracle._roles(row)
    kinds = {name: p.kind for name, p in row.args}
    if row.subject is not None:
        kinds["self"] = row.subject.kind
    found: list[oracle.Expected | oracle.FormError] = []
    checked = oracle.form_constraints(row)[0] if row.forms else oracle.constraints(row)
    for (g_op, g_slot), (e_op, e_slot) in checked:
        given = names[g_op][oracle.SLOTS[kinds[g_op]].index(g_slot)]
        expected = names[e_op][oracle.SLOTS[kinds[e_op]].index(e_slot)]
        if given != expected:
            found.append(
                oracle.Expected(
                    oracle.code_of(g_slot, e_slot),
                    g_slot,
                    roles[g_op],
                    e_slot,
                    roles[e_op],
                    expected,
                    given,
                )
            )
    form_error = oracle.form_error(row, names)
    if form_error is not None:
        found.append(form_error)
    return found


def _fits(row: oracle.Row, names: dict[str, tuple[str, ...]]) -> bool:
    return not _violations(row, names)


def _inverse_names(kind: str, names: tuple[str, ...]) -> tuple[str, ...] | None:
    """The names of the inverse relation, by the oracle's own inverse row."""
    try:
        inverse = oracle.row(kind, "inverse")
    except KeyError:
        return None
    assert inverse.subject is not None
    assert inverse.result is not None
    by_letter = dict(zip(inverse.subject.letters, names, strict=True))
    return tuple(by_letter[letter] for letter in inverse.result.letters)


def _suggestions(row: oracle.Row, names: dict[str, tuple[str, ...]]) -> list[str]:
    """The notes for a broken call: nearby calls that fit the same operands.

    Another operation of the class taking the same kinds; the subject and the
    argument swapped; the inverse of one argument.
    """
    label = f"{row.owner}.{row.name}"
    notes = []
    kinds = [p.kind for _, p in row.args]
    for other in oracle.ROWS:
        if (
            other.owner != row.owner
            or other is row
            or (other.subject is None) != (row.subject is None)
        ):
            continue
        if [p.kind for _, p in other.args] != kinds or other.extra != row.extra:
            continue
        if (other.name in oracle.OPERATORS) != (row.name in oracle.OPERATORS):
            continue  # an operator is not offered for a method, nor the other way round
        renamed = {new: names[old] for (new, _), (old, _) in zip(other.args, row.args, strict=True)}
        if row.subject is not None:
            renamed["self"] = names["self"]
        if _fits(other, renamed):
            notes.append(f"hint: these operands fit {other.owner}.{other.name}")
    if row.subject is not None and len(row.args) == 1 and kinds[0] == row.owner:
        ((arg, _),) = row.args
        if _fits(row, {"self": names[arg], arg: names["self"]}):
            notes.append(
                f"hint: these operands fit {label} with the subject and the argument swapped"
            )
    roles = oracle._roles(row)
    for name, pattern in row.args:
        inverse = _inverse_names(pattern.kind, names[name])
        if inverse is not None and _fits(row, {**names, name: inverse}):
            role = "the argument" if roles[name] == "argument" else f"the {roles[name]}"
            notes.append(f"hint: these operands fit {label} with the inverse of {role}")
    if row.subject is not None:
        inverse = _inverse_names(row.subject.kind, names["self"])
        if inverse is not None and _fits(row, {**names, "self": inverse}):
            notes.append(f"hint: these operands fit {label} with the inverse of the subject")
    return notes


def _call(row: oracle.Row, names: dict[str, str] | None = None) -> str:
    """The call; ``names`` gives the literal of each name parameter (default: its letter)."""
    given = dict(row.names, **(names or {}))
    args = [name for name, _ in row.args]
    args += [f'"{given[name]}"' for name, _ in row.names]
    args += ["0.5" for _ in row.extra]
    target = "subject" if row.subject is not None else row.owner
    if row.name in oracle.OPERATORS:  # operator syntax: a + b, k * a (__rmul__), a / k
        (arg,) = args
        symbol = oracle.OPERATORS[row.name]
        return f"{arg} {symbol} {target}" if row.name == "__rmul__" else f"{target} {symbol} {arg}"
    return f"{target}.{row.name}({', '.join(args)})"


def _setup(row: oracle.Row, names: dict[str, tuple[str, ...]]) -> list[str]:
    lines = []
    if row.subject is not None:
        lines.append(f"    subject = {construct(row.subject.kind, names['self'])}")
    for name, pattern in row.args:
        lines.append(f"    {name} = {construct(pattern.kind, names[name])}")
    return lines


def _import(names: list[str]) -> str:
    """``from geotypes import ...``, one name a line when it is too long for one line."""
    line = f"from geotypes import {', '.join(names)}"
    if len(line) <= 100:
        return line
    return "from geotypes import (\n" + "".join(f"    {name},\n" for name in names) + ")"


def case_file(row: oracle.Row) -> str:
    label = f"{row.owner}.{row.name}"
    kinds = {row.owner} | {p.kind for _, p in row.args}
    out = [
        f'"""{label}: generated by tests/typecheck/make_cases.py from tests/oracle.py."""',
        "",
        "from typing_extensions import reveal_type",
        "",
        _import(sorted(kinds)),
        "",
        "",
        "def correct() -> None:",
    ]
    names = _names(row)
    out += _setup(row, names)
    revealed = "float" if row.result is None else literal_type(row.result.kind, row.result.letters)
    out.append(f'    # N: Revealed type is "{revealed}"')
    out.append(f"    reveal_type({_call(row)})")
    for (form, _), form_row in list(zip(row.forms, oracle.form_rows(row), strict=False))[1:]:
        out += ["", "", f"def correct_{form.replace(' ', '_')}() -> None:"]
        out += _setup(form_row, _names(form_row))
        out.append(f'    # N: Revealed type is "{revealed}"')
        out.append(f"    reveal_type({_call(form_row)})")
    kinds_of = {name: p.kind for name, p in row.args}
    if row.subject is not None:  # the subject on the given side (dynamics.md's gravity)
        kinds_of["self"] = row.subject.kind
    for (g_op, g_slot), _ in oracle.constraints(row):
        kind = kinds_of[g_op]
        slots = oracle.SLOTS[kind]
        broken = list(names[g_op])
        fresh = _fresh(row, g_slot)
        broken[slots.index(g_slot)] = fresh
        if kind in oracle.PINNED and g_slot in ("coord_frame", "ref_orientation_frame"):
            broken[slots.index("coord_frame")] = fresh
            broken[slots.index("ref_orientation_frame")] = fresh
        changed = dict(names)
        changed[g_op] = tuple(broken)
        out += ["", "", f"def broken_{g_op}_{g_slot}() -> None:"]
        out += _setup(row, changed)
        for expected in _violations(row, changed):
            out.append(f"    # E[{expected.code}]: {expected.message(label)}")
        for note in _suggestions(row, changed):
            out.append(f"    # N: {note}")
        out.append(f"    {_call(row)}")
    for name, _ in row.names:
        out += ["", "", f"def broken_{name}_empty() -> None:"]
        out += _setup(row, names)
        out.append(f"    # E[geo-name]: {oracle.name_message(label, name)}")
        out.append(f"    {_call(row, {name: ''})}")
    return "\n".join(out) + "\n"


def expected_files() -> dict[Path, str]:
    return {CASES / f"{snake(row.owner)}__{row.name}.py": case_file(row) for row in oracle.ROWS}


def main(argv: list[str]) -> int:
    files = expected_files()
    if "--check" in argv:
        stale = [p for p, text in files.items() if not p.exists() or p.read_text() != text]
        extra = [p for p in CASES.glob("*.py") if p not in files]
        for path in stale + extra:
            print(f"out of date: {path}")
        return 1 if stale or extra else 0
    CASES.mkdir(parents=True, exist_ok=True)
    for path in CASES.glob("*.py"):
        if path not in files:
            path.unlink()
    for path, text in files.items():
        path.write_text(text)
    print(f"wrote {len(files)} case files to {CASES}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
