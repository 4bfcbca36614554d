"""explain (its code type-checks and runs to the query's numbers), semantic graphs,
records, and drawings (golden DOT and Mermaid text; SVG where Graphviz is installed)."""

from __future__ import annotations

import json
import os
import runpy
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from geotypes import (
    GraphWarning,
    Pose,
    PoseCoord,
    Position,
    RelationGraph,
    SemanticError,
    Twist,
    TwistCoord,
)
from tests.integration.tools import missing

ROOT = Path(__file__).resolve().parents[2]
CELL = runpy.run_path(str(ROOT / "examples" / "robot_cell.py"))

#: The queries of the robot cell whose explanations are checked.
QUERIES = [
    ("pose", ("part", "part", "Part", "tcp", "tcp", "Tool")),
    ("twist", ("tcp", "Tool", "Part", "w")),
    ("wrench", ("tcp", "Tool", "Part", "w")),
    ("position", ("part", "Part", "tcp", "Tool", "w")),
    ("angular_velocity", ("Tool", "Part", "cam")),
]


def _cell() -> RelationGraph:
    graph: RelationGraph = CELL["build"]()
    return graph


@pytest.mark.parametrize(("kind", "names"), QUERIES, ids=[k for k, _ in QUERIES])
def test_explain_runs_to_the_query_numbers(kind: str, names: tuple[str, ...]) -> None:
    cell = _cell()
    code = cell.explain(kind, *names)
    scope: dict[str, object] = {}
    exec(compile(code, f"<explain {kind}>", "exec"), scope)
    result = scope["result"]
    assert type(result) is type(getattr(cell, kind)(*names))
    np.testing.assert_allclose(
        np.asarray(result), np.asarray(getattr(cell, kind)(*names)), atol=1e-12
    )
    assert result.names == getattr(cell, kind)(*names).names  # type: ignore[attr-defined]


def test_explain_type_checks_with_the_plugin(tmp_path: Path) -> None:
    cell = _cell()
    for number, (kind, names) in enumerate(QUERIES):
        (tmp_path / f"explained_{number}.py").write_text(cell.explain(kind, *names))
    semantic = _semantic_graph()  # semantic graphs explain with semantic relations
    (tmp_path / "explained_semantic.py").write_text(semantic.explain("twist", "p", "A", "C"))
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy",
            "--config-file",
            str(ROOT / "pyproject.toml"),
            "--cache-dir",
            str(tmp_path / ".cache"),
            "--strict",
            *map(str, sorted(tmp_path.glob("*.py"))),
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert done.returncode == 0, done.stdout + done.stderr


def test_explain_lists_the_coincidence_step() -> None:
    code = _cell().explain("twist", "tcp", "Tool", "Part", "w")
    assert "coincidence: the point of Flange coinciding with tcp" in code


def test_plans_are_deterministic_and_reused() -> None:
    a, b = _cell(), _cell()
    assert a.plan("twist", "tcp", "Tool", "Part", "w") == b.plan(
        "twist", "tcp", "Tool", "Part", "w"
    )
    a.pose("part", "part", "Part", "tcp", "tcp", "Tool")
    key = ("pose", ("part", "part", "Part", "tcp", "tcp", "Tool", "tcp"))
    run = a._compiled[key]
    a.pose("part", "part", "Part", "tcp", "tcp", "Tool")
    assert a._compiled[key] is run
    a.rigid("Camera", "World")  # a structural change drops the plans
    assert not a._compiled


def test_fewest_operations_then_first_added() -> None:
    g = RelationGraph()
    g.add(PoseCoord("a", "a", "A", "b", "b", "B", "b", np.eye(4)))
    g.add(PoseCoord("b", "b", "B", "c", "c", "C", "c", np.eye(4)))
    with pytest.warns(GraphWarning):
        g.add(PoseCoord("a", "a", "A", "c", "c", "C", "c", np.eye(4)))  # a shortcut: a cycle
    assert g.plan("pose", "a", "a", "A", "c", "c", "C").cost == 0


def _semantic_graph() -> RelationGraph:
    g = RelationGraph()
    g.add(Pose("a", "a", "A", "b", "b", "B"))
    g.add(Pose("b", "b", "B", "c", "c", "C"))
    g.add(Position("p", "A", "a", "A"))
    g.add(Twist("b", "B", "C"))
    g.rigid("A", "B")
    return g


def test_semantic_graph_answers_derivability_and_explain() -> None:
    g = _semantic_graph()
    assert g.derivable("pose", "c", "c", "C", "a", "a", "A")
    assert g.derivable("twist", "p", "A", "C")
    assert not g.derivable("pose", "a", "a", "A", "z", "z", "Z")
    code = g.explain("twist", "p", "A", "C")
    assert "Twist(" in code
    assert "change_point" in code
    scope: dict[str, object] = {}
    exec(code, scope)
    assert isinstance(scope["result"], Twist)
    assert scope["result"].names == ("p", "A", "C")  # type: ignore[attr-defined]
    with pytest.raises(SemanticError) as raised:
        g.pose("a", "a", "A", "c", "c", "C")
    assert raised.value.code == "geo-graph-kind"


def test_records_round_trip_through_json() -> None:
    cell = _cell()
    text = json.dumps(cell.to_dict())
    again = RelationGraph.from_dict(json.loads(text))
    assert again.to_dict() == cell.to_dict()
    for kind, names in QUERIES:
        np.testing.assert_array_equal(
            np.asarray(getattr(again, kind)(*names)), np.asarray(getattr(cell, kind)(*names))
        )


def test_records_are_validated_again() -> None:
    data = _cell().to_dict()
    data["items"][1]["numbers"][0][0] = float("nan")
    with pytest.raises(ValueError, match=r"finite|NaN|nan"):
        RelationGraph.from_dict(data)
    data = _cell().to_dict()
    data["items"].append(dict(data["items"][1]))
    with pytest.raises(SemanticError) as raised:
        RelationGraph.from_dict(data)
    assert raised.value.code == "geo-graph-duplicate"
    with pytest.raises(ValueError, match=r"not a geotypes\.RelationGraph record"):
        RelationGraph.from_dict({"items": []})


def _small() -> RelationGraph:
    g = RelationGraph()
    tcp = PoseCoord("tcp", "t", "Tool", "f", "f", "Flange", "f", np.eye(4))
    g.add(tcp, static=True, source="drawing")
    g.rigid("Tool", "Flange")
    g.add(PoseCoord("f", "f", "Flange", "b", "b", "Base", "b", np.eye(4)))
    g.add(TwistCoord("f", "Flange", "Base", "b", [0.0] * 6))
    return g


GOLDEN_DOT = """digraph RelationGraph {
  rankdir=LR;
  node [fontname="Helvetica", fontsize=11];
  edge [fontname="Helvetica", fontsize=9];
  subgraph cluster_0 {
    label="Tool";
    "b:Tool" [label="Tool", shape=box, style="rounded,filled", fillcolor="#eeeeee"];
    "p:tcp" [label="tcp", shape=ellipse];
    "o:t" [label="[t]", shape=box];
  }
  subgraph cluster_1 {
    label="Flange";
    "b:Flange" [label="Flange", shape=box, style="rounded,filled", fillcolor="#eeeeee"];
    "p:f" [label="f", shape=ellipse];
    "o:f" [label="[f]", shape=box];
  }
  subgraph cluster_2 {
    label="Base";
    "b:Base" [label="Base", shape=box, style="rounded,filled", fillcolor="#eeeeee"];
    "p:b" [label="b", shape=ellipse];
    "o:b" [label="[b]", shape=box];
  }
  "p:tcp" -> "p:f" [label="pose [t] w.r.t. [f]\\ndrawing", style=solid, penwidth=2.5];
  "b:Tool" -> "b:Flange" [label="rigid", style=solid, penwidth=2.5];
  "p:f" -> "p:b" [label="pose [f] w.r.t. [b]", style=dashed, penwidth=2.5];
  "b:Flange" -> "b:Base" [label="twist at f in [b]", style=dashed, penwidth=2.5];
  "p:tcp" -> "b:Flange" [label="coincidence: tcp as a point of Flange", style=dotted, penwidth=2.5];
}
"""

GOLDEN_MERMAID = """flowchart LR
  subgraph c0 ["Tool"]
    n0(["Tool"])
    n1(("tcp"))
    n2["[t]"]
  end
  subgraph c1 ["Flange"]
    n3(["Flange"])
    n4(("f"))
    n5["[f]"]
  end
  subgraph c2 ["Base"]
    n6(["Base"])
    n7(("b"))
    n8["[b]"]
  end
  n1 -->|"pose [t] w.r.t. [f]<br/>drawing"| n4
  n0 -->|"rigid"| n3
  n4 -.->|"pose [f] w.r.t. [b]"| n7
  n3 -.->|"twist at f in [b]"| n6
"""


def test_golden_dot_with_a_derivation() -> None:
    assert _small().to_dot(highlight=("twist", "tcp", "Tool", "Base", "b")) == GOLDEN_DOT


def test_golden_mermaid() -> None:
    assert _small().to_mermaid() == GOLDEN_MERMAID


def test_describe_lists_bodies_and_relations() -> None:
    text = _small().describe()
    assert "body Tool: points tcp; orientation frames [t]" in text
    assert 'rigid("Tool", "Flange"): zero twist (declared)' in text
    assert "static, source: drawing" in text


def test_conflicting_relations_are_red() -> None:
    g = RelationGraph()
    shifted = np.eye(4)
    shifted[0, 3] = 1.0
    g.add(PoseCoord("a", "a", "A", "b", "b", "B", "b", np.eye(4)))
    g.add(PoseCoord("b", "b", "B", "c", "c", "C", "c", np.eye(4)))
    assert "red" not in g.to_dot()
    with pytest.warns(GraphWarning):
        g.add(PoseCoord("a", "a", "A", "c", "c", "C", "c", shifted))
    assert g.to_dot().count("fontcolor=red") == 3  # every relation of the cycle conflicts
    assert "stroke:red" in g.to_mermaid()


def test_render_svg(tmp_path: Path) -> None:
    try:
        import graphviz  # noqa: F401
    except ImportError:
        missing("the graphviz package", "graphviz")
    if shutil.which("dot") is None:
        missing("the Graphviz binary dot", "graphviz (and apt-get install graphviz)")
    out = _small().render(str(tmp_path / "graph.svg"))
    assert Path(out).read_text().lstrip().startswith(("<?xml", "<svg", "<!--"))
    assert "Flange" in Path(out).read_text()


def test_render_without_graphviz_says_how_to_install(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "graphviz", None)
    with pytest.raises(RuntimeError, match=r"pip install 'geotypes-rigid\[graph\]'.*to_dot"):
        _small().render("never.svg")


def test_readme_picture_is_up_to_date() -> None:
    done = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "draw_robot_cell.py"), "--check"],
        capture_output=True,
        text=True,
        check=False,
        env={**os.environ},
    )
    assert done.returncode == 0, "run python tools/draw_robot_cell.py"


def test_the_planner_imports_only_the_standard_library() -> None:
    code = "import sys, geotypes.graph._plan; print('numpy' in sys.modules)"
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60
    )
    assert done.stdout.strip() == "False"


def test_explain_computes_each_step_once() -> None:
    code = _cell().explain("twist", "tcp", "Tool", "Part", "w")
    lines = [line.split(" = ", 1)[1].split("  #")[0] for line in code.splitlines() if " = " in line]
    assert len(lines) == len(set(lines)), code


@pytest.mark.parametrize(("kind", "names"), QUERIES, ids=[k for k, _ in QUERIES])
def test_a_plan_run_in_a_loop_equals_the_compiled_one(
    kind: str, names: tuple[str, ...], monkeypatch: pytest.MonkeyPatch
) -> None:
    from geotypes.graph import _store as _graph

    compiled = np.asarray(getattr(_cell(), kind)(*names))
    monkeypatch.setattr(_graph, "LONG_PLAN", 0)
    looped = getattr(_cell(), kind)(*names)
    np.testing.assert_array_equal(np.asarray(looped), compiled)


def test_refused_relations_are_drawn_red() -> None:
    g = _small()
    duplicate = PoseCoord("f", "f", "Flange", "b", "b", "Base", "b", np.eye(4))
    with pytest.raises(SemanticError):
        g.add(duplicate)
    dot = g.to_dot(refused=[duplicate])
    assert dot.count("fontcolor=red") == 1
    assert '"p:f" -> "p:b" [label="pose [f] w.r.t. [b]\\nrefused", style=dashed, color=red' in dot
    assert "stroke:red" in g.to_mermaid(refused=[duplicate])
    assert g.to_dot() == _small().to_dot()  # drawing it changed nothing
