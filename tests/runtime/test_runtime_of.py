"""``<Relation>.of``: relations from frames have exactly the long form's names (third edition).

Parametrised over the rules table, so a new relation is covered the day it is added. The
expected names are the contract's table ("Third edition: frames and roles") transcribed
here, not read from ``rules.FRAME_MAPPINGS``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import geotypes
from geotypes import Frame, SemanticError, rules

F = Frame("f", "F")
R = Frame("r", "R")
C = Frame("c", "Cb")

#: The contract's mapping: the frame's name is a point and an orientation frame, its body
#: the body; the reference frame likewise; the coordinate frame the name of ``coord``.
_OWN = {"point": "f", "orientation_frame": "f", "body": "F"}
_REF = {"ref_point": "r", "ref_orientation_frame": "r", "ref_body": "R"}


def _policy(row: rules.Relation) -> str:
    """Contract: pinned for orientations and poses, defaulting to r for positions."""
    if not row.coordinate:
        return "none"
    if row.pinned is not None:
        return "pinned"
    return "default" if row.coordinate_of == "Position" else "required"


def _expected(row: rules.Relation, coord: str | None) -> tuple[str, ...]:
    names = {**_OWN, **_REF, "coord_frame": coord or "r"}
    if row.pinned is not None:
        names["coord_frame"] = names[row.pinned[1]]
    return tuple(names[slot] for slot in row.slots)


def _numbers(row: rules.Relation) -> Any:
    shape = row.shape or ()
    if len(shape) == 2 and shape[0] == shape[1]:
        return np.eye(shape[0])
    return np.arange(float(np.prod(shape))).reshape(shape)


def _frames(row: rules.Relation) -> tuple[Frame[Any, Any], ...]:
    own = any(slot in _OWN for slot in row.slots)
    return (F, R) if own else (R,)


def _build(row: rules.Relation, *frames: object, **coord: object) -> Any:
    cls = getattr(geotypes, row.name)
    if row.coordinate:
        return cls.of(*frames, _numbers(row), **coord)
    return cls.of(*frames, **coord)


def _long(row: rules.Relation, coord: str | None) -> Any:
    cls = getattr(geotypes, row.name)
    names = _expected(row, coord)
    return cls(*names, _numbers(row)) if row.coordinate else cls(*names)


def _rows(*policies: str) -> list[Any]:
    return [
        pytest.param(row, id=name)
        for name, row in rules.RELATIONS.items()
        if not policies or _policy(row) in policies
    ]


ROWS = _rows()


@pytest.mark.parametrize("row", ROWS)
def test_of_equals_the_long_form(row: rules.Relation) -> None:
    policy = _policy(row)
    if policy == "required":
        built = _build(row, *_frames(row), coord=C)
        expected = _long(row, "c")
    else:
        built = _build(row, *_frames(row))
        expected = _long(row, None)
    assert type(built) is type(expected)
    assert built.names == expected.names
    assert built == expected
    if row.coordinate:
        assert np.array_equal(np.asarray(built), np.asarray(expected))


@pytest.mark.parametrize("row", _rows("default"))
def test_position_coord_defaults_to_the_reference_frame(row: rules.Relation) -> None:
    assert _build(row, *_frames(row)) == _build(row, *_frames(row), coord=R)
    assert _build(row, *_frames(row), coord=C) == _long(row, "c")


@pytest.mark.parametrize("row", _rows("required"))
def test_coord_is_required(row: rules.Relation) -> None:
    with pytest.raises(SemanticError, match=r"\.of: coord= is required") as caught:
        _build(row, *_frames(row))
    assert caught.value.code == "geo-coord-frame"


@pytest.mark.parametrize("row", _rows("none", "pinned"))
def test_no_coord_where_pinned_or_absent(row: rules.Relation) -> None:
    with pytest.raises(SemanticError, match=r"\.of: no coord=") as caught:
        _build(row, *_frames(row), coord=C)
    assert caught.value.code == "geo-coord-frame"


@pytest.mark.parametrize("row", ROWS)
def test_a_name_instead_of_a_frame_is_geo_kind(row: rules.Relation) -> None:
    frames = _frames(row)
    coord = {"coord": C} if _policy(row) == "required" else {}
    for position in range(len(frames)):
        bad: list[object] = list(frames)
        bad[position] = "r"
        param = ("frame", "ref")[position] if len(frames) == 2 else "ref"
        with pytest.raises(SemanticError) as caught:
            _build(row, *bad, **coord)
        assert str(caught.value) == (
            f"{row.name}.of: the argument {param!r} must be a Frame, given str"
        )
        assert caught.value.code == "geo-kind"


def test_coord_not_a_frame() -> None:
    with pytest.raises(SemanticError, match="the argument 'coord' must be a Frame, given str"):
        geotypes.TwistCoord.of(F, R, np.zeros(6), coord="c")  # type: ignore[geo-kind]


def test_twist_and_wrench_parts() -> None:
    twist = geotypes.TwistCoord.of(F, R, linear=[1, 2, 3], angular=[4, 5, 6], coord=C)
    assert twist == geotypes.TwistCoord("f", "F", "R", "c", [1, 2, 3, 4, 5, 6])
    wrench = geotypes.WrenchCoord.of(F, R, force=[1, 2, 3], torque=[4, 5, 6], coord=F)
    assert wrench == geotypes.WrenchCoord("f", "F", "R", "f", [1, 2, 3, 4, 5, 6])


def test_frame_without_body_is_its_own_body() -> None:
    tcp, base = Frame("tcp"), Frame("base")
    pose = geotypes.PoseCoord.of(tcp, base, np.eye(4))
    assert pose.names == ("tcp", "tcp", "tcp", "base", "base", "base", "base")


def test_wrong_count_of_frames() -> None:
    with pytest.raises(TypeError):
        geotypes.PoseCoord.of(F, np.eye(4))  # type: ignore[call-arg, geo-kind]


def test_pinned_numbers_still_validated() -> None:
    with pytest.raises(ValueError, match="rotation"):
        geotypes.OrientationCoord.of(F, R, 2 * np.eye(3))
