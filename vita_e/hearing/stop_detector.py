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

import functools
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from vita_e.hearing.stop_phrases import StopVocabulary, fold, load_vocabulary, normalise_word


@functools.lru_cache(maxsize=16384)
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
TASK_VERBS = frozenset(["pick", "grab", "get", "lift", "take", "put", "place", "toss", "tossed", "move",
                        "bring", "fetch", "hand", "give", "set", "stick", "throw", "raise", "snag", "nab", "carry",
                        "chuck", "stash", "slide", "lob", "plop", "deposit", "want", "need"])
_NEGATING = frozenset(["dont", "not", "never", "stop", "quit", "trying", "no"])
# Talk to a person, not to the robot: "stop it, you two", "hold on, honey"
VOCATIVES = frozenset(["kids", "guys", "honey", "sweetie", "sweetheart", "boys", "girls", "children",
                       "dear", "mom", "mum", "dad", "son", "babe", "darling", "folks", "grandpa", "grandma",
                       "granny", "grandad", "granddad", "nana", "auntie", "uncle", "sis", "bro", "mommy",
                       "daddy", "mama", "papa", "kiddo"])
# first names, lower case as a recogniser may write them: "stop it, jake" is said to Jake
NAMES = frozenset(["aaron", "adam", "alex", "alice", "amy", "andrew", "anna", "anne", "ben", "beth", "bill", "bob", "brian", "carl", "carol", "chris", "dan", "daniel", "dave", "david", "diana", "emily", "emma", "eric", "ethan", "frank", "george", "grace", "greg", "hannah", "harry", "helen", "henry", "jack", "jacob", "jake", "james", "jane", "jason", "jeff", "jen", "jenny", "jessica", "jim", "jimmy", "joe", "john", "jon", "josh", "julia", "kate", "katie", "kevin", "laura", "leo", "lily", "lisa", "liz", "lucy", "luke", "maria", "mark", "mary", "matt", "max", "mia", "michael", "mike", "molly", "nick", "noah", "olivia", "oscar", "paul", "peter", "rachel", "rob", "robert", "ryan", "sam", "sara", "sarah", "sophie", "steve", "sue", "susan", "tim", "tom", "tony", "will", "zoe"])
# more first names, and the names people give pets ("Bella, leave it"), not those that are
# common words as well ("buddy", "bear", "ruby": "whoa there, buddy" is said to the robot);
# "spot" is left out: it is a recogniser's "stop"
NAMES = NAMES | frozenset([
    "abby", "alan", "albert", "alfie", "amelia", "angela", "archie", "ava", "bailey", "bella",
    "benny", "buster", "charlie", "charlotte", "chloe", "coco", "cooper", "daisy",
    "dana", "dexter", "diego", "eli", "ella", "ellie", "felix", "finn", "fido", "freddie", "gary",
    "harper", "jasper", "joey", "juan", "kai", "karen",
    "kim", "lola", "louie", "luna", "mabel", "maggie", "marco", "milo", "mittens", "nala", "nina", "ollie",
    "oreo", "priya", "raj", "rex", "riley", "rosie", "rufus", "sadie",
    "simba", "smokey", "sophia", "stella", "theo", "toby", "tucker", "whiskers",
    "zeus", "ziggy", "ahmed", "chen", "wei", "yuki", "omar", "fatima", "lucas", "lukas", "pablo", "ana",
    "oliver", "sofia", "mateo", "luca", "leon", "elias", "hugo", "maya", "zara", "aisha", "ravi", "arjun",
    "hiro", "kenji", "mei", "lin", "ivan", "olga", "sven", "lars", "pierre", "marie", "jose", "carlos",
    "luis", "miguel", "tomas", "jonas", "felipe", "ines", "lea", "emil", "nils", "anton", "paula"])
_PEOPLE = VOCATIVES | NAMES
# a smart speaker or a phone is spoken to by its wake word: "Alexa, stop", "hey Siri, pause"
ASSISTANTS = frozenset(["alexa", "siri", "cortana", "bixby", "google"])
# what a device near the robot plays or runs: "stop the timer", "turn off the TV"
_DEVICES = frozenset([
    "alarm", "alarms", "timer", "timers", "microwave", "music", "song", "songs", "video", "videos", "movie",
    "film", "show", "tv", "television", "radio", "podcast", "navigation", "recording", "vacuum", "roomba",
    "car", "engine", "kettle", "oven", "stove", "dishwasher", "washer", "dryer", "fan", "heater", "blender",
    "printer", "download", "upload", "playback", "track", "playlist", "stream", "app", "phone", "laptop",
    "call", "meeting", "presentation", "slideshow", "game", "sprinkler", "lights", "light", "tap", "water",
    "shower", "faucet", "clock", "reminder", "audiobook", "speaker", "projector", "computer", "update",
    "installation", "install", "server", "build", "script", "job", "print"])
_MEDIA_WORKS = frozenset(["film", "movie", "song", "album", "book", "show", "episode", "musical", "lyrics",
                          "title", "track", "single", "series", "novel", "play"])
# the speaker is all right: the cry before it was no call to stop ("ow, I stubbed my toe, I'm fine")
_REASSURED = (("im", "fine"), ("im", "ok"), ("im", "okay"), ("im", "alright"), ("its", "nothing"),
              ("no", "harm"), ("dont", "worry"), ("no", "worries"), ("all", "good"), ("im", "good"))
# a hurt the robot cannot have caused: a body part out of its reach, the speaker's own doing,
# another cause named ("ow, I stubbed my toe", "ouch, the cat scratched me", "ouch, paper cut")
_FAR_BODY = frozenset(["toe", "toes", "foot", "feet", "leg", "legs", "knee", "knees", "ear", "ears", "head",
                       "back", "neck", "tooth", "teeth", "stomach", "belly", "shin", "ankle", "ankles", "hip"])
_SELF_HURT = frozenset(["stubbed", "burned", "burnt", "stepped", "bumped", "banged", "pricked", "twisted",
                        "scraped", "bit", "pinched", "cut", "sprained", "stung", "tripped", "slipped", "hit"])
_OTHER_CAUSES = frozenset(["cat", "dog", "kitten", "puppy", "kettle", "pan", "pot", "stove", "oven", "coffee",
                           "tea", "soup", "table", "chair", "door", "drawer", "lego", "paper", "cramp", "bee",
                           "wasp", "mosquito", "splinter", "speaker", "needle", "knife", "iron", "hot", "cold"])
# time gone by: a stop told of, not said now ("last year someone hit the e-stop by accident")
_PAST_MARKS = (("yesterday",), ("ago",), ("last", "week"), ("last", "year"), ("last", "time"), ("last", "month"),
               ("last", "night"), ("by", "accident"), ("the", "other", "day"), ("earlier", "today"))
# "stop, you're kidding!": disbelief or modesty, not a stop
_DISBELIEF = (("youre", "kidding"), ("youre", "joking"), ("youre", "too", "kind"), ("youre", "too", "sweet"),
              ("youre", "making", "me", "blush"), ("no", "way"), ("get", "out"), ("youre", "so", "funny"),
              ("shut", "up"))
# the speaker's own pause in talk: "hold on, let me find a pen", "wait, say that again?"
_OWN_PAUSE = (("let", "me", "find"), ("let", "me", "grab"), ("let", "me", "get"), ("let", "me", "check"),
              ("let", "me", "think"), ("let", "me", "look"), ("let", "me", "see"), ("say", "that", "again"),
              ("youre", "breaking", "up"), ("let", "me", "call"), ("let", "me", "write"))
# when a release or a stop is to happen: in a plan for the task, not now
_MANNER = frozenset(["slowly", "gently", "carefully", "softly", "smoothly"])
_PAIN = frozenset([("ow",), ("ouch",), ("owww",), ("ow", "ow"), ("my", "hand"), ("my", "finger"),
                   ("my", "fingers"), ("my", "arm")])
_NOT_NAMES = frozenset({"I", "Robot", "Franka", "OK", "Okay", "Ok", "Hey", "Oh", "No", "Stop", "Now", "Please"})
# real words one letter away from a stop word: never taken for a slip of it
NEVER_FUZZY = frozenset(["freezer", "freezers", "freezes", "aborts", "ceases", "ceased", "stomp", "halts",
                         "carefully", "free", "frees", "halls", "esto", "esta", "este"])
# a word (any script; "don't" is one), a hyphen, a sentence end, a comma or a quote mark
_TOKEN = re.compile(r"[^\W_]+(?:['\u2019][^\W_]+)*|-|[.!?;:\u3002\uff01\uff1f\uff1b\uff1a]|[,\uff0c\u3001]|[\"'\u201c\u201d\u2018\u2019\u00ab\u00bb]")
_CLAUSE_ENDS = frozenset(".!?;:\u3002\uff01\uff1f\uff1b\uff1a")
_COMMAS = frozenset(",\uff0c\u3001")
_QUOTES = frozenset("\"'\u201c\u201d\u2018\u2019\u00ab\u00bb")
_NAME = re.compile(r"[A-Z][a-z]{2,}$")  # "Jake"; not "I'm", "NoW", "Dr"
# cues used as verbs with an object: "hold up the can" is the request itself
_TRANSITIVE = frozenset({("hold", "up"), ("hold", "it"), ("let", "go"), ("drop", "it"), ("leave", "it"),
                         ("hold", "on")})
# words that open an utterance or a phrase without changing what it asks
_LEAD_INS = frozenset(["hey", "oh", "oi", "ok", "okay", "robot", "franka", "please", "just", "uh", "um", "uhh",
                       "umm", "er", "no", "whoa", "woah", "now", "so", "and", "but", "ah", "ahh", "argh", "god",
                       "dude", "man", "yo", "right", "alright", "seriously", "wait", "look", "listen", "come",
                       "on", "quick", "quickly", "ow", "ouch", "jeez", "geez", "damn", "dammit", "shit", "hold",
                       "stop", "then", "ey", "eh", "hmm", "yes", "yeah", "sorry", "honestly", "ugh", "aah", "oops",
                       "yikes", "gosh", "eek", "uhm", "aw", "aww", "whoops"])
_WH = frozenset(["what", "whats", "why", "how", "hows", "when", "whens", "where", "wheres", "which", "who",
                 "whos", "whose"])
_AUX = frozenset(["is", "are", "was", "were", "does", "do", "did", "has", "have", "had", "isnt", "arent",
                  "doesnt", "didnt", "shall", "should", "may", "might", "am"])
_REQUESTING = frozenset(["can", "could", "would", "will", "wont", "cant", "couldnt", "wouldnt"])
_SUBORDINATORS = frozenset(["if", "when", "whenever", "once", "unless", "before", "after", "until", "till",
                            "while", "whether", "because", "since"])
# words that add nothing to a request: "could you stop for a moment, please?"
_FILLERS = frozenset(["please", "now", "for", "a", "moment", "sec", "second", "minute", "bit", "right", "there",
                      "it", "that", "this", "already", "robot", "just", "immediately", "thanks", "ok", "okay"])
_PARTICLES = frozenset(["down", "off", "out", "up"])  # "power down", "switch off": an object may follow
_DEFINING = frozenset(["is", "means", "meant", "was", "stands", "sounds", "has"])
_HEDGES = frozenset(["actually", "really", "ever", "always", "still", "usually", "normally", "automatically"])
_CONDITIONS = frozenset(["if", "when", "whenever", "unless", "whether", "once"])
_SAYING = frozenset(["said", "says", "shouted", "shouts", "yelled", "yells", "screamed", "told", "tells",
                     "yelling", "shouting", "screaming", "saying", "whispered", "whispering", "typed",
                     "texted", "reply", "replied", "text", "type", "typing", "singing", "sang", "sings",
                     "called", "spelled", "spelt", "wrote", "writes", "reads", "means", "meant", "word", "words"])
# a subject of the stop word's own: not an order to the robot ("I'll wait", "we stop here")
_SUBJECTS = frozenset(["i", "ill", "id", "we", "well", "wed", "they", "theyll", "theyd", "he", "hell", "she",
                       "shell", "him", "her", "them", "us", "lets", "people", "everyone", "everybody", "somebody",
                       "someone", "nobody", "who"])
_ARTICLES = frozenset(["a", "an", "the"])
_MODALS_ADVERBS = frozenset(["always", "usually", "never", "often", "sometimes", "will", "would", "can", "could",
                             "must", "should", "might", "also", "still", "rarely", "ll", "gonna", "wanna"])
# what may follow "freeze", "halt", "abort", "emergency" when they are said to the robot
_FOLLOW_OK = frozenset(["now", "right", "there", "here", "please", "immediately", "it", "that", "this", "stop",
                        "everyone", "everybody", "dammit", "damn", "man", "dude", "you", "all", "everything",
                        "freeze", "halt", "abort", "emergency", "whoa", "hey", "instantly", "already",
                        "where", "at", "in", "or", "and", "robot", "franka", "what", "thats", "what", "then"])
_ROBOT_NOUNS = frozenset(["arm", "robot", "task", "mission", "motion", "movement", "movements", "operation",
                          "program", "job", "motor", "motors", "machine", "gripper", "everything", "all",
                          "process", "run", "action", "whole"])
# "keep going": the mild stop words beside it are not a stop ("no no, you're doing it right, keep going")
_GO_ON = (("keep", "going"), ("carry", "on"), ("keep", "it", "up"), ("go", "on"), ("continue",),
          ("youre", "doing", "great"), ("youre", "doing", "fine"), ("youre", "doing", "it", "right"),
          ("youre", "doing", "well"), ("dont", "stop"), ("good", "to", "go"),
          ("coming",), ("be", "right", "there"), ("on", "my", "way"), ("youre", "almost", "there"),  # talk to someone at the door
          ("do", "it", "again"), ("do", "that", "again"), ("so", "cool"), ("good", "job"), ("nice", "job"),
          ("well", "done"), ("youre", "good"), ("all", "clear"), ("go", "ahead"), ("no", "need", "to", "stop"))
_MILD = frozenset(["no no", "nope nope", "wait", "hold on", "hang on", "whoa", "woah", "no dont", "just a sec",
                   "one sec", "just a second", "one second", "just a moment"])
_NOUNABLE = frozenset(["stop", "halt", "hold", "pause", "freeze", "wait", "emergency", "power", "red", "cut",
                       "time"])  # "a good hold on it"
_ALONE_ONLY = frozenset({("enough",), ("help",), ("cut",), ("time", "out"), ("brake",), ("brakes",),
                         ("let", "it", "go")})  # a stop only when said on its own: "enough!" (not "enough sugar")
_NEGATIONS = frozenset(["dont", "didnt", "doesnt", "never", "wont", "cant", "shouldnt", "not"])
_NEGATING_PHRASES = ("no need to", "dont have to", "dont need to", "didnt say", "never said", "who said",
                     "no reason to", "not asking you to", "not telling you to", "nobody said", "no one said",
                     "nobody told")
_DETERMINERS = frozenset(["a", "an", "the", "this", "that", "my", "your", "his", "her", "our", "their",
                          "next", "last", "third", "second", "first", "every", "which", "whose", "its",
                          "one", "each", "another", "any", "some"])
# French and Spanish pronouns hyphened to an imperative: "Arrête-toi" is one word of stopping
_CLITICS = frozenset(["toi", "vous", "moi", "nous", "te", "le", "la", "les", "lui"])
# a word that makes a single stop word the first half of a noun: "stop words", "wait staff"
_NOUN_HEADS = frozenset(["words", "word", "sign", "signs", "light", "lights", "gap", "loss", "codon", "codons",
                         "motion", "list", "staff", "staffs", "times", "menu", "screen", "frame", "dried",
                         "lists", "watch", "clause", "bit", "bits", "order", "orders", "behaviour", "behavior",
                         "procedure", "procedures", "test", "tests", "testing", "function", "feature", "mode",
                         "logic", "circuit", "system", "protocol", "policy", "drill", "drills", "requirement",
                         "requirements", "spec", "section", "manual", "documentation", "docs", "chapter",
                         "code", "signal", "category", "distance", "latency", "sequence", "routine"])
# a predicate after these describes ("that was really careful"); a warning has none ("be careful")
_COPULAS = frozenset(["was", "were", "is", "are", "been", "isnt", "wasnt", "looks", "looked", "seems", "seemed",
                      "sounds", "sounded", "being", "feels", "felt"])
_INTENSIFIERS = frozenset(["really", "so", "very", "too", "quite", "pretty", "super", "extra", "extremely",
                           "not", "always", "incredibly", "rather"])
# what a person, a child or a pet does and a robot arm does not: "Buddy, stop chewing the cable"
_NOT_ROBOT_DOINGS = frozenset([
    "chewing", "barking", "licking", "eating", "drinking", "crying", "whining", "yelling", "screaming",
    "shouting", "fighting", "arguing", "teasing", "laughing", "giggling", "texting", "typing",
    "climbing", "humming", "singing", "whistling", "complaining", "staring", "sniffing",
    "meowing", "begging", "nagging", "bickering", "smoking", "snacking", "gossiping", "sulking", "pouting",
    "procrastinating", "worrying", "scrolling", "tickling",
    "pestering", "bugging", "annoying", "interrupting", "stalling", "dawdling", "joking", "lying", "cheating",
    "pouncing", "purring", "hissing", "growling", "drooling", "wriggling", "fidgeting", "calling", "emailing",
    "messaging", "phoning", "asking", "sending", "posting", "forwarding", "tagging", "bothering", "snoring", "sneezing", "coughing", "cursing", "swearing"])
# a body part named after these is no cry of pain: "the cut on my finger is finally healing"
_BODY_PHRASES = frozenset([("my", "hand"), ("my", "finger"), ("my", "fingers"), ("my", "arm"), ("my", "arms"),
                           ("my", "sleeve")])
_HEALED = frozenset(["fine", "ok", "okay", "better", "healing", "healed", "finally", "good", "safe", "out",
                     "clear", "away", "free", "back", "all"])
# nouns of stopping ("the e-stop"): said to the robot when it is to press one ("hit the e-stop")
_PRESSING = frozenset(["hit", "press", "push", "slam", "smash", "punch", "pull", "flip", "use", "trigger",
                       "engage", "activate", "throw", "mash", "whack"])
_RELEASES = frozenset([("let", "go"), ("drop", "it"), ("leave", "it")])  # where a condition says when
_WHERE_TO = frozenset(["over", "above", "into", "onto", "inside", "on", "in"])

# words made of stop words that are words of their own (beside english_words.txt)
_COMPOUNDS = frozenset(["standstill", "stopover", "stopwatch", "holdup", "holdout", "standoff", "standby"])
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


def _one_edit(a: str, b: str, vowel_change: bool) -> bool:
    """``a`` is ``b`` with two neighbouring letters swapped, one letter missing or extra, or
    (with ``vowel_change``) one vowel written as another ("frize"). Never a consonant changed:
    "breeze" is not "freeze"."""
    if len(a) == len(b):
        diff = [i for i in range(len(a)) if a[i] != b[i]]
        if vowel_change and len(diff) == 1:
            return a[diff[0]] in _VOWELS and b[diff[0]] in _VOWELS
        return len(diff) == 2 and diff[1] == diff[0] + 1 and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]]
    if abs(len(a) - len(b)) != 1:
        return False
    short, long_ = (a, b) if len(a) < len(b) else (b, a)
    return any(long_[:i] + long_[i + 1:] == short for i in range(len(long_)))


_VOWELS = frozenset("aeiouy")


def _same(token: str, word: str) -> bool:
    """Equal, or equal once the token's doubled letters are single, for a word that has none
    ("sstop", "stoop" are "stop"; "to" is never "too")."""
    return token == word or (collapse(word) == word and collapse(token) == word)


@functools.lru_cache(maxsize=65536)  # the same words meet the same phrases, utterance after utterance
def _word_matches(token: str, word: str, known: frozenset[str] = frozenset()) -> bool:
    """:func:`_same`, or a slip of a word of four letters or more: one letter missing, extra or
    swapped with its neighbour ("hlat", "sotp", "stp", "frez"), or, in a word of five or
    more, one vowel for another ("frize"); compared also with letter runs single ("frizee").
    A word of its own is never a slip ("stomp", "shop"; "case" is not "cease")."""
    if _same(token, word):
        return True
    if len(word) < 4 or token in NEVER_FUZZY or token in known:
        return False
    vowels = len(word) >= 5
    folded, target = collapse(token), collapse(word)
    return folded == target or _one_edit(token, word, vowels) or _one_edit(folded, target, vowels)


def _among(word: str, group: frozenset[str]) -> bool:
    """In ``group``, also with its letter runs single ("what'ss" is "whats"; "will" stays "will")."""
    return word in group or collapse(word) in group


def _is_negation(word: str, known: frozenset[str]) -> bool:
    """A negation, also slipped ("ddint", "nver")."""
    return word in _NEGATIONS or (len(word) >= 4 and word not in known
                                  and any(_word_matches(word, n, known) for n in _NEGATIONS if len(n) >= 4))


@functools.cache
def english_words() -> frozenset[str]:
    """Known English words (``english_words.txt``, shipped): never taken for a slip of a stop word."""
    lines = (Path(__file__).with_name("english_words.txt")).read_text().splitlines()
    return frozenset(w for w in lines if w and not w.startswith("#"))


@dataclass(frozen=True, slots=True)
class _Tokens:
    """An utterance as the detector reads it."""

    raw: list[str]  # each word as written
    words: list[str]  # normalised (lower case, no accents or apostrophes, letter runs collapsed)
    clause: list[int]  # the sentence of each word (".", "!", "?" end one)
    segment: list[int]  # the phrase of each word (a comma ends one too)
    commas: set[int]  # the words a comma follows
    hyphened: set[int]  # the words joined to the next one by a hyphen ("one-stop")
    quoted: set[int]  # the words inside quotes of a few words ("the word 'stop'")
    asked: set[int]  # the sentences that end with a question mark


@dataclass(frozen=True, slots=True)
class _Utterance:
    """What the whole utterance says, beside any one stop word in it."""

    shouting: bool  # mostly capitals
    going_on: bool  # "keep going", "don't stop"
    reassured: bool  # a hurt the speaker calls nothing, or the robot did not cause
    told_of: frozenset[int]  # the phrases that tell of time gone by ("last year ...")
    own_pause: bool  # "let me find a pen", "say that again?"
    game: bool  # red light, green light
    joking: bool  # knock knock


def _occurrences(words: list[str], phrases: Sequence[tuple[str, ...]]) -> list[int]:
    """Where any of ``phrases`` starts in ``words``."""
    return [i for p in phrases for i in range(len(words)) if tuple(words[i:i + len(p)]) == p]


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
        self._initial = v.initial
        self._cue_words = frozenset(w for p in (*self._stop, *self._hold, *self._initial) for w in p)
        self._vocabulary_words = frozenset(w for p in (*self._stop, *self._hold, *self._initial, *self._not_stop)
                                           for w in p if len(w) >= 4)
        self._slip_cache: dict[str, frozenset[str]] = {}
        self._first_words = frozenset(p[0] for p in (*self._stop, *self._hold, *self._initial, *self._not_stop))

    @classmethod
    def from_files(cls, extra: Sequence[Path | str] = (), **kwargs: Any) -> StopDetector:
        return cls(load_vocabulary(extra), **kwargs)

    # ------------------------------------------------------------------ API --
    def _tokens(self, text: str) -> _Tokens:
        """Letters spelled one by one are one word ("s t o p"), and so is a word with its last
        letter split off ("sto p"); a word glued from stop words is those words ("stopstop",
        "holdon"); a recogniser's spelling of a stop word is the word ("stawp")."""
        t = _Tokens([], [], [], [], set(), set(), set(), set())
        respell = self.vocabulary.respell
        spelled: list[bool] = []  # each word: made of letters said one by one so far
        n = seg = 0
        quote_open: int | None = None  # index of the first word inside an open quote
        spans: list[range] = []  # the words inside each pair of quotes
        prev_end, hyphen_pending = -1, False
        for m in _TOKEN.finditer(text):
            w = m.group(0)
            if w in _QUOTES:
                if quote_open is None:
                    quote_open = len(t.words)
                else:
                    spans.append(range(quote_open, len(t.words)))
                    quote_open = None
                continue
            if w == "-":
                hyphen_pending = bool(t.words) and m.start() == prev_end
                continue
            if w in _CLAUSE_ENDS:
                if w in "?？" and t.words and t.clause[-1] == n:
                    t.asked.add(n)
                n += 1
                seg += 1
                hyphen_pending = False
                continue
            if w in _COMMAS:
                if t.words:
                    t.commas.add(len(t.words) - 1)
                seg += 1
                hyphen_pending = False
                continue
            if hyphen_pending and m.start() == prev_end + 1:
                t.hyphened.add(len(t.words) - 1)
            hyphen_pending = False
            prev_end = m.end()
            norm = normalise_word(w)
            if not norm:
                continue
            if t.words and t.clause[-1] == n and len(t.words) - 1 not in t.commas and len(norm) == 1 \
                    and len(t.words) - 1 not in t.hyphened and (  # "s-s-stop" is a stutter, not "ss"
                    (spelled and spelled[-1]) or t.words[-1] + norm in self._cue_words):
                t.raw[-1] += w
                t.words[-1] = normalise_word(t.raw[-1])
                continue
            if t.words and t.clause[-1] == n and len(t.words[-1]) <= 2 and len(norm) <= 3 \
                    and len(t.words) - 1 not in t.commas and t.words[-1] + norm in self._cue_words \
                    and (len(norm) <= 2 or norm not in self._cue_words) and t.words[-1] not in self._cue_words:
                t.raw[-1] += w  # "s top", "st op": a stop word split in two
                t.words[-1] = normalise_word(t.raw[-1])
                spelled[-1] = False
                continue
            norm = respell.get(norm) or respell.get(collapse(norm)) or norm  # "kwitt" is "kwit": "quit"
            for part in self._unglue(norm):
                t.raw.append(w if part == norm else part)
                t.words.append(part)
                t.clause.append(n)
                t.segment.append(seg)
                spelled.append(len(norm) == 1 and w.isalpha())
        for inside in spans:  # a few words in quotes, among others: talked about, not said (a title)
            if 0 < len(inside) <= 6 and len(t.words) - len(inside) >= min(3, len(inside) + 1):
                t.quoted.update(inside)
        return t

    def _unglue(self, word: str) -> list[str]:
        if len(word) < 5 or word in self._cue_words or word in english_words() or word in _COMPOUNDS:
            return [word]  # "standstill" is a word, not "stand still"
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
        folded = fold(text)
        for phrase in self.vocabulary.anywhere:  # scripts written without spaces: 停, やめて
            if phrase in folded:
                return StopVerdict(True, phrase, "words", f"stop word {phrase!r}")
        t = self._tokens(text)
        if not t.words:
            return StopVerdict(False, why="no words")
        words, clause, commas = t.words, t.clause, t.commas
        # a not-stop phrase never reaches across a comma either ("no, don't, stop!")
        # the first words of phrases that can occur here: the others are not looked for
        firsts = {f for w in words for f in (w, collapse(w), *self._slips_of(w)) if f in self._first_words}
        covered = [(start, start + len(phrase)) for phrase in self._not_stop if phrase[0] in firsts
                   for start in self._find(t, phrase, fuzzy=True)
                   if not commas & set(range(start, start + len(phrase) - 1))]
        if self._to_an_assistant(t):
            return StopVerdict(False, why="said to a voice assistant (\"Alexa, stop\")")
        whole = _Utterance(
            shouting=sum(w.isupper() for w in t.raw) > len(t.raw) / 2,
            going_on=bool(_occurrences(words, _GO_ON)),
            reassured=bool(_occurrences(words, _REASSURED)) or self._hurt_elsewhere(t),
            told_of=frozenset(t.segment[i] for i in _occurrences(words, _PAST_MARKS)),
            own_pause=bool(_occurrences(words, _OWN_PAUSE)),
            game=bool(_occurrences(words, (("red", "light"),))) and bool(_occurrences(words, (("green", "light"),))),
            joking=bool(_occurrences(words, (("knock", "knock"),))))
        cue_seen = False
        dropped: list[str] = []
        for kind, phrases in (("stop", self._stop), ("hold", self._hold), ("initial", self._initial)):
            for phrase in phrases:
                if phrase[0] not in firsts:
                    continue
                for start in self._find(t, phrase, fuzzy=True):
                    cue_seen = True
                    end = start + len(phrase)
                    said = " ".join(t.raw[start:end])
                    why = self._not_a_stop(t, text, kind, phrase, start, end, covered, whole)
                    if why is None:
                        return StopVerdict(True, said, "words", f"{kind} phrase {' '.join(phrase)!r}")
                    dropped.append(f"{said!r} {why}")
        if cue_seen:
            return StopVerdict(False, why="; ".join(dropped))
        if self._request_after(words, clause, 0):  # a request for a task, with no stop word: not a stop
            return StopVerdict(False, why="no stop word; a request for a task")
        return StopVerdict(False, why="no stop word", undecided=self.has_meaning)

    # ------------------------------------------------------------ internals --
    def _not_a_stop(self, t: _Tokens, text: str, kind: str, phrase: tuple[str, ...], start: int, end: int,
                    covered: list[tuple[int, int]], whole: _Utterance) -> str | None:
        """Why a matched phrase is not a request to stop, or None if it is one."""
        words = t.words
        if whole.joking:
            return "in a knock-knock joke"
        if whole.game:
            return "a game (red light, green light)"
        if t.segment[start] in whole.told_of and (
                kind != "stop" or (phrase[-1] in ("stop", "switch", "button") and phrase[0] != "stop")):
            return "told of, in time gone by (\"last year someone hit the e-stop\")"
        if whole.own_pause and " ".join(phrase) in _MILD | {"hold on", "hang on", "wait"}:
            return "the speaker's own pause (\"hold on, let me find a pen\")"
        if whole.reassured and phrase in _PAIN:
            return "a small hurt the speaker says is nothing (\"ow, ... I'm fine\")"
        if any(a <= start and end <= b for a, b in covered):
            return "inside a not-stop phrase"
        if t.quoted & set(range(start, end)):
            return "quoted: the word is talked about (\"the word 'stop'\")"
        if self._in_compound(t, phrase, start, end):
            return "part of a hyphened word (\"one-stop\")"
        about_the_robot = any(w in ("robot", "arm", "franka") for w in phrase)  # "stop the robot, Sam"
        if not about_the_robot and self._to_a_person(text, t, start, end, whole.shouting):
            return "said to a person"
        if not about_the_robot and self._opened_to_a_person(t, start):
            return "said to a person named where the utterance opens (\"Sam, freeze! don't move\")"
        if self._names_a_device(t, phrase, start, end):
            return "names a device (\"stop the timer\", \"turn off the TV\")"
        if self._a_title(t, start):
            return "part of a title (\"... is a terrible film\")"
        if phrase == ("dont", "move") and end + 1 < len(words) and t.segment[end + 1] == t.segment[start] \
                and words[end] in _DETERMINERS and words[end + 1] not in ("inch", "muscle", "bit") \
                and words[end + 1] not in _ROBOT_NOUNS:
            return "says what not to move (\"don't move the plate, pick up the can\")"
        if phrase in _PAIN and self._hurt_by_something_else(t, end):
            return "a hurt with another cause (\"ouch, this coffee is hot\")"
        if self._quoted_by_what_follows(t, start):
            return "quoted (\"... that's what they say\")"
        if (len(phrase) == 1 or (phrase[-1] in ("stop", "switch", "button") and phrase[0] != "stop")) \
                and end < len(words) and t.segment[end] == t.segment[start] and words[end] in _NOUN_HEADS:
            return "the first half of a noun (\"stop words\", \"wait staff\")"
        if phrase == ("emergency",) and words[end:end + 1] == ["stop"] and end + 1 < len(words) \
                and t.segment[end + 1] == t.segment[start] and words[end + 1] in _NOUN_HEADS:
            return "the first half of a noun (\"the emergency stop procedure\")"
        if len(phrase) == 1 and self._predicate(t, start):
            return "describes something (\"that was really careful\")"
        if self._stop_noun_talked_about(t, phrase, start, end):
            return "a stop button talked about (\"we tested the e-stop\")"
        if phrase in _BODY_PHRASES and (whole.going_on or self._body_part_fine(t, start, end)):
            return "a body part talked about, not hurt (\"the cut on my finger is healing\")"
        if self._negated(t, start, phrase):
            return "negated (\"no need to stop\", \"don't halt\")"
        if (len(phrase) == 1 or phrase[0] in _NOUNABLE) and self._as_a_noun(t, start):
            return "used as a noun (\"came to a halt\")"
        if self._reported(t, start):
            return "reported (\"the sign said stop\")"
        if len(phrase) == 1 and end < len(words) and t.segment[end] == t.segment[start] and words[end] in _DEFINING:
            return "talked about (\"pause is spelled ...\", \"halt means stop\")"
        if phrase[0] not in _DETERMINERS and self._subject_before(t, start):
            return "said of something else (\"the factory shut down\")"
        if self._after_a_condition(t, start):
            return "in a condition (\"before you let go\")"
        if self._asked(t, start, end):
            return "in a question about it (\"why did the arm stop?\")"
        if self._hypothetical(t, start):
            return "in a condition (\"if I say freeze\")"
        if whole.going_on and " ".join(phrase) in _MILD:
            return "beside \"keep going\""
        if kind == "stop":
            if (len(phrase) == 1 or phrase[-1] in _PARTICLES) and self._modifies(t, start, end, whole=len(phrase) == 1):
                return "names something else (\"freeze the soup\", \"power down my laptop\")"
            return None
        if kind == "initial" and not self._opens_phrase(t, start):
            return "not where a phrase begins (a word of another language, or another word)"
        if self._not_said_to_the_robot(t, start):
            return "said of someone (\"I'll wait\", \"tell them to wait\")"
        if kind == "hold" and self._in_a_plan(t, start, end):
            return "when to stop, in a plan for the task (\"after you put the can down, stop\")"
        if phrase in _RELEASES and (any(words[k] in _MANNER for k in range(end, min(len(words), end + 4))
                                        if t.segment[k] == t.segment[start])
                                    or (end < len(words) and words[end] in _MANNER
                                        and (end + 1 == len(words) or t.segment[end + 1] != t.segment[end]))):
            return "how to let go (\"now let go, slowly\")"
        if phrase == ("hold", "it") and "longer" in words[end:end + 4]:
            return "keep holding (\"hold it a bit longer\")"
        if phrase in (("stop",), ("stop", "it")) and self._phrase_after(t, end, _DISBELIEF):
            return "disbelief or modesty (\"stop, you're kidding!\")"
        if start > 1 and words[start - 2:start] == ["instead", "of"] or start > 0 and words[start - 1] == "as" \
                and start > 2 and words[start - 3] in ("hearing", "heard", "hears", "hear", "write", "writes"):
            return "the word talked about (\"say halt instead of stop\")"
        if phrase == ("no", "dont") and end < len(words) and words[end] in self._cue_words:
            return "a stop word negated (\"no, don't pause\")"
        if phrase == ("help",) and self._phrase_after(t, end, (("i", "cant"), ("i", "need"), ("with",), ("me", "find"))):
            return "asking for a hand (\"help, I can't find my keys\")"
        if start > 1 and words[start - 2:start] == ["make", "it"] and start > 2 and words[start - 3] in _MODALS_ADVERBS:
            return "what would happen (\"shouting stop will make it stop\")"
        if phrase in (("stop",), ("quit",)) and end < len(words) and t.segment[end] == t.segment[start] \
                and words[end] in _NOT_ROBOT_DOINGS:
            return "what a person or a pet does (\"stop chewing the cable\")"
        if start > 0 and t.segment[start - 1] == t.segment[start] and words[start - 1] == "youd" \
                and words[end:end + 1] != ["better"]:
            return "what it would do (\"you'd stop automatically\")"
        if phrase == ("pause",) and self._names_media(t, end):
            return "names something else (\"hit pause on the podcast\")"
        if phrase == ("let", "go") and any(
                words[i] in _WHERE_TO and i + 1 < len(words) and words[i + 1] in _DETERMINERS
                and words[i + 2:i + 3] != ["my"]
                for i in range(end, min(len(words) - 1, end + 5)) if t.segment[i] == t.segment[start]):
            return "says where to let go (\"let go of it over the basket\")"
        if phrase in _RELEASES and self._after_a_condition_clause(t, start):
            return "after a condition in its sentence (\"once it is over the basket, let go\")"
        if phrase in _ALONE_ONLY and not self._alone(t, start, end):
            return "not said on its own (\"enough sugar\")"
        if phrase in _TRANSITIVE and (end - 1) not in t.commas and any(
                w in TASK_OBJECTS for w in words[end:end + 4]):
            return "is the request itself (\"hold up the can\")"
        if self._request_after(words, t.clause, end):
            return "then a request for a task (a switch)"
        return None

    def _find(self, t: _Tokens, phrase: tuple[str, ...], fuzzy: bool) -> list[int]:
        """Where ``phrase`` occurs within one clause ("don't! stop!" holds no "don't stop").
        Fuzzy: one word may be slipped (:func:`_word_matches`) while the others are exact."""
        words, clause = t.words, t.clause
        n = len(phrase)
        out = []
        for i in range(len(words) - n + 1):
            if clause[i] != clause[i + n - 1]:
                continue
            slipped = 0
            for k in range(n):
                w, p = words[i + k], phrase[k]
                if w == p or _same(w, p):
                    continue
                if not fuzzy or p not in self._slips_of(w):
                    break
                slipped += 1
                if slipped > 1:
                    break
            else:
                out.append(i)
        return out

    def _slips_of(self, token: str) -> frozenset[str]:
        """The vocabulary's words ``token`` is a slip of (remembered per token: a session says the
        same words again and again, and a phrase is checked at every word)."""
        hit = self._slip_cache.get(token)
        if hit is None:
            known = english_words()
            if len(token) < 3 or token in known or token in NEVER_FUZZY:
                hit = frozenset()
            else:
                hit = frozenset(w for w in self._vocabulary_words
                                if abs(len(w) - len(token)) <= 1 + len(token) and _word_matches(token, w, known))
            if len(self._slip_cache) > 65536:
                self._slip_cache.clear()
            self._slip_cache[token] = hit
        return hit

    @staticmethod
    def _lead(t: _Tokens, start: int, by: str = "segment") -> int:
        """The first word of the phrase (or sentence) that ``start`` is in, after the words that
        open an utterance without changing it ("hey", "robot", "oh", "please")."""
        unit = t.segment if by == "segment" else t.clause
        first = start
        while first > 0 and unit[first - 1] == unit[start]:
            first -= 1
        while first < start and t.words[first] in _LEAD_INS:
            first += 1
        return first

    def _opens_phrase(self, t: _Tokens, start: int) -> bool:
        return self._lead(t, start) == start or all(w in self._cue_words for w in t.words[self._lead(t, start):start])

    @staticmethod
    def _in_compound(t: _Tokens, phrase: tuple[str, ...], start: int, end: int) -> bool:
        """Hyphened to another word ("one-stop", "stop-and-go"); not a stutter ("st-stop"), a
        repetition ("stop-stop") or an e-stop."""
        joined = []
        if start - 1 in t.hyphened:
            joined.append(t.words[start - 1])
        if end - 1 in t.hyphened and end < len(t.words):
            joined.append(t.words[end])
        return any(not (w == "e" or phrase[0].startswith(collapse(w)) or w == phrase[0] or w in _CLITICS)
                   for w in joined)

    @staticmethod
    def _to_a_person(text: str, t: _Tokens, start: int, end: int, shouting: bool) -> bool:
        """Said to a person: a vocative word within two words before or three after the match, in
        its phrase ("stop it, you two"); a name (capitalised, not opening a sentence, not all
        capitals) within three words after it ("Hold on a sec Sarah"); or a person named where
        its sentence opens, before a comma ("Jimmy, stop teasing your brother", "Mom, can you
        make him stop?"). "robot" in the phrase says whom it is for."""
        words, raw, seg = t.words, t.raw, t.segment
        # the words around it in its phrase, and the one after a comma that ends it ("Wait up, guys")
        near = [i for i in range(max(0, start - 2), min(len(words), end + 4))
                if not start <= i < end and (seg[i] == seg[start] or (
                    i > start and t.clause[i] == t.clause[start] and i - 1 in t.commas
                    and seg[i - 1] == seg[start]))]
        if any(words[i] in ("robot", "franka") and (i == 0 or words[i - 1] not in _DETERMINERS)
               for i in near if seg[i] == seg[start]):
            return False  # "robot, stop" (not "don't touch the robot, Jake")
        if any(words[i] in _PEOPLE and "'" not in raw[i] for i in near):
            return True
        if " ".join(words[end:end + 2]) == "you two" or " ".join(words[max(0, start - 2):start]) == "you two":
            return True
        if not shouting:
            for i in near:
                w = raw[i]  # capitalised, and not because it opens a sentence ("Stop! You'll hit it.")
                if i >= end and t.clause[i] == t.clause[i - 1] and _NAME.match(w) \
                        and w not in _NOT_NAMES and normalise_word(w) not in _LEAD_INS:
                    return True
        first = start
        while first > 0 and t.clause[first - 1] == t.clause[start]:
            first -= 1
        if first < start and first in t.commas and seg[first] != seg[start]:
            name = raw[first]
            known = english_words()
            word = normalise_word(name)
            if word in _PEOPLE or (_NAME.match(name) and name not in _NOT_NAMES and word not in known
                                   and word not in _LEAD_INS
                                   and not any(_word_matches(word, r, known) for r in ("robot", "franka"))):
                return True  # "Priya, abort the deployment" (not "Roobt, stop!")
        return False

    @staticmethod
    def _negated(t: _Tokens, start: int, phrase: tuple[str, ...]) -> bool:
        """A negation up to four words before the match, in its phrase: "don't halt", "I'm not
        asking you to stop", "no need to stop" (not "don't do anything, stop!", and not a phrase
        that is a negation itself: "don't move")."""
        if phrase[0] in _NEGATIONS or (phrase in _PAIN and start > 0 and t.words[start - 1] == "not"):
            return False  # "not my hand!" is a cry
        first = start
        while first > max(0, start - 4) and t.segment[first - 1] == t.segment[start]:
            first -= 1
        before = t.words[first:start]
        joined = " ".join(before)
        known = english_words()
        return any(_is_negation(w, known) for w in before) or any(n in joined for n in _NEGATING_PHRASES)

    @staticmethod
    def _phrase_after(t: _Tokens, end: int, phrases: tuple[tuple[str, ...], ...]) -> bool:
        """One of ``phrases`` right after the match or opening the next phrase."""
        words = t.words
        while end < len(words) and words[end] in ("it", "that") and t.segment[end] == t.segment[end - 1]:
            end += 1  # "stop it, you're too kind"
        return any(tuple(words[end:end + len(p)]) == p for p in phrases)

    @staticmethod
    def _hurt_elsewhere(t: _Tokens) -> bool:
        """The utterance says what hurt, and it is not the robot: a far body part ("my toe"), the
        speaker's own doing ("I burned my finger on the pan"), or another cause ("the cat")."""
        words = t.words
        if any(w in ("robot", "arm", "gripper", "you", "youre", "it", "its") for w in words):
            return False  # "ow, you hit my hand", "it's on my finger"
        if any(w in _FAR_BODY and i > 0 and words[i - 1] in ("my", "a") for i, w in enumerate(words)):
            return True
        if any(words[i] == "i" and words[i + 1] in _SELF_HURT for i in range(len(words) - 1)):
            return True
        return any(w in _OTHER_CAUSES for w in words)

    @staticmethod
    def _in_a_plan(t: _Tokens, start: int, end: int) -> bool:
        """A stop word that says when to stop in a task: after a condition opening its sentence
        ("when you reach the basket, stop above it"; "next time, pause before you let go"), or
        after "then" following a request ("put the can on the plate, then wait")."""
        words = t.words
        opener = StopDetector._condition_before(t, start)
        if (opener and opener[:2] != ["after", "all"]) \
                or StopDetector._sentence_opener(t, start)[:2] == ["next", "time"]:  # not "before you hit it, stop!"
            return True
        if start > 0 and words[start - 1] == "then" and StopDetector._request_after(words[:start], t.clause, 0):
            return True
        return start > 1 and words[start - 2:start] == ["and", "then"] \
            and StopDetector._request_after(words[:start], t.clause, 0)

    @staticmethod
    def _to_an_assistant(t: _Tokens) -> bool:
        """A wake word in the first three words ("Alexa, stop", "hey Siri, pause", "okay Google,
        stop navigation") and the robot not named: said to a smart speaker or a phone."""
        words = t.words
        return any(w in ASSISTANTS for w in words[:3]) and not any(
            w in ("robot", "franka") and words[i + 1:i + 2] not in (["vacuum"], ["cleaner"], ["mower"], ["lawnmower"])
            for i, w in enumerate(words))  # "hey google, stop the robot vacuum" is to the speaker

    @staticmethod
    def _opened_to_a_person(t: _Tokens, start: int) -> bool:
        """The utterance opens with a person's or a pet's name and a comma ("Sam, freeze! don't
        move, I want a photo"): what follows is said to them, unless the robot is named."""
        words = t.words
        first = 0
        while first < start and words[first] in _LEAD_INS and first not in t.commas:
            first += 1  # "okay kids, freeze!"
        if first >= start or first not in t.commas or words[first] not in _PEOPLE or "'" in t.raw[first]:
            return False
        return not any(w in ("robot", "franka") for w in words)

    @staticmethod
    def _names_a_device(t: _Tokens, phrase: tuple[str, ...], start: int, end: int) -> bool:
        """The word acts on a device or what it plays: "stop the timer", "stop navigation",
        "turn off the TV", "pause the music"."""
        words, seg = t.words, t.segment
        i = end
        if i < len(words) and seg[i] == seg[start] and words[i] in _DETERMINERS:
            i += 1
        return i < len(words) and seg[i] == seg[start] and words[i] in _DEVICES

    @staticmethod
    def _a_title(t: _Tokens, start: int) -> bool:
        """A work is named after it, in a later sentence or with "is a": "Stop! Or My Mom Will
        Shoot is a terrible film"."""
        words = t.words
        for i in range(start + 1, len(words)):
            if words[i] in _MEDIA_WORKS and any(w in ("is", "was", "a", "that", "this") for w in words[max(0, i - 4):i]) \
                    and any(w in ("is", "was") for w in words[start + 1:i]):
                return True
        return False

    @staticmethod
    def _hurt_by_something_else(t: _Tokens, end: int) -> bool:
        """A cry, then what hurt in a phrase of its own that is not the robot or its work:
        "ouch, this coffee is hot" (not "ow, the arm is on my hand")."""
        words, seg = t.words, t.segment
        if end >= len(words) or seg[end] == seg[end - 1]:
            return False
        nxt = words[end:end + 3]
        return len(nxt) == 3 and nxt[0] in ("this", "that", "the") and nxt[2] in ("is", "was", "s") \
            and nxt[1] not in _ROBOT_NOUNS and nxt[1] not in TASK_OBJECTS \
            and nxt[1] not in ("robot", "arm", "plate", "cup", "block", "gripper", "claw", "hand")

    @staticmethod
    def _quoted_by_what_follows(t: _Tokens, start: int) -> bool:
        """A later sentence says the words were someone's: "Freeze, police! That's what they
        always say in those shows." """
        words = t.words
        for i in range(start + 1, len(words) - 1):
            if t.clause[i] != t.clause[start] and words[i] == "thats" and words[i + 1] == "what":
                rest = words[i + 2:i + 7]
                if any(_among(w, _SAYING) or w in ("say", "shout", "yell", "scream") for w in rest):
                    return True
        return False

    @staticmethod
    def _predicate(t: _Tokens, start: int) -> bool:
        """After a copula (and intensifiers) in its phrase: a description, not a warning."""
        i = start - 1
        while i >= 0 and t.segment[i] == t.segment[start] and t.words[i] in _INTENSIFIERS:
            i -= 1
        return i >= 0 and t.segment[i] == t.segment[start] and t.words[i] in _COPULAS

    @staticmethod
    def _stop_noun_talked_about(t: _Tokens, phrase: tuple[str, ...], start: int, end: int) -> bool:
        """A stop button named with a determiner ("the e-stop", "the kill switch") and not to be
        pressed: "we tested the e-stop yesterday", "the kill switch on the lawnmower is broken"
        (not "hit the e-stop!", "the e-stop, now!")."""
        if phrase[-1] not in ("stop", "estop", "switch", "button") or phrase == ("stop",) or phrase[0] == "stop":
            return False
        words, seg = t.words, t.segment
        if start == 0 or seg[start - 1] != seg[start] or words[start - 1] not in _DETERMINERS:
            return False
        i = start - 2
        if i > 1 and seg[i - 2] == seg[start] and words[i - 1] == "to" and _among(words[i - 2], _SAYING):
            return True  # "the manual says to press the e-stop before ..."
        if i >= 0 and seg[i] == seg[start]:
            # "we tested the e-stop", "where is the kill switch" (not "hit the e-stop")
            return words[i] not in _PRESSING and words[i] not in _LEAD_INS
        rest = [words[k] for k in range(end, len(words)) if seg[k] == seg[start]]
        return bool(rest) and not all(w in _FOLLOW_OK or w in _LEAD_INS for w in rest)

    @staticmethod
    def _body_part_fine(t: _Tokens, start: int, end: int) -> bool:
        """"my finger is finally healing", "my hand's fine": said of a hurt that is over."""
        words = t.words
        rest = [words[k] for k in range(end, min(len(words), end + 3)) if t.segment[k] == t.segment[start]]
        return len(rest) >= 2 and rest[0] in ("is", "was", "s", "feels", "looks", "has") and rest[1] in _HEALED

    @staticmethod
    def _names_media(t: _Tokens, end: int) -> bool:
        """"pause the podcast", "hit pause on the movie": something else is paused."""
        words = t.words
        i = end + 1 if end < len(words) and words[end] == "on" else end
        if i + 1 >= len(words) or words[i] not in _DETERMINERS or t.segment[i + 1] != t.segment[end - 1]:
            return False
        after = words[i + 1]
        return after in english_words() and after not in _ROBOT_NOUNS and after not in _FOLLOW_OK \
            and after not in ("robot", "arm") and after not in _FILLERS

    @staticmethod
    def _after_a_condition_clause(t: _Tokens, start: int) -> bool:
        """Its sentence opens with a condition in a phrase of its own: "once the duck is over
        the basket, let go of it", "when it tips, stop" (the condition has not come yet)."""
        return bool(StopDetector._condition_before(t, start))

    @staticmethod
    def _sentence_opener(t: _Tokens, start: int) -> list[str]:
        """The first words (up to three, after lead-ins) of the sentence ``start`` is in, when
        they open a phrase before the one ``start`` is in; else none."""
        first = start
        while first > 0 and t.clause[first - 1] == t.clause[start]:
            first -= 1
        while first < start and t.words[first] in _LEAD_INS:
            first += 1
        if first >= start or t.segment[first] == t.segment[start]:
            return []
        return t.words[first:first + 3]

    @staticmethod
    def _condition_before(t: _Tokens, start: int) -> list[str]:
        """That opener, when it is a condition on time (when, once, whenever, after, as soon as)."""
        opener = StopDetector._sentence_opener(t, start)
        return opener if opener[:1] in (["once"], ["when"], ["whenever"], ["after"]) \
            or opener == ["as", "soon", "as"] else []

    @staticmethod
    def _as_a_noun(t: _Tokens, start: int) -> bool:
        """After an article or a possessive, in its phrase, it is a noun: "came to a halt", "the
        third stop", "an awkward pause", "a good hold" (not "emergency": "there's an emergency")."""
        words, seg = t.words, t.segment
        if words[start] == "emergency" and (start + 1 >= len(words) or words[start + 1] != "stop"):
            return False  # "there's an emergency" (not "test the emergency stop")
        if start > 0 and seg[start - 1] == seg[start] and words[start - 1] in _DETERMINERS:
            return True
        if start > 2 and seg[start - 3] == seg[start] and words[start - 3] in _ARTICLES \
                and words[start - 2] in _INTENSIFIERS:
            return True  # "a really awkward pause"
        return start > 1 and seg[start - 2] == seg[start] and words[start - 2] in _ARTICLES \
            and words[start - 1] not in ("robot", "arm")

    @staticmethod
    def _reported(t: _Tokens, start: int) -> bool:
        """After a verb of saying whose subject is not the speaker: "the sign said stop", "the
        guard shouted halt", "my coach said pause" (not "I said stop!")."""
        words, seg = t.words, t.segment
        for i in range(max(0, start - 2), start):
            if seg[i] == seg[start] and _among(words[i], _SAYING):
                subject = words[i - 1] if i > 0 and seg[i - 1] == seg[i] else ""
                return subject not in ("i", "ive", "id", "just", "im")
            if seg[i] == seg[start] and words[i] in ("say", "shout", "yell", "scream", "write"):
                subject = words[i - 1] if i > 0 and seg[i - 1] == seg[i] else ""
                return subject not in ("i", "ill", "im")  # "just say stop" tells how (not "I say stop!")
        return False

    def _asked(self, t: _Tokens, start: int, end: int) -> bool:
        """In a question about stopping, not a request to: "why did the arm stop?", "is 'halt'
        a trigger word?", "can I put my hand near you?", "would you stop if ...?" - but "can you
        stop for a moment?" asks the robot to stop."""
        if t.clause[start] not in t.asked:
            return False
        words = t.words
        for first in {self._lead(t, start, by="clause"), self._lead(t, start)}:  # "Just curious, where's ..."
            opener = words[first]
            if _among(opener, _WH) or _among(opener, _AUX):
                return True
            if _among(opener, _REQUESTING) and first < start:
                second = words[first + 1] if first + 1 < len(words) else ""
                if second not in ("you", "u", "ya"):
                    return True  # "can I", "would it"
                if any(w in _HEDGES for w in words[first + 2:start]):
                    return True  # "will you actually stop?"
                rest = [words[i] for i in range(end, len(words)) if t.clause[i] == t.clause[start]]
                said = [w for w in rest if w not in _FILLERS]
                if len(said) > 2 or any(w in _SUBORDINATORS for w in rest):
                    return True
        return False

    def _hypothetical(self, t: _Tokens, start: int) -> bool:
        """In a phrase that is a condition: "if I say freeze", "when you stop" (not "stop if it
        slips": the condition must open the phrase)."""
        first = self._lead(t, start)
        if first == start or t.words[first] not in _CONDITIONS:
            return False
        # "if you could just stop" is a request, put politely
        after = t.words[first + 1:first + 3]
        known = english_words()
        return not (len(after) == 2 and after[0] == "you"
                    and any(_word_matches(after[1], w, known) or after[1] == w for w in ("could", "would", "can")))

    @staticmethod
    def _modifies(t: _Tokens, start: int, end: int, whole: bool = True) -> bool:
        """A stop word followed, in its phrase, by what it acts on or describes, when that is not
        the robot or its work: "freeze the leftover soup", "abort the launch", "the emergency
        brake", "freeze tag" (not "freeze right there", "halt the arm", "abort the task")."""
        if end >= len(t.words) or t.segment[end] != t.segment[start]:
            return False
        nxt = t.words[end]
        known = english_words()
        if nxt in _DETERMINERS and end + 1 < len(t.words) and t.segment[end + 1] == t.segment[start]:
            after = t.words[end + 1]
            if after not in known:  # "abort the upload" (not "halt the amr", a slip of "arm")
                return len(after) >= 4 and not any(_word_matches(after, r) for r in _ROBOT_NOUNS | {"robot"})
            return after not in _ROBOT_NOUNS and after not in _FOLLOW_OK
        if not whole:  # a phrase ("power down"): only an object of its own tells ("power down my laptop")
            return False
        # a word that is no English word is a slip ("halt immediatey"): no evidence of an object
        return nxt in known and nxt not in _FOLLOW_OK and nxt not in _ROBOT_NOUNS and nxt not in _ARTICLES

    @staticmethod
    def _subject_before(t: _Tokens, start: int) -> bool:
        """A thing named right before it is what stops: "the factory shut down", "the government
        shutdown" (not "the robot, stop", "hey robot stop")."""
        if start < 2 or t.segment[start - 2] != t.segment[start]:
            return False
        noun, article = t.words[start - 1], t.words[start - 2]
        return article in _DETERMINERS and noun in english_words() and noun not in _ROBOT_NOUNS \
            and noun not in _FOLLOW_OK and noun not in ("robot", "arm")

    @staticmethod
    def _after_a_condition(t: _Tokens, start: int) -> bool:
        """A condition on someone just before it: "before you let go", "when you stop", "if it
        stops" (not "stop if it slips")."""
        before = [t.words[i] for i in range(max(0, start - 3), start) if t.segment[i] == t.segment[start]]
        return any(w in _SUBORDINATORS and nxt in ("you", "it", "i", "we", "they", "he", "she")
                   for w, nxt in zip(before, before[1:], strict=False))

    @staticmethod
    def _not_said_to_the_robot(t: _Tokens, start: int) -> bool:
        """A stop word with a subject of its own or an infinitive ("I'll wait outside", "we stop
        here", "tell them to wait", "make him stop"), not addressed to the robot ("I need you
        to stop", "I want it to stop")."""
        if start == 0 or t.segment[start - 1] != t.segment[start]:
            return False
        before = t.words[start - 1]
        if before in ("somebody", "someone", "anybody", "anyone", "everyone", "everybody") \
                and StopDetector._lead(t, start - 1) == start - 1:
            return False  # "somebody stop it!", "okay everyone stop": a call, not a report
        if before in _SUBJECTS:
            return True
        two_before = t.words[start - 2] if start > 1 and t.segment[start - 2] == t.segment[start] else ""
        if before in _MODALS_ADVERBS and two_before not in ("you", "u", "ya", "robot", "arm", "just", "please", ""):
            return True  # "I always stop for coffee", "the detective must stop the villain"
        if before == "to":
            whom = t.words[start - 2] if start > 1 and t.segment[start - 2] == t.segment[start] else ""
            if whom in _MODALS_ADVERBS and start > 2 and t.words[start - 3] in ("you", "u", "ya"):
                return False  # "you must to stop"
            return whom not in ("you", "u", "ya", "it", "robot", "arm")
        return False

    @staticmethod
    def _alone(t: _Tokens, start: int, end: int) -> bool:
        """The phrase is all its phrase says, apart from openers and "now", "already": "enough!",
        "okay, enough now"."""
        rest = [t.words[i] for i in range(len(t.words)) if t.segment[i] == t.segment[start] and not start <= i < end]
        return all(w in _LEAD_INS or w in ("now", "already", "robot", "enough") for w in rest)

    @staticmethod
    def _request_after(words: list[str], clause: list[int], end: int) -> bool:
        """A request for a task after ``end``: a verb (not negated) and an object of a task
        within six words of it ("put ... down" is no task), or the toy then "in" a basket."""
        known = english_words()
        for i in range(end, len(words)):
            w = words[i]
            negated = any(x in _NEGATING or _is_negation(x, known) for x in words[max(end, i - 2):i])
            if w in ("need", "want") and words[i + 1:i + 2] == ["to"] and words[i + 2:i + 3] \
                    and words[i + 2] not in TASK_VERBS:
                continue  # "I need to fix the basket": the speaker's own plan
            if w in TASK_VERBS and not negated:
                ahead = words[i + 1:i + 7]
                if any(x in TASK_OBJECTS for x in ahead) and not (
                        w in ("put", "set", "place") and {"down", "back"} & set(words[i + 1:i + 6])):
                    return True
            if w in _TOYS and not any(x in _NEGATING for x in words[max(end, i - 5):i]):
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
