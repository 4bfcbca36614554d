"""Laws that hold for every input (hypothesis): inverses, identities, associativity."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from geotypes import OrientationCoord, PoseCoord, PositionCoord, TwistCoord, WrenchCoord

finite = st.floats(-100, 100, allow_nan=False, allow_infinity=False)
vectors = st.lists(finite, min_size=3, max_size=3).map(np.array)
six_vectors = st.lists(finite, min_size=6, max_size=6).map(np.array)
quaternions = st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(
    lambda q: float(np.linalg.norm(q)) > 0.1
)
rotations = quaternions.map(lambda q: Rotation.from_quat(q).as_matrix())


def pose(names: str, rotation: np.ndarray, translation: np.ndarray) -> PoseCoord:
    e, a, c, f, b, d = names.split()
    return PoseCoord.from_rotation_translation(e, a, c, f, b, d, b, rotation, translation)


def close(x: object, y: object, atol: float = 1e-9) -> None:
    np.testing.assert_allclose(np.asarray(x), np.asarray(y), atol=atol)


@given(rotations, vectors)
def test_pose_inverse_of_inverse(r: np.ndarray, p: np.ndarray) -> None:
    t = pose("e a C f b D", r, p)
    twice = t.inverse().inverse()
    assert twice.names == t.names
    close(twice, t)


@given(rotations, vectors)
def test_pose_compose_with_inverse_is_identity(r: np.ndarray, p: np.ndarray) -> None:
    t = pose("e a C f b D", r, p)
    identity = t.compose(t.inverse())
    assert identity.names == ("e", "a", "C", "e", "a", "C", "a")
    close(identity, np.eye(4))
    close(t.inverse().compose(t), np.eye(4))


@given(rotations, vectors, rotations, vectors, rotations, vectors)
@settings(max_examples=50)
def test_pose_compose_is_associative(r1, p1, r2, p2, r3, p3) -> None:
    a, b, c = pose("e a C f b D", r1, p1), pose("f b D g c E", r2, p2), pose("g c E h d F", r3, p3)
    left, right = a.compose(b).compose(c), a.compose(b.compose(c))
    assert left.names == right.names
    close(left, right)


@given(rotations, rotations)
def test_orientation_laws(r1: np.ndarray, r2: np.ndarray) -> None:
    o = OrientationCoord("a", "C", "b", "D", "b", r1)
    close(o.compose(o.inverse()), np.eye(3))
    close(o.inverse().inverse(), o)
    frame = OrientationCoord("a2", "C", "a", "C", "a", r2)
    back = o.change_orientation_frame(frame).change_orientation_frame(frame.inverse())
    assert back.names == o.names
    close(back, o)


@given(vectors, rotations)
def test_position_change_of_coordinate_frame_there_and_back(p: np.ndarray, r: np.ndarray) -> None:
    x = PositionCoord("e", "C", "f", "D", "r", p)
    turn = OrientationCoord("r", "X", "s", "Y", "s", r)
    back = x.change_coordinate_frame(turn).change_coordinate_frame(turn.inverse())
    assert back.names == x.names
    close(back, x)
    close(np.linalg.norm(np.asarray(x.change_coordinate_frame(turn))), np.linalg.norm(p))


@given(six_vectors, six_vectors, rotations, vectors)
def test_power_is_frame_and_point_invariant(
    twist: np.ndarray, wrench: np.ndarray, r: np.ndarray, p: np.ndarray
) -> None:
    t = TwistCoord("e", "C", "D", "r", twist)
    w = WrenchCoord("e", "C", "D", "r", wrench)
    turn = OrientationCoord("r", "X", "s", "Y", "s", r)
    move = PositionCoord("e2", "C", "e", "C", "r", p)
    power = t.power(w)
    scale = 1.0 + float(np.abs(twist).max() * np.abs(wrench).max() * (1 + np.abs(p).max()))
    moved = t.change_point(move).power(w.change_point(move))
    turned = t.change_coordinate_frame(turn).power(w.change_coordinate_frame(turn))
    assert abs(moved - power) <= 1e-9 * scale
    assert abs(turned - power) <= 1e-9 * scale


@given(six_vectors, vectors)
def test_twist_change_point_there_and_back(twist: np.ndarray, p: np.ndarray) -> None:
    t = TwistCoord("e", "C", "D", "r", twist)
    move = PositionCoord("e2", "C", "e", "C", "r", p)
    close(t.change_point(move).change_point(move.inverse()), t, atol=1e-8)


@given(rotations, vectors, six_vectors, st.floats(-10, 10))
@settings(max_examples=50)
def test_integrate_forward_and_back(r: np.ndarray, p: np.ndarray, twist, dt: float) -> None:
    t = pose("e a C f b D", r, p)
    v = TwistCoord("e", "C", "D", "b", twist)
    back = t.integrate(v, dt).integrate(v, -dt)
    close(back, t, atol=1e-6 * (1 + abs(dt) * float(np.abs(twist).max())))
    PoseCoord(*t.integrate(v, dt).names, np.asarray(t.integrate(v, dt)))  # still proper
