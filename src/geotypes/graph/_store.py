"""``RelationGraph``: a store of relations that derives any relation from them.

The structure (which relations, which attachments) lives in a ``_plan.Index``;
the planner turns a query into a plan of table operations, and this module
runs the plan with the runtime's operations: one call per step, so one numpy
call per step whatever the batch size. Plans are compiled to Python once per
query and reused until the structure changes (``add``, ``remove``, ``rigid``,
``attach``); ``update`` changes numbers only and keeps them.

Threads: every change runs under the graph's ``_guard`` (``@writes``), structure
readers under its lock (``@reads``), and a query with a cached plan takes no
lock: ``_guard.read`` keeps its result only if no change ran meanwhile
(``_guard.py`` says how, for any store built on this one).

Contract: ``shared/design/graph.md`` (``docs/graph.md``).
"""

from __future__ import annotations

import contextlib
import json
import operator
import warnings
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from geotypes import _frame, _kernels, _relation, _relations, rules
from geotypes._relation import CoordRelation, Relation
from geotypes.graph import _frames, _plan, _records
from geotypes.graph._draw import draw_dot, draw_mermaid, draw_text, render_file
from geotypes.graph._errors import (
    GraphAttachmentError,
    GraphCycleError,
    GraphDisconnectedError,
    GraphDuplicateError,
    GraphKindError,
    GraphMissingError,
    GraphNameError,
    GraphSelfError,
    GraphShapeError,
    GraphStaticError,
    GraphUnknownError,
    GraphWarning,
)
from geotypes.graph._guard import Guard, reads, writes
from geotypes.graph._plan import RIGID, Index, Plan, Planner, Rel, describe

__all__ = ["Diagnostic", "GraphWarning", "RelationGraph"]

_CLASSES: dict[str, type[Relation]] = {name: getattr(_relations, name) for name in rules.RELATIONS}

#: The record format written by ``to_dict``.
FORMAT = "geotypes.RelationGraph"
VERSION = 1


@dataclass
class Entry:
    """One stored item, in insertion order: a relation, a rigid declaration or an attach."""

    what: str  # "relation" | "rigid" | "attach"
    rel: Rel | None = None
    relation: Relation | None = None
    static: bool = False
    source: str | None = None
    body: str = ""
    points: tuple[str, ...] = ()
    frames: tuple[str, ...] = ()
    cycle: bool = False  # it closed a cycle when added (check() looks again)


@dataclass(frozen=True)
class Diagnostic:
    """One finding of ``check()``: its code, message and the relations it cites."""

    code: str
    message: str
    relations: tuple[str, ...] = ()
    residual: Mapping[str, float] = field(default_factory=dict)


def _semantic(rel: Rel) -> Rel:
    """The semantics of a relation: its semantic class and names (no coordinate frame)."""
    if rel.kind == RIGID:
        return rel
    found = _SEMANTIC.get(rel.kind)
    if found is None:
        row = rules.RELATIONS[rel.kind]
        if not row.coordinate:
            found = _SEMANTIC[rel.kind] = (rel.kind, None)
        else:
            kept = [i for i, slot in enumerate(row.slots) if slot != "coord_frame"]
            assert row.coordinate_of is not None
            getter = operator.itemgetter(*kept) if len(kept) > 1 else _one(kept[0])
            found = _SEMANTIC[rel.kind] = (row.coordinate_of, getter)
    kind, names = found
    return rel if names is None else Rel(kind, names(rel.names))


def _one(index: int) -> Callable[[tuple[str, ...]], tuple[str, ...]]:
    """The getter of the 1-tuple of one name (gravity's body)."""
    return lambda names: (names[index],)


#: Relation class -> its semantic class and the getter of its names without the
#: coordinate frame (None: a semantic class, itself).
_SEMANTIC: dict[str, tuple[str, Callable[[tuple[str, ...]], tuple[str, ...]] | None]] = {}


def _inverse(rel: Rel) -> Rel | None:
    """The semantics of the inverse (the table's ``inverse`` row), None if it has none
    (gravity); names only, so an inverse with arguments (a classical acceleration's) too."""
    if rel.kind == RIGID:
        return Rel(RIGID, (rel.names[1], rel.names[0]))
    if rel.kind not in _INVERSE:
        inverse = rules.OPERATIONS.get((rel.kind, "inverse"))
        getter: Callable[[tuple[str, ...]], tuple[str, ...]] | None = None
        if inverse is not None:
            slots = rules.RELATIONS[rel.kind].slots
            order = [slots.index(slot) for _, slot in inverse.result.slots]
            assert len(order) > 1  # every relation names two ends: the getter gives a tuple
            getter = operator.itemgetter(*order)
        _INVERSE[rel.kind] = getter
    found = _INVERSE[rel.kind]
    return None if found is None else Rel(rel.kind, found(rel.names))


#: Relation class -> the getter of its inverse's names from its names (the table's
#: ``inverse`` row, as ``_hints.inverse_names``), None if it has no inverse.
_INVERSE: dict[str, Callable[[tuple[str, ...]], tuple[str, ...]] | None] = {}


def _check_name(operation: str, slot: str, name: object) -> str:
    if not isinstance(name, str) or not name:
        shown = '""' if name == "" else repr(name) if isinstance(name, str) else type(name).__name__
        raise GraphNameError(
            rules.format_name_error(operation, slot, shown), operation=operation, given=str(name)
        )
    return name


class RelationGraph:
    """Relations between rigid bodies, stored once and derived on demand.

    ``add`` relations of any kind (semantic, or coordinate with numbers, single or
    batches); ask ``position``, ``orientation``, ``pose``, ``linear_velocity``,
    ``angular_velocity``, ``twist``, ``force``, ``torque`` or ``wrench`` with the
    names in slot order. The cheapest chain of the table's operations answers;
    ``explain`` prints it as geotypes code. Anything inconsistent is refused with
    a ``SemanticError`` subclass carrying ``.code`` (``geo-graph-...``).
    """

    def __init__(self, strict: bool = False) -> None:
        self.strict = strict
        self._entries: dict[int, Entry] = {}
        self._objects: dict[int, Relation] = {}
        self._keys: dict[Rel, int] = {}
        self._counter = 0
        self._index = Index()
        self._planner: Planner | None = None
        self._compiled: dict[tuple[str, tuple[str, ...]], Callable[[dict[int, Any]], Any]] = {}
        self._guard = Guard()

    # ------------------------------------------------------------ structure

    def _changed(self) -> None:
        self._planner = None
        self._compiled = {}

    def _plans(self) -> Planner:
        if self._planner is None:
            self._planner = Planner(self._index)
        return self._planner

    def _commit(self, entry: Entry, semantic: Rel | None = None) -> int:
        """Store ``entry``; ``semantic``: its relation's ``_semantic``, if computed."""
        number = self._counter
        self._counter += 1
        self._entries[number] = entry
        if entry.what == "attach":
            self._index.attach(number, entry.body, entry.points, entry.frames)
        else:
            assert entry.rel is not None
            self._index.add(number, entry.rel)
            self._keys[semantic or _semantic(entry.rel)] = number
            if entry.relation is not None:
                self._objects[number] = entry.relation
        self._changed()
        return number

    def _rebuild(self) -> None:
        """The index again from the entries (after a removal)."""
        index = Index(coordinate=None)
        for number, entry in self._entries.items():
            if entry.what == "attach":
                index.attach(number, entry.body, entry.points, entry.frames)
            else:
                assert entry.rel is not None
                if entry.what == "relation":
                    index.coordinate = entry.rel.kind.endswith("Coord")
                index.add(number, entry.rel)
        self._index = index
        self._changed()

    def _cite(self, number: int) -> str:
        entry = self._entries[number]
        if entry.what == "attach":
            return f"attach({rules.quote(entry.body)}, ...)"
        assert entry.rel is not None
        if entry.what == "rigid":
            return f"rigid({', '.join(rules.quote(n) for n in entry.rel.names)})"
        return _show(entry.rel)

    # ------------------------------------------------------------- adding

    @writes
    def attach(
        self,
        body: str,
        *,
        points: Iterable[str] = (),
        orientation_frames: Iterable[str] = (),
    ) -> None:
        """Declare points and orientation frames fixed to ``body``."""
        operation = "RelationGraph.attach"
        _check_name(operation, "body", body)
        point_names = tuple(_check_name(operation, "point", p) for p in points)
        frame_names = tuple(
            _check_name(operation, "orientation_frame", f) for f in orientation_frames
        )
        for name, table, what in (
            *((p, self._index.points, "point") for p in point_names),
            *((f, self._index.frames, "orientation frame") for f in frame_names),
        ):
            fixed = table.get(name)
            if fixed is not None and fixed[0] != body:
                self._attachment_error(
                    operation, what, name, fixed, body, f"attach({rules.quote(body)}, ...)"
                )
        self._commit(Entry("attach", body=body, points=point_names, frames=frame_names))

    def _attachment_error(
        self,
        operation: str,
        what: str,
        name: str,
        fixed: tuple[str, int],
        body: str,
        second: str,
        hint: str = "",
        first: str | None = None,
    ) -> None:
        """Raise geo-graph-attachment: ``name`` is fixed to ``fixed`` (body, by entry)."""
        if first is None:
            first = self._cite(fixed[1])
        raise GraphAttachmentError(
            rules.format_graph(
                "geo-graph-attachment",
                operation=operation,
                what=what,
                name=rules.quote(name),
                body=rules.quote(fixed[0]),
                first=first,
                other=rules.quote(body),
                second=second,
                hint=hint,
            ),
            operation=operation,
            relations=(first, second),
            expected=fixed[0],
            given=body,
        )

    @writes
    def add(self, relation: Relation, static: bool = False, source: str | None = None) -> None:
        """Store ``relation`` (any of the 18 classes); refused, the graph is unchanged."""
        operation = "RelationGraph.add"
        if not isinstance(relation, Relation) or type(relation).__name__ not in rules.RELATIONS:
            raise GraphKindError(
                rules.format_graph(
                    "geo-graph-kind",
                    operation=operation,
                    why=f"the argument must be a relation, given {type(relation).__name__}",
                ),
                operation=operation,
            )
        if source is not None and not isinstance(source, str):
            raise TypeError(f"{operation}: source must be a str or None, given {source!r}")
        rel = Rel(type(relation).__name__, relation.names)
        coordinate = rules.RELATIONS[rel.kind].coordinate
        if self._index.coordinate is not None and self._index.coordinate != coordinate:
            held = (
                "coordinate relations (numbers)" if self._index.coordinate else "semantic relations"
            )
            raise GraphKindError(
                rules.format_graph(
                    "geo-graph-kind",
                    operation=operation,
                    why=f"the graph holds {held}; {rel.kind} is not one: a graph holds one level",
                ),
                operation=operation,
            )
        semantic = _semantic(rel)
        cycle = self._check_new(operation, rel, relation, semantic)
        if self._index.coordinate is None:
            self._index.coordinate = coordinate
            self._changed()
        entry = Entry("relation", rel, relation, bool(static), source)
        entry.cycle = cycle
        self._commit(entry, semantic)

    @writes
    def rigid(self, body: str, ref_body: str) -> None:
        """Declare ``body`` fixed to ``ref_body``: a zero twist, shown in drawings and explain."""
        operation = "RelationGraph.rigid"
        _check_name(operation, "body", body)
        _check_name(operation, "ref_body", ref_body)
        rel = Rel(RIGID, (body, ref_body))
        entry = Entry("rigid", rel, None, True)
        entry.cycle = self._check_new(operation, rel, None)
        self._commit(entry)

    def _check_new(
        self, operation: str, rel: Rel, relation: Relation | None, semantic: Rel | None = None
    ) -> bool:
        """Every refusal of a new relation, before anything changes; True if it closes
        a cycle (warned)."""
        if _plan.is_self(rel):
            raise GraphSelfError(
                rules.format_graph("geo-graph-self", operation=operation, semantics=describe(rel)),
                operation=operation,
                query=(rel.kind, *rel.names),
            )
        semantic = semantic or _semantic(rel)
        for key, how in ((semantic, ""), (_inverse(semantic), " as its inverse")):
            if key is not None and key in self._keys:
                stored = self._cite(self._keys[key])
                raise GraphDuplicateError(
                    rules.format_graph(
                        "geo-graph-duplicate",
                        operation=operation,
                        semantics=describe(rel),
                        how=how,
                        stored=stored,
                    ),
                    operation=operation,
                    relations=(stored,),
                )
        fixes = () if rel.kind == RIGID else _plan._adding(rel.kind)[4]  # (slot, body slot)s
        names = rel.names
        if len({(point, names[i]) for i, _, point in fixes}) == len(fixes):
            # no name in two slots of one namespace: each one is checked against the index
            points, frames = self._index.points, self._index.frames
            for i, body_index, point in fixes:
                fixed = (points if point else frames).get(names[i])
                if fixed is not None and fixed[0] != names[body_index]:
                    break
            else:
                fixes = ()
        if fixes:  # the checks in slot order, also of a name in two slots (the first error)
            claimed: dict[tuple[str, str], str] = {}
            for i, body_index, point in fixes:
                name, body = names[i], names[body_index]
                what = "point" if point else "orientation frame"
                table = self._index.points if point else self._index.frames
                fixed = table.get(name)
                if fixed is not None and fixed[0] != body:
                    hint = rules.GRAPH_COINCIDENT_HINT if point else ""
                    self._attachment_error(operation, what, name, fixed, body, _show(rel), hint)
                previous = claimed.setdefault((what, name), body)
                if previous != body:
                    self._attachment_error(
                        operation, what, name, (previous, -1), body, _show(rel), first=_show(rel)
                    )
        return self._check_cycle(operation, rel, relation)

    def _cycle(
        self, operation: str, rel: Rel, relation: Relation | None
    ) -> tuple[str, dict[str, float], tuple[str, ...]] | None:
        """If the stored relations already derive ``rel``: the message, the residual
        (given - derived, when numbers exist) and the relations of the derivation."""
        if not self._index.may_derive(rel):  # no chain of stored poses can (union-find)
            return None
        planner = self._plans()
        residual: dict[str, float] = {}
        if rel.kind == RIGID:
            a, b = rel.names
            if b not in planner._reach("body", a):
                return None
            derivation = "a chain of the stored velocities"
            cited: tuple[str, ...] = ()
        else:
            if (
                self._index.coordinate is not None
                and self._index.coordinate != rules.RELATIONS[rel.kind].coordinate
            ):
                return None
            plan = planner.derivation(rel)
            if plan is None:
                return None
            cited = tuple(self._cite(e) for e in plan.entries)
            derivation = " -> ".join(cited)
            if isinstance(relation, CoordRelation):
                with contextlib.suppress(ValueError):  # batches that do not broadcast
                    derived = self._run(plan)
                    residual = _residual(rel.kind, np.asarray(relation), np.asarray(derived))
        shown = (
            ", ".join(f"{k} {v:.3g}" for k, v in residual.items()) or "not computed (no numbers)"
        )
        message = rules.format_graph(
            "geo-graph-cycle",
            operation=operation,
            semantics=describe(rel),
            derivation=derivation,
            residual=shown,
        )
        return message, residual, cited

    def _check_cycle(self, operation: str, rel: Rel, relation: Relation | None) -> bool:
        """Warn (or, strict, refuse) if ``rel`` closes a cycle; True if it does."""
        found = self._cycle(operation, rel, relation)
        if found is None:
            return False
        message, residual, _ = found
        if self.strict:
            raise GraphCycleError(
                message, operation=operation, query=(rel.kind, *rel.names), residual=residual
            )
        warnings.warn(GraphWarning(message, relation=_show(rel), residual=residual), stacklevel=5)
        return True

    @writes
    def update(self, relation: Relation) -> None:
        """New numbers for a stored dynamic relation with exactly the same names."""
        operation = "RelationGraph.update"
        rel = Rel(type(relation).__name__, getattr(relation, "names", ()))
        number = self._keys.get(_semantic(rel)) if rel.kind in rules.RELATIONS else None
        if number is None:
            why = f"no stored relation has the semantics of {_show(rel)}: add it first"
        elif self._entries[number].rel != rel:
            why = (
                f"the semantics differ: {_show(rel)} is not the stored "
                f"{self._cite(number)} (remove it and add the new one)"
            )
        elif self._entries[number].static:
            why = f"{self._cite(number)} is static: it cannot be updated"
        elif not isinstance(relation, CoordRelation):
            why = f"{_show(rel)} has no numbers to update"
        else:
            entry = self._entries[number]
            entry.relation = relation
            self._objects[number] = relation
            return
        raise GraphStaticError(
            rules.format_graph("geo-graph-static", operation=operation, why=why),
            operation=operation,
            query=(rel.kind, *rel.names),
        )

    @writes
    def remove(self, relation: Relation) -> None:
        """Remove the stored relation with the semantics of ``relation``."""
        operation = "RelationGraph.remove"
        rel = Rel(type(relation).__name__, getattr(relation, "names", ()))
        number = self._keys.get(_semantic(rel)) if rel.kind in rules.RELATIONS else None
        if number is None:
            known = [self._cite(n) for n, e in self._entries.items() if e.what == "relation"]
            raise GraphUnknownError(
                rules.format_graph(
                    "geo-graph-unknown",
                    operation=operation,
                    what="relation",
                    name=_show(rel),
                    suggestion="",
                    plural="relations",
                    known=", ".join(known) or "none",
                ),
                operation=operation,
                query=(rel.kind, *rel.names),
            )
        del self._keys[_semantic(rel)]
        del self._entries[number]
        self._objects.pop(number, None)
        self._rebuild()

    # ------------------------------------------------------------ queries

    def _plan_of(self, kind: str, names: tuple[str, ...], numeric: bool = False) -> Plan:
        """The plan of a query; ``numeric``: a query method's (coordinate) names, also
        before the graph holds any coordinate relation (then it plans coordinate ones)."""
        operation = f"RelationGraph.{kind}"
        coordinate = bool(self._index.coordinate) or (numeric and self._index.coordinate is None)
        relation = _plan.query_kind(kind, coordinate)
        slots = rules.RELATIONS[relation].slots
        if len(names) != len(slots):
            pin = rules.RELATIONS[relation].pinned
            asked = [s for s in slots if pin is None or s != pin[0]]  # the pinned frame is implied
            raise TypeError(rules.format_graph_count_error(operation, asked, len(names)))
        for slot, name in zip(slots, names, strict=True):
            _check_name(operation, slot, name)
        if coordinate and self._index.coordinate is None:
            return Planner(self._index, coordinate=True).plan(kind, names, operation)
        return self._plans().plan(kind, names, operation)

    def _query(self, kind: str, names: tuple[str, ...]) -> Any:
        # Guard.read inlined (the hot path): a cached plan runs without the lock and its
        # result counts if no change ran meanwhile; otherwise the query runs locked.
        guard = self._guard
        version = guard.version
        if not version & 1:
            try:
                run = self._compiled.get((kind, names))
            except TypeError:  # an unhashable name
                run = None
            if run is not None:
                try:
                    result = run(self._objects)
                except ValueError as error:
                    if guard.version == version:
                        raise self._shape_error(kind, run.plan) from error  # type: ignore[attr-defined]
                except Exception:
                    if guard.version == version:
                        raise
                else:
                    if guard.version == version:
                        return result
        with guard.lock:
            return self._query_locked(kind, names)

    def _query_locked(self, kind: str, names: tuple[str, ...]) -> Any:
        key = (kind, names)
        try:
            run = self._compiled.get(key)
        except TypeError:  # an unhashable name
            run = None
        if run is None:
            if self._index.coordinate is False:
                raise GraphKindError(
                    rules.format_graph(
                        "geo-graph-kind",
                        operation=f"RelationGraph.{kind}",
                        why="the graph holds semantic relations (no numbers): ask "
                        "derivable() or explain() instead",
                    ),
                    operation=f"RelationGraph.{kind}",
                )
            plan = self._plan_of(kind, names, numeric=True)
            run = _compile(plan)
            self._compiled[key] = run
            self._compiled[(kind, plan.query.names)] = run
            run.plan = plan  # type: ignore[attr-defined]
        try:
            return run(self._objects)
        except ValueError as error:
            raise self._shape_error(kind, run.plan) from error  # type: ignore[attr-defined]

    def _run(self, plan: Plan) -> Any:
        return _compile(plan)(self._objects)

    def _shape_error(self, kind: str, plan: Plan) -> GraphShapeError:
        operation = f"RelationGraph.{kind}"
        shapes = []
        cited = []
        for number in plan.entries:
            obj = self._objects.get(number)
            if isinstance(obj, CoordRelation):
                shapes.append(f"{self._cite(number)}: batch {obj.batch_shape}")
                cited.append(self._cite(number))
        return GraphShapeError(
            rules.format_graph(
                "geo-graph-shape",
                operation=operation,
                query=describe(plan.query),
                shapes="; ".join(shapes),
            ),
            operation=operation,
            query=(plan.query.kind, *plan.query.names),
            relations=tuple(cited),
        )

    @reads
    def plan(self, kind: str, *names: str, **named: str) -> Plan:
        """The derivation of a query (names-only steps); see ``explain`` for code."""
        coordinate = bool(self._index.coordinate)
        return self._plan_of(kind, self._query_names(kind, names, named, coordinate))

    def _query_names(
        self, kind: str, names: tuple[Any, ...], named: Mapping[str, Any], coordinate: bool
    ) -> tuple[str, ...]:
        """The long names of a query given by long names or by frames (and ``coord=``),
        the pinned slot filled for a coordinate query."""
        relation = _plan.query_kind(kind, coordinate)
        names, named = _frames.names_by_frames(kind, relation, names, named)  # frames: long
        return _pinned_names(kind, _names_of(kind, names, named, self), coordinate)

    def derivable(self, kind: str, *names: str, **named: str) -> bool:
        """Whether the query can be derived (semantic graphs answer this too)."""
        try:
            self.plan(kind, *names, **named)
        except _NOT_DERIVABLE:
            return False
        return True

    @reads
    def explain(self, kind: str, *names: str, **named: str) -> str:
        """The derivation of a query as geotypes code that type-checks and runs."""
        from geotypes.graph._explain import explain_code

        plan = self.plan(kind, *names, **named)
        return explain_code(plan, kind, self._entries)

    @reads
    def check(self) -> list[Diagnostic]:
        """Every diagnostic of the graph: each cycle (a relation that closed one when it
        was added and that the others still derive), with its residual now."""
        found: list[Diagnostic] = []
        for number, entry in self._entries.items():
            if not entry.cycle:
                continue
            assert entry.rel is not None
            others = RelationGraph(strict=False)
            others._entries = {n: e for n, e in self._entries.items() if n != number}
            others._objects = {n: o for n, o in self._objects.items() if n != number}
            others._rebuild()
            cycle = others._cycle("RelationGraph.check", entry.rel, entry.relation)
            if cycle is not None:
                message, residual, cited = cycle
                relations = (self._cite(number), *cited)
                found.append(Diagnostic("geo-graph-cycle", message, relations, residual))
        return found

    # ------------------------------------------------------------ drawing

    @reads
    def describe(self) -> str:
        """The graph as text: bodies with their points and frames, then every relation."""
        return draw_text(self._drawing())

    def to_dot(
        self, highlight: Sequence[str] | None = None, refused: Iterable[Relation] = ()
    ) -> str:
        """The graph in Graphviz DOT; ``highlight=("pose", *names)`` draws a derivation
        bold, ``refused`` relations (e.g. the one an ``add`` refused) are drawn red."""
        return draw_dot(self._drawing(highlight, refused))

    def to_mermaid(
        self, highlight: Sequence[str] | None = None, refused: Iterable[Relation] = ()
    ) -> str:
        """The graph as a Mermaid flowchart (same options as ``to_dot``)."""
        return draw_mermaid(self._drawing(highlight, refused))

    def render(
        self, path: str, highlight: Sequence[str] | None = None, refused: Iterable[Relation] = ()
    ) -> str:
        """Draw the graph to ``path`` (.svg, .png, .pdf) with Graphviz; returns the path."""
        return render_file(self.to_dot(highlight, refused), path)

    def plot(
        self, root: _frame.Frame[Any, Any] | str, ax: Any = None, *, scale: float | None = None
    ) -> Any:
        """Draw every frame's axes w.r.t. ``root``, and twists and wrenches as arrows
        (matplotlib, ``pip install 'geotypes-rigid[plot]'``); the 3D Axes drawn on."""
        from geotypes.graph._plot import plot

        return plot(self, root, ax, scale=scale)

    @reads
    def _drawing(
        self, highlight: Sequence[str] | None = None, refused: Iterable[Relation] = ()
    ) -> Any:
        from geotypes.graph._draw import Drawing

        plan = None
        if highlight:
            plan = self.plan(highlight[0], *highlight[1:])
        entries = dict(self._entries)
        for number, relation in enumerate(refused, start=1):
            rel = Rel(type(relation).__name__, relation.names)
            entries[-number] = Entry("relation", rel, relation, source="refused")
        diagnostics = self.check() if self._objects else []
        return Drawing.of(entries, self._index, plan, diagnostics)

    # ------------------------------------------------------------ records

    @reads
    def to_dict(self) -> dict[str, Any]:
        """The graph as JSON-able data (``from_dict`` reads it back, re-validating)."""
        items: list[dict[str, Any]] = []
        for entry in self._entries.values():
            if entry.what == "attach":
                items.append(
                    {
                        "attach": entry.body,
                        "points": list(entry.points),
                        "orientation_frames": list(entry.frames),
                    }
                )
            elif entry.what == "rigid":
                assert entry.rel is not None
                items.append({"rigid": list(entry.rel.names)})
            else:
                assert entry.rel is not None
                assert entry.relation is not None
                item: dict[str, Any] = {"kind": entry.rel.kind, "names": list(entry.rel.names)}
                if isinstance(entry.relation, CoordRelation):
                    item["numbers"] = np.asarray(entry.relation).tolist()
                item["static"] = entry.static
                if entry.source is not None:
                    item["source"] = entry.source
                items.append(item)
        return {"format": FORMAT, "version": VERSION, "strict": self.strict, "items": items}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> RelationGraph:
        """A graph from ``to_dict`` data: every relation is built and added again."""
        _records.check(data, FORMAT, VERSION)  # a RecordError naming the item, or sound data
        where = "RelationGraph.from_dict"
        if not isinstance(data, Mapping) or data.get("format") != FORMAT:
            raise ValueError(f"{where}: not a {FORMAT} record (no 'format': {FORMAT!r})")
        if data.get("version") != VERSION:
            raise ValueError(f"{where}: unsupported version {data.get('version')!r}")
        items = data.get("items")
        if not isinstance(items, list):
            raise ValueError(f"{where}: 'items' must be a list")
        graph = cls(strict=bool(data.get("strict", False)))
        for position, item in enumerate(items):
            if not isinstance(item, Mapping):
                raise ValueError(f"{where}: item {position} is not an object")
            if "attach" in item:
                graph.attach(
                    item["attach"],
                    points=item.get("points", ()),
                    orientation_frames=item.get("orientation_frames", ()),
                )
            elif "rigid" in item:
                body, ref_body = item["rigid"]
                graph.rigid(body, ref_body)
            else:
                kind = item.get("kind")
                if kind not in _CLASSES:
                    raise ValueError(f"{where}: item {position}: unknown kind {kind!r}")
                names = item.get("names")
                if not isinstance(names, list):
                    raise ValueError(f"{where}: item {position}: 'names' must be a list")
                args: list[Any] = list(names)
                if rules.RELATIONS[kind].coordinate:
                    if "numbers" not in item:
                        raise ValueError(f"{where}: item {position}: {kind} needs 'numbers'")
                    args.append(item["numbers"])
                build: Any = _CLASSES[kind]
                graph.add(
                    build(*args),
                    static=bool(item.get("static", False)),
                    source=item.get("source"),
                )
        return graph

    def to_json(self) -> str:
        """``to_dict`` as JSON text."""
        return json.dumps(self.to_dict())

    @reads
    def __len__(self) -> int:
        """The number of stored relations and rigid declarations."""
        return sum(1 for e in self._entries.values() if e.what != "attach")

    def __repr__(self) -> str:
        return f"RelationGraph({len(self)} relations, strict={self.strict})"


_NOT_DERIVABLE: tuple[type[Exception], ...] = (
    GraphUnknownError,
    GraphDisconnectedError,
    GraphMissingError,
    GraphKindError,
    GraphSelfError,
    GraphAttachmentError,
)


_show = _plan.show


def _pinned_names(kind: str, names: tuple[str, ...], coordinate: bool) -> tuple[str, ...]:
    """Orientation and pose queries have no coordinate frame: it is the reference frame."""
    if coordinate and kind in ("orientation", "pose") and len(names) in (4, 6):
        return (*names, names[-2])
    return names


def _names_of(
    kind: str, names: tuple[str, ...], named: Mapping[str, str], graph: RelationGraph
) -> tuple[str, ...]:
    """Positional and keyword names in slot order (keywords are slot names)."""
    if not named:
        return names
    relation = _plan.query_kind(kind, bool(graph._index.coordinate))
    slots = list(rules.RELATIONS[relation].slots)
    if kind in ("orientation", "pose") and "coord_frame" in slots:
        slots.remove("coord_frame")
    values = dict(zip(slots, names, strict=False))
    for slot, name in named.items():
        if slot not in slots or slot in values:
            raise TypeError(f"RelationGraph.{kind}: unexpected or repeated name {slot!r}")
        values[slot] = name
    missing = [s for s in slots if s not in values]
    if missing:
        raise TypeError(f"RelationGraph.{kind}: missing {', '.join(missing)}")
    return tuple(values[s] for s in slots)


def _coincide(position: Any, slot: str, body: str) -> Any:
    """``as_point_of(body)`` / ``as_reference_point_of(body)`` of a position (the table's)."""
    return getattr(position, _plan._COINCIDE[slot])(body)


def _zero(rel: Rel) -> Any:
    cls: Any = _CLASSES[rel.kind]
    row = rules.RELATIONS[rel.kind]
    if row.coordinate:
        assert row.shape is not None
        return cls(*rel.names, np.zeros(row.shape))
    return cls(*rel.names)


#: Plans longer than this run in a loop: compiling thousands of lines costs more than
#: the loop saves.
LONG_PLAN = 48


_FIRST, _SECOND = operator.itemgetter(0), operator.itemgetter(1)


def _kernel(key: tuple[str, str]) -> Callable[..., Any] | None:
    """The kernel function of a table operation on its operands' numbers only, or None."""
    op = rules.OPERATIONS.get(key)
    if op is None or op.kernel is None or op.forms or op.number_params or op.name_params:
        return None
    kernel: Callable[..., Any] | None = getattr(_kernels, op.kernel, None)
    return kernel


def _folding(step: _plan.Step) -> Callable[[Mapping[int, Any]], Any] | None:
    """A fold step's run: the kernels of its compose (and inverse) on the stored numbers in
    one loop, the relations of the chain in order, and only the result built (its names
    were computed and every constraint checked when it was planned); None if the
    operation has no kernel to fold with (then the chain runs step by step).

    The same kernels, in the same order, as the chain of ``compose`` calls: a running
    result R_k = compose(R_k-1, N_k) with N_k a stored relation's numbers or their inverse."""
    assert step.op is not None
    kind = step.op[0]
    compose = _kernel(step.op)
    inverse = _kernel((kind, "inverse"))
    if compose is None or (inverse is None and any(map(_SECOND, step.fold))):
        return None
    invert: Callable[..., Any] = inverse or compose  # (never called without an inverse)
    entries = tuple(map(_FIRST, step.fold))
    inverted = tuple(map(_SECOND, step.fold))
    cls = _CLASSES[kind]
    names = step.rel.names
    accel = _accel_fold(step.op)
    new, set_names, set_numbers = _relation._new, _relation._set_names, _relation._set_numbers

    def run(s: Mapping[int, Any]) -> Any:
        numbers = [s[entry]._numbers for entry in entries]
        value = None if accel is None else accel(numbers, inverted)
        if value is None:  # the kernels in Python (also any batch)
            value = invert(numbers[0]) if inverted[0] else numbers[0]
            for m, inv in zip(numbers[1:], inverted[1:], strict=True):
                value = compose(value, invert(m) if inv else m)
        result = new(cls)
        set_names(result, names)
        set_numbers(result, value)
        return result

    return run


def _accel_fold(key: tuple[str, str]) -> Callable[..., Any] | None:
    """The compiled fold of 4x4 poses (``_accel.fold_poses``), None without one."""
    if key[1] != "compose" or _plan._family(key[0]) != "Pose":
        return None
    accel = _relation._accel
    return getattr(accel, "fold_poses", None) if accel is not None else None


def _interpret(plan: Plan) -> Callable[[dict[int, Any]], Any]:
    """A long plan as a loop over its steps (same calls as ``_compile``'s function).

    Loads are read at once (a plan's operands are its stored relations) and each step's
    operands are freed after their last use, as ``_compile``'s ``del`` does."""
    steps = plan.steps
    last_use: dict[int, int] = {}
    for index, step in enumerate(steps):
        for arg in step.args:
            last_use[arg] = index
    loads: list[tuple[int, int]] = []  # (step, entry)
    program: list[tuple[int, Any, str, tuple[int, ...], tuple[Any, ...], tuple[int, ...]]] = []
    classmethods: dict[tuple[str, str], bool] = {}
    folds: dict[int, Any] = {}
    for index, step in enumerate(steps):
        args = step.args
        free = tuple({a: None for a in args if last_use[a] == index})
        how = step.how
        if how == "load":
            loads.append((index, step.entry))
            continue
        if how == "fold":
            program.append((index, None, "", (), (), free))
            folds[index] = _folding(step)
            continue
        if how == "zero":
            program.append((index, _zero(step.rel), "", (), (), free))
            continue
        op = step.op
        assert op is not None
        cls_method = classmethods.get(op)
        if cls_method is None:
            cls_method = classmethods[op] = rules.OPERATIONS[op].classmethod
        extra: tuple[Any, ...] = step.extra if how == "coincide" else ()
        owner = _CLASSES[op[0]] if cls_method else None
        program.append((index, owner, op[1], args, extra, free))
    size = len(steps)
    zeros = {index for index, step in enumerate(steps) if step.how == "zero"}

    def run(s: dict[int, Any]) -> Any:
        values: list[Any] = [None] * size
        for index, entry in loads:
            values[index] = s[entry]
        for index, thing, name, args, extra, free in program:
            if index in zeros:
                value = thing
            elif index in folds:
                value = folds[index](s)
            elif thing is not None:
                value = getattr(thing, name)(*[values[a] for a in args])
            else:
                value = getattr(values[args[0]], name)(*[values[a] for a in args[1:]], *extra)
            for a in free:
                values[a] = None
            values[index] = value
        return values[-1]

    return run


def _compile(plan: Plan) -> Callable[[dict[int, Any]], Any]:
    """The plan as one Python function of the stored relations (by entry number)."""
    folds = {i: _folding(step) for i, step in enumerate(plan.steps) if step.how == "fold"}
    if None in folds.values():
        plan, folds = _plan.unfold(plan), {}  # a fold without kernels: step by step
    if len(plan.steps) == 1 and folds:  # a long chain of poses, ...: the fold is the plan
        folding = folds[0]
        assert folding is not None
        return folding
    if len(plan.steps) > LONG_PLAN:
        return _interpret(plan)
    namespace: dict[str, Any] = {"_coincide": _coincide}
    lines = ["def run(s):"]
    last_use = {arg: index for index, step in enumerate(plan.steps) for arg in step.args}
    for index, step in enumerate(plan.steps):
        if index:  # free intermediate results at once (batches: reuse their memory)
            done = [f"v{a}" for a in plan.steps[index - 1].args if last_use.get(a) == index - 1]
            if done:
                lines.append(f"    del {', '.join(dict.fromkeys(done))}")
        target = f"v{index}"
        if step.how == "load":
            lines.append(f"    {target} = s[{step.entry}]")
        elif step.how == "zero":
            namespace[f"_z{index}"] = _zero(step.rel)
            lines.append(f"    {target} = _z{index}")
        elif step.how == "fold":
            namespace[f"_f{index}"] = folds[index]
            lines.append(f"    {target} = _f{index}(s)")
        elif step.how == "coincide":
            assert step.op is not None
            namespace[f"_b{index}"] = step.extra[0]
            slot = "point" if step.op[1] == "as_point_of" else "ref_point"
            lines.append(f"    {target} = _coincide(v{step.args[0]}, {slot!r}, _b{index})")
        else:
            assert step.op is not None
            owner, name = step.op
            op = rules.OPERATIONS[step.op]
            if op.classmethod:
                namespace[f"_c{index}"] = _CLASSES[owner]
                args = ", ".join(f"v{a}" for a in step.args)
                lines.append(f"    {target} = _c{index}.{name}({args})")
            else:
                subject, *rest = step.args
                args = ", ".join(f"v{a}" for a in rest)
                lines.append(f"    {target} = v{subject}.{name}({args})")
    lines.append(f"    return v{len(plan.steps) - 1}")
    code = compile("\n".join(lines) + "\n", "<geotypes graph plan>", "exec")
    exec(code, namespace)  # generated from a plan of table operations, no user text
    run: Callable[[dict[int, Any]], Any] = namespace["run"]
    return run


def _angle(r: np.ndarray[Any, Any]) -> float:
    """The largest rotation angle of (a batch of) rotation matrices, accurate near zero."""
    skew = np.stack(
        [r[..., 2, 1] - r[..., 1, 2], r[..., 0, 2] - r[..., 2, 0], r[..., 1, 0] - r[..., 0, 1]],
        axis=-1,
    )
    sine = np.linalg.norm(skew, axis=-1) / 2.0
    cosine = (np.trace(r, axis1=-2, axis2=-1) - 1.0) / 2.0
    return float(np.max(np.arctan2(sine, cosine)))


def _residual(
    kind: str, given: np.ndarray[Any, Any], derived: np.ndarray[Any, Any]
) -> dict[str, float]:
    """How far a relation closing a cycle is from its derivation: translation, angle, ..."""
    family = kind.removesuffix("Coord")
    if family == "Pose":
        rotation = np.swapaxes(given[..., :3, :3], -1, -2) @ derived[..., :3, :3]
        translation = np.linalg.norm(given[..., :3, 3] - derived[..., :3, 3], axis=-1)
        return {"translation": float(np.max(translation)), "angle": _angle(rotation)}
    if family == "Orientation":
        return {"angle": _angle(np.swapaxes(given, -1, -2) @ derived)}
    difference = given - derived
    if family == "Position":
        return {"translation": float(np.max(np.linalg.norm(difference, axis=-1)))}
    components = rules.RELATIONS[kind].components
    if components:
        first, second = components
        return {
            first: float(np.max(np.linalg.norm(difference[..., :3], axis=-1))),
            second: float(np.max(np.linalg.norm(difference[..., 3:], axis=-1))),
        }
    return {"norm": float(np.max(np.linalg.norm(difference, axis=-1)))}


def _install_queries() -> None:
    """One method per query kind, its parameters the slot names (pinned frames dropped)."""
    for kind, semantic in _plan.KINDS.items():
        source = _frames.query_source(kind, semantic + "Coord")  # long names, or frames
        namespace: dict[str, Any] = dict(_frames.NAMESPACE)
        exec(compile(source, f"<geotypes graph {kind}>", "exec"), namespace)
        method = namespace[kind]
        method.__qualname__ = f"RelationGraph.{kind}"
        method.__doc__ = (
            f"The {rules.RELATIONS[semantic + 'Coord'].summary}, derived from the stored "
            "relations (names in slot order; keywords are slot names; or frames, as "
            f"{semantic}Coord.of takes them)."
        )
        setattr(RelationGraph, kind, method)


_install_queries()
