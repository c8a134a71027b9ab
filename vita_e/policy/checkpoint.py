"""Checkpoint files: one ``torch.save`` dict with a kind, a config, weights and training state.

Loaded with ``weights_only=True`` (no pickle of arbitrary objects). A missing,
truncated or foreign file is an :class:`~vita_e.errors.InputError` naming the path.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import torch

from vita_e.errors import InputError

FORMAT = "vita-e-checkpoint"
VERSION = 1


def save_checkpoint(path: str | Path, kind: str, config: dict[str, Any],
                    model: dict[str, torch.Tensor], **extra: Any) -> Path:
    """Write atomically (temp file + rename), so a crash never leaves half a checkpoint."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    torch.save({"format": FORMAT, "version": VERSION, "kind": kind, "config": config,
                "model": model, **extra}, tmp)
    os.replace(tmp, path)
    return path


def load_checkpoint(path: str | Path, kind: str) -> dict[str, Any]:
    path = Path(path)
    if not path.is_file():
        raise InputError(f"checkpoint {path}: file not found (train one with "
                         f"`vita-e train {kind}`)")
    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # zip/pickle errors of a truncated or foreign file
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise InputError(f"checkpoint {path}: not a readable checkpoint ({first[:120]})") from None
    if not isinstance(ckpt, dict) or ckpt.get("format") != FORMAT:
        raise InputError(f"checkpoint {path}: not a vita-e checkpoint")
    if ckpt.get("kind") != kind:
        raise InputError(f"checkpoint {path}: holds a {ckpt.get('kind')!r} model, "
                         f"expected {kind!r}")
    if ckpt.get("version") != VERSION:
        raise InputError(f"checkpoint {path}: format version {ckpt.get('version')}, "
                         f"this vita-e reads {VERSION}")
    return ckpt


def load_weights(module: torch.nn.Module, ckpt: dict[str, Any], path: str | Path) -> None:
    """``module.load_state_dict`` with a one-line error when the shapes or names differ
    (a checkpoint from another version of the architecture)."""
    try:
        module.load_state_dict(ckpt["model"])
    except (RuntimeError, KeyError) as exc:
        first = str(exc).strip().splitlines()
        detail = first[1].strip() if len(first) > 1 else (first[0] if first else "")
        raise InputError(f"checkpoint {path}: weights do not fit this model "
                         f"({detail[:100]}); retrain it") from None
