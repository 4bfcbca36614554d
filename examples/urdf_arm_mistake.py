"""A 7-axis arm read from its URDF: the contact wrench turned by the inverse rotation.

Same set-up as urdf_arm.py. To express the contact wrench (in the tool's frame)
in the base frame, the script uses the orientation of the base w.r.t. the tool,
the inverse of the one needed: the classic transposed rotation. A change of
coordinate frame takes the orientation of the relation's frame ([panda_hand_tcp])
w.r.t. the new one ([panda_link0]); mypy with the geotypes plugin rejects the
call, and run anyway it raises the same message. The fix: ``tcp.orientation()``.
"""

from pathlib import Path

import numpy as np

from geotypes import Frame, WrenchCoord
from geotypes.urdf import UrdfModel, load
from panda_names import PANDA_HAND_TCP_FRAME as TCP
from panda_names import PANDA_LINK0_FRAME as BASE
from panda_names import Link

robot: UrdfModel[Link] = load(Path(__file__).with_name("panda.urdf"))
q = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]

tcp = robot.pose(TCP, BASE, q)

contact = WrenchCoord.of(TCP, Frame("workpiece"), coord=TCP, force=[0.0, 0.0, -5.0], torque=[0.0] * 3)
# The mistake: the base w.r.t. the tool, where the tool w.r.t. the base is needed.
in_base = contact.change_coordinate_frame(tcp.inverse().orientation())  # expect: geo-coord-frame

print("contact wrench in the base frame:", np.asarray(in_base))
