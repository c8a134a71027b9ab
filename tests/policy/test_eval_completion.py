"""The closed-loop completion eval judges [END]s against the simulator's success.

The controllers here are fakes that isolate the eval's bookkeeping (named as such): one
that answers [END] to everything, one that answers [END] only once the simulator's success
predicate holds. The robot, the scene and the scripted expert are the real ones."""

from __future__ import annotations

from typing import Any

import pytest

from vita_e.policy.eval_completion import run_completion_episode, summarise
from vita_e.robot.episode import episode_scene
from vita_e.robot.sim import MujocoRobot
from vita_e.robot.tasks import get_task


class FakeAlwaysDone:
    """Fake controller: [END] to every check and every check-in."""

    def generate(self, inp: Any) -> str:
        return "[END] done, the task is complete."


class FakeOracle:
    """Fake controller: [END] only once the real success predicate of the task holds."""

    def __init__(self, robot: MujocoRobot, task: Any) -> None:
        self.robot, self.monitor = robot, task.monitor()

    def generate(self, inp: Any) -> str:
        if self.monitor.update(self.robot):
            return "[END] done, the task is complete."
        return "[RES] not yet, i am still working on the task: pick up the can." if inp.text else "[IGN]"


@pytest.fixture(scope="module")
def robot():
    task = get_task("pick up the can")
    with MujocoRobot(episode_scene(task, 100000)) as r:
        yield r


def test_an_end_before_the_success_is_premature(robot) -> None:
    task = get_task("pick up the can")
    e = run_completion_episode(robot, task, 100000, FakeAlwaysDone(), None)
    assert e.success_tick is not None  # the scripted expert still finishes: [END] is judged against it
    assert e.silent.premature and e.spoken.premature
    assert e.silent.end_tick is not None and e.silent.end_tick < e.success_tick
    assert e.silent.end_answers_before_success == e.silent.checks_before_success > 0
    s = summarise([e], robot.config.control_hz, 3.0)
    assert s["silent"]["premature"] == [1, 1] and s["silent"]["delay_s_median"] is None


def test_an_end_once_done_is_on_time_with_its_delay(robot) -> None:
    task = get_task("pick up the can")
    e = run_completion_episode(robot, task, 100001, FakeOracle(robot, task), None, confirmations=4)
    assert e.success_tick is not None
    assert not e.silent.premature and not e.spoken.premature
    assert e.silent.end_answers_before_success == 0 and e.spoken.end_answers_before_success == 0
    # four consecutive checks, three ticks apart, after the success: at least 9 ticks late
    assert e.silent.end_tick is not None and 9 <= e.silent.end_tick - e.success_tick <= 15
    s = summarise([e], robot.config.control_hz, 3.0)
    assert s["silent"]["premature"] == [0, 1] and s["silent"]["missed"] == [0, 1]
    assert s["silent"]["delay_s_median"] == pytest.approx((e.silent.end_tick - e.success_tick) / 20)
