"""Test doubles for the model Protocols: a scripted controller and a scripted expert.

They are *fakes*, named as such: tests of the core, the runtime and the scenario
runner use them to isolate those parts from the trained models. They implement the
same Protocols (:mod:`vita_e.policy.protocols`) as the real models. No torch.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass

import numpy as np

from vita_e.policy.protocols import ControllerInput
from vita_e.policy.responses import detokenize, piece_text, tokenize


@dataclass(frozen=True)
class ScriptedCondition:
    instruction: str


class ScriptedController:
    """Test double: answers from a table ``text -> output`` (or a function of the input)."""

    def __init__(self, replies: Mapping[str, str] | Callable[[ControllerInput], str],
                 default: str = "[IGN]") -> None:
        self.replies = replies
        self.default = default
        self.calls: list[ControllerInput] = []

    def reply(self, inp: ControllerInput) -> str:
        if callable(self.replies):
            return self.replies(inp)
        return self.replies.get(inp.text, self.default)

    def stream(self, inp: ControllerInput) -> Iterator[str]:
        self.calls.append(inp)
        for i, piece in enumerate(tokenize(self.reply(inp))):
            yield piece_text(piece, i == 0)

    def condition(self, image: np.ndarray, instruction: str) -> ScriptedCondition:
        return ScriptedCondition(instruction)


class ScriptedExpert:
    """Test double: returns a fixed chunk (default: hold the current state)."""

    def __init__(self, chunk_size: int = 16, chunk: np.ndarray | None = None) -> None:
        self.chunk_size = chunk_size
        self.chunk = chunk

    def act(self, condition: object, state: np.ndarray,
            should_stop: Callable[[], bool] | None = None) -> np.ndarray | None:
        if should_stop is not None and should_stop():
            return None
        if self.chunk is not None:
            return np.array(self.chunk, dtype=np.float32)
        hold = np.concatenate([np.asarray(state, np.float32)[:7], [0.0]]).astype(np.float32)
        return np.repeat(hold[None], self.chunk_size, axis=0)


__all__ = ["ScriptedController", "ScriptedExpert", "detokenize"]
