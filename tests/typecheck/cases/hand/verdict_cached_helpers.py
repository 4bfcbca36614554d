"""A helper generic over names under ``functools.cache`` or ``functools.lru_cache``
(issue 20): the cache's wrapper hid the helper's signature, so its calls had no
names (``PositionCoord[Any, ...]``) and a wrong chain built from them passed. The
call is checked as a call of the helper itself."""

import functools
from typing import TypeVar

from typing_extensions import reveal_type

from geotypes import PositionCoord

P = [1.0, 2.0, 3.0]
Child = TypeVar("Child", bound=str)
Parent = TypeVar("Parent", bound=str)


@functools.cache
def link(child: Child, parent: Parent) -> PositionCoord[Child, Child, Parent, Parent, Parent]:
    return PositionCoord(child, child, parent, parent, parent, P)


@functools.lru_cache(maxsize=None)  # noqa: UP033 (the form under test)
def bounded(child: Child, parent: Parent) -> PositionCoord[Child, Child, Parent, Parent, Parent]:
    return PositionCoord(child, child, parent, parent, parent, P)


@functools.lru_cache
def bare(child: Child, parent: Parent) -> PositionCoord[Child, Child, Parent, Parent, Parent]:
    return PositionCoord(child, child, parent, parent, parent, P)


def correct_cached_helpers_keep_their_names() -> None:
    # N: Revealed type is "geotypes.PositionCoord[Literal['a'], Literal['a'], Literal['b'], Literal['b'], Literal['b']]"
    reveal_type(link("a", "b"))
    # N: Revealed type is "geotypes.PositionCoord[Literal['a'], Literal['a'], Literal['b'], Literal['b'], Literal['b']]"
    reveal_type(bounded("a", "b"))
    # N: Revealed type is "geotypes.PositionCoord[Literal['a'], Literal['a'], Literal['b'], Literal['b'], Literal['b']]"
    reveal_type(bare("a", "b"))
    link("a", "b").compose(bounded("b", "b"))  # correct: no error


def broken_chains_of_cached_helpers() -> None:
    # E[geo-point]: PositionCoord.compose: the point of the argument must equal the reference point of the subject (expected "b", given "c")
    # E[geo-body]: PositionCoord.compose: the body of the argument must equal the reference body of the subject (expected "b", given "c")
    # E[geo-coord-frame]: PositionCoord.compose: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "b", given "d")
    link("a", "b").compose(link("c", "d"))
    # E[geo-point]: PositionCoord.compose: the point of the argument must equal the reference point of the subject (expected "b", given "c")
    # E[geo-body]: PositionCoord.compose: the body of the argument must equal the reference body of the subject (expected "b", given "c")
    # E[geo-coord-frame]: PositionCoord.compose: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "b", given "d")
    bounded("a", "b").compose(bare("c", "d"))
    # E[call-arg]: Too many arguments for "link"
    link("a", "b", "c")
    link.cache_clear()  # the wrapper's own methods stay mypy's
