"""``python -m geotypes.urdf names robot.urdf -o robot_names.py``: the names module of a URDF."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from geotypes._cli import run
from geotypes.urdf._model import UrdfError
from geotypes.urdf._names import names_module
from geotypes.urdf._robot import load


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m geotypes.urdf", description="Tools for URDF robot descriptions."
    )
    commands = parser.add_subparsers(dest="command", required=True)
    names = commands.add_parser(
        "names", help="write a module of Final literal names for the URDF's links and joints"
    )
    names.add_argument("urdf", type=Path, help="the URDF file")
    names.add_argument("-o", "--output", type=Path, help="the module to write (default: stdout)")
    names.add_argument("--prefix", default="", help="a prefix for every link name")
    args = parser.parse_args(argv)
    try:
        model = load(args.urdf, prefix=args.prefix)
        command = f"python -m geotypes.urdf names {args.urdf.name}"
        if args.prefix:
            command += f" --prefix {args.prefix}"
        if args.output is not None:
            command += f" -o {args.output.name}"
        text = names_module(model, command=command)
    except (UrdfError, ValueError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    if args.output is None:
        sys.stdout.write(text)
        return 0
    try:
        args.output.write_text(text, encoding="utf-8")
    except OSError as error:
        print(
            f"error: cannot write {str(args.output)!r}: {error.strerror or error}", file=sys.stderr
        )
        return 1
    return 0


if __name__ == "__main__":
    run(main)
