"""Hostile numbers: a clear error or a correct answer, never a silent wrong one.

Every coordinate relation (single and batched) is given NaN, inf, wrong shapes
and dtypes, masked and object arrays, non-orthonormal matrices, reflections,
huge (up to the largest float) and tiny magnitudes. Each attempt either raises
TypeError/ValueError naming the relation, or builds a relation whose numbers are
exactly the input's (rotations off orthonormal by more than rounding are
projected); the input object is never mutated, and neither are the operands of
any operation. Then, through hypothesis: rotation representations at huge and
tiny scales, operations whose results overflow (a clear OverflowError, never
inf or NaN), pickling under another tolerance, and every array a result exposes
(none can be made to write into it).
"""

from __future__ import annotations

import contextlib
import copy
import pickle
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import geotypes
from geotypes import SemanticError
from geotypes._validate import EXACT_ROTATION
from tests import oracle
from tests.reliability.test_laws import COORD_KINDS, LEADS, make, numbers

#: Each kind's letters: those of the subject of its first row (gravity has no inverse).
NAMES = {
    kind: next(r.subject.letters for r in oracle.COORDINATE_ROWS if r.owner == kind and r.subject)
    for kind in COORD_KINDS
}


def _variants(good: np.ndarray, kind: str) -> dict[str, object]:
    """Hostile versions of valid numbers ``good``."""
    rotation = kind in ("OrientationCoord", "PoseCoord")
    out: dict[str, object] = {}
    for label, value in (("nan", np.nan), ("inf", np.inf), ("-inf", -np.inf)):
        bad = good.copy()
        bad.flat[bad.size // 2] = value
        out[label] = bad
    out["list"] = good.tolist()
    out["extra axis"] = good[..., None]
    out["short"] = good[..., :-1]
    out["scalar"] = 1.0
    out["empty"] = np.zeros((0,))
    out["ragged"] = [[1.0, 2.0], [3.0]]
    out["bool"] = np.ones(good.shape, dtype=bool)
    out["complex"] = good.astype(complex)
    out["object"] = np.array(good, dtype=object)
    out["object of floats"] = np.array(good.tolist(), dtype=object)
    mask = np.zeros(good.shape, dtype=bool)
    mask.flat[0] = True
    out["masked"] = np.ma.masked_array(good, mask=mask)
    out["masked, no mask"] = np.ma.masked_array(good)
    out["strings"] = np.full(good.shape, "1")
    out["float32"] = good.astype(np.float32)
    out["int"] = (
        np.rint(good).astype(np.int64) if not rotation else np.eye(good.shape[-1], dtype=int)
    )
    out["non-contiguous"] = np.asfortranarray(good)
    out["huge"] = good * 1e150 if not rotation else good
    out["huger"] = good * 1e300 if not rotation else good
    out["largest"] = np.sign(good) * np.finfo(float).max if not rotation else good
    out["tiny"] = good * 1e-300 if not rotation else good
    out["subnormal"] = good * 5e-324 if not rotation else good
    if rotation:
        scaled = good.copy()
        scaled[..., :3, :3] *= 1.001
        out["non-orthonormal"] = scaled
        reflected = good.copy()
        reflected[..., :3, 0] *= -1.0
        out["reflection"] = reflected
        sheared = good.copy()
        sheared[..., 0, 1] += 1e-3
        out["sheared"] = sheared
        if kind == "PoseCoord":
            bottom = good.copy()
            bottom[..., 3, 0] = 1e-3
            out["bottom row"] = bottom
    return out


CASES = [
    (kind, label)
    for kind in COORD_KINDS
    for label in _variants(np.asarray(numbers(kind, (), np.random.default_rng(0), 1.0)), kind)
]


def _attempt(kind: str, value: object) -> tuple[Any, BaseException | None]:
    try:
        return getattr(geotypes, kind)(*NAMES[kind], value), None
    except (TypeError, ValueError) as error:
        return None, error


@pytest.mark.parametrize("lead", LEADS)
@pytest.mark.parametrize(("kind", "label"), CASES, ids=[f"{k}-{v}" for k, v in CASES])
def test_clear_error_or_exact_numbers(kind: str, label: str, lead: tuple[int, ...]) -> None:
    good = np.asarray(numbers(kind, lead, np.random.default_rng(1), 1.0))
    value = _variants(good, kind)[label]
    before = copy.deepcopy(value)
    relation, error = _attempt(kind, value)
    if isinstance(value, np.ndarray):
        assert value.flags.writeable, "the input array was frozen"
        np.testing.assert_array_equal(value, before)  # not mutated (NaNs compare equal)
    else:
        assert value == before
    if error is not None:
        assert kind in str(error), f"the error does not name the relation: {error}"
        return
    got = np.asarray(relation)
    expected = np.asarray(value, dtype=np.float64)
    assert got.shape == expected.shape
    assert np.isfinite(got).all(), f"{label}: accepted non-finite numbers"
    if kind not in ("OrientationCoord", "PoseCoord"):
        np.testing.assert_array_equal(got, expected)
        return
    # Rotations off orthonormal by more than rounding (float32) are projected on the way in.
    r, given = got[..., :3, :3], expected[..., :3, :3]
    identity = np.broadcast_to(np.eye(3), r.shape)
    off = np.abs(np.swapaxes(given, -1, -2) @ given - identity).max()
    if off <= EXACT_ROTATION:
        np.testing.assert_array_equal(got, expected)
    else:
        np.testing.assert_allclose(got, expected, rtol=0, atol=geotypes.ROTATION_TOLERANCE)
    assert np.abs(np.swapaxes(r, -1, -2) @ r - identity).max() <= EXACT_ROTATION
    assert (np.linalg.det(r) > 0).all(), "accepted a reflection"


@pytest.mark.parametrize("lead", [lead for lead in LEADS if lead])
def test_nan_anywhere_in_a_batch_is_an_error(lead: tuple[int, ...]) -> None:
    for kind in COORD_KINDS:
        good = np.asarray(numbers(kind, (6,), np.random.default_rng(2), 1.0))
        for index in range(6):
            bad = good.copy()
            bad[index].flat[0] = np.nan
            _, error = _attempt(kind, bad)
            assert isinstance(error, ValueError), (kind, index)


ROWS = list(oracle.COORDINATE_ROWS)


@pytest.mark.parametrize("lead", LEADS)
@pytest.mark.parametrize("row", ROWS, ids=[f"{r.owner}.{r.name}" for r in ROWS])
@settings(max_examples=10, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), scale=st.sampled_from([1e-150, 1e-6, 1.0, 1e6, 1e100]))
def test_operations_never_mutate_and_stay_finite(
    row: oracle.Row, lead: tuple[int, ...], seed: int, scale: float
) -> None:
    """Huge and tiny magnitudes (within float range): finite results, operands untouched."""
    rng = np.random.default_rng(seed)
    operands: dict[str, Any] = {}
    raw: dict[str, np.ndarray] = {}
    patterns = dict(row.args)
    if row.subject is not None:
        patterns = {"self": row.subject, **patterns}
    for name, pattern in patterns.items():
        relation = make(pattern.kind, pattern.letters, lead, rng, scale)
        operands[name] = relation
        raw[name] = np.array(relation)
    args = {name: operands[name] for name, _ in row.args}
    args.update(dict.fromkeys(row.extra, 0.25))
    args.update(dict(row.names))  # a name argument: its letter
    owner = getattr(geotypes, row.owner)
    method = (
        getattr(operands["self"], row.name) if row.subject is not None else getattr(owner, row.name)
    )
    result = method(**args)
    for name, relation in operands.items():
        np.testing.assert_array_equal(np.asarray(relation), raw[name])
    assert np.isfinite(np.asarray(result, dtype=float)).all()


#: The only exceptions a hostile input may raise: each names what is wrong.
CLEAR = (TypeError, ValueError, OverflowError, SemanticError)
ORIENTATION = ("a", "C", "b", "D", "b")


@pytest.mark.parametrize("lead", LEADS)
@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    scale=st.sampled_from([1e-300, 1e-150, 1e-6, 1.0, 1e6, 1e150, 1e300, 1.7e308]),
    representation=st.sampled_from(
        ["quaternion_wxyz", "quaternion_xyzw", "axis_angle", "rotation_vector"]
    ),
)
def test_representations_at_huge_and_tiny_scales(
    lead: tuple[int, ...], seed: int, scale: float, representation: str
) -> None:
    """A proper rotation, or a clear error for a quaternion or axis too short for a direction."""
    rng = np.random.default_rng(seed)
    size = 3 if representation in ("axis_angle", "rotation_vector") else 4
    values = [rng.uniform(-1.0, 1.0, size=(*lead, size)) * scale]
    if representation == "axis_angle":
        values.append(rng.uniform(-1.0, 1.0, size=lead) * max(scale, 10.0))
    make_it = getattr(geotypes.OrientationCoord, f"from_{representation}")
    refused: BaseException | None = None
    try:
        rotation = np.asarray(make_it(*ORIENTATION, *values))
    except CLEAR as error:
        refused = error
    if refused is not None:
        assert "OrientationCoord" in str(refused)
        assert representation != "rotation_vector", "a rotation vector always has a rotation"
        assert scale < 1e-6, f"refused a quaternion or axis of scale {scale}: {refused}"
        return
    assert np.isfinite(rotation).all()
    identity = np.broadcast_to(np.eye(3), rotation.shape)
    assert np.abs(np.swapaxes(rotation, -1, -2) @ rotation - identity).max() < 1e-14
    assert (np.linalg.det(rotation) > 0).all()
    if representation != "rotation_vector":  # the same rotation as the unit-scale input
        unit = [values[0] / np.max(np.abs(values[0]), axis=-1, keepdims=True), *values[1:]]
        np.testing.assert_allclose(rotation, np.asarray(make_it(*ORIENTATION, *unit)), atol=1e-13)


@pytest.mark.parametrize("lead", LEADS)
@pytest.mark.parametrize("row", ROWS, ids=[f"{r.owner}.{r.name}" for r in ROWS])
@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), scale=st.sampled_from([1e154, 1e300, 1e307]))
def test_results_that_overflow_are_a_clear_error(
    row: oracle.Row, lead: tuple[int, ...], seed: int, scale: float
) -> None:
    """Huge operands: an exact finite result, or OverflowError naming the relation."""
    rng = np.random.default_rng(seed)
    patterns = dict(row.args)
    if row.subject is not None:
        patterns = {"self": row.subject, **patterns}
    operands = {name: make(p.kind, p.letters, lead, rng, scale) for name, p in patterns.items()}
    args = {name: operands[name] for name, _ in row.args}
    args.update(dict.fromkeys(row.extra, 1e300))
    args.update(dict(row.names))
    owner = getattr(geotypes, row.owner)
    method = (
        getattr(operands["self"], row.name) if row.subject is not None else getattr(owner, row.name)
    )
    overflow: OverflowError | None = None
    with np.errstate(all="ignore"):
        try:
            result = np.asarray(method(**args), dtype=float)
        except OverflowError as error:
            overflow = error
    if overflow is not None:
        assert "Coord" in str(overflow), f"the error does not name the relation: {overflow}"
        return
    assert np.isfinite(result).all(), "inf or nan from finite operands"


@pytest.mark.parametrize("kind", ["OrientationCoord", "PoseCoord"])
@pytest.mark.parametrize("lead", LEADS)
@settings(max_examples=25, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    digits=st.integers(3, 15),
    saved=st.sampled_from([1e-2, 1e-4, 1e-6]),
    loaded=st.sampled_from([1e-12, 1e-9, 1e-6, 1e-3]),
)
def test_pickle_round_trips_under_another_tolerance(
    kind: str, lead: tuple[int, ...], seed: int, digits: int, saved: float, loaded: float
) -> None:
    rng = np.random.default_rng(seed)
    printed = np.round(np.asarray(numbers(kind, lead, rng, 1.0)), digits)
    cls = getattr(geotypes, kind)
    with geotypes.rotation_tolerance(saved):
        try:
            relation = cls(*NAMES[kind], printed)
        except ValueError:
            return  # too few digits for this tolerance: refused, clearly
    blob = pickle.dumps(relation)
    with geotypes.rotation_tolerance(loaded):
        again = pickle.loads(blob)
        assert again == relation
        np.testing.assert_array_equal(np.asarray(again), np.asarray(relation))
        assert copy.deepcopy(relation) == relation


def _attack(array: np.ndarray) -> None:
    """Make ``array`` and every array it views writable, and write into them."""
    target: object = array
    while isinstance(target, np.ndarray):
        with contextlib.suppress(ValueError):
            target.flags.writeable = True
        if target.flags.writeable and target.size:
            target.reshape(-1)[-1] = -7.5e42
        target = target.base


PARTS = ("position", "orientation", "linear", "angular", "force", "torque")


@pytest.mark.parametrize("lead", LEADS)
@pytest.mark.parametrize("row", ROWS, ids=[f"{r.owner}.{r.name}" for r in ROWS])
@settings(max_examples=5, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), scale=st.sampled_from([1e-6, 1.0, 1e6]))
def test_no_exposed_array_writes_into_a_result(
    row: oracle.Row, lead: tuple[int, ...], seed: int, scale: float
) -> None:
    """np.asarray, the part accessors, items and conversions of results: 0 mutations."""
    rng = np.random.default_rng(seed)
    patterns = dict(row.args)
    if row.subject is not None:
        patterns = {"self": row.subject, **patterns}
    operands = {name: make(p.kind, p.letters, lead, rng, scale) for name, p in patterns.items()}
    saved = {name: np.array(value) for name, value in operands.items()}
    args = {name: operands[name] for name, _ in row.args}
    args.update(dict.fromkeys(row.extra, 0.25))
    args.update(dict(row.names))
    owner = getattr(geotypes, row.owner)
    method = (
        getattr(operands["self"], row.name) if row.subject is not None else getattr(owner, row.name)
    )
    result = method(**args)
    if not hasattr(result, "batch_shape"):
        return  # a float (power)
    relations = [result, *(getattr(result, part)() for part in PARTS if hasattr(result, part))]
    before = [np.array(relation) for relation in relations]
    exposed = [np.asarray(relation) for relation in relations]
    exposed += [relation.__array__() for relation in relations]
    if result.batch_shape:
        exposed += [np.asarray(result[0]), np.asarray(result[::2]), np.asarray(next(iter(result)))]
    for name in ("as_matrix", "as_rotation_translation", "as_quaternion_wxyz"):
        if hasattr(result, name):
            value = getattr(result, name)()
            exposed += list(value) if isinstance(value, tuple) else [value]
    for array in exposed:
        _attack(array)
    for relation, saved_numbers in zip(relations, before, strict=True):
        np.testing.assert_array_equal(np.asarray(relation), saved_numbers)
    for name, value in operands.items():
        np.testing.assert_array_equal(np.asarray(value), saved[name])
