"""The refusals of ``TemporalRelationGraph``: one ``SemanticError`` subclass per code.

Stdlib only. Every error carries ``.code`` (a code of ``rules.TIME_CODES``),
``.operation`` (``TemporalRelationGraph.pose``, ``...append``) and the structured
fields of the contract's table (``shared/design/time.md``); a field that does not
belong to a code is ``None``. Messages come from ``rules.format_time``.
"""

from __future__ import annotations

from typing import ClassVar

from geotypes._errors import SemanticError

__all__ = [
    "TimeDuplicateError",
    "TimeEmptyError",
    "TimeError",
    "TimeEstimateError",
    "TimeExtrapolationError",
    "TimeFixedBodyError",
    "TimeGapError",
    "TimeInterpolationError",
    "TimeMovingFrameError",
    "TimeOrderError",
    "TimeStampError",
    "TimeStaticError",
    "TimeWindowError",
]


class TimeError(SemanticError):
    """A refusal of ``TemporalRelationGraph``; ``code`` says which (``geo-time-...``).

    Fields (``None`` where a code has no such field): ``relation`` (the series, with its
    full semantics), ``requested``, ``oldest``, ``newest``, ``direction`` ("past" or
    "future"), ``before``, ``after``, ``index``, ``stamp``, ``oldest_kept``,
    ``fixed_body``, ``path``, ``needed``, ``window``, ``coord_frame``, ``value``,
    ``law``, ``allowed``.
    """

    time_code: ClassVar[str] = ""

    def __init__(
        self,
        message: str,
        *,
        operation: str,
        relation: str | None = None,
        requested: int | None = None,
        oldest: int | None = None,
        newest: int | None = None,
        direction: str | None = None,
        before: int | None = None,
        after: int | None = None,
        index: int | None = None,
        stamp: int | None = None,
        oldest_kept: int | None = None,
        fixed_body: str | None = None,
        path: tuple[str, ...] | None = None,
        needed: str | None = None,
        window: tuple[int, int] | None = None,
        coord_frame: str | None = None,
        value: object = None,
        law: str | None = None,
        allowed: tuple[str, ...] | None = None,
    ) -> None:
        super().__init__(message, code=self.time_code, operation=operation)
        self.relation = relation
        self.requested = requested
        self.oldest = oldest
        self.newest = newest
        self.direction = direction
        self.before = before
        self.after = after
        self.index = index
        self.stamp = stamp
        self.oldest_kept = oldest_kept
        self.fixed_body = fixed_body
        self.path = path
        self.needed = needed
        self.window = window
        self.coord_frame = coord_frame
        self.value = value
        self.law = law
        self.allowed = allowed


class TimeExtrapolationError(TimeError):
    time_code = "geo-time-extrapolation"


class TimeEmptyError(TimeError):
    time_code = "geo-time-empty"


class TimeGapError(TimeError):
    time_code = "geo-time-gap"


class TimeOrderError(TimeError):
    time_code = "geo-time-order"


class TimeWindowError(TimeError):
    time_code = "geo-time-window"


class TimeDuplicateError(TimeError):
    time_code = "geo-time-duplicate"


class TimeStaticError(TimeError):
    time_code = "geo-time-static"


class TimeFixedBodyError(TimeError):
    time_code = "geo-time-fixed-body"


class TimeEstimateError(TimeError):
    time_code = "geo-time-estimate"


class TimeMovingFrameError(TimeError):
    time_code = "geo-time-moving-frame"


class TimeStampError(TimeError):
    time_code = "geo-time-stamp"


class TimeInterpolationError(TimeError):
    time_code = "geo-time-interpolation"


for _cls in (TimeError, *TimeError.__subclasses__()):
    _cls.__module__ = "geotypes"
