"""The command lines stop quietly when their reader does (``python -m geotypes | head -3``)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent.parent
COMMANDS = {
    "geotypes": ["-m", "geotypes"],
    "geotypes.urdf names": ["-m", "geotypes.urdf", "names", str(ROOT / "examples" / "panda.urdf")],
}


@pytest.mark.parametrize("command", list(COMMANDS), ids=list(COMMANDS))
def test_a_closed_pipe_ends_the_command_without_a_traceback(command: str) -> None:
    read, write = os.pipe()
    os.close(read)  # the reader is gone before the command writes a byte
    try:
        done = subprocess.run(
            [sys.executable, *COMMANDS[command]],
            stdout=write,
            stderr=subprocess.PIPE,
            text=True,
            timeout=120,
            check=False,
        )
    finally:
        os.close(write)
    assert done.stderr == ""  # no BrokenPipeError traceback
    assert done.returncode == 1


@pytest.mark.parametrize("command", list(COMMANDS), ids=list(COMMANDS))
def test_an_open_pipe_gets_the_whole_output(command: str) -> None:
    done = subprocess.run(
        [sys.executable, *COMMANDS[command]],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""
    assert done.stdout.startswith(("geotypes-rigid ", '(\n    "Names of robot')), done.stdout[:80]
