"""A finished exchange leaves nothing behind in the core.

Once a turn is decided, its reply said (or there was nothing to say) and the voice is done,
the core is where it started: both models idle, nothing queued, no output stream kept, no
reply still owed. Anything left over is state a long session would carry from turn to turn
(a reply still marked as owed keeps that turn's output stream alive, and makes two equal
situations look different to the exhaustive checker)."""

from __future__ import annotations

import re

import pytest

from vita_e.fsm import events as ev
from vita_e.fsm.core import Core, UttId
from vita_e.fsm.spec import load_spec

SPEC = load_spec()


def _without_ids(core: Core) -> str:
    return re.sub(r"[A-Z]#\d+", "#", repr(core.snapshot()))


def _exchange(core: Core, uid: int, text: str, output: str, pieces: int = 1) -> None:
    core.handle(ev.Utterance(UttId(uid), text))
    started = [c for c in core.handle(ev.Tick()) if isinstance(c, ev.StartInference)]
    assert len(started) == 1, started
    turn = started[0]
    cut = [len(output) * k // pieces for k in range(pieces + 1)]
    commands: list[ev.Command] = []
    for k in range(pieces):
        commands += core.handle(ev.ModelOutput(turn.model, turn.turn, output[cut[k]:cut[k + 1]], k == pieces - 1))
    commands += core.handle(ev.Tick())
    for spoken in [c for c in commands if isinstance(c, ev.Speak)]:
        commands += core.handle(ev.SpeechFinished(spoken.stream))
    commands += core.handle(ev.Tick())
    assert any(isinstance(c, ev.Decided) for c in commands), commands


@pytest.mark.parametrize(("text", "output", "pieces"), [
    ("what do you see?", "[RES] I see a can and a toy.", 1),
    ("what do you see?", "[RES] I see a can and a toy.", 3),  # streamed: the speech completes mid-stream
    ("(background chatter)", "[IGN]", 1),
    ("hello", "[RES]", 1),  # nothing to say
])
def test_a_finished_exchange_leaves_the_core_as_it_started(text: str, output: str, pieces: int) -> None:
    core = Core(SPEC)
    at_rest = _without_ids(core)
    _exchange(core, 1, text, output, pieces)
    assert _without_ids(core) == at_rest
    _exchange(core, 2, text, output, pieces)  # and again: nothing accumulates
    assert _without_ids(core) == at_rest
