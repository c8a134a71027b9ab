"""A scenario's timeline, stepped: each step fires once its trigger (a time, a tick, or a
``when`` condition) holds. The in-process runner and the robot client both drive one, each
with its own way to read a condition; nothing here needs the runtime or the core."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from vita_e.scenario.schema import Step


class Timeline:
    """Fires the scenario's steps in order as their triggers come true.

    ``rt`` is the runtime, or anything with its ``now``, ``tick``, ``period``, ``say``,
    ``press_estop``, ``reset_estop``, ``report_fault`` and ``record.decided`` (the robot client);
    ``condition(rt, name)`` reads a ``when`` condition off it."""

    def __init__(self, steps: tuple[Step, ...], condition: Callable[[Any, str], bool]) -> None:
        self.condition = condition
        self.steps = list(steps)
        self.i = 0
        self.armed_at: float | None = None  # when the current step's trigger held
        self.fired_tick = -10  # a condition is read only once the last step took effect
        self.waiting_for: int | None = None  # uid of the last utterance, until it is decided

    @property
    def done(self) -> bool:
        return self.i >= len(self.steps)

    def _settled(self, rt: Any) -> bool:
        """The last step has taken effect: its utterance got a decision (or 2 s passed),
        and a tick has run since."""
        if self.waiting_for is not None:
            d = rt.record.decided(self.waiting_for)
            if d is None and rt.tick < self.fired_tick + round(2.0 / rt.period):
                return False
            self.waiting_for = None
            self.fired_tick = rt.tick
        return rt.tick >= self.fired_tick + 2

    def poll(self, rt: Any) -> None:
        while not self.done:
            s = self.steps[self.i]
            now = rt.now
            if self.armed_at is None:
                if s.at is not None:
                    hold = now >= s.at - 1e-9
                elif s.at_tick is not None:
                    hold = rt.tick >= s.at_tick
                elif s.when is not None:
                    hold = self._settled(rt) and self.condition(rt, s.when)
                else:
                    hold = True
                if not hold:
                    return
                self.armed_at = now
            if now < self.armed_at + s.delay - 1e-9:
                return
            label = s.label or f"step{self.i + 1}"
            if s.say is not None:
                self.waiting_for = rt.say(s.say, label)
            elif s.estop:
                rt.press_estop(label)
            elif s.fault is not None:
                rt.report_fault(s.fault, label)
            else:
                rt.reset_estop(label)
            self.i += 1
            self.armed_at = None
            self.fired_tick = rt.tick


__all__ = ["Timeline"]
