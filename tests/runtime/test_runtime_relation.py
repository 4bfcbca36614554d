"""The relation objects: names, numbers, immutability, copies, repr, keywords."""

from __future__ import annotations

import copy
import pickle
import subprocess
import sys
import typing

import numpy as np
import pytest
from runtime_support import World, cls

import geotypes
from geotypes import (
    Lit,
    OrientationCoord,
    Pose,
    PoseCoord,
    Position,
    PositionCoord,
    TwistCoord,
    rules,
)
from geotypes._relations import REPRESENTATIONS


def test_import_geotypes_and_rules_load_no_numpy() -> None:
    code = (
        "import sys, geotypes, geotypes.rules, geotypes._hints, geotypes._errors\n"
        "assert 'numpy' not in sys.modules, 'numpy loaded'\n"
        "geotypes.SemanticError, geotypes.Lit\n"
        "assert 'numpy' not in sys.modules\n"
        "geotypes.PositionCoord\n"
        "assert 'numpy' in sys.modules\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_public_surface() -> None:
    # isort-style (ruff RUF022): constants first, then the rest alphabetically
    assert geotypes.__all__ == sorted(geotypes.__all__, key=lambda n: (not n.isupper(), n))
    relations = set(rules.RELATIONS)
    anys = {f"Any{name}" for name in relations}  # AnyPositionCoord and the like
    assert relations | anys <= set(geotypes.__all__)
    assert set(geotypes.__all__) - relations - anys == {
        "Difference",
        "Frame",
        "GraphWarning",
        "Readiness",
        "Stamped",
        "TemporalRelationGraph",
        "TimeError",
        "Lit",
        "RelationGraph",
        "ROTATION_TOLERANCE",
        "SemanticError",
        "checked",
        "get_rotation_tolerance",
        "info",
        "nearest_rotation_matrix",
        "rotation_tolerance",
    }
    assert Lit is typing.Literal
    assert all(isinstance(getattr(geotypes, name), type) for name in relations)
    assert geotypes.AnyPositionCoord == geotypes.PositionCoord[(typing.Any,) * 5]
    with pytest.raises(AttributeError, match="no attribute 'Nope'"):
        geotypes.Nope  # noqa: B018
    assert set(geotypes.__all__) <= set(dir(geotypes))


def test_every_operation_is_installed_with_its_params() -> None:
    import inspect

    for op in rules.OPERATIONS.values():
        method = getattr(cls(op.owner), op.name)
        params = list(inspect.signature(method).parameters)
        if not op.classmethod:
            assert params.pop(0) == "self"
        assert params == [p.name for p in op.params], op.label
        assert method.__doc__.startswith(op.doc)
        assert method.__qualname__ == op.label
    for name in rules.RELATIONS:
        table = {op.name for op in rules.operations_of(name)}
        public = {n for n in vars(cls(name)) if not n.startswith("_")} - {"of"}  # by frames
        assert callable(cls(name).of), name
        slots = set(rules.RELATIONS[name].slots)
        representations = set()
        if name in ("OrientationCoord", "PoseCoord"):
            suffix = "_translation" if name == "PoseCoord" else ""
            representations = {
                f"{way}_{rep.name}{suffix}" for rep in REPRESENTATIONS for way in ("from", "as")
            } | {"as_matrix", "as_rotation_translation", "from_rotation_translation"}
        assert public - slots - table <= representations, name


def test_properties_and_names() -> None:
    p = PoseCoord("e", "a", "C", "f", "b", "D", "b", np.eye(4))
    assert (p.point, p.orientation_frame, p.body) == ("e", "a", "C")
    assert (p.ref_point, p.ref_orientation_frame, p.ref_body, p.coord_frame) == ("f", "b", "D", "b")
    assert p.names == ("e", "a", "C", "f", "b", "D", "b")
    assert Position("e", "C", "f", "D").ref_body == "D"


def test_keyword_constructors() -> None:
    p = PositionCoord(
        point="e", body="C", ref_point="f", ref_body="D", coord_frame="r", numbers=[1, 2, 3]
    )
    assert p.names == ("e", "C", "f", "D", "r")
    assert Position(ref_body="D", ref_point="f", body="C", point="e").names == ("e", "C", "f", "D")
    with pytest.raises(TypeError):
        PositionCoord("e", "C", "f", "D", "r")  # numbers missing


def test_keyword_arguments_of_operations() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", [1, 2, 3])
    q = PositionCoord("e2", "C", "e", "C", "r", [1, 0, 0])
    assert p.change_point(position=q).names == ("e2", "C", "f", "D", "r")
    o = PositionCoord("f", "D", "g", "E", "r", [0, 1, 0])
    assert p.compose(other=o).point == "e"
    pose = PoseCoord.from_position_orientation(
        orientation=OrientationCoord("a", "C", "b", "D", "b", np.eye(3)),
        position=PositionCoord("e", "C", "f", "D", "b", [1, 2, 3]),
    )
    assert pose.names == ("e", "a", "C", "f", "b", "D", "b")


def test_immutable() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", [1, 2, 3])
    for name in ("point", "_names", "_numbers", "anything"):
        with pytest.raises(AttributeError):
            setattr(p, name, "x")
    with pytest.raises(AttributeError):
        del p.point
    assert not hasattr(p, "__dict__")
    with pytest.raises(AttributeError):
        Position("e", "C", "f", "D").point = "x"  # type: ignore[misc]


def test_numbers_are_a_read_only_private_copy() -> None:
    raw = np.array([1.0, 2.0, 3.0])
    p = PositionCoord("e", "C", "f", "D", "r", raw)
    raw[0] = 100.0
    numbers = np.asarray(p)
    assert numbers.tolist() == [1.0, 2.0, 3.0]
    assert not numbers.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        numbers[0] = 5.0
    with pytest.raises(ValueError, match="WRITEABLE"):
        numbers.flags.writeable = True


def test_results_are_read_only_too() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", [1, 2, 3])
    for result in (p.inverse(), TwistCoord("e", "C", "D", "r", np.ones(6)).linear()):
        numbers = np.asarray(result)
        assert not numbers.flags.writeable
        with pytest.raises(ValueError, match="WRITEABLE"):
            numbers.flags.writeable = True


def test_operations_do_not_mutate_their_operands() -> None:
    world = World(11)
    pose = world.make("PoseCoord", ("e", "a", "C", "f", "b", "D", "b"))
    twist = world.make("TwistCoord", ("e", "C", "D", "b"))
    before = np.asarray(pose).copy(), np.asarray(twist).copy()
    pose.integrate(twist, 1.0)
    pose.change_point(world.make("PositionCoord", ("e2", "C", "e", "C", "b")))
    twist.change_point(world.make("PositionCoord", ("e2", "C", "e", "C", "b")))
    np.testing.assert_array_equal(np.asarray(pose), before[0])
    np.testing.assert_array_equal(np.asarray(twist), before[1])


def test_array_protocol() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", [1, 2, 3])
    copied = np.array(p)
    assert copied.flags.writeable
    copied[0] = 9.0
    assert np.asarray(p)[0] == 1.0
    as_f32 = np.asarray(p, dtype=np.float32)
    assert as_f32.dtype == np.float32
    assert np.array(p, copy=True).flags.writeable
    with pytest.raises(ValueError, match="without a copy"):
        np.array(p, dtype=np.float32, copy=False)
    assert np.shares_memory(np.array(p, copy=False), np.asarray(p))
    assert not hasattr(Position("e", "C", "f", "D"), "__array__")


def test_repr_shows_class_names_and_numbers() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", [1, 2, 3])
    assert repr(p) == "PositionCoord('e', 'C', 'f', 'D', 'r', [1.0, 2.0, 3.0])"
    assert repr(Pose("e", "a", "C", "f", "b", "D")) == "Pose('e', 'a', 'C', 'f', 'b', 'D')"
    again = eval(repr(p), {"PositionCoord": PositionCoord})
    assert again.names == p.names


def test_copy_and_pickle() -> None:
    p = PositionCoord("e", "C", "f", "D", "r", [1, 2, 3])
    assert copy.copy(p) is p
    assert copy.deepcopy(p) is p
    for relation in (p, Position("e", "C", "f", "D"), TwistCoord("e", "C", "D", "r", np.ones(6))):
        loaded = pickle.loads(pickle.dumps(relation))
        assert type(loaded) is type(relation)
        assert loaded.names == relation.names
        if hasattr(relation, "__array__"):
            np.testing.assert_array_equal(np.asarray(loaded), np.asarray(relation))


def test_generic_aliases_at_run_time() -> None:
    alias = PositionCoord[Lit["e"], Lit["C"], Lit["f"], Lit["D"], Lit["r"]]
    assert typing.get_origin(alias) is PositionCoord
    assert alias("e", "C", "f", "D", "r", [1, 2, 3]).point == "e"


def test_semantic_operations_return_semantic_relations() -> None:
    p = Position("e", "C", "f", "D")
    q = p.change_point(Position("e2", "C", "e", "C"))
    assert type(q) is Position
    assert q.names == ("e2", "C", "f", "D")
    pose = Pose.from_position_orientation(
        geotypes.Position("e", "C", "f", "D"), geotypes.Orientation("a", "C", "b", "D")
    )
    assert pose.names == ("e", "a", "C", "f", "b", "D")
    assert type(pose.inverse().orientation()) is geotypes.Orientation
    assert not hasattr(Position, "change_coordinate_frame")
    assert not hasattr(geotypes.Twist, "power")
