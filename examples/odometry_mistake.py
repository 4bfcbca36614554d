"""Wheel odometry, with the body twist integrated in the wrong frame.

Same robot as odometry.py, but the loop hands the twist measured in the
robot's frame [r] straight to ``PoseCoord.integrate``. The pose's numbers are
expressed in its reference orientation frame [w], so the twist must be too:
integrated in [r], the robot would always drive along the world's x axis,
whichever way it faces. mypy with the geotypes plugin rejects the call; run
anyway, it raises the same message on the first step. The fix:
``body_twist.change_coordinate_frame(pose.orientation())`` (see odometry.py).
"""

import numpy as np

from geotypes import PoseCoord, TwistCoord

WHEEL_RADIUS = 0.05  # m
TRACK = 0.40  # m, between the wheels
LEFT, RIGHT = 7.5, 12.5  # wheel speeds, rad/s: a left turn

v = WHEEL_RADIUS * (RIGHT + LEFT) / 2  # 0.5 m/s
w = WHEEL_RADIUS * (RIGHT - LEFT) / TRACK  # 0.625 rad/s: a circle of radius 0.8 m
body_twist = TwistCoord("c", "Robot", "World", "r", linear=[v, 0.0, 0.0], angular=[0.0, 0.0, w])

# Start at the world's origin, heading along its x axis.
pose = PoseCoord("c", "r", "Robot", "o", "w", "World", "w", np.eye(4))

duration = (np.pi / 2) / w  # a quarter turn
steps = 500
dt = duration / steps
for _ in range(steps):
    pose = pose.integrate(body_twist, dt)  # expect: geo-coord-frame

print(np.asarray(pose))
