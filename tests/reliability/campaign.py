"""The generated campaign: many programs, a few mypy runs, every verdict compared.

    python -m tests.reliability.campaign --programs 5000 [--seed 0] [--jobs 2] [--keep DIR]

Program ``i`` of seed ``s`` is generated from ``random.Random(s * 1_000_003 + i)``
(one in five is hostile), so any failure is reproduced by its seed and index.
Batches of programs share one mypy run; ``--jobs`` lanes run in parallel, each
with its own cache. Prints the figures (programs, operations, crashes,
disagreements) and the first findings; exits 1 if there is any.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from tests.reliability.programs import (
    Program,
    RandomChooser,
    hostile_program,
    literal_program,
    role_program,
)
from tests.reliability.runner import Outcome, typecheck, verify

#: One program in this many is hostile (checked for crashes only).
HOSTILE_EVERY = 5
#: The index (modulo HOSTILE_EVERY) of the role programs (names from a config, as roles).
ROLES_AT = 1


def program(seed: int, index: int) -> Program:
    chooser = RandomChooser(seed * 1_000_003 + index)
    name = f"s{seed}_p{index:05d}"
    if index % HOSTILE_EVERY == HOSTILE_EVERY - 1:
        return hostile_program(name + "_hostile", chooser)
    if index % HOSTILE_EVERY == ROLES_AT:
        return role_program(name + "_roles", chooser)
    return literal_program(name, chooser)


def run(
    programs: int,
    seed: int,
    workdir: Path,
    jobs: int = 2,
    batch: int = 250,
    start: int = 0,
    caches: Path | None = None,
) -> Outcome:
    """Generate programs ``start`` to ``start + programs - 1``, type-check them in
    batches, verify them all. ``caches`` holds the lanes' mypy caches (default:
    ``workdir``), so that successive runs over parts of a campaign share them."""
    generated = [program(seed, i) for i in range(start, start + programs)]
    batches = [generated[i : i + batch] for i in range(0, len(generated), batch)]
    lanes = [batches[lane::jobs] for lane in range(jobs)]

    def lane_work(lane: int) -> list[tuple[dict[Path, Program], dict[Path, Any], Outcome]]:
        cache = (workdir if caches is None else caches) / f"cache{lane}"
        return [
            typecheck(chunk, workdir / f"lane{lane}_batch{k}", cache)
            for k, chunk in enumerate(lanes[lane])
        ]

    total = Outcome()
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        for checked in pool.map(lane_work, range(jobs)):
            for paths, diagnostics, outcome in checked:
                total.add(verify(paths, diagnostics, outcome))
    return total


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--programs", type=int, default=500)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--batch", type=int, default=250)
    parser.add_argument("--keep", type=Path, help="write the programs here (default: a temp dir)")
    args = parser.parse_args(argv)
    start = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="geotypes-campaign-") as scratch:
        workdir = args.keep or Path(scratch)
        outcome = run(args.programs, args.seed, workdir, args.jobs, args.batch)
    print(f"{outcome.summary()} ({time.monotonic() - start:.1f} s, seed {args.seed})")
    for finding in (outcome.crashes + outcome.disagreements)[:20]:
        print(finding)
    return 1 if outcome.crashes or outcome.disagreements else 0


if __name__ == "__main__":
    sys.exit(main())
