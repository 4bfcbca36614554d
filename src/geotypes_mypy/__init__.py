"""geotypes_mypy: the mypy plugin that checks geometric semantics while type checking.

Enable it with ``plugins = ["geotypes_mypy"]`` in any mypy configuration. mypy
calls :func:`plugin` with its version; an unsupported mypy is refused with a
message naming the supported range, and so is a ``geotypes`` import package that
is not ours (the unrelated PyPI distribution ``geotypes`` uses the same name).
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

from mypy.plugin import Plugin

__all__ = ["DISTRIBUTION", "MYPY_RANGE", "plugin"]

#: Our distribution's name on PyPI (the import packages are ``geotypes`` and ``geotypes_mypy``).
DISTRIBUTION = "geotypes-rigid"

#: The supported mypy versions: from (inclusive) and up to (exclusive).
MYPY_RANGE: tuple[tuple[int, int], tuple[int, int]] = ((1, 19), (3, 0))


def _major_minor(version: str) -> tuple[int, int]:
    parts = version.split("+")[0].split(".")
    digits = ["".join(c for c in part if c.isdigit()) or "0" for part in parts[:2]]
    while len(digits) < 2:
        digits.append("0")
    return int(digits[0]), int(digits[1])


def plugin(version: str) -> type[Plugin]:
    """mypy's entry point: the plugin class, or a clear refusal of this mypy."""
    low, high = MYPY_RANGE
    if not low <= _major_minor(version) < high:
        sys.exit(
            f"geotypes_mypy: mypy {version} is not supported; geotypes needs mypy "
            f">={low[0]}.{low[1]},<{high[0]}.{high[1]}. Install a supported mypy, e.g. "
            f"pip install 'mypy>={low[0]}.{low[1]},<{high[0]}'."
        )
    problem = _foreign_geotypes()
    if problem is not None:
        sys.exit(problem)
    from geotypes_mypy._plugin import GeotypesPlugin

    return GeotypesPlugin


def _foreign_geotypes() -> str | None:
    """A one-line refusal if the ``geotypes`` that Python imports is not ours, else None.

    PyPI's ``geotypes`` (a geospatial toolkit) installs an import package of the same
    name: beside ours it shadows or overwrites it, and the plugin would fail later on a
    missing ``geotypes.rules``. Found without importing it (it pulls in pandas).
    """
    try:
        spec = importlib.util.find_spec("geotypes")
    except (ImportError, ValueError):
        spec = None
    origin = Path(spec.origin) if spec is not None and spec.origin else None
    if origin is not None and origin.name == "__init__.py":
        package = origin.parent
        try:
            ours = _MARKER in (package / "__init__.py").read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            ours = False
        if ours and (package / "rules.py").is_file():
            return None
    where = origin.parent if origin is not None else "nowhere"
    return (
        f"geotypes_mypy: the 'geotypes' package Python imports ({where}) is not the one of "
        f"{DISTRIBUTION}: the unrelated PyPI distribution 'geotypes' (a geospatial toolkit) "
        f"uses the same import name; run: pip uninstall geotypes && pip install "
        f"--force-reinstall {DISTRIBUTION}"
    )


#: A line of our ``geotypes/__init__.py`` (its docstring's first words).
_MARKER = "geotypes: geometric relations between rigid bodies"


def __getattr__(name: str) -> str:
    """``__version__``: the release and a fingerprint of the sources and settings.

    Computed afresh on each look-up, so mypy's daemon, which compares it between
    runs, restarts after an edit of the rules table or of ``[tool.geotypes]``
    (see ``geotypes_mypy._config.fingerprint``).
    """
    if name == "__version__":
        from geotypes_mypy._config import fingerprint

        return f"0.1.0+{fingerprint()}"
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
