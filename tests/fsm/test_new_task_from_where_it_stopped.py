"""A new task after the arm was left somewhere: the core retracts first (issue 19).

Once a task's chunks have moved the arm, whatever ends that task - a [HALT], a stop phrase, an
e-stop and its reset, a robot fault, a model fault, its own [END] - the next [ACT] first
retracts along the action stack (putting down what the gripper holds) and starts its loop only
when the retraction is done. An arm that never moved starts at once. The monitors judge every
step of these runs, and the new invariant fails a core that starts the loop too early.
"""

from __future__ import annotations

from collections.abc import Callable

import pytest

from vita_e.fsm import events as ev
from vita_e.fsm.core import Core, UttId
from vita_e.fsm.monitors import Monitor
from vita_e.fsm.spec import load_spec

SPEC = load_spec()


class Run:
    """The real core with the spec's monitors judging every step."""

    def __init__(self) -> None:
        self.core = Core(SPEC)
        self.monitor = Monitor(SPEC)
        self.uid = 0

    def feed(self, event: ev.Event) -> list[ev.Command]:
        commands = self.core.handle(event)
        violations = self.monitor.step(event, commands, self.core.view())
        assert not violations, violations
        return commands

    def tick(self) -> list[ev.Command]:
        return self.feed(ev.Tick())

    def say(self, output: str, text: str = "...") -> list[ev.Command]:
        """An utterance whose turn answers ``output``: the commands of the tick that applies it."""
        self.uid += 1
        self.feed(ev.Utterance(UttId(self.uid), text))
        start = next(c for c in self.tick() if isinstance(c, ev.StartInference))
        self.feed(ev.ModelOutput(start.model, start.turn, output, True))
        return self.tick()

    def act(self, task: str = "pick up the can") -> list[ev.Command]:
        return self.say(f"[ACT] okay. [INST] {task}", task)

    def run_chunk(self, loop: ev.StartActionLoop) -> None:
        """One chunk of the loop comes and is executed: the arm moves."""
        self.feed(ev.ChunkReady(loop.model, loop.epoch, 1))
        out = self.tick()
        run = next(c for c in out if isinstance(c, ev.ExecuteChunk))
        self.feed(ev.ChunkExecuted(run.model, run.epoch, run.index))
        self.tick()


def _loop(commands: list[ev.Command]) -> ev.StartActionLoop | None:
    return next((c for c in commands if isinstance(c, ev.StartActionLoop)), None)


def _halt(run: Run, loop: ev.StartActionLoop) -> None:
    run.say("[HALT] stopping.", "stop")


def _stop_phrase(run: Run, loop: ev.StartActionLoop) -> None:
    run.uid += 1
    run.feed(ev.Utterance(UttId(run.uid), "stop!"))
    run.feed(ev.StopHeard(UttId(run.uid), "stop"))
    run.tick()


def _estop_and_reset(run: Run, loop: ev.StartActionLoop) -> None:
    run.feed(ev.EStop())
    run.tick()
    run.feed(ev.EStopReset())
    run.tick()


def _robot_fault(run: Run, loop: ev.StartActionLoop) -> None:
    run.feed(ev.Fault(None, "joint encoder read error"))
    run.tick()


def _model_fault(run: Run, loop: ev.StartActionLoop) -> None:
    run.feed(ev.Fault(loop.model, "worker crashed"))
    run.tick()


def _end(run: Run, loop: ev.StartActionLoop) -> None:
    run.feed(ev.TaskComplete(loop.model, loop.epoch, "done."))
    run.tick()


LEAVE_OFF: dict[str, Callable[[Run, ev.StartActionLoop], None]] = {
    "halt": _halt, "stop_phrase": _stop_phrase, "estop_and_reset": _estop_and_reset,
    "robot_fault": _robot_fault, "model_fault": _model_fault, "end": _end,
}


@pytest.mark.parametrize("leave_off", LEAVE_OFF, ids=str)
def test_a_task_after_the_arm_moved_retracts_first_and_starts_when_back(leave_off: str) -> None:
    run = Run()
    first = _loop(run.act("pick up the can"))
    assert first is not None  # the arm was where it started: at once
    run.run_chunk(first)
    LEAVE_OFF[leave_off](run, first)
    out = run.act("put the toy in the basket")
    retract = next((c for c in out if isinstance(c, ev.Retract)), None)
    assert retract is not None, out
    assert _loop(out) is None  # not before the arm is back
    for _ in range(3):  # the retraction takes its time: the task waits
        assert _loop(run.tick()) is None
    run.feed(ev.RetractionDone(retract.retraction))
    second = _loop(run.tick())
    assert second is not None and second.instruction == "put the toy in the basket"
    run.run_chunk(second)  # and it runs


def _moved_halted_then_asked(run: Run, task: str) -> tuple[ev.StartActionLoop, ev.Retract]:
    """A first task moves the arm and is halted; ``task`` is asked for: (first loop, its retraction)."""
    first = _loop(run.act())
    assert first is not None
    run.run_chunk(first)
    _halt(run, first)
    return first, next(c for c in run.act(task) if isinstance(c, ev.Retract))


def test_a_stale_retraction_report_does_not_start_the_task() -> None:
    run = Run()
    first, retract = _moved_halted_then_asked(run, "pick up the toy")
    run.feed(ev.RetractionDone(retract.retraction - 1))  # an older one's report
    assert _loop(run.tick()) is None
    _halt(run, first)  # a stop during the retraction aborts it: the arm is still away
    out = run.act("pick up the toy")
    again = next((c for c in out if isinstance(c, ev.Retract)), None)
    assert again is not None and _loop(out) is None


def test_an_arm_that_never_moved_starts_the_next_task_at_once() -> None:
    run = Run()
    first = _loop(run.act())
    _halt(run, first)  # stopped before any chunk ran
    out = run.act("pick up the toy")
    assert not any(isinstance(c, ev.Retract) for c in out)
    loop = _loop(out)
    assert loop is not None and loop.instruction == "pick up the toy"  # not the stopped task's


def test_once_back_the_arm_needs_no_second_retraction() -> None:
    run = Run()
    _, retract = _moved_halted_then_asked(run, "pick up the toy")
    run.feed(ev.RetractionDone(retract.retraction))
    second = _loop(run.tick())
    _halt(run, second)  # stopped before the new task moved the arm
    out = run.act("pick up the can")
    assert not any(isinstance(c, ev.Retract) for c in out) and _loop(out) is not None


def test_the_monitor_fails_a_loop_started_with_the_arm_away() -> None:
    """The invariant on its own: a trace whose core skipped the retraction."""
    monitor = Monitor(SPEC)
    core = Core(SPEC)
    view = core.view()

    def step(event: ev.Event, *commands: ev.Command) -> list[str]:
        return [v.invariant for v in monitor.step(event, list(commands), view)]

    step(ev.Tick(), ev.StartActionLoop("I", 3, "pick up the can"))
    step(ev.ChunkReady("I", 3, 1), )
    step(ev.Tick(), ev.ExecuteChunk("I", 3, 1))
    step(ev.ChunkExecuted("I", 3, 1))
    step(ev.Tick(), ev.Halt(1, "halt"), ev.CancelActionLoop("I", 3))
    assert "new_task_where_the_last_began" in step(
        ev.Tick(), ev.Decided(UttId(9), "acted", "I", None), ev.StartActionLoop("I", 10, "pick up the toy"))
