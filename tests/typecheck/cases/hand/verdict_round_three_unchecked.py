"""geo-unchecked of reliability round three (issue 20): a pinned frame whose two slots
hold the same type variable is checked (equal, whatever it stands for), so it is not
reported as left to the runtime; a plain str still is."""
# mypy: enable-error-code="geo-unchecked"

from typing import TypeVar

from geotypes import PoseCoord

T = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
Child = TypeVar("Child", bound=str)
Parent = TypeVar("Parent", bound=str)


def same_type_variable(child: Child, parent: Parent) -> None:
    PoseCoord(child, child, child, parent, parent, parent, parent, T)


def a_str_is_unknown(child: Child, parent: str) -> None:
    # E[geo-unchecked]: PoseCoord: cannot check statically that the coordinate frame equals the reference orientation frame: str is not a literal name (the runtime checks it)
    PoseCoord(child, child, child, parent, parent, parent, parent, T)
