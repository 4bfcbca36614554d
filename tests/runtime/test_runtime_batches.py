"""Batches: one set of names, numbers with leading axes; every operation equals a loop."""

from __future__ import annotations

import pickle
from typing import Any

import numpy as np
import pytest
from runtime_support import ALL_OPERATIONS, World, build, call, cls, float_args, op_id, valid_names

from geotypes import OrientationCoord, PoseCoord, PositionCoord, SemanticError, rules

COORD_OPS = [op for op in ALL_OPERATIONS if op.kernel is not None]
N = 5


def batch_of(singles: list[Any]) -> Any:
    """One relation holding the numbers of ``singles`` (same names) as a batch."""
    first = singles[0]
    return type(first)(*first.names, np.stack([np.asarray(s) for s in singles]))


def loop_operands(op: rules.Operation) -> list[dict[str, Any]]:
    names = valid_names(op)
    return [build(op, World(seed), names) for seed in range(N)]


def numbers(result: Any) -> np.ndarray:
    return np.asarray(result) if hasattr(result, "__array__") else np.asarray(result, dtype=float)


@pytest.mark.parametrize("op", COORD_OPS, ids=op_id)
def test_a_batch_equals_a_loop_over_singles(op: rules.Operation) -> None:
    per_seed = loop_operands(op)
    floats = float_args(op)
    each = [call(op, operands, floats) for operands in per_seed]
    batched = {o: batch_of([operands[o] for operands in per_seed]) for o in op.operands}
    result = call(op, batched, floats)
    if op.result.kind != "float":
        assert type(result) is type(each[0])
        assert result.names == each[0].names
        assert result.batch_shape == (N,)
    np.testing.assert_allclose(numbers(result), np.stack([numbers(e) for e in each]), atol=1e-12)


@pytest.mark.parametrize("op", COORD_OPS, ids=op_id)
def test_a_batch_broadcasts_with_a_single(op: rules.Operation) -> None:
    """Each operand in turn a batch, the others single: numpy broadcasting."""
    per_seed = loop_operands(op)
    floats = float_args(op)
    single = per_seed[0]
    for batched_operand in op.operands:
        operands = dict(single)
        operands[batched_operand] = batch_of([o[batched_operand] for o in per_seed])
        result = call(op, operands, floats)
        for index in range(N):
            mixed = dict(single)
            mixed[batched_operand] = per_seed[index][batched_operand]
            expected = numbers(call(op, mixed, floats))
            np.testing.assert_allclose(numbers(result)[index], expected, atol=1e-12)


@pytest.mark.parametrize("op", [op for op in COORD_OPS if len(op.operands) > 1], ids=op_id)
def test_batches_that_do_not_broadcast_are_a_clear_error(op: rules.Operation) -> None:
    per_seed = loop_operands(op)
    operands = {o: batch_of([p[o] for p in per_seed]) for o in op.operands}
    last = op.operands[-1]
    operands[last] = batch_of([p[last] for p in per_seed[:3]])
    with pytest.raises(ValueError, match=rf"{op.label}: the batch shapes do not broadcast"):
        call(op, operands, float_args(op))


@pytest.mark.parametrize("op", [op for op in COORD_OPS if op.constraints], ids=op_id)
def test_semantic_checks_apply_to_batches_as_to_singles(op: rules.Operation) -> None:
    """A batch carries one set of names: a broken constraint raises once, before any maths."""
    from runtime_support import broken_names

    for index in range(len(op.constraints)):
        names = broken_names(op, index)
        if names is None:
            continue
        world = World(3)
        operands = {}
        for operand in op.operands:
            kind = op.operand_kind(operand)
            one = world.make(kind, names[operand])
            operands[operand] = cls(kind)(*one.names, np.stack([np.asarray(one)] * 1000))
        with pytest.raises(SemanticError) as caught:
            call(op, operands, float_args(op))
        assert caught.value.code == op.constraints[index].family
        return


def test_len_index_iter() -> None:
    world = World(0)
    singles = [World(s).make("PoseCoord", ("e", "a", "C", "f", "b", "D", "b")) for s in range(4)]
    del world
    batch = batch_of(singles)
    assert len(batch) == 4
    assert batch.batch_shape == (4,)
    assert np.asarray(batch).shape == (4, 4, 4)
    assert batch[1].names == batch.names
    assert batch[1].batch_shape == ()
    np.testing.assert_array_equal(np.asarray(batch[-1]), np.asarray(singles[-1]))
    assert batch[1:3].batch_shape == (2,)
    assert batch[np.array([True, False, True, False])].batch_shape == (2,)
    assert batch[[0, 0, 3]].batch_shape == (3,)
    assert [np.asarray(p).tolist() for p in batch] == [np.asarray(s).tolist() for s in singles]
    with pytest.raises(IndexError, match="does not fit the batch shape"):
        batch[0, 1]  # would reach into the 4x4 matrix
    with pytest.raises(IndexError):
        batch[4]
    single = singles[0]
    with pytest.raises(TypeError, match=r"len\(\) of a single PoseCoord"):
        len(single)
    with pytest.raises(IndexError, match="cannot be indexed"):
        single[0]
    with pytest.raises(TypeError):
        iter(single).__next__()
    assert bool(single)
    assert bool(batch[:0])
    assert single.batch_shape == ()


def test_deeper_batches_and_ellipsis() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", np.arange(24.0).reshape(2, 4, 3))
    assert p.batch_shape == (2, 4)
    assert len(p) == 2
    assert p[1, 2].batch_shape == ()
    np.testing.assert_array_equal(np.asarray(p[1, 2]), [18.0, 19.0, 20.0])
    assert p[..., 0].batch_shape == (2,)
    np.testing.assert_array_equal(np.asarray(p[..., 0]), np.asarray(p)[:, 0])
    assert p[None].batch_shape == (1, 2, 4)


def test_elements_are_read_only_views() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", np.zeros((3, 3)))
    q = p.compose(PositionCoord("f", "D", "g", "E", "r", np.ones(3)))
    element = np.asarray(q[0])
    with pytest.raises(ValueError, match="read-only"):
        element[0] = 1.0
    with pytest.raises(ValueError, match="WRITEABLE"):
        element.flags.writeable = True


def test_validation_of_batches_names_the_bad_element() -> None:
    rotations = np.stack([np.eye(3)] * 3)
    rotations[2] = np.diag([1.0, 1.0, -1.0])
    with pytest.raises(ValueError, match=r"det -1 at batch index \(2,\)"):
        OrientationCoord("a", "C", "b", "D", "b", rotations)
    poses = np.stack([np.eye(4)] * 3)
    poses[1, 3, 0] = 0.5
    with pytest.raises(ValueError, match=r"bottom row .* at batch index \(1,\)"):
        PoseCoord("e", "a", "C", "f", "b", "D", "b", poses)
    vectors = np.zeros((2, 3))
    vectors[1, 2] = np.nan
    with pytest.raises(ValueError, match=r"finite, given nan at index \(1, 2\)"):
        PositionCoord("e", "C", "f", "D", "r", vectors)
    OrientationCoord("a", "C", "b", "D", "b", np.zeros((0, 3, 3)))  # an empty batch is fine


def test_constructors_build_batches() -> None:
    rotations = np.stack([np.eye(3)] * 3)
    pose = PoseCoord.from_rotation_translation(
        "e", "a", "C", "f", "b", "D", "b", rotations, [1, 2, 3]
    )
    assert pose.batch_shape == (3,)
    pose = PoseCoord.from_axis_angle_translation(
        "e", "a", "C", "f", "b", "D", "b", [0, 0, 1], np.linspace(0, 1, 7), [1, 2, 3]
    )
    assert pose.batch_shape == (7,)
    _, angle, p = pose.as_axis_angle_translation()
    np.testing.assert_allclose(angle, np.linspace(0, 1, 7), atol=1e-12)
    assert p.shape == (7, 3)
    twist = cls("TwistCoord")("e", "C", "D", "r", linear=np.zeros((2, 3)), angular=[1, 2, 3])
    assert twist.batch_shape == (2,)


def test_power_of_batches_is_an_array() -> None:
    twist = cls("TwistCoord")("e", "C", "D", "r", np.ones((3, 6)))
    wrench = cls("WrenchCoord")("e", "C", "D", "r", np.arange(6.0))
    np.testing.assert_allclose(twist.power(wrench), [15.0, 15.0, 15.0])
    assert isinstance(twist[0].power(wrench), float)


def test_repr_and_pickle_of_batches() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", np.zeros((2, 3)))
    assert repr(p) == "PositionCoord('e', 'C', 'f', 'D', 'r', [[0., 0., 0.],\n [0., 0., 0.]])"
    again = eval(repr(p), {"PositionCoord": PositionCoord})
    assert again.batch_shape == (2,)
    big = PositionCoord("e", "C", "f", "D", "r", np.zeros((100_000, 3)))
    assert len(repr(big)) < 400
    loaded = pickle.loads(pickle.dumps(p))
    assert loaded.batch_shape == (2,)
