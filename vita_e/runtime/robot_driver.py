"""The robot side of the runtime: a chunk buffer executed one action per tick.

The buffer holds the newest chunk. A chunk computed from the observation of
tick ``j`` that starts at tick ``k`` begins at its action ``k - j``: the actions
for the ticks that passed while it was computed are skipped (receding horizon,
aligned in time). A new chunk replaces what is left of the old one.

``halt_policy``:

* ``"immediate"`` (ours): a halt stops the robot at the tick it is commanded,
  in the middle of a chunk;
* ``"between_chunks"`` (the authors' client, a baseline): a [HALT]/fault stop
  waits until the chunk in progress has run out. The e-stop input is always
  immediate.

``ensemble`` > 1 blends, for each tick, the newest chunk's action with what the
previous ``ensemble - 1`` chunks of the same action loop planned for that tick
(temporal ensembling, as in ACT): the flow-matching samples' noise averages out.
Only chunks of the live loop blend; a halt, a new loop or a retraction clears them.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from vita_e.fsm import events as ev
from vita_e.robot.action_stack import RetractionState
from vita_e.robot.protocol import ActionStatus, Robot, RobotMode

HaltPolicy = Literal["immediate", "between_chunks"]


def chunk_problem(actions: object, action_dim: int) -> str | None:
    """What is wrong with an action chunk for a robot with ``action_dim`` actions a step, or
    None when it can be executed: a 2-D array of finite real numbers, (steps >= 1, action_dim).
    A model, a worker or a server that hands over anything else is faulty, and nothing of it
    may reach the robot. (Any number of steps: an expert of another chunk size is no fault.)"""
    if not isinstance(actions, np.ndarray):
        return f"not an array ({type(actions).__name__})"
    if actions.dtype.kind not in "fiu":
        return f"dtype {actions.dtype} is not a real number"
    if actions.ndim != 2 or actions.shape[1] != action_dim or actions.shape[0] < 1:
        return f"shape {tuple(actions.shape)}, expected (n >= 1, {action_dim})"
    if not np.isfinite(actions).all():
        return "not finite (NaN or infinity)"
    return None


class BadChunk(ValueError):
    """An action chunk that cannot be executed (see :func:`chunk_problem`)."""


@dataclass
class ChunkInBuffer:
    model: str
    epoch: int
    index: int
    actions: np.ndarray
    position: int  # next action to execute
    older: tuple[tuple[np.ndarray, int], ...] = ()  # earlier chunks of the loop, with offsets

    def action(self) -> np.ndarray:
        """This tick's action: the newest plan, blended with the older plans for this tick."""
        plans = [self.actions[self.position]]
        for actions, offset in self.older:
            j = self.position + offset
            if 0 <= j < len(actions):
                plans.append(actions[j])
        return plans[0] if len(plans) == 1 else np.mean(plans, axis=0)


@dataclass
class DriverTick:
    """What one tick did, for the runtime's record and the core's events."""

    events: list[ev.Event] = field(default_factory=list)
    moved: bool = False  # an action from a chunk was executed this tick
    stopped: bool = True  # the robot reports is_stopped() after the tick
    mode: str = "ready"
    notes: list[str] = field(default_factory=list)
    deferred_stop: int | None = None  # between-chunk baseline: the held-back stop ran now


class RobotDriver:
    def __init__(self, robot: Robot, halt_policy: HaltPolicy = "immediate",
                 ensemble: int = 1) -> None:
        self.robot = robot
        self.halt_policy = halt_policy
        self.ensemble = max(1, ensemble)
        self.buffer: ChunkInBuffer | None = None
        self._retraction: int | None = None
        # a retraction commanded while a stop still brings the arm to rest: it starts there
        self._retraction_waits = False
        self._deferred_stop: tuple[int, str] | None = None
        # wall time at which the robot reached each recent tick (an observation of tick k
        # shows the state then): how old a chunk's observation is when the chunk arrives
        self._tick_wall: dict[int, float] = {}
        self.chunk_ages: deque[float] = deque(maxlen=2000)  # s, observation -> chunk here
        self.stop_walls: deque[tuple[float, int]] = deque(maxlen=200)  # (perf_counter, category)

    # ---- commands from the core ------------------------------------------------
    def start_task(self, instruction: str, model: str | None = None,
                   epoch: int | None = None) -> None:
        """A new action loop: release a latched stop (never moves by itself), new stack.
        (``model``/``epoch`` name the loop; a local robot does not need them.)"""
        self.robot.resume()
        self.robot.begin_task(instruction)

    def execute(self, model: str, epoch: int, index: int, actions: np.ndarray,
                obs_tick: int | None = None, *, skip: int | None = None) -> None:
        """Run a chunk computed from the observation of robot tick ``obs_tick``: it starts
        at its action for now, ``skip`` = ticks since then (given directly in tests)."""
        problem = chunk_problem(actions, self.robot.embodiment.action_dim)
        if problem is not None:  # the last line of defence: callers check before they get here
            raise BadChunk(f"chunk {index} of model {model}, loop {epoch}: {problem}")
        if self._deferred_stop is not None:
            return  # a stop is pending; nothing new starts
        if skip is None:
            if obs_tick is None:
                raise ValueError("execute needs obs_tick or skip")
            skip = self.robot.observe(render=False).tick - obs_tick
            seen = self._tick_wall.get(obs_tick)
            if seen is not None:
                self.chunk_ages.append(time.perf_counter() - seen)
        skip = int(min(max(skip, 0), len(actions) - 1))
        older: tuple[tuple[np.ndarray, int], ...] = ()
        b = self.buffer
        if self.ensemble > 1 and b is not None and (b.model, b.epoch) == (model, epoch):
            # the old chunk's action for the tick the new one starts at is b.position
            older = ((b.actions, b.position - skip),) + tuple(
                (a, off + b.position - skip) for a, off in b.older)
            older = older[: self.ensemble - 1]
        self.buffer = ChunkInBuffer(model, epoch, index, np.asarray(actions), skip, older)

    def halt(self, category: int, reason: str, immediate: bool = False) -> bool:
        """Stop the robot; False when the between-chunk baseline holds the stop back
        (never for category 0 or an ``immediate`` stop: a monitor violation)."""
        if (self.halt_policy == "between_chunks" and category != 0 and not immediate
                and self.buffer is not None
                and self.buffer.position < len(self.buffer.actions)):
            self._deferred_stop = (category, reason)
            return False
        self._stop_now(category)
        return True

    def _stop_now(self, category: int) -> None:
        self.buffer = None
        self._deferred_stop = None
        self._retraction = None
        self._retraction_waits = False
        self.robot.stop(category)
        self.stop_walls.append((time.perf_counter(), category))

    def retract(self, retraction: int) -> bool:
        """Retract along the action stack: for a switch, from the motion in progress; for a
        task acted on after a stop, from where the stop left the arm. Such a stop is released
        here (the core commands this only for a new task, never under a latched e-stop), and
        one still under way first brings the arm to rest. False: the robot refused."""
        self.buffer = None
        self._retraction = retraction
        if self.robot.mode is RobotMode.STOPPING:
            self._retraction_waits = True
            return True
        return self._start_retraction()

    def _start_retraction(self) -> bool:
        self._retraction_waits = False
        if self.robot.mode is RobotMode.STOPPED:
            self.robot.resume()
        return self.robot.start_retraction()

    def cancel_loop(self, model: str, epoch: int) -> None:
        b = self.buffer
        if b is not None and (b.model, b.epoch) == (model, epoch) and self._deferred_stop is None:
            self.buffer = None

    # ---- one tick ----------------------------------------------------------------
    def step(self) -> DriverTick:
        out = DriverTick()
        if (self._retraction_waits and self.robot.mode is not RobotMode.STOPPING
                and not self._start_retraction()):
            self._retraction = None
            out.events.append(ev.Fault(None, "robot refused to retract after its stop"))
        action = None
        b = self.buffer
        if b is not None:
            action = b.action()
            b.position += 1
            out.moved = True
        report = self.robot.step(action)
        self._tick_wall[report.tick] = time.perf_counter()
        if len(self._tick_wall) > 400:
            for k in sorted(self._tick_wall)[:200]:
                del self._tick_wall[k]
        if b is not None and b.position >= len(b.actions):
            self.buffer = None
            out.events.append(ev.ChunkExecuted(b.model, b.epoch, b.index))  # type: ignore[arg-type]
            if self._deferred_stop is not None:
                out.deferred_stop = self._deferred_stop[0]
                self._stop_now(self._deferred_stop[0])
        if report.action_status is ActionStatus.REJECTED:
            why = "; ".join(e.detail for e in report.events if e.kind == "action_rejected")
            out.events.append(ev.Fault(None, f"robot rejected an action: {why}"))
            self.buffer = None
        for e in report.events:
            if e.kind in ("physics_unstable", "retraction_failed"):
                out.events.append(ev.Fault(None, f"robot {e.kind}: {e.detail}"))
            out.notes.append(f"{e.kind}: {e.detail}" if e.detail else e.kind)
        if self._retraction is not None:
            if report.retraction is RetractionState.DONE:
                out.events.append(ev.RetractionDone(self._retraction))
                self._retraction = None
            elif report.retraction in (RetractionState.ABORTED, RetractionState.FAILED):
                self._retraction = None
        out.stopped = self.robot.is_stopped()
        out.mode = report.mode.value if isinstance(report.mode, RobotMode) else str(report.mode)
        return out


__all__ = ["RobotDriver", "HaltPolicy", "DriverTick"]
