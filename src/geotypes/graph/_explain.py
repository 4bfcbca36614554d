"""``RelationGraph.explain``: a plan written out as geotypes code.

The code builds the stored relations the plan reads (with their numbers, exactly:
``repr`` of a float round-trips) and applies the plan's operations one per line,
so that mypy with the plugin checks every step and running it gives the query's
numbers. The last line binds ``result``.

Names and sources come from bags, URDFs and records: in code they are Python
literals (``repr``), in comments and the docstring they are text only where
that text cannot end the comment or the string, else literals too.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

import numpy as np

from geotypes import rules
from geotypes.graph._plan import RIGID, Plan, Rel, describe, show, unfold

__all__ = ["explain_code"]


def _variable(rel: Rel, index: int) -> str:
    family = rel.kind.removesuffix("Coord")
    return re.sub(r"(?<!^)(?=[A-Z])", "_", family).lower() + f"_{index}"


def _literal(name: str) -> str:
    """A name as a Python literal (of the ``str`` it equals)."""
    return repr(str(name))


def _names(rel: Rel, names: tuple[str, ...] | None = None) -> str:
    return ", ".join(_literal(n) for n in (rel.names if names is None else names))


def _text(text: str) -> str:
    """Text for a comment: itself if it cannot end the line, else its literal."""
    return text if text.isprintable() else _literal(text)


def _docstring(text: str) -> str:
    """A docstring of ``text``: triple-quoted where that is the same string, else
    its literal."""
    lines = text.split("\n")
    plain = "\\" not in text and '"' not in text and all(line.isprintable() for line in lines)
    return f'"""{text}\n"""' if plain else _literal(text + "\n")


def _asked(query: Rel) -> tuple[str, ...]:
    """The query's names as asked: no pinned coordinate frame (it is implied)."""
    row = rules.RELATIONS[query.kind]
    if row.pinned is None:
        return query.names
    return tuple(n for s, n in zip(row.slots, query.names, strict=True) if s != row.pinned[0])


def _numbers(value: Any) -> str:
    return repr(np.asarray(value).tolist())


def explain_code(plan: Plan, kind: str, entries: Mapping[int, Any]) -> str:
    """The geotypes code of ``plan`` (a query of ``kind``)."""
    plan = unfold(plan)  # every relation of a folded chain, one compose per line
    query = plan.query
    doc = (
        f"RelationGraph.{kind}({_names(query, _asked(query))}): {plan.cost} operation"
        f"{'s' if plan.cost != 1 else ''}.\n\nThe {describe(query)}."
    )
    header = [_docstring(doc), ""]
    classes: set[str] = set()
    body: list[str] = []
    variables: list[str] = []
    for index, step in enumerate(plan.steps):
        name = _variable(step.rel, index)
        variables.append(name)
        if step.how == "load":
            entry = entries[step.entry]
            classes.add(step.rel.kind)
            args = _names(step.rel)
            if rules.RELATIONS[step.rel.kind].coordinate:
                args += ", " + _numbers(entry.relation)
            comment = "  # stored" + (", static" if entry.static else "")
            if entry.source:
                comment += f": {_text(entry.source)}"
            body.append(f"{name} = {step.rel.kind}({args}){comment}")
        elif step.how == "zero":
            classes.add(step.rel.kind)
            args = _names(step.rel)
            row = rules.RELATIONS[step.rel.kind]
            if row.coordinate:
                assert row.shape is not None
                args += ", " + repr([0.0] * row.shape[0])
            rigid = entries[step.entry].rel
            assert rigid is not None
            assert rigid.kind == RIGID
            body.append(f"{name} = {step.rel.kind}({args})  # {_text(show(rigid))}: a zero twist")
        elif step.how == "coincide":
            assert step.op is not None
            source = variables[step.args[0]]
            point_slot = "point" if step.op[1] == "as_point_of" else "ref_point"
            comment = (
                f"  # coincidence: the point of {_text(step.extra[0])} coinciding with "
                f"{_text(step.rel.slot(point_slot))}, at this instant"
            )
            body.append(f"{name} = {source}.{step.op[1]}({_literal(step.extra[0])}){comment}")
        else:
            assert step.op is not None
            owner, method = step.op
            op = rules.OPERATIONS[step.op]
            operands = [variables[a] for a in step.args]
            if op.classmethod:
                classes.add(owner)
                body.append(f"{name} = {owner}.{method}({', '.join(operands)})")
            else:
                body.append(f"{name} = {operands[0]}.{method}({', '.join(operands[1:])})")
    body.append(f"result = {variables[-1]}")
    imports = [f"from geotypes import {', '.join(sorted(classes))}"]
    return "\n".join(header + imports + ["", *body]) + "\n"
