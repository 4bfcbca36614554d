"""mypy's cache and daemon: the same diagnostics however a project is checked.

A generated multi-module project (a module of relations, and modules of
operations on them, correct and broken) is checked cold, warm, incrementally
after an edit of the dependency, cold again after the edit, and by ``dmypy``
before and after the edit. Every way must print the same diagnostics, and
before the edit they must be the oracle's.
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests import oracle
from tests.reliability import expect
from tests.reliability.programs import (
    POOLS,
    LiteralProgram,
    Program,
    RandomChooser,
    Var,
    _mutate,
    numbers,
)
from tests.reliability.runner import Diagnostic, _static_disagreements, mypy_command, parse
from tests.steps import Steps

SEED = 7
KINDS = ("PositionCoord", "OrientationCoord", "PoseCoord", "TwistCoord", "Position", "ForceCoord")


def _base(relations: list[Var]) -> str:
    lines = [
        '"""The relations the other modules use (generated)."""',
        "",
        "from geotypes import *",
        "",
    ]
    for var in relations:
        args = ", ".join(
            [*map(repr, var.names), *([numbers(var.kind)] if var.kind.endswith("Coord") else [])]
        )
        lines.append(f"{var.ref} = {var.kind}({args})")
    return "\n".join(lines) + "\n"


def _relations(chooser: RandomChooser) -> list[Var]:
    found = []
    for index in range(14):
        kind = chooser.choice(KINDS)
        slots = oracle.SLOTS[kind]
        names = [chooser.choice(POOLS[expect.slot_category(kind, i)]) for i in range(len(slots))]
        if kind in oracle.PINNED:
            names[slots.index("coord_frame")] = names[slots.index("ref_orientation_frame")]
        found.append(Var(f"r{index}", kind, tuple(names), kind))
    return found


def project(seed: int) -> tuple[str, str, list[Program]]:
    """The base module before and after the edit, and the modules that use it."""
    chooser = RandomChooser(seed)
    relations = _relations(chooser)
    edited = [Var(v.ref, v.kind, _mutate(chooser, v.kind, v.names), v.shown) for v in relations]
    uses = []
    for index in range(3):
        use = LiteralProgram(f"rel_use{index}", RandomChooser(seed * 100 + index))
        use.emit("import rel_base")
        use.vars = [Var(f"rel_base.{v.ref}", v.kind, v.names, v.shown) for v in relations]
        for _ in range(12):
            use.operation()
        uses.append(use.finish())
    return _base(relations), _base(edited), uses


def write(path: Path, text: str) -> None:
    """Write a file and move its mtime on, so that no cache can miss the edit."""
    previous = path.stat().st_mtime if path.exists() else 0.0
    path.write_text(text, encoding="utf-8")
    later = max(previous + 2.0, path.stat().st_mtime)
    os.utime(path, (later, later))


Result = dict[str, list[Diagnostic]]


def _by_module(stdout: str) -> Result:
    found, strange = parse(stdout)
    assert not [line for line in strange if line != "Daemon started"], strange
    return {path.stem: sorted(diags) for path, diags in found.items()}


def _check(output: subprocess.CompletedProcess[str]) -> str:
    text = output.stdout + output.stderr
    assert output.returncode in (0, 1), text
    for marker in ("Traceback", "INTERNAL ERROR", "[geo-plugin]"):
        assert marker not in text, text
    return output.stdout


class Project:
    def __init__(self, root: Path, files: list[str]) -> None:
        self.root = root
        self.files = files
        self.env = {**os.environ, "MYPY_FORCE_COLOR": "0", "NO_COLOR": "1"}
        self.status = root / ".dmypy.json"

    def mypy(self, cache: Path) -> Result:
        done = subprocess.run(
            [*mypy_command(cache), *self.files],
            cwd=self.root,
            capture_output=True,
            text=True,
            env=self.env,
            timeout=300,
            check=False,
        )
        return _by_module(_check(done))

    def dmypy(self, *args: str) -> list[str]:
        return [sys.executable, "-m", "mypy.dmypy", "--status-file", str(self.status), *args]

    def daemon(self) -> Result:
        flags = mypy_command(self.root / "dcache")[3:]  # the same flags as mypy's
        done = subprocess.run(
            self.dmypy("run", "--timeout", "600", "--", *flags, *self.files),
            cwd=self.root,
            capture_output=True,
            text=True,
            env=self.env,
            timeout=300,
            check=False,
        )
        return _by_module(_check(done))

    def stop(self) -> None:
        if self.status.exists():
            subprocess.run(self.dmypy("stop"), cwd=self.root, env=self.env, timeout=60, check=False)
            if self.status.exists():
                subprocess.run(
                    self.dmypy("kill"), cwd=self.root, env=self.env, timeout=60, check=False
                )


@pytest.fixture(scope="module")
def checks(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Steps[Result]]:
    """The project checked every way, in order, one step per test (tests/steps.py): each
    cold run takes seconds, and all of them in one test printed nothing for a minute."""
    base = tmp_path_factory.mktemp("incremental")
    before, after, uses = project(SEED)
    root = base / "project"
    root.mkdir()
    write(root / "rel_base.py", before)
    for use in uses:
        write(root / f"{use.name}.py", use.source)
    proj = Project(root, ["rel_base.py", *(f"{use.name}.py" for use in uses)])

    def edit_then_mypy() -> Result:
        write(proj.root / "rel_base.py", after)
        return proj.mypy(base / "cache")

    steps: Steps[Result] = Steps()
    steps.add("cold", lambda: proj.mypy(base / "cache"))
    steps.add("warm", lambda: proj.mypy(base / "cache"))
    steps.add("daemon", proj.daemon)
    steps.add("incremental after the edit", edit_then_mypy)
    steps.add("cold after the edit", lambda: proj.mypy(base / "cache-after-edit"))
    steps.add("daemon after the edit", proj.daemon)
    try:
        yield steps
    finally:
        proj.stop()


def test_cold_is_the_oracles_verdict(checks: Steps[Result]) -> None:
    cold = checks["cold"]
    for use in project(SEED)[2]:
        problems = _static_disagreements(use, cold.get(use.name, []))
        assert not problems, (use.name, problems)
    assert sum(map(len, cold.values())) > 0, "the project should have broken calls"


def test_warm_agrees_with_cold(checks: Steps[Result]) -> None:
    assert checks["warm"] == checks["cold"], "warm run differs from the cold run"


def test_daemon_agrees_with_mypy(checks: Steps[Result]) -> None:
    assert checks["daemon"] == checks["cold"], "dmypy differs from mypy"


def test_incremental_after_an_edit_agrees_with_cold(checks: Steps[Result]) -> None:
    incremental = checks["incremental after the edit"]
    fresh = checks["cold after the edit"]
    assert incremental == fresh, "incremental run after the edit differs from a cold run"
    assert fresh != checks["cold"], "the edit of the dependency should change the diagnostics"


def test_daemon_after_an_edit_agrees_with_mypy(checks: Steps[Result]) -> None:
    assert checks["daemon after the edit"] == checks["cold after the edit"], (
        "dmypy after the edit differs from mypy"
    )
