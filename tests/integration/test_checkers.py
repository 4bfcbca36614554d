"""What each type checker catches, measured on the examples and the type-check cases.

Checkers: mypy with the plugin, mypy without it (the same strict configuration,
the generated stubs only), basedpyright and pyright in "standard" mode, pyright
in "off" mode (Pylance's default), ty, and pyrefly with a configuration file
(its "default" preset) and without one (its "basic" preset). A mistake counts as
caught when the checker reports an error on the line where mypy with the plugin
reports it (any message, any rule). Also counted: errors on lines where mypy with
the plugin reports none.

The probe rows come from ``checker_cases/``: small programs of the constructs
users write around geotypes (helpers generic over names, generic functions,
splats, ``str`` names, their own annotated functions), where every mistake is
marked ``# error`` on its line and every other line is correct code. There, mypy
with the plugin is measured like any other checker, and an error on an unmarked
line is a false error.

The table in docs/tools.md (between the ``checker-table`` markers) says, for each
row and checker, ``all``, ``most`` (at least half), ``some`` or ``none``; the test
fails when a cell's first word is not what it measures, printing the counts. A
probe cell mentions ``false error`` exactly when the checker refuses correct code
of that row.
"""

from __future__ import annotations

import functools
import json
import re
import shutil
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest

from tests.integration.tools import BIN, EXAMPLES, ROOT, clean_env, in_ci, missing, run
from tests.typecheck import harness

DOC = ROOT / "docs" / "tools.md"
TABLE = re.compile(r"<!-- checker-table:start -->\n(.*?)<!-- checker-table:end -->", re.S)
EXPECT = re.compile(r"# expect: (?P<codes>geo-[\w-]+(?:, geo-[\w-]+)*)\s*$")
PROBES = Path(__file__).resolve().parent / "checker_cases"
MISTAKE = re.compile(r"#\s*error\b")

#: Columns of the table, in order.
CHECKERS = (
    "mypy + plugin",
    "mypy, no plugin",
    "basedpyright",
    "pyright",
    "pyright, off",
    "ty",
    "pyrefly",
    "pyrefly, basic",
)

Where = tuple[str, int]  # (file relative to the scratch directory, line)

#: The directories every checker is run on (in the scratch directory).
INCLUDE = ["examples", "cases", "checker_cases"]
#: One diagnostic of ``ty check --output-format concise``.
TY_LINE = re.compile(
    r"^(?P<file>[^:]+):(?P<line>\d+):\d+: (?P<severity>error|warning|info)\[(?P<rule>[\w-]+)\]"
)


@dataclass(frozen=True)
class Expected:
    where: Where
    code: str


@dataclass(frozen=True)
class Probe:
    """A probe file: its mistakes (lines marked ``# error``)."""

    row: str
    name: str
    mistakes: frozenset[int]


def expected_in(directory: Path) -> tuple[list[Expected], set[str]]:
    """Copy the examples and the cases, and read what mypy with the plugin must report.

    Case files with inline mypy configuration (``# mypy: disable-error-code=...``)
    are left out: they test mypy's own switches, which other checkers do not read.
    """
    found: list[Expected] = []
    files: set[str] = set()
    for source in sorted(EXAMPLES.glob("*.py")):
        name = f"examples/{source.name}"
        files.add(name)
        for number, text in enumerate(source.read_text(encoding="utf-8").splitlines(), 1):
            match = EXPECT.search(text)
            if match:
                found += [Expected((name, number), c) for c in match["codes"].split(", ")]
    for source in harness.case_files():
        text = source.read_text(encoding="utf-8")
        if "# mypy: " in text:
            continue
        name = f"cases/{source.relative_to(harness.CASES).as_posix()}"
        files.add(name)
        found += [
            Expected((name, d.line), d.code)
            for d in harness.expectations(source)
            if d.severity == "error" and d.code is not None
        ]
    for name in files:
        origin = EXAMPLES / Path(name).name if name.startswith("examples/") else None
        origin = origin or harness.CASES / name.removeprefix("cases/")
        (directory / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(origin, directory / name)
    return found, files


def probes_in(directory: Path) -> list[Probe]:
    """Copy the probe files (``checker_cases/``) and read their marked mistakes."""
    found = []
    (directory / "checker_cases").mkdir()
    for source in sorted(PROBES.glob("probe_*.py")):
        name = f"checker_cases/{source.name}"
        shutil.copy2(source, directory / name)
        lines = source.read_text(encoding="utf-8").splitlines()
        mistakes = frozenset(n for n, text in enumerate(lines, 1) if MISTAKE.search(text))
        assert mistakes, f"{source} marks no mistake"
        row = source.stem.removeprefix("probe_").replace("_", "-")
        found.append(Probe(row, name, mistakes))
    return found


def mypy_errors(directory: Path, files: set[str], plugin: bool) -> dict[Where, list[str]]:
    config = directory / ("mypy-plugin.ini" if plugin else "mypy-plain.ini")
    config.write_text(
        "[mypy]\nstrict = True\nwarn_unreachable = True\n"
        + ("plugins = geotypes_mypy\n" if plugin else ""),
        encoding="utf-8",
    )
    command: list[str | Path] = [sys.executable, "-m", "mypy", "--config-file", config]
    command += ["--output", "json", "--cache-dir", directory / f".cache-{plugin}", *sorted(files)]
    done = run(
        command,
        cwd=directory,
        timeout=600,
        env=clean_env(),
    )
    assert done.returncode in (0, 1), done.stdout + done.stderr
    errors: dict[Where, list[str]] = {}
    for line in done.stdout.splitlines():
        record = json.loads(line)
        if record["severity"] == "error":
            where = (Path(record["file"]).as_posix(), record["line"])
            errors.setdefault(where, []).append(record["code"] or "")
    return errors


def pyright_errors(
    directory: Path, files: set[str], tool: str, mode: str, part: str | None = None
) -> dict[Where, list[str]]:
    executable = shutil.which(tool, path=str(BIN)) or shutil.which(tool)
    if executable is None:
        missing(tool, tool)
    assert executable is not None
    project = directory / (f"{tool}-{mode}" + (f"-{part}" if part else ""))
    project.mkdir()
    for name in files:
        (project / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(directory / name, project / name)
    include = [part] if part else INCLUDE
    config = {"typeCheckingMode": mode, "include": include, "pythonVersion": "3.10"}
    (project / "pyrightconfig.json").write_text(json.dumps(config), encoding="utf-8")
    done = run(
        [executable, "--outputjson", "--pythonpath", sys.executable, "-p", project],
        cwd=project,
        timeout=600,
        env=clean_env(PYRIGHT_PYTHON_IGNORE_WARNINGS="1"),
    )
    start = done.stdout.find("{")
    assert start >= 0, f"{tool} printed no report:\n{done.stdout}\n{done.stderr}"
    report = json.loads(done.stdout[start:])
    errors: dict[Where, list[str]] = {}
    for diag in report["generalDiagnostics"]:
        if diag["severity"] == "error":
            name = Path(diag["file"]).resolve().relative_to(project.resolve()).as_posix()
            where = (name, diag["range"]["start"]["line"] + 1)
            errors.setdefault(where, []).append(diag.get("rule", ""))
    return errors


def ty_errors(directory: Path, files: set[str]) -> dict[Where, list[str]]:
    """ty finds the stubs through the interpreter's site-packages (and their .pth files)."""
    executable = shutil.which("ty", path=str(BIN)) or shutil.which("ty")
    if executable is None:
        missing("ty", "ty")
    assert executable is not None
    command: list[str | Path] = [executable, "check", "--python", sys.executable]
    command += ["--python-version", "3.10", "--output-format", "concise", *INCLUDE]
    done = run(command, cwd=directory, timeout=600, env=clean_env())
    assert done.returncode in (0, 1), done.stdout + done.stderr
    errors: dict[Where, list[str]] = {}
    for line in done.stdout.splitlines():
        match = TY_LINE.match(line)
        if match and match["severity"] == "error":
            where = (Path(match["file"]).as_posix(), int(match["line"]))
            errors.setdefault(where, []).append(match["rule"])
    return errors


def pyrefly_errors(directory: Path, files: set[str], preset: str) -> dict[Where, list[str]]:
    """pyrefly in project mode, from a pyrefly.toml naming the interpreter (the stubs
    are found through its site-packages); "basic" is what it does without a config."""
    executable = shutil.which("pyrefly", path=str(BIN)) or shutil.which("pyrefly")
    if executable is None:
        missing("pyrefly", "pyrefly")
    assert executable is not None
    project = directory / f"pyrefly-{preset}"
    project.mkdir()
    for name in files:
        (project / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(directory / name, project / name)
    config = {
        "project-includes": INCLUDE,
        # An example imports its neighbours, as `python examples/NAME.py` does.
        "search-path": ["examples"],
        "python-interpreter-path": sys.executable,
        "python-version": "3.10",
        "preset": preset,
    }
    text = "".join(f"{key} = {json.dumps(value)}\n" for key, value in config.items())
    # The cases call reveal_type without importing it, as mypy allows.
    text += "\n[errors]\nunimported-directive = false\n"
    (project / "pyrefly.toml").write_text(text, encoding="utf-8")
    command = [executable, "check", "--output-format", "json", "--summary=none"]
    done = run(command, cwd=project, timeout=600, env=clean_env())
    start = done.stdout.find("{")
    assert done.returncode in (0, 1), done.stdout + done.stderr
    assert start >= 0, f"pyrefly printed no report:\n{done.stdout}\n{done.stderr}"
    errors: dict[Where, list[str]] = {}
    for diag in json.loads(done.stdout[start:])["errors"]:
        if diag["severity"] == "error":
            path = (project / diag["path"]).resolve()  # relative to the project, or absolute
            name = path.relative_to(project.resolve()).as_posix()
            errors.setdefault((name, diag["line"]), []).append(diag["name"])
    return errors


def word(caught: int, total: int) -> str:
    if caught == total:
        return "all"
    if caught == 0:
        return "none"
    return "most" if 2 * caught >= total else "some"


@dataclass
class Measured:
    """For each row and checker: (caught, out of); for "extra": (count, count).
    ``false`` holds, for each probe row and checker, the correct lines refused."""

    table: dict[str, dict[str, tuple[int, int]]]
    false: dict[str, dict[str, int]]


@dataclass(frozen=True)
class Scratch:
    """The examples, the cases and the probes copied once, with what must be reported."""

    directory: Path
    expected: list[Expected]
    files: set[str]
    probes: list[Probe]


@pytest.fixture(scope="module")
def scratch(tmp_path_factory: pytest.TempPathFactory) -> Scratch:
    directory = tmp_path_factory.mktemp("checkers")
    expected, files = expected_in(directory)
    probes = probes_in(directory)
    files |= {probe.name for probe in probes}
    return Scratch(directory, expected, files, probes)


#: The pyright family: (tool, mode, column).
PYRIGHTS = (
    ("basedpyright", "standard", "basedpyright"),
    ("pyright", "standard", "pyright"),
    ("pyright", "off", "pyright, off"),
)


def _in(part: str, files: set[str]) -> set[str]:
    return {name for name in files if name.startswith(f"{part}/")}


def _runs(s: Scratch) -> dict[str, Callable[[], dict[Where, list[str]]]]:
    d, files = s.directory, s.files
    runs: dict[str, Callable[[], dict[Where, list[str]]]] = {}
    for part in INCLUDE:  # the slowest, by folder: mypy's runs share one cache
        for plugin, name in ((True, "mypy + plugin"), (False, "mypy, no plugin")):
            runs[f"{name} {part}"] = functools.partial(mypy_errors, d, _in(part, files), plugin)
        for tool, mode, name in PYRIGHTS:
            mine = _in(part, files)
            runs[f"{name} {part}"] = functools.partial(pyright_errors, d, mine, tool, mode, part)
    return runs | {
        "ty": lambda: ty_errors(d, files),
        "pyrefly": lambda: pyrefly_errors(d, files, "default"),
        "pyrefly, basic": lambda: pyrefly_errors(d, files, "basic"),
    }


#: The runs of each checker: mypy's and pyright's by folder.
BY_FOLDER = {"mypy + plugin", "mypy, no plugin", *(name for _, _, name in PYRIGHTS)}
RUNS = {
    name: [f"{name} {part}" for part in INCLUDE] if name in BY_FOLDER else [name]
    for name in CHECKERS
}


#: Each run's errors, run once per session: one test per run, so the two minutes of
#: checkers show progress test by test (none silent for long) instead of one fixture.
_FLAGGED: dict[str, dict[Where, list[str]]] = {}


def flagged_in(run_name: str, s: Scratch) -> dict[Where, list[str]]:
    if run_name not in _FLAGGED:
        _FLAGGED[run_name] = _runs(s)[run_name]()
    return _FLAGGED[run_name]


def flagged_by(name: str, s: Scratch) -> dict[Where, list[str]]:
    """A checker's errors over the examples, the cases and the probes."""
    merged: dict[Where, list[str]] = {}
    for run_name in RUNS[name]:
        merged |= flagged_in(run_name, s)
    return merged


@pytest.mark.parametrize("run_name", [r for runs in RUNS.values() for r in runs])
def test_checker_runs(run_name: str, scratch: Scratch) -> None:
    """Each checker runs over the examples, the cases and the probes (measured below)."""
    assert isinstance(flagged_in(run_name, scratch), dict)


@pytest.fixture(scope="module")
def measured(scratch: Scratch) -> Measured:
    expected, probes = scratch.expected, scratch.probes
    flagged = {name: flagged_by(name, scratch) for name in CHECKERS}
    rows: dict[str, list[Expected]] = {}
    for item in expected:
        if item.code.startswith("geo-"):
            row = "examples" if item.where[0].startswith("examples/") else f"`{item.code}`"
            rows.setdefault(row, []).append(item)
    probed = {probe.name for probe in probes}
    table: dict[str, dict[str, tuple[int, int]]] = {}
    for row, items in rows.items():
        wheres = sorted({i.where for i in items})
        table[row] = {
            name: (sum(1 for w in wheres if w in errors), len(wheres))
            for name, errors in flagged.items()
        }
    with_expectation = {i.where for i in expected}
    table["extra"] = {}
    for name, errors in flagged.items():
        extra = sum(1 for w in errors if w not in with_expectation and w[0] not in probed)
        table["extra"][name] = (extra, extra)
    false: dict[str, dict[str, int]] = {}
    for probe in probes:
        table[probe.row] = {}
        false[probe.row] = {}
        for name, errors in flagged.items():
            lines = {line for file, line in errors if file == probe.name}
            table[probe.row][name] = (len(lines & probe.mistakes), len(probe.mistakes))
            false[probe.row][name] = len(lines - probe.mistakes)
    return Measured(table, false)


def documented() -> dict[str, dict[str, str]]:
    text = DOC.read_text(encoding="utf-8")
    match = TABLE.search(text)
    assert match, f"no checker table in {DOC}"
    lines = [line for line in match[1].splitlines() if line.startswith("|")]
    header = [cell.strip() for cell in lines[0].strip("|").split("|")]
    assert header[1:] == list(CHECKERS), header
    table: dict[str, dict[str, str]] = {}
    for line in lines[2:]:
        cells = [cell.strip() for cell in line.strip("|").split("|")]
        table[cells[0].split(" ")[0].rstrip(":")] = dict(zip(CHECKERS, cells[1:], strict=True))
    return table


def test_the_documented_table_is_what_the_checkers_do(measured: Measured) -> None:
    doc = documented()
    counts = "\n".join(
        f"{row:>26}: "
        + "; ".join(
            f"{n} {c}/{t}" + (f" +{measured.false[row][n]} false" if row in measured.false else "")
            for n, (c, t) in cells.items()
        )
        for row, cells in measured.table.items()
    )
    problems = []
    for row, cells in measured.table.items():
        if row not in doc:
            problems.append(f"row {row} is missing")
            continue
        for name, (caught, total) in cells.items():
            # "extra" is a count, not a share: none, or some.
            want = word(caught, total) if row != "extra" else ("none" if caught == 0 else "some")
            cell = doc[row][name]
            got = cell.split(" ")[0].strip("*,;").lower()
            if got != want:
                problems.append(f"{row} / {name}: the table says {got!r}, measured {want!r}")
            if row in measured.false:
                refused = measured.false[row][name]
                if ("false error" in cell) != (refused > 0):
                    problems.append(f"{row} / {name}: {refused} false errors, the table: {cell!r}")
    problems += [f"row {row} is not measured" for row in doc if row not in measured.table]
    assert not problems, "\n".join(problems) + "\nmeasured (caught/out of):\n" + counts


def test_the_plugin_catches_everything_and_nothing_else(measured: Measured) -> None:
    """On the examples and the type-check cases (the probes are measured, not required)."""
    assert all(
        c == t
        for row, cells in measured.table.items()
        if row not in measured.false
        for c, t in [cells["mypy + plugin"]]
    )
    assert measured.table["extra"]["mypy + plugin"] == (0, 0)


def test_ci_has_the_checkers() -> None:
    if in_ci():
        for tool in ("basedpyright", "pyright", "ty", "pyrefly"):
            assert shutil.which(tool, path=str(BIN)) or shutil.which(tool), tool
