"""scipy's ``Rotation`` in and out of orientations and poses (scipy imported lazily).

A ``scipy.spatial.transform.Rotation`` is an active rotation, like geotypes'
matrices: ``Rotation.as_matrix()`` is the matrix whose columns are the rotated
frame's axes in the reference frame. Crossing over by the matrix leaves no
quaternion order (scipy's ``as_quat()`` is xyzw) or Euler case (scipy's
"xyz" is extrinsic, "XYZ" intrinsic) to get wrong. A Rotation holding N (or
N x M, scipy 1.17 and newer) rotations gives a batch, and a batch gives one Rotation
holding them all.
scipy is an optional extra: ``pip install 'geotypes-rigid[scipy]'``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["matrix_of_rotation", "rotation_from_matrix"]

_INSTALL = "pip install 'geotypes-rigid[scipy]'"


def _rotation_class() -> Any:
    try:
        from scipy.spatial.transform import Rotation
    except ImportError:
        raise ImportError(f"scipy rotations need scipy: {_INSTALL}") from None
    return Rotation


def matrix_of_rotation(label: str, rotation: object) -> NDArray[np.float64]:
    """The matrices (..., 3, 3) of a scipy ``Rotation``; TypeError for anything else."""
    rotation_class = _rotation_class()
    if not isinstance(rotation, rotation_class):
        hint = ""
        if isinstance(rotation, (np.ndarray, list, tuple)):
            hint = (
                " (for numbers use the constructor with a matrix, or from_quaternion_xyzw "
                "for scipy's as_quat())"
            )
        raise TypeError(
            f"{label}: rotation must be a scipy.spatial.transform.Rotation, given "
            f"{type(rotation).__name__}{hint}"
        )
    matrix: NDArray[np.float64] = np.asarray(rotation.as_matrix(), dtype=np.float64)
    return matrix


def rotation_from_matrix(r: NDArray[np.float64]) -> Any:
    """One scipy ``Rotation`` of the matrices (..., 3, 3).

    A batch of more than one axis needs scipy 1.17 or newer (N-D rotations; scipy 1.17
    needs Python 3.11): older releases hold rotations along one axis only, and refuse
    the matrices in words of their own, so the refusal here says what to do.
    """
    try:
        return _rotation_class().from_matrix(r)
    except ValueError:
        if r.ndim <= 3:  # one batch axis at most: scipy's own refusal stands
            raise
        import scipy

        raise ValueError(
            f"a scipy Rotation of a batch of shape {r.shape[:-2]}: it has more than one "
            f"batch axis, and scipy {scipy.__version__} holds rotations along one axis only "
            f"(scipy 1.17 and newer hold more); flatten the batch to one axis first, e.g. "
            f"by x[i] or by building it from np.asarray(x).reshape(-1, *np.shape(x)[-2:])"
        ) from None


def as_given(matrix: NDArray[np.float64]) -> NDArray[np.float64]:
    """The matrices of a Rotation, already proper rotations."""
    return matrix
