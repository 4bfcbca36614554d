"""Queries from several threads while another appends, adds and removes.

The series is an exact constant mixed twist (p = v t, R = exp(w t)), so "mixed"
interpolation reproduces it exactly at any stamp: a torn sample (stamp of one append,
numbers of another) would show as a wrong pose. The switch interval is tiny so that
threads interleave inside the graph's methods. Only the contract's errors may appear
(a relation on the path removed for a moment: a ``SemanticError`` of the graph).
"""

from __future__ import annotations

import sys
import threading
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from geotypes import PoseCoord, SemanticError, TemporalRelationGraph

V = np.array([1.0, -2.0, 0.5])
W = np.array([0.0, 0.0, 0.3])
STEP = 10**7  # 10 ms
COUNT = 400


def exact(t: Any) -> Any:
    t = np.atleast_1d(t) * 1e-9
    out = np.tile(np.eye(4), (len(t), 1, 1))
    out[:, :3, :3] = Rotation.from_rotvec(np.outer(t, W)).as_matrix()
    out[:, :3, 3] = np.outer(t, V)
    return out


def sample(i: int) -> PoseCoord[Any, Any, Any, Any, Any, Any, Any]:
    return PoseCoord("b", "b", "Base", "m", "m", "Map", "m", exact(i * STEP)[0])


@pytest.fixture(autouse=True)
def tiny_switch_interval() -> Iterator[None]:
    before = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)
    try:
        yield
    finally:
        sys.setswitchinterval(before)


def run_together(*threads: threading.Thread) -> None:
    """Start the threads, then wait for each (two minutes at most)."""
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=120)


def test_readers_while_a_writer_appends_adds_and_removes() -> None:
    tg = TemporalRelationGraph()
    tg.append(sample(0), 0)
    tg.append(sample(1), STEP)
    camera = PoseCoord("c", "c", "Camera", "b", "b", "Base", "b", np.eye(4))
    tg.add(camera)
    newest = [STEP]
    done = threading.Event()
    failures: list[BaseException] = []
    contract_errors: list[str] = []

    def writer() -> None:
        try:
            for i in range(2, COUNT):
                tg.append(sample(i), i * STEP)
                newest[0] = i * STEP
                if i % 25 == 0:  # structure changes on and off the queried path
                    tg.remove(camera)
                    tg.add(camera)
                    other = PoseCoord("x", "x", "X", "m", "m", "Map", "m", np.eye(4))
                    tg.add(other)
                    tg.remove(other)
        except BaseException as error:
            failures.append(error)
        finally:
            done.set()

    def reader(seed: int) -> None:
        rng = np.random.default_rng(seed)
        try:
            while not done.is_set():
                top = newest[0]
                t = np.sort(rng.integers(0, top + 1, size=8))
                try:
                    got = tg.pose("c", "c", "Camera", "m", "m", "Map", at=t)
                    one = tg.pose("b", "b", "Base", "m", "m", "Map", at=int(t[-1]))
                except SemanticError as error:  # the camera removed for a moment
                    contract_errors.append(error.code)
                    continue
                if not np.allclose(np.asarray(got.relation), exact(t), atol=1e-9):
                    raise AssertionError(f"torn result at {t}")
                if not np.allclose(np.asarray(one.relation), exact(t[-1])[0], atol=1e-9):
                    raise AssertionError(f"torn result at {t[-1]}")
        except BaseException as error:
            failures.append(error)

    readers = [threading.Thread(target=reader, args=(seed,)) for seed in range(3)]
    run_together(*readers, threading.Thread(target=writer))
    assert not failures, failures
    assert set(contract_errors) <= {"geo-graph-unknown", "geo-graph-disconnected"}
    # no lost sample: every append is there, in order
    stamps = tg._items[next(iter(tg._items))].state.stamps  # type: ignore[union-attr]
    assert np.array_equal(stamps, np.arange(COUNT) * STEP)


def test_appends_from_several_threads_are_all_kept() -> None:
    tg = TemporalRelationGraph()
    tg.append(sample(0), 0)

    def writer(offset: int) -> None:
        for i in range(1 + offset, COUNT, 4):
            tg.append(sample(i), i * STEP)

    run_together(*(threading.Thread(target=writer, args=(k,)) for k in range(4)))
    assert tg.window(("b", "b", "Base", "m", "m", "Map", "m")) == (0, (COUNT - 1) * STEP)
    t = np.arange(0, (COUNT - 1) * STEP, STEP // 3)
    assert np.allclose(
        np.asarray(tg.pose("b", "b", "Base", "m", "m", "Map", at=t).relation), exact(t)
    )


@pytest.mark.parametrize("pure", [False, True], ids=["compiled", "pure-python"])
def test_an_append_carries_caches_that_readers_are_filling(
    pure: bool, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Each append carries the per-segment caches over to the new state while readers of
    the old state add to them (a batch's columns, a single stamp's segment rows): the
    carry must copy, not iterate a dict that another thread is growing."""
    if pure:  # the single stamps through _series.at_one, which fills the segment rows
        monkeypatch.setattr("geotypes.graph._time._series_at", None)
    tg = TemporalRelationGraph(window_ns=64 * STEP)  # old segments dropped as it goes
    tg.append(sample(0), 0)
    tg.append(sample(1), STEP)
    done = threading.Event()
    failures: list[BaseException] = []

    def writer() -> None:
        try:
            for i in range(2, 10 * COUNT):
                tg.append(sample(i), i * STEP)
        except BaseException as error:
            failures.append(error)
        finally:
            done.set()

    def reader(seed: int) -> None:
        rng = np.random.default_rng(seed)
        try:
            while not done.is_set():
                oldest, newest = tg.window(("b", "b", "Base", "m", "m", "Map", "m"))
                t = np.sort(rng.integers(oldest, newest + 1, size=4))
                try:
                    tg.pose("b", "b", "Base", "m", "m", "Map", at=t)
                    tg.pose("b", "b", "Base", "m", "m", "Map", at=int(t[0]))
                except SemanticError as error:  # the window moved on past t
                    if error.code != "geo-time-extrapolation":
                        raise
        except BaseException as error:
            failures.append(error)

    readers = [threading.Thread(target=reader, args=(seed,)) for seed in range(3)]
    run_together(*readers, threading.Thread(target=writer))
    assert not failures, failures
