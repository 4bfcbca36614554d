"""What temporal queries return and take: ``Stamped``, ``Difference``, ``Readiness``.

Standard library only (``import geotypes`` stays free of numpy). Contract:
``shared/design/time.md``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Generic, TypeVar

__all__ = ["Difference", "Readiness", "Stamped"]

R = TypeVar("R", covariant=True)


@dataclass(frozen=True)
class Stamped(Generic[R]):
    """A relation and the stamps it holds at: ``.relation`` (a single relation, or a
    batch of N for N query stamps) and ``.stamp`` (integer nanoseconds: an int, or an
    int64 array of N; ``None`` for a result of static relations only). ``.source``
    says how an estimate was made (``None`` otherwise)."""

    relation: R
    stamp: Any
    source: str | None = None


@dataclass(frozen=True)
class Difference:
    """A declared finite difference of stored poses over ``interval_ns`` nanoseconds,
    centred on the query stamp: the estimate of a velocity with no stored twist."""

    interval_ns: int

    def __post_init__(self) -> None:
        value = self.interval_ns
        if isinstance(value, bool) or not hasattr(value, "__index__") or int(value) <= 0:
            from geotypes.graph._time_errors import TimeStampError
            from geotypes.rules import format_time

            raise TimeStampError(
                format_time(
                    "geo-time-stamp",
                    operation="Difference",
                    what="interval_ns (a positive interval)",
                    value=repr(value),
                ),
                operation="Difference",
                value=value,
            )
        object.__setattr__(self, "interval_ns", int(value))


@dataclass(frozen=True)
class Readiness:
    """Whether a query can be answered now: truthy when it can; otherwise ``missing``
    names the series still missing samples (with full semantics) and ``reason`` says why
    (for message filters that wait until every needed series has data)."""

    ready: bool
    missing: tuple[str, ...] = ()
    reason: str = ""

    def __bool__(self) -> bool:
        return self.ready
