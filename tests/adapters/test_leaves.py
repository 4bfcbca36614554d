"""Adapters are leaves: the core never imports them, and each works without the others'
optional dependencies (blocked here in a fresh interpreter), saying how to install its own."""

from __future__ import annotations

import subprocess
import sys
import textwrap


def run(code: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)],
        capture_output=True,
        text=True,
        check=False,
        timeout=120,
    )


def test_core_imports_no_adapter_and_no_optional_dependency() -> None:
    done = run(
        """
        import sys
        import numpy as np
        import geotypes
        geotypes.PoseCoord("a", "a", "A", "b", "b", "B", "b", np.eye(4)).compose
        adapters = ("geotypes.urdf", "geotypes.ros", "scipy", "rosbags")
        print([m for m in adapters if m in sys.modules])
        """
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"


def test_urdf_and_ros_messages_work_without_scipy_or_rosbags() -> None:
    done = run(
        """
        import sys
        sys.modules["scipy"] = None  # importing them now fails
        sys.modules["rosbags"] = None
        import numpy as np
        from geotypes import OrientationCoord
        from geotypes.urdf import load
        from geotypes.ros import from_twist_stamped, read_tf
        model = load('<robot name="r"><link name="a"/><link name="b"/><joint name="j" '
                     'type="prismatic"><parent link="a"/><child link="b"/></joint></robot>')
        print(np.asarray(model.pose("b", "a", [0.5]))[0, 3])
        try:
            read_tf("nowhere")
        except ImportError as error:
            print(error)
        try:
            OrientationCoord.from_scipy("a", "A", "b", "B", "b", object())
        except ImportError as error:
            print(error)
        """
    )
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0] == "0.5"
    assert lines[1] == "reading bags needs rosbags: pip install 'geotypes-rigid[ros]'"
    assert lines[2] == "scipy rotations need scipy: pip install 'geotypes-rigid[scipy]'"
