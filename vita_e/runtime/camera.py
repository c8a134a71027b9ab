"""The real-time runtime's camera thread: images are rendered off the control loop.

A render takes 15-40 ms on these CPUs (more while both models infer), and in the
loop it shared the 50 ms tick with the arm's physics steps. The loop now only takes a
snapshot (:class:`~vita_e.robot.protocol.SnapshotCamera`, microseconds) when a model
worker asks for an observation; this thread renders it, with the GIL released inside
MuJoCo, and hands the observation over. Requests are served in order, so frames kept
for the video stay in tick order. :attr:`CameraThread.latest` is the newest image made,
for a caller content with a frame a tick old (a camera's latest frame).
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable

from vita_e.robot.protocol import Observation, SnapshotCamera

Deliver = Callable[[Observation | None, BaseException | None], None]


class CameraThread:
    """Renders the snapshots of one robot, one at a time, on its own thread."""

    def __init__(self, robot: SnapshotCamera) -> None:
        self._robot = robot
        self._work: queue.Queue[tuple[object, Deliver] | None] = queue.Queue()
        self.latest: Observation | None = None  # the newest rendered observation
        self._thread = threading.Thread(target=self._run, name="camera", daemon=True)
        self._thread.start()

    def submit(self, deliver: Deliver) -> None:
        """Snapshot the robot now (the caller's thread: the control loop) and render it
        here; ``deliver(observation, None)`` follows, or ``deliver(None, error)``."""
        self._work.put((self._robot.snapshot(), deliver))

    def close(self, timeout: float = 5.0) -> bool:
        """Render what was asked for, then stop; False if that took longer than ``timeout``."""
        self._work.put(None)
        self._thread.join(timeout)
        return not self._thread.is_alive()

    def _run(self) -> None:
        while True:
            item = self._work.get()
            if item is None:
                return
            snapshot, deliver = item
            try:
                obs = self._robot.render_snapshot(snapshot)
            except Exception as exc:  # noqa: BLE001 - the worker that asked reports it
                deliver(None, exc)
            else:
                self.latest = obs
                deliver(obs, None)


__all__ = ["CameraThread"]
