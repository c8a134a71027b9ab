"""A deployment's deadlines: the range the spec allows, and the invariant bounds that follow them."""

from __future__ import annotations

import pytest
import yaml

from vita_e.fsm.spec import DEFAULT_SPEC_PATH, SpecError, load_spec, spec_from_data

SPEC = load_spec()
# the bounds the shipped spec writes in terms of a deadline, and how
FOLLOWING = {"input_decided": lambda d, c: d, "never_without_a_plan": lambda d, c: c - 1}


def test_the_range_holds_both_of_its_ends():
    pairs = SPEC.deployment.combinations()
    decision, chunk = SPEC.deployment.decision_deadline_ticks, SPEC.deployment.chunk_deadline_ticks
    assert len(pairs) == (decision.max - decision.min + 1) * (chunk.max - chunk.min + 1)
    assert (decision.min, chunk.min) in pairs and (decision.max, chunk.max) in pairs


@pytest.mark.parametrize(("decision", "chunk"), SPEC.deployment.combinations())
def test_the_bounds_written_in_terms_of_a_deadline_follow_it(decision, chunk):
    deployed = SPEC.with_deadlines(decision, chunk)
    assert (deployed.timing.decision_deadline_ticks, deployed.timing.chunk_deadline_ticks) == (decision, chunk)
    bounds = {inv.id: inv.within_ticks for inv in deployed.invariants}
    for inv_id, bound in FOLLOWING.items():
        assert bounds[inv_id] == bound(decision, chunk), inv_id
    own = {inv.id: inv.within_ticks for inv in SPEC.invariants}
    assert {k: v for k, v in bounds.items() if k not in FOLLOWING} == {k: v for k, v in own.items()
                                                                       if k not in FOLLOWING}


def test_the_shipped_bounds_are_the_shipped_deadlines():
    bounds = {inv.id: inv.within_ticks for inv in SPEC.invariants}
    d, c = SPEC.timing.decision_deadline_ticks, SPEC.timing.chunk_deadline_ticks
    assert {k: bounds[k] for k in FOLLOWING} == {k: f(d, c) for k, f in FOLLOWING.items()}


@pytest.mark.parametrize(("decision", "chunk", "field"), [
    (SPEC.deployment.decision_deadline_ticks.max + 1, None, "timing.decision_deadline_ticks"),
    (None, SPEC.deployment.chunk_deadline_ticks.max + 1, "timing.chunk_deadline_ticks"),
])
def test_a_deadline_outside_the_range_is_refused(decision, chunk, field):
    with pytest.raises(SpecError, match=field.replace(".", r"\.")):
        SPEC.with_deadlines(decision, chunk)


def test_a_range_of_one_tick_loads():
    data = yaml.safe_load(DEFAULT_SPEC_PATH.read_text())
    data["timing"]["decision_slow_ticks"] = data["timing"]["decision_deadline_ticks"] = 1
    data["deployment"]["decision_deadline_ticks"] = {"min": 1, "max": 1}
    spec = spec_from_data(data, "<one tick>")
    assert spec.deployment.decision_deadline_ticks.values() == range(1, 2)


def test_a_spec_that_leaves_out_the_stops_gets_the_measured_ones():
    """Stop categories and stopping times a spec leaves out are the shipped spec's: the causes'
    IEC 60204-1 categories and the arm's measured stopping table (docs/robot.md)."""
    data = yaml.safe_load(DEFAULT_SPEC_PATH.read_text(encoding="utf-8"))
    shipped = (dict(data["timing"]["stop_category"]), dict(data["timing"]["stop_ticks"]))
    del data["timing"]["stop_category"], data["timing"]["stop_ticks"]
    timing = spec_from_data(data, "a spec without stops").timing
    assert (timing.stop_category.model_dump(), timing.stop_ticks.model_dump()) == shipped
    assert [timing.stop_ticks.of(c) for c in (0, 1, 2)] == [1, 7, 7]
