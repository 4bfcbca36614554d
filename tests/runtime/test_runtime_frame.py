"""Frame: a point and its axes under one name, fixed to a body (third edition)."""

from __future__ import annotations

import copy
import pickle

import pytest

from geotypes import Frame, SemanticError


def test_body_defaults_to_the_name() -> None:
    tcp = Frame("tcp")
    assert (tcp.name, tcp.body) == ("tcp", "tcp")
    assert repr(tcp) == "Frame('tcp')"


def test_body_given() -> None:
    tcp = Frame("tcp", "Tool")
    assert (tcp.name, tcp.body) == ("tcp", "Tool")
    assert repr(tcp) == "Frame('tcp', 'Tool')"
    assert tcp != Frame("tcp")
    assert tcp == Frame("tcp", "Tool")
    assert len({tcp, Frame("tcp", "Tool"), Frame("tcp")}) == 2


def test_immutable_and_copyable() -> None:
    tcp = Frame("tcp", "Tool")
    with pytest.raises(AttributeError, match="immutable"):
        tcp._name = "x"  # type: ignore[misc]
    assert pickle.loads(pickle.dumps(tcp)) == tcp
    assert copy.deepcopy(tcp) == tcp


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("",), 'Frame: the name must be a non-empty name, given ""'),
        (("tcp", ""), 'Frame: the body must be a non-empty name, given ""'),
        ((3,), "Frame: the name must be a non-empty name, given int"),
        (("tcp", b"Tool"), "Frame: the body must be a non-empty name, given bytes"),
    ],
)
def test_bad_names_are_geo_name(args: tuple[object, ...], message: str) -> None:
    with pytest.raises(SemanticError) as caught:
        Frame(*args)  # type: ignore[arg-type]
    assert str(caught.value) == message
    assert caught.value.code == "geo-name"
