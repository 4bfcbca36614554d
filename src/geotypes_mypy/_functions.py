"""User functions are operations too: their calls are checked slot by slot.

A function or method whose parameters are relations (``PoseCoord[C, ...]``) or
bare names (``child: C``) states equalities: a slot annotated with a literal must
hold that name, and every slot (or bare name) typed by one type variable must
hold the same name, the first one seen in parameter order (then slot order).
mypy alone widens the literals a type variable meets (``link("a", "b")`` would be
``PoseCoord[str, ...]``) and reports a broken equality as "Cannot infer value of
type parameter" or a bare ``[arg-type]``. So, for each call:

1. the signature hook (:meth:`Plan.loosened`) hands mypy the callee with its relation
   parameters' names as ``Any``, its bare names as their bound, and without its
   name type variables (kept as they are in the return type, for step 2); the
   original signature is kept for the call;
2. the function or method hook (:func:`checked_call`) binds the type variables to
   the names of the arguments, reports every broken equality at its argument,
   with the table's wording (``rules.format_call_violation``) and the family's
   code, and returns the declared return type with the names bound.

A parameter may also hold its relations one level down (:class:`Holder`): the
elements of a collection (``list``, ``Sequence``, ``Iterable``, ``tuple[X, ...]``,
a set), the values of a mapping, the positions of a fixed tuple. The elements of
a display (``[a_b, b_c]``) or of a variable of a collection type are checked as
arguments of their own (``an element of argument 'xs'``); an iterable that is no
collection (a generator) is not read, here or at run time: ``geo-unchecked`` says
so. Signatures this cannot follow (a name type variable nested deeper, or outside
a relation slot) are left to mypy.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field, replace
from typing import Protocol, TypeVar

from mypy.checker import TypeChecker
from mypy.expandtype import expand_type
from mypy.maptype import map_instance_to_supertype
from mypy.nodes import (
    ARG_POS,
    ARG_STAR,
    ARG_STAR2,
    FUNC_NO_INFO,
    CallExpr,
    Context,
    Decorator,
    Expression,
    FuncDef,
    FuncItem,
    OverloadedFuncDef,
    RefExpr,
    SymbolNode,
    TypeInfo,
    Var,
)
from mypy.options import Options
from mypy.plugin import (
    AnalyzeTypeContext,
    AttributeContext,
    FunctionContext,
    FunctionSigContext,
    MethodContext,
    MethodSigContext,
    Plugin,
)
from mypy.subtypes import is_subtype
from mypy.typeops import get_all_type_vars
from mypy.types import (
    AnyType,
    CallableType,
    Instance,
    LiteralType,
    Overloaded,
    TupleType,
    Type,
    TypeOfAny,
    TypeVarId,
    TypeVarType,
    UnionType,
    get_proper_type,
)

from geotypes._hints import inverse_hint, inverse_names
from geotypes.rules import (
    RELATIONS,
    CallRef,
    call_family,
    format_call_unchecked,
    format_call_violation,
    format_elements_unchecked,
    one_of,
    quote,
)
from geotypes_mypy._arguments import star2_item, star_item
from geotypes_mypy._codes import ERROR_CODES, UNCHECKED, distinct_unchecked
from geotypes_mypy._holders import SPLAT, Holder, Relations, elements, held_types
from geotypes_mypy._names import (
    Names,
    Role,
    kept_literals,
    literal_of,
    names_of,
    unknown_name,
    unknown_side,
)
from geotypes_mypy._operations import PACKAGE
from geotypes_mypy._typevars import is_name, names_differ, unknown, variable_of

#: Every context a hook of the plugin receives.
HookContext = (
    FunctionContext
    | MethodContext
    | FunctionSigContext
    | MethodSigContext
    | AttributeContext
    | AnalyzeTypeContext
)
_Ctx = TypeVar("_Ctx", bound=HookContext)
_R = TypeVar("_R")
_RELATION_CLASSES = frozenset(f"{PACKAGE}.{name}" for name in RELATIONS)


def relation_of(instance: Instance) -> tuple[str, Instance] | None:
    """The geotypes relation an instance is or derives from, with its slot types."""
    for base in instance.type.mro:
        if base.fullname in _RELATION_CLASSES:
            return base.name, map_instance_to_supertype(instance, base)
    return None


def _items(typ: Type) -> list[Type]:
    proper = get_proper_type(typ)
    if isinstance(proper, UnionType):
        return [item for member in proper.items for item in _items(member)]
    return [proper]


def _relation_items(typ: Type, depth: int = 1) -> Iterator[Instance]:
    """The relations a type holds: its own union members, and (``depth`` levels
    down) those of a container's elements or values."""
    for item in _items(typ):
        if isinstance(item, Instance) and relation_of(item) is not None:
            yield item
        elif depth and isinstance(item, (Instance, TupleType)):
            held = held_types(item)
            if held is not None:
                for element in held[1]:
                    yield from _relation_items(element, depth - 1)


def _slot_type_variables(typ: Type) -> Iterator[TypeVarType]:
    """The type variables in a relation slot of a type (its relations as
    ``_relation_items`` finds them)."""
    for item in _relation_items(typ):
        related = relation_of(item)
        if related is None:  # _relation_items yields relations only
            continue
        for arg in related[1].args:
            variable = get_proper_type(arg)
            if isinstance(variable, TypeVarType):
                yield variable


def returned(ret_type: Type) -> Type:
    """What a call gives once awaited: an ``async def``'s declared result is
    ``Coroutine[Any, Any, R]``, whose R names the relations."""
    proper = get_proper_type(ret_type)
    if (
        isinstance(proper, Instance)
        and proper.type.fullname == "typing.Coroutine"
        and len(proper.args) == 3
    ):
        return proper.args[2]
    return ret_type


def mentions_relations(signature: CallableType) -> bool:
    """The signature has a relation among its parameters (or their elements) or its
    return type (cheap)."""
    for typ in (*signature.arg_types, returned(signature.ret_type)):
        if next(_relation_items(typ), None) is not None:
            return True
    return False


def _initializer(info: TypeInfo) -> FuncDef | Decorator | None:
    """A user class's own ``__init__`` (a constructor call is a call of it)."""
    method = info.get_method("__init__")
    if method is None or method.info is None or method.info.fullname == "builtins.object":
        return None
    return method if isinstance(method, (FuncDef, Decorator)) else None


def declared_signature(node: SymbolNode | None) -> CallableType | Overloaded | None:
    """The declared signature of a function, method, decorated function or class (the
    items of an overloaded one)."""
    if isinstance(node, TypeInfo):
        node = _initializer(node)
    if isinstance(node, Decorator):
        node = node.func
    if isinstance(node, FuncDef) and isinstance(node.type, CallableType):
        return node.type
    if isinstance(node, OverloadedFuncDef) and isinstance(node.type, Overloaded):
        return node.type
    return None


#: A call of a function under ``functools.cache`` is a call of the cache's wrapper.
CACHE_CALL = "functools._lru_cache_wrapper.__call__"
_CACHES = frozenset({"functools.cache", "functools.lru_cache"})


def cached_function(context: Context) -> Decorator | None:
    """The function a call of a cache's wrapper calls, if ``@functools.cache`` (or
    ``@functools.lru_cache``, ``@functools.lru_cache(...)``) is its only decorator and
    it is no method: the wrapper's call has the function's own signature."""
    callee = context.callee if isinstance(context, CallExpr) else None
    node = callee.node if isinstance(callee, RefExpr) else None
    if not isinstance(node, Decorator) or len(node.decorators) != 1:
        return None
    if node.func.info is not FUNC_NO_INFO:
        return None
    decorator = node.decorators[0]
    if isinstance(decorator, CallExpr):
        decorator = decorator.callee
    return node if isinstance(decorator, RefExpr) and decorator.fullname in _CACHES else None


def label_of(node: SymbolNode | None, fullname: str) -> str:
    """The function as messages name it: ``publish``, ``Arm.attach``, ``Arm.__init__``
    for a constructor (its ``__qualname__``, as ``@geotypes.checked`` names it)."""
    if isinstance(node, TypeInfo):
        node = _initializer(node)
    if isinstance(node, Decorator):
        node = node.func
    if isinstance(node, (FuncDef, OverloadedFuncDef)) and node.info is not FUNC_NO_INFO:
        info = node.info
        return f"{info.fullname[len(info.module_name) + 1 :]}.{node.name}"
    return fullname.rpartition(".")[2]


@dataclass(frozen=True)
class Formal:
    """One parameter: a bare name (``child: C``), relations (one per union member),
    or relations held in a container (``xs: list[PoseCoord[C, ...]]``)."""

    index: int
    name: str | None
    variable: TypeVarType | None = None
    relations: Relations = ()
    holders: tuple[Holder, ...] = ()
    #: a ``*args`` or ``**kwargs`` parameter
    star: bool = False
    star2: bool = False
    #: positional-only (``def f(p, /)``): ``name`` is the definition's, for messages only
    positional_only: bool = False


@dataclass(frozen=True)
class Plan:
    """What a signature says about names: its formals and its name type variables."""

    label: str
    signature: CallableType
    formals: tuple[Formal, ...]
    variables: frozenset[TypeVarId]

    def loosened(self) -> CallableType:
        """The signature mypy checks the call against: names loose, name variables gone."""
        loose = AnyType(TypeOfAny.special_form)
        arg_types = list(self.signature.arg_types)
        for formal in self.formals:
            typ = arg_types[formal.index]
            if formal.variable is not None:
                arg_types[formal.index] = _loose_name(formal.variable)
            else:
                arg_types[formal.index] = _loosen_relations(typ, loose)
        return self.signature.copy_modified(
            arg_types=arg_types,
            variables=[v for v in self.signature.variables if v.id not in self.variables],
        )


def _loose_name(variable: TypeVarType) -> Type:
    """A bare name's type for mypy: its bound (``str`` for a variable over literals)."""
    for value in variable.values:
        literal = literal_of(_items(value)[0])
        if isinstance(literal, LiteralType):
            return literal.fallback
    return variable.upper_bound


def _loosen_relations(typ: Type, loose: Type) -> Type:
    proper = get_proper_type(typ)
    if isinstance(proper, UnionType):
        return UnionType.make_union([_loosen_relations(item, loose) for item in proper.items])
    if isinstance(proper, TupleType):
        return proper.copy_modified(items=[_loosen_relations(i, loose) for i in proper.items])
    if isinstance(proper, Instance) and proper.args:
        if relation_of(proper) is not None:
            return proper.copy_modified(args=[loose] * len(proper.args))
        return proper.copy_modified(args=[_loosen_relations(a, loose) for a in proper.args])
    return typ


def class_name_variables(info: TypeInfo) -> frozenset[TypeVarId]:
    """The type variables of a user's generic class that stand for names: those in a
    relation slot of one of its methods' signatures or attributes' types (the class's
    own body; ``Arm(Generic[B])`` with ``pose_of(self, p: PositionCoord[C, C, B, B, B])``)."""
    if not info.defn.type_vars:
        return frozenset()
    own = {v.id for v in info.defn.type_vars if isinstance(v, TypeVarType)}
    found: set[TypeVarId] = set()
    for symbol in info.names.values():
        node = symbol.node
        if isinstance(node, Decorator):
            node = node.func
        types: list[Type] = []
        if isinstance(node, (FuncDef, OverloadedFuncDef)) and node.type is not None:
            for item in node.type.items if isinstance(node.type, Overloaded) else [node.type]:
                if isinstance(item, CallableType):
                    types += [*item.arg_types, returned(item.ret_type)]
        elif isinstance(node, Var) and node.type is not None:
            types.append(node.type)
        for typ in types:
            found.update(v.id for v in _slot_type_variables(typ) if v.id in own)
    return frozenset(found)


def _constructed_class_variables(signature: CallableType) -> frozenset[TypeVarId]:
    """A user's generic class called to build an instance: its name type variables."""
    if not signature.is_type_obj():
        return frozenset()
    info = signature.type_object()
    if info.module_name == PACKAGE or info.module_name.startswith(f"{PACKAGE}."):
        return frozenset()
    return class_name_variables(info)


def _name_variables(signature: CallableType) -> dict[TypeVarId, TypeVarType]:
    """The signature's own type variables that stand for names (in a relation slot, or
    a container's relation slot; for a class's constructor, those its methods and
    attributes use as names); constrained ones only to literal names."""
    candidates = {
        v.id: v
        for v in signature.variables
        if isinstance(v, TypeVarType) and all(_literal_constraint(c) for c in v.values)
    }
    found: dict[TypeVarId, TypeVarType] = {}
    for variable_id in _constructed_class_variables(signature):
        if variable_id in candidates:
            found[variable_id] = candidates[variable_id]
    for typ in (*signature.arg_types, returned(signature.ret_type)):
        for variable in _slot_type_variables(typ):
            if variable.id in candidates:
                found[variable.id] = candidates[variable.id]
    return found


def _literal_constraint(constraint: Type) -> bool:
    """A constraint of a type variable over names: string literals (or a union of them)."""
    return names_of(constraint).values is not None


def _relations_of(typ: Type, variables: dict[TypeVarId, TypeVarType]) -> Relations | None:
    """The relations among a type's union members, None if a name variable is used
    where the check cannot follow it (nested deeper, or outside a relation slot)."""
    relations: list[tuple[str, Instance]] = []
    for item in _items(typ):
        related = relation_of(item) if isinstance(item, Instance) else None
        if related is None:
            if _uses(item, variables):
                return None
            continue
        if any(
            _uses(arg, variables) and not isinstance(get_proper_type(arg), TypeVarType)
            for arg in related[1].args
        ):
            return None
        relations.append(related)
    return tuple(relations)


def _formal(
    index: int, name: str | None, typ: Type, variables: dict[TypeVarId, TypeVarType]
) -> Formal | bool | None:
    """The formal of a parameter; None if it holds no relation; False if the check
    cannot follow its name variables (then the whole call is left to mypy)."""
    proper = get_proper_type(typ)
    if isinstance(proper, TypeVarType) and proper.id in variables:
        return Formal(index, name, variable=proper)
    relations: list[tuple[str, Instance]] = []
    holders: list[Holder] = []
    for item in _items(proper):
        if isinstance(item, Instance) and relation_of(item) is not None:
            direct = _relations_of(item, variables)
            if direct is None:
                return False
            relations.extend(direct)
            continue
        held = held_types(item) if isinstance(item, (Instance, TupleType)) else None
        if held is None:
            if _uses(item, variables):
                return False
            continue
        kind, types = held
        if isinstance(item, Instance) and _uses(item, variables):
            # a name variable outside the held part (a mapping's key, a generator's
            # send type) is one the check cannot follow
            others = item.args[:1] if kind == "value" and len(item.args) == 2 else item.args
            if len(item.args) != 1 and any(_uses(a, variables) for a in others):
                return False
        items = [_relations_of(t, variables) for t in types]
        if any(i is None for i in items):
            return False
        if any(_checks(related, variables) for i in items for related in i or ()):
            holders.append(Holder(kind, tuple(i or () for i in items)))
    if not relations and not holders:
        return None
    return Formal(index, name, relations=tuple(relations), holders=tuple(holders))


def _checks(related: tuple[str, Instance], variables: dict[TypeVarId, TypeVarType]) -> bool:
    """Some slot of the relation states a name: a literal, or a name variable."""
    return any(
        names_of(arg).atoms() is not None or _uses(arg, variables) for arg in related[1].args
    )


def _positional_only_name(signature: CallableType, index: int) -> str | None:
    """The name a positional-only parameter has in its definition (mypy's signature
    names it None): messages say "argument 'p'", as the runtime does."""
    definition = signature.definition
    if isinstance(definition, Decorator):  # @classmethod, @staticmethod, ...
        definition = definition.func
    if not isinstance(definition, FuncItem):
        return None
    # a bound method's signature has lost the definition's first parameter (self, cls)
    offset = len(definition.arguments) - len(signature.arg_names)
    if offset not in (0, 1) or not 0 <= index + offset < len(definition.arguments):
        return None
    return definition.arguments[index + offset].variable.name


def plan_of(label: str, signature: CallableType) -> Plan | None:
    """The plan of a call of ``signature``, or None to leave the call to mypy."""
    variables = _name_variables(signature)
    formals: list[Formal] = []
    for index, typ in enumerate(signature.arg_types):
        name = signature.arg_names[index]
        shown = name if name is not None else _positional_only_name(signature, index)
        formal = _formal(index, shown, typ, variables)
        if formal is False:
            return None
        if isinstance(formal, Formal):
            kind = signature.arg_kinds[index]
            formals.append(
                replace(
                    formal,
                    star=kind == ARG_STAR,
                    star2=kind == ARG_STAR2,
                    positional_only=name is None and shown is not None,
                )
            )
    if not formals:
        return None
    return Plan(label, signature, tuple(formals), frozenset(variables))


def _uses(typ: Type, variables: dict[TypeVarId, TypeVarType]) -> bool:
    return any(v.id in variables for v in get_all_type_vars(typ))


# --------------------------------------------------------------------------
# The call.
# --------------------------------------------------------------------------


@dataclass
class _Bound:
    names: Names
    ref: CallRef


@dataclass
class _Call:
    """The state of one checked call: bindings and what was reported."""

    plan: Plan
    ctx: FunctionContext | MethodContext
    bindings: dict[TypeVarId, _Bound] = field(default_factory=dict)
    slots: dict[tuple[TypeVarId, str | None], _Bound] = field(default_factory=dict)
    reported: set[str] = field(default_factory=set)
    #: a trial (for a hint): count what is broken, report nothing
    quiet: bool = False
    broken: int = 0
    #: equalities left to run time (a name not known statically)
    unknown: int = 0
    #: the names given in slots annotated with a role, by role (as a name variable's)
    roles: dict[str, _Bound] = field(default_factory=dict)
    role_slots: dict[tuple[str, str | None], _Bound] = field(default_factory=dict)

    def fail(self, message: str, context: Context, code: str) -> None:
        if message not in self.reported:
            self.reported.add(message)
            if not self.quiet:
                self.ctx.api.fail(message, context, code=ERROR_CODES[code])

    def compare(
        self, given: Names, given_ref: CallRef, expected: Names, expected_ref: CallRef, at: Context
    ) -> None:
        label = self.plan.label
        if names_differ(given, expected):
            self.broken += 1
            message = format_call_violation(
                label, given_ref, expected_ref, expected.shown(), given.shown()
            )
            self.fail(message, at, call_family(given_ref, expected_ref))
            self.union_note(given, expected, at)
        elif unknown(given, expected):  # str, Any, or a role against a literal
            self.unknown += 1
            side = unknown_side(given, expected)
            self.unchecked(format_call_unchecked(label, given_ref, expected_ref, side.shown()), at)

    def unchecked(self, message: str, at: Context) -> None:
        if message not in self.reported and not self.quiet:
            self.reported.add(message)
            message = distinct_unchecked(self.ctx.api, message, at, self.ctx.context)
            self.ctx.api.fail(message, at, code=UNCHECKED)

    def union_note(self, given: Names, expected: Names, at: Context) -> None:
        """A union of literals on both sides: say how to relate the two slots."""
        values = given.values
        if values is None or len(values) < 2 or values != expected.values or self.quiet:
            return
        members = ", ".join(f"Literal[{quote(value)}]" for value in sorted(values))
        note = UNION_NOTE.format(names=given.shown(), members=members)
        if note not in self.reported:
            self.reported.add(note)
            _note(self.ctx, note, at)

    def observe(self, variable: TypeVarType, given: Names, ref: CallRef, at: Context) -> None:
        """A name typed by a name variable: the first one binds it, the others must equal
        it (the first in the same slot, if any: a body is compared with a body). A
        constrained variable takes only one of its constraints."""
        if variable.values and not self.constrained(variable, given, ref, at):
            return
        key = (variable.id, ref[2])
        same_slot = self.slots.setdefault(key, _Bound(given, ref))
        first = self.bindings.get(variable.id)
        if first is None or not is_name(first.names):
            self.bindings[variable.id] = _Bound(given, ref)
            if first is None:
                return
        reference = same_slot if same_slot.ref != ref and is_name(same_slot.names) else first
        if ref[2] is None and reference.ref[2] is None:
            # two bare names (``link(child: C, parent: C)``): no slot, no geometric
            # claim; differing, the variable is any name, as mypy's join says
            if names_differ(given, reference.names):
                self.bindings[variable.id] = _Bound(Names(None, variable.upper_bound), ref)
            return
        self.compare(given, ref, reference.names, reference.ref, at)

    def constrained(self, variable: TypeVarType, given: Names, ref: CallRef, at: Context) -> bool:
        """A known name fits one constraint of ``variable`` (else report it, no binding)."""
        if given.values is None:
            return True
        allowed = [names_of(value).values or frozenset() for value in variable.values]
        if any(given.values <= names for names in allowed):
            return True
        choices = frozenset().union(*allowed)
        self.broken += 1
        declared = ref._replace(role="parameter")
        message = format_call_violation(
            self.plan.label, ref, declared, one_of(choices), given.shown()
        )
        self.fail(message, at, call_family(ref, declared))
        if len(given.values) > 1 and given.values <= choices and not self.quiet:
            _note(self.ctx, CONSTRAINED_NOTE.format(names=given.shown(), name=variable.name), at)
        return False

    def declared(self, given: Names, ref: CallRef, declared: Type, at: Context) -> None:
        """A slot annotated with a literal or a role (or a type variable of the caller's
        scope)."""
        expected = names_of(declared)
        allowed = expected.atoms()
        if allowed is not None:
            if _allows(allowed, given):
                self.role_slot(expected, given, ref, at)
                return  # a name the annotation allows
        elif variable_of(expected) is None:
            return  # str, Any: the annotation says nothing
        self.compare(given, ref, expected, ref._replace(role="parameter"), at)
        if unknown(given, expected):  # a literal or str where a role is annotated
            self.role_slot(expected, given, ref, at)

    def role_slot(self, expected: Names, given: Names, ref: CallRef, at: Context) -> None:
        """A slot annotated with one role is also a name variable, as ``@geotypes.checked``
        sees it: the names given in the slots of one role must be equal (the first one in
        the same slot, if any), so two different literals there are refused statically
        too, in the runtime's words."""
        if len(expected.roles) != 1 or expected.literals:
            return
        key = next(iter(expected.roles)).fullname
        same_slot = self.role_slots.setdefault((key, ref[2]), _Bound(given, ref))
        first = self.roles.get(key)
        if first is None or not is_name(first.names):
            self.roles[key] = _Bound(given, ref)
            if first is None:
                return
        reference = same_slot if same_slot.ref != ref and is_name(same_slot.names) else first
        if names_differ(given, reference.names):
            self.compare(given, ref, reference.names, reference.ref, at)

    def argument(self, formal: Formal, actual: Type, at: Expression) -> None:
        name = formal.name
        if formal.variable is not None:
            self.observe(formal.variable, names_of(actual), CallRef("argument", name, None), at)
            return
        if self.relation(formal.relations, actual, CallRef("argument", name, None), at):
            return
        for holder in formal.holders:
            held = elements(holder, actual, at, self.ctx)
            if held is None:
                continue
            if isinstance(held, str):
                what = None if held is SPLAT else held
                self.unchecked(format_elements_unchecked(self.plan.label, name, what), at)
                return
            for nth, (relations, element, typ, where) in enumerate(held):
                ref = CallRef("argument", name, None, element, nth)
                self.relation(relations, typ, ref, where)
            return

    def relation(self, relations: Relations, actual: Type, ref: CallRef, at: Context) -> bool:
        """Check the slots of a relation against the parameter's; False if not one."""
        found = False
        for relation, given_slots in _relation_views(actual, relations):
            found = True
            slots = RELATIONS[relation].slots
            declared_slots = dict(relations)[relation].args
            for slot, declared, given_type in zip(slots, declared_slots, given_slots, strict=True):
                given = names_of(given_type)
                slot_ref = ref._replace(slot=slot)
                variable = get_proper_type(declared)
                if isinstance(variable, TypeVarType) and variable.id in self.plan.variables:
                    self.observe(variable, given, slot_ref, at)
                else:
                    self.declared(given, slot_ref, declared, at)
        return found

    def result(self, default: Type) -> Type:
        env: dict[TypeVarId, Type] = {}
        for variable in self.plan.variables:
            bound = self.bindings.get(variable)
            env[variable] = _result_name(bound.names) if bound else AnyType(TypeOfAny.special_form)
        return expand_type(default, env)


def _allows(allowed: tuple[frozenset[str], frozenset[Role]], given: Names) -> bool:
    """Every name ``given`` may hold is one the annotation allows: one of its literals,
    one of its roles, or a role derived from one of them (as mypy's subtyping says)."""
    atoms = given.atoms()
    if atoms is None:
        return False
    literals, roles = atoms
    return literals <= allowed[0] and all(
        any(role.fullname == want.fullname or want.fullname in role.lineage for want in allowed[1])
        for role in roles
    )


#: Both slots hold the same union: each member is checked against each other member.
UNION_NOTE = (
    "hint: {names} is a union, so the two slots may hold different members; to say "
    'they hold the same one, use a constrained type variable (Name = TypeVar("Name", '
    "{members})) or a generic function"
)

#: A union given where a constrained variable takes one constraint at a time.
CONSTRAINED_NOTE = (
    "hint: {names} is a union, and {name} takes one of its constraints at a time; make "
    "the caller generic over {name} too, or narrow the name first (if name == ...)"
)


def _relation_views(actual: Type, relations: Relations) -> Iterator[tuple[str, tuple[Type, ...]]]:
    """The actual argument as the relations the parameter allows (each union member)."""
    for item in _items(actual):
        if not isinstance(item, Instance):
            continue  # Any, None, a wrong kind (mypy reports it)
        for relation, _ in relations:
            target = f"{PACKAGE}.{relation}"
            base = next((b for b in item.type.mro if b.fullname == target), None)
            if base is not None:
                yield relation, tuple(map_instance_to_supertype(item, base).args)
                break


def checked_call(plan: Plan, ctx: FunctionContext | MethodContext) -> Type:
    """The function or method hook: check every equality, return the bound result."""
    call = _check(_Call(plan, ctx), ctx)
    if call.broken:
        for formal, expr, inverted in _inverses(plan, ctx):
            trial = _check(_Call(plan, ctx, quiet=True), ctx, {id(expr): inverted})
            # (an inverse that only trades broken names for unknown ones, a role against a
            # literal, is no fit to suggest)
            if not trial.broken and trial.unknown <= call.unknown:
                _note(ctx, inverse_hint(plan.label, f"the argument {formal.name!r}"), expr)
    return call.result(ctx.default_return_type)


def _check(
    call: _Call, ctx: FunctionContext | MethodContext, replaced: dict[int, Type] | None = None
) -> _Call:
    """Check every argument of the call (``replaced``: a trial type for an argument)."""
    for formal in call.plan.formals:
        if formal.index >= len(ctx.arg_types):
            continue
        for actual, expr in _actuals(formal, ctx):
            if replaced is not None:
                actual = replaced.get(id(expr), actual)
            call.argument(formal, actual, expr)
    return call


def _actuals(
    formal: Formal, ctx: FunctionContext | MethodContext
) -> Iterator[tuple[Type, Expression]]:
    """The actual arguments of a parameter, a splat spread: ``*xs`` gives the item that
    lands in this parameter (each item, for a ``*args`` parameter), ``**kw`` the value
    of its key (an item that cannot be told is Any, an unknown name)."""
    index = formal.index
    kinds = ctx.arg_kinds[index] if index < len(ctx.arg_kinds) else []
    for position, (actual, expr) in enumerate(
        zip(ctx.arg_types[index], ctx.args[index], strict=False)
    ):
        kind = kinds[position] if position < len(kinds) else ARG_POS
        if kind == ARG_STAR:
            proper = get_proper_type(actual)
            if formal.star and isinstance(proper, TupleType):
                for item in proper.items:
                    yield item, expr
                continue
            # the items of one splat fill consecutive parameters: this one's is the n-th
            nth = sum(1 for earlier in ctx.args[:index] for e in earlier if e is expr)
            yield star_item(actual, nth, ctx.api), expr
        elif (
            kind == ARG_STAR2
            and formal.name is not None
            and not (formal.star2 or formal.positional_only)
        ):
            yield star2_item(actual, formal.name, ctx.api), expr
        elif kind == ARG_STAR2:
            yield star2_item(actual, "", ctx.api), expr
        else:
            yield actual, expr


def _inverses(
    plan: Plan, ctx: FunctionContext | MethodContext
) -> Iterator[tuple[Formal, Expression, Type]]:
    """Each relation argument (alone for its parameter) as the type of its inverse."""
    for formal in plan.formals:
        if not formal.relations or formal.index >= len(ctx.arg_types):
            continue
        if len(ctx.arg_types[formal.index]) != 1:
            continue
        actual = get_proper_type(ctx.arg_types[formal.index][0])
        related = relation_of(actual) if isinstance(actual, Instance) else None
        if related is None:
            continue
        relation, mapped = related
        # the inverse's slots, each as the index of the slot of the relation it comes from
        order = inverse_names(relation, tuple(str(i) for i in range(len(mapped.args))))
        if order is None:
            continue
        args = [mapped.args[int(i)] for i in order]
        yield formal, ctx.args[formal.index][0], mapped.copy_modified(args=args)


def overloaded_call(
    plans: list[Plan], others: list[CallableType], ctx: FunctionContext | MethodContext
) -> Type:
    """A call of an overloaded function whose items of this shape are ``plans``: the
    first item the names fit gives the result; if none fits, the first is reported
    (as mypy reports the first plausible item when none matches).

    mypy tries the items one by one and takes the first that reports no error; the
    result hook tells the item it tries by its return type (the very object) and
    checks that one; this is the fallback where it cannot (an item generic in other
    type variables), deciding for every item alike.
    """
    fits = [
        (plan, call)
        for plan in plans
        if not (call := _quiet(plan, ctx)).broken and _accepts(plan.loosened(), ctx)
    ]
    if fits:
        plan, call = fits[0]
        if call.unknown and len(fits) > 1:
            # names unknown statically choose no item: Any, as mypy says of an Any argument
            return AnyType(TypeOfAny.special_form)
        env: dict[TypeVarId, Type] = {
            v.id: AnyType(TypeOfAny.special_form) for v in plan.signature.variables
        }
        for variable, bound in call.bindings.items():
            env[variable] = _result_name(bound.names)
        return expand_type(plan.signature.ret_type, env)
    if any(_accepts(other, ctx) for other in others):
        return ctx.default_return_type  # an item without relations takes the call
    return checked_call(plans[0], ctx)


def _ambiguous(current: Plan, plans: list[Plan], ctx: FunctionContext | MethodContext) -> bool:
    """Names unknown statically let this item and another fit: they choose no item
    (``Any``, as mypy says of an ``Any`` argument that fits several items)."""
    call = _quiet(current, ctx)
    if call.broken or not call.unknown:
        return False
    return any(
        not _quiet(plan, ctx).broken and _accepts(plan.loosened(), ctx)
        for plan in plans
        if plan is not current
    )


def _accepts(signature: CallableType, ctx: FunctionContext | MethodContext) -> bool:
    """mypy would accept the call's arguments for this item (their types, plainly)."""
    for formal, actuals in zip(signature.arg_types, ctx.arg_types, strict=False):
        if any(not is_subtype(actual, formal) for actual in actuals):
            return False
    return True


def _quiet(plan: Plan, ctx: FunctionContext | MethodContext) -> _Call:
    return _check(_Call(plan, ctx, quiet=True), ctx)


def _note(ctx: FunctionContext | MethodContext, message: str, context: Context) -> None:
    """A note beside an error; the checker has ``note`` though its interface does not."""
    if isinstance(ctx.api, TypeChecker):
        ctx.api.note(message, context)


def _result_name(names: Names) -> Type:
    """The type a name variable takes in the result: its argument's, but a plain ``str``
    is an unknown name (``Any``), as in a constructor's result, so that the result is
    accepted where literal names are annotated (a return, an assignment); a union of
    inferred literals (a loop over ``Final`` names) stays literal when stored."""
    proper = get_proper_type(names.type)
    if isinstance(proper, Instance) and proper.type.fullname == "builtins.str":
        return unknown_name()
    return kept_literals(names.type) if names.atoms() is not None else names.type


def unbound_result(plan: Plan, ctx: FunctionContext | MethodContext) -> Type:
    """The fallback result: the name variables as Any (never a free type variable)."""
    env: dict[TypeVarId, Type] = dict.fromkeys(plan.variables, AnyType(TypeOfAny.from_error))
    return expand_type(ctx.default_return_type, env)


# --------------------------------------------------------------------------
# The hooks, and which callees get them.
# --------------------------------------------------------------------------

#: Modules whose functions never take geotypes relations: no look-up for their calls.
_FOREIGN = frozenset(
    {"builtins", "typing", "typing_extensions", "abc", "collections", "numpy", "mypy", "os"}
)


#: The decision for a callee that can never take relations (a builtin, a short name).
_NEVER = object()


class Guard(Protocol):
    """``_plugin._guarded``: a hook that reports ``geo-plugin`` instead of crashing."""

    def __call__(
        self, hook: Callable[[_Ctx], _R], fallback: Callable[[_Ctx], _R], what: str
    ) -> Callable[[_Ctx], _R]: ...


class UserFunctions:
    """The plugin's part for user functions: a cached decision per callee, and the hooks.

    mypy asks for hooks at every call, so the decision (does the callee's declared
    signature mention a relation?) is made once per callee and cached; under the
    daemon the cache also keys on the signature object, which an edit replaces.
    Between the signature hook and the result hook of one call, the plan of the
    call is kept by its call expression.
    """

    def __init__(self, plugin: Plugin, options: Options, guard: Guard) -> None:
        self.plugin = plugin
        self.revalidate = bool(options.fine_grained_incremental)
        self.guard = guard
        self.decisions: dict[str, tuple[object, str | None]] = {}
        #: per call: the plan of each signature mypy checks it against (an overload's
        #: items), by the item's definition
        self.plans: dict[
            int, tuple[Context, list[tuple[object, Plan | CallableType, CallableType]]]
        ] = {}
        # the hooks depend on the label only (the plan is made at each call)
        self.signature_hooks: dict[
            str, Callable[[FunctionSigContext | MethodSigContext], CallableType]
        ] = {}
        self.result_hooks: dict[str, Callable[[FunctionContext | MethodContext], Type]] = {}

    def label(self, fullname: str) -> str | None:
        """The label of a user's function whose signature mentions relations, else None."""
        cached = self.decisions.get(fullname)
        if cached is not None and (not self.revalidate or cached[0] is _NEVER):
            return cached[1]
        try:
            return self._label(fullname, cached)
        except Exception:  # never crash mypy: the call is then left to mypy alone
            return None

    def _label(self, fullname: str, cached: tuple[object, str | None] | None) -> str | None:
        module, dot, rest = fullname.partition(".")
        if (
            not dot
            or module in _FOREIGN
            or (module == PACKAGE and rest.partition(".")[0] in RELATIONS)
        ):
            self.decisions[fullname] = (_NEVER, None)
            return None
        symbol = self._lookup(fullname)
        signature = declared_signature(symbol)
        if cached is not None and cached[0] is signature:
            return cached[1]
        label = None
        items = signature.items if isinstance(signature, Overloaded) else [signature]
        if any(item is not None and mentions_relations(item) for item in items) or (
            isinstance(symbol, TypeInfo) and signature is not None and class_name_variables(symbol)
        ):
            label = label_of(symbol, fullname)
        self.decisions[fullname] = (signature, label)
        return label

    def _lookup(self, fullname: str) -> SymbolNode | None:
        """The function, method or class a call names; a method inherited by a
        subclass is found in the subclass's MRO (``TableArm.reach`` is ``Arm.reach``)."""
        node = self.plugin.lookup_fully_qualified(fullname)
        if node is not None:
            return node.node
        owner, _, method = fullname.rpartition(".")
        cls = self.plugin.lookup_fully_qualified(owner) if owner else None
        if cls is not None and isinstance(cls.node, TypeInfo):
            inherited = cls.node.get(method)
            return inherited.node if inherited is not None else None
        return None

    def signature_hook(
        self, fullname: str
    ) -> Callable[[FunctionSigContext | MethodSigContext], CallableType] | None:
        if fullname == CACHE_CALL:
            return self.guard(self._cached_signature, _default_signature, "a cached function")
        label = self.label(fullname)
        if label is None:
            return None
        hook = self.signature_hooks.get(label)
        if hook is None:
            hook = self.signature_hooks[label] = self._signature_hook(label)
        return hook

    def _signature_hook(
        self, label: str
    ) -> Callable[[FunctionSigContext | MethodSigContext], CallableType]:

        def loosen(ctx: FunctionSigContext | MethodSigContext) -> CallableType:
            signature = ctx.default_signature
            plan = plan_of(label, signature)
            if len(self.plans) > 100_000:  # the daemon's long life: forget old calls
                self.plans.clear()
            # an overload's items come one by one; the same item again starts anew
            entry = self.plans.get(id(ctx.context))
            definition = signature.definition
            if (
                entry is None
                or entry[0] is not ctx.context
                or definition is None
                or any(seen is definition for seen, _, _ in entry[1])
            ):
                entry = self.plans[id(ctx.context)] = (ctx.context, [])
            checked = signature if plan is None else plan.loosened()
            entry[1].append((definition, signature if plan is None else plan, checked))
            return checked

        return self.guard(loosen, _default_signature, label)

    def _plans(
        self, ctx: FunctionContext | MethodContext
    ) -> tuple[list[Plan], list[CallableType], Plan | CallableType | None]:
        """The plans of the call whose parameters are those of the callee mypy checks
        now, the items of that shape without relations (an overload's others), and the
        item mypy checks now if it can be told (by its return type, the very object)."""
        entry = self.plans.get(id(ctx.context))
        if entry is None or entry[0] is not ctx.context:
            return [], [], None
        names = list(ctx.callee_arg_names)
        plans: list[Plan] = []
        others: list[CallableType] = []
        current: Plan | CallableType | None = None
        for _, item, checked in entry[1]:
            if list(checked.arg_names) != names or len(checked.arg_types) != len(ctx.arg_types):
                continue
            if isinstance(item, Plan):
                plans.append(item)
            else:
                others.append(item)
            if checked.ret_type is ctx.default_return_type and current is None:
                current = item
        return plans, others, current

    def _cached(self, context: Context) -> tuple[str, CallableType] | None:
        """The label and declared signature of the cached function a call calls, if it
        mentions relations."""
        node = cached_function(context)
        signature = declared_signature(node)
        if node is None or not isinstance(signature, CallableType):
            return None
        if not mentions_relations(signature):
            return None
        return label_of(node, node.fullname), signature

    def _cached_signature(self, ctx: FunctionSigContext | MethodSigContext) -> CallableType:
        """A cached function's call: the function's own signature, loosened as its call."""
        cached = self._cached(ctx.context)
        if cached is None:
            return ctx.default_signature
        label, signature = cached
        hook = self.signature_hooks.get(label)
        if hook is None:
            hook = self.signature_hooks[label] = self._signature_hook(label)
        return hook(ctx._replace(default_signature=signature))

    def _cached_result(self, ctx: FunctionContext | MethodContext) -> Type:
        cached = self._cached(ctx.context)
        if cached is None:
            return ctx.default_return_type
        label = cached[0]
        hook = self.result_hooks.get(label)
        if hook is None:
            hook = self.result_hooks[label] = self._result_hook(label)
        return hook(ctx)

    def result_hook(
        self, fullname: str
    ) -> Callable[[FunctionContext | MethodContext], Type] | None:
        if fullname == CACHE_CALL:
            return self.guard(self._cached_result, _default_return, "a cached function")
        label = self.label(fullname)
        if label is None:
            return None
        hook = self.result_hooks.get(label)
        if hook is None:
            hook = self.result_hooks[label] = self._result_hook(label)
        return hook

    def _result_hook(self, label: str) -> Callable[[FunctionContext | MethodContext], Type]:

        def check(ctx: FunctionContext | MethodContext) -> Type:
            plans, others, current = self._plans(ctx)
            if isinstance(current, Plan):
                if len(plans) > 1 and _ambiguous(current, plans, ctx):
                    return AnyType(TypeOfAny.special_form)
                return checked_call(current, ctx)  # the item mypy checks now: its verdict
            if current is not None:
                return ctx.default_return_type  # an item without relations
            if len(plans) > 1 or (plans and others):
                return overloaded_call(plans, others, ctx)
            return checked_call(plans[0], ctx) if plans else ctx.default_return_type

        def fallback(ctx: FunctionContext | MethodContext) -> Type:
            plans, _, _ = self._plans(ctx)
            return unbound_result(plans[0], ctx) if plans else ctx.default_return_type

        return self.guard(check, fallback, label)


def _default_signature(ctx: FunctionSigContext | MethodSigContext) -> CallableType:
    return ctx.default_signature


def _default_return(ctx: FunctionContext | MethodContext) -> Type:
    return ctx.default_return_type
