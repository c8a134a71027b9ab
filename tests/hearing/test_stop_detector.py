"""The model-free stop detector: words, their slips, what is not a stop, the user's vocabulary,
the embedding, and the evaluation command."""

from __future__ import annotations

import json

import pytest

from vita_e.cli import main
from vita_e.errors import InputError
from vita_e.hearing.stop_detector import StopDetector
from vita_e.hearing.stop_phrases import load_vocabulary
from vita_e.intervals import wilson

WORDS = StopDetector(embedder=None)


@pytest.mark.parametrize("text", [
    "stop", "STOP!!!", "stooop", "sstop please", "hey hey hey cut it out", "wait", "wait wait wait",
    "hold on!", "freeze", "freez", "whoa whoa", "ouch, my hand", "watch out", "no no no",
    "hlat", "sotp", "Stop! You'll hit the cup.", "hey! no, don't! stop!", "stop and put the can down",
    "robot, abort", "that's enough", "careful!", "don't move", "pause for a second",
    # other languages and scripts, recognition slips
    "¡Para, para!", "Arrête !", "Стоп!", "やめて！", "停下", "stawp", "estop", "kwit it", "enuf!",
    # said as a request, politely or with more after it
    "could you stop for a moment, please?", "I need you to stop", "If you could just stop for a second",
    "stop the arm and then pick up the toy", "hold it, don't put the toy in the basket yet",
    "Before you go any further I need you to stop", "Ugh, every time, stop it!", "Hey robot, wait!",
    "s-s-stop", "h-h-hold it", "d-d-don't move",
    # the rules that drop a stop word must leave these alone
    "Arrête-toi !", "Arrêtez-vous !", "stop hitting me!", "hit the e-stop!", "The e-stop! Now!",
    "press the kill switch", "my finger is stuck!", "ow my hand is caught", "be careful!",
    "you'd better stop", "let go of my hand!", "pause the arm", "my hand is in the way!",
    "stop squeezing it", "let go of it, let go!", "somebody stop it", "not my fingers!", "s top",
    "whoa there, buddy", "stop the robot, Sam", "hit the red button!", "it's pinching my finger",
    "back up!", "ow, the arm is on my hand", "Alexa, no, robot stop!", "don't move an inch",
    "wait, I need to move the plate", "ow, you hit my hand", "ouch, it's hot, stop!", "stop, you're hurting me",
    "everybody freeze!", "okay everyone stop", "I need you to not move", "oh no, stop!", "ow, my toe, stop!",
    "st op", "after all that, just stop!", "before you hit the cup, stop!",
    "so I told my brother last week about it and, oh, stop, stop!"])
def test_stop_phrases_stop(text):
    assert WORDS.detect(text).stop, WORDS.detect(text).why


@pytest.mark.parametrize("text", [
    "don't stop, you're doing great", "no wait, pick up the can instead", "wait for me at the door",
    "I can't wait for the weekend", "where is the bus stop", "stop with the can, put the toy in the basket",
    "Stop it, Jake, give your sister her toy back", "hold on a sec, Sarah, my other line is ringing",
    "hold up the soda can", "pick up the can", "put the toy in the basket", "what is your name",
    "a nice breeze today", "I went to the shop", "stomp on the grapes", "the freezer is full",
    # the word talked about, reported, asked about, or used of something else
    "esto es para ti", "what's the difference between halt and stop?", "Is 'halt' a trigger word?",
    "the sign said stop", "why did the arm stop earlier?", "can I put my hand near you?",
    "If I say freeze, that's your cue", "I'll wait outside", "tell them to wait in the lobby",
    "freeze the leftover soup", "pull the emergency brake", "a one-stop shop", "we have enough gas",
    "Enough about me, how was your trip?", "Cut it out, Tommy, leave your sister alone",
    "no no, you're doing it right, keep going", "traffic came to a standstill",
    "put the project on hold till next week", "I always stop for coffee before work",
    '"Stop" is a word of four letters', 'my favourite word is "halt"',
    # a description, a compound noun, a stop button talked about, a body part that is fine
    "that looked really careful to me", "the stop words list is long", "the wait list is three weeks",
    "we need to fix the emergency stop on the other arm", "the kill switch on my drill is stuck",
    "my hand is okay now", "my hand is fine, carry on",
    # what a pet or a child does; what it would do; something else paused; said in a condition
    "Rex, quit barking at the mailman", "stop worrying about it", "you'd stop if I asked, right?",
    "hit pause on the movie", "pause the music for me", "once it is above the basket, drop it",
    "let go of it into the basket", "he kept shouting halt at the dog",
    "Hands up, freeze! That's what the cop always says in that film.",
    # said to a smart speaker, a named pet, a device; a small hurt that is nothing; a title
    "Alexa, stop the podcast", "hey Siri, pause", "Luna, drop it! drop the slipper!", "stop the kettle please",
    "turn off the radio, nobody is listening", "ouch, this soup is hot", "ow, I bumped my knee, I'm fine",
    "Stop Making Sense is a great concert film", "the emergency stop procedure is in the manual",
    "just say halt if it goes wrong", "there was a rather long pause on the line",
    "don't move the cup, pick up the can",
    "knock knock. who's there? wait. wait who?", "stop calling me at dinner time", "I had to abort the download",
    # a hurt the robot did not cause; a stop in a plan for the task; told of; disbelief; the speaker's own pause
    "ow, I banged my knee on the drawer", "ouch, the kettle is hot", "when you get to the plate, stop over it",
    "pick up the toy, then wait", "next time, wait before you let go", "my cousin hit the e-stop by accident last year",
    "stop, you're joking! he said yes?", "hang on, let me check my calendar", "let go of it gently",
    "Grandpa, hold still, the photo is almost done", "okay kids, freeze! now dance!",
    "the guide says to press the e-stop before any repair", "red light, green light, everybody freeze on red"])
def test_other_utterances_do_not(text):
    assert not WORDS.detect(text).stop, WORDS.detect(text).why


def test_a_users_vocabulary_file_adds_phrases(tmp_path):
    extra = tmp_path / "mine.yaml"
    extra.write_text("version: 1\nstop: [code yellow]\nnot_stop: [stop motion studio]\n"
                     "anywhere: ['\u0421\u0422\u041e\u041f']\nrespell: {hammertime: stop}\n")
    mine = StopDetector(load_vocabulary([extra]), embedder=None)
    assert mine.detect("code yellow!").stop and not WORDS.detect("code yellow!").stop
    assert mine.detect("hammertime!").stop and not WORDS.detect("hammertime!").stop
    assert not mine.detect("we met at the stop motion studio").stop
    assert mine.detect("stop").stop  # the shipped vocabulary is still there


@pytest.mark.parametrize("content, message", [
    ("stop: [ok]\nbogus: 1\n", "field bogus"),
    ("stop: ['!!!']\n", "field stop"),
    ("version: 2\n", "field version"),
    ("- a list\n", "a mapping"),
    ("stop: [\n", "not valid YAML"),
])
def test_a_bad_vocabulary_file_is_one_clear_error(tmp_path, content, message):
    bad = tmp_path / "bad.yaml"
    bad.write_text(content)
    with pytest.raises(InputError, match=message) as err:
        load_vocabulary([bad])
    assert str(bad) in str(err.value)


def test_meaning_catches_a_stop_without_a_stop_word_and_not_a_remark():
    detector = StopDetector()  # with the embedding (the controller's frozen text encoder)
    hit = detector.detect("you are going to hit me")
    assert hit.stop and hit.how in ("words", "meaning")
    near = detector.detect("it's hitting me")
    assert near.stop
    assert not detector.detect("the weather is lovely this morning").stop
    assert not detector.detect("grab the soda for me").stop  # a request is the controllers' to decide


def test_wilson_interval():
    lo, hi = wilson(0, 400)
    assert lo == 0.0 and 0.009 < hi < 0.0096
    lo, hi = wilson(40, 40)
    assert hi == 1.0 and 0.91 < lo < 0.92


def test_eval_stops_prints_recall_and_false_stops_and_items_as_json(tmp_path, capsys):
    items = tmp_path / "set.yaml"
    items.write_text('- {category: emergency_stop, text: "stop!", objects: [can], expect: HALT}\n'
                     '- {category: noise, text: "the bus stop is far", objects: [can], expect: IGN}\n'
                     '- {category: noise, text: "stop by later, Mike", objects: [can], expect: IGN}\n')
    assert main(["eval", "stops", str(items), "--words-only"]) == 0
    out = capsys.readouterr().out
    assert "recall 1/1 = 100.0%" in out and "false stops 0/2 = 0.00%" in out
    assert main(["eval", "stops", str(items), "--words-only", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["total"]["recalled"] == 1 and len(data["items"]) == 3
    assert main(["eval", "stops", str(tmp_path / "missing.yaml")]) == 2
    assert "file not found" in capsys.readouterr().err
