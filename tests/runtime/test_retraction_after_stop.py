"""A new task after a stop: the driver retracts the real simulator from where the stop left it.

The core commands a retraction for an [ACT] while the arm is away from where its last task
began (spec: act_from_away_*). These tests drive the RobotDriver on the MuJoCo arm: after a
[HALT] (category 1) the retraction waits for the arm to come to rest, releases the stop and
brings the arm back, putting down what it held; after an e-stop (category 0) and its reset
the same. A new halt during the wait cancels the retraction.
"""

from __future__ import annotations

import numpy as np
import pytest

from vita_e.fsm import events as ev
from vita_e.robot.action_stack import RetractionState
from vita_e.robot.episode import episode_scene
from vita_e.robot.expert import ScriptedExpert
from vita_e.robot.protocol import RobotMode
from vita_e.robot.scene import CameraConfig
from vita_e.robot.sim import MujocoRobot, RobotConfig
from vita_e.robot.tasks import get_task
from vita_e.runtime.robot_driver import RobotDriver

CFG = RobotConfig(cameras=CameraConfig((16, 16)))
TASK = "put the toy in the basket"


@pytest.fixture
def carrying() -> tuple[MujocoRobot, np.ndarray, np.ndarray]:
    """The arm 75 ticks into the task, carrying the toy: (robot, start pose, toy's start)."""
    task = get_task(TASK)
    robot = MujocoRobot(episode_scene(task, 3), config=CFG)
    robot.begin_task(task.instruction)
    origin = robot.command.q.copy()
    toy = robot.body_position(task.obj).copy()
    expert = ScriptedExpert(robot, task)
    for _ in range(75):
        robot.step(expert.act())
    left, right = robot.fingers_touching(task.obj)
    assert left and right and robot.gripper_command > 0.5  # it holds the toy, moving
    yield robot, origin, toy
    robot.close()


def _until_done(driver: RobotDriver, retraction: int, limit: int = 2000) -> tuple[list[str], int]:
    modes = []
    for tick in range(limit):
        out = driver.step()
        modes.append(out.mode)
        if ev.RetractionDone(retraction) in out.events:
            return modes, tick
        assert not any(isinstance(e, ev.Fault) for e in out.events), out.events
    raise AssertionError(f"no retraction_done in {limit} ticks; modes {modes[-5:]}")


def test_after_a_halt_the_arm_comes_to_rest_then_retracts_and_puts_the_toy_down(carrying) -> None:
    robot, origin, toy = carrying
    driver = RobotDriver(robot)
    assert driver.halt(1, "halt")
    assert robot.mode is RobotMode.STOPPING  # a category-1 stop brakes first
    assert driver.retract(7)  # the [ACT] came while the arm still brakes
    modes, _ = _until_done(driver, 7)
    first = modes.index("retracting")
    assert "stopped" in modes[:first]  # at rest before the retraction moved it
    assert robot.mode is RobotMode.READY and robot.retraction is RetractionState.DONE
    assert np.max(np.abs(robot.joint_positions() - origin)) < CFG.retraction_tolerance
    for _ in range(10):  # the released toy settles
        robot.step(None)
    assert robot.gripper_command < 0.5
    assert np.linalg.norm(robot.body_position(get_task(TASK).obj)[:2] - toy[:2]) < 0.03


def test_after_an_estop_and_its_reset_the_arm_retracts_from_where_it_stopped(carrying) -> None:
    robot, origin, _ = carrying
    driver = RobotDriver(robot)
    assert driver.halt(0, "estop")
    assert robot.mode is RobotMode.STOPPED
    for _ in range(5):
        driver.step()
    assert driver.retract(3)  # (the core sends it only after the reset and a new [ACT])
    _until_done(driver, 3)
    assert np.max(np.abs(robot.joint_positions() - origin)) < CFG.retraction_tolerance


def test_a_stop_while_the_retraction_waits_for_rest_cancels_it(carrying) -> None:
    robot, _, _ = carrying
    driver = RobotDriver(robot)
    driver.halt(1, "halt")
    assert driver.retract(5)
    driver.halt(0, "estop")  # before the arm came to rest
    for _ in range(60):
        out = driver.step()
        assert out.mode != "retracting" and ev.RetractionDone(5) not in out.events
    assert robot.mode is RobotMode.STOPPED
