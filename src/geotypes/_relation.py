"""The base classes of every relation, and the one operation mechanism.

A relation is its names (one per slot of its row in the rules table, in slot
order) and, for a coordinate relation, its numbers: a private float64 copy
that nobody can write to. Instances are immutable.

Operations are not written by hand: ``install_operations`` compiles every row
of ``rules.operations_of(cls)`` into a method (or class method) that checks the
kinds of its arguments, checks the constraints in table order (the first broken
one raises ``SemanticError`` with the table's message and code), takes the
result's names from ``Result.slots`` and, for a coordinate operation, runs the
kernel ``_kernels.<Operation.kernel>``. Each method is generated once as plain
Python source (as ``dataclasses`` does) so that a call costs a few attribute
reads and comparisons on top of the kernel; results of valid operands are built
without validating their numbers again.

Where the optional compiled accelerator ``geotypes._accel`` is built (and
``GEOTYPES_PURE_PYTHON`` is not set), each operation it can run is installed as
an engine driven by the same row (kinds, constraint slot pairs, result slots,
kernel), with the generated method as its fallback for every call off the happy
path, so messages and errors stay the generated method's: see ``_accel.c``.

A coordinate relation may hold a *batch*: one set of names and numbers with
leading axes, e.g. shape (N, 4, 4) for N poses. The names are checked once per
operation, whatever the batch; the kernels broadcast like numpy. ``len``,
indexing and iteration run over the first batch axis and keep the names.
"""

from __future__ import annotations

import math
import numbers as _numbers
import sys
import types
import warnings
from collections.abc import Callable, Iterator, Mapping
from typing import Any, ClassVar, Final, NoReturn

import numpy as np
from numpy.typing import DTypeLike, NDArray

from geotypes import _env, _hints, _kernels, _validate, rules
from geotypes._errors import MissingArgumentsError, SemanticError
from geotypes._frame import ABSENT, frame_names

__all__ = ["CoordRelation", "Relation", "install_operations"]


class Relation:
    """A relation between rigid bodies: its names, one per slot, in the paper's order."""

    __slots__ = ("_names",)

    _row: ClassVar[rules.Relation]
    _names: tuple[str, ...]

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        row = rules.RELATIONS.get(cls.__name__)
        if row is None:  # an abstract base such as CoordRelation
            return
        cls._row = row
        for index, slot in enumerate(row.slots):
            setattr(cls, slot, _slot_property(index, slot))
        cls.__init__ = _compile_init(row)  # type: ignore[method-assign]  # generated from the row
        cls.of = classmethod(_compile_of(row))  # type: ignore[attr-defined]  # from frames

    def __class_getitem__(cls, params: object) -> types.GenericAlias:
        """``PositionCoord[Lit["e"], ...]`` works at run time too (for annotations)."""
        return types.GenericAlias(cls, params)

    @property
    def names(self) -> tuple[str, ...]:
        """All names, in slot order (the order of the constructor and type parameters)."""
        return self._names

    def __setattr__(self, name: str, value: object) -> NoReturn:
        raise AttributeError(f"{type(self).__name__} is immutable: cannot set {name!r}")

    def __delattr__(self, name: str) -> NoReturn:
        raise AttributeError(f"{type(self).__name__} is immutable: cannot delete {name!r}")

    def __neg__(self) -> NoReturn:
        """No unary minus: ``-x`` would read as an inverse (the contract's decision)."""
        raise TypeError(
            f"{type(self).__name__} has no unary minus (it would read as an inverse): "
            "use inverse() for the relation the other way round, or -1.0 * x for the same "
            "relation with its numbers negated"
        )

    def _no_arithmetic(self, other: object) -> NoReturn:
        raise TypeError(
            f"{type(self).__name__} has no arithmetic: only the vector relations with "
            "numbers (positions, velocities, twists, forces, torques, wrenches) add, "
            "subtract and scale; orientations and poses compose: use compose() and inverse()"
        )

    # The vector Coord relations install their own from the table (rules.ARITHMETIC).
    __add__ = __sub__ = __mul__ = __rmul__ = __truediv__ = _no_arithmetic

    def __copy__(self) -> Relation:
        return self

    def __deepcopy__(self, memo: object) -> Relation:
        return self

    def __reduce__(self) -> tuple[object, tuple[object, ...]]:
        return type(self), self._names

    def __eq__(self, other: object) -> bool:
        """Exact equality: the same class and the same names (see ``CoordRelation.__eq__``)."""
        if not isinstance(other, Relation):
            return NotImplemented
        return type(other) is type(self) and other._names == self._names

    def __hash__(self) -> int:
        return hash((type(self).__name__, self._names))

    def __repr__(self) -> str:
        return f"{type(self).__name__}({', '.join(map(repr, self._names))})"


class CoordRelation(Relation):
    """A relation with numbers, expressed in its coordinate frame (the last slot)."""

    __slots__ = ("_numbers",)

    _numbers: NDArray[np.float64]

    #: numpy's operators and ufuncs step aside: ``np.float64(dt) * v`` calls
    #: ``v.__rmul__`` (the names are kept) instead of multiplying the bare numbers,
    #: ``array == v`` is ``v == array`` (a bool, not elementwise), and ``np.add(a, b)``
    #: is a TypeError. ``np.asarray(v)`` gives the numbers.
    __array_ufunc__ = None

    def __array__(self, dtype: DTypeLike | None = None, copy: bool | None = None) -> NDArray[Any]:
        """The numbers: a read-only view, or a writable array when a copy is asked for."""
        numbers = _readable(self)
        if copy or (dtype is not None and np.dtype(dtype) != numbers.dtype):
            if copy is False:
                raise ValueError(
                    f"{type(self).__name__}: the numbers cannot change dtype without a copy"
                )
            converted: NDArray[Any] = numbers.astype(np.float64 if dtype is None else dtype)
            return converted
        view: NDArray[Any] = numbers.view()
        return view

    def __reduce__(self) -> tuple[object, tuple[object, ...]]:
        """Pickled with its numbers as they are: loading does not validate rotations again."""
        return _restore, (type(self), self._names, np.array(_readable(self)))

    def __eq__(self, other: object) -> bool:
        """Exact equality: the same class, names, batch shape and numbers (a bool, never an array).

        Exact so that ``==`` is transitive and agrees with ``hash`` (of the class and names);
        numbers within a tolerance: ``isclose`` / ``allclose``.
        """
        if not isinstance(other, Relation):
            return NotImplemented
        if type(other) is not type(self) or other._names != self._names:
            return False
        mine, theirs = self._numbers, other._numbers
        return mine.shape == theirs.shape and bool(np.array_equal(mine, theirs))

    __hash__ = Relation.__hash__

    def isclose(
        self, other: CoordRelation, *, rtol: float = 1e-9, atol: float = 1e-12
    ) -> bool | NDArray[np.bool_]:
        """Whether ``other`` has the same class and names and numbers within a tolerance.

        Names are compared exactly; numbers as ``np.isclose`` (|a - b| <= atol + rtol |b|, every
        number of a relation). A bool for single relations, an array over the broadcast batch.
        """
        if not isinstance(other, CoordRelation):
            raise TypeError(
                f"{type(self).__name__}.isclose: the argument must be a coordinate relation, "
                f"given {type(other).__name__}"
            )
        mine, theirs = _readable(self), _readable(other)
        core = len(self._row.shape or ())
        lead = np.broadcast_shapes(self.batch_shape, other.batch_shape)
        if type(other) is not type(self) or other._names != self._names:
            close: NDArray[np.bool_] = np.zeros(lead, dtype=bool)
        else:
            close = np.asarray(
                np.isclose(mine, theirs, rtol=rtol, atol=atol).all(axis=tuple(range(-core, 0)))
            )
        return bool(close) if close.ndim == 0 else close

    def allclose(self, other: CoordRelation, *, rtol: float = 1e-9, atol: float = 1e-12) -> bool:
        """``isclose`` for every relation of the batches: one bool."""
        return bool(np.all(self.isclose(other, rtol=rtol, atol=atol)))

    def __repr__(self) -> str:
        names = ", ".join(map(repr, self._names))
        if not self.batch_shape:
            return f"{type(self).__name__}({names}, {self._numbers.tolist()!r})"
        numbers = np.array2string(self._numbers, separator=", ", threshold=64)
        return f"{type(self).__name__}({names}, {numbers})"

    # ------------------------------------------------------------- batches

    @property
    def batch_shape(self) -> tuple[int, ...]:
        """The leading axes of the numbers: ``()`` for a single relation, ``(N,)`` for N."""
        numbers = self._numbers
        return numbers.shape[: numbers.ndim - len(self._row.shape or ())]

    def __len__(self) -> int:
        """The length of the first batch axis; TypeError for a single relation."""
        shape = self.batch_shape
        if not shape:
            raise TypeError(f"len() of a single {type(self).__name__} (it is not a batch)")
        return shape[0]

    def __bool__(self) -> bool:
        """Always true, like any object: ``__len__`` must not make a single relation falsy."""
        return True

    def __getitem__(self, index: object) -> CoordRelation:
        """An element or a sub-batch, with the same names: numpy indexing of the batch axes."""
        shape = self.batch_shape
        if not shape:
            raise IndexError(
                f"a single {type(self).__name__} cannot be indexed (it is not a batch)"
            )
        key = index if isinstance(index, tuple) else (index,)
        core = (slice(None),) * (self._numbers.ndim - len(shape))
        if not any(part is Ellipsis for part in key):
            key = (*key, Ellipsis)
        self._numbers.flags.writeable = False  # a view must not write through
        try:
            full = key + core
            numbers = self._numbers[full]
        except IndexError as error:
            raise IndexError(
                f"{type(self).__name__}: index {index!r} does not fit the batch shape {shape} "
                f"({error})"
            ) from None
        result = _new(type(self))
        _set_names(result, self._names)
        _set_numbers(result, numbers)
        return result

    def __iter__(self) -> Iterator[CoordRelation]:
        """The elements along the first batch axis; TypeError for a single relation."""
        for index in range(len(self)):
            yield self[index]


# --------------------------------------------------------------------------
# Construction.
# --------------------------------------------------------------------------

_new: Final = object.__new__
_set_names: Final[Callable[[object, object], None]] = Relation.__dict__["_names"].__set__
_set_numbers: Final[Callable[[object, object], None]] = CoordRelation.__dict__["_numbers"].__set__


class _Sealed:
    """The owner of the memory of exposed numbers: numpy never makes them writeable.

    An array built over ``__array_interface__`` has this object as its base, which
    exports no buffer, so ``flags.writeable = True`` fails on it and on every view of
    it (a read-only array that owns its data could be made writeable again).
    """

    __slots__ = ("__array_interface__", "_numbers")

    def __init__(self, numbers: NDArray[np.float64]) -> None:
        interface = dict(numbers.__array_interface__)
        interface["data"] = (interface["data"][0], True)
        self.__array_interface__ = interface
        self._numbers = numbers  # keeps the memory alive


def _readable(relation: CoordRelation) -> NDArray[np.float64]:
    """The numbers, sealed (see ``_Sealed``) and checked finite, the first time they leave.

    Results are not checked when they are made (a single compose costs less than the
    check); a result that overflowed float64 is an error as soon as it is read.
    """
    numbers = relation._numbers
    if type(numbers.base) is _Sealed:
        return numbers
    if not np.isfinite(numbers).all():
        raise OverflowError(
            f"{type(relation).__name__}: its numbers overflowed float64 (inf or nan) in the "
            "operation that made it from finite operands: the magnitudes are too large"
        )
    sealed: NDArray[np.float64] = np.asarray(_Sealed(numbers))
    _set_numbers(relation, sealed)
    return sealed


def _restore(cls: type[CoordRelation], names: tuple[object, ...], numbers: object) -> object:
    """Unpickle: names checked, numbers checked for shape and finiteness, rotations as saved."""
    result = _new(cls)
    _init(result, names)
    row = cls._row
    array = _validate.check_array(row.name, "the numbers", row.shape or (), numbers, batch=True)
    array.flags.writeable = False
    _set_numbers(result, array)
    return result


def _slot_property(index: int, slot: str) -> property:
    def get(self: Relation) -> str:
        return self._names[index]

    return property(get, doc=f"The {rules.SLOT_LABELS[slot]} (a name).")


_Pinned = tuple[int, int, rules.Constraint] | None
#: Each row's pinned constraint with its two slots' indexes (``_pinned``), by row name.
_PINNED: dict[str, _Pinned] = {}


def _pinned(row: rules.Relation) -> _Pinned:
    """A row's pinned constraint with its two slots' indexes (computed once per row)."""
    found = _PINNED.get(row.name, ())
    if found == ():
        constraint = row.pinned_constraint
        found = None
        if constraint is not None:
            given, expected = (
                row.slots.index(ref[1]) for ref in (constraint.given, constraint.expected)
            )
            found = given, expected, constraint
        _PINNED[row.name] = found
    return found  # type: ignore[return-value]  # () was replaced


def _init(self: Relation, names: tuple[object, ...]) -> None:
    """Check the names and the pinned coordinate frame, and store the names."""
    row = self._row
    checked = _validate.check_names(row, names)
    pinned = _pinned(row)
    if pinned is not None:
        given, expected, constraint = pinned
        got = checked[given]
        want = checked[expected]
        if got != want:
            raise SemanticError(
                rules.format_violation(
                    None, row.name, constraint, rules.quote(want), rules.quote(got)
                ),
                code=constraint.family,
                operation=row.name,
                expected=want,
                given=got,
            )
    _set_names(self, checked)


def _init_coord(self: CoordRelation, names: tuple[object, ...], numbers: object) -> None:
    _init(self, names)
    _set_numbers(self, _validate.check_numbers(self._row, numbers))


def _join_components(row: rules.Relation, numbers: object, parts: dict[str, object]) -> object:
    """The 6-vector of a twist or wrench from ``numbers`` or from its two 3-vector parts."""
    given = [name for name, part in parts.items() if part is not None]
    first, second = row.components
    if numbers is not None and not given:
        return numbers
    if numbers is None and len(given) == 2:
        halves = [
            _validate.check_array(row.name, name, (3,), parts[name], batch=True)
            for name in row.components
        ]
        check_broadcast(row.name, dict(zip(row.components, halves, strict=True)), 1)
        return _kernels.stack_pair(*halves)
    raise TypeError(
        f"{row.name}: give either numbers (a 6-vector [{first}; {second}]) or both "
        f"{first}= and {second}= (3-vectors), not {' and '.join(given) or 'neither'}"
        + (" with numbers" if numbers is not None else "")
    )


def check_broadcast(label: str, arrays: Mapping[str, NDArray[np.float64]], *cores: int) -> None:
    """ValueError naming ``label`` and the arguments if their batch shapes do not broadcast.

    ``cores`` are the numbers of trailing axes of one element of each array, in
    order (the last one repeats: 1 for 3-vectors, 2 for matrices, 0 for angles).
    """
    shapes = {}
    for index, (name, array) in enumerate(arrays.items()):
        core = cores[min(index, len(cores) - 1)]
        shapes[name] = array.shape[: array.ndim - core]
    try:
        np.broadcast_shapes(*shapes.values())
    except ValueError:
        described = ", ".join(f"{name} {shape}" for name, shape in shapes.items())
        raise ValueError(
            f"{label}: the batch shapes of the arguments do not broadcast ({described}): give "
            "one of each, or batches of the same (or broadcastable) shape"
        ) from None


def _compile_init(row: rules.Relation) -> Callable[..., None]:
    """An ``__init__`` whose parameters are the slot names (then ``numbers``)."""
    names = ", ".join(row.slots)
    if not row.coordinate:
        source = f"def __init__(self, {names}):\n    _init(self, ({names},))\n"
    elif not row.components:
        source = (
            f"def __init__(self, {names}, numbers):\n    _init_coord(self, ({names},), numbers)\n"
        )
    else:
        first, second = row.components
        source = (
            f"def __init__(self, {names}, numbers=None, *, {first}=None, {second}=None):\n"
            f"    _init_coord(self, ({names},), _join_components(\n"
            f"        _row, numbers, {{{first!r}: {first}, {second!r}: {second}}}))\n"
        )
    init = _exec(
        source,
        "__init__",
        {
            "_init": _init,
            "_init_coord": _init_coord,
            "_join_components": _join_components,
            "_row": row,
        },
    )
    init.__qualname__ = f"{row.name}.__init__"
    init.__doc__ = f"The {row.summary}." + (f" Numbers: {row.numbers}." if row.numbers else "")
    return init


def _compile_of(row: rules.Relation) -> Callable[..., Relation]:
    """The class method ``of``: the relation from frames (``rules.FRAME_MAPPINGS``).

    Its Frame parameters are the mapping's (``frame``, ``ref``; ``coord=`` keyword),
    then the constructor's numbers; it builds ``cls`` with exactly the long form's names.
    """
    mapping = rules.FRAME_MAPPINGS[row.name]
    frames = ", ".join(mapping.frames)
    call = f"_names(_mapping, _label, ({frames},), coord)"
    if not row.coordinate:
        params, args = "", ""
    elif not row.components:
        params, args = ", numbers", ", numbers"
    else:
        first, second = row.components
        params = ", numbers=None"
        args = f", numbers, {first}={first}, {second}={second}"
    keywords = "coord=_ABSENT"
    if row.components:
        first, second = row.components
        keywords += f", {first}=None, {second}=None"
    source = f"def of(cls, {frames}{params}, *, {keywords}):\n    return cls(*{call}{args})\n"
    of = _exec(
        source,
        "of",
        {
            "_names": frame_names,
            "_mapping": mapping,
            "_label": f"{row.name}.of",
            "_ABSENT": ABSENT,
        },
    )
    of.__qualname__ = f"{row.name}.of"
    coord = {
        "none": "",
        "pinned": " The coordinate frame is pinned to the reference frame.",
        "default": " ``coord=`` (a Frame) defaults to ``ref``.",
        "required": " ``coord=`` (a Frame) is required.",
    }[mapping.coord]
    of.__doc__ = f"The {row.summary}, from frames (names as the long form's).{coord}"
    return of


# --------------------------------------------------------------------------
# Operations.
# --------------------------------------------------------------------------


def _kind_error(op: rules.Operation, operand: str, arg: object) -> NoReturn:
    error = SemanticError(
        rules.format_kind_error(op, operand, type(arg).__name__),
        code="geo-kind",
        operation=op.label,
    )
    if sys.version_info >= (3, 11):
        for hint in _hints.kind_hints(op, operand, type(arg).__name__):
            error.add_note(hint)
    raise error


#: The default of the arguments of an operation with ``rules.MISSING_ARGUMENTS``.
_MISSING: Final = object()


def _missing_arguments(op: rules.Operation) -> NoReturn:
    """A call without the arguments the table explains (the Coriolis term of an inverse)."""
    raise MissingArgumentsError(
        rules.format_missing_arguments(op) or op.label, code="geo-kind", operation=op.label
    )


def _check_name(op: rules.Operation, param: str, value: object) -> str:
    """A name argument: a non-empty string, else ``SemanticError`` (code ``geo-name``)."""
    if isinstance(value, str) and value:
        return value
    got = rules.quote(value) if isinstance(value, str) else type(value).__name__
    raise SemanticError(
        rules.format_name_error(op.label, param, got),
        code="geo-name",
        operation=op.label,
        given=value if isinstance(value, str) else None,
    )


def _check_factor(
    op: rules.Operation, param: str, value: object, subject: CoordRelation
) -> float | NDArray[np.float64]:
    """A real factor: a finite number, or an array of them broadcasting over the batch."""
    if isinstance(value, (bool, np.bool_, Relation, np.ma.MaskedArray)):  # a mask is not a number
        kind = None
    elif isinstance(value, _numbers.Real):
        kind = "number"
        factor: float | NDArray[np.float64] = float(value)
    else:
        array = np.asarray(value) if isinstance(value, (np.ndarray, list, tuple)) else None
        kind = "array" if array is not None and array.dtype.kind in "iuf" else None
        if array is not None and kind is not None:
            factor = array.astype(np.float64) if array.ndim else float(array)
    if kind is None:
        raise TypeError(
            f"{op.label}: the {param} must be a real number or an array of them, "
            f"given {type(value).__name__}"
        )
    if not np.all(np.isfinite(factor)):
        raise ValueError(f"{op.label}: the {param} must be finite, given {value!r}")
    if op.kernel == "divide" and not np.all(factor != 0.0):
        raise ZeroDivisionError(f"{op.label}: the {param} must be non-zero, given {value!r}")
    if isinstance(factor, np.ndarray):
        try:
            np.broadcast_shapes(subject.batch_shape, factor.shape)
        except ValueError:
            raise ValueError(
                f"{op.label}: the {param}'s shape {factor.shape} does not broadcast over the "
                f"batch shape {subject.batch_shape}: give a number, or one per relation"
            ) from None
    return factor


def _violation(op: rules.Operation, index: int, names: tuple[tuple[str, ...], ...]) -> NoReturn:
    """Raise the error of the broken constraint ``op.constraints[index]``."""
    by_operand = dict(zip(op.operands, names, strict=True))

    def slot_of(operand: str, slot: str) -> str:
        return by_operand[operand][rules.RELATIONS[op.operand_kind(operand)].slots.index(slot)]

    constraint = op.constraints[index]
    want, got = slot_of(*constraint.expected), slot_of(*constraint.given)
    error = SemanticError(
        rules.format_violation(op, op.owner, constraint, rules.quote(want), rules.quote(got)),
        code=constraint.family,
        operation=op.label,
        expected=want,
        given=got,
    )
    if sys.version_info >= (3, 11):
        for hint in _hints.hints(op, slot_of):
            error.add_note(hint)
    raise error


def _form_error(op: rules.Operation, names: tuple[tuple[str, ...], ...]) -> NoReturn:
    """Raise the error of arguments that fit none of ``op.forms``."""
    by_operand = dict(zip(op.operands, names, strict=True))

    def slot_of(ref: rules.Ref) -> str:
        operand, slot = ref
        return by_operand[operand][rules.RELATIONS[op.operand_kind(operand)].slots.index(slot)]

    raise SemanticError(
        rules.format_form_error(
            op, lambda ref: rules.quote(slot_of(ref)), lambda ref: rules.quote(slot_of(ref))
        ),
        code=rules.form_code(op, lambda c: slot_of(c.given) != slot_of(c.expected)),
        operation=op.label,
    )


def _broadcast_error(op: rules.Operation, arrays: tuple[NDArray[np.float64], ...]) -> None:
    """Raise a clear ValueError if the operands' batch shapes do not broadcast."""
    shapes = []
    for operand, numbers in zip(op.operands, arrays, strict=True):
        core = len(rules.RELATIONS[op.operand_kind(operand)].shape or ())
        shapes.append(numbers.shape[: numbers.ndim - core])
    try:
        np.broadcast_shapes(*shapes)
    except ValueError:
        described = ", ".join(f"{o} {s}" for o, s in zip(op.operands, shapes, strict=True))
        raise ValueError(
            f"{op.label}: the batch shapes do not broadcast ({described}): give a single "
            "relation, or batches of the same (or broadcastable) shape"
        ) from None


def _scalar_or_array(value: NDArray[np.float64], label: str) -> float | NDArray[np.float64]:
    """A float for a single result, an array of floats for a batch; OverflowError if not finite."""
    if value.ndim == 0:
        number = float(value)
        if math.isfinite(number):
            return number
    elif np.isfinite(value).all():
        return value
    raise OverflowError(
        f"{label}: the result overflowed float64 (inf or nan) from finite operands: "
        "the magnitudes are too large"
    )


def _compile_operation(
    op: rules.Operation, classes: Mapping[str, type[Relation]]
) -> Callable[..., object]:
    """The method of one row of the table, as generated Python source."""
    namespace: dict[str, object] = {
        "_op": op,
        "_new": _new,
        "_set_names": _set_names,
        "_set_numbers": _set_numbers,
        "_kind_error": _kind_error,
        "_violation": _violation,
        "_check_real": _validate.check_parameter,
        "_check_name": _check_name,
        "_check_factor": _check_factor,
        "_form_error": _form_error,
        "_broadcast_error": _broadcast_error,
        "_scalar_or_array": _scalar_or_array,
        "_BOTTOM": _kernels._BOTTOM,
        "_empty": np.empty,
        "_concatenate": np.concatenate,
    }
    first = "cls" if op.classmethod else "self"
    explained = rules.format_missing_arguments(op) is not None
    params = [f"{p.name}=_MISSING" if explained else p.name for p in op.params]
    lines = [f"def {op.name}({', '.join([first, *params])}):"]
    if explained:  # leaving them out is a misconception the table explains
        namespace["_MISSING"] = _MISSING
        namespace["_missing_arguments"] = _missing_arguments
        missing = " or ".join(f"{p.name} is _MISSING" for p in op.params)
        lines.append(f"    if {missing}: _missing_arguments(_op)")
    if not op.classmethod:  # reached through the class, the subject can be anything
        namespace["_K_self"] = classes[op.owner]
        lines.append("    if not isinstance(self, _K_self): _kind_error(_op, 'self', self)")
    for param in op.params:
        if param.is_relation:
            namespace[f"_K_{param.name}"] = classes[param.kind]
            lines.append(
                f"    if not isinstance({param.name}, _K_{param.name}): "
                f"_kind_error(_op, {param.name!r}, {param.name})"
            )
        elif param.is_name:
            lines.append(f"    {param.name} = _check_name(_op, {param.name!r}, {param.name})")
        elif param.kind == "scalar":
            lines.append(
                f"    {param.name} = _check_factor(_op, {param.name!r}, {param.name}, self)"
            )
        else:
            lines.append(f"    {param.name} = _check_real(_op.label, {param.name!r}, {param.name})")

    def ref(operand: str, slot: str) -> str:
        if slot == rules.NAME:  # a name parameter
            return operand
        index = rules.RELATIONS[op.operand_kind(operand)].slots.index(slot)
        return f"_names_{operand}[{index}]"

    lines += [f"    _names_{operand} = {operand}._names" for operand in op.operands]

    all_names = "(" + "".join(f"{operand}._names, " for operand in op.operands) + ")"
    for index, constraint in enumerate(op.constraints):
        lines.append(
            f"    if {ref(*constraint.given)} != {ref(*constraint.expected)}: "
            f"_violation(_op, {index}, {all_names})"
        )
    if op.forms:  # the first form whose constraints hold chooses the kernel
        for index, form in enumerate(op.forms):
            namespace[f"_kernel_{index}"] = getattr(_kernels, form.kernel or "")
            test = " and ".join(f"{ref(*c.given)} == {ref(*c.expected)}" for c in form.constraints)
            lines.append(f"    {'if' if index == 0 else 'elif'} {test}: _kernel = _kernel_{index}")
        lines.append(f"    else: _form_error(_op, {all_names})")
    has_kernel = op.kernel is not None or bool(op.forms)
    if has_kernel:
        if op.kernel is not None:
            namespace["_kernel"] = getattr(_kernels, op.kernel)
        arrays = [f"_numbers_{operand}" for operand in op.operands]
        lines += [f"    _numbers_{operand} = {operand}._numbers" for operand in op.operands]
        args = arrays + [p.name for p in op.number_params]
        single = _SINGLE.get(op.kernel or "") if len(args) == len(arrays) else None
        if single is not None:  # single relations: the kernel's fast path inline, no call
            ndims, statements = single
            test = " and ".join(f"{a}.ndim == {n}" for a, n in zip(arrays, ndims, strict=True))
            lines += [
                f"    if {test}:",
                *(f"        {statement.format(*arrays)}" for statement in statements),
                "    else:",
                *(f"    {line}" for line in _call_kernel(args, arrays)),
            ]
            numbers = "_numbers"
        elif op.kernel in _INLINE:  # the kernel is one numpy expression: no call
            numbers = "(" + _INLINE[op.kernel].format(*args) + ")"
            if len(arrays) > 1:
                lines += [
                    line.replace("_kernel(" + ", ".join(args) + ")", numbers)
                    for line in _call_kernel(args, arrays)
                ]
                numbers = "_numbers"
        elif len(arrays) > 1:  # batches may not broadcast: say so in the operation's words
            lines += [
                "    try:",
                f"        _numbers = _kernel({', '.join(args)})",
                "    except ValueError:",
                f"        _broadcast_error(_op, ({', '.join(arrays)},))",
                "        raise",
            ]
            numbers = "_numbers"
        else:
            numbers = f"_kernel({', '.join(args)})"
    if op.result.kind == "float":
        lines.append(f"    return _scalar_or_array({numbers}, _op.label)")
    else:
        namespace["_R"] = classes[op.result.kind]
        lines.append("    result = _new(_R)")
        lines.append(f"    _set_names(result, {_names_source(op)})")
        if has_kernel:
            lines.append(f"    _set_numbers(result, {numbers})")
        lines.append("    return result")
    method = _exec("\n".join(lines) + "\n", op.name, namespace)
    method.__qualname__ = op.label
    method.__doc__ = _operation_doc(op)
    return method


def _names_source(op: rules.Operation) -> str:
    """The result's names as source: a tuple display (faster than slices), or an operand's own."""
    items = []
    for operand, slot in op.result.slots:
        if slot == rules.NAME:  # a name parameter
            items.append(operand)
        else:
            index = rules.RELATIONS[op.operand_kind(operand)].slots.index(slot)
            items.append(f"_names_{operand}[{index}]")
    for operand in op.operands:
        slots = rules.RELATIONS[op.operand_kind(operand)].slots
        if items == [f"_names_{operand}[{index}]" for index in range(len(slots))]:
            return f"_names_{operand}"  # the same names: share the tuple
    return "(" + ", ".join(items) + ",)"


#: Kernels that are one numpy expression, inlined (the same maths as ``_kernels``).
_INLINE: Final = {
    "negate": "-{0}",
    "add": "{0} + {1}",
    "first_half": "{0}[..., :3]",
    "second_half": "{0}[..., 3:]",
    "pose_position": "{0}[..., :3, 3]",
    "pose_orientation": "{0}[..., :3, :3]",
}

#: The fast paths of kernels for single relations, inlined (the same maths as ``_kernels``):
#: the ``ndim`` of each operand's numbers, and statements that set ``_numbers``. A kernel
#: call costs a Python frame and its own ``ndim`` tests (about 0.1 µs).
_SINGLE: Final[dict[str, tuple[tuple[int, ...], tuple[str, ...]]]] = {
    "matmul_other_self": ((2, 2), ("_numbers = {1}.dot({0})",)),
    "matmul_self_other": ((2, 2), ("_numbers = {0}.dot({1})",)),
    "transpose": ((2,), ("_numbers = {0}.T",)),
    "stack_pair": ((1, 1), ("_numbers = _concatenate(({0}, {1}))",)),
    "power": ((1, 1), ("_numbers = {0}.dot({1})",)),  # a numpy float: _scalar_or_array
    "rotate_vector": ((1, 2), ("_numbers = {1}.dot({0})",)),
    "rotate_pair": ((1, 2), ("_numbers = {0}.reshape(2, 3).dot({1}.T).reshape(6)",)),
    "pose_transform": ((2, 1), ("_numbers = {0}[:3, :3].dot({1}) + {0}[:3, 3]",)),
    "pose_translate": ((2, 1), ("_numbers = {0}.copy()", "_numbers[:3, 3] += {1}")),
    "pose_rotate_frame": (
        (2, 2),
        ("_numbers = {0}.copy()", "_numbers[:3, :3] = {0}[:3, :3].dot({1})"),
    ),
    "pose_rotate_reference": ((2, 2), ("_numbers = {0}.copy()", "_numbers[:3] = {1}.dot({0}[:3])")),
    "pose_inverse": (
        (2,),
        (
            "_numbers = {0}.T.copy()",
            "_numbers[:3, 3] = -_numbers[:3, :3].dot({0}[:3, 3])",
            "_numbers[3] = _BOTTOM",
        ),
    ),
    "pose_from_parts": (
        (1, 2),
        (
            "_numbers = _empty((4, 4))",
            "_numbers[:3, :3] = {1}",
            "_numbers[:3, 3] = {0}",
            "_numbers[3] = _BOTTOM",
        ),
    ),
    "twist_change_point": (
        (1, 1),
        (
            "(_a0, _a1, _a2), (_b0, _b1, _b2) = {0}[3:].tolist(), {1}.tolist()",
            "_numbers = {0}.copy()",
            "_numbers[:3] += (_a1 * _b2 - _a2 * _b1, _a2 * _b0 - _a0 * _b2, _a0 * _b1 - _a1 * _b0)",
        ),
    ),
    "wrench_change_point": (
        (1, 1),
        (
            "(_a0, _a1, _a2), (_b0, _b1, _b2) = {1}.tolist(), {0}[:3].tolist()",
            "_numbers = {0}.copy()",
            "_numbers[3:] -= (_a1 * _b2 - _a2 * _b1, _a2 * _b0 - _a0 * _b2, _a0 * _b1 - _a1 * _b0)",
        ),
    ),
}


def _call_kernel(args: list[str], arrays: list[str]) -> list[str]:
    """The source of a kernel call whose broadcast errors name the operation."""
    return [
        "    try:",
        f"        _numbers = _kernel({', '.join(args)})",
        "    except ValueError:",
        f"        _broadcast_error(_op, ({', '.join(arrays)},))",
        "        raise",
    ]


def _operation_doc(op: rules.Operation) -> str:
    def joined(constraints: tuple[rules.Constraint, ...]) -> str:
        return "; ".join(f"{'.'.join(c.given)} = {'.'.join(c.expected)}" for c in constraints)

    doc = op.doc
    if op.constraints:
        doc += f"\n\nConstraints (checked in this order): {joined(op.constraints)}."
    for form in op.forms:
        doc += f"\n{form.name[0].upper()}{form.name[1:]}: {joined(form.constraints)}."
    return doc


def _exec(source: str, name: str, namespace: dict[str, object]) -> Callable[..., Any]:
    code = compile(source, f"<geotypes generated {name}>", "exec")
    exec(code, namespace)  # generated from the rules table, no user input
    function: Callable[..., Any] = namespace.pop(name)  # type: ignore[assignment]
    function.__module__ = "geotypes._relations"
    return function


def install_operations(classes: Mapping[str, type[Relation]]) -> None:
    """Give every class of ``classes`` (by name) the operations of its table row.

    With the compiled accelerator (``accelerated``), an operation it can run is
    installed as its engine driven by the same row, the generated method as its fallback.
    """
    for name, cls in classes.items():
        for op in rules.operations_of(name):
            method = _compile_operation(op, classes)
            installed: object = classmethod(method) if op.classmethod else method
            if _accel is not None and _accelerable(op, _accel.KERNELS):
                fallback = types.MethodType(method, cls) if op.classmethod else method
                installed = _accelerate(_accel, op, fallback, classes)
            setattr(cls, op.name, installed)


# --------------------------------------------------------------------------
# The compiled accelerator (``_accel.c``), optional.
# --------------------------------------------------------------------------


def _load_accelerator() -> types.ModuleType | None:
    """The compiled engine, unless ``GEOTYPES_PURE_PYTHON`` is true (``_env.flag``) or
    it was not built."""
    pure, problem = _env.flag(_env.PURE_PYTHON)
    if problem:
        warnings.warn(problem, RuntimeWarning, stacklevel=2)
    if pure:
        return None
    try:
        from geotypes import _accel  # compiled by hatch_build.py (typed by _accel.pyi)
    except ImportError:
        _warn_if_compile_failed()
        return None
    _accel.configure(Relation.__dict__["_names"], CoordRelation.__dict__["_numbers"])
    return _accel


def _warn_if_compile_failed() -> None:
    """Say once that the install's compile failed: pip shows that only under ``pip -v``."""
    from geotypes._info import build_record

    record = build_record()
    if record is not None and record.startswith("compile failed"):
        import warnings

        warnings.warn(
            f"geotypes: pure-Python runtime: the accelerator's {record}; same verdicts, "
            "slower single-relation operations (python -m geotypes says more; "
            "GEOTYPES_PURE_PYTHON=1 silences this)",
            RuntimeWarning,
            stacklevel=2,
        )


_accel: Final = _load_accelerator()

#: Whether the operations of single relations run in the compiled accelerator
#: (``geotypes.accelerated``); False: the generated Python methods only.
accelerated: Final = _accel is not None


#: The most operands the accelerator's rows hold (``MAX_OPERANDS`` in ``_accel.c``).
_ACCEL_MAX_OPERANDS: Final = 3


def _accelerable(op: rules.Operation, kernels: tuple[str, ...]) -> bool:
    """Whether the accelerator runs ``op``: relation operands only, one kernel it has (or none)."""
    if op.forms or not all(param.is_relation for param in op.params):
        return False
    if len(op.operands) > _ACCEL_MAX_OPERANDS:  # compose of accelerations: Python runs it
        return False
    result = rules.RELATIONS.get(op.result.kind)
    if op.kernel is None:  # names only: a semantic relation's operation
        return result is not None and not result.coordinate
    if op.kernel not in kernels:
        return False
    if not all(rules.RELATIONS[op.operand_kind(o)].coordinate for o in op.operands):
        return False  # a kernel needs every operand's numbers
    return (op.result.kind == "float") == (op.kernel == "power")


def _accelerate(
    accel: types.ModuleType,
    op: rules.Operation,
    fallback: Callable[..., object],
    classes: Mapping[str, type[Relation]],
) -> object:
    """The accelerator's method for ``op``: the row's kinds, slots, constraints and result."""
    operands = op.operands
    kinds = [op.operand_kind(operand) for operand in operands]
    rows = [rules.RELATIONS[kind] for kind in kinds]

    def index(ref: rules.Ref) -> tuple[int, int]:
        operand, slot = ref
        position = operands.index(operand)
        return position, rows[position].slots.index(slot)

    constraints = tuple((*index(c.given), *index(c.expected)) for c in op.constraints)
    sources = tuple(index(ref) for ref in op.result.slots)
    share = next(
        (
            position
            for position, row in enumerate(rows)
            if sources == tuple((position, slot) for slot in range(len(row.slots)))
        ),
        -1,
    )
    shapes = tuple(row.shape if op.kernel is not None else None for row in rows)
    result = classes.get(op.result.kind, float)  # float: power
    return accel.operation(
        fallback,
        op.classmethod,
        op.name,
        op.label,
        _operation_doc(op),
        tuple(classes[kind] for kind in kinds),
        operands,
        tuple(len(row.slots) for row in rows),
        shapes,
        constraints,
        result,
        sources,
        share,
        op.kernel,
    )
