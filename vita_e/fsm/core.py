"""The sans-IO interaction core: ``core.handle(event) -> list[Command]``.

No clock, no threads, no torch, no mujoco. The core is built from the spec:
the two models' machines are `transitions` machines generated from
``model_machine`` / ``role_machine``, and every decision about what happens
when comes from the ``reactions`` table and the ``priorities`` list.

Timing model: events that arrive between two ticks are collected; at the
:class:`~vita_e.fsm.events.Tick` they are applied in priority order (then by
arrival), so simultaneous inputs resolve the same way every time. Controller
output is parsed as it streams in; a decision is queued as soon as it is known
(``[ACT]`` once its instruction is complete).
"""

from __future__ import annotations

import functools
import operator
import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

from vita_e.fsm import events as ev
from vita_e.fsm.control_language import (
    ControlLanguageParser,
    DecisionKnown,
    InstructionComplete,
    OutputFinished,
    SpeechComplete,
)
from vita_e.fsm.machines import attach_machines
from vita_e.fsm.spec import Reaction, Spec, load_spec

INTERNAL_ERROR = "internal: "  # prefix of FaultRecorded reasons for failed triggers


class Id(int):
    """An identifier. Each kind has its own subclass; the core compares ids only
    with ids of the same kind (equality; utterances also by order), so the
    exhaustive checker may renumber each kind without changing behaviour.
    ``repr`` tags the kind (``T#3``) so a state's text shows where ids are."""

    __slots__ = ()
    tag = "?"

    def __repr__(self) -> str:
        return f"{self.tag}#{int(self)}"


class TurnId(Id):
    __slots__ = ()
    tag = "T"


class UttId(Id):
    __slots__ = ()
    tag = "U"


class EpochId(Id):
    __slots__ = ()
    tag = "E"


class ChunkId(Id):
    __slots__ = ()
    tag = "C"


class StreamId(Id):
    __slots__ = ()
    tag = "S"


class RetractionId(Id):
    __slots__ = ()
    tag = "R"


ID_KINDS: tuple[type[Id], ...] = (TurnId, UttId, EpochId, ChunkId, StreamId, RetractionId)


class SlotState(NamedTuple):
    """One model instance's part of a :class:`CoreState`: every attribute of its state."""

    name: ev.ModelName
    state: str
    role: str
    turn: Id | None  # live turn (while thinking)
    uid: Id | None  # utterance of the live turn
    age: int  # ticks since the live turn started (0 without one)
    speech_turn: Id | None  # turn whose speech this model is to say
    epoch: Id | None  # live action loop
    instruction: str | None  # task (acting) or pending task (retracting)
    chunk_wait: int | None  # ticks the outstanding chunk request has waited


class CoreState(NamedTuple):
    """The core's whole state (:meth:`Core.snapshot`). Hashable; its text shows every id as
    ``T#3``, so the checker can renumber ids and mirror the model names in it. No order in it
    depends on a model's name."""

    slots: tuple[SlotState, ...]  # the Active model first
    pending: tuple[tuple[Any, ...], ...]  # (arrival rank, kind, model, sorted data items)
    decisions: tuple[tuple[Any, ...], ...]  # (turn, sorted decision items): parsed, not yet applied
    speech_text: tuple[tuple[Id, str], ...]  # (turn, complete speech) not yet spoken
    outputs: tuple[tuple[int, str, str], ...]  # (turn, model, output received so far) still streaming
    stream: Id | None
    stream_owner: ev.ModelName | None
    robot: str
    last_chunk: tuple[Id, int] | None  # (epoch, index)
    retraction: Id | None
    halt_latched: bool
    estop_latched: bool
    stop_heard: Id | None  # utterance of the latest stop phrase heard, while a live turn is that old
    arm_away: bool  # a chunk ran since the arm last came back along its action stack


# The checker hashes the text of every state: the short form of a tuple is cheaper. (A method
# assigned after the class, as a NamedTuple body takes every assignment for a field.)
SlotState.__repr__ = tuple.__repr__  # type: ignore[method-assign]
CoreState.__repr__ = tuple.__repr__  # type: ignore[method-assign]


_slot_state = operator.attrgetter(*SlotState._fields)

# What a Core holds besides its state: the spec and what is built from it, the id and arrival
# counters (restored from the snapshot's ids), and the scratch space of one handle() call.
# Every other attribute is the CoreState field of its name (less the underscore); a test checks.
CORE_NOT_STATE = frozenset({"spec", "slots", "_ids", "_seq", "_out", "_ctx", "_errors", "_estop_seq",
                            "_mode", "_reactions", "_triggers", "transition_log", "_priority",
                            "_token_map", "_guards"})


@dataclass(slots=True)
class _Pending:
    """Something that arrived since the last tick, to be applied at the tick."""

    seq: int
    kind: str  # a reaction event kind (see vocabulary.EVENT_KINDS)
    model: ev.ModelName | None  # the model the item comes from (None: the Active model)
    data: dict[str, Any]


@dataclass(slots=True)
class _LiveOutput:
    """A turn's output while it streams: the text received so far restores its parser."""

    model: str
    parser: ControlLanguageParser
    received: str = ""


@dataclass(slots=True)
class _Ctx:
    """What the reaction being applied is about."""

    kind: str
    slot: _Slot
    data: dict[str, Any]
    seq: int = 0  # arrival order within the tick


class _Slot:
    """One model instance: the model object both `transitions` machines drive.

    It holds what the machine needs to act (turn, epoch, instruction) but never
    its own identity for decisions: the core addresses it as self/other.
    """

    state: str
    role: str

    def __init__(self, core: Core, name: ev.ModelName) -> None:
        self.core = core
        self.name = name
        # the state besides the machines' `state` and `role`: SlotState says what each holds
        self.turn: Id | None = None
        self.uid: Id | None = None
        self.age = 0
        self.speech_turn: Id | None = None
        self.epoch: Id | None = None
        self.instruction: str | None = None
        self.chunk_wait: int | None = None

    def clear_turn(self) -> None:
        """The live turn has its decision, or is cancelled: the model owes no decision now."""
        self.turn = self.uid = None
        self.age = 0

    # -- guard ---------------------------------------------------------------
    def owns_speech(self) -> bool:
        return self.core._stream is not None and self.core._stream_owner == self.name

    # -- callbacks (named in the spec) ---------------------------------------
    def start_turn(self) -> None:
        core, ctx = self.core, self.core._ctx
        assert ctx is not None
        self.turn = core._new_id(TurnId)
        self.uid = ctx.data["uid"]
        core._outputs[self.turn] = _LiveOutput(self.name, core._new_parser())
        context = core._current_task()
        core._emit(ev.StartInference(self.name, self.turn, self.uid, ctx.data.get("text", ""),
                                     context))

    def cancel_turn(self) -> None:
        self._end_turn("superseded")

    def fail_turn(self) -> None:
        self._end_turn("failed")

    def _end_turn(self, outcome: str) -> None:
        if self.turn is None:
            return
        core = self.core
        core._emit(ev.CancelInference(self.name, self.turn))
        # (a live turn always has its utterance: start_turn sets both)
        core._emit(ev.Decided(self.uid, outcome, self.name, self.turn))  # type: ignore[arg-type]
        core._outputs.pop(self.turn, None)
        core._forget_turn(self.turn)
        self.clear_turn()

    def finish_turn(self) -> None:
        if self.turn is not None:
            self.core._outputs.pop(self.turn, None)
        self.clear_turn()

    def queue_speech(self) -> None:
        core, ctx = self.core, self.core._ctx
        assert ctx is not None
        turn = ctx.data.get("turn")
        if turn is None:  # a report (task completion) gets a turn of its own
            turn = core._new_id(TurnId)
            core._speech_text[turn] = ctx.data.get("text", "")
        self.speech_turn = turn
        core._try_speak(self)

    def start_action(self) -> None:
        core = self.core
        if self.instruction is None:
            ctx = core._ctx
            assert ctx is not None
            self.instruction = ctx.data.get("instruction") or ""
        self.epoch = core._new_id(EpochId)
        self.chunk_wait = 0
        core._emit(ev.StartActionLoop(self.name, self.epoch, self.instruction))
        core._emit(ev.RequestChunk(self.name, self.epoch, core._new_id(ChunkId)))

    def stop_action(self) -> None:
        if self.epoch is not None:
            self.core._emit(ev.CancelActionLoop(self.name, self.epoch))
        self.epoch = None
        self.chunk_wait = None
        self.instruction = None

    def drop_speech(self) -> None:
        """A reply of this model that waits for the rest of its text is not said."""
        if self.speech_turn is not None:
            turn, self.speech_turn = self.speech_turn, None
            self.core._forget_turn(turn)

    def hold_task(self) -> None:
        """Keep the decided instruction; it starts once retraction is done."""
        ctx = self.core._ctx
        assert ctx is not None
        self.instruction = ctx.data.get("instruction") or ""


class Core:
    """Two model instances, their roles, the speech channel and the robot, as the spec says."""

    def __init__(self, spec: Spec | None = None) -> None:
        self.spec = spec or load_spec()
        self._ids = 0
        self._seq = 0
        self._out: list[ev.Command] = []
        self._pending: list[_Pending] = []
        self._ctx: _Ctx | None = None
        self._errors: list[tuple[ev.ModelName, BaseException]] = []
        self._estop_seq: int | None = None  # arrival of the e-stop latched in the current tick
        self.slots: dict[ev.ModelName, _Slot] = {}
        initial_active = self.spec.role_machine.initial_active
        for name in ev.MODELS:
            slot = _Slot(self, name)
            attach_machines(slot, self.spec, active=(name == initial_active),
                            on_exception=functools.partial(self._on_exception, name))
            self.slots[name] = slot
        self._outputs: dict[int, _LiveOutput] = {}  # by turn
        self._decisions: dict[Id, dict[str, Any]] = {}  # parsed but not yet applied
        self._speech_text: dict[Id, str] = {}
        self._stream: Id | None = None
        self._stream_owner: ev.ModelName | None = None
        self._robot = "still"  # still | moving | retracting
        self._last_chunk: tuple[Id, int] | None = None
        self._retraction: Id | None = None
        self._halt_latched = False
        self._estop_latched = False
        # the utterance of the latest stop phrase heard: an [ACT] of it, or of an older one, is refused
        self._stop_heard: Id | None = None
        # the arm moved (a chunk was sent to it) since a retraction last brought it back to where
        # its task began: a new task retracts first, and puts down what the gripper holds
        self._arm_away = False
        self._mode = {s.name: s.mode for s in self.spec.model_machine.states}
        self._reactions = self._index_reactions(self.spec.reactions)
        self._triggers = frozenset(self.spec.model_triggers) | frozenset(self.spec.role_triggers)
        # set to a list to record (model, trigger, (state, role) before, after) of every trigger fired
        self.transition_log: list[tuple[str, str, tuple[str, str], tuple[str, str]]] | None = None
        self._priority = {p: i for i, p in enumerate(self.spec.priorities)}
        cl = self.spec.control_language
        self._token_map = cl.token_map()
        self._guards: dict[str, Callable[[_Ctx], bool]] = {
            "turn_current": self._g_turn_current,
            "epoch_current": lambda c: c.data.get("epoch") == c.slot.epoch and c.slot.epoch is not None,
            "chunk_current": lambda c: self._last_chunk == (c.data.get("epoch"), c.data.get("index")),
            "retraction_current": lambda c: self._retraction is not None
            and c.data.get("retraction") == self._retraction,
            "stream_current": lambda c: self._stream is not None and c.data.get("stream") == self._stream,
            "estop_latched": lambda c: self._estop_latched,
            # a reset pressed before the e-stop (in the same tick) must not release it
            "reset_after_estop": lambda c: self._estop_seq is None or c.seq > self._estop_seq,
            "halt_latched": lambda c: self._halt_latched,
            "before_stop_heard": lambda c: self._stop_heard is not None and c.data.get("uid") is not None
            and c.data["uid"] <= self._stop_heard,
            "arm_away": lambda c: self._arm_away,
        }

    # ------------------------------------------------------------------ API --
    def handle(self, event: ev.Event) -> list[ev.Command]:
        """Feed one event; return the commands it causes (possibly none)."""
        self._out = []
        if isinstance(event, ev.Tick):
            self._on_tick()
        elif isinstance(event, ev.ModelOutput):
            self._on_model_output(event)
        elif isinstance(event, ev.Utterance):
            self._queue("utterance", None, uid=UttId(event.uid), text=event.text)
        elif isinstance(event, ev.EStop):
            self._queue("estop", None)
        elif isinstance(event, ev.EStopReset):
            self._queue("estop_reset", None)
        elif isinstance(event, ev.StopHeard):
            self._queue("stop_heard", None, uid=UttId(event.uid))
        elif isinstance(event, ev.ChunkReady):
            self._queue("chunk_ready", event.model, epoch=event.epoch, index=event.index)
        elif isinstance(event, ev.ChunkExecuted):
            self._queue("chunk_executed", event.model, epoch=event.epoch, index=event.index)
        elif isinstance(event, ev.TaskComplete):
            self._queue("task_complete", event.model, epoch=event.epoch, text=event.text)
        elif isinstance(event, ev.RetractionDone):
            self._queue("retraction_done", None, retraction=event.retraction)
        elif isinstance(event, ev.SpeechFinished):
            self._queue("speech_finished", self._stream_owner if event.stream == self._stream else None,
                        stream=event.stream)
        elif isinstance(event, ev.Fault):
            if event.model is None:
                self._queue("robot_fault", None, reason=event.reason)
            else:
                self._queue("fault", event.model, reason=event.reason)
        else:
            raise TypeError(f"not a core event: {event!r}")
        self._drop_dead_outputs()
        self._drop_dead_stop()
        out, self._out = self._out, []
        return out

    def _drop_dead_stop(self) -> None:
        """The stop phrase's utterance is forgotten once no live turn is that old: utterances are
        numbered in the order they arrive, and a stop phrase comes with its utterance (applied
        at the same tick, which routes the utterance to a model), so no later turn can be."""
        stop = self._stop_heard
        if stop is not None and not any(s.uid is not None and s.uid <= stop for s in self.slots.values()):
            self._stop_heard = None

    def _drop_dead_outputs(self) -> None:
        """A streaming output is kept while its turn is live or its reply is still to be spoken.
        Once neither holds (the model went quiet after its decision, and the reply was preempted
        or the model moved on), nothing will ever read the rest: keeping it would grow without
        bound over a long session."""
        if not self._outputs:
            return
        wanted = {t for s in self.slots.values() for t in (s.turn, s.speech_turn) if t is not None}
        for turn in [t for t in self._outputs if t not in wanted]:
            del self._outputs[turn]

    # ------------------------------------------------------------ observation --
    @property
    def last_id(self) -> int:
        """The newest id handed out (:meth:`restore` continues after the one it is given)."""
        return self._ids

    def active(self) -> ev.ModelName:
        # with a broken spec no model may be Active; the one_active invariant reports that,
        # and the core goes on with model I rather than failing
        return next((n for n, s in self.slots.items() if s.role == "active"), "I")

    def _by_role(self) -> list[_Slot]:
        """Both slots, Active first: iteration never depends on a model's name."""
        return sorted(self.slots.values(), key=lambda s: s.role != "active")

    def view(self) -> ev.View:
        """What monitors may look at besides commands: states, roles, robot, speech, latches."""
        return {
            "states": {n: s.state for n, s in self.slots.items()},
            "roles": {n: s.role for n, s in self.slots.items()},
            "modes": {n: self._mode[s.state] for n, s in self.slots.items()},
            "robot": self._robot,
            "stream": self._stream,
            "halt_latched": self._halt_latched,
            "estop_latched": self._estop_latched,
            "pending": len(self._pending),
        }

    def view_of_snapshot(self, snap: CoreState) -> ev.View:
        """:meth:`view` of a snapshot, without restoring it."""
        return {
            "states": {s.name: s.state for s in snap.slots},
            "roles": {s.name: s.role for s in snap.slots},
            "modes": {s.name: self._mode[s.state] for s in snap.slots},
            "robot": snap.robot,
            "stream": snap.stream,
            "halt_latched": snap.halt_latched,
            "estop_latched": snap.estop_latched,
            "pending": len(snap.pending),
        }

    # -------------------------------------------------------- snapshotting --
    def snapshot(self) -> CoreState:
        """The whole state, every field as it is (for the exhaustive checker and its tests)."""
        # Active first, each with its name: no order in a snapshot depends on a model's name,
        # so exchanging the names I and II in it gives the snapshot of the mirrored state.
        slots = tuple(SlotState(*_slot_state(s)) for s in self._by_role())
        pending = tuple((rank, p.kind, p.model, tuple(sorted(p.data.items())))
                        for rank, p in enumerate(sorted(self._pending, key=lambda p: p.seq), 1))
        decisions = tuple(sorted((t, tuple(sorted(d.items()))) for t, d in self._decisions.items()))
        speech = tuple(sorted(self._speech_text.items()))
        outputs = tuple(sorted((t, o.model, o.received) for t, o in self._outputs.items()))
        return CoreState(slots, pending, decisions, speech, outputs, self._stream, self._stream_owner,
                         self._robot, self._last_chunk, self._retraction, self._halt_latched,
                         self._estop_latched, self._stop_heard, self._arm_away)

    def restore(self, snap: CoreState, next_id: int) -> None:
        """Set the state from :meth:`snapshot` output; ``next_id`` is above every id in it."""
        for values in snap.slots:
            slot = self.slots[values.name]
            for f, value in zip(SlotState._fields, values, strict=True):
                setattr(slot, f, value)
        self._pending = [_Pending(seq, kind, model, dict(data)) for seq, kind, model, data in snap.pending]
        self._seq = max((p.seq for p in self._pending), default=0)
        self._decisions = {t: dict(d) for t, d in snap.decisions}
        self._speech_text = dict(snap.speech_text)
        self._outputs = {}
        for turn, model, received in snap.outputs:
            parser = self._new_parser()
            parser.feed(received)  # the same text brings a new parser to the same point
            self._outputs[turn] = _LiveOutput(model, parser, received)
        (self._stream, self._stream_owner, self._robot, self._last_chunk, self._retraction,
         self._halt_latched, self._estop_latched, self._stop_heard, self._arm_away) = snap[5:]
        self._ids = next_id

    # ------------------------------------------------------------ internals --
    def _new_id(self, kind: type[Id]) -> Any:
        self._ids += 1
        return kind(self._ids)

    def _new_parser(self) -> ControlLanguageParser:
        cl = self.spec.control_language
        return ControlLanguageParser(tokens=self._token_map, delimiter=cl.instruction_delimiter,
                                     max_speech_chars=cl.max_speech_chars,
                                     max_instruction_chars=cl.max_instruction_chars)

    def _emit(self, command: ev.Command) -> None:
        self._out.append(command)

    def _queue(self, kind: str, model: ev.ModelName | None, **data: Any) -> None:
        self._seq += 1
        self._pending.append(_Pending(self._seq, kind, model, data))

    def _on_exception(self, name: ev.ModelName, *args: Any, **kwargs: Any) -> None:
        """A trigger failed inside a machine (a callback raised, or the trigger is not
        allowed in the model's state). `transitions` calls this from its except block;
        we record it and keep every other queued item (a queued HALT is never lost)."""
        error = sys.exc_info()[1]
        self._errors.append((name, error if error is not None else RuntimeError("unknown")))

    def _current_task(self) -> str | None:
        for s in self._by_role():
            if self._mode[s.state] == "action" and s.instruction:
                return s.instruction
        return None

    def _try_speak(self, slot: _Slot) -> None:
        turn = slot.speech_turn
        if turn is None or turn not in self._speech_text:
            return  # the text is not complete yet; spoken when it is
        text = self._speech_text.pop(turn)
        slot.speech_turn = None
        if not text:
            if slot.state == "speaking" and not slot.owns_speech():
                self._fire(slot, "release")  # nothing to say: the turn is over at once
            return
        # one voice at a time is the spec's business (`speech.cut` before every reply); the
        # one_voice monitor checks it, so no silent cut hides a missing one here
        self._stream = self._new_id(StreamId)
        self._stream_owner = slot.name
        self._emit(ev.Speak(self._stream, slot.name, turn, text, slot.role))

    # -- model output ------------------------------------------------------
    def _on_model_output(self, event: ev.ModelOutput) -> None:
        live = self._outputs.get(event.turn)
        if live is None or live.model != event.model:
            self._emit(ev.Dropped("model_output", event.model, event.turn, "turn not live"))
            return
        text = event.text if isinstance(event.text, str) else str(event.text)
        live.received += text
        try:
            results = live.parser.feed(text)
            if event.final:
                results += live.parser.finish()
        except Exception as exc:  # the parser is total; this is a last line of defence
            results = [DecisionKnown("malformed")]
            self._errors.append((event.model, exc))
        turn = TurnId(event.turn)
        for item in results:
            if isinstance(item, DecisionKnown):
                if item.decision != "act":
                    self._queue_decision(event.model, turn, item.decision)
            elif isinstance(item, SpeechComplete):
                if self.slots[event.model].turn != turn and not any(
                        s.speech_turn == turn for s in self.slots.values()):
                    continue  # decided already and not to be spoken
                self._speech_text[turn] = item.text
                for slot in self._by_role():
                    if slot.speech_turn == turn:
                        self._try_speak(slot)
            elif isinstance(item, InstructionComplete):
                if item.text:
                    self._queue_decision(event.model, turn, "act", instruction=item.text)
                else:  # [ACT] without a usable instruction: spoken as a reply, no motion
                    self._queue_decision(event.model, turn, "respond", downgraded="act_without_instruction")
            elif isinstance(item, OutputFinished):
                self._outputs.pop(turn, None)

    def _queue_decision(self, model: ev.ModelName, turn: Id, decision: str, **extra: Any) -> None:
        slot = self.slots[model]
        if slot.turn != turn or slot.state != "thinking":
            self._emit(ev.Dropped("decision", model, turn, "turn not live"))
            return
        if turn in self._decisions:  # a parser reports one decision per turn: a second is a bug, on record
            self._emit(ev.Dropped("decision", model, turn, "decided already"))
            return
        self._decisions[turn] = {"decision": decision}
        self._queue(f"decision.{decision}", model, turn=turn, uid=slot.uid, **extra)

    # -- the tick ----------------------------------------------------------
    def _on_tick(self) -> None:
        items, self._pending = self._pending, []
        ranked = sorted(items, key=lambda p: (self._rank(p), p.seq))
        for item in ranked:
            self._apply(item)
            self._drain_errors()
        self._estop_seq = None
        timing = self.spec.timing
        for slot in self._by_role():
            # slow is a warning, the deadline a fault (the model is declared hung): a slower
            # computer gets a record of it, not a stopped robot
            if slot.state == "thinking":
                slot.age += 1
                if slot.age == timing.decision_slow_ticks and slot.turn is not None:
                    self._emit(ev.Slow(slot.name, "decision", slot.turn, slot.age))
                if slot.age >= timing.decision_deadline_ticks:
                    self._apply(_Pending(0, "deadline", slot.name, {"reason": "decision deadline"}))
            if slot.chunk_wait is not None and slot.state == "acting":
                slot.chunk_wait += 1
                if slot.chunk_wait == timing.chunk_slow_ticks and slot.epoch is not None:
                    self._emit(ev.Slow(slot.name, "chunk", slot.epoch, slot.chunk_wait))
                if slot.chunk_wait >= timing.chunk_deadline_ticks:
                    self._apply(_Pending(0, "deadline", slot.name, {"reason": "chunk deadline"}))
            self._drain_errors()

    def _drain_errors(self) -> None:
        """A failed trigger becomes a fault of its model, applied at once (once: errors
        while handling that fault are only recorded)."""
        first_round, self._errors = self._errors, []
        for name, error in first_round:
            self._emit(ev.FaultRecorded(name, f"{INTERNAL_ERROR}{type(error).__name__}: {error}"))
            self._apply(_Pending(0, "fault", name, {"reason": "internal error"}))
        for name, error in self._errors:
            self._emit(ev.FaultRecorded(name, f"{INTERNAL_ERROR}{type(error).__name__}: {error}"))
        self._errors = []

    def _rank(self, item: _Pending) -> int:
        reaction = self._match(item)
        if reaction is None:
            return len(self._priority)
        return self._priority[reaction.pattern]

    @staticmethod
    def _index_reactions(reactions: list[Reaction]) -> dict[str, list[Reaction]]:
        table: dict[str, list[Reaction]] = {}
        for r in reactions:
            for kind in r.event:
                table.setdefault(kind, []).append(r)
        return table

    def _self_slot(self, item: _Pending) -> _Slot:
        if item.model is not None:
            return self.slots[item.model]
        return self.slots[self.active()]

    def _other(self, slot: _Slot) -> _Slot:
        return self.slots[ev.other_model(slot.name)]

    def _match(self, item: _Pending) -> Reaction | None:
        me = self._self_slot(item)
        other = self._other(me)
        ctx = _Ctx(item.kind, me, item.data, item.seq)
        for r in self._reactions.get(item.kind, ()):
            if r.self_role is not None and me.role != r.self_role:
                continue
            if r.self_in is not None and me.state not in r.self_in:
                continue
            if r.other_in is not None and other.state not in r.other_in:
                continue
            if not all(self._guards[g](ctx) for g in r.conditions):
                continue
            if any(self._guards[g](ctx) for g in r.unless):
                continue
            return r
        return None

    def _g_turn_current(self, ctx: _Ctx) -> bool:
        return ctx.slot.state == "thinking" and ctx.slot.turn is not None \
            and ctx.data.get("turn") == ctx.slot.turn

    def _apply(self, item: _Pending) -> None:
        reaction = self._match(item)
        me = self._self_slot(item)
        if reaction is None:
            tag = item.data.get("turn", item.data.get("epoch", item.data.get("retraction",
                                                                            item.data.get("stream"))))
            self._emit(ev.Dropped(item.kind, item.model, tag, "no reaction matches"))
            if item.kind.startswith("decision."):
                self._forget_turn(item.data.get("turn"))
            return
        self._emit(ev.Applied(reaction.id, reaction.pattern, me.name))
        ctx = _Ctx(item.kind, me, item.data, item.seq)
        previous, self._ctx = self._ctx, ctx
        try:
            for effect in reaction.do:
                self._effect(effect, ctx)
        finally:
            self._ctx = previous
            if item.kind.startswith("decision."):
                self._forget_turn(item.data.get("turn"))

    def _forget_turn(self, turn: Id | None) -> None:
        """Drop what is kept for a turn that has been decided, unless its speech is still due."""
        # (None, a decision without a turn, is kept under no key: both pops do nothing)
        self._decisions.pop(turn, None)  # type: ignore[arg-type]
        if not any(s.speech_turn == turn for s in self.slots.values()):
            self._speech_text.pop(turn, None)  # type: ignore[arg-type]

    def _fire(self, slot: _Slot, trigger: str) -> None:
        """Fire a machine trigger by name; one the spec does not define is an internal error."""
        method = getattr(slot, trigger, None) if trigger in self._triggers else None
        if method is None:
            self._errors.append((slot.name, LookupError(f"no trigger {trigger!r} in the spec")))
            return
        before = (slot.state, slot.role)
        method()
        if self.transition_log is not None:
            self.transition_log.append((slot.name, trigger, before, (slot.state, slot.role)))

    def _effect(self, effect: str, ctx: _Ctx) -> None:
        target, _, name = effect.partition(".")
        if target in ("self", "other"):
            slot = ctx.slot if target == "self" else self._other(ctx.slot)
            self._fire(slot, name)
            return
        handler = _GLOBAL_EFFECTS[effect]
        handler(self, ctx)

    # -- global effects (the vocabulary the spec composes) -----------------
    def _halt(self, category: int, reason: str) -> None:
        self._emit(ev.Halt(category, reason))
        self._robot = "still"
        self._last_chunk = None
        self._retraction = None

    def _fx_set_estop(self, ctx: _Ctx) -> None:
        self._estop_latched = True
        self._estop_seq = ctx.seq  # a reset that arrived before this e-stop cannot release it

    def _fx_set_stop_heard(self, ctx: _Ctx) -> None:
        uid = ctx.data["uid"]
        if self._stop_heard is None or uid > self._stop_heard:
            self._stop_heard = uid

    def _fx_retract(self, ctx: _Ctx) -> None:
        self._retraction = self._new_id(RetractionId)
        self._robot = "retracting"
        self._last_chunk = None
        self._emit(ev.Retract(self._retraction))

    def _fx_execute_chunk(self, ctx: _Ctx) -> None:
        slot = ctx.slot
        epoch, index = ctx.data["epoch"], ctx.data["index"]
        self._emit(ev.ExecuteChunk(slot.name, epoch, index))
        self._last_chunk = (epoch, index)
        self._robot = "moving"
        self._arm_away = True
        slot.chunk_wait = 0
        self._emit(ev.RequestChunk(slot.name, epoch, self._new_id(ChunkId)))

    def _fx_chunk_done(self, ctx: _Ctx) -> None:
        self._last_chunk = None
        if self._robot == "moving":
            self._robot = "still"

    def _fx_retraction_finished(self, ctx: _Ctx) -> None:
        self._retraction = None
        self._robot = "still"
        self._arm_away = False  # back where its task began, with what it held put down

    def _fx_speech_cut(self, ctx: _Ctx) -> None:
        if self._stream is not None:
            self._emit(ev.StopSpeech(self._stream))
        self._stream = None
        self._stream_owner = None
        for slot in self._by_role():
            slot.speech_turn = None
            if slot.state == "speaking":
                self._fire(slot, "release")

    def _fx_speech_finished(self, ctx: _Ctx) -> None:
        self._stream = None
        self._stream_owner = None

    def _fx_supersede_older(self, ctx: _Ctx) -> None:
        uid = ctx.data.get("uid")
        for slot in self._by_role():
            if slot.state == "thinking" and slot.uid is not None and uid is not None and slot.uid < uid:
                self._fire(slot, "supersede")

    def _record(self, outcome: str, ctx: _Ctx) -> None:
        if outcome == "fault":
            model = ctx.slot.name if ctx.kind != "robot_fault" else None
            self._emit(ev.FaultRecorded(model, str(ctx.data.get("reason") or ctx.kind)))
            return
        if ctx.data.get("uid") is None:
            return
        self._emit(ev.Decided(ctx.data["uid"], outcome, ctx.slot.name, ctx.data.get("turn")))
        if ctx.slot.turn == ctx.data.get("turn"):
            ctx.slot.clear_turn()  # the turn has its decision


def _stop(cause: str) -> Callable[[Core, _Ctx], None]:
    return lambda core, ctx: core._halt(getattr(core.spec.timing.stop_category, cause), cause)


def _latch(attr: str, value: bool) -> Callable[[Core, _Ctx], None]:
    return lambda core, ctx: setattr(core, attr, value)


def _recorder(outcome: str) -> Callable[[Core, _Ctx], None]:
    return lambda core, ctx: core._record(outcome, ctx)


_GLOBAL_EFFECTS: dict[str, Callable[[Core, _Ctx], None]] = {
    "robot.stop_estop": _stop("estop"),
    "robot.stop_halt": _stop("halt"),
    "robot.stop_fault": _stop("fault"),
    "robot.stop_task_end": _stop("task_end"),
    "robot.retract": Core._fx_retract,
    "robot.execute_chunk": Core._fx_execute_chunk,
    "robot.chunk_done": Core._fx_chunk_done,
    "robot.retraction_finished": Core._fx_retraction_finished,
    "latch.set_estop": Core._fx_set_estop,
    "latch.clear_estop": _latch("_estop_latched", False),
    "latch.set_halt": _latch("_halt_latched", True),
    "latch.clear_halt": _latch("_halt_latched", False),
    "latch.set_stop_heard": Core._fx_set_stop_heard,
    "speech.cut": Core._fx_speech_cut,
    "speech.finished": Core._fx_speech_finished,
    "inputs.supersede_older": Core._fx_supersede_older,
    **{f"record.{o}": _recorder(o) for o in ("halted", "acted", "answered", "ignored", "refused", "fault")},
}
