"""Shared builders of the temporal-graph tests: poses from scipy, a two-body series."""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from geotypes import PoseCoord, TemporalRelationGraph


def poses(rotvecs: Any, positions: Any) -> np.ndarray[Any, Any]:
    """(N, 4, 4) homogeneous transforms from rotation vectors and positions (scipy)."""
    rotvecs = np.atleast_2d(np.asarray(rotvecs, dtype=float))
    positions = np.atleast_2d(np.asarray(positions, dtype=float))
    out = np.tile(np.eye(4), (len(rotvecs), 1, 1))
    out[:, :3, :3] = Rotation.from_rotvec(rotvecs).as_matrix()
    out[:, :3, 3] = positions
    return out


def base_in_map(numbers: Any) -> Any:
    """The pose of the base in the map: (b,[b])|Base w.r.t. (m,[m])|Map."""
    return PoseCoord("b", "b", "Base", "m", "m", "Map", "m", numbers)


def turn_graph(law: str | None = None) -> tuple[TemporalRelationGraph, np.ndarray[Any, Any]]:
    """A 90° turn with 1 m of travel between stamps 0 and 1e9 ns, and a static camera."""
    numbers = poses([[0, 0, 0], [0, 0, np.pi / 2]], [[0, 0, 0], [1, 0, 0]])
    tg = TemporalRelationGraph()
    tg.add_series(base_in_map(numbers), np.array([0, 10**9]), interpolation=law)
    camera = np.eye(4)
    camera[:3, 3] = [0.2, 0.0, 0.5]
    tg.add(PoseCoord("c", "c", "Camera", "b", "b", "Base", "b", camera), source="calibration")
    return tg, numbers
