"""What a slot's static type says about the name in it.

A slot holds a *known* name set when its type is a string literal or a union of
string literals; anything else (plain ``str``, ``Any``, a type variable) is
*unknown*, left to the runtime. An unknown name is typed ``Any`` in its slot
(:func:`unknown_name`), so that it is compatible both ways with every
annotation: it never causes an error, and ``geo-unchecked`` says where a
constraint on it is left to run time. A member of a ``str`` enum (``StrEnum``,
or a ``str`` mixin) is the name of its value, as at run time.

A name typed by a ``typing.NewType`` over ``str`` is a *role*
(``BaseFrame = NewType("BaseFrame", str)``, third edition): a name known only at
run time, checked statically by what it stands for. Two names are equal when
they are the same literal or the same role, different when they are different
literals or different roles (:func:`verdict`); a role against a literal is
unknown. A ``NewType`` of a role is a role of its own, unknown against the roles
it derives from (it may be one of them) and different from every other role.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from mypy.nodes import TypeInfo
from mypy.types import (
    AnyType,
    Instance,
    LiteralType,
    ProperType,
    Type,
    TypeOfAny,
    TypeVarType,
    UnionType,
    get_proper_type,
)

from geotypes.rules import quote, show_role

#: How an unknown name that was a plain ``str`` is typed: the plugin makes these
#: ``Any`` (a special form, so that ``--disallow-any-expr`` does not count them).
_FROM_STR = TypeOfAny.special_form


def unknown_name() -> AnyType:
    """The type of a name the checker cannot know (a plain ``str``): ``Any``."""
    return AnyType(_FROM_STR)


@dataclass(frozen=True, order=True)
class Role:
    """A name typed by a ``NewType`` over ``str``: ``name`` as messages show it, the
    fully qualified ``fullname`` that identifies it, and the roles it derives from."""

    name: str
    fullname: str
    lineage: frozenset[str]  # its own fullname and those of the roles it derives from

    def related(self, other: Role) -> bool:
        """One derives from the other (or they are one role): they may be equal."""
        return self.fullname in other.lineage or other.fullname in self.lineage


def role_of(info: TypeInfo) -> Role | None:
    """The role a class is: a ``NewType`` whose base is ``str`` (or another role)."""
    if not info.is_newtype:
        return None
    lineage = [base.fullname for base in info.mro if base.is_newtype]
    if not any(base.fullname == "builtins.str" for base in info.mro):
        return None
    return Role(info.name, info.fullname, frozenset(lineage))


@dataclass(frozen=True)
class Names:
    """The names a slot may hold: ``values`` if all literal, else ``None``; ``roles``
    (with ``literals``, the literal members beside them) if every member is a literal
    or a role and one at least is a role."""

    values: frozenset[str] | None
    type: Type
    words: str | None = None  # how messages show an unknown name, if not by its type
    roles: frozenset[Role] = frozenset()
    literals: frozenset[str] = frozenset()

    @property
    def known(self) -> bool:
        return self.values is not None

    def atoms(self) -> tuple[frozenset[str], frozenset[Role]] | None:
        """The literal names and the roles the slot may hold, None if unknown."""
        if self.values is not None:
            return self.values, frozenset()
        if self.roles:
            return self.literals, self.roles
        return None

    def shown(self) -> str:
        """The names as messages show them: ``"e"``, ``"e" | "f"``, ``BaseFrame``;
        else the type."""
        atoms = self.atoms()
        if atoms is None:
            return self.words if self.words is not None else _short(self.type)
        literals, roles = atoms
        return " | ".join(
            [show_role(role.name) for role in sorted(roles)]
            + [quote(value) for value in sorted(literals)]
        )


class Verdict(Enum):
    """What the checker knows of an equality of two names."""

    EQUAL = "equal"
    DIFFER = "differ"
    UNKNOWN = "unknown"


def verdict(given: Names, expected: Names) -> Verdict:
    """Different if some pair of members (one from each side: a union must hold one
    name) are two different literals or two unrelated roles; equal if each side is one
    and the same literal or role; otherwise unknown (a role against a literal, plain
    ``str``, ``Any``). Type variables are compared by ``_typevars.names_differ``."""
    left, right = given.atoms(), expected.atoms()
    if left is None or right is None:
        return Verdict.UNKNOWN
    (left_literals, left_roles), (right_literals, right_roles) = left, right
    if any(a != b for a in left_literals for b in right_literals):
        return Verdict.DIFFER
    if any(not a.related(b) for a in left_roles for b in right_roles):
        return Verdict.DIFFER
    if left == right and len(left_literals) + len(left_roles) == 1:
        return Verdict.EQUAL
    return Verdict.UNKNOWN


def _short(typ: Type) -> str:
    """A non-literal slot type as the user wrote it (``str``, ``Any``, ``T``)."""
    proper = get_proper_type(typ)
    if isinstance(proper, Instance):
        return proper.type.name
    if isinstance(proper, AnyType):
        origin = proper.source_any if proper.source_any is not None else proper
        if origin.type_of_any == _FROM_STR:
            return "str"
        if origin.type_of_any == TypeOfAny.from_omitted_generics:
            return "Any (a relation without type arguments, e.g. from isinstance or match)"
        return "Any"
    if isinstance(proper, TypeVarType):
        return proper.name
    return str(proper)


def is_str_literal(typ: ProperType) -> bool:
    """A string literal: mypy also keeps ``b"e"`` as a literal whose value is the text
    ``"e"``, with ``bytes`` as its fallback; that is not a name (the runtime refuses it)."""
    return (
        isinstance(typ, LiteralType)
        and isinstance(typ.value, str)
        and typ.fallback.type.fullname != "builtins.bytes"
    )


def is_str_enum(info: TypeInfo) -> bool:
    """An enum whose members are strings (``StrEnum`` or a ``str`` mixin)."""
    return any(base.fullname == "builtins.str" for base in info.mro)


def enum_value(literal: LiteralType) -> str | None:
    """The string value of a ``str`` enum member's literal type, if mypy knows it."""
    info = literal.fallback.type
    if not isinstance(literal.value, str) or not is_str_enum(info):
        return None
    node = info.get(literal.value)
    value_type = get_proper_type(node.type) if node is not None and node.type else None
    if isinstance(value_type, Instance) and value_type.last_known_value is not None:
        value_type = value_type.last_known_value
    if (
        isinstance(value_type, LiteralType)
        and isinstance(value_type.value, str)
        and not value_type.is_enum_literal()
    ):
        return value_type.value
    auto = isinstance(value_type, Instance) and value_type.type.fullname == "enum.auto"
    if auto and _auto_is_lower_name(info):
        return literal.value.lower()  # StrEnum's auto(): the member's name, lower case
    return None


def _auto_is_lower_name(info: TypeInfo) -> bool:
    """``auto()`` gives the member's name in lower case: a ``StrEnum`` whose classes
    above it define no ``_generate_next_value_`` of their own (one that does, say
    ``name.upper()``, gives values the checker cannot know)."""
    for base in info.mro:
        if base.fullname == "enum.StrEnum":
            return True
        if "_generate_next_value_" in base.names:
            return False
    return False


def literal_of(typ: Type) -> ProperType:
    """The literal behind ``typ`` where mypy keeps one (``Literal['e']?``, Final, a str
    enum member), else typ."""
    proper = get_proper_type(typ)
    if isinstance(proper, Instance) and proper.last_known_value is not None:
        proper = proper.last_known_value
    if isinstance(proper, LiteralType) and proper.is_enum_literal():
        value = enum_value(proper)
        if value is not None:
            str_type = next(
                (Instance(b, []) for b in proper.fallback.type.mro if b.fullname == "builtins.str"),
                None,
            )
            if str_type is not None:
                return LiteralType(value, str_type, proper.line, proper.column)
    return proper


def kept_literals(typ: Type) -> Type:
    """``typ`` with the literal behind each member (``Literal['e']? | Literal['f']?``,
    as iterating a tuple of ``Final`` names gives, becomes ``Literal['e', 'f']``): mypy
    widens an inferred literal to ``str`` where a result is stored, a literal type stays."""
    proper = get_proper_type(typ)
    if isinstance(proper, UnionType) and names_of(proper).atoms() is not None:
        return UnionType.make_union([literal_of(item) for item in proper.items])
    return literal_of(typ)


def names_of(typ: Type) -> Names:
    """The literal names (or roles) a slot type allows, or unknown."""
    proper = literal_of(typ)
    if isinstance(proper, LiteralType) and isinstance(proper.value, str) and is_str_literal(proper):
        if proper.is_enum_literal():  # a member of an enum that is not a str
            return Names(None, proper)
        return Names(frozenset((proper.value,)), proper)
    if isinstance(proper, Instance):
        role = role_of(proper.type)
        if role is not None:
            return Names(None, proper, roles=frozenset((role,)))
        return Names(None, proper)
    if isinstance(proper, UnionType):
        values: set[str] = set()
        roles: set[Role] = set()
        for item in proper.items:
            atoms = names_of(item).atoms()
            if atoms is None:
                return Names(None, proper)
            values |= atoms[0]
            roles |= atoms[1]
        if roles:
            return Names(None, proper, roles=frozenset(roles), literals=frozenset(values))
        return Names(frozenset(values), proper)
    return Names(None, proper)


def known_to_differ(given: Names, expected: Names) -> bool:
    """The equality fails for some member: two literals or two roles that differ (a
    union must hold one name)."""
    return verdict(given, expected) is Verdict.DIFFER


def has_roles(names: Names) -> bool:
    """The slot's names are literals and roles, at least one a role."""
    return bool(names.roles)


def unknown_side(given: Names, expected: Names) -> Names:
    """The side of an unknown equality messages name: one whose names are unknown
    (``str``, ``Any``), else the role (a role against a literal)."""
    if given.atoms() is None:
        return given
    if expected.atoms() is None:
        return expected
    return given if given.roles else expected


def no_known_names(relation: str, names: Names) -> Names:
    """A slot of a relation none of whose names is known (all ``Any``): from
    ``isinstance``, a ``match`` pattern, a bare annotation, or only plain ``str`` names."""
    if from_error(names):
        return names
    words = f"Any (no name of this {relation} is known statically, e.g. after isinstance or match)"
    return Names(None, names.type, words)


def from_error(names: Names) -> bool:
    """The slot is Any because of an error already reported: no cascade of diagnostics."""
    proper = get_proper_type(names.type)
    return isinstance(proper, AnyType) and proper.type_of_any == TypeOfAny.from_error


def same_type_variable(a: Names, b: Names) -> bool:
    """Both slots hold the same type variable: equal whatever it is bound to."""
    ta, tb = get_proper_type(a.type), get_proper_type(b.type)
    return isinstance(ta, TypeVarType) and isinstance(tb, TypeVarType) and ta.id == tb.id
