"""Typed robots: ``UrdfModel[Link]`` and its ``RobotGraph[Link]`` refuse other links.

A robot typed by its names module (``robot: UrdfModel[Link] = load(path)``) knows
its link names statically. ``robot.pose``, ``robot.twist`` and the queries of
``robot.graph(q)`` (a ``RobotGraph[Link]``) given a literal name or a frame that is
no link of the robot are reported under ``geo-name``, with the runtime's text:
``rules.format_link_error`` for ``pose``/``twist`` (the runtime's ``UrdfError``),
the graph's ``geo-graph-unknown`` message for its queries (the names a query
checks, in slot order, as the runtime maps names and frames to slots). Names
that are not literals (``str``, roles, type variables) are left to the runtime.
The check runs before the call's own hook (the user-function binding of the
literal names, or the graph query's typing), which it then hands over to.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

from mypy.maptype import map_instance_to_supertype
from mypy.nodes import ARG_NAMED, ARG_POS, Context
from mypy.plugin import FunctionContext, MethodContext
from mypy.types import Instance, LiteralType, TupleType, Type, get_proper_type

from geotypes.rules import GRAPH_MESSAGES, RELATIONS, did_you_mean, format_link_error, quote
from geotypes_mypy._codes import NAME
from geotypes_mypy._graph import GRAPH, QUERIES
from geotypes_mypy._names import kept_literals, literal_of, names_of

__all__ = ["ROBOT", "ROBOT_GRAPH", "graph_method", "reader_hook", "robot_hook"]

ROBOT = "geotypes.urdf.UrdfModel"
ROBOT_GRAPH = "geotypes.urdf.RobotGraph"
FRAME = "geotypes.Frame"
#: The methods of a robot that take links, and their link parameters.
LINK_METHODS = {"pose": ("link", "ref_link"), "twist": ("link", "ref_link")}
#: Which link parameter (0 link, 1 ref_link) gives each slot of the result.
_RESULT_SLOTS = {"pose": (0, 0, 0, 1, 1, 1, 1), "twist": (0, 0, 1, 0)}

#: How a query's slot takes its name from frames (semantics.md, third edition):
#: slot -> (which frame: 0 the frame, 1 the reference, "coord" the coord= frame, field).
_FROM_FRAMES = {
    "point": (0, "name"),
    "orientation_frame": (0, "name"),
    "body": (0, "body"),
    "ref_point": (1, "name"),
    "ref_orientation_frame": (1, "name"),
    "ref_body": (1, "body"),
    "coord_frame": ("coord", "name"),
}
_NAMESPACE = {
    "point": "point",
    "ref_point": "point",
    "orientation_frame": "orientation frame",
    "ref_orientation_frame": "orientation frame",
    "coord_frame": "orientation frame",
    "body": "body",
    "ref_body": "body",
}
_PLURAL = {"point": "points", "orientation frame": "orientation frames", "body": "bodies"}


def links_of(typ: Type, owner: str) -> frozenset[str] | None:
    """The literal link names a robot (or robot graph) type is parameterized with."""
    proper = get_proper_type(typ)
    if not isinstance(proper, Instance):
        return None
    for base in proper.type.mro:
        if base.fullname == owner:
            mapped = map_instance_to_supertype(proper, base)
            return names_of(mapped.args[0]).values if mapped.args else None
    return None


def _frame_names(typ: Type) -> tuple[frozenset[str] | None, frozenset[str] | None] | None:
    """(names, bodies) of a ``Frame[N, B]`` type, None if it is no frame."""
    proper = get_proper_type(typ)
    if isinstance(proper, Instance) and proper.type.fullname == FRAME and len(proper.args) == 2:
        return names_of(proper.args[0]).values, names_of(proper.args[1]).values
    return None


def _literals(typ: Type) -> frozenset[str] | None:
    return names_of(typ).values


def _actuals(
    ctx: MethodContext | FunctionContext,
) -> Iterator[tuple[str | None, str | None, Type, Context]]:
    """(formal name, actual keyword, type, expression) of each argument, in call order."""
    for i, types in enumerate(ctx.arg_types):
        formal = ctx.callee_arg_names[i] if i < len(ctx.callee_arg_names) else None
        for j, typ in enumerate(types):
            kind = ctx.arg_kinds[i][j]
            keyword = ctx.arg_names[i][j] if kind == ARG_NAMED else None
            if kind in (ARG_POS, ARG_NAMED):
                yield formal, keyword, typ, ctx.args[i][j]


def _link_types(method: str, ctx: MethodContext) -> Iterator[tuple[int, Type, Context]]:
    """(0 link / 1 ref_link, the link's name type, expression) of each link argument."""
    wanted = LINK_METHODS[method]
    for formal, _, typ, at in _actuals(ctx):
        if formal in wanted:
            proper = get_proper_type(typ)
            if isinstance(proper, Instance) and proper.type.fullname == FRAME and proper.args:
                typ = proper.args[0]  # a link's frame: its name
            yield wanted.index(formal), typ, at


def _check_links(method: str, links: frozenset[str], ctx: MethodContext) -> None:
    for _, typ, at in _link_types(method, ctx):
        for name in sorted(_literals(typ) or ()):
            if name not in links:
                message = format_link_error(f"UrdfModel.{method}", name, links)
                ctx.api.fail(message, at, code=NAME)


def _result(method: str, ctx: MethodContext, default: Type) -> Type:
    """The result with the literal link names given (a name and a frame mixed: mypy
    alone widens the name to ``str``)."""
    proper = get_proper_type(default)
    pattern = _RESULT_SLOTS[method]
    if not isinstance(proper, Instance) or len(proper.args) != len(pattern):
        return default
    given: dict[int, Type] = {}
    for which, typ, _ in _link_types(method, ctx):
        if _literals(typ) is not None:  # one literal, or a union of them (``for l in LINKS``)
            given[which] = kept_literals(typ)
    if not given:
        return default
    args = [given.get(which, arg) for which, arg in zip(pattern, proper.args, strict=True)]
    return proper.copy_modified(args=args)


def _query_names(method: str, ctx: MethodContext) -> Iterator[tuple[str, str, Context]]:
    """(slot, literal name, expression) of each name a graph query checks, slot order."""
    relation = RELATIONS[QUERIES[method]]
    slots = [s for s in relation.slots if not (relation.pinned and s == relation.pinned[0])]
    actuals = list(_actuals(ctx))
    frames = [(a, _frame_names(a[2])) for a in actuals]
    if frames and frames[0][1] is not None:  # the frame form: g.pose(f, r, coord=c)
        positional = [(a, f) for a, f in frames if a[1] is None]
        keyword = {a[1]: (a, f) for a, f in frames if a[1] is not None}
        for slot in slots:
            which, part = _FROM_FRAMES[slot]
            found = keyword.get("coord") if which == "coord" else None
            if isinstance(which, int) and which < len(positional):
                found = positional[which]
            if found is None or found[1] is None:
                continue
            at, (names, bodies) = found[0][3], found[1]
            for name in sorted((names if part == "name" else bodies) or ()):
                yield slot, name, at
        return
    for formal, keyword_name, typ, at in actuals:
        given = keyword_name or formal
        if given is not None and given in _NAMESPACE:
            for name in sorted(_literals(typ) or ()):
                yield given, name, at


def _check_query(method: str, links: frozenset[str], ctx: MethodContext) -> None:
    reported: set[str] = set()  # a name once, at its first slot (as the runtime reports it)
    for slot, name, at in _query_names(method, ctx):
        namespace = _NAMESPACE[slot]
        if name in links or name in reported:
            continue
        reported.add(name)
        message = GRAPH_MESSAGES["geo-graph-unknown"].format(
            operation=f"RelationGraph.{method}",
            what=namespace,
            name=quote(name),
            suggestion=did_you_mean(name, links),
            plural=_PLURAL[namespace],
            known=", ".join(quote(link) for link in sorted(links)) or "none",
        )
        ctx.api.fail(message, at, code=NAME)


def graph_method(fullname: str) -> str:
    """A robot graph's query is the graph's (mypy names it by the robot graph's class)."""
    owner, _, method = fullname.rpartition(".")
    return f"{GRAPH}.{method}" if owner == ROBOT_GRAPH and method in QUERIES else fullname


def robot_hook(
    fullname: str, inner: Callable[[MethodContext], Type] | None
) -> Callable[[MethodContext], Type] | None:
    """The hook of a robot method or a graph query (checking links, then ``inner``),
    or None for any other method."""
    owner, _, method = fullname.rpartition(".")
    if owner == ROBOT and method in LINK_METHODS:

        def robot(ctx: MethodContext) -> Type:
            links = links_of(ctx.type, ROBOT)
            if links is not None:
                _check_links(method, links, ctx)
            return _result(
                method, ctx, inner(ctx) if inner is not None else ctx.default_return_type
            )

        return robot
    if owner in (GRAPH, ROBOT_GRAPH) and method in QUERIES:

        def query(ctx: MethodContext) -> Type:
            links = links_of(ctx.type, ROBOT_GRAPH)
            if links is not None:
                _check_query(method, links, ctx)
            return inner(ctx) if inner is not None else ctx.default_return_type

        return query
    return None


#: The ROS readers that take the frames or names expected (``parent=``, ``child=``).
READERS = frozenset(
    f"geotypes.ros.{name}"
    for name in ("from_odometry", "from_transform_stamped", "from_pose_stamped", "read_odometry")
)
#: Which name (c: child, p: parent) each slot of a read relation holds.
_READ_SLOTS = {"geotypes.PoseCoord": "cccpppp", "geotypes.TwistCoord": "ccpc"}


def _retyped(typ: Type, given: dict[str, Type]) -> Type:
    """``typ`` with the read relations' widened ``str`` names replaced by the literals given."""
    proper = get_proper_type(typ)
    if isinstance(proper, TupleType):
        return proper.copy_modified(items=[_retyped(item, given) for item in proper.items])
    if not isinstance(proper, Instance) or not proper.args:
        return typ
    pattern = _READ_SLOTS.get(proper.type.fullname)
    if pattern is None or len(pattern) != len(proper.args):
        return proper.copy_modified(args=[_retyped(arg, given) for arg in proper.args])
    args = []
    for which, arg in zip(pattern, proper.args, strict=True):
        widened = get_proper_type(arg)
        is_str = isinstance(widened, Instance) and widened.type.fullname == "builtins.str"
        args.append(given[which] if which in given and is_str else arg)
    return proper.copy_modified(args=args)


def reader_hook(
    fullname: str, inner: Callable[[FunctionContext], Type] | None
) -> Callable[[FunctionContext], Type] | None:
    """The hook of a ROS reader: a frame and a literal name mixed (``parent=ODOM,
    child="base_link"``) keep the literal (mypy alone widens it to ``str``)."""
    if fullname not in READERS:
        return None

    def reader(ctx: FunctionContext) -> Type:
        result = inner(ctx) if inner is not None else ctx.default_return_type
        given: dict[str, Type] = {}
        for formal, keyword, typ, _ in _actuals(ctx):
            name = keyword or formal
            if name not in ("parent", "child"):
                continue
            proper = get_proper_type(typ)
            if isinstance(proper, Instance) and proper.type.fullname == FRAME and proper.args:
                typ = proper.args[0]
            literal = literal_of(typ)
            if isinstance(literal, LiteralType):
                given[name[0]] = literal
        return _retyped(result, given) if given else result

    return reader
