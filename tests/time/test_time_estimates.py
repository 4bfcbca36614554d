"""Estimates: each form of Difference is the exact inverse of one integrate form.

Poses sampled from exact screw motions (a constant body, mixed or spatial twist, by
scipy's expm, independent of geotypes' kernels): the difference in the query's form
gives that twist back, and integrating it over the interval gives the second pose.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from scipy.linalg import expm

from geotypes import (
    AngularVelocityCoord,
    Difference,
    LinearVelocityCoord,
    PoseCoord,
    TemporalRelationGraph,
    TwistCoord,
)
from geotypes.graph._time_errors import TimeError

XI = np.array([0.3, -0.2, 0.5, 0.4, -0.7, 0.9])  # [v; w], rad/s and m/s
T0 = np.array([[0.0, -1.0, 0.0, 1.0], [1.0, 0.0, 0.0, 2.0], [0.0, 0.0, 1.0, 3.0], [0, 0, 0, 1.0]])
STAMPS = np.arange(0, 2 * 10**9 + 1, 10**8, dtype=np.int64)


def hat(xi: Any) -> Any:
    v, w = xi[:3], xi[3:]
    out = np.zeros((4, 4))
    out[:3, :3] = [[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]
    out[:3, 3] = v
    return out


def motion(form: str) -> Any:
    """Poses of Tool w.r.t. World under a constant twist in ``form``, at STAMPS."""
    out = []
    for t in STAMPS * 1e-9:
        if form == "body":
            out.append(T0 @ expm(hat(XI) * t))
        elif form == "spatial":
            out.append(expm(hat(XI) * t) @ T0)
        else:
            pose = np.eye(4)
            pose[:3, :3] = expm(hat(np.r_[0, 0, 0, XI[3:]])[:3, :3] * t) @ T0[:3, :3]
            pose[:3, 3] = T0[:3, 3] + XI[:3] * t
            out.append(pose)
    return np.array(out)


def graph(form: str, law: str = "screw") -> TemporalRelationGraph:
    tg = TemporalRelationGraph()
    tg.add_series(PoseCoord("t", "t", "Tool", "w", "w", "World", "w", motion(form)), STAMPS, law)
    return tg


@pytest.mark.parametrize(
    ("form", "names", "law"),
    [
        ("body", ("t", "Tool", "World", "t"), "screw"),
        ("mixed", ("t", "Tool", "World", "w"), "mixed"),
        ("spatial", ("w", "Tool", "World", "w"), "screw"),
    ],
)
def test_each_form_recovers_its_twist(
    form: str, names: tuple[str, str, str, str], law: str
) -> None:
    tg = graph(form, law)
    interval = 10**8
    at = np.array([5 * 10**8, 10**9, 15 * 10**8 + 10**7])  # sample stamps and between
    got = tg.twist(*names, at=at, estimate=Difference(interval))
    assert np.allclose(np.asarray(got.relation), XI, atol=1e-8)
    assert np.array_equal(got.stamp, at)
    assert got.source is not None
    assert got.source.startswith("finite difference of PoseCoord (pose of (t,[t])|Tool")
    assert f"({form} form)" in got.source
    single = tg.twist(*names, at=10**9, estimate=Difference(interval))
    assert single.stamp == 10**9
    assert f"over [{10**9 - interval // 2}, {10**9 + interval // 2}]" in str(single.source)
    # integrate inverts it: the pose at t1 moved by the estimate over the interval is t2's
    first = tg.pose("t", "t", "Tool", "w", "w", "World", at=10**9 - interval // 2).relation
    second = tg.pose("t", "t", "Tool", "w", "w", "World", at=10**9 + interval // 2).relation
    moved = first.integrate(single.relation, interval * 1e-9)
    assert np.allclose(np.asarray(moved), np.asarray(second), atol=1e-10)


def test_angular_and_linear_velocity_estimates() -> None:
    tg = graph("mixed", "mixed")
    w_world = tg.angular_velocity("Tool", "World", "w", at=10**9, estimate=Difference(10**8))
    assert np.allclose(np.asarray(w_world.relation), XI[3:], atol=1e-9)
    assert isinstance(w_world.relation, AngularVelocityCoord)
    r = np.asarray(tg.pose("t", "t", "Tool", "w", "w", "World", at=10**9).relation)[:3, :3]
    w_body = tg.angular_velocity("Tool", "World", "t", at=10**9, estimate=Difference(10**8))
    assert np.allclose(np.asarray(w_body.relation), r.T @ XI[3:], atol=1e-8)
    v = tg.linear_velocity("t", "Tool", "World", "w", at=10**9, estimate=Difference(10**8))
    assert isinstance(v.relation, LinearVelocityCoord)
    assert np.allclose(np.asarray(v.relation), XI[:3], atol=1e-9)


def test_moving_frame_refused() -> None:
    tg = graph("mixed", "mixed")
    with pytest.raises(TimeError) as caught:
        tg.linear_velocity("t", "Tool", "World", "t", at=10**9, estimate=Difference(10**8))
    error = caught.value
    assert error.code == "geo-time-moving-frame"
    assert error.coord_frame == "t"
    assert error.relation == "position of t|Tool w.r.t. World"
    assert "moving frame" in str(error)


def test_an_estimate_must_be_declared_and_stay_in_the_data() -> None:
    tg = graph("body")
    with pytest.raises(TimeError) as missing:
        tg.twist("t", "Tool", "World", "t", at=10**9)
    assert missing.value.code == "geo-time-estimate"
    assert "twist of Tool w.r.t. World" in str(missing.value.needed)
    assert "estimate=Difference" in str(missing.value)
    with pytest.raises(TimeError) as outside:
        tg.twist("t", "Tool", "World", "t", at=10**7, estimate=Difference(10**8))
    error = outside.value
    assert error.code == "geo-time-estimate"
    assert error.needed == f"[{10**7 - 5 * 10**7}, {10**7 + 5 * 10**7}]"
    assert error.window == (0, 2 * 10**9)
    with pytest.raises(TimeError) as no_form:
        tg.twist("w", "Tool", "World", "t", at=10**9, estimate=Difference(10**8))
    assert no_form.value.code == "geo-time-estimate"
    assert "body twist" in str(no_form.value)


def test_stored_twists_are_preferred() -> None:
    tg = graph("body")
    tg.add_series(TwistCoord("t", "Tool", "World", "t", np.tile(XI * 2, (2, 1))), [0, 2 * 10**9])
    got = tg.twist("t", "Tool", "World", "t", at=10**9, estimate=Difference(10**8))
    assert np.allclose(np.asarray(got.relation), 2 * XI)
    assert got.source is None


@pytest.mark.parametrize("bad", [0, -5, 1.5, True])
def test_difference_interval_is_positive_integer_nanoseconds(bad: Any) -> None:
    with pytest.raises(TimeError) as caught:
        Difference(bad)
    assert caught.value.code == "geo-time-stamp"
    assert caught.value.value == bad


def test_explain_shows_the_estimate() -> None:
    tg = graph("body")
    text = tg.explain("twist", "t", "Tool", "World", "t", at=10**9, estimate=Difference(10**8))
    assert 'estimate: "body" finite difference of the PoseCoord' in text
    assert "interpolation 'screw'" in text
