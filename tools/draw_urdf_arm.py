"""Draw the README's picture: examples/urdf_arm.py's robot and its tool-tip wrench.

``python tools/draw_urdf_arm.py`` writes ``docs/figures/urdf_arm.png`` with
``UrdfModel.plot`` (matplotlib: ``pip install 'geotypes-rigid[plot]'``). The drawing
is what tests/graph/test_graph_plot.py checks; the PNG itself is not compared, since
its bytes depend on the matplotlib version.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

from geotypes import WrenchCoord
from geotypes.urdf import load

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "figures" / "urdf_arm.png"


def main() -> None:
    robot = load(ROOT / "examples" / "panda.urdf")
    q = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]  # as examples/urdf_arm.py
    tip = "panda_hand_tcp"
    # `mypy` checks src with tools: it reads the runtime's classes (built from the table),
    # not the stubs, so the constructor is called untyped here.
    wrench: Any = WrenchCoord
    contact = wrench(tip, tip, "workpiece", tip, force=[0.0, 0.0, -5.0], torque=[0.0] * 3)
    ax = robot.plot(q, relations=[contact])
    ax.view_init(elev=20, azim=-40)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    ax.figure.savefig(OUT, dpi=100, bbox_inches="tight", metadata={"Software": None})
    print(f"wrote {OUT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
