"""`vita-e robot ...` through the project's CLI entry point."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from vita_e.cli import main
from vita_e.robot.dataset import Dataset


def _json(capsys: pytest.CaptureFixture[str]) -> dict:
    return json.loads(capsys.readouterr().out.strip().splitlines()[-1])


def test_expert_json_has_exactly_the_documented_keys(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["robot", "expert", "--task", "pick up the toy", "--episodes", "2",
                 "--seed", "40", "--json"]) == 0
    out = _json(capsys)
    assert set(out) == {"task", "episodes", "successes", "success_rate"}
    assert out == {"task": "pick up the toy", "episodes": 2, "successes": 2, "success_rate": 1.0}


def test_stopping_json_rows(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["robot", "stopping", "--json"]) == 0
    rows = _json(capsys)["rows"]
    assert len(rows) == 9
    assert all(set(r) == {"category", "speed_fraction", "ticks_to_command", "stop_time_s",
                          "stop_distance_rad"} for r in rows)
    assert {(r["category"], r["speed_fraction"]) for r in rows} == {
        (c, f) for c in (0, 1, 2) for f in (0.33, 0.66, 1.0)}
    assert all(r["ticks_to_command"] == 0 for r in rows if r["category"] == 0)
    assert all(r["ticks_to_command"] > 0 for r in rows if r["category"] != 0)


def test_demos_then_replay(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "ds"
    assert main(["robot", "demos", "--task", "pick up the can", "--episodes", "2", "--out",
                 str(out), "--image-size", "24", "--image-every", "4", "--quiet", "--json"]) == 0
    summary = _json(capsys)
    assert summary["episodes"] == 2 and summary["bytes"] > 0
    ds = Dataset(out)
    assert len(ds) == 2 and ds.manifest.cameras == {"front": (24, 24)}
    rec, arrays = next(iter(ds))
    assert rec.success and rec.instruction == "pick up the can" and rec.scene.has("can")
    t = rec.num_steps
    assert arrays["state"].shape == (t, 8) and arrays["action"].shape == (t, 8)
    assert arrays["image_front"].shape == (rec.num_images, 24, 24, 3)
    assert list(arrays["image_tick"]) == list(range(0, t, 4))
    assert np.all(np.diff(arrays["tick"]) == 1)
    # the archives are compressed
    raw = sum(a.nbytes for a in arrays.values())
    assert (out / rec.file).stat().st_size < raw

    gif = tmp_path / "ep.gif"
    assert main(["robot", "replay", "--data", str(out), "--episode", "1", "--out", str(gif)]) == 0
    assert gif.stat().st_size > 0
    sim_gif = tmp_path / "sim.gif"
    assert main(["robot", "replay", "--data", str(out), "--episode", "0", "--out", str(sim_gif),
                 "--source", "sim"]) == 0
    assert "bit-identical" in capsys.readouterr().out

    # a tampered action stream is caught by the replay check
    path = out / rec.file
    with np.load(path) as z:
        data = {k: z[k] for k in z.files}
    data["action_exact"][5, 0] += 0.01
    np.savez_compressed(path, **data)
    assert main(["robot", "replay", "--data", str(out), "--episode", "0", "--out", str(sim_gif),
                 "--source", "sim"]) == 1


def test_tasks_and_render(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["robot", "tasks", "--json"]) == 0
    assert len(_json(capsys)["tasks"]) == 4
    png = tmp_path / "scene.png"
    assert main(["robot", "render", "--objects", "toy,plate", "--image-size", "32",
                 "--out", str(png)]) == 0
    assert png.stat().st_size > 0


@pytest.mark.parametrize(("argv", "needle"), [
    (["robot", "expert", "--task", "juggle", "--episodes", "1"], "unknown task 'juggle'"),
    (["robot", "expert", "--task", "pick up the can", "--episodes", "0"], "--episodes 0"),
    (["robot", "expert", "--task", "pick up the can", "--episodes", "1", "--video", "x.avi"],
     "--video x.avi"),
    (["robot", "demos", "--task", "pick up the can", "--episodes", "1", "--out", "{tmp}/d",
      "--image-size", "3"], "--image-size 3"),
    (["robot", "replay", "--data", "{tmp}/missing", "--out", "{tmp}/a.gif"], "manifest.json"),
    (["robot", "render", "--objects", "can,banana", "--out", "{tmp}/a.png"],
     "unknown object 'banana'"),
    (["robot", "render", "--out", "{tmp}/a.jpg"], "must end in .png"),
])
def test_bad_input_is_one_line_and_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                          argv: list[str], needle: str) -> None:
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert needle in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_replay_bad_episode_and_corrupt_index(tmp_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "ds"
    assert main(["robot", "demos", "--task", "pick up the toy", "--episodes", "1", "--out",
                 str(out), "--image-size", "16", "--image-every", "50", "--quiet"]) == 0
    capsys.readouterr()
    assert main(["robot", "replay", "--data", str(out), "--episode", "7",
                 "--out", str(tmp_path / "a.gif")]) == 2
    assert "no episode 7" in capsys.readouterr().err
    # an existing dataset is not silently overwritten
    assert main(["robot", "demos", "--task", "pick up the toy", "--episodes", "1", "--out",
                 str(out), "--quiet"]) == 2
    assert "--overwrite" in capsys.readouterr().err
    with open(out / "episodes.jsonl", "a") as f:
        f.write('{"index": "x"}\n')
    assert main(["robot", "replay", "--data", str(out), "--out", str(tmp_path / "a.gif")]) == 2
    assert "episodes.jsonl line 2" in capsys.readouterr().err
