"""A scripted harness around the core for tests: the test plays the models,
the robot and the speech channel by hand (a fake standing in for them, named so).

Every step goes through the spec's monitors; a violation fails the test at once.
"""

from __future__ import annotations

from typing import Any

from vita_e.fsm import events as ev
from vita_e.fsm.core import Core, UttId
from vita_e.fsm.environment import EnvBounds
from vita_e.fsm.monitors import Monitor
from vita_e.fsm.spec import Spec, load_spec

SPEC = load_spec()

# A small checker world (a few thousand states, about a second): one arrival a tick, none of the
# world's optional behaviours. The real spec holds in it.
SMALL_WORLD = EnvBounds(events_per_tick=1, faults=False, late_outputs=1, split_outputs=False,
                        late_turn_outputs=False, wrong_turn=False, stale_reports=False, alternate_tasks=False,
                        repeated_estops=False, idle_faults=False)


class ScriptedRun:
    def __init__(self, spec: Spec = SPEC, check: bool = True) -> None:
        self.spec = spec
        self.core = Core(spec)
        self.monitor = Monitor(spec)
        self.check = check
        self.log: list[tuple[Any, list[Any]]] = []
        self.violations: list[Any] = []
        self._uid = 0

    # -- driving ---------------------------------------------------------
    def send(self, event: Any) -> list[Any]:
        commands = self.core.handle(event)
        found = self.monitor.step(event, commands, self.core.view())
        self.violations.extend(found)
        if self.check:
            assert not found, found
        self.log.append((event, commands))
        return commands

    def tick(self, n: int = 1) -> list[Any]:
        out: list[Any] = []
        for _ in range(n):
            out += self.send(ev.Tick())
        return out

    def say(self, text: str) -> int:
        self._uid += 1
        self.send(ev.Utterance(self._uid, text))
        return self._uid

    def reply(self, turn_cmd: ev.StartInference, text: str, pieces: int = 1) -> None:
        """Stream ``text`` as the output of the turn ``turn_cmd`` started, in ``pieces`` chunks."""
        size = max(1, -(-len(text) // pieces))
        chunks = [text[i:i + size] for i in range(0, len(text), size)] or [""]
        for i, chunk in enumerate(chunks):
            self.send(ev.ModelOutput(turn_cmd.model, turn_cmd.turn, chunk, i == len(chunks) - 1))

    # -- looking ---------------------------------------------------------
    def all_commands(self) -> list[Any]:
        return [c for _, cmds in self.log for c in cmds]

    def last(self, kind: type) -> Any:
        found = [c for c in self.all_commands() if isinstance(c, kind)]
        assert found, f"no {kind.__name__} command so far"
        return found[-1]

    def since(self, mark: int) -> list[Any]:
        return [c for _, cmds in self.log[mark:] for c in cmds]

    def mark(self) -> int:
        return len(self.log)

    def state(self, model: str) -> str:
        return self.core.slots[model].state

    def role(self, model: str) -> str:
        return self.core.slots[model].role

    def decided(self) -> dict[int, str]:
        return {c.uid: c.outcome for c in self.all_commands() if isinstance(c, ev.Decided)}

    def ask(self, text: str) -> ev.StartInference:
        """Say ``text``, let the tick route it; the turn that hears it."""
        self.say(text)
        self.tick()
        return self.last(ev.StartInference)

    def moved_since(self, mark: int) -> bool:
        """Was any motion commanded since ``mark``?"""
        return any(isinstance(c, ev.ExecuteChunk | ev.StartActionLoop | ev.Retract) for c in self.since(mark))

    # -- common openings -------------------------------------------------
    def start_task(self, text: str = "put the toy in the basket") -> tuple[ev.StartInference, ev.StartActionLoop]:
        """Ask for a task and start it; with the arm away (a task moved it), its retraction
        is reported done first, as the spec has the new task wait for it."""
        self.say(text)
        self.tick()
        turn = self.last(ev.StartInference)
        self.reply(turn, f"[ACT] Okay, I'll {text}. [INST] {text}")
        mark = self.mark()
        self.tick()
        retract = [c for c in self.since(mark) if isinstance(c, ev.Retract)]
        if retract and not any(isinstance(c, ev.StartActionLoop) for c in self.since(mark)):
            self.send(ev.RetractionDone(retract[-1].retraction))
            self.tick()
        loop = self.last(ev.StartActionLoop)
        return turn, loop

    def moving(self, text: str = "put the toy in the basket") -> ev.StartActionLoop:
        """A task started and its first chunk executing."""
        _, loop = self.start_task(text)
        self.feed_chunk(loop)
        return loop

    def feed_chunk(self, loop: ev.StartActionLoop) -> ev.ExecuteChunk:
        request = [c for c in self.all_commands() if isinstance(c, ev.RequestChunk) and c.epoch == loop.epoch][-1]
        self.send(ev.ChunkReady(loop.model, loop.epoch, request.index))
        self.tick()
        return self.last(ev.ExecuteChunk)


def world_event(core: Any, world: Any, rng: Any, bounds: Any, ticks_bias: float | None = None) -> Any:
    """One of the checker's world's enabled events for ``core``: uniform among them, or a tick with
    probability ``ticks_bias`` and otherwise one of the rest. An utterance gets the next id, as
    the checker hands ids out."""
    choices = list(world.enabled(core.view(), core.last_id + 1, bounds))
    if ticks_bias is None:
        event = rng.choice(choices)
    else:
        others = [e for e in choices if not isinstance(e, ev.Tick)]
        event = ev.Tick() if not others or rng.random() < ticks_bias else rng.choice(others)
    if isinstance(event, ev.Utterance):
        core._ids += 1
        event = ev.Utterance(UttId(core.last_id), event.text)
    return event
