"""Generated names modules stay code: every name in them is data, equal to the URDF's.

``python -m geotypes.urdf names`` writes names (the robot's, the links', the
joints', the file's, the prefix) into Python source. A crafted name must never run
code on import, never redefine the module's own constants, and every constant
must equal the URDF's name exactly, with a module that imports and type-checks.
"""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
from pathlib import Path
from types import ModuleType
from xml.sax.saxutils import quoteattr

import pytest

from geotypes.urdf import load, names_module
from tests.typecheck.harness import OUTPUT

ROOT = Path(__file__).resolve().parents[2]

#: Names that break hand-quoted code: quotes of each kind, triple quotes, backslashes
#: (also trailing), newlines and carriage returns (XML character references), a NUL-free
#: control character, a non-BMP emoji, a superscript digit, a Unicode line separator.
HOSTILE = [
    'a"""b',
    "c'''d",
    'e"f',
    "g'h",
    "i\\",
    "j\\nk",
    "l\nm",
    "n\r\u043e",
    "p\tq",
    "arm\U0001f600",
    "link²",
    "x\u2028y",
    "ünï",
    "ﬁn",
]


def _attribute(text: str) -> str:
    return quoteattr(text, {"\n": "&#10;", "\r": "&#13;", "\t": "&#9;"})


def _urdf(name: str, links: list[str], joints: list[tuple[str, str, str]]) -> str:
    parts = [f"<robot name={_attribute(name)}>"]
    parts += [f"<link name={_attribute(link)}/>" for link in links]
    for joint, parent, child in joints:
        parts.append(
            f'<joint name={_attribute(joint)} type="revolute"><parent link={_attribute(parent)}/>'
            f'<child link={_attribute(child)}/><axis xyz="0 0 1"/></joint>'
        )
    parts.append("</robot>")
    return "".join(parts)


def _chain(name: str, links: list[str], joints: list[str]) -> str:
    return _urdf(name, links, [(j, links[i], links[i + 1]) for i, j in enumerate(joints)])


def _import(path: Path) -> ModuleType:
    spec = importlib.util.spec_from_file_location(path.stem, path)
    assert spec is not None
    assert spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _mypy(tmp_path: Path, module: Path) -> list[str]:
    env = {**os.environ, "MYPY_FORCE_COLOR": "0", "NO_COLOR": "1"}
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy",
            "--config-file",
            str(ROOT / "pyproject.toml"),
            "--cache-dir",
            str(tmp_path / "cache"),
            "--no-error-summary",
            "--show-error-codes",
            "--hide-error-context",
            "--no-pretty",
            str(module),
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
        env=env,
        timeout=300,
    )
    assert all(OUTPUT.match(line) for line in done.stdout.splitlines()), done.stdout + done.stderr
    return done.stdout.splitlines()


def _check_exact(module: ModuleType, text: str, model_links: list[str], joints: list[str]) -> None:
    """Every link and joint has a constant equal to its name; the module's own are intact."""
    values = [v for k, v in vars(module).items() if not k.startswith("__") and isinstance(v, str)]
    for name in [*model_links, *joints]:
        assert name in values, (name, text)
    assert tuple(model_links) == module.LINKS, text
    assert tuple(joints) == module.JOINT_NAMES, text
    assert module.Link.__args__ == tuple(model_links)
    assert module.Joint.__args__ == tuple(joints)


def test_a_file_name_with_triple_quotes_runs_no_code_on_import(tmp_path: Path) -> None:
    payload = 'x""";import pathlib;pathlib.Path("PWNED").touch();"""y.urdf'
    urdf = tmp_path / payload
    urdf.write_text(_chain("r", ["a", "b"], ["j"]))
    out = tmp_path / 'out"""\nraise SystemExit(3)\n""".py'
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "geotypes.urdf",
            "names",
            str(urdf),
            "--prefix",
            'p"""\\',
            "-o",
            str(out),
        ],
        capture_output=True,
        text=True,
        check=False,
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr
    text = out.read_text(encoding="utf-8")
    copy = tmp_path / "names_copy.py"
    copy.write_text(text, encoding="utf-8")
    cwd = Path.cwd()
    os.chdir(tmp_path)
    try:
        module = _import(copy)
    finally:
        os.chdir(cwd)
    assert not (tmp_path / "PWNED").exists(), text
    assert module.__doc__ is not None
    assert payload in module.__doc__, module.__doc__
    assert 'p"""\\' in module.__doc__
    assert module.LINKS == ('p"""\\a', 'p"""\\b')


@pytest.mark.parametrize("hostile", HOSTILE)
def test_hostile_names_are_written_as_literals(tmp_path: Path, hostile: str) -> None:
    """A robot, link and joint named ``hostile``: the module imports, its constants are exact."""
    links = [hostile, "base" + hostile]
    joints = ["joint" + hostile]
    model = load(_chain(hostile, links, joints))
    text = names_module(model, command=f"python -m geotypes.urdf names {hostile}.urdf")
    path = tmp_path / "hostile_names.py"
    path.write_text(text, encoding="utf-8")
    compile(text, str(path), "exec")  # no SyntaxError
    module = _import(path)
    assert hostile == module.ROBOT
    # the command names the file as typed, a character that is not printable escaped (so
    # that no Python, 3.13 expanding a docstring's tabs, changes it)
    shown = "".join(c if c.isprintable() else repr(c)[1:-1] for c in hostile)
    assert f"names {shown}.urdf``" in (module.__doc__ or "")
    _check_exact(module, text, links, joints)


def test_link_and_joint_names_cannot_redefine_the_modules_own_constants(tmp_path: Path) -> None:
    links = ["robot", "links", "joint_names", "link", "joint", "movable_joint", "final"]
    joints = ["joint_names", "robot", "links"]
    model = load(
        _urdf(
            "bot",
            links,
            [
                (joints[0], "robot", "links"),
                (joints[1], "links", "joint_names"),
                (joints[2], "robot", "link"),
            ]
            + [(f"f{i}", "robot", link) for i, link in enumerate(links[4:])],
        )
    )
    text = names_module(model)
    path = tmp_path / "bot_names.py"
    path.write_text(text, encoding="utf-8")
    module = _import(path)
    assert module.ROBOT == "bot"
    movable = [*joints, *(f"f{i}" for i in range(len(links) - 4))]
    assert tuple(links) == module.LINKS
    assert tuple(movable) == module.JOINT_NAMES
    values = [v for k, v in vars(module).items() if not k.startswith("__") and isinstance(v, str)]
    assert sorted(values) == sorted(["bot", *links, *movable]), text
    assert _mypy(tmp_path, path) == []


def test_every_hostile_name_in_one_module_type_checks(tmp_path: Path) -> None:
    links = ["root", *HOSTILE]
    joints = [f"j{i}" + name for i, name in enumerate(HOSTILE)]
    model = load(_chain("r\U0001f600²", links, joints))
    text = names_module(model)
    path = tmp_path / "all_names.py"
    path.write_text(text, encoding="utf-8")
    module = _import(path)
    assert module.ROBOT == "r\U0001f600²"
    _check_exact(module, text, links, joints)
    assert _mypy(tmp_path, path) == []


def test_the_cli_reports_bad_files_without_a_traceback(tmp_path: Path) -> None:
    urdf = tmp_path / "r.urdf"
    urdf.write_text(_chain("r", ["a", "b"], ["j"]))
    for arguments in (
        [str(tmp_path)],  # a directory
        [str(urdf), "-o", str(tmp_path / "missing" / "out.py")],
        [str(urdf), "-o", str(tmp_path)],
    ):
        done = subprocess.run(
            [sys.executable, "-m", "geotypes.urdf", "names", *arguments],
            capture_output=True,
            text=True,
            check=False,
        )
        assert done.returncode == 1, done.stderr
        assert done.stderr.startswith("error: "), done.stderr
        assert "Traceback" not in done.stderr
