"""A force-torque sensor on a robot's wrist: the contact wrench at the tool tip, in the world.

The sensor sits between the flange and a probe (the tool); it measures the
wrench on the Tool applied by the Workpiece, with reference point s|Tool (the
sensor's measuring origin) and in the sensor's frame [s]. To reason about the
contact we want it at the tool tip and in the world frame [w]:

1. ``change_point`` moves the reference point from s|Tool to tip|Tool, given the
   position of tip|Tool w.r.t. s|Tool in [s] (the tool's geometry);
2. ``change_coordinate_frame`` expresses it in [w], given the orientation of [s]
   w.r.t. [w] (forward kinematics: sensor w.r.t. flange, flange w.r.t. world).

The probe slides along the workpiece; the power of the contact wrench on the
tool's twist (both at the tip, in [w]) is the rate of work done by friction.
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

# At the tip, then in the world frame.
wrench_at_tip = wrench_at_sensor.change_point(tip_wrt_sensor)
wrench_at_tip_in_world = wrench_at_tip.change_coordinate_frame(sensor_wrt_world.orientation())

# The probe slides along the world's x axis at 5 cm/s, without turning.
tip_twist = TwistCoord.of(TIP, WORKPIECE, linear=[0.05, 0.0, 0.0], angular=[0.0] * 3, coord=WORLD)
power = tip_twist.power(wrench_at_tip_in_world)

np.set_printoptions(precision=3, suppress=True)
print("wrench at the sensor, in [s]:     ", np.asarray(wrench_at_sensor))
print("wrench at the tip, in [w]:        ", np.asarray(wrench_at_tip_in_world))
print("force  at the tip, in [w] (N):    ", np.asarray(wrench_at_tip_in_world.force()))
print("torque about the tip, in [w] (Nm):", np.asarray(wrench_at_tip_in_world.torque()))
print(f"power of the contact on the probe: {power:.3f} W (friction)")
