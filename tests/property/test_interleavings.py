"""Hypothesis drives the real core through random interleavings; the spec's monitors judge each step.

The world around the core is scripted (fakes named as such): Hypothesis picks
the user's utterances, each model's output (valid, malformed or arbitrary
text, streamed in random pieces) and its latency, late output of cancelled
turns and loops (also while the same model thinks about a newer turn), output
tagged with the other model's turn, second outputs of finished turns, stale
chunk, speech and retraction reports, e-stops (repeated, and e-stop then reset
while acting, then a new task), stop phrases heard by the model-free detector (while
acting, switching or speaking, and then the controller's own decision on the same
utterance), and faults of idle, speaking and busy models.

The same rules run at the spec's own deadlines (500 examples) and at every other pair of
deadlines its deployment range allows (100 examples each): a fault that only shows when the
decision deadline is longer than the slow bound, say, passes at 4 / 4.

Every step must satisfy every invariant of the spec. On top, direct checks that
do not depend on the monitors (``send`` and the ``@invariant`` s): every
decision is the one its own live turn's output makes (an [ACT] acted on is an
[ACT] of that turn, and its action loop runs that [ACT]'s instruction), and a
deadline fault comes only once the deadline has passed (the turn has lived
``decision_deadline_ticks``, the chunk request has waited ``chunk_deadline_ticks``).

Rules take plain arguments (no ``st.data()``), so the failing program Hypothesis
prints replays as it is; tests/property/test_counterexamples.py keeps those
replays.

Examples must not depend on what else pytest collected: see
:func:`examples_independent_of_imported_modules`.
"""

from __future__ import annotations

import contextlib
import importlib.util
from collections.abc import Iterator
from typing import Any

import pytest
from hypothesis import Phase, given, settings
from hypothesis import strategies as st
from hypothesis.stateful import (
    RuleBasedStateMachine,
    initialize,
    invariant,
    precondition,
    rule,
    run_state_machine_as_test,
)

from vita_e.fsm import events as ev
from vita_e.fsm.control_language import ControlLanguageParser, DecisionKnown, InstructionComplete
from vita_e.fsm.core import Core
from vita_e.fsm.monitors import Monitor
from vita_e.fsm.spec import load_spec

SPEC = load_spec()
DEADLINE = SPEC.timing.decision_deadline_ticks
# every other pair of deadlines the spec's deployment range allows (a deployment may set any)
DEPLOYED = [pair for pair in SPEC.deployment.combinations()
            if pair != (SPEC.timing.decision_deadline_ticks, SPEC.timing.chunk_deadline_ticks)]


def largest_bound(spec: Any) -> int:
    """The longest wait any bound of the spec asks for."""
    return max([inv.within_ticks or 0 for inv in spec.invariants]
               + [spec.timing.decision_deadline_ticks, spec.timing.chunk_deadline_ticks])


# the longest setup before a bound can start (act, switch while acting, retraction done): a
# run must be able to hold it and the longest bound
SETUP_STEPS = 3
STEPS = 80
EXAMPLES = 500
DEPLOYED_EXAMPLES = 100  # per pair of deadlines

TASKS = ("pick up the can", "put the toy in the basket")
UTTERANCES = ["what do you see?", "pick up the can", "actually, put the toy in the basket instead",
              "stop!", "(background chatter)", "tell me a story", "forget that, pick up the toy"]
STOP_PHRASES = ["stop!", "hey hey hey cut it out", "wait", "freeze"]
OUTPUTS = [
    "[RES] I see a can, a toy and a basket.",
    f"[ACT] Okay, I'll pick up the can. [INST] {TASKS[0]}",
    f"[ACT] Sure, switching. [INST] {TASKS[1]}",
    "[HALT] Stopping now.",
    "[END] The task is done.",
    "[IGN]",
    "[ACT] Okay.",  # no instruction: spoken, no motion
    "[INST] x",  # malformed
    "",  # empty
    "um [RES] well",
]
output_text = st.one_of(st.sampled_from(OUTPUTS), st.text(max_size=40))
# what arrives late is most often an [ACT]: the output that must never move the robot
late_text = st.one_of(st.sampled_from(OUTPUTS[1:3]), st.sampled_from(OUTPUTS))

# how each decision of a turn's own output must be recorded (independent of the monitors' table)
OUTCOME_OF = {"respond": "answered", "end": "answered", "halt": "halted", "ignore": "ignored",
              "malformed": "ignored"}
CANCELLED = ("superseded", "failed")


def _pick(pool: list[Any], pick: int) -> Any:
    """``pick`` 0 is the newest: a shrunk counterexample names the most recent thing."""
    return pool[-1 - pick % len(pool)]


class CoreInterleavings(RuleBasedStateMachine):
    spec = SPEC  # the spec's own deadlines; DeployedInterleavings runs every other deployment's

    @initialize()
    def start(self) -> None:
        self.core = Core(self.spec)
        self.monitor = Monitor(self.spec)
        self.log: list[tuple[ev.Event, list[ev.Command]]] = []
        self.uid = 0
        self.turns: list[ev.StartInference] = []  # every turn ever started (live or cancelled)
        self.requests: list[ev.RequestChunk] = []  # every chunk request ever made
        self.executing: list[ev.ExecuteChunk] = []  # the chunk the robot executes now
        self.executed: list[ev.ExecuteChunk] = []  # every chunk ever executed (for stale reports)
        self.streams: list[int] = []
        self.retractions: list[int] = []
        self.pending_text: dict[int, str] = {}  # turn -> rest of a streamed output
        self.heard: set[int] = set()
        self.decided: set[int] = set()
        self.ticks_since: dict[int, int] = {}
        # what the direct checks know, from the test's own inputs and the commands only
        self.own: dict[int, str] = {}  # turn -> what its own model sent for it, up to its final piece
        self.own_final: set[int] = set()
        self.live: dict[str, ev.StartInference] = {}  # model -> its turn that has no decision yet
        self.ended: dict[str, tuple[int, int]] = {}  # model -> (turn, ticks lived) ended in this step
        self.life: dict[int, int] = {}  # live turn -> ticks it has lived through
        self.waited: dict[str, int] = {}  # model -> ticks its latest chunk request has waited
        self.owed: dict[str, str] = {}  # model -> instruction of its [ACT] whose loop has not started
        self.task: dict[str, str] = {}  # model -> instruction of its last action loop
        self.stop_uid = 0  # utterance of the latest stop phrase heard

    # -- the step ---------------------------------------------------------
    def send(self, event: ev.Event) -> list[ev.Command]:
        if isinstance(event, ev.ModelOutput):
            self._note_output(event)
        commands = self.core.handle(event)
        view = self.core.view()
        violations = self.monitor.step(event, commands, view)
        assert not violations, violations
        self.log.append((event, commands))
        self.ended = {}
        for c in commands:
            self._observe(c)
        if isinstance(event, ev.Tick):
            for uid in self.heard - self.decided:
                self.ticks_since[uid] = self.ticks_since.get(uid, 0) + 1
            for turn in self.live.values():
                self.life[turn.turn] += 1
            for model in self.waited:
                self.waited[model] += 1
        # an [ACT] acted on starts its loop in the same step, unless its model retracts first
        for model in [m for m in self.owed if view["states"][m] != "retracting"]:
            del self.owed[model]
        return commands

    def _note_output(self, event: ev.ModelOutput) -> None:
        """Remember what a turn's own model said for it (not another model, not after its end)."""
        owner = next((t for t in self.turns if t.turn == event.turn), None)
        if owner is None or owner.model != event.model or event.turn in self.own_final:
            return
        self.own[event.turn] = self.own.get(event.turn, "") + event.text
        if event.final:
            self.own_final.add(event.turn)

    def _own_decision(self, turn: int) -> tuple[set[str], str | None]:
        """The outcomes the turn's own output so far allows, and its [ACT]'s instruction."""
        cl = self.spec.control_language
        parser = ControlLanguageParser(tokens=cl.token_map(), delimiter=cl.instruction_delimiter,
                                       max_speech_chars=cl.max_speech_chars,
                                       max_instruction_chars=cl.max_instruction_chars)
        items = parser.feed(self.own.get(turn, ""))
        if turn in self.own_final:
            items += parser.finish()
        for item in items:
            if isinstance(item, DecisionKnown) and item.decision != "act":
                return {OUTCOME_OF[item.decision]}, None
            if isinstance(item, InstructionComplete):
                # an [ACT] without instruction is spoken as a reply; one under a latched e-stop is refused
                return ({"acted", "refused"}, item.text) if item.text else ({"answered"}, None)
        return set(), None

    def _end_turn(self, model: str | None, turn: int | None) -> None:
        if model in self.live and self.live[model].turn == turn:
            del self.live[model]
            self.ended[model] = (turn, self.life.pop(turn))  # type: ignore[index,arg-type]

    def _observe(self, c: ev.Command) -> None:
        if isinstance(c, ev.StartInference):
            assert c.model not in self.live, f"{c} replaces {self.live.get(c.model)} without a decision"
            self.turns.append(c)
            self.live[c.model] = c
            self.life[c.turn] = 0
        elif isinstance(c, ev.CancelInference):
            self._end_turn(c.model, c.turn)
        elif isinstance(c, ev.Decided):
            self.decided.add(c.uid)
            if c.outcome not in CANCELLED:
                # decision provenance: the decision is the one this live turn's own output made
                live = self.live.get(c.model)  # type: ignore[arg-type]
                assert live is not None and live.turn == c.turn, f"{c}: not a live turn of {c.model}"
                outcomes, instruction = self._own_decision(c.turn)  # type: ignore[arg-type]
                assert c.outcome in outcomes, (
                    f"{c}: the turn's own output {self.own.get(c.turn, '')!r} decides "  # type: ignore[arg-type]
                    f"{sorted(outcomes) or 'nothing yet'}")
                if c.outcome == "acted":
                    # after a stop phrase only an [ACT] on a newer utterance moves the robot
                    assert c.uid > self.stop_uid, f"{c}: acted on although a stop was heard in utterance {self.stop_uid}"
                    self.owed[c.model] = instruction  # type: ignore[index,assignment]
            self._end_turn(c.model, c.turn)
        elif isinstance(c, ev.StartActionLoop):
            # instruction provenance: a loop runs the instruction of the [ACT] that owns it
            assert c.model in self.owed, f"{c}: no [ACT] of {c.model} acted on owes a task"
            assert c.instruction == self.owed[c.model], (
                f"{c}: the [ACT] that owns it said {self.owed[c.model]!r}")
            del self.owed[c.model]
            self.task[c.model] = c.instruction
        elif isinstance(c, ev.FaultRecorded) and c.reason == "decision deadline":
            # the turn the deadline failed (ended just before), or its live turn; this tick counts
            if c.model in self.live:
                turn, lived = self.live[c.model].turn, self.life[self.live[c.model].turn]  # type: ignore[index]
            else:
                turn, lived = self.ended.get(c.model, (None, 0))  # type: ignore[arg-type]
            assert turn is not None, f"{c}: {c.model} had no turn"
            deadline = self.spec.timing.decision_deadline_ticks
            assert lived + 1 >= deadline, f"{c}: turn {turn} had lived {lived + 1} tick(s) of {deadline}"
        elif isinstance(c, ev.FaultRecorded) and c.reason == "chunk deadline":
            waited = self.waited.get(c.model, 0) + 1  # type: ignore[arg-type]
            deadline = self.spec.timing.chunk_deadline_ticks
            assert waited >= deadline, f"{c}: its chunk request had waited {waited} tick(s) of {deadline}"
        elif isinstance(c, ev.RequestChunk):
            self.requests.append(c)
            self.waited[c.model] = 0
        elif isinstance(c, ev.ExecuteChunk):
            self.executing = [c]
            self.executed.append(c)
        elif isinstance(c, ev.Speak):
            self.streams.append(c.stream)
        elif isinstance(c, ev.Retract):
            self.retractions.append(c.retraction)

    # -- helpers --------------------------------------------------------------
    def live_turns(self) -> list[ev.StartInference]:
        return sorted(self.live.values(), key=lambda t: t.turn)

    def live_requests(self) -> list[ev.RequestChunk]:
        return [r for r in self.requests if self.core.slots[r.model].epoch == r.epoch]

    def states(self) -> dict[str, str]:
        return self.core.view()["states"]

    def in_action(self) -> bool:
        return any(s in ("acting", "retracting") for s in self.states().values())

    def superseded_while_thinking_again(self) -> list[ev.StartInference]:
        """Older turns of a model that thinks about a newer turn now."""
        return [t for t in self.turns if t.model in self.live and self.live[t.model].turn != t.turn]

    def say(self, text: str) -> int:
        self.uid += 1
        self.heard.add(self.uid)
        self.send(ev.Utterance(self.uid, text))
        return self.uid

    # -- rules --------------------------------------------------------------
    # Rare events (e-stops, faults) are gated (most draws of their rules do nothing), so that
    # most runs get far enough to act, switch, retract and stop before something resets them.
    @rule()
    def tick(self) -> None:
        self.send(ev.Tick())

    @rule(text=st.sampled_from(TASKS), early=st.booleans())
    def request_action(self, text: str, early: bool) -> None:
        """A user asks for an action and the model that hears it decides [ACT] (often a switch)."""
        uid = self.say(text)
        self.send(ev.Tick())
        live = [t for t in self.live_turns() if t.uid == uid]
        if live:
            self.send(ev.ModelOutput(live[0].model, live[0].turn, f"[ACT] Okay. [INST] {text}", True))
            if not early:
                self.send(ev.Tick())

    @precondition(lambda self: self.live_requests())
    @rule()
    def feed_chunk(self) -> None:
        req = self.live_requests()[-1]
        self.send(ev.ChunkReady(req.model, req.epoch, req.index))
        self.send(ev.Tick())

    @rule(text=st.sampled_from(UTTERANCES))
    def utterance(self, text: str) -> None:
        self.say(text)

    @precondition(lambda self: self.live)
    @rule(pick=st.integers(0, 3), text=st.sampled_from(OUTPUTS[:6]))
    def decide(self, pick: int, text: str) -> None:
        turn = _pick(self.live_turns(), pick)
        self.send(ev.ModelOutput(turn.model, turn.turn, self.pending_text.pop(turn.turn, "") + text, True))

    @precondition(lambda self: self.turns)
    @rule(pick=st.integers(0, 7), text=output_text, pieces=st.integers(1, 6), cut=st.integers(1, 40),
          late=st.booleans())
    def stream_output(self, pick: int, text: str, pieces: int, cut: int, late: bool) -> None:
        """Output in pieces (the rest comes with a later step), of a live turn or of any turn."""
        live = self.live_turns()
        turn = _pick(live if (live and not late) else self.turns, pick)
        rest = self.pending_text.pop(turn.turn, text)
        if pieces == 1 or len(rest) < 2:
            self.send(ev.ModelOutput(turn.model, turn.turn, rest, True))
            return
        cut = 1 + (cut - 1) % (len(rest) - 1)
        self.send(ev.ModelOutput(turn.model, turn.turn, rest[:cut], False))
        self.pending_text[turn.turn] = rest[cut:]

    @precondition(lambda self: self.superseded_while_thinking_again())
    @rule(pick=st.integers(0, 3), text=late_text, final=st.booleans(), tick=st.booleans())
    def late_output_during_new_turn(self, pick: int, text: str, final: bool, tick: bool) -> None:
        """A superseded (or finished) turn's output, often an [ACT], arrives while the same
        model thinks about a newer turn: it must not become the newer turn's decision."""
        old = _pick(self.superseded_while_thinking_again(), pick)
        self.send(ev.ModelOutput(old.model, old.turn, text, final))
        if tick:
            self.send(ev.Tick())

    @precondition(lambda self: self.live)
    @rule(pick=st.integers(0, 3), text=late_text, final=st.booleans())
    def output_under_the_other_models_turn(self, pick: int, text: str, final: bool) -> None:
        """Output tagged with a live turn of the other model: routed by turn, it belongs to no one."""
        turn = _pick(self.live_turns(), pick)
        self.send(ev.ModelOutput(ev.other_model(turn.model), turn.turn, text, final))

    @precondition(lambda self: self.own_final)
    @rule(pick=st.integers(0, 7), text=late_text)
    def second_output_of_a_finished_turn(self, pick: int, text: str) -> None:
        turn = _pick([t for t in self.turns if t.turn in self.own_final], pick)
        self.send(ev.ModelOutput(turn.model, turn.turn, text, True))

    @precondition(lambda self: self.live_requests())
    @rule(pick=st.integers(0, 3), end=st.sampled_from([False, False, False, True]))
    def action_output(self, pick: int, end: bool) -> None:
        req = _pick(self.live_requests(), pick)
        if end:
            self.send(ev.TaskComplete(req.model, req.epoch, "Done."))
        else:
            self.send(ev.ChunkReady(req.model, req.epoch, req.index))

    @precondition(lambda self: len(self.requests) > len(self.live_requests()))
    @rule(pick=st.integers(0, 7), end=st.booleans())
    def late_action_output(self, pick: int, end: bool) -> None:
        """A cancelled loop's result arrives anyway (often while the same model acts again)."""
        live = self.live_requests()
        req = _pick([r for r in self.requests if r not in live], pick)
        if end:
            self.send(ev.TaskComplete(req.model, req.epoch, "Done."))
        else:
            self.send(ev.ChunkReady(req.model, req.epoch, req.index))

    @precondition(lambda self: self.executing)
    @rule()
    def chunk_executed(self) -> None:
        c = self.executing.pop()
        self.send(ev.ChunkExecuted(c.model, c.epoch, c.index))

    @precondition(lambda self: self.executed)
    @rule(pick=st.integers(0, 7))
    def stale_chunk_executed(self, pick: int) -> None:
        """A report for any chunk ever executed (most are stale: a newer one replaced it)."""
        c = _pick(self.executed, pick)
        self.send(ev.ChunkExecuted(c.model, c.epoch, c.index))

    @precondition(lambda self: self.streams)
    @rule(pick=st.integers(0, 7))
    def speech_finished(self, pick: int) -> None:
        """The newest stream ends, or a stale one (cut or finished already) reports its end."""
        self.send(ev.SpeechFinished(_pick(self.streams, pick)))

    @precondition(lambda self: self.retractions)
    @rule(pick=st.integers(0, 7))
    def retraction_done(self, pick: int) -> None:
        self.send(ev.RetractionDone(_pick(self.retractions, pick)))

    @rule(which=st.sampled_from(["estop", "reset", "fault I", "fault II", "robot fault"]),
          gate=st.integers(0, 2))
    def rare(self, which: str, gate: int) -> None:
        if gate:  # two times in three nothing happens: faults stay rare
            return
        if which == "estop":
            self.send(ev.EStop())
        elif which == "reset":
            self.send(ev.EStopReset())
        elif which == "robot fault":
            self.send(ev.Fault(None, "injected"))
        else:
            self.send(ev.Fault(which.split()[1], "injected"))  # type: ignore[arg-type]

    @precondition(lambda self: any(s in ("idle", "speaking") for s in self.states().values()))
    @rule(pick=st.integers(0, 1), tick=st.booleans(), gate=st.integers(0, 1))
    def fault_of_a_quiet_model(self, pick: int, tick: bool, gate: int) -> None:
        """A model that owes nothing (idle, or only speaking) reports a fault."""
        if gate:
            return
        quiet = [m for m, s in self.states().items() if s in ("idle", "speaking")]
        self.send(ev.Fault(_pick(quiet, pick), "injected"))  # type: ignore[arg-type]
        if tick:
            self.send(ev.Tick())

    @rule(text=st.sampled_from(STOP_PHRASES), gate=st.integers(0, 1))
    def stop_phrase(self, text: str, gate: int) -> None:
        """The model-free detector hears a stop phrase; it follows its utterance at once."""
        if gate:
            return
        uid = self.say(text)
        self.stop_uid = uid
        self.send(ev.StopHeard(uid, text))

    @precondition(lambda self: self.in_action())
    @rule(text=st.sampled_from(STOP_PHRASES), decision=st.sampled_from(OUTPUTS[:4]), ticks=st.integers(0, 2))
    def stop_phrase_while_acting(self, text: str, decision: str, ticks: int) -> None:
        """A stop phrase while a task runs (or waits for its retraction); the controller that hears
        the utterance then decides anything, often an [ACT] (a decoder that missed the stop):
        the arm stops at the next tick and nothing moves until a newer utterance's [ACT]."""
        uid = self.say(text)
        self.stop_uid = uid
        self.send(ev.StopHeard(uid, text))
        mark = len(self.log)
        self.send(ev.Tick())
        stopped = [c for c in self.log[-1][1] if isinstance(c, ev.Halt)]
        assert stopped and stopped[0].category <= 1, f"a stop phrase while acting gave {self.log[-1][1]}"
        turn = next((t for t in self.live_turns() if t.uid == uid), None)
        if turn is not None:
            self.send(ev.ModelOutput(turn.model, turn.turn, decision, True))
        for _ in range(1 + ticks):
            self.send(ev.Tick())
        moved = [c for _, cmds in self.log[mark:] for c in cmds
                 if isinstance(c, ev.StartActionLoop | ev.ExecuteChunk | ev.Retract)]
        assert not moved, f"after the stop phrase the robot moved: {moved}"

    @rule(gap=st.integers(0, 2), reset_between=st.booleans(), gate=st.integers(0, 2))
    def repeated_estop(self, gap: int, reset_between: bool, gate: int) -> None:
        """The e-stop pressed twice: in one tick (gap 0) or a few ticks apart, maybe reset between."""
        if gate:
            return
        self.send(ev.EStop())
        for _ in range(gap):
            self.send(ev.Tick())
        if reset_between:
            self.send(ev.EStopReset())
        self.send(ev.EStop())
        self.send(ev.Tick())

    @precondition(lambda self: self.in_action())
    @rule(before=st.integers(0, 3), after=st.integers(0, 3), late_chunk=st.booleans())
    def estop_then_reset_while_acting(self, before: int, after: int, late_chunk: bool) -> None:
        """E-stop while a task runs (or waits for its retraction), reset, ticks, then a new
        [ACT] with the other instruction: the reset restarts nothing, the new task is the one
        that runs, and the old loop's late chunk never moves the robot."""
        mover = next(m for m, s in self.states().items() if s in ("acting", "retracting"))
        old = self.owed.get(mover) or self.task.get(mover)
        stale = [r for r in self.live_requests() if r.model == mover]
        mark = len(self.log)
        self.send(ev.EStop())
        for _ in range(1 + before):
            self.send(ev.Tick())
        self.send(ev.EStopReset())
        for _ in range(1 + after):
            self.send(ev.Tick())
        if late_chunk and stale:
            self.send(ev.ChunkReady(stale[-1].model, stale[-1].epoch, stale[-1].index))
            self.send(ev.Tick())
        moved = [c for _, cmds in self.log[mark:] for c in cmds
                 if isinstance(c, ev.StartActionLoop | ev.ExecuteChunk | ev.Retract)]
        assert not moved, f"the e-stop and its reset moved the robot: {moved}"
        new = TASKS[1] if old == TASKS[0] else TASKS[0]
        uid = self.say(new)
        self.send(ev.Tick())
        turn = next((t for t in self.live_turns() if t.uid == uid), None)
        assert turn is not None, "after the reset the next utterance is heard"
        mark = len(self.log)
        self.send(ev.ModelOutput(turn.model, turn.turn, f"[ACT] Okay. [INST] {new}", True))
        self.send(ev.Tick())
        retract = [c for _, cmds in self.log[mark:] for c in cmds if isinstance(c, ev.Retract)]
        if retract:  # the arm moved before the e-stop: it comes back first, then the task starts
            early = [c for _, cmds in self.log[mark:] for c in cmds if isinstance(c, ev.StartActionLoop)]
            assert not early, f"[ACT] {new!r} started before its retraction ended: {early}"
            self.send(ev.RetractionDone(retract[-1].retraction))
            self.send(ev.Tick())
        loops = [c.instruction for _, cmds in self.log[mark:] for c in cmds if isinstance(c, ev.StartActionLoop)]
        assert loops == [new], f"after the reset, [ACT] {new!r} started {loops}"

    # -- direct checks (independent of the monitors) --------------------------
    @invariant()
    def exactly_one_active(self) -> None:
        roles = self.core.view()["roles"].values()
        assert sorted(roles) == ["active", "standby"]

    @invariant()
    def only_the_active_model_is_in_action(self) -> None:
        view = self.core.view()
        for model, state in view["states"].items():
            if state in ("acting", "retracting"):
                assert view["roles"][model] == "active"

    @invariant()
    def no_utterance_waits_past_its_bound(self) -> None:
        bound = next(i.within_ticks for i in self.spec.invariants if i.id == "input_decided")
        assert all(n < bound for uid, n in self.ticks_since.items() if uid not in self.decided)


# One bug per run: Hypothesis looks for further distinct bugs for 10 s of wall time after the
# first, so with several the report would depend on the machine's load; the first is not.
SETTINGS = settings(max_examples=EXAMPLES, stateful_step_count=STEPS, report_multiple_bugs=False)


@contextlib.contextmanager
def examples_independent_of_imported_modules() -> Iterator[None]:
    """Hypothesis draws the same examples however the test files were collected.

    Hypothesis (6.177 here) sometimes (p=0.05 per integer, float or string draw) draws a
    constant harvested from the source of every non-test module in ``sys.modules`` at draw
    time (``hypothesis.internal.conjecture.providers._get_local_constants``). Which modules
    are loaded depends on what pytest collected (tests/fsm imports vita_e.cli, checker,
    mutants, trace, server...), so with ``derandomize=True`` the same seed produced other
    examples: a planted fault caught with this file alone was missed with
    ``pytest tests/property tests/fsm``. Here the pool is empty while the suite runs (the
    fixed global constants stay), and its cache is cleared on the way in and out.
    """
    try:
        from hypothesis.internal.conjecture import providers
    except ImportError:  # pragma: no cover - a Hypothesis without this module has no such pool
        yield
        return
    original = getattr(providers, "_get_local_constants", None)
    if original is None:
        assert importlib.util.find_spec("hypothesis.internal.constants_ast") is None, (
            "Hypothesis changed how it draws constants of imported modules: make "
            "examples_independent_of_imported_modules empty that pool again")
        yield
        return
    empty = providers.Constants()
    providers.CONSTANTS_CACHE.cache.clear()
    providers._get_local_constants = lambda: empty
    try:
        yield
    finally:
        providers._get_local_constants = original
        providers.CONSTANTS_CACHE.cache.clear()


def test_core_interleavings() -> None:
    with examples_independent_of_imported_modules():
        run_state_machine_as_test(CoreInterleavings, settings=SETTINGS)


@pytest.mark.parametrize(("decision", "chunk"), DEPLOYED, ids=[f"decision{d}-chunk{c}" for d, c in DEPLOYED])
def test_core_interleavings_at_every_deadline_a_deployment_may_set(decision: int, chunk: int) -> None:
    """The same rules and checks with the deadlines a deployment may choose (the real clock
    deploys the widest): the bounds that follow a deadline, the slow warnings and the deadline
    faults move with it."""
    deployed = type("DeployedInterleavings", (CoreInterleavings,),
                    {"spec": SPEC.with_deadlines(decision, chunk)})
    with examples_independent_of_imported_modules():
        run_state_machine_as_test(deployed, settings=settings(SETTINGS, max_examples=DEPLOYED_EXAMPLES))


def test_the_deployed_runs_change_the_deadlines_the_core_keeps() -> None:
    """The deployed spec reaches the core: a turn with no output is declared hung at its
    deployment's decision deadline, not at the spec's own."""
    for decision, _ in DEPLOYED[:: len(DEPLOYED) - 1]:
        core = Core(SPEC.with_deadlines(decision, None))
        core.handle(ev.Utterance(1, "what do you see?"))
        ticks = 0
        while not any(isinstance(c, ev.FaultRecorded) for c in core.handle(ev.Tick())):
            ticks += 1
            assert ticks < 50
        assert ticks + 1 == decision


def test_runs_are_longer_than_every_bound() -> None:
    for spec in [SPEC] + [SPEC.with_deadlines(d, c) for d, c in DEPLOYED]:
        assert largest_bound(spec) + SETUP_STEPS < STEPS, (STEPS, largest_bound(spec))


def test_examples_do_not_depend_on_what_else_is_imported(tmp_path, monkeypatch) -> None:
    """A module imported between two runs (as collecting other test files does) leaves the
    derandomized examples as they were."""

    def draws() -> list[tuple[str, int]]:
        seen: list[tuple[str, int]] = []

        @settings(derandomize=True, database=None, max_examples=300, phases=[Phase.generate])
        @given(st.text(max_size=20), st.integers(0, 10**6))
        def probe(text: str, number: int) -> None:
            seen.append((text, number))

        with examples_independent_of_imported_modules():
            probe()
        return seen

    before = draws()
    (tmp_path / "vita_probe_constants.py").write_text(
        'WORDS = ("zqx-unusual-constant", "another constant", "[ACT] x")\nNUMBERS = (918273, 4242, 77)\n')
    monkeypatch.syspath_prepend(str(tmp_path))
    importlib.import_module("vita_probe_constants")
    assert draws() == before
