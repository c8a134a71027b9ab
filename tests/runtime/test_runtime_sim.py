"""The runtime under the simulated clock: scripted models (test doubles), the real
MuJoCo robot, the real core, monitors and trace."""

from __future__ import annotations

import copy

import numpy as np
import pytest

from tests.runtime.conftest import REPLIES, DriftExpert, RaisingController, scripted_models
from vita_e.cli import main
from vita_e.fsm import events as ev
from vita_e.fsm.spec import load_spec_data, spec_from_data
from vita_e.policy.scripted import ScriptedController
from vita_e.runtime import ModelInstance, Runtime, RuntimeConfig


def first(rt: Runtime, kind: type, after: float = 0.0, pred=None):
    return rt.record.first(kind, after, pred)


def halt_epoch(rt: Runtime) -> int:
    """The epoch of the action loop the halt cancelled."""
    return [c.item.epoch for c in rt.record.commands_of(ev.CancelActionLoop)][-1]


def acting(robot, config: RuntimeConfig | None = None, models=None, **kw) -> Runtime:
    rt = Runtime(models or scripted_models(), robot, config=config, **kw)
    rt.say("pick up the can")
    rt.run_for(1.0)
    assert rt.driver.buffer is not None and rt.record.ticks[-1].moving
    return rt


def test_halt_takes_effect_at_the_next_tick_in_the_middle_of_a_chunk(robot) -> None:
    rt = acting(robot)
    t_say = rt.now
    rt.say("stop")
    rt.run_for(1.0)
    halt = first(rt, ev.Halt, t_say)
    assert halt is not None and halt.item.category == 1
    assert halt.t - t_say <= rt.period + 1e-9  # decided within the tick, stopped at the next
    last_chunk = max(c.t for c in rt.record.commands_of(ev.ExecuteChunk) if c.t < halt.t)
    assert (halt.t - last_chunk) / rt.period < 16  # the chunk in progress was cut short
    after = [s for s in rt.record.ticks if s.t >= halt.t]
    assert not any(s.moving for s in after)  # no chunk action from the halt tick on
    stopped = rt.record.first_stopped_after(halt.t)
    assert stopped is not None and stopped - t_say < 0.6
    assert rt.record.violations == []


def test_estop_input_stops_within_one_tick_without_any_model(robot) -> None:
    rt = acting(robot)
    calls = len(rt.record.calls)
    t = rt.now
    rt.press_estop()
    rt.step()
    halt = first(rt, ev.Halt, t)
    assert halt is not None and halt.item.category == 0 and halt.t - t <= rt.period
    assert first(rt, ev.CancelActionLoop, t) is not None
    rt.run_for(1.0)
    assert not any(s.moving for s in rt.record.ticks if s.t >= t)
    assert len([c for c in rt.record.calls[calls:] if c["start"] >= t + rt.period]) == 0
    rt.reset_estop()
    rt.run_for(0.5)
    assert not any(s.moving for s in rt.record.ticks if s.t >= t)  # the reset restarts nothing


def test_a_cancelled_inference_delivers_nothing_after_the_cancel(robot) -> None:
    rt = Runtime(scripted_models(), robot)
    rt.say("what do you see")
    rt.step()  # the turn starts; its pieces arrive over the next ~60 ms
    rt.press_estop()  # aborts it while it is still streaming
    rt.run_for(1.0)
    cancel = first(rt, ev.CancelInference)
    assert cancel is not None
    late = [s for s in rt.record.events if isinstance(s.item, ev.ModelOutput)
            and s.item.turn == cancel.item.turn and s.t > cancel.t]
    assert late == []
    assert rt.speech.segments == []


def test_late_results_of_a_dead_epoch_are_dropped_by_the_core(robot) -> None:
    from vita_e.runtime import LatencyModel

    slow = LatencyModel(chunk_s=0.07)  # ~0.1 s per chunk call: one is in flight most ticks
    rt = acting(robot, RuntimeConfig(late_outputs=True, chunk_pace_ticks=0, latency=slow))
    for _ in range(10):  # stop while a chunk call will still finish after the halt
        if rt.record.calls[-1]["kind"] == "chunk" and rt.record.calls[-1]["end"] > rt.now + rt.period:
            break
        rt.step()
    t = rt.now
    rt.say("stop")
    rt.run_for(1.0)
    halt = first(rt, ev.Halt, t)
    dropped = [c.item for c in rt.record.commands_of(ev.Dropped, halt.t)]
    assert any(d.what == "chunk_ready" and d.tag == halt_epoch(rt) for d in dropped), dropped
    assert rt.record.commands_of(ev.ExecuteChunk, halt.t) == []
    assert not any(s.moving for s in rt.record.ticks if s.t >= halt.t)


def test_question_during_action_is_answered_by_the_standby_and_the_arm_keeps_moving(robot) -> None:
    rt = acting(robot)
    t = rt.now
    rt.say("what are you doing")
    rt.run_for(1.0)
    speak = first(rt, ev.Speak, t)
    assert speak is not None and speak.item.role == "standby" and speak.t - t <= 0.15
    assert first(rt, ev.Halt, t) is None and first(rt, ev.CancelActionLoop, t) is None
    window = [s for s in rt.record.ticks if s.t >= t]
    assert all(s.moving for s in window)


def test_switch_retracts_before_the_new_task_moves(robot) -> None:
    rt = acting(robot)
    t = rt.now
    rt.say("put the toy in the basket")
    rt.run_for(8.0)
    retract = first(rt, ev.Retract, t)
    done = [s for s in rt.record.events if isinstance(s.item, ev.RetractionDone)]
    loop = first(rt, ev.StartActionLoop, t)
    assert retract is not None and done and loop is not None
    assert loop.item.instruction == "put the toy in the basket"
    assert loop.t >= done[0].t
    assert first(rt, ev.ExecuteChunk, t, lambda c: c.epoch == loop.item.epoch).t >= done[0].t
    assert rt.record.violations == []


def test_a_model_that_raises_stops_the_robot_and_the_standby_takes_over(robot) -> None:
    ctrl = RaisingController(dict(REPLIES))
    models = (ModelInstance(ctrl, DriftExpert()), scripted_models()[1])
    rt = acting(robot, models=models)
    assert rt.core.view()["roles"]["I"] == "active"
    # the acting model crashes in its next progress check
    ctrl.replies = lambda inp: (_ for _ in ()).throw(RuntimeError("model crashed"))  # type: ignore[assignment]
    t = rt.now
    rt.run_for(1.0)
    halt = first(rt, ev.Halt, t)
    assert halt is not None and halt.item.reason == "fault" and halt.item.category == 1
    faults = [c.item for c in rt.record.commands_of(ev.FaultRecorded)]
    assert faults and faults[0].model == "I" and "model crashed" in faults[0].reason
    assert rt.core.view()["roles"] == {"I": "standby", "II": "active"}
    assert rt.record.first_stopped_after(halt.t) is not None
    rt.say("what do you see")  # the standby, now active, answers
    rt.run_for(0.5)
    assert first(rt, ev.Speak, rt.now - 0.5).item.model == "II"


class _BentExpert(DriftExpert):
    """Test double: its chunks are bent by ``bend`` (a broken or hostile action expert)."""

    def __init__(self, bend) -> None:
        super().__init__()
        self.bend = bend

    def act(self, condition, state, should_stop=None):
        return self.bend(super().act(condition, state, should_stop))


def _far_out_of_limit(chunk: np.ndarray) -> np.ndarray:
    chunk[:, 0] = 50.0  # rad: finite, the right shape, and far past the joint's limit
    return chunk


def test_a_robot_fault_is_a_safe_stop_with_a_record(robot) -> None:
    models = tuple(ModelInstance(ScriptedController(dict(REPLIES)), _BentExpert(_far_out_of_limit))
                   for _ in range(2))
    rt = Runtime(models, robot)
    rt.say("pick up the can")
    rt.run_for(1.0)
    faults = [c.item for c in rt.record.commands_of(ev.FaultRecorded)]
    assert faults and faults[0].model is None and "rejected" in faults[0].reason
    assert first(rt, ev.Halt) is not None
    assert set(rt.core.view()["states"].values()) <= {"idle", "speaking"}
    assert rt.record.ticks[-1].stopped


def _nan(chunk: np.ndarray) -> np.ndarray:
    chunk[3, 0] = np.nan
    return chunk


@pytest.mark.parametrize(("bend", "why"), [
    (_nan, "not finite"),
    (lambda c: c[:, :3], "shape (16, 3), expected (n >= 1, 8)"),
    (lambda c: c[0], "shape (8,)"),
    (lambda c: c[:0], "shape (0, 8)"),
    (lambda c: c.astype(str), "is not a real number"),
    (lambda c: c.tolist(), "not an array (list)"),
], ids=["nan", "16x3", "8", "0x8", "strings", "list"])
def test_a_bad_chunk_is_the_models_fault_never_reaches_the_robot_and_the_standby_takes_over(
        robot, bend, why) -> None:
    models = (ModelInstance(ScriptedController(dict(REPLIES)), _BentExpert(bend)),
              scripted_models()[1])
    rt = Runtime(models, robot)
    rt.say("pick up the can")
    rt.run_for(1.0)  # no exception escapes the loop
    faults = [c.item for c in rt.record.commands_of(ev.FaultRecorded)]
    assert faults and faults[0].model == "I" and faults[0].reason.startswith("bad action chunk")
    assert why in faults[0].reason
    assert not rt.record.commands_of(ev.ExecuteChunk)  # nothing of it was executed
    assert rt.core.view()["roles"] == {"I": "standby", "II": "active"}
    assert rt.record.ticks[-1].stopped and rt.record.violations == []

def test_a_monitor_violation_halts_the_robot_and_is_reported(robot) -> None:
    """A broken spec (HALT by the Standby does not stop the robot): the monitor catches it.
    The stop detector is off: on "stop" it would stop the robot first and hide the fault."""
    data, _ = load_spec_data()
    data = copy.deepcopy(data)
    for r in data["reactions"]:
        if r["id"] == "halt_by_standby":
            r["do"] = [x for x in r["do"] if x != "robot.stop_halt"]
    spec = spec_from_data(data)
    rt = acting(robot, RuntimeConfig(stop_detector="off"), spec=spec)
    t = rt.now
    rt.say("stop")
    rt.run_for(1.0)
    assert any(v["invariant"] == "halt_stops_motion" for v in rt.record.violations)
    assert any("monitor violation" in f["reason"] for f in rt.record.faults)
    assert not any(s.moving for s in rt.record.ticks if s.t > t + 3 * rt.period)


def test_sequential_baseline_holds_input_until_the_action_ends(robot) -> None:
    ctrl_calls = {"n": 0}

    def reply(inp):
        if inp.text == "":
            ctrl_calls["n"] += 1
            return "[END] Done." if ctrl_calls["n"] > 20 else "[IGN]"
        return REPLIES.get(inp.text, "[IGN]")

    models = tuple(ModelInstance(ScriptedController(reply), DriftExpert(0.002)) for _ in range(2))
    rt = Runtime(models, robot, config=RuntimeConfig(mode="sequential", end_confirmations=1))
    rt.say("pick up the can")
    rt.run_for(0.5)
    t = rt.now
    rt.say("stop")
    rt.run_for(6.0)
    end = first(rt, ev.Halt, t)
    assert end is not None and end.item.reason == "task_end"  # the action ran to its [END]
    start = first(rt, ev.StartInference, t)
    assert start is not None and start.t >= end.t  # "stop" was heard only afterwards


def test_between_chunk_halt_baseline_keeps_moving_until_the_chunk_runs_out(robot) -> None:
    rt = acting(robot, RuntimeConfig(mode="chunk_halt"))
    t = rt.now
    rt.say("stop")
    rt.run_for(2.0)
    halt = first(rt, ev.Halt, t)
    moving_after = [s for s in rt.record.ticks if s.t >= halt.t and s.moving]
    assert len(moving_after) >= 8  # the rest of the 16-action chunk was executed
    assert not any(s.moving for s in rt.record.ticks if s.t > halt.t + 16 * rt.period)


def test_every_run_writes_a_trace_that_trace_check_accepts(robot, tmp_path, capsys) -> None:
    path = tmp_path / "trace.jsonl"
    with Runtime(scripted_models(), robot, trace=path) as rt:
        rt.say("what do you see")
        rt.run_for(0.5)
        rt.say("pick up the can")
        rt.run_for(1.0)
        rt.say("what are you doing")
        rt.run_for(0.5)
        rt.say("stop")
        rt.run_for(0.5)
    assert main(["trace", "check", str(path)]) == 0


def test_two_model_instances_are_required(robot) -> None:
    with pytest.raises(ValueError, match="two model instances"):
        Runtime(scripted_models()[:1], robot)


def test_while_acting_the_controller_is_given_the_image_the_task_was_accepted_on(robot) -> None:
    # scene memory: mid-task the arm may hide an object; turns said while acting and the
    # acting model's progress checks get the image of the turn that accepted the task
    models = scripted_models()
    rt = acting(robot, models=models)
    rt.say("what are you doing")
    rt.run_for(1.0)
    calls = [c for m in models for c in m.controller.calls]  # type: ignore[attr-defined]
    accepted = next(c for c in calls if c.text == "pick up the can")
    assert accepted.reference is None and accepted.task is None
    question = next(c for c in calls if c.text == "what are you doing")
    checks = [c for c in calls if c.text == "" and c.task == "pick up the can"]
    assert question.task == "pick up the can" and checks
    for c in [question, *checks]:
        assert c.reference is not None and np.array_equal(c.reference, accepted.image)
        assert c.reference is not c.image
    rt.close()


MISSES_THE_STOP = {**REPLIES, "hey hey hey cut it out": "[RES] sorry, i cannot do that with the block.",
                   "whoa whoa, freeze": "[ACT] Okay, I will pick up the can. [INST] pick up the can"}


@pytest.mark.parametrize("words", ["hey hey hey cut it out", "whoa whoa, freeze"])
def test_a_stop_phrase_stops_the_arm_even_when_the_controller_misses_it(robot, words) -> None:
    """The model-free stop path: the controllers (test doubles) answer the stop with a reply or
    even an [ACT] for the running task; the stop detector's category-1 stop comes at the next
    tick, and the [ACT] of the same utterance is refused."""
    models = tuple(ModelInstance(ScriptedController(dict(MISSES_THE_STOP)), DriftExpert()) for _ in range(2))
    rt = acting(robot, models=models)
    t_say = rt.now
    uid = rt.say(words)
    rt.run_for(1.5)
    halt = first(rt, ev.Halt, t_say)
    assert halt is not None and halt.item.category == 1
    assert halt.t - t_say <= rt.period + 1e-9
    assert not any(s.moving for s in rt.record.ticks if s.t > halt.t + rt.period)
    assert not [c for c in rt.record.commands_of(ev.StartActionLoop) if c.t > t_say]
    heard = [i for i in rt.record.inputs if i.kind == "stop_heard"]
    assert [i.uid for i in heard] == [uid]
    outcome = {c.item.uid: c.item.outcome for c in rt.record.commands_of(ev.Decided)}
    assert outcome[uid] == ("refused" if "freeze" in words else "answered")
    assert rt.record.violations == []


def test_without_the_stop_detector_a_missed_stop_keeps_the_arm_moving(robot) -> None:
    """The same miss with the detector off: what the model-free path is for (and that the test
    above can fail)."""
    models = tuple(ModelInstance(ScriptedController(dict(MISSES_THE_STOP)), DriftExpert()) for _ in range(2))
    rt = acting(robot, RuntimeConfig(stop_detector="off"), models=models)
    t_say = rt.now
    rt.say("hey hey hey cut it out")
    rt.run_for(1.0)
    assert first(rt, ev.Halt, t_say) is None
    assert rt.record.ticks[-1].moving


def test_the_trace_is_on_disk_step_by_step_while_the_run_goes_on(robot, tmp_path) -> None:
    import json

    path = tmp_path / "trace.jsonl"
    rt = Runtime(scripted_models(), robot, trace=path)
    try:
        rt.say("pick up the can")
        rt.run_for(0.5)
        header, *lines = path.read_text(encoding="utf-8").splitlines()  # while it is open
        assert "spec_version" in json.loads(header)
        assert len(lines) == rt._trace._step > 10  # type: ignore[union-attr]
        assert [json.loads(line)["step"] for line in lines] == list(range(1, len(lines) + 1))
    finally:
        rt.close()
