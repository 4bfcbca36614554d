"""The documentation says what the code does."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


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


def _readme_snippets() -> list[str]:
    text = (ROOT / "README.md").read_text()
    return [block.split("```")[0] for block in text.split("```python\n")[1:]]


def test_readme_snippets_check_and_run(tmp_path: Path) -> None:
    """Every Python snippet of the README passes mypy and runs, but the mistake,
    which fails both with the same message."""
    import subprocess
    import sys

    snippets = _readme_snippets()
    assert len(snippets) >= 2
    for index, snippet in enumerate(snippets):
        path = tmp_path / f"snippet_{index}.py"
        path.write_text(snippet)
        checked = subprocess.run(
            [
                sys.executable,
                "-m",
                "mypy",
                "--config-file",
                str(ROOT / "pyproject.toml"),
                "--cache-dir",
                str(tmp_path / "cache"),
                str(path),
            ],
            capture_output=True,
            text=True,
            timeout=300,
            check=False,
        )
        ran = subprocess.run(
            [sys.executable, str(path)], capture_output=True, text=True, timeout=120, check=False
        )
        if "mistake" in snippet:
            assert checked.returncode == 1, checked.stdout
            message = checked.stdout.splitlines()[0].split(": error: ")[1].rsplit("  [", 1)[0]
            assert ran.returncode == 1, ran.stdout
            assert ran.stderr.strip().splitlines()[-1] == f"geotypes.SemanticError: {message}"
        else:
            assert checked.returncode == 0, checked.stdout
            assert ran.returncode == 0, ran.stderr
