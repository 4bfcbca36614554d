"""The pre-commit hook, end to end: the real pre-commit on a scratch git repository.

This repository's working tree is committed as it is into a scratch hook
repository (so the test checks the hook file and package being tested, committed
or not), and a user's repository points its ``.pre-commit-config.yaml`` at it by
path and commit. pre-commit clones it and pip-installs it, with its dependencies
from the package index, into the hook's environment; ``git commit`` then runs
mypy with the plugin: refused on the seed's mistake, with the paper's message,
accepted on the correct file.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.integration.tools import (
    CORRECT,
    MISTAKE,
    ROOT,
    SEED_MESSAGE,
    clean_env,
    module_available,
    mypy_config,
    run,
)
from tests.steps import Steps

#: First commit: pre-commit builds the hook environment (pip install of geotypes).
INSTALL_TIMEOUT = 900


def git_env(home: Path) -> dict[str, str]:
    gitconfig = home / "gitconfig"
    gitconfig.write_text(
        "[user]\n\tname = Test\n\temail = test@example.invalid\n[init]\n\tdefaultBranch = main\n",
        encoding="utf-8",
    )
    return clean_env(
        GIT_CONFIG_GLOBAL=str(gitconfig),
        GIT_CONFIG_NOSYSTEM="1",
        PRE_COMMIT_HOME=str(home / "pre-commit-cache"),
    )


def snapshot_of_working_tree(destination: Path, env: dict[str, str]) -> str:
    """Commit this working tree's files (tracked and new, not ignored) in a new repository."""
    listed = run(
        ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        cwd=ROOT,
        timeout=60,
        env=env,
    )
    if listed.returncode != 0:
        pytest.skip(f"not a git checkout: {listed.stderr.strip()}")
    destination.mkdir()
    for name in filter(None, listed.stdout.split("\0")):
        source = ROOT / name
        if source.is_file():
            (destination / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, destination / name)
    run(["git", "init", "-q"], cwd=destination, timeout=60, env=env, check=True)
    run(["git", "add", "-A"], cwd=destination, timeout=60, env=env, check=True)
    run(["git", "commit", "-q", "-m", "snapshot"], cwd=destination, timeout=60, env=env, check=True)
    head = run(["git", "rev-parse", "HEAD"], cwd=destination, timeout=60, env=env, check=True)
    return head.stdout.strip()


def commit(repo: Path, env: dict[str, str], message: str) -> subprocess.CompletedProcess[str]:
    run(["git", "add", "-A"], cwd=repo, timeout=60, env=env, check=True)
    return run(["git", "commit", "-m", message], cwd=repo, timeout=INSTALL_TIMEOUT, env=env)


class Hook:
    """A user's repository whose pre-commit configuration names this repository's hook."""

    def __init__(self, base: Path) -> None:
        self.env = git_env(base)
        rev = snapshot_of_working_tree(base / "geotypes", self.env)
        self.user = base / "user"
        self.user.mkdir()
        run(["git", "init", "-q"], cwd=self.user, timeout=60, env=self.env, check=True)
        mypy_config(self.user)
        (self.user / ".pre-commit-config.yaml").write_text(
            "repos:\n"
            f"  - repo: {base / 'geotypes'}\n"
            f"    rev: {rev}\n"
            "    hooks:\n"
            "      - id: geotypes\n",
            encoding="utf-8",
        )

    def install(self) -> subprocess.CompletedProcess[str]:
        """``pre-commit install --install-hooks``: the hook's environment is built (a pip
        install of geotypes), as a first commit would."""
        return run(
            [sys.executable, "-m", "pre_commit", "install", "--install-hooks"],
            cwd=self.user,
            timeout=INSTALL_TIMEOUT,
            env=self.env,
        )

    def commit_file(self, source: Path, message: str) -> subprocess.CompletedProcess[str]:
        (self.user / "motion.py").write_text(source.read_text(encoding="utf-8"), encoding="utf-8")
        return commit(self.user, self.env, message)


@pytest.fixture(scope="module")
def hook(
    tmp_path_factory: pytest.TempPathFactory,
) -> tuple[Hook, Steps[subprocess.CompletedProcess[str]]]:
    """The hook installed, then a commit of the seed's mistake, then of its correction:
    one test per step (tests/steps.py), since each takes seconds."""
    module_available("pre_commit", "pre-commit")
    user = Hook(tmp_path_factory.mktemp("pre-commit"))
    steps: Steps[subprocess.CompletedProcess[str]] = Steps()
    steps.add("install", user.install)
    steps.add("mistake", lambda: user.commit_file(MISTAKE, "the seed's mistake"))
    steps.add("correct", lambda: user.commit_file(CORRECT, "the seed, done right"))
    return user, steps


def test_hook_environment_installs(
    hook: tuple[Hook, Steps[subprocess.CompletedProcess[str]]],
) -> None:
    assert (ROOT / ".pre-commit-hooks.yaml").is_file()
    installed = hook[1]["install"]
    assert installed.returncode == 0, installed.stdout + installed.stderr


def test_hook_refuses_the_seed_mistake(
    hook: tuple[Hook, Steps[subprocess.CompletedProcess[str]]],
) -> None:
    user, steps = hook
    refused = steps["mistake"]
    output = refused.stdout + refused.stderr
    assert refused.returncode != 0, output
    assert f"motion.py:14: error: {SEED_MESSAGE}  [geo-point]" in output, output
    assert "Failed" in output, output
    head = run(
        ["git", "rev-parse", "--verify", "-q", "HEAD"], cwd=user.user, timeout=60, env=user.env
    )
    assert head.returncode != 0, "the mistaken commit was made"


def test_hook_accepts_the_correct_file(
    hook: tuple[Hook, Steps[subprocess.CompletedProcess[str]]],
) -> None:
    user, steps = hook
    accepted = steps["correct"]
    output = accepted.stdout + accepted.stderr
    assert accepted.returncode == 0, output
    assert "Passed" in output, output
    log = run(["git", "log", "--format=%s"], cwd=user.user, timeout=60, env=user.env, check=True)
    assert log.stdout.split("\n")[0] == "the seed, done right"


def readme_hook() -> str:
    """The README's ``.pre-commit-config.yaml``: its yaml block that names ``repo: local``."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = [block.split("```")[0] for block in text.split("```yaml\n")[1:]]
    found = [block for block in blocks if "repo: local" in block]
    assert len(found) == 1, "the README shows one pre-commit configuration"
    return found[0]


def test_the_readme_hook_works_as_printed(tmp_path: Path) -> None:
    """The README's snippet, copied as it is: the mypy of the active venv, with the plugin."""
    module_available("pre_commit", "pre-commit")
    env = git_env(tmp_path)
    env["PATH"] = f"{sys.executable.rsplit('/', 1)[0]}:{env.get('PATH', '')}"  # venv active
    user = tmp_path / "user"
    user.mkdir()
    run(["git", "init", "-q"], cwd=user, timeout=60, env=env, check=True)
    mypy_config(user)
    (user / ".pre-commit-config.yaml").write_text(readme_hook(), encoding="utf-8")
    run([sys.executable, "-m", "pre_commit", "install"], cwd=user, timeout=120, env=env, check=True)

    (user / "motion.py").write_text(MISTAKE.read_text(encoding="utf-8"), encoding="utf-8")
    refused = commit(user, env, "the seed's mistake")
    output = refused.stdout + refused.stderr
    assert refused.returncode != 0, output
    assert f"motion.py:14: error: {SEED_MESSAGE}  [geo-point]" in output, output

    (user / "motion.py").write_text(CORRECT.read_text(encoding="utf-8"), encoding="utf-8")
    accepted = commit(user, env, "the seed, done right")
    assert accepted.returncode == 0, accepted.stdout + accepted.stderr
