"""RelationGraph queries: the literal names of a query become its result's type parameters.

``graph.pose("tcp", "t", "Tool", "b", "b", "Base")`` is typed exactly like
``PoseCoord("tcp", "t", "Tool", "b", "b", "Base", "b", ...)``: the construction
logic (``_construct``) types the names given, and the pinned coordinate frame of
orientations and poses (not a parameter of the query) is the reference
orientation frame. Every later operation on the result is then checked.
``TemporalRelationGraph`` queries return ``Stamped[R]``: R is typed the same way.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable

from mypy.plugin import MethodContext, MethodSigContext
from mypy.types import CallableType, Instance, Type, get_proper_type

from geotypes.graph._plan import KINDS
from geotypes.rules import RELATIONS, Relation
from geotypes_mypy._construct import constructed
from geotypes_mypy._frames import frame_query, is_frame_query, loosen_frame_queries

__all__ = ["GRAPH", "TEMPORAL", "graph_query", "graph_query_signature"]

#: The fully qualified name of the graph class (as the stubs define it).
GRAPH = "geotypes.RelationGraph"

#: The temporal graph: the same queries, each result wrapped in ``Stamped[...]``.
TEMPORAL = "geotypes.TemporalRelationGraph"

#: Query method -> the relation it returns: the Coord twin of the planner's kind.
QUERIES = {method: kind + "Coord" for method, kind in KINDS.items()}


def _query_result(
    method: str, relation: Relation, ctx: MethodContext, owner: str = "RelationGraph"
) -> Type:
    if is_frame_query(ctx):  # graph.pose(tcp, base): the same mapping as PoseCoord.of
        return frame_query(method, relation.name, ctx)
    default = get_proper_type(ctx.default_return_type)
    if not isinstance(default, Instance) or len(default.args) != len(relation.slots):
        return ctx.default_return_type
    # Messages (an empty name) name the query, as the runtime does.
    named = dataclasses.replace(relation, name=f"{owner}.{method}", pinned=None)
    result = get_proper_type(constructed(named, ctx))
    if relation.pinned is None or not isinstance(result, Instance):
        return result
    args = list(result.args)
    coord, ref = (relation.slots.index(slot) for slot in relation.pinned)
    args[coord] = args[ref]
    return result.copy_modified(args=args)


def _stamped_result(method: str, relation: Relation, ctx: MethodContext) -> Type:
    """``Stamped[R]``: R typed from the literal names as a ``RelationGraph`` query's."""
    default = get_proper_type(ctx.default_return_type)
    if not isinstance(default, Instance) or len(default.args) != 1:
        return ctx.default_return_type
    inner = ctx._replace(default_return_type=default.args[0])
    result = _query_result(method, relation, inner, "TemporalRelationGraph")
    return default.copy_modified(args=[result])


def graph_query(fullname: str) -> Callable[[MethodContext], Type] | None:
    """The hook of ``RelationGraph.<query>`` (or ``TemporalRelationGraph.<query>``), or
    None for any other method."""
    owner, _, method = fullname.rpartition(".")
    if method not in QUERIES:
        return None
    if owner == GRAPH:
        return functools.partial(_query_result, method, RELATIONS[QUERIES[method]])
    if owner == TEMPORAL:
        return functools.partial(_stamped_result, method, RELATIONS[QUERIES[method]])
    return None


def graph_query_signature(fullname: str) -> Callable[[MethodSigContext], CallableType] | None:
    """The signature hook of ``RelationGraph.<query>`` (and of ``TemporalRelationGraph``'s):
    its items by frames loosened."""
    owner, _, method = fullname.rpartition(".")
    if owner not in (GRAPH, TEMPORAL) or method not in QUERIES:
        return None
    return functools.partial(loosen_frame_queries, QUERIES[method])
