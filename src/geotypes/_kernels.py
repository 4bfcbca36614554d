"""Pure numpy kernels: the maths of every operation, free of names.

Each kernel is named by ``Operation.kernel`` in the rules table and takes the
operands' numbers in the order of ``Operation.operands`` (the subject first,
unless the operation is a class method), then any float parameters, and returns
new numbers. No kernel writes into its inputs; a kernel may return a view of an
input (the runtime never mutates numbers).

Kernels accept batches of relations (leading axes, ``...`` indexing) as well as
single ones, and broadcast like numpy: a batch with a single relation, or two
batches of broadcastable shapes. Single 3-vectors and matrices take fast paths
(``ndarray.dot`` and hand-written cross products), because ``np.matmul`` and
``np.cross`` carry a large fixed overhead on tiny arrays.

Formulas: ``shared/design/semantics.md`` (De Laet et al., IEEE RAM 2013).
"""

from __future__ import annotations

import math
from typing import Final

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "acceleration_change_point",
    "acceleration_compose",
    "acceleration_inverse",
    "add",
    "angular_acceleration_compose",
    "divide",
    "first_half",
    "matmul_other_self",
    "matmul_self_other",
    "negate",
    "pose_from_parts",
    "pose_integrate_body",
    "pose_integrate_mixed",
    "pose_integrate_spatial",
    "pose_inverse",
    "pose_orientation",
    "pose_position",
    "pose_rotate_frame",
    "pose_rotate_reference",
    "pose_transform",
    "pose_translate",
    "power",
    "rotate_pair",
    "rotate_vector",
    "same",
    "scale",
    "second_half",
    "spatial_acceleration_compose",
    "spatial_classical",
    "spatial_from_classical",
    "stack_pair",
    "subtract",
    "torque_change_point",
    "transpose",
    "twist_change_point",
    "velocity_change_point",
    "wrench_change_point",
]

Array = NDArray[np.float64]

#: The bottom row of every homogeneous transform.
_BOTTOM: Final = np.array([0.0, 0.0, 0.0, 1.0])


# --------------------------------------------------------------------------
# Helpers: fast paths for single relations, broadcasting paths for stacks.
# --------------------------------------------------------------------------


def _matmul(a: Array, b: Array) -> Array:
    """``a @ b``; ``ndarray.dot`` for two single matrices (about twice as fast)."""
    result: Array = a.dot(b) if a.ndim == 2 and b.ndim == 2 else np.matmul(a, b)
    return result


def _matvec(m: Array, v: Array) -> Array:
    """``m v`` for a matrix and a vector, or for stacks of them."""
    if m.ndim == 2 and v.ndim == 1:
        single: Array = m.dot(v)
        return single
    result: Array = np.einsum("...ij,...j->...i", m, v)  # faster than matmul on 3-vectors
    return result


def _swap(m: Array) -> Array:
    """The transpose of the last two axes."""
    return m.T if m.ndim == 2 else np.swapaxes(m, -1, -2)


def _cross(a: Array, b: Array) -> Array:
    """``a x b`` of 3-vectors, written out (``np.cross`` costs ~20us per call)."""
    if a.ndim == 1 and b.ndim == 1:
        a0, a1, a2 = a.tolist()
        b0, b1, b2 = b.tolist()
        return np.array((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0))
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0), axis=-1)


def _add_cross(out: Array, a: Array, b: Array, sign: float) -> None:
    """out += sign (a x b), component by component: no stacked temporary."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    for index, (u, v, w, z) in enumerate(((a1, b2, a2, b1), (a2, b0, a0, b2), (a0, b1, a1, b0))):
        term = u * v
        term -= w * z
        if sign < 0:
            out[..., index] -= term
        else:
            out[..., index] += term


def _writable(x: Array, core: int, other: Array, other_core: int) -> Array:
    """A writable copy of ``x`` (``core`` own trailing axes), broadcast over ``other``'s batch.

    A single ``x`` with a batch ``other`` becomes a batch, so that the kernels
    that update a copy in place broadcast like numpy.
    """
    copy: Array
    if other.ndim == other_core:  # a single other: nothing to broadcast over
        copy = x.copy()
        return copy
    lead = other.shape[: other.ndim - other_core]
    if not lead or x.shape[: x.ndim - core] == lead:
        copy = x.copy()
        return copy
    shape = (*np.broadcast_shapes(x.shape[: x.ndim - core], lead), *x.shape[x.ndim - core :])
    if shape == x.shape:
        copy = x.copy()
        return copy
    out: Array = np.empty(shape)
    out[...] = x
    return out


def _pairs(x: Array) -> Array:
    """A 6-vector [u; w] seen as the two rows of a (2, 3) array (a view)."""
    return x.reshape(*x.shape[:-1], 2, 3)


def _hat(w: Array) -> Array:
    """The skew-symmetric matrix [w]x with [w]x p = w x p."""
    zero = np.zeros_like(w[..., 0])
    w0, w1, w2 = w[..., 0], w[..., 1], w[..., 2]
    rows = (
        np.stack((zero, -w2, w1), axis=-1),
        np.stack((w2, zero, -w0), axis=-1),
        np.stack((-w1, w0, zero), axis=-1),
    )
    return np.stack(rows, axis=-2)


def _axis_half(phi: Array) -> tuple[float, float, float, float]:
    """(u_x, u_y, u_z, h) of one rotation vector on floats: unit axis, half angle.

    Scaled first as in ``_exp_so3``; the zero vector gives the axis (0, 0, 0).
    """
    x, y, z = phi.tolist()
    peak = max(abs(x), abs(y), abs(z))
    if peak == 0.0:
        return 0.0, 0.0, 0.0, 0.0
    x, y, z = x / peak, y / peak, z / peak
    norm = math.sqrt(x * x + y * y + z * z)
    return x / norm, y / norm, z / norm, peak * (norm / 2.0)


def _rodrigues(ux: float, uy: float, uz: float, a: float, b: float) -> Array:
    """I + a K + b K^2 with K = [u]x and K^2 = u uᵀ - I, on floats."""
    return np.array(
        (
            (1.0 + b * (ux * ux - 1.0), b * ux * uy - a * uz, b * ux * uz + a * uy),
            (b * ux * uy + a * uz, 1.0 + b * (uy * uy - 1.0), b * uy * uz - a * ux),
            (b * ux * uz - a * uy, b * uy * uz + a * ux, 1.0 + b * (uz * uz - 1.0)),
        )
    )


def _exp_so3(phi: Array) -> Array:
    """The rotation matrix expm([phi]x) by Rodrigues' formula.

    R = I + sin(t) K + (1 - cos(t)) K^2 with K = [u]x for the unit axis u and
    t = |phi|, written with the half angle h = t / 2: sin(t) = 2 sin(h) cos(h),
    1 - cos(t) = 2 sin^2(h), accurate for small angles. The axis and h are
    computed after scaling phi by its largest component, so that neither
    overflows for huge angles (1e200 rad); ``np.sin`` and ``np.cos`` reduce any
    finite angle modulo 2 pi exactly.
    """
    if phi.ndim == 1:  # one rotation: on floats, ten times faster than the arrays below
        ux, uy, uz, h = _axis_half(phi)
        sin, cos = math.sin(h), math.cos(h)
        return _rodrigues(ux, uy, uz, 2.0 * sin * cos, 2.0 * sin * sin)
    peak = np.max(np.abs(phi), axis=-1, keepdims=True)
    unit = phi / np.where(peak > 0.0, peak, 1.0)
    norm = np.sqrt(np.sum(unit * unit, axis=-1, keepdims=True))
    half = (np.where(peak > 0.0, peak, 0.0) * (norm / 2.0))[..., None]
    k = _hat(unit / np.where(norm > 0.0, norm, 1.0))
    s, c = np.sin(half), np.cos(half)
    result: Array = np.eye(3) + (2.0 * s * c) * k + (2.0 * s * s) * np.matmul(k, k)
    return result


# --------------------------------------------------------------------------
# Vectors.
# --------------------------------------------------------------------------


def same(x: Array) -> Array:
    """x itself: the same numbers under other names (coincident points)."""
    return x


def negate(x: Array) -> Array:
    """-x: inverses of positions, velocities, twists, and action-reaction."""
    return -x


def add(x: Array, y: Array) -> Array:
    """x + y: compositions and changes of point of positions and velocities."""
    return x + y


def subtract(x: Array, y: Array) -> Array:
    """x - y: the difference of two estimates of one relation."""
    return x - y


def _factor(k: float | Array) -> float | Array:
    """A factor per relation of a batch, aligned with the vectors' last axis."""
    return k if isinstance(k, float) else k[..., None]


def scale(x: Array, k: float | Array) -> Array:
    """k x, with k a number or an array over the batch axes."""
    result: Array = x * _factor(k)
    return result


def divide(x: Array, k: float | Array) -> Array:
    """x / k, with k a non-zero number or an array of them over the batch axes."""
    result: Array = x / _factor(k)
    return result


def rotate_vector(v: Array, r: Array) -> Array:
    """ˢR_r v: a 3-vector expressed in [r] re-expressed in [s]."""
    return _matvec(r, v)


def rotate_pair(x: Array, r: Array) -> Array:
    """[ˢR_r u; ˢR_r w]: both 3-vector halves of a twist or wrench re-expressed."""
    if x.ndim == 1 and r.ndim == 2:
        single: Array = x.reshape(2, 3).dot(r.T).reshape(6)
        return single
    rotated = _matmul(_pairs(x), _swap(r))  # each row u^T R^T = (R u)^T
    return rotated.reshape(*rotated.shape[:-2], 6)


def stack_pair(u: Array, w: Array) -> Array:
    """[u; w]: a twist from (v, w), or a wrench from (f, t)."""
    if u.shape != w.shape:
        u, w = np.broadcast_arrays(u, w)
    return np.concatenate((u, w), axis=-1)


def first_half(x: Array) -> Array:
    """u of [u; w]: the linear velocity of a twist, the force of a wrench."""
    return x[..., :3]


def second_half(x: Array) -> Array:
    """w of [u; w]: the angular velocity of a twist, the torque of a wrench."""
    return x[..., 3:]


# --------------------------------------------------------------------------
# Rotations.
# --------------------------------------------------------------------------


def transpose(r: Array) -> Array:
    """Rᵀ = R⁻¹: the inverse orientation."""
    return _swap(r)


def matmul_other_self(m: Array, m_other: Array) -> Array:
    """M_other M: compositions (ᶜR_a = ᶜR_b ᵇR_a, likewise for poses)."""
    if m.ndim == 2 and m_other.ndim == 2:
        product: Array = m_other.dot(m)
    else:
        product = np.matmul(m_other, m)
    return product


def matmul_self_other(m: Array, m_other: Array) -> Array:
    """M M_other: change of orientation frame (ᵇR_a2 = ᵇR_a ᵃR_a2)."""
    return matmul_other_self(m_other, m)


# --------------------------------------------------------------------------
# Poses T = [R p; 0 1].
# --------------------------------------------------------------------------


def pose_inverse(t: Array) -> Array:
    """T⁻¹ = [Rᵀ, -Rᵀ p; 0 1]."""
    if t.ndim == 2:  # fast path: Tᵀ already holds Rᵀ in place
        single: Array = t.T.copy()
        single[:3, 3] = -single[:3, :3].dot(t[:3, 3])
        single[3] = _BOTTOM
        return single
    rt = _swap(t[..., :3, :3])
    out: Array = np.empty_like(t)
    out[..., :3, :3] = rt
    out[..., :3, 3] = -_matvec(rt, t[..., :3, 3])
    out[..., 3, :] = _BOTTOM
    return out


def pose_translate(t: Array, p: Array) -> Array:
    """[R, p + p_arg]: change of point or of reference point (p_arg in [b])."""
    if t.ndim == 2 and p.ndim == 1:
        single: Array = t.copy()
        single[:3, 3] += p
        return single
    out = _writable(t, 2, p, 1)
    out[..., :3, 3] += p
    return out


def pose_rotate_frame(t: Array, r: Array) -> Array:
    """[R R_arg, p]: change of orientation frame."""
    if t.ndim == 2 and r.ndim == 2:
        single: Array = t.copy()
        single[:3, :3] = t[:3, :3].dot(r)
        return single
    out = _writable(t, 2, r, 2)
    out[..., :3, :3] = _matmul(t[..., :3, :3], r)
    return out


def pose_rotate_reference(t: Array, r: Array) -> Array:
    """[R_arg R, R_arg p]: change of reference orientation frame."""
    if t.ndim == 2 and r.ndim == 2:
        single: Array = t.copy()
        single[:3] = r.dot(t[:3])
        return single
    out = _writable(t, 2, r, 2)
    out[..., :3, :] = _matmul(r, t[..., :3, :])
    return out


def pose_position(t: Array) -> Array:
    """p of T."""
    return t[..., :3, 3]


def pose_orientation(t: Array) -> Array:
    """R of T."""
    return t[..., :3, :3]


def pose_from_parts(p: Array, r: Array) -> Array:
    """[R p; 0 1] from a position p and an orientation R."""
    if p.ndim == 1 and r.ndim == 2:
        single: Array = np.empty((4, 4))
        single[:3, :3] = r
        single[:3, 3] = p
        single[3] = _BOTTOM
        return single
    lead = np.broadcast_shapes(p.shape[:-1], r.shape[:-2])
    out: Array = np.empty((*lead, 4, 4))
    out[..., :3, :3] = r
    out[..., :3, 3] = p
    out[..., 3, :] = _BOTTOM
    return out


def pose_transform(t: Array, p: Array) -> Array:
    """R p_arg + p: a position w.r.t. the pose's frame mapped to its reference frame."""
    if t.ndim == 2 and p.ndim == 1:
        single: Array = t[:3, :3].dot(p) + t[:3, 3]
        return single
    return _matvec(t[..., :3, :3], p) + t[..., :3, 3]


def _exp_se3(xi: Array) -> tuple[Array, Array]:
    """The exponential of the twist [rho; phi] (already times dt): (R, J rho).

    exp([xi]) = [R, J rho; 0 1] with R = exp([phi]x) (Rodrigues) and
    J = I + (1 - cos t)/t K + (1 - sin(t)/t) K^2, K = [u]x for the unit axis u,
    t = |phi|. Everything is computed from the half angle h = t / 2 after scaling
    phi by its largest component, so that nothing overflows for huge angles
    (1e200 rad): (1 - cos t)/t = sin^2(h)/h, sin(t)/t = sin(h) cos(h)/h. Near
    t = 0, 1 - sin(t)/t is its Taylor series (t^2/6 - t^4/120 + t^6/5040 -
    t^8/362880, exact to rounding for t < 0.1), never a cancellation or 0/0.
    """
    rho, phi = xi[..., :3], xi[..., 3:]
    if xi.ndim == 1:  # one twist: on floats
        ux, uy, uz, h = _axis_half(phi)
        sin, cos = math.sin(h), math.cos(h)
        if h < 0.05:
            t2 = 4.0 * h * h
            second = t2 / 6.0 - t2**2 / 120.0 + t2**3 / 5040.0 - t2**4 / 362880.0
        else:
            second = 1.0 - sin * cos / h
        first = sin * sin / h if h > 0.0 else 0.0
        jacobian = _rodrigues(ux, uy, uz, first, second)
        return _rodrigues(ux, uy, uz, 2.0 * sin * cos, 2.0 * sin * sin), jacobian.dot(rho)
    peak = np.max(np.abs(phi), axis=-1, keepdims=True)
    unit = phi / np.where(peak > 0.0, peak, 1.0)
    norm = np.sqrt(np.sum(unit * unit, axis=-1, keepdims=True))
    half = (np.where(peak > 0.0, peak, 0.0) * (norm / 2.0))[..., None]
    k = _hat(unit / np.where(norm > 0.0, norm, 1.0))
    kk = np.matmul(k, k)
    s, c = np.sin(half), np.cos(half)
    small = half < 0.05
    t2 = 4.0 * np.minimum(half, 0.05) ** 2  # t^2 where the series is used
    series = t2 / 6.0 - t2**2 / 120.0 + t2**3 / 5040.0 - t2**4 / 362880.0
    first = s * s / np.where(half > 0.0, half, 1.0)
    second = np.where(small, series, 1.0 - s * c / np.where(small, 1.0, half))
    rotation: Array = np.eye(3) + (2.0 * s * c) * k + (2.0 * s * s) * kk
    jacobian = np.eye(3) + first * k + second * kk
    return rotation, _matvec(jacobian, rho)


def _moving(t: Array, twist: Array, dt: float | Array) -> tuple[Array, float | Array]:
    """A writable copy of the pose, broadcast over the twist's and dt's batches, and dt
    ready to multiply the twist (a batch of dt is an array broadcasting over the poses)."""
    if isinstance(dt, np.ndarray):
        lead = np.broadcast_shapes(t.shape[:-2], twist.shape[:-1], dt.shape)
        out: Array = np.empty((*lead, 4, 4))
        out[...] = t
        return out, dt[..., None]
    return _writable(t, 2, twist, 1), dt


def pose_integrate_body(t: Array, twist: Array, dt: float | Array) -> Array:
    """T exp([xi] dt): a body twist, constant in the moving frame ([a], at e).

    dT/dt = T [xi] with xi = [v; w] of the pose's point e, in its orientation frame
    [a]: a screw motion, exact in one step for any dt.
    """
    out, step = _moving(t, twist, dt)
    r_step, p_step = _exp_se3(twist * step)
    out[..., :3, 3] = _matvec(t[..., :3, :3], p_step) + t[..., :3, 3]
    out[..., :3, :3] = np.matmul(t[..., :3, :3], r_step)
    return out


def pose_integrate_mixed(t: Array, twist: Array, dt: float | Array) -> Array:
    """p + v dt, exp([w]x dt) R: a mixed twist, v of the point e and w, both in [b].

    Held constant in [b] (at the moving point e), the motion solves dp/dt = v,
    dR/dt = [w]x R exactly (Rodrigues, stable near 0). ``dt`` may be a batch (an
    array) broadcasting with the batches of poses and twists.
    """
    out, step = _moving(t, twist, dt)
    out[..., :3, 3] += twist[..., :3] * step
    out[..., :3, :3] = np.matmul(_exp_so3(twist[..., 3:] * step), t[..., :3, :3])
    return out


def pose_integrate_spatial(t: Array, twist: Array, dt: float | Array) -> Array:
    """exp([xi] dt) T: a spatial twist, in [b] at the point of C coinciding with f.

    dT/dt = [xi] T, xi constant in the reference frame: exact in one step.
    """
    out, step = _moving(t, twist, dt)
    r_step, p_step = _exp_se3(twist * step)
    out[..., :3, 3] = _matvec(r_step, t[..., :3, 3]) + p_step
    out[..., :3, :3] = np.matmul(r_step, t[..., :3, :3])
    return out


# --------------------------------------------------------------------------
# Changes of point of velocities and forces.
# --------------------------------------------------------------------------


def velocity_change_point(v: Array, p: Array, w: Array) -> Array:
    """v_e2 = v_e + w x p, with p the position of e2 w.r.t. e (same body)."""
    return v + _cross(w, p)


def twist_change_point(x: Array, p: Array) -> Array:
    """[v + w x p; w]: the twist at e2, with p the position of e2 w.r.t. e."""
    if x.ndim == 1 and p.ndim == 1:
        single: Array = x.copy()
        single[:3] += _cross(x[3:], p)
        return single
    out = _writable(x, 1, p, 1)
    _add_cross(out[..., :3], x[..., 3:], p, 1.0)
    return out


def torque_change_point(t: Array, p: Array, f: Array) -> Array:
    """t_e2 = t_e - p x f, with p the position of e2 w.r.t. e."""
    return t - _cross(p, f)


def wrench_change_point(x: Array, p: Array) -> Array:
    """[f; t - p x f]: the wrench about e2, with p the position of e2 w.r.t. e."""
    if x.ndim == 1 and p.ndim == 1:
        single: Array = x.copy()
        single[3:] -= _cross(p, x[:3])
        return single
    out = _writable(x, 1, p, 1)
    _add_cross(out[..., 3:], p, x[..., :3], -1.0)
    return out


def power(twist: Array, wrench: Array) -> Array:
    """vᵀf + wᵀt: the power of a wrench on a twist at the same point and frame."""
    if twist.ndim == 1 and wrench.ndim == 1:
        return np.asarray(twist.dot(wrench))
    result: Array = np.sum(twist * wrench, axis=-1)
    return result


# --------------------------------------------------------------------------
# Accelerations (shared/design/dynamics.md). w, v: the angular velocity of C
# w.r.t. D and the velocity of e|C w.r.t. D; 6-vectors are [linear; angular].
# --------------------------------------------------------------------------


def angular_acceleration_compose(
    alpha: Array, alpha_other: Array, w_other: Array, w: Array
) -> Array:
    """alpha_C/E = alpha_C/D + alpha_D/E + w_D/E x w_C/D (the derivative taken in E)."""
    return alpha + alpha_other + _cross(w_other, w)


def acceleration_change_point(a: Array, p: Array, w: Array, alpha: Array) -> Array:
    """a_e2 = a_e + alpha x p + w x (w x p), p the position of e2 w.r.t. e (same body)."""
    return a + _cross(alpha, p) + _cross(w, _cross(w, p))


def acceleration_compose(a: Array, a_other: Array, w_other: Array, v: Array) -> Array:
    """a_e|C/E = a_e|C/D + a_e|D/E + 2 w_D/E x v_e|C/D (Coriolis)."""
    return a + a_other + 2.0 * _cross(w_other, v)


def acceleration_inverse(a: Array, w: Array, v: Array) -> Array:
    """a_e|D/C = -a_e|C/D + 2 w_C/D x v_e|C/D: the composition with it is zero."""
    return 2.0 * _cross(w, v) - a


def _motion_cross(x: Array, y: Array) -> Array:
    """[v1; w1] x [v2; w2] = [w1 x v2 + v1 x w2; w1 x w2] (Featherstone's crm)."""
    v1, w1, v2, w2 = x[..., :3], x[..., 3:], y[..., :3], y[..., 3:]
    return np.concatenate((_cross(w1, v2) + _cross(v1, w2), _cross(w1, w2)), axis=-1)


def spatial_acceleration_compose(
    acc: Array, acc_other: Array, twist_other: Array, twist: Array
) -> Array:
    """A_C/E = A_C/D + A_D/E + V_D/E x V_C/D, every twist at the same point."""
    return acc + acc_other + _motion_cross(twist_other, twist)


def spatial_from_classical(a: Array, alpha: Array, twist: Array) -> Array:
    """[a - w x v; alpha] from the classical acceleration, the angular one and [v; w]."""
    linear = a - _cross(twist[..., 3:], twist[..., :3])
    if linear.shape != alpha.shape:
        linear, alpha = np.broadcast_arrays(linear, alpha)
    return np.concatenate((linear, alpha), axis=-1)


def spatial_classical(acc: Array, twist: Array) -> Array:
    """a = a' + w x v: the classical acceleration of the point, given the twist [v; w]."""
    return acc[..., :3] + _cross(twist[..., 3:], twist[..., :3])
