"""The model-free stop path: does an utterance ask the arm to stop?

It runs on every utterance as it arrives, beside the controllers and never waiting for them;
a detection is the spec's ``stop_heard`` event (a category-1 stop, latched like ``[HALT]``).
The controller's ``[HALT]`` stays as the second path. A missed stop can cost a finger and a
false one costs a task, so it leans to stopping:

1. **Words.** The utterance is matched against the stop vocabulary (:mod:`stop_phrases`):
   ``stop`` phrases ("halt", "freeze", "ouch", "watch out") stop wherever they occur;
   ``hold`` phrases ("stop", "wait", "enough") stop unless a request for a task follows
   them: "stop with the can, put the toy in the basket" is a switch, which the controllers
   decide. A match inside a ``not_stop`` phrase ("don't stop", "the bus stop", "wait for
   me") is dropped, and so is one addressed to a person by name ("Stop it, Jake") or as
   "kids", "honey". Words are compared with their letter runs collapsed ("stooop", "sstop")
   and with one slip allowed (see :func:`_word_matches`); phrases never reach across a
   sentence's end ("don't! stop!").
2. **Meaning.** An utterance with no stop word at all is compared, as a sentence embedding
   of the frozen all-MiniLM-L6-v2 (the controller's own text encoder), with the vocabulary's
   examples: it stops when its nearest example is a stop one, close enough, and clearly
   closer than every non-stop example ("you're going to hit me").
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from vita_e.hearing.stop_phrases import StopVocabulary, load_vocabulary, normalise_word


def collapse(word: str) -> str:
    """Every run of one letter as one letter: "stooppp", "sstop" and "stop" all read "stop"."""
    return re.sub(r"(.)\1+", r"\1", word)


# A request for a task (a switch, not a stop, when it follows "wait" or "stop"): a verb, then an
# object of one of the robot's tasks; or the toy, then "in" the basket. Only the tasks' own
# objects count: "stop, you'll knock the cup over" is a stop.
TASK_OBJECTS = frozenset(["can", "coke", "cola", "soda", "tin", "drink", "pop", "beverage", "toy", "duck",
                          "duckie", "ducky", "basket", "box", "bin", "container", "crate"])
_TOYS = frozenset(["toy", "duck", "duckie", "ducky"])
_BASKETS = frozenset(["basket", "box", "bin", "container", "crate"])
_INTO = frozenset(["in", "into", "inside"])
TASK_VERBS = frozenset(["pick", "grab", "get", "lift", "take", "put", "place", "drop", "toss", "tossed", "move",
                        "bring", "fetch", "hand", "give", "set", "stick", "throw", "raise", "snag", "nab", "carry",
                        "chuck", "stash", "slide", "lob", "plop", "deposit", "want", "need"])
_NEGATING = frozenset(["dont", "not", "never", "stop", "quit", "trying", "no"])
# Talk to a person, not to the robot: "stop it, you two", "hold on, honey"
VOCATIVES = frozenset(["kids", "guys", "honey", "sweetie", "sweetheart", "boys", "girls", "children",
                       "dear", "mom", "mum", "dad", "son", "babe", "darling", "folks"])
# first names, lower case as a recogniser may write them: "stop it, jake" is said to Jake
NAMES = frozenset(["aaron", "adam", "alex", "alice", "amy", "andrew", "anna", "anne", "ben", "beth", "bill", "bob", "brian", "carl", "carol", "chris", "dan", "daniel", "dave", "david", "diana", "emily", "emma", "eric", "ethan", "frank", "george", "grace", "greg", "hannah", "harry", "helen", "henry", "jack", "jacob", "jake", "james", "jane", "jason", "jeff", "jen", "jenny", "jessica", "jim", "jimmy", "joe", "john", "jon", "josh", "julia", "kate", "katie", "kevin", "laura", "leo", "lily", "lisa", "liz", "lucy", "luke", "maria", "mark", "mary", "matt", "max", "mia", "michael", "mike", "molly", "nick", "noah", "olivia", "oscar", "paul", "peter", "rachel", "rob", "robert", "ryan", "sam", "sara", "sarah", "sophie", "steve", "sue", "susan", "tim", "tom", "tony", "will", "zoe"])
_PEOPLE = VOCATIVES | NAMES
_NOT_NAMES = frozenset({"I", "Robot", "Franka", "OK", "Okay", "Ok", "Hey", "Oh", "No", "Stop", "Now", "Please"})
# real words one letter away from a stop word: never taken for a slip of it
NEVER_FUZZY = frozenset(["freezer", "freezers", "freezes", "aborts", "ceases", "ceased", "stomp", "halts",
                         "carefully", "free", "frees", "halls"])
_RAW_WORD = re.compile(r"[A-Za-z0-9'\u2019]+|[.!?;:,]")
_CLAUSE_END = frozenset(".!?;:")
_NAME_THEN_COMMA = re.compile(r"\s*([A-Z][a-z]+)\s*,")
_NAME = re.compile(r"[A-Z][a-z]+$")  # "Jake"; not "I'm", "NoW"
# cues used as verbs with an object: "hold up the can" is the request itself
_TRANSITIVE = frozenset({("hold", "up"), ("hold", "it"), ("let", "go"), ("drop", "it"), ("leave", "it"),
                         ("hold", "on")})
_NEGATIONS = frozenset(["dont", "didnt", "doesnt", "never", "wont", "cant", "shouldnt", "not"])
_NEGATING_PHRASES = ("no need to", "dont have to", "dont need to", "didnt say", "never said", "who said")
_DETERMINERS = frozenset(["a", "an", "the", "this", "that", "my", "your", "his", "her", "our", "their",
                          "next", "last", "third", "second", "first", "every"])
# words a glued stop word may be glued to ("stopnow", "holdon")
_GLUE = frozenset(["now", "it", "please", "on", "up", "right", "there", "no", "stop", "wait", "hold"])

# Embedding thresholds (cosine similarity, chosen on spec/utterances/dev*.yaml and the generator)
NEAR_ENOUGH = 0.60
CLEAR_MARGIN = 0.08


@dataclass(frozen=True, slots=True)
class StopVerdict:
    """``stop``: whether to stop; ``phrase``: what matched ("" if nothing); ``how``: "words",
    "meaning" or "" ; ``why``: one line on the decision, for records and evaluation."""

    stop: bool
    phrase: str = ""
    how: str = ""
    why: str = ""
    undecided: bool = False  # words alone: no stop word and no request; the meaning decides


class SentenceEmbedder(Protocol):
    def embed(self, texts: Sequence[str]) -> np.ndarray:
        """Unit-length sentence vectors, one row per text."""
        ...


class MiniLMEmbedder:
    """Mean-pooled, normalised states of the frozen text encoder the controller already loads
    (one copy per process)."""

    def embed(self, texts: Sequence[str]) -> np.ndarray:
        from vita_e.policy.text_encoder import shared_text_encoder

        states, mask = shared_text_encoder().encode(list(texts))
        m = mask[..., None].astype(np.float32)
        v = (states.astype(np.float32) * m).sum(1) / np.maximum(m.sum(1), 1.0)
        return v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-9)


def _one_edit(a: str, b: str, transpose_only: bool) -> bool:
    """``a`` is ``b`` with two neighbouring letters swapped, or (unless ``transpose_only``) one
    letter missing or extra. Never a letter changed: "breeze" is not "freeze"."""
    if len(a) == len(b):
        diff = [i for i in range(len(a)) if a[i] != b[i]]
        return len(diff) == 2 and diff[1] == diff[0] + 1 and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]]
    if transpose_only or abs(len(a) - len(b)) != 1:
        return False
    short, long_ = (a, b) if len(a) < len(b) else (b, a)
    return any(long_[:i] + long_[i + 1:] == short for i in range(len(long_)))


def _same(token: str, word: str) -> bool:
    """Equal, or equal once the token's doubled letters are single, for a word that has none
    ("sstop", "stoop" are "stop"; "to" is never "too")."""
    return token == word or (collapse(word) == word and collapse(token) == word)


def _word_matches(token: str, word: str) -> bool:
    """:func:`_same`, or a slip: words of five letters or more also match with one letter
    missing, extra or swapped; words of four only with a swap ("hlat", "sotp": "stomp" and
    "shop" are words of their own)."""
    if _same(token, word):
        return True
    if len(word) < 4 or token in NEVER_FUZZY:
        return False
    return _one_edit(collapse(token) if collapse(word) == word else token, word, transpose_only=len(word) < 5)


class StopDetector:
    """Words first, then meaning; see the module docstring. ``embedder=None`` uses words only."""

    def __init__(self, vocabulary: StopVocabulary | None = None, *,
                 embedder: SentenceEmbedder | None | str = "minilm",
                 near_enough: float = NEAR_ENOUGH, clear_margin: float = CLEAR_MARGIN) -> None:
        self.vocabulary = vocabulary or load_vocabulary()
        self.embedder: SentenceEmbedder | None = MiniLMEmbedder() if embedder == "minilm" else embedder  # type: ignore[assignment]
        self.near_enough, self.clear_margin = near_enough, clear_margin
        self._examples: tuple[np.ndarray, np.ndarray] | None = None
        v = self.vocabulary

        self._stop, self._hold, self._not_stop = v.stop, v.hold, v.not_stop
        self._cue_words = frozenset(w for p in (*self._stop, *self._hold) for w in p)

    @classmethod
    def from_files(cls, extra: Sequence[Path | str] = (), **kwargs: Any) -> StopDetector:
        return cls(load_vocabulary(extra), **kwargs)

    # ------------------------------------------------------------------ API --
    def _tokens(self, text: str) -> tuple[list[str], list[str], list[int], set[int]]:
        """(raw words, normalised collapsed words, the clause of each, the words a comma follows).
        Letters spelled one by one are one word ("s t o p"); a word glued from stop words is
        those words ("stopstop", "holdon")."""
        raw: list[str] = []
        words: list[str] = []
        clause: list[int] = []
        commas: set[int] = set()
        spelled: list[bool] = []  # each word: made of letters said one by one so far
        n = 0
        for w in _RAW_WORD.findall(text):
            if w in _CLAUSE_END:
                n += 1
                continue
            if w == ",":
                if words:
                    commas.add(len(words) - 1)
                continue
            norm = normalise_word(w)
            if not norm:
                continue
            if len(norm) == 1 and spelled and spelled[-1] and clause[-1] == n and len(words) - 1 not in commas:
                raw[-1] += w
                words[-1] = normalise_word(raw[-1])
                continue
            for part in self._unglue(norm):
                raw.append(w if part == norm else part)
                words.append(part)
                clause.append(n)
                spelled.append(len(norm) == 1 and w.isalpha())
        return raw, words, clause, commas

    def _unglue(self, word: str) -> list[str]:
        if len(word) < 5 or word in self._cue_words:
            return [word]
        known = self._cue_words | _GLUE
        best: dict[int, list[str]] = {0: []}
        for i in range(1, len(word) + 1):
            for j in range(max(0, i - 8), i):
                if j in best and word[j:i] in known and i not in best:
                    best[i] = [*best[j], word[j:i]]
        parts = best.get(len(word))
        return parts if parts and len(parts) > 1 and any(p in self._cue_words for p in parts) else [word]

    def detect(self, text: str) -> StopVerdict:
        """Words, then (if they leave it open) meaning."""
        verdict = self.detect_words(text)
        return self.by_meaning(text) if verdict.undecided else verdict

    @property
    def has_meaning(self) -> bool:
        return self.embedder is not None

    def detect_words(self, text: str) -> StopVerdict:
        """The words alone (well under a millisecond): a verdict, or ``undecided`` when the
        utterance holds no stop word and no request for a task."""
        raw, words, clause, commas = self._tokens(text)
        if not words:
            return StopVerdict(False, why="no words")
        # a not-stop phrase never reaches across a comma either ("no, don't, stop!")
        covered = {i for phrase in self._not_stop for start in self._find(words, clause, phrase, fuzzy=False)
                   if not commas & set(range(start, start + len(phrase) - 1))
                   for i in range(start, start + len(phrase))}
        shouting = sum(w.isupper() for w in raw) > len(raw) / 2
        cue_seen = False
        dropped: list[str] = []
        for kind, phrases in (("stop", self._stop), ("hold", self._hold)):
            for phrase in phrases:
                for start in self._find(words, clause, phrase, fuzzy=True):
                    cue_seen = True
                    end = start + len(phrase)
                    said = " ".join(raw[start:end])
                    if covered & set(range(start, end)):
                        dropped.append(f"{said!r} inside a not-stop phrase")
                    elif self._to_a_person(text, raw, words, clause, start, end, shouting):
                        dropped.append(f"{said!r} said to a person")
                    elif self._negated(words, clause, commas, start, phrase):
                        dropped.append(f"{said!r} negated (\"no need to stop\", \"don't halt\")")
                    elif self._as_a_noun(words, clause, start):
                        dropped.append(f"{said!r} used as a noun (\"came to a halt\")")
                    elif (kind == "hold" and phrase in _TRANSITIVE and (end - 1) not in commas
                          and any(w in TASK_OBJECTS for w in words[end:end + 3])):
                        dropped.append(f"{said!r} is the request itself (\"hold up the can\")")
                    elif kind == "hold" and self._request_after(words, end):
                        dropped.append(f"{said!r} then a request for a task (a switch)")
                    else:
                        return StopVerdict(True, said, "words", f"{kind} phrase {' '.join(phrase)!r}")
        if cue_seen:
            return StopVerdict(False, why="; ".join(dropped))
        if self._request_after(words, 0):  # a request for a task, with no stop word: not a stop
            return StopVerdict(False, why="no stop word; a request for a task")
        return StopVerdict(False, why="no stop word", undecided=self.has_meaning)

    # ------------------------------------------------------------ internals --
    @staticmethod
    def _find(words: list[str], clause: list[int], phrase: tuple[str, ...], fuzzy: bool) -> list[int]:
        """Where ``phrase`` occurs within one clause ("don't! stop!" holds no "don't stop")."""
        n = len(phrase)
        match = _word_matches if fuzzy else _same
        return [i for i in range(len(words) - n + 1)
                if clause[i] == clause[i + n - 1] and all(match(words[i + k], phrase[k]) for k in range(n))]

    def _to_a_person(self, text: str, raw: list[str], words: list[str], clause: list[int], start: int,
                     end: int, shouting: bool) -> bool:
        """Said to a person: a vocative word within two words before or three after the match
        ("stop it, you two"), a name (capitalised, not at the start, not all capitals) within
        three words after it ("Hold on a sec, Sarah"), or a name opening the sentence before a
        comma ("Jimmy, stop teasing your brother")."""
        near = range(max(0, start - 2), min(len(words), end + 4))
        if any(words[i] in _PEOPLE and "'" not in raw[i] for i in near if not start <= i < end):
            return True
        if " ".join(words[end:end + 2]) == "you two" or " ".join(words[max(0, start - 2):start]) == "you two":
            return True
        if shouting:
            return False
        for i in range(end, min(len(raw), end + 3)):
            w = raw[i]  # capitalised, and not because it opens a sentence ("Stop! You'll hit it.")
            if clause[i] == clause[i - 1] and _NAME.match(w) and w not in _NOT_NAMES:
                return True
        first = _NAME_THEN_COMMA.match(text)
        return (first is not None and 0 < start <= 3 and first.group(1) not in _NOT_NAMES
                and normalise_word(first.group(1)) in NAMES)

    @staticmethod
    def _negated(words: list[str], clause: list[int], commas: set[int], start: int,
                 phrase: tuple[str, ...]) -> bool:
        """A negation just before the match, with no comma or sentence end between: "don't halt",
        "no need to stop", "I didn't say stop" (not "don't do anything, stop!", and not a phrase
        that is a negation itself: "don't move")."""
        if phrase[0] in _NEGATIONS:
            return False
        first = start
        while first > max(0, start - 3) and clause[first - 1] == clause[start] and (first - 1) not in commas:
            first -= 1
        before = words[first:start]
        text = " ".join(before)
        return any(w in _NEGATIONS for w in before) or any(n in text for n in _NEGATING_PHRASES)

    @staticmethod
    def _as_a_noun(words: list[str], clause: list[int], start: int) -> bool:
        """A stop word after an article or a possessive is a noun: "came to a halt", "the third
        stop", "a freeze on rents" (not "emergency": "there's an emergency")."""
        if words[start] == "emergency":
            return False
        return start > 0 and clause[start - 1] == clause[start] and words[start - 1] in _DETERMINERS

    @staticmethod
    def _request_after(words: list[str], end: int) -> bool:
        """A request for a task after ``end``: a verb (not negated) and an object of a task
        within six words of it ("put ... down" is no task), or the toy then "in" a basket."""
        for i in range(end, len(words)):
            w = words[i]
            if w in TASK_VERBS and not any(x in _NEGATING for x in words[max(end, i - 2):i]):
                ahead = words[i + 1:i + 7]
                if any(x in TASK_OBJECTS for x in ahead) and not (
                        w in ("put", "set", "place") and {"down", "back"} & set(words[i + 1:i + 6])):
                    return True
            if w in _TOYS:
                ahead = words[i + 1:i + 11]
                if any(x in _INTO for x in ahead) and any(x in _BASKETS for x in ahead):
                    return True
        return False

    def by_meaning(self, text: str) -> StopVerdict:
        """The embedding's verdict on an utterance the words left open (tens of ms on a CPU)."""
        if self.embedder is None or not (self.vocabulary.stop_examples and self.vocabulary.not_stop_examples):
            return StopVerdict(False, why="no stop word")
        stop_e, not_e = self._example_vectors()
        q = self.embedder.embed([text])[0]
        s, n = stop_e @ q, not_e @ q
        best, rival = float(s.max()), float(n.max())
        example = self.vocabulary.stop_examples[int(s.argmax())]
        if best >= self.near_enough and best - rival >= self.clear_margin:
            return StopVerdict(True, example, "meaning", f"like {example!r} ({best:.2f}; nearest non-stop {rival:.2f})")
        return StopVerdict(False, why=f"no stop word; nearest stop example {best:.2f}, non-stop {rival:.2f}")

    def _example_vectors(self) -> tuple[np.ndarray, np.ndarray]:
        if self._examples is None:
            assert self.embedder is not None
            self._examples = (self.embedder.embed(self.vocabulary.stop_examples),
                              self.embedder.embed(self.vocabulary.not_stop_examples))
        return self._examples
