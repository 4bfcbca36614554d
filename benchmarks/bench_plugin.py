"""How much the geotypes plugin adds to mypy's time on a large, correct module.

Generates a module of chained operations (2,000 by default): compositions,
changes of point, reference point and coordinate frame, transforms and
inverses over positions, orientations and poses, and a few twists and wrenches,
each result the subject (or argument) of later calls. Every call is
semantically correct: the generator reads each operation's constraints and
result from the rules table, and the module is executed once (the runtime
checks every constraint) before it is timed.

Then mypy (strict) checks it with and without the plugin, alternately, each
run in a fresh process with a fresh cache, from config files in a scratch
directory (the project's configuration plays no part). The table gives the
median wall time; the target is a ratio of at most 1.10. An empty module gives
mypy's fixed cost (start-up, builtins, numpy's stubs) for reference.

    python benchmarks/bench_plugin.py                 # the table
    python benchmarks/bench_plugin.py --profile 10    # where the plugin's time goes
"""

from __future__ import annotations

import argparse
import cProfile
import io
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
        args = ", ".join(f'"{names[slot]}"' for slot in relation.slots)
        return f"{kind}({args}, {NUMBERS[kind]})", names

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


def generate(operations: int, seed: int = 2013) -> str:
    """The source of a module with ``operations`` chained, semantically correct calls."""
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
    functions = []
    for index in range(0, operations, OPS_PER_FUNCTION):
        function = _Function(rng)
        for _ in range(min(OPS_PER_FUNCTION, operations - index)):
            function.operation(*rng.choices(population, weights)[0])
        name = f"chain_{index // OPS_PER_FUNCTION}"
        functions.append(name)
        out += ["", f"def {name}() -> float:", "    total = 0.0", *function.lines]
        out += ["    return total", ""]
    out += ["", "def main() -> None:", *(f"    {name}()" for name in functions), ""]
    out += ['if __name__ == "__main__":', "    main()", ""]
    return "\n".join(out)


# ---------------------------------------------------------------- timing

CONFIG = """\
[mypy]
strict = True
{plugins}
"""


@dataclass
class Scratch:
    """A scratch directory holding the module and one config per variant."""

    root: Path

    def config(self, plugin: bool) -> Path:
        path = self.root / ("with_plugin.ini" if plugin else "without_plugin.ini")
        if not path.exists():
            path.write_text(CONFIG.format(plugins="plugins = geotypes_mypy" if plugin else ""))
        return path

    def command(self, module: Path, plugin: bool, cache: Path) -> list[str]:
        return [
            sys.executable,
            "-m",
            "mypy",
            "--config-file",
            str(self.config(plugin)),
            "--cache-dir",
            str(cache),
            "--no-error-summary",
            str(module),
        ]


@dataclass
class Timing:
    """One mypy run: wall-clock time and the CPU time (user + system) of its process."""

    wall: float
    cpu: float


def time_mypy(scratch: Scratch, module: Path, plugin: bool) -> Timing:
    with tempfile.TemporaryDirectory(dir=scratch.root) as cache:
        command = scratch.command(module, plugin, Path(cache))
        start = time.perf_counter()
        process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        output = process.stdout.read() if process.stdout is not None else b""
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.perf_counter() - start
        process.returncode = os.waitstatus_to_exitcode(status)
    if process.returncode != 0:
        variant = "with" if plugin else "without"
        raise SystemExit(f"mypy failed ({variant} the plugin):\n{output.decode()[:3000]}")
    return Timing(wall, usage.ru_utime + usage.ru_stime)


def measure(scratch: Scratch, module: Path, repeat: int) -> dict[bool, list[Timing]]:
    """Alternating runs with and without the plugin (drift hits both alike)."""
    times: dict[bool, list[Timing]] = {True: [], False: []}
    for index in range(repeat):
        for plugin in (False, True) if index % 2 == 0 else (True, False):
            times[plugin].append(time_mypy(scratch, module, plugin))
    return times


def table(rows: list[tuple[str, dict[bool, list[Timing]]]]) -> Iterator[str]:
    yield "| module | time | without plugin: median (min) s | with plugin: median (min) s | ratio |"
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


def profile(scratch: Scratch, module: Path, top: int) -> None:
    """cProfile on mypy's ``main``, in this process, with the plugin and a fresh cache."""
    from mypy.main import main as mypy_main

    with tempfile.TemporaryDirectory(dir=scratch.root) as cache:
        command = scratch.command(module, True, Path(cache))[3:]
        profiler = cProfile.Profile()
        sink = io.StringIO()
        with redirect_stdout(sink):
            profiler.enable()
            try:
                mypy_main(args=command, clean_exit=True)
            except SystemExit:
                pass
            finally:
                profiler.disable()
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


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--operations", type=int, default=2000)
    parser.add_argument("--repeat", type=int, default=5, help="runs per variant (median)")
    parser.add_argument(
        "--profile",
        type=int,
        metavar="N",
        default=0,
        help="instead of timing, profile one run and list the N hottest geotypes functions",
    )
    parser.add_argument("--keep", type=Path, help="also write the generated module here")
    args = parser.parse_args(argv)

    source = generate(args.operations)
    if args.keep is not None:
        args.keep.write_text(source)
    with tempfile.TemporaryDirectory(prefix="geotypes_bench_") as root:
        scratch = Scratch(Path(root))
        module = scratch.root / "chained.py"
        module.write_text(source)
        with redirect_stdout(io.StringIO()):
            runpy.run_path(str(module), run_name="__main__")  # raises if any call is wrong
        if args.profile:
            profile(scratch, module, args.profile)
            return
        empty = scratch.root / "empty.py"
        empty.write_text("import numpy as np\n\nimport geotypes\n")
        rows = [
            ("empty (imports only)", measure(scratch, empty, args.repeat)),
            (f"{args.operations} chained operations", measure(scratch, module, args.repeat)),
        ]
    import mypy.version

    print(
        f"mypy {mypy.version.__version__}, Python {sys.version.split()[0]}, "
        f"median of {args.repeat} fresh-cache runs each"
    )
    for line in table(rows):
        print(line)


if __name__ == "__main__":
    main()
