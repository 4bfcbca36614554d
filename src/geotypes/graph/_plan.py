"""The derivation engine of ``RelationGraph``: plans made of the table's operations.

Stdlib only, and names only: a plan is a list of steps, each one an operation
of ``rules.OPERATIONS`` (by ``(owner, name)``) applied to stored relations or to
earlier steps. Every step is checked against the table's constraints while it
is planned and its result names are the table's result slots, so a plan is a
chain of operations the runtime (and mypy) accept by construction. The numeric
graph (``_store``) executes plans; the same plans describe semantic graphs.

Search: positions, orientations and poses are paths over points, orientation
frames and frames; velocities and twists are paths over bodies; forces, torques
and wrenches never chain. Each path is a shortest path (Dijkstra) where a step
costs its number of operations (sub-derivations included: the orientations of
changes of coordinate frame, the positions of changes of point); ties go to the
relations added first, so plans are deterministic.
"""

from __future__ import annotations

import contextlib
import difflib
import heapq
import itertools
import operator
import re
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, NamedTuple

from geotypes import rules
from geotypes.graph._errors import (
    GraphAttachmentError,
    GraphDisconnectedError,
    GraphError,
    GraphKindError,
    GraphMissingError,
    GraphSelfError,
    GraphUnknownError,
)

__all__ = [
    "KINDS",
    "Index",
    "Plan",
    "Planner",
    "Rel",
    "Step",
    "describe",
    "query_kind",
    "unfold",
]

#: Query name -> the semantic relation it returns (the Coord twin for numbers).
KINDS: dict[str, str] = {
    "position": "Position",
    "orientation": "Orientation",
    "pose": "Pose",
    "linear_velocity": "LinearVelocity",
    "angular_velocity": "AngularVelocity",
    "twist": "Twist",
    "force": "Force",
    "torque": "Torque",
    "wrench": "Wrench",
    # accelerations (dynamics.md): derived in _accelerations
    "angular_acceleration": "AngularAcceleration",
    "linear_acceleration": "LinearAcceleration",
    "spatial_acceleration": "SpatialAcceleration",
}

#: The pseudo-kind of a ``rigid()`` declaration: a zero twist between two bodies.
RIGID = "Rigid"

#: What each kind of slot names.
_POINT_SLOTS = ("point", "ref_point")
_FRAME_SLOTS = ("orientation_frame", "ref_orientation_frame", "coord_frame")
_BODY_SLOTS = ("body", "ref_body")
_NAMESPACE = {
    **dict.fromkeys(_POINT_SLOTS, "point"),
    **dict.fromkeys(_FRAME_SLOTS, "orientation frame"),
    **dict.fromkeys(_BODY_SLOTS, "body"),
}


def query_kind(kind: str, coordinate: bool) -> str:
    """The relation class a query of ``kind`` ("pose", ...) returns."""
    try:
        semantic = KINDS[kind]
    except KeyError:
        raise GraphKindError(
            rules.format_graph(
                "geo-graph-kind",
                operation="RelationGraph.explain",
                why=f"no query {kind!r}; the queries are {', '.join(KINDS)}",
            ),
            operation="RelationGraph.explain",
        ) from None
    return semantic + "Coord" if coordinate else semantic


# --------------------------------------------------------------------------
# Relations as names, and fragments of derivations.
# --------------------------------------------------------------------------


#: Each relation's slot positions, by slot name.
_SLOT_INDEX: dict[str, dict[str, int]] = {
    name: {slot: index for index, slot in enumerate(row.slots)}
    for name, row in rules.RELATIONS.items()
}


class Rel(NamedTuple):
    """A relation as names only: its class name and its names in slot order."""

    kind: str
    names: tuple[str, ...]

    def slot(self, slot: str) -> str:
        return self.names[_SLOT_INDEX[self.kind][slot]]

    def get(self, slot: str) -> str | None:
        index = _SLOT_INDEX.get(self.kind, {}).get(slot)
        return None if index is None else self.names[index]


def describe(rel: Rel) -> str:
    """The relation in the paper's words, with its names: ``pose of (e,[a])|C w.r.t. ...``."""
    if rel.kind == RIGID:
        return f"rigid connection of {rel.names[0]} and {rel.names[1]} (zero twist)"
    row = rules.RELATIONS[rel.kind]
    by_slot = dict(zip(row.slots, rel.names, strict=True))
    return f"{rel.kind} ({_SLOT_TOKEN.sub(lambda m: by_slot[m[0]], row.summary)})"


#: A slot name inside a table summary (not the English word "point" in "reference point").
_SLOTS = "|".join(sorted(rules.SLOT_LABELS, key=len, reverse=True))
_SLOT_TOKEN = re.compile(
    rf"(?<=[|\[(])(?:{_SLOTS})\b|(?<=of |on |by )(?:{_SLOTS})\b|(?<=w\.r\.t\. )(?:{_SLOTS})\b"
    rf"|\b(?:{_SLOTS})(?=[|\],)]|$)"
)


class Frag:
    """A derivation of one relation: a stored relation, or an operation on fragments.

    ``newest`` is the newest stored relation it reads: ties go to older derivations.
    """

    __slots__ = (
        "args",
        "cost",
        "entry",
        "extra",
        "fold",
        "how",
        "newest",
        "op",
        "partial",
        "rel",
    )

    def __init__(
        self,
        rel: Rel,
        cost: int,
        how: str,  # "load" | "op" | "coincide" | "zero"
        op: tuple[str, str] | None = None,
        args: tuple[Frag, ...] = (),
        entry: int = -1,
        extra: tuple[str, ...] = (),
        newest: int = -1,
    ) -> None:
        self.rel = rel
        self.cost = cost
        self.how = how
        self.op = op
        self.args = args
        self.entry = entry
        self.extra = extra
        self.newest = newest
        self.partial: tuple[Rel, ...] = ()  # a chain: the result of each compose
        #: The stored relations it chains, as (entry, inverted, stored names) in order:
        #: one for a stored relation or its inverse, all of a fold's; () otherwise.
        self.fold: tuple[tuple[int, bool, Rel], ...] = ()


def _load(entry: int, rel: Rel) -> Frag:
    frag = Frag(rel, 0, "load", entry=entry, newest=entry)
    frag.fold = ((entry, False, rel),)
    return frag


def apply(key: tuple[str, str], operands: Sequence[Rel]) -> Rel:
    """The result names of the table operation ``key`` on ``operands``, checked."""
    found = _APPLIERS.get(key)
    if found is None:
        found = _APPLIERS[key] = _applier(key)
    return found(operands)


_APPLIERS: dict[tuple[str, str], Callable[[Sequence[Rel]], Rel]] = {}


def _applier(key: tuple[str, str]) -> Callable[[Sequence[Rel]], Rel]:
    """``apply`` of one operation as a compiled function: the operands' kinds, then the
    table's constraints and result slots as index pairs (generated, no names in it);
    a mismatch is a planner bug (AssertionError)."""
    kinds, constraints, result_kind, result = _compiled(key)
    count = len(kinds)
    unpack = ", ".join(f"(k{a}, n{a})" for a in range(count)) + ","
    wrong = " or ".join(f"k{a} != {kinds[a]!r}" for a in range(count))
    tests = " or ".join(f"n{a}[{i}] != n{b}[{j}]" for (a, i), (b, j) in constraints)
    items = "".join(f"n{a}[{i}], " for a, i in result)
    source = "def apply(operands):\n"
    source += "    if len(operands) != _COUNT:\n        raise ValueError(_ARITY)\n"
    source += f"    {unpack} = operands\n"
    source += f"    if {wrong}:\n"
    source += "        raise AssertionError(f'plan: {_KEY} given {[o.kind for o in operands]}')\n"
    if tests:
        source += f"    if {tests}:\n        raise AssertionError(_BROKEN)  # a planner bug\n"
    source += f"    return _new(_Rel, ({result_kind!r}, ({items})))\n"
    namespace: dict[str, Any] = {
        "_COUNT": count,
        "_ARITY": f"plan: {key} takes {count} operands",
        "_KEY": key,
        "_BROKEN": f"plan: {key} breaks a constraint",
        "_new": tuple.__new__,
        "_Rel": Rel,
    }
    exec(compile(source, f"<geotypes apply {key[0]}.{key[1]}>", "exec"), namespace)
    function: Callable[[Sequence[Rel]], Rel] = namespace["apply"]
    return function


_Compiled = tuple[
    tuple[str, ...],
    tuple[tuple[tuple[int, int], tuple[int, int]], ...],
    str,
    tuple[tuple[int, int], ...],
]
_COMPILED: dict[tuple[str, str], _Compiled] = {}


def _compiled(key: tuple[str, str]) -> _Compiled:
    """An operation's constraints and result slots as (operand, slot) index pairs."""
    found = _COMPILED.get(key)
    if found is None:
        op = rules.OPERATIONS[key]
        kinds = tuple(op.operand_kind(operand) for operand in op.operands)

        def index(ref: tuple[str, str]) -> tuple[int, int]:
            position = op.operands.index(ref[0])
            return position, rules.RELATIONS[kinds[position]].slots.index(ref[1])

        found = (
            kinds,
            tuple((index(c.given), index(c.expected)) for c in op.constraints),
            op.result.kind,
            tuple(index(ref) for ref in op.result.slots),
        )
        _COMPILED[key] = found
    return found


_COMPOSERS: dict[
    tuple[str, str], Callable[[tuple[str, ...], tuple[str, ...]], tuple[str, ...] | None]
] = {}


def _composer(
    key: tuple[str, str],
) -> Callable[[tuple[str, ...], tuple[str, ...]], tuple[str, ...] | None]:
    """``apply`` of a two-operand operation on names as one compiled function: the
    result names, or None when a constraint breaks (generated from the table's index
    pairs, no names in it)."""
    found = _COMPOSERS.get(key)
    if found is None:
        _, constraints, _, result = _compiled(key)
        operand = ("x", "y")
        tests = " or ".join(
            f"{operand[a]}[{i}] != {operand[b]}[{j}]" for (a, i), (b, j) in constraints
        )
        items = ", ".join(f"{operand[a]}[{i}]" for a, i in result)
        source = "def compose(x, y):\n"
        if tests:
            source += f"    if {tests}:\n        return None\n"
        source += f"    return ({items},)\n"
        namespace: dict[str, Any] = {}
        exec(compile(source, f"<geotypes plan {key[0]}.{key[1]}>", "exec"), namespace)
        found = _COMPOSERS[key] = namespace["compose"]
    return found


def _op(key: tuple[str, str], *args: Frag) -> Frag:
    if len(args) == 1:  # the most frequent (an inverse, a part), without generators
        (arg,) = args
        frag = Frag(apply(key, (arg.rel,)), 1 + arg.cost, "op", key, args, newest=arg.newest)
    else:
        rel = apply(key, [a.rel for a in args])
        newest = max(a.newest for a in args)
        frag = Frag(rel, 1 + sum(a.cost for a in args), "op", key, args, newest=newest)
    if key[1] == "inverse" and args[0].how == "load":  # a stored relation's inverse
        entry, _, stored = args[0].fold[0]
        frag.fold = ((entry, True, stored),)
    return frag


#: The coincidence operations of the table (semantics.md, second edition), by slot.
_COINCIDE = {"point": "as_point_of", "ref_point": "as_reference_point_of"}


def coincide(frag: Frag, slot: str, body: str) -> Frag:
    """The position with the point (or reference point) read as the point of ``body``
    coinciding with it: the table's ``as_point_of`` / ``as_reference_point_of``."""
    key = (frag.rel.kind, _COINCIDE[slot])
    op = rules.OPERATIONS[key]
    (name_param,) = (p.name for p in op.params if p.kind == "name")
    for constraint in op.constraints:  # none today; checked if the table adds some
        if frag.rel.slot(constraint.given[1]) != frag.rel.slot(constraint.expected[1]):
            raise AssertionError(f"plan: {op.label} breaks {constraint}")
    names = tuple(
        body if operand == name_param else frag.rel.slot(ref_slot)
        for operand, ref_slot in op.result.slots
    )
    return Frag(
        Rel(op.result.kind, names),
        frag.cost + 1,
        "coincide",
        key,
        (frag,),
        extra=(body,),
        newest=frag.newest,
    )


def _chain(path: Sequence[Frag]) -> Frag:
    """``path[0].compose(path[1]).compose(...)``, flat (chains may be long): how "chain",
    or how "fold" for a long chain of stored relations (and their inverses)."""
    if len(path) == 1:
        return path[0]
    key = (path[0].rel.kind, "compose")
    if len(path) >= FOLD:
        folded = _fold(key, path)
        if folded is not None:
            return folded
    kinds, _, result_kind, _ = _compiled(key)
    compose = _composer(key)
    partial = []
    rel = path[0].rel
    for frag in path[1:]:  # apply(key, (rel, frag.rel)), compiled: chains may be long
        if rel.kind != kinds[0] or frag.rel.kind != kinds[1]:
            raise AssertionError(f"plan: {key} given a {rel.kind} and a {frag.rel.kind}")
        names = compose(rel.names, frag.rel.names)
        if names is None:
            raise AssertionError(f"plan: {key} breaks a constraint")  # a planner bug
        rel = Rel(result_kind, names)
        partial.append(rel)
    chain = Frag(
        rel,
        sum(f.cost for f in path) + len(path) - 1,
        "chain",
        key,
        tuple(path),
        newest=max(f.newest for f in path),
    )
    chain.partial = tuple(partial)
    return chain


#: Chains of at least this many stored relations are planned as one "fold" step.
FOLD = 16


def _fold(key: tuple[str, str], path: Sequence[Frag]) -> Frag | None:
    """The chain as one fold of its stored relations (how "fold", ``args`` the path,
    ``fold`` its relations), or None if it is not a chain of stored relations of the
    operation's kind and their inverses.

    Its result names are the left fold's, every constraint of every compose checked
    (``_folder``): the same as ``_chain``'s last partial result, without the others."""
    folder = _folder(key)
    if folder is None:
        return None
    kind = key[0]
    items = tuple(itertools.chain.from_iterable(map(_FOLDED, path)))
    if len(items) != len(path) or set(map(_FIRST, map(_THIRD, items))) != {kind}:
        return None  # a step that is not a stored relation (or its inverse), or a fold
    names = folder(list(map(_NAMES, path)))
    if names is None:
        raise AssertionError(f"plan: {key} breaks a constraint")  # a planner bug
    folded = Frag(
        Rel(kind, names),
        len(path) - 1 + sum(map(_SECOND, items)),  # a compose per step, and the inverses
        "fold",
        key,
        tuple(path),
        newest=max(map(_FIRST, items)),
    )
    folded.fold = items
    return folded


_FIRST, _SECOND, _THIRD = operator.itemgetter(0), operator.itemgetter(1), operator.itemgetter(2)
_FOLDED, _NAMES = operator.attrgetter("fold"), operator.attrgetter("rel.names")


_FOLDERS: dict[
    tuple[str, str], Callable[[Sequence[tuple[str, ...]]], tuple[str, ...] | None] | None
] = {}


def _folder(
    key: tuple[str, str],
) -> Callable[[Sequence[tuple[str, ...]]], tuple[str, ...] | None] | None:
    """The names of ``names[0].compose(names[1]).compose(...)`` as one compiled loop, or
    None when a constraint of a compose breaks; None for an operation that does not fold.

    An operation folds when its operands and result are one kind and each result slot
    is the same slot of an operand: then slot i of the running result is slot i of the
    first relation (a slot of ``self``) or of the latest one (of ``other``), so each
    compose's constraints compare the first or the previous relation with the next one
    (generated from the table's index pairs, no names in it)."""
    if key in _FOLDERS:
        return _FOLDERS[key]
    kinds, constraints, result_kind, result = _compiled(key)
    found = None
    if len(kinds) == 2 and kinds[0] == kinds[1] == result_kind and all(
        i == slot for slot, (_, i) in enumerate(result)
    ):
        running = {slot: ("f" if a == 0 else "q") for slot, (a, _) in enumerate(result)}

        def ref(a: int, i: int) -> str:
            return f"{running[i]}[{i}]" if a == 0 else f"p[{i}]"

        tests = " or ".join(f"{ref(a, i)} != {ref(b, j)}" for (a, i), (b, j) in constraints)
        items = ", ".join(f"{running[slot]}[{slot}]" for slot in range(len(result)))
        source = "def fold(names):\n    f = q = names[0]\n"
        source += "    for p in _islice(names, 1, None):\n"
        if tests:
            source += f"        if {tests}:\n            return None\n"
        source += "        q = p\n"
        source += f"    return ({items},)\n"
        namespace: dict[str, Any] = {"_islice": itertools.islice}
        exec(compile(source, f"<geotypes fold {key[0]}.{key[1]}>", "exec"), namespace)
        found = namespace["fold"]
    _FOLDERS[key] = found
    return found


def _zero(rel: Rel, entry: int) -> Frag:
    """A zero relation declared by ``rigid()``: a construction, shown in explain."""
    return Frag(rel, 1, "zero", entry=entry, newest=entry)


# --------------------------------------------------------------------------
# Plans.
# --------------------------------------------------------------------------


class Step(NamedTuple):
    """One step: ``how`` is "load" (a stored relation ``entry``), "op" (the table
    operation ``op`` on earlier steps ``args``), "coincide" (``op`` is
    ``as_point_of`` or ``as_reference_point_of``, of body ``extra[0]``), "zero"
    (a zero relation declared by ``rigid()``, entry ``entry``) or "fold" (a long
    chain of ``op``, compose, on stored relations: ``fold`` holds each one's entry,
    whether it is inverted, and its names; ``unfold`` writes it out step by step)."""

    how: str
    rel: Rel
    op: tuple[str, str] | None = None
    args: tuple[int, ...] = ()
    entry: int = -1
    extra: tuple[str, ...] = ()
    fold: tuple[tuple[int, bool, Rel], ...] = ()


@dataclass(frozen=True)
class Plan:
    """A derivation: its steps (the last one is the answer) and its operation count."""

    query: Rel
    steps: tuple[Step, ...]
    cost: int

    @property
    def entries(self) -> tuple[int, ...]:
        """The stored relations (and rigid declarations) the plan reads, in step order."""
        entries: list[int] = []
        for step in self.steps:
            if step.how in ("load", "zero"):
                entries.append(step.entry)
            elif step.how == "fold":
                entries += (entry for entry, _, _ in step.fold)
        return tuple(entries)


def _operations(step: Step) -> int:
    """The number of the table's operations a step applies."""
    if step.how == "fold":
        return len(step.fold) - 1 + sum(1 for _, inverted, _ in step.fold if inverted)
    return 1 if step.how in ("op", "coincide", "zero") else 0


def unfold(plan: Plan) -> Plan:
    """The plan with each fold step written out as the chain it folds: the loads (and
    inverses) of its relations, then one compose per relation after the first (the
    steps ``_emit`` gives a chain that does not fold; ``explain`` shows these)."""
    if all(step.how != "fold" for step in plan.steps):
        return plan
    steps: list[Step] = []
    where: list[int] = []  # the plan's step -> its step here
    loaded: dict[int, int] = {}
    same: dict[tuple[object, ...], int] = {}

    def add(step: Step) -> int:
        if step.how == "load":
            if step.entry not in loaded:
                steps.append(step)
                loaded[step.entry] = len(steps) - 1
            return loaded[step.entry]
        key = (step.how, step.op, step.args, step.entry, step.extra)
        if key not in same:
            steps.append(step)
            same[key] = len(steps) - 1
        return same[key]

    for step in plan.steps:
        if step.how != "fold":
            where.append(add(step._replace(args=tuple(where[a] for a in step.args))))
            continue
        assert step.op is not None
        kind = step.op[0]
        operands: list[tuple[int, Rel]] = []
        for entry, inverted, rel in step.fold:
            index = add(Step("load", rel, None, (), entry))
            if inverted:
                inverse = (kind, "inverse")
                rel = apply(inverse, (rel,))
                index = add(Step("op", rel, inverse, (index,)))
            operands.append((index, rel))
        compose = _composer(step.op)
        previous, rel = operands[0]
        for index, other in operands[1:]:
            names = compose(rel.names, other.names)
            assert names is not None  # checked when planned
            rel = Rel(kind, names)
            previous = add(Step("op", rel, step.op, (previous, index)))
        where.append(previous)
    return Plan(plan.query, tuple(steps), plan.cost)


def _emit(frag: Frag, query: Rel) -> Plan:
    """The steps of a derivation in dependency order (iterative: chains may be long)."""
    steps: list[Step] = []
    done: dict[Frag, int] = {}  # by identity (Frag has no __eq__)
    loaded: dict[int, int] = {}
    same: dict[tuple[object, ...], int] = {}
    stack: list[tuple[Frag, bool]] = [(frag, False)]
    while stack:
        f, ready = stack.pop()
        if f in done:
            continue
        if f.how == "load":
            if f.entry not in loaded:
                steps.append(Step("load", f.rel, None, (), f.entry))
                loaded[f.entry] = len(steps) - 1
            done[f] = loaded[f.entry]
            continue
        if f.how == "fold":  # one step (``done`` has it once: by identity)
            steps.append(Step("fold", f.rel, f.op, (), -1, (), f.fold))
            done[f] = len(steps) - 1
            continue
        if not ready:
            stack.append((f, True))
            stack.extend((a, False) for a in reversed(f.args))
            continue
        args = tuple(done[a] for a in f.args)
        if f.how == "chain":
            previous = args[0]
            for rel, arg in zip(f.partial, args[1:], strict=True):
                key: tuple[object, ...] = ("op", f.op, (previous, arg), -1, ())
                if key not in same:
                    steps.append(Step("op", rel, f.op, (previous, arg)))
                    same[key] = len(steps) - 1
                previous = same[key]
            done[f] = previous
            continue
        key = (f.how, f.op, args, f.entry, f.extra)
        if key in same:  # the same operation on the same operands: computed once
            done[f] = same[key]
            continue
        steps.append(Step(f.how, f.rel, f.op, args, f.entry, f.extra))
        done[f] = same[key] = len(steps) - 1
        if f.how == "load":
            loaded[f.entry] = len(steps) - 1
    if steps[-1].rel != query:
        raise AssertionError(f"plan: derived {steps[-1].rel}, asked {query}")
    return Plan(query, tuple(steps), sum(_operations(s) for s in steps))


# --------------------------------------------------------------------------
# The index: what the graph holds, by domain.
# --------------------------------------------------------------------------


@dataclass
class Index:
    """The graph's structure (no numbers): stored relations by id, in insertion order."""

    coordinate: bool | None = None
    entries: dict[int, Rel] = field(default_factory=dict)
    points: dict[str, tuple[str, int]] = field(default_factory=dict)  # point -> (body, by)
    frames: dict[str, tuple[str, int]] = field(default_factory=dict)  # orientation frame
    known: dict[str, set[str]] = field(
        default_factory=lambda: {"point": set(), "orientation frame": set(), "body": set()}
    )
    by_kind: dict[str, list[int]] = field(default_factory=dict)
    #: domain -> node -> the stored relations touching it, in insertion order.
    incidence: dict[str, dict[str, list[int]]] = field(default_factory=dict)
    #: frame node -> (frame node, derivation of "one w.r.t. the other"): each stored
    #: pose and its inverse, derived once when the pose is added.
    poses: dict[str, list[tuple[str, Frag]]] = field(default_factory=dict)
    #: Whether the stored poses form a forest (no chain of them closes a cycle): then
    #: the chain between two frames is the only one (``tree_path``).
    pose_forest: bool = True
    #: The frame nodes' union-find (node -> a node of its component; roots map to
    #: themselves) and each root's component size.
    _parents: dict[str, str] = field(default_factory=dict)
    _sizes: dict[str, int] = field(default_factory=dict)
    #: The forest of poses, rooted: node -> (its parent, the derivation of "node w.r.t.
    #: parent", of "parent w.r.t. node"); a root has none. Kept while ``pose_forest``.
    _up: dict[str, tuple[str, Frag, Frag]] = field(default_factory=dict)

    def component(self, node: str) -> str:
        """The root of the component of poses ``node`` is in (itself if it has none)."""
        parents = self._parents
        parent = parents.get(node, node)
        while parent != node:
            grand = parents[parent]
            parents[node] = grand  # path halving
            node, parent = grand, parents[grand]
        return node

    def may_derive(self, rel: Rel) -> bool:
        """False if the stored relations certainly derive no ``rel`` (a pose whose frames no
        chain of stored poses joins, where no position or orientation is stored), else True
        (the planner decides): the cycle check of ``add`` without a planner."""
        if _family(rel.kind) != "Pose" or self.by_kind.get("Position"):
            return True
        if self.by_kind.get("Orientation"):
            return True
        _, pose, _, _, _ = _adding(rel.kind)
        p, f, ref_p, ref_f = pose
        names = rel.names
        a = _frame_node(names[p], names[f])
        b = _frame_node(names[ref_p], names[ref_f])
        poses = self.poses
        return a in poses and b in poses and self.component(a) == self.component(b)

    def _join(self, a: str, b: str, forward: Frag, backward: Frag) -> None:
        """Record a pose between frame nodes ``a`` and ``b`` (``forward``: a w.r.t. b,
        ``backward``: b w.r.t. a) in the union-find and the rooted forest: the smaller
        tree is rooted again at its end and hung under the other end."""
        root_a, root_b = self.component(a), self.component(b)
        if root_a == root_b:
            self.pose_forest = False
            self._up = {}  # the search decides from now on
            return
        sizes = self._sizes
        size_a, size_b = sizes.pop(root_a, 1), sizes.pop(root_b, 1)
        if self.pose_forest:
            if size_a <= size_b:
                self._root_at(a)
                self._up[a] = (b, forward, backward)
            else:
                self._root_at(b)
                self._up[b] = (a, backward, forward)
        if size_a < size_b:
            root_a, root_b = root_b, root_a
        self._parents[root_a] = root_a
        self._parents[root_b] = root_a
        sizes[root_a] = size_a + size_b

    def _root_at(self, node: str) -> None:
        """Make ``node`` the root of its tree of poses (reverse the way to the root)."""
        up = self._up
        entry = up.pop(node, None)
        while entry is not None:
            parent, node_to_parent, parent_to_node = entry
            following = up.pop(parent, None)
            up[parent] = (node, parent_to_node, node_to_parent)
            node, entry = parent, following

    def tree_path(self, source: str, target: str) -> list[Frag]:
        """The chain of poses from ``source`` to ``target`` while the poses form a forest
        and both are in one tree (the only chain, so the cheapest: what ``cheapest_path``
        returns), in order: up from each end to where the two ways meet."""
        if source == target:
            raise _NoPath()  # no chain of poses from a frame to itself in a forest
        up = self._up
        position: dict[str, int] = {}
        ups: list[Frag] = []
        node = source
        while True:
            position[node] = len(ups)
            entry = up.get(node)
            if entry is None:
                break
            node = entry[0]
            ups.append(entry[1])
        downs: list[Frag] = []
        node = target
        while node not in position:
            entry = up.get(node)
            if entry is None:
                raise _NoPath()  # another tree (``component`` says so first)
            node = entry[0]
            downs.append(entry[2])
        del ups[position[node] :]
        downs.reverse()
        return ups + downs

    def add(self, entry: int, rel: Rel) -> None:
        self.entries[entry] = rel
        kind, names = rel
        family, pose, domains, known, fixes = _adding(kind)
        self.by_kind.setdefault(family, []).append(entry)
        if pose:
            p, f, ref_p, ref_f = pose
            a = _frame_node(names[p], names[f])
            b = _frame_node(names[ref_p], names[ref_f])
            load = _load(entry, rel)
            inverse = _op((kind, "inverse"), load)
            self._join(a, b, load, inverse)
            poses = self.poses
            poses.setdefault(a, []).append((b, load))
            poses.setdefault(b, []).append((a, inverse))
        for domain, i, j in domains:
            table = self.incidence.setdefault(domain, {})
            first, second = (names[0], names[1]) if kind == RIGID else (names[i], names[j])
            table.setdefault(first, []).append(entry)
            if second != first:
                table.setdefault(second, []).append(entry)
        sets = self.known
        for namespace, i in known:
            sets[namespace].add(names[i])
        for i, j, point in fixes:
            (self.points if point else self.frames).setdefault(names[i], (names[j], entry))

    def attach(self, entry: int, body: str, points: Iterable[str], frames: Iterable[str]) -> None:
        self.known["body"].add(body)
        for point in points:
            self.known["point"].add(point)
            self.points.setdefault(point, (body, entry))
        for frame in frames:
            self.known["orientation frame"].add(frame)
            self.frames.setdefault(frame, (body, entry))

    def of(self, *families: str) -> Iterator[int]:
        """The entries of some families, in insertion order."""
        ids: list[int] = []
        for family in families:
            ids += self.by_kind.get(family, [])
        yield from sorted(ids)


_Adding = tuple[
    str,
    tuple[int, ...],
    tuple[tuple[str, int, int], ...],
    tuple[tuple[str, int], ...],
    tuple[tuple[int, int, bool], ...],
]
_ADDING: dict[str, _Adding] = {}


def _adding(kind: str) -> _Adding:
    """What ``Index.add`` does for a kind, by slot index (computed once per kind): its
    family, the slots of a pose's two frames, the domains it connects (with the slots
    of their ends), the namespaces its names enter, and the (slot, body slot, is a
    point) pairs it fixes to bodies."""
    found = _ADDING.get(kind)
    if found is not None:
        return found
    family = _family(kind)
    if kind == RIGID:
        found = (family, (), (("body", 0, 1),), (("body", 0), ("body", 1)), ())
    else:
        index = _SLOT_INDEX[kind]
        pose: tuple[int, ...] = ()
        if family == "Pose":
            pose = tuple(
                index[s]
                for s in ("point", "orientation_frame", "ref_point", "ref_orientation_frame")
            )
        domains = tuple(
            (domain, index[ends[0]], index[ends[1]])
            for domain, (families, ends) in _DOMAIN_EDGES.items()
            if family in families
        )
        known = tuple((_NAMESPACE[slot], i) for i, slot in enumerate(rules.RELATIONS[kind].slots))
        fixes = tuple(
            (index[slot], index[body_slot], slot.endswith("point"))
            for slot, body_slot in (
                ("point", "body"),
                ("ref_point", "ref_body"),
                ("orientation_frame", "body"),
                ("ref_orientation_frame", "ref_body"),
            )
            if _attaches(kind) and slot in index
        )
        found = (family, pose, domains, known, fixes)
    _ADDING[kind] = found
    return found


def _family(kind: str) -> str:
    """``PoseCoord`` and ``Pose`` -> ``Pose``."""
    return kind.removesuffix("Coord")


def _attaches(kind: str) -> bool:
    """Positions, orientations and poses fix their points and frames to bodies."""
    return _family(kind) in ("Position", "Orientation", "Pose")


# --------------------------------------------------------------------------
# The planner.
# --------------------------------------------------------------------------

Edge = tuple[str, Frag]  # the node reached, and the derivation of "from w.r.t. reached"


def cheapest_path(source: str, target: str, edges: Callable[[str], Iterable[Edge]]) -> list[Frag]:
    """The cheapest chain of edges from ``source`` to ``target``, in order.

    Dijkstra; a step costs its operations plus one compose. Among equally cheap
    chains the one whose newest relation is oldest wins (then the first found),
    so adding a relation never changes an answer it does not improve. ``_NoPath``
    if there is none.
    """
    counter = 0
    heap: list[tuple[int, int, int, str, str, Frag | None]] = [(0, -1, 0, source, "", None)]
    previous: dict[str, tuple[str, Frag | None]] = {}
    while heap:
        cost, newest, _, node, before, frag = heapq.heappop(heap)
        if node in previous:
            continue
        previous[node] = (before, frag)
        if node == target and frag is not None:
            path: list[Frag] = []
            while node != source:
                node, step_frag = previous[node]
                assert step_frag is not None
                path.append(step_frag)
            path.reverse()
            return path
        for other, edge in edges(node):
            if other in previous:
                continue
            counter += 1
            step_cost = edge.cost + (1 if frag is not None else 0)
            heapq.heappush(
                heap, (cost + step_cost, max(newest, edge.newest), counter, other, node, edge)
            )
    raise _NoPath()


class _NoPath(Exception):
    """No derivation; ``needed`` is a relation a step needed, if that was the reason."""

    def __init__(self, needed: Rel | None = None, step: str = "") -> None:
        super().__init__(needed)
        self.needed = needed
        self.step = step


class Planner:
    """Plans of one structure; build a new one (cheap) whenever the structure changes."""

    def __init__(self, index: Index, coordinate: bool | None = None) -> None:
        """``coordinate``: plan coordinate relations (default: as the index holds)."""
        self.index = index
        self.coordinate = bool(index.coordinate) if coordinate is None else coordinate
        self._suffix = "Coord" if self.coordinate else ""
        self._orientations: dict[tuple[str, str], Frag | None] = {}
        self._positions: dict[tuple[str, str, str | None], Frag | None] = {}
        self._needed: list[tuple[Rel, str]] = []

    # ------------------------------------------------------------ public

    def plan(self, kind: str, names: Sequence[str], operation: str) -> Plan:
        """The derivation of the query ``kind`` ("pose", ...) with ``names``, or a refusal."""
        rel = Rel(query_kind(kind, self.coordinate), tuple(names))
        self._check_names(rel, operation)
        self._needed = []
        try:
            frag = getattr(self, "_" + kind)(rel)
        except _NoPath as no_path:
            raise self._refusal(kind, rel, operation, no_path) from None
        return _emit(frag, rel)

    def derivation(self, rel: Rel) -> Plan | None:
        """The cheapest derivation of ``rel`` from the stored relations, or None."""
        kind = next((k for k, v in KINDS.items() if v == _family(rel.kind)), None)
        if kind is None:  # gravity, specific force: stored, never derived
            return None
        self._needed = []
        try:
            return _emit(getattr(self, "_" + kind)(rel), rel)
        except (_NoPath, GraphError):
            return None

    # ------------------------------------------------------------ checks

    def _check_names(self, rel: Rel, operation: str) -> None:
        row = rules.RELATIONS[rel.kind]
        for slot, name in zip(row.slots, rel.names, strict=True):
            namespace = _NAMESPACE[slot]
            known = self.index.known[namespace]
            if name in known:
                continue
            close = tuple(difflib.get_close_matches(name, sorted(known), n=3))
            suggestion = f" (did you mean {' or '.join(rules.quote(c) for c in close)}?)"
            raise GraphUnknownError(
                rules.format_graph(
                    "geo-graph-unknown",
                    operation=operation,
                    what=namespace,
                    name=rules.quote(name),
                    suggestion=suggestion if close else "",
                    plural=_plural(namespace),
                    known=", ".join(rules.quote(k) for k in sorted(known)) or "none",
                ),
                operation=operation,
                query=(rel.kind, *rel.names),
                missing=name,
                suggestions=close,
            )
        if _is_self(rel):
            raise GraphSelfError(
                rules.format_graph("geo-graph-self", operation=operation, semantics=describe(rel)),
                operation=operation,
                query=(rel.kind, *rel.names),
            )
        for slot, body_slot, table in (
            ("point", "body", self.index.points),
            ("ref_point", "ref_body", self.index.points),
            ("orientation_frame", "body", self.index.frames),
            ("ref_orientation_frame", "ref_body", self.index.frames),
        ):
            if not _attaches(rel.kind) or rel.get(slot) is None:
                continue
            fixed = table.get(rel.slot(slot))
            if fixed is not None and fixed[0] != rel.slot(body_slot):
                by = self.index.entries.get(fixed[1])
                first = show(by) if by is not None else "attach()"
                raise GraphAttachmentError(
                    rules.format_graph(
                        "geo-graph-attachment",
                        operation=operation,
                        what=_NAMESPACE[slot],
                        name=rules.quote(rel.slot(slot)),
                        body=rules.quote(fixed[0]),
                        first=first,
                        other=rules.quote(rel.slot(body_slot)),
                        second="the query",
                        hint="",
                    ),
                    operation=operation,
                    query=(rel.kind, *rel.names),
                    relations=(first,),
                    expected=fixed[0],
                    given=rel.slot(body_slot),
                )

    def _refusal(self, kind: str, rel: Rel, operation: str, no_path: _NoPath) -> GraphError:
        query = (rel.kind, *rel.names)
        source, target = _sides(kind, rel)
        domain = _DOMAIN[kind]
        reach_source = self._reach(domain, source)
        reach_target = self._reach(domain, target)
        needed = no_path.needed or (self._needed[0][0] if self._needed else None)
        step = no_path.step or (self._needed[0][1] if self._needed else "")
        connected = target in reach_source
        if needed is not None and (connected or kind in ("force", "torque", "wrench")):
            return GraphMissingError(
                rules.format_graph(
                    "geo-graph-missing",
                    operation=operation,
                    step=step,
                    needed=describe(needed),
                ),
                operation=operation,
                query=query,
                missing=describe(needed),
            )
        if kind in ("force", "torque", "wrench") and connected:
            why = (
                f"no {_family(rel.kind).lower()} on {rules.quote(source)} applied by "
                f"{rules.quote(target)} is stored: forces never chain across bodies "
                "(action and reaction only); ask for the force on "
                f"{rules.quote(source)} applied by each body in contact with it"
            )
            return GraphKindError(
                rules.format_graph("geo-graph-kind", operation=operation, why=why),
                operation=operation,
                query=query,
                reaches={source: reach_source, target: reach_target},
            )
        shown_source = ", ".join(rules.quote(n) for n in reach_source)
        shown_target = ", ".join(rules.quote(n) for n in reach_target)
        return GraphDisconnectedError(
            rules.format_graph(
                "geo-graph-disconnected",
                operation=operation,
                query=describe(rel),
                source=rules.quote(source),
                source_reach="{" + shown_source + "}",
                target=rules.quote(target),
                target_reach="{" + shown_target + "}",
            ),
            operation=operation,
            query=query,
            missing=f"{source} -- {target}",
            reaches={source: reach_source, target: reach_target},
        )

    def _reach(self, domain: str, start: str) -> tuple[str, ...]:
        """Every node of ``domain`` connected to ``start`` by stored relations."""
        adjacency = self._adjacent(domain)
        seen = {start}
        todo = [start]
        while todo:
            node = todo.pop()
            for other, _ in adjacency.get(node, ()):
                if other not in seen:
                    seen.add(other)
                    todo.append(other)
        return tuple(sorted(seen))

    def _adjacent(self, domain: str) -> dict[str, list[tuple[str, int]]]:
        """Undirected adjacency of a domain (for reach): node -> (node, entry)."""
        slots = _DOMAIN_EDGES[domain][1]
        adjacency: dict[str, list[tuple[str, int]]] = {}
        for node, entries in self.index.incidence.get(domain, {}).items():
            for entry in entries:
                rel = self.index.entries[entry]
                ends = rel.names if rel.kind == RIGID else (rel.slot(slots[0]), rel.slot(slots[1]))
                other = ends[1] if ends[0] == node else ends[0]
                adjacency.setdefault(node, []).append((other, entry))
        return adjacency

    # ------------------------------------------------------------ search

    def _shortest(
        self,
        source: str,
        target: str,
        edges: Callable[[str], Iterable[Edge]],
    ) -> Frag:
        """The cheapest chain of edges from ``source`` to ``target``, composed in order."""
        return _chain(cheapest_path(source, target, edges))

    def _kind(self, family: str) -> str:
        return family + self._suffix

    def _reexpress(self, frag: Frag, coord: str | None) -> Frag | None:
        """``frag`` in coordinate frame ``coord`` (change_coordinate_frame), or None."""
        if coord is None or not self.coordinate:
            return frag
        current = frag.rel.slot("coord_frame")
        if current == coord:
            return frag
        orientation = self._orientation_of(current, coord)
        if orientation is None:
            needed = Rel("OrientationCoord", (current, "?", coord, "?", coord))
            body_c = self.index.frames.get(current)
            body_r = self.index.frames.get(coord)
            needed = Rel(
                "OrientationCoord",
                (
                    current,
                    body_c[0] if body_c else "?",
                    coord,
                    body_r[0] if body_r else "?",
                    coord,
                ),
            )
            self._needed.append((needed, f"{frag.rel.kind}.change_coordinate_frame"))
            return None
        return _op((frag.rel.kind, "change_coordinate_frame"), frag, orientation)

    # ------------------------------------------------- orientations

    def _orientation_of(self, frame: str, ref: str) -> Frag | None:
        """The cheapest derivation of the orientation of [frame] w.r.t. [ref], or None."""
        key = (frame, ref)
        if key not in self._orientations:
            fixed, fixed_ref = self.index.frames.get(frame), self.index.frames.get(ref)
            if fixed is None or fixed_ref is None or frame == ref:
                self._orientations[key] = None
            else:
                names = (frame, fixed[0], ref, fixed_ref[0])
                rel = Rel(self._kind("Orientation"), names + ((ref,) if self.coordinate else ()))
                try:
                    self._orientations[key] = self._orientation(rel)
                except _NoPath:
                    self._orientations[key] = None
        return self._orientations[key]

    def _orientation_edges(self, node: str) -> Iterator[Edge]:
        for entry in self._incident("orientation frame", node):
            rel = self.index.entries[entry]
            a, b = rel.slot("orientation_frame"), rel.slot("ref_orientation_frame")
            frag = _load(entry, rel)
            if _family(rel.kind) == "Pose":
                frag = _op((rel.kind, "orientation"), frag)
            if node == a:
                yield b, frag
            if node == b:
                yield a, _op((frag.rel.kind, "inverse"), frag)

    def _orientation(self, rel: Rel) -> Frag:
        frame, ref = rel.slot("orientation_frame"), rel.slot("ref_orientation_frame")
        return self._shortest(
            frame,
            ref,
            self._orientation_edges,
        )

    def _incident(self, domain: str, node: str) -> list[int]:
        """The stored relations touching ``node`` in ``domain``, in insertion order."""
        return self.index.incidence.get(domain, {}).get(node, [])

    # ------------------------------------------------------ positions

    def _position_of(self, point: str, ref: str, coord: str | None) -> Frag | None:
        """The cheapest derivation of the position of ``point`` w.r.t. ``ref`` (their own
        bodies) in [coord], or None."""
        key = (point, ref, coord)
        if key not in self._positions:
            fixed, fixed_ref = self.index.points.get(point), self.index.points.get(ref)
            if fixed is None or fixed_ref is None or point == ref:
                self._positions[key] = None
            else:
                names: tuple[str, ...] = (point, fixed[0], ref, fixed_ref[0])
                if self.coordinate:
                    names += (coord or "",)
                try:
                    self._positions[key] = self._position(Rel(self._kind("Position"), names))
                except _NoPath:
                    self._positions[key] = None
        return self._positions[key]

    def _position(self, rel: Rel) -> Frag:
        coord = rel.get("coord_frame")

        def edges(node: str) -> Iterator[Edge]:
            for entry in self._incident("point", node):
                stored = self.index.entries[entry]
                a, b = stored.slot("point"), stored.slot("ref_point")
                frag = _load(entry, stored)
                pose = _family(stored.kind) == "Pose"
                if node == a:
                    forward = _op((stored.kind, "position"), frag) if pose else frag
                    moved = self._reexpress(forward, coord)
                    if moved is not None:
                        yield b, moved
                if node == b:
                    if pose:
                        backward = _op(
                            (stored.kind, "position"), _op((stored.kind, "inverse"), frag)
                        )
                    else:
                        backward = _op((stored.kind, "inverse"), frag)
                    moved = self._reexpress(backward, coord)
                    if moved is not None:
                        yield a, moved

        return self._shortest(
            rel.slot("point"),
            rel.slot("ref_point"),
            edges,
        )

    # ----------------------------------------------------------- poses

    def _pose(self, rel: Rel) -> Frag:
        source = _frame_node(rel.slot("point"), rel.slot("orientation_frame"))
        target = _frame_node(rel.slot("ref_point"), rel.slot("ref_orientation_frame"))
        candidates: list[Frag] = []
        index = self.index
        if source in index.poses and target in index.poses:  # else no chain of poses
            if not index.pose_forest:
                with contextlib.suppress(_NoPath):
                    candidates.append(self._shortest(source, target, self._pose_edges))
            elif index.component(source) == index.component(target):  # else no chain
                candidates.append(_chain(index.tree_path(source, target)))
        # From the parts: only cheaper where positions or orientations are stored.
        if self.index.by_kind.get("Position") or self.index.by_kind.get("Orientation"):
            frame, ref_frame = rel.slot("orientation_frame"), rel.slot("ref_orientation_frame")
            position = self._position_of(
                rel.slot("point"), rel.slot("ref_point"), ref_frame if self.coordinate else None
            )
            orientation = self._orientation_of(frame, ref_frame)
            if position is not None and orientation is not None:
                candidates.append(
                    _op((rel.kind, "from_position_orientation"), position, orientation)
                )
            step = f"{rel.kind}.from_position_orientation"
            coord = (ref_frame,) if self.coordinate else ()
            body, ref_body = rel.slot("body"), rel.slot("ref_body")
            if orientation is None:
                names = (frame, body, ref_frame, ref_body, *coord)
                self._needed.append((Rel(self._kind("Orientation"), names), step))
            if position is None:
                names = (rel.slot("point"), body, rel.slot("ref_point"), ref_body, *coord)
                self._needed.append((Rel(self._kind("Position"), names), step))
        if not candidates:
            raise _NoPath()
        return min(candidates, key=lambda f: (f.cost, f.newest))

    def _pose_edges(self, node: str) -> list[Edge]:
        return self.index.poses.get(node, [])

    # ------------------------------------------------- velocities

    def _moved(self, frag: Frag, point: str, coord: str | None) -> Frag | None:
        """A twist (or wrench) moved to ``point`` (the coincidence step) and re-expressed."""
        options: list[Frag] = []
        for first in ("point", "frame"):
            current: Frag | None = frag
            for step in (first, "frame" if first == "point" else "point"):
                if current is None:
                    break
                if step == "frame":
                    current = self._reexpress(current, coord)
                else:
                    current = self._change_point(current, point)
            if current is not None:
                options.append(current)
            if coord is None or frag.rel.get("coord_frame") == coord:
                break
        if not options:
            return None
        return min(options, key=lambda f: (f.cost, f.newest))

    def _change_point(self, frag: Frag, point: str, extra: Frag | None = None) -> Frag | None:
        """``frag.change_point(P[, extra])`` with P = e|X w.r.t. p|X (coincidence steps)."""
        if frag.rel.slot("point") == point:
            return frag
        position = self._lever(frag, point)
        if position is None:
            return None
        args = (frag, position) if extra is None else (frag, position, extra)
        return _op((frag.rel.kind, "change_point"), *args)

    def _lever(self, frag: Frag, point: str) -> Frag | None:
        """The position of ``point`` w.r.t. the point of ``frag``, both read as points of its
        body (coincidence steps); None, with the position recorded as needed, if there is none."""
        rel = frag.rel
        current, body, coord = rel.slot("point"), rel.slot("body"), rel.get("coord_frame")
        position = self._position_of(point, current, coord)
        if position is None:
            fixed = self.index.points.get(point)
            fixed_ref = self.index.points.get(current)
            names: tuple[str, ...] = (
                point,
                fixed[0] if fixed else "?",
                current,
                fixed_ref[0] if fixed_ref else "?",
            )
            needed = Rel(self._kind("Position"), names + ((coord,) if coord else ()))
            self._needed.append((needed, f"{rel.kind}.change_point"))
            return None
        if position.rel.slot("body") != body:
            position = coincide(position, "point", body)
        if position.rel.slot("ref_body") != body:
            position = coincide(position, "ref_point", body)
        return position

    def _body_path(self, rel: Rel, edges: Callable[[str], Iterator[Edge]]) -> Frag:
        return self._shortest(
            rel.slot("body"),
            rel.slot("ref_body"),
            edges,
        )

    def _velocity_edges(
        self, family: str, point: str | None, coord: str | None
    ) -> Callable[[str], Iterator[Edge]]:
        """Edges over bodies for a twist, angular or linear velocity at ``point``."""
        kind = self._kind(family)

        def edges(node: str) -> Iterator[Edge]:
            for entry in self._incident("body", node):
                stored = self.index.entries[entry]
                if stored.kind == RIGID:
                    a, b = stored.names
                else:
                    a, b = stored.slot("body"), stored.slot("ref_body")
                other = b if node == a else a
                if stored.kind == RIGID:
                    names: tuple[str, ...] = (node, other)
                    if point is not None:
                        names = (point, *names)
                    if self.coordinate:
                        names += (coord or "",)
                    yield other, _zero(Rel(kind, names), entry)
                    continue
                frag = self._velocity_edge(family, stored, entry, node == a, point, coord)
                if frag is not None:
                    yield other, frag

        return edges

    def _velocity_edge(
        self,
        family: str,
        stored: Rel,
        entry: int,
        forward: bool,
        point: str | None,
        coord: str | None,
    ) -> Frag | None:
        frag = _load(entry, stored)
        stored_family = _family(stored.kind)
        if family == "AngularVelocity":
            if stored_family == "LinearVelocity":
                return None
            if stored_family == "Twist":
                frag = _op((stored.kind, "angular"), frag)
            if not forward:
                frag = _op((frag.rel.kind, "inverse"), frag)
            return self._reexpress(frag, coord)
        if not forward:
            frag = _op((stored.kind, "inverse"), frag)
        assert point is not None
        rel = frag.rel
        pair: tuple[str, ...] = (rel.slot("body"), rel.slot("ref_body"))
        if self.coordinate:
            pair += (rel.slot("coord_frame"),)
        if family == "Twist":
            if stored_family == "Twist":
                return self._moved(frag, point, coord)
            if stored_family == "AngularVelocity":  # a twist needs a linear velocity too
                needed = Rel(self._kind("LinearVelocity"), (point, *pair))
                self._needed.append((needed, f"{self._kind('Twist')}.from_velocities"))
                return None
            angular_rel = Rel(self._kind("AngularVelocity"), pair)
            try:  # a linear and an angular velocity make a twist
                angular = self._angular_velocity(angular_rel)
            except _NoPath:
                self._needed.append((angular_rel, f"{self._kind('Twist')}.from_velocities"))
                return None
            twist = _op((self._kind("Twist"), "from_velocities"), frag, angular)
            return self._moved(twist, point, coord)
        # a linear velocity
        if stored_family == "AngularVelocity":
            needed = Rel(self._kind("LinearVelocity"), (point, *pair))
            self._needed.append((needed, f"{self._kind('LinearVelocity')}.compose"))
            return None
        if stored_family == "Twist":
            moved = self._moved(frag, point, coord)
            return None if moved is None else _op((moved.rel.kind, "linear"), moved)
        if frag.rel.slot("point") == point:
            return self._reexpress(frag, coord)
        angular_rel = Rel(self._kind("AngularVelocity"), pair)
        try:
            angular = self._angular_velocity(angular_rel)
        except _NoPath:
            self._needed.append((angular_rel, f"{rel.kind}.change_point"))
            return None
        moved = self._change_point(frag, point, angular)
        return None if moved is None else self._reexpress(moved, coord)

    def _twist(self, rel: Rel) -> Frag:
        edges = self._velocity_edges("Twist", rel.slot("point"), rel.get("coord_frame"))
        return self._body_path(rel, edges)

    def _angular_velocity(self, rel: Rel) -> Frag:
        edges = self._velocity_edges("AngularVelocity", None, rel.get("coord_frame"))
        return self._body_path(rel, edges)

    def _linear_velocity(self, rel: Rel) -> Frag:
        edges = self._velocity_edges("LinearVelocity", rel.slot("point"), rel.get("coord_frame"))
        candidates = []
        with contextlib.suppress(_NoPath):
            candidates.append(self._body_path(rel, edges))
        if self.index.by_kind.get("Twist"):
            twist_rel = Rel(self._kind("Twist"), rel.names)
            try:
                twist = self._twist(twist_rel)
                candidates.append(_op((twist.rel.kind, "linear"), twist))
            except _NoPath:
                pass
        if not candidates:
            raise _NoPath()
        return min(candidates, key=lambda f: (f.cost, f.newest))

    # ------------------------------------------------- accelerations

    def _angular_acceleration(self, rel: Rel) -> Frag:
        from geotypes.graph._accelerations import derive

        return derive(self, "AngularAcceleration", rel)

    def _linear_acceleration(self, rel: Rel) -> Frag:
        from geotypes.graph._accelerations import derive

        return derive(self, "LinearAcceleration", rel)

    def _spatial_acceleration(self, rel: Rel) -> Frag:
        from geotypes.graph._accelerations import derive

        return derive(self, "SpatialAcceleration", rel)

    # ---------------------------------------------- forces, torques, wrenches

    def _pair(self, rel: Rel, families: tuple[str, ...]) -> Iterator[Frag]:
        """Stored relations on C by D (loaded) or on D by C (inverted), in order."""
        body, ref_body = rel.slot("body"), rel.slot("ref_body")
        for entry in self._incident("contact", body):
            stored = self.index.entries[entry]
            if _family(stored.kind) not in families:
                continue
            pair = (stored.slot("body"), stored.slot("ref_body"))
            if pair == (body, ref_body):
                yield _load(entry, stored)
            elif pair == (ref_body, body):
                yield _op((stored.kind, "inverse"), _load(entry, stored))

    def _best(self, candidates: Iterable[Frag | None]) -> Frag:
        found = [c for c in candidates if c is not None]
        if not found:
            raise _NoPath()
        return min(found, key=lambda f: (f.cost, f.newest))

    def _force(self, rel: Rel) -> Frag:
        coord = rel.get("coord_frame")
        candidates: list[Frag | None] = []
        for frag in self._pair(rel, ("Force", "Wrench")):
            if _family(frag.rel.kind) == "Wrench":
                frag = _op((frag.rel.kind, "force"), frag)
            candidates.append(self._reexpress(frag, coord))
        return self._best(candidates)

    def _wrench(self, rel: Rel) -> Frag:
        point, coord = rel.slot("point"), rel.get("coord_frame")
        return self._best(self._moved(frag, point, coord) for frag in self._pair(rel, ("Wrench",)))

    def _torque(self, rel: Rel) -> Frag:
        point, coord = rel.slot("point"), rel.get("coord_frame")
        candidates: list[Frag | None] = []
        for frag in self._pair(rel, ("Wrench", "Torque")):
            if _family(frag.rel.kind) == "Wrench":
                moved = self._moved(frag, point, coord)
                candidates.append(None if moved is None else _op((moved.rel.kind, "torque"), moved))
                continue
            if frag.rel.slot("point") == point:
                candidates.append(self._reexpress(frag, coord))
                continue
            names: tuple[str, ...] = (frag.rel.slot("body"), frag.rel.slot("ref_body"))
            if self.coordinate:
                names += (frag.rel.slot("coord_frame"),)
            force_rel = Rel(self._kind("Force"), names)
            try:
                force = self._force(force_rel)
            except _NoPath:
                self._needed.append((force_rel, f"{frag.rel.kind}.change_point"))
                continue
            moved = self._change_point(frag, point, force)
            candidates.append(None if moved is None else self._reexpress(moved, coord))
        return self._best(candidates)


def show(rel: Rel) -> str:
    """A relation as code: ``PoseCoord("e", "a", ...)`` (``rigid("C", "D")``)."""
    if rel.kind == RIGID:
        return f"rigid({', '.join(rules.quote(n) for n in rel.names)})"
    return f"{rel.kind}({', '.join(rules.quote(n) for n in rel.names)})"


def _frame_node(point: str, frame: str) -> str:
    """The node of frame (point, orientation frame): the point's length first, so that
    no two frames share a node whatever their names hold (NUL included)."""
    return f"{len(point)}:{point}\0{frame}"


def _plural(namespace: str) -> str:
    return {"point": "points", "orientation frame": "orientation frames", "body": "bodies"}[
        namespace
    ]


def _is_self(rel: Rel) -> bool:
    """A relation of a primitive w.r.t. itself (positions: the same point, ...)."""
    kind, names = rel
    sides = _SELF.get(kind)
    if sides is None:
        sides = _SELF[kind] = _self_sides(kind)
    if not sides:  # gravity: of one body
        return False
    one, other = sides
    return bool(one(names) == other(names))


def _self_sides(kind: str) -> tuple[Callable[[tuple[str, ...]], Any], ...]:
    """The getters of the two sides ``_is_self`` compares, for a kind; () if it has one
    side (gravity): a position's points, an orientation's frames, a pose's points and
    frames, a rigid declaration's names, else the bodies."""
    family = _family(kind)
    if kind == RIGID:
        return operator.itemgetter(0), operator.itemgetter(1)
    index = _SLOT_INDEX[kind]
    pairs = {
        "Position": (("point",), ("ref_point",)),
        "Orientation": (("orientation_frame",), ("ref_orientation_frame",)),
        "Pose": (("point", "orientation_frame"), ("ref_point", "ref_orientation_frame")),
    }.get(family, (("body",), ("ref_body",)))
    if any(slot not in index for side in pairs for slot in side):
        return ()
    return tuple(operator.itemgetter(*(index[slot] for slot in side)) for side in pairs)


_SELF: dict[str, tuple[Callable[[tuple[str, ...]], Any], ...]] = {}


is_self = _is_self


def _sides(kind: str, rel: Rel) -> tuple[str, str]:
    domain = _DOMAIN[kind]
    if domain == "point":
        return rel.slot("point"), rel.slot("ref_point")
    if domain == "orientation frame":
        return rel.slot("orientation_frame"), rel.slot("ref_orientation_frame")
    return rel.slot("body"), rel.slot("ref_body")


#: The primitives a query's path runs over (for "what each side reaches").
_DOMAIN: Mapping[str, str] = {
    "position": "point",
    "pose": "point",
    "orientation": "orientation frame",
    "linear_velocity": "body",
    "angular_velocity": "body",
    "twist": "body",
    "force": "contact",
    "torque": "contact",
    "wrench": "contact",
    "angular_acceleration": "acceleration",
    "linear_acceleration": "acceleration",
    "spatial_acceleration": "acceleration",
}

#: Which stored families connect which slots, per domain.
_DOMAIN_EDGES: Mapping[str, tuple[tuple[str, ...], tuple[str, str]]] = {
    "point": (("Position", "Pose"), ("point", "ref_point")),
    "orientation frame": (("Orientation", "Pose"), ("orientation_frame", "ref_orientation_frame")),
    "body": (("Twist", "AngularVelocity", "LinearVelocity", RIGID), ("body", "ref_body")),
    "contact": (("Force", "Torque", "Wrench"), ("body", "ref_body")),
    "acceleration": (
        ("AngularAcceleration", "LinearAcceleration", "SpatialAcceleration"),
        ("body", "ref_body"),
    ),
}
