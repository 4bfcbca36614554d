"""An operation called through a variable: ``compose = PositionCoord.compose``,
``make = WrenchCoord.from_force_torque``, ``ops["then"](a, b)``, a class attribute
(``class Ops: compose = PositionCoord.compose``, called ``Ops.compose(a, b)``), and a
constructor class method read into a variable (``from_rpy = PoseCoord.from_rpy_translation``).

mypy gives no method hook to such a call: it asks for a *function* hook, by the
variable's name (``compose``, ``module.compose``) or, for a callee that is no name,
by the callable's own name (``compose of PositionCoord``). The callee's type, which
mypy stores before it runs the hook, says which operation it is; the call is then
checked as the operation, with the same messages, and mypy's own generic errors at
the relation arguments are withdrawn. A class attribute's call comes to the method
hook by the attribute's name (``module.Ops.compose``), and is checked the same way.
A stored *bound* method (``then = a.compose``) has its subject's names fixed in its
signature, and is left to mypy, which reports a mismatch as ``[arg-type]``.
"""

from __future__ import annotations

from collections.abc import Callable

from mypy.errorcodes import MISC
from mypy.nodes import (
    FUNC_NO_INFO,
    CallExpr,
    Decorator,
    FuncDef,
    RefExpr,
    SuperExpr,
    Var,
)
from mypy.plugin import FunctionContext, MethodContext
from mypy.types import AnyType, CallableType, Overloaded, Type, TypeOfAny, get_proper_type

from geotypes.rules import Operation
from geotypes_mypy._operations import as_method_call, drop_generic_arg_errors, operation_result
from geotypes_mypy._withdraw import withdraw


def is_super_call(ctx: FunctionContext) -> bool:
    """``super().method(...)``: handled by ``_operations.super_call``."""
    call = ctx.context
    return isinstance(call, CallExpr) and isinstance(call.callee, SuperExpr)


def stored_operation(
    operation: Callable[[str], Operation | None],
    constructor: Callable[[str], Callable[[FunctionContext], Type] | None],
    ctx: FunctionContext | MethodContext,
) -> Type:
    """The function hook of a call through a variable: an operation's check, a
    constructor's literal names, or mypy's. ``operation`` and ``constructor`` are the
    plugin's look-ups of a method's fully qualified name (``PoseCoord.compose``; a
    class method that builds a relation, ``PoseCoord.from_rpy_translation``)."""
    call = ctx.context
    if not isinstance(call, CallExpr):
        return ctx.default_return_type
    callee = get_proper_type(_declared_type(call, ctx))
    if isinstance(callee, Overloaded):  # integrate's forms, a constructor's overloads
        callee = callee.items[0]
    if not isinstance(callee, CallableType):
        return ctx.default_return_type
    fullname = _defined_as(callee)
    if fullname is None:
        return ctx.default_return_type
    builds = constructor(fullname)
    if builds is not None and isinstance(ctx, FunctionContext):
        return builds(ctx)  # from_rpy = PoseCoord.from_rpy_translation; from_rpy(...)
    op = operation(fullname)
    if op is None:
        return ctx.default_return_type
    unbound = bool(callee.arg_names) and callee.arg_names[0] == "self"
    if not (op.classmethod or unbound):  # a bound method: mypy's own check speaks
        return ctx.default_return_type
    method_ctx = as_method_call(ctx, AnyType(TypeOfAny.special_form))
    drop_generic_arg_errors(op, method_ctx)
    withdraw(ctx.api, [call], MISC, "Cannot infer")
    return operation_result(op, method_ctx)


def _declared_type(call: CallExpr, ctx: FunctionContext | MethodContext) -> Type | None:
    """The callee's type before mypy applied the call's inferred type arguments (which
    drops the callable's name): a variable's declared type, else the stored one."""
    node = call.callee.node if isinstance(call.callee, RefExpr) else None
    if isinstance(node, Var) and node.type is not None:
        return node.type
    lookup = getattr(ctx.api, "lookup_type_or_none", None)
    return lookup(call.callee) if lookup is not None else None


def _defined_as(callee: CallableType) -> str | None:
    """The method a callable was defined as, in the class it was defined in (an
    inherited operation names the relation it comes from)."""
    definition = callee.definition
    if isinstance(definition, Decorator):
        definition = definition.func
    if not isinstance(definition, FuncDef) or definition.info is FUNC_NO_INFO:
        return None
    return f"{definition.info.fullname}.{definition.name}"
