"""Shared helpers for the tests that drive real tools: finding them, running them bounded.

Every tool is looked for beside the running interpreter first (the venv the tests
run in), then on PATH. A missing tool skips its test with the package to install;
under CI (``CI=true``) a missing tool fails instead, since the test extra installs
them all.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
BIN = Path(sys.executable).parent

#: The seed's mistake and its correction (examples/), and the message mypy prints.
MISTAKE = EXAMPLES / "change_point_mistake.py"
CORRECT = EXAMPLES / "change_point.py"
SEED_MESSAGE = (
    "PositionCoord.change_point: the reference point of the argument must equal the point"
    ' of the subject (expected "e1", given "e3")'
)


def in_ci() -> bool:
    return os.environ.get("CI", "").lower() in ("1", "true", "yes")


def missing(what: str, package: str) -> None:
    """Skip (fail in CI) for want of a tool."""
    message = f"{what} is not installed (pip install {package}; it is in geotypes-rigid[test])"
    if in_ci():
        pytest.fail(message)
    pytest.skip(message)


def executable(name: str, package: str) -> str:
    """A console script of the test environment, or skip."""
    found = shutil.which(name, path=str(BIN)) or shutil.which(name)
    if found is None:
        missing(name, package)
    assert found is not None
    return found


def module_available(module: str, package: str) -> None:
    """Skip (fail in CI) unless ``python -m module`` can run here."""
    import importlib.util

    if importlib.util.find_spec(module) is None:
        missing(f"the module {module}", package)


def clean_env(**extra: str) -> dict[str, str]:
    """The environment for a tool: no colours, no user git or mypy configuration."""
    env = {
        key: value
        for key, value in os.environ.items()
        if not key.startswith(("MYPY", "PYTHONPATH", "GIT_", "PRE_COMMIT", "VIRTUAL_ENV"))
    }
    env.update({"NO_COLOR": "1", "MYPY_FORCE_COLOR": "0", "TERM": "dumb", "PYTHONUTF8": "1"})
    env.update(extra)
    return env


def run(
    command: Sequence[str | Path],
    *,
    cwd: Path,
    timeout: float,
    env: dict[str, str] | None = None,
    check: bool = False,
) -> subprocess.CompletedProcess[str]:
    """Run a command to the end (bounded by ``timeout``), capturing its output."""
    done = subprocess.run(
        [str(part) for part in command],
        cwd=cwd,
        env=env if env is not None else clean_env(),
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
        stdin=subprocess.DEVNULL,
    )
    if check and done.returncode != 0:
        raise AssertionError(
            f"{' '.join(map(str, command))} exited {done.returncode}:\n{done.stdout}\n{done.stderr}"
        )
    return done


def mypy_config(directory: Path, *, geotypes: str = "") -> Path:
    """A user's pyproject.toml enabling the plugin (plus a ``[tool.geotypes]`` body)."""
    text = '[tool.mypy]\nplugins = ["geotypes_mypy"]\nstrict = true\n'
    if geotypes:
        text += f"\n[tool.geotypes]\n{geotypes}\n"
    path = directory / "pyproject.toml"
    path.write_text(text, encoding="utf-8")
    return path
