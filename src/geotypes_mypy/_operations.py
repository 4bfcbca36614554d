"""Operation calls: check every constraint of the table, infer the exact result type.

The signature hook loosens each relation parameter to ``Any`` so that mypy's
own generic check does not pre-empt ours; the method hook then checks the
argument kinds (``geo-kind``) and every equality constraint of the operation,
reporting each broken one at the offending argument with the runtime's text,
and builds the result type from the table's result slots.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

from mypy.checker import TypeChecker
from mypy.errorcodes import ARG_TYPE, CALL_ARG, MISC
from mypy.maptype import map_instance_to_supertype
from mypy.nodes import CallExpr, Context, Expression, MemberExpr
from mypy.plugin import (
    AttributeContext,
    FunctionContext,
    FunctionSigContext,
    MethodContext,
    MethodSigContext,
)
from mypy.subtypes import is_same_type
from mypy.typeops import make_simplified_union
from mypy.types import (
    AnyType,
    CallableType,
    FunctionLike,
    Instance,
    LiteralType,
    Overloaded,
    ProperType,
    TupleType,
    Type,
    TypedDictType,
    TypeOfAny,
    TypeType,
    UnionType,
    get_proper_type,
)

from geotypes._hints import hints, kind_hints
from geotypes.rules import (
    NAME,
    OPERATIONS,
    RELATIONS,
    Constraint,
    Operation,
    form_code,
    format_form_error,
    format_kind_error,
    format_missing_arguments,
    format_name_error,
    format_unchecked,
    format_violation,
    quote,
)
from geotypes_mypy._arguments import by_parameter, too_many
from geotypes_mypy._codes import ERROR_CODES, KIND, UNCHECKED, distinct_unchecked
from geotypes_mypy._codes import NAME as NAME_CODE
from geotypes_mypy._names import (
    Names,
    from_error,
    literal_of,
    names_of,
    no_known_names,
    unknown_side,
)
from geotypes_mypy._typevars import name_key, names_differ, unknown
from geotypes_mypy._withdraw import withdraw

PACKAGE = "geotypes"
#: At most this many combinations of union members are checked one by one.
MAX_COMBINATIONS = 64


@dataclass(frozen=True, eq=False)
class View:
    """One operand seen as a relation: its slot names by slot (all unknown for Any)."""

    slots: dict[str, Names]

    @classmethod
    def unknown(cls, kind: str, typ: Type) -> View:
        return cls({slot: Names(None, typ) for slot in RELATIONS[kind].slots})


class KindMismatch(Exception):
    """An operand is not a relation of the kind the operation needs."""

    def __init__(self, shown: str) -> None:
        super().__init__(shown)
        self.shown = shown


def _relation_views(typ: Type, kind: str) -> list[View]:
    """The operand as relations of ``kind``: one view per union member."""
    proper = get_proper_type(typ)
    if isinstance(proper, AnyType):
        return [View.unknown(kind, proper)]
    if isinstance(proper, UnionType):
        views: list[View] = []
        for item in proper.relevant_items():
            views.extend(_relation_views(item, kind))
        return views
    if isinstance(proper, Instance):
        target = f"{PACKAGE}.{kind}"
        for base in proper.type.mro:
            if base.fullname == target:
                mapped = map_instance_to_supertype(proper, base)
                slots = RELATIONS[kind].slots
                if len(mapped.args) != len(slots):
                    return [View.unknown(kind, AnyType(TypeOfAny.from_error))]
                names = [names_of(a) for a in mapped.args]
                if all(isinstance(get_proper_type(n.type), AnyType) for n in names):
                    names = [no_known_names(proper.type.name, n) for n in names]
                return [View(dict(zip(slots, names, strict=False)))]
        raise KindMismatch(proper.type.name)
    raise KindMismatch(_shown_type(proper))


def _shown_type(proper: ProperType) -> str:
    """A non-relation type as the runtime would name it (``type(x).__name__``)."""
    if isinstance(proper, TypeType) or (isinstance(proper, FunctionLike) and proper.is_type_obj()):
        return "type"
    if isinstance(proper, FunctionLike):
        return "function"
    if isinstance(proper, TupleType):  # a tuple, or a NamedTuple by its class name
        return proper.partial_fallback.type.name
    if isinstance(proper, LiteralType):
        return proper.fallback.type.name
    if isinstance(proper, TypedDictType):
        return "dict"
    text = str(proper)
    return "NoneType" if text == "None" else text


@dataclass
class Violation:
    constraint: Constraint
    given: Names
    expected: Names


def check_constraints(
    constraints: Iterable[Constraint], views: dict[str, View]
) -> tuple[list[Violation], list[Violation]]:
    """The broken constraints, and those left unchecked for want of literal names."""
    broken: list[Violation] = []
    unchecked: list[Violation] = []
    for constraint in constraints:
        given = views[constraint.given[0]].slots[constraint.given[1]]
        expected = views[constraint.expected[0]].slots[constraint.expected[1]]
        if names_differ(given, expected):  # type variables are names too
            broken.append(Violation(constraint, given, expected))
        elif unknown(given, expected):  # a role against a literal too
            unchecked.append(Violation(constraint, given, expected))
    return broken, unchecked


def check_forms(
    op: Operation, views: dict[str, View]
) -> tuple[tuple[str, str, str] | None, list[Violation]]:
    """An operation with alternative forms: (message, code, operand) if no form can fit,
    and the constraints left unchecked when only unknown names keep a form possible."""
    if not op.forms:
        return None, []
    results = [check_constraints(form.constraints, views) for form in op.forms]
    if any(not broken and not unchecked for broken, unchecked in results):
        return None, []
    if _every_member_fits_a_form(op, views):
        return None, []
    possible = [unchecked for broken, unchecked in results if not broken]
    if possible:  # unknown names: the runtime decides
        return None, possible[0]

    def names(ref: tuple[str, str]) -> Names:
        return views[ref[0]].slots[ref[1]]

    def shown(ref: tuple[str, str]) -> str:
        return names(ref).shown()

    message = format_form_error(op, shown, shown)
    code = form_code(op, lambda c: names_differ(names(c.given), names(c.expected)))
    return (message, code, op.forms[0].constraints[0].given[0]), []


#: The most combinations of union members that ``_every_member_fits_a_form`` tries.
_FORM_COMBINATIONS = 64


def _every_member_fits_a_form(op: Operation, views: dict[str, View]) -> bool:
    """Unions of literals in the forms' slots: every combination of their members fits
    some form (the union rule: fine when every member is; each may choose its own
    form, as each gives the runtime a kernel)."""
    used = {ref for form in op.forms for c in form.constraints for ref in (c.given, c.expected)}
    unions = [
        (operand, slot, sorted(names.values))
        for operand, slot in sorted(used)
        if (names := views[operand].slots[slot]).values is not None and len(names.values) > 1
    ]
    if not unions or _product([len(members) for _, _, members in unions]) > _FORM_COMBINATIONS:
        return False
    for choice in itertools.product(*(members for _, _, members in unions)):
        chosen = {operand: dict(view.slots) for operand, view in views.items()}
        for (operand, slot, _), member in zip(unions, choice, strict=True):
            names = views[operand].slots[slot]
            chosen[operand][slot] = Names(frozenset((member,)), names.type)
        single = {operand: View(slots) for operand, slots in chosen.items()}
        if not any(
            not broken and not unchecked
            for broken, unchecked in (check_constraints(f.constraints, single) for f in op.forms)
        ):
            return False
    return True


def _product(counts: Sequence[int]) -> int:
    total = 1
    for count in counts:
        total *= count
    return total


def _slot_of(views: dict[str, View]) -> Callable[[str, str], str | None]:
    """The hint module's view of the operands: a single literal name, else None."""

    def slot_of(operand: str, slot: str) -> str | None:
        view = views.get(operand)
        names = view.slots.get(slot) if view is not None else None
        return None if names is None else name_key(names)

    return slot_of


class CallSite:
    """The operands of one call of an operation, with their expressions and types."""

    def __init__(self, op: Operation, ctx: MethodContext) -> None:
        self.op = op
        self.ctx = ctx
        self.types: dict[str, Type] = {}
        self.exprs: dict[str, Expression] = {}
        names = _param_names(op, ctx.callee_arg_names)
        for name, (typ, expr) in by_parameter(ctx, names).items():  # splats spread
            self.types[name] = typ
            self.exprs[name] = expr
        if not op.classmethod and "self" not in self.types:
            self.types["self"] = ctx.type

    def context(self, operand: str) -> Context:
        return self.exprs.get(operand, self.ctx.context)


def _param_names(op: Operation, names: Sequence[str | None]) -> list[str | None]:
    """The callee's parameter names; positional-only ones (an operator's ``other``, whose
    name mypy does not keep) named by their position in the table's row."""
    if all(name is not None for name in names):
        return list(names)
    table = [p.name for p in op.params]
    if len(names) == len(table) + 1 and not op.classmethod:  # reached through the class
        table = ["self", *table]
    if len(names) != len(table):
        return list(names)
    return [name if name is not None else table[i] for i, name in enumerate(names)]


def _combinations(per_operand: dict[str, list[View]]) -> list[dict[str, View]]:
    keys = list(per_operand)
    count = 1
    for views in per_operand.values():
        count *= len(views)
    if count > MAX_COMBINATIONS:
        return []
    combos = itertools.product(*per_operand.values())
    return [dict(zip(keys, combo, strict=True)) for combo in combos]


def operation_result(op: Operation, ctx: MethodContext) -> Type:
    """The method hook: check the call, report what is broken, return the result type."""
    site = CallSite(op, ctx)
    if _arity_broken(ctx):  # mypy reports it; the operands are not what they seem
        return AnyType(TypeOfAny.from_error)
    per_operand: dict[str, list[View]] = {}
    kind_broken = False
    for operand in op.operands:
        kind = op.operand_kind(operand)
        if operand not in site.types:  # a missing argument: mypy reports it
            explained = format_missing_arguments(op)
            if explained is not None:  # the table says why they are needed: its text instead
                withdraw(ctx.api, [ctx.context], CALL_ARG, "Missing positional argument")
                ctx.api.fail(explained, ctx.context, code=KIND)
            return AnyType(TypeOfAny.from_error)
        try:
            per_operand[operand] = _relation_views(site.types[operand], kind)
        except KindMismatch as mismatch:
            ctx.api.fail(
                format_kind_error(op, operand, mismatch.shown), site.context(operand), code=KIND
            )
            for note in kind_hints(op, operand, mismatch.shown):
                _note(ctx, note, site.context(operand))
            kind_broken = True
    if kind_broken:
        return AnyType(TypeOfAny.from_error)
    names = _name_views(op, site, ctx)

    combos = _combinations(per_operand)
    enumerated = bool(combos)
    if not enumerated:  # too many union members: every pair of views each constraint relates
        combos = _covering_combinations(op, per_operand)
    reported: set[str] = set()
    results: list[Type] = []
    any_broken = False
    for views in combos:
        views = {**views, **names}
        broken, unchecked = check_constraints(op.constraints, views)
        for violation in broken:
            any_broken = True
            message = format_violation(
                op,
                op.owner,
                violation.constraint,
                violation.expected.shown(),
                violation.given.shown(),
            )
            if message not in reported:
                reported.add(message)
                ctx.api.fail(
                    message,
                    site.context(violation.constraint.given[0]),
                    code=ERROR_CODES[violation.constraint.family],
                )
                _union_note(ctx, violation, site.context(violation.constraint.given[0]), reported)

        def report_unchecked(violation: Violation) -> None:
            message = format_unchecked(
                op,
                op.owner,
                violation.constraint,
                _unknown_shown(violation.given, violation.expected),
            )
            if message not in reported:
                reported.add(message)
                at = site.context(violation.constraint.given[0])
                message = distinct_unchecked(ctx.api, message, at, ctx.context)
                ctx.api.fail(message, at, code=UNCHECKED)

        for violation in unchecked:
            if from_error(violation.given) or from_error(violation.expected):
                continue  # already reported where the error is
            report_unchecked(violation)
        form_error, form_unchecked = check_forms(op, views)
        for violation in form_unchecked:
            report_unchecked(violation)
        if form_error is not None:
            any_broken = True
            message, code, operand = form_error
            if message not in reported:
                reported.add(message)
                ctx.api.fail(message, site.context(operand), code=ERROR_CODES[code])
        if broken and enumerated:
            for note in hints(op, _slot_of(views)):
                if note not in reported:
                    reported.add(note)
                    _note(ctx, note, site.context(broken[0].constraint.given[0]))
        if enumerated:
            results.append(_result_type(op, views, ctx))
    if not enumerated:
        results.append(_result_type(op, _merged(per_operand), ctx))
    if any_broken and len(combos) == 1:
        return _broken_result(op, ctx)
    return _union(results)


def _broken_result(op: Operation, ctx: MethodContext) -> Type:
    """The result of a call already reported as broken: its kind with every name
    unknown (from the error), so that nothing after it reports again; not ``Any``
    itself, which --strict's [no-any-return] would report at a ``return``."""
    if op.result.kind == "float":
        return ctx.api.named_generic_type("builtins.float", [])
    names: list[Type] = [AnyType(TypeOfAny.from_error) for _ in op.result.slots]
    return ctx.api.named_generic_type(f"{PACKAGE}.{op.result.kind}", names)


def _covering_combinations(
    op: Operation, per_operand: dict[str, list[View]]
) -> list[dict[str, View]]:
    """Combinations of views that hold, for each constraint, every pair of views it
    relates (the other operands at their first view): each broken name is found
    without enumerating the product of every union."""
    first = {operand: views[0] for operand, views in per_operand.items()}
    combos: list[dict[str, View]] = []
    for constraint in op.constraints:
        given, expected = constraint.given[0], constraint.expected[0]
        for given_view in per_operand[given]:
            for expected_view in per_operand[expected]:
                if given == expected and given_view is not expected_view:
                    continue  # one operand is one relation
                combos.append({**first, given: given_view, expected: expected_view})
    return combos or [first]


def _merged(per_operand: dict[str, list[View]]) -> dict[str, View]:
    """Each operand as one view whose slots hold the union of its views' names."""
    merged: dict[str, View] = {}
    for operand, views in per_operand.items():
        slots: dict[str, Names] = {}
        for slot in views[0].slots:
            types = [view.slots[slot].type for view in views]
            known: frozenset[str] | None = frozenset()
            for view in views:
                values = view.slots[slot].values
                known = None if known is None or values is None else known | values
            slots[slot] = Names(known, make_simplified_union(types))
        merged[operand] = View(slots)
    return merged


def _union_note(
    ctx: MethodContext, violation: Violation, context: Context, reported: set[str]
) -> None:
    """A union of literals on both sides: say how to relate the two slots."""
    values = violation.given.values
    if values is None or len(values) < 2 or values != violation.expected.values:
        return
    members = ", ".join(f"Literal[{quote(value)}]" for value in sorted(values))
    note = UNION_NOTE.format(names=violation.given.shown(), members=members)
    if note not in reported:
        reported.add(note)
        _note(ctx, note, context)


#: Both slots hold the same union: each member is checked against each other member.
UNION_NOTE = (
    "hint: {names} is a union, so the two slots may hold different members; to say "
    'they hold the same one, use a constrained type variable (Name = TypeVar("Name", '
    "{members})) or a generic function"
)


def _name_views(op: Operation, site: CallSite, ctx: MethodContext) -> dict[str, View]:
    """Each name parameter as a one-slot view: its literal name, or unknown (``str``)."""
    views: dict[str, View] = {}
    for param in op.name_params:
        typ = site.types.get(param.name, AnyType(TypeOfAny.special_form))
        names = names_of(typ)
        if names.values is not None and "" in names.values:
            ctx.api.fail(
                format_name_error(op.label, param.name, '""'),
                site.context(param.name),
                code=NAME_CODE,
            )
        known = names.known or names.roles
        views[param.name] = View({NAME: names if known else Names(None, literal_of(typ))})
    return views


def _note(ctx: MethodContext, message: str, context: Context) -> None:
    """A note beside an error; the checker has ``note`` though its interface does not."""
    api = ctx.api
    if isinstance(api, TypeChecker):
        api.note(message, context)


def _arity_broken(ctx: MethodContext) -> bool:
    """Some actual argument maps to no parameter (too many arguments)."""
    return too_many(ctx)


def _unknown_shown(given: Names, expected: Names) -> str:
    return unknown_side(given, expected).shown()


def _union(types: Sequence[Type]) -> Type:
    unique: list[Type] = []
    for typ in types:
        if not any(is_same_type(typ, seen) for seen in unique):
            unique.append(typ)
    return unique[0] if len(unique) == 1 else make_simplified_union(unique)


def _result_type(op: Operation, views: dict[str, View], ctx: MethodContext) -> Type:
    if op.result.kind == "float":
        return ctx.api.named_generic_type("builtins.float", [])
    args = [views[operand].slots[slot].type for operand, slot in op.result.slots]
    return ctx.api.named_generic_type(f"{PACKAGE}.{op.result.kind}", args)


def loosen(op: Operation, signature: CallableType) -> CallableType:
    """The signature with relation parameters (and an unbound ``self``) as Any."""
    relation_params = {p.name for p in op.relation_params} | {"self"}
    loose = AnyType(TypeOfAny.special_form)
    arg_types = [
        loose if name in relation_params else typ
        for name, typ in zip(
            _param_names(op, signature.arg_names), signature.arg_types, strict=False
        )
    ]
    return signature.copy_modified(arg_types=arg_types)


def loosen_signature(op: Operation, ctx: MethodSigContext) -> CallableType:
    """The signature hook of a method call: mypy's own generic check steps aside."""
    return loosen(op, ctx.default_signature)


def loosen_class_attribute(op: Operation, ctx: AttributeContext) -> Type:
    """A method read from its class (``PoseCoord.from_position_orientation``, or
    ``PositionCoord.change_point(subject, argument)``).

    mypy gives such calls no signature hook, so the callable is loosened where
    it is read; the method hook then checks the call.
    """
    checker = getattr(ctx.api, "expr_checker", None)
    class_reference_any_expr(ctx.api, ctx.context)
    if not getattr(checker, "is_callee", True):
        # read without a call (``method = PoseCoord.from_position_orientation``): no
        # method hook will check a later call, so mypy's own generic check must stay
        return ctx.default_attr_type
    callee = get_proper_type(ctx.default_attr_type)
    if isinstance(callee, CallableType):
        return loosen(op, callee)
    if isinstance(callee, Overloaded):
        return Overloaded([loosen(op, item) for item in callee.items])
    return ctx.default_attr_type


def super_call(op: Operation, ctx: FunctionContext) -> Type:
    """``super().compose(x)`` in a subclass: mypy calls it as a function, without its
    receiver; the receiver is the class being defined, and the call an operation."""
    scope = getattr(ctx.api, "scope", None)
    receiver = scope.active_self_type() if scope is not None else None
    if not isinstance(receiver, Instance):
        return ctx.default_return_type
    method_ctx = as_method_call(ctx, receiver)
    drop_generic_arg_errors(op, method_ctx)
    return operation_result(op, method_ctx)


def as_method_call(ctx: FunctionContext | MethodContext, receiver: ProperType) -> MethodContext:
    """A call mypy checks as a function's (``super().compose(x)``, a stored operation),
    as the method call on ``receiver`` that it is."""
    return MethodContext(
        type=receiver,
        arg_types=ctx.arg_types,
        arg_kinds=ctx.arg_kinds,
        callee_arg_names=ctx.callee_arg_names,
        arg_names=ctx.arg_names,
        default_return_type=ctx.default_return_type,
        args=ctx.args,
        context=ctx.context,
        api=ctx.api,
    )


def drop_generic_arg_errors(op: Operation, ctx: MethodContext) -> None:
    """mypy's ``[arg-type]`` at the relation arguments (and a subject passed as one) of a
    call the plugin checks as an operation without a method hook (see _withdraw)."""
    relation_params = {param.name for param in op.relation_params} | {"self"}
    site = CallSite(op, ctx)
    places = [expr for name, expr in site.exprs.items() if name in relation_params]
    withdraw(ctx.api, places, ARG_TYPE)


def loosen_function_signature(op: Operation, ctx: FunctionSigContext) -> CallableType:
    """The signature hook of ``super().operation(...)``: mypy's generic check steps aside."""
    return loosen(op, ctx.default_signature)


def class_reference_any_expr(api: object, context: Context) -> None:
    """``--disallow-any-expr`` reports the class in ``PositionCoord.compose(a, b)``
    for the ``Any`` of its constructor (numpy's ``ArrayLike``): withdrawn (see _withdraw)."""
    options = getattr(api, "options", None)
    if not getattr(options, "disallow_any_expr", False):
        return
    if isinstance(context, CallExpr):
        context = context.callee
    if isinstance(context, MemberExpr):
        withdraw(api, [context.expr], MISC, 'Expression type contains "Any" (has type "type[')


#: numpy's binary operators a relation may meet on its right, and their symbols.
ARRAY_OPERATORS = {"__add__": "+", "__sub__": "-", "__mul__": "*", "__truediv__": "/"}
#: numpy's reflected operators, reached for ``x + array`` once ``x.__add__`` refused the
#: array: the relation's own operation and its message stand.
REFLECTED = {"__radd__": "__add__", "__rsub__": "__sub__"}


def array_on_the_left(method: str, ctx: MethodContext) -> Type:
    """``array * x`` (a numpy array on the left of a relation): numpy's stubs accept any
    array-like, so mypy would type it as an array of bare numbers. At run time the
    relation's ``__array_ufunc__ = None`` makes numpy step aside: ``k * x`` is the
    relation's ``__rmul__`` (the names kept), anything else a TypeError. Type it so."""
    if not ctx.arg_types or not ctx.arg_types[0]:
        return ctx.default_return_type
    right = get_proper_type(ctx.arg_types[0][0])
    if not isinstance(right, Instance):
        return ctx.default_return_type
    relation = next(
        (
            base.name
            for base in right.type.mro
            if base.module_name == PACKAGE and base.name in RELATIONS
        ),
        None,
    )
    if relation is None:
        return ctx.default_return_type
    if method in REFLECTED:  # x + array: the relation's operation refuses the array
        own = OPERATIONS.get((relation, REFLECTED[method]))
        if own is None:
            return ctx.default_return_type
        left = get_proper_type(ctx.type)
        shown = left.type.name if isinstance(left, Instance) else _shown_type(left)
        ctx.api.fail(
            format_kind_error(own, own.relation_params[0].name, shown), ctx.context, code=KIND
        )
        return AnyType(TypeOfAny.from_error)
    scaled = OPERATIONS.get((relation, "__rmul__"))
    if method == "__mul__" and scaled is not None:
        (view,) = _relation_views(right, relation)
        return _result_type(scaled, {"self": view}, ctx)
    ctx.api.fail(
        f"unsupported operand types for {ARRAY_OPERATORS[method]}: an array and {relation} "
        "(a relation is scaled by k * x, x * k or x / k, and has no other arithmetic with "
        "arrays; np.asarray(x) gives its numbers)",
        ctx.context,
        code=KIND,
    )
    return AnyType(TypeOfAny.from_error)
