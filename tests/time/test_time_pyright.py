"""The stubs type a temporal query's Stamped result from its literal names for pyright
too (long names and frames), and a mistake on ``.relation`` is an error there."""

from __future__ import annotations

from pathlib import Path

from tests.integration.tools import missing
from tests.typing_pyright.runner import BASEDPYRIGHT, run_pyright

CODE = """\
from typing import Literal

import numpy as np
from typing_extensions import assert_type

from geotypes import Difference, Frame, PoseCoord, TemporalRelationGraph, TwistCoord

Camera = PoseCoord[
    Literal["c"], Literal["c"], Literal["Camera"], Literal["m"], Literal["m"], Literal["Map"],
    Literal["m"],
]
tg = TemporalRelationGraph()
long = tg.pose("c", "c", "Camera", "m", "m", "Map", at=np.array([1, 2]))
assert_type(long.relation, Camera)
by_frames = tg.pose(Frame("c", "Camera"), Frame("m", "Map"), at=5)
assert_type(by_frames.relation, Camera)
twist = tg.twist("c", "Camera", "Map", "c", at=5, estimate=Difference(10))
assert_type(
    twist.relation, TwistCoord[Literal["c"], Literal["Camera"], Literal["Map"], Literal["c"]]
)
base = tg.pose("b", "b", "Base", "m", "m", "Map", at=5).relation
long.relation.compose(base)  # the mistake: line 22
"""


def test_pyright_types_stamped_results(tmp_path: Path) -> None:
    if BASEDPYRIGHT is None:
        missing("basedpyright", "basedpyright")
    (tmp_path / "stamped.py").write_text(CODE, encoding="utf-8")
    errors = [d for d in run_pyright(tmp_path) if d["severity"] == "error"]
    lines = {d["range"]["start"]["line"] + 1 for d in errors}
    assert lines == {22}, errors
