"""The checks of one float64 rotation or pose on Python floats decide as the array checks.

``check_numbers`` first tries a single float64 3x3 or 4x4 on Python floats; anything
it does not accept outright (a non-finite entry, an inexact bottom row, a rotation that
drifted, one that is not a rotation) goes to the array checks, which raise, project or
make exact. These tests hold the two paths to the same verdicts and numbers.
"""

from __future__ import annotations

import numpy as np
import pytest

from geotypes import OrientationCoord, PoseCoord, _validate
from geotypes._conventions import matrix_from_rotation_vector

POSE = ("e", "a", "C", "f", "b", "D", "b")
ORIENTATION = ("a", "C", "b", "D", "b")


def _pose(r: np.ndarray, p: tuple[float, float, float] = (1.0, 2.0, 3.0)) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = r
    t[:3, 3] = p
    return t


def _array_checks(shape: tuple[int, ...], value: np.ndarray) -> np.ndarray:
    """The array path alone (as before the Python-float path), on a copy."""
    array = _validate.check_array("x", "the numbers", shape, value, batch=True)
    if shape == (3, 3):
        _validate._check_rotation("x", "the numbers", array)
    else:
        _validate._check_homogeneous("x", array)
    return array


@pytest.mark.parametrize("seed", range(20))
def test_a_proper_rotation_is_accepted_unchanged_by_both(seed: int) -> None:
    r = matrix_from_rotation_vector(np.random.default_rng(seed).normal(size=3))
    for cls, names, value in ((OrientationCoord, ORIENTATION, r), (PoseCoord, POSE, _pose(r))):
        got = np.asarray(cls(*names, value))
        np.testing.assert_array_equal(got, _array_checks(value.shape, value))
        assert not got.flags.writeable
        assert not np.shares_memory(got, value)


def test_a_drifted_rotation_is_still_projected() -> None:
    r = matrix_from_rotation_vector(np.array([0.3, -0.2, 0.5])) * (1 + 1e-9)
    for cls, names, value in ((OrientationCoord, ORIENTATION, r), (PoseCoord, POSE, _pose(r))):
        got = np.asarray(cls(*names, value))
        rotation = got[:3, :3]
        assert np.abs(rotation.T @ rotation - np.eye(3)).max() <= 1e-14
        np.testing.assert_array_equal(got, _array_checks(value.shape, value))


def test_an_inexact_bottom_row_is_still_made_exact() -> None:
    value = _pose(np.eye(3))
    value[3, :3] = 1e-9
    got = np.asarray(PoseCoord(*POSE, value))
    assert got[3].tolist() == [0.0, 0.0, 0.0, 1.0]


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda t: t.__setitem__((0, 3), np.nan), "must be finite"),
        (lambda t: t.__setitem__((1, 3), np.inf), "must be finite"),
        (lambda t: t.__setitem__((0, 0), np.nan), "must be finite"),
        (lambda t: t.__setitem__((3, 0), 0.5), "bottom row"),
        (lambda t: t.__setitem__((0, 0), 2.0), "orthonormal"),
        (lambda t: t.__setitem__(slice(0, 3), -t[:3]), "reflection"),
    ],
)
def test_bad_single_poses_are_refused_with_the_array_checks_messages(change, message) -> None:
    value = _pose(matrix_from_rotation_vector(np.array([0.1, 0.2, 0.3])))
    change(value)
    with pytest.raises(ValueError, match=message) as ours:
        PoseCoord(*POSE, value)
    with pytest.raises(ValueError, match=message) as arrays:
        _array_checks((4, 4), value)
    assert str(ours.value) == str(arrays.value).replace("x:", "PoseCoord:", 1)


def test_the_tolerance_in_force_applies() -> None:
    r = matrix_from_rotation_vector(np.array([0.3, -0.2, 0.5]))
    r[0, 0] += 1e-5  # outside the default tolerance, inside 1e-4
    with pytest.raises(ValueError, match="orthonormal"):
        OrientationCoord(*ORIENTATION, r)
    with _validate.rotation_tolerance(1e-4):
        OrientationCoord(*ORIENTATION, r)
