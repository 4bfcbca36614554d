"""The one exception of geotypes: a broken semantic constraint.

Kept apart from the numeric runtime (no numpy) so that the rules table, the
runtime and the plugin can all speak of it.
"""

from __future__ import annotations


class SemanticError(ValueError):
    """An operation's semantic constraint is broken, or a name is invalid.

    ``str(error)`` is the exact text the mypy plugin reports for the same
    mistake. ``code`` is the plugin's error code (``geo-point``, ``geo-body``,
    ...); ``operation`` the operation label (``PositionCoord.change_point``);
    ``expected`` and ``given`` the two names that differ (``None`` where the
    mistake is not a pair of names).
    """

    def __init__(
        self,
        message: str,
        *,
        code: str,
        operation: str,
        expected: str | None = None,
        given: str | None = None,
    ) -> None:
        super().__init__(message)
        self.code = code
        self.operation = operation
        self.expected = expected
        self.given = given


# Shown as geotypes.SemanticError in tracebacks: the public name, not this module.
SemanticError.__module__ = "geotypes"


class MissingArgumentsError(SemanticError, TypeError):
    """A call without arguments the operation needs for a reason the table explains
    (``LinearAccelerationCoord.inverse()``: the Coriolis term). A TypeError too, as
    Python's own missing-argument error is; ``code`` is ``geo-kind``."""
