"""Hostile URDFs: linear loading, numbers read exactly as written, clear errors only.

- Loading is linear in the links: the Python lines run by ``load`` grow as the
  links do, for the deepest tree (a chain) and the widest (a star), mimic chains
  included (a count of executed lines, not a timing: benchmarks/bench_urdf.py times it).
- A number is a URDF (XML Schema) decimal: ``1_0``, an Arabic-Indic one, ``infinity`` are refused,
  not read as 10, 1 and inf; an axis of huge components is a direction, not zero.
- Whatever ``load`` is given (bytes, a directory, a BOM-prefixed text, a path with a NUL
  or too long a name), it is a robot or a ``UrdfError``, never another exception.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable
from pathlib import Path
from types import FrameType
from typing import Any

import numpy as np
import pytest

import geotypes.urdf
from geotypes.urdf import UrdfError, load

ROOT = Path(__file__).resolve().parents[2]
#: The package as imported (CI's sanitizer job imports a copy of it from elsewhere).
URDF_SOURCES = str(Path(geotypes.urdf.__file__).resolve().parent)


def _chain(links: int) -> str:
    parts = ['<robot name="chain">', *(f'<link name="l{i}"/>' for i in range(links))]
    parts += [
        f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/><child link="l{i}"/>'
        f'<origin xyz="0 0 0.1" rpy="0 0 0.2"/><axis xyz="0 0 1"/></joint>'
        for i in range(1, links)
    ]
    return "".join([*parts, "</robot>"])


def _star(links: int) -> str:
    parts = ['<robot name="star">', *(f'<link name="l{i}"/>' for i in range(links))]
    parts += [
        f'<joint name="j{i}" type="prismatic"><parent link="l0"/><child link="l{i}"/>'
        f'<axis xyz="1 0 0"/></joint>'
        for i in range(1, links)
    ]
    return "".join([*parts, "</robot>"])


def _mimic_chain(links: int) -> str:
    """A chain whose every joint but the first mimics the one before it."""
    parts = ['<robot name="mimic">', *(f'<link name="l{i}"/>' for i in range(links))]
    for i in range(1, links):
        mimic = f'<mimic joint="j{i - 1}" multiplier="1" offset="0"/>' if i > 1 else ""
        parts.append(
            f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/><child link="l{i}"/>'
            f'<axis xyz="0 0 1"/>{mimic}</joint>'
        )
    return "".join([*parts, "</robot>"])


def _lines_run(function: Callable[[], object]) -> int:
    """The lines of geotypes.urdf's own code that ``function`` runs (sys.settrace)."""
    count = 0

    def trace(frame: FrameType, event: str, arg: Any) -> Any:
        nonlocal count
        if not frame.f_code.co_filename.startswith(URDF_SOURCES):
            return None
        if event == "line":
            count += 1
        return trace

    previous = sys.gettrace()
    sys.settrace(trace)
    try:
        function()
    finally:
        sys.settrace(previous)
    return count


@pytest.mark.parametrize("make", [_chain, _star, _mimic_chain])
def test_loading_runs_lines_in_proportion_to_the_links(make: Callable[[int], str]) -> None:
    small, large = make(150), make(600)
    load(small)  # imports done
    ratio = _lines_run(lambda: load(large)) / _lines_run(lambda: load(small))
    assert ratio < 4.6, f"4x the links ran {ratio:.1f}x the lines (linear: 4x)"


def test_a_long_chain_loads_and_computes_the_same_kinematics() -> None:
    """Batched origins give the numbers the per-joint formulas give."""
    model = load(_chain(300))
    q = np.linspace(-1.0, 1.0, len(model.joint_names))
    tip = model.link_transforms(q)["l299"]
    expected = np.eye(4)
    for value in q:
        c, s = math.cos(0.2 + value), math.sin(0.2 + value)
        step = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]])
        expected = expected @ step
    np.testing.assert_allclose(tip, expected, atol=1e-9)
    chained = load(_mimic_chain(50))
    assert chained.joint_names == ("j1",)
    values = chained.joint_values([0.25])
    assert all(float(v) == 0.25 for v in values.values())


def _one_joint(xyz: str = "0 0 0", axis: str = "0 0 1", rpy: str = "0 0 0") -> str:
    return (
        '<robot name="r"><link name="a"/><link name="b"/>'
        '<joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
        f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{axis}"/></joint></robot>'
    )


def test_an_axis_of_huge_components_is_a_direction() -> None:
    model = load(_one_joint(axis="1e200 1e200 0"))
    axis = model.joints["j"].axis
    np.testing.assert_allclose(axis, (math.sqrt(0.5), math.sqrt(0.5), 0.0))
    assert math.isclose(math.hypot(*axis), 1.0)
    moved = model.link_transforms([0.5])["b"]
    assert not np.allclose(moved, np.eye(4)), "the joint moves"


@pytest.mark.parametrize(
    "text",
    [
        "1_0 0 0",
        "1 0 0_0",
        "\u0661 0 0",
        "\uff11 0 0",
        "infinity 0 0",
        "nan 0 0",
        "0x1 0 0",
        "1\u00a00 0",
    ],
)
def test_a_number_that_is_not_a_urdf_decimal_is_refused(text: str) -> None:
    with pytest.raises(UrdfError, match=r"joint 'j': origin xyz="):
        load(_one_joint(xyz=text))


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("1 2 3", (1.0, 2.0, 3.0)),
        ("  -1.5e-3\t+2.  .5 ", (-1.5e-3, 2.0, 0.5)),
        ("1E2 0 -0", (100.0, 0.0, -0.0)),
        ("1\n2\r\n3", (1.0, 2.0, 3.0)),
    ],
)
def test_urdf_decimals_are_read(text: str, expected: tuple[float, ...]) -> None:
    assert load(_one_joint(xyz=text)).joints["j"].xyz == expected


def test_bytes_are_refused_with_a_urdf_error() -> None:
    with pytest.raises(UrdfError, match="bytes"):
        load(_one_joint().encode())  # type: ignore[arg-type]


@pytest.mark.parametrize("value", [None, 3, ["a"], object()])
def test_a_source_of_another_type_is_refused(value: object) -> None:
    with pytest.raises(UrdfError, match="a path or the XML text"):
        load(value)  # type: ignore[arg-type]


def test_a_directory_is_refused_with_a_urdf_error(tmp_path: Path) -> None:
    for source in (tmp_path, str(tmp_path)):
        with pytest.raises(UrdfError, match="is a directory"):
            load(source)


def test_a_bom_prefixed_text_is_read() -> None:
    model = load("\ufeff" + _one_joint())
    assert tuple(model.links) == ("a", "b")
    with_declaration = '\ufeff<?xml version="1.0"?>\n' + _one_joint()
    assert load(with_declaration).joint_names == ("j",)


def test_a_bom_prefixed_file_is_read(tmp_path: Path) -> None:
    path = tmp_path / "bom.urdf"
    path.write_bytes(b"\xef\xbb\xbf" + _one_joint().encode())
    assert load(path).joint_names == ("j",)


@pytest.mark.parametrize(
    "source",
    [
        "robot\0.urdf",
        "x" * 5000 + ".urdf",
        "/nonexistent/" + "y" * 300 + "/r.urdf",
        "",
        "   ",
    ],
)
def test_a_bad_path_is_a_urdf_error(source: str) -> None:
    with pytest.raises(UrdfError):
        load(source)


def test_an_unreadable_file_is_a_urdf_error(tmp_path: Path) -> None:
    path = tmp_path / "binary.urdf"
    path.write_bytes(b"\xff\xfe\x00<robot>")
    with pytest.raises(UrdfError, match="not well-formed"):
        load(path)


def test_a_text_with_a_lone_surrogate_is_a_urdf_error() -> None:
    with pytest.raises(UrdfError, match="not well-formed"):
        load('<robot name="\udcff"><link name="a"/></robot>')


def test_a_mimic_chain_whose_product_overflows_is_refused() -> None:
    text = _mimic_chain(4).replace('multiplier="1"', 'multiplier="1e200"')
    with pytest.raises(UrdfError, match="joint 'j3': its mimic chain's multiplier inf"):
        load(text)


def test_transforms_that_overflow_are_a_urdf_error_not_inf() -> None:
    text = _chain(4).replace('xyz="0 0 0.1"', 'xyz="0 0 1e308"')
    model = load(text)
    q = np.zeros(len(model.joint_names))
    with pytest.raises(UrdfError, match="overflows float64"):
        model.link_transforms(q)
    with pytest.raises(UrdfError, match="overflows float64"):
        model.pose("l3", "l0", q)
    assert np.isfinite(np.asarray(model.pose("l1", "l0", q))).all()
