"""The compiled path and the pure-Python path agree: what the accelerator's
operations must share with the generated methods they replace."""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys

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


class _NeverEqual(str):
    """A name type that is not equal even to itself (a user's str subclass may do so)."""

    __slots__ = ()

    def __eq__(self, other: object) -> bool:
        return False

    def __ne__(self, other: object) -> bool:
        return True

    __hash__ = str.__hash__


def test_one_equality_rule_on_both_paths() -> None:
    """The compiled path took identical names as equal without asking ``__eq__``/
    ``__ne__``, so a non-reflexive name type passed there and failed in pure Python."""
    name = _NeverEqual("b")
    a = PositionCoord("a", "A", name, "B", "r", [1.0, 2.0, 3.0])
    b = PositionCoord(name, "B", "c", "C", "r", [1.0, 2.0, 3.0])
    installed = PositionCoord.__dict__["compose"]
    paths = [installed, getattr(installed, "__wrapped__", installed)]  # compiled, Python
    verdicts = []
    for compose in paths:
        with pytest.raises(SemanticError) as caught:
            compose(a, b)
        verdicts.append((caught.value.code, str(caught.value)))
    assert verdicts[0] == verdicts[1]
    plain = PositionCoord("b", "B", "c", "C", "r", [1.0, 2.0, 3.0])
    same = PositionCoord("a", "A", "b", "B", "r", [1.0, 2.0, 3.0])
    assert installed(same, plain).names == ("a", "A", "c", "C", "r")  # exact str: fast path


_PROBE = "import geotypes, sys; sys.stdout.write(str(geotypes.accelerated))"


def _accelerated_with(value: str) -> tuple[str, str]:
    env = {**os.environ, "GEOTYPES_PURE_PYTHON": value}
    done = subprocess.run(
        [sys.executable, "-W", "always", "-c", _PROBE],
        env=env,
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout, done.stderr


BUILT = importlib.util.find_spec("geotypes._accel") is not None


@pytest.mark.parametrize("value", ["1", "true", "TRUE", "yes", "on", " On "])
def test_pure_python_switch_on(value: str) -> None:
    assert _accelerated_with(value) == ("False", "")


@pytest.mark.parametrize("value", ["0", "false", "False", "no", "off", ""])
def test_pure_python_switch_off(value: str) -> None:
    """``GEOTYPES_PURE_PYTHON=false`` selected pure Python (any non-empty text but "0")."""
    assert _accelerated_with(value) == (str(BUILT), "")


@pytest.mark.parametrize("value", ["2", "maybe", "ja"])
def test_pure_python_switch_not_a_boolean(value: str) -> None:
    accelerated, warning = _accelerated_with(value)
    assert accelerated == str(BUILT)  # the default, said so
    assert "GEOTYPES_PURE_PYTHON" in warning
    assert repr(value) in warning
    assert "1, true, yes, on" in warning
