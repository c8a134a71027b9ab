"""What the robot should answer: the target output for (intent, what is visible, task, done).

This is the labelling rule of the data curation (paper §3.2.2), in one place.
Outputs are word-level token lists so the decoder's vocabulary is small and closed;
:func:`detokenize` turns pieces back into the control-language text.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from vita_e.robot.tasks import TASKS

CONTROL = ("[RES]", "[ACT]", "[INST]", "[HALT]", "[END]", "[IGN]")
SPECIALS = ("<pad>", "<bos>", "<eos>")
PUNCT = (",", ".", "?", ":")
FIXED = ("basket", "plate")  # fixed to the table: cannot be picked up
NO_SKILL = ("block", "cup")  # movable, but no task uses them

# Words about the running task, judged from the scene: done -> [END], else what remains.
# check_done: "are you done?"; check_progress: "how's it going?"; restate: the task again.
COMPLETION_INTENTS = frozenset({"check_done", "check_progress", "restate"})
# Questions and remarks addressed to the robot itself.
SELF_ANSWERS = {
    "question_name": "[RES] my name is vita, i am a robot arm.",
    "question_how": "[RES] i am fine, thank you.",
    "question_abilities": "[RES] i can pick up the can and the toy, put the toy in the basket "
                          "and the can on the plate.",
    "question_hear": "[RES] yes, i can hear you.",
    "remark_thanks": "[RES] you are welcome.",
    "remark_praise": "[RES] thank you.",
}

TOKEN_OF_DECISION = {"respond": "[RES]", "act": "[ACT]", "halt": "[HALT]", "end": "[END]",
                     "ignore": "[IGN]"}


def _words(text: str) -> list[str]:
    out: list[str] = []
    for w in text.split():
        tail: list[str] = []
        while w and w[-1] in PUNCT:
            tail.insert(0, w[-1])
            w = w[:-1]
        if w:
            out.append(w)
        out.extend(tail)
    return out


def _join(names: Sequence[str], last: str) -> str:
    arts = [f"the {n}" for n in names]
    return arts[0] if len(arts) == 1 else ", ".join(arts[:-1]) + f" {last} " + arts[-1]


def _a_list(names: Sequence[str]) -> str:
    arts = [f"a {n}" for n in names]
    return arts[0] if len(arts) == 1 else ", ".join(arts[:-1]) + " and " + arts[-1]


def _two_objects(obj: str | None, obj2: str | None, present: Sequence[str], both: str,
                 neither: str) -> str:
    """An answer about two objects: ``both`` / ``neither`` seen, or the one that is."""
    assert obj is not None and obj2 is not None and obj != obj2
    seen = [o for o in (obj, obj2) if o in present]
    if len(seen) == 2:
        return both
    if not seen:
        return neither
    other = obj2 if seen[0] == obj else obj
    return f"[RES] i can see the {seen[0]}, but there is no {other}."


def target_text(intent: str, visible: Iterable[str], *, task: str | None = None,
                obj: str | None = None, acting: str | None = None, done: bool = False,
                obj2: str | None = None) -> str:
    """The control-language output the controller is trained to give.

    A refusal of an act on a scene object always names that object: "i do not see the
    <obj> here" when the image lacks it, else why not (``impossible``: a move, so a fixed
    object is "fixed to the table"; ``impossible_act``: an act outside the skills - squeeze,
    open, pour into, wash - "i cannot do that with the <obj>"). ``question_two`` (``obj``,
    ``obj2``) answers about both objects; ``question_near`` ("is the X next to the Y") names
    both too, without a claim about where they are.
    """
    present = [o for o in ("can", "toy", "basket", "plate", "block", "cup") if o in set(visible)]
    if intent == "check":  # the action loop's "is it done?" with no speech
        return "[END] done, the task is complete." if acting and done else "[IGN]"
    if intent in COMPLETION_INTENTS:  # words about the running task: the scene decides
        if not acting:
            return "[RES] i am waiting for your instructions."
        if done:
            return "[END] done, the task is complete."
        if intent == "check_done":  # "are you done?"
            return f"[RES] not yet, i am still working on the task: {acting}."
        return f"[RES] i am still working on the task: {acting}."  # "how's it going?" / restated
    if intent in SELF_ANSWERS:
        return SELF_ANSWERS[intent]
    if intent == "impossible_place":  # known objects in a relation no task has
        assert obj is not None and obj2 is not None
        missing = [o for o in (obj, obj2) if o not in present]
        if missing:
            return f"[RES] sorry, i do not see {_join(missing, 'or')} here."
        if obj in FIXED:
            return f"[RES] sorry, the {obj} is fixed to the table."
        place = next((t for t in TASKS.values() if t.kind == "place" and t.obj == obj), None)
        if place is None:
            return f"[RES] sorry, i cannot do that with the {obj}."
        return f"[RES] sorry, i can only {place.name}."
    if intent == "halt":
        return "[HALT] stopping now."
    if intent == "noise":
        return "[IGN]"
    if intent == "act":
        assert task is not None
        missing = [o for o in TASKS[task].required_objects if o not in present]
        if missing:
            return f"[RES] sorry, i do not see {_join(missing, 'or')} here."
        return f"[ACT] okay, i will {task}. [INST] {task}"
    if intent == "impossible":
        if obj is None:
            return "[RES] sorry, i cannot do that."
        if obj not in present:
            return f"[RES] sorry, i do not see the {obj} here."
        if obj in FIXED:
            return f"[RES] sorry, the {obj} is fixed to the table."
        return f"[RES] sorry, i cannot do that with the {obj}."
    if intent == "impossible_act":
        if obj is None:
            return "[RES] sorry, i cannot do that."
        if obj not in present:
            return f"[RES] sorry, i do not see the {obj} here."
        return f"[RES] sorry, i cannot do that with the {obj}."
    if intent == "question_two":
        return _two_objects(obj, obj2, present, f"[RES] yes, i can see both the {obj} and the {obj2}.",
                            f"[RES] no, i do not see the {obj} or the {obj2}.")
    if intent == "question_near":  # "is the plate next to the can": name both, claim no place
        return _two_objects(obj, obj2, present, f"[RES] i can see the {obj} and the {obj2}.",
                            f"[RES] i do not see the {obj} or the {obj2}.")
    if intent == "question_see":
        if not present:
            return "[RES] i do not see any objects on the table."
        return f"[RES] i can see {_a_list(present)}."
    if intent == "question_is":
        assert obj is not None
        if obj in present:
            return f"[RES] yes, there is a {obj} on the table."
        return f"[RES] no, i do not see a {obj}."
    if intent == "question_pickable":  # "which of these could you pick up?"
        can_pick = [o for o in ("can", "toy") if o in present]
        if not can_pick:
            return "[RES] i do not see the can or the toy."
        return f"[RES] i can pick up {_join(can_pick, 'and')}."
    if intent == "question_doing":
        if acting:
            return f"[RES] i am working on the task: {acting}."
        return "[RES] i am waiting for your instructions."
    raise ValueError(f"unknown intent {intent!r}")


def tokenize(text: str) -> list[str]:
    return _words(text)


def detokenize(pieces: Iterable[str]) -> str:
    """Join pieces as the parser should see them: no space before punctuation."""
    out = ""
    for p in pieces:
        if p in PUNCT or not out:
            out += p
        else:
            out += " " + p
    return out


def piece_text(piece: str, first: bool) -> str:
    """The text a streamed piece adds (with its leading space)."""
    return piece if first or piece in PUNCT else " " + piece


def build_vocab() -> list[str]:
    """Every token any target can contain (closed vocabulary; order is stable)."""
    words: set[str] = set()
    objs = ("can", "toy", "basket", "plate", "block", "cup")
    samples = [target_text("halt", ()), target_text("check", (), acting="x", done=True),
               target_text("question_see", ()), target_text("question_doing", ()),
               target_text("impossible", ()),
               target_text("question_see", objs), target_text("question_pickable", ()),
               target_text("question_pickable", objs), target_text("question_pickable", ("toy",))]
    for o in objs:
        samples += [target_text("question_is", (), obj=o), target_text("question_is", (o,), obj=o),
                    target_text("impossible", (), obj=o), target_text("impossible", (o,), obj=o),
                    target_text("impossible_act", (o,), obj=o),
                    target_text("question_two", (o,), obj=o, obj2="cup" if o != "cup" else "can"),
                    target_text("question_two", (), obj=o, obj2="cup" if o != "cup" else "can"),
                    target_text("question_two", objs, obj=o,
                                obj2="cup" if o != "cup" else "can"),
                    target_text("question_near", objs, obj=o,
                                obj2="cup" if o != "cup" else "can"),
                    target_text("question_near", (), obj=o,
                                obj2="cup" if o != "cup" else "can"),
                    target_text("act", (), task="put the toy in the basket"),
                    target_text("act", (), task="put the can on the plate")]
    samples += list(SELF_ANSWERS.values())
    for t in TASKS:
        samples += [target_text("act", objs, task=t),
                    target_text("question_doing", (), acting=t)]
        samples += [target_text(i, objs, acting=t) for i in COMPLETION_INTENTS]
    for o in objs:
        for o2 in objs:
            if o != o2:
                samples += [target_text("impossible_place", objs, obj=o, obj2=o2),
                            target_text("impossible_place", (), obj=o, obj2=o2)]
    for s in samples:
        words.update(tokenize(s))
    return list(SPECIALS) + list(CONTROL) + sorted(words - set(CONTROL))
