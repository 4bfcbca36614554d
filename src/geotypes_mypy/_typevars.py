"""Type variables as names: inside a generic function, a type variable is a name.

The code of a generic function must hold for every name its type variables may
stand for, so a slot typed ``C`` equals only a slot typed ``C``: a different type
variable ``P`` is a different name, and so is a literal (``C`` may be any name).
Plain ``str`` and ``Any`` stay unknown and never cause an error. A role (a
``NewType`` over ``str``) is a name too: a type variable is not it.
"""

from __future__ import annotations

from mypy.types import TypeVarType, get_proper_type

from geotypes_mypy._names import Names, Verdict, same_type_variable, verdict


def variable_of(names: Names) -> TypeVarType | None:
    """The type variable a slot holds, if it holds one."""
    proper = get_proper_type(names.type)
    return proper if isinstance(proper, TypeVarType) else None


def is_name(names: Names) -> bool:
    """The slot's name is known to the checker: literal names, roles or a type variable."""
    return names.atoms() is not None or variable_of(names) is not None


def compared(given: Names, expected: Names) -> Verdict:
    """What the checker knows of the equality ``given = expected``, type variables
    included (two different ones differ, and one differs from any literal or role)."""
    if same_type_variable(given, expected):
        return Verdict.EQUAL
    if variable_of(given) is not None or variable_of(expected) is not None:
        return Verdict.DIFFER if is_name(given) and is_name(expected) else Verdict.UNKNOWN
    return verdict(given, expected)


def names_differ(given: Names, expected: Names) -> bool:
    """The equality ``given = expected`` fails for some names the slots may hold."""
    return compared(given, expected) is Verdict.DIFFER


def unknown(given: Names, expected: Names) -> bool:
    """The equality is left to run time: a name is not known, or a role meets a literal."""
    return compared(given, expected) is Verdict.UNKNOWN


def name_key(names: Names) -> str | None:
    """A single name as the hints compare them: the literal, or the type variable
    under a key no literal spells; None if unknown or several names."""
    variable = variable_of(names)
    if variable is not None:
        return f"\0{variable.id.namespace}:{variable.id.raw_id}"
    if names.roles and not names.literals and len(names.roles) == 1:
        return f"\0role:{next(iter(names.roles)).fullname}"
    if names.values is None or len(names.values) != 1:
        return None
    return next(iter(names.values))
