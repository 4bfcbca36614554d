"""``geotypes.info()`` and ``python -m geotypes``: version, runtime path and why, extras."""

from __future__ import annotations

import importlib.metadata
import io
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import geotypes
from geotypes import _info

ROOT = Path(__file__).resolve().parents[2]


def _run(*args: str, env: dict[str, str] | None = None, cwd: Path | None = None) -> str:
    done = subprocess.run(
        [sys.executable, *args],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
        env={**os.environ, **(env or {})},
        cwd=cwd,
    )
    return done.stdout + done.stderr


def test_info_prints_version_runtime_and_optional_parts() -> None:
    out = io.StringIO()
    geotypes.info(file=out)
    lines = out.getvalue().splitlines()
    version = importlib.metadata.version("geotypes-rigid")
    assert (
        lines[0]
        == f"geotypes-rigid {version}, import package geotypes at {ROOT / 'src' / 'geotypes'}"
    )
    runtime = next(line for line in lines if line.startswith("runtime: "))
    if geotypes.accelerated:
        assert runtime.startswith("runtime: compiled accelerator (")
        assert runtime.endswith((".so)", ".pyd)"))
    else:
        assert runtime.startswith("runtime: pure Python (")
    parts = lines[lines.index("optional parts:") + 1 :]
    names = [line.split()[0] for line in parts]
    assert names == ["scipy", "scipy-stubs", "rosbags", "graphviz", "matplotlib", "pytransform3d"]
    scipy = importlib.metadata.version("scipy")  # the test extra installs it
    assert parts[0] == f"  scipy          {scipy}: OrientationCoord.from_scipy / as_scipy"


def test_a_missing_part_says_how_to_install_it(monkeypatch: pytest.MonkeyPatch) -> None:
    real = _info._version
    monkeypatch.setattr(_info, "_version", lambda name: None if name == "rosbags" else real(name))
    line = next(line for line in _info.report().splitlines() if "rosbags" in line)
    assert line == (
        "  rosbags        missing (pip install 'geotypes-rigid[ros]'): "
        "geotypes.ros: reading and writing bags"
    )


def test_python_m_geotypes_prints_the_same() -> None:
    assert _run("-m", "geotypes") == _info.report() + "\n"


def test_pure_python_by_request_says_why() -> None:
    out = _run("-m", "geotypes", env={"GEOTYPES_PURE_PYTHON": "1"})
    assert "runtime: pure Python (GEOTYPES_PURE_PYTHON=1 is set)\n" in out
    assert "  same names, messages, error codes and verdicts;" in out


def test_a_failed_compile_is_said_at_import_and_by_info(tmp_path: Path) -> None:
    """The install recorded a failed compile (no C compiler): a warning, and info's reason."""
    package = tmp_path / "geotypes"
    shutil.copytree(
        ROOT / "src" / "geotypes",
        package,
        ignore=shutil.ignore_patterns("_accel*.so", "_accel*.pyd", "_build.txt", "__pycache__"),
    )
    record = (
        "compile failed at install (no C compiler or headers?): "
        "[Errno 2] No such file or directory: 'cc'"
    )
    (package / "_build.txt").write_text(record + "\n")
    env = {"PYTHONPATH": str(tmp_path), "GEOTYPES_PURE_PYTHON": ""}
    imported = _run("-c", "import geotypes; geotypes.PositionCoord", env=env, cwd=tmp_path)
    assert (
        imported.count("RuntimeWarning: geotypes: pure-Python runtime: the accelerator's " + record)
        == 1
    )
    out = _run("-W", "ignore", "-m", "geotypes", env=env, cwd=tmp_path)
    assert f"runtime: pure Python ({record})\n" in out


def test_the_build_record_of_this_install() -> None:
    record = _info.build_record()
    if geotypes.accelerated:
        assert record is not None
        assert record.startswith("built at install: _accel")
