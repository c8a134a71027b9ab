"""The controller ("System 2"): image + what was said + running task -> control language.

Architecture (a small analogue of the paper's VLM with a frozen LLM and a trained projector):

* frozen MiniLM token states of the utterance, projected to the model width;
* the trained :class:`~vita_e.policy.vision.VisionEncoder` (49 image tokens + 6 object slots);
* a learned embedding of the running task (or "not acting");
* (checkpoints with ``reference``) the object slots of the reference image - the image the
  running task began from - so an object the arm hides mid-task is still known to be there;
* a 2-layer transformer decoder over a closed word vocabulary, decoded greedily
  (key/value-cached: :mod:`~vita_e.policy.cached_decoder`) and streamed piece by piece.

The memory the decoder attends to (image tokens, slots, text, task) is the
*hidden state* the action expert conditions on (:meth:`TorchController.condition`).
"""

from __future__ import annotations

import math
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch import nn

from vita_e.policy.cached_decoder import CachedDecoder
from vita_e.policy.checkpoint import load_checkpoint, load_weights
from vita_e.policy.protocols import ControllerInput
from vita_e.policy.responses import piece_text
from vita_e.policy.text_encoder import DIM as TEXT_DIM
from vita_e.policy.text_encoder import MAX_TOKENS, TextEncoder, shared_text_encoder
from vita_e.policy.vision import VisionEncoder, downsample

MAX_OUTPUT = 24  # pieces; the longest target is 23 ("i can pick up the can and the toy, ...")
DEFAULT_CHECKPOINT = Path(__file__).parent / "checkpoints" / "controller.pt"


@dataclass(frozen=True)
class ControllerConfig:
    vocab: tuple[str, ...]
    tasks: tuple[str, ...]
    dim: int = 128
    heads: int = 4
    layers: int = 2
    reference: bool = False  # the decoder also reads the reference image's object slots

    def to_dict(self) -> dict[str, object]:
        return {"vocab": list(self.vocab), "tasks": list(self.tasks), "dim": self.dim,
                "heads": self.heads, "layers": self.layers, "reference": self.reference}

    @classmethod
    def from_dict(cls, d: dict[str, object]) -> ControllerConfig:
        return cls(vocab=tuple(d["vocab"]), tasks=tuple(d["tasks"]),  # type: ignore[arg-type]
                   dim=int(d["dim"]), heads=int(d["heads"]),  # type: ignore[arg-type]
                   layers=int(d["layers"]),  # type: ignore[arg-type]
                   reference=bool(d.get("reference", False)))


@dataclass(frozen=True)
class Condition:
    """The controller's hidden states for one (image, instruction): what the expert reads."""

    memory: torch.Tensor  # (M, dim)
    pad: torch.Tensor  # (M,) bool, True where padding
    objects: torch.Tensor  # (6, 12): the slots' read-out - pose (5), presence, object one-hot


class ControllerNet(nn.Module):
    def __init__(self, cfg: ControllerConfig) -> None:
        super().__init__()
        d = cfg.dim
        self.cfg = cfg
        self.vision = VisionEncoder(d, cfg.heads, len(cfg.tasks))
        self.text_proj = nn.Sequential(nn.LayerNorm(TEXT_DIM), nn.Linear(TEXT_DIM, d))
        self.task_emb = nn.Embedding(len(cfg.tasks) + 1, d)
        self.segment = nn.Embedding(4, d)  # image tokens, slots, text, task
        if cfg.reference:  # the reference image's slots (not part of the expert's condition)
            self.ref_proj = nn.Linear(d, d)
            self.ref_segment = nn.Parameter(torch.zeros(d))
        self.tok_emb = nn.Embedding(len(cfg.vocab), d)
        self.pos_emb = nn.Parameter(torch.randn(1, MAX_OUTPUT + 1, d) * 0.02)
        layer = nn.TransformerDecoderLayer(d, cfg.heads, 4 * d, dropout=0.1, batch_first=True,
                                           norm_first=True, activation="gelu")
        self.decoder = nn.TransformerDecoder(layer, cfg.layers)
        self.norm = nn.LayerNorm(d)
        self.out = nn.Linear(d, len(cfg.vocab))
        self.register_buffer("causal", torch.triu(
            torch.full((MAX_OUTPUT + 1, MAX_OUTPUT + 1), float("-inf")), 1), persistent=False)

    def memory(self, images: torch.Tensor | None, text: torch.Tensor, text_mask: torch.Tensor,
               task: torch.Tensor, vision: dict[str, torch.Tensor] | None = None,
               ref_slots: torch.Tensor | None = None
               ) -> tuple[torch.Tensor, torch.Tensor, dict[str, torch.Tensor]]:
        """Encode the inputs; returns (memory (B, M, d), padding mask (B, M), vision outputs).

        ``vision`` may hold precomputed ``tokens`` and ``slots`` (training with the
        vision encoder frozen) instead of ``images``. ``ref_slots`` (B, 6, d): the vision
        slots of the reference image (``reference`` checkpoints; default: the image's own).
        The task row stays last and the first 55 rows are the image's: what
        :func:`condition_index` gives the expert does not depend on the reference.
        """
        v = vision if vision is not None else self.vision(images)
        b = v["tokens"].shape[0]
        seg = self.segment.weight
        img = v["tokens"] + seg[0]
        slots = v["slots"] + seg[1]
        txt = self.text_proj(text) + seg[2]
        tsk = (self.task_emb(task) + seg[3]).unsqueeze(1)
        parts = [img, slots, txt]
        if self.cfg.reference:
            ref = v["slots"] if ref_slots is None else ref_slots
            parts.append(self.ref_proj(ref) + self.ref_segment)
        n_ref = parts[3].shape[1] if self.cfg.reference else 0
        mem = torch.cat([*parts, tsk], dim=1)
        pad = torch.cat([torch.zeros(b, img.shape[1] + slots.shape[1], dtype=torch.bool),
                         ~text_mask.bool(), torch.zeros(b, n_ref + 1, dtype=torch.bool)], dim=1)
        return mem, pad, v

    def decode(self, mem: torch.Tensor, pad: torch.Tensor, tokens: torch.Tensor) -> torch.Tensor:
        """Logits (B, T, V) for next-token prediction given the prefix ``tokens`` (B, T)."""
        t = tokens.shape[1]
        x = self.tok_emb(tokens) + self.pos_emb[:, :t]
        h = self.decoder(x, mem, tgt_mask=self.causal[:t, :t], memory_key_padding_mask=pad)
        return self.out(self.norm(h))

    def parameter_count(self) -> int:
        return sum(p.numel() for p in self.parameters())


class TorchController:
    """The trained controller behind the :class:`~vita_e.policy.protocols.Controller` Protocol."""

    def __init__(self, net: ControllerNet, text_encoder: TextEncoder | None = None,
                 threads: int | None = None) -> None:
        self.net = net.eval()
        self.cfg = net.cfg
        self.text_encoder = text_encoder or shared_text_encoder()
        self.threads = threads
        self._text_cache: dict[str, tuple[torch.Tensor, torch.Tensor]] = {}
        # the last image each was computed for (a copy) and the vision encoder's output
        self._vision_cache: tuple[np.ndarray, dict[str, torch.Tensor]] | None = None
        self._reference_cache: tuple[np.ndarray, dict[str, torch.Tensor]] | None = None
        self._lock = threading.Lock()
        v = self.cfg.vocab
        self.bos, self.eos, self.pad = v.index("<bos>"), v.index("<eos>"), v.index("<pad>")

    def __getstate__(self) -> dict[str, object]:
        """For a model worker process: everything but the lock (a new one there)."""
        state = self.__dict__.copy()
        del state["_lock"]
        return state

    def __setstate__(self, state: dict[str, object]) -> None:
        self.__dict__.update(state)
        self._lock = threading.Lock()

    @classmethod
    def load(cls, path: str | Path | None = None, **kw: object) -> TorchController:
        path = path or DEFAULT_CHECKPOINT
        ckpt = load_checkpoint(path, kind="controller")
        net = ControllerNet(ControllerConfig.from_dict(ckpt["config"]))
        load_weights(net, ckpt, path)
        return cls(net, **kw)  # type: ignore[arg-type]

    # ---- inputs ------------------------------------------------------------------
    def _text(self, text: str) -> tuple[torch.Tensor, torch.Tensor]:
        with self._lock:
            hit = self._text_cache.get(text)
        if hit is None:
            hit = self.text_encoder.encode_one(text)
            with self._lock:
                if len(self._text_cache) > 4096:
                    self._text_cache.clear()
                self._text_cache[text] = hit
        return hit

    def _task(self, task: str | None) -> torch.Tensor:
        from vita_e.robot.tasks import get_task

        if task is None:
            return torch.zeros(1, dtype=torch.long)
        name = get_task(task, "controller task").name
        if name not in self.cfg.tasks:
            from vita_e.errors import InputError
            raise InputError(f"controller task: {task!r} is not one this checkpoint knows "
                             f"({', '.join(self.cfg.tasks)})")
        return torch.tensor([1 + self.cfg.tasks.index(name)])

    @torch.no_grad()
    def _vision(self, image: np.ndarray, cache: str = "_vision_cache"
                ) -> dict[str, torch.Tensor]:
        """The vision encoder's output, computed once per image: an action-loop iteration
        asks for the [END] check and the expert's hidden states of one image; the
        reference image (its own cache) stays the same for a whole task. The cache
        compares contents (150 KB, ~50 us), not identity: a model in a worker process
        gets every image as a new array (unpickled), and a buffer refilled in place is
        not the same image."""
        with self._lock:
            hit = getattr(self, cache)
        if hit is not None and hit[0].shape == image.shape and np.array_equal(hit[0], image):
            return hit[1]
        v = self.net.vision(torch.from_numpy(downsample(image)).unsqueeze(0))
        with self._lock:
            setattr(self, cache, (np.array(image, copy=True), v))
        return v

    @torch.no_grad()
    def _memory(self, image: np.ndarray, text: str, task: str | None,
                reference: np.ndarray | None = None
                ) -> tuple[torch.Tensor, torch.Tensor, dict[str, torch.Tensor]]:
        states, mask = self._text(text)
        ref = (self._vision(reference, "_reference_cache")["slots"]
               if reference is not None and self.cfg.reference and task is not None else None)
        return self.net.memory(None, states, mask, self._task(task), vision=self._vision(image),
                               ref_slots=ref)

    def prepare(self, text: str) -> None:
        """Encode what the user said now, before the turn's image is there (the runtime
        calls this while the camera renders); the turn then finds it in the text cache."""
        self._text(text)

    # ---- Protocol ------------------------------------------------------------------
    def stream(self, inp: ControllerInput) -> Iterator[str]:
        """Greedy decoding, one piece per step (key/value-cached: one new row of the
        decoder per piece); stop iterating to cancel."""
        return self._greedy(inp, cached=True)

    def generate(self, inp: ControllerInput) -> str:
        return "".join(self.stream(inp))

    def stream_full_prefix(self, inp: ControllerInput) -> Iterator[str]:
        """The same greedy pieces without the cache: the decoder over the whole prefix at
        every piece (the training path; the reference the cache is checked against)."""
        return self._greedy(inp, cached=False)

    def _greedy(self, inp: ControllerInput, *, cached: bool) -> Iterator[str]:
        if self.threads:
            torch.set_num_threads(self.threads)
        mem, pad, _ = self._memory(inp.image, inp.text, inp.task, inp.reference)
        decoder = CachedDecoder(self.net, mem, pad) if cached else None
        tokens = [self.bos]
        for _ in range(MAX_OUTPUT):
            if decoder is not None:
                logits = decoder.step(tokens[-1])
            else:
                with torch.no_grad():
                    logits = self.net.decode(mem, pad, torch.tensor([tokens]))[0, -1]
            logits[self.pad] = -math.inf
            logits[self.bos] = -math.inf
            nxt = int(logits.argmax())
            if nxt == self.eos:
                return
            yield piece_text(self.cfg.vocab[nxt], len(tokens) == 1)
            tokens.append(nxt)

    def condition(self, image: np.ndarray, instruction: str) -> Condition:
        mem, pad, v = self._memory(image, instruction, instruction)
        keep = condition_index(mem.shape[1])
        return Condition(memory=mem[0, keep], pad=pad[0, keep], objects=object_readout(v)[0])

    @torch.no_grad()
    def perceive(self, image: np.ndarray) -> dict[str, np.ndarray]:
        """The vision encoder's own readout (presence probability, pose) - for diagnostics."""
        v = self.net.vision(torch.from_numpy(downsample(image)).unsqueeze(0))
        return {"presence": torch.sigmoid(v["presence"][0]).numpy(), "pose": v["pose"][0].numpy()}


def object_readout(v: dict[str, torch.Tensor]) -> torch.Tensor:
    """(B, 6, 12): each slot's decoded pose, presence probability and which object it is -
    the low-dimensional part of the hidden state, so the expert need not re-learn decoding."""
    b, n, _ = v["pose"].shape
    ids = torch.eye(n).expand(b, n, n)
    return torch.cat([v["pose"], torch.sigmoid(v["presence"]).unsqueeze(-1), ids], dim=-1)


def condition_index(m: int) -> torch.Tensor:
    """Which memory rows the expert reads: the 49 image tokens, the 6 object slots and the
    running task (the instruction); the utterance's text tokens are the controller's own."""
    return torch.cat([torch.arange(49 + 6), torch.tensor([m - 1])])


def memory_batch(net: ControllerNet, images: np.ndarray, text_states: np.ndarray,
                 text_mask: np.ndarray, tasks: np.ndarray, batch: int = 256,
                 for_expert: bool = False,
                 progress: Callable[[int], None] | None = None
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Hidden states for many (112x112 image, text, task) rows, as float16 arrays, and the
    object read-outs (float32)."""
    mems, pads, objs = [], [], []
    net.eval()
    with torch.no_grad():
        for i in range(0, len(images), batch):
            m, p, v = net.memory(torch.from_numpy(images[i:i + batch]),
                                 torch.from_numpy(text_states[i:i + batch].astype(np.float32)),
                                 torch.from_numpy(text_mask[i:i + batch]),
                                 torch.from_numpy(tasks[i:i + batch]))
            keep = condition_index(m.shape[1]) if for_expert else torch.arange(m.shape[1])
            mems.append(m[:, keep].numpy().astype(np.float16))
            pads.append(p[:, keep].numpy())
            objs.append(object_readout(v).numpy())
            if progress:
                progress(min(i + batch, len(images)))
    return np.concatenate(mems), np.concatenate(pads), np.concatenate(objs)


__all__ = ["ControllerConfig", "ControllerNet", "TorchController", "Condition", "MAX_TOKENS",
           "memory_batch", "DEFAULT_CHECKPOINT"]
