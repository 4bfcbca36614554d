"""A force-torque sensor on a robot's wrist: the wrench used at the wrong point.

Same set-up as ft_sensor.py, but the script only expresses the sensor's wrench
in the world frame and forgets to move its reference point to the tool tip.
The power of a wrench on a twist needs both at the same point (and of the same
bodies, in the same frame): the twist is at tip|Tool, the wrench still at
s|Tool. mypy with the geotypes plugin rejects the call; run anyway, it raises
the same message. The fix: ``wrench_at_sensor.change_point(tip_wrt_sensor)``
before the change of coordinate frame (see ft_sensor.py).
"""

import numpy as np

from geotypes import Frame, PoseCoord, PositionCoord, TwistCoord, WrenchCoord

WORLD = Frame("w", "World")
FLANGE = Frame("f", "Flange")
SENSOR = Frame("s", "Tool")  # the sensor's measuring origin and axes, fixed to the Tool
TIP = Frame("tip", "Tool")
WORKPIECE = Frame("wp", "Workpiece")

# From the robot controller: the flange 0.30 m above the table, pointing down
# (its frame turned by pi about the world's x axis).
flange_wrt_world = PoseCoord.of(
    FLANGE,
    WORLD,
    [[1.0, 0.0, 0.0, 0.5], [0.0, -1.0, 0.0, 0.1], [0.0, 0.0, -1.0, 0.3], [0.0, 0.0, 0.0, 1.0]],
)
# The sensor's measuring origin, 4 cm along the flange's z axis, axes aligned.
mount = np.eye(4)
mount[2, 3] = 0.04
sensor_wrt_flange = PoseCoord.of(SENSOR, FLANGE, mount)
sensor_wrt_world = sensor_wrt_flange.compose(flange_wrt_world)

# The probe's tip, 15 cm along the sensor's z axis.
tip_wrt_sensor = PositionCoord.of(TIP, SENSOR, [0.0, 0.0, 0.15])  # in [s]

# The sensor's reading (N, N m), in [s], about its own origin s.
wrench_at_sensor = WrenchCoord.of(
    SENSOR, WORKPIECE, force=[-2.0, 0.0, -10.0], torque=[0.0, -0.3, 0.0], coord=SENSOR
)

# The mistake: only the coordinate frame is changed, the point is still s|Tool.
wrench_in_world = wrench_at_sensor.change_coordinate_frame(sensor_wrt_world.orientation())

# The probe slides along the world's x axis at 5 cm/s, without turning.
tip_twist = TwistCoord.of(TIP, WORKPIECE, linear=[0.05, 0.0, 0.0], angular=[0.0] * 3, coord=WORLD)
power = tip_twist.power(wrench_in_world)  # expect: geo-point

print(f"power of the contact on the probe: {power:.3f} W")
