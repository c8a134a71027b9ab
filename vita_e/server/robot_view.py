"""The run as the robot client saw it, judged by a scenario's expectations.

The server holds the full record of a session (its core's commands, the monitors'
verdicts); the robot side holds what reached it: the server's messages, the time it
received each, and its own robot's motion, stops and task ground truth. That is enough to
judge every expectation of a scenario file (``vita_e.scenario.judge``, the same judges the
scenario runner uses) in the robot's own clock, so ``vita-e client --timeline`` can say
whether the timeline's expectations held, and exit non-zero when they did not.

What the robot side cannot see is inferred, and said here:

* the core's ``[END]`` (TaskComplete): the server's category-2 stop with reason
  ``task_end``, for the task running then (the core commands it within a tick of the
  ``[END]``: the spec's ``end_stops_cleanly``);
* monitor violations: none are visible; faults come from the server's fault notices.

Times are the client's: when it sent an input, when a message reached its loop. A latency
seen here is the server's plus the link's: the input waits for the server's next tick, the
answer for the client's. So each bound in ticks is widened by ``LINK_TICKS`` (one tick each
way) and each bound in seconds by as long; everything else is judged as the runner does.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass
class _Speech:
    stream: int
    model: str
    turn: int
    text: str
    start: float
    rate: float
    cut_at: float | None = None


@dataclass
class RobotView:
    """What the client saw, as it saw it (cheap to keep: a tuple per message and per tick)."""

    period: float
    commands: list[tuple[float, int, str, dict[str, Any]]] = field(default_factory=list)
    events: list[tuple[float, int, str, dict[str, Any]]] = field(default_factory=list)
    ticks: list[tuple[int, float, bool, bool, float, str]] = field(default_factory=list)
    speech: list[_Speech] = field(default_factory=list)
    # (the timeline's label, the client's utterance id or "", t, tick, kind, text)
    inputs: list[tuple[str, str, float, int, str, str]] = field(default_factory=list)
    uids: dict[str, int] = field(default_factory=dict)  # the client's utterance id -> the server's uid
    robot_stops: list[tuple[float, int]] = field(default_factory=list)
    loops: dict[int, tuple[str, str, float]] = field(default_factory=dict)
    successes: dict[int, float] = field(default_factory=dict)
    faults: list[dict[str, Any]] = field(default_factory=list)

    def command(self, t: float, tick: int, kind: str, **fields: Any) -> None:
        self.commands.append((t, tick, kind, fields))

    def event(self, t: float, tick: int, kind: str, **fields: Any) -> None:
        self.events.append((t, tick, kind, fields))

    def spoken(self, t: float, tick: int, stream: int, model: str, turn: int, text: str,
               rate: float) -> None:
        self.speech.append(_Speech(stream, model, turn, text, t, rate))
        self.command(t, tick, "speak", stream=stream, model=model, turn=turn, text=text)

    def cut(self, t: float, tick: int, stream: int) -> None:
        for s in self.speech:
            if s.stream == stream and s.cut_at is None:
                s.cut_at = t
        self.command(t, tick, "stop_speech", stream=stream)

    # ---- judging -----------------------------------------------------------------
    def run_record(self) -> Any:  # -> RunRecord
        """This view as a :class:`~vita_e.runtime.record.RunRecord` (what the judges read)."""
        from vita_e.fsm import events as ev
        from vita_e.runtime.record import RunRecord, Stamped, TickSample, UserInput
        from vita_e.runtime.speech import SpeechSegment

        kinds = {"decided": ev.Decided, "speak": ev.Speak, "stop_speech": ev.StopSpeech,
                 "halt": ev.Halt, "start_action_loop": ev.StartActionLoop, "retract": ev.Retract,
                 "cancel_action_loop": ev.CancelActionLoop, "execute_chunk": ev.ExecuteChunk,
                 "retraction_done": ev.RetractionDone, "task_complete": ev.TaskComplete}
        rec = RunRecord(self.period)
        rec.commands = [Stamped(t, tick, kinds[kind](**f)) for t, tick, kind, f in self.commands]
        rec.events = [Stamped(t, tick, kinds[kind](**f)) for t, tick, kind, f in self.events]
        rec.ticks = [TickSample(*sample) for sample in self.ticks]
        rec.speech = [SpeechSegment(s.stream, s.model, s.turn, s.text, s.start, tuple(s.text.split()),
                                    s.rate, cut_at=s.cut_at) for s in self.speech]
        rec.inputs = [UserInput(label, t, tick, kind, self.uids.get(cid), text)
                      for label, cid, t, tick, kind, text in self.inputs]
        rec.robot_stops = list(self.robot_stops)
        rec.loops = dict(self.loops)
        rec.successes = dict(self.successes)
        rec.faults = list(self.faults)
        return rec

    def judge(self, scenario: Any) -> list[Any]:  # -> list[Verdict]
        """Every expectation of ``scenario`` (and: no fault), judged on this view, its
        latency bounds widened by the link (``LINK_TICKS``)."""
        from vita_e.scenario.judge import judge

        verdicts, _ = judge(self.run_record(), scenario.model_copy(
            update={"expect": [self._across_the_link(e) for e in scenario.expect]}))
        return verdicts

    def _across_the_link(self, expectation: Any) -> Any:
        update: dict[str, Any] = {}
        for name in ("within_ticks", "within_s", "stopped_within_s"):
            value = getattr(expectation, name, None)
            if value is not None:
                update[name] = value + (LINK_TICKS if name == "within_ticks" else LINK_TICKS * self.period)
        return expectation.model_copy(update=update)


LINK_TICKS = 2  # what the link adds to a latency seen from the robot: a tick each way


__all__ = ["RobotView"]
