"""mypy error codes, one per family of the rules table (``geo-point``, ...)."""

from __future__ import annotations

from typing import Final

from mypy.errorcodes import ErrorCode

from geotypes.rules import CODES

#: Each code of ``geotypes.rules.CODES`` as a mypy ErrorCode, by name.
ERROR_CODES: Final[dict[str, ErrorCode]] = {
    code.name: ErrorCode(code.name, code.description, "geotypes", code.default_enabled)
    for code in CODES
}

PLUGIN: Final = ERROR_CODES["geo-plugin"]
KIND: Final = ERROR_CODES["geo-kind"]
NAME: Final = ERROR_CODES["geo-name"]
UNCHECKED: Final = ERROR_CODES["geo-unchecked"]
