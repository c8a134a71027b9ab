"""The two commands a user runs, as separate processes with the shipped models:
``vita-e serve`` and ``vita-e client --timeline <scenario>``. The scenario's stop lands on
the client's robot, the answer is cut, and the server's session trace conforms to the
spec (``vita-e trace check``)."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _env() -> dict[str, str]:
    return {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}


def _serve(tmp_path: Path, port: int, env: dict[str, str], **output) -> subprocess.Popen:
    """``vita-e serve`` in a process of its own, its sessions under ``tmp_path / "serve"``."""
    return subprocess.Popen([sys.executable, "-m", "vita_e", "serve", "--port", str(port),
                             "--out", str(tmp_path / "serve")], cwd=ROOT, env=env, **output)


def _wait_listening(server: subprocess.Popen, port: int) -> None:
    """Until the server accepts connections (its models load first), or 120 s."""
    deadline = time.time() + 120
    while time.time() < deadline:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
            return
        except OSError:
            assert server.poll() is None, server.stdout.read() if server.stdout else "server exited"
            time.sleep(0.2)


def test_serve_and_client_processes_run_a_scenario(tmp_path):
    port, env = _free_port(), _env()
    server = _serve(tmp_path, port, env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        _wait_listening(server, port)
        r = subprocess.run([sys.executable, "-m", "vita_e", "client", "--server",
                            f"ws://127.0.0.1:{port}", "--timeline",
                            "spec/scenarios/emergency_stop_during_speech.yaml",
                            "--out", str(tmp_path / "client")],
                           cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
        # the same timeline expecting what cannot happen: the stop ignored, the answer
        # never cut. The client judges it on what reached its robot and exits 1
        scenario = yaml.safe_load((ROOT / "spec/scenarios/emergency_stop_during_speech.yaml").read_text())
        scenario["expect"] = [*scenario["expect"], {"type": "ignored", "after": "stop"}]
        wrong = tmp_path / "wrong.yaml"
        wrong.write_text(yaml.safe_dump(scenario))
        time.sleep(1.0)  # the first session winds down before the next robot attaches
        r_wrong = subprocess.run([sys.executable, "-m", "vita_e", "client", "--server",
                                  f"ws://127.0.0.1:{port}", "--timeline", str(wrong),
                                  "--out", str(tmp_path / "client2")],
                                 cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    finally:
        server.send_signal(signal.SIGTERM)
        out, _ = server.communicate(timeout=30)
    assert r.returncode == 0, (r.stdout[-2000:], r.stderr[-2000:])
    assert "2 of 2 expectations met" in r.stdout, r.stdout[-2000:]
    assert server.returncode == 0, out[-2000:]
    assert r_wrong.returncode == 1, (r_wrong.stdout[-2000:], r_wrong.stderr[-2000:])
    assert "expectation not met: 'stop' was not ignored (decision halted)" in r_wrong.stdout
    assert "2 of 3 expectations met (exit 1)" in r_wrong.stdout
    verdicts = json.loads((tmp_path / "client2" / "client_record.json").read_text())["verdicts"]
    assert [v["passed"] for v in verdicts] == [True, True, False]
    # it said what it was doing while it loaded, and when it was ready
    assert "vita-e serve: loading the controller" in out and "models loaded in" in out
    assert "vita-e serve: ready" in out
    rec = json.loads((tmp_path / "client" / "client_record.json").read_text())
    assert any(h["cause"].startswith("server") for h in rec["halts"])
    assert any(s.get("cut") for s in rec["speech"]), rec["speech"]
    assert not rec["watchdog"] and set(rec["decisions"].values()) >= {"halted"}
    status = json.loads((tmp_path / "serve" / "session-1" / "session.json").read_text())
    assert status["state"] == "ended" and status["record"] == "record.json"
    trace = tmp_path / "serve" / "session-1" / "trace.jsonl"
    check = subprocess.run([sys.executable, "-m", "vita_e", "trace", "check", str(trace)],
                           cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert check.returncode == 0 and "every invariant holds" in check.stdout, check.stdout


def test_a_server_killed_outright_leaves_its_session_status_and_a_whole_trace(tmp_path):
    """SIGKILL: no handler runs, so no record.json. What is left says what happened:
    session.json still says 'running', and the trace, flushed line by line, ends with a
    whole line."""
    port, env = _free_port(), _env()
    server = _serve(tmp_path, port, env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    client = None
    try:
        _wait_listening(server, port)
        client = subprocess.Popen([sys.executable, "-m", "vita_e", "client", "--server",
                                   f"ws://127.0.0.1:{port}", "--seconds", "60",
                                   "--out", str(tmp_path / "client")],
                                  cwd=ROOT, env=env, stdin=subprocess.PIPE,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, text=True)
        session = tmp_path / "serve" / "session-1"
        trace = session / "trace.jsonl"
        deadline = time.time() + 60
        while time.time() < deadline and not (trace.exists() and trace.stat().st_size > 20_000):
            time.sleep(0.1)
        assert trace.exists() and trace.stat().st_size > 20_000
        server.kill()
        server.wait(timeout=10)
        status = json.loads((session / "session.json").read_text())
        assert status["state"] == "running" and status["record"] is None
        assert status["deadlines"]["decision_deadline_ticks"] >= 4
        assert not (session / "record.json").exists()
        lines = trace.read_text().splitlines()
        assert len(lines) > 50
        for line in lines:  # every line whole, the last one too
            json.loads(line)
    finally:
        if server.poll() is None:
            server.kill()
        if client is not None:
            client.kill()
            client.wait(timeout=10)
