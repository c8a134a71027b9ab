"""The runtime: the sans-IO core driven by two model workers, the robot and the speech
channel, at a fixed control rate, under a simulated or a real-time clock.

One loop, both clocks. Each tick (period ``1 / control_hz``):

1. events that arrived since the last tick (worker output, robot reports, speech
   ends, user input) go to the core, then ``Tick``; the commands it returns are
   carried out at once -- a ``Halt`` reaches the robot before this tick's action;
2. (simulated clock) model calls due by now start: they see the robot as it is;
3. the robot executes one action from the chunk buffer (never waiting for a model);
4. what the robot did becomes events for the next tick.

Every step is written to the JSON-lines trace (``vita-e trace check`` reads it)
and judged by the spec's monitors; a violation stops the robot (category 1) and
is reported as a robot fault to the core.
"""

from __future__ import annotations

import bisect
import collections
import concurrent.futures
import contextlib
import functools
import heapq
import itertools
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any, Literal, Protocol

import numpy as np

from vita_e.fsm import events as ev
from vita_e.fsm.core import Core
from vita_e.fsm.monitors import Monitor
from vita_e.fsm.spec import Spec
from vita_e.fsm.trace import TraceWriter
from vita_e.hearing.stop_detector import StopDetector, StopVerdict
from vita_e.robot.protocol import Observation, Robot, SnapshotCamera
from vita_e.runtime.camera import CameraThread
from vita_e.runtime.clock import (
    Clock,
    RealClock,
    SimClock,
    freeze_heap,
    restore_switch_interval,
    set_switch_interval,
    thaw_heap,
)
from vita_e.runtime.deployment import deployed_spec
from vita_e.runtime.latency import LatencyModel
from vita_e.runtime.process_worker import ModelProcess, ProcessWorker, start_processes
from vita_e.runtime.record import RunRecord, Stamped, TickSample, UserInput
from vita_e.runtime.robot_driver import DriverTick, RobotDriver, chunk_problem
from vita_e.runtime.speech import SpeechChannel
from vita_e.runtime.workers import (
    ChunkResult,
    Job,
    ModelInstance,
    ThreadWorker,
    run_chunk,
    run_turn,
    warm_up,
)

Mode = Literal["dual", "sequential", "chunk_halt"]
MODES: tuple[str, ...] = ("dual", "sequential", "chunk_halt")


@dataclass(frozen=True)
class RuntimeConfig:
    """How a run is driven. ``mode`` picks ours or a baseline (benchmarks/)."""

    clock: Literal["sim", "real"] = "sim"
    mode: Mode = "dual"
    latency: LatencyModel = LatencyModel()
    # ticks a chunk request waits before it observes, so that a chunk runs for about
    # pace + 2 ticks; the call should still arrive within the spec's chunk slow bound
    # (default: slow bound - 3, which leaves one full tick for the call; under the real
    # clock the default waits less when the model's recent chunk calls were slow, see
    # Runtime.chunk_wait; a number given here is kept as it is)
    chunk_pace_ticks: int | None = None
    frame_every: int = 0  # keep a camera frame every N ticks for the video (0: none)
    late_outputs: bool = False  # fault injection: cancelled calls still deliver (dropped by epoch)
    ensemble: int = 3  # blend each tick's action over this many recent chunks (1: newest only)
    # consecutive progress checks that must say [END] before the task counts as done
    # (one look at a frame where the toy is still held over the basket is not enough)
    end_confirmations: int = 4
    # real clock: render camera images on a thread of their own when the robot can
    # snapshot its state (SnapshotCamera); False renders them in the control loop, as
    # before (the baseline of benchmarks/realtime_runtime.py)
    render_off_loop: bool = True
    # real clock: the interpreter's GIL switch interval while the loop runs (CPython's
    # default is 5 ms, the longest the loop can wait each time it takes the GIL back
    # from a model thread; see clock.set_switch_interval); None leaves it alone
    switch_interval_s: float | None = 0.001
    # real clock, camera thread: a worker may get the newest frame if it is at most this
    # many ticks old, as from a camera's frame buffer, instead of waiting for a render
    # (0: always a new one). A chunk's time alignment uses the frame's own tick.
    frame_reuse_ticks: int = 1
    # real clock: each model instance computes on a thread of this process, or in a
    # process of its own (its own interpreter and GIL: see runtime.process_worker)
    workers: Literal["thread", "process"] = "thread"
    # the model-free stop path (vita_e/hearing): every utterance is matched against the stop
    # vocabulary as it arrives, beside the controllers; a match is the spec's stop_heard event.
    # "words" leaves out the embedding; "off" leaves stopping to the controllers' [HALT] alone.
    # The sequential baseline never has it (benchmarks compare against the paper's baseline).
    stop_detector: Literal["words+meaning", "words", "off"] = "words+meaning"
    stop_phrases: tuple[str, ...] = ()  # stop vocabulary files added to the shipped one

    def __post_init__(self) -> None:
        if self.clock not in ("sim", "real"):
            raise ValueError(f"clock {self.clock!r} must be 'sim' or 'real'")
        if self.mode not in MODES:
            raise ValueError(f"mode {self.mode!r} must be one of {', '.join(MODES)}")
        if self.frame_reuse_ticks < 0:
            raise ValueError(f"frame_reuse_ticks {self.frame_reuse_ticks} must be >= 0")
        if self.workers not in ("thread", "process"):
            raise ValueError(f"workers {self.workers!r} must be 'thread' or 'process'")
        if self.workers == "process" and self.clock != "real":
            raise ValueError("workers 'process' needs clock 'real' (the simulated clock runs "
                             "the models inline)")
        if self.stop_detector not in ("words+meaning", "words", "off"):
            raise ValueError(f"stop_detector {self.stop_detector!r} must be 'words+meaning', 'words' or 'off'")
        if self.switch_interval_s is not None and not 0 < self.switch_interval_s <= 0.1:
            raise ValueError(f"switch_interval_s {self.switch_interval_s!r} must be in (0, 0.1] s")


def _stop_detector(config: RuntimeConfig) -> StopDetector | None:
    if config.stop_detector == "off" or config.mode == "sequential":
        return None
    return _shared_stop_detector(config.stop_phrases, config.stop_detector)


@functools.lru_cache(maxsize=8)
def _shared_stop_detector(files: tuple[str, ...], mode: str) -> StopDetector:
    """One detector per vocabulary and mode in a process: it holds nothing of a run, and every
    runtime (a scenario trial, a server session) would otherwise read its files and embed its
    examples again. The files are read once, when the first runtime that names them starts."""
    return StopDetector.from_files(files, embedder="minilm" if mode == "words+meaning" else None)


class RobotLink(Protocol):
    """How the runtime reaches the robot's chunk buffer: :class:`RobotDriver` when the
    robot is in this process, a network link when it is a remote client
    (:mod:`vita_e.server.link`)."""

    @property
    def buffer(self) -> object | None:
        """The chunk being executed (None: the robot has no plan)."""
        ...

    def start_task(self, instruction: str, model: str | None = None,
                   epoch: int | None = None) -> None:
        """A new action loop ``(model, epoch)``; only its chunks may run from now on."""
        ...

    def execute(self, model: str, epoch: int, index: int, actions: np.ndarray,
                obs_tick: int) -> None:
        """Run this chunk, computed from the observation of robot tick ``obs_tick``."""
        ...

    def halt(self, category: int, reason: str, immediate: bool = False) -> bool: ...

    def retract(self, retraction: int) -> bool: ...

    def cancel_loop(self, model: str, epoch: int) -> None: ...

    def step(self) -> DriverTick: ...


CommandHook = Any  # Callable[[ev.Command, Runtime], None]


class Runtime:
    """Two model instances behind one core, a robot and a speech channel.

    >>> rt = Runtime((ModelInstance(ctrl_a, expert_a), ModelInstance(ctrl_b, expert_b)), robot)
    >>> rt.say("pick up the can"); rt.run_for(10.0); rt.close()
    """

    def __init__(self, models: Sequence[ModelInstance], robot: Robot, *,
                 config: RuntimeConfig | None = None, spec: Spec | None = None,
                 trace: str | Path | IO[str] | None = None, link: RobotLink | None = None,
                 on_command: CommandHook | None = None,
                 processes: Mapping[str, ModelProcess] | None = None) -> None:
        """``link``: how chunks and stops reach the robot (default: a :class:`RobotDriver`
        on ``robot`` in this process). ``on_command(command, runtime)`` is called after each
        command the core gives has been carried out (the server forwards speech with it).
        ``processes``: with ``workers="process"``, children already running the two
        instances (``{"I": ..., "II": ...}`` from :func:`start_processes`), used and left
        running (the caller stops them); by default the runtime starts its own."""
        if len(models) != 2:
            raise ValueError(f"the runtime needs two model instances (I and II), got {len(models)}")
        self.config = config or RuntimeConfig()
        self.spec = spec or deployed_spec(self.config.clock)
        self.core = Core(self.spec)
        self.monitor = Monitor(self.spec)
        self.robot = robot
        self.driver: RobotLink = link if link is not None else RobotDriver(
            robot, "between_chunks" if self.config.mode == "chunk_halt" else "immediate",
            ensemble=self.config.ensemble)
        self._on_command = on_command
        self.instances = {"I": models[0], "II": models[1]}
        timing = self.spec.timing
        self.period = 1.0 / timing.control_hz
        self.pace = (self.config.chunk_pace_ticks if self.config.chunk_pace_ticks is not None
                     else max(0, timing.chunk_slow_ticks - 3))
        self.speech = SpeechChannel(timing.speech_words_per_second)
        self.stops = _stop_detector(self.config)
        # real clock: the stop detector's embedding runs here, off the caller's thread
        self._meaning = concurrent.futures.ThreadPoolExecutor(1, thread_name_prefix="stop-meaning")
        self.record = RunRecord(self.period)
        self.record.deadlines = {key: getattr(timing, key) for key in (
            "decision_slow_ticks", "decision_deadline_ticks", "chunk_slow_ticks", "chunk_deadline_ticks")}
        self.record.speech = self.speech.segments
        self._camera = CameraThread(robot) if (
            self.config.clock == "real" and self.config.render_off_loop
            and isinstance(robot, SnapshotCamera)) else None
        self._processes: dict[str, ModelProcess] = dict(processes or {})
        self._own_processes = not self._processes
        if self._processes and (self.config.workers != "process"
                                or set(self._processes) != {"I", "II"}):
            raise ValueError("processes: give both ('I' and 'II'), with workers 'process'")
        if self.config.clock == "real":
            self._warm_up()
        self.clock: Clock = RealClock() if self.config.clock == "real" else SimClock()
        if isinstance(self.clock, RealClock):
            self.record.clock_origin = self.clock.origin
        self.tick = 0
        self.frames: list[np.ndarray] = []  # the video, in tick order
        self._frame_ticks: list[int] = []  # the robot tick of each frame
        self._uid = itertools.count(1)
        self._labels = itertools.count(1)
        self._seq = itertools.count()
        self._heap: list[tuple[float, int, str, Any]] = []  # sim: (time, seq, kind, payload)
        self._inbox: list[tuple[float, ev.Event]] = []  # real: posted by worker threads
        self._inbox_lock = threading.Lock()
        self._held: list[ev.Utterance] = []  # sequential baseline: input waits for idle
        self._jobs: dict[tuple[str, str, int], Job] = {}
        self._busy = {"I": 0.0, "II": 0.0}
        # real clock: per model, the recent chunk calls' spans from the time they could
        # observe to their result (appended by the worker threads; see chunk_wait)
        self._chunk_spans: dict[str, collections.deque[float]] = {
            m: collections.deque(maxlen=self.CHUNK_SPANS) for m in ("I", "II")}
        self._chunks: dict[tuple[str, int, int], ChunkResult] = {}
        self._loops: dict[tuple[str, int], str] = {}
        # scene memory: per action loop, the image its task was accepted on (see
        # ControllerInput.reference); the newest loop's also goes to turns said meanwhile
        self._references: dict[int, np.ndarray] = {}
        self._acting_reference: tuple[str, np.ndarray] | None = None
        self._monitors: dict[int, Any] = {}
        self._end_votes: dict[tuple[str, int], int] = {}
        self._violated: set[str] = set()
        self._obs_requests: list[tuple[threading.Event, list[Observation]]] = []
        self._obs_lock = threading.Lock()
        self._obs_wanted = threading.Event()
        self._closed = False
        self._own_trace = None
        if isinstance(trace, (str, Path)):
            Path(trace).parent.mkdir(parents=True, exist_ok=True)
            # line-buffered: each step is on disk as it is written, so a process that is
            # killed leaves a trace that ends at its last whole step
            self._own_trace = open(trace, "w", encoding="utf-8", buffering=1)  # noqa: SIM115 - closed in close()
            trace = self._own_trace
        self._trace = TraceWriter(trace, self.spec) if trace is not None else None
        self._workers: dict[str, ThreadWorker | ProcessWorker] = {}
        if self.clock.realtime:
            args = (self._post_threadsafe, self._ask_observation, self.clock.wait_until,
                    self._chunk_done_threadsafe)
            for name, inst in self.instances.items():
                if self._processes:
                    self._workers[name] = ProcessWorker(
                        name, self._processes[name], *args, now=self.clock.now,
                        on_call=self._call, own=self._own_processes)
                else:
                    self._workers[name] = ThreadWorker(name, inst, *args, now=self.clock.now,
                                                       on_call=self._call)

    def _warm_up(self) -> None:
        """Real time: the first render (GL context) and the first model call (lazy
        initialisation) take a few hundred ms; pay that before the clock starts."""
        # the camera thread makes its own GL context on its first render
        obs = self._observe_by_camera(30.0) if self._camera is not None else self._render()
        if self.config.workers == "process" and not self._processes:  # both at once
            try:
                self._processes = start_processes(self.instances, warm_obs=obs)
            except BaseException:
                if self._camera is not None:
                    self._camera.close()
                raise
        if not self._processes:  # children warm up their own copies
            for inst in self.instances.values():
                warm_up(inst, obs)
        if self.stops is not None:  # its embedding loads on the first utterance without a stop word
            self.stops.detect("what a nice day")
        freeze_heap()  # no full garbage collection stalls the loop; close() thaws it
        if self.config.switch_interval_s is not None:  # close() restores it
            set_switch_interval(self.config.switch_interval_s)

    # ---- user input ----------------------------------------------------------------
    def say(self, text: str, label: str | None = None) -> int:
        """The user finished saying ``text`` now; returns its uid."""
        uid = next(self._uid)
        label = label or f"u{next(self._labels)}"
        self.record.inputs.append(UserInput(label, self.now, self.tick, "utterance", uid, text))
        utt = ev.Utterance(uid, text)
        if self.config.mode == "sequential" and self._busy_for_sequential():
            self._held.append(utt)
        else:
            self._deliver(utt)
        if self.stops is not None:  # never waits for a controller
            verdict = self.stops.detect_words(text)  # at once: it follows its utterance
            if verdict.undecided and self.clock.realtime:
                # the embedding takes tens of ms: off the caller's thread (the server's event loop,
                # the loop's own), so a detection by meaning may come a tick after its utterance
                self._meaning.submit(self._stop_by_meaning, uid, text, label)
            else:
                self._stop_heard(uid, label, self.stops.by_meaning(text) if verdict.undecided else verdict)
        return uid

    def _stop_by_meaning(self, uid: int, text: str, label: str) -> None:
        try:
            verdict = self.stops.by_meaning(text)  # type: ignore[union-attr]
        except Exception as exc:  # the words already had their say; a broken embedding must be seen
            self.record.notes.append((self.clock.now(), f"stop detector (meaning) failed: {exc!r}"))
            return
        self._stop_heard(uid, label, verdict)  # one thread: detections by meaning come in order

    def _stop_heard(self, uid: int, label: str, verdict: StopVerdict) -> None:
        if verdict.stop:
            self.record.inputs.append(UserInput(f"{label}/stop-heard", self.now, self.tick, "stop_heard",
                                                uid, f"{verdict.phrase} ({verdict.how})"))
            self._deliver(ev.StopHeard(uid, verdict.phrase))

    def press_estop(self, label: str | None = None) -> None:
        """The e-stop input: no model is involved. The stop is commanded at the next tick."""
        self.record.inputs.append(UserInput(label or "estop", self.now, self.tick, "estop"))
        self._deliver(ev.EStop())

    def report_fault(self, reason: str, label: str | None = None) -> None:
        """The robot, or the link to it, failed (a dropped client, a silent robot): the core
        stops the robot as the spec says, and the fault is recorded with ``reason``. With a
        ``label`` (a scenario's fault step) it is also one of the session's inputs."""
        if label is not None:
            self.record.inputs.append(UserInput(label, self.now, self.tick, "fault", text=reason))
        self._deliver(ev.Fault(None, reason))

    def reset_estop(self, label: str | None = None) -> None:
        self.record.inputs.append(UserInput(label or "estop_reset", self.now, self.tick,
                                            "estop_reset"))
        self._deliver(ev.EStopReset())

    # ---- running -------------------------------------------------------------------
    @property
    def now(self) -> float:
        """The time of the tick about to run (s since start)."""
        return self.tick * self.period

    def run_for(self, seconds: float) -> None:
        end = self.tick + round(seconds / self.period)
        while self.tick < end:
            self.step()

    def step(self) -> None:
        """One control tick."""
        t = self.now
        start = self._wait_for_tick(t) if self.clock.realtime else self.clock.wait_until(t)
        lateness = start - t if self.clock.realtime else 0.0
        wall0, cpu0 = time.perf_counter(), time.thread_time()
        for at, e in self._due_events(t):
            self._handle(e, at)
        if self._held and not self._busy_for_sequential():
            self._handle(self._held.pop(0), t)
        self._handle(ev.Tick())
        if not self.clock.realtime:
            self._start_due_jobs(t)
        drv = self.driver.step()
        t_end = t + self.period
        if drv.deferred_stop is not None:
            self.record.robot_stops.append((t_end, drv.deferred_stop))
        for e in drv.events:  # a robot Fault is recorded by the core (FaultRecorded)
            self._deliver(e, t_end - 1e-6)
        for note in drv.notes:
            self.record.notes.append((t, note))
        for seg in self.speech.poll(t_end):
            self._deliver(ev.SpeechFinished(seg.stream), seg.planned_end)
        self._judge_tasks(t_end)
        if self.clock.realtime:
            self._serve_observations()
        if self.config.frame_every and self.tick % self.config.frame_every == 0:
            self._keep_frame(t)
        speed = float(np.max(np.abs(self.robot.observe(render=False).velocity)))
        self.record.ticks.append(TickSample(self.tick, t, drv.moved, drv.stopped, speed, drv.mode,
                                            lateness, time.perf_counter() - wall0,
                                            time.thread_time() - cpu0))
        self.tick += 1

    def close(self) -> None:
        """Stop the workers (they finish their current piece or denoising step)."""
        if self._closed:
            return
        self._closed = True
        self._meaning.shutdown(wait=False, cancel_futures=True)
        for job in self._jobs.values():
            job.cancelled.set()
        for w in self._workers.values():
            w.close()
        for w in self._workers.values():
            w.join(2.0)
        with self._obs_lock:
            for done, _ in self._obs_requests:
                done.set()
        if self._camera is not None:  # the frames asked for are rendered first
            self._camera.close()
        if self._own_trace is not None:
            self._own_trace.close()
        if self.clock.realtime:  # _warm_up froze the heap (close runs once: _closed)
            thaw_heap()
            if self.config.switch_interval_s is not None:
                restore_switch_interval()

    def __enter__(self) -> Runtime:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ---- the core -----------------------------------------------------------------
    def _handle(self, event: ev.Event, arrived: float | None = None) -> None:
        self.record.events.append(Stamped(self.now, self.tick, event, arrived))
        commands = self.core.handle(event)
        view = self.core.view()
        if self._trace is not None:
            self._trace.write(event, commands, view)
        violations = self.monitor.step(event, commands, view)
        for c in commands:
            self.record.commands.append(Stamped(self.now, self.tick, c))
            self._dispatch(c)
            if self._on_command is not None:
                self._on_command(c, self)
        for v in violations:
            self.record.violations.append({"t": round(self.now, 4), "invariant": v.invariant,
                                           "detail": v.detail})
            if v.invariant not in self._violated:
                self._violated.add(v.invariant)
                self.driver.halt(1, "monitor", immediate=True)
                self.record.robot_stops.append((self.now, 1))
                self._deliver(ev.Fault(None, f"monitor violation: {v.invariant}"))

    def _dispatch(self, c: ev.Command) -> None:
        now = self.now
        if isinstance(c, ev.StartInference):
            ref = self._acting_reference
            self._submit(Job(c.model, c, reference=ref[1] if ref is not None
                             and c.context == ref[0] else None))
        elif isinstance(c, ev.CancelInference):
            job = self._jobs.get((c.model, "turn", c.turn))
            if job is not None:
                job.cancelled.set()
                self._cancel_sim(job, now)
        elif isinstance(c, ev.StartActionLoop):
            self._loops[(c.model, c.epoch)] = c.instruction
            self._remember_scene(c)
            self.record.loops[c.epoch] = (c.model, c.instruction, now)
            self.driver.start_task(c.instruction, c.model, c.epoch)
            self._start_judging(c.epoch, c.instruction)
        elif isinstance(c, ev.RequestChunk):
            instruction = self._loops.get((c.model, c.epoch))
            votes = self._end_votes.get((c.model, c.epoch), 0)
            self._submit(Job(c.model, c, instruction, not_before=now + self.chunk_wait(c.model),
                             end_votes_needed=self.config.end_confirmations - votes,
                             reference=self._references.get(c.epoch)))
        elif isinstance(c, ev.CancelActionLoop):
            for (m, kind, _), job in self._jobs.items():
                if m == c.model and kind == "chunk" and job.command.epoch == c.epoch:  # type: ignore[union-attr]
                    job.cancelled.set()
                    self._cancel_sim(job, now)
            self.driver.cancel_loop(c.model, c.epoch)
        elif isinstance(c, ev.ExecuteChunk):
            result = self._chunks.pop((c.model, c.epoch, c.index), None)
            if result is not None and result.actions is not None:
                self.driver.execute(c.model, c.epoch, c.index, result.actions,
                                    obs_tick=result.obs_tick)
        elif isinstance(c, ev.Halt):
            if self.driver.halt(c.category, c.reason):
                self.record.robot_stops.append((now, c.category))
        elif isinstance(c, ev.Retract):
            if not self.driver.retract(c.retraction):
                self._deliver(ev.Fault(None, "robot refused to retract"))
        elif isinstance(c, ev.Speak):
            self.speech.speak(c.stream, c.model, c.turn, c.text, now)
        elif isinstance(c, ev.StopSpeech):
            self.speech.cut(c.stream, now)
        elif isinstance(c, ev.FaultRecorded):
            self.record.faults.append({"t": round(now, 4), "model": c.model, "reason": c.reason})
        elif isinstance(c, ev.Slow):
            self.record.slow.append({"t": round(now, 4), "model": c.model, "what": c.what,
                                     "ticks": c.ticks})

    def _remember_scene(self, c: ev.StartActionLoop) -> None:
        """The new loop's reference image: what the turn that accepted the task saw, or
        that turn's own reference when it was said during another task (a switch: the
        arm may hide things now, the older image showed them)."""
        turns = [k[2] for k, j in self._jobs.items()
                 if k[0] == c.model and k[1] == "turn" and j.image is not None]
        if not turns:
            return
        job = self._jobs[(c.model, "turn", max(turns))]
        image = job.reference if job.reference is not None else job.image
        assert image is not None
        image = image.copy()  # a renderer may refill its buffer in place
        self._references[c.epoch] = image
        for old in sorted(self._references)[:-4]:  # only recent loops can still ask
            del self._references[old]
        self._acting_reference = (c.instruction, image)

    # ---- delivery --------------------------------------------------------------------
    def _deliver(self, event: ev.Event, at: float | None = None) -> None:
        at = self.now if at is None else at
        if self.clock.realtime:
            with self._inbox_lock:
                self._inbox.append((at, event))
        else:
            heapq.heappush(self._heap, (at, next(self._seq), "event", event))

    def _post_threadsafe(self, event: ev.Event, job: Any) -> None:
        self._deliver(event, self.clock.now())

    def _due_events(self, t: float) -> list[tuple[float, ev.Event]]:
        if self.clock.realtime:
            with self._inbox_lock:
                due = [(at, e) for at, e in self._inbox if at <= t + 1e-9]
                self._inbox = [(at, e) for at, e in self._inbox if at > t + 1e-9]
            return due
        return [(at, x if kind == "event" else x[0]) for at, kind, x
                in self._pop_due(t, ("event", "result"))]

    def _pop_due(self, t: float, kinds: tuple[str, ...]) -> list[tuple[float, str, Any]]:
        """Simulated clock: take the heap items of ``kinds`` due by ``t``, in time order."""
        due, rest = [], []
        while self._heap and self._heap[0][0] <= t + 1e-9:
            item = heapq.heappop(self._heap)
            (due if item[2] in kinds else rest).append(item)
        for item in rest:  # back with their own sequence numbers: order is kept
            heapq.heappush(self._heap, item)
        return [(at, kind, x) for at, _, kind, x in due]

    # ---- model calls ------------------------------------------------------------------
    def _submit(self, job: Job) -> None:
        c = job.command
        key = (job.model, "turn", c.turn) if isinstance(c, ev.StartInference) \
            else (job.model, "chunk", c.index)
        self._jobs[key] = job
        self._gc_jobs()
        if self.clock.realtime:
            job.submitted = self.clock.now()
            self._workers[job.model].submit(job)
        else:
            start = max(self.now, job.not_before, self._busy[job.model])
            heapq.heappush(self._heap, (start, next(self._seq), "job", job))

    def _gc_jobs(self) -> None:
        if len(self._jobs) > 256:
            for k in [k for k, j in self._jobs.items() if j.finished is not None
                      or j.cancelled.is_set()][:128]:
                del self._jobs[k]

    def _start_due_jobs(self, t: float) -> None:
        """Simulated clock: run the calls due by ``t`` now, deliver their results later."""
        for _, _, job in self._pop_due(t, ("job",)):
            if job.cancelled.is_set():
                continue
            if self._busy[job.model] > t + 1e-9:  # still busy: start when it is free
                heapq.heappush(self._heap, (self._busy[job.model], next(self._seq), "job", job))
                continue
            self._run_sim(job, t)

    def _run_sim(self, job: Job, t: float) -> None:
        lat = self.config.latency
        obs = self._render()
        job.started = t
        c = job.command
        try:
            if isinstance(c, ev.StartInference):
                end = t
                n = 0
                for n, piece in enumerate(run_turn(self.instances[job.model], job, obs)):
                    end = t + lat.piece_time(n, piece.elapsed)
                    self._push_result(end, ev.ModelOutput(job.model, c.turn, piece.text), job)  # type: ignore[arg-type]
                end = end + lat.piece_s
                self._push_result(end, ev.ModelOutput(job.model, c.turn, "", final=True), job)  # type: ignore[arg-type]
                self._call(job, "turn", t, end, pieces=n + 1)
            else:
                result = run_chunk(self.instances[job.model], job, obs)
                if lat.mode == "measured":
                    end = t + result.check_s + result.chunk_s
                elif result.end_text is not None:
                    end = t + lat.observe_s + lat.first_piece_s + 3 * lat.piece_s
                else:
                    end = t + lat.observe_s + lat.first_piece_s + lat.condition_s + lat.chunk_s
                self._finish_chunk(job, result, end)
                self._call(job, "chunk", t, end)
        except Exception as exc:  # noqa: BLE001 - a failing model is a fault of its worker
            end = t + lat.first_piece_s
            self._push_result(end, ev.Fault(job.model, f"{type(exc).__name__}: {exc}"), job)  # type: ignore[arg-type]
        self._busy[job.model] = end
        job.finished = end

    CHUNK_SPANS = 8  # chunk calls remembered per model for chunk_wait
    CHUNK_MARGIN_TICKS = 0.5  # what chunk_wait keeps free before the slow bound's tick

    def chunk_wait(self, model: str) -> float:
        """Seconds a chunk request of ``model`` waits before it observes.

        The simulated clock, or a pace given in the config: ``pace`` ticks. The real clock
        by default: as long as that, but no longer than lets the slowest of the model's
        last calls (observation and compute) finish half a tick before the tick at which
        the core reports the chunk slow - on a slower or busier machine the chunk
        observes earlier instead of running late. Before its first call has been
        timed, a model does not wait."""
        fixed = self.pace * self.period
        if not self.clock.realtime or self.config.chunk_pace_ticks is not None:
            return fixed
        spans = self._chunk_spans[model]
        if not spans:
            return 0.0
        budget = (self.spec.timing.chunk_slow_ticks - 1 - self.CHUNK_MARGIN_TICKS) \
            * self.period
        return min(fixed, max(0.0, budget - max(spans)))

    def _call(self, job: Job, kind: str, start: float, end: float, **extra: Any) -> None:
        if kind == "chunk" and self.clock.realtime:
            self._chunk_spans[job.model].append(end - max(job.not_before, 0.0))
        if job.submitted is not None and job.asked is not None:  # real clock: where it waited
            extra = {"submitted": round(job.submitted, 4), "asked": round(job.asked, 4), **extra}
        self.record.calls.append({"model": job.model, "kind": kind, "start": round(start, 4),
                                  "end": round(end, 4), **extra})

    def _push_result(self, at: float, event: ev.Event, job: Job) -> None:
        heapq.heappush(self._heap, (at, next(self._seq), "result", (event, job)))

    def _finish_chunk(self, job: Job, result: ChunkResult, at: float) -> None:
        c = job.command
        assert isinstance(c, ev.RequestChunk)
        key = (job.model, c.epoch)
        self._end_votes[key] = self._end_votes.get(key, 0) + 1 if result.end_vote else 0
        if result.end_text is not None:
            event: ev.Event = ev.TaskComplete(job.model, c.epoch, result.end_text)  # type: ignore[arg-type]
        elif result.actions is None:
            return  # cancelled between two denoising steps
        elif (problem := chunk_problem(result.actions, self.robot.embodiment.action_dim)) is not None:
            # the model's fault, not the robot's: the core stops the arm and the standby takes over
            event = ev.Fault(job.model, f"bad action chunk: {problem}")  # type: ignore[arg-type]
        else:
            self._chunks[(job.model, c.epoch, c.index)] = result
            event = ev.ChunkReady(job.model, c.epoch, c.index)  # type: ignore[arg-type]
        if self.clock.realtime:
            self._deliver(event, self.clock.now())
        else:
            self._push_result(at, event, job)

    def _chunk_done_threadsafe(self, job: Job, result: ChunkResult) -> None:
        self._finish_chunk(job, result, self.clock.now())

    def _cancel_sim(self, job: Job, now: float) -> None:
        """Simulated clock: results after the cancel are not delivered (unless injected late)."""
        if self.clock.realtime or self.config.late_outputs:
            return
        kept = []
        for item in self._heap:
            if item[2] == "result" and item[3][1] is job and item[0] > now:
                continue
            kept.append(item)
        if len(kept) != len(self._heap):
            self._heap = kept
            heapq.heapify(self._heap)
        if self._busy[job.model] > now:  # stops within one piece / one denoising step
            self._busy[job.model] = now + self.config.latency.piece_s

    # ---- observations ---------------------------------------------------------------
    def _render(self) -> Observation:
        return self.robot.observe(render=True)

    RENDER_BUDGET_S = 0.025  # in-loop rendering: serve between ticks only this far from one

    def _wait_for_tick(self, t: float) -> float:
        """Real time: sleep until the tick, serving workers that ask for an observation
        meanwhile (a render in the loop only while it cannot delay the tick; a snapshot
        for the camera thread at any time but the last 2 ms, where the clock spins)."""
        budget = 0.002 if self._camera is not None else self.RENDER_BUDGET_S
        while True:
            left = t - self.clock.now()
            if left <= 0:
                return self.clock.now()
            if left > budget:
                if self._obs_wanted.wait(timeout=left - budget):
                    self._obs_wanted.clear()
                    self._serve_observations()
                continue
            return self.clock.wait_until(t)

    def _ask_observation(self) -> Callable[[], Observation]:
        """Worker threads: ask the control loop (or its camera thread) for an observation
        now; the function returned waits for it (the worker may prepare meanwhile)."""
        done, box = threading.Event(), []
        with self._obs_lock:
            if self._closed:
                raise RuntimeError("runtime closed")
            self._obs_requests.append((done, box))
        self._obs_wanted.set()

        def wait() -> Observation:
            if not done.wait(timeout=2.0) or not box:
                raise RuntimeError("no observation within 2 s (control loop stopped?)")
            if isinstance(box[0], BaseException):
                raise RuntimeError(f"camera: {type(box[0]).__name__}: {box[0]}") from box[0]
            return box[0]

        return wait

    def _serve_observations(self) -> None:
        with self._obs_lock:
            reqs, self._obs_requests = self._obs_requests, []
        if not reqs:
            return
        if self._camera is not None:
            tick = self.robot.observe(render=False).tick
            fresh = self._camera.latest
            reuse = self.config.frame_reuse_ticks
            if fresh is not None and reuse > 0 and tick - fresh.tick <= reuse:
                for done, box in reqs:
                    box.append(fresh)
                    done.set()
                return

            def deliver(obs: Observation | None, err: BaseException | None) -> None:
                for done, box in reqs:
                    box.append(obs if err is None else err)
                    done.set()

            self._camera.submit(deliver, tick=tick, urgent=True, reuse_ticks=reuse)
            return
        obs = self._render()
        for done, box in reqs:
            box.append(obs)
            done.set()

    def _observe_by_camera(self, timeout: float) -> Observation:
        """An observation through the camera thread, waited for (warm-up only)."""
        assert self._camera is not None
        done, box = threading.Event(), []
        self._camera.submit(lambda obs, err: (box.append(obs if err is None else err),
                                              done.set()), tick=self.robot.observe(render=False).tick)
        if not done.wait(timeout) or isinstance(box[0], BaseException):
            raise RuntimeError(f"camera: no image within {timeout:.0f} s"
                               f"{f' ({box[0]})' if box else ''}")
        return box[0]

    def _keep_frame(self, t: float) -> None:
        """A frame for the video: rendered now (in the loop), or by the camera thread
        (after any model's image; sharing the render of a model's image of this tick)."""
        if self._camera is None:
            self.frames.append(self._render().images["front"])
            return
        tick = self.robot.observe(render=False).tick

        def keep(obs: Observation | None, err: BaseException | None) -> None:
            if obs is None:
                self.record.notes.append((t, f"video frame not rendered: {err}"))
                return
            # a frame that shared a model's render can arrive before an older one
            at = bisect.bisect_right(self._frame_ticks, tick)
            self._frame_ticks.insert(at, tick)
            self.frames.insert(at, obs.images["front"])

        self._camera.submit(keep, tick=tick, urgent=False, reuse_ticks=0)

    # ---- ground truth for the record -------------------------------------------------
    def _start_judging(self, epoch: int, instruction: str) -> None:
        from vita_e.robot.tasks import get_task

        with contextlib.suppress(Exception):  # an unknown instruction has no ground truth
            self._monitors[epoch] = get_task(instruction, "instruction").monitor()

    def _judge_tasks(self, t: float) -> None:
        for epoch, mon in list(self._monitors.items()):
            try:
                if mon.update(self.robot):
                    self.record.successes[epoch] = t
                    del self._monitors[epoch]
            except AttributeError:  # a robot without simulator state: no ground truth
                del self._monitors[epoch]

    def _busy_for_sequential(self) -> bool:
        if self.config.mode != "sequential":
            return False
        states = self.core.view()["states"].values()
        return any(s != "idle" for s in states) or self.speech.speaking


__all__ = ["Runtime", "RuntimeConfig", "RobotLink", "MODES"]
