"""mypy error codes, one per family of the rules table (``geo-point``, ...)."""

from __future__ import annotations

from typing import Final

from mypy.errorcodes import ErrorCode
from mypy.nodes import Context

from geotypes.rules import CODES, format_unchecked_again

#: Each code of ``geotypes.rules.CODES`` as a mypy ErrorCode, by name.
ERROR_CODES: Final[dict[str, ErrorCode]] = {
    code.name: ErrorCode(code.name, code.description, "geotypes", code.default_enabled)
    for code in CODES
}

PLUGIN: Final = ERROR_CODES["geo-plugin"]
KIND: Final = ERROR_CODES["geo-kind"]
NAME: Final = ERROR_CODES["geo-name"]
UNCHECKED: Final = ERROR_CODES["geo-unchecked"]


# mypy drops a message repeated on one line (``Errors.remove_duplicates``), so two calls
# on a line that leave the same check to the runtime (``a.compose(b).compose(c)``) would
# give one geo-unchecked. The second and later calls on a line are named in their report;
# a call is told by its span, so mypy checking one call again (a loop's body, an overload's
# items) still gives one report per call.
_UNCHECKED_CALLS: dict[str, tuple[object, dict[tuple[int, str], list[tuple[int, ...]]]]] = {}


def distinct_unchecked(api: object, message: str, at: Context, call: Context) -> str:
    """``message`` as reported at ``at`` for the call ``call``: the same text for the
    first call on the line, naming the call for the others (see above)."""
    path = str(getattr(api, "path", ""))
    tree = getattr(api, "tree", None)  # a file checked anew (the daemon) starts afresh
    entry = _UNCHECKED_CALLS.get(path)
    if entry is None or entry[0] is not tree:
        if len(_UNCHECKED_CALLS) > 10_000:
            _UNCHECKED_CALLS.clear()
        entry = _UNCHECKED_CALLS[path] = (tree, {})
    calls = entry[1].setdefault((at.line, message), [])
    span = (call.line, call.column, call.end_line or 0, call.end_column or 0)
    if span not in calls:
        calls.append(span)
    nth = calls.index(span) + 1
    return message if nth == 1 else format_unchecked_again(message, nth)
