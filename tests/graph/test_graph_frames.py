"""Graph queries by frames (third edition): ``g.pose(tcp, base)`` is ``g.pose(<long names>)``.

Every query kind of the planner is asked both ways, with the long names transcribed from
the contract's mapping here (not read from ``rules.FRAME_MAPPINGS``); a kind the graph
cannot derive must be refused the same way in both forms.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from geotypes import Frame, PoseCoord, RelationGraph, SemanticError, TwistCoord, WrenchCoord, rules
from geotypes.graph._plan import KINDS
from tests.graph.support import transform

TCP = Frame("tcp", "Tool")
FLANGE = Frame("fl", "Flange")
BASE = Frame("b", "Base")
ENV = Frame("env")


@pytest.fixture(scope="module")
def graph() -> RelationGraph:
    rng = np.random.default_rng(7)
    g = RelationGraph()
    g.add(PoseCoord.of(TCP, FLANGE, transform(rng)), static=True)
    g.add(PoseCoord.of(FLANGE, BASE, transform(rng)))
    g.add(TwistCoord.of(TCP, BASE, rng.normal(size=6), coord=TCP))
    g.add(WrenchCoord.of(TCP, ENV, rng.normal(size=6), coord=TCP))
    return g


def _long(relation: str, frame: Frame[Any, Any], ref: Frame[Any, Any], coord: str) -> list[str]:
    """The contract: a frame's name is a point and an orientation frame, its body the body."""
    row = rules.RELATIONS[relation]
    names = {
        "point": frame.name,
        "orientation_frame": frame.name,
        "body": frame.body,
        "ref_point": ref.name,
        "ref_orientation_frame": ref.name,
        "ref_body": ref.body,
        "coord_frame": coord,
    }
    pinned = row.pinned[0] if row.pinned else None
    return [names[slot] for slot in row.slots if slot != pinned]


def _answer(call: Any) -> Any:
    try:
        return call()
    except (SemanticError, TypeError) as error:
        return (type(error), str(error))


def _same(by_frames: Any, long: Any) -> None:
    if isinstance(long, tuple):
        assert by_frames == long
    else:
        assert type(by_frames) is type(long)
        assert by_frames.names == long.names
        assert np.array_equal(np.asarray(by_frames), np.asarray(long))


def _ref(kind: str) -> Frame[Any, Any]:
    return ENV if kind in ("force", "torque", "wrench") else BASE


@pytest.mark.parametrize("kind", list(KINDS))
def test_query_by_frames_equals_the_long_query(graph: RelationGraph, kind: str) -> None:
    relation = KINDS[kind] + "Coord"
    mapping = rules.FRAME_MAPPINGS[relation]
    query = getattr(graph, kind)
    ref = _ref(kind)
    if mapping.coord == "pinned":
        _same(
            _answer(lambda: query(TCP, ref)), _answer(lambda: query(*_long(relation, TCP, ref, "")))
        )
        return
    for coord in (BASE, TCP):
        _same(
            _answer(lambda coord=coord: query(TCP, ref, coord=coord)),
            _answer(lambda coord=coord: query(*_long(relation, TCP, ref, coord.name))),
        )
    if mapping.coord == "default":  # positions: the reference frame
        _same(
            _answer(lambda: query(TCP, ref)),
            _answer(lambda: query(*_long(relation, TCP, ref, ref.name))),
        )
    else:
        with pytest.raises(SemanticError, match=r"coord= is required") as caught:
            query(TCP, ref)
        assert caught.value.code == "geo-coord-frame"


def test_derived_through_the_chain(graph: RelationGraph) -> None:
    pose = graph.pose(TCP, BASE)
    assert pose.names == ("tcp", "tcp", "Tool", "b", "b", "Base", "b")
    tip = graph.pose("tcp", "tcp", "Tool", "fl", "fl", "Flange")
    flange = graph.pose("fl", "fl", "Flange", "b", "b", "Base")
    assert pose.allclose(tip.compose(flange))
    twist = graph.twist(TCP, BASE, coord=BASE)
    assert twist.names == ("tcp", "Tool", "Base", "b")


@pytest.mark.parametrize("method", ["explain", "derivable", "plan"])
def test_plan_explain_derivable_take_frames(graph: RelationGraph, method: str) -> None:
    ask = getattr(graph, method)
    for short, long in (
        (ask("twist", TCP, BASE, coord=BASE), ask("twist", "tcp", "Tool", "Base", "b")),
        (ask("pose", TCP, BASE), ask("pose", "tcp", "tcp", "Tool", "b", "b", "Base")),
        (ask("position", TCP, BASE), ask("position", "tcp", "Tool", "b", "Base", "b")),
    ):
        if method == "plan":
            assert short.query == long.query
        else:
            assert short == long
    with pytest.raises(SemanticError, match="coord= is required"):
        ask("twist", TCP, BASE)


@pytest.mark.parametrize(
    ("call", "error", "code", "message"),
    [
        (
            lambda g: g.twist(TCP, BASE),
            SemanticError,
            "geo-coord-frame",
            "RelationGraph.twist: coord= is required",
        ),
        (
            lambda g: g.pose(TCP, BASE, coord=BASE),
            SemanticError,
            "geo-coord-frame",
            "RelationGraph.pose: no coord=: the coordinate frame of a PoseCoord is pinned",
        ),
        (
            lambda g: g.pose(TCP, "b"),
            SemanticError,
            "geo-kind",
            "RelationGraph.pose: the argument 'ref' must be a Frame, given str",
        ),
        (
            lambda g: g.twist(TCP, BASE, coord="b"),
            SemanticError,
            "geo-kind",
            "RelationGraph.twist: the argument 'coord' must be a Frame, given str",
        ),
        (
            lambda g: g.pose("tcp", "b"),
            TypeError,
            None,
            "RelationGraph.pose: 6 names expected (point, orientation_frame, body, ref_point, "
            "ref_orientation_frame, ref_body), given 2",
        ),
        (
            lambda g: g.pose(TCP, BASE, FLANGE),
            TypeError,
            None,
            "RelationGraph.pose: 2 Frame arguments expected (frame, ref), given 3",
        ),
    ],
)
def test_refusals_by_frames(
    graph: RelationGraph, call: Any, error: type[Exception], code: str | None, message: str
) -> None:
    with pytest.raises(error) as caught:
        call(graph)
    assert str(caught.value).startswith(message)
    assert getattr(caught.value, "code", None) == code
