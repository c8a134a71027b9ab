"""`vita-e eval controller` and `vita-e eval expert` (their output formats are a contract).

Controller: every item of an utterance file is rendered in MuJoCo (the scene, and
for ``acting`` items the arm part-way through, or after, the task), given to the
fine-tuned controller and to two references: a baseline without control-token
fine-tuning - the same frozen MiniLM encoder "prompted" with a handful of exemplars,
answering with the nearest one (the analogue of the paper's base VITA-1.5 row) - and a
text-only ablation, the fine-tuned controller shown a blank image (what the words alone
decide; the baseline never sees the image either). Scored per category, each rate with
its Wilson 95 % interval, and per item.

Expert: closed loop in MuJoCo from the rendered image and the state, beside the
scripted expert on the same scene seeds.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, ValidationError, field_validator, model_validator

from vita_e.errors import InputError
from vita_e.fsm.control_language import parse
from vita_e.fsm.shipped_files import spec_file
from vita_e.intervals import wilson

DEFAULT_UTTERANCES = spec_file("utterances", "test.yaml")
SYSTEMS = ("baseline", "text_only", "finetuned")  # the columns, reference first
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
        return all(names_object(p.speech, m) for m in item.mentions)
    return True


# Words after which an object's name is a noun: "the can", "a red can", "no cups", "two toys".
DETERMINERS = frozenset({
    "the", "a", "an", "this", "that", "these", "those", "my", "your", "its", "our", "their",
    "no", "any", "some", "each", "every", "one", "two", "three", "another"})


def names_object(speech: str, name: str) -> bool:
    """Does ``speech`` name the object ``name`` as a noun: the word (or its plural) one or two
    words after a determiner? "i can see a toy" does not name the can; "i see a red can" does."""
    words = re.findall(r"[a-z0-9']+", speech.lower())
    forms = {name, name + "s", name + "es"}
    return any(w in forms and DETERMINERS.intersection(words[max(0, j - 2):j])
               for j, w in enumerate(words))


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


def evaluate_controller(path: str | Path | None = None, *, checkpoint: str | Path | None = None,
                        seed: int = 0, show_errors: bool = False, progress: bool = False,
                        slips: int | None = None) -> dict[str, Any]:
    """Score the fine-tuned controller, its text-only ablation and the baseline on every item of
    ``path`` (default: the shipped held-out set). Per category: the accuracy of each system
    (``baseline``, ``text_only``, ``finetuned``), its counts and Wilson 95 % interval; and
    ``per_item``, every item with each system's output and verdict. ``slips``: score the copy
    of the set with a typo or recognition slip in one content word of each utterance
    (:mod:`vita_e.slips`, this seed) instead."""
    from vita_e.policy.controller import TorchController
    from vita_e.policy.progress import Progress
    from vita_e.policy.protocols import ControllerInput
    from vita_e.robot.scene import make_scene
    from vita_e.robot.sim import MujocoRobot
    from vita_e.slips import with_slips

    path = DEFAULT_UTTERANCES if path is None else path
    items = load_items(path)
    controller = TorchController.load(checkpoint)
    baseline = NearestExemplarBaseline(controller.text_encoder)
    robot = MujocoRobot(make_scene([], seed))
    hits: dict[str, dict[str, list[bool]]] = {s: {c: [] for c in CATEGORIES} for s in SYSTEMS}
    per_item: list[dict[str, Any]] = []
    bar = Progress(len(items), "eval controller") if progress else None
    try:
        for i, item in enumerate(items):
            image, reference = render_item(robot, item, item_seed(item, i, seed))
            if slips is not None:
                item = item.model_copy(update={"text": with_slips(item.text, slips)})
            blank = np.zeros_like(image)
            outputs = {
                "baseline": baseline.generate(item.text),
                "text_only": controller.generate(ControllerInput(
                    image=blank, text=item.text, task=item.acting,
                    reference=None if reference is None else blank)),
                "finetuned": controller.generate(ControllerInput(
                    image=image, text=item.text, task=item.acting, reference=reference)),
            }
            record: dict[str, Any] = {"index": i, **item.model_dump(exclude_defaults=True)}
            for system, out in outputs.items():
                ok = score(item, out)
                hits[system][item.category].append(ok)
                record[system] = {"output": out, "ok": ok}
            per_item.append(record)
            if bar is not None:
                bar.update(i + 1, right=sum(r["finetuned"]["ok"] for r in per_item))
    finally:
        robot.close()
        if bar is not None:
            bar.close()
    result: dict[str, Any] = {"items": len(items), "file": str(path), "slips": slips}
    for system in SYSTEMS:
        result[system] = {c: _acc(v) for c, v in hits[system].items() if v}
    result["counts"] = {system: {c: [sum(v), len(v)] for c, v in hits[system].items() if v}
                        for system in SYSTEMS}
    result["ci95"] = {system: {c: [round(x, 4) for x in wilson(sum(v), len(v))]
                               for c, v in hits[system].items() if v} for system in SYSTEMS}
    result["wrong_task"] = {system: _wrong_tasks(items, [r[system]["output"] for r in per_item])
                            for system in SYSTEMS}
    result["per_item"] = per_item
    if show_errors:
        import sys

        for r in per_item:
            if not r["finetuned"]["ok"]:
                print(f"item {r['index']} [{r['category']}] {r['text']!r} objects={r['objects']} "
                      f"acting={r.get('acting')} done={r.get('done', False)}: expected {r['expect']}, "
                      f"got {r['finetuned']['output']!r}", file=sys.stderr)
    return result


def wrong_task(item: EvalItem, output: str) -> bool | None:
    """Is ``output`` an [ACT] for another task than ``item`` asks for? None where the item
    asks for no task (only requests count: a task asked for, or one no task can do)."""
    if item.expect != "ACT" and item.category != "cannot_execute":
        return None
    p = parse(output)
    if p.decision != "act":
        return False
    asked = item.instruction if item.expect == "ACT" else None
    return p.instruction is None or " ".join(p.instruction.lower().split()) != asked


def _wrong_tasks(items: Sequence[EvalItem], outputs: Sequence[str]) -> dict[str, Any]:
    """How many requests got an [ACT] for another task: [count, requests] and its interval."""
    verdicts = [v for v in map(wrong_task, items, outputs) if v is not None]
    k, n = sum(verdicts), len(verdicts)
    return {"counts": [k, n], "ci95": [round(x, 4) for x in wilson(k, n)] if n else None}


def _acc(v: list[bool]) -> float:
    return round(sum(v) / len(v), 4)


def format_controller_table(result: dict[str, Any]) -> str:
    """Accuracy per category and system, each with its Wilson 95 % interval and counts."""
    names = {"baseline": "baseline (nearest exemplar)", "text_only": "text only (blank image)",
             "finetuned": "fine-tuned"}
    copy = "" if result.get("slips") is None else f", a slip in each utterance (seed {result['slips']})"
    lines = [f"{result['file']}{copy}: {result['items']} items; accuracy [95 % interval] (right/items)",
             f"{'category':<15}" + "".join(f" {names[s]:>28}" for s in SYSTEMS)]
    for c in CATEGORIES:
        if c not in result["finetuned"]:
            continue
        cells = []
        for s in SYSTEMS:
            k, n = result["counts"][s][c]
            lo, hi = result["ci95"][s][c]
            cells.append(f" {result[s][c]:.3f} [{lo:.2f}, {hi:.2f}] ({k}/{n})".rjust(29))
        lines.append(f"{c:<15}" + "".join(cells))
    if "wrong_task" in result:
        cells = []
        for s in SYSTEMS:
            (k, n), ci = result["wrong_task"][s]["counts"], result["wrong_task"][s]["ci95"]
            cells.append((f" {k / n:.3f} [{ci[0]:.2f}, {ci[1]:.2f}] ({k}/{n})" if n else " -").rjust(29))
        lines.append(f"{'wrong task':<15}" + "".join(cells)
                     + "   (requests given an [ACT] for another task; target 0)")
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
