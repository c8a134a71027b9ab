"""wss:// end to end, over loopback: the robot client trusts the server's certificate from a
CA file and runs a session; without that trust, or over plain ws://, it does not connect.

``tls/server.crt`` and ``tls/server.key`` are a self-signed certificate for 127.0.0.1 made
for these tests only (never for a deployment), valid for a century:
``openssl req -x509 -newkey rsa:2048 -nodes -keyout server.key -out server.crt -days 36500
-subj "/CN=vita-e test server" -addext "subjectAltName=IP:127.0.0.1,DNS:localhost"``."""

from __future__ import annotations

import json
import ssl
import urllib.request
from pathlib import Path

import pytest

from tests.server.conftest import make_server
from vita_e.server.client import ClientConfig, ClientError, RobotClient
from vita_e.server.server import ServerThread

TLS = Path(__file__).resolve().parent / "tls"


@pytest.fixture
def tls_server(tmp_path):
    with ServerThread(make_server(tmp_path, tls_cert=TLS / "server.crt",
                                  tls_key=TLS / "server.key")) as st:
        yield st


def test_the_robot_client_runs_a_session_over_wss_trusting_the_ca_file(tls_server, robot):
    assert tls_server.url.startswith("wss://127.0.0.1:")
    c = RobotClient(robot, ClientConfig(url=tls_server.url, ca_file=str(TLS / "server.crt")))
    c.connect()
    c.say("what do you see")
    record = c.run(stop_when=lambda cl: bool(cl.record.decisions) or cl.tick > 200)
    assert record.decisions == {"1": "answered"} and not record.errors
    ctx = ssl.create_default_context(cafile=str(TLS / "server.crt"))
    url = f"https://127.0.0.1:{tls_server.server.port}/healthz"
    with urllib.request.urlopen(url, timeout=5, context=ctx) as r:
        assert json.loads(r.read())["ok"]


def test_without_the_servers_certificate_trusted_or_over_plain_ws_it_does_not_connect(
        tls_server, robot):
    untrusted = RobotClient(robot, ClientConfig(url=tls_server.url, reconnect=False))
    with pytest.raises(ClientError, match="CERTIFICATE_VERIFY_FAILED"):
        untrusted.connect()
    plain = RobotClient(robot, ClientConfig(url=tls_server.url.replace("wss://", "ws://"),
                                            reconnect=False, connect_timeout_s=3.0))
    with pytest.raises(ClientError, match="cannot connect|sent no VITA-E metadata"):
        plain.connect()
    bad_ca = RobotClient(robot, ClientConfig(url=tls_server.url, ca_file="/nonexistent.pem"))
    with pytest.raises(ClientError, match="--ca-file /nonexistent.pem: cannot load it"):
        bad_ca.connect()
