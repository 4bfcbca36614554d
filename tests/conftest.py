"""Collection: tests that need what only the team's checkout has are not collected elsewhere."""

from __future__ import annotations

import os

from tests.test_design_copies import design_folder

#: In a user's clone there is no design folder: its copies test is left out, not skipped.
collect_ignore: list[str] = []
if os.environ.get("CI", "").lower() not in ("1", "true", "yes") and design_folder() is None:
    collect_ignore.append("test_design_copies.py")
