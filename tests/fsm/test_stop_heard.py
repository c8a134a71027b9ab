"""The model-free stop path in the core: a stop phrase heard in an utterance (``StopHeard``).

Every step runs through the spec's monitors (ScriptedRun fails on any violation), so these also
show the new invariants hold on the paths they describe; the last tests plant faults and check
the monitors name them."""

from __future__ import annotations

import copy

from helpers import ScriptedRun

from vita_e.fsm import events as ev
from vita_e.fsm.spec import load_spec_data, spec_from_data


def _stop(run: ScriptedRun, text: str = "hey hey hey cut it out") -> int:
    uid = run.say(text)
    run.send(ev.StopHeard(uid, "cut it out"))
    return uid


def test_a_stop_phrase_halts_the_arm_at_the_next_tick_while_the_controller_still_thinks():
    run = ScriptedRun()
    loop = run.moving()
    _stop(run)
    mark = run.mark()
    run.tick()
    cmds = run.since(mark)
    halts = [c for c in cmds if isinstance(c, ev.Halt)]
    assert halts and halts[0].category == 1
    assert any(isinstance(c, ev.CancelActionLoop) and c.epoch == loop.epoch for c in cmds)
    # the utterance still goes to a controller (its [HALT] is the second path)
    assert any(isinstance(c, ev.StartInference) for c in cmds)
    assert run.core.view()["halt_latched"]


def test_the_stop_utterances_own_act_is_refused_and_nothing_moves():
    """"hey hey hey cut it out" decoded as [ACT] for the running task must not restart it."""
    run = ScriptedRun()
    run.moving("pick up the can")
    uid = _stop(run)
    run.tick()
    turn = run.last(ev.StartInference)
    assert turn.uid == uid
    mark = run.mark()
    run.reply(turn, "[ACT] Okay. [INST] pick up the can")
    run.tick(3)
    assert run.decided()[uid] == "refused"
    assert not run.moved_since(mark)


def test_an_older_act_still_being_decided_cannot_move_the_arm_after_the_stop():
    run = ScriptedRun()
    older = run.ask("put the toy in the basket")  # Active thinks
    _stop(run)  # goes to the Standby; the stop supersedes the older turn
    mark = run.mark()
    run.tick()
    assert run.decided()[older.uid] == "superseded"
    run.reply(older, "[ACT] Okay. [INST] put the toy in the basket")  # late: dropped
    run.tick(2)
    assert not run.moved_since(mark)


def test_a_late_verdict_on_an_older_utterance_does_not_release_a_newer_stop():
    """The detector may judge an utterance by its meaning a tick late (off the caller's thread),
    after a newer utterance's stop was heard by its words: the stop stays at the newest, and that
    utterance's [ACT] is still refused."""
    run = ScriptedRun()
    run.moving("pick up the can")
    older = run.say("uh, stop that please")  # judged by meaning, later
    newer = _stop(run, "cut it out")  # judged by its words at once
    run.send(ev.StopHeard(older, "stop that"))  # the late verdict on the older one
    run.tick()
    turn = next(c for c in run.all_commands() if isinstance(c, ev.StartInference) and c.uid == newer)
    mark = run.mark()
    run.reply(turn, "[ACT] Okay. [INST] pick up the can")
    run.tick(3)
    assert run.decided()[newer] == "refused"
    assert not run.moved_since(mark)


def test_a_newer_act_after_the_stop_moves_again():
    run = ScriptedRun()
    run.moving()
    _stop(run)
    run.tick()
    halt_turn = run.last(ev.StartInference)
    run.reply(halt_turn, "[HALT] Stopping.")
    run.tick()
    _, loop = run.start_task("pick up the can")
    assert loop.instruction == "pick up the can"
    assert not run.core.view()["halt_latched"]


def test_a_stop_phrase_cancels_a_switch_in_flight():
    run = ScriptedRun()
    run.moving("pick up the can")
    switch = run.ask("no wait, put the toy in the basket")
    run.reply(switch, "[ACT] Okay. [INST] put the toy in the basket")
    run.tick()
    retraction = run.last(ev.Retract)
    _stop(run, "stop stop")
    run.tick()
    mark = run.mark()
    run.send(ev.RetractionDone(retraction.retraction))  # the held task must not start
    run.tick(2)
    assert not run.moved_since(mark)
    assert set(run.core.view()["modes"].values()) == {"hearing"}


def test_a_stop_phrase_while_speaking_cuts_the_voice():
    run = ScriptedRun()
    turn = run.ask("what do you see")
    run.reply(turn, "[RES] I see a can, a toy and a basket on the table.")
    run.tick()
    stream = run.last(ev.Speak).stream
    _stop(run, "stop")
    mark = run.mark()
    run.tick()
    assert any(isinstance(c, ev.StopSpeech) and c.stream == stream for c in run.since(mark))


def test_the_stop_is_forgotten_once_no_turn_is_that_old():
    """The core keeps the stop's utterance only while something can still be refused by it."""
    run = ScriptedRun()
    uid = _stop(run)
    run.tick()
    assert run.core.snapshot().stop_heard == uid
    turn = run.last(ev.StartInference)
    newer = run.ask("what do you see")  # a newer turn, still thinking when the stop's turn decides
    assert newer.uid > uid and run.core.snapshot().stop_heard == uid
    run.reply(turn, "[HALT] Stopping.")
    run.tick()
    assert run.core.snapshot().stop_heard is None  # only the newer turn is live: nothing to refuse


def _spec_without(reaction_ids: set[str], edit=None):
    data, _ = load_spec_data()
    data = copy.deepcopy(data)
    data["reactions"] = [r for r in data["reactions"] if r["id"] not in reaction_ids]
    if edit:
        edit(data)
    return spec_from_data(data)


def _stop_phrase_doing(change):
    """The spec with the stop_phrase reaction's effects changed by ``change`` (a planted fault)."""
    def edit(data):
        r = next(r for r in data["reactions"] if r["id"] == "stop_phrase")
        r["do"] = change(r["do"])

    return _spec_without(set(), edit)


def _refusals_guarded_by(conditions: list[str]):
    """The spec with the stop refusals' guards replaced by ``conditions`` (a planted fault)."""
    def edit(data):
        for r in data["reactions"]:
            if r["id"].startswith("act_refused_stop_"):
                r["conditions"] = conditions

    return _spec_without(set(), edit)


def test_the_monitors_catch_an_act_acted_despite_the_stop():
    run = ScriptedRun(spec=_spec_without({"act_refused_stop_active", "act_refused_stop_standby"}), check=False)
    run.moving("pick up the can")
    _stop(run)
    run.tick()
    run.reply(run.last(ev.StartInference), "[ACT] Okay. [INST] pick up the can")
    run.tick(2)
    assert "stop_phrase_holds" in {v.invariant for v in run.violations}


def test_the_monitors_catch_a_stop_phrase_that_stops_nothing():
    run = ScriptedRun(spec=_stop_phrase_doing(lambda do: [e for e in do if e != "robot.stop_halt"]), check=False)
    run.moving()
    _stop(run)
    run.tick(2)
    assert "stop_phrase_halts" in {v.invariant for v in run.violations}


def test_the_monitors_catch_a_stop_that_leaves_the_arm_powered():
    category_2 = _stop_phrase_doing(lambda do: ["robot.stop_task_end" if e == "robot.stop_halt" else e for e in do])
    run = ScriptedRun(spec=category_2, check=False)
    run.moving()
    _stop(run)
    run.tick(10)
    assert "stop_phrase_rests_robot" in {v.invariant for v in run.violations}


def test_the_monitors_catch_a_stop_phrase_that_leaves_the_robot_talking():
    run = ScriptedRun(spec=_stop_phrase_doing(lambda do: [e for e in do if e != "speech.cut"]), check=False)
    turn = run.ask("what do you see")
    run.reply(turn, "[RES] I see a can, a toy and a basket on the table.")
    run.tick()
    _stop(run, "stop")
    run.tick(2)
    assert "stop_phrase_silences" in {v.invariant for v in run.violations}


def test_the_monitors_catch_an_act_refused_without_a_stop():
    """The refusal's guard dropped: every [ACT] is refused, stop phrase or not."""
    run = ScriptedRun(spec=_refusals_guarded_by(["turn_current"]), check=False)
    turn = run.ask("pick up the can")
    run.reply(turn, "[ACT] Okay. [INST] pick up the can")
    run.tick()
    assert run.decided()[turn.uid] == "refused"
    assert "decision_honoured" in {v.invariant for v in run.violations}


def test_the_monitors_catch_a_newer_act_refused_after_a_stop():
    """A refusal that outlives the stop (guarded by the HALT latch instead): the [ACT] of an
    utterance newer than the stop phrase is refused, which no stop justifies."""
    run = ScriptedRun(spec=_refusals_guarded_by(["turn_current", "halt_latched"]), check=False)
    _stop(run, "stop")
    run.tick()
    run.reply(run.last(ev.StartInference), "[RES] Okay.")
    run.tick()
    turn = run.ask("pick up the can")
    run.reply(turn, "[ACT] Okay. [INST] pick up the can")
    run.tick()
    assert run.decided()[turn.uid] == "refused"
    assert "decision_honoured" in {v.invariant for v in run.violations}


def test_a_voice_that_ends_by_itself_before_the_stop_applies_owes_nothing():
    run = ScriptedRun()  # every step judged: stop_phrase_silences must not fire
    turn = run.ask("what do you see")
    run.reply(turn, "[RES] I see a can.")
    run.tick()
    stream = run.last(ev.Speak).stream
    _stop(run, "stop")
    run.send(ev.SpeechFinished(stream))  # before the tick that applies the stop
    run.tick(2)


def test_the_checkers_monitor_forgets_a_stop_no_turn_can_be_refused_by():
    from vita_e.fsm.checker import present_ids

    run = ScriptedRun()
    _stop(run)
    run.tick()
    run.reply(run.last(ev.StartInference), "[HALT] Stopping.")
    run.tick()
    run.say("what do you see")  # a newer turn is live
    run.tick()
    run.monitor.forget_ids_except(present_ids(run.core.snapshot()))
    assert run.monitor.t.stop_uid is None


def test_a_voice_that_ended_by_itself_is_silent_without_a_cut():
    """A core that does not cut a stream already reported finished (here: the spec's cut
    dropped) still meets stop_phrase_silences: the voice is quiet."""
    run = ScriptedRun(spec=_stop_phrase_doing(lambda do: [e for e in do if e != "speech.cut"]), check=False)
    turn = run.ask("what do you see")
    run.reply(turn, "[RES] I see a can.")
    run.tick()
    stream = run.last(ev.Speak).stream
    _stop(run, "stop")
    run.send(ev.SpeechFinished(stream))
    run.tick(2)
    assert "stop_phrase_silences" not in {v.invariant for v in run.violations}
