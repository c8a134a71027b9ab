"""Utterance generator, labelling rule and control-language pieces (no torch, no MuJoCo)."""

from __future__ import annotations

import pytest

from vita_e.policy import phrasing
from vita_e.policy.control_language import parse
from vita_e.policy.phrasing import UtteranceGenerator, family_is_heldout
from vita_e.policy.protocols import ActionExpert, Controller, ControllerInput
from vita_e.policy.responses import build_vocab, detokenize, target_text, tokenize
from vita_e.policy.scripted import ScriptedController, ScriptedExpert
from vita_e.robot.tasks import TASKS

ALL_FAMILY_TABLES = ("PICK_FAMILIES", "PUT_FAMILIES", "IMPOSSIBLE_FAMILIES", "HALT_FAMILIES",
                     "SEE_FAMILIES", "IS_FAMILIES", "DOING_FAMILIES", "NOISE_FAMILIES",
                     "HALT_REASON_FAMILIES")


def test_same_seed_same_utterances_and_splits_are_disjoint() -> None:
    a = [UtteranceGenerator(3, "train").act("pick up the can").text for _ in range(1)]
    b = [UtteranceGenerator(3, "train").act("pick up the can").text for _ in range(1)]
    assert a == b
    train, val = UtteranceGenerator(0, "train"), UtteranceGenerator(0, "val")
    train_fams = {train.act(t).family for t in TASKS for _ in range(60)}
    val_fams = {val.act(t).family for t in TASKS for _ in range(60)}
    assert train_fams and val_fams and not train_fams & val_fams
    assert all(not family_is_heldout(f) for f in train_fams)
    assert all(family_is_heldout(f) for f in val_fams)


def test_every_family_table_has_both_splits_or_train() -> None:
    for name in ALL_FAMILY_TABLES:
        fams = [f[0] for f in getattr(phrasing, name)]
        assert len(fams) == len(set(fams)), name
        assert any(not family_is_heldout(f) for f in fams), name  # something to train on


@pytest.mark.parametrize("task", list(TASKS))
def test_act_target_depends_on_what_is_visible(task: str) -> None:
    need = TASKS[task].required_objects
    ok = parse(target_text("act", need, task=task))
    assert ok.decision == "act" and ok.instruction == task
    for missing in need:
        visible = [o for o in need if o != missing]
        refusal = parse(target_text("act", visible, task=task))
        assert refusal.decision == "respond"
        assert missing in refusal.speech


def test_answers_name_objects_from_the_image() -> None:
    seen = parse(target_text("question_see", ["cup", "can", "plate"]))
    assert seen.decision == "respond"
    for o in ("can", "plate", "cup"):
        assert o in seen.speech
    assert "toy" not in seen.speech
    assert "yes" in target_text("question_is", ["cup"], obj="cup")
    assert "no" in target_text("question_is", [], obj="cup")
    assert target_text("impossible", ["basket"], obj="basket").endswith("fixed to the table.")
    assert target_text("check", [], acting="pick up the can", done=True).startswith("[END]")
    assert target_text("check", [], acting="pick up the can", done=False) == "[IGN]"
    assert target_text("noise", []) == "[IGN]"
    assert parse(target_text("halt", [])).decision == "halt"


def test_tokens_round_trip_and_vocabulary_is_closed() -> None:
    vocab = set(build_vocab())
    for task in TASKS:
        for text in (target_text("act", ["can", "toy", "basket", "plate"], task=task),
                     target_text("act", [], task=task),
                     target_text("question_doing", [], acting=task)):
            toks = tokenize(text)
            assert detokenize(toks) == text
            assert set(toks) <= vocab


def test_test_doubles_implement_the_protocols() -> None:
    ctrl = ScriptedController({"stop": "[HALT] stopping now."})
    assert isinstance(ctrl, Controller)
    assert isinstance(ScriptedExpert(), ActionExpert)
    inp = ControllerInput(image=None, text="stop")  # type: ignore[arg-type]
    pieces = list(ctrl.stream(inp))
    assert pieces[0] == "[HALT]" and "".join(pieces) == "[HALT] stopping now."
    assert ScriptedExpert().act(None, [0.0] * 8, should_stop=lambda: True) is None
