"""The scripted expert succeeds on seeded episodes of every task (100-episode runs: docs)."""

from __future__ import annotations

import pytest

from vita_e.errors import InputError
from vita_e.robot.episode import episode_scene, run_episode
from vita_e.robot.expert import ScriptedExpert
from vita_e.robot.scene import CameraConfig, make_scene
from vita_e.robot.sim import MujocoRobot, RobotConfig
from vita_e.robot.tasks import TASKS, get_task

CFG = RobotConfig(cameras=CameraConfig((16, 16)))


@pytest.mark.parametrize("task_name", list(TASKS))
def test_expert_succeeds_on_seeded_episodes(task_name: str) -> None:
    task = get_task(task_name)
    robot = MujocoRobot(episode_scene(task, 100), config=CFG)
    results = [run_episode(robot, task, seed) for seed in (100, 101, 102)]
    robot.close()
    assert all(r.success for r in results), [(r.seed, r.faults) for r in results]
    assert all(not r.faults for r in results)


def test_expert_refuses_a_scene_missing_its_objects() -> None:
    robot = MujocoRobot(make_scene(["toy"], 0), config=CFG)
    with pytest.raises(InputError, match="missing object.*basket"):
        ScriptedExpert(robot, get_task("put the toy in the basket"))
    robot.close()


def test_doing_nothing_fails_the_task() -> None:
    """The predicate is not vacuous: the same episode without the expert's actions fails."""
    task = get_task("pick up the can")
    robot = MujocoRobot(episode_scene(task, 100), config=CFG)
    monitor = task.monitor()
    ok = False
    for _ in range(120):
        robot.step(None)
        ok = ok or monitor.update(robot)
    robot.close()
    assert not ok
