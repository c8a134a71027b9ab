"""DART demonstrations: the robot is pushed off the expert's path, the label stays clean."""

from __future__ import annotations

import numpy as np
import pytest

from vita_e.robot.episode import episode_scene, run_episode
from vita_e.robot.perturbation import (
    ARM_JOINTS,
    JointPerturbation,
    PerturbationConfig,
    phase_gain,
)
from vita_e.robot.scene import CameraConfig
from vita_e.robot.sim import MujocoRobot, RobotConfig
from vita_e.robot.tasks import get_task

CFG = RobotConfig(cameras=CameraConfig((16, 16)))


def test_offset_is_seeded_smooth_and_of_the_stated_size() -> None:
    cfg = PerturbationConfig(scale=0.02, tau=0.5)
    a, b = JointPerturbation(cfg, 7, 0.05), JointPerturbation(cfg, 7, 0.05)
    xs = np.array([a.offset() for _ in range(4000)])
    assert np.array_equal(xs, np.array([b.offset() for _ in range(4000)]))
    assert xs.shape == (4000, ARM_JOINTS)
    assert 0.015 < xs.std() < 0.025  # stationary std = scale
    step = np.abs(np.diff(xs, axis=0)).mean()
    assert step < 0.7 * np.abs(xs).mean()  # correlated (white noise: ~1.4)
    assert not np.array_equal(xs, [JointPerturbation(cfg, 8, 0.05).offset() for _ in range(4000)])


def test_gripper_is_never_perturbed_and_grasps_are_not_either() -> None:
    p = JointPerturbation(PerturbationConfig(scale=0.05), 0, 0.05)
    action = np.arange(8, dtype=float)
    moved = p.apply(action, "approach", 0.3)
    assert moved[7] == action[7] and np.any(moved[:7] != action[:7])
    for phase in ("close", "release", "hold"):
        assert np.array_equal(p.apply(action, phase, 0.5), action)
    assert phase_gain("descend", 0.0) == 1.0 and phase_gain("descend", 1.0) == 0.0
    assert 0 < phase_gain("descend", 0.5) < 1


@pytest.mark.parametrize("value", [-0.1, float("nan")])
def test_bad_scale_is_refused(value: float) -> None:
    with pytest.raises(ValueError, match="scale"):
        PerturbationConfig(scale=value)


def test_perturbed_episode_records_the_clean_labels_from_perturbed_states() -> None:
    task, seed = get_task("pick up the can"), 303
    robot = MujocoRobot(episode_scene(task, seed), config=CFG)

    def record(perturb):
        labels, states = [], []
        r = run_episode(robot, task, seed, perturb=perturb,
                        on_step=lambda obs, a: (labels.append(a.copy()), states.append(obs.state)))
        return r, np.array(labels), np.array(states)

    clean, lab0, st0 = record(None)
    noisy, lab1, st1 = record(PerturbationConfig(scale=0.02))
    robot.close()
    assert clean.success and noisy.success
    n = 20  # the approach: its goal was fixed at the segment's start, so labels agree
    assert np.allclose(lab0[:n], lab1[:n])
    dev = np.abs(st1[5:n, :7] - st0[5:n, :7]).max()
    assert dev > 0.005  # ... while the arm was somewhere else


def test_a_perturbed_dataset_replays_exactly_from_what_was_executed(tmp_path) -> None:
    from vita_e.cli import main
    from vita_e.robot.dataset import Dataset
    from vita_e.robot.demos import record_demos

    root = tmp_path / "dart"
    record_demos(root, ["pick up the can"], 1, seed=303, cameras=CameraConfig((16, 16)),
                 image_every=50, perturb=0.02)
    (rec, arr), = list(Dataset(root))
    assert rec.success
    diff = np.abs(arr["action_exact"][:, :7] - arr["action"][:, :7]).max()
    assert diff > 0.005  # executed = label + offset
    assert np.array_equal(arr["action_exact"][:, 7], arr["action"][:, 7])
    assert main(["robot", "replay", "--data", str(root), "--episode", "0", "--source", "sim",
                 "--out", str(tmp_path / "r.gif")]) == 0
