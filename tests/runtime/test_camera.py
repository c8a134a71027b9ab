"""The camera thread's order and sharing: a model's image before queued video frames,
one render per tick for everyone content with it, video frames in tick order."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from vita_e.robot.protocol import Observation
from vita_e.runtime.camera import CameraThread


class GatedCamera:
    """Test double (a SnapshotCamera): a snapshot is the robot's tick; a render waits
    for ``gate`` and notes the ticks in the order it rendered them."""

    def __init__(self) -> None:
        self.tick = 0
        self.gate = threading.Event()
        self.rendered: list[int] = []
        self.started = threading.Event()

    def snapshot(self) -> object:
        return self.tick

    def render_snapshot(self, snapshot: object) -> Observation:
        assert isinstance(snapshot, int)
        self.started.set()
        assert self.gate.wait(5.0)
        self.rendered.append(snapshot)
        z = np.zeros(1)
        return Observation({"front": np.zeros((2, 2, 3), np.uint8)}, z, z, 0.0, snapshot,
                           "position", False)


class Got:
    def __init__(self) -> None:
        self.ticks: list[int] = []
        self.done = threading.Event()

    def __call__(self, obs: Observation | None, err: BaseException | None) -> None:
        assert obs is not None, err
        self.ticks.append(obs.tick)
        self.done.set()


@pytest.fixture
def cam():
    robot = GatedCamera()
    thread = CameraThread(robot)
    yield robot, thread
    robot.gate.set()
    assert thread.close()


def _ask(robot: GatedCamera, thread: CameraThread, tick: int, got: Got, *,
         urgent: bool = False, reuse_ticks: int = 0) -> None:
    """The robot at ``tick`` and a request then (default: a video frame)."""
    robot.tick = tick
    thread.submit(got, tick=tick, urgent=urgent, reuse_ticks=reuse_ticks)


def _first_frame_rendering(robot: GatedCamera, thread: CameraThread, tick: int) -> Got:
    got = Got()
    _ask(robot, thread, tick, got)
    assert robot.started.wait(5.0)  # being rendered (held at the gate)
    return got


def _render_all(robot: GatedCamera, thread: CameraThread) -> None:
    robot.gate.set()
    assert thread.close()


def test_a_model_image_is_rendered_before_the_video_frames_queued_ahead_of_it(cam) -> None:
    robot, thread = cam
    first = _first_frame_rendering(robot, thread, 0)
    frames, model = Got(), Got()
    _ask(robot, thread, 2, frames)
    _ask(robot, thread, 4, frames)
    _ask(robot, thread, 5, model, urgent=True)
    _render_all(robot, thread)
    assert robot.rendered == [0, 5, 2, 4]
    assert first.ticks == [0] and frames.ticks == [2, 4] and model.ticks == [5]


def test_a_request_shares_a_render_only_of_a_tick_fresh_enough_for_it(cam) -> None:
    robot, thread = cam
    _first_frame_rendering(robot, thread, 6)
    fresh, stale = Got(), Got()
    _ask(robot, thread, 7, fresh, urgent=True, reuse_ticks=1)  # tick 6 is 1 old: shared
    _ask(robot, thread, 8, stale, urgent=True, reuse_ticks=1)  # 2 old: a render of its own
    _render_all(robot, thread)
    assert robot.rendered == [6, 8] and thread.renders == 2
    assert fresh.ticks == [6] and stale.ticks == [8]


def test_a_shared_queued_frame_moves_ahead_with_the_model_and_frames_keep_tick_order(
        cam) -> None:
    robot, thread = cam
    first = _first_frame_rendering(robot, thread, 0)
    frames, model = Got(), Got()
    _ask(robot, thread, 2, frames)
    _ask(robot, thread, 4, frames)
    _ask(robot, thread, 3, model, urgent=True, reuse_ticks=1)  # the oldest queued: tick 2
    _render_all(robot, thread)
    assert robot.rendered == [0, 2, 4] and thread.renders == 3
    assert model.ticks == [2] and first.ticks + frames.ticks == [0, 2, 4]


def test_a_frame_of_the_tick_a_model_asked_for_costs_no_second_render(cam) -> None:
    robot, thread = cam
    _first_frame_rendering(robot, thread, 0)
    model, frame = Got(), Got()
    _ask(robot, thread, 4, model, urgent=True, reuse_ticks=1)
    _ask(robot, thread, 4, frame)
    _render_all(robot, thread)
    assert robot.rendered == [0, 4] and model.ticks == [4] and frame.ticks == [4]


def test_a_closed_camera_takes_no_more_requests(cam) -> None:
    robot, thread = cam
    robot.gate.set()
    assert thread.close()
    with pytest.raises(RuntimeError, match="camera closed"):
        thread.submit(Got(), tick=0)
