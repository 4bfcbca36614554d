"""Our distribution name, and the plugin's one-line refusal of PyPI's unrelated ``geotypes``."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import geotypes_mypy

ROOT = Path(__file__).resolve().parents[2]

#: What the unrelated distribution puts in site-packages/geotypes/__init__.py (0.1.2, abridged).
FOREIGN_INIT = '"""GeoTypes: geospatial data types."""\nfrom . import geometry\n'


def test_pyproject_names_our_distribution() -> None:
    text = (ROOT / "pyproject.toml").read_text()  # tomllib is 3.11+
    assert re.findall(r'^name = "(.*)"$', text, re.MULTILINE) == [geotypes_mypy.DISTRIBUTION]
    assert geotypes_mypy.DISTRIBUTION == "geotypes-rigid"


def test_every_install_line_names_our_distribution() -> None:
    """No README, docs, source or example line tells a user to install PyPI's ``geotypes``."""
    wrong = re.compile(r"pip install (-e \. )?['\"]?geotypes(\[|['\"\s]|$)")
    files = [ROOT / "README.md", *ROOT.glob("docs/*.md")]
    for folder in ("src", "examples", "tools", "tests"):
        files += (ROOT / folder).rglob("*.py")
    found = [
        f"{path.relative_to(ROOT)}:{number}: {line.strip()}"
        for path in files
        for number, line in enumerate(path.read_text().splitlines(), 1)
        if wrong.search(line) and "wrong = re.compile" not in line
    ]
    assert found == []


def test_our_geotypes_is_recognised() -> None:
    assert geotypes_mypy._foreign_geotypes() is None


def _mypy_with(shadow: Path, tmp_path: Path) -> subprocess.CompletedProcess[str]:
    program = tmp_path / "program.py"
    program.write_text(
        'from geotypes import PositionCoord\nPositionCoord("a", "A", "b", "B", "r", [0.0, 0, 0])\n'
    )
    config = tmp_path / "mypy.ini"
    config.write_text("[mypy]\nplugins = geotypes_mypy\n")
    env = {
        **os.environ,
        "PYTHONPATH": str(shadow),
    }  # before site-packages, as a foreign install shadows
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy",
            "--config-file",
            str(config),
            "--cache-dir",
            str(tmp_path / "cache"),
            str(program),
        ],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
        env=env,
        cwd=tmp_path,
    )


def test_a_foreign_geotypes_is_refused_in_one_line(tmp_path: Path) -> None:
    """The unrelated ``geotypes`` shadowing ours: one clear line, not a traceback."""
    shadow = tmp_path / "site"
    (shadow / "geotypes").mkdir(parents=True)
    (shadow / "geotypes" / "__init__.py").write_text(FOREIGN_INIT)
    (shadow / "geotypes" / "geometry.py").write_text("import pyproj  # not installed\n")
    done = _mypy_with(shadow, tmp_path)
    assert done.returncode != 0
    lines = (done.stdout + done.stderr).strip().splitlines()
    assert lines == [
        f"geotypes_mypy: the 'geotypes' package Python imports ({shadow / 'geotypes'}) is not the "
        "one of geotypes-rigid: the unrelated PyPI distribution 'geotypes' (a geospatial toolkit) "
        "uses the same import name; run: pip uninstall geotypes && pip install --force-reinstall "
        "geotypes-rigid"
    ]


def test_an_overwritten_init_is_refused(tmp_path: Path) -> None:
    """Both installed regularly: the foreign ``__init__.py`` over ours, our modules beside it."""
    shadow = tmp_path / "site"
    (shadow / "geotypes").mkdir(parents=True)
    (shadow / "geotypes" / "__init__.py").write_text(FOREIGN_INIT)
    (shadow / "geotypes" / "rules.py").write_text(
        (ROOT / "src" / "geotypes" / "rules.py").read_text()
    )
    done = _mypy_with(shadow, tmp_path)
    assert done.returncode != 0
    assert (done.stdout + done.stderr).strip().count("\n") == 0
    assert "the unrelated PyPI distribution 'geotypes'" in done.stderr
