# requires-python: 3.11
"""Wrong verdict fixed (issue 20): a ``StrEnum`` with its own ``_generate_next_value_``
(upper case) was read as lower case, as ``StrEnum``'s own ``auto()`` is. Its members'
values are unknown to the checker now (the runtime checks them); ``StrEnum``'s own
``auto()`` is still the member's name in lower case."""

import enum

from typing_extensions import reveal_type

from geotypes import PositionCoord

P = [1.0, 2.0, 3.0]


class Upper(enum.StrEnum):
    @staticmethod
    def _generate_next_value_(name: str, start: int, count: int, last_values: list[str]) -> str:
        return name.upper()

    BASE = enum.auto()


class Lower(enum.StrEnum):
    BASE = enum.auto()


class UpperNames(enum.StrEnum):  # no members: a base that sets the rule
    @staticmethod
    def _generate_next_value_(name: str, start: int, count: int, last_values: list[str]) -> str:
        return name.upper()


class Inherits(UpperNames):
    BASE = enum.auto()


def values_of_auto() -> None:
    # N: Revealed type is "geotypes.PositionCoord[Any, Literal['C'], Literal['f'], Literal['D'], Literal['r']]"
    reveal_type(PositionCoord(Upper.BASE, "C", "f", "D", "r", P))
    # N: Revealed type is "geotypes.PositionCoord[Any, Literal['C'], Literal['f'], Literal['D'], Literal['r']]"
    reveal_type(PositionCoord(Inherits.BASE, "C", "f", "D", "r", P))
    # N: Revealed type is "geotypes.PositionCoord[Literal['base'], Literal['C'], Literal['f'], Literal['D'], Literal['r']]"
    reveal_type(PositionCoord(Lower.BASE, "C", "f", "D", "r", P))
    # the correct chain that the lower-case reading refused
    subject = PositionCoord("e", "C", Upper.BASE, "D", "r", P)
    subject.compose(PositionCoord("BASE", "D", "g", "E", "r", P))
