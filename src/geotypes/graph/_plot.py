"""Pictures of where things are: a graph's frames, twists and wrenches, drawn in 3D.

``RelationGraph.plot(root)`` draws the axes of every frame a stored pose names, at its
pose w.r.t. ``root`` (each derived by the graph, so nothing is converted by hand), and
every stored twist and wrench as two arrows at its point: the linear velocity and the
angular velocity, or the force and the torque, expressed in ``root``'s frame by the
graph (its numbers are never reordered by hand: [v; w] and [f; t] are the table's).

matplotlib is an optional extra (``pip install 'geotypes-rigid[plot]'``), imported
only here. Each drawn artist carries a ``gid`` (``"frame tcp x"``, ``"origin tcp"``,
``"twist tcp linear"``, ...) so that tests and users can find it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from geotypes._frame import Frame
from geotypes._relations import PoseCoord, TwistCoord, WrenchCoord

if TYPE_CHECKING:
    from geotypes.graph._store import RelationGraph

__all__ = ["plot"]

_INSTALL = "pip install 'geotypes-rigid[plot]'"
#: The colours of the x, y and z axes (red, green, blue, as RViz and pytransform3d).
AXIS_COLOURS = ("tab:red", "tab:green", "tab:blue")
#: The colours of the two parts of a twist or a wrench.
ARROW_COLOURS = {"linear": "tab:purple", "angular": "tab:orange"}
PARTS = {"TwistCoord": ("linear", "angular"), "WrenchCoord": ("force", "torque")}


@dataclass(frozen=True)
class Placed:
    """A frame (point, orientation frame, body) and its poses (N, 4, 4) w.r.t. the root."""

    point: str
    orientation_frame: str
    body: str
    transforms: np.ndarray[Any, Any]

    @property
    def label(self) -> str:
        if self.point == self.orientation_frame:
            return self.point
        return f"({self.point}, [{self.orientation_frame}])"


@dataclass(frozen=True)
class Arrows:
    """A twist or a wrench at its point: origins and the two vectors (N, 3), in the root's axes."""

    kind: str
    point: str
    body: str
    ref_body: str
    origins: np.ndarray[Any, Any]
    first: np.ndarray[Any, Any]
    second: np.ndarray[Any, Any]


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        raise ImportError(f"RelationGraph.plot needs matplotlib: {_INSTALL}") from None
    return plt


def _root_of(root: Frame[Any, Any] | str) -> Frame[Any, Any]:
    if isinstance(root, Frame):
        return root
    if isinstance(root, str):
        return Frame(root)
    raise TypeError(
        f"RelationGraph.plot: the root must be a Frame or a frame's name, given "
        f"{type(root).__name__}"
    )


def _queries(graph: RelationGraph) -> Any:
    """The graph, for its query methods (installed per kind, so unknown to mypy here)."""
    return graph


def frames_of(graph: RelationGraph) -> list[tuple[str, str, str]]:
    """Every frame (point, orientation frame, body) that a stored pose names, in order."""
    found: dict[tuple[str, str, str], None] = {}
    for relation in graph._objects.values():
        if isinstance(relation, PoseCoord):
            point, frame, body, ref_point, ref_frame, ref_body, _ = relation.names
            found[(ref_point, ref_frame, ref_body)] = None
            found[(point, frame, body)] = None
    return list(found)


def edges_of(graph: RelationGraph) -> list[tuple[tuple[str, str, str], tuple[str, str, str]]]:
    """The (reference frame, frame) of every stored pose."""
    found = []
    for relation in graph._objects.values():
        if isinstance(relation, PoseCoord):
            point, frame, body, ref_point, ref_frame, ref_body, _ = relation.names
            found.append(((ref_point, ref_frame, ref_body), (point, frame, body)))
    return found


def _merged_labels(frames: list[Placed], near: float) -> dict[str, str]:
    """One label per place: frames nearer than ``near`` share it ("link1, link2")."""
    groups: list[tuple[np.ndarray[Any, Any], list[str]]] = []
    for frame in frames:
        origin = frame.transforms[0, :3, 3]
        for where, names in groups:
            if np.linalg.norm(where - origin) <= near:
                names.append(frame.label)
                break
        else:
            groups.append((origin, [frame.label]))
    return {names[0]: "\n  ".join(names) for _, names in groups}


def placed(graph: RelationGraph, root: Frame[Any, Any]) -> list[Placed]:
    """Each frame's poses w.r.t. ``root``, derived by the graph (unreachable frames left out)."""
    out = []
    for point, frame, body in frames_of(graph):
        names = (point, frame, body, root.name, root.name, root.body)
        if names[:3] == names[3:]:  # the root itself
            out.append(Placed(point, frame, body, np.eye(4)[None]))
            continue
        if not graph.derivable("pose", *names):
            continue
        pose = _queries(graph).pose(*names)
        out.append(Placed(point, frame, body, np.asarray(pose).reshape(-1, 4, 4)))
    return out


def arrows(graph: RelationGraph, root: Frame[Any, Any]) -> list[Arrows]:
    """Each stored twist and wrench at its point, its parts expressed in ``root``'s frame."""
    out = []
    for relation in graph._objects.values():
        if not isinstance(relation, TwistCoord | WrenchCoord):
            continue
        kind = type(relation).__name__
        point, body, ref_body, _ = relation.names
        where = (point, body, root.name, root.body, root.name)
        query = "twist" if kind == "TwistCoord" else "wrench"
        names = (point, body, ref_body, root.name)
        if not (graph.derivable("position", *where) and graph.derivable(query, *names)):
            continue
        origins = np.asarray(_queries(graph).position(*where)).reshape(-1, 3)
        expressed = getattr(graph, query)(*names)  # the same relation, in root's frame
        first, second = (getattr(expressed, part)() for part in PARTS[kind])  # by the table
        vectors = [np.asarray(first).reshape(-1, 3), np.asarray(second).reshape(-1, 3)]
        count = max(len(origins), len(vectors[0]))
        out.append(
            Arrows(
                kind,
                point,
                body,
                ref_body,
                np.broadcast_to(origins, (count, 3)),
                np.broadcast_to(vectors[0], (count, 3)),
                np.broadcast_to(vectors[1], (count, 3)),
            )
        )
    return out


def plot(
    graph: RelationGraph,
    root: Frame[Any, Any] | str,
    ax: Any = None,
    *,
    scale: float | None = None,
) -> Any:
    """Draw ``graph``'s frames, twists and wrenches w.r.t. ``root``; the 3D Axes drawn on.

    Axes lengths are ``scale`` (default: an eighth of the scene's extent); each part of
    a twist or a wrench is scaled so that the longest arrow of that part is a third of
    the extent, its magnitude written beside it.
    """
    plt = _pyplot()
    base = _root_of(root)
    if ax is None:
        ax = plt.figure(figsize=(9.0, 7.0)).add_subplot(projection="3d")
    elif getattr(ax, "name", None) != "3d":
        raise TypeError(
            "RelationGraph.plot: ax must be a 3D Axes (fig.add_subplot(projection='3d'))"
        )
    frames = placed(graph, base)
    moving = arrows(graph, base)
    points = [t[:, :3, 3] for f in frames for t in [f.transforms]]
    points += [a.origins for a in moving]
    cloud = np.concatenate(points) if points else np.zeros((1, 3))
    extent = float(np.max(np.ptp(cloud, axis=0))) or 1.0
    length = scale if scale is not None else extent / 8
    seen: list[np.ndarray[Any, Any]] = [cloud]
    at = {(f.point, f.orientation_frame, f.body): f.transforms[0, :3, 3] for f in frames}
    for start, end in edges_of(graph):  # the stored poses: a robot's skeleton
        if start in at and end in at:
            ax.plot(
                *zip(at[start], at[end], strict=True),
                color="0.6",
                linewidth=1.0,
                gid=f"pose {end[0]} {start[0]}",
            )
    labels = _merged_labels(frames, extent / 12)
    for frame in frames:
        for k, transform in enumerate(frame.transforms):
            suffix = "" if k == 0 else f" {k}"
            origin = transform[:3, 3]
            ax.plot(
                *([c] for c in origin),
                "o",
                color="black",
                markersize=2.5,
                gid=f"origin {frame.label}{suffix}",
            )
            for axis in range(3):
                tip = origin + length * transform[:3, axis]
                seen.append(tip[None, :])
                ax.plot(
                    *zip(origin, tip, strict=True),
                    color=AXIS_COLOURS[axis],
                    linewidth=1.6,
                    gid=f"frame {frame.label} {'xyz'[axis]}{suffix}",
                )
            if k == 0 and frame.label in labels:
                text = f"  {labels[frame.label]}"
                ax.text(*origin, text, fontsize=8, va="top", gid=f"label {frame.label}")
    for arrow in moving:
        query = "twist" if arrow.kind == "TwistCoord" else "wrench"
        parts = PARTS[arrow.kind]
        for part, vectors, colour in zip(
            parts, (arrow.first, arrow.second), ARROW_COLOURS.values(), strict=True
        ):
            norms = np.linalg.norm(vectors, axis=-1)
            largest = float(np.max(norms))
            if largest == 0.0:
                continue
            factor = extent / 3 / largest
            for k, (origin, vector) in enumerate(zip(arrow.origins, vectors, strict=True)):
                suffix = "" if k == 0 else f" {k}"
                tip = origin + factor * vector
                seen.append(tip[None, :])
                ax.quiver(
                    *origin,
                    *(factor * vector),
                    color=colour,
                    arrow_length_ratio=0.15,
                    linewidth=2.0,
                    gid=f"{query} {arrow.point} {part} head{suffix}",
                )
                ax.plot(
                    *zip(origin, tip, strict=True),
                    color=colour,
                    linewidth=2.0,
                    gid=f"{query} {arrow.point} {part}{suffix}",
                )
                if k == 0:
                    on = "of" if query == "twist" else "on"
                    by = "w.r.t." if query == "twist" else "by"
                    text = f"{part} {on} {arrow.body} {by} {arrow.ref_body}\n"
                    text += f"at {arrow.point}, |{part[0]}| = {norms[0]:.3g}  "
                    ax.text(
                        *(origin + tip) / 2,
                        text,
                        fontsize=8,
                        color=colour,
                        ha="right",
                        gid=f"label {query} {arrow.point} {part}",
                    )
    _cube(ax, np.concatenate(seen))
    ax.set_xlabel(f"x [{base.name}]")
    ax.set_ylabel(f"y [{base.name}]")
    ax.set_zlabel(f"z [{base.name}]")
    ax.set_title(f"w.r.t. {base.name}|{base.body}, in the axes of [{base.name}]", fontsize=9)
    return ax


def _cube(ax: Any, cloud: np.ndarray[Any, Any]) -> None:
    """Equal scales on the three axes: a cube around everything drawn."""
    low, high = cloud.min(axis=0), cloud.max(axis=0)
    centre, half = (low + high) / 2, float(np.max(high - low)) / 2 or 0.5
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1.0, 1.0, 1.0))
