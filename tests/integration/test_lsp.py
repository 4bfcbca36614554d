"""The editor path: python-lsp-server with pylsp-mypy, spoken to over stdio.

The document holds the seed's mistake; the server must publish a diagnostic with
the paper's message and our code on the argument's range, and clear it once the
document is fixed (live mode: pylsp-mypy checks the unsaved buffer). Run with
mypy found on PATH (pylsp-mypy runs the ``mypy`` command) and without (it runs
mypy in its own process, where the plugin is loaded once and runs many times).
"""

from __future__ import annotations

import json
import os
import queue
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import IO, Any

import pytest

from tests.integration.tools import (
    BIN,
    CORRECT,
    MISTAKE,
    SEED_MESSAGE,
    clean_env,
    module_available,
    mypy_config,
)

#: How long to wait for the server to answer or to publish diagnostics.
WAIT = 120.0


class Server:
    """A language server process and a minimal JSON-RPC client for it."""

    def __init__(self, cwd: Path, env: dict[str, str]) -> None:
        self.process = subprocess.Popen(
            [sys.executable, "-m", "pylsp"],
            cwd=cwd,
            env=env,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
        )
        self.messages: queue.Queue[dict[str, Any]] = queue.Queue()
        self.next_id = 0
        assert self.process.stdout is not None
        threading.Thread(target=self._read, args=(self.process.stdout,), daemon=True).start()

    def _read(self, stream: IO[bytes]) -> None:
        while True:
            length = None
            while True:
                header = stream.readline()
                if not header:
                    return
                if header in (b"\r\n", b"\n"):
                    break
                name, _, value = header.decode("ascii").partition(":")
                if name.strip().lower() == "content-length":
                    length = int(value.strip())
            assert length is not None
            self.messages.put(json.loads(stream.read(length)))

    def send(self, message: dict[str, Any]) -> None:
        body = json.dumps({"jsonrpc": "2.0", **message}).encode()
        assert self.process.stdin is not None
        self.process.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        self.process.stdin.flush()

    def notify(self, method: str, params: dict[str, Any]) -> None:
        self.send({"method": method, "params": params})

    def request(self, method: str, params: dict[str, Any]) -> Any:
        self.next_id += 1
        ident = self.next_id
        self.send({"id": ident, "method": method, "params": params})
        answer = self.wait_for(lambda m: m.get("id") == ident and "method" not in m, method)
        assert "error" not in answer, answer
        return answer.get("result")

    def wait_for(self, wanted: Any, what: str) -> dict[str, Any]:
        deadline = time.monotonic() + WAIT
        seen: list[dict[str, Any]] = []
        while time.monotonic() < deadline:
            try:
                message = self.messages.get(timeout=max(0.0, deadline - time.monotonic()))
            except queue.Empty:
                break
            if wanted(message):
                return message
            seen.append(message)
        raise AssertionError(f"no {what} within {WAIT:.0f} s; got:\n{json.dumps(seen)[-3000:]}")

    def close(self) -> None:
        try:
            self.request("shutdown", {})
            self.notify("exit", {})
            self.process.wait(timeout=30)
        except Exception:
            pass
        finally:
            if self.process.poll() is None:
                self.process.kill()
                self.process.wait(timeout=30)


def mypy_diagnostics(uri: str) -> Any:
    """A predicate: a publishDiagnostics for ``uri`` (returns it, mypy's only)."""

    def wanted(message: dict[str, Any]) -> bool:
        return (
            message.get("method") == "textDocument/publishDiagnostics"
            and message["params"]["uri"] == uri
        )

    return wanted


def from_mypy(message: dict[str, Any]) -> list[dict[str, Any]]:
    return [d for d in message["params"]["diagnostics"] if d.get("source") == "mypy"]


def settings(live_mode: bool) -> dict[str, Any]:
    off = {"enabled": False}
    return {
        "pylsp": {
            "plugins": {
                "pylsp_mypy": {"enabled": True, "live_mode": live_mode},
                "pycodestyle": off,
                "pyflakes": off,
                "mccabe": off,
                "pydocstyle": off,
                "pylint": off,
                "flake8": off,
            }
        }
    }


@pytest.mark.parametrize("mypy_on_path", [False, True], ids=["in-process", "mypy-command"])
def test_diagnostic_on_the_argument_then_cleared(tmp_path: Path, mypy_on_path: bool) -> None:
    module_available("pylsp", "python-lsp-server")
    module_available("pylsp_mypy", "pylsp-mypy")
    mypy_config(tmp_path)
    document = tmp_path / "motion.py"
    text = MISTAKE.read_text(encoding="utf-8")
    document.write_text(text, encoding="utf-8")
    uri = document.as_uri()

    path = [p for p in os.environ.get("PATH", "").split(os.pathsep) if Path(p) != BIN]
    if mypy_on_path:
        path.insert(0, str(BIN))
    server = Server(tmp_path, clean_env(PATH=os.pathsep.join(path)))
    try:
        server.request(
            "initialize",
            {"processId": os.getpid(), "rootUri": tmp_path.as_uri(), "capabilities": {}},
        )
        server.notify("initialized", {})
        server.notify("workspace/didChangeConfiguration", {"settings": settings(live_mode=True)})
        server.notify(
            "textDocument/didOpen",
            {"textDocument": {"uri": uri, "languageId": "python", "version": 1, "text": text}},
        )
        published = server.wait_for(
            lambda m: mypy_diagnostics(uri)(m) and from_mypy(m), "mypy diagnostic"
        )
        (diagnostic,) = from_mypy(published)
        assert diagnostic["message"] == SEED_MESSAGE
        assert diagnostic["code"] == "geo-point"
        assert diagnostic["severity"] == 1  # Error
        line = text.splitlines()[13]
        start = line.index("(e2_from_e3)") + 1
        assert diagnostic["range"] == {
            "start": {"line": 13, "character": start},
            "end": {"line": 13, "character": start + len("e2_from_e3")},
        }

        fixed = CORRECT.read_text(encoding="utf-8")
        server.notify(
            "textDocument/didChange",
            {"textDocument": {"uri": uri, "version": 2}, "contentChanges": [{"text": fixed}]},
        )
        server.wait_for(lambda m: mypy_diagnostics(uri)(m) and not from_mypy(m), "cleared")
    finally:
        server.close()
