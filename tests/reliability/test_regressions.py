"""Regression tests of the bugs the generated campaign found (one test per bug)."""

from __future__ import annotations

from pathlib import Path

import pytest

from geotypes import ForceCoord, PositionCoord, SemanticError
from tests.reliability.expect import Message
from tests.reliability.programs import Line, Program
from tests.reliability.runner import _static_disagreements, run_mypy
from tests.typecheck.harness import Diagnostic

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


#: One mypy cache for the module's runs: the stdlib, numpy and geotypes are checked
#: once, not in every test (each cold run took seconds, the file's tests a minute).
CACHE: list[Path] = []


@pytest.fixture(autouse=True, scope="module")
def _mypy_cache(tmp_path_factory: pytest.TempPathFactory) -> None:
    CACHE[:] = [tmp_path_factory.mktemp("mypy-cache")]


def _diagnostics(tmp_path: Path, source: str) -> list[tuple[int, str, str | None]]:
    path = tmp_path / "regression.py"
    path.write_text(source)
    found, crash = run_mypy([path], CACHE[0])
    assert crash is None, crash
    return sorted((d.line, d.message, d.code) for d in found.get(path.resolve(), []))


def test_class_method_stored_in_a_variable_is_still_checked(tmp_path: Path) -> None:
    """The class attribute hook loosened every read, so a stored class method
    (``make = PoseCoord.from_position_orientation``) accepted anything silently and
    its results needed annotations; only reads that are called are loosened, and a
    call of the stored operation is checked as the operation."""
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
    errors = [(line, message, code) for line, message, code in got if code is not None]
    assert sorted({line for line, _, _ in errors}) == [6, 7, 9], got
    # the plugin checks a stored class method or unbound operation as the operation
    # (geotypes_mypy/_stored.py), in its own words; mypy's generic errors are withdrawn
    assert all(code.startswith("geo-") for _, _, code in errors), got
    assert (
        7,
        "PoseCoord.from_position_orientation: the argument 'orientation' must be an "
        "OrientationCoord, given int",
        "geo-kind",
    ) in errors, got
    assert any(
        line == 9 and message.startswith("PositionCoord.compose: the point of the argument")
        for line, message, _ in errors
    ), got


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


def test_stored_integrate_is_checked_by_its_overloads(tmp_path: Path) -> None:
    """Seed 11, program 243: ``m = pose.integrate; m(position, dt)`` got mypy's
    ``call-overload`` (integrate has one stub overload per form), which the campaign
    refused though the mistake is caught. A stored integrate, bound or unbound, takes
    each form and is refused on a twist in no form or on another kind; the runtime
    raises on the same lines."""
    source = """
from geotypes import PoseCoord, PositionCoord, TwistCoord
I4 = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
pose = PoseCoord("e", "a", "C", "f", "b", "D", "b", I4)
body = TwistCoord("e", "C", "D", "a", [0.1] * 6)
mixed = TwistCoord("e", "C", "D", "b", [0.1] * 6)
spatial = TwistCoord("f", "C", "D", "b", [0.1] * 6)
wrong = TwistCoord("f", "C", "D", "a", [0.1] * 6)
p = PositionCoord("e", "C", "f", "D", "b", [0.1, 0.2, 0.3])
m = pose.integrate
u = PoseCoord.integrate
m(body, 0.5), m(mixed, 0.5), m(spatial, 0.5)
u(pose, body, 0.5), u(pose, mixed, 0.5), u(pose, spatial, 0.5)
m(wrong, 0.5)
m(p, 0.5)
u(pose, wrong, 0.5)
u(pose, p, 0.5)
"""
    got = _diagnostics(tmp_path, source)
    assert sorted({line for line, _, _ in got}) == [14, 15, 16, 17], got
    codes = {line: code for line, _, code in got if code is not None}  # errors, not notes
    assert set(codes.values()) <= {"arg-type", "misc", "call-overload", "geo-point"}, got
    assert codes[15] == "call-overload", got  # the campaign's finding
    # the unbound stored integrate is checked by the plugin as the operation (_stored),
    # with the forms' message; with a wrong kind no overload fits, and mypy says so
    assert codes[16] == "geo-point", got
    assert codes[17] == "call-overload", got
    lines = source.splitlines()
    namespace: dict[str, object] = {}
    exec("\n".join(lines[:13]), namespace)  # the correct calls run
    for number in (14, 15, 16, 17):
        with pytest.raises(SemanticError) as caught:
            exec(lines[number - 1], dict(namespace))
        assert caught.value.code == ("geo-kind" if number in (15, 17) else "geo-point")


def test_campaign_accepts_call_overload_only_for_an_overloaded_stored_method() -> None:
    """The runner's side of seed 11, program 243: a stored call of integrate is caught
    by mypy as ``call-overload``, and the generator expects that code for an operation
    with forms only; for any other stored method it stays a disagreement."""
    overloaded = Line(static=[Message("call-overload", "")], loose=True)
    plain = Line(static=[Message("arg-type", "")], loose=True)
    program = Program("stored", "", {1: overloaded, 2: plain}, {}, 2, True)
    text = 'No overload variant of "integrate" matches argument types'
    found = [Diagnostic(n, "error", text, "call-overload") for n in (1, 2)]
    problems = _static_disagreements(program, found)
    assert len(problems) == 1, problems
    assert problems[0].startswith("line 2: a stored callable"), problems
