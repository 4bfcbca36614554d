"""What a slot's static type says about the name in it.

A slot holds a *known* name set when its type is a string literal or a union of
string literals; anything else (plain ``str``, ``Any``, a type variable) is
*unknown*, left to the runtime.
"""

from __future__ import annotations

from dataclasses import dataclass

from mypy.types import (
    AnyType,
    Instance,
    LiteralType,
    ProperType,
    Type,
    TypeVarType,
    UnionType,
    get_proper_type,
)


@dataclass(frozen=True)
class Names:
    """The names a slot may hold: ``values`` if all literal, else ``None``."""

    values: frozenset[str] | None
    type: Type

    @property
    def known(self) -> bool:
        return self.values is not None

    def shown(self) -> str:
        """The names as messages show them: ``"e"`` or ``"e" | "f"``; else the type."""
        if self.values is None:
            return _short(self.type)
        return " | ".join(f'"{value}"' for value in sorted(self.values))


def _short(typ: Type) -> str:
    """A non-literal slot type by its short name (``str``, ``Any``, ``T``), as in code."""
    proper = get_proper_type(typ)
    if isinstance(proper, Instance):
        return proper.type.name
    if isinstance(proper, AnyType):
        return "Any"
    if isinstance(proper, TypeVarType):
        return proper.name
    return str(proper)


def literal_of(typ: Type) -> ProperType:
    """The literal behind ``typ`` where mypy keeps one (``Literal['e']?``, Final), else typ."""
    proper = get_proper_type(typ)
    if isinstance(proper, Instance) and proper.last_known_value is not None:
        return proper.last_known_value
    return proper


def names_of(typ: Type) -> Names:
    """The literal names a slot type allows, or unknown."""
    proper = literal_of(typ)
    if isinstance(proper, LiteralType) and isinstance(proper.value, str):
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


def same_type_variable(a: Names, b: Names) -> bool:
    """Both slots hold the same type variable: equal whatever it is bound to."""
    ta, tb = get_proper_type(a.type), get_proper_type(b.type)
    return isinstance(ta, TypeVarType) and isinstance(tb, TypeVarType) and ta.id == tb.id
