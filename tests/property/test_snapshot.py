"""The core's and the monitor's snapshots are their whole state.

The exhaustive checker explores snapshots: a field left out of one (or normalised
in it) is a state the checker never sees. So a fresh core restored from a
snapshot taken anywhere in a random run must do exactly what the original does
from there on, command for command, and a fresh monitor restored from its
snapshot must judge alike. The runs are walks through the checker's richest
world (late, second and split outputs, stale reports, repeated e-stops, faults
of any model), chosen by Hypothesis.
"""

from __future__ import annotations

import random

from helpers import world_event
from hypothesis import given, settings
from hypothesis import strategies as st

from vita_e.fsm import events as ev
from vita_e.fsm.checker import Explorer
from vita_e.fsm.core import CORE_NOT_STATE, Core, CoreState, SlotState
from vita_e.fsm.environment import WORLDS, World
from vita_e.fsm.monitors import Monitor
from vita_e.fsm.spec import load_spec

SPEC = load_spec()
BOUNDS = Explorer(SPEC, WORLDS["product"]).bounds
FOLLOW = 15  # events compared after each restore


def _walk(seed: int, steps: int) -> list[ev.Event]:
    """A random run through the world: the events, as the world offered them."""
    rng = random.Random(seed)
    core, world, events = Core(SPEC), World(), []
    for _ in range(steps):
        event = world_event(core, world, rng, BOUNDS)
        commands = core.handle(event)
        world = world.after(event, commands, BOUNDS)
        events.append(event)
    return events


def _replay(events: list[ev.Event]) -> tuple[Core, Monitor, list[list[ev.Command]], list[list[str]]]:
    core, monitor = Core(SPEC), Monitor(SPEC)
    commands, verdicts = [], []
    for event in events:
        if isinstance(event, ev.Utterance):
            core._ids = max(core._ids, int(event.uid))
        out = core.handle(event)
        commands.append(out)
        verdicts.append([v.invariant for v in monitor.step(event, out, core.view())])
    return core, monitor, commands, verdicts


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31), steps=st.integers(20, 70))
def test_a_core_restored_from_any_snapshot_does_what_the_original_does(seed, steps):
    events = _walk(seed, steps)
    _, _, commands, _ = _replay(events)
    core = Core(SPEC)
    reused = Core(SPEC)  # like the checker's: restored again and again, whatever it held before
    for k, event in enumerate(events):
        if isinstance(event, ev.Utterance):
            core._ids = max(core._ids, int(event.uid))
        core.handle(event)
        snap = core.snapshot()
        assert isinstance(snap, CoreState) and hash(snap) == hash(core.snapshot())
        for restored in (Core(SPEC), reused):
            restored.restore(snap, core.last_id)
            assert restored.snapshot() == snap
            for j, later in enumerate(events[k + 1:k + 1 + FOLLOW], k + 1):
                if isinstance(later, ev.Utterance):
                    restored._ids = max(restored._ids, int(later.uid))
                assert restored.handle(later) == commands[j], (k, j, later)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31), steps=st.integers(20, 60))
def test_a_monitor_restored_from_any_snapshot_judges_like_the_original(seed, steps):
    events = _walk(seed, steps)
    _, _, commands, verdicts = _replay(events)
    replay_core, monitor = Core(SPEC), Monitor(SPEC)
    reused = Monitor(SPEC)  # restored again and again, like the checker's
    views = []
    for event in events:
        if isinstance(event, ev.Utterance):
            replay_core._ids = max(replay_core._ids, int(event.uid))
        replay_core.handle(event)
        views.append(replay_core.view())
    for k, (event, out) in enumerate(zip(events, commands, strict=True)):
        monitor.step(event, out, views[k])
        snap = monitor.snapshot()
        for restored in (Monitor(SPEC), reused):
            restored.restore(snap)
            assert restored.snapshot() == snap
            for j in range(k + 1, min(len(events), k + 1 + FOLLOW)):
                got = [v.invariant for v in restored.step(events[j], commands[j], views[j])]
                assert got == verdicts[j], (k, j, events[j])


def test_every_attribute_of_the_core_is_in_its_snapshot_or_declared_not_state():
    core = Core(SPEC)
    state = {f"_{f}" for f in CoreState._fields if f != "slots"}
    assert set(vars(core)) - CORE_NOT_STATE == state, "a Core attribute is neither state nor declared not-state"
    for slot in core.slots.values():
        fields = {k for k, v in vars(slot).items() if not callable(v) and k != "core"}
        assert fields == set(SlotState._fields), "a model slot attribute is missing from SlotState"


def test_the_snapshot_keeps_ages_as_they_are():
    """A turn's deadline age is state: a snapshot must not reset it (a stale age would go unseen)."""
    core = Core(SPEC)
    core.handle(ev.Utterance(1, "hi"))
    core.handle(ev.Tick())
    core.handle(ev.Tick())
    thinking = next(s for s in core.slots.values() if s.state == "thinking")
    thinking.age = 3
    thinking.state = "idle"  # even where the age should not matter, the snapshot says what it is
    assert any(s.age == 3 for s in core.snapshot().slots)


def test_a_monitor_snapshot_does_not_depend_on_the_order_its_obligations_opened():
    """Two runs that owe the same responses are one state to the checker, whichever obligation
    opened first (else it explores the same state twice, or more)."""
    inv = next(i for i in SPEC.invariants if i.kind == "bounded_response")
    snaps = []
    for keys in ((7, 3, 5), (5, 7, 3), (3, 5, 7)):
        monitor = Monitor(SPEC)
        monitor.obligations = {inv.id: {k: 0 for k in keys}}
        snaps.append(monitor.snapshot())
    assert snaps[0] == snaps[1] == snaps[2]
    two = []
    for keys in ((7, 3), (3, 7)):
        monitor = Monitor(SPEC)
        monitor.obligations = {inv.id: {k: 1 for k in keys}}
        two.append(monitor.snapshot())
    assert two[0] == two[1]
