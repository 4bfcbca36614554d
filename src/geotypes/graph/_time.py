"""``TemporalRelationGraph``: relations stamped in integer nanoseconds, derived at any time.

The structure (which relations, attachments, rigid bodies) is a ``RelationGraph``'s, so
its semantics, plans and refusals are the same; each stored relation is either static
(valid at all times) or a series (``_series``). A query at N stamps interpolates each
series of its plan at the N stamps (one numpy pass per series, by the series' declared
law), then runs the plan once on those batches: N relations in one evaluation.

Writers (``add``, ``add_series``, ``append``, ``remove``, ...) hold one lock; a query holds
it only to read the plan and the series' published states, then computes without it, so
queries from several threads never see a half-written sample nor block each other long.

Contract: ``shared/design/time.md`` (``docs/time.md``), on ``graph.md``.
"""

from __future__ import annotations

import contextlib
import threading
import warnings
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from geotypes import rules
from geotypes._relation import CoordRelation, Relation, _new, _set_names, _set_numbers
from geotypes._relation import _accel as _accel_module
from geotypes.graph import _plan
from geotypes.graph._errors import (
    GraphDisconnectedError,
    GraphError,
    GraphKindError,
    GraphMissingError,
    GraphShapeError,
    GraphUnknownError,
)
from geotypes.graph._plan import Plan, Rel, describe
from geotypes.graph._series import Problem, Series, State, at_one, interpolate, locate, log_se3
from geotypes.graph._series import valid as _valid
from geotypes.graph._stamped import Difference, Readiness, Stamped
from geotypes.graph._store import (
    _CLASSES,
    RelationGraph,
    _check_name,
    _compile,
    _inverse,
    _semantic,
    _show,
)
from geotypes.graph._time_errors import (
    TimeDuplicateError,
    TimeEmptyError,
    TimeError,
    TimeEstimateError,
    TimeExtrapolationError,
    TimeFixedBodyError,
    TimeGapError,
    TimeInterpolationError,
    TimeMovingFrameError,
    TimeOrderError,
    TimeStampError,
    TimeStaticError,
    TimeWindowError,
)

__all__ = ["Difference", "Readiness", "Stamped", "TemporalRelationGraph"]

Stamps = NDArray[np.int64]

#: The velocity queries an estimate can answer (differences of poses).
_VELOCITIES = ("linear_velocity", "angular_velocity", "twist")

#: The acceleration queries an estimate can answer (differences of velocities).
_ACCELERATIONS = ("angular_acceleration", "linear_acceleration", "spatial_acceleration")

#: Every query an ``estimate=Difference(...)`` can answer.
_ESTIMATED = _VELOCITIES + _ACCELERATIONS

#: The queries that can travel in time (tf2's lookupTransform with a fixed frame).
_TRAVEL = ("pose",)


def _family(kind: str) -> str:
    return kind.removesuffix("Coord")


def _stamp_error(operation: str, what: str, value: object) -> TimeStampError:
    shown = f"{value!r} ({type(value).__name__})"
    return TimeStampError(
        rules.format_time("geo-time-stamp", operation=operation, what=what, value=shown),
        operation=operation,
        value=value,
    )


def _one_stamp(operation: str, what: str, value: object) -> int:
    """An integer-nanosecond stamp (int or numpy integer), else geo-time-stamp."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise _stamp_error(operation, what, value)
    number = int(value)
    if not -(2**63) <= number < 2**63:
        raise _stamp_error(operation, what, value)
    return number


def _stamps(operation: str, what: str, value: object) -> tuple[Any, bool]:
    """(stamps, scalar): an int, or a 1-D int64 array (from any integer array)."""
    if isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_)):
        return _one_stamp(operation, what, value), True
    if isinstance(value, np.ndarray):
        array = value
    elif isinstance(value, (list, tuple)):
        if not all(isinstance(v, (int, np.integer)) and not isinstance(v, bool) for v in value):
            bad = next(
                (v for v in value if isinstance(v, bool) or not isinstance(v, (int, np.integer))),
                value,
            )
            raise _stamp_error(operation, what, bad)
        try:
            array = np.asarray(value, dtype=np.int64)
        except OverflowError:
            raise _stamp_error(operation, what, value) from None
    else:
        raise _stamp_error(operation, what, value)
    if array.dtype.kind not in "iu" or array.ndim != 1:
        raise _stamp_error(operation, what, value)
    if array.dtype.kind == "u" and array.size and int(array.max()) >= 2**63:
        raise _stamp_error(operation, what, value)
    return array.astype(np.int64, copy=False), False


def _relation_of(kind: str, names: tuple[str, ...], numbers: Any) -> Any:
    """A relation from numbers the graph computed (already valid: no re-validation)."""
    result = _new(_CLASSES[kind])
    _set_names(result, names)
    _set_numbers(result, numbers)
    return result


@dataclass
class _Static:
    """A relation valid at all times."""

    relation: Relation
    source: str | None


_Item = Series | _Static


class _Run:
    """A compiled plan and the stored items it loads: ``items`` (entry number, series or
    None, static relation or None) for the single-stamp path, valid until the graph's
    structure changes (which drops every run)."""

    __slots__ = ("entries", "items", "plan", "run")

    def __init__(
        self, plan: Plan, run: Callable[[dict[int, Any]], Any], items: Mapping[int, _Item]
    ) -> None:
        self.plan = plan
        self.run = run
        self.entries = plan.entries
        self.items: tuple[tuple[int, Series | None, Any, type | None], ...] = tuple(
            (number, item, None, _CLASSES[item.kind])
            if isinstance(item, Series)
            else (number, None, item.relation, None)
            for number in plan.entries
            if (item := items.get(number)) is not None
        )


#: The compiled single-stamp kernel (``_accel.series_at``), or None: pure Python
#: (``_series.at_one``, the same formulas from the precomputed rows).
_series_at: Callable[..., Any] | None = getattr(_accel_module, "series_at", None)


class TemporalRelationGraph:
    """Relations between rigid bodies at integer-nanosecond stamps, derived at any time.

    ``add(relation, static=True)`` stores a relation valid at all times; ``add_series``
    a batch at strictly increasing stamps with its declared interpolation law; ``append``
    streams samples in. Every query of ``RelationGraph`` takes ``at=`` (an int, or an
    int array of N stamps: a batch of N in one pass) and returns ``Stamped``. Nothing is
    extrapolated, except a declared ``"hold"`` up to ``max_gap_ns``; velocities come from
    stored twists, or from a declared ``estimate=Difference(interval_ns)``.
    """

    def __init__(self, window_ns: int | None = None) -> None:
        operation = "TemporalRelationGraph"
        if window_ns is not None:
            window_ns = _one_stamp(operation, "window_ns", window_ns)
            if window_ns <= 0:
                raise _stamp_error(operation, "window_ns (positive)", window_ns)
        self.window_ns = window_ns
        self._lock = threading.RLock()
        self._graph = RelationGraph()
        self._items: dict[int, _Item] = {}
        self._runs: dict[tuple[str, tuple[str, ...]], _Run] = {}

    # ------------------------------------------------------------ structure

    def _changed(self) -> None:
        self._runs = {}

    def _number(self, rel: Rel) -> int | None:
        return self._graph._keys.get(_semantic(rel))

    def attach(
        self,
        body: str,
        *,
        points: Iterable[str] = (),
        orientation_frames: Iterable[str] = (),
    ) -> None:
        """Declare points and orientation frames fixed to ``body`` (as ``RelationGraph``)."""
        with self._lock:
            self._graph.attach(body, points=points, orientation_frames=orientation_frames)
            self._changed()

    def rigid(self, body: str, ref_body: str) -> None:
        """Declare ``body`` fixed to ``ref_body`` at all times (a zero twist)."""
        with self._lock:
            self._graph.rigid(body, ref_body)
            self._changed()

    def _coordinate(self, operation: str, relation: object) -> CoordRelation:
        if not isinstance(relation, CoordRelation) or type(relation).__name__ not in _CLASSES:
            given = type(relation).__name__
            raise GraphKindError(
                rules.format_graph(
                    "geo-graph-kind",
                    operation=operation,
                    why=f"a temporal graph holds coordinate relations (numbers), given {given}",
                ),
                operation=operation,
            )
        return relation

    def _static_error(self, operation: str, rel: Rel, why: str) -> TimeStaticError:
        shown = describe(rel)
        return TimeStaticError(
            rules.format_time("geo-time-static", operation=operation, why=why.format(shown)),
            operation=operation,
            relation=shown,
        )

    def _stored_as(self, rel: Rel) -> _Item | None:
        """The stored item with the semantics of ``rel`` or of its inverse."""
        semantic = _semantic(rel)
        for key in (semantic, _inverse(semantic)):
            if key is None:  # no inverse (gravity)
                continue
            number = self._graph._keys.get(key)
            if number is not None:
                return self._items.get(number)
        return None

    def add(self, relation: Relation, static: bool = True, source: str | None = None) -> None:
        """Store ``relation`` as valid at all times (its results carry ``stamp=None``)."""
        operation = "TemporalRelationGraph.add"
        coord = self._coordinate(operation, relation)
        rel = Rel(type(coord).__name__, coord.names)
        if not static:
            raise self._static_error(
                operation,
                rel,
                "a relation without stamps is static: the {} needs static=True, or "
                "add_series / append with stamps",
            )
        with self._lock:
            if isinstance(self._stored_as(rel), Series):
                raise self._static_error(
                    operation, rel, "the {} is already a series: it cannot also be static"
                )
            with _relabelled(operation):
                self._graph.add(coord, static=True, source=source)
            number = self._number(rel)
            assert number is not None
            self._items[number] = _Static(coord, source)
            self._changed()

    def add_series(
        self,
        batch: Relation,
        stamps: object,
        interpolation: str | None = None,
        max_gap_ns: int | None = None,
        source: str | None = None,
    ) -> None:
        """Store a batch of one relation at strictly increasing integer-nanosecond stamps,
        interpolated by ``interpolation`` (the kind's default when ``None``)."""
        operation = "TemporalRelationGraph.add_series"
        coord = self._coordinate(operation, batch)
        rel = Rel(type(coord).__name__, coord.names)
        shown = describe(rel)
        times, scalar = _stamps(operation, "the stamps", stamps)
        numbers = np.asarray(coord)
        shape = coord.batch_shape
        if scalar:
            times = np.asarray([times], dtype=np.int64)
        if shape == ():
            numbers = numbers[None]
        count = len(numbers) if len(shape) <= 1 else -1
        if count != len(times):
            raise TimeOrderError(
                rules.format_time(
                    "geo-time-order",
                    operation=operation,
                    relation=shown,
                    why=f"are {len(times)} for a batch of shape {shape}",
                    index=str(min(len(times), max(count, 0))),
                ),
                operation=operation,
                relation=shown,
                index=min(len(times), max(count, 0)),
            )
        order = np.flatnonzero(np.diff(times) <= 0)
        if len(order):
            index = int(order[0]) + 1
            raise TimeOrderError(
                rules.format_time(
                    "geo-time-order",
                    operation=operation,
                    relation=shown,
                    why=f"are not strictly increasing ({int(times[index - 1])} then "
                    f"{int(times[index])})",
                    index=str(index),
                ),
                operation=operation,
                relation=shown,
                index=index,
            )
        family = _family(rel.kind)
        law = self._law(operation, rel, interpolation)
        gap = None
        if max_gap_ns is not None:
            gap = _one_stamp(operation, "max_gap_ns", max_gap_ns)
            if gap < 0:
                raise _stamp_error(operation, "max_gap_ns (not negative)", max_gap_ns)
        if source is not None and not isinstance(source, str):
            raise TypeError(f"{operation}: source must be a str or None, given {source!r}")
        series = Series(rel.kind, rel.names, family, law, gap, source, times, numbers)
        with self._lock:
            self._add_series(operation, rel, coord, series)

    def _add_series(self, operation: str, rel: Rel, coord: CoordRelation, series: Series) -> None:
        if isinstance(self._stored_as(rel), _Static):
            raise self._static_error(
                operation, rel, "the {} is already static: it cannot also be a series"
            )
        representative = coord if coord.batch_shape == () else coord[-1] if len(coord) else coord
        with _relabelled(operation):
            self._graph.add(representative, static=False, source=series.source)
        number = self._number(rel)
        assert number is not None
        if self.window_ns is not None and len(series):
            series.trim(int(series.state.stamps[-1]) - self.window_ns)
        self._items[number] = series
        self._changed()

    def _law(self, operation: str, rel: Rel, interpolation: object) -> str:
        family = _family(rel.kind)
        allowed = rules.time_laws(family)
        if interpolation is None:
            return allowed[0]
        if interpolation not in allowed:
            shown = describe(rel)
            raise TimeInterpolationError(
                rules.format_time(
                    "geo-time-interpolation",
                    operation=operation,
                    law=repr(interpolation),
                    relation=shown,
                    family=family,
                    allowed=", ".join(repr(a) for a in allowed),
                ),
                operation=operation,
                relation=shown,
                law=str(interpolation),
                allowed=allowed,
            )
        return str(interpolation)

    def append(self, relation: Relation, stamp: object, replace: bool = False) -> None:
        """Add one sample to the series of ``relation``'s semantics (streaming; a new series
        with the default law if there is none yet). An exact duplicate is a no-op."""
        operation = "TemporalRelationGraph.append"
        coord = self._coordinate(operation, relation)
        rel = Rel(type(coord).__name__, coord.names)
        shown = describe(rel)
        t = _one_stamp(operation, "the stamp", stamp)
        if coord.batch_shape != ():
            raise TimeOrderError(
                rules.format_time(
                    "geo-time-order",
                    operation=operation,
                    relation=shown,
                    why=f"are 1 for a batch of shape {coord.batch_shape} (append one sample)",
                    index="0",
                ),
                operation=operation,
                relation=shown,
                index=0,
            )
        numbers = np.asarray(coord)
        with self._lock:
            item = self._stored_as(rel)
            if isinstance(item, _Static):
                raise self._static_error(
                    operation, rel, "the {} is static: it takes no stamped sample"
                )
            if item is None:
                law = rules.time_laws(_family(rel.kind))[0]
                series = Series(
                    rel.kind,
                    rel.names,
                    _family(rel.kind),
                    law,
                    None,
                    None,
                    np.asarray([t], dtype=np.int64),
                    numbers[None],
                )
                self._add_series(operation, rel, coord, series)
                return
            if (item.kind, item.names) != (rel.kind, rel.names):
                stored = describe(Rel(item.kind, item.names))
                raise self._static_error(
                    operation,
                    rel,
                    "the {} differs from the stored series of the " + stored + " (a series "
                    "has one set of names: remove it and add the new one)",
                )
            self._append(operation, item, shown, t, numbers, replace)

    def _append(
        self, operation: str, series: Series, shown: str, t: int, numbers: Any, replace: bool
    ) -> None:
        stamps = series.state.stamps
        n = len(stamps)
        if n and t > int(stamps[-1]):
            series.push(t, numbers)
            if self.window_ns is not None:
                series.trim(t - self.window_ns)
            return
        if n and self.window_ns is not None:
            oldest_kept = int(stamps[-1]) - self.window_ns
            if t < oldest_kept:
                raise TimeWindowError(
                    rules.format_time(
                        "geo-time-window",
                        operation=operation,
                        stamp=str(t),
                        relation=shown,
                        oldest_kept=str(oldest_kept),
                        window_ns=str(self.window_ns),
                    ),
                    operation=operation,
                    relation=shown,
                    stamp=t,
                    oldest_kept=oldest_kept,
                )
        index = int(np.searchsorted(stamps, t, side="left"))
        if index < n and int(stamps[index]) == t:
            if np.array_equal(series.state.numbers[index], numbers):
                return
            if not replace:
                raise TimeDuplicateError(
                    rules.format_time(
                        "geo-time-duplicate", operation=operation, relation=shown, stamp=str(t)
                    ),
                    operation=operation,
                    relation=shown,
                    stamp=t,
                )
            series.insert(index, t, numbers, replace=True)
            return
        series.insert(index, t, numbers, replace=False)

    def remove(self, relation: Relation) -> None:
        """Remove the stored static relation or series with the semantics of ``relation``."""
        with self._lock:
            rel = Rel(type(relation).__name__, getattr(relation, "names", ()))
            number = self._number(rel) if rel.kind in rules.RELATIONS else None
            with _relabelled("TemporalRelationGraph.remove"):
                self._graph.remove(relation)
            if number is not None:
                self._items.pop(number, None)
            self._changed()

    # ------------------------------------------------------------ plans

    def _run_of(self, kind: str, names: tuple[str, ...]) -> _Run:
        """The compiled plan of a query (held lock)."""
        key = (kind, names)
        found = self._runs.get(key)
        if found is not None:
            return found
        operation = f"TemporalRelationGraph.{kind}"
        graph = self._graph
        relation = _plan.query_kind(kind, True)
        slots = rules.RELATIONS[relation].slots
        if len(names) != len(slots):
            pin = rules.RELATIONS[relation].pinned
            asked = [s for s in slots if pin is None or s != pin[0]]
            raise TypeError(
                f"{operation}: {len(asked)} names expected ({', '.join(asked)}), given {len(names)}"
            )
        for slot, name in zip(slots, names, strict=True):
            _check_name(operation, slot, name)
        plan = graph._plans().plan(kind, names, operation)
        found = _Run(plan, _compile(plan), self._items)
        self._runs[key] = found
        return found

    def _prepare(
        self, kind: str, names: tuple[str, ...]
    ) -> tuple[_Run, dict[int, tuple[Series, State] | Relation]]:
        """The plan and, for each item it loads, its relation or its series' state."""
        with self._lock:
            run = self._run_of(kind, names)
            loads: dict[int, tuple[Series, State] | Relation] = {}
            for number in run.entries:
                item = self._items.get(number)
                if isinstance(item, Series):
                    loads[number] = (item, item.state)
                elif isinstance(item, _Static):
                    loads[number] = item.relation
            return run, loads

    def _problem(self, operation: str, series: Series, state: State, problem: Problem) -> TimeError:
        shown = describe(Rel(series.kind, series.names))
        if problem.code == "geo-time-empty":
            return TimeEmptyError(
                rules.format_time("geo-time-empty", operation=operation, relation=shown),
                operation=operation,
                relation=shown,
            )
        oldest, newest = int(state.stamps[0]), int(state.stamps[-1])
        if problem.code == "geo-time-gap":
            allowed = (
                "it is read only at its own stamps (interpolation 'none')"
                if series.law == "none"
                else f"max_gap_ns={series.max_gap}"
            )
            return TimeGapError(
                rules.format_time(
                    "geo-time-gap",
                    operation=operation,
                    relation=shown,
                    requested=str(problem.requested),
                    before=str(problem.before),
                    after=str(problem.after),
                    allowed=allowed,
                ),
                operation=operation,
                relation=shown,
                requested=problem.requested,
                before=problem.before,
                after=problem.after,
            )
        hint = ""
        if problem.direction == "future" and series.law == "hold" and series.max_gap is not None:
            hint = f" (its hold reaches {newest + series.max_gap})"
        return TimeExtrapolationError(
            rules.format_time(
                "geo-time-extrapolation",
                operation=operation,
                requested=str(problem.requested),
                direction=str(problem.direction),
                relation=shown,
                oldest=str(oldest),
                newest=str(newest),
                hint=hint,
            ),
            operation=operation,
            relation=shown,
            requested=problem.requested,
            oldest=oldest,
            newest=newest,
            direction=problem.direction,
        )

    def _evaluate(
        self, operation: str, kind: str, names: tuple[str, ...], t: Any, scalar: bool
    ) -> tuple[Any, bool]:
        """The query's relation at ``t`` and whether any series was read."""
        run, loads = self._prepare(kind, names)
        objects: dict[int, Any] = {}
        timed = False
        for number, load in loads.items():
            if isinstance(load, tuple):
                series, state = load
                where = locate(state.stamps, t, series.law, series.max_gap, scalar)
                if isinstance(where, Problem):
                    raise self._problem(operation, series, state, where)
                numbers = interpolate(state, series.family, series.law, where, scalar)
                objects[number] = _relation_of(series.kind, series.names, numbers)
                timed = True
            else:
                objects[number] = load
        try:
            return run.run(objects), timed
        except ValueError as error:
            query = describe(run.plan.query)
            raise GraphShapeError(
                rules.format_graph(
                    "geo-graph-shape", operation=operation, query=query, shapes=str(error)
                ),
                operation=operation,
                query=(run.plan.query.kind, *run.plan.query.names),
            ) from error

    def _query(
        self,
        kind: str,
        names: tuple[str, ...],
        at: object,
        source_at: object = None,
        fixed_body: str | None = None,
        estimate: Difference | None = None,
    ) -> Stamped[Any]:
        if (
            type(at) is int
            and -(2**63) <= at < 2**63
            and source_at is None
            and fixed_body is None
            and estimate is None
            and (run := self._runs.get((kind, names))) is not None  # read without the lock
        ):
            found = _single(run, at)
            if found is not None:
                return found
        operation = f"TemporalRelationGraph.{kind}"
        t, scalar = _stamps(operation, "at", at)
        if source_at is not None or fixed_body is not None:
            return self._travel(operation, names, t, scalar, source_at, fixed_body)
        if estimate is not None and not isinstance(estimate, Difference):
            raise TypeError(f"{operation}: estimate must be a Difference, given {estimate!r}")
        try:
            relation, timed = self._evaluate(operation, kind, names, t, scalar)
        except (GraphMissingError, GraphDisconnectedError) as error:
            if kind not in _ESTIMATED:
                raise
            if estimate is None:
                raise self._needs_estimate(operation, kind, names, error) from None
            return self._estimate(operation, kind, names, t, scalar, estimate)
        return Stamped(relation, t if timed else None)

    # ------------------------------------------------------------ estimates

    def _needs_estimate(
        self, operation: str, kind: str, names: tuple[str, ...], error: Exception
    ) -> TimeEstimateError:
        needed = describe(Rel(_plan.query_kind(kind, True), names))
        case = "acceleration-needed" if kind in _ACCELERATIONS else "velocity-needed"
        why = rules.format_estimate_why(case, needed=needed, error=str(error))
        return TimeEstimateError(
            rules.format_time("geo-time-estimate", operation=operation, why=why),
            operation=operation,
            needed=needed,
        )

    def _body_of(self, what: str, name: str) -> str | None:
        table = self._graph._index.points if what == "point" else self._graph._index.frames
        fixed = table.get(name)
        return None if fixed is None else fixed[0]

    def _some(self, what: str, body: str) -> str | None:
        """A point (or orientation frame) fixed to ``body``, the first the graph knows."""
        table = self._graph._index.points if what == "point" else self._graph._index.frames
        return next((name for name, (b, _) in table.items() if b == body), None)

    def _estimate_plan(
        self, operation: str, kind: str, names: tuple[str, ...]
    ) -> tuple[str, str, tuple[str, ...]]:
        """(form, query kind, names) of the pose or orientation (position) to difference,
        or of the velocity (twist) for an acceleration."""
        if kind in _ACCELERATIONS:
            return self._acceleration_plan(operation, kind, names)
        needed = describe(Rel(_plan.query_kind(kind, True), names))
        with self._lock:
            if kind == "angular_velocity":
                body, ref_body, coord = names
                point = None
            else:
                point, body, ref_body, coord = names
            coord_body = self._body_of("frame", coord)
            point_body = None if point is None else self._body_of("point", point)
            frame_a = coord if coord_body == body else self._some("frame", body)
            frame_b = coord if coord_body == ref_body else self._some("frame", ref_body)
            point_e = point if point_body == body else self._some("point", body)
            point_f = point if point_body == ref_body else self._some("point", ref_body)

        def refuse(why: str) -> TimeEstimateError:
            return TimeEstimateError(
                rules.format_time("geo-time-estimate", operation=operation, why=why),
                operation=operation,
                needed=needed,
            )

        if kind == "linear_velocity":
            if coord_body != ref_body:
                relation = f"position of {point}|{body} w.r.t. {ref_body}"
                raise _moving_frame(operation, "position", relation, coord, coord_body, names)
            if point_body != body or point_f is None:
                raise refuse(
                    f"the {needed}: the point {rules.quote(str(point))} must be fixed to "
                    f"{rules.quote(body)} and {rules.quote(ref_body)} must have a point"
                )
            assert point is not None
            return "linear", "position", (point, body, point_f, ref_body, coord)
        if frame_a is None or frame_b is None:
            raise refuse(f"the {needed}: no orientation frame of each body to difference")
        if kind == "angular_velocity":
            if coord_body == body:
                return "body", "orientation", (coord, body, frame_b, ref_body)
            if coord_body == ref_body:
                return "mixed", "orientation", (frame_a, body, coord, ref_body)
            raise refuse(
                f"the {needed}: the coordinate frame {rules.quote(coord)} is fixed to "
                f"neither {rules.quote(body)} nor {rules.quote(ref_body)}; ask it in a frame "
                "of one of them and change the coordinate frame"
            )
        assert point is not None
        if point_body == body and coord_body == body and point_f is not None:
            return "body", "pose", (point, coord, body, point_f, frame_b, ref_body)
        if point_body == body and coord_body == ref_body and point_f is not None:
            return "mixed", "pose", (point, frame_a, body, point_f, coord, ref_body)
        if point_body == ref_body and coord_body == ref_body and point_e is not None:
            return "spatial", "pose", (point_e, frame_a, body, point, coord, ref_body)
        raise refuse(
            f"the {needed} matches no form of integrate: a body twist (point and coordinate "
            f"frame fixed to {rules.quote(body)}), a mixed twist (point fixed to "
            f"{rules.quote(body)}, coordinate frame to {rules.quote(ref_body)}) or a spatial "
            f"twist (point and coordinate frame fixed to {rules.quote(ref_body)})"
        )

    def _acceleration_plan(
        self, operation: str, kind: str, names: tuple[str, ...]
    ) -> tuple[str, str, tuple[str, ...]]:
        """(form, velocity query kind, names) whose difference is the acceleration
        (dynamics.md, "Where accelerations come from"): the angular velocity in a frame of
        either body (its derivative is the angular acceleration in that frame: R^T alpha,
        as [w] w = 0); the velocity of a material point of the body in a frame of the
        reference (the classical acceleration); a body or a spatial twist (its derivative
        is the spatial acceleration at its point, in its frame)."""
        needed = describe(Rel(_plan.query_kind(kind, True), names))
        with self._lock:
            if kind == "angular_acceleration":
                point, (body, ref_body, coord) = None, names
            else:
                point, body, ref_body, coord = names
            coord_body = self._body_of("frame", coord)
            point_body = None if point is None else self._body_of("point", point)
        quoted = {
            "needed": needed,
            "body": rules.quote(body),
            "ref_body": rules.quote(ref_body),
            "coord_frame": rules.quote(coord),
            "point": rules.quote(str(point)),
        }

        def refuse(case: str) -> TimeEstimateError:
            return TimeEstimateError(
                rules.format_time(
                    "geo-time-estimate",
                    operation=operation,
                    why=rules.format_estimate_why(case, **quoted),
                ),
                operation=operation,
                needed=needed,
            )

        if coord_body is None:
            raise refuse("frame-unknown")
        if kind == "angular_acceleration":
            what, relation = "angular velocity", f"angular velocity of {body} w.r.t. {ref_body}"
            fixed: tuple[str, ...] = (body, ref_body)
        elif kind == "linear_acceleration":
            what = "linear velocity"
            relation = f"linear velocity of {point}|{body} w.r.t. {ref_body}"
            fixed = (ref_body,)
        else:
            what, relation = "twist", f"twist of {point}|{body} w.r.t. {ref_body}"
            fixed = (body, ref_body)
        if coord_body not in fixed:
            raise _moving_frame(operation, what, relation, coord, coord_body, names)
        if kind == "angular_acceleration":
            form = "body" if coord_body == body else "mixed"
            return form, "angular_velocity", names
        if kind == "linear_acceleration":
            if point_body != body:
                raise refuse("classical-point")
            return "mixed", "linear_velocity", names
        if point_body == body and coord_body == body:
            return "body", "twist", names
        if point_body == ref_body and coord_body == ref_body:
            return "spatial", "twist", names
        if point_body == body:
            raise refuse("spatial-mixed")
        raise refuse("spatial-form")

    def _estimate(
        self,
        operation: str,
        kind: str,
        names: tuple[str, ...],
        t: Any,
        scalar: bool,
        estimate: Difference,
    ) -> Stamped[Any]:
        form, base, base_names = self._estimate_plan(operation, kind, names)
        base_names = _pinned(base, base_names)
        interval = estimate.interval_ns
        t1 = t - interval // 2
        t2 = t1 + interval
        both = np.asarray([t1, t2], dtype=np.int64) if scalar else np.concatenate((t1, t2))
        try:
            values, _ = self._evaluate(operation, base, base_names, both, False)
        except (TimeExtrapolationError, TimeGapError, TimeEmptyError) as error:
            needed_shown = f"[{int(np.min(t1))}, {int(np.max(t2))}]"
            window = None
            if error.oldest is not None and error.newest is not None:
                window = (error.oldest, error.newest)
            why = (
                f"the interval {needed_shown} ns of the estimate leaves the data of the "
                f"series {error.relation} ({error})"
            )
            raise TimeEstimateError(
                rules.format_time("geo-time-estimate", operation=operation, why=why),
                operation=operation,
                needed=needed_shown,
                window=window,
            ) from None
        x = np.asarray(values)
        n = 1 if scalar else len(t1)
        a, b = x[:n], x[n:]
        dt = interval * 1e-9
        if kind in _ACCELERATIONS:
            out = (b - a) / dt  # the exact inverse of a constant acceleration's integral
        elif base == "position":
            out = (b - a) / dt
        elif base == "orientation":
            if form == "body":
                out = log_se3_rot(np.swapaxes(a, -1, -2) @ b) / dt
            else:
                out = log_se3_rot(b @ np.swapaxes(a, -1, -2)) / dt
        elif form == "body":
            out = log_se3(_pose_inv(a) @ b) / dt
        elif form == "spatial":
            out = log_se3(b @ _pose_inv(a)) / dt
        else:
            out = np.concatenate(
                (
                    (b[:, :3, 3] - a[:, :3, 3]) / dt,
                    log_se3_rot(b[:, :3, :3] @ np.swapaxes(a[:, :3, :3], -1, -2)) / dt,
                ),
                axis=-1,
            )
        if scalar:
            out = out[0]
        kind_name = _plan.query_kind(kind, True)
        relation = _relation_of(kind_name, names, np.ascontiguousarray(out))
        shown = describe(Rel(_plan.query_kind(base, True), base_names))
        if scalar:
            span = f"[{t1}, {t2}]"
        else:
            span = f"[t - {interval // 2}, t + {interval - interval // 2}] at each stamp t"
        source = f"finite difference of {shown} over {span} ({form} form)"
        return Stamped(relation, t1 + interval // 2, source)

    # ------------------------------------------------------------ time travel

    def _travel(
        self,
        operation: str,
        names: tuple[str, ...],
        t: Any,
        scalar: bool,
        source_at: object,
        fixed_body: object,
    ) -> Stamped[Any]:
        if source_at is None or fixed_body is None:
            raise TypeError(f"{operation}: time travel takes both source_at= and fixed_body=")
        fixed = _check_name(operation, "fixed_body", fixed_body)
        ts, source_scalar = _stamps(operation, "source_at", source_at)
        point, frame, body, ref_point, ref_frame, ref_body, _ = names
        with self._lock:
            run = self._run_of("pose", names)
            index = self._graph._index
            path = tuple(_show(index.entries[e]) for e in run.entries if e in index.entries)
            on_path = None
            for number in run.entries:
                rel = index.entries.get(number)
                if rel is None or _family(rel.kind) != "Pose":
                    continue
                for p_slot, f_slot, b_slot in (
                    ("point", "orientation_frame", "body"),
                    ("ref_point", "ref_orientation_frame", "ref_body"),
                ):
                    if rel.slot(b_slot) == fixed:
                        on_path = (rel.slot(p_slot), rel.slot(f_slot))
                        break
                if on_path is not None:
                    break
            if on_path is None and fixed in (body, ref_body):
                on_path = (point, frame) if fixed == body else (ref_point, ref_frame)
        if on_path is None:
            raise TimeFixedBodyError(
                rules.format_time(
                    "geo-time-fixed-body",
                    operation=operation,
                    fixed_body=rules.quote(fixed),
                    path=" -> ".join(path) or "(none)",
                ),
                operation=operation,
                fixed_body=fixed,
                path=path,
            )
        fp, ff = on_path
        parts: list[Any] = []
        if (point, frame) != (fp, ff):
            first, _ = self._evaluate(
                operation, "pose", (point, frame, body, fp, ff, fixed, ff), ts, source_scalar
            )
            parts.append(first)
        if (fp, ff) != (ref_point, ref_frame):
            second, _ = self._evaluate(
                operation,
                "pose",
                (fp, ff, fixed, ref_point, ref_frame, ref_body, ref_frame),
                t,
                scalar,
            )
            parts.append(second)
        if len(parts) == 2:
            try:
                result = parts[0].compose(parts[1])
            except ValueError as error:
                raise GraphShapeError(
                    rules.format_graph(
                        "geo-graph-shape",
                        operation=operation,
                        query=describe(Rel("PoseCoord", names)),
                        shapes=f"source_at and at do not broadcast ({error})",
                    ),
                    operation=operation,
                ) from error
        elif parts:
            result = parts[0]
        else:
            raise GraphUnknownError(
                f"{operation}: the pose of a frame w.r.t. itself", operation=operation
            )
        return Stamped(result, t)

    # ------------------------------------------------------------ whole graph

    def snapshot(self, at: object) -> RelationGraph:
        """Every relation at ``at`` (one stamp), as a ``RelationGraph``: statics static,
        series interpolated by their laws (refused as a query would be)."""
        operation = "TemporalRelationGraph.snapshot"
        t, scalar = _stamps(operation, "at", at)
        if not scalar:
            raise _stamp_error(operation, "at (one stamp)", at)
        with self._lock:
            entries = list(self._graph._entries.items())
            items = {
                n: (i, i.state) if isinstance(i, Series) else i for n, i in self._items.items()
            }
        graph = RelationGraph()
        for number, entry in entries:
            if entry.what == "attach":
                graph.attach(entry.body, points=entry.points, orientation_frames=entry.frames)
            elif entry.what == "rigid":
                assert entry.rel is not None
                graph.rigid(*entry.rel.names)
            else:
                item = items[number]
                if isinstance(item, _Static):
                    graph.add(item.relation, static=True, source=item.source)
                    continue
                assert isinstance(item, tuple)
                series, state = item
                where = locate(state.stamps, t, series.law, series.max_gap, True)
                if isinstance(where, Problem):
                    raise self._problem(operation, series, state, where)
                numbers = interpolate(state, series.family, series.law, where, True)
                relation = _relation_of(series.kind, series.names, numbers)
                with warnings.catch_warnings():  # cycles the temporal graph already warned
                    warnings.simplefilter("ignore")
                    graph.add(relation, static=False, source=series.source)
        return graph

    def _series_of(self, operation: str, relation_or_names: object) -> Series:
        with self._lock:
            if isinstance(relation_or_names, Relation):
                rel = Rel(type(relation_or_names).__name__, relation_or_names.names)
                item = self._stored_as(rel)
                shown = describe(rel)
            else:
                wanted = tuple(str(n) for n in relation_or_names)  # type: ignore[attr-defined]
                found = [
                    i
                    for i in self._items.values()
                    if isinstance(i, Series)
                    and (i.names == wanted or _semantic(Rel(i.kind, i.names)).names == wanted)
                ]
                if len(found) == 1:
                    return found[0]
                item = None
                shown = ", ".join(rules.quote(str(n)) for n in wanted)
            if isinstance(item, Series):
                return item
            known = [
                describe(Rel(i.kind, i.names))
                for i in self._items.values()
                if isinstance(i, Series)
            ]
        if isinstance(item, _Static):
            raise TimeStaticError(
                rules.format_time(
                    "geo-time-static",
                    operation=operation,
                    why=f"the {shown} is static: it has no window",
                ),
                operation=operation,
                relation=shown,
            )
        raise GraphUnknownError(
            rules.format_graph(
                "geo-graph-unknown",
                operation=operation,
                what="series",
                name=shown,
                suggestion="",
                plural="series",
                known="; ".join(known) or "none",
            ),
            operation=operation,
        )

    def window(self, relation_or_names: Relation | Sequence[str]) -> tuple[int, int]:
        """(oldest, newest) stamps of a series, by a relation or its names."""
        operation = "TemporalRelationGraph.window"
        series = self._series_of(operation, relation_or_names)
        state = series.state
        if not len(state.stamps):
            shown = describe(Rel(series.kind, series.names))
            raise TimeEmptyError(
                rules.format_time("geo-time-empty", operation=operation, relation=shown),
                operation=operation,
                relation=shown,
            )
        return int(state.stamps[0]), int(state.stamps[-1])

    def _series_states(self, kind: str, names: tuple[str, ...]) -> list[tuple[Series, State]]:
        _, loads = self._prepare(kind, names)
        return [load for load in loads.values() if isinstance(load, tuple)]

    def latest_common(self, kind: str, *names: str, **named: str) -> int | None:
        """The latest stamp at which the query can be answered (``None``: never, or no
        series is needed)."""
        states = self._series_states(kind, self._names(kind, names, named))
        if not states or any(len(s.stamps) == 0 for _, s in states):
            return None
        newest = min(int(s.stamps[-1]) for _, s in states)
        oldest = max(int(s.stamps[0]) for _, s in states)
        if oldest > newest:
            return None
        exact = [s.stamps for series, s in states if series.law == "none"]
        if exact:
            candidates = exact[0]
            for other in exact[1:]:
                candidates = np.intersect1d(candidates, other)
            candidates = candidates[(candidates >= oldest) & (candidates <= newest)]
        else:
            candidates = np.asarray([newest], dtype=np.int64)
        ok = np.ones(len(candidates), dtype=bool)
        for series, s in states:
            ok &= _valid(s.stamps, candidates, series.law, series.max_gap)
        if not ok.any():
            return None
        return int(candidates[ok][-1])

    def ready(self, kind: str, *names: str, at: object, **named: str) -> Readiness:
        """Whether the query can be answered at ``at`` now; if not, the series missing."""
        operation = "TemporalRelationGraph.ready"
        t, scalar = _stamps(operation, "at", at)
        stamps = np.asarray([t], dtype=np.int64) if scalar else t
        try:
            states = self._series_states(kind, self._names(kind, names, named))
        except (GraphMissingError, GraphDisconnectedError, GraphUnknownError) as error:
            return Readiness(False, (), str(error))
        missing = []
        reasons = []
        for series, s in states:
            ok = _valid(s.stamps, stamps, series.law, series.max_gap)
            if not ok.all():
                missing.append(describe(Rel(series.kind, series.names)))
                where = locate(s.stamps, stamps, series.law, series.max_gap, False)
                if isinstance(where, Problem):
                    reasons.append(str(self._problem(operation, series, s, where)))
        if missing:
            return Readiness(False, tuple(missing), "; ".join(reasons))
        return Readiness(True)

    def _names(
        self, kind: str, names: tuple[Any, ...], named: Mapping[str, Any]
    ) -> tuple[str, ...]:
        """The long names of a query given by long names or by frames (and ``coord=``)."""
        return self._graph._query_names(kind, names, named, True)

    def explain(
        self,
        kind: str,
        *names: str,
        at: object,
        estimate: Difference | None = None,
        **named: str,
    ) -> str:
        """The derivation at ``at`` as geotypes code, with each series' interpolation (its
        law, the samples it reads and the fraction) and any estimate, as comments."""
        from geotypes.graph._explain import explain_code

        operation = "TemporalRelationGraph.explain"
        t, scalar = _stamps(operation, "at", at)
        full = self._names(kind, names, named)
        lines: list[str] = []
        try:
            run, loads = self._prepare(kind, full)
        except (GraphMissingError, GraphDisconnectedError):
            if kind not in _ESTIMATED or estimate is None:
                raise
            form, base, base_names = self._estimate_plan(operation, kind, full)
            base_names = _pinned(base, base_names)
            interval = estimate.interval_ns
            why = (
                f"the derivative of the {base.replace('_', ' ')} in its {form} form"
                if kind in _ACCELERATIONS
                else f"the inverse of integrate's {form} form"
            )
            lines.append(
                f"# estimate: {rules.quote(form)} finite difference of the "
                f"{describe(Rel(_plan.query_kind(base, True), base_names))} over "
                f"[t - {interval // 2}, t + {interval - interval // 2}] ns, stamped at t "
                f"({why})"
            )
            run, loads = self._prepare(base, base_names)
        at_t: dict[int, Relation] = {}
        for number, load in loads.items():
            if isinstance(load, tuple):
                series, state = load
                lines.append(f"# {self._interpolation(series, state, t, scalar)}")
                where = locate(state.stamps, t, series.law, series.max_gap, scalar)
                if scalar and not isinstance(where, Problem):
                    numbers = interpolate(state, series.family, series.law, where, True)
                    at_t[number] = _relation_of(series.kind, series.names, numbers)
            else:
                lines.append(
                    f"# {_show(Rel(type(load).__name__, load.names))}: static (stamp None)"
                )
        with self._lock:
            entries = {
                n: replace(e, relation=at_t[n]) if n in at_t else e
                for n, e in self._graph._entries.items()
            }
        code = explain_code(run.plan, run.plan.query.kind, entries)
        return "\n".join([*lines, code])

    def _interpolation(self, series: Series, state: State, t: Any, scalar: bool) -> str:
        shown = _show(Rel(series.kind, series.names))
        gap = "" if series.max_gap is None else f", max_gap_ns={series.max_gap}"
        head = f"{shown}: series of {len(state.stamps)} samples, interpolation {series.law!r}{gap}"
        if not scalar:
            return f"{head}, at {len(t)} stamps"
        where = locate(state.stamps, t, series.law, series.max_gap, True)
        if isinstance(where, Problem):
            return f"{head}: refused at {t} ({where.code})"
        k = where.k
        if where.exact:
            return f"{head}: the sample at {int(state.stamps[k])} ns"
        if series.law == "hold":
            return f"{head}: held from the sample at {int(state.stamps[k])} ns"
        return (
            f"{head}: between the samples at {int(state.stamps[k])} and "
            f"{int(state.stamps[k + 1])} ns, s = {where.s:.6g}"
        )

    def __len__(self) -> int:
        """The number of stored relations (series and statics) and rigid declarations."""
        return len(self._graph)

    def __repr__(self) -> str:
        series = sum(1 for i in self._items.values() if isinstance(i, Series))
        return (
            f"TemporalRelationGraph({series} series, {len(self._items) - series} static, "
            f"window_ns={self.window_ns})"
        )


def _single(run: _Run, t: int) -> Stamped[Any] | None:
    """The query of a compiled plan at one stamp, or None when the general path must
    answer (a refusal, a shape error, a stamp out of int64): each series' relation at t
    made by the single-stamp kernel (no numpy call, no validation: the numbers are the
    interpolation of valid samples), then the plan run once. The items of a run are those
    of its structure; each series' state is read once (a consistent sample)."""
    objects: dict[int, Any] = {}
    timed = False
    kernel = _series_at
    for number, series, static, cls in run.items:
        if series is None:
            objects[number] = static
            continue
        state = series._state
        if kernel is not None:
            relation = kernel(
                state.stamps, state.numbers, t, series.code, series.max_gap, cls, series.names
            )
        else:
            numbers = at_one(state, series.family, series.law, series.max_gap, t)
            relation = None if numbers is None else _relation_of(series.kind, series.names, numbers)
        if relation is None:
            return None
        objects[number] = relation
        timed = True
    try:
        result = run.run(objects)
    except ValueError:
        return None
    return Stamped(result, t if timed else None)


def _moving_frame(
    operation: str,
    what: str,
    relation: str,
    coord: str,
    coord_body: str | None,
    names: tuple[str, ...],
) -> TimeMovingFrameError:
    """geo-time-moving-frame: differentiating ``what`` in a frame fixed to no body the
    derivative allows (``rules.TIME_FIXED_TO``)."""
    body, ref_body = (names[0], names[1]) if what == "angular velocity" else names[1:3]
    fixed_to = rules.TIME_FIXED_TO[what].format(
        body=rules.quote(body), ref_body=rules.quote(ref_body)
    )
    derivative = "velocity" if what == "position" else "acceleration"
    return TimeMovingFrameError(
        rules.format_time(
            "geo-time-moving-frame",
            operation=operation,
            relation=relation,
            coord_frame=rules.quote(coord),
            frame_body=rules.quote(str(coord_body)),
            fixed_to=fixed_to,
            derivative=derivative,
        ),
        operation=operation,
        relation=relation,
        coord_frame=coord,
    )


@contextlib.contextmanager
def _relabelled(operation: str) -> Iterator[None]:
    """A refusal of the underlying ``RelationGraph.add`` named as the temporal call."""
    try:
        yield
    except GraphError as error:
        label = error.operation
        if not str(error).startswith(label):
            raise
        error.args = (operation + str(error)[len(label) :],)
        error.operation = operation
        raise


def _pinned(kind: str, names: tuple[str, ...]) -> tuple[str, ...]:
    """Orientation and pose names with their pinned coordinate frame (the reference)."""
    return (*names, names[-2]) if kind in ("orientation", "pose") else names


def log_se3_rot(r: Any) -> Any:
    """The rotation vectors of rotation matrices (``log`` on SO(3))."""
    from geotypes.graph._series import log_so3

    return log_so3(r)


def _pose_inv(t: Any) -> Any:
    out = np.zeros_like(t)
    rt = np.swapaxes(t[..., :3, :3], -1, -2)
    out[..., :3, :3] = rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", rt, t[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def _install_queries() -> None:
    """One method per query kind: the long names (slot order, keywords are slot names) or
    frames (``tg.pose(tcp, base, at=t)``, ``coord=`` as ``RelationGraph``'s, mapped by
    ``_frames.by_frames``), then ``at=`` (and ``source_at=`` and ``fixed_body=`` for poses,
    ``estimate=`` for velocities)."""
    from geotypes.graph import _frames

    for kind, semantic in _plan.KINDS.items():
        relation = semantic + "Coord"
        row = rules.RELATIONS[relation]
        slots = [slot for slot in row.slots if row.pinned is None or slot != row.pinned[0]]
        params = ", ".join([*slots[:2], *(f"{slot}=_ABSENT" for slot in slots[2:])])
        names = ", ".join(slots) + ","
        if row.pinned is not None:
            names += f" {row.pinned[1]},"
        extra, passed = "", ""
        if kind in _TRAVEL:
            extra, passed = ", source_at=None, fixed_body=None", ", source_at, fixed_body"
        elif kind in _ESTIMATED:
            extra, passed = ", estimate=None", ", estimate=estimate"
        frames = f"_by_frames({kind!r}, {relation!r}, ({', '.join(slots)},), coord)"
        source = (
            f"def {kind}(self, {params}, *, at, coord=_ABSENT{extra}):\n"
            f"    if {slots[-1]} is _ABSENT or coord is not _ABSENT:\n"
            f"        return self._query({kind!r}, {frames}, at{passed})\n"
            f"    return self._query({kind!r}, ({names}), at{passed})\n"
        )
        namespace: dict[str, Any] = dict(_frames.NAMESPACE)
        exec(compile(source, f"<geotypes temporal {kind}>", "exec"), namespace)
        method = namespace[kind]
        method.__qualname__ = f"TemporalRelationGraph.{kind}"
        method.__doc__ = (
            f"The {row.summary} at ``at`` (a stamp or an int array of N), as ``Stamped``: "
            "derived from the stored relations, each series read by its law."
        )
        setattr(TemporalRelationGraph, kind, method)


_install_queries()
