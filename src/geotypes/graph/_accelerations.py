"""Accelerations along paths of bodies (dynamics.md): the planner's derivations.

Stdlib only, names only, as ``_plan``. A query of the angular, classical or
spatial acceleration of C w.r.t. E is a shortest path over bodies whose edges
are the stored accelerations (loaded, inverted, converted or moved to the
query's point and coordinate frame); the path is then composed step by step,
and each compose step finds the velocities the contract's compose needs by
sub-queries of the same planner (``_angular_velocity``, ``_linear_velocity``,
``_twist``). A velocity that cannot be derived is a ``_NoPath`` naming it, which
the planner reports as ``geo-graph-missing`` with its full semantics.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING

from geotypes.graph._plan import (
    RIGID,
    Frag,
    Rel,
    _family,
    _load,
    _NoPath,
    _op,
    cheapest_path,
)

if TYPE_CHECKING:
    from geotypes.graph._plan import Planner

__all__ = ["FAMILIES", "derive"]

#: The stored families an acceleration path runs over (the "acceleration" domain).
FAMILIES = ("AngularAcceleration", "LinearAcceleration", "SpatialAcceleration")

Edge = tuple[str, Frag]


def derive(planner: Planner, family: str, rel: Rel) -> Frag:
    """The derivation of ``rel``, an acceleration of ``family``, or ``_NoPath``."""
    point = rel.get("point")
    coord = rel.get("coord_frame")
    path = _path(planner, rel.slot("body"), rel.slot("ref_body"), family, point, coord)
    running = path[0]
    for step in path[1:]:
        running = _compose(planner, family, running, step)
    return running


# ------------------------------------------------------------------ the path


def _path(
    planner: Planner, source: str, target: str, family: str, point: str | None, coord: str | None
) -> list[Frag]:
    """The cheapest chain of edges from ``source`` to ``target`` (the planner's search),
    each edge the acceleration of one body w.r.t. the next."""
    return cheapest_path(source, target, lambda node: _edges(planner, family, node, point, coord))


def _edges(
    planner: Planner, family: str, node: str, point: str | None, coord: str | None
) -> Iterator[Edge]:
    for entry in planner._incident("acceleration", node):
        stored = planner.index.entries[entry]
        if stored.kind == RIGID:
            continue
        forward = stored.slot("body") == node
        other = stored.slot("ref_body") if forward else stored.slot("body")
        frag = _edge(planner, family, _load(entry, stored), forward, point, coord)
        if frag is not None:
            yield other, frag


def _edge(
    planner: Planner,
    family: str,
    frag: Frag,
    forward: bool,
    point: str | None,
    coord: str | None,
) -> Frag | None:
    """A stored acceleration as one of ``family`` of its body w.r.t. the other, at
    ``point`` in [coord]; None (the need recorded) if a velocity is missing."""
    stored = _family(frag.rel.kind)
    if family == "AngularAcceleration":
        if stored == "LinearAcceleration":
            return None
        if stored == "SpatialAcceleration":
            frag = _op((frag.rel.kind, "angular"), frag)
        if not forward:
            frag = _op((frag.rel.kind, "inverse"), frag)
        return planner._reexpress(frag, coord)
    assert point is not None
    if stored == "AngularAcceleration":
        return None
    if family == "SpatialAcceleration":
        if stored == "LinearAcceleration":
            classical = _classical_at(planner, frag, point, forward)
            built = None if classical is None else _from_classical(planner, classical)
            return None if built is None else planner._reexpress(built, coord)
        if not forward:
            frag = _op((frag.rel.kind, "inverse"), frag)
        return planner._moved(frag, point, coord)
    # a classical acceleration
    if stored == "SpatialAcceleration":
        if not forward:
            frag = _op((frag.rel.kind, "inverse"), frag)
        moved = planner._moved(frag, point, coord)
        if moved is None:
            return None
        twist = _sub(planner, "Twist", moved.rel.names, f"{moved.rel.kind}.classical")
        return None if twist is None else _op((moved.rel.kind, "classical"), moved, twist)
    classical = _classical_at(planner, frag, point, forward)
    return None if classical is None else planner._reexpress(classical, coord)


def _classical_at(planner: Planner, frag: Frag, point: str, forward: bool) -> Frag | None:
    """A stored classical acceleration moved to ``point`` (change_point), then inverted
    if the path runs against it (inverse(W, L))."""
    rel = frag.rel
    current = rel.slot("point")
    if current != point:
        pair = _pair(planner, rel)
        step = f"{rel.kind}.change_point"
        angular = _sub(planner, "AngularVelocity", pair, step)
        if angular is None:
            return None
        alpha = _sub(planner, "AngularAcceleration", pair, step)
        if alpha is None:
            return None
        position = planner._lever(frag, point)
        if position is None:
            return None
        frag = _op((rel.kind, "change_point"), frag, position, angular, alpha)
    if forward:
        return frag
    rel = frag.rel
    step = f"{rel.kind}.inverse"
    angular = _sub(planner, "AngularVelocity", _pair(planner, rel), step)
    if angular is None:
        return None
    velocity = _sub(planner, "LinearVelocity", rel.names, step)
    if velocity is None:
        return None
    return _op((rel.kind, "inverse"), frag, angular, velocity)


def _from_classical(planner: Planner, frag: Frag) -> Frag | None:
    rel = frag.rel
    spatial = planner._kind("SpatialAcceleration")
    step = f"{spatial}.from_classical"
    alpha = _sub(planner, "AngularAcceleration", _pair(planner, rel), step)
    if alpha is None:
        return None
    twist = _sub(planner, "Twist", rel.names, step)
    if twist is None:
        return None
    return _op((spatial, "from_classical"), frag, alpha, twist)


# --------------------------------------------------------------- composition


def _compose(planner: Planner, family: str, running: Frag, step: Frag) -> Frag:
    """``running.compose(step, <velocities>)``: the velocities found by sub-queries."""
    kind = running.rel.kind
    label = f"{kind}.compose"
    if family == "AngularAcceleration":
        needs = [("AngularVelocity", step.rel.names), ("AngularVelocity", running.rel.names)]
    elif family == "LinearAcceleration":
        needs = [
            ("AngularVelocity", _pair(planner, step.rel)),
            ("LinearVelocity", running.rel.names),
        ]
    else:
        needs = [("Twist", step.rel.names), ("Twist", running.rel.names)]
    velocities = []
    for needed_family, names in needs:
        found = _sub(planner, needed_family, names, label)
        if found is None:
            raise _NoPath(Rel(planner._kind(needed_family), names), label)
        velocities.append(found)
    return _op((kind, "compose"), running, step, *velocities)


# ---------------------------------------------------------------- sub-queries


def _pair(planner: Planner, rel: Rel) -> tuple[str, ...]:
    """(body, ref_body[, coord_frame]) of a relation: the names of its angular velocity."""
    names: tuple[str, ...] = (rel.slot("body"), rel.slot("ref_body"))
    coord = rel.get("coord_frame")
    return names + ((coord,) if coord is not None else ())


_QUERY: dict[str, Callable[[Planner, Rel], Frag]] = {
    "AngularVelocity": lambda p, rel: p._angular_velocity(rel),
    "LinearVelocity": lambda p, rel: p._linear_velocity(rel),
    "Twist": lambda p, rel: p._twist(rel),
    "AngularAcceleration": lambda p, rel: derive(p, "AngularAcceleration", rel),
}


def _sub(planner: Planner, family: str, names: tuple[str, ...], step: str) -> Frag | None:
    """A sub-query of the relation of ``family`` with ``names``; None, and the need
    recorded for the refusal, if the graph cannot derive it."""
    rel = Rel(planner._kind(family), names)
    if rel.slot("body") == rel.slot("ref_body"):
        return None
    try:
        return _QUERY[family](planner, rel)
    except _NoPath:
        planner._needed.append((rel, step))
        return None
