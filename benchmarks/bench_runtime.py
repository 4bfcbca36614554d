"""Run-time cost of geotypes against hand-written numpy (and other libraries if installed).

    python benchmarks/bench_runtime.py [--quick]

prints one markdown table: the time per call of compose, inverse, transform,
change_point and change_coordinate_frame, for a single relation and batches of
N = 1e3, 1e5, 1e6, measured in one run on the same arrays, for geotypes, numpy
written by hand, and pytransform3d / spatialmath-python where they are
installed (the optional ``bench`` extra; never a runtime dependency). Then the
two targets: a single pose compose within 1.5x of ``a @ b`` on the same 4x4
arrays, a batched compose of 1e6 poses within 1.5x of ``np.matmul`` with at
most one extra copy of the data (peak allocation measured with tracemalloc).

Each time is the best of several repeats of a timed loop (``timeit``).
"""

from __future__ import annotations

import argparse
import importlib.util
import timeit
import tracemalloc
from collections.abc import Callable
from typing import Any

import numpy as np

from geotypes import OrientationCoord, PoseCoord, PositionCoord, TwistCoord

SIZES = (1, 1_000, 100_000, 1_000_000)
OPERATIONS = ("compose", "inverse", "transform", "change_point", "change_coordinate_frame")


def best(function: Callable[[], object], budget: float) -> float:
    """Seconds per call: the best of 5 timed loops of about ``budget / 5`` seconds each."""
    timer = timeit.Timer(function)
    number, elapsed = timer.autorange()
    per_loop = max(1, int(number * (budget / 5) / max(elapsed, 1e-9)))
    return min(timer.repeat(repeat=5, number=per_loop)) / per_loop


def data(n: int, rng: np.random.Generator) -> dict[str, Any]:
    """Random poses, positions, twists and rotations: (n, ...) arrays, or single ones for n = 1."""
    lead = () if n == 1 else (n,)

    def poses() -> np.ndarray:
        from geotypes._conventions import matrix_from_rotation_vector

        t = np.zeros((*lead, 4, 4))
        t[..., :3, :3] = matrix_from_rotation_vector(rng.normal(size=(*lead, 3)))
        t[..., :3, 3] = rng.normal(size=(*lead, 3))
        t[..., 3, 3] = 1.0
        return t

    a, b = poses(), poses()
    return {
        "a": a,
        "b": b,
        "p": rng.normal(size=(*lead, 3)),
        "twist": rng.normal(size=(*lead, 6)),
        "r": b[..., :3, :3].copy(),
    }


def geotypes_cases(d: dict[str, Any]) -> dict[str, Callable[[], object]]:
    a = PoseCoord("e", "a", "C", "f", "b", "D", "b", d["a"])
    b = PoseCoord("f", "b", "D", "g", "c", "E", "c", d["b"])
    x = PositionCoord("x", "X", "e", "C", "a", d["p"])
    twist = TwistCoord("e", "C", "D", "b", d["twist"])
    moved = PositionCoord("e2", "C", "e", "C", "b", d["p"])
    rotation = OrientationCoord("b", "D", "s", "D", "s", d["r"])
    return {
        "compose": lambda: a.compose(b),
        "inverse": lambda: a.inverse(),
        "transform": lambda: a.transform(x),
        "change_point": lambda: twist.change_point(moved),
        "change_coordinate_frame": lambda: twist.change_coordinate_frame(rotation),
    }


def numpy_cases(d: dict[str, Any]) -> dict[str, Callable[[], object]]:
    """What a careful user writes by hand, for the same shapes."""
    a, b, p, twist, r = d["a"], d["b"], d["p"], d["twist"], d["r"]
    single = a.ndim == 2

    def inverse() -> np.ndarray:
        out = np.empty_like(a)
        rt = np.swapaxes(a[..., :3, :3], -1, -2)
        out[..., :3, :3] = rt
        out[..., :3, 3] = -np.einsum("...ij,...j->...i", rt, a[..., :3, 3])
        out[..., 3, :] = (0.0, 0.0, 0.0, 1.0)
        return out

    def transform() -> np.ndarray:
        if single:
            return a[:3, :3] @ p + a[:3, 3]
        return np.einsum("...ij,...j->...i", a[..., :3, :3], p) + a[..., :3, 3]

    def change_point() -> np.ndarray:
        out = twist.copy()
        out[..., :3] += np.cross(twist[..., 3:], p)
        return out

    def change_coordinate_frame() -> np.ndarray:
        if single:
            return np.concatenate((r @ twist[:3], r @ twist[3:]))
        pairs = twist.reshape(*twist.shape[:-1], 2, 3)
        return np.matmul(pairs, np.swapaxes(r, -1, -2)).reshape(twist.shape)

    return {
        "compose": lambda: b @ a,
        "inverse": inverse,
        "transform": transform,
        "change_point": change_point,
        "change_coordinate_frame": change_coordinate_frame,
    }


def pytransform3d_cases(d: dict[str, Any]) -> dict[str, Callable[[], object]]:
    from pytransform3d import trajectories as ptr
    from pytransform3d import transformations as pt

    a, b, p = d["a"], d["b"], d["p"]
    if a.ndim == 2:
        point = pt.vector_to_point(p)
        return {
            "compose": lambda: pt.concat(a, b),
            "inverse": lambda: pt.invert_transform(a),
            "transform": lambda: pt.transform(a, point),
        }
    return {
        "compose": lambda: ptr.concat_many_to_many(a, b),
        "inverse": lambda: ptr.invert_transforms(a),
    }


def spatialmath_cases(d: dict[str, Any]) -> dict[str, Callable[[], object]]:
    from spatialmath import SE3

    a, b, p = d["a"], d["b"], d["p"]
    if a.ndim == 2:
        sa, sb = SE3(a, check=False), SE3(b, check=False)
        return {
            "compose": lambda: sb * sa,
            "inverse": lambda: sa.inv(),
            "transform": lambda: sa * p,
        }
    if len(a) > 1_000:
        return {}  # a list of 4x4 objects: minutes at 1e5
    sa, sb = SE3(list(a), check=False), SE3(list(b), check=False)
    return {"compose": lambda: sb * sa, "inverse": lambda: sa.inv()}


LIBRARIES: dict[str, tuple[str, Callable[[dict[str, Any]], dict[str, Callable[[], object]]]]] = {
    "pytransform3d": ("pytransform3d", pytransform3d_cases),
    "spatialmath": ("spatialmath", spatialmath_cases),
}


def fmt(seconds: float | None) -> str:
    if seconds is None:
        return "—"
    if seconds < 1e-3:
        return f"{seconds * 1e6:.2f} µs"
    return f"{seconds * 1e3:.2f} ms"


def peak_copies(n: int, rng: np.random.Generator) -> float:
    """Peak allocation of one batched compose, in copies of one operand's data."""
    d = data(n, rng)
    a = PoseCoord("e", "a", "C", "f", "b", "D", "b", d["a"])
    b = PoseCoord("f", "b", "D", "g", "c", "E", "c", d["b"])
    tracemalloc.start()
    tracemalloc.reset_peak()
    result = a.compose(b)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    del result
    return peak / d["a"].nbytes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="shorter timing loops")
    args = parser.parse_args()
    budget = 0.1 if args.quick else 0.5
    rng = np.random.default_rng(0)
    libraries = [
        name for name, (module, _) in LIBRARIES.items() if importlib.util.find_spec(module)
    ]
    columns = ["geotypes", "numpy", "ratio", *libraries]
    print(f"| operation | N | {' | '.join(columns)} |")
    print("|---|---:|" + "---:|" * len(columns))
    times: dict[tuple[str, int, str], float] = {}
    for n in SIZES:
        d = data(n, rng)
        cases = {"geotypes": geotypes_cases(d), "numpy": numpy_cases(d)}
        for name in libraries:
            cases[name] = LIBRARIES[name][1](d)
        for op in OPERATIONS:
            row: dict[str, float | None] = {}
            for column, ops in cases.items():
                row[column] = best(ops[op], budget) if op in ops else None
                if row[column] is not None:
                    times[(op, n, column)] = row[column]  # type: ignore[assignment]
            ratio = f"{row['geotypes'] / row['numpy']:.2f}x"  # type: ignore[operator]
            cells = [fmt(row["geotypes"]), fmt(row["numpy"]), ratio]
            cells += [fmt(row.get(name)) for name in libraries]
            print(f"| {op} | {n:.0e} | {' | '.join(cells)} |".replace("1e+00", "1 (single)"))
    single = times[("compose", 1, "geotypes")] / times[("compose", 1, "numpy")]
    batched = times[("compose", 1_000_000, "geotypes")] / times[("compose", 1_000_000, "numpy")]
    copies = peak_copies(1_000_000, rng)
    print()
    print(f"target 1: single pose compose / (a @ b)       = {single:.2f}x (target <= 1.5x)")
    print(f"target 2: compose of 1e6 poses / np.matmul    = {batched:.2f}x (target <= 1.5x)")
    print(f"          peak allocation of that compose     = {copies:.2f} copies of the data")
    a = data(1, rng)["a"]
    dot = best(lambda: a.dot(a), budget)
    print(
        f"for reference: a.dot(b) on 4x4 = {fmt(dot)}, a @ b = {fmt(best(lambda: a @ a, budget))}"
    )


if __name__ == "__main__":
    main()
