"""scipy's Rotation in and out of orientations and poses: by the matrix, single and batched."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from geotypes import OrientationCoord, PoseCoord
from geotypes._relations import REPRESENTATIONS
from geotypes_mypy._plugin import CONSTRUCTOR_METHODS

NAMES = ("a", "C", "b", "D", "b")
POSE = ("e", "a", "C", "f", "b", "D", "b")


def test_single_round_trip_keeps_the_rotation() -> None:
    rotation = Rotation.from_euler("xyz", [0.3, -1.2, 2.5])  # scipy lower case: extrinsic
    orientation = OrientationCoord.from_scipy(*NAMES, rotation)
    assert orientation.names == NAMES
    np.testing.assert_allclose(np.asarray(orientation), rotation.as_matrix(), atol=1e-15)
    # the same rotation as geotypes' own conventions read it
    np.testing.assert_allclose(orientation.as_quaternion_xyzw(), rotation.as_quat(canonical=True))
    np.testing.assert_allclose(orientation.as_rpy(), [0.3, -1.2, 2.5])
    back = orientation.as_scipy()
    assert isinstance(back, Rotation)
    assert back.approx_equal(rotation, atol=1e-14)


def test_batches_of_one_and_two_axes() -> None:
    rng = np.random.default_rng(0)
    rotations = Rotation.random(12, rng=rng)
    batch = OrientationCoord.from_scipy(*NAMES, rotations)
    assert batch.batch_shape == (12,)
    for i in range(12):
        np.testing.assert_allclose(np.asarray(batch[i]), rotations[i].as_matrix(), atol=1e-15)
    assert np.all(batch.as_scipy().approx_equal(rotations, atol=1e-14))
    matrices = rotations.as_matrix().reshape(3, 4, 3, 3)
    two_axes = OrientationCoord(*NAMES, matrices)
    try:  # scipy 1.17 and newer (Python 3.11 and newer) hold N-D rotations
        grid = Rotation.from_matrix(matrices)
    except ValueError:  # older: a clear refusal saying what to do, not scipy's words
        with pytest.raises(ValueError, match=r"shape \(3, 4\): it has more than one batch axis"):
            two_axes.as_scipy()
        assert two_axes[1].as_scipy().approx_equal(rotations[4:8], atol=1e-14).all()
        return
    assert OrientationCoord.from_scipy(*NAMES, grid).batch_shape == (3, 4)
    assert np.all(two_axes.as_scipy().approx_equal(grid, atol=1e-14))


def test_pose_twins() -> None:
    rng = np.random.default_rng(1)
    rotations = Rotation.random(5, rng=rng)
    translations = rng.normal(size=(5, 3))
    pose = PoseCoord.from_scipy_translation(*POSE, rotations, translations)
    assert pose.batch_shape == (5,)
    r, p = pose.as_rotation_translation()
    np.testing.assert_allclose(r, rotations.as_matrix(), atol=1e-15)
    np.testing.assert_array_equal(p, translations)
    rotation, translation = pose.as_scipy_translation()
    assert np.all(rotation.approx_equal(rotations, atol=1e-14))
    np.testing.assert_array_equal(translation, translations)
    single = PoseCoord.from_scipy_translation(*POSE, rotations[0], [1.0, 2.0, 3.0])
    np.testing.assert_allclose(np.asarray(single)[:3, 3], [1.0, 2.0, 3.0])
    # scipy's own rigid transforms agree: the active transform x -> R x + p
    point = rng.normal(size=3)
    np.testing.assert_allclose(
        (np.asarray(single) @ np.append(point, 1.0))[:3],
        rotations[0].apply(point) + np.array([1.0, 2.0, 3.0]),
    )


def test_not_a_rotation_is_a_clear_error() -> None:
    with pytest.raises(TypeError, match=r"from_scipy: rotation must be a scipy.*given ndarray"):
        OrientationCoord.from_scipy(*NAMES, np.eye(3))
    with pytest.raises(TypeError, match=r"from_quaternion_xyzw for scipy's as_quat"):
        PoseCoord.from_scipy_translation(*POSE, [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0])


def test_the_plugin_infers_literals_for_every_representation() -> None:
    for rep in REPRESENTATIONS:
        assert {f"from_{rep.name}", f"from_{rep.name}_translation"} <= CONSTRUCTOR_METHODS
