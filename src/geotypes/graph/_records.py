"""Graph records read strictly: ``RelationGraph.from_dict`` takes what ``to_dict`` writes.

A record is JSON data: booleans are ``true``/``false`` (never the string "false",
which ``bool()`` reads as true), names are strings, lists of names are lists (never a
string, which is a sequence of one-letter names), numbers are nested lists of
numbers, and every field is one ``to_dict`` writes (a misspelt ``"statc"`` is not
silently dropped). Anything else is a ``RecordError`` naming the item (its index),
the field, what was expected and what was given, before the graph is built; the
relations are constructed here too, so that a relation refusing its names or numbers
is named by its item.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from geotypes import _relations, rules
from geotypes._errors import SemanticError

__all__ = ["RecordError", "check"]

_OPERATION = "RelationGraph.from_dict"
_TOP = ("format", "version", "strict", "items")
_ATTACH = ("attach", "points", "orientation_frames")
_RIGID = ("rigid",)
_RELATION = ("kind", "names", "numbers", "static", "source")
_MISSING = object()


class RecordError(SemanticError):
    """A graph record ``from_dict`` cannot read; ``index`` (None: the record itself), ``field``."""

    def __init__(
        self,
        index: int | None,
        field: str,
        expected: str,
        given: object,
        why: str = "",
    ) -> None:
        shown = "nothing (the field is missing)" if given is _MISSING else _show(given)
        message = rules.format_graph_record(
            operation=_OPERATION,
            where="the record" if index is None else f"item {index}",
            field=repr(field),
            expected=expected,
            given=shown,
            why=f": {why}" if why else "",
        )
        super().__init__(
            message,
            code=rules.GRAPH_RECORD_CODE.name,
            operation=_OPERATION,
            expected=expected,
            given=shown,
        )
        self.index = index
        self.field = field


def _show(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _names(index: int, field: str, value: object, count: int | None = None) -> None:
    """A list of names (strings), of ``count`` names when given."""
    what = "a list of names" if count is None else f"a list of {count} names"
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise RecordError(index, field, f"{what} (strings)", value)
    if count is not None and len(value) != count:
        raise RecordError(index, field, what, value)


def _fields(index: int, item: Mapping[Any, Any], allowed: tuple[str, ...], what: str) -> None:
    for key in item:
        if key not in allowed:
            raise RecordError(
                index, str(key), f"absent: the fields of {what} are {', '.join(allowed)}", item[key]
            )


def _numbers(index: int, value: object) -> None:
    """Nested lists of real numbers (JSON numbers; ``true`` is not one)."""
    pending = [value]
    while pending:
        current = pending.pop()
        if isinstance(current, (list, tuple)):
            pending.extend(current)
        elif isinstance(current, bool) or not isinstance(current, (int, float)):
            raise RecordError(index, "numbers", "nested lists of numbers", value)


def _relation(index: int, item: Mapping[Any, Any]) -> None:
    _fields(index, item, _RELATION, "a relation")
    kind = item.get("kind", _MISSING)
    if not isinstance(kind, str) or kind not in rules.RELATIONS:
        raise RecordError(index, "kind", "the name of one of the relation classes", kind)
    relation = rules.RELATIONS[kind]
    names = item.get("names", _MISSING)
    _names(index, "names", names, len(relation.slots))
    assert isinstance(names, list)
    args: list[Any] = list(names)
    if relation.coordinate:
        numbers = item.get("numbers", _MISSING)
        if numbers is _MISSING:
            raise RecordError(index, "numbers", f"the numbers of the {kind}", numbers)
        _numbers(index, numbers)
        args.append(numbers)
    for field, types, expected in (
        ("static", (bool,), "true or false"),
        ("source", (str, type(None)), "a string or null"),
    ):
        value = item.get(field, False if field == "static" else None)
        if not isinstance(value, types):
            raise RecordError(index, field, expected, value)
    build: Any = getattr(_relations, kind)
    try:
        build(*args)
    except SemanticError as error:  # the names break a construction constraint
        raise RecordError(index, "names", f"names a {kind} accepts", names, str(error)) from error
    except (TypeError, ValueError) as error:  # the numbers are not the relation's
        raise RecordError(
            index, "numbers", f"the numbers of a {kind}", item["numbers"], str(error)
        ) from error


def check(data: object, format_name: str, version: int) -> None:
    """Refuse, with a ``RecordError``, a record that is not ``to_dict``'s data."""
    if not isinstance(data, Mapping):
        raise RecordError(
            None, "record", "a mapping (to_dict's data)", data, f"not a {format_name} record"
        )
    for key in data:
        if key not in _TOP:
            raise RecordError(
                None, str(key), f"absent: a record's fields are {', '.join(_TOP)}", data[key]
            )
    if data.get("format", _MISSING) != format_name:
        raise RecordError(
            None,
            "format",
            repr(format_name),
            data.get("format", _MISSING),
            f"not a {format_name} record",
        )
    found = data.get("version", _MISSING)
    if not isinstance(found, int) or isinstance(found, bool) or found != version:
        raise RecordError(None, "version", f"{version} (the supported version)", found)
    strict = data.get("strict", False)
    if not isinstance(strict, bool):
        raise RecordError(None, "strict", "true or false", strict)
    items = data.get("items", _MISSING)
    if not isinstance(items, list):
        raise RecordError(None, "items", "a list of items", items)
    for index, item in enumerate(items):
        if not isinstance(item, Mapping):
            raise RecordError(index, "item", "an object (a relation, attach or rigid)", item)
        if "attach" in item:
            _fields(index, item, _ATTACH, "an attach item")
            if not isinstance(item["attach"], str):
                raise RecordError(index, "attach", "a body name (a string)", item["attach"])
            for field in ("points", "orientation_frames"):
                if field in item:
                    _names(index, field, item[field])
        elif "rigid" in item:
            _fields(index, item, _RIGID, "a rigid item")
            _names(index, "rigid", item["rigid"], 2)
        else:
            _relation(index, item)
