"""TemporalRelationGraph queries return Stamped[R], R typed from the literal names."""

import numpy as np
from typing_extensions import reveal_type

from geotypes import Difference, Frame, PoseCoord, Stamped, TemporalRelationGraph


def build() -> TemporalRelationGraph:
    tg = TemporalRelationGraph()
    base = PoseCoord("b", "b", "Base", "m", "m", "Map", "m", np.tile(np.eye(4), (2, 1, 1)))
    tg.add_series(base, np.array([0, 10**9]), interpolation="mixed")
    tg.add(PoseCoord("c", "c", "Camera", "b", "b", "Base", "b", np.eye(4)), static=True)
    return tg


def static_types(tg: TemporalRelationGraph, name: str) -> None:
    # N: Revealed type is "geotypes.Stamped[geotypes.PoseCoord[Literal['c'], Literal['c'], Literal['Camera'], Literal['m'], Literal['m'], Literal['Map'], Literal['m']]]"
    reveal_type(tg.pose("c", "c", "Camera", "m", "m", "Map", at=5))
    # N: Revealed type is "geotypes.PoseCoord[Literal['c'], Literal['c'], Literal['Camera'], Literal['m'], Literal['m'], Literal['Map'], Literal['m']]"
    reveal_type(tg.pose("c", "c", "Camera", "m", "m", "Map", at=np.array([1, 2])).relation)
    # N: Revealed type is "geotypes.TwistCoord[Literal['c'], Literal['Camera'], Literal['Map'], Literal['c']]"
    reveal_type(tg.twist("c", "Camera", "Map", "c", at=5, estimate=Difference(10)).relation)
    # N: Revealed type is "geotypes.PositionCoord[Literal['c'], Literal['Camera'], Literal['m'], Literal['Map'], Literal['b']]"
    reveal_type(tg.position("c", "Camera", "m", "Map", "b", at=5).relation)
    # N: Revealed type is "geotypes.OrientationCoord[Literal['c'], Literal['Camera'], Literal['m'], Literal['Map'], Literal['m']]"
    reveal_type(tg.orientation("c", "Camera", "m", "Map", at=5).relation)
    # N: Revealed type is "geotypes.PoseCoord[Any, Literal['c'], Literal['Camera'], Literal['m'], Literal['m'], Literal['Map'], Literal['m']]"
    reveal_type(tg.pose(name, "c", "Camera", "m", "m", "Map", at=5).relation)
    stamp = tg.pose("c", "c", "Camera", "m", "m", "Map", at=5).stamp
    if isinstance(stamp, int):
        print(stamp + 1)
    # E[geo-name]: TemporalRelationGraph.pose: the point must be a non-empty name, given ""
    tg.pose("", "c", "Camera", "m", "m", "Map", at=5)


def correct_queries() -> None:
    tg = build()
    camera = tg.pose("c", "c", "Camera", "m", "m", "Map", at=np.array([0, 5 * 10**8]))
    base = tg.pose("b", "b", "Base", "m", "m", "Map", at=5 * 10**8).relation
    in_base: Stamped[PoseCoord[str, str, str, str, str, str, str]] = tg.pose(
        "c", "c", "Camera", "b", "b", "Base", at=0
    )
    assert in_base.stamp is None
    camera.relation.compose(base.inverse())
    travel = tg.pose("c", "c", "Camera", "m", "m", "Map", at=0, source_at=10, fixed_body="Map")
    travel.relation.position()


def broken_compose_on_relation() -> None:
    tg = build()
    camera = tg.pose("c", "c", "Camera", "b", "b", "Base", at=0).relation
    base = tg.pose("b", "b", "Base", "m", "m", "Map", at=0).relation
    # E[geo-point]: PoseCoord.compose: the point of the argument must equal the reference point of the subject (expected "m", given "c")
    # E[geo-orientation-frame]: PoseCoord.compose: the orientation frame of the argument must equal the reference orientation frame of the subject (expected "m", given "c")
    # E[geo-body]: PoseCoord.compose: the body of the argument must equal the reference body of the subject (expected "Map", given "Camera")
    # N: hint: these operands fit PoseCoord.compose with the subject and the argument swapped
    base.compose(camera)


def static_frames(tg: TemporalRelationGraph) -> None:
    camera = Frame("c", "Camera")
    world = Frame("m", "Map")
    # N: Revealed type is "geotypes.PoseCoord[Literal['c'], Literal['c'], Literal['Camera'], Literal['m'], Literal['m'], Literal['Map'], Literal['m']]"
    reveal_type(tg.pose(camera, world, at=5).relation)
    # N: Revealed type is "geotypes.TwistCoord[Literal['c'], Literal['Camera'], Literal['Map'], Literal['m']]"
    reveal_type(tg.twist(camera, world, coord=world, at=5, estimate=Difference(10)).relation)


def correct_frames() -> None:
    tg = build()
    camera, world = Frame("c", "Camera"), Frame("m", "Map")
    by_frames = tg.pose(camera, world, at=np.array([0, 10]))
    long = tg.pose("c", "c", "Camera", "m", "m", "Map", at=np.array([0, 10]))
    assert by_frames.relation == long.relation
    by_frames.relation.compose(tg.pose(world, Frame("b", "Base"), at=0).relation)
    # latest_common, ready and explain take frames too, as every query does (time.md)
    long_names = ("c", "c", "Camera", "m", "m", "Map")
    assert tg.latest_common("pose", camera, world) == tg.latest_common("pose", *long_names)
    assert tg.latest_common("pose", camera, world) == 10**9
    assert tg.ready("pose", camera, world, at=5)
    assert not tg.ready("pose", camera, world, at=2 * 10**9)
    assert tg.explain("pose", camera, world, at=5) == tg.explain("pose", *long_names, at=5)
    estimated = tg.explain(
        "twist", camera, world, coord=world, at=5 * 10**8, estimate=Difference(10**6)
    )
    assert "finite difference" in estimated
    assert estimated == tg.explain(
        "twist", "c", "Camera", "Map", "m", at=5 * 10**8, estimate=Difference(10**6)
    )
