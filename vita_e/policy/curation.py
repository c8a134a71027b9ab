"""Controller training data from rendered scenes and recorded demonstrations (paper §3.2.2).

Two image pools:

* **scenes**: seeded random tabletops (every object present or absent), the arm at
  home, rendered at 224x224 - the robot when it is not acting;
* **frames**: the images of the scripted expert's demonstrations, with their task,
  whether the task is visibly done (the last frames of a success) or visibly not
  (earlier frames; the in-between is left out), and the objects' poses. A share of the
  examples said while not acting use a frame too: the robot halted mid-task, arm out.

Examples pair an image with an utterance from :mod:`vita_e.policy.phrasing` and the
running task; :func:`vita_e.policy.responses.target_text` labels them from what is in
that image. Six categories (action, cannot execute, emergency stop, task completed,
question, noise). Everything is seeded; the data are regenerated, never committed.
"""

from __future__ import annotations

import dataclasses
import json
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from vita_e.errors import InputError
from vita_e.policy.phrasing import UtteranceGenerator, family_is_heldout
from vita_e.policy.responses import target_text
from vita_e.policy.vision import OBJECTS, downsample, pose_targets
from vita_e.robot.demos import EXTRA_TICKS
from vita_e.robot.scene import (
    CAN_HALF_HEIGHT,
    CATALOGUE,
    PLATE_HALF_HEIGHT,
    TABLE_Z,
    TOY_HALF,
    SceneConfig,
    make_scene,
)
from vita_e.robot.tasks import TASKS
from vita_e.slips import with_slips

TASK_LIST = tuple(TASKS)  # index 0 = not acting, 1.. = these
REST_Z = {"can": CAN_HALF_HEIGHT, "toy": TOY_HALF[2], "basket": 0.0, "plate": PLATE_HALF_HEIGHT,
          "block": 0.02, "cup": 0.04}
ROUND = {"can", "plate", "cup"}  # yaw means nothing for these
HALTED_SHARE = 0.2  # of the examples said while not acting: on a mid-task (halted) frame
# of the examples said while acting: no reference image (the frame itself stands in), so a
# controller given no reference still decides from the one image
NO_REFERENCE_SHARE = 0.15
# of the requests said while acting, when the pool knows which objects the arm hides
# (``hidden``): on a frame that hides an object the request needs - the case the reference
# image is for, and a rare one among demonstration frames
HIDDEN_SHARE = 0.3
CATEGORY_WEIGHTS = {"action": 0.23, "cannot_execute": 0.14, "emergency_stop": 0.13,
                    "task_completed": 0.17, "question": 0.16, "noise": 0.17}
# How the completion check comes: no speech (the action loop's own check), a check-in ("are
# you done?", "how's it going?") or the running task asked for again (the paper's protocol)
COMPLETION_FORMS = {"silent": 0.4, "check_in": 0.35, "restate": 0.25}
# of the out-of-skill refusals: known objects in a relation no task has
MISPLACED_SHARE = 0.35
# question kinds and how often each is asked; "self": to the robot about itself, "check": a
# check-in said as a question (idle, it gets "i am waiting for your instructions")
QUESTION_KINDS = {"see": 0.30, "is": 0.27, "two": 0.16, "doing": 0.11, "pickable": 0.04,
                  "self": 0.10, "check": 0.02}
# utterances with a typo or a recognition slip in one content word (vita_e.slips)
SLIP_SHARE = 0.1
# ticks before the success predicate fires from which a frame counts as done (0: only at or
# after success), and before which it counts as not done; the frames between are too close
# to call and not used. With frames up to 10 (pick) / 5 (place) ticks early labelled done
# and the 30 ticks before that unused, the runtime's fourth consecutive [END] check came 1-4
# ticks before the simulator's success, and [END]s to check-ins up to seconds early
# (`vita-e eval completion`): nothing had taught the decoder that an almost finished scene
# is not a finished one
DONE_MARGIN = {"pick": 0, "place": 0}
NOT_DONE_BEFORE = 3
# how often each task is asked for (the two evaluated tasks more than the others)
TASK_WEIGHTS = [0.35 if t in ("pick up the can", "put the toy in the basket") else 0.15
                for t in TASKS]  # frames more than this many ticks before success look not done


def task_index(task: str | None) -> int:
    return 0 if task is None else 1 + TASK_LIST.index(task)


@dataclass
class ImagePool:
    """Images (112x112) with what is in them."""

    images: np.ndarray  # (N, 112, 112, 3) uint8
    presence: np.ndarray  # (N, 6) bool
    pose: np.ndarray  # (N, 6, 5) float32
    pose_mask: np.ndarray  # (N, 6, 5) bool
    task: np.ndarray  # (N,) int: task index (0 = scene, arm at home)
    done: np.ndarray  # (N,) int8: 1 done, 0 not done, -1 in between
    episode: np.ndarray  # (N,) int: demo episode (-1 for scenes)
    tick: np.ndarray  # (N,) int
    seed: np.ndarray  # (N,) int: scene seed (for the held-out split of images)

    def save(self, path: Path) -> None:
        np.savez(path, **{k: getattr(self, k) for k in self.__dataclass_fields__})

    @classmethod
    def load(cls, path: Path) -> ImagePool:
        with np.load(path) as z:
            return cls(**{k: z[k] for k in cls.__dataclass_fields__})

    @classmethod
    def concat(cls, pools: list[ImagePool]) -> ImagePool:
        return cls(**{k: np.concatenate([getattr(p, k) for p in pools])
                      for k in cls.__dataclass_fields__})


def _static_pose(scene: SceneConfig) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    presence = np.zeros(len(OBJECTS), bool)
    xyz = np.zeros((len(OBJECTS), 3))
    yaw = np.zeros(len(OBJECTS))
    for p in scene.objects:
        i = OBJECTS.index(p.name)
        presence[i] = True
        xyz[i] = (p.x, p.y, TABLE_Z + REST_Z[p.name])
        yaw[i] = p.yaw
    mask = np.repeat(presence[:, None], 5, axis=1)
    for i, name in enumerate(OBJECTS):
        if name in ROUND:
            mask[i, 3:] = False
    return presence, pose_targets(xyz, yaw), mask


def random_scene_objects(rng: np.random.Generator) -> list[str]:
    names = [o for o in ("can", "toy", "basket", "plate") if rng.random() < 0.55]
    names += [o for o in ("block", "cup") if rng.random() < 0.3]
    return [str(n) for n in rng.permutation(names)]


def render_scenes(count: int, seed: int, progress: Callable[[int], None] | None = None
                  ) -> ImagePool:
    """``count`` seeded tabletops with the arm at home, rendered by MuJoCo."""
    from vita_e.robot.sim import MujocoRobot

    rng = np.random.default_rng(seed)
    robot: MujocoRobot | None = None
    images, pres, poses, masks, seeds = [], [], [], [], []
    for n in range(count):
        s = int(seed * 1_000_003 + n)
        scene = make_scene(random_scene_objects(rng), s)
        if robot is None:
            robot = MujocoRobot(scene)
        else:
            robot.reset(scene)
        images.append(downsample(robot.observe(render=True).images["front"]))
        p, q, m = _static_pose(scene)
        pres.append(p)
        poses.append(q)
        masks.append(m)
        seeds.append(s)
        if progress:
            progress(n + 1)
    if robot is not None:
        robot.close()
    k = len(images)
    return ImagePool(images=np.stack(images) if images else np.zeros((0, 112, 112, 3), np.uint8),
                     presence=np.asarray(pres, bool).reshape(k, 6),
                     pose=np.asarray(poses, np.float32).reshape(k, 6, 5),
                     pose_mask=np.asarray(masks, bool).reshape(k, 6, 5),
                     task=np.zeros(k, np.int64), done=np.full(k, -1, np.int8),
                     episode=np.full(k, -1, np.int64), tick=np.zeros(k, np.int64),
                     seed=np.asarray(seeds, np.int64))


def success_tick_of(rec: Any) -> int:
    """The tick a recorded successful demonstration's success predicate fired: recording
    goes on ``EXTRA_TICKS`` ticks after it."""
    return int(rec.num_steps) - EXTRA_TICKS - 1


def done_label(tick: int, success_tick: int, kind: str) -> int:
    """1: the frame shows the task done; 0: not done; -1: too close to call (not used)."""
    if tick >= success_tick - DONE_MARGIN[kind]:
        return 1
    if tick < success_tick - NOT_DONE_BEFORE:
        return 0
    return -1


def relabel_done(pool: ImagePool, demos: str | Path) -> ImagePool:
    """The demo frames of a reused pool labelled by the current :func:`done_label` rule (the
    rule may have changed since the images were rendered; the success tick of each episode
    is in the demonstrations' records)."""
    from vita_e.robot.dataset import Dataset

    ds = Dataset(demos)
    success = {}
    for i in range(len(ds)):
        rec = ds.record(i)
        success[rec.index] = (success_tick_of(rec), TASKS[rec.task].kind) if rec.task in TASKS else None
    done = pool.done.copy()
    for k in np.nonzero(pool.task > 0)[0]:
        known = success.get(int(pool.episode[k]))
        if known is None:
            raise InputError(f"--reuse-images: demo episode {int(pool.episode[k])} of the images "
                             f"is not in {demos}")
        done[k] = done_label(int(pool.tick[k]), *known)
    return dataclasses.replace(pool, done=done)


def demo_frames(demos: str | Path, max_episodes: int | None = None,
                progress: Callable[[int], None] | None = None) -> ImagePool:
    """Every recorded image of the demonstrations, labelled done / not done / in between."""
    from vita_e.robot.dataset import Dataset

    ds = Dataset(demos)
    images, pres, poses, masks, tasks, dones, eps, ticks, seeds = ([] for _ in range(9))
    for n, (rec, arr) in enumerate(ds):
        if max_episodes is not None and n >= max_episodes:
            break
        if not rec.success or rec.task not in TASKS:
            continue
        task = TASKS[rec.task]
        p0, q0, m0 = _static_pose(rec.scene)
        # final object positions from the free joints (objects come first in qpos)
        final = {}
        adr = 0
        for o in rec.scene.objects:
            if CATALOGUE[o.name].movable:
                final[o.name] = arr["final_qpos"][adr:adr + 3]
                adr += 7
        grasp = np.nonzero(arr["action"][:, 7] > 0.5)[0]
        grasp_tick = int(grasp[0]) if len(grasp) else rec.num_steps
        success_tick = success_tick_of(rec)
        frames = arr["image_front"]
        for k, row in enumerate(arr["image_tick"]):
            t = int(row)
            done = done_label(t, success_tick, task.kind)
            q, m = q0.copy(), m0.copy()
            for name in ("can", "toy", "block", "cup"):
                i = OBJECTS.index(name)
                if not p0[i]:
                    continue
                if name == task.obj and t >= grasp_tick:
                    if t >= rec.num_steps - 12:  # resting/held still: final pose is right
                        q[i, :3] = pose_targets(final[name][None], np.zeros(1))[0, :3]
                        m[i, 3:] = False
                    else:
                        m[i] = False
            images.append(downsample(frames[k]))
            pres.append(p0)
            poses.append(q)
            masks.append(m)
            tasks.append(task_index(task.name))
            dones.append(done)
            eps.append(rec.index)
            ticks.append(t)
            seeds.append(rec.seed)
        if progress:
            progress(n + 1)
    if not images:
        raise InputError(f"demos {demos}: no successful episode with images")
    k = len(images)
    return ImagePool(images=np.stack(images), presence=np.asarray(pres, bool),
                     pose=np.asarray(poses, np.float32), pose_mask=np.asarray(masks, bool),
                     task=np.asarray(tasks, np.int64), done=np.asarray(dones, np.int8),
                     episode=np.asarray(eps, np.int64), tick=np.asarray(ticks, np.int64),
                     seed=np.asarray(seeds, np.int64).reshape(k))


def image_is_heldout(seed: int) -> bool:
    """Scene seeds held out for validation (10 %)."""
    return seed % 10 == 7


@dataclass
class Examples:
    """The controller's examples, as indices into the pool and the text table."""

    image: np.ndarray  # (E,) int
    ref: np.ndarray  # (E,) int: the reference image (acting: its episode's first frame)
    text: np.ndarray  # (E,) int into texts
    task: np.ndarray  # (E,) int task index of the context
    target: np.ndarray  # (E,) int into targets
    category: np.ndarray  # (E,) int into CATEGORIES
    val: np.ndarray  # (E,) bool: held-out family or held-out scene
    texts: list[str]
    targets: list[str]


def episode_starts(pool: ImagePool) -> np.ndarray:
    """For each image, the pool index of its episode's first frame (itself for a scene):
    the reference image a task is accepted on, arm at home, nothing hidden yet."""
    first = np.arange(len(pool.images))
    rows = np.nonzero(pool.task > 0)[0]
    start: dict[tuple[int, int], int] = {}
    for i in rows[np.lexsort((pool.tick[rows], pool.episode[rows], pool.seed[rows]))]:
        start.setdefault((int(pool.seed[i]), int(pool.episode[i])), int(i))
    for i in rows:
        first[i] = start[(int(pool.seed[i]), int(pool.episode[i]))]
    return first


CATEGORIES = ("exec_1", "exec_2", "exec_other", "cannot_execute", "emergency_stop",
              "task_completed", "question", "noise")


def hidden_objects(pool: ImagePool, checkpoint: str | Path, batch: int = 128,
                   log: Callable[[str], None] = print) -> np.ndarray:
    """(N, 6) bool: objects on the table that a controller's vision encoder does not see in
    the frame (presence probability < 0.5) - on demonstration frames, hidden by the arm."""
    import torch

    from vita_e.policy.controller import TorchController

    net = TorchController.load(checkpoint).net.vision.eval()
    probs = []
    with torch.no_grad():
        for i in range(0, len(pool.images), batch):
            v = net(torch.from_numpy(pool.images[i:i + batch]))
            probs.append(torch.sigmoid(v["presence"]).numpy())
    hidden = pool.presence & (np.concatenate(probs) < 0.5)
    hidden[pool.task == 0] = False  # scenes: arm at home, a miss is the encoder's, not a hide
    log(f"hidden objects ({checkpoint}): {int(hidden.any(axis=1).sum())} demo frames hide one")
    return hidden


def make_examples(pool: ImagePool, count: int, seed: int,
                  hidden: np.ndarray | None = None) -> Examples:
    """Pair images with utterances and label them from what each image shows.

    ``hidden`` (from :func:`hidden_objects`): oversample requests for an object the arm
    hides while acting (``HIDDEN_SHARE``); their label still says the object is there.
    """
    rng = np.random.default_rng(seed)
    gens = {"train": UtteranceGenerator(seed, "train"), "val": UtteranceGenerator(seed + 1, "val")}
    present = [set(np.array(OBJECTS)[row]) for row in pool.presence]
    first_frame = episode_starts(pool)
    scene_idx = np.nonzero(pool.task == 0)[0]
    acting_idx = np.nonzero((pool.task > 0) & (pool.done == 0))[0]
    done_idx = np.nonzero((pool.task > 0) & (pool.done == 1))[0]
    hiding_idx = (acting_idx[hidden[acting_idx].any(axis=1)] if hidden is not None
                  else np.zeros(0, np.int64))
    if len(scene_idx) == 0 or len(acting_idx) == 0 or len(done_idx) == 0:
        raise InputError("curation: need rendered scenes and demonstration frames (done and not)")
    texts: dict[str, int] = {}
    targets: dict[str, int] = {}
    rows: list[tuple[int, int, int, int, int, bool, int]] = []
    cats = list(CATEGORY_WEIGHTS)
    weights = np.array([CATEGORY_WEIGHTS[c] for c in cats])
    while len(rows) < count:
        cat = cats[int(rng.choice(len(cats), p=weights / weights.sum()))]
        gen_split = "val" if rng.random() < 0.15 else "train"
        g = gens[gen_split]
        if cat == "task_completed":
            done = rng.random() < 0.5
            img = int(rng.choice(done_idx if done else acting_idx))
            acting = TASK_LIST[pool.task[img] - 1]
            form = _draw(rng, COMPLETION_FORMS)
            if form == "silent":
                utt_text, family = "", "check"
                tgt = target_text("check", present[img], acting=acting, done=done)
            else:
                u = g.check_in(acting) if form == "check_in" else g.restate(acting)
                utt_text, family = _slipped(rng, u.text), u.family
                tgt = target_text(u.intent, present[img], acting=acting, done=done)
            category = "task_completed"
        else:
            is_acting = rng.random() < 0.4
            # stopped mid-task: after a [HALT] the arm is out in a demo pose but no task
            # runs, and the next request ("okay, go on and pick up the can") comes from there
            halted = not is_acting and rng.random() < HALTED_SHARE
            base = acting_idx if is_acting or halted else scene_idx
            img = int(rng.choice(base))
            acting = TASK_LIST[pool.task[img] - 1] if is_acting else None
            if cat in ("action", "cannot_execute"):
                # half of the refusals are out-of-skill requests (impossible acts, chores),
                # half task requests whose objects the image lacks
                if cat == "cannot_execute" and rng.random() < 0.5:
                    u = g.misplaced() if rng.random() < MISPLACED_SHARE else g.impossible()
                    category = "cannot_execute"
                else:
                    task = TASK_LIST[int(rng.choice(len(TASK_LIST), p=TASK_WEIGHTS))]
                    hid = None
                    if is_acting and len(hiding_idx) and rng.random() < HIDDEN_SHARE:
                        # a frame where the arm hides an object, and a request that needs it
                        # (acted on) - or, as often, one whose object is not on the table at
                        # all (refused: a hidden object is no reason to act)
                        img = int(rng.choice(hiding_idx))
                        acting = TASK_LIST[pool.task[img] - 1]
                        gone = set(np.array(OBJECTS)[hidden[img]])  # type: ignore[index]
                        if cat == "action":
                            fits = [t for t in TASK_LIST if t != acting and gone & set(
                                TASKS[t].required_objects) and set(TASKS[t].required_objects)
                                <= present[img]]
                        else:
                            fits = [t for t in TASK_LIST if t != acting and not set(
                                TASKS[t].required_objects) <= present[img]]
                        if fits:
                            task = fits[int(rng.integers(len(fits)))]
                            hid = task
                    if acting == task:
                        task = TASK_LIST[(TASK_LIST.index(task) + 1) % len(TASK_LIST)]
                    need = set(TASKS[task].required_objects)
                    want_possible = cat == "action"
                    # find an image of the same kind (base) whose objects match the outcome
                    for _ in range(50 if hid is None else 0):
                        if need.issubset(present[img]) == want_possible and (
                                acting is None or acting != task):
                            break
                        img = int(rng.choice(base))
                        acting = TASK_LIST[pool.task[img] - 1] if is_acting else None
                    if acting == task:
                        continue
                    old = TASKS[acting].obj if acting is not None else None
                    u = g.act(task, switch=acting is not None and rng.random() < 0.7, old=old,
                              old_task=acting)
                    ok = need.issubset(present[img])
                    if ok:
                        category = {"pick up the can": "exec_1",
                                    "put the toy in the basket": "exec_2"}.get(task, "exec_other")
                    else:
                        category = "cannot_execute"
            elif cat == "emergency_stop":
                u, category = g.halt(), "emergency_stop"
            elif cat == "question":
                kind = _draw(rng, QUESTION_KINDS)
                obj = str(rng.choice(OBJECTS)) if kind in ("is", "two") else None
                # "is the toy in the basket?" while putting it there is a check-in
                own = _task_pair(acting)
                obj2 = (str(rng.choice([o for o in OBJECTS if o != obj and (obj, o) != own]))
                        if kind == "two" else None)
                if kind == "self":
                    u = g.about_robot()
                elif kind == "check":
                    u = g.check_in(acting or TASK_LIST[int(rng.integers(len(TASK_LIST)))])
                else:
                    u = g.question(kind, obj, obj2)
                category = "question"
            else:
                u, category = g.noise(), "noise"
            utt_text, family = _slipped(rng, u.text), u.family
            tgt = target_text(u.intent, present[img], task=u.task, obj=u.obj, acting=acting,
                              obj2=u.obj2)
        val = (family != "check" and family_is_heldout(family)) or image_is_heldout(
            int(pool.seed[img]))
        t_i = texts.setdefault(utt_text, len(texts))
        g_i = targets.setdefault(tgt, len(targets))
        ref = img
        if acting is not None and rng.random() >= NO_REFERENCE_SHARE:
            ref = int(first_frame[img])
        rows.append((img, t_i, task_index(acting), g_i, CATEGORIES.index(category), val, ref))
    arr = np.asarray(rows, dtype=np.int64)
    return Examples(image=arr[:, 0], ref=arr[:, 6], text=arr[:, 1], task=arr[:, 2],
                    target=arr[:, 3],
                    category=arr[:, 4], val=arr[:, 5].astype(bool), texts=list(texts),
                    targets=list(targets))


def _draw(rng: np.random.Generator, weights: dict[str, float]) -> str:
    keys = list(weights)
    p = np.array([weights[k] for k in keys])
    return keys[int(rng.choice(len(keys), p=p / p.sum()))]


def _task_pair(task: str | None) -> tuple[str, str] | None:
    """(object, receptacle) of a place task, else None."""
    if task is None or TASKS[task].target is None:
        return None
    return TASKS[task].obj, TASKS[task].target  # type: ignore[return-value]


def _slipped(rng: np.random.Generator, text: str) -> str:
    """``text``, or with a slip in one content word (``SLIP_SHARE`` of the time). The seed
    comes from ``rng``, so the data stay a function of the curation seed."""
    seed = int(rng.integers(2**31))
    if not text or rng.random() >= SLIP_SHARE:
        return text
    return with_slips(text, seed)


def build_controller_data(demos: str | Path, out: str | Path, *, scenes: int = 2500,
                          examples: int = 60000, seed: int = 0,
                          max_episodes: int | None = None, reuse_images: bool = False,
                          hidden_from: str | Path | None = None,
                          log: Callable[[str], None] = print) -> Path:
    """Render scenes, read demo frames, make examples, encode texts; write ``out``/.

    ``reuse_images``: keep ``out/images.npz`` from an earlier run (same seed and demos) and
    only remake the examples - for iterating on phrasing without re-rendering.
    ``hidden_from``: a controller checkpoint whose vision encoder finds the frames where the
    arm hides an object (:func:`hidden_objects`), to oversample requests for it.
    """
    from vita_e.policy.progress import Progress

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    if reuse_images and (out / "images.npz").is_file():
        stored = ImagePool.load(out / "images.npz")
        pool = relabel_done(stored, demos)
        log(f"reusing {out / 'images.npz'} (done labels by the current rule)")
        if not np.array_equal(pool.done, stored.done):
            pool.save(out / "images.npz")  # the vision pre-training reads them from there
    else:
        bar = Progress(scenes, "render scenes")
        scene_pool = render_scenes(scenes, seed, progress=bar.update)
        bar.close()
        n_eps = max_episodes if max_episodes is not None else _count_episodes(demos)
        bar = Progress(n_eps, "demo frames")
        frame_pool = demo_frames(demos, max_episodes, progress=bar.update)
        bar.close()
        pool = ImagePool.concat([scene_pool, frame_pool])
        pool.save(out / "images.npz")
    hidden = hidden_objects(pool, hidden_from, log=log) if hidden_from is not None else None
    ex = make_examples(pool, examples, seed, hidden)
    log(f"{len(pool.images)} images ({int(np.sum(pool.task == 0))} scenes, "
        f"{int(np.sum(pool.task > 0))} demo frames), {len(ex.image)} examples, "
        f"{len(ex.texts)} distinct utterances, {int(ex.val.sum())} held out")
    states, mask = _encode_texts(ex.texts, out if reuse_images else None, log)
    np.savez(out / "examples.npz", image=ex.image, ref=ex.ref, text=ex.text, task=ex.task, target=ex.target,
             category=ex.category, val=ex.val, text_states=states, text_mask=mask)
    (out / "examples.json").write_text(json.dumps(
        {"texts": ex.texts, "targets": ex.targets, "categories": list(CATEGORIES),
         "tasks": list(TASK_LIST), "seed": seed, "scenes": scenes, "demos": str(demos),
         "seconds": round(time.perf_counter() - t0, 1)}, indent=0))
    log(f"wrote {out} in {time.perf_counter() - t0:.0f} s")
    return out


def _encode_texts(texts: list[str], previous: Path | None, log: Callable[[str], None]
                  ) -> tuple[np.ndarray, np.ndarray]:
    """MiniLM token states of ``texts`` (distinct). With ``previous`` (a dataset folder being
    remade), the states of texts it already holds are taken from its examples.npz: the frozen
    encoder gives the same states for the same text, and encoding is most of a remake."""
    from vita_e.policy.text_encoder import shared_text_encoder

    if previous is None or not (previous / "examples.npz").is_file():
        return shared_text_encoder().encode(texts)
    old_texts = json.loads((previous / "examples.json").read_text())["texts"]
    known = {t: i for i, t in enumerate(old_texts)}
    reused = np.array([t in known for t in texts], dtype=bool)
    new = [t for t, r in zip(texts, reused, strict=True) if not r]
    log(f"text states: {int(reused.sum())} reused, {len(new)} to encode")
    states, mask = shared_text_encoder().encode(new)
    out_s = np.empty((len(texts), *states.shape[1:]), states.dtype)
    out_m = np.empty((len(texts), *mask.shape[1:]), mask.dtype)
    out_s[~reused], out_m[~reused] = states, mask
    rows = [known[t] for t, r in zip(texts, reused, strict=True) if r]
    with np.load(previous / "examples.npz") as old:
        out_s[reused], out_m[reused] = old["text_states"][rows], old["text_mask"][rows]
    return out_s, out_m


def _count_episodes(demos: str | Path) -> int:
    from vita_e.robot.dataset import Dataset

    return len(Dataset(demos))


__all__ = ["ImagePool", "Examples", "build_controller_data", "make_examples",
           "render_scenes", "demo_frames", "episode_starts", "hidden_objects", "task_index", "TASK_LIST",
           "CATEGORIES"]
