"""The two `transitions` pitfalls the issue names, guarded against."""

from __future__ import annotations

import copy
import itertools
import sys

import pytest
from helpers import ScriptedRun
from transitions import Machine, MachineError

from vita_e.fsm import events as ev
from vita_e.fsm.core import _Slot
from vita_e.fsm.machines import attach_machines
from vita_e.fsm.spec import load_spec, load_spec_data, spec_from_data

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


def _probe_class(spec):
    """A model object for attach_machines: every callback the spec names records its call
    (and the state it ran in); every condition answers from ``conditions``."""
    trs = spec.model_machine.transitions + spec.role_machine.transitions
    callbacks = {c for t in trs for c in (*t.prepare, *t.before, *t.after)}
    guards = {c for t in trs for c in (*t.conditions, *t.unless)}

    class Probe:
        name = "I"

        def __init__(self) -> None:
            self.calls: list[tuple[str, str]] = []
            self.errors: list[BaseException] = []
            self.conditions: dict[str, bool] = {}
            self.reenter: str | None = None  # fire this trigger from inside the next callback

    def recorder(cb):
        def method(self):
            self.calls.append((cb, self.state))
            if self.reenter is not None:
                trigger, self.reenter = self.reenter, None
                getattr(self, trigger)()
                self.calls.append((f"{cb} returned", self.state))
        return method

    for cb in callbacks:
        setattr(Probe, cb, recorder(cb))
    for g in guards:
        setattr(Probe, g, lambda self, g=g: self.conditions[g])
    return Probe, sorted(guards)


def _built(probe_cls, spec, state=None, active=True):
    probe = probe_cls()
    model_machine, role_machine = attach_machines(
        probe, spec, active=active, on_exception=lambda *a, **k: probe.errors.append(sys.exc_info()[1]))
    if state is not None:
        model_machine.set_state(state, model=probe)
    return probe, model_machine, role_machine


def _expected(transitions, state, trigger, conditions):
    """What the spec says (state, trigger) does: the first transition whose guards hold."""
    for t in transitions:
        if t.trigger == trigger and state in t.source and all(conditions[c] for c in t.conditions) \
                and not any(conditions[c] for c in t.unless):
            return t
    return None


def _assert_queued(probe_cls, guards):
    """A trigger fired inside a callback runs after the current transition has finished
    (queued=True), not nested in the middle of it."""
    hear = next(t for t in SPEC.model_machine.transitions if t.trigger == "hear" and t.after)
    probe, _, _ = _built(probe_cls, SPEC, hear.source[0])
    probe.conditions = dict.fromkeys(guards, False)
    probe.reenter = "abort"
    probe.hear()
    names = [c for c, _ in probe.calls]
    first = hear.after[0]  # it fires `abort`, which must wait until `hear` is done
    assert names[: len(hear.after) + 1] == [first, f"{first} returned", *hear.after[1:]], names
    assert probe.errors == []


def _prepares(transitions, state, trigger, chosen):
    """`transitions` runs the prepare callbacks of every transition it tries, in order, before
    it checks that one's guards: those of the candidates up to ``chosen`` (all when None)."""
    out = []
    for t in transitions:
        if t.trigger == trigger and state in t.source:
            out += t.prepare
            if t is chosen:
                break
    return out


def _with_every_callback_kind():
    """The spec with a prepare and a before callback on every model transition that has an after
    one, and an unless guard on every one without conditions (the shipped spec uses only after
    and conditions): the machines must carry each kind, in its order."""
    data, _ = load_spec_data()
    data = copy.deepcopy(data)
    for t in data["model_machine"]["transitions"]:
        after = t.get("after")
        if after:
            after = [after] if isinstance(after, str) else after
            t["prepare"], t["before"] = [after[-1]], [after[0]]
        if not t.get("conditions"):
            t["unless"] = ["owns_speech"]
    return spec_from_data(data, "every-callback-kind")


@pytest.mark.parametrize("spec", [SPEC, _with_every_callback_kind()], ids=["shipped", "every_callback_kind"])
def test_machines_are_built_from_the_spec_not_restated(spec):
    """Fire every trigger in every state on machines built by attach_machines and compare what
    they do with the spec: the destination, the callbacks in order, and a refusal (an error to
    on_exception, the state kept) for every trigger the spec does not allow there; and a trigger
    fired from a callback is queued."""
    probe_cls, guards = _probe_class(spec)
    mm, rm = spec.model_machine, spec.role_machine
    # fresh machines start where the spec says, both roles
    for active, role in ((True, "active"), (False, "standby")):
        probe, model_machine, role_machine = _built(probe_cls, spec, active=active)
        assert (probe.state, probe.role) == (mm.initial, role)
        # only the spec's triggers exist (no auto transitions such as to_idle)
        assert set(model_machine.events) == set(spec.model_triggers)
        assert set(role_machine.events) == set(spec.role_triggers)
        assert not any(hasattr(probe, f"to_{s}") for s in spec.model_states + ["active", "standby"])
    checked = 0
    for state, trigger, bits in itertools.product(spec.model_states, spec.model_triggers,
                                                  itertools.product((False, True), repeat=len(guards))):
        conditions = dict(zip(guards, bits, strict=True))
        probe, _, _ = _built(probe_cls, spec, state)
        probe.conditions = conditions
        getattr(probe, trigger)()
        spec_tr = _expected(mm.transitions, state, trigger, conditions)
        where = f"{trigger} in {state} with {conditions}"
        if spec_tr is None:
            allowed = any(trigger == t.trigger and state in t.source for t in mm.transitions)
            if allowed:  # allowed in this state, but no guard holds: nothing but the prepares happens
                assert (probe.state, probe.errors) == (state, []), where
                assert [c for c, _ in probe.calls] == _prepares(mm.transitions, state, trigger, None), where
            else:  # the spec does not allow it here: refused, reported, state kept
                assert probe.state == state, where
                assert len(probe.errors) == 1 and isinstance(probe.errors[0], MachineError), where
        else:
            assert probe.errors == [], where
            assert probe.state == spec_tr.dest, where
            expected_calls = [*_prepares(mm.transitions, state, trigger, spec_tr), *spec_tr.before, *spec_tr.after]
            assert [c for c, _ in probe.calls] == expected_calls, where
        checked += 1
    assert checked >= len(spec.model_states) * len(spec.model_triggers)
    # the role machine: promote/demote in each role
    for role, trigger in itertools.product(["active", "standby"], spec.role_triggers):
        probe, _, _ = _built(probe_cls, spec, active=(role == "active"))
        getattr(probe, trigger)()
        spec_tr = next((t for t in rm.transitions if t.trigger == trigger and role in t.source), None)
        if spec_tr is None:
            assert probe.role == role and len(probe.errors) == 1, (role, trigger)
        else:
            assert (probe.role, probe.errors) == (spec_tr.dest, []), (role, trigger)
    _assert_queued(probe_cls, guards)
