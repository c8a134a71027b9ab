"""Events into the core and commands out of it (frozen dataclasses, JSON round-trip).

Model identity is ``"I"`` or ``"II"``. Everything a model produces carries its
``turn`` (a controller inference) or ``epoch`` (an action loop); the core drops
what belongs to a turn or epoch that is no longer live.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar, Literal, TypedDict

ModelName = Literal["I", "II"]
MODELS: tuple[ModelName, ModelName] = ("I", "II")


def other_model(name: str) -> ModelName:
    return "II" if name == "I" else "I"


class View(TypedDict):
    """What the monitors may look at besides the commands (``Core.view``), by model name where
    per model. A trace records it as JSON, so it holds nothing JSON cannot."""

    states: dict[ModelName, str]  # the Hearing/Action machine's state
    roles: dict[ModelName, str]  # active or standby
    modes: dict[ModelName, str | None]  # hearing or action (a state the spec gives no mode: none)
    robot: str  # still, moving, retracting or halted
    stream: int | None  # the speech stream playing
    halt_latched: bool
    estop_latched: bool
    pending: int  # items queued in the core


class _Wire:
    kind: ClassVar[str]

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": self.kind}
        for f in dataclasses.fields(self):  # type: ignore[arg-type]  # every subclass is a dataclass
            value = getattr(self, f.name)
            out[f.name] = list(value) if isinstance(value, tuple) else value
        return out


# ---------------------------------------------------------------- events ----
@dataclass(frozen=True, slots=True)
class Utterance(_Wire):
    """A user utterance (already transcribed). ``uid`` orders utterances."""

    kind: ClassVar[str] = "utterance"
    uid: int
    text: str = ""


@dataclass(frozen=True, slots=True)
class ModelOutput(_Wire):
    """A piece of streamed controller output for one turn; ``final`` ends the stream."""

    kind: ClassVar[str] = "model_output"
    model: ModelName
    turn: int
    text: str
    final: bool = False


@dataclass(frozen=True, slots=True)
class SpeechFinished(_Wire):
    kind: ClassVar[str] = "speech_finished"
    stream: int


@dataclass(frozen=True, slots=True)
class ChunkReady(_Wire):
    """The action expert produced the chunk requested as ``index`` of ``epoch``."""

    kind: ClassVar[str] = "chunk_ready"
    model: ModelName
    epoch: int
    index: int


@dataclass(frozen=True, slots=True)
class ChunkExecuted(_Wire):
    kind: ClassVar[str] = "chunk_executed"
    model: ModelName
    epoch: int
    index: int


@dataclass(frozen=True, slots=True)
class TaskComplete(_Wire):
    """The acting model's progress check judged ``[END]`` for ``epoch``."""

    kind: ClassVar[str] = "task_complete"
    model: ModelName
    epoch: int
    text: str = ""


@dataclass(frozen=True, slots=True)
class RetractionDone(_Wire):
    kind: ClassVar[str] = "retraction_done"
    retraction: int


@dataclass(frozen=True, slots=True)
class Tick(_Wire):
    """One control period has passed. Everything since the last tick is applied now."""

    kind: ClassVar[str] = "tick"


@dataclass(frozen=True, slots=True)
class EStop(_Wire):
    """The e-stop input (button / API). No model is involved."""

    kind: ClassVar[str] = "estop"


@dataclass(frozen=True, slots=True)
class EStopReset(_Wire):
    kind: ClassVar[str] = "estop_reset"


@dataclass(frozen=True, slots=True)
class StopHeard(_Wire):
    """A stop phrase was heard in utterance ``uid`` by a detector that involves no model (the
    model-free stop path). It follows the utterance's own event; ``phrase`` is what matched."""

    kind: ClassVar[str] = "stop_heard"
    uid: int
    phrase: str = ""


@dataclass(frozen=True, slots=True)
class Fault(_Wire):
    """A worker raised or died (``model``), or the robot faulted (``model=None``)."""

    kind: ClassVar[str] = "fault"
    model: ModelName | None
    reason: str = ""


Event = (Utterance | ModelOutput | SpeechFinished | ChunkReady | ChunkExecuted | TaskComplete
         | RetractionDone | Tick | EStop | EStopReset | StopHeard | Fault)


# -------------------------------------------------------------- commands ----
@dataclass(frozen=True, slots=True)
class StartInference(_Wire):
    """Run the controller of ``model`` on ``text``; stream its output as ``turn``."""

    kind: ClassVar[str] = "start_inference"
    model: ModelName
    turn: int
    uid: int
    text: str
    context: str | None = None  # the current task, if the robot is acting


@dataclass(frozen=True, slots=True)
class CancelInference(_Wire):
    kind: ClassVar[str] = "cancel_inference"
    model: ModelName
    turn: int


@dataclass(frozen=True, slots=True)
class StartActionLoop(_Wire):
    """``model`` starts its action loop on ``instruction``: it will be asked for chunks."""

    kind: ClassVar[str] = "start_action_loop"
    model: ModelName
    epoch: int
    instruction: str


@dataclass(frozen=True, slots=True)
class RequestChunk(_Wire):
    kind: ClassVar[str] = "request_chunk"
    model: ModelName
    epoch: int
    index: int


@dataclass(frozen=True, slots=True)
class CancelActionLoop(_Wire):
    kind: ClassVar[str] = "cancel_action_loop"
    model: ModelName
    epoch: int


@dataclass(frozen=True, slots=True)
class ExecuteChunk(_Wire):
    """Send chunk ``index`` of ``epoch`` to the robot's buffer."""

    kind: ClassVar[str] = "execute_chunk"
    model: ModelName
    epoch: int
    index: int


@dataclass(frozen=True, slots=True)
class Halt(_Wire):
    """Stop the robot now with an IEC 60204-1 stop category; drop its chunk buffer."""

    kind: ClassVar[str] = "halt"
    category: int
    reason: str


@dataclass(frozen=True, slots=True)
class Retract(_Wire):
    """Retract along the action stack to the initial pose (``retraction`` tags it)."""

    kind: ClassVar[str] = "retract"
    retraction: int


@dataclass(frozen=True, slots=True)
class Speak(_Wire):
    """Say ``text`` on a new stream; ``role`` is the speaker's role when it starts."""

    kind: ClassVar[str] = "speak"
    stream: int
    model: ModelName
    turn: int
    text: str
    role: str = "active"


@dataclass(frozen=True, slots=True)
class StopSpeech(_Wire):
    kind: ClassVar[str] = "stop_speech"
    stream: int


@dataclass(frozen=True, slots=True)
class Decided(_Wire):
    """The record that utterance ``uid`` got its decision (``outcome``)."""

    kind: ClassVar[str] = "decided"
    uid: int
    outcome: str
    model: ModelName | None = None
    turn: int | None = None


@dataclass(frozen=True, slots=True)
class Applied(_Wire):
    """Trace marker: reaction ``reaction`` (of ``pattern``) applied; its commands follow."""

    kind: ClassVar[str] = "applied"
    reaction: str
    pattern: str
    model: ModelName | None = None


@dataclass(frozen=True, slots=True)
class Dropped(_Wire):
    """Trace record: output that belongs to no live turn/epoch was dropped."""

    kind: ClassVar[str] = "dropped"
    what: str
    model: ModelName | None
    tag: int | None
    reason: str


@dataclass(frozen=True, slots=True)
class Slow(_Wire):
    """Trace record: a model still owes what it was asked (``what``: its turn's decision or
    a requested chunk) after the spec's slow bound (``ticks``). A warning, not a fault: the
    core waits on up to the deadline, where it declares the model hung. ``tag``: the turn
    or the chunk's epoch."""

    kind: ClassVar[str] = "slow"
    model: ModelName
    what: Literal["decision", "chunk"]
    tag: int
    ticks: int


@dataclass(frozen=True, slots=True)
class FaultRecorded(_Wire):
    kind: ClassVar[str] = "fault_recorded"
    model: ModelName | None
    reason: str


Command = (StartInference | CancelInference | StartActionLoop | RequestChunk | CancelActionLoop
           | ExecuteChunk | Halt | Retract | Speak | StopSpeech | Decided | Applied | Dropped
           | Slow | FaultRecorded)

_EVENT_TYPES = {c.kind: c for c in (Utterance, ModelOutput, SpeechFinished, ChunkReady, ChunkExecuted,
                                     TaskComplete, RetractionDone, Tick, EStop, EStopReset, StopHeard,
                                     Fault)}
_COMMAND_TYPES = {c.kind: c for c in (StartInference, CancelInference, StartActionLoop, RequestChunk,
                                       CancelActionLoop, ExecuteChunk, Halt, Retract, Speak, StopSpeech,
                                       Decided, Applied, Dropped, Slow, FaultRecorded)}


def _from_dict(table: Mapping[str, type[Any]], data: Any, what: str) -> Any:
    if not isinstance(data, dict):
        raise ValueError(f"{what} must be an object, got {type(data).__name__}")
    kind = data.get("kind")
    cls = table.get(kind) if isinstance(kind, str) else None
    if cls is None:
        raise ValueError(f"unknown {what} kind {kind!r}")
    names = {f.name for f in dataclasses.fields(cls)}
    extra = set(data) - names - {"kind"}
    if extra:
        raise ValueError(f"{what} {kind!r} has unknown field(s) {sorted(extra)}")
    try:
        return cls(**{k: v for k, v in data.items() if k != "kind"})
    except TypeError as exc:
        raise ValueError(f"{what} {kind!r}: {exc}") from None


def event_from_dict(data: Any) -> Event:
    event: Event = _from_dict(_EVENT_TYPES, data, "event")  # an instance of a table's class
    return event


def command_from_dict(data: Any) -> Command:
    command: Command = _from_dict(_COMMAND_TYPES, data, "command")
    return command
