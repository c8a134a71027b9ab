"""The core's last lines of defence: what no well-formed run reaches, but a bug elsewhere could.

A value that is not an event, a control-language parser that raises or reports a decision twice,
a trigger the spec does not define, a trigger that fails while its fault is being handled. Each
must end with nothing spoken or started for the turn concerned and a fault on record, never with
a traceback that loses the record or with motion. The parsers and the failing trigger here are
fakes standing in for those bugs (named as such); the core around them is the real one."""

from __future__ import annotations

import pytest
from helpers import ScriptedRun

from vita_e.fsm import events as ev
from vita_e.fsm.control_language import DecisionKnown, InstructionComplete, SpeechComplete
from vita_e.fsm.core import INTERNAL_ERROR, Core
from vita_e.fsm.spec import load_spec

SPEC = load_spec()


class _RaisingParserFake:
    """Stands in for a control-language parser with a bug: every call raises."""

    def feed(self, text: str) -> list:
        raise RuntimeError("parser bug")

    def finish(self) -> list:
        raise RuntimeError("parser bug")


class _TwoDecisionsParserFake:
    """Stands in for a parser with a bug: the first piece decides [RES], the next one decides
    [ACT] too, then completes the reply's text."""

    def __init__(self) -> None:
        self.pieces = 0

    def feed(self, text: str) -> list:
        self.pieces += 1
        if self.pieces == 1:
            return [DecisionKnown("respond")]
        return [InstructionComplete("pick up the can"), SpeechComplete("an answer")]

    def finish(self) -> list:
        return []


def _faults(commands: list) -> list[ev.FaultRecorded]:
    return [c for c in commands if isinstance(c, ev.FaultRecorded)]


def test_a_value_that_is_not_an_event_is_refused_and_the_core_goes_on():
    core = Core(SPEC)
    with pytest.raises(TypeError, match="not a core event: 'tick'"):
        core.handle("tick")  # type: ignore[arg-type]
    run = ScriptedRun()
    run.core = core
    _, loop = run.start_task()  # nothing of the refused value is left behind
    assert loop.instruction == "put the toy in the basket"


def test_a_raising_parser_faults_its_model_and_nothing_of_its_turn_is_said_or_done():
    run = ScriptedRun(check=False)  # the monitor reads the text itself and disagrees: that is the point
    loop = run.moving()
    run.core._new_parser = _RaisingParserFake  # type: ignore[method-assign]
    mark = run.mark()
    question = run.ask("what do you see?")
    assert question.model == "II"
    run.reply(question, "[RES] I see a can.")
    run.tick()
    after = run.since(mark)
    assert not any(isinstance(c, ev.Speak | ev.StartActionLoop) for c in after)
    assert [d.outcome for d in after if isinstance(d, ev.Decided)] == ["ignored"]
    faults = _faults(after)
    assert faults[0] == ev.FaultRecorded("II", f"{INTERNAL_ERROR}RuntimeError: parser bug")
    assert run.state("II") == "idle"
    # a Standby's fault leaves the Active's task running, as for any Standby fault
    assert run.state("I") == "acting" and not any(isinstance(c, ev.Halt) for c in after)
    assert any(v.invariant == "well_formed" for v in run.violations)  # the monitor calls it an internal error
    run.tick(3)
    of_ii = [f for f in _faults(run.since(mark)) if f.model == "II"]
    assert of_ii == [f for f in faults if f.model == "II"]  # recorded once, not again at every tick
    assert run.last(ev.StartActionLoop) == loop


def test_an_active_models_raising_parser_starts_no_motion():
    run = ScriptedRun(check=False)
    run.core._new_parser = _RaisingParserFake  # type: ignore[method-assign]
    turn = run.ask("pick up the can")
    run.reply(turn, "[ACT] Sure. [INST] pick up the can")
    run.tick(2)
    assert not run.moved_since(0)
    assert _faults(run.all_commands())[0].reason == f"{INTERNAL_ERROR}RuntimeError: parser bug"


@pytest.mark.parametrize("tick_between", [False, True])
def test_a_second_decision_of_one_turn_is_never_applied_and_is_on_record(tick_between):
    run = ScriptedRun(check=False)
    run.core._new_parser = _TwoDecisionsParserFake  # type: ignore[method-assign]
    turn = run.ask("what can you do?")
    run.send(ev.ModelOutput(turn.model, turn.turn, "piece one", False))
    if tick_between:  # the first decision is applied before the second arrives
        run.tick()
    second = run.send(ev.ModelOutput(turn.model, turn.turn, "piece two", True))
    run.tick(2)
    assert [d.outcome for d in run.all_commands() if isinstance(d, ev.Decided)] == ["answered"]
    assert not run.moved_since(0)
    reason = "turn not live" if tick_between else "decided already"
    dropped = ev.Dropped("decision", turn.model, turn.turn, reason)
    assert [c for c in second if isinstance(c, ev.Dropped)] == [dropped]
    # dropped once, there: the second decision never reaches the reactions to be dropped again
    assert [c for c in run.all_commands() if isinstance(c, ev.Dropped) and c.what.startswith("decision")] \
        == [dropped]
    assert run.last(ev.Speak).text == "an answer"


def test_a_trigger_the_spec_does_not_define_is_an_internal_fault():
    core = Core(SPEC)
    core.handle(ev.Utterance(1, "hello"))
    core._fire(core.slots["I"], "teleport")
    commands = core.handle(ev.Tick())
    assert _faults(commands)[0] == ev.FaultRecorded("I", f"{INTERNAL_ERROR}LookupError: no trigger 'teleport' in the spec")


@pytest.mark.parametrize(("trigger", "machine", "state"), [("release", "model", "idle"),
                                                           ("promote", "role", "active")])
def test_a_trigger_not_allowed_in_its_state_is_a_fault_naming_the_machine_and_state(trigger, machine, state):
    """An engineer reading the record must learn which machine refused what: the fault says
    "<machine>: Can't trigger event <trigger> from state <state>" (the role and the model
    machine are two machines on one model)."""
    core = Core(SPEC)
    core.handle(ev.Utterance(1, "hello"))
    core._fire(core.slots["I"], trigger)
    (fault, *_) = _faults(core.handle(ev.Tick()))
    assert fault.model == "I"
    assert fault.reason == (f"{INTERNAL_ERROR}MachineError: \"{machine}: Can't trigger event {trigger} "
                            f"from state {state}!\"")


def test_a_trigger_failing_while_its_fault_is_handled_is_recorded_once_and_not_retried():
    run = ScriptedRun(check=False)
    run.core._new_parser = _RaisingParserFake  # type: ignore[method-assign]
    core = run.core
    real_fire = core._fire

    def fire(slot, trigger):  # a fake failing trigger: the fault's own transition (fail) raises
        if trigger == "fail":
            core._errors.append((slot.name, RuntimeError("trigger bug")))
            return
        real_fire(slot, trigger)

    core._fire = fire  # type: ignore[method-assign]
    turn = run.ask("hello")
    run.reply(turn, "[RES] hi")
    run.tick()
    run.tick(3)
    reasons = [f.reason for f in _faults(run.all_commands())]
    assert reasons[0] == f"{INTERNAL_ERROR}RuntimeError: parser bug"
    assert reasons.count(f"{INTERNAL_ERROR}RuntimeError: trigger bug") == 1, reasons
    assert core._errors == []
