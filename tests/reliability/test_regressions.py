"""Regression tests of the bugs the generated campaign found (one test per bug)."""

from __future__ import annotations

from pathlib import Path

import pytest

from geotypes import ForceCoord, PositionCoord, SemanticError
from tests.reliability.runner import run_mypy

IDENTITY = "[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]"


def test_unbound_call_checks_the_subject_kind() -> None:
    """``PositionCoord.inverse(force)`` raised IndexError or returned a wrong relation."""
    force = ForceCoord("C", "D", "r", [1.0, 2.0, 3.0])
    with pytest.raises(SemanticError) as caught:
        PositionCoord.inverse(force)  # type: ignore[geo-kind]
    assert caught.value.code == "geo-kind"
    assert str(caught.value) == (
        "PositionCoord.inverse: the subject must be a PositionCoord, given ForceCoord"
    )
    with pytest.raises(SemanticError, match="the subject must be a PositionCoord, given int"):
        PositionCoord.compose(3, force)  # type: ignore[geo-kind]


def _diagnostics(tmp_path: Path, source: str) -> list[tuple[int, str, str | None]]:
    path = tmp_path / "regression.py"
    path.write_text(source)
    found, crash = run_mypy([path], tmp_path / "cache")
    assert crash is None, crash
    return sorted((d.line, d.message, d.code) for d in found.get(path.resolve(), []))


def test_class_method_stored_in_a_variable_is_still_checked(tmp_path: Path) -> None:
    """The class attribute hook loosened every read, so a stored class method
    (``make = PoseCoord.from_position_orientation``) accepted anything silently and
    its results needed annotations; only reads that are called are loosened now."""
    source = f"""
from geotypes import OrientationCoord, PoseCoord, PositionCoord
p = PositionCoord("e", "C", "f", "D", "b", [0.1, 0.2, 0.3])
o = OrientationCoord("a", "X", "b", "D", "b", {IDENTITY})
make = PoseCoord.from_position_orientation
make(p, o)
make(p, 3)
compose = PositionCoord.compose
compose(p, p)
good = OrientationCoord("a", "C", "b", "D", "b", {IDENTITY})
pose = make(p, good)
"""
    got = _diagnostics(tmp_path, source)
    assert [line for line, _, _ in got] == [6, 7, 9], got
    assert all(code in ("arg-type", "misc") for _, _, code in got), got


def test_kind_errors_name_the_type_as_the_runtime_does(tmp_path: Path) -> None:
    """A tuple was shown as ``tuple[float, float]`` and a class as its overloads."""
    source = """
from geotypes import PositionCoord
p = PositionCoord("e", "C", "f", "D", "r", [0.1, 0.2, 0.3])
p.compose((0.0, 1.0))
p.compose(PositionCoord)
p.compose("e")
"""
    got = _diagnostics(tmp_path, source)
    shown = [message.rsplit("given ", 1)[1] for _, message, _ in got]
    assert shown == ["tuple", "type", "str"], got
    for value in ((0.0, 1.0), PositionCoord, "e"):
        with pytest.raises(SemanticError) as caught:
            PositionCoord("e", "C", "f", "D", "r", [0.1, 0.2, 0.3]).compose(value)  # type: ignore[geo-kind]
        assert str(caught.value).rsplit("given ", 1)[1] == type(value).__name__


def test_unbound_call_of_an_operation_returning_a_float_is_checked(tmp_path: Path) -> None:
    """``TwistCoord.power(twist, wrench)`` went unchecked: the guard of the short
    ``power of TwistCoord`` hook asked for a geotypes result, and power is a float."""
    source = """
from geotypes import TwistCoord, WrenchCoord
t = TwistCoord("f", "C", "E", "s", [0.0] * 6)
w = WrenchCoord("g", "C", "E", "s", [0.0] * 6)
TwistCoord.power(t, w)


class Other:
    def power(self, x: int) -> float:
        return 0.0


Other.power(Other(), 3)
"""
    message = (
        "TwistCoord.power: the point of the argument must equal the point of the subject "
        '(expected "f", given "g")'
    )
    assert _diagnostics(tmp_path, source) == [(5, message, "geo-point")]
