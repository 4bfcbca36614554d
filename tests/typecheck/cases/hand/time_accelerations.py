"""TemporalRelationGraph acceleration queries (stored, or a declared difference of twists)
return Stamped[R], R typed from the literal names; a slip on .relation is reported."""

import numpy as np
from typing_extensions import reveal_type

from geotypes import Difference, Frame, TemporalRelationGraph, TwistCoord


def build() -> TemporalRelationGraph:
    tg = TemporalRelationGraph()
    tg.attach("Tool", points=["t"], orientation_frames=["t"])
    tg.attach("World", points=["w"], orientation_frames=["w"])
    twist = TwistCoord("t", "Tool", "World", "t", np.zeros((2, 6)))
    tg.add_series(twist, np.array([0, 10**9]))
    return tg


def static_types(tg: TemporalRelationGraph) -> None:
    d = Difference(10**6)
    # N: Revealed type is "geotypes.Stamped[geotypes.SpatialAccelerationCoord[Literal['t'], Literal['Tool'], Literal['World'], Literal['t']]]"
    reveal_type(tg.spatial_acceleration("t", "Tool", "World", "t", at=5, estimate=d))
    # N: Revealed type is "geotypes.LinearAccelerationCoord[Literal['t'], Literal['Tool'], Literal['World'], Literal['w']]"
    reveal_type(tg.linear_acceleration("t", "Tool", "World", "w", at=5, estimate=d).relation)
    # N: Revealed type is "geotypes.AngularAccelerationCoord[Literal['Tool'], Literal['World'], Literal['w']]"
    reveal_type(tg.angular_acceleration("Tool", "World", "w", at=np.array([5]), estimate=d).relation)
    # N: Revealed type is "geotypes.AngularAccelerationCoord[Literal['Tool'], Literal['World'], Literal['w']]"
    reveal_type(tg.angular_acceleration("Tool", "World", "w", at=5).relation)
    tool, world = Frame("t", "Tool"), Frame("w", "World")
    # N: Revealed type is "geotypes.SpatialAccelerationCoord[Literal['t'], Literal['Tool'], Literal['World'], Literal['t']]"
    reveal_type(tg.spatial_acceleration(tool, world, coord=tool, at=5, estimate=d).relation)


def correct_queries() -> None:
    tg = build()
    d = Difference(10**6)
    acceleration = tg.spatial_acceleration("t", "Tool", "World", "t", at=5 * 10**8, estimate=d)
    twist = tg.twist("t", "Tool", "World", "t", at=5 * 10**8).relation
    acceleration.relation.classical(twist)
    acceleration.relation.angular()
    assert acceleration.source is not None


def broken_classical_with_another_twist() -> None:
    tg = build()
    d = Difference(10**6)
    at = 5 * 10**8
    acceleration = tg.spatial_acceleration("t", "Tool", "World", "t", at=at, estimate=d).relation
    twist = TwistCoord("w", "Tool", "World", "w", np.zeros(6))  # another point and frame
    # E[geo-point]: SpatialAccelerationCoord.classical: the point of the argument must equal the point of the subject (expected "t", given "w")
    # E[geo-coord-frame]: SpatialAccelerationCoord.classical: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "t", given "w")
    acceleration.classical(twist)
