"""Hostile ROS input: what tf2 refuses is refused, corrupt bags are RosErrors, errors say where.

- tf2's ``BufferCore::setTransform`` ignores a transform whose ``frame_id`` and
  ``child_frame_id`` are the same frame (a leading ``/`` stripped), one with a NaN, and
  one whose quaternion's squared norm is 0.01 or more away from 1: the readers refuse
  them, naming the message and field; stamps are ``builtin_interfaces/Time``
  (``sec`` an integer, ``nanosec`` in [0, 10^9)), never truncated floats.
- Bags are written by rosbags' own writer, then corrupted by truncating or
  overwriting bytes: reading one is a ``RosError`` naming the bag, never rosbags'
  or Python's own exception; a bad transform in a bag names the topic, the message
  (its number on the topic, counted from 1), its stamp and its frames.
"""

from __future__ import annotations

import math
import random
import re
import shutil
from pathlib import Path
from typing import Any

import pytest
from rosbags.typesys import Stores, get_typestore

from geotypes.ros import (
    RosError,
    TfRecord,
    from_odometry,
    from_pose_stamped,
    from_transform_stamped,
    from_twist_stamped,
    from_wrench_stamped,
    read_odometry,
    read_tf,
    read_wrenches,
    stamp_of,
    write_bag,
)

T = get_typestore(Stores.ROS2_HUMBLE).types
NAN = float("nan")


def _header(frame: str, sec: object = 1, nanosec: object = 0) -> Any:
    return T["std_msgs/msg/Header"](
        stamp=T["builtin_interfaces/msg/Time"](sec=sec, nanosec=nanosec), frame_id=frame
    )


def _v(x: float, y: float = 0.0, z: float = 0.0) -> Any:
    return T["geometry_msgs/msg/Vector3"](x=x, y=y, z=z)


def _q(x: float = 0.0, y: float = 0.0, z: float = 0.0, w: float = 1.0) -> Any:
    return T["geometry_msgs/msg/Quaternion"](x=x, y=y, z=z, w=w)


def _transform(
    parent: str = "odom",
    child: str = "base_link",
    translation: Any = None,
    rotation: Any = None,
    sec: object = 1,
    nanosec: object = 0,
) -> Any:
    return T["geometry_msgs/msg/TransformStamped"](
        header=_header(parent, sec, nanosec),
        child_frame_id=child,
        transform=T["geometry_msgs/msg/Transform"](
            translation=_v(1.0) if translation is None else translation,
            rotation=_q() if rotation is None else rotation,
        ),
    )


def _pose_stamped(orientation: Any, position: Any = None) -> Any:
    pose = T["geometry_msgs/msg/Pose"](
        position=T["geometry_msgs/msg/Point"](x=0.0, y=0.0, z=0.0)
        if position is None
        else position,
        orientation=orientation,
    )
    return T["geometry_msgs/msg/PoseStamped"](header=_header("map"), pose=pose)


def _odometry(parent: str = "odom", child: str = "base_link", linear: Any = None) -> Any:
    pose = T["geometry_msgs/msg/Pose"](
        position=T["geometry_msgs/msg/Point"](x=1.0, y=0.0, z=0.0), orientation=_q()
    )
    twist = T["geometry_msgs/msg/Twist"](
        linear=_v(1.0) if linear is None else linear, angular=_v(0.0)
    )
    return T["nav_msgs/msg/Odometry"](
        header=_header(parent),
        child_frame_id=child,
        pose=T["geometry_msgs/msg/PoseWithCovariance"](pose=pose, covariance=[0.0] * 36),
        twist=T["geometry_msgs/msg/TwistWithCovariance"](twist=twist, covariance=[0.0] * 36),
    )


# ------------------------------------------------------------------ messages


@pytest.mark.parametrize(
    ("parent", "child"), [("odom", "odom"), ("/odom", "odom"), ("odom", "/odom"), ("/a", "/a")]
)
def test_a_self_transform_is_refused_as_tf2_does(parent: str, child: str) -> None:
    with pytest.raises(RosError, match=r"TransformStamped: .*same frame"):
        from_transform_stamped(_transform(parent, child))
    with pytest.raises(RosError, match=r"Odometry: .*same frame"):
        from_odometry(_odometry(parent, child))


@pytest.mark.parametrize(
    "rotation",
    [_q(w=5.0), _q(), _q(x=0.0, w=0.0), _q(x=0.7, w=0.7), _q(w=1.006), _q(w=NAN), _q(w=math.inf)],
    ids=["norm 5", "unit", "zero", "norm 0.99", "norm 1.006", "nan", "inf"],
)
def test_a_quaternion_is_unit_within_tf2s_tolerance(rotation: Any) -> None:
    squared = rotation.x**2 + rotation.y**2 + rotation.z**2 + rotation.w**2
    if abs(squared - 1.0) < 10e-3:  # tf2's QUATERNION_NORMALIZATION_TOLERANCE
        pose = from_transform_stamped(_transform(rotation=rotation))
        assert pose.names[0] == "base_link"
        return
    with pytest.raises(
        RosError, match=r"TransformStamped: transform\.rotation.* (unit quaternion|finite number)"
    ):
        from_transform_stamped(_transform(rotation=rotation))
    with pytest.raises(
        RosError, match=r"PoseStamped: pose\.orientation.* (unit quaternion|finite number)"
    ):
        from_pose_stamped(_pose_stamped(rotation), child="tool")


@pytest.mark.parametrize("value", [NAN, math.inf, "1.0", None, True])
def test_a_number_field_that_is_not_a_finite_number_is_named(value: Any) -> None:
    with pytest.raises(RosError, match=r"TransformStamped: transform\.translation\.y "):
        from_transform_stamped(_transform(translation=_v(1.0, value)))
    with pytest.raises(RosError, match=r"Odometry: twist\.twist\.linear\.y "):
        from_odometry(_odometry(linear=_v(1.0, value)))
    twist = T["geometry_msgs/msg/TwistStamped"](
        header=_header("base"),
        twist=T["geometry_msgs/msg/Twist"](linear=_v(1.0, value), angular=_v(0.0)),
    )
    with pytest.raises(RosError, match=r"TwistStamped: twist\.linear\.y "):
        from_twist_stamped(twist, body="b", ref_body="w")
    wrench = T["geometry_msgs/msg/WrenchStamped"](
        header=_header("ft"),
        wrench=T["geometry_msgs/msg/Wrench"](force=_v(0.0), torque=_v(1.0, value)),
    )
    with pytest.raises(RosError, match=r"WrenchStamped: wrench\.torque\.y "):
        from_wrench_stamped(wrench, body="b", ref_body="w")


@pytest.mark.parametrize(
    ("sec", "nanosec", "field"),
    [
        (1, -5, "nanosec"),
        (1, 2_000_000_000, "nanosec"),
        (1, 1_000_000_000, "nanosec"),
        (1, 0.5, "nanosec"),
        (1.5, 0, "sec"),
        (2.0, 0, "sec"),
        ("1", 0, "sec"),
        (True, 0, "sec"),
    ],
)
def test_a_stamp_out_of_range_is_refused(sec: object, nanosec: object, field: str) -> None:
    with pytest.raises(RosError, match=rf"header\.stamp\.{field} "):
        stamp_of(_transform(sec=sec, nanosec=nanosec))


def test_stamps_in_range_are_exact() -> None:
    assert (
        stamp_of(_transform(sec=2**31 - 1, nanosec=999_999_999))
        == (2**31 - 1) * 10**9 + 999_999_999
    )
    assert stamp_of(_transform(sec=-(2**31), nanosec=0)) == -(2**31) * 10**9
    assert stamp_of(_transform(sec=0, nanosec=0)) == 0


# ------------------------------------------------------------------ bags


def _tf_bag(path: Path, storage: str, count: int = 40, bad: int | None = None) -> None:
    messages = []
    for i in range(count):
        translation = _v(NAN if i == bad else float(i))
        transform = _transform(translation=translation, sec=i + 1, nanosec=500)
        messages.append(T["tf2_msgs/msg/TFMessage"](transforms=[transform]))
    write_bag(path, {"/tf": messages}, storage=storage)


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_a_bad_transform_in_a_bag_names_topic_message_stamp_and_frames(
    tmp_path: Path, storage: str
) -> None:
    bag = tmp_path / "bag"
    _tf_bag(bag, storage, bad=30)
    with pytest.raises(RosError) as raised:
        read_tf(bag)
    text = str(raised.value)
    assert "/tf" in text, text
    assert "message 31" in text, text
    assert "31000000500" in text, text  # the stamp, in ns
    assert "'base_link' w.r.t. 'odom'" in text, text
    assert "transform.translation.x" in text, text
    assert str(bag) in text, text


def _corrupt(source: Path, target: Path, edit: Any) -> None:
    shutil.copytree(source, target)
    data = next(p for p in target.iterdir() if p.suffix in (".mcap", ".db3"))
    data.write_bytes(bytes(edit(bytearray(data.read_bytes()))))


def _scrambled(seed: int) -> Any:
    def edit(data: bytearray) -> bytearray:
        rng = random.Random(seed)
        for _ in range(30):
            data[rng.randrange(len(data))] = rng.randrange(256)
        return data

    return edit


EDITS = {
    "truncated to half": lambda d: d[: len(d) // 2],
    "last bytes cut": lambda d: d[:-20],
    "zeros in the middle": lambda d: d[:2000] + bytes(500) + d[2500:],
    "0xff in the middle": lambda d: d[:3000] + b"\xff" * 200 + d[3200:],
    "empty": lambda d: bytearray(),
    **{f"30 random bytes, seed {seed}": _scrambled(seed) for seed in range(8)},
}


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
@pytest.mark.parametrize("edit", list(EDITS))
def test_a_corrupt_bag_is_a_ros_error_naming_the_bag(
    tmp_path: Path, storage: str, edit: str
) -> None:
    bag = tmp_path / "bag"
    _tf_bag(bag, storage)
    corrupt = tmp_path / "corrupt"
    _corrupt(bag, corrupt, EDITS[edit])
    outcome = _read_or_refuse(corrupt)
    if isinstance(outcome, RosError):
        assert str(corrupt) in str(outcome), outcome
    else:  # the corruption hit nothing read: the transforms are still sound
        for stamped in outcome.dynamic.values():
            assert stamped.relation.names[2] == "base_link"


def _read_or_refuse(path: Path) -> TfRecord | RosError:
    try:
        return read_tf(path)
    except RosError as error:
        return error


READERS: dict[str, Any] = {
    "tf": read_tf,
    "odometry": lambda path: read_odometry(path, "/odom"),
    "wrenches": lambda path: read_wrenches(path, "/ft", body="b", ref_body="w"),
}


@pytest.mark.parametrize("reader", ["tf", "odometry", "wrenches"])
def test_a_bag_that_is_not_a_bag_is_a_ros_error(tmp_path: Path, reader: str) -> None:
    (tmp_path / "file").write_text("not a bag")
    broken = tmp_path / "broken"
    _tf_bag(broken, "mcap", count=2)
    (broken / "metadata.yaml").write_text("rosbag2_bagfile_information: [")
    for path in (tmp_path / "missing", tmp_path / "file", broken, tmp_path):
        with pytest.raises(RosError, match=re.escape(str(path))):
            READERS[reader](path)


class _Ros1Time:
    def __init__(self, secs: object, nsecs: object) -> None:
        self.secs, self.nsecs = secs, nsecs


class _Ros1Header:
    def __init__(self, secs: object, nsecs: object) -> None:
        self.stamp, self.frame_id, self.seq = _Ros1Time(secs, nsecs), "odom", 0


class _Ros1Message:
    def __init__(self, secs: object, nsecs: object) -> None:
        self.header = _Ros1Header(secs, nsecs)


def test_ros1_stamps_are_checked_the_same_way() -> None:
    assert stamp_of(_Ros1Message(3, 5)) == 3_000_000_005
    with pytest.raises(RosError, match=r"header\.stamp\.nsecs must be in"):
        stamp_of(_Ros1Message(3, 2_000_000_000))
    with pytest.raises(RosError, match=r"header\.stamp\.secs must be an integer"):
        stamp_of(_Ros1Message(3.5, 0))
