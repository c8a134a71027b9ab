"""The incremental control-language parser: valid round trips, every malformed case, no exceptions."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from vita_e.fsm.control_language import (
    ControlLanguageParser,
    DecisionKnown,
    InstructionComplete,
    OutputFinished,
    SpeechComplete,
    parse,
    render,
)

WORDS = st.text(alphabet=st.characters(whitelist_categories=("Ll", "Lu", "Nd"), max_codepoint=0x2FF),
                min_size=1, max_size=8)
PHRASE = st.lists(WORDS, min_size=1, max_size=8).map(" ".join)


def feed_in_chunks(text: str, cuts: list[int]) -> list[object]:
    parser = ControlLanguageParser()
    events: list[object] = []
    last = 0
    for cut in sorted(set(c % (len(text) + 1) for c in cuts)):
        events += parser.feed(text[last:cut])
        last = cut
    events += parser.feed(text[last:])
    events += parser.finish()
    return events


@given(st.sampled_from(["respond", "halt", "end"]), PHRASE, st.lists(st.integers(0, 400), max_size=12))
def test_round_trip_voice_outputs(decision, speech, cuts):
    text = render(decision, speech)
    events = feed_in_chunks(text, cuts)
    final = events[-1]
    assert isinstance(final, OutputFinished)
    assert final.output.decision == decision
    assert final.output.speech == speech
    assert final.output.flags == ()
    assert [e.decision for e in events if isinstance(e, DecisionKnown)] == [decision]


@given(PHRASE, PHRASE, st.lists(st.integers(0, 400), max_size=12))
def test_round_trip_act(speech, instruction, cuts):
    events = feed_in_chunks(render("act", speech, instruction), cuts)
    out = events[-1].output
    assert (out.decision, out.speech, out.instruction, out.flags) == ("act", speech, instruction, ())
    speech_events = [e for e in events if isinstance(e, SpeechComplete)]
    inst_events = [e for e in events if isinstance(e, InstructionComplete)]
    assert [e.text for e in speech_events] == [speech]
    assert [e.text for e in inst_events] == [instruction]
    # speech is complete before the instruction, and the decision before both
    kinds = [type(e).__name__ for e in events]
    assert kinds.index("DecisionKnown") < kinds.index("SpeechComplete") < kinds.index("InstructionComplete")


def test_decision_is_known_as_soon_as_the_token_is_complete():
    parser = ControlLanguageParser()
    assert parser.feed("[HA") == []
    assert parser.feed("LT") == []
    assert parser.feed("]") == [DecisionKnown("halt")]
    assert parser.decision == "halt"


@given(st.text(max_size=300))
def test_arbitrary_text_never_raises_and_always_finishes(text):
    out = parse(text)
    assert out.decision in {"respond", "act", "halt", "end", "ignore", "malformed"}
    assert len(out.speech) <= 600


@given(st.binary(max_size=200), st.lists(st.integers(0, 300), max_size=10))
def test_junk_bytes_and_any_chunking_never_raise(data, cuts):
    events = feed_in_chunks(data.decode("utf-8", errors="replace"), cuts)
    assert isinstance(events[-1], OutputFinished)
    assert sum(isinstance(e, OutputFinished) for e in events) == 1


def test_malformed_cases_have_defined_results():
    cases = {
        "": ("malformed", "", None, ("no_control_token",)),
        "hello there": ("malformed", "", None, ("no_control_token",)),
        "[FOO] x": ("malformed", "x", None, ("unknown_token",)),
        "[INST] pick up": ("malformed", "pick up", None, ("inst_first",)),
        "[RES] a [INST] b": ("respond", "a", None, ("inst_without_act",)),
        "[HALT] stop [END] x": ("halt", "stop x", None, ("second_control_token",)),
        "[ACT] ok [INST] pick up [INST] the can": ("act", "ok", "pick up the can", ("second_control_token",)),
        "[RES] 1 [2] and [x] 3": ("respond", "1 [2] and [x] 3", None, ()),
        "[RES] [[]] ok": ("respond", "[[]] ok", None, ()),
        "[ACT] ok": ("act", "ok", None, ("act_without_inst",)),
        "[ACT] ok [INST]   ": ("act", "ok", None, ("empty_instruction",)),
        "um [RES] hi": ("respond", "hi", None, ("leading_text",)),
        "[RES] caf\u0065\u0301 \u200b\x00bar": ("respond", "café bar", None, ()),
    }
    for text, expected in cases.items():
        out = parse(text)
        assert (out.decision, out.speech, out.instruction, out.flags) == expected, text


def test_very_long_output_is_capped():
    out = parse("[RES] " + "word " * 5000)
    assert out.decision == "respond"
    assert len(out.speech) <= 600
    assert "truncated" in out.flags
    out = parse("[ACT] ok [INST] " + "x" * 10_000)
    assert out.instruction is not None and len(out.instruction) <= 200


def test_bracket_that_is_not_a_token_is_text():
    assert parse("[RES] 3 [apples] left").speech == "3 [apples] left"
    assert parse("[RES] a [b").speech == "a [b"


@pytest.mark.parametrize(("char", "category"), [
    ("\x07", "Cc"), ("\u200b", "Cf"), ("\ud800", "Cs"), ("\ue000", "Co"), ("\u0378", "Cn"),
])
def test_clean_text_drops_every_kind_of_invisible_character(char, category):
    """A model's output may carry control, format, surrogate, private-use or unassigned code
    points; none reaches speech or an instruction (a tab or a newline becomes a space)."""
    import unicodedata

    from vita_e.fsm.control_language import clean_text

    assert unicodedata.category(char) == category
    assert clean_text(f"pick{char}up the can") == "pickup the can"
    assert clean_text("pick\tup\nthe\r\ncan") == "pick up the can"


@pytest.mark.parametrize("section", ["speech", "instruction"])
def test_the_raw_length_cap_keeps_a_text_exactly_at_it_whole(section):
    """Raw text is kept up to four times the cap (whitespace and junk are cleaned later): a
    piece that reaches the raw cap exactly is whole, one more character truncates it."""
    cap = 10 if section == "speech" else 6  # each section has a cap of its own

    def parsed(spaces: int):
        parser = ControlLanguageParser(max_speech_chars=10, max_instruction_chars=6)
        body = "a" + " " * spaces + "b"  # 4 x cap raw characters when spaces == 4 * cap - 2
        text = f"[RES]{body}" if section == "speech" else f"[ACT]ok[INST]{body}"
        out = [i for i in parser.feed(text) + parser.finish() if type(i).__name__ == "OutputFinished"][0].output
        return (out.speech if section == "speech" else out.instruction), out.flags

    assert parsed(4 * cap - 2) == ("a b", ())
    text, flags = parsed(4 * cap - 1)
    assert text == "a" and "truncated" in flags


@pytest.mark.parametrize("chunk", [12345, 4.5, b"[RES] hi", ["[RES]"], None])
def test_a_chunk_that_is_not_text_is_read_as_text_never_raised_on(chunk):
    """A worker or a wire may hand the core anything; the parser is total."""
    parser = ControlLanguageParser()
    parser.feed(chunk)  # type: ignore[arg-type]
    out = [i for i in parser.finish() if type(i).__name__ == "OutputFinished"][0].output
    expected = "respond" if chunk is not None and "[RES]" in str(chunk) else "malformed"
    assert out.decision == expected


def test_text_before_the_first_token_is_flagged_however_long_and_however_streamed():
    """Leading text is only flagged, never kept: a long run of blanks streamed in pieces, then a
    word, then the token, still flags it; blanks alone do not."""
    def flags(pieces: list[str]) -> tuple[str, ...]:
        parser = ControlLanguageParser(max_speech_chars=10)
        for piece in pieces:
            parser.feed(piece)
        return [i for i in parser.finish() if type(i).__name__ == "OutputFinished"][0].output.flags

    blanks = [" " * 7] * 20  # far past any cap on the speech
    assert "leading_text" in flags([*blanks, "um", "[RES] hi"])
    assert "leading_text" not in flags([*blanks, "[RES] hi"])


def test_a_finished_parser_stays_finished():
    """Output after the end of its stream means nothing: nothing more comes out of the parser."""
    parser = ControlLanguageParser()
    parser.feed("[RES] hello")
    assert parser.finish() and parser.finished
    assert parser.feed("[ACT] ok [INST] pick up the can") == []
    assert parser.finish() == []


def test_a_parser_with_the_defaults_reads_as_the_shipped_spec_says():
    """The runtime's workers, the openpi-style policy and the evaluations parse with the
    defaults; the core and the monitors with the spec's values. They must be the same, or a
    model's output would be cut or read differently depending on who reads it."""
    from vita_e.fsm.control_language import ControlLanguageParser
    from vita_e.fsm.spec import load_spec

    cl = load_spec().control_language
    parser = ControlLanguageParser()
    assert dict(parser.tokens) == cl.token_map()
    assert parser.delimiter == cl.instruction_delimiter
    assert (parser.max_speech_chars, parser.max_instruction_chars) == (cl.max_speech_chars, cl.max_instruction_chars)


@pytest.mark.parametrize(("chunks", "decision"), [
    (["[", "[RES] hi"], "respond"), (["um [a", "b] [HALT] stop"], "halt"), (["[x", "[END]"], "end"),
])
def test_a_stray_bracket_never_delays_the_decision(chunks, decision):
    """A '[' that turns out not to start a token is text; the chunk that completes the real
    token still yields the decision (a [HALT] a chunk late is a stop a chunk late)."""
    parser = ControlLanguageParser()
    assert parser.feed(chunks[0]) == []
    assert DecisionKnown(decision) in parser.feed(chunks[1])


def test_the_reply_of_an_inst_without_act_is_complete_when_the_inst_comes():
    """``[RES] a [INST] b``: the reply is "a", and it is known (to be spoken) at the [INST],
    not only when the stream ends."""
    parser = ControlLanguageParser()
    events = parser.feed("[RES] a [INST] b")
    assert SpeechComplete("a") in events
    assert parser.finish()[-1].output.flags == ("inst_without_act",)


def test_the_raw_cap_counts_what_earlier_pieces_kept():
    """Raw text is kept up to four times the cap, over all the pieces: a piece that comes when
    the cap is full keeps nothing."""
    parser = ControlLanguageParser(max_speech_chars=10)
    parser.feed("[RES]")
    parser.feed(" " * 39 + "a")  # exactly the raw cap (40)
    parser.feed("b")
    out = parser.finish()[-1].output
    assert out.speech == "a" and "truncated" in out.flags


@pytest.mark.parametrize(("text", "fed", "finished"), [
    ("hello there", [], [DecisionKnown("malformed"), SpeechComplete("")]),
    ("", [], [DecisionKnown("malformed"), SpeechComplete("")]),
    ("[RES] hi", [DecisionKnown("respond")], [SpeechComplete("hi")]),
    ("[ACT] ok", [DecisionKnown("act")], [SpeechComplete("ok"), InstructionComplete(None)]),
    ("[ACT] ok [INST] go", [DecisionKnown("act"), SpeechComplete("ok")], [InstructionComplete("go")]),
    ("[INST] x", [DecisionKnown("malformed")], [SpeechComplete("x")]),
])
def test_what_each_stream_yields_while_fed_and_when_it_ends(text, fed, finished):
    """The core decides and speaks from these events, not from the final summary: an output with
    no token must still end in a decision (malformed) and a (blank) reply, or its turn would
    wait for its deadline; an [ACT] with no instruction ends with an empty one."""
    parser = ControlLanguageParser()
    assert parser.feed(text) == fed
    events = parser.finish()
    assert events[:-1] == finished and isinstance(events[-1], OutputFinished)


@pytest.mark.parametrize("chars", [199, 201, 450, 600, 601, 900])
@pytest.mark.parametrize("shape", ["[ACT] {} [INST] pick up the can", "[RES] {} [INST] pick up the can",
                                   "[RES] {}"])
def test_the_speech_streamed_is_the_speech_parsed_whatever_its_length(chars, shape):
    """What the robot says (the stream's SpeechComplete) is what parse() reads, under the speech
    cap (600) and not the instruction's (200), and a reply within the cap is said whole."""
    speech = ("the can is on the left side of the table " * 30)[:chars].strip()
    text = shape.format(speech)
    streamed = [e.text for e in feed_in_chunks(text, []) if isinstance(e, SpeechComplete)]
    assert streamed == [parse(text).speech]
    if len(speech) <= 600:
        assert streamed == [speech]
    else:
        assert len(streamed[0]) <= 600 and speech.startswith(streamed[0])
