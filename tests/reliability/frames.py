"""The campaign's programs in frames (third edition): ``Frame``, ``of``, graph queries by frames.

Mixed with the long forms: a relation whose names fit frames is sometimes built with
``<Kind>.of(Frame(...), Frame(...), numbers, coord=Frame(...))``; chains of poses between
frames are composed (correct or broken); a graph of poses and twists between frames is
queried by frames or by long names, and its results enter the program's operations.
The mapping is the contract's table ("Third edition: frames and roles") transcribed
here, not read from ``geotypes.rules``; the verdicts of operations come from the oracle.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from tests import oracle
from tests.reliability import expect
from tests.reliability.expect import Message, Names

if TYPE_CHECKING:
    from tests.reliability.programs import Builder, Chooser

#: Slot -> (Frame argument, field) of ``of``: the contract's table.
SOURCES = {
    "point": ("frame", "name"),
    "orientation_frame": ("frame", "name"),
    "body": ("frame", "body"),
    "ref_point": ("ref", "name"),
    "ref_orientation_frame": ("ref", "name"),
    "ref_body": ("ref", "body"),
    "coord_frame": ("coord", "name"),
}
#: Orientations and poses: the coordinate frame is the reference frame (no coord=).
PINNED = ("OrientationCoord", "PoseCoord")
#: A frame's name where no slot reads it (an angular velocity's own frame).
SPARE = "h"

PRELUDE = "from geotypes import Frame, RelationGraph\n"

COORD_REQUIRED = (
    "{kind}.of: coord= is required: the coordinate frame of a {kind} is not implied by its "
    "frames (give coord=, the Frame whose orientation frame expresses the numbers)"
)


def _fields(kind: str, names: Names) -> dict[tuple[str, str], str] | None:
    """(argument, field) -> name for ``kind`` with ``names``; None if they fit no frames."""
    fields: dict[tuple[str, str], str] = {}
    for slot, name in zip(oracle.SLOTS[kind], names, strict=True):
        source = SOURCES[slot]
        if kind in PINNED and slot == "coord_frame":
            source = ("ref", "name")
        if fields.setdefault(source, name) != name:
            return None
    return fields


def frame_expr(b: Builder, name: str, body: str | None) -> str:
    """``Frame(name)`` or ``Frame(name, body)``: a body equal to the name is often left out."""
    if body is None or (body == name and b.c.chance(70)):
        return f"Frame({b.name_expr(name)})"
    if b.c.chance(20):
        return f"Frame({b.name_expr(name)}, body={b.name_expr(body)})"
    return f"Frame({b.name_expr(name)}, {b.name_expr(body)})"


def of_expr(b: Builder, kind: str, names: Names, numbers: str) -> str | None:
    """``kind.of(...)`` with exactly ``names``, or None if the names fit no frames."""
    fields = _fields(kind, names)
    if fields is None or "" in names:  # an empty name: the long form's verdict, not Frame's
        return None
    ref = frame_expr(b, fields.get(("ref", "name"), SPARE), fields.get(("ref", "body")))
    args = [ref]
    if any(operand == "frame" for operand, _ in fields):
        own = frame_expr(b, fields.get(("frame", "name"), SPARE), fields.get(("frame", "body")))
        args.insert(0, own)
    if kind.endswith("Coord"):
        args.append(numbers)
    coord = fields.get(("coord", "name"))
    if coord is not None:  # a position in its reference frame may leave coord= out
        ref_name = fields.get(("ref", "name"))
        if not (kind == "PositionCoord" and coord == ref_name and b.c.chance(60)):
            args.append(f"coord={frame_expr(b, coord, None)}")
    return f"{kind}.of({', '.join(args)})"


# ------------------------------------------------------------------ statements


def _frames(c: Chooser, count: int) -> list[tuple[str, str]]:
    """``count`` frames with distinct names and distinct bodies (a graph's attachments)."""
    from tests.reliability.programs import POOLS

    names = list(POOLS["point"])
    used: set[str] = set()
    chosen: list[tuple[str, str]] = []
    for _ in range(count):
        name = c.choice(names)
        names.remove(name)
        body = c.choice([b for b in (*POOLS["body"], "W", name.upper()) if b not in used])
        used.add(body)
        chosen.append((name, body))
    return chosen


def _pose_names(frame: tuple[str, str], ref: tuple[str, str]) -> Names:
    (f, fb), (r, rb) = frame, ref
    return (f, f, fb, r, r, rb, r)


def _frame_var(b: Builder, frame: tuple[str, str]) -> str:
    var = b.fresh("frame_")
    b.emit(f"{var} = {frame_expr(b, *frame)}")
    return var


def frame_chain(b: Builder) -> None:
    """Two poses between frames composed: the chain closes, or (broken) a link differs."""
    from tests.reliability.programs import Line, numbers

    a, m, z, other = _frames(b.c, 4)
    second = m if not b.c.chance(40) else b.c.choice([other, z, a])
    row = next(r for r in oracle.ROWS if (r.owner, r.name) == ("PoseCoord", "compose"))
    names = {"self": _pose_names(a, m), "other": _pose_names(second, z)}
    frames = {f: _frame_var(b, f) for f in dict.fromkeys((a, m, second, z))}
    left = b.fresh()
    right = b.fresh()
    b.emit(f"{left} = PoseCoord.of({frames[a]}, {frames[m]}, {numbers('PoseCoord')})")
    b.emit(f"{right} = PoseCoord.of({frames[second]}, {frames[z]}, {numbers('PoseCoord')})")
    _remember(b, left, "PoseCoord", names["self"])
    _remember(b, right, "PoseCoord", names["other"])
    line = Line(static=expect.violations(row, names), notes=expect.hints(row, names))
    line.runtime = frozenset(line.static)
    _statement(b, f"{left}.compose({right})", line, row, names)


def frame_graph(b: Builder) -> None:
    """A graph of two poses and a twist between frames, queried by frames or long names."""
    from tests.reliability.programs import Line, numbers

    a, m, z = _frames(b.c, 3)
    graph = b.fresh("graph_")
    fa, fm, fz = (_frame_var(b, f) for f in (a, m, z))
    b.emit(f"{graph} = RelationGraph()")
    b.emit(f"{graph}.add(PoseCoord.of({fa}, {fm}, {numbers('PoseCoord')}))")
    b.emit(f"{graph}.add(PoseCoord.of({fm}, {fz}, {numbers('PoseCoord')}))")
    b.emit(f"{graph}.add(TwistCoord.of({fa}, {fz}, {numbers('TwistCoord')}, coord={fa}))")
    pose = _pose_names(a, z)
    if b.c.chance(50):
        query = f"{graph}.pose({fa}, {fz})"
    else:
        query = f"{graph}.pose({', '.join(repr(n) for n in pose[:6])})"
    target = b.fresh()
    number = b.emit(f"{target} = {query}")
    b.lines[number] = Line()
    _remember(b, target, "PoseCoord", pose)
    twist = (a[0], a[1], z[1], a[0])
    coord = fa
    if b.c.chance(30):  # another coordinate frame the graph derives by rotation
        coord, twist = fz, (a[0], a[1], z[1], z[0])
    velocity = b.fresh()
    query = f"{graph}.twist({fa}, {fz}, coord={coord})"
    if b.c.chance(40):
        query = f"{graph}.twist({', '.join(repr(n) for n in twist)})"
    b.lines[b.emit(f"{velocity} = {query}")] = Line()
    _remember(b, velocity, "TwistCoord", twist)
    if b.c.chance(50):  # integrate the pose by the queried twist: a form, or none
        row = next(r for r in oracle.ROWS if (r.owner, r.name) == ("PoseCoord", "integrate"))
        names = {"self": pose, "twist": twist}
        form = next(
            (f for f in oracle.form_rows(row) if not expect.violations(f, names)),
            oracle.form_rows(row)[0],
        )
        line = Line(static=expect.violations(form, names), notes=expect.hints(form, names))
        line.runtime = frozenset(line.static)
        _statement(b, f"{target}.integrate({velocity}, 0.5)", line, form, names)


def frame_mistake(b: Builder) -> None:
    """A twist, wrench or velocity built from frames without the required coord=."""
    from tests.reliability.programs import Line, numbers

    kind = b.c.choice(("TwistCoord", "WrenchCoord", "LinearVelocityCoord", "ForceCoord"))
    (f, fb), (r, rb) = _frames(b.c, 2)
    message = Message("geo-coord-frame", COORD_REQUIRED.format(kind=kind))
    call = f"{kind}.of({frame_expr(b, f, fb)}, {frame_expr(b, r, rb)}, {numbers(kind)})"
    b.operations += 1
    b.emit("try:")
    number = b.emit(f"    {call}")
    b.emit("except SemanticError as error:")
    b.emit("    failed(error)")
    b.lines[number] = Line(static=[message], runtime=frozenset({message}))


def _remember(b: Builder, ref: str, kind: str, names: Names) -> None:
    from tests.reliability.programs import Var

    b.vars.append(Var(ref, kind, names, kind))
    b.results[ref] = (kind, names)


def _statement(
    b: Builder, call: str, line: object, row: oracle.Row, names: dict[str, Names]
) -> None:
    """``call`` in its own try block; a correct result is kept for later operations."""
    from tests.reliability.programs import Line

    assert isinstance(line, Line)
    b.operations += 1
    result = None if line.runtime else expect.result_names(row, names)
    target = b.fresh() if result is not None and row.result is not None else None
    b.emit("try:")
    number = b.emit(f"    {target} = {call}" if target else f"    {call}")
    b.emit("except SemanticError as error:")
    b.emit("    failed(error)")
    b.lines[number] = line
    if target is not None and row.result is not None and result is not None:
        _remember(b, target, row.result.kind, result)


#: The statements of programs in frames, by weight.
STATEMENTS = (frame_chain, frame_chain, frame_graph, frame_mistake)


def statement(b: Builder) -> None:
    """One statement in frames (the literal program calls it now and then)."""
    b.c.choice(STATEMENTS)(b)


#: Hostile shapes in frames (mypy must not crash on them; nothing else is asked).
HOSTILE = (
    "PoseCoord.of(Frame(n_str), Frame(n_any, n_union), x_any)",
    "TwistCoord.of(Frame(n_tv), Frame('b'), x_any, coord=Frame(n_lit))",
    "PositionCoord.of(*[Frame('a')] * 2, [0.0] * 3)",
    "PoseCoord.of(cast_me, unann, [])",
    "PoseCoord.of(Frame(x_opt), Frame(box), x_any)",
    "Frame(*['a', 'b'])",
    "Frame(**{'name': 'a'})",
    "Pose.of(Frame('a'), Frame('b'), coord=x_any)",
    "functools.partial(PoseCoord.of, Frame('a'))(Frame('b'), [])",
    "[PoseCoord.of][0](Frame('a'), Frame('b'), x_any)",
    "WrenchCoord.of(Frame(n_union, 'B'), Frame('e'), x_any, **{'coord': Frame('a')})",
    "RelationGraph().pose(Frame(n_str), Frame('b'))",
    "RelationGraph().twist(*[Frame('a'), Frame('b')], coord=Frame(n_any))",
    "RelationGraph().wrench(Frame(n_tv), unann, coord=x_union)",
    "RelationGraph().position(Frame('a'), Frame(n_lit), coord=cast_me)",
    "RelationGraph().explain('pose', Frame(n_str), Frame('b'))",
    "geotypes.AngularVelocityCoord.of("
    "Frame('a') if unann else Frame('b', 'B'), Frame('c'), x_any, coord=Frame('a'))",
    "TwistCoord.of(frame=Frame('a'), ref=Frame('b'), numbers=x_any, coord=Frame('a'))",
    "OrientationCoord.of(Frame('a'), Frame('b'))",
    "PoseCoord.of(Frame('a'), Frame('b'), x_any, x_any, x_any)",
)


def hostile_call(c: Chooser, relations: list[str]) -> str:
    """A hostile expression in frames; sometimes ``of`` called on an earlier result."""
    if relations and c.chance(15):
        return f"{c.choice(relations)}.of(Frame('a'), Frame('b'), x_any)"
    return c.choice(HOSTILE)
