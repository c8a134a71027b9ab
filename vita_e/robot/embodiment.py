"""The embodiment as data: what the runtime may assume about an arm.

The runtime and the action expert only ever see an :class:`EmbodimentSpec`
(degrees of freedom, action layout, limits, home pose). Adding a second arm
means adding one more spec (in code or from a JSON/YAML file) and a model
builder for the simulator; nothing that consumes the spec changes.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from vita_e.errors import InputError


@dataclass(frozen=True)
class EmbodimentSpec:
    """Immutable description of one arm (+ gripper) as the runtime sees it.

    Action layout: ``[joint position targets (rad) ..., gripper]`` where the
    gripper entry is normalised to ``[0, 1]`` (0 = open, 1 = closed).
    State layout: ``[joint positions (rad) ..., gripper opening (m)]``.
    """

    name: str
    model: str  # key of the simulator model builder (vita_e.robot.assets)
    joint_names: tuple[str, ...]
    position_lower: tuple[float, ...]
    position_upper: tuple[float, ...]
    velocity_limit: tuple[float, ...]  # rad/s
    acceleration_limit: tuple[float, ...]  # rad/s^2
    home: tuple[float, ...]
    gripper_max_opening: float  # m, fully open
    stopped_velocity_threshold: float = 0.02  # rad/s; is_stopped() uses this

    @property
    def dof(self) -> int:
        """Number of arm joints (the gripper is one extra action entry)."""
        return len(self.joint_names)

    @property
    def action_dim(self) -> int:
        return self.dof + 1

    @property
    def state_dim(self) -> int:
        return self.dof + 1

    @property
    def action_names(self) -> tuple[str, ...]:
        return (*self.joint_names, "gripper")

    def arrays(self) -> dict[str, np.ndarray]:
        """Limits as float64 arrays, for vectorised checks."""
        return {
            "lower": np.asarray(self.position_lower, dtype=np.float64),
            "upper": np.asarray(self.position_upper, dtype=np.float64),
            "vmax": np.asarray(self.velocity_limit, dtype=np.float64),
            "amax": np.asarray(self.acceleration_limit, dtype=np.float64),
            "home": np.asarray(self.home, dtype=np.float64),
        }


class EmbodimentFile(BaseModel):
    """Schema of an embodiment file (JSON or YAML); validated, then frozen."""

    model_config = ConfigDict(extra="forbid")

    name: str = Field(min_length=1)
    model: str = Field(min_length=1)
    joint_names: list[str] = Field(min_length=1)
    position_lower: list[float]
    position_upper: list[float]
    velocity_limit: list[float]
    acceleration_limit: list[float]
    home: list[float]
    gripper_max_opening: float = Field(gt=0)
    stopped_velocity_threshold: float = Field(default=0.02, gt=0)

    @model_validator(mode="after")
    def _consistent(self) -> EmbodimentFile:
        n = len(self.joint_names)
        for field in ("position_lower", "position_upper", "velocity_limit",
                      "acceleration_limit", "home"):
            if len(getattr(self, field)) != n:
                raise ValueError(f"{field} has {len(getattr(self, field))} entries, "
                                 f"joint_names has {n}")
        for i, (lo, hi, h) in enumerate(zip(self.position_lower, self.position_upper,
                                            self.home, strict=True)):
            if not lo < hi:
                raise ValueError(f"joint {self.joint_names[i]}: lower {lo} >= upper {hi}")
            if not lo <= h <= hi:
                raise ValueError(f"joint {self.joint_names[i]}: home {h} outside [{lo}, {hi}]")
        if min(self.velocity_limit) <= 0 or min(self.acceleration_limit) <= 0:
            raise ValueError("velocity and acceleration limits must be > 0")
        return self

    def freeze(self) -> EmbodimentSpec:
        return EmbodimentSpec(
            name=self.name,
            model=self.model,
            joint_names=tuple(self.joint_names),
            position_lower=tuple(self.position_lower),
            position_upper=tuple(self.position_upper),
            velocity_limit=tuple(self.velocity_limit),
            acceleration_limit=tuple(self.acceleration_limit),
            home=tuple(self.home),
            gripper_max_opening=self.gripper_max_opening,
            stopped_velocity_threshold=self.stopped_velocity_threshold,
        )


# Franka Emika Panda. Velocity and acceleration limits are Franka's published
# joint limits; position limits are those of the packaged model (its joint 6
# frame is offset from Franka's convention); home holds the hand pointing down
# above the table.
PANDA_DATA: Mapping[str, Any] = {
    "name": "franka_panda",
    "model": "gymnasium_robotics.kitchen_franka",
    "joint_names": [f"joint{i}" for i in range(1, 8)],
    "position_lower": [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -1.6573, -2.8973],
    "position_upper": [2.8973, 1.7628, 2.8973, -0.4000, 2.8973, 2.1127, 2.8973],
    "velocity_limit": [2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100],
    "acceleration_limit": [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0],
    "home": [0.0, -0.785, 0.0, -2.356, 0.0, 0.0, 0.0],
    "gripper_max_opening": 0.08,
    "stopped_velocity_threshold": 0.02,
}

PANDA: EmbodimentSpec = EmbodimentFile.model_validate(PANDA_DATA).freeze()

EMBODIMENTS: dict[str, EmbodimentSpec] = {PANDA.name: PANDA}


def load_embodiment(path: str | Path) -> EmbodimentSpec:
    """Read and validate an embodiment file (``.json``, ``.yaml`` or ``.yml``)."""
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as exc:
        raise InputError(f"embodiment file {p}: cannot read ({exc.strerror})") from exc
    try:
        raw = json.loads(text) if p.suffix == ".json" else yaml.safe_load(text)
    except (json.JSONDecodeError, yaml.YAMLError) as exc:
        raise InputError(f"embodiment file {p}: not valid {p.suffix.lstrip('.') or 'YAML'}: {exc}") from exc
    try:
        return EmbodimentFile.model_validate(raw).freeze()
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(x) for x in first["loc"]) or "(top level)"
        raise InputError(f"embodiment file {p}: field {where}: {first['msg']}") from exc


def get_embodiment(name: str) -> EmbodimentSpec:
    """Look up a built-in embodiment by name."""
    try:
        return EMBODIMENTS[name]
    except KeyError:
        raise InputError(f"unknown embodiment {name!r}; known: {', '.join(sorted(EMBODIMENTS))}") from None
