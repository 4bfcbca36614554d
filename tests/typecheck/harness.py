"""Run mypy with the plugin over case files and compare with their expectations.

A case file states what mypy must print on the comment lines right above the
code they concern::

    # E[geo-point]: PositionCoord.change_point: the reference point ...
    subject.change_point(position)
    # N: Revealed type is "geotypes.PositionCoord[...]"
    reveal_type(subject.change_point(position))

Every diagnostic mypy prints must be expected, and every expectation printed.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
CASES = HERE / "cases"
CONFIG = HERE / "mypy.ini"

_EXPECT = re.compile(r"^\s*# (?:E\[(?P<code>[\w-]+)\]|(?P<note>N)): (?P<message>.*)$")
#: One line of mypy's output (``--no-pretty --show-error-codes``).
OUTPUT = re.compile(
    r"^(?P<path>[^:]+):(?P<line>\d+): (?P<severity>error|note): (?P<message>.*?)"
    r"(?:  \[(?P<code>[\w-]+)\])?$"
)


@dataclass(frozen=True, order=True)
class Diagnostic:
    line: int
    severity: str
    message: str
    code: str | None

    def __str__(self) -> str:
        code = f"  [{self.code}]" if self.code else ""
        return f"{self.line}: {self.severity}: {self.message}{code}"


def expectations(path: Path) -> list[Diagnostic]:
    """The diagnostics a case file expects, each on the next code line."""
    pending: list[tuple[str, str, str | None]] = []
    found: list[Diagnostic] = []
    for number, text in enumerate(path.read_text().splitlines(), start=1):
        match = _EXPECT.match(text)
        if match:
            if match["note"]:
                pending.append(("note", match["message"], None))
            else:
                pending.append(("error", match["message"], match["code"]))
            continue
        if text.strip() and not text.strip().startswith("#"):
            found.extend(Diagnostic(number, sev, msg, code) for sev, msg, code in pending)
            pending = []
    return found


#: A case file for newer Pythons only says so in its first lines (``enum.StrEnum`` is 3.11+):
#: ``# requires-python: 3.11``. mypy checks for the Python it runs on.
_REQUIRES = re.compile(r"^# requires-python: (\d+)\.(\d+)$", re.M)


def case_files() -> list[Path]:
    """Every case file that applies to the running Python."""
    return sorted(path for path in CASES.rglob("*.py") if _applies(path))


def _applies(path: Path) -> bool:
    found = _REQUIRES.search(path.read_text()[:500])
    return found is None or sys.version_info[:2] >= (int(found[1]), int(found[2]))


def run_mypy(paths: list[Path], *extra: str, cache_dir: Path) -> dict[Path, list[Diagnostic]]:
    """mypy's diagnostics per file, from one run over all ``paths``."""
    command = [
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
        *map(str, paths),
    ]
    env = {**os.environ, "MYPY_FORCE_COLOR": "0", "NO_COLOR": "1"}
    done = subprocess.run(command, capture_output=True, text=True, env=env, check=False)
    if done.returncode not in (0, 1) or "Traceback" in done.stderr + done.stdout:
        raise AssertionError(f"mypy crashed:\n{done.stdout}\n{done.stderr}")
    result: dict[Path, list[Diagnostic]] = {path.resolve(): [] for path in paths}
    for text in done.stdout.splitlines():
        match = OUTPUT.match(text)
        if match is None:
            raise AssertionError(f"unexpected mypy output: {text!r}")
        path = Path(match["path"]).resolve()
        message = match["message"]
        if message.startswith("Revealed type is"):
            message = message.replace("builtins.", "")  # mypy < 2 spells builtins out
            message = re.sub(r"`-?\d+", "", message)  # and type variable ids (C`-1)
        result.setdefault(path, []).append(
            Diagnostic(int(match["line"]), match["severity"], message, match["code"])
        )
    return result


def compare(path: Path, got: list[Diagnostic]) -> str | None:
    """A readable difference between expected and printed diagnostics, or None."""
    want = sorted(expectations(path))
    got = sorted(got)
    if want == got:
        return None
    missing = [d for d in want if d not in got]
    unexpected = [d for d in got if d not in want]
    lines = [f"{path.name}:"]
    lines += [f"  missing    {d}" for d in missing]
    lines += [f"  unexpected {d}" for d in unexpected]
    return "\n".join(lines)
