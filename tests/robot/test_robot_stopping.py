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


@pytest.mark.parametrize("speed", [0.5, 1.0, 2.0])
def test_a_category0_stop_comes_to_rest_where_two_joints_are_nearly_coaxial(
        robot: MujocoRobot, speed: float) -> None:
    """Shoulder near 0: base and upper-arm joints turn about nearly one axis, and their
    anti-phase motion has little inertia. The servo alone, its damping saturated at the
    torque limit, chattered there at ~0.8 rad/s for good (the e-stop scenario's "never
    came to rest"); the holding brakes bring it to rest and release on resume."""
    import numpy as np

    robot.reset()
    pose = np.array([0.3, 0.03, 0.35, -2.56, 0.0, 1.0, 0.6])
    for _ in range(100):
        robot.step(np.append(pose, 0.0))
    assert robot.is_stopped() and not robot.brakes_engaged
    antiphase = np.array([1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0]) * speed
    for _ in range(6):
        robot.step(np.append(robot.command.q + antiphase * robot.control_period, 0.0))
    assert not robot.is_stopped()
    robot.stop(StopCategory.IMMEDIATE)
    assert robot.brakes_engaged
    at_rest = []
    for _ in range(40):
        robot.step(None)
        at_rest.append(robot.is_stopped())
    assert all(at_rest[10:]), at_rest  # at rest within half a second, and it stays there
    held = robot.joint_positions()
    for _ in range(20):
        robot.step(None)
    assert np.max(np.abs(robot.joint_positions() - held)) < 1e-3
    assert robot.resume() and not robot.brakes_engaged
    robot.step(np.append(pose, 0.0))  # and it moves again after the resume
    robot.step(np.append(pose, 0.0))
    assert not robot.is_stopped()
