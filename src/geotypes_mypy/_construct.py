"""Construction: the names given to a constructor become its literal type parameters.

``PositionCoord("e", "C", "f", "D", "r", p)`` is typed
``PositionCoord[Literal["e"], Literal["C"], Literal["f"], Literal["D"], Literal["r"]]``
without annotations. String literals and ``Final`` constants give literals;
plain ``str`` and ``Any`` stay as they are. The pinned coordinate frame of
orientations and poses, and empty names, are checked here too.
"""

from __future__ import annotations

from mypy.nodes import Context, Expression
from mypy.plugin import FunctionContext, MethodContext
from mypy.types import (
    AnyType,
    Instance,
    LiteralType,
    Type,
    TypeOfAny,
    UnionType,
    get_proper_type,
)

from geotypes.rules import Relation, format_name_error, format_violation
from geotypes_mypy._codes import ERROR_CODES, NAME
from geotypes_mypy._names import known_to_differ, literal_of, names_of
from geotypes_mypy._operations import PACKAGE


def _slot_type(typ: Type) -> Type | None:
    """The literal type a name argument carries, or None to keep the default."""
    proper = literal_of(typ)
    if isinstance(proper, LiteralType) and isinstance(proper.value, str):
        return proper
    if isinstance(proper, UnionType) and names_of(proper).known:
        return UnionType.make_union([literal_of(item) for item in proper.items])
    return None


def constructed(relation: Relation, ctx: FunctionContext | MethodContext) -> Type:
    """The constructor hook: literal type parameters, pinned frame and name checks."""
    default = get_proper_type(ctx.default_return_type)
    if isinstance(default, Instance) and len(default.args) == len(relation.slots):
        args = list(default.args)
    else:  # an Any argument made the overloads ambiguous: rebuild from the names
        args = [AnyType(TypeOfAny.special_form) for _ in relation.slots]
    given: dict[str, tuple[Type, Expression]] = {}
    for index, name in enumerate(ctx.callee_arg_names):
        if name in relation.slots and index < len(ctx.arg_types) and ctx.arg_types[index]:
            given[name] = (ctx.arg_types[index][0], ctx.args[index][0])
    for position, slot in enumerate(relation.slots):
        if slot not in given:
            continue
        typ, expr = given[slot]
        literal = _slot_type(typ)
        if literal is None:
            # plain str, Any, a type variable: kept as given, whichever overload matched
            args[position] = literal_of(typ)
            continue
        args[position] = literal
        names = names_of(literal)
        if names.values is not None and "" in names.values:
            ctx.api.fail(format_name_error(relation.name, slot, '""'), expr, code=NAME)
    constraint = relation.pinned_constraint
    if constraint is not None:
        slots = relation.slots
        given_names = names_of(args[slots.index(constraint.given[1])])
        expected_names = names_of(args[slots.index(constraint.expected[1])])
        if known_to_differ(given_names, expected_names):
            context: Context = ctx.context
            if constraint.given[1] in given:
                context = given[constraint.given[1]][1]
            ctx.api.fail(
                format_violation(
                    None, relation.name, constraint, expected_names.shown(), given_names.shown()
                ),
                context,
                code=ERROR_CODES[constraint.family],
            )
    if isinstance(default, Instance):
        return default.copy_modified(args=args)
    return ctx.api.named_generic_type(f"{PACKAGE}.{relation.name}", args)
