"""Wheel odometry: a differential-drive robot integrates its body twist into its pose, exactly.

The pose is that of the robot's frame ``ROBOT`` = (r,[r])|Robot -- the point r
midway between the wheels, its axes x forward, z up -- w.r.t. the world's frame
(w,[w])|World, in [w]. The wheel encoders give the twist of the Robot w.r.t. the
World at r, in the robot's own frame [r] (``coord=ROBOT``): forward speed v along
x, turn rate w about z.

That is a *body twist* (at the pose's point r, in the pose's orientation frame
[r]), so ``PoseCoord.integrate`` moves the pose by T exp([xi] dt): a constant
body twist is a screw motion (here a circular arc), and the exponential follows
it exactly, in one step of any length. The names choose the formula: the same
twist expressed in [w] (``coord=WORLD``) would be integrated as a mixed twist (p + v dt, held
constant in the world), which is a different motion. The example integrates the
quarter turn in one step and in 500 steps and prints both errors against the
exact arc: rounding only (about 1e-16 m in one step, 1e-14 m after 500), where
holding the twist constant in [w] step by step was off by 1.8 mm.
"""

import numpy as np

from geotypes import Frame, PoseCoord, TwistCoord

ROBOT = Frame("r", "Robot")
WORLD = Frame("w", "World")

WHEEL_RADIUS = 0.05  # m
TRACK = 0.40  # m, between the wheels
LEFT, RIGHT = 7.5, 12.5  # wheel speeds, rad/s: a left turn

v = WHEEL_RADIUS * (RIGHT + LEFT) / 2  # 0.5 m/s
w = WHEEL_RADIUS * (RIGHT - LEFT) / TRACK  # 0.625 rad/s: a circle of radius 0.8 m
body_twist = TwistCoord.of(ROBOT, WORLD, linear=[v, 0.0, 0.0], angular=[0.0, 0.0, w], coord=ROBOT)

# Start at the world's origin, heading along its x axis.
start = PoseCoord.of(ROBOT, WORLD, np.eye(4))

duration = (np.pi / 2) / w  # a quarter turn
one_step = start.integrate(body_twist, duration)
steps = 500
dt = duration / steps
pose = start
for _ in range(steps):
    pose = pose.integrate(body_twist, dt)

radius = v / w
exact = np.array([radius, radius])  # the end of the quarter circle of radius v / w
position = np.asarray(pose.position())
heading = np.degrees(np.arctan2(np.asarray(pose)[1, 0], np.asarray(pose)[0, 0]))
np.set_printoptions(precision=4, suppress=True)
print(f"after {duration:.3f} s in {steps} steps of {dt * 1000:.2f} ms:")
print("pose of (r,[r])|Robot w.r.t. (w,[w])|World, in [w]:\n", np.asarray(pose))
print(f"position {position[:2]} m, heading {heading:.2f} deg")
print(f"exact arc: ({radius:.4f}, {radius:.4f}) m, 90 deg")
one_step_error = np.linalg.norm(np.asarray(one_step.position())[:2] - exact)
print(f"error against the exact arc: {one_step_error:.1e} m in one step, ", end="")
print(f"{np.linalg.norm(position[:2] - exact):.1e} m in {steps} steps")
