"""Spec-driven scenarios under the simulated clock, with the real shipped models and MuJoCo.

The reduced CI set: every shipped scenario once (seed 0). Interaction and safety
expectations must hold in every trial; task completion depends on the learned
action expert, so the set as a whole must complete most tasks (the full rates come
from ``vita-e scenario run spec/scenarios --trials 30``, recorded in docs/runtime.md).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")

from vita_e.cli import main  # noqa: E402
from vita_e.errors import InputError  # noqa: E402
from vita_e.scenario.schema import KINDS, load_scenario  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = sorted((ROOT / "spec" / "scenarios").glob("*.yaml"))


@pytest.fixture(scope="module")
def session():
    from vita_e.scenario.runner import ScenarioSession

    s = ScenarioSession()
    yield s
    s.close()


def test_every_kind_the_issue_names_is_shipped() -> None:
    kinds = {load_scenario(p).kind for p in SCENARIOS}
    assert kinds == set(KINDS) - {"demo"}
    names = {load_scenario(p).name for p in SCENARIOS}
    assert {"emergency_stop_during_action", "emergency_stop_during_retraction",
            "emergency_stop_during_speech"} <= names


def test_the_recovery_files_are_what_their_tool_writes(tmp_path) -> None:
    """Every ordered pair of tasks crossed with every way to leave a task off, none edited by
    hand; and the tool's check fails on a file that differs."""
    import subprocess
    import sys

    tool = [sys.executable, str(ROOT / "tools" / "recovery_scenarios.py")]
    assert subprocess.run([*tool, "--check"], capture_output=True, text=True).returncode == 0
    names = {p.stem for p in SCENARIOS if p.stem.startswith("recovery_")}
    assert len(names) == 4 * 3 * 5 + 1  # pairs x ways to leave off, and the long session
    assert load_scenario(ROOT / "spec" / "scenarios" / "recovery_long_session.yaml").max_seconds >= 120
    assert subprocess.run([*tool, "--out", str(tmp_path)], capture_output=True).returncode == 0
    edited = tmp_path / "recovery_halt_can_to_toy.yaml"
    edited.write_text(edited.read_text().replace("Stop.", "Halt."))
    check = subprocess.run([*tool, "--check", "--out", str(tmp_path)], capture_output=True, text=True)
    assert check.returncode == 1 and "recovery_halt_can_to_toy.yaml: differs" in check.stderr


@pytest.fixture(scope="module")
def reduced_run(session, tmp_path_factory):
    out = tmp_path_factory.mktemp("scenarios")
    return {p.stem: session.run(load_scenario(p), 0, out / p.stem) for p in SCENARIOS}


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_interaction_and_safety_expectations_hold(reduced_run, path) -> None:
    r = reduced_run[path.stem]
    # what the learned models decide is judged by the next test: a task not completed, and a
    # timeline that stalls on it (a step waiting for the task to end, or for a switch the
    # controller refused). An expectation about an input never said still fails here.
    broken = [v.why for v in r.verdicts if not v.passed and v.type not in ("task_completed", "timeline")]
    assert broken == [], broken
    assert Path(r.files["trace"]).is_file() and Path(r.files["timeline"]).is_file()
    assert main(["trace", "check", r.files["trace"]]) == 0


def test_most_tasks_complete_with_end_spoken(reduced_run) -> None:
    verdicts = [v for r in reduced_run.values() for v in r.verdicts if v.type == "task_completed"]
    assert len(verdicts) >= 5
    assert sum(v.passed for v in verdicts) >= 0.6 * len(verdicts), [v.why for v in verdicts]


def test_same_seed_same_trace_under_the_simulated_clock(session, tmp_path) -> None:
    scn = load_scenario(ROOT / "spec" / "scenarios" / "emergency_stop_during_action.yaml")
    a = session.run(scn, 3, tmp_path / "a", picture=False)
    b = session.run(scn, 3, tmp_path / "b", picture=False)
    c = session.run(scn, 4, tmp_path / "c", picture=False)
    ta, tb = (Path(r.files["trace"]).read_text() for r in (a, b))
    assert ta == tb
    motion = [[(s.tick, round(s.speed, 9)) for s in r.record.ticks] for r in (a, b, c)]
    assert motion[0] == motion[1]
    assert motion[0] != motion[2]  # another seed: another scene and other expert noise


def test_a_timeline_that_never_gets_there_fails_its_expectations_without_crashing(
        session, tmp_path) -> None:
    f = tmp_path / "stuck.yaml"
    f.write_text("name: stuck\nkind: emergency_stop\nmax_seconds: 2\ntimeline:\n"
                 "  - {at: 0.2, say: \"What do you see?\", label: q}\n"
                 "  - {when: retracting, say: \"Stop!\", label: stop}\n"
                 "expect:\n  - {type: halted, after: stop}\n")
    r = session.run(load_scenario(f), 0, picture=False)
    assert not r.success
    assert any("never said" in x for x in r.failures)
    assert any("timeline stopped at step 2" in x for x in r.failures)


def test_scenario_run_json_contract(tmp_path, capsys) -> None:
    path = ROOT / "spec" / "scenarios" / "voice_interruption.yaml"
    assert main(["scenario", "run", str(path), "--json", "--out", str(tmp_path),
                 "--no-picture"]) == 0
    out = json.loads(capsys.readouterr().out)
    (s,) = out["scenarios"]
    assert {"name", "kind", "trials", "successes", "success_rate", "metrics"} <= set(s)
    assert s["kind"] == "voice_interruption" and s["trials"] == 1
    assert {"median", "p95"} <= set(s["metrics"]["speech_cut_s"])


@pytest.mark.parametrize("text,message", [
    ("name: x\nkind: dance\ntimeline: [{at: 1, say: hi}]\nexpect: []\n", "kind"),
    ("name: x\nkind: noise\ntimeline: [{at: 1}]\nexpect: []\n", "exactly one of say"),
    ("name: x\nkind: noise\ntimeline: [{at: 1, say: hi, label: a}]\n"
     "expect: [{type: ignored, after: b}]\n", "'b' is not a timeline label"),
    ("name: x\nkind: noise\nscene: {objects: [can, sofa]}\ntimeline: [{at: 1, say: hi}]\n"
     "expect: []\n", "unknown object 'sofa'"),
    ("name: x\nkind: noise\ntimeline: [{at: 1, say: hi}]\n"
     "expect: [{type: task_completed, task: fly}]\n", "unknown task"),
    ("name: [x\n", "not valid YAML"),
])
def test_bad_scenario_files_get_one_line_naming_file_and_field(tmp_path, capsys, text,
                                                                message) -> None:
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(InputError, match=message):
        load_scenario(f)
    assert main(["scenario", "run", str(f)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and str(f) in err and "Traceback" not in err


@pytest.mark.parametrize("command", [["scenario", "run", str(SCENARIOS[0])],
                                     ["demo"]])
def test_process_workers_on_the_simulated_clock_are_a_usage_error(capsys, command) -> None:
    assert main([*command, "--workers", "process"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "Traceback" not in err
    assert "--workers process --clock sim: workers 'process' needs clock 'real'" in err


@pytest.mark.parametrize(("flags", "workers"), [
    (["--clock", "real"], "process"),  # the real clock's default: measured the better
    (["--clock", "real", "--workers", "thread"], "thread"),
    (["--clock", "sim"], "thread"),  # the simulated clock runs its calls in the loop
])
def test_the_workers_follow_the_clock_unless_given(flags, workers) -> None:
    import argparse

    from vita_e.scenario.cli import add_workers_option, runtime_config

    p = argparse.ArgumentParser()
    p.add_argument("--clock", choices=("sim", "real"), default="sim")
    add_workers_option(p)
    assert runtime_config(p.parse_args(flags)).workers == workers


def test_demo_runs_the_whole_session_and_writes_video_and_picture(tmp_path, capsys) -> None:
    code = main(["demo", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    for line in ('"Stop!"', "retracting along the action stack", "STOP (category 1",
                 "acts: pick up the can", "STOP (category 2, task_end)"):
        assert line in out
    assert (tmp_path / "camera.mp4").stat().st_size > 10_000
    assert (tmp_path / "timeline.png").is_file() and (tmp_path / "trace.jsonl").is_file()
    assert str(tmp_path / "camera.mp4") in out
    result = json.loads((tmp_path / "result.json").read_text())
    assert code == (0 if result["success"] else 1)
    assert result["success"], result["failures"]
