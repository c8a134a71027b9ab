"""What a run leaves behind: every event and command with its time, the speech
segments, the robot's motion per tick, faults and monitor violations.

Scenario expectations, metrics, the timeline picture and the narration all read
this record; nothing reaches back into the running objects.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from vita_e.fsm import events as ev
from vita_e.runtime.speech import SpeechSegment


@dataclass(frozen=True)
class Stamped:
    t: float  # the tick at which the core handled it
    tick: int
    item: Any  # an Event or a Command
    arrived: float | None = None  # events: when it reached the runtime (worker output)


@dataclass(frozen=True)
class TickSample:
    tick: int
    t: float
    moving: bool  # an action from a chunk was executed
    stopped: bool  # robot.is_stopped() after the tick
    speed: float  # max |joint velocity| (rad/s)
    mode: str
    lateness: float = 0.0  # real clock: how late the tick started (s)
    duration: float = 0.0  # real clock: wall time the tick's work took (s)
    # real clock: CPU time the loop thread spent on it (s); far below ``duration``, the
    # loop was waiting (for the GIL, or for a core)
    cpu: float = 0.0


@dataclass(frozen=True)
class UserInput:
    label: str
    t: float
    tick: int
    kind: str  # "utterance" | "stop_heard" (text: what matched, and how) | "estop" | "estop_reset" | "fault"
    uid: int | None = None
    text: str = ""


@dataclass
class RunRecord:
    period: float
    inputs: list[UserInput] = field(default_factory=list)
    events: list[Stamped] = field(default_factory=list)
    commands: list[Stamped] = field(default_factory=list)
    speech: list[SpeechSegment] = field(default_factory=list)
    ticks: list[TickSample] = field(default_factory=list)
    violations: list[dict[str, Any]] = field(default_factory=list)
    faults: list[dict[str, Any]] = field(default_factory=list)
    # the core's slow warnings (a model past the slow bound, not yet hung), and the bounds
    # the run was deployed with
    slow: list[dict[str, Any]] = field(default_factory=list)
    deadlines: dict[str, int] = field(default_factory=dict)
    successes: dict[int, float] = field(default_factory=dict)  # epoch -> time the sim judged it done
    loops: dict[int, tuple[str, str, float]] = field(default_factory=dict)  # epoch -> model, task, t
    calls: list[dict[str, Any]] = field(default_factory=list)  # model call timings
    notes: list[tuple[float, str]] = field(default_factory=list)  # robot event log
    robot_stops: list[tuple[float, int]] = field(default_factory=list)  # robot.stop() calls
    clock_origin: float | None = None  # real time: time.perf_counter() at clock time 0

    # ---- queries -----------------------------------------------------------------
    def input(self, label: str) -> UserInput:
        for i in self.inputs:
            if i.label == label:
                return i
        raise KeyError(label)

    def first(self, kind: type, after: float = 0.0, pred: Any = None) -> Stamped | None:
        """The first command of ``kind`` at or after ``after`` (and matching ``pred``)."""
        for c in self.commands:
            if isinstance(c.item, kind) and c.t >= after - 1e-9 and (pred is None or pred(c.item)):
                return c
        return None

    def answer_start(self, uid: int) -> float | None:
        """When the spoken answer to utterance ``uid`` started playing (None: never)."""
        d = self.decided(uid)
        if d is None or d.turn is None:
            return None
        c = self.first(ev.Speak, pred=lambda x: x.turn == d.turn)
        return c.t if c is not None else None

    def commands_of(self, kind: type, after: float = -1.0) -> list[Stamped]:
        return [c for c in self.commands if isinstance(c.item, kind) and c.t >= after - 1e-9]

    def decided(self, uid: int) -> ev.Decided | None:
        for c in self.commands:
            if isinstance(c.item, ev.Decided) and c.item.uid == uid:
                return c.item
        return None

    def robot_stop_after(self, t: float) -> float | None:
        """When the robot itself was told to stop (a baseline may hold a halt back)."""
        return next((at for at, _ in self.robot_stops if at >= t - 1e-9), None)

    def loops_live(self) -> bool:
        """Is an action loop still running (started, not cancelled or ended)?"""
        ended = {c.item.epoch for c in self.commands if isinstance(c.item, ev.CancelActionLoop)}
        return any(ep not in ended for ep in self.loops)

    def first_stopped_after(self, t: float) -> float | None:
        for s in self.ticks:
            if s.t >= t - 1e-9 and s.stopped:
                return s.t + self.period  # is_stopped is read at the end of the tick
        return None

    # ---- output ------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        return {
            "period": self.period,
            "inputs": [i.__dict__ for i in self.inputs],
            "speech": [s.to_dict() for s in self.speech],
            "violations": self.violations,
            "faults": self.faults,
            "slow": self.slow,
            "deadlines": self.deadlines,
            "successes": {str(k): v for k, v in self.successes.items()},
            "loops": {str(k): list(v) for k, v in self.loops.items()},
            "calls": self.calls,
            "robot_stops": self.robot_stops,
            "ticks": len(self.ticks),
            "commands": [{"t": round(c.t, 4), "tick": c.tick, **c.item.to_dict()}
                         for c in self.commands if not isinstance(c.item, ev.Applied)],
        }

    def write(self, path: str | Path) -> Path:
        p = Path(path)
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(json.dumps(self.to_dict(), indent=1) + "\n", encoding="utf-8")
        return p


__all__ = ["RunRecord", "Stamped", "TickSample", "UserInput"]
