"""``@geotypes.checked``: a user's function checked at run time as the plugin checks it.

A function whose parameters are annotated with relations (``PoseCoord[C, ...]``,
literal names or type variables) or bare names (``child: C``) states equalities,
which the mypy plugin checks at each call (``geotypes_mypy._functions``). The
decorator checks the same equalities on the names of the actual arguments, and
the names of the result against the return annotation, and raises
``SemanticError`` with the plugin's message and code for the first broken one:
a slot annotated with a literal must hold that name; every slot or bare name
typed by one type variable must hold the first name seen (parameters in order,
then slots in order). Two bare names alone make no geometric claim: differing,
the variable then binds to the next name seen. A constrained type variable
takes one of its constraints. Names annotated ``str`` or ``Any``, and arguments
of another kind (mypy reports those), are not checked.

A role (a ``typing.NewType`` over ``str``, third edition: ``BaseFrame``) in a slot
or as a bare name is checked like a name variable: every slot annotated with one
role in one call must carry the same string. The runtime never knows which role a
string stands for, so different roles are not required to differ (the plugin
refuses a role where another is annotated; the two verdicts then differ only if
the two roles are configured to the same string, or a role is annotated once).

Relations held one level down (``xs: list[PoseCoord[C, ...]]``, a ``Sequence``,
``Iterable``, ``tuple``, set or ``Mapping``) are checked element by element when
the argument is a collection (a sequence, a set, a mapping); an iterator or a
generator is never consumed, so it is not checked (the plugin's geo-unchecked).

The annotations are resolved once, at the first call (``typing.get_type_hints``),
so a call costs a look-up per relation slot on top of the call.
"""

from __future__ import annotations

import contextlib
import functools
import inspect
import sys
import types
import typing
from collections import abc
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any, TypeVar, Union, cast

from geotypes import _hints, rules
from geotypes._errors import SemanticError

__all__ = ["checked"]

_F = TypeVar("_F", bound=Callable[..., Any])

#: A name variable: a type variable, or a role (a ``NewType`` over ``str``).
_Variable = TypeVar | typing.NewType
#: A slot's annotation: the names it allows, a variable, or None (not checked).
_Pattern = frozenset[str] | _Variable | None


def _is_role(annotation: object) -> bool:
    """A ``typing.NewType`` over ``str`` (or over another role): a role."""
    while isinstance(annotation, typing.NewType):
        annotation = annotation.__supertype__
    return annotation is str


@dataclass(frozen=True)
class _Relation:
    """One relation an annotation allows: its class and a pattern per slot."""

    cls: type
    slots: tuple[str, ...]
    patterns: tuple[_Pattern, ...]


@dataclass(frozen=True)
class _Holder:
    """Relations a parameter holds one level down (as the plugin's ``Holder``):
    ``kind`` is ``"element"``, ``"value"`` or ``"tuple"`` (one entry per position)."""

    kind: str
    items: tuple[tuple[_Relation, ...], ...]

    def elements(self, value: object) -> Iterator[tuple[tuple[_Relation, ...], str | int, object]]:
        """The relations allowed, the element and the value of each element of
        ``value`` (none if it is no collection of this kind: never consumed)."""
        if self.kind == "tuple":
            if isinstance(value, tuple) and len(value) == len(self.items):
                for position, (relations, item) in enumerate(zip(self.items, value, strict=True)):
                    yield relations, position, item
            return
        (relations,) = self.items
        if self.kind == "value":
            if isinstance(value, abc.Mapping):
                for item in value.values():
                    yield relations, "value", item
        elif isinstance(value, (abc.Sequence, abc.Set)) and not isinstance(value, (str, bytes)):
            for item in value:
                yield relations, "element", item


@dataclass(frozen=True)
class _Formal:
    """A parameter: a bare name (``child: C``), relations (a union's members), or
    relations held in a container (``xs: list[PoseCoord[C, ...]]``)."""

    name: str
    kind: inspect._ParameterKind
    variable: _Variable | None
    relations: tuple[_Relation, ...]
    holders: tuple[_Holder, ...] = ()


def _union_members(annotation: object) -> tuple[object, ...]:
    origin = typing.get_origin(annotation)
    if origin is Union or origin is types.UnionType:
        return tuple(m for arg in typing.get_args(annotation) for m in _union_members(arg))
    return (annotation,)


def _literal_names(annotation: object) -> frozenset[str] | None:
    """The names of a ``Literal`` (or a union of them), None if not all string literals."""
    names: set[str] = set()
    for member in _union_members(annotation):
        if typing.get_origin(member) is not typing.Literal:
            return None
        for value in typing.get_args(member):
            if not isinstance(value, str):
                return None
            names.add(value)
    return frozenset(names)


def _pattern(annotation: object, variables: frozenset[TypeVar]) -> _Pattern:
    if isinstance(annotation, TypeVar):
        return annotation if annotation in variables else None
    if isinstance(annotation, typing.NewType) and _is_role(annotation):
        return annotation  # a role: like a name variable
    return _literal_names(annotation)


def _relations(annotation: object) -> Iterator[tuple[type, tuple[str, ...], tuple[object, ...]]]:
    """The relation members of an annotation, with their slots and slot annotations."""
    from geotypes._relation import Relation

    for member in _union_members(annotation):
        origin = typing.get_origin(member) or member
        if isinstance(origin, type) and issubclass(origin, Relation) and origin is not Relation:
            row = getattr(origin, "_row", None)
            args = typing.get_args(member)
            if row is not None and len(args) == len(row.slots):
                yield origin, row.slots, args


def _held(annotation: object) -> tuple[str, tuple[object, ...]] | None:
    """What a container annotation holds, as the plugin's ``held_types``: ``("value",
    (V,))``, ``("element", (X,))``, or ``("tuple", (X, Y))`` for a fixed tuple."""
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if not isinstance(origin, type) or not args:
        return None
    if origin is tuple:
        if len(args) == 2 and args[1] is Ellipsis:
            return "element", args[:1]
        return "tuple", args
    if issubclass(origin, abc.Mapping):
        return ("value", args[1:]) if len(args) == 2 else None
    if issubclass(origin, abc.Iterable) and not issubclass(origin, (str, bytes)):
        return ("element", args) if len(args) == 1 else None
    return None


def _held_relations(annotation: object) -> Iterator[object]:
    """The annotation's union members and, one level down, its containers' items."""
    for member in _union_members(annotation):
        yield member
        held = _held(member)
        if held is not None:
            for item in held[1]:
                yield from _union_members(item)


def _constraints(variable: TypeVar) -> tuple[frozenset[str], ...] | None:
    """The names each constraint of a constrained variable allows (None if not all
    literal names; () if unconstrained)."""
    found = tuple(_literal_names(c) for c in variable.__constraints__)
    return None if any(names is None for names in found) else found  # type: ignore[return-value]


def _name_variables(annotations: Iterable[object]) -> frozenset[TypeVar]:
    """The type variables in relation slots (constrained ones only to literal names)."""
    found: set[TypeVar] = set()
    for annotation in annotations:
        for member in _held_relations(annotation):
            for _, _, args in _relations(member):
                found.update(
                    a for a in args if isinstance(a, TypeVar) and _constraints(a) is not None
                )
    return frozenset(found)


def _mentions(annotation: object, variables: frozenset[TypeVar]) -> bool:
    if isinstance(annotation, TypeVar):
        return annotation in variables
    return any(_mentions(arg, variables) for arg in typing.get_args(annotation))


def _follows(annotation: object, variables: frozenset[TypeVar]) -> bool:
    """Name variables only where the checks follow them (as the plugin requires)."""
    if isinstance(annotation, TypeVar):
        return True
    for member in _union_members(annotation):
        held = _held(member) if next(_relations(member), None) is None else None
        items = held[1] if held is not None else (member,)
        for item in (m for i in items for m in _union_members(i)):
            relation = next(_relations(item), None)
            if relation is None:
                if _mentions(item, variables):
                    return False
            elif any(not isinstance(a, TypeVar) and _mentions(a, variables) for a in relation[2]):
                return False
    return True


def label_of(function: Callable[..., Any]) -> str:
    """The function as messages name it: its ``__qualname__`` without enclosing functions."""
    qualname = getattr(function, "__qualname__", getattr(function, "__name__", repr(function)))
    return str(qualname).rpartition("<locals>.")[2]


class _Call:
    """The names of one call: the type variables bound so far, and where from."""

    __slots__ = ("bindings", "fixed", "label", "slots")

    def __init__(self, label: str, fixed: dict[TypeVar, str] | None = None) -> None:
        self.label = label
        #: the class's type variables the instance bound (a literal of the signature)
        self.fixed = fixed or {}
        self.bindings: dict[_Variable, tuple[str | None, rules.CallRef]] = {}
        self.slots: dict[tuple[_Variable, str | None], tuple[str, rules.CallRef]] = {}

    def bound(self) -> dict[TypeVar, str]:
        """The names the call bound its type variables to."""
        return {
            v: name
            for v, (name, _) in self.bindings.items()
            if name is not None and isinstance(v, TypeVar)
        }

    def fail(self, given: rules.CallRef, expected: rules.CallRef, want: str, got: str) -> None:
        raise SemanticError(
            rules.format_call_violation(self.label, given, expected, want, got),
            code=rules.call_family(given, expected),
            operation=self.label,
        )

    def observe(self, variable: _Variable, name: str, ref: rules.CallRef) -> None:
        """The first name binds the variable, the others must equal it (the first in
        the same slot, if any), as the plugin's ``_Call.observe``; a constrained
        variable takes only a name one of its constraints allows."""
        if isinstance(variable, TypeVar) and variable.__constraints__:
            allowed = frozenset().union(*(_constraints(variable) or ()))
            if name not in allowed:
                self.fail(
                    ref, ref._replace(role="parameter"), rules.one_of(allowed), rules.quote(name)
                )
        same_slot = self.slots.setdefault((variable, ref[2]), (name, ref))
        want, source = self.bindings.get(variable, (None, ref))
        if want is None:  # the first name seen (or the first after two bare names)
            self.bindings[variable] = (name, ref)
            return
        if same_slot[1] != ref:
            want, source = same_slot
        if ref[2] is None and source[2] is None:
            if name != want:  # two bare names: no claim; the variable is any name
                self.bindings[variable] = (None, ref)
            return
        if name != want:
            self.fail(ref, source, rules.quote(want), rules.quote(name))

    def slot(
        self, pattern: _Pattern, name: str, ref: rules.CallRef, declared: rules.CallRef
    ) -> None:
        if isinstance(pattern, TypeVar) and pattern in self.fixed:
            if name != self.fixed[pattern]:
                self.fail(ref, declared, rules.quote(self.fixed[pattern]), rules.quote(name))
        elif isinstance(pattern, (TypeVar, typing.NewType)):
            self.observe(pattern, name, ref)
        elif pattern is not None and name not in pattern:
            shown = " | ".join(rules.quote(n) for n in sorted(pattern))
            self.fail(ref, declared, shown, rules.quote(name))

    def relation(
        self,
        relations: tuple[_Relation, ...],
        value: object,
        ref: rules.CallRef,
        names: tuple[str, ...] | None = None,
    ) -> bool:
        """Check a relation's names (``names``: a trial's, in place of the value's);
        False if the value is none of the relations."""
        for relation in relations:
            if isinstance(value, relation.cls):
                if names is None:
                    names = value.names  # type: ignore[attr-defined]
                    assert names is not None
                declared = ref._replace(role="parameter" if ref.role == "argument" else "return")
                pairs = zip(relation.slots, relation.patterns, names, strict=True)
                for slot, pattern, given in pairs:
                    self.slot(pattern, given, ref._replace(slot=slot), declared._replace(slot=slot))
                return True
        return False

    def value(
        self, formal: _Formal, value: object, role: str, names: tuple[str, ...] | None = None
    ) -> None:
        """Check one value a parameter (or the result) received, or its elements."""
        ref = rules.CallRef(role, None if role == "result" else formal.name, None)
        if self.relation(formal.relations, value, ref, names):
            return
        for holder in formal.holders:
            for nth, (relations, element, item) in enumerate(holder.elements(value)):
                self.relation(relations, item, ref._replace(element=element, nth=nth))


#: What ``typing.get_type_hints`` reads; a compiled operation (``_accel``) is not one
#: and carries its generated method as ``__wrapped__``.
_ANNOTATED = (types.FunctionType, types.MethodType, types.ModuleType, type)


@dataclass(frozen=True)
class _Plan:
    """What the annotations of one function say about names."""

    label: str
    signature: inspect.Signature
    formals: tuple[_Formal, ...]
    result: _Formal | None
    #: the leading positional parameters, to bind a positional call without ``inspect``
    positional: tuple[str, ...] = ()
    #: the name variables, and the class a method is defined in (its ``__qualname__``)
    variables: frozenset[TypeVar] = frozenset()
    owner: str | None = None
    #: a name variable is constrained: every call takes the slow path
    constrained: bool = False
    #: per class of ``self``: the owner's name variables, and those its bases fix
    classes: dict[type, tuple[frozenset[TypeVar], dict[TypeVar, str]]] = field(
        default_factory=dict, compare=False
    )

    @classmethod
    def of(cls, function: Callable[..., Any]) -> _Plan:
        label = label_of(function)
        annotated: Any = function
        while not isinstance(annotated, _ANNOTATED) and hasattr(annotated, "__wrapped__"):
            annotated = annotated.__wrapped__  # a compiled operation: its Python method's
        try:
            hints = typing.get_type_hints(annotated)
        except Exception as error:
            raise TypeError(
                f"geotypes.checked: cannot resolve the annotations of {label}: {error}"
            ) from error
        variables = _name_variables(hints.values())
        signature = inspect.signature(function)
        parameters = [hints[p] for p in signature.parameters if p in hints]
        if not all(_follows(annotation, variables) for annotation in parameters):
            return cls(label, signature, (), None)  # left to mypy, as the plugin does
        formals = []
        for parameter in signature.parameters.values():
            formal = _formal(parameter.name, parameter.kind, hints.get(parameter.name), variables)
            if formal is not None:
                formals.append(formal)
        returned = hints.get("return")
        result = _formal("return", inspect.Parameter.POSITIONAL_ONLY, returned, variables)
        positional: list[str] = []
        for parameter in signature.parameters.values():
            if parameter.kind not in (parameter.POSITIONAL_ONLY, parameter.POSITIONAL_OR_KEYWORD):
                break
            positional.append(parameter.name)
        owner, dot, _ = getattr(function, "__qualname__", "").rpartition(".")
        method = dot and not owner.endswith("<locals>") and bool(positional)
        return cls(
            label,
            signature,
            tuple(formals),
            result,
            tuple(positional),
            variables,
            owner if method else None,
            any(v.__constraints__ for v in variables),
        )

    def class_names(self, instance: object) -> tuple[frozenset[TypeVar], dict[TypeVar, str]]:
        """A method's class-level name variables, and the names the instance binds them
        to (at its first checked call, usually ``__init__``, or by a base like
        ``Arm[Literal["base"]]``), as mypy types the instance."""
        cls = type(instance)
        known = self.classes.get(cls)
        if known is None:
            known = self.classes[cls] = _class_variables(cls, self.owner, self.variables)
        variables, fixed = known
        if not variables:
            return variables, fixed
        stored = getattr(instance, "__dict__", {}).get(_NAMES)
        if stored:
            fixed = {**fixed, **{v: n for v, n in stored.items() if v in variables}}
        return variables, fixed

    def remember(
        self,
        instance: object,
        variables: frozenset[TypeVar],
        fixed: dict[TypeVar, str],
        bound: Mapping[_Variable, str] | Mapping[TypeVar, str],
    ) -> None:
        """Store on the instance the names this call bound its class's variables to."""
        new = {v: bound[v] for v in variables if v not in fixed and v in bound}
        if new:
            with contextlib.suppress(TypeError):  # no __dict__ (slots): not remembered
                vars(instance).setdefault(_NAMES, {}).update(new)

    def bind(self, args: tuple[object, ...], kwargs: dict[str, object]) -> dict[str, object] | None:
        """The arguments by parameter name, or None if Python will reject the call."""
        if not kwargs and len(args) <= len(self.positional):
            return dict(zip(self.positional, args, strict=False))
        try:
            return dict(self.signature.bind(*args, **kwargs).arguments)
        except TypeError:
            return None  # the call itself raises Python's own TypeError

    def fits(
        self, arguments: dict[str, object], fixed: dict[TypeVar, str]
    ) -> dict[_Variable, str] | None:
        """The fast path: every literal allowed and every variable's names all equal (then
        no equality is broken); the names bound, or None to take the slow path."""
        if self.constrained:
            return None  # the slow path checks the constraints
        env: dict[_Variable, str] = dict(fixed.items()) if fixed else {}
        for formal in self.formals:
            if formal.name not in arguments or (fixed and formal.variable in fixed):
                continue
            for item in _items(formal, arguments[formal.name]):
                if not _fits(formal, item, env):
                    return None
        return env

    def result_fits(self, env: dict[_Variable, str], result: object) -> bool:
        assert self.result is not None
        return _fits(self.result, result, env)

    def check_arguments(self, arguments: dict[str, object], fixed: dict[TypeVar, str]) -> _Call:
        """The slow path: check in order, raise the first broken equality, with hints."""
        try:
            return self._check(arguments, fixed)
        except SemanticError as error:
            if sys.version_info >= (3, 11):  # the plugin's hints, as notes
                for name in self._inverses_that_fit(arguments, fixed):
                    error.add_note(_hints.inverse_hint(self.label, f"the argument {name!r}"))
            raise

    def _inverses_that_fit(
        self, arguments: dict[str, object], fixed: dict[TypeVar, str]
    ) -> Iterator[str]:
        """The relation arguments whose inverse would make the call fit."""
        for formal in self.formals:
            if formal.variable is not None or formal.name not in arguments:
                continue
            if formal.kind in (inspect.Parameter.VAR_POSITIONAL, inspect.Parameter.VAR_KEYWORD):
                continue
            value = arguments[formal.name]
            relation = next((r for r in formal.relations if isinstance(value, r.cls)), None)
            if relation is None:
                continue
            names: tuple[str, ...] = value.names  # type: ignore[attr-defined]
            inverted = _hints.inverse_names(relation.cls._row.name, names)  # type: ignore[attr-defined]
            if inverted is None:
                continue
            try:
                self._check(arguments, fixed, {formal.name: inverted})
            except SemanticError:
                continue
            yield formal.name

    def _check(
        self,
        arguments: dict[str, object],
        fixed: dict[TypeVar, str],
        trial: dict[str, tuple[str, ...]] | None = None,
    ) -> _Call:
        """Check the bound arguments (``trial``: names in place of an argument's)."""
        call = _Call(self.label, fixed)
        for formal in self.formals:
            if formal.name not in arguments or formal.variable in fixed:
                continue  # a default; a bare name the instance fixed (mypy's [arg-type])
            for item in _items(formal, arguments[formal.name]):
                if formal.variable is not None:
                    if isinstance(item, str):
                        ref = rules.CallRef("argument", formal.name, None)
                        call.observe(formal.variable, item, ref)
                else:
                    names = trial.get(formal.name) if trial is not None else None
                    call.value(formal, item, "argument", names)
        return call

    def check_result(self, call: _Call, result: object) -> None:
        formal = self.result
        assert formal is not None
        if formal.variable is not None:
            if isinstance(result, str) and formal.variable not in call.fixed:
                call.observe(formal.variable, result, rules.CallRef("result", None, None))
        else:
            call.value(formal, result, "result")


def _items(formal: _Formal, value: object) -> Iterable[object]:
    """The values a parameter received: each item of a ``*args`` or ``**kwargs``, else it."""
    if formal.kind is inspect.Parameter.VAR_POSITIONAL:
        return cast("tuple[object, ...]", value)
    if formal.kind is inspect.Parameter.VAR_KEYWORD:
        return cast("dict[str, object]", value).values()
    return (value,)


def _fits(formal: _Formal, value: object, env: dict[_Variable, str]) -> bool:
    if formal.variable is not None:
        if isinstance(value, str):
            return env.setdefault(formal.variable, value) == value
        return True
    for relation in formal.relations:
        if isinstance(value, relation.cls):
            return _names_fit(relation, value.names, env)  # type: ignore[attr-defined]
    for holder in formal.holders:
        for relations, _, item in holder.elements(value):
            held = next((r for r in relations if isinstance(item, r.cls)), None)
            if held is not None and not _names_fit(held, item.names, env):  # type: ignore[attr-defined]
                return False
    return True


def _names_fit(relation: _Relation, names: tuple[str, ...], env: dict[_Variable, str]) -> bool:
    for pattern, name in zip(relation.patterns, names, strict=True):
        if pattern is None:
            continue
        if isinstance(pattern, frozenset):
            if name not in pattern:
                return False
        elif env.setdefault(pattern, name) != name:
            return False
    return True


def _formal(
    name: str, kind: inspect._ParameterKind, annotation: object, variables: frozenset[TypeVar]
) -> _Formal | None:
    if annotation is None:
        return None
    if isinstance(annotation, TypeVar):
        if annotation in variables:
            return _Formal(name, kind, annotation, ())
        return None
    if isinstance(annotation, typing.NewType) and _is_role(annotation):
        return _Formal(name, kind, annotation, ())  # a bare name typed by a role
    relations = _relations_of(annotation, variables)
    holders = []
    for member in _union_members(annotation):
        held = _held(member) if next(_relations(member), None) is None else None
        if held is not None:
            items = tuple(_relations_of(item, variables) for item in held[1])
            if any(items):
                holders.append(_Holder(held[0], items))
    patterns = [p for r in relations for p in r.patterns]
    patterns += [p for h in holders for rs in h.items for r in rs for p in r.patterns]
    if not any(p is not None for p in patterns):
        return None
    return _Formal(name, kind, None, relations, tuple(holders))


def _relations_of(annotation: object, variables: frozenset[TypeVar]) -> tuple[_Relation, ...]:
    return tuple(
        _Relation(origin, slots, tuple(_pattern(a, variables) for a in args))
        for origin, slots, args in _relations(annotation)
    )


#: Where an instance keeps the names its class's type variables were bound to.
_NAMES = "__geotypes_names__"
_NO_CLASS: tuple[frozenset[TypeVar], dict[TypeVar, str]] = (frozenset(), {})


def _class_variables(
    cls: type, owner: str | None, variables: frozenset[TypeVar]
) -> tuple[frozenset[TypeVar], dict[TypeVar, str]]:
    """The name variables of the class that defines a method (``owner``, found in the
    instance's MRO), and those fixed by a base of the instance's class
    (``class LeftArm(Arm[Literal["left"]])``)."""
    defining = next((k for k in cls.__mro__ if k.__qualname__ == owner), None)
    parameters = tuple(getattr(defining, "__parameters__", ()))
    names = frozenset(parameters) & variables
    fixed: dict[TypeVar, str] = {}
    if names:
        for klass in cls.__mro__:
            for base in getattr(klass, "__orig_bases__", ()):
                if typing.get_origin(base) is defining:
                    for variable, arg in zip(parameters, typing.get_args(base), strict=False):
                        literal = _literal_names(arg)
                        if variable in names and literal is not None and len(literal) == 1:
                            fixed.setdefault(variable, next(iter(literal)))
    return names, fixed


def checked(function: _F) -> _F:
    """Check every call of ``function`` against its relation annotations, at run time.

    The same equalities, message and code as the mypy plugin's check of the call
    (see the module's docstring); a broken one raises ``SemanticError``. The
    annotations are read at the first call.
    """
    if not callable(function):
        raise TypeError(f"geotypes.checked decorates a function, given {type(function).__name__}")
    plan: _Plan | None = None

    @functools.wraps(function)
    def call(*args: Any, **kwargs: Any) -> Any:
        nonlocal plan
        if plan is None:
            plan = _Plan.of(function)
        if not plan.formals and plan.result is None:
            return function(*args, **kwargs)
        arguments = plan.bind(args, kwargs)
        if arguments is None:
            return function(*args, **kwargs)  # Python's own TypeError
        variables, fixed = plan.class_names(args[0]) if plan.owner and args else _NO_CLASS
        env = plan.fits(arguments, fixed)
        slow = plan.check_arguments(arguments, fixed) if env is None else None
        if variables:
            bound = env if slow is None else slow.bound()
            plan.remember(args[0], variables, fixed, bound or {})
        result = function(*args, **kwargs)
        if plan.result is not None:
            if env is not None and plan.result_fits(env, result):
                return result
            plan.check_result(slow or plan.check_arguments(arguments, fixed), result)
        return result

    return cast(_F, call)
