"""Regression tests of the bugs the generated campaign found (one test per bug)."""

from __future__ import annotations

import pytest

from geotypes import ForceCoord, PositionCoord, SemanticError


def test_unbound_call_checks_the_subject_kind() -> None:
    """``PositionCoord.inverse(force)`` raised IndexError or returned a wrong relation."""
    force = ForceCoord("C", "D", "r", [1.0, 2.0, 3.0])
    with pytest.raises(SemanticError) as caught:
        PositionCoord.inverse(force)  # type: ignore[arg-type]
    assert caught.value.code == "geo-kind"
    assert str(caught.value) == (
        "PositionCoord.inverse: the subject must be a PositionCoord, given ForceCoord"
    )
    with pytest.raises(SemanticError, match="the subject must be a PositionCoord, given int"):
        PositionCoord.compose(3, force)  # type: ignore[arg-type]
