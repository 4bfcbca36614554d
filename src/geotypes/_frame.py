"""``Frame``: one name for a point and its axes, fixed to a body (third edition).

Robot code names frames, not points and orientation frames apart: in tf and URDF a
frame is an origin, a set of axes and (by default) a body of its own. ``Frame(name,
body=None)`` is the point ``name`` and the orientation frame ``name``, fixed to ``body``
(a body called ``name`` when omitted, the ROS convention). Relations built from frames
(``PoseCoord.of(tcp, base, T)``) get exactly the names of the long form.

Standard library only: the plugin and the rules never need numpy to speak of frames.
Contract: ``shared/design/semantics.md``, "Third edition: frames and roles".
"""

from __future__ import annotations

from typing import Any, Generic, NoReturn, TypeVar

from geotypes import rules
from geotypes._errors import SemanticError

__all__ = ["Frame", "frame_names"]

_Name = TypeVar("_Name", bound=str)
_Body = TypeVar("_Body", bound=str)


def _checked(field: str, value: object) -> str:
    """``value`` if it is a non-empty string, else the table's ``geo-name`` error."""
    if isinstance(value, str) and value:
        return value
    got = rules.quote(value) if isinstance(value, str) else type(value).__name__
    raise SemanticError(
        rules.format_frame_name_error(field, got),
        code="geo-name",
        operation="Frame",
        given=value if isinstance(value, str) else None,
    )


class Frame(Generic[_Name, _Body]):
    """A frame: point and orientation frame ``name``, fixed to ``body`` (default ``name``).

    Immutable and hashable; two frames are equal when their names and bodies are.
    """

    __slots__ = ("_body", "_name")

    _name: _Name
    _body: _Body

    def __init__(self, name: _Name, body: _Body | None = None) -> None:
        object.__setattr__(self, "_name", _checked("name", name))
        object.__setattr__(self, "_body", name if body is None else _checked("body", body))

    @property
    def name(self) -> _Name:
        """The frame's point and orientation frame."""
        return self._name

    @property
    def body(self) -> _Body:
        """The body the frame is fixed to."""
        return self._body

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"Frame is immutable: cannot set {name!r}")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"Frame is immutable: cannot delete {name!r}")

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Frame):
            return NotImplemented
        return (self._name, self._body) == (other._name, other._body)

    def __hash__(self) -> int:
        return hash((Frame, self._name, self._body))

    def __repr__(self) -> str:
        if self._body == self._name:
            return f"Frame({self._name!r})"
        return f"Frame({self._name!r}, {self._body!r})"

    def __reduce__(self) -> tuple[Any, ...]:
        return (Frame, (self._name, self._body))


Frame.__module__ = "geotypes"  # shown as geotypes.Frame, the public name


#: ``coord`` not given (``None`` is a value the caller may pass by mistake).
ABSENT: Any = type("_Absent", (), {"__repr__": lambda self: "<absent>"})()


def frame_names(
    mapping: rules.FrameMapping, operation: str, frames: tuple[object, ...], coord: object
) -> tuple[str, ...]:
    """The long form's names of the relation ``mapping`` builds from ``frames``.

    ``frames`` are the positional Frame arguments (``frame``, ``ref``), ``coord`` the
    ``coord=`` argument or ``ABSENT``. A wrong count, an argument that is not a Frame
    (``geo-kind``), ``coord=`` missing where required or given where the coordinate
    frame is pinned or absent (``geo-coord-frame``) raise the table's messages, in
    that order.
    """
    if len(frames) != len(mapping.frames):
        raise TypeError(rules.format_frame_count_error(operation, mapping, len(frames)))
    given: dict[str, Frame[Any, Any]] = {}
    for param, value in zip(mapping.frames, frames, strict=True):
        given[param] = _frame(operation, param, value)
    if coord is ABSENT:
        if mapping.coord == "required":
            _coord_error(mapping, operation)
        if mapping.coord == "default":
            given["coord"] = given["ref"]
    elif mapping.coord in ("default", "required"):
        given["coord"] = _frame(operation, "coord", coord)
    else:
        _coord_error(mapping, operation)
    return tuple(
        given[operand]._name if field == "name" else given[operand]._body
        for operand, field in mapping.sources
    )


def _frame(operation: str, param: str, value: object) -> Frame[Any, Any]:
    if isinstance(value, Frame):
        return value
    raise SemanticError(
        rules.format_frame_kind_error(operation, param, type(value).__name__),
        code="geo-kind",
        operation=operation,
    )


def _coord_error(mapping: rules.FrameMapping, operation: str) -> NoReturn:
    raise SemanticError(
        rules.format_frame_coord_error(operation, mapping),
        code="geo-coord-frame",
        operation=operation,
    )
