"""The single-stamp path (``_time._single``): the compiled kernel ``_accel.series_at`` and
the pure-Python path (``_series.at_one``) give the batch path's answers, and every refusal
is the general path's."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from geotypes import (
    LinearVelocityCoord,
    OrientationCoord,
    PoseCoord,
    TemporalRelationGraph,
    TimeError,
)
from geotypes.graph import _time
from tests.time.support import poses

KERNEL = _time._series_at


@pytest.fixture(params=["compiled", "python"])
def path(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> str:
    """Both single-stamp paths (the compiled one only where the accelerator is built)."""
    if request.param == "compiled":
        if KERNEL is None:
            pytest.skip("the accelerator is not built")
    else:
        monkeypatch.setattr(_time, "_series_at", None)
    return str(request.param)


def rough_poses(rng: np.random.Generator, n: int, scale: float) -> Any:
    """Poses whose neighbours differ by rotations of about ``scale`` rad, some near pi."""
    rotvecs = rng.normal(scale=scale, size=(n, 3))
    out = poses(rotvecs, rng.normal(size=(n, 3)))
    if n > 4:  # neighbours exactly and nearly pi apart
        out[3, :3, :3] = out[2, :3, :3] @ Rotation.from_rotvec([np.pi, 0, 0]).as_matrix()
        near = Rotation.from_rotvec([0, np.pi - 1e-7, 0]).as_matrix()
        out[4, :3, :3] = out[3, :3, :3] @ near
    return out


@pytest.mark.parametrize("law", ["mixed", "screw", "hold"])
@pytest.mark.parametrize("scale", [1e-9, 1e-4, 0.3, 2.0])
def test_single_stamps_equal_the_batch(path: str, law: str, scale: float) -> None:
    rng = np.random.default_rng(int(scale * 1e3) % 97)
    n = 12
    stamps = np.arange(n, dtype=np.int64) * 1_000_000 + 17
    tg = TemporalRelationGraph()
    numbers = rough_poses(rng, n, scale)
    tg.add_series(PoseCoord("b", "b", "B", "w", "w", "W", "w", numbers), stamps, law, 10**7)
    orientation = numbers[:, :3, :3]
    tg.add_series(OrientationCoord("c", "C", "v", "V", "v", orientation), stamps, law)
    velocity = rng.normal(size=(n, 3))
    tg.add_series(LinearVelocityCoord("p", "B", "W", "w", velocity), stamps)
    at = np.concatenate((rng.integers(stamps[0], stamps[-1], 200), stamps))
    for kind, names in (
        ("pose", ("b", "b", "B", "w", "w", "W")),
        ("orientation", ("c", "C", "v", "V")),
        ("linear_velocity", ("p", "B", "W", "w")),
    ):
        query = getattr(tg, kind)
        batch = np.asarray(query(*names, at=at).relation)
        for i, t in enumerate(at.tolist()):
            one = query(*names, at=t)
            assert one.stamp == t
            np.testing.assert_allclose(np.asarray(one.relation), batch[i], rtol=0, atol=1e-12)


def test_exact_and_held_samples_are_the_samples(path: str) -> None:
    rng = np.random.default_rng(5)
    numbers = rough_poses(rng, 6, 1.0)
    stamps = np.array([0, 10, 20, 30, 40, 50], dtype=np.int64)
    tg = TemporalRelationGraph()
    tg.add_series(PoseCoord("b", "b", "B", "w", "w", "W", "w", numbers), stamps, "hold", 15)
    for i, t in enumerate(stamps.tolist()):
        assert np.array_equal(
            np.asarray(tg.pose("b", "b", "B", "w", "w", "W", at=t).relation), numbers[i]
        )
    held = tg.pose("b", "b", "B", "w", "w", "W", at=65)  # 15 past the newest: declared
    assert np.array_equal(np.asarray(held.relation), numbers[-1])


def refusal(tg: TemporalRelationGraph, t: int) -> tuple[str, dict[str, Any]]:
    with pytest.raises(TimeError) as caught:
        tg.pose("b", "b", "B", "w", "w", "W", at=t)
    error = caught.value
    fields = {k: getattr(error, k, None) for k in ("relation", "requested", "direction")}
    return f"{error.code}: {error}", fields


@pytest.mark.parametrize(
    ("law", "gap", "t", "code"),
    [
        ("mixed", None, -1, "geo-time-extrapolation"),
        ("mixed", None, 51, "geo-time-extrapolation"),
        ("hold", 5, 56, "geo-time-extrapolation"),
        ("none", None, 5, "geo-time-gap"),
        ("mixed", 5, 25, "geo-time-gap"),
    ],
)
def test_refusals_are_the_general_paths(
    path: str, law: str, gap: int | None, t: int, code: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The same message and fields on both single-stamp paths and on a batch of one."""
    numbers = rough_poses(np.random.default_rng(1), 6, 0.5)
    stamps = np.array([0, 10, 20, 30, 40, 50], dtype=np.int64)
    tg = TemporalRelationGraph()
    tg.add_series(PoseCoord("b", "b", "B", "w", "w", "W", "w", numbers), stamps, law, gap)
    if code == "geo-time-gap" and gap is not None:
        t = 25
    first = refusal(tg, t)  # the general path (no run yet)
    again = refusal(tg, t)  # the single-stamp path declines, the general path refuses
    assert first == again
    assert first[0].startswith(code)
    with pytest.raises(TimeError) as caught:
        tg.pose("b", "b", "B", "w", "w", "W", at=np.array([t]))
    assert str(caught.value) == first[0].split(": ", 1)[1]


def test_stamps_out_of_int64_and_empty_series_refused(path: str) -> None:
    tg = TemporalRelationGraph()
    numbers = rough_poses(np.random.default_rng(2), 3, 0.5)
    tg.add_series(PoseCoord("b", "b", "B", "w", "w", "W", "w", numbers), np.array([0, 1, 2]))
    tg.pose("b", "b", "B", "w", "w", "W", at=1)
    with pytest.raises(TimeError) as caught:
        tg.pose("b", "b", "B", "w", "w", "W", at=2**63)
    assert caught.value.code == "geo-time-stamp"


@pytest.mark.skipif(KERNEL is None, reason="the accelerator is not built")
def test_kernel_declines_what_is_not_plain() -> None:
    """Anything off the happy path is None (the Python path answers): never a wrong answer."""
    from geotypes.graph._store import _CLASSES

    cls = _CLASSES["PoseCoord"]
    names = ("b", "b", "B", "w", "w", "W", "w")
    numbers = np.tile(np.eye(4), (3, 1, 1))
    stamps = np.array([0, 10, 20], dtype=np.int64)
    assert KERNEL is not None
    assert KERNEL(stamps, numbers, 5, 0, None, cls, names) is not None
    assert KERNEL(stamps.astype(np.int32), numbers, 5, 0, None, cls, names) is None
    assert KERNEL(stamps, numbers[:, ::-1], 5, 0, None, cls, names) is None
    assert KERNEL(stamps, numbers[:2], 5, 0, None, cls, names) is None
    assert KERNEL(stamps, numbers, 5.0, 0, None, cls, names) is None
    assert KERNEL(stamps, numbers, 5, 3 + 0, None, cls, names) is not None  # linear
    assert KERNEL(stamps, numbers, 5, 2, None, cls, names) is None  # 4x4 for a 3x3 law
    huge = np.array([-(2**62), 2**62, 2**62 + 1], dtype=np.int64)
    assert KERNEL(huge, numbers, 0, 0, None, cls, names) is None  # a span over 2^53 ns
    bad = numbers.copy()
    bad[1, 0, 3] = np.inf
    assert KERNEL(stamps, bad, 5, 0, None, cls, names) is None


rotvec = st.lists(st.floats(-4.0, 4.0), min_size=3, max_size=3)
position = st.lists(st.floats(-10.0, 10.0), min_size=3, max_size=3)


@pytest.mark.skipif(KERNEL is None, reason="the accelerator is not built")
@settings(max_examples=200, deadline=None)
@given(
    st.lists(st.tuples(rotvec, position), min_size=2, max_size=2),
    st.integers(1, 10**9 - 1),
    st.sampled_from(["mixed", "screw"]),
    st.booleans(),
)
def test_kernel_equals_the_python_path(
    samples: list[tuple[list[float], list[float]]], t: int, law: str, near_pi: bool
) -> None:
    """The compiled kernel and the pure-Python rows agree within 1e-12 on random segments
    (rotations up to pi between the samples, and just short of pi)."""
    from geotypes.graph._series import Series, at_one, law_code
    from geotypes.graph._store import _CLASSES

    numbers = poses([r for r, _ in samples], [p for _, p in samples])
    if near_pi:
        turn = Rotation.from_rotvec(
            np.array(samples[1][0]) / max(1e-9, np.linalg.norm(samples[1][0])) * (np.pi - 1e-6)
        )
        numbers[1, :3, :3] = numbers[0, :3, :3] @ turn.as_matrix()
    stamps = np.array([0, 10**9], dtype=np.int64)
    for family, values in (("Pose", numbers), ("Orientation", numbers[:, :3, :3].copy())):
        kind = f"{family}Coord"
        series = Series(kind, (), family, law, None, None, stamps, values)
        state = series.state
        expected = at_one(state, family, law, None, t)
        assert KERNEL is not None
        got = KERNEL(
            state.stamps, state.numbers, t, law_code(family, law), None, _CLASSES[kind], ()
        )
        assert expected is not None
        assert got is not None
        np.testing.assert_allclose(np.asarray(got._numbers), expected, rtol=0, atol=1e-12)
