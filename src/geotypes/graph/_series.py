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

__all__ = [
    "Located",
    "Problem",
    "Series",
    "State",
    "at_one",
    "interpolate",
    "locate",
    "log_se3",
]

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
    cache: dict[str, Any] = field(default_factory=dict)

    def segments(self, family: str, law: str) -> Array:
        """log(X_k⁻¹ X_{k+1}) of each pair of neighbours: rotation vectors (``"mixed"``
        and orientations) or body twists (``"screw"`` on poses)."""
        key = f"log:{family}:{law}"
        found: Array | None = self.cache.get(key)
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

    def prepared(self, family: str, law: str) -> Array:
        """Per sample k, one row of the terms of X_k exp(s xi_k) that do not depend on s
        (``TERMS``): a query then costs one gather and a few products per stamp. The last
        sample's row has zero terms (it is only ever read at s = 0)."""
        key = f"terms:{family}:{law}"
        found: Array | None = self.cache.get(key)
        if found is not None:
            return found
        x = self.numbers
        n = len(x)
        rotation = x[:, :3, :3] if family == "Pose" else x
        table = np.zeros((n, _WIDTH[family, law]))
        table[:, :9] = rotation.reshape(n, 9)
        if family == "Pose":
            table[:, 9:12] = x[:, :3, 3]
        if n > 1:
            logs = self.segments(family, law)
            phi = logs[:, 3:] if logs.shape[-1] == 6 else logs
            k = _hat(phi)
            m1 = rotation[:-1] @ k
            m2 = m1 @ k
            start = 12 if family == "Pose" else 9
            table[:-1, start : start + 9] = m1.reshape(-1, 9)
            table[:-1, start + 9 : start + 18] = m2.reshape(-1, 9)
            table[:-1, -1] = np.sqrt(np.sum(phi * phi, axis=-1))
            if family == "Pose" and law == "screw":
                rho = logs[:, :3]
                table[:-1, 30:33] = np.einsum("nij,nj->ni", rotation[:-1], rho)
                table[:-1, 33:36] = np.einsum("nij,nj->ni", m1, rho)
                table[:-1, 36:39] = np.einsum("nij,nj->ni", m2, rho)
            elif family == "Pose":
                table[:-1, 30:33] = x[1:, :3, 3] - x[:-1, :3, 3]
        self.cache[key] = table
        return table

    def row(self, family: str, law: str, k: int) -> list[float]:
        """Row ``k`` of ``prepared`` without computing the whole table: one segment's terms,
        cached by its first stamp (``rows``, carried over to the next state by ``push`` and
        ``trim``: appending keeps the cost of a streaming query independent of the length)."""
        table: Array | None = self.cache.get(f"terms:{family}:{law}")
        if table is not None:
            found: list[float] = table[k].tolist()
            return found
        rows: dict[int, list[float]] = self.cache.setdefault(f"rows:{family}:{law}", {})
        key = int(self.stamps[k])
        cached = rows.get(key)
        if cached is None:
            pair = State(self.stamps[k : k + 2], self.numbers[k : k + 2])
            cached = pair.prepared(family, law)[0].tolist()
            rows[key] = cached
        return cached

    def affine(
        self, family: str, law: str, k: int, key: int | None = None
    ) -> tuple[Array, float]:
        """(T, theta) of segment ``k``: X_k exp(s xi_k), flattened, is
        [1, s, alpha, beta, gamma] @ T (the terms of ``row`` in place), so one stamp costs
        one small product. Cached by the segment's first stamp ``key``, as ``row``."""
        rows: dict[int, tuple[Array, float]] = self.cache.setdefault(
            f"rows:affine:{family}:{law}", {}
        )
        if key is None:
            key = int(self.stamps[k])
        found = rows.get(key)
        if found is None:
            row = np.asarray(self.row(family, law, k))
            if family == "Orientation":
                terms = np.zeros((5, 9))
                terms[0], terms[2], terms[3] = row[:9], row[9:18], row[18:27]
            else:
                terms = np.zeros((5, 16))
                terms[0, _ROTATION], terms[0, _POSITION], terms[0, 15] = row[:9], row[9:12], 1.0
                terms[2, _ROTATION], terms[3, _ROTATION] = row[12:21], row[21:30]
                terms[1, _POSITION] = row[30:33]
                if law == "screw":
                    terms[3, _POSITION], terms[4, _POSITION] = row[33:36], row[36:39]
            found = (terms, float(row[-1]))
            rows[key] = found
        return found

    def carried(self, stamps: Stamps, numbers: Array) -> State:
        """A later state of the same samples plus newer ones (or fewer older ones): the
        per-segment rows stay valid (they are keyed by stamp), nothing else does.

        Readers of this state add to its caches while the writer carries them over: each
        dict is copied (one step under the GIL) before it is iterated."""
        state = State(stamps, numbers)
        for key, rows in dict(self.cache).items():
            if key.startswith("rows:"):
                if len(rows) > 2 * len(stamps) + 16:  # drop segments no longer kept
                    first = int(stamps[0]) if len(stamps) else 0
                    rows = {t: r for t, r in dict(rows).items() if t >= first}
                state.cache[key] = rows
        return state

    def columns(self, family: str, law: str) -> Array:
        """``prepared`` transposed: one contiguous row per term (for batches of stamps)."""
        key = f"columns:{family}:{law}"
        found: Array | None = self.cache.get(key)
        if found is None:
            found = np.ascontiguousarray(self.prepared(family, law).T)
            self.cache[key] = found
        return found


#: Where the rotation and the position sit in a flattened 4x4 pose.
_ROTATION: Final = [0, 1, 2, 4, 5, 6, 8, 9, 10]
_POSITION: Final = [3, 7, 11]

#: The terms of X_k exp(s xi_k), xi_k = [rho; phi], K = [phi]x, theta = |phi|, in the
#: columns of one row per sample: R_k (9), p_k (3, poses), R_k K (9), R_k K^2 (9), then
#: for "screw" R_k rho, R_k K rho, R_k K^2 rho (3 each) or for "mixed" poses
#: p_{k+1} - p_k (3), and theta (1). With alpha = sin(s theta) / theta,
#: beta = (1 - cos(s theta)) / theta^2, gamma = (s theta - sin(s theta)) / theta^3:
#: R(s) = R_k + alpha R_k K + beta R_k K^2 (Rodrigues, rotated by R_k);
#: "screw": p(s) = p_k + s R_k rho + beta R_k K rho + gamma R_k K^2 rho (R_k J(s) s rho);
#: "mixed": p(s) = p_k + s (p_{k+1} - p_k). Exact at s = 0: alpha = beta = gamma = 0.
_WIDTH = {
    ("Pose", "screw"): 40,
    ("Pose", "mixed"): 34,
    ("Orientation", "screw"): 28,
    ("Orientation", "mixed"): 28,
}


def _hat(w: Array) -> Array:
    out = np.zeros((*w.shape[:-1], 3, 3))
    out[..., 0, 1], out[..., 0, 2] = -w[..., 2], w[..., 1]
    out[..., 1, 0], out[..., 1, 2] = w[..., 2], -w[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -w[..., 1], w[..., 0]
    return out


def _coefficients(s: Any, theta: Any) -> tuple[Any, Any, Any]:
    """alpha, beta, gamma of ``Segments`` at fractions s, stable for small angles."""
    x = s * theta
    alpha = s * np.sinc(x / np.pi)
    half = np.sinc(x / (2.0 * np.pi))
    beta = 0.5 * s * s * half * half
    small = np.abs(x) < 1e-2
    x2 = x * x
    series = 1.0 / 6.0 - x2 / 120.0 + x2 * x2 / 5040.0
    safe = np.where(small, 1.0, x)
    gamma = s * s * s * np.where(small, series, (safe - np.sin(safe)) / (safe * safe * safe))
    return alpha, beta, gamma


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
    if scalar:
        k = int(stamps.searchsorted(t, "right")) - 1
        if k < 0:
            return Problem("geo-time-extrapolation", t, direction="past")
        before = int(stamps[k])
        if before == t:
            return Located(k, 0.0, True)
        if k == n - 1:
            if law == "hold" and max_gap is not None and t - before <= max_gap:
                return Located(k, 0.0, False)
            return Problem("geo-time-extrapolation", t, direction="future")
        after = int(stamps[k + 1])
        if law == "none" or (max_gap is not None and after - before > max_gap):
            return Problem("geo-time-gap", t, before, after)
        if law == "hold":
            return Located(k, 0.0, False)
        return Located(k, (t - before) / (after - before), False)
    oldest, newest = int(stamps[0]), int(stamps[-1])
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
        return _between(state, family, law, k, where.s)
    if law in ("hold", "none"):
        held: Array = x[k]
        return held
    s = where.s
    if law == "linear":
        k1 = np.minimum(k + 1, len(x) - 1)
        sb = s.reshape(-1, *(1,) * (x.ndim - 1))
        linear: Array = x[k] + sb * (x[k1] - x[k])
        return linear
    columns = state.columns(family, law)
    rows = np.take(columns, k, axis=1)  # one gather: (terms, N), each term contiguous
    alpha, beta, gamma = _coefficients(s, rows[-1])
    start = 12 if family == "Pose" else 9
    rotation = rows[start : start + 9] * alpha
    rotation += rows[start + 9 : start + 18] * beta
    rotation += rows[:9]
    n = len(k)
    if family == "Orientation":
        oriented: Array = np.ascontiguousarray(rotation.T).reshape(n, 3, 3)
        return oriented
    shift = rows[30:33] * s
    shift += rows[9:12]
    if law == "screw":
        shift += rows[33:36] * beta
        shift += rows[36:39] * gamma
    result: Array = np.empty((n, 4, 4))
    flat = result.reshape(n, 16)
    flat[:, [0, 1, 2, 4, 5, 6, 8, 9, 10]] = rotation.T
    flat[:, [3, 7, 11]] = shift.T
    flat[:, 12:] = (0.0, 0.0, 0.0, 1.0)
    return result


def _coefficients_one(s: float, theta: float) -> tuple[float, float, float]:
    """``_coefficients`` on floats (one stamp)."""
    x = s * theta
    if abs(x) < 1e-2:
        x2 = x * x
        return (
            s * (1.0 - x2 / 6.0 + x2 * x2 / 120.0),
            0.5 * s * s * (1.0 - x2 / 12.0 + x2 * x2 / 360.0),
            s * s * s * (1.0 / 6.0 - x2 / 120.0 + x2 * x2 / 5040.0),
        )
    sin = math.sin(x)
    half = math.sin(x / 2.0)
    return sin / theta, 2.0 * half * half / (theta * theta), (x - sin) / (theta * theta * theta)


#: The law codes of ``_accel.series_at`` (its enum): by family and law.
LAW_CODES: Final = {"hold": 4, "none": 5, "linear": 3}


def law_code(family: str, law: str) -> int:
    """The compiled single-stamp kernel's code of a series' law."""
    if law in LAW_CODES:
        return LAW_CODES[law]
    if family == "Pose":
        return 1 if law == "screw" else 0
    return 2  # an orientation: "mixed" and "screw" are both R0 exp(s log(R0^T R1))


def _between(
    state: State, family: str, law: str, k: int, s: float, key: int | None = None
) -> Array:
    """The numbers of a series at fraction ``s`` of segment ``k`` (0 < s < 1) by an
    interpolating law ("linear", or a rotation's or pose's: the affine terms)."""
    x = state.numbers
    if law == "linear":
        one: Array = x[k] + s * (x[k + 1] - x[k])
        return one
    terms, theta = state.affine(family, law, k, key)
    alpha, beta, gamma = _coefficients_one(s, theta)
    flat: Array = np.dot((1.0, s, alpha, beta, gamma), terms)
    return flat.reshape((4, 4) if family == "Pose" else (3, 3))


def at_one(state: State, family: str, law: str, max_gap: int | None, t: int) -> Array | None:
    """The numbers of a series at one stamp, or None when it cannot answer there (the
    caller builds the refusal with ``locate``): the pure-Python ``_accel.series_at``.
    A stamp strictly inside a segment that the law interpolates (a query's hot path) is
    answered without ``locate``'s record; every other case is ``locate``'s."""
    stamps = state.stamps
    k = int(stamps.searchsorted(t, "right")) - 1
    if 0 <= k < len(stamps) - 1 and law not in ("hold", "none"):
        before: int = stamps.item(k)
        after: int = stamps.item(k + 1)
        if before != t and (max_gap is None or after - before <= max_gap):
            return _between(state, family, law, k, (t - before) / (after - before), before)
    where = locate(stamps, t, law, max_gap, True)
    if isinstance(where, Problem):
        return None
    return interpolate(state, family, law, where, True)


#: The initial capacity of a series' buffers.
_CAPACITY: Final = 16


class Series:
    """The samples of one relation (its class and names fixed), by increasing stamp.

    Writers hold the temporal graph's lock; readers call ``state`` (no lock) and keep
    what they got: a consistent pair of arrays, whatever is appended meanwhile.
    """

    _state: State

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
        self.code = law_code(family, law)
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

    def _publish(self, carry: bool = False) -> None:
        stamps = self._stamps[self._start : self._end]
        numbers = self._numbers[self._start : self._end]
        if carry:
            self._state = self._state.carried(stamps, numbers)
        else:
            self._state = State(stamps, numbers)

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
            self._publish(carry=True)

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
        self._publish(carry=True)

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
