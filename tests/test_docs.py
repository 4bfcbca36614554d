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
