"""The server's side of a remote robot: what the runtime sees in place of a local one.

:class:`RemoteRobot` answers ``observe`` with the newest observation the client
streamed; :class:`RemoteLink` is the runtime's :class:`~vita_e.runtime.runtime.RobotLink`
over the network: chunks, halts, retractions and new tasks become messages to the
client, and the client's per-tick reports become the events the core needs
(``ChunkExecuted``, ``RetractionDone``, robot faults). Both are fed from the network
thread and read by the control loop, hence the lock.
"""

from __future__ import annotations

import threading
from collections.abc import Callable

import numpy as np
from pydantic import BaseModel

from vita_e.fsm import events as ev
from vita_e.robot.embodiment import EmbodimentSpec
from vita_e.robot.protocol import Observation, RobotMode
from vita_e.runtime.robot_driver import DriverTick
from vita_e.server import messages as m


def observation_from(msg: m.ObservationMsg) -> Observation:
    try:
        mode = RobotMode(msg.mode)
    except ValueError:
        mode = RobotMode.READY
    return Observation(images=dict(msg.images), state=np.asarray(msg.state, np.float64),
                       velocity=np.asarray(msg.velocity, np.float64), time=msg.timestamp,
                       tick=msg.tick, mode=mode, stopped=msg.stopped)


class RemoteRobot:
    """The newest observation from the robot client (only what the runtime reads)."""

    def __init__(self, embodiment: EmbodimentSpec, control_period: float,
                 first: Observation) -> None:
        self.embodiment = embodiment
        self.control_period = control_period
        self._obs = first
        self._lock = threading.Lock()

    def update(self, obs: Observation) -> None:
        with self._lock:
            if obs.tick >= self._obs.tick or not obs.images:
                self._obs = obs if obs.images else Observation(
                    self._obs.images, obs.state, obs.velocity, obs.time, obs.tick, obs.mode,
                    obs.stopped)

    @property
    def mode(self) -> RobotMode:
        return self._obs.mode

    def observe(self, *, render: bool = True) -> Observation:
        with self._lock:
            return self._obs


class _Plan:
    """Marker for ``RemoteLink.buffer``: the client reports a chunk in its buffer."""


class RemoteLink:
    """Commands to the robot client; its reports back as the core's events."""

    def __init__(self, send: Callable[[BaseModel], None]) -> None:
        self._send = send
        self._lock = threading.Lock()
        self._items: list[m.ReportItem] = []
        self._last: m.Report | None = None
        self._moved = False
        self._client_stops = 0  # the client's own stops heard of (the loop thread's: step, retract)
        self.successes: list[tuple[int, float]] = []  # (epoch, client timestamp)
        self._plan = _Plan()

    # ---- from the network thread ------------------------------------------------
    def report(self, msg: m.Report) -> None:
        with self._lock:
            self._items.extend(msg.items)
            self._moved = self._moved or msg.moved
            self._last = msg

    # ---- the RobotLink the runtime drives -----------------------------------------
    @property
    def buffer(self) -> object | None:
        last = self._last
        return self._plan if last is not None and last.executing else None

    def start_task(self, instruction: str, model: str | None = None,
                   epoch: int | None = None) -> None:
        assert model is not None and epoch is not None, "a remote loop needs its model and epoch"
        self._send(m.TaskMsg(model=model, epoch=epoch, instruction=instruction,  # type: ignore[arg-type]
                             stops_heard=self._client_stops))

    def execute(self, model: str, epoch: int, index: int, actions: np.ndarray,
                obs_tick: int) -> None:
        self._send(m.ChunkMsg(model=model, epoch=epoch, index=index, obs_tick=obs_tick,  # type: ignore[arg-type]
                              actions=np.asarray(actions, np.float32)))

    def halt(self, category: int, reason: str, immediate: bool = False) -> bool:
        self._send(m.HaltMsg(category=category, reason=reason))
        return True

    def retract(self, retraction: int) -> bool:
        self._send(m.RetractMsg(retraction=retraction, stops_heard=self._client_stops))
        return True

    def cancel_loop(self, model: str, epoch: int) -> None:
        self._send(m.CancelMsg(model=model, epoch=epoch))  # type: ignore[arg-type]

    def step(self) -> DriverTick:
        with self._lock:
            items, self._items = self._items, []
            moved, self._moved = self._moved, False
            last = self._last
        out = DriverTick(moved=moved, stopped=True if last is None else last.stopped,
                         mode="ready" if last is None else last.mode)
        for it in items:
            if it.type == "chunk_executed" and it.model and it.epoch is not None \
                    and it.index is not None:
                out.events.append(ev.ChunkExecuted(it.model, it.epoch, it.index))
            elif it.type == "retraction_done" and it.retraction is not None:
                out.events.append(ev.RetractionDone(it.retraction))
            elif it.type == "fault" or (it.type == "local_stop" and it.detail != "estop"):
                if it.type == "local_stop":
                    self._client_stops += 1  # RetractMsg.stops_heard
                # a client that stopped on its own (watchdog): the core must stop acting too
                # (the e-stop comes separately, as the estop message)
                out.events.append(ev.Fault(None, f"robot client: {it.detail}"))
            elif it.type == "task_success" and it.epoch is not None:
                self.successes.append((it.epoch, last.timestamp if last else 0.0))
            if it.type in ("fault", "local_stop", "task_success"):
                out.notes.append(f"client {it.type}: {it.detail}".rstrip(": "))
        return out


__all__ = ["RemoteRobot", "RemoteLink", "observation_from"]
