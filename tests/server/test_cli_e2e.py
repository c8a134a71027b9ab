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

ROOT = Path(__file__).resolve().parents[2]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_serve_and_client_processes_run_a_scenario(tmp_path):
    port = _free_port()
    env = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    server = subprocess.Popen([sys.executable, "-m", "vita_e", "serve", "--port", str(port),
                               "--out", str(tmp_path / "serve")], cwd=ROOT, env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.time() + 120
        while time.time() < deadline:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
                break
            except OSError:
                assert server.poll() is None, server.stdout.read()
                time.sleep(0.2)
        r = subprocess.run([sys.executable, "-m", "vita_e", "client", "--server",
                            f"ws://127.0.0.1:{port}", "--timeline",
                            "spec/scenarios/emergency_stop_during_speech.yaml",
                            "--out", str(tmp_path / "client")],
                           cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    finally:
        server.send_signal(signal.SIGTERM)
        out, _ = server.communicate(timeout=30)
    assert r.returncode == 0, r.stderr[-2000:]
    assert server.returncode == 0, out[-2000:]
    # it said what it was doing while it loaded, and when it was ready
    assert "vita-e serve: loading the controller" in out and "models loaded in" in out
    assert "vita-e serve: ready" in out
    rec = json.loads((tmp_path / "client" / "client_record.json").read_text())
    assert any(h["cause"].startswith("server") for h in rec["halts"])
    assert any(s.get("cut") for s in rec["speech"]), rec["speech"]
    assert not rec["watchdog"] and set(rec["decisions"].values()) >= {"halted"}
    trace = tmp_path / "serve" / "session-1" / "trace.jsonl"
    check = subprocess.run([sys.executable, "-m", "vita_e", "trace", "check", str(trace)],
                           cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert check.returncode == 0 and "every invariant holds" in check.stdout, check.stdout
