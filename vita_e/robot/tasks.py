"""Tasks: instruction, required objects, and a success predicate computed from sim state.

A predicate is a small stateful monitor (:class:`SuccessMonitor`): fed once
per control tick, it returns whether the task is achieved *now*. "Held for
0.5 s" needs time, hence the state. Each task lists the objects it needs so
a caller can tell a "cannot execute" scene before trying.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from vita_e.errors import InputError
from vita_e.robot.catalogue import (
    BASKET_HEIGHT,
    BASKET_INNER_HALF,
    CAN_HALF_HEIGHT,
    PLATE_HALF_HEIGHT,
    PLATE_RADIUS,
    TABLE_Z,
    TOY_HALF,
)

if TYPE_CHECKING:
    from vita_e.robot.scene import SceneConfig

LIFT_HEIGHT = 0.10  # m above the resting height for "picked up"
HOLD_TIME = 0.5  # s the lift must be held
REST_SPEED = 0.05  # m/s below which an object "rests"
REST_TIME = 0.25  # s it must rest


class SimState(Protocol):
    """What predicates read from the simulator (MujocoRobot satisfies it)."""

    @property
    def time(self) -> float: ...

    def body_position(self, name: str) -> np.ndarray: ...

    def body_rotation(self, name: str) -> np.ndarray: ...

    def body_velocity(self, name: str) -> np.ndarray: ...

    def fingers_touching(self, name: str) -> tuple[bool, bool]: ...

    def gripper_opening(self) -> float: ...


class SuccessMonitor(Protocol):
    def update(self, sim: SimState) -> bool: ...


_REST_Z = {"can": TABLE_Z + CAN_HALF_HEIGHT, "toy": TABLE_Z + TOY_HALF[2]}


class _Timer:
    """True once ``cond`` has held continuously for ``duration`` seconds."""

    def __init__(self, duration: float) -> None:
        self.duration = duration
        self.since: float | None = None

    def update(self, cond: bool, now: float) -> bool:
        if not cond:
            self.since = None
            return False
        if self.since is None:
            self.since = now
        return now - self.since >= self.duration - 1e-9


class LiftedMonitor:
    """``obj`` is >= 10 cm above its resting height, held by both fingers, for >= 0.5 s."""

    def __init__(self, obj: str) -> None:
        self.obj = obj
        self._timer = _Timer(HOLD_TIME)

    def update(self, sim: SimState) -> bool:
        z = float(sim.body_position(self.obj)[2])
        left, right = sim.fingers_touching(self.obj)
        return self._timer.update(z - _REST_Z[self.obj] >= LIFT_HEIGHT and left and right,
                                  sim.time)


def _released_and_resting(sim: SimState, obj: str) -> bool:
    left, right = sim.fingers_touching(obj)
    speed = float(np.linalg.norm(sim.body_velocity(obj)))
    return not left and not right and speed < REST_SPEED and sim.gripper_opening() > 0.05


class InBasketMonitor:
    """``obj`` rests inside the basket's walls, below their top, and the gripper let go."""

    def __init__(self, obj: str) -> None:
        self.obj = obj
        self._timer = _Timer(REST_TIME)

    def update(self, sim: SimState) -> bool:
        p = sim.body_position(self.obj)
        b = sim.body_position("basket")
        local = sim.body_rotation("basket").T @ (p - b)
        inside = (abs(local[0]) < BASKET_INNER_HALF and abs(local[1]) < BASKET_INNER_HALF
                  and 0.0 < local[2] < BASKET_HEIGHT)
        return self._timer.update(inside and _released_and_resting(sim, self.obj), sim.time)


class OnPlateMonitor:
    """``obj`` stands upright on the plate (centre within the plate), released, at rest."""

    def __init__(self, obj: str) -> None:
        self.obj = obj
        self._timer = _Timer(REST_TIME)

    def update(self, sim: SimState) -> bool:
        p = sim.body_position(self.obj)
        c = sim.body_position("plate")
        upright = float(sim.body_rotation(self.obj)[2, 2]) > 0.95
        plate_top = c[2] + PLATE_HALF_HEIGHT
        on = (np.hypot(p[0] - c[0], p[1] - c[1]) < PLATE_RADIUS - 0.02
              and abs(p[2] - CAN_HALF_HEIGHT - plate_top) < 0.01)
        return self._timer.update(on and upright and _released_and_resting(sim, self.obj),
                                  sim.time)


@dataclass(frozen=True)
class Task:
    """A task the robot knows: name (= instruction text), objects it needs, its kind."""

    name: str
    required_objects: tuple[str, ...]
    kind: str  # "pick" or "place"
    obj: str
    target: str | None = None  # receptacle for "place" tasks

    @property
    def instruction(self) -> str:
        return self.name

    def missing_objects(self, scene: SceneConfig) -> tuple[str, ...]:
        return tuple(o for o in self.required_objects if not scene.has(o))

    def can_execute(self, scene: SceneConfig) -> bool:
        return not self.missing_objects(scene)

    def monitor(self) -> SuccessMonitor:
        if self.kind == "pick":
            return LiftedMonitor(self.obj)
        if self.target == "basket":
            return InBasketMonitor(self.obj)
        return OnPlateMonitor(self.obj)


TASKS: dict[str, Task] = {
    t.name: t
    for t in (
        Task("pick up the can", ("can",), "pick", "can"),
        Task("put the toy in the basket", ("toy", "basket"), "place", "toy", "basket"),
        Task("pick up the toy", ("toy",), "pick", "toy"),
        Task("put the can on the plate", ("can", "plate"), "place", "can", "plate"),
    )
}


def get_task(name: str, where: str = "task") -> Task:
    """Look a task up by its instruction (case and surrounding space ignored)."""
    key = " ".join(name.lower().split())
    try:
        return TASKS[key]
    except KeyError:
        known = "; ".join(f"'{k}'" for k in TASKS)
        raise InputError(f"{where}: unknown task {name!r}; known tasks: {known}") from None


def task_names() -> Sequence[str]:
    return tuple(TASKS)
