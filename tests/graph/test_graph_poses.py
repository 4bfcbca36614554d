"""Pose, position and orientation queries against hand-written numpy chains."""

from __future__ import annotations

import numpy as np
import pytest

from geotypes import OrientationCoord, PoseCoord, PositionCoord, RelationGraph
from tests.graph.support import inverse, rotation, transform


@pytest.fixture
def chain() -> tuple[RelationGraph, list[np.ndarray]]:
    """Frames k0 (Base) <- k1 <- k2 <- k3 (each on its own body), poses child w.r.t. parent."""
    rng = np.random.default_rng(1)
    graph = RelationGraph()
    transforms = []
    for k in range(1, 4):
        t = transform(rng)
        transforms.append(t)
        graph.add(
            PoseCoord(
                f"k{k}", f"k{k}", f"B{k}", f"k{k - 1}", f"k{k - 1}", f"B{k - 1}", f"k{k - 1}", t
            )
        )
    return graph, transforms


def test_pose_along_a_chain_is_the_product_of_transforms(chain) -> None:
    graph, (t1, t2, t3) = chain
    got = graph.pose("k3", "k3", "B3", "k0", "k0", "B0")
    assert got.names == ("k3", "k3", "B3", "k0", "k0", "B0", "k0")
    np.testing.assert_allclose(np.asarray(got), t1 @ t2 @ t3, atol=1e-12)


def test_pose_backwards_is_the_inverse(chain) -> None:
    graph, (t1, t2, _) = chain
    got = graph.pose("k0", "k0", "B0", "k2", "k2", "B2")
    np.testing.assert_allclose(np.asarray(got), inverse(t1 @ t2), atol=1e-12)


def test_keywords_are_slot_names(chain) -> None:
    graph, _ = chain
    a = graph.pose("k3", "k3", "B3", "k0", "k0", "B0")
    b = graph.pose(
        point="k3",
        orientation_frame="k3",
        body="B3",
        ref_point="k0",
        ref_orientation_frame="k0",
        ref_body="B0",
    )
    np.testing.assert_array_equal(np.asarray(a), np.asarray(b))


def test_position_and_orientation_from_poses(chain) -> None:
    graph, (t1, t2, t3) = chain
    total = t1 @ t2 @ t3
    position = graph.position("k3", "B3", "k0", "B0", "k0")
    np.testing.assert_allclose(np.asarray(position), total[:3, 3], atol=1e-12)
    # in another coordinate frame: rotate into [k2]
    in_k2 = graph.position("k3", "B3", "k0", "B0", "k2")
    r_k2_in_k0 = (t1 @ t2)[:3, :3]
    np.testing.assert_allclose(np.asarray(in_k2), r_k2_in_k0.T @ total[:3, 3], atol=1e-12)
    orientation = graph.orientation("k3", "B3", "k1", "B1")
    np.testing.assert_allclose(np.asarray(orientation), (t2 @ t3)[:3, :3], atol=1e-12)


def test_pose_from_a_position_and_an_orientation() -> None:
    rng = np.random.default_rng(2)
    r = rotation(rng)
    p = rng.normal(size=3)
    graph = RelationGraph()
    graph.add(PositionCoord("e", "C", "f", "D", "b", p))
    graph.add(OrientationCoord("a", "C", "b", "D", "b", r))
    got = graph.pose("e", "a", "C", "f", "b", "D")
    want = np.eye(4)
    want[:3, :3], want[:3, 3] = r, p
    np.testing.assert_allclose(np.asarray(got), want, atol=1e-12)


def test_batches_run_one_call_per_step(chain) -> None:
    rng = np.random.default_rng(3)
    graph, (t1, _, t3) = chain
    batch = np.stack([transform(rng) for _ in range(5)])
    graph.update(PoseCoord("k2", "k2", "B2", "k1", "k1", "B1", "k1", batch))
    got = graph.pose("k3", "k3", "B3", "k0", "k0", "B0")
    assert got.batch_shape == (5,)
    for i in range(5):
        np.testing.assert_allclose(np.asarray(got[i]), t1 @ batch[i] @ t3, atol=1e-12)


def test_a_long_chain_runs_in_a_loop_with_the_same_numbers() -> None:
    from geotypes.graph._store import LONG_PLAN

    rng = np.random.default_rng(4)
    graph = RelationGraph()
    total = np.eye(4)
    for k in range(1, LONG_PLAN + 10):
        t = transform(rng)
        total = total @ t
        names = (f"k{k}", f"k{k}", f"B{k}", f"k{k - 1}", f"k{k - 1}", f"B{k - 1}", f"k{k - 1}")
        graph.add(PoseCoord(*names, t))
    last = LONG_PLAN + 9
    got = graph.pose(f"k{last}", f"k{last}", f"B{last}", "k0", "k0", "B0")
    np.testing.assert_allclose(np.asarray(got), total, atol=1e-9)
    back = graph.pose("k0", "k0", "B0", f"k{last}", f"k{last}", f"B{last}")
    np.testing.assert_allclose(np.asarray(back), inverse(total), atol=1e-9)
