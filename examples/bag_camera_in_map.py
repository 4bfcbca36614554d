"""The camera in the map at each image stamp, from a ROS 2 bag, in one vectorised query.

The script first writes a bag with rosbags' own writer (``geotypes.ros.write_bag``,
mcap, in a temporary directory; no ROS install): a localiser's ``map -> odom`` on
``/tf`` at 2 Hz, the wheel odometry's ``odom -> base_link`` on ``/tf`` at 20 Hz, the
camera mount ``base_link -> camera`` on ``/tf_static``, and 15 images a second on
``/camera/image``. Then the analysis:

- ``read_temporal`` fills a ``TemporalRelationGraph`` from the bag in one call, refusing
  any frame the program did not name (``frames=``);
- ``tg.pose(...camera..., ...map..., at=stamps)`` answers at every image stamp at once:
  each ``/tf`` series is interpolated by tf2's law (``"mixed"``: lerp + slerp) on the
  array of stamps, then the chain map <- odom <- base_link <- camera runs once on the
  batches. The result is ``Stamped[PoseCoord[...]]``, typed from the literal names;
- an image after the last odometry message is refused, naming the series that ran out
  and whether the stamp is in its past or future (``geo-time-extrapolation``).
"""

import tempfile
from pathlib import Path
from typing import Any

import numpy as np
from rosbags.highlevel import AnyReader

from geotypes import AnyPoseCoord, Frame, PoseCoord, SemanticError
from geotypes.ros import message_classes, read_temporal, stamp_of, to_transform_stamped, write_bag

msgs = message_classes()  # rosbags' ROS 2 Humble classes
TransformStamped = msgs["geometry_msgs/msg/TransformStamped"]
TFMessage = msgs["tf2_msgs/msg/TFMessage"]
Image = msgs["sensor_msgs/msg/Image"]
Header = msgs["std_msgs/msg/Header"]
Time = msgs["builtin_interfaces/msg/Time"]
NS = 10**9


def tf_message(pose: AnyPoseCoord, stamp: int) -> object:
    return TFMessage(transforms=[to_transform_stamped(pose, TransformStamped, stamp=stamp)])


def image(stamp: int) -> object:
    header = Header(stamp=Time(sec=stamp // NS, nanosec=stamp % NS), frame_id="camera")
    pixels = np.zeros(4 * 3, dtype=np.uint8)  # a 2x2 rgb8 image: the stamp is what matters
    return Image(header=header, height=2, width=2, encoding="rgb8", is_bigendian=0, step=6, data=pixels)


# --- the robot: drives a circle of 2 m at 0.5 rad/s; the localiser corrects a slow drift
tf: list[object] = []
for k in range(0, 201):  # odom -> base_link at 20 Hz for 10 s
    t = k * NS // 20
    heading = 0.5 * t / NS
    base = PoseCoord.from_rpy_translation(
        "base_link", "base_link", "base_link", "odom", "odom", "odom", "odom",
        [0.0, 0.0, heading], [2.0 * np.sin(heading), 2.0 * (1.0 - np.cos(heading)), 0.0],
    )  # fmt: skip
    tf.append(tf_message(base, t))
for k in range(0, 21):  # map -> odom at 2 Hz: a drift of 1 cm and 0.1 degree a second
    t = k * NS // 2
    drift = PoseCoord.from_rpy_translation(
        "odom", "odom", "odom", "map", "map", "map", "map",
        [0.0, 0.0, np.radians(0.1) * t / NS], [0.01 * t / NS, 0.0, 0.0],
    )  # fmt: skip
    tf.append(tf_message(drift, t))
mount = PoseCoord.from_rpy_translation(
    "camera", "camera", "camera", "base_link", "base_link", "base_link", "base_link",
    [-np.pi / 2, 0.0, -np.pi / 2], [0.3, 0.0, 0.5],
)  # fmt: skip
images = [image(NS // 2 + k * NS // 15) for k in range(142)]  # 0.5 s .. 9.93 s, 15 Hz
images.append(image(11 * NS))  # one image after the bag's last odometry (10 s)

with tempfile.TemporaryDirectory() as directory:
    bag = Path(directory) / "drive"
    write_bag(
        bag,
        {"/tf": tf, "/tf_static": [tf_message(mount, 0)], "/camera/image": images},
    )

    # --- the analysis: names enter once, typed; every image stamp in one query
    world, odom, camera_frame = Frame("map"), Frame("odom"), Frame("camera")
    tg = read_temporal(bag, frames=[world, odom, Frame("base_link"), camera_frame])
    with AnyReader([bag]) as reader:
        connections = [c for c in reader.connections if c.topic == "/camera/image"]
        messages: list[Any] = [
            reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages(connections=connections)
        ]
    stamps = np.array([stamp_of(m) for m in messages], dtype=np.int64)

latest = tg.latest_common("pose", camera_frame, world)
assert latest is not None  # every series of the chain has data
covered = stamps[stamps <= latest]
camera = tg.pose(camera_frame, world, at=covered)  # Stamped[PoseCoord[Literal["camera"], ...]]
positions = np.asarray(camera.relation.position())  # PositionCoord of camera w.r.t. map, in map
print(f"{len(covered)} images; the camera in the map at the first three:")
print(np.round(positions[:3], 4))
print("stamps used:", np.asarray(camera.stamp)[:3])

# The same answer, one stamp at a time, from a snapshot of the whole graph at that stamp.
one = int(covered[40])
snapshot = tg.snapshot(at=one).pose(camera_frame, world)
assert np.allclose(np.asarray(snapshot), np.asarray(camera.relation)[40])
print(tg.explain("pose", camera_frame, world, at=one).split('"""')[0])

try:
    tg.pose(camera_frame, world, at=stamps)
except SemanticError as error:  # the last image is after the last odometry message
    print(f"{error.code}: {error}")
