"""The action stack and retraction along computed inverse motions (paper §3.3).

Every tick that moves the arm pushes one entry: the joint command *before*
and *after* the tick and the gripper command before and after. Retraction
pops entries and drives the arm back to each entry's ``q_before``: that is
the inverse of the executed motion (computed from what was executed, not a
re-sent chunk). Entries within the per-tick velocity budget are merged, so
retraction runs at its own speed instead of replaying the forward timing.

Held objects: the gripper command is reversed too, but it may only *open*
during a retraction (the command is the running minimum of the recorded
"before" values). Popping past the tick where the gripper closed re-opens it,
so a held object is carried back along the reversed path and released where
it was picked; the arm holds still for a settle time while the fingers open.
The inverse of a release (re-closing on an object already put down) is not
executed: a released object stays where it was put.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

import numpy as np

GRIPPER_THRESHOLD = 0.5  # gripper command above this counts as "closed"


@dataclass(frozen=True)
class StackEntry:
    """One executed tick: commanded joints and gripper before and after it."""

    q_before: np.ndarray
    q_after: np.ndarray
    gripper_before: float
    gripper_after: float
    tick: int

    @property
    def toggles_gripper(self) -> bool:
        return (self.gripper_before > GRIPPER_THRESHOLD) != (self.gripper_after > GRIPPER_THRESHOLD)


class ActionStack:
    """LIFO of executed motions since the task began (bounded, see ``max_entries``)."""

    def __init__(self, max_entries: int = 72_000) -> None:  # 1 h at 20 Hz
        self._entries: list[StackEntry] = []
        self._max = max_entries
        self.overflowed = False

    def __len__(self) -> int:
        return len(self._entries)

    def push(self, entry: StackEntry) -> None:
        """Record a tick; ticks without any motion or gripper change are skipped."""
        if (np.array_equal(entry.q_before, entry.q_after)
                and entry.gripper_before == entry.gripper_after):
            return
        if len(self._entries) >= self._max:
            self.overflowed = True  # retraction then reports the origin it can reach
            return
        self._entries.append(entry)

    def peek(self) -> StackEntry:
        return self._entries[-1]

    def pop(self) -> StackEntry:
        return self._entries.pop()

    def clear(self) -> None:
        self._entries.clear()
        self.overflowed = False

    @property
    def origin(self) -> tuple[np.ndarray, float] | None:
        """Joint command and gripper command when the first recorded motion began."""
        if not self._entries:
            return None
        first = self._entries[0]
        return first.q_before.copy(), first.gripper_before


class RetractionState(StrEnum):
    IDLE = "idle"
    BRAKING = "braking"  # decelerating the forward motion first (acceleration limits)
    ACTIVE = "active"
    DONE = "done"
    ABORTED = "aborted"  # stopped by a stop() (e.g. HALT) before reaching the origin
    FAILED = "failed"  # did not reach the tolerance in time


class RetractionPlanner:
    """Chooses, tick by tick, the next waypoint of the reversed path."""

    def __init__(self, stack: ActionStack, budget: np.ndarray, settle_ticks: int,
                 origin: np.ndarray, origin_gripper: float) -> None:
        self._stack = stack
        self._budget = budget  # max per-joint displacement per tick (rad)
        self._settle_ticks = settle_ticks
        self._settle = 0
        self.origin = origin
        self.origin_gripper = origin_gripper
        self._target: np.ndarray | None = None
        self._gripper: float | None = None

    @property
    def exhausted(self) -> bool:
        return len(self._stack) == 0 and self._settle == 0

    def next_target(self, q_cmd: np.ndarray, gripper_cmd: float) -> tuple[np.ndarray, float]:
        """Joint target and gripper command for this tick."""
        gripper = gripper_cmd if self._gripper is None else self._gripper
        if self._settle > 0:  # fingers are moving: the arm waits
            self._settle -= 1
            return (self._target if self._target is not None else q_cmd), gripper
        if self._target is not None and np.any(np.abs(self._target - q_cmd) > self._budget):
            return self._target, gripper  # still on the way to the last waypoint
        target = q_cmd if self._target is None else self._target
        moved = False
        while len(self._stack):
            e = self._stack.peek()
            if e.toggles_gripper:
                if moved:
                    break  # reach this waypoint first, then toggle next tick
                self._stack.pop()
                target = e.q_before
                if e.gripper_before < gripper:  # re-opening: wait for the fingers
                    gripper = e.gripper_before
                    self._settle = self._settle_ticks
                break
            if moved and np.any(np.abs(e.q_before - q_cmd) > self._budget):
                break
            self._stack.pop()
            target = e.q_before
            gripper = min(gripper, e.gripper_before)
            moved = True
            if np.any(np.abs(target - q_cmd) > self._budget):
                break  # a single large step: the velocity limiter spreads it out
        if not len(self._stack) and not self._settle:
            target = self.origin
            gripper = min(gripper, self.origin_gripper)
        self._target = target
        self._gripper = gripper
        return target, gripper
