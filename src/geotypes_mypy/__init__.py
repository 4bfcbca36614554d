"""geotypes_mypy: the mypy plugin that checks geometric semantics while type checking.

Enable it with ``plugins = ["geotypes_mypy"]`` in any mypy configuration. mypy
calls :func:`plugin` with its version; an unsupported mypy is refused with a
message naming the supported range.
"""

from __future__ import annotations

import sys

from mypy.plugin import Plugin

__all__ = ["MYPY_RANGE", "plugin"]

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
    from geotypes_mypy._plugin import GeotypesPlugin

    return GeotypesPlugin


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
