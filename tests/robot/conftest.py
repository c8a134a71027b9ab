"""Shared fixtures: small images keep the robot tests fast."""

from __future__ import annotations

import os

os.environ.setdefault("MUJOCO_GL", "egl")

import pytest  # noqa: E402

from vita_e.robot.scene import CameraConfig, make_scene  # noqa: E402
from vita_e.robot.sim import MujocoRobot, RobotConfig  # noqa: E402

SMALL = RobotConfig(cameras=CameraConfig(front_size=(32, 32)))


@pytest.fixture
def robot() -> MujocoRobot:
    r = MujocoRobot(make_scene(["can", "toy", "basket", "plate"], seed=1), config=SMALL)
    yield r
    r.close()


@pytest.fixture
def empty_robot() -> MujocoRobot:
    r = MujocoRobot(make_scene([], seed=0), config=SMALL)
    yield r
    r.close()
