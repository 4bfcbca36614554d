"""Drawings of a ``RelationGraph``: text, Graphviz DOT and Mermaid (no dependency),
and files through Graphviz (the optional ``graph`` extra).

One cluster per body holds its points and orientation frames; relations are
edges labelled with their kind, coordinate frame and source; static edges are
solid, dynamic ones dashed, coincidence steps dotted, a derivation bold, and
relations in conflict (a cycle whose residual is not zero) and refused relations
(given to the drawing, numbered below zero) red.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from geotypes import rules
from geotypes.graph._plan import RIGID, Index, Plan, Rel

__all__ = ["Drawing", "RenderError", "draw_dot", "draw_mermaid", "draw_text", "render_file"]

#: A residual above this (metres, radians, ...) draws a cycle's relations red.
CONFLICT = 1e-9


class RenderError(RuntimeError):
    """``render`` needs the graphviz package and the Graphviz binary."""


@dataclass(frozen=True)
class Node:
    key: str  # "b:Tool", "p:tcp", "o:t"
    label: str
    shape: str  # "body" | "point" | "frame"


@dataclass(frozen=True)
class Edge:
    source: str
    target: str
    label: str
    style: str  # "solid" | "dashed" | "dotted"
    bold: bool = False
    red: bool = False


@dataclass
class Drawing:
    """What every drawing shows, in insertion order."""

    clusters: dict[str, list[Node]] = field(default_factory=dict)
    loose: list[Node] = field(default_factory=list)
    edges: list[Edge] = field(default_factory=list)
    lines: list[str] = field(default_factory=list)  # the text description

    @classmethod
    def of(
        cls,
        entries: Mapping[int, Any],
        index: Index,
        plan: Plan | None,
        diagnostics: Sequence[Any],
    ) -> Drawing:
        drawing = cls()
        used = set(plan.entries) if plan is not None else set()
        red = {
            cited
            for d in diagnostics
            if any(v > CONFLICT for v in getattr(d, "residual", {}).values())
            for cited in d.relations
        }
        placed: set[str] = set()

        def place(key: str, label: str, shape: str, body: str | None) -> None:
            if key in placed:
                return
            placed.add(key)
            node = Node(key, label, shape)
            if body is None:
                drawing.loose.append(node)
            else:
                drawing.clusters.setdefault(body, []).append(node)

        def body_node(body: str) -> str:
            place(f"b:{body}", body, "body", body)
            return f"b:{body}"

        def point_node(point: str) -> str:
            fixed = index.points.get(point)
            if fixed is not None:
                body_node(fixed[0])
            place(f"p:{point}", point, "point", fixed[0] if fixed else None)
            return f"p:{point}"

        def frame_node(frame: str) -> str:
            fixed = index.frames.get(frame)
            if fixed is not None:
                body_node(fixed[0])
            place(f"o:{frame}", f"[{frame}]", "frame", fixed[0] if fixed else None)
            return f"o:{frame}"

        for number, entry in entries.items():
            if entry.what == "attach":
                body_node(entry.body)
                for point in entry.points:
                    point_node(point)
                for frame in entry.frames:
                    frame_node(frame)
                drawing.lines.append(
                    f"attach {entry.body}: points {', '.join(entry.points) or '-'}; "
                    f"orientation frames {', '.join(f'[{f}]' for f in entry.frames) or '-'}"
                )
                continue
            rel: Rel = entry.rel
            bold = number in used
            shown = _show(rel)
            if entry.what == "rigid":
                drawing.edges.append(
                    Edge(body_node(rel.names[0]), body_node(rel.names[1]), "rigid", "solid", bold)
                )
                drawing.lines.append(f"{shown}: zero twist (declared)")
                continue
            family = rel.kind.removesuffix("Coord")
            coord = rel.get("coord_frame")
            label = _words(family)
            if family == "Pose":
                frames = rel.slot("orientation_frame"), rel.slot("ref_orientation_frame")
                label += f" [{frames[0]}] w.r.t. [{frames[1]}]"
            elif family in (
                "Twist",
                "Wrench",
                "Torque",
                "LinearVelocity",
                "LinearAcceleration",
                "SpatialAcceleration",
                "SpecificForce",
            ):
                label += f" at {rel.slot('point')}"
            if coord is not None and family not in ("Pose", "Orientation"):
                label += f" in [{coord}]"
            if entry.source:
                label += f"\n{entry.source}"
            if family in ("Position", "Pose"):
                ends = (point_node(rel.slot("point")), point_node(rel.slot("ref_point")))
                for frame in (rel.get("orientation_frame"), rel.get("ref_orientation_frame")):
                    if frame is not None:
                        frame_node(frame)
            elif family == "Orientation":
                ends = (
                    frame_node(rel.slot("orientation_frame")),
                    frame_node(rel.slot("ref_orientation_frame")),
                )
            else:  # gravity, of one body: a loop on it
                body = rel.get("body") or rel.slot("ref_body")
                ends = (body_node(body), body_node(rel.slot("ref_body")))
            if coord is not None:
                frame_node(coord)
            style = "solid" if entry.static else "dashed"
            conflict = shown in red or number < 0  # in a cycle that does not close, or refused
            drawing.edges.append(Edge(*ends, label, style, bold, conflict))
            extra = (", static" if entry.static else "") + (
                f", source: {entry.source}" if entry.source else ""
            )
            drawing.lines.append(f"{shown}{extra}")
        if plan is not None:
            for step in plan.steps:
                if step.how == "coincide":
                    point = step.rel.slot(
                        "point" if step.op and step.op[1] == "as_point_of" else "ref_point"
                    )
                    drawing.edges.append(
                        Edge(
                            point_node(point),
                            body_node(step.extra[0]),
                            f"coincidence: {point} as a point of {step.extra[0]}",
                            "dotted",
                            True,
                        )
                    )
        return drawing


def _words(family: str) -> str:
    return "".join(" " + c.lower() if c.isupper() else c for c in family).strip()


def _show(rel: Rel) -> str:
    if rel.kind == RIGID:
        return f"rigid({', '.join(rules.quote(n) for n in rel.names)})"
    return f"{rel.kind}({', '.join(rules.quote(n) for n in rel.names)})"


def draw_text(drawing: Drawing) -> str:
    lines = [f"RelationGraph: {len(drawing.edges)} relations, {len(drawing.clusters)} bodies"]
    for body, nodes in drawing.clusters.items():
        points = [n.label for n in nodes if n.shape == "point"]
        frames = [n.label for n in nodes if n.shape == "frame"]
        lines.append(
            f"  body {body}: points {', '.join(points) or '-'}; "
            f"orientation frames {', '.join(frames) or '-'}"
        )
    if drawing.loose:
        lines.append("  not fixed to a body: " + ", ".join(n.label for n in drawing.loose))
    lines += [f"  {line}" for line in drawing.lines]
    return "\n".join(lines) + "\n"


def _dot_id(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _dot_label(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


_DOT_SHAPES = {
    "body": 'shape=box, style="rounded,filled", fillcolor="#eeeeee"',
    "point": "shape=ellipse",
    "frame": "shape=box",
}


def _dot_node(node: Node) -> str:
    return f"{_dot_id(node.key)} [label={_dot_label(node.label)}, {_DOT_SHAPES[node.shape]}];"


def draw_dot(drawing: Drawing) -> str:
    lines = [
        "digraph RelationGraph {",
        "  rankdir=LR;",
        '  node [fontname="Helvetica", fontsize=11];',
        '  edge [fontname="Helvetica", fontsize=9];',
    ]
    for number, (body, nodes) in enumerate(drawing.clusters.items()):
        lines.append(f"  subgraph cluster_{number} {{")
        lines.append(f"    label={_dot_label(body)};")
        for node in nodes:
            lines.append(f"    {_dot_node(node)}")
        lines.append("  }")
    for node in drawing.loose:
        lines.append(
            f"  {_dot_id(node.key)} [label={_dot_label(node.label)}, {_DOT_SHAPES[node.shape]}];"
        )
    for edge in drawing.edges:
        attrs = [f"label={_dot_label(edge.label)}", f"style={edge.style}"]
        if edge.bold:
            attrs.append("penwidth=2.5")
        if edge.red:
            attrs.append("color=red, fontcolor=red")
        lines.append(f"  {_dot_id(edge.source)} -> {_dot_id(edge.target)} [{', '.join(attrs)}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _mermaid_text(text: str) -> str:
    return '"' + text.replace('"', "#quot;").replace("\n", "<br/>") + '"'


_MERMAID_SHAPES = {"body": ("([", "])"), "point": ("((", "))"), "frame": ("[", "]")}


def draw_mermaid(drawing: Drawing) -> str:
    ids: dict[str, str] = {}

    def node_id(key: str) -> str:
        return ids.setdefault(key, f"n{len(ids)}")

    lines = ["flowchart LR"]
    for number, (body, nodes) in enumerate(drawing.clusters.items()):
        lines.append(f"  subgraph c{number} [{_mermaid_text(body)}]")
        for node in nodes:
            opening, closing = _MERMAID_SHAPES[node.shape]
            lines.append(f"    {node_id(node.key)}{opening}{_mermaid_text(node.label)}{closing}")
        lines.append("  end")
    for node in drawing.loose:
        opening, closing = _MERMAID_SHAPES[node.shape]
        lines.append(f"  {node_id(node.key)}{opening}{_mermaid_text(node.label)}{closing}")
    styles = []
    for number, edge in enumerate(drawing.edges):
        arrow = "==>" if edge.bold else ("-->" if edge.style == "solid" else "-.->")
        lines.append(
            f"  {node_id(edge.source)} {arrow}|{_mermaid_text(edge.label)}| {node_id(edge.target)}"
        )
        if edge.red:
            styles.append(f"  linkStyle {number} stroke:red,color:red")
        elif edge.style == "dotted":
            styles.append(f"  linkStyle {number} stroke-dasharray:2 2")
        elif edge.style == "dashed" and edge.bold:
            styles.append(f"  linkStyle {number} stroke-dasharray:6 3")
    return "\n".join(lines + styles) + "\n"


_INSTALL = (
    "RelationGraph.render needs the graphviz Python package and the Graphviz binary "
    "(`pip install 'geotypes-rigid[graph]'` and `apt-get install graphviz` or `brew install "
    "graphviz`); without them, to_dot() gives the DOT text to render elsewhere"
)


def render_file(dot: str, path: str) -> str:
    """Render DOT text to ``path``; the format is the file's suffix (svg, png, pdf, ...)."""
    try:
        import graphviz  # type: ignore[import-untyped, import-not-found, unused-ignore]
    except ImportError as error:
        raise RenderError(f"{_INSTALL} ({error})") from None
    target = Path(path)
    fmt = target.suffix.lstrip(".") or "svg"
    try:
        data = graphviz.Source(dot).pipe(format=fmt)
    except graphviz.ExecutableNotFound as error:
        raise RenderError(f"{_INSTALL} ({error})") from None
    target.write_bytes(data)
    return str(target)
