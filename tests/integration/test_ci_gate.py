"""The CI gate: mypy fails the build on a violation, and its machine output carries our codes.

Also: the plugin refuses an unsupported mypy with the supported range, and the
``[tool.geotypes]`` settings are validated and take effect.
"""

from __future__ import annotations

import json
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from tests.integration.tools import CORRECT, MISTAKE, SEED_MESSAGE, clean_env, mypy_config, run


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One mypy cache for the module's runs (the stdlib and numpy are checked once)."""
    return tmp_path_factory.mktemp("mypy-cache")


def mypy(directory: Path, cache: Path, *args: str | Path) -> tuple[int, str, str]:
    done = run(
        [sys.executable, "-m", "mypy", "--cache-dir", cache, *args],
        cwd=directory,
        timeout=300,
        env=clean_env(),
    )
    return done.returncode, done.stdout, done.stderr


@pytest.fixture
def project(tmp_path: Path) -> Path:
    mypy_config(tmp_path)
    (tmp_path / "mistake.py").write_text(MISTAKE.read_text(encoding="utf-8"), encoding="utf-8")
    (tmp_path / "correct.py").write_text(CORRECT.read_text(encoding="utf-8"), encoding="utf-8")
    return tmp_path


def test_the_gate_fails_on_the_mistake_with_a_readable_line(cache: Path, project: Path) -> None:
    status, out, _ = mypy(project, cache, "mistake.py", "correct.py")
    assert status == 1
    assert f"mistake.py:14: error: {SEED_MESSAGE}  [geo-point]" in out.splitlines()
    status, out, _ = mypy(project, cache, "correct.py")
    assert status == 0, out


def test_json_output_carries_the_code(cache: Path, project: Path) -> None:
    status, out, _ = mypy(project, cache, "--output", "json", "mistake.py")
    assert status == 1
    records = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    assert [(r["file"], r["line"], r["code"], r["message"]) for r in records] == [
        ("mistake.py", 14, "geo-point", SEED_MESSAGE)
    ]
    assert (records[0]["column"], records[0]["severity"]) == (35, "error")


def test_junit_xml_carries_the_code(cache: Path, project: Path) -> None:
    report = project / "mypy.xml"
    for junit_format in ("global", "per_file"):
        status, _, _ = mypy(
            project, cache, "--junit-xml", report, "--junit-format", junit_format, "mistake.py"
        )
        assert status == 1
        failures = ET.parse(report).getroot().iter("failure")
        text = "\n".join(f.text or "" for f in failures)
        assert f"{SEED_MESSAGE}  [geo-point]" in text, (junit_format, text)


def test_an_unsupported_mypy_is_refused_with_the_range() -> None:
    import geotypes_mypy

    for version in ("1.18.2", "0.991", "3.0.0", "3.1.0+dev.abc"):
        with pytest.raises(SystemExit) as refused:
            geotypes_mypy.plugin(version)
        message = str(refused.value.code)
        assert f"mypy {version} is not supported" in message
        assert "mypy >=1.19,<3.0" in message
    for version in ("1.19.0", "1.20.2", "2.4.1", "2.99.0+dev.1234abcd"):
        assert geotypes_mypy.plugin(version).__name__ == "GeotypesPlugin"


def test_the_running_mypy_is_in_the_range() -> None:
    import mypy.version

    import geotypes_mypy

    assert geotypes_mypy.plugin(mypy.version.__version__).__name__ == "GeotypesPlugin"


UNCHECKED_CALL = """\
from geotypes import PositionCoord


def later(name: str) -> None:
    start = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
    other = PositionCoord("e2", "C", name, "C", "r", [0.5, 0.0, 0.0])
    start.change_point(other)
"""


@pytest.mark.parametrize(
    ("geotypes", "flags", "reported"),
    [
        ("", [], False),
        ('unchecked = "ignore"', [], False),
        ('unchecked = "error"', [], True),
        ("", ["--enable-error-code", "geo-unchecked"], True),
        ('unchecked = "error"', ["--disable-error-code", "geo-unchecked"], False),
    ],
)
def test_setting_unchecked(
    cache: Path, tmp_path: Path, geotypes: str, flags: list[str], reported: bool
) -> None:
    mypy_config(tmp_path, geotypes=geotypes)
    (tmp_path / "names.py").write_text(UNCHECKED_CALL, encoding="utf-8")
    status, out, err = mypy(tmp_path, cache, *flags, "names.py")
    assert status == (1 if reported else 0), out + err
    assert ("[geo-unchecked]" in out) == reported, out


def test_settings_beside_a_mypy_ini(cache: Path, tmp_path: Path) -> None:
    (tmp_path / "mypy.ini").write_text("[mypy]\nplugins = geotypes_mypy\n", encoding="utf-8")
    (tmp_path / "pyproject.toml").write_text(
        '[tool.geotypes]\nunchecked = "error"\n', encoding="utf-8"
    )
    (tmp_path / "names.py").write_text(UNCHECKED_CALL, encoding="utf-8")
    status, out, _ = mypy(tmp_path, cache, "names.py")
    assert status == 1
    assert "[geo-unchecked]" in out


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (
            "uncheked = 'error'",
            "geotypes: unknown setting 'uncheked' in [tool.geotypes] in pyproject.toml; "
            "known settings: unchecked",
        ),
        (
            "unchecked = 'warn'",
            'geotypes: unchecked = "warn" in [tool.geotypes] in pyproject.toml is not allowed; '
            'use "ignore" or "error"',
        ),
        (
            "unchecked = true",
            "geotypes: unchecked = true in [tool.geotypes] in pyproject.toml is not allowed; "
            'use "ignore" or "error"',
        ),
    ],
)
def test_bad_settings_stop_mypy_with_a_clear_message(
    cache: Path, tmp_path: Path, body: str, message: str
) -> None:
    mypy_config(tmp_path, geotypes=body)
    (tmp_path / "names.py").write_text(UNCHECKED_CALL, encoding="utf-8")
    status, out, err = mypy(tmp_path, cache, "names.py")
    assert status == 2, out + err
    assert err.strip() == message
    assert "Traceback" not in out + err


def test_settings_parse_and_defaults() -> None:
    from geotypes_mypy import _config

    assert _config.load(None) == _config.Settings()
    assert _config.parse({}, "x").unchecked == "ignore"
    assert _config.parse({"unchecked": "error"}, "x").as_data() == {"unchecked": "error"}
    with pytest.raises(_config.SettingsError, match="must be a table"):
        _config.parse("error", "x")
    with pytest.raises(_config.SettingsError, match="unknown settings 'a', 'b'"):
        _config.parse({"a": 1, "b": 2}, "x")
