"""The robot client does not trust its server: a frame it cannot validate (a chunk of the
wrong shape or not finite, a halt of an unknown category, something that is not a message)
stops the robot at once, runs nothing of it, is recorded, and is reported to the server.

The server here is a hostile test double (named so): a loopback websocket server that speaks
the protocol correctly - metadata, heartbeats, a task and its chunks - and then sends one bad
frame, with heartbeats going on, so that only the bad frame can be what stops the robot."""

from __future__ import annotations

import threading
import time
from typing import Any

import numpy as np
import pytest
from websockets.sync.server import serve

from vita_e.server import messages as m
from vita_e.server.client import ClientConfig, RobotClient
from vita_e.server.wire import decode, encode


def _good_chunk(robot: Any) -> np.ndarray:
    """From where the arm is, joint 2 moving steadily, gripper open: a chunk it can run."""
    state = robot.observe(render=False).state
    out = np.repeat(np.concatenate([state[:7], [1.0]])[None], 16, axis=0).astype(np.float32)
    out[:, 1] += 0.01 * np.arange(1, 17)
    return out


class HostileServer:
    """Sends ``bad`` (a map, or raw bytes) once the task's first chunk has been applied;
    keeps the heartbeat going; keeps every frame the client sends."""

    def __init__(self, bad: Any, good: np.ndarray) -> None:
        self.bad = bad
        self.good = good
        self.received: list[Any] = []
        self.bad_sent_at: float | None = None
        self._server = serve(self._session, "127.0.0.1", 0, compression=None)
        self.url = f"ws://127.0.0.1:{self._server.socket.getsockname()[1]}"
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)
        self._done = threading.Event()

    def __enter__(self) -> HostileServer:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._done.set()
        self._server.shutdown()
        self._thread.join(5.0)

    def _session(self, ws: Any) -> None:
        ws.send(encode(m.to_wire(m.Metadata(
            spec_version="test", embodiment="panda", action_dim=8, state_dim=8, chunk_size=16,
            control_hz=20.0, observation_hz=10.0, image_shape=[32, 32, 3], cameras=["front"],
            watchdog_ticks=10, max_message_bytes=2**20, rate_limit_per_s=100.0))))
        threading.Thread(target=self._listen, args=(ws,), daemon=True).start()
        beat = 0

        def heartbeat() -> None:
            nonlocal beat
            beat += 1
            ws.send(encode(m.to_wire(m.StateMsg(tick=beat, states={"I": "acting", "II": "hearing"},
                                                roles={"I": "active", "II": "standby"},
                                                robot_attached=True))))

        for _ in range(4):
            heartbeat()
            time.sleep(0.05)
        ws.send(encode(m.to_wire(m.TaskMsg(model="I", epoch=1, instruction="pick up the can"))))
        ws.send(encode(m.to_wire(m.ChunkMsg(model="I", epoch=1, index=0, obs_tick=0,
                                                    actions=self.good))))
        for _ in range(6):
            heartbeat()
            time.sleep(0.05)
        self.bad_sent_at = time.perf_counter()
        ws.send(self.bad if isinstance(self.bad, bytes) else encode(self.bad))
        while not self._done.is_set():
            try:
                heartbeat()
            except Exception:  # noqa: BLE001 - the client went away: the session is over
                return
            time.sleep(0.05)

    def _listen(self, ws: Any) -> None:
        try:
            for frame in ws:
                self.received.append(decode(frame))
        except Exception:  # noqa: BLE001 - the connection closed
            return


def _chunk(actions: Any) -> dict[str, Any]:
    return {"kind": "chunk", "model": "I", "epoch": 1, "index": 1, "obs_tick": 0,
            "actions": actions}


@pytest.mark.parametrize(("bad", "code", "why"), [
    (_chunk(np.zeros((16, 3), np.float32)), "bad_chunk", "shape (16, 3)"),
    (_chunk(np.zeros((8,), np.float32)), "bad_chunk", "shape (8,)"),
    (_chunk(np.zeros((0, 8), np.float32)), "bad_chunk", "shape (0, 8)"),
    (_chunk(np.full((16, 8), np.nan, np.float32)), "bad_chunk", "not finite"),
    ({"kind": "halt", "category": 9, "reason": "stop"}, "invalid", "halt"),
    ({"kind": "teleport", "where": "anywhere"}, "invalid", ""),
    (b"\xc1 not msgpack", None, ""),
], ids=["16x3", "8", "0x8", "nan", "halt-category-9", "unknown-kind", "garbage"])
def test_a_frame_the_client_cannot_validate_stops_the_robot_and_is_recorded(robot, bad, code, why):
    with HostileServer(bad, _good_chunk(robot)) as srv:
        c = RobotClient(robot, ClientConfig(url=srv.url, reconnect=False))
        c.connect()
        record = c.run(seconds=1.5)
    assert srv.bad_sent_at is not None and record.chunks == 1  # the good chunk ran, not the bad
    assert record.moved_ticks  # and the arm moved on it
    stops = [h for h in record.halts if h["cause"].startswith("invalid server message")]
    assert stops == record.halts and len(stops) == 1 and stops[0]["category"] == 1
    assert not record.watchdog  # the heartbeat never stopped: the bad frame alone stopped it
    (error,) = record.errors
    assert (code is None or error["code"] == code) and why in error["message"]
    assert why in stops[0]["cause"]
    assert stops[0]["wall"] - srv.bad_sent_at < 1.0  # at the loop's next tick (a loaded machine's margin)
    # the robot came to rest and stayed there: no action after the stop
    stop_tick = stops[0]["tick"]
    assert all(t <= stop_tick for t in record.moved_ticks)
    assert robot.is_stopped()
    reports = [it for f in srv.received if isinstance(f, dict) and f.get("kind") == "report"
               for it in f.get("items", [])]
    assert any(it.get("type") == "local_stop" and "invalid server message" in it.get("detail", "")
               for it in reports)  # the server hears why: its core stops the task too


def test_the_client_says_when_an_utterance_went_unheard_and_why_the_robot_stopped(robot, capsys):
    """Applied by hand, as they would arrive (no server needed to show what is printed)."""
    c = RobotClient(robot, ClientConfig(url="ws://127.0.0.1:9", echo=True))
    c._apply(m.DecisionMsg(uid=1, id="u1", outcome="failed"))
    c._apply(m.DecisionMsg(uid=2, id="u2", outcome="answered"))
    c._apply(m.HaltMsg(category=1, reason="fault"))
    out = capsys.readouterr().out.splitlines()
    assert any("[not heard] utterance u1: its model failed" in line for line in out)
    assert not any("u2" in line for line in out)
    assert any("[robot stopped] by the server (category 1): fault" in line for line in out)
    assert c.record.decisions == {"u1": "failed", "u2": "answered"}
