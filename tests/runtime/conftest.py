"""Runtime test doubles (named as such) and a small-camera robot.

The models are scripted (the runtime is under test, not the models); the robot
is the real MuJoCo simulation.
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable, Iterator

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from vita_e.fsm.spec import Spec, load_spec_data, spec_from_data  # noqa: E402
from vita_e.policy.protocols import ControllerInput  # noqa: E402
from vita_e.policy.scripted import ScriptedController  # noqa: E402
from vita_e.robot.scene import CameraConfig, make_scene  # noqa: E402
from vita_e.robot.sim import MujocoRobot, RobotConfig  # noqa: E402
from vita_e.runtime import ModelInstance  # noqa: E402

SMALL = RobotConfig(cameras=CameraConfig(front_size=(32, 32)))



def spec_with_deadlines(ticks: int) -> Spec:
    """The shipped spec with both deadlines (decision and chunk) at ``ticks``, its
    deployment range widened to admit them: a test's own spec, not one that ships.

    For real-clock tests whose subject is not a deadline: with the spec's 4 ticks (200 ms)
    a chunk call leaves about 1.5 ticks free, and one stall of a loaded machine (a
    descheduled child process, a slow software render) is then a deadline fault that
    fails a test about something else. A model that never answers is still a fault.
    The invariant bounds written in terms of the deadlines follow them (the monitor
    judges every run)."""
    data, source = load_spec_data()
    for key in ("decision_deadline_ticks", "chunk_deadline_ticks"):
        data["timing"][key] = ticks
        data["deployment"][key]["max"] = max(ticks, data["deployment"][key]["max"])
    return spec_from_data(data, source)


# deadlines of 12 ticks (600 ms), and the chunk pace of the shipped spec's default
# (slow bound - 3 = 1 tick) given as a number, so that chunks come as often as they do there
WIDE_DEADLINES = spec_with_deadlines(12)
WIDE_PACE_TICKS = 1

REPLIES = {
    "what do you see": "[RES] I can see a can, a toy and a basket on the table today.",
    "pick up the can": "[ACT] Okay, I will pick up the can. [INST] pick up the can",
    "put the toy in the basket": "[ACT] Okay. [INST] put the toy in the basket",
    "stop": "[HALT] Stopping now.",
    "noise": "[IGN]",
    "what are you doing": "[RES] I am picking up the can.",
}


class DriftExpert:
    """Test double: a chunk that moves joint 1 steadily away from the current state."""

    chunk_size = 16

    def __init__(self, speed: float = 0.01, delay_s: float = 0.0) -> None:
        self.speed = speed
        self.delay_s = delay_s  # wall time per chunk (real-clock tests)
        self.calls = 0

    def act(self, condition: object, state: np.ndarray,
            should_stop: Callable[[], bool] | None = None) -> np.ndarray | None:
        self.calls += 1
        if self.delay_s:
            time.sleep(self.delay_s)
        if should_stop is not None and should_stop():
            return None
        base = np.concatenate([np.asarray(state, np.float32)[:7], [1.0]]).astype(np.float32)
        out = np.repeat(base[None], self.chunk_size, axis=0)
        out[:, 1] += self.speed * np.arange(1, self.chunk_size + 1)
        return out


class SlowController(ScriptedController):
    """Test double: a scripted controller that takes ``piece_s`` wall seconds per piece."""

    def __init__(self, replies, piece_s: float = 0.02, **kw) -> None:
        super().__init__(replies, **kw)
        self.piece_s = piece_s
        self.pieces_out: dict[str, int] = {}

    def stream(self, inp: ControllerInput) -> Iterator[str]:
        for piece in super().stream(inp):
            time.sleep(self.piece_s)
            self.pieces_out[inp.text] = self.pieces_out.get(inp.text, 0) + 1
            yield piece


class PreparingController(SlowController):
    """Test double: a controller with ``prepare(text)`` (as the torch controller has) that
    takes ``prepare_s`` and notes what it was given, where and when (``time.perf_counter``)
    - in ``prepared`` and, for a model in a worker process, in ``note_file``."""

    def __init__(self, replies, prepare_s: float = 0.15, note_file: str | None = None,
                 **kw) -> None:
        super().__init__(replies, **kw)
        self.prepare_s = prepare_s
        self.note_file = note_file
        self.prepared: list[tuple[str, float, float]] = []
        self.streamed: list[tuple[str, float]] = []

    def prepare(self, text: str) -> None:
        t0 = time.perf_counter()
        time.sleep(self.prepare_s)
        self.prepared.append((text, t0, time.perf_counter()))
        if self.note_file is not None:
            with open(self.note_file, "a", encoding="utf-8") as f:
                f.write(f"{os.getpid()} {text}\n")

    def stream(self, inp: ControllerInput) -> Iterator[str]:
        self.streamed.append((inp.text, time.perf_counter()))
        yield from super().stream(inp)


class RaisingController(ScriptedController):
    """Test double: raises on the text ``boom`` (a crashing model)."""

    def stream(self, inp: ControllerInput) -> Iterator[str]:
        if inp.text == "boom":
            raise RuntimeError("model crashed")
        yield from super().stream(inp)


class BlockingController(ScriptedController):
    """Test double: hangs on ``hang`` until released (a model stuck past its deadline)."""

    def __init__(self, replies, **kw) -> None:
        super().__init__(replies, **kw)
        self.release = threading.Event()

    def stream(self, inp: ControllerInput) -> Iterator[str]:
        if inp.text == "hang":
            self.release.wait(5.0)
        yield from super().stream(inp)


def scripted_models(controller_cls=ScriptedController, expert_cls=DriftExpert, **kw
                    ) -> tuple[ModelInstance, ModelInstance]:
    return tuple(ModelInstance(controller_cls(dict(REPLIES), **kw), expert_cls())  # type: ignore[return-value]
                 for _ in range(2))


@pytest.fixture
def robot() -> MujocoRobot:
    r = MujocoRobot(make_scene(["can", "toy", "basket"], seed=1), config=SMALL)
    yield r
    r.close()


class StampingController(SlowController):
    """Test double for a model in a worker process: appends the wall time
    (``time.perf_counter``, one clock for every process on the machine) of each piece it
    yields to ``stamp_file``, so the parent can see when the child computed."""

    def __init__(self, replies, stamp_file: str, **kw) -> None:
        super().__init__(replies, **kw)
        self.stamp_file = stamp_file

    def stream(self, inp: ControllerInput) -> Iterator[str]:
        for piece in super().stream(inp):
            with open(self.stamp_file, "a", encoding="utf-8") as f:
                f.write(f"{os.getpid()} {time.perf_counter()!r} {inp.text}\n")
            yield piece


class SleepingController(ScriptedController):
    """Test double: on ``hang`` sleeps ``hang_s`` (a model stuck past its deadline that
    nothing can release; a process worker's child is killed at close)."""

    def __init__(self, replies, hang_s: float = 30.0, **kw) -> None:
        super().__init__(replies, **kw)
        self.hang_s = hang_s

    def stream(self, inp: ControllerInput) -> Iterator[str]:
        if inp.text == "hang":
            time.sleep(self.hang_s)
        yield from super().stream(inp)


class UnloadableController(ScriptedController):
    """Test double: pickles, but fails to load in a worker process (a model whose
    checkpoint is missing on the other side)."""

    def __setstate__(self, state: dict) -> None:
        raise RuntimeError("checkpoint not found")


class SeedNotingExpert(DriftExpert):
    """Test double: a drifting expert with a noise generator (``generator``, the
    attribute a scenario session seeds per trial) that appends the generator's seed to
    ``seed_file`` on every chunk, so the parent can see what a worker process used."""

    def __init__(self, seed_file: str, **kw) -> None:
        import torch

        super().__init__(**kw)
        self.seed_file = seed_file
        self.generator = torch.Generator()

    def act(self, condition: object, state: np.ndarray,
            should_stop: Callable[[], bool] | None = None) -> np.ndarray | None:
        with open(self.seed_file, "a", encoding="utf-8") as f:
            f.write(f"{self.generator.initial_seed()}\n")
        return super().act(condition, state, should_stop)


def assert_a_cancel_stops_the_turn_within_one_piece(robot: MujocoRobot, config, tmp_path) -> None:
    """An e-stop while model I streams a turn (30 ms a piece): at most one piece is
    computed after the cancel lands (the next tick), and the reply does not run to its
    end. The pieces are timed where they are computed (a thread here, or a child)."""
    from vita_e.fsm import events as ev
    from vita_e.runtime import Runtime

    stamp = tmp_path / "pieces.txt"
    models = (ModelInstance(StampingController(dict(REPLIES), str(stamp), piece_s=0.03),
                            DriftExpert()),
              ModelInstance(SlowController(dict(REPLIES)), DriftExpert()))
    with Runtime(models, robot, config=config) as rt:
        rt.say("pick up the can")  # [ACT] is decided only once [INST] is complete
        rt.run_for(0.1)
        t_cancel = time.perf_counter()
        rt.press_estop()
        rt.run_for(0.5)
    assert any(isinstance(c.item, ev.CancelInference) for c in rt.record.commands)
    rows = [line.split(" ", 2) for line in stamp.read_text().splitlines()]
    stamps = [float(t) for _, t, text in rows if text == "pick up the can"]
    after = [t for t in stamps if t > t_cancel + rt.period]  # the cancel lands at the next tick
    assert len(after) <= 1, f"{len(after)} pieces after the cancel"
    assert 0 < len(stamps) < 13  # the reply has 13 pieces; it did not run to the end
