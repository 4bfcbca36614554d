"""A hook that meets something unexpected reports geo-plugin and mypy carries on."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

BROKEN_PLUGIN = """
import geotypes_mypy._construct as construct
import geotypes_mypy._plugin as plugin_module
from geotypes_mypy import plugin as real_plugin


def explode(*args, **kwargs):
    raise RuntimeError("simulated bug")


plugin_module.operation_result = explode
plugin_module.constructed = explode
plugin = real_plugin
"""

PROGRAM = """
from geotypes import PositionCoord

p = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
q = PositionCoord("e2", "C", "e1", "C", "r", [0.5, 0.0, 0.0])
r = p.change_point(q)
x: int = "not an int"
"""


def test_hook_exception_becomes_a_diagnostic(tmp_path: Path) -> None:
    (tmp_path / "broken_plugin.py").write_text(BROKEN_PLUGIN)
    (tmp_path / "program.py").write_text(PROGRAM)
    (tmp_path / "mypy.ini").write_text(f"[mypy]\nplugins = {tmp_path / 'broken_plugin.py'}\n")
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy",
            "--config-file",
            str(tmp_path / "mypy.ini"),
            "--cache-dir",
            str(tmp_path / "cache"),
            "--no-error-summary",
            str(tmp_path / "program.py"),
        ],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    output = done.stdout + done.stderr
    assert done.returncode == 1, output
    assert "Traceback" not in output, output
    assert "INTERNAL ERROR" not in output, output
    lines = output.splitlines()
    # the constructors and the operation each degrade to a diagnostic at their line
    assert any(":4: error: geotypes plugin: internal error" in line for line in lines), output
    assert any(
        ":6: error: geotypes plugin: internal error" in line and "[geo-plugin]" in line
        for line in lines
    ), output
    assert "simulated bug" in output
    # and the rest of the program is still checked
    assert any(":7: error: Incompatible types in assignment" in line for line in lines), output
