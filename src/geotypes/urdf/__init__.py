"""URDF robot descriptions as geotypes relations (standard library XML parser only).

``load(path_or_xml)`` reads a robot; ``model.joint_names`` are its movable
joints in file order (mimic joints excluded); ``model.graph(q, dq=None)`` is a
``RelationGraph`` with one ``PoseCoord`` per joint (the child link's frame
w.r.t. the parent link's, in the parent's; static for fixed joints) and, with
joint velocities, one ``TwistCoord`` per movable joint (the child w.r.t. the
parent, at the child's origin, in the child's frame; fixed joints are
``rigid``). ``model.pose(link, ref_link, q)`` and ``model.twist(...)`` compute
forward kinematics directly; links are given by name or by frame (the names
module's ``..._FRAME`` constants). Typed ``robot: UrdfModel[Link] = load(path)``
(``Link`` from the names module), mypy refuses a link the robot does not have in
``pose``, ``twist`` and the queries of ``graph`` (a ``RobotGraph[Link]``); at run
time the same call raises with a "did you mean".

The URDF convention (ROS wiki, URDF XML specification): a joint's origin
``xyz``/``rpy`` is the joint frame w.r.t. the parent link, ``rpy`` about the
fixed axes, R = Rz(yaw) Ry(pitch) Rx(roll); the child link's frame is the joint
frame moved by q about (revolute, continuous) or along (prismatic) the unit
``axis``, given in the joint frame. Link ``L`` is body ``L`` with point ``L``
and orientation frame ``L`` (after an optional prefix). Joint values are used
as given, never clipped; ``within_limits=True`` refuses values outside the
limits. ``python -m geotypes.urdf names robot.urdf -o robot_names.py`` writes
the names as ``Final`` literals for static checking.
"""

from __future__ import annotations

from geotypes.urdf._model import Joint, Limit, Link, Mimic, UrdfError
from geotypes.urdf._names import names_module
from geotypes.urdf._robot import JointValues, RobotGraph, UrdfModel, load

__all__ = [
    "Joint",
    "JointValues",
    "Limit",
    "Link",
    "Mimic",
    "RobotGraph",
    "UrdfError",
    "UrdfModel",
    "load",
    "names_module",
]
