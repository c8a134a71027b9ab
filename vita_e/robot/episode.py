"""Run one scripted episode: scene -> robot -> expert actions -> success predicate."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from vita_e.robot.expert import ScriptedExpert
from vita_e.robot.perturbation import JointPerturbation, PerturbationConfig
from vita_e.robot.protocol import Observation
from vita_e.robot.scene import SceneConfig, sample_scene
from vita_e.robot.sim import MujocoRobot
from vita_e.robot.tasks import Task

MAX_SECONDS = 20.0
SETTLE_AFTER_SCRIPT = 1.0  # s the predicate may still become true after the script ends


@dataclass(frozen=True)
class EpisodeResult:
    task: str
    seed: int
    success: bool
    ticks: int
    sim_time: float
    faults: tuple[str, ...]


def episode_scene(task: Task, seed: int) -> SceneConfig:
    """The seeded scene of episode ``seed``: the task's objects are always present."""
    return sample_scene(seed, required=task.required_objects)


# called each tick with (observation before the action, action, tick index)
StepHook = Callable[[Observation, np.ndarray], None]


def run_episode(robot: MujocoRobot, task: Task, seed: int, *, render_every: int = 0,
                on_step: StepHook | None = None, stop_on_success: bool = True,
                extra_ticks: int = 0,
                perturb: PerturbationConfig | None = None,
                on_executed: Callable[[np.ndarray], None] | None = None) -> EpisodeResult:
    """Reset ``robot`` into the seed's scene and let the expert do ``task``.

    ``render_every``: render images into the observation every N ticks (0: never).
    ``extra_ticks``: keep recording this many ticks after success.
    ``perturb``: execute the expert's action plus a smooth joint offset (DART); ``on_step``
    still receives the clean action, the label (``vita_e.robot.perturbation``);
    ``on_executed`` gets the action actually executed each tick.
    """
    robot.reset(episode_scene(task, seed))
    robot.begin_task(task.instruction)
    expert = ScriptedExpert(robot, task)
    noise = (JointPerturbation(perturb, seed, robot.control_period)
             if perturb is not None and perturb.scale > 0 else None)
    monitor = task.monitor()
    hz = robot.config.control_hz
    max_ticks = int(MAX_SECONDS * hz)
    settle = int(SETTLE_AFTER_SCRIPT * hz)
    success = False
    after_success = 0
    for _ in range(max_ticks):
        action = expert.act()
        if on_step is not None:
            render = render_every > 0 and robot.tick % render_every == 0
            on_step(robot.observe(render=render), action)
        executed = (action if noise is None
                    else noise.apply(action, expert.last_phase, expert.last_progress))
        if on_executed is not None:
            on_executed(executed)
        robot.step(executed)
        if success:
            after_success += 1
        elif monitor.update(robot):
            success = True
        if success and stop_on_success and after_success >= extra_ticks:
            break
        if expert.done:
            settle -= 1
            if settle < 0:
                break
    robot.end_task()
    return EpisodeResult(task=task.name, seed=seed, success=success, ticks=robot.tick,
                         sim_time=robot.time, faults=tuple(robot.faults))
