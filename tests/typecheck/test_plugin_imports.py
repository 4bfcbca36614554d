"""The plugin loads on every mypy run: nothing heavy on its import path."""

from __future__ import annotations

import subprocess
import sys


def test_plugin_imports_no_numpy() -> None:
    code = (
        "import sys\n"
        "from geotypes_mypy import plugin\n"
        "import mypy.version\n"
        "plugin(mypy.version.__version__)\n"
        "import geotypes_mypy._plugin\n"
        "heavy = sorted(m for m in sys.modules if m.split('.')[0] in ('numpy', 'scipy'))\n"
        "print(heavy)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True
    )
    assert done.stdout.strip() == "[]", done.stdout
