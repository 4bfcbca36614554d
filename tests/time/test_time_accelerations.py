"""Accelerations at stamps: stored acceleration series, and ``estimate=Difference`` of
stored twists (dynamics.md, "Where accelerations come from and go"): a body or a spatial
twist differentiates to a spatial acceleration, a mixed twist to the classical pair, an
angular velocity in a frame of either body to its angular acceleration; a frame fixed to
a third body is refused.

The motion is exact and independent of geotypes' kernels: the Tool turns about a fixed
world axis u by theta(t) = theta0 + w0 t + alpha0 t^2 / 2 while its origin moves by
p(t) = p0 + v0 t + a0 t^2 / 2 (world coordinates). Its twists are sampled from their
closed forms; the expected accelerations are the definitions of dynamics.md (the
classical a0 and alpha0 u; a' = a_e - w x v_e), not the derivative identities the
estimate relies on.
"""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from geotypes import (
    AngularAccelerationCoord,
    AngularVelocityCoord,
    Difference,
    LinearAccelerationCoord,
    LinearVelocityCoord,
    SpatialAccelerationCoord,
    TemporalRelationGraph,
    TwistCoord,
)
from geotypes.graph._time_errors import TimeError

U = np.array([1.0, 2.0, 2.0]) / 3.0  # the fixed world axis
THETA0, W0, ALPHA0 = 0.3, 0.8, -1.7
P0, V0, A0 = np.array([1.0, -2.0, 0.5]), np.array([0.4, 0.1, -0.3]), np.array([0.2, -0.6, 1.1])
R0 = Rotation.from_rotvec([0.2, -0.4, 0.1]).as_matrix()
STEP = 10**6  # 1 ms
STAMPS = np.arange(0, 2 * 10**9 + 1, STEP, dtype=np.int64)


def state(t: Any) -> dict[str, Any]:
    """The exact motion at times t (s): R, p, their rates and accelerations (world)."""
    t = np.asarray(t, dtype=float)
    theta = THETA0 + W0 * t + 0.5 * ALPHA0 * t * t
    rate = W0 + ALPHA0 * t
    r = Rotation.from_rotvec(theta[:, None] * U).as_matrix() @ R0
    p = P0 + V0 * t[:, None] + 0.5 * A0 * (t * t)[:, None]
    v = V0 + A0 * t[:, None]
    w = rate[:, None] * U
    alpha = np.broadcast_to(ALPHA0 * U, w.shape)
    a = np.broadcast_to(A0, v.shape)
    return {"r": r, "p": p, "v": v, "w": w, "alpha": alpha, "a": a}


def body(x: Any, r: Any) -> Any:
    """World vectors x in the Tool's frame: R^T x."""
    return np.einsum("nji,nj->ni", r, x)


def twists(form: str, t: Any) -> Any:
    """The twist of the Tool w.r.t. World in ``form`` at times t, from the closed forms."""
    s = state(t)
    if form == "mixed":  # point t|Tool, frame [w]
        return np.hstack((s["v"], s["w"]))
    if form == "body":  # point t|Tool, frame [t]
        return np.hstack((body(s["v"], s["r"]), body(s["w"], s["r"])))
    # spatial: the point of the Tool at the world origin, frame [w]
    return np.hstack((s["v"] - np.cross(s["w"], s["p"]), s["w"]))


def expected(form: str, t: Any) -> Any:
    """The accelerations of dynamics.md's definitions at times t."""
    s = state(t)
    w, alpha, a, v, p = s["w"], s["alpha"], s["a"], s["v"], s["p"]
    if form == "mixed":
        return np.hstack((a, alpha))  # classical, angular
    if form == "body":  # a' = a_e - w x v_e at the origin of the Tool, in [t]
        return np.hstack((body(a - np.cross(w, v), s["r"]), body(alpha, s["r"])))
    # the material point of the Tool at the world origin: v_o = v + w x (0 - p)
    v_o = v - np.cross(w, p)
    a_o = a - np.cross(alpha, p) - np.cross(w, np.cross(w, p))
    return np.hstack((a_o - np.cross(w, v_o), alpha))


NAMES = {
    "mixed": ("t", "Tool", "World", "w"),
    "body": ("t", "Tool", "World", "t"),
    "spatial": ("w", "Tool", "World", "w"),
}


def graph(*forms: str) -> TemporalRelationGraph:
    tg = TemporalRelationGraph()
    tg.attach("Tool", points=["t"], orientation_frames=["t"])
    tg.attach("World", points=["w"], orientation_frames=["w"])
    tg.attach("Camera", points=["c"], orientation_frames=["c"])
    for form in forms:
        tg.add_series(TwistCoord(*NAMES[form], twists(form, STAMPS * 1e-9)), STAMPS)
    return tg


AT = np.array([5 * 10**8, 10**9 + 7 * STEP, 15 * 10**8])  # stamps of samples


@pytest.mark.parametrize("form", ["body", "spatial"])
def test_body_and_spatial_twists_differentiate_to_spatial_accelerations(form: str) -> None:
    tg = graph(form)
    names = NAMES[form]
    got = tg.spatial_acceleration(*names, at=AT, estimate=Difference(2 * STEP))
    assert isinstance(got.relation, SpatialAccelerationCoord)
    assert got.relation.names == names
    assert np.array_equal(got.stamp, AT)
    np.testing.assert_allclose(np.asarray(got.relation), expected(form, AT * 1e-9), atol=1e-5)
    assert got.source is not None
    assert got.source.startswith("finite difference of TwistCoord (twist of ")
    assert f"({form} form)" in got.source
    one = tg.spatial_acceleration(*names, at=int(AT[1]), estimate=Difference(2 * STEP))
    assert one.stamp == int(AT[1])
    assert f"over [{int(AT[1]) - STEP}, {int(AT[1]) + STEP}]" in str(one.source)
    assert np.array_equal(np.asarray(one.relation), np.asarray(got.relation)[1])


@pytest.mark.parametrize("form", ["body", "spatial"])
def test_central_differences_converge_as_dt_squared(form: str) -> None:
    tg = graph(form)
    t = np.array([10**9])
    errors = []
    for interval in (80 * STEP, 40 * STEP, 20 * STEP):
        got = tg.spatial_acceleration(*NAMES[form], at=t, estimate=Difference(interval))
        errors.append(np.abs(np.asarray(got.relation) - expected(form, t * 1e-9)).max())
    assert errors[0] > 1e-6  # not exact: the twist is not linear in t
    for coarse, fine in itertools.pairwise(errors):
        assert 3.6 < coarse / fine < 4.4  # halving dt quarters the error


def test_mixed_twist_differentiates_to_the_classical_pair() -> None:
    tg = graph("mixed")
    interval = Difference(10 * STEP)
    linear = tg.linear_acceleration("t", "Tool", "World", "w", at=AT, estimate=interval)
    angular = tg.angular_acceleration("Tool", "World", "w", at=AT, estimate=interval)
    assert isinstance(linear.relation, LinearAccelerationCoord)
    assert isinstance(angular.relation, AngularAccelerationCoord)
    want = expected("mixed", AT * 1e-9)
    np.testing.assert_allclose(np.asarray(linear.relation), want[:, :3], atol=1e-9)
    np.testing.assert_allclose(np.asarray(angular.relation), want[:, 3:], atol=1e-9)
    assert "(mixed form)" in str(linear.source)


def test_angular_velocity_in_the_body_frame_differentiates_to_its_acceleration() -> None:
    """d/dt (R^T w) = R^T alpha: [w] w = 0, so the body frame is allowed."""
    tg = graph("body")
    got = tg.angular_acceleration("Tool", "World", "t", at=AT, estimate=Difference(2 * STEP))
    s = state(AT * 1e-9)
    np.testing.assert_allclose(np.asarray(got.relation), body(s["alpha"], s["r"]), atol=1e-6)
    assert "(body form)" in str(got.source)


def test_stored_vector_series_differentiate() -> None:
    tg = TemporalRelationGraph()
    tg.attach("Tool", points=["t"], orientation_frames=["t"])
    tg.attach("World", points=["w"], orientation_frames=["w"])
    s = state(STAMPS * 1e-9)
    tg.add_series(LinearVelocityCoord("t", "Tool", "World", "w", s["v"]), STAMPS)
    tg.add_series(AngularVelocityCoord("Tool", "World", "w", s["w"]), STAMPS)
    got = tg.linear_acceleration("t", "Tool", "World", "w", at=10**9, estimate=Difference(STEP))
    np.testing.assert_allclose(np.asarray(got.relation), A0, atol=1e-9)
    assert got.stamp == 10**9 - STEP // 2 + STEP // 2
    angular = tg.angular_acceleration("Tool", "World", "w", at=10**9, estimate=Difference(STEP))
    np.testing.assert_allclose(np.asarray(angular.relation), ALPHA0 * U, atol=1e-9)


def test_stored_accelerations_are_preferred_and_interpolated() -> None:
    tg = graph("mixed")
    values = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]])
    tg.add_series(AngularAccelerationCoord("Tool", "World", "w", values), np.array([0, 10**9]))
    got = tg.angular_acceleration("Tool", "World", "w", at=25 * 10**7, estimate=Difference(STEP))
    assert got.source is None
    np.testing.assert_allclose(np.asarray(got.relation), [0.25, 0.5, 0.75], atol=1e-15)
    batch = tg.angular_acceleration("Tool", "World", "w", at=np.array([25 * 10**7, 10**9]))
    np.testing.assert_allclose(np.asarray(batch.relation)[0], [0.25, 0.5, 0.75], atol=1e-15)


def test_arrays_of_stamps_equal_single_stamps() -> None:
    at = np.array([3 * 10**8 + 123, 10**9, 17 * 10**8 + 999_999])  # between samples too
    for form, kind, names in (
        ("body", "spatial_acceleration", NAMES["body"]),
        ("spatial", "spatial_acceleration", NAMES["spatial"]),
        ("mixed", "linear_acceleration", NAMES["mixed"]),
        ("mixed", "angular_acceleration", ("Tool", "World", "w")),
    ):
        query = getattr(graph(form), kind)
        batch = query(*names, at=at, estimate=Difference(4 * STEP + 1))
        for i, t in enumerate(at.tolist()):
            one = query(*names, at=t, estimate=Difference(4 * STEP + 1))
            assert one.stamp == batch.stamp[i]
            np.testing.assert_allclose(
                np.asarray(one.relation), np.asarray(batch.relation)[i], rtol=0, atol=1e-12
            )


def moving(tg: TemporalRelationGraph, kind: str, names: tuple[str, ...]) -> Any:
    with pytest.raises(TimeError) as caught:
        getattr(tg, kind)(*names, at=10**9, estimate=Difference(STEP))
    return caught.value


@pytest.mark.parametrize(
    ("kind", "names", "relation", "fixed_to"),
    [
        (
            "spatial_acceleration",
            ("t", "Tool", "World", "c"),
            "twist of t|Tool w.r.t. World",
            '"Tool" (a body twist) or "World" (a spatial twist)',
        ),
        (
            "linear_acceleration",
            ("t", "Tool", "World", "t"),
            "linear velocity of t|Tool w.r.t. World",
            'the reference body "World"',
        ),
        (
            "angular_acceleration",
            ("Tool", "World", "c"),
            "angular velocity of Tool w.r.t. World",
            '"Tool" or "World"',
        ),
    ],
)
def test_a_frame_fixed_to_a_third_body_is_refused(
    kind: str, names: tuple[str, ...], relation: str, fixed_to: str
) -> None:
    error = moving(graph("body"), kind, names)
    assert error.code == "geo-time-moving-frame"
    assert error.relation == relation
    assert error.coord_frame == names[-1]
    frame_body = '"Camera"' if names[-1] == "c" else '"Tool"'
    assert str(error) == (
        f"TemporalRelationGraph.{kind}: differentiating the {relation} in the coordinate "
        f'frame "{names[-1]}", which is fixed to {frame_body}, not to {fixed_to}: the '
        "derivative of a vector in a moving frame is not its acceleration (ask it in a frame "
        f"of {fixed_to} and change the coordinate frame afterwards)"
    )


@pytest.mark.parametrize(
    ("kind", "names", "words"),
    [
        ("spatial_acceleration", ("t", "Tool", "World", "w"), "differentiates to the classical"),
        ("spatial_acceleration", ("w", "Tool", "World", "t"), "the derivative of no twist form"),
        ("linear_acceleration", ("w", "Tool", "World", "w"), 'must be fixed to "Tool"'),
    ],
)
def test_forms_that_are_no_derivative_refused(
    kind: str, names: tuple[str, ...], words: str
) -> None:
    error = moving(graph("body"), kind, names)
    assert error.code == "geo-time-estimate"
    assert words in str(error)
    assert error.needed is not None
    assert error.needed.startswith(kind.title().replace("_", "") + "Coord (")


def test_an_acceleration_estimate_must_be_declared_and_stay_in_the_data() -> None:
    tg = graph("body")
    with pytest.raises(TimeError) as missing:
        tg.spatial_acceleration(*NAMES["body"], at=10**9)
    assert missing.value.code == "geo-time-estimate"
    assert "not derivable from stored accelerations" in str(missing.value)
    assert "estimate from the stored velocities" in str(missing.value)
    with pytest.raises(TimeError) as outside:
        tg.spatial_acceleration(*NAMES["body"], at=STEP, estimate=Difference(4 * STEP))
    error = outside.value
    assert error.code == "geo-time-estimate"
    assert error.needed == f"[{-STEP}, {3 * STEP}]"
    assert error.window == (0, 2 * 10**9)
    assert "past" in str(error)


def test_explain_shows_the_estimate() -> None:
    tg = graph("body")
    text = tg.explain(
        "spatial_acceleration", *NAMES["body"], at=10**9, estimate=Difference(2 * STEP)
    )
    first = text.splitlines()[0]
    assert first.startswith('# estimate: "body" finite difference of the TwistCoord (twist of')
    assert f"over [t - {STEP}, t + {STEP}] ns, stamped at t" in first
    assert "(the derivative of the twist in its body form)" in first
    assert "interpolation 'linear'" in text


def test_a_frame_of_no_known_body_is_refused() -> None:
    tg = TemporalRelationGraph()
    tg.attach("Tool", points=["t"])
    tg.add_series(TwistCoord("t", "Tool", "World", "q", np.zeros((3, 6))), np.array([0, 10, 20]))
    with pytest.raises(TimeError) as caught:
        tg.spatial_acceleration("t", "Tool", "World", "q", at=10, estimate=Difference(10))
    assert caught.value.code == "geo-time-estimate"
    assert 'the coordinate frame "q" is fixed to no body the graph knows' in str(caught.value)
