"""The examples say what they claim: correct ones check and run, mistakes are caught.

Every ``examples/*.py`` is either correct (mypy with the project's configuration
reports nothing, it runs to completion) or a mistake (``*_mistake.py``): the
offending line carries a trailing ``# expect: geo-<code>[, geo-<code> ...]``
comment listing, in order, the errors mypy reports there, and nothing else is
reported. Run, a mistake dies with the ``SemanticError`` of the first of them
(the runtime stops at the first broken constraint, the plugin reports each),
with the same text. basedpyright, reading the generated stubs, also rejects
each mistake on its marked line and accepts each correct example.

One mypy run and one basedpyright run cover all examples.
"""

from __future__ import annotations

import ast
import json
import os
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path
from typing import Any

import pytest

from tests.typecheck.harness import OUTPUT, Diagnostic
from tests.typing_pyright.runner import BASEDPYRIGHT, run_pyright

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((ROOT / "examples").glob("*.py"))
MISTAKES = [path for path in EXAMPLES if path.stem.endswith("_mistake")]
#: Modules the examples import (generated names modules): type-checked, not run alone.
MODULES = [path for path in EXAMPLES if path.stem.endswith("_names")]
CORRECT = [path for path in EXAMPLES if path not in MISTAKES and path not in MODULES]


_EXPECT = re.compile(r"#\s*expect:\s*(?P<codes>geo-[\w-]+(?:\s*,\s*geo-[\w-]+)*)\s*$")


def _ids(path: Path) -> str:
    return path.name


def expected(path: Path) -> dict[int, list[str]]:
    """The error codes marked on each line of ``path``, in the order written."""
    marks: dict[int, list[str]] = {}
    for number, text in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        match = _EXPECT.search(text)
        if match:
            marks[number] = [code.strip() for code in match["codes"].split(",")]
    return marks


def statement_lines(path: Path, line: int) -> range:
    """The lines of the innermost statement of ``path`` that contains ``line``."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    best: ast.stmt | None = None
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.stmt)
            and node.end_lineno is not None
            and node.lineno <= line <= node.end_lineno
            and (best is None or node.lineno >= best.lineno)
        ):
            best = node
    assert best is not None, f"{path.name}:{line} is in no statement"
    assert best.end_lineno is not None
    return range(best.lineno, best.end_lineno + 1)


# ------------------------------------------------------------------------ mypy


@pytest.fixture(scope="module")
def mypy_output(tmp_path_factory: pytest.TempPathFactory) -> dict[str, list[Diagnostic]]:
    """mypy's diagnostics per example (by file name), from one run over all of them."""
    cache = tmp_path_factory.mktemp("mypy_cache")
    command = [
        sys.executable,
        "-m",
        "mypy",
        "--config-file",
        "pyproject.toml",
        "--cache-dir",
        str(cache),
        "--no-error-summary",
        "--show-error-codes",
        "--hide-error-context",
        "--no-pretty",
        *(str(path.relative_to(ROOT)) for path in EXAMPLES),
    ]
    env = {**os.environ, "MYPY_FORCE_COLOR": "0", "NO_COLOR": "1"}
    done = subprocess.run(
        command, cwd=ROOT, capture_output=True, text=True, env=env, check=False, timeout=300
    )
    if done.returncode not in (0, 1) or "Traceback" in done.stdout + done.stderr:
        raise AssertionError(f"mypy crashed:\n{done.stdout}\n{done.stderr}")
    result: dict[str, list[Diagnostic]] = {path.name: [] for path in EXAMPLES}
    for text in done.stdout.splitlines():
        match = OUTPUT.match(text)
        assert match is not None, f"unexpected mypy output: {text!r}"
        result.setdefault(Path(match["path"]).name, []).append(
            Diagnostic(int(match["line"]), match["severity"], match["message"], match["code"])
        )
    return result


def test_there_are_examples() -> None:
    assert CORRECT
    assert MISTAKES
    for path in MISTAKES:
        assert (path.parent / f"{path.stem.removesuffix('_mistake')}.py").exists(), path.name


@pytest.mark.parametrize("path", [*CORRECT, *MODULES], ids=_ids)
def test_mypy_accepts_correct_example(path: Path, mypy_output: dict[str, list[Diagnostic]]) -> None:
    assert not expected(path), f"{path.name} is not a mistake but marks an expected error"
    assert mypy_output[path.name] == []


@pytest.mark.parametrize("path", MISTAKES, ids=_ids)
def test_mypy_reports_exactly_the_marked_errors(
    path: Path, mypy_output: dict[str, list[Diagnostic]]
) -> None:
    marks = expected(path)
    assert len(marks) == 1, f"{path.name}: mark exactly one line (the run stops there)"
    got: dict[int, list[str | None]] = {}
    for diag in mypy_output[path.name]:
        if diag.severity == "error":
            got.setdefault(diag.line, []).append(diag.code)
        else:  # notes (hints) belong to an error on their line
            assert diag.line in marks, f"{path.name}: stray note {diag}"
    assert got == marks, "\n".join(map(str, mypy_output[path.name]))


# --------------------------------------------------------------------- runtime

#: Runs an example as __main__ and reports how it ended, as JSON on the last line.
_RUNNER = textwrap.dedent(
    """
    import json, runpy, sys, traceback
    from pathlib import Path
    from geotypes import SemanticError
    path = Path(sys.argv[1]).resolve()
    sys.path.insert(0, str(path.parent))  # as `python examples/NAME.py` does
    try:
        runpy.run_path(str(path), run_name="__main__")
    except SemanticError as error:
        lines = [f.lineno for f in traceback.extract_tb(error.__traceback__)
                 if Path(f.filename).resolve() == path]
        print(json.dumps({"message": str(error), "code": error.code, "line": lines[-1]}))
        sys.exit(3)
    """
)


def _run(path: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-c", _RUNNER, str(path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
        timeout=60,
    )


@pytest.mark.parametrize("path", CORRECT, ids=_ids)
def test_correct_example_runs(path: Path) -> None:
    done = _run(path)
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.strip(), f"{path.name} prints nothing"


@pytest.mark.parametrize("path", MISTAKES, ids=_ids)
def test_mistake_raises_what_mypy_reports(
    path: Path, mypy_output: dict[str, list[Diagnostic]]
) -> None:
    done = _run(path)
    assert done.returncode == 3, f"no SemanticError:\n{done.stdout}{done.stderr}"
    raised: dict[str, Any] = json.loads(done.stdout.splitlines()[-1])
    (line,) = expected(path)
    assert raised["line"] in statement_lines(path, line), raised
    errors = [d for d in mypy_output[path.name] if d.line == line and d.severity == "error"]
    assert errors, f"mypy reports nothing on {path.name}:{line}"
    assert (raised["message"], raised["code"]) == (errors[0].message, errors[0].code)


# ---------------------------------------------------------------- basedpyright


@pytest.fixture(scope="module")
def pyright_errors(tmp_path_factory: pytest.TempPathFactory) -> dict[str, set[int]]:
    """The lines basedpyright reports an error on, per example, from one run.

    The examples are checked in a scratch project that reads the source tree's
    generated stubs (as its ``stubPath``), so an installed copy cannot shadow them.
    """
    if BASEDPYRIGHT is None:
        pytest.skip("basedpyright is not installed (pip install 'geotypes-rigid[test]')")
    directory = tmp_path_factory.mktemp("pyright_examples")
    for path in EXAMPLES:
        shutil.copy(path, directory / path.name)
    diagnostics = run_pyright(directory)
    lines: dict[str, set[int]] = {path.name: set() for path in EXAMPLES}
    for diag in diagnostics:
        if diag["severity"] == "error":
            name = Path(diag["file"]).name
            lines.setdefault(name, set()).add(diag["range"]["start"]["line"] + 1)
    return lines


@pytest.mark.parametrize("path", [*CORRECT, *MODULES], ids=_ids)
def test_pyright_accepts_correct_example(path: Path, pyright_errors: dict[str, set[int]]) -> None:
    assert pyright_errors[path.name] == set()


@pytest.mark.parametrize("path", MISTAKES, ids=_ids)
def test_pyright_rejects_mistake_on_marked_line(
    path: Path, pyright_errors: dict[str, set[int]]
) -> None:
    (line,) = expected(path)
    assert line in pyright_errors[path.name], sorted(pyright_errors[path.name])
