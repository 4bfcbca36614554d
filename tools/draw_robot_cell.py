"""Draw the robot-cell example's relation graph to ``docs/robot_cell.svg`` (README picture).

``python tools/draw_robot_cell.py`` renders it with Graphviz (``pip install
'geotypes-rigid[graph]'`` and the Graphviz binary); the SVG starts with a comment holding
the SHA-256 of the DOT text it was drawn from, so ``tests/graph`` checks that the
picture is up to date without Graphviz (``--check`` does the same here).
"""

from __future__ import annotations

import argparse
import hashlib
import runpy
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))
SVG = ROOT / "docs" / "robot_cell.svg"
MARK = "<!-- geotypes robot_cell dot sha256: {} -->\n"


def dot_text() -> str:
    """The DOT text of the robot cell, with the tool-tip twist's derivation bold."""
    example = runpy.run_path(str(ROOT / "examples" / "robot_cell.py"))
    cell = example["build"]()
    text: str = cell.to_dot(highlight=("twist", "tcp", "Tool", "Part", "w"))
    return text


def mark(dot: str) -> str:
    return MARK.format(hashlib.sha256(dot.encode()).hexdigest())


def is_current() -> bool:
    return SVG.exists() and SVG.read_text(encoding="utf-8").startswith(mark(dot_text()))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if the SVG is stale")
    args = parser.parse_args(argv)
    if args.check:
        return 0 if is_current() else 1
    import graphviz  # type: ignore[import-untyped, import-not-found, unused-ignore]

    dot = dot_text()
    svg = graphviz.Source(dot).pipe(format="svg").decode()
    SVG.write_text(mark(dot) + svg, encoding="utf-8")
    print(f"wrote {SVG.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
