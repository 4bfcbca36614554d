"""The compiled path under a garbage collector that runs Python code mid-call.

An allocation inside an accelerated operation (the result's names tuple, its
numbers, the result itself) can run the collector, and a ``gc.callbacks`` entry
runs arbitrary Python there: one that swaps an operand's names (bypassing the
relations' immutability with ``object.__setattr__``) freed the names tuple the
operation still read, a segfault where pure Python does not crash. Each stress
runs in a subprocess (a crash must fail the test, not the run) and asserts that
every result is one the operation could give for the names before or after.
On Python 3.12+ the collector runs between bytecodes only, so these pass there
trivially; CI's sanitizer job (``.ci/run``) runs them on every supported Python.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

import geotypes

STRESS = textwrap.dedent(
    """
    import gc, sys
    import numpy as np
    from geotypes import OrientationCoord, PoseCoord, PositionCoord

    def fresh(*parts):  # names that live only in this tuple (not interned)
        return tuple("".join([p, "_"]) for p in parts)

    victims = []
    armed = False
    def swap(phase, info):  # at the first collection after arming: inside the call
        global armed
        if phase == "start" and armed:
            armed = False
            for relation, names in victims:
                object.__setattr__(relation, "_names", names)

    def drained():  # empty the freelist of 5-tuples: the result's names tuple is
        gc.disable()  # then a fresh allocation, which runs the collector
        hold = [tuple(SEED) for _ in range(2100)]
        gc.enable()
        return hold

    SEED = [0] * 5
    gc.callbacks.append(swap)
    gc.set_threshold(1, 1, 1)
    OPERATION = sys.argv[1]
    for i in range(3000):
        if OPERATION == "compose":
            a = PositionCoord(*fresh("a", "A", "b", "B", "r"), [1.0, 2.0, 3.0])
            b = PositionCoord(*fresh("b", "B", "c", "C", "r"), [1.0, 2.0, 3.0])
            victims[:] = [(a, fresh("x", "X", "b", "B", "r")), (b, fresh("b", "B", "y", "Y", "r"))]
            hold = drained()
            armed = True  # no allocation from here to the call
            result = a.compose(b)
            before, after = fresh("a", "A", "c", "C", "r"), fresh("x", "X", "y", "Y", "r")
            assert result.names in (before, after), result.names
            np.testing.assert_array_equal(np.asarray(result), [2.0, 4.0, 6.0])
        elif OPERATION == "orientation":  # a view of the subject's numbers
            p = PoseCoord(*fresh("p", "f", "P", "q", "g", "Q", "g"), np.eye(4))
            victims[:] = [(p, fresh("s", "h", "S", "q", "g", "Q", "g"))]
            hold = drained()
            armed = True
            result = p.orientation()
            before, after = fresh("f", "P", "g", "Q", "g"), fresh("h", "S", "g", "Q", "g")
            assert result.names in (before, after), result.names
            np.testing.assert_array_equal(np.asarray(result), np.eye(3))
        else:  # keywords: the operands put in order
            a = PositionCoord(*fresh("a", "A", "b", "B", "r"), [1.0, 2.0, 3.0])
            b = PositionCoord(*fresh("b", "B", "c", "C", "r"), [1.0, 2.0, 3.0])
            victims[:] = [(b, fresh("b", "B", "y", "Y", "r"))]
            hold = drained()
            armed = True
            result = PositionCoord.compose(a, other=b)
            before, after = fresh("a", "A", "c", "C", "r"), fresh("a", "A", "y", "Y", "r")
            assert result.names in (before, after), result.names
    print("ok")
    """
)


@pytest.mark.parametrize("operation", ["compose", "orientation", "keywords"])
def test_a_gc_callback_that_swaps_names_mid_call(operation: str) -> None:
    # freed memory is overwritten at once (the sanitizer job's PYTHONMALLOC=malloc wins)
    env = {"PYTHONMALLOC": "debug", **os.environ}
    done = subprocess.run(
        [sys.executable, "-c", STRESS, operation],
        env=env,
        capture_output=True,
        text=True,
        check=False,
        timeout=300,
    )
    assert done.returncode == 0, (done.returncode, done.stderr[-3000:])
    assert done.stdout.strip() == "ok"


def test_the_stress_runs_the_compiled_path() -> None:
    """The stress means something only where the operations are compiled ones."""
    from geotypes import PositionCoord

    assert geotypes.accelerated is (type(PositionCoord.__dict__["compose"]).__name__ == "Method")
