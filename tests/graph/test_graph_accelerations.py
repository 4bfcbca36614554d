"""RelationGraph derives accelerations along paths of bodies (dynamics.md).

The stored relations come from ``runtime_support.World``, an independent model of
instantaneous motion (bodies with velocities and accelerations w.r.t. the world):
each derived acceleration must equal the world's own, each compose step finds its
velocities by sub-queries, a missing velocity is ``geo-graph-missing`` naming it,
and ``explain()`` writes every step.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from geotypes import RelationGraph, SemanticError
from tests.runtime.runtime_support import World


def graph_of(world: World, *relations: tuple[str, tuple[str, ...]]) -> RelationGraph:
    graph = RelationGraph()
    for kind, names in relations:
        graph.add(world.make(kind, names))
    return graph


def expect(world: World, relation: Any) -> None:
    assert np.allclose(
        np.asarray(relation), world.numbers(type(relation).__name__, relation.names), atol=1e-10
    )


VELOCITIES = (
    ("AngularVelocityCoord", ("C", "D", "w")),
    ("AngularVelocityCoord", ("E", "D", "w")),  # D w.r.t. E: by its inverse
    ("LinearVelocityCoord", ("e", "C", "D", "w")),
    ("LinearVelocityCoord", ("e", "D", "E", "w")),
)


def test_angular_acceleration_along_three_bodies() -> None:
    world = World(1)
    graph = graph_of(
        world,
        ("AngularAccelerationCoord", ("C", "D", "w")),
        ("AngularAccelerationCoord", ("E", "D", "w")),  # stored the other way round
        ("AngularAccelerationCoord", ("E", "F", "w")),
        ("AngularVelocityCoord", ("C", "D", "w")),
        ("AngularVelocityCoord", ("D", "E", "w")),
        ("AngularVelocityCoord", ("E", "F", "w")),
    )
    derived = graph.angular_acceleration("C", "F", "w")
    assert derived.names == ("C", "F", "w")
    expect(world, derived)
    expect(world, graph.angular_acceleration("F", "C", "w"))


def test_classical_acceleration_composes_with_the_coriolis_term() -> None:
    world = World(2)
    graph = graph_of(
        world,
        ("LinearAccelerationCoord", ("e", "C", "D", "w")),
        ("LinearAccelerationCoord", ("e", "D", "E", "w")),
        *VELOCITIES,
    )
    derived = graph.linear_acceleration("e", "C", "E", "w")
    assert derived.names == ("e", "C", "E", "w")
    expect(world, derived)
    text = graph.explain("linear_acceleration", "e", "C", "E", "w")
    assert ".compose(" in text
    assert "LinearVelocityCoord(" in text


def test_classical_acceleration_inverted_and_moved_to_another_point() -> None:
    world = World(3)
    graph = graph_of(
        world,
        ("LinearAccelerationCoord", ("p", "C", "D", "w")),  # at p, asked at e
        ("PositionCoord", ("e", "C", "p", "C", "w")),
        ("AngularAccelerationCoord", ("C", "D", "w")),
        ("AngularVelocityCoord", ("C", "D", "w")),
        ("LinearVelocityCoord", ("e", "C", "D", "w")),
    )
    expect(world, graph.linear_acceleration("e", "C", "D", "w"))
    inverse = graph.linear_acceleration("e", "D", "C", "w")  # inverse(W, L): Coriolis
    assert inverse.names == ("e", "D", "C", "w")
    expect(world, inverse)


def test_spatial_acceleration_along_bodies_and_from_classical() -> None:
    world = World(4)
    graph = graph_of(
        world,
        ("SpatialAccelerationCoord", ("e", "C", "D", "w")),
        ("LinearAccelerationCoord", ("e", "D", "E", "w")),  # converted: from_classical
        ("AngularAccelerationCoord", ("D", "E", "w")),
        ("TwistCoord", ("e", "C", "D", "w")),
        ("TwistCoord", ("e", "D", "E", "w")),
    )
    derived = graph.spatial_acceleration("e", "C", "E", "w")
    assert derived.names == ("e", "C", "E", "w")
    expect(world, derived)
    # and the classical acceleration from the spatial one: classical(V)
    expect(world, graph.linear_acceleration("e", "C", "D", "w"))
    expect(world, graph.angular_acceleration("C", "E", "w"))


def test_accelerations_in_another_coordinate_frame() -> None:
    world = World(5)
    graph = graph_of(
        world,
        ("AngularAccelerationCoord", ("C", "D", "a")),
        ("AngularAccelerationCoord", ("D", "E", "b")),
        ("AngularVelocityCoord", ("C", "D", "b")),
        ("AngularVelocityCoord", ("D", "E", "b")),
        ("OrientationCoord", ("a", "D", "b", "E", "b")),
    )
    expect(world, graph.angular_acceleration("C", "E", "b"))


def test_a_missing_velocity_is_named_with_its_semantics() -> None:
    world = World(6)
    graph = graph_of(
        world,
        ("LinearAccelerationCoord", ("e", "C", "D", "w")),
        ("LinearAccelerationCoord", ("e", "D", "E", "w")),
        ("AngularVelocityCoord", ("D", "E", "w")),
    )
    with pytest.raises(SemanticError) as error:
        graph.linear_acceleration("e", "C", "E", "w")
    assert error.value.code == "geo-graph-missing"
    assert str(error.value) == (
        "RelationGraph.linear_acceleration: LinearAccelerationCoord.compose needs the "
        "LinearVelocityCoord (linear velocity of e|C w.r.t. D, in coordinate frame [w]), "
        "which the graph cannot derive"
    )


def test_no_path_of_accelerations_is_disconnected() -> None:
    world = World(7)
    graph = graph_of(
        world,
        ("AngularAccelerationCoord", ("C", "D", "w")),
        ("AngularAccelerationCoord", ("E", "F", "w")),
    )
    with pytest.raises(SemanticError) as error:
        graph.angular_acceleration("C", "F", "w")
    assert error.value.code == "geo-graph-disconnected"


def test_semantic_graph_plans_accelerations() -> None:
    from geotypes import AngularAcceleration, AngularVelocity

    graph = RelationGraph()
    graph.add(AngularAcceleration("C", "D"))
    graph.add(AngularAcceleration("D", "E"))
    graph.add(AngularVelocity("C", "D"))
    graph.add(AngularVelocity("D", "E"))
    assert graph.derivable("angular_acceleration", "C", "E")
    assert "compose" in graph.explain("angular_acceleration", "C", "E")


def test_gravity_and_specific_force_are_stored_drawn_and_saved() -> None:
    world = World(8)
    graph = graph_of(
        world,
        ("GravityCoord", ("W", "w")),
        ("SpecificForceCoord", ("imu", "B", "W", "w")),
        ("LinearAccelerationCoord", ("imu", "B", "W", "w")),
    )
    assert "gravity in [w]" in graph.to_mermaid()
    assert "GravityCoord" in graph.describe()
    again = RelationGraph.from_dict(graph.to_dict())
    assert len(again) == 3
    with pytest.raises(SemanticError) as error:
        graph.add(world.make("GravityCoord", ("W", "w")))
    assert error.value.code == "geo-graph-duplicate"
    # a classical acceleration and its inverse are one relation: the second is refused
    with pytest.raises(SemanticError) as error:
        graph.add(world.make("LinearAccelerationCoord", ("imu", "W", "B", "w")))
    assert error.value.code == "geo-graph-duplicate"
