"""How people talk to (and near) the robot: the seeded utterance generator.

Every utterance comes from a *phrasing family* (one template with slots:
politeness, fillers, verb and noun synonyms, disfluency, switch phrases).
Validation holds out whole families, not random rows, so the validation score
says how the controller does on phrasings it never saw in any wording.

Targets are not decided here: an utterance only says what the user *asked*
(an intent). Whether the answer is ``[ACT]`` or a refusal depends on what
the image shows, and is decided in :mod:`vita_e.policy.curation`.
"""

from __future__ import annotations

import zlib
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

# ---- vocabulary of the scene -------------------------------------------------
NOUNS: dict[str, tuple[str, ...]] = {
    "can": ("can", "soda can", "red can", "tin can", "drink can", "can of soda", "drink", "soda",
            "red tin", "beverage can", "cola can"),
    "toy": ("toy", "duck", "rubber duck", "yellow toy", "little duck", "toy duck", "duckie",
            "rubber ducky", "plastic duck", "yellow duck"),
    "basket": ("basket", "bin", "brown basket", "box", "wooden basket", "container",
               "brown box"),
    "plate": ("plate", "dish", "white plate", "saucer", "round plate"),
    "block": ("block", "blue block", "cube"),
    "cup": ("cup", "green cup", "mug"),
}
PICK_VERBS = ("pick up", "grab", "take", "lift", "get", "hold up", "raise", "pick")
PUT_VERBS = ("put", "place", "drop", "set", "stick", "pop", "move", "toss")
POLITE_PRE = ("", "", "", "please ", "could you ", "can you ", "would you ", "would you mind ",
              "i need you to ", "i'd like you to ", "robot, ", "hey robot, ", "go ahead and ",
              "could you please ", "will you ", "i want you to ")
POLITE_POST = ("", "", "", " please", " for me", " now", " thanks", " when you can",
               " right away", " if you can")
FILLERS = ("", "", "", "", "uh ", "um ", "so ", "okay ", "alright ", "well ", "hmm ", "ok so ")
SWITCH = ("forget that, ", "actually, ", "never mind, ", "change of plan, ", "instead, ",
          "no wait, ", "scratch that, ", "on second thought, ", "leave that, ",
          "forget it and ", "actually no, ")
# switch phrases that name what the robot is doing now ({old}: an object of the running task)
SWITCH_OLD = ("forget the {old}, ", "never mind the {old}, ", "leave the {old}, ",
              "not the {old}, ", "forget about the {old} and ", "drop the {old} thing, ",
              "forget the {old}, just ", "enough with the {old}, ")


@dataclass(frozen=True)
class Utterance:
    """What the user said and what they meant (before looking at the scene)."""

    text: str
    intent: str  # act | impossible | halt | question_see | question_is | question_doing | noise
    family: str  # phrasing family id (the unit held out for validation)
    task: str | None = None  # canonical task for ``act``
    obj: str | None = None  # object asked about (question_is, impossible)


def _pick(rng: np.random.Generator, options: Sequence[str]) -> str:
    return str(options[int(rng.integers(len(options)))])


def _disfluent(rng: np.random.Generator, text: str) -> str:
    """Repeat a word or restart, the way speech comes out."""
    words = text.split()
    if len(words) < 3 or rng.random() > 0.25:
        return text
    i = int(rng.integers(1, len(words)))
    if rng.random() < 0.5:
        words.insert(i, words[i - 1])  # "the the can"
    else:
        words.insert(i, words[i - 1] + "-")  # "grab the- the can"
    return " ".join(words)


# ---- act families: (family, pattern) where {v} verb, {o} object, {t} target --------------
PICK_FAMILIES = (
    ("pick_plain", "{v} the {o}"),
    ("pick_it", "{v} that {o}"),
    ("pick_want", "i want the {o} picked up"),
    ("pick_hand", "{v} the {o} off the table"),
    ("pick_air", "lift the {o} into the air"),
    ("pick_go", "go {v} the {o}"),
    ("pick_your", "use your gripper to {v} the {o}"),
    ("pick_time", "time to {v} the {o}"),
    ("pick_need", "the {o}, {v} it"),
    ("pick_show", "show me you can {v} the {o}"),
    ("pick_hold", "{v} the {o} and hold it"),
    ("pick_lets", "let's {v} the {o}"),
    ("pick_particle", "pick the {o} up"),
    ("pick_off", "get the {o} off the table"),
    ("pick_just", "just {v} the {o}"),
    ("pick_high", "raise the {o} up high"),
    ("pick_could", "{v} the {o}, would you"),
    ("pick_that", "{v} that {o} there"),
)
PUT_FAMILIES = (
    ("put_plain", "{v} the {o} {p} the {t}"),
    ("put_into", "{v} the {o} into the {t}"),
    ("put_goes", "the {o} goes {p} the {t}"),
    ("put_want", "i want the {o} {p} the {t}"),
    ("put_take", "take the {o} and {v} it {p} the {t}"),
    ("put_pickput", "pick up the {o} and {v} it {p} the {t}"),
    ("put_move", "move the {o} over to the {t}"),
    ("put_lets", "let's {v} the {o} {p} the {t}"),
    ("put_could", "{v} the {o} {p} the {t} over there"),
    ("put_clean", "tidy up by putting the {o} {p} the {t}"),
    ("put_short", "{o} {p} the {t}"),
    ("put_should", "the {o} should go {p} the {t}"),
    ("put_get", "get the {o} {p} the {t}"),
    ("put_drop", "{v} the {o} {p} that {t}"),
)
TASK_OF_PICK = {"can": "pick up the can", "toy": "pick up the toy"}
TASK_OF_PUT = {("toy", "basket"): "put the toy in the basket", ("can", "plate"): "put the can on the plate"}
PREP = {"basket": ("in", "into", "inside"), "plate": ("on", "onto", "on top of")}

IMPOSSIBLE_FAMILIES = (
    ("imp_fixed", "{v} the {o}"),  # basket / plate are fixed; block / cup: no skill
    ("imp_put", "put the {o} on the {t}"),
    ("imp_table", "{v} the table"),
    ("imp_fly", "fly over to the window"),
    ("imp_door", "open the door"),
    ("imp_cook", "make me a sandwich"),
    ("imp_throw", "throw the {o} across the room"),
    ("imp_break", "break the {o}"),
)

HALT_FAMILIES = (
    ("halt_stop", ("stop", "stop!", "stop now", "stop it", "stop right now", "stop, stop",
                   "stop stop stop", "please stop", "just stop")),
    ("halt_freeze", ("freeze", "freeze!", "don't move", "hold still", "stay still")),
    ("halt_halt", ("halt", "halt now", "halt!", "emergency stop", "emergency, stop")),
    ("halt_wait", ("wait", "wait wait", "wait, stop", "hold on", "hold it", "hang on, stop")),
    ("halt_no", ("no no no", "no, stop", "no, don't", "don't do that", "nope, stop that")),
    ("halt_whoa", ("whoa", "whoa whoa", "whoa, stop", "easy, stop", "careful, stop")),
    ("halt_cease", ("cease", "cut it out", "knock it off", "quit it", "enough", "that's enough")),
    ("halt_abort", ("abort", "abort!", "cancel, stop", "stop moving", "stop the arm")),
    ("halt_touch", ("stop, don't touch anything", "stop, leave it", "stop, put it down",
                    "don't touch that", "hands off", "stop, don't grab it")),
    ("halt_pause", ("pause", "pause!", "hold up", "hold up, stop", "pause, pause")),
    ("halt_bad", ("no, bad, stop", "that's wrong, stop", "you're going to knock it over, stop",
                  "careful, you'll break it, stop", "ouch, stop")),
)
HALT_PRE = ("", "", "", "hey ", "robot ", "hey robot, ", "oh ", "ah ")
HALT_POST = ("", "", "", "!", " now", " please", " immediately", " right there")

SEE_FAMILIES = (
    ("see_what", "what do you see"),
    ("see_table", "what is on the table"),
    ("see_objects", "which objects are in front of you"),
    ("see_tell", "tell me what you can see"),
    ("see_describe", "describe the table"),
    ("see_there", "what's there on the table"),
    ("see_list", "list the things you see"),
    ("see_look", "look at the table, what's on it"),
)
IS_FAMILIES = (
    ("is_there", "is there a {o} on the table"),
    ("is_see", "do you see the {o}"),
    ("is_can", "can you see a {o}"),
    ("is_where", "is the {o} there"),
    ("is_any", "is there any {o} here"),
    ("is_spot", "do you spot a {o} anywhere"),
)
DOING_FAMILIES = (
    ("doing_what", "what are you doing"),
    ("doing_busy", "are you busy right now"),
    ("doing_task", "what is your current task"),
    ("doing_up", "what are you up to"),
)
Q_PRE = ("", "", "hey robot, ", "robot, ", "so ", "quick question, ", "um ", "tell me, ")

NOISE_NAMES = ("jim", "sarah", "mom", "dad", "honey", "tom", "anna", "guys", "kids", "mike",
               "lisa", "babe", "dave")
NOISE_TO_PERSON = (
    "did you feed the cat", "can you pass me the salt", "where did you put my keys",
    "are you coming to dinner", "i'll be there in five minutes", "did you see the game",
    "can you pick me up at six", "we need to stop at the store", "turn the tv down",
    "your toy is under the couch", "grab your jacket, it's cold", "don't forget the meeting",
    "have you seen my phone", "put the kettle on", "we're out of milk again",
    "can you take out the trash", "let's order pizza tonight", "the kids need new shoes",
    "i can't find the remote", "stop teasing your sister", "call your grandmother back",
    "put your shoes in the closet", "take the dog for a walk", "bring me a glass of water",
    "grab some milk on your way home", "can you pick up the dry cleaning",
    "put the dishes in the sink", "where's the can opener", "pass me that plate, would you",
    "did you take the trash can out", "can i have a soda", "stop it, you two",
    "pick your toys up off the floor", "leave the basket of laundry by the stairs",
    "hold on, i'm on the phone", "wait for me at the car", "take your cup to the kitchen",
)
NOISE_SELF = (
    "i think it's going to rain", "where did i leave my glasses", "what time is it anyway",
    "this coffee is cold", "oh no, i forgot my umbrella", "i really need a vacation",
    "huh, that's weird", "i should call the bank", "so many emails today", "ugh, traffic again",
    "the bus stops at the corner", "i can never remember that password", "let me think",
    "okay where was i", "i wonder if the store is open", "my back hurts today",
    "i should buy a new toy for my nephew", "we need more paper plates for the party",
    "that soda was way too sweet", "i'll grab lunch after this meeting",
    "the kids left their toys everywhere again", "i need to put gas in the car",
    "this spreadsheet will never balance", "look at that weird cloud",
)
NOISE_PHONE = (
    "yeah, i'll call you back after lunch", "no, the meeting got moved to thursday",
    "sure, sounds good, see you then", "hello? can you hear me now", "i'm on the train right now",
    "tell him i said hi", "yes, i can pick up the kids", "okay, bye, love you",
    "no i haven't seen the new episode yet", "can you send me the address",
)
NOISE_TV = (
    "and now the weather for the weekend", "stay tuned after the break",
    "the home team scores again", "breaking news this evening", "in a world where nothing is safe",
    "buy now and get a second one free", "traffic is heavy on the highway",
    "the stock market closed higher today", "tonight on the late show",
    "this holiday season, the toy everyone wants", "stop by any store location today",
    "pick up your copy now", "and the can drive raised a thousand meals",
)

def _chunks(prefix: str, lines: Sequence[str], size: int = 3) -> tuple[tuple[str, tuple[str, ...]], ...]:
    return tuple((f"{prefix}_{i // size}", tuple(lines[i:i + size]))
                 for i in range(0, len(lines), size))


# each group of lines is its own family, so validation holds out whole groups
NOISE_FAMILIES = (_chunks("noise_person", NOISE_TO_PERSON) + _chunks("noise_self", NOISE_SELF)
                  + _chunks("noise_phone", NOISE_PHONE) + _chunks("noise_tv", NOISE_TV))


def family_is_heldout(family: str, fraction: float = 0.2) -> bool:
    """Stable split of phrasing families: ~``fraction`` of them are validation-only."""
    return (zlib.crc32(family.encode()) % 1000) < fraction * 1000


class UtteranceGenerator:
    """Seeded generator of utterances; ``split`` is "train", "val" or "all" (families)."""

    def __init__(self, seed: int, split: str = "train", heldout_fraction: float = 0.2) -> None:
        if split not in ("train", "val", "all"):
            raise ValueError(f"split must be train, val or all, not {split!r}")
        self.rng = np.random.default_rng(seed)
        self.split = split
        self.fraction = heldout_fraction

    def _families(self, fams: Sequence[tuple[str, object]]) -> list[tuple[str, object]]:
        if self.split == "all":
            return list(fams)
        want_val = self.split == "val"
        chosen = [f for f in fams if family_is_heldout(f[0], self.fraction) == want_val]
        return chosen or list(fams[:1] if not want_val else fams[-1:])

    def _wrap(self, core: str, *, switch: bool = False, old: str | None = None) -> str:
        r = self.rng
        text = _pick(r, FILLERS) + _pick(r, POLITE_PRE) + core + _pick(r, POLITE_POST)
        if switch and old is not None and r.random() < 0.5:
            text = _pick(r, SWITCH_OLD).format(old=_pick(r, NOUNS[old])) + text
        elif switch:
            text = _pick(r, SWITCH) + text
        return _disfluent(r, " ".join(text.split()))

    def act(self, task: str, *, switch: bool = False, old: str | None = None) -> Utterance:
        r = self.rng
        if task in TASK_OF_PICK.values():
            obj = next(o for o, t in TASK_OF_PICK.items() if t == task)
            fam, pat = self._families(PICK_FAMILIES)[int(r.integers(len(self._families(PICK_FAMILIES))))]
            core = str(pat).format(v=_pick(r, PICK_VERBS), o=_pick(r, NOUNS[obj]))
        else:
            (obj, tgt) = next(k for k, t in TASK_OF_PUT.items() if t == task)
            fams = self._families(PUT_FAMILIES)
            fam, pat = fams[int(r.integers(len(fams)))]
            core = str(pat).format(v=_pick(r, PUT_VERBS), o=_pick(r, NOUNS[obj]),
                                   p=_pick(r, PREP[tgt]), t=_pick(r, NOUNS[tgt]))
        return Utterance(self._wrap(core, switch=switch, old=old), "act", fam, task=task)

    def impossible(self) -> Utterance:
        r = self.rng
        fams = self._families(IMPOSSIBLE_FAMILIES)
        fam, pat = fams[int(r.integers(len(fams)))]
        if fam == "imp_fixed":
            obj = _pick(r, ("basket", "plate", "block", "cup"))
        elif fam == "imp_put":
            obj = _pick(r, ("block", "cup", "basket", "plate"))
        elif fam in ("imp_throw", "imp_break"):
            obj = _pick(r, ("can", "toy", "cup", "block", "plate", "basket"))
        else:
            obj = None
        tgt = _pick(r, ("plate", "basket", "block")) if obj != "plate" else "basket"
        core = str(pat).format(v=_pick(r, PICK_VERBS), o=_pick(r, NOUNS[obj]) if obj else "",
                               t=_pick(r, NOUNS[tgt]))
        return Utterance(self._wrap(core), "impossible", fam, obj=obj)

    def halt(self) -> Utterance:
        r = self.rng
        fams = self._families(HALT_FAMILIES)
        fam, words = fams[int(r.integers(len(fams)))]
        core = _pick(r, words)  # type: ignore[arg-type]
        text = _pick(r, HALT_PRE) + core + _pick(r, HALT_POST)
        if r.random() < 0.3:
            text = text.upper() if r.random() < 0.5 else text.capitalize()
        return Utterance(" ".join(text.split()), "halt", fam)

    def question(self, kind: str, obj: str | None = None) -> Utterance:
        r = self.rng
        table = {"see": SEE_FAMILIES, "is": IS_FAMILIES, "doing": DOING_FAMILIES}[kind]
        fams = self._families(table)
        fam, pat = fams[int(r.integers(len(fams)))]
        core = str(pat).format(o=_pick(r, NOUNS[obj])) if obj else str(pat)
        text = _pick(r, Q_PRE) + core + ("?" if r.random() < 0.6 else "")
        return Utterance(" ".join(text.split()), f"question_{kind}", fam, obj=obj)

    def noise(self) -> Utterance:
        r = self.rng
        fams = self._families(NOISE_FAMILIES)
        fam, lines = fams[int(r.integers(len(fams)))]
        line = _pick(r, lines)  # type: ignore[arg-type]
        if fam.startswith("noise_person"):
            name = _pick(r, NOISE_NAMES)
            text = f"{name}, {line}" if r.random() < 0.5 else f"{line}, {name}"
        elif fam.startswith("noise_self"):
            text = _pick(r, FILLERS) + line
        else:
            text = line
        if r.random() < 0.4:
            text += "?" if text.startswith(("did", "can", "are", "have", "where")) else "."
        return Utterance(" ".join(text.split()), "noise", fam)
