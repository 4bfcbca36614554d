"""Run generated programs: mypy with the plugin over a batch, then each program itself.

``check_batch`` writes a batch of programs to a directory, type-checks them in
one mypy run (mypy's start-up is the cost), executes the literal ones, and
returns every crash and every disagreement between the static verdict, the
runtime verdict and the oracle, each with the program's name and line.
"""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys
import traceback
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from tests.reliability.programs import Line, Program
from tests.typecheck.harness import CONFIG, OUTPUT, Diagnostic


@dataclass
class Outcome:
    """The figures of a campaign and what went wrong."""

    programs: int = 0
    operations: int = 0
    mypy_runs: int = 0
    crashes: list[str] = field(default_factory=list)
    disagreements: list[str] = field(default_factory=list)

    def add(self, other: Outcome) -> None:
        self.programs += other.programs
        self.operations += other.operations
        self.mypy_runs += other.mypy_runs
        self.crashes += other.crashes
        self.disagreements += other.disagreements

    def summary(self) -> str:
        return (
            f"programs: {self.programs}, operations: {self.operations}, "
            f"mypy runs: {self.mypy_runs}, crashes: {len(self.crashes)}, "
            f"disagreements: {len(self.disagreements)}"
        )


def mypy_command(cache_dir: Path, *extra: str) -> list[str]:
    return [
        sys.executable,
        "-m",
        "mypy",
        "--config-file",
        str(CONFIG),
        "--cache-dir",
        str(cache_dir),
        "--no-error-summary",
        "--show-error-codes",
        "--hide-error-context",
        "--no-pretty",
        "--show-absolute-path",
        *extra,
    ]


def crash_of(returncode: int, stdout: str, stderr: str) -> str | None:
    """Why a mypy run counts as a crash (internal error, traceback, geo-plugin), or None."""
    text = stdout + stderr
    if returncode not in (0, 1):
        return f"mypy exit status {returncode}:\n{text[-4000:]}"
    for marker in ("Traceback", "INTERNAL ERROR", "internal error", "[geo-plugin]"):
        if marker in text:
            start = text.find(marker)
            return f"{marker!r} in mypy output:\n{text[max(0, start - 2000) : start + 2000]}"
    return None


#: mypy 1.x's note pointing at a callee's definition in the stubs (no line number
#: there): a reference beside an error reported on the program's own line.
DEFINED_HERE = re.compile(r'^[^:]+\.pyi: note: ".+" of ".+" defined here$')


def parse(stdout: str) -> tuple[dict[Path, list[Diagnostic]], list[str]]:
    """Diagnostics per file, and any output line that is not a diagnostic."""
    found: dict[Path, list[Diagnostic]] = {}
    strange: list[str] = []
    for text in stdout.splitlines():
        match = OUTPUT.match(text)
        if match is None:
            if not DEFINED_HERE.match(text):
                strange.append(text)
            continue
        found.setdefault(Path(match["path"]).resolve(), []).append(
            Diagnostic(int(match["line"]), match["severity"], match["message"], match["code"])
        )
    return found, strange


def run_mypy(
    paths: Sequence[Path], cache_dir: Path, *extra: str, cwd: Path | None = None
) -> tuple[dict[Path, list[Diagnostic]], str | None]:
    command = [*mypy_command(cache_dir, *extra), *map(str, paths)]
    env = {**os.environ, "MYPY_FORCE_COLOR": "0", "NO_COLOR": "1"}
    done = subprocess.run(command, capture_output=True, text=True, env=env, check=False, cwd=cwd)
    crash = crash_of(done.returncode, done.stdout, done.stderr)
    found, strange = parse(done.stdout)
    if crash is None and strange:
        crash = "unexpected mypy output:\n" + "\n".join(strange[:20])
    return found, crash


# --------------------------------------------------------------------------
# Execution.
# --------------------------------------------------------------------------

Failure = tuple[int, str, str, tuple[str, ...]]


def execute(path: Path) -> tuple[list[Failure], dict[str, object], str | None]:
    """Run a program; its recorded SemanticErrors, its globals, and any other exception."""
    spec = importlib.util.spec_from_file_location(f"geotypes_generated_{path.stem}", path)
    assert spec is not None
    assert spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    error = None
    try:
        spec.loader.exec_module(module)
    except BaseException as raised:  # any escape is a finding, reported with the program
        error = "".join(traceback.format_exception(raised))
    namespace = vars(module)
    failures: list[Failure] = list(namespace.get("FAILED", []))
    return failures, namespace, error


# --------------------------------------------------------------------------
# Comparison.
# --------------------------------------------------------------------------


def _static_disagreements(program: Program, got: list[Diagnostic]) -> list[str]:
    problems: list[str] = []
    by_line: dict[int, list[Diagnostic]] = {}
    for diagnostic in got:
        by_line.setdefault(diagnostic.line, []).append(diagnostic)
    for number in sorted(set(by_line) | set(program.lines)):
        line = program.lines.get(number, Line())
        here = by_line.get(number, [])
        errors = sorted((d.code or "", d.message) for d in here if d.severity == "error")
        notes = sorted(d.message for d in here if d.severity == "note")
        if line.loose:
            # mypy's own generic check: arg-type or misc, and call-overload only where the
            # generator expects it (an overloaded method: integrate's forms)
            allowed = {"arg-type", "misc", *(m.code for m in line.static)}
            wrong = [e for e in errors if e[0] not in allowed]
            if bool(line.static) != bool(errors) or wrong:
                problems.append(
                    f"line {number}: a stored callable: expected "
                    f"{sorted(allowed) if line.static else 'no error'}, mypy printed {errors}"
                )
            continue
        want_errors = sorted((m.code, m.text) for m in line.static)
        want_notes = sorted([*line.notes, *([line.reveal] if line.reveal else [])])
        if errors != want_errors or notes != want_notes:
            problems.append(
                f"line {number}: mypy printed errors {errors} notes {notes}; "
                f"the oracle expects errors {want_errors} notes {want_notes}"
            )
    return problems


def _runtime_disagreements(
    program: Program, failures: list[Failure], namespace: dict[str, object]
) -> list[str]:
    problems: list[str] = []
    raised: dict[int, Failure] = {}
    for failure in failures:
        if failure[0] in raised:
            problems.append(f"line {failure[0]}: raised twice at run time")
        raised[failure[0]] = failure
    for number in sorted(set(raised) | {n for n, line in program.lines.items() if line.runtime}):
        line = program.lines.get(number, Line())
        allowed = {(m.code, m.text) for m in line.runtime}
        if number not in raised:
            problems.append(f"line {number}: the oracle expects one of {sorted(allowed)}, no error")
            continue
        _, code, message, notes = raised[number]
        if (code, message) not in allowed:
            problems.append(
                f"line {number}: the runtime raised [{code}] {message!r}; "
                f"the oracle expects one of {sorted(allowed)}"
            )
        elif (
            not line.loose
            and sys.version_info >= (3, 11)
            and sorted(notes)
            != sorted(
                want_notes := line.notes if line.runtime_notes is None else line.runtime_notes
            )
        ):
            problems.append(
                f"line {number}: runtime notes {sorted(notes)}, oracle notes {sorted(want_notes)}"
            )
    for var, (kind, names) in program.results.items():
        value = namespace.get(var)
        got_kind = type(value).__name__
        got_names = getattr(value, "names", None)
        if got_kind != kind or got_names != names:
            problems.append(
                f"{var}: the runtime result is {got_kind}{got_names}, the oracle's {kind}{names}"
            )
    return problems


def _flagged_lines_agree(
    program: Program, got: list[Diagnostic], failures: list[Failure]
) -> list[str]:
    """The headline law, stated without the oracle: mypy flags exactly the raising lines
    (but those whose verdict mypy cannot know: a role against a literal)."""
    flagged = {d.line for d in got if d.severity == "error"}
    unknown = {number for number, line in program.lines.items() if line.unknown}
    raising = {f[0] for f in failures} - unknown
    if flagged == raising:
        return []
    return [
        f"mypy flags lines {sorted(flagged - raising)} that do not raise; "
        f"lines {sorted(raising - flagged)} raise but mypy accepts them"
    ]


def check_batch(programs: Sequence[Program], directory: Path, cache_dir: Path) -> Outcome:
    """Type-check a batch in one mypy run; execute and compare the literal programs."""
    return verify(*typecheck(programs, directory, cache_dir))


def typecheck(
    programs: Sequence[Program], directory: Path, cache_dir: Path
) -> tuple[dict[Path, Program], dict[Path, list[Diagnostic]], Outcome]:
    """Write a batch and type-check it in one mypy run (a crash is recorded)."""
    directory.mkdir(parents=True, exist_ok=True)
    paths: dict[Path, Program] = {}
    for program in programs:
        path = (directory / f"{program.name}.py").resolve()
        path.write_text(program.source)
        paths[path] = program
    outcome = Outcome(
        programs=len(programs), operations=sum(p.operations for p in programs), mypy_runs=1
    )
    diagnostics, crash = run_mypy(list(paths), cache_dir)
    if crash is not None:
        outcome.crashes.append(f"batch {[p.name for p in programs][:3]}...: {crash}")
    return paths, diagnostics, outcome


def verify(
    paths: dict[Path, Program], diagnostics: dict[Path, list[Diagnostic]], outcome: Outcome
) -> Outcome:
    """Execute the literal programs of a type-checked batch; compare the three verdicts."""
    if outcome.crashes:
        return outcome
    for path, program in paths.items():
        if not program.literal:
            continue
        got = diagnostics.get(path, [])
        failures, namespace, error = execute(path)
        problems = _static_disagreements(program, got)
        if error is not None:
            problems.append(f"the program raised at run time:\n{error}")
        else:
            problems += _runtime_disagreements(program, failures, namespace)
            problems += _flagged_lines_agree(program, got, failures)
        outcome.disagreements += [f"{path}: {p}" for p in problems]
    return outcome
