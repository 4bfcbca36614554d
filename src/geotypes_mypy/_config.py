"""The plugin's settings, read from ``[tool.geotypes]`` in the user's pyproject.toml.

The pyproject.toml is the one beside mypy's configuration file (which is itself
when mypy reads ``[tool.mypy]`` from it). Known settings:

``unchecked = "ignore" | "error"``
    ``"ignore"`` (the default) keeps ``geo-unchecked`` off unless the mypy
    configuration enables it (``enable_error_code = geo-unchecked``); ``"error"``
    reports it without that, a constraint left unchecked for want of literal names
    being an error. ``disable_error_code = geo-unchecked`` still turns it off.

An unknown key or a bad value stops mypy with a message naming the file, the key
and what is allowed. The settings are part of the plugin's ``report_config_data``
and of its :func:`fingerprint`, so changing them refreshes mypy's cache and
restarts mypy's daemon.
"""

from __future__ import annotations

import hashlib
import json
import sys
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Final

#: Each setting's allowed values; the first is the default.
ALLOWED: Final[dict[str, tuple[str, ...]]] = {"unchecked": ("ignore", "error")}

SECTION: Final = "[tool.geotypes]"


class SettingsError(Exception):
    """A ``[tool.geotypes]`` table the plugin cannot accept."""


@dataclass(frozen=True)
class Settings:
    """The plugin's settings; the defaults when there is no ``[tool.geotypes]``."""

    unchecked: str = "ignore"
    source: str | None = None  # the pyproject.toml they came from

    def as_data(self) -> dict[str, str]:
        """The settings that change diagnostics (for ``report_config_data``)."""
        data = asdict(self)
        del data["source"]
        return data


def _toml_loads(text: str) -> dict[str, Any]:
    if sys.version_info >= (3, 11):
        import tomllib

        return tomllib.loads(text)
    try:  # mypy itself depends on tomli on Python 3.10
        import tomli  # type: ignore[import-not-found, unused-ignore]
    except ImportError as error:  # pragma: no cover - tomli comes with mypy on 3.10
        message = "geotypes: reading pyproject.toml needs tomli on Python 3.10"
        raise SettingsError(message) from error
    loaded: dict[str, Any] = tomli.loads(text)
    return loaded


def pyproject_for(config_file: str | None) -> Path | None:
    """The pyproject.toml beside mypy's configuration file, if there is one."""
    if not config_file:
        return None
    config = Path(config_file)
    candidate = config if config.name == "pyproject.toml" else config.parent / "pyproject.toml"
    return candidate if candidate.is_file() else None


def parse(table: object, source: str) -> Settings:
    """Validate a ``[tool.geotypes]`` table."""
    where = f"{SECTION} in {source}"
    if not isinstance(table, dict):
        raise SettingsError(f"geotypes: {where} must be a table")
    unknown = sorted(set(table) - set(ALLOWED))
    if unknown:
        known = ", ".join(ALLOWED)
        raise SettingsError(
            f"geotypes: unknown setting{'s' if len(unknown) > 1 else ''} "
            f"{', '.join(repr(k) for k in unknown)} in {where}; known settings: {known}"
        )
    values: dict[str, str] = {}
    for key, value in table.items():
        allowed = ALLOWED[key]
        if value not in allowed:
            choices = " or ".join(json.dumps(a) for a in allowed)
            raise SettingsError(
                f"geotypes: {key} = {json.dumps(value)} in {where} is not allowed; use {choices}"
            )
        values[key] = value
    return Settings(**values, source=source)


def load(config_file: str | None) -> Settings:
    """The settings for a mypy run whose configuration file is ``config_file``."""
    path = pyproject_for(config_file)
    if path is None:
        return Settings()
    try:
        document = _toml_loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as error:
        raise SettingsError(f"geotypes: cannot read {path}: {error}") from error
    tool = document.get("tool", {})
    if not isinstance(tool, dict) or "geotypes" not in tool:
        return Settings()
    return parse(tool["geotypes"], str(path))


#: The settings of the plugin instance made last (mypy makes it just before it
#: takes the plugin's snapshot, see :func:`fingerprint`).
_current: Settings = Settings()


def load_or_exit(config_file: str | None) -> Settings:
    """:func:`load`, and apply the settings; a bad table stops mypy (exit status 2)."""
    global _current
    try:
        settings = load(config_file)
    except SettingsError as error:
        print(error, file=sys.stderr)
        sys.exit(2)
    apply(settings)
    _current = settings
    return settings


def apply(settings: Settings) -> None:
    """Make the settings take effect for this mypy run."""
    from geotypes.rules import CODES
    from geotypes_mypy._codes import UNCHECKED

    (table_code,) = (code for code in CODES if code.name == UNCHECKED.code)
    # mypy asks an error code's default_enabled when neither enable_error_code nor
    # disable_error_code names it. Each run makes a new plugin instance, so an
    # in-process mypy (an editor's) always runs with its own configuration's value.
    UNCHECKED.default_enabled = settings.unchecked == "error" or table_code.default_enabled


def _package_sources() -> list[Path]:
    import geotypes
    import geotypes_mypy

    files: list[Path] = []
    for package in (geotypes, geotypes_mypy):
        assert package.__file__ is not None
        files += sorted(Path(package.__file__).parent.glob("*.py"))
    return files


def fingerprint() -> str:
    """A hash of the plugin's and the rules table's sources on disk and the settings.

    mypy records a plugin module's ``__version__`` with the hash of its file, and
    its daemon restarts when either changes between two runs. Only
    ``geotypes_mypy/__init__.py`` is hashed by mypy, so the package's
    ``__version__`` is this, computed afresh on each look-up: an edit of the rules
    table (or of any module of either package) or of ``[tool.geotypes]`` then
    restarts ``dmypy``, which would otherwise go on with the table it imported.
    """
    digest = hashlib.sha256()
    for path in _package_sources():
        digest.update(path.name.encode())
        try:
            digest.update(path.read_bytes())
        except OSError:  # pragma: no cover - a file removed while mypy runs
            digest.update(b"?")
    digest.update(json.dumps(_current.as_data(), sort_keys=True).encode())
    return digest.hexdigest()[:16]
