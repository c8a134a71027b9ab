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


def run_runtime_episode(robot: Any, task: Any, seed: int, controller: Any, expert: Any, *,
                        frames: list | None = None, max_seconds: float = 20.0,
                        replan: int = REPLAN_TICKS, latency: int = LATENCY_TICKS,
                        ensemble: int = ENSEMBLE) -> bool:
    """Reset into the seed's scene and let controller + expert do ``task`` from pixels."""
    from vita_e.robot.episode import episode_scene

    robot.reset(episode_scene(task, seed))
    driver = RobotDriver(robot, ensemble=ensemble)
    driver.start_task(task.instruction)
    monitor = task.monitor()
    pending: list[tuple[int, Any, int]] = []  # (start tick, actions, obs tick)
    index = 0
    try:
        for tick in range(int(max_seconds * robot.config.control_hz)):
            if tick % replan == 0:
                obs = robot.observe(render=True)
                image = obs.images["front"]
                if frames is not None:
                    frames.append(image)
                chunk = expert.act(controller.condition(image, task.instruction), obs.state)
                pending.append((tick + latency, chunk, tick))
            while pending and pending[0][0] <= tick:
                _, actions, obs_tick = pending.pop(0)
                index += 1
                driver.execute("I", 1, index, actions, skip=tick - obs_tick)
            driver.step()
            if monitor.update(robot):
                return True
        return False
    finally:
        robot.end_task()


__all__ = ["run_runtime_episode", "REPLAN_TICKS", "LATENCY_TICKS", "ENSEMBLE"]
