"""Properties of the temporal graph for random series (hypothesis).

- a query at a sample's own stamp returns that sample exactly, for every law;
- interpolation is continuous: one nanosecond before a sample is within the
  motion's rate of that sample, on both sides of it;
- a snapshot's answers equal the temporal queries at the same stamp.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from geotypes import PoseCoord, PositionCoord, TemporalRelationGraph
from tests.time.support import poses

BASE = ("b", "b", "Base", "m", "m", "Map")


@st.composite
def series(draw: Any, min_gap: int = 10**6) -> tuple[Any, Any]:
    n = draw(st.integers(2, 7))
    gaps = draw(st.lists(st.integers(min_gap, 10**9), min_size=n - 1, max_size=n - 1))
    start = draw(st.integers(-(10**12), 10**12))
    stamps = np.cumsum(np.array([start, *gaps], dtype=np.int64))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    return stamps, poses(rng.normal(scale=1.0, size=(n, 3)), rng.normal(scale=3.0, size=(n, 3)))


def graph(stamps: Any, x: Any, law: str) -> TemporalRelationGraph:
    tg = TemporalRelationGraph()
    tg.add_series(PoseCoord(*BASE, "m", x), stamps, interpolation=law)
    return tg


@settings(max_examples=40, deadline=None)
@given(series(), st.sampled_from(["mixed", "screw", "hold", "none"]))
def test_a_sample_stamp_returns_the_sample_exactly(data: tuple[Any, Any], law: str) -> None:
    stamps, x = data
    tg = graph(stamps, x, law)
    assert np.array_equal(np.asarray(tg.pose(*BASE, at=stamps).relation), x)
    for k in range(len(stamps)):
        assert np.array_equal(np.asarray(tg.pose(*BASE, at=int(stamps[k])).relation), x[k])


@settings(max_examples=40, deadline=None)
@given(series(), st.integers(1, 10**5))
def test_positions_at_their_stamps_exactly(data: tuple[Any, Any], offset: int) -> None:
    stamps, x = data
    tg = TemporalRelationGraph()
    p = x[:, :3, 3] * offset
    tg.add_series(PositionCoord("p", "A", "q", "B", "q", p), stamps)
    assert np.array_equal(np.asarray(tg.position("p", "A", "q", "B", "q", at=stamps).relation), p)


@settings(max_examples=40, deadline=None)
@given(series(), st.sampled_from(["mixed", "screw"]))
def test_interpolation_is_continuous(data: tuple[Any, Any], law: str) -> None:
    stamps, x = data
    tg = graph(stamps, x, law)
    for k in range(1, len(stamps)):
        gap = int(stamps[k] - stamps[k - 1])
        near = np.array([stamps[k] - 1, stamps[k - 1] + 1])
        got = np.asarray(tg.pose(*BASE, at=near).relation)
        # the motion of a segment is at most pi rad and |dp| + pi |p| apart: 1 ns of it
        # moves by (size) / gap; 10x margin
        size = (
            np.pi * (1 + np.abs(x[k - 1 : k + 1, :3, 3]).max())
            + np.abs(x[k, :3, 3] - x[k - 1, :3, 3]).max()
        )
        bound = 10 * size / gap + 1e-9
        assert np.abs(got[0] - x[k]).max() <= bound
        assert np.abs(got[1] - x[k - 1]).max() <= bound


@settings(max_examples=30, deadline=None)
@given(series(), series(), st.floats(0.0, 1.0), st.sampled_from(["mixed", "screw"]))
def test_a_snapshot_answers_as_the_temporal_queries(
    first: tuple[Any, Any], second: tuple[Any, Any], where: float, law: str
) -> None:
    (s1, x1), (s2, x2) = first, second
    s2 = s2 - s2[0] + s1[0]  # overlapping windows
    tg = TemporalRelationGraph()
    tg.add_series(PoseCoord(*BASE, "m", x1), s1, law)
    tg.add_series(PoseCoord("c", "c", "Cam", "b", "b", "Base", "b", x2), s2, law)
    tg.add(PoseCoord("l", "l", "Lens", "c", "c", "Cam", "c", x1[0]))
    end = min(int(s1[-1]), int(s2[-1]))
    t = int(s1[0] + where * (end - s1[0]))
    snap = tg.snapshot(at=t)
    for names in (("l", "l", "Lens", "m", "m", "Map"), ("c", "c", "Cam", "m", "m", "Map"), BASE):
        expected = np.asarray(tg.pose(*names, at=t).relation)
        assert np.array_equal(np.asarray(snap.pose(*names)), expected)
        batch = np.asarray(tg.pose(*names, at=np.array([t, t])).relation)
        assert np.allclose(batch[0], expected, atol=1e-9)
