"""The server over loopback with raw websocket clients: metadata, /healthz, the API key,
bad frames of every kind, size and rate limits, and the one-robot policy. After each
abuse the server keeps serving other clients. Every test is bounded in count and time."""

from __future__ import annotations

import json
import os
import threading
import urllib.error
import urllib.request

import msgpack
import numpy as np
import pytest
from websockets.exceptions import ConnectionClosed, InvalidStatus
from websockets.sync.client import connect

from tests.server.conftest import make_server
from vita_e.server.server import ServerThread
from vita_e.server.wire import decode, encode

KEYS = {"action_dim", "state_dim", "chunk_size", "control_hz", "spec_version"}


def _open(url: str, **kw):
    ws = connect(url, open_timeout=5, legacy=True, **kw)
    meta = decode(ws.recv(timeout=5))
    return ws, meta


def _reply(ws) -> dict:
    """The next reply that is not a broadcast state."""
    while True:
        msg = decode(ws.recv(timeout=5))
        if msg.get("kind") != "state":
            return msg


def _error(ws) -> dict:
    """The next error reply (skipping broadcasts)."""
    for _ in range(1000):
        msg = decode(ws.recv(timeout=5))
        if msg.get("kind") == "error":
            return msg
    raise AssertionError("no error reply")


def _closed_with(ws) -> tuple[int, str]:
    with pytest.raises(ConnectionClosed) as info:
        for _ in range(1000):
            ws.recv(timeout=10)
    assert info.value.rcvd is not None
    return info.value.rcvd.code, info.value.rcvd.reason


def _still_serving(url: str, **kw) -> None:
    ws, meta = _open(url, **kw)
    try:
        assert meta["kind"] == "metadata"
        ws.send(encode({"kind": "hello", "role": "observer"}))
        ws.send(encode({"kind": "bogus"}))
        assert _reply(ws)["code"] == "unknown_kind"
    finally:
        ws.close()


def test_metadata_on_connect_and_healthz(server):
    ws, meta = _open(server.url)
    ws.close()
    assert meta.keys() >= KEYS
    assert meta["action_dim"] == 8 and meta["state_dim"] == 8 and meta["chunk_size"] == 16
    assert meta["control_hz"] == 20 and meta["spec_version"] == "1.0"
    with urllib.request.urlopen(f"http://127.0.0.1:{server.server.port}/healthz", timeout=5) as r:
        assert r.status == 200
        health = json.loads(r.read())
    assert health["ok"] and health["max_connections"] == 64 and health["robot_attached"] is False
    assert health["connections"] >= 0


@pytest.mark.parametrize("frame, code", [
    (b"\xc1\xff\x00garbage", "malformed"),
    ("a text frame", "text_frame"),
    (msgpack.packb([1, 2, 3]), "not_a_map"),
    (msgpack.packb({"text": "hi"}), "no_kind"),
    (msgpack.packb({"kind": "teleport"}), "unknown_kind"),
    (msgpack.packb({"kind": {"__ndarray__": True, "data": b"\0\0", "dtype": "|u1",
                             "shape": [2]}}), "unknown_kind"),
    (msgpack.packb({"kind": "estop", "x": {"__ndarray__": True, "data": b"",
                                           "dtype": "x" * 3000, "shape": [0]}}), "bad_array"),
    (msgpack.packb({"kind": "utterance", "text": 42}), "invalid"),
    (msgpack.packb({"kind": "hello", "role": "admin"}), "invalid"),
    (msgpack.packb({"kind": "observation", "tick": 1, "timestamp": 0.0, "state": "x",
                    "velocity": []}), "invalid"),
    (msgpack.packb({"kind": "observation", "tick": 1, "timestamp": 0.0, "velocity": [],
                    "state": {"__ndarray__": True, "data": b"\0" * 3, "dtype": "<f4",
                              "shape": [8]}}), "bad_array"),
    (msgpack.packb({"kind": "observation", "tick": 1, "timestamp": 0.0, "velocity": [],
                    "state": {"__ndarray__": True, "data": b"", "dtype": "|O",
                              "shape": [0]}}), "bad_array"),
])
def test_a_bad_frame_gets_an_error_reply_and_the_server_keeps_serving(server, frame, code):
    ws, _ = _open(server.url)
    try:
        ws.send(frame)
        reply = _reply(ws)
        assert reply["kind"] == "error" and reply["code"] == code, reply
        ws.send(encode({"kind": "hello", "role": "observer"}))  # the same connection still works
        ws.send(encode({"kind": "estop"}))
        assert _reply(ws)["code"] == "not_robot"
    finally:
        ws.close()
    _still_serving(server.url)


def test_an_oversized_message_closes_that_connection_only(tmp_path):
    with ServerThread(make_server(tmp_path, max_message_bytes=64 * 1024)) as st:
        other, _ = _open(st.url)
        ws, _ = _open(st.url)
        ws.send(encode({"kind": "utterance", "text": "x", "audio": np.zeros(100_000, np.int16)}))
        assert _closed_with(ws)[0] == 1009
        other.send(encode({"kind": "bogus"}))  # the other client is unaffected
        assert _reply(other)["code"] == "unknown_kind"
        other.close()
        _still_serving(st.url)


def test_a_flood_is_rate_limited_then_closed_and_others_are_served(tmp_path):
    with ServerThread(make_server(tmp_path, rate_limit_per_s=50.0, rate_burst=20,
                                  max_bad_frames=40)) as st:
        ws, _ = _open(st.url)
        ws.send(encode({"kind": "hello", "role": "observer"}))
        codes: list[str] = []
        closed: list[ConnectionClosed] = []

        def read() -> None:  # a flooding client that also reads (else TCP backpressure)
            try:
                for _ in range(1000):
                    codes.append(decode(ws.recv(timeout=10)).get("code", ""))
            except ConnectionClosed as exc:
                closed.append(exc)

        reader = threading.Thread(target=read, daemon=True)
        reader.start()
        try:
            for _ in range(400):  # bounded: the server closes long before this
                ws.send(encode({"kind": "bogus"}))
        except ConnectionClosed:
            pass
        reader.join(15)
        assert closed and closed[0].rcvd is not None and closed[0].rcvd.code == 1008
        assert "rate_limited" in codes, (codes, st.server.stats)
        assert st.server.stats.rate_limited > 0
        _still_serving(st.url)


def test_the_api_key_is_required_when_set(tmp_path):
    with ServerThread(make_server(tmp_path, api_key="s3cret")) as st:
        with pytest.raises(InvalidStatus) as info:
            connect(st.url, open_timeout=5, legacy=True)
        assert info.value.response.status_code == 401
        with pytest.raises(InvalidStatus):
            connect(st.url, open_timeout=5, legacy=True,
                    additional_headers={"Authorization": "Api-Key wrong"})
        with urllib.request.urlopen(f"http://127.0.0.1:{st.server.port}/healthz", timeout=5) as r:
            assert r.status == 200  # health needs no key
        _still_serving(st.url, additional_headers={"Authorization": "Api-Key s3cret"})


def test_one_robot_at_a_time_observers_watch_and_cannot_act(server, robot):
    from vita_e.server.client import ClientConfig, RobotClient

    observer, _ = _open(server.url)
    observer.send(encode({"kind": "hello", "role": "observer"}))
    c = RobotClient(robot, ClientConfig(url=server.url))
    c.connect()
    c.say("what do you see")
    c.run(stop_when=lambda cl: bool(cl.record.speech) or cl.tick > 200)
    # a second robot is refused while one is attached (the client above has closed: wait
    # for its session to wind down, attach one by hand, and try a second)
    assert server.server.session.ended.wait(5.0)
    first, _ = _open(server.url)
    first.send(encode({"kind": "hello", "role": "robot"}))
    second, _ = _open(server.url)
    second.send(encode({"kind": "hello", "role": "robot"}))
    reply = _reply(second)
    assert reply["code"] == "robot_attached"
    with pytest.raises(ConnectionClosed) as info:
        second.recv(timeout=5)
    assert info.value.rcvd is not None and info.value.rcvd.code == 1013
    assert server.server.stats.refused_robots == 1
    # the observer got the broadcasts of the first session, and may not speak
    kinds = set()
    for _ in range(200):
        kinds.add(decode(observer.recv(timeout=5))["kind"])
        if {"speech", "state", "decision"} <= kinds:
            break
    assert {"speech", "state", "decision"} <= kinds
    observer.send(encode({"kind": "utterance", "text": "pick up the can"}))
    assert _error(observer)["code"] == "not_robot"
    for ws in (observer, first):
        ws.close()


def test_the_cli_rejects_bad_arguments_in_one_line():
    import subprocess
    import sys

    r = subprocess.run([sys.executable, "-m", "vita_e", "serve", "--port", "70000"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0
    assert "--port 70000" in r.stderr and "Traceback" not in r.stderr
    r = subprocess.run([sys.executable, "-m", "vita_e", "client", "--server",
                        "ws://127.0.0.1:9"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 1 and "cannot connect to ws://127.0.0.1:9" in r.stderr
    assert "Traceback" not in r.stderr


def test_urllib_errors_are_http(server):
    with pytest.raises(urllib.error.HTTPError):  # a plain GET elsewhere is not a websocket
        urllib.request.urlopen(f"http://127.0.0.1:{server.server.port}/", timeout=5)


def test_a_robot_observation_of_the_wrong_shape_is_refused(server):
    ws, _ = _open(server.url)
    try:
        ws.send(encode({"kind": "hello", "role": "robot"}))
        bad = {"kind": "observation", "tick": 1, "timestamp": 0.0,
               "state": np.zeros(8, np.float32), "velocity": np.zeros(3, np.float32),
               "images": {"front": np.zeros((32, 32, 3), np.uint8)}}
        ws.send(encode(bad))
        err = _error(ws)
        assert err["code"] == "invalid" and "velocity" in err["message"]
        ws.send(encode({**bad, "velocity": np.zeros(7, np.float32),
                        "images": {"back": np.zeros((32, 32, 3), np.uint8)}}))
        assert "unknown camera" in _error(ws)["message"]
        ws.send(encode({**bad, "velocity": np.zeros(7, np.float32),
                        "images": {"front": np.zeros((64, 64, 3), np.uint8)}}))
        assert "image_shape [32, 32, 3], got uint8 [64, 64, 3]" in _error(ws)["message"]
    finally:
        ws.close()


def test_a_robot_that_never_sends_an_image_is_told_and_disconnected(tmp_path):
    with ServerThread(make_server(tmp_path, first_observation_s=0.5)) as st:
        ws, _ = _open(st.url)
        ws.send(encode({"kind": "hello", "role": "robot"}))
        assert _error(ws)["code"] == "no_observation"
        assert _closed_with(ws)[0] == 1011
        _still_serving(st.url)  # and the next robot may attach
        ws2, _ = _open(st.url)
        ws2.send(encode({"kind": "hello", "role": "robot"}))
        assert _error(ws2)["code"] == "no_observation"  # a new session, not "attached"
        ws2.close()


def test_an_observation_tick_that_goes_back_or_jumps_is_refused_and_later_ones_still_count(server):
    ws, _ = _open(server.url)
    try:
        ws.send(encode({"kind": "hello", "role": "robot"}))

        def obs(tick: int) -> dict:
            return {"kind": "observation", "tick": tick, "timestamp": tick / 20,
                    "state": np.zeros(8, np.float32), "velocity": np.zeros(7, np.float32),
                    "images": {"front": np.zeros((32, 32, 3), np.uint8)}}

        ws.send(encode(obs(10)))
        for tick, why in ((2**64 - 1, "is past"), (500, "jumps 490 ticks"), (9, "before")):
            ws.send(encode(obs(tick)))
            err = _error(ws)
            assert err["code"] == "invalid" and why in err["message"], err
        ws.send(encode(obs(12)))  # the robot's own count goes on: still the server's view
        session = server.server.session
        for _ in range(200):
            if session.robot is not None and session.robot.observe(render=False).tick == 12:
                break
            threading.Event().wait(0.01)
        assert session.robot.observe(render=False).tick == 12
    finally:
        ws.close()


def _costly_frames() -> dict[str, bytes]:
    """Frames under the size limit whose objects would cost: a million empty lists or maps."""
    n = 4 * 2**20 - 16
    return {"flat": b"\xdd" + n.to_bytes(4, "big") + b"\x90" * n,  # one list of 4M lists
            "nested": b"\xdc\x04\x00" + (b"\xdc\x04\x00" + b"\x90" * 1024) * 1024,
            "maps": b"\xdc\x04\x00" + (b"\xdc\x04\x00" + b"\x80" * 1024) * 1024,
            "ints": b"\xdc\x04\x00" + (b"\xdc\x04\x00" + b"\x01" * 1024) * 1024}


@pytest.mark.parametrize("name", ["flat", "nested", "maps", "ints"])
def test_a_frame_built_to_cost_is_refused_while_it_decodes_and_closes_its_connection(server, name):
    frame = _costly_frames()[name]
    ws, _ = _open(server.url)
    ws.send(frame)
    err = _error(ws)
    assert err["code"] == "too_costly", err
    assert _closed_with(ws)[0] == 1009
    _still_serving(server.url)


def test_the_decoder_limits_count_lists_and_maps_however_they_nest() -> None:
    from vita_e.server.wire import MAX_CONTAINERS, MAX_LIST_LEN, ProtocolError

    for frame in _costly_frames().values():
        with pytest.raises(ProtocolError) as info:
            decode(frame)
        assert info.value.code == "too_costly"
    row = b"\xdc" + MAX_LIST_LEN.to_bytes(2, "big") + b"\x90" * MAX_LIST_LEN  # 1 + 1024 lists
    assert 1 + 3 * (1 + MAX_LIST_LEN) <= MAX_CONTAINERS < 1 + 4 * (1 + MAX_LIST_LEN)
    assert len(decode(b"\x93" + row * 3)) == 3  # within the budget: decoded
    with pytest.raises(ProtocolError) as info:
        decode(b"\x94" + row * 4)  # one row more: past it
    assert info.value.code == "too_costly"
    too_long = b"\xdc" + (MAX_LIST_LEN + 1).to_bytes(2, "big") + b"\xc0" * (MAX_LIST_LEN + 1)
    with pytest.raises(ProtocolError) as info:
        decode(too_long)
    assert info.value.code == "too_costly"


def _health(st) -> dict:
    with urllib.request.urlopen(f"http://127.0.0.1:{st.server.port}/healthz", timeout=5) as r:
        return json.loads(r.read())


def test_one_host_holds_at_most_its_share_of_the_connections(tmp_path):
    with ServerThread(make_server(tmp_path, max_per_peer=4)) as st:
        held = [connect(st.url, open_timeout=5, legacy=True) for _ in range(4)]
        extra = connect(st.url, open_timeout=5, legacy=True)
        code, reason = _closed_with(extra)
        assert code == 1013 and "too many connections from 127.0.0.1" in reason
        assert st.server.stats.refused_peers == 1
        held.pop().close()
        for _ in range(100):  # the server sees the close
            if _health(st)["connections"] == 3:
                break
            threading.Event().wait(0.02)
        _still_serving(st.url)  # a slot of this host is free again
        for ws in held:
            ws.close()


def test_idle_connections_cannot_lock_out_the_robot_and_are_closed_without_a_hello(tmp_path, robot):
    """A full server of connections that never say anything: the robot gets in (the oldest
    silent one makes room), and each silent one is closed at the hello timeout. Those that
    said hello keep their slots."""
    from vita_e.server.client import ClientConfig, RobotClient

    timeout_s = 3.0
    with ServerThread(make_server(tmp_path, max_connections=8, hello_timeout_s=timeout_s)) as st:
        idle = [connect(st.url, open_timeout=5, legacy=True) for _ in range(8)]
        for ws in idle[-3:]:
            decode(ws.recv(timeout=5))  # the metadata
            ws.send(encode({"kind": "hello", "role": "observer"}))
        for _ in range(100):
            if len(st.server._silent) == 5:
                break
            threading.Event().wait(0.02)
        assert _health(st)["connections"] == 8
        c = RobotClient(robot, ClientConfig(url=st.url, reconnect=False))
        c.connect()  # the server is full: the oldest silent connection makes room
        assert _closed_with(idle[0])[0] == 1013
        record = c.run(seconds=0.5)
        assert c.ready_tick is not None and not record.errors and not record.watchdog
        for ws in idle[1:5]:  # the other silent ones: closed at the hello timeout
            code, reason = _closed_with(ws)
            assert code == 1008 and "no hello" in reason
        assert st.server.stats.silent_closed == 5
        for ws in idle[-3:]:  # the observers are still served
            ws.send(encode({"kind": "bogus"}))
            assert _error(ws)["code"] == "unknown_kind"
            ws.close()


def test_two_authorization_headers_are_a_bad_request_not_a_server_error(tmp_path):
    from websockets.datastructures import Headers

    with ServerThread(make_server(tmp_path, api_key="s3cret")) as st:
        headers = Headers()
        headers["Authorization"] = "Api-Key s3cret"
        headers["Authorization"] = "Api-Key other"
        with pytest.raises(InvalidStatus) as info:
            connect(st.url, open_timeout=5, legacy=True, additional_headers=headers)
        assert info.value.response.status_code == 400
        _still_serving(st.url, additional_headers={"Authorization": "Api-Key s3cret"})


def test_a_non_loopback_address_needs_a_key_unless_insecure_is_said(tmp_path):
    import subprocess
    import sys

    def serve(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run([sys.executable, "-m", "vita_e", "serve", "--port", "70000", *args],
                              capture_output=True, text=True, timeout=60,
                              env={k: v for k, v in os.environ.items() if k != "VITA_E_API_KEY"})

    r = serve("--host", "0.0.0.0")
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and "Traceback" not in r.stderr
    assert "--host 0.0.0.0: a non-loopback address needs an API key" in r.stderr
    empty = tmp_path / "key"
    empty.write_text("\n")
    r = serve("--host", "0.0.0.0", "--api-key-file", str(empty))
    assert r.returncode == 2 and f"--api-key-file {empty}: the file is empty" in r.stderr
    # with a key (from the file), or with --insecure, it gets as far as the next check
    empty.write_text("s3cret\n")
    for args in (("--api-key-file", str(empty)), ("--insecure",)):
        r = serve("--host", "0.0.0.0", *args)
        assert r.returncode == 2 and "--port 70000" in r.stderr, r.stderr


def test_the_api_key_comes_from_a_file_the_flag_or_the_environment(tmp_path, monkeypatch):
    import argparse

    from vita_e.server.cli import _api_key

    key = tmp_path / "key"
    key.write_text("from-file\nignored\n")
    monkeypatch.setenv("VITA_E_API_KEY", "from-env")
    ns = argparse.Namespace
    assert _api_key(ns(api_key_file=str(key), api_key="from-flag")) == "from-file"
    assert _api_key(ns(api_key_file=None, api_key="from-flag")) == "from-flag"
    assert _api_key(ns(api_key_file=None, api_key=None)) == "from-env"
    monkeypatch.delenv("VITA_E_API_KEY")
    assert _api_key(ns(api_key_file=None, api_key=None)) is None


def test_bad_frames_are_logged_as_json_lines_and_a_flood_is_not(server, caplog):
    import logging

    caplog.set_level(logging.WARNING, logger="vita_e.server")
    ws, _ = _open(server.url)
    try:
        for _ in range(40):
            ws.send(encode({"kind": "bogus"}))
        ws.send(b"\xc1 not msgpack")
        assert _error(ws)["code"] in ("unknown_kind", "malformed")
        for _ in range(200):  # every reply, so every log line, is out
            if sum(1 for r in caplog.records if "malformed" in r.getMessage()):
                break
            threading.Event().wait(0.01)
    finally:
        ws.close()
    events = [json.loads(r.getMessage()) for r in caplog.records if r.name == "vita_e.server"
              and r.getMessage().startswith("{")]
    bad = [e for e in events if e["event"] == "bad_frame"]
    assert {e["code"] for e in bad} == {"unknown_kind", "malformed"}
    assert all(e["peer"] == "127.0.0.1" for e in bad)
    assert len(bad) == 11  # the first ten, then one for the new code: 41 frames, 11 lines


def test_a_host_that_churns_connections_is_slowed_down(tmp_path):
    with ServerThread(make_server(tmp_path, connect_rate_per_s=0.5, connect_burst=3)) as st:
        for _ in range(3):  # the burst
            ws, meta = _open(st.url)
            assert meta["kind"] == "metadata"
            ws.close()
        ws = connect(st.url, open_timeout=5, legacy=True)
        code, reason = _closed_with(ws)
        assert code == 1013 and "too many new connections" in reason
        threading.Event().wait(2.2)  # one token back at 0.5/s
        _still_serving(st.url)


def test_with_a_robot_key_only_its_holder_attaches_as_the_robot(tmp_path, robot):
    from vita_e.server.client import ClientConfig, RobotClient

    with ServerThread(make_server(tmp_path, api_key="shared", robot_key="robot-only")) as st:
        ws, _ = _open(st.url, additional_headers={"Authorization": "Api-Key shared"})
        ws.send(encode({"kind": "hello", "role": "robot"}))  # the shared key is not enough
        assert _error(ws)["code"] == "robot_key"
        assert _closed_with(ws)[0] == 1008
        assert st.server._session_conn is None  # it never held the robot slot
        _still_serving(st.url, additional_headers={"Authorization": "Api-Key shared"})
        c = RobotClient(robot, ClientConfig(url=st.url, api_key="robot-only"))
        c.connect()
        record = c.run(seconds=0.3)
        assert c.ready_tick is not None and not record.errors
