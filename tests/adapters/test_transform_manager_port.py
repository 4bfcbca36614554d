"""examples/transform_manager.py, the port of pytransform3d's TransformManager example in
frames, gives pytransform3d's numbers: the same transforms stored in a TransformManager
answer the same queries."""

from __future__ import annotations

import runpy
from pathlib import Path

import numpy as np
import pytest

transform_manager = pytest.importorskip("pytransform3d.transform_manager")

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "transform_manager.py"


def test_the_port_gives_pytransform3ds_numbers(capsys: pytest.CaptureFixture[str]) -> None:
    ran = runpy.run_path(str(EXAMPLE))
    capsys.readouterr()
    tm = transform_manager.TransformManager()
    # pytransform3d: add_transform(from, to, A2B) is the pose of "from" w.r.t. "to"
    for name in ("gripper_in_base", "camera_in_base", "object_in_camera"):
        pose = ran[name]
        tm.add_transform(pose.point, pose.ref_point, np.asarray(pose))
    for name, (frame, ref) in {
        "gripper_in_object": ("gripper", "object"),
        "object_in_base": ("object", "robot_base"),
    }.items():
        derived = ran[name]
        assert (derived.point, derived.ref_point) == (frame, ref)
        np.testing.assert_allclose(
            np.asarray(derived), tm.get_transform(frame, ref), rtol=0, atol=1e-12
        )
