"""RelationGraph's acceleration queries are typed from their literal names, like the others.

Static only: the graphs are empty (the runtime derivations: tests/graph).
"""

from typing_extensions import reveal_type

from geotypes import AngularVelocityCoord, GravityCoord, RelationGraph


def static_queries() -> None:
    g = RelationGraph()
    # N: Revealed type is "geotypes.AngularAccelerationCoord[Literal['C'], Literal['E'], Literal['w']]"
    reveal_type(g.angular_acceleration("C", "E", "w"))
    # N: Revealed type is "geotypes.LinearAccelerationCoord[Literal['imu'], Literal['Base'], Literal['World'], Literal['w']]"
    reveal_type(g.linear_acceleration("imu", "Base", "World", "w"))
    # N: Revealed type is "geotypes.SpatialAccelerationCoord[Literal['e'], Literal['C'], Literal['E'], Literal['w']]"
    reveal_type(g.spatial_acceleration(point="e", body="C", ref_body="E", coord_frame="w"))


def static_a_query_result_used_in_the_wrong_frame() -> None:
    g = RelationGraph()
    a = g.linear_acceleration("imu", "Base", "World", "base")
    # E[geo-coord-frame]: LinearAccelerationCoord.specific_force: the coordinate frame of the subject must equal the coordinate frame of the argument (expected "world", given "base")
    a.specific_force(GravityCoord("World", "world", [0.0, 0.0, -9.81]))
    alpha = g.angular_acceleration("C", "D", "w")
    alpha.compose(
        g.angular_acceleration("D", "E", "w"),
        AngularVelocityCoord("D", "E", "w", [0.0, 0.0, 1.0]),
        # E[geo-body]: AngularAccelerationCoord.compose: the reference body of the argument 'angular_velocity' must equal the reference body of the subject (expected "D", given "E")
        AngularVelocityCoord("C", "E", "w", [0.0, 0.0, 1.0]),
    )
