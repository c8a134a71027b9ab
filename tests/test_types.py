"""The interaction core type-checks strictly (mypy, configured in pyproject.toml)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_the_core_type_checks_strictly() -> None:
    r = subprocess.run([sys.executable, "-m", "mypy", "--no-error-summary"], cwd=ROOT,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]


def test_every_ignore_in_the_core_names_its_error_code() -> None:
    """A bare ``type: ignore`` silences every error on its line, also the next one made there."""
    bare = [f"{p.relative_to(ROOT)}:{n}" for p in sorted((ROOT / "vita_e" / "fsm").glob("*.py"))
            for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1)
            if "type: ignore" in line and "type: ignore[" not in line]
    assert not bare, bare
