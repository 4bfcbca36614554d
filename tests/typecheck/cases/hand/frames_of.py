"""<Relation>.of: frame-built relations have exactly the long form's literal types (every class)."""

from typing import Final

import numpy as np
from typing_extensions import reveal_type

import geotypes
from geotypes import Frame


def correct_every_class() -> None:
    f = Frame("f", "F")
    r = Frame("r", "R")
    c = Frame("c")
    # N: Revealed type is "geotypes.Position[Literal['f'], Literal['F'], Literal['r'], Literal['R']]"
    reveal_type(geotypes.Position("f", "F", "r", "R"))
    # N: Revealed type is "geotypes.Position[Literal['f'], Literal['F'], Literal['r'], Literal['R']]"
    reveal_type(geotypes.Position.of(f, r))
    # N: Revealed type is "geotypes.PositionCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(geotypes.PositionCoord("f", "F", "r", "R", "r", np.zeros(3)))
    # N: Revealed type is "geotypes.PositionCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(geotypes.PositionCoord.of(f, r, np.zeros(3)))
    # N: Revealed type is "geotypes.PositionCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.PositionCoord("f", "F", "r", "R", "c", np.zeros(3)))
    # N: Revealed type is "geotypes.PositionCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.PositionCoord.of(f, r, np.zeros(3), coord=c))
    # N: Revealed type is "geotypes.Orientation[Literal['f'], Literal['F'], Literal['r'], Literal['R']]"
    reveal_type(geotypes.Orientation("f", "F", "r", "R"))
    # N: Revealed type is "geotypes.Orientation[Literal['f'], Literal['F'], Literal['r'], Literal['R']]"
    reveal_type(geotypes.Orientation.of(f, r))
    # N: Revealed type is "geotypes.OrientationCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(geotypes.OrientationCoord("f", "F", "r", "R", "r", np.eye(3)))
    # N: Revealed type is "geotypes.OrientationCoord[Literal['f'], Literal['F'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(geotypes.OrientationCoord.of(f, r, np.eye(3)))
    # N: Revealed type is "geotypes.Pose[Literal['f'], Literal['f'], Literal['F'], Literal['r'], Literal['r'], Literal['R']]"
    reveal_type(geotypes.Pose("f", "f", "F", "r", "r", "R"))
    # N: Revealed type is "geotypes.Pose[Literal['f'], Literal['f'], Literal['F'], Literal['r'], Literal['r'], Literal['R']]"
    reveal_type(geotypes.Pose.of(f, r))
    # N: Revealed type is "geotypes.PoseCoord[Literal['f'], Literal['f'], Literal['F'], Literal['r'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(geotypes.PoseCoord("f", "f", "F", "r", "r", "R", "r", np.eye(4)))
    # N: Revealed type is "geotypes.PoseCoord[Literal['f'], Literal['f'], Literal['F'], Literal['r'], Literal['r'], Literal['R'], Literal['r']]"
    reveal_type(geotypes.PoseCoord.of(f, r, np.eye(4)))
    # N: Revealed type is "geotypes.LinearVelocity[Literal['f'], Literal['F'], Literal['R']]"
    reveal_type(geotypes.LinearVelocity("f", "F", "R"))
    # N: Revealed type is "geotypes.LinearVelocity[Literal['f'], Literal['F'], Literal['R']]"
    reveal_type(geotypes.LinearVelocity.of(f, r))
    # N: Revealed type is "geotypes.LinearVelocityCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.LinearVelocityCoord("f", "F", "R", "c", np.zeros(3)))
    # N: Revealed type is "geotypes.LinearVelocityCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.LinearVelocityCoord.of(f, r, np.zeros(3), coord=c))
    # N: Revealed type is "geotypes.AngularVelocity[Literal['F'], Literal['R']]"
    reveal_type(geotypes.AngularVelocity("F", "R"))
    # N: Revealed type is "geotypes.AngularVelocity[Literal['F'], Literal['R']]"
    reveal_type(geotypes.AngularVelocity.of(f, r))
    # N: Revealed type is "geotypes.AngularVelocityCoord[Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.AngularVelocityCoord("F", "R", "c", np.zeros(3)))
    # N: Revealed type is "geotypes.AngularVelocityCoord[Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.AngularVelocityCoord.of(f, r, np.zeros(3), coord=c))
    # N: Revealed type is "geotypes.Twist[Literal['f'], Literal['F'], Literal['R']]"
    reveal_type(geotypes.Twist("f", "F", "R"))
    # N: Revealed type is "geotypes.Twist[Literal['f'], Literal['F'], Literal['R']]"
    reveal_type(geotypes.Twist.of(f, r))
    # N: Revealed type is "geotypes.TwistCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.TwistCoord("f", "F", "R", "c", np.zeros(6)))
    # N: Revealed type is "geotypes.TwistCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.TwistCoord.of(f, r, np.zeros(6), coord=c))
    # N: Revealed type is "geotypes.Force[Literal['F'], Literal['R']]"
    reveal_type(geotypes.Force("F", "R"))
    # N: Revealed type is "geotypes.Force[Literal['F'], Literal['R']]"
    reveal_type(geotypes.Force.of(f, r))
    # N: Revealed type is "geotypes.ForceCoord[Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.ForceCoord("F", "R", "c", np.zeros(3)))
    # N: Revealed type is "geotypes.ForceCoord[Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.ForceCoord.of(f, r, np.zeros(3), coord=c))
    # N: Revealed type is "geotypes.Torque[Literal['f'], Literal['F'], Literal['R']]"
    reveal_type(geotypes.Torque("f", "F", "R"))
    # N: Revealed type is "geotypes.Torque[Literal['f'], Literal['F'], Literal['R']]"
    reveal_type(geotypes.Torque.of(f, r))
    # N: Revealed type is "geotypes.TorqueCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.TorqueCoord("f", "F", "R", "c", np.zeros(3)))
    # N: Revealed type is "geotypes.TorqueCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.TorqueCoord.of(f, r, np.zeros(3), coord=c))
    # N: Revealed type is "geotypes.Wrench[Literal['f'], Literal['F'], Literal['R']]"
    reveal_type(geotypes.Wrench("f", "F", "R"))
    # N: Revealed type is "geotypes.Wrench[Literal['f'], Literal['F'], Literal['R']]"
    reveal_type(geotypes.Wrench.of(f, r))
    # N: Revealed type is "geotypes.WrenchCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.WrenchCoord("f", "F", "R", "c", np.zeros(6)))
    # N: Revealed type is "geotypes.WrenchCoord[Literal['f'], Literal['F'], Literal['R'], Literal['c']]"
    reveal_type(geotypes.WrenchCoord.of(f, r, np.zeros(6), coord=c))


TOOL: Final = "tcp"


def static_frames_typed(name: str) -> None:
    # N: Revealed type is "geotypes.Frame[Literal['tcp'], Literal['Tool']]"
    reveal_type(Frame("tcp", "Tool"))
    # N: Revealed type is "geotypes.Frame[Literal['base'], Literal['base']]"
    reveal_type(Frame("base"))
    # N: Revealed type is "geotypes.Frame[Literal['base'], Literal['base']]"
    reveal_type(Frame("base", None))
    # N: Revealed type is "geotypes.Frame[Literal['tcp'], Literal['Tool']]"
    reveal_type(Frame(TOOL, body="Tool"))
    # N: Revealed type is "geotypes.Frame[Any, Any]"
    reveal_type(Frame(name))
    # N: Revealed type is "geotypes.PoseCoord[Any, Any, Any, Literal['b'], Literal['b'], Literal['b'], Literal['b']]"
    reveal_type(geotypes.PoseCoord.of(Frame(name), Frame("b"), np.eye(4)))
    # N: Revealed type is "list[geotypes.Frame[str, str]]"
    reveal_type([Frame("a"), Frame("b")])
    # N: Revealed type is "list[geotypes.Frame[Literal['a'], str]]"
    reveal_type([Frame("a", "A"), Frame("a", "B")])


def static_parts_and_unions(flag: bool) -> None:
    tcp, base = Frame("tcp", "Tool"), Frame("base")
    # N: Revealed type is "geotypes.TwistCoord[Literal['tcp'], Literal['Tool'], Literal['base'], Literal['tcp']]"
    reveal_type(geotypes.TwistCoord.of(tcp, base, linear=[1, 0, 0], angular=[0, 0, 1], coord=tcp))
    # N: Revealed type is "geotypes.WrenchCoord[Literal['tcp'], Literal['Tool'], Literal['base'], Literal['base']]"
    reveal_type(geotypes.WrenchCoord.of(tcp, base, force=[1, 0, 0], torque=[0, 0, 1], coord=base))
    either = tcp if flag else base
    # N: Revealed type is "geotypes.PoseCoord[Literal['tcp'] | Literal['base'], Literal['tcp'] | Literal['base'], Literal['Tool'] | Literal['base'], Literal['base'], Literal['base'], Literal['base'], Literal['base']]"
    reveal_type(geotypes.PoseCoord.of(either, base, np.eye(4)))
