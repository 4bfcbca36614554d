"""Graph queries by frames are typed exactly as the long queries (every query kind)."""

from typing_extensions import reveal_type

from geotypes import Frame, RelationGraph


def static_every_query(graph: RelationGraph) -> None:
    f = Frame("f", "F")
    r = Frame("r", "R")
    c = Frame("c")
    # N: Revealed type is "geotypes.PositionCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(graph.position("f", "F", "r", "R", "r"))
    # N: Revealed type is "geotypes.PositionCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(graph.position(f, r))
    # N: Revealed type is "geotypes.PositionCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['c']]"
    reveal_type(graph.position("f", "F", "r", "R", "c"))
    # N: Revealed type is "geotypes.PositionCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['c']]"
    reveal_type(graph.position(f, r, coord=c))
    # N: Revealed type is "geotypes.OrientationCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(graph.orientation("f", "F", "r", "R"))
    # N: Revealed type is "geotypes.OrientationCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(graph.orientation(f, r))
    # N: Revealed type is "geotypes.PoseCoord[Literal['f'], Literal['f'], Literal['F'], Literal['r'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(graph.pose("f", "f", "F", "r", "r", "R"))
    # N: Revealed type is "geotypes.PoseCoord[Literal['f'], Literal['f'], Literal['F'], Literal['r'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(graph.pose(f, r))
    # N: Revealed type is "geotypes.LinearVelocityCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.linear_velocity("f", "F", "R", "c"))
    # N: Revealed type is "geotypes.LinearVelocityCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.linear_velocity(f, r, coord=c))
    # N: Revealed type is "geotypes.AngularVelocityCoord[Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.angular_velocity("F", "R", "c"))
    # N: Revealed type is "geotypes.AngularVelocityCoord[Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.angular_velocity(f, r, coord=c))
    # N: Revealed type is "geotypes.TwistCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.twist("f", "F", "R", "c"))
    # N: Revealed type is "geotypes.TwistCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.twist(f, r, coord=c))
    # N: Revealed type is "geotypes.ForceCoord[Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.force("F", "R", "c"))
    # N: Revealed type is "geotypes.ForceCoord[Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.force(f, r, coord=c))
    # N: Revealed type is "geotypes.TorqueCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.torque("f", "F", "R", "c"))
    # N: Revealed type is "geotypes.TorqueCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.torque(f, r, coord=c))
    # N: Revealed type is "geotypes.WrenchCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.wrench("f", "F", "R", "c"))
    # N: Revealed type is "geotypes.WrenchCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(graph.wrench(f, r, coord=c))
