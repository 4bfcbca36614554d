"""The odometry node (examples/ros_odometry.py, frame ids from parameters, typed by roles):
each realistic mistake seeded into it is refused by mypy, with the code and the roles named.
One mypy run over every seeded copy; the measure of the node's static checks."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from geotypes import rules
from tests.typecheck.harness import OUTPUT

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "ros_odometry.py"

#: name -> (the correct text, the mistake, the error code and a phrase mypy must print)
SEEDS = {
    "twist_in_the_odom_frame": (
        "coord=BASE, linear=[RADIUS",
        "coord=ODOM, linear=[RADIUS",
        "geo-coord-frame",
        "to_odometry: the coordinate frame of argument 'twist' must equal the point of "
        "argument 'pose' (expected BaseFrame, given OdomFrame)",
    ),
    "twist_wrt_the_laser": (
        "body_twist = TwistCoord.of(\n        BASE, ODOM,",
        "body_twist = TwistCoord.of(\n        BASE, LASER,",
        "geo-body",
        "(expected OdomFrame, given LaserFrame)",
    ),
    "pose_inverted": (
        "pose = PoseCoord.of(\n        BASE, ODOM,",
        "pose = PoseCoord.of(\n        ODOM, BASE,",
        "geo-point",
        "to_odometry: the point of argument 'twist' must equal the point of argument 'pose'",
    ),
    "transposed_rotation": (
        "change_coordinate_frame(poses.relation[10].orientation())",
        "change_coordinate_frame(poses.relation[10].inverse().orientation())",
        "geo-coord-frame",
        "TwistCoord.change_coordinate_frame: the orientation frame of the argument must equal "
        "the coordinate frame of the subject (expected BaseFrame, given OdomFrame)",
    ),
    "frame_id_in_the_wrong_role": (
        "ODOM: Frame[OdomFrame, OdomFrame] = Frame(OdomFrame(",
        "ODOM: Frame[OdomFrame, OdomFrame] = Frame(BaseFrame(",
        "assignment",
        'variable has type "Frame[OdomFrame, OdomFrame]"',
    ),
    "integrating_another_pose": (
        "step = poses.relation[10].integrate(twists.relation[10], 0.1)",
        "step = laser_mount.integrate(twists.relation[10], 0.1)",
        "geo-body",
        "PoseCoord.integrate: the body of the argument must equal the body of the subject",
    ),
}


@pytest.mark.skipif(
    not hasattr(rules, "show_role"), reason="roles (semantics.md, third edition) are not merged yet"
)
def test_each_seeded_mistake_is_refused_by_mypy(tmp_path: Path) -> None:
    source = EXAMPLE.read_text(encoding="utf-8")
    for name, (correct, mistake, _, _) in SEEDS.items():
        assert source.count(correct) == 1, name
        (tmp_path / f"{name}.py").write_text(source.replace(correct, mistake), encoding="utf-8")
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy",
            "--config-file",
            str(ROOT / "pyproject.toml"),
            "--cache-dir",
            str(tmp_path / ".cache"),
            "--no-error-summary",
            "--show-error-codes",
            "--no-pretty",
            *sorted(str(p) for p in tmp_path.glob("*.py")),
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
        env={**os.environ, "MYPY_FORCE_COLOR": "0", "NO_COLOR": "1"},
    )
    if "Traceback" in done.stdout + done.stderr:
        pytest.fail(done.stdout + done.stderr)
    errors: dict[str, list[tuple[str, str]]] = {name: [] for name in SEEDS}
    for line in done.stdout.splitlines():
        match = OUTPUT.match(line)
        if match and match["severity"] == "error":
            errors[Path(match["path"]).stem].append((match["code"] or "", match["message"]))
    for name, (_, _, code, phrase) in SEEDS.items():
        assert any(c == code and phrase in m for c, m in errors[name]), (name, errors[name])
