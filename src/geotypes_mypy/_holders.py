"""Relations held in a container: what a parameter's annotation holds, and the
elements an argument gives.

A user function's parameter may hold its relations one level down: the elements
of a collection (``list``, ``Sequence``, ``Iterable``, ``tuple[X, ...]``, a set),
the values of a mapping, the positions of a fixed tuple (:class:`Holder`). At a
call, the elements are read from a display (``[a_b, c_b]``, each item's own
type) or from a variable's collection type; an iterable that is no collection (a
generator, an iterator) is not read, here or at run time.
"""

from __future__ import annotations

from dataclasses import dataclass

from mypy.checker import TypeChecker
from mypy.maptype import map_instance_to_supertype
from mypy.nodes import Context, DictExpr, Expression, ListExpr, SetExpr, StarExpr, TupleExpr
from mypy.plugin import FunctionContext, MethodContext
from mypy.types import AnyType, Instance, TupleType, Type, TypeOfAny, get_proper_type

#: The containers whose elements the check reads (display or variable), by kind.
_MAPPING = "typing.Mapping"
_ITERABLE = "typing.Iterable"
#: The collections a variable's elements are read from (an Iterable alone may be a
#: generator: neither the plugin nor the runtime consumes it).
COLLECTIONS = ("typing.Sequence", "typing.AbstractSet", _MAPPING)


def supertype_args(instance: Instance, fullname: str) -> tuple[Type, ...] | None:
    base = next((b for b in instance.type.mro if b.fullname == fullname), None)
    if base is None:
        return None
    return tuple(map_instance_to_supertype(instance, base).args)


def held_types(typ: Instance | TupleType) -> tuple[str, tuple[Type, ...]] | None:
    """What a container annotation holds: ``("value", (V,))`` for a mapping,
    ``("element", (X,))`` for another iterable, ``("tuple", (X, Y))`` for a fixed tuple."""
    if isinstance(typ, TupleType):
        return "tuple", tuple(typ.items)
    values = supertype_args(typ, _MAPPING)
    if values is not None and len(values) == 2:
        return "value", (values[1],)
    elements = supertype_args(typ, _ITERABLE)
    if elements is not None and len(elements) == 1:
        return "element", elements
    return None


Relations = tuple[tuple[str, Instance], ...]


@dataclass(frozen=True)
class Holder:
    """Relations a parameter holds one level down: ``kind`` is ``"element"`` (a
    collection's), ``"value"`` (a mapping's) or ``"tuple"`` (a fixed tuple's, one
    entry of ``items`` per position; else one entry)."""

    kind: str
    items: tuple[Relations, ...]


#: What ``elements`` says of a display with a splat (``[a, *rest]``).
SPLAT = "*"

#: One element a holder's argument gives: the relations allowed there, the element
#: (``"element"``, ``"value"`` or a position), its type and where to report it.
Element = tuple[Relations, str | int, Type, Context]


def elements(
    holder: Holder, actual: Type, expr: Expression, ctx: FunctionContext | MethodContext
) -> list[Element] | str | None:
    """The elements of an argument as the holder reads them: from a display, a tuple
    or a collection's element type; a string (what the argument is, or ``SPLAT``) if
    they cannot be read (a generator, an iterable alone); None if the argument is not
    of this kind."""
    proper = get_proper_type(actual)
    if isinstance(proper, AnyType):
        return None
    if holder.kind == "tuple":
        if isinstance(proper, TupleType) and len(proper.items) == len(holder.items):
            return [
                (r, i, t, expr)
                for i, (r, t) in enumerate(zip(holder.items, proper.items, strict=True))
            ]
        return None
    (relations,) = holder.items
    element: str = holder.kind
    display = _display_items(expr, holder.kind)
    if display is not None:
        found: list[Element] = []
        for item in display:
            typ = _type_of(item, ctx)
            if item is None or typ is None:
                return SPLAT
            found.append((relations, element, typ, item))
        return found
    if isinstance(proper, TupleType) and holder.kind == "element":
        return [(relations, element, t, expr) for t in proper.items]
    if not isinstance(proper, Instance):
        return None
    held = held_types(proper)
    if held is None or (held[0] == "value") != (holder.kind == "value"):
        return None
    if not any(supertype_args(proper, name) is not None for name in COLLECTIONS):
        return f"{proper.type.name}"
    return [(relations, element, held[1][0], expr)]


def _display_items(expr: Expression, kind: str) -> list[Expression | None] | None:
    """The items of a list, tuple or set display (the values of a dict display); None
    for a splat (``*xs``, ``**mapping``)."""
    if kind == "element" and isinstance(expr, (ListExpr, TupleExpr, SetExpr)):
        return [None if isinstance(item, StarExpr) else item for item in expr.items]
    if kind == "value" and isinstance(expr, DictExpr):
        return [None if key is None else value for key, value in expr.items]
    return None


def _type_of(item: Expression | None, ctx: FunctionContext | MethodContext) -> Type | None:
    """The type mypy inferred for an item of a display (None: a splat)."""
    if item is None:
        return None
    if isinstance(ctx.api, TypeChecker):
        found = ctx.api.lookup_type_or_none(item)
        if found is not None:
            return found
    return AnyType(TypeOfAny.special_form)
