"""Frames (third edition): ``Frame(...)`` typed from its literal names, and relations built
from frames (``PoseCoord.of(tcp, base, T)``, ``graph.pose(tcp, base)``) typed exactly as
the long form.

``Frame("tcp", "Tool")`` is ``Frame[Literal["tcp"], Literal["Tool"]]`` (``Frame[N, N]``
without a body); a name that is not a non-empty string is ``geo-name``, in the runtime's
words. A relation from frames takes each slot from the name or the body of one Frame
argument, as ``rules.FRAME_MAPPINGS`` says; an argument that is not a Frame is
``geo-kind``, a ``coord=`` missing where required or given where the coordinate frame is
pinned (or absent) is ``geo-coord-frame``, all in the runtime's words. Every later
operation on the result is then checked as for the long form.
"""

from __future__ import annotations

from collections.abc import Sequence

from mypy.errorcodes import CALL_ARG
from mypy.maptype import map_instance_to_supertype
from mypy.nodes import ARG_NAMED, ARG_NAMED_OPT, ARG_POS, ARG_STAR, ARG_STAR2, Context
from mypy.plugin import (
    AttributeContext,
    CheckerPluginInterface,
    FunctionContext,
    FunctionSigContext,
    MethodContext,
    MethodSigContext,
)
from mypy.types import (
    AnyType,
    CallableType,
    Instance,
    NoneType,
    Overloaded,
    Type,
    TypeOfAny,
    UnionType,
    get_proper_type,
)

from geotypes.rules import (
    FRAME_MAPPINGS,
    RELATIONS,
    FrameMapping,
    format_frame_coord_error,
    format_frame_count_error,
    format_frame_kind_error,
    format_frame_name_error,
    format_graph_count_error,
)
from geotypes_mypy._arguments import by_parameter, has_splat, too_many
from geotypes_mypy._codes import ERROR_CODES, KIND, NAME
from geotypes_mypy._construct import _runtime_type_name, _slot_type
from geotypes_mypy._names import names_of, unknown_name
from geotypes_mypy._operations import PACKAGE

__all__ = [
    "FRAME",
    "built_of",
    "frame_constructed",
    "frame_query",
    "is_frame_query",
    "loosen_frame",
    "loosen_frame_queries",
    "loosen_of",
]

#: The fully qualified name of the Frame class (as the stubs define it).
FRAME = f"{PACKAGE}.Frame"

_COORD_FRAME = ERROR_CODES["geo-coord-frame"]

Fields = tuple[Type, Type]  # a Frame argument's (name, body) slot types


def _error() -> AnyType:
    return AnyType(TypeOfAny.from_error)


# ------------------------------------------------------------------ Frame(...)


def loosen_frame(ctx: FunctionSigContext) -> CallableType:
    """``Frame(name, body)``: the names accept anything, so that a name that is not a
    name is reported by the function hook in the runtime's words."""
    signature = ctx.default_signature
    anything = ctx.api.named_generic_type("builtins.object", [])
    arg_types = [
        anything if name in ("name", "body") else typ
        for name, typ in zip(signature.arg_names, signature.arg_types, strict=False)
    ]
    return signature.copy_modified(arg_types=arg_types)


def _frame_name(field: str, typ: Type, expr: Context, api: CheckerPluginInterface) -> Type:
    slot_type = _slot_type(typ)
    if slot_type is None:
        api.fail(format_frame_name_error(field, _runtime_type_name(typ)), expr, code=NAME)
        return _error()
    names = names_of(slot_type)
    if names.values is not None and "" in names.values:
        api.fail(format_frame_name_error(field, '""'), expr, code=NAME)
    return slot_type


def frame_constructed(ctx: FunctionContext) -> Type:
    """The Frame constructor hook: ``Frame[N, B]`` from the literal names given."""
    given = by_parameter(ctx)
    if "name" not in given:
        return ctx.default_return_type
    name = _frame_name("name", *given["name"], ctx.api)
    body = name
    if "body" in given and not isinstance(get_proper_type(given["body"][0]), NoneType):
        body = _frame_name("body", *given["body"], ctx.api)
    return ctx.api.named_generic_type(FRAME, [name, body])


# ------------------------------------------------------------------ slots from frames


def _fields(typ: Type, api: CheckerPluginInterface) -> Fields | None:
    """The (name, body) slot types of a Frame argument; None if it is not a Frame."""
    proper = get_proper_type(typ)
    if isinstance(proper, AnyType):
        return proper, proper
    if isinstance(proper, UnionType):
        items = [_fields(item, api) for item in proper.items]
        if any(item is None for item in items):
            return None
        pairs = [item for item in items if item is not None]
        return (
            UnionType.make_union([pair[0] for pair in pairs]),
            UnionType.make_union([pair[1] for pair in pairs]),
        )
    if not isinstance(proper, Instance):
        return None
    if proper.type.fullname == FRAME:  # the common case: no mro walk, no mapping
        args = proper.args
    else:
        frame = next((base for base in proper.type.mro if base.fullname == FRAME), None)
        if frame is None:
            return None
        args = map_instance_to_supertype(proper, frame).args
    if len(args) != 2:
        return _error(), _error()
    name, body = (_slot_type(arg) or AnyType(TypeOfAny.special_form) for arg in args)
    return name, body


def frame_slots(
    mapping: FrameMapping,
    operation: str,
    frames: Sequence[tuple[Type, Context] | None],
    coord: tuple[Type, Context] | None,
    ctx: MethodContext,
) -> list[Type]:
    """Each slot's type from the Frame arguments, reporting what the runtime refuses.

    ``frames`` are the positional Frame arguments in ``mapping.frames`` order (None:
    missing, mypy reports it); ``coord`` the ``coord=`` argument, if given.
    """
    fields: dict[str, Fields] = {}
    for param, actual in zip(mapping.frames, frames, strict=True):
        fields[param] = _checked_fields(operation, param, actual, ctx)
    if coord is None:
        if mapping.coord == "required":
            ctx.api.fail(
                format_frame_coord_error(operation, mapping), ctx.context, code=_COORD_FRAME
            )
            fields["coord"] = (_error(), _error())
        elif mapping.coord == "default":
            fields["coord"] = fields["ref"]
    elif mapping.coord in ("default", "required"):
        fields["coord"] = _checked_fields(operation, "coord", coord, ctx)
    else:
        ctx.api.fail(format_frame_coord_error(operation, mapping), coord[1], code=_COORD_FRAME)
    return [fields[operand][0 if field == "name" else 1] for operand, field in mapping.sources]


def _checked_fields(
    operation: str, param: str, actual: tuple[Type, Context] | None, ctx: MethodContext
) -> Fields:
    if actual is None:
        return _error(), _error()
    typ, expr = actual
    found = _fields(typ, ctx.api)
    if found is None:
        got = _runtime_type_name(typ)
        ctx.api.fail(format_frame_kind_error(operation, param, got), expr, code=KIND)
        return _error(), _error()
    return found


# ------------------------------------------------------------------ <Relation>.of


def _loose_of(callee: CallableType, anything: Instance, mapping: FrameMapping) -> CallableType:
    """One signature of ``of``: its Frame parameters (and ``coord=``, always there,
    optional) accept anything, so that the method hook reports in the runtime's words."""
    frames = {*mapping.frames, "coord"}
    arg_types = [
        anything if n in frames else t
        for n, t in zip(callee.arg_names, callee.arg_types, strict=True)
    ]
    arg_kinds = [
        ARG_NAMED_OPT if n == "coord" else k
        for n, k in zip(callee.arg_names, callee.arg_kinds, strict=True)
    ]
    arg_names = list(callee.arg_names)
    if "coord" not in arg_names:
        arg_types.append(anything)
        arg_kinds.append(ARG_NAMED_OPT)
        arg_names.append("coord")
    return callee.copy_modified(arg_types=arg_types, arg_kinds=arg_kinds, arg_names=arg_names)


def loosen_of(relation: str, ctx: AttributeContext) -> Type:
    """``PoseCoord.of`` read to be called: one loose signature (mypy gives a class method
    called on its class no signature hook); read without a call, it stays as it is."""
    checker = getattr(ctx.api, "expr_checker", None)
    callee = get_proper_type(ctx.default_attr_type)
    if not getattr(checker, "is_callee", False):
        return ctx.default_attr_type
    if isinstance(callee, Overloaded):
        with_coord = [item for item in callee.items if "coord" in item.arg_names]
        callee = with_coord[0] if with_coord else callee.items[0]
    if not isinstance(callee, CallableType):
        return ctx.default_attr_type
    anything = ctx.api.named_generic_type("builtins.object", [])
    return _loose_of(callee, anything, FRAME_MAPPINGS[relation])


def built_of(relation: str, ctx: MethodContext) -> Type:
    """``<relation>.of(...)``: the relation typed exactly as its long form."""
    mapping = FRAME_MAPPINGS[relation]
    if has_splat([kind for kinds in ctx.arg_kinds for kind in kinds]) or too_many(ctx):
        # frames from a splat, or arguments mypy cannot place (it reports them): unknown
        unknown: list[Type] = [unknown_name() for _ in RELATIONS[relation].slots]
        return ctx.api.named_generic_type(f"{PACKAGE}.{relation}", unknown)
    given = by_parameter(ctx)
    frames = [given.get(param) for param in mapping.frames]
    args = frame_slots(mapping, f"{relation}.of", frames, given.get("coord"), ctx)
    default = get_proper_type(ctx.default_return_type)
    if isinstance(default, Instance) and default.type.fullname != f"{PACKAGE}.{relation}":
        return ctx.default_return_type  # a user's subclass: its own type parameters
    return ctx.api.named_generic_type(f"{PACKAGE}.{relation}", args)


# ------------------------------------------------------------------ graph queries


def _is_frame_item(item: CallableType) -> bool:
    return bool(item.arg_types) and any(
        isinstance(p := get_proper_type(t), Instance) and p.type.fullname == FRAME
        for t in item.arg_types[:1]
    )


def loosen_frame_queries(relation: str, ctx: MethodSigContext) -> CallableType:
    """A query's overload item by frames: the Frame parameters accept anything and
    ``coord=`` is optional, so that the method hook reports in the runtime's words."""
    signature = ctx.default_signature
    if not _is_frame_item(signature):
        return signature
    anything = ctx.api.named_generic_type("builtins.object", [])
    mapping = FRAME_MAPPINGS[relation]
    positional = [i for i, kind in enumerate(signature.arg_kinds) if kind == ARG_POS]
    named = [mapping.frames[min(n, len(mapping.frames) - 1)] for n in range(len(positional))]
    renamed = list(signature.arg_names)
    for index, name in zip(positional, named, strict=True):
        renamed[index] = name
    loose = signature.copy_modified(arg_names=renamed)
    return _loose_of(loose, anything, mapping)


def is_frame_query(ctx: MethodContext) -> bool:
    """The call matched a query's item by frames (the only items with ``coord=``)."""
    return "coord" in ctx.callee_arg_names


def frame_query(method: str, relation: str, ctx: MethodContext) -> Type:
    """``graph.<query>(frame, ref, coord=...)``: the result typed as the long query."""
    mapping = FRAME_MAPPINGS[relation]
    operation = f"RelationGraph.{method}"
    positional: list[tuple[Type, Context]] = []
    coord: tuple[Type, Context] | None = None
    for name, kinds, types, exprs in zip(
        ctx.callee_arg_names, ctx.arg_kinds, ctx.arg_types, ctx.args, strict=False
    ):
        for kind, typ, expr in zip(kinds, types, exprs, strict=False):
            if kind in (ARG_STAR, ARG_STAR2):
                return ctx.default_return_type  # names from a splat: left to the runtime
            if name == "coord" and kind == ARG_NAMED:
                coord = (typ, expr)
            elif kind in (ARG_NAMED, ARG_NAMED_OPT):
                continue  # a temporal query's at=, source_at=, estimate=: not a name
            else:
                positional.append((typ, expr))
    if coord is None and not any(_fields_is_frame(t, ctx.api) for t, _ in positional):
        # names, too few for the long query: as the runtime says it
        slots = _query_slots(relation)
        ctx.api.fail(
            format_graph_count_error(operation, slots, len(positional)), ctx.context, code=CALL_ARG
        )
        return ctx.default_return_type
    if len(positional) != len(mapping.frames):
        ctx.api.fail(
            format_frame_count_error(operation, mapping, len(positional)),
            ctx.context,
            code=CALL_ARG,
        )
        return AnyType(TypeOfAny.from_error)
    args = frame_slots(mapping, operation, positional, coord, ctx)
    return ctx.api.named_generic_type(f"{PACKAGE}.{relation}", args)


def _fields_is_frame(typ: Type, api: CheckerPluginInterface) -> bool:
    proper = get_proper_type(typ)
    return not isinstance(proper, AnyType) and _fields(typ, api) is not None


def _query_slots(relation: str) -> tuple[str, ...]:
    """The names a long query takes: the slots, minus a pinned coordinate frame."""
    row = RELATIONS[relation]
    pinned = row.pinned[0] if row.pinned else None
    return tuple(slot for slot in row.slots if slot != pinned)
