"""mypy's daemon (``dmypy run``, what editors use) says what ``mypy`` says, edit after edit.

A two-module project: ``frames.py`` makes a position, ``motion.py`` changes a
point with it. Editing ``frames.py`` so that the call in ``motion.py`` breaks a
constraint must make the daemon report it in ``motion.py``, and mending it must
clear it, exactly as a fresh ``mypy`` run does.

The daemon also restarts when what the plugin checks with changes: an edit of
the rules table (made here on a copy of the packages, put first on PYTHONPATH)
and an edit of ``[tool.geotypes]``. mypy's daemon restarts when a plugin
module's ``__version__`` or file hash changes; ``geotypes_mypy.__version__``
carries a fingerprint of both packages' sources and of the settings.
"""

from __future__ import annotations

import os
import re
import shutil
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.integration.tools import ROOT, SEED_MESSAGE, clean_env, mypy_config, run

DIAGNOSTIC = re.compile(r"^[^:\s]+:\d+(?::\d+)?: (?:error|note): ")

FRAMES = """\
from geotypes import PositionCoord

# The position of e2|C w.r.t. {reference}|C, in [r].
offset = PositionCoord("e2", "C", "{reference}", "C", "r", [0.5, 0.0, 0.0])
"""

MOTION = """\
from geotypes import PositionCoord

from frames import offset

start = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
moved = start.change_point(offset)


def later(name: str) -> None:
    other = PositionCoord("e2", "C", name, "C", "r", [0.5, 0.0, 0.0])
    start.change_point(other)
"""

BROKEN = f"motion.py:6: error: {SEED_MESSAGE}  [geo-point]"
UNCHECKED_LINE = "motion.py:11: error: "


def diagnostics(output: str) -> list[str]:
    return sorted(line for line in output.splitlines() if DIAGNOSTIC.match(line))


class Daemon:
    """One ``dmypy`` daemon for a project directory, stopped at the end."""

    def __init__(self, project: Path, env: dict[str, str]) -> None:
        self.project = project
        self.env = env
        self.status = project / ".dmypy.json"

    def command(self, *args: str) -> list[str]:
        return [sys.executable, "-m", "mypy.dmypy", "--status-file", str(self.status), *args]

    def run(self) -> str:
        # --timeout: a daemon left behind by a killed test stops by itself.
        done = run(
            self.command("run", "--timeout", "600", "--", "frames.py", "motion.py"),
            cwd=self.project,
            timeout=300,
            env=self.env,
        )
        assert done.returncode in (0, 1), f"dmypy failed:\n{done.stdout}\n{done.stderr}"
        assert "Traceback" not in done.stdout + done.stderr, done.stdout + done.stderr
        return done.stdout

    def stop(self) -> None:
        if not self.status.exists():
            return
        stopped = run(self.command("stop"), cwd=self.project, timeout=60, env=self.env)
        if stopped.returncode != 0 and self.status.exists():
            run(self.command("kill"), cwd=self.project, timeout=60, env=self.env)


def mypy(project: Path, env: dict[str, str], cache: Path) -> str:
    done = run(
        [sys.executable, "-m", "mypy", "--cache-dir", str(cache), "frames.py", "motion.py"],
        cwd=project,
        timeout=300,
        env=env,
    )
    assert done.returncode in (0, 1), f"mypy failed:\n{done.stdout}\n{done.stderr}"
    return done.stdout


def write(path: Path, text: str) -> None:
    """Write a file and move its mtime on, so that no watcher can miss the edit."""
    previous = path.stat().st_mtime if path.exists() else 0.0
    path.write_text(text, encoding="utf-8")
    later = max(previous + 2.0, path.stat().st_mtime)
    os.utime(path, (later, later))


@pytest.fixture
def project(tmp_path: Path) -> Path:
    directory = tmp_path / "project"
    directory.mkdir()
    mypy_config(directory)
    write(directory / "frames.py", FRAMES.format(reference="e1"))
    write(directory / "motion.py", MOTION)
    return directory


@pytest.fixture
def daemon(project: Path) -> Iterator[Daemon]:
    running = Daemon(project, clean_env())
    yield running
    running.stop()


def test_daemon_follows_an_edit_of_a_dependency(project: Path, daemon: Daemon) -> None:
    cache = project.parent / "mypy-cache"
    steps = [("e1", []), ("e3", [BROKEN]), ("e1", [])]
    for reference, expected in steps:
        write(project / "frames.py", FRAMES.format(reference=reference))
        from_daemon = diagnostics(daemon.run())
        from_mypy = diagnostics(mypy(project, daemon.env, cache))
        assert from_daemon == from_mypy, f"after frames.py names {reference}"
        assert from_daemon == expected, f"after frames.py names {reference}"


def test_daemon_restarts_when_the_settings_change(project: Path, daemon: Daemon) -> None:
    assert diagnostics(daemon.run()) == []
    mypy_config(project, geotypes='unchecked = "error"')
    found = diagnostics(daemon.run())
    assert len(found) == 1, found
    assert found[0].startswith(UNCHECKED_LINE), found
    assert found[0].endswith("[geo-unchecked]"), found
    mypy_config(project, geotypes='unchecked = "ignore"')
    assert diagnostics(daemon.run()) == []


def test_mypy_cache_refreshes_when_the_settings_change(project: Path) -> None:
    env, cache = clean_env(), project.parent / "mypy-cache"
    assert diagnostics(mypy(project, env, cache)) == []
    mypy_config(project, geotypes='unchecked = "error"')
    found = diagnostics(mypy(project, env, cache))
    assert [line.endswith("[geo-unchecked]") for line in found] == [True], found
    mypy_config(project, geotypes='unchecked = "ignore"')
    assert diagnostics(mypy(project, env, cache)) == []


#: An edit of the rules table's violation template (the copy's, not the project's).
TEMPLATE = "{operation}: the {given} must equal the {expected} (expected"
EDITED = "{operation}: the {given} must be the same as the {expected} (expected"


def packages_copy(destination: Path) -> Path:
    """A copy of the runtime, the plugin and the stubs, importable before the installed ones."""
    for source in (ROOT / "src" / "geotypes", ROOT / "src" / "geotypes_mypy"):
        shutil.copytree(source, destination / source.name, ignore=shutil.ignore_patterns("*.pyc"))
    shutil.copytree(ROOT / "stubs" / "geotypes-stubs", destination / "geotypes-stubs")
    rules = destination / "geotypes" / "rules.py"
    assert TEMPLATE in rules.read_text(encoding="utf-8"), "the violation template has changed"
    return rules


@pytest.mark.parametrize("runner", ["dmypy", "mypy"])
def test_an_edit_of_the_rules_table_is_noticed(project: Path, runner: str) -> None:
    rules = packages_copy(project.parent / "packages")
    env = clean_env(PYTHONPATH=str(project.parent / "packages"))
    write(project / "frames.py", FRAMES.format(reference="e3"))
    daemon = Daemon(project, env)
    cache = project.parent / "mypy-cache"

    def check() -> list[str]:
        return diagnostics(daemon.run() if runner == "dmypy" else mypy(project, env, cache))

    try:
        assert check() == [BROKEN]
        write(rules, rules.read_text(encoding="utf-8").replace(TEMPLATE, EDITED))
        assert check() == [BROKEN.replace("must equal the", "must be the same as the")]
    finally:
        daemon.stop()
