"""The relation classes; their constructors and operations come from the table.

Each semantic relation (coordinate-free, names only) has a coordinate twin
``...Coord`` that adds the coordinate frame [coord_frame] and numbers. The
methods of every class are the rows of ``rules.operations_of(<class name>)``,
installed at the bottom of this module.

Orientations and poses can also be built from, and read back as, the rotation
representations of ``REPRESENTATIONS`` (quaternions in either component order,
Euler angles, roll-pitch-yaw, axis-angle, rotation vectors): each row gives
``OrientationCoord.from_<name>`` / ``as_<name>`` and
``PoseCoord.from_<name>_translation`` / ``as_<name>_translation``, whose names
(or required ``axes=`` and ``kind=`` keywords) state the convention. The maths
is in ``_conventions``; ``tools/generate.py`` writes their typed signatures
from the same rows.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from geotypes import _conventions, _kernels, _scipy, _validate
from geotypes._relation import (
    CoordRelation,
    Relation,
    _init,
    _readable,
    check_broadcast,
    install_operations,
)

__all__ = [
    "REPRESENTATIONS",
    "AngularAcceleration",
    "AngularAccelerationCoord",
    "AngularVelocity",
    "AngularVelocityCoord",
    "Force",
    "ForceCoord",
    "Gravity",
    "GravityCoord",
    "LinearAcceleration",
    "LinearAccelerationCoord",
    "LinearVelocity",
    "LinearVelocityCoord",
    "Orientation",
    "OrientationCoord",
    "Pose",
    "PoseCoord",
    "Position",
    "PositionCoord",
    "SpatialAcceleration",
    "SpatialAccelerationCoord",
    "SpecificForce",
    "SpecificForceCoord",
    "Torque",
    "TorqueCoord",
    "Twist",
    "TwistCoord",
    "Wrench",
    "WrenchCoord",
    "nearest_rotation_matrix",
]

Array = NDArray[np.float64]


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
        """The pose with numbers [rotation translation; 0 0 0 1] (3x3 R and 3-vector p).

        Batches of either or both broadcast: (N, 3, 3) and (3,) give N poses.
        """
        label = f"{cls.__name__}.from_rotation_translation"
        r = _validate.check_array(label, "rotation", (3, 3), rotation, batch=True)
        p = _validate.check_array(label, "translation", (3,), translation, batch=True)
        check_broadcast(label, {"rotation": r, "translation": p}, 2, 1)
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

    def as_matrix(self) -> Array:
        """The homogeneous transform [R p; 0 1], (..., 4, 4): a new, writable array."""
        return np.array(_readable(self))

    def as_rotation_translation(self) -> tuple[Array, Array]:
        """(R, p): the rotation matrix (..., 3, 3) and translation (..., 3), new arrays."""
        numbers = _readable(self)
        return np.array(numbers[..., :3, :3]), np.array(numbers[..., :3, 3])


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


class AngularAcceleration(Relation):
    """The angular acceleration of body C w.r.t. body D: ``AngularAcceleration(body, ref_body)``."""

    __slots__ = ()


class AngularAccelerationCoord(CoordRelation):
    """The angular acceleration of C w.r.t. D in [r].

    ``AngularAccelerationCoord(body, ref_body, coord_frame, numbers)``; numbers: the
    3-vector alpha = d/dt w_C/D, expressed in [r].
    """

    __slots__ = ()


class LinearAcceleration(Relation):
    """The classical acceleration of the material point e|C w.r.t. body D.

    ``LinearAcceleration(point, body, ref_body)``.
    """

    __slots__ = ()


class LinearAccelerationCoord(CoordRelation):
    """The classical acceleration of e|C w.r.t. D in [r].

    ``LinearAccelerationCoord(point, body, ref_body, coord_frame, numbers)``; numbers:
    the 3-vector a, the second derivative in D of the position of e|C, in [r]. Its
    inverse needs the velocities (the Coriolis term): ``inverse(w, v)``.
    """

    __slots__ = ()


class SpatialAcceleration(Relation):
    """The spatial acceleration of body C w.r.t. body D, reference point e|C.

    ``SpatialAcceleration(point, body, ref_body)``.
    """

    __slots__ = ()


class SpatialAccelerationCoord(CoordRelation):
    """The spatial acceleration of C w.r.t. D at e|C, in [r] (Featherstone's).

    ``SpatialAccelerationCoord(point, body, ref_body, coord_frame, numbers)`` with
    numbers the 6-vector [a'; alpha], a' = a_e - w x v_e: not the acceleration of a
    point (``classical(twist)`` gives that; ``from_classical`` builds one).
    """

    __slots__ = ()


class SpecificForce(Relation):
    """The specific force at e|C w.r.t. the inertial body W.

    ``SpecificForce(point, body, ref_body)``.
    """

    __slots__ = ()


class SpecificForceCoord(CoordRelation):
    """The specific force at e|C w.r.t. W in [r]: what an accelerometer reads.

    ``SpecificForceCoord(point, body, ref_body, coord_frame, numbers)``; numbers: the
    3-vector f = a - g (REP 145: at rest, z up, +9.81 along z).
    """

    __slots__ = ()


class Gravity(Relation):
    """The gravity of the inertial body W: ``Gravity(ref_body)``."""

    __slots__ = ()


class GravityCoord(CoordRelation):
    """The gravity of W in [r]: ``GravityCoord(ref_body, coord_frame, numbers)``.

    numbers: the 3-vector g, e.g. [0, 0, -9.81] in an ENU world frame.
    """

    __slots__ = ()


def _orientation_as_matrix(self: CoordRelation) -> Array:
    """The rotation matrix R, (..., 3, 3): a new, writable array."""
    return np.array(_readable(self))


# --------------------------------------------------------------------------
# Rotation representations.
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Representation:
    """A representation of rotations: its parameters, conventions and conversions.

    ``params`` are the numbers it is made of, each ``(name, shape of one)``;
    ``conventions`` the required keyword-only arguments that state the rest of
    the convention (Euler angles: ``axes`` and ``kind``). A representation that
    is another library's object (``foreign``, its type as the stubs name it)
    has ``accept(label, value)`` turn it into the numbers of ``params``.
    """

    name: str
    params: tuple[tuple[str, tuple[int, ...]], ...]
    conventions: tuple[str, ...]
    to_matrix: Callable[..., Array]
    from_matrix: Callable[..., Any]
    doc: str
    accept: Callable[[str, object], object] | None = None
    foreign: str | None = None


#: Every representation other than the matrix, in the order of the docs.
REPRESENTATIONS: tuple[Representation, ...] = (
    Representation(
        "quaternion_wxyz",
        (("quaternion", (4,)),),
        (),
        _conventions.matrix_from_quaternion_wxyz,
        _conventions.quaternion_wxyz_from_matrix,
        "a unit quaternion [w, x, y, z] (scalar first; Hamilton product, active rotation; "
        "normalised on the way in, w >= 0 on the way out)",
    ),
    Representation(
        "quaternion_xyzw",
        (("quaternion", (4,)),),
        (),
        _conventions.matrix_from_quaternion_xyzw,
        _conventions.quaternion_xyzw_from_matrix,
        "a unit quaternion [x, y, z, w] (scalar last, as scipy and ROS; Hamilton product, "
        "active rotation; normalised on the way in, w >= 0 on the way out)",
    ),
    Representation(
        "euler",
        (("angles", (3,)),),
        ("axes", "kind"),
        _conventions.matrix_from_euler,
        _conventions.euler_from_matrix,
        "Euler angles in radians, in the order of axes= (e.g. 'zyx'), kind='intrinsic' "
        "(about the moving axes) or 'extrinsic' (about the fixed axes)",
    ),
    Representation(
        "rpy",
        (("rpy", (3,)),),
        (),
        _conventions.matrix_from_rpy,
        _conventions.rpy_from_matrix,
        "roll-pitch-yaw [roll, pitch, yaw] in radians: R = Rz(yaw) Ry(pitch) Rx(roll) "
        "(extrinsic 'xyz', REP 103)",
    ),
    Representation(
        "axis_angle",
        (("axis", (3,)), ("angle", ())),
        (),
        _conventions.matrix_from_axis_angle,
        _conventions.axis_angle_from_matrix,
        "an axis (normalised on the way in) and an angle in radians, right-hand rule "
        "(angle in [0, pi] on the way out)",
    ),
    Representation(
        "rotation_vector",
        (("rotation_vector", (3,)),),
        (),
        _conventions.matrix_from_rotation_vector,
        _conventions.rotation_vector_from_matrix,
        "a rotation vector axis * angle, angle in radians (in [0, pi] on the way out)",
    ),
    Representation(
        "scipy",
        (("rotation", (3, 3)),),
        (),
        _scipy.as_given,
        _scipy.rotation_from_matrix,
        "a scipy.spatial.transform.Rotation (active, by its matrix: no quaternion order or "
        "Euler case to get wrong; one Rotation of N holds a batch; needs scipy)",
        accept=_scipy.matrix_of_rotation,
        foreign="Rotation",
    ),
)


def _from_representation(
    cls: type[CoordRelation],
    rep: Representation,
    label: str,
    names: tuple[object, ...],
    values: tuple[object, ...],
    conventions: Mapping[str, object],
    translation: object = None,
) -> CoordRelation:
    """An orientation or pose from the numbers of a representation (and a translation)."""
    result: CoordRelation = object.__new__(cls)
    _init(result, names)  # names and the pinned coordinate frame first
    accept = rep.accept
    arrays = [
        _validate.check_array(
            label, param, shape, value if accept is None else accept(label, value), batch=True
        )
        for (param, shape), value in zip(rep.params, values, strict=True)
    ]
    given = {param: array for (param, _), array in zip(rep.params, arrays, strict=True)}
    cores = [len(shape) for _, shape in rep.params]
    if translation is not None:
        given["translation"] = _validate.check_array(
            label, "translation", (3,), translation, batch=True
        )
        cores.append(1)
    check_broadcast(label, given, *cores)
    extra: tuple[str, ...] = ()
    if conventions:
        extra = _conventions.check_euler_convention(label, conventions["axes"], conventions["kind"])
    try:
        matrix = rep.to_matrix(*arrays, *extra)
    except ValueError as error:  # a zero quaternion or axis
        raise ValueError(f"{label}: {error}") from None
    if translation is not None:
        matrix = _kernels.pose_from_parts(given["translation"], matrix)
    matrix.flags.writeable = False
    # a proper rotation by construction: no second validation
    CoordRelation.__dict__["_numbers"].__set__(result, matrix)
    return result


def _as_representation(
    self: CoordRelation, rep: Representation, label: str, conventions: Mapping[str, object]
) -> Any:
    """The representation of an orientation's (or a pose's) rotation."""
    numbers = _readable(self)
    pose = numbers.shape[-1] == 4
    rotation = numbers[..., :3, :3] if pose else numbers
    extra: tuple[str, ...] = ()
    if conventions:
        extra = _conventions.check_euler_convention(label, conventions["axes"], conventions["kind"])
    value = rep.from_matrix(rotation, *extra)
    if not pose:
        return value
    parts = value if isinstance(value, tuple) else (value,)
    return (*parts, np.array(numbers[..., :3, 3]))


def _install_representations(orientation: type[CoordRelation], pose: type[CoordRelation]) -> None:
    """``from_<name>`` / ``as_<name>`` and their ``..._translation`` twins, per representation."""
    orientation.as_matrix = _orientation_as_matrix  # type: ignore[attr-defined]
    for rep in REPRESENTATIONS:
        params = [param for param, _ in rep.params]
        keywords = ", *, " + ", ".join(rep.conventions) if rep.conventions else ""
        given = "{" + ", ".join(f"{k!r}: {k}" for k in rep.conventions) + "}"
        for cls, suffix in ((orientation, ""), (pose, "_translation")):
            slots = ", ".join(cls._row.slots)
            values = ", ".join(params)
            numbers = [*params, "translation"] if suffix else params
            translation = ", translation" if suffix else ""
            namespace: dict[str, object] = {
                "_from": _from_representation,
                "_as": _as_representation,
                "_rep": rep,
            }
            make = f"from_{rep.name}{suffix}"
            read = f"as_{rep.name}{suffix}"
            source = (
                f"def {make}(cls, {slots}, {', '.join(numbers)}{keywords}):\n"
                f"    return _from(cls, _rep, cls.__name__ + '.{make}', ({slots},), "
                f"({values},), {given}{translation})\n"
                f"def {read}(self{keywords}):\n"
                f"    return _as(self, _rep, type(self).__name__ + '.{read}', {given})\n"
            )
            exec(compile(source, f"<geotypes generated {make}>", "exec"), namespace)
            builder: Callable[..., Any] = namespace[make]  # type: ignore[assignment]
            reader: Callable[..., Any] = namespace[read]  # type: ignore[assignment]
            where = " and a translation p (3,): numbers [R p; 0 1]" if suffix else ""
            builder.__doc__ = f"The {cls._row.summary}, from {rep.doc}{where}. Batches broadcast."
            reader.__doc__ = f"The rotation as {rep.doc}" + (
                ", and the translation p." if suffix else "."
            )
            for function, name in ((builder, make), (reader, read)):
                function.__module__ = __name__
                function.__qualname__ = f"{cls.__name__}.{name}"
            setattr(cls, make, classmethod(builder))
            setattr(cls, read, reader)


def nearest_rotation_matrix(matrix: ArrayLike) -> Array:
    """The proper rotation nearest to ``matrix`` (..., 3, 3), e.g. one that drifted.

    An explicit projection (SVD polar decomposition) for numbers slightly off
    orthonormal, such as rotations printed with few digits or accumulated over
    millions of products. A reflection or singular matrix (det <= 0) is an
    error, not something to project.
    """
    m = _validate.check_array("nearest_rotation_matrix", "the matrix", (3, 3), matrix, batch=True)
    return _conventions.nearest_rotation_matrix(m)


install_operations(
    {
        cls.__name__: cls
        for cls in (globals()[name] for name in __all__)
        if isinstance(cls, type) and issubclass(cls, Relation)
    }
)
_install_representations(OrientationCoord, PoseCoord)
