"""Constrained type variables over names: each call takes one constraint.

``Side = TypeVar("Side", Literal["left"], Literal["right"])`` says "one of these
names, the same one everywhere". A call fitting a constraint keeps it (the
result is typed with that literal); a call mixing them, or giving a name no
constraint allows, is a broken equality in the usual words. A union of literals
in both slots gets the hint towards this pattern.
"""

from typing import Literal, TypeVar

from typing_extensions import reveal_type

import geotypes
from geotypes import PositionCoord

Side = TypeVar("Side", Literal["left"], Literal["right"])
P = [1.0, 0.0, 0.0]


@geotypes.checked
def grasp(
    finger: PositionCoord[Literal["tip"], Side, Literal["palm"], Side, Side],
    palm: PositionCoord[Literal["palm"], Side, Literal["wrist"], Side, Side],
) -> PositionCoord[Literal["tip"], Side, Literal["wrist"], Side, Side]:
    return finger.compose(palm)


@geotypes.checked
def hand(
    side: Side, palm: PositionCoord[Literal["palm"], Side, Literal["wrist"], Side, Side]
) -> Side:
    return side


def correct_one_constraint() -> None:
    finger = PositionCoord("tip", "left", "palm", "left", "left", P)
    palm = PositionCoord("palm", "left", "wrist", "left", "left", P)
    # N: Revealed type is "geotypes.PositionCoord[Literal['tip'], Literal['left'], Literal['wrist'], Literal['left'], Literal['left']]"
    reveal_type(grasp(finger, palm))
    # N: Revealed type is "Literal['right']"
    reveal_type(hand("right", PositionCoord("palm", "right", "wrist", "right", "right", P)))


def broken_constraints_mixed() -> None:
    finger = PositionCoord("tip", "left", "palm", "left", "left", P)
    palm = PositionCoord("palm", "right", "wrist", "right", "right", P)
    # E[geo-body]: grasp: the body of argument 'palm' must equal the body of argument 'finger' (expected "left", given "right")
    # E[geo-body]: grasp: the reference body of argument 'palm' must equal the reference body of argument 'finger' (expected "left", given "right")
    # E[geo-coord-frame]: grasp: the coordinate frame of argument 'palm' must equal the coordinate frame of argument 'finger' (expected "left", given "right")
    grasp(finger, palm)


def broken_name_outside_the_constraints() -> None:
    palm = PositionCoord("palm", "left", "wrist", "left", "left", P)
    # E[geo-name]: hand: the argument 'side' must equal the parameter 'side' (expected one of "left", "right", given "up")
    hand("up", palm)


def broken_bare_name_against_relation() -> None:
    palm = PositionCoord("palm", "left", "wrist", "left", "left", P)
    # E[geo-body]: hand: the body of argument 'palm' must equal the argument 'side' (expected "right", given "left")
    # E[geo-body]: hand: the reference body of argument 'palm' must equal the argument 'side' (expected "right", given "left")
    # E[geo-coord-frame]: hand: the coordinate frame of argument 'palm' must equal the argument 'side' (expected "right", given "left")
    hand("right", palm)


def static_union_in_both_slots(side: Literal["left", "right"]) -> None:
    finger = PositionCoord("tip", side, "palm", side, side, P)
    palm = PositionCoord("palm", side, "wrist", side, side, P)
    # E[geo-body]: grasp: the body of argument 'finger' must equal the body of parameter 'finger' (expected one of "left", "right", given "left" | "right")
    # E[geo-body]: grasp: the reference body of argument 'finger' must equal the reference body of parameter 'finger' (expected one of "left", "right", given "left" | "right")
    # E[geo-coord-frame]: grasp: the coordinate frame of argument 'finger' must equal the coordinate frame of parameter 'finger' (expected one of "left", "right", given "left" | "right")
    # N: hint: "left" | "right" is a union, and Side takes one of its constraints at a time; make the caller generic over Side too, or narrow the name first (if name == ...)
    # E[geo-body]: grasp: the body of argument 'palm' must equal the body of parameter 'palm' (expected one of "left", "right", given "left" | "right")
    # E[geo-body]: grasp: the reference body of argument 'palm' must equal the reference body of parameter 'palm' (expected one of "left", "right", given "left" | "right")
    # E[geo-coord-frame]: grasp: the coordinate frame of argument 'palm' must equal the coordinate frame of parameter 'palm' (expected one of "left", "right", given "left" | "right")
    grasp(finger, palm)


C = TypeVar("C", bound=str)


@geotypes.checked
def pair(
    a: PositionCoord[Literal["tip"], C, Literal["palm"], C, C],
    b: PositionCoord[Literal["tip"], C, Literal["palm"], C, C],
) -> None:
    pass


def static_union_with_a_bound_variable(side: Literal["left", "right"]) -> None:
    finger = PositionCoord("tip", side, "palm", side, side, P)
    # E[geo-body]: pair: the reference body of argument 'a' must equal the body of argument 'a' (expected "left" | "right", given "left" | "right")
    # N: hint: "left" | "right" is a union, so the two slots may hold different members; to say they hold the same one, use a constrained type variable (Name = TypeVar("Name", Literal["left"], Literal["right"])) or a generic function
    # E[geo-coord-frame]: pair: the coordinate frame of argument 'a' must equal the body of argument 'a' (expected "left" | "right", given "left" | "right")
    # E[geo-body]: pair: the body of argument 'b' must equal the body of argument 'a' (expected "left" | "right", given "left" | "right")
    # E[geo-body]: pair: the reference body of argument 'b' must equal the reference body of argument 'a' (expected "left" | "right", given "left" | "right")
    # E[geo-coord-frame]: pair: the coordinate frame of argument 'b' must equal the coordinate frame of argument 'a' (expected "left" | "right", given "left" | "right")
    pair(finger, finger)


def static_generic_caller(side: Side) -> None:
    finger = PositionCoord("tip", side, "palm", side, side, P)
    palm = PositionCoord("palm", side, "wrist", side, side, P)
    grasp(finger, palm)
