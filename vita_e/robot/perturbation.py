"""DART-style noise injection for demonstrations: the robot is pushed off the expert's path,
the recorded label stays the expert's clean action.

A behaviour-cloned policy never sees a scripted expert make a mistake, so a near miss in
closed loop is out of distribution (Laskey et al., "DART", 2017). Executing ``action +
offset`` with a smooth random joint offset, while recording ``action``, gives states off
the nominal path labelled with the way back to it: the expert's joint targets are absolute,
so ``label - state`` points home. The offset fades out while the gripper approaches its
grasp or release pose and is zero while the gripper closes or opens, so the grasp itself
happens where the expert planned it and the episode still succeeds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# per expert phase: ("hold", g) keeps gain g; ("fade", g) ramps from g to 0 over the segment
PHASE_GAIN: dict[str, tuple[str, float]] = {
    "approach": ("hold", 1.0),
    "descend": ("fade", 1.0),
    "close": ("hold", 0.0),
    "lift": ("hold", 0.5),
    "hold": ("hold", 0.0),
    "carry": ("hold", 1.0),
    "lower": ("fade", 1.0),
    "release": ("hold", 0.0),
    "retreat": ("hold", 0.0),
    "wait": ("hold", 0.0),
    "done": ("hold", 0.0),
}
ARM_JOINTS = 7  # the gripper (last action dimension) is never perturbed


@dataclass(frozen=True)
class PerturbationConfig:
    """``scale``: the offset's standard deviation per arm joint (rad); ``tau``: its
    correlation time (s)."""

    scale: float
    tau: float = 0.5

    def __post_init__(self) -> None:
        if not (math.isfinite(self.scale) and self.scale >= 0):
            raise ValueError(f"perturbation scale must be a finite number >= 0, got {self.scale}")
        if not (math.isfinite(self.tau) and self.tau > 0):
            raise ValueError(f"perturbation tau must be a finite number > 0, got {self.tau}")


def phase_gain(phase: str, progress: float) -> float:
    """How much of the offset applies in ``phase`` at ``progress`` (0..1) of its segment."""
    mode, gain = PHASE_GAIN.get(phase, ("hold", 0.0))
    if mode == "fade":
        return gain * max(0.0, 1.0 - progress)
    return gain


class JointPerturbation:
    """An Ornstein-Uhlenbeck offset on the arm joints, seeded per episode."""

    def __init__(self, config: PerturbationConfig, seed: int, control_period: float) -> None:
        self.config = config
        self._rng = np.random.default_rng(seed)
        self._a = math.exp(-control_period / config.tau)
        self._offset = self._rng.normal(0.0, config.scale, ARM_JOINTS)

    def offset(self) -> np.ndarray:
        """Advance one tick and return the current offset (7 values)."""
        c = self.config
        self._offset = (self._a * self._offset
                        + c.scale * math.sqrt(1 - self._a**2)
                        * self._rng.normal(0.0, 1.0, ARM_JOINTS))
        return self._offset

    def apply(self, action: np.ndarray, phase: str, progress: float) -> np.ndarray:
        """The action to execute this tick: ``action`` plus the gained offset on the arm."""
        out = np.array(action, dtype=np.float64, copy=True)
        out[:ARM_JOINTS] += phase_gain(phase, progress) * self.offset()
        return out
