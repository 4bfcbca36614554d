"""The time documentation says what the code does.

docs/time.md is the contract, copied (tests/test_design_copies.py compares it); every
Python snippet of docs/time-guide.md (the README's "Time" section) passes mypy with the
plugin and runs; each refusal code has its error class, and the fields the table lists."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from geotypes import rules
from geotypes.graph import _time_errors

ROOT = Path(__file__).resolve().parent.parent.parent
GUIDE = ROOT / "docs" / "time-guide.md"


def test_every_code_has_its_class_and_fields() -> None:
    classes = {cls.time_code: cls for cls in _time_errors.TimeError.__subclasses__()}
    assert set(classes) == {c.name for c in rules.TIME_CODES} == set(rules.TIME_FIELDS)
    assert set(rules.TIME_MESSAGES) == set(classes)
    for code, cls in classes.items():
        error = cls("message", operation="op")
        assert error.code == code
        for name in rules.TIME_FIELDS[code]:
            assert hasattr(error, name), (code, name)


SNIPPETS = [block.split("```")[0] for block in GUIDE.read_text().split("```python\n")[1:]]


def test_the_guide_has_snippets() -> None:
    assert len(SNIPPETS) >= 2


@pytest.fixture(scope="module")
def mypy_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("mypy-cache")


@pytest.mark.parametrize("snippet", SNIPPETS, ids=[f"snippet-{i}" for i in range(len(SNIPPETS))])
def test_the_guide_snippet_checks_and_runs(snippet: str, tmp_path: Path, mypy_cache: Path) -> None:
    """One test per snippet (one cache): each is a mypy run, and progress shows."""
    path = tmp_path / "snippet.py"
    path.write_text(snippet)
    checked = subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy",
            "--config-file",
            str(ROOT / "pyproject.toml"),
            "--cache-dir",
            str(mypy_cache),
            str(path),
        ],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert checked.returncode == 0, checked.stdout + checked.stderr
    ran = subprocess.run(
        [sys.executable, str(path)], capture_output=True, text=True, timeout=120, check=False
    )
    assert ran.returncode == 0, ran.stderr
