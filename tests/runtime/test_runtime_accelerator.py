"""The compiled accelerator (``geotypes._accel``) against the Python methods it falls back to.

Every accelerated operation is called twice on the same operands: as installed (the
compiled path) and through ``__wrapped__`` (the generated Python method, the pure-Python
runtime's own code). Names, classes and numbers must agree (bit for bit where neither
path calls BLAS, within a few ulps of the operands' scale where numpy's ``dot`` does),
and every broken constraint, wrong kind, batch, subclass and overflow must end as the
Python path ends it: same exception, same message, same code.
"""

from __future__ import annotations

import copy
import importlib.util
import inspect
import os
import pickle
import subprocess
import sys
import types
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from runtime_support import ALL_OPERATIONS, World, broken_names, cls, op_id, valid_names

import geotypes
from geotypes import SemanticError, _env, _relation, rules

#: Kernels whose compiled maths is the Python path's, operation for operation (no BLAS).
EXACT = {
    None,
    "negate",
    "add",
    "subtract",
    "first_half",
    "second_half",
    "stack_pair",
    "transpose",
    "pose_position",
    "pose_orientation",
    "pose_translate",
    "pose_from_parts",
    "twist_change_point",
    "wrench_change_point",
    "velocity_change_point",
    "torque_change_point",
}


def coordinate_result(op: rules.Operation) -> bool:
    row = rules.RELATIONS.get(op.result.kind)
    return row is not None and row.coordinate


def installed(op: rules.Operation) -> Any:
    return inspect.getattr_static(cls(op.owner), op.name)


def is_accelerated(op: rules.Operation) -> bool:
    return not isinstance(installed(op), (types.FunctionType, classmethod))


ACCELERATED = [op for op in ALL_OPERATIONS if is_accelerated(op)]
needs_accelerator = pytest.mark.skipif(
    not geotypes.accelerated, reason="the accelerator is not in use (pure Python)"
)


def test_accelerated_unless_pure_python_or_not_built() -> None:
    built = importlib.util.find_spec("geotypes._accel") is not None
    pure = _env.flag(_env.PURE_PYTHON)[0]
    assert geotypes.accelerated is (built and not pure)
    assert bool(ACCELERATED) is geotypes.accelerated


def test_pure_python_switch_installs_the_generated_methods() -> None:
    code = (
        "import numpy as np, types, geotypes\n"
        "from geotypes import PoseCoord\n"
        "assert geotypes.accelerated is False\n"
        "assert isinstance(PoseCoord.__dict__['compose'], types.FunctionType)\n"
        "a = PoseCoord('e', 'a', 'C', 'f', 'b', 'D', 'b', np.eye(4))\n"
        "b = PoseCoord('f', 'b', 'D', 'g', 'c', 'E', 'c', np.eye(4))\n"
        "print(a.compose(b).names)\n"
    )
    env = {**os.environ, "GEOTYPES_PURE_PYTHON": "1"}
    done = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=False
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "('e', 'a', 'C', 'g', 'c', 'E', 'c')"


@needs_accelerator
def test_the_accelerator_runs_every_operation_it_has_a_kernel_for() -> None:
    from geotypes import _accel

    missing = [
        op.label
        for op in ALL_OPERATIONS
        if not op.forms
        and all(p.is_relation for p in op.params)
        and (op.kernel in _accel.KERNELS or op.kernel is None)
        and len(op.operands) <= _relation._ACCEL_MAX_OPERANDS  # compose of accelerations: 4
        and not is_accelerated(op)
    ]
    assert missing == []
    assert len(ACCELERATED) > 80  # the semantic rows and the coordinate ones


def operands(op: rules.Operation, names: dict[str, tuple[str, ...]], world: World) -> list[Any]:
    return [world.make(op.operand_kind(o), names[o]) for o in op.operands]


def both(op: rules.Operation, args: list[Any], **kwargs: Any) -> tuple[Any, Any]:
    """(the compiled call, the Python call) of ``op`` on ``args``: a result or the exception."""
    method = getattr(cls(op.owner), op.name)
    outcomes = []
    for function in (method, method.__wrapped__):
        try:
            outcomes.append(function(*args, **kwargs))
        except Exception as error:  # compared below, type and text
            outcomes.append(error)
    return outcomes[0], outcomes[1]


def assert_same_result(op: rules.Operation, fast: Any, slow: Any, scale: float) -> None:
    assert type(fast) is type(slow), (op.label, fast, slow)
    if isinstance(slow, Exception):
        assert str(fast) == str(slow)
        assert getattr(fast, "code", None) == getattr(slow, "code", None)
        assert getattr(fast, "__notes__", None) == getattr(slow, "__notes__", None)
        return
    if isinstance(slow, float | np.ndarray):  # power: a float, an array for a batch
        np.testing.assert_allclose(fast, slow, rtol=0, atol=16 * np.finfo(float).eps * scale)
        return
    assert fast.names == slow.names
    if not coordinate_result(op):
        return
    mine, theirs = np.asarray(fast), np.asarray(slow)
    assert mine.shape == theirs.shape
    if op.kernel in EXACT:
        assert np.array_equal(mine, theirs), op.label  # bit for bit (and -0.0 == 0.0)
        assert np.array_equal(np.signbit(mine), np.signbit(theirs)), op.label
    else:
        np.testing.assert_allclose(mine, theirs, rtol=0, atol=16 * np.finfo(float).eps * scale)


def scale_of(args: list[Any]) -> float:
    """The product of the operands' largest magnitudes: the size of a sum of their products."""
    result = 1.0
    for arg in args:
        if isinstance(arg, geotypes.PoseCoord | geotypes.OrientationCoord) or hasattr(
            arg, "__array__"
        ):
            result *= max(1.0, float(np.abs(np.asarray(arg)).max()))
    return result


@needs_accelerator
@pytest.mark.parametrize("op", ACCELERATED, ids=op_id)
@settings(max_examples=15, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    keywords=st.booleans(),
    suffix=st.sampled_from(["", "_2", "é", "\U0001d538"]),
)
def test_compiled_and_python_paths_agree(
    op: rules.Operation, seed: int, keywords: bool, suffix: str
) -> None:
    # Each operand gets its own str objects (equal names are compared by value, in every
    # str kind: ASCII, Latin-1, astral), not the shared objects of valid_names.
    names = {
        operand: tuple("".join([name, suffix]) for name in slot_names)
        for operand, slot_names in valid_names(op).items()
    }
    args = operands(op, names, World(seed))
    if keywords:  # the parameters by name, the subject positionally
        first = 0 if op.classmethod else 1
        named = dict(zip(op.operands[first:], args[first:], strict=True))
        fast, slow = both(op, args[:first], **named)
    else:
        fast, slow = both(op, args)
    assert not isinstance(slow, Exception), slow
    assert_same_result(op, fast, slow, scale_of(args))


@needs_accelerator
@pytest.mark.parametrize(
    ("op", "index"),
    [(op, i) for op in ACCELERATED for i in range(len(op.constraints))],
    ids=op_id,
)
def test_every_broken_constraint_raises_the_python_message(op: rules.Operation, index: int) -> None:
    names = broken_names(op, index)
    assert names is not None
    args = operands(op, names, World(index))
    fast, slow = both(op, args)
    assert isinstance(slow, SemanticError)
    assert_same_result(op, fast, slow, 1.0)
    assert (fast.expected, fast.given, fast.operation) == (slow.expected, slow.given, op.label)


@needs_accelerator
@pytest.mark.parametrize("op", ACCELERATED, ids=op_id)
def test_wrong_kinds_and_argument_counts_raise_the_python_error(op: rules.Operation) -> None:
    args = operands(op, valid_names(op), World(1))
    stranger = geotypes.Position("x", "X", "y", "Y")
    for position in range(len(args)):
        wrong = [*args[:position], stranger, *args[position + 1 :]]
        if op.operand_kind(op.operands[position]) == "Position":
            wrong[position] = geotypes.Orientation("a", "A", "b", "B")
        fast, slow = both(op, wrong)
        assert isinstance(slow, SemanticError)
        assert_same_result(op, fast, slow, 1.0)
    for count in (args[:-1], [*args, args[-1]]):
        fast, slow = both(op, count)
        assert isinstance(slow, TypeError)
        assert_same_result(op, fast, slow, 1.0)


def batch_of(relation: Any, count: int) -> Any:
    numbers = np.asarray(relation)
    return type(relation)(*relation.names, np.broadcast_to(numbers, (count, *numbers.shape)))


@needs_accelerator
@pytest.mark.parametrize("op", [op for op in ACCELERATED if op.kernel is not None], ids=op_id)
def test_batches_take_the_python_path_and_agree(op: rules.Operation) -> None:
    args = operands(op, valid_names(op), World(2))
    for batched in range(len(args)):  # one operand a batch of 3, the others single
        mixed = [batch_of(a, 3) if i == batched else a for i, a in enumerate(args)]
        fast, slow = both(op, mixed)
        assert_same_result(op, fast, slow, scale_of(args))
        single, _ = both(op, args)
        element = fast[1]  # the batch's element against the compiled single call
        if not isinstance(single, float):
            assert element.names == single.names
        np.testing.assert_allclose(np.asarray(element), np.asarray(single), atol=1e-12)


@needs_accelerator
def test_a_subclass_takes_the_python_path() -> None:
    class MyPose(geotypes.PoseCoord):  # type: ignore[type-arg]
        __slots__ = ()

    world = World(3)
    a = MyPose("e", "a", "C", "f", "b", "D", "b", world.numbers("PoseCoord", tuple("eaCfbDb")))
    b = world.make("PoseCoord", ("f", "b", "D", "g", "c", "E", "c"))
    op = rules.OPERATIONS[("PoseCoord", "compose")]
    fast, slow = both(op, [a, b])
    assert_same_result(op, fast, slow, scale_of([a, b]))


@needs_accelerator
@pytest.mark.parametrize("op", [op for op in ACCELERATED if coordinate_result(op)], ids=op_id)
def test_compiled_results_are_sealed_immutable_and_pickle(op: rules.Operation) -> None:
    args = operands(op, valid_names(op), World(4))
    fast, slow = both(op, args)
    numbers = np.asarray(fast)
    assert not numbers.flags.writeable
    with pytest.raises(ValueError, match="WRITEABLE"):
        numbers.flags.writeable = True
    with pytest.raises(AttributeError, match="immutable"):
        fast._names = ("x",)
    assert pickle.loads(pickle.dumps(fast)) == fast
    assert fast.allclose(slow, rtol=0, atol=16 * np.finfo(float).eps * scale_of(args))


@needs_accelerator
@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")  # numpy's, Python path
def test_an_overflow_is_the_python_paths_error() -> None:
    huge = [1.5e308, 0.0, 0.0]
    a = geotypes.PositionCoord("e", "C", "f", "D", "b", huge)
    b = geotypes.PositionCoord("f", "D", "g", "E", "b", huge)
    op = rules.OPERATIONS[("PositionCoord", "compose")]
    fast, slow = both(op, [a, b])
    for result in (fast, slow):
        with pytest.raises(OverflowError, match="PositionCoord: its numbers overflowed"):
            np.asarray(result)
    twist = geotypes.TwistCoord("e", "C", "D", "b", [1e200, 0, 0, 0, 0, 0])
    wrench = geotypes.WrenchCoord("e", "C", "D", "b", [1e200, 0, 0, 0, 0, 0])
    fast, slow = both(rules.OPERATIONS[("TwistCoord", "power")], [twist, wrench])
    assert isinstance(slow, OverflowError)
    assert_same_result(rules.OPERATIONS[("TwistCoord", "power")], fast, slow, 1.0)


@needs_accelerator
def test_the_methods_keep_their_names_docs_and_signatures() -> None:
    for op in ACCELERATED:
        method = installed(op)
        assert method.__name__ == op.name
        assert method.__qualname__ == op.label
        assert method.__doc__ == method.__wrapped__.__doc__
        assert op.label in repr(method)
        bound = getattr(cls(op.owner), op.name)
        params = list(inspect.signature(bound).parameters)
        assert params == ([] if op.classmethod else ["self"]) + [p.name for p in op.params]


@needs_accelerator
@pytest.mark.parametrize("op", [op for op in ACCELERATED if op.constraints], ids=op_id)
def test_the_memo_of_the_last_names_never_hides_a_broken_constraint(op: rules.Operation) -> None:
    """The compiled path remembers the last operands' names tuples that passed (by identity)."""
    world = World(5)
    good = operands(op, valid_names(op), world)
    first, again = both(op, good)[0], both(op, good)[0]
    assert first.names == again.names if not isinstance(first, float) else first == again
    for index in range(len(op.constraints)):
        names = broken_names(op, index)
        assert names is not None
        bad = operands(op, names, world)
        for position in range(len(bad)):  # one operand of the remembered call swapped for a bad one
            mixed = [*good[:position], bad[position], *good[position + 1 :]]
            fast, slow = both(op, mixed)
            assert_same_result(op, fast, slow, scale_of(mixed))
        fast, slow = both(op, bad)
        assert isinstance(slow, SemanticError)
        assert_same_result(op, fast, slow, 1.0)
        assert_same_result(op, both(op, good)[0], first, scale_of(good))


@needs_accelerator
def test_with_the_memo_off_every_call_checks_its_names() -> None:
    from geotypes import _accel

    op = rules.OPERATIONS[("PoseCoord", "compose")]
    good = operands(op, valid_names(op), World(6))
    assert _accel.set_memo(False) is True
    try:
        first = both(op, good)[0]
        names = broken_names(op, 0)
        assert names is not None
        fast, slow = both(op, operands(op, names, World(6)))
        assert isinstance(slow, SemanticError)
        assert_same_result(op, fast, slow, 1.0)
        assert both(op, good)[0] == first
    finally:
        assert _accel.set_memo(True) is False


@pytest.mark.parametrize("op", ALL_OPERATIONS, ids=op_id)
def test_the_methods_pickle_and_copy_by_reference(op: rules.Operation) -> None:
    method = getattr(cls(op.owner), op.name)
    for loaded in (pickle.loads(pickle.dumps(method)), copy.copy(method), copy.deepcopy(method)):
        assert loaded == method
