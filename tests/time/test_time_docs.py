"""The time documentation says what the code does.

docs/time.md is the contract, copied (tests/test_design_copies.py compares it), and
tests/test_docs.py checks and runs the snippets of docs/time-guide.md as it does every
document's; here, each refusal code has its error class and the fields the table lists."""

from __future__ import annotations

from geotypes import rules
from geotypes.graph import _time_errors


def test_every_code_has_its_class_and_fields() -> None:
    classes = {cls.time_code: cls for cls in _time_errors.TimeError.__subclasses__()}
    assert set(classes) == {c.name for c in rules.TIME_CODES} == set(rules.TIME_FIELDS)
    assert set(rules.TIME_MESSAGES) == set(classes)
    for code, cls in classes.items():
        error = cls("message", operation="op")
        assert error.code == code
        for name in rules.TIME_FIELDS[code]:
            assert hasattr(error, name), (code, name)
