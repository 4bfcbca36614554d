"""Arithmetic of like relations (second edition): names kept, numbers as numpy's, with k
on either side, a numpy scalar or array on the left included; mistakes are clear errors."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from geotypes import (
    LinearVelocityCoord,
    OrientationCoord,
    PoseCoord,
    Position,
    PositionCoord,
    SemanticError,
    TwistCoord,
    WrenchCoord,
    rules,
)

FINITE = st.floats(-1e3, 1e3, allow_nan=False)
VECTORS = {3: arrays(np.float64, 3, elements=FINITE), 6: arrays(np.float64, 6, elements=FINITE)}
NONZERO = FINITE.filter(lambda k: abs(k) > 1e-3)


def twist(numbers: object, point: str = "e") -> TwistCoord:  # type: ignore[type-arg]
    return TwistCoord(point, "C", "D", "r", numbers)


@given(VECTORS[6], VECTORS[6], NONZERO)
def test_like_twists_add_subtract_scale(x: np.ndarray, y: np.ndarray, k: float) -> None:
    a, b = twist(x), twist(y)
    for result, expected in [
        (a + b, x + y),
        (a - b, x - y),
        (k * a, k * x),
        (a * k, x * k),
        (a / k, x / k),
        (np.float64(k) * a, k * x),
        (np.array(k) * a, k * x),
    ]:
        assert type(result) is TwistCoord
        assert result.names == a.names
        np.testing.assert_array_equal(np.asarray(result), expected)


def test_every_vector_relation_has_the_arithmetic() -> None:
    owners = {op.owner for op in rules.OPERATIONS.values() if op.name == "__add__"}
    assert owners == {
        "PositionCoord",
        "LinearVelocityCoord",
        "AngularVelocityCoord",
        "TwistCoord",
        "ForceCoord",
        "TorqueCoord",
        "WrenchCoord",
        # dynamics.md: arithmetic of like relations follows semantics.md
        "AngularAccelerationCoord",
        "LinearAccelerationCoord",
        "SpatialAccelerationCoord",
        "SpecificForceCoord",
        "GravityCoord",
    }


def test_a_batch_factor_scales_each_relation() -> None:
    batch = LinearVelocityCoord("e", "C", "D", "r", [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    factors = np.array([2.0, -1.0])
    for result in (factors * batch, batch * factors, batch / (1.0 / factors)):
        assert result.names == batch.names
        np.testing.assert_allclose(np.asarray(result), [[2.0, 4.0, 6.0], [-4.0, -5.0, -6.0]])
    single = LinearVelocityCoord("e", "C", "D", "r", [1.0, 2.0, 3.0])
    assert (factors * single).batch_shape == (2,)
    with pytest.raises(ValueError, match=r"does not broadcast over the batch shape \(2,\)"):
        batch * np.array([1.0, 2.0, 3.0])


def test_every_name_must_be_equal() -> None:
    a = twist([0.0] * 6)
    with pytest.raises(SemanticError, match="the point of the argument must equal") as caught:
        a + twist([0.0] * 6, point="g")
    assert caught.value.code == "geo-point"
    moved = TwistCoord("e", "C", "D", "s", [0.0] * 6)
    with pytest.raises(SemanticError) as caught:
        a - moved
    assert caught.value.code == "geo-coord-frame"
    wrench = WrenchCoord("e", "C", "D", "r", [0.0] * 6)
    with pytest.raises(SemanticError, match="the argument must be a TwistCoord, given Wrench"):
        a + wrench  # type: ignore[operator]


@pytest.mark.parametrize(
    ("factor", "error", "match"),
    [
        (0.0, ZeroDivisionError, "must be non-zero"),
        (np.array([1.0, 0.0]), ZeroDivisionError, "must be non-zero"),
        (float("nan"), ValueError, "must be finite"),
        (True, TypeError, "real number or an array of them, given bool"),
        ("2", TypeError, "given str"),
        (np.array(["a"]), TypeError, "given ndarray"),
    ],
)
def test_bad_factors_are_clear_errors(factor: object, error: type, match: str) -> None:
    a = twist([1.0] * 6)
    with pytest.raises(error, match=match):
        a / factor  # type: ignore[operator]


def test_no_unary_minus_and_no_arithmetic_on_orientations_or_poses() -> None:
    a = twist([1.0] * 6)
    with pytest.raises(TypeError, match=r"no unary minus .* use inverse\(\)"):
        _ = -a  # type: ignore[operator]
    pose = PoseCoord("e", "a", "C", "f", "b", "D", "b", np.eye(4))
    orientation = OrientationCoord("a", "C", "b", "D", "b", np.eye(3))
    for relation in (pose, orientation):
        with pytest.raises(TypeError, match=r"has no arithmetic: .* use compose"):
            relation + relation  # type: ignore[operator]
        with pytest.raises(TypeError, match="has no arithmetic"):
            2.0 * relation  # type: ignore[operator]
        with pytest.raises(TypeError, match="has no arithmetic"):
            np.float64(2.0) * relation  # numpy steps aside, and poses do not scale
    with pytest.raises(TypeError, match="Position has no arithmetic"):
        Position("e", "C", "f", "D") - Position("e", "C", "f", "D")  # type: ignore[operator]
    with pytest.raises(TypeError):
        np.array([1.0, 2.0, 3.0]) + PositionCoord("e", "C", "f", "D", "r", [1.0, 2.0, 3.0])


def test_numpy_reads_the_numbers_explicitly() -> None:
    a = PositionCoord("e", "C", "f", "D", "r", [3.0, 4.0, 0.0])
    assert np.linalg.norm(np.asarray(a)) == 5.0
    with pytest.raises(TypeError):
        np.add(a, a)  # a ufunc on relations would drop the names
