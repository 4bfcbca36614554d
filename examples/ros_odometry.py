"""A differential-drive odometry node whose frame ids come from its parameters, checked by mypy.

As nearly every ROS node does, the node reads ``odom_frame_id`` and ``base_frame_id``
from its parameters (the dict ``PARAMETERS`` stands for rclpy's ``declare_parameter``
with a default), so no literal name exists. Each frame id is typed by its *role*
(``BaseFrame = NewType("BaseFrame", str)``): mypy checks every relation between them
as if the names were known (same role: the same frame; different roles: different
frames), and at run time the strings are compared. The names enter once, typed:

- the driver publishes, every 0.1 s of a circle, ``nav_msgs/Odometry`` on ``/odom``
  and the same pose on ``/tf``, plus a static laser mount on ``/tf_static``, into a
  ROS 2 bag (rosbags' classes: no ROS install, ``pip install 'geotypes-rigid[ros]'``).
  ``to_odometry`` states REP 105 in its signature: the pose of child w.r.t. parent and
  the twist of child w.r.t. parent at the child's origin *in the child's frame*; a
  twist in the odom frame is refused by mypy (``ros_odometry_mistake.py``);
- the reader takes the frames it expects (``read_odometry(bag, "/odom", parent=ODOM,
  child=BASE)``): messages naming others are refused, and the batches are typed with
  the roles, so ``integrate`` (a body twist integrated as a screw motion, exactly for
  a circle) and ``change_coordinate_frame`` are checked too;
- the tf transforms become a ``RelationGraph`` asked for the laser in odom by frames.
"""

import tempfile
from pathlib import Path
from typing import NewType

import numpy as np

from geotypes import Frame, PoseCoord, TwistCoord
from geotypes.ros import (
    message_classes,
    read_odometry,
    read_tf,
    to_odometry,
    to_transform_stamped,
    write_bag,
)

# ---------------------------------------------------------------- the node's frames
BaseFrame = NewType("BaseFrame", str)  # the robot's base (REP 105: base_link)
OdomFrame = NewType("OdomFrame", str)  # the odometry's world-fixed frame
LaserFrame = NewType("LaserFrame", str)

#: Stands for the node's ROS parameters (``ros2 run ... --ros-args -p odom_frame_id:=odom``).
PARAMETERS: dict[str, str] = {"odom_frame_id": "odom"}


def parameter(name: str, default: str) -> str:
    """A string parameter of the node, or its default (rclpy: ``declare_parameter``)."""
    return PARAMETERS.get(name, default)


ODOM: Frame[OdomFrame, OdomFrame] = Frame(OdomFrame(parameter("odom_frame_id", "odom")))
BASE: Frame[BaseFrame, BaseFrame] = Frame(BaseFrame(parameter("base_frame_id", "base_link")))
LASER: Frame[LaserFrame, LaserFrame] = Frame(LaserFrame(parameter("laser_frame_id", "laser")))


def planar(heading: float, x: float, y: float) -> np.typing.NDArray[np.float64]:
    """The 4x4 transform of a planar pose: turned by ``heading`` about z, at (x, y, 0)."""
    c, s = np.cos(heading), np.sin(heading)
    return np.array([[c, -s, 0.0, x], [s, c, 0.0, y], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]])


RADIUS, OMEGA = 2.0, 0.5  # m, rad/s
msgs = message_classes()  # rosbags' ROS 2 Humble classes
Odometry = msgs["nav_msgs/msg/Odometry"]
TransformStamped = msgs["geometry_msgs/msg/TransformStamped"]
TFMessage = msgs["tf2_msgs/msg/TFMessage"]

# ----------------------------------------------------- the driver, every 0.1 s
odometry, tf = [], []
for k in range(40):
    t = 0.1 * k
    heading = OMEGA * t
    pose = PoseCoord.of(
        BASE, ODOM, planar(heading, RADIUS * np.sin(heading), RADIUS * (1 - np.cos(heading)))
    )
    # REP 105: the base's twist w.r.t. odom, at the base's origin, in the base's frame.
    body_twist = TwistCoord.of(
        BASE, ODOM, coord=BASE, linear=[RADIUS * OMEGA, 0.0, 0.0], angular=[0.0, 0.0, OMEGA]
    )
    stamp = 10**8 * k  # ns
    odometry.append(to_odometry(pose, body_twist, Odometry, stamp=stamp))
    tf.append(TFMessage(transforms=[to_transform_stamped(pose, TransformStamped, stamp=stamp)]))
mount = planar(np.pi, 0.2, 0.0)  # the laser turned round, 0.2 m ahead and 0.3 m up
mount[2, 3] = 0.3
laser_mount = PoseCoord.of(LASER, BASE, mount)
static = [TFMessage(transforms=[to_transform_stamped(laser_mount, TransformStamped)])]

with tempfile.TemporaryDirectory() as directory:
    bag = Path(directory) / "circle"
    write_bag(bag, {"/odom": odometry, "/tf": tf, "/tf_static": static})

    # ------------------------------------------------------------ the reader
    poses, twists = read_odometry(bag, "/odom", parent=ODOM, child=BASE)
    record = read_tf(bag)

print("odometry:", len(poses.relation), "poses of", poses.relation.names[0], "w.r.t.", poses.relation.names[3])
print("the twist, as published (REP 105: in the base frame):", np.asarray(twists.relation[10]))
in_odom = twists.relation[10].change_coordinate_frame(poses.relation[10].orientation())
print("the same twist in the odom frame:                   ", np.round(np.asarray(in_odom), 4))

# A body twist (at the base, in the base frame) is constant on a circle: integrate
# moves message 10's pose along it exactly (T exp([xi] dt)) onto message 11.
step = poses.relation[10].integrate(twists.relation[10], 0.1)
error = np.abs(np.asarray(step) - np.asarray(poses.relation[11])).max()
print(f"message 10 integrated over 0.1 s vs message 11: {error:.1e} apart")

graph = record.graph()  # the static laser mount and the latest odom -> base
laser = graph.pose(LASER, ODOM)
print("laser in odom at the last stamp (m):", np.round(np.asarray(laser)[:3, 3], 4))
