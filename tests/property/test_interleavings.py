"""Hypothesis drives the real core through random interleavings; the spec's monitors judge each step.

The world around the core is scripted (fakes named as such): Hypothesis picks
the user's utterances, each model's output (valid, malformed or arbitrary
text, streamed in random pieces) and its latency, late output of cancelled
turns and loops, chunk and speech completions, e-stops and faults.
Every step must satisfy every invariant of the spec; on top, a few direct
checks that do not depend on the monitors.
"""

from __future__ import annotations

from hypothesis import settings
from hypothesis import strategies as st
from hypothesis.stateful import RuleBasedStateMachine, initialize, invariant, precondition, rule

from vita_e.fsm import events as ev
from vita_e.fsm.core import Core
from vita_e.fsm.monitors import Monitor
from vita_e.fsm.spec import load_spec

SPEC = load_spec()
# more steps than the largest tick bound (5) plus the longest setup (act, retract, act)
STEPS = 80

UTTERANCES = ["what do you see?", "pick up the can", "actually, put the toy in the basket instead",
              "stop!", "(background chatter)", "tell me a story", "forget that, pick up the toy"]
OUTPUTS = [
    "[RES] I see a can, a toy and a basket.",
    "[ACT] Okay, I'll pick up the can. [INST] pick up the can",
    "[ACT] Sure, switching. [INST] put the toy in the basket",
    "[HALT] Stopping now.",
    "[END] The task is done.",
    "[IGN]",
    "[ACT] Okay.",  # no instruction: spoken, no motion
    "[INST] x",  # malformed
    "",  # empty
    "um [RES] well",
]
output_text = st.one_of(st.sampled_from(OUTPUTS), st.text(max_size=40))


class CoreInterleavings(RuleBasedStateMachine):
    @initialize()
    def start(self) -> None:
        self.core = Core(SPEC)
        self.monitor = Monitor(SPEC)
        self.uid = 0
        self.turns: list[ev.StartInference] = []  # every turn ever started (live or cancelled)
        self.requests: list[ev.RequestChunk] = []  # every chunk request ever made
        self.executing: list[ev.ExecuteChunk] = []
        self.streams: list[int] = []
        self.retractions: list[int] = []
        self.pending_text: dict[int, str] = {}  # turn -> rest of a streamed output
        self.heard: set[int] = set()
        self.decided: set[int] = set()
        self.ticks_since: dict[int, int] = {}

    # -- the step ---------------------------------------------------------
    def send(self, event: ev.Event) -> list[ev.Command]:
        commands = self.core.handle(event)
        violations = self.monitor.step(event, commands, self.core.view())
        assert not violations, violations
        for c in commands:
            if isinstance(c, ev.StartInference):
                self.turns.append(c)
            elif isinstance(c, ev.RequestChunk):
                self.requests.append(c)
            elif isinstance(c, ev.ExecuteChunk):
                self.executing = [c]
            elif isinstance(c, ev.Speak):
                self.streams.append(c.stream)
            elif isinstance(c, ev.Retract):
                self.retractions.append(c.retraction)
            elif isinstance(c, ev.Decided):
                self.decided.add(c.uid)
        if isinstance(event, ev.Tick):
            for uid in self.heard - self.decided:
                self.ticks_since[uid] = self.ticks_since.get(uid, 0) + 1
        return commands

    # -- rules --------------------------------------------------------------
    # Rare events (e-stop, faults) share one rule, so that most runs get far enough
    # to act, switch, retract and stop before something resets them.
    def live_turns(self) -> list[ev.StartInference]:
        return [t for t in self.turns if self.core.slots[t.model].turn == t.turn]

    def live_requests(self) -> list[ev.RequestChunk]:
        return [r for r in self.requests if self.core.slots[r.model].epoch == r.epoch]

    @rule()
    def tick(self) -> None:
        self.send(ev.Tick())

    @rule(text=st.sampled_from(["pick up the can", "put the toy in the basket"]),
          early=st.booleans())
    def request_action(self, text: str, early: bool) -> None:
        """A user asks for an action and the model that hears it decides [ACT] (often a switch)."""
        self.uid += 1
        self.heard.add(self.uid)
        self.send(ev.Utterance(self.uid, text))
        self.send(ev.Tick())
        live = [t for t in self.live_turns() if t.uid == self.uid]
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
        self.uid += 1
        self.heard.add(self.uid)
        self.send(ev.Utterance(self.uid, text))

    @precondition(lambda self: self.live_turns())
    @rule(data=st.data(), text=st.sampled_from(OUTPUTS[:6]))
    def decide(self, data: st.DataObject, text: str) -> None:
        turn = data.draw(st.sampled_from(self.live_turns()), label="turn")
        self.send(ev.ModelOutput(turn.model, turn.turn, self.pending_text.pop(turn.turn, "") + text, True))

    @precondition(lambda self: self.turns)
    @rule(data=st.data(), text=output_text, pieces=st.integers(1, 6), late=st.booleans())
    def stream_output(self, data: st.DataObject, text: str, pieces: int, late: bool) -> None:
        live = self.live_turns()
        pool = live if (live and not late) else self.turns
        turn = data.draw(st.sampled_from(pool), label="turn")
        rest = self.pending_text.pop(turn.turn, text)
        if pieces == 1 or len(rest) < 2:
            self.send(ev.ModelOutput(turn.model, turn.turn, rest, True))
            return
        cut = data.draw(st.integers(1, len(rest) - 1), label="cut")
        self.send(ev.ModelOutput(turn.model, turn.turn, rest[:cut], False))
        self.pending_text[turn.turn] = rest[cut:]

    @precondition(lambda self: self.live_requests())
    @rule(data=st.data(), end=st.sampled_from([False, False, False, True]))
    def action_output(self, data: st.DataObject, end: bool) -> None:
        req = data.draw(st.sampled_from(self.live_requests()), label="request")
        if end:
            self.send(ev.TaskComplete(req.model, req.epoch, "Done."))
        else:
            self.send(ev.ChunkReady(req.model, req.epoch, req.index))

    @precondition(lambda self: len(self.requests) > len(self.live_requests()))
    @rule(data=st.data(), end=st.booleans())
    def late_action_output(self, data: st.DataObject, end: bool) -> None:
        """A cancelled loop's result arrives anyway (often while the same model acts again)."""
        live = self.live_requests()
        req = data.draw(st.sampled_from([r for r in self.requests if r not in live]), label="request")
        if end:
            self.send(ev.TaskComplete(req.model, req.epoch, "Done."))
        else:
            self.send(ev.ChunkReady(req.model, req.epoch, req.index))

    @precondition(lambda self: self.executing)
    @rule()
    def chunk_executed(self) -> None:
        c = self.executing.pop()
        self.send(ev.ChunkExecuted(c.model, c.epoch, c.index))

    @precondition(lambda self: self.streams)
    @rule(data=st.data())
    def speech_finished(self, data: st.DataObject) -> None:
        self.send(ev.SpeechFinished(data.draw(st.sampled_from(self.streams), label="stream")))

    @precondition(lambda self: self.retractions)
    @rule(data=st.data())
    def retraction_done(self, data: st.DataObject) -> None:
        latest = st.just(self.retractions[-1])
        self.send(ev.RetractionDone(data.draw(st.one_of(latest, st.sampled_from(self.retractions)),
                                              label="retraction")))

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

    # -- direct checks (independent of the monitors) --------------------------
    @invariant()
    def exactly_one_active(self) -> None:
        roles = [s.role for s in self.core.slots.values()]
        assert sorted(roles) == ["active", "standby"]

    @invariant()
    def only_the_active_model_is_in_action(self) -> None:
        for s in self.core.slots.values():
            if s.state in ("acting", "retracting"):
                assert s.role == "active"

    @invariant()
    def no_utterance_waits_past_its_bound(self) -> None:
        bound = next(i.within_ticks for i in SPEC.invariants if i.id == "input_decided")
        assert all(n < bound for uid, n in self.ticks_since.items() if uid not in self.decided)


CoreInterleavings.TestCase.settings = settings(max_examples=500, stateful_step_count=STEPS)
TestCoreInterleavings = CoreInterleavings.TestCase
