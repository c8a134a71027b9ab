"""Scenario files (``spec/scenarios/*.yaml``): a scene, a timeline of user input and
the expectations a trial must meet. Validated by pydantic; a bad file gets one line
naming the file, the field and the value."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from vita_e.errors import InputError

KINDS = ("concurrency", "voice_interruption", "action_switching", "emergency_stop",
         "task_completion", "noise", "estop_input", "recovery", "demo")
Kind = Literal["concurrency", "voice_interruption", "action_switching", "emergency_stop",
               "task_completion", "noise", "estop_input", "recovery", "demo"]
Condition = Literal["idle", "acting", "speaking", "retracting", "thinking"]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Scene(_Strict):
    seed: int = 0
    objects: tuple[str, ...] = ("can", "toy", "basket", "plate")

    @field_validator("objects")
    @classmethod
    def _known(cls, v: tuple[str, ...]) -> tuple[str, ...]:
        from vita_e.robot.scene import CATALOGUE

        for name in v:
            if name not in CATALOGUE:
                raise ValueError(f"unknown object {name!r}; known: {', '.join(CATALOGUE)}")
        if len(set(v)) != len(v):
            raise ValueError("an object is listed twice")
        return v


class Step(_Strict):
    """One timeline entry. It fires once, in order, when its trigger holds after the
    previous entry fired: ``at`` (s from start), ``at_tick``, or ``when`` a condition
    first holds; then after ``delay`` s."""

    label: str | None = None
    at: float | None = Field(default=None, ge=0)
    at_tick: int | None = Field(default=None, ge=0)
    when: Condition | None = None
    delay: float = Field(default=0.0, ge=0)
    say: str | None = None
    estop: bool = False
    estop_reset: bool = False
    fault: str | None = Field(default=None, min_length=1)  # the robot faults, for this reason

    @model_validator(mode="after")
    def _one_action(self) -> Step:
        actions = [self.say is not None, self.estop, self.estop_reset, self.fault is not None]
        if sum(actions) != 1:
            raise ValueError("a timeline step needs exactly one of say, estop, estop_reset, fault")
        if sum(x is not None for x in (self.at, self.at_tick, self.when)) > 1:
            raise ValueError("a timeline step takes at most one of at, at_tick, when")
        return self


class _Exp(_Strict):
    after: str | None = None  # the label of the input it is about


class Answered(_Exp):
    type: Literal["answered"]
    within_s: float = Field(default=1.0, gt=0)


class AnsweredWhileActing(_Exp):
    type: Literal["answered_while_acting"]
    within_s: float = Field(default=1.0, gt=0)
    min_progress: float = Field(default=0.9, ge=0, le=1)  # share of ticks the robot moved


class Halted(_Exp):
    type: Literal["halted"]
    within_ticks: int = Field(default=2, ge=1)
    stopped_within_s: float = Field(default=1.0, gt=0)


class SpeechCut(_Exp):
    type: Literal["speech_cut"]
    within_ticks: int = Field(default=2, ge=1)


class Switched(_Exp):
    type: Literal["switched"]
    task: str
    within_s: float = Field(default=10.0, gt=0)


class TaskCompleted(_Exp):
    type: Literal["task_completed"]
    task: str
    end_spoken: bool = True
    within_s: float = Field(default=25.0, gt=0)


class Ignored(_Exp):
    type: Literal["ignored"]


class EstopStopped(_Exp):
    type: Literal["estop_stopped"]
    within_ticks: int = Field(default=1, ge=1)


Expectation = Annotated[Answered | AnsweredWhileActing | Halted | SpeechCut | Switched
                        | TaskCompleted | Ignored | EstopStopped, Field(discriminator="type")]


class Scenario(_Strict):
    name: str
    kind: Kind
    description: str = ""
    scene: Scene = Scene()
    max_seconds: float = Field(default=30.0, gt=0, le=600)
    settle_seconds: float = Field(default=1.0, ge=0)  # run on this long once all is idle
    timeline: tuple[Step, ...]
    expect: tuple[Expectation, ...]

    @model_validator(mode="after")
    def _labels(self) -> Scenario:
        from vita_e.robot.tasks import get_task

        labels = [s.label for s in self.timeline if s.label]
        if len(set(labels)) != len(labels):
            raise ValueError("timeline labels must be unique")
        for e in self.expect:
            if e.after is not None and e.after not in labels:
                raise ValueError(f"expectation {e.type}: after {e.after!r} is not a timeline label")
            task = getattr(e, "task", None)
            if task is not None:
                try:
                    get_task(task, "task")
                except InputError as exc:
                    raise ValueError(str(exc)) from None
        if not self.timeline:
            raise ValueError("timeline is empty")
        return self


def load_scenario(path: str | Path) -> Scenario:
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{p}: scenario file not found")
    try:
        raw = yaml.safe_load(p.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark is not None else ""
        raise InputError(f"{p}{where}: not valid YAML") from None
    if not isinstance(raw, dict):
        raise InputError(f"{p}: a scenario is a YAML mapping (name, kind, scene, timeline, expect)")
    try:
        return Scenario.model_validate(raw)
    except ValidationError as exc:
        err = exc.errors()[0]
        msg = str(err["msg"]).removeprefix("Value error, ")
        loc = ".".join(str(x) for x in err["loc"] if not str(x).startswith(("function-", "tagged")))
        value = err.get("input")
        shown = f" (value {value!r})" if not isinstance(value, dict | list) else ""
        raise InputError(f"{p}: {loc or 'scenario'}: {msg}{shown}") from None


__all__ = ["Scenario", "Step", "Scene", "Expectation", "load_scenario", "KINDS"]
