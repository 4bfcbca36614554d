"""Build hook: compile the optional accelerator ``geotypes._accel`` from ``src/geotypes/_accel.c``.

Wheels: the extension is compiled into the build directory and shipped as
``geotypes/_accel<EXT_SUFFIX>``; the wheel is then platform-specific. Editable installs:
it is compiled in place, beside ``_accel.c`` (git ignores it), where the ``.pth`` of
the editable wheel finds it. A failed compile (no compiler, no Python headers, no
numpy headers) warns and installs the pure-Python runtime, which is complete on its
own; ``GEOTYPES_PURE_PYTHON=1`` (a boolean, read as ``geotypes._env`` reads it) at build time
skips the compile. Either way the outcome is recorded in ``geotypes/_build.txt`` (one
line), which ``geotypes.info()`` reports and, after a failed compile, the runtime warns
about once at import: pip shows a build hook's warnings only under ``pip -v``.
"""

from __future__ import annotations

import importlib.util
import os
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path
from typing import Any

from hatchling.builders.hooks.plugin.interface import BuildHookInterface

SOURCE = Path("src", "geotypes", "_accel.c")
RECORD = "_build.txt"  # read by geotypes._info
ENV = Path("src", "geotypes", "_env.py")


def _env() -> Any:
    """``geotypes._env`` (stdlib only), loaded from its file: the package is not installed yet."""
    spec = importlib.util.spec_from_file_location("_geotypes_env", Path(__file__).parent / ENV)
    if spec is None or spec.loader is None:
        raise ImportError(f"geotypes: cannot load {ENV}")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def compile_accelerator(root: Path, out_dir: Path) -> Path:
    """Compile the extension into ``out_dir``; CalledProcessError or OSError if it fails."""
    import numpy  # the build requirement: its C headers

    suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    target = out_dir / f"_accel{suffix}"
    compiler = shlex.split(os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc")
    flags = ["-O2", "-fPIC", "-shared", "-ffp-contract=off", "-fno-strict-aliasing"]
    if sys.platform == "darwin":
        flags += ["-undefined", "dynamic_lookup"]
    command = [
        *compiler,
        *flags,
        f"-I{sysconfig.get_paths()['include']}",
        f"-I{numpy.get_include()}",
        str(root / SOURCE),
        "-o",
        str(target),
    ]
    subprocess.run(command, check=True, capture_output=True, text=True)
    return target


class AcceleratorBuildHook(BuildHookInterface):  # type: ignore[type-arg]
    """Compile ``geotypes._accel`` for the wheel (or in place for an editable install)."""

    temporary: Path | None = None

    def finalize(self, version: str, build_data: dict[str, Any], artifact_path: str) -> None:
        if self.temporary is not None:  # the wheel holds the extension now
            shutil.rmtree(self.temporary, ignore_errors=True)

    def initialize(self, version: str, build_data: dict[str, Any]) -> None:
        root = Path(self.root)
        editable = version == "editable"
        if editable:
            out_dir = root / SOURCE.parent
        else:
            out_dir = self.temporary = Path(tempfile.mkdtemp(prefix="geotypes-accel-"))
        outcome = self._compile(root, out_dir, editable, build_data)
        record = out_dir / RECORD
        record.write_text(outcome + "\n", encoding="utf-8")
        if not editable:
            build_data["force_include"][str(record)] = f"geotypes/{RECORD}"

    def _compile(
        self, root: Path, out_dir: Path, editable: bool, build_data: dict[str, Any]
    ) -> str:
        """Compile the accelerator if asked and possible; the line to record."""
        pure, problem = _env().flag("GEOTYPES_PURE_PYTHON")
        if problem:
            self.app.display_warning(f"geotypes: {problem}")
        if pure:
            self.app.display_info("geotypes: GEOTYPES_PURE_PYTHON is true: no accelerator")
            return "not built: GEOTYPES_PURE_PYTHON was set at install"
        if sys.platform == "win32":
            self.app.display_warning("geotypes: no accelerator on Windows: pure Python")
            return "not built: no accelerator on Windows"
        try:
            target = compile_accelerator(root, out_dir)
        except (ImportError, OSError, subprocess.CalledProcessError) as error:
            detail = (getattr(error, "stderr", None) or str(error)).strip()
            self.app.display_warning(
                "geotypes: the accelerator did not compile; installing the pure-Python "
                f"runtime (slower single-relation operations, same verdicts): {detail}"
            )
            first = detail.splitlines()[0] if detail else type(error).__name__
            return f"compile failed at install (no C compiler or headers?): {first}"
        build_data["pure_python"] = False
        build_data["infer_tag"] = True
        if not editable:
            build_data["force_include"][str(target)] = f"geotypes/{target.name}"
        return f"built at install: {target.name}"
