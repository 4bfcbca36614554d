"""The generated files (stubs, reference tables) are up to date with the rules table."""

from __future__ import annotations

import ast
import inspect
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def test_generated_files_are_current() -> None:
    result = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "generate.py"), "--check"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 0, result.stdout + result.stderr


def _stub_classes() -> dict[str, dict[str, list[str]]]:
    """Each stub class's members, with the parameter names of each (first overload)."""
    tree = ast.parse((ROOT / "stubs" / "geotypes-stubs" / "__init__.pyi").read_text("utf-8"))
    classes: dict[str, dict[str, list[str]]] = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            members: dict[str, list[str]] = {}
            for item in node.body:
                if isinstance(item, ast.FunctionDef) and item.name not in members:
                    args = item.args
                    names = [a.arg for a in (*args.posonlyargs, *args.args)]
                    names += [args.vararg.arg] if args.vararg is not None else []
                    names += [a.arg for a in args.kwonlyargs]  # in inspect.signature's order
                    names += [args.kwarg.arg] if args.kwarg is not None else []
                    members[item.name] = names[1:]  # without self / cls
            classes[node.name] = members
    return classes


def test_stub_matches_runtime() -> None:
    """Same exports, and every stub method exists at run time with the same parameters."""
    pytest.importorskip("numpy")
    import geotypes
    from geotypes.graph._plan import KINDS

    stub = _stub_classes()
    tree = ast.parse((ROOT / "stubs" / "geotypes-stubs" / "__init__.pyi").read_text("utf-8"))
    all_node = next(
        n for n in tree.body if isinstance(n, ast.Assign) and ast.unparse(n.targets[0]) == "__all__"
    )
    assert sorted(ast.literal_eval(all_node.value)) == sorted(geotypes.__all__)
    problems = []
    for name, members in stub.items():
        cls = getattr(geotypes, name)
        for member, params in members.items():
            if not hasattr(cls, member):
                problems.append(f"{name}.{member} missing at run time")
                continue
            attr = inspect.getattr_static(cls, member)
            if isinstance(attr, property) or member == "__array__":
                continue
            runtime = list(inspect.signature(getattr(cls, member)).parameters)
            if not isinstance(attr, classmethod) and runtime and runtime[0] == "self":
                runtime = runtime[1:]
            graphs = ("RelationGraph", "TemporalRelationGraph")
            by_frames = member == "of" or (name in graphs and member in KINDS)
            if by_frames and "coord" not in params:
                # ``of`` and the graph's queries take coord= at run time everywhere: where
                # the stub's first overload has none, for another overload (frames) or to
                # refuse it with the table's message
                runtime = [p for p in runtime if p != "coord"]
            if runtime != params:
                problems.append(f"{name}.{member}: stub {params}, runtime {runtime}")
    assert not problems, "\n".join(problems)
