"""What a slot's static type says about the name in it.

A slot holds a *known* name set when its type is a string literal or a union of
string literals; anything else (plain ``str``, ``Any``, a type variable) is
*unknown*, left to the runtime. An unknown name is typed ``Any`` in its slot
(:func:`unknown_name`), so that it is compatible both ways with every
annotation: it never causes an error, and ``geo-unchecked`` says where a
constraint on it is left to run time. A member of a ``str`` enum (``StrEnum``,
or a ``str`` mixin) is the name of its value, as at run time.
"""

from __future__ import annotations

from dataclasses import dataclass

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

#: How an unknown name that was a plain ``str`` is typed: the plugin makes these
#: ``Any`` (a special form, so that ``--disallow-any-expr`` does not count them).
_FROM_STR = TypeOfAny.special_form


def unknown_name() -> AnyType:
    """The type of a name the checker cannot know (a plain ``str``): ``Any``."""
    return AnyType(_FROM_STR)


@dataclass(frozen=True)
class Names:
    """The names a slot may hold: ``values`` if all literal, else ``None``."""

    values: frozenset[str] | None
    type: Type
    words: str | None = None  # how messages show an unknown name, if not by its type

    @property
    def known(self) -> bool:
        return self.values is not None

    def shown(self) -> str:
        """The names as messages show them: ``"e"`` or ``"e" | "f"``; else the type."""
        if self.values is None:
            return self.words if self.words is not None else _short(self.type)
        return " | ".join(f'"{value}"' for value in sorted(self.values))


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


def names_of(typ: Type) -> Names:
    """The literal names a slot type allows, or unknown."""
    proper = literal_of(typ)
    if isinstance(proper, LiteralType) and isinstance(proper.value, str) and is_str_literal(proper):
        if proper.is_enum_literal():  # a member of an enum that is not a str
            return Names(None, proper)
        return Names(frozenset((proper.value,)), proper)
    if isinstance(proper, UnionType):
        values: set[str] = set()
        for item in proper.items:
            item_names = names_of(item)
            if item_names.values is None:
                return Names(None, proper)
            values |= item_names.values
        return Names(frozenset(values), proper)
    return Names(None, proper)


def known_to_differ(given: Names, expected: Names) -> bool:
    """Both are literal and the equality fails for some member (a union must hold one name)."""
    if given.values is None or expected.values is None:
        return False
    return len(given.values) != 1 or given.values != expected.values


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
