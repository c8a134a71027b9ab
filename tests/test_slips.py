"""Noised copies of utterances (vita_e/slips.py): one slip per utterance, in a content word,
the same on every run."""

from __future__ import annotations

import re

from vita_e.slips import FUNCTION_WORDS, with_slips

TEXTS = ["pick up the can", "Put the toy in the basket, please.", "STOP THE ARM", "what is your name",
         "hey hey hey cut it out", "could you put the can on the plate"]


def _words(text: str) -> list[str]:
    return re.findall(r"[A-Za-z']+", text)


def test_one_content_word_changes_and_nothing_else():
    for text in TEXTS:
        for seed in range(20):
            noisy = with_slips(text, seed)
            assert noisy != text
            before, after = _words(text), _words(noisy)
            # the words around the slip are untouched, in order (a homophone may be two words)
            same_start = next(i for i, (a, b) in enumerate(zip(before + [None], after + [None], strict=False)) if a != b)
            changed = before[same_start]
            assert changed.lower() not in FUNCTION_WORDS
            assert before[same_start + 1:] == after[len(after) - len(before) + same_start + 1:]
            assert re.sub(r"[A-Za-z' ]", "", text) == re.sub(r"[A-Za-z' ]", "", noisy)  # punctuation kept


def test_the_copy_depends_only_on_text_and_seed():
    assert [with_slips(t, 3) for t in TEXTS] == [with_slips(t, 3) for t in TEXTS]
    assert len({with_slips("put the toy in the basket please", s) for s in range(20)}) > 5


def test_case_is_kept_and_an_utterance_of_function_words_stays():
    assert with_slips("STOP THE ARM", 0).isupper()
    assert with_slips("Pick up the can", 1)[0].isupper()
    assert with_slips("no no no", 0) == "no no no"
    assert with_slips("", 0) == ""
