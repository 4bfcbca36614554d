"""A robot, its camera and a seen object: a chain of frames, asked for the gripper in the object.

The idea of pytransform3d's TransformManager example (a graph of transforms between
named frames, asked for a transform no one stored), in frames: each frame is one name
for a point, its axes and its body (``Frame("camera")``), each relation is built from
two frames (``PoseCoord.of(frame, ref, T)``: the pose of ``frame`` w.r.t. ``ref``, in
``ref``) and each query names two frames (``graph.pose(frame, ref)``). The graph
chains the stored poses (inverting where needed) and every name is checked by mypy:
a pose stored the wrong way round composes with the wrong neighbours and is refused.

1. the gripper w.r.t. the robot's base (forward kinematics gives it), the camera
   w.r.t. the base (its mount), the object w.r.t. the camera (a pose estimate);
2. the graph derives the gripper w.r.t. the object, and the object w.r.t. the base;
3. the same chain by hand: ``gripper_in_base.compose(camera_in_base.inverse())...``
   (written first the other way round, it was refused by mypy: compose takes the
   pose of the subject's reference w.r.t. a third frame).
"""

import numpy as np

from geotypes import Frame, PoseCoord, RelationGraph

BASE = Frame("robot_base")
GRIPPER = Frame("gripper")
CAMERA = Frame("camera")
OBJECT = Frame("object")



def transform(axis: list[float], angle: float, translation: list[float]) -> np.typing.NDArray[np.float64]:
    """The 4x4 transform turning by ``angle`` about unit ``axis`` (Rodrigues), then moving."""
    k = np.asarray(axis) / np.linalg.norm(axis)
    skew = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    matrix = np.eye(4)
    matrix[:3, :3] = np.eye(3) + np.sin(angle) * skew + (1 - np.cos(angle)) * skew @ skew
    matrix[:3, 3] = translation
    return matrix


# The numbers: a gripper turned about a tilted axis, a camera 0.8 m above the base
# looking down, an object 0.6 m in front of the camera, turned by -0.5 rad about its z.
gripper_in_base = PoseCoord.of(GRIPPER, BASE, transform([0.3, -0.5, 0.8], 1.1, [0.4, -0.3, 0.5]))
camera_in_base = PoseCoord.of(CAMERA, BASE, transform([1.0, 0.0, 0.0], np.pi, [0.0, 0.0, 0.8]))
object_in_camera = PoseCoord.of(OBJECT, CAMERA, transform([0.0, 0.0, 1.0], -0.5, [0.1, 0.05, 0.6]))

graph = RelationGraph()
graph.add(gripper_in_base)
graph.add(camera_in_base)
graph.add(object_in_camera)

gripper_in_object = graph.pose(GRIPPER, OBJECT)  # the query no one stored
object_in_base = graph.pose(OBJECT, BASE)

# The same chain by hand, each step's names checked: the gripper w.r.t. the base,
# the base w.r.t. the camera (the mount inverted), the camera w.r.t. the object.
by_hand = gripper_in_base.compose(camera_in_base.inverse()).compose(object_in_camera.inverse())
assert np.allclose(np.asarray(by_hand), np.asarray(gripper_in_object))

np.set_printoptions(precision=4, suppress=True)
print("gripper w.r.t. the object:", gripper_in_object.names[:3], "in", gripper_in_object.names[3:6])
print(np.asarray(gripper_in_object))
print("object w.r.t. the base (m):", np.asarray(object_in_base)[:3, 3])
