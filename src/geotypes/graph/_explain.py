"""``RelationGraph.explain``: a plan written out as geotypes code.

The code builds the stored relations the plan reads (with their numbers, exactly:
``repr`` of a float round-trips) and applies the plan's operations one per line,
so that mypy with the plugin checks every step and running it gives the query's
numbers. The last line binds ``result``.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

import numpy as np

from geotypes import rules
from geotypes.graph._plan import RIGID, Plan, Rel, describe

__all__ = ["explain_code"]


def _variable(rel: Rel, index: int) -> str:
    family = rel.kind.removesuffix("Coord")
    return re.sub(r"(?<!^)(?=[A-Z])", "_", family).lower() + f"_{index}"


def _names(rel: Rel) -> str:
    return ", ".join(rules.quote(n) for n in rel.names)


def _numbers(value: Any) -> str:
    return repr(np.asarray(value).tolist())


def explain_code(plan: Plan, kind: str, entries: Mapping[int, Any]) -> str:
    """The geotypes code of ``plan`` (a query of ``kind``)."""
    query = plan.query
    header = [
        f'"""RelationGraph.{kind}({_names(query)}): {plan.cost} operation'
        f"{'s' if plan.cost != 1 else ''}.",
        "",
        f"The {describe(query)}.",
        '"""',
        "",
    ]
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
                comment += f": {entry.source}"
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
            body.append(f"{name} = {step.rel.kind}({args})  # rigid({_names(rigid)}): a zero twist")
        elif step.how == "coincide":
            assert step.op is not None
            source = variables[step.args[0]]
            point_slot = "point" if step.op[1] == "as_point_of" else "ref_point"
            comment = (
                f"  # coincidence: the point of {step.extra[0]} coinciding with "
                f"{step.rel.slot(point_slot)}, at this instant"
            )
            body.append(f"{name} = {source}.{step.op[1]}({rules.quote(step.extra[0])}){comment}")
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
