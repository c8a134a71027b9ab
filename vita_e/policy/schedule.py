"""The learning-rate schedule both trainers use: linear warm-up, then cosine to 5 %."""

from __future__ import annotations

import math


def warmup_cosine(step: int, total: int, warmup: int, lr: float) -> float:
    if step < warmup:
        return lr * (step + 1) / warmup
    frac = (step - warmup) / max(total - warmup, 1)
    return lr * (0.05 + 0.95 * 0.5 * (1 + math.cos(math.pi * min(frac, 1.0))))
