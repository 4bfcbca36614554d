"""Queries at stamps against independent computations.

"mixed" against scipy's Slerp plus a lerp of positions (tf2's law); "screw" against
scipy's expm/logm and pytransform3d's ScLERP; "hold", "none" and max_gap_ns at their
edges; N stamps in one pass equal to N single queries; time travel; snapshots; ready,
latest_common and explain.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from scipy.linalg import expm, logm
from scipy.spatial.transform import Rotation, Slerp

from geotypes import PoseCoord, PositionCoord, TemporalRelationGraph, TwistCoord
from geotypes.graph._time_errors import TimeError
from tests.time.support import base_in_map, poses, turn_graph

BASE = ("b", "b", "Base", "m", "m", "Map")
CAMERA = ("c", "c", "Camera", "m", "m", "Map")


def random_series(seed: int, n: int = 20) -> tuple[Any, Any]:
    rng = np.random.default_rng(seed)
    stamps = np.cumsum(rng.integers(1, 10**8, size=n))
    numbers = poses(rng.normal(size=(n, 3)), rng.normal(size=(n, 3)))
    return stamps, numbers


def numbers(stamped: Any) -> Any:
    return np.asarray(stamped.relation)


@pytest.mark.parametrize("seed", range(5))
def test_mixed_is_lerp_plus_slerp(seed: int) -> None:
    stamps, x = random_series(seed)
    tg = TemporalRelationGraph()
    tg.add_series(base_in_map(x), stamps, interpolation="mixed")
    rng = np.random.default_rng(seed + 100)
    t = np.sort(rng.integers(stamps[0], stamps[-1] + 1, size=200))
    got = numbers(tg.pose(*BASE, at=t))
    slerp = Slerp(stamps.astype(float), Rotation.from_matrix(x[:, :3, :3]))
    assert np.allclose(got[:, :3, :3], slerp(t.astype(float)).as_matrix(), atol=1e-9)
    for axis in range(3):
        assert np.allclose(got[:, axis, 3], np.interp(t, stamps, x[:, axis, 3]), atol=1e-9)


@pytest.mark.parametrize("seed", range(5))
def test_screw_is_sclerp(seed: int) -> None:
    stamps, x = random_series(seed, n=6)
    tg = TemporalRelationGraph()
    tg.add_series(base_in_map(x), stamps, interpolation="screw")
    rng = np.random.default_rng(seed + 7)
    for t in rng.integers(stamps[0], stamps[-1], size=10):
        k = int(np.searchsorted(stamps, t, side="right")) - 1
        s = (t - stamps[k]) / (stamps[k + 1] - stamps[k])
        expected = x[k] @ expm(s * np.real(logm(np.linalg.inv(x[k]) @ x[k + 1])))
        assert np.allclose(numbers(tg.pose(*BASE, at=int(t))), expected, atol=1e-8)


def test_screw_matches_pytransform3d() -> None:
    pt = pytest.importorskip("pytransform3d.transformations")
    stamps, x = random_series(3, n=4)
    tg = TemporalRelationGraph()
    tg.add_series(base_in_map(x), stamps, interpolation="screw")
    for k in range(3):
        for s in (0.1, 0.5, 0.9):
            t = int(stamps[k] + s * (stamps[k + 1] - stamps[k]))
            s_exact = (t - stamps[k]) / (stamps[k + 1] - stamps[k])
            expected = pt.transform_sclerp(x[k], x[k + 1], s_exact)
            assert np.allclose(numbers(tg.pose(*BASE, at=t)), expected, atol=1e-8)


def test_the_two_pose_laws_differ_by_0_2_m_at_the_midpoint() -> None:
    mixed, _ = turn_graph("mixed")
    screw, _ = turn_graph("screw")
    a = numbers(mixed.pose(*BASE, at=5 * 10**8))[:3, 3]
    b = numbers(screw.pose(*BASE, at=5 * 10**8))[:3, 3]
    assert np.allclose(a, [0.5, 0, 0])
    assert np.linalg.norm(a - b) == pytest.approx(0.2, abs=0.01)
    # the rotations agree: both are slerp
    ra = numbers(mixed.pose(*BASE, at=5 * 10**8))[:3, :3]
    rb = numbers(screw.pose(*BASE, at=5 * 10**8))[:3, :3]
    assert np.allclose(ra, rb)


def test_batch_equals_single_queries_through_a_chain() -> None:
    tg, _ = turn_graph("mixed")
    t = np.linspace(0, 10**9, 37).astype(np.int64)
    batch = tg.pose(*CAMERA, at=t)
    assert np.array_equal(batch.stamp, t)
    for i, ti in enumerate(t):
        single = tg.pose(*CAMERA, at=int(ti))
        assert single.stamp == ti
        assert np.allclose(numbers(single), numbers(batch)[i], atol=1e-12)


def test_a_query_at_a_sample_stamp_returns_the_sample_exactly() -> None:
    stamps, x = random_series(11)
    for law in ("mixed", "screw", "hold", "none"):
        tg = TemporalRelationGraph()
        tg.add_series(base_in_map(x), stamps, interpolation=law)
        assert np.array_equal(numbers(tg.pose(*BASE, at=stamps)), x)
        assert np.array_equal(numbers(tg.pose(*BASE, at=int(stamps[4]))), x[4])


def test_hold_and_max_gap() -> None:
    stamps = np.array([0, 100, 200])
    x = poses(np.zeros((3, 3)), [[0, 0, 0], [1, 0, 0], [2, 0, 0]])
    tg = TemporalRelationGraph()
    tg.add_series(base_in_map(x), stamps, interpolation="hold", max_gap_ns=100)
    held = tg.pose(*BASE, at=np.array([0, 40, 99, 100, 300]))
    assert np.array_equal(numbers(held)[:, 0, 3], [0, 0, 0, 1, 2])
    with pytest.raises(TimeError) as caught:
        tg.pose(*BASE, at=301)
    error = caught.value
    assert (error.code, error.direction, error.requested) == (
        "geo-time-extrapolation",
        "future",
        301,
    )
    assert (error.oldest, error.newest) == (0, 200)
    assert "hold reaches 300" in str(error)
    narrow = TemporalRelationGraph()  # samples 100 ns apart, 50 allowed: a gap
    narrow.add_series(base_in_map(x), stamps, interpolation="hold", max_gap_ns=50)
    with pytest.raises(TimeError) as gap:
        narrow.pose(*BASE, at=40)
    assert (gap.value.code, gap.value.before, gap.value.after) == ("geo-time-gap", 0, 100)
    unbounded = TemporalRelationGraph()
    unbounded.add_series(base_in_map(x), stamps, interpolation="hold")
    assert np.asarray(unbounded.pose(*BASE, at=150).relation)[0, 3] == 1
    with pytest.raises(TimeError, match="future"):
        unbounded.pose(*BASE, at=201)  # no max_gap_ns: hold never passes the newest


def test_max_gap_refuses_interpolation_across_a_gap() -> None:
    stamps = np.array([0, 100, 1000])
    x = poses(np.zeros((3, 3)), np.zeros((3, 3)))
    tg = TemporalRelationGraph()
    tg.add_series(base_in_map(x), stamps, max_gap_ns=200)
    assert tg.pose(*BASE, at=50).stamp == 50
    with pytest.raises(TimeError) as caught:
        tg.pose(*BASE, at=np.array([50, 500]))
    error = caught.value
    assert (error.code, error.before, error.after) == ("geo-time-gap", 100, 1000)
    assert "pose of (b,[b])|Base" in error.relation
    assert tg.pose(*BASE, at=1000).stamp == 1000


def test_none_answers_only_at_its_own_stamps() -> None:
    tg = TemporalRelationGraph()
    wrench = TwistCoord("s", "Tool", "Env", "s", np.arange(12.0).reshape(2, 6))
    tg.add_series(wrench, [10, 20], interpolation="none")
    assert np.array_equal(numbers(tg.twist("s", "Tool", "Env", "s", at=20)), np.arange(6.0) + 6)
    with pytest.raises(TimeError) as caught:
        tg.twist("s", "Tool", "Env", "s", at=15)
    assert (caught.value.code, caught.value.before, caught.value.after) == ("geo-time-gap", 10, 20)
    assert "only at its own stamps" in str(caught.value)


def test_linear_for_vectors_component_wise() -> None:
    tg = TemporalRelationGraph()
    tg.add_series(PositionCoord("p", "A", "q", "B", "q", [[0, 0, 0], [2, 4, 6]]), [0, 10])
    got = tg.position("p", "A", "q", "B", "q", at=np.array([5, 10]))
    assert np.allclose(numbers(got), [[1, 2, 3], [2, 4, 6]])


def test_extrapolation_names_the_series_that_ran_out() -> None:
    tg, _ = turn_graph()
    tg.add_series(
        PoseCoord("m", "m", "Map", "o", "o", "Odom", "o", np.tile(np.eye(4), (2, 1, 1))),
        [0, 5 * 10**8],
    )
    with pytest.raises(TimeError) as caught:
        tg.pose("c", "c", "Camera", "o", "o", "Odom", at=np.array([0, 7 * 10**8]))
    error = caught.value
    assert error.code == "geo-time-extrapolation"
    assert error.direction == "future"
    assert "pose of (m,[m])|Map w.r.t. (o,[o])|Odom" in error.relation
    assert (error.requested, error.oldest, error.newest) == (7 * 10**8, 0, 5 * 10**8)
    with pytest.raises(TimeError) as past:
        tg.pose("c", "c", "Camera", "o", "o", "Odom", at=-1)
    assert past.value.direction == "past"


def test_time_travel_through_the_fixed_body() -> None:
    tg, _x = turn_graph("mixed")
    odom = poses([[0, 0, 0], [0, 0, 0.3]], [[0, 0, 0], [0, 2, 0]])
    tg.add_series(PoseCoord("m", "m", "Map", "o", "o", "Odom", "o", odom), [0, 10**9])
    t_source, t_target = 2 * 10**8, 8 * 10**8
    got = tg.pose(
        "c", "c", "Camera", "o", "o", "Odom", at=t_target, source_at=t_source, fixed_body="Map"
    )
    camera_in_map = tg.pose(*CAMERA, at=t_source).relation
    map_in_odom = tg.pose("m", "m", "Map", "o", "o", "Odom", at=t_target).relation
    assert np.allclose(numbers(got), np.asarray(camera_in_map.compose(map_in_odom)))
    assert got.stamp == t_target
    with pytest.raises(TimeError) as caught:
        tg.pose(
            "c", "c", "Camera", "b", "b", "Base", at=t_target, source_at=t_source, fixed_body="Map"
        )
    error = caught.value
    assert error.code == "geo-time-fixed-body"
    assert error.fixed_body == "Map"
    assert error.path == ('PoseCoord("c", "c", "Camera", "b", "b", "Base", "b")',)


def test_snapshot_equals_the_temporal_queries() -> None:
    tg, _ = turn_graph()
    t = 3 * 10**8
    snap = tg.snapshot(at=t)
    assert np.array_equal(np.asarray(snap.pose(*CAMERA)), numbers(tg.pose(*CAMERA, at=t)))
    assert len(snap) == len(tg)
    with pytest.raises(TimeError, match="future"):
        tg.snapshot(at=2 * 10**9)


def test_ready_and_latest_common() -> None:
    tg, _ = turn_graph()
    assert tg.ready("pose", *CAMERA, at=5)
    not_yet = tg.ready("pose", *CAMERA, at=2 * 10**9)
    assert not not_yet
    assert len(not_yet.missing) == 1
    assert "pose of (b,[b])|Base" in not_yet.missing[0]
    assert tg.latest_common("pose", *CAMERA) == 10**9
    assert tg.latest_common("pose", "c", "c", "Camera", "b", "b", "Base") is None  # static
    unknown = tg.ready("pose", "c", "c", "Camera", "x", "x", "X", at=0)
    assert not unknown
    assert "knows no" in unknown.reason


def test_explain_shows_each_interpolation() -> None:
    tg, _ = turn_graph()
    text = tg.explain("pose", *CAMERA, at=25 * 10**7)
    assert "interpolation 'mixed': between the samples at 0 and 1000000000 ns, s = 0.25" in text
    assert 'PoseCoord("c", "c", "Camera", "b", "b", "Base", "b"): static (stamp None)' in text
    assert "compose" in text
    namespace: dict[str, Any] = {}
    exec(text, namespace)  # the code runs, with the interpolated numbers
    assert np.allclose(np.asarray(namespace["result"]), numbers(tg.pose(*CAMERA, at=25 * 10**7)))


def test_queries_by_frames_equal_the_long_queries() -> None:
    from geotypes import Difference, Frame

    tg, _ = turn_graph()
    camera, base, world = Frame("c", "Camera"), Frame("b", "Base"), Frame("m", "Map")
    t = np.array([0, 3 * 10**8])
    assert tg.pose(camera, world, at=t).relation == tg.pose(*CAMERA, at=t).relation
    assert (
        tg.position(camera, world, at=5).relation
        == tg.position("c", "Camera", "m", "Map", "m", at=5).relation
    )
    assert (
        tg.orientation(camera, world, at=5).relation
        == tg.orientation("c", "Camera", "m", "Map", at=5).relation
    )
    by_frames = tg.twist(base, world, coord=world, at=5 * 10**8, estimate=Difference(10**6))
    long = tg.twist("b", "Base", "Map", "m", at=5 * 10**8, estimate=Difference(10**6))
    assert by_frames.relation == long.relation
    travel = tg.pose(camera, world, at=10**9, source_at=0, fixed_body="Map")
    assert travel.relation == tg.pose(*CAMERA, at=0).relation
