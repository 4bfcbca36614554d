"""docs/ holds copies of the team's contracts; each equals the design folder's.

The design folder (``shared/design``) sits beside a clone of the team's checkout (or
beside its worktrees' folder), never in a user's clone: there this module is not
collected at all (``tests/conftest.py``), rather than skipped. Under CI (``CI=true``) it
always runs, and a missing folder fails.
"""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
COPIES = ("semantics.md", "graph.md", "time.md", "dynamics.md")


def design_folder() -> Path | None:
    """``shared/design`` beside the checkout, or beside the folder of its worktrees."""
    found = [p / "shared" / "design" for p in (ROOT.parent, ROOT.parent.parent)]
    return next((p for p in found if (p / "semantics.md").exists()), None)


def test_the_design_folder_is_there() -> None:
    assert design_folder() is not None, "CI needs the shared design folder beside the clone"


@pytest.mark.parametrize("name", COPIES)
def test_docs_copy_is_current(name: str) -> None:
    folder = design_folder()
    assert folder is not None, "CI needs the shared design folder beside the clone"
    assert (ROOT / "docs" / name).read_text() == (folder / name).read_text(), (
        f"docs/{name} differs from {folder / name}: copy it"
    )
