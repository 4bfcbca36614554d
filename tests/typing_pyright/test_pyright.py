"""basedpyright, reading the generated stubs, catches every broken constraint.

The case files come from the rules table (see ``cases.py``) and are checked in one
basedpyright run against the source tree's ``stubs/geotypes-stubs`` (copied as a
``stubPath`` so that an installed copy cannot shadow it).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from .cases import Case, write_cases
from .runner import BASEDPYRIGHT, run_pyright

pytestmark = pytest.mark.skipif(
    BASEDPYRIGHT is None,
    reason="basedpyright is not installed (pip install 'geotypes-rigid[test]')",
)

#: Rules under which an argument of the wrong names is reported.
ARGUMENT_RULES = {"reportArgumentType", "reportCallIssue"}

EXTRA_CASES = """\
from geotypes import OrientationCoord, PositionCoord


def plain(name: str) -> None:
    subject = PositionCoord(name, "C", "f", "D", "r", [0.0, 0.0, 0.0])
    reveal_type(subject)
    other = PositionCoord(name, name, name, name, name, [0.0, 0.0, 0.0])
    _ = subject.compose(other)
    literal = PositionCoord("f", "D", "g", "E", "r", [0.0, 0.0, 0.0])
    _ = subject.compose(literal)
    _ = literal.inverse().compose(subject)


pinned = OrientationCoord("a", "C", "b", "D", "c", [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]])
reveal_type(pinned)
"""


@pytest.fixture(scope="module")
def checked(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict[str, list[Case]], Any]:
    directory = tmp_path_factory.mktemp("pyright_cases")
    cases = write_cases(directory)
    (directory / "case_extra.py").write_text(EXTRA_CASES, encoding="utf-8")
    by_line: dict[tuple[str, int], list[dict[str, Any]]] = {}
    for diag in run_pyright(directory):
        key = (Path(diag["file"]).name, diag["range"]["start"]["line"] + 1)
        by_line.setdefault(key, []).append(diag)
    return cases, by_line


def test_cases_generated(checked: Any) -> None:
    cases, _ = checked
    assert sum(len(c) for c in cases.values()) > 100


def test_correct_calls_pass_and_reveal_the_table_result(checked: Any) -> None:
    cases, by_line = checked
    problems = []
    for name, file_cases in cases.items():
        errors = [
            (line, d["message"].splitlines()[0])
            for (file, line), diags in by_line.items()
            for d in diags
            if file == name and d["severity"] == "error"
        ]
        broken_lines = {c.line for c in file_cases if c.broken}
        problems += [
            f"{name}:{line}: unexpected error {m}" for line, m in errors if line not in broken_lines
        ]
        for case in file_cases:
            if case.broken:
                continue
            reveals = [d["message"] for d in by_line.get((name, case.line + 1), [])]
            if case.reveal is None or not any(r.endswith(f'is "{case.reveal}"') for r in reveals):
                problems.append(f"{case.label}: revealed {reveals}, expected {case.reveal}")
    assert not problems, "\n".join(problems)


def test_broken_constraints_are_errors_on_the_call(checked: Any) -> None:
    cases, by_line = checked
    missed = []
    for name, file_cases in cases.items():
        for case in file_cases:
            if not case.broken:
                continue
            diags = by_line.get((name, case.line), [])
            if not any(d["severity"] == "error" and d.get("rule") in ARGUMENT_RULES for d in diags):
                missed.append(f"{name}:{case.line}: {case.label}")
    assert not missed, "basedpyright missed:\n" + "\n".join(missed)


def test_plain_str_names_and_pinned_construction(checked: Any) -> None:
    """Plain str names fall back to Any slots, which combine with literal-named relations;
    a pinned mismatch is not caught at construction."""
    _, by_line = checked
    extra = {line: diags for (file, line), diags in by_line.items() if file == "case_extra.py"}
    assert not [d for diags in extra.values() for d in diags if d["severity"] == "error"]
    messages = [d["message"] for diags in extra.values() for d in diags]
    assert any("PositionCoord[Any, Any, Any, Any, Any]" in m for m in messages), messages
    # pyright joins the two names of the pinned TypeVar into a union: no error here,
    # but the union then mismatches any single name in later operations.
    assert any("Literal['b', 'c']" in m for m in messages), messages
