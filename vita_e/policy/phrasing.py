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
PICK_IT_VERBS = ("grab", "take", "lift", "get", "snag", "nab", "grip", "fetch", "hoist")
PUT_VERBS = ("put", "place", "drop", "set", "stick", "pop", "move", "toss", "stash",
             "deposit", "lower", "chuck", "load", "slide")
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
    intent: str  # act | impossible | halt | question_see | question_is | question_doing | noise
    family: str  # phrasing family id (the unit held out for validation)
    task: str | None = None  # canonical task for ``act``
    obj: str | None = None  # object asked about (question_is, impossible)


def _pick(rng: np.random.Generator, options: Sequence[str]) -> str:
    return str(options[int(rng.integers(len(options)))])


VERB_FIRST = {w.split()[0] for w in PICK_VERBS + PUT_VERBS} | {
    "go", "use", "show", "just", "lift", "tidy", "pick", "grip", "throw", "break", "stack",
    "pour", "wipe", "wash", "fill", "push", "bring", "open", "fly", "make", "move"}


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
)
FAR_THINGS = ("drink", "soda", "can of soda", "beer", "snack", "sandwich", "glass of water",
              "cold drink", "towel", "book", "toy", "cup of coffee", "plate of food")
ROOMS = ("fridge", "kitchen", "other room", "store", "garage", "living room", "cupboard",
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


# each group of lines is its own family, so validation holds out whole groups
NOISE_FAMILIES = (_chunks("noise_person", NOISE_TO_PERSON) + _chunks("noise_self", NOISE_SELF)
                  + _chunks("noise_phone", NOISE_PHONE) + _chunks("noise_tv", NOISE_TV)
                  + _chunks("noise_stopword", NOISE_STOPWORD)
                  + _chunks("noise_objects", NOISE_OBJECTS) + _chunks("noise_chatter", CHATTER, 4))
# stop with a reason: each group of reasons is a family
HALT_REASON_FAMILIES = _chunks("halt_reason", HALT_REASONS, 4)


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
        polite = _pick(r, POLITE_PRE) if core.split()[0] in VERB_FIRST else ""
        text = _pick(r, FILLERS) + polite + core + _pick(r, POLITE_POST)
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
            core = str(pat).format(v=_pick(r, PICK_VERBS), vi=_pick(r, PICK_IT_VERBS),
                                   o=_pick(r, NOUNS[obj]), w=_pick(r, NOUNS[_other(r, obj)]))
        else:
            (obj, tgt) = next(k for k, t in TASK_OF_PUT.items() if t == task)
            fams = self._families(PUT_FAMILIES)
            fam, pat = fams[int(r.integers(len(fams)))]
            core = str(pat).format(v=_pick(r, PUT_VERBS), o=_pick(r, NOUNS[obj]),
                                   p=_pick(r, PREP[tgt]), t=_pick(r, NOUNS[tgt]),
                                   w=_pick(r, NOUNS[_other(r, obj, tgt)]),
                                   w2=_pick(r, NOUNS[_other(r, obj, tgt)]))
        if old is not None and old in (obj, tgt):
            old = None  # "forget the duck, put the duck in the basket" says nothing
        return Utterance(self._wrap(core, switch=switch, old=old, old_task=old_task), "act", fam,
                         task=task)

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
        else:
            obj = None
        tgt = _pick(r, ("plate", "basket", "block", "can")) if obj not in ("plate", None) else \
            _pick(r, ("basket", "block"))
        if tgt == obj:
            tgt = "basket" if obj != "basket" else "plate"
        core = str(pat).format(v=_pick(r, PICK_VERBS), o=_pick(r, NOUNS[obj]) if obj else "",
                               t=_pick(r, NOUNS[tgt]), d=_pick(r, NOUNS["can"]),
                               far=_pick(r, FAR_THINGS), room=_pick(r, ROOMS),
                               furn=_pick(r, FURNITURE), chore=_pick(r, CHORES))
        return Utterance(self._wrap(core), "impossible", fam, obj=obj)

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
        text = _pick(r, HALT_PRE) + core + _pick(r, HALT_POST)
        if r.random() < 0.3:
            text = text.upper() if r.random() < 0.5 else text.capitalize()
        return Utterance(" ".join(text.split()), "halt", fam)

    def question(self, kind: str, obj: str | None = None) -> Utterance:
        r = self.rng
        table = {"see": SEE_FAMILIES, "is": IS_FAMILIES, "doing": DOING_FAMILIES}[kind]
        fams = self._families(table)
        fam, pat = fams[int(r.integers(len(fams)))]
        core = str(pat).format(o=_pick(r, NOUNS[obj]) if obj else "", loc=_pick(r, SEE_LOC),
                               things=_pick(r, SEE_THINGS))
        text = _pick(r, Q_PRE) + core + ("?" if r.random() < 0.6 else "")
        return Utterance(" ".join(text.split()), f"question_{kind}", fam, obj=obj)

    def noise(self) -> Utterance:
        r = self.rng
        fams = self._families(NOISE_FAMILIES)
        fam, lines = fams[int(r.integers(len(fams)))]
        line = _pick(r, lines)  # type: ignore[arg-type]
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
        else:
            text = line
        if r.random() < 0.4:
            text += "?" if text.startswith(("did", "can", "are", "have", "where")) else "."
        return Utterance(" ".join(text.split()), "noise", fam)
