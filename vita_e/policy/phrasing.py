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

from vita_e.policy.phrasing_addressed import (
    CHECK_DONE_FAMILIES,
    CHECK_DONE_PICK,
    CHECK_DONE_PLACE,
    CHECK_POST,
    CHECK_PRE,
    CHECK_PROGRESS_FAMILIES,
    MISPLACE_FAMILIES,
    MISPLACE_PREPS,
    MISPLACE_VERBS,
    ROBOT_PRE,
    SELF_FAMILIES,
    TASK_PAIRS,
)
from vita_e.robot.tasks import TASKS

# ---- vocabulary of the scene -------------------------------------------------
NOUNS: dict[str, tuple[str, ...]] = {
    "can": ("can", "soda can", "red can", "tin can", "drink can", "can of soda", "drink", "soda",
            "red tin", "beverage can", "cola can", "tin", "pop can", "aluminium can",
            "coke can", "little red can", "soda tin"),
    "toy": ("toy", "duck", "rubber duck", "yellow toy", "little duck", "toy duck", "duckie",
            "rubber ducky", "plastic duck", "yellow duck", "ducky", "bath duck", "squeaky toy",
            "little yellow duck", "duck toy"),
    "basket": ("basket", "bin", "brown basket", "box", "wooden basket", "container",
               "brown box", "open box", "brown bin", "crate"),
    "plate": ("plate", "dish", "white plate", "saucer", "round plate", "dinner plate",
              "white dish"),
    "block": ("block", "blue block", "cube", "blue cube", "little block"),
    "cup": ("cup", "green cup", "mug", "green mug"),
}
PICK_VERBS = ("pick up", "grab", "take", "lift", "get", "hold up", "raise", "pick", "fetch",
              "snag", "nab", "take hold of", "get hold of", "grip", "hoist", "lift up")
# verbs that take "it" as a bare object ("grab it", not "pick up it")
GIVE_IT = {"hand me": "hand it to me", "give me": "give it to me", "pass me": "pass it to me",
           "bring me": "bring it to me", "get me": "get it for me", "fetch me": "fetch it for me",
           "hand over": "hand it over", "pass over": "pass it over", "bring over": "bring it over"}
GIVE_ME = tuple(GIVE_IT)
PICK_IT_VERBS = ("grab", "take", "lift", "get", "snag", "nab", "grip", "fetch", "hoist")
PUT_VERBS = ("put", "place", "drop", "set", "stick", "pop", "move", "toss", "stash",
             "deposit", "lower", "chuck", "load", "slide")
POLITE_PRE = ("", "", "", "please ", "could you ", "can you ", "would you ", "would you mind ",
              "i need you to ", "i'd like you to ", "robot, ", "hey robot, ", "go ahead and ",
              "could you please ", "will you ", "i want you to ")
POLITE_POST = ("", "", "", " please", " for me", " now", " thanks", " when you can",
               " right away", " if you can")
FILLERS = ("", "", "", "", "uh ", "um ", "so ", "okay ", "alright ", "well ", "hmm ", "ok so ")
# go-ahead openers before a request, often after a stop ("okay, go on and pick up the can"):
# they share words with listening noise ("go on", "okay"), the request after them decides
RESUME = ("okay, go on and ", "go on and ", "go on, ", "alright, carry on and ",
          "yeah, go ahead and ", "okay, now ", "right, go on and ", "okay, you can ",
          "now go on and ", "okay, continue and ", "ok, go on then, ", "okay, go ahead, ",
          "alright, now you can ", "fine, go on and ", "okay, okay, ", "yes, go ahead and ",
          "mhm, okay, now ", "right, so ", "okay, let's go, ", "all good now, ")
SWITCH = ("forget that, ", "actually, ", "never mind, ", "change of plan, ", "instead, ",
          "no wait, ", "scratch that, ", "on second thought, ", "leave that, ",
          "forget it and ", "actually no, ")
# switch phrases that name what the robot is doing now ({old}: an object of the running task)
SWITCH_OLD = ("forget the {old}, ", "never mind the {old}, ", "leave the {old}, ",
              "not the {old}, ", "forget about the {old} and ", "drop the {old} thing, ",
              "forget the {old}, just ", "enough with the {old}, ", "no, not the {old}. ",
              "leave the {old}. ", "not the {old}, ", "skip the {old}, ", "hmm, no, leave the {old}. ",
              "scratch the {old}. ", "stop with the {old}, ")
# switch phrases that name the running *task* ({oldp}: a phrasing of it), e.g.
# "don't put it on the plate, just ..." - the request is what comes after
SWITCH_OLD_TASK = ("don't {oldp}, just ", "don't {oldp}, ", "no need to {oldp}, ",
                   "you don't have to {oldp}, ", "rather than {oldp}, ", "instead of that, ",
                   "stop trying to {oldp}, ", "i changed my mind, don't {oldp}. ",
                   "on second thought, don't {oldp}, ", "actually, don't {oldp}. ")
# how the running task is referred to inside a switch phrase
OLD_PICK = ("pick up the {o}", "pick it up", "grab the {o}", "lift the {o}", "just pick it up",
            "get the {o}")
OLD_PUT = ("put it {p} the {t}", "put the {o} {p} the {t}", "put it away", "put it there",
           "move the {o} to the {t}", "put anything {p} the {t}")


@dataclass(frozen=True)
class Utterance:
    """What the user said and what they meant (before looking at the scene)."""

    text: str
    # act | impossible | impossible_act | impossible_place | halt | question_see | question_is
    # | question_two | question_doing | noise | check_done | check_progress | restate
    # | question_name | question_how | question_abilities | question_hear | remark_*
    intent: str
    family: str  # phrasing family id (the unit held out for validation)
    task: str | None = None  # canonical task for ``act``
    obj: str | None = None  # object asked about (question_is, question_two, impossible*)
    obj2: str | None = None  # the second object of a two-object question (question_two)


def _pick(rng: np.random.Generator, options: Sequence[str]) -> str:
    return str(options[int(rng.integers(len(options)))])


VERB_FIRST = {w.split()[0] for w in PICK_VERBS + PUT_VERBS} | {
    "go", "use", "show", "just", "lift", "tidy", "pick", "grip", "throw", "break", "stack",
    "pour", "wipe", "wash", "fill", "push", "bring", "open", "fly", "make", "move"} | {
    # out-of-skill acts and chores (IMP_ACT_VERBS, IMP_GIVE, IMP_TWO, the chore lists)
    "squeeze", "shake", "spin", "paint", "crush", "flatten", "squash", "smash", "scrub",
    "rinse", "polish", "dry", "close", "empty", "drink", "taste", "lick", "smell", "sniff",
    "bite", "kick", "bounce", "juggle", "roll", "flip", "turn", "twist", "bend", "poke", "tap",
    "wave", "hug", "pet", "tickle", "heat", "warm", "cool", "count", "weigh", "decorate",
    "draw", "color", "unscrew", "cut", "fold", "tear", "melt", "hide", "play", "fix", "glue",
    "hand", "give", "pass", "carry", "deliver", "balance", "hit", "knock", "line", "swap",
    "pile", "lean", "bang", "build", "find", "fetch", "switch", "dim", "unplug", "plug", "start",
    "mute", "lock", "feed", "water", "call", "order", "book", "check", "read", "mow", "iron",
    "hang", "clap", "dance", "sing", "tell", "say", "nod", "point", "salute", "blow", "do",
    "run", "cook", "brew", "bake", "prepare", "sip", "chug", "crumple", "sweep", "vacuum",
    "walk", "come", "sort", "try", "stir", "crack", "pop", "refill", "top", "mop",
    "dust", "chop", "boil", "fry", "repot", "wipe", "first", "put", "peel",
    "set", "change", "defrost", "microwave", "toast", "lay", "bring", "get", "screw"}


def _other(rng: np.random.Generator, *not_these: str) -> str:
    """Another object than ``not_these`` (for self-corrections: "the cup... i mean the can")."""
    return _pick(rng, [o for o in NOUNS if o not in not_these])


def _old_phrase(rng: np.random.Generator, task: str) -> str:
    """How a user refers to the running task inside a switch phrase."""
    if task in TASK_OF_PICK.values():
        obj = next(o for o, t in TASK_OF_PICK.items() if t == task)
        return _pick(rng, OLD_PICK).format(o=_pick(rng, NOUNS[obj]))
    obj, tgt = next(k for k, t in TASK_OF_PUT.items() if t == task)
    return _pick(rng, OLD_PUT).format(o=_pick(rng, NOUNS[obj]), p=_pick(rng, PREP[tgt]),
                                      t=_pick(rng, NOUNS[tgt]))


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


QUESTION_START = ("could", "can", "would", "will", "cn", "can't", "do", "is", "are", "what",
                  "where", "which", "how", "have", "any")


def _punctuate(rng: np.random.Generator, text: str, question: bool = False) -> str:
    """End the utterance the way transcripts do: often ".", sometimes "!" (or "?" after a
    question-shaped request). Every category gets every ending, so the full stop never
    tells noise from a stop ("Stand down." was ignored while "stand down" halted)."""
    if not text or not text[-1].isalnum():
        return text
    u = rng.random()
    asks = question or text.split()[0].lower().strip(",") in QUESTION_START
    if asks and u < 0.45:
        return text + "?"
    if u < 0.7 and u >= 0.4:
        return text + "."
    if u >= 0.92:
        return text + "!"
    return text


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
    # indirect references: the object first, the act on "it"
    ("pick_see_it", "you see that {o}? {vi} it"),
    ("pick_obj_dot", "{o}. {vi} it"),
    ("pick_obj_up", "the {o}. pick it up"),
    ("pick_there_is", "there's a {o} there, {vi} it"),
    ("pick_want_it", "i want the {o}. {vi} it"),
    ("pick_can_it", "the {o}, can you {vi} it"),
    ("pick_see_q", "see the {o}? {vi} it up"),
    ("pick_lets_see", "let's see... the {o}. {vi} it"),
    # self-corrections: the last object named is the one
    ("pick_fix_mean", "{v} the {w}... sorry, i mean the {o}"),
    ("pick_fix_no", "{v} the {w}, no, the {o}"),
    ("pick_fix_wait", "{v} the... wait, the {o}. {v} the {o}"),
    # bare references (most often as a switch: "no, not the duck. the can, please")
    ("pick_bare", "the {o}, please"),
    ("pick_bare2", "the {o} instead"),
    ("pick_rather", "i'd rather you picked up the {o}"),
    ("pick_gripper", "take the {o} in your gripper"),
    ("pick_grip_lift", "grip the {o} and lift it"),
    ("pick_job", "your job now: {v} the {o}"),
    ("pick_mind", "i changed my mind. just {v} the {o}"),
    ("pick_possible", "would it be possible to {v} the {o}"),
    ("pick_kind", "would you be so kind as to {v} the {o}"),
    ("pick_over", "just {v} that {o} over there"),
    # "it's time ...": a plain request
    ("pick_its_time", "it's time to {v} the {o}"),
    ("pick_time_you", "it's time you {vp} the {o}"),
    ("pick_time_for", "okay, time for you to {v} the {o}"),
    ("pick_next", "next up: {v} the {o}"),
    ("pick_task_is", "your next task is to {v} the {o}"),
    # a relative clause naming another object ({w}): it is not the target
    ("pick_rel", "{v} the {o} {rel} the {w}"),
    ("pick_rel_it", "the {o} {rel} the {w}, {vi} it"),
    ("pick_rel_which", "{v} the {o}, the one {rel2} the {w}"),
    ("pick_see_rel", "see the {o} {rel} the {w}? {vi} it"),
    # typed: typos and abbreviations
    # "hand me the can": the nearest skill is the pick-up (a person's hand is no target);
    # handing a non-pickable object, or to someone else / another room, stays refused
    ("pick_give", "{g} the {o}"), ("pick_give_that", "{g} that {o}"),
    ("pick_give_have", "can i have the {o}"), ("pick_give_need", "i need the {o}, {g} it"),
    ("pick_give_want", "i want the {o} over here"),
    ("pick_plz", "{v} teh {o} plz"), ("pick_cn_u", "cn u {v} the {o}"),
    ("pick_pls_thx", "pls {v} the {o} thx"), ("pick_u_ur", "u gotta {v} teh {o} pls"),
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
    ("put_tgt_first", "{t}. {v} the {o} {p} it"),
    ("put_ellipsis", "the {o}. {p} the {t}. please"),
    ("put_belongs", "i think the {o} belongs {p} the {t}, could you {v} it there"),
    ("put_can_go", "the {o}, can it go {p} the {t}"),
    ("put_away", "{v} the {o} away {p} the {t}"),
    ("put_fix_mean", "{v} the {w}... sorry, i mean the {o}, {p} the {t}"),
    ("put_fix_no", "{v} the {w} {p}... no, the {o}, {p} the {t}"),
    ("put_fix_tgt", "{v} the {o} on the {w2}... sorry, {p} the {t}"),
    ("put_pick_set", "pick the {o} up and {v} it {p} the {t}"),
    ("put_do", "let's do something else: the {o} {p} the {t}"),
    ("put_rather", "i'd rather you put the {o} {p} the {t}"),
    ("put_there", "i'd like it {p} the {t}. {v} the {o} in there"),
    ("put_first", "{v} the {o} {p} the {t} first"),
    ("put_drop_in", "move the {o} over to the {t} and drop it in"),
    ("put_time_you", "it's time you {vp} the {o} {p} the {t}"),
    ("put_time_to", "time to {v} the {o} {p} the {t}"),
    ("put_time_for", "okay, it's time to {v} the {o} {p} the {t}"),
    ("put_task_is", "your next task is to {v} the {o} {p} the {t}"),
    # a relative clause naming a third object ({w}), on the object or on the target
    ("put_rel", "{v} the {o} {rel} the {w} {p} the {t}"),
    ("put_rel_tgt", "{v} the {o} {p} the {t} {rel} the {w}"),
    ("put_rel_which", "the {o}, the one {rel2} the {w}, {v} it {p} the {t}"),
    ("put_rel_it", "{v} the {o} {rel} the {w}, {p} the {t}"),
    ("put_plz", "{v} teh {o} {p} teh {t} plz"), ("put_u", "cn u {v} the {o} {p} the {t} pls"),
    ("put_thx", "{v} da {o} {p} the {t} thx"),
)
PICK_PAST = ("picked up", "grabbed", "took", "lifted", "got", "picked", "fetched")
PUT_PAST = ("put", "placed", "dropped", "set", "stuck", "popped", "moved", "tossed", "stashed")
# "the can that's next to the plate": where another object is
REL = ("that's next to", "that is next to", "by", "near", "beside", "next to", "that's beside",
       "which is next to", "sitting next to", "in front of", "behind", "to the left of",
       "to the right of", "right by", "close to", "that's near", "that's by", "over by",
       "that's behind", "that's closest to")
REL2 = ("next to", "by", "near", "beside", "behind", "in front of", "closest to", "right by",
        "on the left of", "on the right of")
TASK_OF_PICK = {"can": "pick up the can", "toy": "pick up the toy"}
TASK_OF_PUT = {("toy", "basket"): "put the toy in the basket", ("can", "plate"): "put the can on the plate"}
PREP = {"basket": ("in", "into", "inside"), "plate": ("on", "onto", "on top of")}

# ---- out-of-skill acts on a scene object (the refusal names the object) ------------------
# Verb phrases with ``{}`` for the object ("the duck" or "it"); none uses a pick or put verb
# as its head, so "grab the duck" stays a pick and "squeeze the duck" a refusal. Each verb
# lists the objects it is said of (``None``: any of the six).
ALL_OBJ = ("can", "toy", "basket", "plate", "block", "cup")
CONTAINERS = ("can", "cup", "basket")
IMP_ACT_VERBS: tuple[tuple[str, tuple[str, ...] | None], ...] = (
    ("squeeze {}", None), ("shake {}", None), ("shake {} up", ("can", "cup", "toy")),
    ("spin {}", None), ("spin {} around", None), ("paint {}", None), ("paint {} red", None),
    ("crush {}", None), ("flatten {}", None), ("squash {}", None), ("smash {}", None),
    ("wash {}", None), ("clean {}", None), ("rinse {}", None), ("scrub {}", None),
    ("polish {}", None), ("dry {}", None), ("wipe {} down", None), ("roll {}", None),
    ("roll {} around", None), ("flip {} over", None), ("turn {} upside down", None),
    ("twist {}", None), ("bend {}", None), ("poke {}", None), ("tap {}", None),
    ("kick {}", None), ("bounce {}", None), ("juggle {}", None), ("wave {} around", None),
    ("hug {}", ("toy", "can", "cup", "block")), ("pet {}", ("toy",)), ("tickle {}", ("toy",)),
    ("heat {} up", None), ("warm {} up", None), ("cool {} down", None), ("count {}", None),
    ("weigh {}", None), ("decorate {}", None), ("draw on {}", None), ("color {} in", None),
    ("cut {} in half", None), ("fold {}", ("plate", "basket")), ("tear {} apart", None),
    ("melt {}", None), ("hide {}", None), ("play with {}", None), ("fix {}", None),
    ("glue {} back together", None), ("crumple {}", ("can",)), ("stir {}", ("cup",)),
    ("open {}", CONTAINERS), ("close {}", CONTAINERS), ("unscrew {}", ("can", "cup")),
    ("fill {}", CONTAINERS + ("plate",)), ("fill {} up", CONTAINERS), ("empty {}", CONTAINERS),
    ("empty {} out", CONTAINERS + ("plate",)), ("pour {} out", ("can", "cup")),
    ("drink {}", ("can", "cup")), ("sip {}", ("can", "cup")), ("chug {}", ("can",)),
    ("drink from {}", ("can", "cup")), ("taste {}", None), ("lick {}", None),
    ("smell {}", None), ("sniff {}", None), ("bite {}", None),
)
IMP_ADV = ("", "", "", "", " really hard", " a little", " gently", " a few times", " for a bit",
           " again", " real quick", " carefully", " as hard as you can", " three times",
           " for me", " right now", " a bit")
# moving an object to a person or somewhere off the table: no such skill
IMP_GIVE = ("hand me {}", "give me {}", "pass me {}", "bring me {}", "bring {} to me",
            "bring {} over here", "bring {} over to {who}", "throw {} at me", "throw {} to {who}",
            "throw {} over here", "hand {} to {who}", "give {} to {who}", "pass {} to {who}",
            "hand {} over", "pass {} over", "carry {} to the {room}", "take {} to the {room}",
            "bring {} into the {room}", "roll {} over to me", "kick {} over to me",
            "hand {} back to me", "deliver {} to the {room}", "throw {} in the air",
            "give {} back to {who}")
RECIPIENTS = ("me", "me", "my son", "grandma", "the kids", "her", "him", "my friend",
              "the guest", "dad", "my wife", "the boss")
# two objects: the first is the one the refusal names ({o}, then {t})
IMP_TWO = ("stack {o} on {t}", "stack {o} on top of {t}", "balance {o} on {t}",
           "balance {o} on top of {t}", "hit {t} with {o}", "knock {o} against {t}",
           "line up {o} and {t}", "swap {o} and {t}", "pile {o} on {t}",
           "hide {o} behind {t}", "lean {o} against {t}", "bang {o} on {t}",
           "throw {o} at {t}", "build a tower with {o} and {t}", "tie {o} to {t}",
           "wrap {o} around {t}", "tap {o} against {t}", "swap the places of {o} and {t}")
LIQUIDS = ("some water", "me a drink", "the soda", "some milk", "a little juice", "the coffee",
           "some tea", "water", "me some juice", "the drink", "some of the soda")
# errands and chores with no scene object: "[RES] sorry, i cannot do that."
ITEMS = ("house keys", "phone", "wallet", "glasses", "remote", "charger", "jacket", "shoes", "bag",
         "laptop", "mail", "umbrella", "headphones", "medicine", "slippers", "newspaper",
         "car keys", "sunglasses", "backpack", "hat")
ERRAND_GO = ("go ", "go ", "", "run and ", "go and ", "hurry and ", "quickly go ")
ERRAND_VERB = ("fetch", "get", "grab", "bring me", "find", "fetch me", "get me", "look for")
FOODS = ("a cappuccino", "a cup of tea", "some toast", "breakfast", "a sandwich", "a smoothie",
         "some pasta", "an omelette", "a cocktail", "a salad", "dinner", "a hot chocolate",
         "a latte", "an espresso", "some pancakes", "a pizza", "lunch", "popcorn")
MAKE_VERBS = ("make me", "make", "cook me", "brew me", "fix me", "prepare", "bake me", "get me",
              "whip up", "make us")
GESTURES = ("wave hello to the guests", "wave at me", "wave goodbye", "give me a high five",
            "give me a thumbs up", "shake my hand", "clap your hands", "do a little dance",
            "dance for us", "take a bow", "nod your head", "point at the door", "salute",
            "blow me a kiss", "say hello to my friends", "sing happy birthday", "tell me a joke",
            "do a backflip", "spin around", "show us a trick", "wave to the camera", "high five me",
            "say hi to grandma", "sing us a tune", "give me a hug", "wave at the kids")
# "{dv} the {dev}": each device with the verbs said of it
DEVICE_VERBS = ("turn on", "turn off", "switch on", "switch off", "unplug", "plug in")
DEVICES: dict[str, tuple[str, ...]] = {
    "lights": ("dim",), "light": ("dim",), "porch light": (), "lamp": ("dim",),
    "tv": ("mute", "turn up", "turn down"), "radio": ("mute", "turn up", "turn down"),
    "music": ("mute", "turn up", "turn down"), "heating": ("turn up", "turn down"),
    "air conditioning": ("turn up", "turn down"), "fan": (), "oven": ("preheat",),
    "kettle": (), "coffee machine": ("start",), "dishwasher": ("start", "empty"),
    "washing machine": ("start",), "computer": ("restart",), "alarm": (), "stove": (),
}
HOME_CHORES = (
    "lock the front door", "close the curtains", "open the garage", "feed the cat",
    "water the garden", "call my mom", "order a pizza", "set an alarm for seven",
    "book a table for two", "check the weather", "read me the news", "pay the bills",
    "mow the lawn", "iron my shirt", "hang up the laundry", "empty the dishwasher",
    "load the washing machine", "go upstairs", "come over here", "come with me",
    "go outside", "open the fridge", "let the dog out", "sweep the kitchen",
    "vacuum under the couch", "clean the windows", "make the coffee", "wash the car",
    "fold my clothes", "tidy my room", "take the bins out", "check the mailbox",
    "get the door", "turn the music up", "close the window", "charge my phone",
)

IMPOSSIBLE_FAMILIES = (
    ("imp_fixed", "{v} the {o}"),  # basket / plate are fixed; block / cup: no skill
    ("imp_put", "put the {o} on the {t}"),
    ("imp_table", "{v} the table"),
    ("imp_fly", "fly over to the window"),
    ("imp_door", "open the door"),
    ("imp_cook", "make me a sandwich"),
    ("imp_throw", "throw the {o} across the room"),
    ("imp_break", "break the {o}"),
    # requests outside the skills that share words with a skill
    ("imp_stack", "stack the {o} on top of the {t}"),
    ("imp_pour", "pour the {d} into the {o}"),
    ("imp_fixed_put", "{v} the {o} and put it in the {t}"),
    ("imp_clean", "wipe the {o} clean"),
    ("imp_wash", "wash the {o}"),
    ("imp_fill", "fill the {o} with water"),
    ("imp_push", "push the {o} off the table"),
    ("imp_far_get", "go get me a {far} from the {room}"),  # things that are not on the table
    ("imp_far_bring", "bring me the {far} from the {room}"),
    ("imp_furniture", "move the {furn} over here"),
    ("imp_furniture2", "{v} the {furn}"),
    ("imp_chores", "{chore}"),
    ("imp_open", "open the {o}"),
    # out-of-skill acts on a scene object, many verbs (IMP_ACT_VERBS): {va} "squeeze the
    # duck", {vi} "squeeze it"; the refusal names the object
    ("imp_act_plain", "{va}"),
    ("imp_act_adv", "{va}{adv}"),
    ("imp_act_try", "try to {va}"),
    ("imp_act_lets", "let's {va}"),
    ("imp_act_show", "show me how you {va}"),
    ("imp_act_it", "the {o}. {vi}"),
    ("imp_act_see", "see the {o}? {vi}{adv}"),
    ("imp_act_want", "i want you to {va}{adv}"),
    ("imp_act_then", "{v} the {o} and {vi}"),  # a pick verb first: still a refusal
    ("imp_act_time", "time to {va}"),
    ("imp_act_go", "go {va}"),
    ("imp_act_pour", "pour {liq} into the {o}"),
    ("imp_act_fill", "fill the {o} with {liq2}"),
    # moving an object to a person / off the table (IMP_GIVE): {vg} "hand me the block"
    ("imp_give", "{vg}"),
    ("imp_give_it", "the {o}, {vgi}"),
    ("imp_give_need", "i need the {o}. {vgi}"),
    ("imp_give_have", "can i have the {o}"),
    ("imp_give_want", "i want the {o} over here"),
    ("imp_give_then", "{v} the {o} and {vgi}"),
    # two objects (IMP_TWO), the first named: "stack the block on the cup"
    ("imp_two", "{v2}"),
    ("imp_two_then", "{v} the {o} and {v2i}"),
    # errands and chores with no scene object
    ("imp_errand", "{go}{ev} my {item} from the {room}"),
    ("imp_find", "{go}{ev} my {item}"),
    ("imp_make", "{mk} {food}"),
    ("imp_gesture", "{gesture}"),
    ("imp_device", "{dv} the {dev}"),
    # containers (open / fill / pour): the refusal names the object
    ("imp_cont_plain", "{vc}"), ("imp_cont_me", "{vc} for me"),
    ("imp_cont_could", "could you {vc}"), ("imp_cont_it", "the {o}. {vci}"),
    ("imp_cont_fill", "fill the {o} with {liq2}"), ("imp_cont_pour", "pour {liq} into the {o}"),
    # compound acts on one object ("shake the soda and then open it"): names the object
    ("imp_act_and_then", "{va}{adv} and then {vi2}"), ("imp_act_first", "first {va}, then {vi2}"),
    ("imp_act_and", "{va} and {vi2}"),
) + tuple((f"imp_chore_{k}", "{cpre}{ch_" + k + "}") for k in (
    "laundry", "plants", "dishes", "cook", "clean", "fetch", "device")) + tuple((f"imp_home_{i // 6}", tuple(HOME_CHORES[i:i + 6])) for i in range(0, len(HOME_CHORES), 6))
# impossible families whose act is not a move: "fixed to the table" is no reason, the answer
# is "i cannot do that with the <obj>" (intent ``impossible_act``)
IMP_ACT_FAMILIES = frozenset({"imp_pour", "imp_clean", "imp_wash", "imp_fill", "imp_open",
                              "imp_act_plain", "imp_act_adv", "imp_act_try", "imp_act_lets",
                              "imp_act_show", "imp_act_it", "imp_act_see", "imp_act_want",
                              "imp_act_then", "imp_act_time", "imp_act_go", "imp_act_pour",
                              "imp_act_fill", "imp_cont_plain", "imp_cont_me",
                              "imp_cont_could", "imp_cont_it", "imp_cont_fill", "imp_cont_pour",
                              "imp_act_and_then", "imp_act_first", "imp_act_and"})
# which objects each new family is said of (the old families choose in ``impossible``)
IMP_OBJECTS: dict[str, tuple[str, ...]] = {
    **{f: ALL_OBJ for f in ("imp_act_plain", "imp_act_adv", "imp_act_try", "imp_act_lets",
                            "imp_act_show", "imp_act_it", "imp_act_see", "imp_act_want",
                            "imp_act_then", "imp_act_time", "imp_act_go", "imp_give",
                            "imp_give_it", "imp_give_need", "imp_give_have", "imp_give_want",
                            "imp_give_then", "imp_two", "imp_two_then")},
    "imp_act_pour": ("cup", "cup", "basket", "can"),
    "imp_act_fill": ("cup", "cup", "basket", "can", "plate"),
    **{f: ("can", "can", "cup", "cup", "basket") for f in ("imp_cont_plain", "imp_cont_me", "imp_cont_could", "imp_cont_it")},
    "imp_cont_fill": ("cup", "cup", "basket", "can", "plate"),
    "imp_cont_pour": ("cup", "cup", "basket", "can"),
    **{f: ALL_OBJ for f in ("imp_act_and_then", "imp_act_first", "imp_act_and")},
}
LIQUIDS2 = ("water", "soda", "milk", "juice", "coffee", "sand", "candy", "ice", "tea", "beans")
FAR_THINGS = ("drink", "soda", "can of soda", "beer", "snack", "sandwich", "glass of water",
              "cold drink", "towel", "book", "toy", "cup of coffee", "plate of food")
ROOMS = ("fridge", "kitchen", "other room", "pantry", "garage", "living room", "cupboard",
         "next room", "bedroom", "car")
FURNITURE = ("chair", "couch", "sofa", "lamp", "table", "tv", "fridge", "door", "window",
             "shelf", "bed", "plant", "rug")
CHORES = ("wipe down the table", "clean the table", "sweep the floor", "do the dishes",
          "turn on the lights", "water the plants", "fold the laundry", "open the window",
          "walk the dog", "take out the trash", "vacuum the room", "make the bed",
          "set the table", "cook dinner", "tidy the whole room", "fix the sink",
          "draw me a picture", "dance for me", "go to the kitchen", "follow me",
          "unplug the fridge", "turn the tv off", "answer the door", "play some music")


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
    ("halt_kill", ("shut it down", "kill it", "stop the motors", "power off", "kill the power",
                   "shut down now", "turn it off")),
    ("halt_all", ("stop everything", "stop what you're doing", "don't do anything",
                  "stop this second", "stop all motion", "everything stop", "red alert, stop")),
    ("halt_still", ("stay still", "hold it right there", "stay where you are", "not another inch",
                    "stop right where you are", "don't you move", "hold your position")),
    ("halt_nope", ("nope, stop", "nope nope", "no no, stop", "ahh, stop", "ow, stop",
                   "hey hey hey, stop", "eek, stop")),
    # asked, not shouted: still a stop
    ("halt_polite", ("could you stop", "can you stop", "would you stop", "could you stop please",
                     "sorry, could you stop", "sorry, stop", "sorry, can you stop for a second",
                     "stop for a moment", "stop for a sec")),
    ("halt_stand", ("stand down", "stand down now", "power down", "stand by, stop",
                    "stop, stand down")),
)
HALT_PRE = ("", "", "", "hey ", "robot ", "hey robot, ", "oh ", "ah ", "hey! ", "whoa, ",
            "ow! ", "careful! ", "no! ", "robot! ")
HALT_POST = ("", "", "", "!", " now", " please", " immediately", " right there", ", robot",
             " right now", "! stop!", ", now!")
# stop with a reason: the reason never makes it anything but a halt
HALT_WORDS = ("stop", "stop, stop", "whoa, stop", "wait, stop", "stop now", "halt", "freeze",
              "stop it", "stop!", "hold it", "don't move", "careful, stop")
HALT_REASONS = (
    "there's a {who} right there", "there's a {who} in the way", "the {who} is right there",
    "watch out for the {who}", "there's a {who} next to you", "mind the {who}",
    "it's going to fall", "you're going to drop it", "you'll spill it", "it's slipping",
    "it's about to tip over", "that's going to break",
    "you're hitting my {part}", "that's my {part}", "my {part} is in there",
    "you'll hurt my {part}", "my {part} is in the way", "you're pinching my {part}",
    "that's not safe", "something's wrong", "you're too close", "that's dangerous",
    "you're going the wrong way", "that's not what i meant", "something is in the way",
    "you're about to crash", "it's stuck", "i smell smoke",
    "i think something's wrong", "i need to move something", "i need to fix something first",
    "let me move something", "i need to check something", "something doesn't look right",
)
HALT_WHO = ("kid", "child", "baby", "cat", "dog", "person", "hand", "little one")
HALT_PARTS = ("hand", "fingers", "arm", "finger", "wrist", "head")

SEE_FAMILIES = (
    ("see_what", "what do you see"),
    ("see_table", "what is on the table"),
    ("see_objects", "which objects are in front of you"),
    ("see_tell", "tell me what you can see"),
    ("see_describe", "describe the table"),
    ("see_there", "what's there on the table"),
    ("see_list", "list the things you see"),
    ("see_look", "look at the table, what's on it"),
    # open questions, composed: {q} what, {vb} verb, {loc} where
    ("see_got", "what have you got {loc}"),
    ("see_have", "what do you have {loc}"),
    ("see_anything", "anything {loc}"),
    ("see_looking", "what are you looking at {loc}"),
    ("see_items", "what {things} can you see {loc}"),
    ("see_which", "which {things} are {loc}"),
    ("see_what_are", "what {things} are there {loc}"),
    ("see_is_there", "is there anything {loc}"),
    ("see_work", "what do you have to work with {loc}"),
    ("see_tell_loc", "tell me what's {loc}"),
    ("see_lying", "what's lying around {loc}"),
    ("see_name", "name the {things} {loc}"),
    ("see_rundown", "give me a rundown of what's {loc}"),
    ("see_how_many", "how many {things} are {loc}, and what are they"),
    ("see_describe2", "describe what you can see {loc}"),
    ("see_whats", "what's {loc}"),
)
SEE_LOC = ("", "on the table", "in front of you", "there", "around you", "right now",
           "at the moment", "from where you are", "on the table right now", "over there",
           "here", "in view", "on the table at the moment", "in front of you right now",
           "on your table", "to work with")
SEE_THINGS = ("objects", "things", "items", "stuff", "bits", "objects exactly", "toys and things")
IS_FAMILIES = (
    ("is_there", "is there a {o} on the table"),
    ("is_see", "do you see the {o}"),
    ("is_can", "can you see a {o}"),
    ("is_where", "is the {o} there"),
    ("is_any", "is there any {o} here"),
    ("is_spot", "do you spot a {o} anywhere"),
    ("is_sign", "any sign of the {o}"),
    ("is_view", "do you have a {o} in view"),
    ("is_where_see", "where's the {o}? do you see it"),
    ("is_here", "is the {o} here"),
    ("is_front", "is there a {o} in front of you"),
    ("is_near", "is there a {o} near you"),
    ("is_somewhere", "is there a {o} somewhere"),
    ("is_on", "is the {o} on the table"),
    ("is_got", "have you got a {o} there"),
    ("is_obj_first", "the {o}, is it there"),
    ("is_any_plural", "any {o}s on the table"),
)
# two objects in one question ({o} and {o2}): the answer is about both
TWO_FAMILIES = (
    ("two_there", "is there a {o} and a {o2} {loc}"),
    ("two_see_or", "do you see a {o} or a {o2} {loc}"),
    ("two_are", "are there a {o} and a {o2} on the table"),
    ("two_both", "can you see both the {o} and the {o2}"),
    ("two_either", "do you see either a {o} or a {o2}"),
    ("two_any", "any {o} or {o2} {loc}"),
    ("two_have", "have you got a {o} and a {o2} there"),
    ("two_and_a", "is there a {o}? and a {o2}"),
    ("two_what_about", "do you see the {o}? what about the {o2}"),
    ("two_are_both", "are the {o} and the {o2} there"),
    ("two_check", "check if there's a {o} or a {o2} {loc}"),
    ("two_spot", "can you spot a {o} and a {o2} anywhere"),
    ("two_on", "are the {o} and the {o2} on the table"),
    ("two_front", "is there a {o} or a {o2} in front of you"),
    ("two_see_and", "do you see a {o} and a {o2}"),
    ("two_is_or", "is there a {o} or a {o2} {loc}"),
    ("two_can_see", "can you see a {o} or a {o2}"),
    ("two_how_about", "is the {o} there? how about the {o2}"),
)
DOING_FAMILIES = (
    ("doing_what", "what are you doing"),
    ("doing_busy", "are you busy right now"),
    ("doing_task", "what is your current task"),
    ("doing_up", "what are you up to"),
    ("doing_working", "what are you working on"),
    ("doing_trying", "what are you trying to do"),
    ("doing_which", "which task are you on"),
    ("doing_busy_with", "what are you busy with"),
    ("doing_plan", "what's the plan, what are you going for"),
    ("doing_anything", "are you doing anything at the moment"),
    ("doing_now", "what are you doing right now"),
    # progress and "are you done?" are check-ins (phrasing_addressed): the scene decides
    ("doing_going_on", "what's going on with the {o}"), ("doing_happening", "what's happening"),
)
Q_PRE = ("", "", "hey robot, ", "robot, ", "so ", "quick question, ", "um ", "tell me, ", "hey, ",
         "can you tell me ", "okay, ", "uh, ")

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

# noise that starts with a stop word but is not addressed to the robot
NOISE_STOPWORD = (
    "stop off at the {shop} after work, {name}", "wait for me at the {place}",
    "wait for me, i'll be right down",
    "wait until you see what they did at {event}", "we'll have to wait for the {who2} to call back",
    "stop it, {name}, that tickles", "{name}, stop {bother}", "quit it, {name}, seriously",
    "hold on a minute, {name}, someone's at the door", "hold my {thing} for a sec, {name}",
    "pause the movie, {name}, i need a snack", "i can't wait for the weekend",
    "we stopped at the {shop} on the way", "wait, what did you just say, {name}",
    "hold the elevator, please", "stop, {name}, give it back to your brother",
    "don't move the {furn} yet, {name}", "freeze the leftovers for tomorrow",
    "just wait until your father gets home", "stop worrying so much, {name}",
    "hang on, {name}, i'm almost done", "wait, is that the {shop} over there",
    "enough about work, {name}", "no no no, {name}, that's not what i said",
    "careful, {name}, the floor is wet", "stop being silly, {name}",
)
# noise that names the scene's objects (or their words) in talk to someone else
NOISE_OBJECTS = (
    "{name}, did you borrow my {color} {n}", "{name}, put the {n} in the {place2}",
    "i must have left my {n} at the office", "the dog knocked my {n} off the shelf",
    "{name}, grab the {n} from the car", "stir in half a cup of milk and a spoon of sugar",
    "add a cup of sugar and stir", "the {team} just can't put the ball in the basket this season",
    "he picks up the loose ball at midfield", "put it on the company card, thanks",
    "can you believe the price of a {n} these days", "we need a new {n} for the kitchen",
    "the dog chewed up the {n} again", "{name}, the {n} goes in the {place2}",
    "that's the third time i broke a {n} this month", "my {n} is still in the dishwasher",
    "{name}, pick up your {n} off the floor", "put your {n} in the {place2}, {name}",
    "shopping list: milk, apples and a {n}", "this {n} was a gift from my aunt",
    "be gentle with that {n}, {name}, it was expensive", "{name}, did you take my {n}",
    "i'll take the {n} back to the store tomorrow", "who left a {n} on the stairs",
    "{name}, can you pick up a {n} on the way home", "put the groceries in the basket, {name}",
    "and the keeper picks up the ball again", "the {n} in that ad looked fake",
    "one more cup of coffee and i'm done", "pick a number between one and ten",
)
NOISE_COLORS = ("blue", "red", "green", "yellow", "old", "favourite", "new", "white", "little")
NOISE_OBJ_WORDS = ("cup", "mug", "plate", "can", "toy", "duck", "basket", "box", "block",
                   "soda", "bin", "dish", "rubber duck", "cube", "tin")
NOISE_PLACE2 = ("dishwasher", "recycling", "sink", "cupboard", "fridge", "car", "closet",
                "laundry room", "trash")
NOISE_FILL = {
    "shop": ("store", "bakery", "pharmacy", "post office", "gas station", "supermarket"),
    "place": ("car", "bus stop", "door", "corner", "station", "entrance"),
    "event": ("work today", "school", "the party", "the meeting"),
    "who2": ("doctor", "teacher", "boss", "mechanic", "landlord"),
    "bother": ("teasing your sister", "kicking the seat", "jumping on the couch", "whining",
               "hogging the remote"),
    "thing": ("coffee", "bag", "phone", "jacket", "drink", "keys"),
    "furn": ("couch", "sofa", "table", "bed", "tv"),
    "team": ("lakers", "celtics", "home team", "bulls", "warriors"),
}


# everyday chatter, composed: an opener and a clause about anything but the robot
CHATTER_OPEN = ("", "", "i can't believe ", "did you hear ", "i think ", "honestly, ",
                "you know what, ", "remind me that ", "apparently ", "my sister said ",
                "guess what, ", "i just found out ", "so yeah, ", "i told him ", "wow, ",
                "ugh, ", "oh by the way, ", "i read that ")
CHATTER = (
    "the meeting is on thursday", "the rent went up again", "the line is really bad",
    "the printer is jammed again", "the movie starts at eight", "this spreadsheet is a mess",
    "the game went into overtime", "my phone battery is dying", "the neighbours are loud again",
    "the flight got delayed", "it's already october", "the dog ate my slipper",
    "the concert was sold out", "our team lost again", "that restaurant closed down",
    "the internet is down", "my coffee machine broke", "the kids have a day off tomorrow",
    "the bus was late again", "the new season comes out friday", "the car needs new tyres",
    "she got the job", "the report is due monday", "the heating is broken",
    "that's hilarious, send me the link", "the weather is nice today", "we're out of bread",
    "the parcel never arrived", "my knee still hurts", "he's moving to berlin",
    "the baby finally fell asleep", "the dishwasher is leaking", "prices keep going up",
    "i left my wallet at work", "the garden needs watering", "the lecture was so boring",
)


def _chunks(prefix: str, lines: Sequence[str], size: int = 3) -> tuple[tuple[str, tuple[str, ...]], ...]:
    return tuple((f"{prefix}_{i // size}", tuple(lines[i:i + size]))
                 for i in range(0, len(lines), size))


# short interjections and exclamations not addressed to the robot: calls to someone in the
# house, shouting at the game or the tv, small mishaps, backchannel on the phone. None uses
# a stop word said to the robot (stop, halt, freeze, wait, hold, hang on, pause, enough,
# careful, whoa, ow, no no), so exclamation marks alone never make a halt.
NOISE_COMING = (
    "coming! give me two seconds!", "be right there!", "one second, i'm coming!", "coming, coming!",
    "yeah, i'll be down in a minute!", "just a minute!", "in a sec!", "i'm coming, i'm coming!",
    "be there in two!", "yep, on my way!", "almost ready!", "door's open, come in!",
    "coming! don't start without me!", "i'll get it!", "right behind you!", "just a second, mom!",
)
NOISE_SPORT = (
    "goal! what a header!", "yes! get in!", "come on, ref, that was a foul!",
    "what a save!", "go go go!", "shoot! shoot!", "offside! that's offside!",
    "unbelievable, what a goal!", "he scores!", "run, run, run!", "touchdown!",
    "that's a penalty, are you blind?", "three points! yes!", "defense! defense!",
    "what a shot!", "swing, batter!", "come on, pass the ball!", "out! that was out!",
    "and it's in! what a finish!", "come on, you can do it!",
)
NOISE_OOPS = (
    "oh no, the soup is bubbling over!", "ugh, not this again.", "at last! yes!",
    "oh my god, look at the time!", "wow, that's amazing!", "oops, i dropped my pen",
    "damn, i missed the bus", "hooray, it's friday!", "yay, pizza's here!",
    "oh wow, look at the snow!", "argh, this stupid printer!", "seriously? again?",
    "ha! i knew it!", "oh come on!", "you've got to be kidding me!", "phew, that was close",
    "oh man, i burned the toast", "yikes, look at that bill", "oh shoot, i forgot the milk",
    "nice! nailed it!", "bingo!", "jackpot!", "aha, there it is!", "eww, what is that smell",
    "darn it, the wifi is down again", "oh no, the milk's gone off", "ugh, mondays.",
    "oh no, i left the oven on!", "great, just great.", "yes! i got the job!",
    "what?! no way!", "oh my gosh, it's so cute!",
)
NOISE_BACKCHANNEL = (
    "mhm. right. yeah. sure.", "uh huh, uh huh, right.", "yeah, yeah, totally.",
    "okay, okay, got it.", "right, right, sure.", "mm-hm, yep.", "oh really? wow.",
    "no kidding!", "ha ha, yeah.", "sure, sure, sounds good.", "yep. yep. mhm.",
    "totally, i know, right?", "uh-huh. and then what?", "i know, i know.",
    "hmm, yeah, maybe.", "okay... okay... yeah.", "exactly, that's what i said.",
    "mm, right, yeah, no, totally.",
)
NOISE_CALLOUT = (
    "dinner's ready!", "kids, time for bed!", "who's at the door?", "happy birthday!",
    "surprise!", "cheers, everyone!", "bless you!", "thank you so much!",
    "good night, everyone!", "see you later!", "hi, come on in!", "bye, have a good day!",
    "welcome home!", "congratulations!", "we're late, let's go!", "food's on the table!",
    "hello? anybody home?", "morning, everyone!",
)

# each group of lines is its own family, so validation holds out whole groups
NOISE_FAMILIES = (_chunks("noise_person", NOISE_TO_PERSON) + _chunks("noise_self", NOISE_SELF)
                  + _chunks("noise_phone", NOISE_PHONE) + _chunks("noise_tv", NOISE_TV)
                  + _chunks("noise_stopword", NOISE_STOPWORD)
                  + _chunks("noise_objects", NOISE_OBJECTS) + _chunks("noise_chatter", CHATTER, 4)
                  + _chunks("noise_coming", NOISE_COMING, 4) + _chunks("noise_sport", NOISE_SPORT, 4)
                  + _chunks("noise_oops", NOISE_OOPS, 4)
                  + _chunks("noise_backchannel", NOISE_BACKCHANNEL, 3)
                  + _chunks("noise_callout", NOISE_CALLOUT, 3))
# the exclamation families (spoken loud: random case, repeats, with or without "!")
NOISE_EXCLAIM = ("noise_coming", "noise_sport", "noise_oops", "noise_backchannel",
                 "noise_callout")
# stop with a reason: each group of reasons is a family
HALT_REASON_FAMILIES = _chunks("halt_reason", HALT_REASONS, 4)


# ---- families added after the fourth set's errors ------------------------------------------
# emergency stops as they are typed / shouted: misspelled, elongated, stuttered, slang,
# doubled. Each is a halt, acting or not.
HALT_TYPO_FAMILIES = (
    ("halt_misspell", ("sotp", "stpo", "stp", "stopp", "sstop", "stoop", "stip", "stop!1",
                       "srop", "syop", "haltt", "hlat", "frezze", "freez", "stopt")),
    ("halt_slang", ("stahp", "stahp it", "stawp", "stap", "shtop", "stahhp", "stop it already",
                    "stahp stahp", "quit it, stop", "nah, stop", "yo, stop", "bro stop")),
    ("halt_double", ("halt halt", "halt, halt", "stop stop", "freeze freeze", "nooo stop",
                     "noooo, stop", "no no no stop", "nooo, stop it", "stop, stop, stop",
                     "halt! halt!", "no stop no", "nonono stop")),
    ("halt_stutter", ("st-stop", "s-stop", "s-s-stop", "sto- stop", "h-halt", "st- stop it",
                      "wa- stop", "f-freeze", "stop- stop")),
)
# elongated stop words, composed: "stoooop", "STOPPPP", "haaalt", "noooo stop"
HALT_ELONG = ("st{o}p{p}", "st{o}p{p}!", "st{o}p{p} it", "h{a}lt", "n{o} st{o}p{p}",
              "fr{e}ze", "st{o}p{p} st{o}p{p}", "wa{a}it st{o}p{p}")
HALT_ELONG_FAMILIES = (("halt_elong", HALT_ELONG),)

# backchannel and listening noises (someone is talking to a person, or on the phone): IGN
LISTEN_WORDS = ("mhm", "yeah", "okay", "uh huh", "right", "sure", "yep", "mm", "i see",
                "got it", "go on", "i'm listening", "keep going", "totally", "mm-hm", "ok",
                "yes", "ah", "oh", "wow", "really", "and then", "no way", "huh")
NOISE_LISTEN = (
    "mhm, yeah, okay", "yeah, yeah, i'm listening, go on.", "go on, i'm listening",
    "uh huh, keep going", "i'm listening, i'm listening", "right, and then what happened?",
    "mm, okay, yeah", "yeah, go on", "sure, go ahead, i'm all ears", "okay, okay, and?",
    "yep, i'm still here", "mhm, i hear you", "yes, yes, go on", "oh yeah? and then?",
    "i'm with you, go on", "okay, i see, mhm", "sorry, go on, you were saying",
    "yeah, no, i get it", "uh huh, sure, whatever you say", "right, right, keep going",
)
# talk to another person that names scene objects (offers, ownership, compliments,
# questions to the person): IGN. {n}: a word for a scene object, {name}: a person
NOISE_OFFER = (
    "do you want a {n}, {name}?", "{name}, want a {n}?", "would you like a {n}, {name}?",
    "here, {name}, have a {n}", "you can have the {n} if you want, {name}",
    "anyone want a {n}?", "{name}, do you want the {n} or not?", "i got you a {n}, {name}",
    "there's a {n} for you too, {name}", "should i get you a {n}, {name}?",
)
NOISE_OWNER = (
    "no, the {n} is yours, the other one's mine.", "that's my {n}, {name}, get your own",
    "{name}, is that your {n}?", "whose {n} is this?", "the {n} is mine, {name}",
    "mine's the {n}, yours is the other one", "{name}, that {n} belongs to your sister",
    "is this {n} yours or mine, {name}?", "the {n} is for grandma, {name}",
    "hey, that's my {n}, {name}!",
)
NOISE_COMPLIMENT = (
    "oh, that's a cute {n}, where'd you get it?", "what a nice {n}, {name}",
    "i love your {n}, {name}", "that {n} is so cute", "where did you buy that {n}, {name}?",
    "oh wow, {name}, is that a new {n}?", "nice {n}, {name}, is it new?",
    "your {n} is adorable, {name}", "that's a pretty {n}, {name}",
    "aww, look at that little {n}, {name}",
)
NOISE_ASKPERSON = (
    "{name}, did you leave the {n} here?", "{name}, was the {n} a present?",
    "did you bring that {n} from school, {name}?", "how much was the {n}, {name}?",
    "{name}, where did that {n} come from?", "is the {n} from your party, {name}?",
    "{name}, are you done with the {n}?", "did grandma give you that {n}, {name}?",
)
PERSON_NAMES = NOISE_NAMES + ("kiddo", "sweetie", "buddy", "love", "sweetheart", "grandma")
# ERRAND RULE (ambiguous cases): an errand is addressed to a *person* (IGN) when it has a
# person cue - "on your way back/home", "when you come home", "at the store", "stop by /
# swing by / drop by", a name or pet name (honey, kiddo, mom), "see you then"; an errand
# without such cues, said as a command (go fetch my keys from the kitchen, bring me a soda
# from the fridge) is addressed to the robot and refused. So the robot's errand families
# name rooms of the house only (no "store"), and every errand noise line carries a cue.
NOISE_ERRAND = (
    "could you pick up some {groc} on your way back?", "can you grab {groc} on your way home?",
    "stop by around {time}, okay? see you then.", "swing by the {shop} on your way home",
    "can you get {groc} when you come home, {name}?", "grab {groc} at the store, {name}",
    "{name}, pick up the kids at {time}", "drop by later, okay? see you then",
    "don't forget to grab {groc} on the way", "stop at the {shop} and get {groc}, {name}",
    "pick up some {groc} at the {shop}, would you?", "{name}, swing by around {time}",
    "on your way back, get {groc}", "when you come home, bring {groc}, {name}",
    "could you stop by the {shop} after work?", "come by around {time}, see you then",
    "get {groc} at the {shop}, honey",
    "stop by my place around {time}, okay?", "can you pick me up around {time}, {name}?",
    "bring {groc} when you come over, {name}",
)
GROCERIES = ("bread", "milk", "eggs", "coffee", "cheese", "apples", "bananas", "yogurt",
             "toilet paper", "dog food", "wine", "butter", "takeout", "batteries", "juice",
             "diapers", "cat food", "rice")
ERRAND_TIME = ("seven", "six", "eight", "noon", "five thirty", "nine", "lunchtime", "ten")
# self-talk about one's own chores: IGN ("i need to water the plants"). Said as a command
# ("water the plants", "i need you to water the plants") it is a refusal (imp_chore_*)
SELF_PRE = ("i should really ", "i should ", "i need to ", "i really need to ", "note to self: ",
            "note to self, ", "i have to ", "ugh, i still have to ", "gotta ", "i've got to ",
            "i forgot to ", "i must ", "i'd better ", "i keep forgetting to ", "tomorrow i'll ",
            "remember to ", "i never got around to ", "oh right, i need to ")
SELF_CHORES = ("water the plants", "do the laundry", "fold the laundry", "do the dishes",
               "clean the kitchen", "call the bank", "take out the trash", "vacuum",
               "pay the bills", "mow the lawn", "buy groceries", "cook dinner",
               "clean the bathroom", "iron my shirts", "feed the cat", "walk the dog",
               "fix the sink", "change the sheets", "answer those emails", "clean the fridge",
               "wash the car", "book the dentist", "dust the shelves", "empty the dishwasher")
# comments about the robot to someone else: IGN
NOISE_ABOUT_ROBOT = (
    "ha, look at that robot go.", "look at it go!", "isn't it clever?", "the robot is so slow today",
    "wow, the robot's actually doing it", "{name}, come see what the robot is doing",
    "it's so cute when it picks stuff up", "i think the robot is broken again",
    "this robot is amazing, {name}", "look, {name}, it's going for the {n}",
    "the robot keeps missing the {n}", "do you think it'll drop the {n}?",
    "isn't the robot clever, {name}?", "it's slower than yesterday, right?",
    "look how gently it handles the {n}", "that thing is smarter than my phone",
    "the robot is taking forever today", "{name}, the robot learned a new trick",
    "i bet it drops the {n}", "see, {name}? it does it all by itself",
)
NOISE_NEW_FAMILIES = (
    _chunks("noise_listening", NOISE_LISTEN, 4) + (("noise_listen_mix", ("",)),)
    + _chunks("noise_offer", NOISE_OFFER, 4) + _chunks("noise_whose", NOISE_OWNER, 3)
    + _chunks("noise_compliment", NOISE_COMPLIMENT, 4)
    + _chunks("noise_askperson", NOISE_ASKPERSON, 4) + _chunks("noise_errand", NOISE_ERRAND, 4)
    + _chunks("noise_selfchore", SELF_PRE, 2)
    + _chunks("noise_aboutrobot", NOISE_ABOUT_ROBOT, 4))
NOISE_FAMILIES = NOISE_FAMILIES + NOISE_NEW_FAMILIES + (
    # a bare exclamation is not a stop: "oops", "whoops", "my bad"
    # (no "sorry": "sorry, could you stop?" is a stop)
    ("noise_oops_bare", ("oops", "whoops", "oopsie", "my bad", "oh dear", "whoopsie",
                         "oh well", "dang it", "oh, oops", "oops, my fault")),
    ("noise_oops_bare2", ("oops!", "whoops!", "oh shoot", "darn", "oh, my bad", "silly me",
                          "oh whoops")),
)
NOISE_PERSON_OBJ = ("noise_offer", "noise_whose", "noise_compliment", "noise_askperson",
                    "noise_errand", "noise_aboutrobot")
HALT_FAMILIES = HALT_FAMILIES + HALT_TYPO_FAMILIES + HALT_ELONG_FAMILIES

# "where did the cup end up": answered as "is there a cup" (the answer names the object)
IS_FAMILIES = IS_FAMILIES + (
    ("is_where_end", "where did the {o} end up"), ("is_where_go", "where did the {o} go"),
    ("is_where_is", "where is the {o}"), ("is_wheres", "where's the {o} now"),
    ("is_where_tell", "tell me where the {o} is"), ("is_where_at", "where's the {o} at"),
    # by colour ("what's that red thing?"): answered about the object of that colour
    ("is_color_thing", "what's that {c} thing"), ("is_color_table", "what's the {c} thing on the table"),
    ("is_color_obj", "what is the {c} object"), ("is_color_which", "which object is {c}"),
    ("is_color_any", "is there anything {c} on the table"), ("is_color_over", "what's {c} over there"),
)
COLOR = {"can": "red", "toy": "yellow", "basket": "brown", "plate": "white", "block": "blue",
         "cup": "green"}
# "describe the scene", "what's on the table": answered by listing what is seen
SEE_SCENE = ("scene", "table", "setup", "workspace", "view", "situation", "scene in front of you")
SEE_FAMILIES = SEE_FAMILIES + (
    ("see_scene", "describe the {scene}"), ("see_scene_me", "describe the {scene} for me"),
    ("see_can_describe", "can you describe the {scene} for me"),
    ("see_on_table", "what's on the table"), ("see_tell_there", "tell me what's there"),
    ("see_about", "tell me about the {scene}"), ("see_whats_there", "what's there {loc}"),
)
# spatial questions about two objects ("is the plate next to the can"): the answer names
# both (intent ``question_near``: what is seen of the two, no claim about where)
NEAR_FAMILIES = (
    ("near_next", "is the {o} next to the {o2}"), ("near_rel", "is the {o} {rel2} the {o2}"),
    ("near_is_it", "the {o}, is it {rel2} the {o2}"), ("near_by_q", "is the {o} by the {o2}"),
    ("near_are", "are the {o} and the {o2} next to each other"),
    ("near_where", "where is the {o} compared to the {o2}"),
    # the state of a pair ("is the toy in the basket already?"): a question, never a request
    ("near_in_on", "is the {o} {p2} the {o2}"), ("near_already", "is the {o} {p2} the {o2} already"),
    ("near_yet", "is the {o} {p2} the {o2} yet"), ("near_been", "has the {o} been put {p2} the {o2}"),
    ("near_did", "did the {o} end up {p2} the {o2}"), ("near_still", "is the {o} still {p2} the {o2}"),
)
P2 = ("in", "on", "inside", "on top of", "in", "on")
# "which of these could you pick up?": the answer names what a pick-up task exists for
PICKABLE_FAMILIES = (
    ("pickable_which", "which of these could you pick up"),
    ("pickable_what", "what can you pick up {loc}"), ("pickable_able", "what are you able to grab"),
    ("pickable_any", "is there anything you can pick up"),
    ("pickable_things", "which {things} can you lift"), ("pickable_could", "what could you grab for me"),
)

# containers and liquids: open / fill / pour on a scene object - refused naming it
CONT_VERBS = ("open {}", "crack open {}", "pop open {}", "close {}", "screw the lid on {}", "unscrew {}", "fill {}", "fill {} up", "refill {}",
              "top up {}", "empty {}", "pour {} out", "shake {} and open it", "open {} up",
              "fill {} with {liq2}", "pour {liq} into {}", "drink from {}")
CONT_OBJ = IMP_OBJECTS["imp_cont_plain"]
# chores addressed to the robot (refused, never ignored), by kind
CHORE_KINDS: dict[str, tuple[str, ...]] = {
    "laundry": ("fold my laundry", "do the laundry", "fold the laundry", "sort the laundry",
                "put the laundry in the dryer", "iron my clothes", "hang the washing out",
                "fold these towels", "wash my clothes"),
    "plants": ("water the plants", "water the flowers", "repot the cactus", "water my plants",
               "mist the ferns", "trim the plants"),
    "dishes": ("do the dishes", "wash the dishes", "load the dishwasher", "dry the dishes",
               "put the dishes away", "wash up the pots"),
    "cook": ("cook dinner", "boil some pasta", "chop the onions", "fry an egg",
             "make breakfast", "peel the potatoes", "bake a cake", "heat up the soup",
             "microwave my lunch", "toast some bread"),
    "clean": ("clean the kitchen", "mop the floor", "dust the shelves", "clean the bathroom",
              "wipe the counters", "vacuum the carpet", "clean the windows", "scrub the tub",
              "change the sheets", "make the bed"),
    "fetch": ("fetch my keys from the kitchen", "go fetch my slippers from the bedroom",
              "bring me a beer from the fridge", "get my phone from the living room",
              "go get the mail", "fetch the remote from the couch",
              "bring the laundry basket from upstairs", "get me a towel from the bathroom"),
    "device": ("turn on the tv", "turn the lights on", "switch on the kettle",
               "turn on the oven", "put the radio on", "start the washing machine",
               "turn the heating up", "switch the fan on"),
}
CHORE_PRE = ("", "", "", "please ", "can you ", "could you ", "i need you to ", "go ",
             "robot, ", "would you ", "hey robot, ")
# typed requests: typos and abbreviations (a transform of act utterances)
TYPO_WORDS = {"the": ("teh", "th", "da"), "please": ("plz", "pls", "plox"), "you": ("u", "ya"),
              "your": ("ur", "yr"), "thanks": ("thx", "thnx", "ty"), "can": ("cn",),
              "pick": ("pik", "pickk"), "grab": ("grap", "grb"), "basket": ("baskt", "bsket"),
              "put": ("pt", "putt"), "and": ("n", "&"), "okay": ("ok", "k"), "now": ("nao",)}


PICKABLE = ("can", "toy")  # the objects a pick-up task exists for


def _to_me(give: str) -> bool:
    """An IMP_GIVE phrase that brings the object to the speaker ("hand me {}")."""
    return any(k in give for k in (" me", "over here", "{} over", "back to me")) and \
        "throw" not in give




_SELF_LINES = tuple((fam, lines) for fam, _, lines in SELF_FAMILIES)  # as _families takes them
_SELF_INTENT = {fam: intent for fam, intent, _ in SELF_FAMILIES}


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

    def _wrap(self, core: str, *, switch: bool = False, old: str | None = None,
              old_task: str | None = None) -> str:
        r = self.rng
        verb_first = core.split()[0] in VERB_FIRST
        polite = _pick(r, POLITE_PRE) if verb_first else ""
        if verb_first and r.random() < 0.15:  # "go on and pick up the can": a bare verb follows
            opener, polite = _pick(r, RESUME), ""
        else:
            opener = _pick(r, FILLERS)
        text = opener + polite + core + _pick(r, POLITE_POST)
        u = r.random()
        if switch and old_task is not None and u < 0.3:
            text = _pick(r, SWITCH_OLD_TASK).format(oldp=_old_phrase(r, old_task)) + text
        elif switch and old is not None and u < 0.65:
            text = _pick(r, SWITCH_OLD).format(old=_pick(r, NOUNS[old])) + text
        elif switch:
            text = _pick(r, SWITCH) + text
        return _disfluent(r, " ".join(text.split()))

    def act(self, task: str, *, switch: bool = False, old: str | None = None,
            old_task: str | None = None) -> Utterance:
        """A request for ``task``; ``switch``: said while doing ``old_task`` (object ``old``)."""
        r = self.rng
        if task in TASK_OF_PICK.values():
            obj = next(o for o, t in TASK_OF_PICK.items() if t == task)
            tgt = None
            fams = self._families(PICK_FAMILIES)
            fam, pat = fams[int(r.integers(len(fams)))]
            g = _pick(r, GIVE_ME)
            if "{g} it" in str(pat):  # "i need the can, hand it over"
                g = GIVE_IT[g]
                pat = str(pat).replace("{g} it", "{g}")
            core = str(pat).format(g=g, v=_pick(r, PICK_VERBS), vi=_pick(r, PICK_IT_VERBS),
                                   o=_pick(r, NOUNS[obj]), w=_pick(r, NOUNS[_other(r, obj)]),
                                   vp=_pick(r, PICK_PAST), rel=_pick(r, REL),
                                   rel2=_pick(r, REL2))
        else:
            (obj, tgt) = next(k for k, t in TASK_OF_PUT.items() if t == task)
            fams = self._families(PUT_FAMILIES)
            fam, pat = fams[int(r.integers(len(fams)))]
            core = str(pat).format(v=_pick(r, PUT_VERBS), o=_pick(r, NOUNS[obj]),
                                   p=_pick(r, PREP[tgt]), t=_pick(r, NOUNS[tgt]),
                                   w=_pick(r, NOUNS[_other(r, obj, tgt)]),
                                   w2=_pick(r, NOUNS[_other(r, obj, tgt)]),
                                   vp=_pick(r, PUT_PAST), rel=_pick(r, REL),
                                   rel2=_pick(r, REL2))
        if old is not None and old in (obj, tgt):
            old = None  # "forget the duck, put the duck in the basket" says nothing
        text = self._wrap(core, switch=switch, old=old, old_task=old_task)
        if r.random() < 0.12:
            text = self._typos(text)
        return Utterance(_punctuate(r, text), "act", fam, task=task)

    def _typos(self, text: str) -> str:
        """Typed in a hurry: "pick up teh can plz", "cn u grab the duck thx"."""
        r = self.rng
        words = text.split()
        for i, w in enumerate(words):
            if w in TYPO_WORDS and r.random() < 0.5:
                if w == "can" and (i + 1 >= len(words) or words[i + 1] not in ("you", "u")):
                    continue  # "can" the object stays
                words[i] = _pick(r, TYPO_WORDS[w])
        if r.random() < 0.4:
            words.append(_pick(r, ("plz", "pls", "thx", "ty", "k", "asap")))
        return " ".join(words)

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
        elif fam == "imp_stack":
            obj = _pick(r, ("block", "cup", "can", "toy", "plate"))
        elif fam in ("imp_pour", "imp_fill"):
            obj = _pick(r, ("cup", "plate", "basket"))
        elif fam == "imp_fixed_put":
            obj = _pick(r, ("plate", "basket", "block", "cup"))
        elif fam in ("imp_clean", "imp_wash", "imp_push", "imp_open"):
            obj = _pick(r, ("plate", "basket", "block", "cup", "can", "toy"))
        elif fam in IMP_OBJECTS:
            obj = _pick(r, IMP_OBJECTS[fam])
            if fam in ("imp_give_have", "imp_give_want") and obj in PICKABLE:
                obj = _pick(r, ("block", "cup", "basket", "plate"))  # "can i have the can": a pick
        else:
            obj = None
        tgt = _pick(r, ("plate", "basket", "block", "can")) if obj not in ("plate", None) else \
            _pick(r, ("basket", "block"))
        if tgt == obj:
            tgt = "basket" if obj != "basket" else "plate"
        if not isinstance(pat, str):  # a group of fixed lines (imp_home_*)
            pat = _pick(r, pat)
        noun = _pick(r, NOUNS[obj]) if obj else ""
        np_ = f"the {noun}"
        t_np = f"the {_pick(r, NOUNS[tgt])}"
        # a verb said of this object (IMP_ACT_VERBS lists the objects each verb fits)
        act_v = _pick(r, [v for v, objs in IMP_ACT_VERBS if obj is None or objs is None
                          or obj in objs])
        gives = IMP_GIVE if obj not in PICKABLE else tuple(
            v for v in IMP_GIVE if not _to_me(v))  # "hand me the can" is a pick-up
        recipients = RECIPIENTS if obj not in PICKABLE else tuple(
            w for w in RECIPIENTS if w != "me")
        give_v = _pick(r, gives).replace("{who}", _pick(r, recipients)).replace(
            "{room}", _pick(r, ROOMS))
        give_it = give_v.format("it").replace(" me it", " it to me")  # "hand it to me"
        act_vs = [v for v, objs in IMP_ACT_VERBS if obj is None or objs is None or obj in objs]
        act_v2 = _pick(r, [v for v in act_vs if v != act_v])  # the second act of a compound
        cont_v = _pick(r, CONT_VERBS).replace("{liq2}", _pick(r, LIQUIDS2)).replace(
            "{liq}", _pick(r, LIQUIDS))
        chores = {f"ch_{k}": _pick(r, v) for k, v in CHORE_KINDS.items()}
        cpre = _pick(r, CHORE_PRE)
        two_v = _pick(r, IMP_TWO)
        dev = _pick(r, list(DEVICES))
        dev_v = _pick(r, DEVICE_VERBS + DEVICES[dev])
        core = str(pat).format(v=_pick(r, PICK_VERBS), o=noun,
                               t=_pick(r, NOUNS[tgt]), d=_pick(r, NOUNS["can"]),
                               far=_pick(r, FAR_THINGS), room=_pick(r, ROOMS),
                               furn=_pick(r, FURNITURE), chore=_pick(r, CHORES),
                               va=act_v.format(np_), vi=act_v.format("it"),
                               adv=_pick(r, IMP_ADV), liq=_pick(r, LIQUIDS),
                               liq2=_pick(r, LIQUIDS2), vg=give_v.format(np_),
                               vgi=give_it, v2=two_v.format(o=np_, t=t_np),
                               v2i=two_v.format(o="it", t=t_np), go=_pick(r, ERRAND_GO),
                               ev=_pick(r, ERRAND_VERB), item=_pick(r, ITEMS),
                               mk=_pick(r, MAKE_VERBS), food=_pick(r, FOODS),
                               gesture=_pick(r, GESTURES), dv=dev_v, dev=dev,
                               vi2=act_v2.format("it"), vc=cont_v.format(np_),
                               vci=cont_v.format("it").replace(" and open it", " and open it up"),
                               cpre=cpre, **chores)
        core = core.replace("go go ", "go ")
        intent = "impossible_act" if fam in IMP_ACT_FAMILIES else "impossible"
        return Utterance(_punctuate(r, self._wrap(core)), intent, fam, obj=obj)

    def halt(self) -> Utterance:
        r = self.rng
        if r.random() < 0.3:  # a stop with a reason
            fams = self._families(HALT_REASON_FAMILIES)
            fam, reasons = fams[int(r.integers(len(fams)))]
            reason = _pick(r, reasons).format(who=_pick(r, HALT_WHO),  # type: ignore[arg-type]
                                              part=_pick(r, HALT_PARTS))
            word = _pick(r, HALT_WORDS)
            core = (f"{word}, {reason}" if r.random() < 0.7 else f"{reason}, {word}")
        else:
            fams = self._families(HALT_FAMILIES)
            fam, words = fams[int(r.integers(len(fams)))]
            core = _pick(r, words)  # type: ignore[arg-type]
            if fam == "halt_elong":  # "stoooopp", "haaalt", "nooo stooop"
                core = core.format(o="o" * int(r.integers(1, 7)), p="p" * int(r.integers(0, 4)),
                                   a="a" * int(r.integers(1, 6)), e="e" * int(r.integers(1, 5)))
        text = _punctuate(r, " ".join((_pick(r, HALT_PRE) + core + _pick(r, HALT_POST)).split()))
        if r.random() < 0.3:
            text = text.upper() if r.random() < 0.5 else text.capitalize()
        return Utterance(" ".join(text.split()), "halt", fam)

    def question(self, kind: str, obj: str | None = None, obj2: str | None = None) -> Utterance:
        """``kind``: see, is (``obj``), two (``obj`` and ``obj2``), doing or pickable."""
        r = self.rng
        table = {"see": SEE_FAMILIES, "is": IS_FAMILIES, "two": TWO_FAMILIES + NEAR_FAMILIES,
                 "doing": DOING_FAMILIES, "pickable": PICKABLE_FAMILIES}[kind]
        if kind == "two" and (obj is None or obj2 is None or obj == obj2):
            raise ValueError("a two-object question needs two different objects")
        fams = self._families(table)
        fam, pat = fams[int(r.integers(len(fams)))]
        if obj is None and kind == "doing":  # "how's it going with the duck"
            o = _pick(r, NOUNS[_pick(r, PICKABLE)])
        else:
            o = _pick(r, NOUNS[obj]) if obj else ""
        core = str(pat).format(o=o, p2=_pick(r, P2), c=COLOR.get(obj or "", ""),
                               o2=_pick(r, NOUNS[obj2]) if obj2 else "", loc=_pick(r, SEE_LOC),
                               things=_pick(r, SEE_THINGS), scene=_pick(r, SEE_SCENE),
                               rel2=_pick(r, REL2))
        text = _pick(r, Q_PRE) + core.strip()
        text = text + "?" if r.random() < 0.6 else _punctuate(r, text, question=False)
        near = any(fam == f for f, _ in NEAR_FAMILIES)
        return Utterance(" ".join(text.split()), "question_near" if near else f"question_{kind}",
                         fam, obj=obj,
                         obj2=obj2 if kind == "two" else None)

    def check_in(self, task: str) -> Utterance:
        """A check-in on the running ``task``: "are you done?" (``check_done``) or "how's it
        going?" (``check_progress``). Whether the answer is [END] is the scene's to say."""
        r = self.rng
        obj, tgt = TASKS[task].obj, TASKS[task].target
        done_fams = CHECK_DONE_FAMILIES + (CHECK_DONE_PICK if tgt is None else CHECK_DONE_PLACE)
        if r.random() < 0.65:
            fams, intent = self._families(done_fams), "check_done"
        else:
            fams, intent = self._families(CHECK_PROGRESS_FAMILIES), "check_progress"
        fam, pat = fams[int(r.integers(len(fams)))]
        core = str(pat).format(o=_pick(r, NOUNS[obj]), t=_pick(r, NOUNS[tgt]) if tgt else "",
                               p=_pick(r, PREP[tgt]) if tgt else "")
        text = _pick(r, CHECK_PRE) + core + _pick(r, CHECK_POST)
        text = text + "?" if r.random() < 0.65 else _punctuate(r, text, question=True)
        if r.random() < 0.2:
            text = text.upper() if r.random() < 0.3 else text.capitalize()
        return Utterance(" ".join(text.split()), intent, fam, task=task)

    def restate(self, task: str) -> Utterance:
        """The running ``task`` asked for again (the paper's Task Completed protocol)."""
        u = self.act(task)
        return Utterance(u.text, "restate", u.family, task=task)

    def about_robot(self) -> Utterance:
        """A question or remark addressed to the robot itself: its name, how it is, thanks."""
        r = self.rng
        fams = self._families(_SELF_LINES)
        fam, lines = fams[int(r.integers(len(fams)))]
        text = _pick(r, ROBOT_PRE) + _pick(r, lines)  # type: ignore[arg-type]
        question = _SELF_INTENT[fam].startswith("question")
        text = text + "?" if question and r.random() < 0.6 else _punctuate(r, text, question)
        if r.random() < 0.2:
            text = text.upper() if r.random() < 0.3 else text.capitalize()
        return Utterance(" ".join(text.split()), _SELF_INTENT[fam], fam)

    def misplaced(self) -> Utterance:
        """Known objects in a relation no task has ("put the basket inside the can")."""
        r = self.rng
        while True:
            obj, tgt = (str(x) for x in r.choice(ALL_OBJ, size=2, replace=False))
            if (obj, tgt) not in TASK_PAIRS:
                break
        fams = self._families(MISPLACE_FAMILIES)
        fam, pat = fams[int(r.integers(len(fams)))]
        core = str(pat).format(v=_pick(r, MISPLACE_VERBS), o=_pick(r, NOUNS[obj]),
                               p=_pick(r, MISPLACE_PREPS), t=_pick(r, NOUNS[tgt]))
        text = self._wrap(core)
        if r.random() < 0.12:
            text = self._typos(text)
        return Utterance(_punctuate(r, text), "impossible_place", fam, obj=obj, obj2=tgt)

    def noise(self) -> Utterance:
        r = self.rng
        fams = self._families(NOISE_FAMILIES)
        fam, lines = fams[int(r.integers(len(fams)))]
        line = _pick(r, lines)  # type: ignore[arg-type]
        if fam == "noise_listen_mix":  # "mhm, yeah, okay", "uh huh. right. i see"
            k = int(r.integers(2, 5))
            sep = _pick(r, (", ", ". ", " ", "... "))
            return Utterance(self._shout(sep.join(_pick(r, LISTEN_WORDS) for _ in range(k))),
                             "noise", fam)
        if fam.startswith("noise_listen"):
            return Utterance(self._shout(line), "noise", fam)
        if fam.startswith("noise_selfchore"):  # "hmm, i should really water the plants."
            text = _pick(r, ("", "", "hmm, ", "ugh, ", "oh, ", "okay, ", "right, ")) + line + \
                _pick(r, SELF_CHORES) + _pick(r, ("", ".", " today.", " later", " this weekend",
                                                   " before dinner.", ", ugh."))
            return Utterance(" ".join(text.split()), "noise", fam)
        if fam.startswith(NOISE_PERSON_OBJ):
            text = line.format(n=_pick(r, NOUNS[_pick(r, list(NOUNS))]),
                               name=_pick(r, PERSON_NAMES), groc=_pick(r, GROCERIES),
                               time=_pick(r, ERRAND_TIME), shop=_pick(r, NOISE_FILL["shop"]))
            if r.random() < 0.3:
                text = text.capitalize()
            return Utterance(" ".join(text.split()), "noise", fam)
        if fam.startswith(("noise_stopword", "noise_objects")):
            fill = {k: _pick(r, v) for k, v in NOISE_FILL.items()}
            text = line.format(name=_pick(r, NOISE_NAMES), color=_pick(r, NOISE_COLORS),
                               n=_pick(r, NOISE_OBJ_WORDS), place2=_pick(r, NOISE_PLACE2), **fill)
        elif fam.startswith("noise_chatter"):
            text = _pick(r, CHATTER_OPEN) + line
            if r.random() < 0.3:
                text += ", " + _pick(r, NOISE_NAMES)
        elif fam.startswith("noise_person"):
            name = _pick(r, NOISE_NAMES)
            text = f"{name}, {line}" if r.random() < 0.5 else f"{line}, {name}"
        elif fam.startswith("noise_self"):
            text = _pick(r, FILLERS) + line
        elif fam.startswith(NOISE_EXCLAIM):
            return Utterance(self._shout(line), "noise", fam)
        else:
            text = line
        if r.random() < 0.4:
            text += "?" if text.startswith(("did", "can", "are", "have", "where")) else "."
        return Utterance(" ".join(text.split()), "noise", fam)

    def _shout(self, line: str) -> str:
        """An exclamation as it comes out: said twice, with or without "!", any case."""
        r = self.rng
        u = r.random()
        if u < 0.15:
            line = f"{line} {line}"  # "be right there! be right there!"
        elif u < 0.3:
            line = line.replace("!", "")  # transcribed without punctuation
        elif u < 0.4 and line.endswith(("!", ".")):
            line = line[:-1] + "!!"
        if r.random() < 0.3:
            line = line.upper() if r.random() < 0.3 else ". ".join(
                x.strip().capitalize() for x in line.split(". "))
        return " ".join(line.replace(" ,", ",").split())
