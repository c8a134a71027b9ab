"""The real-time runtime's camera thread: images are rendered off the control loop.

A render takes 15-40 ms on these CPUs (more while both models infer), and in the
loop it shared the 50 ms tick with the arm's physics steps. The loop now only takes a
snapshot (:class:`~vita_e.robot.protocol.SnapshotCamera`, microseconds) when a model
worker asks for an observation; this thread renders it, with the GIL released inside
MuJoCo, and hands the observation over. :attr:`CameraThread.latest` is the newest image
made, for a caller content with a frame a tick old (a camera's latest frame).

Two kinds of request, so that the video never delays a model: an *urgent* one (a model
waiting for its image) is rendered before any video frame still queued, and video frames
are rendered in the order they were asked for, so they stay in tick order. A request
content with an image ``reuse_ticks`` old shares a render already running or queued for
such a tick instead of adding one (one render of a tick serves every request of it: the
video's frame and the model's image of the same tick cost one render, not two).
"""

from __future__ import annotations

import collections
import threading
from collections.abc import Callable
from dataclasses import dataclass, field

from vita_e.robot.protocol import Observation, SnapshotCamera

Deliver = Callable[[Observation | None, BaseException | None], None]


@dataclass
class _Render:
    """One snapshot to render and everyone waiting for its image."""

    snapshot: object
    tick: int
    delivers: list[Deliver] = field(default_factory=list)


class CameraThread:
    """Renders the snapshots of one robot, one at a time, on its own thread."""

    def __init__(self, robot: SnapshotCamera) -> None:
        self._robot = robot
        self._cond = threading.Condition()
        self._urgent: collections.deque[_Render] = collections.deque()
        self._frames: collections.deque[_Render] = collections.deque()
        self._current: _Render | None = None  # the render in progress
        self._closing = False
        self.latest: Observation | None = None  # the newest rendered observation
        self.renders = 0  # renders made (shared requests count once)
        self._thread = threading.Thread(target=self._run, name="camera", daemon=True)
        self._thread.start()

    def submit(self, deliver: Deliver, *, tick: int = 0, urgent: bool = True,
               reuse_ticks: int | None = None) -> None:
        """Snapshot the robot now (the caller's thread: the control loop) and render it
        here; ``deliver(observation, None)`` follows, or ``deliver(None, error)``.

        ``tick``: the robot's tick now. ``urgent``: a model waits for it (rendered before
        queued video frames). ``reuse_ticks``: share a render running or queued for a tick
        at most this many ticks before ``tick`` (None: always a render of its own)."""
        with self._cond:
            if self._closing:
                raise RuntimeError("camera closed")
            shared = self._shareable(tick, reuse_ticks)
            if shared is not None:
                shared.delivers.append(deliver)
                if urgent and self._frames and shared is self._frames[0]:
                    self._urgent.append(self._frames.popleft())  # the oldest frame: order kept
                return
            render = _Render(self._robot.snapshot(), tick, [deliver])
            (self._urgent if urgent else self._frames).append(render)
            self._cond.notify()

    def _shareable(self, tick: int, reuse_ticks: int | None) -> _Render | None:
        if reuse_ticks is None:
            return None
        candidates = [self._current, *self._urgent, self._frames[0] if self._frames else None]
        fresh = [r for r in candidates if r is not None and tick - reuse_ticks <= r.tick <= tick]
        return max(fresh, key=lambda r: r.tick) if fresh else None

    def close(self, timeout: float = 5.0) -> bool:
        """Render what was asked for, then stop; False if that took longer than ``timeout``."""
        with self._cond:
            self._closing = True
            self._cond.notify()
        self._thread.join(timeout)
        return not self._thread.is_alive()

    def _next(self) -> _Render | None:
        with self._cond:
            while not (self._urgent or self._frames or self._closing):
                self._cond.wait()
            queue = self._urgent or self._frames
            if not queue:
                return None  # closing, and everything asked for was rendered
            self._current = queue.popleft()
            return self._current

    def _run(self) -> None:
        while True:
            render = self._next()
            if render is None:
                return
            try:
                obs = self._robot.render_snapshot(render.snapshot)
            except Exception as exc:  # noqa: BLE001 - the worker that asked reports it
                obs, err = None, exc
            else:
                err = None
                self.latest = obs
            with self._cond:  # no request joins it from now on
                self._current = None
                self.renders += 1
                delivers = list(render.delivers)
            for deliver in delivers:
                deliver(obs, err)


__all__ = ["CameraThread"]
