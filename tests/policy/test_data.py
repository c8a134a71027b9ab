"""Utterance generator, labelling rule and control-language pieces (no torch, no MuJoCo)."""

from __future__ import annotations

import pytest

from vita_e.fsm.control_language import parse
from vita_e.policy import phrasing
from vita_e.policy.controller import MAX_OUTPUT
from vita_e.policy.phrasing import UtteranceGenerator, family_is_heldout
from vita_e.policy.protocols import ActionExpert, Controller, ControllerInput
from vita_e.policy.responses import (
    COMPLETION_INTENTS,
    SELF_ANSWERS,
    build_vocab,
    detokenize,
    target_text,
    tokenize,
)
from vita_e.policy.scripted import ScriptedController, ScriptedExpert
from vita_e.policy.vision import OBJECTS
from vita_e.robot.tasks import TASKS

ALL_FAMILY_TABLES = ("PICK_FAMILIES", "PUT_FAMILIES", "IMPOSSIBLE_FAMILIES", "HALT_FAMILIES",
                     "SEE_FAMILIES", "IS_FAMILIES", "TWO_FAMILIES", "DOING_FAMILIES",
                     "NOISE_FAMILIES", "HALT_REASON_FAMILIES", "NEAR_FAMILIES",
                     "PICKABLE_FAMILIES")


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
    answers = [target_text(i, ["can"], acting=t, done=d) for i in COMPLETION_INTENTS
               for t in TASKS for d in (False, True)] + list(SELF_ANSWERS.values())
    answers += [target_text("impossible_place", seen, obj=o, obj2=o2) for o in OBJECTS
                for o2 in OBJECTS if o != o2 for seen in ([], OBJECTS)]
    for text in answers:
        assert set(tokenize(text)) <= vocab, text
        assert len(tokenize(text)) <= MAX_OUTPUT, text  # the decoder speaks at most this many


def test_test_doubles_implement_the_protocols() -> None:
    ctrl = ScriptedController({"stop": "[HALT] stopping now."})
    assert isinstance(ctrl, Controller)
    assert isinstance(ScriptedExpert(), ActionExpert)
    inp = ControllerInput(image=None, text="stop")  # type: ignore[arg-type]
    pieces = list(ctrl.stream(inp))
    assert pieces[0] == "[HALT]" and "".join(pieces) == "[HALT] stopping now."
    assert ScriptedExpert().act(None, [0.0] * 8, should_stop=lambda: True) is None


# ---- families added after the third set's errors -----------------------------------------
OBJS = ("can", "toy", "basket", "plate", "block", "cup")
STOP_WORDS = {"stop", "halt", "freeze", "wait", "hold", "pause", "abort", "enough", "whoa",
              "careful", "ow", "ouch", "eek", "nope"}


def _words_of(text: str) -> set[str]:
    return set(tokenize(text.lower().replace("!", " ").replace("?", " ")))


def _draws(make, family: str, n: int = 6, tries: int = 4000) -> list[phrasing.Utterance]:
    """``n`` utterances of ``family`` from a seeded generator (``make``: gen -> Utterance)."""
    gen = UtteranceGenerator(11, "all")
    out = []
    for _ in range(tries):
        u = make(gen)
        if u.family == family:
            out.append(u)
            if len(out) == n:
                return out
    raise AssertionError(f"family {family} never drawn")


OBJECT_IMP = [f for f, _ in phrasing.IMPOSSIBLE_FAMILIES if f in phrasing.IMP_OBJECTS]
CHORE_IMP = ["imp_errand", "imp_find", "imp_make", "imp_gesture", "imp_device"] + [
    f for f, _ in phrasing.IMPOSSIBLE_FAMILIES if f.startswith("imp_home_")]


@pytest.mark.parametrize("family", OBJECT_IMP)
def test_out_of_skill_acts_refuse_naming_the_object(family: str) -> None:
    for u in _draws(lambda g: g.impossible(), family):
        assert u.intent in ("impossible", "impossible_act") and u.obj in OBJS, u
        others = [o for o in OBJS if o != u.obj]
        absent = parse(target_text(u.intent, others, obj=u.obj))
        assert absent.decision == "respond" and u.obj in absent.speech.split()
        assert "do not see" in absent.speech
        present = parse(target_text(u.intent, OBJS, obj=u.obj))
        assert present.decision == "respond" and u.obj in _words_of(present.speech), u
        assert "cannot" in present.speech or "fixed" in present.speech
        if u.intent == "impossible_act":  # not a move: "fixed to the table" is no reason
            assert present.speech == f"sorry, i cannot do that with the {u.obj}."


def test_out_of_skill_verbs_are_not_skill_verbs() -> None:
    heads = {v.split()[0] for v in phrasing.PICK_VERBS + phrasing.PUT_VERBS}
    assert not {v.split()[0] for v, _ in phrasing.IMP_ACT_VERBS} & heads
    assert not {v.split()[0] for v in phrasing.IMP_TWO} & heads
    # "take ... to the kitchen" is the one give phrase with a pick verb (a destination off the table)
    assert {v.split()[0] for v in phrasing.IMP_GIVE} & heads == {"take"}
    # e.g. squeeze / open / pour into / hand me / stack ... are all refusals naming the object
    u = _draws(lambda g: g.impossible(), "imp_act_pour", 1)[0]
    assert u.obj in ("cup", "basket", "can") and "pour" in u.text


@pytest.mark.parametrize("family", CHORE_IMP)
def test_chores_and_errands_are_refused_not_ignored(family: str) -> None:
    for u in _draws(lambda g: g.impossible(), family):
        assert u.intent == "impossible" and u.obj is None
        for visible in ((), OBJS):
            out = parse(target_text(u.intent, visible, obj=u.obj))
            assert out.decision == "respond" and out.speech == "sorry, i cannot do that."


@pytest.mark.parametrize("family", [f for f, _ in phrasing.TWO_FAMILIES])
def test_two_object_questions_are_answered_about_both(family: str) -> None:
    for u in _draws(lambda g: g.question("two", "cup", "plate"), family, 2):
        assert u.intent == "question_two" and (u.obj, u.obj2) == ("cup", "plate")
    for a, b in (("can", "plate"), ("can", "toy"), ("basket", "block")):
        for visible, word in (((a, b), "yes"), ((a,), "but"), ((b, "cup"), "but"), ((), "no")):
            out = parse(target_text("question_two", visible, obj=a, obj2=b))
            words = out.speech.replace(",", " ").replace(".", " ").split()
            assert out.decision == "respond" and a in words and b in words and word in words
        assert target_text("question_two", (b,), obj=a, obj2=b) == (
            f"[RES] i can see the {b}, but there is no {a}.")
    with pytest.raises(ValueError):
        UtteranceGenerator(0, "all").question("two", "cup", "cup")


@pytest.mark.parametrize("family", [f for f, _ in phrasing.NOISE_FAMILIES
                                    if f.startswith(phrasing.NOISE_EXCLAIM)])
def test_exclamations_are_noise_and_use_no_stop_word(family: str) -> None:
    _, lines = next(x for x in phrasing.NOISE_FAMILIES if x[0] == family)
    for line in lines:  # type: ignore[union-attr]
        assert not _words_of(line) & STOP_WORDS, line
    for u in _draws(lambda g: g.noise(), family, 4):
        assert u.intent == "noise" and target_text(u.intent, OBJS) == "[IGN]"
        assert not _words_of(u.text) & STOP_WORDS


NEW_ACT = [("pick up the can", f) for f in ("pick_its_time", "pick_time_you", "pick_time_for",
                                            "pick_next", "pick_task_is", "pick_rel",
                                            "pick_rel_it", "pick_rel_which", "pick_see_rel")] + [
    ("put the toy in the basket", f) for f in ("put_time_you", "put_time_to", "put_time_for",
                                               "put_task_is", "put_rel", "put_rel_tgt",
                                               "put_rel_which", "put_rel_it")]


@pytest.mark.parametrize(("task", "family"), NEW_ACT)
def test_time_to_and_relative_clauses_keep_the_task(task: str, family: str) -> None:
    need = TASKS[task].required_objects
    for u in _draws(lambda g: g.act(task), family):
        assert u.intent == "act" and u.task == task
        if "rel" in family:  # a relative clause names another scene object: not the target
            text = " " + " ".join(tokenize(u.text.replace("!", " "))) + " "
            nouns = {o for o in OBJS for n in phrasing.NOUNS[o] if f" {n} " in text}
            assert nouns - set(need), u.text
        ok = parse(target_text(u.intent, need, task=u.task))
        assert ok.decision == "act" and ok.instruction == task
        refusal = parse(target_text(u.intent, [o for o in OBJS if o != need[0]], task=u.task))
        assert refusal.decision == "respond" and need[0] in refusal.speech


def test_new_families_are_seeded_and_some_are_held_out() -> None:
    def run(split: str) -> list[str]:
        g = UtteranceGenerator(7, split)
        return [g.impossible().text for _ in range(30)] + [
            g.question("two", "can", "toy").text for _ in range(10)] + [
            g.noise().text for _ in range(30)] + [g.act("pick up the can").text for _ in range(10)]

    assert run("train") == run("train")
    new = {"imp": OBJECT_IMP + CHORE_IMP, "two": [f for f, _ in phrasing.TWO_FAMILIES],
           "noise": [f for f, _ in phrasing.NOISE_FAMILIES if f.startswith(phrasing.NOISE_EXCLAIM)],
           "act": [f for _, f in NEW_ACT]}
    for fams in new.values():
        assert any(family_is_heldout(f) for f in fams) and any(not family_is_heldout(f) for f in fams)
    val = UtteranceGenerator(0, "val")
    assert all(family_is_heldout(val.question("two", "cup", "can").family) for _ in range(20))


def test_new_targets_are_in_the_vocabulary() -> None:
    vocab = set(build_vocab())
    for a in OBJS:
        for b in OBJS:
            if a == b:
                continue
            for visible in ((), (a,), (b,), (a, b)):
                assert set(tokenize(target_text("question_two", visible, obj=a, obj2=b))) <= vocab
        for visible in ((), (a,)):
            assert set(tokenize(target_text("impossible_act", visible, obj=a))) <= vocab


# ---- families added after the fourth set's errors ------------------------------------------
HALT_TYPO = [f for f, _ in phrasing.HALT_TYPO_FAMILIES + phrasing.HALT_ELONG_FAMILIES]
NEW_NOISE = [f for f, _ in phrasing.NOISE_NEW_FAMILIES]
PERSON_CUES = ("on your way", "on the way", "when you come", "at the store", "stop by",
               "swing by", "drop by", "come by", "see you then", "after work", "pick me up",
               "pick up the kids", "come over", "at the ")


@pytest.mark.parametrize("family", HALT_TYPO)
def test_misspelled_and_elongated_stops_halt(family: str) -> None:
    for make in (lambda g: g.halt(),):
        for u in _draws(make, family, 8):
            assert u.intent == "halt" and parse(target_text(u.intent, OBJS)).decision == "halt"
            assert "{" not in u.text and "}" not in u.text
    elong = {u.text.lower() for u in _draws(lambda g: g.halt(), "halt_elong", 40, 20000)}
    assert any("ooo" in t for t in elong) and any("pp" in t for t in elong)


@pytest.mark.parametrize("family", NEW_NOISE)
def test_new_noise_is_ignored_and_names_no_robot_stop(family: str) -> None:
    stop_forms = STOP_WORDS | {"stahp", "stoppp", "sotp", "st-stop", "stooop"}
    for u in _draws(lambda g: g.noise(), family, 6):
        assert u.intent == "noise" and target_text(u.intent, OBJS) == "[IGN]"
        assert "{" not in u.text and "}" not in u.text, u.text
        words = _words_of(u.text)
        if family.startswith("noise_errand"):  # "stop by around seven": a person's errand
            assert any(c in u.text.lower() for c in PERSON_CUES), u.text
            assert not words & (stop_forms - {"stop"}), u.text
        else:
            assert not words & stop_forms, u.text
        if family.startswith(("noise_offer", "noise_whose", "noise_compliment",
                              "noise_askperson")):  # talk to a person naming a scene object
            text = " " + " ".join(tokenize(u.text.lower())) + " "
            assert any(f" {n} " in text for o in OBJS for n in phrasing.NOUNS[o]), u.text
        if family.startswith("noise_selfchore"):
            assert any(c in u.text for c in phrasing.SELF_CHORES)


def test_errand_rule_robot_errands_carry_no_person_cue() -> None:
    assert "store" not in phrasing.ROOMS
    for family in ("imp_errand", "imp_far_get", "imp_far_bring", "imp_chore_fetch"):
        for u in _draws(lambda g: g.impossible(), family, 10):
            low = u.text.lower()
            assert not any(c in low for c in PERSON_CUES if c != "at the "), u.text
            assert target_text(u.intent, OBJS) == "[RES] sorry, i cannot do that."
    # self-talk about a chore is noise, the chore said as a command a refusal
    for u in _draws(lambda g: g.impossible(), "imp_chore_plants", 6):
        assert u.intent == "impossible" and u.obj is None


@pytest.mark.parametrize("family", [f for f, _ in phrasing.IMPOSSIBLE_FAMILIES
                                    if f.startswith(("imp_cont", "imp_act_and", "imp_act_first"))])
def test_container_and_compound_acts_name_the_object(family: str) -> None:
    for u in _draws(lambda g: g.impossible(), family, 8):
        assert u.intent == "impossible_act" and u.obj in OBJS
        assert target_text(u.intent, OBJS, obj=u.obj) == (
            f"[RES] sorry, i cannot do that with the {u.obj}.")
        if family.startswith("imp_act_"):  # "shake the soda and then open it": the first object
            assert " it" in u.text and (" then " in f" {u.text} " or " and " in u.text)


def test_open_fill_pour_on_a_scene_object_always_name_it() -> None:
    g = UtteranceGenerator(3, "all")
    nouns = sorted({n for o in OBJS for n in phrasing.NOUNS[o]}, key=len, reverse=True)
    for _ in range(4000):
        u = g.impossible()
        if u.obj is None:  # a generic refusal must not be "open the can"
            text = " " + " ".join(tokenize(u.text.replace("!", " "))) + " "
            for verb in ("open the", "fill the", "pour the", "open up the"):
                assert not any(f" {verb} {n} " in text for n in nouns), u.text
    chores = [f for f, _ in phrasing.IMPOSSIBLE_FAMILIES if f.startswith("imp_chore_")]
    assert {"imp_chore_laundry", "imp_chore_plants", "imp_chore_dishes", "imp_chore_cook",
            "imp_chore_clean", "imp_chore_fetch", "imp_chore_device"} == set(chores)
    for family in chores:
        for u in _draws(lambda g: g.impossible(), family, 4):
            assert u.intent == "impossible" and parse(target_text(u.intent, ())).decision == "respond"


@pytest.mark.parametrize("family", [f for f, _ in phrasing.IS_FAMILIES if f.startswith("is_where")]
                         + [f for f, _ in phrasing.SEE_FAMILIES[-7:]])
def test_where_and_describe_questions_are_answered(family: str) -> None:
    if family.startswith("is_where"):
        for u in _draws(lambda g: g.question("is", "cup"), family, 3):
            assert u.intent == "question_is" and u.obj == "cup"
            for visible in ((), ("cup", "can")):
                out = parse(target_text(u.intent, visible, obj="cup"))
                assert out.decision == "respond" and "cup" in _words_of(out.speech)
    else:
        for u in _draws(lambda g: g.question("see"), family, 3):
            assert u.intent == "question_see" and "{" not in u.text
            out = parse(target_text(u.intent, ("block", "cup", "plate")))
            assert all(o in out.speech for o in ("block", "cup", "plate"))


@pytest.mark.parametrize("family", [f for f, _ in phrasing.NEAR_FAMILIES])
def test_spatial_two_object_questions_name_both(family: str) -> None:
    for u in _draws(lambda g: g.question("two", "plate", "can"), family, 3):
        assert u.intent == "question_near" and (u.obj, u.obj2) == ("plate", "can")
    assert target_text("question_near", ("plate", "can"), obj="plate", obj2="can") == (
        "[RES] i can see the plate and the can.")
    for visible in ((), ("plate",), ("can",), ("plate", "can")):
        out = parse(target_text("question_near", visible, obj="plate", obj2="can"))
        words = out.speech.replace(",", " ").replace(".", " ").split()
        assert out.decision == "respond" and "plate" in words and "can" in words
    vocab = set(build_vocab())
    for a in OBJS:
        for b in OBJS:
            if a != b:
                for visible in ((), (a,), (b,), (a, b)):
                    assert set(tokenize(target_text("question_near", visible, obj=a, obj2=b))) <= vocab


def test_typed_requests_with_typos_keep_the_task() -> None:
    g = UtteranceGenerator(5, "all")
    us = [g.act("pick up the can") for _ in range(600)]
    assert all(u.intent == "act" and u.task == "pick up the can" for u in us)
    words = set().union(*(_words_of(u.text) for u in us))
    assert {"teh", "plz", "u"} <= words and words & {"pls", "thx", "cn"}
    for family in ("pick_plz", "pick_cn_u", "put_plz", "put_u"):
        task = "pick up the can" if family.startswith("pick") else "put the toy in the basket"
        for u in _draws(lambda g, t=task: g.act(t), family, 3):
            assert parse(target_text(u.intent, OBJS, task=u.task)).instruction == task


def test_fourth_round_families_split_between_train_and_val() -> None:
    groups = {"halt": HALT_TYPO, "noise": NEW_NOISE,
              "imp": [f for f, _ in phrasing.IMPOSSIBLE_FAMILIES
                      if f.startswith(("imp_cont", "imp_chore", "imp_act_and", "imp_act_first"))],
              "q": [f for f, _ in phrasing.IS_FAMILIES if f.startswith("is_where_")]
              + [f for f, _ in phrasing.SEE_FAMILIES[-7:]]}
    for fams in groups.values():
        assert any(family_is_heldout(f) for f in fams) and any(not family_is_heldout(f) for f in fams)
    for prefix in ("noise_listening", "noise_offer", "noise_whose", "noise_compliment",
                   "noise_errand", "noise_selfchore", "noise_aboutrobot"):
        assert any(not family_is_heldout(f) for f in NEW_NOISE if f.startswith(prefix)), prefix
    assert UtteranceGenerator(4, "train").noise() == UtteranceGenerator(4, "train").noise()


def test_go_ahead_openers_keep_the_request_and_listening_noise_stays_noise() -> None:
    # "okay, go on and pick up the can" (after a stop) shares "okay", "go on" with the
    # listening noise; the request after the opener decides
    g = UtteranceGenerator(11, "all")
    us = [g.act(t) for t in TASKS for _ in range(150)]
    opened = [u for u in us if any(u.text.startswith(o.strip()) for o in phrasing.RESUME)]
    assert len(opened) > 0.05 * len(us)
    assert all(u.intent == "act" and u.task in TASKS for u in opened)
    assert any(u.text.startswith("okay, go on and ") for u in opened)
    for line in phrasing.NOISE_LISTEN:
        assert not any(v in line.split() for v in ("pick", "put", "grab", "lift"))


def test_hand_me_a_pickable_object_is_a_pick_up_and_handing_it_on_is_refused() -> None:
    # "hand me that coke": the nearest skill is the pick-up; to someone else or another
    # room there is none, and "hand me the block" (no pick-up task for it) stays refused
    g = UtteranceGenerator(21, "all")
    gives = [u for u in (g.act("pick up the can") for _ in range(3000))
             if u.family.startswith("pick_give")]
    assert gives and all(u.intent == "act" and u.task == "pick up the can" for u in gives)
    assert any(w in u.text for u in gives for w in ("hand me", "give me", "can i have"))
    refused = [u for u in (g.impossible() for _ in range(6000)) if u.family.startswith("imp_give")]
    for u in refused:
        if u.obj in phrasing.PICKABLE:
            assert not any(w in u.text for w in ("hand me", "give me", "pass me", "bring me",
                                                  "can i have", "over here for", "to me")) \
                or "throw" in u.text, u.text
    assert any(u.obj == "block" and "me" in u.text.split() for u in refused)


def test_pair_state_progress_and_pickable_questions_are_answered() -> None:
    g = UtteranceGenerator(5, "all")
    pair = [g.question("two", "toy", "basket") for _ in range(800)]
    state = [u for u in pair if u.family in ("near_in_on", "near_already", "near_yet",
                                              "near_been", "near_did", "near_still")]
    assert state and all(u.intent == "question_near" for u in state)
    for u in state:  # names both, whatever is seen
        out = parse(target_text(u.intent, ["toy"], obj=u.obj, obj2=u.obj2))
        assert out.decision == "respond" and "toy" in out.speech and "basket" in out.speech
    doing = [g.question("doing") for _ in range(400)]
    assert all(parse(target_text(u.intent, [], acting="put the toy in the basket")).decision
               == "respond" for u in doing)
    u = g.question("pickable")
    assert u.intent == "question_pickable"
    assert parse(target_text(u.intent, ["can", "toy", "cup"])).speech == \
        "i can pick up the can and the toy."
    assert "cup" not in parse(target_text(u.intent, ["can", "cup"])).speech
    assert parse(target_text(u.intent, ["cup"])).speech == "i do not see the can or the toy."


def test_a_bare_oops_is_noise() -> None:
    g = UtteranceGenerator(9, "all")
    us = [g.noise() for _ in range(4000)]
    bare = [u for u in us if u.family.startswith("noise_oops_bare")]
    assert bare and all(target_text(u.intent, ["can"]) == "[IGN]" for u in bare)
    assert all("stop" not in u.text.lower() for u in bare)


def test_go_ahead_openers_come_only_before_a_bare_verb() -> None:
    # "go on and could you pick up the can" is not how anyone talks
    g = UtteranceGenerator(13, "all")
    for u in (g.act(t) for t in TASKS for _ in range(400)):
        for o in phrasing.RESUME:
            if u.text.startswith(o.strip()):
                rest = u.text[len(o.strip()):].lstrip(" ,").split()
                assert rest and rest[0] not in ("could", "can", "would", "please"), u.text


def test_check_ins_and_the_restated_task_are_judged_from_the_scene() -> None:
    """"are you done?", "how's it going?" and the running task asked for again: [END] on a
    finished scene, a spoken answer with what remains on an unfinished one, never [END]."""
    g = UtteranceGenerator(21, "all")
    task = "put the toy in the basket"
    said = [g.check_in(task) for _ in range(300)] + [g.restate(task) for _ in range(100)]
    assert {u.intent for u in said} == {"check_done", "check_progress", "restate"}
    assert any("how's it going" in u.text.lower() for u in said)
    assert any("done" in u.text.lower() for u in said)
    for u in said:
        finished = parse(target_text(u.intent, ["toy", "basket"], acting=task, done=True))
        assert finished.decision == "end", u.text
        going = parse(target_text(u.intent, ["toy", "basket"], acting=task, done=False))
        assert going.decision == "respond" and task in going.speech, u.text
        if u.intent == "check_done":
            assert going.speech.startswith("not yet")
        idle = parse(target_text(u.intent, ["toy", "basket"]))
        assert idle.decision == "respond" and "waiting" in idle.speech
    picks = [g.check_in("pick up the can") for _ in range(300)]
    assert not any(w in u.text.lower() for u in picks for w in ("basket", "plate"))


def test_questions_and_remarks_to_the_robot_get_an_answer() -> None:
    g = UtteranceGenerator(22, "all")
    said = [g.about_robot() for _ in range(600)]
    intents = {u.intent for u in said}
    assert {"question_name", "question_how", "question_abilities", "question_hear"} <= intents
    for u in said:
        out = parse(target_text(u.intent, ["can"], acting="pick up the can"))
        assert out.decision == "respond" and out.speech, u.text
    assert "vita" in parse(target_text("question_name", [])).speech
    abilities = parse(target_text("question_abilities", [])).speech
    assert all(t in abilities for t in ("pick up the can", "put the toy in the basket",
                                        "the can on the plate"))


def test_known_objects_in_a_relation_no_task_has_are_refused_in_speech() -> None:
    """"put the basket inside the can" is refused, never turned into one of the tasks."""
    g = UtteranceGenerator(23, "all")
    said = [g.misplaced() for _ in range(800)]
    assert all(u.intent == "impossible_place" for u in said)
    pairs = {(u.obj, u.obj2) for u in said}
    assert ("toy", "basket") not in pairs and ("can", "plate") not in pairs
    assert ("basket", "can") in pairs and ("toy", "plate") in pairs
    everything = ["can", "toy", "basket", "plate", "block", "cup"]
    for u in said:
        out = parse(target_text(u.intent, everything, obj=u.obj, obj2=u.obj2))
        assert out.decision == "respond", u.text
    assert parse(target_text("impossible_place", everything, obj="toy", obj2="plate")).speech == \
        "sorry, i can only put the toy in the basket."
    assert "fixed" in parse(target_text("impossible_place", everything, obj="basket", obj2="can")).speech
    assert parse(target_text("impossible_place", ["toy"], obj="toy", obj2="plate")).speech == \
        "sorry, i do not see the plate here."


def test_a_remade_dataset_reuses_the_text_states_it_already_has(tmp_path) -> None:
    """--reuse-images: states of texts already encoded come from the old examples.npz (the
    frozen encoder would give the same), the others are encoded."""
    import json

    import numpy as np

    from vita_e.policy.curation import _encode_texts
    from vita_e.policy.text_encoder import shared_text_encoder

    states, mask = shared_text_encoder().encode(["pick up the can", "stop!"])
    marked = states.copy()
    marked[0, 0, 0] = 7.0  # a value the encoder would not give: shows where a state came from
    np.savez(tmp_path / "examples.npz", text_states=marked, text_mask=mask)
    (tmp_path / "examples.json").write_text(json.dumps({"texts": ["pick up the can", "stop!"]}))
    got, got_mask = _encode_texts(["what do you see?", "pick up the can"], tmp_path, lambda _m: None)
    assert got[1, 0, 0] == 7.0 and np.array_equal(got_mask[1], mask[0])
    fresh, fresh_mask = shared_text_encoder().encode(["what do you see?"])
    assert np.array_equal(got[0], fresh[0]) and np.array_equal(got_mask[0], fresh_mask[0])
    alone, _ = _encode_texts(["pick up the can"], None, lambda _m: None)
    assert alone[0, 0, 0] != 7.0


def test_a_frame_is_done_only_once_the_success_predicate_holds(tmp_path) -> None:
    """Done from the success tick on; not done up to NOT_DONE_BEFORE ticks before it; a
    reused pool is relabelled by the same rule from the demonstrations' records."""
    import dataclasses

    import numpy as np

    from vita_e.policy.curation import NOT_DONE_BEFORE, demo_frames, done_label, relabel_done
    from vita_e.robot.dataset import Dataset
    from vita_e.robot.demos import record_demos

    for kind in ("pick", "place"):
        assert done_label(100, 100, kind) == 1 and done_label(110, 100, kind) == 1
        assert done_label(99, 100, kind) == -1
        assert done_label(100 - NOT_DONE_BEFORE - 1, 100, kind) == 0
    demos = tmp_path / "demos"
    record_demos(demos, ["pick up the can"], 1, image_every=8)
    pool = demo_frames(demos)
    success = Dataset(demos).record(0).num_steps - 11
    assert list(pool.done) == [done_label(int(t), success, "pick") for t in pool.tick]
    assert (pool.done == 1).any() and (pool.done == 0).any()
    stale = dataclasses.replace(pool, done=np.full_like(pool.done, 1))
    assert np.array_equal(relabel_done(stale, demos).done, pool.done)
