"""``functools.partial(PositionCoord, "a", "A")``: the relations it builds are unknown.

mypy's own functools plugin types the partial object, but through the
constructor's overloads the relations it builds have ``Any`` names: nothing
about them is checked statically. The plugin keeps mypy's typing (it calls
mypy's own hook) and reports the place under ``geo-unchecked``, so that a
project that wants every relation checked sees it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Final

from mypy.plugin import FunctionContext
from mypy.types import FunctionLike, Type, get_proper_type

from geotypes.rules import RELATIONS
from geotypes_mypy._codes import UNCHECKED, distinct_unchecked

PARTIAL: Final = "functools.partial"

#: The geo-unchecked message at a partial application of a relation class.
PARTIAL_UNCHECKED: Final = (
    "functools.partial({relation}, ...): the names of the relations it builds are not "
    "checked statically (the runtime checks them); call {relation}(...) directly, or "
    "write a function whose parameters are the names"
)


def _relation_class(typ: Type) -> str | None:
    """The geotypes relation a type object is, or derives from."""
    proper = get_proper_type(typ)
    if not isinstance(proper, FunctionLike) or not proper.is_type_obj():
        return None
    for base in proper.type_object().mro:
        module, _, name = base.fullname.rpartition(".")
        if module == "geotypes" and name in RELATIONS:
            return name
    return None


def partial_hook() -> Callable[[FunctionContext], Type] | None:
    """mypy's own ``functools.partial`` hook, plus the report; None if mypy has none."""
    try:
        from mypy.plugins.functools import partial_new_callback
    except ImportError:  # pragma: no cover - every supported mypy has it
        return None

    def hook(ctx: FunctionContext) -> Type:
        result = partial_new_callback(ctx)
        if ctx.arg_types and ctx.arg_types[0]:
            relation = _relation_class(ctx.arg_types[0][0])
            if relation is not None:
                message = PARTIAL_UNCHECKED.format(relation=relation)
                message = distinct_unchecked(ctx.api, message, ctx.context, ctx.context)
                ctx.api.fail(message, ctx.context, code=UNCHECKED)
        return result

    return hook
