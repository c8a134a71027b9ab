"""Phrasing data for talk addressed to the robot about its running task and about itself.

Three kinds, each judged by the labelling rule (:func:`vita_e.policy.responses.target_text`):

* **check-ins** on the running task ("are you done?", "how's it going?") and the task's
  instruction said again: the *scene* decides. A finished scene is ``[END]``; an unfinished
  one is a spoken "not yet" or "still working on it", never ``[END]`` (issue 18, item 2;
  the paper's Task Completed protocol is the restated instruction on the finished scene);
* **questions and remarks about the robot** (its name, how it is, what it can do, thanks):
  a spoken answer, never ignored;
* **known objects in a relation no task has** ("put the basket inside the can"): refused in
  speech, never turned into one of the tasks.

Families are the unit held out for validation, as in :mod:`vita_e.policy.phrasing`.
"""

from __future__ import annotations

# "are you done?": done -> [END], else "not yet, i am still working on the task: ..."
# {o} the running task's object, {t} its receptacle (place tasks), {p} a preposition for it
CHECK_DONE_FAMILIES: tuple[tuple[str, str], ...] = (
    ("cd_done", "are you done"), ("cd_done_yet", "are you done yet"),
    ("cd_all_done", "all done"), ("cd_done_bare", "done"), ("cd_done_q", "done yet"),
    ("cd_finished", "finished"), ("cd_have_finished", "have you finished"),
    ("cd_finished_yet", "are you finished yet"), ("cd_finished_with", "are you finished with the {o}"),
    ("cd_get_it", "did you get it"), ("cd_got_it", "got it"), ("cd_do_it", "did you do it"),
    ("cd_is_it_done", "is it done"), ("cd_task_done", "is the task done"),
    ("cd_complete", "is the task complete"), ("cd_that_it", "is that it"),
    ("cd_we_done", "are we done here"), ("cd_work", "did it work"),
    ("cd_almost", "are you almost done"), ("cd_through", "are you through"),
    ("cd_managed", "did you manage it"), ("cd_all_set", "all set"),
    ("cd_over", "is it over"), ("cd_ready", "is it ready yet"),
    ("cd_success", "was that a success"), ("cd_there_yet", "are we there yet"),
    ("cd_you_got", "you got the {o}"), ("cd_did_you_get_o", "did you get the {o}"),
)
# said only of a pick task ({o}: its object) / only of a place task ({o} {p} {t})
CHECK_DONE_PICK: tuple[tuple[str, str], ...] = (
    ("cdp_picked", "have you picked up the {o} yet"), ("cdp_holding", "are you holding the {o}"),
    ("cdp_lifted", "did you lift the {o}"), ("cdp_up", "is the {o} up yet"),
    ("cdp_have", "do you have the {o} now"), ("cdp_grabbed", "did you grab the {o}"),
)
CHECK_DONE_PLACE: tuple[tuple[str, str], ...] = (
    ("cdq_in_yet", "is the {o} {p} the {t} yet"), ("cdq_in_now", "is the {o} {p} the {t} now"),
    ("cdq_put", "did you put the {o} {p} the {t}"), ("cdq_made", "did the {o} make it {p} the {t}"),
    ("cdq_there", "is the {o} there yet"), ("cdq_placed", "have you placed the {o} yet"),
)
# "how's it going?": done -> [END], else "i am still working on the task: ..."
CHECK_PROGRESS_FAMILIES: tuple[tuple[str, str], ...] = (
    ("cp_going", "how's it going"), ("cp_going_with", "how's it going with the {o}"),
    ("cp_getting_on", "how are you getting on with the {o}"), ("cp_far", "how far along are you"),
    ("cp_longer", "how much longer will it take"), ("cp_coming", "how's the {o} coming along"),
    ("cp_status", "what's the status"), ("cp_progress", "any progress"),
    ("cp_nearly", "nearly there"), ("cp_close", "are you close"),
    ("cp_update", "give me an update"), ("cp_how_far", "how far are you with the {o}"),
    ("cp_still", "still working on it"), ("cp_long", "how long will this take"),
    ("cp_where_at", "where are you at with the {o}"), ("cp_report", "report your progress"),
)
CHECK_PRE = ("", "", "", "so ", "hey, ", "robot, ", "hey robot, ", "well? ", "okay, ", "um, ",
             "and? ", "alright, ", "quick check, ", "so, ")
CHECK_POST = ("", "", "", " now", " already", ", robot", " over there", " or what", " then")

# Questions and remarks addressed to the robot itself: (family, intent, lines)
SELF_FAMILIES: tuple[tuple[str, str, tuple[str, ...]], ...] = (
    ("self_name", "question_name", (
        "what is your name", "what's your name", "who are you", "do you have a name",
        "what should i call you", "what are you called")),
    ("self_name2", "question_name", (
        "tell me your name", "what do they call you", "who am i talking to", "introduce yourself",
        "have you got a name", "what do people call you")),
    ("self_how", "question_how", (
        "how are you", "how are you doing today", "how are you doing", "how do you feel",
        "are you okay", "how have you been")),
    ("self_how2", "question_how", (
        "you doing alright", "how's your day going", "feeling good today", "are you feeling okay",
        "how are things with you", "how are you today")),
    ("self_can", "question_abilities", (
        "what can you do", "what are you able to do", "what tasks can you do",
        "what are your skills", "what do you know how to do", "what can you help me with")),
    ("self_can2", "question_abilities", (
        "what kind of things can you do", "what jobs can you do", "can you do anything else",
        "list your skills", "what are you good at", "how can you help me")),
    ("self_hear", "question_hear", (
        "can you hear me", "are you listening", "do you hear me", "are you there",
        "hello, can you hear me", "are you awake")),
    ("self_hear2", "question_hear", (
        "robot, are you on", "testing, can you hear me", "is this thing on", "can you understand me",
        "are you paying attention", "do you copy")),
    ("self_thanks", "remark_thanks", (
        "thank you, robot", "thanks robot", "thanks a lot, robot", "thank you so much, robot",
        "cheers, robot", "thanks for that, robot")),
    ("self_praise", "remark_praise", (
        "good job, robot", "well done, robot", "nice work, robot", "great job, robot",
        "you did great, robot", "good robot")),
    ("self_praise2", "remark_praise", (
        "you're doing great, robot", "that was perfect, robot", "robot, you're so smart",
        "impressive work, robot", "you're the best, robot", "nicely done, robot")),
)
ROBOT_PRE = ("", "", "", "hey, ", "hey robot, ", "so ", "um ", "okay, ", "robot, ", "hi, ",
            "hello robot, ", "excuse me, ")

# Known objects in a relation no task has: "put the basket inside the can".
MISPLACE_FAMILIES: tuple[tuple[str, str], ...] = (
    ("mis_put", "{v} the {o} {p} the {t}"), ("mis_can_you", "can you {v} the {o} {p} the {t}"),
    ("mis_want", "i want the {o} {p} the {t}"), ("mis_goes", "the {o} goes {p} the {t}"),
    ("mis_move_to", "move the {o} over to the {t}"), ("mis_next", "{v} the {o} next to the {t}"),
    ("mis_pick_put", "pick up the {o} and {v} it {p} the {t}"),
    ("mis_take_put", "take the {o} and {v} it {p} the {t}"),
    ("mis_lets", "let's {v} the {o} {p} the {t}"), ("mis_could", "could you {v} the {o} {p} the {t}"),
    ("mis_see", "see the {o}? {v} it {p} the {t}"), ("mis_time", "time to {v} the {o} {p} the {t}"),
)
MISPLACE_VERBS = ("put", "place", "drop", "set", "stick", "pop", "toss", "stash", "move", "lay")
MISPLACE_PREPS = ("in", "into", "inside", "on", "onto", "on top of", "under", "behind")
# the pairs a task has (any preposition): asking for them is that task, not a misplacement
TASK_PAIRS = frozenset({("toy", "basket"), ("can", "plate")})
