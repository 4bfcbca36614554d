"""Validation of what enters a relation: names, numbers and float parameters.

Numbers are copied on the way in (the caller's array is never aliased), turned
into float64 and checked: the shape of the relation (optionally with leading
batch axes), finite values, and for orientations and poses a proper rotation
matrix within the rotation tolerance (``ROTATION_TOLERANCE`` unless changed
with ``rotation_tolerance``). Results of operations on valid relations are not
validated again.
"""

from __future__ import annotations

import math
import numbers as _numbers
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from typing import Final

import numpy as np
from numpy.typing import NDArray

from geotypes import rules
from geotypes._errors import SemanticError

__all__ = [
    "EXACT_ROTATION",
    "ROTATION_TOLERANCE",
    "check_array",
    "check_names",
    "check_numbers",
    "check_parameter",
    "check_real",
    "get_rotation_tolerance",
    "project_rotations",
    "rotation_tolerance",
]

#: How far a rotation matrix R may be from a proper rotation: every entry of
#: RᵀR - I, and det R - 1, must be at most this in absolute value. The same bound
#: holds for the bottom row of a homogeneous transform against [0, 0, 0, 1].
#: It admits numbers printed with ~7 significant digits and the drift of long
#: chains of products, and rejects anything that is visibly not a rotation.
#: This is the default; ``rotation_tolerance(value)`` changes it within a block.
ROTATION_TOLERANCE: Final = 1e-6

_TOLERANCE: Final[ContextVar[float]] = ContextVar(
    "geotypes_rotation_tolerance", default=ROTATION_TOLERANCE
)


def get_rotation_tolerance() -> float:
    """The rotation tolerance in force: ``ROTATION_TOLERANCE`` unless changed in this context."""
    return _TOLERANCE.get()


@contextmanager
def rotation_tolerance(value: float) -> Iterator[float]:
    """Validate rotations with tolerance ``value`` inside a ``with`` block.

    ``with geotypes.rotation_tolerance(1e-4): OrientationCoord(...)`` accepts
    numbers printed with 4-5 digits. The setting is a context variable: it holds
    for the current thread or asyncio task only and is restored on exit.
    """
    tolerance = check_real("rotation_tolerance", "the tolerance", value)
    if not 0.0 < tolerance < 1.0:
        raise ValueError(f"rotation_tolerance: the tolerance must be in (0, 1), given {tolerance}")
    token = _TOLERANCE.set(tolerance)
    try:
        yield tolerance
    finally:
        _TOLERANCE.reset(token)


_IDENTITY: Final = np.eye(3)

#: A rotation accepted within the tolerance but further than this from orthonormal is
#: replaced by the nearest rotation on the way in, so that long chains of products
#: drift by rounding only (about 1e-16 a product), never by the input's own error.
EXACT_ROTATION: Final = 1e-14


def project_rotations(r: NDArray[np.float64]) -> NDArray[np.float64]:
    """The nearest rotations to ``r`` (..., 3, 3), each within the tolerance of one.

    Newton's iteration for the polar factor, R <- R (3I - RᵀR) / 2: quadratic, so
    two or three steps take an error of 1e-6 to rounding; the sign of det is kept.
    """
    if r.size == 0:
        return r
    for _ in range(12):
        gram = np.matmul(np.swapaxes(r, -1, -2), r)
        if np.abs(gram - _IDENTITY).max() <= 1e-15:
            break
        r = np.matmul(r, 1.5 * _IDENTITY - 0.5 * gram)
    return r


#: Accepted dtype kinds: signed and unsigned integers, floats.
_REAL_KINDS: Final = frozenset("iuf")


def check_names(relation: rules.Relation, names: tuple[object, ...]) -> tuple[str, ...]:
    """The names, each a non-empty string, else ``SemanticError`` (code ``geo-name``)."""
    for slot, name in zip(relation.slots, names, strict=True):
        if not isinstance(name, str) or not name:
            got = rules.quote(name) if isinstance(name, str) else type(name).__name__
            raise SemanticError(
                rules.format_name_error(relation.name, slot, got),
                code="geo-name",
                operation=relation.name,
                given=name if isinstance(name, str) else None,
            )
    return names  # type: ignore[return-value]  # every item was checked to be a str


def check_numbers(relation: rules.Relation, value: object) -> NDArray[np.float64]:
    """A read-only float64 copy of ``value``: the relation's shape, finite, well-formed."""
    shape = relation.shape
    if shape is None:
        raise TypeError(f"{relation.name} is a semantic relation: it has no numbers")
    if (
        type(value) is np.ndarray
        and value.shape == shape
        and value.dtype == np.float64
        and shape in _SQUARE
    ):  # one rotation or pose as float64: the checks on Python floats (a fraction of numpy's)
        copy: NDArray[np.float64] = value.copy()
        if _exact_proper(copy.ravel().tolist(), _TOLERANCE.get()):
            copy.flags.writeable = False
            return copy
    array = check_array(relation.name, "the numbers", shape, value, batch=True)
    if shape in ((3, 3), (4, 4)) and not (array.ndim > 2 and _batch_is_proper(array)):
        if shape == (3, 3):  # one rotation, or a batch with a bad element: find and name it
            _check_rotation(relation.name, "the numbers", array)
        else:
            _check_homogeneous(relation.name, array)
    array.flags.writeable = False
    return array


#: The shapes of one rotation (3x3) or pose (4x4): ``_exact_proper`` checks them first.
_SQUARE: Final = ((3, 3), (4, 4))


def _exact_proper(flat: list[float], tolerance: float) -> bool:
    """Whether one rotation or pose (its 9 or 16 entries, row-major) passes every check with
    nothing to change: finite, a bottom row of exactly [0, 0, 0, 1], max|RᵀR - I| at
    most half of ``EXACT_ROTATION`` (so not projected), |det R - 1| within the tolerance.

    False sends ``check_numbers`` to the checks on arrays, which decide (and name the
    error, project a drifted rotation, make a bottom row exact): this only spares them
    a matrix that needs none of it."""
    if not math.isfinite(sum(flat)):  # a nan or an inf (or a sum that overflows)
        return False
    if len(flat) == 16:
        a, b, c, _, d, e, f, _, g, h, i, _, z0, z1, z2, one = flat
        if z0 != 0.0 or z1 != 0.0 or z2 != 0.0 or one != 1.0:
            return False
    else:
        a, b, c, d, e, f, g, h, i = flat
    deviation = max(
        abs(a * a + d * d + g * g - 1.0),
        abs(b * b + e * e + h * h - 1.0),
        abs(c * c + f * f + i * i - 1.0),
        abs(a * b + d * e + g * h),
        abs(a * c + d * f + g * i),
        abs(b * c + e * f + h * i),
    )
    if not deviation <= EXACT_ROTATION / 2:
        return False
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    return abs(det - 1.0) <= tolerance


#: Matrices per block of the batched check: its temporaries stay in the cache.
_BLOCK: Final = 4096
#: Where the nine entries of the rotation block are in a flattened 3x3 or 4x4 matrix.
_ROTATION_ENTRIES: Final = {9: (0, 1, 2, 3, 4, 5, 6, 7, 8), 16: (0, 1, 2, 4, 5, 6, 8, 9, 10)}


def _batch_is_proper(array: NDArray[np.float64]) -> bool:
    """Whether every matrix of a batch passes ``_check_rotation`` / ``_check_homogeneous``.

    The fast path of batches: each block of matrices is transposed so that every
    entry is a contiguous row, and the Gram matrix, the determinant and the bottom
    row are computed entry by entry (numpy's batched 3x3 ``matmul`` is several times
    slower). False sends the caller to the exact checks, which name the culprit.
    Drifted rotations are projected and bottom rows made exact, as those checks do.
    """
    tolerance = _TOLERANCE.get()
    size = array.shape[-1] * array.shape[-2]
    flat = array.reshape(-1, size)
    entries = _ROTATION_ENTRIES[size]
    drifted = False
    for start in range(0, len(flat), _BLOCK):
        block = np.ascontiguousarray(flat[start : start + _BLOCK].T)
        a, b, c, d, e, f, g, h, i = (block[k] for k in entries)
        deviation = np.abs(a * a + d * d + g * g - 1.0)
        for term in (
            np.abs(b * b + e * e + h * h - 1.0),
            np.abs(c * c + f * f + i * i - 1.0),
            np.abs(a * b + d * e + g * h),
            np.abs(a * c + d * f + g * i),
            np.abs(b * c + e * f + h * i),
        ):
            np.maximum(deviation, term, out=deviation)
        det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
        worst = max(float(deviation.max()), float(np.abs(det - 1.0).max()))
        if size == 16:
            bottom = np.abs(block[12:15]).max(axis=0)
            np.maximum(bottom, np.abs(block[15] - 1.0), out=bottom)
            worst = max(worst, float(bottom.max()))
        if not worst <= tolerance:
            return False
        drifted = drifted or float(deviation.max()) > EXACT_ROTATION
    if size == 16:
        array[..., 3, :] = (0.0, 0.0, 0.0, 1.0)
    if drifted:
        rotations = array[..., :3, :3]
        gram = np.matmul(np.swapaxes(rotations, -1, -2), rotations)
        off = np.abs(gram - _IDENTITY).max(axis=(-2, -1)) > EXACT_ROTATION
        rotations[off] = project_rotations(rotations[off])
    return True


def check_array(
    label: str, what: str, shape: tuple[int, ...], value: object, *, batch: bool = False
) -> NDArray[np.float64]:
    """A float64 copy of ``value``: real numbers (no bool), of ``shape``, finite.

    With ``batch=True`` any leading axes are accepted too: shape (..., *shape).
    """
    if type(value) is not np.ndarray and isinstance(value, np.ma.MaskedArray):
        raise TypeError(
            f"{label}: {what} must be a plain array, given a masked array (its mask would be "
            "dropped): fill it (x.filled(...)) or select the valid rows first"
        )
    try:
        raw = np.asarray(value)
    except ValueError:  # ragged nested sequences
        raise ValueError(
            f"{label}: {what} must be an array of shape {shape}, given a ragged sequence"
        ) from None
    if raw.dtype.kind not in _REAL_KINDS:
        hint = " (convert with np.asarray(x, dtype=float) first)" if raw.dtype.kind == "O" else ""
        raise TypeError(f"{label}: {what} must be real numbers, given dtype {raw.dtype}{hint}")
    if raw.shape != shape and not (batch and raw.shape[raw.ndim - len(shape) :] == shape):
        batched = f" or (..., {', '.join(map(str, shape))}) for a batch" if batch else ""
        raise ValueError(
            f"{label}: {what} must have shape {shape}{batched}, given shape {raw.shape}"
        )
    array = np.array(raw, dtype=np.float64)  # always a private copy
    finite = np.isfinite(array)
    if not finite.all():  # find the first culprit only on the error path
        index = tuple(int(i) for i in np.argwhere(~finite)[0])
        raise ValueError(f"{label}: {what} must be finite, given {array[index]} at index {index}")
    return array


def _check_rotation(label: str, what: str, r: NDArray[np.float64]) -> None:
    """Orthonormal (RᵀR = I) and proper (det R = +1), within the rotation tolerance."""
    if r.ndim > 2:
        _check_rotations(label, what, r)
        return
    tolerance = _TOLERANCE.get()
    deviation = float(np.abs(r.T.dot(r) - _IDENTITY).max())
    if deviation > tolerance:
        raise ValueError(
            f"{label}: {what} must be a rotation matrix (orthonormal): max|R^T R - I| = "
            f"{deviation:.3g} exceeds the tolerance {tolerance:g}"
        )
    (a, b, c), (d, e, f), (g, h, i) = r.tolist()
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)  # faster than linalg
    if abs(det - 1.0) > tolerance:
        raise ValueError(_det_message(label, what, det, ""))
    if deviation > EXACT_ROTATION:
        r[...] = project_rotations(r)


def _det_message(label: str, what: str, det: float, where: str) -> str:
    """det far from +1: a reflection (det < 0), singular, or a scale (not orthonormal)."""
    if det < 0:
        return (
            f"{label}: {what} must be a proper rotation matrix (det +1), given det "
            f"{det:.6g}{where} (a reflection)"
        )
    return (
        f"{label}: {what} must be a rotation matrix (orthonormal): det R = {det:.9g}{where} "
        "differs from 1 by more than the tolerance (a scaled or singular matrix)"
    )


def _first(mask: NDArray[np.bool_]) -> tuple[int, ...]:
    return tuple(int(i) for i in np.argwhere(mask)[0])


def _check_rotations(label: str, what: str, r: NDArray[np.float64]) -> None:
    """``_check_rotation`` of a batch at once; the message names the first bad element."""
    if r.size == 0:
        return
    tolerance = _TOLERANCE.get()
    deviation = np.abs(np.matmul(np.swapaxes(r, -1, -2), r) - _IDENTITY).max(axis=(-2, -1))
    bad = deviation > tolerance
    if bad.any():
        index = _first(bad)
        raise ValueError(
            f"{label}: {what} must be a rotation matrix (orthonormal): max|R^T R - I| = "
            f"{float(deviation[index]):.3g} at batch index {index} exceeds the tolerance "
            f"{tolerance:g}"
        )
    c0, c1, c2 = r[..., :, 0], r[..., :, 1], r[..., :, 2]
    det = np.sum(c0 * _cross(c1, c2), axis=-1)
    bad = np.abs(det - 1.0) > tolerance
    if bad.any():
        index = _first(bad)
        raise ValueError(_det_message(label, what, float(det[index]), f" at batch index {index}"))
    drifted = deviation > EXACT_ROTATION
    if drifted.any():
        r[drifted] = project_rotations(r[drifted])


def _cross(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0), axis=-1)


def _check_homogeneous(label: str, t: NDArray[np.float64]) -> None:
    """Bottom row [0, 0, 0, 1] and a proper rotation block, within the tolerance."""
    tolerance = _TOLERANCE.get()
    bottom = t[..., 3, :]
    off = np.abs(bottom - (0.0, 0.0, 0.0, 1.0))
    if t.ndim == 2:
        if float(np.max(off)) > tolerance:
            raise ValueError(
                f"{label}: the bottom row of a homogeneous transform must be [0, 0, 0, 1], "
                f"given {bottom.tolist()}"
            )
    elif off.size:
        bad = off.max(axis=-1) > tolerance
        if bad.any():
            index = _first(bad)
            raise ValueError(
                f"{label}: the bottom row of a homogeneous transform must be [0, 0, 0, 1], "
                f"given {bottom[index].tolist()} at batch index {index}"
            )
    t[..., 3, :] = (0.0, 0.0, 0.0, 1.0)  # exactly: products keep it exact
    _check_rotation(label, "the rotation block T[:3, :3]", t[..., :3, :3])


def check_parameter(operation: str, param: str, value: object) -> float | NDArray[np.float64]:
    """A real parameter of an operation (``dt``): a float, or a float64 array for a batch.

    Any real scalar (int, float, Fraction, numpy scalars, not bool) and 0-d arrays
    give a float; arrays of real numbers give a batch that broadcasts over the
    operands' batches.
    """
    if isinstance(value, (np.ndarray, list, tuple)):
        array = check_array(operation, param, (), value, batch=True)
        if array.ndim == 0:
            return float(array)
        return array
    return check_real(operation, param, value)


def check_real(operation: str, param: str, value: object) -> float:
    """A finite real number (not a bool) as a Python float."""
    if isinstance(value, bool) or not isinstance(value, _numbers.Real):
        raise TypeError(f"{operation}: {param} must be a real number, given {type(value).__name__}")
    result = float(value)
    if not math.isfinite(result):
        raise ValueError(f"{operation}: {param} must be finite, given {result}")
    return result
