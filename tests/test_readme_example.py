"""The README's library example, run exactly as written (the block after the marker)."""

from __future__ import annotations

import os
import re
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_library_example_runs_and_does_what_it_says(tmp_path, monkeypatch, capsys) -> None:
    text = README.read_text(encoding="utf-8")
    m = re.search(r"<!-- example: library -->\n```python\n(.*?)```", text, re.S)
    assert m, "README lost its library example"
    monkeypatch.chdir(tmp_path)
    scope: dict = {}
    exec(compile(m.group(1), "README.md", "exec"), scope)  # noqa: S102 - the example itself
    out = capsys.readouterr().out
    rt = scope["rt"]
    kinds = [c.item.kind for c in rt.record.commands]
    assert "start_action_loop" in kinds and "halt" in kinds
    assert "model II" in out or "model I" in out
    assert (tmp_path / "runs" / "example" / "trace.jsonl").stat().st_size > 0
    said_stop = next(i.t for i in rt.record.inputs if i.text == "Stop!")
    halts = [c for c in rt.record.commands if c.item.kind == "halt" and c.t >= said_stop]
    assert halts[0].item.reason == "halt" and halts[0].t - said_stop <= 0.1
    assert [s.model for s in rt.record.speech][:2] == ["I", "II"]  # Standby answered
