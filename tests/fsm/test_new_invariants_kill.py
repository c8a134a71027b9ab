"""Each invariant added for the robot, for decision provenance and for deadline lower bounds
kills a fault that the other invariants let through, found by the exhaustive checker.

Faults are planted by monkeypatching the core (a fault standing in for an engineer's
mistake) or by mutating the spec; every test first shows the fault-free world holds
for the invariant in question (the default test does that for all of them).
"""

from __future__ import annotations

import copy

from vita_e.fsm import core as core_module
from vita_e.fsm.checker import check
from vita_e.fsm.environment import WORLDS
from vita_e.fsm.spec import load_spec, load_spec_data, spec_from_data

SPEC = load_spec()
DATA, _ = load_spec_data()


def _violated(spec, world: str, first: bool = True) -> set[str]:
    """The invariants violated in ``world`` (``first``: stop at the first violation found)."""
    result = check(spec, WORLDS[world], stop_at_first=first)
    return {k for k, v in result.invariants.items() if v != "holds"}


def _only(spec, invariant: str):
    """The spec judged by one invariant alone: the search stops at that invariant's first violation."""
    return spec.model_copy(update={"invariants": [i for i in spec.invariants if i.id == invariant]})


def _mutant(fn) -> object:
    data = copy.deepcopy(DATA)
    fn(data)
    return spec_from_data(data, "mutant")


def test_decision_provenance_kills_a_late_output_credited_to_the_current_turn(monkeypatch):
    """Output looked up by the model's live turn instead of by its own turn: a cancelled
    turn's late [ACT] moves the robot for the model's new turn."""
    original = core_module.Core._on_model_output

    def by_model(self, event):
        live = self.slots[event.model].turn
        if live is not None and event.turn != live:
            event = type(event)(event.model, live, event.text, event.final)
        return original(self, event)

    monkeypatch.setattr(core_module.Core, "_on_model_output", by_model)
    assert "decision_provenance" in _violated(SPEC, "turns")


def test_decision_provenance_kills_a_task_started_with_a_stale_instruction(monkeypatch):
    """stop_action forgets to drop the task: the next [ACT] starts the previous instruction."""
    def keep_instruction(self):
        if self.epoch is not None:
            self.core._emit(core_module.ev.CancelActionLoop(self.name, self.epoch))
        self.epoch = None
        self.chunk_wait = None

    monkeypatch.setattr(core_module._Slot, "stop_action", keep_instruction)
    assert "decision_provenance" in _violated(SPEC, "base")


def test_a_reset_that_restarts_the_previous_task_is_killed(monkeypatch):
    """The e-stop reset resumes the task the e-stop interrupted (the slot keeps its instruction
    through the stop, and releasing the latch starts it again): the robot moves after a reset
    that nobody asked to move it. The issue measured that only one reference trace caught it."""
    def keep_instruction(self):
        if self.epoch is not None:
            self.core._emit(core_module.ev.CancelActionLoop(self.name, self.epoch))
        self.epoch = None
        self.chunk_wait = None

    def clear_and_resume(core, ctx):
        core._estop_latched = False
        active = core.slots[core.active()]
        if active.instruction:
            active.start_action()

    monkeypatch.setattr(core_module._Slot, "stop_action", keep_instruction)
    monkeypatch.setitem(core_module._GLOBAL_EFFECTS, "latch.clear_estop", clear_and_resume)
    assert _violated(SPEC, "base") & {"decision_provenance", "stop_holds", "one_driver", "well_formed"}


def test_deadline_not_early_kills_a_turn_age_off_by_one(monkeypatch):
    """A turn's age starts at 1 instead of 0: every decision deadline comes one tick early, for a
    model that does owe a decision (so no_spurious_fault and input_decided are content)."""
    def age_from_one(self):
        self.turn = self.uid = None
        self.age = 1

    monkeypatch.setattr(core_module._Slot, "clear_turn", age_from_one)
    violated = _violated(SPEC, "base", first=False)
    assert "deadline_not_early" in violated
    assert "no_spurious_fault" not in violated and "input_decided" not in violated


def test_halt_rests_robot_kills_a_halt_that_keeps_the_power_on():
    """[HALT] commanding category 2: the arm comes to rest, but powered (not a category-1 stop)."""
    mutant = _mutant(lambda d: d["timing"]["stop_category"].__setitem__("halt", 2))
    assert "halt_rests_robot" in _violated(_only(mutant, "halt_rests_robot"), "base")
    # a Halt command of any category was enough for halt_stops_motion
    assert "halt_stops_motion" not in _violated(_only(mutant, "halt_stops_motion"), "base")


def test_estop_rests_robot_kills_a_slow_estop():
    mutant = _mutant(lambda d: d["timing"]["stop_ticks"].__setitem__("cat0", 3))
    assert "estop_rests_robot" in _violated(mutant, "base")


def test_stop_holds_kills_motion_after_a_stop(monkeypatch):
    """A Halt that leaves the action loop running (the loop is not cancelled, the latch not set):
    its next chunk moves the arm after the stop."""
    def halt_only(self, category, reason):
        self._emit(core_module.ev.Halt(category, reason))
        self._robot = "still"

    monkeypatch.setattr(core_module.Core, "_halt", halt_only)
    mutant = _mutant(lambda d: [r.__setitem__("do", [e for e in r["do"] if e not in ("other.preempt", "latch.set_halt")])
                                for r in d["reactions"] if r["id"] == "halt_by_standby"])
    assert "stop_holds" in _violated(_only(mutant, "stop_holds"), "base")


def test_retract_before_new_task_is_exercised_by_stale_retraction_reports():
    """Without the retraction_current guard a stale RetractionDone starts the new task while the
    robot still retracts: only a world with stale reports shows it."""
    mutant = _mutant(lambda d: [r["conditions"].remove("retraction_current")
                                for r in d["reactions"] if r["id"] == "retraction_finished"])
    assert not _violated(mutant, "base")
    assert "retract_before_new_task" in _violated(_only(mutant, "retract_before_new_task"), "faults")
