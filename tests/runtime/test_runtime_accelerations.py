"""Accelerations (dynamics.md) against finite differences of bodies in smooth motion.

Three bodies C, D and E move in closed form w.r.t. the world W (a pose per
body, a function of time); every relation is built from finite differences of
their poses, straight from the definitions, and every vector is expressed in
one set of axes, the world's ``w``:

- the classical acceleration of e|C w.r.t. D: the second derivative of the
  position of the material point e of C, seen from D (in D's axes), rotated to ``w``;
- the angular velocity of C w.r.t. D from the derivative of the relative rotation,
  and its derivative in D, the angular acceleration;
- the spatial acceleration a' = a - w x v and the specific force f = a - g.

Then every operation of the contract is compared with the finite differences
of the motion it stands for, for both families (classical and spatial), and
hypothesis checks the composition and inversion laws on random numbers.
"""

from __future__ import annotations

import sys
from collections.abc import Callable

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from geotypes import (
    AngularAcceleration,
    AngularAccelerationCoord,
    AngularVelocity,
    AngularVelocityCoord,
    GravityCoord,
    LinearAcceleration,
    LinearAccelerationCoord,
    LinearVelocityCoord,
    OrientationCoord,
    PositionCoord,
    SemanticError,
    SpatialAccelerationCoord,
    SpecificForceCoord,
    TwistCoord,
)
from geotypes._errors import MissingArgumentsError

Array = np.ndarray
T0 = 0.7
G = np.array([0.0, 0.0, -9.81])  # the gravity of W, in the world's axes


def _rx(a: float) -> Array:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a: float) -> Array:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a: float) -> Array:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


#: Each body's pose w.r.t. the world at time t: (rotation, origin), smooth in t.
MOTION: dict[str, Callable[[float], tuple[Array, Array]]] = {
    "W": lambda t: (np.eye(3), np.zeros(3)),
    "C": lambda t: (
        _rz(0.9 * t + 0.3 * np.sin(2 * t)) @ _ry(0.4 * t * t) @ _rx(0.2),
        np.array([np.cos(t), 0.5 * t * t, np.sin(1.3 * t)]),
    ),
    "D": lambda t: (
        _rx(0.7 * t) @ _rz(0.5 * np.cos(t)),
        np.array([0.3 * t, np.sin(t), 0.2 * t**3]),
    ),
    "E": lambda t: (
        _ry(-0.6 * t + 0.1 * t * t) @ _rx(0.3 * np.sin(t)),
        np.array([np.exp(0.2 * t), -0.4 * t, 0.1]),
    ),
}
#: Material points by name: (body, location in the world at T0).
POINTS = {
    "e": ("C", np.array([0.4, -0.2, 0.9])),
    "e2": ("C", np.array([-0.3, 0.8, 0.1])),
}

H = 1e-3


def d1(f: Callable[[float], Array], t: float, h: float = H) -> Array:
    """First derivative, five-point central difference (error O(h^4))."""
    return (f(t - 2 * h) - 8 * f(t - h) + 8 * f(t + h) - f(t + 2 * h)) / (12 * h)


def d2(f: Callable[[float], Array], t: float, h: float = H) -> Array:
    """Second derivative, five-point central difference (error O(h^4))."""
    return (-f(t - 2 * h) + 16 * f(t - h) - 30 * f(t) + 16 * f(t + h) - f(t + 2 * h)) / (12 * h * h)


def _vee(m: Array) -> Array:
    return np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]]) / 2


def material(point: str, body: str) -> Callable[[float], Array]:
    """The world location over time of the point of ``body`` at ``point`` at T0."""
    rotation, origin = MOTION[body](T0)
    local = rotation.T @ (POINTS[point][1] - origin)
    return lambda t: MOTION[body](t)[1] + MOTION[body](t)[0] @ local


def seen_from(ref: str, x: Callable[[float], Array]) -> Callable[[float], Array]:
    """A world location over time as coordinates in ``ref``'s axes about its origin."""
    return lambda t: MOTION[ref](t)[0].T @ (x(t) - MOTION[ref](t)[1])


def in_world(ref: str, vector: Array) -> Array:
    """A vector in ``ref``'s axes at T0, in the world's."""
    return MOTION[ref](T0)[0] @ vector


def velocity(point: str, body: str, ref: str) -> Array:
    return in_world(ref, d1(seen_from(ref, material(point, body)), T0))


def acceleration(point: str, body: str, ref: str) -> Array:
    return in_world(ref, d2(seen_from(ref, material(point, body)), T0))


def _omega_in_ref(body: str, ref: str) -> Callable[[float], Array]:
    def relative(t: float) -> Array:
        return MOTION[ref](t)[0].T @ MOTION[body](t)[0]

    return lambda t: _vee(d1(relative, t, 1e-4) @ relative(t).T)


def angular_velocity(body: str, ref: str) -> Array:
    return in_world(ref, _omega_in_ref(body, ref)(T0))


def angular_acceleration(body: str, ref: str) -> Array:
    return in_world(ref, d1(_omega_in_ref(body, ref), T0))


# ------------------------------------------------------- relations from the motion


def ang_vel(body: str, ref: str) -> AngularVelocityCoord:
    return AngularVelocityCoord(body, ref, "w", angular_velocity(body, ref))


def lin_vel(point: str, body: str, ref: str) -> LinearVelocityCoord:
    return LinearVelocityCoord(point, body, ref, "w", velocity(point, body, ref))


def twist(point: str, body: str, ref: str) -> TwistCoord:
    return TwistCoord(
        point,
        body,
        ref,
        "w",
        linear=velocity(point, body, ref),
        angular=angular_velocity(body, ref),
    )


def ang_acc(body: str, ref: str) -> AngularAccelerationCoord:
    return AngularAccelerationCoord(body, ref, "w", angular_acceleration(body, ref))


def lin_acc(point: str, body: str, ref: str) -> LinearAccelerationCoord:
    return LinearAccelerationCoord(point, body, ref, "w", acceleration(point, body, ref))


def spatial(point: str, body: str, ref: str) -> SpatialAccelerationCoord:
    a = acceleration(point, body, ref)
    w = angular_velocity(body, ref)
    v = velocity(point, body, ref)
    numbers = np.concatenate((a - np.cross(w, v), angular_acceleration(body, ref)))
    return SpatialAccelerationCoord(point, body, ref, "w", numbers)


def lever(point: str, ref_point: str) -> PositionCoord:
    """The position of ``point`` w.r.t. ``ref_point`` (both of C) at T0."""
    return PositionCoord(point, "C", ref_point, "C", "w", POINTS[point][1] - POINTS[ref_point][1])


def close(relation: object, expected: Array, atol: float = 2e-6) -> None:
    np.testing.assert_allclose(np.asarray(relation), expected, atol=atol, rtol=1e-6)


# ------------------------------------------------------------------- the tests


def test_the_finite_differences_agree_with_the_rigid_body_formulas() -> None:
    # the motion model itself: a point of C moves as the rigid body formula says
    a_e, a_e2 = acceleration("e", "C", "W"), acceleration("e2", "C", "W")
    w, alpha = angular_velocity("C", "W"), angular_acceleration("C", "W")
    p = POINTS["e2"][1] - POINTS["e"][1]
    np.testing.assert_allclose(
        a_e2, a_e + np.cross(alpha, p) + np.cross(w, np.cross(w, p)), atol=2e-6
    )


def test_angular_acceleration_compose_inverse_and_change_of_frame() -> None:
    composed = ang_acc("C", "D").compose(ang_acc("D", "E"), ang_vel("D", "E"), ang_vel("C", "D"))
    assert composed.names == ("C", "E", "w")
    close(composed, angular_acceleration("C", "E"))
    inverse = ang_acc("C", "D").inverse()
    assert inverse.names == ("D", "C", "w")
    close(inverse, angular_acceleration("D", "C"))
    rotation = _rz(0.4) @ _rx(1.1)  # the axes of w in another set s
    to_s = OrientationCoord("w", "W", "s", "W", "s", rotation)
    close(
        ang_acc("C", "D").change_coordinate_frame(to_s), rotation @ angular_acceleration("C", "D")
    )


def test_linear_acceleration_change_point_compose_and_inverse() -> None:
    moved = lin_acc("e", "C", "D").change_point(
        lever("e2", "e"), ang_vel("C", "D"), ang_acc("C", "D")
    )
    assert moved.names == ("e2", "C", "D", "w")
    close(moved, acceleration("e2", "C", "D"))
    # e|C w.r.t. D, then e|D (the point of D coinciding with e) w.r.t. E: Coriolis
    composed = lin_acc("e", "C", "D").compose(
        LinearAccelerationCoord("e", "D", "E", "w", _coinciding_acceleration("e", "D", "E")),
        ang_vel("D", "E"),
        lin_vel("e", "C", "D"),
    )
    assert composed.names == ("e", "C", "E", "w")
    close(composed, acceleration("e", "C", "E"))
    inverse = lin_acc("e", "C", "D").inverse(ang_vel("C", "D"), lin_vel("e", "C", "D"))
    assert inverse.names == ("e", "D", "C", "w")
    close(inverse, _coinciding_acceleration("e", "D", "C"))
    # not the negation: the Coriolis term
    assert not np.allclose(np.asarray(inverse), -acceleration("e", "C", "D"), atol=1e-3)


def _coinciding_acceleration(point: str, body: str, ref: str) -> Array:
    """The acceleration w.r.t. ``ref`` of the point of ``body`` coinciding with ``point``."""
    rotation, origin = MOTION[body](T0)
    local = rotation.T @ (POINTS[point][1] - origin)

    def x(t: float) -> Array:
        return MOTION[body](t)[1] + MOTION[body](t)[0] @ local

    return in_world(ref, d2(seen_from(ref, x), T0))


def _coinciding_velocity(point: str, body: str, ref: str) -> Array:
    rotation, origin = MOTION[body](T0)
    local = rotation.T @ (POINTS[point][1] - origin)

    def x(t: float) -> Array:
        return MOTION[body](t)[1] + MOTION[body](t)[0] @ local

    return in_world(ref, d1(seen_from(ref, x), T0))


def _coinciding_twist(point: str, body: str, ref: str) -> TwistCoord:
    return TwistCoord(
        point,
        body,
        ref,
        "w",
        linear=_coinciding_velocity(point, body, ref),
        angular=angular_velocity(body, ref),
    )


def _coinciding_spatial(point: str, body: str, ref: str) -> SpatialAccelerationCoord:
    a = _coinciding_acceleration(point, body, ref)
    w = angular_velocity(body, ref)
    v = _coinciding_velocity(point, body, ref)
    numbers = np.concatenate((a - np.cross(w, v), angular_acceleration(body, ref)))
    return SpatialAccelerationCoord(point, body, ref, "w", numbers)


def test_linear_acceleration_change_of_coordinate_frame_is_a_rotation() -> None:
    rotation = _ry(0.3) @ _rz(-0.8)
    to_s = OrientationCoord("w", "W", "s", "W", "s", rotation)
    moved = lin_acc("e", "C", "D").change_coordinate_frame(to_s)
    assert moved.names == ("e", "C", "D", "s")
    close(moved, rotation @ acceleration("e", "C", "D"))


def test_spatial_acceleration_every_operation() -> None:
    s = spatial("e", "C", "D")
    # classical(V) and from_classical(L, Al, V) against the motion
    classical = s.classical(twist("e", "C", "D"))
    assert classical.names == ("e", "C", "D", "w")
    close(classical, acceleration("e", "C", "D"))
    built = SpatialAccelerationCoord.from_classical(
        lin_acc("e", "C", "D"), ang_acc("C", "D"), twist("e", "C", "D")
    )
    assert built.names == s.names
    close(built, np.asarray(s))
    angular = s.angular()
    assert angular.names == ("C", "D", "w")
    close(angular, angular_acceleration("C", "D"))
    # change_point: as a twist's (the spatial field), against the spatial acceleration at e2
    moved = s.change_point(lever("e2", "e"))
    assert moved.names == ("e2", "C", "D", "w")
    close(moved, np.asarray(spatial("e2", "C", "D")))
    # compose: C w.r.t. D with D w.r.t. E, all at e
    composed = s.compose(
        _coinciding_spatial("e", "D", "E"), _coinciding_twist("e", "D", "E"), twist("e", "C", "D")
    )
    assert composed.names == ("e", "C", "E", "w")
    close(composed, np.asarray(spatial("e", "C", "E")))
    # inverse: the negation (unlike the classical acceleration's)
    inverse = s.inverse()
    assert inverse.names == ("e", "D", "C", "w")
    close(inverse, np.asarray(_coinciding_spatial("e", "D", "C")))
    rotation = _rx(0.5) @ _rz(0.2)
    to_s = OrientationCoord("w", "W", "s", "W", "s", rotation)
    expected = np.concatenate([rotation @ part for part in np.asarray(s).reshape(2, 3)])
    close(s.change_coordinate_frame(to_s), expected)


def test_the_linear_part_of_a_spatial_acceleration_is_not_a_point_acceleration() -> None:
    # the DART / Pinocchio slip: a' differs from a by w x v
    s = np.asarray(spatial("e", "C", "D"))
    assert not np.allclose(s[:3], acceleration("e", "C", "D"), atol=1e-2)
    assert not hasattr(SpatialAccelerationCoord, "linear")


def test_specific_force_gravity_and_the_lever_arm() -> None:
    g = GravityCoord("W", "w", G)
    a = lin_acc("e", "C", "W")
    f = a.specific_force(g)
    assert f.names == ("e", "C", "W", "w")
    close(f, acceleration("e", "C", "W") - G)
    back = LinearAccelerationCoord.from_specific_force(f, g)
    assert back.names == a.names
    close(back, acceleration("e", "C", "W"))
    # an accelerometer at e moved to e2 of the same body: gravity is uniform
    moved = f.change_point(lever("e2", "e"), ang_vel("C", "W"), ang_acc("C", "W"))
    assert moved.names == ("e2", "C", "W", "w")
    close(moved, acceleration("e2", "C", "W") - G)
    rotation = _rz(1.0)
    to_s = OrientationCoord("w", "W", "s", "W", "s", rotation)
    close(g.change_coordinate_frame(to_s), rotation @ G)
    close(f.change_coordinate_frame(to_s), rotation @ (acceleration("e", "C", "W") - G))


def test_at_rest_an_accelerometer_reads_plus_g_up() -> None:
    # REP 145: at rest, z up, +9.81 along z
    rest = LinearAccelerationCoord("imu", "B", "W", "w", np.zeros(3))
    reading = rest.specific_force(GravityCoord("W", "w", G))
    np.testing.assert_allclose(np.asarray(reading), [0.0, 0.0, 9.81])


def test_gravity_in_another_frame_is_refused() -> None:
    a = LinearAccelerationCoord("imu", "B", "W", "base", np.zeros(3))
    with pytest.raises(SemanticError) as error:
        a.specific_force(GravityCoord("W", "imu", G))
    assert error.value.code == "geo-coord-frame"
    assert str(error.value) == (
        "LinearAccelerationCoord.specific_force: the coordinate frame of the subject must "
        'equal the coordinate frame of the argument (expected "imu", given "base")'
    )
    f = SpecificForceCoord("imu", "B", "W", "imu", np.zeros(3))
    with pytest.raises(SemanticError, match="argument 'gravity'") as error:
        LinearAccelerationCoord.from_specific_force(f, GravityCoord("W", "world", G))
    assert error.value.code == "geo-coord-frame"
    with pytest.raises(SemanticError) as error:
        LinearAccelerationCoord.from_specific_force(f, GravityCoord("Moon", "imu", G))
    assert error.value.code == "geo-body"


def test_inverse_without_velocities_explains_the_coriolis_term() -> None:
    message = (
        "LinearAccelerationCoord.inverse: the inverse of a classical acceleration is not its "
        "negation: it needs the angular velocity of the body w.r.t. the reference body and the "
        "velocity of the point (the Coriolis term 2 w x v): inverse(angular_velocity, velocity)"
    )
    a = lin_acc("e", "C", "D")
    for call in (lambda: a.inverse(), lambda: a.inverse(ang_vel("C", "D"))):
        with pytest.raises(MissingArgumentsError) as error:
            call()
        assert str(error.value) == message
        assert error.value.code == "geo-kind"
        assert isinstance(error.value, TypeError)  # as Python's own missing argument
    with pytest.raises(SemanticError, match=r"^LinearAcceleration\.inverse: the inverse"):
        LinearAcceleration("e", "C", "D").inverse()


#: Hints are notes (``add_note``), which Python 3.10 does not have: it shows none.
NOTES = sys.version_info >= (3, 11)


def notes(error: BaseException) -> list[str]:
    return list(getattr(error, "__notes__", []))


def test_a_spatial_acceleration_where_a_classical_one_is_expected_hints_at_classical() -> None:
    s = spatial("e", "C", "D")
    with pytest.raises(SemanticError) as error:
        lin_acc("e", "C", "D").compose(s, ang_vel("D", "E"), lin_vel("e", "C", "D"))
    assert error.value.code == "geo-kind"
    assert str(error.value) == (
        "LinearAccelerationCoord.compose: the argument 'other' must be a "
        "LinearAccelerationCoord, given SpatialAccelerationCoord"
    )
    hints = [
        "hint: a SpatialAccelerationCoord is not a LinearAccelerationCoord: "
        "SpatialAccelerationCoord.classical(twist) gives one",
        "hint: SpatialAccelerationCoord.from_classical(linear, angular, twist) converts the "
        "other way round",
    ]
    assert notes(error.value) == (hints if NOTES else [])
    with pytest.raises(SemanticError) as error:
        s.compose(lin_acc("e", "D", "E"), twist("e", "D", "E"), twist("e", "C", "D"))
    hint = (
        "hint: a LinearAccelerationCoord is not a SpatialAccelerationCoord: "
        "SpatialAccelerationCoord.from_classical(linear, angular, twist) builds one from it"
    )
    assert notes(error.value)[:1] == ([hint] if NOTES else [])


def test_semantic_level_names_only() -> None:
    composed = AngularAcceleration("C", "D").compose(
        AngularAcceleration("D", "E"),
        AngularVelocity("D", "E"),
        AngularVelocity("C", "D"),
    )
    assert composed.names == ("C", "E")
    with pytest.raises(SemanticError) as error:
        AngularAcceleration("C", "D").compose(
            AngularAcceleration("D", "E"), AngularVelocity("X", "E"), AngularVelocity("C", "D")
        )
    assert str(error.value) == (
        "AngularAcceleration.compose: the body of the argument 'other_angular_velocity' must "
        'equal the body of the argument \'other\' (expected "D", given "X")'
    )


def test_batches_equal_each_relation() -> None:
    a = lin_acc("e", "C", "D")
    w, v = ang_vel("C", "D"), lin_vel("e", "C", "D")
    batch = LinearAccelerationCoord(
        "e", "C", "D", "w", np.stack([np.asarray(a)] * 4) * [[1], [2], [3], [4]]
    )
    inverse = batch.inverse(w, v)
    for k in range(4):
        single = LinearAccelerationCoord("e", "C", "D", "w", np.asarray(a) * (k + 1)).inverse(w, v)
        np.testing.assert_allclose(np.asarray(inverse[k]), np.asarray(single))


# ----------------------------------------------------------- laws (hypothesis)

vectors = arrays(np.float64, 3, elements=st.floats(-10, 10, allow_nan=False))


def _w(body: str, ref: str, x: Array) -> AngularVelocityCoord:
    return AngularVelocityCoord(body, ref, "r", x)


def _v(body: str, ref: str, x: Array) -> LinearVelocityCoord:
    return LinearVelocityCoord("e", body, ref, "r", x)


def _a(body: str, ref: str, x: Array) -> LinearAccelerationCoord:
    return LinearAccelerationCoord("e", body, ref, "r", x)


def _tw(body: str, ref: str, v: Array, w: Array) -> TwistCoord:
    return TwistCoord("e", body, ref, "r", linear=v, angular=w)


def _sp(body: str, ref: str, a: Array, alpha: Array) -> SpatialAccelerationCoord:
    return SpatialAccelerationCoord("e", body, ref, "r", np.concatenate((a, alpha)))


@settings(max_examples=40, deadline=None)
@given(vectors, vectors, vectors)
def test_classical_inverse_composed_with_itself_is_zero_and_involutive(
    a: Array, w: Array, v: Array
) -> None:
    acc = _a("C", "D", a)
    inverse = acc.inverse(_w("C", "D", w), _v("C", "D", v))
    zero = acc.compose(inverse, _w("D", "C", -w), _v("C", "D", v))
    assert zero.names == ("e", "C", "C", "r")
    np.testing.assert_allclose(np.asarray(zero), 0.0, atol=1e-9)
    again = inverse.inverse(_w("D", "C", -w), _v("D", "C", -v))
    np.testing.assert_allclose(np.asarray(again), a, atol=1e-9)


@settings(max_examples=40, deadline=None)
@given(vectors, vectors, vectors, vectors, vectors, vectors, vectors)
def test_classical_composition_is_associative(
    a1: Array, a2: Array, a3: Array, w2: Array, w3: Array, v1: Array, v2: Array
) -> None:
    # e|C/D, e|D/E, e|E/F with the velocities each compose step needs
    c_d, d_e, e_f = _a("C", "D", a1), _a("D", "E", a2), _a("E", "F", a3)
    left = c_d.compose(d_e, _w("D", "E", w2), _v("C", "D", v1)).compose(
        e_f, _w("E", "F", w3), _v("C", "E", v1 + v2)
    )
    right = c_d.compose(
        d_e.compose(e_f, _w("E", "F", w3), _v("D", "E", v2)),
        _w("D", "F", w2 + w3),
        _v("C", "D", v1),
    )
    assert left.names == right.names == ("e", "C", "F", "r")
    np.testing.assert_allclose(np.asarray(left), np.asarray(right), atol=1e-8)


@settings(max_examples=40, deadline=None)
@given(*(vectors for _ in range(9)))
def test_spatial_composition_is_associative_and_inverse_cancels(
    a1: Array,
    a2: Array,
    a3: Array,
    al1: Array,
    al2: Array,
    al3: Array,
    v1: Array,
    v2: Array,
    v3: Array,
) -> None:
    w1, w2, w3 = al1[::-1], al2[::-1], al3[::-1]  # some angular velocities
    t1, t2, t3 = _tw("C", "D", v1, w1), _tw("D", "E", v2, w2), _tw("E", "F", v3, w3)
    s1, s2, s3 = _sp("C", "D", a1, al1), _sp("D", "E", a2, al2), _sp("E", "F", a3, al3)
    left = s1.compose(s2, t2, t1).compose(s3, t3, t1.compose(t2))
    right = s1.compose(s2.compose(s3, t3, t2), t2.compose(t3), t1)
    assert left.names == right.names == ("e", "C", "F", "r")
    np.testing.assert_allclose(np.asarray(left), np.asarray(right), atol=1e-7)
    zero = s1.compose(s1.inverse(), t1.inverse(), t1)
    np.testing.assert_allclose(np.asarray(zero), 0.0, atol=1e-9)


@settings(max_examples=40, deadline=None)
@given(vectors, vectors, vectors, vectors)
def test_classical_and_spatial_round_trip_and_agree_on_compose(
    a: Array, alpha: Array, v: Array, w: Array
) -> None:
    t = _tw("C", "D", v, w)
    lin = _a("C", "D", a)
    ang = AngularAccelerationCoord("C", "D", "r", alpha)
    s = SpatialAccelerationCoord.from_classical(lin, ang, t)
    np.testing.assert_allclose(np.asarray(s.classical(t)), a, atol=1e-9)
    np.testing.assert_allclose(np.asarray(s.angular()), alpha, atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(vectors, vectors, vectors, vectors, vectors)
def test_both_families_compose_to_the_same_motion(
    a1: Array, a2: Array, v1: Array, w1: Array, w2: Array
) -> None:
    # the classical compose and the spatial compose say the same about e|C w.r.t. E
    v2 = np.cross(w2, v1) * 0.5
    alpha1, alpha2 = w2 * 0.3, w1 * 0.7
    t1, t2 = _tw("C", "D", v1, w1), _tw("D", "E", v2, w2)
    classical = _a("C", "D", a1).compose(_a("D", "E", a2), _w("D", "E", w2), _v("C", "D", v1))
    angular = AngularAccelerationCoord("C", "D", "r", alpha1).compose(
        AngularAccelerationCoord("D", "E", "r", alpha2), _w("D", "E", w2), _w("C", "D", w1)
    )
    s1 = SpatialAccelerationCoord.from_classical(
        _a("C", "D", a1), AngularAccelerationCoord("C", "D", "r", alpha1), t1
    )
    s2 = SpatialAccelerationCoord.from_classical(
        _a("D", "E", a2), AngularAccelerationCoord("D", "E", "r", alpha2), t2
    )
    spatial_ce = s1.compose(s2, t2, t1)
    t_ce = t1.compose(t2)
    np.testing.assert_allclose(
        np.asarray(spatial_ce.classical(t_ce)), np.asarray(classical), atol=1e-7
    )
    np.testing.assert_allclose(np.asarray(spatial_ce.angular()), np.asarray(angular), atol=1e-9)


@settings(max_examples=40, deadline=None)
@given(vectors, vectors, vectors, vectors)
def test_change_point_there_and_back(a: Array, w: Array, alpha: Array, p: Array) -> None:
    acc = _a("C", "D", a)
    there = acc.change_point(
        PositionCoord("e2", "C", "e", "C", "r", p),
        _w("C", "D", w),
        AngularAccelerationCoord("C", "D", "r", alpha),
    )
    back = there.change_point(
        PositionCoord("e", "C", "e2", "C", "r", -p),
        _w("C", "D", w),
        AngularAccelerationCoord("C", "D", "r", alpha),
    )
    np.testing.assert_allclose(
        np.asarray(back), a, atol=1e-7 * (1 + np.abs(w).max() ** 2 * np.abs(p).max())
    )
