"""A robot cell as a relation graph: ask for relations instead of chaining them by hand.

An arm (Base, Flange) carries a tool with a force-torque sensor (Tool: sensor
origin s, tool tip tcp); a calibrated camera sees a part lying on a table. The
graph stores each relation once, with its provenance, and derives:

1. the pose of the part in the gripper's frame (camera -> world -> arm -> tool);
2. the twist of the tool tip from the flange's twist (the tool is rigid on the
   flange: a declared zero twist, and the coincidence step of the change of point);
3. the sensed wrench at the tool tip, in the world frame;
4. the power of that wrench on the tool's motion w.r.t. the part.

Relations are built from frames (``PoseCoord.of(SENSOR, FLANGE, T)``) and the graph is
asked by frames too (``cell.pose(PART, TCP)``, ``cell.twist(TCP, PART, coord=WORLD)``).
Every query is typed by the plugin from its frames' literal names, so the operations on
its result are checked like any other (see robot_cell_mistake.py).
"""

import numpy as np

from geotypes import Frame, PoseCoord, RelationGraph, TwistCoord, WrenchCoord

WORLD = Frame("w", "World")
BASE = Frame("base", "Base")
FLANGE = Frame("fl", "Flange")
SENSOR = Frame("s", "Tool")  # the sensor's origin and axes, fixed to the Tool
TCP = Frame("tcp", "Tool")
CAMERA = Frame("cam", "Camera")
TABLE = Frame("table", "Table")
PART = Frame("part", "Part")


def transform(rotation_z: float, translation: list[float]) -> np.typing.NDArray[np.float64]:
    """A homogeneous transform: a turn about z (radians), then a translation (m)."""
    c, s = np.cos(rotation_z), np.sin(rotation_z)
    t = np.eye(4)
    t[:2, :2] = [[c, -s], [s, c]]
    t[:3, 3] = translation
    return t


def build() -> RelationGraph:
    """The cell: the relations as measured, calibrated or designed."""
    cell = RelationGraph()
    cell.attach("Tool", points=["s", "tcp"], orientation_frames=["s", "tcp"])
    cell.add(
        PoseCoord.of(BASE, WORLD, transform(0.0, [0.0, 0.0, 0.8])),
        static=True,
        source="cell layout",
    )
    cell.add(
        PoseCoord.of(FLANGE, BASE, transform(np.pi / 2, [0.4, 0.1, 0.5])),
        source="forward kinematics",
    )
    cell.add(
        PoseCoord.of(SENSOR, FLANGE, transform(0.0, [0.0, 0.0, 0.05])),
        static=True,
        source="tool drawing",
    )
    cell.add(
        PoseCoord.of(TCP, SENSOR, transform(0.0, [0.0, 0.0, 0.12])),
        static=True,
        source="tool drawing",
    )
    cell.add(
        PoseCoord.of(CAMERA, WORLD, transform(np.pi, [1.0, 0.0, 2.0])),
        static=True,
        source="hand-eye calibration 2026-03",
    )
    cell.add(
        PoseCoord.of(TABLE, WORLD, transform(0.0, [0.6, 0.0, 0.7])),
        static=True,
        source="cell layout",
    )
    cell.add(
        PoseCoord.of(PART, CAMERA, transform(0.3, [-0.45, -0.05, 1.2])),
        source="camera detection",
    )
    cell.rigid("Tool", "Flange")
    cell.rigid("Base", "World")
    cell.rigid("Table", "World")
    cell.rigid("Part", "Table")
    cell.add(
        TwistCoord.of(FLANGE, BASE, linear=[0.05, 0.0, 0.0], angular=[0.0, 0.0, 0.2], coord=BASE),
        source="joint velocities and the arm's Jacobian",
    )
    cell.add(
        WrenchCoord.of(SENSOR, PART, force=[0.0, 1.5, -12.0], torque=[0.1, 0.0, 0.0], coord=SENSOR),
        source="force-torque sensor",
    )
    return cell


cell = build()
part_in_gripper = cell.pose(PART, TCP)
tip_twist = cell.twist(TCP, PART, coord=WORLD)
tip_wrench = cell.wrench(TCP, PART, coord=WORLD)
power = tip_twist.power(tip_wrench)

if __name__ == "__main__":
    np.set_printoptions(precision=3, suppress=True)
    print("part in the gripper's frame [tcp]:\n", np.asarray(part_in_gripper))
    print("tool-tip twist w.r.t. the part, in [w]:  ", np.asarray(tip_twist))
    print("sensed wrench at the tool tip, in [w]:   ", np.asarray(tip_wrench))
    print(f"power of the contact on the tool: {power:.3f} W")
    print()
    print(cell.explain("twist", TCP, PART, coord=WORLD))
