"""How much the geotypes plugin adds to mypy's time: modules, projects, small files, the daemon.

Six workloads, each checked by mypy (strict) with and without the plugin, in
the same run, alternately, from config files in a scratch directory (the
project's configuration plays no part):

- **module**: one module of chained operations (2,000 by default):
  compositions, changes of point, reference point and coordinate frame,
  transforms and inverses over positions, orientations, poses, twists and
  wrenches, each result the subject (or argument) of later calls.
- **roles**: the same module written in roles (third edition): every name a
  ``NewType`` over ``str`` whose value comes from a configuration dict, as a
  node's frame ids from its parameters; and a module written in frames and roles:
  every relation built with ``of`` from frames whose ids are roles.
- **project**: a generated package of tens of modules (about 20,000 lines):
  user functions annotated with relation types (literal names) whose bodies
  are chains of operations, helpers generic over names (type variables) and
  generic user functions built on them, each module calling the functions of
  earlier modules, passing their results on.
- **daemon**: the project under ``dmypy``: a first ``dmypy run``, then a
  one-line edit in a function body and ``dmypy run`` again, repeatedly.
- **ports**: a package written the way the ports and examples are (40 modules by
  default): ``Frame`` constants and frames whose names are roles read from a
  configuration dict, a URDF robot typed by its generated names module
  (``UrdfModel[Link]``), helpers generic over names taking frames, user functions
  annotated with relation types (from ``FRAME_MAPPINGS``), ``RelationGraph``
  built and queried by frames, loops over frames and links; cold, and a
  ``dmypy run`` after a one-line edit.
- **small**: four of the repository's examples, each checked alone, cold: the
  plugin's fixed cost (its import, its hooks over the stdlib, numpy and scipy
  stubs) weighs most there.

Every call is semantically correct: the generators read each operation's
constraints and result from the rules table, and the code is executed once
(the runtime checks every constraint) before it is timed. mypy with the plugin
must report nothing; mypy without it loses the literal names of unannotated
variables and so reports some return types (counted in the table).

Cold runs are fresh processes with a fresh cache (Python's bytecode is cached
in the scratch directory, as an installed package has it compiled by pip, even
under ``PYTHONDONTWRITEBYTECODE``; an untimed first run of each variant
writes it); ``cpu`` is the user + system time of the mypy process (robust to
other load), ``wall`` the elapsed time. A daemon recheck is timed by the CPU
the daemon process spends on it (from ``/proc``) and by the client's wall time.
Ratios are of the medians; targets: at most 1.05, cold and for a daemon recheck.

    python benchmarks/bench_plugin.py                     # the table (5 runs each)
    python benchmarks/bench_plugin.py --quick             # 3 runs each (~10 min, quiet 2 cores)
    python benchmarks/bench_plugin.py --only project      # one workload
    python benchmarks/bench_plugin.py --profile 15 --only project   # the plugin's hot spots
"""

from __future__ import annotations

import argparse
import cProfile
import io
import itertools
import json
import os
import pstats
import random
import runpy
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import redirect_stdout
from dataclasses import dataclass, field
from pathlib import Path

from geotypes import rules

#: The operations in the module and their weights (owner, method, driver operand).
#: The driver is the chain's current value; the other operands are found among
#: earlier results when one fits, else constructed.
MIX: tuple[tuple[str, str, str, int], ...] = (
    ("PoseCoord", "compose", "self", 10),
    ("PoseCoord", "inverse", "self", 4),
    ("PoseCoord", "change_point", "self", 4),
    ("PoseCoord", "change_reference_point", "self", 3),
    ("PoseCoord", "transform", "position", 8),
    ("PoseCoord", "position", "self", 2),
    ("PoseCoord", "orientation", "self", 2),
    ("PositionCoord", "compose", "self", 8),
    ("PositionCoord", "change_point", "self", 6),
    ("PositionCoord", "change_reference_point", "self", 5),
    ("PositionCoord", "change_coordinate_frame", "self", 6),
    ("PositionCoord", "inverse", "self", 4),
    ("OrientationCoord", "compose", "self", 6),
    ("OrientationCoord", "inverse", "self", 3),
    ("OrientationCoord", "change_orientation_frame", "self", 2),
    ("OrientationCoord", "change_reference_orientation_frame", "self", 2),
    ("TwistCoord", "change_point", "self", 3),
    ("TwistCoord", "change_coordinate_frame", "self", 3),
    ("TwistCoord", "compose", "self", 1),
    ("TwistCoord", "inverse", "self", 1),
    ("TwistCoord", "power", "self", 2),
    ("WrenchCoord", "change_point", "self", 3),
    ("WrenchCoord", "change_coordinate_frame", "self", 3),
    ("WrenchCoord", "inverse", "self", 1),
)

#: Numbers for a constructed relation: all valid (identity rotations, zero vectors).
NUMBERS = {
    "PositionCoord": "Z3",
    "OrientationCoord": "I3",
    "PoseCoord": "I4",
    "TwistCoord": "Z6",
    "WrenchCoord": "Z6",
}

#: Names drawn from small pools, so that earlier results often fit later calls.
POOL = 6
OPS_PER_FUNCTION = 100
RECENT = 40  # how far back an argument is looked for

Names = dict[str, str]


def _fresh_name(slot: str, rng: random.Random) -> str:
    if "body" in slot:
        return f"B{rng.randrange(POOL)}"
    if "point" in slot:
        return f"p{rng.randrange(POOL)}"
    return f"f{rng.randrange(POOL)}"  # orientation and coordinate frames


@dataclass
class _Function:
    """One generated function: its lines and the relations its variables hold."""

    rng: random.Random
    lines: list[str] = field(default_factory=list)
    values: list[tuple[str, str, Names]] = field(default_factory=list)  # var, kind, names
    heads: dict[str, tuple[str, Names]] = field(default_factory=dict)
    count: int = 0
    roles: bool = False

    def _var(self) -> str:
        self.count += 1
        return f"x{self.count}"

    def fresh(self, kind: str, spec: Names) -> tuple[str, Names]:
        """A constructor call for ``kind`` with the names of ``spec``, the others drawn."""
        relation = rules.RELATIONS[kind]
        names = {slot: spec.get(slot) or _fresh_name(slot, self.rng) for slot in relation.slots}
        while "ref_body" not in spec and names.get("ref_body", "") == names.get("body"):
            names["ref_body"] = _fresh_name("ref_body", self.rng)  # a body on itself: odd
        if relation.pinned is not None:
            pinned, source = relation.pinned
            names[pinned] = names[source]
            if spec.get(pinned, names[source]) != names[source]:
                raise ValueError("unsatisfiable pinned frame")
        args = ", ".join(self.name(names[slot]) for slot in relation.slots)
        return f"{kind}({args}, {NUMBERS[kind]})", names

    def name(self, name: str) -> str:
        """A name in a constructor call: a literal, or (``roles``) the role's value."""
        return f"R_{name}" if self.roles else f'"{name}"'

    def find(self, kind: str, spec: Names) -> tuple[str, Names]:
        """The latest earlier result of ``kind`` that fits ``spec``, else a constructor call."""
        for var, value_kind, names in reversed(self.values[-RECENT:]):
            if value_kind == kind and all(names[slot] == name for slot, name in spec.items()):
                return var, names
        return self.fresh(kind, spec)

    def head(self, kind: str) -> tuple[str, Names]:
        if kind not in self.heads:
            expression, names = self.fresh(kind, {})
            var = self._var()
            self.lines.append(f"    {var} = {expression}")
            self.values.append((var, kind, names))
            self.heads[kind] = (var, names)
        return self.heads[kind]

    def operation(self, owner: str, method: str, driver: str) -> None:
        op = rules.OPERATIONS[(owner, method)]
        driver_var, driver_names = self.head(op.operand_kind(driver))
        operands: dict[str, tuple[str, Names]] = {driver: (driver_var, driver_names)}
        for operand in op.operands:
            if operand == driver:
                continue
            spec: Names = {}
            for c in op.constraints:
                for mine, theirs in ((c.given, c.expected), (c.expected, c.given)):
                    if mine[0] == operand and theirs[0] == driver:
                        spec[mine[1]] = driver_names[theirs[1]]
            operands[operand] = self.find(op.operand_kind(operand), spec)
        for c in op.constraints:  # the generator itself is checked here
            assert operands[c.given[0]][1][c.given[1]] == operands[c.expected[0]][1][c.expected[1]]
        args = [operands[p.name][0] if p.is_relation else "0.01" for p in op.params]
        var = self._var()
        self.lines.append(f"    {var} = {operands['self'][0]}.{method}({', '.join(args)})")
        if op.result.kind == "float":
            self.lines.append(f"    total += {var}")
            return
        names = dict(
            zip(
                rules.RELATIONS[op.result.kind].slots,
                (operands[o][1][slot] for o, slot in op.result.slots),
                strict=True,
            )
        )
        self.values.append((var, op.result.kind, names))
        self.heads[op.result.kind] = (var, names)


def _role_names() -> list[str]:
    """Every name the module generator draws (see ``_fresh_name``)."""
    return [f"{prefix}{i}" for prefix in ("B", "p", "f") for i in range(POOL)]


def _role_definitions() -> list[str]:
    """One role per name (``Role_p0 = NewType("Role_p0", str)``), its value from a
    configuration dict as a node reads its frame ids."""
    config = ", ".join(f'"{name}": "{name}"' for name in _role_names())
    out = ["", f"CONFIG: dict[str, str] = {{{config}}}"]
    for name in _role_names():
        out.append(f'Role_{name} = NewType("Role_{name}", str)')
        out.append(f'R_{name} = Role_{name}(CONFIG["{name}"])')
    return out


#: Frames of the frames-and-roles module: a role each (a frame id from configuration),
#: fixed to bodies of their own or shared (``Frame(Role_f3(CONFIG["f3"]), "B1")``).
FRAMES = 8

#: The statements of the frames-and-roles module, by the frames they take (a, b, c):
#: each correct by the contract's mapping of ``of`` (semantics.md, third edition).
FRAME_STATEMENTS = (
    "x = PoseCoord.of({a}, {b}, I4).compose(PoseCoord.of({b}, {c}, I4))",
    "x = PoseCoord.of({a}, {b}, I4).integrate(TwistCoord.of({a}, {b}, Z6, coord={a}), 0.01)",
    "x = PoseCoord.of({a}, {b}, I4).integrate(TwistCoord.of({a}, {b}, Z6, coord={b}), 0.01)",
    "x = PoseCoord.of({a}, {b}, I4).transform(PositionCoord.of({c}, {a}, Z3, coord={a}))",
    "x = PositionCoord.of({a}, {b}, Z3, coord={c}).change_coordinate_frame("
    "OrientationCoord.of({c}, {b}, I3))",
    "x = PositionCoord.of({a}, {b}, Z3).compose(PositionCoord.of({b}, {c}, Z3, coord={b}))",
    "x = TwistCoord.of({a}, {b}, Z6, coord={c}).change_coordinate_frame("
    "OrientationCoord.of({c}, {a}, I3))",
    "x = OrientationCoord.of({a}, {b}, I3).compose(OrientationCoord.of({b}, {c}, I3))",
    "x = WrenchCoord.of({a}, {b}, Z6, coord={c}).change_coordinate_frame("
    "OrientationCoord.of({c}, {b}, I3))",
    "x = PoseCoord.of({a}, {b}, I4).inverse().compose(PoseCoord.of({a}, {c}, I4))",
)


def generate_frames(operations: int, seed: int = 2013) -> str:
    """A module written in frames and roles: every frame id a role whose value comes
    from a configuration dict, every relation built with ``of`` from frames."""
    rng = random.Random(seed)
    config = ", ".join(f'"f{i}": "frame_{i}"' for i in range(FRAMES))
    out = [
        '"""Generated by benchmarks/bench_plugin.py: frames and roles."""',
        "",
        "from typing import NewType",
        "",
        "import numpy as np",
        "",
        "from geotypes import (",
        "    Frame, OrientationCoord, PoseCoord, PositionCoord, TwistCoord, WrenchCoord,",
        ")",
        "",
        "Z3 = np.zeros(3)",
        "Z6 = np.zeros(6)",
        "I3 = np.eye(3)",
        "I4 = np.eye(4)",
        f"CONFIG: dict[str, str] = {{{config}}}",
    ]
    for i in range(FRAMES):
        body = f', "B{i // 2}"' if i % 2 else ""  # every other frame on a shared body
        out.append(f'Role_f{i} = NewType("Role_f{i}", str)')
        out.append(f'F{i} = Frame(Role_f{i}(CONFIG["f{i}"]){body})')
    functions = []
    for index in range(0, operations, OPS_PER_FUNCTION):
        name = f"chain_{index // OPS_PER_FUNCTION}"
        functions.append(name)
        out += ["", f"def {name}() -> None:"]
        for number in range(min(OPS_PER_FUNCTION, operations - index)):
            a, b, c = (f"F{i}" for i in rng.sample(range(FRAMES), 3))
            statement = rng.choice(FRAME_STATEMENTS).format(a=a, b=b, c=c)
            out.append(f"    x{number}" + statement.removeprefix("x"))
    out += ["", "", "def main() -> None:", *(f"    {name}()" for name in functions), ""]
    out += ['if __name__ == "__main__":', "    main()", ""]
    return "\n".join(out)


def generate(operations: int, seed: int = 2013, roles: bool = False) -> str:
    """The source of a module with ``operations`` chained, semantically correct calls
    (``roles``: every name a role)."""
    rng = random.Random(seed)
    population = [(owner, method, driver) for owner, method, driver, _ in MIX]
    weights = [weight for *_, weight in MIX]
    out = [
        '"""Generated by benchmarks/bench_plugin.py: chained, correct geotypes operations."""',
        "",
        "import numpy as np",
        "",
        "from geotypes import OrientationCoord, PoseCoord, PositionCoord, TwistCoord, WrenchCoord",
        "",
        "Z3 = np.zeros(3)",
        "Z6 = np.zeros(6)",
        "I3 = np.eye(3)",
        "I4 = np.eye(4)",
        "",
    ]
    if roles:
        out[2:2] = ["from typing import NewType", ""]
        out += _role_definitions()
    functions = []
    for index in range(0, operations, OPS_PER_FUNCTION):
        function = _Function(rng, roles=roles)
        for _ in range(min(OPS_PER_FUNCTION, operations - index)):
            function.operation(*rng.choices(population, weights)[0])
        name = f"chain_{index // OPS_PER_FUNCTION}"
        functions.append(name)
        out += ["", f"def {name}() -> float:", "    total = 0.0", *function.lines]
        out += ["    return total", ""]
    out += ["", "def main() -> None:", *(f"    {name}()" for name in functions), ""]
    out += ['if __name__ == "__main__":', "    main()", ""]
    return "\n".join(out)


# ---------------------------------------------------------------- the project

PACKAGE = "bench_project"

#: Helpers generic over names, as users write them (one module the others import).
HELPERS = '''\
"""Generated by benchmarks/bench_plugin.py: helpers generic over names."""

from typing import TypeVar

import numpy as np

from geotypes import OrientationCoord, PoseCoord, PositionCoord

A = TypeVar("A", bound=str)
B = TypeVar("B", bound=str)
C = TypeVar("C", bound=str)
D = TypeVar("D", bound=str)
X = TypeVar("X", bound=str)

Z3 = np.zeros(3)
Z6 = np.zeros(6)
I3 = np.eye(3)
I4 = np.eye(4)


def link(child: A, parent: B) -> PoseCoord[A, A, A, B, B, B, B]:
    """A link's frame w.r.t. its parent's (one name per body)."""
    return PoseCoord(child, child, child, parent, parent, parent, parent, I4)


def offset(point: X, body: A) -> PositionCoord[X, A, A, A, A]:
    return PositionCoord(point, body, body, body, body, Z3)


def relay(
    a_b: PoseCoord[A, A, A, B, B, B, B], b_c: PoseCoord[B, B, B, C, C, C, C]
) -> PoseCoord[A, A, A, C, C, C, C]:
    return a_b.compose(b_c)


def place(
    a_b: PoseCoord[A, A, A, B, B, B, B], point: PositionCoord[X, A, A, A, A]
) -> PositionCoord[X, A, B, B, B]:
    return a_b.transform(point)


def rebase(a_b: PoseCoord[A, A, A, B, B, B, B]) -> PoseCoord[B, B, B, A, A, A, A]:
    return a_b.inverse()


def frame_of(a_b: PoseCoord[A, A, A, B, B, B, B]) -> OrientationCoord[A, A, B, B, B]:
    return a_b.orientation()
'''

#: The line of each user function that the daemon benchmark edits (a body-only edit).
EDITED = "    scale = 1.0"
EDITS = ("    scale = 1.0", "    scale = 2.0")


@dataclass(frozen=True)
class Signature:
    """A generated user function: where it is, its relation parameters, its result."""

    module: str
    name: str
    params: tuple[tuple[str, str, tuple[tuple[str, str], ...]], ...]  # name, kind, names
    result: tuple[str, tuple[tuple[str, str], ...]]  # kind, names


def _annotation(kind: str, names: Names) -> str:
    slots = rules.RELATIONS[kind].slots
    return f"{kind}[{', '.join(f'Lit[{names[slot]!r}]' for slot in slots)}]"


def _inline(kind: str, names: Names) -> str:
    slots = rules.RELATIONS[kind].slots
    return f"{kind}({', '.join(repr(names[slot]) for slot in slots)}, {NUMBERS[kind]})"


@dataclass
class _UserFunction(_Function):
    """A chain of operations whose heads are the function's parameters."""

    preset: dict[str, Names] = field(default_factory=dict)  # kind: names of a parameter
    params: list[tuple[str, str, Names]] = field(default_factory=list)

    def head(self, kind: str) -> tuple[str, Names]:
        if kind not in self.heads:
            _, names = self.fresh(kind, self.preset.get(kind, {}))
            var = "".join(f"_{c.lower()}" if c.isupper() else c for c in kind).lstrip("_")
            self.params.append((var, kind, names))
            self.values.append((var, kind, names))
            self.heads[kind] = (var, names)
        return self.heads[kind]


def _user_function(
    module: str, name: str, rng: random.Random, operations: int, preset: dict[str, Names]
) -> tuple[list[str], Signature]:
    population = [(owner, method, driver) for owner, method, driver, _ in MIX]
    weights = [weight for *_, weight in MIX]
    function = _UserFunction(rng, preset=preset)
    for kind in preset:
        function.head(kind)
    for _ in range(operations):
        function.operation(*rng.choices(population, weights)[0])
    results = [v for v in function.values if v[0].startswith("x")] or function.values
    var, kind, names = results[-1]
    params = ", ".join(f"{p}: {_annotation(k, n)}" for p, k, n in function.params)
    a, b, c = (f"{name}_{n}" for n in "abc")  # a helper-built chain in every function
    lines = [
        f"def {name}({params}) -> {_annotation(kind, names)}:",
        EDITED,
        "    total = 0.0",
        f"    chain = relay(link({a!r}, {b!r}), link({b!r}, {c!r})).inverse()",
        f"    tip = place(rebase(chain), offset('tip', {a!r}))"
        f".change_reference_point(offset({c!r}, {c!r}))",
        *function.lines,
        "    _ = tip",
        f"    return {var}",
        "",
        "",
    ]
    signature = Signature(
        module,
        name,
        tuple((p, k, tuple(n.items())) for p, k, n in function.params),
        (kind, tuple(names.items())),
    )
    return lines, signature


@dataclass
class _Drive:
    """The ``drive`` function of a module: calls of user functions, results passed on."""

    module: str
    lines: list[str] = field(default_factory=lambda: ["def drive() -> None:"])
    results: list[tuple[str, str, Names]] = field(default_factory=list)
    imported: set[str] = field(default_factory=set)

    def call(self, signature: Signature) -> None:
        """A call with an earlier result for each parameter whose names fit, else a
        constructor call."""
        args = []
        for _, kind, names in signature.params:
            spec = dict(names)
            fits = (var for var, k, n in self.results if k == kind and n == spec)
            args.append(next(fits, None) or _inline(kind, spec))
        target = signature.name
        if signature.module != self.module:
            self.imported.add(signature.module)
            target = f"{signature.module}.{signature.name}"
        var = f"r{len(self.results) + 1}"
        self.lines.append(f"    {var} = {target}({', '.join(args)})")
        self.results.append((var, signature.result[0], dict(signature.result[1])))


def generate_project(
    modules: int = 40, functions: int = 8, operations: int = 45, seed: int = 2026
) -> dict[str, str]:
    """The files of a package (path: source) of ``modules`` modules and a ``main``.

    Module k defines ``functions`` user functions of ``operations`` chained
    operations each, half of them taking the result of a function of an earlier
    module as a parameter, a generic function over names built on the helpers,
    and ``drive``, which calls each of its functions (with arguments from
    earlier calls when their names fit, else constructor calls), the functions
    of earlier modules and the generic helpers.
    """
    rng = random.Random(seed)
    signatures: list[Signature] = []
    files: dict[str, str] = {f"{PACKAGE}/__init__.py": "", f"{PACKAGE}/helpers.py": HELPERS}
    for k in range(modules):
        module = f"m{k:02d}"
        earlier = [s for s in signatures if s.module != module]
        body: list[str] = []
        mine: list[Signature] = []
        sources: dict[str, Signature] = {}
        for i in range(functions):
            preset: dict[str, Names] = {}
            if earlier and i % 2 == 1:
                source = rng.choice(earlier)
                preset = {source.result[0]: dict(source.result[1])}
            name = f"chain_{k:02d}_{i}"
            lines, signature = _user_function(module, name, rng, operations, preset)
            if preset:
                sources[name] = source
            body += lines
            mine.append(signature)
        body += [
            "def hop(",
            "    a_b: PoseCoord[A, A, A, B, B, B, B],",
            "    b_c: PoseCoord[B, B, B, C, C, C, C],",
            "    c_d: PoseCoord[C, C, C, D, D, D, D],",
            ") -> PoseCoord[A, A, A, D, D, D, D]:",
            "    a_c = relay(a_b, b_c)",
            "    return relay(a_c, c_d)",
            "",
            "",
        ]
        drive = _Drive(module)
        for signature in mine:
            if signature.name in sources:
                drive.call(sources[signature.name])
            drive.call(signature)
        for signature in rng.sample(earlier, min(8, len(earlier))):
            drive.call(signature)
        names = [f"L{k}_{n}" for n in range(5)]
        drive.lines += [
            f"    h1 = relay(link({names[0]!r}, {names[1]!r}), link({names[1]!r}, {names[2]!r}))",
            f"    h2 = place(h1, offset('tcp', {names[0]!r}))",
            f"    h3 = rebase(h1).compose(link({names[0]!r}, {names[3]!r}))",
            f"    h4 = hop(h3, link({names[3]!r}, {names[4]!r}), rebase(link({names[0]!r}, "
            f"{names[4]!r})))",
            f"    h5 = frame_of(h4).compose(frame_of(link({names[0]!r}, {names[4]!r})))",
            f"    h6 = h2.change_coordinate_frame(frame_of(link({names[2]!r}, {names[1]!r})))",
        ]
        for j in sorted({s.module for s in rng.sample(earlier, min(2, len(earlier)))}):
            drive.imported.add(j)
            drive.lines.append(
                f"    {j}.hop(link('a', 'b'), link('b', {module!r}), link({module!r}, 'd'))"
            )
        drive.lines += ["    _ = (h5, h6)", ""]
        header = [
            f'"""Generated by benchmarks/bench_plugin.py: module {k} of {modules}."""',
            "",
            "from typing import Literal as Lit",
            "",
            "from geotypes import OrientationCoord, PoseCoord, PositionCoord, TwistCoord, "
            "WrenchCoord",
            "",
        ]
        if drive.imported:
            header.append(f"from {PACKAGE} import {', '.join(sorted(drive.imported))}")
        header += [
            f"from {PACKAGE}.helpers import A, B, C, D, I3, I4, Z3, Z6, frame_of, link, offset, "
            "place, rebase, relay",
            "",
            "",
        ]
        files[f"{PACKAGE}/{module}.py"] = "\n".join(header + body + drive.lines)
        signatures += mine
    main = ['"""Generated by benchmarks/bench_plugin.py: runs every module."""', ""]
    main += [f"from {PACKAGE} import m{k:02d}" for k in range(modules)]
    main += ["", "", "def main() -> None:"]
    main += [f"    m{k:02d}.drive()" for k in range(modules)]
    main += ["", "", 'if __name__ == "__main__":', "    main()", ""]
    files[f"{PACKAGE}/main.py"] = "\n".join(main)
    return files


# ---------------------------------------------------------------- the ports

PORTS = "bench_ports"
EXAMPLES = Path(__file__).resolve().parents[1] / "examples"

#: The frames of the ports project: (constant, name, body); each on a body of its own.
PORT_FRAMES = (
    ("WORLD", "w", "World"),
    ("BASE", "base", "Base"),
    ("FLANGE", "fl", "Flange"),
    ("TOOL", "tool", "Tool"),
    ("TABLE", "table", "Table"),
    ("PART", "part", "Part"),
    ("IMU", "imu", "Imu"),
    ("ODOM", "odom", "Odom"),
    ("MAP", "map", "Map"),
    ("GRIPPER", "grip", "Gripper"),
)

#: Frames whose name is a role, its value from configuration (a node's parameters).
PORT_ROLES = (
    ("CAMERA", "CameraId", "camera_frame", "cam", "Camera"),
    ("LIDAR", "LidarId", "lidar_frame", "lidar", "Lidar"),
)

PORTS_FRAMES_MODULE = '''\
"""Generated by benchmarks/bench_plugin.py: the frames, roles and robot of the ports."""

from pathlib import Path
from typing import NewType

import numpy as np

from geotypes import Frame
from geotypes.urdf import UrdfModel, load
from {package}.panda_names import Link

Z3 = np.zeros(3)
Z6 = np.zeros(6)
I3 = np.eye(3)
I4 = np.eye(4)
Q = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02]
DQ = [0.2, -0.1, 0.0, 0.3, 0.0, -0.2, 0.5, 0.0]

{frames}

CONFIG: dict[str, str] = {config}
{roles}

ROBOT: UrdfModel[Link] = load(Path(__file__).with_name("panda.urdf"))
'''

PORTS_HELPERS = '''\
"""Generated by benchmarks/bench_plugin.py: helpers generic over names, on frames."""

from typing import TypeVar

import numpy as np

from geotypes import Frame, OrientationCoord, PoseCoord, PositionCoord, RelationGraph

A = TypeVar("A", bound=str)
AB = TypeVar("AB", bound=str)
B = TypeVar("B", bound=str)
BB = TypeVar("BB", bound=str)
C = TypeVar("C", bound=str)
CB = TypeVar("CB", bound=str)


def pose_in(
    frame: Frame[A, AB], ref: Frame[B, BB], t: np.typing.ArrayLike
) -> PoseCoord[A, A, AB, B, B, BB, B]:
    """The pose of ``frame`` w.r.t. ``ref`` (a helper generic over names)."""
    return PoseCoord.of(frame, ref, t)


def chain(
    a_b: PoseCoord[A, A, AB, B, B, BB, B], b_c: PoseCoord[B, B, BB, C, C, CB, C]
) -> PoseCoord[A, A, AB, C, C, CB, C]:
    return a_b.compose(b_c)


def turned(a_b: PoseCoord[A, A, AB, B, B, BB, B]) -> OrientationCoord[A, AB, B, BB, B]:
    return a_b.orientation()


def derived(
    graph: RelationGraph, frame: Frame[A, AB], ref: Frame[B, BB]
) -> PoseCoord[A, A, AB, B, B, BB, B]:
    return graph.pose(frame, ref)
'''


@dataclass(frozen=True)
class _PortFrame:
    const: str
    name: str  # the annotation of its name: Lit['w'], or a role
    body: str


def _port_frames() -> list[_PortFrame]:
    frames = [_PortFrame(c, f"Lit[{n!r}]", f"Lit[{b!r}]") for c, n, b in PORT_FRAMES]
    frames += [_PortFrame(c, role, f"Lit[{b!r}]") for c, role, _, _, b in PORT_ROLES]
    return frames


def _of_annotation(kind: str, frames: dict[str, _PortFrame]) -> str:
    """The type of ``kind.of(frame, ref[, coord=])`` (the contract's mapping, from the rules)."""
    mapping = rules.FRAME_MAPPINGS[kind]
    parts = [getattr(frames[operand], fld) for operand, fld in mapping.sources]
    return f"{kind}[{', '.join(parts)}]"


def _port_module(k: int, rng: random.Random) -> str:
    """The body of port k: user functions, a graph built and queried, a robot's links."""
    frames = _port_frames()
    out: list[str] = []
    drive: list[str] = []
    for i in range(4):  # user functions annotated with relation types
        a, b, c, d = rng.sample(frames, 4)
        ab = _of_annotation("PoseCoord", {"frame": a, "ref": b})
        bc = _of_annotation("PoseCoord", {"frame": b, "ref": c})
        ac = _of_annotation("PoseCoord", {"frame": a, "ref": c})
        out += [
            f"def locate_{i}(a_b: {ab}, b_c: {bc}) -> {ac}:",
            EDITED,
            "    a_c = chain(a_b, b_c)",
            "    back = a_c.inverse().compose(a_c)",
            f"    tip = a_c.transform(PositionCoord.of(Frame('tip_{k}_{i}', {a.body[4:-1]}), "
            f"{a.const}, Z3))",
            f"    seen = PositionCoord.of({c.const}, {b.const}, Z3, coord={a.const})"
            f".change_coordinate_frame(a_b.orientation())",
        ]
        for j in range(12):
            x, y, z = (f.const for f in rng.sample(frames, 3))
            out.append(f"    y{j}" + rng.choice(FRAME_STATEMENTS).format(a=x, b=y, c=z)[1:])
        out += ["    _ = (back, tip, seen)", "    return a_c", "", ""]
        drive.append(
            f"    r{i} = locate_{i}(pose_in({a.const}, {b.const}, I4), "
            f"PoseCoord.of({b.const}, {c.const}, I4))"
        )
        drive.append(f"    _ = r{i}.compose(pose_in({c.const}, {d.const}, I4)).inverse()")
    order = rng.sample(frames[: len(PORT_FRAMES)], 6)  # a chain of bodies for the graph
    out += ["def build() -> RelationGraph:", "    graph = RelationGraph()"]
    for child, parent in itertools.pairwise(order):
        out.append(
            f"    graph.add(PoseCoord.of({child.const}, {parent.const}, I4), static=True, "
            f"source='calibration {k}')"
        )
    out.append(
        f"    graph.add(TwistCoord.of({order[1].const}, {order[2].const}, Z6, "
        f"coord={order[2].const}))"
    )
    out += ["    return graph", "", ""]
    first, last = order[0].const, order[-1].const
    out += [
        "def query(graph: RelationGraph) -> float:",
        "    total = 0.0",
        f"    end = graph.pose({first}, {last})",
        f"    mid = derived(graph, {order[1].const}, {order[4].const})",
        f"    total += float(np.asarray(end.compose(pose_in({last}, {order[2].const}, I4)))[0, 3])",
        "    total += float(np.asarray(turned(mid).inverse())[0, 0])",
        f"    twist = graph.twist({order[1].const}, {order[2].const}, coord={order[2].const})",
        "    total += float(np.asarray(twist)[0])",
        f"    for frame in ({', '.join(f.const for f in order[:3])}):  # a loop over frames",
        f"        total += float(np.asarray(graph.pose(frame, {last}).inverse())[0, 3])",
        f"        total += float(np.asarray(PoseCoord.of(frame, {last}, I4)"
        f".compose(PoseCoord.of({last}, {order[4].const}, I4)))[0, 3])",
        "    return total",
        "",
        "",
    ]
    links = ["PANDA_LINK3_FRAME", "PANDA_LINK5_FRAME", "PANDA_LINK7_FRAME"]
    out += [
        "def reach(q: list[float]) -> float:",
        "    tcp = ROBOT.pose(PANDA_HAND_TCP_FRAME, PANDA_LINK0_FRAME, q)",
        "    flange = ROBOT.pose(PANDA_LINK8_FRAME, PANDA_LINK0_FRAME, q)",
        "    total = float(np.asarray(tcp.compose(flange.inverse()))[0, 3])",
        f"    for link in ({', '.join(links)}):  # a loop over links",
        "        total += float(np.asarray(ROBOT.pose(link, PANDA_LINK0_FRAME, q))[0, 3])",
        "    return total",
        "",
        "",
        "def drive() -> None:",
        *drive,
        "    query(build())",
        "    reach(Q)",
    ]
    return "\n".join(out)


def generate_ports(modules: int = 30, seed: int = 2027) -> dict[str, str]:
    """A package written as the ports and examples are: Frame constants and roles from a
    configuration, a URDF robot and its names module, helpers generic over names on
    frames, user functions annotated with relation types, graphs built and queried by
    frames, loops over frames and links (``modules`` modules and a ``main``)."""
    rng = random.Random(seed)
    frames = [f'{c} = Frame("{n}", "{b}")' for c, n, b in PORT_FRAMES]
    config = {key: value for _, _, key, value, _ in PORT_ROLES}
    roles = []
    for const, role, key, _, body in PORT_ROLES:
        roles += [
            f'{role} = NewType("{role}", str)',
            f'{const} = Frame({role}(CONFIG["{key}"]), "{body}")',
        ]
    files = {
        f"{PORTS}/__init__.py": "",
        f"{PORTS}/panda_names.py": (EXAMPLES / "panda_names.py").read_text(),
        f"{PORTS}/panda.urdf": (EXAMPLES / "panda.urdf").read_text(),
        f"{PORTS}/frames.py": PORTS_FRAMES_MODULE.format(
            package=PORTS, frames="\n".join(frames), config=repr(config), roles="\n".join(roles)
        ),
        f"{PORTS}/helpers.py": PORTS_HELPERS,
    }
    constants = ", ".join([c for c, *_ in PORT_FRAMES] + [c for c, *_ in PORT_ROLES])
    header = [
        "from typing import Literal as Lit",
        "",
        "import numpy as np",
        "",
        "from geotypes import Frame, OrientationCoord, PoseCoord, PositionCoord, RelationGraph, "
        "TwistCoord, WrenchCoord",
        f"from {PORTS}.frames import ROBOT, {constants}, CameraId, LidarId, I3, I4, Q, Z3, Z6",
        f"from {PORTS}.helpers import chain, derived, pose_in, turned",
        f"from {PORTS}.panda_names import PANDA_HAND_TCP_FRAME, PANDA_LINK0_FRAME, "
        "PANDA_LINK3_FRAME, PANDA_LINK5_FRAME, PANDA_LINK7_FRAME, PANDA_LINK8_FRAME",
        "",
        "",
    ]
    for k in range(modules):
        body = _port_module(k, rng)
        doc = f'"""Generated by benchmarks/bench_plugin.py: port {k} of {modules}."""'
        files[f"{PORTS}/p{k:02d}.py"] = "\n".join([doc, "", *header, body, ""])
    main = ['"""Generated by benchmarks/bench_plugin.py: runs every port."""', ""]
    main += [f"from {PORTS} import p{k:02d}" for k in range(modules)]
    main += ["", "", "def main() -> None:", *(f"    p{k:02d}.drive()" for k in range(modules))]
    main += ["", "", 'if __name__ == "__main__":', "    main()", ""]
    files[f"{PORTS}/main.py"] = "\n".join(main)
    return files


# ---------------------------------------------------------------- timing

CONFIG = """\
[mypy]
strict = True
{plugins}
{quiet}
"""

#: The codes of mypy's false errors without the plugin (names of unannotated
#: variables widened to ``str``), switched off in the timed runs of both variants:
#: mypy does the same work, and reports nothing (an erroring baseline would be
#: pathological for the daemon, which re-checks every module holding an error
#: after any edit). A first run of each variant, with them on, counts the errors.
QUIET = "disable_error_code = arg-type, return-value"


@dataclass
class Scratch:
    """A scratch directory holding the workloads and the configs of the variants."""

    root: Path

    def config(self, plugin: bool, quiet: bool = True) -> Path:
        name = f"{'with' if plugin else 'without'}_plugin{'_quiet' if quiet else ''}.ini"
        path = self.root / name
        if not path.exists():
            plugins = "plugins = geotypes_mypy" if plugin else ""
            path.write_text(CONFIG.format(plugins=plugins, quiet=QUIET if quiet else ""))
        return path

    @property
    def env(self) -> dict[str, str]:
        """The environment of every mypy process: Python's bytecode cached (in the scratch
        directory), as for an installed package, where ``pip`` compiles it; without it,
        ``PYTHONDONTWRITEBYTECODE`` would make every run compile the plugin's sources."""
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        env["PYTHONPYCACHEPREFIX"] = str(self.root / "pycache")
        return env

    def options(self, plugin: bool, cache: Path, quiet: bool = True) -> list[str]:
        return ["--config-file", str(self.config(plugin, quiet)), "--cache-dir", str(cache)]

    def command(self, target: Path, plugin: bool, cache: Path, quiet: bool = True) -> list[str]:
        return [
            sys.executable,
            "-m",
            "mypy",
            *self.options(plugin, cache, quiet),
            "--no-error-summary",
            str(target),
        ]


@dataclass
class Timing:
    """One measurement: wall-clock time and CPU time (user + system)."""

    wall: float
    cpu: float


def _run_mypy(
    scratch: Scratch, target: Path, plugin: bool, quiet: bool = True
) -> tuple[Timing, bytes, int]:
    with tempfile.TemporaryDirectory(dir=scratch.root) as cache:
        command = scratch.command(target, plugin, Path(cache), quiet)
        start = time.perf_counter()
        process = subprocess.Popen(
            command,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            cwd=scratch.root,
            env=scratch.env,
        )
        output = process.stdout.read() if process.stdout is not None else b""
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.perf_counter() - start
    status = os.waitstatus_to_exitcode(status)
    _check(output, status, plugin, target.name)
    return Timing(wall, usage.ru_utime + usage.ru_stime), output, status


def _check(output: bytes, status: int, plugin: bool, label: str) -> None:
    """Stop if mypy failed, or reported anything with the plugin."""
    if status not in (0, 1) or (plugin and status != 0):
        variant = "with" if plugin else "without"
        head = output.decode()[:3000]
        raise SystemExit(f"mypy failed on {label} ({variant} the plugin):\n{head}")


def errors_reported(scratch: Scratch, target: Path) -> dict[bool, int]:
    """The errors each variant reports with every code on (the plugin: none)."""
    found = {}
    for plugin in (False, True):
        _, output, _ = _run_mypy(scratch, target, plugin, quiet=False)
        found[plugin] = sum(1 for line in output.decode().splitlines() if ": error: " in line)
    return found


def time_mypy(scratch: Scratch, target: Path, plugin: bool) -> Timing:
    return _run_mypy(scratch, target, plugin)[0]


def measure(scratch: Scratch, target: Path, repeat: int) -> dict[bool, list[Timing]]:
    """Alternating runs with and without the plugin (drift hits both alike)."""
    times: dict[bool, list[Timing]] = {True: [], False: []}
    for index in range(repeat):
        for plugin in (False, True) if index % 2 == 0 else (True, False):
            times[plugin].append(time_mypy(scratch, target, plugin))
    return times


# ---------------------------------------------------------------- the daemon


def _cpu_of(pid: int) -> float:
    """CPU time (s) a process's threads have run, from /proc (nanosecond resolution)."""
    total = 0
    for task in Path(f"/proc/{pid}/task").iterdir():
        total += int((task / "schedstat").read_text().split()[0])
    return total / 1e9


@dataclass
class Daemon:
    """One dmypy daemon (its own status file and cache) over the project."""

    scratch: Scratch
    target: Path
    plugin: bool
    cache: Path

    @property
    def status(self) -> Path:
        return self.scratch.root / f"dmypy-{'with' if self.plugin else 'without'}.json"

    def _dmypy(self, *args: str) -> tuple[bytes, int]:
        command = [sys.executable, "-m", "mypy.dmypy", "--status-file", str(self.status), *args]
        done = subprocess.run(
            command,
            capture_output=True,
            cwd=self.scratch.root,
            env=self.scratch.env,
            check=False,
            timeout=900,
        )
        return done.stdout + done.stderr, done.returncode

    def run(self) -> Timing:
        """``dmypy run``: the daemon's CPU time for it, and the client's wall time."""
        pid = self.pid()
        before = _cpu_of(pid) if pid else 0.0
        start = time.perf_counter()
        output, status = self._dmypy(
            "run",
            "-v",  # prints the daemon's stats: a recheck must have type-checked the edit
            "--",
            *self.scratch.options(self.plugin, self.cache),
            "--no-error-summary",
            str(self.target),
        )
        wall = time.perf_counter() - start
        _check(output, status, self.plugin, f"{self.target.name} (dmypy)")
        after = self.pid()
        assert after is not None, output.decode()
        assert pid in (None, after), "the daemon restarted"
        assert pid is None or b"typecheck_time" in output, "the daemon did not see the edit"
        return Timing(wall, _cpu_of(after) - before)

    def pid(self) -> int | None:
        if not self.status.exists():
            return None
        return int(json.loads(self.status.read_text())["pid"])

    def stop(self) -> None:
        self._dmypy("stop")


def measure_daemon(
    scratch: Scratch, target: Path, edited: Path, repeat: int
) -> tuple[dict[bool, list[Timing]], dict[bool, list[Timing]]]:
    """First ``dmypy run`` of each daemon, then ``repeat`` one-line edits of ``edited``,
    each followed by ``dmypy run`` of both daemons (alternating which goes first)."""
    daemons = {
        plugin: Daemon(scratch, target, plugin, scratch.root / f"dmypy-cache-{plugin}")
        for plugin in (False, True)
    }
    first: dict[bool, list[Timing]] = {True: [], False: []}
    recheck: dict[bool, list[Timing]] = {True: [], False: []}
    try:
        for plugin in (False, True):
            first[plugin].append(daemons[plugin].run())
        text = edited.read_text()
        assert EDITED in text
        for index in range(repeat):
            text = text.replace(EDITS[index % 2], EDITS[(index + 1) % 2], 1)
            # mypy's file watcher compares mtimes rounded down to the second: an edit
            # within the second of the last one would go unseen. Start a new second.
            time.sleep(1.01 - time.time() % 1)
            edited.write_text(text)
            for plugin in (False, True) if index % 2 == 0 else (True, False):
                recheck[plugin].append(daemons[plugin].run())
    finally:
        for daemon in daemons.values():
            daemon.stop()
    return first, recheck


# ---------------------------------------------------------------- the table


def table(rows: list[tuple[str, dict[bool, list[Timing]]]]) -> Iterator[str]:
    yield (
        "| workload | time | without plugin: median (min) s | with plugin: median (min) s | ratio |"
    )
    yield "|---|---|---|---|---|"
    for label, times in rows:
        for what in ("cpu", "wall"):
            without = [getattr(t, what) for t in times[False]]
            with_ = [getattr(t, what) for t in times[True]]
            ratio = statistics.median(with_) / statistics.median(without)
            yield (
                f"| {label} | {what} | {statistics.median(without):.3f} ({min(without):.3f}) "
                f"| {statistics.median(with_):.3f} ({min(with_):.3f}) | {ratio:.3f} |"
            )


# ---------------------------------------------------------------- profile


def profile(scratch: Scratch, target: Path, top: int) -> None:
    """cProfile on mypy's ``main``, in this process, with the plugin and a fresh cache."""
    from mypy.main import main as mypy_main

    with tempfile.TemporaryDirectory(dir=scratch.root) as cache:
        command = scratch.command(target, True, Path(cache))[3:]
        profiler = cProfile.Profile()
        sink = io.StringIO()
        cwd = os.getcwd()
        os.chdir(scratch.root)
        with redirect_stdout(sink):
            profiler.enable()
            try:
                mypy_main(args=command, clean_exit=True)
            except SystemExit:
                pass
            finally:
                profiler.disable()
                os.chdir(cwd)
    stats = pstats.Stats(profiler)
    total = max(stats.total_tt, 1e-9)  # type: ignore[attr-defined]
    entries = stats.stats  # type: ignore[attr-defined]
    ours = {
        key: value
        for key, value in entries.items()
        if "geotypes_mypy" in key[0] or "/geotypes/" in key[0]
    }
    own = sum(value[2] for value in ours.values())
    print(
        f"profiled mypy run: {total:.3f} s; time inside geotypes code: {own:.3f} s "
        f"({100 * own / total:.1f}%)"
    )
    print(f"{'tottime':>8} {'share':>6} {'cumtime':>8} {'calls':>7}  function")
    for key, (_, calls, tottime, cumtime, _) in sorted(
        ours.items(), key=lambda item: item[1][2], reverse=True
    )[:top]:
        filename, line, function = key
        where = f"{Path(filename).parent.name}/{Path(filename).name}:{line}({function})"
        print(f"{tottime:8.3f} {100 * tottime / total:5.1f}% {cumtime:8.3f} {calls:7d}  {where}")


# ---------------------------------------------------------------- main

WORKLOADS = ("module", "roles", "project", "daemon", "ports", "small")


#: The examples each checked alone (small files: the fixed cost dominates).
SMALL = ("camera_cup.py", "dh_chain.py", "robot_cell.py", "urdf_arm.py")


def _write_small(root: Path) -> list[Path]:
    """The examples of ``SMALL`` (and the names module and URDF they read) in ``root``."""
    folder = root / "small"
    folder.mkdir()
    for name in (*SMALL, "panda_names.py", "panda.urdf"):
        (folder / name).write_text((EXAMPLES / name).read_text())
    return [folder / name for name in SMALL]


def _write_project(root: Path, files: dict[str, str], package: str = PACKAGE) -> Path:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    sys.path.insert(0, str(root))
    try:
        with redirect_stdout(io.StringIO()):  # raises if any call is wrong
            runpy.run_module(f"{package}.main", run_name="__main__")
    finally:
        sys.path.remove(str(root))
    return root / package


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--operations", type=int, default=2000, help="in the single module")
    parser.add_argument("--modules", type=int, default=40, help="in the project")
    parser.add_argument("--ports", type=int, default=40, help="modules in the ports project")
    parser.add_argument("--repeat", type=int, default=5, help="runs per variant (median)")
    parser.add_argument(
        "--quick",
        action="store_true",
        help="3 runs per variant (about 10 minutes on a quiet 2-core machine)",
    )
    parser.add_argument(
        "--only",
        choices=WORKLOADS,
        action="append",
        help="workloads",
    )
    parser.add_argument(
        "--profile",
        type=int,
        metavar="N",
        default=0,
        help="instead of timing, profile one run and list the N hottest geotypes functions",
    )
    parser.add_argument("--keep", type=Path, help="also write the generated code here")
    args = parser.parse_args(argv)
    if args.quick:
        args.repeat = 3
    only = set(args.only or WORKLOADS)

    source = generate(args.operations)
    files = generate_project(args.modules)
    ports = generate_ports(args.ports)
    lines = sum(text.count("\n") for text in files.values())
    if args.keep is not None:
        (args.keep / "chained.py").write_text(source)
        for name, text in files.items():
            (args.keep / name).parent.mkdir(parents=True, exist_ok=True)
            (args.keep / name).write_text(text)
    rows: list[tuple[str, dict[bool, list[Timing]]]] = []
    notes: list[str] = []
    with tempfile.TemporaryDirectory(prefix="geotypes_bench_") as root:
        scratch = Scratch(Path(root))
        module = scratch.root / "chained.py"
        module.write_text(source)
        roled = scratch.root / "roles.py"
        roled.write_text(generate(args.operations, roles=True))
        framed = scratch.root / "frames.py"
        framed.write_text(generate_frames(args.operations))
        with redirect_stdout(io.StringIO()):
            runpy.run_path(str(module), run_name="__main__")  # raises if any call is wrong
            runpy.run_path(str(roled), run_name="__main__")
            runpy.run_path(str(framed), run_name="__main__")
        project = _write_project(scratch.root, files)
        ported = _write_project(scratch.root, ports, PORTS)
        small = _write_small(scratch.root)
        if args.profile:
            target = (
                ported
                if "ports" in only
                else small[0]
                if "small" in only
                else project
                if "project" in only
                else framed
                if "roles" in only
                else module
            )
            profile(scratch, target, args.profile)
            return
        empty = scratch.root / "empty.py"
        empty.write_text("import numpy as np\n\nimport geotypes\n")
        for plugin in (False, True):  # untimed: compiles the bytecode (see Scratch.env)
            time_mypy(scratch, empty, plugin)
        if "module" in only:
            rows.append(("empty (imports only), cold", measure(scratch, empty, args.repeat)))
            rows.append(
                (
                    f"{args.operations} chained operations, cold",
                    measure(scratch, module, args.repeat),
                )
            )
        if "roles" in only:
            rows.append(
                (
                    f"{args.operations} chained operations in roles, cold",
                    measure(scratch, roled, args.repeat),
                )
            )
            rows.append(
                (
                    f"{args.operations} operations in frames and roles (of), cold",
                    measure(scratch, framed, args.repeat),
                )
            )
        label = f"project: {len(files)} modules, {lines} lines"
        if only & {"project", "daemon"}:
            errors = errors_reported(scratch, project)
            notes.append(
                f"errors reported on the project with every code on: without the plugin "
                f"{errors[False]}, with it {errors[True]}"
            )
        if "project" in only:
            rows.append((f"{label}, cold", measure(scratch, project, args.repeat)))
        if "daemon" in only:
            edited = project / f"m{args.modules // 2:02d}.py"
            first, recheck = measure_daemon(scratch, project, edited, args.repeat)
            rows.append((f"{label}, first dmypy run", first))
            rows.append((f"{label}, dmypy run after a one-line edit", recheck))
        ports_lines = sum(text.count("\n") for name, text in ports.items() if name.endswith(".py"))
        ports_label = f"ports: {args.ports + 5} modules, {ports_lines} lines"
        if "ports" in only:
            errors = errors_reported(scratch, ported)
            notes.append(
                f"errors reported on the ports with every code on: without the plugin "
                f"{errors[False]}, with it {errors[True]}"
            )
            rows.append((f"{ports_label}, cold", measure(scratch, ported, args.repeat)))
            edited = ported / f"p{args.ports // 2:02d}.py"
            first, recheck = measure_daemon(scratch, ported, edited, args.repeat)
            rows.append((f"{ports_label}, dmypy run after a one-line edit", recheck))
        if "small" in only:
            for path in small:
                errors = errors_reported(scratch, path)
                notes.append(
                    f"errors reported on examples/{path.name} with every code on: without the "
                    f"plugin {errors[False]}, with it {errors[True]}"
                )
                rows.append(
                    (f"examples/{path.name} alone, cold", measure(scratch, path, args.repeat))
                )
    import mypy.version

    print(
        f"mypy {mypy.version.__version__}, Python {sys.version.split()[0]}, "
        f"median of {args.repeat} runs each, load average "
        f"{' '.join(f'{load:.2f}' for load in os.getloadavg())}"
    )
    for line in table(rows):
        print(line)
    for note in notes:
        print(note)


if __name__ == "__main__":
    main()
