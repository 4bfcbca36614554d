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

import functools
import os
import re
import shutil
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.integration.tools import ROOT, SEED_MESSAGE, clean_env, mypy_config, run
from tests.steps import Steps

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


def new_project(directory: Path) -> Path:
    directory.mkdir()
    mypy_config(directory)
    write(directory / "frames.py", FRAMES.format(reference="e1"))
    write(directory / "motion.py", MOTION)
    return directory


# Each scenario below is a module-scoped series of steps (tests/steps.py), one test per
# step: a cold mypy or daemon run takes seconds, and a scenario of three in one test
# would print nothing for half a minute on a loaded 2-core machine.

#: The dependency's edits, in order: each step writes frames.py, then asks both runners.
EDITS = [("e1", []), ("e3", [BROKEN]), ("e1", [])]


@pytest.fixture(scope="module")
def edits(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Steps[list[str]]]:
    """After each edit of ``EDITS``, the daemon's diagnostics (step ``"<i> dmypy"``, which
    writes frames.py), then a mypy run's with one cache (step ``"<i> mypy"``)."""
    project = new_project(tmp_path_factory.mktemp("edits") / "project")
    daemon, cache = Daemon(project, clean_env()), project.parent / "mypy-cache"
    steps: Steps[list[str]] = Steps()

    def edit(reference: str) -> list[str]:
        write(project / "frames.py", FRAMES.format(reference=reference))
        return diagnostics(daemon.run())

    for index, (reference, _) in enumerate(EDITS):
        steps.add(f"{index} dmypy", functools.partial(edit, reference))
        steps.add(f"{index} mypy", lambda: diagnostics(mypy(project, daemon.env, cache)))
    try:
        yield steps
    finally:
        daemon.stop()


@pytest.mark.parametrize(
    ("index", "runner", "expected"),
    [
        (i, runner, expected)
        for i, (_, expected) in enumerate(EDITS)
        for runner in ("dmypy", "mypy")
    ],
    ids=[f"{i}-{ref}-{runner}" for i, (ref, _) in enumerate(EDITS) for runner in ("dmypy", "mypy")],
)
def test_daemon_follows_an_edit_of_a_dependency(
    edits: Steps[list[str]], index: int, runner: str, expected: list[str]
) -> None:
    """The daemon and a fresh mypy run say the same after each edit of frames.py."""
    assert edits[f"{index} {runner}"] == expected, f"{runner} after edit {index} of frames.py"


#: ``[tool.geotypes]`` bodies in order, and whether motion.py:11 is then reported.
SETTINGS = [("", False), ('unchecked = "error"', True), ('unchecked = "ignore"', False)]


@pytest.fixture(scope="module", params=["dmypy", "mypy"])
def settings(
    request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory
) -> Iterator[Steps[list[str]]]:
    """The diagnostics of the daemon (or of mypy with one cache) after each change of
    the settings of ``SETTINGS``: the daemon restarts, the cache is refreshed."""
    runner = request.param
    project = new_project(tmp_path_factory.mktemp(f"settings-{runner}") / "project")
    daemon, cache = Daemon(project, clean_env()), project.parent / "mypy-cache"
    steps: Steps[list[str]] = Steps()

    def change(body: str) -> list[str]:
        mypy_config(project, geotypes=body)
        return diagnostics(daemon.run() if runner == "dmypy" else mypy(project, daemon.env, cache))

    for index, (body, _) in enumerate(SETTINGS):
        steps.add(str(index), functools.partial(change, body))
    try:
        yield steps
    finally:
        daemon.stop()


@pytest.mark.parametrize(
    ("index", "reported"),
    [(index, reported) for index, (_, reported) in enumerate(SETTINGS)],
    ids=[
        f"{index}-{body.split()[-1] if body else 'default'}"
        for index, (body, _) in enumerate(SETTINGS)
    ],
)
def test_a_change_of_the_settings_is_noticed(
    settings: Steps[list[str]], index: int, reported: bool
) -> None:
    found = settings[str(index)]
    if not reported:
        assert found == [], found
        return
    assert len(found) == 1, found
    assert found[0].startswith(UNCHECKED_LINE), found
    assert found[0].endswith("[geo-unchecked]"), found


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


@pytest.fixture(scope="module", params=["dmypy", "mypy"])
def rules_edit(
    request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory
) -> Iterator[Steps[list[str]]]:
    """The diagnostics before and after an edit of the rules table's violation template,
    on a copy of the packages put first on PYTHONPATH."""
    runner = request.param
    base = tmp_path_factory.mktemp(f"rules-{runner}")
    project = new_project(base / "project")
    rules = packages_copy(base / "packages")
    env = clean_env(PYTHONPATH=str(base / "packages"))
    write(project / "frames.py", FRAMES.format(reference="e3"))
    daemon, cache = Daemon(project, env), base / "mypy-cache"

    def check() -> list[str]:
        return diagnostics(daemon.run() if runner == "dmypy" else mypy(project, env, cache))

    def edit_then_check() -> list[str]:
        write(rules, rules.read_text(encoding="utf-8").replace(TEMPLATE, EDITED))
        return check()

    steps: Steps[list[str]] = Steps()
    steps.add("before", check)
    steps.add("after", edit_then_check)
    try:
        yield steps
    finally:
        daemon.stop()


@pytest.mark.parametrize(
    ("step", "expected"),
    [("before", BROKEN), ("after", BROKEN.replace("must equal the", "must be the same as the"))],
    ids=["before", "after"],
)
def test_an_edit_of_the_rules_table_is_noticed(
    rules_edit: Steps[list[str]], step: str, expected: str
) -> None:
    assert rules_edit[step] == [expected]
