"""The simulated robot: observations, determinism, action rules, stops, faults."""

from __future__ import annotations

import numpy as np
import pytest

from vita_e.errors import InputError
from vita_e.robot.protocol import ActionStatus, Robot, RobotMode, SnapshotCamera, StopCategory
from vita_e.robot.scene import CameraConfig, make_scene, sample_scene
from vita_e.robot.sim import MujocoRobot, RobotConfig

SMALL = RobotConfig(cameras=CameraConfig(front_size=(32, 32)))



def _random_actions(robot: MujocoRobot, n: int, seed: int) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    home = np.asarray(robot.embodiment.home)
    return [np.append(home + 0.3 * np.sin(0.1 * k + rng.uniform(0, 6, 7)), k % 20 > 10)
            for k in range(n)]


def test_satisfies_the_protocol(robot: MujocoRobot) -> None:
    assert isinstance(robot, Robot)


def test_observation_shapes_and_optional_wrist_camera() -> None:
    r = MujocoRobot(make_scene(["can"], 0), config=RobotConfig(
        cameras=CameraConfig(front_size=(24, 40), wrist_size=(16, 16))))
    obs = r.observe()
    assert obs.images["front"].shape == (24, 40, 3) and obs.images["front"].dtype == np.uint8
    assert obs.images["wrist"].shape == (16, 16, 3)
    assert obs.images["front"].std() > 0  # a real picture, not a blank buffer
    assert obs.state.shape == (8,) and obs.velocity.shape == (7,)
    assert np.allclose(obs.state[:7], r.embodiment.home) and obs.state[7] == pytest.approx(0.08)
    assert obs.time == 0.0 and obs.tick == 0 and obs.stopped
    assert not obs.state.flags.writeable
    assert r.observe(render=False).images == {}
    r.step(None)
    assert r.observe(render=False).time == pytest.approx(0.05)
    r.close()


def test_a_snapshot_renders_on_another_thread_exactly_what_observe_gave_then() -> None:
    import threading

    r = MujocoRobot(make_scene(["can", "toy"], 2), config=RobotConfig(
        cameras=CameraConfig(front_size=(32, 40), wrist_size=(16, 16))))
    assert isinstance(r, SnapshotCamera)
    actions = _random_actions(r, 12, 3)
    for a in actions[:6]:
        r.step(a)
    then = r.observe()
    snap = r.snapshot()
    for a in actions[6:]:  # the arm moves on before the snapshot is rendered
        r.step(a)
    now = r.observe()
    out: list = []
    th = threading.Thread(target=lambda: out.append(r.render_snapshot(snap)))
    th.start()
    th.join()
    got = out[0]
    for cam in ("front", "wrist"):
        assert np.array_equal(got.images[cam], then.images[cam])
        assert not got.images[cam].flags.writeable
    assert not np.array_equal(got.images["front"], now.images["front"])  # it did move
    assert np.array_equal(got.state, then.state) and got.tick == then.tick == 6
    assert got.time == then.time and got.mode == then.mode
    # the copy is reused, and a rebuilt scene gets a fresh one (not the old model's)
    assert r.snapshot().data is snap.data
    r.reset(make_scene(["can"], 3))
    again = r.snapshot()
    assert again.model is r.model and again.data is not snap.data
    assert np.array_equal(r.render_snapshot(again).images["front"], r.observe().images["front"])
    with pytest.raises(TypeError, match="not a snapshot"):
        r.render_snapshot(object())
    r.close()


def test_same_seed_same_actions_bit_identical() -> None:
    def run(seed: int) -> tuple[bytes, bytes]:
        r = MujocoRobot(sample_scene(seed, required=("can",)), config=SMALL)
        for k, a in enumerate(_random_actions(r, 60, 5)):
            r.step(a)
            if k % 16 == 0:
                r.observe()  # rendering must not perturb the physics
        out = (r.data.qpos.tobytes(), r.data.qvel.tobytes())
        r.close()
        return out

    a, b = run(4), run(4)
    assert a == b
    assert run(5) != a


def test_tracks_commands_closely(robot: MujocoRobot) -> None:
    for a in _random_actions(robot, 40, 1):
        robot.step(a)
        assert np.max(np.abs(robot.joint_positions() - robot.command.q)) < 0.02


@pytest.mark.parametrize(("bad", "why"), [
    (np.full(8, np.nan), "non-finite"),
    (np.append(np.zeros(7), np.inf), "non-finite"),
    (np.zeros(5), "shape"),
    (np.zeros((2, 8)), "shape"),
    ("not an action", "not numeric"),
])
def test_malformed_actions_are_rejected_and_the_robot_stops(robot: MujocoRobot, bad: object,
                                                            why: str) -> None:
    robot.step(np.append(np.asarray(robot.embodiment.home) + 0.2, 0.0))
    report = robot.step(bad)  # type: ignore[arg-type]
    assert report.action_status is ActionStatus.REJECTED
    assert any(e.kind == "action_rejected" and why in e.detail for e in report.events)
    assert robot.stop_category is StopCategory.CONTROLLED
    for _ in range(20):
        robot.step(None)
    assert robot.mode is RobotMode.STOPPED and robot.is_stopped()
    # latched: a good action is refused until resume()
    assert robot.step(np.append(robot.embodiment.home, 0.0)).action_status is ActionStatus.REFUSED
    assert robot.resume()
    assert robot.step(np.append(robot.embodiment.home, 0.0)).action_status is not ActionStatus.REFUSED


def test_far_out_of_limit_rejected_near_limit_clipped(robot: MujocoRobot) -> None:
    upper = np.asarray(robot.embodiment.position_upper)
    near = np.append(np.asarray(robot.embodiment.home), 1.3)
    near[0] = upper[0] + 0.05
    rep = robot.step(near)
    assert rep.action_status is ActionStatus.CLIPPED
    assert "position limit: joint1" in rep.events[0].detail and "gripper" in rep.events[0].detail
    assert robot.mode is RobotMode.READY
    far = np.append(np.asarray(robot.embodiment.home), 0.0)
    far[3] = upper[3] + 1.0
    rep = robot.step(far)
    assert rep.action_status is ActionStatus.REJECTED and "joint4" in rep.events[0].detail
    assert robot.mode in (RobotMode.STOPPING, RobotMode.STOPPED)
    assert any("bad action" in f for f in robot.faults)


def test_velocity_and_acceleration_limits_hold_for_a_jump(robot: MujocoRobot) -> None:
    vmax = np.asarray(robot.embodiment.velocity_limit)
    amax = np.asarray(robot.embodiment.acceleration_limit)
    target = np.append(np.asarray(robot.embodiment.home) + 0.8, 0.0)
    prev = robot.command.v
    statuses = set()
    for _ in range(40):
        statuses.add(robot.step(target).action_status)
        v = robot.command.v
        assert np.all(np.abs(v) <= vmax + 1e-12)
        assert np.all(np.abs(v - prev) <= amax * robot.control_period + 1e-9)
        prev = v
        assert np.all(np.abs(robot.joint_velocities()) <= vmax * 1.05)
    assert ActionStatus.CLIPPED in statuses  # the jump was velocity-limited, and said so


def _moving(robot: MujocoRobot) -> None:
    v = 0.5 * np.asarray(robot.embodiment.velocity_limit)
    for _ in range(15):
        robot.step(np.append(robot.command.q + v * robot.control_period, 0.0))
    assert np.max(np.abs(robot.command.v)) > 0.5


def test_category0_commands_zero_velocity_within_the_call(robot: MujocoRobot) -> None:
    _moving(robot)
    robot.stop(0)
    assert not np.any(robot.command.v) and robot.mode is RobotMode.STOPPED
    n = 0
    while not robot.is_stopped():
        robot.step(None)
        n += 1
    assert n <= 10


@pytest.mark.parametrize("category", [1, 2])
def test_controlled_stops_decelerate_within_limits(robot: MujocoRobot, category: int) -> None:
    _moving(robot)
    amax = np.asarray(robot.embodiment.acceleration_limit)
    robot.stop(category)
    assert robot.mode is RobotMode.STOPPING
    prev = robot.command.v
    for _ in range(30):
        robot.step(None)
        assert np.all(np.abs(robot.command.v - prev) <= amax * robot.control_period + 1e-9)
        prev = robot.command.v
    assert robot.mode is RobotMode.STOPPED and robot.is_stopped()
    assert robot.powered is (category == 2)
    # category 0 escalates a controlled stop at once; a weaker one never downgrades
    robot.stop(2)
    assert robot.stop_category == category


def test_stop_category_is_checked(robot: MujocoRobot) -> None:
    with pytest.raises(InputError, match="category 3"):
        robot.stop(3)


def test_resume_never_moves_the_arm(robot: MujocoRobot) -> None:
    _moving(robot)
    robot.stop(0)
    for _ in range(10):
        robot.step(None)
    q = robot.joint_positions()
    assert robot.resume()
    for _ in range(10):
        robot.step(None)
    assert np.max(np.abs(robot.joint_positions() - q)) < 0.005


def test_exploding_object_is_detected_and_stops(robot: MujocoRobot) -> None:
    _moving(robot)
    can = robot.model.joint("can")
    before = robot.data.qpos.copy()
    robot.data.qvel[can.dofadr[0]: can.dofadr[0] + 3] = [0.0, 0.0, 80.0]  # a solver blow-up
    rep = robot.step(None)
    assert any(e.kind == "physics_unstable" and "can" in e.detail for e in rep.events)
    assert robot.mode is RobotMode.STOPPED and robot.stop_category is StopCategory.IMMEDIATE
    assert np.all(np.isfinite(robot.data.qpos))
    assert abs(robot.body_position("can")[2] - before[can.qposadr[0] + 2]) < 0.05


def test_nan_state_is_detected_and_rolled_back(robot: MujocoRobot) -> None:
    robot.step(None)
    robot.data.qvel[robot.model.joint("toy").dofadr[0]] = np.nan
    rep = robot.step(None)
    kinds = [e.kind for e in rep.events]
    assert "physics_unstable" in kinds and robot.mode is RobotMode.STOPPED
    assert np.all(np.isfinite(robot.data.qpos)) and np.all(np.isfinite(robot.data.qvel))


def test_home_moves_back_within_limits(robot: MujocoRobot) -> None:
    for _ in range(20):
        robot.step(np.append(np.asarray(robot.embodiment.home) + 0.4, 0.0))
    assert robot.home()
    for _ in range(200):
        robot.step(None)
        if robot.homing_done:
            break
    assert robot.homing_done and robot.mode is RobotMode.READY
    assert np.max(np.abs(robot.joint_positions() - robot.embodiment.home)) < 0.02
