"""Error codes silence exactly one family; geo-unchecked is opt-in."""
# mypy: enable-error-code="geo-unchecked"
# mypy: disable-error-code="geo-body"

from geotypes import PositionCoord


def static_ignores(name: str) -> None:
    subject = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
    wrong_point = PositionCoord("e2", "C", "e3", "C", "r", [0.5, 0.0, 0.0])
    subject.change_point(wrong_point)  # type: ignore[geo-point]
    wrong_body = PositionCoord("e2", "K", "e1", "C", "r", [0.5, 0.0, 0.0])
    subject.change_point(wrong_body)
    unknown = PositionCoord("e2", "C", name, "C", "r", [0.5, 0.0, 0.0])
    # E[geo-unchecked]: PositionCoord.change_point: cannot check statically that the reference point of the argument equals the point of the subject: str is not a literal name (the runtime checks it)
    subject.change_point(unknown)
