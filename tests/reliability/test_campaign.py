"""The bounded generated campaign, run by every ``pytest`` (a fixed seed).

``GEOTYPES_CAMPAIGN=<n>`` runs ``n`` programs instead (``GEOTYPES_CAMPAIGN_SEED``
picks the seed); see docs/reliability.md.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import TypeVar

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.reliability import campaign
from tests.reliability.programs import literal_program
from tests.reliability.runner import Outcome, check_batch

PROGRAMS = int(os.environ.get("GEOTYPES_CAMPAIGN", "400"))
SEED = int(os.environ.get("GEOTYPES_CAMPAIGN_SEED", "0"))
T = TypeVar("T")


def _report(outcome: Outcome) -> str:
    findings = "\n\n".join((outcome.crashes + outcome.disagreements)[:10])
    return f"{outcome.summary()}\n{findings}"


#: Programs per test: the campaign runs as tests of this many programs each (one mypy
#: run each, its cache shared by the module), so that pytest shows progress test by
#: test rather than one silent minute (two parallel lanes each paid a cold cache).
CHUNK = 50
CHUNKS = [(start, min(CHUNK, PROGRAMS - start)) for start in range(0, PROGRAMS, CHUNK)]


@pytest.fixture(scope="module")
def caches(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The lanes' mypy caches, warm after the first part (the stdlib, numpy, geotypes)."""
    return tmp_path_factory.mktemp("campaign-caches")


@pytest.mark.parametrize(
    ("start", "count"), CHUNKS, ids=[f"programs-{s}-{s + c - 1}" for s, c in CHUNKS]
)
def test_campaign(start: int, count: int, tmp_path: Path, caches: Path) -> None:
    """No crash, no geo-plugin report; static, runtime and oracle verdicts agree."""
    outcome = campaign.run(count, SEED, tmp_path, jobs=1, batch=count, start=start, caches=caches)
    print(outcome.summary())
    assert outcome.programs == count
    assert not outcome.crashes, _report(outcome)
    assert not outcome.disagreements, _report(outcome)


class DataChooser:
    """The generator's choices drawn by hypothesis, so a failing batch shrinks."""

    def __init__(self, data: st.DataObject) -> None:
        self.data = data

    def choice(self, options: Sequence[T]) -> T:
        return self.data.draw(st.sampled_from(list(options)))

    def chance(self, percent: int) -> bool:
        return self.data.draw(st.integers(0, 99)) < percent


@settings(
    max_examples=3,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
@given(st.data())
def test_campaign_hypothesis(tmp_path_factory: pytest.TempPathFactory, data: st.DataObject) -> None:
    """The same checks on programs drawn by hypothesis (shrinks a failure to a small one)."""
    chooser = DataChooser(data)
    programs = [literal_program(f"h{i}", chooser, steps=8) for i in range(8)]
    base = tmp_path_factory.getbasetemp()
    with tempfile.TemporaryDirectory(dir=base) as scratch:
        outcome = check_batch(programs, Path(scratch) / "programs", base / "hypothesis-cache")
    assert not outcome.crashes, _report(outcome)
    assert not outcome.disagreements, _report(outcome)


def test_role_programs_exercise_roles() -> None:
    """The role programs (one in five of the campaign) hold what they are for: errors
    between two roles, named by role; lines only the runtime can judge (a role against
    a literal); and correct calls whose operands are roles."""
    from tests.reliability.programs import RandomChooser, role_program

    programs = [role_program(f"r{i}", RandomChooser(i)) for i in range(40)]
    lines = [line for program in programs for line in program.lines.values()]
    assert any("given Role_" in m.text for line in lines for m in line.static)
    assert any(line.unknown for line in lines)
    assert all("R_" in program.source and "NewType" in program.source for program in programs)
