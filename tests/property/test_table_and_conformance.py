"""h2-style exhaustive table test, and conformance of implementation traces to the spec."""

from __future__ import annotations

import itertools
import random

import pytest

from vita_e.fsm import events as ev
from vita_e.fsm.checker import Explorer
from vita_e.fsm.core import (
    ChunkId,
    Core,
    CoreState,
    EpochId,
    RetractionId,
    SlotState,
    StreamId,
    TurnId,
    UttId,
)
from vita_e.fsm.environment import EnvBounds, World
from vita_e.fsm.machines import transition_table
from vita_e.fsm.spec import load_spec

SPEC = load_spec()
STATES = SPEC.model_states


def _slot(name: str, state: str, active: bool, base: int) -> tuple:
    thinking = state == "thinking"
    acting = state == "acting"
    return SlotState(name, state, "active" if active else "standby",
                     TurnId(base + 1) if thinking else None, UttId(base + 2) if thinking else None, 0, None,
                     EpochId(base + 3) if acting else None,
                     "pick up the can" if state in ("acting", "retracting") else None, 0 if acting else None)


def _snapshot(sa: str, sb: str, active: str, robot: str, halt: bool, estop: bool, speech: str | None,
              away: bool = False):
    slots = {"I": _slot("I", sa, active == "I", 10), "II": _slot("II", sb, active == "II", 20)}
    ordered = (slots[active], slots["II" if active == "I" else "I"])
    outputs = tuple((v.turn, v.name, "") for v in ordered if v.turn is not None)
    stream = StreamId(40) if speech else None
    last = (EpochId(13), ChunkId(41)) if robot == "moving" and sa == "acting" else None
    retraction = RetractionId(42) if robot == "retracting" else None
    return CoreState(ordered, (), (), (), outputs, stream, speech, robot, last, retraction, halt, estop, None,
                     away or robot == "moving")  # a moving arm is away; a still one either


def _events(core: Core) -> list[ev.Event]:
    """One event of every kind, aimed at what is current, plus stale ones."""
    out: list[ev.Event] = [ev.Utterance(99, "hi"), ev.EStop(), ev.EStopReset(), ev.Fault(None, "robot"),
                           ev.SpeechFinished(40), ev.SpeechFinished(77), ev.RetractionDone(42),
                           ev.RetractionDone(78)]
    for name, slot in core.slots.items():
        out += [ev.Fault(name, "raised"), ev.ChunkReady(name, 13 if name == "I" else 23, 41),
                ev.ChunkReady(name, 79, 80), ev.ChunkExecuted(name, 13, 41), ev.TaskComplete(name, 13, "done"),
                ev.TaskComplete(name, 23, "done")]
        turn = slot.turn if slot.turn is not None else 81
        for text in ("[RES] hi", "[ACT] ok [INST] pick up the can", "[HALT] stop", "[END] done", "[IGN]",
                     "garbage", "[ACT] ok", "[RES] par"):
            out.append(ev.ModelOutput(name, turn, text, text != "[RES] par"))
    return out


COMBOS = list(itertools.product(STATES, STATES, ("I", "II"), ("still", "moving", "retracting"),
                                (False, True), (False, True), (None, "I", "II"), (False, True)))


@pytest.mark.parametrize("chunk", range(8))
def test_every_state_and_every_event_has_a_defined_outcome(chunk):
    core = Core(SPEC)
    for combo in COMBOS[chunk::8]:
        snap = _snapshot(*combo)
        core.restore(snap, 100)
        for event in _events(core):
            core.restore(snap, 100)
            first = core.handle(event)  # must not raise
            after_tick = core.handle(ev.Tick())  # applies whatever was queued; must not raise
            outcome = first + after_tick
            assert core.view()["pending"] == 0
            if not isinstance(event, ev.Tick):
                assert any(isinstance(c, ev.Applied | ev.Dropped) for c in outcome) or (
                    isinstance(event, ev.ModelOutput) and not event.final), (combo, event, outcome)
            roles = sorted(s.role for s in core.slots.values())
            assert roles == ["active", "standby"], (combo, event)


def _allowed() -> tuple[dict, set]:
    table = transition_table(SPEC)
    roles = {(src, t.trigger, t.dest) for t in SPEC.role_machine.transitions for src in t.source}
    return table, roles


@pytest.mark.parametrize("seed", range(6))
def test_every_transition_in_an_implementation_trace_is_allowed_by_the_spec(seed):
    rng = random.Random(seed)
    table, role_moves = _allowed()
    explorer = Explorer(SPEC, EnvBounds(events_per_tick=2))
    core = explorer.core
    core.transition_log = []
    world = World()
    fired = 0
    for uid in range(1, 3001):
        view = core.view()
        choices = list(world.enabled(view, uid, explorer.bounds))
        event = rng.choice(choices)
        before = {n: (s.state, s.role) for n, s in core.slots.items()}
        core.transition_log.clear()
        commands = core.handle(event)
        world = world.after(event, commands, explorer.bounds)
        # every logged trigger is a transition of the spec's machines
        for model, trigger, (s0, r0), (s1, r1) in core.transition_log:
            fired += 1
            if trigger in SPEC.role_triggers:
                assert (r0, trigger, r1) in role_moves and s0 == s1, (model, trigger, s0, r0, s1, r1)
            else:
                dests = {d for d, _, _ in table.get((s0, trigger), [])}
                assert s1 in dests and r0 == r1, (model, trigger, s0, s1, dests)
        # and they explain every change of state: nothing moved a machine behind its back
        for name, slot in core.slots.items():
            chain = [entry for entry in core.transition_log if entry[0] == name]
            expected = chain[-1][3] if chain else before[name]
            assert (slot.state, slot.role) == expected
            for a, b in itertools.pairwise(chain):
                assert a[3] == b[2]
            if chain:
                assert chain[0][2] == before[name]
    assert fired > 500


def test_the_transition_table_is_the_spec_s_model_machine_and_nothing_more():
    """The table the conformance test and the diagram read off a built machine: exactly the
    spec's transitions, each with its guards on the right side (conditions, unless), and no
    transition `transitions` would add by itself (auto transitions such as to_idle)."""
    expected: dict = {}
    for t in SPEC.model_machine.transitions:
        for source in t.source:
            expected.setdefault((source, t.trigger), []).append((t.dest, tuple(t.conditions), tuple(t.unless)))
    assert transition_table(SPEC) == expected
    assert any(unless for rows in expected.values() for _, _, unless in rows)  # both sides are exercised
    assert any(conds for rows in expected.values() for _, conds, _ in rows)
