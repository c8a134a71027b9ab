"""Every counterexample the interleaving suite has found, kept as a plain deterministic test.

Hypothesis has no ``@example`` for a stateful machine, so these replays are its
equivalent: each test is the (shrunk, then hand-minimised) failing program
Hypothesis printed for a fault planted in the core, ``state = CoreInterleavings();
state.start(); state.rule(...) ...``, replayed step by step on the real core. The
machine's checks run as in the suite (every step judged by the spec's monitors,
plus its direct checks: decision and instruction provenance, decision-deadline
age); on top, each test asserts the behaviour the fault broke, without the
monitors. Each fails with its fault planted and passes without.

Faults (planted in vita_e/fsm/core.py of a scratch copy):

a. a late output of a superseded or finished turn credited to the model's current
   live turn (output looked up by the model's live turn, not by ``event.turn``);
b. output routed by model name, not by turn (the turn's owner is not checked);
c. the decision-deadline age not reset between turns;
d. the e-stop reset restarting the previous task (``stop_action`` keeps the
   instruction, so the next [ACT] runs the old one);
e. the chunk deadline declared a tick early;
f. the decision deadline declared a tick early.

(e and f were found with the suite's direct deadline checks; no invariant of the spec
caught them.)

A new counterexample: paste the program Hypothesis prints (rules take plain
arguments, so it replays as printed), drop the steps it does not need, and
assert what went wrong.
"""

from __future__ import annotations

from typing import Any

from test_interleavings import DEADLINE, TASKS, CoreInterleavings

from vita_e.fsm import events as ev

ACT_CAN = f"[ACT] Okay, I'll pick up the can. [INST] {TASKS[0]}"
ACT_TOY = f"[ACT] Sure, switching. [INST] {TASKS[1]}"


def commands(state: CoreInterleavings, kind: type) -> list[Any]:
    return [c for _, cmds in state.log for c in cmds if isinstance(c, kind)]


def outcomes(state: CoreInterleavings) -> list[tuple[int, str]]:
    return [(int(d.uid), d.outcome) for d in commands(state, ev.Decided)]


def heard(state: CoreInterleavings, uid: int) -> ev.StartInference:
    return next(t for t in state.turns if int(t.uid) == uid)


def ticks_lived(state: CoreInterleavings, turn: ev.StartInference, until: type) -> int:
    """Ticks from the one that started ``turn`` to the one that commanded ``until`` for it
    (both counted)."""
    ticks, alive = 0, False
    for event, cmds in state.log:
        alive = alive or turn in cmds
        if alive and isinstance(event, ev.Tick):
            ticks += 1
        if alive and any(isinstance(c, until) and getattr(c, "turn", None) == turn.turn for c in cmds):
            return ticks
    raise AssertionError(f"no {until.__name__} for {turn}")


# -- a: late output credited to the model's current turn ----------------------------------
def test_a_second_output_of_a_finished_turn_is_not_the_next_turns_decision():
    """Hypothesis, fault a. Model I's [ACT] turn is finished; the e-stop lets I hear the next
    question; then a second copy of the old [ACT] arrives. It belongs to no live turn: the
    question stays undecided (with the fault it was refused as if it had said [ACT])."""
    state = CoreInterleavings()
    state.start()
    state.request_action(early=False, text="pick up the can")
    state.utterance(text="what do you see?")
    state.repeated_estop(gap=0, gate=0, reset_between=False)
    state.second_output_of_a_finished_turn(pick=0, text=ACT_CAN)
    state.tick()
    state.teardown()
    question = heard(state, 2)
    assert question.model == "I" and state.live["I"] == question
    assert [o for o in outcomes(state) if o[0] == 2] == []


def test_a_late_act_of_a_superseded_turn_is_not_the_new_turns_decision():
    """Hand-made for fault a, with the suite's rule for it. Model II thinks about a question,
    is given a newer one (the older turn is superseded), and the superseded turn's [ACT]
    arrives while II thinks about the newer: nothing is acted on, no loop starts."""
    state = CoreInterleavings()
    state.start()
    state.utterance(text="what do you see?")
    state.tick()  # model I thinks about 1
    state.utterance(text="tell me a story")
    state.tick()  # I is busy: model II thinks about 2
    state.utterance(text="pick up the can")
    state.tick()  # to II again: 2 is superseded, II thinks about 3
    state.late_output_during_new_turn(pick=0, text=ACT_TOY, final=True, tick=True)
    state.teardown()
    assert (heard(state, 2).model, heard(state, 3).model) == ("II", "II")
    assert state.live["II"] == heard(state, 3)
    assert (3, "acted") not in outcomes(state) and commands(state, ev.StartActionLoop) == []


# -- b: output routed by model name ---------------------------------------------------------
def test_b_output_under_the_other_models_turn_is_not_that_turns_output():
    """Hypothesis, fault b. Model II sends a piece of [ACT] tagged with model I's live turn,
    then I answers. I's turn is answered, nothing moves (with the fault II's piece became the
    start of I's output: an [ACT] with a garbled instruction)."""
    state = CoreInterleavings()
    state.start()
    state.utterance(text="what do you see?")
    state.tick()
    state.output_under_the_other_models_turn(final=False, pick=0, text=ACT_CAN)
    state.stream_output(cut=1, late=False, pick=0, pieces=1, text="[RES] I see a can, a toy and a basket.")
    state.tick()
    state.teardown()
    assert outcomes(state) == [(1, "answered")]
    assert commands(state, ev.StartActionLoop) == []


# -- c: the decision-deadline age carried over ------------------------------------------------
def test_c_a_new_turn_gets_the_whole_decision_deadline():
    """Hypothesis, fault c. Model I acts (its turn took one tick); the next question reaches
    I at the e-stop and is never answered; after the reset a newer [ACT] (to model II)
    supersedes it on the tick its deadline would come. With the fault I was declared hung a
    tick early: the old turn's age had carried over."""
    state = CoreInterleavings()
    state.start()
    state.request_action(early=False, text="pick up the can")
    state.utterance(text="what do you see?")
    state.estop_then_reset_while_acting(after=0, before=0, late_chunk=False)
    state.teardown()
    question = heard(state, 2)
    assert question.model == "I"
    assert outcomes(state) == [(1, "acted"), (2, "superseded"), (3, "acted")]
    assert [c for c in commands(state, ev.FaultRecorded) if c.reason == "decision deadline"] == []
    assert ticks_lived(state, question, ev.CancelInference) == DEADLINE


# -- d: the reset restarting the previous task ---------------------------------------------------
def test_d_after_estop_and_reset_a_new_act_runs_its_own_instruction():
    """Hypothesis, fault d. Model I picks up the can; e-stop, reset, then [ACT] put the toy
    in the basket: the new loop runs the new instruction (with the fault, the old one)."""
    state = CoreInterleavings()
    state.start()
    state.request_action(early=False, text="pick up the can")
    state.estop_then_reset_while_acting(after=0, before=0, late_chunk=False)
    state.teardown()
    assert [c.instruction for c in commands(state, ev.StartActionLoop)] == [TASKS[0], TASKS[1]]


# -- e, f: a deadline declared a tick early ---------------------------------------------------
def deadline_faults(state: CoreInterleavings) -> list[ev.FaultRecorded]:
    return [c for c in commands(state, ev.FaultRecorded) if c.reason.endswith("deadline")]


def test_e_the_chunk_deadline_comes_on_its_tick_not_before():
    """Hypothesis, fault e. Model I acts and its chunk never comes: the request is 3 ticks
    old after two more ticks (no fault yet); the 4th tick declares I hung."""
    state = CoreInterleavings()
    state.start()
    state.request_action(early=False, text="pick up the can")
    state.tick()
    state.tick()
    assert deadline_faults(state) == []
    state.tick()
    state.teardown()
    assert deadline_faults(state) == [ev.FaultRecorded("I", "chunk deadline")]
    assert state.log[-1][1].count(ev.FaultRecorded("I", "chunk deadline")) == 1


def test_f_the_decision_deadline_comes_on_its_tick_not_before():
    """Hypothesis, fault f. A question nobody answers: no fault for 3 ticks of the turn's
    life; the 4th declares model I hung."""
    state = CoreInterleavings()
    state.start()
    state.utterance(text="what do you see?")
    state.tick()
    state.tick()
    state.tick()
    assert deadline_faults(state) == []
    state.tick()
    state.teardown()
    assert deadline_faults(state) == [ev.FaultRecorded("I", "decision deadline")]
    assert ticks_lived(state, heard(state, 1), ev.CancelInference) == DEADLINE
