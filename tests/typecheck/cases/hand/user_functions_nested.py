"""A name type variable nested in another generic: the elements are checked too.

A user function's parameter may hold its relations one level down: the elements
of a ``list``, ``Sequence``, ``Iterable``, ``tuple[X, ...]`` or set, the values of
a ``dict`` or ``Mapping``, the positions of a fixed ``tuple``. The elements of a
display (``[a_b, c_b]``) or of a variable of a collection type bind the type
variables as arguments do, in order; messages name "an element of argument
'xs'" (or "element 1 of argument 'pair'" for a fixed tuple's position).
``@geotypes.checked`` reads the same elements at run time.
"""

from collections.abc import Iterable, Mapping, Sequence
from typing import Literal, TypeVar

from typing_extensions import reveal_type

import geotypes
from geotypes import PoseCoord, PositionCoord

C = TypeVar("C", bound=str)
P = TypeVar("P", bound=str)
F = TypeVar("F", bound=str)

Base = Literal["base"]
Offset = PositionCoord[C, C, P, P, F]


@geotypes.checked
def centroid(offsets: list[Offset[C, P, F]], reference: Offset[C, P, F]) -> Offset[C, P, F]:
    """Offsets of one point from one reference point, in one frame."""
    return reference


@geotypes.checked
def first(offsets: Sequence[Offset[C, P, F]]) -> Offset[C, P, F]:
    return offsets[0]


@geotypes.checked
def total(offsets: Iterable[Offset[C, P, F]] | None = None) -> None:
    pass


@geotypes.checked
def in_base(offsets: tuple[PositionCoord[C, C, Base, Base, Base], ...]) -> C:
    return offsets[0].point


@geotypes.checked
def chain(pair: tuple[PoseCoord[C, C, C, P, P, P, P], PoseCoord[P, P, P, F, F, F, F]]) -> F:
    return pair[1].ref_point


@geotypes.checked
def by_name(offsets: Mapping[str, Offset[C, P, F]]) -> Offset[C, P, F]:
    return next(iter(offsets.values()))


def _offset(point: str, ref: str, frame: str = "r") -> PositionCoord[str, str, str, str, str]:
    return PositionCoord(point, point, ref, ref, frame, [1.0, 0.0, 0.0])


IDENTITY = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
E_F = PositionCoord("e", "e", "f", "f", "r", [1.0, 0.0, 0.0])
E_F2 = PositionCoord("e", "e", "f", "f", "r", [0.0, 1.0, 0.0])
G_F = PositionCoord("g", "g", "f", "f", "r", [1.0, 0.0, 0.0])
E_BASE = PositionCoord("e", "e", "base", "base", "base", [1.0, 0.0, 0.0])
T_B = PoseCoord("t", "t", "t", "b", "b", "b", "b", IDENTITY)
B_W = PoseCoord("b", "b", "b", "w", "w", "w", "w", IDENTITY)


def correct_list_display() -> None:
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['e'], Literal['f'], Literal['f'], Literal['r']]"
    reveal_type(centroid([E_F, E_F2], E_F))


def correct_variables_of_collection_types() -> None:
    offsets = [E_F, E_F2]
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['e'], Literal['f'], Literal['f'], Literal['r']]"
    reveal_type(first(offsets))
    centroid(offsets, E_F2)
    # N: Revealed type is "Literal['e']"
    reveal_type(in_base((E_BASE, E_BASE)))
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['e'], Literal['f'], Literal['f'], Literal['r']]"
    reveal_type(by_name({"x": E_F, "y": E_F2}))
    named = {"x": E_F}
    # N: Revealed type is "geotypes.PositionCoord[Literal['e'], Literal['e'], Literal['f'], Literal['f'], Literal['r']]"
    reveal_type(by_name(named))


def correct_optional_and_iterable() -> None:
    total()
    total(None)
    total([E_F, E_F2])


def correct_fixed_tuple() -> None:
    # N: Revealed type is "Literal['w']"
    reveal_type(chain((T_B, B_W)))
    pair = (T_B, B_W)
    # N: Revealed type is "Literal['w']"
    reveal_type(chain(pair))


def broken_element_against_element() -> None:
    # E[geo-point]: centroid: the point of an element of argument 'offsets' must equal the point of another element of argument 'offsets' (expected "e", given "g")
    # E[geo-body]: centroid: the body of an element of argument 'offsets' must equal the body of another element of argument 'offsets' (expected "e", given "g")
    centroid([E_F, G_F], E_F)


def broken_argument_against_element() -> None:
    offsets = [E_F, E_F2]
    # E[geo-point]: centroid: the point of argument 'reference' must equal the point of an element of argument 'offsets' (expected "e", given "g")
    # E[geo-body]: centroid: the body of argument 'reference' must equal the body of an element of argument 'offsets' (expected "e", given "g")
    centroid(offsets, G_F)


def broken_element_against_literal() -> None:
    # E[geo-point]: in_base: the reference point of an element of argument 'offsets' must equal the reference point of the elements of parameter 'offsets' (expected "base", given "f")
    # E[geo-body]: in_base: the reference body of an element of argument 'offsets' must equal the reference body of the elements of parameter 'offsets' (expected "base", given "f")
    # E[geo-coord-frame]: in_base: the coordinate frame of an element of argument 'offsets' must equal the coordinate frame of the elements of parameter 'offsets' (expected "base", given "r")
    in_base((E_F,))


def broken_iterable_display() -> None:
    # E[geo-point]: total: the point of an element of argument 'offsets' must equal the point of another element of argument 'offsets' (expected "e", given "g")
    # E[geo-body]: total: the body of an element of argument 'offsets' must equal the body of another element of argument 'offsets' (expected "e", given "g")
    total([E_F, G_F])


def broken_mapping_values() -> None:
    # E[geo-point]: by_name: the point of a value of argument 'offsets' must equal the point of another value of argument 'offsets' (expected "e", given "g")
    # E[geo-body]: by_name: the body of a value of argument 'offsets' must equal the body of another value of argument 'offsets' (expected "e", given "g")
    by_name({"x": E_F, "y": G_F})


def broken_fixed_tuple() -> None:
    # E[geo-point]: chain: the point of element 1 of argument 'pair' must equal the reference point of element 0 of argument 'pair' (expected "b", given "t")
    # E[geo-point]: chain: the orientation frame of element 1 of argument 'pair' must equal the reference point of element 0 of argument 'pair' (expected "b", given "t")
    # E[geo-point]: chain: the body of element 1 of argument 'pair' must equal the reference point of element 0 of argument 'pair' (expected "b", given "t")
    chain((T_B, T_B))


def static_unknown_names_in_elements(name: str) -> None:
    centroid([E_F, _offset(name, "f")], E_F)


def runtime_unknown_names_in_elements() -> None:
    centroid([E_F, _offset("g", "f")], E_F)


@geotypes.checked
def deeper(groups: list[list[Offset[C, P, F]]], reference: Offset[C, P, F]) -> None:
    """Relations two levels down: left to mypy (which joins their names)."""


@geotypes.checked
def keyed(by_offset: dict[Offset[C, P, F], int], reference: Offset[C, P, F]) -> None:
    """A name variable in a mapping's key: left to mypy."""


def static_deeper_nesting_is_mypy_s() -> None:
    # E[list-item]: List item 0 has incompatible type "PositionCoord[Literal['g'], Literal['g'], Literal['f'], Literal['f'], Literal['r']]"; expected "PositionCoord[Literal['e'], Literal['e'], Literal['f'], Literal['f'], Literal['r']]"
    deeper([[E_F], [G_F]], E_F)
    keyed({}, E_F)
