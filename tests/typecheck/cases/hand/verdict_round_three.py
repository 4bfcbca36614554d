"""Wrong verdicts of reliability round three (issue 20), each fixed:

- a graph query whose names come from a splat was typed with the stubs' own type
  variables (``_LitPoint``), and the next operation refused with those in the message;
- a ``bytes`` literal as a name was accepted (the runtime refuses it), and ``b""`` was
  reported as ``""``;
- a positional-only parameter was named ``None`` in messages ("argument None");
- under --strict, a geo error in a returned chain added a follow-on [no-any-return];
- a helper generic over names called with a ``str`` name was refused where literal
  names are annotated (an assignment, a return), though unknown names are accepted;
- an ``async`` helper generic over names returned ``str`` names: a wrong chain passed;
- a pinned-frame mismatch between two type variables at construction in a helper
  was only geo-unchecked;
- ``integrate`` refused a twist whose coordinate frame is a union each member of which
  makes it one of the three forms.
"""

from typing import Literal, TypeVar

from typing_extensions import reveal_type

from geotypes import PoseCoord, PositionCoord, RelationGraph, TwistCoord

P = [1.0, 2.0, 3.0]
T = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]

E = PositionCoord[Literal["e"], Literal["C"], Literal["f"], Literal["D"], Literal["r"]]


def graph_query_from_a_splat(g: RelationGraph, names: list[str]) -> None:
    tip = PoseCoord("tcp", "t", "Tool", "b", "b", "Base", "b", T)
    queried = g.pose(*tip.names[:6])
    # N: Revealed type is "geotypes.PoseCoord[Literal['tcp'], Literal['t'], Literal['Tool'], Literal['b'], Literal['b'], Literal['Base'], Literal['b']]"
    reveal_type(queried)
    queried.inverse().compose(tip)  # correct: no error
    # E[geo-point]: PoseCoord.compose: the point of the argument must equal the reference point of the subject (expected "b", given "tcp")
    # E[geo-orientation-frame]: PoseCoord.compose: the orientation frame of the argument must equal the reference orientation frame of the subject (expected "b", given "t")
    # E[geo-body]: PoseCoord.compose: the body of the argument must equal the reference body of the subject (expected "Base", given "Tool")
    # N: hint: these operands fit PoseCoord.compose with the inverse of the argument
    # N: hint: these operands fit PoseCoord.compose with the inverse of the subject
    queried.compose(queried)
    # N: Revealed type is "geotypes.PoseCoord[Any, Any, Any, Any, Any, Any, Any]"
    reveal_type(g.pose(*names))  # a list's items: unknown names, never an error
    g.pose(*names).compose(tip)


def bytes_are_not_names() -> None:
    # E[geo-name]: PositionCoord: the point must be a non-empty name, given bytes
    PositionCoord(b"e", "C", "f", "D", "r", P)
    # E[geo-name]: PositionCoord: the point must be a non-empty name, given bytes
    PositionCoord(b"", "C", "f", "D", "r", P)


def publish(p: E, /) -> None: ...


class Node:
    def send(self, p: E, /, q: E) -> None: ...

    @classmethod
    def make(cls, p: E, /) -> None: ...

    @staticmethod
    def stat(p: E, /) -> None: ...


def positional_only_parameters_are_named() -> None:
    wrong = PositionCoord("x", "C", "f", "D", "r", P)
    # E[geo-point]: publish: the point of argument 'p' must equal the point of parameter 'p' (expected "e", given "x")
    publish(wrong)
    # E[geo-point]: Node.send: the point of argument 'p' must equal the point of parameter 'p' (expected "e", given "x")
    Node().send(wrong, PositionCoord("e", "C", "f", "D", "r", P))
    # E[geo-point]: Node.make: the point of argument 'p' must equal the point of parameter 'p' (expected "e", given "x")
    Node.make(wrong)
    # E[geo-point]: Node.stat: the point of argument 'p' must equal the point of parameter 'p' (expected "e", given "x")
    Node.stat(wrong)


def integrate_with_a_union_each_member_a_form(
    frame: Literal["r", "w"], bad: Literal["r", "x"], point: Literal["e", "f"]
) -> None:
    """Each member of the union makes the twist one of the three forms: fine (the union
    rule), although no single form fits the union itself."""
    pose = PoseCoord("e", "r", "C", "f", "w", "D", "w", T)
    pose.integrate(TwistCoord("e", "C", "D", frame, [0.0] * 6), 0.1)  # body or mixed
    pose.integrate(TwistCoord(point, "C", "D", "w", [0.0] * 6), 0.1)  # mixed or spatial
    # E[geo-coord-frame]: PoseCoord.integrate: the argument must be a body twist (point "e", coordinate frame "r"), a mixed twist (point "e", coordinate frame "w") or a spatial twist (point "f", coordinate frame "w"); given point "e", coordinate frame "r" | "x"
    pose.integrate(TwistCoord("e", "C", "D", bad, [0.0] * 6), 0.1)
    # E[geo-point]: PoseCoord.integrate: the argument must be a body twist (point "e", coordinate frame "r"), a mixed twist (point "e", coordinate frame "w") or a spatial twist (point "f", coordinate frame "w"); given point "e" | "f", coordinate frame "r" | "w"
    pose.integrate(TwistCoord(point, "C", "D", frame, [0.0] * 6), 0.1)  # ("f", "r"): none


EG = PositionCoord[Literal["e"], Literal["C"], Literal["g"], Literal["E"], Literal["r"]]


def broken_chain_returned() -> EG:
    """Under --strict, a geo error in a returned chain is the one error: the call has
    the result its names say, not Any (no follow-on [no-any-return])."""
    a = PositionCoord("e", "C", "f", "D", "r", P)
    b = PositionCoord("x", "D", "g", "E", "r", P)
    # E[geo-point]: PositionCoord.compose: the point of the argument must equal the reference point of the subject (expected "f", given "x")
    return a.compose(b)


Child = TypeVar("Child", bound=str)
Parent = TypeVar("Parent", bound=str)
AB = PositionCoord[Literal["a"], Literal["a"], Literal["b"], Literal["b"], Literal["b"]]


def link(child: Child, parent: Parent) -> PositionCoord[Child, Child, Parent, Parent, Parent]:
    return PositionCoord(child, child, parent, parent, parent, P)


def helper_called_with_a_str_name(name: str) -> AB:
    """A str name is unknown in a helper's result too: accepted in an assignment and a
    return where literal names are annotated (the contract), as a constructor's is."""
    assigned: AB = link("a", name)
    # N: Revealed type is "geotypes.PositionCoord[Literal['a'], Literal['a'], Any, Any, Any]"
    reveal_type(link("a", name))
    assigned.inverse()
    return link("a", name)


async def async_link(child: Child, parent: Parent) -> PositionCoord[Child, Child, Parent, Parent, Parent]:
    return PositionCoord(child, child, parent, parent, parent, P)


async def async_helpers_keep_their_names() -> None:
    """An ``async`` helper generic over names: awaited, its result has the call's names."""
    a = await async_link("a", "b")
    # N: Revealed type is "geotypes.PositionCoord[Literal['a'], Literal['a'], Literal['b'], Literal['b'], Literal['b']]"
    reveal_type(a)
    b = await async_link("c", "d")
    # E[geo-point]: PositionCoord.compose: the point of the argument must equal the reference point of the subject (expected "b", given "c")
    # E[geo-body]: PositionCoord.compose: the body of the argument must equal the reference body of the subject (expected "b", given "c")
    # E[geo-coord-frame]: PositionCoord.compose: the coordinate frame of the argument must equal the coordinate frame of the subject (expected "b", given "d")
    a.compose(b)
    a.compose(PositionCoord("b", "b", "z", "Z", "b", P))  # correct: no error


def pinned_frames_in_a_helper(child: Child, parent: Parent) -> None:
    """Two different type variables are different names at construction too: the pinned
    coordinate frame of a pose is checked inside a generic helper."""
    # E[geo-coord-frame]: PoseCoord: the coordinate frame must equal the reference orientation frame (expected Parent, given Child)
    PoseCoord(child, child, child, parent, parent, parent, child, T)
    PoseCoord(child, child, child, parent, parent, parent, parent, T)  # correct
