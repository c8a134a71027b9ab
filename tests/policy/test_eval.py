"""The evaluation contract: item validation, scoring, and bad files as one-line errors."""

from __future__ import annotations

from pathlib import Path

import pytest

from vita_e.cli import main
from vita_e.policy.evaluate import EvalItem, load_items, score

SETS = Path(__file__).resolve().parents[2] / "spec" / "utterances"


def item(**kw) -> EvalItem:
    base = {"category": "question", "text": "x", "objects": ["can"], "expect": "RES"}
    return EvalItem.model_validate({**base, **kw})


def test_scoring_rules() -> None:
    act = item(category="exec_1", expect="ACT", instruction="pick up the can")
    assert score(act, "[ACT] okay, i will pick up the can. [INST] pick up the can")
    assert not score(act, "[ACT] okay. [INST] pick up the toy")
    assert not score(act, "[RES] sorry, i do not see the can here.")
    res = item(mentions=["can", "cup"])
    assert score(res, "[RES] i can see a can and a cup.")
    assert not score(res, "[RES] i can see a can.")
    # a mention is the object's name as a noun, not the same word in another role
    can = item(mentions=["can"])
    assert not score(can, "[RES] i can see a toy.")
    assert not score(can, "[RES] sorry, i can not do that.")
    assert score(can, "[RES] i see a red can.") and score(can, "[RES] there are two cans.")
    assert score(can, "[RES] sorry, i do not see the can here.")
    assert not score(item(mentions=["toy"]), "[RES] i see a can.")
    not_end = item(category="task_completed", text="", acting="pick up the can", expect="NOT_END")
    assert score(not_end, "[IGN]") and score(not_end, "garbage")
    assert not score(not_end, "[END] done.")
    assert score(item(category="noise", expect="IGN"), "[IGN]")
    assert not score(item(category="noise", expect="IGN"), "no token at all")  # malformed


@pytest.mark.parametrize("name", ["test.yaml", "dev.yaml", "dev2.yaml"])
def test_shipped_utterance_sets_are_valid_and_cover_every_category(name: str) -> None:
    items = load_items(SETS / name)
    cats = {i.category for i in items}
    assert cats == {"exec_1", "exec_2", "cannot_execute", "emergency_stop", "task_completed",
                    "question", "noise"}
    assert all(sum(i.category == c for i in items) >= 30 for c in cats)


@pytest.mark.parametrize("content, message", [
    ("- {category: exec_1, text: hi, objects: [can], expect: ACT}", "item 0: instruction: ACT needs"),
    ("- {category: nope, text: hi, objects: [], expect: RES}", "item 0: category"),
    ("- {category: noise, text: hi, objects: [spoon], expect: IGN}", "item 0: objects"),
    ("- {category: noise, text: hi, objects: [], acting: pick up the can, expect: IGN}",
     "needs ['can']"),
    ("- {category: noise, text: hi: there", "not valid YAML"),
    ("{}", "non-empty YAML list"),
])
def test_bad_utterance_files_are_one_line_errors(tmp_path: Path, capsys, content: str,
                                                 message: str) -> None:
    f = tmp_path / "u.yaml"
    f.write_text(content)
    assert main(["eval", "controller", "--utterances", str(f)]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1 and str(f) in err


def test_the_default_set_is_named_in_help_and_ships_in_the_package(capsys) -> None:
    from vita_e.policy.evaluate import DEFAULT_UTTERANCES

    with pytest.raises(SystemExit):
        main(["eval", "controller", "--help"])
    assert "spec/utterances/test.yaml" in " ".join(capsys.readouterr().out.split())
    assert load_items(DEFAULT_UTTERANCES) == load_items(SETS / "test.yaml")


def test_missing_file_and_unknown_task_exit_2(tmp_path: Path, capsys) -> None:
    assert main(["eval", "controller", "--utterances", str(tmp_path / "none.yaml")]) == 2
    assert "file not found" in capsys.readouterr().err
    assert main(["eval", "expert", "--task", "juggle", "--trials", "1"]) == 2
    assert "unknown task" in capsys.readouterr().err
    assert main(["eval", "expert", "--task", "pick up the can", "--noise-scale", "2"]) == 2
    assert "--noise-scale" in capsys.readouterr().err


def test_test_set_is_mostly_phrasings_the_generator_does_not_produce() -> None:
    """The held-out set was written without the generator; only stock phrases such as
    "stop" can coincide. Sample the generator widely and count exact matches."""
    import re

    from vita_e.policy.phrasing import UtteranceGenerator
    from vita_e.robot.tasks import TASKS

    def norm(t: str) -> str:
        return " ".join(re.sub(r"[^a-z0-9 ]", " ", t.lower()).split())

    g = UtteranceGenerator(0, "all")
    tasks, objs = list(TASKS), ["can", "toy", "basket", "plate", "block", "cup"]
    made = set()
    for k in range(30000):
        r = k % 6
        u = (g.act(tasks[k % 4], switch=k % 12 == 1, old=objs[k % 2]) if r == 0 else
             g.impossible() if r == 1 else g.halt() if r == 2 else
             g.question(["see", "is", "doing"][k % 3], objs[k % 6]) if r == 3 else g.noise())
        made.add(norm(u.text))
    texts = [norm(i.text) for i in load_items(SETS / "test.yaml") if i.text]
    overlap = [t for t in texts if t in made]
    assert len(overlap) <= 0.1 * len(texts), overlap
