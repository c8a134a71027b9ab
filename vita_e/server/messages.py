"""The wire messages between the VITA-E server and its clients, one pydantic model each.

Every message is a msgpack map with a ``kind``; :func:`parse_client` and
:func:`parse_server` validate a decoded frame into one of these (``ProtocolError``
otherwise). ``docs/protocol.schema.json`` is generated from them
(``vita-e protocol schema``) and a test keeps it in step.

A map without ``kind`` that has ``observation/state`` is an openpi policy request
(:class:`OpenpiRequest`): the same server answers openpi's ``WebsocketClientPolicy``.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    PlainSerializer,
    PlainValidator,
    TypeAdapter,
    ValidationError,
    WithJsonSchema,
)

from vita_e.server.wire import ProtocolError

PROTOCOL_VERSION = "1"


def _as_array(v: Any) -> np.ndarray:
    if not isinstance(v, np.ndarray):
        raise ValueError("expected an array ({'__ndarray__': true, 'data', 'dtype', 'shape'})")
    return v


NDArray = Annotated[
    Any,
    PlainValidator(_as_array),
    PlainSerializer(lambda a: a, return_type=Any),
    WithJsonSchema({
        "type": "object",
        "description": "a numpy array as openpi's msgpack_numpy encodes it",
        "properties": {"__ndarray__": {"const": True}, "data": {"type": "string",
                                                              "contentEncoding": "binary"},
                       "dtype": {"type": "string", "examples": ["<f4", "|u1"]},
                       "shape": {"type": "array", "items": {"type": "integer", "minimum": 0}}},
        "required": ["__ndarray__", "data", "dtype", "shape"],
    }),
]
ModelName = Literal["I", "II"]
Text = Annotated[str, Field(max_length=2000)]


class _Msg(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, arbitrary_types_allowed=True)


# ---- client -> server ---------------------------------------------------------------
class Hello(_Msg):
    """First message of a VITA-E client: which role it wants."""

    kind: Literal["hello"] = "hello"
    role: Literal["robot", "observer"]
    client: Text = ""
    protocol_version: str = PROTOCOL_VERSION


class ObservationMsg(_Msg):
    """The robot's camera images and proprioceptive state at one client tick."""

    kind: Literal["observation"] = "observation"
    tick: int = Field(ge=0)
    timestamp: float  # client monotonic seconds
    state: NDArray
    velocity: NDArray
    images: dict[str, NDArray] = Field(default_factory=dict, max_length=8)
    mode: Text = "ready"
    stopped: bool = True


class ReportItem(_Msg):
    """Something the robot did this tick (the server's core turns it into an event)."""

    type: Literal["chunk_executed", "retraction_done", "fault", "task_success", "local_stop"]
    model: ModelName | None = None
    epoch: int | None = None
    index: int | None = None
    retraction: int | None = None
    category: int | None = None
    detail: Text = ""


class Report(_Msg):
    """Sent every client tick: the robot's state (the server's heartbeat from the robot)."""

    kind: Literal["report"] = "report"
    tick: int = Field(ge=0)
    timestamp: float
    mode: Text = "ready"
    stopped: bool = True
    moved: bool = False
    speed: float = 0.0
    executing: bool = False  # a chunk is in the client's buffer
    items: list[ReportItem] = Field(default_factory=list, max_length=64)


class UtteranceMsg(_Msg):
    """The user finished saying ``text`` (``audio``: raw frames for a future ASR front end)."""

    kind: Literal["utterance"] = "utterance"
    id: Text = ""  # the client's id; the server's ack names it
    text: Text
    audio: NDArray | None = None
    sample_rate: int | None = Field(default=None, gt=0)


class EStopMsg(_Msg):
    """The e-stop input was pressed (or reset). The client has already stopped locally."""

    kind: Literal["estop"] = "estop"
    action: Literal["press", "reset"] = "press"


ClientMessage = Annotated[Hello | ObservationMsg | Report | UtteranceMsg | EStopMsg,
                          Field(discriminator="kind")]


class OpenpiRequest(BaseModel):
    """openpi's policy protocol: ``observation/image``, ``observation/state``, ``prompt``."""

    model_config = ConfigDict(extra="allow", arbitrary_types_allowed=True,
                              populate_by_name=True)

    image: NDArray = Field(alias="observation/image")
    state: NDArray = Field(alias="observation/state")
    prompt: Text


# ---- server -> client ---------------------------------------------------------------
class Metadata(_Msg):
    """Sent on connect (openpi clients read it as the policy's metadata)."""

    kind: Literal["metadata"] = "metadata"
    server: str = "vita-e"
    protocol_version: str = PROTOCOL_VERSION
    spec_version: str
    embodiment: str
    action_dim: int
    state_dim: int
    chunk_size: int
    control_hz: float
    observation_hz: float  # send observations at this rate
    image_shape: list[int]
    cameras: list[str]
    watchdog_ticks: int  # the server is never silent longer than this many ticks
    max_message_bytes: int
    rate_limit_per_s: float
    policies: list[str] = ["vita-e", "openpi"]
    multi_client_policy: str = "one robot client; later robot clients are refused; observers " \
                               "receive broadcasts only"


class TaskMsg(_Msg):
    """A new action loop: release a latched stop, remember this pose for retraction.
    ``stops_heard``: as for :class:`RetractMsg` (a task in flight does not restart a client
    that stopped on its own)."""

    kind: Literal["task"] = "task"
    model: ModelName
    epoch: int
    instruction: Text
    stops_heard: int = Field(0, ge=0)


class ChunkMsg(_Msg):
    """An action chunk, computed from the observation of client tick ``obs_tick``."""

    kind: Literal["chunk"] = "chunk"
    model: ModelName
    epoch: int
    index: int
    obs_tick: int
    actions: NDArray


class HaltMsg(_Msg):
    kind: Literal["halt"] = "halt"
    category: int = Field(ge=0, le=2)
    reason: Text


class RetractMsg(_Msg):
    """Retract along the action stack: a switch, or the start of a task acted on after a stop.

    ``stops_heard``: how many of the robot client's own stops (watchdog, untrusted message) the
    server had heard of when it commanded this. A client stopped on its own moves again only
    for a retraction commanded after the server knew of that stop, never for one in flight."""

    kind: Literal["retract"] = "retract"
    retraction: int
    stops_heard: int = Field(0, ge=0)


class CancelMsg(_Msg):
    """Drop what is left of this loop's chunk (no stop by itself)."""

    kind: Literal["cancel"] = "cancel"
    model: ModelName
    epoch: int


class SpeechMsg(_Msg):
    """A speech segment starts: its words leave at ``words_per_second``."""

    kind: Literal["speech"] = "speech"
    stream: int
    model: ModelName
    turn: int
    text: Text
    words_per_second: float


class SpeechAudioMsg(_Msg):
    """The audio of a speech segment (``--audio``), sent when espeak-ng has rendered it."""

    kind: Literal["speech_audio"] = "speech_audio"
    stream: int
    audio: NDArray  # int16 mono
    sample_rate: int


class SpeechCutMsg(_Msg):
    kind: Literal["speech_cut"] = "speech_cut"
    stream: int
    spoken: Text  # exactly the words out before the cut


class StateMsg(_Msg):
    """Every server tick: the machines' states (also the watchdog's heartbeat)."""

    kind: Literal["state"] = "state"
    tick: int
    states: dict[str, str]
    roles: dict[str, str]
    robot_attached: bool


class DecisionMsg(_Msg):
    """The core decided an utterance (its server uid, the client's id)."""

    kind: Literal["decision"] = "decision"
    uid: int
    id: Text = ""
    outcome: Text
    model: ModelName | None = None
    turn: int | None = None  # the turn whose output it was (its speech carries the same turn)


class NoticeMsg(_Msg):
    """What the core recorded that the robot's user should hear of as it happens: a model
    reported slow (a warning; the core waits on to its deadline) or a fault."""

    kind: Literal["notice"] = "notice"
    level: Literal["slow", "fault"]
    model: ModelName | None = None
    text: Text


class Ack(_Msg):
    kind: Literal["ack"] = "ack"
    id: Text
    uid: int


class ErrorMsg(_Msg):
    kind: Literal["error"] = "error"
    code: str
    message: Text


ServerMessage = Annotated[Metadata | TaskMsg | ChunkMsg | HaltMsg | RetractMsg | CancelMsg
                          | SpeechMsg | SpeechAudioMsg | SpeechCutMsg | StateMsg | DecisionMsg | NoticeMsg | Ack
                          | ErrorMsg, Field(discriminator="kind")]

_CLIENT = TypeAdapter(ClientMessage)
_SERVER = TypeAdapter(ServerMessage)


def _why(exc: ValidationError) -> str:
    e = exc.errors()[0]
    where = ".".join(str(p) for p in e["loc"]) or "message"
    return f"{where}: {e['msg']}"


def parse_client(obj: Any) -> BaseModel:
    """A decoded frame from a client -> its message (or an :class:`OpenpiRequest`)."""
    if not isinstance(obj, dict):
        raise ProtocolError("not_a_map", f"a message is a map, got {type(obj).__name__}")
    if "kind" not in obj:
        if "observation/state" in obj or "observation/image" in obj:
            try:
                return OpenpiRequest.model_validate(obj)
            except ValidationError as exc:
                raise ProtocolError("invalid", f"openpi request: {_why(exc)}") from None
        raise ProtocolError("no_kind", "a message needs a 'kind' (or openpi's observation/...)")
    kind = obj["kind"]
    if not isinstance(kind, str) or kind not in CLIENT_KINDS:
        raise ProtocolError("unknown_kind", f"unknown message kind {str(kind)[:40]!r}; "
                            f"expected one of {', '.join(CLIENT_KINDS)}")
    try:
        return _CLIENT.validate_python(obj)
    except ValidationError as exc:
        raise ProtocolError("invalid", f"{kind}: {_why(exc)}") from None


def parse_server(obj: Any) -> BaseModel:
    """A decoded frame from the server -> its message (the robot client uses this)."""
    if not isinstance(obj, dict) or "kind" not in obj:
        raise ProtocolError("no_kind", "a server message is a map with a 'kind'")
    try:
        return _SERVER.validate_python(obj)
    except ValidationError as exc:
        raise ProtocolError("invalid", f"{obj.get('kind')}: {_why(exc)}") from None


def to_wire(msg: BaseModel) -> dict[str, Any]:
    """The map to encode (arrays stay arrays; ``None`` fields are left out)."""
    return msg.model_dump(exclude_none=True, by_alias=True)


CLIENT_KINDS = ("hello", "observation", "report", "utterance", "estop")


def json_schema() -> dict[str, Any]:
    """The published schema of both directions (docs/protocol.schema.json)."""
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": f"VITA-E wire protocol v{PROTOCOL_VERSION} (msgpack frames)",
        "client_to_server": _CLIENT.json_schema(),
        "server_to_client": _SERVER.json_schema(),
        "openpi_request": OpenpiRequest.model_json_schema(by_alias=True),
    }


__all__ = ["parse_client", "parse_server", "to_wire", "json_schema", "PROTOCOL_VERSION",
           "Hello", "ObservationMsg", "Report", "ReportItem", "UtteranceMsg", "EStopMsg",
           "OpenpiRequest", "Metadata", "TaskMsg", "ChunkMsg", "HaltMsg", "RetractMsg",
           "CancelMsg", "SpeechMsg", "SpeechAudioMsg", "SpeechCutMsg", "StateMsg", "DecisionMsg", "NoticeMsg", "Ack",
           "ErrorMsg", "CLIENT_KINDS"]
