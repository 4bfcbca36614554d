"""Link accelerations of a URDF robot (dynamics.md), from q, dq and ddq.

Each movable joint's child moves w.r.t. its parent about (or along) an axis fixed
in both: its spatial acceleration at the child's origin, in the child's frame, is
S q'' with S the joint's twist per unit rate (the axis through the child's origin
is fixed in the parent, so no velocity product term); a fixed joint's is zero.
The robot's ``graph(q, dq)`` with these added derives every link's spatial
acceleration w.r.t. the root by the contract's compose, its velocities found by
sub-queries; ``classical(twist)`` of it gives the classical acceleration of the
link's origin.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from geotypes import SpatialAccelerationCoord
from geotypes.urdf._model import FREE_TYPES, UrdfError

if TYPE_CHECKING:
    from geotypes import RelationGraph
    from geotypes.urdf._robot import JointValues, UrdfModel

__all__ = ["accelerations", "joint_accelerations"]


def joint_accelerations(
    model: UrdfModel[Any], q: JointValues, dq: JointValues, ddq: JointValues
) -> dict[str, SpatialAccelerationCoord]:
    """One ``SpatialAccelerationCoord`` per joint: the child w.r.t. the parent, at the
    child's origin, in the child's frame (zero for a fixed joint)."""
    q_array = model.joint_vector(q)
    dq_array = model.joint_vector(dq, label="dq")
    ddq_array = model.joint_vector(ddq, label="ddq")
    if not q_array.shape == dq_array.shape == ddq_array.shape:
        raise UrdfError(
            "q, dq and ddq must have the same shape, given "
            f"{q_array.shape}, {dq_array.shape} and {ddq_array.shape}"
        )
    kinematics = model._kinematics
    rates = kinematics.rates(ddq_array)
    batch = q_array.shape[:-1]
    found: dict[str, SpatialAccelerationCoord] = {}
    for name, joint in model.joints.items():
        if joint.type in FREE_TYPES:
            raise UrdfError(
                f"accelerations: joint {name!r} is {joint.type}; its acceleration is not "
                "given by ddq (use graph() with the joint's accelerations added)"
            )
        c, p = model.prefix + joint.child, model.prefix + joint.parent
        if name in rates:
            numbers = kinematics.joint_twist(joint, rates[name])
        else:
            numbers = np.zeros((*batch, 6))
        found[name] = _spatial(c, c, p, c, numbers)
    return found


def accelerations(
    model: UrdfModel[Any],
    q: JointValues,
    dq: JointValues,
    ddq: JointValues,
    *,
    into: RelationGraph | None = None,
) -> dict[str, SpatialAccelerationCoord]:
    """Each link's spatial acceleration w.r.t. the root, at its origin, in its frame."""
    graph = model.graph(q, dq, into=into)
    for name, acceleration in joint_accelerations(model, q, dq, ddq).items():
        joint = model.joints[name]
        graph.add(
            acceleration,
            source=f"URDF {model.name!r} joint {name!r} ({joint.type}) acceleration",
        )
    root = model.prefix + model.root
    result: dict[str, SpatialAccelerationCoord] = {}
    for link in model.links:
        body = model.prefix + link
        if body != root:
            # graph.spatial_acceleration(body, body, root, body): installed from the kinds
            result[body] = graph._query("spatial_acceleration", (body, body, root, body))
    return result


def _spatial(*args: Any) -> SpatialAccelerationCoord:
    made: SpatialAccelerationCoord = SpatialAccelerationCoord(*args)
    return made
