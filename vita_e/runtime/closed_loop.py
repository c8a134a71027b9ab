"""Closed-loop execution of the action expert exactly as the runtime executes chunks,
without the interaction core: for ``vita-e eval expert --scheme runtime``.

Every ``replan`` ticks the expert gets the newest image and state; its chunk starts
``latency`` ticks later at its action ``latency`` (the runtime's time alignment) and
is blended with the previous ``ensemble - 1`` chunks (:class:`RobotDriver`). With the
defaults this is the runtime's steady state under the spec's chunk deadline: observe one
tick after the request, the chunk arrives within the next tick, a new request follows.
"""

from __future__ import annotations

from typing import Any

from vita_e.runtime.robot_driver import RobotDriver

REPLAN_TICKS = 3
LATENCY_TICKS = 2
ENSEMBLE = 3


class RuntimeChunking:
    """The runtime's chunk execution for one task, tick by tick: every ``replan`` ticks the
    expert gets the newest image and state, its chunk starts ``latency`` ticks later and is
    blended with the previous ``ensemble - 1`` chunks."""

    def __init__(self, robot: Any, task: Any, controller: Any, expert: Any, *,
                 replan: int = REPLAN_TICKS, latency: int = LATENCY_TICKS,
                 ensemble: int = ENSEMBLE) -> None:
        self.robot, self.task, self.controller, self.expert = robot, task, controller, expert
        self.replan, self.latency = replan, latency
        self.driver = RobotDriver(robot, ensemble=ensemble)
        self.driver.start_task(task.instruction)
        self.pending: list[tuple[int, Any, int]] = []  # (start tick, actions, obs tick)
        self.index = 0

    def step(self, tick: int) -> Any | None:
        """Advance one tick; returns the front image when this tick observed, else None."""
        image = None
        if tick % self.replan == 0:
            obs = self.robot.observe(render=True)
            image = obs.images["front"]
            chunk = self.expert.act(self.controller.condition(image, self.task.instruction), obs.state)
            self.pending.append((tick + self.latency, chunk, tick))
        while self.pending and self.pending[0][0] <= tick:
            _, actions, obs_tick = self.pending.pop(0)
            self.index += 1
            self.driver.execute("I", 1, self.index, actions, skip=tick - obs_tick)
        self.driver.step()
        return image


def run_runtime_episode(robot: Any, task: Any, seed: int, controller: Any, expert: Any, *,
                        frames: list | None = None, max_seconds: float = 20.0,
                        replan: int = REPLAN_TICKS, latency: int = LATENCY_TICKS,
                        ensemble: int = ENSEMBLE) -> bool:
    """Reset into the seed's scene and let controller + expert do ``task`` from pixels."""
    from vita_e.robot.episode import episode_scene

    robot.reset(episode_scene(task, seed))
    loop = RuntimeChunking(robot, task, controller, expert, replan=replan, latency=latency,
                           ensemble=ensemble)
    monitor = task.monitor()
    try:
        for tick in range(int(max_seconds * robot.config.control_hz)):
            image = loop.step(tick)
            if frames is not None and image is not None:
                frames.append(image)
            if monitor.update(robot):
                return True
        return False
    finally:
        robot.end_task()


__all__ = ["run_runtime_episode", "RuntimeChunking", "REPLAN_TICKS", "LATENCY_TICKS", "ENSEMBLE"]
