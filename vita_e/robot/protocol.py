"""What the runtime may call on a robot, and the values it gets back.

The interaction core never sees MuJoCo: it drives any object that satisfies
:class:`Robot` (the simulator here, a hardware driver later). One call to
:meth:`Robot.step` is one control tick (20 Hz by default).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from enum import IntEnum, StrEnum
from typing import Protocol, runtime_checkable

import numpy as np

from vita_e.robot.action_stack import RetractionState
from vita_e.robot.embodiment import EmbodimentSpec


class StopCategory(IntEnum):
    """IEC 60204-1 stop categories, as simulated here.

    0: hold the current position at once (the servo brakes the arm as hard as
       its torque limits allow; in hardware: remove power, brakes engage).
    1: controlled stop within the joint acceleration limits, then power off
       (holding brakes; modelled as a position hold with ``powered=False``).
    2: controlled stop within the joint acceleration limits, power kept.
    Every stop is latched: motion resumes only after :meth:`Robot.resume`.
    """

    IMMEDIATE = 0
    CONTROLLED_POWER_OFF = 1
    CONTROLLED = 2


class RobotMode(StrEnum):
    READY = "ready"  # accepts actions
    STOPPING = "stopping"  # controlled stop in progress (category 1/2)
    STOPPED = "stopped"  # latched stop; resume() to accept actions again
    RETRACTING = "retracting"  # following the action stack back to the task's start pose
    HOMING = "homing"  # joint-space move to the embodiment's home pose


class ActionStatus(StrEnum):
    NONE = "none"  # no action this tick (keep the last target)
    EXECUTED = "executed"
    CLIPPED = "clipped"  # executed after clipping to position/velocity limits
    REJECTED = "rejected"  # malformed (shape, NaN/inf) or far out of limits: robot stops
    REFUSED = "refused"  # well-formed but not accepted in this mode (stopped, retracting, ...)


@dataclass(frozen=True)
class Observation:
    """One observation. Arrays are read-only copies."""

    images: Mapping[str, np.ndarray]  # camera name -> (H, W, 3) uint8; empty if not rendered
    state: np.ndarray  # (state_dim,): joint positions (rad) + gripper opening (m)
    velocity: np.ndarray  # (dof,): joint velocities (rad/s)
    time: float  # simulation time (s)
    tick: int  # control ticks since reset
    mode: RobotMode
    stopped: bool  # is_stopped() at this instant


@dataclass(frozen=True)
class RobotEvent:
    """Something the robot did or refused, for logs and tests."""

    tick: int
    time: float
    kind: str
    detail: str = ""


@dataclass(frozen=True)
class TickReport:
    """Outcome of one control tick."""

    tick: int
    time: float
    mode: RobotMode
    action_status: ActionStatus
    retraction: RetractionState
    events: tuple[RobotEvent, ...] = ()


@runtime_checkable
class Robot(Protocol):
    """The robot as the runtime drives it (one :meth:`step` per control tick)."""

    @property
    def embodiment(self) -> EmbodimentSpec: ...

    @property
    def control_period(self) -> float: ...

    @property
    def mode(self) -> RobotMode: ...

    def observe(self, *, render: bool = True) -> Observation:
        """Current state; images only when ``render`` (rendering is the costly part)."""
        ...

    def step(self, action: np.ndarray | None = None) -> TickReport:
        """Advance one control tick; ``action`` is ``[joint targets..., gripper]`` or None."""
        ...

    def stop(self, category: int | StopCategory) -> None:
        """Stop now. Category 0 commands zero velocity before this call returns."""
        ...

    def resume(self) -> bool:
        """Clear a latched stop (never starts motion by itself). False if not stopped yet."""
        ...

    def is_stopped(self) -> bool:
        """All joint speeds below the embodiment's stopped threshold."""
        ...

    def home(self) -> bool:
        """Start a joint-space move to the home pose (executed by later steps)."""
        ...

    def begin_task(self, instruction: str) -> None:
        """A new task starts: clear the action stack; this pose is the retraction origin."""
        ...

    def end_task(self) -> None:
        """The task ended: clear the action stack."""
        ...

    def start_retraction(self) -> bool:
        """Begin retracting along the action stack (executed by later steps)."""
        ...

    @property
    def retraction(self) -> RetractionState: ...

    @property
    def retraction_done(self) -> bool: ...


@runtime_checkable
class SnapshotCamera(Protocol):
    """Optional, for a robot whose camera images can be made off the control loop.

    Rendering is the costly part of an observation (15-40 ms for one 224 x 224 image
    on these CPUs, more while both models infer), too much for a 50 ms tick that must
    also step the arm. :meth:`snapshot` is cheap and runs in the control loop, at the
    instant the observation is of; :meth:`render_snapshot` makes the images from it,
    on another thread (the real-time runtime's camera thread). A robot without these
    is rendered in the loop with ``observe(render=True)``.
    """

    def snapshot(self) -> object:
        """The state an observation needs, copied now (microseconds; control loop)."""
        ...

    def render_snapshot(self, snapshot: object) -> Observation:
        """The observation of ``snapshot``, images included, exactly as ``observe`` would
        have given it then. Call it from one thread at a time; not the control loop's."""
        ...
