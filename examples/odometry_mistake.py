"""Wheel odometry, with the twist taken at the wrong point.

Same robot as odometry.py, but the pose tracked is that of the robot's frame
``BASE_LINK`` (0.10 m ahead of the wheel axle, axes aligned), while the wheel
encoders give the twist at the axle's frame ``AXLE``, midway between the wheels,
in its axes. A twist is tied to its velocity reference point: at the axle it is
not a body twist of the pose of base_link (nor a mixed or a spatial one), so
``PoseCoord.integrate`` has no formula for it. mypy with the geotypes plugin
rejects the call, naming the three forms it accepts; run anyway, it raises the
same message on the first step. The fix: move the twist to base_link first,
``body_twist.change_point(PositionCoord.of(BASE_LINK, AXLE, [0.10, 0.0, 0.0]))``,
then express it in base_link's axes, ``.change_coordinate_frame(axle_wrt_base_link)``
with ``axle_wrt_base_link = OrientationCoord.of(AXLE, BASE_LINK, np.eye(3))``.
"""

import numpy as np

from geotypes import Frame, PoseCoord, TwistCoord

AXLE = Frame("axle", "Robot")
BASE_LINK = Frame("base_link", "Robot")
WORLD = Frame("w", "World")

WHEEL_RADIUS = 0.05  # m
TRACK = 0.40  # m, between the wheels
LEFT, RIGHT = 7.5, 12.5  # wheel speeds, rad/s: a left turn

v = WHEEL_RADIUS * (RIGHT + LEFT) / 2  # 0.5 m/s
w = WHEEL_RADIUS * (RIGHT - LEFT) / TRACK  # 0.625 rad/s: a circle of radius 0.8 m
body_twist = TwistCoord.of(AXLE, WORLD, linear=[v, 0.0, 0.0], angular=[0.0, 0.0, w], coord=AXLE)

# base_link starts at the world's origin, heading along its x axis.
pose = PoseCoord.of(BASE_LINK, WORLD, np.eye(4))

duration = (np.pi / 2) / w  # a quarter turn
steps = 500
dt = duration / steps
for _ in range(steps):
    pose = pose.integrate(body_twist, dt)  # expect: geo-point

print(np.asarray(pose))
