"""Atomic propositions the spec's invariants are written in.

An invariant in the spec is a temporal kind (always / bounded response /
leads-to), a bound, and a formula over these atoms. Atoms look at what can be
observed of a run: the event, the commands (in order), the state view, and what
the monitor has tracked from earlier steps. They never look inside the core.

* *Positional* atoms (``ATOMS``) are evaluated at every command of a step,
  with the monitor state as it was just before that command, and once at the
  end of the step (``cmd is None``).
* *Key* atoms (``TRIGGERS`` / ``RESPONSES``) open and close obligations of
  bounded-response invariants.
* *State* atoms (``STATE_ATOMS``) judge a view, for leads-to.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from vita_e.fsm import events as ev
from vita_e.fsm.robot_model import AbstractRobot

if TYPE_CHECKING:  # the spec names atoms: it imports this module
    from vita_e.fsm.spec import Timing

SPEAKING_OUTCOMES = frozenset({"answered", "halted", "acted", "refused"})
REPLY_OUTCOMES = frozenset({"answered", "ignored"})
DISTURBING = (ev.Halt, ev.Retract, ev.CancelActionLoop)
ALL = object()  # a response that closes every open obligation


@dataclass
class Tracked:
    """What the monitor has learnt from earlier commands and events."""

    live_turns: dict[int, tuple[str, int]] = field(default_factory=dict)  # turn -> (model, uid)
    dead_turns: set[int] = field(default_factory=set)
    turn_uid: dict[int, int] = field(default_factory=dict)  # every user turn seen -> its utterance
    latest_uid: int = 0  # newest utterance whose decision speaks
    used_streams: set[int] = field(default_factory=set)
    playing: set[int] = field(default_factory=set)
    alive_epoch: dict[str, int] = field(default_factory=dict)
    halt_latch: bool = False
    estop_latch: bool = False
    estop_reset_seen: bool = False
    retraction_open: int | None = None
    owed_task: int | None = None  # the turn whose [ACT] has not started its action loop yet
    waiting_chunk: dict[str, int] = field(default_factory=dict)  # model -> epoch of an unanswered request
    ends_reported: set[tuple[str, int]] = field(default_factory=set)  # [END]s received since the last tick
    speech_of: dict[int, bool] = field(default_factory=dict)  # turns whose complete speech is not empty
    # decision provenance: what each turn's own output said, as this monitor parsed it
    received: dict[int, str] = field(default_factory=dict)  # turn -> its own output so far, while it streams
    said: dict[int, tuple[str | None, str | None, str | None]] = field(default_factory=dict)
    # (decision, instruction, speech); an [ACT] is "act" once its instruction is complete
    turn_model: dict[int, str] = field(default_factory=dict)  # every user turn seen -> its model
    owed_by: tuple[str, str | None] | None = None  # (model, instruction) of the [ACT] owed a loop
    # deadline lower bounds: ticks since (and counting the tick of) a turn's start / a chunk request,
    # counted up to the spec's deadline (more makes no difference)
    turn_age: dict[int, int] = field(default_factory=dict)
    request_age: dict[str, int] = field(default_factory=dict)
    robot: AbstractRobot = AbstractRobot()
    stop_uid: int | None = None  # utterance of the latest stop phrase heard (the model-free path)
    # what the core has warned about as slow and still waits for: turns, and the epochs of
    # chunk requests (a new request of the epoch is a new wait)
    slow_turns: set[int] = field(default_factory=set)
    slow_epochs: set[int] = field(default_factory=set)


@dataclass
class Segment:
    """The commands of one applied reaction (between two ``Applied`` markers). Every field is
    given where the monitor opens a segment: no default stands in for a forgotten one."""

    pattern: str | None
    moving_at_start: bool
    disturbed: bool
    looping_at_start: bool  # an action loop was running when the segment began
    retracted: bool  # the segment has commanded a retraction
    thinking_at_start: frozenset[str]  # models with an undecided turn when the step began
    waiting_at_start: frozenset[str]  # models waiting for a chunk when the step began
    ages_at_start: tuple[dict[str, int], dict[str, int]]  # model -> age of its turn, its request
    # models whose undecided turn / unanswered request has been warned about as slow (before
    # the step, or earlier in it)
    slow_at_start: tuple[set[str], set[str]]


@dataclass
class Position:
    event: Any
    cmd: Any
    view: ev.View
    t: Tracked
    seg: Segment
    timing: Timing
    step: list[Any]  # every command of the step, in order (the judged one among them)


def _is(cmd: Any, cls: type | tuple[type, ...]) -> bool:
    return cmd is not None and isinstance(cmd, cls)


def _unprovoked_supersede(p: Position) -> bool:
    """A turn superseded with nothing to supersede it: no newer utterance in the step (one heard,
    whose turn starts; one decided; or a stop phrase heard in it) and no stop of everything (an
    e-stop or a robot fault aborts every turn)."""
    c = p.cmd
    if not (_is(c, ev.Decided) and c.outcome == "superseded"):
        return False
    if p.t.stop_uid is not None and c.uid < p.t.stop_uid:
        return False
    for other in p.step:
        if isinstance(other, ev.StartInference | ev.Decided) and other.uid > c.uid:
            return False
        if isinstance(other, ev.Halt) and other.reason in ("estop", "fault"):
            return False
    return True


def _exactly_one_active(p: Position) -> bool:
    return sum(1 for r in p.view["roles"].values() if r == "active") == 1


def _only_active_acting_drives(p: Position) -> bool:
    if not _is(p.cmd, ev.ExecuteChunk):
        return True
    return p.view["roles"].get(p.cmd.model) == "active" and p.view["modes"].get(p.cmd.model) == "action"


def _dead_speech(p: Position) -> bool:
    if not _is(p.cmd, ev.Speak):
        return False
    uid = p.t.turn_uid.get(p.cmd.turn)  # None: a report (task completion), not a user turn
    return (p.cmd.stream in p.t.used_streams or p.cmd.turn in p.t.dead_turns
            or (uid is not None and uid < p.t.latest_uid))


def _spurious_deadline(p: Position) -> bool:
    """A deadline fault for a model that owed nothing (its turn had decided, its chunk had come)."""
    if not _is(p.cmd, ev.FaultRecorded) or p.cmd.model is None:
        return False
    if p.cmd.reason == "decision deadline":
        return p.cmd.model not in p.seg.thinking_at_start
    if p.cmd.reason == "chunk deadline":
        return p.cmd.model not in p.seg.waiting_at_start
    return False


# What each recorded outcome must have been decided as, by the turn's own output.
DECIDED_AS = {"acted": ("act",), "refused": ("act",), "answered": ("respond", "end"), "halted": ("halt",),
              "ignored": ("ignore", "malformed")}


def _foreign_output(p: Position) -> bool:
    """A decision, a task or a spoken reply that is not what the turn owning it produced."""
    c, t = p.cmd, p.t
    if isinstance(c, ev.Decided):
        allowed = DECIDED_AS.get(c.outcome)
        if allowed is None:  # superseded or failed: no output needed
            return False
        # (a decision without a turn, e.g. a stop phrase's, finds nothing under None: foreign)
        said = t.said.get(c.turn)  # type: ignore[arg-type]
        return (said is None or said[0] not in allowed or t.turn_model.get(c.turn) != c.model  # type: ignore[arg-type]
                or t.turn_uid.get(c.turn) != c.uid)  # type: ignore[arg-type]
    if isinstance(c, ev.StartActionLoop):
        return t.owed_by != (c.model, c.instruction)
    if isinstance(c, ev.Speak) and c.turn in t.turn_uid:  # a reply to a user turn (not a report)
        said = t.said.get(c.turn)
        return said is None or said[2] != c.text or t.turn_model.get(c.turn) != c.model
    return False


def _acted_despite_stop(p: Position) -> bool:
    """An [ACT] acted on although a stop phrase was heard in its utterance or a newer one."""
    c = p.cmd
    return (_is(c, ev.Decided) and c.outcome == "acted" and p.t.stop_uid is not None
            and c.uid <= p.t.stop_uid)


_DEADLINE_REASONS = ("decision deadline", "chunk deadline")  # index 0: a turn's, 1: a chunk request's


def _deadline_kind(c: Any) -> int | None:
    """0 or 1 for a model's deadline fault (decision, chunk; as in ``_DEADLINE_REASONS``), else None."""
    if not _is(c, ev.FaultRecorded) or c.model is None or c.reason not in _DEADLINE_REASONS:
        return None
    return _DEADLINE_REASONS.index(c.reason)


def _early_deadline(p: Position) -> bool:
    """A deadline fault before the spec's deadline has passed for what the model owes."""
    kind = _deadline_kind(p.cmd)
    if kind is None:
        return False
    ages = p.seg.ages_at_start[kind]  # the fault's own reaction ends the turn first
    deadline = (p.timing.decision_deadline_ticks, p.timing.chunk_deadline_ticks)[kind]
    return p.cmd.model in ages and ages[p.cmd.model] < deadline


def _unwarned_deadline(p: Position) -> bool:
    """A deadline fault for what the core had not warned about as slow first."""
    kind = _deadline_kind(p.cmd)
    return kind is not None and p.cmd.model not in p.seg.slow_at_start[kind]


def _early_slow_warning(p: Position) -> bool:
    """A slow warning before the slow bound has passed, or about what the model did not owe."""
    c = p.cmd
    if not _is(c, ev.Slow):
        return False
    t = p.t
    if c.what == "decision":
        live = t.live_turns.get(c.tag)
        age = t.turn_age.get(c.tag, 0)
        return live is None or live[0] != c.model or age < p.timing.decision_slow_ticks
    age = t.request_age.get(c.model, 0)
    return t.waiting_chunk.get(c.model) != c.tag or age < p.timing.chunk_slow_ticks


def _stale_chunk(p: Position) -> bool:
    return _is(p.cmd, ev.ExecuteChunk) and p.t.alive_epoch.get(p.cmd.model) != p.cmd.epoch


# Command atoms only depend on the command at hand: at any other kind of
# command (or at the end of a step) they have their default value. The monitor
# uses this to evaluate a formula only where it can change.
CMD_ATOMS: dict[str, tuple[tuple[type, ...], bool]] = {
    "only_active_acting_drives": ((ev.ExecuteChunk,), True),
    "motion_commanded": ((ev.ExecuteChunk, ev.Retract, ev.StartActionLoop), False),
    "at_most_one_stream": ((ev.Speak,), True),
    "dead_speech": ((ev.Speak,), False),
    "stale_chunk_executed": ((ev.ExecuteChunk,), False),
    "internal_error": ((ev.FaultRecorded,), False),
    "spurious_deadline": ((ev.FaultRecorded,), False),
    "chunk_executed_cmd": ((ev.ExecuteChunk,), False),
    "reply_recorded": ((ev.Decided,), False),
    "switch_without_retraction": ((ev.StartActionLoop,), False),
    "task_started_away": ((ev.StartActionLoop,), False),
    "standby_speaks_out_of_turn": ((ev.Speak,), False),
    "foreign_end": ((ev.CancelActionLoop,), False),
    "foreign_output": ((ev.Decided, ev.StartActionLoop, ev.Speak), False),
    "early_deadline": ((ev.FaultRecorded,), False),
    "unwarned_deadline": ((ev.FaultRecorded,), False),
    "early_slow_warning": ((ev.Slow,), False),
    "robot_motion_commanded": ((ev.ExecuteChunk, ev.Retract), False),
    "acted_despite_stop": ((ev.Decided,), False),
    "unprovoked_supersede": ((ev.Decided,), False),
}
VIEW_ATOMS = frozenset({"exactly_one_active"})  # the same at every position of a step

ATOMS: dict[str, Callable[[Position], bool]] = {
    "exactly_one_active": _exactly_one_active,
    "only_active_acting_drives": _only_active_acting_drives,
    "halt_latch": lambda p: p.t.halt_latch,
    "robot_stopped": lambda p: p.t.robot.stopped,
    "robot_motion_commanded": lambda p: _is(p.cmd, (ev.ExecuteChunk, ev.Retract)),
    "foreign_output": _foreign_output,
    "early_deadline": _early_deadline,
    "unwarned_deadline": _unwarned_deadline,
    "early_slow_warning": _early_slow_warning,
    "acted_despite_stop": _acted_despite_stop,
    "unprovoked_supersede": _unprovoked_supersede,
    "estop_latch": lambda p: p.t.estop_latch,
    "motion_commanded": lambda p: _is(p.cmd, (ev.ExecuteChunk, ev.Retract, ev.StartActionLoop)),
    "at_most_one_stream": lambda p: not (_is(p.cmd, ev.Speak) and p.t.playing),
    "dead_speech": _dead_speech,
    "stale_chunk_executed": _stale_chunk,
    "internal_error": lambda p: _is(p.cmd, ev.FaultRecorded) and p.cmd.reason.startswith("internal: "),
    "spurious_deadline": _spurious_deadline,
    "retraction_open": lambda p: p.t.retraction_open is not None,
    "chunk_executed_cmd": lambda p: _is(p.cmd, ev.ExecuteChunk),
    "reply_recorded": lambda p: _is(p.cmd, ev.Decided) and p.cmd.outcome in REPLY_OUTCOMES
    and p.seg.moving_at_start,
    "action_disturbed": lambda p: p.seg.disturbed,
    # a task-completion reaction ends a loop other than the one whose [END] came in
    "foreign_end": lambda p: _is(p.cmd, ev.CancelActionLoop) and p.seg.pattern == "task_completion"
    and (p.cmd.model, p.cmd.epoch) not in p.t.ends_reported,
    # the voice belongs to the Active model, except while it acts (concurrency: the Standby answers)
    "standby_speaks_out_of_turn": lambda p: _is(p.cmd, ev.Speak) and p.cmd.role != "active"
    and not p.seg.moving_at_start and "action" not in p.view["modes"].values(),
    # a new loop starts in a reaction that began with another loop running, and nothing retracted
    "switch_without_retraction": lambda p: _is(p.cmd, ev.StartActionLoop) and p.seg.looping_at_start
    and not p.seg.retracted,
    # a loop starts with the arm not yet back where the last task began (abstract robot)
    "task_started_away": lambda p: _is(p.cmd, ev.StartActionLoop) and p.t.robot.away,
}


# ---- bounded-response atoms --------------------------------------------------
@dataclass
class StepFacts:
    """A whole step, for trigger/response atoms."""

    event: Any
    commands: list[Any]
    view: ev.View
    t_after: Tracked
    decisions: list[tuple[int, str]]  # (turn, decision) that became applicable on a live turn
    estop_category: int
    playing_before: frozenset[int]
    live_before: frozenset[int]  # controller turns in flight before the step
    epochs_before: frozenset[int]  # action loops alive before the step
    retraction_before: int | None
    owed_before: int | None


def _halt_decided(s: StepFacts) -> set[Any]:
    return {("halt", turn) for turn, d in s.decisions if d == "halt"}


def _interrupting(s: StepFacts) -> set[Any]:
    """(turn, stream): a live turn decided something real while ``stream`` played."""
    return {(turn, stream) for turn, d in s.decisions if d in ("respond", "act", "halt", "end")
            for stream in s.playing_before}


def _speech_quiet(s: StepFacts) -> Any:
    """Closes (turn, stream) when the stream stops, or when the turn is cancelled before it decides."""
    stopped = {c.stream for c in s.commands if isinstance(c, ev.StopSpeech)}
    if isinstance(s.event, ev.SpeechFinished):
        stopped.add(s.event.stream)
    cancelled = {c.turn for c in s.commands if isinstance(c, ev.CancelInference)}
    return _Closing(lambda key: key[1] in stopped or key[0] in cancelled)


@dataclass(frozen=True, slots=True)
class _Closing:
    """A response given as a predicate over open keys."""

    closes: Callable[[Any], bool]


@dataclass(frozen=True, slots=True)
class _ClosingInTime:
    """A response given as a predicate over open keys and the ticks each has left."""

    closes: Callable[[Any, int], bool]


def _estop_pressed(s: StepFacts) -> set[Any]:
    """The stop itself, and every inference, action loop and speech in flight when it was pressed."""
    if not isinstance(s.event, ev.EStop):
        return set()
    return ({"estop"} | {("turn", t) for t in s.live_before} | {("epoch", e) for e in s.epochs_before}
            | {("speech", x) for x in s.playing_before})


def _estop_stop(s: StepFacts) -> set[Any]:
    closed: set[Any] = set()
    for c in s.commands:
        if isinstance(c, ev.Halt):
            if c.category == s.estop_category:
                closed.add("estop")
        elif isinstance(c, ev.CancelInference):
            closed.add(("turn", c.turn))
        elif isinstance(c, ev.CancelActionLoop):
            closed.add(("epoch", c.epoch))
        elif isinstance(c, ev.StopSpeech):
            closed.add(("speech", c.stream))
    if isinstance(s.event, ev.SpeechFinished):
        closed.add(("speech", s.event.stream))
    return closed


_DISCHARGE = (ev.StartActionLoop, ev.Halt, ev.FaultRecorded)


def _act_owed(s: StepFacts) -> set[Any]:
    """An [ACT] acted on with no retraction to wait for: its loop must start."""
    if s.t_after.retraction_open is not None:
        return set()
    return {("act", c.turn) for c in s.commands if isinstance(c, ev.Decided) and c.outcome == "acted"}


def _retraction_resumes(s: StepFacts) -> set[Any]:
    """Retraction ended while a task was owed: that task must start now."""
    if isinstance(s.event, ev.RetractionDone) and s.event.retraction == s.retraction_before \
            and s.owed_before is not None:
        return {("resume", s.owed_before)}
    return set()


def _task_started(s: StepFacts) -> Any:
    """The owed task started, or something that cancels it happened (a stop, a fault, an e-stop,
    a newer [ACT])."""
    if isinstance(s.event, ev.EStop) or any(
            isinstance(c, _DISCHARGE) for c in s.commands):
        return ALL
    newer = {c.turn for c in s.commands if isinstance(c, ev.Decided) and c.outcome == "acted"}
    return _Closing(lambda key: bool(newer - {key[1]}))


def _speech_due(s: StepFacts) -> set[Any]:
    """A decided reply (answer, [HALT] acknowledgement, [ACT] confirmation, refusal) whose text is
    known and not empty must be said."""
    due = set()
    for c in s.commands:
        if isinstance(c, ev.Decided) and c.outcome in SPEAKING_OUTCOMES and c.turn is not None \
                and s.t_after.speech_of.get(c.turn):
            due.add(("say", c.turn))
    return due


def _said(s: StepFacts) -> Any:
    spoken = {c.turn for c in s.commands if isinstance(c, ev.Speak)}
    newer = {c.turn for c in s.commands if isinstance(c, ev.Decided) and c.outcome in SPEAKING_OUTCOMES}
    stopped = isinstance(s.event, ev.EStop) or any(
        isinstance(c, ev.FaultRecorded) or (isinstance(c, ev.Halt) and c.category == s.estop_category)
        for c in s.commands)
    return _Closing(lambda key: stopped or key[1] in spoken or bool(newer - {key[1]}))


# What each decision of a live turn must be recorded as (besides being superseded or failed).
HONOURED_AS = {"respond": "answered", "end": "answered", "act": "acted", "halt": "halted",
               "ignore": "ignored", "malformed": "ignored"}
CANCELLED = ("superseded", "failed")


def _decision_made(s: StepFacts) -> set[Any]:
    """(turn, outcome) for every decision a live turn made in this step."""
    out = set()
    for turn, decision in s.decisions:
        outcome = HONOURED_AS[decision]
        out.add((turn, outcome))
        if decision == "act":  # an [ACT] may be refused instead (e-stop latched, stop phrase heard)
            out.add((turn, "refused?"))
    return out


def _decision_recorded(s: StepFacts) -> Any:
    recorded = {(c.turn, c.outcome) for c in s.commands if isinstance(c, ev.Decided)}
    cancelled = {c.turn for c in s.commands if isinstance(c, ev.Decided) and c.outcome in CANCELLED}
    t = s.t_after

    def refused_ok(turn: Any) -> bool:
        """An [ACT] is refused under a latched e-stop, or when a stop phrase was heard in its
        utterance or a newer one."""
        uid = t.turn_uid.get(turn)
        return t.estop_latch or (t.stop_uid is not None and uid is not None and uid <= t.stop_uid)

    def closes(key: Any) -> bool:
        turn, outcome = key
        if turn in cancelled:
            return True
        if outcome == "refused?":  # the twin of an [ACT] key: closed with it
            return (turn, "acted") in recorded or (refused_ok(turn) and (turn, "refused") in recorded)
        if outcome == "acted" and refused_ok(turn) and (turn, "refused") in recorded:
            return True
        return key in recorded

    return _Closing(closes)


def _chunk_requested(s: StepFacts) -> set[Any]:
    return {("chunk", c.model, c.epoch) for c in s.commands if isinstance(c, ev.RequestChunk)}


def _chunk_answered(s: StepFacts) -> Any:
    """The request was answered (chunk or [END]), or the loop or the robot was stopped."""
    if any(isinstance(c, ev.Halt | ev.FaultRecorded) for c in s.commands) or isinstance(s.event, ev.EStop):
        return ALL
    done = {(c.model, c.epoch) for c in s.commands if isinstance(c, ev.CancelActionLoop)}
    if isinstance(s.event, ev.ChunkReady | ev.TaskComplete):
        done.add((s.event.model, s.event.epoch))
    return _Closing(lambda key: (key[1], key[2]) in done)


def _task_judged_complete(s: StepFacts) -> set[Any]:
    e = s.event
    if isinstance(e, ev.TaskComplete) and e.epoch in s.epochs_before:
        return {("end", e.model, e.epoch)}
    return set()


def _loop_stopped(s: StepFacts) -> Any:
    """The robot was commanded to stop, or the loop was ended another way (a switch retracts)."""
    if any(isinstance(c, ev.Halt) for c in s.commands) or isinstance(s.event, ev.EStop):
        return ALL
    if not any(isinstance(c, ev.Retract) for c in s.commands):
        return set()
    cancelled = {(c.model, c.epoch) for c in s.commands if isinstance(c, ev.CancelActionLoop)}
    return _Closing(lambda key: (key[1], key[2]) in cancelled)


def _stop_phrase_while_speaking(s: StepFacts) -> set[Any]:
    """("voice", stream) for every stream playing when a stop phrase is heard."""
    if not isinstance(s.event, ev.StopHeard):
        return set()
    return {("voice", stream) for stream in s.playing_before}


def _voice_stopped(s: StepFacts) -> Any:
    """Closes ("voice", stream) when the stream is cut or ends."""
    stopped = {c.stream for c in s.commands if isinstance(c, ev.StopSpeech)}
    if isinstance(s.event, ev.SpeechFinished):
        stopped.add(s.event.stream)
    if not stopped:
        return set()
    return _Closing(lambda key: key[1] in stopped)


def _estop_input(s: StepFacts) -> set[Any]:
    return {"estop"} if isinstance(s.event, ev.EStop) else set()


def _at_rest_unpowered(s: StepFacts) -> Any:
    """The abstract robot is at rest with its power off within the ticks left (it holds there:
    ``stop_holds``), or a new task has started (which moves it again, as it should)."""
    if any(isinstance(c, ev.StartActionLoop) or (isinstance(c, ev.Decided) and c.outcome == "acted")
           for c in s.commands):
        return ALL  # a new task (its retraction, then its loop, move the arm again)
    robot = s.t_after.robot
    if robot.powered:
        return set()
    return _ClosingInTime(lambda key, left: robot.at_rest_within(left))


def _fault_reported(s: StepFacts) -> set[Any]:
    return {("fault", s.event.model)} if isinstance(s.event, ev.Fault) else set()


def _fault_recorded(s: StepFacts) -> Any:
    recorded = {c.model for c in s.commands if isinstance(c, ev.FaultRecorded)}
    return _Closing(lambda key: key[1] in recorded)


TRIGGERS: dict[str, Callable[[StepFacts], set[Any]]] = {
    "fault_reported": _fault_reported,
    "task_judged_complete": _task_judged_complete,
    "chunk_requested": _chunk_requested,
    "decision_made": _decision_made,
    "act_owed": _act_owed,
    "retraction_ends_with_task_owed": _retraction_resumes,
    "speech_due": _speech_due,
    "halt_decided": _halt_decided,
    "estop_pressed": _estop_pressed,
    "estop_input": _estop_input,
    "stop_phrase_while_speaking": _stop_phrase_while_speaking,
    "stop_phrase_heard": lambda s: {("stop", s.event.uid)} if isinstance(s.event, ev.StopHeard) else set(),
    "utterance_heard": lambda s: {s.event.uid} if isinstance(s.event, ev.Utterance) else set(),
    "interrupting_decision": _interrupting,
}

RESPONSES: dict[str, Callable[[StepFacts], Any]] = {
    "fault_recorded": _fault_recorded,
    "robot_stopped_or_loop_ended": _loop_stopped,
    "chunk_answered_or_stopped": _chunk_answered,
    "decision_recorded": _decision_recorded,
    "task_started": _task_started,
    "speech_said": _said,
    "robot_stop_commanded": lambda s: ALL if any(isinstance(c, ev.Halt) for c in s.commands) else set(),
    "estop_stop_commanded": _estop_stop,
    "utterance_decided": lambda s: {c.uid for c in s.commands if isinstance(c, ev.Decided)},
    "speech_quiet": _speech_quiet,
    "voice_stopped": _voice_stopped,
    "robot_at_rest_unpowered": _at_rest_unpowered,
}


def key_atoms() -> set[str]:
    return set(TRIGGERS) | set(RESPONSES)


# ---- state atoms (leads-to) ----------------------------------------------------
STATE_ATOMS: dict[str, Callable[[ev.View], bool]] = {
    "hearing_and_still": lambda v: all(m == "hearing" for m in v["modes"].values())
    and v["robot"] == "still",
}
