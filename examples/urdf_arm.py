"""A 7-axis arm read from its URDF: forward kinematics, the tool-tip twist, a wrench moved to the base.

The robot is ``panda.urdf`` (the shape of Franka Emika's Panda with its gripper).
Its names were put in once, from the file: ``python -m geotypes.urdf names
panda.urdf -o panda_names.py`` wrote ``panda_names.py`` beside this example, a
module of ``Final`` literals, one ``Frame`` per link and the ``Link`` type, so
the robot is typed by its links (``UrdfModel[Link]``: a link it does not have is
refused by mypy), every relation below has exact literal types and mypy checks
each operation as if the names had been typed by hand. A link's frame is one
name for its origin, its axes and its body: a query takes two frames.

1. ``robot.graph(q, dq)`` holds one pose per joint (child link w.r.t. parent
   link) and one twist per moving joint; the graph derives the tool centre
   point's pose and twist w.r.t. the base;
2. a contact force at the tool centre point (measured in its frame) is moved to
   the point of the tool that coincides with the base's origin and expressed in
   the base frame: the wrench the contact exerts about the base.
"""

from pathlib import Path

import numpy as np

from geotypes import Frame, WrenchCoord
from geotypes.urdf import UrdfModel, load
from panda_names import PANDA_HAND_TCP_FRAME as TCP
from panda_names import PANDA_LINK0_FRAME as BASE
from panda_names import Link

robot: UrdfModel[Link] = load(Path(__file__).with_name("panda.urdf"))
# In robot.joint_names order: the seven arm joints, then the gripper (the second
# finger mimics the first). The "ready" pose, the fingers 2 cm open.
q = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]
dq = [0.2, -0.1, 0.0, 0.3, 0.0, -0.2, 0.5, 0.0]  # rad/s (the gripper at rest)

graph = robot.graph(q, dq)
tcp = graph.pose(TCP, BASE)  # the tool centre point w.r.t. the base, derived
# The same forward kinematics without a graph: products of the joint transforms.
assert np.allclose(np.asarray(tcp), np.asarray(robot.pose(TCP, BASE, q)))

# The tool-tip twist w.r.t. the base, at the tool centre point, in the base frame.
tip_twist = graph.twist(TCP, BASE, coord=BASE)

# The workpiece pushes back on the tool: 5 N along the tool's z axis, in the tool's frame.
WORKPIECE = Frame("workpiece")
contact = WrenchCoord.of(TCP, WORKPIECE, coord=TCP, force=[0.0, 0.0, -5.0], torque=[0.0] * 3)
# The base's origin w.r.t. the tool centre point, as the point of the tool there now.
base_from_tip = tcp.inverse().position().as_point_of(TCP.name)
at_base = contact.change_point(base_from_tip).change_coordinate_frame(tcp.orientation())

np.set_printoptions(precision=4, suppress=True)
print("tool centre point w.r.t. the base (m):", np.asarray(tcp)[:3, 3])
print("tool-tip twist [v; w] in the base frame:", np.asarray(tip_twist))
print("contact wrench about the base's origin, in the base frame [f; t]:", np.asarray(at_base))
