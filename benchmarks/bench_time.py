"""TemporalRelationGraph against pytransform3d's TemporalTransformManager, same law (ScLERP).

    python benchmarks/bench_time.py [--quick]

prints one markdown table, every figure measured in this run:

- 100,000 query stamps over a 10,000-sample pose series plus a static relation (the
  pose of C w.r.t. W through B): geotypes ``tg.pose(..., at=stamps)`` (one vectorised
  pass, law "screw") against ``TemporalTransformManager.get_transform_at_time`` on the
  same numbers (target: at least 5x faster); the two answers are cross-checked;
- a single-stamp query on a chain of 3 relations (two series and a static one, and one
  series and two static ones): the steady state of a ROS node, a new stamp at each call
  (cycling through 100,000 distinct stamps between samples, each segment of the series
  read at many fractions; nothing is a repeat of the previous query): target under
  20 µs, pytransform3d for scale (the same stamps);
- a 4x4 matmul, to say how loaded the machine was during the run.

pytransform3d is in the optional ``bench`` extra; without it its rows say so.
Times are CPU time of this process (``time.process_time``), the best of 7 timed loops,
the two libraries timed in alternation so that a busy machine slows both alike; the
load average is printed before and after.
"""

from __future__ import annotations

import argparse
import importlib.util
import itertools
import os
import time
import timeit
from collections.abc import Callable
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from geotypes import PoseCoord, TemporalRelationGraph

HAS_PT3D = importlib.util.find_spec("pytransform3d") is not None


def paired(
    first: Callable[[], object], second: Callable[[], object] | None, budget: float
) -> tuple[float, float | None]:
    """CPU seconds per call of two functions, timed in alternation (best of 7 loops each)."""
    functions = [first] if second is None else [first, second]
    timers = [timeit.Timer(f, timer=time.process_time) for f in functions]
    loops = []
    for timer in timers:
        number, elapsed = timer.autorange()
        loops.append(max(1, int(number * (budget / 7) / max(elapsed, 1e-9))))
    times: list[list[float]] = [[] for _ in timers]
    for _ in range(7):
        for index, timer in enumerate(timers):
            times[index].append(timer.timeit(loops[index]) / loops[index])
    return min(times[0]), (min(times[1]) if second is not None else None)


def random_poses(rng: np.random.Generator, n: int) -> Any:
    out = np.tile(np.eye(4), (n, 1, 1))
    out[:, :3, :3] = Rotation.from_rotvec(rng.normal(scale=0.3, size=(n, 3))).as_matrix()
    out[:, :3, 3] = rng.normal(size=(n, 3))
    return out


def pqs(poses: Any) -> Any:
    """pytransform3d's (x, y, z, qw, qx, qy, qz) rows."""
    q = Rotation.from_matrix(poses[:, :3, :3]).as_quat()  # x, y, z, w
    return np.hstack([poses[:, :3, 3], q[:, 3:], q[:, :3]])


def series_stamps(n: int) -> Any:
    return np.arange(n, dtype=np.int64) * 10**7  # 100 Hz, in ns


def bench_many(samples: int, queries: int, budget: float) -> list[str]:
    rng = np.random.default_rng(1)
    poses = random_poses(rng, samples)
    # a smooth series (neighbours close): ScLERP and its dual-quaternion form agree
    walk = np.cumsum(rng.normal(scale=0.01, size=(samples, 3)), axis=0)
    poses[:, :3, :3] = Rotation.from_rotvec(walk).as_matrix()
    stamps = series_stamps(samples)
    static = random_poses(rng, 1)[0]
    tg = TemporalRelationGraph()
    tg.add_series(PoseCoord("b", "b", "B", "w", "w", "W", "w", poses), stamps, "screw")
    tg.add(PoseCoord("c", "c", "C", "b", "b", "B", "b", static))
    at = np.sort(rng.integers(stamps[0], stamps[-1], size=queries))

    def ours() -> object:
        return tg.pose("c", "c", "C", "w", "w", "W", at=at)

    theirs = None
    rows = []
    if HAS_PT3D:
        from pytransform3d.transform_manager import (
            NumpyTimeseriesTransform,
            StaticTransform,
            TemporalTransformManager,
        )

        tm = TemporalTransformManager()
        tm.add_transform("B", "W", NumpyTimeseriesTransform(stamps * 1e-9, pqs(poses)))
        tm.add_transform("C", "B", StaticTransform(static))
        seconds = at * 1e-9

        def theirs_call() -> object:
            return tm.get_transform_at_time("C", "W", seconds)

        theirs = theirs_call
        mine = np.asarray(ours().relation)  # type: ignore[attr-defined]
        other = np.asarray(theirs_call())
        error = float(np.abs(mine - other).max())
        rows.append(
            f"| cross-check: largest difference of the {queries:,} poses | {error:.1e} | | |"
        )
    t_ours, t_theirs = paired(ours, theirs, budget)
    label = f"{queries:,} stamps over {samples:,} samples + 1 static (ScLERP)"
    if t_theirs is None:
        rows.insert(0, f"| {label} | {t_ours * 1e3:.2f} ms | pytransform3d not installed | |")
    else:
        rows.insert(
            0,
            f"| {label} | {t_ours * 1e3:.2f} ms | {t_theirs * 1e3:.2f} ms | "
            f"{t_theirs / t_ours:.1f}x faster (target >= 5x) |",
        )
    return rows


def bench_single(budget: float, series: int) -> list[str]:
    rng = np.random.default_rng(2)
    n = 1000
    stamps = series_stamps(n)
    a, b = random_poses(rng, n), random_poses(rng, n)
    static = random_poses(rng, 1)[0]
    tg = TemporalRelationGraph()
    tg.add_series(PoseCoord("b", "b", "B", "w", "w", "W", "w", a), stamps)
    if series == 2:
        tg.add_series(PoseCoord("c", "c", "C", "b", "b", "B", "b", b), stamps)
    else:
        tg.add(PoseCoord("c", "c", "C", "b", "b", "B", "b", b[0]))
    tg.add(PoseCoord("d", "d", "D", "c", "c", "C", "c", static))
    # distinct stamps, none a sample's own, cycled: a new stamp at every call
    at = np.unique(rng.integers(stamps[0], stamps[-1], size=100_000))
    at = at[np.isin(at, stamps, invert=True)]
    ours_at = itertools.cycle(at.tolist())

    def ours() -> object:
        return tg.pose("d", "d", "D", "w", "w", "W", at=next(ours_at))

    ours()
    theirs = None
    if HAS_PT3D:
        from pytransform3d.transform_manager import (
            NumpyTimeseriesTransform,
            StaticTransform,
            TemporalTransformManager,
        )

        tm = TemporalTransformManager()
        tm.add_transform("B", "W", NumpyTimeseriesTransform(stamps * 1e-9, pqs(a)))
        if series == 2:
            tm.add_transform("C", "B", NumpyTimeseriesTransform(stamps * 1e-9, pqs(b)))
        else:
            tm.add_transform("C", "B", StaticTransform(b[0]))
        tm.add_transform("D", "C", StaticTransform(static))
        theirs_at = itertools.cycle((at * 1e-9).tolist())

        def theirs_call() -> object:
            return tm.get_transform_at_time("D", "W", next(theirs_at))

        theirs = theirs_call
    t_ours, t_theirs = paired(ours, theirs, budget)
    other = "pytransform3d not installed" if t_theirs is None else f"{t_theirs * 1e6:.1f} µs"
    ratio = "" if t_theirs is None else f"{t_theirs / t_ours:.1f}x faster; "
    what = "2 series (mixed) + 1 static" if series == 2 else "1 series (mixed) + 2 static"
    return [
        f"| one stamp, chain of 3 relations ({what}) | "
        f"{t_ours * 1e6:.1f} µs | {other} | {ratio}target < 20 µs |"
    ]


def calibration(budget: float) -> str:
    """How loaded the machine is: one 4x4 matmul (about 1 µs on a quiet machine)."""
    a = np.eye(4)
    t, _ = paired(lambda: a @ a, None, budget / 5)
    return f"| machine: one 4x4 numpy matmul (about 1 µs when quiet) | {t * 1e6:.2f} µs | | |"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller budget (a smoke run)")
    args = parser.parse_args(argv)
    budget = 0.5 if args.quick else 3.0
    before = os.getloadavg()
    print("| measurement | geotypes | pytransform3d | ratio |")
    print("|---|---|---|---|")
    for row in bench_many(10_000, 100_000, budget):
        print(row)
    for series in (2, 1):
        for row in bench_single(budget, series):
            print(row)
    print(calibration(budget))
    after = os.getloadavg()
    shown = ", ".join(f"{x:.2f}" for x in before), ", ".join(f"{x:.2f}" for x in after)
    print(f"\nload average (1, 5, 15 min): {shown[0]} before, {shown[1]} after; CPU time")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
