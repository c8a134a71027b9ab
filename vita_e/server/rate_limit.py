"""A token bucket: the per-connection frame rate limit."""

from __future__ import annotations

import time


class TokenBucket:
    """``rate`` tokens per second, at most ``burst`` saved up; one frame takes one."""

    def __init__(self, rate: float, burst: int, now: float | None = None) -> None:
        if rate <= 0 or burst < 1:
            raise ValueError(f"rate limit {rate}/s with burst {burst}: both must be positive")
        self.rate = rate
        self.burst = float(burst)
        self._tokens = float(burst)
        self._t = time.perf_counter() if now is None else now

    def take(self, now: float | None = None) -> bool:
        now = time.perf_counter() if now is None else now
        self._tokens = min(self.burst, self._tokens + (now - self._t) * self.rate)
        self._t = now
        if self._tokens >= 1.0:
            self._tokens -= 1.0
            return True
        return False


__all__ = ["TokenBucket"]
