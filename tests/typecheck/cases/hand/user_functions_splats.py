"""Splatted arguments of a user function: each parameter gets the item it receives.

``f(*pair)`` gives each parameter the item of the tuple that lands in it (a
list's item type for a list), ``*args`` every item, ``f(**named)`` the value of
the parameter's key; a splat whose items cannot be told is an unknown name,
never an error. ``@geotypes.checked`` sees the spread arguments, as Python
passes them.
"""

from typing import TypedDict, TypeVar

import geotypes
from geotypes import PositionCoord

C = TypeVar("C", bound=str)
P = TypeVar("P", bound=str)
Offset = PositionCoord[C, C, P, P, P]


class Named(TypedDict):
    a: PositionCoord[str, str, str, str, str]
    b: PositionCoord[str, str, str, str, str]


@geotypes.checked
def relative(a: Offset[C, P], b: Offset[C, P]) -> Offset[C, P]:
    return a


@geotypes.checked
def every(*offsets: Offset[C, P]) -> None:
    pass


E_F = PositionCoord("e", "e", "f", "f", "f", [1.0, 0.0, 0.0])
G_F = PositionCoord("g", "g", "f", "f", "f", [1.0, 0.0, 0.0])


def correct_splats() -> None:
    relative(*(E_F, E_F))
    relative(*[E_F, E_F])
    every(*(E_F, E_F), E_F)
    named = {"a": E_F, "b": E_F}
    relative(**named)


def broken_tuple_splat() -> None:
    # E[geo-point]: relative: the point of argument 'b' must equal the point of argument 'a' (expected "e", given "g")
    # E[geo-body]: relative: the body of argument 'b' must equal the body of argument 'a' (expected "e", given "g")
    relative(*(E_F, G_F))


def broken_splat_into_star_args() -> None:
    # E[geo-point]: every: the point of argument 'offsets' must equal the point of argument 'offsets' (expected "e", given "g")
    # E[geo-point]: every: the body of argument 'offsets' must equal the point of argument 'offsets' (expected "e", given "g")
    every(*(E_F, G_F))


def broken_list_splat_against_argument() -> None:
    # E[geo-point]: relative: the point of argument 'b' must equal the point of argument 'a' (expected "g", given "e")
    # E[geo-body]: relative: the body of argument 'b' must equal the body of argument 'a' (expected "g", given "e")
    relative(G_F, *[E_F])


def static_unknown_splats(named: Named, anything: list) -> None:  # type: ignore[type-arg]
    relative(**named)
    relative(*anything)
