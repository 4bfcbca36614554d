"""``@geotypes.checked`` and roles (third edition): a role in a slot is a name variable.

Every slot annotated with one role (a ``typing.NewType`` over ``str``) must carry the
same string in one call; the runtime cannot know which role a string stands for, so
two different roles are not required to differ, and a role annotated once constrains
nothing. The case files (``tests/typecheck/cases/hand/roles_*.py``) show the static
side; here the run-time rule, against the strings.
"""

from __future__ import annotations

from typing import NewType

import pytest
from hypothesis import given
from hypothesis import strategies as st

import geotypes
from geotypes import PositionCoord, SemanticError

BaseFrame = NewType("BaseFrame", str)
OdomFrame = NewType("OdomFrame", str)
MobileBase = NewType("MobileBase", BaseFrame)

InBase = PositionCoord[str, str, str, str, BaseFrame]
InOdom = PositionCoord[str, str, str, str, OdomFrame]


def position(frame: str, point: str = "e") -> PositionCoord[str, str, str, str, str]:
    return PositionCoord(point, "C", "f", "D", frame, [1.0, 0.0, 0.0])


@geotypes.checked
def pair(a: InBase, b: InBase) -> None:
    pass


@geotypes.checked
def across(a: InBase, b: InOdom) -> None:
    pass


@geotypes.checked
def bare(frame: BaseFrame, a: InBase) -> InBase:
    return a


def test_one_role_two_strings_refused_with_the_variable_message() -> None:
    with pytest.raises(SemanticError) as caught:
        pair(position("base_link"), position("odom"))
    assert str(caught.value) == (
        "pair: the coordinate frame of argument 'b' must equal the coordinate frame of "
        'argument \'a\' (expected "base_link", given "odom")'
    )
    assert caught.value.code == "geo-coord-frame"


def test_different_roles_are_not_required_to_differ() -> None:
    across(position("base_link"), position("base_link"))  # two roles configured alike
    across(position("base_link"), position("odom"))


def test_a_bare_name_typed_by_a_role_binds_it() -> None:
    assert bare(BaseFrame("base_link"), position("base_link")).coord_frame == "base_link"
    with pytest.raises(SemanticError, match="must equal the argument 'frame'"):
        bare(BaseFrame("base_link"), position("odom"))


def test_a_newtype_of_a_role_is_a_role_of_its_own() -> None:
    @geotypes.checked
    def derived(a: InBase, b: PositionCoord[str, str, str, str, MobileBase]) -> None:
        pass

    derived(position("base_link"), position("mobile"))  # not the same variable


def test_the_result_carries_the_role_of_the_arguments() -> None:
    @geotypes.checked
    def moved(a: InBase) -> InBase:
        return position("elsewhere")

    with pytest.raises(SemanticError, match="coordinate frame of the result"):
        moved(position("base_link"))


@given(st.text(min_size=1), st.text(min_size=1))
def test_pair_accepts_exactly_equal_strings(first: str, second: str) -> None:
    """Against string equality (the contract: at run time the strings are compared)."""
    if first == second:
        pair(position(first), position(second))
    else:
        with pytest.raises(SemanticError):
            pair(position(first), position(second))
