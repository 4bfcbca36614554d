"""Forward kinematics of a UR5e-like arm, built by a helper over its DH table.

``dh_link`` is generic over names: each call keeps the literal names it is given,
so the chain composed from its results is checked link by link, as if every pose
had been written out with its names. The chain ends at the tool centre point
w.r.t. the base, the pose ``command`` takes: its parameter's annotation is an
operation's constraint too, checked by mypy at the call and, under
``@geotypes.checked``, at run time.
"""

from math import cos, pi, sin
from typing import Literal, NamedTuple, TypeVar

import numpy as np
from typing_extensions import LiteralString

import geotypes
from geotypes import Frame, PoseCoord

Child = TypeVar("Child", bound=LiteralString)
Parent = TypeVar("Parent", bound=LiteralString)

Tcp = Literal["tcp"]
Base = Literal["base"]
TcpInBase = PoseCoord[Tcp, Tcp, Literal["tool"], Base, Base, Base, Base]


class DH(NamedTuple):
    """One row of a standard Denavit-Hartenberg table (metres, radians)."""

    d: float
    a: float
    alpha: float


#: The UR5e's nominal table, joints 1 to 6.
UR5E = (
    DH(0.1625, 0.0, pi / 2),
    DH(0.0, -0.425, 0.0),
    DH(0.0, -0.3922, 0.0),
    DH(0.1333, 0.0, pi / 2),
    DH(0.0997, 0.0, -pi / 2),
    DH(0.0996, 0.0, 0.0),
)


@geotypes.checked
def dh_link(
    child: Child, parent: Parent, row: DH, q: float
) -> PoseCoord[Child, Child, Child, Parent, Parent, Parent, Parent]:
    """The pose of ``child``'s frame w.r.t. ``parent``'s: Rz(q) Tz(d) Tx(a) Rx(alpha)."""
    ct, st, ca, sa = cos(q), sin(q), cos(row.alpha), sin(row.alpha)
    matrix = [
        [ct, -st * ca, st * sa, row.a * ct],
        [st, ct * ca, -ct * sa, row.a * st],
        [0.0, sa, ca, row.d],
        [0.0, 0.0, 0.0, 1.0],
    ]
    return PoseCoord.of(Frame(child), Frame(parent), matrix)  # a frame per link body


@geotypes.checked
def command(target: TcpInBase) -> None:
    """Send the tool centre point's pose w.r.t. the base to the controller (printed)."""
    x, y, z = np.asarray(target.position()).round(4)
    print(f"tcp w.r.t. base: x={x:+.4f} y={y:+.4f} z={z:+.4f} m")


q = (0.0, -pi / 2, pi / 2, -pi / 2, -pi / 2, 0.0)  # joint angles, rad

flange_in_base = (
    dh_link("wrist3", "wrist2", UR5E[5], q[5])
    .compose(dh_link("wrist2", "wrist1", UR5E[4], q[4]))
    .compose(dh_link("wrist1", "forearm", UR5E[3], q[3]))
    .compose(dh_link("forearm", "upper_arm", UR5E[2], q[2]))
    .compose(dh_link("upper_arm", "shoulder", UR5E[1], q[1]))
    .compose(dh_link("shoulder", "base", UR5E[0], q[0]))
)
# The tool centre point, 0.15 m along the flange's z axis.
TOOL = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.15], [0.0, 0.0, 0.0, 1.0]]
tcp_in_flange = PoseCoord.of(Frame("tcp", "tool"), Frame("wrist3"), TOOL)
tcp_in_base = tcp_in_flange.compose(flange_in_base)
command(tcp_in_base)
