"""URDF loading time against the number of links: it must grow linearly.

    python benchmarks/bench_urdf.py [--quick] [--large]

prints one markdown table, every figure measured in this run: ``geotypes.urdf.load``
of generated URDF texts, a chain (every link the child of the previous one: the
deepest tree) and a star (every link a child of the root: the widest), at sizes
doubling from the smallest; per size, the time, the time per link and the growth
ratio (this size's time over the previous size's: 2.0 for linear loading, 4.0 for
quadratic, 8.0 for cubic). ``--large`` adds a 100,000-link chain and star.
Times are CPU seconds of this process (``time.process_time``: on a shared machine the
wall clock also counts the waits for a core), the best of a few loads, the garbage
collector paused as ``timeit`` does; repeat a run before trusting a figure.
``--sizes 2000,16000`` measures other sizes (with ``PYTHONPATH=/work/main/src``: main's).
"""

from __future__ import annotations

import argparse
import gc
import time
from collections.abc import Callable

from geotypes.urdf import load


def chain(links: int) -> str:
    """A URDF of ``links`` links, each the child of the previous by a revolute joint."""
    parts = ['<robot name="chain">']
    parts += [f'<link name="l{i}"/>' for i in range(links)]
    parts += [
        f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/><child link="l{i}"/>'
        f'<origin xyz="0 0 0.1" rpy="0 0 0.2"/><axis xyz="0 0 1"/>'
        f'<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        for i in range(1, links)
    ]
    parts.append("</robot>")
    return "\n".join(parts)


def star(links: int) -> str:
    """A URDF of ``links`` links, every one but the root a child of the root."""
    parts = ['<robot name="star">']
    parts += [f'<link name="l{i}"/>' for i in range(links)]
    parts += [
        f'<joint name="j{i}" type="prismatic"><parent link="l0"/><child link="l{i}"/>'
        f'<origin xyz="0.1 0 0"/><axis xyz="1 0 0"/></joint>'
        for i in range(1, links)
    ]
    parts.append("</robot>")
    return "\n".join(parts)


def timed(function: Callable[[], object], repeat: int) -> float:
    """The best of ``repeat`` calls, in CPU seconds, with the garbage collector paused."""
    best = float("inf")
    for _ in range(repeat):
        enabled = gc.isenabled()
        gc.disable()
        try:
            start = time.process_time()
            function()
            best = min(best, time.process_time() - start)
        finally:
            if enabled:
                gc.enable()
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer, smaller sizes")
    parser.add_argument("--large", action="store_true", help="add 100,000 links")
    parser.add_argument("--sizes", help="comma-separated link counts (instead of the default)")
    args = parser.parse_args()
    sizes = [500, 1000, 2000] if args.quick else [1000, 2000, 4000, 8000, 16000]
    if args.sizes:
        sizes = [int(size) for size in args.sizes.split(",")]
    if args.large:
        sizes.append(100_000)
    print("| shape | links | kB | load (CPU s) | per link (us) | ratio to previous size |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, make in (("chain", chain), ("star", star)):
        previous: tuple[int, float] | None = None
        for links in sizes:
            text = make(links)
            seconds = timed(lambda text=text: load(text), 1 if links > 20_000 else 3)
            ratio = ""
            if previous is not None:
                ratio = f"{seconds / previous[1]:.2f} (x{links / previous[0]:g} links)"
            print(
                f"| {name} | {links:,} | {len(text) / 1000:.0f} | {seconds:.3f} | "
                f"{seconds / links * 1e6:.1f} | {ratio} |"
            )
            previous = (links, seconds)


if __name__ == "__main__":
    main()
