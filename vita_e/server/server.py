"""The VITA-E server: the dual-model runtime behind a websocket, msgpack frames.

Policy for several clients: one *robot* client at a time (a second is refused with
an error and the close code 1013, try again later); any number of *observers*
(``hello`` with role ``observer``) receive every server message but may send
nothing else; any number of openpi clients use the plain policy, one request at a
time. The server answers ``GET /healthz`` and, when it has an API key, refuses a
handshake without ``Authorization: Api-Key <key>`` (openpi's header) with HTTP 401.

A frame that is not a valid message gets an ``error`` reply and is dropped; so is a
frame over the per-connection rate limit. A connection that keeps sending bad or
excess frames is closed (1008). A frame over the size limit closes the connection
(1009, websockets does that). None of it touches other connections.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import hmac
import http
import json
import logging
import ssl
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel
from websockets.asyncio.server import ServerConnection, serve
from websockets.exceptions import ConnectionClosed

from vita_e.fsm.spec import Spec
from vita_e.robot.embodiment import EmbodimentSpec
from vita_e.robot.protocol import Observation, RobotMode
from vita_e.runtime import ModelInstance, RuntimeConfig
from vita_e.runtime.process_worker import ModelProcess, live_processes, stop_processes
from vita_e.server import messages as m
from vita_e.server.plain_policy import PlainPolicy, PolicyError
from vita_e.server.rate_limit import TokenBucket
from vita_e.server.session import RobotSession, SessionConfig
from vita_e.server.wire import ProtocolError, decode, encode

log = logging.getLogger("vita_e.server")


@dataclass(frozen=True)
class ServerConfig:
    host: str = "127.0.0.1"
    port: int = 8000
    api_key: str | None = None
    # the robot slot's own key: only a connection that presented it may attach as the robot
    # (others may still observe and use the openpi endpoint, with the api_key if one is set)
    robot_key: str | None = None
    max_message_bytes: int = 4 * 2**20
    rate_limit_per_s: float = 200.0  # frames per second per connection, sustained
    rate_burst: int = 400
    max_bad_frames: int = 50  # bad or excess frames before the connection is closed
    observation_hz: float = 20.0
    watchdog_ticks: int = 5
    out_dir: Path | None = None
    audio: bool = False
    image_shape: tuple[int, int, int] = (224, 224, 3)
    cameras: tuple[str, ...] = ("front",)  # the controller reads "front"
    max_connections: int = 64
    max_per_peer: int = 16  # connections from one address (one host cannot take every slot)
    # new connections from one address: a sustained rate and a burst (a handshake costs the
    # event loop far more than a frame: a host that churns connections is slowed down here)
    connect_rate_per_s: float = 10.0
    connect_burst: int = 40
    # a connection must send its first valid message (a hello, or an openpi request) within
    # this; until it has, it holds its slot only until the server is full and someone else asks
    hello_timeout_s: float = 5.0
    first_observation_s: float = 10.0  # a robot must send an image observation within this
    ping_s: float = 1.0  # websocket pings: a half-open connection is closed within ~3 s
    # an observation's tick may not go back, nor jump ahead of the last one by more than this
    # (5 s at 20 Hz): one absurd tick would otherwise hide every later observation
    max_tick_jump: int = 100
    # TLS (wss://): a certificate chain and its private key, PEM files; both or neither
    tls_cert: Path | None = None
    tls_key: Path | None = None


_LOG_BUCKET = TokenBucket(20.0, 100)  # log lines a second, all connections together
_log_dropped = 0


def log_event(event: str, **fields: Any) -> None:
    """One JSON line per refusal, bad frame or closed connection (``vita_e.server`` logger):
    what an operator greps for and a log pipeline parses. Callers rate-limit what one
    connection could repeat; past 20 lines a second in all, lines are dropped and counted
    (``dropped`` in the next line that is written)."""
    global _log_dropped
    if not _LOG_BUCKET.take():
        _log_dropped += 1
        return
    if _log_dropped:
        fields["dropped"], _log_dropped = _log_dropped, 0
    log.warning("%s", json.dumps({"event": event, **fields}, default=str))


def tls_context(cert: Path | None, key: Path | None) -> ssl.SSLContext | None:
    """The server's TLS context (None: plain ws://); bad files are a ValueError naming them."""
    if cert is None and key is None:
        return None
    if cert is None or key is None:
        raise ValueError("TLS needs both a certificate and its key (--tls-cert and --tls-key)")
    ctx = ssl.SSLContext(ssl.PROTOCOL_TLS_SERVER)
    ctx.minimum_version = ssl.TLSVersion.TLSv1_2
    try:
        ctx.load_cert_chain(cert, key)
    except (OSError, ssl.SSLError) as exc:
        raise ValueError(f"--tls-cert {cert} / --tls-key {key}: cannot load them "
                         f"({getattr(exc, 'strerror', None) or exc})") from None
    return ctx


def _sparse(count: int) -> bool:
    """Whether the ``count``-th of something a flood repeats is told (replied, logged): the
    first ten, then every hundredth."""
    return count <= 10 or count % 100 == 0


def _key_matches(header: str, key: str | None) -> bool:
    return bool(key) and hmac.compare_digest(header.encode(), f"Api-Key {key}".encode())


def _peer_host(ws: ServerConnection) -> str:
    address = ws.remote_address
    return str(address[0]) if isinstance(address, tuple) and address else str(address)


class _Conn:
    """One connection's outbox: frames put from any thread, sent in order by one task."""

    def __init__(self, ws: ServerConnection, loop: asyncio.AbstractEventLoop,
                 config: ServerConfig, peer: str = "") -> None:
        self.ws = ws
        self.peer = peer
        self.loop = loop
        self.queue: asyncio.Queue[bytes | str | None] = asyncio.Queue()
        self.limit = 0  # frames waiting before new ones are dropped (0: never; observers 256)
        self.bucket = TokenBucket(config.rate_limit_per_s, config.rate_burst)
        self.bad = 0
        self.codes: set[str] = set()  # error codes already replied
        self.sender = loop.create_task(self._send_loop())

    def put(self, frame: bytes | str | None) -> None:
        """Thread-safe; a slow observer loses frames, the robot never does (unbounded)."""
        def _put() -> None:
            if frame is None or not self.limit or self.queue.qsize() < self.limit:
                self.queue.put_nowait(frame)
        with contextlib.suppress(RuntimeError):  # a closed loop: the server is shutting down
            self.loop.call_soon_threadsafe(_put)

    def send(self, msg: BaseModel) -> None:
        self.put(encode(m.to_wire(msg)))

    async def _send_loop(self) -> None:
        while True:
            frame = await self.queue.get()
            if frame is None:
                return
            try:
                await self.ws.send(frame)
            except ConnectionClosed:
                return

    async def refuse(self, code: str, message: str, close_code: int, reason: str) -> None:
        """An error reply, flushed, then the websocket closed with ``close_code``."""
        self.send(m.ErrorMsg(code=code, message=message))
        await self.close()
        await self.ws.close(close_code, reason)

    async def close(self) -> None:
        self.put(None)  # after the frames already put (same FIFO of callbacks)
        try:
            await asyncio.wait_for(self.sender, 1.0)
        except (TimeoutError, asyncio.CancelledError):
            self.sender.cancel()


@dataclass
class ServerStats:
    connections: int = 0
    refused_robots: int = 0
    bad_frames: int = 0
    rate_limited: int = 0
    refused_peers: int = 0  # over the per-peer limit, or opening connections too fast
    silent_closed: int = 0  # said nothing valid: timed out, or made room when the server was full


class VitaServer:
    """Hosts the runtime for one robot client at a time, and the plain openpi policy."""

    def __init__(self, models: Sequence[ModelInstance], spec: Spec, embodiment: EmbodimentSpec,
                 policy: PlainPolicy | None = None, config: ServerConfig | None = None,
                 runtime_config: RuntimeConfig | None = None) -> None:
        self.models = tuple(models)
        self.spec = spec
        self.embodiment = embodiment
        self.policy = policy
        self.config = config or ServerConfig()
        self.runtime_config = runtime_config or RuntimeConfig(clock="real")
        # workers "process": the two model children, started here (so the server is ready
        # only once they are warm) and shared by every session; restarted if one died
        self._processes: dict[str, ModelProcess] = {}
        self._processes_lock = threading.Lock()
        self.live_processes()
        self.session: RobotSession | None = None
        self._session_conn: _Conn | None = None
        self._observers: set[_Conn] = set()
        self._sessions = 0
        self._open = 0
        self._per_peer: dict[str, int] = {}
        self._connect_buckets: dict[str, TokenBucket] = {}
        self._silent: dict[_Conn, None] = {}  # connections without a valid message yet, oldest first
        self.stats = ServerStats()
        # large frames decode and validate here, off the event loop: while one does, the loop
        # still answers every other connection (one thread: a flood of them queues, it does
        # not multiply threads; the decoder's limits bound each one)
        self._decoder: concurrent.futures.ThreadPoolExecutor | None = None  # while serving
        self.port: int | None = None
        self._stop: asyncio.Event | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        chunk = getattr(self.models[0].expert, "chunk_size", 16)
        self.metadata = m.Metadata(
            spec_version=spec.spec_version, embodiment=embodiment.name,
            action_dim=len(embodiment.joint_names) + 1, state_dim=len(embodiment.joint_names) + 1,
            chunk_size=chunk, control_hz=spec.timing.control_hz,
            observation_hz=self.config.observation_hz, image_shape=list(self.config.image_shape),
            cameras=list(self.config.cameras), watchdog_ticks=self.config.watchdog_ticks,
            max_message_bytes=self.config.max_message_bytes,
            rate_limit_per_s=self.config.rate_limit_per_s)
        self._metadata_frame = encode(m.to_wire(self.metadata))

    # ---- model processes (workers "process") ---------------------------------------------
    def live_processes(self) -> dict[str, ModelProcess] | None:
        """The two model children every session's runtime uses (None: thread workers);
        any that died is replaced, both started anew (blocks while they load)."""
        if self.runtime_config.workers != "process":
            return None
        with self._processes_lock:
            self._processes = live_processes(self._processes, self.models,
                                             self._blank_observation)
            return self._processes

    def _blank_observation(self) -> Observation:
        """What the children warm up on before any robot is there: a black image of the
        metadata's shape and the state at zero (the first call's lazy set-up is paid)."""
        dim = len(self.embodiment.joint_names)
        image = np.zeros(self.config.image_shape, np.uint8)
        return Observation({c: image for c in self.config.cameras}, np.zeros(dim + 1),
                           np.zeros(dim), 0.0, 0, RobotMode.READY, True)

    OFF_LOOP_BYTES = 64 * 1024  # frames at least this large are decoded on the decoder thread

    async def _parse(self, frame: bytes | str) -> BaseModel:
        """A frame -> its message; a large one is decoded and validated off the event loop."""
        if len(frame) < self.OFF_LOOP_BYTES or self._decoder is None:
            return m.parse_client(decode(frame))
        return await asyncio.get_running_loop().run_in_executor(
            self._decoder, lambda: m.parse_client(decode(frame)))

    def close_processes(self) -> None:
        with self._processes_lock:
            stop_processes(self._processes)
            self._processes = {}

    # ---- HTTP side: /healthz and the API key ------------------------------------------
    def _process_request(self, connection: ServerConnection, request: Any) -> Any:
        if request.path == "/healthz":
            health = {"ok": True, "connections": self._open,
                      "max_connections": self.config.max_connections,
                      "robot_attached": self._session_conn is not None}
            return connection.respond(http.HTTPStatus.OK, json.dumps(health) + "\n")
        values = request.headers.get_all("Authorization")
        if len(values) > 1:
            return connection.respond(http.HTTPStatus.BAD_REQUEST,
                                      "one Authorization header, not several\n")
        key = self.config.api_key
        if key:
            given = values[0] if values else ""
            if not (_key_matches(given, key) or _key_matches(given, self.config.robot_key)):
                return connection.respond(http.HTTPStatus.UNAUTHORIZED,
                                          "missing or wrong API key\n")
        return None

    # ---- one connection --------------------------------------------------------------
    async def _handler(self, ws: ServerConnection) -> None:
        loop = asyncio.get_running_loop()
        self.stats.connections += 1
        peer = _peer_host(ws)
        bucket = self._connect_buckets.get(peer)
        if bucket is None:
            if len(self._connect_buckets) > 4096:  # forget the quiet ones: bounded memory
                self._connect_buckets.clear()
            bucket = self._connect_buckets[peer] = TokenBucket(self.config.connect_rate_per_s,
                                                               self.config.connect_burst)
        if not bucket.take():
            await self._refuse_peer(ws, peer, "new connections too fast",
                                    "too many new connections; slow down")
            return
        if self._per_peer.get(peer, 0) >= self.config.max_per_peer:
            await self._refuse_peer(ws, peer, "per-peer limit", f"too many connections from "
                                    f"{peer} ({self.config.max_per_peer})")
            return
        if self._open >= self.config.max_connections and not await self._evict_a_silent_one():
            log_event("refused", peer=peer, why="server full")
            await ws.close(1013, f"server full ({self.config.max_connections} connections)")
            return
        self._open += 1
        self._per_peer[peer] = self._per_peer.get(peer, 0) + 1
        conn = _Conn(ws, loop, self.config, peer)
        self._silent[conn] = None  # until its first valid message
        conn.put(self._metadata_frame)
        silence = loop.call_later(self.config.hello_timeout_s, self._no_hello, conn)
        role: str | None = None
        why = "closed by the client"
        try:
            async for frame in ws:
                if not conn.bucket.take():
                    self.stats.rate_limited += 1
                    if await self._bad(conn, "rate_limited", "over the rate limit of "
                                       f"{self.config.rate_limit_per_s:g} frames/s; frame dropped"):
                        why = "closed: rate limit"
                        break
                    continue
                try:
                    msg = await self._parse(frame)
                except ProtocolError as exc:
                    self.stats.bad_frames += 1
                    if await self._bad(conn, exc.code, str(exc)):
                        why = ("closed: a frame too costly to decode" if exc.code == "too_costly"
                               else "closed: too many bad frames")
                        break
                    continue
                if conn in self._silent:  # it has spoken: its slot is its own
                    del self._silent[conn]
                    silence.cancel()
                if isinstance(msg, m.OpenpiRequest):
                    await self._openpi(conn, msg)
                elif isinstance(msg, m.Hello):
                    if role is not None:
                        conn.send(m.ErrorMsg(code="hello_again", message=f"already {role}"))
                    elif msg.role == "observer":
                        role = "observer"
                        conn.limit = 256
                        self._observers.add(conn)
                    elif self.config.robot_key and not _key_matches(
                            ws.request.headers.get("Authorization", "") if ws.request else "",
                            self.config.robot_key):
                        self.stats.refused_robots += 1
                        log_event("refused", peer=conn.peer, why="robot hello without the robot key")
                        await conn.refuse("robot_key", "only a connection with the robot key "
                                          "may attach as the robot", 1008, "robot key required")
                        return
                    elif self._session_conn is not None:  # a live robot connection
                        self.stats.refused_robots += 1
                        log_event("refused", peer=conn.peer, why="a robot is already attached")
                        await conn.refuse("robot_attached", "a robot client is already attached;"
                                          " one at a time (connect as an observer to watch)",
                                          1013, "a robot client is already attached")
                        return
                    else:
                        self._session_conn = conn  # claimed: a later robot is refused
                        prev = self.session  # a dropped robot's session may still wind down
                        if prev is not None and not prev.ended.is_set() and not \
                                await asyncio.to_thread(prev.ended.wait, 5.0):
                            self._session_conn = None  # never two runtimes on one set of models
                            await conn.refuse("robot_attached", "the previous robot session "
                                              "has not ended yet; try again", 1013,
                                              "previous session still ending")
                            return
                        role = "robot"
                        self._attach_robot(conn)
                elif role != "robot":
                    if await self._bad(conn, "not_robot", f"{msg.kind}: only the robot client "  # type: ignore[attr-defined]
                                       "sends this (say hello with role 'robot' first)"):
                        break
                else:
                    self._to_session(conn, msg)
        except ConnectionClosed as exc:
            why = f"connection dropped ({exc.rcvd.code if exc.rcvd else 'no close frame'})"
        finally:
            silence.cancel()
            self._silent.pop(conn, None)
            self._open -= 1
            self._per_peer[peer] -= 1
            if not self._per_peer[peer]:
                del self._per_peer[peer]
            self._observers.discard(conn)
            if role == "robot" and self._session_conn is conn and self.session is not None:
                self.session.lost(why)
                self._session_conn = None
            await conn.close()

    async def _refuse_peer(self, ws: ServerConnection, peer: str, why: str, reason: str) -> None:
        """A connection refused for what its address does (too many, too fast): close 1013."""
        self.stats.refused_peers += 1
        if _sparse(self.stats.refused_peers):
            log_event("refused", peer=peer, why=why, count=self.stats.refused_peers)
        await ws.close(1013, reason)

    def _no_hello(self, conn: _Conn) -> None:
        """The hello timeout: a connection that never said anything valid is closed."""
        if conn in self._silent:
            self.stats.silent_closed += 1
            if _sparse(self.stats.silent_closed):
                log_event("closed", peer=conn.peer, why="no hello", count=self.stats.silent_closed)
            asyncio.ensure_future(conn.ws.close(
                1008, f"no hello within {self.config.hello_timeout_s:g} s"))

    async def _evict_a_silent_one(self) -> bool:
        """The server is full: close the oldest connection that has said nothing valid yet, so
        that idle connections cannot lock the robot and every client out."""
        if not self._silent:
            return False
        oldest = next(iter(self._silent))
        del self._silent[oldest]
        self.stats.silent_closed += 1
        await oldest.ws.close(1013, "server full: closing connections that said nothing")
        return True

    async def _bad(self, conn: _Conn, code: str, message: str) -> bool:
        """Reply with an error; True when the connection has had enough and is closed."""
        conn.bad += 1
        # a flood does not get a flood of replies: the first few, and each new kind of error
        if _sparse(conn.bad) or code not in conn.codes:
            conn.codes.add(code)
            conn.send(m.ErrorMsg(code=code, message=message))
            log_event("bad_frame", peer=conn.peer, code=code, count=conn.bad, message=message[:200])
        if code == "too_costly":  # a frame built to cost: no second one from this peer
            log_event("closed", peer=conn.peer, why="frame too costly to decode")
            await conn.close()
            await conn.ws.close(1009, "frame too costly to decode")
            return True
        if conn.bad > self.config.max_bad_frames:
            log_event("closed", peer=conn.peer, why=f"too many bad frames ({code})", count=conn.bad)
            await conn.close()
            await conn.ws.close(1008, f"too many bad frames ({code})")
            return True
        return False

    def _attach_robot(self, conn: _Conn) -> None:
        assert self._loop is not None
        loop = self._loop
        self._sessions += 1
        self._session_conn = conn
        observers = self._observers

        def send(msg: BaseModel) -> None:
            frame = encode(m.to_wire(msg))
            conn.put(frame)
            for o in list(observers):
                o.put(frame)

        self.session = RobotSession(
            self._sessions, self.models, self.spec, self.embodiment, send,
            SessionConfig(watchdog_ticks=self.config.watchdog_ticks, out_dir=self.config.out_dir,
                          audio=self.config.audio,
                          first_observation_s=self.config.first_observation_s),
            self.runtime_config,
            on_end=lambda why: loop.call_soon_threadsafe(self._session_over, conn, why),
            processes=self.live_processes if self.runtime_config.workers == "process" else None)

    def _session_over(self, conn: _Conn, why: str) -> None:
        """The session's thread has ended (a failure, no observation, or the drop): close
        the robot's connection so that its watchdog stops it and it can reconnect."""
        if self._session_conn is conn:
            conn.send(m.ErrorMsg(code="session_ended", message=why))
            asyncio.ensure_future(conn.ws.close(1011, f"session ended: {why}"[:120]))

    def _to_session(self, conn: _Conn, msg: BaseModel) -> None:
        s = self.session
        if s is None or s.ended.is_set():
            conn.send(m.ErrorMsg(code="session_ended", message=s.error or "session ended"
                                 if s else "no session"))
            return
        if isinstance(msg, m.ObservationMsg):
            why = self._bad_observation(msg) or self._bad_tick(s, msg.tick)
            if why:
                conn.send(m.ErrorMsg(code="invalid", message=f"observation: {why}"))
                return
            s.observation(msg)
        elif isinstance(msg, m.Report):
            s.report(msg)
        elif isinstance(msg, m.UtteranceMsg):
            if not msg.text.strip():
                conn.send(m.ErrorMsg(code="no_text", message=(
                    f"utterance {msg.id!r}: no text (there is no ASR front end yet; audio "
                    "frames are accepted alongside text only)")))
            else:
                s.post("say", (msg.text, msg.id))
        elif isinstance(msg, m.EStopMsg):
            s.post("estop" if msg.action == "press" else "estop_reset")

    MAX_TICK = 2**40  # over 1,700 years at 20 Hz: a larger tick is no robot's count

    def _bad_tick(self, session: RobotSession, tick: int) -> str:
        """Observation ticks only go forward, by a bounded step (the client counts one a tick)."""
        if tick > self.MAX_TICK:
            return f"tick {tick} is past {self.MAX_TICK}"
        if session.robot is None:
            return ""  # the session's first observation sets where the count stands
        last = session.robot.observe(render=False).tick
        if tick < last:
            return f"tick {tick} is before the last observation's tick {last}"
        if tick - last > self.config.max_tick_jump:
            return (f"tick {tick} jumps {tick - last} ticks past the last observation's tick "
                    f"{last} (at most {self.config.max_tick_jump})")
        return ""

    def _bad_observation(self, msg: m.ObservationMsg) -> str:
        """Shapes and cameras as the metadata says (else the runtime could not use it)."""
        dof = len(self.embodiment.joint_names)
        for name, a, n in (("state", msg.state, dof + 1), ("velocity", msg.velocity, dof)):
            if a.shape != (n,) or a.dtype.kind != "f" or not np.all(np.isfinite(a)):
                return f"{name} must be {n} finite floats, got {a.dtype} {list(a.shape)}"
        for cam, img in msg.images.items():
            if cam not in self.config.cameras:
                return f"unknown camera {cam[:40]!r}; cameras: {', '.join(self.config.cameras)}"
            if img.dtype != np.uint8 or tuple(img.shape) != tuple(self.config.image_shape):
                return (f"image {cam!r} must be uint8 of the metadata's image_shape "
                        f"{list(self.config.image_shape)}, got {img.dtype} {list(img.shape)}")
        if msg.images and "front" not in msg.images:
            return "the images must include 'front' (the camera the controller reads)"
        return ""

    async def _openpi(self, conn: _Conn, req: m.OpenpiRequest) -> None:
        """openpi's protocol: a dict in, ``{"actions": (chunk, D)}`` out; an error is a text
        frame (openpi's client raises it)."""
        if self.policy is None:
            conn.put("this server has no plain policy loaded")
            return
        t0 = time.perf_counter()
        try:
            out = await asyncio.to_thread(self.policy.infer, req.image, req.state, req.prompt)
        except PolicyError as exc:
            conn.put(f"policy error: {exc}")
            return
        except Exception as exc:  # noqa: BLE001 - a model failure is an error reply
            log.exception("plain policy failed")
            conn.put(f"policy error: {type(exc).__name__}: {exc}")
            return
        out["server_timing"] = {"infer_ms": (time.perf_counter() - t0) * 1000.0}  # type: ignore[assignment]
        conn.put(encode(out))

    # ---- running -----------------------------------------------------------------------
    @property
    def scheme(self) -> str:
        return "wss" if self.config.tls_cert is not None else "ws"

    async def serve(self, ready: threading.Event | None = None) -> None:
        self._loop = asyncio.get_running_loop()
        self._stop = asyncio.Event()
        self._decoder = concurrent.futures.ThreadPoolExecutor(1, thread_name_prefix="frame-decoder")
        tls = tls_context(self.config.tls_cert, self.config.tls_key)
        async with serve(self._handler, self.config.host, self.config.port, ssl=tls,
                         process_request=self._process_request, compression=None,
                         max_size=self.config.max_message_bytes, max_queue=64,
                         ping_interval=self.config.ping_s, ping_timeout=2 * self.config.ping_s,
                         close_timeout=2.0) as server:
            sock = next(iter(server.sockets))
            self.port = sock.getsockname()[1]
            log.info("serving on %s://%s:%d", self.scheme, self.config.host, self.port)
            if ready is not None:
                ready.set()
            await self._stop.wait()
            s = self.session
            if s is not None and self._session_conn is not None:
                self._session_conn.send(m.HaltMsg(category=1, reason="server shutting down"))
                await asyncio.sleep(0.1)
            server.close()
        if self.session is not None:
            self.session.lost("server shut down")
            self.session.join(3.0)
        self.close_processes()
        if self._decoder is not None:
            self._decoder.shutdown(wait=False, cancel_futures=True)
            self._decoder = None

    def shutdown(self) -> None:
        """Thread-safe: stop serving (the robot is told to stop first)."""
        if self._loop is not None and self._stop is not None:
            self._loop.call_soon_threadsafe(self._stop.set)


class ServerThread:
    """The server on a background thread (tests, benchmarks, embedding)."""

    def __init__(self, server: VitaServer) -> None:
        self.server = server
        self._ready = threading.Event()
        self._thread = threading.Thread(target=lambda: asyncio.run(server.serve(self._ready)),
                                        name="vita-e-server", daemon=True)

    def __enter__(self) -> ServerThread:
        self._thread.start()
        if not self._ready.wait(10.0):
            raise RuntimeError("the server did not start within 10 s")
        return self

    @property
    def url(self) -> str:
        return f"{self.server.scheme}://{self.server.config.host}:{self.server.port}"

    def __exit__(self, *exc: object) -> None:
        self.server.shutdown()
        self._thread.join(10.0)


__all__ = ["VitaServer", "ServerConfig", "ServerThread"]
