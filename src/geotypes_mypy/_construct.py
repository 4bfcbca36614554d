"""Construction: the names given to a constructor become its literal type parameters.

``PositionCoord("e", "C", "f", "D", "r", p)`` is typed
``PositionCoord[Literal["e"], Literal["C"], Literal["f"], Literal["D"], Literal["r"]]``
without annotations. String literals, ``Final`` constants and members of ``str``
enums give literals; a plain ``str`` gives ``Any`` in its slot (an unknown name,
compatible with every annotation); ``Any``, type variables and roles (a ``NewType``
over ``str``: ``BaseFrame(param)``) stay as they are.
Splatted names (``PoseCoord(*pose.names, numbers)``) are spread over the slots.

Checked here: the pinned coordinate frame of orientations and poses, empty names
and arguments that are not names (``geo-name``), the names a subclass fixes
(``class AB(PositionCoord[Lit["a"], ...])`` built with another point), and the
arity: a missing or extra argument is named in one line (the signature hook
steps mypy's overload list aside).
"""

from __future__ import annotations

from collections.abc import Sequence

from mypy.argmap import map_actuals_to_formals
from mypy.errorcodes import CALL_ARG
from mypy.maptype import map_instance_to_supertype
from mypy.nodes import (
    ARG_NAMED,
    ARG_POS,
    ARG_STAR,
    ARG_STAR2,
    ArgKind,
    CallExpr,
    Context,
    Expression,
)
from mypy.plugin import (
    AttributeContext,
    CheckerPluginInterface,
    FunctionContext,
    FunctionSigContext,
    MethodContext,
)
from mypy.types import (
    AnyType,
    CallableType,
    Instance,
    LiteralType,
    NoneType,
    Overloaded,
    TupleType,
    Type,
    TypeOfAny,
    TypeVarType,
    UnionType,
    get_proper_type,
)
from mypy.typevars import fill_typevars

from geotypes.rules import (
    SLOT_LABELS,
    Constraint,
    Relation,
    format_name_error,
    format_unchecked,
    format_violation,
)
from geotypes_mypy._arguments import by_parameter, has_splat
from geotypes_mypy._codes import ERROR_CODES, NAME, UNCHECKED, distinct_unchecked
from geotypes_mypy._names import (
    from_error,
    is_str_enum,
    is_str_literal,
    known_to_differ,
    literal_of,
    names_of,
    role_of,
    unknown_name,
    unknown_side,
)
from geotypes_mypy._operations import PACKAGE
from geotypes_mypy._typevars import names_differ, unknown

#: The class fixes a name (``class AB(PositionCoord[Lit["a"], ...])``) and the call gives another.
FIXED_BY_CLASS = "{cls}: the {slot} is fixed by the class to {want} (given {got})"


def _slot_type(typ: Type) -> Type | None:
    """The type a name argument gives its slot, or None if it is not a name."""
    proper = literal_of(typ)
    if isinstance(proper, LiteralType) and isinstance(proper.value, str):
        if proper.is_enum_literal() and is_str_enum(proper.fallback.type):
            return unknown_name()  # a str enum's member whose value mypy cannot tell
        if proper.is_enum_literal() or not is_str_literal(proper):
            return None  # an enum that is not a str, or a bytes literal
        return proper
    if isinstance(proper, UnionType):
        if names_of(proper).atoms() is not None:  # literals (and roles)
            return UnionType.make_union([literal_of(item) for item in proper.items])
        return unknown_name()
    if isinstance(proper, (AnyType, TypeVarType)):
        return proper  # kept: Any, and the type variables of generic helpers
    if isinstance(proper, Instance) and role_of(proper.type) is not None:
        return proper  # a role: checked by what it stands for
    if isinstance(proper, Instance) and any(b.fullname == "builtins.str" for b in proper.type.mro):
        return unknown_name()  # a plain str: left to the runtime
    return None


def _runtime_type_name(typ: Type) -> str:
    """The name the runtime shows for a value of this type (``type(x).__name__``)."""
    proper = literal_of(typ)
    if isinstance(proper, LiteralType):
        return proper.fallback.type.name
    if isinstance(proper, NoneType):
        return "NoneType"
    if isinstance(proper, Instance):
        return proper.type.name
    return str(proper)


def constructed(relation: Relation, ctx: FunctionContext | MethodContext) -> Type:
    """The constructor hook: literal type parameters, pinned frame and name checks."""
    if _is_loosened_for_arity(ctx):
        if isinstance(ctx.context, CallExpr) and _unknown_splat(ctx.context, ctx.api):
            # ``PositionCoord(*names, numbers)`` with names of unknown length: unknown names
            return ctx.api.named_generic_type(
                f"{PACKAGE}.{relation.name}", [unknown_name() for _ in relation.slots]
            )
        _report_arity(relation, ctx)
        return AnyType(TypeOfAny.from_error)
    default = get_proper_type(ctx.default_return_type)
    given = by_parameter(ctx)
    args: list[Type] = []
    exprs: dict[str, Expression] = {}
    for slot in relation.slots:
        if slot not in given:
            args.append(AnyType(TypeOfAny.from_error))
            continue
        typ, expr = given[slot]
        exprs[slot] = expr
        slot_type = _slot_type(typ)
        if slot_type is None:
            ctx.api.fail(
                format_name_error(relation.name, slot, _runtime_type_name(typ)), expr, code=NAME
            )
            slot_type = AnyType(TypeOfAny.from_error)
        names = names_of(slot_type)
        if names.values is not None and "" in names.values:
            ctx.api.fail(format_name_error(relation.name, slot, '""'), expr, code=NAME)
        args.append(slot_type)
    subclass = _subclass_of(relation, default)
    if subclass is not None:
        args = _fixed_by_class(relation, subclass, args, exprs, ctx)
    _check_pinned(relation, args, exprs, ctx)
    if subclass is not None:
        return _subclass_instance(relation, subclass, args)
    if isinstance(default, Instance) and len(default.args) == len(relation.slots):
        return default.copy_modified(args=args)
    return ctx.api.named_generic_type(f"{PACKAGE}.{relation.name}", args)


def _check_pinned(
    relation: Relation,
    args: Sequence[Type],
    exprs: dict[str, Expression],
    ctx: FunctionContext | MethodContext,
) -> None:
    constraint = relation.pinned_constraint
    if constraint is None:
        return
    slots = relation.slots
    given_names = names_of(args[slots.index(constraint.given[1])])
    expected_names = names_of(args[slots.index(constraint.expected[1])])
    context: Context = exprs.get(constraint.given[1], ctx.context)
    if names_differ(given_names, expected_names):  # type variables are names too
        ctx.api.fail(
            format_violation(
                None, relation.name, constraint, expected_names.shown(), given_names.shown()
            ),
            context,
            code=ERROR_CODES[constraint.family],
        )
    elif unknown(given_names, expected_names) and not (  # a role against a literal too
        from_error(given_names) or from_error(expected_names)
    ):
        side = unknown_side(given_names, expected_names)
        message = format_unchecked(None, relation.name, constraint, side.shown())
        ctx.api.fail(
            distinct_unchecked(ctx.api, message, context, ctx.context), context, code=UNCHECKED
        )


# ------------------------------------------------------------------ subclasses


def _subclass_of(relation: Relation, default: Type) -> Instance | None:
    """The constructed type, when it is a user's subclass of the relation."""
    if not isinstance(default, Instance):
        return None
    if default.type.fullname == f"{PACKAGE}.{relation.name}":
        return None
    if not any(base.fullname == f"{PACKAGE}.{relation.name}" for base in default.type.mro):
        return None
    return default


def _base_args(relation: Relation, subclass: Instance) -> Sequence[Type] | None:
    """The relation's type arguments as the subclass declares them (in its own type variables)."""
    own = fill_typevars(subclass.type)
    if not isinstance(own, Instance):
        return None
    base = next(b for b in subclass.type.mro if b.fullname == f"{PACKAGE}.{relation.name}")
    mapped = map_instance_to_supertype(own, base)
    return mapped.args if len(mapped.args) == len(relation.slots) else None


def _fixed_by_class(
    relation: Relation,
    subclass: Instance,
    args: list[Type],
    exprs: dict[str, Expression],
    ctx: FunctionContext | MethodContext,
) -> list[Type]:
    """Check the names the subclass fixes; the slot types as the class has them."""
    declared = _base_args(relation, subclass)
    if declared is None:
        return args
    result = list(args)
    for position, slot in enumerate(relation.slots):
        fixed = get_proper_type(declared[position])
        if isinstance(fixed, TypeVarType):
            continue  # a type parameter of the subclass: the given name binds it
        fixed_names, given_names = names_of(fixed), names_of(args[position])
        if known_to_differ(given_names, fixed_names) and slot in exprs:
            ctx.api.fail(
                FIXED_BY_CLASS.format(
                    cls=subclass.type.name,
                    slot=SLOT_LABELS[slot],
                    want=fixed_names.shown(),
                    got=given_names.shown(),
                ),
                exprs[slot],
                code=ERROR_CODES[Constraint(("self", slot), ("self", slot)).family],
            )
        result[position] = fixed
    return result


def _subclass_instance(relation: Relation, subclass: Instance, args: Sequence[Type]) -> Type:
    """The subclass with its type parameters bound to the names given for them."""
    declared = _base_args(relation, subclass)
    if declared is None or not subclass.type.defn.type_vars:
        return subclass
    bound: dict[object, Type] = {}
    for position, _slot in enumerate(relation.slots):
        fixed = get_proper_type(declared[position])
        if isinstance(fixed, TypeVarType) and fixed.id not in bound:
            bound[fixed.id] = args[position]
    new_args = [
        bound.get(tv.id, AnyType(TypeOfAny.special_form)) for tv in subclass.type.defn.type_vars
    ]
    return subclass.copy_modified(args=new_args)


# ------------------------------------------------------------------ arity


def _formal_problems(
    call: CallExpr, formal_kinds: list[ArgKind], formal_names: Sequence[str | None]
) -> tuple[list[int], list[int], list[int]] | None:
    """(formals missing, actuals unplaced, formals given twice), or None for a splat."""
    if has_splat(call.arg_kinds):
        return None
    mapping = map_actuals_to_formals(
        call.arg_kinds,
        call.arg_names,
        formal_kinds,
        formal_names,
        lambda index: AnyType(TypeOfAny.special_form),
    )
    placed = {actual for actuals in mapping for actual in actuals}
    missing = [
        i for i, kind in enumerate(formal_kinds) if kind in (ARG_POS, ARG_NAMED) and not mapping[i]
    ]
    unplaced = [i for i in range(len(call.args)) if i not in placed]
    twice = [i for i, actuals in enumerate(mapping) if len(actuals) > 1]
    return missing, unplaced, twice


def loosen_constructor(relation: Relation, ctx: FunctionSigContext) -> CallableType:
    """The signature hook of a constructor call.

    A call that does not fit the parameters gets ``(*args, **kwargs)`` so that
    mypy's list of overloads steps aside and the function hook names the slot;
    otherwise the name parameters accept anything, so that an argument that is
    not a name is reported by the function hook as the runtime reports it.
    """
    signature = ctx.default_signature
    call = ctx.context
    if isinstance(call, CallExpr):
        problems = _formal_problems(call, list(signature.arg_kinds), signature.arg_names)
        if _unknown_splat(call, ctx.api) or (problems is not None and any(problems)):
            loose = AnyType(TypeOfAny.special_form)
            return signature.copy_modified(
                arg_types=[loose, loose],
                arg_kinds=[ARG_STAR, ARG_STAR2],
                arg_names=[None, None],
            )
    anything = ctx.api.named_generic_type("builtins.object", [])
    arg_types = [
        anything if name in relation.slots else typ
        for name, typ in zip(signature.arg_names, signature.arg_types, strict=False)
    ]
    return signature.copy_modified(arg_types=arg_types)


def _unknown_splat(call: CallExpr, api: CheckerPluginInterface) -> bool:
    """A ``*splat`` of unknown length (a list, not a tuple): mypy would map it to
    every parameter and refuse the call; its names are unknown instead."""
    return any(
        kind == ARG_STAR
        and not isinstance(get_proper_type(api.get_expression_type(arg)), TupleType)
        for kind, arg in zip(call.arg_kinds, call.args, strict=False)
    )


def loosen_constructor_method(relation: Relation, ctx: AttributeContext) -> Type:
    """``PoseCoord.from_rotation_translation`` read to be called: one signature, whose
    name parameters accept anything.

    mypy gives a class method called on its class no signature hook, so a missing or
    extra argument would be its list of both overloads; with the first overload alone
    it names the argument in one line, and a name that is not a name is reported by
    the method hook as the runtime reports it. Read without a call, it stays as it is.
    """
    checker = getattr(ctx.api, "expr_checker", None)
    callee = get_proper_type(ctx.default_attr_type)
    if not getattr(checker, "is_callee", False) or not isinstance(callee, Overloaded):
        return ctx.default_attr_type
    signature = callee.items[0]
    anything = ctx.api.named_generic_type("builtins.object", [])
    arg_types = [
        anything if name in relation.slots else typ
        for name, typ in zip(signature.arg_names, signature.arg_types, strict=False)
    ]
    return signature.copy_modified(arg_types=arg_types)


def _is_loosened_for_arity(ctx: FunctionContext | MethodContext) -> bool:
    return len(ctx.callee_arg_names) == 2 and ctx.callee_arg_names == [None, None]


def _phrase(names: Sequence[str]) -> str:
    labels = [f"the {SLOT_LABELS.get(name, name)}" for name in names]
    text = labels[0] if len(labels) == 1 else ", ".join(labels[:-1]) + " and " + labels[-1]
    args = ", ".join(repr(name) for name in names)
    return f"{text} (argument{'s' if len(names) > 1 else ''} {args})"


def _is_name(typ: Type) -> bool:
    return _slot_type(typ) is not None


def arity_message(
    label: str,
    relation: Relation,
    call: CallExpr,
    formal_kinds: list[ArgKind],
    formal_names: Sequence[str | None],
    actual_types: Sequence[Type | None],
) -> str | None:
    """One line naming what is missing, extra or given twice, or None if it fits."""
    problems = _formal_problems(call, formal_kinds, formal_names)
    if problems is None or not any(problems):
        return None
    missing, unplaced, twice = problems
    parameters = ", ".join(str(name) for name in formal_names if name is not None)
    if missing:
        names = [str(formal_names[i]) for i in missing]
        slots = list(relation.slots)
        positional = [i for i, kind in enumerate(call.arg_kinds) if kind == ARG_POS]
        # positional names shifted: the first positional argument that is not a name
        # sits in a slot, so the names missing are the slots from there on
        for place, actual in enumerate(positional[: len(slots)]):
            typ = actual_types[actual]
            if typ is not None and not _is_name(typ):
                names = slots[place : place + len(missing)]
                break
        return f"{label}: missing {_phrase(names)}"
    if twice:
        return f"{label}: {_phrase([str(formal_names[twice[0]])])} is given twice"
    extra_names = [call.arg_names[i] for i in unplaced if call.arg_names[i] is not None]
    if extra_names:
        return f"{label}: no argument {extra_names[0]!r} (the arguments are {parameters})"
    given = len(call.args)
    return f"{label}: too many arguments ({given} given; the arguments are {parameters})"


def _report_arity(relation: Relation, ctx: FunctionContext | MethodContext) -> None:
    call = ctx.context
    if not isinstance(call, CallExpr):
        return
    callee = get_proper_type(ctx.api.get_expression_type(call.callee))
    if isinstance(callee, Overloaded):
        callee = callee.items[0]
    if not isinstance(callee, CallableType):
        return
    types: dict[int, Type] = {}
    for actuals, actual_types in zip(ctx.args, ctx.arg_types, strict=False):
        for expr, typ in zip(actuals, actual_types, strict=False):
            types[id(expr)] = typ
    call_types = [types.get(id(expr)) for expr in call.args]
    label = callee.type_object().name if callee.is_type_obj() else relation.name
    message = arity_message(
        label, relation, call, list(callee.arg_kinds), callee.arg_names, call_types
    )
    if message is not None:
        ctx.api.fail(message, call, code=CALL_ARG)
