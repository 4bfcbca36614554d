"""The relation graph: a store of relations that derives any relation from them.

Modules, one concept each: ``_store`` (``RelationGraph``: the store, its refusals at
``add``, compiled plans, records), ``_plan`` (the derivation engine, standard library
only: the mypy plugin reads its query kinds), ``_errors`` (the refusals, ``SemanticError``
subclasses, and ``GraphWarning``), ``_draw`` (text, DOT, Mermaid, Graphviz) and
``_explain`` (a plan written out as geotypes code); the temporal store: ``_time``
(``TemporalRelationGraph``), ``_series`` (series and their interpolation laws),
``_stamped`` (``Stamped``, ``Difference``, ``Readiness``) and ``_time_errors`` (its refusals).

This package is lazy, as ``geotypes`` is: importing it, or ``geotypes.graph._plan``,
loads no numpy. ``geotypes`` re-exports the public names.

Contract: ``shared/design/graph.md`` (``docs/graph.md``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from geotypes.graph._errors import GraphWarning as GraphWarning
from geotypes.graph._stamped import Difference as Difference
from geotypes.graph._stamped import Readiness as Readiness
from geotypes.graph._stamped import Stamped as Stamped

if TYPE_CHECKING:
    from geotypes.graph._store import RelationGraph as RelationGraph
    from geotypes.graph._time import TemporalRelationGraph as TemporalRelationGraph

__all__ = [
    "Difference",
    "GraphWarning",
    "Readiness",
    "RelationGraph",
    "Stamped",
    "TemporalRelationGraph",
]

#: Where each lazily loaded name lives.
_LAZY = {
    "RelationGraph": "geotypes.graph._store",
    "TemporalRelationGraph": "geotypes.graph._time",
}


def __getattr__(name: str) -> object:
    """Load the numpy store on first access (PEP 562)."""
    import importlib

    module_name = _LAZY.get(name)
    if module_name is None:
        raise AttributeError(f"module 'geotypes.graph' has no attribute {name!r}")
    value = getattr(importlib.import_module(module_name), name)
    globals()[name] = value
    return value
