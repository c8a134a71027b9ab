"""The top-level command line: a bare ``vita-e`` prints what it can do."""

from __future__ import annotations

import subprocess
import sys


def test_a_bare_vita_e_prints_its_usage_and_every_command() -> None:
    r = subprocess.run([sys.executable, "-m", "vita_e"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stderr == ""
    assert r.stdout.startswith("usage: vita-e")
    for command in ("verify", "trace", "robot", "train", "eval", "demo", "scenario", "serve",
                    "client"):
        assert command in r.stdout
    assert "``" not in r.stdout  # plain text, not reStructuredText
