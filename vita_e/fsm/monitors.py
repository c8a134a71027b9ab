"""Runtime monitors compiled from the spec's invariants.

The same :class:`Monitor` judges every step of the exhaustive checker, of the
Hypothesis suite and of a live run (or a recorded JSON-lines trace). It sees
only events, commands and the state view.
"""

from __future__ import annotations

import ast
import dataclasses
import functools
import itertools
import operator
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, NamedTuple

from vita_e.fsm import events as ev
from vita_e.fsm.atoms import (
    ALL,
    ATOMS,
    CMD_ATOMS,
    DISTURBING,
    RESPONSES,
    SPEAKING_OUTCOMES,
    STATE_ATOMS,
    TRIGGERS,
    VIEW_ATOMS,
    Position,
    Segment,
    StepFacts,
    Tracked,
    _ClosingInTime,
)
from vita_e.fsm.control_language import (
    ControlLanguageParser,
    DecisionKnown,
    InstructionComplete,
    SpeechComplete,
)
from vita_e.fsm.spec import Invariant, Spec


@dataclass(frozen=True, slots=True)
class Violation:
    invariant: str
    statement: str
    step: int
    detail: str


@dataclass(frozen=True, slots=True)
class _Always:
    """An always-invariant and where it needs evaluating."""

    inv: Invariant
    pred: Callable[[Position], bool]
    classes: tuple[type, ...] | None  # None: at every position
    end_only: bool  # depends on the view only: once, at the end of the step


def _plan(inv: Invariant) -> _Always:
    """Find the positions where ``inv.holds`` can be false, from the atoms it uses."""
    assert inv.holds is not None
    pred = compile_formula(inv.holds)
    names = sorted({n.id for n in ast.walk(ast.parse(inv.holds, mode="eval")) if isinstance(n, ast.Name)})
    if all(n in VIEW_ATOMS for n in names):
        return _Always(inv, pred, None, True)
    cmd = [n for n in names if n in CMD_ATOMS]
    free = [n for n in names if n not in CMD_ATOMS]
    # with every command atom at its default, can the formula be false for some state?
    can_fail = False
    for bits in itertools.product((False, True), repeat=len(free)):
        env = dict(zip(free, bits, strict=True)) | {n: CMD_ATOMS[n][1] for n in cmd}
        if not _eval_bool(inv.holds, env):
            can_fail = True
            break
    if can_fail or not cmd:
        return _Always(inv, pred, None, False)
    classes = tuple(dict.fromkeys(c for n in cmd for c in CMD_ATOMS[n][0]))
    return _Always(inv, pred, classes, False)


def _eval_bool(expr: str, env: dict[str, bool]) -> bool:
    def ev_(node: ast.AST) -> bool:
        if isinstance(node, ast.Name):
            return env[node.id]
        if isinstance(node, ast.UnaryOp):
            return not ev_(node.operand)
        if isinstance(node, ast.BoolOp):
            vals = [ev_(v) for v in node.values]
            return all(vals) if isinstance(node.op, ast.And) else any(vals)
        raise ValueError(type(node).__name__)

    return ev_(ast.parse(expr, mode="eval").body)


def compile_formula(expr: str) -> Callable[[Position], bool]:
    """Compile ``and``/``or``/``not`` over atom names into a predicate."""
    tree = ast.parse(expr, mode="eval").body

    def build(node: ast.AST) -> Callable[[Position], bool]:
        if isinstance(node, ast.Name):
            return ATOMS[node.id]
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
            inner = build(node.operand)
            return lambda p: not inner(p)
        if isinstance(node, ast.BoolOp):
            parts = [build(v) for v in node.values]
            if isinstance(node.op, ast.And):
                return lambda p: all(f(p) for f in parts)
            return lambda p: any(f(p) for f in parts)
        raise ValueError(f"unsupported formula node {type(node).__name__}")

    return build(tree)


# what a step changes that its bounded-response atoms compare with: StepFacts' fields *_before
_Before = tuple[frozenset[int], frozenset[int], frozenset[int], int | None, int | None]


class Monitor:
    """Online checker of the spec's always / bounded-response invariants over a run."""

    def __init__(self, spec: Spec) -> None:
        self.spec = spec
        self._always = [_plan(inv) for inv in spec.invariants if inv.kind == "always" and inv.holds]
        self._at_end = [p for p in self._always if p.end_only or p.classes is None]
        self._plans_at: dict[type, list[_Always]] = {}  # command class -> plans to evaluate at it
        self._bounded = [inv for inv in spec.invariants if inv.kind == "bounded_response"]
        self.leads_to = [inv for inv in spec.invariants if inv.kind == "leads_to"]
        self._none_open: tuple[tuple[Any, ...], ...] = ((),) * len(self._bounded)
        self._rest_judged = [inv.id for inv in self._bounded if inv.response == "robot_at_rest_unpowered"]
        self.t = Tracked()
        # open obligations of bounded-response invariants: id -> {key: ticks waited}; absent = none
        self.obligations: dict[str, dict[Any, int]] = {}
        self._parsers: dict[int, ControlLanguageParser] = {}
        self.steps = 0
        cl = spec.control_language
        self._new_parser = functools.partial(
            ControlLanguageParser, tokens=cl.token_map(), delimiter=cl.instruction_delimiter,
            max_speech_chars=cl.max_speech_chars, max_instruction_chars=cl.max_instruction_chars)

    # ------------------------------------------------------------------ API --
    def step(self, event: Any, commands: Iterable[Any], view: ev.View) -> list[Violation]:
        """Judge one step: the event, the commands it caused (in order), the view after it."""
        self.steps += 1
        commands = list(commands)
        t = self.t
        before: _Before = (frozenset(t.playing), frozenset(t.live_turns), frozenset(t.alive_epoch.values()),
                  t.retraction_open, t.owed_task)
        decisions = self._observe_event(event)
        violations: list[Violation] = []
        thinking = frozenset(m for m, _ in t.live_turns.values())
        waiting = frozenset(t.waiting_chunk)
        ages = ({m: t.turn_age.get(turn, 0) for turn, (m, _) in t.live_turns.items()}, dict(t.request_age))
        # models warned about as slow for what they owe: before this step, or earlier in it
        # (a warning and the deadline in the same tick; the fault's reaction ends the turn)
        slow = ({m for turn, (m, _) in t.live_turns.items() if turn in t.slow_turns},
                {m for m, epoch in t.waiting_chunk.items() if epoch in t.slow_epochs})
        seg = Segment(None, self._moving(), False, bool(t.alive_epoch), False, thinking, waiting, ages, slow)
        for cmd in commands:
            cls = type(cmd)
            if cls is ev.Applied:
                seg = Segment(cmd.pattern, self._moving(), False, bool(t.alive_epoch), False, thinking, waiting,
                              ages, slow)
            plans = self._plans_at.get(cls)
            if plans is None:
                plans = self._plans_at[cls] = [p for p in self._always if not p.end_only and (
                    p.classes is None or issubclass(cls, p.classes))]
            if plans:
                pos = Position(event, cmd, view, self.t, seg, self.spec.timing, commands)
                for plan in plans:
                    if not plan.pred(pos):
                        violations.append(Violation(plan.inv.id, plan.inv.statement, self.steps,
                                                    f"at {_describe(cmd)} after {_describe(event)}"))
            if cls in DISTURBING:
                seg.disturbed = True
            if cls is ev.Retract:
                seg.retracted = True
            elif cls is ev.Slow:
                slow[cmd.what != "decision"].add(cmd.model)
            self._observe_command(cmd)
        pos = Position(event, None, view, self.t, seg, self.spec.timing, commands)
        for plan in self._at_end:
            if not plan.pred(pos):
                violations.append(Violation(plan.inv.id, plan.inv.statement, self.steps,
                                            f"at end of step after {_describe(event)}"))
        violations.extend(self._bounded_step(event, commands, view, before, decisions))
        if isinstance(event, ev.Tick):
            t.ends_reported.clear()  # the core has applied (or dropped) them at this tick
        # one violation per invariant per step is enough
        first: dict[str, Violation] = {}
        for v in violations:
            first.setdefault(v.invariant, v)
        return list(first.values())

    def judge_state(self, view: ev.View, atom: str) -> bool:
        return STATE_ATOMS[atom](view)

    # ----------------------------------------------------- snapshot support --
    def snapshot(self) -> MonitorState:
        """Everything the monitor has learnt, every field of :class:`Tracked` (frozen), and its
        open obligations. No order in it depends on a model's name or an id's value."""
        open_ = self.obligations
        obligations = (tuple(_sorted_obligations(open_[inv.id]) if inv.id in open_ else ()
                             for inv in self._bounded) if open_ else self._none_open)
        return MonitorState._make([*_freeze_tracked(self.t), obligations])

    def restore(self, snap: MonitorState) -> None:
        self.t = _thaw_tracked(snap)
        obligations = snap.obligations
        self.obligations = {inv.id: dict(v) for inv, v in zip(self._bounded, obligations, strict=True) if v}
        self._parsers = {}  # made again when the turn's next output comes (_parser)

    def forget_ids_except(self, keep: set[tuple[str, int]]) -> None:
        """Drop remembered dead ids that can no longer occur (exhaustive checker only).

        ``keep`` holds (id kind tag, value) pairs of every id still present elsewhere.
        """
        def kept(i: Any) -> bool:
            return (i.tag, int(i)) in keep

        uids = [v for tag, v in keep if tag == "U"]
        if self.t.latest_uid and all(self.t.latest_uid < u for u in uids):
            self.t.latest_uid = 0  # older than every utterance that can still speak: compares like 0
        if self.t.stop_uid is not None and all(self.t.stop_uid < u for u in uids):
            self.t.stop_uid = None  # older than every utterance that can still decide: no [ACT] is refused
        self.t.dead_turns = {i for i in self.t.dead_turns if kept(i)}
        self.t.speech_of = {k: v for k, v in self.t.speech_of.items() if kept(k)}
        self.t.used_streams = {i for i in self.t.used_streams if kept(i)}
        self.t.turn_uid = {k: v for k, v in self.t.turn_uid.items() if kept(k)}
        self.t.turn_model = {k: v for k, v in self.t.turn_model.items() if kept(k)}
        self.t.said = {k: v for k, v in self.t.said.items() if kept(k)}
        self.t.received = {k: v for k, v in self.t.received.items() if kept(k)}
        self._parsers = {k: v for k, v in self._parsers.items() if k in self.t.received}

    # ------------------------------------------------------------ internals --
    def _moving(self) -> bool:
        return bool(self.t.alive_epoch) or self.t.retraction_open is not None

    def _parser(self, turn: int) -> ControlLanguageParser:
        """The parser of a turn's open output stream, at the point its text so far brings it to
        (after a restore it is made again from that text: most steps never read it)."""
        parser = self._parsers.get(turn)
        if parser is None:
            parser = self._parsers[turn] = self._new_parser()
            parser.feed(self.t.received.get(turn, ""))
        return parser

    def _forget_live_turn(self, turn: int, cancelled: bool) -> None:
        """The turn has its decision; a cancelled one also has no output stream any more (a decided
        one streams on: the rest of its speech may still come)."""
        self.t.live_turns.pop(turn, None)
        self.t.turn_age.pop(turn, None)
        self.t.slow_turns.discard(turn)
        if cancelled:
            self.t.received.pop(turn, None)
            self._parsers.pop(turn, None)

    def _observe_event(self, event: Any) -> list[tuple[int, str]]:
        t = self.t
        decisions: list[tuple[int, str]] = []
        if isinstance(event, ev.Tick):  # time passes before the core acts on it
            if t.robot.phase == "stopping" and not any(self.obligations.get(i) for i in self._rest_judged):
                t.robot = t.robot.at_tick()
            n = self.spec.timing.decision_deadline_ticks
            t.turn_age = {turn: min(age + 1, n) for turn, age in t.turn_age.items()}
            n = self.spec.timing.chunk_deadline_ticks
            t.request_age = {model: min(age + 1, n) for model, age in t.request_age.items()}
        elif isinstance(event, ev.SpeechFinished):
            t.playing.discard(event.stream)
        elif isinstance(event, ev.RetractionDone):
            t.robot = t.robot.after_report(event)
            if t.retraction_open == event.retraction:
                t.retraction_open = None
        elif isinstance(event, ev.ChunkExecuted):
            t.robot = t.robot.after_report(event)
        elif isinstance(event, ev.ChunkReady | ev.TaskComplete):
            if t.waiting_chunk.get(event.model) == event.epoch:
                del t.waiting_chunk[event.model]
                t.slow_epochs.discard(event.epoch)
            if isinstance(event, ev.TaskComplete):
                t.ends_reported.add((event.model, event.epoch))
        elif isinstance(event, ev.EStop):
            t.estop_latch, t.estop_reset_seen = True, False
            t.owed_task = t.owed_by = None
        elif isinstance(event, ev.EStopReset):
            if t.estop_latch:
                t.estop_reset_seen = True
        elif isinstance(event, ev.StopHeard):
            t.stop_uid = event.uid if t.stop_uid is None else max(t.stop_uid, event.uid)
        elif isinstance(event, ev.ModelOutput) and event.turn in t.received \
                and t.turn_model.get(event.turn) == event.model:  # the turn's own, still open stream
            parser = self._parser(event.turn)
            items = parser.feed(str(event.text))
            t.received[event.turn] += str(event.text)
            if event.final:  # output after the end of the stream means nothing
                items += parser.finish()
                self._parsers.pop(event.turn, None)
                del t.received[event.turn]
            decision, instruction, speech = t.said.get(event.turn, (None, None, None))
            for item in items:
                if isinstance(item, SpeechComplete):
                    speech = item.text
                    if item.text:
                        t.speech_of[event.turn] = True  # only whether there is something to say matters
                if isinstance(item, DecisionKnown) and item.decision != "act":
                    decision = item.decision
                    decisions.append((event.turn, item.decision))
                elif isinstance(item, InstructionComplete):
                    decision, instruction = ("act", item.text) if item.text else ("respond", None)
                    decisions.append((event.turn, decision))
            if (decision, instruction, speech) != (None, None, None):
                t.said[event.turn] = (decision, instruction, speech)
        return decisions

    def _observe_command(self, cmd: Any) -> None:
        t = self.t
        t.robot = t.robot.after_command(cmd, self.spec.timing.stop_ticks)
        if isinstance(cmd, ev.StartInference):
            t.live_turns[cmd.turn] = (cmd.model, cmd.uid)
            t.turn_uid[cmd.turn] = cmd.uid
            t.turn_model[cmd.turn] = cmd.model
            t.turn_age[cmd.turn] = 1  # routed at a tick: that tick counts
            t.received[cmd.turn] = ""  # its output stream is open
        elif isinstance(cmd, ev.CancelInference):
            self._forget_live_turn(cmd.turn, cancelled=True)
            t.dead_turns.add(cmd.turn)
        elif isinstance(cmd, ev.Decided):
            if cmd.turn is not None:
                self._forget_live_turn(cmd.turn, cancelled=cmd.outcome in ("superseded", "failed"))
            if cmd.outcome in SPEAKING_OUTCOMES:
                t.latest_uid = max(t.latest_uid, cmd.uid)
            if cmd.outcome == "halted":
                t.halt_latch = True
            elif cmd.outcome == "acted":
                # (an acted decision always has its turn: only a stop phrase's has none)
                said = t.said.get(cmd.turn)  # type: ignore[arg-type]
                t.owed_task, t.owed_by = cmd.turn, (cmd.model, said[1] if said else None)  # type: ignore[assignment]
                t.halt_latch = False
                if t.estop_reset_seen:
                    t.estop_latch = t.estop_reset_seen = False
        elif isinstance(cmd, ev.RequestChunk):
            t.waiting_chunk[cmd.model] = cmd.epoch
            t.request_age[cmd.model] = 1  # requested at a tick: that tick counts
            t.slow_epochs.discard(cmd.epoch)
        elif isinstance(cmd, ev.Slow):
            (t.slow_turns if cmd.what == "decision" else t.slow_epochs).add(cmd.tag)
        elif isinstance(cmd, ev.StartActionLoop):
            t.alive_epoch[cmd.model] = cmd.epoch
            t.owed_task = t.owed_by = None
        elif isinstance(cmd, ev.CancelActionLoop):
            if t.alive_epoch.get(cmd.model) == cmd.epoch:
                del t.alive_epoch[cmd.model]
                t.request_age.pop(cmd.model, None)
            if t.waiting_chunk.get(cmd.model) == cmd.epoch:
                del t.waiting_chunk[cmd.model]
            t.slow_epochs.discard(cmd.epoch)
        elif isinstance(cmd, ev.Halt):
            t.alive_epoch.clear()
            t.waiting_chunk.clear()
            t.slow_epochs.clear()
            t.request_age.clear()
            t.retraction_open = None
            t.owed_task = t.owed_by = None
        elif isinstance(cmd, ev.FaultRecorded):
            if cmd.model is None or (t.owed_by is not None and t.owed_by[0] == cmd.model):
                t.owed_task = t.owed_by = None  # the fault ends the task it owed (a Standby's does not)
        elif isinstance(cmd, ev.Retract):
            t.retraction_open = cmd.retraction
        elif isinstance(cmd, ev.Speak):
            t.used_streams.add(cmd.stream)
            t.playing.add(cmd.stream)
        elif isinstance(cmd, ev.StopSpeech):
            t.playing.discard(cmd.stream)

    def _count_ticks(self, fresh_keys: set[tuple[str, Any]]) -> list[Violation]:
        out: list[Violation] = []
        if not self.obligations:
            return out
        for inv in self._bounded:
            open_ = self.obligations.get(inv.id)
            if not open_:
                continue
            for key in list(open_):
                if (inv.id, key) in fresh_keys:
                    continue
                open_[key] += 1
                if open_[key] >= inv.within_ticks:  # type: ignore[operator]  # the loader requires it
                    out.append(Violation(inv.id, inv.statement, self.steps,
                                         f"no response for {key!r} within {inv.within_ticks} tick(s)"))
                    del open_[key]
            if not open_:
                del self.obligations[inv.id]
        return out

    def _bounded_step(self, event: Any, commands: list[Any], view: ev.View, before: _Before,
                      decisions: list[tuple[int, str]]) -> list[Violation]:
        if not self._bounded:
            return []
        if isinstance(event, ev.Tick) and not commands:
            # nothing can open or discharge an obligation: only time passes
            return self._count_ticks(set())
        facts = StepFacts(event, commands, view, self.t, decisions, self.spec.timing.stop_category.estop,
                          *before)
        fresh: set[tuple[str, Any]] = set()
        for inv in self._bounded:
            open_ = self.obligations.get(inv.id)
            # (a bounded response has a trigger, a response and a bound: the spec loader requires them)
            for key in TRIGGERS[inv.trigger](facts):  # type: ignore[index]
                if open_ is None:
                    open_ = self.obligations[inv.id] = {}
                if key not in open_:
                    open_[key] = 0
                    fresh.add((inv.id, key))
            if not open_:
                continue
            closed = RESPONSES[inv.response](facts)  # type: ignore[index]
            if closed is ALL:
                open_.clear()
            elif isinstance(closed, _ClosingInTime):
                left = inv.within_ticks - 1  # type: ignore[operator]  # (as above)
                for key in [k for k, waited in open_.items() if closed.closes(k, left - waited)]:
                    del open_[key]
            elif callable(getattr(closed, "closes", None)):
                for key in [k for k in open_ if closed.closes(k)]:
                    del open_[key]
            else:
                for key in closed:
                    open_.pop(key, None)
            if not open_:
                del self.obligations[inv.id]
        return self._count_ticks(fresh) if isinstance(event, ev.Tick) else []


def _freezer(annotation: str) -> tuple[type | None, Callable[[Any], Any] | None]:
    """How a Tracked field is frozen into the snapshot (and thawed back): containers become
    tuples sorted by id, never by model name, so a mirrored state freezes alike."""
    # (a container of fewer than two items needs no sorting: most are, and the checker freezes
    # every state it reaches)
    if annotation.startswith("dict[str"):  # model -> id or count: by value
        return dict, lambda d: tuple(sorted(d.items(), key=_SECOND) if len(d) > 1 else d.items())
    if annotation.startswith("dict"):  # id -> anything: by id
        return dict, lambda d: tuple(sorted(d.items()) if len(d) > 1 else d.items())
    if annotation.startswith("set[tuple[str"):  # (model, id): by id
        return set, lambda x: tuple(sorted(x, key=_SECOND) if len(x) > 1 else x)
    if annotation.startswith("set"):
        return set, lambda x: tuple(sorted(x) if len(x) > 1 else x)
    return None, None


_SECOND = operator.itemgetter(1)


_FREEZERS = {f.name: _freezer(str(f.type)) for f in dataclasses.fields(Tracked)}
_TRACKED_FIELDS = tuple(_FREEZERS)


# The fields are Tracked's, read off the class, so that a field added there is in the snapshot
# at once; a type checker cannot follow a NamedTuple made at run time (hence the ignore).
class MonitorState(NamedTuple("_MonitorState", [(f, Any) for f in (*_TRACKED_FIELDS, "obligations")])):  # type: ignore[misc]
    """The monitor's snapshot: every field of :class:`Tracked`, frozen, then the open obligations."""

    __slots__ = ()
    __repr__ = tuple.__repr__  # the checker hashes the text of every state: the short form is cheaper

    if TYPE_CHECKING:  # the one field read by name
        @property
        def obligations(self) -> tuple[tuple[tuple[Any, int], ...], ...]: ...


_FROZEN = tuple((name, freeze) for name, (_, freeze) in _FREEZERS.items())
_THAWED = tuple((i, name, kind) for i, (name, (kind, _)) in enumerate(_FREEZERS.items()) if kind is not None)


def _freeze_tracked(t: Tracked) -> list[Any]:
    values = vars(t)
    return [freeze(values[name]) if freeze is not None else values[name] for name, freeze in _FROZEN]


def _thaw_tracked(values: Any) -> Tracked:
    t = Tracked(*values[:len(_FROZEN)])  # the immutable fields as they are
    fields = vars(t)
    for i, name, kind in _THAWED:  # the containers as fresh mutable copies
        fields[name] = kind(values[i])
    return t


def _sorted_obligations(open_: dict[Any, int] | None) -> tuple[tuple[Any, int], ...]:
    if not open_:
        return ()
    if len(open_) < 2:
        return tuple(open_.items())
    return tuple(sorted(open_.items(), key=_obligation_order))


def _obligation_order(item: tuple[Any, int]) -> tuple[tuple[str, Any], ...]:
    """Sort obligation keys by the kind and value of their parts: stable under renumbering ids."""
    key = item[0]
    parts = key if isinstance(key, tuple) else (key,)
    return tuple((type(p).__name__, int(p)) if isinstance(p, int) else (type(p).__name__, str(p))
                 for p in parts)


def _describe(x: Any) -> str:
    if x is None:
        return "end of step"
    if hasattr(x, "to_dict"):
        d = x.to_dict()
        kind = d.pop("kind")
        args = ", ".join(f"{k}={v!r}" for k, v in d.items() if v not in (None, ""))
        return f"{kind}({args})"
    return repr(x)
