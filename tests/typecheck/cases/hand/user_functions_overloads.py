"""Overloaded user functions: each item mypy tries is checked slot by slot.

mypy tries an overloaded function's items in order and takes the first that
reports no error; each item with relations is loosened as a plain user function
is, and the plugin checks the call against the item being tried, so the first
item the names fit is chosen (its result is the call's type), and an item
without relations (``x: object``) takes what the others refuse. If no item fits,
the first item of the call's shape is reported in the usual words (as mypy
reports the first plausible item when none matches). Names not known statically
that fit several items choose none: the call is ``Any``, as mypy says of an
``Any`` argument. At run time ``@geotypes.checked`` decorates the implementation
and checks its own annotations: an implementation annotated with relations
checks what they say; one annotated ``object`` checks nothing (those mistakes
are static only).
"""

from typing import Literal, TypeVar, overload

from typing_extensions import reveal_type

import geotypes
from geotypes import PositionCoord

C = TypeVar("C", bound=str)
P = TypeVar("P", bound=str)
Offset = PositionCoord[C, C, P, P, P]
Base = Literal["base"]


@overload
def offset(a: Offset[C, P]) -> Offset[C, P]: ...
@overload
def offset(a: Offset[C, P], b: Offset[C, P]) -> Offset[C, P]: ...
@geotypes.checked
def offset(a: Offset[C, P], b: Offset[C, P] | None = None) -> Offset[C, P]:
    return a


@overload
def side(x: PositionCoord[Literal["l"], Literal["l"], Base, Base, Base]) -> Literal["left"]: ...
@overload
def side(x: PositionCoord[Literal["r"], Literal["r"], Base, Base, Base]) -> Literal["right"]: ...
@geotypes.checked
def side(x: object) -> str:
    return "left" if getattr(x, "point", None) == "l" else "right"


E_F = PositionCoord("e", "e", "f", "f", "f", [1.0, 0.0, 0.0])
G_F = PositionCoord("g", "g", "f", "f", "f", [1.0, 0.0, 0.0])
LEFT = PositionCoord("l", "l", "base", "base", "base", [1.0, 0.0, 0.0])
RIGHT = PositionCoord("r", "r", "base", "base", "base", [1.0, 0.0, 0.0])


def correct_the_item_of_the_call() -> None:
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['e'], Literal['f'], Literal['f'], Literal['f']]"
    reveal_type(offset(E_F))
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['e'], Literal['f'], Literal['f'], Literal['f']]"
    reveal_type(offset(E_F, E_F))


def correct_names_choose_the_item() -> None:
    # N: Revealed type is "Literal['left']"
    reveal_type(side(LEFT))
    # N: Revealed type is "Literal['right']"
    reveal_type(side(RIGHT))


def broken_no_item_fits() -> None:
    # E[geo-point]: offset: the point of argument 'b' must equal the point of argument 'a' (expected "e", given "g")
    # E[geo-body]: offset: the body of argument 'b' must equal the body of argument 'a' (expected "e", given "g")
    offset(E_F, G_F)


def static_no_item_fits_the_first_is_reported() -> None:
    # E[geo-point]: side: the point of argument 'x' must equal the point of parameter 'x' (expected "l", given "e")
    # E[geo-body]: side: the body of argument 'x' must equal the body of parameter 'x' (expected "l", given "e")
    # E[geo-point]: side: the reference point of argument 'x' must equal the reference point of parameter 'x' (expected "base", given "f")
    # E[geo-body]: side: the reference body of argument 'x' must equal the reference body of parameter 'x' (expected "base", given "f")
    # E[geo-coord-frame]: side: the coordinate frame of argument 'x' must equal the coordinate frame of parameter 'x' (expected "base", given "f")
    side(E_F)


def static_unknown_names(name: str) -> None:
    # N: Revealed type is "Any"
    reveal_type(side(PositionCoord(name, name, "base", "base", "base", [1.0, 0.0, 0.0])))


@overload
def describe(x: PositionCoord[Literal["l"], Literal["l"], Base, Base, Base]) -> Literal["left"]: ...
@overload
def describe(x: object) -> str: ...
@geotypes.checked
def describe(x: object) -> str:
    return "left" if getattr(x, "point", None) == "l" else "something"


def correct_an_item_without_relations_takes_the_rest() -> None:
    # N: Revealed type is "Literal['left']"
    reveal_type(describe(LEFT))
    # N: Revealed type is "str"
    reveal_type(describe(E_F))
    # N: Revealed type is "str"
    reveal_type(describe(3))
