"""docs/ holds copies of the team's contracts; each equals the design folder's.

The design folder (``shared/design``) sits beside the team's checkout (or beside its
worktrees' folder; a clone of that checkout elsewhere on the machine finds it through
its origin), never in a user's clone: there this module is not
collected at all (``tests/conftest.py``), rather than skipped. Under CI (``CI=true``) it
always runs, and a missing folder fails.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MISSING = "CI needs the shared design folder beside the clone or the checkout it was cloned from"
COPIES = ("semantics.md", "graph.md", "time.md", "dynamics.md")


def _origin() -> Path | None:
    """The checkout this one was cloned from, when it is a folder on this machine
    (``git clone -q /work/main "$(mktemp -d)"``), else None."""
    try:
        done = subprocess.run(
            ["git", "-C", str(ROOT), "config", "--get", "remote.origin.url"],
            capture_output=True,
            text=True,
            timeout=30,
            check=False,
        )
    except OSError:  # no git
        return None
    url = done.stdout.strip().removeprefix("file://")
    origin = Path(url)
    return origin.resolve() if url and origin.is_absolute() and origin.is_dir() else None


def design_folder() -> Path | None:
    """``shared/design`` beside the checkout or beside the folder of its worktrees, or
    the same beside the local checkout it was cloned from."""
    places = [ROOT]
    origin = _origin()
    if origin is not None:
        places.append(origin)
    found = [q / "shared" / "design" for p in places for q in (p.parent, p.parent.parent)]
    return next((p for p in found if (p / "semantics.md").exists()), None)


def test_the_design_folder_is_there() -> None:
    assert design_folder() is not None, MISSING


@pytest.mark.parametrize("name", COPIES)
def test_docs_copy_is_current(name: str) -> None:
    folder = design_folder()
    assert folder is not None, MISSING
    assert (ROOT / "docs" / name).read_text() == (folder / name).read_text(), (
        f"docs/{name} differs from {folder / name}: copy it"
    )
