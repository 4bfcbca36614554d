"""Series of stamped relations and their interpolation laws (numpy, names-free).

A series holds the numbers of one relation at strictly increasing integer-nanosecond
stamps. Readers take a ``State`` (an immutable pair of arrays) and never see a sample
half written: ``append`` writes past the end of the published arrays, then publishes a
longer state; anything else (an insertion, a replacement, a trimmed window) publishes
new arrays. Every law is the inverse of one ``integrate`` form (``time.md``):

- ``"mixed"`` (lerp + slerp, tf2's): p + s Δp, R₀ exp(s log(R₀ᵀR₁)): a constant mixed twist;
- ``"screw"`` (ScLERP, pytransform3d's): T₀ exp(s log(T₀⁻¹T₁)): a constant body twist;
- ``"linear"``: component-wise, in the relation's own coordinate frame;
- ``"hold"``: the latest sample at or before t (past the newest by at most ``max_gap_ns``);
- ``"none"``: only at the series' own stamps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Final, NamedTuple

import numpy as np
from numpy.typing import NDArray

from geotypes._conventions import rotation_vector_from_matrix
from geotypes._kernels import _exp_se3, _exp_so3

__all__ = ["Located", "Problem", "Series", "State", "interpolate", "locate", "log_se3"]

Array = NDArray[np.float64]
Stamps = NDArray[np.int64]


# --------------------------------------------------------------------------
# Lie-group logarithms (the exponentials are the runtime's, ``_kernels``).
# --------------------------------------------------------------------------


def log_so3(r: Array) -> Array:
    """The rotation vector of (a batch of) rotation matrices, angle in [0, pi]."""
    return rotation_vector_from_matrix(r)


def log_se3(t: Array) -> Array:
    """The twist [rho; phi] with exp([xi]) = T (a batch of 4x4 poses), angle in [0, pi].

    rho = J⁻¹ p with J⁻¹ = I - K/2 + c K², K = [phi]x, c = (1 - h cot h) / t², h = t / 2;
    near t = 0, c is its Taylor series (1/12 + t²/720 + t⁴/30240).
    """
    phi = log_so3(t[..., :3, :3])
    p = t[..., :3, 3]
    angle2 = np.sum(phi * phi, axis=-1, keepdims=True)
    angle = np.sqrt(angle2)
    half = angle / 2.0
    small = angle < 1e-2
    safe_half = np.where(small, 1.0, half)
    safe2 = np.where(small, 1.0, angle2)
    exact = (1.0 - safe_half * np.cos(safe_half) / np.sin(safe_half)) / safe2
    series = 1.0 / 12.0 + angle2 / 720.0 + angle2 * angle2 / 30240.0
    c = np.where(small, series, exact)
    cross1 = np.cross(phi, p)
    cross2 = np.cross(phi, cross1)
    rho = p - 0.5 * cross1 + c * cross2
    out: Array = np.concatenate((rho, phi), axis=-1)
    return out


# --------------------------------------------------------------------------
# States and series.
# --------------------------------------------------------------------------


@dataclass(eq=False)
class State:
    """One published version of a series: its stamps and numbers (never written again).

    ``cache`` holds the per-segment logarithms of the laws, computed on first use.
    """

    stamps: Stamps
    numbers: Array
    cache: dict[str, Array] = field(default_factory=dict)

    def segments(self, family: str, law: str) -> Array:
        """log(X_k⁻¹ X_{k+1}) of each pair of neighbours: rotation vectors (``"mixed"``
        and orientations) or body twists (``"screw"`` on poses)."""
        key = f"{family}:{law}"
        found = self.cache.get(key)
        if found is not None:
            return found
        x = self.numbers
        if family == "Pose" and law == "screw":
            r0t = np.swapaxes(x[:-1, :3, :3], -1, -2)
            rel = np.zeros((len(x) - 1, 4, 4))
            rel[:, :3, :3] = r0t @ x[1:, :3, :3]
            rel[:, :3, 3] = np.einsum("nij,nj->ni", r0t, x[1:, :3, 3] - x[:-1, :3, 3])
            rel[:, 3, 3] = 1.0
            value = log_se3(rel)
        else:
            rot = x[..., :3, :3] if family == "Pose" else x
            value = log_so3(np.swapaxes(rot[:-1], -1, -2) @ rot[1:])
        self.cache[key] = value
        return value


class Problem(NamedTuple):
    """Why a series cannot answer at some stamp: the first such stamp and its context."""

    code: str  # geo-time-empty | geo-time-extrapolation | geo-time-gap
    requested: int
    before: int | None = None
    after: int | None = None
    direction: str | None = None


class Located(NamedTuple):
    """Where stamps fall in a series: the sample at or before each (``k``), the fraction
    towards the next (``s``) and whether the stamp is a sample's own (``exact``)."""

    k: Any  # int or int array
    s: Any  # float or float array
    exact: Any  # bool or bool array


def locate(
    stamps: Stamps, t: Any, law: str, max_gap: int | None, scalar: bool
) -> Located | Problem:
    """Where ``t`` (an int, or an int64 array) falls, or the problem of the first bad stamp."""
    n = len(stamps)
    if n == 0:
        return Problem("geo-time-empty", int(t) if scalar else int(t[0]))
    oldest, newest = int(stamps[0]), int(stamps[-1])
    if scalar:
        if t < oldest:
            return Problem("geo-time-extrapolation", t, direction="past")
        if t > newest:
            if law == "hold" and max_gap is not None and t - newest <= max_gap:
                return Located(n - 1, 0.0, False)
            return Problem("geo-time-extrapolation", t, direction="future")
        k = int(np.searchsorted(stamps, t, side="right")) - 1
        before = int(stamps[k])
        if before == t:
            return Located(k, 0.0, True)
        after = int(stamps[k + 1])
        if law == "none" or (max_gap is not None and after - before > max_gap):
            return Problem("geo-time-gap", t, before, after)
        if law == "hold":
            return Located(k, 0.0, False)
        return Located(k, (t - before) / (after - before), False)
    past = t < oldest
    if past.any():
        return Problem("geo-time-extrapolation", int(t[np.argmax(past)]), direction="past")
    future = t > newest
    held = np.zeros_like(future)
    if law == "hold" and max_gap is not None:
        held = future & (t - newest <= max_gap)
    future &= ~held
    if future.any():
        return Problem("geo-time-extrapolation", int(t[np.argmax(future)]), direction="future")
    k = np.searchsorted(stamps, t, side="right") - 1
    before = stamps[k]
    exact = before == t
    k1 = np.minimum(k + 1, n - 1)
    after = stamps[k1]
    inside = ~exact & ~held
    bad = np.zeros_like(inside)
    if law == "none":
        bad = inside
    elif max_gap is not None:
        bad = inside & (after - before > max_gap)
    if bad.any():
        i = int(np.argmax(bad))
        return Problem("geo-time-gap", int(t[i]), int(before[i]), int(after[i]))
    if law in ("hold", "none"):
        return Located(k, np.zeros(len(t)), exact)
    span = np.where(inside, after - before, 1)
    s = np.where(inside, (t - before) / span, 0.0)
    return Located(k, s, exact)


def valid(stamps: Stamps, t: Stamps, law: str, max_gap: int | None) -> NDArray[np.bool_]:
    """Which stamps of ``t`` the series answers (no refusal): for ``ready`` and friends."""
    n = len(stamps)
    if n == 0:
        return np.zeros(len(t), dtype=bool)
    oldest, newest = stamps[0], stamps[-1]
    ok = (t >= oldest) & (t <= newest)
    if law == "hold" and max_gap is not None:
        ok |= (t > newest) & (t - newest <= max_gap)
    k = np.clip(np.searchsorted(stamps, t, side="right") - 1, 0, n - 1)
    before = stamps[k]
    after = stamps[np.minimum(k + 1, n - 1)]
    inside = (before != t) & (t <= newest)
    if law == "none":
        ok &= ~inside
    elif max_gap is not None:
        ok &= ~(inside & (after - before > max_gap))
    result: NDArray[np.bool_] = ok
    return result


def interpolate(state: State, family: str, law: str, where: Located, scalar: bool) -> Array:
    """The numbers of a series at located stamps, by its law (exact at its own stamps)."""
    x = state.numbers
    k = where.k
    if scalar:
        if where.exact or law in ("hold", "none") or where.s == 0.0:
            sample: Array = x[k]
            return sample
        s = where.s
        if law == "linear":
            one: Array = x[k] + s * (x[k + 1] - x[k])
            return one
        logs = state.segments(family, law)
        if family == "Orientation":
            single: Array = x[k] @ _exp_so3(s * logs[k])
            return single
        t0 = x[k]
        out = np.empty((4, 4))
        out[3] = (0.0, 0.0, 0.0, 1.0)
        if law == "screw":
            r_step, p_step = _exp_se3(s * logs[k])
            out[:3, :3] = t0[:3, :3] @ r_step
            out[:3, 3] = t0[:3, :3] @ p_step + t0[:3, 3]
        else:
            out[:3, :3] = t0[:3, :3] @ _exp_so3(s * logs[k])
            out[:3, 3] = t0[:3, 3] + s * (x[k + 1, :3, 3] - t0[:3, 3])
        return out
    if law in ("hold", "none"):
        held: Array = x[k]
        return held
    n = len(x)
    k1 = np.minimum(k + 1, n - 1)
    s = where.s
    core = x.ndim - 1
    if law == "linear":
        sb = s.reshape(-1, *(1,) * core)
        result: Array = x[k] + sb * (x[k1] - x[k])
    else:
        logs = state.segments(family, law)
        if len(logs) == 0:
            first: Array = x[k]
            return first
        seg = logs[np.minimum(k, n - 2)] * s[:, None]
        if family == "Orientation":
            result = x[k] @ _exp_so3(seg)
        else:
            t0 = x[k]
            result = np.empty((len(k), 4, 4))
            result[:, 3] = (0.0, 0.0, 0.0, 1.0)
            if law == "screw":
                r_step, p_step = _exp_se3(seg)
                result[:, :3, :3] = t0[:, :3, :3] @ r_step
                result[:, :3, 3] = np.einsum("nij,nj->ni", t0[:, :3, :3], p_step) + t0[:, :3, 3]
            else:
                result[:, :3, :3] = t0[:, :3, :3] @ _exp_so3(seg)
                result[:, :3, 3] = t0[:, :3, 3] + s[:, None] * (x[k1, :3, 3] - t0[:, :3, 3])
    exact = where.exact
    if exact.any():
        result[exact] = x[k[exact]]
    return result


#: The initial capacity of a series' buffers.
_CAPACITY: Final = 16


class Series:
    """The samples of one relation (its class and names fixed), by increasing stamp.

    Writers hold the temporal graph's lock; readers call ``state`` (no lock) and keep
    what they got: a consistent pair of arrays, whatever is appended meanwhile.
    """

    def __init__(
        self,
        kind: str,
        names: tuple[str, ...],
        family: str,
        law: str,
        max_gap: int | None,
        source: str | None,
        stamps: Stamps,
        numbers: Array,
    ) -> None:
        self.kind = kind
        self.names = names
        self.family = family
        self.law = law
        self.max_gap = max_gap
        self.source = source
        capacity = max(_CAPACITY, 2 * len(stamps))
        self._stamps = np.empty(capacity, dtype=np.int64)
        self._numbers = np.empty((capacity, *numbers.shape[1:]))
        self._stamps[: len(stamps)] = stamps
        self._numbers[: len(stamps)] = numbers
        self._start = 0
        self._end = len(stamps)
        self._publish()

    def _publish(self) -> None:
        self._state = State(
            self._stamps[self._start : self._end], self._numbers[self._start : self._end]
        )

    @property
    def state(self) -> State:
        """The current samples (one atomic read)."""
        return self._state

    def __len__(self) -> int:
        return self._end - self._start

    def trim(self, oldest_kept: int) -> None:
        """Drop samples older than ``oldest_kept`` (always keeps the newest)."""
        stamps = self._state.stamps
        drop = int(np.searchsorted(stamps, oldest_kept, side="left"))
        drop = min(drop, len(stamps) - 1)
        if drop > 0:
            self._start += drop
            self._publish()

    def push(self, stamp: int, numbers: Array) -> None:
        """Append a sample newer than every sample (the streaming case: no copy)."""
        if self._end == len(self._stamps):
            size = self._end - self._start
            capacity = max(_CAPACITY, 2 * size + 1)
            stamps = np.empty(capacity, dtype=np.int64)
            values = np.empty((capacity, *self._numbers.shape[1:]))
            stamps[:size] = self._stamps[self._start : self._end]
            values[:size] = self._numbers[self._start : self._end]
            self._stamps, self._numbers, self._start, self._end = stamps, values, 0, size
        self._stamps[self._end] = stamp
        self._numbers[self._end] = numbers
        self._end += 1
        self._publish()

    def insert(self, index: int, stamp: int, numbers: Array, replace: bool) -> None:
        """Insert (or replace) a sample at ``index``: new arrays, old readers unaffected."""
        state = self._state
        if replace:
            stamps = state.stamps.copy()
            values = state.numbers.copy()
            values[index] = numbers
        else:
            stamps = np.insert(state.stamps, index, stamp)
            values = np.insert(state.numbers, index, numbers, axis=0)
        capacity = max(_CAPACITY, 2 * len(stamps))
        self._stamps = np.empty(capacity, dtype=np.int64)
        self._numbers = np.empty((capacity, *values.shape[1:]))
        self._stamps[: len(stamps)] = stamps
        self._numbers[: len(stamps)] = values
        self._start, self._end = 0, len(stamps)
        self._publish()


def same_numbers(a: Array, b: Array) -> bool:
    """Exactly the same numbers (an exact duplicate append is a no-op)."""
    return bool(np.array_equal(a, b))


def fraction(value: float) -> str:
    """A fraction for ``explain``: few digits."""
    return f"{value:.6g}" if math.isfinite(value) else str(value)
