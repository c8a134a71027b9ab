"""The two model instances and the workers that run their calls.

A worker runs one instance's calls one at a time (one model, one device), the
same computation under both clocks:

* a *turn*: the controller streams its output on the user's text; every piece
  becomes a ``ModelOutput`` event; a cancel takes effect before the next piece;
* a *chunk*: the acting model's loop iteration. It looks at the newest image,
  asks its controller whether the task is done (text "", the task as context:
  ``[END]`` on ``end_confirmations`` consecutive checks becomes ``TaskComplete``),
  otherwise the action expert makes the next chunk (cancel takes effect between
  two denoising steps).

:class:`ThreadWorker` runs them on a thread of its own (real-time clock);
the simulated clock runs them inline and delivers results at the declared times
(see :mod:`vita_e.runtime.runtime`). Any exception becomes a ``Fault`` event.
"""

from __future__ import annotations

import abc
import queue
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from vita_e.fsm import events as ev
from vita_e.fsm.control_language import ControlLanguageParser, DecisionKnown, parse
from vita_e.policy.protocols import ActionExpert, Controller, ControllerInput
from vita_e.robot.protocol import Observation


@dataclass
class ModelInstance:
    """One of the two model instances (I or II): a controller and an action expert."""

    controller: Controller
    expert: ActionExpert


@dataclass
class Job:
    """One call: a turn (``StartInference``) or a chunk (``RequestChunk``)."""

    model: str
    command: ev.StartInference | ev.RequestChunk
    instruction: str | None = None  # chunk jobs: the loop's task
    not_before: float = 0.0  # chunk pacing: observe no earlier than this
    end_votes_needed: int = 1  # chunk jobs: [END] counts only if this check completes the votes
    # the scene memory given to the controller while acting (ControllerInput.reference)
    reference: np.ndarray | None = None
    image: np.ndarray | None = None  # turns: the front image the call observed
    cancelled: threading.Event = field(default_factory=threading.Event)
    submitted: float | None = None  # real clock: handed to the worker
    asked: float | None = None  # real clock: the worker asked for its observation
    started: float | None = None  # the observation arrived; the model starts
    finished: float | None = None

    @property
    def key(self) -> tuple[str, int]:
        c = self.command
        return ("turn", c.turn) if isinstance(c, ev.StartInference) else ("epoch", c.epoch)


@dataclass(frozen=True)
class Piece:
    text: str
    elapsed: float  # wall seconds from the call's start


@dataclass(frozen=True)
class ChunkResult:
    """``end`` text when the progress check said [END]; else the chunk (or None: cancelled)."""

    actions: np.ndarray | None
    end_text: str | None
    obs_tick: int
    check_s: float  # wall seconds of the progress check
    chunk_s: float  # wall seconds of condition + expert
    end_vote: bool = False  # the check said [END], but more consecutive checks must agree


def run_turn(instance: ModelInstance, job: Job, obs: Observation) -> Iterator[Piece]:
    """The controller's pieces for a user turn; stops early once the job is cancelled."""
    cmd = job.command
    assert isinstance(cmd, ev.StartInference)
    t0 = time.perf_counter()
    image = obs.images["front"]
    job.image = image
    inp = ControllerInput(image, cmd.text, cmd.context,
                          reference=job.reference if cmd.context is not None else None)
    for piece in instance.controller.stream(inp):
        if job.cancelled.is_set():
            return
        yield Piece(piece, time.perf_counter() - t0)


def run_chunk(instance: ModelInstance, job: Job, obs: Observation) -> ChunkResult:
    """One loop iteration of the acting model: progress check, then the next chunk."""
    assert job.instruction is not None
    image = obs.images["front"]
    t0 = time.perf_counter()
    parser = ControlLanguageParser()
    pieces: list[str] = []
    for piece in instance.controller.stream(ControllerInput(image, "", job.instruction,
                                                            reference=job.reference)):
        pieces.append(piece)
        known = [e for e in parser.feed(piece) if isinstance(e, DecisionKnown)]
        if known and known[0].decision != "end":
            break  # not done: the rest of the check's output is not needed
        if job.cancelled.is_set():
            break
    check_s = time.perf_counter() - t0
    said_end = parser.decision == "end"
    if said_end and job.end_votes_needed <= 1:
        return ChunkResult(None, parse("".join(pieces)).speech or "Done.", obs.tick, check_s, 0.0)
    t1 = time.perf_counter()
    cond = instance.controller.condition(image, job.instruction)
    actions = instance.expert.act(cond, obs.state, should_stop=job.cancelled.is_set)
    return ChunkResult(actions, None, obs.tick, check_s, time.perf_counter() - t1, said_end)


def prepare_turn(instance: ModelInstance, text: str) -> None:
    """A turn's words, before its image is there: a controller with ``prepare(text)``
    (:meth:`vita_e.policy.controller.TorchController.prepare`: the text encoder) does
    what needs only them; any other controller is left alone."""
    prepare = getattr(instance.controller, "prepare", None)
    if prepare is not None:
        prepare(text)


def seed_expert(instance: ModelInstance, seed: int) -> None:
    """Seed the expert's noise (``expert.generator``, if it has one) for a new run."""
    gen = getattr(instance.expert, "generator", None)
    if gen is not None:
        gen.manual_seed(seed)


def warm_up(instance: ModelInstance, obs: Observation) -> None:
    """The first call of each part pays its lazy initialisation (a few hundred ms): pay
    it before the real-time clock starts."""
    image = obs.images["front"]
    for _ in instance.controller.stream(ControllerInput(image, "", None)):
        break
    cond = instance.controller.condition(image, "pick up the can")
    instance.expert.act(cond, obs.state)


Post = Callable[[ev.Event, Any], None]
# ask for an observation now; the function returned waits for it (the worker may
# prepare meanwhile: see WorkerLoop._prepare)
Observe = Callable[[], Callable[[], Observation]]


class WorkerLoop(abc.ABC):
    """One model's jobs, in order, on a thread of its own: wait for the job's time,
    observe, execute (:meth:`_execute`), time the call; any exception is a ``Fault`` of
    the model, never a crash. :class:`ThreadWorker` executes here,
    :class:`~vita_e.runtime.process_worker.ProcessWorker` in a child process."""

    def __init__(self, name: str, post: Post, observe: Observe,
                 wait_until: Callable[[float], float], on_chunk: Callable[[Job, ChunkResult], None],
                 now: Callable[[], float] = time.perf_counter,
                 on_call: Callable[[Job, str, float, float], None] | None = None,
                 thread_name: str | None = None) -> None:
        self.name = name
        self._post = post
        self._observe = observe
        self._wait_until = wait_until
        self._on_chunk = on_chunk
        self._now = now
        self._on_call = on_call
        self._jobs: queue.Queue[Job | None] = queue.Queue()
        self._thread = threading.Thread(target=self._run, name=thread_name or f"model-{name}",
                                        daemon=True)
        self._thread.start()

    def submit(self, job: Job) -> None:
        self._jobs.put(job)

    def close(self) -> None:
        self._jobs.put(None)

    def join(self, timeout: float) -> bool:
        self._thread.join(timeout)
        return not self._thread.is_alive()

    @abc.abstractmethod
    def _execute(self, job: Job, obs: Observation) -> None:
        """Run the call; post its pieces (turn) or hand over its result (chunk)."""

    def _refusal(self) -> str | None:
        """A reason to fault every job at once without running it (none here)."""
        return None

    def _prepare(self, text: str) -> None:
        """A turn, before its image is there: :func:`prepare_turn` where the model runs."""
        return None

    def _fault_reason(self, exc: Exception) -> str:
        return f"{type(exc).__name__}: {exc}"

    def _post_turn_output(self, job: Job, text: str, final: bool = False) -> None:
        cmd = job.command
        assert isinstance(cmd, ev.StartInference)
        self._post(ev.ModelOutput(self.name, cmd.turn, text, final=final), job)  # type: ignore[arg-type]

    def _run(self) -> None:
        while True:
            job = self._jobs.get()
            if job is None:
                return
            if job.cancelled.is_set():
                continue
            refusal = self._refusal()
            if refusal is not None:
                self._post(ev.Fault(self.name, refusal), job)  # type: ignore[arg-type]
                continue
            try:
                self._wait_until(job.not_before)
                if job.cancelled.is_set():
                    continue
                job.asked = self._now()
                wait = self._observe()
                if isinstance(job.command, ev.StartInference):
                    self._prepare(job.command.text)  # while the camera renders
                obs = wait()
                job.started = self._now()
                self._execute(job, obs)
                job.finished = self._now()
                if self._on_call is not None:
                    kind = "turn" if isinstance(job.command, ev.StartInference) else "chunk"
                    self._on_call(job, kind, job.started, job.finished)
            except Exception as exc:  # noqa: BLE001 - any model failure is a fault, not a crash
                self._post(ev.Fault(self.name, self._fault_reason(exc)), job)  # type: ignore[arg-type]


class ThreadWorker(WorkerLoop):
    """Runs one instance's jobs on its own thread (the real-time runtime)."""

    def __init__(self, name: str, instance: ModelInstance, post: Post, observe: Observe,
                 wait_until: Callable[[float], float], on_chunk: Callable[[Job, ChunkResult], None],
                 now: Callable[[], float] = time.perf_counter,
                 on_call: Callable[[Job, str, float, float], None] | None = None) -> None:
        self.instance = instance
        super().__init__(name, post, observe, wait_until, on_chunk, now, on_call)

    def _prepare(self, text: str) -> None:
        prepare_turn(self.instance, text)

    def _execute(self, job: Job, obs: Observation) -> None:
        if isinstance(job.command, ev.StartInference):
            for piece in run_turn(self.instance, job, obs):
                self._post_turn_output(job, piece.text)
            if not job.cancelled.is_set():
                self._post_turn_output(job, "", final=True)
        else:
            self._on_chunk(job, run_chunk(self.instance, job, obs))


__all__ = ["ModelInstance", "Job", "Piece", "ChunkResult", "run_turn", "run_chunk",
           "prepare_turn", "seed_expert", "warm_up", "WorkerLoop", "ThreadWorker"]
