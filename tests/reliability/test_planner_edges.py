"""Planner edge cases that raised foreign exceptions instead of the contract's refusals."""

from __future__ import annotations

import numpy as np
import pytest

from geotypes import PoseCoord, RelationGraph, TwistCoord
from geotypes.graph._errors import GraphError


def _code(call: object, *args: object) -> str:
    with pytest.raises(GraphError) as caught:
        call(*args)  # type: ignore[operator]
    return caught.value.code


def test_names_with_nul_do_not_collide() -> None:
    """Frame ("a\\0b", "c") and frame ("a", "b\\0c") were one node of the planner: an
    underivable query raised its internal AssertionError."""
    graph = RelationGraph()
    graph.add(PoseCoord("a\0b", "c", "A", "w", "w", "W", "w", np.eye(4)))
    graph.attach("A", points=["a"], orientation_frames=["b\0c"])
    query = ("a", "b\0c", "A", "w", "w", "W")
    assert _code(graph.pose, *query) == "geo-graph-disconnected"
    assert not graph.derivable("pose", *query)
    stored = graph.pose("a\0b", "c", "A", "w", "w", "W")
    assert stored.names == ("a\0b", "c", "A", "w", "w", "W", "w")


@pytest.mark.parametrize(
    ("kind", "names"),
    [
        ("pose", ("a", "a", "A", "w", "w", "W")),
        ("orientation", ("a", "A", "w", "W")),
        ("position", ("a", "A", "w", "W", "w")),
        ("twist", ("a", "A", "W", "w")),
    ],
)
def test_a_query_on_an_empty_graph_is_unknown(kind: str, names: tuple[str, ...]) -> None:
    """An empty graph raised TypeError "6 names expected ..., given 7" for a pose query."""
    graph = RelationGraph()
    assert _code(getattr(graph, kind), *names) == "geo-graph-unknown"
    graph.attach("A", points=["a"], orientation_frames=["a"])  # names known, no relation
    assert _code(getattr(graph, kind), *names) == "geo-graph-unknown"  # "w" is not


def test_a_twist_of_rigid_bodies_only() -> None:
    """A graph of ``rigid()`` declarations only (no numbers yet) answers a twist: zero."""
    graph = RelationGraph()
    graph.rigid("A", "W")
    graph.attach("A", points=["p"])
    graph.attach("W", orientation_frames=["w"])
    twist = graph.twist("p", "A", "W", "w")
    assert isinstance(twist, TwistCoord)
    assert twist.names == ("p", "A", "W", "w")
    np.testing.assert_array_equal(np.asarray(twist), np.zeros(6))
