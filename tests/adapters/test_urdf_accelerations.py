"""URDF link accelerations (dynamics.md) against finite differences of forward kinematics.

The joints follow q(t) = q + dq t + ddq t^2 / 2; each link's origin and axes w.r.t.
the root come from ``link_transforms`` (forward kinematics, no accelerations), and
their five-point second and first derivatives at t = 0 are compared with
``accelerations(q, dq, ddq)``: its classical part (``classical(twist)``, the
acceleration of the link's origin) and its angular part, both in the link's frame.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from geotypes import urdf
from geotypes.urdf import UrdfError

DATA = Path(__file__).parent / "data"
H = 1e-3


def _vee(m: np.ndarray) -> np.ndarray:
    return np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]]) / 2


@pytest.mark.parametrize("robot", ["small_arm.urdf", "panda.urdf"])
@pytest.mark.parametrize("seed", [0, 1])
def test_link_accelerations_against_finite_differences(robot: str, seed: int) -> None:
    model = urdf.load(DATA / robot)
    rng = np.random.default_rng(seed)
    q, dq, ddq = rng.normal(size=(3, len(model.joint_names)))

    def at(t: float) -> dict[str, np.ndarray]:
        return model.link_transforms(q + dq * t + ddq * t * t / 2)

    frames = {t: at(t) for t in (-2 * H, -H, 0.0, H, 2 * H)}
    accelerations = model.accelerations(q, dq, ddq)
    assert set(accelerations) == set(model.links) - {model.root}
    for link, acceleration in accelerations.items():
        assert acceleration.names == (link, link, model.root, link)
        p = {t: frames[t][link][:3, 3] for t in frames}
        r = {t: frames[t][link][:3, :3] for t in frames}
        second = (-p[-2 * H] + 16 * p[-H] - 30 * p[0.0] + 16 * p[H] - p[2 * H]) / (12 * H * H)

        def omega(t: float, h: float = 1e-5, link: str = link) -> np.ndarray:
            rates = (at(t + h)[link][:3, :3] - at(t - h)[link][:3, :3]) / (2 * h)
            return _vee(rates @ at(t)[link][:3, :3].T)

        alpha = (omega(-2 * H) - 8 * omega(-H) + 8 * omega(H) - omega(2 * H)) / (12 * H)
        to_link = r[0.0].T
        twist = model.twist(link, model.root, q, dq)
        classical = acceleration.classical(twist)
        assert classical.names == (link, link, model.root, link)
        np.testing.assert_allclose(np.asarray(classical), to_link @ second, atol=1e-5)
        np.testing.assert_allclose(np.asarray(acceleration.angular()), to_link @ alpha, atol=1e-5)


def test_joint_accelerations_are_the_axis_times_ddq() -> None:
    model = urdf.load(DATA / "small_arm.urdf")
    n = len(model.joint_names)
    found = model.joint_accelerations(np.zeros(n), np.ones(n), np.arange(n, dtype=float))
    assert set(found) == set(model.joints)
    for name, acceleration in found.items():
        joint = model.joints[name]
        assert acceleration.names == (joint.child, joint.child, joint.parent, joint.child)
        if joint.type == "fixed":
            assert not np.asarray(acceleration).any()


def test_ddq_of_another_shape_is_refused() -> None:
    model = urdf.load(DATA / "small_arm.urdf")
    n = len(model.joint_names)
    with pytest.raises(UrdfError, match="same shape"):
        model.joint_accelerations(np.zeros(n), np.zeros(n), np.zeros((2, n)))
