"""What temporal queries return and take: ``Stamped``, ``Difference``, ``Readiness``.

Standard library only (``import geotypes`` stays free of numpy). Contract:
``shared/design/time.md``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Generic, TypeVar

__all__ = ["Difference", "Readiness", "Stamped"]

R = TypeVar("R", covariant=True)


class Stamped(Generic[R]):
    """A relation and the stamps it holds at: ``.relation`` (a single relation, or a
    batch of N for N query stamps) and ``.stamp`` (integer nanoseconds: an int, or an
    int64 array of N; ``None`` for a result of static relations only). ``.source``
    says how an estimate was made (``None`` otherwise). Immutable."""

    __slots__ = ("_relation", "_source", "_stamp")
    _relation: R
    _stamp: Any
    _source: str | None

    def __init__(self, relation: R, stamp: Any, source: str | None = None) -> None:
        object.__setattr__(self, "_relation", relation)
        object.__setattr__(self, "_stamp", stamp)
        object.__setattr__(self, "_source", source)

    @property
    def relation(self) -> R:
        """The relation (or batch of N relations) at the stamps."""
        return self._relation

    @property
    def stamp(self) -> Any:
        """The stamps used (int or int64 array), or None for static relations only."""
        return self._stamp

    @property
    def source(self) -> str | None:
        """How an estimate was made ("finite difference of ... over [t1, t2]"), or None."""
        return self._source

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"Stamped is immutable: cannot set {name!r}")

    def __repr__(self) -> str:
        return (
            f"Stamped(relation={self._relation!r}, stamp={self._stamp!r}, source={self._source!r})"
        )


class Difference:
    """A declared finite difference of stored poses over ``interval_ns`` nanoseconds,
    centred on the query stamp: the estimate of a velocity with no stored twist."""

    __slots__ = ("_interval_ns",)
    _interval_ns: int

    def __init__(self, interval_ns: int) -> None:
        value = interval_ns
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
        object.__setattr__(self, "_interval_ns", int(value))

    @property
    def interval_ns(self) -> int:
        """The interval in nanoseconds (positive)."""
        return self._interval_ns

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"Difference is immutable: cannot set {name!r}")

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Difference):
            return NotImplemented
        return self._interval_ns == other._interval_ns

    def __hash__(self) -> int:
        return hash(("Difference", self._interval_ns))

    def __repr__(self) -> str:
        return f"Difference(interval_ns={self._interval_ns})"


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
