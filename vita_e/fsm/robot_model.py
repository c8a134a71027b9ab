"""The abstract robot: what the arm does with the core's commands, in ticks.

The checker's world and the monitors judge stops by this robot, not by the
commands alone: a stop counts when it brings the arm to rest (within its
category's ``timing.stop_ticks``) with the power its category leaves, and the
arm stays at rest until a new task is acted on. It also knows whether the arm is
``away``: moved by a chunk since a retraction last brought it back to where its task
began (a new task may start only once it is back). It is derived from the
commands a robot receives, so the same monitor judges a live run's trace.

``stopping`` keeps the time to rest counted from the stop instead of counting
it down tick by tick: an obligation that waits for rest knows its own age, and
is judged in the tick of the stop, so the time to rest needs no state beyond
that tick (a countdown would multiply every state after a stop by the ticks it
takes).
"""

from __future__ import annotations

from typing import Any, Literal, NamedTuple

from vita_e.fsm import events as ev

Phase = Literal["still", "moving", "stopping"]


class AbstractRobot(NamedTuple):
    """The arm as the commands leave it (immutable: each step gives a new one)."""

    phase: Phase = "still"
    powered: bool = True  # a category-0/1 stop removes power (brakes); 2 keeps it (servo)
    stopped: bool = False  # a stop came, and no task has started since
    rest_in: int = 0  # while stopping: ticks from the stop until the arm is at rest
    motion: tuple[Any, ...] | None = None  # what moves it: (epoch, index) of a chunk, or a retraction
    category: int | None = None  # of the stop in progress (or that brought it to rest)
    away: bool = False  # a chunk moved it since a retraction last brought it back to where its task began

    def after_command(self, cmd: Any, stop_ticks: Any) -> AbstractRobot:
        if isinstance(cmd, ev.Halt):
            powered = self.powered and cmd.category == 2  # a stop never restores power
            if self.phase == "still":
                return AbstractRobot("still", powered, True, 0, None, None, self.away)
            rest_in = stop_ticks.of(cmd.category)
            category = cmd.category
            if self.phase == "stopping" and self.category is not None:
                # a harder stop escalates the one in progress; a softer one never downgrades it
                rest_in, category = min(rest_in, self.rest_in), min(category, self.category)
            return AbstractRobot("stopping", powered, True, rest_in, None, category, self.away)
        if isinstance(cmd, ev.StartActionLoop):
            return self._replace(stopped=False, powered=True)
        if isinstance(cmd, ev.Decided) and cmd.outcome == "acted":
            # a new task: its first motion may be the retraction that brings the arm back
            return self._replace(stopped=False)
        if isinstance(cmd, ev.ExecuteChunk):
            return self._replace(phase="moving", rest_in=0, motion=(cmd.epoch, cmd.index), category=None,
                                 away=True)
        if isinstance(cmd, ev.Retract):
            return self._replace(phase="moving", powered=True, rest_in=0, motion=(cmd.retraction,),
                                 category=None)
        return self

    def at_tick(self) -> AbstractRobot:
        """A tick later, with no one waiting for the time to rest: the arm counts as at rest.

        The time to rest is judged in the tick of the stop (an obligation waiting for rest
        knows its own age); after that only whether it is stopped and powered matters."""
        if self.phase != "stopping":
            return self
        return AbstractRobot("still", self.powered, self.stopped, 0, None, None, self.away)

    def after_report(self, event: Any) -> AbstractRobot:
        """The chunk it ran ran out, or its retraction ended: the arm holds where it is."""
        if self.phase != "moving":
            return self
        if isinstance(event, ev.ChunkExecuted) and self.motion == (event.epoch, event.index):
            return self._replace(phase="still", motion=None)
        if isinstance(event, ev.RetractionDone) and self.motion == (event.retraction,):
            return self._replace(phase="still", motion=None, away=False)  # back where its task began
        return self

    def at_rest_within(self, ticks: int) -> bool:
        """At rest within ``ticks`` ticks of the latest command (and held there: no motion is
        commanded while ``stopped``, which the ``stop_holds`` invariant checks)."""
        return self.phase == "still" or (self.phase == "stopping" and self.rest_in <= ticks)


# The checker hashes the text of every state: the short form of a tuple is cheaper. (A method
# assigned after the class, as a NamedTuple body takes every assignment for a field.)
AbstractRobot.__repr__ = tuple.__repr__  # type: ignore[method-assign]
