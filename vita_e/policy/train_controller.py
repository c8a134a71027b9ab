"""`vita-e train controller`: fit the controller on the curated data (seeded, resumable).

Two phases, because a CNN forward/backward per example does not fit a 2-core budget:

1. the vision encoder alone, per image, on auxiliary losses from simulator labels
   (object presence, pose, "is the running task done");
2. the vision encoder frozen (its tokens and slots computed once per image), the text
   projection, task embedding and decoder on next-piece cross-entropy (the first piece,
   the control token, weighted x3).

Writes ``<run>/last.pt`` (resumable: optimiser, step, RNG), ``<run>/metrics.jsonl`` and the
final weights-only checkpoint (``--out``, the file that ships).

``init_from`` (``--init-from CKPT``) retrains only the language side on new examples: the
vision encoder, the task embedding and the segment embeddings - everything in the hidden
states the action expert reads (:func:`~vita_e.policy.controller.condition_index`) - are
copied from CKPT and kept frozen, phase 1 is skipped, and phase 2 trains the text
projection and the decoder from a fresh initialisation. An expert trained on CKPT's hidden
states stays valid (they are bit for bit the same). ``finetune`` (``--finetune``) starts the
text projection and the decoder from CKPT too and continues them on the new examples, so
what CKPT already does well is kept rather than re-learnt from scratch.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from vita_e.errors import InputError
from vita_e.policy.checkpoint import load_checkpoint, save_checkpoint
from vita_e.policy.controller import MAX_OUTPUT, ControllerConfig, ControllerNet
from vita_e.policy.curation import CATEGORIES
from vita_e.policy.progress import Progress
from vita_e.policy.responses import build_vocab, tokenize
from vita_e.policy.schedule import warmup_cosine


@dataclass(frozen=True)
class TrainConfig:
    vision_steps: int = 5000  # phase 1: the vision encoder on its auxiliary losses
    vision_batch: int = 48
    steps: int = 2000  # phase 2: the decoder (vision frozen, features precomputed)
    batch: int = 128
    lr: float = 1e-3
    weight_decay: float = 0.01
    warmup: int = 100
    seed: int = 0
    eval_every: int = 250
    save_every: int = 250
    threads: int = 2
    # train on the held-out phrasing families and scene seeds too (the shipped model: every
    # family is trained); the validation rows are then reported, but they are not held out
    every_family: bool = False


class ControllerData:
    """The curated arrays in memory, with the targets as token ids."""

    def __init__(self, root: str | Path, vocab: list[str]) -> None:
        root = Path(root)
        for f in ("images.npz", "examples.npz", "examples.json"):
            if not (root / f).is_file():
                raise InputError(f"controller data {root}: missing {f} "
                                 "(make it with `vita-e data controller`)")
        with np.load(root / "images.npz") as z:
            self.images = z["images"]
            self.presence = z["presence"].astype(np.float32)
            self.pose = z["pose"]
            self.pose_mask = z["pose_mask"]
            self.image_task = z["task"]
            self.done = z["done"]
            seeds = z["seed"]
        from vita_e.policy.curation import image_is_heldout
        held = np.array([image_is_heldout(int(x)) for x in seeds], dtype=bool)
        self.train_images = np.nonzero(~held)[0]
        self.val_images = np.nonzero(held)[0]
        scene = self.image_task == 0
        self.train_scenes = np.nonzero(~held & scene)[0]
        self.train_frames = np.nonzero(~held & ~scene)[0]
        if len(self.train_scenes) == 0 or len(self.train_frames) == 0:
            raise InputError(f"controller data {root}: needs rendered scenes and demo frames")
        with np.load(root / "examples.npz") as z:
            self.ex = {k: z[k] for k in z.files}
        meta = json.loads((root / "examples.json").read_text())
        self.tasks = tuple(meta["tasks"])
        self.targets = meta["targets"]
        index = {t: i for i, t in enumerate(vocab)}
        ids = np.full((len(self.targets), MAX_OUTPUT + 2), index["<pad>"], dtype=np.int64)
        for i, t in enumerate(self.targets):
            toks = ["<bos>"] + tokenize(t) + ["<eos>"]
            unknown = [w for w in toks if w not in index]
            if unknown:
                raise InputError(f"controller data: target {t!r} has words outside the "
                                 f"vocabulary: {unknown}")
            if len(toks) > MAX_OUTPUT + 2:
                raise InputError(f"controller data: target {t!r} has {len(toks) - 2} pieces; "
                                 f"the decoder speaks at most {MAX_OUTPUT}")
            ids[i, :len(toks)] = [index[w] for w in toks]
        self.target_ids = ids
        # data made with a reference image per example train a ``reference`` controller
        self.has_reference = "ref" in self.ex
        self.train_rows = np.nonzero(~self.ex["val"])[0]
        self.val_rows = np.nonzero(self.ex["val"])[0]

        self.tokens: np.ndarray | None = None  # frozen vision features (phase 2)
        self.slots: np.ndarray | None = None

    def image_batch(self, img: np.ndarray) -> dict[str, torch.Tensor]:
        return {"images": torch.from_numpy(self.images[img]),
                "presence": torch.from_numpy(self.presence[img]),
                "pose": torch.from_numpy(self.pose[img]),
                "pose_mask": torch.from_numpy(self.pose_mask[img]),
                "task": torch.from_numpy(self.image_task[img]),
                "done": torch.from_numpy(self.done[img].astype(np.int64))}

    def batch(self, rows: np.ndarray) -> dict[str, torch.Tensor]:
        ex = self.ex
        img = ex["image"][rows]
        txt = ex["text"][rows]
        assert self.tokens is not None and self.slots is not None
        ref = ({"ref_slots": torch.from_numpy(self.slots[ex["ref"][rows]].astype(np.float32))}
               if self.has_reference else {})
        return {**ref,
                "vision": {"tokens": torch.from_numpy(self.tokens[img].astype(np.float32)),
                           "slots": torch.from_numpy(self.slots[img].astype(np.float32))},
                "text": torch.from_numpy(ex["text_states"][txt].astype(np.float32)),
                "text_mask": torch.from_numpy(ex["text_mask"][txt]),
                "task": torch.from_numpy(ex["task"][rows]),
                "target": torch.from_numpy(self.target_ids[ex["target"][rows]]),
                "presence": torch.from_numpy(self.presence[img]),
                "pose": torch.from_numpy(self.pose[img]),
                "pose_mask": torch.from_numpy(self.pose_mask[img])}


def vision_losses(net: ControllerNet, b: dict[str, torch.Tensor]
                  ) -> tuple[torch.Tensor, dict[str, float], dict[str, torch.Tensor]]:
    v = net.vision(b["images"])
    pres = F.binary_cross_entropy_with_logits(v["presence"], b["presence"])
    m = b["pose_mask"].float()
    pose = (F.smooth_l1_loss(v["pose"], b["pose"], reduction="none", beta=0.05) * m).sum() / (
        m.sum() + 1.0)
    has = (b["task"] > 0) & (b["done"] >= 0)
    if bool(has.any()):
        logit = v["done"][has].gather(1, (b["task"][has] - 1).unsqueeze(1)).squeeze(1)
        done = F.binary_cross_entropy_with_logits(logit, b["done"][has].float())
    else:
        done = torch.zeros(())
    total = pres + 4.0 * pose + done
    return total, {"presence": pres.item(), "pose": pose.item(), "done": done.item()}, v


def losses(net: ControllerNet, b: dict[str, torch.Tensor], pad_id: int
           ) -> tuple[torch.Tensor, dict[str, float], torch.Tensor]:
    mem, pad, _ = net.memory(None, b["text"], b["text_mask"], b["task"], vision=b["vision"],
                             ref_slots=b.get("ref_slots"))
    tgt = b["target"]
    logits = net.decode(mem, pad, tgt[:, :-1])
    gold = tgt[:, 1:]
    ce = F.cross_entropy(logits.reshape(-1, logits.shape[-1]), gold.reshape(-1),
                         ignore_index=pad_id, reduction="none").view(gold.shape)
    w = (gold != pad_id).float()
    w[:, 0] *= 3.0
    lm = (ce * w).sum() / w.sum()
    return lm, {"lm": lm.item()}, logits


@torch.no_grad()
def evaluate_vision(net: ControllerNet, data: ControllerData, imgs: np.ndarray
                    ) -> dict[str, float]:
    net.eval()
    errs, pres_ok, done_ok = [], [], []
    for i in range(0, len(imgs), 128):
        b = data.image_batch(imgs[i:i + 128])
        v = net.vision(b["images"])
        m = b["pose_mask"][..., :2].all(-1)
        err = ((v["pose"][..., :2] - b["pose"][..., :2]) * torch.tensor([0.2, 0.35])).norm(dim=-1)
        errs.append(err[m].numpy())
        pres_ok.append(((v["presence"] > 0) == (b["presence"] > 0.5)).all(1).numpy())
        has = (b["task"] > 0) & (b["done"] >= 0)
        if bool(has.any()):
            logit = v["done"][has].gather(1, (b["task"][has] - 1).unsqueeze(1)).squeeze(1)
            done_ok.append(((logit > 0) == (b["done"][has] == 1)).numpy())
    net.train()
    e = np.concatenate(errs) if errs else np.zeros(1)
    return {"val_position_error_cm_median": float(np.median(e) * 100),
            "val_position_error_cm_p90": float(np.percentile(e, 90) * 100),
            "val_presence_all_correct": float(np.concatenate(pres_ok).mean()),
            "val_done_accuracy": float(np.concatenate(done_ok).mean()) if done_ok else 0.0}


@torch.no_grad()
def evaluate(net: ControllerNet, data: ControllerData, rows: np.ndarray, pad_id: int,
             limit: int = 2000) -> dict[str, float]:
    """Teacher-forced exact match and decision accuracy per category on ``rows``."""
    net.eval()
    rows = rows[:limit]
    correct_dec = np.zeros(len(CATEGORIES))
    correct_all = np.zeros(len(CATEGORIES))
    count = np.zeros(len(CATEGORIES))
    for i in range(0, len(rows), 256):
        r = rows[i:i + 256]
        b = data.batch(r)
        _, _, logits = losses(net, b, pad_id)
        pred = logits.argmax(-1)
        gold = b["target"][:, 1:]
        valid = gold != pad_id
        exact = ((pred == gold) | ~valid).all(dim=1).numpy()
        dec = (pred[:, 0] == gold[:, 0]).numpy()
        cats = data.ex["category"][r]
        np.add.at(count, cats, 1)
        np.add.at(correct_dec, cats, dec)
        np.add.at(correct_all, cats, exact)
    net.train()
    out: dict[str, float] = {}
    for c, name in enumerate(CATEGORIES):
        if count[c]:
            out[f"val_decision/{name}"] = float(correct_dec[c] / count[c])
            out[f"val_exact/{name}"] = float(correct_all[c] / count[c])
    out["val_decision"] = float(correct_dec.sum() / max(count.sum(), 1))
    out["val_exact"] = float(correct_all.sum() / max(count.sum(), 1))
    return out


def _lr(step: int, total: int, cfg: TrainConfig) -> float:
    return warmup_cosine(step, total, cfg.warmup, cfg.lr)


def precompute_vision(net: ControllerNet, data: ControllerData, log=print) -> None:
    """Phase 2 input: the frozen encoder's tokens and slots for every image (float16)."""
    net.eval()
    toks, slots = [], []
    bar = Progress(len(data.images), "vision features")
    with torch.no_grad():
        for i in range(0, len(data.images), 128):
            v = net.vision(torch.from_numpy(data.images[i:i + 128]))
            toks.append(v["tokens"].numpy().astype(np.float16))
            slots.append(v["slots"].numpy().astype(np.float16))
            bar.update(min(i + 128, len(data.images)))
    bar.close()
    data.tokens, data.slots = np.concatenate(toks), np.concatenate(slots)
    net.train()


CONDITION_MODULES = ("vision", "task_emb", "segment")  # what the expert's hidden states come from
NEW_IN_FINETUNE = ("ref_proj", "ref_segment")  # may be absent from a --finetune checkpoint


def _decoder_params(net: ControllerNet, keep_condition: bool = False) -> list[torch.nn.Parameter]:
    frozen = {id(p) for name in (CONDITION_MODULES if keep_condition else ("vision",))
              for p in getattr(net, name).parameters()}
    return [p for p in net.parameters() if id(p) not in frozen]


def _copy_condition(net: ControllerNet, path: str | Path) -> int:
    """Copy the vision encoder, task and segment embeddings from a controller checkpoint."""
    ck = load_checkpoint(path, kind="controller")
    mine = net.state_dict()
    keys = [k for k in mine if k.split(".")[0] in CONDITION_MODULES]
    for k in keys:
        if k not in ck["model"] or ck["model"][k].shape != mine[k].shape:
            raise InputError(f"--init-from {path}: {k} missing or of another shape")
        mine[k] = ck["model"][k]
    net.load_state_dict(mine)
    return ck.get("metrics", {}).get("train_seconds", 0.0)


VOCAB_ROWS = ("tok_emb.weight", "out.weight", "out.bias")  # one row per output piece


def _copy_all(net: ControllerNet, path: str | Path) -> None:
    """Every weight from a controller checkpoint of the same shapes (the condition modules
    included, so it replaces :func:`_copy_condition`).

    The output vocabulary may have grown (new answers bring new words): each piece the
    checkpoint knew keeps its rows of the embedding and the output layer, each new piece
    starts from this network's fresh rows. A checkpoint with a piece the current vocabulary
    lacks is refused - its answers could not be spoken."""
    ck = load_checkpoint(path, kind="controller")
    old_vocab = tuple(ck["config"].get("vocab", ()))
    new_vocab = tuple(net.cfg.vocab)
    lost = [p for p in old_vocab if p not in new_vocab]
    if lost:
        raise InputError(f"--finetune: {path} has output pieces the current vocabulary lacks "
                         f"({', '.join(lost[:5])}); use --init-from alone (a fresh decoder)")
    mine = net.state_dict()
    weights = {}
    for k, v in mine.items():
        if k.split(".")[0] in NEW_IN_FINETUNE and k not in ck["model"]:
            weights[k] = v  # a reference controller continued from one without: starts fresh
            continue
        old = ck["model"].get(k)
        if k in VOCAB_ROWS and old is not None and old.shape[1:] == v.shape[1:]:
            rows = v.clone()
            rows[[new_vocab.index(p) for p in old_vocab]] = old
            weights[k] = rows
            continue
        if old is None or old.shape != v.shape:
            raise InputError(f"--finetune: {path}: {k} missing or of another shape")
        weights[k] = old
    net.load_state_dict(weights)


def train_controller(data_dir: str | Path, run_dir: str | Path, out: str | Path | None,
                     cfg: TrainConfig = TrainConfig(), *, resume: bool = False,
                     init_from: str | Path | None = None, finetune: bool = False,
                     log=print) -> dict[str, float]:
    """Train both phases; returns the final metrics. ``resume`` continues from
    ``run_dir/last.pt`` (same data, same config). ``init_from``: keep that checkpoint's
    vision and task/segment embeddings (frozen) and train phase 2 only (module docstring)."""
    torch.set_num_threads(cfg.threads)
    vocab = build_vocab()
    data = ControllerData(data_dir, vocab)
    if cfg.every_family:
        data.train_rows = np.arange(len(data.ex["val"]))
    pad_id = vocab.index("<pad>")
    mcfg = ControllerConfig(vocab=tuple(vocab), tasks=data.tasks, reference=data.has_reference)
    torch.manual_seed(cfg.seed)
    net = ControllerNet(mcfg)
    run_dir = Path(run_dir)
    last = run_dir / "last.pt"
    ck = load_checkpoint(last, kind="controller") if resume else None
    # frozen condition (``init_from``): a resumed run keeps what it started with
    keep = bool(ck.get("keep_condition", False)) if ck is not None else init_from is not None
    if ck is not None:  # what the run was started with, not the resuming command's flags
        finetune = bool(ck.get("finetune", False))
        init_from = ck.get("init_from") or init_from
    opt_v = torch.optim.AdamW(net.vision.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    opt_d = torch.optim.AdamW(_decoder_params(net, keep), lr=cfg.lr,
                              weight_decay=cfg.weight_decay)
    rng = np.random.default_rng(cfg.seed)
    run_dir.mkdir(parents=True, exist_ok=True)
    start, elapsed = 0, 0.0
    if ck is not None:
        net.load_state_dict(ck["model"])
        opt_v.load_state_dict(ck["optimizer_vision"])
        opt_d.load_state_dict(ck["optimizer_decoder"])
        start, elapsed = int(ck["step"]), float(ck["elapsed"])
        rng.bit_generator.state = json.loads(ck["rng"])
        torch.set_rng_state(ck["torch_rng"])
        log(f"resumed from {last} at step {start}")
    elif init_from is not None:
        if finetune:
            _copy_all(net, init_from)
        else:
            _copy_condition(net, init_from)
        start = cfg.vision_steps
        log(f"vision encoder, task and segment embeddings from {init_from} (frozen); "
            "training the text projection and the decoder only"
            + (f", continued from {init_from}" if finetune else ""))
    metrics_path = run_dir / "metrics.jsonl"
    if not resume:
        metrics_path.unlink(missing_ok=True)  # a fresh run starts a fresh record
    log(f"controller: {net.parameter_count():,} trained parameters; "
        f"{len(data.images)} images ({len(data.val_images)} held out); "
        f"{len(data.train_rows)} train / {len(data.val_rows)} held-out examples"
        + (" (trained on too: --every-family)" if cfg.every_family else ""))
    total = cfg.vision_steps + cfg.steps
    t0 = time.perf_counter() - elapsed
    final: dict[str, float] = {}

    def save(done: int) -> None:
        save_checkpoint(last, "controller", mcfg.to_dict(), net.state_dict(),
                        optimizer_vision=opt_v.state_dict(), optimizer_decoder=opt_d.state_dict(),
                        step=done, elapsed=time.perf_counter() - t0,
                        rng=json.dumps(rng.bit_generator.state), torch_rng=torch.get_rng_state(),
                        keep_condition=keep, finetune=finetune,
                        init_from=str(init_from) if init_from is not None else None)

    def record(rec: dict[str, float]) -> None:
        with metrics_path.open("a") as f:
            f.write(json.dumps(rec) + "\n")

    net.train()
    if start < cfg.vision_steps:
        bar = Progress(cfg.vision_steps, "train controller 1/2 vision", start=start)
        for step in range(start, cfg.vision_steps):
            for g in opt_v.param_groups:
                g["lr"] = _lr(step, cfg.vision_steps, cfg)
            # rendered scenes (every object present or absent) and demo frames, 40:60
            n_scene = int(round(0.4 * cfg.vision_batch))
            img = np.concatenate([rng.choice(data.train_scenes, size=n_scene),
                                  rng.choice(data.train_frames, size=cfg.vision_batch - n_scene)])
            loss, parts, _ = vision_losses(net, data.image_batch(img))
            opt_v.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(net.vision.parameters(), 1.0)
            opt_v.step()
            done = step + 1
            bar.update(done, loss=loss.item(), **parts)
            rec = {"phase": 1, "step": done, "loss": loss.item(), **parts,
                   "seconds": round(time.perf_counter() - t0, 1)}
            if done % cfg.eval_every == 0 or done == cfg.vision_steps:
                rec.update(evaluate_vision(net, data, data.val_images))
                final.update(rec)
                record(rec)
            elif done % 10 == 0:
                record(rec)
            if done % cfg.save_every == 0 or done == cfg.vision_steps:
                save(done)
        bar.close()
        start = cfg.vision_steps
    frozen = [p for p in net.parameters()
              if id(p) not in {id(q) for q in _decoder_params(net, keep)}]
    for p in frozen:
        p.requires_grad_(False)
    precompute_vision(net, data, log)
    bar = Progress(total, "train controller 2/2 decoder", start=start)
    for step in range(start, total):
        k = step - cfg.vision_steps
        for g in opt_d.param_groups:
            g["lr"] = _lr(k, cfg.steps, cfg)
        rows = rng.choice(data.train_rows, size=cfg.batch)
        loss, parts, _ = losses(net, data.batch(rows), pad_id)
        opt_d.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(_decoder_params(net, keep), 1.0)
        opt_d.step()
        done = step + 1
        bar.update(done, loss=loss.item())
        rec = {"phase": 2, "step": done, "loss": loss.item(), **parts,
               "seconds": round(time.perf_counter() - t0, 1)}
        if done % cfg.eval_every == 0 or done == total:
            rec.update(evaluate(net, data, data.val_rows, pad_id))
            final.update(rec)
            record(rec)
        elif done % 10 == 0:
            record(rec)
        if done % cfg.save_every == 0 or done == total:
            save(done)
    bar.close()
    for p in frozen:
        p.requires_grad_(True)
    final["train_seconds"] = round(time.perf_counter() - t0, 1)
    final["parameters"] = net.parameter_count()
    if out is not None:
        save_checkpoint(out, "controller", mcfg.to_dict(),
                        {k: v.clone() for k, v in net.state_dict().items()},
                        metrics=final, train_config={
                            **cfg.__dict__, "finetune": finetune,
                            "init_from": str(init_from) if keep and init_from is not None else None})
        log(f"wrote {out}")
    return final
