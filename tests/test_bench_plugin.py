"""The plugin benchmark's generators write correct geotypes code.

A small generated project (and module) runs: the runtime checks every
constraint, so a generator that drifts from the rules table fails here rather
than in the middle of a benchmark run. mypy with the plugin reports nothing on
it, and neither does mypy without it under the benchmark's configuration (the
two codes of its false errors switched off).
"""

from __future__ import annotations

import io
import subprocess
import sys
from contextlib import redirect_stdout
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

import bench_plugin  # noqa: E402  (benchmarks/ is not a package)


@pytest.fixture(scope="module")
def project(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("bench_project")
    files = bench_plugin.generate_project(modules=3, functions=2, operations=12)
    return bench_plugin._write_project(root, files)  # runs it: raises on a broken constraint


def test_the_generated_module_runs() -> None:
    source = bench_plugin.generate(120)
    with redirect_stdout(io.StringIO()):
        exec(compile(source, "chained.py", "exec"), {"__name__": "__main__"})


def test_the_project_has_what_the_benchmark_says(project: Path) -> None:
    texts = {path.name: path.read_text() for path in project.glob("*.py")}
    assert {"helpers.py", "main.py", "m00.py", "m01.py", "m02.py"} <= set(texts)
    last = texts["m02.py"]
    assert "from bench_project import m0" in last  # calls across modules
    assert "def chain_02_0(" in last  # user functions ...
    assert "Lit[" in last  # ... annotated with literal names
    assert "relay(link(" in last  # generic helpers
    assert "hop(" in last  # a generic user function
    assert last.count(bench_plugin.EDITED) == 2  # the daemon's edited line


@pytest.mark.parametrize("plugin", [True, False])
def test_mypy_reports_nothing_on_the_project(project: Path, plugin: bool) -> None:
    scratch = bench_plugin.Scratch(project.parent)
    command = scratch.command(project, plugin, project.parent / f".cache-{plugin}")
    done = subprocess.run(
        command, cwd=project.parent, capture_output=True, text=True, check=False, timeout=600
    )
    assert done.returncode == 0, done.stdout + done.stderr


@pytest.fixture(scope="module")
def ports(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("bench_ports")
    files = bench_plugin.generate_ports(modules=2)
    return bench_plugin._write_project(root, files, bench_plugin.PORTS)  # runs it


def test_the_ports_have_what_the_benchmark_says(ports: Path) -> None:
    text = (ports / "p01.py").read_text()
    assert "PoseCoord.of(" in text  # frames
    assert "graph.pose(" in text  # graph queries by frames
    assert "for frame in (" in text  # a loop over frames
    assert "for link in (" in text  # a loop over links
    assert "pose_in(" in text  # helpers generic over names
    assert "derived(graph" in text
    assert "def locate_0(a_b: PoseCoord[" in text  # annotated user functions
    assert "NewType" in (ports / "frames.py").read_text()  # roles from a config
    assert text.count(bench_plugin.EDITED) == 4  # the daemon's edited line


@pytest.mark.parametrize("plugin", [True, False])
def test_mypy_accepts_the_ports(ports: Path, plugin: bool) -> None:
    """With the plugin: nothing; without it: only the codes the timed runs switch off."""
    scratch = bench_plugin.Scratch(ports.parent)
    command = scratch.command(ports, plugin, ports.parent / f".cache-{plugin}")
    done = subprocess.run(
        command, cwd=ports.parent, capture_output=True, text=True, check=False, timeout=600
    )
    assert done.returncode == 0, done.stdout + done.stderr
