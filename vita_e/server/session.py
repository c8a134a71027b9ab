"""One robot client's session: the runtime, driven at the control rate on a thread of its
own, with the client as its robot.

The network thread hands inputs over (:meth:`RobotSession.post`); the control thread
owns the runtime and does everything else: each tick it applies the inputs, steps the
runtime, and sends the state (the client's watchdog heartbeat). A robot client that
goes silent longer than the watchdog deadline, or whose connection drops, is a robot
fault: the core stops the robot (the client stops itself too) and the fault is in the
trace. A dropped connection ends the session; its trace and record are kept.
"""

from __future__ import annotations

import datetime
import json
import logging
import os
import queue
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from vita_e.fsm import events as ev
from vita_e.fsm.spec import Spec
from vita_e.robot.embodiment import EmbodimentSpec
from vita_e.runtime import ModelInstance, Runtime, RuntimeConfig
from vita_e.runtime.process_worker import ModelProcess
from vita_e.server import messages as m
from vita_e.server.link import RemoteLink, RemoteRobot, observation_from

log = logging.getLogger("vita_e.server")


@dataclass(frozen=True)
class SessionConfig:
    watchdog_ticks: int = 5  # robot silent longer than this: a robot fault
    first_observation_s: float = 10.0  # a robot client must send one within this
    out_dir: Path | None = None  # session-N/trace.jsonl and record.json
    audio: bool = False  # render speech with espeak-ng and send it


class RobotSession:
    """The runtime of one robot connection."""

    def __init__(self, number: int, models: Sequence[ModelInstance], spec: Spec,
                 embodiment: EmbodimentSpec, send: Callable[[BaseModel], None],
                 config: SessionConfig, runtime_config: RuntimeConfig | None = None,
                 on_end: Callable[[str], None] | None = None,
                 processes: Callable[[], Mapping[str, ModelProcess] | None] | None = None
                 ) -> None:
        """``on_end(why)`` is called from the control thread when the session is over
        (the server closes the robot's connection if it is still open). ``processes``:
        the model children to run on (workers "process"), asked for on the control
        thread when the runtime starts (a restart of a dead one blocks only this session)."""
        self.number = number
        self.models = tuple(models)
        self.spec = spec
        self.embodiment = embodiment
        self.send = send
        self.config = config
        self.runtime_config = runtime_config or RuntimeConfig(clock="real")
        self.runtime: Runtime | None = None
        self.link = RemoteLink(send)
        self.robot: RemoteRobot | None = None
        self._inputs: queue.SimpleQueue[tuple[str, Any]] = queue.SimpleQueue()
        self._first = threading.Event()
        self._last_report = time.perf_counter()
        self._client_silent = False
        self._ids: dict[int, str] = {}  # server uid -> client's utterance id
        self._on_end = on_end
        self._processes = processes
        self._audio_jobs: queue.SimpleQueue[tuple[int, str, float] | None] = queue.SimpleQueue()
        if config.audio:  # espeak-ng takes ~100 ms a segment: never on the control thread
            threading.Thread(target=self._render_audio, name=f"audio-{number}",
                             daemon=True).start()
        self.ended = threading.Event()
        self.end_reason = ""
        self.error: str | None = None
        self._started_utc = datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds")
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name=f"session-{number}", daemon=True)
        self._thread.start()

    # ---- from the network thread ---------------------------------------------------
    def observation(self, msg: m.ObservationMsg) -> None:
        obs = observation_from(msg)
        if self.robot is None:
            if not obs.images:
                return  # the runtime needs one image before it starts
            self.robot = RemoteRobot(self.embodiment, 1.0 / self.spec.timing.control_hz, obs)
            self._first.set()
        else:
            self.robot.update(obs)

    def report(self, msg: m.Report) -> None:
        self._last_report = time.perf_counter()
        self.link.report(msg)

    def post(self, kind: str, payload: Any = None) -> None:
        """An input for the control thread: ``say`` (text, id), ``estop``, ``estop_reset``."""
        self._inputs.put((kind, payload))

    def lost(self, reason: str) -> None:
        """The connection is gone: the runtime records it and the session ends."""
        self.end_reason = reason
        self._stop.set()

    def join(self, timeout: float) -> bool:
        self._thread.join(timeout)
        return not self._thread.is_alive()

    # ---- the control thread --------------------------------------------------------
    def _run(self) -> None:
        try:
            if not self._wait_first():
                return
            self._loop()
        except Exception as exc:  # noqa: BLE001 - the session dies, the server stays up
            log.exception("session %d failed", self.number)
            self.error = f"{type(exc).__name__}: {exc}"
            self.send(m.HaltMsg(category=1, reason=f"server session failed: {self.error}"))
        finally:
            try:
                self._finish()
            except Exception:  # noqa: BLE001 - the record is lost, the session still ends
                log.exception("session %d: could not write its record", self.number)
            finally:
                self._audio_jobs.put(None)
                self.ended.set()
                if self._on_end is not None:
                    self._on_end(self.error or self.end_reason or "session ended")

    def _wait_first(self) -> bool:
        deadline = time.perf_counter() + self.config.first_observation_s
        while not self._first.wait(0.05):
            if self._stop.is_set():
                return False
            if time.perf_counter() > deadline:
                self.error = f"no observation with an image within {self.config.first_observation_s} s"
                self.send(m.ErrorMsg(code="no_observation", message=self.error))
                return False
        return True

    def _loop(self) -> None:
        out = self.config.out_dir
        trace = out / f"session-{self.number}" / "trace.jsonl" if out is not None else None
        assert self.robot is not None
        processes = self._processes() if self._processes is not None else None
        self.runtime = rt = Runtime(self.models, self.robot, config=self.runtime_config,  # type: ignore[arg-type]
                                    spec=self.spec, trace=trace, link=self.link,
                                    on_command=self._on_command, processes=processes)
        self._status("running")
        period = rt.period
        self._last_report = time.perf_counter()
        while not self._stop.is_set():
            self._apply_inputs(rt)
            self._watch_client(rt, period)
            rt.step()
            view = rt.core.view()
            self.send(m.StateMsg(tick=rt.tick, states=dict(view["states"]),
                                 roles=dict(view["roles"]), robot_attached=True))
        rt.report_fault(f"robot client connection lost: {self.end_reason}")
        for _ in range(3):  # the core handles the fault: halt, cancel, back to Hearing
            rt.step()

    def _apply_inputs(self, rt: Runtime) -> None:
        while True:
            try:
                kind, payload = self._inputs.get_nowait()
            except queue.Empty:
                return
            if kind == "say":
                text, cid = payload
                uid = rt.say(text, label=cid or None)
                self._ids[uid] = cid
                self.send(m.Ack(id=cid, uid=uid))
            elif kind == "estop":
                rt.press_estop()
            elif kind == "estop_reset":
                rt.reset_estop()

    def _watch_client(self, rt: Runtime, period: float) -> None:
        silent = time.perf_counter() - self._last_report > self.config.watchdog_ticks * period
        if silent and not self._client_silent:
            rt.report_fault(f"robot client silent for more than {self.config.watchdog_ticks} ticks")
        self._client_silent = silent

    def _on_command(self, c: ev.Command, rt: Runtime) -> None:
        if isinstance(c, ev.Speak):
            self.send(m.SpeechMsg(stream=c.stream, model=c.model, turn=c.turn, text=c.text,
                                  words_per_second=rt.speech.rate))
            if self.config.audio:
                self._audio_jobs.put((c.stream, c.text, rt.speech.rate))
        elif isinstance(c, ev.StopSpeech):
            seg = next((s for s in reversed(rt.speech.segments) if s.stream == c.stream), None)
            if seg is not None:
                self.send(m.SpeechCutMsg(stream=c.stream, spoken=seg.spoken))
        elif isinstance(c, ev.Decided):
            self.send(m.DecisionMsg(uid=c.uid, id=self._ids.get(c.uid, ""), outcome=c.outcome,
                                    model=c.model, turn=c.turn))
        elif isinstance(c, ev.Slow | ev.FaultRecorded):
            notice = _notice(c, rt.period)
            log.warning("session %d: %s", self.number, notice.text)
            self.send(notice)

    def _render_audio(self) -> None:
        from vita_e.runtime.speech import synthesize

        while (job := self._audio_jobs.get()) is not None:
            stream, text, rate = job
            try:
                got = synthesize(text, rate)
            except Exception as exc:  # noqa: BLE001 - audio is optional; the text went out
                log.warning("speech audio failed: %s", exc)
                continue
            if got is not None:
                self.send(m.SpeechAudioMsg(stream=stream, audio=got[0], sample_rate=got[1]))

    def _finish(self) -> None:
        rt = self.runtime
        if rt is None:
            return
        rt.close()
        for epoch, _ in self.link.successes:
            rt.record.successes.setdefault(epoch, rt.now)
        if self.config.out_dir is not None:
            rec = rt.record.write(self.config.out_dir / f"session-{self.number}" / "record.json")
            self._status("ended")
            log.info("session %d ended (%s); record in %s", self.number, self.end_reason, rec)

    def _status(self, state: str) -> None:
        """``session.json``: written when the session starts and again when its record is
        written. A server killed outright (SIGKILL, out of memory) cannot write its record;
        this file then still says ``running``, and the trace (flushed line by line) holds
        every step up to the kill."""
        if self.config.out_dir is None:
            return
        folder = self.config.out_dir / f"session-{self.number}"
        folder.mkdir(parents=True, exist_ok=True)
        rt = self.runtime
        status = {"session": self.number, "state": state, "trace": "trace.jsonl",
                  "record": "record.json" if state == "ended" else None,
                  "started_utc": self._started_utc, "end_reason": self.end_reason,
                  "error": self.error, "deadlines": rt.record.deadlines if rt is not None else None}
        tmp = folder / "session.json.tmp"
        tmp.write_text(json.dumps(status, indent=1) + "\n", encoding="utf-8")
        os.replace(tmp, folder / "session.json")


def _notice(c: ev.Slow | ev.FaultRecorded, period: float) -> m.NoticeMsg:
    if isinstance(c, ev.FaultRecorded):
        who = f"model {c.model}" if c.model is not None else "the robot"
        return m.NoticeMsg(level="fault", model=c.model, text=f"fault of {who}: {c.reason}"[:2000])
    owed = "a decision" if c.what == "decision" else "a requested chunk"
    return m.NoticeMsg(level="slow", model=c.model,
                       text=f"model {c.model} is slow: {owed} still owed after {c.ticks} ticks "
                            f"({c.ticks * period * 1000:.0f} ms); waiting on to its deadline")


__all__ = ["RobotSession", "SessionConfig"]
