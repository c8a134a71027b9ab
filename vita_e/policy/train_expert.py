"""`vita-e train expert`: behaviour cloning of the scripted expert with flow matching.

The controller is frozen; its hidden states for every recorded image (with the
episode's instruction) are computed once. Each sample is one image, the state at
that tick or up to 3 ticks later, and the next 16 actions (the last action repeats
past the end). Seeded, resumable (``<run>/last.pt``), metrics in ``<run>/metrics.jsonl``.
"""

from __future__ import annotations

import json
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from vita_e.errors import InputError
from vita_e.policy.action_expert import HORIZON, ExpertConfig, FlowDiT, Normaliser, sample_tau
from vita_e.policy.checkpoint import load_checkpoint, save_checkpoint
from vita_e.policy.progress import Progress
from vita_e.policy.schedule import warmup_cosine
from vita_e.policy.vision import downsample

STATE_OFFSETS = 4  # a sample's state may be up to 3 ticks after its image


@dataclass(frozen=True)
class ExpertTrainConfig:
    steps: int = 7500
    batch: int = 128
    lr: float = 4e-4
    weight_decay: float = 1e-4
    warmup: int = 200
    seed: int = 0
    eval_every: int = 500
    save_every: int = 500
    threads: int = 2


@dataclass
class ExpertData:
    memory: np.ndarray  # (F, M, D) float16: controller hidden states per image
    pad: np.ndarray  # (F, M) bool
    objects: np.ndarray  # (F, 6, 12) float32: the slots' read-out
    states: np.ndarray  # (S, 8) float32 per sample
    chunks: np.ndarray  # (S, H, 8) float32 per sample, absolute
    frame: np.ndarray  # (S,) int -> memory row
    val: np.ndarray  # (S,) bool (held-out episodes)


def build_expert_data(demos: str | Path | Sequence[str | Path], controller,
                      max_episodes: int | None = None, log=print) -> ExpertData:
    """Samples from one or more demonstration datasets (e.g. clean + DART-perturbed);
    ``max_episodes`` caps each dataset."""
    from vita_e.policy.controller import memory_batch
    from vita_e.policy.curation import image_is_heldout
    from vita_e.robot.dataset import Dataset

    roots = [demos] if isinstance(demos, (str, Path)) else list(demos)
    sets = [Dataset(r) for r in roots]
    images, texts, tasks, states, chunks, frame, val = [], [], [], [], [], [], []
    enc = controller.text_encoder
    instr_cache: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    caps = [min(len(ds), max_episodes or len(ds)) for ds in sets]
    bar = Progress(sum(caps), "expert data")
    seen = 0
    for ds, cap in zip(sets, caps, strict=True):
        for n, (rec, arr) in enumerate(ds):
            if n >= cap:
                break
            seen += 1
            bar.update(seen)
            if not rec.success:
                continue
            if rec.instruction not in instr_cache:
                s, m = enc.encode([rec.instruction])
                instr_cache[rec.instruction] = (s[0], m[0])
            st, act = arr["state"], arr["action"]
            T = len(st)
            for k, row in enumerate(arr["image_tick"]):
                fi = len(images)
                images.append(downsample(arr["image_front"][k]))
                texts.append(rec.instruction)
                tasks.append(1 + controller.cfg.tasks.index(rec.task))
                for off in range(STATE_OFFSETS):
                    t = int(row) + off
                    if t >= T:
                        break
                    idx = np.minimum(np.arange(t, t + HORIZON), T - 1)
                    states.append(st[t])
                    chunks.append(act[idx])
                    frame.append(fi)
                    val.append(image_is_heldout(rec.seed))
    bar.close()
    if not images:
        raise InputError(f"demos {', '.join(map(str, roots))}: no successful episodes with images")
    ts = np.stack([instr_cache[t][0] for t in texts])
    tm = np.stack([instr_cache[t][1] for t in texts])
    bar = Progress(len(images), "controller hidden states")
    mem, pad, objs = memory_batch(controller.net, np.stack(images), ts, tm,
                            np.asarray(tasks, np.int64), progress=bar.update,
                            for_expert=True)
    bar.close()
    log(f"expert data: {len(images)} images, {len(states)} samples "
        f"({int(np.sum(val))} held out)")
    return ExpertData(memory=mem, pad=pad, objects=objs, states=np.asarray(states, np.float32),
                      chunks=np.asarray(chunks, np.float32), frame=np.asarray(frame, np.int64),
                      val=np.asarray(val, bool))


def fit_normaliser(data: ExpertData) -> Normaliser:
    tr = ~data.val
    s = data.states[tr]
    rel = data.chunks[tr].copy()
    rel[..., :7] -= s[:, None, :7]
    return Normaliser(state_mean=s.mean(0), state_std=np.maximum(s.std(0), 1e-3),
                      action_mean=rel.mean(0), action_std=np.maximum(rel.std(0), 1e-3))


def flow_loss(net: FlowDiT, norm: Normaliser, data: ExpertData, rows: np.ndarray,
              gen: torch.Generator) -> torch.Tensor:
    st = data.states[rows]
    x1 = torch.from_numpy(norm.relative(data.chunks[rows], st).astype(np.float32))
    s = torch.from_numpy(norm.state(st).astype(np.float32))
    f = data.frame[rows]
    mem = torch.from_numpy(data.memory[f].astype(np.float32))
    pad = torch.from_numpy(data.pad[f])
    objs = torch.from_numpy(data.objects[f])
    eps = torch.randn(x1.shape, generator=gen)
    tau = sample_tau(len(rows), gen)
    xt = tau[:, None, None] * x1 + (1 - tau[:, None, None]) * eps
    v = net(xt, tau, s, mem, pad, objs)
    return ((v - (x1 - eps)) ** 2).mean()


def _lr(step: int, cfg: ExpertTrainConfig) -> float:
    return warmup_cosine(step, cfg.steps, cfg.warmup, cfg.lr)


def train_expert(demos: str | Path | Sequence[str | Path], controller_ckpt: str | Path | None, run_dir: str | Path,
                 out: str | Path | None, cfg: ExpertTrainConfig = ExpertTrainConfig(), *,
                 resume: bool = False, max_episodes: int | None = None,
                 log=print) -> dict[str, float]:
    from vita_e.policy.controller import TorchController

    torch.set_num_threads(cfg.threads)
    t_start = time.perf_counter()
    controller = TorchController.load(controller_ckpt)
    data = build_expert_data(demos, controller, max_episodes, log)
    norm = fit_normaliser(data)
    torch.manual_seed(cfg.seed)
    mcfg = ExpertConfig(cond_dim=controller.cfg.dim)
    net = FlowDiT(mcfg)
    opt = torch.optim.AdamW(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    rng = np.random.default_rng(cfg.seed)
    gen = torch.Generator().manual_seed(cfg.seed)
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    last = run_dir / "last.pt"
    start, elapsed = 0, 0.0
    if resume:
        ck = load_checkpoint(last, kind="expert")
        net.load_state_dict(ck["model"])
        opt.load_state_dict(ck["optimizer"])
        start, elapsed = int(ck["step"]), float(ck["elapsed"])
        rng.bit_generator.state = json.loads(ck["rng"])
        gen.set_state(ck["torch_gen"])
        log(f"resumed from {last} at step {start}")
    train_rows = np.nonzero(~data.val)[0]
    val_rows = np.nonzero(data.val)[0]
    if len(val_rows) == 0:
        val_rows = train_rows[:256]
    log(f"expert: {net.parameter_count():,} parameters, {len(train_rows)} train samples")
    metrics = run_dir / "metrics.jsonl"
    if not resume:
        metrics.unlink(missing_ok=True)  # a fresh run starts a fresh record
    bar = Progress(cfg.steps, "train expert", start=start)
    t0 = time.perf_counter() - elapsed
    final: dict[str, float] = {}
    vgen = torch.Generator()
    for step in range(start, cfg.steps):
        for g in opt.param_groups:
            g["lr"] = _lr(step, cfg)
        rows = rng.choice(train_rows, size=cfg.batch)
        loss = flow_loss(net, norm, data, rows, gen)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(net.parameters(), 1.0)
        opt.step()
        done = step + 1
        bar.update(done, loss=loss.item())
        rec: dict[str, float] = {"step": done, "loss": loss.item(),
                                 "seconds": round(time.perf_counter() - t0, 1)}
        if done % cfg.eval_every == 0 or done == cfg.steps:
            vgen.manual_seed(1234)
            net.eval()
            with torch.no_grad():
                vl = [float(flow_loss(net, norm, data, val_rows[i:i + 512], vgen))
                      for i in range(0, min(len(val_rows), 4096), 512)]
            net.train()
            rec["val_loss"] = float(np.mean(vl))
            final.update(rec)
        if done % 10 == 0 or "val_loss" in rec:
            with metrics.open("a") as f:
                f.write(json.dumps(rec) + "\n")
        if done % cfg.save_every == 0 or done == cfg.steps:
            save_checkpoint(last, "expert", mcfg.to_dict(), net.state_dict(),
                            normaliser=norm.to_dict(), optimizer=opt.state_dict(), step=done,
                            elapsed=time.perf_counter() - t0,
                            rng=json.dumps(rng.bit_generator.state), torch_gen=gen.get_state())
    bar.close()
    final["train_seconds"] = round(time.perf_counter() - t0, 1)
    final["total_seconds"] = round(time.perf_counter() - t_start, 1)
    final["parameters"] = net.parameter_count()
    if out is not None:
        save_checkpoint(out, "expert", mcfg.to_dict(),
                        {k: v.clone() for k, v in net.state_dict().items()},
                        normaliser=norm.to_dict(), metrics=final,
                        train_config=dict(cfg.__dict__))
        log(f"wrote {out}")
    return final
