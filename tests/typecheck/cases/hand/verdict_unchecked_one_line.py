"""geo-unchecked on a chain written on one line (issue 20): mypy drops a message
repeated on a line, so two calls leaving the same check to the runtime were reported
once. Each call's report is its own: the second and later on a line say which."""
# mypy: enable-error-code="geo-unchecked"

from typing import Literal, TypeVar

from geotypes import PoseCoord, PositionCoord

P = [1.0, 2.0, 3.0]
T = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
C = TypeVar("C", bound=str)


def use(p: PositionCoord[Literal["e"], str, str, str, str]) -> int:
    return 0


def a_chain_on_one_line(s: str) -> None:
    p = PositionCoord("e", "C", "f", "D", "r", P)
    q = PositionCoord(s, "D", "g", "E", "r", P)
    q2 = PositionCoord(s, "E", "h", "F", "r", P)
    # E[geo-unchecked]: PositionCoord.compose: cannot check statically that the point of the argument equals the reference point of the subject: str is not a literal name (the runtime checks it)
    # E[geo-unchecked]: PositionCoord.compose: cannot check statically that the point of the argument equals the reference point of the subject: str is not a literal name (the runtime checks it) (the 2nd such call on this line)
    p.compose(q).compose(q2)
    # E[geo-unchecked]: PoseCoord: cannot check statically that the coordinate frame equals the reference orientation frame: str is not a literal name (the runtime checks it)
    # E[geo-unchecked]: PoseCoord: cannot check statically that the coordinate frame equals the reference orientation frame: str is not a literal name (the runtime checks it) (the 2nd such call on this line)
    # E[geo-unchecked]: PoseCoord: cannot check statically that the coordinate frame equals the reference orientation frame: str is not a literal name (the runtime checks it) (the 3rd such call on this line)
    (PoseCoord("e", "a", "C", "f", "b", "D", s, T), PoseCoord("e", "a", "C", "f", "b", "D", s, T), PoseCoord("e", "a", "C", "f", "b", "D", s, T))
    # E[geo-unchecked]: use: cannot check statically that the point of argument 'p' equals the point of parameter 'p': str is not a literal name (the runtime checks it)
    # E[geo-unchecked]: use: cannot check statically that the point of argument 'p' equals the point of parameter 'p': str is not a literal name (the runtime checks it) (the 2nd such call on this line)
    use(q), use(q)
    for _ in range(2):  # a loop's body checked again by mypy: one report per call still
        # E[geo-unchecked]: PositionCoord.compose: cannot check statically that the point of the argument equals the reference point of the subject: str is not a literal name (the runtime checks it)
        p.compose(q)
        # E[geo-unchecked]: use: cannot check statically that the point of argument 'p' equals the point of parameter 'p': str is not a literal name (the runtime checks it)
        use(q)
