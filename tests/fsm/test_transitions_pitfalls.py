"""The two `transitions` pitfalls the issue names, guarded against."""

from __future__ import annotations

import pytest
from helpers import ScriptedRun
from transitions import Machine

from vita_e.fsm import events as ev
from vita_e.fsm.core import _Slot
from vita_e.fsm.machines import attach_machines, model_machine_config
from vita_e.fsm.spec import load_spec

SPEC = load_spec()


class _Model:
    name = "I"

    def __init__(self) -> None:
        self.queued_ran = False

    def boom(self) -> None:
        # queue a second trigger from inside a callback, then raise
        self.release()
        raise RuntimeError("callback failed")


def _machine(on_exception):
    model = _Model()
    config = {"states": ["idle", "thinking", "speaking"], "initial": "thinking",
              "transitions": [{"trigger": "respond", "source": "thinking", "dest": "speaking", "after": "boom"},
                              {"trigger": "release", "source": "speaking", "dest": "idle"}]}
    Machine(model=model, queued=True, auto_transitions=False, on_exception=on_exception, **config)
    return model


def test_without_on_exception_a_queued_trigger_is_lost():
    model = _machine(None)
    with pytest.raises(RuntimeError):
        model.respond()
    assert model.state == "speaking"  # the queued `release` was silently dropped


def test_with_on_exception_the_queued_trigger_still_runs():
    errors = []
    model = _machine(lambda *a, **k: errors.append(1))
    model.respond()
    assert errors == [1]
    assert model.state == "idle"  # `release` ran after the failing callback


def test_core_machines_are_queued_with_an_exception_handler():
    class Probe:
        name = "I"

    seen = []
    model_machine, role_machine = attach_machines(Probe(), SPEC, active=True, on_exception=lambda *a: seen.append(a))
    assert model_machine.has_queue and role_machine.has_queue
    assert model_machine.on_exception and role_machine.on_exception


def test_a_raising_callback_cannot_lose_a_halt(monkeypatch):
    run = ScriptedRun(check=False)
    run.moving()
    stop = run.ask("stop!")
    original = _Slot.stop_action

    def raising(self):
        original(self)
        raise RuntimeError("injected callback failure")

    monkeypatch.setattr(_Slot, "stop_action", raising)
    # preempting the acting model fires the raising callback in the middle of the HALT
    # reaction; everything after it, and every other item of the tick, must still happen
    run.reply(stop, "[HALT] Stopping.")
    later = run.say("what do you see?")
    run.tick()
    commands = run.log[-1][1]
    assert ev.Halt(1, "halt") in commands
    assert any(isinstance(c, ev.FaultRecorded) and "injected" in c.reason for c in commands)
    assert run.decided()[2] == "halted"
    assert run.role("II") == "active" and run.core.view()["halt_latched"]
    assert any(isinstance(c, ev.StartInference) and c.uid == later for c in commands)
    assert run.core.view()["robot"] == "still"


def test_a_raising_callback_inside_the_halt_reaction_still_stops(monkeypatch):
    run = ScriptedRun(check=False)
    loop = run.moving()
    stop = run.ask("stop!")
    monkeypatch.setattr(_Slot, "queue_speech", lambda self: (_ for _ in ()).throw(RuntimeError("tts down")))
    run.reply(stop, "[HALT] Stopping.")
    run.tick()
    commands = run.log[-1][1]
    assert ev.Halt(1, "halt") in commands
    assert ev.CancelActionLoop("I", loop.epoch) in commands
    assert run.core.view()["halt_latched"]
    # and nothing moves afterwards
    mark = run.mark()
    run.send(ev.ChunkReady("I", loop.epoch, 99))
    run.tick(3)
    assert not any(isinstance(c, ev.ExecuteChunk) for c in run.since(mark))


def test_machines_are_built_from_the_spec_not_restated():
    config = model_machine_config(SPEC)
    assert config["states"] == SPEC.model_states
    assert [t["trigger"] for t in config["transitions"]] == [t.trigger for t in SPEC.model_machine.transitions]
