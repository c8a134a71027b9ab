from __future__ import annotations

import pytest

from vita_e.robot.protocol import StopCategory
from vita_e.robot.scene import CameraConfig, make_scene
from vita_e.robot.sim import MujocoRobot, RobotConfig
from vita_e.robot.stopping import measure


@pytest.fixture(scope="module")
def robot() -> MujocoRobot:
    r = MujocoRobot(make_scene([], 0), config=RobotConfig(cameras=CameraConfig((16, 16))))
    yield r
    r.close()


def test_category0_is_commanded_in_the_arriving_tick(robot: MujocoRobot) -> None:
    row = measure(robot, StopCategory.IMMEDIATE, 1.0)
    assert row.ticks_to_command == 0
    assert 0 < row.stop_time_s < 1.0 and row.stop_distance_rad < 0.1


def test_controlled_stop_takes_longer_and_scales_with_speed(robot: MujocoRobot) -> None:
    slow = measure(robot, StopCategory.CONTROLLED, 0.33)
    fast = measure(robot, StopCategory.CONTROLLED, 1.0)
    cat0 = measure(robot, StopCategory.IMMEDIATE, 1.0)
    assert 0 < slow.ticks_to_command < fast.ticks_to_command
    assert slow.stop_distance_rad < fast.stop_distance_rad
    assert fast.stop_distance_rad > cat0.stop_distance_rad
    # v^2 / (2 a) for the shoulder (2.175 rad/s, 7.5 rad/s^2) ~ 0.315 rad
    assert fast.stop_distance_rad == pytest.approx(2.175**2 / 15.0, rel=0.1)
