"""How the package's command lines end: a reader that stops early is not an error of ours.

``python -m geotypes | head -3`` closes the pipe before the report is written; Python
would print a ``BrokenPipeError`` traceback. As other command-line tools do, the command
then stops quietly (exit status 1, the convention for a write that could not finish).
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable
from typing import NoReturn

__all__ = ["run"]


def run(main: Callable[[], int | None]) -> NoReturn:
    """Exit with ``main()``'s status; a closed standard output ends the command quietly."""
    try:
        status = main()
        sys.stdout.flush()
    except BrokenPipeError:
        # Python flushes stdout again at exit: point it at devnull so that flush is silent.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        sys.exit(1)
    sys.exit(status)
