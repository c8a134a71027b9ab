"""The trained vision encoder shared by the controller and (through its hidden states) the expert.

A small CNN over the front camera (224x224, pooled 2x to 112x112 before it sees
it) gives a 14x14 feature map. Two kinds of tokens come out:

* 49 *image tokens* (the map pooled to 7x7, with position embeddings), and
* one *object slot* per catalogue object: a heatmap per object, a spatial soft-argmax
  (keypoint) over it, and the features pooled where it peaks.
  During training the slots also predict presence, position and yaw of their
  object (auxiliary losses with labels from the simulator), so they carry
  where things are. At inference nothing but the pixels goes in.
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from vita_e.errors import InputError

IMAGE_SIZE = 224  # what the camera gives (H = W)
MODEL_SIZE = 112  # what the network sees
OBJECTS = ("can", "toy", "basket", "plate", "block", "cup")
POSE_DIM = 5  # x, y, z (normalised), sin 4*yaw, cos 4*yaw


def downsample(image: np.ndarray) -> np.ndarray:
    """(224, 224, 3) or (N, 224, 224, 3) uint8 -> 2x2 mean-pooled uint8 (112 x 112).

    The same function prepares training images and live frames, so they match exactly.
    """
    img = np.asarray(image)
    if img.dtype != np.uint8:
        raise InputError(f"image: dtype {img.dtype}, expected uint8")
    single = img.ndim == 3
    if single:
        img = img[None]
    if img.ndim != 4 or img.shape[1:] != (IMAGE_SIZE, IMAGE_SIZE, 3):
        shape = tuple(img.shape[1:] if not single else img.shape[1:])
        raise InputError(f"image: shape {shape}, expected ({IMAGE_SIZE}, {IMAGE_SIZE}, 3) "
                         "from the front camera")
    n = img.shape[0]
    pooled = img.reshape(n, MODEL_SIZE, 2, MODEL_SIZE, 2, 3).astype(np.uint16).sum(axis=(2, 4))
    out = ((pooled + 2) // 4).astype(np.uint8)
    return out[0] if single else out


def pose_targets(xyz: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """World position (m) and yaw (rad) -> the normalised pose the slots regress."""
    x = (xyz[..., 0] - 0.5) / 0.2
    y = xyz[..., 1] / 0.35
    z = (xyz[..., 2] - 0.75) / 0.2
    return np.stack([x, y, z, np.sin(4 * yaw), np.cos(4 * yaw)], axis=-1).astype(np.float32)


def _grid(n: int) -> torch.Tensor:
    ys, xs = torch.meshgrid(torch.linspace(-1, 1, n), torch.linspace(-1, 1, n), indexing="ij")
    return torch.stack([xs.flatten(), ys.flatten()], dim=-1)  # (n*n, 2)


def _block(cin: int, cout: int, stride: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride, 1, bias=False),
                         nn.GroupNorm(8, cout), nn.GELU())


class VisionEncoder(nn.Module):
    """112x112 RGB -> 49 image tokens + one slot per object (+ auxiliary pose heads)."""

    def __init__(self, dim: int = 128, heads: int = 4, tasks: int = 4) -> None:
        super().__init__()
        self.dim = dim
        self.stem = nn.Sequential(nn.Conv2d(3 + 2, 24, 5, 2, 2, bias=False), nn.GroupNorm(8, 24),
                                  nn.GELU())  # 56
        self.body = nn.Sequential(_block(24, 48, 2), _block(48, 48, 1),  # 28
                                  _block(48 + 2, 96, 2), _block(96, dim, 1))  # 14
        self.map_pos = nn.Parameter(torch.randn(1, 14 * 14, dim) * 0.02)
        self.tok_pos = nn.Parameter(torch.randn(1, 49, dim) * 0.02)
        # one heatmap per object -> spatial soft-argmax (keypoints): where it is, and the
        # features pooled there; the slot is built from both
        self.heat = nn.Conv2d(dim, len(OBJECTS), 1)
        self.register_buffer("grid", _grid(14), persistent=False)
        self.slot_in = nn.Linear(dim + 2 + 1, dim)
        self.slot_id = nn.Parameter(torch.randn(1, len(OBJECTS), dim) * 0.02)
        self.slot_mlp = nn.Sequential(nn.LayerNorm(dim), nn.Linear(dim, 2 * dim), nn.GELU(),
                                      nn.Linear(2 * dim, dim))
        self.presence = nn.Linear(dim, 1)
        self.pose = nn.Linear(dim, POSE_DIM)
        # is the running task visibly done? one logit per task, read from the slots
        self.done = nn.Sequential(nn.Linear(len(OBJECTS) * dim, dim), nn.GELU(),
                                  nn.Linear(dim, tasks))

    @staticmethod
    def _coords(x: torch.Tensor) -> torch.Tensor:
        b, _, h, w = x.shape
        ys = torch.linspace(-1, 1, h, device=x.device).view(1, 1, h, 1).expand(b, 1, h, w)
        xs = torch.linspace(-1, 1, w, device=x.device).view(1, 1, 1, w).expand(b, 1, h, w)
        return torch.cat([x, ys, xs], dim=1)

    def forward(self, images: torch.Tensor) -> dict[str, torch.Tensor]:
        """``images``: (B, 112, 112, 3) uint8 (see :func:`downsample`)."""
        x = images.permute(0, 3, 1, 2).float() / 255.0 - 0.5
        x = self.stem(self._coords(x))
        x = self.body[1](self.body[0](x))
        x = self.body[3](self.body[2](self._coords(x)))  # (B, D, 14, 14)
        fmap = x.flatten(2).transpose(1, 2)  # (B, 196, D)
        tokens = F.avg_pool2d(x, 2).flatten(2).transpose(1, 2) + self.tok_pos  # (B, 49, D)
        logits = self.heat(x).flatten(2)  # (B, 6, 196)
        attn = logits.softmax(dim=-1)
        uv = attn @ self.grid  # (B, 6, 2) expected image coordinates in [-1, 1]
        feat = attn @ fmap  # (B, 6, D)
        peak = logits.amax(dim=-1, keepdim=True) - logits.mean(dim=-1, keepdim=True)
        slots = self.slot_in(torch.cat([feat, uv, peak], dim=-1)) + self.slot_id
        slots = slots + self.slot_mlp(slots)
        return {"tokens": tokens, "slots": slots,
                "presence": self.presence(slots).squeeze(-1), "pose": self.pose(slots),
                "done": self.done(slots.flatten(1))}
