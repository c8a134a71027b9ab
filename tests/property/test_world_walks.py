"""Random walks through the product of everything the checker's world can do.

`vita-e verify` explores its worlds exhaustively, each within its bounds (and
``--deep`` their product at a bound). Here Hypothesis walks the product of
every enrichment at once -- late, second, split and wrong-turn outputs, stale
reports, same-tick utterances, repeated e-stops, faults of any model, two tasks,
three arrivals a tick -- for many more steps than the exhaustive search reaches,
and the spec's monitors judge every step of the real core.
"""

from __future__ import annotations

import random
from dataclasses import replace

from helpers import world_event
from hypothesis import given, settings
from hypothesis import strategies as st

from vita_e.fsm import events as ev
from vita_e.fsm.checker import Explorer
from vita_e.fsm.core import Core
from vita_e.fsm.environment import WORLDS, World
from vita_e.fsm.monitors import Monitor
from vita_e.fsm.spec import load_spec

SPEC = load_spec()
# every enrichment on, the order of commuting arrivals not reduced, three arrivals a tick
PRODUCT = Explorer(SPEC, replace(WORLDS["product"], reduce_order=False, alternate_tasks=False)).bounds


def walk(seed: int, steps: int, ticks_bias: float) -> tuple[list[ev.Event], list]:
    """A walk: at each step the world's enabled events, one picked (a tick with ``ticks_bias``)."""
    rng = random.Random(seed)
    core, monitor, world = Core(SPEC), Monitor(SPEC), World()
    events, violations = [], []
    for _ in range(steps):
        event = world_event(core, world, rng, PRODUCT, ticks_bias)
        commands = core.handle(event)
        violations += monitor.step(event, commands, core.view())
        world = world.after(event, commands, PRODUCT)
        events.append(event)
        if violations:
            break
    return events, violations


@settings(max_examples=300, deadline=None)
@given(seed=st.integers(0, 2**31), steps=st.integers(50, 250), ticks_bias=st.sampled_from([0.2, 0.35, 0.5]))
def test_every_step_of_a_walk_through_the_product_world_satisfies_the_spec(seed, steps, ticks_bias):
    events, violations = walk(seed, steps, ticks_bias)
    assert not violations, (violations[0], [e.to_dict() for e in events[-12:]])


def test_walks_reach_what_the_product_world_is_for():
    """The walks are not vacuous: over a fixed set of seeds they deliver late, second, split and
    wrong-turn outputs, stale reports, repeated e-stops and idle faults, and start both tasks."""
    seen: set[str] = set()
    for seed in range(60):
        core, world = Core(SPEC), World()
        rng = random.Random(seed)
        for _ in range(200):
            event = world_event(core, world, rng, PRODUCT, 0.35)
            view = core.view()
            if isinstance(event, ev.ModelOutput):
                live = core._outputs.get(event.turn)
                if live is None:
                    seen.add("late or second output")
                elif live.model != event.model:
                    seen.add("wrong-turn output")
                elif not event.final:
                    seen.add("split output")
            if isinstance(event, ev.EStop) and view["estop_latched"]:
                seen.add("repeated e-stop")
            if isinstance(event, ev.Fault) and event.model and view["states"][event.model] in ("idle", "speaking"):
                seen.add("idle fault")
            if any(event == report for report, _ in world.stale):
                seen.add("stale report")
            commands = core.handle(event)
            for c in commands:
                if isinstance(c, ev.StartActionLoop):
                    seen.add(f"task {c.instruction}")
            world = world.after(event, commands, PRODUCT)
    assert seen >= {"late or second output", "wrong-turn output", "split output", "repeated e-stop",
                    "idle fault", "stale report", "task pick up the can", "task put the toy in the basket"}, seen


def test_what_the_core_keeps_per_turn_stays_bounded_over_a_long_walk():
    """The core keeps per-turn state (a streaming output's parser, a reply's text, a parsed
    decision) only for turns that can still use it: at most a live turn and a reply to speak per
    model. A streaming output whose rest never came used to be kept forever, so a long session
    grew without bound and the streaming world was infinite."""
    most = {"outputs": 0, "speech_text": 0, "decisions": 0}
    for seed in range(25):
        core, world = Core(SPEC), World()
        rng = random.Random(seed)
        for _ in range(400):
            event = world_event(core, world, rng, PRODUCT, 0.35)
            world = world.after(event, core.handle(event), PRODUCT)
            snap = core.snapshot()
            for name in most:
                most[name] = max(most[name], len(getattr(snap, name)))
    assert most["outputs"] > 0  # the walks stream outputs at all
    assert all(n <= 4 for n in most.values()), most
