"""VITA-E as a plain policy, for openpi clients: one observation in, one chunk out.

No interaction core here: the prompt is the task. A prompt that is a task's
instruction is used as it is; any other prompt is put to the controller once
(cached), and used if it answers ``[ACT] ... [INST] <instruction>``. The expert then
plans from the image and the state, as the acting model's loop does.
"""

from __future__ import annotations

import sys
import threading
from dataclasses import dataclass

import numpy as np

from vita_e.fsm.control_language import parse
from vita_e.policy.protocols import ControllerInput
from vita_e.robot.tasks import TASKS
from vita_e.runtime import ModelInstance


class PolicyError(ValueError):
    """A request the policy cannot serve (the reply says why)."""


@dataclass(frozen=True)
class PolicyShape:
    image_shape: tuple[int, int, int]
    state_dim: int
    action_dim: int
    chunk_size: int


class PlainPolicy:
    """One model instance of its own, one request at a time (the lock)."""

    def __init__(self, instance: ModelInstance, shape: PolicyShape, threads: int = 1) -> None:
        self.instance = instance
        self.shape = shape
        self.threads = threads
        self._lock = threading.Lock()
        self._instructions: dict[str, str] = {}

    def _instruction(self, prompt: str, image: np.ndarray) -> str:
        key = " ".join(prompt.lower().split())
        if key in TASKS:
            return key
        if key not in self._instructions:
            text = "".join(self.instance.controller.stream(ControllerInput(image, prompt, None)))
            out = parse(text)
            if out.decision != "act" or not out.instruction:
                raise PolicyError(f"prompt {prompt!r} is not a task the robot can do: the "
                                  f"controller answered {text.strip()[:120]!r}")
            if len(self._instructions) >= 256:  # bounded: drop the oldest prompt
                del self._instructions[next(iter(self._instructions))]
            self._instructions[key] = out.instruction
        return self._instructions[key]

    def infer(self, image: np.ndarray, state: np.ndarray, prompt: str) -> dict[str, np.ndarray]:
        s = self.shape
        if image.dtype != np.uint8 or tuple(image.shape) != s.image_shape:
            raise PolicyError(f"observation/image must be uint8 of shape {list(s.image_shape)}, "
                              f"got {image.dtype} {list(image.shape)}")
        if state.ndim != 1 or state.shape[0] != s.state_dim or state.dtype.kind != "f":
            raise PolicyError(f"observation/state must be float of shape [{s.state_dim}], "
                              f"got {state.dtype} {list(state.shape)}")
        if not np.all(np.isfinite(state)):
            raise PolicyError("observation/state has NaN or inf")
        with self._lock:
            torch = sys.modules.get("torch")
            if torch is not None and self.threads:
                # per calling thread: a pool thread left at the default (all cores) runs
                # this small model ~3x slower on 2 cores (measured; the runtime's workers
                # pin theirs in the controller's stream)
                torch.set_num_threads(self.threads)
            instruction = self._instruction(prompt, image)
            cond = self.instance.controller.condition(image, instruction)
            actions = self.instance.expert.act(cond, state.astype(np.float32))
        assert actions is not None
        return {"actions": np.asarray(actions, np.float32)}


__all__ = ["PlainPolicy", "PolicyShape", "PolicyError"]
