"""Hostile graph records: ``RelationGraph.from_dict`` reads exactly what ``to_dict`` writes.

A record that is not (a string where a boolean belongs, a string where a list of
names belongs, a field that does not exist, numbers that are not numbers) is a
``SemanticError`` naming the item (its index), the field, what was expected and
what was given: never read as something else, never a raw Python error.
"""

from __future__ import annotations

import copy
import json
from typing import Any

import numpy as np
import pytest

from geotypes import PoseCoord, PositionCoord, RelationGraph, SemanticError


def _record() -> dict[str, Any]:
    graph = RelationGraph()
    graph.attach("arm", points=["tip"], orientation_frames=["tool"])
    graph.add(
        PositionCoord("tip", "arm", "base", "base", "base", [1.0, 2.0, 3.0]), source="measured"
    )
    graph.add(
        PoseCoord("cam", "cam", "cam", "base", "base", "base", "base", np.eye(4)), static=True
    )
    graph.rigid("cam", "base")
    data = graph.to_dict()
    return json.loads(json.dumps(data))  # as read back from JSON


def test_the_record_round_trips() -> None:
    data = _record()
    assert RelationGraph.from_dict(data).to_dict() == data


def _edited(path: tuple[Any, ...], value: object) -> dict[str, Any]:
    data = copy.deepcopy(_record())
    target: Any = data
    for key in path[:-1]:
        target = target[key]
    if value is _DELETE:
        del target[path[-1]]
    else:
        target[path[-1]] = value
    return data


_DELETE = object()

# (path to the edited value, value, item index or None, field)
CASES: list[tuple[tuple[Any, ...], object, int | None, str]] = [
    (("strict",), "false", None, "strict"),
    (("strict",), 0, None, "strict"),
    (("version",), True, None, "version"),
    (("version",), "1", None, "version"),
    (("format",), 3, None, "format"),
    (("items",), "abc", None, "items"),
    (("items",), {"a": 1}, None, "items"),
    (("items", 1), "not an item", 1, "item"),
    (("items", 1, "static"), "false", 1, "static"),
    (("items", 1, "static"), 1, 1, "static"),
    (("items", 1, "static"), None, 1, "static"),
    (("items", 3, "rigid"), "ab", 3, "rigid"),
    (("items", 3, "rigid"), ["cam"], 3, "rigid"),
    (("items", 3, "rigid"), ["cam", 3], 3, "rigid"),
    (("items", 3, "rigid"), {"cam": "base"}, 3, "rigid"),
    (("items", 0, "points"), "abc", 0, "points"),
    (("items", 0, "points"), [["tip"]], 0, "points"),
    (("items", 0, "orientation_frames"), "tool", 0, "orientation_frames"),
    (("items", 0, "attach"), 3, 0, "attach"),
    (("items", 0, "attach"), ["arm"], 0, "attach"),
    (("items", 0, "pointz"), ["x"], 0, "pointz"),
    (("items", 1, "kind"), ["PositionCoord"], 1, "kind"),
    (("items", 1, "kind"), "PositionCord", 1, "kind"),
    (("items", 1, "kind"), _DELETE, 1, "kind"),
    (("items", 1, "names"), "tip arm base base", 1, "names"),
    (("items", 1, "names"), ["tip", "arm", "base", "base"], 1, "names"),
    (("items", 1, "names"), ["tip", "arm", "base", "base", 7], 1, "names"),
    (("items", 1, "names"), ["tip", "arm", "base", "base", "base", "x"], 1, "names"),
    (("items", 1, "numbers"), "1 2 3", 1, "numbers"),
    (("items", 1, "numbers"), [1.0, 2.0], 1, "numbers"),
    (("items", 1, "numbers"), [1.0, "2", 3.0], 1, "numbers"),
    (("items", 1, "numbers"), [1.0, None, 3.0], 1, "numbers"),
    (("items", 1, "numbers"), [[1.0, 2.0, 3.0], [1.0]], 1, "numbers"),
    (("items", 1, "numbers"), [1.0, float("nan"), 3.0], 1, "numbers"),
    (("items", 1, "numbers"), [True, False, True], 1, "numbers"),
    (("items", 1, "numbers"), _DELETE, 1, "numbers"),
    (("items", 1, "source"), 5, 1, "source"),
    (("items", 1, "statics"), True, 1, "statics"),
    (("items", 2, "numbers"), np.eye(3).tolist(), 2, "numbers"),
    (("items", 2, "numbers"), (np.eye(4) * 2).tolist(), 2, "numbers"),
    (("items", 2, "names"), ["cam", "cam", "cam", "base", "base", "base", "cam"], 2, "names"),
]


@pytest.mark.parametrize(("path", "value", "index", "field"), CASES)
def test_a_bad_record_is_refused_naming_the_item_and_field(
    path: tuple[Any, ...], value: object, index: int | None, field: str
) -> None:
    data = _edited(path, value)
    with pytest.raises(SemanticError) as raised:
        RelationGraph.from_dict(data)
    error = raised.value
    assert error.code == "geo-graph-record", (type(error), error)
    assert error.operation == "RelationGraph.from_dict"
    assert getattr(error, "index", "missing") == index, error
    assert getattr(error, "field", "missing") == field, error
    text = str(error)
    assert text.startswith("RelationGraph.from_dict: ")
    if index is not None:
        assert f"item {index}" in text
    assert repr(field) in text or field in text
    assert error.expected, error
    assert error.given is not None, error
    if value is not _DELETE and field == path[-1]:
        assert repr(value)[:16] in text, text


def test_a_record_that_is_not_a_mapping_is_refused() -> None:
    for data in (None, [], "geotypes.RelationGraph", 3):
        with pytest.raises(SemanticError) as raised:
            RelationGraph.from_dict(data)  # type: ignore[arg-type]
        assert raised.value.code == "geo-graph-record"


def test_a_graph_refusal_in_a_record_keeps_its_own_code() -> None:
    """Two identical relations: the graph's duplicate refusal, not a record error."""
    data = _record()
    data["items"].append(copy.deepcopy(data["items"][1]))
    with pytest.raises(SemanticError) as raised:
        RelationGraph.from_dict(data)
    assert raised.value.code == "geo-graph-duplicate"
