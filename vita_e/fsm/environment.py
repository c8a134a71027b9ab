"""The abstract world around the core: what may happen next, given what the core commanded.

Used by the exhaustive checker (it enumerates every enabled event) and by the
Hypothesis suite (it lets Hypothesis pick among them). Models are scripted:
their outputs and latencies are free choices within the spec's bounds; the
robot and the speech channel report completion whenever they like, and may
report again what is already over.

What the world does (stated, so the exhaustive result says what it covers;
``docs/verification.md`` has the table of what it leaves out):

* a controller turn delivers one of ``outputs``, whole or in two pieces
  (``split_outputs``), at any tick before its deadline or never. There are two
  [ACT] instructions, and an [ACT] asks for the one the previous [ACT] did not
  (``alternate_tasks``): every two tasks in a row differ, so a task started
  with a stale or foreign instruction shows, at half the cost of both every time;
* a turn that was cancelled, superseded or has already finished may still
  deliver one more whole output (late, or a second one) until ``late_lifetime``
  ticks have passed (``late_turn_outputs``); output may also carry the turn of
  the other model (``wrong_turn``);
* an action worker keeps at most ``late_outputs`` chunk requests outstanding
  (the newest, plus older ones that may still arrive late after a cancel), and
  delivers in order: once a newer result arrives, older ones cannot; a result
  comes within ``result_lifetime`` ticks of its request (the spec's chunk
  deadline: a worker slower than that is declared hung) or never; each
  outstanding request is answered by a chunk or by ``[END]``;
* a speech stream, a retraction or an executed chunk may be reported over once
  more after it ended, was cut or was replaced, until ``stale_lifetime`` ticks
  have passed (``stale_reports``);
* the e-stop and its reset may be pressed at any time, also again; any model
  may fault whatever its state, and a moving robot may fault (``faults``);
* at most ``events_per_tick`` events arrive between two ticks. Several arrive in
  one tick only if all of them contend for it (``contending``: controller
  output, an utterance, a chunk, [END], retraction done, fault, e-stop, reset)
  -- that is what the spec's priorities decide; a speech end or a
  chunk-executed report arrives alone (bookkeeping comes last in a tick anyway).

Partial-order reduction: between two ticks the core only queues what arrives
(and parses controller output), and applies the queue at the tick by priority,
then by arrival. Two arrivals commute when no reaction of one shares a priority
class with a reaction of the other (so arrival order never decides between
them), unless a guard or the arrival itself reads the order (the reset after an
e-stop; a speech end against output that starts speech). Of the orders of such
a pair only one is explored (:class:`Independence`): the one in the order of
``EVENT_ORDER``. Every sequence of arrivals has one such order, so this loses
no state reached at a tick.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, replace
from typing import Any

from vita_e.fsm import events as ev
from vita_e.fsm.control_language import render

# One representative output per kind of controller behaviour; two [ACT]s with different
# instructions, so that a task started with the wrong instruction can be seen.
OUTPUT_CHOICES: tuple[str, ...] = (
    render("respond", "I see a can."),
    render("act", "Okay.", "pick up the can"),
    render("act", "Okay.", "put the toy in the basket"),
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
    from vita_e.fsm.control_language import parse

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


def split_point(text: str) -> int | None:
    """Where an output is cut in two: after ``[INST]`` (speech known, instruction not yet), else
    after the control token (decision known, speech not yet); None if nothing follows it."""
    inst = text.find("[INST]")
    cut = inst + len("[INST]") if inst >= 0 else text.find("]") + 1
    return cut if 0 < cut < len(text) else None


# The order in which commuting arrivals of one tick are explored (partial-order reduction).
EVENT_ORDER: tuple[str, ...] = ("estop", "estop_reset", "robot_fault", "fault", "utterance", "decision",
                                "task_complete", "chunk_ready", "retraction_done", "chunk_executed",
                                "speech_finished")


def arrival_kind(event: Any) -> str:
    """The reaction event kind an arrival is queued as (``decision`` for any controller output)."""
    if isinstance(event, ev.ModelOutput):
        return "decision"
    if isinstance(event, ev.Fault):
        return "fault" if event.model is not None else "robot_fault"
    return str(event.kind)


class Independence:
    """Which kinds of arrivals commute between two ticks, read off the spec's reactions."""

    # arrival-order dependence that the priority classes do not show
    ORDERED = (frozenset({"estop", "estop_reset"}),  # guard reset_after_estop compares arrivals
               frozenset({"decision", "speech_finished"}))  # output may start the speech that ended

    def __init__(self, spec: Any) -> None:
        classes: dict[str, set[str]] = {k: set() for k in EVENT_ORDER}
        for r in spec.reactions:
            for kind in r.event:
                # a stop phrase comes with its utterance (World.after): the pair is one arrival
                classes["decision" if kind.startswith("decision.") else "utterance" if kind == "stop_heard"
                        else kind if kind in classes else "fault"].add(r.pattern)
        self.classes = {k: frozenset(v) for k, v in classes.items()}

    def independent(self, a: str, b: str) -> bool:
        return a != b and not (self.classes[a] & self.classes[b]) and frozenset({a, b}) not in self.ORDERED

    def explores(self, previous: str | None, event: Any) -> bool:
        """Explore ``event`` right after an arrival of kind ``previous`` in the same tick?"""
        if previous is None:
            return True
        kind = arrival_kind(event)
        return not (self.independent(previous, kind) and EVENT_ORDER.index(kind) < EVENT_ORDER.index(previous))


# What may arrive in the same tick as something else (the spec's priorities decide between them).
CONTENDING: tuple[type, ...] = (ev.ModelOutput, ev.Fault, ev.EStop, ev.EStopReset, ev.TaskComplete, ev.ChunkReady,
                                ev.RetractionDone)


@dataclass(frozen=True, slots=True)
class EnvBounds:
    """The bounds of a world. The defaults are the base world (``WORLDS["base"]``)."""

    late_outputs: int = 2  # chunk requests outstanding per action worker
    events_per_tick: int = 2
    result_lifetime: int | None = None  # ticks a chunk request can be answered (None: the spec's chunk deadline)
    contending: tuple[type, ...] = CONTENDING
    faults: bool = True
    outputs: tuple[str, ...] | None = None  # None: representative_outputs(spec)
    split_outputs: bool = False  # an output may come in two pieces
    late_turn_outputs: bool = False  # a cancelled or finished turn may deliver once more
    late_lifetime: int = 1  # ticks after its cancel or end that such an output can still arrive
    wrong_turn: bool = False  # an output may carry the turn of the other model
    stale_reports: bool = False  # ended streams, retractions and chunks may be reported again
    stale_lifetime: int = 1  # ticks after its end that such a report can still arrive
    alternate_tasks: bool = True  # an [ACT] asks for another task than the previous [ACT]
    repeated_estops: bool = True  # the e-stop may be pressed again while it is latched
    idle_faults: bool = False  # an idle or speaking model may fault (not only a busy one)
    stop_phrases: bool = True  # the stop detector may hear a stop phrase in any utterance
    reduce_order: bool = True  # partial-order reduction of commuting arrivals (see Independence)

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for name in self.__slots__:
            value = getattr(self, name)
            out[name] = ([c.kind for c in value] if name == "contending"
                         else list(value) if isinstance(value, tuple) else value)
        return out


_BASE = EnvBounds()
# The worlds `vita-e verify` explores, each exhaustively. The base world's controllers answer
# whole and on time or never, with two tasks; the others each add a way the world misbehaves.
# `product` has all of them at once: too large to explore, it is what the property suite walks.
WORLDS: dict[str, EnvBounds] = {
    "base": _BASE,
    "faults": replace(_BASE, idle_faults=True, stale_reports=True),  # any model faults; stale reports
    "turns": replace(_BASE, late_turn_outputs=True, wrong_turn=True),  # late, second, wrong-turn output
    "streaming": replace(_BASE, split_outputs=True),  # output in two pieces
    "same-tick": replace(_BASE, contending=(*CONTENDING, ev.Utterance)),  # utterances contend too
    "base-3": replace(_BASE, events_per_tick=3),  # three contending arrivals a tick
    "product": replace(_BASE, idle_faults=True, stale_reports=True, late_turn_outputs=True, wrong_turn=True,
                       split_outputs=True, contending=(*CONTENDING, ev.Utterance), events_per_tick=3),
}
DEFAULT_WORLDS: tuple[str, ...] = ("base",)
DEEP_WORLDS: tuple[str, ...] = ("base", "faults", "turns", "streaming", "same-tick", "base-3")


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


def _aged(items: tuple[Any, ...], lifetime: int) -> tuple[Any, ...]:
    """Items whose last field is their age, one tick older; those past ``lifetime`` are gone."""
    return tuple((*x[:-1], x[-1] + 1) for x in items if x[-1] + 1 <= lifetime)


@dataclass(frozen=True, slots=True)
class World:
    """What the scripted models, robot and speech channel may still deliver."""

    outs: tuple[tuple[ev.ModelName, int, str | None], ...] = ()  # (model, turn, rest of a split output or None)
    late: tuple[tuple[ev.ModelName, int, int], ...] = ()  # (model, turn, ticks since it ended): one more output
    chunks: tuple[tuple[ev.ModelName, int, int, int], ...] = ()  # (model, epoch, index, ticks since requested)
    execs: tuple[tuple[ev.ModelName, int, int], ...] = ()  # executing chunk
    speech: tuple[int, ...] = ()
    retractions: tuple[int, ...] = ()
    stale: tuple[tuple[Any, ...], ...] = ()  # (report event, ticks since what it reports ended)
    last_instruction: str | None = None  # of the latest [ACT] delivered (alternate_tasks)
    since_tick: int = 0
    contended: bool = False  # the event since the last tick may be joined by a contending one
    previous: str | None = None  # arrival kind of the latest event since the last tick
    heard: Any = None  # the utterance that arrived last, if nothing else has since: its stop may follow

    def after(self, event: Any, commands: list[Any], bounds: EnvBounds) -> World:
        outs, late, chunks, execs = self.outs, self.late, self.chunks, self.execs
        speech, retractions, stale = self.speech, self.retractions, self.stale
        last_instruction = self.last_instruction
        ended: list[Any] = []  # reports that may still come once more
        previous = None
        heard = event.uid if isinstance(event, ev.Utterance) else None
        if isinstance(event, ev.StopHeard):
            # the detector's verdict comes with its utterance: it takes no arrival of its own
            return replace(self, heard=None)
        if isinstance(event, ev.Tick):
            since, contended = 0, False
            # a worker answers every request within the chunk deadline or not at all (the core
            # declares it hung at the deadline), so an old request stops being deliverable then
            lifetime = bounds.result_lifetime
            assert lifetime is not None  # the Explorer sets it from the spec
            chunks = tuple((m, e, i, a + 1) for m, e, i, a in chunks if a + 1 < lifetime)
            late = _aged(late, bounds.late_lifetime)
            stale = _aged(stale, bounds.stale_lifetime)
        else:
            since = self.since_tick + 1
            contended = isinstance(event, bounds.contending) and (since == 1 or self.contended)
            previous = arrival_kind(event)
            if isinstance(event, ev.ModelOutput):
                whole = event.text
                live = next((x for x in outs if x[:2] == (event.model, event.turn)), None)
                if live is not None:
                    outs = tuple(x for x in outs if x is not live)
                    if event.final:
                        late = self._ended(late, event.model, event.turn, bounds)
                    else:  # the first piece went; the choice fixes the rest
                        whole = self._whole(event.text, bounds)
                        outs = (*outs, (event.model, event.turn, whole[len(event.text):]))
                else:
                    late = tuple(x for x in late if x[:2] != (event.model, event.turn))
                if live is None or live[2] is None:  # a new output (not the rest of one): its task
                    last_instruction = instruction_of(whole) or last_instruction
            elif isinstance(event, ev.ChunkReady | ev.TaskComplete):
                chunks = _delivered(chunks, event.model, event.epoch, getattr(event, "index", None))
            elif isinstance(event, ev.ChunkExecuted) and (event.model, event.epoch, event.index) in execs:
                execs = ()
                ended.append(event)  # reported: it may be reported once more
            elif isinstance(event, ev.SpeechFinished) and event.stream in speech:
                speech = tuple(x for x in speech if x != event.stream)
                ended.append(event)
            elif isinstance(event, ev.RetractionDone) and event.retraction in retractions:
                retractions = ()
                ended.append(event)
            stale = tuple(x for x in stale if x[0] != event)  # reported once more: it is over
        keep = bounds.late_outputs
        for c in commands:
            if isinstance(c, ev.StartInference):
                outs = tuple(x for x in outs if x[0] != c.model) + ((c.model, c.turn, None),)
            elif isinstance(c, ev.CancelInference):
                if any(x[:2] == (c.model, c.turn) for x in outs):
                    outs = tuple(x for x in outs if x[:2] != (c.model, c.turn))
                    late = self._ended(late, c.model, c.turn, bounds)
            elif isinstance(c, ev.RequestChunk):
                chunks = _push(chunks, (c.model, c.epoch, c.index, 0), c.model, keep)
            elif isinstance(c, ev.ExecuteChunk):
                ended += [ev.ChunkExecuted(*x) for x in execs]
                execs = ((c.model, c.epoch, c.index),)
            elif isinstance(c, ev.Halt):
                ended += [ev.ChunkExecuted(*x) for x in execs] + [ev.RetractionDone(r) for r in retractions]
                execs, retractions = (), ()
            elif isinstance(c, ev.Retract):
                ended += [ev.ChunkExecuted(*x) for x in execs] + [ev.RetractionDone(r) for r in retractions]
                execs, retractions = (), (c.retraction,)
            elif isinstance(c, ev.Speak):
                speech = (*speech, c.stream)
            elif isinstance(c, ev.StopSpeech) and c.stream in speech:
                speech = tuple(x for x in speech if x != c.stream)
                ended.append(ev.SpeechFinished(c.stream))
        if bounds.stale_reports and ended:
            kinds = {type(e) for e in ended}
            stale = tuple(x for x in stale if type(x[0]) not in kinds) + tuple((e, 0) for e in ended[-1:])
            for cls in kinds - {type(ended[-1])}:  # the newest of each kind
                stale += ((next(e for e in reversed(ended) if type(e) is cls), 0),)
            stale = tuple(sorted(stale, key=lambda x: (x[0].kind, x[1])))
        return World(outs, late, chunks, execs, speech, retractions, stale, last_instruction, since, contended,
                     previous, heard)

    def choices(self, bounds: EnvBounds) -> tuple[str, ...]:
        """The outputs a controller may give now: with ``alternate_tasks``, one [ACT], for another
        task than the previous [ACT] (the first [ACT] of ``outputs`` when that is unknown)."""
        outputs = bounds.outputs or ()
        if not bounds.alternate_tasks:
            return outputs
        acts = [t for t in outputs if instruction_of(t)]
        chosen = next((t for t in acts if instruction_of(t) != self.last_instruction), acts[0] if acts else None)
        return tuple(t for t in outputs if not instruction_of(t) or t == chosen)

    def _whole(self, first_piece: str, bounds: EnvBounds) -> str:
        """The output whose first piece this is, among the choices of now."""
        for text in self.choices(bounds):
            cut = split_point(text)
            if cut is not None and text[:cut] == first_piece:
                return text
        raise ValueError(f"not the first piece of an output choice: {first_piece!r}")

    @staticmethod
    def _ended(late: tuple[Any, ...], model: str, turn: int, bounds: EnvBounds) -> tuple[Any, ...]:
        """A turn ended (cancelled, or its output finished): it may deliver once more."""
        if not bounds.late_turn_outputs:
            return late
        return tuple(x for x in late if x[0] != model) + ((model, turn, 0),)

    def enabled(self, view: ev.View, new_uid: int, bounds: EnvBounds,
                independence: Independence | None = None) -> Iterator[Any]:
        """Every event that may happen next (of commuting arrivals, one order: ``independence``)."""
        yield ev.Tick()
        if bounds.stop_phrases and self.heard is not None:
            yield ev.StopHeard(self.heard, "stop")  # right after its utterance, or not at all
        if self.since_tick >= bounds.events_per_tick:
            return
        if self.since_tick:
            if self.contended:
                for e in self._enabled(view, new_uid, bounds):
                    if isinstance(e, bounds.contending) and (
                            independence is None or independence.explores(self.previous, e)):
                        yield e
            return
        yield from self._enabled(view, new_uid, bounds)

    def _enabled(self, view: ev.View, new_uid: int, bounds: EnvBounds) -> Iterator[Any]:
        outputs = self.choices(bounds)
        yield ev.Utterance(new_uid, "user")
        for model, turn, rest in self.outs:
            if rest is not None:
                yield ev.ModelOutput(model, turn, rest, True)
                continue
            for text in outputs:
                yield ev.ModelOutput(model, turn, text, True)
                cut = split_point(text) if bounds.split_outputs else None
                if cut is not None:
                    yield ev.ModelOutput(model, turn, text[:cut], False)
            if bounds.wrong_turn and outputs:
                yield ev.ModelOutput(ev.other_model(model), turn, _wrong_turn_output(outputs), True)
        for model, turn, _ in self.late:
            for text in outputs:
                yield ev.ModelOutput(model, turn, text, True)
        for model, epoch, index, _ in self.chunks:
            yield ev.ChunkReady(model, epoch, index)
            yield ev.TaskComplete(model, epoch, "Done.")
        for model, epoch, index in self.execs:
            yield ev.ChunkExecuted(model, epoch, index)
        for stream in self.speech:
            yield ev.SpeechFinished(stream)
        for retraction in self.retractions:
            yield ev.RetractionDone(retraction)
        for report, _ in self.stale:
            yield report
        if bounds.repeated_estops or not view["estop_latched"]:
            yield ev.EStop()  # pressed at any time, also again
        yield ev.EStopReset()  # a reset button can be pressed at any time
        if bounds.faults:
            for name, state in view["states"].items():
                if bounds.idle_faults or state in ("thinking", "acting", "retracting"):
                    yield ev.Fault(name, "worker raised")
            if view["robot"] != "still":
                yield ev.Fault(None, "robot fault")

    def snapshot(self) -> tuple[Any, ...]:
        return (self.outs, self.late, self.chunks, self.execs, self.speech, self.retractions, self.stale,
                self.last_instruction, self.since_tick, self.contended, self.previous, self.heard)

    @classmethod
    def from_snapshot(cls, snap: tuple[Any, ...]) -> World:
        return cls(*snap)


def instruction_of(text: str) -> str | None:
    """The instruction of an [ACT] output (None for any other output)."""
    _, sep, instruction = text.partition("[INST]")
    return instruction.strip() or None if sep else None


def _wrong_turn_output(outputs: tuple[str, ...]) -> str:
    """The output sent under the other model's turn: an [ACT] (a task nobody asked it for)."""
    return next((t for t in reversed(outputs) if "[INST]" in t), outputs[0])
