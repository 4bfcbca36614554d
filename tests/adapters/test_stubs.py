"""The hand-written stubs of geotypes.urdf and geotypes.ros say what the runtime does: same
exports, same parameters for every function and method (each overload item)."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import geotypes.ros
import geotypes.urdf

STUBS = Path(__file__).resolve().parents[2] / "stubs" / "geotypes-stubs"
STUB = STUBS / "urdf" / "__init__.pyi"


def parameters(node: ast.FunctionDef) -> list[str]:
    args = node.args
    return [a.arg for a in (*args.posonlyargs, *args.args, *args.kwonlyargs)]


def test_urdf_stub_matches_runtime() -> None:
    tree = ast.parse(STUB.read_text(encoding="utf-8"))
    exports = next(
        n for n in tree.body if isinstance(n, ast.Assign) and ast.unparse(n.targets[0]) == "__all__"
    )
    assert sorted(ast.literal_eval(exports.value)) == sorted(geotypes.urdf.__all__)
    checked = 0
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            runtime = getattr(geotypes.urdf, node.name)
            assert parameters(node) == list(inspect.signature(runtime).parameters), node.name
            checked += 1
        if isinstance(node, ast.ClassDef):
            cls = getattr(geotypes.urdf, node.name)
            for item in node.body:
                if isinstance(item, ast.FunctionDef) and not any(
                    isinstance(d, ast.Name) and d.id == "property" for d in item.decorator_list
                ):
                    runtime = inspect.getattr_static(cls, item.name)
                    assert parameters(item) == list(inspect.signature(runtime).parameters), (
                        f"{node.name}.{item.name}"
                    )
                    checked += 1
    assert checked >= 12


def test_ros_stub_matches_runtime() -> None:
    tree = ast.parse((STUBS / "ros" / "__init__.pyi").read_text(encoding="utf-8"))
    exports = next(
        n for n in tree.body if isinstance(n, ast.Assign) and ast.unparse(n.targets[0]) == "__all__"
    )
    assert sorted(ast.literal_eval(exports.value)) == sorted(geotypes.ros.__all__)
    checked = 0
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            runtime = getattr(geotypes.ros, node.name)
            assert parameters(node) == list(inspect.signature(runtime).parameters), node.name
            checked += 1
        if isinstance(node, ast.ClassDef):
            cls = getattr(geotypes.ros, node.name)
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    runtime = inspect.getattr_static(cls, item.name)
                    assert parameters(item) == list(inspect.signature(runtime).parameters), (
                        f"{node.name}.{item.name}"
                    )
                    checked += 1
    assert checked >= 30
