"""The documentation says what the code does."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
CONTRACT = ROOT.parent / "shared" / "design" / "semantics.md"


def test_contract_copy_is_current() -> None:
    """docs/semantics.md is the team's contract, copied for readers of the repository."""
    if not CONTRACT.exists():
        pytest.skip("the shared design folder is not beside this checkout")
    assert (ROOT / "docs" / "semantics.md").read_text() == CONTRACT.read_text()


def _quick_start_output() -> set[str]:
    """The lines the README shows for its first quick-start command."""
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## Quick start") :]
    blocks = section.split("```console\n")
    shown = blocks[2].split("```")[0]  # the block after the first command
    return {line for line in shown.splitlines() if line.strip()}


def test_readme_shows_what_mypy_prints(tmp_path: Path) -> None:
    """The quick start's mypy run prints exactly the lines the README shows."""
    import subprocess
    import sys

    done = subprocess.run(
        [sys.executable, "-m", "mypy", "--cache-dir", str(tmp_path), "examples"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert done.returncode == 1, done.stdout + done.stderr
    assert set(done.stdout.splitlines()) == _quick_start_output(), done.stdout
