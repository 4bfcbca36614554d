"""Long chains planned as one fold step: the same names and numbers as step by step.

A chain of at least ``_plan.FOLD`` stored relations of one kind (and their inverses)
is one "fold" step: its names are computed once (every compose's constraints
checked) and it runs the compose kernels in one loop (``_accel.fold_poses`` for
single poses). These tests hold it to the plan written out step by step
(``unfold``), to the hand chain of ``compose`` calls, and to the pure-Python loop.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from geotypes import (
    OrientationCoord,
    PoseCoord,
    PositionCoord,
    RelationGraph,
    TwistCoord,
)
from geotypes.graph import _plan, _store
from geotypes.graph._errors import GraphShapeError
from tests.graph.support import rotation, transform

N = 40  # relations in each chain: more than _plan.FOLD


def _pose(k: int, parent: int, numbers: np.ndarray) -> PoseCoord:
    c, p = f"k{k}", f"k{parent}"
    return PoseCoord(c, c, f"B{k}", p, p, f"B{parent}", p, numbers)


def _chains(rng: np.random.Generator) -> dict[str, tuple[RelationGraph, list, tuple[str, ...]]]:
    """A chain of N relations of each kind, every third one stored the other way round
    (so the fold inverts it), with the query from one end to the other."""
    out = {}
    graph, stored = RelationGraph(), []
    for k in range(1, N + 1):
        relation = _pose(k, k - 1, transform(rng))
        if k % 3 == 0:
            relation = relation.inverse()
        graph.add(relation)
        stored.append(relation)
    out["pose"] = (graph, stored, (f"k{N}", f"k{N}", f"B{N}", "k0", "k0", "B0"))
    graph, stored = RelationGraph(), []
    for k in range(1, N + 1):
        o = OrientationCoord(f"a{k}", f"B{k}", f"a{k - 1}", f"B{k - 1}", f"a{k - 1}", rotation(rng))
        relation = o.inverse() if k % 3 == 0 else o
        graph.add(relation)
        stored.append(relation)
    out["orientation"] = (graph, stored, (f"a{N}", f"B{N}", "a0", "B0"))
    graph, stored = RelationGraph(), []
    for k in range(1, N + 1):
        p = PositionCoord(f"e{k}", f"B{k}", f"e{k - 1}", f"B{k - 1}", "w", rng.normal(size=3))
        relation = p.inverse() if k % 3 == 0 else p
        graph.add(relation)
        stored.append(relation)
    out["position"] = (graph, stored, (f"e{N}", f"B{N}", "e0", "B0", "w"))
    graph, stored = RelationGraph(), []
    for k in range(1, N + 1):
        t = TwistCoord("e", f"B{k}", f"B{k - 1}", "w", rng.normal(size=6))
        relation = t.inverse() if k % 3 == 0 else t
        graph.add(relation)
        stored.append(relation)
    out["twist"] = (graph, stored, ("e", f"B{N}", "B0", "w"))
    return out


def _hand(stored: list) -> object:
    """stored[-1] w.r.t. the first reference, each relation in its chain's direction."""
    oriented = [r.inverse() if k % 3 == 0 else r for k, r in enumerate(stored, start=1)]
    result = oriented[-1]
    for relation in reversed(oriented[:-1]):
        result = result.compose(relation)
    return result


@pytest.mark.parametrize("kind", ["pose", "orientation", "position", "twist"])
def test_a_folded_chain_equals_the_chain_step_by_step(kind: str) -> None:
    graph, stored, names = _chains(np.random.default_rng(7))[kind]
    plan = graph.plan(kind, *names)
    assert [step.how for step in plan.steps] == ["fold"]
    assert len(plan.steps[0].fold) == N
    unfolded = _plan.unfold(plan)
    assert sum(step.how == "load" for step in unfolded.steps) == N
    assert plan.cost == unfolded.cost == N - 1 + N // 3  # the composes and the inverses
    assert plan.entries == unfolded.entries
    folded = getattr(graph, kind)(*names)
    by_steps = _store._compile(unfolded)(graph._objects)
    hand = _hand(stored)
    for other in (by_steps, hand):
        assert type(folded) is type(other)
        assert folded.names == other.names
        np.testing.assert_allclose(np.asarray(folded), np.asarray(other), rtol=0, atol=1e-12)


@pytest.mark.parametrize("kind", ["pose", "orientation", "position", "twist"])
def test_the_pure_python_fold_equals_the_compiled_one(kind: str, monkeypatch) -> None:
    graph, _, names = _chains(np.random.default_rng(8))[kind]
    compiled = getattr(graph, kind)(*names)
    monkeypatch.setattr(_store, "_accel_fold", lambda key: None)
    graph._changed()  # compile again, without the accelerator's fold
    pure = getattr(graph, kind)(*names)
    assert pure.names == compiled.names
    np.testing.assert_allclose(np.asarray(pure), np.asarray(compiled), rtol=0, atol=1e-12)


def test_a_fold_of_batches_broadcasts_and_a_mismatch_is_a_shape_error() -> None:
    rng = np.random.default_rng(9)
    graph = RelationGraph()
    for k in range(1, N + 1):
        batch = 5 if k == 3 else None
        numbers = np.stack([transform(rng) for _ in range(5)]) if batch else transform(rng)
        graph.add(_pose(k, k - 1, numbers))
    leaf = (f"k{N}", f"k{N}", f"B{N}", "k0", "k0", "B0")
    got = graph.pose(*leaf)
    expected = _store._compile(_plan.unfold(graph.plan("pose", *leaf)))(graph._objects)
    assert np.asarray(got).shape == (5, 4, 4)
    np.testing.assert_allclose(np.asarray(got), np.asarray(expected), rtol=0, atol=1e-12)
    numbers = np.stack([transform(rng) for _ in range(4)])
    graph.remove(graph._entries[10].relation)
    graph.add(_pose(11, 10, numbers))
    with pytest.raises(GraphShapeError):
        graph.pose(*leaf)


def test_explain_of_a_folded_chain_shows_every_relation_and_runs() -> None:
    graph, _, names = _chains(np.random.default_rng(10))["pose"]
    code = graph.explain("pose", *names)
    assert code.count("# stored") == N
    assert code.count(".compose(") == N - 1
    assert code.count(".inverse()") == N // 3
    namespace: dict[str, object] = {}
    exec(compile(code, "<explain>", "exec"), namespace)
    result = namespace["result"]
    expected = graph.pose(*names)
    assert result.names == expected.names  # type: ignore[attr-defined]
    np.testing.assert_allclose(np.asarray(result), np.asarray(expected), rtol=0, atol=1e-12)


def test_short_chains_are_not_folded() -> None:
    graph, _, _ = _chains(np.random.default_rng(11))["pose"]
    short = f"k{_plan.FOLD - 2}", f"k{_plan.FOLD - 2}", f"B{_plan.FOLD - 2}", "k0", "k0", "B0"
    assert all(step.how != "fold" for step in graph.plan("pose", *short).steps)


def test_a_broken_constraint_in_a_fold_is_a_planner_bug() -> None:
    folder = _plan._folder(("PoseCoord", "compose"))
    assert folder is not None
    good = [("a", "a", "A", "b", "b", "B", "b"), ("b", "b", "B", "c", "c", "C", "c")]
    assert folder(good) == ("a", "a", "A", "c", "c", "C", "c")
    bad = [good[0], ("b", "b", "X", "c", "c", "C", "c")]  # body X, not B
    assert folder(bad) is None
    assert _plan._folder(("PoseCoord", "change_point")) is None  # not a compose of one kind


def test_a_cycle_of_poses_falls_back_to_the_search_and_answers_alike() -> None:
    rng = np.random.default_rng(12)
    graph = RelationGraph()
    stored = [_pose(k, k - 1, transform(rng)) for k in range(1, N + 1)]
    for relation in stored:
        graph.add(relation)
    leaf = (f"k{N}", f"k{N}", f"B{N}", "k0", "k0", "B0")
    before = graph.pose(*leaf)
    assert graph._index.pose_forest
    closing = _pose(N, 0, np.asarray(before))  # consistent: closes a cycle, warned
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        graph.add(closing)
    assert [w.category.__name__ for w in caught] == ["GraphWarning"]
    assert not graph._index.pose_forest
    middle = ("k20", "k20", "B20", "k0", "k0", "B0")
    plan = graph.plan("pose", *middle)
    assert [step.how for step in plan.steps] == ["fold"]  # the cheaper way round, found
    np.testing.assert_allclose(
        np.asarray(graph.pose(*middle)),
        np.asarray(_store._compile(_plan.unfold(plan))(graph._objects)),
        atol=1e-12,
    )


def test_joining_two_trees_of_poses_is_not_a_cycle() -> None:
    rng = np.random.default_rng(13)
    graph = RelationGraph(strict=True)  # a cycle would raise
    for k in range(1, 5):
        graph.add(_pose(k, k - 1, transform(rng)))
        graph.add(_pose(100 + k, 100 + k - 1, transform(rng)))
    graph.add(_pose(100, 4, transform(rng)))  # joins the two chains
    assert graph._index.pose_forest
    assert graph.derivable("pose", "k104", "k104", "B104", "k0", "k0", "B0")


@pytest.mark.parametrize("seed", range(5))
def test_the_walk_of_the_forest_is_the_search_s_path(seed: int) -> None:
    """Trees of poses joined in a random order, each pose either way round: the walk up
    the rooted forest gives the search's chain between any two frames."""
    rng = np.random.default_rng(seed)
    size = 30
    parents = [int(rng.integers(0, k)) for k in range(1, size)]
    graph = RelationGraph(strict=True)
    for k in rng.permutation(size - 1):
        child, parent = int(k) + 1, parents[int(k)]
        relation = _pose(child, parent, transform(rng))
        graph.add(relation.inverse() if rng.random() < 0.5 else relation)
    index = graph._index
    assert index.pose_forest
    nodes = [_plan._frame_node(f"k{k}", f"k{k}") for k in range(size)]
    for a in nodes:
        for b in nodes:
            if a == b:
                continue
            walked = index.tree_path(a, b)
            searched = _plan.cheapest_path(a, b, lambda node: index.poses.get(node, []))
            assert [f.fold for f in walked] == [f.fold for f in searched]


@pytest.mark.parametrize("long_plan", [48, 0])  # compiled, then interpreted
def test_a_fold_inside_a_plan_feeds_its_later_steps(long_plan: int, monkeypatch) -> None:
    """A position stored in [a_N] asked in [a0]: its change of coordinate frame takes the
    orientation of [a_N] w.r.t. [a0], a fold of N orientations."""
    monkeypatch.setattr(_store, "LONG_PLAN", long_plan)
    rng = np.random.default_rng(14)
    graph = RelationGraph()
    for k in range(1, N + 1):
        graph.add(
            OrientationCoord(f"a{k}", "C", f"a{k - 1}", "C", f"a{k - 1}", rotation(rng))
        )
    graph.add(PositionCoord("e", "C", "f", "C", f"a{N}", rng.normal(size=3)))
    names = ("e", "C", "f", "C", "a0")
    plan = graph.plan("position", *names)
    assert [step.how for step in plan.steps] == ["load", "fold", "op"]
    got = graph.position(*names)
    by_steps = _store._compile(_plan.unfold(plan))(graph._objects)
    assert got.names == by_steps.names
    np.testing.assert_allclose(np.asarray(got), np.asarray(by_steps), rtol=0, atol=1e-12)
    assert graph.explain("position", *names).count("# stored") == N + 1
