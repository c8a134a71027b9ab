"""The seams between the runtime and the models: two small Protocols.

A user plugs in their own VLM or VLA by implementing these (see
``docs/models.md``); nothing else in the runtime knows what is inside.
No torch here: the Protocols are plain Python, as openpi's ``BasePolicy``.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np


@dataclass(frozen=True)
class ControllerInput:
    """What the controller sees: the camera image, what the user said, the running task.

    ``text`` is "" for the check the acting model makes during an action (is the task done?).
    ``task`` is the instruction being executed, or None when the robot is not acting.
    ``reference`` is the robot's short scene memory while it acts: the front image on which
    the running task was accepted (the arm out of the way). Mid-task the arm can hide an
    object from the camera, and "forget that, pick up the can" must not be refused because
    the can is behind the arm. None when not acting; a controller may ignore it.
    """

    image: np.ndarray  # (H, W, 3) uint8, the front camera
    text: str
    task: str | None = None
    reference: np.ndarray | None = None  # (H, W, 3) uint8: the image the task began from


@runtime_checkable
class Controller(Protocol):
    """System 2: streams the control language (``[RES] [ACT] [INST] [HALT] [END] [IGN]``)."""

    def stream(self, inp: ControllerInput) -> Iterator[str]:
        """Yield the output text piece by piece (a control token, a word, punctuation).

        Concatenating the pieces gives the whole output; the consumer feeds them to
        :class:`vita_e.fsm.control_language.ControlLanguageParser` as they come and may
        stop iterating at any time (cancellation takes effect before the next piece).
        """
        ...

    def condition(self, image: np.ndarray, instruction: str) -> Any:
        """Hidden states the action expert conditions on (image + instruction)."""
        ...


@runtime_checkable
class ActionExpert(Protocol):
    """System 1: a chunk of joint targets from the controller's hidden states and the state."""

    chunk_size: int

    def act(self, condition: Any, state: np.ndarray,
            should_stop: Any = None) -> np.ndarray | None:
        """Return a ``(chunk_size, action_dim)`` array, or None if ``should_stop()`` turned
        true between two denoising steps (a cancelled inference)."""
        ...
