"""Action stack + retraction on the real simulator."""

from __future__ import annotations

import numpy as np

from vita_e.robot.action_stack import RetractionState
from vita_e.robot.episode import episode_scene
from vita_e.robot.expert import ScriptedExpert
from vita_e.robot.protocol import ActionStatus, RobotMode
from vita_e.robot.retraction_check import retraction_trial
from vita_e.robot.scene import CameraConfig
from vita_e.robot.sim import MujocoRobot, RobotConfig
from vita_e.robot.tasks import get_task

CFG = RobotConfig(cameras=CameraConfig((16, 16)))
TOL = CFG.retraction_tolerance


def _robot() -> MujocoRobot:
    return MujocoRobot(episode_scene(get_task("put the toy in the basket"), 3), config=CFG)


def test_retraction_with_a_held_object_returns_and_releases_at_the_pick_point() -> None:
    robot = _robot()
    row = retraction_trial(robot, "put the toy in the basket", 3, after_ticks=75)
    assert row["held"] is True  # interrupted while carrying the toy
    assert row["state"] == "done"
    assert row["max_error_rad"] < TOL
    assert row["max_speed_fraction"] <= 1.0
    assert row["release_offset_m"] < 0.03
    robot.close()


def test_retraction_mid_approach_respects_velocity_limits() -> None:
    robot = _robot()
    task = get_task("put the toy in the basket")
    robot.begin_task(task.name)
    origin = robot.command.q.copy()
    expert = ScriptedExpert(robot, task)
    for _ in range(18):
        robot.step(expert.act())
    assert len(robot.stack) > 0 and np.max(np.abs(robot.command.v)) > 0.2  # moving
    assert robot.start_retraction()
    vmax = np.asarray(robot.embodiment.velocity_limit)
    amax = np.asarray(robot.embodiment.acceleration_limit)
    # actions are refused while retracting: no new task can start mid-way
    prev = robot.command.v
    assert robot.step(expert.act()).action_status is ActionStatus.REFUSED
    assert np.all(np.abs(robot.command.v - prev) <= amax * robot.control_period + 1e-9)
    prev = robot.command.v
    for _ in range(300):
        robot.step(None)
        assert np.all(np.abs(robot.command.v) <= vmax + 1e-12)
        assert np.all(np.abs(robot.command.v - prev) <= amax * robot.control_period + 1e-9)
        assert np.all(np.abs(robot.joint_velocities()) <= vmax)
        prev = robot.command.v
        if robot.retraction_done:
            break
    assert robot.retraction is RetractionState.DONE and robot.mode is RobotMode.READY
    assert np.max(np.abs(robot.joint_positions() - origin)) < TOL
    assert len(robot.stack) == 0
    robot.close()


def test_stop_aborts_retraction_at_once() -> None:
    robot = _robot()
    task = get_task("put the toy in the basket")
    robot.begin_task(task.name)
    expert = ScriptedExpert(robot, task)
    for _ in range(40):
        robot.step(expert.act())
    robot.start_retraction()
    for _ in range(12):
        robot.step(None)
    assert robot.mode is RobotMode.RETRACTING and np.any(robot.command.v)
    robot.stop(0)  # HALT during retraction
    assert robot.retraction is RetractionState.ABORTED
    assert not np.any(robot.command.v) and robot.mode is RobotMode.STOPPED
    q = robot.joint_positions()
    for _ in range(10):
        robot.step(None)
    assert np.max(np.abs(robot.joint_positions() - q)) < 0.05
    robot.close()


def test_stack_cleared_on_task_end_and_new_task() -> None:
    robot = _robot()
    task = get_task("pick up the toy")
    robot.begin_task(task.name)
    expert = ScriptedExpert(robot, task)
    for _ in range(10):
        robot.step(expert.act())
    assert len(robot.stack) > 0
    robot.begin_task("put the toy in the basket")
    assert len(robot.stack) == 0
    for _ in range(5):
        robot.step(np.append(robot.command.q + 0.01, 0.0))
    assert len(robot.stack) == 5
    robot.end_task()
    assert len(robot.stack) == 0
    kinds = [e.kind for e in robot.events]
    assert kinds.count("stack_cleared") >= 3
    robot.close()
