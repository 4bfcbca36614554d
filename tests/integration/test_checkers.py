"""What each type checker catches, measured on the examples and the type-check cases.

Checkers: mypy with the plugin, mypy without it (the same strict configuration,
the generated stubs only), basedpyright and pyright in "standard" mode, and pyright
in "off" mode (Pylance's default). A mistake counts as caught when the checker
reports an error on the line where mypy with the plugin reports it (any message,
any rule). Also counted: errors on lines where mypy with the plugin reports none.

The table in docs/tools.md (between the ``checker-table`` markers) says, for each
row and checker, ``all``, ``most`` (at least half), ``some`` or ``none``; the test
fails when a cell's first word is not what it measures, printing the counts.
"""

from __future__ import annotations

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
README = ROOT / "README.md"
TABLE = re.compile(r"<!-- checker-table:start -->\n(.*?)<!-- checker-table:end -->", re.S)
EXPECT = re.compile(r"# expect: (?P<codes>geo-[\w-]+(?:, geo-[\w-]+)*)\s*$")

#: Columns of the table, in order.
CHECKERS = (
    "mypy + plugin",
    "mypy, no plugin",
    "basedpyright",
    "pyright",
    "pyright, off",
)

Where = tuple[str, int]  # (file relative to the scratch directory, line)


@dataclass(frozen=True)
class Expected:
    where: Where
    code: str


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
    directory: Path, files: set[str], tool: str, mode: str
) -> dict[Where, list[str]]:
    executable = shutil.which(tool, path=str(BIN)) or shutil.which(tool)
    if executable is None:
        missing(tool, tool)
    assert executable is not None
    project = directory / f"{tool}-{mode}"
    project.mkdir()
    for name in files:
        (project / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(directory / name, project / name)
    config = {"typeCheckingMode": mode, "include": ["examples", "cases"], "pythonVersion": "3.10"}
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


def word(caught: int, total: int) -> str:
    if caught == total:
        return "all"
    if caught == 0:
        return "none"
    return "most" if 2 * caught >= total else "some"


@pytest.fixture(scope="module")
def measured(tmp_path_factory: pytest.TempPathFactory) -> dict[str, dict[str, tuple[int, int]]]:
    """For each row and checker: (caught, out of); for "extra": (count, count)."""
    directory = tmp_path_factory.mktemp("checkers")
    expected, files = expected_in(directory)
    runs: dict[str, Callable[[], dict[Where, list[str]]]] = {
        "mypy + plugin": lambda: mypy_errors(directory, files, plugin=True),
        "mypy, no plugin": lambda: mypy_errors(directory, files, plugin=False),
        "basedpyright": lambda: pyright_errors(directory, files, "basedpyright", "standard"),
        "pyright": lambda: pyright_errors(directory, files, "pyright", "standard"),
        "pyright, off": lambda: pyright_errors(directory, files, "pyright", "off"),
    }
    flagged = {name: only() for name, only in runs.items()}
    rows: dict[str, list[Expected]] = {}
    for item in expected:
        if item.code.startswith("geo-"):
            row = "examples" if item.where[0].startswith("examples/") else f"`{item.code}`"
            rows.setdefault(row, []).append(item)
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
        extra = sum(1 for w in errors if w not in with_expectation)
        table["extra"][name] = (extra, extra)
    return table


def documented() -> dict[str, dict[str, str]]:
    text = DOC.read_text(encoding="utf-8")
    match = TABLE.search(text)
    assert match, f"no checker table in {DOC}"
    readme = TABLE.search(README.read_text(encoding="utf-8"))
    assert readme, f"no checker table in {README}"
    assert readme.group(1) == match.group(1), f"the tables of {README} and {DOC} differ"
    lines = [line for line in match[1].splitlines() if line.startswith("|")]
    header = [cell.strip() for cell in lines[0].strip("|").split("|")]
    assert header[1:] == list(CHECKERS), header
    table: dict[str, dict[str, str]] = {}
    for line in lines[2:]:
        cells = [cell.strip() for cell in line.strip("|").split("|")]
        table[cells[0].split(" ")[0].rstrip(":")] = dict(zip(CHECKERS, cells[1:], strict=True))
    return table


def test_the_documented_table_is_what_the_checkers_do(
    measured: dict[str, dict[str, tuple[int, int]]],
) -> None:
    doc = documented()
    counts = "\n".join(
        f"{row:>26}: " + "; ".join(f"{n} {c}/{t}" for n, (c, t) in cells.items())
        for row, cells in measured.items()
    )
    problems = []
    for row, cells in measured.items():
        if row not in doc:
            problems.append(f"row {row} is missing")
            continue
        for name, (caught, total) in cells.items():
            # "extra" is a count, not a share: none, or some.
            want = word(caught, total) if row != "extra" else ("none" if caught == 0 else "some")
            got = doc[row][name].split(" ")[0].strip("*").lower()
            if got != want:
                problems.append(f"{row} / {name}: the table says {got!r}, measured {want!r}")
    problems += [f"row {row} is not measured" for row in doc if row not in measured]
    assert not problems, "\n".join(problems) + "\nmeasured (caught/out of):\n" + counts


def test_the_plugin_catches_everything_and_nothing_else(
    measured: dict[str, dict[str, tuple[int, int]]],
) -> None:
    assert all(c == t for row, cells in measured.items() for c, t in [cells["mypy + plugin"]])
    assert measured["extra"]["mypy + plugin"] == (0, 0)


def test_ci_has_the_checkers() -> None:
    if in_ci():
        for tool in ("basedpyright", "pyright"):
            assert shutil.which(tool, path=str(BIN)) or shutil.which(tool), tool
