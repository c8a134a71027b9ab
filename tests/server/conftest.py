"""Server-client test fixtures: a server on a loopback port with scripted models (test
doubles, named so: the transport is under test, not the models), the real MuJoCo
robot, and a TCP proxy that can freeze or cut the connection (a network fault)."""

from __future__ import annotations

import os
import socket
import threading
from collections.abc import Iterator
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import contextlib

import pytest  # noqa: E402

from tests.runtime.conftest import SMALL, WIDE_DEADLINES, WIDE_PACE_TICKS, scripted_models  # noqa: E402
from vita_e.robot.embodiment import PANDA  # noqa: E402
from vita_e.robot.scene import make_scene  # noqa: E402
from vita_e.robot.sim import MujocoRobot  # noqa: E402
from vita_e.runtime import RuntimeConfig  # noqa: E402
from vita_e.server.server import ServerConfig, ServerThread, VitaServer  # noqa: E402


def make_server(tmp: Path, **cfg) -> VitaServer:
    """A server of scripted models under the spec with wide deadlines (the transport is under
    test, not how fast a loaded machine decides: see tests.runtime.conftest.spec_with_deadlines)."""
    from vita_e.server.plain_policy import PlainPolicy, PolicyShape

    policy = PlainPolicy(scripted_models()[0], PolicyShape((32, 32, 3), 8, 8, 16))
    return VitaServer(scripted_models(), WIDE_DEADLINES, PANDA, policy=policy,
                      config=ServerConfig(port=0, out_dir=tmp, image_shape=(32, 32, 3), **cfg),
                      runtime_config=RuntimeConfig(clock="real", chunk_pace_ticks=WIDE_PACE_TICKS))


@pytest.fixture
def server(tmp_path: Path) -> Iterator[ServerThread]:
    with ServerThread(make_server(tmp_path)) as st:
        yield st


@pytest.fixture
def robot() -> Iterator[MujocoRobot]:
    r = MujocoRobot(make_scene(["can", "toy", "basket"], seed=1), config=SMALL)
    yield r
    r.close()


class Proxy:
    """A loopback TCP proxy: ``freeze()`` stops forwarding server -> client (a server
    gone silent), ``cut()`` closes every connection (a dropped link)."""

    def __init__(self, target_port: int) -> None:
        self.target = ("127.0.0.1", target_port)
        self.listener = socket.create_server(("127.0.0.1", 0))
        self.port = self.listener.getsockname()[1]
        self.frozen = threading.Event()
        self._socks: list[socket.socket] = []
        self._lock = threading.Lock()
        self._closed = False
        threading.Thread(target=self._accept, daemon=True).start()

    @property
    def url(self) -> str:
        return f"ws://127.0.0.1:{self.port}"

    def _accept(self) -> None:
        while not self._closed:
            try:
                client, _ = self.listener.accept()
            except OSError:
                return
            upstream = socket.create_connection(self.target)
            with self._lock:
                self._socks += [client, upstream]
            threading.Thread(target=self._pipe, args=(client, upstream, False), daemon=True).start()
            threading.Thread(target=self._pipe, args=(upstream, client, True), daemon=True).start()

    def _pipe(self, src: socket.socket, dst: socket.socket, downstream: bool) -> None:
        try:
            while True:
                data = src.recv(65536)
                if not data:
                    break
                while downstream and self.frozen.is_set():
                    if self._closed:
                        return
                    threading.Event().wait(0.01)
                dst.sendall(data)
        except OSError:
            pass
        finally:
            for s in (src, dst):
                with contextlib.suppress(OSError):
                    s.shutdown(socket.SHUT_RDWR)

    def freeze(self) -> None:
        self.frozen.set()

    def cut(self) -> None:
        self.frozen.clear()
        with self._lock:
            socks, self._socks = self._socks, []
        for s in socks:
            try:
                s.shutdown(socket.SHUT_RDWR)
                s.close()
            except OSError:
                pass

    def close(self) -> None:
        self._closed = True
        self.cut()
        self.listener.close()
