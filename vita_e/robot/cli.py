"""``vita-e robot ...``: expert success rates, demonstrations, replay, stopping, retraction.

Registered by :mod:`vita_e.cli` through :func:`register`. Every bad input
raises :class:`vita_e.errors.InputError` (one line, exit code 2).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

from vita_e.errors import InputError
from vita_e.errors import positive as _positive


def _size(value: int, flag: str) -> tuple[int, int]:
    if not 8 <= value <= 2048:
        raise InputError(f"{flag} {value}: image size must be between 8 and 2048 pixels")
    return (value, value)


def _tasks(name: str) -> list[str]:
    from vita_e.robot.tasks import get_task, task_names

    if name == "all":
        return list(task_names())
    return [get_task(name, "--task").name]


# ---------------------------------------------------------------- commands
def cmd_tasks(args: argparse.Namespace) -> int:
    from vita_e.robot.tasks import TASKS

    rows = [{"task": t.name, "required_objects": list(t.required_objects)} for t in TASKS.values()]
    if args.json:
        print(json.dumps({"tasks": rows}))
    else:
        for r in rows:
            print(f"{r['task']}: needs {', '.join(r['required_objects'])}")
    return 0


def cmd_expert(args: argparse.Namespace) -> int:
    from vita_e.robot.episode import episode_scene, run_episode
    from vita_e.robot.scene import CameraConfig
    from vita_e.robot.sim import MujocoRobot, RobotConfig
    from vita_e.robot.tasks import get_task
    from vita_e.robot.video import check_video_path, write_video

    task = get_task(args.task, "--task")
    episodes = _positive(args.episodes, "--episodes")
    video = check_video_path(args.video, "--video") if args.video else None
    cams = CameraConfig(front_size=_size(args.image_size, "--image-size"))
    robot = MujocoRobot(episode_scene(task, args.seed), config=RobotConfig(cameras=cams))
    successes = 0
    failed: list[int] = []
    t0 = time.perf_counter()
    frames: list[np.ndarray] = []
    try:
        for e in range(episodes):
            seed = args.seed + e
            hook = None
            if video is not None and e == 0:
                def hook(obs, _action, _frames=frames):  # first episode only
                    if obs.images:
                        _frames.append(obs.images["front"])
            result = run_episode(robot, task, seed, render_every=1 if hook else 0, on_step=hook)
            successes += result.success
            if not result.success:
                failed.append(seed)
    finally:
        robot.close()
    elapsed = time.perf_counter() - t0
    if video is not None:
        write_video(video, frames, fps=robot.config.control_hz)
    out = {"task": task.name, "episodes": episodes, "successes": successes,
           "success_rate": successes / episodes}
    if args.json:
        print(json.dumps(out))
    else:
        print(f"task: {task.name}")
        print(f"episodes: {episodes} (seeds {args.seed}..{args.seed + episodes - 1})")
        print(f"successes: {successes}")
        print(f"success_rate: {out['success_rate']:.3f}")
        if failed:
            print(f"failed seeds: {', '.join(map(str, failed))}")
        print(f"wall time: {elapsed:.1f} s ({elapsed / episodes:.2f} s/episode)")
        if video is not None:
            print(f"video of seed {args.seed}: {video}")
    return 0


def cmd_demos(args: argparse.Namespace) -> int:
    from vita_e.robot.demos import record_demos
    from vita_e.robot.scene import CameraConfig

    tasks = _tasks(args.task)
    episodes = _positive(args.episodes, "--episodes")
    every = _positive(args.image_every, "--image-every", 10_000)
    workers = _positive(args.workers, "--workers", 64)
    cams = CameraConfig(front_size=_size(args.image_size, "--image-size"),
                        wrist_size=_size(args.image_size, "--image-size") if args.wrist else None)
    perturb = args.perturb
    if not (math.isfinite(perturb) and 0 <= perturb <= 0.2):
        raise InputError(f"--perturb {perturb}: expected a joint offset std in [0, 0.2] rad")
    total = len(tasks) * episodes

    def progress(rec, elapsed: float) -> None:
        if not args.quiet:
            print(f"[{rec.index + 1}/{total}] {rec.task} seed {rec.seed}: "
                  f"{'success' if rec.success else 'FAILED'}, {rec.num_steps} steps, "
                  f"{elapsed:.1f} s", file=sys.stderr)

    elapsed = record_demos(args.out, tasks, episodes, seed=args.seed, cameras=cams,
                           image_every=every, workers=workers, overwrite=args.overwrite,
                           perturb=perturb, progress=progress)
    size = sum(f.stat().st_size for f in Path(args.out).rglob("*") if f.is_file())
    summary = {"out": str(args.out), "episodes": total, "seconds": round(elapsed, 2),
               "seconds_per_episode": round(elapsed / total, 3), "bytes": size}
    if args.json:
        print(json.dumps(summary))
    else:
        print(f"wrote {total} episodes to {args.out} in {elapsed:.1f} s "
              f"({elapsed / total:.2f} s/episode, {size / 1e6:.1f} MB)")
    return 0


def cmd_replay(args: argparse.Namespace) -> int:
    from vita_e.robot.dataset import Dataset
    from vita_e.robot.scene import CameraConfig
    from vita_e.robot.sim import MujocoRobot, RobotConfig
    from vita_e.robot.video import check_video_path, write_video

    out = check_video_path(args.out, "--out")
    ds = Dataset(args.data)
    rec = ds.record(args.episode)
    arrays = ds.load(args.episode)
    fps = ds.manifest.control_hz / (ds.manifest.image_every if args.source == "images" else 1)
    if args.source == "images":
        key = f"image_{args.camera}"
        if key not in arrays:
            cams = sorted(k.removeprefix("image_") for k in arrays if k.startswith("image_")
                          and k != "image_tick")
            raise InputError(f"--camera {args.camera}: episode {args.episode} has no such images "
                             f"(has: {', '.join(cams) or 'none'})")
        frames = list(arrays[key])
        write_video(out, frames, fps=fps)
        print(f"episode {rec.index} ({rec.task}, seed {rec.seed}): {len(frames)} frames -> {out}")
        return 0
    # re-simulate from the recorded scene and actions; the state must match bit for bit
    size = tuple(ds.manifest.cameras.get("front", (224, 224)))
    robot = MujocoRobot(rec.scene, config=RobotConfig(
        cameras=CameraConfig(front_size=(int(size[0]), int(size[1])))))
    frames = []
    try:
        for action in arrays["action_exact"]:
            frames.append(robot.observe(render=True).images["front"])
            robot.step(action)
        deviation = float(np.max(np.abs(robot.data.qpos - arrays["final_qpos"])))
    finally:
        robot.close()
    write_video(out, frames, fps=fps)
    identical = deviation == 0.0
    print(f"episode {rec.index} ({rec.task}, seed {rec.seed}): re-simulated {len(frames)} ticks "
          f"-> {out}; final state {'bit-identical' if identical else f'differs by {deviation:.3g}'}")
    return 0 if identical else 1


def cmd_stopping(args: argparse.Namespace) -> int:
    from vita_e.robot.stopping import rows_as_dicts, stopping_table

    rows = rows_as_dicts(stopping_table())
    if args.json:
        print(json.dumps({"rows": rows}))
        return 0
    print(f"{'category':>8} {'speed':>6} {'ticks_to_command':>16} {'stop_time_s':>11} "
          f"{'stop_distance_rad':>17}")
    for r in rows:
        print(f"{r['category']:>8} {r['speed_fraction']:>6.0%} {r['ticks_to_command']:>16} "
              f"{r['stop_time_s']:>11.3f} {r['stop_distance_rad']:>17.4f}")
    return 0


def cmd_retraction(args: argparse.Namespace) -> int:
    from vita_e.robot.retraction_check import retraction_trials

    task = _tasks(args.task)[0]
    trials = _positive(args.trials, "--trials", 10_000)
    rows = retraction_trials(task, trials, seed=args.seed)
    if args.json:
        print(json.dumps({"rows": rows}))
        return 0
    print(f"{'seed':>5} {'after_ticks':>11} {'ticks':>6} {'state':>8} {'max_err_rad':>11} "
          f"{'max_speed_frac':>14} {'release_offset_m':>16}")
    for r in rows:
        off = r["release_offset_m"]
        print(f"{r['seed']:>5} {r['after_ticks']:>11} {r['ticks']:>6} {r['state']:>8} "
              f"{r['max_error_rad']:>11.4f} {r['max_speed_fraction']:>14.3f} "
              f"{'-' if off is None else format(off, '.4f'):>16}")
    return 0


def cmd_render(args: argparse.Namespace) -> int:
    import imageio.v2 as imageio

    from vita_e.robot.scene import CameraConfig, make_scene, sample_scene
    from vita_e.robot.sim import MujocoRobot, RobotConfig

    out = Path(args.out)
    if out.suffix.lower() != ".png":
        raise InputError(f"--out {out}: must end in .png")
    if args.objects is not None:
        names = [n.strip() for n in args.objects.split(",") if n.strip()]
        scene = make_scene(names, args.seed)
    else:
        scene = sample_scene(args.seed)
    size = _size(args.image_size, "--image-size")
    robot = MujocoRobot(scene, config=RobotConfig(cameras=CameraConfig(front_size=size,
                                                                       wrist_size=size)))
    try:
        obs = robot.observe()
    finally:
        robot.close()
    imageio.imwrite(out, np.concatenate([obs.images["front"], obs.images["wrist"]], axis=1))
    print(f"scene seed {args.seed} with {', '.join(scene.object_names) or 'no objects'} -> {out}")
    return 0


# ------------------------------------------------------------ registration
def register(sub: argparse._SubParsersAction) -> None:
    robot = sub.add_parser("robot", help="MuJoCo robot: expert, demos, replay, stopping",
                           description=__doc__.splitlines()[0])
    rsub = robot.add_subparsers(dest="robot_command", required=True)

    p = rsub.add_parser("tasks", help="list tasks and the objects each needs")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(func=cmd_tasks)

    p = rsub.add_parser("expert", help="run the scripted expert, print the success rate")
    p.add_argument("--task", required=True, help="task instruction, e.g. 'pick up the can'")
    p.add_argument("--episodes", type=int, default=100, help="episodes per task")
    p.add_argument("--seed", type=int, default=0, help="first episode seed")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.add_argument("--video", help="write the first episode as .gif or .mp4")
    p.add_argument("--image-size", type=int, default=224, help="video frame size (square)")
    p.set_defaults(func=cmd_expert)

    p = rsub.add_parser("demos", help="record expert demonstrations into a dataset")
    p.add_argument("--task", required=True, help="task instruction, or 'all'")
    p.add_argument("--episodes", type=int, required=True, help="episodes per task")
    p.add_argument("--out", required=True, help="dataset directory")
    p.add_argument("--seed", type=int, default=0, help="first episode seed")
    p.add_argument("--image-size", type=int, default=224, help="camera images are this many pixels square")
    p.add_argument("--image-every", type=int, default=1, help="render every N ticks")
    p.add_argument("--wrist", action="store_true", help="also record the wrist camera")
    p.add_argument("--workers", type=int, default=1, help="processes")
    p.add_argument("--overwrite", action="store_true", help="replace demonstrations already in the folder")
    p.add_argument("--perturb", type=float, default=0.0, metavar="RAD",
                   help="DART noise: execute the expert's action plus a smooth joint offset "
                        "of this std (rad), record the clean action (default 0: clean)")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(func=cmd_demos)

    p = rsub.add_parser("replay", help="write a video of a recorded episode")
    p.add_argument("--data", required=True, help="dataset directory")
    p.add_argument("--episode", type=int, default=0, help="which episode of the folder")
    p.add_argument("--out", required=True, help=".gif or .mp4")
    p.add_argument("--source", choices=("images", "sim"), default="images",
                   help="recorded images, or re-simulate the recorded actions (checks determinism)")
    p.add_argument("--camera", default="front", help="camera to show (front or wrist)")
    p.set_defaults(func=cmd_replay)

    p = rsub.add_parser("stopping", help="stopping time/distance per category at 33/66/100%% speed")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(func=cmd_stopping)

    p = rsub.add_parser("retraction", help="interrupt the expert and retract; report accuracy")
    p.add_argument("--task", default="put the toy in the basket", help="the task interrupted and retracted")
    p.add_argument("--trials", type=int, default=10, help="trials, each with its own seed")
    p.add_argument("--seed", type=int, default=0, help="seed of the first trial or scene")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(func=cmd_retraction)

    p = rsub.add_parser("render", help="render a scene (front | wrist) to a PNG")
    p.add_argument("--seed", type=int, default=0, help="seed of the first trial or scene")
    p.add_argument("--objects", help="comma-separated object list (default: sampled)")
    p.add_argument("--image-size", type=int, default=224, help="camera images are this many pixels square")
    p.add_argument("--out", required=True, help="image file to write (PNG)")
    p.set_defaults(func=cmd_render)


