"""Elements that cannot be read are unknown: never an error, geo-unchecked says so.

A generator, an iterator or a variable typed only ``Iterable`` may be consumed
once: neither the plugin nor ``@geotypes.checked`` reads its elements, so their
names are unchecked (``geo-unchecked``, opt-in, says where); so is a display with
a splat. A collection's elements whose names are plain ``str`` are checked at
run time.
"""
# mypy: enable-error-code="geo-unchecked"

from collections.abc import Iterable, Iterator
from typing import TypeVar

import geotypes
from geotypes import PositionCoord

C = TypeVar("C", bound=str)

E_F = PositionCoord("e", "e", "f", "f", "r", [1.0, 0.0, 0.0])
G_F = PositionCoord("g", "g", "f", "f", "r", [1.0, 0.0, 0.0])


@geotypes.checked
def same_point(offsets: Iterable[PositionCoord[C, C, str, str, str]]) -> None:
    pass


def correct_generator_is_not_read() -> None:
    # E[geo-unchecked]: same_point: cannot check the names in argument 'offsets': Generator is not a list, tuple, set or mapping (neither mypy nor the runtime reads its elements)
    same_point(o for o in (E_F, G_F))


def _iterator_is_not_read(offsets: Iterator[PositionCoord[str, str, str, str, str]]) -> None:
    # E[geo-unchecked]: same_point: cannot check the names in argument 'offsets': Iterator is not a list, tuple, set or mapping (neither mypy nor the runtime reads its elements)
    same_point(offsets)


def correct_splat_in_display() -> None:
    rest = [E_F]
    # E[geo-unchecked]: same_point: cannot check the names in argument 'offsets': mypy does not know the elements of a splat (the runtime checks them)
    same_point([E_F, *rest])


def correct_iterator_value() -> None:
    _iterator_is_not_read(iter([E_F, G_F]))


def static_iterable_variable(offsets: Iterable[PositionCoord[str, str, str, str, str]]) -> None:
    # E[geo-unchecked]: same_point: cannot check the names in argument 'offsets': Iterable is not a list, tuple, set or mapping (neither mypy nor the runtime reads its elements)
    same_point(offsets)


def static_unknown_element(name: str) -> None:
    # E[geo-unchecked]: same_point: cannot check statically that the body of an element of argument 'offsets' equals the point of the same element of argument 'offsets': str is not a literal name (the runtime checks it)
    same_point([PositionCoord("e", name, "f", "f", "r", [1.0, 0.0, 0.0])])


def runtime_unknown_element() -> None:
    static_unknown_element("g")
