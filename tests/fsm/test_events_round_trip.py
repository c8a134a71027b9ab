"""Every event and command kind survives its JSON form (traces are written and read in it):
``vita-e trace check`` reads back what a run wrote, whatever kinds that run happened to use."""

from __future__ import annotations

import json
import random
import typing

import pytest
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



@pytest.mark.parametrize(("read", "data", "message"), [
    (ev.event_from_dict, "tick", "event must be an object, got str"),
    (ev.command_from_dict, ["halt"], "command must be an object, got list"),
    (ev.event_from_dict, {"kind": "teleport"}, "unknown event kind 'teleport'"),
    (ev.event_from_dict, {"kind": "tick", "when": 3}, "event 'tick' has unknown field(s) ['when']"),
    (ev.command_from_dict, {"kind": "halt", "category": 1, "reason": "x", "speed": 2},
     "command 'halt' has unknown field(s) ['speed']"),
    (ev.event_from_dict, {"kind": "utterance", "text": "hi"}, "event 'utterance': "),
    (ev.command_from_dict, {"kind": "halt"}, "command 'halt': "),
])
def test_a_bad_record_is_refused_with_what_is_wrong(read, data, message):
    """Traces and wire messages are read with these: a bad record is one ValueError naming the
    record's kind and what is wrong with it, never a TypeError from deep inside."""
    with pytest.raises(ValueError) as exc:
        read(data)
    assert str(exc.value).startswith(message), str(exc.value)
    assert "\n" not in str(exc.value)
