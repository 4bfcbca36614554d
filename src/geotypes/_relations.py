"""The eighteen relation classes; their constructors and operations come from the table.

Each semantic relation (coordinate-free, names only) has a coordinate twin
``...Coord`` that adds the coordinate frame [coord_frame] and numbers. The
methods of every class are the rows of ``rules.operations_of(<class name>)``,
installed at the bottom of this module.
"""

from __future__ import annotations

from collections.abc import Callable

from geotypes import _kernels, _validate
from geotypes._relation import CoordRelation, Relation, install_operations

__all__ = [
    "AngularVelocity",
    "AngularVelocityCoord",
    "Force",
    "ForceCoord",
    "LinearVelocity",
    "LinearVelocityCoord",
    "Orientation",
    "OrientationCoord",
    "Pose",
    "PoseCoord",
    "Position",
    "PositionCoord",
    "Torque",
    "TorqueCoord",
    "Twist",
    "TwistCoord",
    "Wrench",
    "WrenchCoord",
]


class Position(Relation):
    """The position of point e|C w.r.t. point f|D.

    ``Position(point, body, ref_point, ref_body)``.
    """

    __slots__ = ()


class PositionCoord(CoordRelation):
    """The position of e|C w.r.t. f|D in coordinate frame [r].

    ``PositionCoord(point, body, ref_point, ref_body, coord_frame, numbers)``;
    numbers: the 3-vector p = x_e - x_f, expressed in [r].
    """

    __slots__ = ()


class Orientation(Relation):
    """The orientation of frame [a]|C w.r.t. frame [b]|D.

    ``Orientation(orientation_frame, body, ref_orientation_frame, ref_body)``.
    """

    __slots__ = ()


class OrientationCoord(CoordRelation):
    """The orientation of [a]|C w.r.t. [b]|D, expressed in [b] (pinned).

    ``OrientationCoord(orientation_frame, body, ref_orientation_frame, ref_body,
    coord_frame, numbers)`` with ``coord_frame == ref_orientation_frame``;
    numbers: the 3x3 rotation matrix ᵇR_a whose columns are the axes of [a] in [b].
    """

    __slots__ = ()


class Pose(Relation):
    """The pose of frame (e, [a])|C w.r.t. frame (f, [b])|D.

    ``Pose(point, orientation_frame, body, ref_point, ref_orientation_frame, ref_body)``.
    """

    __slots__ = ()


class PoseCoord(CoordRelation):
    """The pose of (e, [a])|C w.r.t. (f, [b])|D, expressed in [b] (pinned).

    ``PoseCoord(point, orientation_frame, body, ref_point, ref_orientation_frame,
    ref_body, coord_frame, numbers)`` with ``coord_frame == ref_orientation_frame``;
    numbers: the 4x4 homogeneous transform ᵇT_a = [R p; 0 1], R = ᵇR_a and p the
    position of e w.r.t. f in [b]. ``PoseCoord.from_rotation_translation`` takes R
    and p apart.
    """

    __slots__ = ()

    @classmethod
    def from_rotation_translation(
        cls,
        point: str,
        orientation_frame: str,
        body: str,
        ref_point: str,
        ref_orientation_frame: str,
        ref_body: str,
        coord_frame: str,
        rotation: object,
        translation: object,
    ) -> PoseCoord:
        """The pose with numbers [rotation translation; 0 0 0 1] (3x3 R and 3-vector p)."""
        label = f"{cls.__name__}.from_rotation_translation"
        r = _validate.check_array(label, "rotation", (3, 3), rotation)
        p = _validate.check_array(label, "translation", (3,), translation)
        build: Callable[..., PoseCoord] = cls  # the constructor is generated from the table
        return build(
            point,
            orientation_frame,
            body,
            ref_point,
            ref_orientation_frame,
            ref_body,
            coord_frame,
            _kernels.pose_from_parts(p, r),
        )


class LinearVelocity(Relation):
    """The linear velocity of point e|C w.r.t. body D: ``LinearVelocity(point, body, ref_body)``."""

    __slots__ = ()


class LinearVelocityCoord(CoordRelation):
    """The linear velocity of e|C w.r.t. D in [r].

    ``LinearVelocityCoord(point, body, ref_body, coord_frame, numbers)``; numbers:
    the 3-vector v (the time derivative of the position of e|C w.r.t. any point
    of D, seen from D), expressed in [r].
    """

    __slots__ = ()


class AngularVelocity(Relation):
    """The angular velocity of body C w.r.t. body D: ``AngularVelocity(body, ref_body)``."""

    __slots__ = ()


class AngularVelocityCoord(CoordRelation):
    """The angular velocity of C w.r.t. D in [r].

    ``AngularVelocityCoord(body, ref_body, coord_frame, numbers)``; numbers: the
    3-vector w, expressed in [r].
    """

    __slots__ = ()


class Twist(Relation):
    """The twist of body C w.r.t. body D, velocity reference point e|C.

    ``Twist(point, body, ref_body)``.
    """

    __slots__ = ()


class TwistCoord(CoordRelation):
    """The twist of C w.r.t. D at e|C, in [r].

    ``TwistCoord(point, body, ref_body, coord_frame, numbers)`` with numbers the
    6-vector [v; w] (linear velocity of e|C first, then angular velocity of C,
    both w.r.t. D and in [r]), or ``TwistCoord(point, body, ref_body, coord_frame,
    linear=v, angular=w)`` with two 3-vectors.
    """

    __slots__ = ()


class Force(Relation):
    """The force on body C applied by body D: ``Force(body, ref_body)``."""

    __slots__ = ()


class ForceCoord(CoordRelation):
    """The force on C applied by D in [r].

    ``ForceCoord(body, ref_body, coord_frame, numbers)``; numbers: the 3-vector f
    in [r].
    """

    __slots__ = ()


class Torque(Relation):
    """The torque about point e|C on body C applied by body D: ``Torque(point, body, ref_body)``."""

    __slots__ = ()


class TorqueCoord(CoordRelation):
    """The torque about e|C on C applied by D in [r].

    ``TorqueCoord(point, body, ref_body, coord_frame, numbers)``; numbers: the
    3-vector t in [r].
    """

    __slots__ = ()


class Wrench(Relation):
    """The wrench on body C applied by body D, reference point e|C.

    ``Wrench(point, body, ref_body)``.
    """

    __slots__ = ()


class WrenchCoord(CoordRelation):
    """The wrench on C applied by D about e|C, in [r].

    ``WrenchCoord(point, body, ref_body, coord_frame, numbers)`` with numbers the
    6-vector [f; t] (force first, then the torque about e|C, both in [r]), or
    ``WrenchCoord(point, body, ref_body, coord_frame, force=f, torque=t)`` with
    two 3-vectors.
    """

    __slots__ = ()


install_operations({cls.__name__: cls for cls in (globals()[name] for name in __all__)})
