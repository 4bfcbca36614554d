"""A mistake on a query's result that mypy rejects (the robot cell, in short).

The part in the gripper's frame is then wanted in the arm's base frame. The
query's result is typed from its names (part w.r.t. tcp|Tool), so composing it
with the pose of the flange (instead of the tool tip) w.r.t. the base is
reported at the call, before anything runs; run anyway, the same line raises
the same message.
"""

import numpy as np

from geotypes import Frame, PoseCoord, RelationGraph

BASE = Frame("base", "Base")
FLANGE = Frame("fl", "Flange")
TCP = Frame("tcp", "Tool")
PART = Frame("part", "Part")

cell = RelationGraph()
cell.add(PoseCoord.of(FLANGE, BASE, np.eye(4)))
cell.add(PoseCoord.of(TCP, FLANGE, np.eye(4)))
cell.add(PoseCoord.of(PART, FLANGE, np.eye(4)))

in_gripper = cell.pose(PART, TCP)
flange = cell.pose(FLANGE, BASE)
in_base = in_gripper.compose(flange)  # expect: geo-point, geo-orientation-frame, geo-body
print(in_base)
