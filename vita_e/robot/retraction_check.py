"""Measure retraction: interrupt the expert at a random tick, retract, check the result.

Each trial runs the scripted expert for a seeded random number of ticks, calls
``start_retraction()`` while the arm is moving, and steps until the
retraction ends. Reported per trial: final max joint error to the task's
start pose (rad), the largest measured joint speed as a fraction of its
limit, and - when an object was held - how far from its original table
position the object was released (m).
"""

from __future__ import annotations

import numpy as np

from vita_e.robot.episode import episode_scene
from vita_e.robot.expert import ScriptedExpert
from vita_e.robot.sim import MujocoRobot
from vita_e.robot.tasks import get_task


def retraction_trial(robot: MujocoRobot, task_name: str, seed: int, after_ticks: int
                     ) -> dict[str, object]:
    task = get_task(task_name)
    robot.reset(episode_scene(task, seed))
    robot.begin_task(task.instruction)
    origin = robot.command.q.copy()
    expert = ScriptedExpert(robot, task)
    obj_start = robot.body_position(task.obj)
    for _ in range(after_ticks):
        robot.step(expert.act())
    left, right = robot.fingers_touching(task.obj)
    held = left and right and robot.gripper_command > 0.5
    vmax = np.asarray(robot.embodiment.velocity_limit)
    robot.start_retraction()
    ticks, max_frac = 0, 0.0
    while robot.mode.value == "retracting" and ticks < 2000:
        robot.step(None)
        ticks += 1
        max_frac = max(max_frac, float(np.max(np.abs(robot.joint_velocities()) / vmax)))
    for _ in range(10):  # let a released object settle
        robot.step(None)
    err = float(np.max(np.abs(robot.joint_positions() - origin)))
    offset = (float(np.linalg.norm(robot.body_position(task.obj)[:2] - obj_start[:2]))
              if held else None)
    robot.end_task()
    return {"seed": seed, "after_ticks": after_ticks, "ticks": ticks,
            "state": robot.retraction.value, "held": held, "max_error_rad": round(err, 5),
            "max_speed_fraction": round(max_frac, 4),
            "release_offset_m": None if offset is None else round(offset, 4)}


def retraction_trials(task_name: str, trials: int, *, seed: int = 0) -> list[dict[str, object]]:
    task = get_task(task_name)
    robot = MujocoRobot(episode_scene(task, seed))
    rng = np.random.default_rng(seed)
    try:
        return [retraction_trial(robot, task.name, seed + i, int(rng.integers(10, 130)))
                for i in range(trials)]
    finally:
        robot.close()
