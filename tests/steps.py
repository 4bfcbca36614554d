"""A scenario of ordered steps, one test per step, so that pytest shows progress.

A scenario of several slow commands run one after another (a cold mypy run, an edit,
the daemon again, ...) written as one test is silent for as long as all of them take
(the README promises no stretch over 30 s without output). As one test per step,
pytest prints a dot after each. Each step runs once and in order, whichever test asks
for it first, so that a test run alone (``-k``) runs the steps before its own.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Generic, TypeVar

T = TypeVar("T")


class Steps(Generic[T]):
    """Named steps in the order they are added; ``steps[name]`` is that step's result."""

    def __init__(self) -> None:
        self._order: list[tuple[str, Callable[[], T]]] = []
        self._done: dict[str, T] = {}

    def add(self, name: str, run: Callable[[], T]) -> None:
        assert name not in self.names, f"step {name!r} twice"
        self._order.append((name, run))

    @property
    def names(self) -> list[str]:
        return [name for name, _ in self._order]

    def __getitem__(self, name: str) -> T:
        for earlier, run in self._order[: self.names.index(name) + 1]:
            if earlier not in self._done:
                self._done[earlier] = run()
        return self._done[name]
