"""RelationGraph under threads: queries while others add, remove, update, declare.

The contract (graph.md, time.md): queries are safe to call from several threads
while another changes the graph. Each test runs a writer and readers with a tiny
switch interval (a thread switch every few bytecodes), and asserts that readers
see only the contract's refusals and only results of a state the graph went
through (never a torn mix of two).
"""

from __future__ import annotations

import contextlib
import sys
import threading
from collections.abc import Callable, Iterator

import numpy as np
import pytest

from geotypes import PoseCoord, PositionCoord, RelationGraph
from geotypes.graph._errors import GraphError
from geotypes.graph._guard import MISS, Guard


@pytest.fixture(autouse=True)
def tiny_switch_interval() -> Iterator[None]:
    before = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)
    try:
        yield
    finally:
        sys.setswitchinterval(before)


def _race(writer: Callable[[], None], reader: Callable[[], None], readers: int = 2) -> list[str]:
    """Run ``writer`` once and ``reader`` in a loop on other threads until it ends;
    every exception that escapes, as text."""
    errors: list[str] = []
    done = threading.Event()

    def read() -> None:
        while not done.is_set():
            try:
                reader()
            except Exception as error:  # the test reports them all
                errors.append(f"{type(error).__name__}: {error}")
                return

    def write() -> None:
        try:
            writer()
        except Exception as error:
            errors.append(f"writer {type(error).__name__}: {error}")
        finally:
            done.set()

    threads = [threading.Thread(target=read) for _ in range(readers)]
    threads.append(threading.Thread(target=write))
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=120)
    assert not any(t.is_alive() for t in threads), "a thread hung"
    return errors


def _position(point: str, ref: str, value: list[float]) -> PositionCoord:
    return PositionCoord(point, "B", ref, "B", "r", value)


def test_query_while_a_relation_on_its_path_is_removed_and_added() -> None:
    """Stale compiled plans read a removed relation: a raw KeyError (875,567 in one
    trial); a query sees the relation or a refusal, nothing else."""
    graph = RelationGraph()
    first = _position("b", "a", [1.0, 0.0, 0.0])
    second = _position("c", "b", [0.0, 2.0, 0.0])
    graph.add(first)
    graph.add(second)
    expected = np.array([1.0, 2.0, 0.0])

    def writer() -> None:
        for _ in range(1000):
            graph.remove(second)
            graph.add(second)

    def reader() -> None:
        try:
            result = graph.position("c", "B", "a", "B", "r")
        except GraphError:  # the contract's refusals (c unknown or disconnected)
            return
        np.testing.assert_array_equal(np.asarray(result), expected)

    assert _race(writer, reader) == []


def test_results_are_never_torn_by_updates() -> None:
    """Eight relations of a chain updated one by one to generation k (mod 64, six bits
    of x each), in the order the plan of the inverse query reads them (each load
    followed by an inverse): a query sees the first j updated ones at k and the
    others at k - 1, a state the graph went through, never an older relation
    read after a newer one."""
    links = 8
    order = list(range(links))  # the writer's order
    graph = RelationGraph()
    for i in range(links):
        graph.add(_position(f"p{i + 1}", f"p{i}", [0.0, 0.0, 0.0]))
    torn: list[list[int]] = []

    def writer() -> None:
        for k in range(1, 600):
            for i in order:
                value = float((k % 64) << (6 * i))
                graph.update(_position(f"p{i + 1}", f"p{i}", [value, 0.0, 0.0]))

    def reader() -> None:
        x = -int(np.asarray(graph.position("p0", "B", f"p{links}", "B", "r"))[0])
        generations = [(x >> (6 * i)) & 63 for i in order]
        newest = generations[0]
        j = next((n for n, g in enumerate(generations) if g != newest), links)
        if any(g != (newest - 1) % 64 for g in generations[j:]):
            torn.append(generations)

    assert _race(writer, reader) == []
    assert torn == []


def test_to_dict_while_adding() -> None:
    """``to_dict()`` during ``add``: "RuntimeError: dictionary changed size during
    iteration"; each record is the graph after some number of adds."""
    graph = RelationGraph()
    records: list[int] = []

    def writer() -> None:
        for k in range(1, 1500):
            graph.add(_position(f"p{k}", f"p{k - 1}", [float(k), 0.0, 0.0]))

    def reader() -> None:
        items = graph.to_dict()["items"]
        names = [tuple(item["names"]) for item in items]
        assert names == [(f"p{k}", "B", f"p{k - 1}", "B", "r") for k in range(1, len(names) + 1)]
        records.append(len(items))

    assert _race(writer, reader) == []
    assert records


def test_every_change_against_queries_and_drawings() -> None:
    """Adds, removes, updates, rigid, attach against pose queries, describe, explain,
    check and derivable: only the contract's refusals, only consistent results."""
    graph = RelationGraph()
    eye = np.eye(4)
    base = PoseCoord("t", "t", "T", "w", "w", "W", "w", eye)
    graph.add(base)
    moved = eye.copy()
    moved[0, 3] = 1.0

    def writer() -> None:
        for k in range(100):
            extra = PoseCoord(f"x{k}", f"x{k}", f"X{k}", "t", "t", "T", "t", moved)
            graph.add(extra)
            graph.attach(f"X{k}", points=[f"q{k}"])
            graph.rigid(f"X{k}", "T")
            graph.update(base)
            graph.remove(extra)
            graph.add(extra)

    def reader() -> None:
        k = len(graph) // 3
        try:
            result = graph.pose(f"x{k}", f"x{k}", f"X{k}", "w", "w", "W")
        except GraphError:
            pass
        else:
            np.testing.assert_array_equal(np.asarray(result), moved)
        graph.describe()
        graph.to_dict()
        graph.check()
        graph.derivable("pose", "t", "t", "T", "w", "w", "W")
        with contextlib.suppress(GraphError):
            graph.explain("pose", f"x{k}", f"x{k}", f"X{k}", "w", "w", "W")

    assert _race(writer, reader) == []


def test_guard_keeps_an_attempt_only_if_no_writer_ran() -> None:
    """The mechanism stores share (``_guard.py``): a lock-free attempt during which a
    writer ran is retried, its exception included; ``MISS`` goes to the locked path."""
    guard = Guard()
    calls: list[str] = []

    def interrupted() -> str:
        calls.append("attempt")
        if len(calls) == 1:
            with guard:  # a writer runs meanwhile: this attempt does not count
                pass
            raise KeyError("a removed relation")
        return "stable"

    assert guard.read(interrupted, lambda: "locked") == "stable"
    assert calls == ["attempt", "attempt"]
    assert guard.read(lambda: MISS, lambda: "locked") == "locked"
    with pytest.raises(KeyError):  # no writer ran: the attempt's own error
        guard.read(lambda: {}["x"], lambda: "locked")
    with guard, guard:  # nested writes: odd inside, even after
        assert guard.version % 2 == 1
    assert guard.version % 2 == 0
