"""Validation of what enters a relation: names, numbers and float parameters.

Numbers are copied on the way in (the caller's array is never aliased), turned
into float64 and checked: the shape of the relation, finite values, and for
orientations and poses a proper rotation matrix within ``ROTATION_TOLERANCE``.
Results of operations on valid relations are not validated again.
"""

from __future__ import annotations

import math
import numbers as _numbers
from typing import Final

import numpy as np
from numpy.typing import NDArray

from geotypes import rules
from geotypes._errors import SemanticError

__all__ = ["ROTATION_TOLERANCE", "check_array", "check_names", "check_numbers", "check_real"]

#: How far a rotation matrix R may be from a proper rotation: every entry of
#: RᵀR - I, and det R - 1, must be at most this in absolute value. The same bound
#: holds for the bottom row of a homogeneous transform against [0, 0, 0, 1].
#: It admits numbers printed with ~7 significant digits and the drift of long
#: chains of products, and rejects anything that is visibly not a rotation.
ROTATION_TOLERANCE: Final = 1e-6

_IDENTITY: Final = np.eye(3)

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
    array = check_array(relation.name, "the numbers", shape, value)
    if shape == (3, 3):
        _check_rotation(relation.name, "the numbers", array)
    elif shape == (4, 4):
        _check_homogeneous(relation.name, array)
    array.flags.writeable = False
    return array


def check_array(
    label: str, what: str, shape: tuple[int, ...], value: object
) -> NDArray[np.float64]:
    """A float64 copy of ``value``: real numbers (no bool), of ``shape``, finite."""
    try:
        raw = np.asarray(value)
    except ValueError:  # ragged nested sequences
        raise ValueError(
            f"{label}: {what} must be an array of shape {shape}, given a ragged sequence"
        ) from None
    if raw.dtype.kind not in _REAL_KINDS:
        raise TypeError(f"{label}: {what} must be real numbers, given dtype {raw.dtype}")
    if raw.shape != shape:
        raise ValueError(f"{label}: {what} must have shape {shape}, given shape {raw.shape}")
    array = np.array(raw, dtype=np.float64)  # always a private copy
    finite = np.isfinite(array)
    if not finite.all():  # find the first culprit only on the error path
        index = tuple(int(i) for i in np.argwhere(~finite)[0])
        raise ValueError(f"{label}: {what} must be finite, given {array[index]} at index {index}")
    return array


def _check_rotation(label: str, what: str, r: NDArray[np.float64]) -> None:
    """Orthonormal (RᵀR = I) and proper (det R = +1), within ``ROTATION_TOLERANCE``."""
    deviation = float(np.abs(r.T.dot(r) - _IDENTITY).max())
    if deviation > ROTATION_TOLERANCE:
        raise ValueError(
            f"{label}: {what} must be a rotation matrix (orthonormal): max|R^T R - I| = "
            f"{deviation:.3g} exceeds the tolerance {ROTATION_TOLERANCE:g}"
        )
    (a, b, c), (d, e, f), (g, h, i) = r.tolist()
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)  # faster than linalg
    if abs(det - 1.0) > ROTATION_TOLERANCE:
        raise ValueError(
            f"{label}: {what} must be a proper rotation matrix (det +1), given det "
            f"{det:.6g} (a reflection)"
        )


def _check_homogeneous(label: str, t: NDArray[np.float64]) -> None:
    """Bottom row [0, 0, 0, 1] and a proper rotation block, within the tolerance."""
    bottom = t[3]
    if float(np.max(np.abs(bottom - (0.0, 0.0, 0.0, 1.0)))) > ROTATION_TOLERANCE:
        raise ValueError(
            f"{label}: the bottom row of a homogeneous transform must be [0, 0, 0, 1], "
            f"given {bottom.tolist()}"
        )
    _check_rotation(label, "the rotation block T[:3, :3]", t[:3, :3])


def check_real(operation: str, param: str, value: object) -> float:
    """A finite real number (not a bool) as a Python float."""
    if isinstance(value, bool) or not isinstance(value, _numbers.Real):
        raise TypeError(f"{operation}: {param} must be a real number, given {type(value).__name__}")
    result = float(value)
    if not math.isfinite(result):
        raise ValueError(f"{operation}: {param} must be finite, given {result}")
    return result
