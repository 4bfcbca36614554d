"""Switches read from the environment, the usual way (stdlib only: the build hook
loads this file too, before geotypes is installed).

A boolean variable is true for ``1``, ``true``, ``yes``, ``on`` and false for ``0``,
``false``, ``no``, ``off`` or empty (any case, surrounding blanks ignored); unset is
false. Anything else is not guessed at: the default holds and the caller warns with
``problem``'s text, which names the variable and its value.
"""

from __future__ import annotations

import os
from collections.abc import Mapping

__all__ = ["PURE_PYTHON", "flag"]

#: The switch of the pure-Python runtime (no compiled accelerator).
PURE_PYTHON = "GEOTYPES_PURE_PYTHON"

_TRUE = frozenset({"1", "true", "yes", "on"})
_FALSE = frozenset({"0", "false", "no", "off", ""})


def flag(name: str, environ: Mapping[str, str] = os.environ) -> tuple[bool, str]:
    """The boolean value of ``name`` and, when its text is not a boolean, the warning
    to give (else ""); such a value counts as false (the default)."""
    value = environ.get(name)
    if value is None:
        return False, ""
    text = value.strip().lower()
    if text in _TRUE:
        return True, ""
    if text in _FALSE:
        return False, ""
    return False, (
        f"{name}={value!r} is not a boolean (1, true, yes, on or 0, false, no, off): "
        "ignored, as if unset"
    )
