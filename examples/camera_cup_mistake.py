"""A camera on a robot arm locates a cup, with the hand-eye calibration the wrong way round.

Same chain as camera_cup.py, but the calibration toolbox reports the pose of
the *flange* w.r.t. the *camera* (the tool's "camera-to-gripper" convention),
and the script composes it as if it were the pose of the camera w.r.t. the
flange. ``X.compose(Y)`` needs Y to start where X ends: the reference of
``flange_wrt_camera`` is the camera's (c,[c])|Camera, but ``flange_wrt_world``
starts at the flange's (f,[f])|Flange. The numbers would compose silently into
a wrong cup position; mypy with the geotypes plugin rejects the line (point,
orientation frame and body all differ), and run anyway it raises the first of
the same messages. The fix: ``flange_wrt_camera.inverse().compose(...)``.
"""

import numpy as np
from numpy.typing import NDArray

from geotypes import Frame, PoseCoord

# The frames: an origin and axes under one name, fixed to a body.
WORLD = Frame("w", "World")
BASE = Frame("b", "Base")
LINK1 = Frame("j1", "Link1")
LINK2 = Frame("j2", "Link2")
FLANGE = Frame("f", "Flange")
CAMERA = Frame("c", "Camera")


def homogeneous(axis: str, angle: float, offset: tuple[float, float, float]) -> NDArray[np.float64]:
    """[R p; 0 1] with R a rotation of ``angle`` radians about ``axis`` ("y" or "z")."""
    c, s = np.cos(angle), np.sin(angle)
    rotation = {
        "y": [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        "z": [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }[axis]
    t = np.eye(4)
    t[:3, :3] = rotation
    t[:3, 3] = offset
    return t


# The robot's base, bolted to the floor 1 m along x of the world frame.
base_wrt_world = PoseCoord.of(BASE, WORLD, homogeneous("z", 0.0, (1.0, 0.0, 0.0)))

# Forward kinematics for the joint angles read from the encoders (radians).
q1, q2, q3 = np.pi / 6, -np.pi / 8, np.pi / 3
link1_wrt_base = PoseCoord.of(LINK1, BASE, homogeneous("z", q1, (0.0, 0.0, 0.30)))
link2_wrt_link1 = PoseCoord.of(LINK2, LINK1, homogeneous("y", q2, (0.0, 0.0, 0.20)))
flange_wrt_link2 = PoseCoord.of(FLANGE, LINK2, homogeneous("y", q3, (0.45, 0.0, 0.0)))
flange_wrt_base = flange_wrt_link2.compose(link2_wrt_link1).compose(link1_wrt_base)
flange_wrt_world = flange_wrt_base.compose(base_wrt_world)

# Hand-eye calibration, as the toolbox reports it: the flange w.r.t. the camera.
flange_wrt_camera = PoseCoord.of(
    FLANGE,
    CAMERA,
    [[0.0, 0.0, -1.0, 0.04], [0.0, 1.0, 0.0, 0.0], [1.0, 0.0, 0.0, -0.05], [0.0, 0.0, 0.0, 1.0]],
)
# The mistake: used as if it were the camera w.r.t. the flange.
camera_wrt_world = flange_wrt_camera.compose(
    flange_wrt_world  # expect: geo-point, geo-orientation-frame, geo-body
)

# Run anyway, the line above raises; without geotypes the script would go on to map the
# camera's measurement of the cup through this pose, into a wrong cup position.
np.set_printoptions(precision=3, suppress=True)
print("camera w.r.t. world (wrong):\n", np.asarray(camera_wrt_world))
