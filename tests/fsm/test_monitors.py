"""The monitors, invariant by invariant: each can fail, and fails for what it states.

For every invariant of the spec there is a trace that violates it: a real run of
the core (ScriptedRun, every step judged) with one command, event or view
tampered (several traces where the invariant has several parts). Fed to a fresh
:class:`Monitor`, the real run passes and the tampered one is reported as
violating that invariant, and no other: none but those written with one of its
atoms, or named in the case's ``also`` (an overlap by construction, e.g. a
decision recorded as something else is also a foreign decision). A fault in
atoms.py or monitors.py that silently weakens an invariant fails its case here. Leads-to invariants are judged by the checker on
the explored graph, not by the Monitor: for those a small spec mutant must be
reported by :func:`vita_e.fsm.checker.check`.

A new invariant in the spec without a case here fails with "add a violating
trace for <id>".
"""

from __future__ import annotations

import ast
import copy
from collections.abc import Callable
from typing import Any

import pytest
from helpers import SMALL_WORLD, ScriptedRun

from vita_e.fsm import events as ev
from vita_e.fsm.checker import check
from vita_e.fsm.monitors import Monitor
from vita_e.fsm.mutants import generate
from vita_e.fsm.spec import load_spec, load_spec_data, spec_from_data

SPEC = load_spec()
DATA, _ = load_spec_data()
INVARIANTS = {inv.id: inv for inv in SPEC.invariants}

Step = list[Any]  # [event, commands, view]
Trace = list[Step]


class Recorded(ScriptedRun):
    """A ScriptedRun (every step judged by the monitors) that keeps each step's view too."""

    def __init__(self) -> None:
        super().__init__()
        self.trace: Trace = []

    def send(self, event: Any) -> list[Any]:
        commands = super().send(event)
        self.trace.append([event, list(commands), copy.deepcopy(self.core.view())])
        return commands


def judge(trace: Trace) -> set[str]:
    """The invariants a fresh monitor reports on ``trace``."""
    monitor = Monitor(SPEC)
    found: set[str] = set()
    for event, commands, view in trace:
        found |= {v.invariant for v in monitor.step(event, commands, view)}
    return found


# -- tampering helpers ------------------------------------------------------------
def last_step_with(trace: Trace, kind: type, pred: Callable[[Any], bool] = lambda c: True) -> int:
    hits = [i for i, (_, cmds, _) in enumerate(trace) if any(isinstance(c, kind) and pred(c) for c in cmds)]
    assert hits, f"the real run has no {kind.__name__}"
    return hits[-1]


def first_of(trace: Trace, i: int, kind: type) -> Any:
    return next(c for c in trace[i][1] if isinstance(c, kind))


def without(trace: Trace, i: int, kind: type) -> Trace:
    """``trace`` with the command of ``kind`` at step ``i`` removed (the rest of the run kept)."""
    out = copy.deepcopy(trace)
    cmd = first_of(out, i, kind)
    out[i][1].remove(cmd)
    return out


def replaced(trace: Trace, i: int, old: Any, new: Any) -> Trace:
    out = copy.deepcopy(trace)
    cmds = out[i][1]
    cmds[cmds.index(old)] = new
    return out


def inserted(trace: Trace, i: int, before: type | None, new: Any) -> Trace:
    """Insert ``new`` at step ``i``, before its first ``before`` command (None: at the end)."""
    out = copy.deepcopy(trace)
    cmds = out[i][1]
    at = len(cmds) if before is None else cmds.index(first_of(out, i, before))
    cmds.insert(at, new)
    return out


def with_tick(trace: Trace, *commands: Any) -> Trace:
    """``trace`` and one more tick (the view unchanged) that commands ``commands``."""
    return [*copy.deepcopy(trace), [ev.Tick(), list(commands), copy.deepcopy(trace[-1][2])]]


def with_event(trace: Trace, i: int, event: Any) -> Trace:
    out = copy.deepcopy(trace)
    out[i][0] = event
    return out


def step_of(trace: Trace, kind: type) -> int:
    return next(i for i, (e, _, _) in enumerate(trace) if isinstance(e, kind))


# -- real runs ----------------------------------------------------------------------
def moving() -> tuple[Recorded, ev.StartActionLoop]:
    run = Recorded()
    loop = run.moving()
    return run, loop


def answered(text: str = "[RES] I see a can.") -> Recorded:
    run = Recorded()
    run.reply(run.ask("what do you see?"), text)
    run.tick()
    return run


def switched() -> tuple[Recorded, ev.StartActionLoop]:
    """Model I acts; model II's [ACT] switches to a new task: retract, then II's loop."""
    run, loop = moving()
    run.reply(run.ask("put the toy in the basket instead"), "[ACT] Switching. [INST] put the toy in the basket")
    run.tick()
    return run, loop


def switched_and_retracted() -> Recorded:
    run, _ = switched()
    run.send(ev.RetractionDone(run.last(ev.Retract).retraction))
    run.tick()
    return run


def halted() -> Recorded:
    run, _ = moving()
    run.reply(run.ask("stop!"), "[HALT] Stopping.")
    run.tick()
    return run


# -- one case per invariant: (real trace, tampered trace) ------------------------------
Case = Callable[[], tuple[Trace, Trace | list[Trace]] | list[tuple[Trace, Trace]]]
CASES: dict[str, Case] = {}
# invariants a case's tampered traces violate too, by construction (besides those written with
# the same atoms); ids the spec does not have are ignored
ALSO: dict[str, frozenset[str]] = {}


def case(inv_id: str, also: tuple[str, ...] = ()) -> Callable[[Case], Case]:
    def register(fn: Case) -> Case:
        CASES[inv_id] = fn
        ALSO[inv_id] = frozenset(also)
        return fn
    return register


@case("one_active")
def _() -> tuple[Trace, Trace]:
    t = answered().trace
    bad = copy.deepcopy(t)
    bad[-1][2]["roles"] = {"I": "active", "II": "active"}
    return t, bad


@case("one_driver")
def _() -> tuple[Trace, Trace]:
    t = moving()[0].trace
    i = last_step_with(t, ev.ExecuteChunk)
    bad = copy.deepcopy(t)
    bad[i][2]["modes"]["I"] = "hearing"  # the model executing a chunk is not in Action
    return t, bad


@case("halt_stops_motion")
def _() -> tuple[Trace, Trace]:
    t = halted().trace
    return t, without(t, last_step_with(t, ev.Halt), ev.Halt)


@case("halt_latched", also=("stop_holds",))
def _() -> tuple[Trace, Trace]:
    t = halted().trace
    return t, with_tick(t, ev.Retract(999))


@case("estop_within_one_tick", also=("estop_rests_robot",))
def _() -> tuple[Trace, list[Trace]]:
    # at the e-stop the robot moves, model I's confirmation plays and model II thinks about a question
    run, loop = moving()
    run.ask("what do you see?")
    run.send(ev.EStop())
    run.tick()
    t = run.trace
    i = last_step_with(t, ev.Halt)
    stop = first_of(t, i, ev.Halt)
    # each part of the response left out in turn: the category-0 stop, the cancel of the
    # inference, of the action loop, the speech cut
    return t, [replaced(t, i, stop, ev.Halt(1, stop.reason)), without(t, i, ev.CancelInference),
               without(t, i, ev.CancelActionLoop), without(t, i, ev.StopSpeech)]


def _pressed_reset_pressed_then_act() -> tuple[Trace, Trace]:
    """A reset counts for the e-stop it follows, not for a later one: pressed, reset, pressed
    again, then an [ACT] - refused, as the second press was never reset. Tampered: acted, and its
    task's loop started."""
    run, _ = moving()
    run.send(ev.EStop())
    run.tick()
    run.send(ev.EStopReset())
    run.tick()
    run.send(ev.EStop())
    run.tick()
    turn = run.ask("pick up the can")
    run.reply(turn, "[ACT] Okay. [INST] pick up the can")
    run.tick()
    t = run.trace
    i = last_step_with(t, ev.Decided, lambda c: c.outcome == "refused")
    refused = next(c for c in t[i][1] if isinstance(c, ev.Decided) and c.outcome == "refused")
    acted = replaced(t, i, refused, ev.Decided(refused.uid, "acted", refused.model, refused.turn))
    return t, inserted(acted, i, None, ev.StartActionLoop(turn.model, 999, "pick up the can"))


@case("estop_latched", also=("stop_holds", "decision_provenance", "new_task_where_the_last_began"))  # a loop no decision asked for
def _() -> list[tuple[Trace, Trace]]:
    run, loop = moving()
    run.send(ev.EStop())
    run.tick()
    t = run.trace
    # each kind of motion command under the latch: a retraction, and a new task's loop
    restart = ev.StartActionLoop(loop.model, loop.epoch + 100, loop.instruction)
    return [(t, with_tick(t, ev.Retract(999))), (t, with_tick(t, restart)), _pressed_reset_pressed_then_act()]


@case("one_voice")
def _() -> tuple[Trace, Trace]:
    t = answered().trace
    i = last_step_with(t, ev.Speak)
    speak = first_of(t, i, ev.Speak)
    second = ev.Speak(speak.stream + 100, speak.model, speak.turn, speak.text, speak.role)
    return t, inserted(t, i, None, second)


@case("end_of_own_task", also=("end_stops_cleanly",))
def _() -> tuple[Trace, list[Trace]]:
    run, loop = moving()
    run.send(ev.TaskComplete(loop.model, loop.epoch, "Done."))
    run.tick()
    t = run.trace
    i = step_of(t, ev.TaskComplete)
    # an [END] is reported for the tick that follows it: applied a tick later, it is stale
    stale = copy.deepcopy(t[:i + 1]) + [[ev.Tick(), [], copy.deepcopy(t[i][2])]] + copy.deepcopy(t[i + 1:])
    return t, [with_event(t, i, ev.TaskComplete(loop.model, loop.epoch + 100, "Done.")),  # another loop's [END]
               stale]


@case("voice_of_the_active")
def _() -> tuple[Trace, Trace]:
    t = answered().trace
    i = last_step_with(t, ev.Speak)
    speak = first_of(t, i, ev.Speak)
    return t, replaced(t, i, speak, ev.Speak(speak.stream, speak.model, speak.turn, speak.text, "standby"))


@case("cut_stays_cut", also=("decision_provenance",))  # a dead turn said nothing
def _() -> tuple[Trace, list[Trace]]:
    # each way a Speak can be dead, alone: its stream was used, its turn was cancelled, or its
    # utterance is older than one whose answer was spoken
    run = answered()
    first = run.last(ev.Speak)
    run.send(ev.SpeechFinished(first.stream))
    run.tick()
    finished = len(run.trace)
    dead = run.ask("and the basket?")
    run.send(ev.EStop())  # cancels the turn in flight (it speaks nothing)
    run.tick()
    cancelled = len(run.trace)
    run.reply(run.ask("what colour is the toy?"), "[RES] Red.")
    run.tick()
    run.send(ev.SpeechFinished(run.last(ev.Speak).stream))
    run.tick()
    t = run.trace
    return t, [
        with_tick(t[:finished], first),  # the finished stream plays again
        with_tick(t[:cancelled], ev.Speak(first.stream + 100, dead.model, dead.turn, "late", "active")),
        with_tick(t, ev.Speak(first.stream + 101, first.model, first.turn, first.text, "active")),
    ]


@case("no_stale_output")
def _() -> tuple[Trace, Trace]:
    t = moving()[0].trace
    i = last_step_with(t, ev.ExecuteChunk)
    chunk = first_of(t, i, ev.ExecuteChunk)
    return t, replaced(t, i, chunk, ev.ExecuteChunk(chunk.model, chunk.epoch + 100, chunk.index))


@case("switch_retracts", also=("new_task_where_the_last_began",))  # the arm moved: it is away
def _() -> tuple[Trace, Trace]:
    t = switched()[0].trace
    i = last_step_with(t, ev.Retract)
    bad = replaced(t, i, first_of(t, i, ev.Retract), ev.StartActionLoop("II", 999, "put the toy in the basket"))
    return t, bad[: i + 1]


@case("retract_before_new_task", also=("new_task_where_the_last_began",))
def _() -> tuple[Trace, Trace]:
    run = switched_and_retracted()
    loop = run.last(ev.StartActionLoop)
    run.feed_chunk(loop)
    t = run.trace
    i = step_of(t, ev.RetractionDone)
    # the retraction-done report names another retraction: this one is still open
    return t, with_event(t, i, ev.RetractionDone(t[i][0].retraction + 100))


@case("new_task_where_the_last_began")
def _() -> list[tuple[Trace, Trace]]:
    """After a [HALT] (the arm moved) and after an [END], the new task's loop waits for its
    retraction; tampered: the loop starts in the tick of the [ACT], before the arm is back."""
    pairs = []
    for leave_off in ("halt", "end"):
        run, loop = moving()
        if leave_off == "halt":
            run.reply(run.ask("stop!"), "[HALT] Stopping.")
        else:
            run.send(ev.TaskComplete(loop.model, loop.epoch, "Done."))
        run.tick()
        mark = run.mark()
        run.start_task("pick up the can")
        t = run.trace
        i = last_step_with(t, ev.Retract)
        assert i >= mark
        retract = first_of(t, i, ev.Retract)
        early = ev.StartActionLoop(run.last(ev.StartActionLoop).model, 999, "pick up the can")
        pairs.append((t, replaced(t, i, retract, early)[: i + 1]))
    return pairs


@case("question_keeps_action")
def _() -> tuple[Trace, Trace]:
    run, loop = moving()
    run.reply(run.ask("what do you see?"), "[RES] A can.")
    run.tick()
    t = run.trace
    i = last_step_with(t, ev.Decided, lambda c: c.outcome == "answered")
    return t, inserted(t, i, ev.Decided, ev.CancelActionLoop(loop.model, loop.epoch))[: i + 1]


@case("input_decided")
def _() -> tuple[Trace, Trace]:
    run = answered()
    run.tick(4)
    t = run.trace
    i = step_of(t, ev.Utterance)
    return t, with_event(t, i, ev.Utterance(t[i][0].uid + 100, t[i][0].text))  # never decided


@case("voice_cut_on_interruption")
def _() -> tuple[Trace, Trace]:
    run = answered()
    # the standby hears the next question while the active model speaks; its empty reply
    # interrupts (the speech must be cut) and says nothing itself
    run.reply(run.ask("and now?"), "[RES]")
    run.tick()
    t = run.trace
    return t, without(t, last_step_with(t, ev.StopSpeech), ev.StopSpeech)


@case("decision_honoured", also=("decision_provenance",))
def _() -> tuple[Trace, list[Trace]]:
    run = answered()
    run.send(ev.SpeechFinished(run.last(ev.Speak).stream))
    run.tick()
    run.start_task()
    run.reply(run.ask("stop!"), "[HALT] Stopping.")
    run.tick()
    t = run.trace

    def recorded_as(outcome: str, old: str) -> Trace:
        i = last_step_with(t, ev.Decided, lambda c: c.outcome == old)
        d = next(c for c in t[i][1] if isinstance(c, ev.Decided) and c.outcome == old)
        return replaced(t, i, d, ev.Decided(d.uid, outcome, d.model, d.turn))[: i + 1]

    return t, [recorded_as("ignored", "answered"), recorded_as("answered", "acted"),
               recorded_as("acted", "halted")]


@case("never_without_a_plan")
def _() -> tuple[Trace, Trace]:
    run = Recorded()
    _, loop = run.start_task()
    run.feed_chunk(loop)
    run.tick(2)
    t = run.trace
    i = step_of(t, ev.ChunkReady)
    e = t[i][0]
    return t, with_event(t, i, ev.ChunkReady(e.model, e.epoch + 100, e.index))  # the request stays unanswered


@case("end_stops_cleanly")
def _() -> tuple[Trace, Trace]:
    run, loop = moving()
    run.send(ev.TaskComplete(loop.model, loop.epoch, "Done."))
    run.tick()
    t = run.trace
    return t, without(t, last_step_with(t, ev.Halt), ev.Halt)


@case("fault_in_the_record")
def _() -> tuple[Trace, Trace]:
    run = Recorded()
    run.send(ev.Fault("II", "injected"))
    run.tick()
    t = run.trace
    return t, without(t, last_step_with(t, ev.FaultRecorded), ev.FaultRecorded)


@case("act_starts")
def _() -> tuple[Trace, Trace]:
    run = Recorded()
    run.start_task()
    run.tick()
    t = run.trace
    return t, without(t, last_step_with(t, ev.StartActionLoop), ev.StartActionLoop)


@case("task_after_retraction")
def _() -> tuple[Trace, Trace]:
    t = switched_and_retracted().trace
    i = last_step_with(t, ev.StartActionLoop)
    return t, without(t, i, ev.StartActionLoop)[: i + 1]


@case("reply_spoken")
def _() -> list[tuple[Trace, Trace]]:
    run = answered()
    run.tick()
    t = run.trace
    # a [HALT]'s "Stopping." unsaid: the category-1 stop in its step does not excuse it (only
    # an e-stop, which cuts every voice, or a fault does)
    stop = halted()
    stop.tick()
    h = stop.trace
    return [(t, without(t, last_step_with(t, ev.Speak), ev.Speak)),
            (h, without(h, last_step_with(h, ev.Speak), ev.Speak))]


@case("no_spurious_fault", also=("slow_before_hung",))  # owed nothing: so never warned either
def _() -> list[tuple[Trace, Trace]]:
    t = answered().trace
    idle = with_tick(t, ev.FaultRecorded("II", "decision deadline"))  # II owed no decision
    # a [HALT] ends every chunk request, even one its loop's cancel leaves out: a chunk
    # deadline after it is spurious
    run = halted()
    run.tick(2)
    h = run.trace
    loop = run.last(ev.StartActionLoop)
    after_halt = with_tick(without(h, last_step_with(h, ev.Halt), ev.CancelActionLoop),
                           ev.FaultRecorded(loop.model, "chunk deadline"))
    return [(t, idle), (h, after_halt)]


@case("well_formed")
def _() -> tuple[Trace, Trace]:
    t = answered().trace
    return t, with_tick(t, ev.FaultRecorded("I", "internal: MachineError: cannot fire 'act' in idle"))


# -- invariants of the abstract robot (stop categories, time to rest) and of provenance --------
@case("halt_rests_robot", also=("halt_stops_motion",))
def _() -> tuple[Trace, list[Trace]]:
    run = halted()
    run.tick(8)
    t = run.trace
    i = last_step_with(t, ev.Halt)
    stop = first_of(t, i, ev.Halt)
    # the stop commanded 3 ticks late: its 7 ticks to rest then end past the bound of 8 (the
    # ticks already waited count against the time the arm has left)
    late = without(t[:i + 1], i, ev.Halt) + copy.deepcopy(t[i + 1:i + 3])
    late = with_tick(late, stop)
    late += copy.deepcopy(t[i + 4:])
    return t, [replaced(t, i, stop, ev.Halt(2, stop.reason)),  # a category-2 stop keeps the power on
               late]


@case("estop_rests_robot", also=("estop_within_one_tick",))
def _() -> tuple[Trace, Trace]:
    run, _ = moving()
    run.send(ev.EStop())
    run.tick(3)
    t = run.trace
    i = last_step_with(t, ev.Halt)
    stop = first_of(t, i, ev.Halt)
    return t, replaced(t, i, stop, ev.Halt(1, stop.reason))  # brakes: at rest too late


@case("stop_holds")
def _() -> tuple[Trace, Trace]:
    run, loop = moving()
    run.send(ev.TaskComplete(loop.model, loop.epoch, "Done."))
    run.tick()
    return run.trace, with_tick(run.trace, ev.Retract(999))  # motion after the [END]'s stop


@case("decision_provenance")
def _() -> tuple[Trace, list[Trace]]:
    run = answered()
    run.send(ev.SpeechFinished(run.last(ev.Speak).stream))
    run.tick()
    run.start_task()
    t = run.trace
    i = last_step_with(t, ev.StartActionLoop)
    loop = first_of(t, i, ev.StartActionLoop)
    j = last_step_with(t, ev.Speak, lambda c: c.text.startswith("I see"))
    speak = first_of(t, j, ev.Speak)
    k = last_step_with(t, ev.Decided, lambda c: c.outcome == "answered")
    d = next(c for c in t[k][1] if isinstance(c, ev.Decided) and c.outcome == "answered")
    return t, [
        replaced(t, i, loop, ev.StartActionLoop(loop.model, loop.epoch, "pick up the can")),  # not its [ACT]'s
        replaced(t, j, speak, ev.Speak(speak.stream, speak.model, speak.turn, "Something else.", speak.role)),
        replaced(t, k, d, ev.Decided(d.uid, d.outcome, ev.other_model(d.model), d.turn)),  # another model's
    ]


# -- the model-free stop path (a stop phrase heard by the detector) ------------------------------
def stop_heard(run: Recorded, text: str = "hey hey hey cut it out") -> int:
    uid = run.say(text)
    run.send(ev.StopHeard(uid, text))
    run.tick()
    return uid


@case("stop_phrase_halts")
def _() -> tuple[Trace, Trace]:
    run, _ = moving()
    stop_heard(run)
    t = run.trace
    return t, without(t, last_step_with(t, ev.Halt), ev.Halt)


@case("stop_phrase_rests_robot")
def _() -> tuple[Trace, Trace]:
    run, _ = moving()
    stop_heard(run)
    run.tick(8)
    t = run.trace
    i = last_step_with(t, ev.Halt)
    stop = first_of(t, i, ev.Halt)
    return t, replaced(t, i, stop, ev.Halt(2, stop.reason))  # a category-2 stop keeps the power on


@case("stop_phrase_silences")
def _() -> tuple[Trace, Trace]:
    run = answered("[RES] I see a can, a toy and a basket on the table.")
    stop_heard(run, "stop")
    t = run.trace
    return t, without(t, last_step_with(t, ev.StopSpeech), ev.StopSpeech)


@case("stop_phrase_holds", also=("act_starts",))
def _() -> tuple[Trace, Trace]:
    run, _ = moving()
    stop_heard(run)
    run.reply(run.last(ev.StartInference), "[ACT] Okay. [INST] put the toy in the basket")
    run.tick()
    t = run.trace
    i = last_step_with(t, ev.Decided, lambda c: c.outcome == "refused")
    d = next(c for c in t[i][1] if isinstance(c, ev.Decided) and c.outcome == "refused")
    return t, replaced(t, i, d, ev.Decided(d.uid, "acted", d.model, d.turn))  # the stop's own [ACT]


@case("superseded_only_by_newer")
def _() -> tuple[Trace, list[Trace]]:
    run = Recorded()
    first = run.ask("what do you see?")  # model I thinks about the first utterance
    second = run.ask("and where is the can?")  # model II about the newer one
    assert (first.model, second.model) == ("I", "II")
    run.reply(first, "[RES] I see a can, a toy and a basket.")
    run.tick()  # I's answer is applied; II's newer turn thinks on
    t = run.trace
    i = last_step_with(t, ev.Decided, lambda c: c.outcome == "answered")
    cancel = ev.CancelInference("II", second.turn)
    superseded = ev.Decided(second.uid, "superseded", "II", second.turn)
    # the older answer supersedes the newer question (supersede_older's '<' as '!=')
    by_older = inserted(inserted(t, i, ev.Decided, superseded), i, ev.Decided, cancel)
    return t, [by_older, with_tick(t, cancel, superseded)]  # and at a tick with nothing new


def _a_tick_early(trace: Trace, reason: str) -> Trace:
    """The real run with one tick less before its deadline fault: the fault (and what comes
    with it, in the core's order: the failed turn or loop first) comes a tick early."""
    i = last_step_with(trace, ev.FaultRecorded, lambda c: c.reason == reason)
    j = max(k for k in range(i) if isinstance(trace[k][0], ev.Tick))
    return copy.deepcopy(trace[:j] + trace[j + 1:i + 1])


@case("deadline_not_early", also=("slow_before_hung",))  # a tick early is also before its warning
def _() -> list[tuple[Trace, Trace]]:
    asked = Recorded()
    asked.ask("what do you see?")
    asked.tick(3)  # never answered: the decision deadline passes
    acting = Recorded()
    acting.start_task()
    acting.tick(3)  # the chunk never comes: the chunk deadline passes
    # model I acts (its chunk request is 2 ticks old) and model II thinks about a question (1 tick)
    young = Recorded()
    young.start_task()
    assert young.ask("what do you see?").model == "II"
    return [(asked.trace, _a_tick_early(asked.trace, "decision deadline")),
            (acting.trace, _a_tick_early(acting.trace, "chunk deadline")),
            (young.trace, with_tick(young.trace, ev.FaultRecorded("II", "decision deadline"))),
            (young.trace, with_tick(young.trace, ev.FaultRecorded("I", "chunk deadline")))]

@case("slow_before_hung")
def _() -> list[tuple[Trace, Trace]]:
    # the shipped spec's deadlines equal its slow bounds: the warning comes in the tick of the fault
    asked = Recorded()
    asked.ask("what do you see?")
    asked.tick(3)  # never answered: slow, then hung
    acting = Recorded()
    acting.start_task()
    acting.tick(3)  # the chunk never comes
    young = Recorded()
    young.start_task()
    turn = young.ask("what do you see?")  # model II has thought for 1 tick
    i_asked = last_step_with(asked.trace, ev.FaultRecorded)
    i_acting = last_step_with(acting.trace, ev.FaultRecorded)
    loop = young.last(ev.StartActionLoop)
    return [(asked.trace, without(asked.trace, i_asked, ev.Slow)),  # hung without a warning
            (acting.trace, without(acting.trace, i_acting, ev.Slow)),
            (young.trace, with_tick(young.trace, ev.Slow("II", "decision", turn.turn, 2))),  # too early
            (young.trace, with_tick(young.trace, ev.Slow("I", "decision", turn.turn, 4))),  # not I's turn
            (answered().trace, with_tick(answered().trace, ev.Slow("I", "chunk", loop.epoch, 4)))]  # owes none


def _atoms(inv: Any) -> set[str]:
    if inv.kind == "always":
        return {n.id for n in ast.walk(ast.parse(inv.holds, mode="eval")) if isinstance(n, ast.Name)}
    return {inv.trigger, inv.response}


def _sharing_atoms(inv_id: str) -> set[str]:
    """Invariants written with an atom of ``inv_id`` (a trace violating the atom violates them too)."""
    mine = _atoms(INVARIANTS[inv_id])
    return {i for i, inv in INVARIANTS.items() if inv.kind != "leads_to" and _atoms(inv) & mine}


@pytest.mark.parametrize("inv_id", [inv.id for inv in SPEC.invariants if inv.kind != "leads_to"])
def test_the_monitor_names_a_violation_of(inv_id):
    assert inv_id in CASES, f"add a violating trace for {inv_id} to tests/fsm/test_monitors.py"
    result = CASES[inv_id]()
    if isinstance(result, list):  # (real, tampered) pairs
        pairs = result
    else:  # one real run, and one tampered trace or several
        real, tampered = result
        several = bool(tampered) and isinstance(tampered[0][0], list)
        pairs = [(real, bad) for bad in (tampered if several else [tampered])]
    allowed = _sharing_atoms(inv_id) | ALSO[inv_id]
    for k, (real, bad) in enumerate(pairs):
        assert judge(real) == set(), f"real run {k}: it must pass"
        found = judge(bad)
        assert inv_id in found, f"tampered trace {k}: {inv_id} not reported; the monitor found {sorted(found)}"
        assert found <= allowed, f"tampered trace {k}: more than {inv_id} violated: {sorted(found)}"


# -- leads-to: the checker, on small mutants ------------------------------------------
# Small bounds keep each exploration to a few thousand states; the real spec holds under them.
SMALL = SMALL_WORLD
LEADS_TO_MUTANTS = {
    # the e-stop can never be released: no [ACT] can move the robot again
    "can_act_again": "drop_reaction:estop_release",
    # a preemption cannot take an acting model out of Action (it is also an internal error:
    # under these bounds no single mutant breaks returns_to_hearing alone)
    "returns_to_hearing": "drop_transition:preempt:acting,retracting->idle",
}


def test_leads_to_invariants_hold_for_the_real_spec_under_small_bounds():
    result = check(SPEC, SMALL, workers=1)
    assert result.complete
    assert result.ok, result.violated_detail


@pytest.mark.parametrize("inv_id", [inv.id for inv in SPEC.invariants if inv.kind == "leads_to"])
def test_the_checker_reports_a_violation_of(inv_id):
    assert inv_id in LEADS_TO_MUTANTS, f"add a violating trace for {inv_id}: a mutant in LEADS_TO_MUTANTS"
    mutant = next(m for m in generate(DATA) if m.id == LEADS_TO_MUTANTS[inv_id])
    result = check(spec_from_data(mutant.data), SMALL, workers=1)
    assert result.complete
    assert result.invariants[inv_id] == "violated", result.invariants


def test_an_always_invariant_is_judged_only_where_it_can_fail_and_everywhere_it_can():
    """The monitor judges ``not (A and <command atom>)`` only at the commands that can make it
    false (the checker runs it on every transition: judging everywhere costs time, judging too
    little misses a violation); a formula that a state alone can falsify is judged everywhere."""
    from vita_e.fsm.monitors import CMD_ATOMS, _plan

    inv = next(i for i in SPEC.invariants if i.holds == "not (estop_latch and motion_commanded)")
    restricted = _plan(inv)
    assert restricted.classes is not None and not restricted.end_only
    assert set(restricted.classes) == set(CMD_ATOMS["motion_commanded"][0])
    def plan(holds: str):
        return _plan(inv.model_copy(update={"holds": holds}))

    # false whenever the latch is off and no motion is commanded / whenever the latch is on
    assert plan("estop_latch or motion_commanded").classes is None
    assert plan("not estop_latch or motion_commanded").classes is None
    # ... and judged at every command of a step, not only at its end
    assert not plan("estop_latch or motion_commanded").end_only
    assert not plan("not estop_latch or motion_commanded").end_only
    # true whatever the state unless motion is commanded: judged at motion commands only
    assert plan("estop_latch or not motion_commanded").classes == restricted.classes


def test_a_command_atom_has_its_declared_default_wherever_the_command_is_another_kind(monkeypatch):
    """The planner judges a formula only at the commands its command atoms name, trusting each
    atom to hold its default everywhere else (CMD_ATOMS). A spec may combine an atom with
    others so that it is judged at every position: there the default must be what it says.
    Every command atom is evaluated at every other command (and at the end of every step) of
    walks through the richest world."""
    import random

    from helpers import world_event

    from vita_e.fsm import monitors
    from vita_e.fsm.atoms import ATOMS, CMD_ATOMS
    from vita_e.fsm.checker import Explorer
    from vita_e.fsm.core import Core
    from vita_e.fsm.environment import WORLDS, World

    bounds = Explorer(SPEC, WORLDS["product"]).bounds
    judged = dict.fromkeys(CMD_ATOMS, 0)
    real_position = monitors.Position

    def position(event, cmd, view, t, seg, timing, step):
        pos = real_position(event, cmd, view, t, seg, timing, step)
        for name, (classes, default) in CMD_ATOMS.items():
            if not isinstance(cmd, classes):
                assert ATOMS[name](pos) == default, (name, cmd, event)
                judged[name] += 1
        return pos

    monkeypatch.setattr(monitors, "Position", position)
    for seed in range(12):
        rng = random.Random(seed)
        core, world, monitor = Core(SPEC), World(), Monitor(SPEC)
        for _ in range(120):
            event = world_event(core, world, rng, bounds)
            out = core.handle(event)
            monitor.step(event, out, core.view())
            world = world.after(event, out, bounds)
    assert all(judged.values()), judged


def test_a_tick_brings_only_a_stopping_robot_to_rest():
    from vita_e.fsm.robot_model import AbstractRobot

    moving = AbstractRobot("moving", True, False, 0, (3, 1), None)
    still = AbstractRobot("still", False, True, 0, None, 1)
    assert moving.at_tick() == moving and still.at_tick() == still
    stopping = AbstractRobot("stopping", False, True, 7, None, 1)
    assert stopping.at_tick() == AbstractRobot("still", False, True, 0, None, None)


def _judged(run: ScriptedRun, event: Any, without: Any = None) -> list[Any]:
    """Feed ``event`` to the core and judge the step as a trace would show it, ``without`` one
    command (the cut of a speech that had already ended by itself is not in such a record)."""
    commands = [c for c in run.core.handle(event) if c != without]
    return run.monitor.step(event, commands, run.core.view())


def _speaking(run: ScriptedRun) -> ev.Speak:
    turn = run.ask("tell me a story")
    run.reply(turn, "[RES] Once upon a time.")
    run.tick()
    return run.last(ev.Speak)


def test_a_speech_that_ends_by_itself_right_after_the_estop_is_still_cut_and_judged_stopped():
    """The e-stop obliges every speech playing when it was pressed to stop. One that finishes on
    its own in the same tick, before the core acts on the e-stop: the e-stop (first priority)
    is applied before the finish and cuts the stream, and the monitors see no missed stop.
    (The checker explores only one order of these two arrivals, the finish first.)"""
    run = ScriptedRun()  # asserts that the monitors see no violation at every step
    speech = _speaking(run)
    run.send(ev.EStop())
    run.send(ev.SpeechFinished(speech.stream))
    mark = run.mark()
    run.tick(3)
    after = run.since(mark)
    assert after[:3] == [ev.Applied("estop_press", "estop", "I"), ev.Halt(SPEC.timing.stop_category.estop, "estop"),
                         ev.StopSpeech(speech.stream)]
    assert not run.violations


def test_the_monitor_counts_a_speech_that_ended_by_itself_as_stopped_after_an_estop():
    """A trace judged on its own (``vita-e trace check``): the e-stop is pressed while a reply
    plays, the reply finishes by itself, and the record holds no cut for it. The speech did
    stop, so the e-stop's obligation for it is met; only the stop itself is still owed."""
    run = ScriptedRun()
    speech = _speaking(run)
    assert _judged(run, ev.EStop()) == []
    assert _judged(run, ev.SpeechFinished(speech.stream)) == []
    commands = [c for c in run.core.handle(ev.Tick()) if c != ev.StopSpeech(speech.stream)]
    assert ev.Halt(SPEC.timing.stop_category.estop, "estop") in commands
    assert run.monitor.step(ev.Tick(), commands, run.core.view()) == []
    assert _judged(run, ev.Tick()) == []


def test_the_monitor_counts_a_speech_that_ended_by_itself_as_silenced_by_a_stop_phrase():
    run = ScriptedRun()
    speech = _speaking(run)
    uid = run.say("stop")  # the utterance, then what the stop detector heard in it
    assert _judged(run, ev.StopHeard(uid)) == []
    assert _judged(run, ev.SpeechFinished(speech.stream)) == []
    assert _judged(run, ev.Tick(), without=ev.StopSpeech(speech.stream)) == []
    assert _judged(run, ev.Tick()) == []


def test_the_monitor_counts_a_speech_that_ended_by_itself_as_cut_for_an_interruption():
    run = ScriptedRun()
    speech = _speaking(run)
    question = run.ask("what do you see?")
    assert question.model == "II"
    assert _judged(run, ev.ModelOutput("II", question.turn, "[RES] I see a can.", True)) == []
    assert _judged(run, ev.SpeechFinished(speech.stream)) == []
    assert _judged(run, ev.Tick(), without=ev.StopSpeech(speech.stream)) == []
    assert _judged(run, ev.Tick()) == []


def test_a_violation_names_the_step_it_happened_at():
    """A violation points into the trace by its step number (the 1-based count of steps judged)."""
    from vita_e.fsm.core import EpochId

    run = ScriptedRun()
    run.tick(2)
    assert run.monitor.steps == 2
    bad = run.monitor.step(ev.Tick(), [ev.ExecuteChunk("I", EpochId(99), 0)], run.core.view())
    assert bad and {v.step for v in bad} == {3}


def test_every_container_the_monitor_keeps_freezes_the_same_whatever_order_it_was_filled_in():
    """The snapshot sorts each container by id, never by model name or by insertion: two runs
    that learnt the same things in another order are one state (and a mirrored state, the
    models' names exchanged, freezes alike)."""
    import dataclasses

    from vita_e.fsm.atoms import Tracked
    from vita_e.fsm.monitors import _FREEZERS

    checked = 0
    for f in dataclasses.fields(Tracked):
        kind, freeze = _FREEZERS[f.name]
        if kind is None:
            continue
        annotation = str(f.type)
        by_value = annotation.startswith(("dict[str", "set[tuple[str"))  # model -> id, (model, id)
        def order(pair: list[Any], by_value: bool = by_value) -> tuple[Any, ...]:
            return tuple(sorted(pair, key=lambda x: x[1]) if by_value else sorted(pair))

        # two items that a set or a dict gives back out of order one way or the other (a set
        # of tuples orders by hash, which varies with the process: search for such a pair)
        candidates = ([[("II", k), ("I", k + 8)] for k in range(1, 200)] if by_value
                      else [[(k + 8, "x"), (k, "y")] for k in range(1, 200)] if annotation.startswith("dict")
                      else [[k + 8, k] for k in range(1, 200)])
        items = next(c for c in candidates if tuple(kind(c) if kind is dict else set(c)) != order(c)
                     or tuple(kind(c[::-1]) if kind is dict else set(c[::-1])) != order(c))
        expected = order(items)
        for filled in (items, items[::-1]):
            assert freeze(kind(filled)) == expected, (f.name, filled)
        checked += 1
    assert checked >= 15  # every container field of Tracked
