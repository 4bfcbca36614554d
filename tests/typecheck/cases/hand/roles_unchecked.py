"""geo-unchecked (opt-in) reports a role compared with a literal or a plain ``str``:
unknown statically, compared at run time, as for any name the checker cannot know."""
# mypy: enable-error-code="geo-unchecked"

from typing import NewType

import geotypes
from geotypes import OrientationCoord, PoseCoord, PositionCoord

BaseFrame = NewType("BaseFrame", str)
MobileBase = NewType("MobileBase", BaseFrame)

CONFIG: dict[str, str] = {"base": "base_link"}
BASE = BaseFrame(CONFIG["base"])
MOBILE = MobileBase(BASE)

P = [1.0, 2.0, 3.0]
IDENTITY = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
T = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]


@geotypes.checked
def publish(pose: PoseCoord[str, str, str, BaseFrame, BaseFrame, str, BaseFrame]) -> None:
    pass


def correct_role_against_literal(name: str = "base_link") -> None:
    a = PositionCoord("e", "C", "f", "D", BASE, P)
    # E[geo-unchecked]: PositionCoord.compose: cannot check statically that the coordinate frame of the argument equals the coordinate frame of the subject: BaseFrame is not a literal name (the runtime checks it)
    a.compose(PositionCoord("f", "D", "g", "E", "base_link", P))
    # E[geo-unchecked]: PositionCoord.compose: cannot check statically that the coordinate frame of the argument equals the coordinate frame of the subject: str is not a literal name (the runtime checks it)
    a.compose(PositionCoord("f", "D", "g", "E", name, P))
    # E[geo-unchecked]: OrientationCoord: cannot check statically that the coordinate frame equals the reference orientation frame: BaseFrame is not a literal name (the runtime checks it)
    OrientationCoord("a", "C", "base_link", "D", BASE, IDENTITY)
    # E[geo-unchecked]: PositionCoord.compose: cannot check statically that the coordinate frame of the argument equals the coordinate frame of the subject: MobileBase is not a literal name (the runtime checks it)
    a.compose(PositionCoord("f", "D", "g", "E", MOBILE, P))


def correct_literal_where_a_role_is_annotated() -> None:
    pose = PoseCoord("t", "t", "Tool", "base_link", "base_link", "Base", "base_link", T)
    # E[geo-unchecked]: publish: cannot check statically that the reference point of argument 'pose' equals the reference point of parameter 'pose': BaseFrame is not a literal name (the runtime checks it)
    # E[geo-unchecked]: publish: cannot check statically that the reference orientation frame of argument 'pose' equals the reference orientation frame of parameter 'pose': BaseFrame is not a literal name (the runtime checks it)
    # E[geo-unchecked]: publish: cannot check statically that the coordinate frame of argument 'pose' equals the coordinate frame of parameter 'pose': BaseFrame is not a literal name (the runtime checks it)
    publish(pose)
    publish(PoseCoord("t", "t", "Tool", BASE, BASE, "Base", BASE, T))
    publish(PoseCoord("t", "t", "Tool", MOBILE, MOBILE, "Base", MOBILE, T))
