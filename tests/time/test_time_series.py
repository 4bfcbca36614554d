"""Series and statics: add_series, append, add(static=True), and their refusals.

Every refusal of time.md's table that a writer can meet, with its structured fields,
and "a refused call changes nothing".
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from geotypes import PoseCoord, PositionCoord, TemporalRelationGraph, WrenchCoord, rules
from geotypes.graph._time_errors import TimeError
from tests.time.support import base_in_map, poses

STAMPS = np.array([0, 100, 200], dtype=np.int64)


def three() -> Any:
    return base_in_map(poses(np.zeros((3, 3)), [[0, 0, 0], [1, 0, 0], [2, 0, 0]]))


def refused(code: str, call: Any) -> Any:
    with pytest.raises(TimeError) as caught:
        call()
    error = caught.value
    assert error.code == code
    assert code in {c.name for c in rules.TIME_CODES}
    return error


def state(tg: TemporalRelationGraph) -> Any:
    """Everything observable about a graph, to show a refused call changed nothing."""
    out = [repr(tg), len(tg)]
    for item in tg._items.values():
        st = getattr(item, "state", None)
        if st is not None:
            out.append((item.names, st.stamps.tolist(), st.numbers.tolist(), item.law))
    return out


def test_series_answers_at_its_stamps_and_window() -> None:
    tg = TemporalRelationGraph()
    tg.add_series(three(), STAMPS)
    assert tg.window(("b", "b", "Base", "m", "m", "Map", "m")) == (0, 200)
    assert tg.window(three()[0]) == (0, 200)
    got = tg.pose("b", "b", "Base", "m", "m", "Map", at=100)
    assert got.stamp == 100
    assert np.array_equal(np.asarray(got.relation), np.asarray(three()[1]))


@pytest.mark.parametrize(
    ("stamps", "index"),
    [([0, 100, 100], 2), ([0, 200, 100], 2), ([5, 0, 10], 1), ([0, 100], 2), ([0, 1, 2, 3], 3)],
)
def test_order_refused_with_index(stamps: list[int], index: int) -> None:
    tg = TemporalRelationGraph()
    error = refused("geo-time-order", lambda: tg.add_series(three(), np.array(stamps)))
    assert error.index == index
    assert "pose of (b,[b])|Base w.r.t. (m,[m])|Map" in error.relation
    assert len(tg) == 0


@pytest.mark.parametrize(
    "stamps", [np.array([0.0, 1.0, 2.0]), [0, 1.5, 2], [0, True, 2], "0 1 2", np.array([[0, 1, 2]])]
)
def test_float_or_non_integer_stamps_refused(stamps: Any) -> None:
    tg = TemporalRelationGraph()
    error = refused("geo-time-stamp", lambda: tg.add_series(three(), stamps))
    assert error.value is not None
    assert "integer nanoseconds" in str(error)
    assert len(tg) == 0


@pytest.mark.parametrize("at", [1.0, np.float64(100.0), np.array([0.5]), True, 2**63, None])
def test_query_stamps_must_be_integers(at: Any) -> None:
    tg = TemporalRelationGraph()
    tg.add_series(three(), STAMPS)
    error = refused("geo-time-stamp", lambda: tg.pose("b", "b", "Base", "m", "m", "Map", at=at))
    assert error.value is at or error.value == at or isinstance(error.value, np.ndarray)


def test_numpy_integer_stamps_accepted() -> None:
    tg = TemporalRelationGraph()
    tg.add_series(three(), STAMPS.astype(np.uint32))
    got = tg.pose("b", "b", "Base", "m", "m", "Map", at=np.int32(100))
    assert got.stamp == 100


def test_interpolation_that_does_not_fit_refused() -> None:
    tg = TemporalRelationGraph()
    wrench = WrenchCoord("s", "Tool", "Env", "s", np.zeros((2, 6)))
    error = refused(
        "geo-time-interpolation",
        lambda: tg.add_series(wrench, [0, 1], interpolation="screw"),
    )
    assert error.law == "screw"
    assert error.allowed == ("none", "linear", "hold")
    assert "wrench on Tool applied by Env" in error.relation
    refused("geo-time-interpolation", lambda: tg.add_series(three(), STAMPS, interpolation="x"))
    position = PositionCoord("p", "A", "q", "B", "q", np.zeros((2, 3)))
    refused(
        "geo-time-interpolation", lambda: tg.add_series(position, [0, 1], interpolation="mixed")
    )
    assert len(tg) == 0


def test_defaults_per_kind() -> None:
    tg = TemporalRelationGraph()
    tg.add_series(three(), STAMPS)
    tg.add_series(PositionCoord("p", "A", "q", "B", "q", np.zeros((2, 3))), [0, 1])
    tg.add_series(WrenchCoord("s", "Tool", "Env", "s", np.zeros((2, 6))), [0, 1])
    laws = {item.kind: item.law for item in tg._items.values()}  # type: ignore[union-attr]
    assert laws == {"PoseCoord": "mixed", "PositionCoord": "linear", "WrenchCoord": "none"}


def test_append_streams_in_order_and_out_of_order() -> None:
    tg = TemporalRelationGraph()
    samples = three()
    tg.append(samples[0], 0)
    tg.append(samples[2], 200)
    tg.append(samples[1], 100)  # late, but inside the window: inserted in order
    assert tg.window(samples[0]) == (0, 200)
    got = tg.pose("b", "b", "Base", "m", "m", "Map", at=np.array([0, 100, 200, 150]))
    assert np.allclose(np.asarray(got.relation)[:, 0, 3], [0, 1, 2, 1.5])
    for i in range(3, 100):
        tg.append(base_in_map(poses([0, 0, 0], [i, 0, 0])[0]), 100 * i)
    assert tg.window(samples[0]) == (0, 9900)
    got = tg.pose("b", "b", "Base", "m", "m", "Map", at=9850)
    assert np.asarray(got.relation)[0, 3] == 98.5


def test_exact_duplicate_is_a_no_op_and_other_numbers_refused() -> None:
    tg = TemporalRelationGraph()
    samples = three()
    tg.add_series(samples, STAMPS)
    before = state(tg)
    tg.append(samples[1], 100)
    assert state(tg) == before
    error = refused("geo-time-duplicate", lambda: tg.append(samples[2], 100))
    assert error.stamp == 100
    assert "pose of (b,[b])|Base" in error.relation
    assert state(tg) == before
    tg.append(samples[2], 100, replace=True)
    got = tg.pose("b", "b", "Base", "m", "m", "Map", at=100)
    assert np.array_equal(np.asarray(got.relation), np.asarray(samples[2]))


def test_window_keeps_the_newest_and_refuses_older_appends() -> None:
    tg = TemporalRelationGraph(window_ns=1000)
    for i in range(30):
        tg.append(base_in_map(poses([0, 0, 0], [i, 0, 0])[0]), 100 * i)
    oldest, newest = tg.window(("b", "b", "Base", "m", "m", "Map", "m"))
    assert (oldest, newest) == (1900, 2900)
    before = state(tg)
    error = refused("geo-time-window", lambda: tg.append(three()[0], 1800))
    assert (error.stamp, error.oldest_kept) == (1800, 1900)
    assert state(tg) == before
    tg.append(base_in_map(poses([0, 0, 0], [0.5, 0, 0])[0]), 1950)  # inside: accepted
    late = refused(
        "geo-time-extrapolation", lambda: tg.pose("b", "b", "Base", "m", "m", "Map", at=1000)
    )
    assert late.direction == "past"
    assert (late.oldest, late.newest) == (1900, 2900)


def test_static_results_have_no_stamp() -> None:
    tg = TemporalRelationGraph()
    camera = PoseCoord("c", "c", "Camera", "b", "b", "Base", "b", np.eye(4))
    tg.add(camera, source="calibration")
    got = tg.pose("c", "c", "Camera", "b", "b", "Base", at=123)
    assert got.stamp is None
    assert got.relation == camera
    batch = tg.pose("c", "c", "Camera", "b", "b", "Base", at=np.array([1, 2]))
    assert batch.stamp is None


def test_static_and_series_refuse_each_other() -> None:
    tg = TemporalRelationGraph()
    camera = PoseCoord("c", "c", "Camera", "b", "b", "Base", "b", np.eye(4))
    tg.add(camera)
    before = state(tg)
    error = refused("geo-time-static", lambda: tg.append(camera, 5))
    assert "pose of (c,[c])|Camera" in error.relation
    refused("geo-time-static", lambda: tg.append(camera.inverse(), 5))
    refused(
        "geo-time-static",
        lambda: tg.add_series(
            PoseCoord("c", "c", "Camera", "b", "b", "Base", "b", np.tile(np.eye(4), (2, 1, 1))),
            [0, 1],
        ),
    )
    assert state(tg) == before
    tg.add_series(three(), STAMPS)
    refused("geo-time-static", lambda: tg.add(three()[0]))
    refused("geo-time-static", lambda: tg.add(three()[0].inverse()))
    refused("geo-time-static", lambda: tg.add(camera, static=False))


def test_empty_series_refused_at_query() -> None:
    tg = TemporalRelationGraph()
    tg.add_series(base_in_map(np.zeros((0, 4, 4))), np.zeros(0, dtype=np.int64))
    error = refused("geo-time-empty", lambda: tg.pose("b", "b", "Base", "m", "m", "Map", at=0))
    assert "pose of (b,[b])|Base" in error.relation
    refused("geo-time-empty", lambda: tg.window(("b", "b", "Base", "m", "m", "Map", "m")))


def test_graph_refusals_still_apply() -> None:
    from geotypes.graph._errors import GraphDuplicateError

    tg = TemporalRelationGraph()
    tg.add_series(three(), STAMPS)
    before = state(tg)
    with pytest.raises(GraphDuplicateError) as caught:
        tg.add_series(three(), STAMPS + 1000)
    assert caught.value.operation == "TemporalRelationGraph.add_series"
    assert str(caught.value).startswith("TemporalRelationGraph.add_series: the PoseCoord")
    assert state(tg) == before


def test_streaming_queries_reuse_segment_terms_across_appends() -> None:
    """Each append publishes a new state; a query's per-segment terms carry over, so a
    query after an append computes only the new segment (and answers as a fresh graph)."""
    tg = TemporalRelationGraph(window_ns=500)
    fresh = TemporalRelationGraph()
    rng = np.random.default_rng(5)
    for i in range(40):
        sample = base_in_map(poses(rng.normal(size=3), rng.normal(size=3))[0])
        tg.append(sample, 100 * i)
        fresh.append(sample, 100 * i)
        if i:
            t = 100 * i - 37
            got = tg.pose("b", "b", "Base", "m", "m", "Map", at=t)
            want = fresh.pose("b", "b", "Base", "m", "m", "Map", at=np.array([t]))
            assert np.allclose(np.asarray(got.relation), np.asarray(want.relation)[0], atol=1e-12)
    rows = next(iter(tg._items.values())).state.cache["rows:Pose:mixed"]  # type: ignore[union-attr]
    assert len(rows) <= 2 * 6 + 16
