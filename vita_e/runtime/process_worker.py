"""A model instance in a process of its own (the real-time runtime, ``workers="process"``).

With threads (:class:`~vita_e.runtime.workers.ThreadWorker`), the control loop shares one
interpreter, and so one GIL, with both models: every piece of a model's Python between
its torch kernels is time the loop may wait to take the GIL back. Here each instance runs
in a child process (spawned, so no lock or GL context of this one is copied) with its own
interpreter; what stays in this process is a thin proxy thread per model that waits for
the job's time, takes the observation from the loop, sends it over a pipe and posts what
comes back - blocked in ``recv`` (GIL released) for all the time the model computes.

The computation is the same as the thread worker's (:func:`run_turn`,
:func:`run_chunk`). A cancel reaches the child through a shared value (the number of the
job cancelled) that it reads before each piece and between two denoising steps, as the
thread worker reads its event. A
child that raises reports the error (a ``Fault``); one that dies (killed, out of memory,
a crash in native code) is a ``Fault`` naming its exit code, and every later job of that
model is one too; :meth:`ProcessWorker.join` kills a child that does not stop in time.
"""

from __future__ import annotations

import contextlib
import itertools
import multiprocessing as mp
import multiprocessing.connection as mpc
import pickle
import sys
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any

from vita_e.fsm import events as ev
from vita_e.robot.protocol import Observation
from vita_e.runtime.workers import (
    ChunkResult,
    Job,
    ModelInstance,
    Observe,
    Post,
    WorkerLoop,
    prepare_turn,
    run_chunk,
    run_turn,
    seed_expert,
    warm_up,
)

START_TIMEOUT_S = 120.0  # spawn + import torch + unpickle the models + one warm-up call


class _ChildError(Exception):
    """A model call that raised in the child ("ValueError: ...")."""


class _SharedCancel:
    """The child's view of its job's cancel (``Job.cancelled`` there): the shared value
    names the job the parent cancelled last."""

    def __init__(self, cancelled: Any, token: int) -> None:
        self._cancelled, self._token = cancelled, token

    def is_set(self) -> bool:
        return bool(self._cancelled.value == self._token)

    def set(self) -> None:
        self._cancelled.value = self._token


class _LinkedCancel(threading.Event):
    """The parent's ``Job.cancelled``: setting it also tells the child, if the job is the
    one the child has (a cancel of a queued job needs no message: it is never sent; one
    of a finished job must not reach the next)."""

    def __init__(self, process: ModelProcess, token: int) -> None:
        super().__init__()
        self._process, self.token = process, token

    def set(self) -> None:
        super().set()  # first: the relay checks the event after it makes the job current
        if self._process.current == self.token:
            self._process.cancelled.value = self.token


def _child(conn: mpc.Connection, pickled: bytes, cancelled: Any,
           torch_threads: int | None, warm_obs: Observation | None) -> None:
    """The child's loop: one job at a time, its pieces / result / error back on ``conn``."""
    if torch_threads is not None:
        import torch

        torch.set_num_threads(torch_threads)
    import gc

    try:
        instance = pickle.loads(pickled)
        if warm_obs is not None:
            warm_up(instance, warm_obs)
    except Exception as exc:  # noqa: BLE001 - reported, the parent decides
        conn.send(("failed", f"{type(exc).__name__}: {exc}"))
        return
    gc.freeze()  # what is loaded now is never collected again (no full-collection stalls)
    conn.send(("ready", None))
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return  # the parent is gone
        if msg is None:
            return
        if msg[0] == "seed":  # a new run: the expert's noise from its seed, as in-process
            seed_expert(instance, msg[1])
            continue
        if msg[0] == "prepare":  # a turn's words, before its image (its job comes next)
            with contextlib.suppress(Exception):  # the turn itself raises it, reported
                prepare_turn(instance, msg[1])
            continue
        token, command, instruction, votes, reference, obs = msg
        job = Job("child", command, instruction, end_votes_needed=votes, reference=reference,
                  cancelled=_SharedCancel(cancelled, token))  # type: ignore[arg-type]
        try:
            if isinstance(command, ev.StartInference):
                for piece in run_turn(instance, job, obs):
                    conn.send(("piece", token, piece.text))
                conn.send(("done", token, None))
            else:
                conn.send(("chunk", token, run_chunk(instance, job, obs)))
        except Exception as exc:  # noqa: BLE001 - any model failure is a fault, not a crash
            conn.send(("error", token, f"{type(exc).__name__}: {exc}"))


class ModelProcess:
    """One model instance in a spawned child, started and warmed up before the clock.

    A runtime starts its own and stops them when it closes; a caller that runs many
    (:class:`~vita_e.scenario.runner.ScenarioSession`: one runtime per trial) starts
    them once and hands them to each runtime (``Runtime(..., processes=...)``), since a
    start costs seconds (a new interpreter imports torch and loads the weights).
    """

    def __init__(self, name: str, instance: ModelInstance, warm_obs: Observation | None = None,
                 torch_threads: int | None = None, timeout: float = START_TIMEOUT_S) -> None:
        if torch_threads is None and "torch" in sys.modules:  # as many as this process uses
            torch_threads = int(sys.modules["torch"].get_num_threads())
        # plain pickle, not multiprocessing's (torch would pass tensors as shared-memory
        # file descriptors, which a small /dev/shm refuses): the weights are copied, once
        try:
            pickled = pickle.dumps(instance, protocol=pickle.HIGHEST_PROTOCOL)
        except (pickle.PicklingError, TypeError, AttributeError) as exc:
            raise ValueError(f"model {name}: workers 'process' needs a picklable model "
                             f"instance ({type(exc).__name__}: {exc})") from None
        ctx = mp.get_context("spawn")
        self.name = name
        self.cancelled = ctx.RawValue("q", -1)  # the job the parent cancelled last
        self.current = -1  # the job the child has been sent last (parent side)
        self.conn, child_conn = ctx.Pipe()
        self.process = ctx.Process(target=_child, name=f"model-{name}", daemon=True,
                                   args=(child_conn, pickled, self.cancelled, torch_threads,
                                         warm_obs))
        self.process.start()
        child_conn.close()
        self._timeout = timeout
        self.tokens = itertools.count()  # job numbers, over every runtime that uses it

    def wait_ready(self) -> None:
        """Block until the child has loaded and warmed up its models (raises if it failed)."""
        # the pipe, or the child's end: a child that dies before it says anything (an
        # import that fails in the new interpreter) is noticed at once
        ready = mpc.wait([self.conn, self.process.sentinel], self._timeout)
        if not ready:
            self.kill()
            raise RuntimeError(f"model {self.name}: worker process not ready within "
                               f"{self._timeout:.0f} s")
        try:  # the child's end is closed here: a child gone without a word is EOFError
            kind, detail = self.conn.recv()
        except (EOFError, OSError):
            self.process.join(1.0)
            raise RuntimeError(f"model {self.name}: worker process exited while starting "
                               f"(exit code {self.process.exitcode})") from None
        if kind != "ready":
            self.kill()
            raise RuntimeError(f"model {self.name}: worker process failed to start: {detail}")

    @property
    def alive(self) -> bool:
        return self.process.is_alive()

    def seed(self, seed: int) -> None:
        """Seed the expert's noise generator in the child (``expert.generator``, if any)."""
        self.conn.send(("seed", seed))

    def stop(self, timeout: float = 2.0) -> None:
        """Let the child finish and exit; kill it if it does not within ``timeout``."""
        with contextlib.suppress(OSError):  # a dead child has nothing to stop
            self.conn.send(None)
        self.process.join(timeout)
        self.kill()
        self.conn.close()

    def kill(self) -> None:
        if self.process.is_alive():
            self.process.kill()
        self.process.join(1.0)

    def exit_reason(self) -> str:
        self.process.join(0.5)
        code = self.process.exitcode
        return f"worker process of model {self.name} died (exit code {code})"


class ProcessWorker(WorkerLoop):
    """The same interface as :class:`~vita_e.runtime.workers.ThreadWorker`; the model
    computes in ``process`` (a :class:`ModelProcess`), this worker's thread relays.
    ``own``: the worker stops the child when it closes (else the caller does)."""

    def __init__(self, name: str, process: ModelProcess, post: Post, observe: Observe,
                 wait_until: Callable[[float], float], on_chunk: Callable[[Job, ChunkResult], None],
                 now: Callable[[], float] = time.perf_counter,
                 on_call: Callable[[Job, str, float, float], None] | None = None,
                 own: bool = True) -> None:
        self.process = process
        self._own = own
        self._dead: str | None = None if process.alive else process.exit_reason()
        super().__init__(name, post, observe, wait_until, on_chunk, now, on_call,
                         thread_name=f"proxy-{name}")

    def submit(self, job: Job) -> None:
        linked = _LinkedCancel(self.process, next(self.process.tokens))
        if job.cancelled.is_set():
            linked.set()
        job.cancelled = linked
        super().submit(job)

    def join(self, timeout: float) -> bool:
        """Wait for the relay (it ends after the job in hand, which the close cancelled);
        a child still computing after ``timeout`` is hung: it is killed, so that no
        message of this run is left for the next one. An owned child is stopped."""
        self._thread.join(timeout)
        if self._thread.is_alive():
            self.process.kill()
            self._thread.join(1.0)
        if self._own:
            self.process.stop(max(0.1, timeout / 2))
        return not self._thread.is_alive()

    def _refusal(self) -> str | None:
        return self._dead  # a dead child: every later job of the model is a fault at once

    def _fault_reason(self, exc: Exception) -> str:
        if isinstance(exc, (EOFError, OSError)):  # the pipe broke: the child is gone
            self._dead = self.process.exit_reason()
            return self._dead
        if isinstance(exc, _ChildError):  # the model raised in the child: its own message
            return str(exc)
        return super()._fault_reason(exc)

    def _prepare(self, text: str) -> None:
        self.process.conn.send(("prepare", text))  # the child encodes while we wait

    def _execute(self, job: Job, obs: Observation) -> None:
        """Send one job to the child and post what it returns, until its last message."""
        assert isinstance(job.cancelled, _LinkedCancel)
        token = job.cancelled.token
        self.process.current = token  # from now on a cancel of the job reaches the child
        if job.cancelled.is_set():
            self.process.cancelled.value = token
        if isinstance(job.command, ev.StartInference):
            job.image = obs.images["front"]
        self.process.conn.send((token, job.command, job.instruction, job.end_votes_needed,
                                job.reference, _front_only(obs)))
        while True:
            kind, of, payload = self.process.conn.recv()
            if of != token:  # cannot happen (one job at a time, runs end drained): skip it
                continue
            if kind == "piece":
                if not job.cancelled.is_set():
                    self._post_turn_output(job, payload)
            elif kind == "done":
                if not job.cancelled.is_set():
                    self._post_turn_output(job, "", final=True)
                return
            elif kind == "chunk":
                self._on_chunk(job, payload)
                return
            else:  # "error"
                raise _ChildError(payload)


def _front_only(obs: Observation) -> Observation:
    """What a model call reads, without the other cameras' images (less to copy)."""
    return Observation({"front": obs.images["front"]}, obs.state, obs.velocity, obs.time,
                       obs.tick, obs.mode, obs.stopped)


def start_processes(instances: dict[str, ModelInstance], warm_obs: Observation | None = None,
                    torch_threads: int | None = None) -> dict[str, ModelProcess]:
    """Start one child per instance, all at once, and wait until each is warm."""
    procs: dict[str, ModelProcess] = {}
    try:
        for name, inst in instances.items():
            procs[name] = ModelProcess(name, inst, warm_obs and _front_only(warm_obs),
                                       torch_threads)
        for proc in procs.values():
            proc.wait_ready()
    except BaseException:
        for proc in procs.values():
            proc.kill()
        raise
    return procs


def live_processes(procs: Mapping[str, ModelProcess], instances: Sequence[ModelInstance],
                   warm_obs: Callable[[], Observation | None]) -> dict[str, ModelProcess]:
    """Children for models I and II kept over many runtimes (a scenario session, a
    server): ``procs`` if every one is alive, else all stopped and started anew from
    ``instances`` (blocks while they load), warmed up on ``warm_obs()``."""
    if procs and all(p.alive for p in procs.values()):
        return dict(procs)
    stop_processes(procs)
    return start_processes(dict(zip(("I", "II"), instances, strict=True)), warm_obs=warm_obs())


def stop_processes(procs: Mapping[str, ModelProcess]) -> None:
    for proc in procs.values():
        proc.stop()


__all__ = ["ModelProcess", "ProcessWorker", "start_processes", "live_processes",
           "stop_processes"]
