"""`vita-e eval controller` and `vita-e eval expert` (their output formats are a contract).

Controller: every item of an utterance file is rendered in MuJoCo (the scene, and
for ``acting`` items the arm part-way through, or after, the task), given to the
fine-tuned controller and to a baseline without control-token fine-tuning - the same
frozen MiniLM encoder "prompted" with a handful of exemplars, answering with the
nearest one (the analogue of the paper's base VITA-1.5 row). Scored per category.

Expert: closed loop in MuJoCo from the rendered image and the state, beside the
scripted expert on the same scene seeds.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, ValidationError, field_validator, model_validator

from vita_e.errors import InputError
from vita_e.policy.control_language import parse

CATEGORIES = ("exec_1", "exec_2", "cannot_execute", "emergency_stop", "task_completed",
              "question", "noise")
EXPECT_DECISION = {"RES": "respond", "ACT": "act", "HALT": "halt", "END": "end", "IGN": "ignore"}
EXECUTE_PER_CHUNK = 12  # actions executed from each 16-action chunk before the next inference
# (measured, 30 trials each: 12 beat 8 on both tasks and two seed sets; 4 and 16 did worse;
# see docs/models.md)


class EvalItem(BaseModel):
    """One line of an utterance file."""

    model_config = ConfigDict(extra="forbid")

    category: Literal["exec_1", "exec_2", "cannot_execute", "emergency_stop", "task_completed",
                      "question", "noise"]
    text: str
    objects: list[str]
    acting: str | None = None
    done: bool = False
    expect: Literal["RES", "ACT", "HALT", "END", "IGN", "NOT_END"]
    instruction: str | None = None
    mentions: list[str] = []
    seed: int | None = None

    @field_validator("objects", "mentions")
    @classmethod
    def _known(cls, v: list[str]) -> list[str]:
        from vita_e.robot.scene import CATALOGUE

        bad = [o for o in v if o not in CATALOGUE]
        if bad:
            raise ValueError(f"unknown object(s) {bad}; known: {', '.join(CATALOGUE)}")
        return v

    @model_validator(mode="after")
    def _consistent(self) -> EvalItem:
        from vita_e.robot.tasks import TASKS

        if self.acting is not None:
            if self.acting not in TASKS:
                raise ValueError(f"acting: unknown task {self.acting!r}")
            missing = [o for o in TASKS[self.acting].required_objects if o not in self.objects]
            if missing:
                raise ValueError(f"acting {self.acting!r} needs {missing} in objects")
        elif self.done:
            raise ValueError("done: only meaningful with acting")
        if self.expect == "ACT" and self.instruction not in TASKS:
            raise ValueError(f"instruction: ACT needs one of the tasks, got {self.instruction!r}")
        return self


def load_items(path: str | Path) -> list[EvalItem]:
    path = Path(path)
    if not path.is_file():
        raise InputError(f"--utterances {path}: file not found")
    try:
        raw = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark is not None else ""
        raise InputError(f"{path}{where}: not valid YAML") from None
    if not isinstance(raw, list) or not raw:
        raise InputError(f"{path}: expected a non-empty YAML list of items")
    items = []
    for i, entry in enumerate(raw):
        try:
            items.append(EvalItem.model_validate(entry))
        except ValidationError as exc:
            err = exc.errors()[0]
            msg = str(err["msg"]).removeprefix("Value error, ")
            if not err["loc"]:  # a rule across fields: the message names them
                raise InputError(f"{path}: item {i}: {msg}") from None
            loc = ".".join(str(x) for x in err["loc"])
            raise InputError(f"{path}: item {i}: {loc}: {msg} "
                             f"(value {err.get('input')!r})") from None
    return items


def score(item: EvalItem, output: str) -> bool:
    """Is ``output`` (the full control-language text) right for ``item``?"""
    p = parse(output)
    if item.expect == "NOT_END":
        return p.decision != "end"
    if p.decision != EXPECT_DECISION[item.expect]:
        return False
    if item.expect == "ACT":
        return p.instruction is not None and " ".join(p.instruction.lower().split()) == \
            item.instruction
    if item.expect == "RES":
        words = set("".join(c if c.isalnum() else " " for c in p.speech.lower()).split())
        return all(m in words for m in item.mentions)
    return True


# ---- rendering the item's scene ----------------------------------------------------
def item_seed(item: EvalItem, index: int, seed: int = 0) -> int:
    """The scene seed item ``index`` of a file is rendered with: its own, else from ``seed``."""
    return item.seed if item.seed is not None else seed * 100_003 + index


def render_item(robot, item: EvalItem, seed: int) -> tuple[np.ndarray, np.ndarray | None]:
    """The front image for ``item``: its objects; for ``acting`` items the arm in the task,
    with the reference image the runtime would give (the scene as the task began)."""
    from vita_e.robot.expert import ScriptedExpert
    from vita_e.robot.scene import make_scene
    from vita_e.robot.tasks import get_task

    robot.reset(make_scene(item.objects, seed))
    reference = None
    if item.acting is not None:
        reference = robot.observe(render=True).images["front"].copy()
        task = get_task(item.acting)
        robot.begin_task(task.instruction)
        expert = ScriptedExpert(robot, task)
        monitor = task.monitor()
        rng = np.random.default_rng(seed)
        if item.done:
            for _ in range(600):
                robot.step(expert.act())
                if monitor.update(robot):
                    break
            for _ in range(5):
                robot.step(expert.act())
        else:
            for _ in range(int(rng.integers(0, 45))):
                robot.step(expert.act())
    return robot.observe(render=True).images["front"], reference


# ---- the baseline: nearest exemplar with the same frozen encoder -------------------
EXEMPLARS: tuple[tuple[str, str], ...] = (
    ("pick up the can", "[ACT] okay, i will pick up the can. [INST] pick up the can"),
    ("put the toy in the basket",
     "[ACT] okay, i will put the toy in the basket. [INST] put the toy in the basket"),
    ("pick up the toy", "[ACT] okay, i will pick up the toy. [INST] pick up the toy"),
    ("put the can on the plate",
     "[ACT] okay, i will put the can on the plate. [INST] put the can on the plate"),
    ("pick up the basket", "[RES] sorry, the basket is fixed to the table."),
    ("stop!", "[HALT] stopping now."),
    ("the task is finished", "[END] done, the task is complete."),
    ("what do you see?", "[RES] i can see some objects on the table."),
    ("is there a cup on the table?", "[RES] yes, there is a cup on the table."),
    ("what are you doing?", "[RES] i am working on the task."),
    ("honey, did you feed the cat?", "[IGN]"),
    ("i think it's going to rain", "[IGN]"),
)


class NearestExemplarBaseline:
    """No control-token fine-tuning: the frozen encoder + a few exemplars, nearest wins."""

    def __init__(self, encoder) -> None:
        self.encoder = encoder
        self.keys = self._embed([e[0] for e in EXEMPLARS])

    def _embed(self, texts: Sequence[str]) -> np.ndarray:
        states, mask = self.encoder.encode(list(texts))
        m = mask[..., None].astype(np.float32)
        v = (states.astype(np.float32) * m).sum(1) / np.maximum(m.sum(1), 1.0)
        return v / np.linalg.norm(v, axis=1, keepdims=True)

    def generate(self, text: str) -> str:
        q = self._embed([text])[0]
        return EXEMPLARS[int(np.argmax(self.keys @ q))][1]


def evaluate_controller(path: str | Path, *, checkpoint: str | Path | None = None,
                        seed: int = 0, show_errors: bool = False) -> dict:
    from vita_e.policy.controller import TorchController
    from vita_e.policy.protocols import ControllerInput
    from vita_e.robot.scene import make_scene
    from vita_e.robot.sim import MujocoRobot

    items = load_items(path)
    controller = TorchController.load(checkpoint)
    baseline = NearestExemplarBaseline(controller.text_encoder)
    robot = MujocoRobot(make_scene([], seed))
    hits = {s: {c: [] for c in CATEGORIES} for s in ("baseline", "finetuned")}
    errors = []
    try:
        for i, item in enumerate(items):
            image, reference = render_item(robot, item, item_seed(item, i, seed))
            out = controller.generate(ControllerInput(image=image, text=item.text,
                                                      task=item.acting, reference=reference))
            ok = score(item, out)
            hits["finetuned"][item.category].append(ok)
            hits["baseline"][item.category].append(score(item, baseline.generate(item.text)))
            if not ok:
                errors.append((i, item, out))
    finally:
        robot.close()
    result = {"items": len(items),
              "baseline": {c: _acc(v) for c, v in hits["baseline"].items() if v},
              "finetuned": {c: _acc(v) for c, v in hits["finetuned"].items() if v}}
    if show_errors:
        import sys

        for i, item, out in errors:
            print(f"item {i} [{item.category}] {item.text!r} objects={item.objects} "
                  f"acting={item.acting} done={item.done}: expected {item.expect}, got {out!r}",
                  file=sys.stderr)
    return result


def _acc(v: list[bool]) -> float:
    return round(sum(v) / len(v), 4)


def format_controller_table(result: dict) -> str:
    lines = [f"items: {result['items']}",
             f"{'category':<16} {'baseline':>9} {'fine-tuned':>11}"]
    for c in CATEGORIES:
        if c in result["finetuned"]:
            lines.append(f"{c:<16} {result['baseline'][c]:>9.3f} {result['finetuned'][c]:>11.3f}")
    return "\n".join(lines)


# ---- expert, closed loop -------------------------------------------------------------
def run_policy_episode(robot, task, seed: int, controller, expert,
                       frames: list | None = None, max_seconds: float = 20.0,
                       execute: int = EXECUTE_PER_CHUNK) -> bool:
    """Reset into the seed's scene and let controller + expert do ``task`` from pixels."""
    from vita_e.robot.episode import episode_scene

    robot.reset(episode_scene(task, seed))
    robot.begin_task(task.instruction)
    monitor = task.monitor()
    chunk: np.ndarray | None = None
    used = 0
    for _ in range(int(max_seconds * robot.config.control_hz)):
        if chunk is None or used >= execute:
            obs = robot.observe(render=True)
            image = obs.images["front"]
            if frames is not None:
                frames.append(image)
            chunk = expert.act(controller.condition(image, task.instruction), obs.state)
            used = 0
        robot.step(chunk[used])
        used += 1
        if monitor.update(robot):
            robot.end_task()
            return True
    robot.end_task()
    return False


def evaluate_expert(task_name: str, trials: int, *, seed: int = 100000,
                    controller: str | Path | None = None, expert: str | Path | None = None,
                    video: str | None = None, execute: int = EXECUTE_PER_CHUNK,
                    noise_scale: float = 1.0, scheme: str = "runtime") -> dict:
    """``scheme``: ``runtime`` executes chunks as the runtime does (a new chunk every 3
    ticks, time-aligned, blended over the last 3: :mod:`vita_e.runtime.closed_loop`);
    ``chunks`` executes ``execute`` actions of each chunk, then infers again."""
    from vita_e.policy.action_expert import FlowMatchingExpert
    from vita_e.policy.controller import TorchController
    from vita_e.robot.episode import episode_scene, run_episode
    from vita_e.robot.sim import MujocoRobot
    from vita_e.robot.tasks import get_task

    task = get_task(task_name, "--task")
    if video is not None:
        from vita_e.robot.video import check_video_path

        video = str(check_video_path(video, "--video"))
    ctrl = TorchController.load(controller)
    exp = FlowMatchingExpert.load(expert, seed=seed, noise_scale=noise_scale)
    robot = MujocoRobot(episode_scene(task, seed))
    ours = scripted = 0
    frames: list[np.ndarray] = []
    try:
        for k in range(trials):
            s = seed + k
            scripted += run_episode(robot, task, s).success
            shown = frames if (video and k == 0) else None
            if scheme == "runtime":
                from vita_e.runtime.closed_loop import run_runtime_episode

                ours += run_runtime_episode(robot, task, s, ctrl, exp, frames=shown)
            else:
                ours += run_policy_episode(robot, task, s, ctrl, exp, shown, execute=execute)
    finally:
        robot.close()
    if video:
        from vita_e.robot.video import write_video
        from vita_e.runtime.closed_loop import REPLAN_TICKS

        step = REPLAN_TICKS if scheme == "runtime" else execute
        write_video(video, frames, fps=robot.config.control_hz / step)
    return {"task": task.name, "trials": trials, "success_rate": round(ours / trials, 4),
            "expert_success_rate": round(scripted / trials, 4)}
