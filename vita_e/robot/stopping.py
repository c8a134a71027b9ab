"""Stopping time and distance per stop category at 33/66/100 % speed (ISO 10218-1 Annex B style).

The three main axes (joints 1, 2 and 4 of the Panda: base, shoulder, elbow)
are driven together at the given fraction of their velocity limits over an
empty table. At steady speed, ``stop(category)`` is called between two ticks
and the arm is stepped until :meth:`MujocoRobot.is_stopped` holds, observed
at every physics step (2 ms):

* ``ticks_to_command``: control ticks from the stop call until the commanded
  joint velocity is zero (0 = within the tick the command arrived in);
* ``stop_time_s``: sim time from the stop call until every joint is slower
  than the stopped threshold (0.02 rad/s);
* ``stop_distance_rad``: largest joint travel from the stop call to then.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from vita_e.robot.embodiment import PANDA, EmbodimentSpec
from vita_e.robot.protocol import StopCategory
from vita_e.robot.scene import make_scene
from vita_e.robot.sim import MujocoRobot

SPEED_FRACTIONS = (0.33, 0.66, 1.0)
MAIN_AXES = (0, 1, 3)  # joint indices driven in the test
# start pose and direction chosen so a full-speed run stays inside the limits
START = (-1.3, -0.9, 0.0, -2.9, 0.0, 1.2, 0.0)
DIRECTION = (1.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class StopRow:
    category: int
    speed_fraction: float
    ticks_to_command: int
    stop_time_s: float
    stop_distance_rad: float


def measure(robot: MujocoRobot, category: StopCategory, fraction: float,
            *, cruise_ticks: int = 3, max_ticks: int = 200) -> StopRow:
    """One stopping run on ``robot`` (reset inside)."""
    emb = robot.embodiment
    vmax = np.asarray(emb.velocity_limit)
    direction = np.asarray(DIRECTION)
    robot.reset()
    # move to the start pose first (homing-style motion at half speed)
    start = np.asarray(START)
    for _ in range(400):
        robot.step(np.append(start, 0.0))
        if np.max(np.abs(robot.joint_positions() - start)) < 1e-3 and robot.is_stopped():
            break
    else:
        raise RuntimeError("stopping test: could not reach the start pose")
    v_goal = fraction * vmax * direction
    steady = 0
    for _ in range(max_ticks):
        robot.step(np.append(robot.command.q + v_goal * robot.control_period, 0.0))
        if np.allclose(robot.command.v, v_goal, atol=1e-9):
            steady += 1
            if steady >= cruise_ticks:
                break
    else:
        raise RuntimeError(f"stopping test: never reached {fraction:.0%} speed")
    q0 = robot.joint_positions()
    t0 = robot.time
    stopped_at: list[float] = []
    travel = np.zeros(emb.dof)

    def watch() -> None:
        nonlocal travel
        if not stopped_at:
            travel = np.maximum(travel, np.abs(robot.joint_positions() - q0))
            if robot.is_stopped():
                stopped_at.append(robot.time)

    robot.substep_hook = watch
    try:
        robot.stop(category)
        ticks = 0
        while np.any(robot.command.v != 0.0):
            robot.step(None)
            ticks += 1
            if ticks > max_ticks:
                raise RuntimeError("stopping test: commanded velocity never reached zero")
        for _ in range(max_ticks):
            if stopped_at:
                break
            robot.step(None)
        else:
            raise RuntimeError("stopping test: arm never came to rest")
    finally:
        robot.substep_hook = None
    return StopRow(category=int(category), speed_fraction=fraction, ticks_to_command=ticks,
                   stop_time_s=round(stopped_at[0] - t0, 4),
                   stop_distance_rad=round(float(travel.max()), 4))


def stopping_table(embodiment: EmbodimentSpec = PANDA) -> list[StopRow]:
    robot = MujocoRobot(make_scene([], seed=0), embodiment)
    try:
        return [measure(robot, StopCategory(c), f) for c in (0, 1, 2) for f in SPEED_FRACTIONS]
    finally:
        robot.close()


def rows_as_dicts(rows: list[StopRow]) -> list[dict[str, float | int]]:
    return [asdict(r) for r in rows]
