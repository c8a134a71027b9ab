"""Incremental parser for the controller's control language.

The controller streams text such as ``[ACT] Okay. [INST] pick up the can``.
The parser is fed chunks of any size (a control token may be split across
chunks) and yields what is known as soon as it is known:

* :class:`DecisionKnown` when the first control token is complete,
* :class:`SpeechComplete` when the spoken text ends (at ``[INST]`` or at the end),
* :class:`InstructionComplete` when the ``[INST]`` instruction ends,
* :class:`OutputFinished` once, at the end, with the final :class:`ParsedOutput`.

It never raises on model output. Every malformed output has a defined result
(see ``docs/control-language.md``):

==============================  ==========================================================
output                          result
==============================  ==========================================================
no control token / empty        decision ``malformed`` (handled like ``ignore``), nothing spoken
unknown token first (``[FOO]``) decision ``malformed``
``[INST]`` first                decision ``malformed``
``[ACT]`` without ``[INST]``    decision stays ``act`` but ``instruction`` is None; the core
                                speaks the text as a reply and does not move
``[ACT] x [INST]`` (empty)      same as ``[ACT]`` without ``[INST]``
``[INST]`` after non-``[ACT]``  the delimiter and what follows are not spoken (flag ``inst_without_act``)
two control tokens              the first decides; later tokens are removed from speech (flag)
junk unicode / control chars    NFC-normalised, control and format characters removed
very long output                speech and instruction are capped; the rest is discarded (flag)
text before the first token     discarded (flag ``leading_text``), unless there is no token at all
==============================  ==========================================================
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Literal

Decision = Literal["respond", "act", "halt", "end", "ignore", "malformed"]

DEFAULT_TOKENS: Mapping[str, str | None] = {
    "[RES]": "respond",
    "[ACT]": "act",
    "[INST]": None,
    "[HALT]": "halt",
    "[END]": "end",
    "[IGN]": "ignore",
}

# Anything that looks like a control token: ASCII uppercase word in brackets.
_TOKEN_RE = re.compile(r"\[[A-Z_]{1,12}\]")
_MAX_TOKEN_LEN = 14


@dataclass(frozen=True, slots=True)
class ParsedOutput:
    """The whole meaning of one model output."""

    decision: Decision
    speech: str
    instruction: str | None
    flags: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class DecisionKnown:
    decision: Decision


@dataclass(frozen=True, slots=True)
class SpeechComplete:
    text: str


@dataclass(frozen=True, slots=True)
class InstructionComplete:
    text: str | None


@dataclass(frozen=True, slots=True)
class OutputFinished:
    output: ParsedOutput


ParseEvent = DecisionKnown | SpeechComplete | InstructionComplete | OutputFinished


def clean_text(text: str) -> str:
    """Normalise junk unicode: NFC, no control/format/surrogate chars, single spaces."""
    text = unicodedata.normalize("NFC", text)
    kept = []
    for ch in text:
        cat = unicodedata.category(ch)
        if cat in ("Cc", "Cf", "Cs", "Co", "Cn"):
            kept.append(" " if ch in "\t\n\r" else "")
        else:
            kept.append(ch)
    return " ".join("".join(kept).split())


@dataclass
class ControlLanguageParser:
    """Feed model output chunk by chunk; iterate the :data:`ParseEvent` s it yields."""

    tokens: Mapping[str, str | None] = field(default_factory=lambda: dict(DEFAULT_TOKENS))
    delimiter: str = "[INST]"
    max_speech_chars: int = 600
    max_instruction_chars: int = 200

    _buffer: str = ""
    _decision: Decision | None = None
    _section: Literal["pre", "speech", "instruction", "discard"] = "pre"
    _speech: list[str] = field(default_factory=list)
    _instruction: list[str] | None = None
    _flags: list[str] = field(default_factory=list)
    _lengths: list[int] = field(default_factory=lambda: [0, 0])
    _leading_text: bool = False  # text seen before the first token (it is never kept: only flagged)
    _finished: bool = False

    @property
    def decision(self) -> Decision | None:
        return self._decision

    @property
    def finished(self) -> bool:
        return self._finished

    def feed(self, chunk: str) -> list[ParseEvent]:
        """Consume one chunk of model output (any size, possibly mid-token)."""
        if self._finished or not chunk:
            return []
        if not isinstance(chunk, str):  # defensive: the core may receive anything
            chunk = str(chunk)
        self._buffer += chunk
        return list(self._drain(final=False))

    def finish(self) -> list[ParseEvent]:
        """The stream ended: flush, apply the fallbacks and yield the final output."""
        if self._finished:
            return []
        events = list(self._drain(final=True))
        self._finished = True
        if self._decision is None:
            self._flag("no_control_token")
            self._decision = "malformed"
            events.append(DecisionKnown("malformed"))
        speech = self._text(self._speech, self.max_speech_chars)
        if self._section in ("pre", "speech"):
            events.append(SpeechComplete(speech))
        instruction: str | None = None
        if self._instruction is not None:
            instruction = self._text(self._instruction, self.max_instruction_chars) or None
            if instruction is None:
                self._flag("empty_instruction")
        if self._decision == "act":
            if self._section != "instruction" and self._instruction is None:
                self._flag("act_without_inst")
            events.append(InstructionComplete(instruction))
        output = ParsedOutput(self._decision, speech, instruction if self._decision == "act" else None,
                              tuple(self._flags))
        events.append(OutputFinished(output))
        return events

    # -- internals ---------------------------------------------------------
    def _flag(self, name: str) -> None:
        if name not in self._flags:
            self._flags.append(name)

    @staticmethod
    def _text(parts: Iterable[str], cap: int) -> str:
        return clean_text("".join(parts))[:cap].strip()

    def _drain(self, final: bool) -> Iterator[ParseEvent]:
        while self._buffer:
            start = self._buffer.find("[")
            if start < 0:
                text, self._buffer = self._buffer, ""
                self._text_piece(text)
                return
            if start > 0:
                text, self._buffer = self._buffer[:start], self._buffer[start:]
                self._text_piece(text)
                continue
            match = _TOKEN_RE.match(self._buffer)
            if match is None:
                # only '[' and capitals so far (no ']': that would have matched or ended it), and
                # short enough to still become a token: it may be split across chunks, so wait
                if not final and len(self._buffer) < _MAX_TOKEN_LEN and _could_be_token(self._buffer):
                    return
                # not a token: the '[' is plain text
                text, self._buffer = self._buffer[0], self._buffer[1:]
                self._text_piece(text)
                continue
            token, self._buffer = match.group(0), self._buffer[match.end():]
            yield from self._token(token)

    def _token(self, token: str) -> Iterator[ParseEvent]:
        if self._decision is None:
            if self._leading_text:
                self._flag("leading_text")
            self._leading_text = False
            decision = self.tokens.get(token, "malformed") if token in self.tokens else "malformed"
            if token not in self.tokens:
                self._flag("unknown_token")
            elif decision is None:  # the delimiter cannot start an output
                self._flag("inst_first")
                decision = "malformed"
            # (the spec's tokens map to decisions the spec loader checked against Decision)
            self._decision = decision  # type: ignore[assignment]
            self._section = "speech"
            yield DecisionKnown(self._decision)  # type: ignore[arg-type]
            return
        if token == self.delimiter:
            if self._decision == "act" and self._section == "speech":
                self._section = "instruction"
                self._instruction = []
                yield SpeechComplete(self._text(self._speech, self.max_speech_chars))
            elif self._section == "speech":
                self._flag("inst_without_act")
                self._section = "discard"
                yield SpeechComplete(self._text(self._speech, self.max_speech_chars))
            else:
                self._flag("second_control_token")
            return
        # a second control (or unknown) token: first one wins, drop it from the text
        self._flag("second_control_token" if token in self.tokens else "unknown_token")

    def _text_piece(self, text: str) -> None:
        if self._decision is None:
            # only whether there was any: however long the text before a token, nothing is kept
            self._leading_text = self._leading_text or bool(clean_text(text))
            return
        index = 0 if self._section == "speech" else 1
        cap = 4 * (self.max_speech_chars if index == 0 else self.max_instruction_chars)
        if self._section == "discard":
            return
        if self._lengths[index] + len(text) > cap:
            text = text[: max(0, cap - self._lengths[index])]
            self._flag("truncated")
        self._lengths[index] += len(text)
        if index == 0:
            self._speech.append(text)
        else:
            assert self._instruction is not None
            self._instruction.append(text)


def _could_be_token(prefix: str) -> bool:
    return all(c == "[" if i == 0 else (c.isupper() and c.isascii()) or c == "_"
               for i, c in enumerate(prefix))


def parse(text: str, tokens: Mapping[str, str | None] | None = None) -> ParsedOutput:
    """Parse a complete output in one go."""
    parser = ControlLanguageParser(tokens=dict(tokens or DEFAULT_TOKENS))
    events = parser.feed(text) + parser.finish()
    final = events[-1]
    assert isinstance(final, OutputFinished)
    return final.output


def render(decision: Decision, speech: str = "", instruction: str | None = None) -> str:
    """The canonical text of an output (inverse of :func:`parse` on valid outputs)."""
    token = {v: k for k, v in DEFAULT_TOKENS.items() if v is not None}[decision]
    text = f"{token} {speech}".rstrip()
    if decision == "act" and instruction is not None:
        text += f" [INST] {instruction}"
    return text
