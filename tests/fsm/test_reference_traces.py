"""The reference traces of BEHAVIOUR.md (a)-(f) and its hard cases, tick by tick."""

from __future__ import annotations

import pytest
from helpers import ScriptedRun

from vita_e.fsm import events as ev


def test_a_concurrency_answer_while_acting_motion_undisturbed():
    run = ScriptedRun()
    _, loop = run.start_task()
    assert run.state("I") == "acting" and run.role("I") == "active"
    run.feed_chunk(loop)
    mark = run.mark()
    q = run.ask("what do you see?")
    assert q.model == "II" and q.context == "put the toy in the basket"
    run.reply(q, "[RES] I see a can, a toy and a basket.", pieces=5)
    run.tick()
    executed = run.feed_chunk(loop)  # the loop keeps going: same epoch, next chunk executes
    assert executed.epoch == loop.epoch
    after = run.since(mark)
    assert not any(isinstance(c, ev.Halt | ev.Retract | ev.CancelActionLoop) for c in after)
    assert run.role("I") == "active" and run.state("I") == "acting"
    assert run.last(ev.Speak).text == "I see a can, a toy and a basket."
    # the confirmation was cut for the answer: one voice at a time
    assert any(isinstance(c, ev.StopSpeech) for c in after)
    run.send(ev.TaskComplete("I", loop.epoch, "The toy is in the basket."))
    run.tick()
    assert run.last(ev.Halt).category == 2  # clean stop at the end of the task
    assert run.last(ev.Speak).text == "The toy is in the basket."
    assert run.core.view()["modes"] == {"I": "hearing", "II": "hearing"}


def test_b_voice_interruption_cuts_speech_and_swaps_roles():
    run = ScriptedRun()
    t1 = run.ask("tell me a story")
    run.reply(t1, "[RES] Once upon a time there was a very long story.")
    run.tick()
    story = run.last(ev.Speak)
    assert run.state("I") == "speaking"
    t2 = run.ask("okay, and pick up the can")
    assert t2.model == "II"  # the Active model is busy speaking: input goes to Standby
    assert run.state("I") == "speaking"  # I keeps speaking while II thinks
    run.reply(t2, "[ACT] Sure. [INST] pick up the can", pieces=3)
    mark = run.mark()
    run.tick()
    after = run.since(mark)
    assert ev.StopSpeech(story.stream) in after
    assert run.role("II") == "active" and run.role("I") == "standby"
    assert run.last(ev.StartActionLoop).instruction == "pick up the can"


def test_b_noise_interrupts_nothing():
    run = ScriptedRun()
    run.say("tell me a story")
    run.tick()
    run.reply(run.last(ev.StartInference), "[RES] Once upon a time.")
    run.tick()
    uid = run.say("(background chatter)")
    run.tick()
    t2 = run.last(ev.StartInference)
    mark = run.mark()
    run.reply(t2, "[IGN]")
    run.tick()
    after = run.since(mark)
    assert not any(isinstance(c, ev.StopSpeech | ev.Halt) for c in after)
    assert run.role("I") == "active" and run.state("I") == "speaking"
    assert run.decided()[uid] == "ignored"


def test_c_action_switching_retracts_before_the_new_task():
    run = ScriptedRun()
    loop = run.moving()
    t2 = run.ask("actually, pick up the can instead")
    run.feed_chunk(loop)  # motion continues until II decides
    run.reply(t2, "[ACT] Sure, switching to the can. [INST] pick up the can")
    mark = run.mark()
    run.tick()
    after = run.since(mark)
    assert ev.CancelActionLoop("I", loop.epoch) in after
    retract = run.last(ev.Retract)
    assert run.role("II") == "active" and run.state("II") == "retracting"
    assert not any(isinstance(c, ev.StartActionLoop) for c in after)
    # a late chunk of I's turn is dropped, never executed
    request = [c for c in run.all_commands() if isinstance(c, ev.RequestChunk)][-1]
    mark = run.mark()
    run.send(ev.ChunkReady("I", loop.epoch, request.index))
    run.tick()
    assert not any(isinstance(c, ev.ExecuteChunk) for c in run.since(mark))
    run.send(ev.RetractionDone(retract.retraction))
    run.tick()
    new = run.last(ev.StartActionLoop)
    assert (new.model, new.instruction) == ("II", "pick up the can")
    assert run.feed_chunk(new).epoch == new.epoch


def test_d_emergency_stop_latched_until_new_act():
    run = ScriptedRun()
    loop = run.moving()
    t2 = run.ask("stop!")
    request = [c for c in run.all_commands() if isinstance(c, ev.RequestChunk)][-1]
    run.send(ev.ModelOutput("II", t2.turn, "[HALT]", False))  # decided: applied at the next tick
    run.send(ev.ChunkReady("I", loop.epoch, request.index))  # a chunk arrives in the same tick
    mark = run.mark()
    run.tick()
    after = run.since(mark)
    assert after.index(ev.Halt(1, "halt")) < len(after)
    assert not any(isinstance(c, ev.ExecuteChunk) for c in after)
    run.send(ev.ModelOutput("II", t2.turn, " Stopping now.", True))
    assert run.last(ev.Speak).text == "Stopping now."
    # latched: a question is answered without moving
    q = run.ask("what do you see?")
    run.reply(q, "[RES] A can.")
    mark = run.mark()
    run.tick(3)
    assert not run.moved_since(mark)
    # only a new [ACT] moves again: the arm first retracts from where the stop left it
    run.say("pick up the can")
    run.tick()
    run.reply(run.last(ev.StartInference), "[ACT] Okay. [INST] pick up the can")
    _retracts_then_starts(run, "pick up the can")


def _retracts_then_starts(run: ScriptedRun, task: str) -> None:
    """The [ACT]'s tick retracts (the arm moved before the stop) and starts nothing; the loop
    starts at the tick after the retraction is reported done."""
    mark = run.mark()
    run.tick()
    after = run.since(mark)
    retract = next(c for c in after if isinstance(c, ev.Retract))
    assert not any(isinstance(c, ev.StartActionLoop) for c in after)
    run.send(ev.RetractionDone(retract.retraction))
    mark = run.mark()
    run.tick()
    (loop,) = [c for c in run.since(mark) if isinstance(c, ev.StartActionLoop)]
    assert loop.instruction == task


def test_e_estop_input_stops_within_one_tick_and_reset_restarts_nothing():
    run = ScriptedRun()
    loop = run.moving()
    q = run.ask("what is that?")
    run.send(ev.EStop())
    mark = run.mark()
    run.tick()
    after = run.since(mark)
    assert ev.Halt(0, "estop") in after
    assert ev.CancelInference("II", q.turn) in after and ev.CancelActionLoop("I", loop.epoch) in after
    run.send(ev.EStopReset())
    mark = run.mark()
    run.tick(5)
    assert not run.moved_since(mark)
    # an [ACT] while still latched would be refused; after reset it acts (retracting first)
    run.say("pick up the can")
    run.tick()
    run.reply(run.last(ev.StartInference), "[ACT] Okay. [INST] pick up the can")
    _retracts_then_starts(run, "pick up the can")


def test_act_is_refused_while_estop_latched():
    run = ScriptedRun()
    run.send(ev.EStop())
    run.tick()
    uid = run.say("pick up the can")
    run.tick()
    run.reply(run.last(ev.StartInference), "[ACT] Okay. [INST] pick up the can")
    run.tick()
    assert run.decided()[uid] == "refused"
    assert not any(isinstance(c, ev.StartActionLoop) for c in run.all_commands())


def test_f_task_completion_returns_to_hearing():
    run = ScriptedRun()
    _, loop = run.start_task("pick up the can")
    run.feed_chunk(loop)
    run.send(ev.TaskComplete("I", loop.epoch, "I picked up the can."))
    run.tick()
    assert run.state("I") == "speaking"
    speak = run.last(ev.Speak)
    run.send(ev.SpeechFinished(speak.stream))
    run.tick()
    assert run.core.view()["states"] == {"I": "idle", "II": "idle"}
    assert run.core.view()["robot"] == "still"


# ---------------------------------------------------------------- hard cases --
def test_stop_while_both_models_are_busy_supersedes_the_question():
    run = ScriptedRun()
    run.moving()
    q_uid = run.say("what colour is the basket?")
    run.tick()
    q = run.last(ev.StartInference)
    stop_uid = run.say("stop!")
    run.tick()
    stop = run.last(ev.StartInference)
    assert stop.model == "II" and run.decided()[q_uid] == "superseded"
    assert ev.CancelInference("II", q.turn) in run.all_commands()
    run.reply(stop, "[HALT] Stopping.")
    run.tick()
    assert run.decided()[stop_uid] == "halted"
    # the superseded question's late answer is dropped
    mark = run.mark()
    run.reply(q, "[RES] Blue.")
    run.tick()
    assert not any(isinstance(c, ev.Speak) for c in run.since(mark))


def test_act_decided_after_halt_belongs_to_an_older_turn_and_never_moves():
    run = ScriptedRun()
    a_uid = run.say("pick up the can")
    run.tick()
    act = run.last(ev.StartInference)  # I thinks about the action
    run.say("no, stop!")
    run.tick()
    stop = run.last(ev.StartInference)  # II gets the stop
    run.reply(stop, "[HALT] Stopping.")
    run.tick()
    run.reply(act, "[ACT] Okay. [INST] pick up the can")  # too late: its turn was superseded
    run.tick(2)
    assert run.decided()[a_uid] == "superseded"
    assert not any(isinstance(c, ev.StartActionLoop | ev.ExecuteChunk) for c in run.all_commands())


def test_stop_during_retraction_stops_at_once_and_the_new_task_never_starts():
    run = ScriptedRun()
    run.moving()
    run.say("pick up the can instead")
    run.tick()
    run.reply(run.last(ev.StartInference), "[ACT] Sure. [INST] pick up the can")
    run.tick()
    retract = run.last(ev.Retract)
    run.say("stop")
    run.tick()
    run.reply(run.last(ev.StartInference), "[HALT] Stopping.")
    run.tick()
    assert run.last(ev.Halt).category == 1
    run.send(ev.RetractionDone(retract.retraction))  # reported after the stop: stale
    run.tick(3)
    assert [c.instruction for c in run.all_commands() if isinstance(c, ev.StartActionLoop)] == [
        "put the toy in the basket"]


def test_switch_during_retraction_keeps_retracting_and_starts_only_the_newest_task():
    run = ScriptedRun()
    run.moving()
    run.say("pick up the can instead")
    run.tick()
    run.reply(run.last(ev.StartInference), "[ACT] Sure. [INST] pick up the can")
    run.tick()
    retract = run.last(ev.Retract)
    third = run.ask("no, pick up the toy")
    run.reply(third, "[ACT] Okay. [INST] pick up the toy")
    mark = run.mark()
    run.tick()
    assert not any(isinstance(c, ev.Retract | ev.Halt) for c in run.since(mark))  # retraction goes on
    assert run.role(third.model) == "active" and run.state(third.model) == "retracting"
    run.send(ev.RetractionDone(retract.retraction))
    run.tick()
    starts = [c.instruction for c in run.all_commands() if isinstance(c, ev.StartActionLoop)]
    assert starts == ["put the toy in the basket", "pick up the toy"]


def test_input_burst_every_utterance_gets_a_recorded_decision():
    run = ScriptedRun()
    uids = [run.say("hello"), None, None]
    run.tick()
    uids[1] = run.say("what do you see")
    run.tick()
    uids[2] = run.say("pick up the can")
    run.tick()
    turns = [c for c in run.all_commands() if isinstance(c, ev.StartInference)]
    live = {t.uid: t for t in turns}
    run.reply(live[uids[0]], "[RES] Hi.")
    run.reply(live[uids[2]], "[ACT] Okay. [INST] pick up the can")
    run.tick()
    decided = run.decided()
    assert set(decided) == set(uids)
    assert decided[uids[1]] == "superseded" and decided[uids[2]] == "acted"


def test_a_hung_model_is_a_fault_and_the_utterance_is_recorded_as_failed():
    run = ScriptedRun()
    run.moving()
    run.send(ev.Fault("I", "worker raised"))
    run.tick()
    assert run.last(ev.Halt).category == 1
    assert run.role("II") == "active"
    uid = run.say("hello?")
    run.tick(run.spec.timing.decision_deadline_ticks + 1)  # the model never answers
    assert run.decided()[uid] == "failed"


def test_end_and_switch_in_the_same_tick_resolve_by_priority_every_time():
    outcomes = set()
    for order in (0, 1):
        run = ScriptedRun()
        loop = run.moving()
        t2 = run.ask("pick up the can instead")
        end = ev.TaskComplete("I", loop.epoch, "Done.")
        switch = ev.ModelOutput("II", t2.turn, "[ACT] Sure. [INST] pick up the can", True)
        for e in ((end, switch) if order == 0 else (switch, end)):
            run.send(e)
        run.tick()
        outcomes.add(tuple(type(c).__name__ for c in run.log[-1][1] if not isinstance(c, ev.Applied)))
        assert run.state("II") == "retracting"  # action_switching outranks task_completion
    assert len(outcomes) == 1


@pytest.mark.parametrize("text", ["", "garbled", "[FOO] x", "[INST] x", "[ACT] Okay."])
def test_malformed_output_never_moves_and_is_recorded(text):
    run = ScriptedRun()
    uid = run.say("do something")
    run.tick()
    run.reply(run.last(ev.StartInference), text)
    run.tick()
    assert uid in run.decided()
    assert not any(isinstance(c, ev.StartActionLoop) for c in run.all_commands())


@pytest.mark.parametrize("before", ["idle", "speaking", "acting"])
def test_an_act_with_nothing_to_say_starts_its_task_silently(before):
    """``[ACT] [INST] pick up the can``: no words before the instruction. The task starts (after
    a retraction when another one runs), nothing is spoken for the turn, and nothing faults."""
    run = ScriptedRun()
    if before == "acting":
        run.moving()
    if before == "speaking":
        story = run.ask("tell me a story")
        run.reply(story, "[RES] Once upon a time.")
        run.tick()
    turn = run.ask("pick up the can")
    run.reply(turn, "[ACT] [INST] pick up the can")
    run.tick()
    if before == "acting":
        run.send(ev.RetractionDone(run.last(ev.Retract).retraction))
        run.tick()
    assert run.last(ev.StartActionLoop).instruction == "pick up the can"
    assert run.decided()[turn.uid] == "acted"
    assert not any(isinstance(c, ev.Speak) and c.turn == turn.turn for c in run.all_commands())
    assert not any(isinstance(c, ev.FaultRecorded) for c in run.all_commands())


def test_an_output_piece_is_a_piece_unless_it_says_it_ends_the_stream():
    """``ModelOutput(model, turn, text)`` is one piece of a streamed output: the stream stays
    open for the rest, and the reply said is the whole of it (a worker streams its tokens so)."""
    run = ScriptedRun()
    turn = run.ask("what do you see?")
    run.send(ev.ModelOutput(turn.model, turn.turn, "[RES] I see a can"))
    run.send(ev.ModelOutput(turn.model, turn.turn, ", a toy and a basket."))
    run.send(ev.ModelOutput(turn.model, turn.turn, "", final=True))
    run.tick()
    assert [c.text for c in run.all_commands() if isinstance(c, ev.Speak)] == ["I see a can, a toy and a basket."]
    assert not [c for c in run.all_commands() if isinstance(c, ev.Dropped)]


def test_a_reply_whose_voice_was_cut_before_its_text_came_is_never_said():
    """The Standby answers while the arm acts, but its text is still streaming when the task's
    [END] cuts the voice for the report: the rest of its reply, when it comes, is said by no one
    (one voice; a cut reply stays cut)."""
    run = ScriptedRun()
    _, loop = run.start_task("pick up the can")
    run.feed_chunk(loop)
    question = run.ask("what colour is it?")
    assert question.model == "II"
    run.send(ev.ModelOutput("II", question.turn, "[RES] it is"))  # decided; its text not yet complete
    run.tick()
    run.send(ev.TaskComplete("I", loop.epoch, "I picked up the can."))
    run.tick()
    report = run.last(ev.Speak)
    assert report.model == "I"
    mark = run.mark()
    run.send(ev.ModelOutput("II", question.turn, " red.", final=True))
    run.tick(2)
    assert not [c for c in run.since(mark) if isinstance(c, ev.Speak)]


def test_two_models_hung_in_one_tick_are_faulted_active_first():
    """The core handles the models Active first, whatever their names: when both miss their
    decision deadline in the same tick, the Active one's fault comes first (the Standby then
    takes over, and faults in its turn), so the roles end as they began."""
    run = ScriptedRun()
    run.say("what do you see?")
    run.say("and where is the can?")
    mark = run.mark()
    run.tick()  # both routed in one tick: their turns are equally old
    first, second = [c for c in run.since(mark) if isinstance(c, ev.StartInference)]
    assert (first.model, second.model) == ("I", "II")
    run.tick(run.spec.timing.decision_deadline_ticks - 1)
    faults = [c.model for c in run.since(mark) if isinstance(c, ev.FaultRecorded)]
    assert faults[:2] == ["I", "II"]
    assert (run.role("I"), run.role("II")) == ("active", "standby")
    assert run.decided()[first.uid] == run.decided()[second.uid] == "failed"
