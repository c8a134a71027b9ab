"""Control-loop speed of the simulated robot, with and without rendering.

    PYTHONPATH=. python benchmarks/robot_control_loop.py [--ticks 600] [--json]

One "tick" = validate the action + 25 physics steps (20 Hz control, 2 ms
physics) + health checks + action-stack push, plus an observation. Actions
come from a recorded expert episode (replayed in a loop) so the figure is the
robot's cost alone; the last rows add the scripted expert's IK per tick.
Real time at 20 Hz needs >= 20 ticks/s.
"""

from __future__ import annotations

import argparse
import json
import os
import time

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402

from vita_e.robot.episode import episode_scene  # noqa: E402
from vita_e.robot.expert import ScriptedExpert  # noqa: E402
from vita_e.robot.scene import CameraConfig  # noqa: E402
from vita_e.robot.sim import MujocoRobot, RobotConfig  # noqa: E402
from vita_e.robot.tasks import get_task  # noqa: E402

TASK = get_task("put the toy in the basket")


def expert_actions(seed: int = 0) -> list[np.ndarray]:
    robot = MujocoRobot(episode_scene(TASK, seed), config=RobotConfig(
        cameras=CameraConfig((16, 16))))
    robot.begin_task(TASK.name)
    ex = ScriptedExpert(robot, TASK)
    acts = []
    while not ex.done:
        a = ex.act()
        acts.append(a)
        robot.step(a)
    robot.close()
    return acts


def run(size: int, render_every: int, ticks: int, actions: list[np.ndarray],
        with_expert: bool = False) -> float:
    robot = MujocoRobot(episode_scene(TASK, 0), config=RobotConfig(
        cameras=CameraConfig((size, size))))
    robot.observe()  # create the GL context outside the timing
    robot.reset()
    robot.begin_task(TASK.name)
    ex = ScriptedExpert(robot, TASK) if with_expert else None
    t0 = time.perf_counter()
    for k in range(ticks):
        if ex is not None and ex.done:
            robot.reset()
            ex = ScriptedExpert(robot, TASK)
        elif ex is None and k % len(actions) == 0 and k:
            robot.reset()
        robot.observe(render=render_every > 0 and k % render_every == 0)
        robot.step(ex.act() if ex is not None else actions[k % len(actions)])
    hz = ticks / (time.perf_counter() - t0)
    robot.close()
    return hz


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ticks", type=int, default=600)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    actions = expert_actions()
    cases = [
        ("no rendering", 224, 0, False),
        ("render 96x96 every tick", 96, 1, False),
        ("render 224x224 every tick", 224, 1, False),
        ("render 96x96 every 16 ticks", 96, 16, False),
        ("render 224x224 every 16 ticks", 224, 16, False),
        ("expert IK + no rendering", 224, 0, True),
        ("expert IK + render 224x224 every 16 ticks", 224, 16, True),
    ]
    rows = []
    for name, size, every, expert in cases:
        hz = run(size, every, args.ticks, actions, expert)
        rows.append({"case": name, "ticks_per_s": round(hz, 1), "realtime_20hz": hz >= 20.0})
    if args.json:
        print(json.dumps({"rows": rows}))
        return
    print(f"{'case':<44} {'ticks/s':>8} {'x real time':>11}")
    for r in rows:
        print(f"{r['case']:<44} {r['ticks_per_s']:>8.1f} {r['ticks_per_s'] / 20.0:>10.1f}x")


if __name__ == "__main__":
    main()
