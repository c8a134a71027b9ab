"""The chunk buffer: time alignment, replacement, ensembling, halts (a recording robot
stands in for the robot here: it isolates the buffer's arithmetic)."""

from __future__ import annotations

import numpy as np

from vita_e.fsm import events as ev
from vita_e.robot.action_stack import RetractionState
from vita_e.robot.embodiment import PANDA
from vita_e.robot.protocol import ActionStatus, RobotMode, TickReport
from vita_e.runtime.robot_driver import RobotDriver


class RecordingRobot:
    """Test double: records the actions it is given and the stops it is told."""

    embodiment = PANDA  # 8 actions a step: what the driver checks a chunk against

    def __init__(self) -> None:
        self.actions: list[np.ndarray | None] = []
        self.stops: list[int] = []
        self.tick = 0

    def step(self, action=None) -> TickReport:
        self.actions.append(None if action is None else np.array(action))
        self.tick += 1
        return TickReport(self.tick, self.tick * 0.05, RobotMode.READY,
                          ActionStatus.NONE if action is None else ActionStatus.EXECUTED,
                          RetractionState.IDLE)

    def stop(self, category: int) -> None:
        self.stops.append(category)

    def resume(self) -> bool:
        return True

    def begin_task(self, instruction: str) -> None: ...

    def start_retraction(self) -> bool:
        return True

    def is_stopped(self) -> bool:
        return True


def chunk(value: float, n: int = 16) -> np.ndarray:
    """Action k of this chunk is ``value + k`` (in every dimension)."""
    return (value + np.arange(n, dtype=np.float32))[:, None].repeat(8, axis=1)


def test_a_chunk_starts_at_the_action_for_now_and_a_new_one_replaces_it() -> None:
    robot = RecordingRobot()
    d = RobotDriver(robot, ensemble=1)
    d.execute("I", 1, 1, chunk(0.0), skip=2)  # computed two ticks ago
    d.step()
    d.step()
    d.execute("I", 1, 2, chunk(100.0), skip=1)
    d.step()
    assert [a[0] for a in robot.actions] == [2.0, 3.0, 101.0]


def test_ensembling_blends_what_earlier_chunks_planned_for_the_same_tick() -> None:
    robot = RecordingRobot()
    d = RobotDriver(robot, ensemble=2)
    d.execute("I", 1, 1, chunk(0.0), skip=0)
    d.step()  # 0
    d.step()  # 1
    d.step()  # 2; the old chunk would play its action 3 next
    d.execute("I", 1, 2, chunk(100.0), skip=1)  # observed at the old chunk's tick 2
    d.step()
    assert robot.actions[-1][0] == (101.0 + 3.0) / 2
    d.execute("I", 2, 3, chunk(500.0), skip=0)  # another loop: nothing blends across loops
    d.step()
    assert robot.actions[-1][0] == 500.0


def test_halt_drops_the_buffer_at_once_and_the_chunk_end_is_reported() -> None:
    robot = RecordingRobot()
    d = RobotDriver(robot)
    d.execute("I", 1, 1, chunk(0.0, n=2), skip=0)
    d.step()
    out = d.step()
    assert ev.ChunkExecuted("I", 1, 1) in out.events  # ran out
    d.execute("I", 1, 2, chunk(0.0), skip=0)
    d.step()
    assert d.halt(1, "halt") is True and robot.stops == [1]
    d.step()
    assert robot.actions[-1] is None


def test_between_chunks_baseline_holds_the_stop_until_the_chunk_ran_out() -> None:
    robot = RecordingRobot()
    d = RobotDriver(robot, halt_policy="between_chunks", ensemble=1)
    d.execute("I", 1, 1, chunk(0.0, n=4), skip=0)
    d.step()
    assert d.halt(1, "halt") is False and robot.stops == []
    d.step()
    d.step()
    out = d.step()
    assert out.deferred_stop == 1 and robot.stops == [1]
    assert d.halt(0, "estop") is True  # the e-stop input never waits


def test_a_chunk_that_does_not_fit_the_robot_is_refused_before_anything_of_it_runs() -> None:
    import pytest

    from vita_e.runtime.robot_driver import BadChunk

    robot = RecordingRobot()
    d = RobotDriver(robot, ensemble=1)
    d.execute("I", 1, 1, chunk(0.0), skip=0)
    bad = chunk(5.0)
    bad[4, 2] = np.inf
    for actions in (chunk(0.0)[:, :7], bad, chunk(0.0)[:0]):
        with pytest.raises(BadChunk, match="chunk 2 of model I, loop 1"):
            d.execute("I", 1, 2, actions, skip=0)
    d.step()
    assert [a[0] for a in robot.actions] == [0.0]  # the good chunk goes on
