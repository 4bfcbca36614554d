"""``@geotypes.checked`` at run time: what the case files cannot show.

The case files (``tests/typecheck/cases/hand/user_functions*.py``) show that the
decorator raises mypy's message on the line mypy flags; here: the return
annotation, variadic parameters, when the annotations are read, and bad input.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Mapping, Sequence
from typing import Literal, TypeVar

import pytest
from hypothesis import given
from hypothesis import strategies as st

import geotypes
from geotypes import PositionCoord, SemanticError

C = TypeVar("C", bound=str)
V = TypeVar("V", Literal["left"], Literal["right"])
Base = Literal["base"]


def position(
    point: str, ref_point: str, frame: str = "r"
) -> PositionCoord[str, str, str, str, str]:
    return PositionCoord(point, point, ref_point, ref_point, frame, [1.0, 0.0, 0.0])


def test_the_result_is_checked_against_the_return_annotation() -> None:
    @geotypes.checked
    def moved(p: PositionCoord[C, C, Base, Base, Base]) -> PositionCoord[C, C, Base, Base, Base]:
        return position("elsewhere", "base", "base")  # type: ignore[return-value]

    with pytest.raises(SemanticError) as caught:
        moved(position("e", "base", "base"))
    assert str(caught.value) == (
        "moved: the point of the result must equal the point of argument 'p' "
        '(expected "e", given "elsewhere")'
    )
    assert caught.value.code == "geo-point"


def test_a_literal_return_annotation() -> None:
    @geotypes.checked
    def at_base(
        p: PositionCoord[str, str, str, str, str],
    ) -> PositionCoord[str, str, Base, Base, str]:
        return p  # type: ignore[return-value]

    assert at_base(position("e", "base")).names == ("e", "e", "base", "base", "r")
    with pytest.raises(
        SemanticError,
        match=r"^at_base: the reference point of the result must "
        r"equal the reference point of the return type \(expected \"base\", "
        r"given \"f\"\)$",
    ):
        at_base(position("e", "f"))


def test_variadic_parameters_check_every_argument() -> None:
    @geotypes.checked
    def same_frame(
        *ps: PositionCoord[str, str, str, str, C], **named: PositionCoord[str, str, str, str, C]
    ) -> None:
        pass

    same_frame(position("a", "b"), position("c", "d"), extra=position("e", "f"))
    with pytest.raises(SemanticError, match="coordinate frame of argument 'ps' must equal"):
        same_frame(position("a", "b"), position("c", "d", "s"))
    with pytest.raises(SemanticError, match="coordinate frame of argument 'named' must equal"):
        same_frame(position("a", "b"), extra=position("c", "d", "s"))


def test_keyword_arguments_and_defaults() -> None:
    @geotypes.checked
    def pair(
        a: PositionCoord[C, C, str, str, str], b: PositionCoord[C, C, str, str, str] | None = None
    ) -> None:
        pass

    pair(position("e", "f"))
    pair(b=position("e", "g"), a=position("e", "f"))
    with pytest.raises(
        SemanticError,
        match=r"^pair: the point of argument 'b' must equal the point of argument 'a'",
    ):
        pair(b=position("x", "g"), a=position("e", "f"))


def test_a_constrained_type_variable_takes_one_constraint() -> None:
    @geotypes.checked
    def side(p: PositionCoord[V, V, str, str, str], q: PositionCoord[V, V, str, str, str]) -> None:
        pass

    side(position("left", "x"), position("left", "y"))  # names typed str: not checked
    with pytest.raises(SemanticError) as caught:
        side(position("left", "x"), position("right", "y"))
    assert str(caught.value) == (
        "side: the point of argument 'q' must equal the point of argument 'p' "
        '(expected "left", given "right")'
    )
    with pytest.raises(SemanticError) as caught:
        side(position("up", "x"), position("up", "y"))
    assert str(caught.value) == (
        "side: the point of argument 'p' must equal the point of parameter 'p' "
        '(expected one of "left", "right", given "up")'
    )


def test_a_bare_constrained_name_has_the_name_code() -> None:
    @geotypes.checked
    def mount(p: PositionCoord[V, V, str, str, str], side: V) -> None:
        pass

    mount(position("right", "x"), "right")
    with pytest.raises(SemanticError) as caught:
        mount(position("right", "x"), "up")
    assert caught.value.code == "geo-name"
    assert str(caught.value) == (
        "mount: the argument 'side' must equal the parameter 'side' "
        '(expected one of "left", "right", given "up")'
    )


def test_elements_of_collections_are_checked_in_order() -> None:
    @geotypes.checked
    def same(
        xs: Sequence[PositionCoord[C, C, str, str, str]], y: PositionCoord[C, C, str, str, str]
    ) -> None:
        pass

    same((position("e", "f"), position("e", "g")), position("e", "h"))
    same([], position("anything", "h"))  # nothing to compare with
    with pytest.raises(SemanticError) as caught:
        same(deque([position("e", "f"), position("x", "g")]), position("e", "h"))
    assert str(caught.value) == (
        "same: the point of an element of argument 'xs' must equal the point of another "
        'element of argument \'xs\' (expected "e", given "x")'
    )


def test_mapping_values_and_tuple_positions() -> None:
    @geotypes.checked
    def values(xs: Mapping[str, PositionCoord[C, C, Base, Base, str]]) -> C:
        return next(iter(xs.values())).point

    assert values({"a": position("e", "base")}) == "e"
    with pytest.raises(SemanticError, match="of a value of argument 'xs' must equal"):
        values({"a": position("e", "f")})

    @geotypes.checked
    def pair(
        xs: tuple[PositionCoord[C, C, str, str, str], PositionCoord[str, str, C, C, str]],
    ) -> None:
        pass

    pair((position("e", "f"), position("g", "e")))
    with pytest.raises(SemanticError) as caught:
        pair((position("e", "f"), position("g", "h")))
    assert str(caught.value) == (
        "pair: the reference point of element 1 of argument 'xs' must equal the point of "
        'element 0 of argument \'xs\' (expected "e", given "h")'
    )
    pair((position("e", "f"),))  # type: ignore[arg-type]  # another length: not this shape


def test_an_iterator_is_never_consumed() -> None:
    @geotypes.checked
    def count(xs: Iterable[PositionCoord[C, C, Base, Base, str]]) -> int:
        return sum(1 for _ in xs)

    assert count(iter([position("e", "f"), position("g", "h")])) == 2
    assert count(p for p in [position("e", "f")]) == 1
    with pytest.raises(SemanticError, match="reference point of an element of argument 'xs'"):
        count([position("e", "f")])


def test_a_wrong_kind_is_left_to_the_function() -> None:
    @geotypes.checked
    def first(p: PositionCoord[Base, str, str, str, str]) -> object:
        return p

    assert first(3) == 3  # type: ignore[arg-type]  # mypy's arg-type; no name to check


def test_annotations_are_read_at_the_first_call() -> None:
    @geotypes.checked
    def late(p: PositionCoord[Later, str, str, str, str]) -> None:  # type: ignore[name-defined]  # noqa: F821
        pass

    globals()["Later"] = Literal["e"]
    try:
        late(position("e", "f"))
        with pytest.raises(SemanticError, match=r"expected \"e\", given \"x\""):
            late(position("x", "f"))
        globals()["Later"] = Literal["x"]  # read once: a later change is not seen
        with pytest.raises(SemanticError, match=r"expected \"e\", given \"x\""):
            late(position("x", "f"))
    finally:
        del globals()["Later"]


def test_unresolvable_annotations_are_a_clear_error() -> None:
    @geotypes.checked
    def broken(p: Missing) -> None:  # type: ignore[name-defined]  # noqa: F821
        pass

    with pytest.raises(
        TypeError, match=r"^geotypes.checked: cannot resolve the annotations of broken"
    ):
        broken(position("e", "f"))


def test_only_callables_are_decorated() -> None:
    with pytest.raises(TypeError, match=r"geotypes\.checked decorates a function, given int"):
        geotypes.checked(3)  # type: ignore[type-var]


def test_the_decorated_function_keeps_its_name_and_result() -> None:
    @geotypes.checked
    def identity(p: PositionCoord[C, C, str, str, str]) -> PositionCoord[C, C, str, str, str]:
        """Its own docstring."""
        return p

    given = position("e", "f")
    assert identity(given) is given
    assert identity.__name__ == "identity"
    assert identity.__doc__ == "Its own docstring."


@given(
    st.lists(st.sampled_from("abc"), max_size=6),
    st.sampled_from([list, tuple, deque]),
)
def test_elements_bind_in_order_property(points: list[str], container: type) -> None:
    """A collection's elements bind one variable: the call raises exactly when two
    points differ, naming the first element that differs from the first one."""

    @geotypes.checked
    def same(xs: Sequence[PositionCoord[C, str, str, str, str]]) -> None:
        pass

    values = container(position(p, "r") for p in points)
    differing = [p for p in points if p != points[0]]
    if not differing:
        same(values)
        return
    with pytest.raises(SemanticError) as caught:
        same(values)
    assert str(caught.value) == (
        "same: the point of an element of argument 'xs' must equal the point of another "
        f'element of argument \'xs\' (expected "{points[0]}", given "{differing[0]}")'
    )
