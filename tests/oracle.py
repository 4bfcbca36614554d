"""An independent oracle of the contract, written straight from semantics.md.

It does not read ``geotypes.rules``. Every operation is transcribed in the
paper's own notation: the subject, each argument and the result are patterns
of letters, and *the same letter means the same name* (De Laet et al. mark
equality constraints exactly so, by repeating a primitive). Anything the
pattern does not share is free.

Letters are placeholders; ``instantiate`` gives them concrete names. The oracle
answers: which calls are correct, which constraint a changed name breaks
(given slot, expected slot, both names), and the exact result.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

SLOTS: dict[str, tuple[str, ...]] = {
    "Position": ("point", "body", "ref_point", "ref_body"),
    "Orientation": ("orientation_frame", "body", "ref_orientation_frame", "ref_body"),
    "Pose": (
        "point",
        "orientation_frame",
        "body",
        "ref_point",
        "ref_orientation_frame",
        "ref_body",
    ),
    "LinearVelocity": ("point", "body", "ref_body"),
    "AngularVelocity": ("body", "ref_body"),
    "Twist": ("point", "body", "ref_body"),
    "Force": ("body", "ref_body"),
    "Torque": ("point", "body", "ref_body"),
    "Wrench": ("point", "body", "ref_body"),
    # accelerations (dynamics.md)
    "AngularAcceleration": ("body", "ref_body"),
    "LinearAcceleration": ("point", "body", "ref_body"),
    "SpatialAcceleration": ("point", "body", "ref_body"),
    "SpecificForce": ("point", "body", "ref_body"),
    "Gravity": ("ref_body",),
}
for _name in list(SLOTS):
    SLOTS[_name + "Coord"] = (*SLOTS[_name], "coord_frame")

#: Orientations and poses are expressed in their reference orientation frame.
PINNED = {"OrientationCoord", "PoseCoord"}

WORDS = {
    "point": "point",
    "orientation_frame": "orientation frame",
    "body": "body",
    "ref_point": "reference point",
    "ref_orientation_frame": "reference orientation frame",
    "ref_body": "reference body",
    "coord_frame": "coordinate frame",
}

CODE = {
    "point": "geo-point",
    "ref_point": "geo-point",
    "orientation_frame": "geo-orientation-frame",
    "ref_orientation_frame": "geo-orientation-frame",
    "body": "geo-body",
    "ref_body": "geo-body",
}


@dataclass(frozen=True)
class Pattern:
    kind: str
    letters: tuple[str, ...]


def P(kind: str, letters: str) -> Pattern:
    pattern = Pattern(kind, tuple(letters.split()))
    if len(pattern.letters) != len(SLOTS[kind]):
        raise ValueError(f"oracle: {kind} needs {len(SLOTS[kind])} letters: {letters}")
    return pattern


@dataclass(frozen=True, eq=False)
class Row:
    """One operation of the contract: subject (None for a class method), args, result."""

    owner: str
    name: str
    subject: Pattern | None
    args: tuple[tuple[str, Pattern], ...]
    result: Pattern | None  # None: a float
    extra: tuple[str, ...] = ()  # non-relation parameters (dt)
    #: where a letter stands in two slots of the subject, the one the contract names
    #: (``"slot"``), or the operand and slot it names (``"other.body"``)
    prefer: dict[tuple[str, str], str] = field(default_factory=dict)
    #: name parameters (a body name), each with the letter it puts in the result
    names: tuple[tuple[str, str], ...] = ()
    #: alternative forms of the arguments (name, arguments); ``args`` is the first
    forms: tuple[tuple[str, tuple[tuple[str, Pattern], ...]], ...] = ()
    #: the operands in the order they fix letters, where the contract writes another
    #: order than the subject's then the arguments' (``G.ref_body = F.ref_body``)
    order: tuple[str, ...] = ()


def _rows() -> list[Row]:
    rows: list[Row] = []

    def add(
        owner: str,
        name: str,
        subject: str | None,
        args: dict[str, Pattern],
        result: Pattern | None,
        extra: tuple[str, ...] = (),
        prefer: dict[tuple[str, str], str] | None = None,
        names: dict[str, str] | None = None,
        forms: dict[str, dict[str, Pattern]] | None = None,
        order: tuple[str, ...] = (),
    ) -> None:
        rows.append(
            Row(
                owner,
                name,
                P(owner, subject) if subject is not None else None,
                tuple(args.items()),
                result,
                extra,
                prefer or {},
                tuple((names or {}).items()),
                tuple((form, tuple(a.items())) for form, a in (forms or {}).items()),
                order,
            )
        )

    def ccf(owner: str, subject: str, result: str) -> None:
        add(
            owner,
            "change_coordinate_frame",
            subject,
            {"orientation": P("OrientationCoord", "r X s Y s")},
            P(owner, result),
        )

    # Position (e|C, f|D, [r])
    s = "e C f D r"
    add("PositionCoord", "inverse", s, {}, P("PositionCoord", "f D e C r"))
    add(
        "PositionCoord",
        "compose",
        s,
        {"other": P("PositionCoord", "f D g E r")},
        P("PositionCoord", "e C g E r"),
    )
    add(
        "PositionCoord",
        "change_point",
        s,
        {"position": P("PositionCoord", "e2 C e C r")},
        P("PositionCoord", "e2 C f D r"),
    )
    add(
        "PositionCoord",
        "change_reference_point",
        s,
        {"position": P("PositionCoord", "f D f2 D r")},
        P("PositionCoord", "e C f2 D r"),
    )
    ccf("PositionCoord", s, "e C f D s")
    # Coincident points (second edition): the point of body B coinciding with e, or with f
    add("PositionCoord", "as_point_of", s, {}, P("PositionCoord", "e B f D r"), names={"body": "B"})
    add(
        "PositionCoord",
        "as_reference_point_of",
        s,
        {},
        P("PositionCoord", "e C f B r"),
        names={"ref_body": "B"},
    )
    # Orientation ([a]|C, [b]|D, [b])
    s = "a C b D b"
    add("OrientationCoord", "inverse", s, {}, P("OrientationCoord", "b D a C a"))
    add(
        "OrientationCoord",
        "compose",
        s,
        {"other": P("OrientationCoord", "b D c E c")},
        P("OrientationCoord", "a C c E c"),
    )
    add(
        "OrientationCoord",
        "change_orientation_frame",
        s,
        {"orientation": P("OrientationCoord", "a2 C a C a")},
        P("OrientationCoord", "a2 C b D b"),
    )
    add(
        "OrientationCoord",
        "change_reference_orientation_frame",
        s,
        {"orientation": P("OrientationCoord", "b D b2 D b2")},
        P("OrientationCoord", "a C b2 D b2"),
    )
    # Pose ((e,[a])|C, (f,[b])|D, [b])
    s = "e a C f b D b"
    add("PoseCoord", "inverse", s, {}, P("PoseCoord", "f b D e a C a"))
    add(
        "PoseCoord",
        "compose",
        s,
        {"other": P("PoseCoord", "f b D g c E c")},
        P("PoseCoord", "e a C g c E c"),
    )
    add(
        "PoseCoord",
        "change_point",
        s,
        {"position": P("PositionCoord", "e2 C e C b")},
        P("PoseCoord", "e2 a C f b D b"),
    )
    add(
        "PoseCoord",
        "change_reference_point",
        s,
        {"position": P("PositionCoord", "f D f2 D b")},
        P("PoseCoord", "e a C f2 b D b"),
    )
    add(
        "PoseCoord",
        "change_orientation_frame",
        s,
        {"orientation": P("OrientationCoord", "a2 C a C a")},
        P("PoseCoord", "e a2 C f b D b"),
    )
    add(
        "PoseCoord",
        "change_reference_orientation_frame",
        s,
        {"orientation": P("OrientationCoord", "b D b2 D b2")},
        P("PoseCoord", "e a C f b2 D b2"),
    )
    add("PoseCoord", "position", s, {}, P("PositionCoord", "e C f D b"))
    add("PoseCoord", "orientation", s, {}, P("OrientationCoord", "a C b D b"))
    add(
        "PoseCoord",
        "from_position_orientation",
        None,
        {
            "position": P("PositionCoord", "e C f D b"),
            "orientation": P("OrientationCoord", "a C b D b"),
        },
        P("PoseCoord", "e a C f b D b"),
    )
    add(
        "PoseCoord",
        "transform",
        s,
        {"position": P("PositionCoord", "x X e C a")},
        P("PositionCoord", "x X f D b"),
    )
    # integrate (second edition): the twist of C w.r.t. D in one of three forms, the
    # names choosing the formula: at e in [a] (body), at e in [b] (mixed), at f in [b]
    # (spatial: the point of C coinciding with f)
    integrate_forms = {
        "body twist": {"twist": P("TwistCoord", "e C D a")},
        "mixed twist": {"twist": P("TwistCoord", "e C D b")},
        "spatial twist": {"twist": P("TwistCoord", "f C D b")},
    }
    add(
        "PoseCoord",
        "integrate",
        s,
        integrate_forms["body twist"],
        P("PoseCoord", s),
        extra=("dt",),
        prefer={("twist", "coord_frame"): "ref_orientation_frame"},
        forms=integrate_forms,
    )
    # Linear velocity (e|C, D, [r]); angular velocity (C, D, [r]); twist (e|C, D, [r])
    for kind in ("LinearVelocityCoord", "TwistCoord"):
        s = "e C D r"
        add(kind, "inverse", s, {}, P(kind, "e D C r"))
        add(kind, "compose", s, {"other": P(kind, "e D E r")}, P(kind, "e C E r"))
        ccf(kind, s, "e C D s")
    add(
        "LinearVelocityCoord",
        "change_point",
        "e C D r",
        {
            "position": P("PositionCoord", "e2 C e C r"),
            "angular_velocity": P("AngularVelocityCoord", "C D r"),
        },
        P("LinearVelocityCoord", "e2 C D r"),
    )
    add("AngularVelocityCoord", "inverse", "C D r", {}, P("AngularVelocityCoord", "D C r"))
    add(
        "AngularVelocityCoord",
        "compose",
        "C D r",
        {"other": P("AngularVelocityCoord", "D E r")},
        P("AngularVelocityCoord", "C E r"),
    )
    ccf("AngularVelocityCoord", "C D r", "C D s")
    add(
        "TwistCoord",
        "change_point",
        "e C D r",
        {"position": P("PositionCoord", "e2 C e C r")},
        P("TwistCoord", "e2 C D r"),
    )
    add(
        "TwistCoord",
        "from_velocities",
        None,
        {
            "linear": P("LinearVelocityCoord", "e C D r"),
            "angular": P("AngularVelocityCoord", "C D r"),
        },
        P("TwistCoord", "e C D r"),
    )
    add("TwistCoord", "linear", "e C D r", {}, P("LinearVelocityCoord", "e C D r"))
    add("TwistCoord", "angular", "e C D r", {}, P("AngularVelocityCoord", "C D r"))
    add("TwistCoord", "power", "e C D r", {"wrench": P("WrenchCoord", "e C D r")}, None)
    # Force (C, D, [r]); torque (e|C, D, [r]); wrench (e|C, D, [r]): action-reaction inverses
    add("ForceCoord", "inverse", "C D r", {}, P("ForceCoord", "D C r"))
    ccf("ForceCoord", "C D r", "C D s")
    for kind in ("TorqueCoord", "WrenchCoord"):
        add(kind, "inverse", "e C D r", {}, P(kind, "e D C r"))
        ccf(kind, "e C D r", "e C D s")
    add(
        "TorqueCoord",
        "change_point",
        "e C D r",
        {"position": P("PositionCoord", "e2 C e C r"), "force": P("ForceCoord", "C D r")},
        P("TorqueCoord", "e2 C D r"),
    )
    add(
        "WrenchCoord",
        "change_point",
        "e C D r",
        {"position": P("PositionCoord", "e2 C e C r")},
        P("WrenchCoord", "e2 C D r"),
    )
    add(
        "WrenchCoord",
        "from_force_torque",
        None,
        {"force": P("ForceCoord", "C D r"), "torque": P("TorqueCoord", "e C D r")},
        P("WrenchCoord", "e C D r"),
    )
    add("WrenchCoord", "force", "e C D r", {}, P("ForceCoord", "C D r"))
    add("WrenchCoord", "torque", "e C D r", {}, P("TorqueCoord", "e C D r"))
    # Arithmetic of like relations (second edition): a + b and a - b with every name of b
    # the same as a's; k * a, a * k, a / k with a real k. The names are kept.
    for kind, s in (
        ("PositionCoord", "e C f D r"),
        ("LinearVelocityCoord", "e C D r"),
        ("AngularVelocityCoord", "C D r"),
        ("TwistCoord", "e C D r"),
        ("ForceCoord", "C D r"),
        ("TorqueCoord", "e C D r"),
        ("WrenchCoord", "e C D r"),
    ):
        for operator in ("__add__", "__sub__"):
            add(kind, operator, s, {"other": P(kind, s)}, P(kind, s))
        for operator in ("__mul__", "__rmul__", "__truediv__"):
            add(kind, operator, s, {}, P(kind, s), extra=("factor",))
    _acceleration_rows(add, ccf)
    return rows


def _acceleration_rows(add: Any, ccf: Any) -> None:
    """dynamics.md: the acceleration of C w.r.t. D (point e, in [r]), specific force, gravity.

    The velocities an operation needs carry the same letters as the relation they
    belong to: the angular velocity of D w.r.t. E is ``D E r``.
    """
    # Angular acceleration (C, D, [r])
    add("AngularAccelerationCoord", "inverse", "C D r", {}, P("AngularAccelerationCoord", "D C r"))
    add(
        "AngularAccelerationCoord",
        "compose",
        "C D r",
        {
            "other": P("AngularAccelerationCoord", "D E r"),
            "other_angular_velocity": P("AngularVelocityCoord", "D E r"),
            "angular_velocity": P("AngularVelocityCoord", "C D r"),
        },
        P("AngularAccelerationCoord", "C E r"),
        prefer={("other_angular_velocity", "body"): "other.body"},  # W_de's bodies = A's
    )
    ccf("AngularAccelerationCoord", "C D r", "C D s")
    # Linear (classical) acceleration (e|C, D, [r]) and specific force (e|C, W, [r])
    for kind in ("LinearAccelerationCoord", "SpecificForceCoord"):
        add(
            kind,
            "change_point",
            "e C D r",
            {
                "position": P("PositionCoord", "e2 C e C r"),
                "angular_velocity": P("AngularVelocityCoord", "C D r"),
                "angular_acceleration": P("AngularAccelerationCoord", "C D r"),
            },
            P(kind, "e2 C D r"),
        )
        ccf(kind, "e C D r", "e C D s")
    add(
        "LinearAccelerationCoord",
        "compose",
        "e C D r",
        {
            "other": P("LinearAccelerationCoord", "e D E r"),
            "other_angular_velocity": P("AngularVelocityCoord", "D E r"),
            "velocity": P("LinearVelocityCoord", "e C D r"),
        },
        P("LinearAccelerationCoord", "e C E r"),
    )
    add(
        "LinearAccelerationCoord",
        "inverse",
        "e C D r",
        {
            "angular_velocity": P("AngularVelocityCoord", "C D r"),
            "velocity": P("LinearVelocityCoord", "e C D r"),
        },
        P("LinearAccelerationCoord", "e D C r"),
    )
    add(
        "LinearAccelerationCoord",
        "from_specific_force",
        None,
        {
            "specific_force": P("SpecificForceCoord", "e C W r"),
            "gravity": P("GravityCoord", "W r"),
        },
        P("LinearAccelerationCoord", "e C W r"),
        order=("specific_force", "gravity"),  # G.ref_body = F.ref_body; G.coord = F.coord
    )
    add(
        "LinearAccelerationCoord",
        "specific_force",
        "e C W r",
        {"gravity": P("GravityCoord", "W r")},
        P("SpecificForceCoord", "e C W r"),
        order=("gravity", "self"),  # S.ref_body = G.ref_body; S.coord = G.coord
    )
    # Spatial acceleration (e|C, D, [r]): [a'; alpha]
    add(
        "SpatialAccelerationCoord",
        "inverse",
        "e C D r",
        {},
        P("SpatialAccelerationCoord", "e D C r"),
    )
    add(
        "SpatialAccelerationCoord",
        "compose",
        "e C D r",
        {
            "other": P("SpatialAccelerationCoord", "e D E r"),
            "other_twist": P("TwistCoord", "e D E r"),
            "twist": P("TwistCoord", "e C D r"),
        },
        P("SpatialAccelerationCoord", "e C E r"),
        prefer={  # V_de's slots = A's
            ("other_twist", "point"): "other.point",
            ("other_twist", "body"): "other.body",
        },
    )
    add(
        "SpatialAccelerationCoord",
        "change_point",
        "e C D r",
        {"position": P("PositionCoord", "e2 C e C r")},
        P("SpatialAccelerationCoord", "e2 C D r"),
    )
    ccf("SpatialAccelerationCoord", "e C D r", "e C D s")
    add(
        "SpatialAccelerationCoord",
        "from_classical",
        None,
        {
            "linear": P("LinearAccelerationCoord", "e C D r"),
            "angular": P("AngularAccelerationCoord", "C D r"),
            "twist": P("TwistCoord", "e C D r"),
        },
        P("SpatialAccelerationCoord", "e C D r"),
    )
    add(
        "SpatialAccelerationCoord",
        "classical",
        "e C D r",
        {"twist": P("TwistCoord", "e C D r")},
        P("LinearAccelerationCoord", "e C D r"),
    )
    add(
        "SpatialAccelerationCoord",
        "angular",
        "e C D r",
        {},
        P("AngularAccelerationCoord", "C D r"),
    )
    ccf("GravityCoord", "W r", "W s")
    # Arithmetic of like relations
    for kind, s in (
        ("AngularAccelerationCoord", "C D r"),
        ("LinearAccelerationCoord", "e C D r"),
        ("SpatialAccelerationCoord", "e C D r"),
        ("SpecificForceCoord", "e C W r"),
        ("GravityCoord", "W r"),
    ):
        for operator in ("__add__", "__sub__"):
            add(kind, operator, s, {"other": P(kind, s)}, P(kind, s))
        for operator in ("__mul__", "__rmul__", "__truediv__"):
            add(kind, operator, s, {}, P(kind, s), extra=("factor",))


COORDINATE_ROWS: tuple[Row, ...] = tuple(_rows())
_COORD_ONLY = {"change_coordinate_frame", "power", "integrate"}
#: Operators (second edition): at the coordinate level only.
OPERATORS = {"__add__": "+", "__sub__": "-", "__mul__": "*", "__rmul__": "*", "__truediv__": "/"}
_COORD_ONLY |= set(OPERATORS)


def _semantic(pattern: Pattern) -> Pattern:
    return Pattern(pattern.kind.removesuffix("Coord"), pattern.letters[:-1])


#: The semantic level: the same rows without coordinate frames (semantics.md, Position).
SEMANTIC_ROWS: tuple[Row, ...] = tuple(
    Row(
        row.owner.removesuffix("Coord"),
        row.name,
        _semantic(row.subject) if row.subject else None,
        tuple((n, _semantic(p)) for n, p in row.args),
        _semantic(row.result) if row.result else None,
        row.extra,
        row.prefer,
        row.names,
        tuple((f, tuple((n, _semantic(p)) for n, p in a)) for f, a in row.forms),
        row.order,
    )
    for row in COORDINATE_ROWS
    if row.name not in _COORD_ONLY
)

ROWS: tuple[Row, ...] = COORDINATE_ROWS + SEMANTIC_ROWS


def row(owner: str, name: str) -> Row:
    for candidate in ROWS:
        if (candidate.owner, candidate.name) == (owner, name):
            return candidate
    raise KeyError((owner, name))


# ---------------------------------------------------------------- reasoning


@dataclass(frozen=True)
class Expected:
    """A broken constraint as the user must be told: slot words, roles, names."""

    code: str
    given_slot: str
    given_role: str
    expected_slot: str
    expected_role: str
    expected_name: str
    given_name: str

    def message(self, label: str) -> str:
        return (
            f"{label}: the {WORDS[self.given_slot]} of the {self.given_role} must equal the "
            f"{WORDS[self.expected_slot]} of the {self.expected_role} "
            f'(expected "{self.expected_name}", given "{self.given_name}")'
        )


def _roles(r: Row) -> dict[str, str]:
    roles = {"self": "subject"}
    single = len(r.args) == 1 and r.subject is not None
    for name, _ in r.args:
        roles[name] = "argument" if single else f"argument {name!r}"
    return roles


def _kind(slot: str) -> str:
    return "coord" if slot == "coord_frame" else slot.removeprefix("ref_")


def _fixing(
    earlier: list[tuple[str, Pattern]], letter: str, slot: str, prefer: str | None
) -> tuple[str, str] | None:
    """The first earlier operand slot holding ``letter``; of several, the same kind."""
    if prefer is not None and "." in prefer:  # the contract names the operand
        operand, _, named = prefer.partition(".")
        return operand, named
    for name, candidate in earlier:
        slots = [
            s
            for s, lt in zip(SLOTS[candidate.kind], candidate.letters, strict=False)
            if lt == letter
        ]
        if not slots:
            continue
        if prefer in slots:
            return name, prefer
        same = [s for s in slots if s == slot] or [s for s in slots if _kind(s) == _kind(slot)]
        return name, (same or slots)[0]
    return None


Constraint = tuple[tuple[str, str], tuple[str, str]]


def constraints(r: Row) -> list[Constraint]:
    """Every (given, expected) equality the row imposes: a letter repeated from earlier.

    The subject fixes letters first, then the arguments in order (for a class
    method, in reverse order). A pinned
    relation's coordinate frame is its reference orientation frame: one letter,
    one constraint, named after the slot it is compared with.
    """
    earlier: list[tuple[str, Pattern]] = []
    args = list(r.args)
    if r.order:  # the contract's own order (dynamics.md's gravity)
        operands = dict(args)
        if r.subject is not None:
            operands["self"] = r.subject
        args = [(name, operands[name]) for name in r.order]
    elif r.subject is not None:
        earlier.append(("self", r.subject))
    else:
        # a class method: the contract writes "P.body = O.body", "L.body = W.body",
        # the first argument on the given side, so the last one fixes the letters
        args.reverse()
    found = []
    for name, pattern in args:
        for slot, letter in zip(SLOTS[pattern.kind], pattern.letters, strict=False):
            if pattern.kind in PINNED and slot == "coord_frame":
                continue
            ref = _fixing(earlier, letter, slot, r.prefer.get((name, slot)))
            if ref is None:
                continue
            given = slot
            if (
                pattern.kind in PINNED
                and slot == "ref_orientation_frame"
                and (ref[1] == "coord_frame")
            ):
                given = "coord_frame"
            found.append(((name, given), ref))
        earlier.append((name, pattern))
    return found


def form_rows(r: Row) -> list[Row]:
    """One row per alternative form of the arguments (the row itself if it has none)."""
    return [replace(r, args=args) for _, args in r.forms] or [r]


def form_constraints(r: Row) -> tuple[list[Constraint], list[list[Constraint]]]:
    """The constraints every form shares, and each form's own ones (in slot order)."""
    each = [constraints(form) for form in form_rows(r)]
    common = [c for c in each[0] if all(c in other for other in each)]
    return common, [[c for c in own if c not in common] for own in each]


@dataclass(frozen=True)
class FormError:
    """Arguments in none of the forms: one message naming every form (semantics.md)."""

    code: str
    text: str

    def message(self, label: str) -> str:
        return f"{label}: {self.text}"


def form_error(r: Row, names: dict[str, tuple[str, ...]]) -> FormError | None:
    """The error of a call whose arguments fit none of ``r``'s forms, or None."""
    if not r.forms:
        return None
    kinds = {name: p.kind for name, p in r.args}
    if r.subject is not None:
        kinds["self"] = r.subject.kind

    def name(ref: tuple[str, str]) -> str:
        return names[ref[0]][SLOTS[kinds[ref[0]]].index(ref[1])]

    _, own = form_constraints(r)
    broken = [[c for c in form if name(c[0]) != name(c[1])] for form in own]
    if any(not b for b in broken):
        return None
    described = []
    for (form, _), form_own in zip(r.forms, own, strict=True):
        wanted = ", ".join(f'{WORDS[g[1]]} "{name(e)}"' for g, e in form_own)
        described.append(f"a {form} ({wanted})")
    given_refs = []
    for form_own in own:
        given_refs += [g for g, _ in form_own if g not in given_refs]
    operand = given_refs[0][0]
    given = ", ".join(f'{WORDS[g[1]]} "{name(g)}"' for g in given_refs)
    nearest = min(range(len(own)), key=lambda i: len(broken[i]))
    (_, g_slot), (_, e_slot) = broken[nearest][0]
    text = (
        f"the {_roles(r)[operand]} must be {', '.join(described[:-1])} or {described[-1]}; "
        f"given {given}"
    )
    return FormError(code_of(g_slot, e_slot), text)


def name_message(label: str, param: str) -> str:
    """An empty name given for a name parameter (named after the slot it fills)."""
    return f'{label}: the {WORDS[param]} must be a non-empty name, given ""'


def code_of(given_slot: str, expected_slot: str) -> str:
    if "coord_frame" in (given_slot, expected_slot):
        return "geo-coord-frame"
    return CODE[expected_slot]
