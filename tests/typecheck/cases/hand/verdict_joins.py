"""Lists, dicts and joins of relations with different names (issue 9).

mypy joins two instances of one generic class with different invariant arguments to
``object``, and no plugin hook reaches a join. With the plugin, the names are covariant
for mypy (``geotypes_mypy._variance``), so a join keeps the names that agree and makes
the others ``str``: unknown names, accepted, left to the runtime, and reported by
geo-unchecked. Annotating the list with the union of its members keeps every name."""
# mypy: enable-error-code="geo-unchecked"

from typing import Literal

from typing_extensions import reveal_type

from geotypes import AnyPositionCoord, PositionCoord

P = [1.0, 2.0, 3.0]
AtoB = PositionCoord[Literal["a"], Literal["A"], Literal["b"], Literal["B"], Literal["r"]]
BtoC = PositionCoord[Literal["b"], Literal["B"], Literal["c"], Literal["C"], Literal["r"]]


def correct_unannotated_list_of_different_names() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    b_c = PositionCoord("b", "B", "c", "C", "r", P)
    # N: Revealed type is "list[geotypes.PositionCoord[str, str, str, str, Literal['r']]]"
    reveal_type([a_b, b_c])
    for r in [a_b, b_c]:
        # N: Revealed type is "geotypes.PositionCoord[str, str, str, str, Literal['r']]"
        reveal_type(r.inverse())


def correct_unannotated_dict_and_max() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    b_c = PositionCoord("b", "B", "c", "C", "r", P)
    by_name = {"a_b": a_b, "b_c": b_c}
    # N: Revealed type is "list[geotypes.PositionCoord[str, str, str, str, Literal['r']]]"
    reveal_type([r.inverse() for r in by_name.values()])
    # N: Revealed type is "geotypes.PositionCoord[str, str, str, str, Literal['r']]"
    reveal_type(max(a_b, b_c, key=lambda r: r.point))


def correct_names_that_agree_stay_literal() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    c_b = PositionCoord("c", "C", "b", "B", "r", P)
    for r in [a_b, c_b]:
        # N: Revealed type is "geotypes.PositionCoord[Literal['b'], Literal['B'], str, str, Literal['r']]"
        reveal_type(r.inverse())


def correct_list_of_any_names() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    b_c = PositionCoord("b", "B", "c", "C", "r", P)
    relations: list[AnyPositionCoord] = [a_b, b_c]
    for r in relations:
        # N: Revealed type is "geotypes.PositionCoord[Any, Any, Any, Any, Any]"
        reveal_type(r.inverse())


def correct_list_of_a_union() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    b_c = PositionCoord("b", "B", "c", "C", "r", P)
    relations: list[AtoB | BtoC] = [a_b, b_c]
    for r in relations:
        # N: Revealed type is "geotypes.PositionCoord[Literal['b'], Literal['B'], Literal['a'], Literal['A'], Literal['r']] | geotypes.PositionCoord[Literal['c'], Literal['C'], Literal['b'], Literal['B'], Literal['r']]"
        reveal_type(r.inverse())


def correct_list_of_the_same_names() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    # N: Revealed type is "list[geotypes.PositionCoord[Literal['a'], Literal['A'], Literal['b'], Literal['B'], Literal['r']]]"
    reveal_type([a_b, a_b.compose(PositionCoord("b", "B", "b", "B", "r", P))])


def correct_a_wider_annotation_accepts_a_literal() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    wider: PositionCoord[
        Literal["a", "x"], Literal["A"], Literal["b"], Literal["B"], Literal["r"]
    ] = a_b
    # N: Revealed type is "geotypes.PositionCoord[Literal['a'] | Literal['x'], Literal['A'], Literal['b'], Literal['B'], Literal['r']]"
    reveal_type(wider)


def static_a_joined_name_is_left_to_the_runtime() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    b_c = PositionCoord("b", "B", "c", "C", "r", P)
    c_d = PositionCoord("c", "C", "d", "D", "r", P)
    for r in [a_b, b_c]:
        # E[geo-unchecked]: PositionCoord.compose: cannot check statically that the point of the argument equals the reference point of the subject: str is not a literal name (the runtime checks it)
        # E[geo-unchecked]: PositionCoord.compose: cannot check statically that the body of the argument equals the reference body of the subject: str is not a literal name (the runtime checks it)
        r.compose(c_d)


def static_a_name_that_agrees_is_still_checked() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    c_d = PositionCoord("c", "C", "d", "D", "r", P)
    in_s = PositionCoord("b", "B", "x", "X", "s", P)
    for r in [a_b, c_d]:
        # E[geo-unchecked]: PositionCoord.compose: cannot check statically that the point of the argument equals the reference point of the subject: str is not a literal name (the runtime checks it)
        # E[geo-unchecked]: PositionCoord.compose: cannot check statically that the body of the argument equals the reference body of the subject: str is not a literal name (the runtime checks it)
        # E[geo-coord-frame]: PositionCoord.compose: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "r", given "s")
        r.compose(in_s)


def static_a_wider_annotation_refuses_another_literal() -> None:
    x_b = PositionCoord("x", "A", "b", "B", "r", P)
    # E[assignment]: Incompatible types in assignment (expression has type "PositionCoord[Literal['x'], Literal['A'], Literal['b'], Literal['B'], Literal['r']]", variable has type "PositionCoord[Literal['a'], Literal['A'], Literal['b'], Literal['B'], Literal['r']]")
    narrow: AtoB = x_b  # noqa: F841


def broken_a_union_member_is_still_checked() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    b_c = PositionCoord("b", "B", "c", "C", "r", P)
    in_s = PositionCoord("b", "B", "y", "Y", "s", P)
    relations: list[AtoB | BtoC] = [a_b, b_c]
    for r in relations:
        # E[geo-coord-frame]: PositionCoord.compose: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "r", given "s")
        # E[geo-point]: PositionCoord.compose: the point of the argument must equal the reference point of the subject (expected "c", given "b")
        # E[geo-body]: PositionCoord.compose: the body of the argument must equal the reference body of the subject (expected "C", given "B")
        r.compose(in_s)
