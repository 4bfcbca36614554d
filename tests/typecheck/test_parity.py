"""Static and runtime verdicts agree: every case file is also executed.

For each case file, ``correct*`` functions must run without error, each
``broken*`` function must raise ``SemanticError`` on exactly the line where
mypy reports the mistake, with a message equal to one mypy reports there, and
each ``runtime*`` function (names mypy cannot see) must raise. ``static*``
functions are only type-checked.
"""

from __future__ import annotations

import ast
import importlib.util
import traceback
from pathlib import Path
from types import ModuleType

import pytest

from geotypes import SemanticError
from tests.typecheck import harness

FILES = harness.case_files()


def _load(path: Path) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f"case_{path.stem}", path)
    assert spec is not None
    assert spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _functions(module: ModuleType, prefix: str) -> list[str]:
    return sorted(n for n in vars(module) if n.startswith(prefix) and callable(vars(module)[n]))


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(harness.CASES)))
def test_runtime_agrees(path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    module = _load(path)
    expected = {(d.line, d.message) for d in harness.expectations(path) if d.severity == "error"}
    for name in _functions(module, "correct"):
        getattr(module, name)()
    broken = _functions(module, "broken")
    for name in broken:
        with pytest.raises(SemanticError) as caught:
            getattr(module, name)()
        frames = [
            f
            for f in traceback.extract_tb(caught.value.__traceback__)
            if Path(f.filename).resolve() == path.resolve()
        ]
        line = frames[-1].lineno
        assert (line, str(caught.value)) in expected, (
            f"{name}: runtime raised on line {line}: {caught.value}\n"
            f"static expectations: {sorted(expected)}"
        )
    for name in _functions(module, "runtime"):  # non-literal names: run time only
        with pytest.raises(SemanticError):
            getattr(module, name)()
    capsys.readouterr()  # reveal_type prints at run time


_VERDICT_PREFIXES = ("correct", "broken", "static", "runtime")


def _is_checked(decorator: ast.expr) -> bool:
    name = decorator.attr if isinstance(decorator, ast.Attribute) else getattr(decorator, "id", "")
    return name == "checked"


def _is_overload(decorator: ast.expr) -> bool:
    name = decorator.attr if isinstance(decorator, ast.Attribute) else getattr(decorator, "id", "")
    return name == "overload"


def _uses_checked(path: Path) -> bool:
    tree = ast.parse(path.read_text())
    return any(
        _is_checked(d)
        for node in ast.walk(tree)
        if isinstance(node, ast.FunctionDef)
        for d in node.decorator_list
    )


CHECKED_FILES = [path for path in FILES if _uses_checked(path)]


@pytest.mark.parametrize("path", CHECKED_FILES, ids=lambda p: str(p.relative_to(harness.CASES)))
def test_user_functions_are_checked_at_run_time(path: Path) -> None:
    """In a case file that uses ``@geotypes.checked``, every user function (not a verdict
    function) is decorated, so each call mypy checks against its annotations is checked
    at run time too (``test_runtime_agrees`` executes them)."""
    tree = ast.parse(path.read_text())
    functions = [
        node
        for node in ast.walk(tree)
        if isinstance(node, ast.FunctionDef)
        and not node.name.startswith(_VERDICT_PREFIXES)
        and not node.name.startswith("_")
        and not any(_is_overload(d) for d in node.decorator_list)  # the implementation is
    ]
    decorated = [f for f in functions if any(_is_checked(d) for d in f.decorator_list)]
    unchecked = [f.name for f in functions if f not in decorated]
    assert not unchecked, f"{path.name}: decorate with @geotypes.checked: {unchecked}"
