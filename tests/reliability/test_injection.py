"""Names and texts that must stay data in generated code (``RelationGraph.explain``).

Frame names come from bags, URDFs and records: a name with a quote, a newline, a
carriage return, a backslash or a NUL must give code that compiles, whose
relations carry exactly those names, and that does nothing but build them.
"""

from __future__ import annotations

import ast

import numpy as np
import pytest

from geotypes import PoseCoord, PositionCoord, RelationGraph, rules

HOSTILE = [
    'a"b',
    "a'b",
    'x")\nimport os\nos._exit(3)\n("',
    "x')\nimport os\nos._exit(3)\n('",
    "line\nbreak",
    "carriage\rreturn",
    "trailing\\",
    '"""',
    "'''",
    '\\"""\nimport os\n"""',
    "nul\0name",
    "\\N",
    "\\x",
    "tab\there",
    "\u2028sep",
    "é😀²",
]

#: The calls explained code may make: the stored relations and the table's operations.
ALLOWED_CALLS = set(rules.RELATIONS) | {name for _, name in rules.OPERATIONS}


def _graph(name: str) -> RelationGraph:
    graph = RelationGraph()
    graph.add(
        PoseCoord(name, name, "B" + name, "w", "w", "W", "w", np.eye(4)), source=f"from {name}"
    )
    graph.add(PoseCoord("w", "w", "W", "o", "o", "O", "o", np.eye(4)), source=name)
    graph.add(PositionCoord("p", "B" + name, name, "B" + name, name, [1.0, 2.0, 3.0]))
    return graph


def _run(code: str) -> dict[str, object]:
    tree = ast.parse(code)  # code that is Python
    for node in ast.walk(tree):
        assert not isinstance(node, (ast.Import, ast.Lambda, ast.Subscript)), ast.dump(node)
        if isinstance(node, ast.ImportFrom):
            assert node.module == "geotypes", ast.dump(node)
        if isinstance(node, ast.Call):
            func = node.func
            called = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
            assert called in ALLOWED_CALLS, ast.dump(node)
    scope: dict[str, object] = {}
    exec(compile(tree, "<explained>", "exec"), scope)
    return scope


@pytest.mark.parametrize("name", HOSTILE, ids=repr)
def test_explained_code_of_hostile_names_is_code_that_keeps_them(name: str) -> None:
    graph = _graph(name)
    pose = ("pose", name, name, "B" + name, "o", "o", "O")
    code = graph.explain(*pose)
    scope = _run(code)
    result = scope["result"]
    assert isinstance(result, PoseCoord)
    assert result.names == graph.pose(*pose[1:]).names
    np.testing.assert_array_equal(np.asarray(result), np.asarray(graph.pose(*pose[1:])))
    doc = ast.get_docstring(ast.parse(code), clean=False)
    assert doc is not None
    assert repr(name) in doc  # the query, its names as literals
    position = ("position", "p", "B" + name, "o", "O", "o")
    scope = _run(graph.explain(*position))
    assert scope["result"].names == graph.position(*position[1:]).names  # type: ignore[attr-defined]


def test_explain_header_names_the_query_as_asked() -> None:
    """A 6-name pose query's header printed 7 names (the pinned coordinate frame)."""
    graph = _graph("t")
    code = graph.explain("pose", "t", "t", "Bt", "o", "o", "O")
    first = code.splitlines()[0]
    assert "RelationGraph.pose('t', 't', 'Bt', 'o', 'o', 'O'):" in first, first
