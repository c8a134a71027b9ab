"""The robot client: a fixed-rate loop that executes the server's chunks from a buffer.

Each tick (``1 / control_hz``, never waiting for the network):

1. apply the server messages that arrived (a ``halt`` stops the robot here, in the
   middle of a chunk; a chunk starts at its action for now: it was computed from the
   observation of tick ``obs_tick``);
2. the watchdog: a server silent longer than ``watchdog_ticks`` ticks, or a dropped
   connection, stops the robot here, on the client's own authority (category 2 for
   silence, 1 for a drop). The client then refuses every chunk until the server starts
   a *new* task (a ``task`` message, which needs a new instruction from the user);
3. the user's inputs: an utterance goes to the server; the e-stop stops the robot
   here first (no network in that path), then tells the server;
4. one action from the buffer (:class:`~vita_e.runtime.robot_driver.RobotDriver`, the
   same buffer as the in-process runtime);
5. a ``report`` (every tick, the server's heartbeat from the robot) and, at the rate
   the server asked for, an ``observation``.

A receiver thread reads frames and reconnects after a drop. Everything that happened
goes to :class:`ClientRecord` (``client_record.json``).
"""

from __future__ import annotations

import contextlib
import json
import logging
import queue
import ssl
import threading
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from pydantic import BaseModel
from websockets.exceptions import ConnectionClosed, InvalidStatus, WebSocketException
from websockets.sync.client import ClientConnection, connect

from vita_e.fsm import events as ev
from vita_e.robot.protocol import Observation, Robot, SnapshotCamera
from vita_e.runtime.camera import CameraThread
from vita_e.runtime.clock import (
    RealClock,
    freeze_heap,
    restore_switch_interval,
    set_switch_interval,
    thaw_heap,
)
from vita_e.runtime.robot_driver import RobotDriver, chunk_problem
from vita_e.scenario.schema import Step
from vita_e.server import messages as m
from vita_e.server.robot_view import RobotView
from vita_e.server.wire import ProtocolError, decode, encode

log = logging.getLogger("vita_e.client")


CLIENT_SWITCH_INTERVAL_S = 0.001  # the GIL switch interval while the loop runs (RuntimeConfig)
READY_WITHIN_S = 180.0  # a session whose models are not warm by then is an error (the first start compiles)


class ClientError(RuntimeError):
    """The client cannot go on (refused, wrong API key, incompatible server)."""


@dataclass(frozen=True)
class ClientConfig:
    url: str = "ws://127.0.0.1:8000"
    api_key: str | None = None
    watchdog_ticks: int | None = None  # None: the server's metadata value
    silence_stop_category: int = 2  # server silent: controlled stop, power kept
    drop_stop_category: int = 1  # connection dropped: controlled stop, then power off
    invalid_stop_category: int = 1  # a server message that is not valid (a bad chunk, a halt of an unknown category)
    reconnect: bool = True
    reconnect_every_s: float = 0.5
    connect_timeout_s: float = 5.0
    ensemble: int = 3
    echo: bool = False  # print what the robot says and does
    ca_file: str | None = None  # wss://: the CA (or self-signed certificate) to trust, PEM (None: the system's)


@dataclass
class ClientRecord:
    """What the client did and why (``client_record.json``)."""

    connects: list[dict[str, Any]] = field(default_factory=list)
    sent: list[dict[str, Any]] = field(default_factory=list)  # user inputs
    halts: list[dict[str, Any]] = field(default_factory=list)  # stops applied, with the cause
    watchdog: list[dict[str, Any]] = field(default_factory=list)
    chunks: int = 0
    refused_chunks: list[dict[str, Any]] = field(default_factory=list)
    tasks: list[dict[str, Any]] = field(default_factory=list)
    speech: list[dict[str, Any]] = field(default_factory=list)
    decisions: dict[str, str] = field(default_factory=dict)  # utterance id -> outcome
    decided_wall: dict[str, float] = field(default_factory=dict)  # id -> perf_counter
    at_rest: list[dict[str, Any]] = field(default_factory=list)  # robot stopped after a halt
    errors: list[dict[str, Any]] = field(default_factory=list)
    notices: list[dict[str, Any]] = field(default_factory=list)  # the server's slow warnings and faults
    verdicts: list[dict[str, Any]] = field(default_factory=list)  # a timeline's expectations, judged here
    reconnect_failures: list[dict[str, Any]] = field(default_factory=list)
    crash: dict[str, str] | None = None  # what ended the client before its run's end: error (and traceback)
    successes: list[dict[str, Any]] = field(default_factory=list)
    moved_ticks: list[int] = field(default_factory=list)  # ticks an action was executed
    ticks: int = 0
    late_ticks: int = 0

    def write(self, path: str | Path) -> Path:
        p = Path(path)
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(json.dumps(asdict(self), indent=1, default=str), encoding="utf-8")
        return p


# a decision that leaves an utterance without an answer or an action because its model failed
# (a fault, a deadline); a turn that a newer utterance superseded is the user's own doing
UNHEARD_OUTCOMES = ("failed",)


@dataclass(frozen=True, slots=True)
class _Invalid:
    """A server frame that failed validation, for the control loop to stop on."""

    code: str
    message: str


class _Decisions:
    """``record.decided(id)`` for the scenario timeline."""

    def __init__(self, client: RobotClient) -> None:
        self._client = client

    def decided(self, uid: int) -> str | None:
        return self._client.record.decisions.get(str(uid))


class RobotClient:
    """Drives ``robot`` from a VITA-E server; ``run`` is the control loop."""

    def __init__(self, robot: Robot, config: ClientConfig | None = None) -> None:
        self.robot = robot
        self.config = config or ClientConfig()
        self.driver = RobotDriver(robot, "immediate", ensemble=self.config.ensemble)
        self.record = ClientRecord()
        self.metadata: m.Metadata | None = None
        self.period = robot.control_period
        self.tick = 0
        self.t = 0.0
        self.states: dict[str, str] = {}
        self.roles: dict[str, str] = {}
        self.speaking_until = 0.0
        self.tripped = False
        self.own_stops = 0  # stops on its own in this session (the server hears of each, as a local_stop)
        self.estopped = False  # latched by the e-stop input, cleared by its reset only
        self.task: tuple[str, int] | None = None  # (model, epoch) whose chunks run
        self._monitor: Any = None
        self._ws: ClientConnection | None = None
        self._connected = threading.Event()
        self._drop_reason = ""
        self._armed = False
        self.ready_tick: int | None = None  # the tick of the session's first state: a timeline starts there
        self._last_heard = time.perf_counter()
        self._inbox: queue.SimpleQueue[BaseModel | _Invalid] = queue.SimpleQueue()
        self._report_items: list[m.ReportItem] = []  # sent with the next report
        self._awaiting_rest = False
        self._inputs: queue.SimpleQueue[tuple[str, str]] = queue.SimpleQueue()
        self._ids = 0
        self._label_of: dict[str, str] = {}  # utterance id -> the timeline's label for it
        # the run as seen from here, for judging a timeline's expectations (robot_view)
        self.view = RobotView(self.period)
        self._closing = threading.Event()
        self._fatal: str | None = None
        self._camera: CameraThread | None = None  # renders observations off the loop
        self._receiver: threading.Thread | None = None
        self._send_lock = threading.Lock()

    # ---- connection ------------------------------------------------------------------
    def connect(self) -> m.Metadata:
        """Open the connection, read the metadata, say hello as the robot."""
        headers = {"Authorization": f"Api-Key {self.config.api_key}"} if self.config.api_key \
            else None
        tls = None
        if self.config.url.startswith("wss://"):
            try:
                tls = ssl.create_default_context(cafile=self.config.ca_file)
            except (OSError, ssl.SSLError) as exc:
                raise ClientError(f"--ca-file {self.config.ca_file}: cannot load it "
                                  f"({getattr(exc, 'strerror', None) or exc})") from None
        try:
            ws = connect(self.config.url, additional_headers=headers, compression=None, ssl=tls,
                         open_timeout=self.config.connect_timeout_s, max_size=16 * 2**20,
                         close_timeout=1.0, legacy=True)
        except InvalidStatus as exc:
            code = exc.response.status_code
            why = " (missing or wrong API key)" if code == 401 else ""
            raise ClientError(f"server {self.config.url} refused the handshake: HTTP {code}{why}"
                              ) from None
        except (OSError, WebSocketException, TimeoutError) as exc:
            raise ClientError(f"cannot connect to {self.config.url}: {exc}") from None
        try:
            meta = m.parse_server(decode(ws.recv(timeout=self.config.connect_timeout_s)))
        except (ProtocolError, TimeoutError, ConnectionClosed) as exc:
            ws.close()
            raise ClientError(f"{self.config.url} sent no VITA-E metadata: {exc}") from None
        if not isinstance(meta, m.Metadata):
            ws.close()
            raise ClientError(f"{self.config.url}: first frame is {meta.kind!r}, not metadata")  # type: ignore[attr-defined]
        try:
            self._check(meta)
        except ClientError:
            ws.close()
            raise
        self.metadata = meta
        with self._send_lock:
            if self._closing.is_set():  # close() ran while this (re)connect was under way
                ws.close()
                raise ClientError("client closed")
            ws.send(encode(m.to_wire(m.Hello(role="robot", client="vita-e-client"))))
            self._ws = ws
        self._last_heard = time.perf_counter()
        self._armed = False  # the watchdog arms on the session's first heartbeat
        # a new session has heard of none of the robot's own stops, and nothing the old one
        # sent can still arrive: its tasks and retractions count from here
        self.own_stops = 0
        self._connected.set()
        self.record.connects.append({"t": round(self.t, 4), "tick": self.tick, "event": "connected"})
        if self._receiver is None:
            self._receiver = threading.Thread(target=self._receive, name="client-rx", daemon=True)
            self._receiver.start()
        return meta

    def _check(self, meta: m.Metadata) -> None:
        emb = self.robot.embodiment
        dim = len(emb.joint_names) + 1
        if meta.action_dim != dim or meta.state_dim != dim:
            raise ClientError(f"server action_dim {meta.action_dim} / state_dim {meta.state_dim} "
                              f"do not fit robot {emb.name} ({dim})")
        if abs(meta.control_hz * self.period - 1.0) > 1e-6:
            raise ClientError(f"server control_hz {meta.control_hz} != robot's "
                              f"{1.0 / self.period:g} Hz")

    @property
    def watchdog_ticks(self) -> int:
        if self.config.watchdog_ticks is not None:
            return self.config.watchdog_ticks
        return self.metadata.watchdog_ticks if self.metadata else 5

    def _receive(self) -> None:
        while not self._closing.is_set():
            ws = self._ws
            if ws is None or not self._connected.is_set():
                if not self._reconnect():
                    return
                continue
            try:
                frame = ws.recv()
            except (ConnectionClosed, OSError) as exc:
                self._drop(f"{type(exc).__name__}: {exc}")
                continue
            try:
                msg = m.parse_server(decode(frame))
                if isinstance(msg, m.ChunkMsg) and self.metadata is not None and (
                        problem := chunk_problem(msg.actions, self.metadata.action_dim)):
                    raise ProtocolError("bad_chunk", f"chunk {msg.index} of loop {msg.epoch}: {problem}")
            except ProtocolError as exc:  # the loop stops the robot on it: never fail moving
                self._inbox.put(_Invalid(exc.code, str(exc)))
                continue
            if isinstance(msg, m.StateMsg):  # only the session's heartbeat: an error
                self._last_heard = time.perf_counter()  # reply is no sign of a live runtime
            self._inbox.put(msg)

    def _drop(self, reason: str) -> None:
        if self._connected.is_set():
            self._drop_reason = reason
            self._connected.clear()

    def _reconnect(self) -> bool:
        if not self.config.reconnect or self._fatal:
            return False
        time.sleep(self.config.reconnect_every_s)
        if self._closing.is_set():
            return False
        try:
            self.connect()
        except ClientError as exc:
            log.info("reconnect failed: %s", exc)
            self.record.reconnect_failures.append({"t": round(self.t, 4), "error": str(exc)})
        return True

    def _send(self, msg: BaseModel) -> None:
        ws = self._ws
        if ws is None or not self._connected.is_set():
            return
        try:
            with self._send_lock:
                ws.send(encode(m.to_wire(msg)))
        except (ConnectionClosed, OSError) as exc:
            self._drop(f"send failed: {exc}")

    # ---- user input (thread-safe) ------------------------------------------------------
    def say(self, text: str, label: str | None = None) -> int:
        self._ids += 1
        self._label_of[str(self._ids)] = label or str(self._ids)
        self._inputs.put(("say", f"{self._ids}\t{text}"))
        return self._ids

    def press_estop(self, label: str | None = None) -> None:
        self._inputs.put(("estop", label or "estop"))

    def reset_estop(self, label: str | None = None) -> None:
        self._inputs.put(("estop_reset", label or "estop_reset"))

    def report_fault(self, reason: str, label: str | None = None) -> None:
        """The robot faulted (a scenario's fault step): it stops on its own, and the server hears."""
        self._inputs.put(("fault", f"{label or 'fault'}\t{reason}"))

    @property
    def now(self) -> float:
        return self.t

    @property
    def decisions(self) -> _Decisions:
        return _Decisions(self)

    # ---- the loop ----------------------------------------------------------------------
    def run(self, seconds: float | None = None, timeline: tuple[Step, ...] = (),
            settle_s: float = 2.0, stop_when: Callable[[RobotClient], bool] | None = None
            ) -> ClientRecord:
        """Run until ``seconds`` pass, or the timeline is done and the server is idle for
        ``settle_s``, or ``stop_when(client)``; the robot is stopped on the way out.

        ``seconds`` and the timeline's times count from the session's first state, as a
        scenario in process counts from a runtime whose models are warm: a server still
        warming its models up (slower on a loaded machine) must not eat into them. A session
        not ready within ``READY_WITHIN_S`` is an error."""
        from vita_e.scenario.stepper import Timeline

        if self.metadata is None:
            self.connect()
        assert self.metadata is not None
        obs_every = max(1, round(1.0 / (self.metadata.observation_hz * self.period)))
        tl = Timeline(timeline, condition=_condition) if timeline else None
        adapter = _TimelineView(self)
        freeze_heap()  # no full garbage collection stalls the 20 Hz loop
        set_switch_interval(CLIENT_SWITCH_INTERVAL_S)  # as the runtime's loop
        if isinstance(self.robot, SnapshotCamera):
            self._camera = CameraThread(self.robot)
        clock = RealClock()
        idle_since: float | None = None
        try:
            while True:
                self.t = self.tick * self.period
                if self.ready_tick is None and self.t >= READY_WITHIN_S:
                    raise ClientError(f"{self.config.url}: the session was not ready within "
                                      f"{READY_WITHIN_S:.0f} s (no state from the server)")
                ready_for = self.since_ready()
                if seconds is not None and ready_for is not None and ready_for >= seconds:
                    break
                start = clock.wait_until(self.t)
                if start - self.t > self.period:
                    self.record.late_ticks += 1
                if self._fatal:
                    raise ClientError(self._fatal)
                self._apply_messages()
                self._watchdog()
                if tl is not None and self.ready_tick is not None:
                    tl.poll(adapter)
                self._apply_inputs()
                self._step(obs_every)
                if stop_when is not None and stop_when(self):
                    break
                if tl is not None and tl.done and self.idle:
                    idle_since = self.t if idle_since is None else idle_since
                    if self.t - idle_since >= settle_s:
                        break
                elif tl is not None:
                    idle_since = None
        finally:
            if self._camera is not None:
                self._camera.close()
                self._camera = None
            thaw_heap()
            restore_switch_interval()
            self.close()
        return self.record

    @property
    def idle(self) -> bool:
        return (bool(self.states) and set(self.states.values()) == {"idle"}
                and self.t >= self.speaking_until and self.driver.buffer is None)

    def close(self) -> None:
        """Stop the robot (category 1) and close the connection."""
        if self._closing.is_set():
            return
        self._closing.set()
        if self.driver.buffer is not None or not self.robot.is_stopped():
            self._halt(1, "client exiting")
        with self._send_lock:  # a reconnect in flight either sees _closing or has set _ws
            ws = self._ws
        if ws is not None:
            with contextlib.suppress(OSError, WebSocketException):
                ws.close()
        if self._receiver is not None:
            self._receiver.join(2.0)

    def _halt(self, category: int, cause: str) -> None:
        if cause == "server: task_end" and self.task is not None:  # the core's [END] (robot_view)
            self.view.event(self.t, self.tick, "task_complete", model=self.task[0], epoch=self.task[1])
        self.view.command(self.t, self.tick, "halt", category=category, reason=cause)
        self.view.robot_stops.append((self.t, category))
        self.driver.halt(category, cause, immediate=True)
        self.record.halts.append({"t": round(self.t, 4), "tick": self.tick, "category": category,
                                  "cause": cause, "wall": time.perf_counter()})
        self._awaiting_rest = True

    def _apply_messages(self) -> None:
        while True:
            try:
                msg = self._inbox.get_nowait()
            except queue.Empty:
                return
            self._apply(msg)

    def _apply(self, msg: BaseModel | _Invalid) -> None:
        t = round(self.t, 4)
        if isinstance(msg, _Invalid):
            self.record.errors.append({"t": t, "code": msg.code, "message": msg.message})
            self._stop_on_its_own(self.config.invalid_stop_category,
                                  f"invalid server message ({msg.code}): {msg.message}")
        elif isinstance(msg, m.ChunkMsg):
            if self.estopped or self.tripped or self.task != (msg.model, msg.epoch):
                why = ("e-stop latched" if self.estopped else
                       "watchdog tripped: waiting for a new task" if self.tripped else
                       f"not the running task {self.task}")
                self.record.refused_chunks.append({"t": t, "epoch": msg.epoch,
                                                   "index": msg.index, "why": why})
                return
            self.driver.execute(msg.model, msg.epoch, msg.index, msg.actions, obs_tick=msg.obs_tick)
            self.record.chunks += 1
            self.view.command(self.t, self.tick, "execute_chunk", model=msg.model, epoch=msg.epoch,
                              index=msg.index)
        elif isinstance(msg, m.HaltMsg):
            self._halt(msg.category, f"server: {msg.reason}")
            self.task = None
            self._echo(f"[robot stopped] by the server (category {msg.category}): {msg.reason}")
        elif isinstance(msg, m.TaskMsg):
            if self.estopped:  # in flight when the e-stop was pressed: never resume on it
                self.record.refused_chunks.append({"t": t, "epoch": msg.epoch, "index": None,
                                                   "why": "task refused: e-stop latched"})
                return
            if self.tripped and msg.stops_heard < self.own_stops:  # in flight when it stopped
                why = "task refused: robot stopped on its own"
                self.record.refused_chunks.append({"t": t, "epoch": msg.epoch, "index": None, "why": why})
                self._report_items.append(m.ReportItem(type="fault", detail=why))
                return
            self.tripped = False
            self.task = (msg.model, msg.epoch)
            self.driver.start_task(msg.instruction)
            self.record.tasks.append({"t": t, "epoch": msg.epoch, "model": msg.model,
                                      "instruction": msg.instruction})
            self.view.command(self.t, self.tick, "start_action_loop", model=msg.model,
                              epoch=msg.epoch, instruction=msg.instruction)
            self.view.loops[msg.epoch] = (msg.model, msg.instruction, self.t)
            self._monitor = _task_monitor(msg.instruction, msg.epoch)
            self._echo(f"[task] {msg.instruction}")
        elif isinstance(msg, m.RetractMsg):
            # a stopped robot stays stopped: under the e-stop, and after a stop of its own for
            # any retraction commanded before the server heard of that stop (one in flight)
            if self.estopped or (self.tripped and msg.stops_heard < self.own_stops):
                why = "retraction refused: robot stopped"
                self.record.refused_chunks.append({"t": t, "epoch": None, "index": None, "why": why})
                # the server's core waits for this retraction: it must hear that none comes
                self._report_items.append(m.ReportItem(type="fault", detail=why))
                return
            self.tripped = False  # a new task's retraction: the watchdog guards it again
            self.view.command(self.t, self.tick, "retract", retraction=msg.retraction)
            if not self.driver.retract(msg.retraction):
                self._report_items.append(m.ReportItem(type="fault", detail="cannot retract"))
        elif isinstance(msg, m.CancelMsg):
            self.view.command(self.t, self.tick, "cancel_action_loop", model=msg.model, epoch=msg.epoch)
            self.driver.cancel_loop(msg.model, msg.epoch)
            if self.task == (msg.model, msg.epoch):
                self.task = None
        elif isinstance(msg, m.SpeechMsg):
            self.speaking_until = self.t + len(msg.text.split()) / msg.words_per_second
            self.record.speech.append({"t": t, "stream": msg.stream, "text": msg.text})
            self.view.spoken(self.t, self.tick, msg.stream, msg.model, msg.turn, msg.text,
                             msg.words_per_second)
            self._echo(f"[robot says] {msg.text}")
        elif isinstance(msg, m.SpeechCutMsg):
            self.speaking_until = self.t
            self.record.speech.append({"t": t, "stream": msg.stream, "cut": True,
                                       "spoken": msg.spoken})
            self.view.cut(self.t, self.tick, msg.stream)
            self._echo(f"[speech cut] after {msg.spoken!r}")
        elif isinstance(msg, m.StateMsg):
            self.states, self.roles = dict(msg.states), dict(msg.roles)
            self._armed = True
            if self.ready_tick is None:
                self.ready_tick = self.tick
        elif isinstance(msg, m.DecisionMsg):
            self.record.decisions[msg.id or str(msg.uid)] = msg.outcome
            self.record.decided_wall[msg.id or str(msg.uid)] = time.perf_counter()
            self.view.uids[msg.id or str(msg.uid)] = msg.uid
            self.view.command(self.t, self.tick, "decided", uid=msg.uid, outcome=msg.outcome,
                              model=msg.model, turn=msg.turn)
            if msg.outcome in UNHEARD_OUTCOMES:  # said, and nothing came of it: the user must know
                self._echo(f"[not heard] utterance {msg.id or msg.uid}: its model {msg.outcome}")
        elif isinstance(msg, m.NoticeMsg):
            self.record.notices.append({"t": t, "level": msg.level, "model": msg.model,
                                        "text": msg.text})
            if msg.level == "fault":
                self.view.faults.append({"t": t, "model": msg.model, "reason": msg.text})
            self._echo(f"[{msg.level}] {msg.text}")
        elif isinstance(msg, m.ErrorMsg):
            self.record.errors.append({"t": t, "code": msg.code, "message": msg.message})
            log.warning("server error %s: %s", msg.code, msg.message)
            # refused on the first connection: give up; when reconnecting, the old session
            # is still winding down: the server closes this connection and we try again
            if msg.code == "robot_attached" and len(self.record.connects) <= 1:
                self._fatal = f"{self.config.url}: {msg.message}"

    def since_ready(self) -> float | None:
        """Seconds since the session's first state (None before it)."""
        return None if self.ready_tick is None else (self.tick - self.ready_tick) * self.period

    def _watchdog(self) -> None:
        if self.tripped:
            return
        if not self._connected.is_set():
            cat, cause = self.config.drop_stop_category, f"connection lost: {self._drop_reason}"
        elif not self._armed:
            return  # the session is starting (the server warms its models up)
        elif time.perf_counter() - self._last_heard > self.watchdog_ticks * self.period:
            cat = self.config.silence_stop_category
            cause = f"server silent for more than {self.watchdog_ticks} ticks"
        else:
            return
        self.record.watchdog.append({"t": round(self.t, 4), "tick": self.tick, "category": cat,
                                     "cause": cause})
        self._stop_on_its_own(cat, f"watchdog: {cause}")

    def _stop_on_its_own(self, category: int, cause: str) -> None:
        """Stop the robot without the server's word (watchdog, a message it cannot trust): no
        chunk runs until the server starts a new task, and the server hears why."""
        self.tripped = True
        self.own_stops += 1  # RetractMsg.stops_heard
        self.task = None
        self._halt(category, cause)
        self._report_items.append(m.ReportItem(type="local_stop", category=category, detail=cause))
        self._echo(f"[robot stopped] {cause}")

    def _apply_inputs(self) -> None:
        while True:
            try:
                kind, payload = self._inputs.get_nowait()
            except queue.Empty:
                return
            t = round(self.t, 4)
            if kind == "say":
                cid, text = payload.split("\t", 1)
                self._send(m.UtteranceMsg(id=cid, text=text))
                self.record.sent.append({"t": t, "tick": self.tick, "id": cid, "text": text,
                                         "wall": time.perf_counter()})
                self.view.inputs.append((self._label_of.get(cid, cid), cid, self.t, self.tick,
                                         "utterance", text))
            elif kind == "estop":
                self._halt(0, "e-stop input")  # at once, whatever the network does
                self.task = None
                self.estopped = True
                self._report_items.append(m.ReportItem(type="local_stop", category=0,
                                                       detail="estop"))
                self._send(m.EStopMsg(action="press"))
                self.record.sent.append({"t": t, "tick": self.tick, "estop": "press"})
                self.view.inputs.append((payload, "", self.t, self.tick, "estop", ""))
            elif kind == "fault":
                label, reason = payload.split("\t", 1)
                self.view.inputs.append((label, "", self.t, self.tick, "fault", reason))
                self._stop_on_its_own(1, f"robot fault: {reason}")
            elif kind == "estop_reset":
                self.estopped = False  # motion still needs a new task from the server
                self._send(m.EStopMsg(action="reset"))
                self.record.sent.append({"t": t, "tick": self.tick, "estop": "reset"})
                self.view.inputs.append((payload, "", self.t, self.tick, "estop_reset", ""))

    def _step(self, obs_every: int) -> None:
        drv = self.driver.step()
        items = self._report_items
        for e in drv.events:
            if isinstance(e, ev.ChunkExecuted):
                items.append(m.ReportItem(type="chunk_executed", model=e.model, epoch=e.epoch,
                                          index=e.index))
            elif isinstance(e, ev.RetractionDone):
                items.append(m.ReportItem(type="retraction_done", retraction=e.retraction))
                self.view.event(self.t, self.tick, "retraction_done", retraction=e.retraction)
            elif isinstance(e, ev.Fault):
                items.append(m.ReportItem(type="fault", detail=e.reason))
        if drv.moved:
            self.record.moved_ticks.append(self.tick)
        if self._awaiting_rest and drv.stopped:
            self._awaiting_rest = False
            self.record.at_rest.append({"t": round(self.t + self.period, 4), "tick": self.tick,
                                        "wall": time.perf_counter()})
        if self._monitor is not None:
            epoch, mon = self._monitor
            try:
                if mon.update(self.robot):
                    items.append(m.ReportItem(type="task_success", epoch=epoch))
                    self.record.successes.append({"t": round(self.t, 4), "epoch": epoch})
                    self.view.successes.setdefault(epoch, self.t)
                    self._monitor = None
            except AttributeError:  # a robot without simulator state: no ground truth
                self._monitor = None
        self.tick += 1
        self.record.ticks = self.tick
        render = self.tick % obs_every == 0
        obs = self.robot.observe(render=render and self._camera is None)
        speed = float(max(abs(float(v)) for v in obs.velocity)) if len(obs.velocity) else 0.0
        self.view.ticks.append((self.tick - 1, self.t, drv.moved, drv.stopped, speed, str(drv.mode)))
        self._send(m.Report(tick=obs.tick, timestamp=time.perf_counter(), mode=str(drv.mode),
                            stopped=drv.stopped, moved=drv.moved, speed=speed,
                            executing=self.driver.buffer is not None, items=items))
        self._report_items = []
        if render and self._camera is not None:
            self._camera.submit(self._send_observation)  # rendered and sent off the loop
        elif render:
            self._send_observation(obs, None)

    def _send_observation(self, obs: Observation | None, err: BaseException | None) -> None:
        if obs is None:  # the camera failed: the loop stops the robot and says why
            self._fatal = f"camera: {type(err).__name__}: {err}"
            self.record.errors.append({"t": round(self.t, 4), "code": "camera",
                                       "message": self._fatal})
            return
        self._send(m.ObservationMsg(tick=obs.tick, timestamp=time.perf_counter(),
                                    state=obs.state, velocity=obs.velocity,
                                    images=dict(obs.images), mode=str(obs.mode.value),
                                    stopped=obs.stopped))

    def _echo(self, line: str) -> None:
        if self.config.echo:
            print(f"{self.t:6.2f}s {line}", flush=True)


def _task_monitor(instruction: str, epoch: int) -> tuple[int, Any] | None:
    from vita_e.robot.tasks import get_task

    try:
        return epoch, get_task(instruction, "instruction").monitor()
    except Exception:  # noqa: BLE001 - an unknown instruction has no ground truth
        return None


class _TimelineView:
    """What the scenario timeline reads and calls, over the client."""

    def __init__(self, client: RobotClient) -> None:
        self.c = client
        self.period = client.period
        self.record = client.decisions

    @property
    def now(self) -> float:
        return self.c.since_ready() or 0.0

    @property
    def tick(self) -> int:
        return self.c.tick - (self.c.ready_tick or self.c.tick)

    def say(self, text: str, label: str | None = None) -> int:
        return self.c.say(text, label)

    def press_estop(self, label: str | None = None) -> None:
        self.c.press_estop(label)

    def reset_estop(self, label: str | None = None) -> None:
        self.c.reset_estop(label)


def _condition(view: _TimelineView, cond: str) -> bool:
    c = view.c
    states = set(c.states.values())
    if cond == "idle":
        return c.idle
    if cond == "acting":
        return "acting" in states and c.driver.buffer is not None
    if cond == "speaking":
        return c.t < c.speaking_until
    if cond == "retracting":
        return "retracting" in states
    if cond == "thinking":
        return "thinking" in states
    raise ValueError(cond)


__all__ = ["RobotClient", "ClientConfig", "ClientRecord", "ClientError"]
