"""Noised copies of utterances: the typos and speech-recognition slips of real input.

A person typing drops, swaps or doubles a letter ("pick up teh can", "baskket"); a recogniser
writes a near-homophone ("pick up the cam", "put the tory in the baskit"). Evaluations score a
noised copy of each utterance set beside the set itself (``--slips``), so a model or a
detector that only knows clean spelling shows it. The copy is a function of the text and a
seed: the same seed gives the same copy on every machine.

Only content words are changed (nouns, verbs, stop words such as "stop" or "halt"): a slip in
"the" or "in" tells a reader nothing, and changing it would not test understanding.
"""

from __future__ import annotations

import hashlib
import random
import re

# Near-homophones and common mis-hearings of the robot's domain words, as a recogniser writes them.
CONFUSIONS: dict[str, tuple[str, ...]] = {
    "can": ("cam", "kan", "ken", "cann"),
    "toy": ("tory", "toi", "tay", "toey"),
    "duck": ("duk", "doc", "ducked"),
    "basket": ("baskit", "basked", "bask it", "baskets"),
    "plate": ("plait", "plat", "played"),
    "block": ("black", "blok", "blog"),
    "cup": ("cop", "cap", "cub"),
    "pick": ("pik", "peck", "pic"),
    "put": ("putt", "but", "pot"),
    "grab": ("grub", "crab", "grap"),
    "place": ("plays", "plaice"),
    "stop": ("stap", "stob", "stock", "stopp"),
    "halt": ("hault", "holt", "hall"),
    "freeze": ("freez", "frieze", "frees"),
    "wait": ("weight", "wate", "way it"),
    "please": ("pls", "plz", "pleas"),
}

# Words a slip is never put in: a typo in them tests nothing.
FUNCTION_WORDS = frozenset({
    "a", "an", "the", "in", "on", "at", "to", "of", "for", "and", "or", "but", "is", "are", "was",
    "be", "it", "its", "this", "that", "these", "those", "i", "you", "he", "she", "we", "they",
    "me", "my", "your", "our", "their", "his", "her", "them", "him", "us", "with", "from", "up",
    "down", "into", "onto", "out", "off", "over", "by", "as", "so", "if", "then", "than", "too",
    "very", "just", "now", "no", "not", "do", "does", "did", "can't", "don't", "i'm", "it's",
    "what", "which", "who", "how", "why", "when", "where", "there", "here", "some", "any", "all"})

_WORD = re.compile(r"[A-Za-z]+(?:'[A-Za-z]+)?")


def slip_word(word: str, rng: random.Random) -> str:
    """One slip in ``word``: a near-homophone where one is known, else a letter dropped,
    swapped with its neighbour or doubled (capitals are kept: "STOP" gives "STOPP")."""
    lower = word.lower()
    options = CONFUSIONS.get(lower)
    if options and rng.random() < 0.6:
        out = rng.choice(options)
    elif len(lower) < 3:
        out = lower + lower[-1]
    else:
        kind = rng.choice(("drop", "swap", "double"))
        i = rng.randrange(1, len(lower))  # the first letter stays: it is rarely the one mistyped
        if kind == "drop":
            out = lower[:i] + lower[i + 1:]
        elif kind == "swap" and i < len(lower) - 1:
            out = lower[:i] + lower[i + 1] + lower[i] + lower[i + 2:]
        else:
            out = lower[:i] + lower[i] + lower[i:]
    if word.isupper() and len(word) > 1:
        return out.upper()
    return out.capitalize() if word[:1].isupper() else out


def with_slips(text: str, seed: int, per_utterance: int = 1) -> str:
    """``text`` with ``per_utterance`` of its content words slipped (fewer if it has fewer);
    the words chosen and the slips depend only on the text and ``seed``."""
    digest = hashlib.blake2b(f"{seed}\x00{text}".encode(), digest_size=8).digest()
    rng = random.Random(int.from_bytes(digest, "big"))
    spans = [m.span() for m in _WORD.finditer(text) if m.group(0).lower() not in FUNCTION_WORDS]
    chosen = sorted(rng.sample(spans, min(per_utterance, len(spans))))
    out, last = [], 0
    for start, end in chosen:
        out += [text[last:start], slip_word(text[start:end], rng)]
        last = end
    out.append(text[last:])
    return "".join(out)
