"""A ROS 2 bag of a robot driving a circle: odometry and tf read back with REP 105's semantics.

The script plays a differential-drive robot's driver: it publishes
``nav_msgs/Odometry`` on ``/odom`` and the same pose on ``/tf`` (odom ->
base_link), plus a static laser mount on ``/tf_static``, into a ROS 2 bag
(mcap) in a temporary directory; no ROS install is needed (rosbags' message
classes, ``pip install 'geotypes-rigid[ros]'``). Reading it back:

- each Odometry message is a ``PoseCoord`` of base_link w.r.t. odom (in odom)
  and a ``TwistCoord`` of base_link w.r.t. odom *expressed in base_link*
  (REP 105): straight ahead at 1 m/s, turning at 0.5 rad/s;
- ``integrate`` reads the twist's names: a body twist (at base_link, in
  base_link) is integrated as a screw motion, exactly for a circle; in the odom
  frame (``change_coordinate_frame(pose.orientation())``) it is the velocity
  of base_link as the world sees it;
- the tf transforms become one batch per (parent, child) with their stamps, and
  a ``RelationGraph`` of the static ones plus the latest dynamic ones, which
  derives the laser's pose in odom.
"""

import tempfile
from pathlib import Path

import numpy as np

from geotypes import PoseCoord, TwistCoord
from geotypes.ros import (
    message_classes,
    read_odometry,
    read_tf,
    to_odometry,
    to_transform_stamped,
    write_bag,
)

RADIUS, OMEGA = 2.0, 0.5  # m, rad/s
msgs = message_classes()  # rosbags' ROS 2 Humble classes
Odometry = msgs["nav_msgs/msg/Odometry"]
TransformStamped = msgs["geometry_msgs/msg/TransformStamped"]
TFMessage = msgs["tf2_msgs/msg/TFMessage"]

# --- the driver: what a robot publishes while driving a circle, every 0.1 s
odometry, tf = [], []
for k in range(40):
    t = 0.1 * k
    heading = OMEGA * t
    pose = PoseCoord.from_rpy_translation(
        "base_link", "base_link", "base_link", "odom", "odom", "odom", "odom",
        [0.0, 0.0, heading], [RADIUS * np.sin(heading), RADIUS * (1 - np.cos(heading)), 0.0],
    )  # fmt: skip
    body_twist = TwistCoord(
        "base_link", "base_link", "odom", "base_link",
        linear=[RADIUS * OMEGA, 0.0, 0.0], angular=[0.0, 0.0, OMEGA],
    )  # fmt: skip
    stamp = 10**8 * k  # ns
    odometry.append(to_odometry(pose, body_twist, Odometry, stamp=stamp))
    tf.append(TFMessage(transforms=[to_transform_stamped(pose, TransformStamped, stamp=stamp)]))
laser_mount = PoseCoord.from_rpy_translation(
    "laser", "laser", "laser", "base_link", "base_link", "base_link", "base_link",
    [0.0, 0.0, np.pi], [0.2, 0.0, 0.3],
)  # fmt: skip
static = [TFMessage(transforms=[to_transform_stamped(laser_mount, TransformStamped)])]

with tempfile.TemporaryDirectory() as directory:
    bag = Path(directory) / "circle"
    write_bag(bag, {"/odom": odometry, "/tf": tf, "/tf_static": static})

    # --- the reader
    poses, twists = read_odometry(bag, "/odom")
    record = read_tf(bag)

print("odometry:", len(poses.relation), "poses", poses.relation.names[:3], "w.r.t.", poses.relation.names[3:6])
print("the twist, as published (REP 105: in base_link):", np.asarray(twists.relation[10]))
in_odom = twists.relation[10].change_coordinate_frame(poses.relation[10].orientation())
print("the same twist in odom:                         ", np.round(np.asarray(in_odom), 4))

# REP 105's twist is a body twist (at base_link, in base_link), constant on a circle:
# integrate moves message 10's pose along it exactly (T exp([xi] dt)) onto message 11.
step = poses.relation[10].integrate(twists.relation[10], 0.1)
error = np.abs(np.asarray(step) - np.asarray(poses.relation[11])).max()
print(f"message 10 integrated over 0.1 s vs message 11: {error:.1e} apart")

graph = record.graph()  # the static laser mount and the latest odom -> base_link
laser = graph.pose("laser", "laser", "laser", "odom", "odom", "odom")
print("laser in odom at the last stamp (m):", np.round(np.asarray(laser)[:3, 3], 4))
print("tf batches:", {pair: len(stamped.stamps) for pair, stamped in record.dynamic.items()})
