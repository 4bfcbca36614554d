"""geotypes: geometric relations between rigid bodies, checked by mypy and at run time.

A relation (position, orientation, pose, velocities, twist, force, torque,
wrench) is a generic class whose type parameters are the ``Literal`` names of
its points, orientation frames and bodies; every operation checks the same
semantic constraints statically (the mypy plugin ``geotypes_mypy``) and at run
time, with the same message (De Laet et al., IEEE RAM 2013).

Orientations and poses are built from, and read back as, rotation matrices,
quaternions (``from_quaternion_wxyz``, ``as_quaternion_xyzw``, ...), Euler
angles (``axes=`` and ``kind=`` required), roll-pitch-yaw, axis-angle and
rotation vectors; every coordinate relation can hold a batch (numbers with
leading axes). See ``docs/conventions.md``.

This module is lazy: importing ``geotypes`` or ``geotypes.rules`` loads no numpy
(the mypy plugin imports the rules on every run). The relation classes, the
functions and ``ROTATION_TOLERANCE`` are loaded on first access.
"""

from __future__ import annotations

from typing import TYPE_CHECKING
from typing import Literal as Lit

from geotypes._errors import SemanticError as SemanticError
from geotypes._frame import Frame as Frame
from geotypes.graph._errors import GraphWarning as GraphWarning
from geotypes.graph._stamped import Difference as Difference
from geotypes.graph._stamped import Readiness as Readiness
from geotypes.graph._stamped import Stamped as Stamped
from geotypes.graph._time_errors import TimeError as TimeError
from geotypes.rules import RELATIONS as _RELATIONS

if TYPE_CHECKING:
    from geotypes._checked import checked as checked
    from geotypes._info import info as info
    from geotypes._relations import AngularAcceleration as AngularAcceleration
    from geotypes._relations import AngularAccelerationCoord as AngularAccelerationCoord
    from geotypes._relations import AngularVelocity as AngularVelocity
    from geotypes._relations import AngularVelocityCoord as AngularVelocityCoord
    from geotypes._relations import Force as Force
    from geotypes._relations import ForceCoord as ForceCoord
    from geotypes._relations import Gravity as Gravity
    from geotypes._relations import GravityCoord as GravityCoord
    from geotypes._relations import LinearAcceleration as LinearAcceleration
    from geotypes._relations import LinearAccelerationCoord as LinearAccelerationCoord
    from geotypes._relations import LinearVelocity as LinearVelocity
    from geotypes._relations import LinearVelocityCoord as LinearVelocityCoord
    from geotypes._relations import Orientation as Orientation
    from geotypes._relations import OrientationCoord as OrientationCoord
    from geotypes._relations import Pose as Pose
    from geotypes._relations import PoseCoord as PoseCoord
    from geotypes._relations import Position as Position
    from geotypes._relations import PositionCoord as PositionCoord
    from geotypes._relations import SpatialAcceleration as SpatialAcceleration
    from geotypes._relations import SpatialAccelerationCoord as SpatialAccelerationCoord
    from geotypes._relations import SpecificForce as SpecificForce
    from geotypes._relations import SpecificForceCoord as SpecificForceCoord
    from geotypes._relations import Torque as Torque
    from geotypes._relations import TorqueCoord as TorqueCoord
    from geotypes._relations import Twist as Twist
    from geotypes._relations import TwistCoord as TwistCoord
    from geotypes._relations import Wrench as Wrench
    from geotypes._relations import WrenchCoord as WrenchCoord
    from geotypes._relations import nearest_rotation_matrix as nearest_rotation_matrix
    from geotypes._validate import ROTATION_TOLERANCE as ROTATION_TOLERANCE
    from geotypes._validate import get_rotation_tolerance as get_rotation_tolerance
    from geotypes._validate import rotation_tolerance as rotation_tolerance
    from geotypes.graph._store import RelationGraph as RelationGraph
    from geotypes.graph._time import TemporalRelationGraph as TemporalRelationGraph

__all__ = [
    "ROTATION_TOLERANCE",
    "AngularAcceleration",
    "AngularAccelerationCoord",
    "AngularVelocity",
    "AngularVelocityCoord",
    "Difference",
    "Force",
    "ForceCoord",
    "Frame",
    "GraphWarning",
    "Gravity",
    "GravityCoord",
    "LinearAcceleration",
    "LinearAccelerationCoord",
    "LinearVelocity",
    "LinearVelocityCoord",
    "Lit",
    "Orientation",
    "OrientationCoord",
    "Pose",
    "PoseCoord",
    "Position",
    "PositionCoord",
    "Readiness",
    "RelationGraph",
    "SemanticError",
    "SpatialAcceleration",
    "SpatialAccelerationCoord",
    "SpecificForce",
    "SpecificForceCoord",
    "Stamped",
    "TemporalRelationGraph",
    "TimeError",
    "Torque",
    "TorqueCoord",
    "Twist",
    "TwistCoord",
    "Wrench",
    "WrenchCoord",
    "checked",
    "get_rotation_tolerance",
    "info",
    "nearest_rotation_matrix",
    "rotation_tolerance",
]
#: ``AnyPositionCoord`` and the like: the relation with every name unknown (``Any``),
#: for annotations that accept any names (README, "Annotating real code").
_ANY_NAMES = {f"Any{name}": name for name in _RELATIONS}
__all__ = sorted([*__all__, *_ANY_NAMES], key=lambda n: (not n.isupper(), n))  # as RUF022

#: Where each lazily loaded name lives.
_VALIDATE = ("ROTATION_TOLERANCE", "get_rotation_tolerance", "rotation_tolerance")
_LAZY = {
    **dict.fromkeys(_VALIDATE, "geotypes._validate"),
    "checked": "geotypes._checked",
    "info": "geotypes._info",  # what is installed: version, runtime path and why, extras
    "accelerated": "geotypes._relation",  # whether the compiled accelerator runs (a bool)
    "RelationGraph": "geotypes.graph._store",
    "TemporalRelationGraph": "geotypes.graph._time",
    **{
        name: "geotypes._relations"
        for name in __all__
        if name
        not in (
            *_VALIDATE,
            "Lit",
            "SemanticError",
            "Frame",
            "GraphWarning",
            "RelationGraph",
            "TemporalRelationGraph",
            "Difference",
            "Stamped",
            "TimeError",
            "Readiness",
            "checked",
            "info",
            *_ANY_NAMES,
        )
    },
}


def __getattr__(name: str) -> object:
    """Load the numpy runtime on first access of a relation class (PEP 562)."""
    import importlib

    if name in _ANY_NAMES:  # AnyPositionCoord = PositionCoord[Any, Any, Any, Any, Any]
        from typing import Any

        relation = _ANY_NAMES[name]
        cls = getattr(importlib.import_module("geotypes._relations"), relation)
        value = cls[tuple(Any for _ in _RELATIONS[relation].slots)]
    else:
        module_name = _LAZY.get(name)
        if module_name is None:
            raise AttributeError(f"module 'geotypes' has no attribute {name!r}")
        value = getattr(importlib.import_module(module_name), name)
    globals()[name] = value  # later accesses skip __getattr__
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})
