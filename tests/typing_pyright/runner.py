"""Run basedpyright over a scratch project that reads the source tree's stubs."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

from .cases import ROOT

BASEDPYRIGHT = shutil.which("basedpyright", path=str(Path(sys.executable).parent)) or shutil.which(
    "basedpyright"
)


def run_pyright(directory: Path) -> list[dict[str, Any]]:
    """basedpyright's diagnostics on ``directory``, with the generated stubs as its stubPath.

    The stubs are copied in, so an installed copy of geotypes cannot shadow them.
    """
    assert BASEDPYRIGHT is not None
    typings = directory / "typings"
    shutil.copytree(ROOT / "stubs" / "geotypes-stubs", typings / "geotypes")
    config = {"typeCheckingMode": "standard", "stubPath": "typings", "include": ["."]}
    (directory / "pyrightconfig.json").write_text(json.dumps(config), encoding="utf-8")
    proc = subprocess.run(
        [BASEDPYRIGHT, "--outputjson", "--pythonpath", sys.executable, "-p", str(directory)],
        capture_output=True,
        text=True,
        check=False,
        timeout=300,
    )
    report = json.loads(proc.stdout)
    diagnostics: list[dict[str, Any]] = report["generalDiagnostics"]
    return diagnostics
