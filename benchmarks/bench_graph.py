"""RelationGraph against pytransform3d's TransformManager and the hand-written chain.

    python benchmarks/bench_graph.py [--quick]

prints the load average, then one markdown table, every figure measured in this run in
CPU time of the process (``time.process_time``; the garbage collector paused while
timing), each row's baseline timed in the same run, alternating with it:

- issue 17's two targets first: building a chain of 1,000 poses (constructing each
  PoseCoord and adding it) against pytransform3d's ``TransformManager.add_transform``
  on the same matrices (target: at least 200x faster), and the first query on a
  1,000-relation chain, end to end (planning, compiling, running: ``graph.pose`` on a
  fresh graph, leaf w.r.t. root; target: under 2 ms), against the same 999
  ``compose`` calls written by hand and against pytransform3d's first ``get_transform``;
- building a tree of 1,000 (random parents) against pytransform3d (at least 50x);
- a repeated pose query across 10 relations (plan reused) against the hand chain of
  ``compose`` calls (target: at most 2x), and with batches of 10^5 poses per relation
  (target: at most 1.3x);
- the first query's planning alone (``graph.plan``) on the chain and on the tree
  (target: under 5 ms).

pytransform3d is in the optional ``bench`` extra; without it its rows say so. Repeated
queries are the best of several timed loops (``timeit`` with the process clock); a build
and a first query are timed whole, the best of a few.
"""

from __future__ import annotations

import argparse
import gc
import importlib.util
import os
import time
import timeit
from collections.abc import Callable

import numpy as np

from geotypes import PoseCoord, RelationGraph

HAS_PT3D = importlib.util.find_spec("pytransform3d") is not None


def best(function: Callable[[], object], budget: float) -> float:
    """Seconds per call: the best of 5 timed loops of about ``budget / 5`` seconds each."""
    timer = timeit.Timer(function, timer=time.process_time)
    number, elapsed = timer.autorange()
    per_loop = max(1, int(number * (budget / 5) / max(elapsed, 1e-9)))
    return min(timer.repeat(repeat=5, number=per_loop)) / per_loop


def paired(
    first: Callable[[], object], second: Callable[[], object], budget: float
) -> tuple[float, float]:
    """Seconds per call of two functions, timed in alternation (best of 7 loops each), so
    that a busy machine slows both alike."""
    timers = [
        timeit.Timer(first, timer=time.process_time),
        timeit.Timer(second, timer=time.process_time),
    ]
    loops = []
    for timer in timers:
        number, elapsed = timer.autorange()
        loops.append(max(1, int(number * (budget / 7) / max(elapsed, 1e-9))))
    times: list[list[float]] = [[], []]
    for _ in range(7):
        for index, timer in enumerate(timers):
            times[index].append(timer.timeit(loops[index]) / loops[index])
    return min(times[0]), min(times[1])


def once(function: Callable[[], object], repeat: int) -> float:
    """Seconds of one call: the best of ``repeat`` calls (for builds and first queries),
    with the garbage collector paused while timing, as ``timeit`` does."""
    times = []
    for _ in range(repeat):
        gc.collect()
        gc.disable()
        try:
            start = time.process_time()
            function()
            times.append(time.process_time() - start)
        finally:
            gc.enable()
    return min(times)


def first(graphs: list[RelationGraph], call: Callable[[RelationGraph], object]) -> float:
    """Seconds of ``call`` on fresh graphs (their first query): the best, GC paused."""
    remaining = iter(graphs)
    return once(lambda: call(next(remaining)), len(graphs))


def transforms(n: int, rng: np.random.Generator, batch: int = 0) -> list[np.ndarray]:
    from geotypes._conventions import matrix_from_rotation_vector

    lead = (batch,) if batch else ()
    out = []
    for _ in range(n):
        t = np.zeros((*lead, 4, 4))
        t[..., :3, :3] = matrix_from_rotation_vector(rng.normal(size=(*lead, 3)))
        t[..., :3, 3] = rng.normal(size=(*lead, 3))
        t[..., 3, 3] = 1.0
        out.append(t)
    return out


def edges_chain(n: int) -> list[tuple[int, int]]:
    return [(k, k - 1) for k in range(1, n + 1)]


def edges_tree(n: int, rng: np.random.Generator) -> list[tuple[int, int]]:
    return [(k, int(rng.integers(0, k))) for k in range(1, n + 1)]


def depth(edges: list[tuple[int, int]], frame: int) -> int:
    parent = dict(edges)
    steps = 0
    while frame in parent:
        frame, steps = parent[frame], steps + 1
    return steps


def pose(child: int, parent: int, matrix: np.ndarray) -> PoseCoord:
    c, p = f"k{child}", f"k{parent}"
    return PoseCoord(c, c, f"B{child}", p, p, f"B{parent}", p, matrix)


def build_geotypes(edges: list[tuple[int, int]], matrices: list[np.ndarray]) -> RelationGraph:
    graph = RelationGraph()
    for (child, parent), matrix in zip(edges, matrices, strict=True):
        graph.add(pose(child, parent, matrix))
    return graph


def build_pt3d(edges: list[tuple[int, int]], matrices: list[np.ndarray]) -> object:
    from pytransform3d.transform_manager import TransformManager

    manager = TransformManager()
    for (child, parent), matrix in zip(edges, matrices, strict=True):
        manager.add_transform(f"k{child}", f"k{parent}", matrix)
    return manager


def row(name: str, ours: float, baseline: float | None, base_name: str, target: str) -> str:
    if baseline is None:
        return f"| {name} | {ours * 1e3:.3f} ms | {base_name}: not installed | — | {target} |"
    ratio = baseline / ours if "faster" in target else ours / baseline
    shown = f"{ratio:.1f}x faster" if "faster" in target else f"{ratio:.2f}x"
    return (
        f"| {name} | {ours * 1e3:.3f} ms | {base_name}: {baseline * 1e3:.3f} ms | {shown} "
        f"| {target} |"
    )


def hand_chain(stored: list[PoseCoord]) -> object:
    """The leaf w.r.t. the root by hand: ``s[-1].compose(s[-2])....compose(s[0])``."""
    result = stored[-1]
    for relation in reversed(stored[:-1]):
        result = result.compose(relation)
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller budgets, for a smoke run")
    args = parser.parse_args()
    budget = 0.2 if args.quick else 1.0
    repeat = 2 if args.quick else 5
    rounds = 1 if args.quick else 2
    load = os.getloadavg()
    print(f"load average before: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} (1, 5, 15 min)")
    rng = np.random.default_rng(0)
    n = 1_000
    matrices = transforms(n, rng)
    chain, tree = edges_chain(n), edges_tree(n, rng)
    leaf = ("k1000", "k1000", "B1000", "k0", "k0", "B0")
    rows = ["| measure | geotypes | baseline | ratio | target |", "|---|---|---|---|---|"]

    # Issue 17's targets. The builds alternate (geotypes, pytransform3d, ...) over rounds.
    ours_builds: list[float] = []
    theirs_builds: list[float] = []
    managers: list[object] = []  # the managers built, for their first get_transform
    for _ in range(rounds):
        ours_builds.append(once(lambda: build_geotypes(chain, matrices), repeat))
        if HAS_PT3D:
            theirs_builds.append(
                once(lambda: managers.append(build_pt3d(chain, matrices)), 1)  # type: ignore[func-returns-value]
            )
    theirs_build = min(theirs_builds) if theirs_builds else None
    ours_build = min(ours_builds)
    met = theirs_build is not None and theirs_build / ours_build >= 200
    target = ">= 200x faster" + ("" if theirs_build is None else " (met)" if met else " (not met)")
    rows.append(
        row("build a chain of 1,000 poses", ours_build, theirs_build, "pytransform3d", target)
    )
    # The first query end to end on fresh graphs, alternating with the hand chain.
    stored = [pose(k, k - 1, m) for k, m in enumerate(matrices, start=1)]
    np.testing.assert_allclose(
        np.asarray(build_geotypes(chain, matrices).pose(*leaf)),
        np.asarray(hand_chain(stored)),
        atol=1e-9,
    )
    whole_times: list[float] = []
    hand_times: list[float] = []
    for _ in range(rounds):
        whole_times.append(
            first(
                [build_geotypes(chain, matrices) for _ in range(repeat)],
                lambda graph: graph.pose(*leaf),
            )
        )
        hand_times.append(once(lambda: hand_chain(stored), repeat))
    whole = min(whole_times)
    status = "met" if whole < 2e-3 else "not met"
    rows.append(
        f"| first query on a 1,000-relation chain, end to end (fresh graph) | "
        f"{whole * 1e3:.3f} ms | hand chain of 999 compose: {min(hand_times) * 1e3:.3f} ms | "
        f"{whole / min(hand_times):.2f}x | < 2 ms ({status}) |"
    )
    if HAS_PT3D:
        lookup = first(managers, lambda manager: manager.get_transform("k1000", "k0"))  # type: ignore[arg-type, attr-defined]
        rows.append(
            f"| ... the same, pytransform3d's first get_transform | {whole * 1e3:.3f} ms | "
            f"pytransform3d: {lookup * 1e3:.3f} ms | {lookup / whole:.1f}x faster | — |"
        )

    ours = once(lambda: build_geotypes(tree, matrices), repeat)
    theirs = once(lambda: build_pt3d(tree, matrices), 1) if HAS_PT3D else None
    rows.append(row("build a tree of 1,000", ours, theirs, "pytransform3d", ">= 50x faster"))

    # A repeated query across 10 relations, against the hand chain of compose calls.
    for batch, target in ((0, "<= 2x"), (100_000, "<= 1.3x")):
        ten = [pose(k, k - 1, m) for k, m in enumerate(transforms(10, rng, batch), start=1)]
        graph = RelationGraph()
        for relation in ten:
            graph.add(relation)

        def query(graph: RelationGraph = graph) -> object:
            return graph.pose("k10", "k10", "B10", "k0", "k0", "B0")

        def hand(s: list[PoseCoord] = ten) -> object:
            return (
                s[9]
                .compose(s[8])
                .compose(s[7])
                .compose(s[6])
                .compose(s[5])
                .compose(s[4])
                .compose(s[3])
                .compose(s[2])
                .compose(s[1])
                .compose(s[0])
            )

        np.testing.assert_allclose(np.asarray(query()), np.asarray(hand()))
        label = "repeated pose query, 10 relations" + (f", batches of {batch:,}" if batch else "")
        ours, theirs = paired(query, hand, budget)
        rows.append(row(label, ours, theirs, "hand chain", target))

    # Planning alone: the chain (one fold step) and the tree's deepest frame.
    planning = first(
        [build_geotypes(chain, matrices) for _ in range(repeat)],
        lambda graph: graph.plan("pose", *leaf),
    )
    deepest = max(range(1, n + 1), key=lambda k: depth(tree, k))
    deep = (f"k{deepest}", f"k{deepest}", f"B{deepest}", "k0", "k0", "B0")
    tree_graphs = [build_geotypes(tree, matrices) for _ in range(repeat)]
    tree_planning = first(tree_graphs, lambda graph: graph.plan("pose", *deep))
    plan = build_geotypes(tree, matrices).plan("pose", *deep)
    rows.append(
        f"| first query on a 1,000-relation chain: planning alone (one fold of 1,000) "
        f"| {planning * 1e3:.3f} ms | — | — | < 5 ms |"
    )
    rows.append(
        f"| first query on a 1,000-relation tree: planning (deepest frame, {plan.cost} steps) "
        f"| {tree_planning * 1e3:.3f} ms | — | — | < 5 ms |"
    )
    print("\n".join(rows))
    load = os.getloadavg()
    print(f"load average after: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} (1, 5, 15 min)")


if __name__ == "__main__":
    main()
