"""The documentation says what the code does."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _quick_start_output() -> list[str]:
    """The lines the README shows for its first quick-start command."""
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## Quick start") :]
    blocks = section.split("```console\n")
    shown = blocks[2].split("```")[0]  # the block after the first command
    return [line for line in shown.splitlines() if line.strip()]


def test_readme_shows_what_mypy_prints(tmp_path: Path) -> None:
    """The quick start's mypy run prints the lines the README shows (a selection, then
    the summary line, equal), and rejects exactly the ``*_mistake.py`` examples."""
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
    printed = done.stdout.splitlines()
    *selection, summary = _quick_start_output()
    assert summary == printed[-1], done.stdout
    assert [line for line in selection if line not in printed] == [], done.stdout
    rejected = {line.split(":")[0] for line in printed[:-1] if ": error: " in line}
    mistakes = {f"examples/{path.name}" for path in (ROOT / "examples").glob("*_mistake.py")}
    assert rejected == mistakes, done.stdout
    assert f"in {len(mistakes)} files" in summary


#: The documents whose Python snippets are type-checked with the plugin and run.
DOCUMENTS = (
    "README.md",
    "docs/notes.md",
    "docs/accelerations-guide.md",
    "docs/roles.md",
    "docs/time-guide.md",
)

#: The line before a snippet that is an excerpt, not a program (it is neither checked
#: nor run; the document says why beside it).
EXCERPT = "<!-- an excerpt: not run -->"


def _snippets(document: str) -> list[tuple[str, str, str | None]]:
    """(id, snippet, the console block shown right after it, if any) of a document."""
    text = (ROOT / document).read_text()
    found = []
    blocks = text.split("```python\n")
    for index, block in enumerate(blocks[1:]):
        if blocks[index].rstrip().endswith(EXCERPT):
            continue
        snippet, after = block.split("```", 1)
        console = None
        rest = after.lstrip()
        if rest.startswith("```console\n$ mypy "):
            console = rest.split("```console\n", 1)[1].split("```", 1)[0]
        found.append((f"{document}:{index}", snippet, console))
    return found


SNIPPETS = [item for document in DOCUMENTS for item in _snippets(document)]


def test_the_documents_have_snippets() -> None:
    assert len(_snippets("README.md")) >= 5
    assert len(_snippets("docs/notes.md")) >= 3
    assert len(_snippets("docs/accelerations-guide.md")) >= 1
    assert len(_snippets("docs/roles.md")) >= 1
    assert len(_snippets("docs/time-guide.md")) >= 2


@pytest.fixture(scope="module")
def mypy_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("mypy-cache")


@pytest.mark.parametrize(
    ("snippet", "console"), [s[1:] for s in SNIPPETS], ids=[s[0] for s in SNIPPETS]
)
def test_snippet_checks_and_runs(
    snippet: str, console: str | None, tmp_path: Path, mypy_cache: Path
) -> None:
    """Every Python snippet passes mypy with the plugin and runs, but a mistake, which
    fails both with the same message (and mypy prints what the document shows)."""
    import subprocess
    import sys

    name = console.splitlines()[0].split()[-1] if console else "snippet.py"
    path = tmp_path / name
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
            name,
        ],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
        cwd=tmp_path,
    )
    ran = subprocess.run(
        [sys.executable, name],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
        cwd=tmp_path,
    )
    if "mistake" in snippet:
        assert checked.returncode == 1, checked.stdout
        message = checked.stdout.splitlines()[0].split(": error: ")[1].rsplit("  [", 1)[0]
        assert ran.returncode == 1, ran.stdout
        assert f"geotypes.SemanticError: {message}" in ran.stderr.splitlines(), ran.stderr
        if console is not None:
            shown = console.splitlines()[1:]
            assert checked.stdout.splitlines()[: len(shown)] == shown
    else:
        assert checked.returncode == 0, checked.stdout
        assert ran.returncode == 0, ran.stderr
