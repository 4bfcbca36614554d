"""Thread safety of the graph stores: writers take a lock, readers need none.

A store (``RelationGraph``, and the temporal graph built on it) is safe to use
from several threads when it follows three rules with one ``Guard``:

1. **Every change** (add, remove, update, rigid, attach, append, ...) runs under
   ``with guard:`` (or a method decorated ``@writes``). Writers are serialised by
   the guard's re-entrant lock, and the guard's ``version`` is odd while one of
   them runs and moves on when it ends (nested writes count once).
2. **Structure readers that iterate** (``to_dict``, ``describe``, ``check``,
   planning, explain, ...) run under ``with guard.lock:`` (or ``@reads``): they
   see no writer halfway, and the lock is not a version change.
3. **Hot readers** (a query whose compiled plan is cached) take no lock: they
   call ``guard.read(attempt, locked)``. ``attempt()`` runs against the live
   state; its result counts only if the version was even before and unchanged
   after, that is if no writer ran meanwhile (a seqlock). Otherwise, or if it
   raised while a writer ran (a plan of a removed relation, a dict changed
   during iteration), it is retried, and after ``RETRIES`` attempts
   ``locked()`` runs under the lock, where no writer can interfere. A result is
   therefore always the answer of one state the store went through: never torn,
   never a foreign exception caused by a concurrent change. ``attempt`` returns
   ``MISS`` to go straight to ``locked`` (e.g. nothing cached yet).

Caches derived from the structure (plans, compiled code) are filled only under
the lock and dropped by writers, so a stale plan is never stored. Numbers never
reuse entry ids, so a stale plan cannot read another relation's numbers either.
The cost of a hot read is two attribute reads and a comparison.
"""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable
from typing import Any, Final, TypeVar, cast

__all__ = ["MISS", "RETRIES", "Guard", "reads", "writes"]

T = TypeVar("T")


class _Miss:
    __slots__ = ()

    def __repr__(self) -> str:
        return "MISS"


#: What ``attempt`` returns to ask for the locked path at once.
MISS: Final = _Miss()

#: Lock-free attempts before a reader takes the lock.
RETRIES = 3


class Guard:
    """A writer lock and a version (a seqlock): see the module docstring."""

    __slots__ = ("_depth", "lock", "version")

    def __init__(self) -> None:
        self.lock = threading.RLock()
        self.version = 0  # odd while a writer runs
        self._depth = 0

    def __enter__(self) -> None:
        self.lock.acquire()
        self._depth += 1
        if self._depth == 1:
            self.version += 1

    def __exit__(self, *exc: object) -> None:
        self._depth -= 1
        if self._depth == 0:
            self.version += 1
        self.lock.release()

    def read(self, attempt: Callable[[], Any], locked: Callable[[], T]) -> T:
        """``attempt()`` if no writer ran while it did, else ``locked()`` under the lock."""
        for _ in range(RETRIES):
            version = self.version
            if version & 1:
                break
            try:
                result = attempt()
            except Exception:
                if self.version == version:
                    raise  # its own error, not a concurrent change
                continue
            if result is MISS:
                break
            if self.version == version:
                return result  # type: ignore[no-any-return]
        with self.lock:
            return locked()


F = TypeVar("F", bound=Callable[..., Any])


def writes(method: F) -> F:
    """The method changes the store: it runs under ``with self._guard:`` (the store
    keeps its ``Guard`` as ``_guard``)."""

    @functools.wraps(method)
    def guarded(self: Any, *args: Any, **kwargs: Any) -> Any:
        with self._guard:
            return method(self, *args, **kwargs)

    return cast("F", guarded)


def reads(method: F) -> F:
    """The method reads the structure: it runs under ``with self._guard.lock:``."""

    @functools.wraps(method)
    def guarded(self: Any, *args: Any, **kwargs: Any) -> Any:
        with self._guard.lock:
            return method(self, *args, **kwargs)

    return cast("F", guarded)
