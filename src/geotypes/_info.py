"""What is installed: the version, the runtime path and why, the optional parts found.

``geotypes.info()`` and ``python -m geotypes`` print it, so that a pure-Python runtime
(no C compiler at install, or ``GEOTYPES_PURE_PYTHON`` set) or a missing extra is never
a silent surprise. Standard library only; nothing optional is imported, only looked up.
"""

from __future__ import annotations

import importlib.metadata
import importlib.util
import os
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

#: Our distribution on PyPI (the import packages are geotypes and geotypes_mypy).
DISTRIBUTION = "geotypes-rigid"

#: Written by hatch_build.py at install, beside this module: how the accelerator build went.
BUILD_RECORD = Path(__file__).with_name("_build.txt")

#: The optional parts: (distribution, what it gives, the extra that installs it).
OPTIONAL: tuple[tuple[str, str, str], ...] = (
    ("scipy", "OrientationCoord.from_scipy / as_scipy", "scipy"),
    ("scipy-stubs", "as_scipy() typed Rotation, not Any", "pip install scipy-stubs"),
    ("rosbags", "geotypes.ros: reading and writing bags", "ros"),
    ("graphviz", "RelationGraph.render (with the Graphviz binary dot)", "graph"),
    ("matplotlib", "RelationGraph.plot, UrdfModel.plot", "plot"),
    ("pytransform3d", "an independent check of the URDF kinematics (tests)", "test"),
)


@dataclass(frozen=True)
class Runtime:
    """Which runtime runs the operations of single relations, and why."""

    accelerated: bool
    reason: str


def _pure_python_requested() -> bool:
    return os.environ.get("GEOTYPES_PURE_PYTHON", "") not in ("", "0")


def build_record() -> str | None:
    """The install's line about the accelerator (hatch_build.py), None if absent."""
    try:
        return BUILD_RECORD.read_text(encoding="utf-8").strip() or None
    except OSError:
        return None


def not_built_reason() -> str | None:
    """Why the accelerator is absent, when nobody asked for pure Python; else None."""
    if _pure_python_requested() or importlib.util.find_spec("geotypes._accel") is not None:
        return None
    record = build_record()
    if record is not None and record.startswith("built"):
        return None
    return record or "the accelerator was not built at install"


def runtime() -> Runtime:
    """The runtime in use and why (imports the numpy runtime)."""
    if _pure_python_requested():
        value = os.environ["GEOTYPES_PURE_PYTHON"]
        return Runtime(False, f"GEOTYPES_PURE_PYTHON={value} is set")
    import warnings

    with warnings.catch_warnings():  # a failed compile's warning: this report says it
        warnings.simplefilter("ignore", RuntimeWarning)
        from geotypes import _relation

    if _relation.accelerated:
        accel = sys.modules.get("geotypes._accel")
        where = getattr(accel, "__file__", "geotypes._accel")
        return Runtime(True, str(where))
    if importlib.util.find_spec("geotypes._accel") is not None:
        try:
            import geotypes._accel  # noqa: F401
        except ImportError as error:  # built for another Python or numpy
            return Runtime(False, f"the accelerator does not load: {error}")
    reason = not_built_reason() or "the accelerator was not built at install"
    return Runtime(False, reason)


def _version(distribution: str) -> str | None:
    try:
        return importlib.metadata.version(distribution)
    except importlib.metadata.PackageNotFoundError:
        return None


def report() -> str:
    """The text ``info()`` prints."""
    version = _version(DISTRIBUTION) or "(not installed as a distribution)"
    package = Path(__file__).parent
    state = runtime()
    path = "compiled accelerator" if state.accelerated else "pure Python"
    lines = [
        f"{DISTRIBUTION} {version}, import package geotypes at {package}",
        f"Python {sys.version.split()[0]}, numpy {_version('numpy')}, mypy {_version('mypy')}",
        f"runtime: {path} ({state.reason})",
    ]
    if not state.accelerated:
        lines.append(
            "  same names, messages, error codes and verdicts; slower single-relation "
            "operations; numbers may differ in the last bits"
        )
    lines.append("optional parts:")
    for distribution, gives, extra in OPTIONAL:
        found = _version(distribution)
        if distribution == "graphviz" and found is not None:
            dot = shutil.which("dot")
            found += f", binary dot at {dot}" if dot else ", binary dot NOT found"
        install = extra if extra.startswith("pip ") else f"pip install '{DISTRIBUTION}[{extra}]'"
        status = found if found is not None else f"missing ({install})"
        lines.append(f"  {distribution:<14} {status}: {gives}")
    return "\n".join(lines)


def info(file: TextIO | None = None) -> None:
    """Print the version, the runtime path and why, and the optional parts found."""
    print(report(), file=file if file is not None else sys.stdout)
