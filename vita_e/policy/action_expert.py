"""The action expert ("System 1"): a GR00T-style flow-matching DiT.

* Input tokens: the proprioceptive state (one token) and 16 noisy actions; adaLN
  conditioning on the flow time; cross-attention to the controller's hidden states
  (:class:`~vita_e.policy.controller.Condition`: image tokens, object slots, instruction).
* Actions are predicted *relative to the current joints* (gripper absolute) and
  normalised per (step, dimension) with statistics from the demonstrations.
* Training: time ``tau = 0.999 * (1 - u)``, ``u ~ Beta(1.5, 1.0)`` (pi0 / GR00T: more weight
  on noisy times); ``x_tau = tau * a + (1 - tau) * eps``; the net regresses ``a - eps``.
* Inference: 4 Euler steps from noise; a cancel check runs between steps.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from vita_e.errors import InputError
from vita_e.policy.checkpoint import load_checkpoint, load_weights

DEFAULT_CHECKPOINT = Path(__file__).parent / "checkpoints" / "expert.pt"
EULER_STEPS = 4
HORIZON = 16


@dataclass(frozen=True)
class ExpertConfig:
    action_dim: int = 8
    state_dim: int = 8
    horizon: int = HORIZON
    dim: int = 128
    heads: int = 4
    layers: int = 6
    cond_dim: int = 128
    object_dim: int = 12

    def to_dict(self) -> dict[str, int]:
        return dict(self.__dict__)


def _time_embedding(t: torch.Tensor, dim: int) -> torch.Tensor:
    half = dim // 2
    freqs = torch.exp(-math.log(10000.0) * torch.arange(half, dtype=torch.float32) / half)
    ang = (t[:, None] * 1000.0) * freqs[None]
    return torch.cat([ang.sin(), ang.cos()], dim=-1)


class DiTBlock(nn.Module):
    """adaLN-modulated attention + MLP. ``cross`` blocks attend to the controller's hidden
    states (keys/values computable once per chunk), the others to the action tokens -
    GR00T's DiT alternates the two."""

    def __init__(self, d: int, heads: int, cross: bool) -> None:
        super().__init__()
        self.cross, self.heads = cross, heads
        self.n1 = nn.LayerNorm(d, elementwise_affine=False)
        self.q = nn.Linear(d, d)
        self.kv = nn.Linear(d, 2 * d)
        self.o = nn.Linear(d, d)
        self.n2 = nn.LayerNorm(d, elementwise_affine=False)
        self.mlp = nn.Sequential(nn.Linear(d, 2 * d), nn.GELU(), nn.Linear(2 * d, d))
        self.ada = nn.Linear(d, 6 * d)
        nn.init.zeros_(self.ada.weight)
        nn.init.zeros_(self.ada.bias)

    def _split(self, x: torch.Tensor) -> torch.Tensor:
        b, n, d = x.shape
        return x.view(b, n, self.heads, d // self.heads).transpose(1, 2)

    def memory_kv(self, mem: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        k, v = self.kv(mem).chunk(2, dim=-1)
        return self._split(k), self._split(v)

    def forward(self, x: torch.Tensor, c: torch.Tensor,
                kv: tuple[torch.Tensor, torch.Tensor] | None, bias: torch.Tensor | None
                ) -> torch.Tensor:
        s1, b1, g1, s2, b2, g2 = self.ada(c).unsqueeze(1).chunk(6, dim=-1)
        h = self.n1(x) * (1 + s1) + b1
        q = self._split(self.q(h))
        if self.cross:
            assert kv is not None
            k, v = kv
            a = F.scaled_dot_product_attention(q, k, v, attn_mask=bias)
        else:
            k, v = self.memory_kv(h)
            a = F.scaled_dot_product_attention(q, k, v)
        b, _, n, _ = a.shape
        x = x + g1 * self.o(a.transpose(1, 2).reshape(b, n, -1))
        h = self.n2(x) * (1 + s2) + b2
        return x + g2 * self.mlp(h)


class FlowDiT(nn.Module):
    def __init__(self, cfg: ExpertConfig) -> None:
        super().__init__()
        d = cfg.dim
        self.cfg = cfg
        self.act_in = nn.Linear(cfg.action_dim, d)
        self.state_in = nn.Linear(cfg.state_dim, d)
        self.pos = nn.Parameter(torch.randn(1, cfg.horizon + 1, d) * 0.02)
        self.cond_in = nn.Sequential(nn.LayerNorm(cfg.cond_dim), nn.Linear(cfg.cond_dim, d))
        self.objects_in = nn.Sequential(nn.Linear(cfg.object_dim, d), nn.GELU(), nn.Linear(d, d))
        self.time = nn.Sequential(nn.Linear(d, d), nn.SiLU(), nn.Linear(d, d))
        self.blocks = nn.ModuleList(DiTBlock(d, cfg.heads, cross=i % 2 == 0)
                                    for i in range(cfg.layers))
        self.norm = nn.LayerNorm(d, elementwise_affine=False)
        self.out = nn.Linear(d, cfg.action_dim)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)

    def encode_memory(self, mem: torch.Tensor, pad: torch.Tensor, objects: torch.Tensor
                      ) -> tuple[list, torch.Tensor]:
        """Keys/values of the hidden states for every cross block (once per chunk)."""
        m = torch.cat([self.cond_in(mem), self.objects_in(objects)], dim=1)
        pad = torch.cat([pad, torch.zeros(pad.shape[0], objects.shape[1], dtype=torch.bool)], 1)
        kvs = [blk.memory_kv(m) if blk.cross else None for blk in self.blocks]
        bias = torch.zeros(pad.shape, dtype=m.dtype).masked_fill(pad, float("-inf"))
        return kvs, bias[:, None, None, :]

    def forward(self, x_t: torch.Tensor, tau: torch.Tensor, state: torch.Tensor,
                mem: torch.Tensor | None = None, pad: torch.Tensor | None = None,
                objects: torch.Tensor | None = None,
                encoded: tuple[list, torch.Tensor] | None = None) -> torch.Tensor:
        """Velocity (B, H, A) for noisy normalised actions ``x_t`` at flow time ``tau`` (B,)."""
        kvs, bias = encoded if encoded is not None else self.encode_memory(mem, pad, objects)
        c = self.time(_time_embedding(tau, self.cfg.dim))
        x = torch.cat([self.state_in(state).unsqueeze(1), self.act_in(x_t)], dim=1) + self.pos
        for blk, kv in zip(self.blocks, kvs, strict=True):
            x = blk(x, c, kv, bias)
        return self.out(self.norm(x[:, 1:]))

    def parameter_count(self) -> int:
        return sum(p.numel() for p in self.parameters())


def sample_tau(n: int, generator: torch.Generator | None = None) -> torch.Tensor:
    """tau = 0.999 * (1 - u), u ~ Beta(1.5, 1.0) (inverse CDF: u = U^(1/1.5))."""
    uni = torch.rand(n, generator=generator)
    u = uni ** (1.0 / 1.5)
    return 0.999 * (1.0 - u)


@dataclass(frozen=True)
class Normaliser:
    """Statistics of the demonstrations: state and relative actions."""

    state_mean: np.ndarray
    state_std: np.ndarray
    action_mean: np.ndarray  # (H, A), of relative actions
    action_std: np.ndarray

    def to_dict(self) -> dict[str, list]:
        return {k: np.asarray(getattr(self, k)).tolist() for k in self.__dataclass_fields__}

    @classmethod
    def from_dict(cls, d: dict[str, list]) -> Normaliser:
        return cls(**{k: np.asarray(d[k], dtype=np.float32) for k in cls.__dataclass_fields__})

    def relative(self, actions: np.ndarray, state: np.ndarray) -> np.ndarray:
        """(…, H, 8) absolute -> normalised relative (joints minus current joints)."""
        rel = actions.copy()
        rel[..., :7] -= state[..., None, :7]
        return (rel - self.action_mean) / self.action_std

    def absolute(self, norm: np.ndarray, state: np.ndarray) -> np.ndarray:
        rel = norm * self.action_std + self.action_mean
        rel[..., :7] += state[..., None, :7]
        return rel

    def state(self, state: np.ndarray) -> np.ndarray:
        return (state - self.state_mean) / self.state_std


class FlowMatchingExpert:
    """The trained DiT behind the :class:`~vita_e.policy.protocols.ActionExpert` Protocol."""

    def __init__(self, net: FlowDiT, norm: Normaliser, seed: int = 0,
                 noise_scale: float = 1.0) -> None:
        self.net = net.eval()
        self.norm = norm
        # scale of the initial noise: 1 samples the learnt distribution, 0 follows the flow
        # from its mean (the demonstrations come from a deterministic scripted expert)
        self.noise_scale = float(noise_scale)
        self.chunk_size = net.cfg.horizon
        self.generator = torch.Generator().manual_seed(seed)

    @classmethod
    def load(cls, path: str | Path | None = None, seed: int = 0,
             noise_scale: float = 1.0) -> FlowMatchingExpert:
        path = path or DEFAULT_CHECKPOINT
        ckpt = load_checkpoint(path, kind="expert")
        try:
            net = FlowDiT(ExpertConfig(**ckpt["config"]))
        except TypeError as exc:
            raise InputError(f"checkpoint {path}: config does not fit this model ({exc})") from None
        load_weights(net, ckpt, path)
        return cls(net, Normaliser.from_dict(ckpt["normaliser"]), seed, noise_scale)

    @torch.no_grad()
    def act(self, condition, state: np.ndarray,
            should_stop: Callable[[], bool] | None = None) -> np.ndarray | None:
        state = np.asarray(state, dtype=np.float32)
        if state.shape != (self.net.cfg.state_dim,) or not np.all(np.isfinite(state)):
            raise InputError(f"expert state: shape {state.shape}, expected "
                             f"({self.net.cfg.state_dim},) finite values")
        mem = condition.memory.unsqueeze(0).float()
        pad = condition.pad.unsqueeze(0)
        s = torch.from_numpy(self.norm.state(state)).unsqueeze(0).float()
        cfg = self.net.cfg
        x = self.noise_scale * torch.randn(1, cfg.horizon, cfg.action_dim,
                                           generator=self.generator)
        encoded = self.net.encode_memory(mem, pad, condition.objects.unsqueeze(0).float())
        dt = 1.0 / EULER_STEPS
        for k in range(EULER_STEPS):
            if should_stop is not None and should_stop():
                return None
            tau = torch.full((1,), k * dt)
            x = x + dt * self.net(x, tau, s, encoded=encoded)
        out = self.norm.absolute(x[0].numpy(), state)
        out[:, 7] = np.clip(out[:, 7], 0.0, 1.0)
        return out.astype(np.float32)
