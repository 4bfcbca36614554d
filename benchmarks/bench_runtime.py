"""Run-time cost of geotypes against hand-written numpy (and other libraries if installed).

    python benchmarks/bench_runtime.py [--quick]

prints markdown tables, every time measured in one run on the same arrays:

1. the operations of the table on single relations, each against the fastest
   numpy written by hand for it and, where a typical user writes something
   slower (``np.cross``, ``np.linalg.inv``, ``@``), against that too;
2. compose, inverse, transform, change_point and change_coordinate_frame on
   batches of N = 1e3, 1e5, 1e6, against numpy and pytransform3d /
   spatialmath-python where they are installed (the optional ``bench`` extra);
3. building a batch of 1e6 poses from an array (validation included) against
   composing them;

then the targets of issue 12, each met or not. The header says which path ran:
the compiled accelerator (``geotypes.accelerated``) or the pure-Python runtime
(``GEOTYPES_PURE_PYTHON=1``, or the accelerator not built). Times are CPU time of this process
(``time.process_time``), so that other jobs on a shared machine count less; each
pair of times is measured interleaved (the loops alternate, the best of 7 rounds
of each is kept), so that what remains slows both alike. Ratios are what to read.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import time
import timeit
import tracemalloc
from collections.abc import Callable
from typing import Any

import numpy as np

import geotypes
from geotypes import (
    AngularVelocityCoord,
    ForceCoord,
    LinearVelocityCoord,
    OrientationCoord,
    PoseCoord,
    PositionCoord,
    TorqueCoord,
    TwistCoord,
    WrenchCoord,
)
from geotypes._conventions import matrix_from_rotation_vector
from geotypes._relation import _new, _set_names, _set_numbers

SIZES = (1_000, 100_000, 1_000_000)
BATCHED = ("compose", "inverse", "transform", "change_point", "change_coordinate_frame")
Case = Callable[[], object]


def per_call(functions: list[Case], budget: float) -> list[float]:
    """Seconds per call of each function: interleaved loops, the best of 7 rounds each."""
    timers = [timeit.Timer(function, timer=time.process_time) for function in functions]
    numbers = []
    for timer in timers:
        number, elapsed = timer.autorange()
        numbers.append(max(1, int(number * (budget / 7) / max(elapsed, 1e-9))))
    best = [float("inf")] * len(timers)
    for _ in range(7):
        for index, (timer, number) in enumerate(zip(timers, numbers, strict=True)):
            best[index] = min(best[index], timer.timeit(number) / number)
    return best


def poses(lead: tuple[int, ...], rng: np.random.Generator) -> np.ndarray:
    t = np.zeros((*lead, 4, 4))
    t[..., :3, :3] = matrix_from_rotation_vector(rng.normal(size=(*lead, 3)))
    t[..., :3, 3] = rng.normal(size=(*lead, 3))
    t[..., 3, 3] = 1.0
    return t


def data(n: int, rng: np.random.Generator) -> dict[str, Any]:
    """Random poses, rotations, vectors and twists: (n, ...) arrays, single ones for n = 1."""
    lead = () if n == 1 else (n,)
    a, b = poses(lead, rng), poses(lead, rng)
    return {
        "a": a,
        "b": b,
        "r": b[..., :3, :3].copy(),
        "p": rng.normal(size=(*lead, 3)),
        "w": rng.normal(size=(*lead, 3)),
        "twist": rng.normal(size=(*lead, 6)),
        "wrench": rng.normal(size=(*lead, 6)),
    }


# --------------------------------------------------------------------------
# Single relations: every operation against the fastest hand-written numpy.
# --------------------------------------------------------------------------


def single_cases(d: dict[str, Any]) -> list[tuple[str, Case, Case, Case | None, str]]:
    """(operation, geotypes, fastest numpy, typical numpy or None, what the typical one is)."""
    a, b, r, p, w, x, y = d["a"], d["b"], d["r"], d["p"], d["w"], d["twist"], d["wrench"]
    pose = PoseCoord("e", "a", "C", "f", "b", "D", "b", a)
    other = PoseCoord("f", "b", "D", "g", "c", "E", "c", b)
    point = PositionCoord("x", "X", "e", "C", "a", p)
    moved = PositionCoord("e2", "C", "e", "C", "b", p)
    shift = PositionCoord("f", "D", "f2", "D", "b", p)
    turn = OrientationCoord("b", "D", "s", "D", "s", r)
    frame = OrientationCoord("a2", "C", "a", "C", "a", r)
    rotation = OrientationCoord("a", "C", "b", "D", "b", a[:3, :3].copy())
    rotation2 = OrientationCoord("b", "D", "c", "E", "c", r)
    twist = TwistCoord("e", "C", "D", "b", x)
    wrench = WrenchCoord("e", "C", "D", "b", y)
    position = PositionCoord("e", "C", "f", "D", "b", p)
    other_position = PositionCoord("f", "D", "g", "E", "b", w)
    linear = LinearVelocityCoord("e", "C", "D", "b", x[:3].copy())
    angular = AngularVelocityCoord("C", "D", "b", w)
    force = ForceCoord("C", "D", "b", y[:3].copy())
    torque = TorqueCoord("e", "C", "D", "b", y[3:].copy())
    pa = a[:3, :3].copy()  # the numbers of ``rotation``
    bottom = np.array([0.0, 0.0, 0.0, 1.0])

    def inverse_explicit() -> np.ndarray:
        out = a.T.copy()
        out[:3, 3] = -out[:3, :3].dot(a[:3, 3])
        out[3] = bottom
        return out

    def cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
        (u0, u1, u2), (v0, v1, v2) = u.tolist(), v.tolist()
        return np.array((u1 * v2 - u2 * v1, u2 * v0 - u0 * v2, u0 * v1 - u1 * v0))

    def twist_point() -> np.ndarray:
        out = x.copy()
        out[:3] += cross(x[3:], p)
        return out

    def twist_point_typical() -> np.ndarray:
        out = x.copy()
        out[:3] += np.cross(x[3:], p)
        return out

    def wrench_point() -> np.ndarray:
        out = y.copy()
        out[3:] -= cross(p, y[:3])
        return out

    def wrench_point_typical() -> np.ndarray:
        out = y.copy()
        out[3:] -= np.cross(p, y[:3])
        return out

    def translate() -> np.ndarray:
        out = a.copy()
        out[:3, 3] += p
        return out

    def rotate_frame() -> np.ndarray:
        out = a.copy()
        out[:3, :3] = a[:3, :3].dot(r)
        return out

    def from_parts() -> np.ndarray:
        out = np.empty((4, 4))
        out[:3, :3] = pa
        out[:3, 3] = p
        out[3] = bottom
        return out

    def rotate_pair() -> np.ndarray:
        return x.reshape(2, 3).dot(r.T).reshape(6)

    def rotate_pair_typical() -> np.ndarray:
        return np.concatenate((r @ x[:3], r @ x[3:]))

    return [
        (
            "PoseCoord.compose",
            lambda: pose.compose(other),
            lambda: b.dot(a),
            lambda: b @ a,
            "b @ a",
        ),
        (
            "PoseCoord.inverse",
            pose.inverse,
            inverse_explicit,
            lambda: np.linalg.inv(a),
            "np.linalg.inv",
        ),
        (
            "PoseCoord.transform",
            lambda: pose.transform(point),
            lambda: a[:3, :3].dot(p) + a[:3, 3],
            lambda: a[:3, :3] @ p + a[:3, 3],
            "T[:3, :3] @ p + T[:3, 3]",
        ),
        ("PoseCoord.change_point", lambda: pose.change_point(moved), translate, None, ""),
        (
            "PoseCoord.change_orientation_frame",
            lambda: pose.change_orientation_frame(frame),
            rotate_frame,
            None,
            "",
        ),
        ("PoseCoord.position", pose.position, lambda: a[:3, 3], None, ""),
        ("PoseCoord.orientation", pose.orientation, lambda: a[:3, :3], None, ""),
        (
            "PoseCoord.from_position_orientation",
            lambda: PoseCoord.from_position_orientation(position, rotation),
            from_parts,
            None,
            "",
        ),
        (
            "PoseCoord.change_reference_point",
            lambda: pose.change_reference_point(shift),
            translate,
            None,
            "",
        ),
        (
            "OrientationCoord.compose",
            lambda: rotation.compose(rotation2),
            lambda: r.dot(pa),
            lambda: r @ pa,
            "R2 @ R1",
        ),
        ("OrientationCoord.inverse", rotation.inverse, lambda: pa.T, None, ""),
        (
            "PositionCoord.compose",
            lambda: position.compose(other_position),
            lambda: p + w,
            None,
            "",
        ),
        ("PositionCoord.inverse", position.inverse, lambda: -p, None, ""),
        (
            "PositionCoord.change_coordinate_frame",
            lambda: position.change_coordinate_frame(turn),
            lambda: r.dot(p),
            lambda: r @ p,
            "R @ p",
        ),
        (
            "TwistCoord.change_point",
            lambda: twist.change_point(moved),
            twist_point,
            twist_point_typical,
            "np.cross",
        ),
        (
            "TwistCoord.change_coordinate_frame",
            lambda: twist.change_coordinate_frame(turn),
            rotate_pair,
            rotate_pair_typical,
            "concatenate of R @ v, R @ w",
        ),
        ("TwistCoord.linear", twist.linear, lambda: x[:3], None, ""),
        (
            "TwistCoord.from_velocities",
            lambda: TwistCoord.from_velocities(linear, angular),
            lambda: np.concatenate((x[:3], w)),
            None,
            "",
        ),
        ("TwistCoord.power", lambda: twist.power(wrench), lambda: float(x.dot(y)), None, ""),
        (
            "PoseCoord.integrate",
            lambda: pose.integrate(twist, 0.01),
            lambda: _integrate_numpy(a, x, 0.01),
            None,
            "",
        ),
        (
            "WrenchCoord.change_point",
            lambda: wrench.change_point(moved),
            wrench_point,
            wrench_point_typical,
            "np.cross",
        ),
        (
            "TorqueCoord.change_point",
            lambda: torque.change_point(moved, force),
            lambda: y[3:] - cross(p, y[:3]),
            lambda: y[3:] - np.cross(p, y[:3]),
            "np.cross",
        ),
        ("TwistCoord.inverse", twist.inverse, lambda: -x, None, ""),
    ]


class _Unchecked:
    """An operation with every check removed: a method call, the numpy work, a new relation."""

    def __init__(self, relation: Any) -> None:
        self.names, self.numbers = relation.names, np.asarray(relation)
        self.cls = type(relation)

    def nothing(self) -> None:
        """An empty method call."""

    def new(self) -> object:
        """A new relation: ``object.__new__`` and its two slots set, no numpy work."""
        result = _new(self.cls)
        _set_names(result, self.names)
        _set_numbers(result, self.numbers)
        return result

    def transpose(self) -> object:
        """``OrientationCoord.inverse`` without its checks."""
        result = _new(self.cls)
        _set_names(result, self.names)
        _set_numbers(result, self.numbers.T)
        return result

    def compose(self, other: _Unchecked) -> object:
        """``PoseCoord.compose`` without its checks."""
        result = _new(self.cls)
        _set_names(result, self.names)
        _set_numbers(result, other.numbers.dot(self.numbers))
        return result


def floor_cases(d: dict[str, Any]) -> list[tuple[str, Case, Case]]:
    """(what, the unchecked wrapper, its numpy twin): the least a Python method can cost."""
    a, b, r = d["a"], d["b"], d["r"]
    pose = _Unchecked(PoseCoord("e", "a", "C", "f", "b", "D", "b", a))
    other = _Unchecked(PoseCoord("f", "b", "D", "g", "c", "E", "c", b))
    rotation = _Unchecked(OrientationCoord("b", "D", "s", "D", "s", r))
    return [
        ("an empty method call", pose.nothing, lambda: None),
        ("a method making a new relation (no numpy work)", pose.new, lambda: None),
        ("OrientationCoord.inverse with no checks / R.T", rotation.transpose, lambda: r.T),
        ("PoseCoord.compose with no checks / b @ a", lambda: pose.compose(other), lambda: b @ a),
    ]


def _integrate_numpy(t: np.ndarray, twist: np.ndarray, dt: float) -> np.ndarray:
    """p + v dt, expm([w dt]x) R: Rodrigues written out on floats."""
    (v0, v1, v2, w0, w1, w2) = twist.tolist()
    w0, w1, w2 = w0 * dt, w1 * dt, w2 * dt
    angle = (w0 * w0 + w1 * w1 + w2 * w2) ** 0.5
    s = np.sinc(angle / np.pi)
    c = 0.5 * np.sinc(angle / (2 * np.pi)) ** 2
    k = np.array(((0.0, -w2, w1), (w2, 0.0, -w0), (-w1, w0, 0.0)))
    out = t.copy()
    out[:3, :3] = (np.eye(3) + s * k + c * k.dot(k)).dot(t[:3, :3])
    out[:3, 3] += (v0 * dt, v1 * dt, v2 * dt)
    return out


# --------------------------------------------------------------------------
# Batches.
# --------------------------------------------------------------------------


def geotypes_batch(d: dict[str, Any]) -> dict[str, Case]:
    a = PoseCoord("e", "a", "C", "f", "b", "D", "b", d["a"])
    b = PoseCoord("f", "b", "D", "g", "c", "E", "c", d["b"])
    x = PositionCoord("x", "X", "e", "C", "a", d["p"])
    twist = TwistCoord("e", "C", "D", "b", d["twist"])
    moved = PositionCoord("e2", "C", "e", "C", "b", d["p"])
    rotation = OrientationCoord("b", "D", "s", "D", "s", d["r"])
    return {
        "compose": lambda: a.compose(b),
        "inverse": a.inverse,
        "transform": lambda: a.transform(x),
        "change_point": lambda: twist.change_point(moved),
        "change_coordinate_frame": lambda: twist.change_coordinate_frame(rotation),
    }


def numpy_batch(d: dict[str, Any]) -> dict[str, Case]:
    """The fastest numpy written by hand for the same batches."""
    a, b, p, twist, r = d["a"], d["b"], d["p"], d["twist"], d["r"]

    def inverse() -> np.ndarray:
        out = np.empty_like(a)
        rt = np.swapaxes(a[..., :3, :3], -1, -2)
        out[..., :3, :3] = rt
        out[..., :3, 3] = -np.einsum("...ij,...j->...i", rt, a[..., :3, 3])
        out[..., 3, :] = (0.0, 0.0, 0.0, 1.0)
        return out

    def change_point() -> np.ndarray:
        out = twist.copy()
        w = twist[..., 3:]
        out[..., 0] += w[..., 1] * p[..., 2] - w[..., 2] * p[..., 1]
        out[..., 1] += w[..., 2] * p[..., 0] - w[..., 0] * p[..., 2]
        out[..., 2] += w[..., 0] * p[..., 1] - w[..., 1] * p[..., 0]
        return out

    def change_coordinate_frame() -> np.ndarray:
        pairs = twist.reshape(*twist.shape[:-1], 2, 3)
        return np.matmul(pairs, np.swapaxes(r, -1, -2)).reshape(twist.shape)

    return {
        "compose": lambda: np.matmul(b, a),
        "inverse": inverse,
        "transform": lambda: np.einsum("...ij,...j->...i", a[..., :3, :3], p) + a[..., :3, 3],
        "change_point": change_point,
        "change_coordinate_frame": change_coordinate_frame,
    }


def pytransform3d_batch(d: dict[str, Any]) -> dict[str, Case]:
    from pytransform3d import trajectories as ptr

    a, b = d["a"], d["b"]
    return {
        "compose": lambda: ptr.concat_many_to_many(a, b),
        "inverse": lambda: ptr.invert_transforms(a),
    }


def spatialmath_batch(d: dict[str, Any]) -> dict[str, Case]:
    from spatialmath import SE3

    a, b = d["a"], d["b"]
    if len(a) > 1_000:
        return {}  # a list of 4x4 objects: minutes at 1e5
    sa, sb = SE3(list(a), check=False), SE3(list(b), check=False)
    return {"compose": lambda: sb * sa, "inverse": lambda: sa.inv()}


LIBRARIES: dict[str, Callable[[dict[str, Any]], dict[str, Case]]] = {
    "pytransform3d": pytransform3d_batch,
    "spatialmath": spatialmath_batch,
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


def blas() -> str:
    """Which BLAS kernel numpy runs here (threadpoolctl, if installed) and OPENBLAS_CORETYPE."""
    coretype = os.environ.get("OPENBLAS_CORETYPE")
    text = f"OPENBLAS_CORETYPE={coretype}" if coretype else "OPENBLAS_CORETYPE unset"
    if importlib.util.find_spec("threadpoolctl"):
        from threadpoolctl import threadpool_info

        for info in threadpool_info():
            if info.get("user_api") == "blas":
                text += f"; {info.get('internal_api')} {info.get('version')}"
                text += f" {info.get('architecture')}, {info.get('num_threads')} threads"
    return text


def _memo_switch() -> Callable[[bool], object] | None:
    """The accelerator's switch of its names memo (None for the pure-Python runtime)."""
    if not geotypes.accelerated:
        return None
    from geotypes import _accel

    return _accel.set_memo


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="shorter timing loops")
    parser.add_argument("--single", action="store_true", help="single relations only")
    args = parser.parse_args()
    budget = 0.1 if args.quick else 0.4
    rng = np.random.default_rng(0)
    path = "compiled accelerator" if geotypes.accelerated else "pure Python"
    print(f"geotypes runtime: {path}; numpy {np.__version__}; {blas()}\n")

    memo = _memo_switch()
    print(
        "| single-relation operation | geotypes | fastest numpy | ratio | typical numpy | ratio "
        "| geotypes, memo off | ratio to fastest |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    worst = ("", 0.0)
    single = data(1, rng)
    compose_single = 0.0
    over: list[str] = []  # the operations above 1.5x their fastest twin
    over_without_memo: list[str] = []
    cases = single_cases(single)
    for label, ours, fastest, typical, what in cases:
        functions = [ours, fastest] + ([typical] if typical else [])
        times = per_call(functions, budget)
        ratio = times[0] / times[1]
        if ratio > 1.5:
            over.append(f"{label} {ratio:.2f}x")
        if label == "PoseCoord.compose":
            compose_single = times[0] / times[2]
        elif ratio > worst[1]:
            worst = (label, ratio)
        cells = [fmt(times[0]), fmt(times[1]), f"{ratio:.2f}x"]
        if typical:
            cells += [f"{fmt(times[2])} ({what})", f"{times[0] / times[2]:.2f}x"]
        else:
            cells += ["—", "—"]
        if memo is not None:  # the same pair again, every call comparing the names
            memo(False)
            try:
                plain = per_call([ours, fastest], budget)
            finally:
                memo(True)
            if plain[0] / plain[1] > 1.5:
                over_without_memo.append(f"{label} {plain[0] / plain[1]:.2f}x")
            cells += [fmt(plain[0]), f"{plain[0] / plain[1]:.2f}x"]
        else:
            cells += ["—", "—"]
        print(f"| {label} | {' | '.join(cells)} |")

    print()
    print(
        "| the floor: a Python method with no checks | time | numpy (or an empty lambda) | ratio |"
    )
    print("|---|---:|---:|---:|")
    for label, ours, theirs in floor_cases(single):
        times = per_call([ours, theirs], budget)
        print(f"| {label} | {fmt(times[0])} | {fmt(times[1])} | {times[0] / times[1]:.2f}x |")

    met = len(cases) - len(over)
    verdicts = [
        f"- single pose compose / (a @ b)             = {compose_single:.2f}x (<= 1.0x): "
        + ("met" if compose_single <= 1.0 else "NOT met"),
        f"- worst other single operation / fastest    = {worst[1]:.2f}x ({worst[0]}; <= 1.5x): "
        + f"{met} of {len(cases)} operations within 1.5x"
        + (f"; NOT met by {', '.join(over)}" if over else ": met"),
    ]
    if memo is not None:
        verdicts.append(
            "  with the names memo off (new operands every call): "
            + f"{len(cases) - len(over_without_memo)} of {len(cases)} within 1.5x"
            + (f"; above: {', '.join(over_without_memo)}" if over_without_memo else "")
        )
    if args.single:
        print("\ntargets (issue 12), single relations:")
        print("\n".join(verdicts))
        return
    libraries = [name for name in LIBRARIES if importlib.util.find_spec(name)]
    print()
    print(f"| batched operation | N | geotypes | numpy | ratio | {' | '.join(libraries)} |")
    print("|---|---:|---:|---:|---:|" + "---:|" * len(libraries))
    ratios: dict[tuple[str, int], float] = {}
    compose_time: dict[int, float] = {}
    for n in SIZES:
        d = data(n, rng)
        ours, theirs = geotypes_batch(d), numpy_batch(d)
        others = {name: LIBRARIES[name](d) for name in libraries}
        for op in BATCHED:
            times = per_call([ours[op], theirs[op]], budget)
            ratios[(op, n)] = times[0] / times[1]
            if op == "compose":
                compose_time[n] = times[0]
            cells = [fmt(times[0]), fmt(times[1]), f"{ratios[(op, n)]:.2f}x"]
            for name in libraries:
                case = others[name].get(op)
                cells.append(fmt(per_call([case], budget)[0]) if case else "—")
            print(f"| {op} | {n:.0e} | {' | '.join(cells)} |")

    n = 1_000_000
    d = data(n, rng)
    a, b = d["a"], d["b"]
    pa = PoseCoord("e", "a", "C", "f", "b", "D", "b", a)
    pb = PoseCoord("f", "b", "D", "g", "c", "E", "c", b)
    build, compose = per_call(
        [lambda: PoseCoord("e", "a", "C", "f", "b", "D", "b", a), lambda: pa.compose(pb)],
        budget * 4,
    )
    print()
    print("| 1e6 poses | time |")
    print("|---|---:|")
    print(f"| build from a (N, 4, 4) array, validation included | {fmt(build)} |")
    print(f"| compose them (geotypes) | {fmt(compose)} |")
    copies = peak_copies(n, rng)
    print()
    print("targets (issue 12):")
    ratio = build / compose
    print(
        f"- build 1e6 poses / compose them            = {ratio:.2f}x (<= 3x): "
        + ("met" if ratio <= 3.0 else "NOT met")
    )
    print("\n".join(verdicts))
    inverse = ratios[("inverse", 1_000)]
    print(
        f"- batched inverse at 1e3 / numpy            = {inverse:.2f}x (<= 1.2x): "
        + ("met" if inverse <= 1.2 else "NOT met")
    )
    print(f"- compose of 1e6 poses / np.matmul          = {ratios[('compose', n)]:.2f}x")
    print(f"  peak allocation of that compose           = {copies:.2f} copies of the data")


if __name__ == "__main__":
    main()
