"""The refusals of ``RelationGraph``: one ``SemanticError`` subclass per code.

Stdlib only (the planner raises them). Every error carries ``.code`` (the
graph code of ``rules.GRAPH_CODES``), ``.operation`` (``RelationGraph.pose``,
``RelationGraph.add``, ...) and structured fields: the ``query`` (kind and
names), the ``missing`` link or relation, what each side ``reaches``, the
stored ``relations`` it cites, ``suggestions`` for an unknown name and the
``residual`` of a cycle.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import ClassVar

from geotypes._errors import SemanticError

__all__ = [
    "GraphAttachmentError",
    "GraphCycleError",
    "GraphDisconnectedError",
    "GraphDuplicateError",
    "GraphError",
    "GraphKindError",
    "GraphMissingError",
    "GraphNameError",
    "GraphSelfError",
    "GraphShapeError",
    "GraphStaticError",
    "GraphUnknownError",
    "GraphWarning",
]


class GraphError(SemanticError):
    """A refusal of ``RelationGraph``; ``code`` says which (``geo-graph-...``)."""

    graph_code: ClassVar[str] = ""

    def __init__(
        self,
        message: str,
        *,
        operation: str,
        query: tuple[str, ...] | None = None,
        missing: str | None = None,
        reaches: Mapping[str, tuple[str, ...]] | None = None,
        relations: tuple[str, ...] = (),
        suggestions: tuple[str, ...] = (),
        residual: Mapping[str, float] | None = None,
        expected: str | None = None,
        given: str | None = None,
    ) -> None:
        super().__init__(
            message, code=self.graph_code, operation=operation, expected=expected, given=given
        )
        self.query = query
        self.missing = missing
        self.reaches = dict(reaches or {})
        self.relations = relations
        self.suggestions = suggestions
        self.residual = dict(residual or {})


class GraphUnknownError(GraphError):
    graph_code = "geo-graph-unknown"


class GraphDisconnectedError(GraphError):
    graph_code = "geo-graph-disconnected"


class GraphMissingError(GraphError):
    graph_code = "geo-graph-missing"


class GraphDuplicateError(GraphError):
    graph_code = "geo-graph-duplicate"


class GraphAttachmentError(GraphError):
    graph_code = "geo-graph-attachment"


class GraphSelfError(GraphError):
    graph_code = "geo-graph-self"


class GraphCycleError(GraphError):
    graph_code = "geo-graph-cycle"


class GraphStaticError(GraphError):
    graph_code = "geo-graph-static"


class GraphKindError(GraphError):
    graph_code = "geo-graph-kind"


class GraphShapeError(GraphError):
    graph_code = "geo-graph-shape"


class GraphNameError(GraphError):
    graph_code = "geo-name"


class GraphWarning(UserWarning):
    """A relation closed a cycle (``geo-graph-cycle``): kept, with its residual."""

    def __init__(self, message: str, *, relation: str, residual: Mapping[str, float]) -> None:
        super().__init__(message)
        self.code = "geo-graph-cycle"
        self.relation = relation
        self.residual = dict(residual)


for _cls in (GraphError, GraphWarning, *GraphError.__subclasses__()):
    _cls.__module__ = "geotypes"
