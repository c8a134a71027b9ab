"""Every event and command kind survives its JSON form (traces are written and read in it):
``vita-e trace check`` reads back what a run wrote, whatever kinds that run happened to use."""

from __future__ import annotations

import json
import random
import typing

from helpers import world_event

from vita_e.fsm import events as ev
from vita_e.fsm.checker import Explorer
from vita_e.fsm.core import Core
from vita_e.fsm.environment import WORLDS, World
from vita_e.fsm.spec import load_spec

SPEC = load_spec()
BOUNDS = Explorer(SPEC, WORLDS["product"]).bounds


def _kinds(union: typing.Any) -> set[str]:
    return {cls.kind for cls in typing.get_args(union)}


def test_every_event_and_command_kind_round_trips_through_json():
    events: dict[str, ev.Event] = {}
    commands: dict[str, ev.Command] = {}
    for seed in range(200):  # walks of the richest world until every kind has occurred
        rng = random.Random(seed)
        core, world = Core(SPEC), World()
        for _ in range(150):
            event = world_event(core, world, rng, BOUNDS)
            out = core.handle(event)
            events.setdefault(event.kind, event)
            for c in out:
                commands.setdefault(c.kind, c)
            world = world.after(event, out, BOUNDS)
        if set(events) == _kinds(ev.Event) and set(commands) == _kinds(ev.Command):
            break
    assert set(events) == _kinds(ev.Event) and set(commands) == _kinds(ev.Command)
    for event in events.values():
        assert ev.event_from_dict(json.loads(json.dumps(event.to_dict()))) == event, event
    for command in commands.values():
        assert ev.command_from_dict(json.loads(json.dumps(command.to_dict()))) == command, command
