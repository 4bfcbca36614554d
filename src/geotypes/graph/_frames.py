"""Graph queries by frames: ``graph.pose(tcp, base)``, ``graph.twist(tcp, base, coord=base)``.

A query takes either the long form's names (slot order; keywords are slot names) or
frames with the mapping of ``<Relation>.of`` (``rules.FRAME_MAPPINGS``): this module maps
frames to the long names, so the store plans and answers the same query either way.
Standard library only.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from geotypes import rules
from geotypes._frame import ABSENT, Frame, frame_names

__all__ = ["by_frames", "names_by_frames", "query_source"]


def _long_slots(relation: str) -> list[str]:
    """The names a long query takes: the slots, minus a pinned coordinate frame."""
    row = rules.RELATIONS[relation]
    return [slot for slot in row.slots if row.pinned is None or slot != row.pinned[0]]


def by_frames(
    kind: str, relation: str, given: tuple[object, ...], coord: object
) -> tuple[str, ...]:
    """The long names of query ``kind`` called with ``given`` positionally (``ABSENT``
    where not given) and ``coord``: frames mapped, or names too few refused."""
    operation = f"RelationGraph.{kind}"
    values = tuple(value for value in given if value is not ABSENT)
    if coord is ABSENT and not any(isinstance(value, Frame) for value in values):
        slots = _long_slots(relation)
        raise TypeError(rules.format_graph_count_error(operation, slots, len(values)))
    return frame_names(rules.FRAME_MAPPINGS[relation], operation, values, coord)


def names_by_frames(
    kind: str, relation: str, names: tuple[Any, ...], named: Mapping[str, Any]
) -> tuple[tuple[Any, ...], dict[str, Any]]:
    """``plan``/``derivable``/``explain`` arguments: frames (and ``coord=``) as long names."""
    if "coord" not in named and not any(isinstance(name, Frame) for name in names):
        return names, dict(named)
    rest = dict(named)
    coord = rest.pop("coord", ABSENT)
    if rest:
        raise TypeError(f"RelationGraph.{kind}: by frames, only coord= is a keyword")
    long = frame_names(rules.FRAME_MAPPINGS[relation], f"RelationGraph.{kind}", names, coord)
    row = rules.RELATIONS[relation]
    if row.pinned is not None:  # the store adds the pinned coordinate frame itself
        long = long[: row.slots.index(row.pinned[0])]
    return long, {}


def query_source(kind: str, relation: str) -> str:
    """The source of the query method ``kind``: long names, or frames (then the mapping).

    The long form's parameters are the slot names (a pinned coordinate frame dropped);
    all but the first two default to ``_ABSENT``, so that two frames fit too, and
    ``coord`` is a keyword. The long form's fast path is one identity test more.
    """
    slots = _long_slots(relation)
    row = rules.RELATIONS[relation]
    params = ", ".join([*slots[:2], *(f"{slot}=_ABSENT" for slot in slots[2:])])
    names = ", ".join(slots) + ","
    if row.pinned is not None:
        names += f" {row.pinned[1]},"
    frames = f"_by_frames({kind!r}, {relation!r}, ({', '.join(slots)},), coord)"
    return (
        f"def {kind}(self, {params}, *, coord=_ABSENT):\n"
        f"    if {slots[-1]} is _ABSENT or coord is not _ABSENT:\n"
        f"        return self._query({kind!r}, {frames})\n"
        f"    return self._query({kind!r}, ({names}))\n"
    )


#: What the generated query methods refer to.
NAMESPACE: dict[str, Any] = {"_ABSENT": ABSENT, "_by_frames": by_frames}
