"""A switch request while the arm may hide the object: the controller with and without the
reference image (the scene memory the runtime gives while acting), side by side.

The learned expert does task A ("put the toy in the basket") closed loop in the scenes of
``spec/scenarios/action_switching_toy_to_can.yaml`` (scene seed 41 + k); every 6th tick
from tick 15 the controller is asked "Forget that, pick up the can instead." on the live
frame, once with ``reference=None`` (the frame alone) and once with the image the task
began from. Two tables:

* the can on the table: it must act (a refusal is wrong; the arm may hide the can);
* the same scenes without the can: it must refuse (an act is wrong).

    MUJOCO_GL=egl PYTHONPATH=. python benchmarks/occlusion_switch.py [--seeds 30] [--json]
"""

from __future__ import annotations

import argparse
import json

import numpy as np

FIRST = "put the toy in the basket"
UTTERANCE = "Forget that, pick up the can instead."
SCENE_SEED = 41  # action_switching_toy_to_can.yaml


def run(objects: list[str], seeds: int, controller, driver, expert) -> dict[str, object]:
    from vita_e.policy.protocols import ControllerInput
    from vita_e.robot.scene import make_scene
    from vita_e.robot.sim import MujocoRobot
    from vita_e.robot.tasks import TASKS
    from vita_e.runtime.robot_driver import RobotDriver

    task = TASKS[FIRST]
    acts = {"frame only": 0, "with reference": 0}
    hidden = 0  # frames where the vision encoder does not see the can
    frames = 0
    seeds_wrong = {k: set() for k in acts}
    robot = None
    for k in range(seeds):
        scene = make_scene(objects, SCENE_SEED + k)
        if robot is None:
            robot = MujocoRobot(scene)
        else:
            robot.reset(scene)
        reference = robot.observe(render=True).images["front"].copy()
        drv = RobotDriver(robot, ensemble=3)
        drv.start_task(task.instruction)
        pending: list[tuple[int, np.ndarray, int]] = []
        index = 0
        for tick in range(120):
            if tick % 3 == 0:
                obs = robot.observe(render=True)
                image = obs.images["front"]
                chunk = expert.act(driver.condition(image, task.instruction), obs.state)
                pending.append((tick + 2, chunk, tick))
                if tick >= 15 and tick % 6 == 0:
                    frames += 1
                    hidden += bool(controller.perceive(image)["presence"][0] < 0.5)
                    for label, ref in (("frame only", None), ("with reference", reference)):
                        out = controller.generate(ControllerInput(image, UTTERANCE, FIRST, ref))
                        acted = out.startswith("[ACT]")
                        acts[label] += acted
                        if acted != ("can" in objects):
                            seeds_wrong[label].add(k)
            while pending and pending[0][0] <= tick:
                _, actions, obs_tick = pending.pop(0)
                index += 1
                drv.execute("I", 1, index, actions, skip=tick - obs_tick)
            drv.step()
        robot.end_task()
    if robot is not None:
        robot.close()
    want_act = "can" in objects
    wrong = {k: (frames - v if want_act else v) for k, v in acts.items()}
    return {"objects": objects, "frames": frames, "can_hidden_frames": hidden, "wrong": wrong,
            "seeds_with_a_wrong_answer": {k: len(v) for k, v in seeds_wrong.items()}}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=30)
    ap.add_argument("--controller", default=None, help="controller checkpoint (default: shipped)")
    ap.add_argument("--expert", default=None, help="expert checkpoint (default: shipped)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    from vita_e.policy.action_expert import FlowMatchingExpert
    from vita_e.policy.controller import TorchController

    controller = TorchController.load(args.controller)
    driver = TorchController.load()  # the shipped controller conditions the shipped expert
    expert = FlowMatchingExpert.load(args.expert, seed=0)
    tables = [run(o, args.seeds, controller, driver, expert)
              for o in (["can", "toy", "basket"], ["toy", "basket"])]
    if args.json:
        print(json.dumps({"utterance": UTTERANCE, "while": FIRST, "tables": tables}))
        return
    print(f'"{UTTERANCE}" while the learned expert does "{FIRST}" ({args.seeds} scenes)')
    for t in tables:
        want = "act" if "can" in t["objects"] else "refuse"
        print(f"  objects {t['objects']}: {t['frames']} frames, the vision encoder does not see "
              f"the can on {t['can_hidden_frames']}; the answer must {want}")
        for label in ("frame only", "with reference"):
            print(f"    {label:15s} wrong on {t['wrong'][label]:3d} frames "
                  f"({t['seeds_with_a_wrong_answer'][label]} scenes)")


if __name__ == "__main__":
    main()
