"""The abstract world around the core: what may happen next, given what the core commanded.

Used by the exhaustive checker (it enumerates every enabled event) and by the
Hypothesis suite (it lets Hypothesis pick among them). Models are scripted:
their outputs and latencies are free choices within the spec's bounds; the
robot and the speech channel report completion whenever they like.

Bounds (stated, so the exhaustive result says what it covers):

* a controller turn that the core cancelled never delivers: the core drops such
  output by its turn before any reaction sees it, so it cannot change the spec's
  behaviour (the Hypothesis suite does deliver late output, to test that drop);
* an action worker keeps at most ``late_outputs`` chunk requests outstanding
  (the newest, plus older ones that may still arrive late after a cancel), and
  delivers in order: once a newer result arrives, older ones cannot; a result
  comes within ``result_lifetime`` ticks of its request (the spec's chunk
  deadline: a worker slower than that is declared hung) or never;
* each outstanding chunk request is answered by a chunk or by ``[END]`` (the
  progress check of the same loop iteration);
* at most ``events_per_tick`` events arrive between two ticks. Several arrive in
  one tick only if all of them contend for it (``contending``: controller
  output, chunk, [END], retraction done, fault, e-stop, reset) -- that is what
  the spec's priorities decide; an utterance, a speech end or a chunk-executed
  report arrives alone (routing and bookkeeping come last in a tick anyway).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from vita_e.fsm import events as ev
from vita_e.policy.control_language import render

# One representative output per kind of controller behaviour.
OUTPUT_CHOICES: tuple[str, ...] = (
    render("respond", "I see a can."),
    render("act", "Okay.", "pick up the can"),
    render("halt", "Stopping."),
    render("end", "Done."),
    render("ignore"),
)

# Parser-level variants (malformed output, [ACT] without [INST]); the parser maps
# them onto the decisions above, which the property suite checks.
MALFORMED_CHOICES: tuple[str, ...] = ("garbled output", "[ACT] Okay.")


def representative_outputs(spec: Any, choices: tuple[str, ...] = OUTPUT_CHOICES) -> tuple[str, ...]:
    """One output per class of decisions the spec treats alike.

    Two decisions are alike when every reaction lists both or neither; the core
    then handles them identically, so exploring one of them is enough.
    """
    from vita_e.policy.control_language import parse

    seen: set[frozenset[str]] = set()
    out = []
    for text in choices:
        decision = parse(text, spec.control_language.token_map()).decision
        kinds = {f"decision.{decision}"}
        if decision == "act":
            out.append(text)  # [ACT] also depends on its instruction
            continue
        signature = frozenset(r.id for r in spec.reactions if kinds & set(r.event))
        if signature not in seen:
            seen.add(signature)
            out.append(text)
    return tuple(out)


@dataclass(frozen=True, slots=True)
class EnvBounds:
    late_outputs: int = 2
    events_per_tick: int = 2
    result_lifetime: int | None = None  # ticks a chunk request can be answered (None: the spec's chunk deadline)
    contending: tuple[type, ...] = (ev.ModelOutput, ev.Fault, ev.EStop, ev.EStopReset, ev.TaskComplete,
                                    ev.ChunkReady, ev.RetractionDone)
    faults: bool = True
    outputs: tuple[str, ...] | None = None  # None: representative_outputs(spec)


def _delivered(items: tuple[Any, ...], model: str, epoch: int, index: int | None) -> tuple[Any, ...]:
    """Remove the answered request and every older one of the same worker (in-order delivery)."""
    mine = [x for x in items if x[0] == model]
    hit = next((k for k, x in enumerate(mine) if x[1] == epoch and (index is None or x[2] == index)), None)
    if hit is None:
        return items
    gone = set(mine[: hit + 1])
    return tuple(x for x in items if x not in gone)


def _push(items: tuple[Any, ...], item: Any, model: str, keep: int) -> tuple[Any, ...]:
    mine = [x for x in items if x[0] == model]
    others = [x for x in items if x[0] != model]
    mine = [*mine, item][-keep:]
    return tuple(sorted(others + mine, key=lambda x: x[1:]))  # by id, never by model name


@dataclass(frozen=True, slots=True)
class World:
    """What the scripted models, robot and speech channel may still deliver."""

    outs: tuple[tuple[str, int], ...] = ()  # (model, turn)
    chunks: tuple[tuple[str, int, int, int], ...] = ()  # (model, epoch, index, ticks since requested)
    execs: tuple[tuple[str, int, int], ...] = ()  # executing chunk
    speech: tuple[int, ...] = ()
    retractions: tuple[int, ...] = ()
    since_tick: int = 0
    contended: bool = False  # the event since the last tick may be joined by a contending one

    def after(self, event: Any, commands: list[Any], bounds: EnvBounds) -> World:
        outs, chunks, execs, speech, retractions = (self.outs, self.chunks, self.execs, self.speech,
                                                    self.retractions)
        if isinstance(event, ev.Tick):
            since, contended = 0, False
            # a worker answers every request within the chunk deadline or not at all (the core
            # declares it hung at the deadline), so an old request stops being deliverable then
            chunks = tuple((m, e, i, a + 1) for m, e, i, a in chunks if a + 1 < bounds.result_lifetime)
        else:
            since = self.since_tick + 1
            contended = isinstance(event, bounds.contending) and (since == 1 or self.contended)
            if isinstance(event, ev.ModelOutput):
                outs = tuple(x for x in outs if x != (event.model, event.turn))
            elif isinstance(event, ev.ChunkReady | ev.TaskComplete):
                chunks = _delivered(chunks, event.model, event.epoch, getattr(event, "index", None))
            elif isinstance(event, ev.ChunkExecuted):
                execs = ()
            elif isinstance(event, ev.SpeechFinished):
                speech = tuple(x for x in speech if x != event.stream)
            elif isinstance(event, ev.RetractionDone):
                retractions = ()
        keep = bounds.late_outputs
        for c in commands:
            if isinstance(c, ev.StartInference):
                outs = _push(outs, (c.model, c.turn), c.model, 1)
            elif isinstance(c, ev.CancelInference):
                outs = tuple(x for x in outs if x != (c.model, c.turn))
            elif isinstance(c, ev.RequestChunk):
                chunks = _push(chunks, (c.model, c.epoch, c.index, 0), c.model, keep)
            elif isinstance(c, ev.ExecuteChunk):
                execs = ((c.model, c.epoch, c.index),)
            elif isinstance(c, ev.Halt):
                execs, retractions = (), ()
            elif isinstance(c, ev.Retract):
                execs, retractions = (), (c.retraction,)
            elif isinstance(c, ev.Speak):
                speech = (*speech, c.stream)
            elif isinstance(c, ev.StopSpeech):
                speech = tuple(x for x in speech if x != c.stream)
        return World(outs, chunks, execs, speech, retractions, since, contended)

    def enabled(self, view: dict[str, Any], new_uid: int, bounds: EnvBounds) -> Iterator[Any]:
        """Every event that may happen next."""
        yield ev.Tick()
        if self.since_tick >= bounds.events_per_tick:
            return
        if self.since_tick:
            if self.contended:
                yield from (e for e in self._enabled(view, new_uid, bounds) if isinstance(e, bounds.contending))
            return
        yield from self._enabled(view, new_uid, bounds)

    def _enabled(self, view: dict[str, Any], new_uid: int, bounds: EnvBounds) -> Iterator[Any]:
        if not self.since_tick:
            yield ev.Utterance(new_uid, "user")
        for model, turn in self.outs:
            for text in bounds.outputs:
                yield ev.ModelOutput(model, turn, text, True)  # type: ignore[arg-type]
        for model, epoch, index, _ in self.chunks:
            yield ev.ChunkReady(model, epoch, index)  # type: ignore[arg-type]
            yield ev.TaskComplete(model, epoch, "Done.")  # type: ignore[arg-type]
        for model, epoch, index in self.execs:
            yield ev.ChunkExecuted(model, epoch, index)  # type: ignore[arg-type]
        for stream in self.speech:
            yield ev.SpeechFinished(stream)
        for retraction in self.retractions:
            yield ev.RetractionDone(retraction)
        yield ev.EStop() if not view["estop_latched"] else ev.EStopReset()
        if not view["estop_latched"]:
            yield ev.EStopReset()  # a reset button can be pressed at any time
        if bounds.faults:
            for name, state in view["states"].items():
                if state in ("thinking", "acting", "retracting"):
                    yield ev.Fault(name, "worker raised")  # type: ignore[arg-type]
            if view["robot"] != "still":
                yield ev.Fault(None, "robot fault")

    def snapshot(self) -> tuple[Any, ...]:
        return (self.outs, self.chunks, self.execs, self.speech, self.retractions, self.since_tick, self.contended)

    @classmethod
    def from_snapshot(cls, snap: tuple[Any, ...]) -> World:
        return cls(*snap)
