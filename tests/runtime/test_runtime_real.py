"""The runtime under the real-time clock: worker threads, a fixed-rate loop that never
waits for a model, cancellation within one piece, and a hung model."""

from __future__ import annotations

import dataclasses
import threading
import time

import numpy as np

from tests.runtime.conftest import (
    REPLIES,
    SMALL,
    WIDE_DEADLINES,
    WIDE_PACE_TICKS,
    BlockingController,
    DriftExpert,
    PreparingController,
    SlowController,
    assert_a_cancel_stops_the_turn_within_one_piece,
)
from vita_e.fsm import events as ev
from vita_e.fsm.spec import load_spec
from vita_e.robot.scene import make_scene
from vita_e.robot.sim import MujocoRobot
from vita_e.runtime import ModelInstance, Runtime, RuntimeConfig

REAL = RuntimeConfig(clock="real")
# for the tests whose subject is not a deadline (see conftest.spec_with_deadlines)
WIDE = {"config": RuntimeConfig(clock="real", chunk_pace_ticks=WIDE_PACE_TICKS),
        "spec": WIDE_DEADLINES}


def _overlap(a: dict, b: dict) -> float:
    return min(a["end"], b["end"]) - max(a["start"], b["start"])


def _act_then_ask(rt: Runtime, ask_s: float, questions: int = 3) -> None:
    """A task, then questions while it runs (both models busy at once)."""
    rt.say("pick up the can")
    rt.run_for(0.6)
    for _ in range(questions):
        rt.say("what do you see")
        rt.run_for(ask_s)


def test_both_models_infer_at_once_while_the_loop_keeps_its_rate(robot) -> None:
    models = tuple(ModelInstance(SlowController(dict(REPLIES), piece_s=0.006),
                                 DriftExpert(delay_s=0.03)) for _ in range(2))
    with Runtime(models, robot, **WIDE) as rt:
        _act_then_ask(rt, 0.4)
    chunks = [c for c in rt.record.calls if c["kind"] == "chunk"]
    turns = [c for c in rt.record.calls if c["kind"] == "turn" and c["start"] > 0.5]
    assert chunks and turns
    assert {c["model"] for c in chunks} != {t["model"] for t in turns}
    assert any(_overlap(c, t) > 0.01 for c in chunks for t in turns)  # truly concurrent
    ticks = rt.record.ticks[5:]
    late = np.array([s.lateness for s in ticks])
    work = np.array([s.duration for s in ticks])
    assert len(ticks) > 30
    # the loop never waits for a model: a tick's own work stays far below a 30 ms chunk
    # call (bounds generous for a loaded machine; the benchmark measures the real jitter)
    assert np.median(work) < 0.015 and np.percentile(late, 90) < 0.02


def test_a_cancelled_inference_stops_within_one_piece(robot, tmp_path) -> None:
    assert_a_cancel_stops_the_turn_within_one_piece(robot, REAL, tmp_path)


def test_a_hung_model_is_declared_faulty_by_the_deadline_and_nothing_waits_for_it(robot) -> None:
    hung = BlockingController(dict(REPLIES))
    models = (ModelInstance(hung, DriftExpert()),
              ModelInstance(SlowController(dict(REPLIES), piece_s=0.001), DriftExpert()))
    try:
        with Runtime(models, robot, config=REAL) as rt:
            rt.say("hang")
            rt.run_for(0.5)
            faults = [c.item for c in rt.record.commands if isinstance(c.item, ev.FaultRecorded)]
            assert faults and faults[0].model == "I" and "deadline" in faults[0].reason
            assert rt.core.view()["roles"]["II"] == "active"
            rt.say("what do you see")  # the healthy model serves
            rt.run_for(0.5)
            speaks = [c.item for c in rt.record.commands if isinstance(c.item, ev.Speak)]
            assert speaks and speaks[-1].model == "II"
    finally:
        hung.release.set()


def test_a_real_time_run_takes_what_is_loaded_out_of_garbage_collection(robot) -> None:
    import gc

    gc.unfreeze()
    loaded = [[i] for i in range(2_000)]  # tracked containers, standing for the loaded models
    models = tuple(ModelInstance(SlowController(dict(REPLIES), piece_s=0.001),
                                 DriftExpert(delay_s=0.005)) for _ in range(2))
    with Runtime(models, robot, config=REAL) as rt:
        tracked = {id(o) for o in gc.get_objects()}
        rt.run_for(0.1)
        assert gc.get_freeze_count() > 0
        assert not any(id(o) in tracked for o in loaded)  # a full collection skips them
    # closed: the heap is thawed, so the run's own cycles can be collected again
    assert gc.get_freeze_count() == 0
    tracked = {id(o) for o in gc.get_objects()}
    assert all(id(o) in tracked for o in loaded)
    with Runtime(models, robot) as sim:  # the simulated clock leaves the collector alone
        sim.run_for(0.1)
        assert gc.get_freeze_count() == 0


def test_nested_freezes_thaw_when_the_last_loop_ends() -> None:
    import gc

    from vita_e.runtime.clock import freeze_heap, thaw_heap

    gc.unfreeze()
    freeze_heap()
    freeze_heap()  # two loops in one process (a server session and a client, say)
    thaw_heap()
    assert gc.get_freeze_count() > 0  # the other loop still runs
    thaw_heap()
    assert gc.get_freeze_count() == 0
    thaw_heap()  # an extra thaw is harmless
    assert gc.get_freeze_count() == 0


def test_a_real_time_run_tightens_the_gil_switch_interval_and_puts_it_back(robot) -> None:
    import sys

    import pytest

    from vita_e.runtime.clock import restore_switch_interval, set_switch_interval

    before = sys.getswitchinterval()
    models = tuple(ModelInstance(SlowController(dict(REPLIES), piece_s=0.001), DriftExpert())
                   for _ in range(2))
    with Runtime(models, robot, config=REAL) as rt:
        rt.run_for(0.1)
        assert sys.getswitchinterval() == pytest.approx(REAL.switch_interval_s)
        set_switch_interval(0.002)  # a second loop in the process keeps the tighter one
        assert sys.getswitchinterval() == pytest.approx(REAL.switch_interval_s)
        restore_switch_interval()
        assert sys.getswitchinterval() == pytest.approx(REAL.switch_interval_s)
    assert sys.getswitchinterval() == before
    with Runtime(models, robot, config=RuntimeConfig(clock="real",
                                                     switch_interval_s=None)) as rt:
        rt.run_for(0.05)
        assert sys.getswitchinterval() == before  # left alone
    with pytest.raises(ValueError, match="switch_interval_s 0 must be"):
        RuntimeConfig(switch_interval_s=0)
    with pytest.raises(ValueError, match="frame_reuse_ticks -1 must be"):
        RuntimeConfig(frame_reuse_ticks=-1)


class _RenderSpy(MujocoRobot):
    """The real robot, noting which thread renders (a spy for the camera-thread tests)."""

    def __init__(self, *a, fail_after: int | None = None, **kw) -> None:
        super().__init__(*a, **kw)
        self.loop_renders: list[str] = []
        self.snapshot_renders: list[str] = []
        self.render_spans: list[tuple[float, float]] = []  # perf_counter start, end
        self.fail_after = fail_after

    def observe(self, *, render: bool = True):
        if render:
            self.loop_renders.append(threading.current_thread().name)
        return super().observe(render=render)

    def render_snapshot(self, snapshot):
        self.snapshot_renders.append(threading.current_thread().name)
        if self.fail_after is not None and len(self.snapshot_renders) > self.fail_after:
            raise OSError("camera unplugged")
        t0 = time.perf_counter()
        obs = super().render_snapshot(snapshot)
        self.render_spans.append((t0, time.perf_counter()))
        return obs


def test_images_are_rendered_on_the_camera_thread_never_in_the_control_loop() -> None:
    robot = _RenderSpy(make_scene(["can", "toy", "basket"], seed=1), config=SMALL)
    models = tuple(ModelInstance(SlowController(dict(REPLIES), piece_s=0.002),
                                 DriftExpert(delay_s=0.01)) for _ in range(2))
    with Runtime(models, robot, config=RuntimeConfig(clock="real", frame_every=2)) as rt:
        rt.say("pick up the can")
        rt.run_for(0.8)
        rt.say("what do you see")
        rt.run_for(0.6)
    assert robot.loop_renders == []  # warm-up included
    chunks = [c for c in rt.record.calls if c["kind"] == "chunk"]
    turns = [c for c in rt.record.calls if c["kind"] == "turn"]
    assert chunks and len(turns) >= 2  # the workers got their observations
    assert set(robot.snapshot_renders) == {"camera"}
    assert len(rt.frames) == len(rt.record.ticks) // 2  # every frame asked for, close() waits
    assert rt.frames[0].shape == (32, 32, 3)
    robot.close()


def test_a_turn_encodes_its_words_while_the_camera_renders_its_image() -> None:
    robot = _RenderSpy(make_scene(["can", "toy", "basket"], seed=1), config=SMALL)
    ctl = PreparingController(dict(REPLIES), piece_s=0.002, prepare_s=0.06)
    models = (ModelInstance(ctl, DriftExpert()),
              ModelInstance(SlowController(dict(REPLIES)), DriftExpert()))
    with Runtime(models, robot, **WIDE) as rt:
        rt.run_for(0.2)  # the warm-up's frame is too old for the turn: it needs a render
        renders = len(robot.render_spans)
        rt.say("what do you see")
        rt.run_for(0.5)
    assert [text for text, _, _ in ctl.prepared] == ["what do you see"]
    _, p0, p1 = ctl.prepared[0]
    turn_renders = robot.render_spans[renders:]
    assert turn_renders
    r0, r1 = turn_renders[0]
    assert p0 < r0 < p1  # the image was rendered while the words were encoded ...
    (streamed,) = [t for text, t in ctl.streamed if text == "what do you see"]
    assert streamed >= max(p1, r1)  # ... and the reply began once it had both
    speaks = [c.item for c in rt.record.commands if isinstance(c.item, ev.Speak)]
    assert speaks and speaks[0].text.startswith("I can see") and not rt.record.faults
    robot.close()


def test_the_baseline_renders_in_the_loop() -> None:
    robot = _RenderSpy(make_scene(["can"], seed=1), config=SMALL)
    models = tuple(ModelInstance(SlowController(dict(REPLIES), piece_s=0.002), DriftExpert())
                   for _ in range(2))
    with Runtime(models, robot, config=RuntimeConfig(clock="real",
                                                     render_off_loop=False)) as rt:
        rt.say("what do you see")
        rt.run_for(0.5)
    assert robot.snapshot_renders == [] and threading.main_thread().name in robot.loop_renders
    assert [c for c in rt.record.calls if c["kind"] == "turn"]
    robot.close()


def test_a_failing_camera_is_a_fault_of_the_model_that_looked_and_the_arm_stops() -> None:
    robot = _RenderSpy(make_scene(["can", "toy", "basket"], seed=1), config=SMALL,
                       fail_after=1)  # the warm-up's image, then nothing
    models = tuple(ModelInstance(SlowController(dict(REPLIES), piece_s=0.002),
                                 DriftExpert(delay_s=0.01)) for _ in range(2))
    with Runtime(models, robot, config=REAL) as rt:
        rt.say("pick up the can")
        rt.run_for(1.0)
    faults = [c.item for c in rt.record.commands if isinstance(c.item, ev.FaultRecorded)]
    assert faults and all("camera unplugged" in f.reason for f in faults)
    assert not any(s.moving for s in rt.record.ticks)  # no chunk ever ran
    assert robot.is_stopped()
    robot.close()


class _AgeNotingRuntime(Runtime):
    """The runtime, noting for each observation a worker got the robot's tick when it
    asked and the frame's own tick (a spy for the frame-reuse test)."""

    def __init__(self, *a, **kw) -> None:
        self.ages: list[tuple[int, int]] = []
        super().__init__(*a, **kw)

    def _ask_observation(self):
        asked = self.robot.observe(render=False).tick
        wait = super()._ask_observation()

        def noting_wait():
            obs = wait()
            self.ages.append((asked, obs.tick))
            return obs

        return noting_wait


def test_a_frame_handed_to_a_worker_is_at_most_the_allowed_ticks_old() -> None:
    for reuse in (0, 1):
        robot = _RenderSpy(make_scene(["can", "toy", "basket"], seed=1), config=SMALL)
        models = tuple(ModelInstance(SlowController(dict(REPLIES), piece_s=0.002),
                                     DriftExpert(delay_s=0.01)) for _ in range(2))
        cfg = RuntimeConfig(clock="real", frame_reuse_ticks=reuse)
        with _AgeNotingRuntime(models, robot, config=cfg) as rt:
            _act_then_ask(rt, 0.3)
        assert len(rt.ages) >= 8
        # a frame is never older than ``reuse`` ticks when it is handed over, nor from the
        # future (a render may finish a tick after it was asked for)
        assert all(asked - reuse <= tick <= asked + 1 for asked, tick in rt.ages), rt.ages
        robot.close()


def test_the_newest_frame_is_handed_over_only_while_it_is_a_tick_old() -> None:
    robot = _RenderSpy(make_scene(["can"], seed=1), config=SMALL)
    models = tuple(ModelInstance(SlowController(dict(REPLIES)), DriftExpert()) for _ in range(2))
    with Runtime(models, robot, config=REAL) as rt:
        rt.run_for(0.1)  # robot tick 2
        got: list = []

        def ask() -> None:
            got.append(rt._ask_observation()())

        for frame_tick, reused in ((2, True), (1, True), (0, False)):
            frame = dataclasses.replace(robot.observe(render=False), tick=frame_tick)
            rt._camera.latest = frame
            renders = len(robot.snapshot_renders)
            th = threading.Thread(target=ask)
            th.start()
            while not rt._obs_requests:
                time.sleep(0.001)
            rt._serve_observations()
            th.join(5.0)
            assert (got[-1] is frame) == reused
            assert len(robot.snapshot_renders) == renders + (not reused)
            assert got[-1].tick == (frame_tick if reused else 2)
    robot.close()


def test_slow_chunk_calls_observe_earlier_instead_of_missing_the_chunk_deadline(robot) -> None:
    """A chunk call of ~100 ms: with the fixed one-tick wait before it observes, it
    arrives after the chunk's slow bound (4 ticks) and is reported slow, chunk after
    chunk; the real clock's default wait shrinks to fit and is rarely late. The deadline
    (6 ticks, where the model would be declared hung) leaves what a loaded machine's
    stalls need: the subject is the wait, not the deadline."""
    outcome = {}
    spec = load_spec().with_deadlines(chunk=6)
    for pace in (1, None):
        models = tuple(ModelInstance(SlowController(dict(REPLIES), piece_s=0.001),
                                     DriftExpert(delay_s=0.1)) for _ in range(2))
        with Runtime(models, robot, spec=spec,
                     config=RuntimeConfig(clock="real", chunk_pace_ticks=pace)) as rt:
            rt.say("pick up the can")
            rt.run_for(2.0)
            waits = [rt.chunk_wait(m) for m in ("I", "II")]
        slow = [w for w in rt.record.slow if w["what"] == "chunk"]
        executed = [c for c in rt.record.commands if isinstance(c.item, ev.ExecuteChunk)]
        outcome[pace] = (slow, executed, waits, rt.record.faults)
    slow_fixed, executed_fixed, _, _ = outcome[1]
    assert len(slow_fixed) >= len(executed_fixed) // 2, "the fixed wait was expected to run late"
    slow, executed, waits, faults = outcome[None]
    assert not faults and len(executed) >= 8
    assert len(slow) < len(slow_fixed)
    assert min(waits) < 0.5 * rt.period  # it observes well before the fixed tick


class _LateController(SlowController):
    """Test double: a scripted controller whose every turn starts answering after ``delay_s``."""

    def __init__(self, replies, delay_s: float) -> None:
        super().__init__(replies, piece_s=0.001)
        self.delay_s = delay_s

    def stream(self, inp):
        if inp.text:
            time.sleep(self.delay_s)
        yield from super().stream(inp)


def test_a_slow_decision_is_warned_about_and_waited_for_a_hung_one_is_a_fault(robot) -> None:
    """A controller 250 ms late (5+ ticks): past the slow bound (4 ticks) it is warned
    about; with a 12-tick deadline the answer is still taken, with the spec's own 4-tick
    deadline the model is declared hung and the utterance failed."""
    verdicts = {}
    for name, spec in (("wide", WIDE_DEADLINES), ("tight", load_spec())):
        models = tuple(ModelInstance(_LateController(dict(REPLIES), delay_s=0.25),
                                     DriftExpert(delay_s=0.01)) for _ in range(2))
        with Runtime(models, robot, spec=spec, **{"config": WIDE["config"]}) as rt:
            uid = rt.say("what do you see")
            rt.run_for(1.2)
        decided = rt.record.decided(uid)
        verdicts[name] = (decided.outcome if decided else None,
                          [w["what"] for w in rt.record.slow],
                          [f["reason"] for f in rt.record.faults], rt.record.deadlines)
    outcome, slow, faults, deadlines = verdicts["wide"]
    assert outcome == "answered" and slow == ["decision"] and faults == []
    assert deadlines["decision_deadline_ticks"] == 12 and deadlines["decision_slow_ticks"] == 4
    outcome, slow, faults, _ = verdicts["tight"]
    assert outcome == "failed" and slow == ["decision"] and faults == ["decision deadline"]


def test_the_real_clock_deploys_the_widest_verified_deadlines_and_the_simulated_its_own(robot) -> None:
    spec = load_spec()
    span = spec.deployment
    models = tuple(ModelInstance(SlowController(dict(REPLIES)), DriftExpert()) for _ in range(2))
    with Runtime(models, robot, config=REAL) as real:
        pass
    with Runtime(models, robot) as sim:
        pass
    assert real.spec.timing.decision_deadline_ticks == span.decision_deadline_ticks.max
    assert real.spec.timing.chunk_deadline_ticks == span.chunk_deadline_ticks.max
    assert sim.spec.timing == spec.timing
    # the invariant bounds written in terms of the deadlines moved with them
    bounds = {inv.id: inv.within_ticks for inv in real.spec.invariants}
    assert bounds["input_decided"] == span.decision_deadline_ticks.max
    assert bounds["never_without_a_plan"] == span.chunk_deadline_ticks.max - 1
