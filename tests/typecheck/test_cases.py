"""Type-check every case file with the plugin and compare with its expectations."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.typecheck import harness

FILES = harness.case_files()


@pytest.fixture(scope="module")
def diagnostics(tmp_path_factory: pytest.TempPathFactory) -> dict[Path, list[harness.Diagnostic]]:
    return harness.run_mypy(FILES, cache_dir=tmp_path_factory.mktemp("mypy-cache"))


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(harness.CASES)))
def test_case(path: Path, diagnostics: dict[Path, list[harness.Diagnostic]]) -> None:
    difference = harness.compare(path, diagnostics[path.resolve()])
    assert difference is None, difference


def test_every_operation_has_a_case() -> None:
    from geotypes.rules import OPERATIONS
    from tests.typecheck.make_cases import snake

    names = {p.stem for p in (harness.CASES / "generated").glob("*.py")}
    missing = [
        op.label for op in OPERATIONS.values() if f"{snake(op.owner)}__{op.name}" not in names
    ]
    assert not missing


def test_generated_cases_are_current() -> None:
    from tests.typecheck import make_cases

    assert make_cases.main(["--check"]) == 0, "run python tests/typecheck/make_cases.py"
