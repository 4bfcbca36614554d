"""Laws of the maths over every relation, on random data, single and batched.

Every law is parametrised over single relations and batches (numbers with a
leading axis, e.g. (N, 4, 4)); the batched cases skip with "batches not yet
supported" until the runtime accepts them. Names come from the oracle's
patterns (tests/oracle.py), so each law also checks the names of its results.
Complements tests/runtime/test_runtime_properties.py (single poses and a few
relations) rather than repeating it.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation  # type: ignore[import-untyped]

import geotypes
from geotypes import ROTATION_TOLERANCE
from tests import oracle

COORD_KINDS = [k for k in oracle.SLOTS if k.endswith("Coord")]
#: compose(other) of two relations (an acceleration's compose also takes its velocities:
#: its laws are in tests/runtime/test_runtime_accelerations.py)
COMPOSABLE = [r.owner for r in oracle.COORDINATE_ROWS if r.name == "compose" and len(r.args) == 1]
#: an inverse without arguments (a classical acceleration's takes its velocities)
INVERTIBLE = [r.owner for r in oracle.COORDINATE_ROWS if r.name == "inverse" and not r.args]
ROTATABLE = [r.owner for r in oracle.COORDINATE_ROWS if r.name == "change_coordinate_frame"]
SHAPES = {
    "PositionCoord": (3,),
    "LinearVelocityCoord": (3,),
    "AngularVelocityCoord": (3,),
    "ForceCoord": (3,),
    "TorqueCoord": (3,),
    "TwistCoord": (6,),
    "WrenchCoord": (6,),
    "AngularAccelerationCoord": (3,),
    "LinearAccelerationCoord": (3,),
    "SpatialAccelerationCoord": (6,),
    "SpecificForceCoord": (3,),
    "GravityCoord": (3,),
}


def _batches_supported() -> bool:
    try:
        geotypes.PositionCoord("e", "C", "f", "D", "r", np.zeros((2, 3)))
        geotypes.PoseCoord("e", "a", "C", "f", "b", "D", "b", np.tile(np.eye(4), (2, 1, 1)))
    except (TypeError, ValueError):
        return False
    return True


LEADS = [
    pytest.param((), id="single"),
    pytest.param(
        (5,),
        id="batched",
        marks=pytest.mark.skipif(not _batches_supported(), reason="batches not yet supported"),
    ),
]
SCALES = st.sampled_from([1e-6, 1.0, 1e3])
SEEDS = st.integers(0, 2**32 - 1)


def numbers(kind: str, lead: tuple[int, ...], rng: np.random.Generator, scale: float) -> Any:
    count = int(np.prod(lead)) if lead else 1
    if kind in ("OrientationCoord", "PoseCoord"):
        rotations = Rotation.random(count, random_state=rng).as_matrix().reshape(*lead, 3, 3)
        if kind == "OrientationCoord":
            return rotations
        out = np.zeros((*lead, 4, 4))
        out[..., :3, :3] = rotations
        out[..., :3, 3] = rng.normal(size=(*lead, 3)) * scale
        out[..., 3, 3] = 1.0
        return out
    return rng.normal(size=(*lead, *SHAPES[kind])) * scale


def make(kind: str, letters: tuple[str, ...], lead: tuple[int, ...], rng: Any, scale: float) -> Any:
    return getattr(geotypes, kind)(*letters, numbers(kind, lead, rng, scale))


def close(x: object, y: object, scale: float = 1.0, rtol: float = 1e-9) -> None:
    np.testing.assert_allclose(np.asarray(x), np.asarray(y), rtol=rtol, atol=rtol * scale)


def _next_in_chain(row: oracle.Row) -> tuple[str, ...]:
    """The third relation of a chain: the argument's letters shifted as the subject's were."""
    assert row.subject is not None
    ((_, arg),) = row.args
    shift = dict(zip(row.subject.letters, arg.letters, strict=True))
    return tuple(shift.get(letter, letter + "2") for letter in arg.letters)


def halves(v: object) -> np.ndarray:
    """A 3-vector as (1, 3), a twist or wrench as its two 3-vector halves (2, 3)."""
    array = np.asarray(v)
    return array.reshape(*array.shape[:-1], -1, 3)


def _proper(r: np.ndarray) -> None:
    """A proper rotation, within the documented ROTATION_TOLERANCE."""
    identity = np.broadcast_to(np.eye(3), r.shape)
    assert np.abs(np.swapaxes(r, -1, -2) @ r - identity).max() <= ROTATION_TOLERANCE
    assert np.abs(np.linalg.det(r) - 1.0).max() <= ROTATION_TOLERANCE


@pytest.mark.parametrize("lead", LEADS)
@pytest.mark.parametrize("kind", INVERTIBLE)
@settings(max_examples=15, deadline=None)
@given(seed=SEEDS, scale=SCALES)
def test_inverse_of_inverse_is_the_identity(
    kind: str, lead: tuple[int, ...], seed: int, scale: float
) -> None:
    subject = oracle.row(kind, "inverse").subject
    assert subject is not None
    x = make(kind, subject.letters, lead, np.random.default_rng(seed), scale)
    twice = x.inverse().inverse()
    assert twice.names == x.names
    close(twice, x, scale)


@pytest.mark.parametrize("lead", LEADS)
@pytest.mark.parametrize("kind", COMPOSABLE)
@settings(max_examples=15, deadline=None)
@given(seed=SEEDS, scale=SCALES)
def test_composing_with_the_inverse_gives_the_identity_relation(
    kind: str, lead: tuple[int, ...], seed: int, scale: float
) -> None:
    subject = oracle.row(kind, "compose").subject
    assert subject is not None
    x = make(kind, subject.letters, lead, np.random.default_rng(seed), scale)
    identity = x.compose(x.inverse())
    value = np.asarray(identity)
    if kind in ("OrientationCoord", "PoseCoord"):
        size = value.shape[-1]
        close(value, np.broadcast_to(np.eye(size), value.shape), scale)
    else:
        close(value, np.zeros_like(value), scale)
    # the identity relation: the subject's own names on both sides
    names = dict(zip(oracle.SLOTS[kind], identity.names, strict=True))
    for slot, ref in (("body", "ref_body"), ("point", "ref_point")):
        if ref in names:
            assert names[slot] == names[ref]


@pytest.mark.parametrize("lead", LEADS)
@pytest.mark.parametrize("kind", COMPOSABLE)
@settings(max_examples=15, deadline=None)
@given(seed=SEEDS, scale=SCALES)
def test_composition_is_associative(
    kind: str, lead: tuple[int, ...], seed: int, scale: float
) -> None:
    row = oracle.row(kind, "compose")
    assert row.subject is not None
    rng = np.random.default_rng(seed)
    a = make(kind, row.subject.letters, lead, rng, scale)
    b = make(kind, row.args[0][1].letters, lead, rng, scale)
    c = make(kind, _next_in_chain(row), lead, rng, scale)
    left, right = a.compose(b).compose(c), a.compose(b.compose(c))
    assert left.names == right.names
    close(left, right, scale)


@pytest.mark.parametrize("lead", LEADS)
@pytest.mark.parametrize("kind", ROTATABLE)
@settings(max_examples=15, deadline=None)
@given(seed=SEEDS, scale=SCALES)
def test_change_of_coordinate_frame_there_and_back(
    kind: str, lead: tuple[int, ...], seed: int, scale: float
) -> None:
    row = oracle.row(kind, "change_coordinate_frame")
    assert row.subject is not None
    rng = np.random.default_rng(seed)
    x = make(kind, row.subject.letters, lead, rng, scale)
    turn = make("OrientationCoord", row.args[0][1].letters, lead, rng, 1.0)
    there = x.change_coordinate_frame(turn)
    back = there.change_coordinate_frame(turn.inverse())
    assert back.names == x.names
    close(back, x, scale)
    close(np.linalg.norm(halves(there), axis=-1), np.linalg.norm(halves(x), axis=-1), scale)


@pytest.mark.parametrize("lead", LEADS)
@settings(max_examples=10, deadline=None)
@given(seed=SEEDS, scale=SCALES)
def test_long_chains_stay_proper_rotations(lead: tuple[int, ...], seed: int, scale: float) -> None:
    """ROTATION_TOLERANCE admits "the drift of long chains of products": 500 of them."""
    rng = np.random.default_rng(seed)
    pose = make("PoseCoord", ("e", "a", "C", "f", "b", "D", "b"), lead, rng, scale)
    orientation = make("OrientationCoord", ("a", "C", "b", "D", "b"), lead, rng, 1.0)
    for _ in range(500):
        step_o = make("OrientationCoord", ("b", "D", "b", "D", "b"), lead, rng, 1.0)
        step_p = make("PoseCoord", ("f", "b", "D", "f", "b", "D", "b"), lead, rng, scale)
        orientation, pose = orientation.compose(step_o), pose.compose(step_p)
    _proper(np.asarray(orientation))
    _proper(np.asarray(pose)[..., :3, :3])
    # and the results are accepted again as numbers (the constructor's own check)
    for result in (orientation, pose):
        rebuild: Any = type(result)
        rebuild(*result.names, np.asarray(result))


@pytest.mark.parametrize("lead", LEADS)
@settings(max_examples=15, deadline=None)
@given(seed=SEEDS, scale=SCALES, dt1=st.floats(-3, 3), dt2=st.floats(-3, 3))
def test_integration_is_exact_for_a_constant_twist(
    lead: tuple[int, ...], seed: int, scale: float, dt1: float, dt2: float
) -> None:
    """Documented as exact: moving for dt1 then dt2 is moving for dt1 + dt2."""
    rng = np.random.default_rng(seed)
    pose = make("PoseCoord", ("e", "a", "C", "f", "b", "D", "b"), lead, rng, scale)
    twist = geotypes.TwistCoord("e", "C", "D", "b", rng.normal(size=(*lead, 6)))
    stepwise = pose.integrate(twist, dt1).integrate(twist, dt2)
    at_once = pose.integrate(twist, dt1 + dt2)
    close(stepwise, at_once, scale + 10.0, rtol=1e-8)
    _proper(np.asarray(stepwise)[..., :3, :3])


@pytest.mark.skipif(not _batches_supported(), reason="batches not yet supported")
@pytest.mark.parametrize("kind", COMPOSABLE)
def test_a_batch_is_its_items(kind: str) -> None:
    """Each item of a batched result is the single result of the items."""
    row = oracle.row(kind, "compose")
    assert row.subject is not None
    rng = np.random.default_rng(3)
    a = make(kind, row.subject.letters, (4,), rng, 1.0)
    b = make(kind, row.args[0][1].letters, (4,), rng, 1.0)
    batched = np.asarray(a.compose(b))
    cls = getattr(geotypes, kind)
    for i in range(4):
        single = cls(*a.names, np.asarray(a)[i]).compose(cls(*b.names, np.asarray(b)[i]))
        close(batched[i], single)
