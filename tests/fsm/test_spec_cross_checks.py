"""Every cross-reference check of the spec loader, one bad spec each: the loader names the field
path and the bad value (the CLI prints that line and exits 2; test_spec_errors shows the line).
A check that stopped checking would let a user's typo through as a silently different spec.
Also: what the checks must accept (every declared value of a closed list)."""

from __future__ import annotations

import copy
from collections.abc import Callable
from typing import Any

import pytest

from vita_e.fsm.spec import SpecError, load_spec_data, spec_from_data

DATA, _ = load_spec_data()


def _first(items: list[dict[str, Any]], **match: Any) -> int:
    return next(i for i, x in enumerate(items) if all(x.get(k) == v for k, v in match.items()))


LEADS = _first(DATA["invariants"], kind="leads_to")
BOUNDED = _first(DATA["invariants"], kind="bounded_response")
ALWAYS = _first(DATA["invariants"], kind="always")


def _set(path: str, value: Any) -> Callable[[dict[str, Any]], None]:
    """Set ``a.b[2].c`` in the data (lists are made where the key is missing)."""
    def apply(d: dict[str, Any]) -> None:
        *parents, last = path.replace("]", "").replace("[", ".").split(".")
        node: Any = d
        for key in parents:
            node = node[int(key)] if key.isdigit() else node[key]
        node[int(last) if last.isdigit() else last] = value
    return apply


def _tokens_without(decision: str) -> Callable[[dict[str, Any]], None]:
    def apply(d: dict[str, Any]) -> None:
        d["control_language"]["tokens"] = [t for t in d["control_language"]["tokens"]
                                           if t["decision"] != decision]
    return apply


def _append(path: str, item: Any) -> Callable[[dict[str, Any]], None]:
    def apply(d: dict[str, Any]) -> None:
        node: Any = d
        for key in path.split("."):
            node = node[key]
        node.append(copy.deepcopy(item) if not callable(item) else item(d))
    return apply


def _swap_first_priorities(d: dict[str, Any]) -> None:
    d["priorities"][0], d["priorities"][1] = d["priorities"][1], d["priorities"][0]


BAD: dict[str, tuple[Callable[[dict[str, Any]], None], str, str]] = {
    "model transition: unknown source": (_set("model_machine.transitions.0.source", ["flying"]),
                                         "model_machine.transitions[0].source[0]", "flying"),
    "model transition: unknown guard in conditions": (_set("model_machine.transitions.0.conditions", ["lucky"]),
                                                      "model_machine.transitions[0].conditions[0]", "lucky"),
    "model transition: unknown guard in unless": (_set("model_machine.transitions.0.unless", ["lucky"]),
                                                  "model_machine.transitions[0].unless[0]", "lucky"),
    "model transition: unknown prepare callback": (_set("model_machine.transitions.0.prepare", ["dance"]),
                                                   "model_machine.transitions[0].prepare[0]", "dance"),
    "model transition: unknown before callback": (_set("model_machine.transitions.0.before", ["dance"]),
                                                  "model_machine.transitions[0].before[0]", "dance"),
    "model transition: unknown after callback": (_set("model_machine.transitions.0.after", ["dance"]),
                                                 "model_machine.transitions[0].after[0]", "dance"),
    "role transition: a guard": (_set("role_machine.transitions.0.conditions", ["turn_current"]),
                                 "role_machine.transitions[0].conditions[0]", "turn_current"),
    "role transition: a callback": (_set("role_machine.transitions.0.after", ["start_turn"]),
                                    "role_machine.transitions[0].after[0]", "start_turn"),
    "initial state unknown": (_set("model_machine.initial", "asleep"), "model_machine.initial", "asleep"),
    "model state without a mode": (_set("model_machine.states.0.mode", None), "model_machine.states[0].mode",
                                   "mode"),
    "a third role": (_append("role_machine.states", {"name": "observer"}), "role_machine.states", "observer"),
    **{f"no token for {d}": (_tokens_without(d), "control_language.tokens", d)
       for d in ("respond", "act", "halt", "end", "ignore")},
    "delimiter not a token": (_set("control_language.instruction_delimiter", "[DO]"),
                              "control_language.instruction_delimiter", "[DO]"),
    "duplicate token": (_append("control_language.tokens", {"token": "[RES]", "decision": "respond"}),
                        "control_language.tokens[6].token", "[RES]"),
    "e-stop not the highest priority": (_swap_first_priorities, "priorities[0]",
                                        f"the e-stop input must have the highest priority: {DATA['priorities'][1]!r}"),
    "unknown priority pattern": (_set("priorities.1", "whim"), "priorities[1]", "whim"),
    "duplicate priority": (_append("priorities", lambda d: d["priorities"][1]), "priorities", "duplicate"),
    "duplicate reaction id": (_append("reactions", lambda d: copy.deepcopy(d["reactions"][0])),
                              f"reactions[{len(DATA['reactions'])}].id", DATA["reactions"][0]["id"]),
    "reaction: unknown event kind": (_set("reactions.0.event", "telepathy"), "reactions[0].event[0]", "telepathy"),
    "reaction: pattern without a priority": (_set("reactions.0.pattern", "whim"), "reactions[0].pattern", "whim"),
    "reaction: unknown self_in state": (_set("reactions.0.self_in", ["asleep"]), "reactions[0].self_in[0]",
                                        "asleep"),
    "reaction: unknown other_in state": (_set("reactions.0.other_in", ["asleep"]), "reactions[0].other_in[0]",
                                         "asleep"),
    "reaction: unknown guard in conditions": (_set("reactions.0.conditions", ["lucky"]),
                                              "reactions[0].conditions[0]", "lucky"),
    "reaction: unknown guard in unless": (_set("reactions.0.unless", ["lucky"]), "reactions[0].unless[0]", "lucky"),
    "reaction: effect on an unknown target": (_set("reactions.0.do", ["neighbour.halt"]), "reactions[0].do[0]",
                                              "neighbour.halt"),
    "duplicate invariant id": (_append("invariants", lambda d: copy.deepcopy(d["invariants"][ALWAYS])),
                               f"invariants[{len(DATA['invariants'])}].id", DATA["invariants"][ALWAYS]["id"]),
    "always without holds": (_set(f"invariants.{ALWAYS}.holds", None), f"invariants[{ALWAYS}].holds",
                             "required for kind always"),
    "bounded response: unknown trigger": (_set(f"invariants.{BOUNDED}.trigger", "moon_rises"),
                                          f"invariants[{BOUNDED}].trigger", "moon_rises"),
    "bounded response: unknown response": (_set(f"invariants.{BOUNDED}.response", "moon_sets"),
                                           f"invariants[{BOUNDED}].response", "moon_sets"),
    "leads-to: unknown source": (_set(f"invariants.{LEADS}.source", "dreaming"), f"invariants[{LEADS}].source",
                                 "dreaming"),
    "leads-to: unknown target": (_set(f"invariants.{LEADS}.target", "dreaming"), f"invariants[{LEADS}].target",
                                 "dreaming"),
    "leads-to: unknown event excluded": (_set(f"invariants.{LEADS}.without", ["utterance"]),
                                         f"invariants[{LEADS}].without[0]", "utterance"),
    # the timing and the deployment ranges against each other
    "decision warning after its deadline": (_set("timing.decision_slow_ticks", 5), "timing.decision_slow_ticks",
                                            "past decision_deadline_ticks (4)"),
    "chunk warning after its deadline": (_set("timing.chunk_slow_ticks", 5), "timing.chunk_slow_ticks",
                                         "past chunk_deadline_ticks (4)"),
    "deployment range min above max": (_set("deployment.decision_deadline_ticks", {"min": 8, "max": 4}),
                                       "deployment.decision_deadline_ticks", "min above max: '8..4'"),
    "deployment range below the warning": (_set("deployment.chunk_deadline_ticks", {"min": 3, "max": 6}),
                                           "deployment.chunk_deadline_ticks", "starts below chunk_slow_ticks (4): '3..6'"),
    "deployment chunk deadline not under the chunk": (_set("deployment.chunk_deadline_ticks", {"min": 4, "max": 16}),
                                                      "deployment.chunk_deadline_ticks", "not under chunk_size (16)"),
    "bound neither a number nor a timing field": (
        _set(f"invariants.{BOUNDED}.within_ticks", "2 * decision_deadline_ticks"),
        f"invariants[{BOUNDED}].within_ticks", "expected a timing field"),
    "bound that does not parse": (_set(f"invariants.{BOUNDED}.within_ticks", "decision_deadline_ticks +"),
                                  f"invariants[{BOUNDED}].within_ticks", "decision_deadline_ticks +"),
    "invalid field inside a list": (_set("model_machine.states.1.mode", 7), "model_machine.states[1].mode", "7"),
    "missing field": (lambda d: d["timing"].pop("chunk_size"), "timing.chunk_size", "Field required"),
    "invariants not a list": (_set("invariants", 5), "invariants", "5"),
}


@pytest.mark.parametrize("name", BAD)
def test_each_cross_check_names_the_field_and_the_value(name):
    mutate, field, value = BAD[name]
    data = copy.deepcopy(DATA)
    mutate(data)
    with pytest.raises(SpecError) as exc:
        spec_from_data(data, "bad.yaml")
    message = str(exc.value)
    assert "\n" not in message and "bad.yaml" in message
    assert field in message and str(value) in message, message


def test_the_top_level_must_be_a_mapping():
    with pytest.raises(SpecError, match=r"^bad.yaml: \(top level\): expected a mapping, got list$"):
        spec_from_data([DATA], "bad.yaml")


def test_a_spec_path_that_is_a_folder_is_one_clear_line(tmp_path):
    with pytest.raises(SpecError, match=r"cannot read \(IsADirectoryError\)$"):
        load_spec_data(tmp_path)


def test_an_empty_list_field_may_be_written_as_null():
    data = copy.deepcopy(DATA)
    index = _first(data["model_machine"]["transitions"], conditions="owns_speech")
    data["model_machine"]["transitions"][index]["conditions"] = None
    data["reactions"][0]["unless"] = None
    spec = spec_from_data(data, "ok.yaml")
    assert spec.model_machine.transitions[index].conditions == []
    assert spec.reactions[0].unless == []


@pytest.mark.parametrize("kinds", [["estop"], ["estop_reset"], ["fault"], ["estop", "estop_reset", "fault"]])
def test_a_leads_to_may_exclude_any_environment_event(kinds):
    data = copy.deepcopy(DATA)
    data["invariants"][LEADS]["without"] = kinds
    assert spec_from_data(data, "ok.yaml").invariants[LEADS].without == kinds


def test_a_leads_to_may_start_from_any_state_or_a_named_one():
    data = copy.deepcopy(DATA)
    data["invariants"][LEADS]["source"] = "idle"
    assert spec_from_data(data, "ok.yaml").invariants[LEADS].source == "idle"


@pytest.mark.parametrize(("data", "loc"), [
    ({"timing": {}}, ("timing", "chunk_size")),  # a key that is not there
    ({"priorities": ["estop"]}, ("priorities", 3)),  # past the end of a list
    ({"timing": 5}, ("timing", "chunk_size")),  # through a value that holds nothing
    ({"tokens": [1]}, ("tokens", 0, "token")),
])
def test_the_value_shown_for_a_path_that_leaves_the_data_is_none(data, loc):
    """An error line shows the value at the field's path; a path pydantic reports beyond what
    the file holds shows none, rather than raising out of the loader."""
    from vita_e.fsm.spec import _lookup

    assert _lookup(data, loc) is None
    assert _lookup({"a": [{"b": 7}]}, ("a", 0, "b")) == 7


def test_the_error_line_counts_the_other_problems():
    """One line for the first problem, and how many more there are (fix one, see the next)."""
    one = copy.deepcopy(DATA)
    _set("model_machine.initial", "asleep")(one)
    two = copy.deepcopy(one)
    _set("control_language.instruction_delimiter", "[DO]")(two)
    three = copy.deepcopy(two)
    _set("deployment.chunk_deadline_ticks", {"min": 4, "max": 16})(three)
    messages = []
    for data in (one, two, three):
        with pytest.raises(SpecError) as exc:
            spec_from_data(data, "bad.yaml")
        messages.append(str(exc.value))
    assert "more)" not in messages[0]
    assert messages[1].endswith(" (+1 more)") and messages[2].endswith(" (+2 more)"), messages
