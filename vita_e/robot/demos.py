"""Record scripted-expert demonstrations into a dataset (optionally on several processes)."""

from __future__ import annotations

import multiprocessing as mp
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from vita_e.robot.assets import WRIST_CAMERA
from vita_e.robot.dataset import DatasetWriter, EpisodeRecord
from vita_e.robot.embodiment import PANDA
from vita_e.robot.episode import episode_scene, run_episode
from vita_e.robot.perturbation import PerturbationConfig
from vita_e.robot.protocol import Observation
from vita_e.robot.scene import FRONT_CAMERA, CameraConfig
from vita_e.robot.sim import MujocoRobot, RobotConfig
from vita_e.robot.tasks import get_task

EXTRA_TICKS = 10  # ticks recorded after success, so policies also see "done" states


@dataclass(frozen=True)
class DemoJob:
    """One episode to record (picklable, so it can go to a worker process)."""

    root: str
    index: int
    task: str
    seed: int
    cameras: CameraConfig
    image_every: int
    perturb: PerturbationConfig | None = None  # DART noise; None: clean demonstrations


_ROBOT: MujocoRobot | None = None


def _robot(cameras: CameraConfig, scene_task: str, seed: int) -> MujocoRobot:
    global _ROBOT  # one robot per process, reused across episodes
    if _ROBOT is None or _ROBOT.config.cameras != cameras:
        _ROBOT = MujocoRobot(episode_scene(get_task(scene_task), seed),
                             config=RobotConfig(cameras=cameras))
    return _ROBOT


def record_episode(job: DemoJob) -> EpisodeRecord:
    """Run one expert episode, write its archive, return its index line."""
    task = get_task(job.task)
    robot = _robot(job.cameras, job.task, job.seed)
    states: list[np.ndarray] = []
    actions: list[np.ndarray] = []
    ticks: list[int] = []
    times: list[float] = []
    images: dict[str, list[np.ndarray]] = {k: [] for k in robot.cameras}
    image_rows: list[int] = []
    executed: list[np.ndarray] = []

    def on_step(obs: Observation, action: np.ndarray) -> None:
        if obs.images:
            image_rows.append(len(states))
            for k, img in obs.images.items():
                images[k].append(img)
        states.append(obs.state)
        actions.append(action)
        ticks.append(obs.tick)
        times.append(obs.time)

    result = run_episode(robot, task, job.seed, render_every=job.image_every, on_step=on_step,
                         extra_ticks=EXTRA_TICKS,
                         perturb=job.perturb, on_executed=executed.append)
    arrays: dict[str, np.ndarray] = {
        "state": np.asarray(states, dtype=np.float32),
        "action": np.asarray(actions, dtype=np.float32),
        "tick": np.asarray(ticks, dtype=np.int32),
        "time": np.asarray(times, dtype=np.float64),
        "image_tick": np.asarray(image_rows, dtype=np.int32),
        "final_qpos": robot.data.qpos.copy(),
        "action_exact": np.asarray(executed, dtype=np.float64),
    }
    for k, frames in images.items():
        h, w = robot.cameras[k][1]
        arrays[f"image_{k}"] = (np.stack(frames) if frames
                                else np.zeros((0, h, w, 3), dtype=np.uint8))
    rel = DatasetWriter.write_arrays(Path(job.root), job.index, arrays)
    return EpisodeRecord(index=job.index, file=rel, task=task.name, instruction=task.instruction,
                         seed=job.seed, scene=robot.scene, success=result.success,
                         num_steps=len(states), num_images=len(image_rows),
                         sim_time=result.sim_time)


def record_demos(root: str | Path, tasks: Sequence[str], episodes: int, *, seed: int = 0,
                 cameras: CameraConfig | None = None, image_every: int = 1, workers: int = 1,
                 overwrite: bool = False, perturb: float = 0.0,
                 progress: Callable[[EpisodeRecord, float], None] | None = None) -> float:
    """Record ``episodes`` per task (seeds ``seed..seed+episodes-1``); returns seconds taken.

    ``perturb`` > 0 records DART demonstrations: the robot executes the expert's action
    plus a smooth joint offset of that std (rad), the dataset holds the clean action.
    """
    # built (and so checked: a negative or non-finite scale is refused) once, not per job
    noise = PerturbationConfig(perturb) if perturb != 0 else None
    cameras = cameras or CameraConfig()
    cfg = RobotConfig(cameras=cameras)
    cams = {FRONT_CAMERA: cameras.front_size}
    if cameras.wrist_size is not None:
        cams[WRIST_CAMERA] = cameras.wrist_size
    pairs = [(t, seed + e) for t in tasks for e in range(episodes)]
    jobs = [DemoJob(str(root), n, t, s, cameras, image_every, noise) for n, (t, s) in enumerate(pairs)]
    t0 = time.perf_counter()
    with DatasetWriter(root, PANDA, control_hz=cfg.control_hz, physics_dt=cfg.physics_dt,
                       cameras=cams, image_every=image_every, overwrite=overwrite) as writer:
        if workers <= 1:
            results = map(record_episode, jobs)
            for rec in results:
                writer.add(rec)
                if progress:
                    progress(rec, time.perf_counter() - t0)
        else:
            # spawn: each worker gets its own fresh GL context and MuJoCo model
            with mp.get_context("spawn").Pool(workers) as pool:
                for rec in pool.imap(record_episode, jobs):
                    writer.add(rec)
                    if progress:
                        progress(rec, time.perf_counter() - t0)
    return time.perf_counter() - t0
