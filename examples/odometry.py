"""Wheel odometry: a differential-drive robot integrates its body twist into its pose.

The pose is that of (c,[r])|Robot -- the point c midway between the wheels,
the robot's frame [r] (x forward, z up) -- w.r.t. (o,[w])|World, in [w].
The wheel encoders give the twist of the Robot w.r.t. the World at c, in the
robot's own frame [r]: forward speed v along x, turn rate w about z.

``PoseCoord.integrate`` needs the twist at the pose's point, of the pose's body
w.r.t. its reference body, expressed in the pose's reference orientation frame
[w]; so every step first expresses the body twist in [w] with the pose's own
orientation ([r] w.r.t. [w]). Each step holds the twist constant in [w]; with
small steps the robot follows the arc, a quarter circle here.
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
    twist_in_world = body_twist.change_coordinate_frame(pose.orientation())
    pose = pose.integrate(twist_in_world, dt)

radius = v / w
position = np.asarray(pose.position())
heading = np.degrees(np.arctan2(np.asarray(pose)[1, 0], np.asarray(pose)[0, 0]))
np.set_printoptions(precision=4, suppress=True)
print(f"after {duration:.3f} s in {steps} steps of {dt * 1000:.2f} ms:")
print("pose of (c,[r])|Robot w.r.t. (o,[w])|World, in [w]:\n", np.asarray(pose))
print(f"position {position[:2]} m, heading {heading:.2f} deg")
print(
    f"exact arc: ({radius:.4f}, {radius:.4f}) m, 90 deg; "
    f"error {np.linalg.norm(position[:2] - radius):.4f} m"
)
