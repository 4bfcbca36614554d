"""The compiled path and the pure-Python path agree: what the accelerator's
operations must share with the generated methods they replace."""

from __future__ import annotations

import pytest

import geotypes
from geotypes import PositionCoord, SemanticError


def test_checked_accelerated_operation() -> None:
    """``geotypes.checked(PositionCoord.compose)``: with the accelerator its first call,
    even a correct one, raised TypeError (the C operation has no annotations of its
    own; they are its ``__wrapped__`` method's)."""
    compose = geotypes.checked(PositionCoord.compose)
    a = PositionCoord("a", "A", "b", "B", "r", [1.0, 2.0, 3.0])
    b = PositionCoord("b", "B", "c", "C", "r", [1.0, 2.0, 3.0])
    assert compose(a, b).names == ("a", "A", "c", "C", "r")
    with pytest.raises(SemanticError) as caught:
        compose(a, a)
    with pytest.raises(SemanticError) as direct:
        a.compose(a)  # type: ignore[geo-constraint]
    assert str(caught.value) == str(direct.value)
    assert caught.value.code == direct.value.code
